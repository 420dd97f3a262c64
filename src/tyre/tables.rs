//! The Tyres analysis as tables: `tyre_comparison`, `tyre_curves`, `tyre_derivation`,
//! `tyre_property_files` and `tyre_transient` (one CSV each).

use super::analysis::{LoadCase, RELAXED_MF, Summary, TyreAnalysis};
use super::axle::AxleTyres;
use super::transient::{StepInput, StepResponse};
use crate::table::{Cell, Column, Table};

/// What the portfolio's comparison (§4.6) says of each model, in a few words, and the model's
/// capabilities as implemented here.
pub struct Traits {
    pub outputs: &'static str,
    pub transient: &'static str,
    pub combined: &'static str,
    pub camber: &'static str,
    pub pressure: &'static str,
    pub advantages: &'static str,
    pub disadvantages: &'static str,
}

pub fn traits(model: &str) -> Traits {
    match model {
        "Simple MF" => Traits {
            outputs: "Fx Fy",
            transient: "no",
            combined: "isotropic",
            camber: "no",
            pressure: "no",
            advantages: "few inputs; the Magic Formula shape",
            disadvantages: "no moments or camber; one curve for both directions",
        },
        "Fiala" => Traits {
            outputs: "Fx Fy Mz My",
            transient: "no",
            combined: "no (shared μ)",
            camber: "no (Cγ unused)",
            pressure: "no",
            advantages: "10 physical inputs; fast and simple",
            disadvantages: "no combined slip, camber, conicity or ply steer; Cα fixed with load",
        },
        "Brush" => Traits {
            outputs: "Fx Fy Mz",
            transient: "no",
            combined: "yes (elliptic)",
            camber: "no",
            pressure: "no",
            advantages: "physical insight; combined slip; few inputs",
            disadvantages: "rigid carcass, constant μ: rough past the peak",
        },
        RELAXED_MF => Traits {
            outputs: "Fx Fy, lagged",
            transient: "slip relaxation",
            combined: "yes",
            camber: "yes",
            pressure: "yes (MF 6.x)",
            advantages: "responds to slip changes over σκ, σα; finite at standstill; same file",
            disadvantages: "MF-Swift stage 1: no belt ring, enveloping, turn slip, 3-D road",
        },
        _ => Traits {
            outputs: "Fx Fy Mz Mx My",
            transient: "no",
            combined: "yes",
            camber: "yes",
            pressure: "yes (MF 6.x)",
            advantages: "fits measured data closely; combined slip, camber, pressure",
            disadvantages: "many coefficients from tests; steady state; no temperature",
        },
    }
}

fn inputs(axle: &AxleTyres, model: &str) -> usize {
    match (model, &axle.mf) {
        (RELAXED_MF, Some(mf)) => mf.read,
        ("Simple MF", _) => super::simple::SimpleMf::INPUTS,
        ("Fiala", _) => super::fiala::Fiala::INPUTS,
        ("Brush", _) => super::brush::Brush::INPUTS,
        (_, Some(mf)) => mf.read,
        (_, None) => 0,
    }
}

/// One row per model, axle and load.
pub fn comparison(analysis: &TyreAnalysis) -> Table {
    let columns = vec![
        Column::new("axle", "axle", ""),
        Column::new("load_factor", "load × static", "-"),
        Column::new("fz_n", "Fz", "N"),
        Column::new("model", "model", ""),
        Column::new("inputs", "inputs", "-"),
        Column::new("outputs", "outputs", ""),
        Column::new("combined_slip", "combined slip", ""),
        Column::new("camber", "camber", ""),
        Column::new("pressure", "pressure", ""),
        Column::new("transient", "transient", ""),
        Column::new("peak_fx_n", "peak Fx", "N"),
        Column::new("kappa_at_peak_fx", "κ at peak Fx", "-"),
        Column::new("mu_x", "μx = peak Fx/Fz", "-"),
        Column::new("peak_fy_n", "peak |Fy|", "N"),
        Column::new("alpha_at_peak_fy_deg", "α at peak Fy", "deg"),
        Column::new("mu_y", "μy = peak |Fy|/Fz", "-"),
        Column::new(
            "cornering_stiffness_n_per_rad",
            "cornering stiffness",
            "N/rad",
        ),
        Column::new("slip_stiffness_n", "slip stiffness", "N"),
        Column::new("peak_mz_nm", "peak |Mz|", "N·m"),
        Column::new("cost_ns_per_call", "cost per call (measured)", "ns"),
        Column::new("sigma_kappa_m", "relaxation length σκ", "m"),
        Column::new("sigma_alpha_m", "relaxation length σα", "m"),
        Column::new("advantages", "advantages", ""),
        Column::new("disadvantages", "disadvantages", ""),
    ];
    let rows = analysis
        .cases
        .iter()
        .flat_map(|case| {
            let axle = analysis.axle(case.axle);
            case.summaries
                .iter()
                .map(move |s| comparison_row(axle, case, s))
        })
        .collect();
    Table {
        id: "tyre_comparison".into(),
        title: "Tyre models compared".into(),
        columns,
        rows,
    }
}

fn comparison_row(axle: &AxleTyres, case: &LoadCase, s: &Summary) -> Vec<Cell> {
    let t = traits(s.model);
    let fz = case.fz_n;
    vec![
        Cell::from(case.axle.name()),
        Cell::Number(case.load_factor),
        Cell::number(fz, "no load"),
        Cell::from(s.model),
        Cell::Count(inputs(axle, s.model) as u64),
        Cell::from(t.outputs),
        Cell::from(t.combined),
        Cell::from(t.camber),
        Cell::from(t.pressure),
        Cell::from(t.transient),
        Cell::number(s.peak_fx_n, "no peak"),
        Cell::number(s.kappa_at_peak_fx, "no peak"),
        Cell::number(s.peak_fx_n / fz, "no load"),
        Cell::number(s.peak_fy_n, "no peak"),
        Cell::number(s.alpha_at_peak_fy_rad.to_degrees(), "no peak"),
        Cell::number(s.peak_fy_n / fz, "no load"),
        Cell::number(s.cornering_stiffness_n_per_rad, "no slope"),
        Cell::number(s.slip_stiffness_n, "no slope"),
        match s.peak_mz_nm {
            Some(mz) => Cell::number(mz, "no peak"),
            None => Cell::Missing {
                missing: "model has no Mz".into(),
            },
        },
        if s.cost_ns.is_finite() {
            Cell::Count(s.cost_ns.round() as u64)
        } else {
            Cell::Missing {
                missing: "not measured".into(),
            }
        },
        relaxation(s, |r| r.sigma_kappa_m),
        relaxation(s, |r| r.sigma_alpha_m),
        Cell::from(t.advantages),
        Cell::from(t.disadvantages),
    ]
}

fn relaxation(s: &Summary, length: fn(&super::relaxation::RelaxationLengths) -> f64) -> Cell {
    match &s.relaxation {
        Some(r) => Cell::number(length(r), "not finite"),
        None => Cell::Missing {
            missing: "steady-state model".into(),
        },
    }
}

/// The relaxed Magic Formula's step responses: every sample of Fy after the slip-angle step
/// and Fx after the slip-ratio step, for each axle and load that has them.
pub fn transient(analysis: &TyreAnalysis) -> Table {
    let columns = vec![
        Column::new("axle", "axle", ""),
        Column::new("load_factor", "load × static", "-"),
        Column::new("fz_n", "Fz", "N"),
        Column::new("step", "step in", ""),
        Column::new("step_value", "step (α in deg, κ)", "-"),
        Column::new("sigma_m", "relaxation length", "m"),
        Column::new("distance_63_m", "distance to 63 %", "m"),
        Column::new("s_m", "rolled distance", "m"),
        Column::new("t_s", "time", "s"),
        Column::new("steady_n", "steady force", "N"),
        Column::new("relaxed_n", "relaxed force", "N"),
    ];
    let rows = analysis
        .cases
        .iter()
        .filter_map(|case| Some((case, case.transient.as_ref().ok()?)))
        .flat_map(|(case, t)| {
            [&t.alpha_step, &t.kappa_step]
                .into_iter()
                .flat_map(move |r| transient_rows(case, r))
        })
        .collect();
    Table {
        id: "tyre_transient".into(),
        title: "Step responses with slip relaxation".into(),
        columns,
        rows,
    }
}

fn transient_rows<'a>(
    case: &'a LoadCase,
    r: &'a StepResponse,
) -> impl Iterator<Item = Vec<Cell>> + 'a {
    let (step, value) = match r.input {
        StepInput::SlipAngle { alpha_rad } => ("slip angle", alpha_rad.to_degrees()),
        StepInput::SlipRatio { kappa } => ("slip ratio", kappa),
    };
    r.points.iter().map(move |p| {
        vec![
            Cell::from(case.axle.name()),
            Cell::Number(case.load_factor),
            Cell::Number(case.fz_n),
            Cell::from(step),
            Cell::Number(value),
            Cell::number(r.sigma_m, "not finite"),
            Cell::optional(r.distance_63_m, "not reached"),
            Cell::Number(p.s_m),
            Cell::number(p.t_s, "not finite"),
            Cell::number(p.steady_n, "not finite"),
            Cell::number(p.relaxed_n, "not finite"),
        ]
    })
}

/// Every curve point (the α and κ sweeps and the friction-circle sweeps) with every output:
/// the columns `tyre eval` writes, α in degrees as the charts draw it.
pub fn curves(analysis: &TyreAnalysis) -> Table {
    let columns = vec![
        Column::new("axle", "axle", ""),
        Column::new("load_factor", "load × static", "-"),
        Column::new("fz_n", "Fz", "N"),
        Column::new("model", "model", ""),
        Column::new("sweep", "sweep", ""),
        Column::new("kappa", "κ", "-"),
        Column::new("alpha_deg", "α", "deg"),
        Column::new("fx_n", "Fx", "N"),
        Column::new("fy_n", "Fy", "N"),
        Column::new("mz_nm", "Mz", "N·m"),
        Column::new("mx_nm", "Mx", "N·m"),
        Column::new("my_nm", "My", "N·m"),
    ];
    let moment = |m: Option<f64>, name: &str| match m {
        Some(v) => Cell::number(v, "not finite"),
        None => Cell::Missing {
            missing: format!("model has no {name}"),
        },
    };
    let rows = analysis
        .cases
        .iter()
        .flat_map(|case| {
            case.points.iter().map(move |p| {
                vec![
                    Cell::from(case.axle.name()),
                    Cell::Number(case.load_factor),
                    Cell::Number(case.fz_n),
                    Cell::from(p.model),
                    Cell::from(p.sweep),
                    Cell::Number(p.kappa),
                    Cell::Number(p.alpha_deg),
                    Cell::number(p.forces.fx_n, "not finite"),
                    Cell::number(p.forces.fy_n, "not finite"),
                    moment(p.forces.mz_nm, "Mz"),
                    moment(p.forces.mx_nm, "Mx"),
                    moment(p.forces.my_nm, "My"),
                ]
            })
        })
        .collect();
    Table {
        id: "tyre_curves".into(),
        title: "Tyre curves".into(),
        columns,
        rows,
    }
}

/// How Fiala and Brush were matched to each axle's reference tyre.
pub fn derivation(analysis: &TyreAnalysis) -> Table {
    let columns = vec![
        Column::new("axle", "axle", ""),
        Column::new("model", "model", ""),
        Column::new("parameter", "parameter", ""),
        Column::new("value", "value", ""),
        Column::new("unit", "unit", ""),
        Column::new("from", "derived from", ""),
    ];
    let rows = analysis
        .axles
        .iter()
        .flat_map(|axle| {
            axle.matched.steps.iter().map(move |s| {
                vec![
                    Cell::from(axle.axle.name()),
                    Cell::from(s.model),
                    Cell::from(s.parameter),
                    Cell::number(s.value, "could not be derived"),
                    Cell::from(s.unit),
                    Cell::Text(s.from.clone()),
                ]
            })
        })
        .collect();
    Table {
        id: "tyre_derivation".into(),
        title: "Fiala and Brush matched to the reference tyre".into(),
        columns,
        rows,
    }
}

/// Each axle's property file: format, coefficients read and those that took the default.
pub fn property_files(analysis: &TyreAnalysis) -> Table {
    let columns = vec![
        Column::new("axle", "axle", ""),
        Column::new("format", "format", ""),
        Column::new("coefficients_read", "read", "-"),
        Column::new("defaulted", "defaulted (standard's value)", ""),
    ];
    let rows = analysis
        .axles
        .iter()
        .map(|axle| match &axle.mf {
            Some(mf) => vec![
                Cell::from(axle.axle.name()),
                Cell::from(mf.format.label()),
                Cell::Count(mf.read as u64),
                Cell::Text(if mf.defaulted.is_empty() {
                    "none".into()
                } else {
                    mf.defaulted.join(" ")
                }),
            ],
            None => vec![
                Cell::from(axle.axle.name()),
                Cell::Missing {
                    missing: "no property file".into(),
                },
                Cell::Missing {
                    missing: "no property file".into(),
                },
                Cell::Missing {
                    missing: "no property file".into(),
                },
            ],
        })
        .collect();
    Table {
        id: "tyre_property_files".into(),
        title: "Tyre property files".into(),
        columns,
        rows,
    }
}
