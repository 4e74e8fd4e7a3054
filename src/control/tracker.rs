//! Obstacle tracks of one vehicle (`docs/method.md` §7): each vehicle knows
//! only what its own sonar saw. Contacts carry no identity; they are
//! associated with the nearest predicted track inside a gate, and each
//! track's velocity is estimated by the least-squares slope of its recent
//! contacts (an α-β filter, constant-velocity model, until they span enough
//! time). Tracks out of view are predicted forward, their danger zone grows
//! with the time since they were last seen (the obstacle may have
//! manoeuvred), and they are dropped after a timeout.

use crate::config::ControlConfig;
use crate::geom::dist;

/// One sonar contact as the controller sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    /// Centre of the obstacle, earth frame, m.
    pub position: [f64; 3],
    /// Radius, m.
    pub radius: f64,
}

impl Observation {
    /// Whether the contact can be used: a finite centre and a finite radius > 0.
    pub fn is_valid(&self) -> bool {
        self.position.iter().all(|v| v.is_finite()) && self.radius.is_finite() && self.radius > 0.0
    }
}

/// A tracked obstacle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Track {
    /// Track number (unique per vehicle, in order of first detection).
    pub id: u32,
    /// Estimated centre at `time`, m.
    pub position: [f64; 3],
    /// Estimated velocity, m/s.
    pub velocity: [f64; 3],
    /// Radius, m.
    pub radius: f64,
    /// Time of the estimate, s.
    pub time: f64,
    /// Time the obstacle was last seen, s.
    pub last_seen: f64,
    /// Number of associated contacts.
    pub hits: u32,
    /// Radius of the region around the predicted centre where the obstacle
    /// may be, at `uncertainty_time`, m (0 when just seen).
    pub uncertainty: f64,
    /// Time of `uncertainty`, s.
    pub uncertainty_time: f64,
    /// Contacts kept for the velocity fit: (t, x, y, z), oldest first.
    history: [[f64; 4]; HISTORY],
    /// Number of valid entries of `history`.
    history_len: usize,
}

/// Contacts a track keeps for its velocity fit.
const HISTORY: usize = 8;

/// A contact whose radius is within this fraction of a track's (of the
/// larger of the two) may re-acquire that track anywhere in its uncapped
/// uncertainty ball (the association gate of [`Tracker::update_with_view`]).
const RADIUS_TOLERANCE: f64 = 0.2;

/// A contact this long after the track's last one re-acquires it: its
/// position is taken as measured (the prediction across the gap, or where
/// negative information moved the track, is not blended in) and no α-β
/// velocity is formed from the jump, s.
const REACQUIRE_GAP: f64 = 2.0;

impl Track {
    /// The uncertainty radius at time `t`: it grows at `rate` m/s (the
    /// fastest the obstacle may move off its predicted course), capped at
    /// `max`.
    pub fn uncertainty_at(&self, t: f64, rate: f64, max: f64) -> f64 {
        (self.uncertainty + rate * (t - self.uncertainty_time).max(0.0)).min(max)
    }

    /// Keep the contact at `p`, time `t`, for the velocity fit. The newest
    /// kept contact is provisional: the new one replaces it while it lies
    /// less than `window / (HISTORY − 1)` after the one before, otherwise
    /// it stays and the new one is added (the oldest dropped when full).
    fn remember(&mut self, t: f64, p: [f64; 3], window: f64) {
        let spacing = window / (HISTORY - 1) as f64;
        let n = self.history_len;
        let entry = [t, p[0], p[1], p[2]];
        if n >= 2 && self.history[n - 1][0] - self.history[n - 2][0] < spacing {
            self.history[n - 1] = entry;
        } else if n < HISTORY {
            self.history[n] = entry;
            self.history_len = n + 1;
        } else {
            self.history.copy_within(1.., 0);
            self.history[HISTORY - 1] = entry;
        }
    }

    /// The least-squares velocity of the kept contacts at most `window` old
    /// at `t` (and, if that leaves one, the newest older one up to three
    /// windows old), when they span at least `min_span`.
    fn fitted_velocity(&self, t: f64, window: f64, min_span: f64) -> Option<[f64; 3]> {
        let pts = &self.history[..self.history_len];
        let mut first = pts.iter().position(|h| t - h[0] <= window)?;
        if pts.len() - first < 2 && first > 0 && t - pts[first - 1][0] <= 3.0 * window {
            first -= 1;
        }
        let pts = &pts[first..];
        let span = pts.last()?[0] - pts[0][0];
        if pts.len() < 2 || span < min_span.max(1e-9) {
            return None;
        }
        let n = pts.len() as f64;
        let tm = pts.iter().map(|h| h[0]).sum::<f64>() / n;
        let stt: f64 = pts.iter().map(|h| (h[0] - tm) * (h[0] - tm)).sum();
        let mut v = [0.0; 3];
        for (d, vd) in v.iter_mut().enumerate() {
            let xm = pts.iter().map(|h| h[d + 1]).sum::<f64>() / n;
            *vd = pts
                .iter()
                .map(|h| (h[0] - tm) * (h[d + 1] - xm))
                .sum::<f64>()
                / stt;
        }
        Some(v)
    }

    /// Predicted centre at time `t`.
    pub fn predict(&self, t: f64) -> [f64; 3] {
        let dt = t - self.time;
        [
            self.position[0] + self.velocity[0] * dt,
            self.position[1] + self.velocity[1] * dt,
            self.position[2] + self.velocity[2] * dt,
        ]
    }
}

/// The tracks of one vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct Tracker {
    tracks: Vec<Track>,
    next_id: u32,
    gate: f64,
    gains: [f64; 2],
    max_speed: f64,
    timeout: f64,
    drop_distance: f64,
    rate: f64,
    max_uncertainty: f64,
    velocity_window: f64,
    velocity_min_span: f64,
    used: Vec<bool>,
}

/// What the vehicle's own sonar covers this scan, for negative information:
/// an obstacle the sonar would have seen at its predicted place, but did
/// not, is not there.
#[derive(Debug, Clone, Copy)]
pub struct View<'a> {
    /// The sonar's geometry (the same model as the plant's).
    pub sonar: &'a crate::plant::sonar::Sonar,
    /// Direction the cone points in, rad: the vehicle's heading plus the
    /// angle of a panning head ([`crate::plant::sonar::Sonar::look`]).
    pub psi: f64,
}

/// Unit directions (the 26 neighbours of a cube's centre) and radial layers
/// sampling a ball for the negative-information update.
const SAMPLE_LAYERS: [f64; 3] = [1.0 / 3.0, 2.0 / 3.0, 1.0];

impl Tracker {
    /// An empty tracker with the settings of `cfg`.
    pub fn new(cfg: &ControlConfig) -> Self {
        Tracker {
            tracks: Vec::with_capacity(16),
            next_id: 0,
            gate: cfg.track_gate,
            gains: cfg.track_gains,
            max_speed: cfg.track_max_speed,
            timeout: cfg.track_timeout,
            drop_distance: cfg.track_drop_distance,
            rate: cfg.track_inflation_rate,
            max_uncertainty: cfg.track_inflation_max,
            velocity_window: cfg.track_velocity_window,
            velocity_min_span: cfg.track_velocity_min_span,
            used: Vec::with_capacity(16),
        }
    }

    /// The current tracks.
    pub fn tracks(&self) -> &[Track] {
        &self.tracks
    }

    /// The uncertainty radius of `track` at time `t` with this tracker's
    /// growth rate and cap (`track_inflation_rate`, `track_inflation_max`).
    pub fn uncertainty(&self, track: &Track, t: f64) -> f64 {
        track.uncertainty_at(t, self.rate, self.max_uncertainty)
    }

    /// The uncertainty radius of `track` at time `t` without the cap: how
    /// far the obstacle may have moved off its prediction at
    /// `track_inflation_rate`.
    pub fn uncapped_uncertainty(&self, track: &Track, t: f64) -> f64 {
        track.uncertainty_at(t, self.rate, f64::INFINITY)
    }

    /// The cap on the uncertainty radius (`track_inflation_max`), m.
    pub fn max_uncertainty(&self) -> f64 {
        self.max_uncertainty
    }

    /// Incorporate the contacts seen at time `t` by a vehicle at `own`
    /// (non-finite contacts are ignored). A track is dropped once it has not
    /// been seen for `track_timeout` *and* its predicted sphere is more than
    /// `track_drop_distance` away.
    pub fn update(&mut self, t: f64, own: [f64; 3], contacts: &[Observation]) {
        self.update_with_view(t, own, None, contacts);
    }

    /// As [`Tracker::update`]; with a `view`, every track not seen this scan
    /// is also checked against what the sonar covered: the part of its
    /// uncertainty ball where the obstacle would have been detected is
    /// removed, and the track's centre and uncertainty become the (sampled)
    /// ball around what is left, grown by a quarter of the old radius for the
    /// sampling's gaps. Nothing changes when every sample remains or none
    /// does.
    pub fn update_with_view(
        &mut self,
        t: f64,
        own: [f64; 3],
        view: Option<View<'_>>,
        contacts: &[Observation],
    ) {
        let [ga, gb] = self.gains;
        self.used.clear();
        self.used.resize(self.tracks.len(), false);
        for c in contacts {
            if !c.is_valid() {
                continue;
            }
            // the nearest unused track inside its gate: the fixed gate,
            // widened for a track of about the contact's size by how far
            // that obstacle may have moved off its prediction since it was
            // last pinned down (the uncapped uncertainty), so a lost
            // obstacle found again re-acquires its track instead of
            // leaving a ghost beside a new one
            let mut best: Option<(usize, f64)> = None;
            for (k, tr) in self.tracks.iter().enumerate() {
                if self.used[k] {
                    continue;
                }
                let p = tr.predict(t);
                let d = dist(p, c.position);
                let size = tr.radius.max(c.radius);
                let mut gate = self.gate.max(0.5 * size);
                if (tr.radius - c.radius).abs() <= RADIUS_TOLERANCE * size {
                    gate += self.uncapped_uncertainty(tr, t);
                }
                if d <= gate && best.is_none_or(|(_, bd)| d < bd) {
                    best = Some((k, d));
                }
            }
            match best {
                Some((k, _)) => {
                    self.used[k] = true;
                    let (window, min_span) = (self.velocity_window, self.velocity_min_span);
                    let max_speed = self.max_speed;
                    let tr = &mut self.tracks[k];
                    let dt = t - tr.time;
                    let reacquired = t - tr.last_seen > REACQUIRE_GAP;
                    let p = tr.predict(t);
                    let mut v = tr.velocity;
                    for d in 0..3 {
                        let res = c.position[d] - p[d];
                        if reacquired {
                            tr.position[d] = c.position[d];
                        } else {
                            tr.position[d] = p[d] + ga * res;
                            if dt > 1e-9 {
                                v[d] += gb * res / dt;
                            }
                        }
                    }
                    if window > 0.0 {
                        tr.remember(t, c.position, window);
                        if let Some(fit) = tr.fitted_velocity(t, window, min_span) {
                            v = fit;
                        }
                    }
                    let s = norm(v);
                    if s > max_speed {
                        for x in &mut v {
                            *x *= max_speed / s;
                        }
                    }
                    tr.velocity = v;
                    tr.radius = 0.8 * tr.radius + 0.2 * c.radius;
                    tr.radius = tr.radius.max(c.radius);
                    tr.time = t;
                    tr.last_seen = t;
                    tr.hits += 1;
                    tr.uncertainty = 0.0;
                    tr.uncertainty_time = t;
                }
                None => {
                    self.tracks.push(Track {
                        id: self.next_id,
                        position: c.position,
                        velocity: [0.0; 3],
                        radius: c.radius,
                        time: t,
                        last_seen: t,
                        hits: 1,
                        uncertainty: 0.0,
                        uncertainty_time: t,
                        history: [[t, c.position[0], c.position[1], c.position[2]]; HISTORY],
                        history_len: 1,
                    });
                    self.next_id += 1;
                    self.used.push(true);
                }
            }
        }
        if let Some(v) = view {
            for k in 0..self.tracks.len() {
                if !self.used[k] {
                    self.clear_unseen(k, t, own, v);
                }
            }
        }
        let (timeout, far) = (self.timeout, self.drop_distance);
        self.tracks.retain(|tr| {
            t - tr.last_seen <= timeout || dist(tr.predict(t), own) - tr.radius <= far
        });
    }
}

impl Tracker {
    fn clear_unseen(&mut self, k: usize, t: f64, own: [f64; 3], v: View<'_>) {
        let (rate, max) = (self.rate, self.max_uncertainty);
        let tr = &mut self.tracks[k];
        let c = tr.predict(t);
        let u = tr.uncertainty_at(t, rate, max);
        let seen = |p: [f64; 3]| {
            let m = crate::plant::sonar::Sonar::heading_frame(own, v.psi, p);
            v.sonar.sees_sphere(m, tr.radius)
        };
        let mut n = 0usize;
        let mut kept = 0usize;
        let mut sum = [0.0; 3];
        let mut pts = [[0.0; 3]; 1 + 26 * SAMPLE_LAYERS.len()];
        let mut consider = |p: [f64; 3]| {
            n += 1;
            if !seen(p) {
                pts[kept] = p;
                kept += 1;
                for d in 0..3 {
                    sum[d] += p[d];
                }
            }
        };
        consider(c);
        if u > 1e-9 {
            for dx in -1i32..=1 {
                for dy in -1i32..=1 {
                    for dz in -1i32..=1 {
                        if dx == 0 && dy == 0 && dz == 0 {
                            continue;
                        }
                        let d = [dx as f64, dy as f64, dz as f64];
                        let l = norm(d);
                        for r in SAMPLE_LAYERS {
                            consider([
                                c[0] + u * r * d[0] / l,
                                c[1] + u * r * d[1] / l,
                                c[2] + u * r * d[2] / l,
                            ]);
                        }
                    }
                }
            }
        }
        if kept == 0 || kept == n {
            return;
        }
        let nc = [
            sum[0] / kept as f64,
            sum[1] / kept as f64,
            sum[2] / kept as f64,
        ];
        let spread = pts[..kept]
            .iter()
            .map(|p| dist(*p, nc))
            .fold(0.0f64, f64::max);
        let nu = spread + 0.25 * u;
        if nu >= u {
            return;
        }
        tr.position = nc;
        tr.time = t;
        tr.uncertainty = nu;
        tr.uncertainty_time = t;
    }
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn estimates_velocity_and_keeps_identity() {
        let cfg = ControlConfig::default();
        let mut tr = Tracker::new(&cfg);
        for k in 0..200 {
            let t = k as f64 * 0.5;
            let a = Observation {
                position: [80.0 + 0.2 * t, 0.1 * t, -100.0],
                radius: 15.0,
            };
            let b = Observation {
                position: [120.0, 60.0 - 0.1 * t, -80.0],
                radius: 30.0,
            };
            let obs = if k % 2 == 0 { vec![a, b] } else { vec![b, a] };
            tr.update(t, [0.0; 3], &obs);
        }
        assert_eq!(tr.tracks().len(), 2);
        let t0 = &tr.tracks()[0];
        assert!((t0.velocity[0] - 0.2).abs() < 0.01, "{:?}", t0.velocity);
        assert!((t0.velocity[1] - 0.1).abs() < 0.01);
        let t1 = &tr.tracks()[1];
        assert!((t1.velocity[1] + 0.1).abs() < 0.01);
    }

    fn moving(t: f64) -> Observation {
        Observation {
            position: [100.0 + 0.2 * t, 20.0 - 0.1 * t, -100.0 + 0.01 * t],
            radius: 10.0,
        }
    }

    #[test]
    fn velocity_is_the_slope_of_the_recent_contacts() {
        let cfg = ControlConfig::default();
        let mut fit = Tracker::new(&cfg);
        // 8 s of contacts every 0.5 s
        for k in 0..=16 {
            let t = k as f64 * 0.5;
            fit.update(t, [0.0; 3], &[moving(t)]);
        }
        let v = fit.tracks()[0].velocity;
        for (d, want) in [0.2, -0.1, 0.01].into_iter().enumerate() {
            assert!((v[d] - want).abs() < 1e-9, "{v:?}");
        }
    }

    #[test]
    fn a_lost_obstacle_found_off_its_prediction_reacquires_its_track() {
        let cfg = ControlConfig::default();
        let still = |p: [f64; 3], radius: f64| Observation {
            position: p,
            radius,
        };
        let seen_for_4s = || {
            let mut tr = Tracker::new(&cfg);
            for k in 0..=8 {
                tr.update(
                    k as f64 * 0.5,
                    [0.0; 3],
                    &[still([100.0, 0.0, -100.0], 10.0)],
                );
            }
            for k in 9..=100 {
                tr.update(k as f64 * 0.5, [0.0; 3], &[]);
            }
            tr
        };
        // 46.5 s unseen: it may be 0.3 m/s × 46.5 s = 13.95 m off; found 12 m
        // away (beyond the fixed 5 m gate) with its radius: the same track
        let mut tr = seen_for_4s();
        let uncapped = tr.uncapped_uncertainty(&tr.tracks()[0], 50.5);
        assert!((uncapped - 13.95).abs() < 1e-9, "{uncapped}");
        tr.update(50.5, [0.0; 3], &[still([100.0, 12.0, -100.0], 10.5)]);
        assert_eq!(tr.tracks().len(), 1);
        assert_eq!(tr.tracks()[0].id, 0);
        assert_eq!(tr.tracks()[0].position, [100.0, 12.0, -100.0]);
        // one of another size there is another obstacle
        let mut tr = seen_for_4s();
        tr.update(50.5, [0.0; 3], &[still([100.0, 12.0, -100.0], 20.0)]);
        assert_eq!(tr.tracks().len(), 2);
        // and one farther than it can have moved is another obstacle too
        let mut tr = seen_for_4s();
        tr.update(50.5, [0.0; 3], &[still([100.0, 20.0, -100.0], 10.0)]);
        assert_eq!(tr.tracks().len(), 2);
    }

    #[test]
    fn a_reacquired_track_takes_the_contact_and_the_velocity_across_the_gap() {
        let cfg = ControlConfig::default();
        let mut tr = Tracker::new(&cfg);
        for k in 0..=8 {
            let t = k as f64 * 0.5;
            tr.update(t, [0.0; 3], &[moving(t)]);
        }
        // 4 s of contacts, then out of view for 30 s
        for k in 9..68 {
            tr.update(k as f64 * 0.5, [0.0; 3], &[]);
        }
        tr.update(34.0, [0.0; 3], &[moving(34.0)]);
        let k = tr.tracks()[0];
        assert_eq!(k.position, moving(34.0).position);
        for (d, want) in [0.2, -0.1, 0.01].into_iter().enumerate() {
            assert!((k.velocity[d] - want).abs() < 1e-9, "{:?}", k.velocity);
        }
        assert_eq!(k.uncertainty_at(34.0, 1.0, 100.0), 0.0);
    }

    #[test]
    fn drops_old_tracks_and_ignores_nan() {
        let cfg = ControlConfig::default();
        let mut tr = Tracker::new(&cfg);
        tr.update(
            0.0,
            [0.0; 3],
            &[Observation {
                position: [1.0, 2.0, 3.0],
                radius: 1.0,
            }],
        );
        tr.update(
            1.0,
            [0.0; 3],
            &[Observation {
                position: [f64::NAN, 2.0, 3.0],
                radius: 1.0,
            }],
        );
        assert_eq!(tr.tracks().len(), 1);
        tr.update(cfg.track_timeout + 1.0, [0.0; 3], &[]);
        assert_eq!(tr.tracks().len(), 1, "kept while near");
        tr.update(cfg.track_timeout + 2.0, [1000.0, 0.0, 0.0], &[]);
        assert!(tr.tracks().is_empty());
    }
    fn lost_track(cfg: &ControlConfig, at: [f64; 3]) -> Tracker {
        // seen once at t = 0, then not any more
        let mut tr = Tracker::new(cfg);
        tr.update(
            0.0,
            [0.0, 0.0, -100.0],
            &[Observation {
                position: at,
                radius: 10.0,
            }],
        );
        tr
    }

    #[test]
    fn uncertainty_grows_at_the_rate_and_resets_when_seen() {
        let cfg = ControlConfig::default();
        let mut tr = lost_track(&cfg, [100.0, 0.0, -100.0]);
        tr.update(30.0, [0.0, 0.0, -100.0], &[]);
        let k = tr.tracks()[0];
        let u = k.uncertainty_at(30.0, cfg.track_inflation_rate, cfg.track_inflation_max);
        assert!((u - 30.0 * cfg.track_inflation_rate).abs() < 1e-12, "{u}");
        assert_eq!(
            k.uncertainty_at(1e6, cfg.track_inflation_rate, cfg.track_inflation_max),
            cfg.track_inflation_max
        );
        tr.update(
            31.0,
            [0.0, 0.0, -100.0],
            &[Observation {
                position: [101.0, 0.0, -100.0],
                radius: 10.0,
            }],
        );
        let k = tr.tracks()[0];
        assert_eq!(
            k.uncertainty_at(31.0, cfg.track_inflation_rate, cfg.track_inflation_max),
            0.0
        );
    }

    #[test]
    fn a_track_missing_where_the_sonar_looks_is_moved_and_shrunk() {
        let cfg = ControlConfig::default();
        let sonar = crate::plant::sonar::Sonar::new(&crate::config::SonarConfig::default());
        let own = [0.0, 0.0, -100.0];
        let (rate, max) = (cfg.track_inflation_rate, cfg.track_inflation_max);
        let ahead = View {
            sonar: &sonar,
            psi: 0.0,
        };
        // 10 m off the cone's axis, 50 s unseen: of its 15 m ball only the
        // outermost sample lies outside what the sonar would have seen;
        // nothing detected, so the track becomes the ball around that sample
        let mut tr = lost_track(&cfg, [50.0, 10.0, -100.0]);
        tr.update_with_view(50.0, own, Some(ahead), &[]);
        let k = tr.tracks()[0];
        let u = k.uncertainty_at(50.0, rate, max);
        assert!(u < 50.0 * rate, "uncertainty {u} not reduced");
        assert!(k.predict(50.0)[1] > 10.0, "{:?}", k.predict(50.0));
        // looking the other way, the track is left alone
        let mut away = lost_track(&cfg, [50.0, 10.0, -100.0]);
        let behind = View {
            sonar: &sonar,
            psi: std::f64::consts::PI,
        };
        away.update_with_view(50.0, own, Some(behind), &[]);
        let k = away.tracks()[0];
        assert_eq!(k.predict(50.0), [50.0, 10.0, -100.0]);
        assert!((k.uncertainty_at(50.0, rate, max) - 50.0 * rate).abs() < 1e-12);
        // the whole ball in view and nothing there: the obstacle broke the
        // speed bound; the track is kept as it was (documented choice)
        let mut all = lost_track(&cfg, [100.0, 0.0, -100.0]);
        all.update_with_view(30.0, own, Some(ahead), &[]);
        let k = all.tracks()[0];
        assert_eq!(k.predict(30.0), [100.0, 0.0, -100.0]);
        assert!((k.uncertainty_at(30.0, rate, max) - 30.0 * rate).abs() < 1e-12);
    }
}
