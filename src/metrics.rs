//! Closed-loop figures of merit (paper Section 5.3; `docs/method.md` §8):
//! IAE, GS, VC, Tc, plus the safety and path measures the paper's figures
//! show (minimum inter-vehicle distance, distance to every danger zone,
//! danger-zone entries with their duration, time to goal, path length).
//!
//! ```text
//! IAE = (1/(N H_T)) Σ_i Σ_k ‖y_i(k) − r_i(k)‖            m
//! GS  = (1/(N H_T)) Σ_i Σ_k |Δψ_i(k)| + |Δθ_i(k)|        degrees per step
//! VC  = (1/(N H_T)) Σ_i Σ_k ‖ν_i(k) − ν_leader(k)‖²
//! Tc  = T_CPU / T                                        per solve
//! ```
//!
//! r_i is the desired position: the leader's reference point for the leader,
//! the leader's actual position plus the offset for a follower. Safety is
//! checked on the ground truth at every plant step.

use crate::geom::{dist, wrap_angle, Sphere};
use serde::{Deserialize, Serialize};

/// The summary of one closed-loop run (`summary.json`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Integral of absolute position error per vehicle and step, m.
    pub iae: f64,
    /// Global smoothness, degrees per step.
    pub gs: f64,
    /// Velocity consistency (body velocities, SI).
    pub vc: f64,
    /// Mean computation duty cycle T_CPU/T over all solves (T_CPU the
    /// solving thread's CPU time: the computation itself, without the time
    /// other processes held the core).
    pub tc_mean: f64,
    /// Largest duty cycle of any solve (CPU time).
    pub tc_max: f64,
    /// Mean Tc per vehicle (CPU time).
    pub tc_mean_per_vehicle: Vec<f64>,
    /// Max Tc per vehicle (CPU time).
    pub tc_max_per_vehicle: Vec<f64>,
    /// Mean duty cycle by wall time (includes preemption by other work on
    /// the machine).
    pub tc_wall_mean: f64,
    /// Largest duty cycle by wall time of any solve.
    pub tc_wall_max: f64,
    /// Danger-zone entries (obstacles and vehicles), count.
    pub danger_entries: u64,
    /// Time spent inside danger zones (summed over pairs), s.
    pub danger_time: f64,
    /// Smallest distance between two vehicles, m.
    pub min_separation: f64,
    /// Smallest distance to any danger-zone boundary (negative inside), m.
    pub min_danger_margin: f64,
    /// Smallest distance to each obstacle's danger-zone boundary, m.
    pub min_obstacle_margin: Vec<f64>,
    /// Leader's final distance to the goal, m.
    pub goal_error: f64,
    /// First time the leader was within the goal tolerance, s (the run
    /// length if never).
    pub time_to_goal: f64,
    /// Whether the leader reached the goal.
    pub goal_reached: bool,
    /// Path length per vehicle, m.
    pub path_length: Vec<f64>,
    /// Mean prediction window over all solves.
    pub mean_window: f64,
    /// Control periods simulated.
    pub steps: u64,
    /// Simulated time, s.
    pub duration: f64,
    /// Solves whose plan violated the (inflated) danger constraint.
    pub infeasible_solves: u64,
    /// Solves that failed (command held).
    pub failed_solves: u64,
}

/// Accumulates the metrics of a run (serializable, so an FMU can save it
/// in its state).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct MetricsAccumulator {
    n: usize,
    leader: usize,
    dt: f64,
    obstacle_danger: f64,
    vehicle_danger: f64,
    goal: [f64; 3],
    tolerance: f64,
    iae: f64,
    gs: f64,
    vc: f64,
    samples: u64,
    steps: u64,
    prev_att: Vec<Option<[f64; 2]>>,
    prev_pos: Vec<Option<[f64; 3]>>,
    path: Vec<f64>,
    tc_sum: Vec<f64>,
    tc_max: Vec<f64>,
    tc_n: Vec<u64>,
    tc_wall_sum: f64,
    tc_wall_max: f64,
    window_sum: f64,
    window_n: u64,
    inside: Vec<bool>,
    entries: u64,
    danger_time: f64,
    min_sep: f64,
    min_margin: f64,
    min_obstacle: Vec<f64>,
    time: f64,
    time_to_goal: Option<f64>,
    goal_error: f64,
    infeasible: u64,
    failed: u64,
}

impl MetricsAccumulator {
    /// For the vehicles, obstacles, control period, danger zones and goal
    /// of `scenario`.
    pub fn for_scenario(scenario: &crate::config::Scenario) -> Self {
        MetricsAccumulator::new(
            scenario.vehicles.len(),
            scenario.leader_index(),
            scenario.obstacles.len(),
            scenario.simulation.control_period,
            (
                scenario.zones.obstacle_danger,
                scenario.zones.vehicle_danger,
            ),
            scenario.goal.position,
            scenario.goal.tolerance,
        )
    }

    /// For `n` vehicles (leader `leader`), `n_obstacles` obstacles, control
    /// period `dt`, danger distances (obstacle R_danger, vehicle), goal and
    /// its tolerance.
    pub fn new(
        n: usize,
        leader: usize,
        n_obstacles: usize,
        dt: f64,
        danger: (f64, f64),
        goal: [f64; 3],
        tolerance: f64,
    ) -> Self {
        MetricsAccumulator {
            n,
            leader,
            dt,
            obstacle_danger: danger.0,
            vehicle_danger: danger.1,
            goal,
            tolerance,
            iae: 0.0,
            gs: 0.0,
            vc: 0.0,
            samples: 0,
            steps: 0,
            prev_att: vec![None; n],
            prev_pos: vec![None; n],
            path: vec![0.0; n],
            tc_sum: vec![0.0; n],
            tc_max: vec![0.0; n],
            tc_n: vec![0; n],
            tc_wall_sum: 0.0,
            tc_wall_max: 0.0,
            window_sum: 0.0,
            window_n: 0,
            inside: vec![false; n * (n_obstacles + n)],
            entries: 0,
            danger_time: 0.0,
            min_sep: f64::INFINITY,
            min_margin: f64::INFINITY,
            min_obstacle: vec![f64::INFINITY; n_obstacles],
            time: 0.0,
            time_to_goal: None,
            goal_error: f64::NAN,
            infeasible: 0,
            failed: 0,
        }
    }

    /// Record one control period at time `t`: each vehicle's pose and body
    /// velocity, and its desired position (`None` = not defined, skipped).
    pub fn record_period(
        &mut self,
        t: f64,
        eta: &[[f64; 5]],
        nu: &[[f64; 5]],
        desired: &[Option<[f64; 3]>],
    ) {
        self.steps += 1;
        self.time = t;
        let nl = nu[self.leader];
        for i in 0..self.n {
            let p = [eta[i][0], eta[i][1], eta[i][2]];
            if let Some(r) = desired[i] {
                self.iae += dist(p, r);
            }
            let att = [eta[i][3], eta[i][4]];
            if let Some(a) = self.prev_att[i] {
                let dth = (att[0] - a[0]).abs();
                let dps = wrap_angle(att[1] - a[1]).abs();
                self.gs += (dth + dps).to_degrees();
            }
            self.prev_att[i] = Some(att);
            if let Some(q) = self.prev_pos[i] {
                self.path[i] += dist(p, q);
            }
            self.prev_pos[i] = Some(p);
            self.vc += (0..5).map(|d| (nu[i][d] - nl[d]).powi(2)).sum::<f64>();
            self.samples += 1;
        }
        let lp = [
            eta[self.leader][0],
            eta[self.leader][1],
            eta[self.leader][2],
        ];
        self.goal_error = dist(lp, self.goal);
        if self.time_to_goal.is_none() && self.goal_error <= self.tolerance {
            self.time_to_goal = Some(t);
        }
    }

    /// Record one solve of vehicle `i`: its CPU and wall times in seconds,
    /// window, and whether the plan was feasible.
    pub fn record_solve(
        &mut self,
        i: usize,
        cpu_seconds: f64,
        wall_seconds: f64,
        window: usize,
        feasible: bool,
    ) {
        let tc = cpu_seconds / self.dt;
        self.tc_sum[i] += tc;
        self.tc_n[i] += 1;
        self.tc_max[i] = self.tc_max[i].max(tc);
        let tw = wall_seconds / self.dt;
        self.tc_wall_sum += tw;
        self.tc_wall_max = self.tc_wall_max.max(tw);
        self.window_sum += window as f64;
        self.window_n += 1;
        if !feasible {
            self.infeasible += 1;
        }
    }

    /// Record a failed solve.
    pub fn record_failure(&mut self) {
        self.failed += 1;
    }

    /// Check the ground truth after a plant step of `h` seconds: vehicle
    /// positions and obstacles (centre, radius).
    pub fn record_safety(&mut self, h: f64, positions: &[[f64; 3]], obstacles: &[([f64; 3], f64)]) {
        let n = self.n;
        let no = self.min_obstacle.len();
        for i in 0..n {
            for (l, (c, r)) in obstacles.iter().enumerate().take(no) {
                let m = dist(positions[i], *c)
                    - Sphere::new(*c, *r).danger_radius(self.obstacle_danger);
                self.min_obstacle[l] = self.min_obstacle[l].min(m);
                self.min_margin = self.min_margin.min(m);
                self.pair(i * (no + n) + l, m < 0.0, h);
            }
            for j in 0..n {
                if j <= i {
                    continue;
                }
                let d = dist(positions[i], positions[j]);
                self.min_sep = self.min_sep.min(d);
                let m = d - self.vehicle_danger;
                self.min_margin = self.min_margin.min(m);
                self.pair(i * (no + n) + no + j, m < 0.0, h);
            }
        }
    }

    fn pair(&mut self, k: usize, inside: bool, h: f64) {
        if inside {
            if !self.inside[k] {
                self.entries += 1;
            }
            self.danger_time += h;
        }
        self.inside[k] = inside;
    }

    /// The summary so far.
    pub fn summary(&self) -> Summary {
        let s = self.samples.max(1) as f64;
        let mut all_sum = 0.0;
        let mut all_n = 0u64;
        for i in 0..self.n {
            all_sum += self.tc_sum[i];
            all_n += self.tc_n[i];
        }
        Summary {
            iae: self.iae / s,
            gs: self.gs / s,
            vc: self.vc / s,
            tc_mean: all_sum / all_n.max(1) as f64,
            tc_max: self.tc_max.iter().cloned().fold(0.0, f64::max),
            tc_mean_per_vehicle: (0..self.n)
                .map(|i| self.tc_sum[i] / self.tc_n[i].max(1) as f64)
                .collect(),
            tc_max_per_vehicle: self.tc_max.clone(),
            tc_wall_mean: self.tc_wall_sum / all_n.max(1) as f64,
            tc_wall_max: self.tc_wall_max,
            danger_entries: self.entries,
            danger_time: self.danger_time,
            min_separation: finite_or(self.min_sep, 0.0),
            min_danger_margin: finite_or(self.min_margin, 0.0),
            min_obstacle_margin: self
                .min_obstacle
                .iter()
                .map(|v| finite_or(*v, 0.0))
                .collect(),
            goal_error: finite_or(self.goal_error, 0.0),
            time_to_goal: self.time_to_goal.unwrap_or(self.time),
            goal_reached: self.time_to_goal.is_some(),
            path_length: self.path.clone(),
            mean_window: self.window_sum / self.window_n.max(1) as f64,
            steps: self.steps,
            duration: self.time,
            infeasible_solves: self.infeasible,
            failed_solves: self.failed,
        }
    }
}

fn finite_or(v: f64, d: f64) -> f64 {
    if v.is_finite() {
        v
    } else {
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed() {
        let mut m = MetricsAccumulator::new(2, 0, 1, 0.5, (20.0, 5.0), [10.0, 0.0, 0.0], 1.0);
        let eta0 = [[0.0; 5], [0.0, 10.0, 0.0, 0.0, 0.0]];
        let nu0 = [[1.0, 0.0, 0.0, 0.0, 0.0], [0.0; 5]];
        m.record_period(
            0.0,
            &eta0,
            &nu0,
            &[Some([0.0, 0.0, 0.0]), Some([0.0, 13.0, 4.0])],
        );
        let eta1 = [[1.0, 0.0, 0.0, 0.0, 0.1], [0.0, 10.0, 0.0, 0.0, -0.1]];
        m.record_period(
            0.5,
            &eta1,
            &nu0,
            &[Some([1.0, 0.0, 0.0]), Some([0.0, 10.0, 0.0])],
        );
        let s = m.summary();
        assert!((s.iae - 5.0 / 4.0).abs() < 1e-12);
        assert!((s.gs - 2.0 * 0.1f64.to_degrees() / 4.0).abs() < 1e-12);
        assert!((s.vc - 2.0 / 4.0).abs() < 1e-12);
        assert_eq!(s.path_length, vec![1.0, 0.0]);
        // safety: vehicle 1 enters the obstacle's danger zone for two steps
        let obs = [([0.0, 40.0, 0.0], 5.0)];
        m.record_safety(0.1, &[[0.0; 3], [0.0, 10.0, 0.0]], &obs);
        m.record_safety(0.1, &[[0.0; 3], [0.0, 16.0, 0.0]], &obs);
        m.record_safety(0.1, &[[0.0; 3], [0.0, 16.0, 0.0]], &obs);
        m.record_safety(0.1, &[[0.0; 3], [0.0, 10.0, 0.0]], &obs);
        let s = m.summary();
        assert_eq!(s.danger_entries, 1);
        assert!((s.danger_time - 0.2).abs() < 1e-12);
        assert!((s.min_obstacle_margin[0] + 1.0).abs() < 1e-12);
        assert!((s.min_separation - 10.0).abs() < 1e-12);
        m.record_solve(0, 0.001, 0.002, 2, true);
        m.record_solve(1, 0.003, 0.004, 1, true);
        let s = m.summary();
        assert!((s.tc_mean - 0.004).abs() < 1e-12);
        assert!((s.tc_max - 0.006).abs() < 1e-12);
        assert!((s.tc_wall_mean - 0.006).abs() < 1e-12);
        assert!((s.tc_wall_max - 0.008).abs() < 1e-12);
        assert!((s.mean_window - 1.5).abs() < 1e-12);
    }
}
