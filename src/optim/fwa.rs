//! The original fireworks algorithm (Tan & Zhu 2010), with the paper's
//! parameters (Section 4.1: m = 50, a = 0.04, b = 1, Â = 20, z = 100
//! Gaussian sparks per generation).
//!
//! One generation: firework i throws `ŝ_i` sparks (Tan & Zhu Eqs. 2–3, the same
//! formula as MLoTFWA's Eqs. 19–20) with amplitude `A_i` (Eq. 4 of Tan & Zhu,
//! MLoTFWA's Eq. 21); a spark picks `z = round(d·U(0,1))` coordinates and adds
//! one common displacement `h = A_i · U(−1, 1)` (scaled by each coordinate's box
//! width, as Â is given in box widths); the `z` Gaussian sparks multiply
//! `round(d·U(0,1))` coordinates of a random firework by one common
//! `g ~ N(1, 1)`; coordinates outside the box are mapped back by
//! `l + |x| mod (u − l)`. Selection keeps the best candidate and draws the
//! other n − 1 with probability proportional to their summed Euclidean distance
//! to all candidates (crowding-based diversity). There is no minimum amplitude:
//! the best firework's sparks stay where it is (as in the original).
//!
//! Evaluations per generation: `Σ ŝ_i` (≈ 50–60) + z (100).
//!
//! ## References
//! * Tan, Zhu (2010), "Fireworks Algorithm for Optimization", ICSI 2010,
//!   LNCS 6145, pp. 355–364.
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698 — parameters.

use super::common::{check_inputs, index, initial_point, modular, normal, unif, Evaluator};
use super::mlotfwa::{amplitudes, spark_counts};
use super::{Bounds, Limits, Objective, Optimizer, Rng, SolveReport};

/// Parameters of [`Fwa`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FwaParams {
    /// Fireworks n (5).
    pub fireworks: usize,
    /// Explosion sparks per generation m (50).
    pub sparks: usize,
    /// Spark-count lower bound a (0.04).
    pub spark_min_fraction: f64,
    /// Spark-count upper bound b (1.0).
    pub spark_max_fraction: f64,
    /// Maximum total amplitude Â, in box widths (20).
    pub amplitude: f64,
    /// Gaussian sparks per generation (100).
    pub gaussian_sparks: usize,
}

impl Default for FwaParams {
    fn default() -> Self {
        FwaParams {
            fireworks: 5,
            sparks: 50,
            spark_min_fraction: 0.04,
            spark_max_fraction: 1.0,
            amplitude: 20.0,
            gaussian_sparks: 100,
        }
    }
}

impl FwaParams {
    /// Check every value.
    ///
    /// # Errors
    /// [`crate::Error::Config`] naming the `optimizer.<field>` at fault.
    pub fn validate(&self) -> crate::Result<()> {
        let e = |f: &str, r: &str| Err(crate::Error::config(format!("optimizer.{f}"), r));
        if self.fireworks == 0 {
            return e("population", "needs at least one firework");
        }
        if self.sparks == 0 {
            return e("sparks", "must be positive");
        }
        if !(self.spark_min_fraction > 0.0 && self.spark_min_fraction.is_finite()) {
            return e("fwa_spark_min_fraction", "must be a positive number");
        }
        if !(self.spark_max_fraction >= self.spark_min_fraction && self.spark_max_fraction <= 10.0)
        {
            return e(
                "fwa_spark_max_fraction",
                "must lie in [fwa_spark_min_fraction, 10]",
            );
        }
        if !(self.amplitude > 0.0 && self.amplitude.is_finite()) {
            return e("amplitude", "must be a positive number");
        }
        if self.gaussian_sparks > 1_000_000 {
            return e("fwa_gaussian_sparks", "must be at most 1e6");
        }
        Ok(())
    }
}

/// FWA with its workspace (see the module docs).
#[derive(Debug, Clone)]
pub struct Fwa {
    bounds: Bounds,
    params: FwaParams,
    width: Vec<f64>,
    fw: Vec<f64>,
    fw_cost: Vec<f64>,
    new_fw: Vec<f64>,
    pool: Vec<f64>,
    pool_cost: Vec<f64>,
    pool_len: usize,
    dist: Vec<f64>,
    counts: Vec<usize>,
    amps: Vec<f64>,
    perm: Vec<usize>,
    ev: Evaluator,
}

impl Fwa {
    /// Allocate the workspace for `bounds`.
    ///
    /// # Errors
    /// [`crate::Error::Config`] when a parameter is invalid.
    pub fn new(bounds: Bounds, params: FwaParams) -> crate::Result<Self> {
        params.validate()?;
        let d = bounds.dim();
        let n = params.fireworks;
        let smax = (params.spark_max_fraction * params.sparks as f64)
            .round()
            .max(1.0) as usize;
        let cap = n + n * smax + params.gaussian_sparks;
        Ok(Fwa {
            width: bounds
                .lower()
                .iter()
                .zip(bounds.upper())
                .map(|(l, u)| u - l)
                .collect(),
            fw: vec![0.0; n * d],
            fw_cost: vec![f64::INFINITY; n],
            new_fw: vec![0.0; n * d],
            pool: vec![0.0; cap * d],
            pool_cost: vec![f64::INFINITY; cap],
            pool_len: 0,
            dist: vec![0.0; cap],
            counts: vec![0; n],
            amps: vec![0.0; n],
            perm: (0..d).collect(),
            ev: Evaluator::new(&bounds),
            bounds,
            params,
        })
    }

    fn generation(&mut self, obj: &mut dyn Objective, rng: &mut Rng) {
        let d = self.bounds.dim();
        let n = self.params.fireworks;
        let (lo, hi) = (self.bounds.lower(), self.bounds.upper());
        spark_counts(
            &self.fw_cost,
            self.params.sparks,
            self.params.spark_min_fraction,
            self.params.spark_max_fraction,
            &mut self.counts,
        );
        amplitudes(&self.fw_cost, self.params.amplitude, &mut self.amps);
        // The candidate set starts with the fireworks themselves.
        self.pool[..n * d].copy_from_slice(&self.fw);
        self.pool_cost[..n].copy_from_slice(&self.fw_cost);
        self.pool_len = n;
        'explode: for i in 0..n {
            for _ in 0..self.counts[i] {
                let slot = self.pool_len;
                self.pool.copy_within(i * d..(i + 1) * d, slot * d);
                let x = &mut self.pool[slot * d..(slot + 1) * d];
                let z = ((d as f64) * unif(rng)).round() as usize;
                let dims = super::common::choose_dims(rng, &mut self.perm, z);
                let h = self.amps[i] * (2.0 * unif(rng) - 1.0);
                for &k in &self.perm[dims] {
                    x[k] = modular(x[k] + h * self.width[k], lo[k], hi[k]);
                }
                match self.ev.eval(obj, x) {
                    Some(c) => {
                        self.pool_cost[slot] = c;
                        self.pool_len += 1;
                    }
                    None => break 'explode,
                }
            }
        }
        for _ in 0..self.params.gaussian_sparks {
            if self.ev.stopped() {
                break;
            }
            let slot = self.pool_len;
            let i = index(rng, n);
            self.pool.copy_within(i * d..(i + 1) * d, slot * d);
            let x = &mut self.pool[slot * d..(slot + 1) * d];
            let z = ((d as f64) * unif(rng)).round() as usize;
            let dims = super::common::choose_dims(rng, &mut self.perm, z);
            let g = 1.0 + normal(rng);
            for &k in &self.perm[dims] {
                x[k] = modular(x[k] * g, lo[k], hi[k]);
            }
            if let Some(c) = self.ev.eval(obj, x) {
                self.pool_cost[slot] = c;
                self.pool_len += 1;
            }
        }
        self.select(rng);
    }

    /// Best candidate, then n − 1 by roulette on summed distances.
    fn select(&mut self, rng: &mut Rng) {
        let d = self.bounds.dim();
        let n = self.params.fireworks;
        let k = self.pool_len;
        let mut best = 0;
        for q in 1..k {
            if self.pool_cost[q] < self.pool_cost[best] {
                best = q;
            }
        }
        self.dist[..k].fill(0.0);
        for a in 0..k {
            let xa = &self.pool[a * d..(a + 1) * d];
            for b in (a + 1)..k {
                let xb = &self.pool[b * d..(b + 1) * d];
                let s: f64 = xa.iter().zip(xb).map(|(u, v)| (u - v) * (u - v)).sum();
                let r = s.sqrt();
                self.dist[a] += r;
                self.dist[b] += r;
            }
        }
        let total: f64 = self.dist[..k].iter().sum();
        self.new_fw[..d].copy_from_slice(&self.pool[best * d..(best + 1) * d]);
        self.fw_cost[0] = self.pool_cost[best];
        for j in 1..n {
            let q = if total > 0.0 && total.is_finite() {
                let mut t = unif(rng) * total;
                let mut q = k - 1;
                for (c, r) in self.dist[..k].iter().enumerate() {
                    if t < *r {
                        q = c;
                        break;
                    }
                    t -= r;
                }
                q
            } else {
                index(rng, k)
            };
            self.new_fw[j * d..(j + 1) * d].copy_from_slice(&self.pool[q * d..(q + 1) * d]);
            self.fw_cost[j] = self.pool_cost[q];
        }
        std::mem::swap(&mut self.fw, &mut self.new_fw);
    }
}

impl Optimizer for Fwa {
    fn name(&self) -> &'static str {
        "fwa"
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn solve(
        &mut self,
        objective: &mut dyn Objective,
        limits: &Limits,
        rng: &mut Rng,
        warm_start: Option<&[f64]>,
    ) -> crate::Result<SolveReport> {
        let d = self.bounds.dim();
        check_inputs(limits, d, warm_start)?;
        self.ev.begin(limits);
        // The dimension permutation is part of the random state: reset it so
        // a solve depends on its seed only.
        for (k, v) in self.perm.iter_mut().enumerate() {
            *v = k;
        }
        for i in 0..self.params.fireworks {
            let x = &mut self.fw[i * d..(i + 1) * d];
            initial_point(rng, &self.bounds, i, warm_start, x);
            self.fw_cost[i] = self.ev.eval(objective, x).unwrap_or(f64::INFINITY);
        }
        while !self.ev.stopped() {
            self.generation(objective, rng);
            if !self.ev.end_generation() {
                break;
            }
        }
        Ok(self.ev.report())
    }

    fn best_x(&self) -> &[f64] {
        &self.ev.best_x
    }
}
