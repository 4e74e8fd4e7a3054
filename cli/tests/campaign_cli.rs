//! `auv-formation campaign` end to end: the command writes the rows of the
//! library's runner (compute time aside), and a saved failure replays its
//! row through `auv-formation simulate --scenario failures/<id>.toml --seed …`.

use auv_formation::campaign::{self, CampaignOptions, CSV_COLUMNS};
use std::path::Path;
use std::process::{Command, Stdio};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_auv-formation"))
}

/// The records of a CSV written by the campaign (no quoting needed: every
/// field is a number or a boolean).
fn records(path: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

#[test]
fn the_command_writes_the_runner_rows_and_a_failure_replays() {
    let dir = tempfile::tempdir().unwrap();
    let status = bin()
        .args([
            "campaign",
            "--scenarios",
            "3",
            "--seed",
            "11",
            "--duration",
            "2",
            "--threads",
            "2",
            "--quiet",
            "--out",
        ])
        .arg(dir.path())
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert!(status.success());
    let mut opts = CampaignOptions::new(11, 3, dir.path().join("lib"));
    opts.threads = 1;
    opts.duration_cap = Some(2.0);
    let (rows, _) = campaign::run(&opts).unwrap();
    let cli = records(&dir.path().join("campaign.csv"));
    assert_eq!(cli[0], CSV_COLUMNS);
    assert_eq!(cli.len(), rows.len() + 1);
    let tc = CSV_COLUMNS.iter().position(|c| *c == "tc_max").unwrap();
    for (mut line, row) in cli[1..].iter().cloned().zip(&rows) {
        let mut want = row.fields().to_vec();
        line.remove(tc);
        want.remove(tc);
        assert_eq!(line, want);
    }
    // 2 s reaches no goal: every scenario failed and was saved; replay one
    let row = &rows[2];
    assert!(row.failed());
    let replay = tempfile::tempdir().unwrap();
    let status = bin()
        .args(["simulate", "--scenario"])
        .arg(dir.path().join("failures").join("2.toml"))
        .args([
            "--seed",
            &row.seed.to_string(),
            "--no-plots",
            "--quiet",
            "--out",
        ])
        .arg(replay.path())
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert!(status.success());
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(replay.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(json["danger_entries"], row.danger_entries);
    assert_eq!(json["goal_reached"], row.goal_reached);
    let iae = json["iae"].as_f64().unwrap();
    assert!(
        (iae - row.iae).abs() <= 1e-12 * row.iae.abs(),
        "{iae} vs {}",
        row.iae
    );
}
