//! No input makes trackside abort, allocate without bound or run for minutes: road profiles and
//! property files outside a physical range are refused where they are read, naming the line,
//! and every simulation whose size follows from its inputs either fits its limits or says why
//! it stopped.

mod common;

use trackside::ride::road::{MAX_PROFILE_ROWS, parse_profile};
use trackside::setup::{self, Override};

/// A setup in a fresh folder that runs the ride on `road.csv` holding `profile`.
fn check_with_profile(profile: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let setup_path = dir.path().join("car.toml");
    std::fs::write(&setup_path, setup::DEFAULT_SETUP_TOML).unwrap();
    std::fs::write(dir.path().join("road.csv"), profile).unwrap();
    let overrides: Vec<Override> = ["ride.road=profile", "ride.road_profile=road.csv"]
        .iter()
        .map(|o| o.parse().unwrap())
        .collect();
    match setup::load(&setup_path, &overrides) {
        Ok(_) => String::new(),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_road_a_billion_metres_long_is_refused_by_check_at_its_line() {
    let err = check_with_profile("x_m,z_m\n0,0\n1e9,0.01\n");
    assert!(err.contains("ride.road_profile"), "{err}");
    assert!(err.contains("road.csv line 3"), "{err}");
    assert!(err.contains("at most 20000 m long"), "{err}");
}

#[test]
fn samples_a_nanometre_apart_are_refused_at_the_first_close_one() {
    let rows: String = (0..1000).map(|k| format!("{},0\n", k as f64 * 1e-9)).collect();
    let err = parse_profile(&format!("x_m,z_m\n{rows}"), "road.csv").unwrap_err();
    assert!(err.starts_with("road.csv line 3: "), "{err}");
    assert!(err.contains("at least 0.001 m apart"), "{err}");
}

#[test]
fn heights_beyond_a_metre_and_too_many_rows_are_refused() {
    let err = parse_profile("x_m,z_m\n0,0\n1,-2.5\n", "road.csv").unwrap_err();
    assert!(err.starts_with("road.csv line 3: z_m -2.5"), "{err}");
    let rows: String = (0..=MAX_PROFILE_ROWS)
        .map(|k| format!("{},0\n", k as f64 * 0.01))
        .collect();
    let err = parse_profile(&format!("x_m,z_m\n{rows}"), "road.csv").unwrap_err();
    let line = MAX_PROFILE_ROWS + 2;
    assert!(err.starts_with(&format!("road.csv line {line}: more than")), "{err}");
}
