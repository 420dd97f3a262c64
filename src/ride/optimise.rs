//! Per-metric damper optimum (portfolio §2.3, Table 3): the minimum of each RMS metric over
//! (C_f, C_r) inside the search box ζ_min..ζ_max of each axle's Cc.
//!
//! Deterministic two-stage search in box coordinates s ∈ [0, 1]² (linear in ζ): a 9 × 9 grid
//! shared by all metrics (each evaluation gives all six RMS values), then Nelder-Mead (Nelder &
//! Mead 1965; standard coefficients 1, 2, ½, ½) from the best grid point with one grid cell as
//! the first simplex, every trial point projected into the box.

use rayon::prelude::*;

use super::model::OUTPUTS;

/// Grid points per axle of the first stage.
pub const GRID: usize = 9;
/// Nelder-Mead stops when the simplex is smaller than this (box units) …
const SIMPLEX_TOL: f64 = 1e-5;
/// … and its values agree to this fraction, or after this many iterations.
const VALUE_TOL: f64 = 1e-10;
const MAX_ITERATIONS: usize = 300;
/// A coordinate this close to a bound (box units) is on the edge.
const EDGE_TOL: f64 = 1e-3;

/// Which bound of the search box an optimum sits on, per axle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bound {
    Min,
    Max,
}

/// The minimum of one metric.
#[derive(Debug, Clone, PartialEq)]
pub struct Optimum {
    /// Index of the metric (0 rear patch, 1 front patch, 2 heave, 3 pitch).
    pub metric: usize,
    /// [C_f, C_r], N·s/m.
    pub dampers: [f64; 2],
    pub rms: f64,
    /// Nelder-Mead iterations after the grid.
    pub iterations: usize,
    /// Model evaluations, grid included.
    pub evaluations: usize,
    /// Per axle, the bound the optimum lies on.
    pub bounds: [Option<Bound>; 2],
}

impl Optimum {
    pub fn on_edge(&self) -> bool {
        self.bounds.iter().any(Option::is_some)
    }
}

/// The search box [C_f, C_r] lower and upper corners.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchBox {
    pub lo: [f64; 2],
    pub hi: [f64; 2],
}

impl SearchBox {
    /// ζ_min..ζ_max of each axle's critical damping.
    pub fn of(critical: [f64; 2], zeta: [f64; 2]) -> SearchBox {
        SearchBox {
            lo: critical.map(|c| c * zeta[0]),
            hi: critical.map(|c| c * zeta[1]),
        }
    }

    pub fn dampers(&self, s: [f64; 2]) -> [f64; 2] {
        [0, 1].map(|j| self.lo[j] + s[j].clamp(0.0, 1.0) * (self.hi[j] - self.lo[j]))
    }
}

/// The minimum of each of the first four outputs of `eval` inside `search`. The grid's
/// points and the four searches are independent: worked out side by side on rayon's threads,
/// each in its own slot, so the optima are the same whatever the threads do.
pub fn optimise(
    search: SearchBox,
    eval: impl Fn([f64; 2]) -> [f64; OUTPUTS] + Sync,
) -> [Optimum; 4] {
    let grid: Vec<([f64; 2], [f64; OUTPUTS])> = (0..GRID * GRID)
        .into_par_iter()
        .map(|n| {
            let s = [n / GRID, n % GRID].map(|v| v as f64 / (GRID - 1) as f64);
            (s, eval(search.dampers(s)))
        })
        .collect();
    let optimum = |metric: usize| {
        let (start, start_rms) = grid
            .iter()
            .map(|(s, rms)| (*s, rms[metric]))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or(([0.5, 0.5], f64::INFINITY));
        let mut evaluations = grid.len();
        let mut f = |s: [f64; 2]| {
            evaluations += 1;
            let v = eval(search.dampers(s))[metric];
            if v.is_finite() { v } else { f64::INFINITY }
        };
        let (s, rms, iterations) = nelder_mead(start, start_rms, 1.0 / (GRID - 1) as f64, &mut f);
        let bounds = bounds_of(s);
        Optimum {
            metric,
            dampers: search.dampers(s),
            rms,
            iterations,
            evaluations,
            bounds,
        }
    };
    let ((a, b), (c, d)) = rayon::join(
        || rayon::join(|| optimum(0), || optimum(1)),
        || rayon::join(|| optimum(2), || optimum(3)),
    );
    [a, b, c, d]
}

/// The minimum of `f` inside `search` by Nelder-Mead from the dampers `start` (whose value is
/// `start_value`), the first simplex half a grid cell: [C_f, C_r], the value, and the bound
/// each axle's damper sits on. Used for the cost J itself, from the best ranked case.
pub fn minimise_from(
    search: SearchBox,
    start: [f64; 2],
    start_value: f64,
    mut f: impl FnMut([f64; 2]) -> f64,
) -> ([f64; 2], f64, [Option<Bound>; 2]) {
    let s0 =
        [0, 1].map(|j| ((start[j] - search.lo[j]) / (search.hi[j] - search.lo[j])).clamp(0.0, 1.0));
    let mut in_box = |s: [f64; 2]| {
        let v = f(search.dampers(s));
        if v.is_finite() { v } else { f64::INFINITY }
    };
    let step = 0.5 / (GRID - 1) as f64;
    let (s, value, _) = nelder_mead(s0, start_value, step, &mut in_box);
    (search.dampers(s), value, bounds_of(s))
}

/// The bound of the box each coordinate sits on.
fn bounds_of(s: [f64; 2]) -> [Option<Bound>; 2] {
    s.map(|v| {
        if v <= EDGE_TOL {
            Some(Bound::Min)
        } else if v >= 1.0 - EDGE_TOL {
            Some(Bound::Max)
        } else {
            None
        }
    })
}

/// Nelder-Mead in the unit box; returns (point, value, iterations).
fn nelder_mead(
    start: [f64; 2],
    start_value: f64,
    step: f64,
    f: &mut impl FnMut([f64; 2]) -> f64,
) -> ([f64; 2], f64, usize) {
    let clamp = |p: [f64; 2]| p.map(|v| v.clamp(0.0, 1.0));
    // The first simplex steps into the box from the start.
    let away = |v: f64| if v + step <= 1.0 { v + step } else { v - step };
    let p1 = [away(start[0]), start[1]];
    let p2 = [start[0], away(start[1])];
    let mut simplex = [(start, start_value), (p1, f(p1)), (p2, f(p2))];
    let mut iterations = 0;
    while iterations < MAX_ITERATIONS {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let size = simplex[1..]
            .iter()
            .map(|(p, _)| {
                (p[0] - simplex[0].0[0])
                    .abs()
                    .max((p[1] - simplex[0].0[1]).abs())
            })
            .fold(0.0, f64::max);
        let spread = (simplex[2].1 - simplex[0].1).abs();
        if size < SIMPLEX_TOL && spread <= VALUE_TOL * simplex[0].1.abs().max(f64::MIN_POSITIVE) {
            break;
        }
        if size < SIMPLEX_TOL * 1e-3 {
            break;
        }
        iterations += 1;
        let centroid = [0, 1].map(|k| 0.5 * (simplex[0].0[k] + simplex[1].0[k]));
        let along =
            |t: f64| clamp([0, 1].map(|k| centroid[k] + t * (simplex[2].0[k] - centroid[k])));
        let reflected = along(-1.0);
        let fr = f(reflected);
        if fr < simplex[0].1 {
            let expanded = along(-2.0);
            let fe = f(expanded);
            simplex[2] = if fe < fr {
                (expanded, fe)
            } else {
                (reflected, fr)
            };
        } else if fr < simplex[1].1 {
            simplex[2] = (reflected, fr);
        } else {
            let contracted = if fr < simplex[2].1 {
                along(-0.5)
            } else {
                along(0.5)
            };
            let fc = f(contracted);
            if fc < simplex[2].1.min(fr) {
                simplex[2] = (contracted, fc);
            } else {
                let best = simplex[0].0;
                for vertex in simplex.iter_mut().skip(1) {
                    let p = [0, 1].map(|k| best[k] + 0.5 * (vertex.0[k] - best[k]));
                    *vertex = (p, f(p));
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    (simplex[0].0, simplex[0].1, iterations)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_an_inner_minimum_and_an_edge_minimum() {
        let search = SearchBox {
            lo: [0.0, 0.0],
            hi: [10.0, 20.0],
        };
        let optima = optimise(search, |[x, y]| {
            [
                (x - 3.3).powi(2) + 2.0 * (y - 12.1).powi(2) + 1.0,
                (x + 1.0).powi(2) + (y - 5.0).powi(2),
                x + y,
                (x - 3.3).powi(2) + 0.1 * (x - 3.3) * (y - 7.7) + (y - 7.7).powi(2),
                0.0,
                0.0,
            ]
        });
        assert!((optima[0].dampers[0] - 3.3).abs() < 1e-3, "{:?}", optima[0]);
        assert!(
            (optima[0].dampers[1] - 12.1).abs() < 1e-3,
            "{:?}",
            optima[0]
        );
        assert!(!optima[0].on_edge());
        assert_eq!(optima[1].bounds, [Some(Bound::Min), None]);
        assert!((optima[1].dampers[1] - 5.0).abs() < 1e-3);
        assert_eq!(optima[2].bounds, [Some(Bound::Min), Some(Bound::Min)]);
        assert!((optima[3].dampers[0] - 3.3).abs() < 1e-3);
    }
}
