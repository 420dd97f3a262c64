//! The Tyres analysis (portfolio §4.6 with numbers): every model of each axle evaluated at
//! 0.5, 1 and 1.5 × the static wheel load, their curves, peaks and stiffnesses. No clock: what
//! one evaluation costs is a `cargo bench --bench tyres` figure (README, Performance), so the
//! analysis repeats exactly.

use super::axle::{Axle, AxleTyres, CURVE_SPEED_MPS, TyreInputs};
use super::cleat::{CleatRun, cleat_run};
use super::matched::{ALPHA_RANGE_RAD, pure_slip};
use super::mf::MagicFormula;
use super::peak::peak;
use super::relaxation::{RelaxationLengths, relaxation_lengths};
use super::structure::{Structure, structure};
use super::transient::{StepInput, StepResponse, ring_kappa_step, step_response};
use super::{Forces, Operating, Tyre, tables};
use crate::table::Table;

/// The loads the curves are drawn at, as multiples of the static wheel load.
pub const LOAD_FACTORS: [f64; 3] = [0.5, 1.0, 1.5];
/// Slip angles of the friction-circle view, degrees.
pub const CIRCLE_ALPHAS_DEG: [f64; 3] = [2.0, 5.0, 10.0];
/// Sweep ranges of the curves: ±15° slip angle, ±0.3 slip ratio (±0.5 for the circle).
pub const ALPHA_SWEEP_DEG: f64 = 15.0;
pub const KAPPA_SWEEP: f64 = 0.3;
pub const CIRCLE_KAPPA_SWEEP: f64 = 0.5;
const SWEEP_POINTS: usize = 61;
/// The steps of the transient view: 2° of slip angle and 0.03 of slip ratio, inside the linear
/// range of an FS slick so the 63 % distance shows the relaxation length.
pub const TRANSIENT_ALPHA_DEG: f64 = 2.0;
pub const TRANSIENT_KAPPA: f64 = 0.03;
/// The comparison's name for the MF-Swift-style transient tyre (issue 7): the Magic Formula
/// with slip relaxation, the in-plane rigid ring and the enveloping cams.
pub const SWIFT_STYLE: &str = "MF-Swift-style";

/// What the comparison table says about one model at one load.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub model: &'static str,
    pub peak_fx_n: f64,
    pub kappa_at_peak_fx: f64,
    pub peak_fy_n: f64,
    pub alpha_at_peak_fy_rad: f64,
    pub cornering_stiffness_n_per_rad: f64,
    pub slip_stiffness_n: f64,
    /// Largest |Mz| over the slip-angle sweep; `None` for a model without Mz.
    pub peak_mz_nm: Option<f64>,
    /// The relaxation lengths of a transient model; `None` for a steady-state one.
    pub relaxation: Option<RelaxationLengths>,
}

/// The relaxed Magic Formula's step responses at one load (the transient view).
#[derive(Debug, Clone, PartialEq)]
pub struct Transient {
    pub lengths: RelaxationLengths,
    /// Fy after a step in slip angle, Fx after a step in slip ratio.
    pub alpha_step: StepResponse,
    pub kappa_step: StepResponse,
    /// The rigid ring and the enveloping (stages 2 and 3), or why the file's structure makes
    /// no ring.
    pub ring: Result<RingTransient, String>,
}

/// The rigid ring at one load: its parameters, Fx after the slip-ratio step, the cleat run.
#[derive(Debug, Clone, PartialEq)]
pub struct RingTransient {
    pub structure: Structure,
    pub kappa_step: StepResponse,
    /// The cleat run, at the static load only (it costs a few ms), else why not.
    pub cleat: Result<CleatRun, String>,
}

/// One model's curve for a chart: (slip, value) or, for the friction circle, (Fy, Fx) points.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    pub model: &'static str,
    /// The slip angle of a friction-circle curve (0 for the others).
    pub alpha_deg: f64,
    pub points: Vec<(f64, f64)>,
}

/// One evaluated point of a sweep, with every output the model has.
#[derive(Debug, Clone, PartialEq)]
pub struct CurvePoint {
    pub model: &'static str,
    /// `alpha` (κ = 0), `kappa` (α = 0) or `friction_circle` (κ swept at a fixed α).
    pub sweep: &'static str,
    pub kappa: f64,
    pub alpha_deg: f64,
    pub forces: Forces,
}

/// Every model of one axle at one load.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadCase {
    pub axle: Axle,
    pub load_factor: f64,
    pub fz_n: f64,
    pub summaries: Vec<Summary>,
    /// Fy(α), α in degrees.
    pub fy_alpha: Vec<Curve>,
    /// Fx(κ).
    pub fx_kappa: Vec<Curve>,
    /// Mz(α), α in degrees, for the models that have Mz.
    pub mz_alpha: Vec<Curve>,
    /// Fx against Fy while κ sweeps, one curve per model and circle slip angle: (Fy, Fx).
    pub circle: Vec<Curve>,
    /// Every point the curves were drawn from.
    pub points: Vec<CurvePoint>,
    /// The step responses with slip relaxation, or why there are none (no property file, or
    /// one without the carcass stiffnesses).
    pub transient: Result<Transient, String>,
}

impl LoadCase {
    /// The rigid ring at this load, or why there is none (no transient tyre, or a file whose
    /// structure makes no ring).
    pub fn ring(&self) -> Result<&RingTransient, &str> {
        match &self.transient {
            Err(why) => Err(why),
            Ok(t) => t.ring.as_ref().map_err(String::as_str),
        }
    }
}

/// The whole analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct TyreAnalysis {
    pub axles: Vec<AxleTyres>,
    pub cases: Vec<LoadCase>,
    /// `tyre_comparison`, `tyre_curves`, `tyre_derivation`, `tyre_property_files`,
    /// `tyre_transient`, `tyre_cleat`, `tyre_ring`.
    pub tables: Vec<Table>,
}

impl TyreAnalysis {
    pub fn new(inputs: &TyreInputs) -> TyreAnalysis {
        let axles: Vec<AxleTyres> = Axle::BOTH
            .iter()
            .map(|&a| AxleTyres::from_inputs(inputs, a))
            .collect();
        // The rear axle's cases (their cleat run and ring steps are most of the cost) on a
        // second thread.
        let axle_cases = |axle: &AxleTyres| LOAD_FACTORS.map(|f| load_case(axle, f));
        let (front, rear) = std::thread::scope(|scope| {
            let rear = scope.spawn(|| axle_cases(&axles[1]));
            (axle_cases(&axles[0]), rear.join())
        });
        // A panic inside the analysis is a bug; surface it rather than hide it.
        let rear = rear.unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        let cases: Vec<LoadCase> = front.into_iter().chain(rear).collect();
        let mut analysis = TyreAnalysis {
            axles,
            cases,
            tables: Vec::new(),
        };
        analysis.tables = vec![
            tables::comparison(&analysis),
            tables::curves(&analysis),
            tables::derivation(&analysis),
            tables::property_files(&analysis),
            tables::transient(&analysis),
            tables::cleat(&analysis),
            tables::ring(&analysis),
        ];
        analysis
    }

    /// The case of `axle` at `load_factor`.
    pub fn case(&self, axle: Axle, load_factor: f64) -> Option<&LoadCase> {
        self.cases
            .iter()
            .find(|c| c.axle == axle && c.load_factor == load_factor)
    }

    pub fn axle(&self, axle: Axle) -> &AxleTyres {
        self.axles
            .iter()
            .find(|a| a.axle == axle)
            .unwrap_or(&self.axles[0])
    }
}

/// Evenly spaced points from −`half` to `half`.
fn sweep(half: f64, points: usize) -> impl Iterator<Item = f64> {
    (0..points).map(move |i| -half + 2.0 * half * i as f64 / (points - 1) as f64)
}

fn load_case(axle: &AxleTyres, load_factor: f64) -> LoadCase {
    let fz_n = axle.static_load_n * load_factor;
    let at = |kappa: f64, alpha_rad: f64| Operating {
        fz_n,
        kappa,
        alpha_rad,
        gamma_rad: 0.0,
        vx_mps: CURVE_SPEED_MPS,
        pressure_pa: Some(axle.pressure_pa),
    };
    let models = axle.models();
    let mut points = Vec::new();
    for t in &models {
        let mut add = |sweep: &'static str, kappa: f64, alpha_deg: f64| {
            let forces = t.forces(&at(kappa, alpha_deg.to_radians()));
            points.push(CurvePoint {
                model: t.name(),
                sweep,
                kappa,
                alpha_deg,
                forces,
            });
        };
        sweep(ALPHA_SWEEP_DEG, SWEEP_POINTS).for_each(|a| add("alpha", 0.0, a));
        sweep(KAPPA_SWEEP, SWEEP_POINTS).for_each(|k| add("kappa", k, 0.0));
        for alpha in CIRCLE_ALPHAS_DEG {
            sweep(CIRCLE_KAPPA_SWEEP, 51).for_each(|k| add("friction_circle", k, alpha));
        }
    }
    // One curve per model (and circle slip angle) from the points of `sweep`.
    let curves = |sweep: &str, xy: &dyn Fn(&CurvePoint) -> Option<(f64, f64)>| -> Vec<Curve> {
        let mut curves: Vec<Curve> = Vec::new();
        for p in points.iter().filter(|p| p.sweep == sweep) {
            let Some(point) = xy(p) else { continue };
            // A friction-circle curve holds one slip angle; the others one model.
            let alpha_deg = if sweep == "friction_circle" {
                p.alpha_deg
            } else {
                0.0
            };
            match curves.last_mut() {
                Some(c) if c.model == p.model && c.alpha_deg == alpha_deg => c.points.push(point),
                _ => curves.push(Curve {
                    model: p.model,
                    alpha_deg,
                    points: vec![point],
                }),
            }
        }
        curves
    };
    let fy_alpha = curves("alpha", &|p| Some((p.alpha_deg, p.forces.fy_n)));
    let fx_kappa = curves("kappa", &|p| Some((p.kappa, p.forces.fx_n)));
    let mz_alpha = curves("alpha", &|p| p.forces.mz_nm.map(|mz| (p.alpha_deg, mz)));
    let circle = curves("friction_circle", &|p| Some((p.forces.fy_n, p.forces.fx_n)));
    let mut summaries: Vec<Summary> = models.iter().map(|t| summary(t, &at(0.0, 0.0))).collect();
    let rolling = Operating {
        vx_mps: axle.transient_speed_mps,
        ..at(0.0, 0.0)
    };
    let transient = match &axle.mf {
        Some(mf) => transient(mf, &rolling, load_factor == 1.0),
        None => Err("no property file: the relaxation lengths come from one".into()),
    };
    // With a property file the Magic Formula is the first model.
    if let (Ok(t), Some(steady)) = (&transient, summaries.first()) {
        // The transient tyre's steady state is the Magic Formula's.
        let relaxed = Summary {
            model: SWIFT_STYLE,
            relaxation: Some(t.lengths),
            ..steady.clone()
        };
        summaries.push(relaxed);
    }
    LoadCase {
        axle: axle.axle,
        load_factor,
        fz_n,
        summaries,
        fy_alpha,
        fx_kappa,
        mz_alpha,
        circle,
        points,
        transient,
    }
}

/// The relaxation lengths and both step responses at the free-rolling point `at_rest`, the
/// ring's step, and (when `with_cleat`) the cleat run.
fn transient(
    mf: &MagicFormula,
    at_rest: &Operating,
    with_cleat: bool,
) -> Result<Transient, String> {
    let lengths = relaxation_lengths(mf, at_rest)?;
    let alpha_rad = TRANSIENT_ALPHA_DEG.to_radians();
    let ring = structure(mf, at_rest).and_then(|structure| {
        Ok(RingTransient {
            kappa_step: ring_kappa_step(mf, at_rest, &structure, TRANSIENT_KAPPA)?,
            cleat: if with_cleat {
                cleat_run(mf, &structure, at_rest)
            } else {
                Err("the cleat run is at the static load (f)".into())
            },
            structure,
        })
    });
    Ok(Transient {
        lengths,
        ring,
        alpha_step: step_response(mf, at_rest, &lengths, StepInput::SlipAngle { alpha_rad }),
        kappa_step: step_response(
            mf,
            at_rest,
            &lengths,
            StepInput::SlipRatio {
                kappa: TRANSIENT_KAPPA,
            },
        ),
    })
}

/// Peaks and stiffnesses of one model about the free-rolling point `at_rest`.
fn summary(tyre: &Tyre, at_rest: &Operating) -> Summary {
    let at = |alpha_rad: f64| {
        tyre.forces(&Operating {
            kappa: 0.0,
            alpha_rad,
            ..*at_rest
        })
    };
    let pure = pure_slip(tyre, at_rest);
    let peak_mz_nm = at(0.01)
        .mz_nm
        .map(|_| peak(|a| at(a).mz_nm.unwrap_or(0.0).abs(), 0.0, ALPHA_RANGE_RAD).1);
    Summary {
        model: tyre.name(),
        peak_fx_n: pure.peak_fx_n,
        kappa_at_peak_fx: pure.kappa_at_peak_fx,
        peak_fy_n: pure.peak_fy_n,
        alpha_at_peak_fy_rad: pure.alpha_at_peak_fy_rad,
        cornering_stiffness_n_per_rad: pure.cornering_stiffness_n_per_rad,
        slip_stiffness_n: pure.slip_stiffness_n,
        peak_mz_nm,
        relaxation: None,
    }
}
