//! `AuvFormationController`: the distributed MPC of every vehicle
//! ([`crate::control::Formation`], optimized by MLoTFWA or another
//! optimizer of [`crate::optim`]) as an FMI 2.0 Co-Simulation FMU.
//!
//! Inputs: every vehicle's pose, body velocity and sonar contacts (the
//! plant FMU's outputs of the same names) and `mission.complete`.
//! Outputs: every vehicle's body-acceleration command, its desired
//! position, window P, cost, compute time and feasibility, and the
//! tracking metrics of [`crate::metrics`] (IAE, GS, VC, Tc, goal), and
//! every vehicle's fault bits (`auv[i].faults`, see [`crate::control::fault`];
//! the scenario's `[faults]` broadcast losses are applied here). With the
//! scenario's `controller.share_contacts` (the default) every vehicle's
//! sonar contacts reach the others' tracks inside the FMU, as in
//! [`crate::control::Formation::step`]; no extra variables are needed.
//!
//! A non-finite or out-of-range input is refused by `fmi2SetReal` with
//! `fmi2Error` before any value is applied: the command outputs keep the
//! last good commands and stay readable, and a master resumes from an FMU
//! state saved earlier (`fmi2SetFMUstate`) or with `fmi2Reset`.
//!
//! ## Timing (sampled controller, no direct feedthrough)
//!
//! The controller samples at `t_k = k·T` (T = the scenario's control
//! period). `fmi2DoStep(t, h)` with `t = t_k` reads the inputs (the plant at
//! `t_k`), lets every agent observe, solves, and sets the command outputs;
//! the command is then held until the next sample. A communication step may
//! be shorter than T (the controller then holds) but not longer. Outputs
//! after a step depend on the inputs at the step's start only, so no output
//! depends directly on an input. A Gauss–Seidel master that steps the
//! controller first and then the plant with the new command reproduces
//! `auv-formation simulate` exactly; `fmi2Terminate` records the final
//! period (the inputs at the last communication point) in the metrics, as
//! `simulate` does after its last step.
//!
//! **`delay_compensation = true`** (set by the SSP and OSP system files) is
//! for masters that step Jacobi-style and so pass the command to the plant
//! one communication step `h` late. The controller then samples in the step
//! that ends at a control instant `t_k` (at `t_k − h`, or `t_k − T` when
//! `h = T`), predicts every vehicle's state at `t_k` under the command it
//! holds ([`crate::control::Formation::observe_ahead`]) and plans from it,
//! so its command is an output at `t_k`, on time; the lead is rounded to
//! whole nanoseconds and the sample time taken from it, so masters whose
//! time points differ in the last bits sample alike. The metrics are still
//! recorded at `t_k`, from the inputs then. With `h < T` the start's own
//! period is planned in the first step (its command one step late); with
//! `h = T` the first command applies from `t_1`.
//!
//! ## FMU state
//!
//! The optimizers and agents are rebuilt from the parameters and brought to
//! the saved state by replaying the recorded samples (the controller is
//! deterministic for a seed), so a restored instance continues bit for bit;
//! the state therefore grows with the number of samples (about 85 bytes
//! per vehicle and sample, plus 33 per sonar contact) and restoring costs one solve per sample.
//! With `fmu_state.history = false` nothing is kept (flat memory for long
//! runs) and the state cannot be saved once the controller has sampled.
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698, Sections 3–5.
//! * `docs/fmu.md` (variables, wiring, timing).

use super::common::{
    auv, check_fits, load_scenario, model_info, seed_of, COMMAND_NAMES, DEFAULT_SCENARIO,
    ETA_NAMES, MAX_VEHICLES, NU_NAMES, SONAR_NAMES, SONAR_SLOTS,
};
use crate::config::Scenario;
use crate::control::model::VehicleState;
use crate::control::tracker::Observation;
use crate::fmi2::{
    decode_state, encode_state, Experiment, Fmi2Model, FmiError, InstanceContext, ModelInfo,
    VariableTable,
};
use crate::metrics::{MetricsAccumulator, Summary};
use crate::sim::{Controller, Overrides, Window};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// One recorded sample (for the replay of a restored FMU state).
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Sample {
    t: f64,
    states: Vec<[f64; 10]>,
    contacts: Vec<Vec<[f64; 4]>>,
    solved: bool,
    /// The lead of the observation (`delay_compensation`), s.
    #[serde(default)]
    lead: f64,
}

/// The controller FMU model.
#[derive(Debug, Serialize, Deserialize)]
pub struct AuvFormationController {
    // parameters
    scenario_path: String,
    seed: i32,
    optimizer: String,
    window: String,
    threads: i32,
    duration: f64,
    g1: f64,
    g2: f64,
    history: bool,
    compensate: bool,
    resource_dir: Option<PathBuf>,
    // inputs
    states: [[f64; 10]; MAX_VEHICLES],
    sonar_count: [i32; MAX_VEHICLES],
    sonar: [[[f64; 4]; SONAR_SLOTS]; MAX_VEHICLES],
    mission_complete: bool,
    // outputs
    commands: [[f64; 5]; MAX_VEHICLES],
    desired: [[f64; 3]; MAX_VEHICLES],
    windows: [i32; MAX_VEHICLES],
    costs: [f64; MAX_VEHICLES],
    elapsed: [f64; MAX_VEHICLES],
    feasible: [bool; MAX_VEHICLES],
    failed: [bool; MAX_VEHICLES],
    faults: [i32; MAX_VEHICLES],
    // internal
    #[serde(with = "super::common::scenario_toml")]
    scenario: Scenario,
    metrics: MetricsAccumulator,
    k_next: u64,
    /// With `delay_compensation`: the next control instant to record.
    k_rec: u64,
    /// With `delay_compensation`: the leader's desired position for the
    /// control instant sampled ahead, recorded there.
    pending_leader: Option<[f64; 3]>,
    time: f64,
    finalized: bool,
    log: Vec<Sample>,
    unrecorded: u64,
    #[serde(skip)]
    control: Option<Controller>,
}

/// Pose and body velocity from the ten state inputs of one vehicle.
fn vehicle_state(x: &[f64; 10]) -> VehicleState {
    VehicleState {
        eta: [x[0], x[1], x[2], x[3], x[4]],
        nu: [x[5], x[6], x[7], x[8], x[9]],
    }
}

fn uninitialized() -> FmiError {
    FmiError::error("the controller is not initialized")
}

fn err(e: crate::Error) -> FmiError {
    FmiError::error(e.to_string())
}

impl AuvFormationController {
    /// The scenario with every parameter applied.
    fn configured(&self) -> Result<Scenario, FmiError> {
        let mut s = load_scenario(&self.scenario_path, self.resource_dir.as_deref())?;
        let o = self.optimizer.trim();
        let w = self.window.trim();
        Overrides {
            seed: Some(seed_of(self.seed, s.seed)),
            optimizer: (!o.is_empty())
                .then(|| o.parse())
                .transpose()
                .map_err(|e| FmiError::error(format!("parameter `optimizer`: {e}")))?,
            window: (!w.is_empty())
                .then(|| Window::parse(w, "parameter `window`"))
                .transpose()
                .map_err(err)?,
            threads: (self.threads > 0).then_some(self.threads as usize),
            duration: (self.duration > 0.0).then_some(self.duration),
            current: None,
        }
        .apply_unchecked(&mut s);
        if self.g1 >= 0.0 {
            s.controller.g1 = self.g1;
        }
        if self.g2 >= 0.0 {
            s.controller.g2 = self.g2;
        }
        s.validate()
            .map_err(|e| FmiError::error(format!("scenario with the FMU's parameters: {e}")))?;
        check_fits(&s)?;
        Ok(s)
    }

    fn build(&mut self, start_time: f64) -> Result<(), FmiError> {
        let s = self.configured()?;
        self.control = Some(Controller::new(&s, s.seed).map_err(err)?);
        self.metrics = MetricsAccumulator::for_scenario(&s);
        let tp = s.simulation.control_period;
        self.k_rec = (start_time / tp - 1e-9).ceil().max(0.0) as u64;
        // compensating, the first sample is one step before the first
        // control instant after the start (the command of the start's own
        // period cannot reach the plant on time)
        self.k_next = if self.compensate {
            (start_time / tp + 1e-9).floor().max(0.0) as u64 + 1
        } else {
            self.k_rec
        };
        self.pending_leader = None;
        self.time = start_time;
        self.finalized = false;
        self.log.clear();
        self.unrecorded = 0;
        self.scenario = s;
        Ok(())
    }

    fn n(&self) -> usize {
        self.scenario.vehicles.len()
    }

    fn inputs(&self) -> (Vec<[f64; 10]>, Vec<Vec<[f64; 4]>>) {
        let n = self.n();
        let states = self.states[..n].to_vec();
        let contacts = (0..n)
            .map(|i| {
                let c = (self.sonar_count[i].max(0) as usize).min(SONAR_SLOTS);
                self.sonar[i][..c].to_vec()
            })
            .collect();
        (states, contacts)
    }

    /// Observe (unless `observe` is false), record the period and (if
    /// `solve`) solve: the controller's half of a period
    /// ([`crate::sim::Controller`]), as `auv-formation simulate` runs it.
    fn sample(&mut self, t: f64, observe: bool, solve: bool) -> Result<(), FmiError> {
        let (states, contacts) = self.inputs();
        let c = self.control.as_mut().ok_or_else(uninitialized)?;
        if observe {
            observe_all(c, t, 0.0, &states, &contacts)?;
        }
        self.record(t, None)?;
        if solve {
            let c = self.control.as_mut().ok_or_else(uninitialized)?;
            c.solve(t);
            self.outputs_after_solve();
        }
        self.log_sample(t, 0.0, observe, solve, states, contacts);
        Ok(())
    }

    /// With `delay_compensation`: observe at `t` for the control instant
    /// `t + lead`, keep the leader's desired position for its record, and
    /// solve.
    fn sample_ahead(&mut self, t: f64, lead: f64) -> Result<(), FmiError> {
        let (states, contacts) = self.inputs();
        let c = self.control.as_mut().ok_or_else(uninitialized)?;
        observe_all(c, t, lead, &states, &contacts)?;
        let leader = c.leader();
        self.pending_leader = c.formation().agents()[leader].desired_position(None);
        c.solve(t + lead);
        self.outputs_after_solve();
        self.log_sample(t, lead, true, true, states, contacts);
        Ok(())
    }

    /// Record the period at `t` in the metrics and the desired-position
    /// outputs, with the inputs now and every agent's desired position; the
    /// leader's is `leader_desired` when given (with `delay_compensation`:
    /// the one kept by the sample made for `t`).
    fn record(&mut self, t: f64, leader_desired: Option<[f64; 3]>) -> Result<(), FmiError> {
        let n = self.n();
        let states: Vec<VehicleState> = self.states[..n].iter().map(vehicle_state).collect();
        let c = self.control.as_mut().ok_or_else(uninitialized)?;
        c.record_period(&mut self.metrics, t, &states, leader_desired);
        for (i, d) in c.desired().iter().enumerate() {
            self.desired[i] = d.unwrap_or([f64::NAN; 3]);
        }
        Ok(())
    }

    /// Copy every agent's solve into the outputs and the metrics.
    fn outputs_after_solve(&mut self) {
        let n = self.n();
        let Some(c) = self.control.as_ref() else {
            return;
        };
        c.record_solves(&mut self.metrics);
        let f = c.formation();
        for i in 0..n {
            let rep = f.report(i);
            self.commands[i] = c.command(i);
            self.windows[i] = rep.map_or(0, |r| r.window as i32);
            self.costs[i] = rep.map_or(0.0, |r| r.cost);
            self.elapsed[i] = rep.map_or(0.0, |r| r.elapsed.as_secs_f64());
            self.feasible[i] = rep.is_some_and(|r| r.feasible);
            self.failed[i] = f.failed(i);
        }
    }

    /// Update the fault outputs and keep the sample for a saved FMU state.
    fn log_sample(
        &mut self,
        t: f64,
        lead: f64,
        observe: bool,
        solve: bool,
        states: Vec<[f64; 10]>,
        contacts: Vec<Vec<[f64; 4]>>,
    ) {
        if let Some(c) = self.control.as_ref() {
            for i in 0..self.n() {
                self.faults[i] = c.formation().faults(i).bits() as i32;
            }
        }
        if observe && self.history {
            self.log.push(Sample {
                t,
                states,
                contacts,
                solved: solve,
                lead,
            });
        } else if observe {
            self.unrecorded += 1;
        }
    }

    fn summary(&self) -> Summary {
        self.metrics.summary()
    }

    fn control_period(&self) -> f64 {
        self.scenario.simulation.control_period
    }
}

/// Give every vehicle its sample at `t` for a command that applies `lead`
/// seconds later.
fn observe_all(
    c: &mut Controller,
    t: f64,
    lead: f64,
    states: &[[f64; 10]],
    contacts: &[Vec<[f64; 4]>],
) -> Result<(), FmiError> {
    let mut obs = Vec::with_capacity(SONAR_SLOTS);
    for (i, x) in states.iter().enumerate() {
        obs.clear();
        obs.extend(contacts[i].iter().map(|c| Observation {
            position: [c[0], c[1], c[2]],
            radius: c[3],
        }));
        c.observe(i, t, vehicle_state(x), &obs, lead).map_err(err)?;
    }
    Ok(())
}

impl Fmi2Model for AuvFormationController {
    const MODEL_IDENTIFIER: &'static str = "AuvFormationController";

    fn direct_feedthrough() -> bool {
        false
    }

    fn info() -> ModelInfo {
        model_info(
            "AuvFormationController",
            "Distributed MPC of an AUV formation (leader–follower, adaptive prediction window, MLoTFWA optimizer) with moving-obstacle avoidance",
        )
    }

    fn variables(t: &mut VariableTable<Self>) {
        t.string("scenario", |m| m.scenario_path.clone())
            .parameter_string(DEFAULT_SCENARIO, |m, v| m.scenario_path = v.to_string())
            .describe("Scenario file (TOML); relative paths are resolved in the FMU's resources/");
        t.integer("seed", |m| m.seed)
            .parameter_integer(-1, |m, v| m.seed = v)
            .range(-1.0, f64::from(i32::MAX))
            .describe("Master seed of the optimizers' streams (−1: the scenario's)");
        t.string("optimizer", |m| m.optimizer.clone())
            .parameter_string("", |m, v| m.optimizer = v.to_string())
            .describe("Optimizer: mlotfwa, fwa, lotfwa, pso or gwo (empty: the scenario's)");
        t.string("window", |m| m.window.clone())
            .parameter_string("", |m, v| m.window = v.to_string())
            .describe(
                "Prediction window: `adaptive`, a fixed P in 1..12, or empty (the scenario's)",
            );
        t.integer("threads", |m| m.threads)
            .parameter_integer(0, |m, v| m.threads = v)
            .range(0.0, 64.0)
            .describe("Threads for the agents' solves (0: the scenario's; results are identical)");
        t.real("duration", "s", |m| m.duration)
            .parameter_real(0.0, |m, v| m.duration = v)
            .range(0.0, 1e6)
            .describe("Run length reported in run.duration/run.steps (0: the scenario's)");
        t.real("weights.g1", "1", |m| m.g1)
            .parameter_real(-1.0, |m, v| m.g1 = v)
            .range(-1.0, 1e6)
            .describe("Danger-zone avoidance gain g1 (negative: the scenario's)");
        t.real("weights.g2", "1", |m| m.g2)
            .parameter_real(-1.0, |m, v| m.g2 = v)
            .range(-1.0, 1e6)
            .describe("Warning-zone avoidance gain g2 (negative: the scenario's)");
        t.integer("vehicles.count", |m| m.n() as i32)
            .output()
            .describe("Vehicles in the scenario (blocks auv[1..count] are in use)");
        t.real("run.control_period", "s", |m| m.control_period())
            .output()
            .describe("Control period T: the controller samples at k·T");
        t.real("run.duration", "s", |m| m.scenario.simulation.duration)
            .output()
            .describe("Run length of the scenario (or of `duration`)");
        t.integer("run.steps", |m| {
            (m.scenario.simulation.duration / m.control_period()).round() as i32
        })
        .output()
        .describe("Control periods of the run, round(duration / T)");
        t.boolean("mission.complete", |m| m.mission_complete)
            .input_boolean(false, |m, v| m.mission_complete = v)
            .describe("From the plant: the run ends at the goal (the final record then keeps the agents' last observation, as simulate)");
        for i in 0..MAX_VEHICLES {
            let a = auv(i);
            for (c, (name, unit, text)) in ETA_NAMES.iter().chain(NU_NAMES.iter()).enumerate() {
                t.real(format!("{a}.{name}"), unit, move |m| m.states[i][c])
                    .input_real(0.0, move |m, v| m.states[i][c] = v)
                    .range(-1e7, 1e7)
                    .describe(format!("{text} (measured)"));
            }
            t.integer(format!("{a}.sonar.count"), move |m| m.sonar_count[i])
                .input_integer(0, move |m, v| m.sonar_count[i] = v)
                .range(0.0, SONAR_SLOTS as f64)
                .describe("Sonar contacts in use (slots sonar[1..count])");
            for k in 0..SONAR_SLOTS {
                for (c, (name, text)) in SONAR_NAMES.iter().enumerate() {
                    t.real(format!("{a}.sonar[{}].{name}", k + 1), "m", move |m| {
                        m.sonar[i][k][c]
                    })
                    .input_real(0.0, move |m, v| m.sonar[i][k][c] = v)
                    .range(-1e7, 1e7)
                    .describe(*text);
                }
            }
        }
        for i in 0..MAX_VEHICLES {
            let a = auv(i);
            for (c, (name, unit, text)) in COMMAND_NAMES.iter().enumerate() {
                t.real(format!("{a}.{name}"), unit, move |m| m.commands[i][c])
                    .output()
                    .describe(format!("{text}, computed at the last sample and held"));
            }
            for (c, x) in ["x", "y", "z"].iter().enumerate() {
                t.real(format!("{a}.desired.{x}"), "m", move |m| m.desired[i][c])
                    .output()
                    .describe(format!(
                        "Desired position {x} at the last sample (NaN if undefined)"
                    ));
            }
            t.integer(format!("{a}.window"), move |m| m.windows[i])
                .output()
                .describe("Prediction window P of the last solve");
            t.real(format!("{a}.cost"), "1", move |m| m.costs[i])
                .output()
                .describe("Best cost J of the last solve");
            t.real(format!("{a}.compute_time"), "s", move |m| m.elapsed[i])
                .output()
                .describe("Wall time of the last solve");
            t.boolean(format!("{a}.feasible"), move |m| m.feasible[i])
                .output()
                .describe("The last plan satisfies the danger-zone constraint");
            t.boolean(format!("{a}.solve_failed"), move |m| m.failed[i])
                .output()
                .describe("The last solve failed (the previous command is held)");
            t.real(format!("{a}.metrics.path_length"), "m", move |m| {
                m.summary().path_length.get(i).copied().unwrap_or(0.0)
            })
            .output()
            .describe("Path length so far (sampled at k·T)");
            t.real(format!("{a}.metrics.tc_mean"), "1", move |m| {
                m.summary()
                    .tc_mean_per_vehicle
                    .get(i)
                    .copied()
                    .unwrap_or(0.0)
            })
            .output()
            .describe("Mean duty cycle T_CPU/T of this vehicle's solves");
            t.real(format!("{a}.metrics.tc_max"), "1", move |m| {
                m.summary()
                    .tc_max_per_vehicle
                    .get(i)
                    .copied()
                    .unwrap_or(0.0)
            })
            .output()
            .describe("Largest duty cycle of this vehicle's solves");
        }
        t.real("metrics.iae", "m", |m| m.summary().iae)
            .output()
            .describe("IAE: mean position error per vehicle and sample");
        t.real("metrics.gs", "deg", |m| m.summary().gs)
            .output()
            .describe("GS: mean |Δθ| + |Δψ| per vehicle and sample");
        t.real("metrics.vc", "1", |m| m.summary().vc)
            .output()
            .describe("VC: mean ‖ν_i − ν_leader‖² per vehicle and sample (SI)");
        t.real("metrics.tc_mean", "1", |m| m.summary().tc_mean)
            .output()
            .describe("Mean duty cycle T_CPU/T over all solves (the solving thread's CPU time)");
        t.real("metrics.tc_max", "1", |m| m.summary().tc_max)
            .output()
            .describe("Largest duty cycle T_CPU/T of any solve");
        t.real("metrics.goal_error", "m", |m| m.summary().goal_error)
            .output()
            .describe("Leader's distance to the goal at the last sample");
        t.real("metrics.time_to_goal", "s", |m| m.summary().time_to_goal)
            .output()
            .describe("First sample time the leader was within the goal tolerance (the run length if never)");
        t.boolean("metrics.goal_reached", |m| m.summary().goal_reached)
            .output()
            .describe("The leader reached the goal");
        t.real("metrics.mean_window", "1", |m| m.summary().mean_window)
            .output()
            .describe("Mean prediction window over all solves");
        t.integer("metrics.steps", |m| {
            i32::try_from(m.summary().steps).unwrap_or(i32::MAX)
        })
        .output()
        .describe("Samples recorded (periods, including the final one after fmi2Terminate)");
        t.real("metrics.duration", "s", |m| m.summary().duration)
            .output()
            .describe("Time of the last recorded sample");
        t.integer("metrics.infeasible_solves", |m| {
            i32::try_from(m.summary().infeasible_solves).unwrap_or(i32::MAX)
        })
        .output()
        .describe("Solves whose plan violated the (inflated) danger constraint");
        t.integer("metrics.failed_solves", |m| {
            i32::try_from(m.summary().failed_solves).unwrap_or(i32::MAX)
        })
        .output()
        .describe("Solves that failed (command held)");
        t.boolean("fmu_state.history", |m| m.history)
            .parameter_boolean(true, |m, v| m.history = v)
            .describe("Keep the samples for fmi2GetFMUstate (restoring replays them); false: flat memory over any run length, and the FMU state cannot be saved once the controller has sampled");
        for i in 0..MAX_VEHICLES {
            t.integer(format!("{}.faults", auv(i)), move |m| m.faults[i])
                .output()
                .describe("Fault bits at the last sample: 1 broadcast lost, 2 leader lost (holding station), 4 actuator (motion does not follow the command), 8 solve failed, 16 input rejected, 32 avoiding a stale neighbour; 0 = none");
        }
        t.boolean("delay_compensation", |m| m.compensate)
            .parameter_boolean(false, |m, v| m.compensate = v)
            .describe("The master passes this FMU's outputs to the plant one communication step late (Jacobi stepping: libcosim, ecos, SSP readers): sample the plant one step before each control instant k·T and plan from the state predicted at k·T, so the command reaches the plant on time (the metrics are still recorded at k·T). false: sample at k·T (Gauss–Seidel, controller stepped first)");
        t.real("metrics.tc_wall_mean", "1", |m| m.summary().tc_wall_mean)
            .output()
            .describe("Mean duty cycle by wall time over all solves (includes the time other work held the core)");
        t.real("metrics.tc_wall_max", "1", |m| m.summary().tc_wall_max)
            .output()
            .describe("Largest duty cycle by wall time of any solve");
    }

    fn instantiate(ctx: &InstanceContext) -> Result<Self, FmiError> {
        let s = Scenario::default();
        Ok(AuvFormationController {
            scenario_path: DEFAULT_SCENARIO.into(),
            seed: -1,
            optimizer: String::new(),
            window: String::new(),
            threads: 0,
            duration: 0.0,
            g1: -1.0,
            g2: -1.0,
            history: true,
            compensate: false,
            resource_dir: ctx.resource_dir.clone(),
            states: [[0.0; 10]; MAX_VEHICLES],
            sonar_count: [0; MAX_VEHICLES],
            sonar: [[[0.0; 4]; SONAR_SLOTS]; MAX_VEHICLES],
            mission_complete: false,
            commands: [[0.0; 5]; MAX_VEHICLES],
            desired: [[0.0; 3]; MAX_VEHICLES],
            windows: [0; MAX_VEHICLES],
            costs: [0.0; MAX_VEHICLES],
            elapsed: [0.0; MAX_VEHICLES],
            feasible: [false; MAX_VEHICLES],
            failed: [false; MAX_VEHICLES],
            faults: [0; MAX_VEHICLES],
            metrics: MetricsAccumulator::for_scenario(&s),
            scenario: s,
            k_next: 0,
            k_rec: 0,
            pending_leader: None,
            time: 0.0,
            finalized: false,
            log: Vec::new(),
            unrecorded: 0,
            control: None,
        })
    }

    fn enter_initialization_mode(&mut self, e: &Experiment) -> Result<(), FmiError> {
        self.build(e.start_time)
    }

    fn exit_initialization_mode(&mut self, e: &Experiment) -> Result<(), FmiError> {
        self.build(e.start_time)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError> {
        let tp = self.control_period();
        if h > tp * (1.0 + 1e-9) {
            return Err(FmiError::error(format!(
                "communication step {h} s is longer than the control period {tp} s"
            )));
        }
        let tol = 1e-9 * (1.0 + t.abs());
        if self.compensate {
            let tr = self.k_rec as f64 * tp;
            if t + tol >= tr {
                self.record(tr, self.pending_leader)?;
                self.k_rec += 1;
            }
            let tk = self.k_next as f64 * tp;
            let first = self.control.as_ref().is_some_and(|c| {
                c.formation()
                    .agents()
                    .first()
                    .is_some_and(|a| a.observed_at().is_none())
            });
            if t + h + tol >= tk {
                // the lead in whole nanoseconds and the sample time from it:
                // masters whose times differ in the last bits (libcosim's are
                // integer nanoseconds, others sum steps) sample alike
                let lead = (((tk - t) * 1e9).round() / 1e9).clamp(0.0, tp);
                self.sample_ahead(tk - lead, lead)?;
                self.k_next += 1;
            } else if first {
                // the start's own period: planned now, its command one
                // step late (there is no earlier step to sample in)
                self.sample_ahead(t, 0.0)?;
            }
        } else {
            let tk = self.k_next as f64 * tp;
            if t + tol >= tk {
                self.sample(tk, true, true)?;
                self.k_next += 1;
            }
        }
        self.time = t + h;
        Ok(())
    }

    fn terminate(&mut self) -> Result<(), FmiError> {
        if self.compensate {
            let tr = self.k_rec as f64 * self.control_period();
            if !self.finalized && (self.time - tr).abs() <= 1e-9 * (1.0 + tr.abs()) {
                self.record(tr, self.pending_leader)?;
                self.finalized = true;
            }
            return Ok(());
        }
        let tk = self.k_next as f64 * self.control_period();
        if !self.finalized && (self.time - tk).abs() <= 1e-9 * (1.0 + tk.abs()) {
            let observe = !self.mission_complete;
            self.sample(tk, observe, false)?;
            self.finalized = true;
        }
        Ok(())
    }

    fn save_state(&self) -> Result<Vec<u8>, FmiError> {
        if self.unrecorded > 0 {
            return Err(FmiError::error(
                "the FMU state cannot be saved: parameter `fmu_state.history` is false and the controller has sampled",
            ));
        }
        encode_state(self)
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), FmiError> {
        let mut m: AuvFormationController = decode_state(bytes)?;
        let s = &m.scenario;
        let mut c = Controller::new(s, s.seed).map_err(err)?;
        for smp in &m.log {
            observe_all(&mut c, smp.t, smp.lead, &smp.states, &smp.contacts)?;
            if smp.solved {
                c.solve(smp.t + smp.lead);
            }
        }
        m.control = Some(c);
        *self = m;
        Ok(())
    }
}
