//! `auv-formation bench-optimizers`: the paper's Table 7 (Section 5.2)
//! reproduced for every algorithm on the six benchmark functions and their
//! shifted forms, at the paper's budget (100 generations, 50 individuals) and
//! at equal evaluation budgets (`evals=N`), with mean / best / worst / standard
//! deviation over the runs, evaluations and seconds per run, and the optimizer's
//! own overhead per evaluation.
//!
//! Writes `DIR/table7.csv`, `DIR/table7.md`, `DIR/runs.csv` (every run's
//! final best cost, evaluations and times, with its seed, so distributions
//! beyond the table's moments can be read) and `DIR/convergence.png` (median
//! best cost vs evaluations, log scale; one more `convergence-<budget>.png` per
//! extra budget). Results do not depend on `--threads`: run r of every problem
//! uses its own seed.
//!
//! `overhead_ns_per_eval` = (run time − evaluations × the objective's own cost
//! per evaluation) / evaluations, the objective's cost being measured apart on
//! random points of the box just before the runs (best of five timings), and
//! the run time being the run thread's CPU time (`CLOCK_THREAD_CPUTIME_ID`,
//! through the `cpu-time` crate), so that other load on a shared machine does
//! not count as overhead. `seconds` is the mean wall time per run.
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698 — Table 7.

use auv_formation::config::optimizer::OptimizerConfig;
use auv_formation::optim::benchmarks::Problem;
use auv_formation::optim::{build, Algorithm, Limits, Objective};
use auv_formation::rng::{rng_from_seed, splitmix64};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

/// A budget of the benchmark.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Budget {
    /// The paper's: 100 generations, 5 fireworks × 50 sparks or 50 individuals.
    Paper,
    /// The same number of evaluations for every algorithm.
    Evals(u64),
}

impl Budget {
    /// `paper` or `evals=N`.
    pub fn label(self) -> String {
        match self {
            Budget::Paper => "paper".into(),
            Budget::Evals(n) => format!("evals={n}"),
        }
    }

    /// The solve limits.
    pub fn limits(self) -> Limits {
        match self {
            Budget::Paper => Limits::generations(100),
            Budget::Evals(n) => Limits::evaluations(n),
        }
    }

    /// Parse a comma-separated list of `paper` / `evals=N`.
    ///
    /// # Errors
    /// [`auv_formation::Error::InvalidInput`] for anything else.
    pub fn parse_list(s: &str) -> auv_formation::Result<Vec<Budget>> {
        let mut v = Vec::new();
        for part in s.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            if part == "paper" {
                v.push(Budget::Paper);
            } else if let Some(n) = part.strip_prefix("evals=") {
                let n: u64 = n.parse().map_err(|_| {
                    auv_formation::Error::input(
                        "--budget",
                        format!("`{part}`: N must be a positive integer"),
                    )
                })?;
                if n == 0 {
                    return Err(auv_formation::Error::input("--budget", "evals=0 is empty"));
                }
                v.push(Budget::Evals(n));
            } else {
                return Err(auv_formation::Error::input(
                    "--budget",
                    format!("`{part}` (expected paper or evals=N)"),
                ));
            }
        }
        if v.is_empty() {
            return Err(auv_formation::Error::input("--budget", "no budget given"));
        }
        Ok(v)
    }
}

/// What to run.
#[derive(Debug, Clone)]
pub struct BenchOptions {
    /// Runs per algorithm and problem.
    pub runs: usize,
    /// Budgets, run one after the other.
    pub budgets: Vec<Budget>,
    /// Worker threads.
    pub threads: usize,
    /// Also run the outside peers (CMA-ES; needs the `peers` feature).
    pub with_peers: bool,
    /// Output directory.
    pub out: PathBuf,
    /// Algorithms (default: all five).
    pub algorithms: Vec<Algorithm>,
    /// Problem names to keep (default: all twelve).
    pub functions: Option<Vec<String>>,
    /// Dimension (30).
    pub dim: usize,
    /// Base seed.
    pub seed: u64,
    /// Show a progress bar.
    pub progress: bool,
    /// Optimizer parameters (default: the paper's).
    pub config: OptimizerConfig,
}

/// One row of the table.
#[derive(Debug, Clone)]
pub struct Row {
    /// Algorithm name.
    pub algorithm: String,
    /// Problem name.
    pub function: String,
    /// Budget label.
    pub budget: String,
    /// Runs.
    pub runs: usize,
    /// Mean final cost.
    pub mean: f64,
    /// Best final cost.
    pub best: f64,
    /// Worst final cost.
    pub worst: f64,
    /// Sample standard deviation of the final cost.
    pub std: f64,
    /// Mean evaluations per run.
    pub evals: f64,
    /// Mean seconds per run.
    pub seconds: f64,
    /// Mean CPU seconds per run (the run thread's CPU time).
    pub cpu_seconds: f64,
    /// Optimizer overhead per evaluation, ns (from the CPU time).
    pub overhead_ns: f64,
    /// Share of the runs' CPU time spent outside the objective.
    pub overhead_share: f64,
    /// Median best-so-far curve: (evaluations, cost).
    pub curve: Vec<(f64, f64)>,
}

struct JobOut {
    cost: f64,
    evals: u64,
    seconds: f64,
    cpu_seconds: f64,
    curve: Vec<f64>,
}

/// The calling thread's CPU time, when the platform reports it.
fn thread_cpu() -> Option<cpu_time::ThreadTime> {
    cpu_time::ThreadTime::try_now().ok()
}

fn cpu_since(start: Option<cpu_time::ThreadTime>, wall: f64) -> f64 {
    start
        .and_then(|t| t.try_elapsed().ok())
        .map_or(wall, |d| d.as_secs_f64())
}

/// Records the best cost every `step` evaluations.
struct Recorder<'a> {
    problem: &'a mut Problem,
    best: f64,
    left: u64,
    step: u64,
    curve: Vec<f64>,
}

impl Objective for Recorder<'_> {
    #[inline]
    fn eval(&mut self, x: &[f64]) -> f64 {
        let c = self.problem.eval(x);
        if c < self.best {
            self.best = c;
        }
        // A countdown rather than `evals % step`: a division per evaluation
        // would be charged to the optimizer's overhead.
        self.left -= 1;
        if self.left == 0 {
            self.left = self.step;
            self.curve.push(self.best);
        }
        c
    }
}

/// The seed of run `run` on problem `problem` (same for every algorithm and budget).
pub fn run_seed(base: u64, problem: usize, run: usize) -> u64 {
    splitmix64(splitmix64(base ^ (problem as u64) << 32) ^ run as u64)
}

fn step_for(b: Budget) -> u64 {
    match b {
        Budget::Paper => 250,
        Budget::Evals(n) => (n / 100).max(1),
    }
}

/// The objective's own cost per evaluation (ns), on random points of the box.
fn objective_ns(problem: &Problem, seed: u64) -> f64 {
    let mut p = problem.clone();
    let Ok(b) = p.bounds() else { return 0.0 };
    let d = b.dim();
    let mut rng = rng_from_seed(seed);
    let pts = 256;
    let mut xs = vec![0.0; pts * d];
    for i in 0..pts {
        auv_formation::optim::common::uniform_point(&mut rng, &b, &mut xs[i * d..(i + 1) * d]);
    }
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let reps = 40;
        let t = Instant::now();
        let mut acc = 0.0;
        for _ in 0..reps {
            for i in 0..pts {
                acc += p.eval(std::hint::black_box(&xs[i * d..(i + 1) * d]));
            }
        }
        std::hint::black_box(acc);
        best = best.min(t.elapsed().as_secs_f64() * 1e9 / (reps * pts) as f64);
    }
    best
}

/// Run the benchmark and write its files.
///
/// # Errors
/// Invalid options, optimizer construction, or file output.
pub fn run(opts: &BenchOptions) -> auv_formation::Result<Vec<Row>> {
    if opts.runs == 0 {
        return Err(auv_formation::Error::input("--runs", "must be at least 1"));
    }
    if opts.dim < 2 {
        return Err(auv_formation::Error::input("--dim", "must be at least 2"));
    }
    if opts.with_peers && !cfg!(feature = "peers") {
        return Err(auv_formation::Error::input(
            "--with-peers",
            "this build has no peer optimizer: rebuild with `--features peers` (CMA-ES from the `cmaes` crate)",
        ));
    }
    std::fs::create_dir_all(&opts.out).map_err(|e| auv_formation::Error::io(&opts.out, e))?;
    let mut problems = Problem::all(opts.dim);
    // Seeds follow a problem's place in the full table, so that a subset
    // (`--functions`) reproduces the same runs.
    let all_names: Vec<String> = problems.iter().map(Problem::name).collect();
    if let Some(f) = &opts.functions {
        if let Some(bad) = f.iter().find(|n| !all_names.contains(n)) {
            return Err(auv_formation::Error::input(
                "--functions",
                format!("unknown function `{bad}` (known: {})", all_names.join(", ")),
            ));
        }
        problems.retain(|p| f.iter().any(|n| *n == p.name()));
        if problems.is_empty() {
            return Err(auv_formation::Error::input(
                "--functions",
                "no known function selected",
            ));
        }
    }
    let threads = opts.threads.max(1);
    let obj_ns: Vec<f64> = problems
        .iter()
        .enumerate()
        .map(|(i, p)| objective_ns(p, opts.seed ^ i as u64))
        .collect();
    let seed_index: Vec<usize> = problems
        .iter()
        .map(|p| all_names.iter().position(|n| *n == p.name()).unwrap_or(0))
        .collect();
    opts.config.validate()?;
    let cfg = opts.config.clone();
    let mut rows = Vec::new();
    let mut runs: Vec<RunRecord> = Vec::new();
    let mut timing = String::new();
    for &budget in &opts.budgets {
        let n_algs = opts.algorithms.len() + usize::from(opts.with_peers);
        let jobs: Vec<(usize, usize, usize)> = (0..n_algs)
            .flat_map(|a| {
                (0..problems.len()).flat_map(move |p| (0..opts.runs).map(move |r| (a, p, r)))
            })
            .collect();
        let bar = if opts.progress {
            let b = indicatif::ProgressBar::new(jobs.len() as u64);
            b.set_message(budget.label());
            b
        } else {
            indicatif::ProgressBar::hidden()
        };
        let next = AtomicUsize::new(0);
        let results: Mutex<Vec<Option<JobOut>>> =
            Mutex::new((0..jobs.len()).map(|_| None).collect());
        let first_err: Mutex<Option<auv_formation::Error>> = Mutex::new(None);
        let wall = Instant::now();
        std::thread::scope(|s| {
            for _ in 0..threads {
                s.spawn(|| loop {
                    let j = next.fetch_add(1, Ordering::Relaxed);
                    if j >= jobs.len() {
                        break;
                    }
                    let (a, p, r) = jobs[j];
                    let out = match opts.algorithms.get(a) {
                        Some(alg) => one_run(
                            *alg,
                            &problems[p],
                            &cfg,
                            budget,
                            opts.seed,
                            seed_index[p],
                            r,
                        ),
                        None => peer_run(&problems[p], budget, opts.seed, seed_index[p], r),
                    };
                    match out {
                        Ok(o) => {
                            if let Ok(mut v) = results.lock() {
                                v[j] = Some(o);
                            }
                        }
                        Err(e) => {
                            if let Ok(mut fe) = first_err.lock() {
                                fe.get_or_insert(e);
                            }
                        }
                    }
                    bar.inc(1);
                });
            }
        });
        bar.finish_and_clear();
        if let Some(e) = first_err.into_inner().ok().flatten() {
            return Err(e);
        }
        let wall = wall.elapsed().as_secs_f64();
        let results = results.into_inner().unwrap_or_default();
        let busy: f64 = results.iter().flatten().map(|o| o.seconds).sum();
        let step = step_for(budget) as f64;
        for a in 0..n_algs {
            let name = opts.algorithms.get(a).map_or("cmaes", |alg| alg.name());
            for (p, prob) in problems.iter().enumerate() {
                let outs: Vec<&JobOut> = (0..opts.runs)
                    .filter_map(|r| results[(a * problems.len() + p) * opts.runs + r].as_ref())
                    .collect();
                for (r, o) in outs.iter().enumerate() {
                    runs.push(RunRecord {
                        algorithm: name.to_string(),
                        function: prob.name(),
                        budget: budget.label(),
                        run: r,
                        seed: run_seed(opts.seed, seed_index[p], r),
                        cost: o.cost,
                        evals: o.evals,
                        seconds: o.seconds,
                        cpu_seconds: o.cpu_seconds,
                    });
                }
                rows.push(aggregate(name, prob, budget, &outs, obj_ns[p], step));
            }
        }
        let line = format!(
            "budget {}: {} runs of {} algorithms × {} problems in {:.2} s wall, {:.2} s summed over the solves ({} threads)",
            budget.label(),
            opts.runs,
            n_algs,
            problems.len(),
            wall,
            busy,
            threads
        );
        eprintln!("{line}");
        let _ = writeln!(timing, "* {line}");
    }
    write_csv(&opts.out.join("table7.csv"), &rows)?;
    write_runs_csv(&opts.out.join("runs.csv"), &runs)?;
    let md = format!("{}\n{timing}", markdown(&rows, &opts.budgets));
    std::fs::write(opts.out.join("table7.md"), &md)
        .map_err(|e| auv_formation::Error::io(opts.out.join("table7.md"), e))?;
    println!("{md}");
    for (i, b) in opts.budgets.iter().enumerate() {
        let name = if i == 0 {
            "convergence.png".to_string()
        } else {
            format!("convergence-{}.png", b.label())
        };
        let sel: Vec<&Row> = rows.iter().filter(|r| r.budget == b.label()).collect();
        plot(&opts.out.join(name), &sel, &b.label())?;
    }
    Ok(rows)
}

fn one_run(
    alg: Algorithm,
    problem: &Problem,
    cfg: &OptimizerConfig,
    budget: Budget,
    seed: u64,
    p: usize,
    r: usize,
) -> auv_formation::Result<JobOut> {
    let mut prob = problem.clone();
    let bounds = prob.bounds()?;
    let mut opt = build(alg, bounds, cfg)?;
    let limits = budget.limits();
    let cap = match budget {
        Budget::Paper => 200,
        Budget::Evals(_) => 101,
    };
    let mut rec = Recorder {
        problem: &mut prob,
        best: f64::INFINITY,
        left: step_for(budget),
        step: step_for(budget),
        curve: Vec::with_capacity(cap),
    };
    let mut rng = rng_from_seed(run_seed(seed, p, r));
    let cpu = thread_cpu();
    let rep = opt.solve(&mut rec, &limits, &mut rng, None)?;
    let seconds = rep.elapsed.as_secs_f64();
    Ok(JobOut {
        cost: rep.best_cost,
        evals: rep.evaluations,
        seconds,
        cpu_seconds: cpu_since(cpu, seconds),
        curve: rec.curve,
    })
}

/// CMA-ES (the `cmaes` crate) on the same problem: mean drawn uniformly in the
/// box from the run's seed, σ₀ = a quarter of the width, the point evaluated
/// is the projection of the sample onto the box plus a quadratic penalty
/// `1e3·‖x − proj(x)‖²/w²` (w the box width); the paper's budget gives it 100
/// generations of 50 samples, `evals=N` its default population and N evaluations.
#[cfg(feature = "peers")]
fn peer_run(
    problem: &Problem,
    budget: Budget,
    seed: u64,
    p: usize,
    r: usize,
) -> auv_formation::Result<JobOut> {
    let mut prob = problem.clone();
    let bounds = prob.bounds()?;
    let d = bounds.dim();
    let width = bounds.upper()[0] - bounds.lower()[0];
    let mut rng = rng_from_seed(run_seed(seed, p, r));
    let mut mean = vec![0.0; d];
    auv_formation::optim::common::uniform_point(&mut rng, &bounds, &mut mean);
    let mut rec = Recorder {
        problem: &mut prob,
        best: f64::INFINITY,
        left: step_for(budget),
        step: step_for(budget),
        curve: Vec::with_capacity(200),
    };
    let mut y = vec![0.0; d];
    let (lo, hi) = (bounds.lower().to_vec(), bounds.upper().to_vec());
    let max_evals = match budget {
        Budget::Paper => 5000,
        Budget::Evals(n) => n as usize,
    };
    let t = Instant::now();
    let cpu = thread_cpu();
    let mut best = f64::INFINITY;
    let evals;
    {
        let f = |x: &cmaes::DVector<f64>| {
            let mut pen = 0.0;
            for k in 0..d {
                y[k] = x[k].clamp(lo[k], hi[k]);
                let e = (x[k] - y[k]) / width;
                pen += e * e;
            }
            let c = rec.eval(&y);
            if c < best {
                best = c;
            }
            c + 1e3 * pen
        };
        let mut opts = cmaes::CMAESOptions::new(mean, 0.25 * width)
            .max_function_evals(max_evals)
            .seed(run_seed(seed, p, r));
        if budget == Budget::Paper {
            opts = opts.population_size(50).max_generations(100);
        }
        let mut state = opts
            .build(f)
            .map_err(|e| auv_formation::Error::input("cmaes", format!("{e:?}")))?;
        let _ = state.run();
        evals = state.function_evals() as u64;
    }
    let seconds = t.elapsed().as_secs_f64();
    Ok(JobOut {
        cost: best,
        evals,
        seconds,
        cpu_seconds: cpu_since(cpu, seconds),
        curve: rec.curve,
    })
}

#[cfg(not(feature = "peers"))]
fn peer_run(_: &Problem, _: Budget, _: u64, _: usize, _: usize) -> auv_formation::Result<JobOut> {
    Err(auv_formation::Error::input(
        "--with-peers",
        "this build has no peer optimizer: rebuild with `--features peers`",
    ))
}

fn aggregate(
    alg: &str,
    prob: &Problem,
    budget: Budget,
    outs: &[&JobOut],
    obj_ns: f64,
    step: f64,
) -> Row {
    let n = outs.len().max(1) as f64;
    let costs: Vec<f64> = outs.iter().map(|o| o.cost).collect();
    let mean = costs.iter().sum::<f64>() / n;
    let var = if costs.len() > 1 {
        costs.iter().map(|c| (c - mean) * (c - mean)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    let evals = outs.iter().map(|o| o.evals as f64).sum::<f64>() / n;
    let seconds = outs.iter().map(|o| o.seconds).sum::<f64>() / n;
    let cpu_seconds = outs.iter().map(|o| o.cpu_seconds).sum::<f64>() / n;
    let (overhead_ns, overhead_share) = if evals > 0.0 && cpu_seconds > 0.0 {
        let per_eval = cpu_seconds * 1e9 / evals;
        (per_eval - obj_ns, (per_eval - obj_ns) / per_eval)
    } else {
        (0.0, 0.0)
    };
    let len = outs.iter().map(|o| o.curve.len()).min().unwrap_or(0);
    let mut curve = Vec::with_capacity(len);
    let mut col = Vec::with_capacity(outs.len());
    for j in 0..len {
        col.clear();
        col.extend(outs.iter().map(|o| o.curve[j]));
        col.sort_unstable_by(|a, b| a.total_cmp(b));
        let m = col.len();
        let med = if m % 2 == 1 {
            col[m / 2]
        } else {
            0.5 * (col[m / 2 - 1] + col[m / 2])
        };
        curve.push(((j + 1) as f64 * step, med));
    }
    Row {
        algorithm: alg.to_string(),
        function: prob.name(),
        budget: budget.label(),
        runs: outs.len(),
        mean,
        best: costs.iter().copied().fold(f64::INFINITY, f64::min),
        worst: costs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        std: var.sqrt(),
        evals,
        seconds,
        cpu_seconds,
        overhead_ns,
        overhead_share,
        curve,
    }
}

fn write_csv(path: &Path, rows: &[Row]) -> auv_formation::Result<()> {
    write_records(
        path,
        &[
            "algorithm",
            "function",
            "budget",
            "runs",
            "mean",
            "best",
            "worst",
            "std",
            "evals",
            "seconds",
            "overhead_ns_per_eval",
        ],
        rows.iter().map(|r| {
            [
                r.algorithm.clone(),
                r.function.clone(),
                r.budget.clone(),
                r.runs.to_string(),
                format!("{:e}", r.mean),
                format!("{:e}", r.best),
                format!("{:e}", r.worst),
                format!("{:e}", r.std),
                format!("{:.1}", r.evals),
                format!("{:.6e}", r.seconds),
                format!("{:.1}", r.overhead_ns),
            ]
        }),
    )
}

/// One run of `DIR/runs.csv`.
struct RunRecord {
    algorithm: String,
    function: String,
    budget: String,
    run: usize,
    seed: u64,
    cost: f64,
    evals: u64,
    seconds: f64,
    cpu_seconds: f64,
}

fn write_runs_csv(path: &Path, runs: &[RunRecord]) -> auv_formation::Result<()> {
    write_records(
        path,
        &[
            "algorithm",
            "function",
            "budget",
            "run",
            "seed",
            "best_cost",
            "evals",
            "seconds",
            "cpu_seconds",
        ],
        runs.iter().map(|r| {
            [
                r.algorithm.clone(),
                r.function.clone(),
                r.budget.clone(),
                r.run.to_string(),
                r.seed.to_string(),
                format!("{:e}", r.cost),
                r.evals.to_string(),
                format!("{:.6e}", r.seconds),
                format!("{:.6e}", r.cpu_seconds),
            ]
        }),
    )
}

/// Write a CSV file: the header line, then one line per record.
fn write_records<const N: usize>(
    path: &Path,
    header: &[&str; N],
    records: impl Iterator<Item = [String; N]>,
) -> auv_formation::Result<()> {
    let mut w = csv::Writer::from_path(path).map_err(|e| csv_err(path, e))?;
    w.write_record(header).map_err(|e| csv_err(path, e))?;
    for r in records {
        w.write_record(&r).map_err(|e| csv_err(path, e))?;
    }
    w.flush().map_err(|e| auv_formation::Error::io(path, e))
}

fn csv_err(path: &Path, e: csv::Error) -> auv_formation::Error {
    auv_formation::Error::io(path, std::io::Error::other(e.to_string()))
}

/// The paper's Table 7 (mean, best, worst) for an algorithm and function.
pub fn paper_table7(alg: &str, function: &str) -> Option<(f64, f64, f64)> {
    Some(match (alg, function) {
        ("mlotfwa", "sphere") => (6.77e-6, 2.47e-8, 1.09e-5),
        ("fwa", "sphere") => (1.22e-4, 7.47e-6, 7.67e-3),
        ("pso", "sphere") => (0.65, 0.34, 0.98),
        ("gwo", "sphere") => (4.81e-5, 1.04e-7, 1.72e-4),
        ("mlotfwa", "schwefel222") => (8.86e-6, 7.08e-23, 2.40e-5),
        ("fwa", "schwefel222") => (0.78, 3.46e-11, 2.21),
        ("pso", "schwefel222") => (6.25, 4.39, 11.8),
        ("gwo", "schwefel222") => (5.23e-4, 1.24e-17, 9.93e-5),
        ("mlotfwa", "rosenbrock") => (28.5, 27.7, 29.3),
        ("fwa", "rosenbrock") => (28.91, 28.6, 30.2),
        ("pso", "rosenbrock") => (1.10e4, 3.42e3, 2.58e4),
        ("gwo", "rosenbrock") => (29.4, 28.1, 31.2),
        _ => return None,
    })
}

fn g(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() >= 1e-2 && v.abs() < 1e4 {
        format!("{v:.3}")
    } else {
        format!("{v:.2e}")
    }
}

fn markdown(rows: &[Row], budgets: &[Budget]) -> String {
    let mut s = String::new();
    for b in budgets {
        let label = b.label();
        let _ = writeln!(
            s,
            "### Budget `{label}` (30-D, mean / best / worst / std over the runs)\n"
        );
        let _ = writeln!(
            s,
            "| function | algorithm | mean | best | worst | std | evals/run | ms/run (wall) | ms/run (CPU) | overhead ns/eval | overhead share | paper mean / best / worst |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|");
        let sel: Vec<&Row> = rows.iter().filter(|r| r.budget == label).collect();
        let mut funcs: Vec<&str> = Vec::new();
        for r in &sel {
            if !funcs.contains(&r.function.as_str()) {
                funcs.push(&r.function);
            }
        }
        for f in &funcs {
            for r in sel.iter().filter(|r| r.function == *f) {
                let paper = match (b, paper_table7(&r.algorithm, f)) {
                    (Budget::Paper, Some((m, bb, w))) => format!("{} / {} / {}", g(m), g(bb), g(w)),
                    _ => String::new(),
                };
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {} | {} | {} | {:.0} | {:.3} | {:.3} | {:.0} | {:.0} % | {} |",
                    f,
                    r.algorithm,
                    g(r.mean),
                    g(r.best),
                    g(r.worst),
                    g(r.std),
                    r.evals,
                    r.seconds * 1e3,
                    r.cpu_seconds * 1e3,
                    r.overhead_ns,
                    100.0 * r.overhead_share,
                    paper
                );
            }
        }
        // MLoTFWA against the baselines on the shifted functions.
        let shifted: Vec<&str> = funcs
            .iter()
            .copied()
            .filter(|f| f.ends_with("_shifted"))
            .collect();
        if !shifted.is_empty() && sel.iter().any(|r| r.algorithm == "mlotfwa") {
            let mut wins = 0;
            for f in &shifted {
                let ml = sel
                    .iter()
                    .find(|r| r.algorithm == "mlotfwa" && r.function == *f);
                if let Some(ml) = ml {
                    if sel
                        .iter()
                        .filter(|r| {
                            r.function == *f && r.algorithm != "mlotfwa" && r.algorithm != "cmaes"
                        })
                        .all(|r| ml.mean < r.mean)
                    {
                        wins += 1;
                    }
                }
            }
            let _ = writeln!(
                s,
                "\nMLoTFWA has the lowest mean of the five on {wins} of {} shifted functions.",
                shifted.len()
            );
        }
        let _ = writeln!(s);
    }
    s
}

fn plot(path: &Path, rows: &[&Row], label: &str) -> auv_formation::Result<()> {
    use plotters::prelude::*;
    let perr = |e: String| auv_formation::Error::io(path, std::io::Error::other(e));
    crate::plot::init_font();
    let mut funcs: Vec<&str> = Vec::new();
    for r in rows {
        if !funcs.contains(&r.function.as_str()) {
            funcs.push(&r.function);
        }
    }
    let cols = 4usize.min(funcs.len().max(1));
    let nrows = funcs.len().div_ceil(cols).max(1);
    {
        let root = BitMapBackend::new(path, (400 * cols as u32, 300 * nrows as u32 + 40))
            .into_drawing_area();
        root.fill(&WHITE).map_err(|e| perr(e.to_string()))?;
        let (title, body) = root.split_vertically(40);
        title
            .draw_text(
                &format!("Median best cost vs evaluations (30-D, budget {label})"),
                &("sans-serif", 22).into_text_style(&title),
                (10, 10),
            )
            .map_err(|e| perr(e.to_string()))?;
        let panels = body.split_evenly((nrows, cols));
        let colors = [RED, BLUE, GREEN, MAGENTA, BLACK, CYAN];
        for (pi, f) in funcs.iter().enumerate() {
            let sel: Vec<&&Row> = rows.iter().filter(|r| r.function == *f).collect();
            let mut xmax: f64 = 1.0;
            let mut ymin = f64::INFINITY;
            let mut ymax: f64 = f64::NEG_INFINITY;
            for r in &sel {
                for &(x, y) in &r.curve {
                    xmax = xmax.max(x);
                    let y = y.max(1e-20);
                    ymin = ymin.min(y);
                    ymax = ymax.max(y);
                }
            }
            if !ymin.is_finite() || !ymax.is_finite() {
                continue;
            }
            if ymax <= ymin {
                ymax = ymin * 10.0;
            }
            let mut chart = ChartBuilder::on(&panels[pi])
                .caption(*f, ("sans-serif", 16))
                .margin(8)
                .x_label_area_size(28)
                .y_label_area_size(60)
                .build_cartesian_2d(0.0..xmax, (ymin * 0.5..ymax * 2.0).log_scale())
                .map_err(|e| perr(e.to_string()))?;
            chart
                .configure_mesh()
                .x_labels(4)
                .x_label_formatter(&|v| format!("{v:.0}"))
                .y_labels(5)
                .y_label_formatter(&|v| format!("{v:.0e}"))
                .label_style(("sans-serif", 11))
                .draw()
                .map_err(|e| perr(e.to_string()))?;
            for (ai, r) in sel.iter().enumerate() {
                let c = colors[ai % colors.len()];
                chart
                    .draw_series(LineSeries::new(
                        r.curve.iter().map(|&(x, y)| (x, y.max(1e-20))),
                        c.stroke_width(2),
                    ))
                    .map_err(|e| perr(e.to_string()))?
                    .label(r.algorithm.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 16, y)], c.stroke_width(2))
                    });
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 11))
                .draw()
                .map_err(|e| perr(e.to_string()))?;
        }
        root.present().map_err(|e| perr(e.to_string()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::run_seed;

    /// The run seeds as the bench derived them before its SplitMix64 copy
    /// gave way to `auv_formation::rng::splitmix64`.
    #[test]
    fn run_seed_known_values() {
        assert_eq!(run_seed(1, 0, 0), 0x5e41_ab08_7439_611e);
        assert_eq!(run_seed(1, 2, 3), 0xf305_3195_c10d_9acd);
    }
}
