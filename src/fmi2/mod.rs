//! FMI 2.0 Co-Simulation export: everything needed to turn a Rust model into
//! an FMU that fmpy, libcosim, ecos or a C master can load.
//!
//! A model implements [`Fmi2Model`] (construction, step, state encoding) and
//! fills a [`VariableTable`] (name, unit, start, range, getter and setter of
//! every variable). [`export_fmi2!`](crate::export_fmi2), invoked in a
//! one-line `cdylib` crate, defines all 34 common and Co-Simulation
//! functions of FMI 2.0 for it; [`xml::model_description`] writes the
//! matching `modelDescription.xml`. The layer does the rest:
//!
//! * [`types`] — the C types, declared by hand from the standard;
//! * [`state`] — the table of legal calls per state;
//! * [`instance`] — [`Instance<M>`]: GUID check, start values, state machine,
//!   range/NaN checks on set, time checks on step, logging, state snapshots;
//! * [`abi`] — pointer checks and the panic boundary of each C function;
//! * [`uri`] — the resource-location forms masters pass;
//! * [`xml`], [`units`] — `modelDescription.xml`, GUID and Markdown docs.
//!
//! `docs/fmi2.md` describes the state table, time handling, logging and
//! the state serialization format.
//!
//! ## A model in full
//!
//! ```
//! use auv_formation::fmi2::*;
//!
//! // the serde the layer was built with (re-exported as `fmi2::serde`)
//! #[derive(auv_formation::fmi2::serde::Serialize, auv_formation::fmi2::serde::Deserialize)]
//! #[serde(crate = "auv_formation::fmi2::serde")]
//! pub struct Tank { level: f64, inflow: f64, area: f64 }
//!
//! impl Fmi2Model for Tank {
//!     const MODEL_IDENTIFIER: &'static str = "Tank";
//!
//!     fn info() -> ModelInfo {
//!         ModelInfo {
//!             model_name: "Tank", description: "A water tank", author: "", version: "1.0",
//!             copyright: "", license: "MIT OR Apache-2.0",
//!             default_experiment: DefaultExperiment {
//!                 start_time: 0.0, stop_time: 100.0, tolerance: None, step_size: 1.0,
//!             },
//!             can_handle_variable_step: true,
//!         }
//!     }
//!
//!     fn variables(t: &mut VariableTable<Self>) {
//!         t.real("level", "m", |m| m.level).output().describe("Water level");
//!         t.real("inflow", "m3/s", |m| m.inflow)
//!             .input_real(0.0, |m, v| m.inflow = v)
//!             .range(0.0, 10.0);
//!         t.real("area", "m2", |m| m.area)
//!             .parameter_real(2.0, |m, v| m.area = v)
//!             .range(0.1, 100.0);
//!     }
//!
//!     fn instantiate(_ctx: &InstanceContext) -> Result<Self, FmiError> {
//!         Ok(Tank { level: 0.0, inflow: 0.0, area: 2.0 })
//!     }
//!
//!     fn do_step(&mut self, _t: f64, h: f64) -> Result<(), FmiError> {
//!         self.level += h * self.inflow / self.area;
//!         Ok(())
//!     }
//!
//!     fn save_state(&self) -> Result<Vec<u8>, FmiError> {
//!         encode_state(self)
//!     }
//!
//!     fn load_state(&mut self, bytes: &[u8]) -> Result<(), FmiError> {
//!         *self = decode_state(bytes)?;
//!         Ok(())
//!     }
//! }
//!
//! // In the FMU's cdylib crate this one line is the whole library:
//! auv_formation::export_fmi2!(Tank);
//!
//! // The same instance API, from Rust (what the C functions call):
//! let guid = xml::guid::<Tank>().unwrap();
//! let mut fmu = Instance::<Tank>::new("tank", &guid, None, false, false, None).unwrap();
//! assert_eq!(fmu.setup_experiment(None, 0.0, None), Status::Ok);
//! assert_eq!(fmu.enter_initialization_mode(), Status::Ok);
//! assert_eq!(fmu.exit_initialization_mode(), Status::Ok);
//! assert_eq!(fmu.set_real(&[1], &[1.0]), Status::Ok); // inflow = 1 m3/s
//! for k in 0..10 {
//!     assert_eq!(fmu.do_step(k as f64, 1.0), Status::Ok);
//! }
//! let mut level = [0.0];
//! assert_eq!(fmu.get_real(&[0], &mut level), Status::Ok);
//! assert_eq!(level[0], 5.0);
//! assert_eq!(fmu.set_real(&[2], &[1e6]), Status::Error); // out of range, and fixed
//! assert!(xml::model_description::<Tank>().unwrap().contains("name=\"inflow\""));
//! ```
//!
//! ## References
//! * Modelica Association, *Functional Mock-up Interface for Model Exchange
//!   and Co-Simulation*, version 2.0.4 (2022): §2.1 (C types and common
//!   functions), §2.2 (`modelDescription.xml`), §4 (Co-Simulation).
#![allow(unsafe_code)]

pub mod abi;
pub mod instance;
pub mod model;
pub mod state;
pub mod table;
pub mod types;
pub mod units;
pub mod uri;
pub mod xml;

/// The serde this layer serializes FMU states with ([`encode_state`],
/// [`decode_state`]): derive a model's state with it
/// (`#[serde(crate = "auv_formation::fmi2::serde")]`) so the two always
/// match.
pub use serde;

pub use instance::{Instance, LogSink};
pub use model::{
    decode_state, encode_state, substeps, Experiment, Fmi2Model, FmiError, InstanceContext,
};
pub use state::{Call, State};
pub use table::{Causality, DefaultExperiment, ModelInfo, Variability, Variable, VariableTable};
pub use types::Status;

/// Defines every FMI 2.0 common and Co-Simulation function (`fmi2GetTypesPlatform`
/// … `fmi2GetStringStatus`) as an exported C symbol for the model type given.
/// Invoke it once, in a `cdylib` crate:
///
/// ```
/// auv_formation::export_fmi2!(auv_formation::fmu::probe::Fmi2Probe);
/// ```
///
/// Each function forwards to [`fmi2::abi`](crate::fmi2::abi) inside a panic
/// boundary, so no panic crosses into the importer.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[cfg(panic = "abort")]
        compile_error!(
            "an FMU must be built with panic = \"unwind\": its panic boundary turns panics into fmi2Fatal"
        );

        #[allow(non_snake_case, clippy::missing_safety_doc)]
        const _: () = {
            use ::std::ffi::c_char;
            use $crate::fmi2::abi;
            use $crate::fmi2::types::*;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                abi::boundary(::std::ptr::null(), abi::get_types_platform)
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                abi::boundary(::std::ptr::null(), abi::get_version)
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                logging_on: fmi2Boolean,
                n: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::set_debug_logging::<$model>(c, logging_on, n, categories)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: fmi2String,
                fmu_type: fmi2Type,
                guid: fmi2String,
                resource_location: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                abi::boundary(::std::ptr::null_mut(), || unsafe {
                    abi::instantiate::<$model>(
                        instance_name,
                        fmu_type,
                        guid,
                        resource_location,
                        functions,
                        visible,
                        logging_on,
                    )
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                abi::boundary((), || unsafe { abi::free_instance::<$model>(c) })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tolerance_defined: fmi2Boolean,
                tolerance: fmi2Real,
                start_time: fmi2Real,
                stop_time_defined: fmi2Boolean,
                stop_time: fmi2Real,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::setup_experiment::<$model>(
                        c,
                        tolerance_defined,
                        tolerance,
                        start_time,
                        stop_time_defined,
                        stop_time,
                    )
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::enter_initialization_mode::<$model>(c)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::exit_initialization_mode::<$model>(c)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe { abi::terminate::<$model>(c) })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe { abi::reset::<$model>(c) })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::get_real::<$model>(c, vr, nvr, value)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::get_integer::<$model>(c, vr, nvr, value)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::get_boolean::<$model>(c, vr, nvr, value)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2String,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::get_string::<$model>(c, vr, nvr, value)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::set_real::<$model>(c, vr, nvr, value)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::set_integer::<$model>(c, vr, nvr, value)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::set_boolean::<$model>(c, vr, nvr, value)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2String,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::set_string::<$model>(c, vr, nvr, value)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::get_fmu_state::<$model>(c, state)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::set_fmu_state::<$model>(c, state)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::free_fmu_state::<$model>(c, state)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                state: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::serialized_fmu_state_size::<$model>(c, state, size)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
                buffer: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::serialize_fmu_state::<$model>(c, state, buffer, size)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                buffer: *const fmi2Byte,
                size: usize,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::deserialize_fmu_state::<$model>(c, buffer, size, state)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _v_unknown: *const fmi2ValueReference,
                _n_unknown: usize,
                _v_known: *const fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::get_directional_derivative::<$model>(c)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *const fmi2Real,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::set_real_input_derivatives::<$model>(c)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::get_real_output_derivatives::<$model>(c)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                current_communication_point: fmi2Real,
                communication_step_size: fmi2Real,
                no_set_fmu_state_prior_to_current_point: fmi2Boolean,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::do_step::<$model>(
                        c,
                        current_communication_point,
                        communication_step_size,
                        no_set_fmu_state_prior_to_current_point,
                    )
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe { abi::cancel_step::<$model>(c) })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Status,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::get_status::<$model>(c, kind, value)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::get_real_status::<$model>(c, kind, value)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _value: *mut fmi2Integer,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::get_integer_status::<$model>(c)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::get_boolean_status::<$model>(c, kind, value)
                })
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2String,
            ) -> fmi2Status {
                abi::boundary(fmi2Fatal, || unsafe {
                    abi::get_string_status::<$model>(c, kind, value)
                })
            }
        };
    };
}

/// The names of the 34 functions [`export_fmi2!`](crate::export_fmi2) defines.
pub const EXPORTED_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];
