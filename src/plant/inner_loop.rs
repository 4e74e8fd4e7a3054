//! The inner loop (`docs/plant.md`, "Inner loop"): turns the controller's
//! body-acceleration command u_c = (u̇, v̇, ẇ, q̇, ṙ) (Eqs. 8–9) into
//! actuator commands by inverse dynamics on the **nominal** model — the rigid
//! body of [`super::model`] in calm water (ν_r = ν: the current is unknown)
//! and without actuator lags — followed by the control allocation of
//! [`ActuatorSet::allocate`] and saturation:
//!
//! ```text
//! τ_d = M u_c + C(ν̂)ν̂ + D(ν̂)ν̂ + g(θ̂),    c = sat(allocate(τ_d, u, a))
//! ν̂ = ν + T u_c,  θ̂ = θ + T q
//! ```
//!
//! The velocity-dependent terms are evaluated one thruster time constant T
//! ahead (ν̂): a first-order lag follows a ramp with a delay of T, so the
//! lagged thrust then matches the force needed *now* (lead compensation;
//! without it the surge acceleration at 0.2 m/s² falls 10 % short).
//!
//! Disturbance observer (`plant.disturbance_observer_time_constant` T_d,
//! default 0.2 s; 0 switches it off). With M ν̇ = τ − P_nom(ν) + d, d the
//! force the nominal model misses, the estimate d̂ = z + Mν/T_d follows d̂̇ =
//! (Mν̇ − τ̂ + P_nom(ν) − d̂)/T_d without differentiating ν: ż = −(z +
//! Mν/T_d)/T_d − (τ̂ − P_nom(ν))/T_d, where τ̂ is the actuators' force
//! computed from their measured state with the nominal (calm-water) fin
//! model; the demand becomes τ_d − d̂. It knows nothing of the current.
//! Without it, cancelling the nominal damping in a current over-cancels the
//! true (relative-velocity) damping: the sway velocity along the current and
//! the yaw rate become unstable (growth rates of 0.5/s in the paper's default
//! current, several per second at 1 m/s sway in 0.3 m/s; see
//! `docs/plant.md`).
//!
//! The true plant then differs from the controller's prediction by the
//! current (relative-velocity drag and added-mass forces), the fins' use of
//! the relative speed, the actuator lags and saturation — the mismatch the
//! paper's feedback compensation (Eqs. 10–12) corrects. Beyond the actuator
//! limits the commands saturate and the achieved acceleration is smaller
//! than commanded (no hidden "magic" force).
//!
//! ## References
//! * T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion
//!   Control*, 2nd ed., Wiley 2021, §15 (feedback linearization).
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698, Eqs. 5, 8–9.

use super::actuators::{ActuatorSet, ACT_MAIN, N_ACT};
use super::model::Remus;

/// Actuator commands for the acceleration command `accel` at body velocity
/// `nu` (over ground) and pitch `theta`, given the actuators' present state
/// `actual` (used to account for the fins' present angles) and the
/// disturbance estimate `d_hat` (N, N·m; zeros without observer), which is
/// subtracted from the force demand.
pub fn inner_loop(
    model: &Remus,
    set: &ActuatorSet,
    nu: &[f64; 5],
    theta: f64,
    actual: &[f64; N_ACT],
    accel: &[f64; 5],
    d_hat: &[f64; 5],
) -> [f64; N_ACT] {
    let lead = set.time_constant[ACT_MAIN];
    let mut nu_ahead = *nu;
    for k in 0..5 {
        nu_ahead[k] += lead * accel[k];
    }
    let theta_ahead = theta + lead * nu[3];
    let mut tau = model.inverse_dynamics(&nu_ahead, theta_ahead, accel);
    for k in 0..5 {
        tau[k] -= d_hat[k];
    }
    set.allocate(&tau, nu_ahead[0], actual)
}
