//! Tyre models (portfolio §1.2, §3.3.4, §4). Every model works in ISO-W (TYDEX W) contact-patch
//! axes and SI units: κ > 0 when driving, α > 0 gives Fy < 0 for a normal tyre, My < 0 when
//! rolling forward. Conversion to vehicle axes happens at the boundary, never in here.

pub mod analysis;
pub mod axle;
pub mod brush;
pub mod cleat;
pub mod cleat_runs;
pub mod clipping;
pub mod comparison;
pub mod envelope;
pub mod fiala;
pub mod keys;
pub mod matched;
pub mod mf;
pub(crate) mod peak;
pub mod relaxation;
pub mod responses;
pub mod ring;
pub mod simple;
pub mod structure;
pub mod tables;
pub mod tir;
pub mod transient;

/// One operating point of a tyre, ISO-W axes, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Operating {
    /// Vertical load, N (positive pushes the tyre onto the road).
    pub fz_n: f64,
    /// Longitudinal slip ratio κ, −; positive when driving.
    pub kappa: f64,
    /// Slip angle α, rad.
    pub alpha_rad: f64,
    /// Inclination (camber) angle γ, rad.
    pub gamma_rad: f64,
    /// Forward speed of the wheel centre, m/s.
    pub vx_mps: f64,
    /// Inflation pressure, Pa; `None` takes the model's own nominal pressure.
    pub pressure_pa: Option<f64>,
}

/// Forces and moments at the contact patch, ISO-W axes. A model that has no such output
/// leaves it `None`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Forces {
    pub fx_n: f64,
    pub fy_n: f64,
    pub mz_nm: Option<f64>,
    pub mx_nm: Option<f64>,
    pub my_nm: Option<f64>,
}

/// One tyre's Fx(κ) at a fixed load and speed ([`Tyre::longitudinal_curve`]).
#[derive(Debug, Clone, Copy)]
pub enum LongitudinalCurve<'a> {
    Mf(mf::LongitudinalCurve),
    /// A model cheap enough to be evaluated whole at each slip.
    Other(&'a Tyre, Operating),
}

impl LongitudinalCurve<'_> {
    /// Fx at slip ratio `kappa`, N.
    pub fn force(&self, kappa: f64) -> f64 {
        match self {
            LongitudinalCurve::Mf(curve) => curve.fx0(kappa),
            LongitudinalCurve::Other(tyre, op) => {
                tyre.longitudinal_force(&Operating { kappa, ..*op })
            }
        }
    }

    /// Fx at slip ratio `kappa` (the same number as [`LongitudinalCurve::force`]) and its slope
    /// dFx/dκ, N: the Magic Formula's and the simple MF's own derivatives, central differences
    /// for Fiala and the brush model.
    pub fn force_and_slope(&self, kappa: f64) -> (f64, f64) {
        match self {
            LongitudinalCurve::Mf(curve) => curve.fx0_and_slope(kappa),
            LongitudinalCurve::Other(Tyre::Simple(t), op) => {
                t.longitudinal_with_slope(op.fz_n, kappa)
            }
            LongitudinalCurve::Other(..) => {
                let h = SLOPE_SPACING;
                let slope = (self.force(kappa + h) - self.force(kappa - h)) / (2.0 * h);
                (self.force(kappa), slope)
            }
        }
    }
}

/// Spacing of the central differences that give the slope of a model without its own
/// derivative: far below any slip scale of a tyre, far above the rounding of its force.
const SLOPE_SPACING: f64 = 1e-6;

/// Any of the tyre models, as the analyses use them.
#[derive(Debug, Clone, PartialEq)]
pub enum Tyre {
    Mf(std::sync::Arc<mf::MagicFormula>),
    Simple(simple::SimpleMf),
    Fiala(fiala::Fiala),
    Brush(brush::Brush),
}

impl Tyre {
    /// Forces and moments at one operating point, ISO-W axes.
    pub fn forces(&self, op: &Operating) -> Forces {
        match self {
            Tyre::Mf(t) => t.forces(op),
            Tyre::Simple(t) => t.forces(op),
            Tyre::Fiala(t) => t.forces(op),
            Tyre::Brush(t) => t.forces(op),
        }
    }

    /// Fx alone, N: the same as `forces(op).fx_n`, without the moments the MF would compute.
    pub fn longitudinal_force(&self, op: &Operating) -> f64 {
        match self {
            Tyre::Mf(t) => t.pure_longitudinal_force(op),
            other => other.forces(op).fx_n,
        }
    }

    /// Fx(κ) at `op`'s load, speed, camber and pressure with no slip angle (`op.kappa` and
    /// `op.alpha_rad` are not read): for a search along the slip at one load, where the Magic
    /// Formula works out its load's factors once. The same numbers as
    /// [`Tyre::longitudinal_force`].
    pub fn longitudinal_curve(&self, op: &Operating) -> LongitudinalCurve<'_> {
        let op = Operating {
            alpha_rad: 0.0,
            ..*op
        };
        match self {
            Tyre::Mf(t) => LongitudinalCurve::Mf(t.longitudinal_curve(&op)),
            other => LongitudinalCurve::Other(other, op),
        }
    }

    /// The model's name as the comparison shows it.
    pub fn name(&self) -> &'static str {
        match self {
            Tyre::Mf(t) => match t.format {
                tir::Format::Mf52 => "Magic Formula 5.2",
                tir::Format::Mf61 => "Magic Formula 6.1",
                tir::Format::Mf62 => "Magic Formula 6.2",
                tir::Format::Pac2002 => "PAC2002",
            },
            Tyre::Simple(_) => "Simple MF",
            Tyre::Fiala(_) => "Fiala",
            Tyre::Brush(_) => "Brush",
        }
    }
}
