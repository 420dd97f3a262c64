//! The Tyres screen's charts: each model's curves at the three loads, the step responses
//! and the cleat run, one file per chart and axle.

use super::columns::{Rows, label, table};
use super::figure::{Figure, Look, Panel, Series};
use crate::solve::Results;
use crate::table::Table;
use crate::tyre::axle::Axle;
use crate::tyre::keys;

/// The axles by the names their rows have (`axle`).
const AXLES: [&str; 2] = [Axle::Front.name(), Axle::Rear.name()];

pub fn figures(results: &Results, setup: &str) -> Vec<Figure> {
    let mut figures = Vec::new();
    for axle in AXLES {
        figures.extend(curves(results, setup, axle));
    }
    for axle in AXLES {
        figures.push(steps(results, setup, axle));
    }
    for axle in AXLES {
        figures.push(cleat(results, setup, axle));
    }
    figures
}

/// One chart of the curves: its file stem and title, the sweep (`tyre_curves` `sweep`) and
/// the x and y columns with their axis labels.
struct CurveChart {
    stem: &'static str,
    title: &'static str,
    sweep: &'static str,
    x: (&'static str, &'static str),
    y: (&'static str, &'static str),
}

const CURVES: [CurveChart; 4] = [
    CurveChart {
        stem: "tyre_fy_alpha",
        title: "Fy(α)",
        sweep: keys::ALPHA_SWEEP,
        x: (keys::ALPHA_DEG, "α, deg"),
        y: (keys::FY_N, "Fy, N"),
    },
    CurveChart {
        stem: "tyre_fx_kappa",
        title: "Fx(κ)",
        sweep: keys::KAPPA_SWEEP,
        x: (keys::KAPPA, "κ"),
        y: (keys::FX_N, "Fx, N"),
    },
    CurveChart {
        stem: "tyre_mz_alpha",
        title: "Mz(α)",
        sweep: keys::ALPHA_SWEEP,
        x: (keys::ALPHA_DEG, "α, deg"),
        y: (keys::MZ_NM, "Mz, N·m"),
    },
    CurveChart {
        stem: "tyre_friction_circle",
        title: "friction circle",
        sweep: keys::FRICTION_CIRCLE_SWEEP,
        x: (keys::FX_N, "Fx, N"),
        y: (keys::FY_N, "Fy, N"),
    },
];

/// `tyre_fy_alpha_front.svg` and the rest (`tyre_curves`): a panel per load, a curve per model
/// (the friction circle: per model and slip angle).
fn curves(results: &Results, setup: &str, axle: &str) -> Vec<Figure> {
    let Some(t) = table(results, keys::CURVES_TABLE) else {
        return Vec::new();
    };
    CURVES
        .iter()
        .map(|chart| {
            let CurveChart {
                stem,
                title,
                sweep,
                x: (x, x_label),
                y: (y, y_label),
            } = *chart;
            let on_axle = || Rows::of(t).with(keys::AXLE, axle).with(keys::SWEEP, sweep);
            let panels = on_axle()
                .distinct(keys::LOAD_FACTOR)
                .into_iter()
                .map(|load| {
                    let at_load = || on_axle().with(keys::LOAD_FACTOR, load.clone());
                    let fz = at_load()
                        .points(keys::FZ_N, keys::FZ_N)
                        .first()
                        .map(|p| p.0);
                    let mut series = Vec::new();
                    for (i, model) in at_load().distinct(keys::MODEL).into_iter().enumerate() {
                        let of_model = || at_load().with(keys::MODEL, model.clone());
                        if sweep == keys::FRICTION_CIRCLE_SWEEP {
                            // One legend line a model: its curves (one a slip angle) share it.
                            for (k, alpha) in
                                of_model().distinct(keys::ALPHA_DEG).into_iter().enumerate()
                            {
                                let name = if k == 0 { label(&model) } else { String::new() };
                                let points = of_model().with(keys::ALPHA_DEG, alpha).points(x, y);
                                series.push(Series::line(&name, i, points));
                            }
                        } else {
                            series.push(Series::line(&label(&model), i, of_model().points(x, y)));
                        }
                    }
                    series.retain(|s| !s.points.is_empty());
                    let mut title = format!(
                        "{} × static, Fz {} N",
                        label(&load),
                        fz.map_or("?".into(), |f| format!("{f:.0}"))
                    );
                    let circle = sweep == keys::FRICTION_CIRCLE_SWEEP;
                    if circle {
                        let alphas: Vec<String> = at_load()
                            .distinct(keys::ALPHA_DEG)
                            .iter()
                            .map(label)
                            .collect();
                        title += &format!(", α {}° inside out", alphas.join(", "));
                    }
                    let mut panel = Panel::new(&title, x_label, y_label, series);
                    panel.equal_scales = circle;
                    panel
                })
                .collect();
            Figure::new(
                &format!("{stem}_{axle}.svg"),
                &format!("{axle} tyre {title}, one wheel"),
                setup,
                3,
                panels,
            )
        })
        .collect()
}

/// `tyre_transient_front.svg`: the force building up after a slip angle step and a slip
/// ratio step, slip relaxation against the rigid ring, at each load (`tyre_transient`).
fn steps(results: &Results, setup: &str, axle: &str) -> Figure {
    let panels = [
        (keys::SLIP_ANGLE_STEP, "Fy, N"),
        (keys::SLIP_RATIO_STEP, "Fx, N"),
    ]
    .into_iter()
    .map(|(step, y_label)| {
        let series = table(results, keys::TRANSIENT_TABLE)
            .map(|t| step_series(t, axle, step))
            .unwrap_or_default();
        let title = format!("{step} stepped");
        Panel::new(&title, "rolled distance s, m", y_label, series)
    })
    .collect();
    Figure::new(
        &format!("tyre_transient_{axle}.svg"),
        &format!("{axle} tyre step responses"),
        setup,
        1,
        panels,
    )
}

fn step_series(t: &Table, axle: &str, step: &str) -> Vec<Series> {
    let of_step = || Rows::of(t).with(keys::AXLE, axle).with(keys::STEP, step);
    let models = of_step().distinct(keys::MODEL);
    let mut series = Vec::new();
    for (i, load) in of_step()
        .distinct(keys::LOAD_FACTOR)
        .into_iter()
        .enumerate()
    {
        for (j, model) in models.iter().enumerate() {
            let rows = of_step()
                .with(keys::LOAD_FACTOR, load.clone())
                .with(keys::MODEL, model.clone());
            let name = format!("{} × static, {}", label(&load), label(model));
            let mut curve = Series::line(&name, i, rows.points(keys::S_M, keys::RELAXED_N));
            if j > 0 {
                curve.look = Look::Pale(i);
            }
            series.push(curve);
        }
    }
    series.retain(|s| !s.points.is_empty());
    series
}

/// `tyre_cleat_front.svg`: the cleat run, point contact against enveloped: the road and the
/// effective road, the axle's Fz and its Fx (`tyre_cleat`).
fn cleat(results: &Results, setup: &str, axle: &str) -> Figure {
    let t = table(results, keys::CLEAT_TABLE);
    let along = |contact: &str, y: &str| {
        t.map(|t| {
            Rows::of(t)
                .with(keys::AXLE, axle)
                .with(keys::CONTACT, contact)
                .points(keys::X_M, y)
        })
        .unwrap_or_default()
    };
    let road = vec![
        Series::line("road", 7, along(keys::POINT_CONTACT, keys::ROAD_Z_M)),
        Series::line(
            "effective road, enveloped",
            1,
            along(keys::ENVELOPED_CONTACT, keys::EFFECTIVE_Z_M),
        ),
    ];
    let force = |key: &str| {
        vec![
            Series::line("point contact", 0, along(keys::POINT_CONTACT, key)),
            Series::line("enveloped", 1, along(keys::ENVELOPED_CONTACT, key)),
        ]
    };
    let panels = vec![
        Panel::new("road under the wheel", "x, m", "z, m", road),
        Panel::new(
            "Fz of the sidewalls on the axle",
            "x, m",
            "Fz, N",
            force(keys::FZ_AXLE_N),
        ),
        Panel::new(
            "Fx of the sidewalls on the axle",
            "x, m",
            "Fx, N",
            force(keys::FX_AXLE_N),
        ),
    ];
    Figure::new(
        &format!("tyre_cleat_{axle}.svg"),
        &format!("{axle} tyre cleat run"),
        setup,
        1,
        panels,
    )
}
