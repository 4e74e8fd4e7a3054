//! `auv-formation campaign`: the random-scenario safety campaign of
//! [`auv_formation::campaign`] — N feasible random worlds flown in parallel, written
//! as `campaign.csv`, `summary.md`, `summary.json` and `failures/<id>.toml`,
//! with a progress bar on stderr drawn from the campaign's progress reports.

use auv_formation::campaign::{self, CampaignOptions};
use auv_formation::{Error, Result};
use std::path::PathBuf;

/// Arguments of `campaign`.
#[derive(Debug, Clone, clap::Args)]
pub struct CampaignArgs {
    /// Number of scenarios (ids 0..N).
    #[arg(long, default_value_t = 200)]
    pub scenarios: u64,
    /// Master seed S of the campaign.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Run only this scenario id (one row; for distributed runners).
    #[arg(long)]
    pub only: Option<u64>,
    /// Worker threads over the scenarios (results do not depend on it);
    /// default: all cores.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Cap every scenario's time limit, s (smoke runs; saved in the
    /// failure files, so replays see it).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Two vehicles closer than this collide, m (default: the hull length).
    #[arg(long, default_value_t = auv_formation::plant::model::LENGTH)]
    pub collision_distance: f64,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
    /// No progress bar and no summary on stdout.
    #[arg(long)]
    pub quiet: bool,
}

/// The `campaign` command.
///
/// # Errors
/// Invalid arguments, generator and file errors.
pub fn main(args: &CampaignArgs) -> Result<()> {
    let mut opts = CampaignOptions::new(args.seed, args.scenarios, &args.out);
    if let Some(id) = args.only {
        opts.ids = vec![id];
    }
    if opts.ids.is_empty() {
        return Err(Error::input("--scenarios", "must be at least 1"));
    }
    if let Some(t) = args.threads {
        if t == 0 {
            return Err(Error::input("--threads", "must be at least 1"));
        }
        opts.threads = t;
    }
    if let Some(d) = args.duration {
        if !(d.is_finite() && d > 0.0) {
            return Err(Error::input("--duration", format!("{d}: must be > 0")));
        }
        opts.duration_cap = Some(d);
    }
    if !(args.collision_distance.is_finite() && args.collision_distance >= 0.0) {
        return Err(Error::input(
            "--collision-distance",
            format!("{}: must be >= 0", args.collision_distance),
        ));
    }
    opts.collision_distance = args.collision_distance;
    std::fs::create_dir_all(&args.out).map_err(|e| Error::io(&args.out, e))?;
    let bar = if args.quiet {
        indicatif::ProgressBar::hidden()
    } else {
        let b = indicatif::ProgressBar::new(0);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} [{elapsed_precise}] {bar:40} {pos}/{len} scenarios {msg}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    };
    let result = campaign::run_with_progress(&opts, &|p| {
        if p.done == 0 {
            bar.set_length(p.total as u64);
            return;
        }
        bar.inc(1);
        if p.failing > 0 {
            bar.set_message(format!("({} failing)", p.failing));
        }
    });
    bar.finish_and_clear();
    let (_, summary) = result?;
    if !args.quiet {
        print!("{}", summary.markdown());
    }
    Ok(())
}
