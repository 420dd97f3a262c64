//! Numerical helpers shared by the analyses: one copy of each.

/// `ys` at `x`, linear between the samples `xs` (increasing), level beyond the ends; NaN
/// without samples.
pub fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len().min(ys.len());
    if n == 0 {
        return f64::NAN;
    }
    let (xs, ys) = (&xs[..n], &ys[..n]);
    interpolate_after(xs, ys, xs.partition_point(|&xi| xi <= x), x)
}

/// `ys` at `x` (at least one sample), `after` being how many of `xs` are at or before `x`:
/// for a caller that has found the place already.
pub fn interpolate_after(xs: &[f64], ys: &[f64], after: usize, x: f64) -> f64 {
    match after {
        0 => ys[0],
        k if k >= xs.len() => ys[xs.len() - 1],
        k => {
            let t = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
            ys[k - 1] + t * (ys[k] - ys[k - 1])
        }
    }
}

/// [`interpolate`] and its slope dy/dx there (the segment's; 0 beyond the ends).
pub fn interpolate_with_slope(xs: &[f64], ys: &[f64], x: f64) -> (f64, f64) {
    let n = xs.len().min(ys.len());
    if n == 0 {
        return (f64::NAN, f64::NAN);
    }
    let (xs, ys) = (&xs[..n], &ys[..n]);
    let after = xs.partition_point(|&xi| xi <= x);
    let slope = match after {
        k if k == 0 || k >= n => 0.0,
        k => (ys[k] - ys[k - 1]) / (xs[k] - xs[k - 1]),
    };
    (interpolate_after(xs, ys, after, x), slope)
}

/// A smooth step from 0 at `x = from` to 1 at `x = to`: ξ − sin(2πξ)/(2π) with
/// ξ = (x − from)/(to − from), level outside, its slope zero at both ends (Chrono's
/// `ChFunctionSineStep`, used there to switch effects on at low speed).
pub fn sine_step(x: f64, from: f64, to: f64) -> f64 {
    let xi = ((x - from) / (to - from)).clamp(0.0, 1.0);
    xi - (std::f64::consts::TAU * xi).sin() / std::f64::consts::TAU
}

/// The classical fourth-order Runge-Kutta step (Butcher 2016, §23): x(t + h) from x(t) for
/// x' = f(t, x).
pub fn rk4<const N: usize>(
    f: &impl Fn(f64, &[f64; N]) -> [f64; N],
    t: f64,
    x: &[f64; N],
    h: f64,
) -> [f64; N] {
    let shifted = |x: &[f64; N], k: &[f64; N], s: f64| -> [f64; N] {
        std::array::from_fn(|i| x[i] + s * k[i])
    };
    let k1 = f(t, x);
    let k2 = f(t + 0.5 * h, &shifted(x, &k1, 0.5 * h));
    let k3 = f(t + 0.5 * h, &shifted(x, &k2, 0.5 * h));
    let k4 = f(t + h, &shifted(x, &k3, h));
    std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

/// The cubic Hermite segment's weights at one `t` in [0, 1] (Burden and Faires, *Numerical
/// Analysis*, §3.4): worked out once, they serve every segment looked up at that `t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HermiteWeights([f64; 4]);

impl HermiteWeights {
    pub fn at(t: f64) -> HermiteWeights {
        let (t2, t3) = (t * t, t * t * t);
        HermiteWeights([
            2.0 * t3 - 3.0 * t2 + 1.0,
            t3 - 2.0 * t2 + t,
            -2.0 * t3 + 3.0 * t2,
            t3 - t2,
        ])
    }

    /// The segment through `f0` and `f1` with end slopes `m0`, `m1` (per unit of `t`).
    pub fn of(&self, f0: f64, f1: f64, m0: f64, m1: f64) -> f64 {
        let [w0, w1, w2, w3] = self.0;
        w0 * f0 + w1 * m0 + w2 * f1 + w3 * m1
    }
}

/// Where on [0, reach] `f` is largest and its value there, (x, f(x)): a scan of `points`
/// intervals, then golden-section search (Press et al., *Numerical Recipes* §10.2) in the two
/// intervals around the best point.
pub fn maximise(
    f: impl Fn(f64) -> f64,
    reach: f64,
    points: usize,
    golden_steps: usize,
) -> (f64, f64) {
    let step = reach / points as f64;
    let (mut best_s, mut best) = (0.0, f(0.0));
    for k in 1..=points {
        let s = step * k as f64;
        let value = f(s);
        if value > best {
            (best_s, best) = (s, value);
        }
    }
    let ratio = 0.5 * (5f64.sqrt() - 1.0);
    let (mut lo, mut hi) = ((best_s - step).max(0.0), (best_s + step).min(reach));
    let (mut x1, mut x2) = (hi - ratio * (hi - lo), lo + ratio * (hi - lo));
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..golden_steps {
        if f1 < f2 {
            lo = x1;
            (x1, f1) = (x2, f2);
            x2 = lo + ratio * (hi - lo);
            f2 = f(x2);
        } else {
            hi = x2;
            (x2, f2) = (x1, f1);
            x1 = hi - ratio * (hi - lo);
            f1 = f(x1);
        }
    }
    [(x1, f1), (x2, f2), (best_s, best)]
        .into_iter()
        .fold((best_s, best), |b, p| if p.1 > b.1 { p } else { b })
}

/// A sign change of `f` on [`lo`, `hi`] (f(lo) = `f_lo` ≤ 0 < f(hi) = `f_hi`, a value that is
/// not a number counting as positive), narrowed until the bracket is at most `tolerance` wide
/// or `max_steps` evaluations have been spent; the bracket's ends, `lo` the last point found
/// with `f` ≤ 0: regula falsi, Illinois variant (Dowell and Jarratt 1971), where the end
/// that stays twice running has its value halved so that both ends close in; a step whose
/// secant leaves the bracket bisects, and so does one after three that moved the same end
/// (where `f` jumps, the secant only creeps towards the jump). Every point is at least half
/// the tolerance inside the bracket (as Brent's method steps at least its tolerance): a secant
/// that would land by an end, the root just beyond it, lands past the root and closes the
/// bracket instead of creeping up on it.
pub fn narrow_sign_change(
    f: impl Fn(f64) -> f64,
    [mut lo, mut hi]: [f64; 2],
    [mut f_lo, mut f_hi]: [f64; 2],
    tolerance: f64,
    max_steps: usize,
) -> [f64; 2] {
    let mut replaced_lo_last = None;
    // How many steps running have moved the same end.
    let mut same_end = 0;
    for _ in 0..max_steps {
        if hi - lo <= tolerance {
            break;
        }
        let stalled = same_end >= 3;
        let secant = lo - f_lo * (hi - lo) / (f_hi - f_lo);
        let x = if !stalled && secant.is_finite() && secant > lo && secant < hi {
            secant
        } else {
            0.5 * (lo + hi)
        };
        let x = x.clamp(lo + 0.5 * tolerance, hi - 0.5 * tolerance);
        let fx = f(x);
        let replaced_lo = fx <= 0.0;
        same_end = if replaced_lo_last == Some(replaced_lo) {
            same_end + 1
        } else {
            1
        };
        if replaced_lo {
            (lo, f_lo) = (x, fx);
            if replaced_lo_last == Some(true) {
                f_hi *= 0.5;
            }
            replaced_lo_last = Some(true);
        } else {
            (hi, f_hi) = (x, fx);
            if replaced_lo_last == Some(false) {
                f_lo *= 0.5;
            }
            replaced_lo_last = Some(false);
        }
    }
    [lo, hi]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A jump at 1/3 from a slight slope below to a large value (as the trim's utilisation
    /// jumps where the drive starts to spin the rotating masses up): the secant creeps
    /// towards it from below (200 secant steps do not bring the bracket to 1e-9), the
    /// bisection after every three such steps does in under 100 (halving alone takes 30).
    #[test]
    fn the_narrowing_finds_a_jump_by_bisection() {
        let step = |x: f64| {
            if x < 1.0 / 3.0 {
                1e-6 * (x - 0.5)
            } else {
                1.0 + x
            }
        };
        let calls = std::cell::Cell::new(0);
        let counted = |x: f64| {
            calls.set(calls.get() + 1);
            step(x)
        };
        let [lo, hi] = narrow_sign_change(counted, [0.0, 1.0], [step(0.0), step(1.0)], 1e-9, 200);
        assert!(lo < 1.0 / 3.0 && hi >= 1.0 / 3.0 && hi - lo <= 1e-9);
        assert!(calls.get() < 100, "{} evaluations", calls.get());
    }

    /// A smooth root (x² = 2 on [1, 2]) to 1e-12 in far fewer steps than bisection's 40.
    #[test]
    fn the_narrowing_is_fast_on_a_smooth_root() {
        let calls = std::cell::Cell::new(0);
        let f = |x: f64| {
            calls.set(calls.get() + 1);
            x * x - 2.0
        };
        let [lo, hi] = narrow_sign_change(f, [1.0, 2.0], [-1.0, 2.0], 1e-12, 200);
        assert!((lo - 2f64.sqrt()).abs() <= 1e-12 && hi - lo <= 1e-12);
        assert!(calls.get() <= 12, "{} evaluations", calls.get());
    }

    #[test]
    fn interpolation_is_linear_inside_and_level_outside() {
        let (xs, ys) = ([0.0, 1.0, 3.0], [0.0, 2.0, 3.0]);
        assert_eq!(interpolate(&xs, &ys, 0.5), 1.0);
        assert_eq!(interpolate(&xs, &ys, 2.0), 2.5);
        assert_eq!(interpolate(&xs, &ys, -1.0), 0.0);
        assert_eq!(interpolate(&xs, &ys, 9.0), 3.0);
        assert!(interpolate(&[], &[], 1.0).is_nan());
    }

    #[test]
    fn the_slope_of_the_interpolation_is_its_segment_s() {
        let (xs, ys) = ([0.0, 1.0, 3.0], [0.0, 2.0, 3.0]);
        assert_eq!(interpolate_with_slope(&xs, &ys, 0.5), (1.0, 2.0));
        assert_eq!(interpolate_with_slope(&xs, &ys, 2.0), (2.5, 0.5));
        assert_eq!(interpolate_with_slope(&xs, &ys, -1.0), (0.0, 0.0));
        assert_eq!(interpolate_with_slope(&xs, &ys, 9.0), (3.0, 0.0));
    }

    #[test]
    fn the_cubic_hermite_segment_reproduces_a_cubic() {
        // x³ on [1, 2]: values 1 and 8, slopes 3 and 12; at x = 1.5, 3.375.
        assert!((HermiteWeights::at(0.5).of(1.0, 8.0, 3.0, 12.0) - 3.375).abs() < 1e-12);
    }

    #[test]
    fn the_sine_step_is_level_outside_and_half_way_in_the_middle() {
        assert_eq!(sine_step(0.0, 1.0, 3.0), 0.0);
        assert_eq!(sine_step(4.0, 1.0, 3.0), 1.0);
        assert!((sine_step(2.0, 1.0, 3.0) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn rk4_integrates_exponential_decay_to_fourth_order() {
        // x' = -x, x(0) = 1: x(1) = e^-1; ten steps of 0.1 err by about h^4/120 per unit time.
        let f = |_t: f64, x: &[f64; 1]| [-x[0]];
        let mut x = [1.0];
        for k in 0..10 {
            x = rk4(&f, f64::from(k) * 0.1, &x, 0.1);
        }
        assert!((x[0] - (-1.0f64).exp()).abs() < 1e-6);
    }
}
