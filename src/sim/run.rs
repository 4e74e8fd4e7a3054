//! A whole closed-loop run in one process: a [`World`] and a formation
//! stepped together at the control period T ([`Run`], [`run`],
//! [`simulate`]), with the metrics of [`crate::metrics`] and an optional
//! record of every period for `trajectory.csv` and the figures.
//!
//! Each period k (time t_k = k·T, computed from k so there is no drift):
//! every vehicle's measured state and sonar contacts go to its agent, the
//! period is recorded, the formation exchanges broadcasts and solves, the
//! commands go to the world, and the world advances T in plant steps h, the
//! danger zones being checked on the ground truth after each
//! ([`super::period`]). The scenario's `[faults]` broadcast losses cut links
//! here; every change of a vehicle's reported faults is logged in
//! [`RunOutput::fault_changes`].

use super::period::{at_goal, substeps, Controller, GoalHold, SafetyProbe};
use super::world::{AnyWorld, World, WorldKind};
use crate::config::Scenario;
use crate::control::fault::Faults;
use crate::control::model::VehicleState;
use crate::control::Formation;
use crate::geom::dist;
use crate::metrics::{MetricsAccumulator, Summary};
use crate::{Error, Result};
use std::borrow::BorrowMut;

/// One vehicle in one recorded period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleRecord {
    /// Pose η.
    pub eta: [f64; 5],
    /// Body velocity ν.
    pub nu: [f64; 5],
    /// Desired position (NaN when undefined).
    pub desired: [f64; 3],
    /// Window P of this period's solve.
    pub window: usize,
    /// Command applied over this period.
    pub command: [f64; 5],
    /// Thrusts, N.
    pub thrust: [f64; 3],
    /// Rudder angles, rad.
    pub rudder: [f64; 2],
    /// Distance to the nearest obstacle danger-zone boundary (ground truth), m.
    pub danger_margin: f64,
    /// Distance to the nearest other vehicle, m.
    pub nearest_vehicle: f64,
    /// Tc of this period's solve.
    pub tc: f64,
}

/// One recorded period.
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodRecord {
    /// Time, s.
    pub t: f64,
    /// Every vehicle.
    pub vehicles: Vec<VehicleRecord>,
    /// Ground-truth obstacles (centre, radius).
    pub obstacles: Vec<([f64; 3], f64)>,
}

/// Options of a run.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Keep a record of every period.
    pub record: bool,
    /// Cut the transmissions of (vehicle, from time s) for the rest of the run.
    pub link_loss: Option<(usize, f64)>,
    /// Override the scenario's duration, s.
    pub duration: Option<f64>,
}

/// The result of a run.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// The metrics.
    pub summary: Summary,
    /// The goal's distance to the nearest obstacle danger-zone boundary at
    /// the end of the run, m (negative: the goal lies inside a danger zone,
    /// so it cannot be reached without entering it; +∞ without obstacles).
    pub goal_danger_margin: f64,
    /// Every period (empty unless `record`).
    pub records: Vec<PeriodRecord>,
    /// Every change of a vehicle's reported faults: (time s, vehicle, the
    /// new set), in time order (empty when no fault was ever reported).
    pub fault_changes: Vec<(f64, usize, Faults)>,
}

/// What a period of [`Run::period`] leaves to do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Progress {
    /// More periods follow.
    Continue,
    /// The run is over (its last period recorded, or the leader held the
    /// goal): call [`Run::finish`].
    Done,
}

/// A closed-loop run of a world and a formation, period by period.
///
/// ```
/// use auv_formation::config::Scenario;
/// use auv_formation::sim::{Controller, OceanWorld, Progress, Run, RunOptions};
/// let mut s = Scenario::default();
/// s.simulation.duration = 2.0; // four periods
/// let mut world = OceanWorld::new(&s).unwrap();
/// let mut control = Controller::new(&s, s.seed).unwrap();
/// let mut run = Run::new(&s, &mut world, &mut control, &RunOptions::default()).unwrap();
/// while run.period().unwrap() == Progress::Continue {}
/// let out = run.finish();
/// assert_eq!(out.summary.steps, 5); // t = 0, 0.5, …, 2
/// assert_eq!(out.summary.danger_entries, 0);
/// ```
pub struct Run<'a, F: BorrowMut<Formation> = Formation> {
    scenario: &'a Scenario,
    world: &'a mut dyn World,
    control: &'a mut Controller<F>,
    record: bool,
    dt: f64,
    sub: usize,
    h: f64,
    steps: usize,
    k: usize,
    done: bool,
    metrics: MetricsAccumulator,
    probe: SafetyProbe,
    hold: GoalHold,
    states: Vec<VehicleState>,
    contacts: Vec<crate::control::tracker::Observation>,
    truth: Vec<([f64; 3], f64)>,
    records: Vec<PeriodRecord>,
}

impl<'a, F: BorrowMut<Formation>> Run<'a, F> {
    /// Start a run: check the sizes and record the initial safety state.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when the world, the formation and the
    /// scenario disagree on the number of vehicles, or the control period
    /// needs too many plant steps.
    pub fn new(
        scenario: &'a Scenario,
        world: &'a mut dyn World,
        control: &'a mut Controller<F>,
        options: &RunOptions,
    ) -> Result<Self> {
        let n = world.vehicle_count();
        let nf = control.formation().len();
        if n != nf || n != scenario.vehicles.len() {
            return Err(Error::input(
                "world",
                format!(
                    "{n} vehicles, the formation has {nf}, the scenario {}",
                    scenario.vehicles.len()
                ),
            ));
        }
        control.set_link_loss(options.link_loss);
        let dt = scenario.simulation.control_period;
        let (sub, h) = substeps(dt, scenario.simulation.plant_step)?;
        let duration = options.duration.unwrap_or(scenario.simulation.duration);
        let mut metrics = MetricsAccumulator::for_scenario(scenario);
        let mut probe = SafetyProbe::default();
        probe.record_world(&mut metrics, 0.0, world);
        Ok(Run {
            scenario,
            world,
            control,
            record: options.record,
            dt,
            sub,
            h,
            steps: (duration / dt).round() as usize,
            k: 0,
            done: false,
            metrics,
            probe,
            hold: GoalHold::default(),
            states: Vec::with_capacity(n),
            contacts: Vec::with_capacity(16),
            truth: Vec::with_capacity(scenario.obstacles.len()),
            records: Vec::new(),
        })
    }

    /// The number of periods of the run (it may end earlier at the goal).
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Periods completed so far.
    pub fn completed(&self) -> usize {
        self.k
    }

    /// The metrics so far.
    pub fn metrics(&self) -> &MetricsAccumulator {
        &self.metrics
    }

    fn measure(&mut self) -> Result<()> {
        self.states.clear();
        for i in 0..self.world.vehicle_count() {
            let s = self.world.state(i);
            if !s.is_finite() {
                return Err(Error::Numerical(format!(
                    "vehicle {i}: non-finite state at t = {}",
                    self.k as f64 * self.dt
                )));
            }
            self.states.push(s);
        }
        Ok(())
    }

    /// Fly one period: observe, record, solve, command, advance T. Returns
    /// [`Progress::Done`] after the last period (recorded, not solved) or
    /// once the leader has held the goal for [`super::GOAL_HOLD`] seconds
    /// (the period after it recorded without observing).
    ///
    /// # Errors
    /// A rejected observation, a world error, a non-finite state from the
    /// world. Failed solves are not errors: the agent holds its last
    /// command and the failure is counted.
    pub fn period(&mut self) -> Result<Progress> {
        if self.done {
            return Ok(Progress::Done);
        }
        let k = self.k;
        let t = k as f64 * self.dt;
        self.measure()?;
        for i in 0..self.states.len() {
            self.world.contacts(i, &mut self.contacts);
            self.control
                .observe(i, t, self.states[i], &self.contacts, 0.0)?;
        }
        self.control
            .record_period(&mut self.metrics, t, &self.states, None);
        if k == self.steps {
            self.done = true;
            return Ok(Progress::Done);
        }
        self.control.solve(t);
        self.control.record_solves(&mut self.metrics);
        let n = self.states.len();
        for i in 0..n {
            self.world.set_command(i, self.control.command(i))?;
        }
        if self.record {
            self.record_period(t);
        }
        for _ in 0..self.sub {
            self.world.advance(self.h)?;
            self.probe
                .record_world(&mut self.metrics, self.h, &*self.world);
        }
        self.k = k + 1;
        if self.scenario.simulation.stop_at_goal {
            let lp = self.world.state(self.control.leader()).position();
            self.hold.update(at_goal(self.scenario, lp), self.dt);
            if self.hold.complete() {
                // record the final period (no observation) and stop
                self.measure()?;
                let t = self.k as f64 * self.dt;
                self.control
                    .record_period(&mut self.metrics, t, &self.states, None);
                self.done = true;
                return Ok(Progress::Done);
            }
        }
        Ok(Progress::Continue)
    }

    fn record_period(&mut self, t: f64) {
        let zone = self.scenario.zones.obstacle_danger;
        self.world.obstacles(&mut self.truth);
        let n = self.states.len();
        let mut vs = Vec::with_capacity(n);
        let f = self.control.formation();
        for i in 0..n {
            let (thrust, rudder) = self.world.actuators(i);
            let p = self.states[i].position();
            let dm = self
                .truth
                .iter()
                .map(|(c, r)| dist(p, *c) - r - zone)
                .fold(f64::INFINITY, f64::min);
            let nv = (0..n)
                .filter(|j| *j != i)
                .map(|j| dist(p, self.states[j].position()))
                .fold(f64::INFINITY, f64::min);
            let rep = f.report(i);
            vs.push(VehicleRecord {
                eta: self.states[i].eta,
                nu: self.states[i].nu,
                desired: self.control.desired()[i].unwrap_or([f64::NAN; 3]),
                window: rep.map_or(0, |r| r.window),
                command: f.command(i).unwrap_or([0.0; 5]),
                thrust,
                rudder,
                danger_margin: dm,
                nearest_vehicle: nv,
                tc: rep.map_or(0.0, |r| r.elapsed.as_secs_f64() / self.dt),
            });
        }
        self.records.push(PeriodRecord {
            t,
            vehicles: vs,
            obstacles: self.truth.clone(),
        });
    }

    /// The result of the run so far.
    pub fn finish(mut self) -> RunOutput {
        self.world.obstacles(&mut self.truth);
        let goal = self.scenario.goal.position;
        let zone = self.scenario.zones.obstacle_danger;
        let goal_danger_margin = self
            .truth
            .iter()
            .map(|(c, r)| dist(goal, *c) - r - zone)
            .fold(f64::INFINITY, f64::min);
        RunOutput {
            summary: self.metrics.summary(),
            goal_danger_margin,
            records: self.records,
            fault_changes: self.control.take_fault_changes(),
        }
    }
}

/// Fly `formation` in `world` for the scenario's duration (or until the
/// leader has settled at the goal). `progress(k, n)` is called after each of
/// the n periods.
///
/// # Errors
/// As [`Run::new`] and [`Run::period`].
pub fn run(
    scenario: &Scenario,
    world: &mut dyn World,
    formation: &mut Formation,
    options: &RunOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<RunOutput> {
    let mut control = Controller::with_formation(scenario, formation)?;
    run_controller(scenario, world, &mut control, options, progress)
}

/// As [`run`], with the controller half given.
///
/// # Errors
/// As [`Run::new`] and [`Run::period`].
pub fn run_controller<F: BorrowMut<Formation>>(
    scenario: &Scenario,
    world: &mut dyn World,
    control: &mut Controller<F>,
    options: &RunOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<RunOutput> {
    let mut r = Run::new(scenario, world, control, options)?;
    let steps = r.steps();
    loop {
        let p = r.period()?;
        if p == Progress::Done {
            if r.completed() < steps {
                progress(steps, steps);
            }
            break;
        }
        progress(r.completed(), steps);
    }
    Ok(r.finish())
}

/// Run the closed loop of `scenario` (its formation seeded by its `seed`)
/// in a world of `kind`; `progress(k, n)` after each of the n periods.
///
/// # Errors
/// As [`Controller::new`], [`AnyWorld::new`] and [`run`].
pub fn simulate(
    scenario: &Scenario,
    kind: WorldKind,
    record: bool,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<RunOutput> {
    let mut control = Controller::new(scenario, scenario.seed)?;
    let mut world = AnyWorld::new(kind, scenario)?;
    let options = RunOptions {
        record,
        ..RunOptions::default()
    };
    run_controller(scenario, &mut world, &mut control, &options, progress)
}
