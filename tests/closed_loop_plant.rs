//! A short closed loop on the rigid-body plant: deterministic for a seed and
//! independent of the number of threads.

use auv_formation::config::Scenario;
use auv_formation::metrics::Summary;
use auv_formation::sim::{build_formation, run, OceanWorld, RunOptions};

fn fly(s: &Scenario, threads: usize) -> Summary {
    let mut f = build_formation(s, s.seed).unwrap();
    f.set_threads(threads);
    let mut w = OceanWorld::new(s).unwrap();
    let opts = RunOptions {
        duration: Some(15.0),
        ..RunOptions::default()
    };
    let mut m = run(s, &mut w, &mut f, &opts, &mut |_, _| {})
        .unwrap()
        .summary;
    m.tc_mean = 0.0;
    m.tc_max = 0.0;
    m.tc_mean_per_vehicle.clear();
    m.tc_max_per_vehicle.clear();
    m.tc_wall_mean = 0.0;
    m.tc_wall_max = 0.0;
    m
}

#[test]
fn plant_loop_is_deterministic() {
    let mut s = Scenario::paper();
    s.optimizer.generations = 10;
    s.optimizer.sparks = 20;
    s.seed = 4;
    let a = fly(&s, 1);
    assert_eq!(a, fly(&s, 1));
    assert_eq!(a, fly(&s, 2));
    assert_eq!(a.danger_entries, 0);
    assert_eq!(a.failed_solves, 0);
}
