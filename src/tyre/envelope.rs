//! Obstacle enveloping: the road as the tyre feels it, with the MF-Swift tandem of elliptical
//! cams (Schmeitz 2004; Pacejka, Tire and Vehicle Dynamics, 3rd ed. 2012, §10.2).
//!
//! A tyre rolling over a short obstacle does not follow the road at one point: its contact patch
//! wraps around the obstacle, so the wheel starts to rise before it reaches a cleat and feels a
//! sharp step as a rounded ramp. MF-Swift replaces the road by an *effective* road, found by
//! moving two cams, a fixed distance apart, over it.
//!
//! **One cam.** The cam is the super-ellipse |x/a_e|^c_e + |y/b_e|^c_e = 1 (c_e = 2 is an
//! ellipse). With its lowest point at (X, z) its lower contour is z + P(x − X), where
//! P(v) = b_e·(1 − (1 − |v/a_e|^c_e)^(1/c_e)) for |v| ≤ a_e is the contour's rise above its lowest
//! point. Lowered onto the road until it touches it, the cam rests at
//! z(X) = max over |x − X| ≤ a_e of [road(x) − P(x − X)].
//!
//! **The tandem.** The front cam rests at z_f = z(X + l_s/2), the rear one at z_r = z(X − l_s/2).
//! The effective height is w(X) = (z_f + z_r)/2, the effective slope β(X) =
//! atan((z_f − z_r)/l_s), positive when the road rises in +x, and the effective curvature dβ/dx,
//! by central differences on the output grid (one-sided at its ends).
//!
//! **Finding z(X), exactly.** The road is not resampled. It is piecewise linear (level beyond
//! its ends), so z(X) is the largest of: the road under the cam's lowest point, road(X); every
//! vertex within a_e, less P; and, on every segment, the point where the contour is parallel to
//! the segment, when that point lies inside the segment. For c_e > 1 the contour is strictly
//! convex and road(x) − P(x − X) is concave on a segment of gradient g, so its maximum there is
//! that point or an end vertex. The point solves P'(v) = g, and P'(v) =
//! (b_e/a_e)·(t/(1 − t))^((c_e − 1)/c_e) with t = |v/a_e|^c_e gives it in closed form:
//! t = m/(1 + m), m = (|g|·a_e/b_e)^(c_e/(c_e − 1)), |v| = a_e·t^(1/c_e), v of the sign of g; it
//! depends on the segment alone. For c_e ≤ 1 the objective is linear (c_e = 1) or convex on each
//! side of X, so its maximum is at a vertex or at X itself. Corners and maxima inside segments
//! are therefore exact to rounding.
//!
//! **Speed.** The search starts under the cam's centre and visits the vertices on each side,
//! nearest first. A side ends where the contour has risen more than the highest vertex under the
//! cam stands above the best height so far, or (c_e ≥ 1) where the contour is steeper than the
//! steepest segment under the cam, since from there on the road climbs more slowly than the
//! contour. The highest vertex and the steepest segment follow the cam along the road in
//! monotone queues. These bounds, and whether a vertex or a segment may win at all, use P
//! tabulated at 512 steps over a_e (a step's P and chord slopes bound P and P' beyond it); P
//! itself is evaluated only where a point may win, and a segment's touching point only when
//! first needed. When l_s is a whole number of output spacings the rear cam later stands where
//! the front one stood, and each cam height is found once.
//!
//! **Steps.** The model holds for road steps up to ELLIPS_MAX_STEP. With D(x) = road(x + l_s) −
//! road(x), the height change over one tandem base, each connected stretch (x_a, x_b) where
//! D > max step (or D < −max step) is one edge. It is reported once, at the middle of the road it
//! spans, (x_a + x_b + l_s)/2 (exactly the middle of a linear edge ramp), with that road's rise
//! road(x_b + l_s) − road(x_a). A long gentle ramp never changes by that much within l_s. Steps
//! are looked for on the road the cams touch, [from − l_s/2 − a_e, to + l_s/2 + a_e]; an edge
//! cut by the ends of that stretch counts only its part inside.
//!
//! Units are metres and radians throughout.

use std::cell::OnceCell;
use std::collections::VecDeque;

use crate::numeric::{interpolate, interpolate_after};
use crate::ride::road::Profile;

/// The cam tandem's geometry (from a property file's `[CONTACT_PATCH]` ELLIPS_* keys).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cams {
    /// Semi-axis along the road, a_e = ELLIPS_LENGTH·R0, m.
    pub length_m: f64,
    /// Semi-axis normal to the road, b_e = ELLIPS_HEIGHT·R0, m.
    pub height_m: f64,
    /// Exponent c_e = ELLIPS_ORDER (2 is an ellipse; MF-Swift files use about 1.8).
    pub order: f64,
    /// Distance between the front and the rear cam, l_s = ELLIPS_SHIFT·a (a = half the contact
    /// length), m.
    pub shift_m: f64,
    /// ELLIPS_MAX_STEP: the highest road step the enveloping model is valid for, m.
    pub max_step_m: f64,
}

/// A road step higher than the cams' ELLIPS_MAX_STEP (reported, never silently clipped).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// The middle of the edge, m.
    pub x_m: f64,
    /// The edge's total rise, m: positive up, negative down.
    pub rise_m: f64,
}

/// The road as the tyre feels it, sampled at equal spacing.
#[derive(Debug, Clone, PartialEq)]
pub struct EffectiveRoad {
    /// Sample positions along the road, m.
    pub x_m: Vec<f64>,
    /// Effective height w, m.
    pub height_m: Vec<f64>,
    /// Effective slope angle β (rad), positive when the road rises in +x.
    pub slope_rad: Vec<f64>,
    /// Effective curvature dβ/dx, 1/m.
    pub curvature_per_m: Vec<f64>,
    /// Steps over `max_step_m`, in x order (empty for point contact).
    pub steps_over_max: Vec<Step>,
}

impl EffectiveRoad {
    /// Height, slope and curvature at `x`, linear between samples, the end values beyond the ends.
    /// A road without samples gives NaN (`envelop` and `point_contact` always give at least two).
    pub fn at(&self, x_m: f64) -> (f64, f64, f64) {
        (
            interpolate(&self.x_m, &self.height_m, x_m),
            interpolate(&self.x_m, &self.slope_rad, x_m),
            interpolate(&self.x_m, &self.curvature_per_m, x_m),
        )
    }
}

/// Most samples one call makes (10 m at 10 µm): a finer grid is refused, not allocated.
const MAX_SAMPLES: usize = 1_000_000;

/// The enveloped road between `from_m` and `to_m` at `spacing_m`: samples at
/// `from_m + k·spacing_m` up to `to_m`. Errors name the bad input: a road that is not at least
/// two finite samples with x increasing, a grid that is not at least two samples (from < to,
/// 0 < spacing ≤ to − from) or would be more than a million, cam sizes, order or shift that are
/// not positive and finite, or a maximum step that is not positive.
pub fn envelop(
    road: &Profile,
    cams: &Cams,
    from_m: f64,
    to_m: f64,
    spacing_m: f64,
) -> Result<EffectiveRoad, String> {
    check_road(road)?;
    cams.check()?;
    let x_m = grid(from_m, to_m, spacing_m)?;
    let half_shift = 0.5 * cams.shift_m;
    let reach = half_shift + cams.length_m;
    let touched = Touched::new(road, cams, from_m - reach, to_m + reach);
    let (front, rear) = touched.tandem_heights(&x_m, spacing_m);
    let pairs = || front.iter().zip(&rear);
    let height_m = pairs().map(|(f, r)| 0.5 * (f + r)).collect();
    let slope_rad = pairs()
        .map(|(f, r)| ((f - r) / cams.shift_m).atan())
        .collect();
    let steps = steps_over(
        road,
        cams.shift_m,
        cams.max_step_m,
        from_m - reach,
        to_m + reach,
    );
    Ok(effective_road(x_m, height_m, slope_rad, steps))
}

/// The point-contact road (no enveloping) on the same grid as [`envelop`]: height = the road,
/// slope = atan of the road's own gradient (of the segment that starts at or before x; level
/// beyond the ends), curvature its derivative by the same central differences, so a corner
/// shows as a spike two samples wide. This is what a half car without a tyre model feels.
/// Errors as for [`envelop`]'s road and grid.
pub fn point_contact(
    road: &Profile,
    from_m: f64,
    to_m: f64,
    spacing_m: f64,
) -> Result<EffectiveRoad, String> {
    check_road(road)?;
    let x_m = grid(from_m, to_m, spacing_m)?;
    let height_m = x_m.iter().map(|&x| road.height_at(x)).collect();
    let slope_rad = x_m.iter().map(|&x| gradient_at(road, x).atan()).collect();
    Ok(effective_road(x_m, height_m, slope_rad, Vec::new()))
}

impl Cams {
    fn check(&self) -> Result<(), String> {
        let sizes = [
            ("length (ELLIPS_LENGTH·R0)", self.length_m, " m"),
            ("height (ELLIPS_HEIGHT·R0)", self.height_m, " m"),
            ("order (ELLIPS_ORDER)", self.order, ""),
            ("shift (ELLIPS_SHIFT·a)", self.shift_m, " m"),
        ];
        for (name, value, unit) in sizes {
            if !(value.is_finite() && value > 0.0) {
                return Err(format!(
                    "enveloping: the cam {name} {value}{unit} must be positive and finite"
                ));
            }
        }
        if self.max_step_m.is_nan() || self.max_step_m <= 0.0 {
            return Err(format!(
                "enveloping: the maximum step (ELLIPS_MAX_STEP) {} m must be positive",
                self.max_step_m
            ));
        }
        Ok(())
    }

    /// The contour's rise above its lowest point at horizontal offset `offset_m`, P(v), m.
    fn rise_at(&self, offset_m: f64) -> f64 {
        let t = (offset_m.abs() / self.length_m).min(1.0).powf(self.order);
        self.height_m * (1.0 - (1.0 - t).powf(self.order.recip()))
    }

    /// Where the contour is parallel to a road segment of `gradient` (P'(v) = gradient), or
    /// `None` when the contour is not convex (c_e ≤ 1) and no such point can be a maximum.
    fn touching(&self, gradient: f64) -> Option<Touch> {
        if self.order <= 1.0 {
            return None;
        }
        let ratio = gradient.abs() * self.length_m / self.height_m;
        let m = ratio.powf(self.order / (self.order - 1.0));
        let (t, one_less_t) = (1.0 / (1.0 + m.recip()), 1.0 / (1.0 + m));
        Some(Touch {
            gradient,
            offset_m: gradient.signum() * self.length_m * t.powf(self.order.recip()),
            rise_m: self.height_m * (1.0 - one_less_t.powf(self.order.recip())),
        })
    }
}

/// The point of a road segment a cam can rest on inside the segment.
#[derive(Debug, Clone, Copy)]
struct Touch {
    /// The segment's gradient, −.
    gradient: f64,
    /// The point's offset from the cam's lowest point, v, m.
    offset_m: f64,
    /// The contour's rise there, P(v), m.
    rise_m: f64,
}

/// The stretch of road the cams touch, prepared for many cam positions.
struct Touched<'a> {
    cams: &'a Cams,
    x_m: &'a [f64],
    z_m: &'a [f64],
    /// Per segment (segment i joins vertices i and i + 1), its gradient.
    gradients: Vec<f64>,
    /// Per segment, its |gradient|.
    steepness: Vec<f64>,
    /// Per segment, the point a cam can rest on inside it, found when first needed.
    touching: Vec<OnceCell<Option<Touch>>>,
    rises: RiseTable,
}

/// What bounds the road under one cam position: the highest vertex and the steepest segment
/// between the vertices that bracket the cam.
struct Window {
    ceiling_m: f64,
    steepest: f64,
}

impl<'a> Touched<'a> {
    /// The vertices of `road` from the last at or before `from_m` to the first at or after
    /// `to_m`: over [from_m, to_m] they are the same road.
    fn new(road: &'a Profile, cams: &'a Cams, from_m: f64, to_m: f64) -> Self {
        let xs = &road.x_m;
        let first = xs.partition_point(|&x| x <= from_m).saturating_sub(1);
        let last = xs.partition_point(|&x| x < to_m).min(xs.len() - 1);
        let (x_m, z_m) = (&xs[first..=last], &road.z_m[first..=last]);
        let gradients: Vec<f64> = x_m
            .windows(2)
            .zip(z_m.windows(2))
            .map(|(x, z)| (z[1] - z[0]) / (x[1] - x[0]))
            .collect();
        Touched {
            cams,
            x_m,
            z_m,
            steepness: gradients.iter().map(|g| g.abs()).collect(),
            touching: gradients.iter().map(|_| OnceCell::new()).collect(),
            gradients,
            rises: RiseTable::new(cams),
        }
    }

    /// The front and rear cams' heights z_f, z_r at every sample of `x_m` (spaced `spacing_m`).
    /// When l_s is a whole number m of spacings the rear cam at sample k + m is where the front
    /// one was at sample k, and each height is found once.
    fn tandem_heights(&self, x_m: &[f64], spacing_m: f64) -> (Vec<f64>, Vec<f64>) {
        let (shift, n) = (self.cams.shift_m, x_m.len());
        let spacings = (shift / spacing_m).round();
        if (spacings * spacing_m - shift).abs() <= 1e-9 * spacing_m && spacings <= n as f64 {
            let m = spacings as usize;
            let first = x_m[0] - 0.5 * shift;
            let along = self.cam_heights((0..n + m).map(|j| first + j as f64 * spacing_m));
            (along[m..].to_vec(), along[..n].to_vec())
        } else {
            (
                self.cam_heights(x_m.iter().map(|x| x + 0.5 * shift)),
                self.cam_heights(x_m.iter().map(|x| x - 0.5 * shift)),
            )
        }
    }

    /// One cam's height at each of the increasing `centres`: the vertices around the cam, the
    /// highest of them and the steepest segment between them follow it forward.
    fn cam_heights(&self, centres: impl Iterator<Item = f64>) -> Vec<f64> {
        let last = self.x_m.len() - 1;
        let mut near = Near::default();
        let (mut highest, mut steepest) = (SlidingMax::default(), SlidingMax::default());
        centres
            .map(|centre_m| {
                near.follow(self.x_m, centre_m, self.cams.length_m);
                let (first_near, last_near) = (near.behind.saturating_sub(1), near.ahead.min(last));
                let window = Window {
                    ceiling_m: highest.over(self.z_m, first_near, last_near),
                    steepest: if self.cams.order < 1.0 {
                        f64::INFINITY
                    } else if last_near > first_near {
                        steepest.over(&self.steepness, first_near, last_near - 1)
                    } else {
                        0.0
                    },
                };
                self.cam_height(centre_m, near.after, &window)
            })
            .collect()
    }

    /// The height z(X) of the lowest point of one cam resting on the road with that point at
    /// `centre_m`, m, `after` vertices being at or before it. Starts from the road under the
    /// centre and the segment there, then visits the vertices on each side, nearest first.
    fn cam_height(&self, centre_m: f64, after: usize, window: &Window) -> f64 {
        let (xs, zs) = (self.x_m, self.z_m);
        let last = xs.len() - 1;
        let mut best = interpolate_after(xs, zs, after, centre_m);
        if (1..=last).contains(&after) {
            best = best.max(self.inside_segment(after - 1, centre_m, best));
        }
        for i in after..=last {
            if !self.visit(i, (i < last).then_some(i), centre_m, window, &mut best) {
                break;
            }
        }
        for i in (0..after).rev() {
            if !self.visit(i, i.checked_sub(1), centre_m, window, &mut best) {
                break;
            }
        }
        best
    }

    /// Offers vertex `i` and the segment `beyond` it (away from the centre) to `best`; false
    /// when nothing at or beyond the vertex can beat it. That is so outside the cam; when the
    /// contour there has risen more than the highest vertex is above the best height; and, for
    /// a convex contour (c_e ≥ 1), once the contour is steeper than any segment under the cam:
    /// from the vertex on the road climbs more slowly than the contour, so no farther point does
    /// better than the vertex itself.
    fn visit(
        &self,
        i: usize,
        beyond: Option<usize>,
        centre_m: f64,
        window: &Window,
        best: &mut f64,
    ) -> bool {
        let distance = (self.x_m[i] - centre_m).abs();
        let risen = self.rises.below(distance);
        if distance > self.cams.length_m || risen >= window.ceiling_m - *best {
            return false;
        }
        let z = self.z_m[i];
        if z - risen > *best {
            *best = best.max(z - self.cams.rise_at(distance));
        }
        if self.rises.slope_below(distance) >= window.steepest {
            return false;
        }
        if let Some(segment) = beyond {
            *best = best.max(self.inside_segment(segment, centre_m, *best));
        }
        true
    }

    /// The cam's height resting on segment `i` inside it, or −∞ when it cannot rest inside it
    /// or cannot beat `best_m` there. The touching point lies on the side of the centre the
    /// segment's gradient g faces, at the offset where dP/dv = |g|: not inside the segment when
    /// the contour is already that steep at the segment's near end or not yet at its far end,
    /// and no better than the segment's higher end less the contour's rise at its near end.
    fn inside_segment(&self, i: usize, centre_m: f64, best_m: f64) -> f64 {
        let (xs, zs, gradient) = (self.x_m, self.z_m, self.gradients[i]);
        if self.cams.order <= 1.0 {
            return f64::NEG_INFINITY;
        }
        let (near, far) = if gradient > 0.0 {
            (xs[i] - centre_m, xs[i + 1] - centre_m)
        } else {
            (centre_m - xs[i + 1], centre_m - xs[i])
        };
        let (near, steepness) = (near.max(0.0), gradient.abs());
        if far <= near
            || self.rises.slope_below(near) >= steepness
            || self.rises.slope_above(far) <= steepness
            || zs[i].max(zs[i + 1]) - self.rises.below(near) <= best_m
        {
            return f64::NEG_INFINITY;
        }
        match *self.touching[i].get_or_init(|| self.cams.touching(gradient)) {
            Some(touch) => {
                let x = centre_m + touch.offset_m;
                if x > xs[i] && x < xs[i + 1] {
                    zs[i] + touch.gradient * (x - xs[i]) - touch.rise_m
                } else {
                    f64::NEG_INFINITY
                }
            }
            None => f64::NEG_INFINITY,
        }
    }
}

/// The vertices around a cam's centre X as counts of vertices: `behind` at or before X − a_e,
/// `after` at or before X, `ahead` before X + a_e. As the centre moves forward they move by a
/// few vertices, so following them is cheaper than searching.
#[derive(Debug, Default)]
struct Near {
    behind: usize,
    after: usize,
    ahead: usize,
}

impl Near {
    fn follow(&mut self, xs: &[f64], centre_m: f64, length_m: f64) {
        self.behind = count_while(xs, self.behind, |x| x <= centre_m - length_m);
        self.after = count_while(xs, self.after, |x| x <= centre_m);
        self.ahead = count_while(xs, self.ahead, |x| x < centre_m + length_m);
    }
}

/// How many of the increasing `xs` satisfy `before` (true up to some point, then false),
/// counting on from an earlier count `count` that did not overshoot.
fn count_while(xs: &[f64], mut count: usize, before: impl Fn(f64) -> bool) -> usize {
    while count < xs.len() && before(xs[count]) {
        count += 1;
    }
    count
}

/// The contour's rise P tabulated at steps δ = a_e/512 of the offset, for bounds that cost no
/// powers. P grows with the offset, so P(kδ) bounds P from below on [kδ, a_e]. For a convex
/// contour (c_e ≥ 1) its slope grows too: the chord slope over [(k − 1)δ, kδ] bounds P' from
/// below on [kδ, a_e], which also makes P(kδ) + that slope·(v − kδ) a closer lower bound of P
/// there, and the chord slope over [(k + 1)δ, (k + 2)δ] bounds P' from above on [0, (k + 1)δ].
struct RiseTable {
    steps_per_m: f64,
    convex: bool,
    rises_m: Vec<f64>,
    /// `slopes[k]`: the chord slope from (k − 1)δ to kδ, 0 for k = 0.
    slopes: Vec<f64>,
}

impl RiseTable {
    /// Steps over the semi-axis a_e (each 0.4 mm for a 0.2 m cam).
    const STEPS: usize = 512;

    fn new(cams: &Cams) -> Self {
        let steps_per_m = Self::STEPS as f64 / cams.length_m;
        let rises_m: Vec<f64> = (0..=Self::STEPS)
            .map(|k| cams.rise_at(k as f64 / steps_per_m))
            .collect();
        let chords = rises_m.windows(2).map(|w| (w[1] - w[0]) * steps_per_m);
        RiseTable {
            steps_per_m,
            convex: cams.order >= 1.0,
            slopes: std::iter::once(0.0).chain(chords).collect(),
            rises_m,
        }
    }

    fn step(&self, offset_m: f64) -> usize {
        ((offset_m * self.steps_per_m) as usize).min(Self::STEPS)
    }

    /// At most P(`offset_m`), `offset_m` ≥ 0, m.
    fn below(&self, offset_m: f64) -> f64 {
        let k = self.step(offset_m);
        if self.convex {
            let past = (offset_m - k as f64 / self.steps_per_m).max(0.0);
            self.rises_m[k] + self.slopes[k] * past
        } else {
            self.rises_m[k]
        }
    }

    /// For c_e ≥ 1, at most dP/dv anywhere at or beyond `offset_m` (≥ 0).
    fn slope_below(&self, offset_m: f64) -> f64 {
        self.slopes[self.step(offset_m)]
    }

    /// For c_e ≥ 1, at least dP/dv anywhere up to `offset_m` (≥ 0).
    fn slope_above(&self, offset_m: f64) -> f64 {
        let k = self.step(offset_m) + 2;
        self.slopes.get(k).copied().unwrap_or(f64::INFINITY)
    }
}

/// The highest of `values[first..=last]` for windows whose ends never move back: a queue of the
/// indices that can still be the highest, their values decreasing; amortised constant time.
#[derive(Debug, Default)]
struct SlidingMax {
    queue: VecDeque<usize>,
    next: usize,
}

impl SlidingMax {
    fn over(&mut self, values: &[f64], first: usize, last: usize) -> f64 {
        while self.next <= last {
            let value = values[self.next];
            while self.queue.back().is_some_and(|&i| values[i] <= value) {
                self.queue.pop_back();
            }
            self.queue.push_back(self.next);
            self.next += 1;
        }
        while self.queue.front().is_some_and(|&i| i < first) {
            self.queue.pop_front();
        }
        self.queue.front().map_or(f64::NEG_INFINITY, |&i| values[i])
    }
}

/// The edges where the road changes by more than `limit_m` within `base_m`, on the road between
/// `from_m` and `to_m`, in x order: D(x) = road(x + base) − road(x) for x in
/// [from, to − base], so D reads the road between `from_m` and `to_m` only.
fn steps_over(road: &Profile, base_m: f64, limit_m: f64, from_m: f64, to_m: f64) -> Vec<Step> {
    let (start, end) = (from_m, to_m - base_m);
    if end <= start {
        return Vec::new();
    }
    let xs = &road.x_m;
    let near = &xs[xs.partition_point(|&x| x <= start)..xs.partition_point(|&x| x < to_m)];
    let inside = |x: &f64| *x > start && *x < end;
    let shifted = near.iter().map(|x| x - base_m).filter(inside);
    let mut breaks: Vec<f64> = std::iter::once(start)
        .chain(shifted)
        .chain(near.iter().copied().filter(inside))
        .chain([end])
        .collect();
    // Two increasing runs: the sort merges them.
    breaks.sort_by(f64::total_cmp);
    let ahead = heights_along(road, breaks.iter().map(|x| x + base_m));
    let changes: Vec<f64> = heights_along(road, breaks.iter().copied())
        .iter()
        .zip(ahead)
        .map(|(here, ahead)| ahead - here)
        .collect();
    let mut steps: Vec<Step> = [1.0, -1.0]
        .into_iter()
        .flat_map(|sign| stretches_beyond(&breaks, &changes, sign, limit_m))
        .map(|(first, last)| Step {
            x_m: 0.5 * (first + last + base_m),
            rise_m: road.height_at(last + base_m) - road.height_at(first),
        })
        .collect();
    steps.sort_by(|p, q| p.x_m.total_cmp(&q.x_m));
    steps
}

/// The connected stretches of x where sign·D(x) > `limit`, with D linear between the breakpoints
/// `x` where it takes the values `d`.
fn stretches_beyond(x: &[f64], d: &[f64], sign: f64, limit: f64) -> Vec<(f64, f64)> {
    let mut stretches: Vec<(f64, f64)> = Vec::new();
    for i in 1..x.len() {
        let (p, q) = (x[i - 1], x[i]);
        let (over_p, over_q) = (sign * d[i - 1] - limit, sign * d[i] - limit);
        let crossing = || p + (q - p) * over_p / (over_p - over_q);
        let part = match (over_p > 0.0, over_q > 0.0) {
            (true, true) => (p, q),
            (true, false) => (p, crossing()),
            (false, true) => (crossing(), q),
            (false, false) => continue,
        };
        match stretches.last_mut() {
            Some(open) if open.1 == part.0 => open.1 = part.1,
            _ => stretches.push(part),
        }
    }
    stretches
}

/// The road's heights at the increasing `xs`, following them along the road's vertices.
fn heights_along(road: &Profile, xs: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut after = 0;
    xs.map(|x| {
        after = count_while(&road.x_m, after, |xi| xi <= x);
        interpolate_after(&road.x_m, &road.z_m, after, x)
    })
    .collect()
}

/// `from_m + k·spacing_m` up to `to_m`.
fn grid(from_m: f64, to_m: f64, spacing_m: f64) -> Result<Vec<f64>, String> {
    if !(from_m.is_finite() && to_m.is_finite() && from_m < to_m) {
        return Err(format!(
            "enveloping: the road stretch from {from_m} m to {to_m} m must run forward between \
             finite ends"
        ));
    }
    if !(spacing_m.is_finite() && spacing_m > 0.0 && spacing_m <= to_m - from_m) {
        return Err(format!(
            "enveloping: the spacing {spacing_m} m must be positive and at most the stretch's \
             length {} m",
            to_m - from_m
        ));
    }
    // The tolerance keeps the last sample when the length is a whole number of spacings but
    // the division rounds just below it.
    let intervals = ((to_m - from_m) / spacing_m + 1e-9).floor();
    if intervals >= MAX_SAMPLES as f64 {
        return Err(format!(
            "enveloping: {spacing_m} m spacing over {} m is more than {MAX_SAMPLES} samples",
            to_m - from_m
        ));
    }
    Ok((0..=intervals as usize)
        .map(|k| from_m + k as f64 * spacing_m)
        .collect())
}

fn check_road(road: &Profile) -> Result<(), String> {
    let (xs, zs) = (&road.x_m, &road.z_m);
    if xs.len() != zs.len() || xs.len() < 2 {
        return Err(format!(
            "enveloping: the road needs at least two samples with one height each ({} x, {} z)",
            xs.len(),
            zs.len()
        ));
    }
    if xs.iter().chain(zs).any(|v| !v.is_finite()) {
        return Err("enveloping: the road has a sample that is not a finite number".into());
    }
    match xs.windows(2).find(|w| w[1] <= w[0]) {
        Some(w) => Err(format!(
            "enveloping: the road's x does not increase ({} m after {} m)",
            w[1], w[0]
        )),
        None => Ok(()),
    }
}

/// The road's gradient at `x`: of the segment starting at or before `x`, 0 beyond the ends.
fn gradient_at(road: &Profile, x: f64) -> f64 {
    let (xs, zs) = (&road.x_m, &road.z_m);
    match xs.partition_point(|&xi| xi <= x) {
        k if k == 0 || k >= xs.len() => 0.0,
        k => (zs[k] - zs[k - 1]) / (xs[k] - xs[k - 1]),
    }
}

fn effective_road(
    x_m: Vec<f64>,
    height_m: Vec<f64>,
    slope_rad: Vec<f64>,
    steps_over_max: Vec<Step>,
) -> EffectiveRoad {
    let curvature_per_m = derivative(&x_m, &slope_rad);
    EffectiveRoad {
        x_m,
        height_m,
        slope_rad,
        curvature_per_m,
        steps_over_max,
    }
}

/// dy/dx by central differences, one-sided at the ends (at least two samples).
fn derivative(x: &[f64], y: &[f64]) -> Vec<f64> {
    let last = x.len() - 1;
    (0..=last)
        .map(|k| {
            let (i, j) = (k.saturating_sub(1), (k + 1).min(last));
            (y[j] - y[i]) / (x[j] - x[i])
        })
        .collect()
}
