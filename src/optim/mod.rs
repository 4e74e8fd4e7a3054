//! Box-bounded derivative-free optimizers behind one interface: MLoTFWA (the
//! paper's Section 3.4, Eqs. 19–29) and the baselines it is compared with
//! (FWA, LoTFWA, PSO, GWO).
//!
//! Every algorithm follows the same contract (after OpEn's PANOC cache and
//! argmin's termination handling):
//!
//! * construct once with its [`Bounds`] — all workspace is allocated there;
//! * [`Optimizer::solve`] runs without allocating, with an injected seeded
//!   [`Rng`], an optional warm start (a candidate copied into the initial
//!   population), and [`Limits`] by generations, evaluations, wall time and
//!   target cost;
//! * the result is a [`SolveReport`] with a typed [`ExitStatus`]; the best
//!   point is read with [`Optimizer::best_x`].
//!
//! Non-finite objective values are treated as the worst possible cost
//! (`+inf`): such a candidate is never selected over a finite one, and a solve
//! always terminates by its limits.
//!
//! [`build`] turns an [`Algorithm`] and its parameters — any [`Settings`],
//! which the scenario's `[optimizer]` section implements — into a boxed
//! optimizer; this module imports nothing of the configuration (only
//! [`crate::rng`] and the crate's error type).
//! `docs/optimizers.md` documents every algorithm, the choices made where the
//! sources are unclear, and the measured benchmark figures.
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698 — MLoTFWA.
//! * Tan, Zhu (2010), ICSI 2010, LNCS 6145 — FWA.
//! * Li, Tan (2018), IEEE Trans. Evol. Comput. 22(5) — LoTFWA.
//! * Kennedy, Eberhart (1995); Shi, Eberhart (1998) — PSO with inertia weight.
//! * Mirjalili, Mirjalili, Lewis (2014), Adv. Eng. Softw. 69 — GWO.

use std::fmt;
use std::str::FromStr;
use std::time::Duration;

pub mod benchmarks;
pub mod common;
pub mod fwa;
pub mod gwo;
pub mod levy;
pub mod lotfwa;
pub mod mlotfwa;
pub mod pso;

pub use fwa::{Fwa, FwaParams};
pub use gwo::{Gwo, GwoParams};
pub use lotfwa::{Lotfwa, LotfwaParams};
pub use mlotfwa::{Explosion, Mlotfwa, MlotfwaParams, Selection};
pub use pso::{Pso, PsoParams};

/// The optimization algorithms behind [`Optimizer`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Algorithm {
    /// MLoTFWA (the paper's Section 3.4), [`Mlotfwa`].
    Mlotfwa,
    /// The original fireworks algorithm (Tan & Zhu 2010), [`Fwa`].
    Fwa,
    /// The loser-out tournament fireworks algorithm (Li & Tan 2018), [`Lotfwa`].
    Lotfwa,
    /// Particle swarm optimization with inertia weight, [`Pso`].
    Pso,
    /// The grey wolf optimizer with a balance factor, [`Gwo`].
    Gwo,
}

impl Algorithm {
    /// Every algorithm, in the order of the benchmark tables.
    pub const ALL: [Algorithm; 5] = [
        Algorithm::Mlotfwa,
        Algorithm::Fwa,
        Algorithm::Lotfwa,
        Algorithm::Pso,
        Algorithm::Gwo,
    ];

    /// The short name (`mlotfwa`, `fwa`, `lotfwa`, `pso`, `gwo`).
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Mlotfwa => "mlotfwa",
            Algorithm::Fwa => "fwa",
            Algorithm::Lotfwa => "lotfwa",
            Algorithm::Pso => "pso",
            Algorithm::Gwo => "gwo",
        }
    }

    /// Whether the algorithm is of the fireworks family (its `population` is
    /// the number of fireworks, and `sparks` applies).
    pub fn is_fireworks(self) -> bool {
        matches!(
            self,
            Algorithm::Mlotfwa | Algorithm::Fwa | Algorithm::Lotfwa
        )
    }
}

impl fmt::Display for Algorithm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Algorithm {
    type Err = crate::Error;

    fn from_str(s: &str) -> crate::Result<Self> {
        Algorithm::ALL
            .into_iter()
            .find(|a| a.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| {
                crate::Error::input(
                    "algorithm",
                    format!("unknown `{s}` (expected mlotfwa, fwa, lotfwa, pso or gwo)"),
                )
            })
    }
}

/// The parameters [`build`] reads: a validation and one parameter set per
/// algorithm. The scenario file's `[optimizer]` section implements it (with
/// the paper's Section 4.1 values as defaults, see `docs/optimizers.md`).
pub trait Settings {
    /// Check every parameter before an optimizer is built.
    ///
    /// # Errors
    /// [`crate::Error::Config`] naming the first invalid parameter.
    fn validate(&self) -> crate::Result<()>;
    /// The parameters of [`Mlotfwa`].
    fn mlotfwa_params(&self) -> MlotfwaParams;
    /// The parameters of [`Fwa`].
    fn fwa_params(&self) -> FwaParams;
    /// The parameters of [`Lotfwa`].
    fn lotfwa_params(&self) -> LotfwaParams;
    /// The parameters of [`Pso`].
    fn pso_params(&self) -> PsoParams;
    /// The parameters of [`Gwo`].
    fn gwo_params(&self) -> GwoParams;
}

/// Build `algorithm` for `bounds` with the parameters of `settings` (an
/// algorithm chosen in `settings` is ignored here; pass it as `algorithm` to
/// follow it). All workspace is allocated here; [`Optimizer::solve`] then
/// allocates nothing.
///
/// # Errors
/// [`crate::Error::Config`] when `settings` does not validate.
pub fn build<S: Settings + ?Sized>(
    algorithm: Algorithm,
    bounds: Bounds,
    settings: &S,
) -> crate::Result<Box<dyn Optimizer>> {
    settings.validate()?;
    Ok(match algorithm {
        Algorithm::Mlotfwa => Box::new(Mlotfwa::new(bounds, settings.mlotfwa_params())?),
        Algorithm::Fwa => Box::new(Fwa::new(bounds, settings.fwa_params())?),
        Algorithm::Lotfwa => Box::new(Lotfwa::new(bounds, settings.lotfwa_params())?),
        Algorithm::Pso => Box::new(Pso::new(bounds, settings.pso_params())?),
        Algorithm::Gwo => Box::new(Gwo::new(bounds, settings.gwo_params())?),
    })
}

/// The generator every optimizer draws from, and its seeding (defined in
/// [`crate::rng`]; re-exported here for the optimizers' callers).
pub use crate::rng::{rng_from_seed, Rng};

/// A cost function over R^d to be minimized.
///
/// Implemented for every `FnMut(&[f64]) -> f64` closure.
pub trait Objective {
    /// The cost at `x` (`x.len()` equals the bounds' dimension). A non-finite
    /// value is treated as `+inf`.
    fn eval(&mut self, x: &[f64]) -> f64;
}

impl<F: FnMut(&[f64]) -> f64> Objective for F {
    fn eval(&mut self, x: &[f64]) -> f64 {
        self(x)
    }
}

/// An axis-aligned box `lower[i] <= x[i] <= upper[i]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Bounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl Bounds {
    /// A box from its corners.
    ///
    /// # Errors
    /// [`crate::Error::InvalidInput`] when the lengths differ, the dimension is
    /// zero, a bound is not finite, or `lower[i] > upper[i]`.
    pub fn new(lower: Vec<f64>, upper: Vec<f64>) -> crate::Result<Self> {
        if lower.len() != upper.len() {
            return Err(crate::Error::input(
                "bounds",
                format!(
                    "lower has {} entries, upper has {}",
                    lower.len(),
                    upper.len()
                ),
            ));
        }
        if lower.is_empty() {
            return Err(crate::Error::input("bounds", "dimension is zero"));
        }
        for (i, (l, u)) in lower.iter().zip(&upper).enumerate() {
            if !l.is_finite() || !u.is_finite() {
                return Err(crate::Error::input(
                    format!("bounds[{i}]"),
                    "bounds must be finite",
                ));
            }
            if l > u {
                return Err(crate::Error::input(
                    format!("bounds[{i}]"),
                    format!("lower {l} > upper {u}"),
                ));
            }
        }
        Ok(Bounds { lower, upper })
    }

    /// The cube `[lo, hi]^dim`.
    ///
    /// # Errors
    /// As [`Bounds::new`].
    pub fn cube(dim: usize, lo: f64, hi: f64) -> crate::Result<Self> {
        Bounds::new(vec![lo; dim], vec![hi; dim])
    }

    /// The dimension d.
    pub fn dim(&self) -> usize {
        self.lower.len()
    }

    /// Lower corner.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }

    /// Upper corner.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }

    /// Whether `x` lies in the box (inclusive).
    pub fn contains(&self, x: &[f64]) -> bool {
        x.len() == self.dim()
            && x.iter()
                .zip(self.lower.iter().zip(&self.upper))
                .all(|(v, (l, u))| *v >= *l && *v <= *u)
    }
}

/// When a solve stops. Every limit left `None` is not checked; at least one of
/// `max_generations` and `max_evaluations` must be set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Stop after this many generations (iterations).
    pub max_generations: Option<usize>,
    /// Stop once this many objective evaluations have been spent (checked
    /// between evaluations, never exceeded).
    pub max_evaluations: Option<u64>,
    /// Stop once this much wall time has elapsed (checked once per generation).
    pub max_time: Option<Duration>,
    /// Stop as soon as the best cost is at or below this value.
    pub target_cost: Option<f64>,
}

impl Limits {
    /// Only a generation limit.
    pub fn generations(n: usize) -> Self {
        Limits {
            max_generations: Some(n),
            max_evaluations: None,
            max_time: None,
            target_cost: None,
        }
    }

    /// Only an evaluation limit.
    pub fn evaluations(n: u64) -> Self {
        Limits {
            max_generations: None,
            max_evaluations: Some(n),
            max_time: None,
            target_cost: None,
        }
    }
}

/// Why a solve stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ExitStatus {
    /// The generation limit was reached.
    MaxGenerations,
    /// The evaluation budget was spent.
    MaxEvaluations,
    /// The wall-time limit was reached.
    MaxTime,
    /// The best cost reached the target.
    TargetReached,
}

/// What a solve did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveReport {
    /// Best cost found (`+inf` when no finite value was ever seen).
    pub best_cost: f64,
    /// Generations completed.
    pub generations: usize,
    /// Objective evaluations spent.
    pub evaluations: u64,
    /// Wall time of the solve.
    pub elapsed: Duration,
    /// Why it stopped.
    pub status: ExitStatus,
}

/// One optimization algorithm with its preallocated workspace.
pub trait Optimizer: Send {
    /// The algorithm's short name (`mlotfwa`, `fwa`, `lotfwa`, `pso`, `gwo`).
    fn name(&self) -> &'static str;

    /// The box this optimizer was built for.
    fn bounds(&self) -> &Bounds;

    /// Minimize `objective` inside the bounds.
    ///
    /// `warm_start`, when given, is copied (clamped into the box) into the
    /// initial population; the rest is drawn uniformly from `rng`.
    ///
    /// # Errors
    /// [`crate::Error::InvalidInput`] when `warm_start` has the wrong length or
    /// holds a non-finite value, or when `limits` sets neither a generation nor
    /// an evaluation limit.
    fn solve(
        &mut self,
        objective: &mut dyn Objective,
        limits: &Limits,
        rng: &mut Rng,
        warm_start: Option<&[f64]>,
    ) -> crate::Result<SolveReport>;

    /// The best point of the last solve (the box's centre before any solve).
    fn best_x(&self) -> &[f64];
}
