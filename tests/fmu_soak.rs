//! Soak of the two FMUs through their FMI 2.0 functions (dlopen of the
//! built libraries): many controller periods with `fmu_state.history =
//! false` keep the resident set flat, and many instantiate/free cycles of
//! each FMU leak nothing (resident set bounded).
//!
//! The cheap versions (3,000 periods, 100 cycles) run with `cargo test`;
//! the long ones (1,000,000
//! controller periods, 10,000 cycles of each FMU) are `#[ignore]`d and run
//! with `scripts/soak.sh` (`cargo test --release --test fmu_soak --
//! --ignored --nocapture`), which prints the figures.
//!
//! To make a million periods of the real MPC affordable, the soak flies one
//! vehicle (the leader, no followers) with a fixed window P = 1 and a small
//! MLoTFWA budget (2 fireworks, 4 sparks, 2 generations per solve) toward a
//! goal 10⁶ m away; the master integrates the commands with the prediction
//! model, and every 1000 periods a sonar contact (an obstacle 60 m ahead, 30 m
//! aside) is reported for 50 periods, so the tracker's tracks come and go.

mod fmu_support;

use auv_formation::config::Scenario;
use auv_formation::control::model::{Model, VehicleState};
use auv_formation::fmi2::types::fmi2OK;
use fmu_support::{commands, wiring, Inst, Which};
use std::time::Instant;

/// Resident set size of this process, KiB (`VmRSS` of /proc/self/status).
fn rss_kib() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("read /proc/self/status");
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .expect("VmRSS in /proc/self/status")
}

/// The soak scenario: one leader, goal 10⁶ m ahead, P = 1, small budget.
fn scenario_file(dir: &std::path::Path, periods: u64) -> std::path::PathBuf {
    let text = format!(
        r#"
seed = 3
obstacles = []
[simulation]
duration = {duration}
[goal]
position = [1000000.0, 0.0, -100.0]
[[vehicles]]
name = "L"
role = "leader"
position = [0.0, 0.0, -100.0]
[optimizer]
population = 2
sparks = 4
generations = 2
"#,
        duration = periods as f64 * 0.5 + 1.0
    );
    Scenario::from_toml_str(&text).expect("soak scenario is valid");
    let path = dir.join("soak.toml");
    std::fs::write(&path, text).unwrap();
    path
}

/// Figures of a controller soak.
struct ControllerSoak {
    rss_start: u64,
    rss_warm: u64,
    rss_end: u64,
    periods_per_second: f64,
    seconds: f64,
    distance: f64,
}

fn controller_soak(periods: u64, warmup: u64) -> ControllerSoak {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenario_file(dir.path(), periods);
    let c = Inst::new(Which::Controller);
    assert_eq!(c.set_string("scenario", scenario.to_str().unwrap()), fmi2OK);
    assert_eq!(c.set_string("window", "1"), fmi2OK);
    let history = Which::Controller.vr("fmu_state.history");
    assert_eq!(c.set_bools(&[history], &[0]), fmi2OK);
    assert_eq!(c.init(), fmi2OK, "{:?}", c.messages());
    let (reals, ints) = wiring(1);
    let state_vr: Vec<u32> = reals[..10]
        .iter()
        .map(|n| Which::Controller.vr(n))
        .collect();
    let contact_vr: Vec<u32> = reals[10..14]
        .iter()
        .map(|n| Which::Controller.vr(n))
        .collect();
    let count_vr = Which::Controller.vr(&ints[0]);
    let command_vr: Vec<u32> = commands(1)
        .iter()
        .map(|n| Which::Controller.vr(n))
        .collect();
    let s = Scenario::from_toml_str(&std::fs::read_to_string(&scenario).unwrap()).unwrap();
    let (nu_min, nu_max) = s.limits_of(0).velocity_bounds();
    let dt = s.simulation.control_period;
    let model = Model { dt, nu_min, nu_max };
    let mut x = VehicleState {
        eta: [0.0, 0.0, -100.0, 0.0, 0.0],
        nu: [0.0; 5],
    };
    let rss_start = rss_kib();
    let mut rss_warm = rss_start;
    let t0 = Instant::now();
    let mut t_warm = t0;
    for k in 0..periods {
        if k == warmup {
            rss_warm = rss_kib();
            t_warm = Instant::now();
        }
        let mut v = Vec::with_capacity(10);
        v.extend_from_slice(&x.eta);
        v.extend_from_slice(&x.nu);
        assert_eq!(c.set_reals(&state_vr, &v), fmi2OK);
        let seen = k % 1000 >= 950;
        if seen {
            let (s, co) = x.eta[4].sin_cos();
            let p = [
                x.eta[0] + 60.0 * co - 30.0 * s,
                x.eta[1] + 60.0 * s + 30.0 * co,
                x.eta[2],
                5.0,
            ];
            assert_eq!(c.set_reals(&contact_vr, &p), fmi2OK);
        }
        assert_eq!(c.set_ints(&[count_vr], &[i32::from(seen)]), fmi2OK);
        assert_eq!(
            c.step(k as f64 * dt, dt),
            fmi2OK,
            "period {k}: {:?}",
            c.messages()
        );
        let u = c.get_reals(&command_vr);
        assert!(u.iter().all(|a| a.is_finite()), "period {k}: {u:?}");
        model.step(&mut x, &u);
    }
    let rss_end = rss_kib();
    let measured = periods.saturating_sub(warmup).max(1) as f64;
    let elapsed = t_warm.elapsed().as_secs_f64().max(1e-9);
    assert_eq!(c.terminate(), fmi2OK);
    ControllerSoak {
        rss_start,
        rss_warm,
        rss_end,
        periods_per_second: measured / elapsed,
        seconds: t0.elapsed().as_secs_f64(),
        distance: x.eta[0],
    }
}

/// `n` cycles of fmi2Instantiate, fmi2SetupExperiment, fmi2Enter/
/// ExitInitializationMode (the scenario loaded, the plant or the formation
/// built), fmi2Terminate and fmi2FreeInstance: (RSS after the warm-up
/// cycles, RSS at the end) in KiB, and the seconds taken.
fn cycles(which: Which, n: u64, warmup: u64) -> (u64, u64, f64) {
    let guid = which.guid();
    let t0 = Instant::now();
    let mut warm = 0;
    for k in 0..n {
        if k == warmup {
            warm = rss_kib();
        }
        let i = Inst::try_new(which, &guid).expect("instantiate");
        assert_eq!(i.init(), fmi2OK, "{:?}", i.messages());
        assert_eq!(i.terminate(), fmi2OK);
        drop(i);
    }
    (warm, rss_kib(), t0.elapsed().as_secs_f64())
}

/// VmRSS is per process and the test harness runs tests on parallel threads:
/// every measurement holds this lock, so no other test loads libraries or
/// allocates while one is measured.
static MEASURE: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn check_controller(periods: u64, warmup: u64, bound_kib: u64) {
    let _one = MEASURE.lock().unwrap_or_else(|e| e.into_inner());
    let s = controller_soak(periods, warmup);
    let growth = s.rss_end.saturating_sub(s.rss_warm);
    println!(
        "controller soak: {periods} periods in {:.1} s ({:.0} periods/s after warm-up), leader flew {:.0} m; \
         VmRSS start {} KiB, after {warmup} periods {} KiB, end {} KiB (growth {growth} KiB, bound {bound_kib} KiB)",
        s.seconds, s.periods_per_second, s.distance, s.rss_start, s.rss_warm, s.rss_end
    );
    // the leader really flew toward the goal under the controller's commands
    assert!(s.distance > 0.1 * periods as f64 * 0.5, "{} m", s.distance);
    assert!(
        growth <= bound_kib,
        "VmRSS grew {growth} KiB (> {bound_kib} KiB)"
    );
}

fn check_cycles(n: u64, warmup: u64, bound_kib: u64) {
    let _one = MEASURE.lock().unwrap_or_else(|e| e.into_inner());
    for which in [Which::Plant, Which::Controller] {
        let (warm, end, secs) = cycles(which, n, warmup);
        let growth = end.saturating_sub(warm);
        println!(
            "{which:?}: {n} instantiate/initialize/terminate/free cycles in {secs:.1} s; \
             VmRSS after {warmup} cycles {warm} KiB, end {end} KiB (growth {growth} KiB, bound {bound_kib} KiB)"
        );
        assert!(
            growth <= bound_kib,
            "{which:?}: VmRSS grew {growth} KiB (> {bound_kib} KiB)"
        );
    }
}

#[test]
fn controller_periods_flat_memory_short() {
    check_controller(3_000, 1_000, 1024);
}

#[test]
fn instantiate_free_cycles_short() {
    check_cycles(100, 20, 1024);
}

#[test]
#[ignore = "long soak: scripts/soak.sh"]
fn controller_million_periods_flat_memory() {
    check_controller(1_000_000, 10_000, 1024);
}

#[test]
#[ignore = "long soak: scripts/soak.sh"]
fn instantiate_free_ten_thousand_cycles() {
    check_cycles(10_000, 100, 1024);
}
