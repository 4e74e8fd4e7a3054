//! `AuvFormationPlant`: the vehicles and their ocean ([`crate::plant::Ocean`])
//! as an FMI 2.0 Co-Simulation FMU.
//!
//! Inputs: each vehicle's body-acceleration command (held over the step).
//! Outputs: pose, body velocity, thrusts and rudder angles, the sonar
//! contacts in [`SONAR_SLOTS`] slots per vehicle (count + centre and radius),
//! the ground-truth obstacles, the safety metrics of [`crate::metrics`]
//! (checked on the ground truth at every plant step, as in
//! `auv-formation simulate`) and the stop-at-goal flag.
//!
//! `fmi2DoStep(t, h)` applies the commands and advances the ocean in
//! `n = max(1, round(h / plant_step))` equal steps of `h / n` — the same
//! calls as [`crate::control::closed_loop::run`] makes for one control
//! period — checking the danger zones after each.
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698, Section 4.1.
//! * `docs/fmu.md` (variables, wiring, timing).

use super::common::{
    auv, load_scenario, model_info, seed_of, COMMAND_NAMES, DEFAULT_SCENARIO, ETA_NAMES,
    MAX_OBSTACLES, MAX_VEHICLES, NU_NAMES, SONAR_NAMES, SONAR_SLOTS,
};
use crate::config::CurrentKind;
use crate::config::Scenario;
use crate::fmi2::{
    decode_state, encode_state, Experiment, Fmi2Model, FmiError, InstanceContext, ModelInfo,
    VariableTable,
};
use crate::geom::dist;
use crate::metrics::{MetricsAccumulator, Summary};
use crate::plant::{Contact, Ocean, VehicleState};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Seconds the leader must stay within the goal tolerance before
/// `mission.complete` (as `auv-formation simulate`).
pub const GOAL_HOLD: f64 = 10.0;

/// Relative tolerance of step lengths: masters on integer time (libcosim)
/// pass h as a difference of nanosecond time points, which varies in the
/// last bits, so steps this close count as the same step, and a hold of
/// such steps this close to `GOAL_HOLD` as complete.
const STEP_REL_TOL: f64 = 1e-9;

/// The plant FMU model (its whole state is one serde value).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct AuvFormationPlant {
    scenario_path: String,
    seed: i32,
    current_enabled: bool,
    resource_dir: Option<PathBuf>,
    commands: [[f64; 5]; MAX_VEHICLES],
    #[serde(with = "super::common::scenario_toml")]
    scenario: Scenario,
    ocean: Ocean,
    metrics: MetricsAccumulator,
    sonar: Vec<Vec<[f64; 4]>>,
    settled: u64,
    last_h: f64,
    #[serde(skip)]
    scratch: Vec<Contact>,
    #[serde(skip)]
    warnings: Vec<String>,
}

fn accumulator(s: &Scenario) -> MetricsAccumulator {
    MetricsAccumulator::new(
        s.vehicles.len(),
        s.leader_index(),
        s.obstacles.len(),
        s.simulation.control_period,
        (s.zones.obstacle_danger, s.zones.vehicle_danger),
        s.goal.position,
        s.goal.tolerance,
    )
}

impl AuvFormationPlant {
    fn build(&mut self, start_time: f64, from_file: bool) -> Result<(), FmiError> {
        let mut s = if from_file {
            load_scenario(&self.scenario_path, self.resource_dir.as_deref())?
        } else {
            Scenario::default()
        };
        s.seed = seed_of(self.seed, s.seed);
        if !self.current_enabled {
            s.current.kind = CurrentKind::None;
        }
        s.validate()
            .map_err(|e| FmiError::error(format!("scenario: {e}")))?;
        let mut ocean = Ocean::new(&s)?;
        if start_time != 0.0 {
            ocean = ocean.with_start_time(start_time)?;
        }
        self.metrics = accumulator(&s);
        self.ocean = ocean;
        self.scenario = s;
        self.settled = 0;
        self.last_h = 0.0;
        self.refresh_sonar();
        Ok(())
    }

    fn refresh_sonar(&mut self) {
        let n = self.ocean.n_vehicles();
        self.sonar.resize(n, Vec::new());
        for i in 0..n {
            let slots = &mut self.sonar[i];
            slots.clear();
            if self.ocean.sonar_contacts(i, &mut self.scratch).is_ok() {
                for c in self.scratch.iter().take(SONAR_SLOTS) {
                    slots.push([c.position[0], c.position[1], c.position[2], c.radius]);
                }
            }
        }
    }

    fn record_safety(&mut self, h: f64) {
        let truth: Vec<([f64; 3], f64)> = self
            .ocean
            .obstacles()
            .iter()
            .map(|o| (o.center, o.radius))
            .collect();
        let positions: Vec<[f64; 3]> = self
            .ocean
            .vehicles()
            .iter()
            .map(|v| [v.eta[0], v.eta[1], v.eta[2]])
            .collect();
        self.metrics.record_safety(h, &positions, &truth);
    }

    fn vehicle(&self, i: usize) -> Option<&VehicleState> {
        self.ocean.get_vehicle(i)
    }

    fn slot(&self, i: usize, k: usize, c: usize) -> f64 {
        self.sonar
            .get(i)
            .and_then(|s| s.get(k))
            .map_or(0.0, |v| v[c])
    }

    fn obstacle(&self, l: usize, c: usize) -> f64 {
        self.ocean.obstacles().get(l).map_or(0.0, |o| match c {
            0..=2 => o.center[c],
            _ => o.radius,
        })
    }

    fn summary(&self) -> Summary {
        self.metrics.summary()
    }

    fn at_goal(&self) -> bool {
        let l = self.scenario.leader_index();
        self.vehicle(l).is_some_and(|v| {
            let g = self.scenario.goal.position;
            let d = dist([v.eta[0], v.eta[1], v.eta[2]], g);
            d <= self.scenario.goal.tolerance
        })
    }
}

impl Fmi2Model for AuvFormationPlant {
    const MODEL_IDENTIFIER: &'static str = "AuvFormationPlant";

    fn direct_feedthrough() -> bool {
        false
    }

    fn info() -> ModelInfo {
        model_info(
            "AuvFormationPlant",
            "AUVs (5-DOF rigid-body plant, actuators, inner loop), moving spherical obstacles, ocean current and forward sonar",
        )
    }

    fn variables(t: &mut VariableTable<Self>) {
        t.string("scenario", |m| m.scenario_path.clone())
            .parameter_string(DEFAULT_SCENARIO, |m, v| m.scenario_path = v.to_string())
            .describe("Scenario file (TOML); relative paths are resolved in the FMU's resources/");
        t.integer("seed", |m| m.seed)
            .parameter_integer(-1, |m, v| m.seed = v)
            .range(-1.0, f64::from(i32::MAX))
            .describe("Seed of the current and obstacle motion (−1: the scenario's)");
        t.boolean("current.enabled", |m| m.current_enabled)
            .parameter_boolean(true, |m, v| m.current_enabled = v)
            .describe("Whether the scenario's ocean current acts (false: no current)");
        t.integer("vehicles.count", |m| m.ocean.n_vehicles() as i32)
            .output()
            .describe("Vehicles in the scenario (blocks auv[1..count] are in use)");
        t.integer("obstacles.count", |m| m.ocean.obstacles().len() as i32)
            .output()
            .describe("Obstacles in the scenario (blocks obstacle[1..count] are in use)");
        t.integer("mission.leader", |m| m.scenario.leader_index() as i32 + 1)
            .output()
            .describe("Index of the leader's auv[] block");
        for i in 0..MAX_VEHICLES {
            let a = auv(i);
            for (c, (name, unit, text)) in COMMAND_NAMES.iter().enumerate() {
                t.real(format!("{a}.{name}"), unit, move |m| m.commands[i][c])
                    .input_real(0.0, move |m, v| m.commands[i][c] = v)
                    .range(-1000.0, 1000.0)
                    .describe(format!(
                        "{text}, held over the step (saturated by the plant's limits)"
                    ));
            }
        }
        for i in 0..MAX_VEHICLES {
            let a = auv(i);
            for (c, (name, unit, text)) in ETA_NAMES.iter().enumerate() {
                t.real(format!("{a}.{name}"), unit, move |m| {
                    m.vehicle(i).map_or(0.0, |v| v.eta[c])
                })
                .output()
                .describe(*text);
            }
            for (c, (name, unit, text)) in NU_NAMES.iter().enumerate() {
                t.real(format!("{a}.{name}"), unit, move |m| {
                    m.vehicle(i).map_or(0.0, |v| v.nu[c])
                })
                .output()
                .describe(*text);
            }
            for (c, name) in ["surge", "sway", "heave"].iter().enumerate() {
                t.real(format!("{a}.thrust.{name}"), "N", move |m| {
                    m.vehicle(i).map_or(0.0, |v| v.thrusts[c])
                })
                .output()
                .describe(format!("Thrust, {name}"));
            }
            for (c, name) in ["horizontal", "vertical"].iter().enumerate() {
                t.real(format!("{a}.rudder.{name}"), "rad", move |m| {
                    m.vehicle(i).map_or(0.0, |v| v.rudders[c])
                })
                .output()
                .describe(format!("Rudder angle, {name}"));
            }
            t.integer(format!("{a}.sonar.count"), move |m| {
                m.sonar.get(i).map_or(0, |s| s.len() as i32)
            })
            .output()
            .describe("Sonar contacts now (slots sonar[1..count] are in use)");
            for k in 0..SONAR_SLOTS {
                for (c, (name, text)) in SONAR_NAMES.iter().enumerate() {
                    t.real(format!("{a}.sonar[{}].{name}", k + 1), "m", move |m| {
                        m.slot(i, k, c)
                    })
                    .output()
                    .describe(*text);
                }
            }
        }
        for l in 0..MAX_OBSTACLES {
            for (c, (name, text)) in SONAR_NAMES.iter().enumerate() {
                t.real(format!("obstacle[{}].{name}", l + 1), "m", move |m| {
                    m.obstacle(l, c)
                })
                .output()
                .describe(format!(
                    "Ground truth (for metrics only): obstacle {}",
                    text.to_lowercase()
                ));
            }
            t.real(format!("obstacle[{}].min_margin", l + 1), "m", move |m| {
                m.summary()
                    .min_obstacle_margin
                    .get(l)
                    .copied()
                    .unwrap_or(0.0)
            })
            .output()
            .describe(
                "Smallest distance of any vehicle to this obstacle's danger-zone boundary so far",
            );
        }
        t.integer("metrics.danger_entries", |m| {
            i32::try_from(m.summary().danger_entries).unwrap_or(i32::MAX)
        })
        .output()
        .describe(
            "Danger-zone entries (obstacles and vehicles) so far, checked at every plant step",
        );
        t.real("metrics.danger_time", "s", |m| m.summary().danger_time)
            .output()
            .describe("Time spent inside danger zones, summed over pairs");
        t.real("metrics.min_separation", "m", |m| {
            m.summary().min_separation
        })
        .output()
        .describe("Smallest distance between two vehicles so far");
        t.real("metrics.min_danger_margin", "m", |m| {
            m.summary().min_danger_margin
        })
        .output()
        .describe("Smallest distance to any danger-zone boundary so far (negative inside)");
        t.boolean("mission.at_goal", |m| m.at_goal())
            .output()
            .describe("The leader is within the goal tolerance");
        t.boolean("mission.complete", |m| {
            // steps a few ulps short of h add up short of the hold
            m.scenario.simulation.stop_at_goal
                && m.settled as f64 * m.last_h >= GOAL_HOLD * (1.0 - STEP_REL_TOL)
        })
        .output()
        .describe("The leader has been at the goal for 10 s at the ends of consecutive steps (only if the scenario stops at the goal): the run may end");
        t.real("current.speed", "m/s", |m| {
            m.ocean.current_speed_direction().0
        })
        .output()
        .describe("Current speed now (ground truth)");
        t.real("current.direction", "rad", |m| {
            m.ocean.current_speed_direction().1
        })
        .output()
        .describe("Direction the current flows toward now, from +x toward +y");
        t.real("zones.obstacle_danger", "m", |m| {
            m.scenario.zones.obstacle_danger
        })
        .output()
        .describe("Danger-zone distance R_danger beyond an obstacle's radius (from the scenario)");
        t.real("zones.vehicle_danger", "m", |m| {
            m.scenario.zones.vehicle_danger
        })
        .output()
        .describe("Danger-zone distance between two vehicles (from the scenario)");
        for i in 0..MAX_VEHICLES {
            t.string(format!("{}.name", auv(i)), move |m| {
                m.scenario
                    .vehicles
                    .get(i)
                    .map_or(String::new(), |v| v.name.clone())
            })
            .output()
            .describe("The vehicle's name in the scenario (empty if unused)");
        }
    }

    fn instantiate(ctx: &InstanceContext) -> Result<Self, FmiError> {
        let s = Scenario::default();
        let mut m = AuvFormationPlant {
            scenario_path: DEFAULT_SCENARIO.into(),
            seed: -1,
            current_enabled: true,
            resource_dir: ctx.resource_dir.clone(),
            commands: [[0.0; 5]; MAX_VEHICLES],
            metrics: accumulator(&s),
            ocean: Ocean::new(&s)?,
            scenario: s,
            sonar: Vec::new(),
            settled: 0,
            last_h: 0.0,
            scratch: Vec::with_capacity(SONAR_SLOTS),
            warnings: Vec::new(),
        };
        m.refresh_sonar();
        Ok(m)
    }

    fn enter_initialization_mode(&mut self, e: &Experiment) -> Result<(), FmiError> {
        self.build(e.start_time, true)
    }

    fn exit_initialization_mode(&mut self, e: &Experiment) -> Result<(), FmiError> {
        self.build(e.start_time, true)?;
        self.record_safety(0.0);
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), FmiError> {
        let dt = self.scenario.simulation.plant_step;
        let ratio = h / dt;
        if ratio > 1e7 {
            return Err(FmiError::error(format!(
                "step {h} s needs more than 1e7 plant steps of {dt} s"
            )));
        }
        let sub = (ratio.round() as usize).max(1);
        let hs = h / sub as f64;
        for i in 0..self.ocean.n_vehicles() {
            self.ocean.set_command(i, self.commands[i])?;
        }
        for _ in 0..sub {
            self.ocean.advance(hs)?;
            self.record_safety(hs);
        }
        self.refresh_sonar();
        if self.at_goal() {
            if (self.last_h - h).abs() > STEP_REL_TOL * h {
                self.settled = 0;
            }
            self.settled += 1;
        } else {
            self.settled = 0;
        }
        self.last_h = h;
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    fn save_state(&self) -> Result<Vec<u8>, FmiError> {
        encode_state(self)
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), FmiError> {
        let mut m: AuvFormationPlant = decode_state(bytes)?;
        m.scratch = Vec::with_capacity(SONAR_SLOTS);
        *self = m;
        Ok(())
    }
}
