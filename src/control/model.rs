//! The controller's prediction model (paper Eqs. 7–9; `docs/method.md` §1): a
//! saturated velocity integrator driven by the body-acceleration command,
//! followed by the 5-DOF kinematics,
//!
//! ```text
//! ν(k+1) = sat(ν(k) + T u_c(k))
//! η(k+1) = η(k) + T C(η(k)) ν(k+1)
//! ```
//!
//! Pose η = (x, y, z, θ, ψ) in the earth frame (z up), body velocity
//! ν = (u, v, w, q, r). The model knows nothing of the current or of the
//! vehicle's real dynamics; feedback compensation (Eqs. 10–12) corrects it.

/// Pose and body velocity of one vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VehicleState {
    /// η = (x, y, z, θ, ψ): m, m, m, rad, rad.
    pub eta: [f64; 5],
    /// ν = (u, v, w, q, r): m/s, m/s, m/s, rad/s, rad/s.
    pub nu: [f64; 5],
}

impl VehicleState {
    /// The position (x, y, z).
    pub fn position(&self) -> [f64; 3] {
        [self.eta[0], self.eta[1], self.eta[2]]
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.eta.iter().chain(&self.nu).all(|v| v.is_finite())
    }
}

/// The kinematics η̇ = C(η) ν of Eq. 7 (z up, body axes bow–left–top), the
/// same function the plant integrates.
#[inline]
pub fn eta_dot(eta: &[f64; 5], nu: &[f64; 5]) -> [f64; 5] {
    crate::plant::kinematics::eta_dot(eta, nu)
}

/// The prediction model of one vehicle: control period and velocity limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Model {
    /// Control period T, s.
    pub dt: f64,
    /// Lower velocity limits (u, v, w, q, r).
    pub nu_min: [f64; 5],
    /// Upper velocity limits (u, v, w, q, r).
    pub nu_max: [f64; 5],
}

impl Model {
    /// One period of Eqs. 8–9 in place. Returns the earth-frame rate
    /// C(η(k)) ν(k+1) that moved the pose.
    ///
    /// A velocity already beyond its limit (the real vehicle may overshoot, or
    /// be pushed) is not snapped back: the saturation band is widened to
    /// include it, so the model can only bring it back towards the limits.
    #[inline]
    pub fn step(&self, s: &mut VehicleState, uc: &[f64]) -> [f64; 5] {
        self.step_excess(s, uc).0
    }

    /// As [`Model::step`], also returning Σ (ν + T u_c − sat(ν + T u_c))²,
    /// the squared amount by which the command asks for more than the limits
    /// allow (the cost penalizes it, so the optimizer never wastes command
    /// authority the model silently discards).
    #[inline]
    pub fn step_excess(&self, s: &mut VehicleState, uc: &[f64]) -> ([f64; 5], f64) {
        let trig = crate::plant::kinematics::pose_trig(&s.eta);
        self.step_excess_trig(s, uc, &trig)
    }

    /// As [`Model::step_excess`], with sin θ, cos θ, sin ψ, cos ψ of the
    /// state's pose given ([`crate::plant::kinematics::pose_trig`]), so a
    /// caller stepping many plans from one start computes them once.
    #[inline]
    pub fn step_excess_trig(
        &self,
        s: &mut VehicleState,
        uc: &[f64],
        trig: &[f64; 4],
    ) -> ([f64; 5], f64) {
        let mut excess = 0.0;
        for d in 0..5 {
            let v = s.nu[d] + self.dt * uc[d];
            let lo = self.nu_min[d].min(s.nu[d]);
            let hi = self.nu_max[d].max(s.nu[d]);
            let c = v.clamp(lo, hi);
            let e = v - v.clamp(self.nu_min[d], self.nu_max[d]);
            excess += e * e;
            s.nu[d] = c;
        }
        let rate = crate::plant::kinematics::eta_dot_trig(trig, &s.nu);
        for (e, r) in s.eta.iter_mut().zip(&rate) {
            *e += self.dt * r;
        }
        (rate, excess)
    }
}

/// Wrap an angle to (−π, π] (defined in [`crate::geom`]).
pub use crate::geom::wrap_angle;
