//! The ride analysis on the tyres' enveloped road (`ride.tyre_contact = "enveloped"`): point
//! contact unchanged, long waves felt as they are, the shipped cleat-and-step road, short and long
//! bumps, steps over ELLIPS_MAX_STEP reported, enveloping errors reported, the random road left
//! alone, and the Ride screen saying which contact it shows.

use crate::common;

use std::f64::consts::PI;

use common::tui::{screen, show};
use trackside::ride::contact::{Contact, bump_profile, envelop_road};
use trackside::ride::model::HalfCar;
use trackside::ride::road::{Profile, RoadInput, read_profile};
use trackside::ride::time::{TimeRoad, TimeRun};
use trackside::ride::{Evaluator, OUTPUT_KEYS, Ride, RideInputs, Solution};
use trackside::setup;
use trackside::setup::choice::{RoadKind, TyreContact};
use trackside::tui::app::App;
use trackside::tui::screens::ride::RideScreen;
use trackside::tyre::envelope::Cams;

const CLEAT: &str = "../assets/roads/cleat-step.csv";

fn overrides(sets: &[&str]) -> Vec<setup::Override> {
    sets.iter().map(|s| s.parse().unwrap()).collect()
}

fn inputs(name: &str, sets: &[&str]) -> RideInputs {
    let file = setup::load(&common::setup_path(name), &overrides(sets)).unwrap();
    RideInputs::of(&file.setup)
}

/// `name` with `tyre_contact` and `sets`.
fn with_contact(name: &str, contact: &str, sets: &[&str]) -> RideInputs {
    let key = format!("ride.tyre_contact={contact}");
    inputs(name, &[sets, &[key.as_str()]].concat())
}

fn solution(ride: &Ride) -> &Solution {
    ride.solution.as_ref().unwrap_or_else(|e| panic!("{e}"))
}

/// The run at the setup's dampers on the setup's road, as the analysis prepares it.
fn run(inputs: &RideInputs) -> TimeRun {
    let car = HalfCar::of(inputs).unwrap();
    match Evaluator::of(inputs, &car).unwrap() {
        Evaluator::Time(road) => road.run(&car, inputs.dampers()),
        Evaluator::Frequency(_) => panic!("a profile or bump is run in the time domain"),
    }
}

fn cams(inputs: &RideInputs) -> [Cams; 2] {
    inputs.contact.cams().unwrap().expect("enveloped contact")
}

/// Heights above `level_m` of an effective road: the highest, and the length of road it rises
/// over (first to last sample above `level_m`).
fn peak_and_span(x_m: &[f64], height_m: &[f64], level_m: f64) -> (f64, f64) {
    let above: Vec<f64> = x_m
        .iter()
        .zip(height_m)
        .filter(|(_, h)| **h > level_m)
        .map(|(x, _)| *x)
        .collect();
    let peak = height_m.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (peak, above.last().unwrap() - above.first().unwrap())
}

#[test]
fn point_contact_is_the_raw_road_as_before_the_key() {
    // The setup as it was written before `tyre_contact` existed: the loader accepts it (the
    // key is optional) and it gets point contact.
    let path = common::setup_path("fs-ev.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let without: String = text
        .lines()
        .filter(|l| !l.trim_start().starts_with("tyre_contact"))
        .map(|l| format!("{l}\n"))
        .collect();
    assert!(!without.contains("tyre_contact"));
    let profile = read_profile(CLEAT, &common::root().join("setups")).unwrap();
    let roads: [(RoadKind, &[&str]); 3] = [
        (RoadKind::Iso8608, &[]),
        (
            RoadKind::Profile,
            &[
                "ride.road=profile",
                "ride.road_profile=../assets/roads/cleat-step.csv",
            ],
        ),
        (RoadKind::Bump, &["ride.road=bump"]),
    ];
    for (kind, sets) in roads {
        let base = setup::base_dir_of(Some(&path));
        let (mut old, _) = setup::parse("old.toml", &without, &base, &overrides(sets))
            .unwrap_or_else(|p| panic!("{p}"));
        assert_eq!(old.ride.tyre_contact, TyreContact::Point);
        old.ride.road_profile = Some(CLEAT.into());
        let problems = setup::files::attach(&mut old, &base);
        assert!(problems.is_empty(), "{problems:?}");
        let old = RideInputs::of(&old);
        let point = with_contact("fs-ev.toml", "point", sets);
        assert_eq!(old.contact, Contact::Point);
        // The analysis is a function of its inputs alone: equal inputs give equal rides.
        assert_eq!(old, point, "{kind:?}");
        // The wheels roll on the raw road itself: the plain profile or bump run.
        let car = HalfCar::of(&point).unwrap();
        let v = point.speed_mps;
        let raw = match &point.road {
            RoadInput::Iso8608 { .. } => continue,
            RoadInput::Profile { .. } => TimeRoad::profile(&car, &profile, v).unwrap(),
            RoadInput::Bump { height_m, length_m } => {
                TimeRoad::bump(&car, *height_m, *length_m, v).unwrap()
            }
        };
        let dampers = point.dampers();
        assert_eq!(run(&point), raw.run(&car, dampers), "{kind:?}");
        if kind == RoadKind::Profile {
            let ride = Ride::of(&point);
            assert_eq!(Ride::of(&old), ride);
            assert_eq!(ride.road, point.road.describe());
            assert!(solution(&ride).road_notes().is_empty());
            assert_eq!(solution(&ride).baseline.rms, raw.run(&car, dampers).rms);
        }
    }
}

#[test]
fn a_long_wave_is_felt_as_it_is() {
    // 10 m wavelength, 10 mm amplitude: the road's radius of curvature is at least
    // λ²/(4π²·A) = 253 m, against cams of 0.2-0.33 m and contact patches of 5-9 cm, so the cams
    // rest on it as a point would, to a few µm.
    let x_m: Vec<f64> = (0..=3000).map(|k| k as f64 * 0.02).collect();
    let z_m = x_m
        .iter()
        .map(|x| 0.01 * (2.0 * PI * x / 10.0).sin())
        .collect();
    let sine = RoadInput::Profile {
        file: "sine-10m.csv".into(),
        profile: Ok(Profile { x_m, z_m }),
    };
    for name in ["fs-ev.toml", "audi-r8-ride.toml"] {
        let mut enveloped = with_contact(name, "enveloped", &[]);
        enveloped.road = sine.clone();
        let point = RideInputs {
            contact: Contact::Point,
            ..enveloped.clone()
        };
        let car = HalfCar::of(&point).unwrap();
        let (p, e) = (
            Evaluator::of(&point, &car).unwrap(),
            Evaluator::of(&enveloped, &car).unwrap(),
        );
        // The setup's dampers and ζ = 0.2, 0.4 and 0.8 of each axle's critical damping.
        let dampers = [0.2, 0.4, 0.8].map(|zeta| point.critical().map(|c| zeta * c));
        for d in std::iter::once(point.dampers()).chain(dampers) {
            let (p, e) = (p.rms(&car, d), e.rms(&car, d));
            for (key, (p, e)) in OUTPUT_KEYS.iter().zip(p.iter().zip(e)) {
                let ratio = e / p;
                assert!((ratio - 1.0).abs() < 0.01, "{name} {d:?} {key}: {ratio}");
            }
        }
    }
}

#[test]
fn the_cleat_is_softened_where_the_wheel_can_follow_it() {
    // At 5 km/h the wheel-hop wavelength v/f_hop (9 cm for the FS car's 16 Hz, 10 cm for the
    // R8's 14 Hz) is about the cleat's length: the wheel follows the road, point contact's 5 mm
    // edge ramps are steps to it, and the tyres' enveloped edges are ramps 75-100 mm long.
    // Every peak and RMS value of tyre force and body acceleration falls.
    for name in ["fs-ev.toml", "audi-r8-ride.toml"] {
        let sets = [
            "ride.road=profile",
            "ride.road_profile=../assets/roads/cleat-step.csv",
            "ride.speed_kmh=5",
        ];
        let point = run(&with_contact(name, "point", &sets));
        let enveloped = run(&with_contact(name, "enveloped", &sets));
        for (i, key) in OUTPUT_KEYS.iter().enumerate().take(4) {
            let (p, e) = (point.largest[i], enveloped.largest[i]);
            assert!(e < 0.9 * p, "{name} {key} peak {e} vs {p}");
            let (p, e) = (point.rms[i], enveloped.rms[i]);
            assert!(e < 0.9 * p, "{name} {key} RMS {e} vs {p}");
        }
    }
}

#[test]
fn at_speed_the_cleat_is_an_impulse_the_cams_widen() {
    // At the FS car's 60 km/h the wheel-hop wavelength is 1.0 m: the 0.1 m cleat passes in 6 ms,
    // too fast for the wheel, so the tyre is squeezed by nearly the whole cleat height either
    // way and its peak force falls only a little with enveloping. The car then answers the
    // cleat's impulse, which grows with its area ∫w dx: each cam rests at or above the road
    // under its lowest point and touches the cleat's corners before and after it, so the
    // enveloped cleat has the same 15 mm top but is wider, and the RMS values rise.
    let sets = [
        "ride.road=profile",
        "ride.road_profile=../assets/roads/cleat-step.csv",
    ];
    let point = run(&with_contact("fs-ev.toml", "point", &sets));
    let enveloped = run(&with_contact("fs-ev.toml", "enveloped", &sets));
    for (i, key) in OUTPUT_KEYS.iter().enumerate().take(4) {
        let (p, e) = (point.largest[i], enveloped.largest[i]);
        if i < 2 {
            assert!(e < p && e > 0.8 * p, "{key} peak {e} vs {p}");
        }
        let (p, e) = (point.rms[i], enveloped.rms[i]);
        assert!(e > p, "{key} RMS {e} vs {p}");
    }
}

/// The cam contour's rise above its lowest point at offset v, from the super-ellipse
/// |x/a|^c + |y/b|^c = 1 written here apart from trackside: b·(1 − (1 − |v/a|^c)^(1/c)).
fn rise(cams: &Cams, v: f64) -> f64 {
    let u = (v / cams.length_m).abs();
    cams.height_m * (1.0 - (1.0 - u.powf(cams.order)).powf(1.0 / cams.order))
}

#[test]
fn a_short_bump_is_enveloped_lower_and_longer_a_long_one_is_not() {
    // Bounds for a bump of height h over L, with the tandem's cams l_s/2 either side of the
    // wheel centre. Centred on the top, each cam rests at or above the top less its contour's
    // rise l_s/2 away, and below h (the road is below h elsewhere): h − P(l_s/2) ≤ peak < h.
    // Each cam rests at or above the road under its lowest point, so the effective bump is
    // above zero from l_s/2 before the bump to l_s/2 after it: at least L + l_s long.
    let (h, spacing) = (0.02, 1e-3);
    let fs = with_contact("fs-ev.toml", "enveloped", &[]);
    for cams in cams(&fs) {
        let lowest = h - rise(&cams, 0.5 * cams.shift_m);
        let longer = |length_m: f64| length_m + cams.shift_m - 2.0 * spacing;
        // 20 mm over 0.1 m.
        let short = envelop_road(&bump_profile(h, 0.1), &cams, spacing).unwrap();
        let (peak, span) = peak_and_span(&short.x_m, &short.height_m, 0.0);
        assert!(peak < h && peak >= lowest, "short bump peak {peak}");
        assert!(span > longer(0.1), "short bump span {span}");
        // 20 mm over 3 m: the top's radius L²/(2π²·h) is 23 m, the cams rest on it as a point
        // would, and the bump is hardly longer.
        let long = envelop_road(&bump_profile(h, 3.0), &cams, spacing).unwrap();
        let (peak, span) = peak_and_span(&long.x_m, &long.height_m, 0.0);
        assert!((peak / h - 1.0).abs() < 0.02, "long bump peak {peak}");
        assert!(span > longer(3.0) && span < 3.1, "long bump span {span}");
    }
    // And the ride over the long bump is the point-contact ride, within 2 %.
    let sets = ["ride.road=bump", "ride.bump_length_m=3"];
    let point = run(&with_contact("fs-ev.toml", "point", &sets));
    let enveloped = run(&with_contact("fs-ev.toml", "enveloped", &sets));
    for (i, key) in OUTPUT_KEYS.iter().enumerate() {
        let ratio = enveloped.rms[i] / point.rms[i];
        assert!((ratio - 1.0).abs() < 0.02, "{key}: {ratio}");
    }
}

#[test]
fn steps_over_ellips_max_step_are_reported() {
    // The FS slick's file gives no ELLIPS_MAX_STEP: the estimate is the MF-Swift sample's 25 mm
    // scaled by R0, 25 × 0.2032/0.3943 = 12.9 mm. The cleat's 15 mm edges (5 mm ramps, their
    // middles at 5.0025 m and 5.0975 m) are over it; the 10 mm step at 12 m is not.
    let fs = with_contact(
        "fs-ev.toml",
        "enveloped",
        &[
            "ride.road=profile",
            "ride.road_profile=../assets/roads/cleat-step.csv",
        ],
    );
    let ride = Ride::of(&fs);
    let s = solution(&ride);
    assert!(
        ride.road.contains("(enveloped by the tyres)"),
        "{}",
        ride.road
    );
    let edges = "15 mm step up at 5.00 m, 15 mm step down at 5.10 m are over ELLIPS_MAX_STEP \
                 12.9 mm";
    // Front and rear tyres are alike but carry different loads, so their cams differ.
    let notes = s.road_notes();
    assert_eq!(notes, [format!("front: {edges}"), format!("rear: {edges}")]);
    let json = ride.json();
    assert_eq!(json["road_notes"][0].as_str(), Some(notes[0].as_str()));
    let travel = ride.tables.iter().find(|t| t.id == "ride_travel").unwrap();
    let run_cell = format!("{:?}", travel.rows[0].last().unwrap());
    assert!(run_cell.contains(&format!("front: {edges}")), "{run_cell}");
}

#[test]
fn an_enveloping_error_is_reported_not_a_panic() {
    let sets = ["ride.road=bump"];
    let mut fs = with_contact("fs-ev.toml", "enveloped", &sets);
    let [_, rear] = cams(&fs);
    fs.contact = Contact::Enveloped([
        Err("Q_RA1 and Q_RA2 give no contact length".into()),
        Ok(rear),
    ]);
    let ride = Ride::of(&fs);
    let err = ride.solution.as_ref().unwrap_err();
    assert!(err.contains("front tyre's enveloping cams: Q_RA1"), "{err}");
    assert!(ride.tables.iter().all(|t| t.rows.len() == 1));

    let broken = Cams { order: 0.0, ..rear };
    fs.contact = Contact::Enveloped([Ok(rear), Ok(broken)]);
    let err = Ride::of(&fs).solution.unwrap_err();
    assert!(err.contains("ELLIPS_ORDER"), "{err}");
}

#[test]
fn a_random_road_is_not_enveloped() {
    let point = Ride::of(&with_contact("fs-ev.toml", "point", &[]));
    let enveloped = Ride::of(&with_contact("fs-ev.toml", "enveloped", &[]));
    assert_eq!(enveloped.solution, point.solution);
    assert!(
        enveloped.road.contains("not enveloped") && enveloped.road.contains("frequency domain"),
        "{}",
        enveloped.road
    );
}

#[test]
fn the_ride_screen_says_the_road_is_enveloped() {
    let sets = overrides(&[
        "ride.road=profile",
        "ride.road_profile=../assets/roads/cleat-step.csv",
        "ride.tyre_contact=enveloped",
    ]);
    let mut app = App::new(setup::load(&common::setup_path("fs-ev.toml"), &sets).unwrap());
    show::<RideScreen>(&mut app);
    // At 120 columns the method says so; at 80 the road's kind does, beside the costs.
    let header = |w, h| {
        let text = screen(&app, w, h);
        text.lines().nth(1).unwrap_or_default().to_string()
    };
    let wide = header(120, 40);
    assert!(wide.contains(" km/h · time domain, enveloped · "), "{wide}");
    let narrow = header(80, 24);
    assert!(
        narrow.starts_with(" profile, enveloped · J setup "),
        "{narrow}"
    );
}
