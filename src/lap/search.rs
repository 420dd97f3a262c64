//! The car's own limit searches the lap reads: the largest longitudinal acceleration the tyres
//! leave at a given lateral acceleration (combined use, from the trim of the quasi-steady car,
//! not a friction square), and the fastest steady speed on a curvature.

use crate::car::Car;
use crate::car::trim::AtSpeed;
use crate::derived::G;
use crate::numeric::narrow_sign_change;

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

/// Where a search's answer is looked for first, foretold from the searches before it (the
/// levels of a_y below, in the lap envelope): the bracket is placed about `at`, `within` wide
/// on the side the excess there says, and doubled until it holds the limit. The answer is the
/// search's wherever it starts (to its tolerance); a good foretelling spares the trims that
/// place the bracket from nothing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Foretold {
    pub at: f64,
    pub within: f64,
}

/// What [`tyre_limited_stages`] found: the first stage's limit (each axle held to its share)
/// and, driving with an axle spinning past it, the second stage's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stages {
    pub split: f64,
    pub spinning: Option<f64>,
}

impl Stages {
    /// The tyre-limited |aₓ|, m/s².
    pub fn ax(self) -> f64 {
        self.spinning.unwrap_or(self.split)
    }
}

/// The largest |aₓ| (`sign` 1 driving, −1 braking) the tyres give at `ay_mps2` at the speed
/// of `at`, m/s² (0 when even aₓ = 0 is beyond them): [`tyre_limited_stages`] searched from
/// nothing.
pub fn tyre_limited_ax(at: &AtSpeed, ay_mps2: f64, sign: f64) -> f64 {
    tyre_limited_stages(at, ay_mps2, sign, [None, None]).ax()
}

/// The largest |aₓ| (`sign` 1 driving, −1 braking) the tyres give at `ay_mps2` at the speed
/// of `at` (0 when even aₓ = 0 is beyond them), in two stages, each searched from where
/// `foretold` says (none: from nothing). First with each axle held to its share of the force
/// ([`AtSpeed::split`]), to where the more utilised axle reaches its limit. Driving, an
/// over-asked driven axle may then spin while the other takes more of the rising drive
/// ([`AtSpeed::trim`]), held to the powertrain's drive (the trim's grip utilisation); the
/// second stage carries on from there. Each stage's utilisation is continuous in aₓ, so each
/// is found by [`largest_within`].
pub fn tyre_limited_stages(
    at: &AtSpeed,
    ay_mps2: f64,
    sign: f64,
    foretold: [Option<Foretold>; 2],
) -> Stages {
    let only = |split: f64| Stages {
        split,
        spinning: None,
    };
    if sign < 0.0 {
        // Braking shares the force by the brake balance (no axle spins), but near aₓ = 0 the
        // drive against drag and rolling resistance is still shared as the trim shares it.
        let braking = |a: f64| at.trim(-a, ay_mps2).grip_utilisation() - 1.0;
        return only(largest_within(braking, 0.0, G, foretold[0]));
    }
    let split = |a: f64| {
        let trim = at.split(a, ay_mps2);
        trim.axle_utilisation[0].max(trim.axle_utilisation[1]) - 1.0
    };
    let at_split_limit = largest_within(split, 0.0, G, foretold[0]);
    let just_past = at_split_limit + 2.0 * TOLERANCE_MPS2;
    let past = at.trim(just_past, ay_mps2);
    // A utilisation that is not a number holds nothing.
    let holds = past.grip_utilisation() <= 1.0;
    if past.spinning.is_none() || !holds {
        return only(at_split_limit);
    }
    let spinning = largest_within(
        |a| at.trim(a, ay_mps2).grip_utilisation() - 1.0,
        just_past,
        SPINNING_STEP_MPS2,
        foretold[1],
    );
    Stages {
        split: at_split_limit,
        spinning: Some(spinning),
    }
}

/// Whether an excess says the point is beyond the limit (a value that is not a number holds
/// nothing).
fn beyond(excess: f64) -> bool {
    excess.is_nan() || excess > 0.0
}

/// The largest a ≥ `from` with `excess`(a) ≤ 0, `from` if even that is beyond (or not a
/// number): the bracket placed about `foretold` when it lies beyond `from` ([`Foretold`]),
/// otherwise doubling from `first_step` beyond `from`; then regula falsi (Illinois), falling
/// back to bisection where that does not shrink the bracket.
fn largest_within(
    excess: impl Fn(f64) -> f64,
    from: f64,
    first_step: f64,
    foretold: Option<Foretold>,
) -> f64 {
    let bracket = match foretold {
        Some(f) if f.at > from && f.within > 0.0 => bracket_about(&excess, from, f),
        _ => bracket_from(&excess, from, first_step),
    };
    match bracket {
        Ok(([lo, hi], [f_lo, f_hi])) => {
            narrow_sign_change(excess, [lo, hi], [f_lo, f_hi], TOLERANCE_MPS2, MAX_STEPS)[0]
        }
        Err(found) => found,
    }
}

/// A bracket ([lo, hi], [excess(lo) ≤ 0, excess(hi) beyond]) of the limit, or the answer
/// itself (`from` beyond already, or nothing beyond up to the largest acceleration).
type Bracket = Result<([f64; 2], [f64; 2]), f64>;

/// The bracket doubling from `first_step` beyond `from`.
fn bracket_from(excess: &impl Fn(f64) -> f64, from: f64, first_step: f64) -> Bracket {
    let (mut lo, mut f_lo) = (from, excess(from));
    if beyond(f_lo) {
        return Err(from);
    }
    let mut step = first_step;
    let (mut hi, mut f_hi) = (from + step, excess(from + step));
    while !beyond(f_hi) {
        (lo, f_lo) = (hi, f_hi);
        step *= 2.0;
        hi = from + step;
        if hi > LARGEST_MPS2 {
            return Err(lo);
        }
        f_hi = excess(hi);
    }
    Ok(([lo, hi], [f_lo, f_hi]))
}

/// [`bracket_from`] placed about `foretold.at` (beyond `from`): towards the limit from there,
/// `foretold.within` first and doubling, down to `from` at most.
fn bracket_about(excess: &impl Fn(f64) -> f64, from: f64, foretold: Foretold) -> Bracket {
    let (at, f_at) = (foretold.at, excess(foretold.at));
    let mut step = foretold.within;
    if beyond(f_at) {
        let (mut hi, mut f_hi) = (at, f_at);
        loop {
            let lo = at - step;
            if lo <= from {
                let f_from = excess(from);
                return if beyond(f_from) {
                    Err(from)
                } else {
                    Ok(([from, hi], [f_from, f_hi]))
                };
            }
            let f_lo = excess(lo);
            if !beyond(f_lo) {
                return Ok(([lo, hi], [f_lo, f_hi]));
            }
            (hi, f_hi) = (lo, f_lo);
            step *= 2.0;
        }
    }
    let (mut lo, mut f_lo) = (at, f_at);
    loop {
        let hi = at + step;
        if hi > LARGEST_MPS2 {
            return Err(lo);
        }
        let f_hi = excess(hi);
        if beyond(f_hi) {
            return Ok(([lo, hi], [f_lo, f_hi]));
        }
        (lo, f_lo) = (hi, f_hi);
        step *= 2.0;
    }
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
