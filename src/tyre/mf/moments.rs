//! The moments of the Magic Formula: aligning moment Mz (4.E31)-(4.E49) and combined slip
//! (4.E71)-(4.E78) with the 2010 paper's (A54)-(A60), overturning moment Mx (TNO form) and
//! rolling-resistance moment My.

use std::f64::consts::PI;

use super::equations::{Conditioned, EPSILON, Slip, cos_atan, lateral, sign, weighting};
use super::{Equations, Evaluation, MagicFormula, RollingMomentForm, SlipAngleMeasure};

/// Forces and all moments from the combined-slip forces `f`.
pub(super) fn evaluate(mf: &MagicFormula, f: &Slip) -> Evaluation {
    let c = &mf.coefficients;
    let &Slip {
        ref x,
        fz0,
        dfz,
        dpi,
        alpha_s,
        gamma_s,
        kxk,
        mux,
        ref lat,
        gyk,
        svyk,
        fx,
        fy,
    } = f;
    let (fz, kappa, vx) = (x.fz, x.kappa, x.vx);
    let angle = mf.options.slip_angle == SlipAngleMeasure::Angle;
    // tan α (α* = tan α·sgn Vx already is it), cos α* and cos α' = Vcx/Vc' (4.E6), with
    // Vcy = Vsy = tan α·|Vcx|.
    let tan_alpha = if angle {
        x.alpha.tan()
    } else {
        alpha_s * sign(vx)
    };
    let cos_alpha_s = if angle {
        cos_atan(tan_alpha)
    } else {
        alpha_s.cos()
    };
    let vc = (vx * vx + (tan_alpha * vx).powi(2)).sqrt();
    let cos_alpha_prime = (vx / (vc + EPSILON)).clamp(-1.0, 1.0);
    // tan of α* + a shift, reusing tan α where that is exact.
    let tan_shifted = |shift: f64| {
        if angle && shift == 0.0 {
            tan_alpha
        } else {
            (alpha_s + shift).tan()
        }
    };
    // Aligning moment (4.E31)-(4.E49) and combined (4.E71)-(4.E78), paper (A54)-(A60).
    let r0 = c.unloaded_radius;
    let fz_m = x.fz_moment;
    let kya_prime = lat.kya + EPSILON * sign(lat.kya); // (4.E39)
    let shf = lat.shy + lat.svy / kya_prime; // (4.E38)
    let sht = c.qhz1 + c.qhz2 * dfz + (c.qhz3 + c.qhz4 * dfz) * gamma_s; // (4.E35)
    let (alpha_r, alpha_t) = (alpha_s + shf, alpha_s + sht); // (4.E37), (4.E34)
    let g = x.gamma;
    let bt = (c.qbz1 + c.qbz2 * dfz + c.qbz3 * dfz * dfz)
        * (1.0 + c.qbz4 * g + c.qbz5 * g.abs())
        * c.lky
        / c.lmuy; // (A58)
    let ct = c.qcz1; // (4.E41)
    let dt = (c.qdz1 + c.qdz2 * dfz)
        * (1.0 - c.ppz1 * dpi)
        * (1.0 + c.qdz3 * g + c.qdz4 * g * g)
        * fz_m
        * (r0 / fz0)
        * c.ltr; // (A60)
    let et = ((c.qez1 + c.qez2 * dfz + c.qez3 * dfz * dfz)
        * (1.0 + curvature_slope(c.qez4 + c.qez5 * gamma_s, bt * ct * alpha_t)))
    .min(1.0); // (4.E44)
    let br = c.qbz9 * c.lky / c.lmuy + c.qbz10 * lat.by * lat.cy; // (4.E45)
    let dr = fz_m
        * r0
        * ((c.qdz6 + c.qdz7 * dfz) * c.lres
            + ((c.qdz8 + c.qdz9 * dfz) * (1.0 + c.ppz2 * dpi)
                + (c.qdz10 + c.qdz11 * dfz) * gamma_s.abs())
                * gamma_s
                * c.lkzc)
        * c.lmuy
        * sign(vx)
        * cos_alpha_s; // (4.E47)
    let slip_ratio_term = (kxk / kya_prime).powi(2) * kappa * kappa;
    let equivalent =
        |tan: f64, angle: f64| (tan * tan + slip_ratio_term).sqrt().atan() * sign(angle);
    let alpha_r_eq = equivalent(tan_shifted(shf), alpha_r); // (A54)
    let alpha_t_eq = if sht == shf {
        alpha_r_eq
    } else {
        equivalent(tan_shifted(sht), alpha_t)
    }; // (A55)
    let s = r0 * (c.ssz1 + c.ssz2 * (fy / c.fnomin) + (c.ssz3 + c.ssz4 * dfz) * g) * c.ls; // (A56)
    let mzr = if dr == 0.0 {
        0.0
    } else {
        dr * cos_atan(br * alpha_r_eq) * x.low_speed
    }; // (4.E75), Cr = 1
    let trail = dt * weighting(bt, ct, et, alpha_t_eq) * cos_alpha_prime * c.lfzo * x.low_speed; // (4.E73)
    let mz = match mf.equations {
        Equations::Mf52 => -trail * (fy - svyk) + mzr + s * fx,
        Equations::Mf61 => {
            // Fy' is the combined Fy at γ = 0 (4.E74), without the low-speed reduction of the
            // shifts and, with α* = tan α, turned for Vx < 0 like Fy0 (as MFeval).
            let upright = if gamma_s == 0.0 && x.low_speed == 1.0 {
                lat.fy0
            } else {
                lateral(mf, fz, dfz, dpi, alpha_s, 0.0, 1.0).fy0
            };
            let fy0_upright = if angle { upright } else { upright * sign(vx) };
            -trail * gyk * fy0_upright + mzr + s * fx // (4.E71), (4.E72)
        }
    };

    Evaluation {
        fx_n: fx,
        fy_n: fy,
        mz_nm: mz,
        mx_nm: overturning_moment(mf, fz, g, dpi, fy),
        my_nm: rolling_moment(mf, x, fx),
        kxk_n: kxk,
        kya_n_per_rad: lat.kya,
        mux,
        muy: lat.muy,
        trail_m: trail,
        mzr_nm: mzr,
    }
}

/// Overturning moment Mx, TNO equation manual form (2010 paper (49)).
fn overturning_moment(mf: &MagicFormula, fz: f64, gamma: f64, dpi: f64, fy: f64) -> f64 {
    let c = &mf.coefficients;
    let fz = if fz < c.fzmin {
        fz * (fz / c.fzmin).powi(2)
    } else {
        fz
    };
    let (fz_n, fy_n) = (fz / c.fnomin, fy / c.fnomin);
    // The trigonometric terms are skipped when their coefficient is zero (they add nothing).
    let sine_term = if c.qsx4 == 0.0 {
        0.0
    } else {
        c.qsx4
            * (c.qsx5 * (c.qsx6 * fz_n).powi(2).atan()).cos()
            * (c.qsx7 * gamma + c.qsx8 * (c.qsx9 * fy_n).atan()).sin()
    };
    let camber_term = if c.qsx10 == 0.0 {
        0.0
    } else {
        c.qsx10 * (c.qsx11 * fz_n).atan() * gamma
    };
    c.unloaded_radius
        * fz
        * c.lmx
        * (c.qsx1 * c.lvmx - c.qsx2 * gamma * (1.0 + c.ppmx1 * dpi)
            + c.qsx3 * fy_n
            + sine_term
            + camber_term)
        + c.unloaded_radius
            * c.lmx
            * (fy * (c.qsx13 + c.qsx14 * gamma.abs()) - fz * c.qsx12 * gamma * gamma.abs())
}

/// x^p, without `powf` for the common exponents 0 and 1 and the base 1.
fn power(x: f64, p: f64) -> f64 {
    if p == 1.0 {
        x
    } else if p == 0.0 || x == 1.0 {
        1.0
    } else {
        x.powf(p)
    }
}

/// Rolling-resistance moment My: 2010 paper (A48) or book (4.E70) for MF 6.x, the MF-Tyre
/// manual form for MF 5.2; negative when rolling forward, faded out near standstill.
fn rolling_moment(mf: &MagicFormula, x: &Conditioned, fx: f64) -> f64 {
    let c = &mf.coefficients;
    if x.vx == 0.0 {
        return 0.0;
    }
    let fz = if x.fz_unclipped < c.fzmin {
        x.fz_unclipped * (x.fz_unclipped / c.fzmin)
    } else {
        x.fz_unclipped
    };
    let speed = x.vx / c.longvl;
    let base = c.qsy1 + c.qsy2 * (fx / c.fnomin) + c.qsy3 * speed.abs() + c.qsy4 * speed.powi(4);
    let r0 = c.unloaded_radius;
    let mut my = match mf.equations {
        Equations::Mf52 => -r0 * fz * c.lmy * base,
        Equations::Mf61 => {
            let pressure_ratio = if c.nompres > 0.0 {
                x.pressure / c.nompres
            } else {
                1.0
            };
            let bracket = base + (c.qsy5 + c.qsy6 * fz / c.fnomin) * x.gamma * x.gamma;
            let load_pressure = power(fz / c.fnomin, c.qsy7) * power(pressure_ratio, c.qsy8);
            let lead = match mf.options.rolling_moment {
                RollingMomentForm::Paper => c.fnomin,
                RollingMomentForm::Book => fz,
            };
            -r0 * lead * c.lmy * bracket * load_pressure
        }
    };
    if x.vx < 0.0 {
        my = -my;
    }
    // Near standstill My fades with the slip ratio between a locked and a free-rolling wheel.
    let high = c.vxlow / x.vx.abs() - 1.0;
    let low = -1.0 - c.vxlow - high;
    let kappa = x.kappa_given;
    if (low..=high).contains(&kappa) {
        my *= ((PI / 2.0) * (kappa + 1.0) / (high + 1.0)).sin();
    } else if kappa < low {
        my = -my;
    }
    my
}

/// (2/π)·atan(x)·k, without the arctangent when k is zero.
fn curvature_slope(k: f64, x: f64) -> f64 {
    if k == 0.0 {
        0.0
    } else {
        k * (2.0 / PI) * x.atan()
    }
}
