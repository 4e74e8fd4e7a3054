//! The `auv-formation` command: thin wrapper over [`auv_formation_cli::main`].

fn main() -> std::process::ExitCode {
    auv_formation_cli::main()
}
