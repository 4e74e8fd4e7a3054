//! The `[controller]` section: DMPC cost weights (Eqs. 13–18), feedback
//! compensation gains (Eqs. 10–12), the prediction window (Eq. 30) and the
//! safety layer that makes the danger zones a hard constraint
//! (`docs/method.md` §3).
//!
//! Every default that differs from the paper is a calibration documented, with
//! its reason and measured effect, in `docs/method.md`.

use super::validate::Check;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// The longest prediction window any configuration may ask for.
pub const MAX_WINDOW: usize = 12;

/// Prediction window: adaptive (Eq. 30) or a fixed number of periods.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WindowMode {
    /// P from the obstacles in the warning area, clamped to `[1, p_max]`.
    Adaptive,
    /// P = `fixed_window`.
    Fixed,
}

/// How the adaptive window's real value (Eq. 30) becomes an integer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WindowRounding {
    /// Round up (never shorter than the formula).
    Ceil,
    /// Round to nearest.
    Round,
    /// Round down.
    Floor,
}

/// Controller settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ControlConfig {
    /// λ1..λ5 of the cost (paper: 0.368, 0.01, 0.4, 0.02, 0.001).
    pub lambda: [f64; 5],
    /// Diagonal of W_p (position error weight, x y z).
    pub wp: [f64; 3],
    /// Diagonal of Q (velocity consistency weight): earth-frame ẋ ẏ ż, then
    /// pitch rate q and yaw rate r.
    pub q: [f64; 5],
    /// Attitude consistency weights (θ, ψ) added to J2: the squared pitch and
    /// yaw differences to the reference (leader: path direction; follower:
    /// the leader's broadcast attitude), rad⁻².
    pub attitude_weight: [f64; 2],
    /// Diagonal of R (control effort weight).
    pub r: [f64; 5],
    /// g1 (danger-zone avoidance gain).
    pub g1: f64,
    /// g2 (warning-zone avoidance gain).
    pub g2: f64,
    /// ε in the avoidance terms.
    pub epsilon: f64,
    /// Window mode.
    pub window: WindowMode,
    /// P when `window = "fixed"`.
    pub fixed_window: usize,
    /// Largest adaptive P (at most [`MAX_WINDOW`]).
    pub p_max: usize,
    /// Rounding of the adaptive window.
    pub window_rounding: WindowRounding,
    /// Feedback compensation on or off.
    pub feedback: bool,
    /// Feedback gains k1, k2, k3, k4 (k4 weights the error-derivative filter).
    pub k: [f64; 4],
    /// Exponent α of the sliding term.
    pub alpha: f64,
    /// Switching function parameters a, b: sw(s) = tanh(a s) / b.
    pub switch_ab: [f64; 2],
    /// Bound on every component of the feedback correction, m.
    pub feedback_max: f64,
    /// Leader's reference speed along the path, m/s.
    pub nominal_speed: f64,
    /// The leader's reference point never runs further than this ahead of the
    /// leader's own progress along the path, m (anti-windup while detouring).
    pub max_reference_lead: f64,
    /// Extra clearance of the leader's reference detour around an obstacle's
    /// (grown) danger zone, m.
    pub detour_clearance: f64,
    /// Length over which the detour planner shrinks the formation's extent
    /// to the leader's point before the goal, m (`docs/method.md`,
    /// "Planning through the free space").
    pub detour_ramp: f64,
    /// Cost per metre of lateral displacement of the leader's reference
    /// (compared with `detour_vertical_cost`).
    pub detour_lateral_cost: f64,
    /// Cost per metre of vertical displacement. The forward sonar's vertical
    /// aperture is narrow and does not pitch with the hull, so a steep climb
    /// or dive moves where no vehicle looks.
    pub detour_vertical_cost: f64,
    /// Plan the detour for the formation's extent about the leader (from
    /// the followers' offsets), so the whole formation clears the zones,
    /// not only the leader.
    pub detour_footprint: bool,
    /// The leader's yaw reference follows the horizontal direction of its
    /// reference (look where you go), pointing from each reference point to
    /// the reference this far ahead along the line, m (0: the direction of
    /// the reference velocity itself); followers copy the leader's
    /// broadcast attitude. The planned displacement is piecewise linear,
    /// and its corners and small re-planning wiggles would otherwise turn
    /// the hull.
    pub heading_lookahead: f64,
    /// Within this remaining path length of the goal the leader sweeps its
    /// heading about its direction of motion (and, holding at the goal, all
    /// round), so the forward sonar covers the goal's surroundings, where an
    /// obstacle drifting in from the side would otherwise go unseen; m,
    /// 0 = off. Followers copy the leader's attitude, so they sweep too.
    pub scan_distance: f64,
    /// Over this first path length after the start the leader sweeps its
    /// heading too (half-width `scan_amplitude_deg`), so the formation
    /// looks at the sides of its first stretch, where an obstacle close
    /// beside the start would otherwise never enter a forward cone; m,
    /// 0 = off.
    pub scan_departure_distance: f64,
    /// The leader also sweeps (half-width `scan_amplitude_deg`) while one of
    /// its tracks is lost beyond the cap — its uncertainty, grown without
    /// `track_inflation_max`, exceeds that cap — and that uncapped zone
    /// reaches within this distance of it, m; 0 = off. The capped zone the
    /// constraint uses no longer bounds where such an obstacle is, so the
    /// formation looks round instead.
    pub scan_lost_distance: f64,
    /// Half-width of the sweep while moving, degrees.
    pub scan_amplitude_deg: f64,
    /// Half-width of the sweep while holding at the goal, degrees (180 =
    /// all round).
    pub scan_hold_amplitude_deg: f64,
    /// Peak yaw rate of the sweep, degrees per second (the yaw-rate limit of
    /// Table 5 is 20).
    pub scan_rate_deg: f64,
    /// While the reference moves faster than this fraction of the sway
    /// limit, the sweep's half-width is capped at asin(fraction · sway
    /// limit / speed), so the leader can look aside and still keep up with
    /// its reference (0: no cap). Default 0.5: with the leader's 0.8 m/s
    /// sway limit, ±23.6° at the nominal 1 m/s, ±14.9° at the 1.56 m/s of a
    /// lateral detour, the full half-width while holding at the goal.
    pub scan_sway_fraction: f64,
    /// Fastest change of the leader's reference displacement across the
    /// line (horizontally), m/s.
    pub detour_rate: f64,
    /// Fastest change of the displacement in depth, m/s. The forward sonar
    /// does not pitch with the hull: a climb or dive steeper than its
    /// vertical half-aperture (30°, a slope of 0.58 at the nominal 1 m/s)
    /// moves the formation into water no vehicle has looked at.
    pub detour_vertical_rate: f64,
    /// Static safety margin added to every obstacle danger zone, m.
    pub obstacle_margin: f64,
    /// Static safety margin added to the vehicle danger zone, m.
    pub vehicle_margin: f64,
    /// Deceleration assumed for the braking margin, m/s²: a predicted point
    /// closing on a danger zone at speed v must keep v²/(2 a) in reserve.
    pub braking_decel: f64,
    /// Width of the repulsive band outside an obstacle's (inflated) danger
    /// zone, m.
    pub obstacle_band: f64,
    /// Width of the repulsive band outside a vehicle's danger zone, m.
    pub vehicle_band: f64,
    /// Weight of the squared-hinge repulsion in the bands.
    pub barrier_weight: f64,
    /// Cost added per unit of danger-zone violation (and once for any
    /// violation): it dominates every other term, so feasible plans always
    /// win (the hard constraint).
    pub violation_penalty: f64,
    /// The controller plans within these fractions of each velocity limit of
    /// Table 5 (u, v, w, q, r), keeping a reserve for the plant's lag.
    pub velocity_limit_scale: [f64; 5],
    /// Weight of asking for velocities beyond the limits (Σ of the squared
    /// excess over the window).
    pub saturation_weight: f64,
    /// A track's uncertainty radius (added to its danger zone) grows at this
    /// speed while it is not seen, m/s: the paper's obstacles move at up to
    /// 0.3 m/s, so 0.3 bounds how far one can be from its last estimate.
    /// Tracks are reachable sets: a track not seen where the sonar looked is
    /// moved and shrunk to what the sonar did not cover (negative
    /// information), and the leader's detours clear the grown zone too.
    pub track_inflation_rate: f64,
    /// Cap on that growth, m.
    pub track_inflation_max: f64,
    /// Every vehicle passes the contacts its sonar returned this period to
    /// the others with its broadcast, and each adds its neighbours' contacts
    /// of the same instant to its own tracks (positive information only; the
    /// negative information stays its own sonar's). The paper shares no
    /// detections (Section 2), so an obstacle only one vehicle's cone covers
    /// stays unknown to the rest; see `docs/method.md`.
    pub share_contacts: bool,
    /// A track not seen for this long is dropped, s …
    pub track_timeout: f64,
    /// ... unless its surface is nearer than this, m.
    pub track_drop_distance: f64,
    /// Largest obstacle speed the tracker believes, m/s.
    pub track_max_speed: f64,
    /// Association gate: a contact belongs to a track when its centre is
    /// within max(this, half the radius) of the track's prediction, m.
    pub track_gate: f64,
    /// α-β tracker gains (position, velocity).
    pub track_gains: [f64; 2],
    /// A track's velocity is the least-squares slope of its own contacts
    /// over this last stretch of time, s (kept as up to eight points spaced
    /// evenly over it; after a longer gap, the newest point before it is
    /// used too, up to three times this old); 0 = the α-β velocity only.
    pub track_velocity_window: f64,
    /// ... when those contacts span at least this, s (before, the α-β
    /// velocity). The simulated sonar reports exact centres, so two
    /// consecutive scans suffice; a noisy sonar wants a longer span.
    pub track_velocity_min_span: f64,
    /// A broadcast older than this is stale, s: its sender is avoided with a
    /// grown margin, and a follower whose leader is stale holds station.
    pub broadcast_max_age: f64,
    /// Speed used to grow a stale neighbour's danger zone, m/s.
    pub stale_inflation_rate: f64,
    /// Worker threads of a formation step (1 = sequential; results are
    /// identical for every value).
    pub threads: usize,
}

impl Default for ControlConfig {
    fn default() -> Self {
        ControlConfig {
            lambda: [0.368, 0.01, 0.4, 0.02, 0.001],
            wp: [1.0, 1.0, 1.0],
            q: [50.0, 50.0, 50.0, 2000.0, 2000.0],
            attitude_weight: [2000.0, 500.0],
            r: [1.0; 5],
            g1: 0.0005,
            g2: 0.005,
            epsilon: 1e-6,
            window: WindowMode::Adaptive,
            fixed_window: 1,
            p_max: 6,
            window_rounding: WindowRounding::Ceil,
            feedback: true,
            k: [0.8, 1.0, 0.8, 0.5],
            alpha: 0.7,
            switch_ab: [5.0, 10.0],
            feedback_max: 1.0,
            nominal_speed: 1.0,
            max_reference_lead: 10.0,
            detour_clearance: 10.0,
            detour_ramp: 60.0,
            detour_lateral_cost: 1.0,
            detour_vertical_cost: 4.0,
            detour_footprint: true,
            heading_lookahead: 40.0,
            scan_distance: 100.0,
            scan_departure_distance: 80.0,
            scan_lost_distance: 80.0,
            scan_amplitude_deg: 45.0,
            scan_hold_amplitude_deg: 180.0,
            scan_rate_deg: 6.0,
            scan_sway_fraction: 0.5,
            detour_rate: 1.2,
            detour_vertical_rate: 0.5,
            obstacle_margin: 3.0,
            vehicle_margin: 2.0,
            braking_decel: 0.2,
            obstacle_band: 10.0,
            vehicle_band: 5.0,
            barrier_weight: 5.0,
            violation_penalty: 1.0e6,
            velocity_limit_scale: [1.0, 0.75, 1.0, 1.0, 1.0],
            saturation_weight: 100.0,
            track_inflation_rate: 0.3,
            track_inflation_max: 15.0,
            share_contacts: true,
            track_timeout: 120.0,
            track_drop_distance: 150.0,
            track_max_speed: 1.0,
            track_gate: 5.0,
            track_gains: [0.5, 0.1],
            track_velocity_window: 20.0,
            track_velocity_min_span: 0.4,
            broadcast_max_age: 5.0,
            stale_inflation_rate: 2.5,
            threads: 1,
        }
    }
}

impl ControlConfig {
    /// Check the values.
    ///
    /// # Errors
    /// The first invalid field.
    pub fn validate(&self) -> Result<()> {
        for (i, v) in self.lambda.iter().enumerate() {
            v.non_negative(&format!("controller.lambda[{i}]"))?;
        }
        for (i, v) in self.wp.iter().enumerate() {
            v.non_negative(&format!("controller.wp[{i}]"))?;
        }
        for (i, v) in self.q.iter().enumerate() {
            v.non_negative(&format!("controller.q[{i}]"))?;
        }
        for (i, v) in self.attitude_weight.iter().enumerate() {
            v.non_negative(&format!("controller.attitude_weight[{i}]"))?;
        }
        for (i, v) in self.r.iter().enumerate() {
            v.non_negative(&format!("controller.r[{i}]"))?;
        }
        self.g1.positive("controller.g1")?;
        self.g2.positive("controller.g2")?;
        self.epsilon.positive("controller.epsilon")?;
        if self.p_max == 0 || self.p_max > MAX_WINDOW {
            return Err(Error::config(
                "controller.p_max",
                format!("must lie in 1..={MAX_WINDOW}, got {}", self.p_max),
            ));
        }
        if self.fixed_window == 0 || self.fixed_window > MAX_WINDOW {
            return Err(Error::config(
                "controller.fixed_window",
                format!("must lie in 1..={MAX_WINDOW}, got {}", self.fixed_window),
            ));
        }
        for (i, v) in self.k.iter().enumerate() {
            v.non_negative(&format!("controller.k[{i}]"))?;
        }
        if self.k[3] > 1.0 {
            return Err(Error::config("controller.k[3]", "must lie in [0, 1]"));
        }
        self.alpha.positive("controller.alpha")?;
        self.switch_ab[0].positive("controller.switch_ab[0]")?;
        self.switch_ab[1].positive("controller.switch_ab[1]")?;
        self.feedback_max.non_negative("controller.feedback_max")?;
        self.nominal_speed.positive("controller.nominal_speed")?;
        self.max_reference_lead
            .positive("controller.max_reference_lead")?;
        self.heading_lookahead
            .non_negative("controller.heading_lookahead")?;
        self.detour_clearance
            .non_negative("controller.detour_clearance")?;
        self.detour_ramp.positive("controller.detour_ramp")?;
        self.detour_lateral_cost
            .positive("controller.detour_lateral_cost")?;
        self.detour_vertical_cost
            .positive("controller.detour_vertical_cost")?;
        self.detour_rate.positive("controller.detour_rate")?;
        self.detour_vertical_rate
            .positive("controller.detour_vertical_rate")?;
        self.obstacle_margin
            .non_negative("controller.obstacle_margin")?;
        self.vehicle_margin
            .non_negative("controller.vehicle_margin")?;
        self.braking_decel.positive("controller.braking_decel")?;
        self.obstacle_band.positive("controller.obstacle_band")?;
        self.vehicle_band.positive("controller.vehicle_band")?;
        self.barrier_weight
            .non_negative("controller.barrier_weight")?;
        self.violation_penalty
            .positive("controller.violation_penalty")?;
        self.saturation_weight
            .non_negative("controller.saturation_weight")?;
        for (i, v) in self.velocity_limit_scale.iter().enumerate() {
            let f = format!("controller.velocity_limit_scale[{i}]");
            v.positive(&f)?;
            if *v > 1.0 {
                return Err(Error::config(f, "must lie in (0, 1]"));
            }
        }
        self.scan_distance
            .non_negative("controller.scan_distance")?;
        self.scan_departure_distance
            .non_negative("controller.scan_departure_distance")?;
        self.scan_lost_distance
            .non_negative("controller.scan_lost_distance")?;
        for (v, f) in [
            (self.scan_amplitude_deg, "controller.scan_amplitude_deg"),
            (
                self.scan_hold_amplitude_deg,
                "controller.scan_hold_amplitude_deg",
            ),
        ] {
            v.non_negative(f)?;
            if v > 180.0 {
                return Err(Error::config(f, "must lie in [0, 180]"));
            }
        }
        self.scan_rate_deg.positive("controller.scan_rate_deg")?;
        self.scan_sway_fraction
            .non_negative("controller.scan_sway_fraction")?;
        self.track_inflation_rate
            .non_negative("controller.track_inflation_rate")?;
        self.track_inflation_max
            .non_negative("controller.track_inflation_max")?;
        self.track_timeout.positive("controller.track_timeout")?;
        self.track_max_speed
            .positive("controller.track_max_speed")?;
        self.track_drop_distance
            .non_negative("controller.track_drop_distance")?;
        self.track_gate.positive("controller.track_gate")?;
        self.track_velocity_window
            .non_negative("controller.track_velocity_window")?;
        self.track_velocity_min_span
            .non_negative("controller.track_velocity_min_span")?;
        for (i, v) in self.track_gains.iter().enumerate() {
            v.non_negative(&format!("controller.track_gains[{i}]"))?;
            if *v > 1.0 {
                return Err(Error::config(
                    format!("controller.track_gains[{i}]"),
                    "must lie in [0, 1]",
                ));
            }
        }
        self.broadcast_max_age
            .positive("controller.broadcast_max_age")?;
        self.stale_inflation_rate
            .non_negative("controller.stale_inflation_rate")?;
        if self.threads == 0 {
            return Err(Error::config("controller.threads", "must be at least 1"));
        }
        Ok(())
    }

    /// The window length used when no obstacle is near, or always with a fixed
    /// window.
    pub fn base_window(&self) -> usize {
        match self.window {
            WindowMode::Adaptive => 1,
            WindowMode::Fixed => self.fixed_window,
        }
    }
}
