//! The safety campaign: the generator is deterministic and only produces
//! feasible scenarios (checked here independently of the generator's own
//! check, over many seeds), results do not depend on the thread count, the
//! CSV has exactly the documented columns, and a saved failure replays its
//! row in process (through `auv-formation simulate`: the command line's
//! `cli/tests/campaign_cli.rs`); the runner reports its progress.

use auv_formation::campaign::{
    self, check_feasible, collisions, goal_slots, scenario_seed, CampaignOptions, CampaignSummary,
    Distributions, Row, CSV_COLUMNS,
};
use auv_formation::config::{CurrentKind, ObstacleMotion, Role, Scenario};
use auv_formation::metrics::MetricsAccumulator;
use auv_formation::sim::{simulate, Overrides, WorldKind};
use proptest::prelude::*;
use std::path::Path;

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// Every rule of docs/campaign.md, written out again from the scenario alone.
fn assert_feasible(s: &Scenario) {
    let d = Distributions::default();
    s.validate().unwrap();
    let n = s.vehicles.len();
    assert!((d.vehicles[0]..=d.vehicles[1]).contains(&n), "{n} vehicles");
    let m = s.obstacles.len();
    assert!(
        (d.obstacles[0]..=d.obstacles[1]).contains(&m),
        "{m} obstacles"
    );
    assert_eq!(s.vehicles[0].role, Role::Leader);
    assert!(s.vehicles[1..].iter().all(|v| v.role == Role::Follower));
    let start = s.vehicles[0].position;
    let goal = s.goal.position;
    let horizontal = (goal[0] - start[0]).hypot(goal[1] - start[1]);
    assert!(
        (d.goal_distance[0]..=d.goal_distance[1]).contains(&horizontal),
        "goal {horizontal} m away"
    );
    assert!((goal[2] - start[2]).abs() <= d.goal_climb);
    let expect = (d.duration_base
        + d.duration_factor * dist(start, goal) / s.controller.nominal_speed)
        .round();
    assert_eq!(s.simulation.duration, expect);
    for i in 0..n {
        for j in 0..i {
            assert!(dist(s.vehicles[i].offset, s.vehicles[j].offset) >= d.min_spacing);
            assert!(dist(s.vehicles[i].position, s.vehicles[j].position) >= d.min_spacing - 1e-9);
        }
    }
    let slots = goal_slots(s);
    for (o, obstacle) in s.obstacles.iter().enumerate() {
        assert!((d.radius[0]..=d.radius[1]).contains(&obstacle.radius));
        assert!(obstacle.max_horizontal_speed <= d.obstacle_max_horizontal_speed);
        assert!(obstacle.max_vertical_speed <= d.obstacle_max_vertical_speed);
        if obstacle.motion == ObstacleMotion::Static {
            assert_eq!(obstacle.velocity, [0.0; 3]);
        }
        for (i, v) in s.vehicles.iter().enumerate() {
            let clear =
                dist(v.position, obstacle.center) - obstacle.radius - s.zones.obstacle_warning;
            assert!(
                clear >= 0.0,
                "vehicle {i} starts in the warning zone of obstacle {o}"
            );
            let clear = dist(slots[i], obstacle.center) - obstacle.radius - s.zones.obstacle_danger;
            assert!(
                clear >= d.goal_clearance,
                "goal slot of vehicle {i} {clear} m from obstacle {o}'s danger zone"
            );
        }
    }
    for (i, v) in s.vehicles.iter().enumerate() {
        assert!(v.position[2] <= d.max_z && slots[i][2] <= d.max_z);
    }
    let c = &s.current;
    assert_eq!(c.kind, CurrentKind::GaussMarkov);
    assert!(c.speed_range[0] >= 0.0 && c.speed_range[1] <= d.current_max_speed);
    assert!(c.speed >= c.speed_range[0] && c.speed <= c.speed_range[1]);
    assert_eq!((c.max_accel, c.max_turn_rate_deg), (0.1, 5.0));
}

#[test]
fn generator_is_deterministic() {
    let d = Distributions::default();
    for seed in [0, 1, 7, 123_456_789, (1 << 31) - 1] {
        let a = d.generate(seed).unwrap();
        let b = d.generate(seed).unwrap();
        assert_eq!(a, b);
        assert_eq!(a.to_toml_string().unwrap(), b.to_toml_string().unwrap());
        assert_eq!(a.seed, seed);
        // the saved file is the same scenario
        let back = Scenario::from_toml_str(&a.to_toml_string().unwrap()).unwrap();
        assert_eq!(back, a);
    }
    assert_ne!(d.generate(1).unwrap(), d.generate(2).unwrap());
    // every generated scenario also loads in the FMUs
    assert!(d.vehicles[1] <= auv_formation::fmu::common::MAX_VEHICLES);
    assert!(d.obstacles[1] <= auv_formation::fmu::common::MAX_OBSTACLES);
    // per-scenario seeds: deterministic, distinct, 31 bits
    let seeds: Vec<u64> = (0..200).map(|id| scenario_seed(1, id)).collect();
    assert_eq!(
        seeds,
        (0..200).map(|id| scenario_seed(1, id)).collect::<Vec<_>>()
    );
    let mut unique = seeds.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(unique.len(), seeds.len());
    assert!(seeds.iter().all(|s| *s < 1 << 31));
    assert_ne!(scenario_seed(1, 0), scenario_seed(2, 0));
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 300,
        // pinned: the same cases on every run (see docs/reliability.md)
        rng_seed: proptest::test_runner::RngSeed::Fixed(3235),
        ..ProptestConfig::default()
    })]
    #[test]
    fn generated_scenarios_are_feasible(seed in 0u64..(1 << 31)) {
        let s = Distributions::default().generate(seed).unwrap();
        check_feasible(&Distributions::default(), &s).unwrap();
        assert_feasible(&s);
    }
}

#[test]
fn a_world_without_room_for_every_obstacle_keeps_those_placed() {
    // found by the property test above: the obstacle stage of this seed runs
    // out of draws before placing all it drew the count for
    let d = Distributions::default();
    let s = d.generate(731_729_732).unwrap();
    assert!(s.obstacles.len() >= d.obstacles[0] && s.obstacles.len() <= d.obstacles[1]);
    check_feasible(&d, &s).unwrap();
    assert_feasible(&s);
    assert_eq!(s, d.generate(731_729_732).unwrap());
}

#[test]
fn feasibility_check_rejects_blocked_start_and_goal() {
    let d = Distributions::default();
    let good = d.generate(5).unwrap();
    let mut at_goal = good.clone();
    at_goal.obstacles[0].center = at_goal.goal.position;
    let e = check_feasible(&d, &at_goal).unwrap_err().to_string();
    assert!(e.contains("goal slot"), "{e}");
    let mut near_start = good.clone();
    let p = near_start.vehicles[0].position;
    near_start.obstacles[0].center = [p[0], p[1] + near_start.obstacles[0].radius + 40.0, p[2]];
    let e = check_feasible(&d, &near_start).unwrap_err().to_string();
    assert!(e.contains("warning zone"), "{e}");
    let mut crowded = good;
    crowded.vehicles[1].offset = [0.0, 5.0, 0.0];
    let e = check_feasible(&d, &crowded).unwrap_err().to_string();
    assert!(e.contains("minimum spacing"), "{e}");
}

#[test]
fn collisions_follow_the_definition() {
    let s = Distributions::default().generate(3).unwrap();
    let n = s.vehicles.len();
    let z = &s.zones;
    let obstacles: Vec<([f64; 3], f64)> =
        s.obstacles.iter().map(|o| (o.center, o.radius)).collect();
    let acc = || {
        MetricsAccumulator::new(
            n,
            0,
            obstacles.len(),
            0.5,
            (z.obstacle_danger, z.vehicle_danger),
            s.goal.position,
            s.goal.tolerance,
        )
    };
    let far: Vec<[f64; 3]> = (0..n)
        .map(|i| [1e5 + 100.0 * i as f64, 0.0, -100.0])
        .collect();
    // in the danger zone of obstacle 0 but outside its sphere: an entry, no collision
    let mut m = acc();
    let (c, r) = obstacles[0];
    let mut p = far.clone();
    p[1] = [c[0] + r + 1.0, c[1], c[2]];
    m.record_safety(0.05, &p, &obstacles);
    let summary = m.summary();
    assert!(summary.danger_entries >= 1);
    assert_eq!(collisions(&s, &summary, 1.6), 0);
    // inside obstacle 0's sphere, and two vehicles 1 m apart: two collisions
    p[1] = [c[0] + 0.5 * r, c[1], c[2]];
    p[2] = [p[0][0] + 1.0, p[0][1], p[0][2]];
    m.record_safety(0.05, &p, &obstacles);
    let summary = m.summary();
    assert_eq!(collisions(&s, &summary, 1.6), 2);
    assert_eq!(collisions(&s, &summary, 0.5), 1);
}

fn options(dir: &Path, threads: usize) -> CampaignOptions {
    let mut o = CampaignOptions::new(11, 3, dir);
    o.threads = threads;
    o.duration_cap = Some(2.0);
    o
}

/// The CSV without its wall-time column (tc_max), line by line.
fn csv_without_tc(path: &Path) -> Vec<String> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| l.rsplit_once(',').unwrap().0.to_string())
        .collect()
}

fn same_but_tc(a: &Row, b: &Row) {
    assert_eq!(a.fields()[..8], b.fields()[..8]);
}

#[test]
fn small_campaign_threads_csv_and_replay() {
    let one = tempfile::tempdir().unwrap();
    let two = tempfile::tempdir().unwrap();
    let reports = std::sync::Mutex::new(Vec::new());
    let (rows1, sum1) = campaign::run_with_progress(&options(one.path(), 1), &|p| {
        reports.lock().unwrap().push(p)
    })
    .unwrap();
    let (rows2, sum2) = campaign::run(&options(two.path(), 2)).unwrap();
    // thread count changes nothing but wall time
    assert_eq!(rows1.len(), 3);
    // one report before the first scenario, then one per scenario, in order
    // on one thread, with the failing count of the rows so far
    let reports = reports.into_inner().unwrap();
    assert_eq!(reports.len(), 4);
    for (k, p) in reports.iter().enumerate() {
        let failing = rows1[..k].iter().filter(|r| r.failed()).count();
        assert_eq!(
            *p,
            campaign::Progress {
                done: k,
                total: 3,
                failing
            }
        );
    }
    for (a, b) in rows1.iter().zip(&rows2) {
        same_but_tc(a, b);
    }
    assert_eq!(
        csv_without_tc(&one.path().join("campaign.csv")),
        csv_without_tc(&two.path().join("campaign.csv"))
    );
    assert_eq!(sum1.failures, sum2.failures);
    assert_eq!(sum1.danger_entries, sum2.danger_entries);
    // exact columns, one row per scenario in id order
    let text = std::fs::read_to_string(one.path().join("campaign.csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap(), CSV_COLUMNS.join(","));
    assert_eq!(
        CSV_COLUMNS.join(","),
        "id,seed,vehicles,obstacles,danger_entries,collisions,goal_reached,iae,tc_max"
    );
    let ids: Vec<String> = lines
        .map(|l| {
            assert_eq!(l.split(',').count(), CSV_COLUMNS.len(), "{l}");
            l.split(',').next().unwrap().to_string()
        })
        .collect();
    assert_eq!(ids, ["0", "1", "2"]);
    for (id, r) in rows1.iter().enumerate() {
        assert_eq!(r.id, id as u64);
        assert_eq!(r.seed, scenario_seed(11, id as u64));
        assert!(r.error.is_none(), "{:?}", r.error);
        assert!(r.iae.is_finite() && r.tc_max > 0.0);
    }
    for name in ["summary.md", "summary.json"] {
        assert!(one.path().join(name).is_file(), "{name}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(one.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(json["scenarios"], 3);
    assert_eq!(
        json["danger_entries"],
        rows1.iter().map(|r| r.danger_entries).sum::<u64>()
    );
    // 2 s is too short to reach any goal: every scenario fails and is saved
    assert!(rows1.iter().all(|r| !r.goal_reached && r.failed()));
    assert_eq!(sum1.failures, vec![0, 1, 2]);
    // one scenario alone gives its row of the whole campaign
    let only = tempfile::tempdir().unwrap();
    let mut o = options(only.path(), 1);
    o.ids = vec![1];
    let (rows, _) = campaign::run(&o).unwrap();
    same_but_tc(&rows[0], &rows1[1]);
    // the saved failure replays its row exactly, in process
    let row = &rows1[2];
    let file = one.path().join("failures").join("2.toml");
    let mut s = Scenario::load(&file).unwrap();
    Overrides {
        seed: Some(row.seed),
        ..Overrides::default()
    }
    .apply(&mut s)
    .unwrap();
    assert_eq!(s, options(one.path(), 1).scenario(2).unwrap());
    let out = simulate(&s, WorldKind::Plant, false, &mut |_, _| {}).unwrap();
    same_but_tc(&campaign::row_of(2, &s, &out.summary, 1.6), row);
    // (the replay through the binary: cli/tests/campaign_cli.rs)
}

#[test]
fn a_miss_with_the_goal_inside_a_danger_zone_is_reported_as_blocked() {
    let dir = tempfile::tempdir().unwrap();
    let opts = options(dir.path(), 1);
    let s = opts.scenario(0).unwrap();
    let base = Row {
        id: 0,
        seed: s.seed,
        vehicles: s.vehicles.len(),
        obstacles: s.obstacles.len(),
        danger_entries: 0,
        collisions: 0,
        goal_reached: false,
        iae: 1.0,
        tc_max: 0.01,
        goal_danger_margin: -4.5,
        error: None,
    };
    assert!(base.goal_blocked() && base.failed());
    let toml = campaign::failure_toml(&opts, &base, &s).unwrap();
    assert!(
        toml.contains("blocked: at the end the goal lay 4.50 m inside"),
        "{toml}"
    );
    // outside every zone, or unknown, or reached: not blocked
    for r in [
        Row {
            goal_danger_margin: 3.0,
            ..base.clone()
        },
        Row {
            goal_danger_margin: f64::NAN,
            ..base.clone()
        },
        Row {
            goal_reached: true,
            ..base.clone()
        },
    ] {
        assert!(!r.goal_blocked(), "{r:?}");
    }
    let plain = Row {
        goal_danger_margin: 3.0,
        ..base.clone()
    };
    let toml = campaign::failure_toml(&opts, &plain, &s).unwrap();
    assert!(toml.contains(": goal not reached."), "{toml}");
    let sum = CampaignSummary::of(&opts, &[base, plain], 1.0);
    assert_eq!((sum.goal_reached, sum.goal_blocked), (0, 1));
    assert!(sum
        .markdown()
        .contains("| goal missed, blocked (the goal inside a danger zone at the end) | 1 |"));
}
