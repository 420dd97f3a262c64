//! The tyre models of one axle of a setup: the property file (when the setup names one), the
//! simple Magic Formula, and Fiala and Brush matched to the axle's reference tyre at its static
//! wheel load (see [`super::matched`]), or as the setup gives them (`tyres.<axle>.fiala_*`,
//! `brush_*`: then those are used for the comparison and as the setup's model).

use std::sync::{Arc, OnceLock};

use super::brush::Brush;
use super::fiala::Fiala;
use super::matched::{self, Carcass, Matched, Reference, Step};
use super::mf::MagicFormula;
use super::simple::SimpleMf;
use super::{Operating, Tyre};
use crate::setup::Setup;
use crate::setup::choice::TyreModel;
use crate::setup::model::{BrushGiven, FialaGiven, PerAxle, Tyres, Wheel};

/// Speed the tyre curves are drawn at, m/s (a typical Formula Student cornering speed).
pub const CURVE_SPEED_MPS: f64 = 15.0;

/// Which axle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axle {
    Front,
    Rear,
}

impl Axle {
    pub const BOTH: [Axle; 2] = [Axle::Front, Axle::Rear];

    pub const fn name(self) -> &'static str {
        match self {
            Axle::Front => "front",
            Axle::Rear => "rear",
        }
    }
}

/// Every model of one axle's tyre.
#[derive(Debug, Clone)]
pub struct AxleTyres {
    pub axle: Axle,
    /// Static load on one wheel, N.
    pub static_load_n: f64,
    /// Inflation pressure from the setup, Pa.
    pub pressure_pa: f64,
    pub mf: Option<Arc<MagicFormula>>,
    pub simple: SimpleMf,
    /// The setup's own tyre model (`tyres.model`).
    pub model: TyreModel,
    /// What Fiala and Brush are matched from.
    to_match: ToMatch,
    /// The reference tyre measured and Fiala and Brush matched to it (peak searches), worked
    /// out the first time they are read: an analysis on the Magic Formula or the simple MF
    /// alone (a sweep of the acceleration run over the mass) never pays for them. Shared by
    /// the clones (the tyre comparison's copy, a sweep thread's solver): whichever reads them
    /// first works them out for all.
    matching: Arc<OnceLock<(Reference, Matched)>>,
}

/// What the matching of Fiala and Brush reads: the reference tyre, its carcass, what the
/// setup gives of either model and the wheel's radius.
#[derive(Debug, Clone)]
struct ToMatch {
    reference_tyre: Tyre,
    carcass: Carcass,
    source: &'static str,
    fiala: FialaGiven,
    brush: BrushGiven,
    tyre_radius_m: f64,
}

impl PartialEq for AxleTyres {
    /// Two axles' tyres are equal when every model is, the matched ones included.
    fn eq(&self, other: &AxleTyres) -> bool {
        self.axle == other.axle
            && self.static_load_n == other.static_load_n
            && self.pressure_pa == other.pressure_pa
            && self.mf == other.mf
            && self.simple == other.simple
            && self.model == other.model
            && self.reference() == other.reference()
            && self.matched() == other.matched()
    }
}

/// What the axle tyres read from a setup: the tyres, the wheel loads, and the sizes and
/// stiffnesses a model without a property file takes from the setup. The solve cache keys on it.
#[derive(Debug, Clone, PartialEq)]
pub struct TyreInputs {
    pub tyres: Tyres,
    pub mass_kg: f64,
    pub front_weight_fraction: f64,
    pub wheels: PerAxle<Wheel>,
    /// Both tyres of the front and of the rear axle, N/m.
    pub axle_tyre_stiffness_n_per_m: [f64; 2],
}

impl TyreInputs {
    pub fn of(setup: &Setup) -> TyreInputs {
        TyreInputs {
            tyres: setup.tyres.clone(),
            mass_kg: setup.vehicle.mass_kg,
            front_weight_fraction: setup.vehicle.front_weight_fraction,
            wheels: setup.wheels.clone(),
            axle_tyre_stiffness_n_per_m: [
                setup.suspension.front.tyre_stiffness_n_per_m,
                setup.suspension.rear.tyre_stiffness_n_per_m,
            ],
        }
    }
}

impl AxleTyres {
    pub fn new(setup: &Setup, axle: Axle) -> AxleTyres {
        AxleTyres::from_inputs(&TyreInputs::of(setup), axle)
    }

    pub fn from_inputs(inputs: &TyreInputs, axle: Axle) -> AxleTyres {
        let (tyre, fraction, wheel, axle_tyre_stiffness) = match axle {
            Axle::Front => (
                &inputs.tyres.front,
                inputs.front_weight_fraction,
                &inputs.wheels.front,
                inputs.axle_tyre_stiffness_n_per_m[0],
            ),
            Axle::Rear => (
                &inputs.tyres.rear,
                1.0 - inputs.front_weight_fraction,
                &inputs.wheels.rear,
                inputs.axle_tyre_stiffness_n_per_m[1],
            ),
        };
        let static_load_n = inputs.mass_kg * crate::derived::G * fraction / 2.0;
        let simple = SimpleMf {
            b: tyre.simple_b,
            c: tyre.simple_c,
            mu_peak: tyre.simple_mu_peak,
            mu_load_sensitivity: tyre.simple_mu_load_sensitivity,
            fz_nominal_n: tyre.simple_fz_nominal_n,
            e: tyre.simple_e,
            sh: tyre.simple_sh,
            sv_n: tyre.simple_sv_n,
        };
        let pressure_pa = inputs.tyres.pressure_bar * 1e5;
        let (reference_tyre, carcass, source) = match &tyre.property {
            Some(mf) => {
                let c = &mf.coefficients;
                let mut carcass = Carcass::of_file(c);
                if carcass.vertical_stiffness_n_per_m <= 0.0 {
                    carcass.vertical_stiffness_n_per_m = axle_tyre_stiffness / 2.0;
                }
                (Tyre::Mf(Arc::clone(mf)), carcass, "MF")
            }
            None => {
                let carcass = Carcass {
                    unloaded_radius_m: wheel.tyre_radius_m,
                    vertical_stiffness_n_per_m: axle_tyre_stiffness / 2.0,
                    vertical_damping_ns_per_m: 0.0,
                };
                (Tyre::Simple(simple), carcass, "simple MF")
            }
        };
        AxleTyres {
            axle,
            static_load_n,
            pressure_pa,
            mf: tyre.property.clone(),
            simple,
            model: inputs.tyres.model,
            to_match: ToMatch {
                reference_tyre,
                carcass,
                source,
                fiala: tyre.fiala.clone(),
                brush: tyre.brush.clone(),
                tyre_radius_m: wheel.tyre_radius_m,
            },
            matching: Arc::new(OnceLock::new()),
        }
    }

    /// What Fiala and Brush were matched to: the reference tyre at the static load.
    pub fn reference(&self) -> &Reference {
        &self.matching().0
    }

    /// Fiala and Brush, matched or as the setup gives them, and how each parameter was found.
    pub fn matched(&self) -> &Matched {
        &self.matching().1
    }

    fn matching(&self) -> &(Reference, Matched) {
        self.matching.get_or_init(|| {
            let m = &self.to_match;
            let reference = matched::reference(
                &m.reference_tyre,
                &Operating {
                    fz_n: self.static_load_n,
                    kappa: 0.0,
                    alpha_rad: 0.0,
                    gamma_rad: 0.0,
                    vx_mps: CURVE_SPEED_MPS,
                    pressure_pa: Some(self.pressure_pa),
                },
            );
            let mut matched = matched::derive(&reference, &m.carcass, m.source);
            if let Some(fiala) = given_fiala(&m.fiala, m.tyre_radius_m) {
                matched.fiala = fiala;
                list_given(&mut matched.steps, "Fiala", self.axle, &m.fiala.entries());
            }
            if let Some(brush) = given_brush(&m.brush) {
                matched.brush = brush;
                list_given(&mut matched.steps, "Brush", self.axle, &m.brush.entries());
            }
            (reference, matched)
        })
    }

    /// Every model this axle has, the property file first.
    pub fn models(&self) -> Vec<Tyre> {
        let mut models = Vec::with_capacity(4);
        if let Some(mf) = &self.mf {
            models.push(Tyre::Mf(Arc::clone(mf)));
        }
        models.push(Tyre::Simple(self.simple));
        models.push(Tyre::Fiala(self.matched().fiala));
        models.push(Tyre::Brush(self.matched().brush));
        models
    }

    /// The setup's chosen model (`tyres.model`) for this axle.
    pub fn chosen(&self) -> Tyre {
        match (self.model, &self.mf) {
            (TyreModel::Mf, Some(mf)) => Tyre::Mf(Arc::clone(mf)),
            (TyreModel::Fiala, _) => Tyre::Fiala(self.matched().fiala),
            (TyreModel::Brush, _) => Tyre::Brush(self.matched().brush),
            _ => Tyre::Simple(self.simple),
        }
    }
}

/// Both axles' tyres, matched: a stage of its own in the solve, so the analyses that run on
/// the setup's tyres (acceleration, handling) never wait for the tyre comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleSet {
    /// Front, then rear.
    pub axles: [AxleTyres; 2],
}

impl AxleSet {
    pub fn of(inputs: &TyreInputs) -> AxleSet {
        AxleSet {
            axles: Axle::BOTH.map(|a| AxleTyres::from_inputs(inputs, a)),
        }
    }

    pub fn axle(&self, axle: Axle) -> &AxleTyres {
        match axle {
            Axle::Front => &self.axles[0],
            Axle::Rear => &self.axles[1],
        }
    }

    /// The setup's chosen model of the front and the rear axle.
    pub fn chosen(&self) -> [Tyre; 2] {
        self.axles.each_ref().map(AxleTyres::chosen)
    }
}

/// The Fiala tyre a setup gives explicitly (all nine parameters; R1 from the wheel).
fn given_fiala(g: &FialaGiven, unloaded_radius_m: f64) -> Option<Fiala> {
    Some(Fiala {
        unloaded_radius_m,
        carcass_radius_m: g.fiala_carcass_radius_m?,
        vertical_stiffness_n_per_m: g.fiala_vertical_stiffness_n_per_m?,
        vertical_damping_ratio: g.fiala_damping_ratio?,
        slip_stiffness_n: g.fiala_slip_stiffness_n?,
        cornering_stiffness_n_per_rad: g.fiala_cornering_stiffness_n_per_rad?,
        camber_stiffness_n_per_rad: g.fiala_camber_stiffness_n_per_rad?,
        rolling_resistance_m: g.fiala_rolling_resistance_m?,
        mu0: g.fiala_mu0?,
        mu1: g.fiala_mu1?,
    })
}

/// The brush tyre a setup gives explicitly (all five parameters).
fn given_brush(g: &BrushGiven) -> Option<Brush> {
    Some(Brush {
        half_length_m: g.brush_half_length_m?,
        slip_stiffness_n: g.brush_slip_stiffness_n?,
        cornering_stiffness_n_per_rad: g.brush_cornering_stiffness_n_per_rad?,
        mu_x: g.brush_mu_x?,
        mu_y: g.brush_mu_y?,
    })
}

/// Replaces the derivation rows of `model` by the parameters the setup gives.
fn list_given(
    steps: &mut Vec<Step>,
    model: &'static str,
    axle: Axle,
    given: &[(&'static str, Option<f64>)],
) {
    steps.retain(|s| s.model != model);
    for &(parameter, value) in given {
        let key = format!("tyres.{}.{parameter}", axle.name());
        steps.push(Step {
            model,
            parameter,
            value: value.unwrap_or(f64::NAN),
            unit: crate::setup::field(&key).map_or("", |f| f.unit),
            from: format!("given: {key}"),
        });
    }
}
