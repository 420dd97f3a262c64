//! The Ride screen's charts: the cost metrics and J along each damper, |H(f)|, and the
//! ranking matrix as a shaded grid.
//!
//! The sweeps and |H(f)| are no table of the report (they are curves for the eye, not
//! results to quote), so these two charts take them from the ride solution the screen draws;
//! the matrix comes from `ride_cases`.

use super::columns::{Rows, number, table};
use super::figure::{Figure, Grid, Panel, Series};
use crate::ride::Solution;
use crate::ride::keys;
use crate::solve::Results;

/// The cost metrics in the solution's order, with their legend names.
const METRICS: [&str; 4] = [
    "rear patch force",
    "front patch force",
    "heave acceleration",
    "pitch acceleration",
];
const DAMPERS: [&str; 2] = ["Cf", "Cr"];

pub fn figures(results: &Results, setup: &str) -> Vec<Figure> {
    let solution = results.ride.solution.as_ref();
    let why = |e: &String| format!("no ride analysis: {e}");
    let mut figures: Vec<Figure> = (0..2)
        .map(|axle| {
            let panel = match solution {
                Ok(s) => sweep(s, axle),
                Err(e) => Panel::new("", "", "", Vec::new()).or_say(&why(e)),
            };
            let file = format!("ride_rms_{}.svg", DAMPERS[axle].to_lowercase());
            let title = format!("Ride: RMS over RMS min and J against {}", DAMPERS[axle]);
            Figure::new(&file, &title, setup, 1, vec![panel])
        })
        .collect();
    let transfer = match solution {
        Ok(s) => transfer(s),
        Err(e) => Panel::new("", "", "", Vec::new()).or_say(&why(e)),
    };
    figures.push(Figure::new(
        "ride_transfer.svg",
        "Ride: |H(f)|",
        setup,
        1,
        vec![transfer],
    ));
    figures.push(matrix(results, setup));
    figures
}

/// Each metric's RMS over its minimum, and J, along one damper with the other held at the
/// winner's.
fn sweep(s: &Solution, axle: usize) -> Panel {
    let sweep = &s.sweeps[axle];
    let x = &sweep.dampers_ns_per_m;
    let mut series: Vec<Series> = METRICS
        .iter()
        .enumerate()
        .map(|(m, name)| {
            let minimum = s.ranking.minima[m];
            let points = x
                .iter()
                .zip(&sweep.rms)
                .map(|(x, rms)| (*x, rms[m] / minimum));
            Series::line(name, m, points.collect())
        })
        .collect();
    let cost = x.iter().copied().zip(sweep.cost.iter().copied()).collect();
    series.push(Series::line("J cost", 7, cost));
    let (name, held) = (DAMPERS[axle], DAMPERS[1 - axle]);
    let title = format!(
        "{held} held at {:.0} N·s/m (the winner's)",
        sweep.held_ns_per_m
    );
    let marks = vec![
        (s.best.dampers[axle], "best".to_string()),
        (s.baseline.dampers[axle], "setup".to_string()),
    ];
    Panel::new(
        &title,
        &format!("{name}, N·s/m"),
        "RMS / RMS min, J",
        series,
    )
    .marked(marks)
}

/// |H(f)| of each metric over its own peak at the winner's dampers, against f (log scale).
fn transfer(s: &Solution) -> Panel {
    let t = &s.transfer;
    let series = METRICS
        .iter()
        .enumerate()
        .map(|(m, name)| {
            let peak = t
                .magnitude
                .iter()
                .map(|h| h[m])
                .filter(|h| h.is_finite())
                .fold(0.0, f64::max);
            let points = t
                .f_hz
                .iter()
                .zip(&t.magnitude)
                .map(|(f, h)| (f.log10(), h[m] / peak))
                .filter(|(f, h)| f.is_finite() && h.is_finite())
                .collect();
            Series::line(name, m, points)
        })
        .collect();
    let mut panel = Panel::new(
        "at the best dampers, road under the front wheel",
        "f, Hz (log scale)",
        "|H(f)| / peak",
        series,
    );
    panel.x_log10 = true;
    let modes = s
        .best_modes
        .iter()
        .map(|m| (m.f_hz.log10(), format!("{:.2} Hz", m.f_hz)));
    panel.marked(modes.collect())
}

/// `ride_cases.svg`: the ranking matrix, a cell per case (`ride_cases`), shaded by J.
fn matrix(results: &Results, setup: &str) -> Figure {
    let mut panel = Panel::new(
        "J of each case; rank under it",
        "Cr, N·s/m",
        "Cf, N·s/m",
        Vec::new(),
    );
    if let Some(t) = table(results, keys::CASES_TABLE) {
        let sorted = |key: &str| {
            let mut values: Vec<f64> = Rows::of(t)
                .distinct(key)
                .iter()
                .filter_map(number)
                .collect();
            values.sort_by(f64::total_cmp);
            values
        };
        let (cf, cr) = (sorted(keys::CF_NS_PER_M), sorted(keys::CR_NS_PER_M));
        let at = |values: &[f64], v: f64| values.iter().position(|x| *x == v);
        let cells = Rows::of(t)
            .numbers([
                keys::CR_NS_PER_M,
                keys::CF_NS_PER_M,
                keys::COST,
                keys::RANK,
                keys::CASE,
            ])
            .into_iter()
            .filter_map(|[r, f, cost, rank, case]| {
                let label = format!("#{rank:.0} (case {case:.0})");
                Some((at(&cr, r)?, at(&cf, f)?, cost, label))
            })
            .collect();
        let heading = |values: &[f64]| values.iter().map(|v| format!("{v:.0}")).collect();
        panel.grid = Some(Grid {
            columns: heading(&cr),
            rows: heading(&cf),
            cells,
            legend: "J: light low (better), dark high".into(),
        });
    }
    Figure::new(
        "ride_cases.svg",
        "Ride: ranking matrix",
        setup,
        1,
        vec![panel],
    )
}
