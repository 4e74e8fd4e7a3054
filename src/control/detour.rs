//! The leader's reference around known obstacles.
//!
//! The paper's leader tracks the straight line to the goal (Section 5.1), and
//! its avoidance terms (J3) are too weak with its weights to bend the path
//! (`docs/method.md` §4). With a short window, a reference running straight
//! through an obstacle leaves the leader stalled at the front of the danger
//! zone, and a choice of way round per obstacle cannot plan through clutter
//! (round one obstacle into the next, or two neighbours asking for opposite
//! sides). So the leader's reference is displaced by a profile planned
//! through all known zones at once, each grown (R_l + R_danger + margin +
//! `detour_clearance`): stations every 8 m along the line from the leader's
//! progress up to 160 m ahead, at each a lattice of lateral (±96 m) and
//! vertical (±32 m) offsets 4 m apart; from one station to the next the
//! offset moves by at most three grid steps laterally and two vertically
//! (slopes 1.5 and 1), except from the reference's current displacement to
//! the first station, which may move any distance (the displacement rates
//! `detour_rate` and `detour_vertical_rate` limit how fast the reference
//! makes it, so a late-seen zone can still be cleared). Dynamic programming
//! finds the profile of least cost: per metre of change and, weakly, per
//! metre of displacement held (both weighted by `detour_lateral_cost` /
//! `detour_vertical_cost`), a small pull towards the previous plan (so
//! near-equal sides do not flip), a return to the line at the goal, and a
//! large penalty (growing with depth) for a station whose formation
//! cross-section (the leader's offset grown by the formation's extent on
//! every side, `detour_footprint`, and behind it along the line) meets a
//! grown zone — a penalty, not a prohibition, so a plan always exists and
//! the least intrusion wins when every way is shut. The formation's extent
//! shrinks to the leader's point over the last `detour_ramp` metres, and the
//! goal's station carries no zone penalty, so the reference always ends at
//! the goal (the MPC's constraints keep the vehicles out of a zone that
//! covers it).
//!
//! The programme is skipped when its answer is known: with the reference
//! and the previous plan on the line and no grown zone meeting the line at
//! any station, every profile but the line's costs more than 0, so the plan
//! is the line itself (the same plan, bit for bit).

/// An obstacle as the planner sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetourObstacle {
    /// Centre, m.
    pub center: [f64; 3],
    /// Radius of the zone to clear (R_l + R_danger + margins), m.
    pub clear: f64,
}

/// Plans the displacement of the leader's reference (see the module
/// documentation) and remembers the plan.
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
    back: f64,
    plan: Vec<[f64; 3]>,
    prev_plan: Vec<[f64; 3]>,
    obs: Vec<[f64; 4]>,
    cost: Vec<f64>,
    from: Vec<u16>,
    node_cost: Vec<f64>,
    row_cost: Vec<f64>,
    row_from: Vec<u16>,
    /// Tests only: always run the dynamic programme (no shortcut).
    #[cfg(test)]
    full_programme: bool,
}

/// Lattice: distance between stations along the line, m.
const STATION: f64 = 8.0;
/// Lattice: stations planned beyond the first (160 m ahead).
const STATIONS: usize = 20;
/// Lattice: lateral grid step and half-count (±96 m).
const LAT_STEP: f64 = 4.0;
const LAT_N: i32 = 24;
/// Lattice: vertical grid step and half-count (±32 m).
const VERT_STEP: f64 = 4.0;
const VERT_N: i32 = 8;
/// Lattice: the most grid steps the offset moves from one station to the
/// next, laterally (a slope of 1.5) and vertically (1.0).
const LAT_MOVE: usize = 3;
const VERT_MOVE: usize = 2;
/// Lattice: cost per metre along the line of each metre of (weighted)
/// displacement held.
const HOLD_WEIGHT: f64 = 0.1;
/// Lattice: cost per station of each metre away from the previous plan.
const HYSTERESIS: f64 = 0.3;
/// Lattice: cost per metre of displacement left at the goal.
const GOAL_WEIGHT: f64 = 50.0;
/// Lattice: penalty of a station meeting a zone, and per metre of depth.
const BLOCKED: f64 = 1e5;
const BLOCKED_DEPTH: f64 = 1e3;

impl DetourPlanner {
    /// For the line of `length` m from `start` along unit vector `dir`, the
    /// formation's extent shrinking to the leader's point over the last
    /// `ramp` m, with the cost per metre of lateral and of vertical
    /// displacement (`costs`), and the formation's extent about the leader
    /// (`footprint`: towards +lateral, −lateral, up, down, m).
    pub fn new(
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
            back: 0.0,
            plan: Vec::with_capacity(STATIONS + 1),
            prev_plan: Vec::with_capacity(STATIONS + 1),
            obs: Vec::with_capacity(16),
            cost: Vec::new(),
            from: Vec::new(),
            node_cost: Vec::new(),
            row_cost: Vec::new(),
            row_from: Vec::new(),
            #[cfg(test)]
            full_programme: false,
        }
    }

    /// The unit vectors every displacement is made of: lateral
    /// (horizontal, perpendicular to the line) and vertical (perpendicular to
    /// the line and to the lateral one; upwards for a level line).
    pub fn axes(&self) -> [[f64; 3]; 2] {
        [self.lat, self.vert]
    }

    /// The formation's extent behind the leader along the line, m (a zone
    /// is checked against the whole formation's length).
    pub fn set_back_extent(&mut self, back: f64) {
        self.back = back.max(0.0);
    }

    /// The formation's extent behind the leader along the line from the
    /// followers' earth-frame offsets, m (≥ 0).
    pub fn back_extent_of(&self, offsets: &[[f64; 3]]) -> f64 {
        offsets
            .iter()
            .map(|o| -dot(*o, self.dir))
            .fold(0.0f64, f64::max)
    }

    /// The plan: (along-path position, lateral, vertical offset) per
    /// station, m (empty before the first update).
    pub fn plan(&self) -> &[[f64; 3]] {
        &self.plan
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

    /// Set the formation's extent about the leader (see
    /// [`DetourPlanner::new`]).
    pub fn set_footprint(&mut self, footprint: [f64; 4]) {
        self.footprint = footprint.map(|v| v.max(0.0));
    }

    /// Re-plan from the obstacles, starting at the reference's displacement
    /// at `s_now`, the leader's progress along the line (obstacles well
    /// behind it are ignored).
    pub fn update(&mut self, s_now: f64, obstacles: &[DetourObstacle]) {
        let current = self.offset(s_now);
        self.update_from(s_now, current, obstacles);
    }

    /// As [`DetourPlanner::update`], with the reference's current
    /// displacement `current` (earth frame), where the plan starts.
    pub fn update_from(&mut self, s_now: f64, current: [f64; 3], obstacles: &[DetourObstacle]) {
        self.update_plan(
            s_now,
            [dot(current, self.lat), dot(current, self.vert)],
            obstacles,
        );
    }

    /// The displacement of the reference at along-path position `s`: the
    /// plan's offsets, linear between stations and held beyond its ends.
    pub fn offset(&self, s: f64) -> [f64; 3] {
        let [a, b] = interpolate(&self.plan, s);
        [
            self.lat[0] * a + self.vert[0] * b,
            self.lat[1] * a + self.vert[1] * b,
            self.lat[2] * a + self.vert[2] * b,
        ]
    }

    /// Add to `node_cost` (one station's grid) the penalty of every grid
    /// point where the formation's cross-section at station `s`, the leader
    /// displaced by the point's offsets, meets a grown zone.
    ///
    /// Over the last `ramp` metres before the goal the formation's extent
    /// shrinks linearly to none: at the goal only the leader's own point
    /// counts (the followers end at their offsets round the goal, each
    /// keeping out of the zones by its own constraint), so a zone beside the
    /// goal does not hold the reference off it.
    fn stamp_zones(&mut self, s: f64) {
        let mut node_cost = std::mem::take(&mut self.node_cost);
        self.blocked_points(s, |n, penalty| node_cost[n] += penalty);
        self.node_cost = node_cost;
    }

    /// Whether a grown zone meets the formation's cross-section at station
    /// `s` with the leader on the line (the grid's centre point): the same
    /// test as [`DetourPlanner::stamp_zones`] makes for that point.
    fn blocks_the_line(&self, s: f64) -> bool {
        let centre = (LAT_N * (2 * VERT_N + 1) + VERT_N) as usize;
        let mut hit = false;
        self.blocked_points(s, |n, _| hit |= n == centre);
        hit
    }

    /// Every grid point `n` (index `i·(2·VERT_N + 1) + j`) of station `s`
    /// where the formation's cross-section meets a grown zone, with its
    /// penalty, once per zone.
    fn blocked_points(&self, s: f64, mut visit: impl FnMut(usize, f64)) {
        let shrink = ((self.length - s) / self.ramp).clamp(0.0, 1.0);
        let [fl, fr, fu, fd] = self.footprint.map(|f| f * shrink);
        let back = self.back * shrink;
        let nb = (2 * VERT_N + 1) as usize;
        let (lo, hi) = (s - back - 0.5 * STATION, s + 0.5 * STATION);
        for &[so, ao, bo, r] in &self.obs {
            let ds = if so < lo {
                lo - so
            } else if so > hi {
                so - hi
            } else {
                0.0
            };
            if ds >= r {
                continue;
            }
            let r2 = r * r - ds * ds;
            let rs = r2.sqrt();
            // grid points whose cross-section can reach the zone
            // (a grid step count, clamped just beyond the grid before the
            // cast, so a far or huge zone cannot overflow the index)
            let steps = |v: f64, n: i32| v.clamp(-f64::from(n) - 1.0, f64::from(n) + 1.0) as i32;
            let i_lo = (steps(((ao - rs - fl) / LAT_STEP).floor(), LAT_N) + LAT_N).max(0);
            let i_hi = (steps(((ao + rs + fr) / LAT_STEP).ceil(), LAT_N) + LAT_N).min(2 * LAT_N);
            let j_lo = (steps(((bo - rs - fu) / VERT_STEP).floor(), VERT_N) + VERT_N).max(0);
            let j_hi =
                (steps(((bo + rs + fd) / VERT_STEP).ceil(), VERT_N) + VERT_N).min(2 * VERT_N);
            for i in i_lo..=i_hi {
                let a = (i - LAT_N) as f64 * LAT_STEP;
                let da = (a - fr - ao).max(ao - (a + fl)).max(0.0);
                for j in j_lo..=j_hi {
                    let b = (j - VERT_N) as f64 * VERT_STEP;
                    let db = (b - fd - bo).max(bo - (b + fu)).max(0.0);
                    let d2 = da * da + db * db;
                    if d2 < r2 {
                        visit(
                            i as usize * nb + j as usize,
                            BLOCKED + BLOCKED_DEPTH * (rs - d2.sqrt()),
                        );
                    }
                }
            }
        }
    }

    fn update_plan(&mut self, s_now: f64, start: [f64; 2], obstacles: &[DetourObstacle]) {
        let (cl, cv) = (self.costs[0], self.costs[1]);
        let s0 = s_now.clamp(0.0, self.length);
        let ks = (((self.length - s0) / STATION).ceil() as usize).clamp(1, STATIONS);
        let stations = ks + 1;
        let length = self.length;
        let s_of = move |k: usize| (s0 + k as f64 * STATION).min(length);
        let reaches_goal = s0 + ks as f64 * STATION >= self.length;
        std::mem::swap(&mut self.plan, &mut self.prev_plan);
        self.plan.clear();
        self.obs.clear();
        for o in obstacles {
            let rel = sub(o.center, self.start);
            let (so, ao, bo) = (dot(rel, self.dir), dot(rel, self.lat), dot(rel, self.vert));
            if so + o.clear < s0 - self.back - STATION {
                continue;
            }
            self.obs.push([so, ao, bo, o.clear]);
        }
        let na = (2 * LAT_N + 1) as usize;
        let nb = (2 * VERT_N + 1) as usize;
        let nodes = na * nb;
        let grid_a = |i: usize| (i as i32 - LAT_N) as f64 * LAT_STEP;
        let grid_b = |j: usize| (j as i32 - VERT_N) as f64 * VERT_STEP;
        let [a_start, b_start] = start;
        // The reference and the previous plan on the line, and no zone
        // meeting the line at any station (the goal's station has no zone
        // penalty): every term of a profile's cost is ≥ 0, the profile along
        // the line costs exactly 0 and every other one more (cl, cv > 0), so
        // it is the plan the dynamic programme below would return, point
        // for point.
        #[cfg(test)]
        let shortcut = !self.full_programme;
        #[cfg(not(test))]
        let shortcut = true;
        let on_line = shortcut
            && a_start == 0.0
            && b_start == 0.0
            && cl > 0.0
            && cv > 0.0
            && self.prev_plan.iter().all(|p| p[1] == 0.0 && p[2] == 0.0)
            && (1..stations)
                .all(|k| (k + 1 == stations && reaches_goal) || !self.blocks_the_line(s_of(k)));
        if on_line {
            self.plan.push([s0, a_start, b_start]);
            for k in 1..stations {
                self.plan
                    .push([s_of(k), grid_a(LAT_N as usize), grid_b(VERT_N as usize)]);
            }
            return;
        }
        self.cost.clear();
        self.cost.resize(stations * nodes, f64::INFINITY);
        self.from.clear();
        self.from.resize(stations * nodes, 0);
        self.node_cost.resize(nodes, 0.0);
        self.row_cost.resize(nodes, f64::INFINITY);
        self.row_from.resize(nodes, 0);
        for k in 1..stations {
            let s = s_of(k);
            let ds = s - s_of(k - 1);
            let [pa, pb] = if self.prev_plan.is_empty() {
                [0.0, 0.0]
            } else {
                interpolate(&self.prev_plan, s)
            };
            let goal = k + 1 == stations && reaches_goal;
            for i in 0..na {
                let a = grid_a(i);
                for j in 0..nb {
                    let b = grid_b(j);
                    let held = cl * a.abs() + cv * b.abs();
                    let mut c = ds * HOLD_WEIGHT * held
                        + HYSTERESIS * (cl * (a - pa).abs() + cv * (b - pb).abs());
                    if goal {
                        c += GOAL_WEIGHT * held;
                    }
                    self.node_cost[i * nb + j] = c;
                }
            }
            // the goal itself is where the reference must end: the MPC's
            // constraints keep the vehicles out of a zone that covers it
            if !goal {
                self.stamp_zones(s);
            }
            if k == 1 {
                // from the current displacement, any move (the reference's
                // displacement rate limits how fast it is made)
                for i in 0..na {
                    for j in 0..nb {
                        let n = i * nb + j;
                        self.cost[nodes + n] = cl * (grid_a(i) - a_start).abs()
                            + cv * (grid_b(j) - b_start).abs()
                            + self.node_cost[n];
                    }
                }
                continue;
            }
            // min-plus over the moves, one axis at a time (the move's cost is
            // the sum of its lateral and vertical parts); per (i, j) the
            // candidates are tried in ascending order and a later one wins
            // only when strictly cheaper, so ties keep the first
            let prev = &self.cost[(k - 1) * nodes..k * nodes];
            for i in 0..na {
                let rc = &mut self.row_cost[i * nb..(i + 1) * nb];
                let ri = &mut self.row_from[i * nb..(i + 1) * nb];
                rc.fill(f64::INFINITY);
                ri.fill(0);
                let lo = i.saturating_sub(LAT_MOVE);
                for pi in lo..=(i + LAT_MOVE).min(na - 1) {
                    let w = cl * LAT_STEP * pi.abs_diff(i) as f64;
                    let src = &prev[pi * nb..(pi + 1) * nb];
                    for (j, ((&p, c), q)) in
                        src.iter().zip(rc.iter_mut()).zip(ri.iter_mut()).enumerate()
                    {
                        let v = p + w;
                        if v < *c {
                            *c = v;
                            *q = (pi * nb + j) as u16;
                        }
                    }
                }
            }
            let (cost, from) = (
                &mut self.cost[k * nodes..(k + 1) * nodes],
                &mut self.from[k * nodes..(k + 1) * nodes],
            );
            for i in 0..na {
                let rc = &self.row_cost[i * nb..(i + 1) * nb];
                let ri = &self.row_from[i * nb..(i + 1) * nb];
                let bc = &mut cost[i * nb..(i + 1) * nb];
                let bq = &mut from[i * nb..(i + 1) * nb];
                bc.fill(f64::INFINITY);
                bq.fill(0);
                // pj = j + δ, δ ascending: for every j its candidates pj in
                // ascending order
                for delta in -(VERT_MOVE as isize)..=VERT_MOVE as isize {
                    let w = cv * VERT_STEP * delta.unsigned_abs() as f64;
                    let j_lo = (-delta).max(0) as usize;
                    let j_hi = (nb as isize - delta).min(nb as isize) as usize;
                    for j in j_lo..j_hi {
                        let pj = (j as isize + delta) as usize;
                        let v = rc[pj] + w;
                        if v < bc[j] {
                            bc[j] = v;
                            bq[j] = ri[pj];
                        }
                    }
                }
                for (c, &nc) in bc.iter_mut().zip(&self.node_cost[i * nb..(i + 1) * nb]) {
                    *c += nc;
                }
            }
        }
        // back along the cheapest profile
        let lastc = &self.cost[(stations - 1) * nodes..];
        let mut n = (0..nodes)
            .min_by(|&x, &y| lastc[x].total_cmp(&lastc[y]))
            .unwrap_or(0);
        self.plan.resize(stations, [0.0; 3]);
        for k in (1..stations).rev() {
            self.plan[k] = [s_of(k), grid_a(n / nb), grid_b(n % nb)];
            n = self.from[k * nodes + n] as usize;
        }
        self.plan[0] = [s0, a_start, b_start];
    }
}

/// The (lateral, vertical) offset of a plan at `s` (linear between
/// stations, held beyond its ends; 0 for an empty plan).
fn interpolate(plan: &[[f64; 3]], s: f64) -> [f64; 2] {
    let (Some(first), Some(last)) = (plan.first(), plan.last()) else {
        return [0.0, 0.0];
    };
    if s >= last[0] {
        return [last[1], last[2]];
    }
    if s <= first[0] {
        return [first[1], first[2]];
    }
    for w in plan.windows(2) {
        let (p, q) = (w[0], w[1]);
        if s <= q[0] {
            let u = if q[0] > p[0] {
                (s - p[0]) / (q[0] - p[0])
            } else {
                1.0
            };
            return [p[1] + u * (q[1] - p[1]), p[2] + u * (q[2] - p[2])];
        }
    }
    [last[1], last[2]]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shortcut_returns_the_programmes_plan_point_for_point() {
        // random zones near and far from the line, a leader advancing along
        // it: every update with the shortcut allowed gives the plan of the
        // full dynamic programme, bit for bit, and the shortcut is taken
        let mut rng = crate::optim::rng_from_seed(5);
        let mut u = || crate::optim::common::unif(&mut rng);
        let mut taken = 0;
        for _ in 0..40 {
            let mut quick = planner(400.0);
            let mut full = planner(400.0);
            full.full_programme = true;
            let zones: Vec<DetourObstacle> = (0..(u() * 4.0) as u32)
                .map(|_| DetourObstacle {
                    center: [
                        400.0 * u(),
                        (if u() < 0.5 { -1.0 } else { 1.0 }) * (20.0 + 100.0 * u()),
                        -100.0 + 60.0 * (u() - 0.5),
                    ],
                    clear: 10.0 + 30.0 * u(),
                })
                .collect();
            let mut s = 0.0;
            while s < 400.0 {
                let current = quick.offset(s);
                assert_eq!(current, full.offset(s));
                quick.update_from(s, current, &zones);
                full.update_from(s, current, &zones);
                assert_eq!(quick.plan(), full.plan(), "at {s}: {zones:?}");
                taken += usize::from(
                    current == [0.0; 3] && quick.plan().iter().all(|p| p[1] == 0.0 && p[2] == 0.0),
                );
                s += 13.0 + 10.0 * u();
            }
        }
        assert!(taken > 50, "{taken}");
    }

    #[test]
    fn with_nothing_in_view_the_plan_is_the_one_the_programme_finds() {
        // no zone, the reference on the line: the shortcut's plan
        let mut quick = planner(300.0);
        quick.update_from(12.0, [0.0; 3], &[]);
        // the full dynamic programme, with nothing in view and with a zone
        // far beside the line (its penalty reaches no grid point): the same
        // plan, point for point
        let mut full = planner(300.0);
        full.full_programme = true;
        full.update_from(12.0, [0.0; 3], &[]);
        let mut beside = planner(300.0);
        beside.full_programme = true;
        let far = DetourObstacle {
            center: [100.0, 5000.0, -100.0],
            clear: 30.0,
        };
        beside.update_from(12.0, [0.0; 3], &[far]);
        assert_eq!(full.plan(), beside.plan());
        assert_eq!(quick.plan(), full.plan());
        assert_eq!(quick.plan().len(), 21);
        assert!(quick.plan().iter().all(|p| p[1] == 0.0 && p[2] == 0.0));
        // displaced, the programme runs and brings the reference back
        quick.update_from(20.0, [0.0, 12.0, 0.0], &[]);
        let plan = quick.plan();
        assert_eq!(plan[0][1].abs(), 12.0);
        assert_eq!(plan.last().unwrap()[1], 0.0);
    }

    #[test]
    fn a_huge_zone_beside_the_line_neither_overflows_nor_blocks() {
        // finite but huge coordinates (a C caller may pass any finite value)
        let mut p = planner(100.0);
        for center in [
            [50.0, 1e300, -100.0],
            [50.0, -1e12, 1e12],
            [50.0, 0.0, 1e300],
        ] {
            let o = DetourObstacle {
                center,
                clear: 10.0,
            };
            p.update_from(0.0, [0.0; 3], &[o]);
            for s in [0.0, 50.0, 100.0] {
                assert_eq!(p.offset(s), [0.0; 3], "{center:?} at {s}");
            }
        }
    }

    #[test]
    fn the_formations_extent_comes_from_the_followers_offsets() {
        // the paper's V behind the leader: 20 m either side, 20 m back
        let p = planner(300.0);
        let offsets = [[-20.0, 20.0, 0.0], [-20.0, -20.0, 0.0], [0.0; 3]];
        assert_eq!(p.footprint_of(&offsets), [20.0, 20.0, 0.0, 0.0]);
        assert_eq!(p.back_extent_of(&offsets), 20.0);
        // below and above the leader, ahead of it: no extent behind
        let offsets = [[5.0, 0.0, -8.0], [5.0, 0.0, 3.0]];
        assert_eq!(p.footprint_of(&offsets), [0.0, 0.0, 3.0, 8.0]);
        assert_eq!(p.back_extent_of(&offsets), 0.0);
    }

    fn planner(length: f64) -> DetourPlanner {
        let mut p = DetourPlanner::new(
            [0.0, 0.0, -100.0],
            [1.0, 0.0, 0.0],
            length,
            60.0,
            [1.0, 4.0],
            [20.0, 20.0, 0.0, 0.0],
        );
        p.set_back_extent(20.0);
        p
    }

    /// Whether the formation's cross-section (footprint and back extent,
    /// shrinking near the goal as the planner's) at every metre of the plan
    /// is clear of every zone.
    fn clear_along(p: &DetourPlanner, obs: &[DetourObstacle], from: f64, to: f64) -> bool {
        let mut q = p.clone();
        q.obs = obs
            .iter()
            .map(|o| {
                let rel = sub(o.center, q.start);
                [dot(rel, q.dir), dot(rel, q.lat), dot(rel, q.vert), o.clear]
            })
            .collect();
        let mut s = from;
        while s <= to {
            let d = p.offset(s);
            let (a, b) = (dot(d, p.lat), dot(d, p.vert));
            let nb = (2 * VERT_N + 1) as usize;
            q.node_cost.clear();
            q.node_cost.resize((2 * LAT_N + 1) as usize * nb, 0.0);
            // evaluate the exact offset: shift the zones instead of the grid
            let shifted: Vec<[f64; 4]> = q
                .obs
                .iter()
                .map(|&[so, ao, bo, r]| [so, ao - a, bo - b, r])
                .collect();
            let keep = std::mem::replace(&mut q.obs, shifted);
            q.stamp_zones(s);
            q.obs = keep;
            if q.node_cost[LAT_N as usize * nb + VERT_N as usize] > 0.0 {
                return false;
            }
            s += 1.0;
        }
        true
    }

    #[test]
    fn goes_round_an_obstacle_with_the_whole_formation_and_back_to_the_line() {
        let mut p = planner(300.0);
        let o = [DetourObstacle {
            center: [80.0, 0.0, -100.0],
            clear: 45.0,
        }];
        // (the check itself: the straight line meets the zone)
        assert!(!clear_along(&p, &o, 8.0, 160.0));
        p.update(0.0, &o);
        // lateral metres are cheaper than vertical ones: round the side,
        // by the zone plus the formation's 20 m
        let d = p.offset(80.0);
        assert!(d[1].abs() >= 65.0 && d[2].abs() < 1e-9, "{d:?}");
        assert!(clear_along(&p, &o, 8.0, 160.0));
        // well past it, back on the line
        let end = p.plan().last().unwrap();
        assert!(end[1].abs() <= 20.0, "{end:?}");
    }

    #[test]
    fn threads_clutter_that_asks_for_opposite_ways_round() {
        // two zones either side of the line that each would push the
        // formation across the other: the plan keeps the formation clear of
        // both (here by going round both on one side)
        let obs = [
            DetourObstacle {
                center: [70.0, 25.0, -100.0],
                clear: 40.0,
            },
            DetourObstacle {
                center: [90.0, -30.0, -100.0],
                clear: 40.0,
            },
        ];
        let mut p = planner(400.0);
        p.update(0.0, &obs);
        assert!(clear_along(&p, &obs, 8.0, 160.0), "{:?}", p.plan());
    }

    #[test]
    fn a_late_zone_is_left_in_one_move_and_the_plan_ends_at_the_goal() {
        let mut p = planner(120.0);
        // the reference now displaced 30 m to the right, a zone just ahead on it
        let o = [DetourObstacle {
            center: [20.0, -30.0, -100.0],
            clear: 25.0,
        }];
        p.update_from(0.0, [0.0, -30.0, 0.0], &o);
        let first = p.plan()[1];
        assert!((first[1] + 30.0).abs() > 20.0, "{first:?}");
        // the goal station is the goal, even with a zone reaching over it
        let near = [DetourObstacle {
            center: [110.0, 15.0, -100.0],
            clear: 25.0,
        }];
        let mut q = planner(120.0);
        for k in 0..30 {
            let s = 4.0 * k as f64;
            let cur = q.offset(s);
            q.update_from(s, cur, &near);
        }
        let end = *q.plan().last().unwrap();
        assert_eq!([end[0], end[1], end[2]], [120.0, 0.0, 0.0]);
        assert_eq!(q.offset(120.0), [0.0; 3]);
    }
}
