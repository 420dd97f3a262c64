//! Yaw-rate response to a step steer δ₀ at constant speed (portfolio §3.3.1-3.3.3): the closed
//! form and a numerical (RK4) integration of the same equations, which must agree.
//!
//! Eliminating β from x' = A·x + B·δ gives r'' + 2σ·r' + ω_n²·r = F with 2σ = −tr A,
//! ω_n² = det A (NOTES.md: ω_n² = C_f·C_r·l²·(1 + K·V²)/(m·I_z·V²)), F = (A₂₁·B₁ − A₁₁·B₂)·δ₀,
//! r(0) = 0 and r'(0) = N_δ·δ₀/I_z. With r_ss = F/ω_n² the solution is r_ss plus
//! e^(−σt)·(c₁·cos ω_d·t + c₂·sin ω_d·t) (underdamped, ζ < 1, ω_d = ω_n·√(1 − ζ²)),
//! e^(−σt)·(c₁ + c₂·t) (critically damped), or a₁·e^(s₁t) + a₂·e^(s₂t) with real roots
//! (overdamped, ζ > 1; unstable above V_crit, where s₁ > 0). The portfolio writes the
//! underdamped form as X·e^(−ζω_n·t)·sin(ω_d·t + φ) + r_ss. At exactly V_crit (ω_n = 0) r
//! ramps without end. The neutral car (N_β = 0) decouples the yaw equation: r is first order,
//! r_ss·(1 − e^(−t/τ)) with τ = I_z/(−N_r).

use super::derivatives::Bicycle;
use crate::numeric::rk4;

/// Samples of every time series.
pub const SAMPLES: usize = 200;
/// Largest integration step, s, and largest step per unit of the fastest root (|s|·h ≤ 0.05,
/// where RK4's error is below 1e-8 of the transient).
const MAX_STEP_S: f64 = 0.002;
const MAX_STEP_ROOT: f64 = 0.05;
/// Run length: 8 time constants of the slowest root, between 2 and 60 s; 2 s when unstable;
/// shortened where it would take more than `MAX_STEPS` integration steps (very stiff cars).
const TIME_CONSTANTS: f64 = 8.0;
const MIN_RUN_S: f64 = 2.0;
const MAX_RUN_S: f64 = 60.0;
const MAX_STEPS: f64 = 20_000.0;
/// An unstable response is followed until |r| reaches this many times the neutral car's V·δ/l.
const DIVERGED: f64 = 10.0;
/// Rise time between 10 and 90 % of r_ss; settling into ±2 %.
pub const RISE_FROM: f64 = 0.1;
pub const RISE_TO: f64 = 0.9;
pub const SETTLE_BAND: f64 = 0.02;

/// Which closed form applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    Underdamped,
    CriticallyDamped,
    Overdamped,
    /// The neutral car: N_β = 0, one pole cancels.
    FirstOrder,
    /// ω_n = 0: exactly at V_crit, no steady state.
    AtCriticalSpeed,
    /// Above V_crit: a positive real root.
    Unstable,
}

impl Form {
    pub fn name(self) -> &'static str {
        match self {
            Form::Underdamped => "underdamped",
            Form::CriticallyDamped => "critically damped",
            Form::Overdamped => "overdamped",
            Form::FirstOrder => "first order",
            Form::AtCriticalSpeed => "at critical speed",
            Form::Unstable => "unstable",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Solution {
    Oscillating {
        sigma: f64,
        wd: f64,
        c1: f64,
        c2: f64,
    },
    Repeated {
        sigma: f64,
        c1: f64,
        c2: f64,
    },
    Real {
        s1: f64,
        s2: f64,
        a1: f64,
        a2: f64,
    },
    Ramp {
        sigma: f64,
        f: f64,
        r0_dot: f64,
    },
}

/// The closed-form yaw rate of one car at one speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedForm {
    pub form: Form,
    /// ω_n and ζ = σ/ω_n, when ω_n² > 0.
    pub wn_rad_per_s: Option<f64>,
    pub zeta: Option<f64>,
    /// Steady-state yaw rate, rad/s, when stable.
    pub r_ss_rad_per_s: Option<f64>,
    /// Equilibrium the transient decays to or departs from (0 for the ramp).
    offset: f64,
    solution: Solution,
    /// Slowest decay rate (stable) and largest root magnitude, 1/s.
    slowest_rate: f64,
    fastest_root: f64,
}

impl ClosedForm {
    /// `None` when the bicycle is not usable or the speed is not positive.
    pub fn of(bike: &Bicycle, v_mps: f64, delta_rad: f64) -> Option<ClosedForm> {
        if !(bike.is_usable() && v_mps.is_finite() && v_mps > 0.0 && delta_rad.is_finite()) {
            return None;
        }
        let (a, b) = bike.state_space(v_mps);
        let sigma = -0.5 * (a[0][0] + a[1][1]);
        let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        let f = (a[1][0] * b[0] - a[0][0] * b[1]) * delta_rad;
        let r0_dot = b[1] * delta_rad;
        let disc = sigma * sigma - det;
        let first_order = bike.n_beta_nm_per_rad() == 0.0;
        let wn = (det > 0.0).then(|| det.sqrt());
        if det.abs() <= 1e-12 * sigma * sigma {
            return Some(ClosedForm {
                form: Form::AtCriticalSpeed,
                wn_rad_per_s: None,
                zeta: None,
                r_ss_rad_per_s: None,
                offset: 0.0,
                solution: Solution::Ramp { sigma, f, r0_dot },
                slowest_rate: 0.0,
                fastest_root: 2.0 * sigma,
            });
        }
        let r_ss = f / det;
        let (y0, y0_dot) = (-r_ss, r0_dot);
        let (form, solution, slowest, fastest) = if disc.abs() <= 1e-9 * sigma * sigma {
            let form = if first_order {
                Form::FirstOrder
            } else {
                Form::CriticallyDamped
            };
            let c2 = y0_dot + sigma * y0;
            (form, Solution::Repeated { sigma, c1: y0, c2 }, sigma, sigma)
        } else if disc < 0.0 {
            let wd = (-disc).sqrt();
            let c2 = (y0_dot + sigma * y0) / wd;
            let solution = Solution::Oscillating {
                sigma,
                wd,
                c1: y0,
                c2,
            };
            (Form::Underdamped, solution, sigma, det.sqrt())
        } else {
            let root = disc.sqrt();
            let (s1, s2) = (-sigma + root, -sigma - root);
            let a1 = (y0_dot - s2 * y0) / (s1 - s2);
            let form = if det < 0.0 {
                Form::Unstable
            } else if first_order {
                Form::FirstOrder
            } else {
                Form::Overdamped
            };
            let solution = Solution::Real {
                s1,
                s2,
                a1,
                a2: y0 - a1,
            };
            (form, solution, -s1, s1.abs().max(s2.abs()))
        };
        let stable = det > 0.0;
        Some(ClosedForm {
            form,
            wn_rad_per_s: wn,
            zeta: wn.map(|w| sigma / w),
            r_ss_rad_per_s: stable.then_some(r_ss),
            offset: r_ss,
            solution,
            slowest_rate: if stable { slowest } else { 0.0 },
            fastest_root: fastest,
        })
    }

    /// Yaw rate at time `t_s` after the step, rad/s.
    pub fn yaw_rate(&self, t_s: f64) -> f64 {
        let t = t_s;
        self.offset
            + match self.solution {
                Solution::Oscillating { sigma, wd, c1, c2 } => {
                    (-sigma * t).exp() * (c1 * (wd * t).cos() + c2 * (wd * t).sin())
                }
                Solution::Repeated { sigma, c1, c2 } => (-sigma * t).exp() * (c1 + c2 * t),
                Solution::Real { s1, s2, a1, a2 } => a1 * (s1 * t).exp() + a2 * (s2 * t).exp(),
                Solution::Ramp { sigma, f, r0_dot } => {
                    let rate = 2.0 * sigma;
                    f * t / rate + (r0_dot - f / rate) * (1.0 - (-rate * t).exp()) / rate
                }
            }
    }

    /// The time grid: run length and integration step for this response.
    fn grid(&self) -> Grid {
        let run = if self.slowest_rate > 0.0 {
            (TIME_CONSTANTS / self.slowest_rate).clamp(MIN_RUN_S, MAX_RUN_S)
        } else {
            MIN_RUN_S
        };
        let max_step = MAX_STEP_S.min(MAX_STEP_ROOT / self.fastest_root.max(1e-9));
        let sample = run.min(MAX_STEPS * max_step) / SAMPLES as f64;
        let steps_per_sample = (sample / max_step).ceil().max(1.0) as usize;
        Grid {
            step_s: sample / steps_per_sample as f64,
            steps_per_sample,
        }
    }
}

/// Where the series are sampled and how finely they are integrated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub step_s: f64,
    pub steps_per_sample: usize,
}

impl Grid {
    pub fn sample_s(&self) -> f64 {
        self.step_s * self.steps_per_sample as f64
    }
}

/// A simulated response on a [`StepSteer`]'s time grid (shorter when the run was stopped).
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    pub r_rad_per_s: Vec<f64>,
    pub beta_rad: Vec<f64>,
}

/// Overshoot, rise and settling of a response; `None` where it does not exist.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Metrics {
    /// (r_max − r_ss)/r_ss, 0 without overshoot.
    pub overshoot_fraction: Option<f64>,
    /// From 10 % to 90 % of r_ss, s.
    pub rise_time_s: Option<f64>,
    /// Last time |r/r_ss − 1| > 2 %, s; `None` when not settled by the end of the run.
    pub settling_time_s: Option<f64>,
}

/// The linear step steer of one car at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct StepSteer {
    pub v_mps: f64,
    pub delta_rad: f64,
    pub closed_form: ClosedForm,
    pub metrics: Metrics,
    pub grid: Grid,
    pub t_s: Vec<f64>,
    pub r_closed_form_rad_per_s: Vec<f64>,
    /// The RK4 integration of the same equations; `None` until simulated.
    pub rk4: Option<Trace>,
}

impl StepSteer {
    /// The closed form and its figures (no simulation); `None` for an unusable bicycle.
    pub fn closed(bike: &Bicycle, v_mps: f64, delta_rad: f64) -> Option<StepSteer> {
        let closed_form = ClosedForm::of(bike, v_mps, delta_rad)?;
        let grid = closed_form.grid();
        let bound = DIVERGED * (v_mps * delta_rad / bike.wheelbase_m()).abs();
        let mut t_s = Vec::with_capacity(SAMPLES + 1);
        let mut r = Vec::with_capacity(SAMPLES + 1);
        for k in 0..=SAMPLES {
            let t = k as f64 * grid.sample_s();
            let value = closed_form.yaw_rate(t);
            t_s.push(t);
            r.push(value);
            if closed_form.r_ss_rad_per_s.is_none() && (value.is_nan() || value.abs() > bound) {
                break;
            }
        }
        let metrics = closed_form
            .r_ss_rad_per_s
            .map_or_else(Metrics::default, |r_ss| {
                metrics(&t_s, &r, r_ss, Some(&|t| closed_form.yaw_rate(t)))
            });
        Some(StepSteer {
            v_mps,
            delta_rad,
            closed_form,
            metrics,
            grid,
            t_s,
            r_closed_form_rad_per_s: r,
            rk4: None,
        })
    }

    /// Integrates the linear equations by RK4 on the series' grid.
    pub fn simulate(&mut self, bike: &Bicycle) {
        let (a, b) = bike.state_space(self.v_mps);
        let delta = self.delta_rad;
        let f = move |_t: f64, x: &[f64; 2]| {
            [
                a[0][0] * x[0] + a[0][1] * x[1] + b[0] * delta,
                a[1][0] * x[0] + a[1][1] * x[1] + b[1] * delta,
            ]
        };
        self.rk4 = Some(trace(&f, self.grid, self.t_s.len(), |_| true));
    }
}

/// Integrates x = (β, r) from rest on `grid` for `samples` samples, while `go(x)` holds.
pub fn trace(
    f: &impl Fn(f64, &[f64; 2]) -> [f64; 2],
    grid: Grid,
    samples: usize,
    go: impl Fn(&[f64; 2]) -> bool,
) -> Trace {
    let mut x = [0.0; 2];
    let mut out = Trace {
        r_rad_per_s: Vec::with_capacity(samples),
        beta_rad: Vec::with_capacity(samples),
    };
    let mut t = 0.0;
    for k in 0..samples {
        if k > 0 {
            for _ in 0..grid.steps_per_sample {
                x = rk4(f, t, &x, grid.step_s);
                t += grid.step_s;
            }
        }
        if !x.iter().all(|v| v.is_finite()) || !go(&x) {
            break;
        }
        out.beta_rad.push(x[0]);
        out.r_rad_per_s.push(x[1]);
    }
    out
}

/// Overshoot, rise and settling of samples `r` at times `t` about `r_ss`; crossings are found
/// by bisection on `exact` when given (the closed form), by linear interpolation otherwise.
pub fn metrics(t: &[f64], r: &[f64], r_ss: f64, exact: Option<&dyn Fn(f64) -> f64>) -> Metrics {
    let n = t.len().min(r.len());
    if n < 2 || !(r_ss.is_finite() && r_ss != 0.0) {
        return Metrics::default();
    }
    let y = |k: usize| r[k] / r_ss;
    let crossing = |k: usize, level: f64| -> f64 {
        let (t0, t1, y0, y1) = (t[k], t[k + 1], y(k), y(k + 1));
        match exact {
            Some(f) => {
                let (mut lo, mut hi) = (t0, t1);
                let below = y0 < level;
                for _ in 0..50 {
                    let mid = 0.5 * (lo + hi);
                    if (f(mid) / r_ss < level) == below {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                0.5 * (lo + hi)
            }
            None => t0 + (level - y0) / (y1 - y0) * (t1 - t0),
        }
    };
    let first_up = |level: f64| (0..n - 1).find(|&k| y(k) < level && y(k + 1) >= level);
    let rise = first_up(RISE_FROM)
        .zip(first_up(RISE_TO))
        .map(|(a, b)| crossing(b, RISE_TO) - crossing(a, RISE_FROM));
    let outside = |k: usize| (y(k) - 1.0).abs() > SETTLE_BAND;
    let settling = if outside(n - 1) {
        None
    } else {
        (0..n - 1).rev().find(|&k| outside(k)).map(|k| {
            let level = if y(k) > 1.0 {
                1.0 + SETTLE_BAND
            } else {
                1.0 - SETTLE_BAND
            };
            crossing(k, level)
        })
    };
    let (k_max, _) = (0..n).fold((0, f64::NEG_INFINITY), |best, k| {
        if y(k) > best.1 { (k, y(k)) } else { best }
    });
    let peak = match exact {
        Some(f) if k_max > 0 && k_max + 1 < n => {
            golden_max(&|x| f(x) / r_ss, t[k_max - 1], t[k_max + 1]).max(y(k_max))
        }
        _ => y(k_max),
    };
    Metrics {
        overshoot_fraction: Some((peak - 1.0).max(0.0)),
        rise_time_s: rise,
        settling_time_s: settling,
    }
}

/// Largest value of `f` on [lo, hi] by golden-section search (60 steps).
fn golden_max(f: &dyn Fn(f64) -> f64, lo: f64, hi: f64) -> f64 {
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (lo, hi);
    for _ in 0..60 {
        let (c, d) = (b - ratio * (b - a), a + ratio * (b - a));
        if f(c) >= f(d) {
            b = d;
        } else {
            a = c;
        }
    }
    f(0.5 * (a + b))
}
