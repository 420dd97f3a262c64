//! The acceleration run's physics against what a race engineer checks it with: closed forms
//! for the launch, the slip and the load transfer; the shift points of a rising torque curve;
//! and the effects that must go the right way (a heavier car is slower, traction control at
//! the tyre's peak is never slower than a fixed slip target).

use crate::common;

use std::f64::consts::PI;
use std::path::Path;

use trackside::accel::slip_study::SlipStudy;
use trackside::accel::{Accel, AccelInputs, DT_S, Splits, simulate};
use trackside::derived::G;
use trackside::setup::choice::{Layout, SlipMode};
use trackside::setup::{self, Override, Setup};
use trackside::solve::solve;
use trackside::tyre::Tyre;
use trackside::tyre::axle::Axle;
use trackside::tyre::simple::SimpleMf;

/// A load-insensitive simple Magic Formula with C = 1 and E = 0:
/// F = μ·Fz·sin(atan(B·κ)) = μ·Fz·B·κ/√(1 + (B·κ)²).
fn saturating_tyre(mu: f64, b: f64) -> Tyre {
    Tyre::Simple(SimpleMf {
        b,
        c: 1.0,
        mu_peak: mu,
        mu_load_sensitivity: 0.0,
        fz_nominal_n: 1000.0,
        e: 0.0,
        sh: 0.0,
        sv_n: 0.0,
    })
}

/// 300 kg, no resistances, no rotating inertia, a constant 100 N·m through an overall ratio
/// of 5 on 0.25 m wheels (2000 N), rear-wheel drive on `tyre`.
fn car(tyre: Tyre) -> AccelInputs {
    common::constant_force_car(tyre, 0.45)
}

fn launch(i: &AccelInputs) -> trackside::accel::Sample {
    simulate(i, DT_S, 1.0, 0.0).samples[0]
}

#[test]
fn a_tyre_limited_launch_on_a_constant_mu_tyre_meets_the_closed_form() {
    // Moments about the contact patches with the whole axle at μ·Fz:
    // RWD a = μ·g·(1 − w_f)·L/(L − μ·h), FWD a = μ·g·w_f·L/(L + μ·h), AWD a = μ·g.
    // B = 1e5 saturates Fx at μ·Fz to 1e-12 at κ = 0.1; the engine's 1e5 N·m never limits.
    // The load-transfer iteration stops at 1e-7 m/s², 1e-8 of these accelerations.
    let (mu, wf, l, h) = (1.4, 0.45, 1.5, 0.3);
    for grip in [1.0, 0.7] {
        let m = mu * grip;
        for (front_share, closed_form) in [
            (0.0, m * G * (1.0 - wf) * l / (l - m * h)),
            (1.0, m * G * wf * l / (l + m * h)),
            (0.5, m * G),
        ] {
            for mode in [SlipMode::Target, SlipMode::Peak] {
                let i = AccelInputs {
                    front_drive_fraction: front_share,
                    grip_scale: grip,
                    slip_mode: mode,
                    torque_nm: vec![1e5, 1e5],
                    ..car(saturating_tyre(mu, 1e5))
                };
                let a = launch(&i).a_mps2;
                assert!(
                    (a / closed_form - 1.0).abs() < 1e-7,
                    "share {front_share}, grip {grip}, {mode:?}: {a} vs {closed_form}"
                );
            }
        }
    }
}

#[test]
fn below_the_tyres_limit_the_slip_is_the_one_that_gives_the_drive() {
    // Engine-limited (600 N against about 7000 N of grip): each rear tyre gives half the drive F at the slip of the inverse of the
    // C = 1 curve, κ = (F/D)/(B·√(1 − (F/D)²)), D = μ·Fz. On a surface of grip g the friction
    // is g·μ and the slope at zero slip stays B·D: κ = g·(F/gD)/(B·√(1 − (F/gD)²)).
    let (mu, b) = (2.0, 12.0);
    let slip = |s: &trackside::accel::Sample, grip: f64| {
        let ratio = 0.5 * s.drive_force_n / (grip * mu * 0.5 * s.fz_rear_n);
        grip * ratio / (b * (1.0 - ratio * ratio).sqrt())
    };
    let mut at_unit_grip = 0.0;
    for grip in [1.0, 0.7] {
        let i = AccelInputs {
            grip_scale: grip,
            torque_nm: vec![30.0, 30.0],
            ..car(saturating_tyre(mu, b))
        };
        let s = launch(&i);
        assert!(
            (s.drive_force_n - 600.0).abs() < 1e-6,
            "{}",
            s.drive_force_n
        );
        let want = slip(&s, grip);
        assert!(
            (s.slip_ratio_rear - want).abs() < 1e-7,
            "{} vs {want}",
            s.slip_ratio_rear
        );
        assert_eq!((s.slip_ratio, s.slip_ratio_front), (s.slip_ratio_rear, 0.0));
        if grip == 1.0 {
            at_unit_grip = s.slip_ratio_rear;
        } else {
            // Friction, not stiffness: the slip for this force grows by a few per cent, not by
            // the 1/g = 43 % a scaled force curve would give.
            assert!((s.slip_ratio_rear / at_unit_grip - 1.0).abs() < 0.05);
        }
    }
}

#[test]
fn the_engine_turns_with_the_wheels_at_their_actual_slip() {
    // ω_e = i·v·(1 + κ)/r for a locked clutch, on the shipped cars, wherever the engine
    // (not the launch clutch or a shift) sets the drive.
    for name in ["fs-ev.toml", "fs-combustion.toml"] {
        let s = shipped(name, &[]);
        let i = inputs(&s);
        let run = simulate(&i, DT_S, 100.0, 0.0);
        let mut checked = 0;
        for sample in run.samples.iter().filter(|s| s.rpm > i.launch_rpm + 1.0) {
            if sample.limit == trackside::accel::Limit::Shift {
                continue;
            }
            let ratio = i.overall_ratios[sample.gear - 1];
            let r = i.driven_radius_m();
            let want = sample.v_mps * (1.0 + sample.slip_ratio) / r * ratio * 60.0 / (2.0 * PI);
            assert!((sample.rpm / want - 1.0).abs() < 1e-9, "{name}: {sample:?}");
            checked += 1;
        }
        assert!(checked > 100, "{name}: {checked}");
        // Engine-limited at 100 m the tyre runs far below the driver's target.
        let last = run.samples.last().unwrap();
        assert!(last.limit != trackside::accel::Limit::Tyre, "{name}");
        assert!(last.slip_ratio < 0.05, "{name}: {}", last.slip_ratio);
    }
}

#[test]
fn drag_at_the_centre_of_pressure_unloads_the_front_axle() {
    // At the terminal speed (a = 0) the drag equals the drive F, applied at h_cp above the road
    // against the drive at the road: the front axle loses F·h_cp/L.
    let k = 0.8;
    for h_cp in [0.3, 0.6] {
        let i = AccelInputs {
            drag_n_per_v2: k,
            centre_of_pressure_height_m: h_cp,
            tyres: [saturating_tyre(1e3, 10.0), saturating_tyre(1e3, 10.0)],
            ..car(saturating_tyre(1e3, 10.0))
        };
        let run = simulate(&i, 0.005, 3000.0, 0.0);
        let end = run.samples.last().unwrap();
        let static_front = 300.0 * G * 0.45;
        let want = static_front - (300.0 * end.a_mps2 * 0.3 + k * end.v_mps.powi(2) * h_cp) / 1.5;
        assert!(
            (end.fz_front_n - want).abs() < 1e-6,
            "{} vs {want}",
            end.fz_front_n
        );
        assert!((end.fz_front_n - (static_front - 2000.0 * h_cp / 1.5)).abs() < 0.1);
    }
}

#[test]
fn a_torque_curve_that_rises_to_the_limit_shifts_exactly_at_the_rev_limit_in_every_gear() {
    // With the torque still rising at the limit, no gear ever gives more drive than the one
    // the car is in: every shift is at the limiter, v = ω_limit·r/(i·(1 + κ)), κ ~ 1e-8 on an
    // endless-grip tyre.
    let limit_rpm = 10_000.0;
    let i = AccelInputs {
        torque_rpm: vec![0.0, limit_rpm],
        torque_nm: vec![40.0, 60.0],
        overall_ratios: vec![12.0, 9.0, 7.0, 5.5],
        rev_limit_rpm: limit_rpm,
        shift_time_s: 0.05,
        drag_n_per_v2: 0.5,
        ..car(saturating_tyre(1e4, 1e4))
    };
    let run = simulate(&i, DT_S, 2000.0, 0.0);
    assert_eq!(run.shifts.len(), 3);
    let limit_speed = |ratio: f64| limit_rpm * 2.0 * PI / 60.0 * 0.25 / ratio;
    for shift in &run.shifts {
        let want = limit_speed(i.overall_ratios[shift.from_gear - 1]);
        assert!(
            (shift.v_mps / want - 1.0).abs() < 1e-6,
            "{shift:?} vs {want}"
        );
    }
    let top = run.samples.iter().map(|s| s.rpm).fold(0.0, f64::max);
    assert!(top <= limit_rpm * (1.0 + 1e-9), "{top}");
    // In the last gear the limiter holds the engine at the limit, the tyre at the slip that
    // carries the resistance (a realistic slip stiffness: the endless one above would make the
    // hold too stiff for the explicit steps).
    let held = AccelInputs {
        overall_ratios: vec![5.5],
        ..AccelInputs {
            tyres: [saturating_tyre(3.0, 20.0), saturating_tyre(3.0, 20.0)],
            ..i.clone()
        }
    };
    let end = *simulate(&held, DT_S, 2000.0, 0.0).samples.last().unwrap();
    assert!((end.rpm / limit_rpm - 1.0).abs() < 1e-9, "{end:?}");
    let wheel = end.v_mps * (1.0 + end.slip_ratio) / 0.25 * 5.5 * 60.0 / (2.0 * PI);
    assert!((wheel / limit_rpm - 1.0).abs() < 1e-6, "{end:?}");
    assert!(end.a_mps2.abs() < 1e-3 && end.slip_ratio > 1e-3, "{end:?}");
}

#[test]
fn a_tyre_limited_car_shifts_at_the_rev_limit_and_not_before() {
    // The R8 run as RWD (its CG study's other layout) holds its target slip κ through first
    // gear, where its torque at the limit beats second gear's: the engine reaches the limit at
    // v = ω_limit·r/(i·(1 + κ)), and the first shift is there, at every CG height of its CG
    // study. (A shift search that landed exactly on the shift point once ended at the step's
    // start instead, shifting up to 13 ms early.)
    let s = shipped("audi-r8-ride.toml", &[]);
    let study = trackside::accel::StudyInputs::of(
        &s,
        [Axle::Front, Axle::Rear].map(|a| solve(&s).tyres.axle(a).chosen()),
    );
    for k in -5..=5 {
        let i = AccelInputs {
            cg_height_m: s.vehicle.cg_height_m + 0.02 * f64::from(k),
            ..study.with_layout(Layout::Rwd)
        };
        let run = simulate(&i, DT_S, 100.0, 0.0);
        let first = run.shifts[0];
        let before = run
            .samples
            .iter()
            .rev()
            .find(|p| p.t_s < first.t_s)
            .unwrap();
        let kappa = i.target_slip_ratio;
        assert_eq!(
            (before.limit, before.slip_ratio_rear),
            (trackside::accel::Limit::Tyre, kappa)
        );
        let limit_speed = i.rev_limit_rpm * 2.0 * PI / 60.0 * i.wheel_radius_m[1]
            / (i.overall_ratios[0] * (1.0 + kappa));
        assert!(
            (first.v_mps / limit_speed - 1.0).abs() < 1e-9,
            "CG {}: shift at {} m/s, the limit at {limit_speed}",
            i.cg_height_m,
            first.v_mps
        );
    }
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

fn splits(i: &AccelInputs) -> Splits {
    Accel::of(i).splits
}

/// A few cars around the shipped ones, drawn from a fixed seed: setup, overrides.
fn variants() -> Vec<(&'static str, Vec<String>)> {
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut uniform = |lo: f64, hi: f64| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        lo + (hi - lo) * (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut out: Vec<(&'static str, Vec<String>)> = ["fs-ev.toml", "fs-combustion.toml"]
        .into_iter()
        .map(|n| (n, Vec::new()))
        .collect();
    out.push(("audi-r8-ride.toml", Vec::new()));
    for k in 0..4 {
        let name = if k % 2 == 0 {
            "fs-ev.toml"
        } else {
            "fs-combustion.toml"
        };
        out.push((
            name,
            vec![
                format!("vehicle.mass_kg={:.1}", uniform(220.0, 340.0)),
                format!("vehicle.cg_height_m={:.3}", uniform(0.2, 0.35)),
                format!("vehicle.front_weight_fraction={:.3}", uniform(0.4, 0.5)),
                format!("aero.downforce_coefficient={:.2}", uniform(0.0, 4.0)),
                format!("environment.grip_scale={:.2}", uniform(0.6, 1.1)),
                format!("driver.target_slip_ratio={:.3}", uniform(0.04, 0.2)),
                format!(
                    "powertrain.final_drive_ratio={:.2}",
                    uniform(2.6, 3.4) * if k % 2 == 0 { 4.0 } else { 1.0 }
                ),
            ],
        ));
    }
    out
}

#[test]
fn a_heavier_car_is_slower_in_either_slip_mode() {
    for (name, sets) in variants() {
        let mut sets: Vec<&str> = sets.iter().map(String::as_str).collect();
        let base = shipped(name, &sets);
        let heavier = format!("vehicle.mass_kg={}", base.vehicle.mass_kg + 30.0);
        sets.push(&heavier);
        let heavy = shipped(name, &sets);
        for mode in [SlipMode::Target, SlipMode::Peak] {
            let run = |s: &Setup| {
                splits(&AccelInputs {
                    slip_mode: mode,
                    ..inputs(s)
                })
            };
            let (light, heavy) = (run(&base), run(&heavy));
            for (what, l, h) in [
                ("event", light.t_75m_event_s, heavy.t_75m_event_s),
                ("100 m", light.t_100m_s, heavy.t_100m_s),
                ("100 km/h", light.t_0_100kmh_s, heavy.t_0_100kmh_s),
            ] {
                let (l, h) = (l.unwrap(), h.unwrap());
                assert!(h > l, "{name} {sets:?} {mode:?} {what}: {h} <= {l}");
            }
        }
    }
}

/// The run's integration error: halving the step moves t(100 m) by less than 1 ms; peak and
/// fixed targets are compared to a tenth of that.
const TIMING_TOLERANCE_S: f64 = 1e-4;

/// How much quicker than the peak a fixed slip a little below it can be on a power-capped AWD
/// car, s: an axle at its peak turns power into slip, F·v·κ, that the other axle's power-capped
/// drive then lacks, while the force it gains over a slightly lower slip is second order.
const POWER_SHARED_BY_AXLES_S: f64 = 5e-4;

#[test]
fn traction_control_at_the_peak_is_never_slower_than_a_fixed_target() {
    // At the same speed the peak gives each axle at least the force a fixed target gives (the
    // tyre's most, or the same powertrain-limited force at a slip no higher), so the speed is
    // never lower at any time; on a power-capped AWD car the axles share the power, and the
    // peak is within POWER_SHARED_BY_AXLES_S of the best fixed target.
    for (name, sets) in variants() {
        let sets: Vec<&str> = sets.iter().map(String::as_str).collect();
        let i = inputs(&shipped(name, &sets));
        let shares_power = i.power_cap_w.is_some() && i.drive_shares().iter().all(|s| *s > 0.0);
        let tolerance = if shares_power {
            POWER_SHARED_BY_AXLES_S
        } else {
            TIMING_TOLERANCE_S
        };
        let at = |mode, target| {
            splits(&AccelInputs {
                slip_mode: mode,
                target_slip_ratio: target,
                ..i.clone()
            })
        };
        let peak = at(SlipMode::Peak, 0.1);
        for k in 1..=15 {
            let fixed = at(SlipMode::Target, 0.02 * k as f64);
            for (what, p, f) in [
                ("event", peak.t_75m_event_s, fixed.t_75m_event_s),
                ("100 m", peak.t_100m_s, fixed.t_100m_s),
            ] {
                let (p, f) = (p.unwrap(), f.unwrap());
                assert!(p <= f + tolerance, "{name} {sets:?} {k} {what}: {p} > {f}");
            }
        }
        let study = SlipStudy::of(&i);
        let best = study.at_best_target.t_75m_event_s.unwrap();
        let p = peak.t_75m_event_s.unwrap();
        assert!(
            p <= best + tolerance,
            "{name} {sets:?}: {p} vs {best} at {}",
            study.best_target_slip
        );
        assert!(study.setup_target_loss_s().unwrap() >= 0.0);
    }
}
