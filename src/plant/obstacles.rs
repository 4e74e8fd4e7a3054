//! Moving spherical obstacles (paper Table 4; `docs/plant.md`, "Obstacles"):
//! static, constant velocity, or a bounded random walk of the velocity (the
//! paper's "irregular" motion, horizontal speed ≤ 0.3 m/s, vertical ≤ 0.03
//! m/s).
//!
//! Random walk, sampled on the plant grid t₀ + n·h: per node each horizontal
//! velocity component changes by σ√h·N(0,1) and the vertical one by
//! σ(v_max/h_max)√h·N(0,1) (σ = `accel_std`, so the velocity's spread grows as
//! σ√t independently of h); the horizontal velocity is then scaled back onto
//! the disc of radius `max_horizontal_speed` and the vertical one clamped to
//! ±`max_vertical_speed`. Between nodes the velocity is interpolated linearly
//! and the position integrated exactly (a quadratic in time), so the bounds
//! hold at every instant and the path does not depend on the communication
//! steps. Obstacles pass through each other and through vehicles (they are
//! ground truth for sonar and metrics, not bodies).
//!
//! Keep-out (`goal.obstacle_clearance`): a random walk whose centre lies
//! horizontally closer than `radius + clearance` to the goal has the inward
//! part of the new node's horizontal velocity mirrored outward (speed and the
//! vertical component unchanged, no extra random draw, so a walk that never
//! comes near the goal is bit for bit the unbounded one). Between two nodes
//! the centre can cross the keep-out circle by at most one node's travel
//! inward (v_max·h, 1.5 cm with the paper's values) before it turns.
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698, Table 4 and §4.1.

use crate::config::{ObstacleConfig, ObstacleMotion};
use crate::rng::Rng;
use rand::RngExt;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

/// The ground-truth state of one obstacle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObstacleState {
    /// Centre, m (earth frame, z up).
    pub center: [f64; 3],
    /// Radius R_l, m.
    pub radius: f64,
    /// Velocity, m/s.
    pub velocity: [f64; 3],
}

/// One obstacle with its motion model and random stream.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Obstacle {
    motion: ObstacleMotion,
    h: f64,
    /// Centre at the last grid node.
    p0: [f64; 3],
    /// Velocity at the last grid node and the next one.
    v: [[f64; 3]; 2],
    max_h: f64,
    max_v: f64,
    sigma: f64,
    /// Horizontal keep-out: the goal's (x, y) and the smallest horizontal
    /// centre distance, `radius + clearance`.
    #[serde(default)]
    keep_out: Option<([f64; 2], f64)>,
    rng: Rng,
    state: ObstacleState,
}

impl Obstacle {
    /// An obstacle as configured, on a grid of step `h`, drawing from `rng`.
    pub fn new(cfg: &ObstacleConfig, h: f64, rng: Rng) -> Self {
        let v0 = match cfg.motion {
            ObstacleMotion::Static => [0.0; 3],
            _ => cfg.velocity,
        };
        let mut o = Obstacle {
            motion: cfg.motion,
            h,
            p0: cfg.center,
            v: [v0; 2],
            max_h: cfg.max_horizontal_speed,
            max_v: cfg.max_vertical_speed,
            sigma: cfg.accel_std,
            keep_out: None,
            rng,
            state: ObstacleState {
                center: cfg.center,
                radius: cfg.radius,
                velocity: v0,
            },
        };
        o.draw_next();
        o
    }

    /// Keep a random walk's surface at least `clearance` m from the vertical
    /// line through `point` (see the module docs); `clearance = 0` and the
    /// other motions leave the obstacle as it is. Applies from the velocity
    /// already drawn for the next node on.
    pub fn keeping_clear_of(mut self, point: [f64; 3], clearance: f64) -> Self {
        if self.motion == ObstacleMotion::RandomWalk && clearance > 0.0 {
            self.keep_out = Some(([point[0], point[1]], self.state.radius + clearance));
            let mut v = self.v[1];
            self.turn_away(&mut v);
            self.v[1] = v;
        }
        self
    }

    /// Mirror the inward horizontal part of `v` outward while the centre is
    /// inside the keep-out circle.
    fn turn_away(&self, v: &mut [f64; 3]) {
        let Some((c, min)) = self.keep_out else {
            return;
        };
        let r = [self.p0[0] - c[0], self.p0[1] - c[1]];
        let d = r[0].hypot(r[1]);
        if d >= min || d == 0.0 {
            return;
        }
        let n = [r[0] / d, r[1] / d];
        let vr = v[0] * n[0] + v[1] * n[1];
        if vr < 0.0 {
            v[0] -= 2.0 * vr * n[0];
            v[1] -= 2.0 * vr * n[1];
        }
    }

    /// The state as of the last [`Obstacle::set_offset`].
    pub fn state(&self) -> &ObstacleState {
        &self.state
    }

    /// Evaluate the state at `tau` ∈ [0, h] after the last node.
    pub fn set_offset(&mut self, tau: f64) {
        let f = tau / self.h;
        for k in 0..3 {
            let dv = self.v[1][k] - self.v[0][k];
            self.state.center[k] = self.p0[k] + self.v[0][k] * tau + 0.5 * dv * f * tau;
            self.state.velocity[k] = self.v[0][k] + dv * f;
        }
    }

    /// Move to the next grid node (exact position) and draw the velocity at
    /// the one after.
    pub fn next_node(&mut self) {
        let h = self.h;
        for k in 0..3 {
            self.p0[k] += 0.5 * (self.v[0][k] + self.v[1][k]) * h;
        }
        self.v[0] = self.v[1];
        self.draw_next();
        self.state.center = self.p0;
        self.state.velocity = self.v[0];
    }

    fn draw_next(&mut self) {
        if self.motion != ObstacleMotion::RandomWalk {
            self.v[1] = self.v[0];
            return;
        }
        let s = self.sigma * self.h.sqrt();
        let sv = if self.max_h > 0.0 {
            s * self.max_v / self.max_h
        } else {
            s
        };
        let n: [f64; 3] = [
            self.rng.sample(StandardNormal),
            self.rng.sample(StandardNormal),
            self.rng.sample(StandardNormal),
        ];
        let mut v = [
            self.v[0][0] + s * n[0],
            self.v[0][1] + s * n[1],
            self.v[0][2] + sv * n[2],
        ];
        let hs = v[0].hypot(v[1]);
        if hs > self.max_h {
            let f = if hs > 0.0 { self.max_h / hs } else { 0.0 };
            v[0] *= f;
            v[1] *= f;
        }
        v[2] = v[2].clamp(-self.max_v, self.max_v);
        self.turn_away(&mut v);
        self.v[1] = v;
    }
}
