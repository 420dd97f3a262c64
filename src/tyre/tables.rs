//! The Tyres analysis as tables: `tyre_comparison`, `tyre_curves`, `tyre_derivation`,
//! `tyre_property_files`, `tyre_transient`, `tyre_cleat` and `tyre_ring` (one CSV each).

use super::analysis::{LoadCase, SWIFT_STYLE, Summary};
use super::axle::{Axle, AxleSet, AxleTyres};
use super::cleat::{CLEAT_ROAD, CleatRun, RUN_FROM_M};
use super::comparison::SteadyCase;
use super::keys as k;
use super::responses::StepCase;
use super::ring::MAX_SAMPLES;
use super::structure::Source;
use super::transient::{StepInput, StepResponse};
use crate::table::{Cell, Column, KEY, Table, UNIT, VALUE};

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
        Column::new(k::AXLE, "axle", ""),
        Column::new(k::LOAD_FACTOR, "load × static", "-"),
        Column::new(k::FZ_N, "Fz", "N"),
        Column::new(k::MODEL, "model", ""),
        Column::new(k::INPUTS, "inputs", "-"),
        Column::new(k::OUTPUTS, "outputs", ""),
        Column::new(k::COMBINED_SLIP, "combined slip", ""),
        Column::new(k::CAMBER, "camber", ""),
        Column::new(k::PRESSURE, "pressure", ""),
        Column::new(k::TRANSIENT, "transient", ""),
        Column::new(k::PEAK_FX_N, "peak Fx", "N"),
        Column::new(k::KAPPA_AT_PEAK_FX, "κ at peak Fx", "-"),
        Column::new(k::MU_X, "μx = peak Fx/Fz", "-"),
        Column::new(k::PEAK_FY_N, "peak |Fy|", "N"),
        Column::new(k::ALPHA_AT_PEAK_FY_DEG, "α at peak Fy", "deg"),
        Column::new(k::MU_Y, "μy = peak |Fy|/Fz", "-"),
        Column::new(
            k::CORNERING_STIFFNESS_N_PER_RAD,
            "cornering stiffness",
            "N/rad",
        ),
        Column::new(k::SLIP_STIFFNESS_N, "slip stiffness", "N"),
        Column::new(k::PEAK_MZ_NM, "peak |Mz|", "N·m"),
        Column::new(k::COST_NS_PER_CALL, "cost per call (measured)", "ns"),
        Column::new(k::SIGMA_KAPPA_M, "relaxation length σκ", "m"),
        Column::new(k::SIGMA_ALPHA_M, "relaxation length σα", "m"),
        Column::new(k::ADVANTAGES, "advantages", ""),
        Column::new(k::DISADVANTAGES, "disadvantages", ""),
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
        id: k::COMPARISON_TABLE.into(),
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
        Column::new(k::AXLE, "axle", ""),
        Column::new(k::LOAD_FACTOR, "load × static", "-"),
        Column::new(k::FZ_N, "Fz", "N"),
        Column::new(k::STEP, "step in", ""),
        Column::new(k::STEP_VALUE, "step (α in deg, κ)", "-"),
        Column::new(k::SIGMA_M, "relaxation length", "m"),
        Column::new(k::DISTANCE_63_M, "distance to 63 %", "m"),
        Column::new(k::S_M, "rolled distance", "m"),
        Column::new(k::T_S, "time", "s"),
        Column::new(k::STEADY_N, "steady force", "N"),
        Column::new(k::RELAXED_N, "relaxed force", "N"),
        Column::new(k::MODEL, "model", ""),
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
        id: k::TRANSIENT_TABLE.into(),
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
        StepInput::SlipAngle { alpha_rad } => (k::SLIP_ANGLE_STEP, alpha_rad.to_degrees()),
        StepInput::SlipRatio { kappa } => (k::SLIP_RATIO_STEP, kappa),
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
        Column::new(k::AXLE, "axle", ""),
        Column::new(k::FZ_N, "static load", "N"),
        Column::new(k::SPEED_MPS, "speed", "m/s"),
        Column::new(k::CONTACT, "contact", ""),
        Column::new(k::X_M, "road distance", "m"),
        Column::new(k::T_S, "time", "s"),
        Column::new(k::ROAD_Z_M, "road height", "m"),
        Column::new(k::EFFECTIVE_Z_M, "effective height", "m"),
        Column::new(k::EFFECTIVE_SLOPE_RAD, "effective slope", "rad"),
        Column::new(k::EFFECTIVE_CURVATURE_PER_M, "effective curvature", "1/m"),
        Column::new(k::FX_AXLE_N, "Fx on the axle", "N"),
        Column::new(k::FZ_AXLE_N, "Fz on the axle", "N"),
        Column::new(k::WINDUP_NM, "wind-up torque", "N·m"),
        Column::new(k::FX_CONTACT_N, "Fx at the road", "N"),
        Column::new(k::FZ_CONTACT_N, "Fz at the road", "N"),
        Column::new(k::KAPPA_CONTACT, "contact slip κc", "-"),
    ];
    let mut rows = Vec::new();
    for (axle, run) in runs {
        let Ok(run) = run else { continue };
        for (contact, c) in [
            (k::POINT_CONTACT, &run.point),
            (k::ENVELOPED_CONTACT, &run.enveloped),
        ] {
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
        id: k::CLEAT_TABLE.into(),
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
        Column::new(k::AXLE, "axle", ""),
        Column::new(k::LOAD_FACTOR, "load × static", "-"),
        Column::new(k::FZ_N, "Fz", "N"),
        Column::new(KEY, "parameter", ""),
        Column::new(VALUE, "value", ""),
        Column::new(UNIT, "unit", ""),
        Column::new(k::SOURCE, "source", ""),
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
        id: k::RING_TABLE.into(),
        title: "Rigid ring and enveloping: parameters and derived numbers".into(),
        columns,
        rows,
    }
}

/// Every curve point (the α and κ sweeps and the friction-circle sweeps) with every output:
/// the columns `tyre eval` writes, α in degrees as the charts draw it.
pub fn curves(cases: &[SteadyCase]) -> Table {
    let columns = vec![
        Column::new(k::AXLE, "axle", ""),
        Column::new(k::LOAD_FACTOR, "load × static", "-"),
        Column::new(k::FZ_N, "Fz", "N"),
        Column::new(k::MODEL, "model", ""),
        Column::new(k::SWEEP, "sweep", ""),
        Column::new(k::KAPPA, "κ", "-"),
        Column::new(k::ALPHA_DEG, "α", "deg"),
        Column::new(k::FX_N, "Fx", "N"),
        Column::new(k::FY_N, "Fy", "N"),
        Column::new(k::MZ_NM, "Mz", "N·m"),
        Column::new(k::MX_NM, "Mx", "N·m"),
        Column::new(k::MY_NM, "My", "N·m"),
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
        id: k::CURVES_TABLE.into(),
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
        k::WARNINGS_TABLE,
        "Where the Magic Formula answers at its file's limits",
        &[
            (k::AXLE, "axle", ""),
            (k::LOAD_FACTOR, "load × static", "-"),
            (k::FZ_N, "Fz", "N"),
            (k::MF_CLIPPING, "MF clipped", ""),
        ],
        rows,
    )
}

/// How Fiala and Brush were matched to each axle's reference tyre.
pub fn derivation(axles: &[AxleTyres]) -> Table {
    let columns = vec![
        Column::new(k::AXLE, "axle", ""),
        Column::new(k::MODEL, "model", ""),
        Column::new(k::PARAMETER, "parameter", ""),
        Column::new(VALUE, "value", ""),
        Column::new(UNIT, "unit", ""),
        Column::new(k::FROM, "derived from", ""),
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
        id: k::DERIVATION_TABLE.into(),
        title: "Fiala and Brush matched to the reference tyre".into(),
        columns,
        rows,
    }
}

/// Each axle's property file: format, coefficients read and those that took the default.
pub fn property_files(axles: &[AxleTyres]) -> Table {
    let columns = vec![
        Column::new(k::AXLE, "axle", ""),
        Column::new(k::FORMAT, "format", ""),
        Column::new(k::COEFFICIENTS_READ, "read", "-"),
        Column::new(k::DEFAULTED, "defaulted (standard's value)", ""),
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
        id: k::PROPERTY_FILES_TABLE.into(),
        title: "Tyre property files".into(),
        columns,
        rows,
    }
}
