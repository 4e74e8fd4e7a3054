//! The `auv-formation` command line: one subcommand per job (open-loop plant
//! runs, closed-loop simulations, the paper's experiments, optimizer
//! benchmarks, the random-scenario safety campaign, the FMUs' packaging),
//! and the figures ([`plot`]). Each subcommand lives in its own file and only
//! translates arguments into calls of the `auv_formation` library, which
//! knows nothing of this crate: the C library and the FMU binaries carry no
//! argument parser, progress bar or plotting.
#![warn(missing_docs)]

pub mod bench_optimizers;
pub mod campaign;
pub mod experiment;
pub mod fmu;
pub mod plant;
pub mod plot;
pub mod simulate;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Command-line arguments.
#[derive(Debug, Parser)]
#[command(
    name = "auv-formation",
    version,
    about = "DMPC formation control of AUVs optimized by MLoTFWA"
)]
pub struct Cli {
    /// What to run.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Validate a scenario file and print it with every default filled in.
    Check {
        /// The scenario file (TOML).
        #[arg(long)]
        scenario: std::path::PathBuf,
    },
    /// Benchmark the optimizers on the paper's Table 7 functions and their
    /// shifted forms; writes DIR/table7.csv, DIR/table7.md, DIR/runs.csv (every run), DIR/convergence.png.
    BenchOptimizers {
        /// Runs per algorithm and function.
        #[arg(long, default_value_t = 50)]
        runs: usize,
        /// `paper` (100 generations, 50 individuals) or `evals=N`; a
        /// comma-separated list runs several.
        #[arg(long, default_value = "paper")]
        budget: String,
        /// Worker threads (results do not depend on it); default: all cores.
        #[arg(long)]
        threads: Option<usize>,
        /// Also run an outside peer optimizer (CMA-ES) on the same problems.
        #[arg(long)]
        with_peers: bool,
        /// Output directory.
        #[arg(long)]
        out: std::path::PathBuf,
        /// Comma-separated algorithms (default: mlotfwa,fwa,lotfwa,pso,gwo).
        #[arg(long)]
        algorithms: Option<String>,
        /// Comma-separated function names (default: all twelve).
        #[arg(long)]
        functions: Option<String>,
        /// Dimension.
        #[arg(long, default_value_t = 30)]
        dim: usize,
        /// Base seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// A TOML file with `[optimizer]`-section keys overriding the
        /// paper's parameters (e.g. `gaussian_as_percent = true`).
        #[arg(long)]
        optimizer_config: Option<std::path::PathBuf>,
    },
    /// Run the plant open-loop and write DIR/plant.csv.
    Plant(plant::PlantArgs),
    /// Build, package and describe the FMI 2.0 Co-Simulation FMUs.
    Fmu {
        /// What to do.
        #[command(subcommand)]
        command: fmu::FmuCommand,
    },
    /// Fly the formation in closed loop; writes DIR/trajectory.csv,
    /// DIR/summary.json, DIR/summary.md and the figures.
    Simulate(simulate::SimulateArgs),
    /// Reproduce the paper's Tables 8–10 over many seeds; writes
    /// DIR/tables.csv and DIR/tables.md.
    Experiment(experiment::ExperimentArgs),
    /// Fly many random feasible scenarios (safety campaign); writes
    /// DIR/campaign.csv, DIR/summary.md, DIR/summary.json and
    /// `DIR/failures/<id>.toml`.
    Campaign(campaign::CampaignArgs),
}

/// Entry point of the binary: parse, run, report errors on stderr.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Run one parsed command.
///
/// # Errors
/// Whatever the command's core call returns.
pub fn run(cli: Cli) -> auv_formation::Result<()> {
    match cli.command {
        Command::Check { scenario } => {
            let s = auv_formation::config::Scenario::load(&scenario)?;
            print!("{}", s.to_toml_string()?);
            eprintln!(
                "{}: valid ({} vehicles, {} obstacles)",
                scenario.display(),
                s.vehicles.len(),
                s.obstacles.len()
            );
            Ok(())
        }
        Command::BenchOptimizers {
            runs,
            budget,
            threads,
            with_peers,
            out,
            algorithms,
            functions,
            dim,
            seed,
            optimizer_config,
        } => {
            let config = match optimizer_config {
                Some(path) => {
                    let text = std::fs::read_to_string(&path)
                        .map_err(|e| auv_formation::Error::io(&path, e))?;
                    toml::from_str(&text).map_err(|e| auv_formation::Error::Parse {
                        path: Some(path.clone()),
                        message: e.to_string(),
                    })?
                }
                None => auv_formation::config::optimizer::OptimizerConfig::default(),
            };
            let algorithms = match algorithms {
                Some(s) => s
                    .split(',')
                    .map(str::parse)
                    .collect::<auv_formation::Result<Vec<auv_formation::optim::Algorithm>>>()?,
                None => auv_formation::optim::Algorithm::ALL.to_vec(),
            };
            let opts = bench_optimizers::BenchOptions {
                runs,
                budgets: bench_optimizers::Budget::parse_list(&budget)?,
                threads: threads
                    .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())),
                with_peers,
                out,
                algorithms,
                functions: functions.map(|s| s.split(',').map(|f| f.trim().to_string()).collect()),
                dim,
                seed,
                progress: true,
                config,
            };
            bench_optimizers::run(&opts).map(|_| ())
        }
        Command::Plant(args) => plant::run(&args),
        Command::Fmu { command } => fmu::run(command),
        Command::Simulate(args) => simulate::main(&args),
        Command::Experiment(args) => experiment::main(&args),
        Command::Campaign(args) => campaign::main(&args),
    }
}
