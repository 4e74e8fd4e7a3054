//! Faults in closed loop on the rigid-body plant, and non-finite inputs at
//! every boundary (Rust API, C ABI, both FMUs):
//!
//! * a follower that stops broadcasting: the others keep the safety
//!   distance and it is reported (`BROADCAST_LOST`, and `NEIGHBOR_STALE` on
//!   the others) through the Rust API, the C ABI and the controller FMU;
//! * a sonar that drops contacts: the tracks coast and the obstacle is
//!   still avoided;
//! * a stuck thruster: reported (`ACTUATOR`) on that vehicle only, the
//!   others keep the safety distance;
//! * NaN/inf inputs: an error status with a message, the last good command
//!   held, the instance usable afterwards.
//!
//! The runs are short, with a small optimizer budget, so that the file runs
//! in seconds in a debug build; `docs/reliability.md` has the longer runs.
#![allow(unsafe_code)]

use auv_formation::config::faults::{ActuatorName, BroadcastLoss, StuckActuator};
use auv_formation::config::{ObstacleConfig, Scenario};
use auv_formation::control::Faults;
use auv_formation::ffi::control::*;
use auv_formation::ffi::plant::*;
use auv_formation::ffi::*;
use auv_formation::fmi2::{xml, Instance, State, Status};
use auv_formation::fmu::common::{
    auv, COMMAND_NAMES, ETA_NAMES, NU_NAMES, SONAR_NAMES, SONAR_SLOTS,
};
use auv_formation::fmu::controller::AuvFormationController;
use auv_formation::fmu::plant::AuvFormationPlant;
use auv_formation::sim::{build_formation, run, OceanWorld, RunOptions, RunOutput, World};
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

/// The paper's formation in open water, 60 m to go, a small optimizer budget.
fn open_water() -> Scenario {
    let mut s = Scenario::paper();
    s.optimizer.generations = 15;
    s.optimizer.sparks = 20;
    s.obstacles.clear();
    s.goal.position = [60.0, 0.0, -100.0];
    s.simulation.duration = 50.0;
    s
}

fn fly(s: &Scenario) -> RunOutput {
    let mut f = build_formation(s, s.seed).unwrap();
    let mut w = OceanWorld::new(s).unwrap();
    run(s, &mut w, &mut f, &RunOptions::default(), &mut |_, _| {}).unwrap()
}

/// The union of the faults vehicle `i` reported, and the first time of `flag`.
fn seen(out: &RunOutput, i: usize, flag: Faults) -> (Faults, Option<f64>) {
    let mut all = Faults::NONE;
    let mut first = None;
    for (t, v, f) in &out.fault_changes {
        if *v == i {
            all |= *f;
            if f.contains(flag) && first.is_none() {
                first = Some(*t);
            }
        }
    }
    (all, first)
}

#[test]
fn a_follower_that_stops_broadcasting_is_avoided_and_reported() {
    let mut s = open_water();
    s.faults.broadcast_loss.push(BroadcastLoss {
        vehicle: 2,
        from: 5.0,
    });
    let out = fly(&s);
    let m = &out.summary;
    assert!(
        m.min_separation > s.zones.vehicle_danger,
        "min separation {} m with F2 silent",
        m.min_separation
    );
    assert_eq!(m.danger_entries, 0, "{m:?}");
    assert_eq!(m.failed_solves, 0);
    let age = s.controller.broadcast_max_age;
    let (f2, t_lost) = seen(&out, 2, Faults::BROADCAST_LOST);
    let t_lost = t_lost.expect("F2's lost broadcast is reported");
    assert!(
        t_lost > 5.0 + age - 1e-9 && t_lost <= 5.0 + age + 0.5 + 1e-9,
        "reported at {t_lost} s"
    );
    assert!(!f2.contains(Faults::ACTUATOR), "{:?}", f2.names());
    for i in [0, 1, 3, 4] {
        let (f, t) = seen(&out, i, Faults::NEIGHBOR_STALE);
        assert!(
            t.is_some(),
            "vehicle {i} avoids the stale F2: {:?}",
            f.names()
        );
        assert!(
            !f.contains(Faults::BROADCAST_LOST),
            "vehicle {i}: {:?}",
            f.names()
        );
        // A healthy follower swerving at its limits around the silent F2 may
        // show a saturated actuator for a few seconds (F1 in 2–3 of 12 seeds
        // of this small-budget run, raised at 11–12 s, cleared by 19–28 s;
        // docs/reliability.md), but it must not stay flagged.
        let last = out
            .fault_changes
            .iter()
            .rev()
            .find(|(_, v, _)| *v == i)
            .map_or(Faults::NONE, |c| c.2);
        assert!(
            !last.contains(Faults::ACTUATOR),
            "vehicle {i} still flagged at the end: {:?}",
            out.fault_changes
        );
    }
    // without the fault, nothing is reported
    let clean = fly(&open_water());
    assert!(clean.fault_changes.is_empty(), "{:?}", clean.fault_changes);
}

#[test]
fn a_stuck_main_thruster_is_reported_and_the_others_stay_clear() {
    let mut s = open_water();
    s.simulation.duration = 45.0;
    s.faults.stuck_actuator.push(StuckActuator {
        vehicle: 2,
        actuator: ActuatorName::Main,
        from: 15.0,
        value: 0.0,
    });
    let out = fly(&s);
    let m = &out.summary;
    let (f2, t) = seen(&out, 2, Faults::ACTUATOR);
    let t = t.expect("the stuck thruster is reported");
    assert!((15.0..=25.0).contains(&t), "reported at {t} s");
    assert!(f2.contains(Faults::ACTUATOR));
    for i in [0, 1, 3, 4] {
        let (f, _) = seen(&out, i, Faults::ACTUATOR);
        assert!(!f.contains(Faults::ACTUATOR), "false alarm on vehicle {i}");
    }
    assert!(
        m.min_separation > s.zones.vehicle_danger,
        "min separation {} m",
        m.min_separation
    );
    assert_eq!(m.danger_entries, 0, "{m:?}");
}

#[test]
fn a_sonar_that_drops_half_its_contacts_still_avoids_the_obstacle() {
    let mut s = open_water();
    s.vehicles.truncate(3);
    s.obstacles = vec![ObstacleConfig::fixed("O", [75.0, 2.0, -100.0], 8.0)];
    s.goal.position = [140.0, 0.0, -100.0];
    s.simulation.duration = 110.0;
    s.faults.sonar_dropout = 0.5;
    // the dropouts happen, at about the configured rate
    let mut w = OceanWorld::new(&s).unwrap();
    let mut clean = s.clone();
    clean.faults.sonar_dropout = 0.0;
    let mut wc = OceanWorld::new(&clean).unwrap();
    let (mut kept, mut seen_all) = (0usize, 0usize);
    let mut buf = Vec::new();
    for _ in 0..200 {
        for i in 0..3 {
            w.contacts(i, &mut buf);
            kept += buf.len();
            wc.contacts(i, &mut buf);
            seen_all += buf.len();
        }
        w.advance(0.5).unwrap();
        wc.advance(0.5).unwrap();
    }
    assert!(seen_all > 100, "{seen_all} contacts");
    let rate = 1.0 - kept as f64 / seen_all as f64;
    assert!((0.4..0.6).contains(&rate), "dropout rate {rate}");
    let m = fly(&s).summary;
    assert_eq!(m.danger_entries, 0, "{m:?}");
    assert!(m.min_danger_margin >= 0.0, "{m:?}");
    assert!(m.min_separation > s.zones.vehicle_danger, "{m:?}");
}

// ------------------------------------------------------------------ C ABI

fn last_error() -> String {
    let mut buf = [0 as std::ffi::c_char; 512];
    // SAFETY: a 512-byte buffer; the length pointer may be NULL.
    unsafe { auvf_last_error(buf.as_mut_ptr(), buf.len(), null_mut()) };
    // SAFETY: NUL-terminated by auvf_last_error.
    unsafe { CStr::from_ptr(buf.as_ptr()) }
        .to_string_lossy()
        .into_owned()
}

fn scenario_file(s: &Scenario) -> (tempfile::TempDir, CString) {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("s.toml");
    std::fs::write(&p, s.to_toml_string().unwrap()).unwrap();
    let c = CString::new(p.to_str().unwrap()).unwrap();
    (dir, c)
}

#[test]
fn c_abi_reports_a_silent_follower_and_keeps_the_distance() {
    let s = open_water();
    let (_dir, path) = scenario_file(&s);
    // SAFETY: handles from the constructors, buffers of the sizes passed.
    unsafe {
        let (mut p, mut f, mut m) = (null_mut(), null_mut(), null_mut());
        assert_eq!(
            auvf_plant_new_from_file(path.as_ptr(), &mut p),
            AuvfStatus::Ok
        );
        assert_eq!(
            auvf_formation_new_from_file(path.as_ptr(), &mut f),
            AuvfStatus::Ok
        );
        assert_eq!(auvf_metrics_new(p, &mut m), AuvfStatus::Ok);
        let mut contacts = [AuvfContact::default(); 8];
        let mut lost_at = None;
        for k in 0..60 {
            let t = 0.5 * k as f64;
            for v in 0..5 {
                let mut st = AuvfVehicleState::default();
                assert_eq!(auvf_plant_vehicle_state(p, v, &mut st), AuvfStatus::Ok);
                let mut n = 0;
                auvf_plant_sonar_contacts(p, v, contacts.as_mut_ptr(), 8, &mut n);
                assert_eq!(
                    auvf_formation_observe(f, v, t, &st, contacts.as_ptr(), n.min(8)),
                    AuvfStatus::Ok
                );
            }
            assert_eq!(auvf_metrics_record_period(m, p, f, t), AuvfStatus::Ok);
            if k == 10 {
                assert_eq!(auvf_formation_set_link(f, 2, false), AuvfStatus::Ok);
            }
            assert_eq!(auvf_formation_step(f), AuvfStatus::Ok, "{}", last_error());
            let mut bits = 0u32;
            assert_eq!(auvf_formation_faults(f, 2, &mut bits), AuvfStatus::Ok);
            if bits & AUVF_FAULT_BROADCAST_LOST != 0 && lost_at.is_none() {
                lost_at = Some(t);
            }
            let mut other = 0u32;
            assert_eq!(auvf_formation_faults(f, 1, &mut other), AuvfStatus::Ok);
            assert_eq!(other & AUVF_FAULT_BROADCAST_LOST, 0);
            if lost_at.is_some() {
                assert_ne!(other & AUVF_FAULT_NEIGHBOR_STALE, 0, "t = {t}");
            }
            for v in 0..5 {
                let mut c = [0.0; 5];
                assert_eq!(auvf_formation_command(f, v, c.as_mut_ptr()), AuvfStatus::Ok);
                assert_eq!(auvf_plant_set_command(p, v, c.as_ptr()), AuvfStatus::Ok);
            }
            for _ in 0..10 {
                assert_eq!(auvf_plant_advance(p, 0.05), AuvfStatus::Ok);
                assert_eq!(auvf_metrics_record_safety(m, p, 0.05), AuvfStatus::Ok);
            }
        }
        // cut at t = 5 s: stale once older than broadcast_max_age
        let t = lost_at.expect("reported through the C ABI");
        assert!((10.0..=10.5).contains(&t), "reported at {t} s");
        let mut sum = AuvfSummary::default();
        assert_eq!(auvf_metrics_summary(m, &mut sum), AuvfStatus::Ok);
        assert!(sum.min_separation > s.zones.vehicle_danger, "{sum:?}");
        let mut bits = 0;
        assert_eq!(
            auvf_formation_faults(f, 9, &mut bits),
            AuvfStatus::InvalidParameter
        );
        assert_eq!(
            auvf_formation_faults(f, 0, null_mut()),
            AuvfStatus::NullParameter
        );
        assert_eq!(
            auvf_formation_faults(null(), 0, &mut bits),
            AuvfStatus::NullParameter
        );
        auvf_metrics_free(m);
        auvf_formation_free(f);
        auvf_plant_free(p);
    }
}

/// One period of a single C agent fed from a plant.
unsafe fn agent_period(a: *mut AuvfAgent, p: *mut AuvfPlant, t: f64) -> (AuvfStatus, AuvfStatus) {
    let mut st = AuvfVehicleState::default();
    // SAFETY: live handles, a local state.
    unsafe {
        assert_eq!(auvf_plant_vehicle_state(p, 0, &mut st), AuvfStatus::Ok);
        let o = auvf_agent_observe(a, t, &st, null(), 0);
        let s = auvf_agent_solve(a, null(), 0);
        (o, s)
    }
}

#[test]
fn c_abi_non_finite_inputs_are_refused_and_the_last_command_held() {
    let mut s = open_water();
    s.vehicles.truncate(1);
    let (_dir, path) = scenario_file(&s);
    // SAFETY: handles from the constructors, buffers of the sizes passed.
    unsafe {
        let (mut p, mut a) = (null_mut(), null_mut());
        assert_eq!(
            auvf_plant_new_from_file(path.as_ptr(), &mut p),
            AuvfStatus::Ok
        );
        assert_eq!(
            auvf_agent_new_from_file(path.as_ptr(), 0, &mut a),
            AuvfStatus::Ok
        );
        let mut good = [0.0; 5];
        for k in 0..4 {
            assert_eq!(
                agent_period(a, p, 0.5 * k as f64),
                (AuvfStatus::Ok, AuvfStatus::Ok)
            );
            assert_eq!(auvf_agent_command(a, good.as_mut_ptr()), AuvfStatus::Ok);
            assert_eq!(auvf_plant_set_command(p, 0, good.as_ptr()), AuvfStatus::Ok);
            assert_eq!(auvf_plant_advance(p, 0.5), AuvfStatus::Ok);
        }
        assert_ne!(good, [0.0; 5], "the agent commands something");
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            // a non-finite state
            let mut st = AuvfVehicleState::default();
            auvf_plant_vehicle_state(p, 0, &mut st);
            st.nu[0] = bad;
            assert_eq!(
                auvf_agent_observe(a, 2.0, &st, null(), 0),
                AuvfStatus::InvalidParameter
            );
            assert!(last_error().contains("not finite"), "{}", last_error());
            assert_eq!(auvf_agent_solve(a, null(), 0), AuvfStatus::InvalidState);
            assert!(
                last_error().contains("holds its last command"),
                "{}",
                last_error()
            );
            let mut c = [0.0; 5];
            assert_eq!(auvf_agent_command(a, c.as_mut_ptr()), AuvfStatus::Ok);
            assert_eq!(c, good, "the last good command is held");
            let mut bits = 0;
            assert_eq!(auvf_agent_faults(a, &mut bits), AuvfStatus::Ok);
            assert_ne!(bits & AUVF_FAULT_INPUT_REJECTED, 0);
            // a non-finite contact
            auvf_plant_vehicle_state(p, 0, &mut st);
            let contact = AuvfContact {
                position: [50.0, bad, -100.0],
                radius: 5.0,
                ..AuvfContact::default()
            };
            assert_eq!(
                auvf_agent_observe(a, 2.0, &st, &contact, 1),
                AuvfStatus::InvalidParameter
            );
            assert!(last_error().contains("contacts[0]"), "{}", last_error());
            // a non-finite broadcast
            assert_eq!(auvf_agent_observe(a, 2.0, &st, null(), 0), AuvfStatus::Ok);
            let mut bc = std::mem::zeroed::<AuvfBroadcast>();
            assert_eq!(auvf_agent_broadcast(a, &mut bc), AuvfStatus::Ok);
            bc.sender = 1;
            bc.trajectory[3].position[1] = bad;
            assert_eq!(auvf_agent_solve(a, &bc, 1), AuvfStatus::InvalidParameter);
            assert!(last_error().contains("broadcasts[0]"), "{}", last_error());
            assert_eq!(auvf_agent_command(a, c.as_mut_ptr()), AuvfStatus::Ok);
            assert_eq!(c, good, "the last good command is held");
            assert_eq!(auvf_agent_faults(a, &mut bits), AuvfStatus::Ok);
            assert_ne!(bits & AUVF_FAULT_INPUT_REJECTED, 0);
        }
        // usable afterwards: a valid period clears the fault
        assert_eq!(agent_period(a, p, 2.0), (AuvfStatus::Ok, AuvfStatus::Ok));
        let mut bits = 1;
        assert_eq!(auvf_agent_faults(a, &mut bits), AuvfStatus::Ok);
        assert_eq!(bits, 0);
        // the plant refuses a non-finite command and keeps the last good one
        let (mut twin, mut c) = (null_mut(), [0.0; 5]);
        assert_eq!(
            auvf_plant_new_from_file(path.as_ptr(), &mut twin),
            AuvfStatus::Ok
        );
        auvf_agent_command(a, c.as_mut_ptr());
        assert_eq!(auvf_plant_set_command(p, 0, c.as_ptr()), AuvfStatus::Ok);
        assert_eq!(auvf_plant_set_command(twin, 0, c.as_ptr()), AuvfStatus::Ok);
        let nan = [0.1, f64::NAN, 0.0, 0.0, 0.0];
        assert_eq!(
            auvf_plant_set_command(p, 0, nan.as_ptr()),
            AuvfStatus::InvalidParameter
        );
        assert!(last_error().contains("accel[1]"), "{}", last_error());
        // the twin has been advanced 2 s less: compare the steps only
        let mut before = AuvfVehicleState::default();
        auvf_plant_vehicle_state(p, 0, &mut before);
        assert_eq!(auvf_plant_advance(p, 1.0), AuvfStatus::Ok);
        let mut after = AuvfVehicleState::default();
        auvf_plant_vehicle_state(p, 0, &mut after);
        assert!(after.eta.iter().chain(&after.nu).all(|v| v.is_finite()));
        assert_ne!(
            after.eta, before.eta,
            "still moving under the last good command"
        );
        auvf_plant_free(twin);
        auvf_agent_free(a);
        auvf_plant_free(p);
    }
}

#[test]
fn c_abi_formation_holds_the_command_of_a_vehicle_with_a_rejected_observation() {
    let s = open_water();
    let (_dir, path) = scenario_file(&s);
    // SAFETY: handles from the constructors, buffers of the sizes passed.
    unsafe {
        let (mut p, mut f) = (null_mut(), null_mut());
        assert_eq!(
            auvf_plant_new_from_file(path.as_ptr(), &mut p),
            AuvfStatus::Ok
        );
        assert_eq!(
            auvf_formation_new_from_file(path.as_ptr(), &mut f),
            AuvfStatus::Ok
        );
        let observe_all = |t: f64, nan_for: Option<usize>| {
            let mut rejected = None;
            for v in 0..5 {
                let mut st = AuvfVehicleState::default();
                auvf_plant_vehicle_state(p, v, &mut st);
                if nan_for == Some(v) {
                    st.eta[0] = f64::NAN;
                }
                let r = auvf_formation_observe(f, v, t, &st, null(), 0);
                if r != AuvfStatus::Ok {
                    rejected = Some((v, r, last_error()));
                }
            }
            rejected
        };
        let commands = || {
            (0..5)
                .map(|v| {
                    let mut c = [0.0; 5];
                    assert_eq!(auvf_formation_command(f, v, c.as_mut_ptr()), AuvfStatus::Ok);
                    c
                })
                .collect::<Vec<_>>()
        };
        for k in 0..3 {
            assert!(observe_all(0.5 * k as f64, None).is_none());
            assert_eq!(auvf_formation_step(f), AuvfStatus::Ok);
            for (v, c) in commands().iter().enumerate() {
                auvf_plant_set_command(p, v, c.as_ptr());
            }
            auvf_plant_advance(p, 0.5);
        }
        let before = commands();
        let (v, r, msg) = observe_all(1.5, Some(3)).expect("F3's NaN is refused");
        assert_eq!((v, r), (3, AuvfStatus::InvalidParameter));
        assert!(msg.contains("not finite"), "{msg}");
        assert_ne!(auvf_formation_step(f), AuvfStatus::Ok);
        assert!(
            last_error().contains("holds its last command"),
            "{}",
            last_error()
        );
        let after = commands();
        assert_eq!(after[3], before[3], "F3 holds its last good command");
        assert!(
            (0..5).any(|v| v != 3 && after[v] != before[v]),
            "the others solved"
        );
        let mut bits = 0;
        auvf_formation_faults(f, 3, &mut bits);
        assert_ne!(bits & AUVF_FAULT_INPUT_REJECTED, 0);
        auvf_formation_faults(f, 2, &mut bits);
        assert_eq!(bits & AUVF_FAULT_INPUT_REJECTED, 0);
        // usable afterwards
        auvf_plant_advance(p, 0.5);
        assert!(observe_all(2.0, None).is_none());
        assert_eq!(auvf_formation_step(f), AuvfStatus::Ok, "{}", last_error());
        auvf_formation_faults(f, 3, &mut bits);
        assert_eq!(bits, 0);
        auvf_formation_free(f);
        auvf_plant_free(p);
    }
}

// -------------------------------------------------------------------- FMUs

fn resources() -> String {
    format!("file://{}/scenarios/", env!("CARGO_MANIFEST_DIR"))
}

fn controller(path: &str) -> Instance<AuvFormationController> {
    let guid = xml::guid::<AuvFormationController>().unwrap();
    let mut c = Instance::new("c", &guid, Some(&resources()), false, false, None).unwrap();
    let vr = c.table().value_reference("scenario").unwrap();
    assert_eq!(c.set_string(&[vr], &[path]), Status::Ok);
    assert_eq!(c.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(c.enter_initialization_mode(), Status::Ok);
    assert_eq!(c.exit_initialization_mode(), Status::Ok);
    c
}

fn vrs<M: auv_formation::fmi2::Fmi2Model>(i: &Instance<M>, names: &[String]) -> Vec<u32> {
    names
        .iter()
        .map(|n| {
            i.table()
                .value_reference(n)
                .unwrap_or_else(|| panic!("{n}"))
        })
        .collect()
}

fn state_names(v: usize) -> Vec<String> {
    ETA_NAMES
        .iter()
        .chain(NU_NAMES.iter())
        .map(|(n, _, _)| format!("{}.{n}", auv(v)))
        .collect()
}

fn command_names(v: usize) -> Vec<String> {
    COMMAND_NAMES
        .iter()
        .map(|(n, _, _)| format!("{}.{n}", auv(v)))
        .collect()
}

/// Feed the controller FMU the plant's state and contacts at t.
fn feed(c: &mut Instance<AuvFormationController>, w: &mut OceanWorld, n: usize) {
    let mut buf = Vec::new();
    for v in 0..n {
        let s = w.state(v);
        let x: Vec<f64> = s.eta.iter().chain(&s.nu).copied().collect();
        let r = vrs(c, &state_names(v));
        assert_eq!(c.set_real(&r, &x), Status::Ok);
        w.contacts(v, &mut buf);
        let k = buf.len().min(SONAR_SLOTS);
        let cnt = vrs(c, &[format!("{}.sonar.count", auv(v))]);
        assert_eq!(c.set_integer(&cnt, &[k as i32]), Status::Ok);
        for (j, o) in buf.iter().take(k).enumerate() {
            let names: Vec<String> = SONAR_NAMES
                .iter()
                .map(|(m, _)| format!("{}.sonar[{}].{m}", auv(v), j + 1))
                .collect();
            let r = vrs(c, &names);
            let vals = [o.position[0], o.position[1], o.position[2], o.radius];
            assert_eq!(c.set_real(&r, &vals), Status::Ok);
        }
    }
}

#[test]
fn controller_fmu_reports_a_silent_follower() {
    let mut s = open_water();
    s.faults.broadcast_loss.push(BroadcastLoss {
        vehicle: 2,
        from: 5.0,
    });
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.toml");
    std::fs::write(&path, s.to_toml_string().unwrap()).unwrap();
    let mut c = controller(path.to_str().unwrap());
    let mut w = OceanWorld::new(&s).unwrap();
    let faults = vrs(
        &c,
        &(0..5)
            .map(|v| format!("{}.faults", auv(v)))
            .collect::<Vec<_>>(),
    );
    let mut first = None;
    let mut min_sep = f64::INFINITY;
    for k in 0..30 {
        let t = 0.5 * k as f64;
        feed(&mut c, &mut w, 5);
        assert_eq!(c.do_step(t, 0.5), Status::Ok);
        let mut bits = [0; 5];
        assert_eq!(c.get_integer(&faults, &mut bits), Status::Ok);
        if bits[2] as u32 & AUVF_FAULT_BROADCAST_LOST != 0 && first.is_none() {
            first = Some(t);
        }
        assert_eq!(bits[1] as u32 & AUVF_FAULT_BROADCAST_LOST, 0);
        for v in 0..5 {
            let mut a = [0.0; 5];
            assert_eq!(c.get_real(&vrs(&c, &command_names(v)), &mut a), Status::Ok);
            w.set_command(v, a).unwrap();
        }
        for _ in 0..10 {
            w.advance(0.05).unwrap();
        }
        for i in 0..5 {
            for j in 0..i {
                let (a, b) = (w.state(i).position(), w.state(j).position());
                let d =
                    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
                min_sep = min_sep.min(d);
            }
        }
    }
    let t = first.expect("auv[3].faults reports the lost broadcast");
    assert!((10.0..=10.5).contains(&t), "reported at {t} s");
    assert!(min_sep > s.zones.vehicle_danger, "{min_sep}");
}

#[test]
fn controller_fmu_refuses_non_finite_inputs_and_holds_its_commands() {
    let s = open_water();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.toml");
    std::fs::write(&path, s.to_toml_string().unwrap()).unwrap();
    let mut c = controller(path.to_str().unwrap());
    let mut w = OceanWorld::new(&s).unwrap();
    let cmd = vrs(&c, &command_names(1));
    let mut saved = Vec::new();
    let mut good = [0.0; 5];
    for k in 0..4 {
        let t = 0.5 * k as f64;
        feed(&mut c, &mut w, 5);
        assert_eq!(c.do_step(t, 0.5), Status::Ok);
        assert_eq!(c.get_real(&cmd, &mut good), Status::Ok);
        for v in 0..5 {
            let mut a = [0.0; 5];
            c.get_real(&vrs(&c, &command_names(v)), &mut a);
            w.set_command(v, a).unwrap();
        }
        w.advance(0.5).unwrap();
    }
    assert_eq!(c.save_state(&mut saved), Status::Ok);
    let x = vrs(&c, &state_names(1));
    for bad in [f64::NAN, f64::INFINITY] {
        assert_eq!(c.set_real(&x[..1], &[bad]), Status::Error);
        assert_eq!(c.state(), State::Error);
        let mut held = [0.0; 5];
        assert_eq!(
            c.get_real(&cmd, &mut held),
            Status::Ok,
            "outputs stay readable"
        );
        assert_eq!(held, good, "the last good commands are held");
        assert_eq!(
            c.do_step(2.0, 0.5),
            Status::Error,
            "no step in the Error state"
        );
        // usable again from the state saved before the bad input
        assert_eq!(c.restore_state(&saved), Status::Ok);
        assert_eq!(c.state(), State::StepComplete);
    }
    feed(&mut c, &mut w, 5);
    assert_eq!(c.do_step(2.0, 0.5), Status::Ok);
    let mut next = [0.0; 5];
    assert_eq!(c.get_real(&cmd, &mut next), Status::Ok);
    assert!(next.iter().all(|v| v.is_finite()));
    assert_eq!(c.reset(), Status::Ok, "and fmi2Reset works as well");
}

#[test]
fn plant_fmu_refuses_a_non_finite_acceleration_and_keeps_the_last_good_one() {
    let guid = xml::guid::<AuvFormationPlant>().unwrap();
    let make = || {
        let mut p =
            Instance::<AuvFormationPlant>::new("p", &guid, Some(&resources()), false, false, None)
                .unwrap();
        assert_eq!(p.setup_experiment(None, 0.0, None), Status::Ok);
        assert_eq!(p.enter_initialization_mode(), Status::Ok);
        assert_eq!(p.exit_initialization_mode(), Status::Ok);
        p
    };
    let (mut p, mut twin) = (make(), make());
    let acc = vrs(&p, &command_names(0));
    let good = [0.2, 0.0, 0.1, 0.0, 0.05];
    for i in [&mut p, &mut twin] {
        assert_eq!(i.set_real(&acc, &good), Status::Ok);
        assert_eq!(i.do_step(0.0, 0.5), Status::Ok);
    }
    let mut saved = Vec::new();
    assert_eq!(p.save_state(&mut saved), Status::Ok);
    for bad in [f64::NAN, f64::NEG_INFINITY] {
        assert_eq!(p.set_real(&acc, &[0.1, bad, 0.0, 0.0, 0.0]), Status::Error);
        let mut held = [0.0; 5];
        assert_eq!(p.get_real(&acc, &mut held), Status::Ok);
        assert_eq!(held, good, "no value of the refused call was applied");
        assert_eq!(p.restore_state(&saved), Status::Ok);
    }
    // the restored plant continues with the last good input, like its twin
    assert_eq!(p.do_step(0.5, 0.5), Status::Ok);
    assert_eq!(twin.do_step(0.5, 0.5), Status::Ok);
    let pos = vrs(&p, &state_names(0));
    let (mut a, mut b) = ([0.0; 10], [0.0; 10]);
    assert_eq!(p.get_real(&pos, &mut a), Status::Ok);
    assert_eq!(twin.get_real(&pos, &mut b), Status::Ok);
    assert_eq!(a, b);
}

/// The measurement behind the actuator threshold (`docs/reliability.md`):
/// the filtered residual of every vehicle in the paper's run, healthy and
/// with F2's main thruster, bow lateral thruster or vertical rudder stuck
/// from 60 s. Long: `cargo test --release --test reliability_faults --
/// --ignored --nocapture`.
#[test]
#[ignore = "the paper's full run four times; a measurement, run by hand"]
fn actuator_residuals_of_the_paper_run() {
    let trace = |s: &Scenario, secs: f64| {
        let mut f = build_formation(s, s.seed).unwrap();
        let mut w = OceanWorld::new(s).unwrap();
        let dt = s.simulation.control_period;
        let sub = (dt / s.simulation.plant_step).round() as usize;
        let n = w.vehicle_count();
        let (mut worst, mut first) = (vec![0.0f64; n], vec![None; n]);
        let mut contacts = Vec::new();
        for k in 0..(secs / dt) as usize {
            let t = k as f64 * dt;
            for i in 0..n {
                let st = w.state(i);
                w.contacts(i, &mut contacts);
                f.observe(i, t, st, &contacts).unwrap();
                let m = f.actuator_monitor(i).unwrap();
                if t > 5.0 {
                    worst[i] = worst[i].max(m.residual());
                }
                if m.faulty() && first[i].is_none() {
                    first[i] = Some(t);
                }
            }
            let _ = f.step();
            for i in 0..n {
                w.set_command(i, f.command(i).unwrap()).unwrap();
            }
            for _ in 0..sub {
                w.advance(dt / sub as f64).unwrap();
            }
        }
        (worst, first)
    };
    let (healthy, first) = trace(&Scenario::paper(), 400.0);
    println!("healthy: largest residual after 5 s {healthy:?}, flagged {first:?}");
    assert!(first.iter().all(|f| f.is_none()));
    for (act, value) in [
        (ActuatorName::Main, 0.0),
        (ActuatorName::LateralBow, 0.0),
        (ActuatorName::RudderVertical, 15.0),
    ] {
        let mut s = Scenario::paper();
        s.faults.stuck_actuator.push(StuckActuator {
            vehicle: 2,
            actuator: act,
            from: 60.0,
            value,
        });
        let (r, first) = trace(&s, 150.0);
        println!("{act:?} stuck at {value}: largest residual {r:?}, flagged {first:?}");
    }
}
