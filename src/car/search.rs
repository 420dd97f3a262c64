//! The largest acceleration of the quasi-steady car in one direction of the (aₓ, a_y) plane at
//! one speed: the magnitude where the trim's utilisation reaches 1, narrowed between a feasible
//! and an infeasible trim (regula falsi, `numeric::narrow_sign_change`).

use super::trim::{Car, Limiter};
use crate::derived::G;
use crate::numeric::narrow_sign_change;

/// The magnitude is narrowed to this share of itself.
const RELATIVE_TOLERANCE: f64 = 1e-8;
/// No car is looked for beyond this acceleration, m/s².
const LARGEST_MPS2: f64 = 64.0 * G;
/// Steps of the narrowing at most (it takes about six).
const MAX_STEPS: usize = 200;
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
    // The utilisation, less 1, is continuous in |a|: its sign change is the limit.
    let excess = |a: f64| trim(a).limit().1 - 1.0;
    let estimate = rescale(rescale(G));
    let mut lo = (1.0 - BRACKET_SHARE) * estimate;
    let mut f_lo = excess(lo);
    if f_lo > 0.0 {
        (lo, f_lo) = (0.0, standing.limit().1 - 1.0);
    }
    let mut hi = (1.0 + BRACKET_SHARE) * estimate;
    let mut f_hi = excess(hi);
    while f_hi <= 0.0 {
        (lo, f_lo) = (hi, f_hi);
        hi *= 2.0;
        if hi > LARGEST_MPS2 {
            return Err("no limit below 64 g".into());
        }
        f_hi = excess(hi);
    }
    let tolerance = RELATIVE_TOLERANCE * 0.5 * (lo + hi);
    let [lo, hi] = narrow_sign_change(excess, [lo, hi], [f_lo, f_hi], tolerance, MAX_STEPS);
    Ok(Limit {
        magnitude_mps2: lo,
        limited_by: trim(hi).limit().0,
    })
}
