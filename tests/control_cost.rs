//! Each cost term (Eqs. 13–18), the prediction model (Eqs. 8–9) and the
//! adaptive window (Eq. 30) against hand-computed values; bad input to an
//! agent is an error and the last command is held.

use auv_formation::config::control::WindowRounding;
use auv_formation::config::{ControlConfig, Scenario, ZonesConfig};
use auv_formation::control::cost::{CostWeights, NeighborTerm, ObstacleTerm, Problem};
use auv_formation::control::window::adaptive_window;
use auv_formation::control::{Agent, Model, Observation, VehicleState};
use auv_formation::optim::{Bounds, Limits, Optimizer, Rng, SolveReport};

fn model() -> Model {
    Model {
        dt: 0.5,
        nu_min: [-1.5, -0.8, -0.8, -0.1, -0.35],
        nu_max: [1.5, 0.8, 0.8, 0.1, 0.35],
    }
}

fn problem() -> Problem {
    let c = ControlConfig {
        wp: [1.0, 2.0, 3.0],
        q: [1.0, 1.0, 1.0, 1.0, 1.0],
        attitude_weight: [0.0, 0.0],
        r: [1.0; 5],
        barrier_weight: 0.0,
        saturation_weight: 0.0,
        ..ControlConfig::default()
    };
    Problem::new(CostWeights::new(&c, &ZonesConfig::default()), model())
}

#[test]
fn model_step_hand_computed() {
    let m = model();
    let mut s = VehicleState {
        eta: [0.0, 0.0, -100.0, 0.0, 0.0],
        nu: [1.0, 0.0, 0.0, 0.0, 0.0],
    };
    // u̇ = 0.2, ẇ = 0.2 (w up), ṙ = 0.1: ν(1) = (1.1, 0, 0.1, 0, 0.05)
    let rate = m.step(&mut s, &[0.2, 0.0, 0.2, 0.0, 0.1]);
    assert!((s.nu[0] - 1.1).abs() < 1e-12);
    assert!((s.nu[2] - 0.1).abs() < 1e-12);
    assert!((s.nu[4] - 0.05).abs() < 1e-12);
    // η(1) = η(0) + T C(η(0)) ν(1), ψ(0) = 0
    assert!((s.eta[0] - 0.55).abs() < 1e-12);
    assert!((s.eta[2] - (-100.0 + 0.05)).abs() < 1e-12);
    assert!((s.eta[4] - 0.025).abs() < 1e-12);
    assert!((rate[0] - 1.1).abs() < 1e-12);
    // saturation: surge cannot pass 1.5
    let mut s = VehicleState {
        eta: [0.0; 5],
        nu: [1.45, 0.0, 0.0, 0.0, 0.0],
    };
    let (_, excess) = m.step_excess(&mut s, &[0.3, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!(s.nu[0], 1.5);
    assert!((excess - 0.1f64 * 0.1).abs() < 1e-12);
}

#[test]
fn j1_j2_j4_j5_hand_computed() {
    let mut p = problem();
    p.p = 1;
    p.start = VehicleState {
        eta: [0.0, 0.0, -100.0, 0.0, 0.0],
        nu: [1.0, 0.0, 0.0, 0.0, 0.0],
    };
    p.correction = [0.1, 0.0, 0.0];
    p.ref_pos[0] = [1.0, 1.0, -100.0];
    p.ref_vel[0] = [1.0, 0.0, 0.0, 0.0, 0.0];
    let u = [0.2, 0.0, 0.0, 0.0, 0.4];
    let t = p.terms(&u);
    // ν(1) = (1.1, 0, 0, 0, 0.2); x = 0.55 + 0.1 (correction); ψ = 0.1
    let ex = 0.65 - 1.0;
    let j1 = 1.0 * ex * ex + 2.0 * 1.0 * 1.0;
    assert!((t.j1 - j1).abs() < 1e-12, "{} vs {j1}", t.j1);
    // J2: ẋ error 0.1, r error 0.2
    let j2 = 0.1f64.powi(2) + 0.2f64.powi(2);
    assert!((t.j2 - j2).abs() < 1e-12, "{} vs {j2}", t.j2);
    // J4: |Δψ| = 0.1, P = 1
    assert!((t.j4 - 0.1).abs() < 1e-12);
    // J5 = 0.04 + 0.16
    assert!((t.j5 - 0.2).abs() < 1e-12);
    assert_eq!(t.j3, 0.0);
    assert_eq!(t.violation, 0.0);
    let w = &p.weights;
    let total = w.lambda[0] * j1 + w.lambda[1] * j2 + w.lambda[3] * 0.1 + w.lambda[4] * 0.2;
    assert!((p.cost(&u) - total).abs() < 1e-12);
    // P = 2: J4 averages over the window
    p.p = 2;
    p.ref_pos[1] = [1.0, 1.0, -100.0];
    p.ref_vel[1] = [1.0, 0.0, 0.0, 0.0, 0.0];
    let u2 = [0.2, 0.0, 0.0, 0.0, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0];
    let t = p.terms(&u2);
    // second step: r stays 0.2, ψ 0.1 → 0.2; J4 = (0.1 + 0.1)/2
    assert!((t.j4 - 0.1).abs() < 1e-12, "{}", t.j4);
    assert!((t.j5 - 0.2).abs() < 1e-12);
}

#[test]
fn j3_and_hard_constraint_hand_computed() {
    let mut p = problem();
    p.p = 1;
    p.start = VehicleState {
        eta: [0.0, 0.0, -100.0, 0.0, 0.0],
        nu: [0.0; 5],
    };
    p.ref_pos[0] = [0.0, 0.0, -100.0];
    // obstacle radius 10 at 40 m: inside the warning zone (10 + 50), outside danger (30)
    p.obstacles.push(ObstacleTerm {
        center: [40.0, 0.0, -100.0],
        velocity: [0.0; 3],
        radius: 10.0,
        margin: 0.0,
    });
    let u = [0.0; 5];
    let t = p.terms(&u);
    let g2 = 0.005;
    let eps = 1e-6;
    assert!((t.j3 - 1.0 / (1600.0 * g2 + eps)).abs() < 1e-12, "{}", t.j3);
    assert_eq!(t.violation, 0.0);
    // move it to 25 m: inside the danger zone (30 m): κ with g1 and a violation of 5 m
    p.obstacles[0].center = [25.0, 0.0, -100.0];
    let t = p.terms(&u);
    assert!((t.j3 - 1.0 / (625.0 * 0.0005 + eps)).abs() < 1e-9);
    assert!((t.violation - 5.0).abs() < 1e-12);
    let w = p.weights;
    assert!(p.cost(&u) >= w.violation_penalty * 6.0);
    // braking reserve: closing at 1 m/s with a_b = 0.2 needs 2.5 m more
    p.obstacles[0].center = [33.0, 0.0, -100.0];
    p.start.nu = [1.0, 0.0, 0.0, 0.0, 0.0];
    let t = p.terms(&u);
    // the vehicle is at 0.5 m after one step: d = 32.5, needs 30 + 2.5
    assert!(t.violation.abs() < 1e-12, "{}", t.violation);
    p.obstacles[0].center = [32.9, 0.0, -100.0];
    let t = p.terms(&u);
    assert!((t.violation - 0.1).abs() < 1e-9, "{}", t.violation);
    // another vehicle 4 m away: inside its danger zone (5 m) + margin 1 m
    p.obstacles.clear();
    p.start.nu = [0.0; 5];
    let mut n = NeighborTerm {
        positions: [[0.0; 3]; auv_formation::config::control::MAX_WINDOW],
        velocities: [[0.0; 3]; auv_formation::config::control::MAX_WINDOW],
        margin: 1.0,
        band_weight: 1.0,
    };
    n.positions[0] = [4.0, 0.0, -100.0];
    p.neighbors.push(n);
    let t = p.terms(&u);
    assert!((t.j3 - 1.0 / (16.0 * 0.0005 + eps)).abs() < 1e-9);
    assert!((t.violation - 2.0).abs() < 1e-12);
    // braking reserve for a neighbour too, from its broadcast velocity:
    // 8 m away closing at 1 m/s needs 5 + 1 + 1²/(2·0.2) = 8.5 m
    p.neighbors[0].positions[0] = [8.0, 0.0, -100.0];
    p.neighbors[0].velocities[0] = [-1.0, 0.0, 0.0];
    let t = p.terms(&u);
    assert!((t.violation - 0.5).abs() < 1e-9, "{}", t.violation);
    // 10 m away it has 1.5 m to spare
    p.neighbors[0].positions[0] = [10.0, 0.0, -100.0];
    assert_eq!(p.terms(&u).violation, 0.0);
    // moving away (or stale: velocity 0) it needs no reserve at 8 m
    p.neighbors[0].positions[0] = [8.0, 0.0, -100.0];
    p.neighbors[0].velocities[0] = [1.0, 0.0, 0.0];
    assert_eq!(p.terms(&u).violation, 0.0);
    p.neighbors[0].velocities[0] = [0.0; 3];
    assert_eq!(p.terms(&u).violation, 0.0);
    // non-finite plans are the worst
    assert_eq!(p.cost(&[f64::NAN, 0.0, 0.0, 0.0, 0.0]), f64::INFINITY);
}

#[test]
fn adaptive_window_hand_computed() {
    let r = WindowRounding::Ceil;
    assert_eq!(adaptive_window([], 50.0, 20.0, 6, r), 1);
    assert_eq!(adaptive_window([45.0], 50.0, 20.0, 6, r), 3); // 1 + 1.11
    assert_eq!(adaptive_window([25.0], 50.0, 20.0, 6, r), 3); // 1 + 2
    assert_eq!(adaptive_window([10.0], 50.0, 20.0, 6, r), 4); // 1 + 2.5
    assert_eq!(adaptive_window([10.0, 49.0, 70.0], 50.0, 20.0, 6, r), 5); // 1 + 2.5 + 1.02
    assert_eq!(adaptive_window([10.0, 10.0, 10.0], 50.0, 20.0, 6, r), 6);
}

/// An optimizer that returns the warm start (for state-machine tests).
struct Echo {
    b: Bounds,
    x: Vec<f64>,
}
impl Optimizer for Echo {
    fn name(&self) -> &'static str {
        "echo"
    }
    fn bounds(&self) -> &Bounds {
        &self.b
    }
    fn solve(
        &mut self,
        f: &mut dyn auv_formation::optim::Objective,
        _l: &Limits,
        _r: &mut Rng,
        w: Option<&[f64]>,
    ) -> auv_formation::Result<SolveReport> {
        self.x = w.map(|w| w.to_vec()).unwrap_or(vec![0.0; self.b.dim()]);
        self.x[0] = 0.1;
        Ok(SolveReport {
            best_cost: f.eval(&self.x),
            generations: 1,
            evaluations: 1,
            elapsed: std::time::Duration::ZERO,
            status: auv_formation::optim::ExitStatus::MaxGenerations,
        })
    }
    fn best_x(&self) -> &[f64] {
        &self.x
    }
}

/// Vehicle `index`'s agent of `s`, solving with [`Echo`].
fn echo_agent(s: &Scenario, index: usize) -> auv_formation::Result<Agent> {
    let mut make = |b: &Bounds| -> auv_formation::Result<Box<dyn Optimizer>> {
        Ok(Box::new(Echo {
            b: b.clone(),
            x: vec![0.0; b.dim()],
        }))
    };
    Agent::new(s, index, &mut make, Limits::generations(1), 1)
}

#[test]
fn bad_input_is_an_error_and_the_command_is_held() {
    let s = Scenario::paper();
    let mut a = echo_agent(&s, 0).unwrap();
    assert!(a.solve(&[]).is_err(), "solve before observe");
    let good = VehicleState {
        eta: [0.0, 0.0, -100.0, 0.0, 0.0],
        nu: [0.0; 5],
    };
    a.observe(0.0, good, &[]).unwrap();
    a.solve(&[]).unwrap();
    let cmd = a.command();
    assert_eq!(cmd[0], 0.1);
    let mut bad = good;
    bad.nu[2] = f64::NAN;
    assert!(a.observe(0.5, bad, &[]).is_err());
    assert!(a.observe(f64::NAN, good, &[]).is_err());
    assert_eq!(a.command(), cmd);
    // NaN contacts are ignored, backwards time is rejected
    let c = [Observation {
        position: [f64::NAN, 0.0, 0.0],
        radius: 5.0,
    }];
    a.observe(0.5, good, &c).unwrap();
    assert!(a.tracks().is_empty());
    assert!(a.observe(0.25, good, &[]).is_err());
    assert!(echo_agent(&s, 99).is_err());
}

#[test]
fn observe_ahead_plans_from_the_state_predicted_at_the_lead() {
    let s = Scenario::paper();
    let agent = || echo_agent(&s, 0).unwrap();
    let (mut a, mut b, mut c) = (agent(), agent(), agent());
    let x0 = VehicleState {
        eta: [0.0, 0.0, -100.0, 0.0, 0.3],
        nu: [1.0, 0.1, 0.0, 0.0, 0.05],
    };
    for ag in [&mut a, &mut b, &mut c] {
        ag.observe(0.0, x0, &[]).unwrap();
        ag.solve(&[]).unwrap();
    }
    let cmd = a.command();
    assert_ne!(cmd, [0.0; 5]);
    // measured at 0.5, the command applies at 0.5 + 0.5: the plan starts
    // from one model period under the held command
    let x1 = VehicleState {
        eta: [0.5, 0.05, -100.0, 0.0, 0.32],
        nu: [1.02, 0.1, 0.0, 0.0, 0.05],
    };
    a.observe_ahead(0.5, x1, &[], 0.5).unwrap();
    let mut expect = x1;
    Model {
        dt: 0.5,
        ..*a.model()
    }
    .step(&mut expect, &cmd);
    let bc = a.broadcast();
    assert_eq!(bc.state, expect);
    assert_eq!(bc.time, 1.0);
    // lead 0 is observe exactly
    b.observe_ahead(0.5, x1, &[], 0.0).unwrap();
    c.observe(0.5, x1, &[]).unwrap();
    assert_eq!(b.broadcast(), c.broadcast());
    assert_eq!(b.solve(&[]).unwrap().cost, c.solve(&[]).unwrap().cost);
    assert_eq!(b.command(), c.command());
    // the next measurement may come at the predicted instant itself
    a.solve(&[]).unwrap();
    a.observe_ahead(1.0, x1, &[], 0.5).unwrap();
    // a lead outside 0..=T or not finite is refused, the state is kept
    let before = a.broadcast();
    for bad in [-0.1, 0.6, f64::NAN, f64::INFINITY] {
        assert!(a.observe_ahead(1.5, x1, &[], bad).is_err(), "lead {bad}");
    }
    assert_eq!(a.broadcast(), before);
}

#[test]
fn the_optimizer_objective_is_the_cost_bit_for_bit_when_the_start_changes() {
    use auv_formation::optim::Objective;
    let mut p = problem();
    p.p = 3;
    p.obstacles.push(ObstacleTerm {
        center: [20.0, 5.0, -100.0],
        velocity: [0.1, -0.2, 0.0],
        radius: 10.0,
        margin: 1.0,
    });
    let plans: [[f64; 15]; 2] = [
        [
            0.1, 0.0, -0.2, 0.01, 0.05, 0.3, 0.1, 0.0, -0.02, 0.1, -0.3, 0.2, 0.1, 0.0, -0.1,
        ],
        [
            -0.2, 0.3, 0.1, -0.05, 0.2, 0.0, -0.1, 0.2, 0.03, -0.2, 0.1, 0.0, -0.3, 0.05, 0.3,
        ],
    ];
    // the objective caches the start pose's trigonometry: every change of
    // the start (pitch, yaw or both) must be seen
    for (theta, psi) in [(0.0, 0.0), (0.0, 1.1), (0.2, 1.1), (0.2, -2.5), (0.0, 0.0)] {
        p.start = VehicleState {
            eta: [1.0, 2.0, -100.0, theta, psi],
            nu: [1.0, 0.1, 0.0, 0.0, 0.02],
        };
        for u in &plans {
            assert_eq!(
                p.eval(u).to_bits(),
                p.cost(u).to_bits(),
                "θ {theta} ψ {psi}"
            );
        }
    }
    let bad = [f64::NAN; 15];
    assert_eq!(p.eval(&bad), f64::INFINITY);
}

#[test]
fn dropping_unreachable_neighbors_changes_no_cost_by_a_bit() {
    let mut p = problem();
    p.p = 4;
    p.start = VehicleState {
        eta: [0.0, 0.0, -100.0, 0.0, 0.3],
        nu: [1.2, 0.0, 0.0, 0.0, 0.0],
    };
    let at = |x: f64, y: f64| NeighborTerm {
        positions: [[x, y, -100.0]; auv_formation::config::control::MAX_WINDOW],
        velocities: [[0.0; 3]; auv_formation::config::control::MAX_WINDOW],
        margin: 1.0,
        band_weight: 1.0,
    };
    // 14 m away (within reach: warning 10 m, danger 5 + 1 + band 5, plus
    // up to 2.5·2 m of travel), 40 m away (out of reach)
    p.neighbors = vec![at(10.0, 10.0), at(0.0, 40.0), at(-12.0, 3.0)];
    // 25 m ahead and closing at 1.5 m/s: its braking reserve keeps it in reach
    let mut closing = at(25.0, 0.0);
    closing.velocities = [[-1.5, 0.0, 0.0]; auv_formation::config::control::MAX_WINDOW];
    p.neighbors.push(closing);
    let mut rng = auv_formation::optim::rng_from_seed(7);
    let plans: Vec<Vec<f64>> = (0..200)
        .map(|_| {
            (0..20)
                .map(|_| 0.6 * auv_formation::optim::common::unif(&mut rng) - 0.3)
                .collect()
        })
        .collect();
    let before: Vec<u64> = plans.iter().map(|u| p.cost(u).to_bits()).collect();
    p.drop_unreachable_neighbors();
    assert_eq!(
        p.neighbors.len(),
        3,
        "the 40 m neighbour goes, the others stay"
    );
    assert_eq!(p.neighbors[2].positions[0], [25.0, 0.0, -100.0]);
    let after: Vec<u64> = plans.iter().map(|u| p.cost(u).to_bits()).collect();
    assert_eq!(before, after);
}

/// The obstacle and vehicle terms (J3, the constraint's violation, the band)
/// as the plain formulas of the module documentation, a square root for
/// every pair: the reference the cost's shortcut must match bit for bit.
fn zone_terms_reference(p: &Problem, u: &[f64]) -> (f64, f64, f64) {
    let w = &p.weights;
    let [g1, g2, eps] = w.g;
    let [od, ow] = w.obstacle_zones;
    let [vd, vw] = w.vehicle_zones;
    let [ob, vb] = w.bands;
    let inv2a = 0.5 / w.braking_decel;
    let brake = |rate: &[f64], v: [f64; 3], dx: [f64; 3], d: f64| {
        let c = if d > 1e-9 {
            ((rate[0] - v[0]) * dx[0] + (rate[1] - v[1]) * dx[1] + (rate[2] - v[2]) * dx[2]) / d
        } else {
            0.0
        };
        if c > 0.0 {
            c * c * inv2a
        } else {
            0.0
        }
    };
    let (mut j3, mut violation, mut barrier) = (0.0, 0.0, 0.0);
    let mut s = p.start;
    for j in 0..p.p {
        let (rate, _) = p.model.step_excess(&mut s, &u[5 * j..5 * j + 5]);
        let y = [
            s.eta[0] + p.correction[0],
            s.eta[1] + p.correction[1],
            s.eta[2] + p.correction[2],
        ];
        let tj = p.model.dt * (j + 1) as f64;
        for o in &p.obstacles {
            let c = [
                o.center[0] + o.velocity[0] * tj,
                o.center[1] + o.velocity[1] * tj,
                o.center[2] + o.velocity[2] * tj,
            ];
            let dx = [c[0] - y[0], c[1] - y[1], c[2] - y[2]];
            let d2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
            let d = d2.sqrt();
            if d < o.radius + od {
                j3 += 1.0 / (d2 * g1 + eps);
            } else if d < o.radius + ow {
                j3 += 1.0 / (d2 * g2 + eps);
            }
            let clearance = d - (o.radius + od + o.margin + brake(&rate, o.velocity, dx, d));
            if clearance < 0.0 {
                violation -= clearance;
            }
            if clearance < ob {
                let h = 1.0 - clearance / ob;
                barrier += h * h;
            }
        }
        for n in &p.neighbors {
            let q = &n.positions[j];
            let dx = [q[0] - y[0], q[1] - y[1], q[2] - y[2]];
            let d2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
            let d = d2.sqrt();
            if d < vd {
                j3 += 1.0 / (d2 * g1 + eps);
            } else if d < vw {
                j3 += 1.0 / (d2 * g2 + eps);
            }
            let clearance = d - (vd + n.margin + brake(&rate, n.velocities[j], dx, d));
            if clearance < 0.0 {
                violation -= clearance;
            }
            if clearance < vb {
                let h = 1.0 - clearance / vb;
                barrier += n.band_weight * h * h;
            }
        }
    }
    (j3, violation, barrier)
}

#[test]
fn the_zone_terms_skip_no_bit_of_the_plain_formulas() {
    // obstacles and neighbours from inside the danger zone to beyond the
    // warning zone, moving and still, some exactly on a zone's boundary
    // (where a square-root shortcut could round the other way)
    let mut p = problem();
    p.weights.barrier_weight = 5.0;
    p.p = 4;
    p.start = VehicleState {
        eta: [0.0, 0.0, -100.0, 0.05, 0.3],
        nu: [1.2, 0.1, 0.0, 0.0, 0.05],
    };
    let mw = auv_formation::config::control::MAX_WINDOW;
    for (k, x) in [12.0, 29.0, 30.0, 35.5, 41.0, 47.0, 59.9, 60.0, 66.0, 75.0]
        .into_iter()
        .enumerate()
    {
        let v = if k % 2 == 0 {
            [0.0; 3]
        } else {
            [-0.5, 0.2, 0.1]
        };
        let a = 0.4 * k as f64;
        p.obstacles.push(ObstacleTerm {
            center: [x * a.cos(), x * a.sin(), -100.0 + (k as f64 - 5.0)],
            velocity: v,
            radius: 10.0,
            margin: 0.25 * k as f64,
        });
    }
    for (k, x) in [3.0, 5.0, 7.5, 10.0, 12.0, 16.0, 25.0]
        .into_iter()
        .enumerate()
    {
        let a = 1.0 + 0.7 * k as f64;
        p.neighbors.push(NeighborTerm {
            positions: [[x * a.cos(), x * a.sin(), -100.0];
                auv_formation::config::control::MAX_WINDOW],
            velocities: [[0.3 * (k as f64 - 3.0), 0.0, 0.0];
                auv_formation::config::control::MAX_WINDOW],
            margin: 1.0,
            band_weight: if k == 0 { 0.0 } else { 1.0 },
        });
    }
    assert_eq!(p.neighbors[0].positions.len(), mw);
    let mut rng = auv_formation::optim::rng_from_seed(11);
    let mut counted = [0usize; 3];
    for _ in 0..500 {
        let u: Vec<f64> = (0..20)
            .map(|_| 0.8 * auv_formation::optim::common::unif(&mut rng) - 0.4)
            .collect();
        let t = p.terms(&u);
        let (j3, violation, barrier) = zone_terms_reference(&p, &u);
        assert_eq!(
            (t.j3.to_bits(), t.violation.to_bits(), t.barrier.to_bits()),
            (j3.to_bits(), violation.to_bits(), barrier.to_bits()),
            "{u:?}"
        );
        counted[0] += usize::from(j3 > 0.0);
        counted[1] += usize::from(violation > 0.0);
        counted[2] += usize::from(barrier > 0.0);
    }
    // every kind of term was exercised
    assert!(counted.iter().all(|&c| c > 0), "{counted:?}");
}
