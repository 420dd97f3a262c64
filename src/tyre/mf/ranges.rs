//! The physical ranges a property file's values must lie in, checked at load so that a file
//! no tyre could have (a typing slip, metre values under `LENGTH = 'mm'`, a coefficient of
//! 1e300) is refused with its line and key instead of making the analyses run for minutes or
//! ask for more memory than the machine has. Values are compared in SI units, after `[UNITS]`.
//!
//! * UNLOADED_RADIUS from 0.05 to 2 m (a kart's to a tractor's), FNOMIN from 10 N to 1 MN;
//! * WIDTH from 0 to 2 m, RIM_RADIUS 0 or more and below UNLOADED_RADIUS;
//! * VERTICAL_STIFFNESS, LONGITUDINAL_STIFFNESS and LATERAL_STIFFNESS, when the file gives
//!   them, from 1e3 to 1e8 N/m (a bicycle tyre is about 1e4, a truck tyre about 1e6); VERTICAL_DAMPING 0
//!   or more;
//! * PKY2 not 0: it divides the load in the cornering stiffness;
//! * the derived slip stiffnesses rather than each coefficient: |Kxκ| and |Kyα| at 0.5, 1 and
//!   2 × FNOMIN (nominal pressure, no camber) finite and at most [`MAX_STIFFNESS_PER_LOAD`]
//!   times the load (fitted tyres have 10 to 60). The key named is the first of the
//!   coefficients that enter the stiffness whose standard default brings it back into range,
//!   else the leading one (PKX1, PKY1).

use super::coefficients::{Coefficients, Default, TABLE};
use super::{MagicFormula, MfError};
use crate::tyre::Operating;
use crate::tyre::tir::PropertyFile;

/// Largest |Kxκ|/Fz (per unit slip) and |Kyα|/Fz (per rad) a file may give.
pub const MAX_STIFFNESS_PER_LOAD: f64 = 500.0;
/// The loads the slip stiffnesses are checked at, × FNOMIN.
const LOAD_FACTORS: [f64; 3] = [0.5, 1.0, 2.0];
/// The coefficients that enter Kxκ (4.E15) and Kyα (4.E25) besides FNOMIN (which has its own
/// range), the leading one first: it is blamed when no default restores the stiffness.
const KX_KEYS: &[&str] = &["PKX1", "PKX2", "PKX3", "PPX1", "PPX2", "LKX", "LFZO"];
const KY_KEYS: &[&str] = &[
    "PKY1", "PKY2", "PKY3", "PKY4", "PKY5", "PPY1", "PPY2", "LKY", "LFZO",
];

/// The coefficients' own ranges (before the slip stiffnesses, which need a tyre to evaluate).
pub(super) fn check_physical(file: &PropertyFile, c: &Coefficients) -> Result<(), MfError> {
    let refuse = |key: &'static str, value: f64, must: String| MfError::OutOfRange {
        file: file.origin().to_string(),
        line: file.line_of(key).unwrap_or(0),
        key,
        value,
        must,
    };
    let within = |key, value: f64, low: f64, high: f64, unit: &str| {
        if (low..=high).contains(&value) {
            Ok(())
        } else {
            Err(refuse(key, value, format!("from {low} to {high} {unit}")))
        }
    };
    within("UNLOADED_RADIUS", c.unloaded_radius, 0.05, 2.0, "m")?;
    within("FNOMIN", c.fnomin, 10.0, 1e6, "N")?;
    within("WIDTH", c.width, 0.0, 2.0, "m")?;
    if !(c.rim_radius >= 0.0 && c.rim_radius < c.unloaded_radius) {
        let must = format!(
            "0 or more and below UNLOADED_RADIUS {} m",
            c.unloaded_radius
        );
        return Err(refuse("RIM_RADIUS", c.rim_radius, must));
    }
    for (key, value) in [
        ("VERTICAL_STIFFNESS", c.vertical_stiffness),
        ("LONGITUDINAL_STIFFNESS", c.longitudinal_stiffness),
        ("LATERAL_STIFFNESS", c.lateral_stiffness),
    ] {
        if file.number(key).is_some() && !(1e3..=1e8).contains(&value) {
            return Err(refuse(key, value, "from 1e3 to 1e8 N/m".into()));
        }
    }
    if c.vertical_damping.is_nan() || c.vertical_damping < 0.0 {
        let must = "0 or more".into();
        return Err(refuse("VERTICAL_DAMPING", c.vertical_damping, must));
    }
    if c.pky2 == 0.0 || c.pky2.is_nan() {
        let must = "other than 0 (it divides the load in the cornering stiffness)".into();
        return Err(refuse("PKY2", c.pky2, must));
    }
    Ok(())
}

/// Kxκ and Kyα at the checked loads within [`MAX_STIFFNESS_PER_LOAD`]·Fz.
pub(super) fn check_stiffnesses(file: &PropertyFile, mf: &MagicFormula) -> Result<(), MfError> {
    for (name, keys, stiffness) in [
        (
            "slip stiffness Kxκ",
            KX_KEYS,
            kxk as fn(&MagicFormula, f64) -> f64,
        ),
        ("cornering stiffness Kyα", KY_KEYS, kya),
    ] {
        let Some((fz, value)) = out_of_range(mf, stiffness) else {
            continue;
        };
        let key = culprit(file, mf, keys, stiffness);
        return Err(MfError::OutOfRange {
            file: file.origin().to_string(),
            line: file.line_of(key).unwrap_or(0),
            key,
            value: file.number(key).unwrap_or(f64::NAN),
            must: format!(
                "such that the {name} stays within {MAX_STIFFNESS_PER_LOAD} × the load at 0.5 \
                 to 2 × FNOMIN (it is {value:.3e} at {fz:.0} N)"
            ),
        });
    }
    Ok(())
}

/// The first checked load (N) where `stiffness` is not finite or too large, with its value.
fn out_of_range(mf: &MagicFormula, stiffness: fn(&MagicFormula, f64) -> f64) -> Option<(f64, f64)> {
    LOAD_FACTORS
        .iter()
        .map(|f| f * mf.coefficients.fnomin)
        .map(|fz| (fz, stiffness(mf, fz)))
        .find(|(fz, k)| k.is_nan() || k.abs() > MAX_STIFFNESS_PER_LOAD * fz)
}

/// The first of `keys` the file gives whose standard default brings `stiffness` back into
/// range, else the first of them the file gives (the leading coefficient).
fn culprit(
    file: &PropertyFile,
    mf: &MagicFormula,
    keys: &[&'static str],
    stiffness: fn(&MagicFormula, f64) -> f64,
) -> &'static str {
    let given: Vec<&'static str> = keys
        .iter()
        .copied()
        .filter(|k| file.number(k).is_some())
        .collect();
    let restores = |key: &str| {
        let Some((_, Default::Value(value))) = TABLE.iter().find(|(k, _)| *k == key) else {
            return false;
        };
        let restored = MagicFormula {
            coefficients: mf.coefficients.with(key, *value),
            ..mf.clone()
        };
        out_of_range(&restored, stiffness).is_none()
    };
    let first_given = given.first().copied().unwrap_or(keys[0]);
    given
        .into_iter()
        .find(|key| restores(key))
        .unwrap_or(first_given)
}

/// Free rolling at load `fz_n`, the file's LONGVL, nominal pressure, no camber.
fn free_rolling(mf: &MagicFormula, fz_n: f64) -> Operating {
    Operating {
        fz_n,
        kappa: 0.0,
        alpha_rad: 0.0,
        gamma_rad: 0.0,
        vx_mps: mf.coefficients.longvl,
        pressure_pa: None,
    }
}

fn kxk(mf: &MagicFormula, fz_n: f64) -> f64 {
    mf.evaluate(&free_rolling(mf, fz_n)).kxk_n
}

fn kya(mf: &MagicFormula, fz_n: f64) -> f64 {
    mf.evaluate(&free_rolling(mf, fz_n)).kya_n_per_rad
}
