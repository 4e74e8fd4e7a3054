//! `AuvfAgent` (one vehicle's DMPC, the unit a vehicle's computer runs),
//! `AuvfFormation` (N agents with their synchronous broadcast exchange) and
//! `AuvfMetrics` (the paper's closed-loop figures of merit, Section 4) for C
//! callers.
//!
//! A control period, as `auv-formation simulate` runs it: observe every
//! vehicle at t_k = k·T ([`auvf_formation_observe`]), record the period
//! ([`auvf_metrics_record_period`]), solve ([`auvf_formation_step`]), record
//! the solves, apply the commands to the vehicles, then advance the plant by
//! T in sub-steps, recording safety after each ([`auvf_metrics_record_safety`]).
//!
//! Faults: [`auvf_formation_faults`] and [`auvf_agent_faults`] give a
//! vehicle's fault bits (`AUVF_FAULT_*`, see [`crate::control::fault`]). A
//! rejected input (non-finite state, contact or broadcast) returns
//! `INVALID_PARAMETER` with a message naming it; the agent then does not
//! solve with it and holds its last good command, and the handle stays
//! usable: the next valid input clears the fault.

use super::plant::{AuvfContact, AuvfPlant, AuvfVehicleState};
use super::scenario::{self, AuvfScenarioConfig};
use super::{guard, ptr, AuvfStatus, FfiError};
use crate::config::control::MAX_WINDOW;
use crate::config::Scenario;
use crate::control::agent::{Agent, Broadcast, StepReport, TrajectoryPoint};
use crate::control::fault::{ActuatorMonitor, Faults};
use crate::control::formation::{agent_seed, Formation};
use crate::control::model::VehicleState;
use crate::control::tracker::Observation;
use crate::metrics::MetricsAccumulator;
use crate::sim::{build_formation, record_period, record_solves, PeriodScratch, SafetyProbe};
use std::ffi::c_char;

/// Number of predicted points in a broadcast (the largest prediction window).
pub const AUVF_MAX_WINDOW: usize = 12;
const _: () = assert!(
    AUVF_MAX_WINDOW == MAX_WINDOW,
    "the C ABI's window size follows the controller's"
);

/// One predicted point of a broadcast trajectory.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct AuvfTrajectoryPoint {
    /// Position, m.
    pub position: [f64; 3],
    /// Earth-frame velocity, m/s.
    pub velocity: [f64; 3],
    /// Attitude (pitch, yaw), rad.
    pub attitude: [f64; 2],
    /// Body rates (q, r), rad/s.
    pub rates: [f64; 2],
}

/// What one vehicle sends to the formation each period.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct AuvfBroadcast {
    /// Index of the sender in the formation.
    pub sender: usize,
    /// Time of the measured pose, s.
    pub time: f64,
    /// Measured pose (x, y, z, θ, ψ).
    pub eta: [f64; 5],
    /// Measured body velocity (u, v, w, q, r).
    pub nu: [f64; 5],
    /// The sender's prediction window P.
    pub window: usize,
    /// Time between trajectory points, s.
    pub dt: f64,
    /// Predicted points at `time + j·dt`, j = 1..AUVF_MAX_WINDOW.
    pub trajectory: [AuvfTrajectoryPoint; AUVF_MAX_WINDOW],
}

impl From<&Broadcast> for AuvfBroadcast {
    fn from(b: &Broadcast) -> Self {
        let mut trajectory = [AuvfTrajectoryPoint::default(); AUVF_MAX_WINDOW];
        for (o, p) in trajectory.iter_mut().zip(&b.trajectory) {
            *o = AuvfTrajectoryPoint {
                position: p.position,
                velocity: p.velocity,
                attitude: p.attitude,
                rates: p.rates,
            };
        }
        AuvfBroadcast {
            sender: b.sender,
            time: b.time,
            eta: b.state.eta,
            nu: b.state.nu,
            window: b.window,
            dt: b.dt,
            trajectory,
        }
    }
}

impl From<&AuvfBroadcast> for Broadcast {
    fn from(b: &AuvfBroadcast) -> Self {
        let mut trajectory = [TrajectoryPoint::default(); MAX_WINDOW];
        for (o, p) in trajectory.iter_mut().zip(&b.trajectory) {
            *o = TrajectoryPoint {
                position: p.position,
                velocity: p.velocity,
                attitude: p.attitude,
                rates: p.rates,
            };
        }
        Broadcast {
            sender: b.sender,
            time: b.time,
            state: VehicleState {
                eta: b.eta,
                nu: b.nu,
            },
            window: b.window,
            dt: b.dt,
            trajectory,
        }
    }
}

/// What an agent's last solve did.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct AuvfAgentReport {
    /// Prediction window P used.
    pub window: usize,
    /// Best cost J.
    pub cost: f64,
    /// Objective evaluations spent.
    pub evaluations: u64,
    /// Compute time of the solve (wall time), s.
    pub elapsed_s: f64,
    /// CPU time of the solving thread over the solve, s (its wall time where
    /// the platform has no per-thread clock).
    pub cpu_s: f64,
    /// Whether the plan respects every danger zone.
    pub feasible: bool,
    /// Whether the leader's broadcast was stale (the follower held station).
    pub leader_stale: bool,
}

impl From<&StepReport> for AuvfAgentReport {
    fn from(r: &StepReport) -> Self {
        AuvfAgentReport {
            window: r.window,
            cost: r.cost,
            evaluations: r.evaluations,
            elapsed_s: r.elapsed.as_secs_f64(),
            cpu_s: r.cpu.as_secs_f64(),
            feasible: r.feasible,
            leader_stale: r.leader_stale,
        }
    }
}

/// The closed-loop figures of merit (a subset of `summary.json`, same
/// definitions).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct AuvfSummary {
    /// Integral of absolute position error per vehicle and step, m.
    pub iae: f64,
    /// Global smoothness, degrees per step.
    pub gs: f64,
    /// Velocity consistency.
    pub vc: f64,
    /// Mean computation duty cycle T_CPU/T (the solving thread's CPU time).
    pub tc_mean: f64,
    /// Largest duty cycle (CPU time).
    pub tc_max: f64,
    /// Mean duty cycle by wall time (includes preemption by other work).
    pub tc_wall_mean: f64,
    /// Largest duty cycle by wall time.
    pub tc_wall_max: f64,
    /// Danger-zone entries (obstacles and vehicles).
    pub danger_entries: u64,
    /// Smallest distance between two vehicles, m.
    pub min_separation: f64,
    /// Smallest distance to any danger-zone boundary (negative inside), m.
    pub min_danger_margin: f64,
    /// Leader's final distance to the goal, m.
    pub goal_error: f64,
    /// First time the leader was within the goal tolerance, s.
    pub time_to_goal: f64,
    /// Control periods recorded.
    pub steps: u64,
}

fn state_in(s: &AuvfVehicleState) -> Result<VehicleState, FfiError> {
    let v = VehicleState {
        eta: s.eta,
        nu: s.nu,
    };
    if !v.is_finite() {
        return Err(FfiError::invalid("state", "pose or velocity not finite"));
    }
    Ok(v)
}

/// Copy `n` C contacts into `out` (radius and position only are used).
///
/// # Safety
/// `contacts` must be NULL with `n == 0`, or point to `n` contacts.
unsafe fn contacts_in(
    contacts: *const AuvfContact,
    n: usize,
    out: &mut Vec<Observation>,
) -> Result<(), FfiError> {
    // SAFETY: forwarded to the caller.
    let cs = unsafe { ptr::slice(contacts, n, "contacts") }?;
    out.clear();
    for (k, c) in cs.iter().enumerate() {
        if !(c.position.iter().all(|v| v.is_finite()) && c.radius.is_finite() && c.radius > 0.0) {
            return Err(FfiError::invalid(
                &format!("contacts[{k}]"),
                "position must be finite and radius finite and > 0",
            ));
        }
        out.push(Observation {
            position: c.position,
            radius: c.radius,
        });
    }
    Ok(())
}

// ------------------------------------------------------------------- faults

/// Fault bit: the others hold only a stale broadcast of this vehicle (it
/// stopped broadcasting).
pub const AUVF_FAULT_BROADCAST_LOST: u32 = 1;
/// Fault bit: (follower) the leader's broadcast is stale; holding station.
pub const AUVF_FAULT_LEADER_LOST: u32 = 2;
/// Fault bit: the vehicle does not move as commanded (stuck or saturated
/// actuator), from the measured velocity against the applied command.
pub const AUVF_FAULT_ACTUATOR: u32 = 4;
/// Fault bit: the last solve failed; the last good command is held.
pub const AUVF_FAULT_SOLVE_FAILED: u32 = 8;
/// Fault bit: the last input was rejected (non-finite or out of order); the
/// last good command is held.
pub const AUVF_FAULT_INPUT_REJECTED: u32 = 16;
/// Fault bit: the vehicle avoids a neighbour whose broadcast is stale.
pub const AUVF_FAULT_NEIGHBOR_STALE: u32 = 32;

const _: () = assert!(
    AUVF_FAULT_BROADCAST_LOST == Faults::BROADCAST_LOST.bits()
        && AUVF_FAULT_LEADER_LOST == Faults::LEADER_LOST.bits()
        && AUVF_FAULT_ACTUATOR == Faults::ACTUATOR.bits()
        && AUVF_FAULT_SOLVE_FAILED == Faults::SOLVE_FAILED.bits()
        && AUVF_FAULT_INPUT_REJECTED == Faults::INPUT_REJECTED.bits()
        && AUVF_FAULT_NEIGHBOR_STALE == Faults::NEIGHBOR_STALE.bits(),
    "the C ABI's fault bits follow the controller's"
);

/// Write vehicle `vehicle`'s fault bits (`AUVF_FAULT_*`, 0 = none) after the
/// last observation and step to `*faults`.
///
/// # Safety
/// `formation` must be a live handle, `faults` writable.
#[no_mangle]
pub unsafe extern "C" fn auvf_formation_faults(
    formation: *const AuvfFormation,
    vehicle: usize,
    faults: *mut u32,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let f = unsafe { ptr::as_ref(formation, "formation") }?;
        check_agent(f.inner.len(), vehicle)?;
        // SAFETY: per the contract.
        unsafe { ptr::write(faults, f.inner.faults(vehicle).bits(), "faults") }
    })
}

/// Write the agent's fault bits (`AUVF_FAULT_*` except `BROADCAST_LOST`,
/// which only a formation can see) to `*faults`.
///
/// # Safety
/// `agent` must be a live handle, `faults` writable.
#[no_mangle]
pub unsafe extern "C" fn auvf_agent_faults(
    agent: *const AuvfAgent,
    faults: *mut u32,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let a = unsafe { ptr::as_ref(agent, "agent") }?;
        let mut f = Faults::NONE;
        f.set(Faults::ACTUATOR, a.monitor.faulty());
        f.set(Faults::INPUT_REJECTED, a.rejected || a.bad_broadcasts);
        f.set(Faults::SOLVE_FAILED, a.solve_failed);
        f.set(
            Faults::LEADER_LOST,
            !a.solve_failed && a.inner.last_report().is_some_and(|r| r.leader_stale),
        );
        f.set(Faults::NEIGHBOR_STALE, a.neighbor_stale);
        // SAFETY: per the contract.
        unsafe { ptr::write(faults, f.bits(), "faults") }
    })
}

/// Check the broadcasts a C caller passes: every number finite, `dt > 0`.
fn check_broadcasts(bs: &[AuvfBroadcast]) -> Result<(), FfiError> {
    for (k, b) in bs.iter().enumerate() {
        let bad = if !(b.dt.is_finite() && b.dt > 0.0) {
            Some("dt must be finite and > 0")
        } else if !Broadcast::from(b).is_finite() {
            Some("a time, pose, velocity or trajectory value is not finite")
        } else {
            None
        };
        if let Some(why) = bad {
            return Err(FfiError::invalid(
                &format!("broadcasts[{k}] (sender {})", b.sender),
                format!("{why}; the agent did not solve and holds its last command"),
            ));
        }
    }
    Ok(())
}

// ---------------------------------------------------------------- formation

/// N agents with their broadcast exchange (opaque).
pub struct AuvfFormation {
    inner: Formation,
    observed: Vec<bool>,
    observations: Vec<Observation>,
}

fn new_formation(s: Scenario) -> Result<AuvfFormation, FfiError> {
    Ok(AuvfFormation {
        inner: build_formation(&s, s.seed)?,
        observed: vec![false; s.vehicles.len()],
        observations: Vec::with_capacity(16),
    })
}

/// Create the formation controller of the paper's scenario with the
/// overrides of `config` (its `seed` seeds every agent's optimizer).
///
/// Ownership: the caller owns the new handle (free with [`auvf_formation_free`]).
///
/// # Safety
/// `config` must point to a valid config, `out` to writable storage.
#[no_mangle]
pub unsafe extern "C" fn auvf_formation_new(
    config: *const AuvfScenarioConfig,
    out: *mut *mut AuvfFormation,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract (`out` writable, `config` valid).
        unsafe {
            ptr::construct(out, || {
                new_formation(scenario::from_config(ptr::as_ref(config, "config")?)?)
            })
        }
    })
}

/// Create the formation controller of a scenario file (its `[controller]`
/// and `[optimizer]` sections, its vehicles and seed).
///
/// Ownership: the path is only read; the caller owns the new handle.
///
/// # Safety
/// `scenario_path` must be a NUL-terminated string, `out` writable.
#[no_mangle]
pub unsafe extern "C" fn auvf_formation_new_from_file(
    scenario_path: *const c_char,
    out: *mut *mut AuvfFormation,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract (`out` writable, `scenario_path` a C string).
        unsafe { ptr::construct(out, || new_formation(scenario::from_file(scenario_path)?)) }
    })
}

fn check_agent(n: usize, vehicle: usize) -> Result<(), FfiError> {
    if vehicle >= n {
        return Err(FfiError::invalid(
            "vehicle",
            format!("index {vehicle} out of range (the formation has {n} vehicles)"),
        ));
    }
    Ok(())
}

/// Write the number of vehicles to `*count`.
///
/// # Safety
/// `formation` must be a live handle, `count` writable.
#[no_mangle]
pub unsafe extern "C" fn auvf_formation_vehicle_count(
    formation: *const AuvfFormation,
    count: *mut usize,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let f = unsafe { ptr::as_ref(formation, "formation") }?;
        // SAFETY: per the contract.
        unsafe { ptr::write(count, f.inner.len(), "count") }
    })
}

/// Give vehicle `vehicle`'s measurement at time `t` (s): its state (`thrust`
/// and `rudder` are ignored) and its `n_contacts` sonar contacts.
///
/// Errors: `NULL_PARAMETER`, `INVALID_PARAMETER` (index, non-finite value,
/// time going backwards; the agent keeps its previous measurement, does not
/// solve at the next [`auvf_formation_step`] and holds its last command).
///
/// # Safety
/// `formation` must be a live handle, `state` valid, `contacts` NULL with
/// `n_contacts == 0` or `n_contacts` valid contacts.
#[no_mangle]
pub unsafe extern "C" fn auvf_formation_observe(
    formation: *mut AuvfFormation,
    vehicle: usize,
    t: f64,
    state: *const AuvfVehicleState,
    contacts: *const AuvfContact,
    n_contacts: usize,
) -> AuvfStatus {
    // SAFETY: per the contract.
    unsafe { auvf_formation_observe_ahead(formation, vehicle, t, state, contacts, n_contacts, 0.0) }
}

/// As [`auvf_formation_observe`], for a command that reaches the vehicle
/// `lead` seconds after the measurement (0 ≤ lead ≤ T; e.g. a master that
/// steps Jacobi-style): the agent plans from the state its prediction model
/// gives at `t + lead` under the command it holds, and every time of its
/// plan is taken from there (`docs/method.md` §6). Give every vehicle of a
/// period the same lead; 0 is [`auvf_formation_observe`].
///
/// Errors: as [`auvf_formation_observe`], and `INVALID_PARAMETER` for a lead
/// that is not finite or outside 0..=T.
///
/// # Safety
/// As [`auvf_formation_observe`].
#[no_mangle]
pub unsafe extern "C" fn auvf_formation_observe_ahead(
    formation: *mut AuvfFormation,
    vehicle: usize,
    t: f64,
    state: *const AuvfVehicleState,
    contacts: *const AuvfContact,
    n_contacts: usize,
    lead: f64,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let f = unsafe { ptr::as_mut(formation, "formation") }?;
        check_agent(f.inner.len(), vehicle)?;
        let r = (|| -> Result<(), FfiError> {
            // SAFETY: per the contract.
            let s = state_in(unsafe { ptr::as_ref(state, "state") }?)?;
            // SAFETY: per the contract.
            unsafe { contacts_in(contacts, n_contacts, &mut f.observations) }?;
            f.inner
                .observe_ahead(vehicle, t, s, &f.observations, lead)?;
            Ok(())
        })();
        match r {
            Ok(()) => f.observed[vehicle] = true,
            Err(_) => f.inner.reject_observation(vehicle),
        }
        r
    })
}

/// One control period: every agent broadcasts, then solves with this
/// period's broadcasts. An agent whose solve fails holds its last command;
/// the call then returns `NUMERICAL` naming it, and the others' commands are
/// still updated. `INVALID_STATE` before every vehicle has been observed.
///
/// # Safety
/// `formation` must be a live handle.
#[no_mangle]
pub unsafe extern "C" fn auvf_formation_step(formation: *mut AuvfFormation) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let f = unsafe { ptr::as_mut(formation, "formation") }?;
        if let Some(i) = f.observed.iter().position(|o| !o) {
            return Err(FfiError::new(
                AuvfStatus::InvalidState,
                format!("vehicle {i} has not been observed yet: call auvf_formation_observe first"),
            ));
        }
        f.inner.step()?;
        Ok(())
    })
}

/// Copy vehicle `vehicle`'s current command (u̇, v̇, ẇ, q̇, ṙ) into `accel[5]`.
///
/// # Safety
/// `formation` must be a live handle, `accel` 5 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn auvf_formation_command(
    formation: *const AuvfFormation,
    vehicle: usize,
    accel: *mut f64,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let f = unsafe { ptr::as_ref(formation, "formation") }?;
        check_agent(f.inner.len(), vehicle)?;
        // SAFETY: per the contract.
        let out = unsafe { ptr::slice_mut(accel, 5, "accel") }?;
        out.copy_from_slice(&f.inner.command(vehicle).unwrap_or([0.0; 5]));
        Ok(())
    })
}

/// Copy vehicle `vehicle`'s last solve report into `*report`
/// (`INVALID_STATE` before its first successful solve).
///
/// # Safety
/// `formation` must be a live handle, `report` writable.
#[no_mangle]
pub unsafe extern "C" fn auvf_formation_report(
    formation: *const AuvfFormation,
    vehicle: usize,
    report: *mut AuvfAgentReport,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let f = unsafe { ptr::as_ref(formation, "formation") }?;
        check_agent(f.inner.len(), vehicle)?;
        let r = f
            .inner
            .report(vehicle)
            .ok_or_else(|| FfiError::new(AuvfStatus::InvalidState, "no solve yet"))?;
        // SAFETY: per the contract.
        unsafe { ptr::write(report, AuvfAgentReport::from(r), "report") }
    })
}

/// Switch vehicle `vehicle`'s broadcast link on or off (off: the others keep
/// using its last broadcast, which ages and is eventually treated as stale).
///
/// # Safety
/// `formation` must be a live handle.
#[no_mangle]
pub unsafe extern "C" fn auvf_formation_set_link(
    formation: *mut AuvfFormation,
    vehicle: usize,
    up: bool,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let f = unsafe { ptr::as_mut(formation, "formation") }?;
        check_agent(f.inner.len(), vehicle)?;
        f.inner.set_link(vehicle, up);
        Ok(())
    })
}

/// Release a formation; NULL is a no-op.
///
/// # Safety
/// `formation` must be NULL or a live handle, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn auvf_formation_free(formation: *mut AuvfFormation) {
    let _ = guard(|| {
        // SAFETY: per the contract.
        unsafe { ptr::free_handle(formation) };
        Ok(())
    });
}

// -------------------------------------------------------------------- agent

/// One vehicle's controller (opaque).
pub struct AuvfAgent {
    inner: Agent,
    observed: bool,
    observations: Vec<Observation>,
    shared: Vec<Observation>,
    broadcasts: Vec<Broadcast>,
    monitor: ActuatorMonitor,
    rejected: bool,
    bad_broadcasts: bool,
    solve_failed: bool,
    neighbor_stale: bool,
}

fn new_agent(s: &Scenario, vehicle: usize) -> Result<AuvfAgent, FfiError> {
    check_agent(s.vehicles.len(), vehicle)?;
    let cfg = s.optimizer.clone();
    let limits = cfg.limits();
    let mut make = |b: &crate::optim::Bounds| crate::optim::build(cfg.algorithm, b.clone(), &cfg);
    let inner = Agent::new(s, vehicle, &mut make, limits, agent_seed(s.seed, vehicle))?;
    Ok(AuvfAgent {
        monitor: inner.actuator_monitor(),
        rejected: false,
        bad_broadcasts: false,
        solve_failed: false,
        neighbor_stale: false,
        inner,
        observed: false,
        observations: Vec::with_capacity(16),
        shared: Vec::with_capacity(16),
        broadcasts: Vec::with_capacity(s.vehicles.len()),
    })
}

/// Create vehicle `vehicle`'s controller for the paper's scenario with the
/// overrides of `config`. Its optimizer is seeded from `config->seed` and
/// `vehicle` exactly as in a formation, so N agents stepped by hand
/// reproduce `AuvfFormation`.
///
/// Ownership: the caller owns the new handle (free with [`auvf_agent_free`]).
///
/// # Safety
/// `config` must point to a valid config, `out` to writable storage.
#[no_mangle]
pub unsafe extern "C" fn auvf_agent_new(
    config: *const AuvfScenarioConfig,
    vehicle: usize,
    out: *mut *mut AuvfAgent,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract (`out` writable, `config` valid).
        unsafe {
            ptr::construct(out, || {
                new_agent(
                    &scenario::from_config(ptr::as_ref(config, "config")?)?,
                    vehicle,
                )
            })
        }
    })
}

/// Create vehicle `vehicle`'s controller from a scenario file, seeded as in
/// [`auvf_agent_new`].
///
/// Ownership: the path is only read; the caller owns the new handle.
///
/// # Safety
/// `scenario_path` must be a NUL-terminated string, `out` writable.
#[no_mangle]
pub unsafe extern "C" fn auvf_agent_new_from_file(
    scenario_path: *const c_char,
    vehicle: usize,
    out: *mut *mut AuvfAgent,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract (`out` writable, `scenario_path` a C string).
        unsafe {
            ptr::construct(out, || {
                new_agent(&scenario::from_file(scenario_path)?, vehicle)
            })
        }
    })
}

/// Give the agent its own measurement at time `t`: state and sonar contacts.
///
/// # Safety
/// As [`auvf_formation_observe`].
#[no_mangle]
pub unsafe extern "C" fn auvf_agent_observe(
    agent: *mut AuvfAgent,
    t: f64,
    state: *const AuvfVehicleState,
    contacts: *const AuvfContact,
    n_contacts: usize,
) -> AuvfStatus {
    // SAFETY: per the contract.
    unsafe { auvf_agent_observe_ahead(agent, t, state, contacts, n_contacts, 0.0) }
}

/// As [`auvf_agent_observe`], for a command that reaches the vehicle `lead`
/// seconds after the measurement (see [`auvf_formation_observe_ahead`]).
///
/// # Safety
/// As [`auvf_formation_observe`].
#[no_mangle]
pub unsafe extern "C" fn auvf_agent_observe_ahead(
    agent: *mut AuvfAgent,
    t: f64,
    state: *const AuvfVehicleState,
    contacts: *const AuvfContact,
    n_contacts: usize,
    lead: f64,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let a = unsafe { ptr::as_mut(agent, "agent") }?;
        let r = (|| -> Result<(), FfiError> {
            // SAFETY: per the contract.
            let s = state_in(unsafe { ptr::as_ref(state, "state") }?)?;
            // SAFETY: per the contract.
            unsafe { contacts_in(contacts, n_contacts, &mut a.observations) }?;
            let applied = a.inner.command();
            a.inner.observe_ahead(t, s, &a.observations, lead)?;
            a.monitor.observe(t, &s, applied);
            Ok(())
        })();
        a.rejected = r.is_err();
        if r.is_ok() {
            a.observed = true;
        }
        r
    })
}

/// Add the sonar contacts another vehicle measured at time `t` (the same
/// instant as this agent's last observation) to this agent's tracks, after
/// [`auvf_agent_observe`] and before [`auvf_agent_solve`]: the hand-stepped
/// counterpart of the sharing `AuvfFormation` does itself with
/// `controller.share_contacts` (call once per neighbour, with the contacts
/// that neighbour passed to its own observe; ignored when the scenario's
/// `share_contacts` is off). Positive information only.
///
/// Errors: a null agent, or `contacts` null with `n_contacts > 0`
/// (`AUVF_STATUS_NULL_PARAMETER`); a contact with a non-finite position or
/// a radius not finite and > 0 (`AUVF_STATUS_INVALID_PARAMETER`, nothing
/// taken); a call before the first observation or after a rejected one
/// (`AUVF_STATUS_INVALID_STATE`); a time other than the last observation's
/// (`AUVF_STATUS_INVALID_PARAMETER`). The agent stays usable after each.
///
/// # Safety
/// `agent` must be a live handle, `contacts` point to `n_contacts` values.
#[no_mangle]
pub unsafe extern "C" fn auvf_agent_share_contacts(
    agent: *mut AuvfAgent,
    t: f64,
    contacts: *const AuvfContact,
    n_contacts: usize,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let a = unsafe { ptr::as_mut(agent, "agent") }?;
        if a.rejected {
            return Err(crate::Error::InvalidState(
                "the agent's observation of this period was rejected; observe again first".into(),
            )
            .into());
        }
        // SAFETY: per the contract.
        unsafe { contacts_in(contacts, n_contacts, &mut a.shared) }?;
        a.inner.share(t, &a.shared)?;
        Ok(())
    })
}

/// Write this period's broadcast of the agent (after its observation) to
/// `*out`, to be sent to the other vehicles.
///
/// # Safety
/// `agent` must be a live handle, `out` writable.
#[no_mangle]
pub unsafe extern "C" fn auvf_agent_broadcast(
    agent: *const AuvfAgent,
    out: *mut AuvfBroadcast,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let a = unsafe { ptr::as_ref(agent, "agent") }?;
        if !a.observed {
            return Err(FfiError::new(
                AuvfStatus::InvalidState,
                "no observation yet: call auvf_agent_observe first",
            ));
        }
        // SAFETY: per the contract.
        unsafe { ptr::write(out, AuvfBroadcast::from(&a.inner.broadcast()), "out") }
    })
}

/// Plan this period with the formation's broadcasts (`n` of them, any order;
/// the agent's own is ignored) and update the command.
///
/// Errors: `INVALID_PARAMETER` for a broadcast with a non-finite value or
/// `dt <= 0` (named in the message); `INVALID_STATE` before the first
/// observation or when this period's observation was rejected;
/// `NUMERICAL` when the solve fails. On every error the agent does not
/// solve and holds its last good command.
///
/// # Safety
/// `agent` must be a live handle; `broadcasts` NULL with `n == 0`, or `n` broadcasts.
#[no_mangle]
pub unsafe extern "C" fn auvf_agent_solve(
    agent: *mut AuvfAgent,
    broadcasts: *const AuvfBroadcast,
    n: usize,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let a = unsafe { ptr::as_mut(agent, "agent") }?;
        // SAFETY: per the contract.
        let bs = unsafe { ptr::slice(broadcasts, n, "broadcasts") }?;
        a.bad_broadcasts = check_broadcasts(bs).is_err();
        check_broadcasts(bs)?;
        if a.rejected {
            return Err(FfiError::new(
                AuvfStatus::InvalidState,
                "this period's observation was rejected: the agent did not solve and holds its last command",
            ));
        }
        a.broadcasts.clear();
        a.broadcasts.extend(bs.iter().map(Broadcast::from));
        if let Some(t) = a.inner.observed_at() {
            let (me, age) = (a.inner.index(), a.inner.broadcast_max_age());
            a.neighbor_stale = a
                .broadcasts
                .iter()
                .any(|b| b.sender != me && t - b.time > age);
        }
        let r = a.inner.solve(&a.broadcasts);
        a.solve_failed = r.is_err();
        r?;
        Ok(())
    })
}

/// Copy the agent's current command (u̇, v̇, ẇ, q̇, ṙ) into `accel[5]`.
///
/// # Safety
/// `agent` must be a live handle, `accel` 5 writable doubles.
#[no_mangle]
pub unsafe extern "C" fn auvf_agent_command(
    agent: *const AuvfAgent,
    accel: *mut f64,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let a = unsafe { ptr::as_ref(agent, "agent") }?;
        // SAFETY: per the contract.
        let out = unsafe { ptr::slice_mut(accel, 5, "accel") }?;
        out.copy_from_slice(&a.inner.command());
        Ok(())
    })
}

/// Copy the agent's last solve report (`INVALID_STATE` before the first).
///
/// # Safety
/// `agent` must be a live handle, `report` writable.
#[no_mangle]
pub unsafe extern "C" fn auvf_agent_report(
    agent: *const AuvfAgent,
    report: *mut AuvfAgentReport,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let a = unsafe { ptr::as_ref(agent, "agent") }?;
        let r = a
            .inner
            .last_report()
            .ok_or_else(|| FfiError::new(AuvfStatus::InvalidState, "no solve yet"))?;
        // SAFETY: per the contract.
        unsafe { ptr::write(report, AuvfAgentReport::from(r), "report") }
    })
}

/// Release an agent; NULL is a no-op.
///
/// # Safety
/// `agent` must be NULL or a live handle, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn auvf_agent_free(agent: *mut AuvfAgent) {
    let _ = guard(|| {
        // SAFETY: per the contract.
        unsafe { ptr::free_handle(agent) };
        Ok(())
    });
}

// ------------------------------------------------------------------ metrics

/// The metrics of a run (opaque).
pub struct AuvfMetrics {
    inner: MetricsAccumulator,
    n: usize,
    leader: usize,
    states: Vec<VehicleState>,
    scratch: PeriodScratch,
    probe: SafetyProbe,
}

/// Start the metrics of a run of `plant`'s scenario (records the initial
/// safety state).
///
/// # Safety
/// `plant` must be a live handle, `out` writable.
#[no_mangle]
pub unsafe extern "C" fn auvf_metrics_new(
    plant: *const AuvfPlant,
    out: *mut *mut AuvfMetrics,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract (`out` writable, `plant` live).
        unsafe {
            ptr::construct(out, || {
                let p = ptr::as_ref(plant, "plant")?;
                let s = &p.scenario;
                let n = p.ocean.n_vehicles();
                let mut m = AuvfMetrics {
                    inner: MetricsAccumulator::for_scenario(s),
                    n,
                    leader: s.leader_index(),
                    states: Vec::with_capacity(n),
                    scratch: PeriodScratch::default(),
                    probe: SafetyProbe::default(),
                };
                m.probe.record_ocean(&mut m.inner, 0.0, &p.ocean);
                Ok(m)
            })
        }
    })
}

fn check_sizes(m: &AuvfMetrics, p: &AuvfPlant, f: Option<&AuvfFormation>) -> Result<(), FfiError> {
    let n = m.n;
    if p.ocean.n_vehicles() != n || f.is_some_and(|f| f.inner.len() != n) {
        return Err(FfiError::invalid(
            "plant/formation",
            format!("vehicle counts differ from the metrics' {n}"),
        ));
    }
    Ok(())
}

/// Record control period `t`: every vehicle's pose and velocity from
/// `plant`, and its desired position from `formation` (call after observing).
///
/// # Safety
/// All three must be live handles.
#[no_mangle]
pub unsafe extern "C" fn auvf_metrics_record_period(
    metrics: *mut AuvfMetrics,
    plant: *const AuvfPlant,
    formation: *const AuvfFormation,
    t: f64,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let m = unsafe { ptr::as_mut(metrics, "metrics") }?;
        // SAFETY: per the contract.
        let p = unsafe { ptr::as_ref(plant, "plant") }?;
        // SAFETY: per the contract.
        let f = unsafe { ptr::as_ref(formation, "formation") }?;
        check_sizes(m, p, Some(f))?;
        if !t.is_finite() {
            return Err(FfiError::invalid("t", "not finite"));
        }
        m.states.clear();
        m.states.extend((0..m.n).map(|i| {
            let v = p.ocean.vehicle(i);
            VehicleState {
                eta: v.eta,
                nu: v.nu,
            }
        }));
        record_period(
            &mut m.inner,
            &mut m.scratch,
            &f.inner,
            m.leader,
            t,
            &m.states,
            None,
        );
        Ok(())
    })
}

/// Record every agent's last solve of `formation` (call after
/// [`auvf_formation_step`]; a failed solve is counted as such).
///
/// # Safety
/// Both must be live handles.
#[no_mangle]
pub unsafe extern "C" fn auvf_metrics_record_solves(
    metrics: *mut AuvfMetrics,
    formation: *const AuvfFormation,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let m = unsafe { ptr::as_mut(metrics, "metrics") }?;
        // SAFETY: per the contract.
        let f = unsafe { ptr::as_ref(formation, "formation") }?;
        if f.inner.len() != m.n {
            return Err(FfiError::invalid("formation", "vehicle count differs"));
        }
        record_solves(&f.inner, &mut m.inner);
        Ok(())
    })
}

/// Record the safety figures after the plant advanced by `h` seconds
/// (danger-zone entries and their duration, separations, margins).
///
/// # Safety
/// Both must be live handles.
#[no_mangle]
pub unsafe extern "C" fn auvf_metrics_record_safety(
    metrics: *mut AuvfMetrics,
    plant: *const AuvfPlant,
    h: f64,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let m = unsafe { ptr::as_mut(metrics, "metrics") }?;
        // SAFETY: per the contract.
        let p = unsafe { ptr::as_ref(plant, "plant") }?;
        check_sizes(m, p, None)?;
        if !(h.is_finite() && h >= 0.0) {
            return Err(FfiError::invalid(
                "h",
                format!("must be finite and >= 0, got {h}"),
            ));
        }
        m.probe.record_ocean(&mut m.inner, h, &p.ocean);
        Ok(())
    })
}

/// Write the summary so far to `*summary`.
///
/// # Safety
/// `metrics` must be a live handle, `summary` writable.
#[no_mangle]
pub unsafe extern "C" fn auvf_metrics_summary(
    metrics: *const AuvfMetrics,
    summary: *mut AuvfSummary,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let m = unsafe { ptr::as_ref(metrics, "metrics") }?;
        let s = m.inner.summary();
        let out = AuvfSummary {
            iae: s.iae,
            gs: s.gs,
            vc: s.vc,
            tc_mean: s.tc_mean,
            tc_max: s.tc_max,
            tc_wall_mean: s.tc_wall_mean,
            tc_wall_max: s.tc_wall_max,
            danger_entries: s.danger_entries,
            min_separation: s.min_separation,
            min_danger_margin: s.min_danger_margin,
            goal_error: s.goal_error,
            time_to_goal: s.time_to_goal,
            steps: s.steps,
        };
        // SAFETY: per the contract.
        unsafe { ptr::write(summary, out, "summary") }
    })
}

/// Release metrics; NULL is a no-op.
///
/// # Safety
/// `metrics` must be NULL or a live handle, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn auvf_metrics_free(metrics: *mut AuvfMetrics) {
    let _ = guard(|| {
        // SAFETY: per the contract.
        unsafe { ptr::free_handle(metrics) };
        Ok(())
    });
}
