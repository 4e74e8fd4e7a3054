//! The `[faults]` section: opt-in fault injection for reliability studies —
//! a vehicle that stops broadcasting, a sonar that drops contacts, an
//! actuator stuck at a value. Every field defaults to "no fault", so a
//! scenario without the section (the paper's) runs bit for bit as before.
//!
//! ```toml
//! [faults]
//! sonar_dropout = 0.3            # each contact of each scan lost with p = 0.3
//!
//! [[faults.broadcast_loss]]
//! vehicle = 2                    # F2 stops transmitting at t = 60 s
//! from = 60.0
//!
//! [[faults.stuck_actuator]]
//! vehicle = 3
//! actuator = "main"              # main thruster stuck at 0 N from t = 40 s
//! from = 40.0
//! value = 0.0                    # N for thrusters, deg for rudders
//! ```

use super::validate::Check;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// One actuator of the plant's fully actuated REMUS 100 (see
/// `docs/plant.md`, "Actuators").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ActuatorName {
    /// The main (surge) thruster, N.
    Main,
    /// The bow lateral tunnel thruster, N.
    LateralBow,
    /// The stern lateral tunnel thruster, N.
    LateralStern,
    /// The bow vertical tunnel thruster, N.
    VerticalBow,
    /// The stern vertical tunnel thruster, N.
    VerticalStern,
    /// The horizontal rudder (stern plane), deg.
    RudderHorizontal,
    /// The vertical rudder, deg.
    RudderVertical,
}

impl ActuatorName {
    /// Index in the plant's actuator vector (the `ACT_*` constants of
    /// [`super::plant`]).
    pub fn index(self) -> usize {
        use super::plant::*;
        match self {
            ActuatorName::Main => ACT_MAIN,
            ActuatorName::LateralBow => ACT_LAT_BOW,
            ActuatorName::LateralStern => ACT_LAT_STERN,
            ActuatorName::VerticalBow => ACT_VERT_BOW,
            ActuatorName::VerticalStern => ACT_VERT_STERN,
            ActuatorName::RudderHorizontal => ACT_RUDDER_H,
            ActuatorName::RudderVertical => ACT_RUDDER_V,
        }
    }

    /// Whether the actuator is a rudder (its value is an angle in degrees).
    pub fn is_rudder(self) -> bool {
        matches!(
            self,
            ActuatorName::RudderHorizontal | ActuatorName::RudderVertical
        )
    }
}

/// A vehicle whose broadcasts stop reaching the others from a given time
/// (the others keep its last broadcast, which ages and turns stale).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BroadcastLoss {
    /// Index of the vehicle in `vehicles`.
    pub vehicle: usize,
    /// Time from which it no longer broadcasts, s.
    pub from: f64,
}

/// An actuator of one vehicle stuck at a fixed value from a given time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StuckActuator {
    /// Index of the vehicle in `vehicles`.
    pub vehicle: usize,
    /// Which actuator.
    pub actuator: ActuatorName,
    /// Time from which it is stuck, s.
    pub from: f64,
    /// The value it is stuck at: N for a thruster, deg for a rudder
    /// (clamped to the actuator's range).
    pub value: f64,
}

/// Fault injection (all off by default).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FaultsConfig {
    /// Probability that the sonar misses a contact it would see, drawn
    /// independently for every contact of every scan from the scenario's
    /// seed (0 = a perfect sonar, the paper's).
    pub sonar_dropout: f64,
    /// Vehicles that stop broadcasting.
    pub broadcast_loss: Vec<BroadcastLoss>,
    /// Stuck actuators.
    pub stuck_actuator: Vec<StuckActuator>,
}

impl FaultsConfig {
    /// Whether no fault is configured.
    pub fn is_empty(&self) -> bool {
        self.sonar_dropout == 0.0
            && self.broadcast_loss.is_empty()
            && self.stuck_actuator.is_empty()
    }

    /// Check the values against a formation of `n_vehicles`.
    ///
    /// # Errors
    /// The first invalid field, as [`Error::Config`] named `faults.<field>`.
    pub fn validate(&self, n_vehicles: usize) -> Result<()> {
        let p = self.sonar_dropout;
        if !(0.0..=1.0).contains(&p) {
            return Err(Error::config(
                "faults.sonar_dropout",
                format!("{p} is not a probability in [0, 1]"),
            ));
        }
        let vehicle = |field: String, v: usize| {
            if v >= n_vehicles {
                Err(Error::config(
                    field,
                    format!("vehicle {v} does not exist (the scenario has {n_vehicles})"),
                ))
            } else {
                Ok(())
            }
        };
        for (k, b) in self.broadcast_loss.iter().enumerate() {
            vehicle(format!("faults.broadcast_loss[{k}].vehicle"), b.vehicle)?;
            b.from
                .non_negative(&format!("faults.broadcast_loss[{k}].from"))?;
        }
        for (k, s) in self.stuck_actuator.iter().enumerate() {
            vehicle(format!("faults.stuck_actuator[{k}].vehicle"), s.vehicle)?;
            s.from
                .non_negative(&format!("faults.stuck_actuator[{k}].from"))?;
            s.value
                .finite(&format!("faults.stuck_actuator[{k}].value"))?;
        }
        Ok(())
    }

    /// The time from which vehicle `i` stops broadcasting, if it does.
    pub fn broadcast_loss_from(&self, i: usize) -> Option<f64> {
        self.broadcast_loss
            .iter()
            .filter(|b| b.vehicle == i)
            .map(|b| b.from)
            .reduce(f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_empty_and_valid() {
        let f = FaultsConfig::default();
        assert!(f.is_empty());
        f.validate(1).unwrap();
    }

    #[test]
    fn bad_values_name_the_field() {
        let mut f = FaultsConfig {
            sonar_dropout: 1.5,
            ..FaultsConfig::default()
        };
        assert!(f
            .validate(5)
            .unwrap_err()
            .to_string()
            .contains("faults.sonar_dropout"));
        f.sonar_dropout = f64::NAN;
        assert!(f.validate(5).is_err());
        f.sonar_dropout = 0.5;
        f.broadcast_loss.push(BroadcastLoss {
            vehicle: 5,
            from: 1.0,
        });
        let e = f.validate(5).unwrap_err().to_string();
        assert!(e.contains("faults.broadcast_loss[0].vehicle"), "{e}");
        f.broadcast_loss[0].vehicle = 1;
        f.validate(5).unwrap();
        f.stuck_actuator.push(StuckActuator {
            vehicle: 0,
            actuator: ActuatorName::Main,
            from: f64::INFINITY,
            value: 0.0,
        });
        let e = f.validate(5).unwrap_err().to_string();
        assert!(e.contains("faults.stuck_actuator[0].from"), "{e}");
        f.stuck_actuator[0].from = 3.0;
        f.stuck_actuator[0].value = f64::NAN;
        assert!(f.validate(5).is_err());
        f.stuck_actuator[0].value = 20.0;
        f.validate(5).unwrap();
        assert_eq!(f.broadcast_loss_from(1), Some(1.0));
        assert_eq!(f.broadcast_loss_from(0), None);
    }
}
