//! Closed loop against the ideal world (the prediction model itself): the
//! formation converges, an obstacle on the path is avoided, stale broadcasts
//! are handled safely, runs are deterministic and threads do not change
//! results, the leader sweeps its heading (near the goal, at departure,
//! while a track is lost beyond its cap; held to what the sway limit allows
//! with `scan_sway_fraction`) when its sonar head is fixed and not when it
//! pans, its reference changes depth no faster than `detour_vertical_rate`,
//! follows its planned detour even while the leader keeps up with it, and
//! its heading looks ahead along it.

use auv_formation::config::{ObstacleConfig, Scenario};
use auv_formation::control::model::wrap_angle;
use auv_formation::sim::{build_formation, run, IdealWorld, RunOptions, RunOutput};

fn fly(s: &Scenario, seed: u64, opts: &RunOptions, threads: usize) -> RunOutput {
    let mut f = build_formation(s, seed).unwrap();
    f.set_threads(threads);
    let mut w = IdealWorld::new(s, [0.0; 3]);
    run(s, &mut w, &mut f, opts, &mut |_, _| {}).unwrap()
}

fn light(mut s: Scenario) -> Scenario {
    // a small budget keeps the tests fast in debug builds
    s.optimizer.generations = 15;
    s.optimizer.sparks = 20;
    s
}

fn short_open_water() -> Scenario {
    let mut s = light(Scenario::paper());
    s.obstacles.clear();
    s.goal.position = [40.0, 0.0, -100.0];
    s.simulation.duration = 60.0;
    s
}

#[test]
fn converges_to_formation_without_obstacles() {
    let mut s = short_open_water();
    // start out of formation
    for v in s.vehicles.iter_mut().skip(1) {
        v.position[1] *= 0.6;
        v.position[0] -= 3.0;
    }
    s.goal.position = [60.0, 0.0, -100.0];
    s.simulation.duration = 90.0;
    let out = fly(
        &s,
        3,
        &RunOptions {
            record: true,
            ..RunOptions::default()
        },
        1,
    );
    let m = &out.summary;
    assert_eq!(m.danger_entries, 0, "{m:?}");
    assert!(m.goal_reached && m.goal_error < 2.0, "{m:?}");
    assert_eq!(m.failed_solves, 0);
    // at the end every follower is within 1.5 m of its slot
    let last = out.records.last().unwrap();
    for (i, v) in last.vehicles.iter().enumerate().skip(1) {
        let e = (0..3)
            .map(|d| (v.eta[d] - v.desired[d]).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(e < 1.5, "follower {i} is {e} m from its slot");
    }
}

#[test]
fn obstacle_on_path_is_avoided() {
    let mut s = light(Scenario::paper());
    s.obstacles = vec![ObstacleConfig::fixed("O", [70.0, 2.0, -100.0], 10.0)];
    s.goal.position = [130.0, 0.0, -100.0];
    // the way round clears the formation's whole width (≈ 58 m to the side)
    // and the goal lies only 60 m past the obstacle, so the leader returns to
    // the line at its displacement rate after passing: ≈ 220 s in all
    s.simulation.duration = 300.0;
    let m = fly(&s, 5, &RunOptions::default(), 1).summary;
    assert_eq!(m.danger_entries, 0, "{m:?}");
    assert!(m.min_danger_margin >= 0.0, "{m:?}");
    assert!(m.goal_reached, "{m:?}");
}

#[test]
fn stale_follower_broadcast_is_handled_safely() {
    let s = short_open_water();
    // F2 (index 2) stops transmitting after 5 s: the others keep avoiding its
    // last broadcast with a growing margin; F2 itself keeps flying
    let opts = RunOptions {
        link_loss: Some((2, 5.0)),
        ..RunOptions::default()
    };
    let m = fly(&s, 7, &opts, 1).summary;
    assert_eq!(m.danger_entries, 0, "{m:?}");
    assert!(m.min_separation > 5.0, "{m:?}");
    assert_eq!(m.failed_solves, 0);
    // the leader's broadcast going stale makes the followers hold station
    let opts = RunOptions {
        link_loss: Some((0, 5.0)),
        ..RunOptions::default()
    };
    let m = fly(&s, 7, &opts, 1).summary;
    assert_eq!(m.danger_entries, 0, "{m:?}");
    assert_eq!(m.failed_solves, 0);
}

#[test]
fn same_seed_same_summary_and_threads_do_not_matter() {
    let s = short_open_water();
    let opts = RunOptions {
        record: true,
        duration: Some(20.0),
        ..RunOptions::default()
    };
    let a = fly(&s, 11, &opts, 1);
    let b = fly(&s, 11, &opts, 1);
    let c = fly(&s, 11, &opts, 3);
    let strip = |o: &RunOutput| {
        let mut m = o.summary.clone();
        m.tc_mean = 0.0;
        m.tc_max = 0.0;
        m.tc_mean_per_vehicle.clear();
        m.tc_max_per_vehicle.clear();
        m.tc_wall_mean = 0.0;
        m.tc_wall_max = 0.0;
        m
    };
    assert_eq!(strip(&a), strip(&b));
    assert_eq!(strip(&a), strip(&c));
    for (ra, rc) in a.records.iter().zip(&c.records) {
        for (va, vc) in ra.vehicles.iter().zip(&rc.vehicles) {
            assert_eq!(va.eta, vc.eta);
            assert_eq!(va.command, vc.command);
        }
    }
    let d = fly(&s, 12, &opts, 1);
    assert_ne!(strip(&a), strip(&d), "another seed, another run");
}

/// Leader yaw over a recorded run: (min, max), degrees.
fn leader_yaw_range(out: &RunOutput) -> (f64, f64) {
    out.records
        .iter()
        .map(|r| r.vehicles[0].eta[4].to_degrees())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
            (lo.min(y), hi.max(y))
        })
}

/// A run with seed 3 on one thread, every period recorded.
fn fly_recording(s: &Scenario) -> RunOutput {
    let opts = RunOptions {
        record: true,
        ..RunOptions::default()
    };
    fly(s, 3, &opts, 1)
}

#[test]
fn leader_sweeps_its_heading_near_the_goal_and_still_arrives() {
    let mut s = short_open_water();
    s.goal.position = [60.0, 0.0, -100.0];
    s.simulation.duration = 120.0;
    // the hull sweeps for a sonar head fixed to it
    s.sonar.pan_amplitude_deg = 0.0;
    // the full half-width, not held to the sway limit (tested below)
    s.controller.scan_sway_fraction = 0.0;
    // the whole 60 m path lies within the default scan distance
    let on = fly_recording(&s);
    let (lo, hi) = leader_yaw_range(&on);
    assert!(
        lo < -25.0 && hi > 25.0,
        "sweep of ±{}° expected, yaw spanned {lo:.1}..{hi:.1}°",
        s.controller.scan_amplitude_deg
    );
    assert_eq!(on.summary.danger_entries, 0, "{:?}", on.summary);
    assert!(on.summary.goal_reached, "{:?}", on.summary);
    // the sweep is slow: no yaw step beyond the sweep's own rate and the
    // turn the formation needs (2 × the peak rate per period)
    let dt = s.simulation.control_period;
    let max_step = on
        .records
        .windows(2)
        .map(|w| {
            (w[1].vehicles[0].eta[4] - w[0].vehicles[0].eta[4])
                .abs()
                .to_degrees()
        })
        .fold(0.0, f64::max);
    assert!(
        max_step < 2.0 * s.controller.scan_rate_deg * dt,
        "yaw step {max_step:.2}° per period"
    );

    let mut off = s.clone();
    off.controller.scan_distance = 0.0;
    off.controller.scan_departure_distance = 0.0;
    let out = fly_recording(&off);
    let (lo, hi) = leader_yaw_range(&out);
    assert!(
        lo > -5.0 && hi < 5.0,
        "without the sweep the leader looks along the line, yaw {lo:.1}..{hi:.1}°"
    );
    assert!(out.summary.goal_reached, "{:?}", out.summary);
}

/// A long path whose first 100 s cover the departure's 80 m, far from the
/// goal, with the sweep held to `sway_fraction` of the sway limit.
fn departure_stretch(sway_fraction: f64) -> Scenario {
    let mut s = short_open_water();
    s.goal.position = [400.0, 0.0, -100.0];
    s.simulation.duration = 100.0;
    s.sonar.pan_amplitude_deg = 0.0;
    // the yaw weight the sweep was set up with: the default 500 is chosen
    // for a panning head, and the hull then follows a sweep less far
    s.controller.attitude_weight = [2000.0, 2000.0];
    s.controller.scan_sway_fraction = sway_fraction;
    s
}

#[test]
fn leader_sweeps_its_heading_over_the_first_stretch() {
    let s = departure_stretch(0.0);
    let on = fly_recording(&s);
    let (lo, hi) = leader_yaw_range(&on);
    assert!(
        lo < -25.0 && hi > 25.0,
        "departure sweep expected, yaw spanned {lo:.1}..{hi:.1}°"
    );
    assert_eq!(on.summary.danger_entries, 0, "{:?}", on.summary);
    let mut off = s.clone();
    off.controller.scan_departure_distance = 0.0;
    let out = fly_recording(&off);
    let (lo, hi) = leader_yaw_range(&out);
    assert!(
        lo > -5.0 && hi < 5.0,
        "without it the leader looks along the line, yaw {lo:.1}..{hi:.1}°"
    );
}

#[test]
fn the_sweep_is_held_to_what_the_sway_limit_allows() {
    // the departure sweep of the test above, with the reference at 1 m/s and
    // the leader's sway limit 0.8 m/s: a fraction of 0.5 allows
    // asin(0.4 / 1.0) = 23.6° aside instead of the 45° half-width
    let s = departure_stretch(0.5);
    let out = fly_recording(&s);
    let (lo, hi) = leader_yaw_range(&out);
    assert!(
        lo < -15.0 && hi > 15.0 && lo > -28.0 && hi < 28.0,
        "a sweep within about ±23.6° expected, yaw spanned {lo:.1}..{hi:.1}°"
    );
    assert_eq!(out.summary.danger_entries, 0, "{:?}", out.summary);
    let mut bad = s.clone();
    bad.controller.scan_sway_fraction = -0.1;
    assert!(bad.validate().is_err());
}

/// The leader's yaw range (degrees) over the records with `from <= t < to`.
fn leader_yaw_range_between(out: &RunOutput, from: f64, to: f64) -> (f64, f64) {
    out.records
        .iter()
        .filter(|r| r.t >= from && r.t < to)
        .map(|r| r.vehicles[0].eta[4].to_degrees())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
            (lo.min(y), hi.max(y))
        })
}

#[test]
fn leader_sweeps_its_heading_while_a_track_is_lost_beyond_the_cap() {
    // one vehicle on a long line; a small obstacle 40 m beside it, in the
    // ±15° cone of a 300 m sonar until the leader is about 140 m short of it
    // (near 110 s), then out of view: its uncertainty passes the 15 m cap
    // 50 s later — still clear of the line, so no detour — and the leader
    // sweeps until it sees the obstacle again, unless `scan_lost_distance`
    // is 0
    let mut s = short_open_water();
    s.vehicles.truncate(1);
    s.zones.obstacle_danger = 5.0;
    s.sonar.range = 300.0;
    s.obstacles = vec![ObstacleConfig::fixed("O", [250.0, 40.0, -100.0], 2.0)];
    s.goal.position = [500.0, 0.0, -100.0];
    s.simulation.duration = 210.0;
    s.controller.scan_departure_distance = 0.0;
    s.controller.scan_distance = 0.0;
    s.sonar.pan_amplitude_deg = 0.0;
    let fly_seen = |s: &Scenario| {
        let mut f = build_formation(s, 3).unwrap();
        let mut w = IdealWorld::new(s, [0.0; 3]);
        let opts = RunOptions {
            record: true,
            ..RunOptions::default()
        };
        let out = run(s, &mut w, &mut f, &opts, &mut |_, _| {}).unwrap();
        let seen = f.agents()[0].tracks().iter().map(|tr| tr.last_seen);
        (out, seen.fold(f64::NEG_INFINITY, f64::max))
    };
    let (on, seen) = fly_seen(&s);
    assert_eq!(on.summary.danger_entries, 0, "{:?}", on.summary);
    let (lo, hi) = leader_yaw_range_between(&on, 0.0, 150.0);
    assert!(
        lo > -1.0 && hi < 1.0,
        "before the cap the leader looks along the line, yaw {lo:.1}..{hi:.1}°"
    );
    let (lo, hi) = leader_yaw_range_between(&on, 150.0, 210.0);
    assert!(
        hi - lo > 2.0,
        "a sweep expected once the track is lost, yaw spanned {lo:.1}..{hi:.1}°"
    );
    assert!(
        seen > 150.0,
        "the sweep re-acquires the obstacle (last seen {seen} s)"
    );
    let (lo, hi) = leader_yaw_range_between(&on, 200.0, 210.0);
    assert!(
        lo > -1.0 && hi < 1.0,
        "once it is seen again the sweep ends, yaw {lo:.1}..{hi:.1}°"
    );
    let mut off = s.clone();
    off.controller.scan_lost_distance = 0.0;
    let (out, seen) = fly_seen(&off);
    let (lo, hi) = leader_yaw_range(&out);
    assert!(
        lo > -1.0 && hi < 1.0,
        "without it the leader looks along the line, yaw {lo:.1}..{hi:.1}°"
    );
    assert!(seen < 150.0, "and never sees the obstacle again ({seen} s)");

    // a panning head keeps the obstacle in view until the leader has passed
    // it, with the hull along the line all the way
    let mut pan = off.clone();
    pan.sonar.pan_amplitude_deg = 90.0;
    pan.controller.scan_lost_distance = 80.0;
    let (out, seen) = fly_seen(&pan);
    assert_eq!(out.summary.danger_entries, 0, "{:?}", out.summary);
    let (lo, hi) = leader_yaw_range(&out);
    assert!(
        lo > -1.0 && hi < 1.0,
        "with a panning head the hull does not sweep, yaw {lo:.1}..{hi:.1}°"
    );
    assert!(
        seen > 200.0,
        "the head sees the obstacle beside the line ({seen} s)"
    );
}

#[test]
fn the_leaders_reference_changes_depth_no_faster_than_the_vertical_rate() {
    // a small obstacle on the line, and the way over it made cheap: the
    // leader's reference climbs, at most at `detour_vertical_rate`, while
    // across the line it may move at `detour_rate`
    let mut s = light(Scenario::paper());
    s.zones.obstacle_danger = 5.0;
    s.obstacles = vec![ObstacleConfig::fixed("O", [70.0, 0.0, -100.0], 2.0)];
    s.goal.position = [130.0, 0.0, -100.0];
    s.controller.detour_vertical_cost = 0.2;
    s.controller.detour_lateral_cost = 5.0;
    s.simulation.duration = 250.0;
    let out = fly_recording(&s);
    assert_eq!(out.summary.danger_entries, 0, "{:?}", out.summary);
    let dt = s.simulation.control_period;
    let c = &s.controller;
    let mut climb: f64 = 0.0;
    for w in out.records.windows(2) {
        let (a, b) = (w[0].vehicles[0].desired, w[1].vehicles[0].desired);
        // the line runs along x at constant depth and y = 0
        let dz = (b[2] - a[2]).abs();
        let dy = (b[1] - a[1]).abs();
        assert!(
            dz <= c.detour_vertical_rate * dt + 1e-9,
            "depth step {dz} at {}",
            w[1].t
        );
        assert!(
            dy <= c.detour_rate * dt + 1e-9,
            "lateral step {dy} at {}",
            w[1].t
        );
        climb = climb.max((b[2] + 100.0).abs());
    }
    // the way round was taken over the obstacle (not vacuous)
    assert!(climb > 8.0, "largest depth displacement {climb} m");
}

/// The leader's hull heading against the direction its reference moves in,
/// degrees: (largest difference, mean difference) over the periods where the
/// reference moved more than 0.3 m, after the first `settle` seconds.
fn heading_against_reference_motion(out: &RunOutput, settle: f64) -> (f64, f64) {
    let (mut worst, mut sum, mut n) = (0.0f64, 0.0, 0usize);
    for w in out.records.windows(2) {
        if w[1].t < settle {
            continue;
        }
        let (a, b) = (w[0].vehicles[0].desired, w[1].vehicles[0].desired);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        if dx.hypot(dy) < 0.3 {
            continue;
        }
        let psi = w[1].vehicles[0].eta[4];
        let d = wrap_angle(dy.atan2(dx) - psi);
        worst = worst.max(d.abs().to_degrees());
        sum += d.abs().to_degrees();
        n += 1;
    }
    (worst, sum / n.max(1) as f64)
}

/// An obstacle on the line with the way round to the right, one vehicle.
fn detour_alone() -> Scenario {
    let mut s = light(Scenario::paper());
    s.vehicles.truncate(1);
    s.obstacles = vec![ObstacleConfig::fixed("O", [90.0, 5.0, -100.0], 10.0)];
    s.goal.position = [200.0, 0.0, -100.0];
    s.simulation.duration = 260.0;
    s
}

#[test]
fn the_reference_follows_its_planned_detour_while_the_leader_keeps_up() {
    // with the heading taken from the reference's own velocity, the hull
    // points where the reference goes: the displacement advances along the
    // plan from the reference's progress, not from the leader's, so a
    // leader level with its reference does not see it stall beside a
    // velocity (and heading) that says it moves across the line
    let mut s = detour_alone();
    s.controller.heading_lookahead = 0.0;
    let out = fly_recording(&s);
    assert_eq!(out.summary.danger_entries, 0, "{:?}", out.summary);
    assert!(out.summary.goal_reached, "{:?}", out.summary);
    let lateral = out
        .records
        .iter()
        .map(|r| r.vehicles[0].desired[1].abs())
        .fold(0.0, f64::max);
    assert!(lateral > 20.0, "the reference went round ({lateral} m)");
    let (worst, mean) = heading_against_reference_motion(&out, 10.0);
    assert!(
        // (from the leader's progress, as before: mean 20.6°, worst 50.8°)
        mean < 8.0 && worst < 40.0,
        "hull heading against the reference's motion: mean {mean:.1}°, worst {worst:.1}°"
    );
}

#[test]
fn the_heading_looks_ahead_along_the_reference() {
    // the planned displacement is piecewise linear; looking 40 m ahead the
    // hull turns less in all than following each segment's direction
    // (173° against 211° on this build)
    let total_turn = |lookahead: f64| {
        let mut s = detour_alone();
        s.controller.heading_lookahead = lookahead;
        let out = fly_recording(&s);
        assert_eq!(out.summary.danger_entries, 0, "{:?}", out.summary);
        assert!(out.summary.goal_reached, "{:?}", out.summary);
        out.records
            .windows(2)
            .map(|w| {
                (w[1].vehicles[0].eta[4] - w[0].vehicles[0].eta[4])
                    .abs()
                    .to_degrees()
            })
            .sum::<f64>()
    };
    let (direct, ahead) = (total_turn(0.0), total_turn(40.0));
    assert!(
        ahead < 0.9 * direct,
        "total yaw change {ahead:.0}° looking ahead against {direct:.0}°"
    );
    let mut bad = detour_alone();
    bad.controller.heading_lookahead = -1.0;
    assert!(bad.validate().is_err());
}
