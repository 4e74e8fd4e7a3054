//! The two FMUs' shared libraries stepped together through their C
//! functions (Gauss–Seidel, controller first, t = k·T) reproduce the
//! in-process closed loop of `auv-formation simulate` bit for bit (every
//! metric but the measured compute times); FMU state and reset of both.

mod fmu_support;

use auv_formation::config::Scenario;
use auv_formation::fmi2::types::*;
use auv_formation::sim::{build_formation, run, OceanWorld, RunOptions};
use fmu_support::{commands, root, wiring, Inst, Which};

const DURATION: f64 = 5.0;

struct Pair {
    plant: Inst,
    ctrl: Inst,
    reals: (Vec<u32>, Vec<u32>),
    ints: (Vec<u32>, Vec<u32>),
    cmd: (Vec<u32>, Vec<u32>),
    complete: (u32, u32),
}

impl Pair {
    fn new() -> Pair {
        let plant = Inst::initialized(Which::Plant);
        let ctrl = Inst::new(Which::Controller);
        assert_eq!(ctrl.set_real("duration", DURATION), fmi2OK);
        assert_eq!(ctrl.init(), fmi2OK, "{:?}", ctrl.messages());
        let n = plant.int("vehicles.count") as usize;
        let (r, i) = wiring(n);
        let map = |names: &[String], a: Which, b: Which| {
            (
                names.iter().map(|s| a.vr(s)).collect::<Vec<_>>(),
                names.iter().map(|s| b.vr(s)).collect::<Vec<_>>(),
            )
        };
        Pair {
            reals: map(&r, Which::Plant, Which::Controller),
            ints: map(&i, Which::Plant, Which::Controller),
            cmd: map(&commands(n), Which::Controller, Which::Plant),
            complete: (
                Which::Plant.vr("mission.complete"),
                Which::Controller.vr("mission.complete"),
            ),
            plant,
            ctrl,
        }
    }

    /// Wires the plant's outputs to the controller; returns mission.complete.
    fn exchange(&self) -> bool {
        let y = self.plant.get_reals(&self.reals.0);
        assert_eq!(self.ctrl.set_reals(&self.reals.1, &y), fmi2OK);
        let y = self.plant.get_ints(&self.ints.0);
        assert_eq!(self.ctrl.set_ints(&self.ints.1, &y), fmi2OK);
        let c = self.plant.get_bools(&[self.complete.0]);
        assert_eq!(self.ctrl.set_bools(&[self.complete.1], &c), fmi2OK);
        c[0] != 0
    }

    /// One period at t = k·T.
    fn period(&self, k: usize, tp: f64) {
        let t = k as f64 * tp;
        assert_eq!(self.ctrl.step(t, tp), fmi2OK, "{:?}", self.ctrl.messages());
        let u = self.ctrl.get_reals(&self.cmd.0);
        assert_eq!(self.plant.set_reals(&self.cmd.1, &u), fmi2OK);
        assert_eq!(
            self.plant.step(t, tp),
            fmi2OK,
            "{:?}",
            self.plant.messages()
        );
    }

    fn snapshot(&self) -> Vec<u64> {
        let mut v: Vec<u64> = self
            .plant
            .get_reals(&self.reals.0)
            .iter()
            .chain(self.ctrl.get_reals(&self.cmd.0).iter())
            .map(|x| x.to_bits())
            .collect();
        v.push(self.ctrl.real("metrics.iae").to_bits());
        v.push(self.plant.real("metrics.min_danger_margin").to_bits());
        v
    }
}

#[test]
fn cosimulation_reproduces_the_in_process_closed_loop() {
    let s = Scenario::load(root().join("scenarios/paper.toml")).unwrap();
    let mut world = OceanWorld::new(&s).unwrap();
    let mut formation = build_formation(&s, s.seed).unwrap();
    let opts = RunOptions {
        duration: Some(DURATION),
        ..RunOptions::default()
    };
    let reference = run(&s, &mut world, &mut formation, &opts, &mut |_, _| {})
        .unwrap()
        .summary;

    let p = Pair::new();
    let tp = p.ctrl.real("run.control_period");
    let steps = p.ctrl.int("run.steps") as usize;
    assert_eq!(steps, 10);
    let mut k = 0;
    while !(p.exchange() || k == steps) {
        p.period(k, tp);
        k += 1;
    }
    assert_eq!(p.ctrl.terminate(), fmi2OK);
    assert_eq!(p.plant.terminate(), fmi2OK);
    let c = &p.ctrl;
    let pl = &p.plant;
    assert_eq!(c.real("metrics.iae").to_bits(), reference.iae.to_bits());
    assert_eq!(c.real("metrics.gs").to_bits(), reference.gs.to_bits());
    assert_eq!(c.real("metrics.vc").to_bits(), reference.vc.to_bits());
    assert_eq!(
        c.real("metrics.goal_error").to_bits(),
        reference.goal_error.to_bits()
    );
    assert_eq!(c.real("metrics.time_to_goal"), reference.time_to_goal);
    assert_eq!(c.int("metrics.steps") as u64, reference.steps);
    assert_eq!(c.real("metrics.mean_window"), reference.mean_window);
    assert_eq!(
        pl.int("metrics.danger_entries") as u64,
        reference.danger_entries
    );
    assert_eq!(
        pl.real("metrics.min_separation").to_bits(),
        reference.min_separation.to_bits()
    );
    assert_eq!(
        pl.real("metrics.min_danger_margin").to_bits(),
        reference.min_danger_margin.to_bits()
    );
    assert_eq!(reference.danger_entries, 0);
}

#[test]
fn save_state_step_restore_step_is_identical_for_both() {
    let p = Pair::new();
    let tp = p.ctrl.real("run.control_period");
    for k in 0..3 {
        p.exchange();
        p.period(k, tp);
    }
    let (sp, sc) = (p.plant.get_state(), p.ctrl.get_state());
    let (bp, bc) = (p.plant.serialize(sp), p.ctrl.serialize(sc));
    let mut a = Vec::new();
    for k in 3..6 {
        p.exchange();
        p.period(k, tp);
        a.push(p.snapshot());
    }
    assert_eq!(p.plant.set_state(sp), fmi2OK, "{:?}", p.plant.messages());
    assert_eq!(p.ctrl.set_state(sc), fmi2OK, "{:?}", p.ctrl.messages());
    let mut b = Vec::new();
    for k in 3..6 {
        p.exchange();
        p.period(k, tp);
        b.push(p.snapshot());
    }
    assert_eq!(a, b);
    // the serialized bytes restore the same, in a fresh pair
    let q = Pair::new();
    let (dp, dc) = (q.plant.deserialize(&bp), q.ctrl.deserialize(&bc));
    assert_eq!(q.plant.set_state(dp), fmi2OK);
    assert_eq!(q.ctrl.set_state(dc), fmi2OK);
    let mut c = Vec::new();
    for k in 3..6 {
        q.exchange();
        q.period(k, tp);
        c.push(q.snapshot());
    }
    for (x, y) in a.iter().zip(&c) {
        let d: Vec<usize> = (0..x.len()).filter(|j| x[*j] != y[*j]).collect();
        assert!(d.is_empty(), "differ at {:?} of {}", d, x.len());
    }
    p.plant.free_state(sp);
    p.ctrl.free_state(sc);
    q.plant.free_state(dp);
    q.ctrl.free_state(dc);
}

#[test]
fn reset_then_rerun_is_identical() {
    let p = Pair::new();
    let tp = p.ctrl.real("run.control_period");
    let go = |p: &Pair| {
        (0..3)
            .map(|k| {
                p.exchange();
                p.period(k, tp);
                p.snapshot()
            })
            .collect::<Vec<_>>()
    };
    let a = go(&p);
    assert_eq!(p.plant.reset(), fmi2OK);
    assert_eq!(p.ctrl.reset(), fmi2OK);
    assert_eq!(p.plant.init(), fmi2OK);
    assert_eq!(p.ctrl.set_real("duration", DURATION), fmi2OK);
    assert_eq!(p.ctrl.init(), fmi2OK);
    assert_eq!(a, go(&p));
}

#[test]
fn two_plant_instances_are_independent() {
    let a = Inst::new(Which::Plant);
    let b = Inst::new(Which::Plant);
    let c = Inst::new(Which::Plant);
    assert_eq!(a.set_int("seed", 3), fmi2OK);
    assert_eq!(b.set_int("seed", 4), fmi2OK);
    assert_eq!(c.set_int("seed", 3), fmi2OK);
    for i in [&a, &b, &c] {
        assert_eq!(i.init(), fmi2OK);
    }
    let vr = [
        Which::Plant.vr("auv[1].position.x"),
        Which::Plant.vr("auv[1].position.y"),
        Which::Plant.vr("obstacle[1].x"),
        Which::Plant.vr("current.speed"),
    ];
    let (mut ra, mut rb, mut rc) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..6 {
        for (i, r) in [(&a, &mut ra), (&b, &mut rb), (&c, &mut rc)] {
            assert_eq!(i.step(k as f64 * 0.5, 0.5), fmi2OK);
            r.push(i.get_reals(&vr));
        }
    }
    assert_eq!(ra, rc);
    assert_ne!(ra, rb);
}
