//! # auv-formation
//!
//! Formation control of autonomous underwater vehicles (AUVs) around unknown,
//! moving obstacles with a distributed model predictive controller (DMPC)
//! optimized by MLoTFWA, an improved fireworks algorithm, after Li, Sun, Wu and
//! Zhang, "Dynamic Optimal Obstacle Avoidance Control of AUV Formation Based on
//! MLoTFWA Algorithm", J. Mar. Sci. Eng. 2024, 12, 1698.
//!
//! The crate is one core with thin front ends:
//!
//! * [`rng`] and [`geom`] — the bottom: the seeded generator and its stream
//!   splitting, the distance, the angle wrap and the spherical zones; they
//!   import nothing else of the crate;
//! * [`config`] — the scenario file (TOML) and its validated configuration;
//! * [`plant`] — the rigid-body AUV, its actuators, the ocean current, moving
//!   obstacles and the forward sonar (the "real world" the controller does not
//!   know exactly);
//! * [`optim`] — MLoTFWA and the baselines it is compared with (FWA, LoTFWA,
//!   PSO, GWO) behind one allocation-free interface;
//! * [`control`] — one vehicle's DMPC ([`control`]'s `Agent`) and the formation;
//! * [`metrics`] — the closed-loop figures of merit of the paper (IAE, GS, VC, Tc);
//! * [`sim`] — the closed loop's one home: a control period in its
//!   controller and plant halves, and a whole run, for every front end;
//! * [`ffi`] — the C ABI, [`fmi2`] and [`fmu`] — the FMI 2.0 Co-Simulation glue
//!   and the two FMUs;
//! * [`campaign`] — the random-scenario safety campaign.
//!
//! The `auv-formation` command and its figures are the workspace member
//! `cli/` (package `auv-formation-cli`), built on this library; nothing here
//! imports it, so the C library and the FMU binaries carry no argument
//! parser, progress bar or plotting.
//!
//! The core is layered; a module imports only those below it: [`rng`],
//! [`geom`] and [`error`] at the bottom; [`optim`] above [`rng`] (its
//! parameters come in through [`optim::Settings`]); [`config`] above
//! [`optim`] and [`geom`]; [`plant`] above [`config`]; [`metrics`] above
//! [`geom`]; [`control`] above all of them.
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698, doi:10.3390/jmse12101698.
#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod campaign;
pub mod config;
pub mod control;
pub mod error;
pub mod ffi;
pub mod fmi2;
pub mod fmu;
pub mod geom;
pub mod metrics;
pub mod optim;
pub mod plant;
pub mod rng;
pub mod sim;

pub use error::{Error, Result};
