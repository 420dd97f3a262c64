//! The physical range of each grid column. A value outside it is refused with its line, so
//! that no model is asked for forces where its equations overflow (κ = 1e300) or mean nothing
//! (a wheel at 1e300 m/s).

use std::f64::consts::FRAC_PI_2;

use crate::text::short_number;

/// One column's range, inclusive, and how messages write it.
pub struct Limit {
    pub column: &'static str,
    pub min: f64,
    pub max: f64,
    pub allowed: &'static str,
}

/// Every column's range (README, "tyre eval").
pub const LIMITS: [Limit; 6] = [
    Limit {
        column: "Fz_N",
        min: -1e5,
        max: 1e5,
        allowed: "-1e5..=1e5 N (100 kN; zero or less is off the ground)",
    },
    Limit {
        column: "kappa",
        min: -1.5,
        max: 1.5,
        allowed: "-1.5..=1.5",
    },
    Limit {
        column: "alpha_rad",
        min: -FRAC_PI_2,
        max: FRAC_PI_2,
        allowed: "-π/2..=π/2 rad",
    },
    Limit {
        column: "gamma_rad",
        min: -0.5,
        max: 0.5,
        allowed: "-0.5..=0.5 rad",
    },
    Limit {
        column: "Vx_mps",
        min: -200.0,
        max: 200.0,
        allowed: "-200..=200 m/s",
    },
    Limit {
        column: "P_Pa",
        min: 1e4,
        max: 1e6,
        allowed: "1e4..=1e6 Pa (0.1 to 10 bar; or empty for the model's own)",
    },
];

/// What is wrong with a finite `value` of `column`, if it is outside the column's range.
pub fn check(column: &str, value: f64) -> Result<(), String> {
    match LIMITS.iter().find(|l| l.column == column) {
        Some(l) if !(l.min..=l.max).contains(&value) => Err(format!(
            "{} is out of range; allowed {}",
            short_number(value),
            l.allowed
        )),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_outside_a_column_s_range_are_refused() {
        assert!(check("kappa", 1.5).is_ok());
        assert_eq!(
            check("kappa", 1e300).unwrap_err(),
            "1e300 is out of range; allowed -1.5..=1.5"
        );
        assert!(check("alpha_rad", -FRAC_PI_2).is_ok());
        assert!(check("alpha_rad", 1.6).is_err());
        assert!(check("Fz_N", -50.0).is_ok());
        assert!(check("Vx_mps", -1e300).is_err());
        assert!(check("P_Pa", 0.0).is_err());
    }
}
