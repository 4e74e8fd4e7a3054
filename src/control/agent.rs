//! One vehicle's distributed MPC (paper Section 3, Fig. 3): the unit a
//! vehicle's computer would run.
//!
//! Each control period the owner calls, in this order,
//!
//! 1. [`Agent::observe`] with the measured state and this period's sonar
//!    contacts — updates the feedback compensation (Eqs. 10–12) and the
//!    obstacle tracks;
//! 2. [`Agent::broadcast`] — what the vehicle sends to the formation: its
//!    measured pose and velocity and the trajectory it planned last period,
//!    re-anchored at the measured pose;
//! 3. [`Agent::solve`] with every broadcast of this period (its own is
//!    ignored) — chooses the window (Eq. 30 or fixed), builds the cost
//!    (Eqs. 13–18), warm-starts the optimizer with the previous plan shifted
//!    by one period, solves (rolling optimization), and keeps the first
//!    element as the command ([`Agent::command`]).
//!
//! The leader tracks a reference point moving along the straight line from
//! its start to the goal at `nominal_speed` (held back so that it never runs
//! more than `max_reference_lead` ahead of the leader); a follower tracks the
//! leader's broadcast prediction plus its formation offset.

use super::cost::{CostWeights, NeighborTerm, ObstacleTerm, Problem, Terms};
use super::detour::{DetourObstacle, DetourPlanner};
use super::feedback::Feedback;
use super::model::{eta_dot, Model, VehicleState};
use super::tracker::{Observation, Tracker};
use super::window::adaptive_window;
use crate::config::control::{WindowMode, MAX_WINDOW};
use crate::config::{ControlConfig, Role, Scenario, ZonesConfig};
use crate::geom::{dist, Sphere};
use crate::optim::{Bounds, Limits, Optimizer, Rng};
use crate::{Error, Result};
use std::time::{Duration, Instant};

/// A leader whose reference stands still looks towards its reference point
/// once it is further than this, m.
const HEADING_REF_DISTANCE: f64 = 3.0;
/// A follower further than this from its slot looks towards the slot
/// instead of copying the leader's heading, m.
const FOLLOWER_HEADING_DISTANCE: f64 = 10.0;

/// The heading sweep near the goal advances its phase as if its half-width
/// were at least this, rad, so a sweep that is fading in or out does not
/// jitter.
const SCAN_MIN_AMPLITUDE: f64 = 0.17;

/// A vehicle slower than this (and asked to be) turns to look at a lost
/// track, m/s ...
const LOOK_SPEED: f64 = 0.4;
/// ... whose uncertainty radius exceeds this, m, and whose grown zone is
/// within the warning distance.
const LOOK_UNCERTAINTY: f64 = 10.0;

/// One predicted point of a broadcast trajectory.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrajectoryPoint {
    /// Position, m.
    pub position: [f64; 3],
    /// Earth-frame velocity (ẋ, ẏ, ż), m/s.
    pub velocity: [f64; 3],
    /// Attitude (θ, ψ), rad.
    pub attitude: [f64; 2],
    /// Body rates (q, r), rad/s.
    pub rates: [f64; 2],
}

/// What one vehicle sends to the formation each period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Broadcast {
    /// Index of the sender in the formation.
    pub sender: usize,
    /// Time of the measured pose, s.
    pub time: f64,
    /// Measured pose and velocity at `time`.
    pub state: VehicleState,
    /// The sender's current prediction window P.
    pub window: usize,
    /// Control period of the trajectory, s.
    pub dt: f64,
    /// Predicted points at `time + j·dt`, j = 1..=MAX_WINDOW (beyond the
    /// sender's plan, extrapolated at constant velocity).
    pub trajectory: [TrajectoryPoint; MAX_WINDOW],
}

impl Broadcast {
    /// The predicted point at time `t` (the measured state before `time`,
    /// constant-velocity extrapolation past the trajectory's end).
    pub fn point_at(&self, t: f64) -> TrajectoryPoint {
        let here = TrajectoryPoint {
            position: self.state.position(),
            velocity: {
                let r = eta_dot(&self.state.eta, &self.state.nu);
                [r[0], r[1], r[2]]
            },
            attitude: [self.state.eta[3], self.state.eta[4]],
            rates: [self.state.nu[3], self.state.nu[4]],
        };
        let x = (t - self.time) / self.dt;
        if !x.is_finite() || x <= 0.0 {
            return here;
        }
        let i = x.floor() as usize;
        let f = x - i as f64;
        let a = if i == 0 {
            here
        } else if i <= MAX_WINDOW {
            self.trajectory[i - 1]
        } else {
            let last = self.trajectory[MAX_WINDOW - 1];
            let extra = (x - MAX_WINDOW as f64) * self.dt;
            let mut p = last;
            for d in 0..3 {
                p.position[d] += last.velocity[d] * extra;
            }
            return p;
        };
        let b = if i < MAX_WINDOW {
            self.trajectory[i]
        } else {
            let mut p = a;
            for d in 0..3 {
                p.position[d] += a.velocity[d] * self.dt;
            }
            p
        };
        let mut p = a;
        for d in 0..3 {
            p.position[d] = a.position[d] + f * (b.position[d] - a.position[d]);
            p.velocity[d] = a.velocity[d] + f * (b.velocity[d] - a.velocity[d]);
        }
        p
    }

    /// Whether every number in the broadcast is finite.
    pub fn is_finite(&self) -> bool {
        self.time.is_finite()
            && self.state.is_finite()
            && self.trajectory.iter().all(|p| {
                p.position
                    .iter()
                    .chain(&p.velocity)
                    .chain(&p.attitude)
                    .chain(&p.rates)
                    .all(|v| v.is_finite())
            })
    }
}

/// What one solve did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// Window P used.
    pub window: usize,
    /// Best cost J.
    pub cost: f64,
    /// Its terms.
    pub terms: Terms,
    /// Objective evaluations spent.
    pub evaluations: u64,
    /// Wall time of the solve (problem set-up + optimization).
    pub elapsed: Duration,
    /// CPU time of the solving thread over the same span (the wall time
    /// where the platform has no per-thread clock).
    pub cpu: Duration,
    /// Whether the applied plan satisfies the danger-zone constraint.
    pub feasible: bool,
    /// Whether the leader's broadcast was stale (followers only).
    pub leader_stale: bool,
}

/// Builds an optimizer for a box (one per window length).
pub type OptimizerFactory<'a> = dyn FnMut(&Bounds) -> Result<Box<dyn Optimizer>> + 'a;

/// One vehicle's DMPC controller.
pub struct Agent {
    index: usize,
    leader: usize,
    role: Role,
    cfg: ControlConfig,
    zones: ZonesConfig,
    model: Model,
    accel: ([f64; 5], [f64; 5]),
    offset: [f64; 3],
    path_start: [f64; 3],
    path_dir: [f64; 3],
    path_len: f64,
    s_ref: f64,
    detour: DetourPlanner,
    detour_obstacles: Vec<DetourObstacle>,
    displacement: [f64; 3],
    /// Phase of the heading sweep near the goal, rad.
    scan_phase: f64,
    /// Current half-width of that sweep, rad.
    scan_amp: f64,
    /// The leader's last yaw reference taken from its motion, held when the
    /// reference stops (at the goal), rad.
    hold_yaw: f64,
    optimizers: Vec<Box<dyn Optimizer>>,
    limits: Limits,
    rng: Rng,
    feedback: Feedback,
    tracker: Tracker,
    sonar: crate::plant::sonar::Sonar,
    problem: Problem,
    time: f64,
    /// Time and position of the last accepted measurement (before any lead).
    measured: Option<(f64, [f64; 3])>,
    state: Option<VehicleState>,
    plan: [f64; 5 * MAX_WINDOW],
    plan_len: usize,
    plan_time: f64,
    plan_states: [VehicleState; MAX_WINDOW],
    one_step: Option<[f64; 3]>,
    /// Lead of the last observation: the state was predicted this far
    /// beyond the measurement (see [`Agent::observe_ahead`]), s.
    lead: f64,
    command: [f64; 5],
    window: usize,
    warm: Vec<f64>,
    rollout: [VehicleState; MAX_WINDOW],
    last: Option<StepReport>,
}

impl std::fmt::Debug for Agent {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Agent")
            .field("index", &self.index)
            .field("role", &self.role)
            .field("time", &self.time)
            .field("window", &self.window)
            .field("command", &self.command)
            .finish_non_exhaustive()
    }
}

impl Agent {
    /// The controller of vehicle `index` of a validated `scenario`.
    /// `make_optimizer` is called once per window length 1..=P_max (or once
    /// for a fixed window) with the box of the acceleration commands; every
    /// solve stops at `limits`; `seed` seeds this agent's own random stream.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] for an index out of range; whatever
    /// `make_optimizer` returns.
    pub fn new(
        scenario: &Scenario,
        index: usize,
        make_optimizer: &mut OptimizerFactory<'_>,
        limits: Limits,
        seed: u64,
    ) -> Result<Self> {
        if index >= scenario.vehicles.len() {
            return Err(Error::input(
                "vehicle index",
                format!("{index} but the scenario has {}", scenario.vehicles.len()),
            ));
        }
        let cfg = scenario.controller.clone();
        cfg.validate()?;
        let v = &scenario.vehicles[index];
        let lim = scenario.limits_of(index);
        let (mut nu_min, mut nu_max) = lim.velocity_bounds();
        for d in 0..5 {
            nu_min[d] *= cfg.velocity_limit_scale[d];
            nu_max[d] *= cfg.velocity_limit_scale[d];
        }
        let accel = lim.accel_bounds();
        let dt = scenario.simulation.control_period;
        let model = Model { dt, nu_min, nu_max };
        let leader = scenario.leader_index();
        let start = scenario.vehicles[leader].position;
        let goal = scenario.goal.position;
        let dv = [goal[0] - start[0], goal[1] - start[1], goal[2] - start[2]];
        let len = (dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]).sqrt();
        let dir = if len > 0.0 {
            [dv[0] / len, dv[1] / len, dv[2] / len]
        } else {
            [1.0, 0.0, 0.0]
        };
        let yaw = dir[1].atan2(dir[0]);
        let (sy, cy) = yaw.sin_cos();
        // formation offsets are given in the path frame (x along the line)
        let to_earth = |o: [f64; 3]| [o[0] * cy - o[1] * sy, o[0] * sy + o[1] * cy, o[2]];
        let offset = to_earth(v.offset);
        let p_list: Vec<usize> = match cfg.window {
            WindowMode::Adaptive => (1..=cfg.p_max).collect(),
            WindowMode::Fixed => vec![cfg.fixed_window],
        };
        let mut optimizers: Vec<Box<dyn Optimizer>> = Vec::new();
        for p in 1..=MAX_WINDOW {
            if !p_list.contains(&p) {
                continue;
            }
            let mut lo = Vec::with_capacity(5 * p);
            let mut hi = Vec::with_capacity(5 * p);
            for _ in 0..p {
                lo.extend_from_slice(&accel.0);
                hi.extend_from_slice(&accel.1);
            }
            optimizers.push(make_optimizer(&Bounds::new(lo, hi)?)?);
        }
        let weights = CostWeights::new(&cfg, &scenario.zones);
        let mut detour = DetourPlanner::new(
            start,
            dir,
            len,
            cfg.detour_ramp,
            [cfg.detour_lateral_cost, cfg.detour_vertical_cost],
            [0.0; 4],
        );
        if cfg.detour_footprint {
            let offsets: Vec<[f64; 3]> = scenario
                .vehicles
                .iter()
                .map(|v| to_earth(v.offset))
                .collect();
            let f = detour.footprint_of(&offsets);
            detour.set_footprint(f);
            let back = detour.back_extent_of(&offsets);
            detour.set_back_extent(back);
        }
        Ok(Agent {
            index,
            leader,
            role: v.role,
            feedback: Feedback::new(&cfg, dt),
            tracker: Tracker::new(&cfg),
            sonar: crate::plant::sonar::Sonar::new(&scenario.sonar),
            problem: Problem::new(weights, model),
            zones: scenario.zones.clone(),
            model,
            accel,
            offset,
            path_start: start,
            path_dir: dir,
            path_len: len,
            s_ref: 0.0,
            detour,
            detour_obstacles: Vec::with_capacity(16),
            displacement: [0.0; 3],
            scan_phase: 0.0,
            scan_amp: 0.0,
            hold_yaw: yaw,
            optimizers,
            limits,
            rng: crate::optim::rng_from_seed(seed),
            time: 0.0,
            measured: None,
            state: None,
            plan: [0.0; 5 * MAX_WINDOW],
            plan_len: 0,
            plan_time: f64::NAN,
            plan_states: [VehicleState::default(); MAX_WINDOW],
            one_step: None,
            lead: 0.0,
            command: [0.0; 5],
            window: cfg.base_window(),
            warm: Vec::with_capacity(5 * MAX_WINDOW),
            rollout: [VehicleState::default(); MAX_WINDOW],
            last: None,
            cfg,
        })
    }

    /// This vehicle's prediction model (Eqs. 8–9): control period and the
    /// velocity limits it plans with.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Index of this vehicle in the formation.
    pub fn index(&self) -> usize {
        self.index
    }

    /// Leader or follower.
    pub fn role(&self) -> Role {
        self.role
    }

    /// The acceleration command u_c = (u̇, v̇, ẇ, q̇, ṙ) to apply until the next
    /// period (zero before the first successful solve; the last good command
    /// after a failed one).
    pub fn command(&self) -> [f64; 5] {
        self.command
    }

    /// The window P of the last solve.
    pub fn window(&self) -> usize {
        self.window
    }

    /// The obstacle tracks this vehicle keeps.
    pub fn tracks(&self) -> &[super::tracker::Track] {
        self.tracker.tracks()
    }

    /// The feedback correction currently applied to the predictions, m.
    pub fn correction(&self) -> [f64; 3] {
        self.feedback.correction()
    }

    /// The report of the last successful solve.
    pub fn last_report(&self) -> Option<&StepReport> {
        self.last.as_ref()
    }

    /// The desired position of this vehicle now: the leader's reference
    /// point, or (for a follower) the leader's position in `leader` plus the
    /// offset.
    pub fn desired_position(&self, leader: Option<&VehicleState>) -> Option<[f64; 3]> {
        match self.role {
            Role::Leader => {
                let b = self.path_point(self.s_ref);
                let o = self.displacement;
                Some([b[0] + o[0], b[1] + o[1], b[2] + o[2]])
            }
            Role::Follower => leader.map(|l| {
                let p = l.position();
                [
                    p[0] + self.offset[0],
                    p[1] + self.offset[1],
                    p[2] + self.offset[2],
                ]
            }),
        }
    }

    /// The formation offset in the earth frame, m.
    pub fn offset(&self) -> [f64; 3] {
        self.offset
    }

    fn path_point(&self, s: f64) -> [f64; 3] {
        let s = s.clamp(0.0, self.path_len);
        [
            self.path_start[0] + self.path_dir[0] * s,
            self.path_start[1] + self.path_dir[1] * s,
            self.path_start[2] + self.path_dir[2] * s,
        ]
    }

    /// Take this period's measurement: time `t` (s), the measured state, and
    /// this vehicle's sonar contacts.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when the time or the state is not finite or
    /// time runs backwards; the agent keeps its previous state and command.
    pub fn observe(&mut self, t: f64, state: VehicleState, contacts: &[Observation]) -> Result<()> {
        self.observe_ahead(t, state, contacts, 0.0)
    }

    /// As [`Agent::observe`], for a command that reaches the vehicle `lead`
    /// seconds after the measurement (0 ≤ lead ≤ T): a co-simulation master
    /// that steps Jacobi-style passes the controller's outputs on one
    /// communication step late. The tracks and the feedback compensation
    /// take the measurement at `t`; the plan then starts from the state
    /// predicted at `t + lead` with the prediction model (Eqs. 8–9) under the
    /// command held until then, and the agent's time becomes `t + lead`, so
    /// the obstacles, the neighbours' broadcasts and the reference are all
    /// taken at the time the new command applies. `lead = 0` is
    /// [`Agent::observe`] exactly.
    ///
    /// # Errors
    /// As [`Agent::observe`], and [`Error::InvalidInput`] for a lead that is
    /// not finite or outside 0..=T.
    pub fn observe_ahead(
        &mut self,
        t: f64,
        state: VehicleState,
        contacts: &[Observation],
        lead: f64,
    ) -> Result<()> {
        if !t.is_finite() {
            return Err(Error::input("time", "not finite"));
        }
        if !state.is_finite() {
            return Err(Error::input(
                format!("state of vehicle {}", self.index),
                "not finite",
            ));
        }
        let dt = self.model.dt;
        if !(lead.is_finite() && (0.0..=dt * (1.0 + 1e-9)).contains(&lead)) {
            return Err(Error::input(
                "lead",
                format!("{lead} s: expected 0..={dt} s (one control period)"),
            ));
        }
        // after a lead, the next measurement may come at the predicted time
        // itself, which the sum t + lead can miss in the last bits
        let slack = if self.lead > 0.0 {
            1e-9 * (1.0 + self.time.abs())
        } else {
            0.0
        };
        if self.state.is_some() && t < self.time - slack {
            return Err(Error::input(
                "time",
                format!("{t} is before the previous observation {}", self.time),
            ));
        }
        let first = self.state.is_none();
        self.feedback.update(state.position(), self.one_step.take());
        // tracks are reachable sets: what the sonar covered and did not
        // see moves and shrinks them (negative information)
        let view = super::tracker::View {
            sonar: &self.sonar,
            psi: self.sonar.look(state.eta[4], t),
        };
        self.tracker
            .update_with_view(t, state.position(), Some(view), contacts);
        if first && self.role == Role::Leader {
            self.s_ref = self.progress(&state.position());
        }
        let mut ahead = state;
        if lead > 0.0 {
            let m = Model {
                dt: lead,
                ..self.model
            };
            m.step(&mut ahead, &self.command);
        }
        self.time = t + lead;
        self.lead = lead;
        self.measured = Some((t, state.position()));
        self.state = Some(ahead);
        Ok(())
    }

    /// Add the contacts a neighbour's sonar returned at time `t` to this
    /// agent's tracks (`controller.share_contacts`), after this period's
    /// [`Agent::observe`] and before [`Agent::solve`]. They are positive
    /// information only: they pin down or start tracks, while what a
    /// neighbour did *not* see moves nothing. Non-finite contacts are
    /// skipped, as in [`Agent::observe`]. Returns the number of valid
    /// contacts taken: 0 when `share_contacts` is off, so one scenario file switches
    /// sharing for a formation and for agents run one by one alike.
    ///
    /// # Errors
    /// [`Error::InvalidState`] before the first observation;
    /// [`Error::InvalidInput`] when `t` is not the time of this agent's
    /// last measurement (contacts are shared within one sample instant).
    pub fn share(&mut self, t: f64, contacts: &[Observation]) -> Result<usize> {
        let Some((tm, own)) = self.measured else {
            return Err(Error::InvalidState(
                "shared contacts given before the first observation".into(),
            ));
        };
        if !(t.is_finite() && (t - tm).abs() <= 1e-9 * (1.0 + tm.abs())) {
            return Err(Error::input(
                "shared contacts' time",
                format!("{t} s: expected the agent's last measurement time {tm} s"),
            ));
        }
        if !self.cfg.share_contacts {
            return Ok(0);
        }
        self.tracker.update_with_view(tm, own, None, contacts);
        Ok(contacts.iter().filter(|c| c.is_valid()).count())
    }

    /// Whether this agent takes its neighbours' contacts
    /// (`controller.share_contacts`).
    pub fn shares_contacts(&self) -> bool {
        self.cfg.share_contacts
    }

    fn progress(&self, p: &[f64; 3]) -> f64 {
        (0..3)
            .map(|d| (p[d] - self.path_start[d]) * self.path_dir[d])
            .sum()
    }

    /// This period's broadcast (after [`Agent::observe`]).
    pub fn broadcast(&self) -> Broadcast {
        let state = self.state.unwrap_or_default();
        let mut traj = [TrajectoryPoint::default(); MAX_WINDOW];
        let dt = self.model.dt;
        let here = {
            let r = eta_dot(&state.eta, &state.nu);
            TrajectoryPoint {
                position: state.position(),
                velocity: [r[0], r[1], r[2]],
                attitude: [state.eta[3], state.eta[4]],
                rates: [state.nu[3], state.nu[4]],
            }
        };
        // the plan made at plan_time predicted states at plan_time + (i+1) dt
        let shift = if self.plan_len > 0 && self.plan_time.is_finite() {
            ((self.time - self.plan_time) / dt).round() as i64
        } else {
            -1
        };
        let mut anchor = [0.0; 3];
        if shift >= 1 && (shift as usize) <= self.plan_len {
            let p = self.plan_states[shift as usize - 1].position();
            for d in 0..3 {
                anchor[d] = here.position[d] - p[d];
            }
        }
        let mut prev = here;
        for (j, tp) in traj.iter_mut().enumerate() {
            let idx = if shift >= 1 {
                shift as usize + j
            } else {
                usize::MAX
            };
            let pt = if idx < self.plan_len {
                let s = &self.plan_states[idx];
                let r = eta_dot(&s.eta, &s.nu);
                let mut pos = s.position();
                for d in 0..3 {
                    pos[d] += anchor[d];
                }
                TrajectoryPoint {
                    position: pos,
                    velocity: [r[0], r[1], r[2]],
                    attitude: [s.eta[3], s.eta[4]],
                    rates: [s.nu[3], s.nu[4]],
                }
            } else {
                let mut p = prev;
                for d in 0..3 {
                    p.position[d] += prev.velocity[d] * dt;
                }
                p.rates = [0.0; 2];
                p
            };
            *tp = pt;
            prev = pt;
        }
        Broadcast {
            sender: self.index,
            time: self.time,
            state,
            window: self.window,
            dt,
            trajectory: traj,
        }
    }

    /// Plan for this period and update [`Agent::command`].
    ///
    /// `broadcasts` are this period's broadcasts of the formation (in any
    /// order; this vehicle's own, non-finite ones and ones from the future are
    /// ignored). A broadcast older than `broadcast_max_age` is stale: its
    /// sender is avoided with a grown margin; a follower whose leader is
    /// stale holds station.
    ///
    /// # Errors
    /// [`Error::InvalidState`] before the first [`Agent::observe`];
    /// [`Error::Numerical`] if the optimizer fails or returns a non-finite
    /// plan. The previous command is kept on error.
    pub fn solve(&mut self, broadcasts: &[Broadcast]) -> Result<StepReport> {
        let t0 = Instant::now();
        let cpu0 = cpu_time::ThreadTime::try_now().ok();
        let Some(state) = self.state else {
            return Err(Error::InvalidState(
                "solve called before the first observation".into(),
            ));
        };
        let t = self.time;
        let dt = self.model.dt;
        let cfg = &self.cfg;
        let pos = state.position();

        // window (Eq. 30) from this vehicle's tracks
        let p = match cfg.window {
            WindowMode::Fixed => cfg.fixed_window,
            WindowMode::Adaptive => adaptive_window(
                self.tracker.tracks().iter().map(|tr| {
                    let c = tr.predict(t);
                    dist(c, pos) - tr.radius
                }),
                self.zones.obstacle_warning,
                self.zones.obstacle_danger,
                cfg.p_max,
                cfg.window_rounding,
            ),
        };

        let s_now = self.progress(&pos);
        let (path_start, path_dir, path_len) = (self.path_start, self.path_dir, self.path_len);
        let path_point = |s: f64| {
            let s = s.clamp(0.0, path_len);
            [
                path_start[0] + path_dir[0] * s,
                path_start[1] + path_dir[1] * s,
                path_start[2] + path_dir[2] * s,
            ]
        };

        // obstacles
        let prob = &mut self.problem;
        prob.p = p;
        prob.start = state;
        prob.correction = self.feedback.correction();
        prob.obstacles.clear();
        let reach = self.zones.obstacle_warning + cfg.obstacle_band + 3.0 * dt * p as f64;
        for tr in self.tracker.tracks() {
            let c = tr.predict(t);
            if dist(c, pos) - tr.radius > reach {
                continue;
            }
            let margin = cfg.obstacle_margin + self.tracker.uncertainty(tr, t);
            prob.obstacles.push(ObstacleTerm {
                center: c,
                velocity: tr.velocity,
                radius: tr.radius,
                margin,
            });
        }

        // neighbours and the leader's broadcast
        prob.neighbors.clear();
        let mut leader_bc: Option<&Broadcast> = None;
        for bc in broadcasts {
            if bc.sender == self.index || !bc.is_finite() || bc.time > t + 1e-9 {
                continue;
            }
            if bc.sender == self.leader {
                leader_bc = Some(bc);
            }
            let age = t - bc.time;
            if dist(bc.state.position(), pos)
                > self.zones.vehicle_warning + 4.0 * dt * MAX_WINDOW as f64 + 3.0 * age
            {
                continue;
            }
            let stale = age > cfg.broadcast_max_age;
            let mut n = NeighborTerm {
                positions: [[0.0; 3]; MAX_WINDOW],
                velocities: [[0.0; 3]; MAX_WINDOW],
                margin: cfg.vehicle_margin
                    + (cfg.stale_inflation_rate * (age - dt).max(0.0))
                        .min(self.zones.vehicle_warning),
                band_weight: if self.role == Role::Leader { 0.0 } else { 1.0 },
            };
            for j in 0..p {
                let tj = if stale {
                    bc.time + cfg.broadcast_max_age
                } else {
                    t + dt * (j + 1) as f64
                };
                let pt = bc.point_at(tj);
                n.positions[j] = pt.position;
                if !stale {
                    n.velocities[j] = pt.velocity;
                }
            }
            prob.neighbors.push(n);
        }
        prob.drop_unreachable_neighbors();

        // references
        let mut leader_stale = false;
        match self.role {
            Role::Leader => {
                // the displacement belongs to the reference's own progress,
                // so the plan starts there: then the reference follows the
                // plan's slope, and its velocity and heading (from that
                // slope) agree with where it goes. The displacement moves
                // one period's progress along the plan even while
                // `max_reference_lead` holds the reference back, so a
                // reference stopped beside a zone still moves round it
                let s_anchor = self.s_ref;
                let s_step = (s_anchor + cfg.nominal_speed * dt).min(self.path_len);
                self.s_ref = s_step.min(s_now + cfg.max_reference_lead);
                self.detour_obstacles.clear();
                for tr in self.tracker.tracks() {
                    let zone = Sphere::new(tr.predict(t), tr.radius);
                    self.detour_obstacles.push(DetourObstacle {
                        center: zone.center,
                        clear: zone.danger_radius(self.zones.obstacle_danger)
                            + cfg.obstacle_margin
                            + cfg.detour_clearance
                            + self.tracker.uncertainty(tr, t),
                    });
                }
                self.detour
                    .update_from(s_anchor, self.displacement, &self.detour_obstacles);
                // the displacement moves towards the detour at most at
                // `detour_rate` across the line and `detour_vertical_rate`
                // in depth, so a changed detour never jerks the leader and
                // never climbs or dives out of the sonar's sight; the rates
                // apply on the line's own axes, so a displacement made of
                // lateral and vertical parts stays so on its way (clamped
                // per earth axis, a change of side would slide the
                // reference back along the line, and the leader's progress
                // with it)
                let rate = [cfg.detour_rate * dt, cfg.detour_vertical_rate * dt];
                let [lat, vert] = self.detour.axes();
                let axes = [(path_dir, rate[0]), (lat, rate[0]), (vert, rate[1])];
                let step_towards = |from: [f64; 3], to: [f64; 3], steps: f64| {
                    step_displacement(from, to, steps, axes)
                };
                let target = self.detour.offset(s_step);
                self.displacement = step_towards(self.displacement, target, 1.0);
                let v_nom = if self.s_ref < self.path_len {
                    cfg.nominal_speed
                } else {
                    0.0
                };
                // near the goal, sweep the heading (see `scan_distance`)
                let lost_near = cfg.scan_lost_distance > 0.0
                    && self.tracker.tracks().iter().any(|tr| {
                        let u = self.tracker.uncapped_uncertainty(tr, t);
                        u > self.tracker.max_uncertainty()
                            && dist(tr.predict(t), pos) - tr.radius - self.zones.obstacle_danger - u
                                < cfg.scan_lost_distance
                    });
                // a panning sonar head looks aside by itself: the hull
                // sweeps only for a head fixed to it
                let scan_on = self.sonar.pan_amplitude == 0.0
                    && ((cfg.scan_distance > 0.0 && path_len - s_now < cfg.scan_distance)
                        || s_now < cfg.scan_departure_distance
                        || lost_near);
                let scan_target = match (scan_on, self.s_ref >= path_len) {
                    (false, _) => 0.0,
                    (true, false) => cfg.scan_amplitude_deg.to_radians(),
                    (true, true) => cfg.scan_hold_amplitude_deg.to_radians(),
                };
                let scan_rate = cfg.scan_rate_deg.to_radians();
                // the half-width changes no faster than the sweep itself
                self.scan_amp +=
                    (scan_target - self.scan_amp).clamp(-scan_rate * dt, scan_rate * dt);
                let scan_speed = scan_rate / self.scan_amp.max(SCAN_MIN_AMPLITUDE);
                if self.scan_amp > 0.0 {
                    self.scan_phase = (self.scan_phase + scan_speed * dt) % std::f64::consts::TAU;
                } else {
                    self.scan_phase = 0.0;
                }
                // looking aside needs sway: the sweep is held to what the
                // sway limit allows at the reference's speed (0: not held)
                let sway_allowed =
                    cfg.scan_sway_fraction * self.model.nu_max[1].min(-self.model.nu_min[1]);
                let mut prev = self.displacement;
                for j in 0..p {
                    let s = self.s_ref + cfg.nominal_speed * dt * (j + 1) as f64;
                    let disp =
                        step_towards(self.displacement, self.detour.offset(s), (j + 1) as f64);
                    let base = path_point(s);
                    prob.ref_pos[j] = [base[0] + disp[0], base[1] + disp[1], base[2] + disp[2]];
                    let v = if s < self.path_len { v_nom } else { 0.0 };
                    let mut vel = [0.0; 3];
                    for d in 0..3 {
                        vel[d] = self.path_dir[d] * v + (disp[d] - prev[d]) / dt;
                    }
                    prev = disp;
                    prob.ref_vel[j] = [vel[0], vel[1], vel[2], 0.0, 0.0];
                    let to_ref = [prob.ref_pos[j][0] - pos[0], prob.ref_pos[j][1] - pos[1]];
                    // the heading looks `heading_lookahead` metres ahead
                    // along the reference, so the corners and small wiggles
                    // of the planned displacement do not turn the hull
                    let ahead = if cfg.heading_lookahead > 0.0 && s < self.path_len {
                        let sa = s + cfg.heading_lookahead;
                        let steps =
                            (j + 1) as f64 + cfg.heading_lookahead / (cfg.nominal_speed * dt);
                        let da = step_towards(self.displacement, self.detour.offset(sa), steps);
                        let ba = path_point(sa);
                        [
                            ba[0] + da[0] - prob.ref_pos[j][0],
                            ba[1] + da[1] - prob.ref_pos[j][1],
                        ]
                    } else {
                        [0.0, 0.0]
                    };
                    let yaw = if ahead[0].hypot(ahead[1]) > HEADING_REF_DISTANCE {
                        ahead[1].atan2(ahead[0])
                    } else if vel[0].hypot(vel[1]) > 0.2 {
                        vel[1].atan2(vel[0])
                    } else if to_ref[0].hypot(to_ref[1]) > HEADING_REF_DISTANCE {
                        to_ref[1].atan2(to_ref[0])
                    } else {
                        // stopped on its reference (at the goal): keep the
                        // heading it came with instead of turning to the line
                        self.hold_yaw
                    };
                    if j == 0 {
                        self.hold_yaw = yaw;
                    }
                    let mut sweep =
                        self.scan_amp * (self.scan_phase + scan_speed * dt * (j + 1) as f64).sin();
                    let hs = vel[0].hypot(vel[1]);
                    if sway_allowed > 0.0 && hs > sway_allowed {
                        let cap = (sway_allowed / hs).asin();
                        sweep = sweep.clamp(-cap, cap);
                    }
                    prob.ref_att[j] = [0.0, yaw + sweep];
                }
            }
            Role::Follower => match leader_bc {
                Some(bc) if t - bc.time <= cfg.broadcast_max_age => {
                    for j in 0..p {
                        let lp = bc.point_at(t + dt * (j + 1) as f64);
                        prob.ref_pos[j] = [
                            lp.position[0] + self.offset[0],
                            lp.position[1] + self.offset[1],
                            lp.position[2] + self.offset[2],
                        ];
                        prob.ref_vel[j] = [
                            lp.velocity[0],
                            lp.velocity[1],
                            lp.velocity[2],
                            lp.rates[0],
                            lp.rates[1],
                        ];
                        prob.ref_att[j] = lp.attitude;
                        // far from its slot, a follower looks where it goes
                        let to_ref = [prob.ref_pos[j][0] - pos[0], prob.ref_pos[j][1] - pos[1]];
                        if to_ref[0].hypot(to_ref[1]) > FOLLOWER_HEADING_DISTANCE {
                            prob.ref_att[j][1] = to_ref[1].atan2(to_ref[0]);
                        }
                    }
                }
                _ => {
                    // leader lost: hold station where we are, level, same heading
                    leader_stale = true;
                    for j in 0..p {
                        prob.ref_pos[j] = pos;
                        prob.ref_vel[j] = [0.0; 5];
                        prob.ref_att[j] = [0.0, state.eta[4]];
                    }
                }
            },
        }

        // a slow vehicle turns to look at the nearest track it has lost sight
        // of, so its uncertainty ball does not grow for ever around it
        let own = eta_dot(&state.eta, &state.nu);
        let ref_speed = prob.ref_vel[0][0].hypot(prob.ref_vel[0][1]);
        if own[0].hypot(own[1]) < LOOK_SPEED && ref_speed < LOOK_SPEED {
            let mut nearest: Option<(f64, [f64; 3])> = None;
            for tr in self.tracker.tracks() {
                let u = self.tracker.uncertainty(tr, t);
                if u < LOOK_UNCERTAINTY {
                    continue;
                }
                let c = tr.predict(t);
                let gap = dist(c, pos) - tr.radius - self.zones.obstacle_danger - u;
                if gap < self.zones.obstacle_warning && nearest.is_none_or(|(g, _)| gap < g) {
                    nearest = Some((gap, c));
                }
            }
            if let Some((_, c)) = nearest {
                let yaw = (c[1] - pos[1]).atan2(c[0] - pos[0]);
                for j in 0..p {
                    prob.ref_att[j][1] = yaw;
                }
            }
        }

        // warm start: previous plan shifted by one period
        self.warm.clear();
        let shift = if self.plan_len > 0 && self.plan_time.is_finite() {
            ((t - self.plan_time) / dt).round().max(0.0) as usize
        } else {
            usize::MAX
        };
        for j in 0..p {
            let src = shift.saturating_add(j);
            let u = if self.plan_len > 0 && shift != usize::MAX {
                let k = src.min(self.plan_len - 1);
                &self.plan[5 * k..5 * k + 5]
            } else {
                &[0.0; 5][..]
            };
            self.warm.extend_from_slice(u);
        }
        let opt_idx = match cfg.window {
            WindowMode::Adaptive => p - 1,
            WindowMode::Fixed => 0,
        };
        let opt = self
            .optimizers
            .get_mut(opt_idx)
            .ok_or_else(|| Error::InvalidState(format!("no optimizer for P = {p}")))?;
        let report = opt
            .solve(
                &mut self.problem,
                &self.limits,
                &mut self.rng,
                Some(&self.warm),
            )
            .map_err(|e| Error::Numerical(format!("optimizer failed: {e}")))?;
        let x = opt.best_x();
        if x.len() != 5 * p || x.iter().any(|v| !v.is_finite()) || !report.best_cost.is_finite() {
            return Err(Error::Numerical(format!(
                "vehicle {}: the optimizer returned no finite plan",
                self.index
            )));
        }
        // also compare with the warm start (never worse than last plan)
        let mut best = [0.0; 5 * MAX_WINDOW];
        best[..5 * p].copy_from_slice(x);
        let c_best = self.problem.cost(&best[..5 * p]);
        let c_warm = self.problem.cost(&self.warm);
        if c_warm < c_best {
            best[..5 * p].copy_from_slice(&self.warm);
        }
        for (k, v) in best[..5 * p].iter_mut().enumerate() {
            *v = v.clamp(self.accel.0[k % 5], self.accel.1[k % 5]);
        }
        let terms = self.problem.terms(&best[..5 * p]);
        let cost = terms.total(&self.problem.weights);
        self.problem.rollout(&best[..5 * p], &mut self.rollout);
        let c = self.problem.correction;
        // the position expected at the next measurement, one period after
        // this one (`lead` before the next command applies)
        self.one_step = Some(if self.lead == 0.0 {
            self.rollout[0].position()
        } else {
            let mut s = state;
            let m = Model {
                dt: dt - self.lead,
                ..self.model
            };
            m.step(&mut s, &best[..5]);
            s.position()
        });
        for j in 0..p {
            let mut s = self.rollout[j];
            for d in 0..3 {
                s.eta[d] += c[d];
            }
            self.plan_states[j] = s;
        }
        self.plan[..5 * p].copy_from_slice(&best[..5 * p]);
        self.plan_len = p;
        self.plan_time = t;
        self.window = p;
        self.command.copy_from_slice(&best[..5]);
        let elapsed = t0.elapsed();
        let rep = StepReport {
            window: p,
            cost,
            terms,
            evaluations: report.evaluations,
            elapsed,
            cpu: cpu0.and_then(|c| c.try_elapsed().ok()).unwrap_or(elapsed),
            feasible: terms.violation == 0.0,
            leader_stale,
        };
        self.last = Some(rep);
        Ok(rep)
    }
}

// Read-only views for fault detection (`super::fault`).
impl Agent {
    /// A fresh actuator-fault monitor with this vehicle's prediction-model
    /// velocity bounds and acceleration bounds.
    pub fn actuator_monitor(&self) -> super::fault::ActuatorMonitor {
        let amax = std::array::from_fn(|d| self.accel.0[d].abs().max(self.accel.1[d].abs()));
        super::fault::ActuatorMonitor::new(self.model.nu_min, self.model.nu_max, amax)
    }

    /// Age beyond which a broadcast is stale, s (`controller.broadcast_max_age`).
    pub fn broadcast_max_age(&self) -> f64 {
        self.cfg.broadcast_max_age
    }

    /// Time of the last accepted observation, s (`None` before the first).
    pub fn observed_at(&self) -> Option<f64> {
        self.state.map(|_| self.time)
    }
}

/// `from` moved towards `to` by at most `steps × max` along each of the
/// orthonormal `axes` (unit vector, largest move per step): the leader's
/// displacement on its way to a new detour. On the line's own axes (along,
/// lateral, vertical) a move between two displacements made of lateral and
/// vertical parts never slides along the line.
fn step_displacement(
    from: [f64; 3],
    to: [f64; 3],
    steps: f64,
    axes: [([f64; 3], f64); 3],
) -> [f64; 3] {
    let delta = [to[0] - from[0], to[1] - from[1], to[2] - from[2]];
    let mut r = from;
    for (e, max) in axes {
        let max = steps * max;
        let a = (delta[0] * e[0] + delta[1] * e[1] + delta[2] * e[2]).clamp(-max, max);
        for d in 0..3 {
            r[d] += a * e[d];
        }
    }
    r
}

#[cfg(test)]
mod tests {
    use super::step_displacement;

    #[test]
    fn a_change_of_detour_side_never_slides_the_reference_along_the_line() {
        // a line heading south-south-east, as in a campaign world where the
        // detour switched from one side of a cluster to the other
        let h = (0.33f64 * 0.33 + 0.94 * 0.94).sqrt();
        let dir = [0.33 / h, -0.94 / h, 0.0];
        let lat = [-dir[1], dir[0], 0.0];
        let vert = [0.0, 0.0, 1.0];
        let axes = [(dir, 0.6), (lat, 0.6), (vert, 0.25)];
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let on = |l: f64, v: f64| {
            [
                l * lat[0] + v * vert[0],
                l * lat[1] + v * vert[1],
                l * lat[2] + v * vert[2],
            ]
        };
        let (from, to) = (on(-80.0, -10.0), on(62.0, 4.0));
        let mut d = from;
        for k in 1..=400 {
            let next = step_displacement(d, to, 1.0, axes);
            assert!(dot(next, dir).abs() < 1e-9, "step {k}: {next:?}");
            let (dl, dv) = (dot(next, lat) - dot(d, lat), dot(next, vert) - dot(d, vert));
            assert!(
                dl.abs() <= 0.6 + 1e-12 && dv.abs() <= 0.25 + 1e-12,
                "{dl} {dv}"
            );
            d = next;
        }
        // 142 m across at 0.6 m per step: there after 237 steps
        for k in 0..3 {
            assert!((d[k] - to[k]).abs() < 1e-9, "{d:?} {to:?}");
        }
        // several steps at once move up to that many times the rate
        let far = step_displacement(from, to, 10.0, axes);
        assert!((dot(far, lat) - (-80.0 + 6.0)).abs() < 1e-9);
        assert!((dot(far, vert) - (-10.0 + 2.5)).abs() < 1e-9);
    }
}
