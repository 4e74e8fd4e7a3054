//! The optimizer contract, for every algorithm: bounds never violated, same
//! seed → identical report, every exit status reachable, limits never exceeded,
//! input errors, non-finite objective values.

use auv_formation::config::optimizer::OptimizerConfig;
use auv_formation::optim::{
    build, rng_from_seed, Algorithm, Bounds, ExitStatus, Limits, Optimizer,
};
use proptest::prelude::*;
use std::time::Duration;

fn small_config() -> OptimizerConfig {
    // Small populations keep the debug-mode tests fast.
    OptimizerConfig {
        sparks: 20,
        gaussian_init: 10.0,
        gaussian_final: 5.0,
        fwa_gaussian_sparks: 5,
        ..OptimizerConfig::default()
    }
}

fn make(alg: Algorithm, bounds: Bounds) -> Box<dyn Optimizer> {
    let mut cfg = small_config();
    if !alg.is_fireworks() {
        cfg.population = Some(10);
    }
    build(alg, bounds, &cfg).unwrap()
}

fn sphere(x: &[f64]) -> f64 {
    x.iter().map(|v| (v - 0.3) * (v - 0.3)).sum()
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 24,
        // pinned: the same cases on every run (see docs/reliability.md)
        rng_seed: proptest::test_runner::RngSeed::Fixed(2577),
        ..ProptestConfig::default()
    })]

    #[test]
    fn every_evaluated_point_lies_in_the_box(
        dim in 1usize..7,
        seed in any::<u64>(),
        lo in prop::collection::vec(-100.0f64..100.0, 7),
        width in prop::collection::vec(0.0f64..50.0, 7),
        alg in 0usize..5,
    ) {
        let lower: Vec<f64> = lo[..dim].to_vec();
        let upper: Vec<f64> = lower.iter().zip(&width).map(|(l, w)| l + w).collect();
        let bounds = Bounds::new(lower, upper).unwrap();
        let mut opt = make(Algorithm::ALL[alg], bounds.clone());
        let mut outside = 0usize;
        let b2 = bounds.clone();
        let mut f = |x: &[f64]| {
            if !b2.contains(x) {
                outside += 1;
            }
            x.iter().map(|v| v.sin() * v).sum::<f64>()
        };
        let mut rng = rng_from_seed(seed);
        // A warm start outside the box must be clamped into it.
        let warm: Vec<f64> = bounds.upper().iter().map(|u| u + 1000.0).collect();
        let rep = opt.solve(&mut f, &Limits::evaluations(600), &mut rng, Some(&warm)).unwrap();
        prop_assert_eq!(outside, 0);
        prop_assert!(bounds.contains(opt.best_x()));
        prop_assert!(rep.evaluations <= 600);
    }
}

#[test]
fn same_seed_gives_identical_report() {
    for alg in Algorithm::ALL {
        let b = Bounds::cube(5, -5.0, 5.0).unwrap();
        let mut a = make(alg, b.clone());
        let mut c = make(alg, b);
        let lim = Limits::generations(20);
        let ra = a
            .solve(&mut sphere, &lim, &mut rng_from_seed(7), None)
            .unwrap();
        let rc = c
            .solve(&mut sphere, &lim, &mut rng_from_seed(7), None)
            .unwrap();
        assert_eq!(ra.best_cost.to_bits(), rc.best_cost.to_bits(), "{alg}");
        assert_eq!(
            (ra.generations, ra.evaluations, ra.status),
            (rc.generations, rc.evaluations, rc.status)
        );
        assert_eq!(a.best_x(), c.best_x(), "{alg}");
        // Reusing the same optimizer gives the same again.
        let rr = a
            .solve(&mut sphere, &lim, &mut rng_from_seed(7), None)
            .unwrap();
        assert_eq!(
            ra.best_cost.to_bits(),
            rr.best_cost.to_bits(),
            "{alg} reuse"
        );
        let rd = a
            .solve(&mut sphere, &lim, &mut rng_from_seed(8), None)
            .unwrap();
        assert_ne!(
            ra.best_cost.to_bits(),
            rd.best_cost.to_bits(),
            "{alg} other seed"
        );
    }
}

#[test]
fn every_exit_status_is_reachable() {
    for alg in Algorithm::ALL {
        let b = Bounds::cube(4, -5.0, 5.0).unwrap();
        let mut o = make(alg, b);
        let mut rng = rng_from_seed(1);
        let r = o
            .solve(&mut sphere, &Limits::generations(3), &mut rng, None)
            .unwrap();
        assert_eq!(
            (r.status, r.generations),
            (ExitStatus::MaxGenerations, 3),
            "{alg}"
        );

        let r = o
            .solve(&mut sphere, &Limits::evaluations(57), &mut rng, None)
            .unwrap();
        assert_eq!(
            (r.status, r.evaluations),
            (ExitStatus::MaxEvaluations, 57),
            "{alg}"
        );

        let lim = Limits {
            max_generations: Some(1_000_000),
            max_time: Some(Duration::ZERO),
            ..Limits::generations(1)
        };
        let r = o.solve(&mut sphere, &lim, &mut rng, None).unwrap();
        assert_eq!((r.status, r.generations), (ExitStatus::MaxTime, 1), "{alg}");

        let lim = Limits {
            target_cost: Some(1e300),
            ..Limits::generations(100)
        };
        let r = o.solve(&mut sphere, &lim, &mut rng, None).unwrap();
        assert_eq!(
            (r.status, r.evaluations),
            (ExitStatus::TargetReached, 1),
            "{alg}"
        );

        // Both limits: whichever comes first.
        let lim = Limits {
            max_evaluations: Some(1_000_000),
            ..Limits::generations(2)
        };
        let r = o.solve(&mut sphere, &lim, &mut rng, None).unwrap();
        assert_eq!(r.status, ExitStatus::MaxGenerations, "{alg}");
    }
}

#[test]
fn bad_inputs_are_errors_not_panics() {
    for alg in Algorithm::ALL {
        let b = Bounds::cube(3, -1.0, 1.0).unwrap();
        let mut o = make(alg, b);
        let mut rng = rng_from_seed(1);
        let none = Limits {
            max_generations: None,
            max_evaluations: None,
            max_time: Some(Duration::from_secs(1)),
            target_cost: None,
        };
        assert!(o.solve(&mut sphere, &none, &mut rng, None).is_err());
        let lim = Limits::generations(2);
        assert!(o
            .solve(&mut sphere, &lim, &mut rng, Some(&[0.0, 0.0]))
            .is_err());
        assert!(o
            .solve(&mut sphere, &lim, &mut rng, Some(&[0.0, f64::NAN, 0.0]))
            .is_err());
        let nan_target = Limits {
            target_cost: Some(f64::NAN),
            ..lim
        };
        assert!(o.solve(&mut sphere, &nan_target, &mut rng, None).is_err());
    }
    let bad = OptimizerConfig {
        sparks: 0,
        ..OptimizerConfig::default()
    };
    assert!(build(Algorithm::Mlotfwa, Bounds::cube(2, 0.0, 1.0).unwrap(), &bad).is_err());
    assert!("cmaes".parse::<Algorithm>().is_err());
    for alg in Algorithm::ALL {
        assert_eq!(alg.to_string().parse::<Algorithm>().unwrap(), alg);
    }
}

#[test]
fn non_finite_costs_are_worst_and_never_hang() {
    for alg in Algorithm::ALL {
        let b = Bounds::cube(3, -2.0, 2.0).unwrap();
        let mut o = make(alg, b);
        let mut rng = rng_from_seed(3);
        // Always NaN: terminates by its limit, best cost +inf.
        let mut nan = |_: &[f64]| f64::NAN;
        let r = o
            .solve(&mut nan, &Limits::generations(5), &mut rng, None)
            .unwrap();
        assert_eq!(r.status, ExitStatus::MaxGenerations);
        assert_eq!(r.best_cost, f64::INFINITY, "{alg}");
        // −inf is not "best": it counts as +inf too.
        let mut neg = |x: &[f64]| {
            if x[0] > 0.0 {
                f64::NEG_INFINITY
            } else {
                x[1] * x[1]
            }
        };
        let r = o
            .solve(&mut neg, &Limits::evaluations(300), &mut rng, None)
            .unwrap();
        assert!(
            r.best_cost.is_finite() && r.best_cost >= 0.0,
            "{alg}: {}",
            r.best_cost
        );
        assert!(o.best_x()[0] <= 0.0, "{alg}");
        // Half the box infinite: the finite half wins.
        let mut half = |x: &[f64]| if x[1] < 0.0 { f64::INFINITY } else { x[1] };
        let r = o
            .solve(&mut half, &Limits::evaluations(300), &mut rng, None)
            .unwrap();
        assert!(r.best_cost.is_finite(), "{alg}");
    }
}

#[test]
fn warm_start_is_used() {
    for alg in Algorithm::ALL {
        let b = Bounds::cube(6, -5.0, 5.0).unwrap();
        let mut o = make(alg, b);
        let mut rng = rng_from_seed(11);
        let warm = [0.3; 6];
        let r = o
            .solve(&mut sphere, &Limits::generations(1), &mut rng, Some(&warm))
            .unwrap();
        assert_eq!(r.best_cost, 0.0, "{alg}");
        assert_eq!(o.best_x(), &warm, "{alg}");
    }
}

#[test]
fn gaussian_percent_reading_runs_within_its_workspace() {
    // Four generations on 3-D Sphere with z read one way or the other.
    let solve = |percent: bool| {
        let cfg = OptimizerConfig {
            gaussian_as_percent: percent,
            spark_max_fraction: 1.0,
            ..OptimizerConfig::default()
        };
        let b = Bounds::cube(3, -1.0, 1.0).unwrap();
        let mut o = build(Algorithm::Mlotfwa, b, &cfg).unwrap();
        o.solve(
            &mut sphere,
            &Limits::generations(4),
            &mut rng_from_seed(2),
            None,
        )
        .unwrap()
    };
    let r = solve(true);
    assert_eq!(r.generations, 4);
    // With percentages the Gaussian sparks are fewer than the 140 → 70 counts.
    assert!(r.evaluations < 5 + 4 * (250 + 140 + 4));
    // The count reading spends them all: at least z_j = 140 → 70 per generation.
    let rc = solve(false);
    assert!(
        rc.evaluations >= 5 + 140 + 123 + 105 + 88,
        "{}",
        rc.evaluations
    );
    assert!(rc.evaluations > r.evaluations);
}
