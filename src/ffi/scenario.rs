//! Scenario sources shared by the C constructors: the paper's set-up with a
//! few overrides (`AuvfScenarioConfig`), or a scenario file.

use super::ptr;
use super::FfiError;
use crate::config::Scenario;
use std::ffi::c_char;

/// The most common overrides of the paper's scenario. Get the defaults from
/// [`auvf_scenario_config_default`]; for anything else use a scenario file
/// and the `_new_from_file` constructors.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct AuvfScenarioConfig {
    /// Master seed (current, obstacle motion, optimizer streams).
    pub seed: u64,
    /// Control period T, s (paper: 0.5).
    pub control_period: f64,
    /// Fixed internal integration step of the plant, s (0.05).
    pub plant_step: f64,
    /// Longest run, s (400).
    pub duration: f64,
    /// Whether the unknown ocean current is on (true: the paper's
    /// Gauss–Markov current toward 45°).
    pub current_enabled: bool,
}

/// The paper's scenario: seed 1, T = 0.5 s, plant step 0.05 s, 400 s, current on.
#[no_mangle]
pub extern "C" fn auvf_scenario_config_default() -> AuvfScenarioConfig {
    let s = Scenario::default();
    AuvfScenarioConfig {
        seed: s.seed,
        control_period: s.simulation.control_period,
        plant_step: s.simulation.plant_step,
        duration: s.simulation.duration,
        current_enabled: s.current.kind != crate::config::CurrentKind::None,
    }
}

/// The paper's scenario with the overrides of `c`, validated.
pub(crate) fn from_config(c: &AuvfScenarioConfig) -> Result<Scenario, FfiError> {
    let mut s = Scenario::default();
    s.simulation.control_period = c.control_period;
    s.simulation.plant_step = c.plant_step;
    crate::sim::Overrides {
        seed: Some(c.seed),
        duration: Some(c.duration),
        current: Some(c.current_enabled),
        ..crate::sim::Overrides::default()
    }
    .apply(&mut s)?;
    Ok(s)
}

/// Load and validate a scenario file.
///
/// # Safety
/// `path` must be NULL or a NUL-terminated string.
pub(crate) unsafe fn from_file(path: *const c_char) -> Result<Scenario, FfiError> {
    // SAFETY: forwarded to the caller.
    let path = unsafe { ptr::c_str(path, "scenario_path") }?;
    Ok(Scenario::load(path)?)
}
