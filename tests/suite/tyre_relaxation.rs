//! Slip relaxation: the PAC2002 relaxation lengths against their closed form
//! at the nominal load, step responses that settle on the steady Magic Formula and reach 63 %
//! after one relaxation length at small slip, and a model that stays finite at standstill.

use crate::common;

use common::tir_number as key;

use trackside::tyre::Operating;
use trackside::tyre::mf::MagicFormula;
use trackside::tyre::relaxation::{Deflection, RelaxationLengths, relaxation_lengths};
use trackside::tyre::tir::PropertyFile;
use trackside::tyre::transient::{StepInput, step_response};

fn team_tyre() -> MagicFormula {
    let path = common::root().join("assets/tyres/fs-slick-16x7.5-10.tir");
    MagicFormula::from_file(&PropertyFile::read(&path).unwrap()).unwrap()
}

#[test]
fn pac2002_relaxation_lengths_at_the_nominal_load_are_the_closed_form() {
    let Some(path) = common::shared("reference/tyre/more/chrono_mf_185_80R14_PAC2002.tir") else {
        return;
    };
    let text = std::fs::read_to_string(&path).unwrap();
    let tyre = MagicFormula::from_file(&PropertyFile::read(&path).unwrap()).unwrap();
    let (fz0, r0) = (key(&text, "FNOMIN"), key(&text, "UNLOADED_RADIUS"));
    let lengths =
        relaxation_lengths(&tyre, &common::rolling(fz0 * key(&text, "LFZO"), 20.0)).unwrap();
    // At Fz = Fz0': dfz = 0, so σκ = PTX1·R0·LSGKP and σα = PTY1·sin(2·atan(1/PTY2))·R0·LFZO·LSGAL.
    let sigma_kappa = key(&text, "PTX1") * r0 * key(&text, "LSGKP");
    let sigma_alpha = key(&text, "PTY1")
        * (2.0 * (1.0 / key(&text, "PTY2")).atan()).sin()
        * r0
        * key(&text, "LFZO")
        * key(&text, "LSGAL");
    assert!(
        (lengths.sigma_kappa_m / sigma_kappa - 1.0).abs() < 1e-12,
        "{lengths:?}"
    );
    assert!(
        (lengths.sigma_alpha_m / sigma_alpha - 1.0).abs() < 1e-12,
        "{lengths:?}"
    );
}

#[test]
fn a_step_settles_on_the_steady_force_and_reaches_63_percent_after_one_relaxation_length() {
    let tyre = team_tyre();
    let op = common::rolling(700.0, 15.0);
    let lengths = relaxation_lengths(&tyre, &op).unwrap();
    for input in [
        StepInput::SlipAngle {
            alpha_rad: 0.2f64.to_radians(),
        },
        StepInput::SlipRatio { kappa: 0.002 },
    ] {
        let r = step_response(&tyre, &op, &lengths, input);
        let last = r.points.last().unwrap();
        // Six relaxation lengths leave e^-6 of the step: within 0.3 % of the steady force.
        assert!(
            (last.relaxed_n / last.steady_n - 1.0).abs() < 3e-3,
            "{input:?}: {last:?}"
        );
        // At small slip the force is linear in the lagged slip: 63.2 % at s = σ.
        let d = r.distance_63_m.unwrap();
        assert!(
            (d / r.sigma_m - 1.0).abs() < 0.02,
            "{input:?}: {d} vs σ {}",
            r.sigma_m
        );
    }
    // Past the peak the force saturates: it gets to 63 % of its value sooner.
    let large = step_response(
        &tyre,
        &op,
        &lengths,
        StepInput::SlipAngle {
            alpha_rad: 8f64.to_radians(),
        },
    );
    assert!(large.distance_63_m.unwrap() < 0.9 * large.sigma_m);
}

#[test]
fn much_later_the_lag_is_the_steady_state_exactly() {
    let lengths = RelaxationLengths {
        sigma_kappa_m: 0.2,
        sigma_alpha_m: 0.3,
    };
    // Vsx = κ·|Vx| and Vsy = tan α·|Vx|: the lagged slips become κ and α.
    let (v, kappa, alpha) = (20.0, 0.05, 0.07_f64);
    let mut state = Deflection::default();
    for _ in 0..2000 {
        state = state.advance(&lengths, 1e-3, v, kappa * v, alpha.tan() * v);
    }
    let (k, a) = state.slips(&lengths);
    assert!(
        (k - kappa).abs() < 1e-12 && (a - alpha).abs() < 1e-12,
        "{k} {a}"
    );
    // One exact step equals many small ones.
    let one = Deflection::default().advance(&lengths, 0.01, v, 1.0, 2.0);
    let mut many = Deflection::default();
    for _ in 0..1000 {
        many = many.advance(&lengths, 1e-5, v, 1.0, 2.0);
    }
    assert!((one.u_m - many.u_m).abs() < 1e-12 && (one.v_m - many.v_m).abs() < 1e-12);
}

#[test]
fn at_standstill_nothing_is_nan_or_infinite() {
    let tyre = team_tyre();
    let op = common::rolling(700.0, 0.0);
    let lengths = relaxation_lengths(&tyre, &op).unwrap();
    let mut state = Deflection::default();
    // Parked: no slip velocity, the deflection stays.
    state = state.advance(&lengths, 1.0, 0.0, 0.0, 0.0);
    assert_eq!(state, Deflection::default());
    // Pushed sideways at standstill: the deflection grows, the force saturates, all finite.
    for _ in 0..1000 {
        state = state.advance(&lengths, 0.01, 0.0, 0.05, 0.2);
        let (kappa, alpha_rad) = state.slips(&lengths);
        let (fx, fy) = tyre.combined_forces(&Operating {
            kappa,
            alpha_rad,
            ..op
        });
        assert!(kappa.is_finite() && alpha_rad.is_finite() && fx.is_finite() && fy.is_finite());
    }
    let r = step_response(
        &tyre,
        &op,
        &lengths,
        StepInput::SlipAngle { alpha_rad: 0.05 },
    );
    assert!(
        r.points
            .iter()
            .all(|p| p.relaxed_n.is_finite() && p.t_s.is_finite())
    );
}
