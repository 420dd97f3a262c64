//! Obstacle enveloping (MF-Swift tandem of elliptical cams): a flat road felt as it is, a long
//! ramp felt at its slope raised by the cam's closed-form offset, the smoothing at a ramp's kinks,
//! the single-cam closed form over a sharp step, steps over ELLIPS_MAX_STEP reported once per
//! edge, point contact, the shipped cleat-and-step road, a brute-force search over a random road,
//! and bad input refused with a message.

use crate::common;

use trackside::ride::road::{Profile, parse_profile};
use trackside::tyre::envelope::{Cams, EffectiveRoad, envelop, point_contact};

fn road(points: &[(f64, f64)]) -> Profile {
    Profile {
        x_m: points.iter().map(|p| p.0).collect(),
        z_m: points.iter().map(|p| p.1).collect(),
    }
}

fn shipped(name: &str) -> Profile {
    let path = common::root().join("assets/roads").join(name);
    parse_profile(&std::fs::read_to_string(&path).unwrap(), name).unwrap()
}

/// A 16-inch Formula Student tyre's cams: a_e = b_e = R0 = 0.2032 m, c_e = 1.8, l_s = 0.02 m.
fn fs_cams(max_step_m: f64) -> Cams {
    Cams {
        length_m: 0.2032,
        height_m: 0.2032,
        order: 1.8,
        shift_m: 0.02,
        max_step_m,
    }
}

/// The cam contour's rise above its lowest point at offset v, written here from the
/// super-ellipse apart from trackside: b·(1 − (1 − |v/a|^c)^(1/c)).
fn rise(cams: &Cams, v: f64) -> f64 {
    let u = (v / cams.length_m).abs();
    cams.height_m * (1.0 - (1.0 - u.powf(cams.order)).powf(1.0 / cams.order))
}

/// Where a cam touches a long incline of `slope`, as u = v/a_e in (0, 1): the root of the
/// first-order condition s·a_e = dP/du = b_e·u^(c−1)·(1 − u^c)^(1/c − 1), by bisection (the right
/// side grows from 0 to ∞ on (0, 1) for c > 1).
fn touching_u(cams: &Cams, slope: f64) -> f64 {
    let c = cams.order;
    let condition = |u: f64| {
        slope.abs() * cams.length_m
            - cams.height_m * u.powf(c - 1.0) * (1.0 - u.powf(c)).powf(1.0 / c - 1.0)
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if condition(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// f*(s) = max over u in [−1, 1] of [|s|·a_e·u − P(a_e·u)]: how far a cam resting on a long
/// incline sits above the road under its lowest point.
fn f_star(cams: &Cams, slope: f64) -> f64 {
    let u = touching_u(cams, slope);
    slope.abs() * cams.length_m * u - rise(cams, cams.length_m * u)
}

fn samples(effective: &EffectiveRoad) -> impl Iterator<Item = (f64, f64, f64, f64)> + '_ {
    (0..effective.x_m.len()).map(|k| {
        (
            effective.x_m[k],
            effective.height_m[k],
            effective.slope_rad[k],
            effective.curvature_per_m[k],
        )
    })
}

#[test]
fn a_flat_road_is_felt_exactly_as_it_is() {
    let h = 0.0371;
    let flat = road(&[(0.0, h), (2.5, h), (6.0, h), (10.0, h)]);
    for order in [1.0, 1.8, 2.0] {
        let cams = Cams {
            order,
            ..fs_cams(0.025)
        };
        let effective = envelop(&flat, &cams, -1.0, 11.0, 0.01).unwrap();
        assert_eq!(effective.x_m.len(), 1201);
        for (x, height, slope, curvature) in samples(&effective) {
            assert_eq!(
                (height, slope, curvature),
                (h, 0.0, 0.0),
                "c = {order}, x = {x}"
            );
        }
        assert!(effective.steps_over_max.is_empty());
    }
}

#[test]
fn far_from_its_ends_a_long_ramp_is_felt_at_its_slope_raised_by_the_cam() {
    // Spacings a whole number of tandem bases (0.04 m) and not.
    let cases = [
        (0.05, 1.8, 0.0025),
        (0.05, 2.0, 0.003),
        (-0.03, 1.8, 0.0025),
        (0.2, 1.5, 0.003),
    ];
    for (slope, order, spacing) in cases {
        let cams = Cams {
            length_m: 0.3,
            height_m: 0.25,
            order,
            shift_m: 0.04,
            max_step_m: 0.025,
        };
        let ramp = road(&[(0.0, 0.0), (20.0, 20.0 * slope)]);
        let effective = envelop(&ramp, &cams, 0.0, 20.0, spacing).unwrap();
        let (clear, raised) = (cams.length_m + 0.5 * cams.shift_m, f_star(&cams, slope));
        assert!(raised > 0.0);
        let mut checked = 0;
        for (x, height, beta, curvature) in samples(&effective) {
            if x > clear + 1e-9 && x < 20.0 - clear - 1e-9 {
                assert!(
                    (beta - slope.atan()).abs() < 1e-9,
                    "s = {slope}, x = {x}: β {beta}"
                );
                let expected = ramp.height_at(x) + raised;
                assert!(
                    (height - expected).abs() < 1e-6,
                    "s = {slope}, c = {order}, x = {x}: {height} vs {expected}"
                );
                assert!(curvature.abs() < 1e-6, "x = {x}: {curvature}");
                checked += 1;
            }
        }
        assert!(checked > 6000, "{checked}");
        assert!(effective.steps_over_max.is_empty());
    }
}

#[test]
fn near_a_kink_the_ramp_is_smoothed_only_within_a_cam_length() {
    let cams = Cams {
        length_m: 0.3,
        height_m: 0.25,
        order: 1.8,
        shift_m: 0.04,
        max_step_m: 0.025,
    };
    let (slope, top) = (0.05, 20.0);
    // Level, a ramp from 0 to 20 m, level again.
    let ramp = road(&[(0.0, 0.0), (top, top * slope)]);
    let effective = envelop(&ramp, &cams, -1.0, 21.0, 0.0025).unwrap();
    let (raised, touch_m) = (
        f_star(&cams, slope),
        cams.length_m * touching_u(&cams, slope),
    );
    let (half, zone) = (0.5 * cams.shift_m, cams.length_m + 0.5 * cams.shift_m);
    // One cam with its lowest point at y. Where the level road turns up (r = max(0, s·x)) it
    // rests at max(0, s·y + f*). Below the top corner (r = min(s·x, H)) it rests on the ramp's
    // inside while its touching point is below the corner, on the corner itself, or on the road
    // under it; past the corner on the level top.
    let cam = |y: f64| {
        if y < 0.5 * top {
            (slope * y + raised).max(0.0)
        } else if y >= top {
            top * slope
        } else {
            let on_ramp = if y + touch_m < top {
                slope * y + raised
            } else {
                slope * y
            };
            let on_corner = if top - y <= cams.length_m {
                top * slope - rise(&cams, top - y)
            } else {
                f64::NEG_INFINITY
            };
            on_ramp.max(on_corner)
        }
    };
    // Far from both kinks: level, the ramp raised by f*, level again.
    let far_field = |x: f64| {
        if x < 0.0 {
            0.0
        } else if x < top {
            slope * x + raised
        } else {
            top * slope
        }
    };
    let mut smoothed = [false; 2];
    for (x, height, _, _) in samples(&effective) {
        let expected = 0.5 * (cam(x + half) + cam(x - half));
        assert!(
            (height - expected).abs() < 1e-9,
            "x = {x}: {height} vs {expected}"
        );
        let kink = if x < 0.5 * top { 0.0 } else { top };
        let off = (height - far_field(x)).abs();
        if (x - kink).abs() > zone + 1e-9 {
            assert!(
                off < 1e-9,
                "x = {x}: {height} is off the far field by {off}"
            );
        } else if off > 1e-5 {
            smoothed[usize::from(kink > 0.0)] = true;
        }
    }
    assert_eq!(smoothed, [true, true], "both kinks are smoothed");
}

#[test]
fn a_sharp_step_below_the_maximum_follows_the_single_cam_closed_form() {
    let cams = fs_cams(0.025);
    let (edge, step) = (3.0, 0.01);
    // A vertical edge: a 0.1 mm ramp whose top corner is at `edge`.
    let stepped = road(&[(0.0, 0.0), (edge - 1e-4, 0.0), (edge, step), (6.0, step)]);
    let effective = envelop(&stepped, &cams, 2.0, 4.0, 0.0005).unwrap();
    // One cam whose lowest point is d = edge − y before the corner rests on the corner,
    // max(0, H − P(d)), once d ≤ a_e; on the top once past it.
    let cam = |y: f64| {
        let d = edge - y;
        if d <= 0.0 {
            step
        } else if d <= cams.length_m {
            (step - rise(&cams, d)).max(0.0)
        } else {
            0.0
        }
    };
    let half = 0.5 * cams.shift_m;
    let mut previous = f64::NEG_INFINITY;
    for (x, height, _, _) in samples(&effective) {
        let expected = 0.5 * (cam(x + half) + cam(x - half));
        assert!(
            (height - expected).abs() < 1e-9,
            "x = {x}: {height} vs {expected}"
        );
        assert!(
            height >= previous,
            "x = {x}: falls from {previous} to {height}"
        );
        previous = height;
        if x < edge - cams.length_m - half {
            assert_eq!(height, 0.0, "x = {x}");
        }
        if x > edge + half {
            assert_eq!(height, step, "x = {x}");
        }
    }
    // The cam starts to rise before the edge, where P(d) = H: d = a·(1 − (1 − H/b)^c)^(1/c).
    let c = cams.order;
    let first_touch = cams.length_m * (1.0 - (1.0 - step / cams.height_m).powf(c)).powf(1.0 / c);
    let rising = effective.at(edge - half - first_touch + 1e-3).0;
    assert!(rising > 0.0 && effective.at(edge - half - first_touch - 1e-3).0 == 0.0);
    assert!(effective.steps_over_max.is_empty());
}

#[test]
fn steps_over_the_maximum_are_reported_once_per_edge_and_ramps_are_not() {
    let cams = fs_cams(0.025);
    let rise_m = 0.03;
    let kerb = road(&[
        (0.0, 0.0),
        (5.0, 0.0),
        (5.0 + 1e-4, rise_m),
        (8.0, rise_m),
        (8.0 + 1e-4, 0.0),
        (12.0, 0.0),
    ]);
    let effective = envelop(&kerb, &cams, 0.0, 12.0, 0.0025).unwrap();
    let steps = &effective.steps_over_max;
    assert_eq!(steps.len(), 2, "{steps:?}");
    for (step, (x, rise)) in steps.iter().zip([(5.0, rise_m), (8.0, -rise_m)]) {
        assert!((step.x_m - x).abs() < cams.shift_m, "{step:?}");
        assert!((step.rise_m - rise).abs() < 1e-12, "{step:?}");
    }
    // A 2 m ramp rising five maximum steps changes by 0.0625·l_s within any tandem base.
    let ramp = road(&[
        (0.0, 0.0),
        (3.0, 0.0),
        (5.0, 5.0 * cams.max_step_m),
        (8.0, 0.125),
    ]);
    let gentle = envelop(&ramp, &cams, 0.0, 8.0, 0.0025).unwrap();
    assert!(
        gentle.steps_over_max.is_empty(),
        "{:?}",
        gentle.steps_over_max
    );
}

#[test]
fn point_contact_is_the_road_itself() {
    let bumpy = road(&[(0.0, 0.0), (1.0, 0.0), (3.0, 0.1), (4.0, 0.04), (6.0, 0.04)]);
    let point = point_contact(&bumpy, -0.5, 6.5, 0.01).unwrap();
    for (x, height, slope, _) in samples(&point) {
        assert_eq!(height, bumpy.height_at(x), "x = {x}");
        if [1.0, 3.0, 4.0]
            .iter()
            .any(|corner| (x - corner).abs() < 1e-9)
        {
            continue;
        }
        let gradient: f64 = if x > 1.0 && x < 3.0 {
            0.1 / 2.0
        } else if x > 3.0 && x < 4.0 {
            -0.06
        } else {
            0.0
        };
        assert!((slope - gradient.atan()).abs() < 1e-12, "x = {x}: {slope}");
    }
    assert!(point.steps_over_max.is_empty());
}

#[test]
fn the_shipped_cleat_is_bridged_and_spread_and_only_its_edges_exceed_a_12_mm_limit() {
    let cleat = shipped("cleat-step.csv");
    let (height, top_from, top_to) = (0.015, 5.005, 5.095);
    let cams = fs_cams(0.025);
    let effective = envelop(&cleat, &cams, 0.0, 20.0, 0.0005).unwrap();
    let point = point_contact(&cleat, 0.0, 20.0, 0.0005).unwrap();
    let over_cleat = |e: &EffectiveRoad| {
        samples(e)
            .filter(|s| s.0 > 4.0 && s.0 < 6.0)
            .map(|s| s.1)
            .collect::<Vec<_>>()
    };
    let peak = |heights: &[f64]| heights.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(peak(&over_cleat(&point)), height);
    // The cleat's flat top (90 mm) is longer than the tandem's base (20 mm): both cams can sit
    // on it, so the enveloped peak reaches the cleat's height but no further.
    assert!((peak(&over_cleat(&effective)) - height).abs() < 1e-12);
    // Bridging: just inside the top's corners the rear (or front) cam still hangs over the edge,
    // so the tyre feels less than the road there.
    for x in [top_from + 0.002, top_to - 0.002] {
        let felt = effective.at(x).0;
        assert!(felt < cleat.height_at(x) - 1e-6, "x = {x}: {felt}");
    }
    // Spreading: the front cam touches the top corner once it is within d of it, P(d) = H, so
    // the effective height is non-zero over the top's 90 mm, plus 2·d, plus l_s.
    let c = cams.order;
    let d = cams.length_m * (1.0 - (1.0 - height / cams.height_m).powf(c)).powf(1.0 / c);
    let felt: Vec<f64> = samples(&effective)
        .filter(|s| s.0 > 4.0 && s.0 < 6.0 && s.1 > 0.0)
        .map(|s| s.0)
        .collect();
    let (start, end) = (felt[0], felt[felt.len() - 1]);
    let half = 0.5 * cams.shift_m;
    assert!((start - (top_from - d - half)).abs() < 1e-3, "{start}");
    assert!((end - (top_to + d + half)).abs() < 1e-3, "{end}");
    assert!(end - start > 0.1 + 0.1, "{}", end - start);
    assert!(effective.steps_over_max.is_empty());
    // With a 12 mm limit the cleat's 15 mm edges (5 mm ramps) are steps, at their middles; the
    // 10 mm step at 12 m is not.
    let strict = envelop(&cleat, &fs_cams(0.012), 0.0, 20.0, 0.0025).unwrap();
    let steps = &strict.steps_over_max;
    assert_eq!(steps.len(), 2, "{steps:?}");
    for (step, (x, rise)) in steps.iter().zip([(5.0025, height), (5.0975, -height)]) {
        assert!((step.x_m - x).abs() < 1e-9, "{step:?}");
        assert!((step.rise_m - rise).abs() < 1e-12, "{step:?}");
    }
}

/// A rough, irregularly sampled road of the test's own: 5-25 mm between samples, heights
/// within ±12 mm, from a linear congruential generator.
fn gravel() -> Profile {
    let mut state: u64 = 2004;
    let mut unit = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut x_m, mut z_m, mut x) = (Vec::new(), Vec::new(), 0.0);
    while x < 4.0 {
        x_m.push(x);
        z_m.push(0.024 * (unit() - 0.5));
        x += 0.005 + 0.02 * unit();
    }
    Profile { x_m, z_m }
}

#[test]
fn on_random_roads_the_cams_rest_where_a_brute_force_search_puts_them() {
    let wide = Cams {
        length_m: 0.4,
        order: 2.0,
        ..fs_cams(0.025)
    };
    let blunt = Cams {
        order: 1.0,
        ..fs_cams(0.025)
    };
    // Spacings a whole number of tandem bases (0.02 m) and not.
    let cases = [
        (shipped("b-class-sample.csv"), fs_cams(0.025), 10.0, 0.01),
        (shipped("b-class-sample.csv"), wide, 10.0, 0.007),
        (gravel(), fs_cams(0.025), 0.5, 0.005),
        (gravel(), wide, 0.5, 0.007),
        (gravel(), blunt, 0.5, 0.01),
    ];
    for (random, cams, from, spacing) in cases {
        let effective = envelop(&random, &cams, from, from + 1.0, spacing).unwrap();
        let half = 0.5 * cams.shift_m;
        // Every road vertex within a_e and the road on a 0.1 mm grid between: at most about
        // 4e-8 m below the true resting height.
        let brute = |y: f64| {
            let steps = (2.0 * cams.length_m / 100e-6).round() as i64;
            let grid = (0..=steps).map(|i| y - cams.length_m + i as f64 * 100e-6);
            let vertices = random.x_m.iter().copied();
            grid.chain(vertices.filter(|x| (x - y).abs() <= cams.length_m))
                .map(|x| random.height_at(x) - rise(&cams, x - y))
                .fold(f64::NEG_INFINITY, f64::max)
        };
        for (x, height, slope, _) in samples(&effective) {
            let (front, rear) = (brute(x + half), brute(x - half));
            let expected = 0.5 * (front + rear);
            assert!(
                height >= expected - 1e-12 && height - expected < 1e-7,
                "c = {}, x = {x}: {height} vs {expected}",
                cams.order
            );
            let beta = ((front - rear) / cams.shift_m).atan();
            assert!((slope - beta).abs() < 1e-5, "x = {x}: {slope} vs {beta}");
        }
    }
}

#[test]
fn effective_roads_interpolate_between_samples_and_hold_their_ends() {
    let effective = EffectiveRoad {
        x_m: vec![0.0, 1.0, 2.0],
        height_m: vec![0.0, 0.01, 0.03],
        slope_rad: vec![0.1, 0.2, 0.0],
        curvature_per_m: vec![1.0, -1.0, 3.0],
        steps_over_max: Vec::new(),
    };
    let close = |got: (f64, f64, f64), want: [f64; 3]| {
        let got = [got.0, got.1, got.2];
        assert!(
            got.iter().zip(want).all(|(g, w)| (g - w).abs() < 1e-15),
            "{got:?} vs {want:?}"
        );
    };
    close(effective.at(0.5), [0.005, 0.15, 0.0]);
    close(effective.at(1.75), [0.025, 0.05, 2.0]);
    close(effective.at(-3.0), [0.0, 0.1, 1.0]);
    close(effective.at(7.0), [0.03, 0.0, 3.0]);
}

#[test]
fn bad_input_is_refused_with_a_message_not_a_panic() {
    let flat = road(&[(0.0, 0.0), (10.0, 0.0)]);
    let cams = fs_cams(0.025);
    let refused = |result: Result<EffectiveRoad, String>, word: &str| {
        let message = result.unwrap_err();
        assert!(message.contains(word), "{message} should name {word}");
    };
    for spacing in [0.0, -0.01, f64::NAN, f64::INFINITY, 20.0] {
        refused(envelop(&flat, &cams, 0.0, 10.0, spacing), "spacing");
        refused(point_contact(&flat, 0.0, 10.0, spacing), "spacing");
    }
    refused(envelop(&flat, &cams, 5.0, 5.0, 0.01), "forward");
    refused(envelop(&flat, &cams, 6.0, 5.0, 0.01), "forward");
    refused(envelop(&flat, &cams, f64::NAN, 5.0, 0.01), "forward");
    refused(envelop(&flat, &cams, 0.0, 10.0, 1e-6), "samples");
    let bad_cams = [
        (
            Cams {
                length_m: 0.0,
                ..cams
            },
            "length",
        ),
        (
            Cams {
                height_m: -0.2,
                ..cams
            },
            "height",
        ),
        (Cams { order: 0.0, ..cams }, "order"),
        (
            Cams {
                shift_m: f64::NAN,
                ..cams
            },
            "shift",
        ),
        (
            Cams {
                max_step_m: 0.0,
                ..cams
            },
            "step",
        ),
        (
            Cams {
                max_step_m: f64::NAN,
                ..cams
            },
            "step",
        ),
    ];
    for (bad, word) in bad_cams {
        refused(envelop(&flat, &bad, 0.0, 10.0, 0.01), word);
    }
    let backwards = road(&[(0.0, 0.0), (2.0, 0.0), (1.0, 0.0)]);
    refused(envelop(&backwards, &cams, 0.0, 1.0, 0.01), "increase");
    let short = Profile {
        x_m: vec![0.0, 1.0],
        z_m: vec![0.0],
    };
    refused(point_contact(&short, 0.0, 1.0, 0.01), "two samples");
    let empty = Profile {
        x_m: Vec::new(),
        z_m: Vec::new(),
    };
    refused(envelop(&empty, &cams, 0.0, 1.0, 0.01), "two samples");
}

/// `cargo test --release --test suite tyre_envelope:: -- --ignored --nocapture`: the time to
/// envelop 10 m at 2.5 mm (printed, not asserted), with l_s a whole number of spacings (each cam
/// height found once) and not (found twice).
#[test]
#[ignore = "a timing probe to run by hand; it asserts nothing"]
fn time_enveloping_10_m_at_2_5_mm() {
    let roads = [("b-class-sample.csv", 20.0), ("cleat-step.csv", 2.0)];
    for (name, from) in roads {
        let profile = shipped(name);
        for (length_m, shift_m) in [(0.2032, 0.02), (0.4, 0.02), (0.2032, 0.021), (0.4, 0.021)] {
            let cams = Cams {
                length_m,
                shift_m,
                ..fs_cams(0.025)
            };
            let runs = 200;
            let started = std::time::Instant::now();
            for _ in 0..runs {
                std::hint::black_box(envelop(&profile, &cams, from, from + 10.0, 0.0025).unwrap());
            }
            let each = started.elapsed() / runs;
            println!("{name}, a_e = {length_m} m, l_s = {shift_m} m: {each:?} per 10 m at 2.5 mm");
        }
    }
}
