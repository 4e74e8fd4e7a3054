//! Kinematics of the 5-DOF vehicle (paper Eq. 7; `docs/plant.md`, "Frames and
//! sign conventions"), written for the project's **z-up** earth frame. The
//! same function is the kinematic part of the controller's prediction model
//! (Eqs. 8–9).
//!
//! ## Frames and signs
//! * Earth frame: x, y horizontal, **z up** (depth is negative), right-handed.
//! * Pose η = (x, y, z, θ, ψ): ψ (yaw) is measured from +x toward +y
//!   (counter-clockwise seen from above); θ (pitch) is the elevation of the
//!   bow above the horizontal: **positive θ = nose up**.
//! * Body velocity ν = (u, v, w, q, r) over ground: u along the bow, v toward
//!   the body's left (port; equals +y when ψ = θ = 0), w toward the body's top
//!   (equals +z when θ = 0), q = θ̇ (nose-up rate), r = yaw rate about the
//!   body's top axis (ψ̇ = r / cos θ). There is no roll (φ ≡ 0).
//!
//! The body axes in earth coordinates are the columns of R(θ, ψ):
//! bow (cψcθ, sψcθ, sθ), left (−sψ, cψ, 0), top (−cψsθ, −sψsθ, cθ), so
//!
//! ```text
//! ẋ = u cψ cθ − v sψ − w cψ sθ
//! ẏ = u sψ cθ + v cψ − w sψ sθ
//! ż = u sθ + w cθ
//! θ̇ = q
//! ψ̇ = r / cθ
//! ```
//!
//! This is the paper's Eq. 7 (z down, w down) with z → −z and w → −w; its
//! ż = −u sθ + w cθ becomes ż = u sθ + w cθ: positive surge with the nose up
//! climbs (ż > 0).
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698, Eq. 7.
//! * T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion
//!   Control*, 2nd ed., Wiley 2021, §2.2 (Euler-angle kinematics).

/// The time derivative of the pose, η̇ = J(η) ν (Eq. 7 in the z-up frame).
///
/// At |θ| = 90° the yaw equation is singular; the result is then non-finite
/// (scenarios keep |θ| < 80°).
pub fn eta_dot(eta: &[f64; 5], nu: &[f64; 5]) -> [f64; 5] {
    eta_dot_trig(&pose_trig(eta), nu)
}

/// sin θ, cos θ, sin ψ, cos ψ of a pose, the only part of J(η) that depends
/// on it (a caller stepping many candidates from one pose computes it once).
#[inline]
pub fn pose_trig(eta: &[f64; 5]) -> [f64; 4] {
    let (st, ct) = eta[3].sin_cos();
    let (sp, cp) = eta[4].sin_cos();
    [st, ct, sp, cp]
}

/// [`eta_dot`] from the pose's [`pose_trig`] (the same bits).
#[inline]
pub fn eta_dot_trig(trig: &[f64; 4], nu: &[f64; 5]) -> [f64; 5] {
    let [st, ct, sp, cp] = *trig;
    let [u, v, w, q, r] = *nu;
    [
        u * cp * ct - v * sp - w * cp * st,
        u * sp * ct + v * cp - w * sp * st,
        u * st + w * ct,
        q,
        r / ct,
    ]
}

/// The body axes (bow, left, top) in earth coordinates: the columns of R(θ, ψ).
pub fn body_axes(theta: f64, psi: f64) -> [[f64; 3]; 3] {
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    [
        [cp * ct, sp * ct, st],
        [-sp, cp, 0.0],
        [-cp * st, -sp * st, ct],
    ]
}

/// An earth-frame vector expressed in body axes (Rᵀ a).
pub fn earth_to_body(theta: f64, psi: f64, a: [f64; 3]) -> [f64; 3] {
    let ax = body_axes(theta, psi);
    [dot(ax[0], a), dot(ax[1], a), dot(ax[2], a)]
}

/// A body-frame vector expressed in earth axes (R b).
pub fn body_to_earth(theta: f64, psi: f64, b: [f64; 3]) -> [f64; 3] {
    let ax = body_axes(theta, psi);
    [
        ax[0][0] * b[0] + ax[1][0] * b[1] + ax[2][0] * b[2],
        ax[0][1] * b[0] + ax[1][1] * b[1] + ax[2][1] * b[2],
        ax[0][2] * b[0] + ax[1][2] * b[1] + ax[2][2] * b[2],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_are_orthonormal_and_right_handed() {
        let ax = body_axes(0.3, -1.2);
        for i in 0..3 {
            for j in 0..3 {
                let d = dot(ax[i], ax[j]);
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((d - want).abs() < 1e-15);
            }
        }
        // bow × left = top
        let (a, b) = (ax[0], ax[1]);
        let c = [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ];
        for k in 0..3 {
            assert!((c[k] - ax[2][k]).abs() < 1e-15);
        }
    }

    #[test]
    fn eta_dot_is_r_times_nu() {
        let eta = [0.0, 0.0, 0.0, 0.2, 0.7];
        let nu = [1.2, -0.3, 0.4, 0.0, 0.0];
        let e = eta_dot(&eta, &nu);
        let b = body_to_earth(0.2, 0.7, [1.2, -0.3, 0.4]);
        for k in 0..3 {
            assert!((e[k] - b[k]).abs() < 1e-15);
        }
        let back = earth_to_body(0.2, 0.7, b);
        for k in 0..3 {
            assert!((back[k] - nu[k]).abs() < 1e-15);
        }
    }

    #[test]
    fn nose_up_climbs() {
        let e = eta_dot(&[0.0, 0.0, -100.0, 0.1, 0.0], &[1.0, 0.0, 0.0, 0.0, 0.0]);
        assert!(e[2] > 0.0);
        assert!((e[2] - 0.1f64.sin()).abs() < 1e-15);
    }
}
