//! The headline figures of every analysis: one list, read from `report --json` by dotted
//! paths (`accel.t_75m_event_s`, `handling.tangent_speed.0.formula_mps`), for
//! `report --summary` and anything else that wants the few numbers a setup is judged by.

use serde_json::Value as Json;

/// Which way a figure gets better.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Better {
    Lower,
    Higher,
    /// Neither: a property of the car (a stiffness, a balance) rather than a score.
    Neither,
}

/// One headline figure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Headline {
    /// The path in `report --json`.
    pub path: &'static str,
    pub name: &'static str,
    pub unit: &'static str,
    pub better: Better,
    /// The path of what the figure is of, where that can differ between setups (the lap
    /// time: of the selected track): two setups' figures of different things have no
    /// difference.
    pub of: Option<&'static str>,
}

/// A headline figure (or a screen's own figure compared like one).
pub const fn figure(
    path: &'static str,
    name: &'static str,
    unit: &'static str,
    better: Better,
) -> Headline {
    Headline {
        path,
        name,
        unit,
        better,
        of: None,
    }
}

/// A headline figure of what the report says at `of` ([`Headline::of`]).
const fn figure_of(
    path: &'static str,
    name: &'static str,
    unit: &'static str,
    better: Better,
    of: &'static str,
) -> Headline {
    Headline {
        of: Some(of),
        ..figure(path, name, unit, better)
    }
}

/// Every headline figure, analysis by analysis.
pub const HEADLINES: &[Headline] = &[
    figure(
        "accel.t_75m_event_s",
        "acceleration event, 75 m",
        "s",
        Better::Lower,
    ),
    figure(
        "accel.t_100m_s",
        "100 m from standstill",
        "s",
        Better::Lower,
    ),
    figure("accel.t_0_100kmh_s", "0-100 km/h", "s", Better::Lower),
    figure("accel.v_75m_kmh", "speed at 75 m", "km/h", Better::Higher),
    figure(
        "ride.baseline.cost",
        "ride cost J, setup dampers",
        "-",
        Better::Lower,
    ),
    figure(
        "ride.best.cost",
        "ride cost J, best ranked case",
        "-",
        Better::Lower,
    ),
    figure(
        "ride.j_optimum.cost",
        "ride cost J, J optimum",
        "-",
        Better::Lower,
    ),
    figure(
        "ride.weighted_rms",
        "ride weighted RMS, setup dampers",
        "-",
        Better::Lower,
    ),
    figure(
        "handling.k_s2_per_m2",
        "stability factor K",
        "s²/m²",
        Better::Neither,
    ),
    figure(
        "handling.static_margin",
        "static margin",
        "-",
        Better::Neither,
    ),
    figure(
        "handling.cornering_stiffness_n_per_rad.front",
        "front axle cornering stiffness",
        "N/rad",
        Better::Neither,
    ),
    figure(
        "handling.cornering_stiffness_n_per_rad.rear",
        "rear axle cornering stiffness",
        "N/rad",
        Better::Neither,
    ),
    figure(
        "handling.tangent_speed.0.formula_mps",
        "tangent speed",
        "m/s",
        Better::Neither,
    ),
    figure("limits.skidpad.time_s", "skidpad lap", "s", Better::Lower),
    figure(
        "limits.skidpad.lateral_g",
        "skidpad lateral acceleration",
        "g",
        Better::Higher,
    ),
    figure(
        "limits.ggv.lateral_max_g.0",
        "lateral limit at 5 m/s",
        "g",
        Better::Higher,
    ),
    figure("limits.top_speed_mps", "top speed", "m/s", Better::Higher),
    figure_of(
        "lap.time_s",
        "lap time, selected track",
        "s",
        Better::Lower,
        "lap.track",
    ),
    figure(
        "events.points_total",
        "dynamic events, points",
        "-",
        Better::Higher,
    ),
    figure(
        "events.endurance.energy_kwh",
        "endurance energy used",
        "kWh",
        Better::Lower,
    ),
];

/// The value at a dotted path (object keys and array indices).
pub fn value_at<'j>(json: &'j Json, path: &str) -> Option<&'j Json> {
    path.split('.').try_fold(json, |node, step| match node {
        Json::Array(items) => items.get(step.parse::<usize>().ok()?),
        _ => node.get(step),
    })
}

/// The value at a dotted path, if it is a number.
pub fn number_at(json: &Json, path: &str) -> Option<f64> {
    value_at(json, path).and_then(Json::as_f64)
}

/// Every headline figure of a report, with its value where the report has one.
pub fn headlines(report: &Json) -> Vec<(Headline, Option<f64>)> {
    HEADLINES
        .iter()
        .map(|h| (*h, number_at(report, h.path)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn paths_read_objects_and_arrays() {
        let report = json!({ "a": { "b": [ { "c": 2.5 } ], "t": "text" } });
        assert_eq!(number_at(&report, "a.b.0.c"), Some(2.5));
        assert_eq!(number_at(&report, "a.b.1.c"), None);
        assert_eq!(number_at(&report, "a.t"), None);
        assert_eq!(number_at(&report, "x"), None);
    }
}
