//! The plant side of the world (`docs/plant.md`): N fully actuated 5-DOF
//! REMUS 100 vehicles (paper Eq. 5 with a cited parameter set, Eq. 7
//! kinematics), their actuators and inner loops, the ocean current unknown to
//! the controller, moving spherical obstacles (Table 4) and each vehicle's
//! forward sonar (Eq. 6), integrated together by [`Ocean`].
//!
//! * [`kinematics`] — η̇ = J(η)ν in the z-up frame (shared with the controller);
//! * [`model`] — M ν̇ + C ν + D ν + g = τ, the REMUS 100 coefficients;
//! * [`actuators`] — thrusters and rudders, saturation, lags, allocation;
//! * [`inner_loop`](mod@inner_loop) — acceleration command → actuator commands (nominal model);
//! * [`current`], [`obstacles`], [`sonar`] — the environment.
//!
//! ## Integration
//! A fixed internal step h = `simulation.plant_step` (RK4, default 0.05 s) on
//! the grid t₀ + n·h; the time is computed from n, never accumulated.
//! [`Ocean::advance`] takes any interval: it completes the current grid cell,
//! takes whole steps, and ends with a partial step when the interval is not a
//! multiple of h. Communication points within 10⁻⁹·h of a grid node are
//! snapped onto it, so `advance(0.1)` five times is bitwise the same as
//! `advance(0.5)`, and an interval shorter than that at a node (e.g. a final
//! 1e-16 s step) changes nothing. The current and the obstacles are sampled on
//! the grid only (interpolated in between), so their paths do not depend on
//! the communication intervals; the actuator commands are held over each
//! integration step (zero-order hold of the inner loop) and the actuator lags
//! are solved exactly over it.
//!
//! Frames, parameters, limits, the inner loop's disturbance observer and the
//! CSV output are documented in `docs/plant.md`.
//!
//! All randomness comes from `scenario.seed`, one independent stream per
//! stochastic element (the current; each obstacle by its index), so adding an
//! obstacle does not change the current's path.
//!
//! ## Injected faults
//! The scenario's `[faults]` section (none by default, which leaves every
//! result bit-identical): a sonar dropout probability (each contact of each
//! scan is missed independently, decided by a hash of the seed, the
//! vehicle, the obstacle and the grid time, so the same scan always answers
//! the same) and stuck actuators (from a time on, the actuator's command is
//! replaced by the fixed value, clamped to its range; its lag still applies).
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698, Eqs. 5–7, Tables 3–5.
//! * T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion
//!   Control*, 2nd ed., Wiley 2021; Python Vehicle Simulator `remus100.py`.

// Index loops over fixed-size state vectors read like the equations.
#![allow(clippy::needless_range_loop)]

pub mod actuators;
pub mod current;
pub mod inner_loop;
pub mod kinematics;
pub mod model;
pub mod obstacles;
pub mod sonar;

pub use actuators::{ActuatorSet, N_ACT};
pub use current::Current;
pub use inner_loop::inner_loop;
pub use kinematics::eta_dot;
pub use model::Remus;
pub use obstacles::{Obstacle, ObstacleState};
pub use sonar::{Contact, Sonar};

use crate::config::Scenario;
use crate::rng::{rng_from_seed, splitmix64, GOLDEN_GAMMA};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// What one vehicle reports (ground truth of the plant).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleState {
    /// Pose (x, y, z, θ, ψ): m and rad, earth frame, z up (depth negative),
    /// θ positive nose up, ψ from +x toward +y (not wrapped).
    pub eta: [f64; 5],
    /// Body velocity over ground (u, v, w, q, r): m/s and rad/s; v toward
    /// port (left), w toward the top, q nose-up rate, r yaw rate.
    pub nu: [f64; 5],
    /// Thrusts (surge, sway, heave), N (paper Fig. 21).
    pub thrusts: [f64; 3],
    /// Rudder angles (horizontal/pitch, vertical/yaw), rad (paper Fig. 22).
    pub rudders: [f64; 2],
    /// Every actuator's state, indexed by the `actuators::ACT_*` constants.
    pub actuators: [f64; N_ACT],
    /// The inner loop's disturbance estimate d̂ (X, Y, Z, M, N), N and N·m
    /// (zeros when the observer is off).
    pub disturbance: [f64; 5],
    /// Internal state z of the disturbance observer (d̂ = z + Mν/T_d).
    pub observer: [f64; 5],
}

/// What drives one vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Command {
    /// Body-acceleration command (u̇, v̇, ẇ, q̇, ṙ), m/s² and rad/s², through
    /// the inner loop (the controller's output).
    Acceleration([f64; 5]),
    /// Direct actuator commands (bypassing the inner loop; saturated).
    Actuators([f64; N_ACT]),
}

/// The whole world: vehicles, current, obstacles, sonar, and the clock.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Ocean {
    t0: f64,
    h: f64,
    /// Completed grid steps.
    n: u64,
    /// Offset beyond node n, in [0, h).
    frac: f64,
    model: Remus,
    actuators: ActuatorSet,
    sonar: Sonar,
    names: Vec<String>,
    states: Vec<VehicleState>,
    commands: Vec<Command>,
    current: Current,
    obstacles: Vec<Obstacle>,
    obstacle_states: Vec<ObstacleState>,
    /// Disturbance-observer time constant, s (0 = off).
    dob: f64,
    failed: Option<String>,
    /// Injected faults of the scenario's `[faults]` section (none by default).
    #[serde(default)]
    faults: PlantFaults,
}

/// The plant's share of the `[faults]` section, resolved to indices and SI
/// units.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
struct PlantFaults {
    /// Probability that a contact of a scan is missed.
    sonar_dropout: f64,
    /// Seed of the dropout draws.
    dropout_seed: u64,
    /// (vehicle, actuator index, from time s, value in N or rad).
    stuck: Vec<(usize, usize, f64, f64)>,
}

/// Stream index of the sonar dropout draws in [`stream_seed`].
pub const STREAM_SONAR_DROPOUT: u64 = 2;

/// Stream index of the current in [`stream_seed`].
pub const STREAM_CURRENT: u64 = 1;
/// Stream index of obstacle `i` is `STREAM_OBSTACLE_BASE + i`.
pub const STREAM_OBSTACLE_BASE: u64 = 1 << 32;

/// The seed of an independent random stream derived from the master seed
/// (SplitMix64 mixing of seed and stream index; defined in [`crate::rng`]).
pub use crate::rng::stream_seed;

const SNAP: f64 = 1e-9;

impl Ocean {
    /// The world of a scenario at t = 0: vehicles at their initial poses
    /// (surge as configured, other velocities zero) with the actuators at the
    /// inner loop's calm-water trim for zero acceleration.
    ///
    /// # Errors
    /// [`Error::Config`] when the scenario does not validate, or when the
    /// disturbance observer is faster than the plant step.
    pub fn new(scenario: &Scenario) -> Result<Ocean> {
        scenario.validate()?;
        let h = scenario.simulation.plant_step;
        let model = Remus::new();
        let actuators = ActuatorSet::new(&scenario.plant);
        let dob = scenario.plant.disturbance_observer_time_constant;
        if dob > 0.0 && dob < h {
            return Err(Error::config(
                "plant.disturbance_observer_time_constant",
                format!(
                    "{dob} s is shorter than the plant step {h} s (use 0 to switch the observer off)"
                ),
            ));
        }
        let mut states = Vec::with_capacity(scenario.vehicles.len());
        for v in &scenario.vehicles {
            let eta = [
                v.position[0],
                v.position[1],
                v.position[2],
                v.pitch_deg.to_radians(),
                v.yaw_deg.to_radians(),
            ];
            let nu = [v.surge, 0.0, 0.0, 0.0, 0.0];
            let mut act = [0.0; N_ACT];
            // the fins settle over two passes of the allocation
            for _ in 0..2 {
                act = inner_loop(&model, &actuators, &nu, eta[3], &act, &[0.0; 5], &[0.0; 5]);
            }
            // the observer starts from d̂ = 0
            let mut observer = [0.0; 5];
            if dob > 0.0 {
                let mnu = model.mass_times(&nu);
                for k in 0..5 {
                    observer[k] = -mnu[k] / dob;
                }
            }
            states.push(VehicleState {
                eta,
                nu,
                thrusts: ActuatorSet::thrusts(&act),
                rudders: ActuatorSet::rudders(&act),
                actuators: act,
                disturbance: [0.0; 5],
                observer,
            });
        }
        let seed = scenario.seed;
        let current = Current::new(
            &scenario.current,
            h,
            rng_from_seed(stream_seed(seed, STREAM_CURRENT)),
        );
        let obstacles: Vec<Obstacle> = scenario
            .obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| {
                Obstacle::new(
                    o,
                    h,
                    rng_from_seed(stream_seed(seed, STREAM_OBSTACLE_BASE + i as u64)),
                )
                .keeping_clear_of(scenario.goal.position, scenario.goal.obstacle_clearance)
            })
            .collect();
        let obstacle_states = obstacles.iter().map(|o| o.state().clone()).collect();
        Ok(Ocean {
            t0: 0.0,
            h,
            n: 0,
            frac: 0.0,
            model,
            actuators,
            sonar: Sonar::new(&scenario.sonar),
            names: scenario.vehicles.iter().map(|v| v.name.clone()).collect(),
            commands: vec![Command::Acceleration([0.0; 5]); states.len()],
            states,
            current,
            obstacles,
            obstacle_states,
            dob,
            failed: None,
            faults: PlantFaults {
                sonar_dropout: scenario.faults.sonar_dropout,
                dropout_seed: stream_seed(seed, STREAM_SONAR_DROPOUT),
                stuck: scenario
                    .faults
                    .stuck_actuator
                    .iter()
                    .map(|f| {
                        let v = if f.actuator.is_rudder() {
                            f.value.to_radians()
                        } else {
                            f.value
                        };
                        (f.vehicle, f.actuator.index(), f.from, v)
                    })
                    .collect(),
            },
        })
    }

    /// The same world starting at time `t0` instead of 0 (e.g. an FMU's start
    /// time); the grid becomes t₀ + n·h.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] for a non-finite `t0`;
    /// [`Error::InvalidState`] once the world has been advanced.
    pub fn with_start_time(mut self, t0: f64) -> Result<Ocean> {
        if !t0.is_finite() {
            return Err(Error::input("start time", format!("{t0} is not finite")));
        }
        if self.n != 0 || self.frac != 0.0 {
            return Err(Error::InvalidState(
                "the start time can only be set before the first advance".into(),
            ));
        }
        self.t0 = t0;
        Ok(self)
    }

    /// Simulation time, s: t₀ + n·h + (offset within the current step).
    pub fn time(&self) -> f64 {
        self.t0 + self.n as f64 * self.h + self.frac
    }

    /// The internal integration step h, s.
    pub fn step(&self) -> f64 {
        self.h
    }

    /// Number of vehicles.
    pub fn n_vehicles(&self) -> usize {
        self.states.len()
    }

    /// The vehicles' names, in scenario order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Vehicle `i`'s state.
    ///
    /// # Panics
    /// If `i >= n_vehicles()` (use [`Ocean::get_vehicle`] for a checked look-up).
    pub fn vehicle(&self, i: usize) -> &VehicleState {
        &self.states[i]
    }

    /// Vehicle `i`'s state, `None` when there is no such vehicle.
    pub fn get_vehicle(&self, i: usize) -> Option<&VehicleState> {
        self.states.get(i)
    }

    /// All vehicles' states.
    pub fn vehicles(&self) -> &[VehicleState] {
        &self.states
    }

    /// The command vehicle `i` currently holds, `None` for a bad index.
    pub fn command(&self, i: usize) -> Option<&Command> {
        self.commands.get(i)
    }

    /// The rigid-body model (also the inner loop's nominal model).
    pub fn model(&self) -> &Remus {
        &self.model
    }

    /// The actuator set (limits, lags, geometry).
    pub fn actuator_set(&self) -> &ActuatorSet {
        &self.actuators
    }

    /// The sonar shared by all vehicles.
    pub fn sonar(&self) -> &Sonar {
        &self.sonar
    }

    fn check_index(&self, i: usize) -> Result<()> {
        if i < self.states.len() {
            Ok(())
        } else {
            Err(Error::input(
                "vehicle index",
                format!("{i} but there are {} vehicles", self.states.len()),
            ))
        }
    }

    /// Hold the body-acceleration command (u̇, v̇, ẇ, q̇, ṙ) (m/s², rad/s²)
    /// for vehicle `i` until the next call.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] for a bad index or a non-finite component.
    pub fn set_command(&mut self, i: usize, accel: [f64; 5]) -> Result<()> {
        self.check_index(i)?;
        if let Some(k) = accel.iter().position(|a| !a.is_finite()) {
            return Err(Error::input(
                format!("acceleration command of vehicle {i}"),
                format!("component {k} is {}", accel[k]),
            ));
        }
        self.commands[i] = Command::Acceleration(accel);
        Ok(())
    }

    /// Drive vehicle `i`'s actuators directly (N and rad, indexed by the
    /// `actuators::ACT_*` constants; saturated), bypassing the inner loop.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] for a bad index or a non-finite component.
    pub fn set_actuator_command(&mut self, i: usize, cmd: [f64; N_ACT]) -> Result<()> {
        self.check_index(i)?;
        if let Some(k) = cmd.iter().position(|a| !a.is_finite()) {
            return Err(Error::input(
                format!("actuator command of vehicle {i}"),
                format!("component {k} is {}", cmd[k]),
            ));
        }
        self.commands[i] = Command::Actuators(cmd);
        Ok(())
    }

    /// The current (earth frame, m/s) now.
    pub fn current(&self) -> [f64; 3] {
        self.current.velocity_and_rate(self.frac).0
    }

    /// The current's speed (m/s) and direction (rad, from +x toward +y) now.
    pub fn current_speed_direction(&self) -> (f64, f64) {
        self.current.speed_direction(self.frac)
    }

    /// Ground truth of the obstacles now (for metrics; a controller must use
    /// [`Ocean::sonar_contacts`]).
    pub fn obstacles(&self) -> &[ObstacleState] {
        &self.obstacle_states
    }

    /// The obstacles vehicle `i`'s sonar sees now, written into `out`
    /// (cleared first; no allocation when it has the capacity), in scenario
    /// order, less the contacts the configured dropout misses.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] for a bad index.
    pub fn sonar_contacts(&self, i: usize, out: &mut Vec<Contact>) -> Result<()> {
        self.check_index(i)?;
        out.clear();
        let eta = &self.states[i].eta;
        let p = [eta[0], eta[1], eta[2]];
        let dropout = self.faults.sonar_dropout;
        let t = self.time();
        for (k, o) in self.obstacle_states.iter().enumerate() {
            if let Some(c) = self.sonar.detect(p, eta[4], t, o.center, o.radius) {
                if dropout > 0.0 && self.dropped(i, k, dropout) {
                    continue;
                }
                out.push(c);
            }
        }
        Ok(())
    }

    /// Whether the scan of vehicle `i` at the current time misses obstacle
    /// `k` (a hash of the seed, the vehicle, the obstacle and the time step,
    /// so the same scan always gives the same answer).
    fn dropped(&self, i: usize, k: usize, p: f64) -> bool {
        let scan = self.n.wrapping_mul(GOLDEN_GAMMA) ^ self.frac.to_bits();
        let z =
            splitmix64(self.faults.dropout_seed ^ splitmix64(scan ^ ((i as u64) << 32 | k as u64)));
        // 53 random bits → [0, 1)
        ((z >> 11) as f64) * (1.0 / (1u64 << 53) as f64) < p
    }

    /// The true body acceleration ν̇ of vehicle `i` now (with the current
    /// and the actuators' present state).
    ///
    /// # Errors
    /// [`Error::InvalidInput`] for a bad index.
    pub fn acceleration(&self, i: usize) -> Result<[f64; 5]> {
        self.check_index(i)?;
        let s = &self.states[i];
        let x = pack(s);
        let d = self.derivative(&x, &s.actuators, self.frac);
        Ok([d[5], d[6], d[7], d[8], d[9]])
    }

    /// Advance the world by `dt` ≥ 0 seconds (any interval; see the module
    /// docs for sub-stepping and snapping).
    ///
    /// # Errors
    /// [`Error::InvalidInput`] for a negative or non-finite `dt` (or one of
    /// more than 10¹² steps);
    /// [`Error::Numerical`] if a vehicle's state becomes non-finite (e.g.
    /// pitched to ±90°), after which every further call returns
    /// [`Error::InvalidState`].
    pub fn advance(&mut self, dt: f64) -> Result<()> {
        if let Some(m) = &self.failed {
            return Err(Error::InvalidState(format!(
                "the plant failed earlier: {m}"
            )));
        }
        if !dt.is_finite() || dt < 0.0 {
            return Err(Error::input(
                "interval",
                format!("{dt} s: must be finite and >= 0"),
            ));
        }
        let h = self.h;
        if dt / h > 1e12 {
            return Err(Error::input(
                "interval",
                format!("{dt} s is more than 10^12 plant steps"),
            ));
        }
        let total = self.frac + dt;
        let mut k = (total / h + SNAP).floor();
        let mut rem = total - k * h;
        if rem < SNAP * h {
            rem = 0.0;
        }
        if rem >= h * (1.0 - SNAP) {
            k += 1.0;
            rem = 0.0;
        }
        let k = k as u64;
        if k == 0 {
            if rem > self.frac {
                self.sub_step(self.frac, rem)?;
                self.frac = rem;
            }
        } else {
            self.sub_step(self.frac, h)?;
            self.next_node();
            for _ in 1..k {
                self.sub_step(0.0, h)?;
                self.next_node();
            }
            if rem > 0.0 {
                self.sub_step(0.0, rem)?;
            }
            self.frac = rem;
        }
        for o in &mut self.obstacles {
            o.set_offset(self.frac);
        }
        for (s, o) in self.obstacle_states.iter_mut().zip(&self.obstacles) {
            *s = o.state().clone();
        }
        Ok(())
    }

    fn next_node(&mut self) {
        self.n += 1;
        self.frac = 0.0;
        self.current.next_node();
        for o in &mut self.obstacles {
            o.next_node();
        }
    }

    fn actuator_command(&self, i: usize, t: f64) -> [f64; N_ACT] {
        let cmd = self.healthy_actuator_command(i);
        if self.faults.stuck.is_empty() {
            return cmd;
        }
        let mut cmd = cmd;
        let mut stuck = false;
        for &(v, a, from, value) in &self.faults.stuck {
            if v == i && t >= from {
                cmd[a] = value;
                stuck = true;
            }
        }
        if stuck {
            self.actuators.saturate(&cmd)
        } else {
            cmd
        }
    }

    fn healthy_actuator_command(&self, i: usize) -> [f64; N_ACT] {
        let s = &self.states[i];
        match &self.commands[i] {
            Command::Acceleration(a) => inner_loop(
                &self.model,
                &self.actuators,
                &s.nu,
                s.eta[3],
                &s.actuators,
                a,
                &s.disturbance,
            ),
            Command::Actuators(c) => self.actuators.saturate(c),
        }
    }

    /// One RK4 step of every vehicle from offset `ta` to `tb` within the
    /// current grid cell.
    fn sub_step(&mut self, ta: f64, tb: f64) -> Result<()> {
        let dt = tb - ta;
        if dt <= 0.0 {
            return Ok(());
        }
        let t = self.t0 + self.n as f64 * self.h + ta;
        for i in 0..self.states.len() {
            let cmd = self.actuator_command(i, t);
            // the lags are integrated exactly (constant command over the step)
            let a0 = self.states[i].actuators;
            let set = &self.actuators;
            let a_mid = set.lag_response(&a0, &cmd, 0.5 * dt);
            let a_end = set.lag_response(&a0, &cmd, dt);
            let a_start = set.lag_response(&a0, &cmd, 0.0);
            let x0 = pack(&self.states[i]);
            let k1 = self.derivative(&x0, &a_start, ta);
            let k2 = self.derivative(&axpy(&x0, 0.5 * dt, &k1), &a_mid, ta + 0.5 * dt);
            let k3 = self.derivative(&axpy(&x0, 0.5 * dt, &k2), &a_mid, ta + 0.5 * dt);
            let k4 = self.derivative(&axpy(&x0, dt, &k3), &a_end, tb);
            let mut x = x0;
            for j in 0..NX {
                x[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
            x[10..10 + N_ACT].copy_from_slice(&a_end);
            if x.iter().any(|v| !v.is_finite()) {
                let m = format!(
                    "vehicle {} (`{}`) has a non-finite state at t = {}",
                    i,
                    self.names[i],
                    self.time()
                );
                self.failed = Some(m.clone());
                return Err(Error::Numerical(m));
            }
            unpack(&x, &mut self.states[i], &self.model, self.dob);
        }
        Ok(())
    }

    /// d/dt of the packed state (η, ν, ·, observer) at offset `tau` in the
    /// cell with the actuators at `act` (their slots get 0: the lags are
    /// integrated exactly outside).
    fn derivative(&self, x: &[f64; NX], act: &[f64; N_ACT], tau: f64) -> [f64; NX] {
        let eta = [x[0], x[1], x[2], x[3], x[4]];
        let nu = [x[5], x[6], x[7], x[8], x[9]];
        let act = *act;
        let (theta, psi) = (eta[3], eta[4]);
        let (vc, vc_dot) = self.current.velocity_and_rate(tau);
        // current in body axes and its rate
        let (st, ct) = theta.sin_cos();
        let (sp, cp) = psi.sin_cos();
        let a = cp * vc[0] + sp * vc[1];
        let b = -sp * vc[0] + cp * vc[1];
        let psi_dot = nu[4] / ct;
        let a_dot = psi_dot * b + cp * vc_dot[0] + sp * vc_dot[1];
        let b_dot = -psi_dot * a - sp * vc_dot[0] + cp * vc_dot[1];
        let q = nu[3];
        let nu_c = [ct * a, b, -st * a];
        let nu_c_dot = [-st * q * a + ct * a_dot, b_dot, -ct * q * a - st * a_dot];
        let nu_r = [
            nu[0] - nu_c[0],
            nu[1] - nu_c[1],
            nu[2] - nu_c[2],
            nu[3],
            nu[4],
        ];
        let tau_act = self.actuators.forces(&act, nu_r[0]);
        let acc = self
            .model
            .acceleration(&nu, &nu_r, theta, &tau_act, &nu_c_dot);
        let ed = eta_dot(&eta, &nu);
        let mut d = [0.0; NX];
        d[..5].copy_from_slice(&ed);
        d[5..10].copy_from_slice(&acc);
        if self.dob > 0.0 {
            // ż = −(z + Mν/T)/T − (τ̂ − P_nom(ν))/T  (see inner_loop)
            let t = self.dob;
            let tau_hat = self.actuators.forces(&act, nu[0]);
            let p_nom = self.model.passive_forces(&nu, &nu, theta);
            let mnu = self.model.mass_times(&nu);
            for k in 0..5 {
                let z = x[10 + N_ACT + k];
                d[10 + N_ACT + k] = -(z + mnu[k] / t) / t - (tau_hat[k] - p_nom[k]) / t;
            }
        }
        d
    }
}

const NX: usize = 15 + N_ACT;

fn pack(s: &VehicleState) -> [f64; NX] {
    let mut x = [0.0; NX];
    x[..5].copy_from_slice(&s.eta);
    x[5..10].copy_from_slice(&s.nu);
    x[10..10 + N_ACT].copy_from_slice(&s.actuators);
    x[10 + N_ACT..].copy_from_slice(&s.observer);
    x
}

fn unpack(x: &[f64; NX], s: &mut VehicleState, model: &Remus, dob: f64) {
    s.eta.copy_from_slice(&x[..5]);
    s.nu.copy_from_slice(&x[5..10]);
    s.actuators.copy_from_slice(&x[10..10 + N_ACT]);
    s.observer.copy_from_slice(&x[10 + N_ACT..]);
    s.thrusts = ActuatorSet::thrusts(&s.actuators);
    s.rudders = ActuatorSet::rudders(&s.actuators);
    if dob > 0.0 {
        let mnu = model.mass_times(&s.nu);
        for k in 0..5 {
            s.disturbance[k] = s.observer[k] + mnu[k] / dob;
        }
    }
}

fn axpy(x: &[f64; NX], a: f64, y: &[f64; NX]) -> [f64; NX] {
    let mut out = *x;
    for j in 0..NX {
        out[j] += a * y[j];
    }
    out
}
