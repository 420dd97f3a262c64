//! Independent methods against each other: the closed-form frequency response against a direct
//! solve of (K − ω²M + iωC)·q = B·w, the frequency-domain RMS against a time-domain run on a
//! long synthesised ISO road, the quadrature grid against one twenty times finer; and every
//! setup and road kind solving without NaN or panics.

use crate::common;

use std::f64::consts::PI;

use nalgebra::{Complex, SMatrix, SVector};
use trackside::ride::frequency::{FrequencyDomain, GridSpec, transfer};
use trackside::ride::model::{FRONT, HalfCar, OUTPUTS, REAR};
use trackside::ride::road::{RoadInput, SynthRoad, iso8608_gd_n0_m3};
use trackside::ride::time::TimeRoad;
use trackside::ride::{OUTPUT_KEYS, Ride, RideInputs};
use trackside::setup::{self, choice::RoadClass};

fn inputs(name: &str) -> RideInputs {
    let file = setup::load(&common::setup_path(name), &[]).unwrap();
    RideInputs::of(&file.setup)
}

const SETUPS: [&str; 3] = ["audi-r8-ride.toml", "fs-ev.toml", "fs-combustion.toml"];

#[test]
fn closed_form_response_equals_the_matrix_solve() {
    for name in SETUPS {
        let r = inputs(name);
        let car = HalfCar::of(&r).unwrap();
        let dampers = r.dampers();
        let (m, k, c, b) = (
            car.mass().map(Complex::from),
            car.stiffness().map(Complex::from),
            car.damping(dampers).map(Complex::from),
            car.road_input().map(Complex::from),
        );
        for f in [0.3, 1.5, 4.0, 12.0, 40.0] {
            let w = 2.0 * PI * f;
            let z: SMatrix<Complex<f64>, 4, 4> =
                k - m * Complex::from(w * w) + c * Complex::new(0.0, w);
            let road = SVector::<Complex<f64>, 2>::new(
                Complex::from(1.0),
                Complex::from_polar(1.0, -w * car.wheelbase_m() / r.speed_mps),
            );
            let q = z.lu().solve(&(b * road)).unwrap();
            let kt = [car.axles[FRONT].tyre_n_per_m, car.axles[REAR].tyre_n_per_m];
            let expected: [Complex<f64>; OUTPUTS] = [
                (road[1] - q[3]) * kt[REAR],
                (road[0] - q[2]) * kt[FRONT],
                q[0] * -(w * w),
                q[1] * -(w * w),
                q[2] - (q[0] + q[1] * car.a_m),
                q[3] - (q[0] - q[1] * car.b_m),
            ];
            let got = transfer(&car, r.speed_mps, dampers, f);
            for i in 0..OUTPUTS {
                let err = (got[i] - expected[i]).norm() / expected[i].norm();
                assert!(err < 1e-9, "{name} {f} Hz {}: {err}", OUTPUT_KEYS[i]);
            }
        }
    }
}

#[test]
fn frequency_domain_agrees_with_time_domain_on_a_long_iso_road() {
    for name in ["audi-r8-ride.toml", "fs-ev.toml"] {
        let r = inputs(name);
        let car = HalfCar::of(&r).unwrap();
        let gd = iso8608_gd_n0_m3(RoadClass::C);
        let fd = FrequencyDomain::new(
            &car,
            gd,
            r.speed_mps,
            r.band_cycles_per_m,
            GridSpec::DEFAULT,
        );
        // 1000 m, Δn = 0.001 cycles/m, ≥ 26 samples per shortest wavelength.
        let road = SynthRoad::iso8608(gd, r.band_cycles_per_m, 1000.0, 0.004, 11);
        let run =
            TimeRoad::synthesised(car.wheelbase_m(), &road, r.speed_mps).run(&car, r.dampers());
        let exact = fd.rms(r.dampers());
        for i in 0..OUTPUTS {
            let err = run.rms[i] / exact[i] - 1.0;
            println!("{name} {}: time/frequency − 1 = {err:+.2e}", OUTPUT_KEYS[i]);
            assert!(
                err.abs() < 0.02,
                "{name} {}: time {} vs frequency {} ({err:+.4})",
                OUTPUT_KEYS[i],
                run.rms[i],
                exact[i]
            );
        }
    }
}

#[test]
fn the_quadrature_grid_is_within_a_tenth_of_a_percent_of_a_fine_one() {
    for name in SETUPS {
        let r = inputs(name);
        let car = HalfCar::of(&r).unwrap();
        let gd = iso8608_gd_n0_m3(RoadClass::C);
        let grid = |spec| FrequencyDomain::new(&car, gd, r.speed_mps, r.band_cycles_per_m, spec);
        let (coarse, fine) = (grid(GridSpec::DEFAULT), grid(GridSpec::DEFAULT.finer(20.0)));
        let cc = r.critical();
        for zf in [0.05, 0.2, 0.5, 1.5] {
            for zr in [0.05, 0.2, 0.5, 1.5] {
                let d = [zf * cc[0], zr * cc[1]];
                let (a, b) = (coarse.rms(d), fine.rms(d));
                for i in 0..OUTPUTS {
                    let err = a[i] / b[i] - 1.0;
                    assert!(
                        err.abs() < 1e-3,
                        "{name} ζ {zf}/{zr} {}: {err:+.2e}",
                        OUTPUT_KEYS[i]
                    );
                }
            }
        }
    }
}

/// Every number in a JSON value is finite (serde_json turns NaN and ∞ into null).
fn assert_no_nulls(value: &serde_json::Value, path: &str) {
    match value {
        serde_json::Value::Null => panic!("{path} is null (not finite)"),
        serde_json::Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                assert_no_nulls(v, &format!("{path}[{i}]"));
            }
        }
        serde_json::Value::Object(map) => {
            for (k, v) in map {
                assert_no_nulls(v, &format!("{path}.{k}"));
            }
        }
        _ => {}
    }
}

#[test]
fn every_setup_and_road_kind_solves_without_nan() {
    let profile = |file: &str| {
        let mut r = inputs("audi-r8-ride.toml");
        r.road = RoadInput::Profile {
            file: file.into(),
            profile: trackside::ride::road::read_profile(file, &common::root().join("setups")),
        };
        r
    };
    let mut all: Vec<(String, RideInputs)> =
        SETUPS.iter().map(|n| (n.to_string(), inputs(n))).collect();
    for file in [
        "../assets/roads/b-class-sample.csv",
        "../assets/roads/cleat-step.csv",
    ] {
        all.push((file.into(), profile(file)));
    }
    let mut bump = inputs("fs-ev.toml");
    bump.road = RoadInput::Bump {
        height_m: 0.02,
        length_m: 0.5,
    };
    all.push(("bump".into(), bump));
    for (name, r) in all {
        let ride = Ride::of(&r);
        let s = ride
            .solution
            .as_ref()
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let json = ride.json();
        assert_no_nulls(&json, &name);
        for key in [
            "modes",
            "baseline",
            "optima",
            "ranking",
            "best",
            "travel_check",
        ] {
            assert!(json.get(key).is_some(), "{name}: no {key}");
        }
        assert_eq!(s.modes.len(), 4, "{name}");
        assert!(
            s.sweeps
                .iter()
                .all(|sw| sw.rms.iter().flatten().all(|v| v.is_finite()))
        );
        assert!(s.transfer.magnitude.iter().flatten().all(|v| v.is_finite()));
    }
}

#[test]
fn a_missing_profile_is_an_error_naming_the_file() {
    let file = setup::load(
        &common::setup_path("audi-r8-ride.toml"),
        &["ride.road=profile".parse().unwrap()],
    );
    // The setup rules refuse a profile road without a file; give one that does not exist.
    assert!(file.is_err());
    let mut r = inputs("audi-r8-ride.toml");
    r.road = RoadInput::Profile {
        file: "no-such-road.csv".into(),
        profile: trackside::ride::road::read_profile("no-such-road.csv", &common::root()),
    };
    let ride = Ride::of(&r);
    let err = ride.solution.as_ref().unwrap_err();
    assert!(err.contains("no-such-road.csv"), "{err}");
    assert!(
        ride.json()["error"]
            .as_str()
            .unwrap()
            .contains("no-such-road.csv")
    );
    for t in &ride.tables {
        assert_eq!(t.rows.len(), 1, "{}", t.id);
    }
}
