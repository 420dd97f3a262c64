//! A track from its centre line: a CSV of `x_m,y_m` points in driving order (optionally with a
//! `sector` column). It is closed when its last point comes back to within
//! [`CLOSES_WITHIN_M`] of its first (a repeated first point is dropped).
//!
//! The curvature comes from the geometry. The polyline turns by the angle Δθ_k at each of its
//! points, so its curvature is Σ Δθ_k·δ(s − s_k); smoothed with a Gaussian of
//! [`SMOOTHING_M`] along the line it is κ(s) = Σ Δθ_k·G(s − s_k) (a closed line wraps round).
//! Smoothing the curvature (not the positions) keeps a constant-radius arc at its radius away
//! from its ends, and the digitising noise of the points (which enters the turning angles as a
//! second difference) falls off as G″ does: points to 1 cm at 1 m spacing give each point's
//! curvature within 0.002 1/m and an arc's mean within 0.1 % of 1/R (`tests/suite/track.rs`). The
//! price is that curvature varying over a few metres is flattened: a slalom of cones 10 m
//! apart (a 20 m wave) keeps about 90 % of its peak curvature. Positions are the polyline's
//! own, at a spacing of [`FINE_M`] between the file's points.

use super::read::{MAX_LENGTH_M, MIN_LENGTH_M, Row, Rows};
use super::segments::CLOSES_WITHIN_M;
use super::{TrackPoint, TrackShape};

/// Standard deviation of the Gaussian the curvature is smoothed with, m.
pub const SMOOTHING_M: f64 = 1.5;
/// The kernel is cut where it has fallen below e^(−8), at this many standard deviations.
const KERNEL_REACH: f64 = 4.0;
/// Spacing of the smoothed curve, m.
pub const FINE_M: f64 = 0.25;
/// Closest two points may be, m.
pub const MIN_SPACING_M: f64 = 1e-3;
/// Farthest two consecutive points may be, m: a centre line with larger gaps has lost its
/// corners (or has a stray point).
pub const MAX_SPACING_M: f64 = 10.0;
/// Largest turn at one point, degrees: more is the line folding back on itself.
pub const MAX_TURN_DEG: f64 = 90.0;
/// Largest |x| or |y|, m.
pub const MAX_COORDINATE_M: f64 = 1e5;
/// Fewest points of a centre line.
pub const MIN_POINTS: usize = 3;

/// The centre line at a fine, even spacing with its smoothed curvature.
#[derive(Debug, Clone, PartialEq)]
pub struct Sampled {
    pub closed: bool,
    /// Spacing, m: the length over the number of steps.
    step_m: f64,
    /// Steps + 1 values each: a closed line's last equals its first.
    x_m: Vec<f64>,
    y_m: Vec<f64>,
    curvature_per_m: Vec<f64>,
}

impl Sampled {
    pub fn length_m(&self) -> f64 {
        self.step_m * (self.x_m.len() - 1) as f64
    }

    /// The points at distances `s` (within the line), linear between the fine samples.
    pub fn sample(&self, s: &[f64]) -> Vec<TrackPoint> {
        let last = self.x_m.len() - 1;
        s.iter()
            .map(|&s_m| {
                let at = s_m / self.step_m;
                let k = (at.floor() as usize).min(last - 1);
                let t = at - k as f64;
                let lerp = |v: &[f64]| v[k] + t * (v[k + 1] - v[k]);
                TrackPoint {
                    s_m,
                    x_m: lerp(&self.x_m),
                    y_m: lerp(&self.y_m),
                    curvature_per_m: lerp(&self.curvature_per_m),
                }
            })
            .collect()
    }
}

/// The centre line of a file whose header names `x_m` and `y_m`.
pub fn parse(rows: &Rows, name: &str) -> Result<TrackShape, String> {
    let column = |c: &str| {
        rows.column(c).ok_or_else(|| {
            format!(
                "{}:1: header: no `{c}` column; a centre-line file has x_m,y_m",
                rows.file
            )
        })
    };
    let (x_at, y_at) = (column("x_m")?, column("y_m")?);
    let mut points: Vec<(f64, f64)> = Vec::with_capacity(rows.rows.len());
    let mut along_m = vec![0.0];
    for row in &rows.rows {
        let point = (
            coordinate(rows, row, x_at, "x_m")?,
            coordinate(rows, row, y_at, "y_m")?,
        );
        if let Some(&last) = points.last() {
            let spacing = distance(last, point);
            follows(rows, row, &points, point, spacing)?;
            let along = along_m[along_m.len() - 1] + spacing;
            if along > MAX_LENGTH_M {
                return Err(rows.problem(
                    row,
                    "x_m",
                    &format!(
                        "makes the track {along:.0} m long; a track may be at most \
                         {MAX_LENGTH_M:.0} m"
                    ),
                ));
            }
            along_m.push(along);
        }
        points.push(point);
    }
    if points.len() < MIN_POINTS {
        return Err(format!(
            "{}: has {} points; a centre line needs at least {MIN_POINTS}",
            rows.file,
            points.len()
        ));
    }
    let first = points[0];
    let closed = distance(first, points[points.len() - 1]) <= CLOSES_WITHIN_M;
    let sector_of_row = rows.sectors()?;
    if closed {
        // The closing step goes back to the first point: a repeated first point is dropped,
        // a near one kept and joined to it.
        let last = points[points.len() - 1];
        if distance(first, last) < MIN_SPACING_M {
            points.pop();
            along_m.pop();
        }
        let closing = distance(points[points.len() - 1], first);
        along_m.push(along_m[along_m.len() - 1] + closing);
        points.push(first);
    }
    let length_m = along_m[along_m.len() - 1];
    if length_m < MIN_LENGTH_M {
        return Err(format!(
            "{}: is {length_m:.3} m long; a track is at least {MIN_LENGTH_M} m",
            rows.file
        ));
    }
    let sector_ends_m = match sector_of_row {
        None => Vec::new(),
        Some(numbers) => {
            let mut ends: Vec<f64> = numbers
                .windows(2)
                .enumerate()
                .filter(|(_, w)| w[1] != w[0])
                .map(|(k, _)| along_m[k + 1])
                .collect();
            ends.push(length_m);
            ends
        }
    };
    let sampled = smooth(&points, &along_m, closed);
    Ok(TrackShape::from_centre_line(
        name,
        &rows.file,
        sampled,
        sector_ends_m,
    ))
}

fn distance(a: (f64, f64), b: (f64, f64)) -> f64 {
    (b.0 - a.0).hypot(b.1 - a.1)
}

fn coordinate(rows: &Rows, row: &Row, at: usize, column: &str) -> Result<f64, String> {
    let v = rows.number(row, at, column)?;
    if v.abs() > MAX_COORDINATE_M {
        return Err(rows.problem(
            row,
            column,
            &format!("{v} is out of range; allowed within ±{MAX_COORDINATE_M:.0} m"),
        ));
    }
    Ok(v)
}

/// Why `point`, `spacing` from the last of `points`, cannot follow them, if it cannot.
fn follows(
    rows: &Rows,
    row: &Row,
    points: &[(f64, f64)],
    point: (f64, f64),
    spacing: f64,
) -> Result<(), String> {
    if spacing < MIN_SPACING_M {
        return Err(rows.problem(
            row,
            "x_m",
            &format!(
                "repeats the previous point ({spacing:.2e} m away); points must be at least \
                 {MIN_SPACING_M} m apart"
            ),
        ));
    }
    if spacing > MAX_SPACING_M {
        return Err(rows.problem(
            row,
            "x_m",
            &format!(
                "jumps {spacing:.3} m from the previous point; points must be at most \
                 {MAX_SPACING_M} m apart"
            ),
        ));
    }
    if let [.., a, b] = points {
        let turn = turn_rad(*a, *b, point).abs().to_degrees();
        if turn > MAX_TURN_DEG {
            return Err(rows.problem(
                row,
                "x_m",
                &format!(
                    "turns the line back by {turn:.0}° at the previous point; at most \
                     {MAX_TURN_DEG:.0}° at one point"
                ),
            ));
        }
    }
    Ok(())
}

/// The signed angle the line turns at `b`, from the direction a→b to b→c (left positive).
fn turn_rad(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    let (u, v) = ((b.0 - a.0, b.1 - a.1), (c.0 - b.0, c.1 - b.1));
    (u.0 * v.1 - u.1 * v.0).atan2(u.0 * v.0 + u.1 * v.1)
}

/// The polyline `points` (a closed one ends with its first point again) at `along_m`, sampled
/// every [`FINE_M`] or a little less, with the smoothed curvature Σ Δθ_k·G(s − s_k).
fn smooth(points: &[(f64, f64)], along_m: &[f64], closed: bool) -> Sampled {
    let n = points.len();
    let length_m = along_m[n - 1];
    // The turns at the inner points, and for a closed line at the first point too.
    let mut turns: Vec<(f64, f64)> = (1..n - 1)
        .map(|k| {
            (
                along_m[k],
                turn_rad(points[k - 1], points[k], points[k + 1]),
            )
        })
        .collect();
    if closed {
        turns.push((0.0, turn_rad(points[n - 2], points[0], points[1])));
    }
    let steps = ((length_m / FINE_M).ceil() as usize).max(1);
    let step_m = length_m / steps as f64;
    let reach = KERNEL_REACH * SMOOTHING_M;
    let norm = 1.0 / (SMOOTHING_M * (2.0 * std::f64::consts::PI).sqrt());
    let gauss = |d: f64| norm * (-0.5 * (d / SMOOTHING_M).powi(2)).exp();
    let mut curvature_per_m = vec![0.0; steps + 1];
    for &(s_k, turn) in &turns {
        // Every fine sample within the kernel's reach, and on a closed line its images a lap
        // either side.
        let images: &[f64] = if closed {
            &[-length_m, 0.0, length_m]
        } else {
            &[0.0]
        };
        for shift in images {
            let centre = s_k + shift;
            let from = ((centre - reach) / step_m).ceil().max(0.0) as usize;
            let to = (((centre + reach) / step_m).floor() as usize).min(steps);
            for (j, kappa) in curvature_per_m
                .iter_mut()
                .enumerate()
                .take(to + 1)
                .skip(from)
            {
                *kappa += turn * gauss(j as f64 * step_m - centre);
            }
        }
    }
    if closed {
        // The sample at the full length is the first one again.
        curvature_per_m[steps] = curvature_per_m[0];
    }
    let mut x_m = Vec::with_capacity(steps + 1);
    let mut y_m = Vec::with_capacity(steps + 1);
    let mut k = 0;
    for j in 0..=steps {
        let s = (j as f64 * step_m).min(length_m);
        while k + 2 < n && along_m[k + 1] <= s {
            k += 1;
        }
        let t = (s - along_m[k]) / (along_m[k + 1] - along_m[k]);
        x_m.push(points[k].0 + t * (points[k + 1].0 - points[k].0));
        y_m.push(points[k].1 + t * (points[k + 1].1 - points[k].1));
    }
    Sampled {
        closed,
        step_m,
        x_m,
        y_m,
        curvature_per_m,
    }
}
