//! The leader's reference around known obstacles.
//!
//! The paper's leader tracks the straight line to the goal (Section 5.1), and
//! its avoidance terms (J3) are too weak with its weights to bend the path
//! (SPEC §4). With a short window, a reference running straight through an
//! obstacle leaves the leader stalled at the front of the danger zone. So the
//! leader's reference is displaced around every tracked obstacle whose grown
//! danger zone (R_l + R_danger + margin + `detour_clearance`) crosses the
//! line: of the four ways round (down, up, right, left of the line) the one
//! with the smallest weighted displacement (`detour_lateral_cost`,
//! `detour_vertical_cost` per metre; each way grown by the formation's extent
//! on the obstacle's side when `detour_footprint` is on) that does not lead
//! into another known obstacle is chosen, and kept for that track
//! (hysteresis), and the displacement is blended in and out over
//! `detour_ramp` metres with a smoothstep.

/// One displacement of the reference.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Detour {
    /// Track the detour belongs to.
    pub track: u32,
    /// Along-path position of the obstacle, m.
    pub s_center: f64,
    /// Full displacement (earth frame), m.
    pub offset: [f64; 3],
    /// Half-length of the fully displaced part, m.
    pub half: f64,
}

/// An obstacle as the planner sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetourObstacle {
    /// Track id.
    pub track: u32,
    /// Centre, m.
    pub center: [f64; 3],
    /// Radius of the zone to clear (R_l + R_danger + margins), m.
    pub clear: f64,
}

/// Chooses and remembers the detours of the leader's reference.
#[derive(Debug, Clone, PartialEq)]
pub struct DetourPlanner {
    start: [f64; 3],
    dir: [f64; 3],
    lat: [f64; 3],
    vert: [f64; 3],
    ramp: f64,
    length: f64,
    costs: [f64; 2],
    footprint: [f64; 4],
    fade_slope: f64,
    choices: Vec<(u32, usize)>,
    detours: Vec<Detour>,
}

impl DetourPlanner {
    /// For the line of `length` m from `start` along unit vector `dir`,
    /// blending over `ramp` m. Within half a ramp of the line's end every
    /// detour fades out, so the reference always ends at the goal.
    pub fn new(start: [f64; 3], dir: [f64; 3], length: f64, ramp: f64) -> Self {
        Self::with_costs(start, dir, length, ramp, [1.5, 1.0], [0.0; 4])
    }

    /// As [`DetourPlanner::new`], with the cost per metre of a lateral and a
    /// vertical way round (`costs`), and the formation's extent about the
    /// leader (`footprint`: towards +lateral, −lateral, up, down, m): a way
    /// round that passes the obstacle on one side is grown by the extent of
    /// the formation on that side.
    pub fn with_costs(
        start: [f64; 3],
        dir: [f64; 3],
        length: f64,
        ramp: f64,
        costs: [f64; 2],
        footprint: [f64; 4],
    ) -> Self {
        let h = (dir[0] * dir[0] + dir[1] * dir[1]).sqrt();
        let lat = if h > 1e-9 {
            [-dir[1] / h, dir[0] / h, 0.0]
        } else {
            [0.0, 1.0, 0.0]
        };
        let c = [
            dir[1] * lat[2] - dir[2] * lat[1],
            dir[2] * lat[0] - dir[0] * lat[2],
            dir[0] * lat[1] - dir[1] * lat[0],
        ];
        let n = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt().max(1e-12);
        DetourPlanner {
            start,
            dir,
            lat,
            vert: [c[0] / n, c[1] / n, c[2] / n],
            ramp: ramp.max(1e-6),
            length,
            costs,
            footprint: footprint.map(|v| v.max(0.0)),
            fade_slope: f64::INFINITY,
            choices: Vec::with_capacity(16),
            detours: Vec::with_capacity(16),
        }
    }

    /// The formation's extent about the leader from the followers' earth-frame
    /// offsets: (towards +lateral, −lateral, up, down), each ≥ 0, m.
    pub fn footprint_of(&self, offsets: &[[f64; 3]]) -> [f64; 4] {
        let mut f = [0.0f64; 4];
        for o in offsets {
            let a = dot(*o, self.lat);
            let b = dot(*o, self.vert);
            f[0] = f[0].max(a);
            f[1] = f[1].max(-a);
            f[2] = f[2].max(b);
            f[3] = f[3].max(-b);
        }
        f
    }

    /// Set the formation's extent used to grow each way round (see
    /// [`DetourPlanner::with_costs`]).
    pub fn set_footprint(&mut self, footprint: [f64; 4]) {
        self.footprint = footprint.map(|v| v.max(0.0));
    }

    /// The steepest return to the line the leader can follow, as lateral
    /// metres per metre along it (its displacement rate over its nominal
    /// speed): near the goal the detours fade out over
    /// max(ramp/2, largest displacement / slope), so the reference does not
    /// reach the goal still displaced. ∞ (the default) fades over ramp/2.
    pub fn set_fade_slope(&mut self, slope: f64) {
        self.fade_slope = if slope > 0.0 { slope } else { f64::INFINITY };
    }

    /// The current detours.
    pub fn detours(&self) -> &[Detour] {
        &self.detours
    }

    /// Recompute the detours from the obstacles; `s_now` is the leader's
    /// progress along the line (obstacles well behind it are ignored).
    pub fn update(&mut self, s_now: f64, obstacles: &[DetourObstacle]) {
        self.detours.clear();
        for o in obstacles {
            let rel = sub(o.center, self.start);
            let s_c = dot(rel, self.dir);
            let a = dot(rel, self.lat);
            let b = dot(rel, self.vert);
            let rq = o.clear;
            if a * a + b * b >= rq * rq || s_c < s_now - rq - self.ramp {
                continue;
            }
            // the formation's part on the obstacle's side must clear it too:
            // passing below, the vehicles above the leader are nearest
            let [fl, fr, fu, fd] = self.footprint;
            let dv_lo = ((rq + fu).powi(2) - a * a).max(0.0).sqrt();
            let dv_hi = ((rq + fd).powi(2) - a * a).max(0.0).sqrt();
            let dl_lo = ((rq + fl).powi(2) - b * b).max(0.0).sqrt();
            let dl_hi = ((rq + fr).powi(2) - b * b).max(0.0).sqrt();
            // down, up, right, left
            let cands = [
                (0.0, b - dv_lo),
                (0.0, b + dv_hi),
                (a - dl_lo, 0.0),
                (a + dl_hi, 0.0),
            ];
            let prev = self
                .choices
                .iter()
                .find(|(id, _)| *id == o.track)
                .map(|(_, c)| *c);
            let mut best = (f64::INFINITY, 0usize);
            for (k, (pa, pb)) in cands.iter().enumerate() {
                // lateral ways round cost more: they break the formation's
                // horizontal shape, a vertical one moves it as a whole
                let mut score = self.costs[1] * pb.abs() + self.costs[0] * pa.abs();
                let x = [
                    self.start[0] + self.dir[0] * s_c + self.lat[0] * pa + self.vert[0] * pb,
                    self.start[1] + self.dir[1] * s_c + self.lat[1] * pa + self.vert[1] * pb,
                    self.start[2] + self.dir[2] * s_c + self.lat[2] * pa + self.vert[2] * pb,
                ];
                for q in obstacles {
                    let s_q = dot(sub(q.center, self.start), self.dir);
                    if q.track != o.track
                        && (s_q - s_c).abs() < q.clear
                        && norm(sub(x, q.center)) < q.clear
                    {
                        score += 1000.0;
                    }
                }
                if prev == Some(k) {
                    score -= 0.25 * rq;
                }
                if score < best.0 - 1e-9 {
                    best = (score, k);
                }
            }
            let k = best.1;
            match self.choices.iter_mut().find(|(id, _)| *id == o.track) {
                Some(c) => c.1 = k,
                None => self.choices.push((o.track, k)),
            }
            let (pa, pb) = cands[k];
            self.detours.push(Detour {
                track: o.track,
                s_center: s_c,
                offset: [
                    self.lat[0] * pa + self.vert[0] * pb,
                    self.lat[1] * pa + self.vert[1] * pb,
                    self.lat[2] * pa + self.vert[2] * pb,
                ],
                half: rq,
            });
        }
    }

    /// The displacement of the reference at along-path position `s`: per
    /// axis (lateral, vertical) the largest weighted displacement of any
    /// detour, so overlapping detours blend continuously.
    pub fn offset(&self, s: f64) -> [f64; 3] {
        let biggest = self
            .detours
            .iter()
            .map(|d| norm(d.offset))
            .fold(0.0f64, f64::max);
        let fade = (0.5 * self.ramp).max(biggest / self.fade_slope);
        let g = ((self.length - s) / fade).clamp(0.0, 1.0);
        let g = g * g * (3.0 - 2.0 * g);
        let (mut la, mut ve) = (0.0f64, 0.0f64);
        for d in &self.detours {
            let x = (s - d.s_center).abs();
            let w = if x <= d.half {
                1.0
            } else if x >= d.half + self.ramp {
                0.0
            } else {
                let u = 1.0 - (x - d.half) / self.ramp;
                u * u * (3.0 - 2.0 * u)
            };
            let a = dot(d.offset, self.lat) * w * g;
            let b = dot(d.offset, self.vert) * w * g;
            if a.abs() > la.abs() {
                la = a;
            }
            if b.abs() > ve.abs() {
                ve = b;
            }
        }
        [
            self.lat[0] * la + self.vert[0] * ve,
            self.lat[1] * la + self.vert[1] * ve,
            self.lat[2] * la + self.vert[2] * ve,
        ]
    }
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn goes_under_a_centred_obstacle_and_blends() {
        let mut p = DetourPlanner::new([0.0, 0.0, -100.0], [1.0, 0.0, 0.0], 1000.0, 50.0);
        let o = DetourObstacle {
            track: 0,
            center: [80.0, 0.0, -100.0],
            clear: 40.0,
        };
        p.update(0.0, &[o]);
        let d = p.offset(80.0);
        assert!((d[2] + 40.0).abs() < 1e-9, "{d:?}");
        assert_eq!(p.offset(80.0 + 40.0 + 50.0), [0.0; 3]);
        let mid = p.offset(80.0 - 40.0 - 25.0);
        assert!((mid[2] + 20.0).abs() < 1e-9, "{mid:?}");
        // an obstacle above the line: go down by the least amount
        let o2 = DetourObstacle {
            track: 1,
            center: [180.0, 0.0, -75.0],
            clear: 45.0,
        };
        p.update(0.0, &[o, o2]);
        let d = p.offset(180.0);
        assert!((d[2] - (25.0 - 45.0)).abs() < 1e-9, "{d:?}");
        // far off the line: nothing
        let o3 = DetourObstacle {
            track: 2,
            center: [120.0, 80.0, -100.0],
            clear: 45.0,
        };
        p.update(0.0, &[o3]);
        assert_eq!(p.offset(120.0), [0.0; 3]);
        // fades out at the end of the line
        let mut q = DetourPlanner::new([0.0, 0.0, -100.0], [1.0, 0.0, 0.0], 100.0, 50.0);
        q.update(0.0, &[o]);
        assert_eq!(q.offset(100.0), [0.0; 3]);
    }
    #[test]
    fn costs_choose_the_side_and_the_footprint_grows_the_way_round() {
        let o = DetourObstacle {
            track: 0,
            center: [80.0, 0.0, -100.0],
            clear: 40.0,
        };
        // vertical metres dear: the way round is lateral
        let mut p = DetourPlanner::with_costs(
            [0.0, 0.0, -100.0],
            [1.0, 0.0, 0.0],
            1000.0,
            50.0,
            [1.0, 4.0],
            [0.0; 4],
        );
        p.update(0.0, &[o]);
        let d = p.offset(80.0);
        assert!(
            d[2].abs() < 1e-9 && (d[1].abs() - 40.0).abs() < 1e-9,
            "{d:?}"
        );
        // the formation's 20 m on each side: the way round grows by 20 m
        let f = p.footprint_of(&[[-20.0, 20.0, 0.0], [-20.0, -20.0, 0.0], [0.0; 3]]);
        assert_eq!(f, [20.0, 20.0, 0.0, 0.0]);
        p.set_footprint(f);
        p.update(0.0, &[o]);
        let d = p.offset(80.0);
        assert!((d[1].abs() - 60.0).abs() < 1e-9, "{d:?}");
        // and the fade near the goal starts early enough for the return rate
        let mut q = DetourPlanner::with_costs(
            [0.0, 0.0, -100.0],
            [1.0, 0.0, 0.0],
            200.0,
            50.0,
            [1.0, 4.0],
            [0.0; 4],
        );
        q.set_fade_slope(0.5);
        let near = DetourObstacle {
            track: 1,
            center: [140.0, 0.0, -100.0],
            clear: 40.0,
        };
        q.update(0.0, &[near]);
        // fade length 40 / 0.5 = 80 m: at 40 m before the end, half faded
        let d = q.offset(160.0);
        assert!((d[1].abs() - 20.0).abs() < 1e-6, "{d:?}");
    }
}
