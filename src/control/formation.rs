//! The formation (paper Section 3.2): N agents and their synchronous
//! broadcast exchange.
//!
//! A period k of [`Formation::step`] is: every agent observes (done by the
//! caller with [`Formation::observe`]); every agent whose link is up
//! broadcasts its pose and velocity measured at t_k together with the
//! trajectory it planned at t_(k−1) re-anchored at that pose; every agent
//! solves with the broadcasts of period k (for a sender whose link is down,
//! the last one received, which ages). With `controller.share_contacts`
//! (on by default; the paper shares no detections) each broadcast also
//! carries the sender's sonar contacts of t_k, which every receiver adds to
//! its tracks before solving ([`Agent::share`]). The agents solve independently, each
//! with its own random stream, so solving them on several threads gives
//! results bit-identical to the sequential order.
//!
//! The formation also reports each vehicle's faults ([`Formation::faults`],
//! see [`super::fault`]); an agent whose observation of the period was
//! rejected (non-finite input) does not solve and holds its last command.

use super::agent::{Agent, Broadcast, OptimizerFactory, StepReport};
use super::fault::{ActuatorMonitor, Faults};
use super::model::VehicleState;
use super::tracker::Observation;
use crate::config::Scenario;
use crate::optim::Limits;
use crate::rng::{splitmix64, GOLDEN_GAMMA};
use crate::{Error, Result};

/// The seed of agent `index`'s random stream, derived from the master seed:
/// output `index + 1` of a SplitMix64 generator started at
/// `master + 0xD1B5_4A32_D192_ED03`, i.e.
/// [`splitmix64`]`(master + 0xD1B5_4A32_D192_ED03 + index·γ)` (so streams do
/// not overlap in practice).
pub fn agent_seed(master: u64, index: usize) -> u64 {
    splitmix64(
        master
            .wrapping_add(GOLDEN_GAMMA.wrapping_mul(index as u64))
            .wrapping_add(0xD1B5_4A32_D192_ED03),
    )
}

/// N agents and the broadcasts between them.
#[derive(Debug)]
pub struct Formation {
    agents: Vec<Agent>,
    links: Vec<bool>,
    last: Vec<Option<Broadcast>>,
    current: Vec<Broadcast>,
    reports: Vec<Option<StepReport>>,
    errors: Vec<Option<String>>,
    threads: usize,
    monitors: Vec<ActuatorMonitor>,
    rejected: Vec<bool>,
    neighbor_stale: Vec<bool>,
    /// Each agent's accepted contacts of its last observation and their
    /// time, passed on to the others at the next step when
    /// `share_contacts` is on.
    contacts: Vec<(f64, Vec<Observation>)>,
}

impl Formation {
    /// A formation of the given agents (agent `i` must have index `i`).
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when the agents are empty or out of order.
    pub fn new(agents: Vec<Agent>, threads: usize) -> Result<Self> {
        if agents.is_empty() {
            return Err(Error::input("agents", "no agents"));
        }
        for (i, a) in agents.iter().enumerate() {
            if a.index() != i {
                return Err(Error::input(
                    "agents",
                    format!("agent at position {i} has index {}", a.index()),
                ));
            }
        }
        let n = agents.len();
        Ok(Formation {
            monitors: agents.iter().map(|a| a.actuator_monitor()).collect(),
            rejected: vec![false; n],
            neighbor_stale: vec![false; n],
            contacts: (0..n).map(|_| (f64::NAN, Vec::with_capacity(16))).collect(),
            agents,
            links: vec![true; n],
            last: vec![None; n],
            current: Vec::with_capacity(n),
            reports: vec![None; n],
            errors: vec![None; n],
            threads: threads.max(1),
        })
    }

    /// One agent per vehicle of `scenario`, agent i seeded with
    /// [`agent_seed`]`(seed, i)`, threads from `scenario.controller.threads`.
    ///
    /// # Errors
    /// As [`Agent::new`].
    pub fn from_scenario(
        scenario: &Scenario,
        make_optimizer: &mut OptimizerFactory<'_>,
        limits: Limits,
        seed: u64,
    ) -> Result<Self> {
        let mut agents = Vec::with_capacity(scenario.vehicles.len());
        for i in 0..scenario.vehicles.len() {
            agents.push(Agent::new(
                scenario,
                i,
                make_optimizer,
                limits,
                agent_seed(seed, i),
            )?);
        }
        Formation::new(agents, scenario.controller.threads)
    }

    /// Number of agents.
    pub fn len(&self) -> usize {
        self.agents.len()
    }

    /// Whether there are no agents (never true for a constructed formation).
    pub fn is_empty(&self) -> bool {
        self.agents.is_empty()
    }

    /// The agents.
    pub fn agents(&self) -> &[Agent] {
        &self.agents
    }

    /// Agent `i`.
    pub fn agent(&self, i: usize) -> Option<&Agent> {
        self.agents.get(i)
    }

    /// Solve on this many threads (1 = sequential; same results either way).
    pub fn set_threads(&mut self, threads: usize) {
        self.threads = threads.max(1);
    }

    /// Cut (`false`) or restore (`true`) agent `i`'s transmissions: while cut,
    /// the others keep its last broadcast, which grows stale.
    pub fn set_link(&mut self, i: usize, up: bool) {
        if let Some(l) = self.links.get_mut(i) {
            *l = up;
        }
    }

    /// Give agent `i` its measurement for this period.
    ///
    /// # Errors
    /// As [`Agent::observe`], or an index out of range.
    pub fn observe(
        &mut self,
        i: usize,
        t: f64,
        state: VehicleState,
        contacts: &[Observation],
    ) -> Result<()> {
        self.observe_ahead(i, t, state, contacts, 0.0)
    }

    /// Give agent `i` its measurement for a command that reaches the
    /// vehicle `lead` seconds later (see [`Agent::observe_ahead`]; every
    /// agent of a period should get the same lead).
    ///
    /// # Errors
    /// As [`Agent::observe_ahead`], or an index out of range.
    pub fn observe_ahead(
        &mut self,
        i: usize,
        t: f64,
        state: VehicleState,
        contacts: &[Observation],
        lead: f64,
    ) -> Result<()> {
        let a = self
            .agents
            .get_mut(i)
            .ok_or_else(|| Error::input("vehicle index", format!("{i} out of range")))?;
        let applied = a.command();
        match a.observe_ahead(t, state, contacts, lead) {
            Ok(()) => {
                self.rejected[i] = false;
                self.monitors[i].observe(t, &state, applied);
                let (tc, c) = &mut self.contacts[i];
                *tc = t;
                c.clear();
                c.extend_from_slice(contacts);
                Ok(())
            }
            Err(e) => {
                self.rejected[i] = true;
                self.contacts[i].0 = f64::NAN;
                Err(e)
            }
        }
    }

    /// Mark agent `i`'s observation of this period as rejected (its caller
    /// found the measurement invalid before passing it): at the next
    /// [`Formation::step`] it does not solve and holds its last command.
    pub fn reject_observation(&mut self, i: usize) {
        if let Some(r) = self.rejected.get_mut(i) {
            *r = true;
            self.contacts[i].0 = f64::NAN;
        }
    }

    /// With `share_contacts`, give agent `i` the contacts of every other
    /// agent whose link is up and whose accepted observation has the same
    /// time as agent `i`'s (the sample instant of this period), in vehicle
    /// order.
    fn share_contacts_with(&mut self, i: usize) {
        if self.rejected[i] || !self.agents[i].shares_contacts() {
            return;
        }
        let t = self.contacts[i].0;
        for k in 0..self.agents.len() {
            let (tk, c) = &self.contacts[k];
            if k == i || !self.links[k] || self.rejected[k] || *tk != t || c.is_empty() {
                continue;
            }
            // the time matches the agent's own measurement, so this cannot fail
            let _ = self.agents[i].share(t, c);
        }
    }

    fn share_all_contacts(&mut self) {
        for i in 0..self.agents.len() {
            self.share_contacts_with(i);
        }
    }

    /// The faults of vehicle `i` after the last observation and step (see
    /// [`super::fault`]); empty for an index out of range.
    pub fn faults(&self, i: usize) -> Faults {
        let Some(a) = self.agents.get(i) else {
            return Faults::NONE;
        };
        let mut f = Faults::NONE;
        let now = self
            .agents
            .iter()
            .filter_map(|a| a.observed_at())
            .fold(f64::NEG_INFINITY, f64::max);
        let lost = self.last[i].is_some_and(|b| now - b.time > a.broadcast_max_age());
        f.set(Faults::BROADCAST_LOST, lost);
        let failed = self.failed(i);
        f.set(
            Faults::LEADER_LOST,
            !failed && self.report(i).is_some_and(|r| r.leader_stale),
        );
        f.set(Faults::ACTUATOR, self.monitors[i].faulty());
        f.set(Faults::SOLVE_FAILED, failed && !self.rejected[i]);
        f.set(Faults::INPUT_REJECTED, self.rejected[i]);
        f.set(Faults::NEIGHBOR_STALE, self.neighbor_stale[i]);
        f
    }

    /// Vehicle `i`'s actuator-fault monitor.
    pub fn actuator_monitor(&self, i: usize) -> Option<&ActuatorMonitor> {
        self.monitors.get(i)
    }

    fn held(i: usize) -> Error {
        Error::input(
            format!("observation of vehicle {i}"),
            "rejected this period (non-finite or out of order): the agent did not solve and holds its last command",
        )
    }

    fn mark_stale_neighbors(&mut self) {
        for (k, a) in self.agents.iter().enumerate() {
            let (Some(t), age) = (a.observed_at(), a.broadcast_max_age()) else {
                continue;
            };
            self.neighbor_stale[k] = self
                .current
                .iter()
                .any(|b| b.sender != k && t - b.time > age);
        }
    }

    /// The broadcasts the agents solved with in the last step.
    pub fn broadcasts(&self) -> &[Broadcast] {
        &self.current
    }

    /// Exchange broadcasts and solve every agent. Agents whose solve fails
    /// keep their last command; the first failure is returned after all
    /// agents have been solved.
    ///
    /// # Errors
    /// The first agent's failure, as [`Agent::solve`].
    pub fn step(&mut self) -> Result<()> {
        self.share_all_contacts();
        self.current.clear();
        for (i, a) in self.agents.iter().enumerate() {
            if self.links[i] {
                self.last[i] = Some(a.broadcast());
            }
            if let Some(b) = self.last[i] {
                self.current.push(b);
            }
        }
        self.mark_stale_neighbors();
        let bcs = &self.current;
        let rejected = &self.rejected;
        let n = self.agents.len();
        let threads = self.threads.min(n);
        if threads <= 1 {
            for (k, a) in self.agents.iter_mut().enumerate() {
                let r = if rejected[k] {
                    Err(Self::held(k))
                } else {
                    a.solve(bcs)
                };
                match r {
                    Ok(r) => {
                        self.reports[k] = Some(r);
                        self.errors[k] = None;
                    }
                    Err(e) => self.errors[k] = Some(e.to_string()),
                }
            }
        } else {
            let chunk = n.div_ceil(threads);
            let results: Vec<Vec<Result<StepReport>>> = std::thread::scope(|sc| {
                let handles: Vec<_> = self
                    .agents
                    .chunks_mut(chunk)
                    .zip(rejected.chunks(chunk))
                    .map(|(ch, rj)| {
                        let len = ch.len();
                        let h = sc.spawn(move || {
                            ch.iter_mut()
                                .zip(rj)
                                .map(|(a, r)| {
                                    if *r {
                                        Err(Self::held(a.index()))
                                    } else {
                                        a.solve(bcs)
                                    }
                                })
                                .collect()
                        });
                        (len, h)
                    })
                    .collect();
                // a panicking thread fails every agent of its chunk, so the
                // results stay aligned with the agents
                handles
                    .into_iter()
                    .map(|(len, h)| {
                        h.join().unwrap_or_else(|_| {
                            (0..len)
                                .map(|_| Err(Error::Numerical("solver thread panicked".into())))
                                .collect()
                        })
                    })
                    .collect()
            });
            for (k, r) in results.into_iter().flatten().enumerate().take(n) {
                match r {
                    Ok(r) => {
                        self.reports[k] = Some(r);
                        self.errors[k] = None;
                    }
                    Err(e) => self.errors[k] = Some(e.to_string()),
                }
            }
        }
        match self
            .errors
            .iter()
            .enumerate()
            .find_map(|(i, e)| e.as_ref().map(|e| (i, e)))
        {
            Some((i, e)) => Err(Error::Numerical(format!("vehicle {i}: {e}"))),
            None => Ok(()),
        }
    }

    /// Exchange broadcasts and solve agent `i` only (for benchmarks and
    /// for hosts that run one vehicle per process).
    ///
    /// # Errors
    /// As [`Agent::solve`], or an index out of range.
    pub fn step_one(&mut self, i: usize) -> Result<StepReport> {
        if i >= self.agents.len() {
            return Err(Error::input("vehicle index", format!("{i} out of range")));
        }
        self.share_contacts_with(i);
        self.current.clear();
        for (k, a) in self.agents.iter().enumerate() {
            if self.links[k] {
                self.last[k] = Some(a.broadcast());
            }
            if let Some(b) = self.last[k] {
                self.current.push(b);
            }
        }
        let r = self.agents[i].solve(&self.current)?;
        self.reports[i] = Some(r);
        Ok(r)
    }

    /// The command of agent `i` (acceleration, body frame).
    pub fn command(&self, i: usize) -> Option<[f64; 5]> {
        self.agents.get(i).map(|a| a.command())
    }

    /// Whether agent `i`'s solve failed in the last step.
    pub fn failed(&self, i: usize) -> bool {
        self.errors.get(i).is_some_and(|e| e.is_some())
    }

    /// The report of agent `i`'s last successful solve.
    pub fn report(&self, i: usize) -> Option<&StepReport> {
        self.reports.get(i).and_then(|r| r.as_ref())
    }
}

#[cfg(test)]
mod tests {
    use super::agent_seed;

    /// The seeds as the formation derived them before the SplitMix64 hash
    /// moved to `crate::rng`.
    #[test]
    fn agent_seed_known_values() {
        let want = [
            ((1, 0), 0x6078_bf18_0ff8_632f),
            ((1, 1), 0xd11f_5a75_f721_5b2a),
            ((5, 3), 0x284c_e09a_6b12_ce88),
            ((0, 0), 0x2d0f_28c7_e7e7_86b2),
        ];
        for ((m, i), w) in want {
            assert_eq!(agent_seed(m, i), w, "agent_seed({m}, {i})");
        }
    }
}
