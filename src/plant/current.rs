//! The ocean current, unknown to the controller (`docs/plant.md`, "Current"):
//! none, constant, or a bounded first-order Gauss–Markov process in speed V_c
//! and direction β_c (the direction the water flows toward, from +x toward
//! +y):
//!
//! ```text
//! V̇_c = −μ (V_c − V̄) + w_V,    β̇_c = −μ (β_c − β̄) + w_β
//! ```
//!
//! with white noises of intensities `speed_noise` and `direction_noise_deg`,
//! V̄, β̄ the initial values (the process reverts to them; with V̄ = 0 this is
//! Fossen's V̇_c + μV_c = w), and, per step, the rate limits
//! |ΔV_c| ≤ `max_accel`·h and |Δβ_c| ≤ `max_turn_rate_deg`·h followed by the
//! range limits `speed_range` and `direction_range_deg` (saturation).
//!
//! The process is sampled on the plant's fixed grid t₀ + n·h (Euler–Maruyama:
//! ΔV = −μ(V − V̄)h + σ√h·N(0,1)); between two nodes speed and direction are
//! interpolated linearly, so the current is continuous, its rate is known
//! exactly (it enters the dynamics through the added mass), the bounds hold at
//! every instant, and the path does not depend on the communication steps.
//! The current is horizontal and uniform in space.
//!
//! ## References
//! * T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion
//!   Control*, 2nd ed., Wiley 2021, §10.3 (current models, Gauss–Markov).
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698, §2 and §4.1
//!   (current 0–0.3 m/s at 45°; 0.3–0.6 m/s, ≤ 0.1 m/s², ≤ 5°/s).

use crate::config::{CurrentConfig, CurrentKind};
use crate::rng::Rng;
use rand::RngExt;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

/// The current process (state, parameters and its own random stream).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Current {
    kind: CurrentKind,
    h: f64,
    /// Speed at the last grid node and the next one, m/s.
    speed: [f64; 2],
    /// Direction at the last grid node and the next one, rad.
    dir: [f64; 2],
    mean_speed: f64,
    mean_dir: f64,
    speed_range: [f64; 2],
    dir_range: [f64; 2],
    mu: f64,
    speed_noise: f64,
    dir_noise: f64,
    max_accel: f64,
    max_turn: f64,
    rng: Rng,
}

impl Current {
    /// A current as configured, on a grid of step `h`, drawing from `rng`.
    pub fn new(cfg: &CurrentConfig, h: f64, rng: Rng) -> Self {
        let (speed, dir) = match cfg.kind {
            CurrentKind::None => (0.0, 0.0),
            _ => (cfg.speed, cfg.direction_deg.to_radians()),
        };
        let mut c = Current {
            kind: cfg.kind,
            h,
            speed: [speed; 2],
            dir: [dir; 2],
            mean_speed: speed,
            mean_dir: dir,
            speed_range: cfg.speed_range,
            dir_range: [
                cfg.direction_range_deg[0].to_radians(),
                cfg.direction_range_deg[1].to_radians(),
            ],
            mu: cfg.mu,
            speed_noise: cfg.speed_noise,
            dir_noise: cfg.direction_noise_deg.to_radians(),
            max_accel: cfg.max_accel,
            max_turn: cfg.max_turn_rate_deg.to_radians(),
            rng,
        };
        c.draw_next();
        c
    }

    /// Move to the next grid node and draw the value at the one after.
    pub fn next_node(&mut self) {
        self.speed[0] = self.speed[1];
        self.dir[0] = self.dir[1];
        self.draw_next();
    }

    fn draw_next(&mut self) {
        if self.kind != CurrentKind::GaussMarkov {
            self.speed[1] = self.speed[0];
            self.dir[1] = self.dir[0];
            return;
        }
        let h = self.h;
        let n1: f64 = self.rng.sample(StandardNormal);
        let n2: f64 = self.rng.sample(StandardNormal);
        let (s, d) = (self.speed[0], self.dir[0]);
        let ds = (-self.mu * (s - self.mean_speed) * h + self.speed_noise * h.sqrt() * n1)
            .clamp(-self.max_accel * h, self.max_accel * h);
        let dd = (-self.mu * (d - self.mean_dir) * h + self.dir_noise * h.sqrt() * n2)
            .clamp(-self.max_turn * h, self.max_turn * h);
        self.speed[1] = (s + ds).clamp(self.speed_range[0], self.speed_range[1]);
        self.dir[1] = (d + dd).clamp(self.dir_range[0], self.dir_range[1]);
    }

    /// Speed (m/s) and direction (rad) at `tau` ∈ [0, h] after the last node.
    pub fn speed_direction(&self, tau: f64) -> (f64, f64) {
        let f = tau / self.h;
        (
            self.speed[0] + (self.speed[1] - self.speed[0]) * f,
            self.dir[0] + (self.dir[1] - self.dir[0]) * f,
        )
    }

    /// Earth-frame current velocity and its time derivative at `tau` after
    /// the last node (z components are 0).
    pub fn velocity_and_rate(&self, tau: f64) -> ([f64; 3], [f64; 3]) {
        let (s, d) = self.speed_direction(tau);
        let sd = (self.speed[1] - self.speed[0]) / self.h;
        let dd = (self.dir[1] - self.dir[0]) / self.h;
        let (sn, cs) = d.sin_cos();
        (
            [s * cs, s * sn, 0.0],
            [sd * cs - s * dd * sn, sd * sn + s * dd * cs, 0.0],
        )
    }
}
