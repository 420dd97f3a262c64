//! The largest acceleration of the quasi-steady car in one direction of the (aₓ, a_y) plane at
//! one speed: bisection on the magnitude between a feasible and an infeasible trim.

use super::trim::{Car, Limiter};
use crate::derived::G;

/// The magnitude is narrowed to this share of itself.
const RELATIVE_TOLERANCE: f64 = 1e-7;
/// No car is looked for beyond this acceleration, m/s².
const LARGEST_MPS2: f64 = 64.0 * G;

/// The car at its limit in one direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit {
    /// The largest acceleration magnitude that every axle and the powertrain can give, m/s².
    pub magnitude_mps2: f64,
    /// What runs out first just beyond it.
    pub limited_by: Limiter,
}

/// The largest |a| with (aₓ, a_y) = |a|·(`cos`, `sin`) that the car holds at `v_mps`, or why
/// there is none.
pub fn largest_acceleration(car: &Car, v_mps: f64, cos: f64, sin: f64) -> Result<Limit, String> {
    let trim = |a: f64| car.trim(v_mps, a * cos, a * sin);
    let standing = trim(0.0);
    if !standing.feasible() {
        return Err(format!(
            "the car cannot hold {v_mps:.3} m/s steadily ({} at its limit)",
            standing.limit().0.name()
        ));
    }
    let mut hi = G;
    while trim(hi).feasible() {
        hi *= 2.0;
        if hi > LARGEST_MPS2 {
            return Err("no limit below 64 g".into());
        }
    }
    let mut lo = 0.0;
    while hi - lo > RELATIVE_TOLERANCE * hi {
        let mid = 0.5 * (lo + hi);
        if trim(mid).feasible() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(Limit {
        magnitude_mps2: lo,
        limited_by: trim(hi).limit().0,
    })
}
