//! The transient tyre's step responses at every load: slip relaxation and the rigid ring's
//! slip-ratio step. A stage of the solve keyed on [`TransientInputs`], what the transient tyre
//! reads, so an edit of the simple MF, Fiala or Brush never re-runs it.

use std::sync::Arc;

use super::analysis::{LOAD_FACTORS, TRANSIENT_ALPHA_DEG, TRANSIENT_KAPPA};
use super::axle::{Axle, AxleSet};
use super::mf::MagicFormula;
use super::relaxation::{RelaxationLengths, relaxation_lengths};
use super::structure::{Structure, structure};
use super::transient::{StepInput, StepResponse, ring_kappa_step, step_response};
use super::{Operating, tables};
use crate::setup::Setup;
use crate::table::Table;

/// What the transient tyre of one axle reads: its property file, static wheel load and
/// inflation pressure.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleTransient {
    pub axle: Axle,
    pub mf: Option<Arc<MagicFormula>>,
    pub static_load_n: f64,
    pub pressure_pa: f64,
}

/// What the transient tyre reads from the setup: both axles' tyres and the speed it rolls at
/// (the setup's ride speed). The step responses and the cleat runs key on it.
#[derive(Debug, Clone, PartialEq)]
pub struct TransientInputs {
    /// Front, then rear.
    pub axles: [AxleTransient; 2],
    pub speed_mps: f64,
}

impl TransientInputs {
    pub fn of(setup: &Setup, tyres: &AxleSet) -> TransientInputs {
        TransientInputs {
            axles: tyres.axles.each_ref().map(|a| AxleTransient {
                axle: a.axle,
                mf: a.mf.clone(),
                static_load_n: a.static_load_n,
                pressure_pa: a.pressure_pa,
            }),
            speed_mps: setup.ride.speed_kmh / 3.6,
        }
    }
}

impl AxleTransient {
    /// The free-rolling point at `load_factor` × the static load, at `speed_mps`.
    pub fn rolling(&self, load_factor: f64, speed_mps: f64) -> Operating {
        Operating {
            fz_n: self.static_load_n * load_factor,
            kappa: 0.0,
            alpha_rad: 0.0,
            gamma_rad: 0.0,
            vx_mps: speed_mps,
            pressure_pa: Some(self.pressure_pa),
        }
    }
}

/// The relaxed Magic Formula's step responses at one load.
#[derive(Debug, Clone, PartialEq)]
pub struct Steps {
    pub lengths: RelaxationLengths,
    /// Fy after a step in slip angle, Fx after a step in slip ratio.
    pub alpha_step: StepResponse,
    pub kappa_step: StepResponse,
    /// The rigid ring's structure and Fx after its slip-ratio step, or why the file's
    /// structure makes no ring.
    pub ring: Result<RingStep, String>,
}

/// The rigid ring at one load and its slip-ratio step.
#[derive(Debug, Clone, PartialEq)]
pub struct RingStep {
    pub structure: Structure,
    pub kappa_step: StepResponse,
}

/// The step responses of one axle at one load, or why there are none.
#[derive(Debug, Clone, PartialEq)]
pub struct StepCase {
    pub axle: Axle,
    pub load_factor: f64,
    pub fz_n: f64,
    pub steps: Result<Steps, String>,
}

impl StepCase {
    /// The rigid ring at this load, when the transient tyre and its structure make one.
    pub fn ring(&self) -> Option<&RingStep> {
        self.steps.as_ref().ok()?.ring.as_ref().ok()
    }
}

/// Both axles' step responses at every load, with the `tyre_transient` and `tyre_ring` tables.
#[derive(Debug, Clone, PartialEq)]
pub struct StepResponses {
    /// Front at each load, then rear.
    pub cases: Vec<StepCase>,
    pub transient: Arc<Table>,
    pub ring: Arc<Table>,
}

impl StepResponses {
    pub fn of(inputs: &TransientInputs) -> StepResponses {
        let cases: Vec<StepCase> = inputs
            .axles
            .iter()
            .flat_map(|axle| {
                LOAD_FACTORS.map(|f| StepCase {
                    axle: axle.axle,
                    load_factor: f,
                    fz_n: axle.static_load_n * f,
                    steps: match &axle.mf {
                        Some(mf) => steps(mf, &axle.rolling(f, inputs.speed_mps)),
                        None => {
                            Err("no property file: the relaxation lengths come from one".into())
                        }
                    },
                })
            })
            .collect();
        StepResponses {
            transient: Arc::new(tables::transient(&cases)),
            ring: Arc::new(tables::ring(&cases)),
            cases,
        }
    }
}

/// The relaxation lengths, both step responses and the ring's step at the free-rolling point
/// `at_rest`.
fn steps(mf: &MagicFormula, at_rest: &Operating) -> Result<Steps, String> {
    let lengths = relaxation_lengths(mf, at_rest)?;
    let alpha_rad = TRANSIENT_ALPHA_DEG.to_radians();
    let ring = structure(mf, at_rest).and_then(|structure| {
        Ok(RingStep {
            kappa_step: ring_kappa_step(mf, at_rest, &structure, TRANSIENT_KAPPA)?,
            structure,
        })
    });
    Ok(Steps {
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
