//! The car's own limit searches the lap reads: the largest longitudinal acceleration the tyres
//! leave at a given lateral acceleration (combined use, from the trim of the quasi-steady car,
//! not a friction square), and the fastest steady speed on a curvature.

use crate::car::Car;
use crate::car::trim::AtSpeed;
use crate::derived::G;
use crate::numeric::last_non_positive;

/// The acceleration is narrowed to this, m/s².
const TOLERANCE_MPS2: f64 = 1e-7;
/// No car is looked for beyond this acceleration, m/s².
const LARGEST_MPS2: f64 = 64.0 * G;
/// Steps of the search at most (it takes about ten).
const MAX_STEPS: usize = 200;
/// The speed is narrowed to this, m/s.
const SPEED_TOLERANCE_MPS: f64 = 1e-9;

/// How far beyond their limit the tyres are at (aₓ, a_y): the trim's grip utilisation less
/// one (the more utilised gripping axle; the powertrain only while a driven axle spins and
/// the other's share of the drive is all more drive gives, otherwise left to the caller).
fn tyre_excess(at: &AtSpeed, ax_mps2: f64, ay_mps2: f64) -> f64 {
    at.trim(ax_mps2, ay_mps2).grip_utilisation() - 1.0
}

/// The largest |aₓ| (`sign` 1 driving, −1 braking) the tyres give at `ay_mps2` at the speed
/// of `at`, m/s², by regula falsi (Illinois) on the axles' utilisation, falling back to
/// bisection where that does not shrink the bracket; 0 when even aₓ = 0 is beyond the tyres.
pub fn tyre_limited_ax(at: &AtSpeed, ay_mps2: f64, sign: f64) -> f64 {
    let excess = |a: f64| tyre_excess(at, sign * a, ay_mps2);
    let (mut lo, mut f_lo) = (0.0, excess(0.0));
    if f_lo.is_nan() || f_lo > 0.0 {
        return 0.0;
    }
    let (mut hi, mut f_hi) = (G, excess(G));
    while f_hi <= 0.0 {
        (lo, f_lo) = (hi, f_hi);
        hi *= 2.0;
        if hi > LARGEST_MPS2 {
            return lo;
        }
        f_hi = excess(hi);
    }
    last_non_positive(excess, [lo, hi], [f_lo, f_hi], TOLERANCE_MPS2, MAX_STEPS)
}

/// The fastest speed the car holds steadily on a straight: its top speed, or, when its tyres
/// cannot give the drive that holds drag and rolling resistance that fast (a driven axle
/// lifted by aero lift, say), the fastest speed they can, by bisection; `None` when it cannot
/// even stand.
pub fn held_top_speed_mps(car: &Car) -> Option<f64> {
    let holds = |v: f64| car.trim(v, 0.0, 0.0).feasible();
    let top = car.top_speed_mps();
    if !top.is_finite() || !holds(0.0) {
        return None;
    }
    if holds(top) {
        return Some(top);
    }
    let (mut lo, mut hi) = (0.0, top);
    while hi - lo > SPEED_TOLERANCE_MPS {
        let mid = 0.5 * (lo + hi);
        if holds(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}

/// The fastest steady speed (aₓ = 0, the drive force holding drag and rolling resistance)
/// on the curvature `curvature_per_m`, by bisection between a speed the car holds and the
/// top speed `top`, as the skidpad is found; `top` when the car holds it there.
pub fn steady_speed_mps(car: &Car, curvature_per_m: f64, top: f64) -> f64 {
    let feasible = |v: f64| car.trim(v, 0.0, v * v * curvature_per_m).feasible();
    if feasible(top) {
        return top;
    }
    let (mut lo, mut hi) = (0.0, top);
    while hi - lo > SPEED_TOLERANCE_MPS {
        let mid = 0.5 * (lo + hi);
        if feasible(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}
