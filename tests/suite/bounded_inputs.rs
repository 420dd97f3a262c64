//! No input makes trackside abort, allocate without bound or run for minutes: road profiles and
//! property files outside a physical range are refused where they are read, naming the line,
//! and every simulation whose size follows from its inputs either fits its limits or says why
//! it stopped.

use crate::common;

use trackside::ride::road::{MAX_PROFILE_ROWS, parse_profile};
use trackside::ride::time::MAX_RUN_STEPS;
use trackside::ride::{Ride, RideInputs};
use trackside::setup::{self, Override};
use trackside::tyre::cleat::cleat_run;
use trackside::tyre::mf::MagicFormula;
use trackside::tyre::ring::{MAX_SAMPLES, MAX_STEPS};
use trackside::tyre::structure::structure;
use trackside::tyre::tir::PropertyFile;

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
    let rows: String = (0..1000)
        .map(|k| format!("{},0\n", k as f64 * 1e-9))
        .collect();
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
    assert!(
        err.starts_with(&format!("road.csv line {line}: more than")),
        "{err}"
    );
}

/// The ride analysis of the FS EV with `sets`.
fn ride_with(sets: &[&str]) -> Ride {
    let sets: Vec<Override> = sets.iter().map(|o| o.parse().unwrap()).collect();
    let file = setup::load(&common::setup_path("fs-ev.toml"), &sets).unwrap();
    Ride::of(&RideInputs::of(&file.setup))
}

#[test]
fn a_stiff_tyre_on_a_profile_at_walking_pace_is_refused_saying_why() {
    let ride = ride_with(&[
        "ride.road=profile",
        "ride.road_profile=../assets/roads/b-class-sample.csv",
        "ride.speed_kmh=1",
        "suspension.front.tyre_stiffness_n_per_m=1e7",
        "suspension.rear.tyre_stiffness_n_per_m=1e7",
    ]);
    let why = ride.solution.unwrap_err();
    assert!(why.contains("run over the profile would take"), "{why}");
    assert!(
        why.contains(&format!("more than the {MAX_RUN_STEPS}")),
        "{why}"
    );
}

#[test]
fn a_short_bump_at_top_speed_is_refused_saying_why() {
    let ride = ride_with(&[
        "ride.road=bump",
        "ride.bump_length_m=0.01",
        "ride.speed_kmh=400",
    ]);
    let why = ride.solution.unwrap_err();
    assert!(why.contains("run over the bump would take"), "{why}");
}

fn overrides(sets: &[&str]) -> Vec<Override> {
    sets.iter().map(|o| o.parse().unwrap()).collect()
}

#[test]
fn the_built_in_car_at_1_kmh_thins_its_ring_runs_and_says_so() {
    let file = setup::builtin(&overrides(&["ride.speed_kmh=1"])).unwrap();
    let analysis = trackside::solve::solve(&file.setup).tyres;
    let table = |id: &str| analysis.tables.iter().find(|t| t.id == id).unwrap();
    let cleat = table("tyre_cleat");
    // Two axles, point contact and enveloped.
    assert!(!cleat.rows.is_empty() && cleat.rows.len() <= 4 * MAX_SAMPLES);
    assert!(
        cleat.title.contains(&format!(
            "thinned to at most {MAX_SAMPLES} a run: front: one sample every"
        )),
        "{}",
        cleat.title
    );
    assert!(
        table("tyre_transient")
            .title
            .contains("rigid ring samples thinned")
    );
    for case in &analysis.cases {
        let ring = case.ring().unwrap();
        assert!(ring.kappa_step.points.len() <= MAX_SAMPLES);
        assert!(ring.kappa_step.thinning.is_some());
    }
}

fn slick() -> MagicFormula {
    let text = std::fs::read_to_string(common::root().join("assets/tyres/fs-slick-16x7.5-10.tir"))
        .unwrap();
    MagicFormula::from_file(&PropertyFile::parse(&text, "slick.tir").unwrap()).unwrap()
}

#[test]
fn a_ring_too_stiff_to_step_is_refused_before_it_rolls() {
    let mf = slick();
    let op = common::rolling(mf.coefficients.fnomin, 16.7);
    let mut s = structure(&mf, &op).unwrap();
    let flat = |_: f64| (0.0, 0.0);
    s.ring.sidewall_z_n_per_m = 1e12;
    let why = s
        .ring
        .roll(16.7, 80.0, 0.6, flat, |k, _| 3e4 * k)
        .unwrap_err();
    assert!(
        why.contains(&format!("more than the {MAX_STEPS} a run may take")),
        "{why}"
    );
    assert!(
        cleat_run(&mf, &s, &op)
            .unwrap_err()
            .contains("rigid ring would take")
    );
    s.ring.sidewall_z_n_per_m = f64::INFINITY;
    let why = s
        .ring
        .roll(16.7, 80.0, 0.6, flat, |k, _| 3e4 * k)
        .unwrap_err();
    assert!(why.contains("no finite integration step"), "{why}");
}

fn slick_text() -> String {
    std::fs::read_to_string(common::root().join("assets/tyres/fs-slick-16x7.5-10.tir")).unwrap()
}

/// The team's slick with `key` written as `value`: its own line changed, or (for a key the
/// file leaves out) a line added at the top of `[STRUCTURAL]`.
fn slick_with(key: &str, value: &str) -> String {
    let text = slick_text();
    let own = |l: &&str| l.split('=').next().unwrap_or("").trim() == key;
    if text.lines().any(|l| own(&l)) {
        let lines: Vec<String> = text
            .lines()
            .map(|l| {
                if own(&l) {
                    format!("{key} = {value}")
                } else {
                    l.to_string()
                }
            })
            .collect();
        lines.join("\n")
    } else {
        text.replace("[STRUCTURAL]", &format!("[STRUCTURAL]\n{key} = {value}"))
    }
}

/// The error loading `text`, and the line `key` is on.
fn refused(text: &str, key: &str) -> (String, usize) {
    let err = PropertyFile::parse(text, "slick.tir")
        .map_err(|e| e.to_string())
        .and_then(|f| MagicFormula::from_file(&f).map_err(|e| e.to_string()))
        .unwrap_err();
    let line = text
        .lines()
        .position(|l| l.split('=').next().unwrap_or("").trim() == key)
        .unwrap()
        + 1;
    (err, line)
}

#[test]
fn structural_values_no_tyre_has_are_refused_at_their_line_and_key() {
    for (key, value, must) in [
        ("FREQ_LONG", "1e300", "at most 1000 Hz"),
        ("FREQ_WINDUP", "1e300", "at most 1000 Hz"),
        ("DAMP_LONG", "1e300", "at most 2"),
        ("DAMP_WINDUP", "1e300", "at most 2"),
        ("DAMP_RESIDUAL", "1e300", "at most 0.05 s"),
        ("BELT_MASS", "1e300", "at most 500 kg"),
    ] {
        let (err, line) = refused(&slick_with(key, value), key);
        assert_eq!(
            err,
            format!("slick.tir:{line}: {key}: 1e300 is out of range; it must be {must}")
        );
    }
}

#[test]
fn dimensions_loads_and_stiffnesses_no_tyre_has_are_refused_at_their_line_and_key() {
    for (key, value, must) in [
        ("UNLOADED_RADIUS", "1e-300", "from 0.05 to 2 m"),
        ("UNLOADED_RADIUS", "3", "from 0.05 to 2 m"),
        ("FNOMIN", "1e-300", "from 10 to 1000000 N"),
        ("WIDTH", "-0.1", "from 0 to 2 m"),
        (
            "RIM_RADIUS",
            "0.2032",
            "0 or more and below UNLOADED_RADIUS 0.2032 m",
        ),
        ("VERTICAL_STIFFNESS", "1e300", "from 1e3 to 1e8 N/m"),
        ("VERTICAL_STIFFNESS", "0", "from 1e3 to 1e8 N/m"),
        ("LONGITUDINAL_STIFFNESS", "-250000", "from 1e3 to 1e8 N/m"),
        // The smallest positive number: a relaxation length of Kxκ/4e-324 is not finite.
        ("LONGITUDINAL_STIFFNESS", "4e-324", "from 1e3 to 1e8 N/m"),
        (
            "PKY2",
            "0",
            "other than 0 (it divides the load in the cornering stiffness)",
        ),
    ] {
        let (err, line) = refused(&slick_with(key, value), key);
        let prefix = format!("slick.tir:{line}: {key}: ");
        assert!(err.starts_with(&prefix), "{key} = {value}: {err}");
        assert!(
            err.ends_with(&format!("is out of range; it must be {must}")),
            "{err}"
        );
    }
}

#[test]
fn metre_values_under_millimetre_units_are_refused() {
    let text = slick_text().replace("LENGTH                   = 'meter'", "LENGTH = 'mm'");
    let (err, line) = refused(&text, "UNLOADED_RADIUS");
    assert!(
        err.starts_with(&format!(
            "slick.tir:{line}: UNLOADED_RADIUS: 0.0002032 is out of range"
        )),
        "{err}"
    );
}

#[test]
fn an_astronomical_slip_stiffness_is_refused_naming_the_coefficient() {
    let (err, line) = refused(&slick_with("PKX3", "1e300"), "PKX3");
    assert!(
        err.starts_with(&format!("slick.tir:{line}: PKX3: 1e300 is out of range; it must be such that the slip stiffness Kxκ stays within 500 × the load")),
        "{err}"
    );
    let (err, line) = refused(&slick_with("PKY1", "-1e6"), "PKY1");
    assert!(
        err.starts_with(&format!("slick.tir:{line}: PKY1: -1000000 is out of range")),
        "{err}"
    );
    assert!(err.contains("cornering stiffness Kyα"), "{err}");
}
