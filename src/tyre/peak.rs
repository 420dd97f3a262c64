//! The largest value of a tyre curve over a slip range.

/// Where `f` is largest on [lo, hi]: a 100-point scan, then golden-section refinement of the
/// best interval (40 steps), so a peak is found to ~1e-10 of the range (a monotone curve gives
/// an end).
pub fn peak(f: impl Fn(f64) -> f64, lo: f64, hi: f64) -> (f64, f64) {
    peak_with(f, lo, hi, 100, 40)
}

/// [`peak`] with a `scan`-point scan and `refine` golden-section steps: the peak to about
/// 2·(hi − lo)/scan · 0.618^refine.
pub fn peak_with(
    f: impl Fn(f64) -> f64,
    lo: f64,
    hi: f64,
    scan: usize,
    refine: usize,
) -> (f64, f64) {
    let step = (hi - lo) / scan as f64;
    let best = (0..=scan)
        .map(|i| lo + step * i as f64)
        .map(|x| (x, f(x)))
        .fold(
            (lo, f64::NEG_INFINITY),
            |a, b| if b.1 > a.1 { b } else { a },
        );
    let (mut a, mut b) = ((best.0 - step).max(lo), (best.0 + step).min(hi));
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..refine {
        let (c, d) = (b - ratio * (b - a), a + ratio * (b - a));
        if f(c) >= f(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let refined = ((a + b) / 2.0, f((a + b) / 2.0));
    if refined.1 >= best.1 { refined } else { best }
}

#[cfg(test)]
mod tests {
    use super::peak;

    #[test]
    fn finds_the_top_of_a_parabola_and_the_end_of_a_ramp() {
        let (x, y) = peak(|x| 3.0 - (x - 0.123_456).powi(2), 0.0, 1.0);
        assert!((x - 0.123_456).abs() < 1e-7 && (y - 3.0).abs() < 1e-12);
        let (x, y) = peak(|x| 2.0 * x, 0.0, 0.5);
        assert!((x - 0.5).abs() < 1e-9 && (y - 1.0).abs() < 1e-9);
    }
}
