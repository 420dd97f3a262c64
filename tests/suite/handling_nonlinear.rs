//! The bicycle on the tyre curves (portfolio §3.3.4): trim, stability loss, limit and the
//! nonlinear step steer, against closed forms of the simple Magic Formula computed here.

use crate::common;

use trackside::derived::G;
use trackside::handling::nonlinear::{Axles, Car, LimitAxle};
use trackside::handling::{Handling, HandlingInputs};
use trackside::setup;
use trackside::solve::solve;
use trackside::tyre::Tyre;
use trackside::tyre::axle::Axle;
use trackside::tyre::simple::SimpleMf;

const B: f64 = 12.0;
const C: f64 = 1.5;
const E: f64 = 0.3;
const MU: f64 = 1.6;
const FZ0: f64 = 700.0;

fn simple(sensitivity: f64) -> SimpleMf {
    SimpleMf {
        b: B,
        c: C,
        mu_peak: MU,
        mu_load_sensitivity: sensitivity,
        fz_nominal_n: FZ0,
        e: E,
        sh: 0.0,
        sv_n: 0.0,
    }
}

/// An FS car on simple-MF tyres; `sensitivity` 0 makes Fy proportional to Fz.
fn inputs(front_fraction: f64, sensitivity: f64) -> HandlingInputs {
    HandlingInputs {
        mass_kg: 285.0,
        wheelbase_m: 1.53,
        front_weight_fraction: front_fraction,
        yaw_inertia_kgm2: 115.0,
        tyres: [
            Tyre::Simple(simple(sensitivity)),
            Tyre::Simple(simple(sensitivity)),
        ],
        pressure_pa: 0.83e5,
        grip_scale: 1.0,
        given_stiffness_n_per_rad: None,
        step_steer_rad: 0.043633,
        speeds_mps: vec![17.8816, 35.7632],
        loads: common::static_loads(285.0, 1.53, front_fraction),
        static_camber_rad: [0.0, 0.0],
    }
}

/// Both tyres of an axle at wheel load `fz`, bicycle axes: 2·μ(Fz)·Fz·sin(C·atan(Bα − E(Bα − atan Bα))).
fn axle_force(fz: f64, sensitivity: f64, alpha: f64) -> f64 {
    let mu = MU * (1.0 + sensitivity * (fz - FZ0) / FZ0);
    let x = B * alpha;
    2.0 * mu * fz * (C * (x - E * (x - x.atan())).atan()).sin()
}

fn axle_slope(fz: f64, sensitivity: f64, alpha: f64) -> f64 {
    let h = 1e-6;
    (axle_force(fz, sensitivity, alpha + h) - axle_force(fz, sensitivity, alpha - h)) / (2.0 * h)
}

/// The slip that gives `force` on the rising branch, by bisection on the closed form.
fn slip_for(fz: f64, sensitivity: f64, force: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 0.13);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if axle_force(fz, sensitivity, mid) < force {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn load_proportional_tyres_keep_the_neutral_car_neutral() {
    let h = Handling::of(&inputs(0.47, 0.0));
    let neutral = &h.trio[1];
    assert_eq!(neutral.stability.k_s2_per_m2, 0.0);
    let n = neutral.nonlinear.as_ref().unwrap();
    let l = 1.53;
    for curve in &n.trims {
        assert_eq!(curve.points.len(), 41);
        for (k, p) in curve.points.iter().enumerate() {
            // At the limit both axles sit on their peak, where the slope is zero and the
            // inverse of the curve is ill-conditioned: 1e-6 rad there.
            let tolerance = if k + 1 == curve.points.len() {
                1e-6
            } else {
                1e-9
            };
            assert!(
                (p.alpha_front_rad - p.alpha_rear_rad).abs() < tolerance,
                "a_y {}: {} vs {}",
                p.ay_mps2,
                p.alpha_front_rad,
                p.alpha_rear_rad
            );
            let ackermann = l * p.ay_mps2 / curve.v_mps.powi(2);
            assert!((p.steer_rad - ackermann).abs() < tolerance);
        }
    }
    // Both axles saturate together at μ·g, at every speed (no load transfer, no aero).
    for curve in &n.trims {
        assert!(
            (curve.limit_mps2 / (MU * G) - 1.0).abs() < 1e-8,
            "{}",
            curve.limit_mps2
        );
    }
}

#[test]
fn a_small_trim_is_the_linear_one() {
    let h = Handling::of(&inputs(0.47, -0.12));
    let curves = &h.curves[0].axles;
    let bike = h.trio[0].bicycle;
    let car = Car {
        bike: &bike,
        axles: Axles {
            front: &curves[0],
            rear: &curves[1],
        },
    };
    let (m, l, ay) = (285.0, 1.53, 1e-3);
    let p = car.trim(20.0, ay).unwrap();
    let alpha_f = m * bike.b_m * ay / (l * bike.cf_n_per_rad);
    let alpha_r = m * bike.a_m * ay / (l * bike.cr_n_per_rad);
    assert!((p.alpha_front_rad / alpha_f - 1.0).abs() < 1e-6);
    assert!((p.alpha_rear_rad / alpha_r - 1.0).abs() < 1e-6);
    // δ = l/R·(1 + K·V²) (NOTES.md) in the linear range.
    let k = h.trio[0].stability.k_s2_per_m2;
    let linear = l * ay / 400.0 * (1.0 + k * 400.0);
    assert!((p.steer_rad / linear - 1.0).abs() < 1e-5);
}

/// Rearward CG with load-sensitive tyres: the rear axle saturates first, and the trimmed car
/// diverges where C_f'·C_r'·l² + m·V²·(b·C_r' − a·C_f') = 0 (det A of the local linearisation).
#[test]
fn rear_limited_car_loses_stability_where_the_local_determinant_vanishes() {
    let s = -0.12;
    let h = Handling::of(&inputs(0.40, s));
    let setup = &h.trio[0];
    let n = setup.nonlinear.as_ref().unwrap();
    let (m, l) = (285.0, 1.53);
    let (a, b) = (setup.bicycle.a_m, setup.bicycle.b_m);
    let (fz_f, fz_r) = (m * G * 0.40 / 2.0, m * G * 0.60 / 2.0);
    let mu_r = MU * (1.0 + s * (fz_r - FZ0) / FZ0);
    for curve in &n.trims {
        assert_eq!(curve.limit_axle, LimitAxle::Rear);
        // Its lateral limit: the rear axle's peak 2·μ(Fz_r)·Fz_r over its share a/l.
        assert!((curve.limit_mps2 / (2.0 * mu_r * fz_r * l / (m * a)) - 1.0).abs() < 1e-8);
        let v = curve.v_mps;
        let lost = curve
            .stability_lost_mps2
            .expect("unstable before the limit");
        assert!(lost < curve.limit_mps2);
        let det = |ay: f64| {
            let alpha_f = slip_for(fz_f, s, m * ay * b / l);
            let alpha_r = slip_for(fz_r, s, m * ay * a / l);
            let (cf, cr) = (axle_slope(fz_f, s, alpha_f), axle_slope(fz_r, s, alpha_r));
            cf * cr * l * l + m * v * v * (b * cr - a * cf)
        };
        assert!(
            det(lost * (1.0 - 1e-4)) > 0.0 && det(lost * (1.0 + 1e-4)) < 0.0,
            "V {v}: {lost}"
        );
    }
}

#[test]
fn front_limited_car_is_stable_up_to_its_limit() {
    let h = Handling::of(&inputs(0.60, -0.12));
    let n = h.trio[0].nonlinear.as_ref().unwrap();
    for curve in &n.trims {
        assert_eq!(curve.limit_axle, LimitAxle::Front);
        assert_eq!(curve.stability_lost_mps2, None);
        assert!(curve.points.iter().all(|p| p.stable));
    }
}

#[test]
fn a_small_step_on_the_tyre_curves_follows_the_linear_one() {
    let mut i = inputs(0.47, -0.12);
    i.step_steer_rad = 1e-4;
    let h = Handling::of(&i);
    for case in &h.trio {
        for step in &case.step_steer {
            let r_ss = step.linear.closed_form.r_ss_rad_per_s.unwrap();
            let nl = step.nonlinear.as_ref().unwrap();
            assert_eq!(nl.trace.r_rad_per_s.len(), step.linear.t_s.len());
            for (x, y) in nl
                .trace
                .r_rad_per_s
                .iter()
                .zip(&step.linear.r_closed_form_rad_per_s)
            {
                assert!((x - y).abs() < 1e-4 * r_ss);
            }
            assert!((nl.r_ss_rad_per_s.unwrap() / r_ss - 1.0).abs() < 1e-4);
        }
    }
}

/// Portfolio §3.3.4, Plot 5: for the understeering car the yaw rate is lower with the tyre
/// curves (the saturating front asks for more slip), and the run settles on its own trim.
#[test]
fn tyre_curves_give_a_lower_yaw_rate() {
    let setup = setup::load(&common::setup_path("audi-r8-ride.toml"), &[])
        .unwrap()
        .setup;
    let tyres = solve(&setup).tyres;
    let inputs = HandlingInputs::of(
        &setup,
        [Axle::Front, Axle::Rear].map(|a| tyres.axle(a).chosen()),
    );
    let h = Handling::of(&inputs);
    let understeer = h
        .trio
        .iter()
        .find(|c| c.stability.balance == trackside::handling::stability::Balance::Understeer)
        .unwrap();
    let step = &understeer.step_steer[0];
    let linear = step.linear.closed_form.r_ss_rad_per_s.unwrap();
    let nl = step.nonlinear.as_ref().unwrap();
    let nonlinear = nl.r_ss_rad_per_s.unwrap();
    assert!(nonlinear < linear, "{nonlinear} vs {linear}");
    let last = *nl.trace.r_rad_per_s.last().unwrap();
    assert!(last < linear);
    assert!(nl.metrics.settling_time_s.is_some());
    assert!((last / nonlinear - 1.0).abs() < 0.02);
}
