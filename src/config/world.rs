//! The world sections of the scenario: simulation timing, goal, vehicles and
//! their limits (Tables 3 and 5), obstacles (Table 4), current, sonar (Eq. 6)
//! and zones (Section 2).

use super::validate::{range, range_with_zero, vec3, Check};
use crate::geom::Sphere;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Run length and time steps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimulationConfig {
    /// Longest run, s (the run may stop earlier at the goal).
    pub duration: f64,
    /// Control period T, s (paper: 0.5).
    pub control_period: f64,
    /// Fixed internal integration step of the plant, s (RK4; default 0.05).
    pub plant_step: f64,
    /// Stop the run once the leader is within `goal.tolerance` of the goal and
    /// the formation has settled.
    pub stop_at_goal: bool,
}

impl Default for SimulationConfig {
    fn default() -> Self {
        SimulationConfig {
            duration: 400.0,
            control_period: 0.5,
            plant_step: 0.05,
            stop_at_goal: true,
        }
    }
}

impl SimulationConfig {
    /// Check the values.
    ///
    /// # Errors
    /// The first invalid field.
    pub fn validate(&self) -> Result<()> {
        self.duration.positive("simulation.duration")?;
        self.control_period.positive("simulation.control_period")?;
        self.plant_step.positive("simulation.plant_step")?;
        if self.plant_step > self.control_period {
            return Err(Error::config(
                "simulation.plant_step",
                format!(
                    "{} s is longer than the control period {} s",
                    self.plant_step, self.control_period
                ),
            ));
        }
        if self.duration < self.control_period {
            return Err(Error::config(
                "simulation.duration",
                "shorter than one control period",
            ));
        }
        Ok(())
    }
}

/// The leader's goal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GoalConfig {
    /// Goal position, m (paper: (250, 0, -100)).
    pub position: [f64; 3],
    /// The goal counts as reached within this distance, m.
    pub tolerance: f64,
    /// Clearance the random walks keep between every obstacle's surface and
    /// the goal's vertical line, m (0: none). An obstacle whose horizontal
    /// distance to the goal is below `radius + obstacle_clearance` has the
    /// inward part of its horizontal velocity mirrored outward, so a drifting
    /// obstacle cannot come to cover the goal and make it unreachable without
    /// entering its danger zone. Default 25 m: the paper's 20 m danger zone
    /// plus 5 m, so the goal always lies at least 5 m outside every danger
    /// zone (the paper's O3 starts 30 m off). Static and constant-velocity
    /// obstacles move as configured.
    pub obstacle_clearance: f64,
}

impl Default for GoalConfig {
    fn default() -> Self {
        GoalConfig {
            position: [250.0, 0.0, -100.0],
            tolerance: 2.0,
            obstacle_clearance: 25.0,
        }
    }
}

impl GoalConfig {
    /// Check the values.
    ///
    /// # Errors
    /// The first invalid field.
    pub fn validate(&self) -> Result<()> {
        vec3("goal.position", self.position)?;
        self.tolerance.positive("goal.tolerance")?;
        self.obstacle_clearance
            .non_negative("goal.obstacle_clearance")?;
        Ok(())
    }
}

/// Leader and follower limits (Table 5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RoleLimits {
    /// Limits of the leader.
    pub leader: VehicleLimits,
    /// Limits of every follower.
    pub follower: VehicleLimits,
}

impl Default for RoleLimits {
    fn default() -> Self {
        RoleLimits {
            leader: VehicleLimits::paper_leader(),
            follower: VehicleLimits::paper_follower(),
        }
    }
}

/// Velocity bounds and acceleration-command bounds of one vehicle (Table 5).
/// Each is a `[min, max]` pair in the body frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VehicleLimits {
    /// Surge speed u, m/s.
    pub surge: [f64; 2],
    /// Sway speed v, m/s.
    pub sway: [f64; 2],
    /// Heave speed w, m/s.
    pub heave: [f64; 2],
    /// Pitch rate q, deg/s.
    pub pitch_rate_deg: [f64; 2],
    /// Yaw rate r, deg/s.
    pub yaw_rate_deg: [f64; 2],
    /// Linear acceleration commands (u̇, v̇, ẇ), m/s².
    pub linear_accel: [f64; 2],
    /// Pitch acceleration command q̇, deg/s².
    pub pitch_accel_deg: [f64; 2],
    /// Yaw acceleration command ṙ, deg/s².
    pub yaw_accel_deg: [f64; 2],
}

impl Default for VehicleLimits {
    fn default() -> Self {
        VehicleLimits::paper_follower()
    }
}

impl VehicleLimits {
    /// Table 5, leader: surge ±1.5, sway ±0.8, heave ±0.8 m/s.
    pub fn paper_leader() -> Self {
        VehicleLimits {
            surge: [-1.5, 1.5],
            sway: [-0.8, 0.8],
            heave: [-0.8, 0.8],
            ..VehicleLimits::paper_follower()
        }
    }

    /// Table 5, followers: surge ±2.5, sway −1…0.8, heave ±1 m/s; all
    /// vehicles: linear accelerations ±0.3 m/s², pitch rate ±5°/s (π/36) and
    /// its input ±5°/s², yaw rate ±20°/s (π/9) and its input ±40°/s² (2π/9).
    pub fn paper_follower() -> Self {
        VehicleLimits {
            surge: [-2.5, 2.5],
            sway: [-1.0, 0.8],
            heave: [-1.0, 1.0],
            pitch_rate_deg: [-5.0, 5.0],
            yaw_rate_deg: [-20.0, 20.0],
            linear_accel: [-0.3, 0.3],
            pitch_accel_deg: [-5.0, 5.0],
            yaw_accel_deg: [-40.0, 40.0],
        }
    }

    /// Velocity bounds (u, v, w, q, r) in SI units (m/s, rad/s): `(min, max)`.
    pub fn velocity_bounds(&self) -> ([f64; 5], [f64; 5]) {
        let d = std::f64::consts::PI / 180.0;
        (
            [
                self.surge[0],
                self.sway[0],
                self.heave[0],
                self.pitch_rate_deg[0] * d,
                self.yaw_rate_deg[0] * d,
            ],
            [
                self.surge[1],
                self.sway[1],
                self.heave[1],
                self.pitch_rate_deg[1] * d,
                self.yaw_rate_deg[1] * d,
            ],
        )
    }

    /// Acceleration-command bounds (u̇, v̇, ẇ, q̇, ṙ) in SI units (m/s², rad/s²).
    pub fn accel_bounds(&self) -> ([f64; 5], [f64; 5]) {
        let d = std::f64::consts::PI / 180.0;
        let a = self.linear_accel;
        (
            [
                a[0],
                a[0],
                a[0],
                self.pitch_accel_deg[0] * d,
                self.yaw_accel_deg[0] * d,
            ],
            [
                a[1],
                a[1],
                a[1],
                self.pitch_accel_deg[1] * d,
                self.yaw_accel_deg[1] * d,
            ],
        )
    }

    /// Check every range (finite, min <= max, containing zero).
    ///
    /// # Errors
    /// The first invalid field, prefixed by `prefix`.
    pub fn validate(&self, prefix: &str) -> Result<()> {
        range_with_zero(&format!("{prefix}.surge"), self.surge)?;
        range_with_zero(&format!("{prefix}.sway"), self.sway)?;
        range_with_zero(&format!("{prefix}.heave"), self.heave)?;
        range_with_zero(&format!("{prefix}.pitch_rate_deg"), self.pitch_rate_deg)?;
        range_with_zero(&format!("{prefix}.yaw_rate_deg"), self.yaw_rate_deg)?;
        range_with_zero(&format!("{prefix}.linear_accel"), self.linear_accel)?;
        range_with_zero(&format!("{prefix}.pitch_accel_deg"), self.pitch_accel_deg)?;
        range_with_zero(&format!("{prefix}.yaw_accel_deg"), self.yaw_accel_deg)?;
        if self.pitch_rate_deg[0] <= -90.0 || self.pitch_rate_deg[1] >= 90.0 {
            return Err(Error::config(
                format!("{prefix}.pitch_rate_deg"),
                "must lie inside (-90, 90) deg/s",
            ));
        }
        Ok(())
    }
}

/// A vehicle's role in the formation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    /// Tracks the reference to the goal.
    Leader,
    /// Tracks the leader's predicted trajectory plus its offset.
    Follower,
}

/// One vehicle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleConfig {
    /// Unique name (used in outputs and FMU variable names).
    pub name: String,
    /// Leader or follower.
    pub role: Role,
    /// Initial position, m.
    pub position: [f64; 3],
    /// Initial pitch θ, deg.
    #[serde(default)]
    pub pitch_deg: f64,
    /// Initial yaw ψ, deg (0 = along +x).
    #[serde(default)]
    pub yaw_deg: f64,
    /// Initial surge speed, m/s.
    #[serde(default)]
    pub surge: f64,
    /// Desired offset from the leader, m, in the path frame (x along the
    /// leader's start→goal direction, z up); the paper's Table 3 values
    /// (its path is along +x, so this equals the earth frame there).
    #[serde(default)]
    pub offset: [f64; 3],
    /// Limits overriding the role's (`limits.leader` / `limits.follower`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limits: Option<VehicleLimits>,
}

impl VehicleConfig {
    /// Check the values.
    ///
    /// # Errors
    /// The first invalid field, prefixed by `prefix`.
    pub fn validate(&self, prefix: &str) -> Result<()> {
        if self.name.trim().is_empty() {
            return Err(Error::config(format!("{prefix}.name"), "must not be empty"));
        }
        if !self
            .name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        {
            return Err(Error::config(
                format!("{prefix}.name"),
                format!(
                    "`{}`: only ASCII letters, digits, `_` and `-` are allowed",
                    self.name
                ),
            ));
        }
        vec3(&format!("{prefix}.position"), self.position)?;
        vec3(&format!("{prefix}.offset"), self.offset)?;
        self.pitch_deg.finite(&format!("{prefix}.pitch_deg"))?;
        self.yaw_deg.finite(&format!("{prefix}.yaw_deg"))?;
        self.surge.finite(&format!("{prefix}.surge"))?;
        if self.pitch_deg.abs() >= 80.0 {
            return Err(Error::config(
                format!("{prefix}.pitch_deg"),
                "must lie inside (-80, 80) deg (the kinematics are singular at ±90°)",
            ));
        }
        if let Some(l) = &self.limits {
            l.validate(&format!("{prefix}.limits"))?;
        }
        Ok(())
    }
}

/// The paper's formation (Table 3): the leader at (0, 0, −100) and four
/// followers in a V behind it at their offsets.
pub fn paper_vehicles() -> Vec<VehicleConfig> {
    let leader = [0.0, 0.0, -100.0];
    let mk = |name: &str, role, off: [f64; 3]| VehicleConfig {
        name: name.to_string(),
        role,
        position: [leader[0] + off[0], leader[1] + off[1], leader[2] + off[2]],
        pitch_deg: 0.0,
        yaw_deg: 0.0,
        surge: 0.0,
        offset: off,
        limits: None,
    };
    vec![
        mk("L", Role::Leader, [0.0, 0.0, 0.0]),
        mk("F1", Role::Follower, [-20.0, 20.0, 0.0]),
        mk("F2", Role::Follower, [-10.0, 10.0, 0.0]),
        mk("F3", Role::Follower, [-10.0, -10.0, 0.0]),
        mk("F4", Role::Follower, [-20.0, -20.0, 0.0]),
    ]
}

/// How an obstacle moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ObstacleMotion {
    /// It does not move.
    Static,
    /// Constant `velocity`.
    Constant,
    /// Bounded random walk of the velocity (the paper's "irregular" motion).
    RandomWalk,
}

/// A spherical obstacle (Table 4) and its motion.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleConfig {
    /// Name (for outputs).
    pub name: String,
    /// Initial centre, m.
    pub center: [f64; 3],
    /// Radius R_l, m.
    pub radius: f64,
    /// Motion model.
    #[serde(default = "default_motion")]
    pub motion: ObstacleMotion,
    /// Initial velocity, m/s (the constant velocity for `constant`).
    #[serde(default)]
    pub velocity: [f64; 3],
    /// Horizontal speed bound, m/s (paper: 0–0.3).
    #[serde(default = "default_max_h")]
    pub max_horizontal_speed: f64,
    /// Vertical speed bound, m/s (paper: 0–0.03).
    #[serde(default = "default_max_v")]
    pub max_vertical_speed: f64,
    /// Standard deviation of the random walk's acceleration, m/s².
    #[serde(default = "default_accel_std")]
    pub accel_std: f64,
}

fn default_motion() -> ObstacleMotion {
    ObstacleMotion::RandomWalk
}
fn default_max_h() -> f64 {
    0.3
}
fn default_max_v() -> f64 {
    0.03
}
fn default_accel_std() -> f64 {
    0.02
}

impl ObstacleConfig {
    /// A static obstacle of `radius` m at `center` (the speed bounds are
    /// Table 4's, unused while it stands still).
    pub fn fixed(name: &str, center: [f64; 3], radius: f64) -> Self {
        ObstacleConfig {
            name: name.into(),
            center,
            radius,
            motion: ObstacleMotion::Static,
            velocity: [0.0; 3],
            max_horizontal_speed: 0.3,
            max_vertical_speed: 0.03,
            accel_std: 0.0,
        }
    }

    /// The obstacle's body at its initial centre (for its danger and warning
    /// radii).
    pub fn sphere(&self) -> Sphere {
        Sphere::new(self.center, self.radius)
    }

    /// Check the values.
    ///
    /// # Errors
    /// The first invalid field, prefixed by `prefix`.
    pub fn validate(&self, prefix: &str) -> Result<()> {
        vec3(&format!("{prefix}.center"), self.center)?;
        vec3(&format!("{prefix}.velocity"), self.velocity)?;
        self.radius.positive(&format!("{prefix}.radius"))?;
        self.max_horizontal_speed
            .non_negative(&format!("{prefix}.max_horizontal_speed"))?;
        self.max_vertical_speed
            .non_negative(&format!("{prefix}.max_vertical_speed"))?;
        self.accel_std
            .non_negative(&format!("{prefix}.accel_std"))?;
        let h = self.velocity[0].hypot(self.velocity[1]);
        if h > self.max_horizontal_speed + 1e-12 {
            return Err(Error::config(
                format!("{prefix}.velocity"),
                format!(
                    "horizontal speed {h} exceeds max_horizontal_speed {}",
                    self.max_horizontal_speed
                ),
            ));
        }
        if self.velocity[2].abs() > self.max_vertical_speed + 1e-12 {
            return Err(Error::config(
                format!("{prefix}.velocity"),
                format!(
                    "vertical speed {} exceeds max_vertical_speed {}",
                    self.velocity[2].abs(),
                    self.max_vertical_speed
                ),
            ));
        }
        Ok(())
    }
}

/// The paper's obstacles (Table 4), moving as bounded random walks.
pub fn paper_obstacles() -> Vec<ObstacleConfig> {
    let mk = |name: &str, c: [f64; 3], r: f64| ObstacleConfig {
        name: name.to_string(),
        center: c,
        radius: r,
        motion: ObstacleMotion::RandomWalk,
        velocity: [0.0; 3],
        max_horizontal_speed: 0.3,
        max_vertical_speed: 0.03,
        accel_std: 0.02,
    };
    vec![
        mk("O1", [80.0, 0.0, -100.0], 15.0),
        mk("O2", [180.0, 0.0, -75.0], 22.0),
        mk("O3", [220.0, 40.0, -100.0], 20.0),
        mk("O4", [120.0, 60.0, -80.0], 30.0),
    ]
}

/// How the current evolves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CurrentKind {
    /// No current.
    None,
    /// Constant speed and direction.
    Constant,
    /// First-order Gauss–Markov speed and direction, bounded and rate-limited.
    GaussMarkov,
}

/// The horizontal ocean current (unknown to the controller; `docs/plant.md`,
/// "Current").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CurrentConfig {
    /// Model.
    pub kind: CurrentKind,
    /// Initial (or constant) speed, m/s.
    pub speed: f64,
    /// Initial (or constant) direction the water flows toward, deg from +x toward +y.
    pub direction_deg: f64,
    /// Bounds of the speed, m/s (paper's simulation: 0–0.3; its problem
    /// statement: 0.3–0.6).
    pub speed_range: [f64; 2],
    /// Bounds of the direction, deg.
    pub direction_range_deg: [f64; 2],
    /// Gauss–Markov inverse time constant μ, 1/s.
    pub mu: f64,
    /// White-noise intensity of the speed process, m/s².
    pub speed_noise: f64,
    /// White-noise intensity of the direction process, deg/s.
    pub direction_noise_deg: f64,
    /// Largest rate of change of speed, m/s² (paper: 0.1).
    pub max_accel: f64,
    /// Largest rate of change of direction, deg/s (paper: 5).
    pub max_turn_rate_deg: f64,
}

impl Default for CurrentConfig {
    fn default() -> Self {
        CurrentConfig {
            kind: CurrentKind::GaussMarkov,
            speed: 0.15,
            direction_deg: 45.0,
            speed_range: [0.0, 0.3],
            direction_range_deg: [35.0, 55.0],
            mu: 0.01,
            speed_noise: 0.02,
            direction_noise_deg: 1.0,
            max_accel: 0.1,
            max_turn_rate_deg: 5.0,
        }
    }
}

impl CurrentConfig {
    /// Check the values.
    ///
    /// # Errors
    /// The first invalid field.
    pub fn validate(&self) -> Result<()> {
        self.speed.non_negative("current.speed")?;
        self.direction_deg.finite("current.direction_deg")?;
        range("current.speed_range", self.speed_range)?;
        range("current.direction_range_deg", self.direction_range_deg)?;
        self.speed_range[0].non_negative("current.speed_range[0]")?;
        self.mu.non_negative("current.mu")?;
        self.speed_noise.non_negative("current.speed_noise")?;
        self.direction_noise_deg
            .non_negative("current.direction_noise_deg")?;
        self.max_accel.non_negative("current.max_accel")?;
        self.max_turn_rate_deg
            .non_negative("current.max_turn_rate_deg")?;
        if self.kind == CurrentKind::GaussMarkov {
            if self.speed < self.speed_range[0] || self.speed > self.speed_range[1] {
                return Err(Error::config(
                    "current.speed",
                    format!(
                        "{} lies outside speed_range [{}, {}]",
                        self.speed, self.speed_range[0], self.speed_range[1]
                    ),
                ));
            }
            let d = self.direction_range_deg;
            if self.direction_deg < d[0] || self.direction_deg > d[1] {
                return Err(Error::config(
                    "current.direction_deg",
                    format!(
                        "{} lies outside direction_range_deg [{}, {}]",
                        self.direction_deg, d[0], d[1]
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// What counts as a detection.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SonarDetection {
    /// The obstacle's centre lies in the cone.
    Centre,
    /// Any part of the sphere lies in the cone.
    AnyPart,
}

/// The forward sonar (Eq. 6).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SonarConfig {
    /// Range R_v, m (paper: 100).
    pub range: f64,
    /// Horizontal aperture α, deg (paper: 30).
    pub horizontal_aperture_deg: f64,
    /// Vertical aperture β, deg (paper: 60).
    pub vertical_aperture_deg: f64,
    /// Detection rule for spheres.
    pub detection: SonarDetection,
    /// Half-width of the sector the sonar head pans through, relative to
    /// the heading, deg (0 = the head is fixed to the hull, Eq. 6 as
    /// written; at most 180). The head of a mechanically scanned sonar
    /// sweeps the cone from side to side, so the vehicle sees beside its
    /// path without turning its hull.
    pub pan_amplitude_deg: f64,
    /// Angular speed of the panning head, deg/s. With one scan per control
    /// period T, a speed of at most α/T leaves no gap between consecutive
    /// cones.
    pub pan_rate_deg: f64,
}

impl Default for SonarConfig {
    fn default() -> Self {
        SonarConfig {
            range: 100.0,
            horizontal_aperture_deg: 30.0,
            vertical_aperture_deg: 60.0,
            detection: SonarDetection::AnyPart,
            pan_amplitude_deg: 90.0,
            pan_rate_deg: 60.0,
        }
    }
}

impl SonarConfig {
    /// Check the values.
    ///
    /// # Errors
    /// The first invalid field.
    pub fn validate(&self) -> Result<()> {
        self.range.positive("sonar.range")?;
        for (f, v) in [
            (
                "sonar.horizontal_aperture_deg",
                self.horizontal_aperture_deg,
            ),
            ("sonar.vertical_aperture_deg", self.vertical_aperture_deg),
        ] {
            v.positive(f)?;
            if v >= 180.0 {
                return Err(Error::config(f, format!("{v} must be below 180 deg")));
            }
        }
        self.pan_amplitude_deg
            .non_negative("sonar.pan_amplitude_deg")?;
        if self.pan_amplitude_deg > 180.0 {
            return Err(Error::config(
                "sonar.pan_amplitude_deg",
                format!("{} must be at most 180 deg", self.pan_amplitude_deg),
            ));
        }
        self.pan_rate_deg.positive("sonar.pan_rate_deg")?;
        Ok(())
    }
}

/// Warning and danger zones (Section 2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ZonesConfig {
    /// R_warning around an obstacle, added to its radius, m (paper: 50).
    pub obstacle_warning: f64,
    /// R_danger around an obstacle, added to its radius, m (paper: 20).
    pub obstacle_danger: f64,
    /// Warning distance between vehicles, m (paper: 10).
    pub vehicle_warning: f64,
    /// Danger distance between vehicles, m (paper: 5).
    pub vehicle_danger: f64,
}

impl Default for ZonesConfig {
    fn default() -> Self {
        ZonesConfig {
            obstacle_warning: 50.0,
            obstacle_danger: 20.0,
            vehicle_warning: 10.0,
            vehicle_danger: 5.0,
        }
    }
}

impl ZonesConfig {
    /// Check the values (danger < warning).
    ///
    /// # Errors
    /// The first invalid field.
    pub fn validate(&self) -> Result<()> {
        self.obstacle_warning.positive("zones.obstacle_warning")?;
        self.obstacle_danger.positive("zones.obstacle_danger")?;
        self.vehicle_warning.positive("zones.vehicle_warning")?;
        self.vehicle_danger.positive("zones.vehicle_danger")?;
        if self.obstacle_danger >= self.obstacle_warning {
            return Err(Error::config(
                "zones.obstacle_danger",
                format!(
                    "min > max: danger {} must be smaller than warning {}",
                    self.obstacle_danger, self.obstacle_warning
                ),
            ));
        }
        if self.vehicle_danger >= self.vehicle_warning {
            return Err(Error::config(
                "zones.vehicle_danger",
                format!(
                    "min > max: danger {} must be smaller than warning {}",
                    self.vehicle_danger, self.vehicle_warning
                ),
            ));
        }
        Ok(())
    }
}
