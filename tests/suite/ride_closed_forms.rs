//! The half car against closed forms: quarter-car variances on a white-velocity road (NOTES.md)
//! and the modes of a decoupled half car against the quarter car's characteristic equation.

use crate::common;

use std::f64::consts::PI;

use trackside::ride::RideInputs;
use trackside::ride::frequency::{FrequencyDomain, GridSpec};
use trackside::ride::model::{AxleModel, FRONT_TRAVEL, HEAVE, HalfCar};
use trackside::ride::modes::modes;
use trackside::setup;

const M_S: f64 = 250.0;
const M_U: f64 = 30.0;
const K_S: f64 = 20_000.0;
const K_T: f64 = 200_000.0;
const C: f64 = 1_500.0;

/// A quarter car as a half car: the whole sprung mass over the front axle (a = 0, I = 0), so the
/// heave is the front body point and the front travel the quarter car's.
fn quarter_car() -> HalfCar {
    let axle = AxleModel {
        unsprung_mass_kg: M_U,
        spring_n_per_m: K_S,
        tyre_n_per_m: K_T,
    };
    HalfCar {
        sprung_mass_kg: M_S,
        pitch_inertia_kgm2: 0.0,
        a_m: 0.0,
        b_m: 2.0,
        axles: [axle, axle],
    }
}

#[test]
fn quarter_car_variances_match_the_closed_forms() {
    let (gd0, n0, v) = (256e-6, 0.1, 20.0);
    // Two-sided intensity of the white road velocity (NOTES.md).
    let q = 2.0 * PI * PI * gd0 * n0 * n0 * v;
    let acc = q * (K_T * C * C + K_S * K_S * (M_S + M_U)) / (2.0 * C * M_S * M_S);
    let travel = q * (M_S + M_U) / (2.0 * C);
    // A band wide enough to stand for 0..∞ (the tails are below 1e-6 of the variance).
    let fd = FrequencyDomain::new(&quarter_car(), gd0, v, [1e-4, 1e3], GridSpec::DEFAULT);
    let rms = fd.rms([C, C]);
    assert!(
        (rms[HEAVE] / acc.sqrt() - 1.0).abs() < 1e-3,
        "{} vs {}",
        rms[HEAVE],
        acc.sqrt()
    );
    assert!(
        (rms[FRONT_TRAVEL] / travel.sqrt() - 1.0).abs() < 1e-3,
        "{} vs {}",
        rms[FRONT_TRAVEL],
        travel.sqrt()
    );
}

#[test]
fn a_decoupled_half_car_has_the_quarter_car_modes() {
    let file = setup::load(&common::setup_path("audi-r8-ride.toml"), &[]).unwrap();
    let mut inputs = RideInputs::of(&file.setup);
    // Pitch inertia m·a·b (sprung CG) decouples the axles; equal unsprung masses and tyres.
    let (mf, mr) = (inputs.front.sprung_mass_kg, inputs.rear.sprung_mass_kg);
    let (m, l) = (mf + mr, inputs.wheelbase_m);
    inputs.pitch_inertia_kgm2 = m * (l * mr / m) * (l * mf / m);
    inputs.rear.unsprung_mass_kg = inputs.front.unsprung_mass_kg;
    inputs.rear.tyre_stiffness_n_per_m = inputs.front.tyre_stiffness_n_per_m;
    let car = HalfCar::of(&inputs).unwrap();
    let dampers = inputs.dampers();
    let found = modes(&car, dampers, inputs.critical()).unwrap();
    let axles = [
        (mf, &inputs.front, dampers[0]),
        (mr, &inputs.rear, dampers[1]),
    ];
    for mode in &found {
        // Each mode belongs to one axle's quarter car: undamped, the roots of
        // m_s·m_u·ω⁴ − (k·m_u + (k + k_t)·m_s)·ω² + k·k_t = 0 …
        let (ms, a, c) = axles[mode.axle];
        let (k, kt, mu) = (
            a.wheel_rate_n_per_m,
            a.tyre_stiffness_n_per_m,
            a.unsprung_mass_kg,
        );
        let (p, s) = (k * mu + (k + kt) * ms, ms * mu);
        let disc = (p * p - 4.0 * s * k * kt).sqrt();
        let roots =
            [(p - disc) / (2.0 * s), (p + disc) / (2.0 * s)].map(|w2| w2.sqrt() / (2.0 * PI));
        let nearest = roots
            .iter()
            .map(|f| (f / mode.undamped_f_hz - 1.0).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(nearest < 1e-9, "{mode:?} vs {roots:?}");
        // … damped, λ = ω_n·(−ζ + i·sqrt(1 − ζ²)) solves
        // (m_s·λ² + c·λ + k)·(m_u·λ² + c·λ + k + k_t) − (c·λ + k)² = 0.
        let wn = 2.0 * PI * mode.f_hz;
        let (re, im) = (
            -mode.zeta * wn,
            wn * (1.0 - mode.zeta * mode.zeta).max(0.0).sqrt(),
        );
        let lambda = nalgebra::Complex::new(re, im);
        let spring = lambda * c + k;
        let residual = (lambda * lambda * ms + spring) * (lambda * lambda * mu + spring + kt)
            - spring * spring;
        let scale = (ms * mu * wn.powi(4)).max(k * kt);
        assert!(residual.norm() / scale < 1e-8, "{mode:?}: {residual}");
    }
    let names: Vec<&str> = found.iter().map(|m| m.name).collect();
    for name in [
        "body heave",
        "body pitch",
        "front wheel hop",
        "rear wheel hop",
    ] {
        assert!(names.contains(&name), "{names:?}");
    }
}
