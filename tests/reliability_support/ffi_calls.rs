//! Random call sequences over the C ABI (`auv_formation::ffi`): optimizer,
//! plant, agent, formation and metrics handles, called in any order with
//! any values (NaN, ±inf, huge, NULL where a pointer may be tested, wrong
//! lengths, out-of-range indices). Shared by the fuzz target `ffi_calls`
//! and the property test in `tests/reliability_ffi.rs`.
//!
//! The properties checked after every call: no call returns
//! `AUVF_STATUS_PANIC` (a panic caught at the boundary is a bug); every
//! failure leaves a non-empty message for `auvf_last_error`; a failed
//! constructor leaves its out-pointer NULL; commands read back after any
//! call are finite; a handle stays usable after any failed call (later calls
//! on it keep answering with a status).
//!
//! Work per program is bounded (steps, plant time, optimizer budgets) so
//! that a program runs in milliseconds; the bounds are on the amount of
//! work only, never on the kinds of values.
#![allow(dead_code, unsafe_code)]

use super::bytes::Bytes;
use auv_formation::config::Scenario;
use auv_formation::ffi::control::*;
use auv_formation::ffi::optimizer::*;
use auv_formation::ffi::plant::*;
use auv_formation::ffi::*;
use std::collections::BTreeMap;
use std::ffi::{c_void, CStr, CString};
use std::path::PathBuf;
use std::ptr::{null, null_mut};
use std::sync::OnceLock;

/// A scenario file like the paper's but with a small optimizer budget, so
/// that a solve costs well under a millisecond.
pub fn cheap_scenario_path() -> &'static CStr {
    static PATH: OnceLock<CString> = OnceLock::new();
    PATH.get_or_init(|| {
        let mut s = Scenario::default();
        s.optimizer.generations = 2;
        s.optimizer.sparks = 10;
        s.optimizer.gaussian_init = 4.0;
        s.optimizer.gaussian_final = 2.0;
        s.controller.threads = 1;
        let dir: PathBuf = std::env::temp_dir().join(format!("auvf-calls-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let p = dir.join("cheap.toml");
        std::fs::write(&p, s.to_toml_string().expect("toml")).expect("write scenario");
        CString::new(p.to_string_lossy().into_owned()).expect("path")
    })
    .as_c_str()
}

fn last_error() -> String {
    let mut buf = [0 as std::ffi::c_char; 512];
    let mut len = 0usize;
    // SAFETY: a 512-byte buffer and a writable length.
    unsafe { auvf_last_error(buf.as_mut_ptr(), buf.len(), &mut len) };
    // SAFETY: auvf_last_error NUL-terminates within the buffer.
    unsafe { CStr::from_ptr(buf.as_ptr()) }
        .to_string_lossy()
        .into_owned()
}

thread_local! {
    static STATS: std::cell::RefCell<BTreeMap<String, (u32, u32)>> =
        const { std::cell::RefCell::new(BTreeMap::new()) };
}

/// How often each function returned OK and something else in the last
/// [`run`] on this thread (to check that programs reach deep calls).
pub fn stats() -> BTreeMap<String, (u32, u32)> {
    STATS.with(|s| s.borrow().clone())
}

/// Assert the properties of one returned status.
fn check(what: &str, s: AuvfStatus) -> AuvfStatus {
    STATS.with(|st| {
        let mut st = st.borrow_mut();
        let e = st.entry(what.to_string()).or_default();
        if s == AuvfStatus::Ok {
            e.0 += 1;
        } else {
            e.1 += 1;
        }
    });
    if s != AuvfStatus::Ok {
        let msg = last_error();
        assert!(
            s != AuvfStatus::Panic,
            "{what} panicked inside the C boundary: {msg}"
        );
        assert!(!msg.is_empty(), "{what} returned {s:?} without a message");
    }
    s
}

unsafe extern "C" fn objective(x: *const f64, dim: usize, user: *mut c_void) -> f64 {
    // SAFETY: the optimizer passes `dim` values.
    let xs = unsafe { std::slice::from_raw_parts(x, dim) };
    let mode = user as usize;
    match mode % 4 {
        0 => xs.iter().map(|v| v * v).sum(),
        1 => f64::NAN,
        2 => xs.iter().map(|v| v.sin()).sum::<f64>() / 0.0,
        _ => xs.first().copied().unwrap_or(0.0),
    }
}

/// Every handle a program can hold.
struct Handles {
    plant: *mut AuvfPlant,
    formation: *mut AuvfFormation,
    agents: Vec<*mut AuvfAgent>,
    metrics: *mut AuvfMetrics,
    optimizer: *mut AuvfOptimizer,
    broadcasts: Vec<AuvfBroadcast>,
    steps: usize,
    plant_time: f64,
    solves: usize,
}

impl Drop for Handles {
    fn drop(&mut self) {
        // SAFETY: every handle is NULL or live and is not used afterwards.
        unsafe {
            auvf_metrics_free(self.metrics);
            auvf_formation_free(self.formation);
            for a in self.agents.drain(..) {
                auvf_agent_free(a);
            }
            auvf_plant_free(self.plant);
            auvf_optimizer_free(self.optimizer);
        }
    }
}

fn state_from(b: &mut Bytes, base: Option<AuvfVehicleState>) -> AuvfVehicleState {
    let mut s = base.unwrap_or_default();
    let k = b.below(4);
    for _ in 0..k {
        let i = b.below(15);
        let v = b.f64_in(-50.0, 50.0);
        match i {
            0..=4 => s.eta[i] = v,
            5..=9 => s.nu[i - 5] = v,
            10..=12 => s.thrust[i - 10] = v,
            _ => s.rudder[i - 13] = v,
        }
    }
    s
}

fn contacts_from(b: &mut Bytes) -> Vec<AuvfContact> {
    let n = b.below(5);
    (0..n)
        .map(|_| AuvfContact {
            position: [
                b.f64_in(0.0, 250.0),
                b.f64_in(-50.0, 50.0),
                b.f64_in(-120.0, -80.0),
            ],
            radius: b.f64_in(-1.0, 20.0),
            range: b.f64_in(0.0, 100.0),
            bearing: b.f64_in(-3.0, 3.0),
            elevation: b.f64_in(-1.0, 1.0),
        })
        .collect()
}

fn mutate_broadcast(b: &mut Bytes, bc: &mut AuvfBroadcast) {
    match b.below(8) {
        0 => bc.sender = b.below(12),
        1 => bc.time = b.f64_in(-10.0, 100.0),
        2 => bc.eta[b.below(5)] = b.f64_in(-100.0, 100.0),
        3 => bc.nu[b.below(5)] = b.f64_in(-5.0, 5.0),
        4 => bc.window = usize::from(b.u8()),
        5 => bc.dt = b.f64_in(-1.0, 2.0),
        6 => {
            let j = b.below(AUVF_MAX_WINDOW);
            bc.trajectory[j].position[b.below(3)] = b.f64_in(-100.0, 100.0);
        }
        _ => {
            let j = b.below(AUVF_MAX_WINDOW);
            bc.trajectory[j].velocity[b.below(3)] = b.f64_in(-5.0, 5.0);
        }
    }
}

/// Run one program. Panics (an assertion) when a property is violated.
pub fn run(data: &[u8]) {
    STATS.with(|s| s.borrow_mut().clear());
    let mut b = Bytes::new(data);
    let path = cheap_scenario_path();
    let mut h = Handles {
        plant: null_mut(),
        formation: null_mut(),
        agents: Vec::new(),
        metrics: null_mut(),
        optimizer: null_mut(),
        broadcasts: Vec::new(),
        steps: 0,
        plant_time: 0.0,
        solves: 0,
    };
    // SAFETY (whole loop): every pointer passed is NULL, a live handle of
    // this program, or a local buffer of at least the length passed with it.
    for _ in 0..64 {
        if b.is_empty() {
            break;
        }
        match b.below(26) {
            0 => unsafe {
                auvf_plant_free(h.plant);
                h.plant = null_mut();
                let s = check(
                    "auvf_plant_new_from_file",
                    auvf_plant_new_from_file(path.as_ptr(), &mut h.plant),
                );
                assert_eq!(s == AuvfStatus::Ok, !h.plant.is_null());
                h.plant_time = 0.0;
            },
            1 => unsafe {
                // a config with any values: built and released at once (a
                // valid one may have a tiny plant step, too slow to advance)
                let mut c = auvf_scenario_config_default();
                c.seed = b.u64();
                if b.bool() {
                    c.control_period = b.f64_in(0.0, 2.0);
                }
                if b.bool() {
                    c.plant_step = b.f64_in(0.0, 1.0);
                }
                if b.bool() {
                    c.duration = b.f64_in(-10.0, 1000.0);
                }
                c.current_enabled = b.bool();
                let cfg: *const AuvfScenarioConfig = if b.below(8) == 0 { null() } else { &c };
                let mut p = null_mut();
                let s = check("auvf_plant_new", auvf_plant_new(cfg, &mut p));
                assert_eq!(s == AuvfStatus::Ok, !p.is_null());
                let mut f = null_mut();
                let s = check("auvf_formation_new", auvf_formation_new(cfg, &mut f));
                assert_eq!(s == AuvfStatus::Ok, !f.is_null());
                let mut a = null_mut();
                let s = check("auvf_agent_new", auvf_agent_new(cfg, b.below(8), &mut a));
                assert_eq!(s == AuvfStatus::Ok, !a.is_null());
                let mut rs = AuvfRunSettings::default();
                check(
                    "auvf_plant_run_settings",
                    auvf_plant_run_settings(p, &mut rs),
                );
                auvf_agent_free(a);
                auvf_formation_free(f);
                auvf_plant_free(p);
                check("auvf_plant_new(out NULL)", auvf_plant_new(cfg, null_mut()));
            },
            2 => unsafe {
                auvf_metrics_free(h.metrics);
                h.metrics = null_mut();
                auvf_formation_free(h.formation);
                h.formation = null_mut();
                let s = check(
                    "auvf_formation_new_from_file",
                    auvf_formation_new_from_file(path.as_ptr(), &mut h.formation),
                );
                assert_eq!(s == AuvfStatus::Ok, !h.formation.is_null());
            },
            3 => unsafe {
                if h.agents.len() < 6 {
                    let mut a = null_mut();
                    let s = check(
                        "auvf_agent_new_from_file",
                        auvf_agent_new_from_file(path.as_ptr(), b.below(7), &mut a),
                    );
                    assert_eq!(s == AuvfStatus::Ok, !a.is_null());
                    if !a.is_null() {
                        h.agents.push(a);
                    }
                }
            },
            4 => unsafe {
                let bad =
                    CString::new(b.text(&["", "/nonexistent.toml", "/", "."])).unwrap_or_default();
                let p = if b.bool() { null() } else { bad.as_ptr() };
                let mut x = null_mut();
                check(
                    "auvf_plant_new_from_file",
                    auvf_plant_new_from_file(p, &mut x),
                );
                auvf_plant_free(x);
                let mut f = null_mut();
                check(
                    "auvf_formation_new_from_file",
                    auvf_formation_new_from_file(p, &mut f),
                );
                auvf_formation_free(f);
            },
            5 => unsafe {
                let mut accel = [0.0; 5];
                for a in &mut accel {
                    *a = if b.bool() {
                        b.finite_in(-0.5, 0.5)
                    } else {
                        b.f64_in(-1.0, 1.0)
                    };
                }
                let v = b.below(7);
                let p = if b.below(8) == 0 {
                    null()
                } else {
                    accel.as_ptr()
                };
                check(
                    "auvf_plant_set_command",
                    auvf_plant_set_command(h.plant, v, p),
                );
            },
            6 => unsafe {
                let dt = b.f64_in(0.0, 1.0);
                if !(dt.is_finite() && dt > 0.0 && h.plant_time + dt > 20.0) {
                    check("auvf_plant_advance", auvf_plant_advance(h.plant, dt));
                    if dt.is_finite() && dt > 0.0 {
                        h.plant_time += dt;
                    }
                }
            },
            7 => unsafe {
                let mut s = AuvfVehicleState::default();
                let out = if b.below(8) == 0 { null_mut() } else { &mut s };
                if check(
                    "auvf_plant_vehicle_state",
                    auvf_plant_vehicle_state(h.plant, b.below(7), out),
                ) == AuvfStatus::Ok
                {
                    assert!(s.eta.iter().chain(&s.nu).all(|v| v.is_finite()));
                }
                let mut t = 0.0;
                check("auvf_plant_time", auvf_plant_time(h.plant, &mut t));
                let mut n = 0usize;
                check(
                    "auvf_plant_vehicle_count",
                    auvf_plant_vehicle_count(h.plant, if b.bool() { &mut n } else { null_mut() }),
                );
            },
            8 => unsafe {
                let cap = b.below(6);
                let mut buf = vec![AuvfContact::default(); cap];
                let mut count = 0usize;
                let pc = if cap == 0 && b.bool() {
                    null_mut()
                } else {
                    buf.as_mut_ptr()
                };
                let pn = if b.below(8) == 0 {
                    null_mut()
                } else {
                    &mut count
                };
                check(
                    "auvf_plant_sonar_contacts",
                    auvf_plant_sonar_contacts(h.plant, b.below(7), pc, cap, pn),
                );
            },
            9 | 10 => unsafe {
                // observe: the plant's state (if any) perturbed, or any values
                let v = b.below(7);
                let mut base = AuvfVehicleState::default();
                let have = !h.plant.is_null()
                    && auvf_plant_vehicle_state(h.plant, v % 5, &mut base) == AuvfStatus::Ok;
                let s = state_from(&mut b, have.then_some(base));
                let cs = contacts_from(&mut b);
                let t = if b.below(4) == 0 {
                    b.f64_in(-1.0, 30.0)
                } else {
                    0.5 * h.steps as f64
                };
                let n = if b.below(8) == 0 {
                    cs.len() + 1
                } else {
                    cs.len()
                };
                let pc = if cs.is_empty() { null() } else { cs.as_ptr() };
                let n = if pc.is_null() {
                    n.min(1)
                } else {
                    n.min(cs.len())
                };
                let ps: *const AuvfVehicleState = if b.below(10) == 0 { null() } else { &s };
                check(
                    "auvf_formation_observe",
                    auvf_formation_observe(h.formation, v, t, ps, pc, n),
                );
                if let Some(a) = h.agents.get(b.below(6)).copied() {
                    check("auvf_agent_observe", auvf_agent_observe(a, t, ps, pc, n));
                }
                // another vehicle's contacts, at this or another time
                if let Some(a) = h.agents.get(b.below(6)).copied() {
                    let ts = if b.below(3) == 0 {
                        b.f64_in(-1.0, 30.0)
                    } else {
                        t
                    };
                    check(
                        "auvf_agent_share_contacts",
                        auvf_agent_share_contacts(a, ts, pc, n),
                    );
                }
            },
            11 => unsafe {
                if h.steps < 6 {
                    check("auvf_formation_step", auvf_formation_step(h.formation));
                    h.steps += 1;
                }
                for v in 0..6 {
                    let mut c = [0.0; 5];
                    if check(
                        "auvf_formation_command",
                        auvf_formation_command(h.formation, v, c.as_mut_ptr()),
                    ) == AuvfStatus::Ok
                    {
                        assert!(c.iter().all(|x| x.is_finite()), "command {c:?}");
                    }
                    let mut r = AuvfAgentReport::default();
                    check(
                        "auvf_formation_report",
                        auvf_formation_report(h.formation, v, &mut r),
                    );
                }
            },
            12 => unsafe {
                check(
                    "auvf_formation_set_link",
                    auvf_formation_set_link(h.formation, b.below(7), b.bool()),
                );
                let mut n = 0usize;
                check(
                    "auvf_formation_vehicle_count",
                    auvf_formation_vehicle_count(h.formation, &mut n),
                );
                let mut c = [0.0; 5];
                check(
                    "auvf_formation_command(NULL)",
                    auvf_formation_command(h.formation, 0, null_mut()),
                );
                check(
                    "auvf_formation_command",
                    auvf_formation_command(h.formation, b.below(7), c.as_mut_ptr()),
                );
            },
            13 => unsafe {
                if let Some(a) = h.agents.get(b.below(6)).copied() {
                    let mut bc = AuvfBroadcast::from(&auv_formation::control::agent::Broadcast {
                        sender: 0,
                        time: 0.0,
                        state: Default::default(),
                        window: 1,
                        dt: 0.5,
                        trajectory: Default::default(),
                    });
                    if check("auvf_agent_broadcast", auvf_agent_broadcast(a, &mut bc))
                        == AuvfStatus::Ok
                    {
                        if h.broadcasts.len() >= 8 {
                            h.broadcasts.remove(0);
                        }
                        h.broadcasts.push(bc);
                    }
                    check(
                        "auvf_agent_broadcast(NULL)",
                        auvf_agent_broadcast(a, null_mut()),
                    );
                }
            },
            14 => {
                if let Some(k) = (!h.broadcasts.is_empty()).then(|| b.below(h.broadcasts.len())) {
                    let mut bc = h.broadcasts[k];
                    mutate_broadcast(&mut b, &mut bc);
                    h.broadcasts.push(bc);
                }
            }
            15 => unsafe {
                if let Some(a) = h.agents.get(b.below(6)).copied() {
                    if h.solves < 8 {
                        h.solves += 1;
                        let n = b.below(h.broadcasts.len() + 1);
                        let p = if n == 0 && b.bool() {
                            null()
                        } else {
                            h.broadcasts.as_ptr()
                        };
                        check("auvf_agent_solve", auvf_agent_solve(a, p, n));
                    }
                    let mut c = [0.0; 5];
                    if check("auvf_agent_command", auvf_agent_command(a, c.as_mut_ptr()))
                        == AuvfStatus::Ok
                    {
                        assert!(c.iter().all(|x| x.is_finite()), "command {c:?}");
                    }
                    let mut r = AuvfAgentReport::default();
                    check("auvf_agent_report", auvf_agent_report(a, &mut r));
                }
            },
            16 => unsafe {
                if let Some(k) = (!h.agents.is_empty()).then(|| b.below(h.agents.len())) {
                    auvf_agent_free(h.agents.swap_remove(k));
                }
            },
            17 => unsafe {
                auvf_metrics_free(h.metrics);
                h.metrics = null_mut();
                let s = check(
                    "auvf_metrics_new",
                    auvf_metrics_new(h.plant, &mut h.metrics),
                );
                assert_eq!(s == AuvfStatus::Ok, !h.metrics.is_null());
            },
            18 => unsafe {
                let t = b.f64_in(0.0, 20.0);
                check(
                    "auvf_metrics_record_period",
                    auvf_metrics_record_period(h.metrics, h.plant, h.formation, t),
                );
                check(
                    "auvf_metrics_record_solves",
                    auvf_metrics_record_solves(h.metrics, h.formation),
                );
                check(
                    "auvf_metrics_record_safety",
                    auvf_metrics_record_safety(h.metrics, h.plant, b.f64_in(-1.0, 1.0)),
                );
                let mut s = AuvfSummary::default();
                check(
                    "auvf_metrics_summary",
                    auvf_metrics_summary(h.metrics, &mut s),
                );
            },
            19 => unsafe {
                auvf_optimizer_free(h.optimizer);
                h.optimizer = null_mut();
                let mut c = auvf_optimizer_config_default();
                c.algorithm = match b.below(5) {
                    0 => AuvfAlgorithm::Mlotfwa,
                    1 => AuvfAlgorithm::Fwa,
                    2 => AuvfAlgorithm::Lotfwa,
                    3 => AuvfAlgorithm::Pso,
                    _ => AuvfAlgorithm::Gwo,
                };
                c.population = b.below(12);
                c.sparks = b.below(40);
                c.max_generations = b.below(4);
                c.max_evaluations = u64::from(b.u8());
                c.max_time_s = if b.bool() { 0.0 } else { b.f64_in(-1.0, 0.01) };
                c.use_target = b.bool();
                c.target_cost = b.f64_in(-1.0, 1.0);
                c.seed = b.u64();
                let dim = b.below(9);
                let mut lo = vec![0.0; dim];
                let mut hi = vec![0.0; dim];
                for d in 0..dim {
                    lo[d] = if b.below(4) == 0 {
                        b.f64_in(-5.0, 5.0)
                    } else {
                        -1.0
                    };
                    hi[d] = if b.below(4) == 0 {
                        b.f64_in(-5.0, 5.0)
                    } else {
                        1.0
                    };
                }
                let pl = if dim == 0 && b.bool() {
                    null()
                } else {
                    lo.as_ptr()
                };
                let s = check(
                    "auvf_optimizer_new",
                    auvf_optimizer_new(&c, pl, hi.as_ptr(), dim, &mut h.optimizer),
                );
                assert_eq!(s == AuvfStatus::Ok, !h.optimizer.is_null());
            },
            20 => unsafe {
                let mut dim = 0usize;
                let known = check(
                    "auvf_optimizer_dim",
                    auvf_optimizer_dim(h.optimizer, &mut dim),
                ) == AuvfStatus::Ok;
                let mut warm = vec![0.0; dim.max(1)];
                for w in &mut warm {
                    *w = b.f64_in(-2.0, 2.0);
                }
                let pw = if known && b.bool() {
                    warm.as_ptr()
                } else {
                    null()
                };
                let f = if b.below(8) == 0 {
                    None
                } else {
                    Some(objective as _)
                };
                let mut r = AuvfSolveReport::default();
                check(
                    "auvf_optimizer_solve",
                    auvf_optimizer_solve(h.optimizer, f, b.below(4) as *mut c_void, pw, &mut r),
                );
                let len = if b.bool() { dim } else { b.below(10) };
                let mut x = vec![0.0; len.max(1)];
                let len = len.min(x.len());
                check(
                    "auvf_optimizer_best",
                    auvf_optimizer_best(h.optimizer, x.as_mut_ptr(), len),
                );
            },
            21 => unsafe {
                let len = b.below(40);
                let mut buf = vec![0 as std::ffi::c_char; len.max(1)];
                let p = if b.below(4) == 0 {
                    null_mut()
                } else {
                    buf.as_mut_ptr()
                };
                let mut n = 0usize;
                let _ = auvf_last_error(
                    p,
                    len.min(buf.len()),
                    if b.bool() { &mut n } else { null_mut() },
                );
                let _ = CStr::from_ptr(auvf_version());
                let names = [
                    AuvfStatus::Ok,
                    AuvfStatus::NullParameter,
                    AuvfStatus::InvalidParameter,
                    AuvfStatus::InvalidState,
                    AuvfStatus::Panic,
                    AuvfStatus::Io,
                    AuvfStatus::Numerical,
                    AuvfStatus::BufferTooSmall,
                ];
                let _ = CStr::from_ptr(auvf_status_name(names[b.below(names.len())]));
            },
            22 => unsafe {
                // NULL handles everywhere
                check("auvf_formation_step(NULL)", auvf_formation_step(null_mut()));
                check(
                    "auvf_agent_solve(NULL)",
                    auvf_agent_solve(null_mut(), null(), 0),
                );
                check(
                    "auvf_plant_advance(NULL)",
                    auvf_plant_advance(null_mut(), 0.1),
                );
                check(
                    "auvf_metrics_summary(NULL)",
                    auvf_metrics_summary(null(), null_mut()),
                );
                check(
                    "auvf_optimizer_best(NULL)",
                    auvf_optimizer_best(null(), null_mut(), 0),
                );
            },
            23 => fault_calls(&mut b, &h),
            24 => unsafe { full_period(&mut h) },
            _ => unsafe {
                // every agent: observe the plant, broadcast, solve
                let t = 0.5 * h.steps as f64;
                let mut bcs = Vec::new();
                for &a in &h.agents {
                    let mut st = AuvfVehicleState::default();
                    let v = bcs.len() % 5;
                    if auvf_plant_vehicle_state(h.plant, v, &mut st) != AuvfStatus::Ok {
                        break;
                    }
                    check(
                        "auvf_agent_observe",
                        auvf_agent_observe(a, t, &st, null(), 0),
                    );
                    let mut bc = std::mem::zeroed::<AuvfBroadcast>();
                    if check("auvf_agent_broadcast", auvf_agent_broadcast(a, &mut bc))
                        == AuvfStatus::Ok
                    {
                        bcs.push(bc);
                    }
                }
                // each agent: a contact another vehicle measured at t
                let shared = AuvfContact {
                    position: [60.0, 0.0, -100.0],
                    radius: 5.0,
                    ..AuvfContact::default()
                };
                for &a in &h.agents {
                    check(
                        "auvf_agent_share_contacts",
                        auvf_agent_share_contacts(a, t, &shared, 1),
                    );
                }
                for &a in &h.agents {
                    if h.solves < 12 {
                        h.solves += 1;
                        let p = if bcs.is_empty() { null() } else { bcs.as_ptr() };
                        check("auvf_agent_solve", auvf_agent_solve(a, p, bcs.len()));
                    }
                }
            },
        }
    }
}

/// One control period as `simulate` runs it, through the C ABI.
///
/// # Safety
/// The handles are NULL or live.
unsafe fn full_period(h: &mut Handles) {
    if h.steps >= 6 || h.plant_time + 0.5 > 20.0 {
        return;
    }
    let t = 0.5 * h.steps as f64;
    let mut contacts = [AuvfContact::default(); 8];
    // SAFETY: live or NULL handles, local buffers of the sizes passed.
    unsafe {
        for v in 0..5 {
            let mut st = AuvfVehicleState::default();
            check(
                "auvf_plant_vehicle_state",
                auvf_plant_vehicle_state(h.plant, v, &mut st),
            );
            let mut n = 0usize;
            let _ = auvf_plant_sonar_contacts(h.plant, v, contacts.as_mut_ptr(), 8, &mut n);
            check(
                "auvf_formation_observe",
                auvf_formation_observe(h.formation, v, t, &st, contacts.as_ptr(), n.min(8)),
            );
        }
        check(
            "auvf_metrics_record_period",
            auvf_metrics_record_period(h.metrics, h.plant, h.formation, t),
        );
        check("auvf_formation_step", auvf_formation_step(h.formation));
        check(
            "auvf_metrics_record_solves",
            auvf_metrics_record_solves(h.metrics, h.formation),
        );
        for v in 0..5 {
            let mut c = [0.0; 5];
            if check(
                "auvf_formation_command",
                auvf_formation_command(h.formation, v, c.as_mut_ptr()),
            ) == AuvfStatus::Ok
            {
                assert!(c.iter().all(|x| x.is_finite()), "command {c:?}");
                check(
                    "auvf_plant_set_command",
                    auvf_plant_set_command(h.plant, v, c.as_ptr()),
                );
            }
        }
        check("auvf_plant_advance", auvf_plant_advance(h.plant, 0.5));
        check(
            "auvf_metrics_record_safety",
            auvf_metrics_record_safety(h.metrics, h.plant, 0.5),
        );
    }
    h.steps += 1;
    h.plant_time += 0.5;
}

/// Calls of the fault-reporting functions.
fn fault_calls(b: &mut Bytes, h: &Handles) {
    let v = b.below(7);
    let mut f = 0u32;
    // SAFETY: live handles or NULL, a writable u32.
    unsafe {
        check(
            "auvf_formation_faults",
            auvf_formation_faults(h.formation, v, if b.bool() { &mut f } else { null_mut() }),
        );
        if let Some(a) = h.agents.first().copied() {
            check("auvf_agent_faults", auvf_agent_faults(a, &mut f));
        }
    }
}
