//! The distributed model predictive controller of the paper (Section 3,
//! Eqs. 7–18 and 30): prediction model ([`model`], Eqs. 8–9), feedback
//! compensation ([`feedback`], Eqs. 10–12), cost J1–J5 with the hard
//! danger-zone constraint ([`cost`], Eqs. 13–18), adaptive prediction window
//! ([`window`], Eq. 30), obstacle tracks from the vehicle's own sonar
//! ([`tracker`]), one vehicle's controller ([`Agent`]) and the formation with
//! its broadcasts ([`Formation`]); [`crate::sim`] flies them against the
//! plant.
//!
//! ## Driving an agent from outside
//! Each period T: `observe(t, state, contacts)`, `broadcast()` (send it),
//! `solve(&broadcasts_received)`, then apply `command()` (body accelerations
//! u̇, v̇, ẇ, q̇, ṙ) until the next period.
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698, Sections 3.1–3.5.

// Index loops over fixed-size state vectors read like the equations.
#![allow(clippy::needless_range_loop)]

pub mod agent;
pub mod cost;
pub mod detour;
pub mod fault;
pub mod feedback;
pub mod formation;
pub mod model;
pub mod tracker;
pub mod window;

pub use agent::{Agent, Broadcast, OptimizerFactory, StepReport, TrajectoryPoint};
pub use cost::{CostWeights, NeighborTerm, ObstacleTerm, Problem, Terms};
pub use fault::Faults;
pub use formation::{agent_seed, Formation};
pub use model::{Model, VehicleState};
pub use tracker::{Observation, Track, Tracker};
