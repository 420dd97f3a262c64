//! The Magic Formula equations, numbered as in Pacejka, Tire and Vehicle Dynamics 3rd ed.,
//! appendix 3 ("4.E…"), and the 2010 MF 6.1 paper ("A…") where MFeval follows the paper.
//!
//! The friction scaling factors are used as given: λ*μ = λ'μ = λμ (LMUX, LMUY), with no
//! speed decay. The book's (4.E7) and (4.E8) write λ*μ = λμ/(1 + λμV·Vs/V0) and
//! λ'μ = Aμ·λ*μ/(1 + (Aμ − 1)·λ*μ) and suggest Aμ = 10. MFeval takes Aμ = 1 and λμV = 0 on
//! purpose, stating beside those equations that this is what matches TNO's MF-Tyre, and
//! trackside agrees with MFeval on every scaling factor changed from 1
//! (`tests/suite/mf61_reference.rs`, the scaled file). Aμ = 10 would move every result with a
//! friction scaling other than 1 away from the reference: it is not a bug to fix.

use std::f64::consts::PI;

use super::{Equations, MagicFormula, SlipAngleMeasure};
use crate::tyre::Operating;

/// Small number protecting the divisions (4.E6a).
pub(super) const EPSILON: f64 = 1e-6;

/// `sgn(x)` with sgn(0) = +1, as the reference implementation takes it.
pub(super) fn sign(x: f64) -> f64 {
    if x >= 0.0 { 1.0 } else { -1.0 }
}

/// The Magic Formula sine curve y = D·sin(C·atan(Bx − E·(Bx − atan(Bx)))) (4.E9).
fn magic(b: f64, c: f64, d: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    d * (c * (bx - e * (bx - bx.atan())).atan()).sin()
}

/// The combined-slip weighting curve cos(C·atan(Bx − E·(Bx − atan(Bx)))) (4.E51); with
/// E = 0 and C = 1 (a common fit) it is cos(atan(Bx)), taken without trigonometry.
pub(super) fn weighting(b: f64, c: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    match (e == 0.0, c == 1.0) {
        (true, true) => cos_atan(bx),
        (true, false) => (c * bx.atan()).cos(),
        _ => (c * (bx - e * (bx - bx.atan())).atan()).cos(),
    }
}

/// The weighting curve at its own horizontal shift (4.E52), (4.E60): 1 without a shift.
fn weighting_at_shift(b: f64, c: f64, e: f64, shift: f64) -> f64 {
    if shift == 0.0 {
        1.0
    } else {
        weighting(b, c, e, shift)
    }
}

/// sin(k·atan(x)); for the usual k = 2 that is 2x/(1 + x²), without trigonometry.
fn sin_of_multiple_atan(k: f64, x: f64) -> f64 {
    if k == 2.0 {
        2.0 * x / (1.0 + x * x)
    } else {
        (k * x.atan()).sin()
    }
}

/// cos(atan(x)) without the trigonometry.
pub(super) fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

/// The operating point after the limit checks and the low-speed treatment.
pub(super) struct Conditioned {
    /// Load clipped to [0, FZMAX], and the load the aligning moment uses (at least FZMIN).
    pub(super) fz: f64,
    pub(super) fz_moment: f64,
    /// Load before clipping (never negative), and the slip ratio as given (for My).
    pub(super) fz_unclipped: f64,
    pub(super) kappa_given: f64,
    pub(super) kappa: f64,
    pub(super) alpha: f64,
    pub(super) gamma: f64,
    pub(super) pressure: f64,
    pub(super) vx: f64,
    /// 0 at standstill rising to 1 at VXLOW (MFeval's smooth low-speed reduction).
    pub(super) low_speed: f64,
}

fn condition(mf: &MagicFormula, op: &Operating) -> Conditioned {
    let c = &mf.coefficients;
    let fz_unclipped = op.fz_n.max(0.0);
    let vx = op.vx_mps;
    let mut kappa = op.kappa;
    let mut alpha = op.alpha_rad;
    let mut low_speed = 1.0;
    if vx.abs() <= c.vxlow {
        low_speed = 1.0 - 0.5 * (1.0 + (PI * vx / c.vxlow).cos());
        kappa *= low_speed_slip_scale(mf, vx);
    }
    // |Vx| + |Vsy| < VXLOW needs |Vx| < VXLOW first; tan α is only taken then.
    if vx.abs() < c.vxlow {
        let speed_sum = vx.abs() + (alpha.tan() * vx).abs();
        if speed_sum < c.vxlow {
            alpha *= speed_sum / c.vxlow;
        }
    }
    let pressure = op.pressure_pa.unwrap_or(c.inflpres);
    let fz = fz_unclipped.min(c.fzmax);
    let fz_moment = if fz_unclipped <= 0.0 {
        0.0
    } else {
        fz.max(c.fzmin)
    };
    Conditioned {
        fz,
        fz_moment,
        fz_unclipped,
        kappa_given: op.kappa,
        kappa: kappa.clamp(c.kpumin, c.kpumax),
        alpha: alpha.clamp(c.alpmin, c.alpmax),
        gamma: op.gamma_rad.clamp(c.cammin, c.cammax),
        pressure: pressure.clamp(c.presmin, c.presmax),
        vx,
        low_speed,
    }
}

/// The slip's linear fade below VXLOW, |Vx|/VXLOW (MFeval's low-speed treatment); 1 above.
fn low_speed_slip_scale(mf: &MagicFormula, vx: f64) -> f64 {
    let vxlow = mf.coefficients.vxlow;
    if vx.abs() <= vxlow {
        (vx / vxlow).abs()
    } else {
        1.0
    }
}

/// Normalised pressure increment dpi (4.E2b); 0 for a file without a nominal pressure.
fn pressure_increment(nominal: f64, pressure: f64) -> f64 {
    if nominal > 0.0 {
        (pressure - nominal) / nominal
    } else {
        0.0
    }
}

/// Pure lateral slip (4.E19)-(4.E30): the force and the factors the aligning moment reuses.
pub(super) struct Lateral {
    pub(super) fy0: f64,
    pub(super) muy: f64,
    pub(super) kya: f64,
    pub(super) by: f64,
    pub(super) cy: f64,
    pub(super) shy: f64,
    pub(super) svy: f64,
}

/// Pure lateral force at load `fz` (increment `dfz`), slip angle measure `alpha` and
/// inclination measure `gamma`; `low_speed` scales the shifts.
pub(super) fn lateral(
    mf: &MagicFormula,
    fz: f64,
    dfz: f64,
    dpi: f64,
    alpha: f64,
    gamma: f64,
    low_speed: f64,
) -> Lateral {
    let c = &mf.coefficients;
    let fz0 = c.lfzo * c.fnomin;
    let kya = c.pky1
        * fz0
        * (1.0 + c.ppy1 * dpi)
        * (1.0 - c.pky3 * gamma.abs())
        * sin_of_multiple_atan(
            c.pky4,
            (fz / fz0) / ((c.pky2 + c.pky5 * gamma * gamma) * (1.0 + c.ppy2 * dpi)),
        )
        * c.lky; // (4.E25)
    let svyg = fz * (c.pvy3 + c.pvy4 * dfz) * gamma * c.lkyc * c.lmuy; // (4.E28)
    let shy = match mf.equations {
        Equations::Mf52 => (c.phy1 + c.phy2 * dfz) * c.lhy + c.phy3 * gamma * c.lkyc,
        Equations::Mf61 => {
            let kyg0 = fz * (c.pky6 + c.pky7 * dfz) * (1.0 + c.ppy5 * dpi) * c.lkyc; // (4.E30)
            (c.phy1 + c.phy2 * dfz) * c.lhy + (kyg0 * gamma - svyg) / (kya + EPSILON * sign(kya)) // (4.E27)
        }
    } * low_speed;
    let svy = (fz * (c.pvy1 + c.pvy2 * dfz) * c.lvy * c.lmuy + svyg) * low_speed; // (4.E29)
    let alpha_y = alpha + shy; // (4.E20)
    let cy = c.pcy1 * c.lcy; // (4.E21)
    let muy = if fz == 0.0 {
        0.0
    } else {
        (c.pdy1 + c.pdy2 * dfz)
            * (1.0 + c.ppy3 * dpi + c.ppy4 * dpi * dpi)
            * (1.0 - c.pdy3 * gamma * gamma)
            * c.lmuy // (4.E23)
    };
    let dy = muy * fz; // (4.E22)
    let ey = ((c.pey1 + c.pey2 * dfz)
        * (1.0 + c.pey5 * gamma * gamma - (c.pey3 + c.pey4 * gamma) * sign(alpha_y))
        * c.ley)
        .min(1.0); // (4.E24)
    let by = kya / (cy * dy + EPSILON * sign(dy)); // (4.E26)
    let fy0 = magic(by, cy, dy, ey, alpha_y) + svy; // (4.E19)
    Lateral {
        fy0,
        muy,
        kya,
        by,
        cy,
        shy,
        svy,
    }
}

/// The combined-slip forces and the intermediate values the moments reuse.
pub(super) struct Slip {
    pub x: Conditioned,
    pub fz0: f64,
    pub dfz: f64,
    pub dpi: f64,
    /// α* and γ* as the options measure them.
    pub alpha_s: f64,
    pub gamma_s: f64,
    pub kxk: f64,
    pub mux: f64,
    pub lat: Lateral,
    pub gyk: f64,
    pub svyk: f64,
    pub fx: f64,
    pub fy: f64,
}

/// Pure longitudinal slip (4.E9)-(4.E18) at one load, camber, pressure and speed: everything
/// but the slip worked out once, so Fx0(κ) along the curve costs one Magic Formula sine.
#[derive(Debug, Clone, Copy)]
pub struct LongitudinalCurve {
    bx: f64,
    cx: f64,
    dx: f64,
    /// Ex for κ + SHx ≥ 0 and below it (PEX4 makes the curve asymmetric) (4.E14).
    ex_driving: f64,
    ex_braking: f64,
    shx: f64,
    svx: f64,
    backwards: f64,
    /// What `condition` does to the slip: the low-speed fade and the clamp to KPUMIN..KPUMAX.
    slip_scale: f64,
    kpumin: f64,
    kpumax: f64,
    /// μx (4.E13) and Kxκ (4.E15).
    pub(super) mux: f64,
    pub(super) kxk: f64,
}

impl LongitudinalCurve {
    /// The curve at the conditioned point `x` (its slip is not read), load increment `dfz`
    /// and pressure increment `dpi`.
    fn at(mf: &MagicFormula, x: &Conditioned, dfz: f64, dpi: f64) -> LongitudinalCurve {
        let c = &mf.coefficients;
        let fz = x.fz;
        let cx = c.pcx1 * c.lcx; // (4.E11)
        let mux = if fz == 0.0 {
            0.0
        } else {
            (c.pdx1 + c.pdx2 * dfz)
                * (1.0 + c.ppx3 * dpi + c.ppx4 * dpi * dpi)
                * (1.0 - c.pdx3 * x.gamma * x.gamma)
                * c.lmux // (4.E13)
        };
        let dx = mux * fz; // (4.E12)
        let kxk = fz
            * (c.pkx1 + c.pkx2 * dfz)
            * (c.pkx3 * dfz).exp()
            * (1.0 + c.ppx1 * dpi + c.ppx2 * dpi * dpi)
            * c.lkx; // (4.E15)
        let ex = |sign_kappa_x: f64| {
            ((c.pex1 + c.pex2 * dfz + c.pex3 * dfz * dfz) * (1.0 - c.pex4 * sign_kappa_x) * c.lex)
                .min(1.0)
        };
        LongitudinalCurve {
            bx: kxk / (cx * dx + EPSILON * sign(dx)), // (4.E16)
            cx,
            dx,
            ex_driving: ex(1.0),
            ex_braking: ex(-1.0),
            shx: (c.phx1 + c.phx2 * dfz) * c.lhx * x.low_speed, // (4.E17)
            svx: fz * (c.pvx1 + c.pvx2 * dfz) * c.lvx * c.lmux * x.low_speed, // (4.E18)
            backwards: if x.vx < 0.0 { -1.0 } else { 1.0 },
            slip_scale: low_speed_slip_scale(mf, x.vx),
            kpumin: c.kpumin,
            kpumax: c.kpumax,
            mux,
            kxk,
        }
    }

    /// Fx0 at a slip already conditioned (faded and clamped) (4.E9), (4.E10).
    fn fx0_conditioned(&self, kappa: f64) -> f64 {
        let kappa_x = kappa + self.shx;
        let ex = if sign(kappa_x) > 0.0 {
            self.ex_driving
        } else {
            self.ex_braking
        };
        (magic(self.bx, self.cx, self.dx, ex, kappa_x) + self.svx) * self.backwards
    }

    /// Fx0 at slip ratio `kappa`, N: the same number as the pure-slip force at that slip.
    pub fn fx0(&self, kappa: f64) -> f64 {
        self.fx0_conditioned((kappa * self.slip_scale).clamp(self.kpumin, self.kpumax))
    }

    /// Fx0 at slip ratio `kappa` (the same number as [`LongitudinalCurve::fx0`]) and its slope
    /// dFx0/dκ, N, for Newton steps along the curve: with x = κ + SHx, u = Bx − E·(Bx −
    /// atan Bx) and θ = C·atan u, dFx0/dx = D·cos θ·C/(1 + u²)·B·(1 − E·(Bx)²/(1 + (Bx)²));
    /// zero where the slip is clamped.
    pub fn fx0_and_slope(&self, kappa: f64) -> (f64, f64) {
        let scaled = kappa * self.slip_scale;
        let clamped = scaled.clamp(self.kpumin, self.kpumax);
        let kappa_x = clamped + self.shx;
        let e = if sign(kappa_x) > 0.0 {
            self.ex_driving
        } else {
            self.ex_braking
        };
        let bx = self.bx * kappa_x;
        let u = bx - e * (bx - bx.atan());
        let (sin, cos) = (self.cx * u.atan()).sin_cos();
        let fx0 = (self.dx * sin + self.svx) * self.backwards;
        let slope = if clamped == scaled {
            let du_dx = self.bx * (1.0 - e * bx * bx / (1.0 + bx * bx));
            self.dx * cos * self.cx / (1.0 + u * u) * du_dx * self.slip_scale * self.backwards
        } else {
            0.0
        };
        (fx0, slope)
    }
}

/// Pure longitudinal slip (4.E9)-(4.E18): Fx0, μx and Kxκ.
fn longitudinal(mf: &MagicFormula, x: &Conditioned, dfz: f64, dpi: f64) -> (f64, f64, f64) {
    let curve = LongitudinalCurve::at(mf, x, dfz, dpi);
    (curve.fx0_conditioned(x.kappa), curve.mux, curve.kxk)
}

/// The pure longitudinal curve at `op` (its slip is not read; α = 0).
pub(super) fn longitudinal_curve(mf: &MagicFormula, op: &Operating) -> LongitudinalCurve {
    let x = condition(mf, op);
    let c = &mf.coefficients;
    let fz0 = c.lfzo * c.fnomin;
    LongitudinalCurve::at(
        mf,
        &x,
        (x.fz - fz0) / fz0,
        pressure_increment(c.nompres, x.pressure),
    )
}

/// Fx in pure longitudinal slip (α = 0), where the combined-slip weighting Gxα is exactly 1:
/// the same number as [`forces`] gives, without the lateral work.
pub(super) fn pure_longitudinal_force(mf: &MagicFormula, op: &Operating) -> f64 {
    let x = condition(mf, op);
    let c = &mf.coefficients;
    let fz0 = c.lfzo * c.fnomin;
    longitudinal(
        mf,
        &x,
        (x.fz - fz0) / fz0,
        pressure_increment(c.nompres, x.pressure),
    )
    .0
}

/// The combined-slip forces at one operating point, with what the moments reuse.
#[inline]
pub(super) fn forces(mf: &MagicFormula, op: &Operating) -> Slip {
    let c = &mf.coefficients;
    let x = condition(mf, op);
    let (fz, kappa, vx) = (x.fz, x.kappa, x.vx);
    let fz0 = c.lfzo * c.fnomin; // (4.E1)
    let dfz = (fz - fz0) / fz0; // (4.E2a)
    let dpi = pressure_increment(c.nompres, x.pressure);
    // tan α is taken here only for α* = tan α; the moments take it otherwise.
    let (alpha_s, gamma_s) = match mf.options.slip_angle {
        SlipAngleMeasure::Angle => (x.alpha, x.gamma),
        SlipAngleMeasure::Tangent => (x.alpha.tan() * sign(vx), x.gamma.sin()), // (4.E3), (4.E4)
    };
    let backwards = if vx < 0.0 { -1.0 } else { 1.0 };

    let (fx0, mux, kxk) = longitudinal(mf, &x, dfz, dpi);

    let lat = lateral(mf, fz, dfz, dpi, alpha_s, gamma_s, x.low_speed);
    let fy0 = match mf.options.slip_angle {
        SlipAngleMeasure::Tangent => lat.fy0 * backwards,
        SlipAngleMeasure::Angle => lat.fy0,
    };

    // Combined slip, longitudinal (4.E50)-(4.E57).
    let exa = (c.rex1 + c.rex2 * dfz).min(1.0);
    let bxa = (c.rbx1 + c.rbx3 * gamma_s * gamma_s) * cos_atan(c.rbx2 * kappa) * c.lxal;
    let gxa = weighting(bxa, c.rcx1, exa, alpha_s + c.rhx1)
        / weighting_at_shift(bxa, c.rcx1, exa, c.rhx1);
    let fx = gxa * fx0;

    // Combined slip, lateral (4.E58)-(4.E67).
    let dvyk =
        lat.muy * fz * (c.rvy1 + c.rvy2 * dfz + c.rvy3 * gamma_s) * cos_atan(c.rvy4 * alpha_s);
    let svyk = if dvyk == 0.0 {
        0.0
    } else {
        dvyk * (c.rvy5 * (c.rvy6 * kappa).atan()).sin() * c.lvyka * x.low_speed
    };
    let shyk = c.rhy1 + c.rhy2 * dfz;
    let eyk = (c.rey1 + c.rey2 * dfz).min(1.0);
    let byk =
        (c.rby1 + c.rby4 * gamma_s * gamma_s) * cos_atan(c.rby2 * (alpha_s - c.rby3)) * c.lyka;
    let gyk =
        weighting(byk, c.rcy1, eyk, kappa + shyk) / weighting_at_shift(byk, c.rcy1, eyk, shyk);
    let fy = gyk * fy0 + svyk;

    Slip {
        x,
        fz0,
        dfz,
        dpi,
        alpha_s,
        gamma_s,
        kxk,
        mux,
        lat,
        gyk,
        svyk,
        fx,
        fy,
    }
}

pub(super) fn rolling_radius(mf: &MagicFormula, op: &Operating) -> (f64, f64) {
    let c = &mf.coefficients;
    let fz = op.fz_n.max(0.0);
    let dpi = pressure_increment(c.nompres, op.pressure_pa.unwrap_or(c.inflpres));
    let cz = c.vertical_stiffness * (1.0 + c.pfz1 * dpi);
    let r0 = c.unloaded_radius;
    let compression = if cz > 0.0 {
        (c.fnomin / cz) * (c.dreff * (c.breff * fz / c.fnomin).atan() + c.freff * fz / c.fnomin)
    } else {
        0.0
    };
    let mut re = r0 * 0.965;
    let mut omega = 0.0;
    for _ in 0..20 {
        let previous = re;
        omega = op.vx_mps * (1.0 + op.kappa) / re;
        re = r0 * (c.q_re0 + c.q_v1 * (omega * r0 / c.longvl).powi(2)) - compression;
        if (re - previous).abs() < 1e-9 {
            break;
        }
    }
    (re, omega)
}
