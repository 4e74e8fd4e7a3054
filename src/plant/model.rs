//! The 5-DOF rigid-body model of the REMUS 100 (paper Eq. 5; `docs/plant.md`,
//! "Vehicle model"):
//!
//! ```text
//! M_RB ν̇ + C_RB(ν) ν + M_A ν̇_r + C_A(ν_r) ν_r + D(ν_r) ν_r + g(η) = τ,
//! ν_r = ν − ν_c
//! ```
//!
//! with ν over ground and ν_r relative to the water (the current ν_c is
//! irrotational; its body-frame rate ν̇_c enters through the added mass). The
//! roll degree of freedom is removed (p ≡ 0, φ ≡ 0; its row and column are
//! dropped from the 6-DOF matrices).
//!
//! ## Parameter set (one source)
//! Fossen's REMUS 100 model (Python Vehicle Simulator `vehicles/remus100.py`,
//! MSS `remus100.m`; Fossen 2021 §8.4.2), built from the hull geometry:
//! L = 1.6 m, D = 0.19 m, prolate spheroid a = L/2, b = D/2, ρ = 1026 kg/m³,
//! m = (4/3)πρab² = 31.03 kg (W = B, neutral), CG 0.02 m below the CB (= the
//! origin), I_x = (2/5)mb², I_y = I_z = (1/5)m(a² + b²) = 4.028 kg·m²; added mass
//! from Lamb's k-factors of the spheroid (surge 0.84 kg, sway/heave 29.44 kg,
//! pitch/yaw 3.43 kg·m²).
//!
//! * Linear damping from the source's time constants: surge, sway and heave
//!   M_ii/20 s, pitch 2ζω_θM_qq with ζ = 0.8 and ω_θ = √(W z_g / M_qq), yaw
//!   M_rr/5 s (the current Python source; an older version used 1 s). The
//!   source fades the surge/sway/yaw terms with e^{−3U}; here they are kept
//!   constant, so that the terminal speed has a closed form (in surge at
//!   1.5 m/s the linear term is 17 % of the quadratic drag).
//! * Quadratic surge drag ½ρ C_d πb² |u_r| u_r with C_d = 0.42 (Allen et al.
//!   2000): 6.11 kg/m.
//! * Cross-flow drag by strip theory over the hull, local flow v_r + x r
//!   (sway/yaw) and w_r − x q (heave/pitch, Fossen frame), 2-D drag
//!   coefficient C_d,2D = 1.198 from Hoerner's curve for a circular section:
//!   ½ρ D C_d,2D L = 186.8 kg/m at r = q = 0. The strip integrals are
//!   evaluated exactly ([`crossflow_integrals`]).
//! * Restoring: z_g W sin θ in pitch only (W = B).
//! * Coriolis/centripetal: rigid body (with the CG offset) and added mass, in
//!   the form C(ν)ν = [ω × p₁; v × p₁ + ω × p₂], p = Mν. The hull's Munk
//!   moments (v × p₁ of the added mass: (X_u̇ − Z_ẇ)uw, (Y_v̇ − X_u̇)uv) are
//!   omitted, following the source, which zeroes those entries of C_A ("only
//!   linear damping is used"; it keeps a small X_u̇·uw remnant in pitch, here
//!   dropped too): on the real vehicle the fins' lift balances them, and
//!   without fins they would make the hull directionally unstable.
//!
//! **Cross-flow drag check.** Public "Prestero" coefficient tables disagree by
//! 10× on Y_v|v| = Z_w|w| (−131 vs −1310 kg/m). Prestero's definition is
//! Y_v|v| = −½ρ c_dc ∫ 2R(x) dx with c_dc = 1.1 over his 1.33 m hull
//! (D = 0.191 m): the projected area is about 0.23 m², giving ≈ −130 kg/m. So
//! −131 kg/m is the physically consistent value and −1310 a transcription
//! error (it would mean a sectional drag coefficient of ≈ 11). Fossen's
//! strip-theory value for the 1.6 m spheroid-length hull, 186.8 kg/m, agrees
//! with −131 kg/m within the ratio of the hull lengths and shapes (1.4×);
//! it is the one used here, as part of the single Fossen parameter set.
//! (MSS's `crossFlowDrag.m` sums 21 strips of L/20, i.e. over 1.05 L, which is
//! where the value ≈ 196 kg/m quoted for it comes from.)
//!
//! ## Internal frame
//! The equations are evaluated in Fossen's body frame (x forward, y
//! starboard, z down, q nose-up, r clockwise) and mapped to the project's
//! z-up body frame (see [`super::kinematics`]) by S = diag(1, −1, −1, 1, −1),
//! which applies equally to velocities, accelerations and forces.
//!
//! ## References
//! * T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion
//!   Control*, 2nd ed., Wiley 2021, §6–8 (m2c, cross-flow drag, REMUS 100).
//! * T. I. Fossen, Python Vehicle Simulator, `vehicles/remus100.py`;
//!   Marine Systems Simulator (MSS), `remus100.m`, `crossFlowDrag.m`.
//! * T. Prestero, *Verification of a Six-Degree of Freedom Simulation Model
//!   for the REMUS Autonomous Underwater Vehicle*, MSc thesis, MIT/WHOI 2001.
//! * B. Allen et al., "REMUS: a small, low cost AUV", OCEANS 2000.
//! * S. F. Hoerner, *Fluid-Dynamic Drag*, 1965 (cross-flow drag of a cylinder).

use serde::{Deserialize, Serialize};

/// Density of sea water, kg/m³.
pub const RHO: f64 = 1026.0;
/// Gravitational acceleration, m/s².
pub const G: f64 = 9.81;
/// Hull length, m.
pub const LENGTH: f64 = 1.6;
/// Hull diameter, m.
pub const DIAMETER: f64 = 0.19;
/// CG below the CB (the body origin), m.
pub const Z_G: f64 = 0.02;
/// Hull drag coefficient (Allen et al. 2000).
pub const CD_HULL: f64 = 0.42;
/// 2-D cross-flow drag coefficient of a circular section (Hoerner).
pub const CD_CROSSFLOW: f64 = 1.198;
/// Vertical (yaw) rudder area, m² (single tail rudder of the source).
pub const RUDDER_AREA: f64 = 0.10 * 0.05;
/// Vertical rudder lift coefficient per rad.
pub const RUDDER_LIFT: f64 = 0.5;
/// Horizontal (pitch) rudder area, m² (double stern plane of the source).
pub const STERN_PLANE_AREA: f64 = 2.0 * 0.10 * 0.05;
/// Horizontal rudder lift coefficient per rad.
pub const STERN_PLANE_LIFT: f64 = 0.7;
/// Longitudinal position of both rudders (tail), m.
pub const X_FIN: f64 = -LENGTH / 2.0;

/// S = diag(1, −1, −1, 1, −1): project body frame ↔ Fossen body frame.
const S: [f64; 5] = [1.0, -1.0, -1.0, 1.0, -1.0];

/// The derived constants of the REMUS 100 model (all SI). Construct with
/// [`Remus::new`]; the fields are public for inspection and tests.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Remus {
    /// Mass, kg.
    pub mass: f64,
    /// Moments of inertia about the CG (I_x, I_y, I_z), kg·m².
    pub inertia: [f64; 3],
    /// Added mass (surge, sway, heave, pitch, yaw), kg and kg·m².
    pub added_mass: [f64; 5],
    /// Diagonal of M = M_RB + M_A in (u, v, w, q, r).
    pub m_diag: [f64; 5],
    /// The surge–pitch coupling m z_g of M_RB (the only off-diagonal term).
    pub m_coupling: f64,
    /// Linear damping coefficients (u, v, w, q, r).
    pub d_lin: [f64; 5],
    /// Quadratic surge drag ½ρC_dπb², kg/m.
    pub x_uu: f64,
    /// Sectional cross-flow coefficient ½ρ D C_d,2D, kg/m².
    pub k_crossflow: f64,
    /// Weight W = buoyancy B, N.
    pub weight: f64,
    m_inv_uq: [[f64; 2]; 2],
}

impl Default for Remus {
    fn default() -> Self {
        Self::new()
    }
}

impl Remus {
    /// The model of the module docs.
    pub fn new() -> Self {
        use std::f64::consts::PI;
        let a = LENGTH / 2.0;
        let b = DIAMETER / 2.0;
        let m = 4.0 / 3.0 * PI * RHO * a * b * b;
        let ix = 0.4 * m * b * b;
        let iy = 0.2 * m * (a * a + b * b);
        let iz = iy;
        // Lamb's k-factors of a prolate spheroid
        let e = (1.0 - (b / a).powi(2)).sqrt();
        let ln = ((1.0 + e) / (1.0 - e)).ln();
        let alpha0 = 2.0 * (1.0 - e * e) / e.powi(3) * (0.5 * ln - e);
        let beta0 = 1.0 / (e * e) - (1.0 - e * e) / (2.0 * e.powi(3)) * ln;
        let k1 = alpha0 / (2.0 - alpha0);
        let k2 = beta0 / (2.0 - beta0);
        let kp = e.powi(4) * (beta0 - alpha0)
            / ((2.0 - e * e) * (2.0 * e * e - (2.0 - e * e) * (beta0 - alpha0)));
        let added = [m * k1, m * k2, m * k2, kp * iy, kp * iy];
        let m_diag = [
            m + added[0],
            m + added[1],
            m + added[2],
            iy + m * Z_G * Z_G + added[3],
            iz + added[4],
        ];
        let w = m * G;
        let w_pitch = (w * Z_G / m_diag[3]).sqrt();
        let d_lin = [
            m_diag[0] / 20.0,
            m_diag[1] / 20.0,
            m_diag[2] / 20.0,
            m_diag[3] * 2.0 * 0.8 * w_pitch,
            m_diag[4] / 5.0,
        ];
        let c = m * Z_G;
        let det = m_diag[0] * m_diag[3] - c * c;
        let m_inv_uq = [[m_diag[3] / det, -c / det], [-c / det, m_diag[0] / det]];
        Remus {
            mass: m,
            inertia: [ix, iy, iz],
            added_mass: added,
            m_diag,
            m_coupling: c,
            d_lin,
            x_uu: 0.5 * RHO * CD_HULL * PI * b * b,
            k_crossflow: 0.5 * RHO * DIAMETER * CD_CROSSFLOW,
            weight: w,
            m_inv_uq,
        }
    }

    /// M ν̇ in the project frame for a given ν̇ (the inertia term).
    pub fn mass_times(&self, a: &[f64; 5]) -> [f64; 5] {
        let f = map(a);
        let mut out = [0.0; 5];
        for k in 0..5 {
            out[k] = self.m_diag[k] * f[k];
        }
        out[0] += self.m_coupling * f[3];
        out[3] += self.m_coupling * f[0];
        map(&out)
    }

    /// M⁻¹ b in the project frame.
    pub fn mass_solve(&self, b: &[f64; 5]) -> [f64; 5] {
        let f = map(b);
        let mut out = [0.0; 5];
        for k in [1, 2, 4] {
            out[k] = f[k] / self.m_diag[k];
        }
        out[0] = self.m_inv_uq[0][0] * f[0] + self.m_inv_uq[0][1] * f[3];
        out[3] = self.m_inv_uq[1][0] * f[0] + self.m_inv_uq[1][1] * f[3];
        map(&out)
    }

    /// The hydrodynamic, Coriolis and restoring forces on the left-hand side,
    /// `C_RB(ν)ν + C_A(ν_r)ν_r + D(ν_r)ν_r + g(θ)`, in the project frame.
    ///
    /// `nu` is the body velocity over ground, `nu_r` relative to the water.
    pub fn passive_forces(&self, nu: &[f64; 5], nu_r: &[f64; 5], theta: f64) -> [f64; 5] {
        let n = map(nu);
        let nr = map(nu_r);
        let m = self.mass;
        let c = self.m_coupling;
        let mut f = [0.0; 5];
        // rigid body: p1 = m v + m zg (q, 0, 0)... , p2 = m zg (-v, u, 0) + I ω
        let (u, v, w, q, r) = (n[0], n[1], n[2], n[3], n[4]);
        let om = [0.0, q, r];
        let p1 = [m * u + c * q, m * v, m * w];
        let iy = self.inertia[1] + m * Z_G * Z_G;
        let p2 = [-c * v, c * u + iy * q, self.inertia[2] * r];
        let f_rb = cross(om, p1);
        let m_rb = add(cross([u, v, w], p1), cross(om, p2));
        f[0] += f_rb[0];
        f[1] += f_rb[1];
        f[2] += f_rb[2];
        f[3] += m_rb[1];
        f[4] += m_rb[2];
        // added mass, relative velocity, Munk moments omitted (see module docs)
        let a = &self.added_mass;
        let pa = [a[0] * nr[0], a[1] * nr[1], a[2] * nr[2]];
        let f_a = cross(om, pa);
        f[0] += f_a[0];
        f[1] += f_a[1];
        f[2] += f_a[2];
        // linear damping
        for k in 0..5 {
            f[k] += self.d_lin[k] * nr[k];
        }
        // quadratic surge drag
        f[0] += self.x_uu * nr[0].abs() * nr[0];
        // cross-flow drag, strip theory (exact integrals)
        let (y, nn) = crossflow_integrals(nr[1], r);
        let (z, mz) = crossflow_integrals(nr[2], -q);
        let mm = -mz;
        let k = self.k_crossflow;
        f[1] += k * y;
        f[2] += k * z;
        f[3] += k * mm;
        f[4] += k * nn;
        // restoring
        f[3] += Z_G * self.weight * theta.sin();
        map(&f)
    }

    /// The body acceleration ν̇ (project frame) of the true plant:
    /// `M⁻¹ (τ − passive_forces(ν, ν_r, θ) + M_A ν̇_c)`, with `nu_c_dot` the
    /// body-frame rate of the current's velocity (u̇_c, v̇_c, ẇ_c).
    pub fn acceleration(
        &self,
        nu: &[f64; 5],
        nu_r: &[f64; 5],
        theta: f64,
        tau: &[f64; 5],
        nu_c_dot: &[f64; 3],
    ) -> [f64; 5] {
        let p = self.passive_forces(nu, nu_r, theta);
        let mut b = [0.0; 5];
        for k in 0..5 {
            b[k] = tau[k] - p[k];
        }
        for k in 0..3 {
            b[k] += self.added_mass[k] * nu_c_dot[k];
        }
        self.mass_solve(&b)
    }

    /// Inverse dynamics on the nominal model (calm water, ν_r = ν): the
    /// generalized force τ that gives the body acceleration `accel` at
    /// velocity `nu` and pitch `theta`.
    pub fn inverse_dynamics(&self, nu: &[f64; 5], theta: f64, accel: &[f64; 5]) -> [f64; 5] {
        let ma = self.mass_times(accel);
        let p = self.passive_forces(nu, nu, theta);
        let mut t = [0.0; 5];
        for k in 0..5 {
            t[k] = ma[k] + p[k];
        }
        t
    }

    /// Steady surge speed in calm water for a constant surge force `x` (N):
    /// the root of d_u u + X_uu u|u| = x.
    pub fn terminal_surge_speed(&self, x: f64) -> f64 {
        let (d, k) = (self.d_lin[0], self.x_uu);
        let s = x.signum();
        s * (-d + (d * d + 4.0 * k * x.abs()).sqrt()) / (2.0 * k)
    }
}

/// ∫ U|U| dx and ∫ x U|U| dx over the hull x ∈ [−L/2, L/2] for the local
/// cross-flow U = a + b x. The integrand is a polynomial of degree ≤ 3 on each
/// side of the root x₀ = −a/b, so splitting there and using 2-point
/// Gauss–Legendre on each piece is exact.
pub fn crossflow_integrals(a: f64, b: f64) -> (f64, f64) {
    let (lo, hi) = (-LENGTH / 2.0, LENGTH / 2.0);
    let mut f = 0.0;
    let mut m = 0.0;
    let mut piece = |p: f64, q: f64| {
        let c = 0.5 * (p + q);
        let h = 0.5 * (q - p);
        let d = h / 3f64.sqrt();
        for x in [c - d, c + d] {
            let u = a + b * x;
            let g = u.abs() * u * h;
            f += g;
            m += x * g;
        }
    };
    let x0 = if b != 0.0 { -a / b } else { f64::INFINITY };
    if x0 > lo && x0 < hi {
        piece(lo, x0);
        piece(x0, hi);
    } else {
        piece(lo, hi);
    }
    (f, m)
}

fn map(a: &[f64; 5]) -> [f64; 5] {
    [
        a[0] * S[0],
        a[1] * S[1],
        a[2] * S[2],
        a[3] * S[3],
        a[4] * S[4],
    ]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_match_the_source() {
        let r = Remus::new();
        assert!((r.mass - 31.03).abs() < 0.01, "{}", r.mass);
        assert!((r.inertia[1] - 4.028).abs() < 0.01);
        let want = [0.84, 29.44, 29.44, 3.43, 3.43];
        for k in 0..5 {
            assert!(
                (r.added_mass[k] - want[k]).abs() < 0.01,
                "{k}: {:?}",
                r.added_mass
            );
        }
        let want = [31.87, 60.47, 60.47, 7.47, 7.45];
        for k in 0..5 {
            assert!((r.m_diag[k] - want[k]).abs() < 0.01, "{k}: {:?}", r.m_diag);
        }
        assert!((r.x_uu - 6.11).abs() < 0.01, "{}", r.x_uu);
        assert!((r.k_crossflow * LENGTH - 186.8).abs() < 0.1);
        assert!((r.d_lin[3] - 10.79).abs() < 0.02, "{:?}", r.d_lin);
    }

    #[test]
    fn mass_solve_inverts_mass_times() {
        let r = Remus::new();
        let a = [0.3, -0.2, 0.1, 0.05, -0.4];
        let b = r.mass_times(&a);
        let back = r.mass_solve(&b);
        for k in 0..5 {
            assert!((back[k] - a[k]).abs() < 1e-14);
        }
    }

    #[test]
    fn inverse_dynamics_inverts_acceleration() {
        let r = Remus::new();
        let nu = [1.3, 0.2, -0.1, 0.03, 0.2];
        let a = [0.1, -0.2, 0.3, -0.05, 0.4];
        let tau = r.inverse_dynamics(&nu, 0.1, &a);
        let back = r.acceleration(&nu, &nu, 0.1, &tau, &[0.0; 3]);
        for k in 0..5 {
            assert!((back[k] - a[k]).abs() < 1e-12, "{k}");
        }
    }

    #[test]
    fn crossflow_integrals_are_exact() {
        // fine midpoint reference
        for (a, b) in [
            (0.7, 0.0),
            (0.3, 0.5),
            (-0.2, 1.1),
            (0.0, -0.4),
            (1.0, -0.2),
        ] {
            let n = 200_000;
            let dx = LENGTH / n as f64;
            let (mut f, mut m) = (0.0, 0.0);
            for i in 0..n {
                let x = -LENGTH / 2.0 + (i as f64 + 0.5) * dx;
                let u: f64 = a + b * x;
                f += u.abs() * u * dx;
                m += x * u.abs() * u * dx;
            }
            let (fe, me) = crossflow_integrals(a, b);
            assert!((fe - f).abs() < 1e-9 && (me - m).abs() < 1e-9, "{a} {b}");
        }
        let (f, m) = crossflow_integrals(1.0, 0.0);
        assert!((f - LENGTH).abs() < 1e-15 && m.abs() < 1e-15);
    }

    #[test]
    fn damping_dissipates() {
        let r = Remus::new();
        // power of the passive forces (without restoring) is non-negative
        for nu in [
            [1.0, 0.5, -0.3, 0.1, -0.2],
            [-0.5, -1.0, 0.7, -0.08, 0.3],
            [2.5, 0.0, 0.0, 0.0, 0.35],
        ] {
            let f = r.passive_forces(&nu, &nu, 0.0);
            let p: f64 = (0..5).map(|k| f[k] * nu[k]).sum();
            assert!(p > 0.0, "{nu:?}: {p}");
        }
    }
}
