//! The Limits charts (g-g diagram, limits against speed, skidpad) and the lap's (track map
//! coloured by speed, v(s)).

use super::columns::{Rows, label, table};
use super::figure::{Figure, Look, Panel, Series};
use crate::car::keys as k;
use crate::lap::keys as lap_key;
use crate::solve::Results;

pub fn figures(results: &Results, setup: &str) -> Vec<Figure> {
    vec![
        gg(results, setup),
        against_speed(results, setup),
        skidpad(results, setup),
        lap_map(results, setup),
        lap_speed(results, setup),
    ]
}

/// `limits_ggv.svg`: the g-g diagram at every speed of the envelope, slow (dark) to fast
/// (light).
fn gg(results: &Results, setup: &str) -> Figure {
    let series = table(results, k::GGV_TABLE)
        .map(|t| {
            let speeds = Rows::of(t).distinct(k::SPEED_MPS);
            let last = speeds.len().saturating_sub(1).max(1) as f64;
            speeds
                .into_iter()
                .enumerate()
                .map(|(i, v)| Series {
                    name: format!("{} m/s", label(&v)),
                    points: Rows::of(t).with(k::SPEED_MPS, v).points(k::AY_G, k::AX_G),
                    look: Look::Ramp(i as f64 / last),
                })
                .collect()
        })
        .unwrap_or_default();
    let panel = Panel::new("g-g at each speed", "a_y, g", "a_x, g", series)
        .or_say("no envelope: see report --table limits_car");
    let mut panel = panel;
    panel.equal_scales = true;
    Figure::new(
        "limits_ggv.svg",
        "Limits: g-g diagram",
        setup,
        1,
        vec![panel],
    )
}

/// `limits_speed.svg`: the lateral, drive and braking limits against speed.
fn against_speed(results: &Results, setup: &str) -> Figure {
    let series = speed_series(results);
    let panel = Panel::new("limits against speed", "v, m/s", "limit, g", series);
    Figure::new(
        "limits_speed.svg",
        "Limits against speed",
        setup,
        1,
        vec![panel],
    )
}

fn speed_series(results: &Results) -> Vec<Series> {
    let Some(t) = table(results, k::SPEED_TABLE) else {
        return Vec::new();
    };
    [
        ("lateral", k::LATERAL_MAX_G),
        ("drive", k::DRIVE_MAX_G),
        ("braking", k::BRAKE_MAX_G),
    ]
    .into_iter()
    .enumerate()
    .map(|(i, (name, key))| Series::line(name, i, Rows::of(t).points(k::SPEED_MPS, key)))
    .collect()
}

/// `limits_skidpad.svg`: each skidpad lap's speed and lateral acceleration on the lateral
/// limit against speed.
fn skidpad(results: &Results, setup: &str) -> Figure {
    let mut series: Vec<Series> = speed_series(results).into_iter().take(1).collect();
    if let Some(t) = table(results, k::SKIDPAD_TABLE) {
        for (i, lap) in Rows::of(t).distinct(k::LAP).into_iter().enumerate() {
            let rows = Rows::of(t).with(k::LAP, lap.clone());
            let time = rows.points(k::TIME_S, k::TIME_S).first().map(|p| p.0);
            let name = format!(
                "skidpad {}, {}",
                label(&lap),
                time.map_or("no time".into(), |t| format!("{t:.3} s"))
            );
            series.push(Series::dots(
                &name,
                3 + i,
                rows.points(k::SPEED_MPS, k::LATERAL_G),
            ));
        }
    }
    let panel = Panel::new(
        "skidpad laps on the lateral limit",
        "v, m/s",
        "a_y, g",
        series,
    );
    Figure::new(
        "limits_skidpad.svg",
        "Limits: skidpad",
        setup,
        1,
        vec![panel],
    )
}

/// `lap_map.svg`: the lap's track, each point coloured by the speed there (`lap_trace`).
fn lap_map(results: &Results, setup: &str) -> Figure {
    let series = table(results, lap_key::TRACE_TABLE)
        .map(|t| {
            Rows::of(t)
                .distinct(lap_key::LAP)
                .into_iter()
                .map(|lap| {
                    let points = Rows::of(t).with(lap_key::LAP, lap.clone()).numbers([
                        lap_key::X_M,
                        lap_key::Y_M,
                        lap_key::V_MPS,
                    ]);
                    Series {
                        name: label(&lap),
                        points: points.iter().map(|p| (p[0], p[1])).collect(),
                        look: Look::Shaded {
                            values: points.iter().map(|p| p[2]).collect(),
                            label: "v, m/s".into(),
                        },
                    }
                })
                .collect()
        })
        .unwrap_or_default();
    let mut panel =
        Panel::new("track coloured by speed", "x, m", "y, m", series).or_say(&lap_missing(results));
    panel.equal_scales = true;
    Figure::new("lap_map.svg", "Lap: track map", setup, 1, vec![panel])
}

/// `lap_speed.svg`: speed along the lap.
fn lap_speed(results: &Results, setup: &str) -> Figure {
    let series = table(results, lap_key::TRACE_TABLE)
        .map(|t| {
            Rows::of(t)
                .distinct(lap_key::LAP)
                .into_iter()
                .enumerate()
                .map(|(i, lap)| {
                    let points = Rows::of(t)
                        .with(lap_key::LAP, lap.clone())
                        .points(lap_key::S_M, lap_key::V_MPS);
                    Series::line(&label(&lap), i, points)
                })
                .collect()
        })
        .unwrap_or_default();
    let panel = Panel::new("v(s)", "s, m", "v, m/s", series).or_say(&lap_missing(results));
    Figure::new(
        "lap_speed.svg",
        "Lap: speed along the track",
        setup,
        1,
        vec![panel],
    )
}

/// Why there is no lap to draw.
fn lap_missing(results: &Results) -> String {
    match &results.laps.selected {
        Ok(_) => "no lap trace".into(),
        Err(why) => format!("no lap: {why}"),
    }
}
