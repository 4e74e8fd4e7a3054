//! One control period, in the two halves every front end splits it into.
//!
//! * **The controller's half** ([`Controller`]): every vehicle observes
//!   (now, or ahead by the command's delay), the formation shares contacts
//!   and broadcasts with the scenario's broadcast losses applied, every
//!   agent solves its rolling optimization (Section 3.5 of the paper), the
//!   period is recorded in the tracking metrics (IAE, GS, VC of Section 5.3)
//!   and every solve in Tc; fault changes are logged.
//! * **The plant's half**: the interval is cut into plant steps
//!   ([`substeps`]), the ground-truth safety figures are recorded after each
//!   ([`SafetyProbe`]), and the leader's stay at the goal is counted
//!   ([`GoalHold`]).
//!
//! `auv-formation simulate` runs both halves in one process
//! ([`super::Run`]); the controller FMU runs the first, the plant FMU the
//! second, and the C ABI's `auvf_metrics_*` functions record through the
//! same functions, so every front end records a period the same way.
//!
//! ```
//! use auv_formation::sim::{substeps, GoalHold};
//! // a 0.5 s control period in plant steps of 0.05 s
//! assert_eq!(substeps(0.5, 0.05).unwrap(), (10, 0.05));
//! let mut hold = GoalHold::default();
//! for _ in 0..20 {
//!     hold.update(true, 0.5);
//! }
//! assert!(hold.complete()); // 10 s at the goal
//! ```

use super::world::World;
use crate::config::Scenario;
use crate::control::fault::Faults;
use crate::control::model::VehicleState;
use crate::control::tracker::Observation;
use crate::control::Formation;
use crate::metrics::MetricsAccumulator;
use crate::plant::Ocean;
use crate::{Error, Result};
use std::borrow::BorrowMut;

/// Seconds the leader must stay within the goal tolerance before a run that
/// stops at the goal ends.
pub const GOAL_HOLD: f64 = 10.0;

/// Relative tolerance of step lengths: masters on integer time (libcosim)
/// pass h as a difference of nanosecond time points, which varies in the
/// last bits, so steps this close count as the same step, and a hold of
/// such steps this close to [`GOAL_HOLD`] as complete.
pub const STEP_REL_TOL: f64 = 1e-9;

/// The most plant steps one interval may be cut into.
pub const MAX_SUBSTEPS: f64 = 1e7;

/// Cut an interval of `interval` seconds into `n = max(1, round(interval /
/// plant_step))` equal plant steps; returns `(n, interval / n)`.
///
/// # Errors
/// [`Error::InvalidInput`] when `n` would exceed [`MAX_SUBSTEPS`].
pub fn substeps(interval: f64, plant_step: f64) -> Result<(usize, f64)> {
    let ratio = interval / plant_step;
    if ratio > MAX_SUBSTEPS {
        return Err(Error::input(
            "step",
            format!("{interval} s needs more than {MAX_SUBSTEPS:e} plant steps of {plant_step} s"),
        ));
    }
    let n = (ratio.round() as usize).max(1);
    Ok((n, interval / n as f64))
}

/// Whether the leader of `scenario` at `position` is within the goal
/// tolerance.
pub fn at_goal(scenario: &Scenario, position: [f64; 3]) -> bool {
    crate::geom::dist(position, scenario.goal.position) <= scenario.goal.tolerance
}

/// Counts the leader's consecutive steps at the goal: the run may end once
/// it has stayed [`GOAL_HOLD`] seconds (a change of step length restarts the
/// count; steps within [`STEP_REL_TOL`] are the same step).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GoalHold {
    settled: u64,
    last_h: f64,
}

impl GoalHold {
    /// Count the end of a step of `h` seconds with the leader at the goal or
    /// not.
    pub fn update(&mut self, at_goal: bool, h: f64) {
        if at_goal {
            if (self.last_h - h).abs() > STEP_REL_TOL * h {
                self.settled = 0;
            }
            self.settled += 1;
        } else {
            self.settled = 0;
        }
        self.last_h = h;
    }

    /// Whether the leader has been at the goal for [`GOAL_HOLD`] seconds.
    pub fn complete(&self) -> bool {
        // steps a few ulps short of h add up short of the hold
        self.settled as f64 * self.last_h >= GOAL_HOLD * (1.0 - STEP_REL_TOL)
    }
}

/// Scratch for recording the ground-truth safety figures (danger-zone
/// entries, separations, margins) after a plant step.
#[derive(Debug, Clone, Default)]
pub struct SafetyProbe {
    positions: Vec<[f64; 3]>,
    truth: Vec<([f64; 3], f64)>,
}

impl SafetyProbe {
    /// Record the state of `world` after a step of `h` seconds (0 for the
    /// initial state).
    pub fn record_world(&mut self, metrics: &mut MetricsAccumulator, h: f64, world: &dyn World) {
        world.obstacles(&mut self.truth);
        self.positions.clear();
        self.positions
            .extend((0..world.vehicle_count()).map(|i| world.state(i).position()));
        metrics.record_safety(h, &self.positions, &self.truth);
    }

    /// Record the state of the plant `ocean` after a step of `h` seconds.
    pub fn record_ocean(&mut self, metrics: &mut MetricsAccumulator, h: f64, ocean: &Ocean) {
        self.truth.clear();
        self.truth
            .extend(ocean.obstacles().iter().map(|o| (o.center, o.radius)));
        self.positions.clear();
        self.positions.extend(
            ocean
                .vehicles()
                .iter()
                .map(|v| [v.eta[0], v.eta[1], v.eta[2]]),
        );
        metrics.record_safety(h, &self.positions, &self.truth);
    }
}

/// Record every agent's last solve of `formation` in `metrics` (a failed
/// solve is counted as such).
pub fn record_solves(formation: &Formation, metrics: &mut MetricsAccumulator) {
    for i in 0..formation.len() {
        match (formation.failed(i), formation.report(i)) {
            (false, Some(r)) => metrics.record_solve(
                i,
                r.cpu.as_secs_f64(),
                r.elapsed.as_secs_f64(),
                r.window,
                r.feasible,
            ),
            _ => metrics.record_failure(),
        }
    }
}

/// The per-period buffers of [`record_period`].
#[derive(Debug, Clone, Default)]
pub struct PeriodScratch {
    etas: Vec<[f64; 5]>,
    nus: Vec<[f64; 5]>,
    desired: Vec<Option<[f64; 3]>>,
}

impl PeriodScratch {
    /// Every vehicle's desired position of the last recorded period (`None`
    /// where undefined).
    pub fn desired(&self) -> &[Option<[f64; 3]>] {
        &self.desired
    }
}

/// Record the period at `t` in `metrics`: every vehicle's measured state
/// and its desired position — the leader's reference point for the leader
/// (or `leader_desired` when given), the leader's measured position plus
/// the slot offset for a follower.
pub fn record_period(
    metrics: &mut MetricsAccumulator,
    scratch: &mut PeriodScratch,
    formation: &Formation,
    leader: usize,
    t: f64,
    states: &[VehicleState],
    leader_desired: Option<[f64; 3]>,
) {
    let ls = states.get(leader).copied();
    scratch.etas.clear();
    scratch.etas.extend(states.iter().map(|s| s.eta));
    scratch.nus.clear();
    scratch.nus.extend(states.iter().map(|s| s.nu));
    scratch.desired.clear();
    scratch
        .desired
        .extend(formation.agents().iter().enumerate().map(|(i, a)| {
            match (i == leader, leader_desired) {
                (true, Some(d)) => Some(d),
                _ => a.desired_position(ls.as_ref()),
            }
        }));
    metrics.record_period(t, &scratch.etas, &scratch.nus, &scratch.desired);
}

/// The controller's half of the closed loop: a formation (owned, or
/// borrowed as `Controller<&mut Formation>`), the scenario's broadcast
/// losses and the log of every change of a vehicle's reported faults.
#[derive(Debug)]
pub struct Controller<F: BorrowMut<Formation> = Formation> {
    formation: F,
    leader: usize,
    losses: Vec<(usize, f64)>,
    link_loss: Option<(usize, f64)>,
    seen: Vec<Faults>,
    fault_changes: Vec<(f64, usize, Faults)>,
    scratch: PeriodScratch,
}

impl Controller<Formation> {
    /// The formation of `scenario`, agent i seeded from `seed` and i (see
    /// [`build_formation`]).
    ///
    /// # Errors
    /// As [`build_formation`].
    pub fn new(scenario: &Scenario, seed: u64) -> Result<Self> {
        Controller::with_formation(scenario, build_formation(scenario, seed)?)
    }
}

impl<F: BorrowMut<Formation>> Controller<F> {
    /// The controller half of `scenario` around `formation`.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when the formation and the scenario disagree
    /// on the number of vehicles.
    pub fn with_formation(scenario: &Scenario, formation: F) -> Result<Self> {
        let n = formation.borrow().len();
        if n != scenario.vehicles.len() {
            return Err(Error::input(
                "formation",
                format!("{n} agents, the scenario has {}", scenario.vehicles.len()),
            ));
        }
        Ok(Controller {
            formation,
            leader: scenario.leader_index(),
            losses: scenario
                .faults
                .broadcast_loss
                .iter()
                .map(|b| (b.vehicle, b.from))
                .collect(),
            link_loss: None,
            seen: vec![Faults::NONE; n],
            fault_changes: Vec::new(),
            scratch: PeriodScratch::default(),
        })
    }

    /// Also cut the transmissions of (vehicle, from time s) for the rest of
    /// the run (its link is up before).
    pub fn set_link_loss(&mut self, link_loss: Option<(usize, f64)>) {
        self.link_loss = link_loss;
    }

    /// The formation.
    pub fn formation(&self) -> &Formation {
        self.formation.borrow()
    }

    /// The formation, mutably.
    pub fn formation_mut(&mut self) -> &mut Formation {
        self.formation.borrow_mut()
    }

    /// The leader's index.
    pub fn leader(&self) -> usize {
        self.leader
    }

    /// Give vehicle `i` its measurement at `t` for a command that reaches
    /// the vehicle `lead` seconds later (0: now; see
    /// [`Formation::observe_ahead`]).
    ///
    /// # Errors
    /// As [`Formation::observe_ahead`].
    pub fn observe(
        &mut self,
        i: usize,
        t: f64,
        state: VehicleState,
        contacts: &[Observation],
        lead: f64,
    ) -> Result<()> {
        self.formation
            .borrow_mut()
            .observe_ahead(i, t, state, contacts, lead)
    }

    /// Record the period at `t` with every vehicle's measured state (see
    /// [`record_period`]); the desired positions are then
    /// [`Controller::desired`].
    pub fn record_period(
        &mut self,
        metrics: &mut MetricsAccumulator,
        t: f64,
        states: &[VehicleState],
        leader_desired: Option<[f64; 3]>,
    ) {
        record_period(
            metrics,
            &mut self.scratch,
            self.formation.borrow(),
            self.leader,
            t,
            states,
            leader_desired,
        );
    }

    /// Every vehicle's desired position of the last recorded period.
    pub fn desired(&self) -> &[Option<[f64; 3]>] {
        self.scratch.desired()
    }

    /// Exchange broadcasts and solve every agent for a command that applies
    /// at `t`, with the broadcast losses due by then; log the fault changes
    /// at `t`. A failed solve is not an error: the agent holds its last
    /// command and [`Formation::failed`] says so.
    pub fn solve(&mut self, t: f64) {
        let f = self.formation.borrow_mut();
        if let Some((v, from)) = self.link_loss {
            f.set_link(v, t < from);
        }
        for &(v, from) in &self.losses {
            if t >= from {
                f.set_link(v, false);
            }
        }
        // a failed solve is reported per vehicle; the agent holds its command
        let _ = f.step();
        for (i, seen) in self.seen.iter_mut().enumerate() {
            let now = f.faults(i);
            if now != *seen {
                self.fault_changes.push((t, i, now));
                *seen = now;
            }
        }
    }

    /// Record every agent's last solve in `metrics` (see [`record_solves`]).
    pub fn record_solves(&self, metrics: &mut MetricsAccumulator) {
        record_solves(self.formation.borrow(), metrics);
    }

    /// Vehicle `i`'s command (zeros before its first solve).
    pub fn command(&self, i: usize) -> [f64; 5] {
        self.formation.borrow().command(i).unwrap_or([0.0; 5])
    }

    /// Every change of a vehicle's reported faults so far: (time s,
    /// vehicle, the new set), in time order.
    pub fn fault_changes(&self) -> &[(f64, usize, Faults)] {
        &self.fault_changes
    }

    /// Take the fault changes logged so far.
    pub fn take_fault_changes(&mut self) -> Vec<(f64, usize, Faults)> {
        std::mem::take(&mut self.fault_changes)
    }
}

/// Build the formation of a scenario with its `[optimizer]` settings: one
/// optimizer per window length and agent, agent i seeded from `seed` and i.
///
/// # Errors
/// As [`crate::optim::build`] and [`Formation::from_scenario`].
pub fn build_formation(scenario: &Scenario, seed: u64) -> Result<Formation> {
    let cfg = scenario.optimizer.clone();
    let limits = cfg.limits();
    let mut make = |b: &crate::optim::Bounds| crate::optim::build(cfg.algorithm, b.clone(), &cfg);
    Formation::from_scenario(scenario, &mut make, limits, seed)
}
