//! MLoTFWA — the fireworks algorithm with Lévy-flight explosion, an adaptive
//! Gaussian-spark count and a four-grade loser-elimination mechanism (the
//! paper's Section 3.4, Eqs. 19–29; `docs/optimizers.md`, "MLoTFWA", gives
//! the reading taken where the text is unclear).
//!
//! One generation:
//! 1. **Explosion** (Eqs. 19–23): firework i throws `ŝ_i` sparks (Eq. 19
//!    bounded by Eq. 20 to `[round(a·m), round(b·m)]`) with amplitude `A_i`
//!    (Eq. 21), floored at a minimum amplitude that shrinks with the budget
//!    (EFWA's schedule, [`min_amplitude`]); the best (core) firework's
//!    amplitude is adapted instead by the 1/5 success rule: ×1.2 after a
//!    generation in which more than a fifth of its sparks beat it, ×0.8
//!    otherwise ([`succeeded`], [`core_amplitude`]; Eq. 21 gives it ≈ 0, and
//!    the paper does not say what it uses). Each spark moves
//!    `z = max(1, round(d·U(0,1)))` random coordinates by `A_i · w_k · Lévy`
//!    (w_k the box width in that coordinate, Lévy per Eq. 23 with its factor
//!    0.01, drawn from a ziggurat of its own density, [`super::levy`]) and
//!    is reflected into the box (Eq. 24). Then (default on,
//!    `guided_sparks`) one **guided spark** per firework as in GFWA: the
//!    firework plus the mean of its best 20 % sparks minus the mean of its
//!    worst 20 %, reflected into the box.
//! 2. **Gaussian sparks** (Eqs. 25–26): `z_j` per generation, falling
//!    linearly from `z_init` to `z_fin` over the budget, read by default as a
//!    percentage of the generation's explosion sparks (140 % → 70 %;
//!    `gaussian_as_percent = false` reads it as a count), a copy of a
//!    random firework or explosion spark is mutated — one random coordinate
//!    multiplied by `N(1, 1)` and reflected into the box.
//! 3. **Selection**: the n best of fireworks + sparks (elitist; during the
//!    exploration phase, below, each firework's best descendant).
//! 4. **Loser elimination** (Eqs. 27–29): with `δ_j` the improvement of
//!    firework j over the firework it descends from, its predicted final cost
//!    `Ĵ_j = J_j − R·δ_j` (R = generations left), `best = min J`, and
//!    `Δ = max Ĵ − best`: keep when `Ĵ_j < best`; learn toward the best,
//!    `u ← (1−γ)u + γ u_best`, kept only if better, when `Ĵ_j < best + Δ/2`;
//!    multiply every coordinate by `N(1, 1)` when `Ĵ_j < best + 3Δ/4`;
//!    otherwise re-initialise uniformly. The best firework is always kept.
//!
//! Two additions are not in the paper, each on by default because it is
//! what lifts MLoTFWA where measured (`docs/optimizers.md`):
//! * the **guided spark** above (`guided_sparks`), at every budget;
//! * an **exploration phase** (`exploration_phase`, [`EXPLORATION_PHASE`] =
//!   0.2 of the budget): during it the explosion is [`Explosion::Uniform`]
//!   (every coordinate of a spark in a uniform box instead of Lévy steps on
//!   z of them) and the selection [`Selection::Independent`] (LoTFWA's one
//!   lineage per firework instead of the n best of everything); after it,
//!   the paper's. The paper's elitist selection makes a run one lineage and
//!   its Lévy steps move one or two coordinates at a time, which loses
//!   shifted Griewank (and Rosenbrock) to LoTFWA at long budgets; started
//!   from five independent lineages, the paper's operators win Griewank.
//!
//! With `guided_sparks = false` and `exploration_phase = 0` the algorithm
//! is the paper's alone (with the paper's open points — the core
//! amplitude, z as count or percentage — settled as above). `explosion`
//! and `selection` choose the operators used after the phase (the paper's
//! by default).

//! Evaluations per generation: `Σ ŝ_i` (between `n·round(a·m)` and
//! `n·round(b·m)`; 50–70 with the defaults) `+ n` guided sparks `+ z_j`
//! (140 % → 70 % of `Σ ŝ_i`; 140 → 70 as a count) `+` at most `n − 1` for
//! loser elimination; `n` more at initialisation.
//! `docs/optimizers.md` lists every choice where the paper is unclear.
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), "Dynamic Optimal Obstacle Avoidance Control of
//!   AUV Formation Based on MLoTFWA Algorithm", J. Mar. Sci. Eng. 12, 1698.
//! * Tan, Zhu (2010), "Fireworks Algorithm for Optimization", ICSI 2010, LNCS 6145.
//! * Zheng, Janecek, Tan (2013), "Enhanced Fireworks Algorithm", IEEE CEC 2013
//!   (the minimum explosion amplitude).
//! * Li, Tan (2018), "Loser-Out Tournament-Based Fireworks Algorithm for
//!   Multimodal Function Optimization", IEEE Trans. Evol. Comput. 22(5).
//! * Zheng, Janecek, Li, Tan (2014), "Dynamic Search in Fireworks
//!   Algorithm", IEEE CEC 2014 (dynFWA's core-firework amplitude and its
//!   amplification ×1.2).
//! * Rechenberg (1973), "Evolutionsstrategie" (the 1/5 success rule that
//!   drives the core amplitude here).
//! * Li, Zheng, Tan (2017), "The Effect of Information Utilization:
//!   Introducing a Novel Guiding Spark in the Fireworks Algorithm", IEEE TEVC
//!   21(1) (GFWA's guided spark, σ = 0.2).

use super::common::{
    check_inputs, choose_dims, fast_simd, index, initial_point, mantegna_sigma, normal, reflect,
    unif, uniform_point, Evaluator, LEVY_CHI,
};
use super::{Bounds, Objective, Optimizer, Rng, SolveReport};
use std::cmp::Ordering::Less;

/// Parameters of [`Mlotfwa`] (defaults: the paper's values).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MlotfwaParams {
    /// Number of fireworks n (5).
    pub fireworks: usize,
    /// Explosion sparks per generation m (50).
    pub sparks: usize,
    /// Lower spark-count bound a: a firework throws at least round(a·m) (0.2).
    pub spark_min_fraction: f64,
    /// Upper spark-count bound b: at most round(b·m) (1.0).
    pub spark_max_fraction: f64,
    /// Total explosion amplitude A, in box widths before the Lévy factor 0.01 (20).
    pub amplitude: f64,
    /// Minimum amplitude at the start of the budget, same units as A (1.0).
    pub min_amplitude_init: f64,
    /// Minimum amplitude at the end of the budget, and the core amplitude's
    /// floor (1e-12).
    pub min_amplitude_final: f64,
    /// Gaussian sparks in the first generation, z_init (140).
    pub gaussian_init: f64,
    /// Gaussian sparks in the last generation, z_fin (70).
    pub gaussian_final: f64,
    /// Learning factor γ of the second grade (0.4).
    pub learning_rate: f64,
    /// Read z_j as a percentage of the generation's explosion sparks instead
    /// of a count (true; false reads it as a count, as `G = Σ z_j`
    /// "repetitions" suggests).
    pub gaussian_as_percent: bool,
    /// Add GFWA's guided spark to each firework's explosion (one evaluation
    /// per firework and generation; see [`GUIDE_FRACTION`]).
    pub guided_sparks: bool,
    /// The largest amplitude of any other firework, as a multiple of the
    /// core amplitude (`inf`: Eq. 21 unbounded).
    pub amplitude_cap: f64,
    /// The share of the core firework's explosion sparks that must beat it
    /// for the core amplitude to grow (0.2, Rechenberg's 1/5,
    /// [`SUCCESS_RATE`]).
    pub success_rate: f64,
    /// The core amplitude's factor after a successful generation (dynFWA's
    /// 1.2, [`CORE_AMPLIFICATION`]).
    pub core_amplification: f64,
    /// The core amplitude's factor otherwise (0.8, [`SUCCESS_REDUCTION`]).
    pub core_reduction: f64,
    /// How an explosion spark moves its firework (see [`Explosion`]; the
    /// paper's `Levy`).
    pub explosion: Explosion,
    /// Which candidates become the next fireworks (see [`Selection`]; the
    /// paper's `Elitist`).
    pub selection: Selection,
    /// The share of the budget spent first with [`Explosion::Uniform`] and
    /// [`Selection::Independent`] before `explosion` and `selection` take
    /// over ([`EXPLORATION_PHASE`]; 0 is the paper's algorithm throughout).
    pub exploration_phase: f64,
}

/// The default exploration phase (0.2 of the budget): long enough for the
/// independent lineages to settle in different basins, short enough that
/// the paper's operators converge within 5,000 evaluations
/// (`docs/optimizers.md`, "The exploration phase").
pub const EXPLORATION_PHASE: f64 = 0.2;

/// How an explosion spark moves its firework (Eqs. 22–23).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Explosion {
    /// The paper's: `z = max(1, round(d·U(0, 1)))` random coordinates, each
    /// moved by `A_i · w_k · Lévy` (Eqs. 22–23).
    Levy,
    /// Not the paper's: every coordinate moved by
    /// `A_i · w_k · 0.01 · σ · U(−1, 1)`, a uniform box around the firework
    /// as in FWA's and LoTFWA's explosion, with Eq. 23's scale `0.01 · σ` so
    /// that the amplitudes mean the same (`docs/optimizers.md`, "Why the
    /// 50,000-evaluation losses").
    Uniform,
}

/// Which candidates become the next generation's fireworks (step 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Selection {
    /// The paper's: the n best of the fireworks and all sparks.
    Elitist,
    /// Not the paper's: LoTFWA's independent selection — firework i is
    /// replaced by the best of itself and the sparks descending from it
    /// (explosion, guided and Gaussian), so the n lineages stay apart.
    Independent,
}

/// GFWA's σ: the guided spark uses the best and the worst 20 % of a
/// firework's explosion sparks.
pub const GUIDE_FRACTION: f64 = 0.2;

/// dynFWA's amplification of the core amplitude after a success (1.2).
pub const CORE_AMPLIFICATION: f64 = 1.2;
/// The default reduction of the core amplitude after a generation without
/// success (0.8): faster than dynFWA's 0.9, which converges too slowly for
/// MLoTFWA's ≈ 20 core sparks per generation (`docs/optimizers.md`,
/// "Variants measured").
pub const SUCCESS_REDUCTION: f64 = 0.8;
/// The success rate above which the core amplitude is amplified
/// (Rechenberg's 1/5).
pub const SUCCESS_RATE: f64 = 0.2;

impl Default for MlotfwaParams {
    fn default() -> Self {
        MlotfwaParams {
            fireworks: 5,
            sparks: 50,
            spark_min_fraction: 0.2,
            spark_max_fraction: 1.0,
            amplitude: 20.0,
            min_amplitude_init: 1.0,
            min_amplitude_final: 1e-12,
            gaussian_init: 140.0,
            gaussian_final: 70.0,
            learning_rate: 0.4,
            gaussian_as_percent: true,
            amplitude_cap: f64::INFINITY,
            guided_sparks: true,
            success_rate: SUCCESS_RATE,
            core_amplification: CORE_AMPLIFICATION,
            core_reduction: SUCCESS_REDUCTION,
            explosion: Explosion::Levy,
            selection: Selection::Elitist,
            exploration_phase: EXPLORATION_PHASE,
        }
    }
}

impl MlotfwaParams {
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
            return e("spark_min_fraction", "must be a positive number");
        }
        if !(self.spark_max_fraction >= self.spark_min_fraction && self.spark_max_fraction <= 10.0)
        {
            return e("spark_max_fraction", "must lie in [spark_min_fraction, 10]");
        }
        if !(self.amplitude > 0.0 && self.amplitude.is_finite()) {
            return e("amplitude", "must be a positive number");
        }
        if !(self.min_amplitude_init >= 0.0 && self.min_amplitude_init.is_finite()) {
            return e("min_amplitude_init", "must be a non-negative number");
        }
        if !(self.min_amplitude_final >= 0.0 && self.min_amplitude_final <= self.min_amplitude_init)
        {
            return e("min_amplitude_final", "must lie in [0, min_amplitude_init]");
        }
        for (f, v) in [
            ("gaussian_init", self.gaussian_init),
            ("gaussian_final", self.gaussian_final),
        ] {
            if !(0.0..=1e6).contains(&v) {
                return e(f, "must lie in [0, 1e6]");
            }
        }
        if self.amplitude_cap.is_nan() || self.amplitude_cap <= 0.0 {
            return e("amplitude_cap", "must be a positive number (or inf)");
        }
        if !(self.success_rate >= 0.0 && self.success_rate < 1.0) {
            return e("success_rate", "must lie in [0, 1)");
        }
        if !(self.core_amplification >= 1.0 && self.core_amplification <= 10.0) {
            return e("core_amplification", "must lie in [1, 10]");
        }
        if !(self.core_reduction > 0.0 && self.core_reduction <= 1.0) {
            return e("core_reduction", "must lie in (0, 1]");
        }
        if !(self.learning_rate > 0.0 && self.learning_rate < 1.0) {
            return e("learning_rate", "must lie in (0, 1)");
        }
        if !(0.0..=1.0).contains(&self.exploration_phase) {
            return e("exploration_phase", "must lie in [0, 1]");
        }
        Ok(())
    }

    fn max_sparks_per_firework(&self) -> usize {
        (self.spark_max_fraction * self.sparks as f64)
            .round()
            .max(1.0) as usize
    }
}

/// The constant ε of Eqs. 19 and 21.
pub const EPSILON: f64 = f64::EPSILON;

/// Spark counts, Eqs. 19–20: `S_i = m (y_max − J_i + ε) / (Σ_j (y_max − J_j) + ε)`,
/// then `round(a·m)` below `a·m`, `round(b·m)` above `b·m`, `round(S_i)` otherwise.
/// Non-finite costs count as `y_max` (the worst finite cost).
pub fn spark_counts(costs: &[f64], m: usize, a: f64, b: f64, out: &mut [usize]) {
    let (ymax, _) = finite_range(costs);
    let sum: f64 = costs.iter().map(|&j| ymax - clampc(j, ymax)).sum();
    let mf = m as f64;
    for (o, &j) in out.iter_mut().zip(costs) {
        let s = mf * (ymax - clampc(j, ymax) + EPSILON) / (sum + EPSILON);
        *o = if s < a * mf {
            (a * mf).round()
        } else if s > b * mf {
            (b * mf).round()
        } else {
            s.round()
        } as usize;
    }
}

/// Amplitudes, Eq. 21: `A_i = A (J_i − y_min + ε) / (Σ_j (J_j − y_min) + ε)`.
/// Non-finite costs count as the worst finite cost.
pub fn amplitudes(costs: &[f64], amplitude: f64, out: &mut [f64]) {
    let (ymax, ymin) = finite_range(costs);
    let sum: f64 = costs.iter().map(|&j| clampc(j, ymax) - ymin).sum();
    for (o, &j) in out.iter_mut().zip(costs) {
        *o = amplitude * (clampc(j, ymax) - ymin + EPSILON) / (sum + EPSILON);
    }
}

/// The minimum amplitude after EFWA: `A_init − (A_init − A_final)·√((2 − p)·p)`
/// at budget fraction `p ∈ [0, 1]` (falls fast at first, then levels off).
pub fn min_amplitude(init: f64, fin: f64, p: f64) -> f64 {
    let p = p.clamp(0.0, 1.0);
    init - (init - fin) * ((2.0 - p) * p).sqrt()
}

/// dynFWA's update of the core amplitude: `× up` after a success
/// ([`CORE_AMPLIFICATION`]), `× down` otherwise ([`SUCCESS_REDUCTION`]),
/// kept within `[lo, hi]`.
pub fn core_amplitude(amp: f64, improved: bool, up: f64, down: f64, lo: f64, hi: f64) -> f64 {
    let f = if improved { up } else { down };
    (amp * f).clamp(lo, hi)
}

/// The success test of the core amplitude (Rechenberg's 1/5 rule applied
/// to dynFWA's core): more than `rate · thrown` of the core firework's
/// `thrown` sparks beat it (`won`).
pub fn succeeded(won: usize, thrown: usize, rate: f64) -> bool {
    thrown > 0 && won as f64 > rate * thrown as f64
}

/// The Gaussian-spark count of Eq. 26 at budget fraction `p = j / g_max`:
/// `round(z_fin + (z_init − z_fin)(1 − p))`.
pub fn gaussian_count(z_init: f64, z_fin: f64, p: f64) -> usize {
    let p = p.clamp(0.0, 1.0);
    (z_fin + (z_init - z_fin) * (1.0 - p)).round().max(0.0) as usize
}

/// The four loser-elimination grades (Eq. 29 and the rules after it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Grade {
    /// `Ĵ < best`: kept unchanged.
    Keep,
    /// `best ≤ Ĵ < best + Δ/2`: learns toward the best, kept only if better.
    Learn,
    /// `best + Δ/2 ≤ Ĵ < best + 3Δ/4`: every coordinate mutated by N(1, 1).
    Mutate,
    /// Otherwise: re-initialised uniformly in the box.
    Reinit,
}

/// The grade of a firework with predicted final cost `predicted`, given the
/// current best cost and `Δ = max Ĵ − best`.
pub fn grade(predicted: f64, best: f64, delta: f64) -> Grade {
    if predicted < best {
        Grade::Keep
    } else if predicted < best + 0.5 * delta {
        Grade::Learn
    } else if predicted < best + 0.75 * delta {
        Grade::Mutate
    } else {
        Grade::Reinit
    }
}

fn finite_range(costs: &[f64]) -> (f64, f64) {
    let mut ymax = f64::NEG_INFINITY;
    let mut ymin = f64::INFINITY;
    for &c in costs {
        if c.is_finite() {
            ymax = ymax.max(c);
            ymin = ymin.min(c);
        }
    }
    if ymax == f64::NEG_INFINITY {
        (0.0, 0.0)
    } else {
        (ymax, ymin)
    }
}

#[inline]
fn clampc(j: f64, ymax: f64) -> f64 {
    if j.is_finite() {
        j
    } else {
        ymax
    }
}

#[inline]
fn total_cmp(a: (f64, usize), b: (f64, usize)) -> std::cmp::Ordering {
    a.0.total_cmp(&b.0).then(a.1.cmp(&b.1))
}

/// The integer whose order is [`f64::total_cmp`]'s order of `x`.
#[inline]
fn order_key(x: f64) -> i64 {
    let b = x.to_bits() as i64;
    b ^ (((b >> 63) as u64) >> 1) as i64
}

/// Insert `key` into `kept`, the at most `n` smallest keys seen so far in
/// ascending [`total_cmp`] order, if it belongs there (`kept` has capacity
/// for `n + 1`, so this never allocates).
#[inline]
fn keep_smallest(kept: &mut Vec<(f64, usize)>, n: usize, key: (f64, usize)) {
    if kept.len() == n {
        match kept.last() {
            Some(&last) if total_cmp(key, last) == Less => {
                kept.pop();
            }
            _ => return,
        }
    }
    let mut at = kept.len();
    while at > 0 && total_cmp(key, kept[at - 1]) == Less {
        at -= 1;
    }
    kept.insert(at, key);
}

/// The positions of the `k` smallest and the `k` largest of `keys` (each an
/// [`order_key`]; ties broken by position) in `ends`: `ends[t]` is the
/// position of the t-th smallest, `ends[k + t]` that of the t-th largest
/// (`2k ≤ keys.len()`). Each key's rank is counted without a branch: the
/// keys are few (a firework's sparks), and a comparison that decides an
/// insertion costs a mispredicted branch about every other time.
#[inline(always)]
fn rank_ends(keys: &[i64], k: usize, ends: &mut [usize]) {
    let count = keys.len();
    debug_assert!(2 * k <= count && ends.len() >= 2 * k);
    for (a, &ka) in keys.iter().enumerate() {
        // Keys before position a rank below it when not greater, keys after
        // it when smaller.
        let before = keys[..a].iter().filter(|&&kb| kb <= ka).count();
        let after = keys[a + 1..].iter().filter(|&&kb| kb < ka).count();
        let r = before + after;
        if r < k {
            ends[r] = a;
        } else if r >= count - k {
            ends[k + (count - 1 - r)] = a;
        }
    }
}

/// MLoTFWA with its workspace (see the module docs).
#[derive(Debug, Clone)]
pub struct Mlotfwa {
    bounds: Bounds,
    params: MlotfwaParams,
    sigma: f64,
    core_amp: f64,
    width: Vec<f64>,
    fw: Vec<f64>,
    fw_cost: Vec<f64>,
    parent_cost: Vec<f64>,
    new_fw: Vec<f64>,
    new_cost: Vec<f64>,
    new_parent: Vec<f64>,
    pool: Vec<f64>,
    pool_cost: Vec<f64>,
    pool_parent: Vec<usize>,
    pool_len: usize,
    order: Vec<(f64, usize)>,
    keys: Vec<i64>,
    guide: Vec<usize>,
    counts: Vec<usize>,
    amps: Vec<f64>,
    predicted: Vec<f64>,
    grades: Vec<Grade>,
    perm: Vec<usize>,
    tmp: Vec<f64>,
    steps: Vec<f64>,
    ev: Evaluator,
    /// Whether generations run the copy compiled for AVX2 and BMI2
    /// ([`fast_simd`], detected at construction; the same results bit for bit).
    simd: bool,
}

impl Mlotfwa {
    /// Allocate the workspace for `bounds`.
    ///
    /// # Errors
    /// [`crate::Error::Config`] when a parameter is invalid.
    pub fn new(bounds: Bounds, params: MlotfwaParams) -> crate::Result<Self> {
        params.validate()?;
        let d = bounds.dim();
        let n = params.fireworks;
        let smax = n * params.max_sparks_per_firework();
        let zmax = params.gaussian_init.max(params.gaussian_final).round() as usize;
        let zmax = if params.gaussian_as_percent {
            (zmax as f64 * 0.01 * smax as f64).ceil() as usize
        } else {
            zmax
        };
        let cap = smax + zmax + n;
        let width = bounds
            .lower()
            .iter()
            .zip(bounds.upper())
            .map(|(l, u)| u - l)
            .collect();
        let ev = Evaluator::new(&bounds);
        Ok(Mlotfwa {
            sigma: mantegna_sigma(LEVY_CHI),
            core_amp: params.min_amplitude_init,
            width,
            fw: vec![0.0; n * d],
            fw_cost: vec![f64::INFINITY; n],
            parent_cost: vec![f64::INFINITY; n],
            new_fw: vec![0.0; n * d],
            new_cost: vec![f64::INFINITY; n],
            new_parent: vec![f64::INFINITY; n],
            pool: vec![0.0; cap * d],
            pool_cost: vec![f64::INFINITY; cap],
            pool_parent: vec![0; cap],
            pool_len: 0,
            order: Vec::with_capacity(n + cap),
            keys: vec![0; params.max_sparks_per_firework()],
            guide: vec![0; params.max_sparks_per_firework()],
            counts: vec![0; n],
            amps: vec![0.0; n],
            predicted: vec![0.0; n],
            grades: vec![Grade::Keep; n],
            perm: (0..d).collect(),
            tmp: vec![0.0; d],
            steps: vec![0.0; d],
            ev,
            simd: fast_simd(),
            bounds,
            params,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &MlotfwaParams {
        &self.params
    }

    /// The current fireworks (row-major, n × d) and their costs.
    pub fn fireworks(&self) -> (&[f64], &[f64]) {
        (&self.fw, &self.fw_cost)
    }

    /// The grades given by the last loser elimination (one per firework).
    pub fn last_grades(&self) -> &[Grade] {
        &self.grades
    }

    /// One generation: on x86-64 processors with AVX2 and BMI2 a copy
    /// compiled for them (the same IEEE operations — no fused multiply-add —
    /// so the same bits; a test compares the two).
    fn generation(&mut self, obj: &mut dyn Objective, rng: &mut Rng) {
        #[cfg(target_arch = "x86_64")]
        if self.simd {
            #[allow(unsafe_code)]
            // SAFETY: the processor supports AVX2 and BMI2 (`fast_simd`).
            unsafe {
                self.generation_avx2(obj, rng)
            };
            return;
        }
        self.generation_body(obj, rng);
    }

    #[cfg(target_arch = "x86_64")]
    #[allow(unsafe_code)]
    #[target_feature(enable = "avx2,bmi2")]
    unsafe fn generation_avx2(&mut self, obj: &mut dyn Objective, rng: &mut Rng) {
        self.generation_body(obj, rng);
    }

    #[inline(always)]
    fn generation_body(&mut self, obj: &mut dyn Objective, rng: &mut Rng) {
        let d = self.bounds.dim();
        let n = self.params.fireworks;
        let p = self.ev.progress();
        let evals_before = self.ev.evals;
        // The exploration phase: LoTFWA's explosion and selection first.
        let (explosion, selection) = if p < self.params.exploration_phase {
            (Explosion::Uniform, Selection::Independent)
        } else {
            (self.params.explosion, self.params.selection)
        };

        spark_counts(
            &self.fw_cost,
            self.params.sparks,
            self.params.spark_min_fraction,
            self.params.spark_max_fraction,
            &mut self.counts,
        );
        amplitudes(&self.fw_cost, self.params.amplitude, &mut self.amps);
        let (a0, a1) = (
            self.params.min_amplitude_init,
            self.params.min_amplitude_final,
        );
        let amin = min_amplitude(a0, a1, p);
        let best_before = self.fw_cost[0];
        for a in &mut self.amps {
            *a = a.max(amin);
        }
        // The fireworks are sorted: firework 0 is the core (best) one.
        self.amps[0] = self.core_amp;
        let cap = self.params.amplitude_cap * self.core_amp;
        for a in &mut self.amps[1..] {
            *a = a.min(cap);
        }

        // 1. Explosion.
        self.pool_len = 0;
        let mut n_guided = 0;
        'explode: for i in 0..n {
            let start = self.pool_len;
            let src = &self.fw[i * d..(i + 1) * d];
            for _ in 0..self.counts[i] {
                let slot = self.pool_len;
                let x = &mut self.pool[slot * d..(slot + 1) * d];
                x.copy_from_slice(src);
                let amp = self.amps[i];
                // All four rows have length d, so one bounds check per
                // coordinate covers the four accesses.
                let (lo, hi) = (&self.bounds.lower()[..d], &self.bounds.upper()[..d]);
                let width = &self.width[..d];
                if explosion == Explosion::Uniform {
                    let c = 0.01 * self.sigma * amp;
                    for (k, v) in x.iter_mut().enumerate() {
                        let u = 2.0 * unif(rng) - 1.0;
                        *v = reflect(*v + c * width[k] * u, lo[k], hi[k]);
                    }
                } else {
                    let z = ((d as f64) * unif(rng)).round().max(1.0) as usize;
                    let dims = choose_dims(rng, &mut self.perm, z);
                    let z = dims.len();
                    super::levy::levy_fill_inline(rng, self.sigma, &mut self.steps[..z]);
                    for (&k, &l) in self.perm[dims].iter().zip(&self.steps[..z]) {
                        if k < d {
                            x[k] = reflect(x[k] + amp * width[k] * l, lo[k], hi[k]);
                        }
                    }
                }
                match self.ev.eval(obj, x) {
                    Some(c) => {
                        self.pool_cost[slot] = c;
                        self.pool_parent[slot] = i;
                        self.pool_len += 1;
                    }
                    None => break 'explode,
                }
            }
            if self.params.guided_sparks {
                match self.guided_spark(obj, i, start) {
                    Some(true) => n_guided += 1,
                    Some(false) => {}
                    None => break 'explode,
                }
            }
        }

        let n_expl = self.pool_len;
        let (lo, hi) = (self.bounds.lower(), self.bounds.upper());
        // The 1/5 rule on the core firework's explosion sparks.
        let (mut won, mut thrown) = (0usize, 0usize);
        for q in 0..n_expl {
            if self.pool_parent[q] == 0 {
                thrown += 1;
                won += usize::from(self.pool_cost[q] < best_before);
            }
        }
        let improved = succeeded(won, thrown, self.params.success_rate);
        self.core_amp = self.adapt_core(improved);

        // 2. Gaussian sparks.
        let mut zj = gaussian_count(self.params.gaussian_init, self.params.gaussian_final, p);
        if self.params.gaussian_as_percent {
            zj = (zj as f64 * 0.01 * (n_expl - n_guided) as f64).round() as usize;
        }
        for _ in 0..zj {
            if self.ev.stopped() {
                break;
            }
            let slot = self.pool_len;
            let s = index(rng, n + n_expl);
            let parent = if s < n {
                self.pool[slot * d..(slot + 1) * d].copy_from_slice(&self.fw[s * d..(s + 1) * d]);
                s
            } else {
                let q = s - n;
                self.pool.copy_within(q * d..(q + 1) * d, slot * d);
                self.pool_parent[q]
            };
            let x = &mut self.pool[slot * d..(slot + 1) * d];
            let k = index(rng, d);
            x[k] = reflect(x[k] * (1.0 + normal(rng)), lo[k], hi[k]);
            if let Some(c) = self.ev.eval(obj, x) {
                self.pool_cost[slot] = c;
                self.pool_parent[slot] = parent;
                self.pool_len += 1;
            }
        }

        // 3. Selection.
        self.select(selection);
        for j in 0..n {
            let (c, s) = self.order[j];
            let dst = &mut self.new_fw[j * d..(j + 1) * d];
            let parent = if s < n {
                dst.copy_from_slice(&self.fw[s * d..(s + 1) * d]);
                s
            } else {
                let q = s - n;
                dst.copy_from_slice(&self.pool[q * d..(q + 1) * d]);
                self.pool_parent[q]
            };
            self.new_cost[j] = c;
            self.new_parent[j] = self.fw_cost[parent];
        }
        std::mem::swap(&mut self.fw, &mut self.new_fw);
        std::mem::swap(&mut self.fw_cost, &mut self.new_cost);
        std::mem::swap(&mut self.parent_cost, &mut self.new_parent);

        // 4. Loser elimination.
        let per_gen = (self.ev.evals - evals_before).max(1);
        let remaining = self.ev.remaining_generations(per_gen).min(1e12);
        self.eliminate_losers(obj, rng, remaining);
        self.sort_fireworks();
    }

    /// Step 3: the keys (cost, index) of the next fireworks in `order`,
    /// indices below n naming fireworks and n + q pool entry q.
    #[inline(always)]
    fn select(&mut self, selection: Selection) {
        let n = self.params.fireworks;
        self.order.clear();
        match selection {
            Selection::Elitist => {
                // One pass keeping the n smallest keys (cost, index) sorted:
                // a candidate costs one comparison unless it enters them.
                // The keys are distinct, so this is the first n of a full
                // sort.
                for (i, &c) in self.fw_cost.iter().enumerate() {
                    keep_smallest(&mut self.order, n, (c, i));
                }
                for (q, &c) in self.pool_cost[..self.pool_len].iter().enumerate() {
                    keep_smallest(&mut self.order, n, (c, n + q));
                }
            }
            Selection::Independent => {
                // Firework i: the smallest key among itself and its sparks.
                for (i, &c) in self.fw_cost.iter().enumerate() {
                    self.order.push((c, i));
                }
                for (q, &c) in self.pool_cost[..self.pool_len].iter().enumerate() {
                    let i = self.pool_parent[q];
                    if total_cmp((c, n + q), self.order[i]) == Less {
                        self.order[i] = (c, n + q);
                    }
                }
            }
        }
    }

    /// The next core amplitude (the 1/5 rule's step).
    fn adapt_core(&self, improved: bool) -> f64 {
        core_amplitude(
            self.core_amp,
            improved,
            self.params.core_amplification,
            self.params.core_reduction,
            self.params.min_amplitude_final,
            self.params.amplitude,
        )
    }

    /// GFWA's guided spark of firework `i`, whose explosion sparks are
    /// `pool[start..pool_len]`: `x_i + (mean of the best σλ sparks − mean of
    /// the worst σλ)`, σ = [`GUIDE_FRACTION`], reflected into the box.
    /// `Some(true)` when one was evaluated, `Some(false)` when the firework
    /// has too few sparks (fewer than 2), `None` when the budget ran out.
    #[inline(always)]
    fn guided_spark(&mut self, obj: &mut dyn Objective, i: usize, start: usize) -> Option<bool> {
        let d = self.bounds.dim();
        let count = self.pool_len - start;
        if count < 2 {
            return Some(false);
        }
        if self.ev.stopped() {
            return None;
        }
        let k = ((GUIDE_FRACTION * count as f64).round() as usize).clamp(1, count / 2);
        // Only the k best (ascending) and the k worst (descending) are
        // used; the keys (cost by `total_cmp`, then index) are distinct, so
        // these are exactly the first and the last k of a full sort.
        let keys = &mut self.keys[..count];
        for (t, &c) in keys.iter_mut().zip(&self.pool_cost[start..self.pool_len]) {
            *t = order_key(c);
        }
        rank_ends(keys, k, &mut self.guide);
        let slot = self.pool_len;
        let (lo, hi) = (self.bounds.lower(), self.bounds.upper());
        let (head, tail) = self.pool.split_at_mut(slot * d);
        let x = &mut tail[..d];
        x.copy_from_slice(&self.fw[i * d..(i + 1) * d]);
        let inv = 1.0 / k as f64;
        for t in 0..k {
            let good = start + self.guide[t];
            let bad = start + self.guide[k + t];
            for j in 0..d {
                x[j] += (head[good * d + j] - head[bad * d + j]) * inv;
            }
        }
        for j in 0..d {
            x[j] = reflect(x[j], lo[j], hi[j]);
        }
        let c = self.ev.eval(obj, x)?;
        self.pool_cost[slot] = c;
        self.pool_parent[slot] = i;
        self.pool_len += 1;
        Some(true)
    }

    /// Loser elimination on the current (sorted) fireworks: predicted costs
    /// `Ĵ_j = J_j − remaining·δ_j` with `δ_j = max(0, parent_cost_j − J_j)`,
    /// then one of the four grades per firework.
    fn eliminate_losers(&mut self, obj: &mut dyn Objective, rng: &mut Rng, remaining: f64) {
        let d = self.bounds.dim();
        let n = self.params.fireworks;
        for j in 0..n {
            let (c, pc) = (self.fw_cost[j], self.parent_cost[j]);
            let delta = if c.is_finite() && pc.is_finite() {
                (pc - c).max(0.0)
            } else {
                0.0
            };
            self.predicted[j] = if delta > 0.0 {
                c - remaining * delta
            } else {
                c
            };
        }
        // The best firework (smallest cost; index of the first minimum).
        let mut b = 0;
        for j in 1..n {
            if self.fw_cost[j] < self.fw_cost[b] {
                b = j;
            }
        }
        let best = self.fw_cost[b];
        let worst_pred = self
            .predicted
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let spread = worst_pred - best;
        let gamma = self.params.learning_rate;
        let (lo, hi) = (self.bounds.lower(), self.bounds.upper());
        for j in 0..n {
            let g = if j == b {
                Grade::Keep
            } else {
                grade(self.predicted[j], best, spread)
            };
            self.grades[j] = g;
            match g {
                Grade::Keep => {}
                Grade::Learn => {
                    for k in 0..d {
                        self.tmp[k] =
                            (1.0 - gamma) * self.fw[j * d + k] + gamma * self.fw[b * d + k];
                        self.tmp[k] = self.tmp[k].clamp(lo[k], hi[k]);
                    }
                    if let Some(c) = self.ev.eval(obj, &self.tmp) {
                        if c < self.fw_cost[j] {
                            self.fw[j * d..(j + 1) * d].copy_from_slice(&self.tmp);
                            self.fw_cost[j] = c;
                        }
                    }
                }
                Grade::Mutate => {
                    for k in 0..d {
                        self.tmp[k] =
                            reflect(self.fw[j * d + k] * (1.0 + normal(rng)), lo[k], hi[k]);
                    }
                    if let Some(c) = self.ev.eval(obj, &self.tmp) {
                        self.fw[j * d..(j + 1) * d].copy_from_slice(&self.tmp);
                        self.fw_cost[j] = c;
                    }
                }
                Grade::Reinit => {
                    uniform_point(rng, &self.bounds, &mut self.tmp);
                    if let Some(c) = self.ev.eval(obj, &self.tmp) {
                        self.fw[j * d..(j + 1) * d].copy_from_slice(&self.tmp);
                        self.fw_cost[j] = c;
                    }
                }
            }
        }
    }

    fn sort_fireworks(&mut self) {
        let d = self.bounds.dim();
        let n = self.params.fireworks;
        self.order.clear();
        for (i, &c) in self.fw_cost.iter().enumerate() {
            self.order.push((c, i));
        }
        self.order.sort_unstable_by(|a, b| total_cmp(*a, *b));
        for j in 0..n {
            let (c, s) = self.order[j];
            self.new_fw[j * d..(j + 1) * d].copy_from_slice(&self.fw[s * d..(s + 1) * d]);
            self.new_cost[j] = c;
        }
        std::mem::swap(&mut self.fw, &mut self.new_fw);
        std::mem::swap(&mut self.fw_cost, &mut self.new_cost);
    }
}

impl Optimizer for Mlotfwa {
    fn name(&self) -> &'static str {
        "mlotfwa"
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn solve(
        &mut self,
        objective: &mut dyn Objective,
        limits: &super::Limits,
        rng: &mut Rng,
        warm_start: Option<&[f64]>,
    ) -> crate::Result<SolveReport> {
        let d = self.bounds.dim();
        check_inputs(limits, d, warm_start)?;
        self.ev.begin(limits);
        self.core_amp = self.params.min_amplitude_init;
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
        self.sort_fireworks();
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optim::{rng_from_seed, Limits};

    #[test]
    fn spark_counts_match_hand_computation() {
        // y_max = 5; y_max − J = 4, 3, 2, 1, 0 (sum 10); S = 20, 15, 10, 5, 0;
        // bounds round(0.2·50) = 10 and round(1·50) = 50.
        let mut out = [0; 5];
        spark_counts(&[1.0, 2.0, 3.0, 4.0, 5.0], 50, 0.2, 1.0, &mut out);
        assert_eq!(out, [20, 15, 10, 10, 10]);
        // FWA's bounds a = 0.04 → round(2).
        spark_counts(&[1.0, 2.0, 3.0, 4.0, 5.0], 50, 0.04, 1.0, &mut out);
        assert_eq!(out, [20, 15, 10, 5, 2]);
        // All equal: S_i = m ε / ε = m for each, capped at round(b·m).
        spark_counts(&[3.0; 5], 50, 0.2, 0.5, &mut out);
        assert_eq!(out, [25; 5]);
        // Non-finite costs count as the worst.
        spark_counts(
            &[1.0, f64::NAN, 3.0, f64::INFINITY, 2.0],
            50,
            0.2,
            1.0,
            &mut out,
        );
        assert_eq!(out, [33, 10, 10, 10, 17]);
    }

    #[test]
    fn amplitudes_match_hand_computation() {
        // J − y_min = 0, 1, 2, 3, 4 (sum 10): A_i = 20·(·)/10.
        let mut out = [0.0; 5];
        amplitudes(&[1.0, 2.0, 3.0, 4.0, 5.0], 20.0, &mut out);
        let want = [0.0, 2.0, 4.0, 6.0, 8.0];
        for (o, w) in out.iter().zip(want) {
            assert!((o - w).abs() < 1e-12, "{out:?}");
        }
        assert!(out[0] > 0.0 && out[0] < 1e-14, "best gets ~ A·ε/Σ");
        assert!((min_amplitude(1.0, 0.0, 0.0) - 1.0).abs() < 1e-15);
        assert!((min_amplitude(1.0, 0.0, 1.0)).abs() < 1e-15);
        assert!((min_amplitude(2.0, 1.0, 0.5) - (2.0 - 0.75f64.sqrt())).abs() < 1e-15);
    }

    #[test]
    fn core_amplitudes_match_hand_computation() {
        assert!((core_amplitude(1.0, true, 1.2, 0.9, 1e-3, 20.0) - 1.2).abs() < 1e-15);
        assert!((core_amplitude(1.0, false, 1.2, 0.9, 1e-3, 20.0) - 0.9).abs() < 1e-15);
        assert_eq!(core_amplitude(19.0, true, 1.2, 0.9, 1e-3, 20.0), 20.0);
        assert_eq!(core_amplitude(1e-3, false, 1.2, 0.9, 1e-3, 20.0), 1e-3);
    }

    #[test]
    fn the_success_schedule_follows_the_one_fifth_rule() {
        assert!(!succeeded(2, 10, 0.2), "exactly 1/5 is not a success");
        assert!(succeeded(3, 10, 0.2));
        assert!(!succeeded(0, 0, 0.0), "no sparks, no success");
        assert!(succeeded(1, 10, 0.0));
        // One generation in which every spark beats the core (each
        // evaluation is cheaper than the one before) amplifies by 1.2; one in
        // which none does (each dearer) reduces by 0.8.
        let b = Bounds::cube(4, -1.0, 1.0).unwrap();
        for (sign, want) in [(-1.0, 1.2), (1.0, 0.8)] {
            let mut o = Mlotfwa::new(b.clone(), MlotfwaParams::default()).unwrap();
            let count = std::cell::Cell::new(0.0);
            let mut f = |_: &[f64]| {
                count.set(count.get() + 1.0);
                sign * count.get()
            };
            let mut rng = rng_from_seed(3);
            o.solve(&mut f, &Limits::generations(1), &mut rng, None)
                .unwrap();
            assert!((o.core_amp - want).abs() < 1e-15, "{sign}: {}", o.core_amp);
        }
    }

    #[test]
    fn guided_spark_adds_the_top_minus_bottom_mean() {
        // One firework at (1, 1) with 10 sparks; σ = 0.2 → the best 2 and
        // the worst 2 sparks. The spark of cost c sits at (c, −c): best mean
        // (0.5, −0.5), worst mean (8.5, −8.5), Δ = (−8, 8).
        let b = Bounds::cube(2, -10.0, 10.0).unwrap();
        let p = MlotfwaParams {
            fireworks: 1,
            sparks: 10,
            ..MlotfwaParams::default()
        };
        let mut o = Mlotfwa::new(b, p).unwrap();
        o.ev.begin(&Limits::evaluations(1000));
        o.fw[..2].copy_from_slice(&[1.0, 1.0]);
        // Spark q has cost c = 7q mod 10 (out of order, to exercise the
        // ranking) and sits at (c, −c).
        for q in 0..10 {
            let c = ((q * 7) % 10) as f64;
            o.pool_cost[q] = c;
            o.pool[2 * q] = c;
            o.pool[2 * q + 1] = -c;
        }
        o.pool_len = 10;
        let mut f = sphere;
        assert_eq!(o.guided_spark(&mut f, 0, 0), Some(true));
        assert_eq!(o.pool_len, 11);
        assert_eq!(o.pool[20..22], [-7.0, 9.0]);
        assert_eq!(o.pool_cost[10], 49.0 + 81.0);
        // Reflected into the box when the step overshoots: from (−5, 5),
        // −13 → −10 − (−13 + 10) = −7 and 13 → 7.
        o.fw[..2].copy_from_slice(&[-5.0, 5.0]);
        o.pool_len = 10;
        assert_eq!(o.guided_spark(&mut f, 0, 0), Some(true));
        assert_eq!(o.pool[20..22], [-7.0, 7.0]);
        // Fewer than two sparks: none.
        o.pool_len = 1;
        assert_eq!(o.guided_spark(&mut f, 0, 0), Some(false));
    }

    #[test]
    fn kept_and_ranked_keys_are_the_ends_of_a_full_sort() {
        // Costs with ties, signed zeros, infinities and NaN of both signs;
        // the index breaks ties.
        let mut rng = rng_from_seed(3);
        for len in [2, 3, 5, 12, 50] {
            for _ in 0..20 {
                let keys: Vec<(f64, usize)> = (0..len)
                    .map(|q| {
                        let c = match index(&mut rng, 10) {
                            0 => f64::INFINITY,
                            1 => f64::NEG_INFINITY,
                            2 => f64::NAN,
                            3 => -f64::NAN,
                            4 => -0.0,
                            r => (r % 3) as f64,
                        };
                        (c, q)
                    })
                    .collect();
                let mut sorted = keys.clone();
                sorted.sort_unstable_by(|a, b| total_cmp(*a, *b));
                let ints: Vec<i64> = keys.iter().map(|&(c, _)| order_key(c)).collect();
                let bits = |v: &[(f64, usize)]| {
                    v.iter().map(|&(c, q)| (c.to_bits(), q)).collect::<Vec<_>>()
                };
                for k in 1..=len / 2 {
                    let mut lo = Vec::with_capacity(k + 1);
                    for &key in &keys {
                        keep_smallest(&mut lo, k, key);
                    }
                    assert_eq!(bits(&lo), bits(&sorted[..k]), "len {len}, k {k}");
                    let mut ends = vec![usize::MAX; 2 * k];
                    rank_ends(&ints, k, &mut ends);
                    let first: Vec<usize> = sorted[..k].iter().map(|&(_, q)| q).collect();
                    let last: Vec<usize> =
                        sorted[len - k..].iter().rev().map(|&(_, q)| q).collect();
                    assert_eq!(ends[..k], first[..], "len {len}, k {k}");
                    assert_eq!(ends[k..], last[..], "len {len}, k {k}");
                }
            }
        }
    }

    /// Two solves with seed 5 of a shifted sphere (optimum at 0.3 in every
    /// coordinate, 0.5 + 0.3 for the third, whose box excludes 0.3) within
    /// `evals` evaluations, and whether every evaluated point lay in `b`.
    fn solve_twice(b: &Bounds, p: MlotfwaParams, evals: u64) -> (bool, SolveReport, SolveReport) {
        let mut o = Mlotfwa::new(b.clone(), p).unwrap();
        let inside = std::cell::Cell::new(true);
        let mut f = |x: &[f64]| {
            inside.set(inside.get() && b.contains(x));
            x.iter()
                .enumerate()
                .map(|(k, v)| (v - if k == 2 { 0.8 } else { 0.3 }).powi(2))
                .sum::<f64>()
        };
        let lim = Limits::evaluations(evals);
        let r1 = o.solve(&mut f, &lim, &mut rng_from_seed(5), None).unwrap();
        let r2 = o.solve(&mut f, &lim, &mut rng_from_seed(5), None).unwrap();
        (inside.get(), r1, r2)
    }

    #[test]
    fn with_and_without_guided_sparks_it_stays_in_the_box_is_deterministic_and_converges() {
        let b = Bounds::new(
            vec![-3.0, -5.0, 0.5, -1.0, -2.0, -4.0, -1.0, -3.0, -2.0, -1.0],
            vec![4.0, 2.0, 6.0, 3.0, 2.0, 1.0, 5.0, 3.0, 2.0, 1.0],
        )
        .unwrap();
        for guided in [false, true] {
            let p = MlotfwaParams {
                guided_sparks: guided,
                min_amplitude_final: 1e-6,
                ..MlotfwaParams::default()
            };
            let (inside, r1, r2) = solve_twice(&b, p, 20_000);
            assert!(inside, "{guided}");
            assert_eq!(r1.best_cost.to_bits(), r2.best_cost.to_bits());
            assert_eq!(r1.evaluations, 20_000);
            assert!(r1.best_cost < 1e-2, "{guided}: {}", r1.best_cost);
        }
    }

    #[test]
    fn explosion_and_selection_variants_stay_in_the_box_are_deterministic_and_converge() {
        let b = Bounds::new(
            vec![-3.0, -5.0, 0.5, -1.0, -2.0],
            vec![4.0, 2.0, 6.0, 3.0, 2.0],
        )
        .unwrap();
        for explosion in [Explosion::Levy, Explosion::Uniform] {
            for selection in [Selection::Elitist, Selection::Independent] {
                let p = MlotfwaParams {
                    explosion,
                    selection,
                    ..MlotfwaParams::default()
                };
                let (inside, r1, r2) = solve_twice(&b, p, 10_000);
                assert!(inside, "{explosion:?} {selection:?}");
                assert_eq!(r1.best_cost.to_bits(), r2.best_cost.to_bits());
                assert!(
                    r1.best_cost < 1e-4,
                    "{explosion:?} {selection:?}: {}",
                    r1.best_cost
                );
            }
        }
    }

    #[test]
    fn the_exploration_phase_runs_lotfwas_operators_first() {
        // A phase over the whole budget is the uniform explosion with
        // independent selection throughout; no phase is the configured
        // operators throughout; a partial phase differs from both.
        let b = Bounds::cube(8, -5.0, 5.0).unwrap();
        let run = |p: MlotfwaParams| {
            let mut o = Mlotfwa::new(b.clone(), p).unwrap();
            let mut f = |x: &[f64]| x.iter().map(|v| (v - 1.0) * (v - 1.0)).sum::<f64>();
            let r = o.solve(
                &mut f,
                &Limits::evaluations(3_000),
                &mut rng_from_seed(9),
                None,
            );
            r.unwrap().best_cost.to_bits()
        };
        let with = |phase: f64, explosion, selection| MlotfwaParams {
            exploration_phase: phase,
            explosion,
            selection,
            ..MlotfwaParams::default()
        };
        let (lv, el) = (Explosion::Levy, Selection::Elitist);
        let (un, ind) = (Explosion::Uniform, Selection::Independent);
        assert_eq!(run(with(1.0, lv, el)), run(with(0.0, un, ind)));
        let paper = run(with(0.0, lv, el));
        let phased = run(with(0.2, lv, el));
        assert_ne!(phased, paper);
        assert_ne!(phased, run(with(1.0, lv, el)));
        assert_eq!(
            MlotfwaParams::default().exploration_phase,
            EXPLORATION_PHASE
        );
        assert!(with(-0.1, lv, el).validate().is_err());
        assert!(with(f64::NAN, lv, el).validate().is_err());
        assert!(with(1.5, lv, el).validate().is_err());
    }

    #[test]
    fn a_uniform_explosion_moves_every_coordinate_within_the_amplitude() {
        let b = Bounds::cube(6, -100.0, 100.0).unwrap();
        let p = MlotfwaParams {
            fireworks: 1,
            sparks: 20,
            guided_sparks: false,
            gaussian_init: 0.0,
            gaussian_final: 0.0,
            explosion: Explosion::Uniform,
            ..MlotfwaParams::default()
        };
        let mut o = Mlotfwa::new(b, p).unwrap();
        o.ev.begin(&Limits::evaluations(1000));
        o.fw.copy_from_slice(&[1.0, -2.0, 3.0, 0.0, 5.0, -6.0]);
        o.fw_cost[0] = sphere(&o.fw);
        let before = o.fw.clone();
        // The core amplitude starts at 1: steps within 1 · 200 · 0.01 · σ.
        let reach = 200.0 * 0.01 * o.sigma;
        let mut f = sphere;
        o.generation_body(&mut f, &mut rng_from_seed(4));
        assert_eq!(o.pool_len, 20);
        for q in 0..20 {
            for (k, &x0) in before.iter().enumerate() {
                let step = (o.pool[q * 6 + k] - x0).abs();
                assert!(
                    step > 0.0 && step <= reach,
                    "spark {q}, coordinate {k}: {step}"
                );
            }
        }
    }

    #[test]
    fn independent_selection_keeps_each_lineage_best() {
        // Two fireworks (costs 5 and 1) and four sparks: firework 0's
        // children cost 3 and 0.5, firework 1's 2 and 0.7. Elitist: the two
        // best overall (both firework 0's). Independent: the best of each.
        let b = Bounds::cube(2, -10.0, 10.0).unwrap();
        for (selection, want) in [
            (Selection::Elitist, [(0.5, 3), (0.7, 5)]),
            (Selection::Independent, [(0.5, 3), (0.7, 5)]),
        ] {
            let p = MlotfwaParams {
                fireworks: 2,
                selection,
                ..MlotfwaParams::default()
            };
            let mut o = Mlotfwa::new(b.clone(), p).unwrap();
            o.fw_cost.copy_from_slice(&[5.0, 1.0]);
            o.pool_cost[..4].copy_from_slice(&[3.0, 0.5, 2.0, 0.7]);
            o.pool_parent[..4].copy_from_slice(&[0, 0, 1, 1]);
            o.pool_len = 4;
            o.select(selection);
            assert_eq!(o.order[..], want[..], "{selection:?}");
        }
        // Firework 1's children both worse than it: independent selection
        // keeps firework 1, elitist takes firework 0's two children.
        for (selection, want) in [
            (Selection::Elitist, [(0.2, 3), (0.5, 2)]),
            (Selection::Independent, [(0.2, 3), (1.0, 1)]),
        ] {
            let p = MlotfwaParams {
                fireworks: 2,
                selection,
                ..MlotfwaParams::default()
            };
            let mut o = Mlotfwa::new(b.clone(), p).unwrap();
            o.fw_cost.copy_from_slice(&[5.0, 1.0]);
            o.pool_cost[..4].copy_from_slice(&[0.5, 0.2, 2.0, 3.0]);
            o.pool_parent[..4].copy_from_slice(&[0, 0, 1, 1]);
            o.pool_len = 4;
            o.select(selection);
            assert_eq!(o.order[..], want[..], "{selection:?}");
        }
    }

    #[test]
    fn the_simd_copy_gives_the_portable_results_bit_for_bit() {
        // On a processor without AVX2 and BMI2 both runs take the portable
        // path and the test is trivially true; CI's machines have them.
        use crate::optim::benchmarks::{Function, Problem};
        for (function, variant) in [
            (Function::Rosenbrock, MlotfwaParams::default()),
            (
                Function::Ackley,
                MlotfwaParams {
                    exploration_phase: 0.0,
                    ..MlotfwaParams::default()
                },
            ),
            (Function::Griewank, MlotfwaParams::default()),
            (
                Function::Rastrigin,
                MlotfwaParams {
                    gaussian_as_percent: false,
                    guided_sparks: false,
                    ..MlotfwaParams::default()
                },
            ),
        ] {
            let mut problem = Problem::new(function, true, 10);
            let bounds = problem.bounds().unwrap();
            let limits = Limits::evaluations(20_000);
            let mut runs = Vec::new();
            for simd in [fast_simd(), false] {
                let mut opt = Mlotfwa::new(bounds.clone(), variant).unwrap();
                opt.simd = simd;
                let mut rng = rng_from_seed(7);
                let r = opt.solve(&mut problem, &limits, &mut rng, None).unwrap();
                runs.push((r.best_cost.to_bits(), r.evaluations, opt.best_x().to_vec()));
            }
            assert_eq!(runs[0], runs[1], "{function:?}");
        }
    }

    #[test]
    fn gaussian_count_is_eq_26() {
        assert_eq!(gaussian_count(140.0, 70.0, 0.0), 140);
        assert_eq!(gaussian_count(140.0, 70.0, 0.5), 105);
        assert_eq!(gaussian_count(140.0, 70.0, 1.0), 70);
        // j = 30 of g_max = 100: 70 + 70·70/100 = 119.
        assert_eq!(gaussian_count(140.0, 70.0, 0.3), 119);
    }

    #[test]
    fn grades_follow_the_four_bands() {
        // best = 1, Δ = 4: bands [1, 3), [3, 4), [4, ∞).
        assert_eq!(grade(0.5, 1.0, 4.0), Grade::Keep);
        assert_eq!(grade(1.0, 1.0, 4.0), Grade::Learn);
        assert_eq!(grade(2.9, 1.0, 4.0), Grade::Learn);
        assert_eq!(grade(3.0, 1.0, 4.0), Grade::Mutate);
        assert_eq!(grade(3.9, 1.0, 4.0), Grade::Mutate);
        assert_eq!(grade(4.0, 1.0, 4.0), Grade::Reinit);
        assert_eq!(grade(f64::INFINITY, 1.0, f64::INFINITY), Grade::Reinit);
    }

    fn setup(points: &[[f64; 2]], costs: &[f64], parents: &[f64]) -> Mlotfwa {
        let b = Bounds::cube(2, -10.0, 10.0).unwrap();
        let p = MlotfwaParams {
            fireworks: points.len(),
            ..MlotfwaParams::default()
        };
        let mut o = Mlotfwa::new(b, p).unwrap();
        o.ev.begin(&Limits::evaluations(1000));
        for (j, x) in points.iter().enumerate() {
            o.fw[2 * j..2 * j + 2].copy_from_slice(x);
        }
        o.fw_cost.copy_from_slice(costs);
        o.parent_cost.copy_from_slice(parents);
        o
    }

    fn sphere(x: &[f64]) -> f64 {
        x.iter().map(|v| v * v).sum()
    }

    #[test]
    fn first_grade_keeps_the_firework_bit_for_bit() {
        // Firework 1: J = 2, improved by 1 with 10 generations left: Ĵ = −8 < best = 1.
        let pts = [[1.0, 0.0], [1.0, 1.0], [3.0, 0.0]];
        let mut o = setup(&pts, &[1.0, 2.0, 9.0], &[1.0, 3.0, 9.0]);
        let mut rng = rng_from_seed(1);
        let mut f = sphere;
        o.eliminate_losers(&mut f, &mut rng, 10.0);
        assert_eq!(o.grades[0], Grade::Keep);
        assert_eq!(o.grades[1], Grade::Keep);
        assert_eq!(o.fw[2..4], [1.0, 1.0]);
        assert_eq!(o.fw_cost[1].to_bits(), 2f64.to_bits());
        assert_eq!(o.fw[0..2], [1.0, 0.0]);
    }

    #[test]
    fn second_grade_learns_toward_the_best_only_if_better() {
        // best = 1 at (1,0); Ĵ = 2, 20 (Δ = 19): firework 1 learns, 2 re-initialised.
        let pts = [[1.0, 0.0], [1.0, 1.0], [4.0, 2.0]];
        let mut o = setup(&pts, &[1.0, 2.0, 20.0], &[1.0, 2.0, 20.0]);
        let mut rng = rng_from_seed(2);
        let mut f = sphere;
        o.eliminate_losers(&mut f, &mut rng, 10.0);
        assert_eq!(o.grades[1], Grade::Learn);
        // (1 − 0.4)(1, 1) + 0.4 (1, 0) = (1, 0.6), cost 1.36 < 2: accepted.
        assert!((o.fw[2] - 1.0).abs() < 1e-15 && (o.fw[3] - 0.6).abs() < 1e-15);
        assert!((o.fw_cost[1] - 1.36).abs() < 1e-12);

        // The same move rejected when it does not improve (cost is −x₂ here).
        let mut o = setup(&pts, &[1.0, 2.0, 20.0], &[1.0, 2.0, 20.0]);
        let mut g = |x: &[f64]| if x[1] > 0.99 { 2.0 } else { 5.0 };
        o.eliminate_losers(&mut g, &mut rng, 10.0);
        assert_eq!(o.grades[1], Grade::Learn);
        assert_eq!(o.fw[2..4], [1.0, 1.0]);
        assert_eq!(o.fw_cost[1], 2.0);
    }

    #[test]
    fn third_grade_mutates_every_coordinate() {
        // best = 0, Ĵ = 0, 6.5, 10 (Δ = 10): firework 1 in [5, 7.5) → Mutate.
        let pts = [[0.5, 0.5], [2.0, 3.0], [5.0, 5.0]];
        let mut o = setup(&pts, &[0.0, 6.5, 10.0], &[0.0, 6.5, 10.0]);
        let mut rng = rng_from_seed(3);
        let mut f = sphere;
        o.eliminate_losers(&mut f, &mut rng, 10.0);
        assert_eq!(o.grades[1], Grade::Mutate);
        assert!(o.fw[2] != 2.0 && o.fw[3] != 3.0);
        assert_eq!(o.fw_cost[1], sphere(&o.fw[2..4]));
        assert!(o.bounds.contains(&o.fw[2..4]));
    }

    #[test]
    fn last_grade_reinitialises_inside_the_box() {
        let pts = [[0.5, 0.5], [2.0, 3.0], [9.0, 9.0]];
        let mut o = setup(&pts, &[0.0, 1.0, 162.0], &[0.0, 1.0, 162.0]);
        let mut rng = rng_from_seed(4);
        let mut f = sphere;
        o.eliminate_losers(&mut f, &mut rng, 10.0);
        assert_eq!(o.grades[2], Grade::Reinit);
        assert_ne!(o.fw[4..6], [9.0, 9.0]);
        assert!(o.bounds.contains(&o.fw[4..6]));
        assert_eq!(o.fw_cost[2], sphere(&o.fw[4..6]));
        assert_eq!(o.grades[0], Grade::Keep);
        assert_eq!(o.fw[0..2], [0.5, 0.5]);
    }
}
