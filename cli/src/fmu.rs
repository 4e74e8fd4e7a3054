//! `auv-formation fmu …`: builds and packages the FMUs of
//! [`auv_formation::fmu::registry`], prints their `modelDescription.xml` or their
//! Markdown variable reference.
//!
//! `package` runs `cargo build --release -p <id>…` in the workspace, then
//! writes `<out>/<id>.fmu` (zip, deflate) with `modelDescription.xml`,
//! `binaries/<platform>/<id>.<ext>`, `resources/` (a copy of
//! `fmu/<id>/resources/`) and `documentation/` (`index.html` and the
//! variable reference `variables.md`). Entries carry a fixed date, so the
//! same build gives the same archive.
//!
//! `systems` writes, beside the packaged FMUs, the files other co-simulation
//! tools load (see [`auv_formation::fmu::systems`] and `docs/integration.md`).

use auv_formation::fmu::FmuEntry;
use auv_formation::{Error, Result};
use clap::Subcommand;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace root: the parent of this crate's source directory.
pub fn workspace_root() -> PathBuf {
    let cli = Path::new(env!("CARGO_MANIFEST_DIR"));
    cli.parent().unwrap_or(cli).to_path_buf()
}

/// The `fmu` subcommands.
#[derive(Debug, Subcommand)]
pub enum FmuCommand {
    /// Build the FMU libraries in release mode and write `<out>/<id>.fmu`.
    Package {
        /// Output directory.
        #[arg(long, default_value = "target/fmu")]
        out: PathBuf,
        /// Only these model identifiers (default: the plant and the
        /// controller; the test fixture `Fmi2Probe` only when named).
        #[arg(long = "model")]
        models: Vec<String>,
        /// Package libraries already built in `target/<profile>` instead of building.
        #[arg(long)]
        no_build: bool,
        /// Cargo profile to build and package (`release` or `dev`).
        #[arg(long, default_value = "release")]
        profile: String,
        /// The workspace root (default: the one this binary was built from).
        #[arg(long)]
        workspace: Option<PathBuf>,
    },
    /// Print the `modelDescription.xml` of one FMU.
    Describe {
        /// Model identifier.
        model: String,
    },
    /// Print the Markdown variable reference of the FMUs.
    Docs {
        /// Only these model identifiers (default: every FMU).
        models: Vec<String>,
    },
    /// List the FMUs with their GUIDs.
    List,
    /// Write the system files of the plant and controller FMUs into `<out>`
    /// (which must hold the packaged FMUs): `AuvFormation.ssp` (SSP 1.0),
    /// `OspSystemStructure.xml` and `<id>_OspModelDescription.xml` (OSP).
    Systems {
        /// Directory of the packaged FMUs, and of the files written.
        #[arg(long, default_value = "target/fmu")]
        out: PathBuf,
        /// Communication step of `OspSystemStructure.xml` in s (the paper's control period).
        #[arg(long, default_value_t = 0.5)]
        step_size: f64,
    },
}

/// Runs one `fmu` subcommand.
///
/// # Errors
/// Unknown model identifiers, a failed build, I/O failures.
pub fn run(cmd: FmuCommand) -> Result<()> {
    match cmd {
        FmuCommand::Package {
            out,
            models,
            no_build,
            profile,
            workspace,
        } => {
            let root = workspace.unwrap_or_else(workspace_root);
            let entries = if models.is_empty() {
                auv_formation::fmu::deliverables()
            } else {
                select(&models)?
            };
            let paths = package(&root, &out, &entries, &profile, !no_build)?;
            for p in paths {
                println!("{}", p.display());
            }
            Ok(())
        }
        FmuCommand::Describe { model } => {
            let e = select(std::slice::from_ref(&model))?[0];
            print!("{}", (e.model_description)().map_err(Error::InvalidState)?);
            Ok(())
        }
        FmuCommand::Docs { models } => {
            for e in select(&models)? {
                println!("{}", (e.markdown)().map_err(Error::InvalidState)?);
            }
            Ok(())
        }
        FmuCommand::Systems { out, step_size } => {
            if !(step_size.is_finite() && step_size > 0.0) {
                return Err(Error::input(
                    "step-size",
                    "must be a positive number of seconds",
                ));
            }
            for p in auv_formation::fmu::systems::write_all(&out, step_size)
                .map_err(Error::InvalidState)?
            {
                println!("{}", p.display());
            }
            Ok(())
        }
        FmuCommand::List => {
            for e in auv_formation::fmu::registry() {
                println!(
                    "{}\t{}",
                    e.model_identifier,
                    (e.guid)().map_err(Error::InvalidState)?
                );
            }
            Ok(())
        }
    }
}

fn select(models: &[String]) -> Result<Vec<FmuEntry>> {
    if models.is_empty() {
        return Ok(auv_formation::fmu::registry());
    }
    models
        .iter()
        .map(|m| {
            auv_formation::fmu::find(m).ok_or_else(|| {
                let known: Vec<_> = auv_formation::fmu::registry()
                    .iter()
                    .map(|e| e.model_identifier)
                    .collect();
                Error::input(
                    "model",
                    format!("unknown FMU `{m}` (known: {})", known.join(", ")),
                )
            })
        })
        .collect()
}

/// `(FMI platform directory, library prefix, library extension)` of this host.
pub fn platform() -> Result<(&'static str, &'static str, &'static str)> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Ok(("linux64", "lib", "so")),
        ("linux", "x86") => Ok(("linux32", "lib", "so")),
        ("macos", _) => Ok(("darwin64", "lib", "dylib")),
        ("windows", "x86_64") => Ok(("win64", "", "dll")),
        (os, arch) => Err(Error::InvalidState(format!(
            "no FMI 2.0 platform name for {os}/{arch}"
        ))),
    }
}

/// Builds (if `build`) and packages `entries` into `out`; returns the `.fmu` paths.
///
/// # Errors
/// A failed `cargo build`, a missing library, I/O failures.
pub fn package(
    root: &Path,
    out: &Path,
    entries: &[FmuEntry],
    profile: &str,
    build: bool,
) -> Result<Vec<PathBuf>> {
    let (platform, prefix, ext) = platform()?;
    if build {
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let mut cmd = Command::new(cargo);
        cmd.arg("build")
            .arg("--manifest-path")
            .arg(root.join("Cargo.toml"))
            .arg("--profile")
            .arg(profile);
        for e in entries {
            cmd.arg("-p").arg(e.model_identifier);
        }
        let status = cmd
            .status()
            .map_err(|e| Error::InvalidState(format!("cannot run cargo: {e}")))?;
        if !status.success() {
            return Err(Error::InvalidState(format!(
                "cargo build of the FMUs failed ({status})"
            )));
        }
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let lib_dir = target.join(if profile == "dev" { "debug" } else { profile });
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let mut written = Vec::new();
    for e in entries {
        let id = e.model_identifier;
        let lib = lib_dir.join(format!("{prefix}{id}.{ext}"));
        let fmu = out.join(format!("{id}.fmu"));
        write_fmu(
            &fmu,
            e,
            &lib,
            &format!("binaries/{platform}/{id}.{ext}"),
            &root.join("fmu").join(id).join("resources"),
        )?;
        written.push(fmu);
    }
    Ok(written)
}

fn zip_err(path: &Path) -> impl Fn(zip::result::ZipError) -> Error + '_ {
    move |e| Error::InvalidState(format!("{}: {e}", path.display()))
}

fn write_fmu(
    fmu: &Path,
    e: &FmuEntry,
    lib: &Path,
    lib_entry: &str,
    resources: &Path,
) -> Result<()> {
    use zip::write::SimpleFileOptions;
    let binary = std::fs::read(lib).map_err(|err| Error::io(lib, err))?;
    let description = (e.model_description)().map_err(Error::InvalidState)?;
    let markdown = (e.markdown)().map_err(Error::InvalidState)?;
    let file = std::fs::File::create(fmu).map_err(|err| Error::io(fmu, err))?;
    let mut z = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let zerr = zip_err(fmu);
    let add = |z: &mut zip::ZipWriter<std::fs::File>,
               name: &str,
               bytes: &[u8],
               mode: u32|
     -> Result<()> {
        z.start_file(name, opts.unix_permissions(mode))
            .map_err(&zerr)?;
        z.write_all(bytes).map_err(|err| Error::io(fmu, err))
    };
    add(
        &mut z,
        "modelDescription.xml",
        description.as_bytes(),
        0o644,
    )?;
    for dir in [
        "binaries/",
        &lib_entry[..lib_entry.rfind('/').unwrap_or(0) + 1],
        "resources/",
        "documentation/",
    ] {
        z.add_directory(dir, opts.unix_permissions(0o755))
            .map_err(&zerr)?;
    }
    add(&mut z, lib_entry, &binary, 0o755)?;
    let index = format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{id}</title></head><body>\n<h1>{id}</h1>\n<p>See <a href=\"variables.md\">variables.md</a> for every variable (value reference, unit, start, range).</p>\n</body></html>\n",
        id = e.model_identifier
    );
    add(&mut z, "documentation/index.html", index.as_bytes(), 0o644)?;
    add(
        &mut z,
        "documentation/variables.md",
        markdown.as_bytes(),
        0o644,
    )?;
    if resources.is_dir() {
        let mut files = Vec::new();
        collect(resources, &mut files)?;
        files.sort();
        for f in files {
            let rel = f.strip_prefix(resources).unwrap_or(&f);
            let name = format!("resources/{}", rel.to_string_lossy().replace('\\', "/"));
            if f.is_dir() {
                z.add_directory(format!("{name}/"), opts.unix_permissions(0o755))
                    .map_err(&zerr)?;
            } else {
                let bytes = std::fs::read(&f).map_err(|err| Error::io(&f, err))?;
                add(&mut z, &name, &bytes, 0o644)?;
            }
        }
    }
    z.finish().map_err(&zerr)?;
    Ok(())
}

fn collect(dir: &Path, out: &mut Vec<PathBuf>) -> Result<()> {
    for entry in std::fs::read_dir(dir).map_err(|e| Error::io(dir, e))? {
        let p = entry.map_err(|e| Error::io(dir, e))?.path();
        out.push(p.clone());
        if p.is_dir() {
            collect(&p, out)?;
        }
    }
    Ok(())
}
