//! The Tyres analysis (portfolio §4.6 with numbers): every model of each axle evaluated at
//! 0.5, 1 and 1.5 × the static wheel load, their curves, peaks and stiffnesses, and the
//! MF-Swift-style tyre's transient views. The solve computes it in stages, each cached on what
//! it reads (the axle tyres, [`super::comparison`], [`super::responses`],
//! [`super::cleat_runs`]); this module puts them together. No clock: what one evaluation costs
//! is a `cargo bench --bench tyres` figure (README, Performance), so the analysis repeats
//! exactly.

use std::sync::Arc;

use super::axle::{Axle, AxleSet, AxleTyres};
use super::cleat::CleatRun;
use super::cleat_runs::CleatRuns;
use super::clipping::mf_clipping;
use super::comparison::{SteadyCase, SteadyTyres};
use super::relaxation::RelaxationLengths;
use super::responses::{StepCase, StepResponses, Steps};
use super::structure::Structure;
use super::transient::StepResponse;
use super::{Forces, tables};
use crate::table::Table;

/// The loads the curves are drawn at, as multiples of the static wheel load.
pub const LOAD_FACTORS: [f64; 3] = [0.5, 1.0, 1.5];
/// Slip angles of the friction-circle view, degrees.
pub const CIRCLE_ALPHAS_DEG: [f64; 3] = [2.0, 5.0, 10.0];
/// Sweep ranges of the curves: ±15° slip angle, ±0.3 slip ratio (±0.5 for the circle).
pub const ALPHA_SWEEP_DEG: f64 = 15.0;
pub const KAPPA_SWEEP: f64 = 0.3;
pub const CIRCLE_KAPPA_SWEEP: f64 = 0.5;
/// The steps of the transient view: 2° of slip angle and 0.03 of slip ratio, inside the linear
/// range of an FS slick so the 63 % distance shows the relaxation length.
pub const TRANSIENT_ALPHA_DEG: f64 = 2.0;
pub const TRANSIENT_KAPPA: f64 = 0.03;
/// The comparison's name for the MF-Swift-style transient tyre (issue 7): the Magic Formula
/// with slip relaxation, the in-plane rigid ring and the enveloping cams.
pub const SWIFT_STYLE: &str = "MF-Swift-style";

/// Why a ring has no cleat run yet: the solve's second wave has not finished it.
pub const CLEAT_SOLVING: &str = "the cleat run is still being solved";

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
    /// What the Magic Formula clips at this load ([`super::clipping`]), `None` when nothing.
    pub mf_clipping: Option<String>,
}

impl LoadCase {
    /// μx and μy of one model at this load: its peak |Fx| and |Fy| over Fz.
    pub fn friction(&self, s: &Summary) -> [f64; 2] {
        [s.peak_fx_n / self.fz_n, s.peak_fy_n / self.fz_n]
    }

    /// The rigid ring at this load, or why there is none (no transient tyre, or a file whose
    /// structure makes no ring).
    pub fn ring(&self) -> Result<&RingTransient, &str> {
        match &self.transient {
            Err(why) => Err(why),
            Ok(t) => t.ring.as_ref().map_err(String::as_str),
        }
    }
}

/// The whole analysis, put together from the solve's stages: the axle tyres, the steady
/// comparison, the step responses and the cleat runs.
#[derive(Debug, Clone, PartialEq)]
pub struct TyreAnalysis {
    pub axles: Arc<AxleSet>,
    pub cases: Vec<LoadCase>,
    /// The speed of the transient views and the cleat run: the setup's ride speed, m/s.
    pub transient_speed_mps: f64,
    /// `tyre_comparison`, `tyre_warnings`, `tyre_curves`, `tyre_derivation`,
    /// `tyre_property_files`, `tyre_transient`, `tyre_cleat`, `tyre_ring`; shared with the
    /// stages that built them.
    pub tables: Vec<Arc<Table>>,
}

impl TyreAnalysis {
    /// The analysis of `axles` from its stages' outputs, at the transient speed `speed_mps`.
    /// Without the cleat runs (`None`: still being solved) the rings' runs say so and the
    /// `tyre_cleat` table is left out.
    pub fn assemble(
        axles: Arc<AxleSet>,
        steady: &SteadyTyres,
        steps: &StepResponses,
        cleats: Option<&CleatRuns>,
        speed_mps: f64,
    ) -> TyreAnalysis {
        let cases: Vec<LoadCase> = steady
            .cases
            .iter()
            .zip(&steps.cases)
            .map(|(s, t)| load_case(axles.axle(s.axle), s, t, cleats))
            .collect();
        let comparison = Arc::new(tables::comparison(&axles, &cases));
        let warnings = Arc::new(tables::warnings(&axles, &cases));
        let mut tables = vec![
            comparison,
            warnings,
            Arc::clone(&steady.curves),
            Arc::clone(&steady.derivation),
            Arc::clone(&steady.property_files),
            Arc::clone(&steps.transient),
        ];
        tables.extend(cleats.map(|c| Arc::clone(&c.table)));
        tables.push(Arc::clone(&steps.ring));
        TyreAnalysis {
            tables,
            axles,
            cases,
            transient_speed_mps: speed_mps,
        }
    }

    /// The case of `axle` at `load_factor`.
    pub fn case(&self, axle: Axle, load_factor: f64) -> Option<&LoadCase> {
        self.cases
            .iter()
            .find(|c| c.axle == axle && c.load_factor == load_factor)
    }

    pub fn axle(&self, axle: Axle) -> &AxleTyres {
        self.axles.axle(axle)
    }
}

/// One axle at one load: the steady models, then (with a transient tyre) the MF-Swift-style
/// row, whose steady state is the Magic Formula's, and the transient views.
fn load_case(
    axle: &AxleTyres,
    steady: &SteadyCase,
    steps: &StepCase,
    cleats: Option<&CleatRuns>,
) -> LoadCase {
    let transient = steps
        .steps
        .as_ref()
        .map(|t| transient(t, steady, cleats))
        .map_err(String::clone);
    let mut summaries = steady.summaries.clone();
    if let (Ok(t), Some(mf)) = (&transient, summaries.first()) {
        summaries.push(Summary {
            model: SWIFT_STYLE,
            relaxation: Some(t.lengths),
            ..mf.clone()
        });
    }
    LoadCase {
        axle: steady.axle,
        load_factor: steady.load_factor,
        fz_n: steady.fz_n,
        summaries,
        fy_alpha: steady.fy_alpha.clone(),
        fx_kappa: steady.fx_kappa.clone(),
        mz_alpha: steady.mz_alpha.clone(),
        circle: steady.circle.clone(),
        points: steady.points.clone(),
        transient,
        mf_clipping: mf_clipping(axle, steady.fz_n),
    }
}

/// The step responses at one load with the ring's cleat run, which is at the static load only.
fn transient(steps: &Steps, steady: &SteadyCase, cleats: Option<&CleatRuns>) -> Transient {
    Transient {
        lengths: steps.lengths,
        alpha_step: steps.alpha_step.clone(),
        kappa_step: steps.kappa_step.clone(),
        ring: steps.ring.clone().map(|ring| RingTransient {
            structure: ring.structure,
            kappa_step: ring.kappa_step,
            cleat: if steady.load_factor == 1.0 {
                cleats.map_or_else(|| Err(CLEAT_SOLVING.into()), |c| c.of_axle(steady.axle))
            } else {
                Err("the cleat run is at the static load (f)".into())
            },
        }),
    }
}
