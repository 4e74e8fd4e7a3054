//! Scenario files: the shipped paper scenario equals the defaults, and each
//! kind of invalid file is rejected with an error naming the field.

use auv_formation::config::Scenario;
use auv_formation::Error;

fn paper_text() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper.toml"))
        .expect("scenarios/paper.toml is shipped")
}

#[test]
fn paper_file_equals_defaults() {
    let s = Scenario::load(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper.toml")).unwrap();
    assert_eq!(s, Scenario::default());
    assert_eq!(s.vehicles.len(), 5);
    assert_eq!(s.obstacles.len(), 4);
    assert_eq!(s.leader_index(), 0);
}

#[test]
fn empty_file_is_the_paper_scenario() {
    assert_eq!(Scenario::from_toml_str("").unwrap(), Scenario::default());
}

#[test]
fn round_trip_through_toml() {
    let s = Scenario::default();
    let text = s.to_toml_string().unwrap();
    assert_eq!(Scenario::from_toml_str(&text).unwrap(), s);
}

/// Replace the first occurrence of `from` in the paper file by `to` and parse.
fn edited(from: &str, to: &str) -> Error {
    let text = paper_text();
    assert!(text.contains(from), "test edit `{from}` not found");
    Scenario::from_toml_str(&text.replacen(from, to, 1)).unwrap_err()
}

fn config_field(e: Error) -> (String, String) {
    match e {
        Error::Config { field, reason } => (field, reason),
        other => panic!("expected a config error, got {other}"),
    }
}

#[test]
fn unknown_key_is_rejected_by_name() {
    let e = edited(
        "stop_at_goal = true",
        "stop_at_goal = true\nstop_at_gaol = false",
    );
    match e {
        Error::Parse { message, .. } => assert!(message.contains("stop_at_gaol"), "{message}"),
        other => panic!("expected a parse error, got {other}"),
    }
    let e = Scenario::from_toml_str(
        "[[obstacles]]\nname = \"A\"\ncenter = [0,0,0]\nradius = 1.0\ncolour = \"red\"\n",
    )
    .unwrap_err();
    assert!(e.to_string().contains("colour"), "{e}");
}

#[test]
fn removed_keys_are_rejected_by_name() {
    // Keys whose only other values were retired: a file that still sets one
    // is refused with an error naming the key and where it stands.
    for (section, key, value) in [
        ("controller", "detour_planner", "\"lattice\""),
        ("controller", "heading_along_motion", "true"),
        ("controller", "track_reachable_set", "true"),
        ("optimizer", "amplitude_schedule", "\"success\""),
        ("optimizer", "gaussian_mutation", "\"scale\""),
        ("optimizer", "levy_sampler", "\"ziggurat\""),
    ] {
        let text = format!("{}\n[{section}]\n{key} = {value}\n", paper_text());
        match Scenario::from_toml_str(&text).unwrap_err() {
            Error::Parse { message, .. } => {
                assert!(
                    message.contains(&format!("unknown field `{key}`")),
                    "{message}"
                );
                assert!(message.contains(&format!("{key} = {value}")), "{message}");
            }
            other => panic!("expected a parse error for {key}, got {other}"),
        }
    }
}

#[test]
fn nan_is_rejected() {
    let (f, r) = config_field(edited("radius = 15.0", "radius = nan"));
    assert_eq!(f, "obstacles[0].radius");
    assert!(r.contains("finite"), "{r}");
    let (f, _) = config_field(edited(
        "position = [250.0, 0.0, -100.0]",
        "position = [250.0, inf, -100.0]",
    ));
    assert_eq!(f, "goal.position[1]");
}

#[test]
fn negative_radius_is_rejected() {
    let (f, r) = config_field(edited("radius = 22.0", "radius = -22.0"));
    assert_eq!(f, "obstacles[1].radius");
    assert!(r.contains("> 0"), "{r}");
}

#[test]
fn no_vehicles_is_rejected() {
    let mut s = Scenario::default();
    s.vehicles.clear();
    let (f, r) = config_field(s.validate().unwrap_err());
    assert_eq!(f, "vehicles");
    assert!(r.contains("no vehicles"), "{r}");
}

#[test]
fn no_leader_and_two_leaders_are_rejected() {
    let (f, r) = config_field(edited("role = \"leader\"", "role = \"follower\""));
    assert_eq!(f, "vehicles");
    assert!(r.contains("no leader"), "{r}");
    let (f, r) = config_field(edited("role = \"follower\"", "role = \"leader\""));
    assert_eq!(f, "vehicles[1].role");
    assert!(r.contains("second leader"), "{r}");
}

#[test]
fn overlapping_start_positions_are_rejected() {
    let (f, r) = config_field(edited(
        "position = [-20.0, 20.0, -100.0]",
        "position = [-1.0, 1.0, -100.0]",
    ));
    assert_eq!(f, "vehicles[1].position");
    assert!(r.contains("overlap"), "{r}");
}

#[test]
fn start_inside_an_obstacle_danger_zone_is_rejected() {
    let (f, r) = config_field(edited(
        "center = [80.0, 0.0, -100.0]",
        "center = [20.0, 0.0, -100.0]",
    ));
    assert_eq!(f, "vehicles[0].position");
    assert!(r.contains("obstacles[0]"), "{r}");
}

#[test]
fn min_greater_than_max_is_rejected() {
    let (f, r) = config_field(edited(
        "speed_range = [0.0, 0.3]",
        "speed_range = [0.4, 0.3]",
    ));
    assert_eq!(f, "current.speed_range");
    assert!(r.contains("min"), "{r}");
    let (f, r) = config_field(edited("surge = [-1.5, 1.5]", "surge = [1.5, -1.5]"));
    assert_eq!(f, "limits.leader.surge");
    assert!(r.contains("min"), "{r}");
    let (f, _) = config_field(edited("obstacle_danger = 20.0", "obstacle_danger = 60.0"));
    assert_eq!(f, "zones.obstacle_danger");
}

#[test]
fn wrong_type_is_a_parse_error_naming_the_key() {
    let e = edited("duration = 400.0", "duration = \"long\"");
    assert!(matches!(e, Error::Parse { .. }));
    assert!(e.to_string().contains("duration"), "{e}");
}

#[test]
fn duplicate_names_and_bad_steps_are_rejected() {
    let (f, _) = config_field(edited("name = \"F1\"", "name = \"L\""));
    assert_eq!(f, "vehicles[1].name");
    let (f, r) = config_field(edited("plant_step = 0.05", "plant_step = 0.8"));
    assert_eq!(f, "simulation.plant_step");
    assert!(r.contains("control period"), "{r}");
    let (f, _) = config_field(edited("control_period = 0.5", "control_period = 0.0"));
    assert_eq!(f, "simulation.control_period");
}

#[test]
fn missing_file_is_an_io_error() {
    let e = Scenario::load("/nonexistent/scenario.toml").unwrap_err();
    assert!(matches!(e, Error::Io { .. }), "{e}");
}
