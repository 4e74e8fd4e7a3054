//! `auv-formation experiment paper`: the paper's Tables 8, 9 and 10 —
//! prediction windows P = 1, 2 and adaptive with MLoTFWA (Table 8), MLoTFWA,
//! FWA and PSO with the adaptive window (Table 9), and their computation duty
//! cycles Tc (Table 10) — as mean ± standard deviation over many seeds,
//! beside the paper's single-run numbers. Seeds run in parallel; each run is
//! deterministic, so the tables do not depend on the number of threads
//! (except Tc, which is a wall-time measurement).

use super::simulate::{overrides, parse_world};
use auv_formation::config::Scenario;
use auv_formation::metrics::Summary;
use auv_formation::{Error, Result};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// Arguments of `experiment`.
#[derive(Debug, Clone, clap::Args)]
pub struct ExperimentArgs {
    /// Which experiment (only `paper`).
    pub name: String,
    /// The scenario (default: the paper's built-in set-up).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Number of seeds (1..=N).
    #[arg(long, default_value_t = 20)]
    pub seeds: u64,
    /// Worker threads over the runs (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
    /// `plant` (default) or `ideal` (the prediction model as the world).
    #[arg(long, default_value = "plant")]
    pub world: String,
}

/// (optimizer index, window index, seed, summary).
type RunResult = (usize, usize, u64, Result<(Summary, f64)>);

const OPTIMIZERS: [&str; 3] = ["mlotfwa", "fwa", "pso"];
const WINDOWS: [&str; 3] = ["1", "2", "adaptive"];

/// The paper's numbers: (IAE, GS, VC) for Table 8 rows P=1, P=2, adaptive.
const PAPER_T8: [[f64; 3]; 3] = [
    [2.125, 1.419, 0.215],
    [1.635, 1.025, 0.187],
    [0.925, 0.607, 0.164],
];
/// Table 9 rows MLoTFWA, FWA, PSO.
const PAPER_T9: [[f64; 3]; 3] = [
    [0.925, 0.607, 0.164],
    [1.193, 0.741, 0.220],
    [1.965, 1.819, 0.272],
];
/// Table 10: Tc for P=1, P=2, adaptive; rows MLoTFWA, FWA, PSO.
const PAPER_T10: [[f64; 3]; 3] = [
    [0.522, 0.649, 0.581],
    [0.508, 0.626, 0.552],
    [0.857, 1.015, 0.954],
];

/// Mean and sample standard deviation.
fn stats(v: &[f64]) -> (f64, f64) {
    if v.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let s = if v.len() > 1 {
        (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    } else {
        0.0
    };
    (m, s)
}

/// The results of one configuration over the seeds.
#[derive(Debug, Clone, Default)]
pub struct Cell {
    /// One summary per seed.
    pub runs: Vec<Summary>,
    /// Per seed, the goal's margin to the nearest danger zone at the end of
    /// the run, m (negative: the goal was inside a danger zone).
    pub goal_margins: Vec<f64>,
}

impl Cell {
    fn stat(&self, f: impl Fn(&Summary) -> f64) -> (f64, f64) {
        stats(&self.runs.iter().map(f).collect::<Vec<_>>())
    }
}

/// The `experiment` command.
///
/// # Errors
/// An unknown experiment, scenario, run and file errors.
pub fn main(args: &ExperimentArgs) -> Result<()> {
    if args.name != "paper" {
        return Err(Error::input(
            "experiment",
            format!("`{}`: only `paper` exists", args.name),
        ));
    }
    if args.seeds == 0 {
        return Err(Error::input("--seeds", "must be at least 1"));
    }
    let base = match &args.scenario {
        Some(p) => Scenario::load(p)?,
        None => Scenario::paper(),
    };
    std::fs::create_dir_all(&args.out).map_err(|e| Error::io(&args.out, e))?;
    let mut jobs = Vec::new();
    for (oi, o) in OPTIMIZERS.iter().enumerate() {
        for (wi, w) in WINDOWS.iter().enumerate() {
            for seed in 1..=args.seeds {
                jobs.push((oi, wi, *o, *w, seed));
            }
        }
    }
    let world = parse_world(&args.world)?;
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .max(1);
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<RunResult>> = Mutex::new(Vec::new());
    let bar = indicatif::ProgressBar::new(jobs.len() as u64);
    std::thread::scope(|sc| {
        for _ in 0..threads.min(jobs.len()) {
            sc.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::SeqCst);
                let Some(&(oi, wi, o, w, seed)) = jobs.get(k) else {
                    break;
                };
                let mut s = base.clone();
                let r = overrides(Some(o), Some(w), Some(seed))
                    .and_then(|ov| ov.apply(&mut s))
                    .and_then(|_| auv_formation::sim::simulate(&s, world, false, &mut |_, _| {}))
                    .map(|out| (out.summary, out.goal_danger_margin));
                if let Ok(mut v) = results.lock() {
                    v.push((oi, wi, seed, r));
                }
                bar.inc(1);
            });
        }
    });
    bar.finish_and_clear();
    let mut results = results
        .into_inner()
        .map_err(|_| Error::InvalidState("result lock poisoned".into()))?;
    results.sort_by_key(|(o, w, s, _)| (*o, *w, *s));
    let mut cells = vec![vec![Cell::default(); 3]; 3];
    for (oi, wi, seed, r) in results {
        match r {
            Ok((m, g)) => {
                cells[oi][wi].runs.push(m);
                cells[oi][wi].goal_margins.push(g);
            }
            Err(e) => eprintln!("{} P={} seed {seed}: {e}", OPTIMIZERS[oi], WINDOWS[wi]),
        }
    }
    let (md, csv_rows) = tables(&cells, args.seeds);
    let path = args.out.join("tables.csv");
    let mut w = csv::Writer::from_path(&path)
        .map_err(|e| Error::io(&path, std::io::Error::other(e.to_string())))?;
    let header = [
        "table",
        "optimizer",
        "window",
        "iae",
        "iae_std",
        "gs",
        "gs_std",
        "vc",
        "vc_std",
        "tc",
        "tc_std",
        "danger_entries",
    ];
    w.write_record(header)
        .map_err(|e| Error::io(&path, std::io::Error::other(e.to_string())))?;
    for r in csv_rows {
        w.write_record(&r)
            .map_err(|e| Error::io(&path, std::io::Error::other(e.to_string())))?;
    }
    w.flush().map_err(|e| Error::io(&path, e))?;
    let path = args.out.join("tables.md");
    std::fs::write(&path, &md).map_err(|e| Error::io(&path, e))?;
    print!("{md}");
    Ok(())
}

fn pm(v: (f64, f64), d: usize) -> String {
    format!("{:.d$} ± {:.d$}", v.0, v.1, d = d)
}

/// The Markdown tables and the CSV rows.
fn tables(cells: &[Vec<Cell>], seeds: u64) -> (String, Vec<Vec<String>>) {
    let mut md =
        format!("# The paper's Tables 8–10 (mean ± std over {seeds} seeds; paper: single run)\n\n");
    let mut rows = Vec::new();
    let mut row = |table: &str, oi: usize, wi: usize, c: &Cell| {
        let iae = c.stat(|m| m.iae);
        let gs = c.stat(|m| m.gs);
        let vc = c.stat(|m| m.vc);
        let tc = c.stat(|m| m.tc_mean);
        let de: u64 = c.runs.iter().map(|m| m.danger_entries).sum();
        rows.push(vec![
            table.to_string(),
            OPTIMIZERS[oi].to_string(),
            WINDOWS[wi].to_string(),
            format!("{}", iae.0),
            format!("{}", iae.1),
            format!("{}", gs.0),
            format!("{}", gs.1),
            format!("{}", vc.0),
            format!("{}", vc.1),
            format!("{}", tc.0),
            format!("{}", tc.1),
            de.to_string(),
        ]);
        (iae, gs, vc, tc, de)
    };
    md += "## Table 8 — MLoTFWA, prediction window\n\n| window | IAE m (ours) | paper | GS ° (ours) | paper | VC (ours) | paper | danger entries | goal reached (missed with the goal inside a danger zone) |\n|---|---|---|---|---|---|---|---|---|\n";
    // one Markdown row of Tables 8 and 9: ours (mean ± std) beside the paper's
    let mut quality_line = |table: &str, oi: usize, wi: usize, label: &str, paper: &[f64; 3]| {
        let c = &cells[oi][wi];
        let (iae, gs, vc, _, de) = row(table, oi, wi, c);
        let reached = c
            .runs
            .iter()
            .filter(|m| m.goal_reached && m.goal_error <= 2.0)
            .count();
        let blocked = c
            .runs
            .iter()
            .zip(&c.goal_margins)
            .filter(|(m, g)| !(m.goal_reached && m.goal_error <= 2.0) && **g < 0.0)
            .count();
        format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {}/{} ({blocked} blocked) |\n",
            label,
            pm(iae, 3),
            paper[0],
            pm(gs, 3),
            paper[1],
            pm(vc, 3),
            paper[2],
            de,
            reached,
            c.runs.len()
        )
    };
    for wi in 0..3 {
        md += &quality_line("8", 0, wi, WINDOWS[wi], &PAPER_T8[wi]);
    }
    md += "\n## Table 9 — adaptive window, optimizer\n\n| optimizer | IAE m (ours) | paper | GS ° (ours) | paper | VC (ours) | paper | danger entries | goal reached (missed with the goal inside a danger zone) |\n|---|---|---|---|---|---|---|---|---|\n";
    for oi in 0..3 {
        md += &quality_line("9", oi, 2, OPTIMIZERS[oi], &PAPER_T9[oi]);
    }
    md += "\n## Table 10 — computation duty cycle Tc (solving thread's CPU time / T: mean per solve; max in brackets, then the max by wall time)\n\n| optimizer | P = 1 (ours) | paper | P = 2 (ours) | paper | adaptive (ours) | paper |\n|---|---|---|---|---|---|---|\n";
    for oi in 0..3 {
        let mut line = format!("| {} |", OPTIMIZERS[oi]);
        for wi in 0..3 {
            let c = &cells[oi][wi];
            let (_, _, _, tc, _) = row("10", oi, wi, c);
            let mx = c.runs.iter().map(|m| m.tc_max).fold(0.0, f64::max);
            let wall = c.runs.iter().map(|m| m.tc_wall_max).fold(0.0, f64::max);
            line += &format!(
                " {} [{:.4}; wall {:.4}] | {} |",
                pm(tc, 4),
                mx,
                wall,
                PAPER_T10[oi][wi]
            );
        }
        md += &line;
        md += "\n";
    }
    (md, rows)
}
