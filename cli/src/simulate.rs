//! `auv-formation simulate`: one closed-loop run of the plant and the DMPC
//! formation, writing `trajectory.csv`, `summary.json`, `summary.md` and the
//! figures of [`crate::plot`]; with faults reported (see
//! [`auv_formation::control::fault`]), also `faults.csv`: one row per change of a
//! vehicle's fault set.

use auv_formation::config::control::WindowMode;
use auv_formation::config::Scenario;
use auv_formation::metrics::Summary;
use auv_formation::sim::{Overrides, RunOutput, Window, WorldKind};
use auv_formation::{Error, Result};
use std::path::{Path, PathBuf};

/// Arguments of `simulate`.
#[derive(Debug, Clone, clap::Args)]
pub struct SimulateArgs {
    /// The scenario file (TOML).
    #[arg(long)]
    pub scenario: PathBuf,
    /// Optimizer: mlotfwa, fwa, lotfwa, pso or gwo (default: the scenario's).
    #[arg(long)]
    pub optimizer: Option<String>,
    /// Prediction window: `adaptive` or a fixed P (1, 2, …).
    #[arg(long)]
    pub window: Option<String>,
    /// Seed of the run (plant randomness and optimizer streams; default:
    /// the scenario's).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
    /// `plant` (the rigid-body plant, default) or `ideal` (the prediction
    /// model itself, for diagnosis).
    #[arg(long, default_value = "plant")]
    pub world: String,
    /// Solve the agents on this many threads (results are identical).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Skip the figures.
    #[arg(long)]
    pub no_plots: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// The overrides of the command-line flags `--optimizer`, `--window` and
/// `--seed`.
///
/// # Errors
/// [`Error::InvalidInput`] for an unknown optimizer or window.
pub fn overrides(
    optimizer: Option<&str>,
    window: Option<&str>,
    seed: Option<u64>,
) -> Result<Overrides> {
    Ok(Overrides {
        seed,
        optimizer: optimizer.map(str::parse).transpose()?,
        window: window.map(|w| Window::parse(w, "--window")).transpose()?,
        ..Overrides::default()
    })
}

/// Run the closed loop of `s` in the given world, with an optional
/// progress bar.
///
/// # Errors
/// As [`auv_formation::sim::simulate`].
pub fn simulate(s: &Scenario, world: WorldKind, record: bool, progress: bool) -> Result<RunOutput> {
    if !progress {
        return auv_formation::sim::simulate(s, world, record, &mut |_, _| {});
    }
    let bar = indicatif::ProgressBar::new(s.control_steps() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{spinner} [{elapsed_precise}] {bar:40} {pos}/{len} periods",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let out = auv_formation::sim::simulate(s, world, record, &mut |k, n| {
        bar.set_length(n as u64);
        bar.set_position(k as u64);
    });
    bar.finish_and_clear();
    out
}

/// The `simulate` command.
///
/// # Errors
/// Scenario, run and file errors.
pub fn main(args: &SimulateArgs) -> Result<()> {
    let mut s = Scenario::load(&args.scenario)?;
    let world = parse_world(&args.world)?;
    Overrides {
        threads: args.threads,
        ..overrides(args.optimizer.as_deref(), args.window.as_deref(), args.seed)?
    }
    .apply(&mut s)?;
    std::fs::create_dir_all(&args.out).map_err(|e| Error::io(&args.out, e))?;
    let out = simulate(&s, world, true, !args.quiet)?;
    write_outputs(&args.out, &s, &out, !args.no_plots)?;
    print!("{}", run_markdown(&s, &out));
    Ok(())
}

/// The world of the `--world` flag.
///
/// # Errors
/// [`Error::InvalidInput`] naming `--world`.
pub fn parse_world(text: &str) -> Result<WorldKind> {
    text.parse()
        .map_err(|_| Error::input("--world", format!("`{text}`: expected `plant` or `ideal`")))
}

/// Write `trajectory.csv`, `summary.json`, `summary.md` and (optionally) the
/// figures into `dir`.
///
/// # Errors
/// [`Error::Io`] on a write failure.
pub fn write_outputs(dir: &Path, s: &Scenario, out: &RunOutput, plots: bool) -> Result<()> {
    let path = dir.join("trajectory.csv");
    let mut w = csv::Writer::from_path(&path).map_err(|e| csv_err(&path, e))?;
    w.write_record([
        "t",
        "vehicle",
        "name",
        "x",
        "y",
        "z",
        "theta_deg",
        "psi_deg",
        "u",
        "v",
        "w",
        "q",
        "r",
        "x_desired",
        "y_desired",
        "z_desired",
        "window",
        "cmd_u",
        "cmd_v",
        "cmd_w",
        "cmd_q",
        "cmd_r",
        "thrust_surge",
        "thrust_sway",
        "thrust_heave",
        "rudder_horizontal_deg",
        "rudder_vertical_deg",
        "danger_margin",
        "nearest_vehicle",
        "tc",
    ])
    .map_err(|e| csv_err(&path, e))?;
    for r in &out.records {
        for (i, v) in r.vehicles.iter().enumerate() {
            let mut row = vec![
                format!("{}", r.t),
                i.to_string(),
                s.vehicles[i].name.clone(),
            ];
            row.extend(v.eta[..3].iter().map(|x| format!("{x}")));
            row.push(format!("{}", v.eta[3].to_degrees()));
            row.push(format!("{}", v.eta[4].to_degrees()));
            row.extend(v.nu.iter().map(|x| format!("{x}")));
            row.extend(v.desired.iter().map(|x| format!("{x}")));
            row.push(v.window.to_string());
            row.extend(v.command.iter().map(|x| format!("{x}")));
            row.extend(v.thrust.iter().map(|x| format!("{x}")));
            row.extend(v.rudder.iter().map(|x| format!("{}", x.to_degrees())));
            row.push(format!("{}", v.danger_margin));
            row.push(format!("{}", v.nearest_vehicle));
            row.push(format!("{}", v.tc));
            w.write_record(&row).map_err(|e| csv_err(&path, e))?;
        }
    }
    w.flush().map_err(|e| Error::io(&path, e))?;
    if !out.fault_changes.is_empty() {
        let path = dir.join("faults.csv");
        let mut w = csv::Writer::from_path(&path).map_err(|e| csv_err(&path, e))?;
        w.write_record(["t", "vehicle", "name", "bits", "faults"])
            .map_err(|e| csv_err(&path, e))?;
        for (t, i, f) in &out.fault_changes {
            w.write_record([
                format!("{t}"),
                i.to_string(),
                s.vehicles[*i].name.clone(),
                f.bits().to_string(),
                f.names().join("+"),
            ])
            .map_err(|e| csv_err(&path, e))?;
        }
        w.flush().map_err(|e| Error::io(&path, e))?;
    }
    let path = dir.join("summary.json");
    let json = serde_json::to_string_pretty(&out.summary)
        .map_err(|e| Error::InvalidState(format!("cannot write JSON: {e}")))?;
    std::fs::write(&path, json + "\n").map_err(|e| Error::io(&path, e))?;
    let path = dir.join("summary.md");
    std::fs::write(&path, run_markdown(s, out)).map_err(|e| Error::io(&path, e))?;
    if plots {
        let names: Vec<String> = s.vehicles.iter().map(|v| v.name.clone()).collect();
        crate::plot::write_figures(
            dir,
            &out.records,
            &names,
            s.zones.obstacle_danger,
            s.zones.vehicle_danger,
        )?;
    }
    Ok(())
}

fn csv_err(path: &Path, e: csv::Error) -> Error {
    Error::io(path, std::io::Error::other(e.to_string()))
}

fn window_name(s: &Scenario) -> String {
    match s.controller.window {
        WindowMode::Adaptive => "adaptive".into(),
        WindowMode::Fixed => s.controller.fixed_window.to_string(),
    }
}

/// The report of a run: [`summary_markdown`] and, when the goal was missed
/// with the goal itself inside an obstacle's danger zone, a line saying so
/// (the goal could not be reached without entering the zone).
pub fn run_markdown(s: &Scenario, out: &RunOutput) -> String {
    let mut t = summary_markdown(s, &out.summary);
    if !out.summary.goal_reached && out.goal_danger_margin < 0.0 {
        t += &format!(
            "\nThe goal was blocked: at the end it lay {:.2} m inside an obstacle's danger zone.\n",
            -out.goal_danger_margin
        );
    }
    t
}

/// The summary as a Markdown report.
pub fn summary_markdown(s: &Scenario, m: &Summary) -> String {
    let mut t = String::new();
    t += "# Closed-loop run\n\n";
    t += &format!(
        "optimizer `{}`, window `{}`, seed {}, {} vehicles, {} obstacles, {} periods ({:.1} s)\n\n",
        s.optimizer.algorithm.name(),
        window_name(s),
        s.seed,
        s.vehicles.len(),
        s.obstacles.len(),
        m.steps,
        m.duration
    );
    t += "| metric | value |\n|---|---|\n";
    t += &format!("| IAE (m) | {:.3} |\n", m.iae);
    t += &format!("| GS (°/step) | {:.3} |\n", m.gs);
    t += &format!("| VC | {:.3} |\n", m.vc);
    t += &format!("| Tc mean (CPU time) | {:.5} |\n", m.tc_mean);
    t += &format!("| Tc max (CPU time) | {:.5} |\n", m.tc_max);
    t += &format!(
        "| Tc by wall time, mean / max | {:.5} / {:.5} |\n",
        m.tc_wall_mean, m.tc_wall_max
    );
    t += &format!(
        "| danger-zone entries | {} ({:.2} s inside) |\n",
        m.danger_entries, m.danger_time
    );
    t += &format!("| min separation (m) | {:.2} |\n", m.min_separation);
    t += &format!("| min danger margin (m) | {:.2} |\n", m.min_danger_margin);
    t += &format!("| goal error (m) | {:.2} |\n", m.goal_error);
    t += &format!(
        "| time to goal (s) | {:.1}{} |\n",
        m.time_to_goal,
        if m.goal_reached { "" } else { " (not reached)" }
    );
    t += &format!("| mean window | {:.2} |\n", m.mean_window);
    t += &format!(
        "| infeasible / failed solves | {} / {} |\n",
        m.infeasible_solves, m.failed_solves
    );
    t += "\n| vehicle | Tc mean | Tc max | path (m) |\n|---|---|---|---|\n";
    for (i, v) in s.vehicles.iter().enumerate() {
        t += &format!(
            "| {} | {:.5} | {:.5} | {:.1} |\n",
            v.name, m.tc_mean_per_vehicle[i], m.tc_max_per_vehicle[i], m.path_length[i]
        );
    }
    t += "\n| obstacle | min distance to its danger zone (m) |\n|---|---|\n";
    for (l, o) in s.obstacles.iter().enumerate() {
        t += &format!("| {} | {:.2} |\n", o.name, m.min_obstacle_margin[l]);
    }
    t
}
