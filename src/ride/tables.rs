//! The ride tables: one model for screen, report and CSV (`ride_metrics`, `ride_optima`,
//! `ride_ranking`, `ride_cases`, `ride_travel`, `ride_modes`, `ride_winner`, `ride_dampers`,
//! `ride_cost`).

use super::inputs::RideInputs;
use super::keys as k;
use super::model::OUTPUTS;
use super::ranking::Source;
use super::{COST_BASIS, Metrics, OUTPUT_KEYS, OUTPUT_NAMES, OUTPUT_UNITS, Solution, weighted_rms};
use crate::table::{Cell, Column, Table, UNIT};

const WHY: &str = "not finite for this setup";
const AXLES: [&str; 2] = ["front", "rear"];

fn num(v: f64) -> Cell {
    Cell::number(v, WHY)
}

/// The short name of where a ranking damper comes from.
pub fn source_name(source: Source) -> String {
    match source {
        Source::Optimum(m) => OUTPUT_NAMES[m].to_string(),
        Source::Between(a, b) => format!("between {} and {}", OUTPUT_NAMES[a], OUTPUT_NAMES[b]),
    }
}

/// Every ride table; with no solution each holds one row of missing cells giving the reason.
pub fn tables(solution: &Result<Solution, String>, inputs: &RideInputs) -> Vec<Table> {
    let specs = specs();
    let s = match solution {
        Ok(s) => s,
        Err(e) => {
            return specs
                .iter()
                .map(|(id, title, columns)| {
                    let missing = Cell::Missing { missing: e.clone() };
                    Table::of(id, title, columns, vec![vec![missing; columns.len()]])
                })
                .collect();
        }
    };
    let rows = [
        metrics_rows(s),
        optima_rows(s, inputs),
        Vec::new(),
        cases_rows(s),
        travel_rows(s),
        modes_rows(s),
        winner_rows(s),
        dampers_rows(s, inputs),
        cost_rows(s),
    ];
    let mut out: Vec<Table> = specs
        .iter()
        .zip(rows)
        .map(|((id, title, columns), rows)| Table::of(id, title, columns, rows))
        .collect();
    out[2] = matrix(s);
    out
}

type Spec = (
    &'static str,
    &'static str,
    Vec<(&'static str, &'static str, &'static str)>,
);

fn specs() -> Vec<Spec> {
    vec![
        (
            k::METRICS_TABLE,
            "Ride RMS values: setup, theoretical 0.4·Cc and best dampers",
            vec![
                (k::METRIC_KEY, "key", ""),
                (k::METRIC, "metric", ""),
                (UNIT, "unit", ""),
                (k::RMS_SETUP, "setup dampers", ""),
                (k::RMS_THEORY, "0.4·Cc dampers", ""),
                (k::RMS_BEST, "best case", ""),
                (k::RMS_MIN, "per-metric minimum", ""),
            ],
        ),
        (
            k::OPTIMA_TABLE,
            "Per-metric damper optima (portfolio §2.3, Table 3)",
            vec![
                (k::METRIC, "metric", ""),
                (k::ITERATIONS, "iterations", "-"),
                (k::EVALUATIONS, "evaluations", "-"),
                (k::RMS_MIN, "min RMS", ""),
                (UNIT, "unit", ""),
                (k::CF_NS_PER_M, "Cf", "N·s/m"),
                (k::CR_NS_PER_M, "Cr", "N·s/m"),
                (k::ZETA_FRONT, "ζ front (c/Cc)", "-"),
                (k::ZETA_REAR, "ζ rear (c/Cc)", "-"),
                (k::ON_EDGE, "on the box edge", ""),
            ],
        ),
        (
            k::RANKING_TABLE,
            "Cost (cosh) function J by Cf (rows) and Cr (columns), portfolio §2.4",
            vec![
                (k::CF_NS_PER_M, "Cf", "N·s/m"),
                (k::CF_FROM, "Cf from", ""),
                (k::MARKS, "best three / worst three", ""),
            ],
        ),
        (
            k::CASES_TABLE,
            "Cost (cosh) function ranking, lowest first (portfolio §2.4, Table 9)",
            vec![
                (k::RANK, "rank", "-"),
                (k::CASE, "case", "-"),
                (k::CF_NS_PER_M, "Cf", "N·s/m"),
                (k::CR_NS_PER_M, "Cr", "N·s/m"),
                (k::COST, "cost J", "-"),
                (k::MARK, "mark", ""),
                (k::CF_FROM, "Cf from", ""),
                (k::CR_FROM, "Cr from", ""),
                (k::REAR_PATCH_N, "rear patch RMS", "N"),
                (k::FRONT_PATCH_N, "front patch RMS", "N"),
                (k::HEAVE_MPS2, "heave acc. RMS", "m/s²"),
                (k::PITCH_RADPS2, "pitch acc. RMS", "rad/s²"),
                (k::FRONT_TRAVEL_M, "front travel RMS", "m"),
                (k::REAR_TRAVEL_M, "rear travel RMS", "m"),
            ],
        ),
        (
            k::TRAVEL_TABLE,
            "Suspension travel of the best case (portfolio §2.5)",
            vec![
                (k::AXLE, "axle", ""),
                (k::RMS_M, "RMS", "m"),
                (k::THREE_SIGMA_M, "3σ", "m"),
                (k::LARGEST_M, "largest", "m"),
                (k::CLEARANCE_M, "clearance", "m"),
                (k::MARGIN_M, "clearance − largest", "m"),
                (k::PASS, "pass", ""),
                (k::RUN, "run", ""),
            ],
        ),
        (
            k::MODES_TABLE,
            "Modes of the half car: setup and best dampers",
            vec![
                (k::MODE, "mode", ""),
                (k::AXLE, "axle", ""),
                (k::UNDAMPED_F_HZ, "undamped f", "Hz"),
                (k::F_HZ, "f, setup", "Hz"),
                (k::ZETA, "modal ζ, setup", "-"),
                (k::NOMINAL_ZETA, "nominal ζ, setup (c/Cc)", "-"),
                (k::F_BEST_HZ, "f, best", "Hz"),
                (k::ZETA_BEST, "modal ζ, best", "-"),
            ],
        ),
        (
            k::WINNER_TABLE,
            "Best case: cost (cosh) function terms, whose sum is its J in ride_cases (portfolio §2.6, Table 11)",
            vec![
                (k::METRIC, "metric", ""),
                (k::RMS, "RMS", ""),
                (k::RMS_MIN, "RMS min", ""),
                (k::NORMALISED, "RMS/RMS min", "-"),
                (k::WEIGHT, "weight", "-"),
                (k::WEIGHTED, "weight·RMS/RMS min", "-"),
                (UNIT, "unit", ""),
            ],
        ),
        (
            k::DAMPERS_TABLE,
            "Theoretical 0.4·Cc dampers beside the best case (portfolio §2.6)",
            vec![
                (k::AXLE, "axle", ""),
                (k::CRITICAL_NS_PER_M, "Cc", "N·s/m"),
                (k::SETUP_NS_PER_M, "setup", "N·s/m"),
                (k::THEORY_NS_PER_M, "0.4·Cc", "N·s/m"),
                (k::BEST_NS_PER_M, "best case", "N·s/m"),
                (k::DIFFERENCE_NS_PER_M, "best − 0.4·Cc", "N·s/m"),
                (k::ZETA_BEST, "ζ best (c/Cc)", "-"),
            ],
        ),
        (
            k::COST_TABLE,
            COST_BASIS,
            vec![
                (k::DAMPERS, "dampers", ""),
                (k::CF_NS_PER_M, "Cf", "N·s/m"),
                (k::CR_NS_PER_M, "Cr", "N·s/m"),
                (k::COST, "cost J", "-"),
                (k::WEIGHTED_RMS, "weighted RMS", "-"),
                (k::ON_EDGE, "on the box edge", ""),
            ],
        ),
    ]
}

/// J and the weighted RMS at the setup's dampers, the best ranked case and J's own minimum.
fn cost_rows(s: &Solution) -> Vec<Vec<Cell>> {
    let w = s.ranking.weights;
    let row = |name: &str, m: &Metrics, edge: &str| {
        vec![
            Cell::from(name),
            num(m.dampers[0]),
            num(m.dampers[1]),
            num(m.cost),
            num(m.weighted_rms),
            Cell::from(edge),
        ]
    };
    let best = Metrics {
        dampers: s.best.dampers,
        rms: s.best.rms,
        cost: s.best.cost,
        weighted_rms: weighted_rms(&s.best.rms, w),
    };
    let edge = if s.j_optimum.on_edge { "yes" } else { "no" };
    vec![
        row("setup", &s.baseline, ""),
        row("best ranked case", &best, ""),
        row("J optimum", &s.j_optimum.metrics, edge),
    ]
}

fn metrics_rows(s: &Solution) -> Vec<Vec<Cell>> {
    let mut rows: Vec<Vec<Cell>> = (0..OUTPUTS)
        .map(|i| {
            vec![
                Cell::from(OUTPUT_KEYS[i]),
                Cell::from(OUTPUT_NAMES[i]),
                Cell::from(OUTPUT_UNITS[i]),
                num(s.baseline.rms[i]),
                num(s.theory.metrics.rms[i]),
                num(s.best.rms[i]),
                if i < 4 {
                    num(s.ranking.minima[i])
                } else {
                    Cell::Missing {
                        missing: "not optimised".into(),
                    }
                },
            ]
        })
        .collect();
    rows.push(vec![
        Cell::from("cost"),
        Cell::from("cost (cosh) function J"),
        Cell::from("-"),
        num(s.baseline.cost),
        num(s.theory.metrics.cost),
        num(s.best.cost),
        num(s.ranking.weights.iter().sum()),
    ]);
    rows
}

fn optima_rows(s: &Solution, inputs: &RideInputs) -> Vec<Vec<Cell>> {
    let cc = inputs.critical();
    s.optima
        .iter()
        .map(|o| {
            let edge: Vec<String> = o
                .bounds
                .iter()
                .zip(AXLES)
                .filter_map(|(b, axle)| {
                    b.map(|b| {
                        format!(
                            "{axle} at ζ {}",
                            if b == super::optimise::Bound::Min {
                                "min"
                            } else {
                                "max"
                            }
                        )
                    })
                })
                .collect();
            vec![
                Cell::from(OUTPUT_NAMES[o.metric]),
                Cell::Count(o.iterations as u64),
                Cell::Count(o.evaluations as u64),
                num(o.rms),
                Cell::from(OUTPUT_UNITS[o.metric]),
                num(o.dampers[0]),
                num(o.dampers[1]),
                num(o.dampers[0] / cc[0]),
                num(o.dampers[1] / cc[1]),
                Cell::Text(if edge.is_empty() {
                    "no".into()
                } else {
                    format!("yes: {}", edge.join(", "))
                }),
            ]
        })
        .collect()
}

fn matrix(s: &Solution) -> Table {
    let r = &s.ranking;
    let mut columns = vec![
        Column::new(k::CF_NS_PER_M, "Cf", "N·s/m"),
        Column::new(k::CF_FROM, "Cf from", ""),
    ];
    for (cr, source) in &r.cr_values {
        columns.push(Column::new(
            &format!("cost_cr_{cr:.0}_ns_per_m"),
            &format!("Cr {cr:.0} ({})", source_name(*source)),
            "-",
        ));
    }
    columns.push(Column::new(k::MARKS, "best three / worst three", ""));
    let rows = r
        .cf_values
        .iter()
        .map(|(cf, source)| {
            let mut row = vec![num(*cf), Cell::Text(source_name(*source))];
            let mut marks = Vec::new();
            for (cr, _) in &r.cr_values {
                match r.at(*cf, *cr) {
                    Some(c) => {
                        row.push(num(c.cost));
                        let mark = r.mark(c);
                        if !mark.is_empty() {
                            marks.push(format!(
                                "{mark} #{} (case {}) at Cr {cr:.0}",
                                c.rank, c.number
                            ));
                        }
                    }
                    None => row.push(Cell::Missing {
                        missing: "not a case".into(),
                    }),
                }
            }
            row.push(Cell::Text(marks.join("; ")));
            row
        })
        .collect();
    Table {
        id: "ride_ranking".into(),
        title: "Cost (cosh) function J by Cf (rows) and Cr (columns), portfolio §2.4".into(),
        columns,
        rows,
    }
}

fn cases_rows(s: &Solution) -> Vec<Vec<Cell>> {
    s.ranking
        .sorted()
        .into_iter()
        .map(|c| {
            let mut row = vec![
                Cell::Count(c.rank as u64),
                Cell::Count(c.number as u64),
                num(c.dampers[0]),
                num(c.dampers[1]),
                num(c.cost),
                Cell::from(s.ranking.mark(c)),
                Cell::Text(source_name(c.sources[0])),
                Cell::Text(source_name(c.sources[1])),
            ];
            row.extend(c.rms.iter().map(|v| num(*v)));
            row
        })
        .collect()
}

fn travel_rows(s: &Solution) -> Vec<Vec<Cell>> {
    [("front", &s.travel.front), ("rear", &s.travel.rear)]
        .into_iter()
        .map(|(axle, a)| {
            vec![
                Cell::from(axle),
                num(a.rms_m),
                num(a.three_sigma_m),
                num(a.largest_m),
                num(a.clearance_m),
                num(a.clearance_m - a.largest_m),
                Cell::from(if a.pass { "pass" } else { "FAIL" }),
                Cell::Text(s.travel.run.clone()),
            ]
        })
        .collect()
}

fn modes_rows(s: &Solution) -> Vec<Vec<Cell>> {
    s.modes
        .iter()
        .map(|m| {
            let best = s.best_modes.iter().find(|b| b.name == m.name);
            vec![
                Cell::from(m.name),
                Cell::from(AXLES[m.axle]),
                num(m.undamped_f_hz),
                num(m.f_hz),
                num(m.zeta),
                num(m.nominal_zeta),
                best.map_or(
                    Cell::Missing {
                        missing: "no match".into(),
                    },
                    |b| num(b.f_hz),
                ),
                best.map_or(
                    Cell::Missing {
                        missing: "no match".into(),
                    },
                    |b| num(b.zeta),
                ),
            ]
        })
        .collect()
}

fn winner_rows(s: &Solution) -> Vec<Vec<Cell>> {
    let r = &s.ranking;
    (0..4)
        .map(|i| {
            let normalised = s.best.rms[i] / r.minima[i];
            vec![
                Cell::from(OUTPUT_NAMES[i]),
                num(s.best.rms[i]),
                num(r.minima[i]),
                num(normalised),
                num(r.weights[i]),
                num(r.weights[i] * normalised),
                Cell::from(OUTPUT_UNITS[i]),
            ]
        })
        .collect()
}

fn dampers_rows(s: &Solution, inputs: &RideInputs) -> Vec<Vec<Cell>> {
    let cc = inputs.critical();
    let setup = inputs.dampers();
    (0..2)
        .map(|j| {
            vec![
                Cell::from(AXLES[j]),
                num(cc[j]),
                num(setup[j]),
                num(s.theory.metrics.dampers[j]),
                num(s.best.dampers[j]),
                num(s.theory.difference_ns_per_m[j]),
                num(s.best.dampers[j] / cc[j]),
            ]
        })
        .collect()
}
