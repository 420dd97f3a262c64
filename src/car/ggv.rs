//! The g-g-V diagram of the quasi-steady car (Milliken RCVD ch. 18, "g-g diagram"): at speeds
//! from 5 m/s to the top speed, the lateral limit at aₓ = 0 (the smaller of left and right
//! turns), the driving and braking limits at a_y = 0, and the envelope in directions around
//! the (aₓ, a_y) plane.

use std::f64::consts::TAU;

use rayon::prelude::*;

use super::search::{Limit, largest_acceleration};
use super::trim::Car;

/// Speeds of the diagram, from [`LOWEST_SPEED_MPS`] to the top speed.
pub const SPEEDS: usize = 20;
/// Directions of the envelope, uniform from +aₓ (driving) towards +a_y (turning left); a
/// multiple of 4, so that the axes are among them.
pub const DIRECTIONS: usize = 36;
pub const LOWEST_SPEED_MPS: f64 = 5.0;

/// The four figures at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedLimits {
    pub speed_mps: f64,
    /// The largest |a_y| at aₓ = 0, m/s²: the smaller of the left and the right turn.
    pub lateral: Result<Limit, String>,
    /// The largest aₓ at a_y = 0, m/s².
    pub drive: Result<Limit, String>,
    /// The largest deceleration −aₓ at a_y = 0, m/s² (positive).
    pub brake: Result<Limit, String>,
}

/// One point of the envelope.
#[derive(Debug, Clone, PartialEq)]
pub struct EnvelopePoint {
    pub speed_mps: f64,
    /// Direction from +aₓ towards +a_y, rad.
    pub direction_rad: f64,
    pub limit: Result<Limit, String>,
}

impl EnvelopePoint {
    /// (aₓ, a_y) at the limit, m/s².
    pub fn acceleration_mps2(&self) -> Option<(f64, f64)> {
        let a = self.limit.as_ref().ok()?.magnitude_mps2;
        let (sin, cos) = self.direction_rad.sin_cos();
        Some((a * cos, a * sin))
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Ggv {
    pub speeds: Vec<SpeedLimits>,
    /// [`DIRECTIONS`] points per speed, speed by speed.
    pub envelope: Vec<EnvelopePoint>,
}

/// The speeds of the diagram, m/s, or why there are none.
pub fn speeds_mps(top_speed_mps: f64) -> Result<Vec<f64>, String> {
    if top_speed_mps.is_nan() || top_speed_mps <= LOWEST_SPEED_MPS {
        return Err(format!(
            "the top speed ({top_speed_mps:.3} m/s) is not above {LOWEST_SPEED_MPS} m/s"
        ));
    }
    let step = (top_speed_mps - LOWEST_SPEED_MPS) / (SPEEDS - 1) as f64;
    Ok((0..SPEEDS)
        .map(|i| match i {
            i if i == SPEEDS - 1 => top_speed_mps,
            i => LOWEST_SPEED_MPS + step * i as f64,
        })
        .collect())
}

impl Ggv {
    pub fn of(car: &Car) -> Result<Ggv, String> {
        let speeds = speeds_mps(car.top_speed_mps())?;
        // The speeds are independent searches: side by side on the solve's rayon threads,
        // collected in order. The car is its own mirror image (`car::trim`): the directions
        // from +aₓ through +a_y to −aₓ are searched, the rest take their mirror images' limits.
        let half = DIRECTIONS / 2;
        let envelope: Vec<EnvelopePoint> = speeds
            .par_iter()
            .flat_map_iter(|&v| {
                let left: Vec<Result<Limit, String>> = (0..=half)
                    .map(|k| {
                        let (sin, cos) = direction_rad(k).sin_cos();
                        largest_acceleration(car, v, cos, sin)
                    })
                    .collect();
                (0..DIRECTIONS).map(move |k| EnvelopePoint {
                    speed_mps: v,
                    direction_rad: direction_rad(k),
                    limit: left[k.min(DIRECTIONS - k)].clone(),
                })
            })
            .collect();
        // Driving, left, braking and right are the envelope's directions 0°, 90°, 180°, 270°.
        let quarter = DIRECTIONS / 4;
        let limits = speeds
            .iter()
            .zip(envelope.chunks(DIRECTIONS))
            .map(|(&v, points)| {
                let at = |quarters: usize| points[quarters * quarter].limit.clone();
                SpeedLimits {
                    speed_mps: v,
                    lateral: smaller(at(1), at(3)),
                    drive: at(0),
                    brake: at(2),
                }
            })
            .collect();
        Ok(Ggv {
            speeds: limits,
            envelope,
        })
    }
}

/// The envelope's direction `k`, from +aₓ towards +a_y, rad.
fn direction_rad(k: usize) -> f64 {
    TAU * k as f64 / DIRECTIONS as f64
}

/// The smaller of two limits; a missing one is the answer (it says why).
fn smaller(a: Result<Limit, String>, b: Result<Limit, String>) -> Result<Limit, String> {
    match (a, b) {
        (Ok(a), Ok(b)) => Ok(if b.magnitude_mps2 < a.magnitude_mps2 {
            b
        } else {
            a
        }),
        (Err(e), _) | (_, Err(e)) => Err(e),
    }
}
