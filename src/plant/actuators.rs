//! Actuators of the fully actuated REMUS 100 variant, their saturation and
//! first-order lags, and the generalized force they produce (the τ of the
//! paper's Eq. 5); the thrusts and rudder angles are the quantities of the
//! paper's Figs. 21–22.
//!
//! Seven actuators, indexed by the `ACT_*` constants (project body frame, see
//! [`super::kinematics`]):
//!
//! * the main thruster (surge force, forward and reverse);
//! * a lateral tunnel-thruster pair at x = ±arm (bow, stern): sway force
//!   F_bow + F_stern (+ toward port) and yaw moment arm·(F_bow − F_stern);
//! * a vertical tunnel-thruster pair at x = ±arm: heave force (+ up) and
//!   pitch moment arm·(F_bow − F_stern) (+ nose up);
//! * the vertical rudder δ_v and the horizontal rudder (stern plane) δ_h at
//!   the tail, x_f = −0.8 m. Their lift is L = ½ρ A C_L u_r|u_r| δ (u_r: surge
//!   relative to the water), normal to the fin: a positive δ_v pushes the
//!   tail to starboard (sway force −L) and turns the bow to port (yaw
//!   moment +|x_f| L); a positive δ_h pushes the tail down (heave force −L)
//!   and raises the nose (pitch moment +|x_f| L). Each fin also adds the
//!   induced drag −½ρ A C_L u_r|u_r| δ² in surge. The lift vanishes at low
//!   speed; the tunnel thrusters then supply the moments alone (the inner loop
//!   allocates what the fins cannot give to the thrusters).
//!
//! Every actuator follows `ȧ = (sat(c) − a)/T` with its command `c` held over
//! an integration step (integrated exactly, so any step is stable); the saturation is applied to the command (per
//! thruster: ±max/2 for each tunnel thruster, ±max for the main thruster,
//! ±max_rudder for the fins), so the actuator state never leaves its range.
//!
//! ## References
//! * T. I. Fossen, Python Vehicle Simulator `vehicles/remus100.py` (fin areas
//!   and lift coefficients, first-order actuator lags, fin induced drag).
//! * T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion
//!   Control*, 2nd ed., Wiley 2021, §9 (actuator models), §11 (allocation).

use super::model::{RHO, RUDDER_AREA, RUDDER_LIFT, STERN_PLANE_AREA, STERN_PLANE_LIFT, X_FIN};
use crate::config::PlantConfig;
use serde::{Deserialize, Serialize};

/// The actuator indices (defined with the `[plant]` section, whose
/// settings and faults name the actuators).
pub use crate::config::plant::{
    ACT_LAT_BOW, ACT_LAT_STERN, ACT_MAIN, ACT_RUDDER_H, ACT_RUDDER_V, ACT_VERT_BOW, ACT_VERT_STERN,
    N_ACT,
};

/// Saturation limits, time constants and geometry of the actuator set,
/// derived from a [`PlantConfig`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ActuatorSet {
    /// Symmetric limit |a| ≤ max of each actuator (N or rad).
    pub max: [f64; N_ACT],
    /// First-order lag time constant of each actuator, s (0 = instantaneous).
    pub time_constant: [f64; N_ACT],
    /// Tunnel thrusters at x = ±arm, m.
    pub arm: f64,
    /// The inner loop's rudder fade-out speed, m/s.
    pub fade_speed: f64,
}

impl ActuatorSet {
    /// The actuators described by `cfg` (assumed validated).
    pub fn new(cfg: &PlantConfig) -> Self {
        let d = cfg.max_rudder_deg.to_radians();
        let tt = cfg.thruster_time_constant;
        let tr = cfg.rudder_time_constant;
        ActuatorSet {
            max: [
                cfg.max_surge_thrust,
                cfg.max_sway_thrust / 2.0,
                cfg.max_sway_thrust / 2.0,
                cfg.max_heave_thrust / 2.0,
                cfg.max_heave_thrust / 2.0,
                d,
                d,
            ],
            time_constant: [tt, tt, tt, tt, tt, tr, tr],
            arm: cfg.tunnel_thruster_arm,
            fade_speed: cfg.rudder_fade_speed,
        }
    }

    /// Clamp a command to the actuator limits (NaN becomes 0).
    pub fn saturate(&self, cmd: &[f64; N_ACT]) -> [f64; N_ACT] {
        let mut out = [0.0; N_ACT];
        for k in 0..N_ACT {
            let c = if cmd[k].is_nan() { 0.0 } else { cmd[k] };
            out[k] = c.clamp(-self.max[k], self.max[k]);
        }
        out
    }

    /// The lag dynamics ȧ = (c − a)/T for a saturated command `c`; actuators
    /// without lag (T = 0) report 0 (they are set to `c` directly).
    pub fn lag_rate(&self, actual: &[f64; N_ACT], cmd: &[f64; N_ACT]) -> [f64; N_ACT] {
        let mut out = [0.0; N_ACT];
        for k in 0..N_ACT {
            if self.time_constant[k] > 0.0 {
                out[k] = (cmd[k] - actual[k]) / self.time_constant[k];
            }
        }
        out
    }

    /// The exact lag response after `dt` seconds of a held, saturated
    /// command `cmd` from `actual`: c + (a − c)e^{−dt/T} (c for T = 0).
    pub fn lag_response(&self, actual: &[f64; N_ACT], cmd: &[f64; N_ACT], dt: f64) -> [f64; N_ACT] {
        let mut out = *cmd;
        for k in 0..N_ACT {
            if self.time_constant[k] > 0.0 {
                out[k] = cmd[k] + (actual[k] - cmd[k]) * (-dt / self.time_constant[k]).exp();
            }
        }
        out
    }

    /// The generalized force (X, Y, Z, M, N) of the actuator state `a` at
    /// relative surge speed `u_r` (project body frame).
    pub fn forces(&self, a: &[f64; N_ACT], u_r: f64) -> [f64; 5] {
        let q = u_r.abs() * u_r;
        let lv = fin_coeff_v() * q;
        let lh = fin_coeff_h() * q;
        let dv = a[ACT_RUDDER_V];
        let dh = a[ACT_RUDDER_H];
        let arm_f = -X_FIN;
        [
            a[ACT_MAIN] - lv * dv * dv - lh * dh * dh,
            a[ACT_LAT_BOW] + a[ACT_LAT_STERN] - lv * dv,
            a[ACT_VERT_BOW] + a[ACT_VERT_STERN] - lh * dh,
            self.arm * (a[ACT_VERT_BOW] - a[ACT_VERT_STERN]) + arm_f * lh * dh,
            self.arm * (a[ACT_LAT_BOW] - a[ACT_LAT_STERN]) + arm_f * lv * dv,
        ]
    }

    /// Total thrusts (surge, sway, heave), N, as in the paper's Fig. 21.
    pub fn thrusts(a: &[f64; N_ACT]) -> [f64; 3] {
        [
            a[ACT_MAIN],
            a[ACT_LAT_BOW] + a[ACT_LAT_STERN],
            a[ACT_VERT_BOW] + a[ACT_VERT_STERN],
        ]
    }

    /// Rudder angles (horizontal/pitch, vertical/yaw), rad, as in Fig. 22.
    pub fn rudders(a: &[f64; N_ACT]) -> [f64; 2] {
        [a[ACT_RUDDER_H], a[ACT_RUDDER_V]]
    }

    /// Control allocation: the actuator commands that produce the wanted
    /// generalized force `tau` (X, Y, Z, M, N) at surge speed `u`, given the
    /// actuators' present state `actual`.
    ///
    /// The fins take the moment they can give efficiently (a damped inverse
    /// δ = τ g/(g² + g_f²), g = fin moment per rad at `u`, g_f the same at
    /// the fade speed, so δ → 0 as u → 0; saturated); the moment, side force
    /// and drag the fins will give one thruster time constant ahead (their
    /// lag response from `actual` toward that command) are subtracted, and
    /// the tunnel and main thrusters get the rest. The result is saturated.
    pub fn allocate(&self, tau: &[f64; 5], u: f64, actual: &[f64; N_ACT]) -> [f64; N_ACT] {
        let arm_f = -X_FIN;
        let q = u.abs() * u;
        let qf = self.fade_speed * self.fade_speed;
        let gv = arm_f * fin_coeff_v() * q;
        let gvf = arm_f * fin_coeff_v() * qf;
        let gh = arm_f * fin_coeff_h() * q;
        let ghf = arm_f * fin_coeff_h() * qf;
        let mut c = [0.0; N_ACT];
        c[ACT_RUDDER_V] = tau[4] * gv / (gv * gv + gvf * gvf);
        c[ACT_RUDDER_H] = tau[3] * gh / (gh * gh + ghf * ghf);
        let c = self.saturate(&c);
        // what the fins will give one thruster lag ahead (the thrusters'
        // share reaches the hull that much later)
        let mut fins = [0.0; N_ACT];
        for k in [ACT_RUDDER_H, ACT_RUDDER_V] {
            let kappa = if self.time_constant[k] > 0.0 {
                (-self.time_constant[ACT_MAIN] / self.time_constant[k]).exp()
            } else {
                0.0
            };
            fins[k] = c[k] + (actual[k] - c[k]) * kappa;
        }
        let f = self.forces(&fins, u);
        let rest = [
            tau[0] - f[0],
            tau[1] - f[1],
            tau[2] - f[2],
            tau[3] - f[3],
            tau[4] - f[4],
        ];
        let mut c = c;
        c[ACT_MAIN] = rest[0];
        c[ACT_LAT_BOW] = 0.5 * rest[1] + 0.5 * rest[4] / self.arm;
        c[ACT_LAT_STERN] = 0.5 * rest[1] - 0.5 * rest[4] / self.arm;
        c[ACT_VERT_BOW] = 0.5 * rest[2] + 0.5 * rest[3] / self.arm;
        c[ACT_VERT_STERN] = 0.5 * rest[2] - 0.5 * rest[3] / self.arm;
        self.saturate(&c)
    }
}

/// ½ρ A C_L of the vertical rudder, N/(m²/s²·rad).
fn fin_coeff_v() -> f64 {
    0.5 * RHO * RUDDER_AREA * RUDDER_LIFT
}

/// ½ρ A C_L of the horizontal rudder, N/(m²/s²·rad).
fn fin_coeff_h() -> f64 {
    0.5 * RHO * STERN_PLANE_AREA * STERN_PLANE_LIFT
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn allocation_reproduces_the_force_when_unsaturated() {
        // with instantaneous fins the allocated set gives exactly `tau`
        let cfg = PlantConfig {
            rudder_time_constant: 0.0,
            ..PlantConfig::default()
        };
        let set = ActuatorSet::new(&cfg);
        let tau = [20.0, -30.0, 15.0, 0.5, -0.8];
        let actual = [0.0, 0.0, 0.0, 0.0, 0.0, 0.05, -0.1];
        let c = set.allocate(&tau, 1.5, &actual);
        assert!(c[ACT_RUDDER_V] != 0.0 && c[ACT_RUDDER_H] != 0.0);
        let f = set.forces(&c, 1.5);
        for k in 0..5 {
            assert!((f[k] - tau[k]).abs() < 1e-12, "{k}: {f:?}");
        }
    }

    #[test]
    fn fin_signs() {
        let set = ActuatorSet::new(&PlantConfig::default());
        let mut a = [0.0; N_ACT];
        a[ACT_RUDDER_V] = 0.2;
        let f = set.forces(&a, 1.5);
        assert!(f[4] > 0.0 && f[1] < 0.0 && f[0] < 0.0);
        let mut a = [0.0; N_ACT];
        a[ACT_RUDDER_H] = 0.2;
        let f = set.forces(&a, 1.5);
        assert!(f[3] > 0.0 && f[2] < 0.0 && f[0] < 0.0);
        // no lift at rest
        assert_eq!(set.forces(&a, 0.0), [0.0; 5]);
    }

    #[test]
    fn saturation_clamps_and_kills_nan() {
        let set = ActuatorSet::new(&PlantConfig::default());
        let s = set.saturate(&[1e9, -1e9, f64::NAN, 0.0, 0.0, 3.0, -3.0]);
        assert_eq!(s[0], set.max[0]);
        assert_eq!(s[1], -set.max[1]);
        assert_eq!(s[2], 0.0);
        assert_eq!(s[5], set.max[5]);
        assert_eq!(s[6], -set.max[6]);
    }
}
