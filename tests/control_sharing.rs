//! Contact sharing (`controller.share_contacts`): a contact one vehicle's
//! sonar returns reaches every other vehicle's tracks before they solve —
//! and not when sharing is off, when the sender's link is down, or when
//! its observation was rejected; [`Agent::share`] refuses contacts of
//! another instant.

use auv_formation::config::Scenario;
use auv_formation::control::{Agent, Formation, Observation};
use auv_formation::sim::{build_formation, OceanWorld, World};
use auv_formation::Error;

fn light() -> Scenario {
    let mut s = Scenario::paper();
    s.optimizer.generations = 5;
    s.optimizer.sparks = 10;
    s.obstacles.clear();
    s
}

/// An obstacle 60 m ahead of vehicle 1 and nowhere near anyone's cone but
/// its own (the contact is given to vehicle 1 only).
const SEEN: Observation = Observation {
    position: [60.0, 40.0, -90.0],
    radius: 7.0,
};

/// Observe every vehicle at `t` from the world's states, vehicle 1 with
/// [`SEEN`], the others with nothing.
fn observe_all(f: &mut Formation, w: &OceanWorld, t: f64) {
    for i in 0..w.vehicle_count() {
        let c = if i == 1 { vec![SEEN] } else { vec![] };
        f.observe(i, t, w.state(i), &c).unwrap();
    }
}

fn knows(f: &Formation, i: usize) -> bool {
    f.agents()[i].tracks().iter().any(|tr| {
        (0..3).all(|d| (tr.position[d] - SEEN.position[d]).abs() < 1e-9)
            && (tr.radius - SEEN.radius).abs() < 1e-9
    })
}

#[test]
fn a_contact_one_vehicle_sees_reaches_every_tracker_before_the_solve() {
    let s = light();
    assert!(s.controller.share_contacts, "on by default");
    let w = OceanWorld::new(&s).unwrap();
    let mut f = build_formation(&s, s.seed).unwrap();
    observe_all(&mut f, &w, 0.0);
    assert!(knows(&f, 1));
    assert!(!knows(&f, 0), "nothing is shared before the step");
    f.step().unwrap();
    for i in 0..f.len() {
        assert!(knows(&f, i), "vehicle {i} has no track of the contact");
        assert_eq!(f.agents()[i].tracks().len(), 1, "vehicle {i}: one track");
    }
    // the next period: the same obstacle seen again by vehicle 1 keeps one
    // track everywhere (associated, not duplicated)
    observe_all(&mut f, &w, 0.5);
    f.step().unwrap();
    for i in 0..f.len() {
        assert_eq!(f.agents()[i].tracks().len(), 1, "vehicle {i}: one track");
    }
}

#[test]
fn nothing_is_shared_when_off_over_a_cut_link_or_from_a_rejected_observation() {
    // off
    let mut s = light();
    s.controller.share_contacts = false;
    let w = OceanWorld::new(&s).unwrap();
    let mut f = build_formation(&s, s.seed).unwrap();
    observe_all(&mut f, &w, 0.0);
    f.step().unwrap();
    assert!(knows(&f, 1));
    assert!((0..f.len()).filter(|&i| i != 1).all(|i| !knows(&f, i)));

    // a cut link
    let s = light();
    let mut f = build_formation(&s, s.seed).unwrap();
    observe_all(&mut f, &w, 0.0);
    f.set_link(1, false);
    f.step().unwrap();
    assert!((0..f.len()).filter(|&i| i != 1).all(|i| !knows(&f, i)));

    // a rejected observation
    let mut f = build_formation(&s, s.seed).unwrap();
    observe_all(&mut f, &w, 0.0);
    f.reject_observation(1);
    let _ = f.step();
    assert!((0..f.len()).filter(|&i| i != 1).all(|i| !knows(&f, i)));
}

#[test]
fn an_agent_takes_shared_contacts_of_its_own_instant_only() {
    let s = light();
    let w = OceanWorld::new(&s).unwrap();
    let mut f = build_formation(&s, s.seed).unwrap();
    let cfg = s.optimizer.clone();
    let mut make = |b: &auv_formation::optim::Bounds| {
        auv_formation::optim::build(cfg.algorithm, b.clone(), &cfg)
    };
    let mut a = Agent::new(&s, 0, &mut make, cfg.limits(), 1).unwrap();
    assert!(matches!(a.share(0.0, &[SEEN]), Err(Error::InvalidState(_))));
    a.observe(2.0, w.state(0), &[]).unwrap();
    for t in [1.5, 2.5, f64::NAN] {
        assert!(
            matches!(a.share(t, &[SEEN]), Err(Error::InvalidInput { .. })),
            "t = {t}"
        );
    }
    assert!(a.tracks().is_empty(), "a refused call changes nothing");
    let nan = Observation {
        position: [f64::NAN, 0.0, 0.0],
        radius: 3.0,
    };
    assert_eq!(a.share(2.0, &[SEEN, nan]).unwrap(), 1);
    assert_eq!(a.tracks().len(), 1);
    // the formation itself still steps
    observe_all(&mut f, &w, 0.0);
    f.step().unwrap();
}
