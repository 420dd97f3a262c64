//! The skidpad (FS rules D5): the car at its steady-state limit on the circle of
//! `events.skidpad_radius_m`, a_y = v²/R at aₓ = 0 with the drive force holding the speed
//! against drag and rolling resistance. The timed lap is one full circle, 2πR/v; the FS time
//! is the mean of the left and the right lap (equal: the car is its own mirror image).

use std::f64::consts::TAU;

use super::trim::{Car, Limiter};

/// The speed is narrowed to this, m/s.
const SPEED_TOLERANCE_MPS: f64 = 1e-9;
/// The search starts from this speed, m/s, which every car holds on any FS radius.
const CRAWL_MPS: f64 = 0.5;

/// One direction round the circle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lap {
    pub speed_mps: f64,
    /// a_y = v²/R, m/s² (positive).
    pub lateral_mps2: f64,
    pub time_s: f64,
    pub limited_by: Limiter,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Skidpad {
    pub radius_m: f64,
    pub left: Lap,
    pub right: Lap,
}

impl Skidpad {
    /// Both laps on the circle of `radius_m`, or why there is none.
    pub fn of(car: &Car, radius_m: f64) -> Result<Skidpad, String> {
        // The car is its own mirror image (`car::trim`): the right lap is the left's.
        let left = lap(car, radius_m)?;
        Ok(Skidpad {
            radius_m,
            left,
            right: left,
        })
    }

    /// The FS skidpad time: the mean of the left and the right lap, s.
    pub fn time_s(&self) -> f64 {
        0.5 * (self.left.time_s + self.right.time_s)
    }
}

/// The fastest steady lap turning left.
fn lap(car: &Car, radius_m: f64) -> Result<Lap, String> {
    let trim = |v: f64| car.trim(v, 0.0, v * v / radius_m);
    if !trim(CRAWL_MPS).feasible() {
        return Err(format!("the car cannot hold {CRAWL_MPS} m/s on the circle"));
    }
    let top = car.top_speed_mps();
    let (mut lo, mut hi) = (CRAWL_MPS, top);
    let limited_by = if trim(top).feasible() {
        lo = top;
        Limiter::Powertrain
    } else {
        while hi - lo > SPEED_TOLERANCE_MPS {
            let mid = 0.5 * (lo + hi);
            if trim(mid).feasible() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        trim(hi).limit().0
    };
    Ok(Lap {
        speed_mps: lo,
        lateral_mps2: lo * lo / radius_m,
        time_s: TAU * radius_m / lo,
        limited_by,
    })
}
