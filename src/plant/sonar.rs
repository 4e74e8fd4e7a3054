//! The forward-looking sonar of each vehicle (paper Eq. 6; `docs/plant.md`,
//! "Sonar").
//!
//! Geometry. With (x_m, y_m, z_m) the target relative to the vehicle in its
//! **heading frame** (x along the heading ψ in the horizontal plane, y to the
//! left, z up: the cone is stabilised in pitch), Eq. 6 detects a point iff
//!
//! ```text
//! x_m > 0,  |y_m| / √(x_m² + y_m²) ≤ sin(α/2),  |z_m| / √(x_m² + y_m²) ≤ sin(β/2),
//! √(x_m² + y_m² + z_m²) ≤ R_v.
//! ```
//!
//! In range r, bearing b = atan2(y_m, x_m) and elevation e = atan2(z_m, √(x_m² + y_m²))
//! this is the "angular box" r ≤ R_v, |b| ≤ α/2, |e| ≤ e_max with
//! **e_max = atan(sin(β/2))** — Eq. 6 as written compares a tangent with a
//! sine, so for β = 60° the vertical half-aperture is 26.57°, not 30°. The
//! formula is implemented as written.
//!
//! Detection rules ([`SonarDetection`]):
//! * `centre`: the obstacle's centre satisfies Eq. 6;
//! * `any-part`: some point of the sphere lies in the region — computed
//!   exactly: the region is the union of the segments [0, R_v]·û over the
//!   directions û of the angular box, the distance from the centre c to the
//!   segment along û grows with the angle γ between ĉ and û, so the distance
//!   from c to the region is that of the segment at the smallest angle γ_min
//!   (0 inside the box; otherwise the angle to the nearer bearing edge — a
//!   great-circle arc — or, at bearings inside the aperture, to the
//!   elevation edge |e_c| − e_max), and the sphere is seen iff that distance
//!   is ≤ its radius. A vehicle inside a sphere sees it.
//!
//! Panning head. With `pan_amplitude_deg` A > 0 the head of a mechanically
//! scanned sonar sweeps the cone from side to side relative to the heading:
//! the cone points along ψ + φ(t), with φ a triangle wave of amplitude A
//! and angular speed ω = `pan_rate_deg`, φ(0) = 0, rising first
//! ([`Sonar::pan`]). Eq. 6 holds in the frame of the head; contacts keep
//! their bearing in the heading frame. A = 0 is Eq. 6 with the head fixed.
//!
//! A [`Contact`] carries what a sonar measures — no identity.
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698, Eq. 6 (R_v = 100 m,
//!   α = 30°, β = 60°).

use crate::config::{SonarConfig, SonarDetection};
use serde::{Deserialize, Serialize};

/// One sonar return.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Contact {
    /// The obstacle's centre, m (earth frame).
    pub position: [f64; 3],
    /// Its radius, m.
    pub radius: f64,
    /// Distance from the vehicle to the centre, m.
    pub range: f64,
    /// Bearing of the centre in the heading frame, rad (+ to the left, i.e.
    /// counter-clockwise like ψ).
    pub bearing: f64,
    /// Elevation of the centre above the heading frame's horizontal plane, rad.
    pub elevation: f64,
}

/// The cone of Eq. 6 with its detection rule.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sonar {
    /// Range R_v, m.
    pub range: f64,
    /// Half horizontal aperture α/2, rad.
    pub half_bearing: f64,
    /// Largest |elevation|, atan(sin(β/2)), rad.
    pub max_elevation: f64,
    /// Detection rule.
    pub detection: SonarDetection,
    /// Half-width of the head's pan, rad (0 = fixed head).
    pub pan_amplitude: f64,
    /// Angular speed of the head, rad/s.
    pub pan_rate: f64,
}

impl Sonar {
    /// The sonar of a (validated) configuration.
    pub fn new(cfg: &SonarConfig) -> Self {
        Sonar {
            range: cfg.range,
            half_bearing: (cfg.horizontal_aperture_deg / 2.0).to_radians(),
            max_elevation: (cfg.vertical_aperture_deg / 2.0).to_radians().sin().atan(),
            detection: cfg.detection,
            pan_amplitude: cfg.pan_amplitude_deg.to_radians(),
            pan_rate: cfg.pan_rate_deg.to_radians(),
        }
    }

    /// The head's angle relative to the heading at time `t`, rad: a triangle
    /// wave of amplitude `pan_amplitude` at speed `pan_rate`, 0 at t = 0 and
    /// rising first (+ to the left); 0 for a fixed head.
    pub fn pan(&self, t: f64) -> f64 {
        let a = self.pan_amplitude;
        if a <= 0.0 {
            return 0.0;
        }
        // distance travelled along the zig-zag, folded into one period 4a
        let x = (self.pan_rate * t + a).rem_euclid(4.0 * a);
        if x <= 2.0 * a {
            x - a
        } else {
            3.0 * a - x
        }
    }

    /// The direction the cone points in at time `t` for a vehicle with yaw
    /// `psi`, rad.
    pub fn look(&self, psi: f64, t: f64) -> f64 {
        psi + self.pan(t)
    }

    /// `target − vehicle` in the heading frame of a vehicle with yaw `psi`.
    pub fn heading_frame(position: [f64; 3], psi: f64, target: [f64; 3]) -> [f64; 3] {
        let (s, c) = psi.sin_cos();
        let d = [
            target[0] - position[0],
            target[1] - position[1],
            target[2] - position[2],
        ];
        [c * d[0] + s * d[1], -s * d[0] + c * d[1], d[2]]
    }

    /// Eq. 6 for a point `m` in the heading frame.
    pub fn sees_point(&self, m: [f64; 3]) -> bool {
        let rh = m[0].hypot(m[1]);
        let r = (rh * rh + m[2] * m[2]).sqrt();
        m[0] > 0.0
            && m[1].abs() <= self.half_bearing.sin() * rh
            && m[2].abs() <= self.max_elevation.tan() * rh
            && r <= self.range
    }

    /// Whether any point of the sphere of radius `radius` centred at `m`
    /// (heading frame) lies in the cone (exact; see the module docs).
    pub fn sees_sphere(&self, m: [f64; 3], radius: f64) -> bool {
        let rc = (m[0] * m[0] + m[1] * m[1] + m[2] * m[2]).sqrt();
        if rc <= radius {
            return true;
        }
        let gamma = self.angle_to_box(m, rc);
        let (sg, cg) = gamma.sin_cos();
        let lambda = rc * cg;
        let d = if lambda <= 0.0 {
            rc
        } else if lambda <= self.range {
            rc * sg
        } else {
            (rc * rc + self.range * self.range - 2.0 * rc * self.range * cg)
                .max(0.0)
                .sqrt()
        };
        d <= radius
    }

    /// The smallest angle between the direction of `m` (norm `rc` > 0) and
    /// the angular box |b| ≤ α/2, |e| ≤ e_max.
    fn angle_to_box(&self, m: [f64; 3], rc: f64) -> f64 {
        let c = [m[0] / rc, m[1] / rc, m[2] / rc];
        let b = c[1].atan2(c[0]);
        let e = c[2].atan2(c[0].hypot(c[1]));
        let (bm, em) = (self.half_bearing, self.max_elevation);
        if b.abs() <= bm && e.abs() <= em {
            return 0.0;
        }
        let mut best = f64::INFINITY;
        if b.abs() <= bm {
            best = e.abs() - em;
        }
        let (se, ce) = em.sin_cos();
        for sign in [-1.0, 1.0] {
            let (sb, cb) = (sign * bm).sin_cos();
            let n = [-sb, cb, 0.0];
            let dir = [cb, sb, 0.0];
            let cn = c[0] * n[0] + c[1] * n[1];
            let a = c[0] * dir[0] + c[1] * dir[1];
            let el = c[2].atan2(a);
            if a > 0.0 && el.abs() <= em {
                best = best.min(cn.abs().clamp(0.0, 1.0).asin());
            } else {
                for zs in [-1.0, 1.0] {
                    let u = [ce * dir[0], ce * dir[1], zs * se];
                    best = best.min(angle(c, u));
                }
            }
        }
        best
    }

    /// The contact an obstacle gives a vehicle at `position` with yaw `psi`
    /// at time `t` (which places a panning head), if it is detected.
    pub fn detect(
        &self,
        position: [f64; 3],
        psi: f64,
        t: f64,
        center: [f64; 3],
        radius: f64,
    ) -> Option<Contact> {
        let look = self.look(psi, t);
        let m = Self::heading_frame(position, look, center);
        let seen = match self.detection {
            SonarDetection::Centre => self.sees_point(m),
            SonarDetection::AnyPart => self.sees_sphere(m, radius),
        };
        if !seen {
            return None;
        }
        let m = if look == psi {
            m
        } else {
            Self::heading_frame(position, psi, center)
        };
        let rh = m[0].hypot(m[1]);
        Some(Contact {
            position: center,
            radius,
            range: (rh * rh + m[2] * m[2]).sqrt(),
            bearing: m[1].atan2(m[0]),
            elevation: m[2].atan2(rh),
        })
    }
}

/// Angle between two unit vectors (accurate near 0 and π).
fn angle(a: [f64; 3], b: [f64; 3]) -> f64 {
    let cr = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    let s = (cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]).sqrt();
    let c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    s.atan2(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sonar() -> Sonar {
        Sonar::new(&SonarConfig::default())
    }

    /// Brute-force reference: sample the sphere densely.
    fn brute(s: &Sonar, m: [f64; 3], r: f64) -> bool {
        let n = 60;
        for i in 0..=n {
            for j in 0..(2 * n) {
                for k in 1..=8 {
                    let rr = r * k as f64 / 8.0;
                    let th = std::f64::consts::PI * i as f64 / n as f64;
                    let ph = std::f64::consts::PI * j as f64 / n as f64;
                    let p = [
                        m[0] + rr * th.sin() * ph.cos(),
                        m[1] + rr * th.sin() * ph.sin(),
                        m[2] + rr * th.cos(),
                    ];
                    if s.sees_point(p) {
                        return true;
                    }
                }
            }
        }
        false
    }

    #[test]
    fn sphere_rule_agrees_with_sampling() {
        let s = sonar();
        // cases clearly in or out (margin > sampling resolution)
        let cases = [
            ([50.0, 0.0, 0.0], 1.0, true),
            ([50.0, 20.0, 0.0], 8.0, true),
            ([50.0, 25.0, 0.0], 8.0, false),
            ([50.0, 0.0, 35.0], 10.0, true),
            ([50.0, 0.0, 45.0], 10.0, false),
            ([-20.0, 0.0, 0.0], 5.0, false),
            ([-20.0, 0.0, 0.0], 25.0, true),
            ([120.0, 0.0, 0.0], 15.0, false),
            ([120.0, 0.0, 0.0], 25.0, true),
            ([60.0, 30.0, 40.0], 12.0, false),
            ([60.0, 30.0, 40.0], 25.0, true),
        ];
        for (m, r, want) in cases {
            assert_eq!(s.sees_sphere(m, r), want, "{m:?} r={r}");
            assert_eq!(brute(&s, m, r), want, "brute {m:?} r={r}");
        }
    }
}
