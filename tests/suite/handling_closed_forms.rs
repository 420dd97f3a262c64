//! The linear bicycle against the closed forms of NOTES.md ("Bicycle-model conventions") and
//! the portfolio's derivative forms (§3.3-3.5), computed here from the raw parameters.

use crate::common;

use proptest::prelude::*;
use trackside::derived::G;
use trackside::handling::stability::Balance;
use trackside::handling::step_steer::{ClosedForm, Form, StepSteer};
use trackside::handling::{Bicycle, CaseKind, Handling, HandlingInputs};
use trackside::tyre::Tyre;
use trackside::tyre::simple::SimpleMf;

/// Portfolio §3.3.4's Adams tyre (NOTES.md), B per rad: only its shape matters here.
fn tyre() -> Tyre {
    Tyre::Simple(SimpleMf {
        b: 0.10398_f64.to_degrees(),
        c: 1.4,
        mu_peak: 1.0,
        mu_load_sensitivity: 0.0,
        fz_nominal_n: 4000.0,
        e: -2.0,
        sh: 0.0,
        sv_n: 0.0,
    })
}

/// A passenger car with given axle stiffnesses (the audi-r8-ride setup's mass and wheelbase).
fn inputs(front_fraction: f64, speeds: &[f64]) -> HandlingInputs {
    HandlingInputs {
        mass_kg: 1650.0,
        wheelbase_m: 2.65,
        front_weight_fraction: front_fraction,
        yaw_inertia_kgm2: 2600.0,
        tyres: [tyre(), tyre()],
        pressure_pa: 2.2e5,
        grip_scale: 1.0,
        given_stiffness_n_per_rad: Some([95_000.0, 110_000.0]),
        step_steer_rad: 0.043633,
        speeds_mps: speeds.to_vec(),
        loads: common::static_loads(1650.0, 2.65, front_fraction),
        static_camber_rad: [0.0, 0.0],
    }
}

fn bicycle(a: f64) -> Bicycle {
    Bicycle {
        mass_kg: 1650.0,
        yaw_inertia_kgm2: 2600.0,
        a_m: a,
        b_m: 2.65 - a,
        cf_n_per_rad: 95_000.0,
        cr_n_per_rad: 110_000.0,
    }
}

fn close(x: f64, y: f64, relative: f64) -> bool {
    (x - y).abs() <= relative * x.abs().max(y.abs()).max(1e-300)
}

#[test]
fn stability_factor_and_speeds_equal_the_stiffness_forms() {
    for a in [1.0, 1.2, 1.42, 1.6] {
        let bike = bicycle(a);
        let (m, b, l, cf, cr) = (1650.0, 2.65 - a, 2.65, 95_000.0, 110_000.0);
        let s = trackside::handling::stability::Stability::of(&bike).unwrap();
        // NOTES.md: K = m·(b·C_r − a·C_f)/(l²·C_f·C_r).
        let k = m * (b * cr - a * cf) / (l * l * cf * cr);
        assert!(
            close(s.k_s2_per_m2, k, 1e-12),
            "a = {a}: {} vs {k}",
            s.k_s2_per_m2
        );
        // Portfolio §3.4 from the derivatives: K = m·N_β/(l·(Y_δ·N_β − Y_β·N_δ)).
        let d = bike.derivatives(20.0);
        let k_derivatives = m * d.n_beta_nm_per_rad
            / (l * (d.y_delta_n_per_rad * d.n_beta_nm_per_rad
                - d.y_beta_n_per_rad * d.n_delta_nm_per_rad));
        assert!(close(k_derivatives, k, 1e-12));
        if k > 0.0 {
            assert!(close(s.v_char_mps.unwrap(), 1.0 / k.sqrt(), 1e-12));
            // Portfolio §3.4: V_char = sqrt((−N_β·V·Y_r + Y_β·V·N_r)/(N_β·m)).
            let v = 20.0;
            let portfolio = ((-d.n_beta_nm_per_rad * v * d.y_r_ns_per_rad
                + d.y_beta_n_per_rad * v * d.n_r_nms_per_rad)
                / (d.n_beta_nm_per_rad * m))
                .sqrt();
            assert!(close(s.v_char_mps.unwrap(), portfolio, 1e-12));
            assert_eq!(s.v_crit_mps, None);
            assert_eq!(s.balance, Balance::Understeer);
        } else {
            assert!(close(s.v_crit_mps.unwrap(), 1.0 / (-k).sqrt(), 1e-12));
            assert_eq!(s.v_char_mps, None);
            assert_eq!(s.balance, Balance::Oversteer);
        }
    }
}

#[test]
fn derivatives_are_the_notes_formulas() {
    let (a, v) = (1.2, 17.8816);
    let (b, cf, cr) = (2.65 - a, 95_000.0, 110_000.0);
    let d = bicycle(a).derivatives(v);
    assert!(close(d.y_beta_n_per_rad, -(cf + cr), 1e-15));
    assert!(close(d.y_r_ns_per_rad, (b * cr - a * cf) / v, 1e-12));
    assert!(close(d.y_delta_n_per_rad, cf, 1e-15));
    assert!(close(d.n_beta_nm_per_rad, b * cr - a * cf, 1e-12));
    assert!(close(
        d.n_r_nms_per_rad,
        -(a * a * cf + b * b * cr) / v,
        1e-12
    ));
    assert!(close(d.n_delta_nm_per_rad, a * cf, 1e-15));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Y_β and N_r are negative for every car; N_β > 0 exactly for the understeering ones.
    #[test]
    fn signs_hold_for_any_bicycle(
        a_fraction in 0.05f64..0.95, l in 1.0f64..4.0, cf in 1e3f64..4e5, cr in 1e3f64..4e5,
        m in 100.0f64..3000.0, v in 0.5f64..100.0,
    ) {
        let bike = Bicycle {
            mass_kg: m, yaw_inertia_kgm2: 0.4 * m * l * l / 4.0,
            a_m: a_fraction * l, b_m: (1.0 - a_fraction) * l, cf_n_per_rad: cf, cr_n_per_rad: cr,
        };
        let d = bike.derivatives(v);
        prop_assert!(d.y_beta_n_per_rad < 0.0 && d.n_r_nms_per_rad < 0.0);
        prop_assert!(d.y_delta_n_per_rad > 0.0 && d.n_delta_nm_per_rad > 0.0);
        let s = trackside::handling::stability::Stability::of(&bike).unwrap();
        prop_assert_eq!(d.n_beta_nm_per_rad > 0.0, s.balance == Balance::Understeer);
        prop_assert_eq!(d.n_beta_nm_per_rad > 0.0, s.k_s2_per_m2 > 0.0);
        prop_assert_eq!(d.n_beta_nm_per_rad > 0.0, s.static_margin > 0.0);
    }
}

#[test]
fn neutral_car_has_zero_k_and_a_first_order_yaw_response() {
    let h = Handling::of(&inputs(0.5, &[17.8816, 35.7632]));
    let neutral = &h.trio[1];
    assert_eq!(neutral.kind, CaseKind::Neutral);
    assert_eq!(neutral.stability.k_s2_per_m2, 0.0);
    assert_eq!(neutral.stability.balance, Balance::Neutral);
    let (cf, cr, l, iz) = (95_000.0, 110_000.0, 2.65, 2600.0);
    let a = l * cr / (cf + cr);
    assert!(close(neutral.bicycle.a_m, a, 1e-12));
    for step in &neutral.step_steer {
        let s = &step.linear;
        assert_eq!(s.closed_form.form, Form::FirstOrder);
        let v = s.v_mps;
        // I_z·r' = N_r·r + N_δ·δ: τ = I_z·V/(a²·C_f + b²·C_r), r_ss = V·δ/l (Ackermann).
        let b = l - a;
        let tau = iz * v / (a * a * cf + b * b * cr);
        let r_ss = v * s.delta_rad / l;
        for (&t, &r) in s.t_s.iter().zip(&s.r_closed_form_rad_per_s) {
            assert!(
                (r - r_ss * (1.0 - (-t / tau).exp())).abs() < 1e-12,
                "t = {t}"
            );
        }
        let m = &s.metrics;
        assert!((m.rise_time_s.unwrap() - tau * 9f64.ln()).abs() < 1e-9);
        assert!((m.settling_time_s.unwrap() - tau * 50f64.ln()).abs() < 1e-9);
        assert_eq!(m.overshoot_fraction, Some(0.0));
    }
}

/// Every form of the closed-form solution against RK4 on the same equations.
#[test]
fn closed_form_step_steer_equals_numerical_integration() {
    // Setup car understeers (a = 1.06 m); the opposite car oversteers with V_crit ≈ 30 m/s.
    let speeds = [5.0, 17.8816, 29.0, 35.7632, 60.0];
    let h = Handling::of(&inputs(0.6, &speeds));
    let mut forms = Vec::new();
    for case in &h.trio {
        for step in &case.step_steer {
            let s = &step.linear;
            let rk4 = s.rk4.as_ref().unwrap();
            assert_eq!(rk4.r_rad_per_s.len(), s.t_s.len());
            let worst = s
                .r_closed_form_rad_per_s
                .iter()
                .zip(&rk4.r_rad_per_s)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max);
            assert!(
                worst < 1e-6,
                "{} at {} m/s ({}): {worst}",
                case.kind.name(),
                s.v_mps,
                s.closed_form.form.name()
            );
            forms.push(s.closed_form.form);
        }
    }
    for form in [
        Form::Underdamped,
        Form::Overdamped,
        Form::FirstOrder,
        Form::Unstable,
    ] {
        assert!(forms.contains(&form), "{form:?} not exercised: {forms:?}");
    }
}

#[test]
fn critically_damped_form_equals_numerical_integration() {
    // ζ falls with speed for the understeering car: find ζ = 1 by bisection.
    let bike = bicycle(1.06);
    let zeta = |v: f64| ClosedForm::of(&bike, v, 0.04).unwrap().zeta.unwrap();
    let (mut lo, mut hi) = (1.0, 60.0);
    assert!(zeta(lo) > 1.0 && zeta(hi) < 1.0);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if zeta(mid) > 1.0 { lo = mid } else { hi = mid }
    }
    let mut s = StepSteer::closed(&bike, 0.5 * (lo + hi), 0.04).unwrap();
    assert_eq!(s.closed_form.form, Form::CriticallyDamped);
    s.simulate(&bike);
    let rk4 = s.rk4.unwrap();
    for (x, y) in s.r_closed_form_rad_per_s.iter().zip(&rk4.r_rad_per_s) {
        assert!((x - y).abs() < 1e-6);
    }
}

#[test]
fn natural_frequency_and_damping_are_the_notes_forms() {
    let a = 1.06;
    let (b, l, m, iz, cf, cr) = (2.65 - a, 2.65, 1650.0, 2600.0, 95_000.0, 110_000.0);
    let k = m * (b * cr - a * cf) / (l * l * cf * cr);
    for v in [10.0, 17.8816, 35.7632] {
        let c = ClosedForm::of(&bicycle(a), v, 0.04).unwrap();
        let wn2 = cf * cr * l * l * (1.0 + k * v * v) / (m * iz * v * v);
        let two_zeta_wn = (cf + cr) / (m * v) + (a * a * cf + b * b * cr) / (iz * v);
        assert!(close(c.wn_rad_per_s.unwrap().powi(2), wn2, 1e-12));
        assert!(close(
            2.0 * c.zeta.unwrap() * c.wn_rad_per_s.unwrap(),
            two_zeta_wn,
            1e-12
        ));
        // r_ss = (V/l)/(1 + K·V²)·δ.
        assert!(close(
            c.r_ss_rad_per_s.unwrap(),
            v / l / (1.0 + k * v * v) * 0.04,
            1e-12
        ));
    }
}

#[test]
fn responses_are_the_steady_state_of_the_equations() {
    for a in [1.06, 1.6] {
        let h = Handling::of(&inputs(1.0 - a / 2.65, &[20.0]));
        let case = &h.trio[0];
        let (b, l, m, iz, cf, cr) = (2.65 - a, 2.65, 1650.0, 2600.0, 95_000.0, 110_000.0);
        let k = m * (b * cr - a * cf) / (l * l * cf * cr);
        for p in case.responses.iter().filter(|p| p.v_mps > 0.0) {
            let v = p.v_mps;
            if 1.0 + k * v * v <= 0.0 {
                assert_eq!(p.yaw_rate_per_s, None);
                assert_eq!(p.sideslip_rad_per_rad, None);
                continue;
            }
            // 0 = A·x + B: solve the 2×2 system for (β, r) per unit δ (Cramer's rule).
            let a11 = -(cf + cr) / (m * v);
            let a12 = (b * cr - a * cf) / (m * v * v) - 1.0;
            let a21 = (b * cr - a * cf) / iz;
            let a22 = -(a * a * cf + b * b * cr) / (iz * v);
            let (b1, b2) = (cf / (m * v), a * cf / iz);
            let det = a11 * a22 - a12 * a21;
            let beta = (-b1 * a22 + b2 * a12) / det;
            let r = (-a11 * b2 + a21 * b1) / det;
            assert!(close(p.yaw_rate_per_s.unwrap(), r, 1e-9), "{v}");
            assert!(close(p.sideslip_rad_per_rad.unwrap(), beta, 1e-9), "{v}");
            assert!(close(p.curvature_per_m_per_rad.unwrap(), r / v, 1e-9));
            assert!(close(p.lateral_accel_mps2_per_rad.unwrap(), r * v, 1e-9));
        }
        assert!(close(
            case.responses[0].curvature_per_m_per_rad.unwrap(),
            1.0 / l,
            1e-12
        ));
    }
}

#[test]
fn neutral_steer_point_static_margin_and_understeer_gradient() {
    let (l, m, cf, cr) = (2.65, 1650.0, 95_000.0, 110_000.0);
    for a in [1.06, 1.42, 1.6] {
        let s = trackside::handling::stability::Stability::of(&bicycle(a)).unwrap();
        // The NSP is where the axle forces of a pure sideslip balance: l·C_r/(C_f + C_r).
        let nsp = cr / (cf + cr);
        assert!(close(s.nsp_fraction, nsp, 1e-12));
        assert!((s.static_margin - (nsp - a / l)).abs() < 1e-12);
        // Gillespie's form: W_f/C_f − W_r/C_r, rad per g, with the axle weights W.
        let (wf, wr) = (m * G * (l - a) / l, m * G * a / l);
        let gradient = (wf / cf - wr / cr).to_degrees();
        assert!(close(s.understeer_gradient_deg_per_g, gradient, 1e-12));
    }
}

#[test]
fn tangent_speed_formula_equals_the_stiffness_form() {
    let h = Handling::linear(&inputs(0.55, &[20.0]));
    let (l, m, cr) = (2.65, 1650.0, 110_000.0);
    for case in &h.trio {
        let (a, b) = (case.bicycle.a_m, case.bicycle.b_m);
        let expected = (b * l * cr / (m * a)).sqrt();
        assert!(close(case.tangent.formula_mps.unwrap(), expected, 1e-12));
    }
}

#[test]
fn above_the_critical_speed_there_is_no_steady_state() {
    let h = Handling::of(&inputs(0.4, &[20.0, 60.0]));
    let setup = &h.trio[0];
    let v_crit = setup.stability.v_crit_mps.unwrap();
    assert!(20.0 < v_crit && v_crit < 60.0, "{v_crit}");
    let fast = &setup.step_steer[1].linear;
    assert_eq!(fast.closed_form.form, Form::Unstable);
    assert_eq!(fast.closed_form.wn_rad_per_s, None);
    assert_eq!(fast.closed_form.r_ss_rad_per_s, None);
    assert_eq!(fast.metrics.settling_time_s, None);
    assert!(fast.r_closed_form_rad_per_s.iter().all(|r| r.is_finite()));
    for p in &setup.responses {
        assert_eq!(p.yaw_rate_per_s.is_some(), p.v_mps < v_crit, "{}", p.v_mps);
    }
    let slow = &setup.step_steer[0].linear;
    assert!(slow.closed_form.r_ss_rad_per_s.is_some() && slow.metrics.rise_time_s.is_some());
}
