//! `AuvfOptimizer`: MLoTFWA (or any baseline) minimizing a C callback
//! objective over a box — the optimizer of the paper's Section 3.4 usable on
//! any C cost function.

use super::ptr;
use super::{guard, AuvfStatus, FfiError};
use crate::config::optimizer::OptimizerConfig;
use crate::optim::{self, Algorithm, Bounds, Limits, Optimizer, Rng};
use std::ffi::c_void;
use std::time::Duration;

/// The algorithms (numbers are part of the ABI).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AuvfAlgorithm {
    /// MLoTFWA, the paper's algorithm.
    Mlotfwa = 0,
    /// The original fireworks algorithm (Tan & Zhu 2010).
    Fwa = 1,
    /// Loser-out tournament FWA (Li & Tan 2018).
    Lotfwa = 2,
    /// Particle swarm optimization (w = 0.707, c1 = c2 = 2).
    Pso = 3,
    /// The improved grey wolf optimizer.
    Gwo = 4,
}

impl From<AuvfAlgorithm> for Algorithm {
    fn from(a: AuvfAlgorithm) -> Self {
        match a {
            AuvfAlgorithm::Mlotfwa => Algorithm::Mlotfwa,
            AuvfAlgorithm::Fwa => Algorithm::Fwa,
            AuvfAlgorithm::Lotfwa => Algorithm::Lotfwa,
            AuvfAlgorithm::Pso => Algorithm::Pso,
            AuvfAlgorithm::Gwo => Algorithm::Gwo,
        }
    }
}

/// Settings of an optimizer. Get the defaults (the paper's) from
/// [`auvf_optimizer_config_default`] and change what you need.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct AuvfOptimizerConfig {
    /// The algorithm.
    pub algorithm: AuvfAlgorithm,
    /// Fireworks (fireworks family) or individuals (PSO, GWO); 0 = the
    /// algorithm's default (5 fireworks, 50 individuals).
    pub population: usize,
    /// Explosion sparks per generation (fireworks family), paper: 50.
    pub sparks: usize,
    /// Generations per solve (must be at least 1), paper: 100 on benchmarks,
    /// 50 per control period.
    pub max_generations: usize,
    /// Evaluation budget per solve; 0 = none.
    pub max_evaluations: u64,
    /// Wall-time limit per solve in seconds; 0 = none.
    pub max_time_s: f64,
    /// Stop when the best cost is at or below `target_cost` (when `use_target`).
    pub use_target: bool,
    /// The target cost.
    pub target_cost: f64,
    /// Seed of the optimizer's random stream (same seed, same results).
    pub seed: u64,
}

/// The result of one solve.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct AuvfSolveReport {
    /// Best cost found (+inf when no finite cost was seen).
    pub best_cost: f64,
    /// Generations completed.
    pub generations: u64,
    /// Objective evaluations spent.
    pub evaluations: u64,
    /// Wall time of the solve, seconds.
    pub elapsed_s: f64,
    /// Why it stopped: 0 generation limit, 1 evaluation limit, 2 time limit,
    /// 3 target reached.
    pub exit_status: u32,
}

/// A C objective: the cost at `x` (`dim` values). Non-finite results count
/// as the worst possible cost. `user_data` is passed through unchanged.
pub type AuvfObjectiveFn =
    Option<unsafe extern "C" fn(x: *const f64, dim: usize, user_data: *mut c_void) -> f64>;

/// An optimizer with its workspace, limits and random stream (opaque).
pub struct AuvfOptimizer {
    inner: Box<dyn Optimizer>,
    limits: Limits,
    rng: Rng,
}

/// The paper's settings: MLoTFWA, 5 fireworks, 50 sparks, 100 generations,
/// no other limit, seed 1.
#[no_mangle]
pub extern "C" fn auvf_optimizer_config_default() -> AuvfOptimizerConfig {
    AuvfOptimizerConfig {
        algorithm: AuvfAlgorithm::Mlotfwa,
        population: 0,
        sparks: OptimizerConfig::default().sparks,
        max_generations: 100,
        max_evaluations: 0,
        max_time_s: 0.0,
        use_target: false,
        target_cost: 0.0,
        seed: 1,
    }
}

fn settings(c: &AuvfOptimizerConfig) -> Result<(Algorithm, OptimizerConfig, Limits), FfiError> {
    let algorithm = Algorithm::from(c.algorithm);
    if c.max_generations == 0 {
        return Err(FfiError::invalid(
            "config.max_generations",
            "must be at least 1",
        ));
    }
    if c.sparks == 0 {
        return Err(FfiError::invalid("config.sparks", "must be at least 1"));
    }
    if !(c.max_time_s.is_finite() && c.max_time_s >= 0.0) {
        return Err(FfiError::invalid(
            "config.max_time_s",
            format!("must be finite and >= 0, got {}", c.max_time_s),
        ));
    }
    if c.use_target && !c.target_cost.is_finite() {
        return Err(FfiError::invalid("config.target_cost", "must be finite"));
    }
    let cfg = OptimizerConfig {
        algorithm,
        population: (c.population > 0).then_some(c.population),
        sparks: c.sparks,
        generations: c.max_generations,
        ..OptimizerConfig::default()
    };
    cfg.validate()?;
    let limits = Limits {
        max_generations: Some(c.max_generations),
        max_evaluations: (c.max_evaluations > 0).then_some(c.max_evaluations),
        // beyond `Duration`'s range (~5.8e11 years) it is no limit at all
        max_time: (c.max_time_s > 0.0)
            .then(|| Duration::try_from_secs_f64(c.max_time_s).unwrap_or(Duration::MAX)),
        target_cost: c.use_target.then_some(c.target_cost),
    };
    Ok((algorithm, cfg, limits))
}

/// Create an optimizer over the box `lower[i] <= x[i] <= upper[i]`,
/// `i < dim`. On success `*out` receives a new handle.
///
/// Errors: `NULL_PARAMETER` (config, lower, upper, out), `INVALID_PARAMETER`
/// (dim 0, non-finite bounds, lower > upper, invalid settings).
///
/// Ownership: the bounds are copied; the caller owns the new handle and
/// releases it with [`auvf_optimizer_free`].
///
/// # Safety
/// `config` must point to a valid config, `lower` and `upper` to `dim`
/// doubles each, `out` to writable storage for a pointer.
#[no_mangle]
pub unsafe extern "C" fn auvf_optimizer_new(
    config: *const AuvfOptimizerConfig,
    lower: *const f64,
    upper: *const f64,
    dim: usize,
    out: *mut *mut AuvfOptimizer,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract (`out` writable, `config` valid, `lower`
        // and `upper` `dim` doubles each).
        unsafe {
            ptr::construct(out, || {
                let config = ptr::as_ref(config, "config")?;
                if dim == 0 {
                    return Err(FfiError::invalid("dim", "must be at least 1"));
                }
                let lo = ptr::finite_slice(lower, dim, "lower")?;
                let hi = ptr::finite_slice(upper, dim, "upper")?;
                let (algorithm, cfg, limits) = settings(config)?;
                let bounds = Bounds::new(lo.to_vec(), hi.to_vec())?;
                Ok(AuvfOptimizer {
                    inner: optim::build(algorithm, bounds, &cfg)?,
                    limits,
                    rng: optim::rng_from_seed(config.seed),
                })
            })
        }
    })
}

/// Minimize `objective` (called with `user_data`) inside the box.
/// `warm_start` may be NULL, or point to `dim` doubles copied into the
/// initial population. `report` may be NULL. Successive solves continue the
/// handle's random stream.
///
/// Errors: `NULL_PARAMETER` (optimizer, objective), `INVALID_PARAMETER`
/// (non-finite warm start).
///
/// Ownership: nothing is retained after the call returns.
///
/// # Safety
/// `optimizer` must be a live handle; `warm_start` NULL or `dim` doubles;
/// `report` NULL or writable; `objective` must be safe to call with `dim`
/// doubles and `user_data`.
#[no_mangle]
pub unsafe extern "C" fn auvf_optimizer_solve(
    optimizer: *mut AuvfOptimizer,
    objective: AuvfObjectiveFn,
    user_data: *mut c_void,
    warm_start: *const f64,
    report: *mut AuvfSolveReport,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let opt = unsafe { ptr::as_mut(optimizer, "optimizer") }?;
        let f = objective.ok_or_else(|| FfiError::null("objective"))?;
        let dim = opt.inner.bounds().dim();
        let warm = if warm_start.is_null() {
            None
        } else {
            // SAFETY: per the contract, `dim` doubles.
            Some(unsafe { ptr::finite_slice(warm_start, dim, "warm_start") }?)
        };
        let mut cost = |x: &[f64]| {
            // SAFETY: `x` holds `dim` doubles; the callee's contract is the caller's.
            unsafe { f(x.as_ptr(), x.len(), user_data) }
        };
        let limits = opt.limits;
        let r = opt.inner.solve(&mut cost, &limits, &mut opt.rng, warm)?;
        if !report.is_null() {
            let out = AuvfSolveReport {
                best_cost: r.best_cost,
                generations: r.generations as u64,
                evaluations: r.evaluations,
                elapsed_s: r.elapsed.as_secs_f64(),
                exit_status: match r.status {
                    optim::ExitStatus::MaxGenerations => 0,
                    optim::ExitStatus::MaxEvaluations => 1,
                    optim::ExitStatus::MaxTime => 2,
                    optim::ExitStatus::TargetReached => 3,
                },
            };
            // SAFETY: non-NULL and writable per the contract.
            unsafe { ptr::write(report, out, "report") }?;
        }
        Ok(())
    })
}

/// Copy the best point of the last solve into `x` (`len` must equal the
/// optimizer's dimension).
///
/// Errors: `NULL_PARAMETER`, `INVALID_PARAMETER` (wrong `len`).
///
/// # Safety
/// `optimizer` must be a live handle and `x` point to `len` writable doubles.
#[no_mangle]
pub unsafe extern "C" fn auvf_optimizer_best(
    optimizer: *const AuvfOptimizer,
    x: *mut f64,
    len: usize,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let opt = unsafe { ptr::as_ref(optimizer, "optimizer") }?;
        let best = opt.inner.best_x();
        if len != best.len() {
            return Err(FfiError::invalid(
                "len",
                format!("the optimizer's dimension is {}, got {len}", best.len()),
            ));
        }
        // SAFETY: per the contract, `len` writable doubles.
        let out = unsafe { ptr::slice_mut(x, len, "x") }?;
        out.copy_from_slice(best);
        Ok(())
    })
}

/// Write the optimizer's dimension to `*dim`.
///
/// # Safety
/// `optimizer` must be a live handle, `dim` writable.
#[no_mangle]
pub unsafe extern "C" fn auvf_optimizer_dim(
    optimizer: *const AuvfOptimizer,
    dim: *mut usize,
) -> AuvfStatus {
    guard(|| {
        // SAFETY: per the contract.
        let opt = unsafe { ptr::as_ref(optimizer, "optimizer") }?;
        // SAFETY: per the contract.
        unsafe { ptr::write(dim, opt.inner.bounds().dim(), "dim") }
    })
}

/// Release an optimizer; NULL is a no-op.
///
/// # Safety
/// `optimizer` must be NULL or a handle from [`auvf_optimizer_new`] not yet freed.
#[no_mangle]
pub unsafe extern "C" fn auvf_optimizer_free(optimizer: *mut AuvfOptimizer) {
    let _ = guard(|| {
        // SAFETY: per the contract.
        unsafe { ptr::free_handle(optimizer) };
        Ok(())
    });
}
