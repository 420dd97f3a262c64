//! The car's g-g-V envelope as the lap reads it: at a speed and a lateral acceleration, the
//! largest driving and braking acceleration the tyres leave, and the fastest steady speed on
//! a curvature. [`GgvTable`] tabulates it once per car over speed and lateral acceleration
//! (what a lap costs is then look-ups); [`DirectSearch`] asks the car's limit search every
//! time (what the table is checked against).
//!
//! The table: speeds from 0 in steps of [`SPEED_STEP_MPS`] and the top speed, and at each the
//! lateral limit at aₓ = 0 (`car::search::largest_acceleration`) and the tyre-limited driving
//! and braking aₓ ([`search::tyre_limited_ax`]) at
//! [`LEVELS`] + 1 fractions u of that lateral limit, closer together towards u = 1 where the
//! envelope bends fastest (u_l = 1 − (1 − l/L)²). A look-up is linear in speed and in u; the
//! apex speed solves v²·|κ| = a_y,max(v) exactly on the table's linear a_y,max(v). The
//! powertrain's limit, (drive force − drag − rolling resistance)/m_eff, and its gear are
//! tabulated apart, every [`POWER_STEP_MPS`], so that "power" and "drive grip" are told apart
//! by the powertrain's own curve, not by an interpolated minimum of the two. The car is its own
//! mirror image (`car::trim`: a right turn asks of each axle what the left turn asks, the
//! wheels swapped), so the table holds the left turns and a right turn reads them at |a_y|.
//! Agreement with the direct search: `tests/suite/lap.rs` (the error bound is stated there and in
//! the README's Lap section).

use rayon::prelude::*;

use super::search::{
    Foretold, Stages, held_top_speed_mps, steady_speed_mps, tyre_limited_ax, tyre_limited_stages,
};
use crate::car::Car;
use crate::car::search::largest_acceleration;

/// Speed spacing of the table, m/s (the last interval, up to the top speed, is shorter).
pub const SPEED_STEP_MPS: f64 = 1.0;
/// Intervals of lateral acceleration per speed.
pub const LEVELS: usize = 16;
/// Speed spacing of the powertrain's limit, m/s: where it bends (a gear change) a linear
/// look-up is off by at most the change of slope × a quarter of this, some 0.005 m/s².
pub const POWER_STEP_MPS: f64 = 0.02;

/// What the lap reads of the car's limits. `ay_mps2` is signed (left positive); the
/// accelerations returned are magnitudes.
pub trait Envelope {
    /// The fastest speed the car holds on a straight, m/s: the top speed, or less when its
    /// tyres cannot give the drive for it ([`held_top_speed_mps`]).
    fn top_speed_mps(&self) -> f64;
    /// The fastest steady speed on `curvature_per_m` (signed), at most the top speed, m/s.
    fn apex_speed_mps(&self, curvature_per_m: f64) -> f64;
    /// The largest aₓ the tyres give driving at (`v_mps`, `ay_mps2`), m/s² (≥ 0).
    fn drive_mps2(&self, v_mps: f64, ay_mps2: f64) -> f64;
    /// The largest deceleration the tyres give braking at (`v_mps`, `ay_mps2`), m/s² (≥ 0).
    fn brake_mps2(&self, v_mps: f64, ay_mps2: f64) -> f64;
    /// What the powertrain can add to the speed at `v_mps`: (F_drive − D − R)/m_eff, the
    /// effective mass with the wheels' and the engine side's rotating inertia, m/s².
    fn power_mps2(&self, v_mps: f64) -> f64;
    /// The gear (from 0) the powertrain gives the most drive in at `v_mps`; `None` beyond the
    /// last gear's rev limit.
    fn gear(&self, v_mps: f64) -> Option<usize>;
}

/// The powertrain's limit at `v_mps` and its gear (see [`Envelope::power_mps2`]).
fn powertrain(car: &Car, v_mps: f64) -> (f64, Option<usize>) {
    let gear = car.gear_at(v_mps);
    let drive = gear.map_or(0.0, |g| g.drive_force_n);
    (
        (drive - car.resistance_n(v_mps)) / car.effective_mass_in(gear.as_ref()),
        gear.map(|g| g.index),
    )
}

/// The fraction of the lateral limit at level `l`.
fn level(l: usize) -> f64 {
    let t = 1.0 - l as f64 / LEVELS as f64;
    1.0 - t * t
}

/// The level interval holding the fraction `u` (0..=1) and the place within it.
fn level_place(u: f64) -> (usize, f64) {
    // Not below 0 (u ≤ 1): the cast is the floor.
    let l = ((LEVELS as f64 * (1.0 - (1.0 - u).max(0.0).sqrt())) as usize).min(LEVELS - 1);
    let (a, b) = (level(l), level(l + 1));
    (l, ((u - a) / (b - a)).clamp(0.0, 1.0))
}

/// One speed row of the table: the lateral limit, and the driving and braking limits at each
/// level of it.
struct SpeedRow {
    lateral: f64,
    drive: Vec<f64>,
    brake: Vec<f64>,
}

/// The row of the table at `v_mps` (turning left), or why the car has none there. The levels
/// are searched in order, each search foretold from the levels before it ([`Trail`]).
fn speed_row(car: &Car, v_mps: f64) -> Result<SpeedRow, String> {
    let at = car.at_speed(v_mps);
    let lateral = largest_acceleration(car, v_mps, 0.0, 1.0)
        .map_err(|e| format!("at {v_mps:.2} m/s: {e}"))?
        .magnitude_mps2;
    let along = |direction: f64| {
        let mut trail = Trail::default();
        (0..=LEVELS)
            .map(|l| {
                let u = level(l);
                let foretold = trail.foretell(u);
                let found = tyre_limited_stages(&at, u * lateral, direction, foretold);
                trail.push(u, foretold, found);
                found.ax()
            })
            .collect()
    };
    Ok(SpeedRow {
        lateral,
        drive: along(1.0),
        brake: along(-1.0),
    })
}

/// The searches of one direction (driving or braking) along a speed row so far, level by
/// level: each stage's limit at the last three levels that had it, to foretell the next
/// level's by the parabola through them in the fraction u of the lateral limit (a line through
/// two, the last one alone), and how far off the last foretelling was, to size the bracket
/// about the next. However far off, the search finds the same limit to its tolerance
/// (`tests/suite/lap.rs` checks the table's nodes against searches from nothing); a close
/// foretelling spares it about a third of its trims.
#[derive(Default)]
struct Trail {
    stages: [Stage; 2],
}

/// One stage of the searches along a speed row.
#[derive(Default, Clone, Copy)]
struct Stage {
    /// (u, limit) at the last three levels that had the stage, the last first.
    had: [Option<(f64, f64)>; 3],
    /// How far off the last foretelling was.
    missed: Option<f64>,
}

/// The bracket about a foretold limit is twice the last foretelling's miss wide, at least
/// this, m/s²; the first foretelling (the level before, unchanged) this much.
const FORETOLD_WITHIN_MPS2: f64 = 1e-4;
const FIRST_WITHIN_MPS2: f64 = 0.1;

/// The parabola through three points (x, y), at `x`.
fn quadratic_through(points: [(f64, f64); 3], x: f64) -> f64 {
    let [(x0, y0), (x1, y1), (x2, y2)] = points;
    y0 * (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2))
        + y1 * (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2))
        + y2 * (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1))
}

impl Trail {
    fn foretell(&self, u: f64) -> [Option<Foretold>; 2] {
        self.stages.map(|stage| {
            let at = match stage.had {
                [Some(p2), Some(p1), Some(p0)] => quadratic_through([p0, p1, p2], u),
                [Some((u1, a1)), Some((u0, a0)), None] => a1 + (a1 - a0) * (u - u1) / (u1 - u0),
                [Some((_, a1)), None, None] => a1,
                _ => return None,
            };
            let within = stage
                .missed
                .map_or(FIRST_WITHIN_MPS2, |m| (2.0 * m).max(FORETOLD_WITHIN_MPS2));
            Some(Foretold { at, within })
        })
    }

    /// What the level at `u` found, and what was foretold of it.
    fn push(&mut self, u: f64, foretold: [Option<Foretold>; 2], found: Stages) {
        let limits = [Some(found.split), found.spinning];
        for ((stage, limit), foretold) in self.stages.iter_mut().zip(limits).zip(foretold) {
            if let Some(a) = limit {
                stage.missed = foretold.map(|f| (f.at - a).abs());
                stage.had = [Some((u, a)), stage.had[0], stage.had[1]];
            }
        }
    }
}

/// The car's envelope tabulated over speed and lateral acceleration.
#[derive(Debug, Clone, PartialEq)]
pub struct GgvTable {
    top_speed_mps: f64,
    /// Intervals of speed: the table has one more row.
    intervals: usize,
    /// The lateral limit at aₓ = 0 per speed, m/s² (a magnitude).
    lateral: Vec<f64>,
    /// Speed by speed, [`LEVELS`] + 1 values each, m/s².
    drive: Vec<f64>,
    brake: Vec<f64>,
    /// The powertrain's limit and its gear every [`POWER_STEP_MPS`] from 0 to the top speed.
    power: Vec<f64>,
    gears: Vec<Option<usize>>,
}

impl GgvTable {
    /// The table of `car`, or why there is none (the car cannot hold some speed below its
    /// top speed steadily).
    pub fn of(car: &Car) -> Result<GgvTable, String> {
        let top = held_top_speed_mps(car)
            .filter(|v| *v > 0.0)
            .ok_or_else(|| "the car cannot stand still on its tyres".to_string())?;
        // Rows at whole steps of speed (the same for cars that differ above them), the last
        // at the top speed.
        let intervals = ((top / SPEED_STEP_MPS).ceil() as usize).max(1);
        let mut table = GgvTable {
            top_speed_mps: top,
            intervals,
            lateral: Vec::new(),
            drive: Vec::new(),
            brake: Vec::new(),
            power: Vec::new(),
            gears: Vec::new(),
        };
        let power_rows = (top / POWER_STEP_MPS).ceil() as usize;
        // The rows are independent: worked out side by side (on the solve's rayon threads),
        // each in its own slot, so the table is the same whatever the threads do.
        let (power, rows) = rayon::join(
            || {
                (0..=power_rows)
                    .map(|k| powertrain(car, (k as f64 * POWER_STEP_MPS).min(top)))
                    .unzip()
            },
            || {
                (0..=intervals)
                    .into_par_iter()
                    .map(|k| speed_row(car, table.row_speed_mps(k)))
                    .collect::<Vec<_>>()
            },
        );
        (table.power, table.gears) = power;
        for row in rows {
            let row = row?;
            table.lateral.push(row.lateral);
            table.drive.extend(row.drive);
            table.brake.extend(row.brake);
        }
        Ok(table)
    }

    /// The speed of row `k`: whole steps of [`SPEED_STEP_MPS`], the last row the top speed.
    fn row_speed_mps(&self, k: usize) -> f64 {
        if k >= self.intervals {
            self.top_speed_mps
        } else {
            k as f64 * SPEED_STEP_MPS
        }
    }

    /// The row below `v_mps` and the place towards the next, speeds clamped to the table.
    fn speed_place(&self, v_mps: f64) -> (usize, f64) {
        let v = v_mps.clamp(0.0, self.top_speed_mps);
        // Not below 0: the cast is the floor.
        let k = ((v / SPEED_STEP_MPS) as usize).min(self.intervals - 1);
        let (a, b) = (self.row_speed_mps(k), self.row_speed_mps(k + 1));
        (k, ((v - a) / (b - a)).clamp(0.0, 1.0))
    }

    /// The lateral limit at aₓ = 0 at `v_mps`, either way, m/s².
    pub fn lateral_mps2(&self, v_mps: f64) -> f64 {
        self.lateral_at(self.speed_place(v_mps))
    }

    /// The lateral limit at the place `(k, t)` of [`GgvTable::speed_place`].
    fn lateral_at(&self, (k, t): (usize, f64)) -> f64 {
        let lateral = &self.lateral;
        lateral[k] + t * (lateral[k + 1] - lateral[k])
    }

    /// A tabulated acceleration at (`v_mps`, `ay_mps2`), bilinear in speed and in the fraction
    /// of the lateral limit.
    fn look_up(&self, values: &[f64], v_mps: f64, ay_mps2: f64) -> f64 {
        let (k, t) = self.speed_place(v_mps);
        let lateral = self.lateral_at((k, t));
        let u = if lateral > 0.0 {
            (ay_mps2.abs() / lateral).min(1.0)
        } else {
            1.0
        };
        let (l, w) = level_place(u);
        let row = |k: usize| {
            let r = &values[k * (LEVELS + 1)..];
            r[l] + w * (r[l + 1] - r[l])
        };
        let (a, b) = (row(k), row(k + 1));
        a + t * (b - a)
    }
}

impl Envelope for GgvTable {
    fn top_speed_mps(&self) -> f64 {
        self.top_speed_mps
    }

    fn apex_speed_mps(&self, curvature_per_m: f64) -> f64 {
        let c = curvature_per_m.abs();
        if c == 0.0 {
            return self.top_speed_mps;
        }
        let lateral = &self.lateral;
        // The first interval where v²·c overtakes the limit, solved on its linear a_y,max(v).
        for k in 0..self.intervals {
            let (v0, v1) = (self.row_speed_mps(k), self.row_speed_mps(k + 1));
            if lateral[k + 1] - c * v1 * v1 >= 0.0 {
                continue;
            }
            let slope = (lateral[k + 1] - lateral[k]) / (v1 - v0);
            let at_zero = lateral[k] - slope * v0;
            // c·v² − slope·v − at_zero = 0, the root in [v0, v1].
            let v = (slope + (slope * slope + 4.0 * c * at_zero).max(0.0).sqrt()) / (2.0 * c);
            return v.clamp(v0, v1);
        }
        self.top_speed_mps
    }

    fn drive_mps2(&self, v_mps: f64, ay_mps2: f64) -> f64 {
        self.look_up(&self.drive, v_mps, ay_mps2)
    }

    fn brake_mps2(&self, v_mps: f64, ay_mps2: f64) -> f64 {
        self.look_up(&self.brake, v_mps, ay_mps2)
    }

    fn power_mps2(&self, v_mps: f64) -> f64 {
        let t = (v_mps.clamp(0.0, self.top_speed_mps) / POWER_STEP_MPS)
            .min((self.power.len() - 1) as f64);
        // Not below 0: the cast is the floor.
        let k = (t as usize).min(self.power.len() - 2);
        let w = t - k as f64;
        self.power[k] + w * (self.power[k + 1] - self.power[k])
    }

    fn gear(&self, v_mps: f64) -> Option<usize> {
        let k = (v_mps.max(0.0) / POWER_STEP_MPS).round() as usize;
        self.gears[k.min(self.gears.len() - 1)]
    }
}

/// The envelope by the car's limit search at every call: slow, exact to the search's
/// tolerance; the reference the table is checked against.
#[derive(Debug, Clone, Copy)]
pub struct DirectSearch<'a>(pub &'a Car);

impl Envelope for DirectSearch<'_> {
    fn top_speed_mps(&self) -> f64 {
        held_top_speed_mps(self.0).unwrap_or(0.0)
    }

    fn apex_speed_mps(&self, curvature_per_m: f64) -> f64 {
        steady_speed_mps(self.0, curvature_per_m, self.top_speed_mps())
    }

    fn drive_mps2(&self, v_mps: f64, ay_mps2: f64) -> f64 {
        tyre_limited_ax(&self.0.at_speed(v_mps), ay_mps2, 1.0)
    }

    fn brake_mps2(&self, v_mps: f64, ay_mps2: f64) -> f64 {
        tyre_limited_ax(&self.0.at_speed(v_mps), ay_mps2, -1.0)
    }

    fn power_mps2(&self, v_mps: f64) -> f64 {
        powertrain(self.0, v_mps).0
    }

    fn gear(&self, v_mps: f64) -> Option<usize> {
        self.0.gear_at(v_mps).map(|g| g.index)
    }
}
