//! The Tyres analysis as tables: `tyre_comparison`, `tyre_curves`, `tyre_derivation`,
//! `tyre_property_files`, `tyre_transient`, `tyre_cleat` and `tyre_ring` (one CSV each).

use super::analysis::{LoadCase, SWIFT_STYLE, Summary};
use super::axle::{Axle, AxleSet, AxleTyres};
use super::cleat::{CLEAT_ROAD, CleatRun, RUN_FROM_M};
use super::comparison::SteadyCase;
use super::responses::StepCase;
use super::ring::MAX_SAMPLES;
use super::structure::Source;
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
        SWIFT_STYLE => Traits {
            outputs: "Fx Fy lagged; Fx Fz My on the axle",
            transient: "relaxation, in-plane ring, enveloping",
            combined: "yes",
            camber: "yes",
            pressure: "yes (MF 6.x)",
            advantages: "slip lag over σκ, σα, finite at standstill; belt modes to about 100 Hz; envelops short obstacles; the same file",
            disadvantages: "not MF-Swift: no out-of-plane ring (lateral, yaw, camber modes), no turn slip, 2-D road, rim held by a rig; estimates for missing keys",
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
        (SWIFT_STYLE, Some(mf)) => mf.read + mf.structure.count(),
        ("Simple MF", _) => super::simple::SimpleMf::INPUTS,
        ("Fiala", _) => super::fiala::Fiala::INPUTS,
        ("Brush", _) => super::brush::Brush::INPUTS,
        (_, Some(mf)) => mf.read,
        (_, None) => 0,
    }
}

/// Where the cost per call of each model is measured: outside the solve, which has no clock.
pub const COST_MEASURED_BY: &str = "measured by `cargo bench --bench tyres`, see README";

/// One row per model, axle and load.
pub fn comparison(axles: &AxleSet, cases: &[LoadCase]) -> Table {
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
    let rows = cases
        .iter()
        .flat_map(|case| {
            let axle = axles.axle(case.axle);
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
    let [mu_x, mu_y] = case.friction(s);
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
        Cell::number(mu_x, "no load"),
        Cell::number(s.peak_fy_n, "no peak"),
        Cell::number(s.alpha_at_peak_fy_rad.to_degrees(), "no peak"),
        Cell::number(mu_y, "no load"),
        Cell::number(s.cornering_stiffness_n_per_rad, "no slope"),
        Cell::number(s.slip_stiffness_n, "no slope"),
        match s.peak_mz_nm {
            Some(mz) => Cell::number(mz, "no peak"),
            None => Cell::Missing {
                missing: "model has no Mz".into(),
            },
        },
        // A clock inside the solve would make the table differ from run to run.
        Cell::Missing {
            missing: COST_MEASURED_BY.into(),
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

/// The transient tyre's step responses: every sample of Fy after the slip-angle step and Fx
/// after the slip-ratio step with slip relaxation (`model` "slip relaxation"), and of Fx on the
/// axle after the slip-ratio step with the rigid ring ("rigid ring"), for each axle and load
/// that has them.
pub fn transient(cases: &[StepCase]) -> Table {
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
        Column::new("model", "model", ""),
    ];
    let rows = cases
        .iter()
        .filter_map(|case| Some((case, case.steps.as_ref().ok()?)))
        .flat_map(|(case, t)| {
            let ring = t.ring.as_ref().ok().map(|r| (&r.kappa_step, RING));
            [(&t.alpha_step, RELAXATION), (&t.kappa_step, RELAXATION)]
                .into_iter()
                .chain(ring)
                .flat_map(move |(r, model)| transient_rows(case, r, model))
        })
        .collect();
    let thinned = cases.iter().filter_map(|case| {
        let ring = case.ring()?;
        let how = ring.kappa_step.thinning.as_deref()?;
        Some(format!(
            "{} at {}× static: {how}",
            case.axle.name(),
            case.load_factor
        ))
    });
    Table {
        id: "tyre_transient".into(),
        title: noting(
            "Step responses with slip relaxation and the rigid ring",
            "rigid ring",
            thinned,
        ),
        columns,
        rows,
    }
}

/// `title`, followed by how the samples of `what` were thinned from the ring's steps, where
/// they were (a run longer than [`MAX_SAMPLES`] steps).
fn noting(title: &str, what: &str, thinned: impl Iterator<Item = String>) -> String {
    let thinned: Vec<String> = thinned.collect();
    if thinned.is_empty() {
        title.to_string()
    } else {
        format!(
            "{title}; {what} samples thinned to at most {MAX_SAMPLES} a run: {}",
            thinned.join("; ")
        )
    }
}

/// The `model` column's words.
const RELAXATION: &str = "slip relaxation";
const RING: &str = "rigid ring";

fn transient_rows<'a>(
    case: &'a StepCase,
    r: &'a StepResponse,
    model: &'static str,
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
            Cell::from(model),
        ]
    })
}

/// The cleat runs at each axle's static load: every sample of the point-contact and the
/// enveloped run, with the road the ring felt there.
pub fn cleat(runs: &[(Axle, Result<CleatRun, String>)]) -> Table {
    let columns = vec![
        Column::new("axle", "axle", ""),
        Column::new("fz_n", "static load", "N"),
        Column::new("speed_mps", "speed", "m/s"),
        Column::new("contact", "contact", ""),
        Column::new("x_m", "road distance", "m"),
        Column::new("t_s", "time", "s"),
        Column::new("road_z_m", "road height", "m"),
        Column::new("effective_z_m", "effective height", "m"),
        Column::new("effective_slope_rad", "effective slope", "rad"),
        Column::new("effective_curvature_per_m", "effective curvature", "1/m"),
        Column::new("fx_axle_n", "Fx on the axle", "N"),
        Column::new("fz_axle_n", "Fz on the axle", "N"),
        Column::new("windup_nm", "wind-up torque", "N·m"),
        Column::new("fx_contact_n", "Fx at the road", "N"),
        Column::new("fz_contact_n", "Fz at the road", "N"),
        Column::new("kappa_contact", "contact slip κc", "-"),
    ];
    let mut rows = Vec::new();
    for (axle, run) in runs {
        let Ok(run) = run else { continue };
        for (contact, c) in [("point", &run.point), ("enveloped", &run.enveloped)] {
            for p in &c.samples {
                let x = RUN_FROM_M + p.s_m;
                let (z, slope, curvature) = c.road.at(x);
                rows.push(vec![
                    Cell::from(axle.name()),
                    Cell::Number(run.fz_n),
                    Cell::Number(run.speed_mps),
                    Cell::from(contact),
                    Cell::Number(x),
                    Cell::Number(p.t_s),
                    Cell::Number(run.profile.height_at(x)),
                    Cell::Number(z),
                    Cell::Number(slope),
                    Cell::Number(curvature),
                    Cell::number(p.fx_axle_n, "not finite"),
                    Cell::number(p.fz_axle_n, "not finite"),
                    Cell::number(p.windup_nm, "not finite"),
                    Cell::number(p.fx_contact_n, "not finite"),
                    Cell::number(p.fz_contact_n, "not finite"),
                    Cell::number(p.kappa_contact, "not finite"),
                ]);
            }
        }
    }
    let thinned = runs.iter().filter_map(|(axle, run)| {
        let run = run.as_ref().ok()?;
        Some(format!("{}: {}", axle.name(), run.thinning()?))
    });
    Table {
        id: "tyre_cleat".into(),
        title: noting(
            &format!("Cleat run over {CLEAT_ROAD}, point contact and enveloped"),
            "cleat run",
            thinned,
        ),
        columns,
        rows,
    }
}

/// The rigid ring of each axle at each load: every structural parameter with its source, and
/// the numbers derived from them.
pub fn ring(cases: &[StepCase]) -> Table {
    let columns = vec![
        Column::new("axle", "axle", ""),
        Column::new("load_factor", "load × static", "-"),
        Column::new("fz_n", "Fz", "N"),
        Column::new("key", "parameter", ""),
        Column::new("value", "value", ""),
        Column::new("unit", "unit", ""),
        Column::new("source", "source", ""),
    ];
    let mut rows = Vec::new();
    for case in cases {
        let Some(ring) = case.ring() else { continue };
        let s = &ring.structure;
        let row = |key: &str, value: f64, unit: &str, source: String| {
            vec![
                Cell::from(case.axle.name()),
                Cell::Number(case.load_factor),
                Cell::Number(case.fz_n),
                Cell::from(key),
                Cell::number(value, "not finite"),
                Cell::from(unit),
                Cell::Text(source),
            ]
        };
        for p in &s.parameters {
            let source = match p.source {
                Source::File => "file".to_string(),
                Source::Estimated(how) => format!("estimated: {how}"),
            };
            rows.push(row(p.key, p.value, p.unit, source));
        }
        for d in s.derived() {
            rows.push(row(d.name, d.value, d.unit, "derived".into()));
        }
    }
    Table {
        id: "tyre_ring".into(),
        title: "Rigid ring and enveloping: parameters and derived numbers".into(),
        columns,
        rows,
    }
}

/// Every curve point (the α and κ sweeps and the friction-circle sweeps) with every output:
/// the columns `tyre eval` writes, α in degrees as the charts draw it.
pub fn curves(cases: &[SteadyCase]) -> Table {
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
    let rows = cases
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

/// What each axle's Magic Formula clips at each load ([`super::clipping`]): the Tyres
/// screen's warning, for `report` and CSV.
pub fn warnings(axles: &AxleSet, cases: &[LoadCase]) -> Table {
    let rows = cases
        .iter()
        .map(|case| {
            let clipping = match (&axles.axle(case.axle).mf, &case.mf_clipping) {
                (None, _) => Cell::Missing {
                    missing: "no property file".into(),
                },
                (Some(_), None) => Cell::from("none"),
                (Some(_), Some(said)) => Cell::Text(said.clone()),
            };
            vec![
                Cell::from(case.axle.name()),
                Cell::Number(case.load_factor),
                Cell::number(case.fz_n, "no load"),
                clipping,
            ]
        })
        .collect();
    Table::of(
        "tyre_warnings",
        "Where the Magic Formula answers at its file's limits",
        &[
            ("axle", "axle", ""),
            ("load_factor", "load × static", "-"),
            ("fz_n", "Fz", "N"),
            ("mf_clipping", "MF clipped", ""),
        ],
        rows,
    )
}

/// How Fiala and Brush were matched to each axle's reference tyre.
pub fn derivation(axles: &[AxleTyres]) -> Table {
    let columns = vec![
        Column::new("axle", "axle", ""),
        Column::new("model", "model", ""),
        Column::new("parameter", "parameter", ""),
        Column::new("value", "value", ""),
        Column::new("unit", "unit", ""),
        Column::new("from", "derived from", ""),
    ];
    let rows = axles
        .iter()
        .flat_map(|axle| {
            axle.matched().steps.iter().map(move |s| {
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
pub fn property_files(axles: &[AxleTyres]) -> Table {
    let columns = vec![
        Column::new("axle", "axle", ""),
        Column::new("format", "format", ""),
        Column::new("coefficients_read", "read", "-"),
        Column::new("defaulted", "defaulted (standard's value)", ""),
    ];
    let rows = axles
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
