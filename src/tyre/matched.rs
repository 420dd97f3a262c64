//! One tyre, four models: Fiala and Brush parameters derived from the axle's
//! reference tyre (its Magic Formula property file, or the simple MF) at one load, so that the
//! models share cornering stiffness, slip stiffness and peak friction and differ only in shape.
//!
//! * Brush: C_Fα = |Kyα|, C_Fκ = Kxκ, μx, μy = the reference's pure-slip peaks / Fz (a brush
//!   reaches μ·Fz exactly at full sliding), a = 3·t0 from the reference's pneumatic trail at
//!   zero slip (brush trail a/3), or √(2·R0·Fz/Cz) from the tyre's deflection when the
//!   reference has no trail.
//! * Fiala: Cα, Cs as above, R1 = R0, R2 = 1.5·t0 (Fiala trail 2·R2/3), kz = the vertical
//!   stiffness, ζ = c/(2√(kz·Fz/g)), Cr = −My/Fz of the reference, Cγ = its camber stiffness
//!   (unused by Fiala), μ1 = |Fx(κ = −1)|/Fz (the locked wheel, Fiala's "100 % slip"), and μ0
//!   solved so that the Fiala lateral peak equals the reference's. Fiala has one friction
//!   coefficient for both directions, so its longitudinal peak differs; the comparison shows it.

use super::brush::Brush;
use super::fiala::Fiala;
use super::peak::peak;
use super::{Operating, Tyre};

/// Largest slip angle and slip ratio over which peaks are sought, rad and −.
pub const ALPHA_RANGE_RAD: f64 = 0.4;
pub const KAPPA_RANGE: f64 = 1.0;

/// What a derivation reads from the reference tyre at one load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    pub fz_n: f64,
    pub slip_stiffness_n: f64,
    pub cornering_stiffness_n_per_rad: f64,
    pub camber_stiffness_n_per_rad: f64,
    pub peak_fx_n: f64,
    pub peak_fy_n: f64,
    pub locked_fx_n: f64,
    /// Pneumatic trail at zero slip, m; `None` when the reference has no aligning moment.
    pub trail_m: Option<f64>,
    pub rolling_resistance_m: f64,
}

/// Tyre data a model curve does not give: size, vertical stiffness and damping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Carcass {
    pub unloaded_radius_m: f64,
    pub vertical_stiffness_n_per_m: f64,
    pub vertical_damping_ns_per_m: f64,
}

/// One derived parameter, for the derivation table.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    pub model: &'static str,
    pub parameter: &'static str,
    pub value: f64,
    pub unit: &'static str,
    pub from: String,
}

/// The derived models and how each parameter was found.
#[derive(Debug, Clone, PartialEq)]
pub struct Matched {
    pub fiala: Fiala,
    pub brush: Brush,
    pub steps: Vec<Step>,
}

/// Measures `tyre` about the free-rolling point `at_rest` (its load, speed and pressure).
/// A tyre's pure-slip stiffnesses and peaks about a free-rolling point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PureSlip {
    pub slip_stiffness_n: f64,
    pub cornering_stiffness_n_per_rad: f64,
    pub kappa_at_peak_fx: f64,
    pub peak_fx_n: f64,
    pub alpha_at_peak_fy_rad: f64,
    pub peak_fy_n: f64,
}

/// Slopes at zero slip (central differences over ±1e-6) and the pure-slip peaks of `tyre`
/// about `at_rest` (its load, camber, speed and pressure).
pub fn pure_slip(tyre: &Tyre, at_rest: &Operating) -> PureSlip {
    let at = |kappa: f64, alpha_rad: f64| {
        tyre.forces(&Operating {
            kappa,
            alpha_rad,
            ..*at_rest
        })
    };
    let h = 1e-6;
    let (kappa_at_peak_fx, peak_fx_n) = peak(|k| at(k, 0.0).fx_n, 0.0, KAPPA_RANGE);
    let (alpha_at_peak_fy_rad, peak_fy_n) = peak(|a| at(0.0, a).fy_n.abs(), 0.0, ALPHA_RANGE_RAD);
    PureSlip {
        slip_stiffness_n: (at(h, 0.0).fx_n - at(-h, 0.0).fx_n) / (2.0 * h),
        cornering_stiffness_n_per_rad: ((at(0.0, h).fy_n - at(0.0, -h).fy_n) / (2.0 * h)).abs(),
        kappa_at_peak_fx,
        peak_fx_n,
        alpha_at_peak_fy_rad,
        peak_fy_n,
    }
}

pub fn reference(tyre: &Tyre, at_rest: &Operating) -> Reference {
    let fz_n = at_rest.fz_n;
    let at = |kappa: f64, alpha_rad: f64, gamma_rad: f64| {
        tyre.forces(&Operating {
            kappa,
            alpha_rad,
            gamma_rad,
            ..*at_rest
        })
    };
    let h = 1e-6;
    let slope = |f: &dyn Fn(f64) -> f64| (f(h) - f(-h)) / (2.0 * h);
    let pure = pure_slip(tyre, at_rest);
    let cornering = pure.cornering_stiffness_n_per_rad;
    let mz_slope = slope(&|a| at(0.0, a, 0.0).mz_nm.unwrap_or(0.0));
    let trail = (mz_slope != 0.0).then(|| mz_slope / cornering);
    Reference {
        fz_n,
        slip_stiffness_n: pure.slip_stiffness_n,
        cornering_stiffness_n_per_rad: cornering,
        camber_stiffness_n_per_rad: slope(&|g| at(0.0, 0.0, g).fy_n).abs(),
        peak_fx_n: pure.peak_fx_n,
        peak_fy_n: pure.peak_fy_n,
        locked_fx_n: at(-1.0, 0.0, 0.0).fx_n.abs(),
        trail_m: trail.filter(|t| t.is_finite() && *t > 0.0),
        rolling_resistance_m: -at(0.0, 0.0, 0.0).my_nm.unwrap_or(0.0) / fz_n,
    }
}

impl Carcass {
    /// Radius, vertical stiffness and damping as a property file gives them.
    pub fn of_file(c: &super::mf::Coefficients) -> Carcass {
        Carcass {
            unloaded_radius_m: c.unloaded_radius,
            vertical_stiffness_n_per_m: c.vertical_stiffness,
            vertical_damping_ns_per_m: c.vertical_damping,
        }
    }
}

/// Fiala and Brush tyres matched to `r`.
pub fn derive(r: &Reference, carcass: &Carcass, source: &str) -> Matched {
    let fz = r.fz_n;
    let mu_x = r.peak_fx_n / fz;
    let mu_y = r.peak_fy_n / fz;
    let (half_length, half_length_from) = match r.trail_m {
        Some(t) => (3.0 * t, format!("3 × trail {:.1} mm of {source}", t * 1e3)),
        None => {
            let a =
                (2.0 * carcass.unloaded_radius_m * fz / carcass.vertical_stiffness_n_per_m).sqrt();
            (a, format!("√(2·R0·Fz/Cz): {source} has no Mz"))
        }
    };
    let brush = Brush {
        half_length_m: half_length,
        slip_stiffness_n: r.slip_stiffness_n,
        cornering_stiffness_n_per_rad: r.cornering_stiffness_n_per_rad,
        mu_x,
        mu_y,
    };
    let mu1 = (r.locked_fx_n / fz).min(mu_y);
    let mass = fz / crate::derived::G;
    let mut fiala = Fiala {
        unloaded_radius_m: carcass.unloaded_radius_m,
        carcass_radius_m: half_length / 2.0,
        vertical_stiffness_n_per_m: carcass.vertical_stiffness_n_per_m,
        vertical_damping_ratio: carcass.vertical_damping_ns_per_m
            / (2.0 * (carcass.vertical_stiffness_n_per_m * mass).sqrt()),
        slip_stiffness_n: r.slip_stiffness_n,
        cornering_stiffness_n_per_rad: r.cornering_stiffness_n_per_rad,
        camber_stiffness_n_per_rad: r.camber_stiffness_n_per_rad,
        rolling_resistance_m: r.rolling_resistance_m,
        mu0: mu_y,
        mu1,
    };
    fiala.mu0 = solve_mu0(&fiala, fz, r.peak_fy_n);
    // Short texts: the derivation view shows two per line at 80 columns.
    let of = |what: &str| format!("{what} of {source}");
    let steps = vec![
        step("Brush", "a", half_length, "m", half_length_from),
        step("Brush", "C_Fκ", r.slip_stiffness_n, "N", of("dFx/dκ")),
        step(
            "Brush",
            "C_Fα",
            r.cornering_stiffness_n_per_rad,
            "N/rad",
            of("|dFy/dα|"),
        ),
        step("Brush", "μx", mu_x, "-", of("peak Fx/Fz")),
        step("Brush", "μy", mu_y, "-", of("peak |Fy|/Fz")),
        step("Fiala", "R1", fiala.unloaded_radius_m, "m", of("R0")),
        step(
            "Fiala",
            "R2",
            fiala.carcass_radius_m,
            "m",
            "a/2: trail 2·R2/3 = a/3".into(),
        ),
        step(
            "Fiala",
            "kz",
            fiala.vertical_stiffness_n_per_m,
            "N/m",
            "tyre vertical stiffness".into(),
        ),
        step(
            "Fiala",
            "ζ",
            fiala.vertical_damping_ratio,
            "-",
            "c/(2·√(kz·Fz/g))".into(),
        ),
        step("Fiala", "Cs", fiala.slip_stiffness_n, "N", "= C_Fκ".into()),
        step(
            "Fiala",
            "Cα",
            fiala.cornering_stiffness_n_per_rad,
            "N/rad",
            "= C_Fα".into(),
        ),
        step(
            "Fiala",
            "Cγ",
            fiala.camber_stiffness_n_per_rad,
            "N/rad",
            of("|dFy/dγ|, unused"),
        ),
        step("Fiala", "Cr", fiala.rolling_resistance_m, "m", of("−My/Fz")),
        step(
            "Fiala",
            "μ0",
            fiala.mu0,
            "-",
            "solved: peak |Fy| as the reference".into(),
        ),
        step("Fiala", "μ1", fiala.mu1, "-", of("locked |Fx|/Fz")),
    ];
    Matched {
        fiala,
        brush,
        steps,
    }
}

fn step(
    model: &'static str,
    parameter: &'static str,
    value: f64,
    unit: &'static str,
    from: String,
) -> Step {
    Step {
        model,
        parameter,
        value,
        unit,
        from,
    }
}

/// The largest pure-slip |Fy| of a Fiala tyre at load `fz`.
pub fn fiala_peak_fy(fiala: &Fiala, fz: f64) -> f64 {
    let op = |a| Operating {
        fz_n: fz,
        kappa: 0.0,
        alpha_rad: a,
        gamma_rad: 0.0,
        vx_mps: 10.0,
        pressure_pa: None,
    };
    peak(|a| fiala.forces(&op(a)).fy_n.abs(), 0.0, ALPHA_RANGE_RAD).1
}

/// μ0 such that the Fiala lateral peak is `target` N (bisection; the peak rises with μ0).
fn solve_mu0(fiala: &Fiala, fz: f64, target: f64) -> f64 {
    let with = |mu0: f64| fiala_peak_fy(&Fiala { mu0, ..*fiala }, fz);
    let (mut lo, mut hi) = (fiala.mu1.max(1e-6), 3.0 * fiala.mu0.max(fiala.mu1) + 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if with(mid) < target {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}
