//! Tyre models (portfolio §1.2, §3.3.4, §4). Every model works in ISO-W (TYDEX W) contact-patch
//! axes and SI units: κ > 0 when driving, α > 0 gives Fy < 0 for a normal tyre, My < 0 when
//! rolling forward. Conversion to vehicle axes happens at the boundary, never in here.

pub mod analysis;
pub mod axle;
pub mod brush;
pub mod cleat;
pub mod cleat_runs;
pub mod comparison;
pub mod envelope;
pub mod fiala;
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
