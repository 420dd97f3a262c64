//! Fiala tyre model as supplied with MSC Adams (portfolio §4.2; Blundell, J. and Harty, D.,
//! *The Multibody Systems Approach to Vehicle Dynamics*, the Fiala tyre model).
//!
//! Ten physical parameters, outputs Fx, Fy, Mz and the rolling-resistance moment My.
//! Limitations, stated by the portfolio and kept here on purpose:
//!
//! * **No combined slip.** Fx is computed from κ alone and Fy, Mz from α alone; the only
//!   coupling is the friction coefficient μ, which both read from the comprehensive slip
//!   S_Lα = sqrt(κ² + tan²α). The resultant of Fx and Fy can therefore exceed μ·Fz.
//! * **No camber.** γ is ignored; the camber stiffness Cγ is a parameter of the Adams
//!   property file but the model never uses it.
//! * The cornering stiffness does not change with load, and there is no conicity or ply steer.
//!
//! Axes are ISO-W (see [`crate::tyre`]): κ > 0 driving gives Fx > 0, α > 0 gives Fy < 0 and
//! Mz > 0, My < 0 rolling forward.

use super::{Forces, Operating};
use crate::numeric::sine_step;

/// The speeds between which the rolling-resistance moment fades in, m/s (Chrono's Fiala tyre).
const MY_FADE_FROM_MPS: f64 = 0.125;
const MY_FADE_TO_MPS: f64 = 0.5;

/// Parameters of the Fiala tyre (the ten inputs of the Adams Fiala property file).
///
/// R1, R2 (see below), kz and ζ describe the vertical behaviour in Adams, where the vertical
/// load comes from the tyre deflection. Here the vertical load is an input
/// ([`Operating::fz_n`]), so [`Fiala::forces`] uses only R2 of those four; the others are kept
/// so that a full Adams parameter set can be stored and compared.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fiala {
    /// R1, unloaded tyre radius, m.
    pub unloaded_radius_m: f64,
    /// R2, tyre carcass radius, m. Sets the aligning moment (trail 2·R2/3 at zero slip).
    pub carcass_radius_m: f64,
    /// kz, radial (vertical) stiffness, N/m.
    pub vertical_stiffness_n_per_m: f64,
    /// ζ, radial damping ratio, −: 0 undamped, 1 critically damped.
    pub vertical_damping_ratio: f64,
    /// Cs, longitudinal slip stiffness: slope of Fx against κ at the origin, N (per unit slip).
    pub slip_stiffness_n: f64,
    /// Cα, cornering stiffness: slope of |Fy| against α at the origin, N/rad, positive.
    pub cornering_stiffness_n_per_rad: f64,
    /// Cγ, camber stiffness, N/rad. Kept for completeness but **unused**: the Fiala model has
    /// no camber.
    pub camber_stiffness_n_per_rad: f64,
    /// Cr, rolling-resistance moment coefficient, m: My = −Cr·Fz when rolling forward.
    pub rolling_resistance_m: f64,
    /// μ0, "static" tyre-road friction coefficient (at zero comprehensive slip), −.
    pub mu0: f64,
    /// μ1, "sliding" friction coefficient (at 100 % comprehensive slip), −.
    pub mu1: f64,
}

impl Fiala {
    /// Number of parameters the model takes (portfolio §4.2, Table 1).
    pub const INPUTS: usize = 10;

    /// The output without load or slip: zero, with the outputs this model has.
    const NO_FORCE: Forces = Forces {
        fx_n: 0.0,
        fy_n: 0.0,
        mz_nm: Some(0.0),
        mx_nm: None,
        my_nm: Some(0.0),
    };

    /// Forces and moments at one operating point, ISO-W axes.
    ///
    /// With S_Lα = min(sqrt(κ² + tan²α), 1) and μ = μ0 − S_Lα·(μ0 − μ1):
    ///
    /// * longitudinal, critical slip S* = |μ·Fz / (2·Cs)|:
    ///   |κ| ≤ S*: Fx = Cs·κ; otherwise Fx = sign(κ)·(μFz − (μFz)² / (4·|κ|·Cs));
    /// * lateral, critical slip angle α* = atan(3·μ·Fz / Cα):
    ///   |α| ≤ α*: H = 1 − Cα·|tan α| / (3·μ·Fz), Fy = −sign(α)·μFz·(1 − H³),
    ///   Mz = sign(α)·2·μFz·R2·(1 − H)·H³; otherwise Fy = −sign(α)·μFz, Mz = 0;
    /// * My = −Cr·Fz·sign(Vx)·s(|Vx|), where s fades the moment in smoothly from 0 at
    ///   0.125 m/s to 1 at 0.5 m/s ([`sine_step`], as Chrono's Fiala tyre does), so there is no
    ///   jump at standstill; Mx is not modelled.
    ///
    /// S_Lα is clamped to 1 (the Adams definition of μ1 is friction at 100 % slip) so that μ
    /// stays between μ1 and μ0 instead of extrapolating beyond full sliding.
    ///
    /// Fz ≤ 0 (wheel off the ground) or μ·Fz ≤ 0 gives all zeros. Camber is ignored.
    pub fn forces(&self, op: &Operating) -> Forces {
        let fz = op.fz_n;
        if fz.is_nan() || fz <= 0.0 {
            return Self::NO_FORCE;
        }

        let tan_alpha = op.alpha_rad.tan();
        let slip = (op.kappa * op.kappa + tan_alpha * tan_alpha)
            .sqrt()
            .min(1.0);
        let mu = self.mu0 - slip * (self.mu0 - self.mu1);
        let mu_fz = mu * fz;
        if mu_fz.is_nan() || mu_fz <= 0.0 {
            return Self::NO_FORCE;
        }

        let fx_n = self.longitudinal(op.kappa, mu_fz);
        let (fy_n, mz_nm) = self.lateral(op.alpha_rad, tan_alpha, mu_fz);
        let fade_in = sine_step(op.vx_mps.abs(), MY_FADE_FROM_MPS, MY_FADE_TO_MPS);
        let my_nm = -self.rolling_resistance_m * fz * op.vx_mps.signum() * fade_in;

        Forces {
            fx_n,
            fy_n,
            mz_nm: Some(mz_nm),
            mx_nm: None,
            my_nm: Some(my_nm),
        }
    }

    /// Pneumatic trail −Mz/Fy in the limit α → 0: 2·R2/3, m.
    ///
    /// From the lateral equations with x = Cα·|tan α|/(3μFz) → 0 and H = 1 − x:
    /// 1 − H³ ≈ 3x, so Fy ≈ −sign(α)·μFz·3x = −Cα·tan α; (1 − H)·H³ ≈ x, so
    /// Mz ≈ sign(α)·2·μFz·R2·x = (2·R2/3)·Cα·tan α. The ratio is 2·R2/3, independent of μ and
    /// Fz. (The Fiala lateral equations are the parabolic-pressure brush model with half contact
    /// length 2·R2, whose trail is a/3.)
    pub fn pneumatic_trail_at_zero_m(&self) -> f64 {
        2.0 * self.carcass_radius_m / 3.0
    }

    /// Fx from κ alone (`mu_fz` > 0).
    fn longitudinal(&self, kappa: f64, mu_fz: f64) -> f64 {
        let cs = self.slip_stiffness_n;
        let critical = (mu_fz / (2.0 * cs)).abs();
        if kappa.abs() <= critical {
            cs * kappa
        } else {
            kappa.signum() * (mu_fz - mu_fz * mu_fz / (4.0 * kappa.abs() * cs))
        }
    }

    /// (Fy, Mz) from α alone (`mu_fz` > 0).
    fn lateral(&self, alpha: f64, tan_alpha: f64, mu_fz: f64) -> (f64, f64) {
        let c_alpha = self.cornering_stiffness_n_per_rad;
        let sign = alpha.signum();
        // |α| ≤ α* = atan(3μFz/Cα) is |tan α| ≤ 3μFz/Cα, that is H ≥ 0 (for |α| ≤ π/2).
        let h = 1.0 - c_alpha * tan_alpha.abs() / (3.0 * mu_fz);
        if h >= 0.0 && alpha.abs() <= std::f64::consts::FRAC_PI_2 {
            let h3 = h * h * h;
            let fy = -sign * mu_fz * (1.0 - h3);
            let mz = sign * 2.0 * mu_fz * self.carcass_radius_m * (1.0 - h) * h3;
            (fy, mz)
        } else {
            (-sign * mu_fz, 0.0)
        }
    }
}
