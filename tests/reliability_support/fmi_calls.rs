//! Random FMI 2.0 call sequences against both FMU models
//! (`AuvFormationPlant`, `AuvFormationController`) through the generic
//! layer's [`Instance`] API — the functions the exported `fmi2*` symbols
//! call. Any call in any state, any value reference (also unknown ones and
//! ones of the wrong type), NaN and out-of-range values, any step size,
//! saved, corrupted and foreign FMU states. Shared by the fuzz target
//! `fmi_calls` and the property test in `tests/reliability_fmi.rs`.
//!
//! Properties checked after every call: the status is `fmi2OK`,
//! `fmi2Warning`, `fmi2Error` or `fmi2Discard`, never `fmi2Fatal` (which the
//! layer returns only for a panic in the model); a call that the state table
//! does not allow in the current state returns `fmi2Error` and moves the
//! instance to Error; every `fmi2Error` moves it to Error; successful calls
//! move it as the standard says; the controller's command outputs are finite
//! after every successful step.
#![allow(dead_code)]

use super::bytes::Bytes;
use super::ffi_calls::cheap_scenario_path;
use auv_formation::fmi2::table::BaseType;
use auv_formation::fmi2::{xml, Call, Fmi2Model, Instance, State, Status};
use auv_formation::fmu::common::{auv, COMMAND_NAMES, MAX_VEHICLES};
use auv_formation::fmu::controller::AuvFormationController;
use auv_formation::fmu::plant::AuvFormationPlant;

fn resources() -> String {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let root = if dir.join("scenarios").is_dir() {
        dir.to_path_buf()
    } else {
        dir.join("..")
    };
    format!("file://{}/scenarios/", root.display())
}

/// The state after a call of row `call` that returned `status` from `before`.
fn expected(call: Call, before: State, status: Status) -> Option<State> {
    if !call.allowed_in(before) {
        assert_eq!(
            status,
            Status::Error,
            "{call:?} in {before} must be refused"
        );
        return Some(State::Error);
    }
    match status {
        Status::Error => Some(State::Error),
        Status::Ok | Status::Warning => Some(match call {
            Call::EnterInitializationMode => State::InitializationMode,
            Call::ExitInitializationMode => State::StepComplete,
            Call::Terminate => State::Terminated,
            Call::Reset => State::Instantiated,
            // a restored FMU state brings its own state back
            Call::FmuState => return None,
            _ => before,
        }),
        Status::Discard => Some(before),
        Status::Fatal | Status::Pending => panic!("{call:?} in {before} returned {status:?}"),
    }
}

fn run_model<M: Fmi2Model>(b: &mut Bytes, controller: bool) {
    let guid = xml::guid::<M>().expect("guid");
    let res = resources();
    let mut inst = match Instance::<M>::new("fuzz", &guid, Some(&res), false, b.bool(), None) {
        Ok(i) => i,
        Err(e) => panic!("instantiate: {e}"),
    };
    let n_vars = inst.table().len() as u32;
    let kinds: Vec<BaseType> = inst
        .table()
        .variables()
        .iter()
        .map(|v| v.base_type())
        .collect();
    let scenario_vr = inst.table().value_reference("scenario");
    let cheap = cheap_scenario_path().to_string_lossy().into_owned();
    // most programs run the cheap scenario (a small optimizer budget)
    if let (Some(vr), true) = (scenario_vr, b.below(8) != 0) {
        assert_eq!(inst.set_string(&[vr], &[&cheap]), Status::Ok);
    }
    // most programs start initialized, so that steps are common
    if b.below(4) != 0 {
        assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
        assert_eq!(inst.enter_initialization_mode(), Status::Ok);
        let s = inst.exit_initialization_mode();
        assert!(matches!(s, Status::Ok | Status::Error), "{s:?}");
    }
    let mut saved: Vec<Vec<u8>> = Vec::new();
    let mut sim_time = 0.0;
    let mut steps = 0usize;
    let vr_of = |b: &mut Bytes, want: BaseType| -> u32 {
        if b.below(16) == 0 {
            return b.u32() % (n_vars + 8);
        }
        // a variable of the wanted type, if any
        let start = b.u32() % n_vars.max(1);
        (0..n_vars)
            .map(|k| (start + k) % n_vars)
            .find(|vr| kinds[*vr as usize] == want)
            .unwrap_or(start)
    };
    for _ in 0..48 {
        if b.is_empty() {
            break;
        }
        let before = inst.state();
        let (call, status) = match b.below(20) {
            0 => {
                let tol = b.bool().then(|| b.f64_in(0.0, 1e-3));
                let start = if b.below(4) == 0 {
                    b.f64_in(-10.0, 10.0)
                } else {
                    0.0
                };
                let stop = b.bool().then(|| b.f64_in(0.0, 1000.0));
                (
                    Call::SetupExperiment,
                    inst.setup_experiment(tol, start, stop),
                )
            }
            1 => (
                Call::EnterInitializationMode,
                inst.enter_initialization_mode(),
            ),
            2 => (
                Call::ExitInitializationMode,
                inst.exit_initialization_mode(),
            ),
            3..=5 => {
                let t = if b.below(6) == 0 {
                    b.f64_in(-1.0, 10.0)
                } else {
                    inst.time()
                };
                let h = match b.below(4) {
                    0 => b.f64_in(-1.0, 2.0),
                    1 => 0.5,
                    2 => 0.25,
                    _ => b.finite_in(0.0, 0.6),
                };
                // bound the simulated time (work), not the values
                if h.is_finite() && h > 0.0 && (sim_time + h > 15.0 || steps >= 12) {
                    continue;
                }
                if h.is_finite() && h > 0.0 {
                    sim_time += h;
                }
                steps += 1;
                (Call::DoStep, inst.do_step(t, h))
            }
            6 => (Call::Terminate, inst.terminate()),
            7 => (Call::Reset, inst.reset()),
            8 => {
                let k = b.below(6);
                let vrs: Vec<u32> = (0..k).map(|_| vr_of(b, BaseType::Real)).collect();
                let mut out = vec![0.0; if b.below(8) == 0 { k + 1 } else { k }];
                (Call::Get, inst.get_real(&vrs, &mut out))
            }
            9 => {
                let k = b.below(6);
                let vrs: Vec<u32> = (0..k).map(|_| vr_of(b, BaseType::Integer)).collect();
                let mut out = vec![0; k];
                (Call::Get, inst.get_integer(&vrs, &mut out))
            }
            10 => {
                let k = b.below(6);
                let vrs: Vec<u32> = (0..k).map(|_| vr_of(b, BaseType::Boolean)).collect();
                let mut out = vec![0; k];
                (Call::Get, inst.get_boolean(&vrs, &mut out))
            }
            11 => {
                let k = b.below(3);
                let vrs: Vec<u32> = (0..k).map(|_| vr_of(b, BaseType::String)).collect();
                let mut out = vec![std::ptr::null(); k];
                (Call::Get, inst.get_string(&vrs, &mut out))
            }
            12 | 13 => {
                let k = 1 + b.below(4);
                let vrs: Vec<u32> = (0..k).map(|_| vr_of(b, BaseType::Real)).collect();
                let mut vals: Vec<f64> = (0..k).map(|_| b.f64_in(-300.0, 300.0)).collect();
                if b.below(8) == 0 {
                    vals.pop();
                }
                (Call::Set, inst.set_real(&vrs, &vals))
            }
            14 => {
                let k = 1 + b.below(3);
                let vrs: Vec<u32> = (0..k).map(|_| vr_of(b, BaseType::Integer)).collect();
                let vals: Vec<i32> = (0..k)
                    .map(|_| match b.below(4) {
                        0 => b.u32() as i32,
                        _ => i32::from(b.u8()) - 8,
                    })
                    .collect();
                (Call::Set, inst.set_integer(&vrs, &vals))
            }
            15 => {
                let k = 1 + b.below(3);
                let vrs: Vec<u32> = (0..k).map(|_| vr_of(b, BaseType::Boolean)).collect();
                let vals: Vec<i32> = (0..k).map(|_| i32::from(b.u8()) - 1).collect();
                (Call::Set, inst.set_boolean(&vrs, &vals))
            }
            16 => {
                let vr = vr_of(b, BaseType::String);
                let text = b.text(&[
                    &cheap,
                    "paper.toml",
                    "",
                    "/nonexistent.toml",
                    "mlotfwa",
                    "pso",
                    "adaptive",
                    "3",
                    "99",
                ]);
                // a long parameter run is the fuzzer's business only when cheap
                (Call::Set, inst.set_string(&[vr], &[&text]))
            }
            17 => {
                let mut out = Vec::new();
                let s = inst.save_state(&mut out);
                if matches!(s, Status::Ok | Status::Warning) && saved.len() < 4 {
                    saved.push(out);
                }
                (Call::FmuState, s)
            }
            18 => {
                let bytes = if saved.is_empty() || b.below(4) == 0 {
                    let n = b.below(64);
                    (0..n).map(|_| b.u8()).collect()
                } else {
                    let mut s = saved[b.below(saved.len())].clone();
                    if b.below(3) == 0 && !s.is_empty() {
                        let k = b.u32() as usize % s.len();
                        s[k] ^= b.u8() | 1;
                    }
                    if b.below(4) == 0 {
                        s.truncate(b.u32() as usize % (s.len() + 1));
                    }
                    s
                };
                (Call::FmuState, inst.restore_state(&bytes))
            }
            _ => {
                let s = match inst.last_successful_time() {
                    Ok(t) => {
                        assert!(t.is_finite());
                        Status::Ok
                    }
                    Err(s) => s,
                };
                (Call::GetStatus, s)
            }
        };
        if let Some(want) = expected(call, before, status) {
            assert_eq!(
                inst.state(),
                want,
                "{call:?} in {before} returned {status:?}"
            );
        }
        if call == Call::DoStep && status == Status::Ok {
            STEPS.with(|n| n.set(n.get() + 1));
            if controller {
                check_commands(&mut inst);
            }
        }
    }
}

fn check_commands<M: Fmi2Model>(inst: &mut Instance<M>) {
    let vrs: Vec<u32> = (0..MAX_VEHICLES)
        .flat_map(|i| {
            COMMAND_NAMES
                .iter()
                .map(move |(c, _, _)| format!("{}.{c}", auv(i)))
        })
        .filter_map(|n| inst.table().value_reference(&n))
        .collect();
    assert_eq!(vrs.len(), 5 * MAX_VEHICLES, "command outputs by name");
    let mut out = vec![0.0; vrs.len()];
    assert_eq!(inst.get_real(&vrs, &mut out), Status::Ok);
    assert!(out.iter().all(|v| v.is_finite()), "commands {out:?}");
}

thread_local! {
    static STEPS: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}

/// Successful `fmi2DoStep` calls on this thread so far (to check that
/// programs get past initialization).
pub fn successful_steps() -> u32 {
    STEPS.with(|n| n.get())
}

/// Run one program against one of the two models (picked by the first byte).
pub fn run(data: &[u8]) {
    let mut b = Bytes::new(data);
    if b.bool() {
        run_model::<AuvFormationController>(&mut b, true);
    } else {
        run_model::<AuvFormationPlant>(&mut b, false);
    }
}
