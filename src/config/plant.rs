//! The `[plant]` section: the actuators of the fully actuated REMUS 100
//! variant (saturation and first-order lags), their geometry and the settings
//! of the inner loop that turns acceleration commands into actuator commands.
//! The hydrodynamic coefficients themselves are fixed (one cited set, see
//! `docs/plant.md`, "Vehicle model"); only the actuator side is
//! configurable. The actuators' indices in the plant's actuator vector
//! (`ACT_*`, see `docs/plant.md`, "Actuators") are defined here, below the
//! plant, so that the configuration can name them.

use super::validate::Check;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Number of actuators.
pub const N_ACT: usize = 7;
/// Main thruster force, N.
pub const ACT_MAIN: usize = 0;
/// Bow lateral tunnel thruster force (+ toward port), N.
pub const ACT_LAT_BOW: usize = 1;
/// Stern lateral tunnel thruster force (+ toward port), N.
pub const ACT_LAT_STERN: usize = 2;
/// Bow vertical tunnel thruster force (+ up), N.
pub const ACT_VERT_BOW: usize = 3;
/// Stern vertical tunnel thruster force (+ up), N.
pub const ACT_VERT_STERN: usize = 4;
/// Horizontal rudder (stern plane, pitch) angle, rad (+ raises the nose).
pub const ACT_RUDDER_H: usize = 5;
/// Vertical rudder (yaw) angle, rad (+ turns the bow to port).
pub const ACT_RUDDER_V: usize = 6;

/// Plant settings: actuator saturation, lags, geometry and inner loop.
///
/// Defaults are chosen so that the paper's Table 5 envelope (±0.3 m/s²
/// linear accelerations at up to 2.5 m/s surge and 1 m/s sway/heave, 20°/s
/// yaw rate with 40°/s² yaw acceleration, 5°/s pitch rate with 5°/s² pitch
/// acceleration) is reachable in a current of up to 0.6 m/s from any
/// direction (see `docs/plant.md` and `tests/plant_envelope.rs`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlantConfig {
    /// Largest main-thruster force (surge, forward and reverse), N.
    pub max_surge_thrust: f64,
    /// Largest total force of the lateral tunnel-thruster pair (sway), N;
    /// each of the two (bow, stern) delivers at most half of it.
    pub max_sway_thrust: f64,
    /// Largest total force of the vertical tunnel-thruster pair (heave), N;
    /// each of the two (bow, stern) delivers at most half of it.
    pub max_heave_thrust: f64,
    /// Distance of the bow and stern tunnel thrusters from the origin (at
    /// x = ±arm), m: their differential thrust gives the pitch and yaw moments.
    pub tunnel_thruster_arm: f64,
    /// Largest rudder deflection (vertical and horizontal), deg.
    pub max_rudder_deg: f64,
    /// Below this relative surge speed the inner loop fades the rudders out
    /// (their lift ∝ u²), m/s.
    pub rudder_fade_speed: f64,
    /// First-order lag time constant of the thrusters, s (0 = no lag).
    pub thruster_time_constant: f64,
    /// First-order lag time constant of the rudders, s (0 = no lag).
    pub rudder_time_constant: f64,
    /// Time constant of the inner loop's disturbance observer, s (default
    /// 0.2; 0 = off: pure inverse dynamics on the nominal model). The
    /// observer estimates the lumped force the nominal model misses
    /// (current, fin model error) from the velocity and the actuator states,
    /// without knowing the current, and the inner loop cancels it. Without it
    /// the cancelled nominal damping makes the plant unstable along the
    /// current (see `docs/plant.md`). Must be 0 or at least the plant step.
    pub disturbance_observer_time_constant: f64,
}

impl Default for PlantConfig {
    fn default() -> Self {
        PlantConfig {
            max_surge_thrust: 110.0,
            max_sway_thrust: 640.0,
            max_heave_thrust: 400.0,
            tunnel_thruster_arm: 0.6,
            max_rudder_deg: 30.0,
            rudder_fade_speed: 0.5,
            thruster_time_constant: 0.2,
            rudder_time_constant: 0.1,
            disturbance_observer_time_constant: 0.2,
        }
    }
}

impl PlantConfig {
    /// Check the values.
    ///
    /// # Errors
    /// The first invalid field, as [`Error::Config`] named `plant.<field>`.
    pub fn validate(&self) -> Result<()> {
        self.max_surge_thrust.positive("plant.max_surge_thrust")?;
        self.max_sway_thrust.positive("plant.max_sway_thrust")?;
        self.max_heave_thrust.positive("plant.max_heave_thrust")?;
        self.tunnel_thruster_arm
            .positive("plant.tunnel_thruster_arm")?;
        if self.tunnel_thruster_arm > 0.8 {
            return Err(Error::config(
                "plant.tunnel_thruster_arm",
                format!(
                    "{} m puts the thrusters outside the 1.6 m hull (at most 0.8)",
                    self.tunnel_thruster_arm
                ),
            ));
        }
        self.max_rudder_deg.positive("plant.max_rudder_deg")?;
        if self.max_rudder_deg > 45.0 {
            return Err(Error::config(
                "plant.max_rudder_deg",
                format!(
                    "{} deg: the linear lift model holds only up to 45 deg (stall)",
                    self.max_rudder_deg
                ),
            ));
        }
        self.rudder_fade_speed.positive("plant.rudder_fade_speed")?;
        self.thruster_time_constant
            .non_negative("plant.thruster_time_constant")?;
        self.rudder_time_constant
            .non_negative("plant.rudder_time_constant")?;
        self.disturbance_observer_time_constant
            .non_negative("plant.disturbance_observer_time_constant")?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        PlantConfig::default().validate().unwrap();
    }

    #[test]
    fn bad_values_name_the_field() {
        type Edit = fn(&mut PlantConfig);
        let cases: Vec<(Edit, &str)> = vec![
            (|c| c.max_surge_thrust = f64::NAN, "plant.max_surge_thrust"),
            (|c| c.max_sway_thrust = -1.0, "plant.max_sway_thrust"),
            (|c| c.max_heave_thrust = 0.0, "plant.max_heave_thrust"),
            (|c| c.tunnel_thruster_arm = 2.0, "plant.tunnel_thruster_arm"),
            (|c| c.max_rudder_deg = 60.0, "plant.max_rudder_deg"),
            (|c| c.rudder_fade_speed = 0.0, "plant.rudder_fade_speed"),
            (
                |c| c.thruster_time_constant = -0.1,
                "plant.thruster_time_constant",
            ),
            (
                |c| c.rudder_time_constant = f64::INFINITY,
                "plant.rudder_time_constant",
            ),
            (
                |c| c.disturbance_observer_time_constant = -1.0,
                "plant.disturbance_observer_time_constant",
            ),
        ];
        for (f, field) in cases {
            let mut c = PlantConfig::default();
            f(&mut c);
            match c.validate() {
                Err(Error::Config { field: got, .. }) => assert_eq!(got, field),
                other => panic!("{field}: {other:?}"),
            }
        }
    }
}
