//! The closed loop: a [`World`] (the plant, or the ideal [`IdealWorld`]) and a
//! [`Formation`] stepped together at the control period T, with the metrics
//! of [`crate::metrics`] and an optional record of every period for
//! `trajectory.csv` and the figures.
//!
//! Each period k (time t_k = k·T, computed from k so there is no drift):
//! every vehicle's measured state and sonar contacts go to its agent, the
//! formation exchanges broadcasts and solves, the commands go to the world,
//! and the world advances T in plant steps h, the danger zones being checked
//! on the ground truth after each. The scenario's `[faults]` broadcast
//! losses cut links here; every change of a vehicle's reported faults is
//! logged in [`RunOutput::fault_changes`].

use super::fault::Faults;
use super::formation::Formation;
use super::model::{Model, VehicleState};
use super::tracker::Observation;
use crate::config::{Scenario, SonarConfig, SonarDetection};
use crate::geom::dist;
use crate::metrics::{MetricsAccumulator, Summary};
use crate::{Error, Result};

/// What the closed loop needs from the world.
pub trait World {
    /// Number of vehicles.
    fn vehicle_count(&self) -> usize;
    /// Measured pose and body velocity of vehicle `i`.
    fn state(&self, i: usize) -> VehicleState;
    /// Thrusts (surge, sway, heave) N and rudder angles (horizontal,
    /// vertical) rad of vehicle `i` (zeros where not modelled).
    fn actuators(&self, i: usize) -> ([f64; 3], [f64; 2]);
    /// Vehicle `i`'s sonar contacts now, written into `out` (cleared first).
    fn contacts(&mut self, i: usize, out: &mut Vec<Observation>);
    /// Ground-truth obstacles (centre, radius), written into `out` (cleared first).
    fn obstacles(&self, out: &mut Vec<([f64; 3], f64)>);
    /// Set vehicle `i`'s body-acceleration command.
    ///
    /// # Errors
    /// When the world rejects the command.
    fn set_command(&mut self, i: usize, command: [f64; 5]) -> Result<()>;
    /// Advance by `h` seconds.
    ///
    /// # Errors
    /// When the world's integration fails.
    fn advance(&mut self, h: f64) -> Result<()>;
}

/// The plant ([`crate::plant::Ocean`]) as the closed loop's world.
#[derive(Debug)]
pub struct OceanWorld {
    /// The plant.
    pub ocean: crate::plant::Ocean,
    contacts: Vec<crate::plant::Contact>,
}

impl OceanWorld {
    /// The plant of `scenario`.
    ///
    /// # Errors
    /// As [`crate::plant::Ocean::new`].
    pub fn new(scenario: &Scenario) -> Result<Self> {
        Ok(OceanWorld {
            ocean: crate::plant::Ocean::new(scenario)?,
            contacts: Vec::with_capacity(16),
        })
    }
}

impl World for OceanWorld {
    fn vehicle_count(&self) -> usize {
        self.ocean.n_vehicles()
    }
    fn state(&self, i: usize) -> VehicleState {
        let v = self.ocean.vehicle(i);
        VehicleState {
            eta: v.eta,
            nu: v.nu,
        }
    }
    fn actuators(&self, i: usize) -> ([f64; 3], [f64; 2]) {
        let v = self.ocean.vehicle(i);
        (v.thrusts, v.rudders)
    }
    fn contacts(&mut self, i: usize, out: &mut Vec<Observation>) {
        out.clear();
        if self.ocean.sonar_contacts(i, &mut self.contacts).is_ok() {
            out.extend(self.contacts.iter().map(|c| Observation {
                position: c.position,
                radius: c.radius,
            }));
        }
    }
    fn obstacles(&self, out: &mut Vec<([f64; 3], f64)>) {
        out.clear();
        out.extend(self.ocean.obstacles().iter().map(|o| (o.center, o.radius)));
    }
    fn set_command(&mut self, i: usize, command: [f64; 5]) -> Result<()> {
        self.ocean.set_command(i, command)
    }
    fn advance(&mut self, h: f64) -> Result<()> {
        self.ocean.advance(h)
    }
}

/// An ideal world for tests: each vehicle *is* the prediction model
/// (integrated at the plant step), plus an optional constant current; the
/// obstacles move at constant velocity; the sonar is the cone of Eq. 6 (on
/// the scenario's panning head, see [`crate::plant::sonar::Sonar::pan`]).
#[derive(Debug, Clone)]
pub struct IdealWorld {
    models: Vec<Model>,
    states: Vec<VehicleState>,
    commands: Vec<[f64; 5]>,
    obstacles: Vec<([f64; 3], [f64; 3], f64)>,
    current: [f64; 3],
    sonar: SonarConfig,
    head: crate::plant::sonar::Sonar,
    time: f64,
}

impl IdealWorld {
    /// The scenario's vehicles at their start, its obstacles moving at their
    /// initial velocity, and a constant current (m/s, earth frame).
    pub fn new(scenario: &Scenario, current: [f64; 3]) -> Self {
        let mut models = Vec::new();
        let mut states = Vec::new();
        for (i, v) in scenario.vehicles.iter().enumerate() {
            let (nu_min, nu_max) = scenario.limits_of(i).velocity_bounds();
            models.push(Model {
                dt: scenario.simulation.plant_step,
                nu_min,
                nu_max,
            });
            states.push(VehicleState {
                eta: [
                    v.position[0],
                    v.position[1],
                    v.position[2],
                    v.pitch_deg.to_radians(),
                    v.yaw_deg.to_radians(),
                ],
                nu: [v.surge, 0.0, 0.0, 0.0, 0.0],
            });
        }
        IdealWorld {
            commands: vec![[0.0; 5]; models.len()],
            models,
            states,
            obstacles: scenario
                .obstacles
                .iter()
                .map(|o| (o.center, o.velocity, o.radius))
                .collect(),
            current,
            sonar: scenario.sonar.clone(),
            head: crate::plant::sonar::Sonar::new(&scenario.sonar),
            time: 0.0,
        }
    }
}

impl World for IdealWorld {
    fn vehicle_count(&self) -> usize {
        self.states.len()
    }
    fn state(&self, i: usize) -> VehicleState {
        self.states[i]
    }
    fn actuators(&self, _i: usize) -> ([f64; 3], [f64; 2]) {
        ([0.0; 3], [0.0; 2])
    }
    fn contacts(&mut self, i: usize, out: &mut Vec<Observation>) {
        out.clear();
        let mut s = self.states[i];
        s.eta[4] = self.head.look(s.eta[4], self.time);
        for (c, _, r) in &self.obstacles {
            if in_cone(&self.sonar, &s, *c, *r) {
                out.push(Observation {
                    position: *c,
                    radius: *r,
                });
            }
        }
    }
    fn obstacles(&self, out: &mut Vec<([f64; 3], f64)>) {
        out.clear();
        out.extend(self.obstacles.iter().map(|(c, _, r)| (*c, *r)));
    }
    fn set_command(&mut self, i: usize, command: [f64; 5]) -> Result<()> {
        if command.iter().any(|v| !v.is_finite()) {
            return Err(Error::input("command", "not finite"));
        }
        self.commands[i] = command;
        Ok(())
    }
    fn advance(&mut self, h: f64) -> Result<()> {
        for (i, s) in self.states.iter_mut().enumerate() {
            let m = Model {
                dt: h,
                ..self.models[i]
            };
            m.step(s, &self.commands[i]);
            for d in 0..3 {
                s.eta[d] += h * self.current[d];
            }
        }
        for (c, v, _) in &mut self.obstacles {
            for d in 0..3 {
                c[d] += h * v[d];
            }
        }
        self.time += h;
        Ok(())
    }
}

/// The forward-sonar test of Eq. 6 in the vehicle's heading frame; with
/// [`SonarDetection::AnyPart`] the apertures and the range are widened by the
/// sphere's angular radius and radius.
pub fn in_cone(sonar: &SonarConfig, s: &VehicleState, c: [f64; 3], r: f64) -> bool {
    let (sp, cp) = s.eta[4].sin_cos();
    let d = [c[0] - s.eta[0], c[1] - s.eta[1], c[2] - s.eta[2]];
    let xm = cp * d[0] + sp * d[1];
    let ym = -sp * d[0] + cp * d[1];
    let zm = d[2];
    let rng = (xm * xm + ym * ym + zm * zm).sqrt();
    let h = (xm * xm + ym * ym).sqrt();
    let (pad_r, pad_a) = match sonar.detection {
        SonarDetection::Centre => (0.0, 0.0),
        SonarDetection::AnyPart => (r, if rng > r { (r / rng).asin() } else { 1.6 }),
    };
    if rng - pad_r > sonar.range || xm <= -pad_r {
        return false;
    }
    if h < 1e-9 {
        return pad_r > 0.0;
    }
    let az = ym.abs().atan2(xm.max(0.0));
    let el = zm.abs().atan2(h);
    az <= (sonar.horizontal_aperture_deg / 2.0).to_radians() + pad_a
        && el <= (sonar.vertical_aperture_deg / 2.0).to_radians() + pad_a
}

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

/// Fly `formation` in `world` for the scenario's duration (or until the
/// leader has settled at the goal). `progress(k, n)` is called after each of
/// the n periods.
///
/// # Errors
/// [`Error::InvalidInput`] when the world and the formation disagree on the
/// number of vehicles; a world error; a non-finite state from the world.
/// Failed solves are not errors: the agent holds its last command and the
/// failure is counted.
pub fn run(
    scenario: &Scenario,
    world: &mut dyn World,
    formation: &mut Formation,
    options: &RunOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<RunOutput> {
    let n = world.vehicle_count();
    if n != formation.len() || n != scenario.vehicles.len() {
        return Err(Error::input(
            "world",
            format!(
                "{n} vehicles, the formation has {}, the scenario {}",
                formation.len(),
                scenario.vehicles.len()
            ),
        ));
    }
    let dt = scenario.simulation.control_period;
    let sub = ((dt / scenario.simulation.plant_step).round() as usize).max(1);
    let h = dt / sub as f64;
    let duration = options.duration.unwrap_or(scenario.simulation.duration);
    let steps = (duration / dt).round() as usize;
    let leader = scenario.leader_index();
    let mut metrics = MetricsAccumulator::new(
        n,
        leader,
        scenario.obstacles.len(),
        dt,
        (
            scenario.zones.obstacle_danger,
            scenario.zones.vehicle_danger,
        ),
        scenario.goal.position,
        scenario.goal.tolerance,
    );
    let mut contacts = Vec::with_capacity(16);
    let mut truth = Vec::with_capacity(scenario.obstacles.len());
    let mut positions = vec![[0.0; 3]; n];
    let mut etas = vec![[0.0; 5]; n];
    let mut nus = vec![[0.0; 5]; n];
    let mut desired = vec![None; n];
    let mut records = Vec::new();
    let mut settled = 0usize;
    let mut faults = vec![Faults::NONE; n];
    let mut fault_changes = Vec::new();
    world.obstacles(&mut truth);
    for i in 0..n {
        positions[i] = world.state(i).position();
    }
    metrics.record_safety(0.0, &positions, &truth);
    for k in 0..=steps {
        let t = k as f64 * dt;
        for i in 0..n {
            let s = world.state(i);
            if !s.is_finite() {
                return Err(Error::Numerical(format!(
                    "vehicle {i}: non-finite state at t = {t}"
                )));
            }
            etas[i] = s.eta;
            nus[i] = s.nu;
            world.contacts(i, &mut contacts);
            formation.observe(i, t, s, &contacts)?;
        }
        let ls = world.state(leader);
        for (i, d) in desired.iter_mut().enumerate() {
            *d = formation.agents()[i].desired_position(Some(&ls));
        }
        metrics.record_period(t, &etas, &nus, &desired);
        if k == steps {
            break;
        }
        if let Some((v, from)) = options.link_loss {
            formation.set_link(v, t < from);
        }
        for b in &scenario.faults.broadcast_loss {
            if t >= b.from {
                formation.set_link(b.vehicle, false);
            }
        }
        // a failed solve is counted below; the agent holds its last command
        let _ = formation.step();
        for (i, seen) in faults.iter_mut().enumerate() {
            let f = formation.faults(i);
            if f != *seen {
                fault_changes.push((t, i, f));
                *seen = f;
            }
        }
        for i in 0..n {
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
        for i in 0..n {
            let c = formation.command(i).unwrap_or([0.0; 5]);
            world.set_command(i, c)?;
        }
        if options.record {
            world.obstacles(&mut truth);
            let mut vs = Vec::with_capacity(n);
            for i in 0..n {
                let (thrust, rudder) = world.actuators(i);
                let p = [etas[i][0], etas[i][1], etas[i][2]];
                let dm = truth
                    .iter()
                    .map(|(c, r)| dist(p, *c) - r - scenario.zones.obstacle_danger)
                    .fold(f64::INFINITY, f64::min);
                let nv = (0..n)
                    .filter(|j| *j != i)
                    .map(|j| dist(p, [etas[j][0], etas[j][1], etas[j][2]]))
                    .fold(f64::INFINITY, f64::min);
                let rep = formation.report(i);
                vs.push(VehicleRecord {
                    eta: etas[i],
                    nu: nus[i],
                    desired: desired[i].unwrap_or([f64::NAN; 3]),
                    window: rep.map_or(0, |r| r.window),
                    command: formation.command(i).unwrap_or([0.0; 5]),
                    thrust,
                    rudder,
                    danger_margin: dm,
                    nearest_vehicle: nv,
                    tc: rep.map_or(0.0, |r| r.elapsed.as_secs_f64() / dt),
                });
            }
            records.push(PeriodRecord {
                t,
                vehicles: vs,
                obstacles: truth.clone(),
            });
        }
        for _ in 0..sub {
            world.advance(h)?;
            world.obstacles(&mut truth);
            for (i, p) in positions.iter_mut().enumerate() {
                *p = world.state(i).position();
            }
            metrics.record_safety(h, &positions, &truth);
        }
        progress(k + 1, steps);
        // stop once the leader has held the goal for 10 s
        if scenario.simulation.stop_at_goal {
            let lp = world.state(leader).position();
            let at_goal = dist(lp, scenario.goal.position) <= scenario.goal.tolerance;
            settled = if at_goal { settled + 1 } else { 0 };
            if settled as f64 * dt >= 10.0 {
                // record the final period and stop
                let t = (k + 1) as f64 * dt;
                for i in 0..n {
                    let s = world.state(i);
                    etas[i] = s.eta;
                    nus[i] = s.nu;
                }
                let ls = world.state(leader);
                for (i, d) in desired.iter_mut().enumerate() {
                    *d = formation.agents()[i].desired_position(Some(&ls));
                }
                metrics.record_period(t, &etas, &nus, &desired);
                progress(steps, steps);
                break;
            }
        }
    }
    world.obstacles(&mut truth);
    let goal_danger_margin = truth
        .iter()
        .map(|(c, r)| dist(scenario.goal.position, *c) - r - scenario.zones.obstacle_danger)
        .fold(f64::INFINITY, f64::min);
    Ok(RunOutput {
        summary: metrics.summary(),
        goal_danger_margin,
        records,
        fault_changes,
    })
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
