//! The closed loop's one home: a control period and a whole run of the
//! distributed MPC of Section 3 of the paper against a world, the same for
//! every front end.
//!
//! * [`period`] — one period in its two halves: the controller's
//!   ([`Controller`]: observe, share, broadcast with the scenario's losses,
//!   solve, record the tracking metrics of Section 5.3 and every solve's Tc)
//!   and the plant's ([`substeps`], [`SafetyProbe`], [`GoalHold`]);
//! * [`run`](mod@run) — both halves in one process, period by period ([`Run`],
//!   [`simulate`]);
//! * [`world`] — what a run flies in ([`World`]: the plant [`OceanWorld`] or
//!   the ideal [`IdealWorld`], chosen by [`WorldKind`]);
//! * [`Overrides`] — the settings a user changes without editing the
//!   scenario (seed, optimizer, window, threads, duration, current), shared
//!   by the command-line flags, the FMU parameters and the C configuration.
//!
//! `auv-formation simulate`, `experiment` and `campaign` call [`simulate`];
//! the controller FMU runs [`Controller`], the plant FMU the plant half, and
//! the C ABI's metrics functions record through [`period`]'s functions.
//!
//! ```
//! use auv_formation::config::Scenario;
//! use auv_formation::sim::{simulate, Overrides, Window, WorldKind};
//! let mut s = Scenario::default();
//! Overrides {
//!     window: Some(Window::Fixed(2)),
//!     duration: Some(3.0),
//!     ..Overrides::default()
//! }
//! .apply(&mut s)
//! .unwrap();
//! let out = simulate(&s, WorldKind::Plant, false, &mut |_, _| {}).unwrap();
//! assert_eq!(out.summary.steps, 7); // t = 0, 0.5, …, 3
//! assert_eq!(out.summary.mean_window, 2.0);
//! ```
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698, Sections 3.5 and 5.

pub mod period;
pub mod run;
pub mod world;

pub use period::{
    at_goal, build_formation, record_period, record_solves, substeps, Controller, GoalHold,
    PeriodScratch, SafetyProbe, GOAL_HOLD, MAX_SUBSTEPS, STEP_REL_TOL,
};
pub use run::{
    run, run_controller, simulate, PeriodRecord, Progress, Run, RunOptions, RunOutput,
    VehicleRecord,
};
pub use world::{AnyWorld, IdealWorld, OceanWorld, World, WorldKind};

use crate::config::control::{WindowMode, MAX_WINDOW};
use crate::config::{CurrentKind, Scenario};
use crate::optim::Algorithm;
use crate::{Error, Result};

/// A prediction-window choice: the adaptive window of Eq. 30 or a fixed P.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Window {
    /// The adaptive window.
    Adaptive,
    /// A fixed window of P steps (1..=[`MAX_WINDOW`]).
    Fixed(usize),
}

impl Window {
    /// Parse `adaptive` or a number 1..=[`MAX_WINDOW`]; `key` names the
    /// user's flag or parameter in the error.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] naming `key`.
    pub fn parse(text: &str, key: &str) -> Result<Self> {
        let w = text.trim();
        if w.eq_ignore_ascii_case("adaptive") {
            return Ok(Window::Adaptive);
        }
        let p: usize = w.parse().map_err(|_| {
            Error::input(
                key,
                format!("`{w}`: expected `adaptive` or a window 1..{MAX_WINDOW}"),
            )
        })?;
        if !(1..=MAX_WINDOW).contains(&p) {
            return Err(Error::input(key, format!("{p} is outside 1..{MAX_WINDOW}")));
        }
        Ok(Window::Fixed(p))
    }
}

/// What a user changes of a scenario without editing it: every field
/// `None` keeps the scenario's value.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overrides {
    /// The master seed (plant randomness and optimizer streams).
    pub seed: Option<u64>,
    /// The optimizer.
    pub optimizer: Option<Algorithm>,
    /// The prediction window.
    pub window: Option<Window>,
    /// Threads for the agents' solves (results do not depend on it; 0 is
    /// taken as 1).
    pub threads: Option<usize>,
    /// The run length, s.
    pub duration: Option<f64>,
    /// `Some(false)` switches the ocean current off; `Some(true)` keeps the
    /// scenario's.
    pub current: Option<bool>,
}

impl Overrides {
    /// Apply to `scenario` and validate the result.
    ///
    /// # Errors
    /// As [`Scenario::validate`].
    pub fn apply(&self, scenario: &mut Scenario) -> Result<()> {
        self.apply_unchecked(scenario);
        scenario.validate()
    }

    /// Apply to `scenario` without validating (for front ends that change
    /// more before they validate).
    pub fn apply_unchecked(&self, s: &mut Scenario) {
        if let Some(seed) = self.seed {
            s.seed = seed;
        }
        if let Some(a) = self.optimizer {
            s.optimizer.algorithm = a;
        }
        match self.window {
            Some(Window::Adaptive) => s.controller.window = WindowMode::Adaptive,
            Some(Window::Fixed(p)) => {
                s.controller.window = WindowMode::Fixed;
                s.controller.fixed_window = p;
            }
            None => {}
        }
        if let Some(t) = self.threads {
            s.controller.threads = t.max(1);
        }
        if let Some(d) = self.duration {
            s.simulation.duration = d;
        }
        if self.current == Some(false) {
            s.current.kind = CurrentKind::None;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_parsing_names_the_key_and_checks_the_range() {
        assert_eq!(
            Window::parse(" Adaptive ", "--window").unwrap(),
            Window::Adaptive
        );
        assert_eq!(Window::parse("3", "--window").unwrap(), Window::Fixed(3));
        for bad in ["0", "13", "sometimes", ""] {
            let e = Window::parse(bad, "parameter `window`")
                .unwrap_err()
                .to_string();
            assert!(e.contains("parameter `window`"), "{bad}: {e}");
        }
    }

    #[test]
    fn overrides_change_only_what_they_name_and_validate() {
        let base = Scenario::default();
        let mut s = base.clone();
        Overrides::default().apply(&mut s).unwrap();
        assert_eq!(s, base);
        Overrides {
            seed: Some(9),
            optimizer: Some(Algorithm::Pso),
            window: Some(Window::Fixed(2)),
            threads: Some(0),
            duration: Some(30.0),
            current: Some(false),
        }
        .apply(&mut s)
        .unwrap();
        assert_eq!(s.seed, 9);
        assert_eq!(s.optimizer.algorithm, Algorithm::Pso);
        assert_eq!(s.controller.window, WindowMode::Fixed);
        assert_eq!(s.controller.fixed_window, 2);
        assert_eq!(s.controller.threads, 1);
        assert_eq!(s.simulation.duration, 30.0);
        assert_eq!(s.current.kind, CurrentKind::None);
        let mut s = base.clone();
        let bad = Overrides {
            duration: Some(-1.0),
            ..Overrides::default()
        };
        assert!(bad.apply(&mut s).is_err());
    }

    #[test]
    fn the_goal_hold_restarts_when_the_step_changes() {
        let mut g = GoalHold::default();
        for _ in 0..19 {
            g.update(true, 0.5);
        }
        assert!(!g.complete());
        g.update(true, 0.25); // a new step length restarts the count
        assert!(!g.complete());
        for _ in 0..39 {
            g.update(true, 0.25);
        }
        assert!(g.complete());
        g.update(false, 0.25);
        assert!(!g.complete());
    }

    #[test]
    fn substeps_cut_evenly_and_refuse_absurd_counts() {
        assert_eq!(substeps(0.5, 0.05).unwrap(), (10, 0.05));
        assert_eq!(substeps(0.01, 0.05).unwrap(), (1, 0.01));
        assert!(substeps(1.0, 1e-9).is_err());
    }
}
