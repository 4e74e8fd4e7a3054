//! `bench-optimizers` end to end on a tiny budget: the CSV has exactly the
//! documented columns, the plot is written, and the numbers do not depend on
//! the thread count.

use auv_formation::optim::Algorithm;
use auv_formation_cli::bench_optimizers::{run, BenchOptions, Budget};

fn opts(out: std::path::PathBuf, threads: usize) -> BenchOptions {
    BenchOptions {
        runs: 3,
        budgets: Budget::parse_list("evals=400,paper").unwrap(),
        threads,
        with_peers: false,
        out,
        algorithms: Algorithm::ALL.to_vec(),
        functions: Some(vec!["sphere".into(), "rastrigin_shifted".into()]),
        dim: 4,
        seed: 9,
        progress: false,
        config: Default::default(),
    }
}

#[test]
fn csv_columns_plot_and_thread_independence() {
    let a = tempfile::tempdir().unwrap();
    let b = tempfile::tempdir().unwrap();
    let ra = run(&opts(a.path().to_path_buf(), 1)).unwrap();
    let rb = run(&opts(b.path().to_path_buf(), 2)).unwrap();
    assert_eq!(ra.len(), 2 * 5 * 2);
    for (x, y) in ra.iter().zip(&rb) {
        assert_eq!(
            (&x.algorithm, &x.function, &x.budget),
            (&y.algorithm, &y.function, &y.budget)
        );
        assert_eq!(x.mean.to_bits(), y.mean.to_bits());
        assert_eq!(x.best.to_bits(), y.best.to_bits());
        assert_eq!(x.worst.to_bits(), y.worst.to_bits());
        assert_eq!(x.std.to_bits(), y.std.to_bits());
        assert_eq!(x.evals.to_bits(), y.evals.to_bits());
    }
    let csv = std::fs::read_to_string(a.path().join("table7.csv")).unwrap();
    assert_eq!(
        csv.lines().next().unwrap(),
        "algorithm,function,budget,runs,mean,best,worst,std,evals,seconds,overhead_ns_per_eval"
    );
    assert_eq!(csv.lines().count(), 1 + 20);
    assert!(csv.contains("mlotfwa,rastrigin_shifted,evals=400,3,"));
    assert!(a.path().join("convergence.png").metadata().unwrap().len() > 1000);
    assert!(a.path().join("convergence-paper.png").exists());
    assert!(a.path().join("table7.md").exists());
    // runs.csv: one line per run, whose best costs and evaluations give the
    // table's means bit for bit, with the documented seeds.
    let runs = std::fs::read_to_string(a.path().join("runs.csv")).unwrap();
    let mut lines = runs.lines();
    assert_eq!(
        lines.next().unwrap(),
        "algorithm,function,budget,run,seed,best_cost,evals,seconds,cpu_seconds"
    );
    let recs: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(recs.len(), 20 * 3);
    for row in &ra {
        let mine: Vec<&Vec<&str>> = recs
            .iter()
            .filter(|r| r[0] == row.algorithm && r[1] == row.function && r[2] == row.budget)
            .collect();
        assert_eq!(mine.len(), 3);
        let costs: Vec<f64> = mine.iter().map(|r| r[5].parse().unwrap()).collect();
        let mean = costs.iter().sum::<f64>() / 3.0;
        assert_eq!(
            mean.to_bits(),
            row.mean.to_bits(),
            "{}/{}",
            row.algorithm,
            row.function
        );
        let evals = mine
            .iter()
            .map(|r| r[6].parse::<f64>().unwrap())
            .sum::<f64>()
            / 3.0;
        assert_eq!(evals.to_bits(), row.evals.to_bits());
        for (k, r) in mine.iter().enumerate() {
            assert_eq!(r[3], k.to_string());
            assert!(r[7].parse::<f64>().unwrap() > 0.0);
        }
    }
    // Run r of a problem has one seed for every algorithm and budget, and
    // the runs of a problem have different seeds.
    for r in &recs {
        let same = recs.iter().filter(|q| q[1] == r[1] && q[3] == r[3]);
        assert!(same.clone().all(|q| q[4] == r[4]));
        let other = recs.iter().filter(|q| q[1] == r[1] && q[3] != r[3]);
        assert!(other.clone().all(|q| q[4] != r[4]));
    }
    // Two threads: the same runs, line for line (times aside).
    let runs_b = std::fs::read_to_string(b.path().join("runs.csv")).unwrap();
    for (x, y) in runs.lines().zip(runs_b.lines()) {
        let (x, y): (Vec<&str>, Vec<&str>) = (x.split(',').collect(), y.split(',').collect());
        assert_eq!(x[..7], y[..7]);
    }
    // A subset of the problems reproduces the same runs.
    let c = tempfile::tempdir().unwrap();
    let mut o = opts(c.path().to_path_buf(), 2);
    o.functions = Some(vec!["rastrigin_shifted".into()]);
    o.algorithms = vec![Algorithm::Mlotfwa];
    o.budgets = Budget::parse_list("evals=400").unwrap();
    let rc = run(&o).unwrap();
    let full = ra
        .iter()
        .find(|r| {
            r.algorithm == "mlotfwa" && r.function == "rastrigin_shifted" && r.budget == "evals=400"
        })
        .unwrap();
    assert_eq!(rc[0].mean.to_bits(), full.mean.to_bits());
    assert!(Budget::parse_list("evals=0").is_err());
    assert!(Budget::parse_list("fast").is_err());
}

#[test]
fn an_unknown_function_is_named_with_the_known_ones() {
    let d = tempfile::tempdir().unwrap();
    let mut o = opts(d.path().to_path_buf(), 1);
    o.functions = Some(vec!["sphere".into(), "spherez".into()]);
    let e = run(&o).unwrap_err().to_string();
    assert!(e.contains("--functions"), "{e}");
    assert!(e.contains("`spherez`"), "{e}");
    assert!(e.contains("griewank_shifted"), "{e}");
    // Nothing was run or written.
    assert!(!d.path().join("table7.csv").exists());
}
