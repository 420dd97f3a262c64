//! Axle cornering stiffness and the axle curves against the tyres they come from: the simple
//! Magic Formula's closed form B·C·D (portfolio §3.3.4 via NOTES.md), the MF file's own Kyα
//! (Pacejka 2012 (4.E25)), and the curve's interpolation, peak and scalings.

use crate::common;

use std::sync::Arc;

use trackside::handling::HandlingInputs;
use trackside::handling::axle::{AxleCurve, axle_force, cornering_stiffness};
use trackside::setup;
use trackside::tyre::axle::{Axle, AxleTyres, CURVE_SPEED_MPS};
use trackside::tyre::mf::MagicFormula;
use trackside::tyre::simple::SimpleMf;
use trackside::tyre::{Operating, Tyre};

fn simple(b: f64, c: f64, e: f64, mu: f64, sensitivity: f64) -> Tyre {
    Tyre::Simple(SimpleMf {
        b,
        c,
        mu_peak: mu,
        mu_load_sensitivity: sensitivity,
        fz_nominal_n: 1000.0,
        e,
        sh: 0.0,
        sv_n: 0.0,
    })
}

/// The number after `label` in `text`.
fn number_after(text: &str, label: &str) -> f64 {
    let start = text.find(label).expect(label) + label.len();
    let digits: String = text[start..]
        .chars()
        .skip_while(|c| c.is_whitespace())
        .take_while(|c| c.is_ascii_digit() || *c == '.' || *c == '-' || *c == '−')
        .collect();
    digits.replace('−', "-").parse().expect(label)
}

/// NOTES.md's Adams Pacejka tyre (portfolio §3.3.4): D = 6355.899 N, C = 1.4, B = 0.10398
/// (front) / 0.105392 (rear) per degree, E = −2. Both tyres of an axle at the wheel load where
/// μ·Fz = D: the axle stiffness is 2·B·C·D (B per rad).
#[test]
fn axle_stiffness_of_the_portfolio_tyre_is_twice_bcd() {
    let Some(path) = common::shared("reference/NOTES.md") else {
        return;
    };
    let notes = std::fs::read_to_string(path).unwrap();
    let line = notes
        .lines()
        .find(|l| l.contains("Adams Pacejka expression"))
        .expect("the Adams Pacejka row of NOTES.md");
    let d = number_after(line, "D =");
    let c = number_after(line, "C =");
    let b_front = number_after(line, "B =");
    let b_rear = number_after(line, "(front) /");
    let e = number_after(line, "E =");
    assert_eq!((d, c, e), (6355.899, 1.4, -2.0));
    for b_per_deg in [b_front, b_rear] {
        let b = b_per_deg.to_degrees();
        let fz = 3000.0;
        let tyre = simple(b, c, e, d / fz, 0.0);
        let stiffness = cornering_stiffness(&tyre, fz, 1e5);
        let expected = 2.0 * b * c * d;
        assert!(
            (stiffness / expected - 1.0).abs() < 1e-9,
            "{stiffness} vs {expected}"
        );
    }
}

#[test]
fn load_sensitivity_enters_through_d() {
    // D = μ(Fz)·Fz with μ(Fz) = μ0·(1 + s·(Fz − Fz0)/Fz0).
    let tyre = simple(12.0, 1.5, 0.3, 1.6, -0.12);
    for fz in [400.0, 700.0, 1500.0] {
        let mu = 1.6 * (1.0 - 0.12 * (fz - 1000.0) / 1000.0);
        let expected = 2.0 * 12.0 * 1.5 * mu * fz;
        let stiffness = cornering_stiffness(&tyre, fz, 1e5);
        assert!((stiffness / expected - 1.0).abs() < 1e-9);
    }
}

fn shipped(name: &str) -> setup::Setup {
    setup::load(&common::setup_path(name), &[]).unwrap().setup
}

fn front_mf(setup: &setup::Setup) -> Arc<MagicFormula> {
    AxleTyres::new(setup, Axle::Front)
        .mf
        .expect("the setup names a .tir file")
}

/// The central difference of the file's tyre against the Magic Formula's own cornering
/// stiffness Kyα (4.E25) at the setup's pressure. Kyα is the slope at the curve's shifted
/// origin (α = −SHy); the two agree to the second order of B·SHy.
#[test]
fn mf_file_stiffness_matches_its_own_kya() {
    let setup = shipped("fs-ev.toml");
    let mf = front_mf(&setup);
    let pressure = setup.tyres.pressure_bar * 1e5;
    for fz in [400.0, 657.0, 1000.0] {
        let kya = mf
            .evaluate(&Operating {
                fz_n: fz,
                kappa: 0.0,
                alpha_rad: 0.0,
                gamma_rad: 0.0,
                vx_mps: CURVE_SPEED_MPS,
                pressure_pa: Some(pressure),
            })
            .kya_n_per_rad;
        let axle = cornering_stiffness(&Tyre::Mf(Arc::clone(&mf)), fz, pressure);
        assert!(
            (axle / (2.0 * kya.abs()) - 1.0).abs() < 0.01,
            "Fz {fz}: {axle} vs 2·{kya}"
        );
    }
}

#[test]
fn handling_reads_the_setup_pressure() {
    let mut setup = shipped("fs-ev.toml");
    let mf = front_mf(&setup);
    let tyres = || [Tyre::Mf(Arc::clone(&mf)), Tyre::Mf(Arc::clone(&mf))];
    let low = HandlingInputs::of(&setup, tyres());
    setup.tyres.pressure_bar = 1.2;
    let high = HandlingInputs::of(&setup, tyres());
    assert_eq!(low.pressure_pa, 0.83e5);
    assert_eq!(high.pressure_pa, 1.2e5);
    let fz = low.wheel_loads_n()[0];
    let at = |p| cornering_stiffness(&Tyre::Mf(Arc::clone(&mf)), fz, p);
    let h = trackside::handling::Handling::linear(&high);
    assert_eq!(h.cornering_stiffness_n_per_rad.unwrap()[0], at(1.2e5));
    assert_ne!(at(0.83e5), at(1.2e5), "the file has pressure terms");
}

/// The Hermite table against the tyre it tabulates, at slips between the nodes.
#[test]
fn axle_curve_interpolates_the_tyre() {
    let setup = shipped("fs-ev.toml");
    let tyres = [
        simple(12.0, 1.5, 0.3, 1.6, -0.12),
        Tyre::Mf(front_mf(&setup)),
    ];
    for tyre in &tyres {
        let (fz, p) = (657.0, 0.83e5);
        let curve = AxleCurve::new(tyre, fz, p, 1.0, None).unwrap();
        for k in 0..397 {
            let alpha = -0.39 + 0.78 * k as f64 / 396.0 + 1.234e-4;
            let exact = axle_force(tyre, fz, p, alpha);
            let (force, slope) = curve.force_and_slope(alpha);
            assert!(
                (force - exact).abs() < 1e-6 * curve.peak_force_n,
                "{}: α {alpha}: {force} vs {exact}",
                tyre.name()
            );
            let h = 1e-5;
            let exact_slope = (axle_force(tyre, fz, p, alpha + h)
                - axle_force(tyre, fz, p, alpha - h))
                / (2.0 * h);
            assert!((slope - exact_slope).abs() < 1e-4 * curve.cornering_stiffness_n_per_rad);
        }
        assert_eq!(curve.force(0.2), -curve.force(-0.2));
        assert_eq!(
            curve.cornering_stiffness_n_per_rad,
            cornering_stiffness(tyre, fz, p)
        );
    }
}

/// Simple MF with E = 0: peak D at B·α = tan(π/(2C)). Grip g scales the peak and its slip by
/// g and keeps the slope; a given stiffness rescales the slip axis and keeps the peak.
#[test]
fn curve_peak_grip_and_given_stiffness() {
    let (b, c, mu, fz) = (12.0, 1.5, 1.6, 700.0);
    let tyre = simple(b, c, 0.0, mu, 0.0);
    let own = 2.0 * b * c * mu * fz;
    let peak_slip = (std::f64::consts::PI / (2.0 * c)).tan() / b;
    let curve = AxleCurve::new(&tyre, fz, 1e5, 1.0, None).unwrap();
    let ratio = curve.peak_force_n / (2.0 * mu * fz);
    assert!(
        (ratio - 1.0).abs() < 1e-8,
        "{ratio} at {} vs {peak_slip}",
        curve.peak_slip_rad
    );
    assert!((curve.peak_slip_rad - peak_slip).abs() < 1e-6);
    let wet = AxleCurve::new(&tyre, fz, 1e5, 0.65, None).unwrap();
    assert!((wet.peak_force_n / (0.65 * 2.0 * mu * fz) - 1.0).abs() < 1e-8);
    assert!((wet.peak_slip_rad - 0.65 * peak_slip).abs() < 1e-6);
    assert!((wet.force_and_slope(0.0).1 / own - 1.0).abs() < 1e-6);
    let given = AxleCurve::new(&tyre, fz, 1e5, 1.0, Some(0.5 * own)).unwrap();
    assert_eq!(given.cornering_stiffness_n_per_rad, 0.5 * own);
    assert!((given.force_and_slope(0.0).1 / (0.5 * own) - 1.0).abs() < 1e-6);
    assert!((given.peak_force_n / curve.peak_force_n - 1.0).abs() < 1e-12);
    assert!((given.peak_slip_rad - 2.0 * peak_slip).abs() < 1e-6);
    // Inverse on the rising branch; nothing beyond the peak.
    let alpha = curve.slip_for_force(0.8 * curve.peak_force_n).unwrap();
    assert!((curve.force(alpha) / (0.8 * curve.peak_force_n) - 1.0).abs() < 1e-12);
    assert_eq!(curve.slip_for_force(1.01 * curve.peak_force_n), None);
}
