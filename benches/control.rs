//! One control period of one agent (P = 1, 2 and adaptive with the paper's
//! four obstacles in view: MLoTFWA, 50 sparks, 50 generations) and of the
//! whole formation of five.

use auv_formation::config::control::WindowMode;
use auv_formation::config::Scenario;
use auv_formation::control::{Observation, VehicleState};
use auv_formation::sim::build_formation;
use criterion::{criterion_group, criterion_main, Criterion};

/// A leader at the origin heading +x with the four obstacles of Table 4
/// moved into its warning area.
fn setup(window: Option<usize>) -> (Scenario, Vec<Observation>) {
    let mut s = Scenario::paper();
    match window {
        Some(p) => {
            s.controller.window = WindowMode::Fixed;
            s.controller.fixed_window = p;
        }
        None => s.controller.window = WindowMode::Adaptive,
    }
    let obs = vec![
        Observation {
            position: [60.0, 0.0, -100.0],
            radius: 15.0,
        },
        Observation {
            position: [75.0, 25.0, -80.0],
            radius: 22.0,
        },
        Observation {
            position: [70.0, -35.0, -100.0],
            radius: 20.0,
        },
        Observation {
            position: [95.0, 10.0, -110.0],
            radius: 30.0,
        },
    ];
    (s, obs)
}

fn state(s: &Scenario, i: usize) -> VehicleState {
    let v = &s.vehicles[i];
    VehicleState {
        eta: [v.position[0], v.position[1], v.position[2], 0.0, 0.0],
        nu: [1.0, 0.0, 0.0, 0.0, 0.0],
    }
}

fn one_agent(c: &mut Criterion) {
    for (name, w) in [("P1", Some(1)), ("P2", Some(2)), ("adaptive", None)] {
        let (s, obs) = setup(w);
        let mut f = build_formation(&s, 1).unwrap();
        let mut t = 0.0;
        c.bench_function(&format!("agent_period_{name}_4_obstacles"), |b| {
            b.iter(|| {
                t += 0.5;
                for i in 0..s.vehicles.len() {
                    f.observe(i, t, state(&s, i), &obs).unwrap();
                }
                f.step_one(0).unwrap();
            })
        });
    }
}

fn formation(c: &mut Criterion) {
    let (s, obs) = setup(None);
    let mut f = build_formation(&s, 1).unwrap();
    let mut t = 0.0;
    c.bench_function("formation_period_5_agents_adaptive_4_obstacles", |b| {
        b.iter(|| {
            t += 0.5;
            for i in 0..s.vehicles.len() {
                f.observe(i, t, state(&s, i), &obs).unwrap();
            }
            f.step().unwrap();
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30);
    targets = one_agent, formation
}
criterion_main!(benches);
