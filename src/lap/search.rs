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
/// The first bracket of the second stage of [`tyre_limited_ax`], m/s²: a spinning axle's
/// share moved to the other axle adds a tenth of a g or so.
const SPINNING_STEP_MPS2: f64 = 0.05 * G;
/// The speed is narrowed to this, m/s.
const SPEED_TOLERANCE_MPS: f64 = 1e-9;

/// The largest |aₓ| (`sign` 1 driving, −1 braking) the tyres give at `ay_mps2` at the speed
/// of `at`, m/s² (0 when even aₓ = 0 is beyond them), in two stages. First with each axle held
/// to its share of the force ([`AtSpeed::split`]), to where the more utilised axle reaches its
/// limit. Driving, an over-asked driven axle may then spin while the other takes more of the
/// rising drive ([`AtSpeed::trim`]), held to the powertrain's drive (the trim's grip
/// utilisation); the second stage carries on from there. Each stage's utilisation is
/// continuous in aₓ, so each is found by [`largest_within`].
pub fn tyre_limited_ax(at: &AtSpeed, ay_mps2: f64, sign: f64) -> f64 {
    if sign < 0.0 {
        // Braking shares the force by the brake balance (no axle spins), but near aₓ = 0 the
        // drive against drag and rolling resistance is still shared as the trim shares it.
        let braking = |a: f64| at.trim(-a, ay_mps2).grip_utilisation() - 1.0;
        return largest_within(braking, 0.0, G);
    }
    let split = |a: f64| {
        let trim = at.split(a, ay_mps2);
        trim.axle_utilisation[0].max(trim.axle_utilisation[1]) - 1.0
    };
    let at_split_limit = largest_within(split, 0.0, G);
    let beyond = at_split_limit + 2.0 * TOLERANCE_MPS2;
    let past = at.trim(beyond, ay_mps2);
    // A utilisation that is not a number holds nothing.
    let holds = past.grip_utilisation() <= 1.0;
    if past.spinning.is_none() || !holds {
        return at_split_limit;
    }
    largest_within(
        |a| at.trim(a, ay_mps2).grip_utilisation() - 1.0,
        beyond,
        SPINNING_STEP_MPS2,
    )
}

/// The largest a ≥ `from` with `excess`(a) ≤ 0, `from` if even that is beyond (or not a
/// number): brackets doubling from `first_step` beyond `from`, then regula falsi (Illinois),
/// falling back to bisection where that does not shrink the bracket.
fn largest_within(excess: impl Fn(f64) -> f64, from: f64, first_step: f64) -> f64 {
    let (mut lo, mut f_lo) = (from, excess(from));
    if f_lo.is_nan() || f_lo > 0.0 {
        return from;
    }
    let mut step = first_step;
    let (mut hi, mut f_hi) = (from + step, excess(from + step));
    while f_hi <= 0.0 {
        (lo, f_lo) = (hi, f_hi);
        step *= 2.0;
        hi = from + step;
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
