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
    s.detect(P, PSI, earth(m), r).is_some()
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
        .detect(P, PSI, earth(polar(50.0, 20.0, 0.0)), r)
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
