//! Building blocks shared by every algorithm: the evaluation bookkeeper that
//! enforces [`Limits`] and tracks the best point, the boundary mappings
//! (the paper's mirror reflection, Eq. 24, and FWA's modular mapping),
//! Mantegna's constant σ of the Lévy step (Eq. 23; the step itself is drawn
//! in [`super::levy`]), a ziggurat normal sampler and small random helpers.
//!
//! Nothing here allocates after construction.
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698 — Eqs. 23–24.
//! * Mantegna (1994), Phys. Rev. E 49, 4677 — the Lévy-stable step's σ.
//! * Marsaglia, Tsang (2000), "The Ziggurat Method for Generating Random
//!   Variables", J. Stat. Softw. 5(8) — the normal sampler.
//! * Lemire (2019), "Fast Random Integer Generation in an Interval", ACM TOMACS
//!   29(1) — the multiply-shift index.

use super::{Bounds, ExitStatus, Limits, Objective, Rng, SolveReport};
use rand::RngExt;
use std::time::{Duration, Instant};

/// Lévy index χ of the explosion step (the paper's value).
pub const LEVY_CHI: f64 = 1.5;

/// Lanczos approximation of Γ(x) for x > 0 (relative error < 1e-13), used
/// for the Mantegna constant σ(χ).
pub fn gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        std::f64::consts::PI / ((std::f64::consts::PI * x).sin() * gamma(1.0 - x))
    } else {
        let x = x - 1.0;
        let mut a = C[0];
        let t = x + G + 0.5;
        for (i, c) in C.iter().enumerate().skip(1) {
            a += c / (x + i as f64);
        }
        (2.0 * std::f64::consts::PI).sqrt() * t.powf(x + 0.5) * (-t).exp() * a
    }
}

/// Mantegna's σ for Lévy index χ:
/// σ = [Γ(1+χ) sin(πχ/2) / (Γ((1+χ)/2) χ 2^{(χ−1)/2})]^{1/χ}.
pub fn mantegna_sigma(chi: f64) -> f64 {
    let num = gamma(1.0 + chi) * (std::f64::consts::PI * chi / 2.0).sin();
    let den = gamma((1.0 + chi) / 2.0) * chi * 2f64.powf((chi - 1.0) / 2.0);
    (num / den).powf(1.0 / chi)
}

/// The 256-layer ziggurat of the unnormalised normal density
/// `f(x) = exp(−x²/2)` (Marsaglia & Tsang 2000): layer edges `x[i]`, falling
/// from `x[1] = r` to `x[256] = 0`, `x[0] = v / f(r)` the pseudo-width of the
/// base strip, and `f[i] = f(x[i])`.
struct Ziggurat {
    x: [f64; 257],
    f: [f64; 257],
}

const ZIG_R: f64 = 3.654_152_885_361_009;
const ZIG_V: f64 = 4.928_673_233_99e-3;

fn ziggurat() -> &'static Ziggurat {
    static TABLE: std::sync::OnceLock<Ziggurat> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let pdf = |x: f64| (-0.5 * x * x).exp();
        let mut x = [0.0; 257];
        x[0] = ZIG_V / pdf(ZIG_R);
        x[1] = ZIG_R;
        for i in 1..256 {
            let y = ZIG_V / x[i] + pdf(x[i]);
            x[i + 1] = if y < 1.0 { (-2.0 * y.ln()).sqrt() } else { 0.0 };
        }
        x[256] = 0.0;
        let mut f = [0.0; 257];
        for i in 0..257 {
            f[i] = pdf(x[i]);
        }
        Ziggurat { x, f }
    })
}

/// A standard normal draw (ziggurat; the common case is one 64-bit draw, a
/// multiplication and a comparison, inlined).
#[inline(always)]
pub fn normal(rng: &mut Rng) -> f64 {
    normal_from(ziggurat(), rng)
}

/// [`normal`] with the table already fetched, for loops that draw many
/// (the same values, without the table's initialisation check per draw).
#[inline(always)]
fn normal_from(z: &'static Ziggurat, rng: &mut Rng) -> f64 {
    use rand::Rng as _;
    let bits = rng.next_u64();
    let i = (bits & 0xff) as usize;
    // 52 high bits → u in [−1, 1).
    let u = (bits >> 12) as f64 * (2.0 / (1u64 << 52) as f64) - 1.0;
    let x = u * z.x[i];
    if x.abs() < z.x[i + 1] {
        return x;
    }
    normal_slow(rng, z, i, u)
}

#[cold]
#[inline(never)]
fn normal_slow(rng: &mut Rng, z: &Ziggurat, mut i: usize, mut u: f64) -> f64 {
    use rand::Rng as _;
    loop {
        let x = u * z.x[i];
        if x.abs() < z.x[i + 1] {
            return x;
        }
        if i == 0 {
            // The tail beyond r (Marsaglia 1964).
            loop {
                let a = -(1.0 - unif(rng)).ln() / ZIG_R;
                let b = -(1.0 - unif(rng)).ln();
                if 2.0 * b > a * a {
                    return if u < 0.0 { -(ZIG_R + a) } else { ZIG_R + a };
                }
            }
        }
        if z.f[i] + unif(rng) * (z.f[i + 1] - z.f[i]) < (-0.5 * x * x).exp() {
            return x;
        }
        let bits = rng.next_u64();
        i = (bits & 0xff) as usize;
        u = (bits >> 12) as f64 * (2.0 / (1u64 << 52) as f64) - 1.0;
    }
}

/// A uniform draw in [0, 1).
#[inline]
pub fn unif(rng: &mut Rng) -> f64 {
    rng.random::<f64>()
}

/// A uniform index in `0..n` (`n > 0`): the high word of `u64 × n`
/// (Lemire's multiply-shift; its bias, below `n / 2^64`, is far under anything
/// a run can resolve).
#[inline]
pub fn index(rng: &mut Rng, n: usize) -> usize {
    use rand::Rng as _;
    ((u128::from(rng.next_u64()) * n as u128) >> 64) as usize
}

/// Whether this x86-64 processor has AVX2 and BMI2, for which the hot loops
/// have a copy compiled (the same arithmetic, four vector lanes instead of
/// two and non-destructive shifts). Always `false` elsewhere.
#[inline]
pub fn fast_simd() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("bmi2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// The position `u ∈ (−1, 1)` of a 32-bit ziggurat draw: the midpoints of a
/// 2^24 grid from its high 24 bits, never 0.
#[inline(always)]
pub(crate) fn position32(w: u32) -> f64 {
    ((w >> 8) as f64 + 0.5) * (2.0 / (1u32 << 24) as f64) - 1.0
}

/// Mirror reflection into `[lo, hi]` (the paper's Eq. 24), repeated as often
/// as needed so that any finite value lands inside (an overshoot larger than
/// the width folds back and forth). A single overshoot smaller than the width
/// gives exactly Eq. 24: `hi − (x − hi)` above, `lo + (lo − x)` below.
/// Non-finite values: `+inf` → `hi`, `−inf` → `lo`, NaN → the centre.
#[inline]
pub fn reflect(x: f64, lo: f64, hi: f64) -> f64 {
    if x >= lo && x <= hi {
        return x;
    }
    if !x.is_finite() {
        return if x.is_nan() {
            0.5 * (lo + hi)
        } else if x > 0.0 {
            hi
        } else {
            lo
        };
    }
    let w = hi - lo;
    if w <= 0.0 {
        return lo;
    }
    if x > hi && x - hi <= w {
        return hi - (x - hi);
    }
    if x < lo && lo - x <= w {
        return lo + (lo - x);
    }
    let y = (x - lo).rem_euclid(2.0 * w);
    let y = if y > w { 2.0 * w - y } else { y };
    (lo + y).clamp(lo, hi)
}

/// FWA's modular mapping (Tan & Zhu 2010, Eq. 4):
/// `x = lo + |x| mod (hi − lo)` for a coordinate outside the box.
#[inline]
pub fn modular(x: f64, lo: f64, hi: f64) -> f64 {
    if x >= lo && x <= hi {
        return x;
    }
    let w = hi - lo;
    if !x.is_finite() || w <= 0.0 {
        return reflect(x, lo, hi);
    }
    (lo + x.abs() % w).clamp(lo, hi)
}

/// Draw a point uniformly in the box into `x`.
#[inline]
pub fn uniform_point(rng: &mut Rng, bounds: &Bounds, x: &mut [f64]) {
    for ((v, l), u) in x.iter_mut().zip(bounds.lower()).zip(bounds.upper()) {
        *v = l + (u - l) * unif(rng);
    }
}

/// Pick `z` distinct dimensions of `perm` (a permutation of `0..d`, kept
/// between calls) uniformly at random and return where they lie:
/// `perm[range]`. A partial Fisher–Yates shuffle of the shorter side — the
/// `z` chosen dimensions when `z ≤ d/2`, otherwise the `d − z` left out —
/// with two 32-bit indices from each 64-bit draw (Lemire's multiply-shift,
/// bias below `d / 2^32`).
#[inline]
pub fn choose_dims(rng: &mut Rng, perm: &mut [usize], z: usize) -> std::ops::Range<usize> {
    use rand::Rng as _;
    let d = perm.len();
    let z = z.min(d);
    let (k_end, chosen) = if 2 * z <= d {
        (z, 0..z)
    } else {
        (d - z, d - z..d)
    };
    let mut bits = 0u64;
    for k in 0..k_end {
        if k % 2 == 0 {
            bits = rng.next_u64();
        } else {
            bits >>= 32;
        }
        let j = k + (((bits & 0xffff_ffff) * (d - k) as u64) >> 32) as usize;
        perm.swap(k, j);
    }
    chosen
}

/// Check the arguments every [`super::Optimizer::solve`] receives.
///
/// # Errors
/// [`crate::Error::InvalidInput`] as documented on the trait.
pub fn check_inputs(limits: &Limits, dim: usize, warm_start: Option<&[f64]>) -> crate::Result<()> {
    if limits.max_generations.is_none() && limits.max_evaluations.is_none() {
        return Err(crate::Error::input(
            "limits",
            "set max_generations or max_evaluations (or both)",
        ));
    }
    if let Some(t) = limits.target_cost {
        if t.is_nan() {
            return Err(crate::Error::input("limits.target_cost", "is NaN"));
        }
    }
    if let Some(w) = warm_start {
        if w.len() != dim {
            return Err(crate::Error::input(
                "warm_start",
                format!("has {} entries, the bounds have dimension {dim}", w.len()),
            ));
        }
        if let Some(i) = w.iter().position(|v| !v.is_finite()) {
            return Err(crate::Error::input(
                format!("warm_start[{i}]"),
                "is not finite",
            ));
        }
    }
    Ok(())
}

/// Member `i` of an initial population: the warm start (clamped into the
/// box) for member 0 when one is given, otherwise a uniform draw.
pub fn initial_point(
    rng: &mut Rng,
    bounds: &Bounds,
    i: usize,
    warm_start: Option<&[f64]>,
    x: &mut [f64],
) {
    match (i, warm_start) {
        (0, Some(w)) => copy_clamped(w, bounds, x),
        _ => uniform_point(rng, bounds, x),
    }
}

/// Copy a warm start into `x`, clamped into the box.
#[inline]
pub fn copy_clamped(src: &[f64], bounds: &Bounds, x: &mut [f64]) {
    for (((v, s), l), u) in x
        .iter_mut()
        .zip(src)
        .zip(bounds.lower())
        .zip(bounds.upper())
    {
        *v = s.clamp(*l, *u);
    }
}

/// Counts evaluations, enforces the [`Limits`], and remembers the best point
/// ever evaluated (so the result never depends on what a generation does with
/// its population afterwards).
#[derive(Debug, Clone)]
pub struct Evaluator {
    /// Best point ever evaluated in the current solve.
    pub best_x: Vec<f64>,
    /// Its cost (`+inf` until a finite value is seen).
    pub best_cost: f64,
    /// Evaluations spent in the current solve.
    pub evals: u64,
    /// Generations completed in the current solve.
    pub generations: usize,
    /// Set once a limit is hit.
    pub stop: Option<ExitStatus>,
    max_evals: u64,
    max_gens: Option<usize>,
    max_time: Option<Duration>,
    target: f64,
    start: Instant,
}

impl Evaluator {
    /// A bookkeeper for dimension `dim`, `best_x` at the box centre.
    pub fn new(bounds: &Bounds) -> Self {
        Evaluator {
            best_x: bounds
                .lower()
                .iter()
                .zip(bounds.upper())
                .map(|(l, u)| 0.5 * (l + u))
                .collect(),
            best_cost: f64::INFINITY,
            evals: 0,
            generations: 0,
            stop: None,
            max_evals: u64::MAX,
            max_gens: None,
            max_time: None,
            target: f64::NEG_INFINITY,
            start: Instant::now(),
        }
    }

    /// Reset for a new solve (keeps `best_x` as it is until overwritten).
    pub fn begin(&mut self, limits: &Limits) {
        self.best_cost = f64::INFINITY;
        self.evals = 0;
        self.generations = 0;
        self.stop = None;
        self.max_evals = limits.max_evaluations.unwrap_or(u64::MAX);
        self.max_gens = limits.max_generations;
        self.max_time = limits.max_time;
        self.target = limits.target_cost.unwrap_or(f64::NEG_INFINITY);
        self.start = Instant::now();
        if self.max_evals == 0 {
            self.stop = Some(ExitStatus::MaxEvaluations);
        } else if self.max_gens == Some(0) {
            self.stop = Some(ExitStatus::MaxGenerations);
        }
    }

    /// Whether a limit has been hit.
    #[inline]
    pub fn stopped(&self) -> bool {
        self.stop.is_some()
    }

    /// Evaluate `x` unless a limit forbids it. A non-finite value counts as
    /// `+inf`. Returns `None` (without evaluating) once stopped.
    #[inline]
    pub fn eval(&mut self, objective: &mut dyn Objective, x: &[f64]) -> Option<f64> {
        if self.stop.is_some() {
            return None;
        }
        if self.evals >= self.max_evals {
            self.stop = Some(ExitStatus::MaxEvaluations);
            return None;
        }
        let mut c = objective.eval(x);
        if !c.is_finite() {
            c = f64::INFINITY;
        }
        self.evals += 1;
        if c < self.best_cost || self.evals == 1 {
            self.best_cost = c;
            self.best_x.copy_from_slice(x);
            if c <= self.target {
                self.stop = Some(ExitStatus::TargetReached);
            }
        }
        if self.stop.is_none() && self.evals >= self.max_evals {
            self.stop = Some(ExitStatus::MaxEvaluations);
        }
        Some(c)
    }

    /// Close a generation: count it and check the generation and time limits.
    /// Returns `true` while the solve may continue.
    #[inline]
    pub fn end_generation(&mut self) -> bool {
        if self.stop.is_some() {
            return false;
        }
        self.generations += 1;
        if let Some(g) = self.max_gens {
            if self.generations >= g {
                self.stop = Some(ExitStatus::MaxGenerations);
                return false;
            }
        }
        if let Some(t) = self.max_time {
            if self.start.elapsed() >= t {
                self.stop = Some(ExitStatus::MaxTime);
                return false;
            }
        }
        true
    }

    /// Fraction of the budget spent, in [0, 1]: the larger of generations
    /// over the generation limit and evaluations over the evaluation limit.
    /// Schedules (Gaussian-spark count, minimum amplitude, GWO's `a`) follow it.
    #[inline]
    pub fn progress(&self) -> f64 {
        let mut p: f64 = 0.0;
        if let Some(g) = self.max_gens {
            if g > 0 {
                p = p.max(self.generations as f64 / g as f64);
            }
        }
        if self.max_evals != u64::MAX && self.max_evals > 0 {
            p = p.max(self.evals as f64 / self.max_evals as f64);
        }
        p.clamp(0.0, 1.0)
    }

    /// Generations left after the current one, as far as the limits tell:
    /// by the generation limit, and by the evaluation limit divided by the
    /// evaluations one generation spends (`per_generation`).
    #[inline]
    pub fn remaining_generations(&self, per_generation: u64) -> f64 {
        let mut r = f64::INFINITY;
        if let Some(g) = self.max_gens {
            r = r.min(g.saturating_sub(self.generations + 1) as f64);
        }
        if self.max_evals != u64::MAX {
            let left = self.max_evals.saturating_sub(self.evals);
            r = r.min((left / per_generation.max(1)) as f64);
        }
        r
    }

    /// The report of the solve so far.
    pub fn report(&self) -> SolveReport {
        SolveReport {
            best_cost: self.best_cost,
            generations: self.generations,
            evaluations: self.evals,
            elapsed: self.start.elapsed(),
            status: self.stop.unwrap_or(ExitStatus::MaxGenerations),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_matches_known_values() {
        assert!((gamma(1.0) - 1.0).abs() < 1e-12);
        assert!((gamma(5.0) - 24.0).abs() < 1e-10);
        assert!((gamma(0.5) - std::f64::consts::PI.sqrt()).abs() < 1e-12);
        assert!((gamma(2.5) - 1.329_340_388_179_137).abs() < 1e-12);
    }

    #[test]
    fn ziggurat_normal_has_the_normal_moments_and_tails() {
        let z = ziggurat();
        assert!(z.x[255] > 0.0 && z.x[255] < 0.3, "{}", z.x[255]);
        let mut rng = crate::optim::rng_from_seed(123);
        let n = 400_000;
        let (mut m1, mut m2, mut m4, mut t2, mut t3, mut t4) = (0.0, 0.0, 0.0, 0, 0, 0);
        for _ in 0..n {
            let x = normal(&mut rng);
            m1 += x;
            m2 += x * x;
            m4 += x * x * x * x;
            t2 += usize::from(x.abs() > 2.0);
            t3 += usize::from(x.abs() > 3.0);
            t4 += usize::from(x.abs() > ZIG_R);
        }
        let nf = n as f64;
        assert!((m1 / nf).abs() < 0.01, "mean {}", m1 / nf);
        assert!((m2 / nf - 1.0).abs() < 0.01, "variance {}", m2 / nf);
        assert!((m4 / nf - 3.0).abs() < 0.06, "fourth moment {}", m4 / nf);
        // P(|X| > 2) = 0.0455, P(|X| > 3) = 0.0027, P(|X| > 3.654) = 2.58e-4.
        assert!((t2 as f64 / nf - 0.0455).abs() < 0.002, "{t2}");
        assert!((t3 as f64 / nf - 0.0027).abs() < 0.0004, "{t3}");
        assert!((t4 as f64 / nf - 2.58e-4).abs() < 0.0001, "{t4}");
    }

    #[test]
    fn mantegna_sigma_for_chi_1_5() {
        // Γ(2.5) sin(0.75π) / (Γ(1.25) · 1.5 · 2^0.25) = 0.581 368…, ^(2/3)
        assert!((mantegna_sigma(1.5) - 0.696_574_502_557_696_5).abs() < 1e-9);
    }

    #[test]
    fn reflect_is_eq_24_for_small_overshoot_and_always_inside() {
        assert_eq!(reflect(1.5, 0.0, 1.0), 0.5);
        assert_eq!(reflect(-0.25, 0.0, 1.0), 0.25);
        assert_eq!(reflect(0.3, 0.0, 1.0), 0.3);
        for x in [
            -1e9,
            -3.7,
            2.2,
            7.9,
            1e12,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ] {
            let y = reflect(x, -1.0, 2.0);
            assert!((-1.0..=2.0).contains(&y), "{x} -> {y}");
        }
        assert_eq!(reflect(5.0, 1.0, 1.0), 1.0);
    }

    #[test]
    fn modular_mapping_is_fwa_eq_4() {
        assert!((modular(7.0, -5.0, 5.0) - (-5.0 + 7.0 % 10.0)).abs() < 1e-15);
        assert!((modular(-12.0, -5.0, 5.0) - (-5.0 + 2.0)).abs() < 1e-15);
    }

    #[test]
    fn choose_dims_picks_z_distinct_dimensions_uniformly() {
        let d = 7;
        let mut rng = crate::optim::rng_from_seed(9);
        let mut perm: Vec<usize> = (0..d).collect();
        let trials = 20_000;
        for z in 0..=d + 1 {
            let mut hits = vec![0usize; d];
            for _ in 0..trials {
                let r = choose_dims(&mut rng, &mut perm, z);
                assert_eq!(r.len(), z.min(d));
                for &k in &perm[r] {
                    hits[k] += 1;
                }
                let mut sorted = perm.clone();
                sorted.sort_unstable();
                assert_eq!(sorted, (0..d).collect::<Vec<_>>(), "still a permutation");
            }
            // Each dimension is chosen with probability z/d, and never twice
            // in one draw (the hits of a draw sum to z).
            assert_eq!(hits.iter().sum::<usize>(), trials * z.min(d));
            let p = z.min(d) as f64 / d as f64;
            for (k, &h) in hits.iter().enumerate() {
                let f = h as f64 / trials as f64;
                assert!((f - p).abs() < 0.015, "z = {z}, dim {k}: {f} vs {p}");
            }
        }
    }
}
