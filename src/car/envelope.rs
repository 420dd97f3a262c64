//! The force envelope of one wheel: the largest force the tyre can give in each direction of
//! the road plane, at each load, tabulated so that a trim point costs a few look-ups.
//!
//! The boundary comes from the tyre's own combined slip, over rays of combined slip
//! κ = s·κ̂·cos ψ, α = s·α̂·sin ψ (κ̂, α̂ the pure-slip peaks at that load): along each ray the
//! largest resultant force (a coarse scan, then golden-section search) is a point of the
//! boundary, in the direction the force has there. The Magic Formula uses its own combined-slip
//! equations (Pacejka 2012 §4.3.2), Brush and the simple MF their own combination (resultant
//! slip); Fiala has no combined slip, so its envelope is the friction ellipse of its pure-slip
//! peaks, (Fx/Fx̂)² + (Fy/Fŷ)² = 1 (Milliken RCVD ch. 2, "friction ellipse").
//!
//! `environment.grip_scale` g scales the friction, not the stiffness, as the handling analysis
//! does: F_g(κ, α) = g·F(κ/g, α/g), so the set of forces, and with it the envelope, is g times
//! the tyre's.
//!
//! Tabulated over 72 directions (linear between them) and loads from 0 to the largest load a
//! wheel can carry (cubic Hermite, slopes by central differences, exact for a capacity
//! quadratic in load), in the tyre's own ISO-W axes, at one camber. The load grid is the
//! tyre's ([`LoadGrid`]), the same for every car: a wheel's capacity at a load is its tyre's
//! alone, and a car only sets how far the table reaches, so an edit of the mass or the
//! downforce changes a lap smoothly and leaves the table as it is until the reach grows a
//! step. The MF takes no load above its FZMAX (its forces are FZMAX's): there the grid ends,
//! on a node, and the table holds the clip's forces above it, as the model does, instead of
//! smoothing over the kink. The MF is evaluated at the
//! tyre analysis' curve speed (its speed dependence is a low-speed effect).

use std::f64::consts::TAU;
use std::sync::LazyLock;

use rayon::prelude::*;

use crate::numeric::{HermiteWeights, maximise};
use crate::tyre::axle::CURVE_SPEED_MPS;
use crate::tyre::{Operating, Tyre};

/// Directions of the table, uniform over the full turn.
pub const DIRECTIONS: usize = 72;
/// The angle between two directions of the table, rad.
pub const DIRECTION_STEP_RAD: f64 = TAU / DIRECTIONS as f64;
/// The sine and cosine of each of the table's directions, worked out once for the trims' walks
/// along the boundary.
static DIRECTION_SIN_COS: LazyLock<[(f64, f64); DIRECTIONS]> =
    LazyLock::new(|| std::array::from_fn(|k| (k as f64 * DIRECTION_STEP_RAD).sin_cos()));

/// The sine and cosine of the table's direction `k` (taken round the turn).
pub fn direction_sin_cos(k: usize) -> (f64, f64) {
    DIRECTION_SIN_COS[k % DIRECTIONS]
}

/// Rays of combined slip searched at each load.
const RAYS: usize = 36;
/// The spacing of an MF table's loads at most, N: under a sixteenth of the largest load a
/// Formula Student wheel is tabulated to (some 5 kN: the whole car's weight and its downforce
/// beyond its top speed), under an eighth of its MF's FZMAX (2.5 kN for the team's slick).
pub const LOAD_STEP_N: f64 = 300.0;
/// The spacing of the simple MF's and Brush's loads, N. Their capacity is quadratic or linear
/// in load (the simple MF's peaks μ(Fz)·Fz with μ linear in Fz, Brush's μ·Fz), which the cubic
/// segments with central differences hold exactly at any spacing. (Fiala's friction falls with
/// the slip, and the slip at its peaks grows with the load: it takes [`LOAD_STEP_N`].)
pub const QUADRATIC_LOAD_STEP_N: f64 = 1000.0;
/// A table reaches this many load steps at most (60 kN at 300 N: six tonnes on a wheel); a
/// car whose largest wheel load is beyond is tabulated that far and extrapolated beyond.
const MOST_LOAD_STEPS: usize = 200;
/// Each ray is searched out to this multiple of the pure-slip peaks.
const RAY_REACH: f64 = 3.0;
/// Points of the coarse scan along a ray (then golden-section search around the best).
const RAY_SCAN: usize = 8;
const GOLDEN_STEPS: usize = 12;
/// Pure-slip peaks are looked for up to these slips, κ and α in rad.
const PURE_REACH: [f64; 2] = [0.6, 0.5];
const PURE_SCAN: usize = 30;

/// The tyre of one wheel at its camber and pressure, for force look-ups.
struct Wheel<'a> {
    tyre: &'a Tyre,
    gamma_rad: f64,
    pressure_pa: f64,
}

impl Wheel<'_> {
    /// Fx, Fy at load `fz_n` and slips (κ, α), ISO-W, N.
    fn forces(&self, fz_n: f64, kappa: f64, alpha_rad: f64) -> (f64, f64) {
        let op = Operating {
            fz_n,
            kappa,
            alpha_rad,
            gamma_rad: self.gamma_rad,
            vx_mps: CURVE_SPEED_MPS,
            pressure_pa: Some(self.pressure_pa),
        };
        match self.tyre {
            // The forces alone: the moments cost more than the forces.
            Tyre::Mf(mf) => mf.combined_forces(&op),
            other => {
                let f = other.forces(&op);
                (f.fx_n, f.fy_n)
            }
        }
    }
}

/// The boundary radius in each of the table's directions at one load, N.
fn boundary_at(wheel: &Wheel, fz_n: f64, fiala: bool) -> [f64; DIRECTIONS] {
    let pure = |axis: usize, s: f64| {
        let (fx, fy) = match axis {
            0 => wheel.forces(fz_n, s, 0.0),
            _ => wheel.forces(fz_n, 0.0, s),
        };
        [fx, fy][axis].abs()
    };
    let [(kappa_peak, fx_peak), (alpha_peak, fy_peak)] =
        [0, 1].map(|axis| maximise(|s| pure(axis, s), PURE_REACH[axis], PURE_SCAN, GOLDEN_STEPS));
    if fiala {
        return std::array::from_fn(|k| {
            let (s, c) = direction(k).sin_cos();
            1.0 / ((c / fx_peak).powi(2) + (s / fy_peak).powi(2)).sqrt()
        });
    }
    let mut points: Vec<(f64, f64)> = (0..RAYS)
        .map(|i| {
            let (sin, cos) = (TAU * i as f64 / RAYS as f64).sin_cos();
            let slips = |s: f64| (s * kappa_peak * cos, s * alpha_peak * sin);
            let magnitude = |s: f64| {
                let (kappa, alpha) = slips(s);
                let (fx, fy) = wheel.forces(fz_n, kappa, alpha);
                fx.hypot(fy)
            };
            let (s, _) = maximise(magnitude, RAY_REACH, RAY_SCAN, GOLDEN_STEPS);
            let (kappa, alpha) = slips(s);
            let (fx, fy) = wheel.forces(fz_n, kappa, alpha);
            (fy.atan2(fx).rem_euclid(TAU), fx.hypot(fy))
        })
        .collect();
    points.sort_by(|p, q| p.0.total_cmp(&q.0));
    std::array::from_fn(|k| periodic_interpolate(&points, direction(k)))
}

/// The loads a tyre's table is spread over: the same for every car on the tyre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadGrid {
    step_n: f64,
    /// The load the tyre's model takes no more of (the MF's FZMAX: its forces are the same at
    /// any load above), a node of the grid; `None` for a model that takes any load.
    clip_n: Option<f64>,
}

impl LoadGrid {
    /// Every [`LOAD_STEP_N`], for an MF that clips its load a whole number of steps of at most
    /// that to the clip; for the simple MF and Brush every [`QUADRATIC_LOAD_STEP_N`].
    pub fn of(tyre: &Tyre) -> LoadGrid {
        let every = |step_n| LoadGrid {
            step_n,
            clip_n: None,
        };
        let mf = match tyre {
            Tyre::Mf(mf) => mf,
            Tyre::Fiala(_) => return every(LOAD_STEP_N),
            Tyre::Simple(_) | Tyre::Brush(_) => return every(QUADRATIC_LOAD_STEP_N),
        };
        let clip_n = Some(mf.coefficients.fzmax).filter(|f| f.is_finite() && *f > 0.0);
        LoadGrid {
            step_n: clip_n.map_or(LOAD_STEP_N, |c| c / (c / LOAD_STEP_N).ceil().max(2.0)),
            clip_n,
        }
    }

    /// The clip's node, if the tyre clips its load.
    fn clip_node(&self) -> Option<usize> {
        self.clip_n
            .map(|clip| (clip / self.step_n).round() as usize)
    }

    /// The last node of a table that covers `max_load_n` (at least the second, at most
    /// [`MOST_LOAD_STEPS`]'s), or the clip's.
    fn last_node(&self, max_load_n: f64) -> usize {
        // A reach of whole steps is its own last node, whatever the rounding of the division;
        // a load that is not a number takes the fewest steps.
        let steps = (max_load_n / self.step_n - 1e-9).ceil();
        let covering = if steps.is_nan() {
            2
        } else {
            steps.clamp(2.0, MOST_LOAD_STEPS as f64) as usize
        };
        self.clip_node().map_or(covering, |clip| covering.min(clip))
    }

    /// How far a table that covers `max_load_n` reaches, N: its last node's load.
    pub fn reach_n(&self, max_load_n: f64) -> f64 {
        self.last_node(max_load_n) as f64 * self.step_n
    }
}

/// The table's direction `k`, rad.
fn direction(k: usize) -> f64 {
    TAU * k as f64 / DIRECTIONS as f64
}

/// Linear interpolation of (angle, value) points sorted by angle in [0, 2π), around the turn.
fn periodic_interpolate(points: &[(f64, f64)], angle: f64) -> f64 {
    let after = points.partition_point(|p| p.0 <= angle);
    let n = points.len();
    let (p0, p1) = match after {
        0 => ((points[n - 1].0 - TAU, points[n - 1].1), points[0]),
        k if k == n => (points[n - 1], (points[0].0 + TAU, points[0].1)),
        k => (points[k - 1], points[k]),
    };
    if p1.0 - p0.0 <= 0.0 {
        return p0.1.max(p1.1);
    }
    p0.1 + (angle - p0.0) / (p1.0 - p0.0) * (p1.1 - p0.1)
}

/// One wheel's envelope over direction and load.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelEnvelope {
    grid: LoadGrid,
    /// Capacity, N, and its slope over load times the load step (its rise over one step,
    /// N), per load node and direction: `[load][direction]`.
    capacity_n: Vec<[f64; DIRECTIONS]>,
    rise_per_step: Vec<[f64; DIRECTIONS]>,
}

impl WheelEnvelope {
    /// The envelope of `tyre` at camber `gamma_rad` (ISO-W) and `pressure_pa`, for loads up to
    /// `max_load_n` (on the tyre's [`LoadGrid`], to its [`LoadGrid::reach_n`]), its forces
    /// scaled by `grip_scale`.
    pub fn new(
        tyre: &Tyre,
        gamma_rad: f64,
        pressure_pa: f64,
        grip_scale: f64,
        max_load_n: f64,
    ) -> WheelEnvelope {
        let wheel = Wheel {
            tyre,
            gamma_rad,
            pressure_pa,
        };
        let fiala = matches!(tyre, Tyre::Fiala(_));
        let grid = LoadGrid::of(tyre);
        let (h, last) = (grid.step_n, grid.last_node(max_load_n));
        // The clip is the model's last load: its slope is the one below it. Any other last
        // node has its central difference from a load beyond it.
        let clipped = grid.clip_node() == Some(last);
        let beyond = usize::from(!clipped);
        // Each load's boundary is its own search: side by side on the solve's rayon threads.
        let mut capacity_n: Vec<[f64; DIRECTIONS]> = (0..=last + beyond)
            .into_par_iter()
            .map(|j| match j {
                0 => [0.0; DIRECTIONS],
                _ => boundary_at(&wheel, h * j as f64, fiala).map(|r| r * grip_scale),
            })
            .collect();
        let rise_per_step = (0..=last)
            .map(|j| {
                std::array::from_fn(|k| {
                    let c = |j: usize| capacity_n[j][k];
                    let difference = match j {
                        0 => -3.0 * c(0) + 4.0 * c(1) - c(2),
                        j if j == last && clipped => 3.0 * c(j) - 4.0 * c(j - 1) + c(j - 2),
                        j => c(j + 1) - c(j - 1),
                    };
                    difference / 2.0
                })
            })
            .collect();
        capacity_n.truncate(last + 1);
        WheelEnvelope {
            grid,
            capacity_n,
            rise_per_step,
        }
    }

    /// The largest force the wheel gives in direction `angle_rad` (ISO-W, from +x towards +y)
    /// at load `fz_n`, N; zero for a wheel off the ground. Above the tyre's clip it is the
    /// clip's; beyond the table's largest load otherwise the last slope carries on.
    pub fn capacity_n(&self, angle_rad: f64, fz_n: f64) -> f64 {
        self.at_load(fz_n).capacity_n(angle_rad)
    }

    /// The envelope at load `fz_n`, for look-ups in several directions at one load.
    pub fn at_load(&self, fz_n: f64) -> EnvelopeAtLoad<'_> {
        let fz = self.grid.clip_n.map_or(fz_n, |clip| fz_n.min(clip));
        let u = fz / self.grid.step_n;
        let j = (u as usize).min(self.capacity_n.len() - 2);
        let t = u - j as f64;
        EnvelopeAtLoad {
            envelope: self,
            j,
            place: if t > 1.0 {
                LoadPlace::Beyond(t - 1.0)
            } else {
                LoadPlace::Within(HermiteWeights::at(t))
            },
            on_ground: fz_n > 0.0,
        }
    }
}

/// Where a load falls in its interval of the table.
#[derive(Debug, Clone, Copy)]
enum LoadPlace {
    /// Within it: the cubic Hermite segment's weights at its place.
    Within(HermiteWeights),
    /// Beyond the largest load, by this many load steps: the last slope carries on.
    Beyond(f64),
}

/// One wheel's envelope at one load: where the load falls in the table, worked out once.
#[derive(Debug, Clone, Copy)]
pub struct EnvelopeAtLoad<'a> {
    envelope: &'a WheelEnvelope,
    /// The load interval (the last below the largest load) and the place in it.
    j: usize,
    place: LoadPlace,
    /// False for a wheel off the ground (or a load that is not a number): it gives nothing.
    on_ground: bool,
}

impl EnvelopeAtLoad<'_> {
    /// [`WheelEnvelope::capacity_n`] at this load, N.
    pub fn capacity_n(&self, angle_rad: f64) -> f64 {
        if !self.on_ground {
            return 0.0;
        }
        let turns = angle_rad / TAU;
        let position = (turns - turns.floor()) * DIRECTIONS as f64;
        let k0 = (position as usize).min(DIRECTIONS - 1);
        let w = position - k0 as f64;
        (1.0 - w) * self.node(k0) + w * self.node((k0 + 1) % DIRECTIONS)
    }

    /// The capacity in the table's direction `k` (`k`·[`DIRECTION_STEP_RAD`], taken round the
    /// turn), N: between two directions [`EnvelopeAtLoad::capacity_n`] is linear in the angle.
    pub fn node_capacity_n(&self, k: i64) -> f64 {
        if !self.on_ground {
            return 0.0;
        }
        self.node(k.rem_euclid(DIRECTIONS as i64) as usize)
    }

    fn node(&self, k: usize) -> f64 {
        let WheelEnvelope {
            capacity_n,
            rise_per_step: rise,
            ..
        } = self.envelope;
        let j = self.j;
        match self.place {
            LoadPlace::Beyond(steps) => capacity_n[j + 1][k] + rise[j + 1][k] * steps,
            LoadPlace::Within(weights) => weights.of(
                capacity_n[j][k],
                capacity_n[j + 1][k],
                rise[j][k],
                rise[j + 1][k],
            ),
        }
    }
}
