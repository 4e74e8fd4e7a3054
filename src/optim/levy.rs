//! Mantegna's Lévy step (the paper's Eq. 23) drawn by a ziggurat of its own
//! density: one 32-bit draw per step on the fast path, instead of two normal
//! draws and an inverse cube root.
//!
//! Eq. 23's step is `0.01 · σ · X` with `X = r_a / |r_b|^{1/χ}`, r_a, r_b
//! independent standard normals and χ = 1.5. [`levy_fill`] draws `X` from its
//! exact distribution: the density ([`density`]) is the scale mixture of
//! normals `f(x) = 6 ∫₀^∞ s⁴ φ(s³) φ(x s²) ds` (substituting `|r_b| = s³`),
//! symmetric and decreasing in `|x|`, with a tail `f(x) ~ x^{−5/2}`. The
//! ziggurat (Marsaglia & Tsang 2000) covers it with 256 layers of equal area
//! ([`LAYER_EDGES`], computed by [`layer_edges`]); a draw inside a layer's
//! inner rectangle is accepted at once (≈ 99 % of them). A draw in a wedge is
//! accepted by comparing with the density, read from a per-layer Chebyshev
//! interpolant whose error bound is known, and computed by quadrature in the
//! rare case too close to call. A draw in the tail beyond `r` is made
//! exactly by conditioning the pair: `a = r_a` from the density
//! `∝ φ(a) a^{3/2}` (`a²/2 ~ Gamma(5/4)`), `b = |r_b|` uniform below
//! `(a/r)^{3/2}` and accepted with probability `exp(−b²/2)`, `X = a / b^{2/3}`.
//!
//! The result has the distribution of the textbook generator (the tests
//! compare quantiles) up to the ziggurat's 24-bit positions and the
//! quadrature's ≈ 1e-13 relative error; the draws themselves differ.
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698 — Eq. 23.
//! * Mantegna (1994), Phys. Rev. E 49, 4677 — the Lévy-stable step generator.
//! * Marsaglia, Tsang (2000), "The Ziggurat Method for Generating Random
//!   Variables", J. Stat. Softw. 5(8).

use super::common::{fast_simd, position32, unif};
use super::Rng;
use rand::Rng as _;
use rand_distr::Distribution as _;

/// Number of ziggurat layers (8 bits of each 32-bit draw).
pub const LAYERS: usize = 256;

/// `1/(2π)`.
const INV_2PI: f64 = 0.159_154_943_091_895_35;

/// Gauss–Legendre nodes and weights on [−1, 1], 10 points.
const GL_X: [f64; 10] = [
    -0.973_906_528_517_171_7,
    -0.865_063_366_688_984_5,
    -0.679_409_568_299_024_4,
    -0.433_395_394_129_247_2,
    -0.148_874_338_981_631_22,
    0.148_874_338_981_631_22,
    0.433_395_394_129_247_2,
    0.679_409_568_299_024_4,
    0.865_063_366_688_984_5,
    0.973_906_528_517_171_7,
];
const GL_W: [f64; 10] = [
    0.066_671_344_308_688_14,
    0.149_451_349_150_580_6,
    0.219_086_362_515_982_04,
    0.269_266_719_309_996_35,
    0.295_524_224_714_752_87,
    0.295_524_224_714_752_87,
    0.269_266_719_309_996_35,
    0.219_086_362_515_982_04,
    0.149_451_349_150_580_6,
    0.066_671_344_308_688_14,
];

/// `∫_lo^hi g` by composite 10-point Gauss–Legendre on `panels` panels.
fn integrate(g: impl Fn(f64) -> f64, lo: f64, hi: f64, panels: usize) -> f64 {
    let h = (hi - lo) / panels as f64;
    let mut sum = 0.0;
    for p in 0..panels {
        let mid = lo + (p as f64 + 0.5) * h;
        let mut s = 0.0;
        for (x, w) in GL_X.iter().zip(&GL_W) {
            s += w * g(mid + 0.5 * h * x);
        }
        sum += 0.5 * h * s;
    }
    sum
}

/// The density of `X = r_a / |r_b|^{2/3}` at `x`:
/// `(3/π) ∫₀^∞ s⁴ exp(−(s⁶ + x² s⁴)/2) ds` (relative error ≈ 1e-13).
pub fn density(x: f64) -> f64 {
    let x2 = x * x;
    // Beyond s = 2.6 the factor exp(−s⁶/2) is below 1e-66; beyond 3.2/√|x|
    // exp(−x² s⁴/2) is below 1e-22 of its peak's neighbourhood.
    let hi = if x2 > 1.0 {
        (3.2 / x.abs().sqrt()).min(2.6)
    } else {
        2.6
    };
    let g = |s: f64| {
        let s2 = s * s;
        let s4 = s2 * s2;
        s4 * (-0.5 * (s4 * s2 + x2 * s4)).exp()
    };
    (3.0 / std::f64::consts::PI) * integrate(g, 0.0, hi, 24)
}

/// `P(|N(0, 1)| < c)` for `c ≥ 0`, by quadrature.
fn half_normal_cdf(c: f64) -> f64 {
    if c <= 0.0 {
        return 0.0;
    }
    let top = c.min(12.0);
    let phi = |b: f64| (-0.5 * b * b).exp();
    2.0 * (INV_2PI.sqrt()) * integrate(phi, 0.0, top, 12)
}

/// The one-sided tail `P(X > r)` for `r > 0`:
/// `∫₀^∞ φ(a) P(|r_b| < (a/r)^{3/2}) da`, with `a = t²`.
pub fn tail(r: f64) -> f64 {
    let g = |t: f64| {
        let a = t * t;
        let c = (a / r).powf(1.5);
        2.0 * t * INV_2PI.sqrt() * (-0.5 * a * a).exp() * half_normal_cdf(c)
    };
    integrate(g, 0.0, 3.2, 16)
}

/// The `x` with `density(x) = y` for `density(lo) ≥ y ≥ density(hi)`, `lo < hi`
/// (bisection; the density is decreasing).
fn inverse_density(y: f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if density(mid) > y {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The ziggurat's layer edges for `n` layers: `r` (the start of the tail),
/// the common area `v`, and `x[0..=n]` with `x[0] = v / f(r)` (the base
/// strip's pseudo-width), `x[1] = r > x[2] > … > x[n] = 0`, each layer
/// `x[i] (f(x[i+1]) − f(x[i])) = v`. Found by bisection on `r` so that the
/// top layer closes at `f(0)` (about a second in a release build;
/// [`LAYER_EDGES`] holds the
/// result for [`LAYERS`]).
pub fn layer_edges(n: usize) -> (f64, f64, Vec<f64>) {
    let f0 = density(0.0);
    // Residual of the recursion for a trial r: positive when the layers
    // reach f(0) before the last one (r too small).
    let run = |r: f64| -> (f64, f64, Vec<f64>) {
        let v = r * density(r) + tail(r);
        let mut x = vec![0.0; n + 1];
        x[0] = v / density(r);
        x[1] = r;
        for i in 1..n - 1 {
            let y = density(x[i]) + v / x[i];
            if y >= f0 {
                // Closed too early: the area left for the top is negative.
                return ((n - i) as f64, v, x);
            }
            x[i + 1] = inverse_density(y, 0.0, x[i]);
        }
        let top = x[n - 1] * (f0 - density(x[n - 1]));
        ((v - top) / v, v, x)
    };
    let (mut lo, mut hi) = (1.0_f64, 1e4_f64);
    for _ in 0..100 {
        let mid = (lo * hi).sqrt();
        let (res, _, _) = run(mid);
        // A residual > 0 means the top layer's rectangle is smaller than v:
        // the layers are too thick, so r must grow (smaller v).
        if res > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi / lo - 1.0 < 1e-15 {
            break;
        }
    }
    let r = (lo * hi).sqrt();
    let (_, v, mut x) = run(r);
    x[n] = 0.0;
    (r, v, x)
}

// The tables, generated by `cargo run --release --example
// levy_ziggurat_table > src/optim/levy_table.rs` and checked by the tests
// below: `TAIL_START`, `LAYER_AREA`, `LAYER_EDGES`, `LAYER_DENSITY`,
// `WEDGE_CHEB` and `WEDGE_BOUND`.
include!("levy_table.rs");

/// Degree + 1 of each wedge's Chebyshev interpolant of the density.
pub const CHEB: usize = 6;

/// The Chebyshev interpolant of the density on the wedge `[lo, hi]` of a
/// layer (coefficients of `T_0 … T_{CHEB−1}` in `t = (2x − hi − lo)/(hi − lo)`)
/// and a bound on its absolute error: four times the largest error on a
/// grid of 65 points, plus a few rounding errors of the density at `lo`.
pub fn wedge_interpolant(lo: f64, hi: f64) -> ([f64; CHEB], f64) {
    let (mid, half) = (0.5 * (hi + lo), 0.5 * (hi - lo));
    let nodes: Vec<f64> = (0..CHEB)
        .map(|j| density(mid + half * cheb_node(j)))
        .collect();
    let mut c = [0.0; CHEB];
    for (k, ck) in c.iter_mut().enumerate() {
        let mut s = 0.0;
        for (j, fj) in nodes.iter().enumerate() {
            s += fj * (k as f64 * (j as f64 + 0.5) * std::f64::consts::PI / CHEB as f64).cos();
        }
        *ck = 2.0 * s / CHEB as f64;
    }
    c[0] *= 0.5;
    let mut err: f64 = 0.0;
    for q in 0..=64 {
        let t = -1.0 + 2.0 * q as f64 / 64.0;
        err = err.max((clenshaw(&c, t) - density(mid + half * t)).abs());
    }
    (c, 4.0 * err + 1e-14 * density(lo))
}

/// Chebyshev node j of [`CHEB`] on [−1, 1].
fn cheb_node(j: usize) -> f64 {
    ((j as f64 + 0.5) * std::f64::consts::PI / CHEB as f64).cos()
}

/// `Σ c_k T_k(t)` (Clenshaw's recurrence).
fn clenshaw(c: &[f64; CHEB], t: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in c[1..].iter().rev() {
        let b0 = 2.0 * t * b1 - b2 + ck;
        b2 = b1;
        b1 = b0;
    }
    t * b1 - b2 + c[0]
}

/// Whether `y` lies below the density at `ax` in the wedge of layer `i ≥ 1`:
/// the interpolant decides unless `y` is within its error bound, then the
/// quadrature does.
fn below_density(i: usize, ax: f64, y: f64) -> bool {
    let (lo, hi) = (LAYER_EDGES[i + 1], LAYER_EDGES[i]);
    let t = (2.0 * ax - (hi + lo)) / (hi - lo);
    let p = clenshaw(&WEDGE_CHEB[i], t.clamp(-1.0, 1.0));
    let bound = WEDGE_BOUND[i];
    if y < p - bound {
        true
    } else if y > p + bound {
        false
    } else {
        y < density(ax)
    }
}

/// A draw of `X` beyond the tail start `r`, made exactly (module docs).
fn tail_draw(rng: &mut Rng) -> f64 {
    // The law of r_a²/2 in the tail (shape 5/4).
    let gamma = rand_distr::Gamma::<f64>::new(1.25, 1.0).expect("a valid shape");
    loop {
        let a = (2.0 * gamma.sample(rng)).sqrt();
        let t = (a / TAIL_START).powf(1.5);
        let u = unif(rng);
        if u == 0.0 {
            continue;
        }
        let b = t * u;
        if unif(rng) < (-0.5 * b * b).exp() {
            return a * (b * b).powf(-1.0 / 3.0);
        }
    }
}

/// A draw of `X` from the 32-bit word `w` (its low 8 bits the layer, its
/// high 24 the position), completed from further words if `w` is rejected.
#[cold]
#[inline(never)]
fn draw_slow(rng: &mut Rng, w: u32) -> f64 {
    let (x_, f_) = (&LAYER_EDGES, &LAYER_DENSITY);
    let (mut i, mut u) = ((w & 0xff) as usize, position32(w));
    loop {
        let x = u * x_[i];
        let ax = x.abs();
        if ax < x_[i + 1] {
            return x;
        }
        if i == 0 {
            let t = tail_draw(rng);
            return if u < 0.0 { -t } else { t };
        }
        let y = f_[i] + unif(rng) * (f_[i + 1] - f_[i]);
        if below_density(i, ax, y) {
            return x;
        }
        let w = rng.next_u64() as u32;
        i = (w & 0xff) as usize;
        u = position32(w);
    }
}

/// The two draws of a word one of whose halves the fast path rejected.
#[cold]
#[inline(never)]
fn draw_pair_slow(rng: &mut Rng, bits: u64) -> (f64, f64) {
    let a = draw_slow(rng, bits as u32);
    let b = draw_slow(rng, (bits >> 32) as u32);
    (a, b)
}

/// Fill `steps` with Lévy steps of Eq. 23, `0.01 · σ · X` (`sigma` =
/// [`super::common::mantegna_sigma`]`(1.5)`), two per 64-bit draw on the
/// fast path. On x86-64 processors with AVX2 and BMI2 a copy compiled for
/// them runs (the same bits).
#[inline]
pub fn levy_fill(rng: &mut Rng, sigma: f64, steps: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if fast_simd() {
        #[allow(unsafe_code)]
        // SAFETY: the processor supports AVX2 and BMI2 (`fast_simd`).
        unsafe {
            levy_fill_avx2(rng, sigma, steps)
        };
        return;
    }
    levy_fill_inline(rng, sigma, steps);
}

#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)]
#[target_feature(enable = "avx2,bmi2")]
unsafe fn levy_fill_avx2(rng: &mut Rng, sigma: f64, steps: &mut [f64]) {
    levy_fill_inline(rng, sigma, steps);
}

/// [`levy_fill`] without the dispatch, always inlined.
#[inline(always)]
pub(crate) fn levy_fill_inline(rng: &mut Rng, sigma: f64, steps: &mut [f64]) {
    let x = &LAYER_EDGES;
    let c = 0.01 * sigma;
    let n = steps.len();
    let mut k = 0;
    while k < n {
        let mut rejected = None;
        while k + 1 < n {
            let bits = rng.next_u64();
            let (a, b) = (bits as u32, (bits >> 32) as u32);
            let (ia, ib) = ((a & 0xff) as usize, (b & 0xff) as usize);
            let xa = position32(a) * x[ia];
            let xb = position32(b) * x[ib];
            if xa.abs() >= x[ia + 1] || xb.abs() >= x[ib + 1] {
                rejected = Some(bits);
                break;
            }
            steps[k] = c * xa;
            steps[k + 1] = c * xb;
            k += 2;
        }
        if let Some(bits) = rejected {
            let (xa, xb) = draw_pair_slow(rng, bits);
            steps[k] = c * xa;
            steps[k + 1] = c * xb;
            k += 2;
        } else if k < n {
            let w = rng.next_u64() as u32;
            steps[k] = c * draw_slow(rng, w);
            k += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optim::common::{mantegna_sigma, normal, LEVY_CHI};

    /// `n` steps of the textbook generator of Eq. 23: two 52-bit normals
    /// and `powf`.
    fn textbook_steps(rng: &mut Rng, sigma: f64, n: usize) -> Vec<f64> {
        (0..n)
            .map(|_| {
                let (ra, rb) = (normal(rng), normal(rng));
                0.01 * ra * sigma / rb.abs().powf(1.0 / LEVY_CHI)
            })
            .collect()
    }

    /// Replace every value by its magnitude and sort them ascending.
    fn sort_magnitudes(v: &mut [f64]) {
        for s in v.iter_mut() {
            *s = s.abs();
        }
        v.sort_unstable_by(f64::total_cmp);
    }

    /// The quantile `q` of the sorted sample `v`.
    fn quantile(v: &[f64], q: f64) -> f64 {
        v[((v.len() - 1) as f64 * q).round() as usize]
    }

    #[test]
    fn the_density_integrates_to_one_and_matches_its_tail() {
        // 2 ∫₀^∞ f = 1, by the substitution x = y / (1 − y) on [0, 1).
        let g = |y: f64| {
            let x = y / (1.0 - y);
            density(x) / ((1.0 - y) * (1.0 - y))
        };
        let total = 2.0 * integrate(g, 0.0, 1.0 - 1e-9, 400);
        assert!((total - 1.0).abs() < 1e-5, "{total}");
        // The tail against the density's integral beyond r.
        for r in [1.0, 5.0, 20.0] {
            let beyond = integrate(
                |y: f64| {
                    let x = r + y / (1.0 - y);
                    density(x) / ((1.0 - y) * (1.0 - y))
                },
                0.0,
                1.0 - 1e-9,
                400,
            );
            assert!(
                (beyond / tail(r) - 1.0).abs() < 1e-4,
                "r {r}: {beyond} vs {}",
                tail(r)
            );
        }
    }

    #[test]
    fn the_layers_have_equal_areas() {
        let r = TAIL_START;
        let v = LAYER_AREA;
        assert!((r * density(r) + tail(r) - v).abs() < 1e-12 * v);
        assert!((LAYER_EDGES[0] * density(r) - v).abs() < 1e-12 * v);
        for i in 1..LAYERS {
            let area = LAYER_EDGES[i] * (density(LAYER_EDGES[i + 1]) - density(LAYER_EDGES[i]));
            let area = if i == LAYERS - 1 {
                LAYER_EDGES[i] * (density(0.0) - density(LAYER_EDGES[i]))
            } else {
                area
            };
            assert!((area - v).abs() < 1e-9 * v, "layer {i}: {area} vs {v}");
        }
        assert_eq!(LAYER_EDGES[LAYERS], 0.0);
    }

    #[test]
    fn the_tables_hold_the_densities_and_interpolants() {
        for (i, (&x, &f)) in LAYER_EDGES.iter().zip(&LAYER_DENSITY).enumerate().skip(1) {
            assert!((f - density(x)).abs() <= 1e-13 * f, "edge {i}");
        }
        assert_eq!(LAYER_DENSITY[0], 0.0);
        for i in 1..LAYERS {
            let (lo, hi) = (LAYER_EDGES[i + 1], LAYER_EDGES[i]);
            let bound = WEDGE_BOUND[i];
            // Small against the layer's height, so the quadrature is rare
            // (at most 0.2 % of the wedge tests of the widest layer).
            let gap = LAYER_DENSITY[i + 1] - LAYER_DENSITY[i];
            assert!(bound < 1e-3 * gap, "layer {i}: bound {bound}");
            // Off the 65 points the bound was taken on.
            for q in 0..=37 {
                let x = lo + (hi - lo) * q as f64 / 37.0;
                let t = (2.0 * x - (hi + lo)) / (hi - lo);
                let err = (clenshaw(&WEDGE_CHEB[i], t) - density(x)).abs();
                assert!(err <= bound, "layer {i}, x {x}: {err} > {bound}");
            }
        }
    }

    #[test]
    fn steps_have_mantegnas_distribution() {
        // Against the textbook generator: two 52-bit normals and `powf`.
        let sigma = mantegna_sigma(LEVY_CHI);
        let n = 400_000;
        let mut rng = crate::optim::rng_from_seed(91);
        let mut fast = vec![0.0; n];
        levy_fill(&mut rng, sigma, &mut fast);
        let mut slow = textbook_steps(&mut rng, sigma, n);
        assert!(fast.iter().all(|s| s.is_finite()));
        let negative = fast.iter().filter(|s| **s < 0.0).count() as f64 / n as f64;
        assert!((negative - 0.5).abs() < 0.004, "{negative}");
        sort_magnitudes(&mut fast);
        sort_magnitudes(&mut slow);
        for q in [0.05, 0.25, 0.5, 0.75, 0.9, 0.99] {
            let (f, s) = (quantile(&fast, q), quantile(&slow, q));
            assert!((f / s - 1.0).abs() < 0.015, "q {q}: {f} vs {s}");
        }
        // The far tail, through the tail start r ≈ 57 and beyond, against the
        // exact P(|X| > t) = 2 tail(t): within 5 binomial standard deviations.
        let c = 0.01 * sigma;
        for t in [5.0, 20.0, 50.0, TAIL_START, 100.0, 200.0, 400.0] {
            let p = 2.0 * tail(t);
            let seen = fast.iter().filter(|s| **s > c * t).count() as f64 / n as f64;
            let sd = (p * (1.0 - p) / n as f64).sqrt();
            assert!((seen - p).abs() < 5.0 * sd, "t {t}: {seen} vs {p}");
        }
    }

    #[test]
    fn tail_draws_lie_beyond_r_with_the_tail_law() {
        // P(X > 2r | X > r) = tail(2r) / tail(r) (≈ 2^−3/2 for a x^−5/2 density).
        let mut rng = crate::optim::rng_from_seed(5);
        let n = 40_000;
        let draws: Vec<f64> = (0..n).map(|_| tail_draw(&mut rng)).collect();
        assert!(draws.iter().all(|&t| t > TAIL_START && t.is_finite()));
        let beyond = draws.iter().filter(|&&t| t > 2.0 * TAIL_START).count() as f64 / n as f64;
        let expect = tail(2.0 * TAIL_START) / tail(TAIL_START);
        assert!((beyond - expect).abs() < 0.01, "{beyond} vs {expect}");
    }

    #[test]
    fn dispatched_and_portable_fills_agree_bit_for_bit() {
        let sigma = mantegna_sigma(LEVY_CHI);
        let (mut a, mut b) = (
            crate::optim::rng_from_seed(12),
            crate::optim::rng_from_seed(12),
        );
        for len in [1, 2, 3, 15, 30, 1001] {
            let (mut s1, mut s2) = (vec![0.0; len], vec![0.0; len]);
            levy_fill(&mut a, sigma, &mut s1);
            levy_fill_inline(&mut b, sigma, &mut s2);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&s1), bits(&s2), "length {len}");
        }
        assert_eq!(a.next_u64(), b.next_u64());
    }
}
