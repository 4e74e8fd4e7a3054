//! The crate's small geometry: the Euclidean distance of two points
//! ([`dist`], used for the obstacle and inter-vehicle distances of the
//! avoidance cost J3, Eq. 16, and the window's d_i, Eq. 30), the angle wrap
//! of the attitude errors (J4, Eq. 17, and the heading metric GS of Section
//! 5.3, [`wrap_angle`]), and a spherical zone ([`Sphere`]: an obstacle of
//! radius R_l with its danger and warning zones R_l + R_danger and
//! R_l + R_warning, the paper's Sections 2 and 5.1; `docs/method.md` §3 grows
//! them by margins).
//!
//! Points are `[f64; 3]` (earth frame, z up) throughout the crate; nalgebra's
//! [`Point3`] converts to and from them (`Point3::from(a)`, `p.into()`). The
//! arithmetic is written out so that every result is bit for bit the one of
//! the expressions it replaces. This module imports nothing else of the
//! crate.
//!
//! ```
//! use auv_formation::geom::{dist, wrap_angle, Sphere};
//! use nalgebra::Point3;
//! use std::f64::consts::PI;
//!
//! assert_eq!(dist([0.0, 0.0, 0.0], [3.0, 4.0, 12.0]), 13.0);
//! // nalgebra points convert to the arrays the crate uses
//! let (p, q) = (Point3::new(1.0, 2.0, 2.0), Point3::origin());
//! assert_eq!(dist(p.into(), q.into()), 3.0);
//!
//! assert_eq!(wrap_angle(-PI), PI); // the range is (−π, π]
//! assert!((wrap_angle(2.5 * PI) - 0.5 * PI).abs() < 1e-12);
//!
//! // an obstacle of radius 10 m with the paper's zones (20 m, 50 m)
//! let o = Sphere::new([100.0, 0.0, -20.0], 10.0);
//! assert_eq!(o.danger_radius(20.0), 30.0);
//! assert_eq!(o.warning_radius(50.0), 60.0);
//! ```

use nalgebra::Point3;

/// The Euclidean distance |a − b|, computed as
/// `((a0−b0)² + (a1−b1)² + (a2−b2)²).sqrt()` in that order.
#[inline]
pub fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// Wrap an angle to (−π, π] (−π itself maps to π). An angle already in the
/// range is returned unchanged; a non-finite angle gives NaN (NaN passes
/// through).
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::PI;
    if a > -PI && a <= PI {
        return a;
    }
    let w = (a + PI).rem_euclid(2.0 * PI) - PI;
    if w <= -PI {
        w + 2.0 * PI
    } else {
        w
    }
}

/// A spherical zone: an obstacle's body of radius R_l about its centre, from
/// which its danger zone (radius R_l + R_danger) and warning zone
/// (R_l + R_warning) follow (paper Table 3; `docs/method.md` §3).
///
/// The radii are the sums `R_l + R_zone`, evaluated first; callers that grow
/// a zone by margins add them afterwards (`danger_radius(r) + margin + …`),
/// left to right as everywhere in the crate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    /// Centre (earth frame, z up), m.
    pub center: [f64; 3],
    /// Radius R_l, m.
    pub radius: f64,
}

impl Sphere {
    /// The sphere of `radius` about `center`.
    #[inline]
    pub const fn new(center: [f64; 3], radius: f64) -> Self {
        Sphere { center, radius }
    }

    /// The sphere of `radius` about a nalgebra point.
    #[inline]
    pub fn from_point(center: Point3<f64>, radius: f64) -> Self {
        Sphere::new(center.into(), radius)
    }

    /// The centre as a nalgebra point.
    #[inline]
    pub fn center_point(&self) -> Point3<f64> {
        Point3::from(self.center)
    }

    /// Radius of the danger zone, `R_l + r_danger`.
    #[inline]
    pub fn danger_radius(&self, r_danger: f64) -> f64 {
        self.radius + r_danger
    }

    /// Radius of the warning zone, `R_l + r_warning`.
    #[inline]
    pub fn warning_radius(&self, r_warning: f64) -> f64 {
        self.radius + r_warning
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn dist_is_the_written_out_expression() {
        let pts: [[f64; 3]; 4] = [
            [0.0, 0.0, 0.0],
            [1.0, -2.0, 3.5],
            [1e-3, 7e5, -0.25],
            [-310.125, 0.1, 0.2],
        ];
        for a in pts {
            for b in pts {
                let want =
                    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
                assert_eq!(dist(a, b).to_bits(), want.to_bits());
                assert_eq!(dist(a, b).to_bits(), dist(b, a).to_bits());
            }
        }
        assert_eq!(dist([1.0, 2.0, 3.0], [4.0, 6.0, 3.0]), 5.0);
        assert!(dist([f64::NAN, 0.0, 0.0], [0.0; 3]).is_nan());
    }

    #[test]
    fn wrap_angle_edges() {
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
        assert_eq!(wrap_angle(0.0), 0.0);
        assert_eq!(wrap_angle(-0.5), -0.5);
        // just outside the range on either side
        let above = wrap_angle(PI + 1e-9);
        assert!(above < 0.0 && (above + PI - 1e-9).abs() < 1e-14, "{above}");
        let below = wrap_angle(-PI - 1e-9);
        assert!(below > 0.0 && (below - PI + 1e-9).abs() < 1e-14, "{below}");
        // large multiples land in (−π, π] on the same direction
        for a in [3.0 * PI, -3.0 * PI, 7.25 * PI, -100.5, 1e6, -1e6, 2.0 * PI] {
            let w = wrap_angle(a);
            assert!(w > -PI && w <= PI, "{a} → {w}");
            assert!((w.sin() - a.sin()).abs() < 1e-9, "{a} → {w}");
            assert!((w.cos() - a.cos()).abs() < 1e-9, "{a} → {w}");
        }
        // non-finite: NaN passes through, ±∞ give NaN
        assert!(wrap_angle(f64::NAN).is_nan());
        assert!(wrap_angle(f64::INFINITY).is_nan());
        assert!(wrap_angle(f64::NEG_INFINITY).is_nan());
    }

    #[test]
    fn sphere_radii_are_the_sums() {
        let o = Sphere::new([1.0, 2.0, 3.0], 12.5);
        assert_eq!(o.danger_radius(20.0), 32.5);
        assert_eq!(o.warning_radius(50.0), 62.5);
        // bit for bit the sum R + r, and margins added after it
        for (r, z, m) in [(0.1, 0.2, 0.3), (7.3, 1e-9, 3.0), (1e3, 0.7, 1e-12)] {
            let o = Sphere::new([0.0; 3], r);
            assert_eq!(o.danger_radius(z).to_bits(), (r + z).to_bits());
            assert_eq!((o.danger_radius(z) + m).to_bits(), (r + z + m).to_bits());
            assert_eq!(o.warning_radius(z).to_bits(), (r + z).to_bits());
        }
        let p = Point3::new(4.0, -5.0, 6.0);
        let s = Sphere::from_point(p, 2.0);
        assert_eq!(s.center, [4.0, -5.0, 6.0]);
        assert_eq!(s.center_point(), p);
    }
}
