//! `auv-formation plant`: run the plant open-loop (every vehicle holds the
//! same body-acceleration command through its inner loop) and write
//! `DIR/plant.csv`, one row per vehicle per output instant. The columns are
//! documented in `docs/plant.md`.

use auv_formation::config::Scenario;
use auv_formation::plant::{Contact, Ocean};
use auv_formation::{Error, Result};
use std::path::{Path, PathBuf};

/// Arguments of the `plant` subcommand.
#[derive(Debug, Clone, clap::Args)]
pub struct PlantArgs {
    /// The scenario file (TOML).
    #[arg(long)]
    pub scenario: PathBuf,
    /// Run length, s (default: the scenario's `simulation.duration`).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Body-acceleration command held by every vehicle, e.g.
    /// `surge=0.1,yaw=0.01` (keys surge, sway, heave in m/s²; pitch, yaw in
    /// rad/s²; missing keys are 0).
    #[arg(long, default_value = "")]
    pub command: String,
    /// Output interval, s (default: the scenario's control period).
    #[arg(long)]
    pub interval: Option<f64>,
    /// Override the scenario's seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Output directory (created if missing).
    #[arg(long)]
    pub out: PathBuf,
}

/// The CSV header (see `docs/plant.md` for units).
pub const CSV_HEADER: [&str; 21] = [
    "t",
    "vehicle",
    "x",
    "y",
    "z",
    "theta",
    "psi",
    "u",
    "v",
    "w",
    "q",
    "r",
    "thrust_surge",
    "thrust_sway",
    "thrust_heave",
    "rudder_h",
    "rudder_v",
    "current_x",
    "current_y",
    "current_z",
    "contacts",
];

/// Parse `surge=0.1,yaw=0.01` into (u̇, v̇, ẇ, q̇, ṙ).
///
/// # Errors
/// [`Error::InvalidInput`] for an unknown key, a repeated key, a missing
/// `=` or a value that is not a finite number.
pub fn parse_command(text: &str) -> Result<[f64; 5]> {
    const KEYS: [&str; 5] = ["surge", "sway", "heave", "pitch", "yaw"];
    let mut out = [0.0; 5];
    let mut seen = [false; 5];
    for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (k, v) = part.split_once('=').ok_or_else(|| {
            Error::input(
                "--command",
                format!("`{part}` is not of the form key=value"),
            )
        })?;
        let k = k.trim();
        let i = KEYS.iter().position(|x| *x == k).ok_or_else(|| {
            Error::input(
                "--command",
                format!("unknown key `{k}` (expected one of {})", KEYS.join(", ")),
            )
        })?;
        if seen[i] {
            return Err(Error::input("--command", format!("`{k}` given twice")));
        }
        seen[i] = true;
        let x: f64 = v
            .trim()
            .parse()
            .map_err(|_| Error::input("--command", format!("`{}` is not a number", v.trim())))?;
        if !x.is_finite() {
            return Err(Error::input("--command", format!("`{k}` must be finite")));
        }
        out[i] = x;
    }
    Ok(out)
}

/// Run the plant open-loop for `duration` seconds with every vehicle holding
/// `command`, writing a row per vehicle every `interval` seconds (and at the
/// end) to `dir/plant.csv`. Returns the file's path.
///
/// # Errors
/// [`Error::InvalidInput`] for a non-positive or non-finite duration or
/// interval, [`Error::Io`] when the file cannot be written, and whatever
/// [`Ocean::new`] or [`Ocean::advance`] return.
pub fn run_plant(
    scenario: &Scenario,
    command: [f64; 5],
    duration: f64,
    interval: f64,
    dir: &Path,
) -> Result<PathBuf> {
    if !(duration.is_finite() && duration > 0.0) {
        return Err(Error::input(
            "--duration",
            format!("{duration}: must be > 0"),
        ));
    }
    if !(interval.is_finite() && interval > 0.0) {
        return Err(Error::input(
            "--interval",
            format!("{interval}: must be > 0"),
        ));
    }
    let mut ocean = Ocean::new(scenario)?;
    for i in 0..ocean.n_vehicles() {
        ocean.set_command(i, command)?;
    }
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let path = dir.join("plant.csv");
    let csv_err = |e: csv::Error| Error::Io {
        path: path.clone(),
        source: std::io::Error::other(e.to_string()),
    };
    let mut w = csv::Writer::from_path(&path).map_err(csv_err)?;
    w.write_record(CSV_HEADER).map_err(csv_err)?;
    let mut contacts: Vec<Contact> = Vec::with_capacity(scenario.obstacles.len());
    let steps = (duration / interval - 1e-9).ceil().max(1.0) as u64;
    write_rows(&mut w, &ocean, &mut contacts).map_err(csv_err)?;
    let mut t_prev = 0.0;
    for k in 1..=steps {
        let t = (k as f64 * interval).min(duration);
        ocean.advance(t - t_prev)?;
        t_prev = t;
        write_rows(&mut w, &ocean, &mut contacts).map_err(csv_err)?;
    }
    w.flush().map_err(|e| Error::io(&path, e))?;
    Ok(path)
}

fn write_rows(
    w: &mut csv::Writer<std::fs::File>,
    ocean: &Ocean,
    contacts: &mut Vec<Contact>,
) -> std::result::Result<(), csv::Error> {
    let c = ocean.current();
    for i in 0..ocean.n_vehicles() {
        let v = ocean.vehicle(i);
        // the index is valid, so this cannot fail
        let n = match ocean.sonar_contacts(i, contacts) {
            Ok(()) => contacts.len(),
            Err(_) => 0,
        };
        let mut rec: Vec<String> = Vec::with_capacity(CSV_HEADER.len());
        rec.push(ocean.time().to_string());
        rec.push(ocean.names()[i].clone());
        rec.extend(v.eta.iter().map(|x| x.to_string()));
        rec.extend(v.nu.iter().map(|x| x.to_string()));
        rec.extend(v.thrusts.iter().map(|x| x.to_string()));
        rec.extend(v.rudders.iter().map(|x| x.to_string()));
        rec.extend(c.iter().map(|x| x.to_string()));
        rec.push(n.to_string());
        w.write_record(&rec)?;
    }
    Ok(())
}

/// Run the subcommand.
///
/// # Errors
/// As [`Scenario::load`], [`parse_command`] and [`run_plant`].
pub fn run(args: &PlantArgs) -> Result<()> {
    let mut scenario = Scenario::load(&args.scenario)?;
    if let Some(s) = args.seed {
        scenario.seed = s;
    }
    let command = parse_command(&args.command)?;
    let duration = args.duration.unwrap_or(scenario.simulation.duration);
    let interval = args.interval.unwrap_or(scenario.simulation.control_period);
    let path = run_plant(&scenario, command, duration, interval, &args.out)?;
    eprintln!("wrote {}", path.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_parse() {
        assert_eq!(
            parse_command("surge=0.1, yaw=-0.01").unwrap(),
            [0.1, 0.0, 0.0, 0.0, -0.01]
        );
        assert_eq!(parse_command("").unwrap(), [0.0; 5]);
        for bad in ["roll=1", "surge", "surge=x", "surge=1,surge=2", "yaw=inf"] {
            assert!(parse_command(bad).is_err(), "{bad}");
        }
    }
}
