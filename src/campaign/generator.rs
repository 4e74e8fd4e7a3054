//! The random-scenario generator of the safety campaign: from one
//! per-scenario seed, a whole [`Scenario`] (formation, goal, obstacles,
//! current, time limit) drawn from the documented distributions of
//! [`Distributions`] and checked against the feasibility rules of
//! [`check_feasible`] (see `docs/campaign.md`).
//!
//! The draw is rejection sampling in three stages — formation offsets with a
//! minimum spacing, then the leader's start and goal, then one obstacle at a
//! time — each stage retrying only its own draw, so a feasible scenario always
//! comes out, and the same seed always gives the same scenario (the random
//! stream is [`crate::rng::Rng`] seeded from the scenario seed).

use crate::config::{
    CurrentConfig, CurrentKind, ObstacleConfig, ObstacleMotion, Role, Scenario, VehicleConfig,
};
use crate::geom::dist;
use crate::rng::{rng_from_seed, stream_seed, Rng};
use crate::{Error, Result};
use rand::RngExt;

/// Stream of the campaign's per-scenario seeds in [`stream_seed`] (distinct
/// from the plant's streams).
const STREAM_CAMPAIGN: u64 = 0xCA4D_A160_0000_0000;
/// Stream of the generator's own draws from a scenario seed.
const STREAM_GENERATOR: u64 = 0x6E4E_7A70_0000_0001;

/// The seed of scenario `id` of a campaign with master seed `seed`:
/// SplitMix64 mixing of both, cut to 31 bits so it fits every front end
/// (TOML integers, the FMUs' `seed` parameter).
pub fn scenario_seed(seed: u64, id: u64) -> u64 {
    stream_seed(seed, STREAM_CAMPAIGN.wrapping_add(id)) >> 33
}

/// The distributions every campaign scenario is drawn from (all uniform).
/// The defaults are the documented campaign; tests shrink them.
#[derive(Debug, Clone, PartialEq)]
pub struct Distributions {
    /// Number of vehicles (leader included), inclusive range.
    pub vehicles: [usize; 2],
    /// Number of obstacles, inclusive range.
    pub obstacles: [usize; 2],
    /// Obstacle radius R_l, m.
    pub radius: [f64; 2],
    /// Horizontal distance from the leader's start to the goal, m.
    pub goal_distance: [f64; 2],
    /// Depth change from start to goal, m (either sign up to this).
    pub goal_climb: f64,
    /// Leader's start depth as z (up), m.
    pub start_z: [f64; 2],
    /// Formation offsets (path frame): x (along the path, behind the
    /// leader), m.
    pub offset_x: [f64; 2],
    /// Formation offsets: y (to the left of the path), m.
    pub offset_y: [f64; 2],
    /// Formation offsets: z (up), m.
    pub offset_z: [f64; 2],
    /// Smallest distance between any two formation offsets (leader at the
    /// origin), m.
    pub min_spacing: f64,
    /// Obstacle centres: fraction of the start→goal distance, along the path.
    pub obstacle_along: [f64; 2],
    /// Obstacle centres: lateral distance from the path line, m (±).
    pub obstacle_lateral: f64,
    /// Obstacle centres: vertical distance from the path line, m (±).
    pub obstacle_vertical: f64,
    /// Upper bound of the horizontal speed bound of an obstacle, m/s (paper: 0.3).
    pub obstacle_max_horizontal_speed: f64,
    /// Upper bound of the vertical speed bound of an obstacle, m/s (paper: 0.03).
    pub obstacle_max_vertical_speed: f64,
    /// Largest current speed, m/s (problem statement: 0.3–0.6).
    pub current_max_speed: f64,
    /// Half-width of the current's direction range, deg.
    pub current_direction_spread_deg: [f64; 2],
    /// Time limit `simulation.duration = duration_base + duration_factor ·
    /// (start→goal distance) / controller.nominal_speed`, rounded to whole
    /// seconds: the constant part, s.
    pub duration_base: f64,
    /// The time limit's factor on the straight-line time at the nominal speed.
    pub duration_factor: f64,
    /// Clearance kept between a start position and every obstacle's
    /// warning zone (radius + R_warning) at t = 0, m.
    pub start_clearance: f64,
    /// Clearance kept between every vehicle's goal slot and every
    /// obstacle's danger zone (radius + R_danger) at t = 0, m.
    pub goal_clearance: f64,
    /// Highest z any start position or goal slot may have (below the surface), m.
    pub max_z: f64,
}

impl Default for Distributions {
    fn default() -> Self {
        Distributions {
            vehicles: [3, 8],
            obstacles: [2, 12],
            radius: [5.0, 30.0],
            goal_distance: [120.0, 200.0],
            goal_climb: 30.0,
            start_z: [-150.0, -60.0],
            offset_x: [-30.0, 0.0],
            offset_y: [-30.0, 30.0],
            offset_z: [-10.0, 10.0],
            min_spacing: 12.0,
            obstacle_along: [0.2, 0.85],
            obstacle_lateral: 50.0,
            obstacle_vertical: 25.0,
            obstacle_max_horizontal_speed: 0.3,
            obstacle_max_vertical_speed: 0.03,
            current_max_speed: 0.6,
            current_direction_spread_deg: [5.0, 30.0],
            duration_base: 60.0,
            duration_factor: 2.0,
            start_clearance: 0.0,
            goal_clearance: 30.0,
            max_z: -20.0,
        }
    }
}

/// Most attempts of one rejection stage before the generator gives up (it
/// never does for the default distributions: the test suite checks that; an
/// obstacle stage that runs out keeps the obstacles placed, see below).
const MAX_TRIES: usize = 10_000;

fn uniform(rng: &mut Rng, r: [f64; 2]) -> f64 {
    r[0] + (r[1] - r[0]) * rng.random::<f64>()
}

/// Rotate a path-frame offset into the earth frame by the path's yaw (the
/// controller's convention, see [`VehicleConfig::offset`]).
fn rotate(o: [f64; 3], yaw: f64) -> [f64; 3] {
    let (s, c) = yaw.sin_cos();
    [o[0] * c - o[1] * s, o[0] * s + o[1] * c, o[2]]
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn gave_up(what: &str, seed: u64) -> Error {
    Error::InvalidState(format!(
        "campaign generator: no feasible {what} after {MAX_TRIES} draws (seed {seed})"
    ))
}

impl Distributions {
    /// The scenario of seed `seed`: drawn, checked with
    /// [`check_feasible`] and [`Scenario::validate`].
    ///
    /// # Errors
    /// [`Error::InvalidState`] if a rejection stage finds nothing feasible
    /// (distributions too tight), or the check of the result fails.
    pub fn generate(&self, seed: u64) -> Result<Scenario> {
        let mut rng = rng_from_seed(stream_seed(seed, STREAM_GENERATOR));
        let mut s = Scenario::paper();
        s.seed = seed;
        s.controller.threads = 1;
        // formation: offsets with a minimum spacing, leader at the origin
        let n = rng.random_range(self.vehicles[0]..=self.vehicles[1]);
        let mut offsets = vec![[0.0; 3]];
        let mut tries = 0;
        while offsets.len() < n {
            tries += 1;
            if tries > MAX_TRIES {
                return Err(gave_up("formation", seed));
            }
            let o = [
                uniform(&mut rng, self.offset_x),
                uniform(&mut rng, self.offset_y),
                uniform(&mut rng, self.offset_z),
            ];
            if offsets.iter().all(|p| dist(*p, o) >= self.min_spacing) {
                offsets.push(o);
            }
        }
        // start, goal direction and distance
        let yaw = uniform(&mut rng, [-std::f64::consts::PI, std::f64::consts::PI]);
        let distance = uniform(&mut rng, self.goal_distance);
        let climb = uniform(&mut rng, [-self.goal_climb, self.goal_climb]);
        let mut start = [0.0, 0.0, 0.0];
        let mut tries = 0;
        loop {
            tries += 1;
            if tries > MAX_TRIES {
                return Err(gave_up("start depth", seed));
            }
            start[2] = uniform(&mut rng, self.start_z);
            let ok = offsets
                .iter()
                .all(|o| start[2] + o[2] <= self.max_z && start[2] + climb + o[2] <= self.max_z);
            if ok {
                break;
            }
        }
        let goal = [
            start[0] + distance * yaw.cos(),
            start[1] + distance * yaw.sin(),
            start[2] + climb,
        ];
        s.goal.position = goal;
        s.vehicles = offsets
            .iter()
            .enumerate()
            .map(|(i, o)| VehicleConfig {
                name: if i == 0 {
                    "L".to_string()
                } else {
                    format!("F{i}")
                },
                role: if i == 0 { Role::Leader } else { Role::Follower },
                position: add(start, rotate(*o, yaw)),
                pitch_deg: 0.0,
                yaw_deg: yaw.to_degrees(),
                surge: 0.0,
                offset: *o,
                limits: None,
            })
            .collect();
        let path_len = dist(start, goal);
        s.simulation.duration = (self.duration_base
            + self.duration_factor * path_len / s.controller.nominal_speed)
            .round();
        // obstacles near the path, one at a time
        let m = rng.random_range(self.obstacles[0]..=self.obstacles[1]);
        let dir = [
            (goal[0] - start[0]) / path_len,
            (goal[1] - start[1]) / path_len,
            (goal[2] - start[2]) / path_len,
        ];
        let lateral = [-yaw.sin(), yaw.cos(), 0.0];
        s.obstacles = Vec::with_capacity(m);
        let mut tries = 0;
        while s.obstacles.len() < m {
            tries += 1;
            if tries > MAX_TRIES {
                // a short path past a wide formation may have no room for m
                // obstacles clear of every start and goal slot: keep those
                // placed once there are at least the fewest allowed
                if s.obstacles.len() >= self.obstacles[0] {
                    break;
                }
                return Err(gave_up("obstacle", seed));
            }
            let along = uniform(&mut rng, self.obstacle_along) * path_len;
            let lat = uniform(&mut rng, [-self.obstacle_lateral, self.obstacle_lateral]);
            let up = uniform(&mut rng, [-self.obstacle_vertical, self.obstacle_vertical]);
            let mut center = [0.0; 3];
            for d in 0..3 {
                center[d] = start[d] + along * dir[d] + lat * lateral[d];
            }
            center[2] += up;
            let radius = uniform(&mut rng, self.radius);
            let motion = match rng.random_range(0..4u32) {
                0 => ObstacleMotion::Static,
                1 => ObstacleMotion::Constant,
                _ => ObstacleMotion::RandomWalk,
            };
            let max_h = uniform(&mut rng, [0.0, self.obstacle_max_horizontal_speed]);
            let max_v = uniform(&mut rng, [0.0, self.obstacle_max_vertical_speed]);
            let heading = uniform(&mut rng, [-std::f64::consts::PI, std::f64::consts::PI]);
            let speed = uniform(&mut rng, [0.0, max_h]);
            let vz = uniform(&mut rng, [-max_v, max_v]);
            let o = ObstacleConfig {
                name: format!("O{}", s.obstacles.len() + 1),
                center,
                radius,
                motion,
                velocity: match motion {
                    ObstacleMotion::Static => [0.0; 3],
                    _ => [speed * heading.cos(), speed * heading.sin(), vz],
                },
                max_horizontal_speed: max_h,
                max_vertical_speed: max_v,
                accel_std: 0.02,
            };
            if obstacle_clear(self, &s, &o).is_ok() {
                s.obstacles.push(o);
            }
        }
        // current: bounded Gauss-Markov with the problem statement's rate limits
        let hi = uniform(&mut rng, [0.0, self.current_max_speed]);
        let lo = uniform(&mut rng, [0.0, hi]);
        let direction = uniform(&mut rng, [0.0, 360.0]);
        let spread = uniform(&mut rng, self.current_direction_spread_deg);
        s.current = CurrentConfig {
            kind: CurrentKind::GaussMarkov,
            speed: uniform(&mut rng, [lo, hi]),
            direction_deg: direction,
            speed_range: [lo, hi],
            direction_range_deg: [direction - spread, direction + spread],
            max_accel: 0.1,
            max_turn_rate_deg: 5.0,
            ..CurrentConfig::default()
        };
        check_feasible(self, &s)?;
        s.validate()?;
        Ok(s)
    }
}

/// The goal slot of every vehicle: the goal plus its offset rotated onto
/// the path (where the formation settles).
pub fn goal_slots(s: &Scenario) -> Vec<[f64; 3]> {
    let leader = &s.vehicles[s.leader_index()];
    let d = [
        s.goal.position[0] - leader.position[0],
        s.goal.position[1] - leader.position[1],
    ];
    let yaw = d[1].atan2(d[0]);
    s.vehicles
        .iter()
        .map(|v| add(s.goal.position, rotate(v.offset, yaw)))
        .collect()
}

fn obstacle_clear(dists: &Distributions, s: &Scenario, o: &ObstacleConfig) -> Result<()> {
    let z = &s.zones;
    for (i, v) in s.vehicles.iter().enumerate() {
        let d = dist(v.position, o.center);
        let need = o.sphere().warning_radius(z.obstacle_warning) + dists.start_clearance;
        if d < need {
            return Err(Error::config(
                format!("{}.center", o.name),
                format!(
                    "{d:.2} m from the start of vehicles[{i}], closer than radius + warning zone + clearance ({need:.2} m)"
                ),
            ));
        }
    }
    for (i, p) in goal_slots(s).iter().enumerate() {
        let d = dist(*p, o.center);
        let need = o.sphere().danger_radius(z.obstacle_danger) + dists.goal_clearance;
        if d < need {
            return Err(Error::config(
                format!("{}.center", o.name),
                format!(
                    "{d:.2} m from the goal slot of vehicles[{i}], closer than radius + danger zone + clearance ({need:.2} m)"
                ),
            ));
        }
    }
    Ok(())
}

/// The campaign's feasibility rules, checked on every generated scenario:
///
/// 1. every start position is outside every obstacle's **warning** zone
///    (radius + R_warning, plus `start_clearance`) at t = 0 — no vehicle
///    starts with an obstacle already in its avoidance range;
/// 2. every vehicle's goal slot (goal + rotated offset) is outside every
///    obstacle's **danger** zone by `goal_clearance` at t = 0;
/// 3. any two formation offsets, hence any two start positions, are at
///    least `min_spacing` apart (above the vehicles' warning distance);
/// 4. every start position and goal slot lies at or below `max_z`;
/// 5. obstacle speeds within their bounds and the current within its range
///    (also checked by [`Scenario::validate`]).
///
/// # Errors
/// [`Error::Config`] naming the first violated rule.
pub fn check_feasible(dists: &Distributions, s: &Scenario) -> Result<()> {
    for o in &s.obstacles {
        obstacle_clear(dists, s, o)?;
    }
    for i in 0..s.vehicles.len() {
        for j in 0..i {
            let d = dist(s.vehicles[i].offset, s.vehicles[j].offset);
            if d < dists.min_spacing - 1e-9 {
                return Err(Error::config(
                    format!("vehicles[{i}].offset"),
                    format!(
                        "{d:.2} m from vehicles[{j}]'s, below the minimum spacing {} m",
                        dists.min_spacing
                    ),
                ));
            }
        }
    }
    let slots = goal_slots(s);
    for (i, v) in s.vehicles.iter().enumerate() {
        if v.position[2] > dists.max_z + 1e-9 || slots[i][2] > dists.max_z + 1e-9 {
            return Err(Error::config(
                format!("vehicles[{i}].position"),
                format!("start or goal slot above z = {} m", dists.max_z),
            ));
        }
    }
    Ok(())
}
