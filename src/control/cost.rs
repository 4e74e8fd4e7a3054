//! The DMPC cost of one vehicle over its window (paper Eqs. 13–18;
//! `docs/method.md` §3) and the hard danger-zone constraint.
//!
//! ```text
//! J = λ1 J1 + λ2 J2 + λ3 J3 + λ4 J4 + λ5 J5  (+ safety layer)
//! J1 = Σ_j ‖y_p(k+j|k) − y_d(k+j)‖²_Wp                     formation / tracking
//! J2 = Σ_j ‖ẏ_p(k+j|k) − ẏ_d‖²_Q + Σ_j ‖att − att_d‖²_A    velocity consistency
//! J3 = Σ_l Σ_j κ_l,  κ = 1/(d² g1 + ε) in the danger zone,
//!                    κ = 1/(d² g2 + ε) in the warning zone, 0 outside
//! J4 = (1/P) Σ_j |ψ(k+j) − ψ(k+j−1)| + |θ(k+j) − θ(k+j−1)|   smoothness
//! J5 = Σ_j ‖u_c(k+j−1)‖²_R                                  energy
//! ```
//!
//! The paper's weights cannot keep a vehicle out of a danger zone
//! (`docs/method.md` §3, "Hard danger-zone constraint"), so a safety layer
//! is added:
//!
//! * every predicted point must stay outside each obstacle's danger zone grown
//!   by a static margin, the track's age inflation and a braking reserve
//!   v_c²/(2 a_b) (v_c the closing speed), and outside every other vehicle's
//!   danger zone grown by a margin; any violation adds
//!   `violation_penalty · (1 + depth)`, which dominates every other term
//!   (feasibility first: a feasible plan always beats an infeasible one, and
//!   among infeasible plans the shallower violation wins);
//! * a squared hinge `barrier_weight · (1 − s/band)²` in a band of width
//!   `band` outside that boundary (s the clearance) makes vehicles turn away
//!   before they reach it.
//!
//! Evaluation is allocation-free: the problem holds fixed-size arrays and
//! vectors whose capacity is reserved once.
//! J3 compares d² with the zone radii, and a body certainly beyond the
//! reach of the band and the constraint (its distance bounded through d²
//! with the largest possible braking reserve) costs no square root. The
//! results are the same bits as the plain formulas.

use super::model::{Model, VehicleState};
use crate::config::control::MAX_WINDOW;
use crate::config::{ControlConfig, ZonesConfig};
use crate::geom::{dist, wrap_angle, Sphere};

/// An obstacle as the cost sees it (from this vehicle's track).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObstacleTerm {
    /// Centre at the start of the window, m.
    pub center: [f64; 3],
    /// Estimated velocity, m/s (the centre moves with it over the window).
    pub velocity: [f64; 3],
    /// Radius R_l, m.
    pub radius: f64,
    /// Extra margin added to the danger zone (static + track age), m.
    pub margin: f64,
}

/// Another vehicle as the cost sees it (from its broadcast).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NeighborTerm {
    /// Its predicted positions at k+1 … k+P, m.
    pub positions: [[f64; 3]; MAX_WINDOW],
    /// Its predicted velocities at k+1 … k+P, m/s (0 for a stale one).
    pub velocities: [[f64; 3]; MAX_WINDOW],
    /// Extra margin added to the vehicle danger zone, m.
    pub margin: f64,
    /// Scale of the repulsive band around it (the leader does not yield to
    /// its followers: 0; the hard constraint always applies).
    pub band_weight: f64,
}

/// The weights and zone sizes of the cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CostWeights {
    /// λ1..λ5.
    pub lambda: [f64; 5],
    /// W_p diagonal.
    pub wp: [f64; 3],
    /// Q diagonal (ẋ ẏ ż q r).
    pub q: [f64; 5],
    /// Attitude weights (θ, ψ).
    pub attitude: [f64; 2],
    /// R diagonal.
    pub r: [f64; 5],
    /// g1, g2, ε.
    pub g: [f64; 3],
    /// R_danger, R_warning around obstacles, m.
    pub obstacle_zones: [f64; 2],
    /// Danger, warning distance between vehicles, m.
    pub vehicle_zones: [f64; 2],
    /// Repulsive band widths (obstacle, vehicle), m.
    pub bands: [f64; 2],
    /// Weight of the repulsive band.
    pub barrier_weight: f64,
    /// Deceleration of the braking reserve, m/s².
    pub braking_decel: f64,
    /// Penalty per unit of violation.
    pub violation_penalty: f64,
    /// Weight of commanding beyond the velocity limits.
    pub saturation_weight: f64,
}

impl CostWeights {
    /// From the controller and zone settings.
    pub fn new(c: &ControlConfig, z: &ZonesConfig) -> Self {
        CostWeights {
            lambda: c.lambda,
            wp: c.wp,
            q: c.q,
            attitude: c.attitude_weight,
            r: c.r,
            g: [c.g1, c.g2, c.epsilon],
            obstacle_zones: [z.obstacle_danger, z.obstacle_warning],
            vehicle_zones: [z.vehicle_danger, z.vehicle_warning],
            bands: [c.obstacle_band, c.vehicle_band],
            barrier_weight: c.barrier_weight,
            braking_decel: c.braking_decel,
            violation_penalty: c.violation_penalty,
            saturation_weight: c.saturation_weight,
        }
    }
}

/// The cost split into its terms (unweighted).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Terms {
    /// J1 formation / tracking.
    pub j1: f64,
    /// J2 velocity (and attitude) consistency.
    pub j2: f64,
    /// J3 avoidance (the paper's κ terms).
    pub j3: f64,
    /// J4 smoothness.
    pub j4: f64,
    /// J5 energy.
    pub j5: f64,
    /// Σ squared-hinge repulsion in the bands.
    pub barrier: f64,
    /// Σ depth of danger-zone violations (0 = feasible), m.
    pub violation: f64,
    /// Σ squared velocity commanded beyond the limits, (m/s)².
    pub saturation: f64,
}

impl Terms {
    /// The weighted total J (with the safety layer).
    pub fn total(&self, w: &CostWeights) -> f64 {
        let l = &w.lambda;
        let mut j = l[0] * self.j1
            + l[1] * self.j2
            + l[2] * self.j3
            + l[3] * self.j4
            + l[4] * self.j5
            + w.barrier_weight * self.barrier
            + w.saturation_weight * self.saturation;
        if self.violation > 0.0 {
            j += w.violation_penalty * (1.0 + self.violation);
        }
        j
    }
}

/// One vehicle's optimization problem for the current period.
#[derive(Debug, Clone)]
pub struct Problem {
    /// Weights and zones.
    pub weights: CostWeights,
    /// Prediction model.
    pub model: Model,
    /// Window P (1..=MAX_WINDOW).
    pub p: usize,
    /// Measured state at k (the prediction starts here).
    pub start: VehicleState,
    /// Feedback correction added to every predicted position.
    pub correction: [f64; 3],
    /// Desired positions y_d(k+j), j = 1..P.
    pub ref_pos: [[f64; 3]; MAX_WINDOW],
    /// Desired earth-frame velocity (ẋ, ẏ, ż) and rates (q, r), j = 1..P.
    pub ref_vel: [[f64; 5]; MAX_WINDOW],
    /// Desired attitude (θ, ψ), j = 1..P.
    pub ref_att: [[f64; 2]; MAX_WINDOW],
    /// Obstacles considered (capacity reserved once).
    pub obstacles: Vec<ObstacleTerm>,
    /// Other vehicles considered (capacity reserved once).
    pub neighbors: Vec<NeighborTerm>,
    /// The start pose's (θ, ψ) bits and their sines and cosines, cached
    /// across the evaluations of one solve (see [`Problem::start_trig`]).
    trig_cache: ([u64; 2], [f64; 4]),
}

impl Problem {
    /// An empty problem (P = 1, no references, no obstacles).
    pub fn new(weights: CostWeights, model: Model) -> Self {
        Problem {
            weights,
            model,
            p: 1,
            start: VehicleState::default(),
            correction: [0.0; 3],
            ref_pos: [[0.0; 3]; MAX_WINDOW],
            ref_vel: [[0.0; 5]; MAX_WINDOW],
            ref_att: [[0.0; 2]; MAX_WINDOW],
            obstacles: Vec::with_capacity(32),
            neighbors: Vec::with_capacity(32),
            trig_cache: ([0.0f64.to_bits(); 2], [0.0, 1.0, 0.0, 1.0]),
        }
    }

    /// sin θ, cos θ, sin ψ, cos ψ of the start pose, recomputed only when
    /// the start's angles changed since the last call (every plan of a solve
    /// starts from the same pose; the result is the same bits as computing
    /// them afresh).
    fn start_trig(&mut self) -> [f64; 4] {
        let key = [self.start.eta[3].to_bits(), self.start.eta[4].to_bits()];
        if key != self.trig_cache.0 {
            self.trig_cache = (key, crate::plant::kinematics::pose_trig(&self.start.eta));
        }
        self.trig_cache.1
    }

    /// Roll the plan `u` (5P values) through the model; `out[j]` receives the
    /// state at k+j+1 (positions *not* corrected).
    pub fn rollout(&self, u: &[f64], out: &mut [VehicleState]) {
        let mut s = self.start;
        for (j, o) in out.iter_mut().enumerate().take(self.p) {
            self.model.step(&mut s, &u[5 * j..5 * j + 5]);
            *o = s;
        }
    }

    /// Drop the neighbours no plan can come near: every term of a neighbour
    /// (its κ, the hard constraint, the band) is zero while the predicted
    /// point stays beyond max(warning distance, danger distance + margin +
    /// band), and within the window the point moves at most the model's top
    /// speed × time from the start. Dropping them saves their arithmetic in
    /// every evaluation and changes no cost by a single bit.
    pub fn drop_unreachable_neighbors(&mut self) {
        let m = &self.model;
        let vmax2: f64 = (0..3)
            .map(|d| {
                let v = m.nu_max[d]
                    .abs()
                    .max(m.nu_min[d].abs())
                    .max(self.start.nu[d].abs());
                v * v
            })
            .sum();
        let vmax = vmax2.sqrt();
        let y0 = [
            self.start.eta[0] + self.correction[0],
            self.start.eta[1] + self.correction[1],
            self.start.eta[2] + self.correction[2],
        ];
        let [vd, vw] = self.weights.vehicle_zones;
        let vb = self.weights.bands[1];
        let (p, dt) = (self.p.min(MAX_WINDOW), m.dt);
        let inv2a = 0.5 / self.weights.braking_decel;
        self.neighbors.retain(|n| {
            let vn = n.velocities[..p]
                .iter()
                .map(|v| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt())
                .fold(0.0f64, f64::max);
            let brake = (vmax + vn) * (vmax + vn) * inv2a;
            let reach = vw.max(vd + n.margin + brake + vb);
            (0..p).any(|j| {
                let q = &n.positions[j];
                let d = dist(*q, y0);
                // a metre of slack covers every rounding of the bound
                d - vmax * dt * (j + 1) as f64 <= reach + 1.0
            })
        });
    }

    /// The cost terms of plan `u` (5P values).
    pub fn terms(&self, u: &[f64]) -> Terms {
        self.terms_from(u, &crate::plant::kinematics::pose_trig(&self.start.eta))
    }

    /// [`Problem::terms`] with the start pose's sines and cosines given.
    fn terms_from(&self, u: &[f64], trig0: &[f64; 4]) -> Terms {
        let w = &self.weights;
        let dt = self.model.dt;
        let [g1, g2, eps] = w.g;
        let [od, ow] = w.obstacle_zones;
        let [vd, vw] = w.vehicle_zones;
        let [ob, vb] = w.bands;
        let inv2a = 0.5 / w.braking_decel;
        let mut t = Terms::default();
        let mut s = self.start;
        let p = self.p.min(u.len() / 5).min(MAX_WINDOW);
        for j in 0..p {
            let uc = &u[5 * j..5 * j + 5];
            let (th0, ps0) = (s.eta[3], s.eta[4]);
            let (rate, excess) = if j == 0 {
                self.model.step_excess_trig(&mut s, uc, trig0)
            } else {
                self.model.step_excess(&mut s, uc)
            };
            t.saturation += excess;
            let y = [
                s.eta[0] + self.correction[0],
                s.eta[1] + self.correction[1],
                s.eta[2] + self.correction[2],
            ];
            // J1
            let rp = &self.ref_pos[j];
            for d in 0..3 {
                let e = y[d] - rp[d];
                t.j1 += w.wp[d] * e * e;
            }
            // J2
            let rv = &self.ref_vel[j];
            for d in 0..3 {
                let e = rate[d] - rv[d];
                t.j2 += w.q[d] * e * e;
            }
            let eq = s.nu[3] - rv[3];
            let er = s.nu[4] - rv[4];
            t.j2 += w.q[3] * eq * eq + w.q[4] * er * er;
            let ra = &self.ref_att[j];
            let et = s.eta[3] - ra[0];
            let ep = wrap_angle(s.eta[4] - ra[1]);
            t.j2 += w.attitude[0] * et * et + w.attitude[1] * ep * ep;
            // J4
            t.j4 += wrap_angle(s.eta[4] - ps0).abs() + (s.eta[3] - th0).abs();
            // J5
            for d in 0..5 {
                t.j5 += w.r[d] * uc[d] * uc[d];
            }
            // J3 and the safety layer: obstacles
            let tj = dt * (j + 1) as f64;
            for o in &self.obstacles {
                let c = [
                    o.center[0] + o.velocity[0] * tj,
                    o.center[1] + o.velocity[1] * tj,
                    o.center[2] + o.velocity[2] * tj,
                ];
                let dx = [c[0] - y[0], c[1] - y[1], c[2] - y[2]];
                let d2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
                let zone = Sphere::new(c, o.radius);
                let danger = zone.danger_radius(od);
                t.j3 += kappa(d2, danger, zone.warning_radius(ow), [g1, g2, eps]);
                // beyond `reach` neither the constraint nor the band can
                // count (the closing speed is at most |rate − v|), and no
                // square root is needed
                let reach = danger + o.margin + closing_bound2(&rate, o.velocity) * inv2a + ob;
                if certainly_beyond(d2, reach) {
                    continue;
                }
                let d = d2.sqrt();
                let brake = braking_reserve(&rate, o.velocity, dx, d, inv2a);
                let clearance = d - (danger + o.margin + brake);
                if clearance < 0.0 {
                    t.violation -= clearance;
                }
                if clearance < ob {
                    let h = 1.0 - clearance / ob;
                    t.barrier += h * h;
                }
            }
            // vehicles
            for n in &self.neighbors {
                let q = &n.positions[j];
                let dx = [q[0] - y[0], q[1] - y[1], q[2] - y[2]];
                let d2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
                t.j3 += kappa(d2, vd, vw, [g1, g2, eps]);
                let reach = vd + n.margin + closing_bound2(&rate, n.velocities[j]) * inv2a + vb;
                if certainly_beyond(d2, reach) {
                    continue;
                }
                let d = d2.sqrt();
                let brake = braking_reserve(&rate, n.velocities[j], dx, d, inv2a);
                let clearance = d - (vd + n.margin + brake);
                if clearance < 0.0 {
                    t.violation -= clearance;
                }
                if clearance < vb {
                    let h = 1.0 - clearance / vb;
                    t.barrier += n.band_weight * h * h;
                }
            }
        }
        if p > 0 {
            t.j4 /= p as f64;
        }
        t
    }

    /// The weighted total cost of plan `u`.
    pub fn cost(&self, u: &[f64]) -> f64 {
        self.cost_from(u, &crate::plant::kinematics::pose_trig(&self.start.eta))
    }

    /// [`Problem::cost`] with the start pose's sines and cosines given.
    fn cost_from(&self, u: &[f64], trig0: &[f64; 4]) -> f64 {
        if u.iter().any(|v| !v.is_finite()) {
            return f64::INFINITY;
        }
        self.terms_from(u, trig0).total(&self.weights)
    }
}

/// The paper's κ of J3 at squared distance `d2` from a body with danger
/// radius `danger` and warning radius `warning`: 1/(d² g1 + ε) inside the
/// danger zone, 1/(d² g2 + ε) inside the warning zone, 0 outside (`g` =
/// [g1, g2, ε]). One function for obstacles and vehicles; the zone tests
/// are [`within`], so no square root is taken away from the boundaries.
#[inline]
fn kappa(d2: f64, danger: f64, warning: f64, g: [f64; 3]) -> f64 {
    let [g1, g2, eps] = g;
    if within(d2, danger) {
        1.0 / (d2 * g1 + eps)
    } else if within(d2, warning) {
        1.0 / (d2 * g2 + eps)
    } else {
        0.0
    }
}

/// |rate[..3] − velocity|², the square of the largest closing speed a
/// vehicle with earth-frame velocity `rate` can have towards a body moving
/// at `velocity` (Cauchy–Schwarz): it bounds the braking reserve.
#[inline]
fn closing_bound2(rate: &[f64], velocity: [f64; 3]) -> f64 {
    let e = [
        rate[0] - velocity[0],
        rate[1] - velocity[1],
        rate[2] - velocity[2],
    ];
    e[0] * e[0] + e[1] * e[1] + e[2] * e[2]
}

/// Whether √`d2` is certainly at least `r` > 0, by a relative margin
/// (10⁻⁹) far wider than any rounding of the terms that depend on it, so a
/// `true` proves the band and the constraint add nothing. False for a NaN
/// (the exact computation then decides).
#[inline]
fn certainly_beyond(d2: f64, r: f64) -> bool {
    r > 0.0 && d2 >= r * r * (1.0 + 1e-9)
}

/// Exactly `d2.sqrt() < r`, with the square root taken only when `d2` lies
/// within a relative 10⁻¹² of r² (the result is the same bits either way,
/// NaN included: false).
#[inline]
fn within(d2: f64, r: f64) -> bool {
    if r <= 0.0 {
        return d2.sqrt() < r;
    }
    let r2 = r * r;
    if d2 < r2 * (1.0 - 1e-12) {
        true
    } else if d2 > r2 * (1.0 + 1e-12) {
        false
    } else {
        d2.sqrt() < r
    }
}

/// The braking reserve `v_c² / (2a)` of the hard constraint (`inv2a` =
/// 1/(2a)), `v_c` the closing speed of a vehicle with earth-frame velocity
/// `rate[..3]` toward a body moving at `velocity`, `dx` (length `d`) from
/// the vehicle to the body; 0 when they do not close. One function for
/// obstacles and neighbouring vehicles alike.
#[inline]
fn braking_reserve(rate: &[f64], velocity: [f64; 3], dx: [f64; 3], d: f64, inv2a: f64) -> f64 {
    let closing = if d > 1e-9 {
        ((rate[0] - velocity[0]) * dx[0]
            + (rate[1] - velocity[1]) * dx[1]
            + (rate[2] - velocity[2]) * dx[2])
            / d
    } else {
        0.0
    };
    if closing > 0.0 {
        closing * closing * inv2a
    } else {
        0.0
    }
}

impl crate::optim::Objective for Problem {
    /// [`Problem::cost`], with the start pose's trigonometry cached across
    /// the calls of a solve (the same bits).
    fn eval(&mut self, x: &[f64]) -> f64 {
        let trig0 = self.start_trig();
        self.cost_from(x, &trig0)
    }
}

#[cfg(test)]
mod tests {
    use super::{certainly_beyond, within};

    #[test]
    fn within_is_the_square_root_comparison_at_every_ulp_near_the_boundary() {
        for r in [1e-3f64, 0.7, 5.0, 30.0, 60.000000000001, 1234.5, 1e8] {
            let r2 = r * r;
            let mut d2 = r2;
            for _ in 0..200 {
                d2 = f64::from_bits(d2.to_bits() - 1);
            }
            for _ in 0..400 {
                assert_eq!(within(d2, r), d2.sqrt() < r, "r {r} d2 {d2}");
                assert!(!certainly_beyond(d2, r) || d2.sqrt() >= r * (1.0 + 4e-10));
                d2 = f64::from_bits(d2.to_bits() + 1);
            }
            for d2 in [0.0, 0.5 * r2, 2.0 * r2, f64::INFINITY, f64::NAN] {
                assert_eq!(within(d2, r), d2.sqrt() < r, "r {r} d2 {d2}");
            }
            assert!(certainly_beyond(r2 * 1.01, r) && !certainly_beyond(r2, r));
        }
        assert!(!within(0.0, 0.0) && !within(1.0, -1.0) && !within(1.0, f64::NAN));
        assert!(!certainly_beyond(f64::NAN, 1.0) && !certainly_beyond(1.0, f64::NAN));
        assert!(!certainly_beyond(1e9, -1.0));
    }
}
