//! The scenario file: one TOML document describing the world (vehicles,
//! obstacles, current, sonar, zones), the plant, the controller and the
//! optimizer, with every field defaulting to the paper's value (Tables 3–5 and
//! Section 4.1; `docs/plant.md` and `docs/method.md` explain them) and
//! validated on load.
//!
//! Unknown keys are rejected, and every invalid value produces an
//! [`Error::Config`] naming the field by its dotted path
//! (`vehicles[2].position`, `obstacles[0].radius`, …) and the reason.
//! Conventions: earth frame x east/forward, y, z **up** (depth is negative, as
//! in the paper's Table 3); angles in the file are in degrees (`_deg`
//! suffix), everything else SI.

pub mod control;
pub mod faults;
pub mod optimizer;
pub mod plant;
mod validate;
mod world;

pub use control::ControlConfig;
pub use faults::FaultsConfig;
pub use optimizer::OptimizerConfig;
pub use plant::PlantConfig;
pub use validate::Check;
pub use world::*;

use crate::geom::dist;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A whole scenario. `Scenario::default()` is the paper's set-up; the file
/// `scenarios/paper.toml` spells the same values out.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// Master seed: current, obstacle motion and optimizer streams derive from it.
    pub seed: u64,
    /// Run length and time steps.
    pub simulation: SimulationConfig,
    /// Where the leader goes.
    pub goal: GoalConfig,
    /// Velocity and acceleration limits per role (Table 5).
    pub limits: RoleLimits,
    /// The vehicles: exactly one leader, any number of followers (Table 3).
    pub vehicles: Vec<VehicleConfig>,
    /// Spherical obstacles and their motion (Table 4).
    pub obstacles: Vec<ObstacleConfig>,
    /// The ocean current, unknown to the controller.
    pub current: CurrentConfig,
    /// The forward sonar of every vehicle (Eq. 6).
    pub sonar: SonarConfig,
    /// Warning and danger zones around obstacles and vehicles.
    pub zones: ZonesConfig,
    /// The rigid-body plant, its actuators and inner loop.
    pub plant: PlantConfig,
    /// The DMPC controller (cost weights, feedback compensation, window).
    pub controller: ControlConfig,
    /// The optimizer every vehicle's DMPC uses (algorithm and budget).
    pub optimizer: OptimizerConfig,
    /// Opt-in fault injection (none by default).
    #[serde(skip_serializing_if = "FaultsConfig::is_empty")]
    pub faults: FaultsConfig,
}

impl Default for Scenario {
    fn default() -> Self {
        Scenario {
            seed: 1,
            simulation: SimulationConfig::default(),
            goal: GoalConfig::default(),
            limits: RoleLimits::default(),
            vehicles: world::paper_vehicles(),
            obstacles: world::paper_obstacles(),
            current: CurrentConfig::default(),
            sonar: SonarConfig::default(),
            zones: ZonesConfig::default(),
            plant: PlantConfig::default(),
            controller: ControlConfig::default(),
            optimizer: OptimizerConfig::default(),
            faults: FaultsConfig::default(),
        }
    }
}

impl Scenario {
    /// The paper's scenario (same as `Default`).
    pub fn paper() -> Self {
        Self::default()
    }

    /// Parse and validate a scenario from TOML text.
    ///
    /// # Errors
    /// [`Error::Parse`] for syntax errors, unknown keys and wrong types;
    /// [`Error::Config`] for values that parse but are invalid.
    pub fn from_toml_str(text: &str) -> Result<Self> {
        let s: Scenario = toml::from_str(text).map_err(|e| Error::Parse {
            path: None,
            message: e.to_string(),
        })?;
        s.validate()?;
        Ok(s)
    }

    /// Read, parse and validate a scenario file.
    ///
    /// # Errors
    /// [`Error::Io`] when the file cannot be read, otherwise as
    /// [`Scenario::from_toml_str`] (with the path in parse errors).
    pub fn load(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let s: Scenario = toml::from_str(&text).map_err(|e| Error::Parse {
            path: Some(path.to_path_buf()),
            message: e.to_string(),
        })?;
        s.validate()?;
        Ok(s)
    }

    /// The scenario as TOML text, every field written out.
    ///
    /// # Errors
    /// [`Error::InvalidState`] if serialization fails (it does not for a
    /// validated scenario).
    pub fn to_toml_string(&self) -> Result<String> {
        toml::to_string(self).map_err(|e| Error::InvalidState(format!("cannot write TOML: {e}")))
    }

    /// Check every field and the relations between them.
    ///
    /// # Errors
    /// The first invalid field found, as [`Error::Config`].
    pub fn validate(&self) -> Result<()> {
        self.simulation.validate()?;
        self.goal.validate()?;
        self.limits.leader.validate("limits.leader")?;
        self.limits.follower.validate("limits.follower")?;
        self.current.validate()?;
        self.sonar.validate()?;
        self.zones.validate()?;
        self.plant.validate()?;
        self.controller.validate()?;
        self.optimizer.validate()?;
        self.faults.validate(self.vehicles.len())?;
        if self.vehicles.is_empty() {
            return Err(Error::config(
                "vehicles",
                "no vehicles: at least a leader is needed",
            ));
        }
        for (i, v) in self.vehicles.iter().enumerate() {
            v.validate(&format!("vehicles[{i}]"))?;
        }
        let leaders: Vec<usize> = self
            .vehicles
            .iter()
            .enumerate()
            .filter(|(_, v)| v.role == Role::Leader)
            .map(|(i, _)| i)
            .collect();
        match leaders.len() {
            0 => {
                return Err(Error::config(
                    "vehicles",
                    "no leader: exactly one vehicle needs role = \"leader\"",
                ))
            }
            1 => {}
            _ => {
                return Err(Error::config(
                    format!("vehicles[{}].role", leaders[1]),
                    format!(
                        "a second leader (vehicles[{}] is already the leader)",
                        leaders[0]
                    ),
                ))
            }
        }
        let leader = &self.vehicles[leaders[0]];
        if leader.offset != [0.0; 3] {
            return Err(Error::config(
                format!("vehicles[{}].offset", leaders[0]),
                "the leader's formation offset must be [0, 0, 0]",
            ));
        }
        for i in 0..self.vehicles.len() {
            for j in 0..i {
                if self.vehicles[i].name == self.vehicles[j].name {
                    return Err(Error::config(
                        format!("vehicles[{i}].name"),
                        format!(
                            "`{}` is already the name of vehicles[{j}]",
                            self.vehicles[i].name
                        ),
                    ));
                }
                let d = dist(self.vehicles[i].position, self.vehicles[j].position);
                if d <= self.zones.vehicle_danger {
                    return Err(Error::config(
                        format!("vehicles[{i}].position"),
                        format!(
                            "starts {d:.3} m from vehicles[{j}], inside its danger zone ({} m): start positions overlap",
                            self.zones.vehicle_danger
                        ),
                    ));
                }
            }
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            o.validate(&format!("obstacles[{i}]"))?;
            for (j, v) in self.vehicles.iter().enumerate() {
                let d = dist(v.position, o.center);
                let danger = o.sphere().danger_radius(self.zones.obstacle_danger);
                if d <= danger {
                    return Err(Error::config(
                        format!("vehicles[{j}].position"),
                        format!(
                            "starts {d:.3} m from the centre of obstacles[{i}], inside its danger zone ({danger} m)"
                        ),
                    ));
                }
            }
        }
        if dist(leader.position, self.goal.position) <= self.goal.tolerance {
            return Err(Error::config(
                "goal.position",
                "the leader already starts at the goal",
            ));
        }
        Ok(())
    }

    /// Index of the leader in [`Scenario::vehicles`] (validated scenarios have one).
    pub fn leader_index(&self) -> usize {
        self.vehicles
            .iter()
            .position(|v| v.role == Role::Leader)
            .unwrap_or(0)
    }

    /// The velocity and acceleration limits that apply to vehicle `i`
    /// (its own override, else its role's).
    pub fn limits_of(&self, i: usize) -> &VehicleLimits {
        let v = &self.vehicles[i];
        v.limits.as_ref().unwrap_or(match v.role {
            Role::Leader => &self.limits.leader,
            Role::Follower => &self.limits.follower,
        })
    }

    /// Number of control periods in the run (`duration / control_period`, rounded).
    pub fn control_steps(&self) -> usize {
        (self.simulation.duration / self.simulation.control_period).round() as usize
    }
}
