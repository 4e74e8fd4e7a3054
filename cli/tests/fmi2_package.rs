//! The packager writes a complete `.fmu`: modelDescription.xml generated
//! from the table, the binary under binaries/linux64, resources/ and
//! documentation/ (building and packaging the probe FMU's debug library),
//! and `fmu package` without `--model` ships only the two deliverables.

use auv_formation::fmu;
use auv_formation_cli::fmu::{package, workspace_root};
use std::io::Read;
use std::path::PathBuf;

#[test]
fn package_writes_the_fmu_layout() {
    let out = tempfile::tempdir().unwrap();
    let root = workspace_root();
    let entry = fmu::find("Fmi2Probe").unwrap();
    // Build (`cargo build --profile dev -p Fmi2Probe`) and package the probe.
    let written = package(&root, out.path(), &[entry], "dev", true).unwrap();
    assert_eq!(written, vec![out.path().join("Fmi2Probe.fmu")]);
    let lib = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"))
        .join("debug")
        .join("libFmi2Probe.so");
    let mut z = zip::ZipArchive::new(std::fs::File::open(&written[0]).unwrap()).unwrap();
    let names: Vec<String> = z.file_names().map(|n| n.unwrap().into_owned()).collect();
    for n in [
        "modelDescription.xml",
        "binaries/linux64/Fmi2Probe.so",
        "resources/probe.txt",
        "documentation/index.html",
        "documentation/variables.md",
    ] {
        assert!(names.iter().any(|x| x == n), "{n} missing from {names:?}");
    }
    let mut xml = String::new();
    z.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut xml)
        .unwrap();
    assert_eq!(xml, (entry.model_description)().unwrap());
    let size = z.by_name("binaries/linux64/Fmi2Probe.so").unwrap().size();
    assert_eq!(size, std::fs::metadata(lib).unwrap().len());
    assert!(fmu::find("NoSuchModel").is_none());
}

#[test]
fn the_deliverables_are_the_plant_and_the_controller() {
    let ids: Vec<_> = fmu::deliverables()
        .iter()
        .map(|e| e.model_identifier)
        .collect();
    assert_eq!(ids, ["AuvFormationPlant", "AuvFormationController"]);
    assert!(fmu::registry()
        .iter()
        .any(|e| e.model_identifier == "Fmi2Probe"));
}
