//! Test harness of the `fmu_*` integration tests: builds the two FMU
//! libraries (`cargo build -p AuvFormationPlant -p AuvFormationController`,
//! once per test binary), loads each with `dlopen`, resolves the FMI 2.0
//! functions the tests call and wraps an instance (value references by
//! name from the model's own table, a logger that records messages).
#![allow(dead_code, non_snake_case, unsafe_code)]

use auv_formation::fmi2::instance::table_of;
use auv_formation::fmi2::types::*;
use auv_formation::fmi2::{xml, Fmi2Model};
use auv_formation::fmu::controller::AuvFormationController;
use auv_formation::fmu::plant::AuvFormationPlant;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

/// Repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Builds the FMU libraries in the test's own profile (`debug`, or
/// `release` under `cargo test --release`) and returns their directory.
fn build_libraries() -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let release = !cfg!(debug_assertions);
        let mut cmd = std::process::Command::new(env!("CARGO"));
        cmd.args([
            "build",
            "--quiet",
            "-p",
            "AuvFormationPlant",
            "-p",
            "AuvFormationController",
        ]);
        if release {
            cmd.arg("--release");
        }
        let status = cmd
            .arg("--manifest-path")
            .arg(root().join("Cargo.toml"))
            .status()
            .expect("run cargo");
        assert!(status.success(), "cargo build of the FMU crates failed");
        std::env::var_os("CARGO_TARGET_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| root().join("target"))
            .join(if release { "release" } else { "debug" })
    })
    .clone()
}

type Logger6 = unsafe extern "C" fn(
    *mut c_void,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    *const c_char,
);

#[repr(C)]
pub struct Callbacks {
    logger: Option<Logger6>,
    allocate: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, fmi2Status)>,
    env: *mut c_void,
}

type Log = Mutex<Vec<(i32, String)>>;

unsafe extern "C" fn record(
    env: *mut c_void,
    _name: fmi2String,
    status: fmi2Status,
    _cat: fmi2String,
    _fmt: fmi2String,
    msg: *const c_char,
) {
    let text = if msg.is_null() {
        String::new()
    } else {
        unsafe { CStr::from_ptr(msg) }
            .to_string_lossy()
            .into_owned()
    };
    let log = unsafe { &*(env as *const Log) };
    log.lock().unwrap().push((status, text));
}

type Vr = *const fmi2ValueReference;

macro_rules! api {
    ($($name:ident: $t:ty,)*) => {
        /// The FMI functions of one loaded library.
        pub struct Api { $(pub $name: $t,)* }
        impl Api {
            fn load(lib: &str) -> Api {
                let path = build_libraries().join(format!("lib{lib}.so"));
                let c = CString::new(path.to_str().unwrap()).unwrap();
                let h = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
                assert!(!h.is_null(), "dlopen {}", path.display());
                $(
                    let sym = unsafe { libc::dlsym(h, concat!(stringify!($name), "\0").as_ptr() as *const c_char) };
                    assert!(!sym.is_null(), "symbol {} missing", stringify!($name));
                    let $name: $t = unsafe { std::mem::transmute::<*mut c_void, $t>(sym) };
                )*
                Api { $($name,)* }
            }
        }
    };
}

api! {
    fmi2Instantiate: unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const Callbacks, fmi2Boolean, fmi2Boolean) -> fmi2Component,
    fmi2FreeInstance: unsafe extern "C" fn(fmi2Component),
    fmi2SetupExperiment: unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status,
    fmi2EnterInitializationMode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2ExitInitializationMode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2Terminate: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2Reset: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2GetReal: unsafe extern "C" fn(fmi2Component, Vr, usize, *mut f64) -> fmi2Status,
    fmi2GetInteger: unsafe extern "C" fn(fmi2Component, Vr, usize, *mut c_int) -> fmi2Status,
    fmi2GetBoolean: unsafe extern "C" fn(fmi2Component, Vr, usize, *mut c_int) -> fmi2Status,
    fmi2SetReal: unsafe extern "C" fn(fmi2Component, Vr, usize, *const f64) -> fmi2Status,
    fmi2SetInteger: unsafe extern "C" fn(fmi2Component, Vr, usize, *const c_int) -> fmi2Status,
    fmi2SetBoolean: unsafe extern "C" fn(fmi2Component, Vr, usize, *const c_int) -> fmi2Status,
    fmi2SetString: unsafe extern "C" fn(fmi2Component, Vr, usize, *const fmi2String) -> fmi2Status,
    fmi2GetFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    fmi2SetFMUstate: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status,
    fmi2FreeFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    fmi2SerializedFMUstateSize: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status,
    fmi2SerializeFMUstate: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut c_char, usize) -> fmi2Status,
    fmi2DeSerializeFMUstate: unsafe extern "C" fn(fmi2Component, *const c_char, usize, *mut fmi2FMUstate) -> fmi2Status,
    fmi2DoStep: unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status,
}

/// Which FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Which {
    Plant,
    Controller,
}

impl Which {
    fn id(self) -> &'static str {
        match self {
            Which::Plant => AuvFormationPlant::MODEL_IDENTIFIER,
            Which::Controller => AuvFormationController::MODEL_IDENTIFIER,
        }
    }
    fn api(self) -> &'static Api {
        static P: OnceLock<Api> = OnceLock::new();
        static C: OnceLock<Api> = OnceLock::new();
        match self {
            Which::Plant => P.get_or_init(|| Api::load(self.id())),
            Which::Controller => C.get_or_init(|| Api::load(self.id())),
        }
    }
    /// The GUID from the generator of modelDescription.xml.
    pub fn guid(self) -> String {
        match self {
            Which::Plant => xml::guid::<AuvFormationPlant>().unwrap(),
            Which::Controller => xml::guid::<AuvFormationController>().unwrap(),
        }
    }
    /// The value reference of a variable.
    pub fn vr(self, name: &str) -> u32 {
        let r = match self {
            Which::Plant => table_of::<AuvFormationPlant>()
                .unwrap()
                .value_reference(name),
            Which::Controller => table_of::<AuvFormationController>()
                .unwrap()
                .value_reference(name),
        };
        r.unwrap_or_else(|| panic!("{self:?} has no variable {name}"))
    }
    /// The `file://` URI of the crate's resources/.
    pub fn resources(self) -> String {
        format!("file://{}/fmu/{}/resources", root().display(), self.id())
    }
}

/// One instance and its log.
pub struct Inst {
    pub which: Which,
    pub c: fmi2Component,
    log: Box<Log>,
    _cb: Box<Callbacks>,
}

unsafe impl Send for Inst {}

impl Inst {
    /// Instantiates; `Err(messages)` on NULL.
    pub fn try_new(which: Which, guid: &str) -> Result<Inst, Vec<(i32, String)>> {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let cb = Box::new(Callbacks {
            logger: Some(record),
            allocate: None,
            free: None,
            step_finished: None,
            env: &*log as *const Log as *mut c_void,
        });
        let name = CString::new(which.id()).unwrap();
        let guid = CString::new(guid).unwrap();
        let res = CString::new(which.resources()).unwrap();
        let c = unsafe {
            (which.api().fmi2Instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                res.as_ptr(),
                &*cb,
                fmi2False,
                fmi2False,
            )
        };
        if c.is_null() {
            Err(log.lock().unwrap().clone())
        } else {
            Ok(Inst {
                which,
                c,
                log,
                _cb: cb,
            })
        }
    }
    pub fn new(which: Which) -> Inst {
        Inst::try_new(which, &which.guid()).expect("instantiate")
    }
    fn a(&self) -> &'static Api {
        self.which.api()
    }
    pub fn init(&self) -> fmi2Status {
        unsafe {
            let s = (self.a().fmi2SetupExperiment)(self.c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
            if s != fmi2OK {
                return s;
            }
            let s = (self.a().fmi2EnterInitializationMode)(self.c);
            if s != fmi2OK {
                return s;
            }
            (self.a().fmi2ExitInitializationMode)(self.c)
        }
    }
    pub fn initialized(which: Which) -> Inst {
        let i = Inst::new(which);
        assert_eq!(i.init(), fmi2OK, "{:?}", i.messages());
        i
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.a().fmi2DoStep)(self.c, t, h, fmi2True) }
    }
    pub fn terminate(&self) -> fmi2Status {
        unsafe { (self.a().fmi2Terminate)(self.c) }
    }
    pub fn reset(&self) -> fmi2Status {
        unsafe { (self.a().fmi2Reset)(self.c) }
    }
    pub fn get_reals(&self, vrs: &[u32]) -> Vec<f64> {
        let mut v = vec![f64::NAN; vrs.len()];
        let s = unsafe { (self.a().fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        assert_eq!(s, fmi2OK, "{:?}", self.messages());
        v
    }
    pub fn set_reals(&self, vrs: &[u32], v: &[f64]) -> fmi2Status {
        unsafe { (self.a().fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    pub fn get_ints(&self, vrs: &[u32]) -> Vec<i32> {
        let mut v = vec![0; vrs.len()];
        let s =
            unsafe { (self.a().fmi2GetInteger)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        assert_eq!(s, fmi2OK);
        v
    }
    pub fn set_ints(&self, vrs: &[u32], v: &[i32]) -> fmi2Status {
        unsafe { (self.a().fmi2SetInteger)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    pub fn get_bools(&self, vrs: &[u32]) -> Vec<i32> {
        let mut v = vec![0; vrs.len()];
        let s =
            unsafe { (self.a().fmi2GetBoolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        assert_eq!(s, fmi2OK);
        v
    }
    pub fn set_bools(&self, vrs: &[u32], v: &[i32]) -> fmi2Status {
        unsafe { (self.a().fmi2SetBoolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    pub fn real(&self, name: &str) -> f64 {
        self.get_reals(&[self.which.vr(name)])[0]
    }
    pub fn int(&self, name: &str) -> i32 {
        self.get_ints(&[self.which.vr(name)])[0]
    }
    pub fn set_real(&self, name: &str, x: f64) -> fmi2Status {
        self.set_reals(&[self.which.vr(name)], &[x])
    }
    pub fn set_int(&self, name: &str, x: i32) -> fmi2Status {
        self.set_ints(&[self.which.vr(name)], &[x])
    }
    pub fn set_string(&self, name: &str, x: &str) -> fmi2Status {
        let c = CString::new(x).unwrap();
        let p = c.as_ptr();
        unsafe { (self.a().fmi2SetString)(self.c, &self.which.vr(name), 1, &p) }
    }
    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            unsafe { (self.a().fmi2GetFMUstate)(self.c, &mut s) },
            fmi2OK
        );
        s
    }
    /// `fmi2GetFMUstate` returning its status.
    pub fn get_state_status(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { (self.a().fmi2GetFMUstate)(self.c, s) }
    }
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        unsafe { (self.a().fmi2SetFMUstate)(self.c, s) }
    }
    pub fn free_state(&self, mut s: fmi2FMUstate) {
        assert_eq!(
            unsafe { (self.a().fmi2FreeFMUstate)(self.c, &mut s) },
            fmi2OK
        );
    }
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(
            unsafe { (self.a().fmi2SerializedFMUstateSize)(self.c, s, &mut n) },
            fmi2OK
        );
        let mut buf = vec![0u8; n];
        assert_eq!(
            unsafe {
                (self.a().fmi2SerializeFMUstate)(self.c, s, buf.as_mut_ptr() as *mut c_char, n)
            },
            fmi2OK
        );
        buf
    }
    pub fn deserialize(&self, bytes: &[u8]) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let st = unsafe {
            (self.a().fmi2DeSerializeFMUstate)(
                self.c,
                bytes.as_ptr() as *const c_char,
                bytes.len(),
                &mut s,
            )
        };
        assert_eq!(st, fmi2OK, "{:?}", self.messages());
        s
    }
    pub fn messages(&self) -> Vec<(i32, String)> {
        self.log.lock().unwrap().clone()
    }
    /// Whether an error message containing `needle` was logged.
    pub fn logged(&self, needle: &str) -> bool {
        self.messages()
            .iter()
            .any(|(s, m)| *s >= fmi2Error && m.contains(needle))
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { (self.a().fmi2FreeInstance)(self.c) }
    }
}

/// The names wired from the plant to the controller for vehicles 1..=n:
/// (Real names, Integer names).
pub fn wiring(n: usize) -> (Vec<String>, Vec<String>) {
    let mut reals = Vec::new();
    let mut ints = Vec::new();
    for i in 1..=n {
        for c in [
            "position.x",
            "position.y",
            "position.z",
            "attitude.pitch",
            "attitude.yaw",
            "velocity.u",
            "velocity.v",
            "velocity.w",
            "velocity.q",
            "velocity.r",
        ] {
            reals.push(format!("auv[{i}].{c}"));
        }
        for k in 1..=12 {
            for c in ["x", "y", "z", "radius"] {
                reals.push(format!("auv[{i}].sonar[{k}].{c}"));
            }
        }
        ints.push(format!("auv[{i}].sonar.count"));
    }
    (reals, ints)
}

/// Body-acceleration command names of vehicles 1..=n.
pub fn commands(n: usize) -> Vec<String> {
    let mut v = Vec::new();
    for i in 1..=n {
        for c in [
            "command.surge_accel",
            "command.sway_accel",
            "command.heave_accel",
            "command.pitch_accel",
            "command.yaw_accel",
        ] {
            v.push(format!("auv[{i}].{c}"));
        }
    }
    v
}
