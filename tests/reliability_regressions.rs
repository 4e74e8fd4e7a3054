//! Regression tests for the failures the property tests and the fuzz
//! targets found (`docs/reliability.md`, section Fuzzing). Each test is the
//! smallest input that failed, before its fix.
#![allow(unsafe_code)]

use auv_formation::config::Scenario;
use auv_formation::ffi::optimizer::*;
use auv_formation::ffi::AuvfStatus;
use auv_formation::sim::build_formation;
use std::ffi::c_void;
use std::ptr::null_mut;
use std::time::Duration;

unsafe extern "C" fn sphere(x: *const f64, dim: usize, _: *mut c_void) -> f64 {
    // SAFETY: the optimizer passes `dim` values.
    unsafe { std::slice::from_raw_parts(x, dim) }
        .iter()
        .map(|v| v * v)
        .sum()
}

/// `auvf_optimizer_new` with a finite but huge `max_time_s` (1e308 s)
/// panicked converting it to a `Duration` (AUVF_STATUS_PANIC); a time limit
/// beyond `Duration`'s range is now no limit.
#[test]
fn a_huge_optimizer_time_limit_is_no_limit() {
    let mut c = auvf_optimizer_config_default();
    c.max_generations = 3;
    for t in [1e308, f64::MAX, 1.9e19] {
        c.max_time_s = t;
        let (lo, hi) = ([-1.0; 2], [1.0; 2]);
        let mut o = null_mut();
        // SAFETY: 2 bounds each, a writable handle slot.
        let s = unsafe { auvf_optimizer_new(&c, lo.as_ptr(), hi.as_ptr(), 2, &mut o) };
        assert_eq!(s, AuvfStatus::Ok, "max_time_s = {t}");
        let mut r = AuvfSolveReport::default();
        // SAFETY: a live handle and a writable report.
        let s =
            unsafe { auvf_optimizer_solve(o, Some(sphere), null_mut(), std::ptr::null(), &mut r) };
        assert_eq!(s, AuvfStatus::Ok);
        assert_eq!(
            r.generations, 3,
            "stopped by the generation limit, not the time"
        );
        // SAFETY: live, not used afterwards.
        unsafe { auvf_optimizer_free(o) };
    }
}

/// The same in a scenario: `optimizer.time_limit_ms = 1e308` validates and
/// building the controller panicked in `OptimizerConfig::limits`.
#[test]
fn a_huge_scenario_time_limit_is_no_limit() {
    let text = format!("{}\n[optimizer]\ntime_limit_ms = 1e308\n", "seed = 3");
    let s = Scenario::from_toml_str(&text).unwrap();
    assert_eq!(s.optimizer.limits().max_time, Some(Duration::MAX));
    build_formation(&s, s.seed).unwrap();
}
