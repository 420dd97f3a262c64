//! The acceleration run against closed forms, in the limit where they hold, and the effects of
//! the setup going the right way on the shipped cars.

use crate::common;

use std::path::Path;

use trackside::accel::cg_study::CgStudy;
use trackside::accel::sensitivity::{Sensitivity, sensitivities};
use trackside::accel::{Accel, AccelInputs, StudyInputs, simulate};
use trackside::derived::G;
use trackside::setup::choice::Layout;
use trackside::setup::{self, Override, Setup};
use trackside::solve::solve;
use trackside::tyre::Tyre;
use trackside::tyre::axle::Axle;
use trackside::tyre::simple::SimpleMf;

/// A tyre that never limits: the drive force is the engine's.
fn endless_grip() -> Tyre {
    Tyre::Simple(SimpleMf {
        b: 10.0,
        c: 1.5,
        mu_peak: 1e6,
        mu_load_sensitivity: 0.0,
        fz_nominal_n: 1000.0,
        e: 0.0,
        sh: 0.0,
        sv_n: 0.0,
    })
}

/// 300 kg pushed by a constant F = T·i/r = 100·5/0.25 = 2000 N, nothing else.
fn constant_force() -> AccelInputs {
    common::constant_force_car(endless_grip(), 0.5)
}

fn t100(i: &AccelInputs) -> f64 {
    Accel::of(i).splits.t_100m_s.expect("reaches 100 m")
}

#[test]
fn a_constant_force_covers_x_in_the_square_root_time() {
    // t = √(2·x·m/F) with F = 2000 N, m = 300 kg.
    let i = constant_force();
    assert!((t100(&i) - (2.0 * 100.0 * 300.0 / 2000.0_f64).sqrt()).abs() < 1e-9);
    // Rotating inertia adds I/r² to the mass: 20 kg more, half on each axle.
    let heavier = AccelInputs {
        wheels_equivalent_mass_kg: [10.0, 10.0],
        ..constant_force()
    };
    assert!((t100(&heavier) - (2.0 * 100.0 * 320.0 / 2000.0_f64).sqrt()).abs() < 1e-9);
    // Uphill the weight takes m·g·sin θ off the force.
    let theta = 5f64.to_radians();
    let uphill = AccelInputs {
        slope_rad: theta,
        ..constant_force()
    };
    let f = 2000.0 - 300.0 * G * theta.sin();
    assert!((t100(&uphill) - (2.0 * 100.0 * 300.0 / f).sqrt()).abs() < 1e-9);
}

#[test]
fn drag_alone_gives_the_log_cosh_distance_and_the_terminal_speed() {
    // m·dv/dt = F − k·v²: x(t) = (m/k)·ln cosh(t·√(F·k)/m), v → √(F/k).
    let k = 0.8;
    let i = AccelInputs {
        drag_n_per_v2: k,
        ..constant_force()
    };
    let (m, f) = (300.0, 2000.0_f64);
    let t = m / (f * k).sqrt() * (100.0 * k / m).exp().acosh();
    assert!((t100(&i) - t).abs() < 1e-4, "{} vs {t}", t100(&i));
    let long = simulate(&i, 0.005, 3000.0, 0.0);
    let v_end = long.samples.last().unwrap().v_mps;
    assert!(
        (v_end - (f / k).sqrt()).abs() < 1e-3 * (f / k).sqrt(),
        "{v_end}"
    );
}

fn shipped(name: &str, sets: &[&str]) -> Setup {
    let overrides: Vec<Override> = sets.iter().map(|s| s.parse().unwrap()).collect();
    setup::load(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("setups")
            .join(name),
        &overrides,
    )
    .unwrap()
    .setup
}

fn inputs(s: &Setup) -> AccelInputs {
    let tyres = solve(s).tyres;
    AccelInputs::of(s, [Axle::Front, Axle::Rear].map(|a| tyres.axle(a).chosen()))
}

#[test]
fn halving_the_time_step_changes_t100_by_less_than_a_millisecond() {
    for name in ["fs-ev.toml", "fs-combustion.toml"] {
        let i = inputs(&shipped(name, &[]));
        let at = |dt: f64| {
            let run = simulate(&i, dt, 100.0, 0.0);
            trackside::accel::Splits::of(&run).t_100m_s.unwrap()
        };
        let (coarse, fine) = (at(trackside::accel::DT_S), at(trackside::accel::DT_S / 2.0));
        assert!((coarse - fine).abs() < 1e-3, "{name}: {coarse} vs {fine}");
    }
}

#[test]
fn the_setup_effects_go_the_right_way() {
    let t = |name: &str, sets: &[&str]| solve(&shipped(name, sets)).accel.splits.t_100m_s.unwrap();
    let base = t("fs-combustion.toml", &[]);
    assert!(
        t("fs-combustion.toml", &["powertrain.shift_time_s=0.15"]) > base,
        "longer shifts are slower"
    );
    assert!(
        t("fs-combustion.toml", &["aero.drag_coefficient=2.0"]) > base,
        "more drag is slower"
    );
    assert!(
        t("fs-combustion.toml", &["environment.slope_deg=2"]) > base,
        "uphill is slower"
    );
}

#[test]
fn a_higher_cg_puts_more_load_on_the_rear_at_launch() {
    // RWD and tyre-limited at launch: load transfer m·a·h/L grows with h, and so does the
    // drive the rear tyres can take.
    let launch = |h: &str| {
        solve(&shipped("fs-combustion.toml", &[h]))
            .accel
            .run
            .samples[0]
    };
    let (low, high) = (
        launch("vehicle.cg_height_m=0.25"),
        launch("vehicle.cg_height_m=0.35"),
    );
    assert!(high.fz_rear_n > low.fz_rear_n && high.drive_force_n > low.drive_force_n);
    // AWD with load-sensitive tyres: the same transfer costs more at the front than it gains at
    // the rear, so the launch acceleration falls.
    let awd = |h: &str| solve(&shipped("fs-ev.toml", &[h])).accel.run.samples[0].a_mps2;
    assert!(awd("vehicle.cg_height_m=0.35") < awd("vehicle.cg_height_m=0.20"));
}

#[test]
fn a_lifting_front_axle_is_reported_not_hidden() {
    // Front static load 285·9.81·0.3 = 839 N against a launch transfer m·a·h/L of about
    // 285·12·0.9/1.53 = 2000 N: the front wheels lift and carry nothing.
    let s = shipped(
        "fs-ev.toml",
        &[
            "vehicle.cg_height_m=0.9",
            "vehicle.front_weight_fraction=0.3",
        ],
    );
    let accel = solve(&s).accel;
    assert!(accel.splits.wheelie);
    assert_eq!(accel.run.samples[0].fz_front_n, 0.0);
    assert!(!solve(&shipped("fs-ev.toml", &[])).accel.splits.wheelie);
}

/// The constant-force car as the studies see it: overall ratio 5 is the final drive.
fn constant_force_study() -> StudyInputs {
    StudyInputs {
        run: constant_force(),
        layout: Layout::Rwd,
        awd_front_torque_fraction: 0.5,
        altitude_m: 0.0,
        air_temperature_c: 15.0,
        final_drive_ratio: 5.0,
    }
}

fn per_unit(rows: &[Sensitivity], key: &str) -> f64 {
    rows.iter()
        .find(|r| r.key == key)
        .and_then(|r| r.dt_100m_s_per_unit())
        .unwrap()
}

#[test]
fn the_sensitivities_of_a_constant_force_car_are_the_derivatives_of_its_square_root_time() {
    // t = √(2·x·m_eq/F): ∂t/∂m = t/(2m); F ∝ η and ∝ the final drive i: ∂t/∂η = −t/(2η),
    // ∂t/∂i = −t/(2i); uphill F − m·g·sin θ: ∂t/∂θ = t·m·g/(2F) per rad at θ = 0.
    let rows = sensitivities(&constant_force_study());
    let (x, m, f) = (100.0, 300.0, 2000.0_f64);
    let t = (2.0 * x * m / f).sqrt();
    let near = |got: f64, want: f64, tol: f64| {
        assert!((got / want - 1.0).abs() < tol, "{got} vs {want}");
    };
    near(per_unit(&rows, "vehicle.mass_kg"), t / (2.0 * m), 1e-4);
    near(
        per_unit(&rows, "powertrain.final_drive_ratio"),
        -t / 10.0,
        1e-3,
    );
    // Efficiency 1 is at its bound: a one-sided step, so the derivative is from 0.99 to 1.
    let eta_mid = 0.995_f64;
    near(
        per_unit(&rows, "powertrain.efficiency"),
        -t / (2.0 * eta_mid.powf(1.5)),
        1e-4,
    );
    near(
        per_unit(&rows, "environment.slope_deg"),
        t * m * G / (2.0 * f) * 1f64.to_radians(),
        1e-3,
    );
    // With endless grip and no resistances the CG, the slip target and the air change nothing.
    for key in [
        "vehicle.cg_height_m",
        "aero.cl_a_m2",
        "environment.altitude_m",
    ] {
        assert!(per_unit(&rows, key).abs() < 1e-12, "{key}");
    }
}

#[test]
fn the_cg_study_spans_100_mm_each_side_for_both_layouts_and_gives_the_rwd_verdict() {
    let s = shipped("fs-combustion.toml", &[]);
    let tyres = solve(&s).tyres;
    let study = StudyInputs::of(
        &s,
        [Axle::Front, Axle::Rear].map(|a| tyres.axle(a).chosen()),
    );
    let cg = CgStudy::of(&study);
    assert_eq!(cg.layouts, vec![Layout::Rwd, Layout::Awd]);
    let heights: Vec<f64> = cg.series(Layout::Rwd).map(|p| p.cg_height_m).collect();
    assert_eq!(heights.len(), 11);
    assert!((heights[0] - (s.vehicle.cg_height_m - 0.1)).abs() < 1e-12);
    assert!((heights[10] - (s.vehicle.cg_height_m + 0.1)).abs() < 1e-12);
    // A traction-limited RWD car is quicker with a higher CG: more load on the driven axle.
    let t75 = |l| {
        cg.series(l)
            .map(|p| p.splits.t_75m_event_s.unwrap())
            .collect::<Vec<_>>()
    };
    let rwd = t75(Layout::Rwd);
    assert!(rwd.windows(2).all(|w| w[1] < w[0]), "{rwd:?}");
    assert!(
        cg.verdict.advice.starts_with("Raise the CG (RWD)"),
        "{:?}",
        cg.verdict
    );
    // The same car with every wheel driven (split as the static loads) loses with height.
    let awd = t75(Layout::Awd);
    assert!(awd[10] > awd[0], "{awd:?}");
}

#[test]
fn the_cg_height_of_an_untroubled_car_hardly_matters() {
    let cg = CgStudy::of(&constant_force_study());
    assert!(
        cg.verdict.advice.starts_with("CG height hardly matters"),
        "{:?}",
        cg.verdict
    );
}
