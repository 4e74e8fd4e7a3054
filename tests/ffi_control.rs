//! The agent, formation and metrics C ABI through its C signatures: a short
//! closed loop, agents equal to the formation, wrong call order, and every
//! NULL / invalid-input path.

use auv_formation::ffi::control::*;
use auv_formation::ffi::plant::*;
use auv_formation::ffi::{auvf_last_error, auvf_scenario_config_default, AuvfStatus};
use std::ffi::{CStr, CString};
use std::ptr;

fn last_error() -> String {
    let mut buf = [0 as std::ffi::c_char; 512];
    unsafe { auvf_last_error(buf.as_mut_ptr(), buf.len(), ptr::null_mut()) };
    unsafe { CStr::from_ptr(buf.as_ptr()) }
        .to_str()
        .unwrap()
        .to_string()
}

fn paper_path() -> CString {
    CString::new(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper.toml")).unwrap()
}

fn observe_all(p: *mut AuvfPlant, f: *mut AuvfFormation, t: f64) {
    let mut n = 0;
    unsafe { auvf_plant_vehicle_count(p, &mut n) };
    let mut cs = [AuvfContact::default(); 32];
    for i in 0..n {
        let mut s = AuvfVehicleState::default();
        assert_eq!(
            unsafe { auvf_plant_vehicle_state(p, i, &mut s) },
            AuvfStatus::Ok
        );
        let mut nc = 0;
        assert_eq!(
            unsafe { auvf_plant_sonar_contacts(p, i, cs.as_mut_ptr(), cs.len(), &mut nc) },
            AuvfStatus::Ok
        );
        assert_eq!(
            unsafe { auvf_formation_observe(f, i, t, &s, cs.as_ptr(), nc) },
            AuvfStatus::Ok,
            "{}",
            last_error()
        );
    }
}

#[test]
fn short_closed_loop_with_metrics() {
    let cfg = auvf_scenario_config_default();
    let (mut p, mut f, mut m) = (ptr::null_mut(), ptr::null_mut(), ptr::null_mut());
    assert_eq!(unsafe { auvf_plant_new(&cfg, &mut p) }, AuvfStatus::Ok);
    assert_eq!(
        unsafe { auvf_formation_new(&cfg, &mut f) },
        AuvfStatus::Ok,
        "{}",
        last_error()
    );
    assert_eq!(unsafe { auvf_metrics_new(p, &mut m) }, AuvfStatus::Ok);
    // Wrong order: stepping before observing.
    assert_eq!(unsafe { auvf_formation_step(f) }, AuvfStatus::InvalidState);
    assert!(last_error().contains("observe"), "{}", last_error());
    let mut rep = AuvfAgentReport::default();
    assert_eq!(
        unsafe { auvf_formation_report(f, 0, &mut rep) },
        AuvfStatus::InvalidState
    );
    let mut count = 0;
    assert_eq!(
        unsafe { auvf_formation_vehicle_count(f, &mut count) },
        AuvfStatus::Ok
    );
    assert_eq!(count, 5);
    for k in 0..6 {
        let t = k as f64 * 0.5;
        observe_all(p, f, t);
        assert_eq!(
            unsafe { auvf_metrics_record_period(m, p, f, t) },
            AuvfStatus::Ok
        );
        assert_eq!(
            unsafe { auvf_formation_step(f) },
            AuvfStatus::Ok,
            "{}",
            last_error()
        );
        assert_eq!(unsafe { auvf_metrics_record_solves(m, f) }, AuvfStatus::Ok);
        for i in 0..5 {
            let mut c = [0.0; 5];
            assert_eq!(
                unsafe { auvf_formation_command(f, i, c.as_mut_ptr()) },
                AuvfStatus::Ok
            );
            assert!(c.iter().all(|v| v.is_finite()));
            assert_eq!(
                unsafe { auvf_plant_set_command(p, i, c.as_ptr()) },
                AuvfStatus::Ok
            );
        }
        for _ in 0..10 {
            assert_eq!(unsafe { auvf_plant_advance(p, 0.05) }, AuvfStatus::Ok);
            assert_eq!(
                unsafe { auvf_metrics_record_safety(m, p, 0.05) },
                AuvfStatus::Ok
            );
        }
    }
    assert_eq!(
        unsafe { auvf_formation_report(f, 0, &mut rep) },
        AuvfStatus::Ok
    );
    assert!(rep.window >= 1 && rep.evaluations > 0 && rep.cost.is_finite());
    let mut s = AuvfSummary::default();
    assert_eq!(unsafe { auvf_metrics_summary(m, &mut s) }, AuvfStatus::Ok);
    assert_eq!(s.steps, 6);
    assert_eq!(s.danger_entries, 0);
    assert!(s.iae.is_finite() && s.min_separation > 5.0);
    unsafe {
        auvf_metrics_free(m);
        auvf_formation_free(f);
        auvf_plant_free(p);
    }
}

#[test]
fn agents_match_the_formation_and_check_their_inputs() {
    let path = paper_path();
    let cfg = auvf_scenario_config_default();
    let (mut p, mut f) = (ptr::null_mut(), ptr::null_mut());
    assert_eq!(
        unsafe { auvf_plant_new_from_file(path.as_ptr(), &mut p) },
        AuvfStatus::Ok
    );
    assert_eq!(unsafe { auvf_formation_new(&cfg, &mut f) }, AuvfStatus::Ok);
    let mut agents = [ptr::null_mut(); 5];
    for (i, a) in agents.iter_mut().enumerate() {
        assert_eq!(
            unsafe { auvf_agent_new_from_file(path.as_ptr(), i, a) },
            AuvfStatus::Ok
        );
    }
    let mut b = std::mem::MaybeUninit::<AuvfBroadcast>::uninit();
    assert_eq!(
        unsafe { auvf_agent_broadcast(agents[0], b.as_mut_ptr()) },
        AuvfStatus::InvalidState
    );
    assert_eq!(
        unsafe { auvf_agent_solve(agents[0], ptr::null(), 0) },
        AuvfStatus::InvalidState
    );
    let mut bad = ptr::null_mut();
    assert_eq!(
        unsafe { auvf_agent_new_from_file(path.as_ptr(), 5, &mut bad) },
        AuvfStatus::InvalidParameter
    );
    assert!(last_error().contains("out of range"));
    let mut via_cfg = ptr::null_mut();
    assert_eq!(
        unsafe { auvf_agent_new(&cfg, 2, &mut via_cfg) },
        AuvfStatus::Ok
    );
    assert_eq!(
        unsafe { auvf_agent_new(ptr::null(), 2, &mut via_cfg) },
        AuvfStatus::NullParameter
    );
    assert!(via_cfg.is_null());
    for k in 0..4 {
        let t = k as f64 * 0.5;
        observe_all(p, f, t);
        let mut inbox = Vec::new();
        let mut seen = Vec::new();
        for (i, a) in agents.iter().enumerate() {
            let mut s = AuvfVehicleState::default();
            unsafe { auvf_plant_vehicle_state(p, i, &mut s) };
            let mut cs = [AuvfContact::default(); 32];
            let mut nc = 0;
            unsafe { auvf_plant_sonar_contacts(p, i, cs.as_mut_ptr(), cs.len(), &mut nc) };
            assert_eq!(
                unsafe { auvf_agent_observe(*a, t, &s, cs.as_ptr(), nc) },
                AuvfStatus::Ok
            );
            let mut b = std::mem::MaybeUninit::<AuvfBroadcast>::uninit();
            assert_eq!(
                unsafe { auvf_agent_broadcast(*a, b.as_mut_ptr()) },
                AuvfStatus::Ok
            );
            inbox.push(unsafe { b.assume_init() });
            seen.push(cs[..nc].to_vec());
        }
        // share_contacts (the default): the others' contacts, in vehicle order
        for (i, a) in agents.iter().enumerate() {
            for (j, cs) in seen.iter().enumerate() {
                if j != i && !cs.is_empty() {
                    assert_eq!(
                        unsafe { auvf_agent_share_contacts(*a, t, cs.as_ptr(), cs.len()) },
                        AuvfStatus::Ok
                    );
                }
            }
        }
        assert_eq!(unsafe { auvf_formation_step(f) }, AuvfStatus::Ok);
        for (i, a) in agents.iter().enumerate() {
            assert_eq!(
                unsafe { auvf_agent_solve(*a, inbox.as_ptr(), inbox.len()) },
                AuvfStatus::Ok
            );
            let (mut c, mut r) = ([0.0; 5], [0.0; 5]);
            unsafe { auvf_agent_command(*a, c.as_mut_ptr()) };
            unsafe { auvf_formation_command(f, i, r.as_mut_ptr()) };
            assert_eq!(
                c.map(f64::to_bits),
                r.map(f64::to_bits),
                "vehicle {i} period {k}"
            );
            unsafe { auvf_plant_set_command(p, i, c.as_ptr()) };
        }
        unsafe { auvf_plant_advance(p, 0.5) };
    }
    let mut rep = AuvfAgentReport::default();
    assert_eq!(
        unsafe { auvf_agent_report(agents[1], &mut rep) },
        AuvfStatus::Ok
    );
    // Bad inputs leave the agent usable.
    let mut s = AuvfVehicleState::default();
    unsafe { auvf_plant_vehicle_state(p, 0, &mut s) };
    let nan = AuvfVehicleState {
        eta: [f64::NAN, 0.0, 0.0, 0.0, 0.0],
        ..s
    };
    assert_eq!(
        unsafe { auvf_agent_observe(agents[0], 2.0, &nan, ptr::null(), 0) },
        AuvfStatus::InvalidParameter
    );
    let bad_contact = AuvfContact {
        radius: -1.0,
        ..AuvfContact::default()
    };
    assert_eq!(
        unsafe { auvf_agent_observe(agents[0], 2.0, &s, &bad_contact, 1) },
        AuvfStatus::InvalidParameter
    );
    assert!(last_error().contains("contacts[0]"));
    assert_eq!(
        unsafe { auvf_agent_observe(agents[0], 2.0, &s, ptr::null(), 3) },
        AuvfStatus::NullParameter
    );
    assert_eq!(
        unsafe { auvf_agent_observe(agents[0], 0.5, &s, ptr::null(), 0) },
        AuvfStatus::InvalidParameter
    );
    assert!(last_error().contains("before"), "{}", last_error());
    assert_eq!(
        unsafe { auvf_agent_observe(agents[0], 2.0, &s, ptr::null(), 0) },
        AuvfStatus::Ok
    );
    // shared contacts: checked like the agent's own, of its own instant only
    let contact = AuvfContact {
        position: [50.0, 0.0, -100.0],
        radius: 5.0,
        ..AuvfContact::default()
    };
    assert_eq!(
        unsafe { auvf_agent_share_contacts(ptr::null_mut(), 2.0, &contact, 1) },
        AuvfStatus::NullParameter
    );
    assert_eq!(
        unsafe { auvf_agent_share_contacts(agents[0], 2.0, ptr::null(), 1) },
        AuvfStatus::NullParameter
    );
    assert_eq!(
        unsafe { auvf_agent_share_contacts(agents[0], 2.0, &bad_contact, 1) },
        AuvfStatus::InvalidParameter
    );
    assert!(last_error().contains("contacts[0]"), "{}", last_error());
    assert_eq!(
        unsafe { auvf_agent_share_contacts(agents[0], 1.5, &contact, 1) },
        AuvfStatus::InvalidParameter
    );
    assert!(
        last_error().contains("measurement time"),
        "{}",
        last_error()
    );
    assert_eq!(
        unsafe { auvf_agent_share_contacts(agents[0], 2.0, &contact, 1) },
        AuvfStatus::Ok
    );
    assert_eq!(
        unsafe { auvf_agent_observe(agents[0], 2.5, &nan, ptr::null(), 0) },
        AuvfStatus::InvalidParameter
    );
    assert_eq!(
        unsafe { auvf_agent_share_contacts(agents[0], 2.0, &contact, 1) },
        AuvfStatus::InvalidState
    );
    assert!(last_error().contains("rejected"), "{}", last_error());
    assert_eq!(
        unsafe { auvf_agent_observe(agents[0], 2.5, &s, ptr::null(), 0) },
        AuvfStatus::Ok
    );
    assert_eq!(
        unsafe { auvf_agent_share_contacts(agents[0], 2.5, &contact, 1) },
        AuvfStatus::Ok
    );
    assert_eq!(
        unsafe { auvf_agent_command(agents[0], ptr::null_mut()) },
        AuvfStatus::NullParameter
    );
    for a in agents {
        unsafe { auvf_agent_free(a) };
    }
    unsafe {
        auvf_agent_free(ptr::null_mut());
        auvf_formation_free(f);
        auvf_plant_free(p);
    }
}

#[test]
fn formation_null_and_range_errors() {
    let mut f = ptr::null_mut();
    assert_eq!(
        unsafe { auvf_formation_new(ptr::null(), &mut f) },
        AuvfStatus::NullParameter
    );
    assert_eq!(
        unsafe { auvf_formation_new_from_file(ptr::null(), &mut f) },
        AuvfStatus::NullParameter
    );
    let cfg = auvf_scenario_config_default();
    assert_eq!(
        unsafe { auvf_formation_new(&cfg, ptr::null_mut()) },
        AuvfStatus::NullParameter
    );
    assert_eq!(unsafe { auvf_formation_new(&cfg, &mut f) }, AuvfStatus::Ok);
    let s = AuvfVehicleState::default();
    assert_eq!(
        unsafe { auvf_formation_observe(f, 7, 0.0, &s, ptr::null(), 0) },
        AuvfStatus::InvalidParameter
    );
    assert!(last_error().contains("out of range"));
    assert_eq!(
        unsafe { auvf_formation_observe(f, 0, 0.0, ptr::null(), ptr::null(), 0) },
        AuvfStatus::NullParameter
    );
    // a lead outside 0..=T (0.5 s) or not finite is refused; within, accepted
    for bad in [f64::NAN, -0.1, 0.6, f64::INFINITY] {
        assert_eq!(
            unsafe { auvf_formation_observe_ahead(f, 0, 0.0, &s, ptr::null(), 0, bad) },
            AuvfStatus::InvalidParameter,
            "lead {bad}"
        );
        assert!(last_error().contains("lead"), "{}", last_error());
    }
    assert_eq!(
        unsafe { auvf_formation_observe_ahead(f, 0, 0.0, &s, ptr::null(), 0, 0.25) },
        AuvfStatus::Ok,
        "{}",
        last_error()
    );
    assert_eq!(
        unsafe { auvf_formation_set_link(f, 9, false) },
        AuvfStatus::InvalidParameter
    );
    assert_eq!(
        unsafe { auvf_formation_set_link(f, 1, false) },
        AuvfStatus::Ok
    );
    assert_eq!(
        unsafe { auvf_formation_step(ptr::null_mut()) },
        AuvfStatus::NullParameter
    );
    let mut m = ptr::null_mut();
    assert_eq!(
        unsafe { auvf_metrics_new(ptr::null(), &mut m) },
        AuvfStatus::NullParameter
    );
    let mut sum = AuvfSummary::default();
    assert_eq!(
        unsafe { auvf_metrics_summary(ptr::null(), &mut sum) },
        AuvfStatus::NullParameter
    );
    unsafe {
        auvf_formation_free(f);
        auvf_formation_free(ptr::null_mut());
        auvf_metrics_free(ptr::null_mut());
    }
}
