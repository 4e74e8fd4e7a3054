//! Fault detection and reporting of one vehicle's controller: which of its
//! inputs it could not trust in the last period, as a bit set ([`Faults`])
//! that the Rust API ([`crate::control::Formation::faults`]), the C ABI
//! (`auvf_formation_faults`, `auvf_agent_faults`) and the controller FMU
//! (`auv[i].faults`) report alike.
//!
//! * **Broadcast lost** — the vehicle's last broadcast the others hold is
//!   older than `broadcast_max_age` (it stopped transmitting). The others
//!   then avoid it with a growing margin (the agent's stale-broadcast rule).
//! * **Leader lost** — a follower whose leader's broadcast is stale holds
//!   station.
//! * **Neighbour stale** — the vehicle avoids at least one stale neighbour.
//! * **Actuator** — the vehicle does not move as commanded: the measured
//!   body velocity departs from the one the prediction model gives for the
//!   applied command (ν_k vs. sat(ν_{k−1} + T·u_{k−1}), per axis in units
//!   of the axis's acceleration bound times T), low-pass filtered over
//!   [`ACTUATOR_TIME_CONSTANT`]; the flag is raised above
//!   [`ACTUATOR_THRESHOLD`] and cleared below half of it. A stuck or
//!   saturated actuator shows this way, without a model of the actuators.
//! * **Solve failed** — the last solve failed; the last good command is held.
//! * **Input rejected** — the last observation (or broadcast) was rejected
//!   as non-finite or invalid; the last good command is held.
//!
//! The monitor only reads what the controller already has (measured state,
//! commands, broadcast times); it never changes a command, so a run without
//! faults is bit-identical with or without it.

use super::model::VehicleState;

/// A set of faults of one vehicle (bit values are part of the C ABI and the
/// FMU's `auv[i].faults` output).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Faults(u32);

impl Faults {
    /// No fault.
    pub const NONE: Faults = Faults(0);
    /// The others hold only a stale broadcast of this vehicle.
    pub const BROADCAST_LOST: Faults = Faults(1);
    /// (Follower) the leader's broadcast is stale: holding station.
    pub const LEADER_LOST: Faults = Faults(2);
    /// The vehicle does not move as commanded (actuator fault or saturation).
    pub const ACTUATOR: Faults = Faults(4);
    /// The last solve failed; the last good command is held.
    pub const SOLVE_FAILED: Faults = Faults(8);
    /// The last input was rejected (non-finite); the last good command is held.
    pub const INPUT_REJECTED: Faults = Faults(16);
    /// The vehicle is avoiding at least one neighbour whose broadcast is stale.
    pub const NEIGHBOR_STALE: Faults = Faults(32);

    /// Every flag with its name, in bit order.
    pub const ALL: [(Faults, &'static str); 6] = [
        (Faults::BROADCAST_LOST, "broadcast-lost"),
        (Faults::LEADER_LOST, "leader-lost"),
        (Faults::ACTUATOR, "actuator"),
        (Faults::SOLVE_FAILED, "solve-failed"),
        (Faults::INPUT_REJECTED, "input-rejected"),
        (Faults::NEIGHBOR_STALE, "neighbor-stale"),
    ];

    /// The bits.
    pub const fn bits(self) -> u32 {
        self.0
    }

    /// The set of the given bits (unknown bits are dropped).
    pub const fn from_bits(bits: u32) -> Faults {
        Faults(bits & 63)
    }

    /// Whether no flag is set.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// Whether every flag of `other` is set.
    pub const fn contains(self, other: Faults) -> bool {
        self.0 & other.0 == other.0
    }

    /// Set or clear the flags of `other`.
    pub fn set(&mut self, other: Faults, on: bool) {
        if on {
            self.0 |= other.0;
        } else {
            self.0 &= !other.0;
        }
    }

    /// The names of the flags set, e.g. `["actuator"]`.
    pub fn names(self) -> Vec<&'static str> {
        Faults::ALL
            .iter()
            .filter(|(f, _)| self.contains(*f))
            .map(|(_, n)| *n)
            .collect()
    }
}

impl std::ops::BitOr for Faults {
    type Output = Faults;
    fn bitor(self, rhs: Faults) -> Faults {
        Faults(self.0 | rhs.0)
    }
}

impl std::ops::BitOrAssign for Faults {
    fn bitor_assign(&mut self, rhs: Faults) {
        self.0 |= rhs.0;
    }
}

/// Time constant of the actuator residual's low-pass filter, s.
pub const ACTUATOR_TIME_CONSTANT: f64 = 5.0;
/// Filtered residual (in units of the acceleration bound times T) above
/// which the actuator fault is raised: measured healthy maximum 0.72 on the
/// paper's run, stuck thrusters 1.38–1.68 (`docs/reliability.md`).
pub const ACTUATOR_THRESHOLD: f64 = 0.9;

/// The actuator-fault detector of one vehicle.
#[derive(Debug, Clone)]
pub struct ActuatorMonitor {
    nu_min: [f64; 5],
    nu_max: [f64; 5],
    accel_max: [f64; 5],
    prev: Option<(f64, [f64; 5], [f64; 5])>,
    filtered: [f64; 5],
    raised: bool,
}

impl ActuatorMonitor {
    /// A monitor for a vehicle with the prediction model's velocity bounds
    /// and the symmetric acceleration bounds `accel_max` (> 0).
    pub fn new(nu_min: [f64; 5], nu_max: [f64; 5], accel_max: [f64; 5]) -> Self {
        ActuatorMonitor {
            nu_min,
            nu_max,
            accel_max,
            prev: None,
            filtered: [0.0; 5],
            raised: false,
        }
    }

    /// Take the measurement at `t` and the command that was applied since
    /// the previous one (`command` is what the vehicle was told at the
    /// previous period, held until now).
    pub fn observe(&mut self, t: f64, state: &VehicleState, command: [f64; 5]) {
        if let Some((t0, nu0, _)) = self.prev {
            let dt = t - t0;
            if dt > 0.0 && dt.is_finite() {
                let a = (dt / ACTUATOR_TIME_CONSTANT).min(1.0);
                for d in 0..5 {
                    let pred = (nu0[d] + dt * command[d]).clamp(self.nu_min[d], self.nu_max[d]);
                    let e = ((state.nu[d] - pred) / (dt * self.accel_max[d])).abs();
                    if e.is_finite() {
                        self.filtered[d] += a * (e - self.filtered[d]);
                    }
                }
                let worst = self.residual();
                if worst > ACTUATOR_THRESHOLD {
                    self.raised = true;
                } else if worst < 0.5 * ACTUATOR_THRESHOLD {
                    self.raised = false;
                }
            }
        }
        self.prev = Some((t, state.nu, command));
    }

    /// The largest filtered residual over the five axes.
    pub fn residual(&self) -> f64 {
        self.filtered.iter().fold(0.0, |m, v| v.max(m))
    }

    /// The filtered residual per axis (u, v, w, q, r).
    pub fn residuals(&self) -> [f64; 5] {
        self.filtered
    }

    /// Whether the actuator fault is raised.
    pub fn faulty(&self) -> bool {
        self.raised
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(nu: [f64; 5]) -> VehicleState {
        VehicleState { eta: [0.0; 5], nu }
    }

    #[test]
    fn bits_and_names() {
        let mut f = Faults::NONE;
        assert!(f.is_empty());
        f |= Faults::ACTUATOR;
        f.set(Faults::LEADER_LOST, true);
        assert_eq!(f.bits(), 6);
        assert_eq!(f.names(), vec!["leader-lost", "actuator"]);
        f.set(Faults::ACTUATOR, false);
        assert_eq!(f, Faults::LEADER_LOST);
        assert_eq!(Faults::from_bits(u32::MAX).names().len(), 6);
    }

    #[test]
    fn a_vehicle_that_follows_its_commands_is_healthy_and_a_stuck_one_is_not() {
        let lim = [2.0; 5];
        let mut ok = ActuatorMonitor::new([-2.0; 5], lim, [0.3; 5]);
        let mut stuck = ActuatorMonitor::new([-2.0; 5], lim, [0.3; 5]);
        let (mut v_ok, v_stuck) = (0.0, 0.0);
        for k in 0..100 {
            let t = 0.5 * k as f64;
            // a full-scale command ignored gives a residual of 1
            let cmd = [0.3, 0.0, 0.0, 0.0, 0.0];
            ok.observe(t, &at([v_ok, 0.0, 0.0, 0.0, 0.0]), cmd);
            stuck.observe(t, &at([v_stuck, 0.0, 0.0, 0.0, 0.0]), cmd);
            v_ok = (v_ok + 0.5 * 0.3f64).min(2.0);
        }
        assert!(!ok.faulty() && ok.residual() < 1e-9, "{}", ok.residual());
        assert!(stuck.faulty(), "{}", stuck.residual());
    }
}
