//! Sonar geometry (Eq. 6): just inside / just outside each boundary of the
//! cone, behind the vehicle, beyond range, for both detection rules.

use auv_formation::config::{CurrentKind, ObstacleConfig, Scenario, SonarConfig, SonarDetection};
use auv_formation::plant::{Contact, Ocean, Sonar};

const PSI: f64 = 0.5; // a non-trivial heading, rad
const P: [f64; 3] = [3.0, -4.0, -100.0];

/// Heading-frame point → earth frame for the vehicle at `P` with yaw `PSI`.
fn earth(m: [f64; 3]) -> [f64; 3] {
    let (s, c) = PSI.sin_cos();
    [
        P[0] + c * m[0] - s * m[1],
        P[1] + s * m[0] + c * m[1],
        P[2] + m[2],
    ]
}

fn sonar(rule: SonarDetection) -> Sonar {
    Sonar::new(&SonarConfig {
        detection: rule,
        ..SonarConfig::default()
    })
}

fn seen(s: &Sonar, m: [f64; 3], r: f64) -> bool {
    s.detect(P, PSI, 0.0, earth(m), r).is_some()
}

fn polar(range: f64, bearing_deg: f64, elev_deg: f64) -> [f64; 3] {
    let (b, e) = (bearing_deg.to_radians(), elev_deg.to_radians());
    [
        range * e.cos() * b.cos(),
        range * e.cos() * b.sin(),
        range * e.sin(),
    ]
}

#[test]
fn centre_rule_boundaries() {
    let s = sonar(SonarDetection::Centre);
    let emax = 30f64.to_radians().sin().atan().to_degrees(); // Eq. 6 as written
    let eps = 1e-3;
    for sign in [-1.0, 1.0] {
        assert!(seen(&s, polar(50.0, sign * (15.0 - eps), 0.0), 1.0));
        assert!(!seen(&s, polar(50.0, sign * (15.0 + eps), 0.0), 1.0));
        assert!(seen(&s, polar(50.0, 0.0, sign * (emax - eps)), 1.0));
        assert!(!seen(&s, polar(50.0, 0.0, sign * (emax + eps)), 1.0));
        // a corner of the box
        assert!(seen(
            &s,
            polar(80.0, sign * (15.0 - eps), sign * (emax - eps)),
            1.0
        ));
        assert!(!seen(
            &s,
            polar(80.0, sign * (15.0 + eps), sign * (emax - eps)),
            1.0
        ));
    }
    assert!(seen(&s, polar(100.0 - eps, 0.0, 0.0), 1.0));
    assert!(!seen(&s, polar(100.0 + eps, 0.0, 0.0), 1.0));
    // behind, and beside
    assert!(!seen(&s, [-50.0, 0.0, 0.0], 1.0));
    assert!(!seen(&s, [-1e-6, 0.0, 0.0], 1.0));
    assert!(!seen(&s, [0.0, 30.0, 0.0], 1.0));
    // the centre rule ignores the radius
    assert!(!seen(&s, polar(50.0, 15.0 + eps, 0.0), 40.0));
}

#[test]
fn any_part_rule_boundaries() {
    let s = sonar(SonarDetection::AnyPart);
    let r = 10.0;
    let eps = 1e-3;
    let bm = 15f64.to_radians();
    let em = 30f64.to_radians().sin().atan();
    for sign in [-1.0f64, 1.0] {
        // bearing edge: centre at distance r ± eps from the edge plane
        let b = sign * bm;
        let edge = [60.0 * b.cos(), 60.0 * b.sin(), 0.0];
        let out = [-b.sin() * sign, b.cos() * sign, 0.0];
        let at = |d: f64| [edge[0] + d * out[0], edge[1] + d * out[1], 0.0];
        assert!(seen(&s, at(r - eps), r), "bearing {sign}");
        assert!(!seen(&s, at(r + eps), r), "bearing {sign}");
        // elevation edge (the cone e = ±e_max), in the bearing-0 plane
        let e = sign * em;
        let edge = [60.0 * e.cos(), 0.0, 60.0 * e.sin()];
        let out = [-e.sin() * sign, 0.0, e.cos() * sign];
        let at = |d: f64| [edge[0] + d * out[0], 0.0, edge[2] + d * out[2]];
        assert!(seen(&s, at(r - eps), r), "elevation {sign}");
        assert!(!seen(&s, at(r + eps), r), "elevation {sign}");
    }
    // range: the sphere's near side crosses R_v = 100
    assert!(seen(&s, [100.0 + r - eps, 0.0, 0.0], r));
    assert!(!seen(&s, [100.0 + r + eps, 0.0, 0.0], r));
    // beyond range at the bearing edge: the nearest point is the rim R_v·û
    let b = bm;
    let rim = [100.0 * b.cos(), 100.0 * b.sin(), 0.0];
    let dir = [b.cos() + (-b.sin()), b.sin() + b.cos(), 0.0];
    let n = (dir[0] * dir[0] + dir[1] * dir[1]).sqrt();
    let at = |d: f64| [rim[0] + d * dir[0] / n, rim[1] + d * dir[1] / n, 0.0];
    assert!(seen(&s, at(r - eps), r));
    assert!(!seen(&s, at(r + eps), r));
    // behind: only a sphere reaching the vehicle's position counts
    assert!(!seen(&s, [-(r + eps), 0.0, 0.0], r));
    assert!(seen(&s, [-(r - eps), 0.0, 0.0], r));
    assert!(!seen(&s, [-60.0, 5.0, 0.0], r));
    // a sphere straddling the cone's edge with its centre outside is seen
    assert!(seen(&s, polar(50.0, 20.0, 0.0), r));
    assert!(sonar(SonarDetection::Centre)
        .detect(P, PSI, 0.0, earth(polar(50.0, 20.0, 0.0)), r)
        .is_none());
}

#[test]
fn ocean_reports_contacts_without_identity() {
    let mut sc = Scenario::default();
    sc.vehicles.truncate(1);
    sc.vehicles[0].position = P;
    sc.vehicles[0].yaw_deg = PSI.to_degrees();
    sc.current.kind = CurrentKind::None;
    let mk = |name: &str, m: [f64; 3], radius: f64| ObstacleConfig::fixed(name, earth(m), radius);
    sc.obstacles = vec![
        mk("ahead-left", polar(60.0, 10.0, 5.0), 5.0),
        mk("behind", [-60.0, 0.0, 0.0], 5.0),
        mk("far", [150.0, 0.0, 0.0], 5.0),
        mk("ahead-right", polar(90.0, -5.0, -10.0), 8.0),
    ];
    let o = Ocean::new(&sc).unwrap();
    let mut out: Vec<Contact> = Vec::with_capacity(4);
    let cap = out.capacity();
    o.sonar_contacts(0, &mut out).unwrap();
    assert_eq!(out.len(), 2);
    assert_eq!(out.capacity(), cap);
    let c = &out[0];
    assert!((c.range - 60.0).abs() < 1e-9);
    assert!((c.bearing - 10f64.to_radians()).abs() < 1e-12);
    assert!((c.elevation - 5f64.to_radians()).abs() < 1e-12);
    assert_eq!(c.radius, 5.0);
    assert!(out[1].bearing < 0.0 && out[1].elevation < 0.0);
    assert!(o.sonar_contacts(3, &mut out).is_err());
}

fn panning(amplitude_deg: f64, rate_deg: f64) -> Sonar {
    Sonar::new(&SonarConfig {
        pan_amplitude_deg: amplitude_deg,
        pan_rate_deg: rate_deg,
        ..SonarConfig::default()
    })
}

#[test]
fn the_head_pans_as_a_triangle_wave() {
    // ±90° at 60°/s: a quarter period is 1.5 s
    let s = panning(90.0, 60.0);
    let a = 90f64.to_radians();
    for (t, want) in [
        (0.0, 0.0),
        (0.75, a / 2.0),
        (1.5, a),
        (2.25, a / 2.0),
        (3.0, 0.0),
        (4.5, -a),
        (6.0, 0.0),
        (7.5, a),
        (-1.5, -a),
    ] {
        assert!(
            (s.pan(t) - want).abs() < 1e-12,
            "pan({t}) = {}, expected {want}",
            s.pan(t)
        );
    }
    // within the amplitude, and never faster than the rate
    let (rate, h) = (60f64.to_radians(), 0.01);
    for k in 0..2000 {
        let t = k as f64 * 0.013;
        assert!(s.pan(t).abs() <= a + 1e-12);
        assert!((s.pan(t + h) - s.pan(t)).abs() <= rate * h + 1e-12);
    }
    assert!((s.look(0.4, 1.5) - (0.4 + a)).abs() < 1e-12);
    let fixed = panning(0.0, 60.0);
    assert_eq!(fixed.pan(3.3), 0.0);
    assert_eq!(fixed.look(0.4, 3.3), 0.4);
}

#[test]
fn a_panning_head_sees_aside_and_reports_heading_frame_bearings() {
    let s = panning(90.0, 60.0);
    let target = earth(polar(50.0, 60.0, 0.0));
    // at t = 0 the head looks ahead: 60° to the left is outside its ±15°
    assert!(s.detect(P, PSI, 0.0, target, 1.0).is_none());
    // at t = 1 s the head points 60° to the left
    let c = s.detect(P, PSI, 1.0, target, 1.0).expect("seen");
    assert!((c.bearing - 60f64.to_radians()).abs() < 1e-12);
    assert!((c.range - 50.0).abs() < 1e-9);
    assert!(c.elevation.abs() < 1e-12);
    // at t = 4 s it points 60° to the right
    assert!(s.detect(P, PSI, 4.0, target, 1.0).is_none());
    let right = earth(polar(50.0, -60.0, 0.0));
    let c = s.detect(P, PSI, 4.0, right, 1.0).expect("seen");
    assert!((c.bearing + 60f64.to_radians()).abs() < 1e-12);
    // a head fixed to the hull never sees it
    let fixed = panning(0.0, 60.0);
    assert!((0..100).all(|k| fixed.detect(P, PSI, k as f64 * 0.1, target, 1.0).is_none()));
}

#[test]
fn pan_settings_are_validated() {
    for (amplitude, rate, ok) in [
        (90.0, 60.0, true),
        (0.0, 60.0, true),
        (180.0, 10.0, true),
        (180.5, 10.0, false),
        (-1.0, 10.0, false),
        (f64::NAN, 10.0, false),
        (90.0, 0.0, false),
        (90.0, -5.0, false),
        (90.0, f64::INFINITY, false),
    ] {
        let cfg = SonarConfig {
            pan_amplitude_deg: amplitude,
            pan_rate_deg: rate,
            ..SonarConfig::default()
        };
        assert_eq!(
            cfg.validate().is_ok(),
            ok,
            "pan_amplitude_deg {amplitude}, pan_rate_deg {rate}"
        );
    }
}
