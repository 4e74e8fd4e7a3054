//! The worlds a closed loop flies in: the [`World`] trait (what a period
//! needs: measured states, sonar contacts, ground-truth obstacles, commands,
//! time advance), the plant ([`OceanWorld`], Sections 2 and 4.1 of the paper:
//! Eqs. 1–6), the ideal [`IdealWorld`] of the tests (each vehicle *is* the
//! prediction model of Eqs. 8–9), and [`AnyWorld`], the two chosen at run time
//! by [`WorldKind`].

use crate::config::Scenario;
use crate::control::model::{Model, VehicleState};
use crate::control::tracker::Observation;
use crate::{Error, Result};

/// What the closed loop needs from the world.
pub trait World {
    /// Number of vehicles.
    fn vehicle_count(&self) -> usize;
    /// Measured pose and body velocity of vehicle `i`.
    fn state(&self, i: usize) -> VehicleState;
    /// Thrusts (surge, sway, heave) N and rudder angles (horizontal,
    /// vertical) rad of vehicle `i` (zeros where not modelled).
    fn actuators(&self, i: usize) -> ([f64; 3], [f64; 2]);
    /// Vehicle `i`'s sonar contacts now, written into `out` (cleared first).
    fn contacts(&mut self, i: usize, out: &mut Vec<Observation>);
    /// Ground-truth obstacles (centre, radius), written into `out` (cleared first).
    fn obstacles(&self, out: &mut Vec<([f64; 3], f64)>);
    /// Set vehicle `i`'s body-acceleration command.
    ///
    /// # Errors
    /// When the world rejects the command.
    fn set_command(&mut self, i: usize, command: [f64; 5]) -> Result<()>;
    /// Advance by `h` seconds.
    ///
    /// # Errors
    /// When the world's integration fails.
    fn advance(&mut self, h: f64) -> Result<()>;
}

/// The plant ([`crate::plant::Ocean`]) as the closed loop's world.
#[derive(Debug)]
pub struct OceanWorld {
    /// The plant.
    pub ocean: crate::plant::Ocean,
    contacts: Vec<crate::plant::Contact>,
}

impl OceanWorld {
    /// The plant of `scenario`.
    ///
    /// # Errors
    /// As [`crate::plant::Ocean::new`].
    pub fn new(scenario: &Scenario) -> Result<Self> {
        Ok(OceanWorld {
            ocean: crate::plant::Ocean::new(scenario)?,
            contacts: Vec::with_capacity(16),
        })
    }
}

impl World for OceanWorld {
    fn vehicle_count(&self) -> usize {
        self.ocean.n_vehicles()
    }
    fn state(&self, i: usize) -> VehicleState {
        let v = self.ocean.vehicle(i);
        VehicleState {
            eta: v.eta,
            nu: v.nu,
        }
    }
    fn actuators(&self, i: usize) -> ([f64; 3], [f64; 2]) {
        let v = self.ocean.vehicle(i);
        (v.thrusts, v.rudders)
    }
    fn contacts(&mut self, i: usize, out: &mut Vec<Observation>) {
        out.clear();
        if self.ocean.sonar_contacts(i, &mut self.contacts).is_ok() {
            out.extend(self.contacts.iter().map(|c| Observation {
                position: c.position,
                radius: c.radius,
            }));
        }
    }
    fn obstacles(&self, out: &mut Vec<([f64; 3], f64)>) {
        out.clear();
        out.extend(self.ocean.obstacles().iter().map(|o| (o.center, o.radius)));
    }
    fn set_command(&mut self, i: usize, command: [f64; 5]) -> Result<()> {
        self.ocean.set_command(i, command)
    }
    fn advance(&mut self, h: f64) -> Result<()> {
        self.ocean.advance(h)
    }
}

/// An ideal world for tests: each vehicle *is* the prediction model
/// (integrated at the plant step), plus an optional constant current; the
/// obstacles move at constant velocity; the sonar is the plant's cone of
/// Eq. 6 ([`crate::plant::sonar::Sonar::detect`], on the scenario's panning
/// head), without the plant's drop-outs.
#[derive(Debug, Clone)]
pub struct IdealWorld {
    models: Vec<Model>,
    states: Vec<VehicleState>,
    commands: Vec<[f64; 5]>,
    obstacles: Vec<([f64; 3], [f64; 3], f64)>,
    current: [f64; 3],
    head: crate::plant::sonar::Sonar,
    time: f64,
}

impl IdealWorld {
    /// The scenario's vehicles at their start, its obstacles moving at their
    /// initial velocity, and a constant current (m/s, earth frame).
    pub fn new(scenario: &Scenario, current: [f64; 3]) -> Self {
        let mut models = Vec::new();
        let mut states = Vec::new();
        for (i, v) in scenario.vehicles.iter().enumerate() {
            let (nu_min, nu_max) = scenario.limits_of(i).velocity_bounds();
            models.push(Model {
                dt: scenario.simulation.plant_step,
                nu_min,
                nu_max,
            });
            states.push(VehicleState {
                eta: [
                    v.position[0],
                    v.position[1],
                    v.position[2],
                    v.pitch_deg.to_radians(),
                    v.yaw_deg.to_radians(),
                ],
                nu: [v.surge, 0.0, 0.0, 0.0, 0.0],
            });
        }
        IdealWorld {
            commands: vec![[0.0; 5]; models.len()],
            models,
            states,
            obstacles: scenario
                .obstacles
                .iter()
                .map(|o| (o.center, o.velocity, o.radius))
                .collect(),
            current,
            head: crate::plant::sonar::Sonar::new(&scenario.sonar),
            time: 0.0,
        }
    }
}

impl World for IdealWorld {
    fn vehicle_count(&self) -> usize {
        self.states.len()
    }
    fn state(&self, i: usize) -> VehicleState {
        self.states[i]
    }
    fn actuators(&self, _i: usize) -> ([f64; 3], [f64; 2]) {
        ([0.0; 3], [0.0; 2])
    }
    fn contacts(&mut self, i: usize, out: &mut Vec<Observation>) {
        out.clear();
        let s = self.states[i];
        for (c, _, r) in &self.obstacles {
            if let Some(k) = self.head.detect(s.position(), s.eta[4], self.time, *c, *r) {
                out.push(Observation {
                    position: k.position,
                    radius: k.radius,
                });
            }
        }
    }
    fn obstacles(&self, out: &mut Vec<([f64; 3], f64)>) {
        out.clear();
        out.extend(self.obstacles.iter().map(|(c, _, r)| (*c, *r)));
    }
    fn set_command(&mut self, i: usize, command: [f64; 5]) -> Result<()> {
        if command.iter().any(|v| !v.is_finite()) {
            return Err(Error::input("command", "not finite"));
        }
        self.commands[i] = command;
        Ok(())
    }
    fn advance(&mut self, h: f64) -> Result<()> {
        for (i, s) in self.states.iter_mut().enumerate() {
            let m = Model {
                dt: h,
                ..self.models[i]
            };
            m.step(s, &self.commands[i]);
            for d in 0..3 {
                s.eta[d] += h * self.current[d];
            }
        }
        for (c, v, _) in &mut self.obstacles {
            for d in 0..3 {
                c[d] += h * v[d];
            }
        }
        self.time += h;
        Ok(())
    }
}

/// Which world a run flies in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WorldKind {
    /// The rigid-body plant ([`OceanWorld`]).
    #[default]
    Plant,
    /// The prediction model itself, no current ([`IdealWorld`]; for
    /// diagnosis).
    Ideal,
}

impl WorldKind {
    /// The name used on the command line (`plant`, `ideal`).
    pub fn name(self) -> &'static str {
        match self {
            WorldKind::Plant => "plant",
            WorldKind::Ideal => "ideal",
        }
    }
}

impl std::str::FromStr for WorldKind {
    type Err = Error;

    fn from_str(s: &str) -> Result<Self> {
        match s.trim() {
            "plant" => Ok(WorldKind::Plant),
            "ideal" => Ok(WorldKind::Ideal),
            other => Err(Error::input(
                "world",
                format!("`{other}`: expected `plant` or `ideal`"),
            )),
        }
    }
}

/// A world chosen at run time.
#[derive(Debug)]
pub enum AnyWorld {
    /// The plant.
    Plant(Box<OceanWorld>),
    /// The ideal world.
    Ideal(IdealWorld),
}

impl AnyWorld {
    /// The world of `kind` for `scenario` (the ideal world without current).
    ///
    /// # Errors
    /// As [`OceanWorld::new`].
    pub fn new(kind: WorldKind, scenario: &Scenario) -> Result<Self> {
        Ok(match kind {
            WorldKind::Plant => AnyWorld::Plant(Box::new(OceanWorld::new(scenario)?)),
            WorldKind::Ideal => AnyWorld::Ideal(IdealWorld::new(scenario, [0.0; 3])),
        })
    }

    fn inner(&self) -> &dyn World {
        match self {
            AnyWorld::Plant(w) => w.as_ref(),
            AnyWorld::Ideal(w) => w,
        }
    }

    fn inner_mut(&mut self) -> &mut dyn World {
        match self {
            AnyWorld::Plant(w) => w.as_mut(),
            AnyWorld::Ideal(w) => w,
        }
    }
}

impl World for AnyWorld {
    fn vehicle_count(&self) -> usize {
        self.inner().vehicle_count()
    }
    fn state(&self, i: usize) -> VehicleState {
        self.inner().state(i)
    }
    fn actuators(&self, i: usize) -> ([f64; 3], [f64; 2]) {
        self.inner().actuators(i)
    }
    fn contacts(&mut self, i: usize, out: &mut Vec<Observation>) {
        self.inner_mut().contacts(i, out)
    }
    fn obstacles(&self, out: &mut Vec<([f64; 3], f64)>) {
        self.inner().obstacles(out)
    }
    fn set_command(&mut self, i: usize, command: [f64; 5]) -> Result<()> {
        self.inner_mut().set_command(i, command)
    }
    fn advance(&mut self, h: f64) -> Result<()> {
        self.inner_mut().advance(h)
    }
}
