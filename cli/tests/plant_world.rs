//! The environment over long runs: current and obstacles stay inside their
//! bounds, random streams are independent per element, and the same seed
//! gives a bitwise-identical CSV while another seed does not.

use auv_formation::config::{CurrentKind, ObstacleMotion, Scenario};
use auv_formation::plant::Ocean;
use auv_formation_cli::plant::run_plant;

/// The paper's world without vehicles' influence (they do not affect it),
/// one vehicle to keep the run cheap.
fn world(seed: u64) -> Scenario {
    let mut s = Scenario {
        seed,
        ..Scenario::default()
    };
    s.vehicles.truncate(1);
    s
}

#[test]
fn current_stays_within_bounds_and_rate_limits() {
    for (range, dir, speed) in [
        ([0.0, 0.3], [35.0, 55.0], 0.15),
        ([0.3, 0.6], [0.0, 90.0], 0.45),
    ] {
        let mut s = world(7);
        s.current.kind = CurrentKind::GaussMarkov;
        s.current.speed_range = range;
        s.current.direction_range_deg = dir;
        s.current.speed = speed;
        s.current.direction_deg = 45.0;
        // lively noise so that the bounds are actually reached
        s.current.speed_noise = 0.05;
        s.current.direction_noise_deg = 4.0;
        let mut o = Ocean::new(&s).unwrap();
        let (mut s0, mut d0) = o.current_speed_direction();
        let dt = 0.5;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for _ in 0..4000 {
            o.advance(dt).unwrap();
            let (sp, di) = o.current_speed_direction();
            assert!(
                sp >= range[0] - 1e-12 && sp <= range[1] + 1e-12,
                "speed {sp}"
            );
            let (dl, dh) = (dir[0].to_radians(), dir[1].to_radians());
            assert!(di >= dl - 1e-12 && di <= dh + 1e-12, "direction {di}");
            assert!((sp - s0).abs() <= s.current.max_accel * dt + 1e-12);
            assert!((di - d0).abs() <= s.current.max_turn_rate_deg.to_radians() * dt + 1e-12);
            let c = o.current();
            assert!((c[0].hypot(c[1]) - sp).abs() < 1e-12 && c[2] == 0.0);
            lo = lo.min(sp);
            hi = hi.max(sp);
            (s0, d0) = (sp, di);
        }
        assert!(hi - lo > 0.05, "the process should wander: [{lo}, {hi}]");
    }
}

#[test]
fn obstacles_stay_within_speed_bounds() {
    let mut s = world(3);
    for o in &mut s.obstacles {
        o.accel_std = 0.05;
    }
    let mut o = Ocean::new(&s).unwrap();
    let mut prev: Vec<[f64; 3]> = o.obstacles().iter().map(|x| x.center).collect();
    let dt = 0.5;
    let mut fastest = 0.0f64;
    for _ in 0..4000 {
        o.advance(dt).unwrap();
        for (k, ob) in o.obstacles().iter().enumerate() {
            let v = ob.velocity;
            let h = v[0].hypot(v[1]);
            assert!(h <= 0.3 + 1e-12, "horizontal {h}");
            assert!(v[2].abs() <= 0.03 + 1e-12, "vertical {}", v[2]);
            let d = [
                ob.center[0] - prev[k][0],
                ob.center[1] - prev[k][1],
                ob.center[2] - prev[k][2],
            ];
            assert!(d[0].hypot(d[1]) <= 0.3 * dt + 1e-9);
            assert!(d[2].abs() <= 0.03 * dt + 1e-9);
            prev[k] = ob.center;
            fastest = fastest.max(h);
        }
    }
    assert!(fastest > 0.2, "the walk should use its range: {fastest}");
    // static obstacles do not move
    let mut s = world(3);
    s.obstacles[0].motion = ObstacleMotion::Static;
    let mut o = Ocean::new(&s).unwrap();
    o.advance(100.0).unwrap();
    assert_eq!(o.obstacles()[0].center, s.obstacles[0].center);
}

#[test]
fn streams_are_independent_per_element() {
    let a = world(11);
    let mut b = world(11);
    b.obstacles.pop();
    let (mut oa, mut ob) = (Ocean::new(&a).unwrap(), Ocean::new(&b).unwrap());
    for _ in 0..200 {
        oa.advance(0.5).unwrap();
        ob.advance(0.5).unwrap();
        assert_eq!(oa.current(), ob.current());
        for k in 0..3 {
            assert_eq!(oa.obstacles()[k], ob.obstacles()[k]);
        }
    }
    let mut c = world(12);
    c.obstacles.pop();
    let mut oc = Ocean::new(&c).unwrap();
    oc.advance(100.0).unwrap();
    assert_ne!(oc.current(), ob.current());
}

#[test]
fn same_seed_same_csv_other_seed_different() {
    let dir = tempfile::tempdir().unwrap();
    let s = Scenario::default();
    let cmd = [0.1, 0.0, 0.0, 0.0, 0.01];
    let run = |seed: u64, name: &str| {
        let mut sc = s.clone();
        sc.seed = seed;
        let p = run_plant(&sc, cmd, 30.0, 0.5, &dir.path().join(name)).unwrap();
        std::fs::read(p).unwrap()
    };
    let a = run(5, "a");
    let b = run(5, "b");
    let c = run(6, "c");
    assert_eq!(a, b);
    assert_ne!(a, c);
    let text = String::from_utf8(a).unwrap();
    assert!(text.starts_with("t,vehicle,x,y,z,theta,psi,u,v,w,q,r,"));
    // 61 instants × 5 vehicles + header
    assert_eq!(text.lines().count(), 61 * 5 + 1);
}

#[test]
fn random_walks_keep_clear_of_the_goal() {
    // Every obstacle starts beside the goal heading straight for it, with a
    // lively walk; the keep-out must turn each one back, while the walk
    // without it drives into the goal.
    let world_with = |clearance: f64| {
        let mut s = world(5);
        s.goal.obstacle_clearance = clearance;
        let g = s.goal.position;
        for (k, o) in s.obstacles.iter_mut().enumerate() {
            let a = k as f64 * 1.7;
            let d = o.radius + 30.0;
            o.center = [g[0] + d * a.cos(), g[1] + d * a.sin(), g[2]];
            o.velocity = [-0.29 * a.cos(), -0.29 * a.sin(), 0.0];
            o.accel_std = 0.05;
        }
        s
    };
    let (s, s0) = (world_with(25.0), world_with(0.0));
    let g = s.goal.position;
    let mut kept = Ocean::new(&s).unwrap();
    let mut free = Ocean::new(&s0).unwrap();
    let h = s.simulation.plant_step;
    let mut diverged = vec![false; s.obstacles.len()];
    let mut nearest_free = f64::INFINITY;
    for _ in 0..2000 {
        kept.advance(0.5).unwrap();
        free.advance(0.5).unwrap();
        for (k, (a, b)) in kept.obstacles().iter().zip(free.obstacles()).enumerate() {
            let d = (a.center[0] - g[0]).hypot(a.center[1] - g[1]);
            // one node's travel inward at most before it turns
            assert!(
                d >= a.radius + 25.0 - 0.3 * h - 1e-9,
                "obstacle {k} at {d} m from the goal's line"
            );
            assert!(a.velocity[0].hypot(a.velocity[1]) <= 0.3 + 1e-12);
            assert!(a.velocity[2].abs() <= 0.03 + 1e-12);
            let db = (b.center[0] - g[0]).hypot(b.center[1] - g[1]) - b.radius;
            nearest_free = nearest_free.min(db);
            // the walk is turned (no extra draw: identical until it is)
            if a != b {
                diverged[k] = true;
            }
        }
    }
    assert!(diverged.iter().all(|&d| d), "every walk should have turned");
    assert!(
        nearest_free < 5.0,
        "without the keep-out they reach the goal: {nearest_free}"
    );
    // a negative clearance is refused
    let mut bad = world(5);
    bad.goal.obstacle_clearance = -1.0;
    assert!(bad.validate().is_err());
}
