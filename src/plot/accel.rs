//! The Acceleration screen's charts: v, a and x against t, and the CG study.

use super::columns::{Rows, label, table};
use super::figure::{Figure, Panel, Series};
use crate::accel::keys;
use crate::solve::Results;
use crate::table::{KEY, VALUE};

pub fn figures(results: &Results, setup: &str) -> Vec<Figure> {
    vec![trace(results, setup), cg_study(results, setup)]
}

/// `accel_vat.svg`: the run's speed, acceleration and distance against time
/// (`accel_trace`).
fn trace(results: &Results, setup: &str) -> Figure {
    let marks: Vec<(f64, String)> = table(results, keys::SPLITS_TABLE)
        .map(|t| {
            [(keys::T_75M_S, "75 m"), (keys::T_100M_S, "100 m")]
                .into_iter()
                .filter_map(|(key, name)| {
                    let at = Rows::of(t).with(KEY, key).points(VALUE, VALUE);
                    Some((at.first()?.0, name.to_string()))
                })
                .collect()
        })
        .unwrap_or_default();
    let panels = [
        ("speed", "v, m/s", keys::V_MPS),
        ("acceleration", "a, m/s²", keys::A_MPS2),
        ("distance", "x, m", keys::X_M),
    ]
    .into_iter()
    .map(|(title, y_label, key)| {
        let points = table(results, keys::TRACE_TABLE)
            .map(|t| Rows::of(t).points(keys::T_S, key))
            .unwrap_or_default();
        Panel::new(title, "t, s", y_label, vec![Series::line("", 0, points)]).marked(marks.clone())
    })
    .collect();
    Figure::new(
        "accel_vat.svg",
        "Acceleration run: v, a, x against t",
        setup,
        1,
        panels,
    )
}

/// `accel_cg_study.svg`: the FS event time against CG height, each drive layout a curve.
fn cg_study(results: &Results, setup: &str) -> Figure {
    let series = table(results, keys::CG_STUDY_TABLE)
        .map(|t| {
            let rows = Rows::of(t);
            rows.distinct(keys::LAYOUT)
                .into_iter()
                .enumerate()
                .map(|(i, layout)| {
                    let name = format!("{}, 75 m event", label(&layout));
                    let points = Rows::of(t)
                        .with(keys::LAYOUT, layout)
                        .points(keys::CG_HEIGHT_M, keys::T_75M_EVENT_S);
                    Series::line(&name, i, points)
                })
                .collect()
        })
        .unwrap_or_default();
    let panel = Panel::new("FS event time (75 m)", "CG height, m", "t, s", series);
    Figure::new(
        "accel_cg_study.svg",
        "Acceleration: CG height study",
        setup,
        1,
        vec![panel],
    )
}
