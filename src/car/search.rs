//! The largest acceleration of the quasi-steady car in one direction of the (aₓ, a_y) plane at
//! one speed: bisection on the magnitude between a feasible and an infeasible trim.

use super::trim::{Car, Limiter};
use crate::derived::G;

/// The magnitude is narrowed to this share of itself.
const RELATIVE_TOLERANCE: f64 = 1e-6;
/// No car is looked for beyond this acceleration, m/s².
const LARGEST_MPS2: f64 = 64.0 * G;
/// The first bracket is this share either side of the estimate.
const BRACKET_SHARE: f64 = 0.01;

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
    let at = car.at_speed(v_mps);
    let trim = |a: f64| at.trim(a * cos, a * sin);
    let standing = trim(0.0);
    if !standing.feasible() {
        return Err(format!(
            "the car cannot hold {v_mps:.3} m/s steadily ({} at its limit)",
            standing.limit().0.name()
        ));
    }
    // The utilisation grows about in proportion to |a|: two trims (at 1 g, then at its
    // estimate) place the bracket, which is then checked and widened until it holds the limit.
    let rescale = |a: f64| {
        let utilisation = trim(a).limit().1;
        if utilisation.is_finite() && utilisation > 0.0 {
            (a / utilisation).min(LARGEST_MPS2)
        } else {
            a
        }
    };
    let estimate = rescale(rescale(G));
    let mut lo = (1.0 - BRACKET_SHARE) * estimate;
    if !trim(lo).feasible() {
        lo = 0.0;
    }
    let mut hi = (1.0 + BRACKET_SHARE) * estimate;
    while trim(hi).feasible() {
        lo = hi;
        hi *= 2.0;
        if hi > LARGEST_MPS2 {
            return Err("no limit below 64 g".into());
        }
    }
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
