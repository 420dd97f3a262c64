//! A setup's tyres: the property file it names, and Fiala or Brush given explicitly per axle.

use trackside::setup::{self, Override};
use trackside::solve::solve;
use trackside::table::Cell;
use trackside::tyre::axle::{Axle, AxleTyres};
use trackside::tyre::{Operating, Tyre};

fn overrides(pairs: &[(&str, &str)]) -> Vec<Override> {
    pairs
        .iter()
        .map(|(k, v)| format!("{k}={v}").parse().unwrap())
        .collect()
}

const FIALA: [(&str, &str); 9] = [
    ("tyres.rear.fiala_carcass_radius_m", "0.04"),
    ("tyres.rear.fiala_vertical_stiffness_n_per_m", "120000"),
    ("tyres.rear.fiala_damping_ratio", "0.05"),
    ("tyres.rear.fiala_slip_stiffness_n", "30000"),
    ("tyres.rear.fiala_cornering_stiffness_n_per_rad", "25000"),
    ("tyres.rear.fiala_camber_stiffness_n_per_rad", "1000"),
    ("tyres.rear.fiala_rolling_resistance_m", "0.003"),
    ("tyres.rear.fiala_mu0", "1.8"),
    ("tyres.rear.fiala_mu1", "1.8"),
];

#[test]
fn explicit_fiala_parameters_replace_the_matched_model_for_that_axle_only() {
    let file = setup::builtin(&overrides(&FIALA)).expect("a complete set is valid");
    let rear = AxleTyres::new(&file.setup, Axle::Rear);
    let front = AxleTyres::new(&file.setup, Axle::Front);
    assert_eq!(rear.matched().fiala.cornering_stiffness_n_per_rad, 25_000.0);
    assert_eq!(rear.matched().fiala.mu0, 1.8);
    // R1 is the wheel's tyre radius (setups/fs-ev.toml: 0.2032 m).
    assert_eq!(rear.matched().fiala.unloaded_radius_m, 0.2032);
    assert!(
        rear.matched()
            .steps
            .iter()
            .any(|s| s.from == "given: tyres.rear.fiala_mu0")
    );
    // The front axle still has the Fiala matched to its MF file.
    assert_ne!(
        front.matched().fiala.cornering_stiffness_n_per_rad,
        25_000.0
    );

    // With μ0 = μ1 = 1.8 the Fiala peak is μ·Fz exactly (portfolio §4.2: beyond α* the force is
    // μFz), so the comparison row of the rear Fiala at the static load shows 1.8.
    let results = solve(&file.setup);
    let table = results
        .tables()
        .into_iter()
        .find(|t| t.id == "tyre_comparison")
        .unwrap();
    let col = |key: &str| table.columns.iter().position(|c| c.key == key).unwrap();
    let row = table
        .rows
        .iter()
        .find(|r| {
            r[col("axle")] == Cell::from("rear")
                && r[col("model")] == Cell::from("Fiala")
                && r[col("load_factor")] == Cell::Number(1.0)
        })
        .unwrap();
    let Cell::Number(mu_y) = row[col("mu_y")] else {
        panic!("mu_y")
    };
    assert!((mu_y - 1.8).abs() < 1e-9, "μy {mu_y}");
    let Cell::Number(c_alpha) = row[col("cornering_stiffness_n_per_rad")] else {
        panic!("Cα")
    };
    // The table's stiffness is a central difference over ±1e-6 rad; Fiala's |α|-quadratic term
    // leaves a relative error of about Cα·h/(μ·Fz) ≈ 2e-5 in it.
    assert!((c_alpha / 25_000.0 - 1.0).abs() < 1e-4, "Cα {c_alpha}");
}

#[test]
fn the_setups_fiala_is_the_one_the_analyses_use_when_it_is_the_model() {
    let mut pairs = FIALA.to_vec();
    pairs.push(("tyres.model", "fiala"));
    let file = setup::builtin(&overrides(&pairs)).unwrap();
    let Tyre::Fiala(fiala) = AxleTyres::new(&file.setup, Axle::Rear).chosen() else {
        panic!("model = fiala chooses Fiala")
    };
    // Below the critical slip ratio Fx = Cs·κ (Fiala's linear range): 30000 × 0.01.
    let op = Operating {
        fz_n: 700.0,
        kappa: 0.01,
        alpha_rad: 0.0,
        gamma_rad: 0.0,
        vx_mps: 15.0,
        pressure_pa: None,
    };
    assert!((fiala.forces(&op).fx_n - 300.0).abs() < 1e-9);
}

#[test]
fn an_incomplete_set_names_what_is_missing() {
    let Err(e) = setup::builtin(&overrides(&FIALA[..3])) else {
        panic!("three of nine Fiala parameters are refused")
    };
    let e = e.to_string();
    assert!(e.contains("tyres.rear.fiala_carcass_radius_m"), "{e}");
    assert!(e.contains("also give fiala_slip_stiffness_n"), "{e}");
}

#[test]
fn the_built_in_setup_reads_the_shipped_tyre_file() {
    let file = setup::builtin(&[]).unwrap();
    let mf = file
        .setup
        .tyres
        .front
        .property
        .as_ref()
        .expect("the built-in setup names a .tir");
    // assets/tyres/fs-slick-16x7.5-10.tir: FNOMIN 700 N, R0 0.2032 m, PDY1 1.65.
    assert_eq!(mf.coefficients.fnomin, 700.0);
    assert_eq!(mf.coefficients.unloaded_radius, 0.2032);
    assert_eq!(mf.coefficients.pdy1, 1.65);
}
