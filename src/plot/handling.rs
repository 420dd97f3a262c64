//! The Handling screen's charts: the step steer, the steady responses against speed and the
//! trim, each for the setup's car and its neutral and opposite cases.

use super::columns::{Rows, label, table};
use super::figure::{Figure, Look, Panel, Series};
use crate::handling::keys as k;
use crate::solve::Results;
use crate::table::{Cell, Table};

pub fn figures(results: &Results, setup: &str) -> Vec<Figure> {
    vec![
        step_steer(results, setup),
        responses(results, setup),
        trim(results, setup),
    ]
}

/// A panel per analysis speed of `table`, each built by `panel`.
fn per_speed(table: Option<&Table>, panel: impl Fn(&Table, Cell) -> Panel) -> Vec<Panel> {
    table
        .map(|t| {
            Rows::of(t)
                .distinct(k::V_MPS)
                .into_iter()
                .map(|v| panel(t, v))
                .collect()
        })
        .unwrap_or_default()
}

/// The series of each case (`setup`, `neutral`, `opposite`) at one speed: (name suffix, y
/// key), each case in its colour, its second curve pale when `pale` (two curves that lie
/// close together; apart ones keep the full colour).
fn cases(t: &Table, v: Option<&Cell>, x: &str, curves: &[(&str, &str)], pale: bool) -> Vec<Series> {
    let mut series = Vec::new();
    for (i, case) in Rows::of(t).distinct(k::CASE).into_iter().enumerate() {
        for (j, (suffix, y)) in curves.iter().enumerate() {
            let mut rows = Rows::of(t).with(k::CASE, case.clone());
            if let Some(v) = v {
                rows = rows.with(k::V_MPS, v.clone());
            }
            let name = format!("{}, {suffix}", label(&case));
            let mut curve = Series::line(&name, i, rows.points(x, y));
            if pale && j > 0 {
                curve.look = Look::Pale(i);
            }
            series.push(curve);
        }
    }
    series
}

/// `handling_step_steer.svg`: yaw rate after the step steer, closed form and on the tyre
/// curves, a panel per analysis speed.
fn step_steer(results: &Results, setup: &str) -> Figure {
    let curves = [
        ("linear", k::R_CLOSED_FORM_RAD_PER_S),
        ("tyre curves", k::R_NONLINEAR_RAD_PER_S),
    ];
    let panels = per_speed(table(results, k::STEP_STEER_TABLE), |t, v| {
        let title = format!("yaw rate at {} m/s", label(&v));
        Panel::new(
            &title,
            "t, s",
            "r, rad/s",
            cases(t, Some(&v), k::T_S, &curves, true),
        )
    });
    Figure::new(
        "handling_step_steer.svg",
        "Handling: step steer",
        setup,
        1,
        panels,
    )
}

/// `handling_responses.svg`: the four steady-state gains against speed.
fn responses(results: &Results, setup: &str) -> Figure {
    let gains = [
        ("yaw rate gain r/δ", "r/δ, 1/s", k::YAW_RATE_GAIN_PER_S),
        (
            "lateral acceleration gain",
            "a_y/δ, m/s² per rad",
            k::LATERAL_ACCEL_GAIN_MPS2_PER_RAD,
        ),
        (
            "curvature gain",
            "(1/R)/δ, 1/m per rad",
            k::CURVATURE_GAIN_PER_M_PER_RAD,
        ),
        (
            "sideslip gain",
            "β/δ, rad/rad",
            k::SIDESLIP_GAIN_RAD_PER_RAD,
        ),
    ];
    let speeds = characteristic_speeds(results);
    let table = table(results, k::RESPONSES_TABLE);
    let panels = gains
        .into_iter()
        .map(|(title, y_label, key)| {
            let series = table
                .map(|t| cases(t, None, k::V_MPS, &[("steady", key)], false))
                .unwrap_or_default();
            Panel::new(title, "V, m/s", y_label, capped(series))
                .marked(speeds.clone())
                .or_say("no steady state at any speed")
        })
        .collect();
    Figure::new(
        "handling_responses.svg",
        "Handling: steady responses against speed",
        setup,
        2,
        panels,
    )
}

/// Each case's characteristic and critical speed, where it has one (`handling_derivatives`).
fn characteristic_speeds(results: &Results) -> Vec<(f64, String)> {
    let Some(t) = table(results, k::DERIVATIVES_TABLE) else {
        return Vec::new();
    };
    let mut marks = Vec::new();
    for case in Rows::of(t).distinct(k::CASE) {
        for (key, name) in [(k::V_CHAR_MPS, "V_char"), (k::V_CRIT_MPS, "V_crit")] {
            let at = Rows::of(t).with(k::CASE, case.clone()).points(key, key);
            if let Some((v, _)) = at.first() {
                marks.push((*v, format!("{} {name}", label(&case))));
            }
        }
    }
    marks.sort_by(|a, b| a.0.total_cmp(&b.0));
    marks
}

/// Gains are cut above twice the neutral car's largest (as on the screen): an oversteering
/// car's gain runs to infinity at its critical speed and would flatten every other curve.
fn capped(mut series: Vec<Series>) -> Vec<Series> {
    let cap = series
        .iter()
        .find(|s| s.name.starts_with("neutral"))
        .and_then(|s| s.points.iter().map(|p| p.1.abs()).reduce(f64::max))
        .map(|g| 2.0 * g);
    if let Some(cap) = cap.filter(|c| *c > 0.0) {
        for s in &mut series {
            s.points.retain(|p| p.1.abs() <= cap);
        }
    }
    series
}

/// `handling_trim.svg`: steer and sideslip angles against lateral acceleration on the tyre
/// curves, a panel per analysis speed.
fn trim(results: &Results, setup: &str) -> Figure {
    let curves = [
        ("steer δ > 0", k::STEER_RAD),
        ("sideslip β < 0", k::SIDESLIP_RAD),
    ];
    let panels = per_speed(table(results, k::TRIM_TABLE), |t, v| {
        let title = format!("trim at {} m/s", label(&v));
        Panel::new(
            &title,
            "a_y, m/s²",
            "angle, rad",
            cases(t, Some(&v), k::AY_MPS2, &curves, false),
        )
        .or_say("no trim: the tyres give no curves")
    });
    Figure::new(
        "handling_trim.svg",
        "Handling: trim on the tyre curves",
        setup,
        1,
        panels,
    )
}
