//! Slip relaxation, the first stage of the MF-Swift-style transient tyre: one
//! first-order lag per slip quantity on top of the steady Magic Formula.
//!
//! Relaxation lengths (Pacejka 2012 §7.2; Besselink, Schmeitz and Pacejka 2010, as MFeval 4.3
//! evaluates them):
//! * MF 6.x: σκ = Kxκ/Cx and σα = |Kyα|/Cy, the carcass stiffnesses of `[STRUCTURAL]` made load
//!   and pressure dependent: Cx = LONGITUDINAL_STIFFNESS·(1 + PCFX1·dfz + PCFX2·dfz²)·
//!   (1 + PCFX3·dpi), Cy likewise with LATERAL_STIFFNESS and PCFY1..3.
//! * MF 5.2 and PAC2002: σκ = Fz·(PTX1 + PTX2·dfz)·exp(−PTX3·dfz)·(R0/Fz0')·LSGKP and
//!   σα = PTY1·sin(2·atan(Fz/(PTY2·Fz0')))·(1 − PKY3·|γ|)·R0·LFZO·LSGAL, Fz0' = FNOMIN·LFZO.
//!
//! The lag is written in contact-point deflections (Pacejka 2012 eq. (7.9)):
//! du/dt + |Vx|·u/σκ = Vsx and dv/dt + |Vx|·v/σα = Vsy, with the lagged slips κ' = u/σκ and
//! tan α' = v/σα, where Vsx = κ·|Vx| and Vsy = tan α·|Vx| in steady rolling. Nothing divides by
//! the speed, so the model stays finite at standstill: with Vx = 0 the deflections integrate the
//! slip velocities and the force follows the Magic Formula's saturation. Each step is the exact
//! solution for inputs held over the step.

use super::Operating;
use super::mf::MagicFormula;
use super::tir::Format;

/// The two relaxation lengths at one operating point, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelaxationLengths {
    pub sigma_kappa_m: f64,
    pub sigma_alpha_m: f64,
}

/// Cx and Cy of an MF 6.x file at `op`, N/m; `None` when the file gives no such stiffness.
pub fn carcass_stiffnesses(mf: &MagicFormula, op: &Operating) -> [Option<f64>; 2] {
    let c = &mf.coefficients;
    let (dfz, dpi) = increments(mf, op);
    let scale = |base: f64, p1: f64, p2: f64, p3: f64| {
        (base > 0.0).then_some(base * (1.0 + p1 * dfz + p2 * dfz * dfz) * (1.0 + p3 * dpi))
    };
    [
        scale(c.longitudinal_stiffness, c.pcfx1, c.pcfx2, c.pcfx3),
        scale(c.lateral_stiffness, c.pcfy1, c.pcfy2, c.pcfy3),
    ]
}

/// Normalised load and pressure increments dfz, dpi at `op`, the load clipped as the MF does.
pub(super) fn increments(mf: &MagicFormula, op: &Operating) -> (f64, f64) {
    let c = &mf.coefficients;
    let fz0 = c.fnomin * c.lfzo;
    let fz = op.fz_n.max(0.0).min(c.fzmax);
    let pressure = op
        .pressure_pa
        .unwrap_or(c.inflpres)
        .clamp(c.presmin, c.presmax);
    let dpi = if c.nompres > 0.0 {
        (pressure - c.nompres) / c.nompres
    } else {
        0.0
    };
    ((fz - fz0) / fz0, dpi)
}

/// The relaxation lengths of `mf` at `op` (its load, pressure and inclination), or why the
/// file cannot give them.
pub fn relaxation_lengths(mf: &MagicFormula, op: &Operating) -> Result<RelaxationLengths, String> {
    let c = &mf.coefficients;
    let lengths = match mf.format {
        Format::Mf61 | Format::Mf62 => {
            let [cx, cy] = carcass_stiffnesses(mf, op);
            let (Some(cx), Some(cy)) = (cx, cy) else {
                return Err(
                    "the file gives no LONGITUDINAL_STIFFNESS and LATERAL_STIFFNESS ([STRUCTURAL])"
                        .into(),
                );
            };
            let at_rest = Operating {
                kappa: 0.0,
                alpha_rad: 0.0,
                ..*op
            };
            let e = mf.evaluate(&at_rest);
            RelaxationLengths {
                sigma_kappa_m: e.kxk_n / cx,
                sigma_alpha_m: e.kya_n_per_rad.abs() / cy,
            }
        }
        Format::Mf52 | Format::Pac2002 => {
            if c.ptx1 <= 0.0 || c.pty1 <= 0.0 || c.pty2 <= 0.0 {
                return Err("the file gives no relaxation coefficients PTX1, PTY1, PTY2".into());
            }
            let fz0 = c.fnomin * c.lfzo;
            let fz = op.fz_n.max(0.0).min(c.fzmax);
            let (dfz, _) = increments(mf, op);
            let r0 = c.unloaded_radius;
            RelaxationLengths {
                sigma_kappa_m: fz
                    * (c.ptx1 + c.ptx2 * dfz)
                    * (-c.ptx3 * dfz).exp()
                    * (r0 / fz0)
                    * c.lsgkp,
                sigma_alpha_m: c.pty1
                    * (2.0 * (fz / (c.pty2 * fz0)).atan()).sin()
                    * (1.0 - c.pky3 * op.gamma_rad.abs())
                    * r0
                    * c.lfzo
                    * c.lsgal,
            }
        }
    };
    if lengths.sigma_kappa_m > 0.0 && lengths.sigma_alpha_m > 0.0 {
        Ok(lengths)
    } else {
        Err(format!(
            "no positive relaxation lengths at {:.0} N (σκ {:.3} m, σα {:.3} m)",
            op.fz_n, lengths.sigma_kappa_m, lengths.sigma_alpha_m
        ))
    }
}

/// The contact point's deflections (longitudinal u, lateral v), m: the lag's state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Deflection {
    pub u_m: f64,
    pub v_m: f64,
}

impl Deflection {
    /// The state after `dt` with forward speed `vx` and slip velocities `vsx`, `vsy` held over
    /// the step (exact solution of the two first-order equations).
    pub fn advance(self, sigma: &RelaxationLengths, dt: f64, vx: f64, vsx: f64, vsy: f64) -> Self {
        let relax = |state: f64, sigma_m: f64, input: f64| {
            let rate = vx.abs() / sigma_m;
            if rate * dt < 1e-12 {
                state + input * dt
            } else {
                let decay = (-rate * dt).exp();
                state * decay + input / rate * (1.0 - decay)
            }
        };
        Deflection {
            u_m: relax(self.u_m, sigma.sigma_kappa_m, vsx),
            v_m: relax(self.v_m, sigma.sigma_alpha_m, vsy),
        }
    }

    /// The lagged slips (κ', α' in rad) the steady Magic Formula is evaluated at.
    pub fn slips(self, sigma: &RelaxationLengths) -> (f64, f64) {
        (
            self.u_m / sigma.sigma_kappa_m,
            (self.v_m / sigma.sigma_alpha_m).atan(),
        )
    }
}
