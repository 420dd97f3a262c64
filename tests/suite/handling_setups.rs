//! The handling analysis of the shipped setups and of random valid ones: it never panics,
//! never gives a non-finite number, and says why a value is missing; its tables and JSON have
//! the shape the Handling screen draws.

use crate::common;

use proptest::prelude::*;
use trackside::handling::tables as why;
use trackside::handling::{Handling, HandlingInputs};
use trackside::setup::{self, Override, Setup};
use trackside::table::Cell;
use trackside::tyre::axle::{Axle, AxleTyres};

const TABLE_IDS: [&str; 5] = [
    "handling_derivatives",
    "handling_responses",
    "handling_step_steer",
    "handling_tangent_speed",
    "handling_trim",
];

const REASONS: &[&str] = &[
    why::NOT_SIMULATED,
    why::NO_STEADY_STATE,
    why::NOT_UNDERSTEER,
    why::NOT_OVERSTEER,
    why::UNSTABLE,
    why::NOT_REACHED,
    why::NOT_SETTLED,
    why::CG_OUTSIDE,
    why::NO_CROSSING,
    why::NO_TYRE_CURVE,
    why::SPUN,
    why::BEYOND_STABLE_TRIM,
    why::STABLE_TO_LIMIT,
    why::NO_STIFFNESS_LEFT,
];

fn analyse(setup: &Setup) -> Handling {
    let tyres = Axle::BOTH.map(|a| AxleTyres::new(setup, a).chosen());
    Handling::of(&HandlingInputs::of(setup, tyres))
}

/// Every number finite, every missing cell with a known reason, every row as wide as its
/// table, the five tables with unique keys.
fn check(h: &Handling) -> Result<(), String> {
    let ids: Vec<&str> = h.tables.iter().map(|t| t.id.as_str()).collect();
    if ids != TABLE_IDS {
        return Err(format!("tables {ids:?}"));
    }
    for t in &h.tables {
        let mut keys: Vec<&str> = t.columns.iter().map(|c| c.key.as_str()).collect();
        keys.sort_unstable();
        keys.dedup();
        if keys.len() != t.columns.len() {
            return Err(format!("{}: duplicate column keys", t.id));
        }
        for row in &t.rows {
            if row.len() != t.columns.len() {
                return Err(format!("{}: row of {} cells", t.id, row.len()));
            }
            for (cell, column) in row.iter().zip(&t.columns) {
                match cell {
                    Cell::Number(v) if !v.is_finite() => {
                        return Err(format!("{} {}: {v}", t.id, column.key));
                    }
                    Cell::Missing { missing } if !REASONS.contains(&missing.as_str()) => {
                        return Err(format!("{} {}: {missing}", t.id, column.key));
                    }
                    _ => {}
                }
            }
        }
    }
    Ok(())
}

#[test]
fn every_shipped_setup_solves_without_nan() {
    let dir = common::root().join("setups");
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    names.sort();
    assert!(names.len() >= 3);
    for path in names {
        let setup = setup::load(&path, &[]).unwrap().setup;
        let h = analyse(&setup);
        assert_eq!(h.unavailable, None, "{}", path.display());
        assert_eq!(h.trio.len(), 3);
        assert!(h.simulated && !h.curves.is_empty());
        check(&h).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        for case in &h.trio {
            assert!(case.nonlinear.is_some());
            assert_eq!(case.step_steer.len(), setup.handling.speeds_mps.len());
            assert!(case.tangent.simulated_linear_mps.is_some());
        }
    }
}

#[test]
fn json_has_the_issue_keys() {
    let h = analyse(&setup::builtin(&[]).unwrap().setup);
    let j = h.json();
    for key in [
        "cornering_stiffness_n_per_rad",
        "derivatives",
        "k_s2_per_m2",
        "understeer_gradient_deg_per_g",
        "v_char_mps",
        "v_crit_mps",
        "nsp_fraction",
        "static_margin",
        "tangent_speed",
        "step_steer",
    ] {
        assert!(j.get(key).is_some(), "{key}");
    }
    assert!(
        j["cornering_stiffness_n_per_rad"]["front"]
            .as_f64()
            .unwrap()
            > 0.0
    );
    assert!(j["cornering_stiffness_n_per_rad"]["rear"].as_f64().unwrap() > 0.0);
    assert_eq!(j["derivatives"].as_array().unwrap().len(), 2);
    assert!(j["derivatives"][0]["y_beta_n_per_rad"].as_f64().unwrap() < 0.0);
    // Exactly one of V_char and V_crit (or neither for a neutral car).
    assert!(j["v_char_mps"].is_null() || j["v_crit_mps"].is_null());
    let tangent = j["tangent_speed"].as_array().unwrap();
    assert_eq!(tangent.len(), 3);
    for row in tangent {
        for key in [
            "formula_mps",
            "simulated_linear_mps",
            "simulated_nonlinear_mps",
        ] {
            assert!(row[key].is_f64(), "{key}");
        }
    }
    let steps = j["step_steer"].as_array().unwrap();
    assert_eq!(steps.len(), 6);
    for step in steps {
        for key in [
            "case",
            "v_mps",
            "wn_rad_per_s",
            "zeta",
            "overshoot_fraction",
            "rise_time_s",
            "settling_time_s",
        ] {
            assert!(step.get(key).is_some(), "{key}");
        }
    }
}

#[test]
fn the_linear_analysis_alone_says_what_is_not_simulated() {
    let setup = setup::builtin(&[]).unwrap().setup;
    let tyres = Axle::BOTH.map(|a| AxleTyres::new(&setup, a).chosen());
    let h = Handling::linear(&HandlingInputs::of(&setup, tyres));
    assert!(!h.simulated && h.curves.is_empty());
    check(&h).unwrap();
    let steps = &h.tables[2];
    let rk4 = steps
        .columns
        .iter()
        .position(|c| c.key == "r_rk4_rad_per_s")
        .unwrap();
    assert!(steps.rows.iter().all(|r| r[rk4]
        == Cell::Missing {
            missing: why::NOT_SIMULATED.into()
        }));
    assert!(h.tables[4].rows.is_empty());
}

#[test]
fn given_stiffnesses_are_used() {
    let overrides = [
        ("handling.cornering_stiffness", "given"),
        ("handling.front_cornering_stiffness_n_per_rad", "30000"),
        ("handling.rear_cornering_stiffness_n_per_rad", "45000"),
        // Without aerodynamics the axles turn on their static loads at small slips, where the
        // curves start at the given slopes (but for the tyre's offsets at zero slip, which
        // change with the load transfer: 1e-10 of it).
        ("aero.downforce_coefficient", "0"),
        ("aero.drag_coefficient", "0"),
    ]
    .map(|(key, value)| Override {
        key: key.into(),
        value: value.into(),
    });
    let h = analyse(&setup::builtin(&overrides).unwrap().setup);
    assert_eq!(h.cornering_stiffness_n_per_rad, Some([30000.0, 45000.0]));
    assert!(h.stiffness_given);
    for curves in &h.curves {
        for (curve, given) in curves.axles.iter().zip([30000.0, 45000.0]) {
            let slope = curve.cornering_stiffness_n_per_rad;
            assert!(
                (slope / given - 1.0).abs() < 1e-9,
                "{slope} against {given}"
            );
        }
    }
    check(&h).unwrap();
}

/// (key, min, max) of the values the handling analysis reads.
const KEYS: &[(&str, f64, f64)] = &[
    ("vehicle.mass_kg", 50.0, 5000.0),
    ("vehicle.wheelbase_m", 0.5, 5.0),
    ("vehicle.front_weight_fraction", 0.05, 0.95),
    ("vehicle.yaw_inertia_kgm2", 1.0, 20000.0),
    ("environment.grip_scale", 0.1, 1.5),
    ("tyres.pressure_bar", 0.3, 5.0),
    ("handling.step_steer_rad", 0.0001, 0.5),
    ("tyres.front.simple_mu_load_sensitivity", -1.0, 0.5),
    ("tyres.rear.simple_b", 1.0, 30.0),
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn random_valid_setups_never_panic_or_give_nan(
        picks in prop::collection::vec((0usize..KEYS.len(), 0.0f64..=1.0), 1..6),
        model in 0usize..4,
        given in prop::option::of((100.0f64..1e6, 100.0f64..1e6)),
        speed in 0.5f64..100.0,
    ) {
        let mut overrides: Vec<Override> = picks
            .iter()
            .map(|&(k, t)| {
                let (key, min, max) = KEYS[k];
                Override { key: key.into(), value: format!("{}", min + t * (max - min)) }
            })
            .collect();
        let mut set = |key: &str, value: String| overrides.push(Override { key: key.into(), value });
        set("tyres.model", ["mf", "simple", "fiala", "brush"][model].into());
        set("handling.speeds_mps", format!("[{speed}, 35.7632]"));
        if let Some((front, rear)) = given {
            set("handling.cornering_stiffness", "given".into());
            set("handling.front_cornering_stiffness_n_per_rad", format!("{front}"));
            set("handling.rear_cornering_stiffness_n_per_rad", format!("{rear}"));
        }
        if let Ok(file) = setup::builtin(&overrides) {
            let h = analyse(&file.setup);
            prop_assert!(check(&h).is_ok(), "{:?}: {:?}", overrides, check(&h));
            let j = serde_json::to_string(&h.json()).unwrap();
            prop_assert!(!j.contains("NaN"));
        }
    }
}
