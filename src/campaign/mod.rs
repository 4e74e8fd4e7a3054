//! The random-scenario safety campaign (`auv-formation campaign`): many
//! feasible random worlds ([`generator`]), each flown to the end with the
//! same in-process closed loop as `auv-formation simulate`
//! ([`crate::sim::simulate`]), in parallel over a number of
//! threads that does not change any result, and summarised as
//! `campaign.csv`, `summary.md`, `summary.json` and one replayable scenario
//! file per failing scenario (`failures/<id>.toml`). See `docs/campaign.md`.
//! The runner reports its progress through a callback ([`run_with_progress`];
//! the command line draws the bar).
//!
//! A **danger entry** is the metrics' count ([`crate::metrics::Summary::danger_entries`]):
//! a vehicle entering an obstacle's danger zone (radius + R_danger) or two
//! vehicles coming closer than `zones.vehicle_danger`. A **collision** is
//! physical contact, computed from the same metrics: a vehicle's centre
//! inside an obstacle's sphere (its minimum danger margin below −R_danger),
//! counted once per obstacle touched, plus one if any two vehicles came
//! closer than [`CampaignOptions::collision_distance`] (default: the hull
//! length [`crate::plant::model::LENGTH`], 1.6 m). A scenario **fails** on
//! any danger entry, any collision, the goal not reached, or a run error.

pub mod generator;

pub use generator::{check_feasible, goal_slots, scenario_seed, Distributions};

use crate::config::Scenario;
use crate::metrics::Summary;
use crate::{Error, Result};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

/// The columns of `campaign.csv`, in order.
pub const CSV_COLUMNS: [&str; 9] = [
    "id",
    "seed",
    "vehicles",
    "obstacles",
    "danger_entries",
    "collisions",
    "goal_reached",
    "iae",
    "tc_max",
];

/// What to run.
#[derive(Debug, Clone)]
pub struct CampaignOptions {
    /// Master seed S; scenario `id` has seed [`scenario_seed`]`(S, id)`.
    pub seed: u64,
    /// The scenario ids to run (`0..N` for a whole campaign).
    pub ids: Vec<u64>,
    /// Worker threads over the scenarios (results do not depend on it).
    pub threads: usize,
    /// Output directory.
    pub out: PathBuf,
    /// Cap every scenario's time limit at this many seconds (smoke runs and
    /// tests; part of the saved scenario, so replays see the same cap).
    pub duration_cap: Option<f64>,
    /// Two vehicles closer than this collide, m.
    pub collision_distance: f64,
    /// The distributions the scenarios are drawn from.
    pub distributions: Distributions,
}

impl CampaignOptions {
    /// The documented campaign: ids `0..scenarios`, all cores, defaults.
    pub fn new(seed: u64, scenarios: u64, out: impl Into<PathBuf>) -> Self {
        CampaignOptions {
            seed,
            ids: (0..scenarios).collect(),
            threads: std::thread::available_parallelism().map_or(1, |n| n.get()),
            out: out.into(),
            duration_cap: None,
            collision_distance: crate::plant::model::LENGTH,
            distributions: Distributions::default(),
        }
    }

    /// The scenario of `id` (generated, then the duration cap applied).
    ///
    /// # Errors
    /// As [`Distributions::generate`].
    pub fn scenario(&self, id: u64) -> Result<Scenario> {
        let mut s = self.distributions.generate(scenario_seed(self.seed, id))?;
        if let Some(cap) = self.duration_cap {
            s.simulation.duration = s.simulation.duration.min(cap);
            s.validate()?;
        }
        Ok(s)
    }
}

/// One row of `campaign.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    /// Scenario id.
    pub id: u64,
    /// Scenario seed (replay with `simulate --seed`).
    pub seed: u64,
    /// Vehicles.
    pub vehicles: usize,
    /// Obstacles.
    pub obstacles: usize,
    /// Danger-zone entries (obstacles and vehicle pairs).
    pub danger_entries: u64,
    /// Collisions (see the module documentation).
    pub collisions: u64,
    /// Whether the leader reached the goal.
    pub goal_reached: bool,
    /// IAE, m (NaN after a run error).
    pub iae: f64,
    /// Largest Tc of any solve (CPU time of the solving thread; NaN after a
    /// run error).
    pub tc_max: f64,
    /// Distance from the goal to the nearest obstacle danger-zone boundary
    /// at the end of the run, m (negative: the goal lay inside a zone, so a
    /// miss was blocked; NaN when unknown; not a CSV column).
    #[serde(skip)]
    pub goal_danger_margin: f64,
    /// The run error, if the run failed (not a CSV column).
    #[serde(skip)]
    pub error: Option<String>,
}

impl Row {
    /// Whether the goal was missed with the goal itself inside an obstacle's
    /// danger zone at the end of the run (the way was blocked).
    pub fn goal_blocked(&self) -> bool {
        !self.goal_reached && self.goal_danger_margin < 0.0
    }

    /// Whether the scenario failed (entry, collision, goal missed or error).
    pub fn failed(&self) -> bool {
        self.danger_entries > 0 || self.collisions > 0 || !self.goal_reached || self.error.is_some()
    }

    /// The row's CSV fields, in [`CSV_COLUMNS`] order (floats in Rust's
    /// shortest round-trip form, so a replay can be compared bit for bit).
    pub fn fields(&self) -> [String; 9] {
        [
            self.id.to_string(),
            self.seed.to_string(),
            self.vehicles.to_string(),
            self.obstacles.to_string(),
            self.danger_entries.to_string(),
            self.collisions.to_string(),
            self.goal_reached.to_string(),
            format!("{}", self.iae),
            format!("{}", self.tc_max),
        ]
    }
}

/// Collisions of a run (see the module documentation).
pub fn collisions(s: &Scenario, m: &Summary, collision_distance: f64) -> u64 {
    let touched = m
        .min_obstacle_margin
        .iter()
        .filter(|margin| **margin < -s.zones.obstacle_danger)
        .count() as u64;
    let vehicles = u64::from(s.vehicles.len() > 1 && m.min_separation < collision_distance);
    touched + vehicles
}

/// The row of scenario `id` from its run's summary.
pub fn row_of(id: u64, s: &Scenario, m: &Summary, collision_distance: f64) -> Row {
    Row {
        id,
        seed: s.seed,
        vehicles: s.vehicles.len(),
        obstacles: s.obstacles.len(),
        danger_entries: m.danger_entries,
        collisions: collisions(s, m, collision_distance),
        goal_reached: m.goal_reached,
        iae: m.iae,
        tc_max: m.tc_max,
        goal_danger_margin: f64::NAN,
        error: None,
    }
}

/// Run one scenario to the end exactly as `auv-formation simulate` does
/// (plant world, no record) and make its row.
pub fn run_scenario(id: u64, s: &Scenario, collision_distance: f64) -> Row {
    match crate::sim::simulate(s, crate::sim::WorldKind::Plant, false, &mut |_, _| {}) {
        Ok(out) => Row {
            goal_danger_margin: out.goal_danger_margin,
            ..row_of(id, s, &out.summary, collision_distance)
        },
        Err(e) => Row {
            id,
            seed: s.seed,
            vehicles: s.vehicles.len(),
            obstacles: s.obstacles.len(),
            danger_entries: 0,
            collisions: 0,
            goal_reached: false,
            iae: f64::NAN,
            tc_max: f64::NAN,
            goal_danger_margin: f64::NAN,
            error: Some(e.to_string()),
        },
    }
}

/// Totals of a campaign (`summary.json`).
#[derive(Debug, Clone, Serialize)]
pub struct CampaignSummary {
    /// Master seed S.
    pub seed: u64,
    /// Scenarios run.
    pub scenarios: usize,
    /// Worker threads.
    pub threads: usize,
    /// Vehicle–vehicle collision distance, m.
    pub collision_distance: f64,
    /// Duration cap, s (none: each scenario's own time limit).
    pub duration_cap: Option<f64>,
    /// Danger-zone entries, summed over the scenarios.
    pub danger_entries: u64,
    /// Scenarios with at least one danger-zone entry.
    pub scenarios_with_entries: usize,
    /// Collisions, summed.
    pub collisions: u64,
    /// Scenarios with at least one collision.
    pub scenarios_with_collisions: usize,
    /// Scenarios whose leader reached the goal.
    pub goal_reached: usize,
    /// The same, percent of the scenarios.
    pub goal_reached_percent: f64,
    /// Scenarios that missed the goal with the goal inside an obstacle's
    /// danger zone at the end (blocked).
    pub goal_blocked: usize,
    /// Mean IAE over the scenarios that ran, m.
    pub iae_mean: f64,
    /// Largest Tc of the campaign (CPU time).
    pub tc_max: f64,
    /// Ids of the failing scenarios (saved under `failures/`).
    pub failures: Vec<u64>,
    /// Run errors: (id, message).
    pub errors: Vec<(u64, String)>,
    /// Wall time of the campaign, s.
    pub wall_time: f64,
}

impl CampaignSummary {
    /// The totals of `rows`.
    pub fn of(opts: &CampaignOptions, rows: &[Row], wall_time: f64) -> Self {
        let ran: Vec<&Row> = rows.iter().filter(|r| r.error.is_none()).collect();
        let goal = rows.iter().filter(|r| r.goal_reached).count();
        CampaignSummary {
            seed: opts.seed,
            scenarios: rows.len(),
            threads: opts.threads,
            collision_distance: opts.collision_distance,
            duration_cap: opts.duration_cap,
            danger_entries: rows.iter().map(|r| r.danger_entries).sum(),
            scenarios_with_entries: rows.iter().filter(|r| r.danger_entries > 0).count(),
            collisions: rows.iter().map(|r| r.collisions).sum(),
            scenarios_with_collisions: rows.iter().filter(|r| r.collisions > 0).count(),
            goal_reached: goal,
            goal_reached_percent: 100.0 * goal as f64 / rows.len().max(1) as f64,
            goal_blocked: rows.iter().filter(|r| r.goal_blocked()).count(),
            iae_mean: ran.iter().map(|r| r.iae).sum::<f64>() / ran.len().max(1) as f64,
            tc_max: ran.iter().map(|r| r.tc_max).fold(0.0, f64::max),
            failures: rows.iter().filter(|r| r.failed()).map(|r| r.id).collect(),
            errors: rows
                .iter()
                .filter_map(|r| r.error.clone().map(|e| (r.id, e)))
                .collect(),
            wall_time,
        }
    }

    /// The totals as a Markdown report.
    pub fn markdown(&self) -> String {
        let mut t = String::new();
        t += "# Safety campaign\n\n";
        t += &format!(
            "seed {}, {} scenarios, {} threads, wall time {:.1} s{}\n\n",
            self.seed,
            self.scenarios,
            self.threads,
            self.wall_time,
            match self.duration_cap {
                Some(c) => format!(", time limit capped at {c} s"),
                None => String::new(),
            }
        );
        t += "| measure | value |\n|---|---|\n";
        t += &format!(
            "| danger-zone entries | {} (in {} scenarios) |\n",
            self.danger_entries, self.scenarios_with_entries
        );
        t += &format!(
            "| collisions (vehicle pair < {} m, or inside an obstacle) | {} (in {} scenarios) |\n",
            self.collision_distance, self.collisions, self.scenarios_with_collisions
        );
        t += &format!(
            "| goal reached | {} of {} ({:.1} %) |\n",
            self.goal_reached, self.scenarios, self.goal_reached_percent
        );
        t += &format!(
            "| goal missed, blocked (the goal inside a danger zone at the end) | {} |\n",
            self.goal_blocked
        );
        t += &format!("| mean IAE (m) | {:.3} |\n", self.iae_mean);
        t += &format!("| Tc max (CPU time) | {:.4} |\n", self.tc_max);
        t += &format!("| run errors | {} |\n", self.errors.len());
        t += &format!("| failing scenarios | {} |\n", self.failures.len());
        if !self.failures.is_empty() {
            t += "\nFailing scenarios (replay: `auv-formation simulate --scenario failures/<id>.toml --seed <seed> --out DIR`): ";
            t += &self
                .failures
                .iter()
                .map(|id| format!("[{id}](failures/{id}.toml)"))
                .collect::<Vec<_>>()
                .join(", ");
            t += "\n";
        }
        for (id, e) in &self.errors {
            t += &format!("\n- scenario {id}: {e}");
        }
        if !self.errors.is_empty() {
            t += "\n";
        }
        t
    }
}

/// Appends one CSV record (RFC 4180, `\n`-terminated): a field is quoted,
/// its quotes doubled, only when it holds a comma, a quote or a line break.
fn csv_record<S: AsRef<str>>(out: &mut String, fields: &[S]) {
    for (k, f) in fields.iter().enumerate() {
        if k > 0 {
            out.push(',');
        }
        let f = f.as_ref();
        if f.contains([',', '"', '\r', '\n']) {
            out.push('"');
            out.push_str(&f.replace('"', "\"\""));
            out.push('"');
        } else {
            out.push_str(f);
        }
    }
    out.push('\n');
}

/// Write `rows` as `campaign.csv` at `path`.
///
/// # Errors
/// [`Error::Io`] on a write failure.
pub fn write_csv(path: &Path, rows: &[Row]) -> Result<()> {
    let mut text = String::new();
    csv_record(&mut text, &CSV_COLUMNS);
    for r in rows {
        csv_record(&mut text, &r.fields());
    }
    std::fs::write(path, text).map_err(|e| Error::io(path, e))
}

/// The replayable scenario file of a failing scenario.
///
/// # Errors
/// As [`Scenario::to_toml_string`].
pub fn failure_toml(opts: &CampaignOptions, row: &Row, s: &Scenario) -> Result<String> {
    let mut why = Vec::new();
    if row.danger_entries > 0 {
        why.push(format!("{} danger-zone entries", row.danger_entries));
    }
    if row.collisions > 0 {
        why.push(format!("{} collisions", row.collisions));
    }
    if row.goal_blocked() {
        why.push(format!(
            "goal not reached (blocked: at the end the goal lay {:.2} m inside an obstacle's danger zone)",
            -row.goal_danger_margin
        ));
    } else if !row.goal_reached {
        why.push("goal not reached".to_string());
    }
    if let Some(e) = &row.error {
        why.push(format!("run error: {e}"));
    }
    Ok(format!(
        "# Safety campaign (seed {}), scenario {}: {}.\n# Replay: auv-formation simulate --scenario {}.toml --seed {} --out DIR\n{}",
        opts.seed,
        row.id,
        why.join(", "),
        row.id,
        row.seed,
        s.to_toml_string()?
    ))
}

/// Run the campaign: every id of `opts.ids` on `opts.threads` threads, then
/// write `campaign.csv` (rows in id order), `summary.md`, `summary.json`
/// and `failures/<id>.toml` for every failing scenario.
///
/// # Errors
/// A scenario that cannot be generated; file errors. (A scenario whose run
/// fails is a failing row, not an error.)
pub fn run(opts: &CampaignOptions) -> Result<(Vec<Row>, CampaignSummary)> {
    run_with_progress(opts, &|_| {})
}

/// How far a campaign is, as [`run_with_progress`] reports it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Progress {
    /// Scenarios finished so far.
    pub done: usize,
    /// Scenarios of the campaign.
    pub total: usize,
    /// Failing scenarios among those finished.
    pub failing: usize,
}

/// [`run`], calling `progress` once before the first scenario (`done` = 0)
/// and after each finished scenario, from the worker threads (the command
/// line draws its progress bar with it).
///
/// # Errors
/// As [`run`].
pub fn run_with_progress(
    opts: &CampaignOptions,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<(Vec<Row>, CampaignSummary)> {
    let t0 = Instant::now();
    let mut ids = opts.ids.clone();
    ids.sort_unstable();
    ids.dedup();
    let scenarios = ids
        .iter()
        .map(|id| opts.scenario(*id).map(|s| (*id, s)))
        .collect::<Result<Vec<_>>>()?;
    let failures = opts.out.join("failures");
    std::fs::create_dir_all(&failures).map_err(|e| Error::io(&failures, e))?;
    let threads = opts.threads.clamp(1, scenarios.len().max(1));
    let next = AtomicUsize::new(0);
    let rows: Mutex<Vec<Row>> = Mutex::new(Vec::with_capacity(scenarios.len()));
    let total = scenarios.len();
    let done = AtomicUsize::new(0);
    let failed = AtomicUsize::new(0);
    progress(Progress {
        done: 0,
        total,
        failing: 0,
    });
    std::thread::scope(|sc| {
        for _ in 0..threads {
            sc.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::SeqCst);
                let Some((id, s)) = scenarios.get(k) else {
                    break;
                };
                let row = run_scenario(*id, s, opts.collision_distance);
                if row.failed() {
                    failed.fetch_add(1, Ordering::SeqCst);
                }
                if let Ok(mut v) = rows.lock() {
                    v.push(row);
                }
                progress(Progress {
                    done: done.fetch_add(1, Ordering::SeqCst) + 1,
                    total,
                    failing: failed.load(Ordering::SeqCst),
                });
            });
        }
    });
    let mut rows = rows
        .into_inner()
        .map_err(|_| Error::InvalidState("campaign result lock poisoned".into()))?;
    if rows.len() != scenarios.len() {
        return Err(Error::InvalidState(format!(
            "campaign: {} of {} scenarios returned (a worker thread panicked)",
            rows.len(),
            scenarios.len()
        )));
    }
    rows.sort_by_key(|r| r.id);
    for (r, (_, s)) in rows.iter().zip(&scenarios) {
        let path = failures.join(format!("{}.toml", r.id));
        if r.failed() {
            std::fs::write(&path, failure_toml(opts, r, s)?).map_err(|e| Error::io(&path, e))?;
        } else if path.exists() {
            // a stale file of an earlier campaign in the same directory
            std::fs::remove_file(&path).map_err(|e| Error::io(&path, e))?;
        }
    }
    write_csv(&opts.out.join("campaign.csv"), &rows)?;
    let summary = CampaignSummary::of(opts, &rows, t0.elapsed().as_secs_f64());
    let path = opts.out.join("summary.json");
    let json = serde_json::to_string_pretty(&summary)
        .map_err(|e| Error::InvalidState(format!("cannot write JSON: {e}")))?;
    std::fs::write(&path, json + "\n").map_err(|e| Error::io(&path, e))?;
    let path = opts.out.join("summary.md");
    std::fs::write(&path, summary.markdown()).map_err(|e| Error::io(&path, e))?;
    Ok((rows, summary))
}

#[cfg(test)]
mod tests {
    use super::csv_record;

    #[test]
    fn csv_fields_are_quoted_only_when_needed() {
        let mut t = String::new();
        csv_record(&mut t, &["1", "NaN", "true", "-0.25"]);
        csv_record(&mut t, &["a,b", "say \"x\"", "two\nlines", ""]);
        assert_eq!(
            t,
            "1,NaN,true,-0.25\n\"a,b\",\"say \"\"x\"\"\",\"two\nlines\",\n"
        );
    }
}
