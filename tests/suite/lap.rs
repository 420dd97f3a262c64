//! The quasi-steady lap (`src/lap/`) against independent references: the acceleration run
//! (a time-domain simulation), the skidpad analysis (a bisection on the steady speed), the
//! closed forms of a point-mass car on a stadium, the car's direct limit search in place of
//! the tabulated envelope, a halved resolution, and the way the laps must move with power,
//! mass and downforce.

use crate::common;

use std::f64::consts::PI;
use std::sync::Arc;

use trackside::car::{Car, CarInputs};
use trackside::derived::G;
use trackside::lap::{DirectSearch, Envelope, GgvTable, Lap, LapInputs, LapLimit, Laps};
use trackside::setup::{self, Override, Setup};
use trackside::solve::solve;
use trackside::track::read::parse;
use trackside::track::{Track, TrackShape, shipped};

fn setup_with(name: &str, sets: &[&str]) -> Setup {
    let overrides: Vec<Override> = sets.iter().map(|s| s.parse().unwrap()).collect();
    setup::load(&common::setup_path(name), &overrides)
        .unwrap()
        .setup
}

fn relative(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// The car of a setup and its tabulated envelope.
fn car_and_table(setup: &Setup) -> (Car, GgvTable) {
    let car = Car::new(&CarInputs::of(setup));
    let table = GgvTable::of(&car).unwrap();
    (car, table)
}

fn shipped_track(name: &str, radius_m: f64, resolution_m: f64) -> Track {
    shipped::named(name, radius_m)
        .unwrap()
        .unwrap()
        .track(resolution_m)
}

/// The acceleration straight against the acceleration run's time over the same 75 m from
/// standstill (`accel.t_75m_s`, not the event time, which starts 0.30 m on). The run is a time-
/// domain simulation; the lap is quasi-steady, each point at the envelope, with the same
/// effective mass (the rotating inertia, the clutch slipping below the launch speed) and the
/// same shift time. What the lap leaves out is the driven tyres' slip: in the run the engine
/// turns faster than the rolling wheels by the slip ratio, so the combustion car's clutch locks
/// at a lower road speed (from then on the car carries its engine's inertia, some 230 kg in
/// first gear) and part of the power goes into the slip; so the lap is the quicker. Both share
/// an AWD drive alike: an axle asked more than its tyres give spins at its limit and the other
/// takes the rest of the drive. Measured: the AWD EV at its own 40 % front torque share and at
/// 20 % within 1 %, the RWD combustion car within 2 % (the figures in the README, Lap).
#[test]
fn the_acceleration_straight_gives_the_acceleration_run() {
    for (name, sets, within) in [
        ("fs-ev.toml", vec![], 0.01),
        (
            "fs-ev.toml",
            vec!["powertrain.front_torque_fraction=0.2"],
            0.01,
        ),
        ("fs-combustion.toml", vec![], 0.02),
    ] {
        let setup = setup_with(name, &sets);
        let run = solve(&setup).accel.splits.t_75m_s.unwrap();
        let (car, table) = car_and_table(&setup);
        let lap = Lap::run(&car, &table, &shipped_track("fs-acceleration", 9.0, 0.5)).unwrap();
        let difference = lap.time_s / run - 1.0;
        eprintln!(
            "{name} {sets:?}: lap {:.4} s, run {run:.4} s, difference {:+.2} %",
            lap.time_s,
            100.0 * difference
        );
        assert!(
            difference < 0.0 && -difference < within,
            "{name}: {} against {run}",
            lap.time_s
        );
        assert!(!lap.closed && lap.points[0].v_mps == 0.0);
    }
}

/// The skidpad circle of `events.skidpad_radius_m` as a closed track: its flying lap runs at
/// the skidpad analysis's speed (a bisection on the trim at each speed) within 0.1 %.
#[test]
fn the_skidpad_track_gives_the_skidpad_speed_within_a_tenth_of_a_percent() {
    for (name, radius) in [
        ("fs-ev.toml", "9.125"),
        ("fs-combustion.toml", "9.125"),
        ("fs-ev.toml", "15"),
    ] {
        let setup = setup_with(name, &[&format!("events.skidpad_radius_m={radius}")]);
        let skidpad = solve(&setup).limits.skidpad.clone().unwrap();
        let (car, table) = car_and_table(&setup);
        let track = shipped_track("fs-skidpad", skidpad.radius_m, 0.5);
        let lap = Lap::run(&car, &table, &track).unwrap();
        for p in &lap.points {
            assert!(
                relative(p.v_mps, skidpad.left.speed_mps) < 1e-3,
                "{name} R {radius}: {} against {}",
                p.v_mps,
                skidpad.left.speed_mps
            );
            assert_eq!(p.limit, LapLimit::LateralGrip);
        }
        assert!(relative(lap.time_s, skidpad.left.time_s) < 1e-3);
    }
}

/// The built-in car made a point mass on a friction circle: the simple MF with no load
/// sensitivity (μ = 1.6 at every load), no aero, the CG at the ground and the roll centres too
/// (no load transfer at all), the drive and the brakes shared as the weight, rolling resistance
/// nil (the inflation pressure as high as the numbers go), no rotating inertia, and a
/// powertrain far stronger than the tyres with its rev limit far beyond the speeds of the lap.
fn point_mass_car() -> Car {
    let setup = setup_with(
        "fs-ev.toml",
        &[
            "tyres.model=simple",
            "tyres.front.simple_mu_load_sensitivity=0",
            "tyres.rear.simple_mu_load_sensitivity=0",
            "aero.downforce_coefficient=0",
            "aero.drag_coefficient=0",
            "tyres.rolling_resistance_base=0",
        ],
    );
    let mut inputs = CarInputs::of(&setup);
    inputs.cg_height_m = 0.0;
    inputs.roll_centre_height_m = [0.0, 0.0];
    inputs.pressure_bar = 1e12;
    inputs.front_drive_fraction = inputs.front_weight_fraction;
    inputs.brake_front_share = inputs.front_weight_fraction;
    inputs.wheel_radius_m = [0.2, 0.2];
    inputs.torque_rpm = vec![0.0, 30000.0];
    inputs.torque_nm = vec![3000.0, 3000.0];
    inputs.overall_ratios = vec![3.0];
    inputs.power_cap_w = None;
    inputs.rev_limit_rpm = 30000.0;
    inputs.launch_rpm = 0.0;
    inputs.wheels_equivalent_mass_kg = [0.0, 0.0];
    inputs.driveline_inertia_kgm2 = 0.0;
    inputs.shift_time_s = 0.0;
    Car::new(&inputs)
}

const MU: f64 = 1.6;

/// A straight, a circle and a straight (open: standing start, flying finish) for the
/// point-mass car, whose limit is the circle |a| ≤ μ·g. From rest it accelerates at μ·g,
/// v² = 2·μ·g·s, until the braking curve into the circle, v² = v_c² + 2·μ·g·(L − s), meets it
/// at s* = L/2 + v_c²/(4·μ·g); it brakes at μ·g to v_c = √(μ·g·R), the circle's speed, for
/// (v* − v_c)/(μ·g); it corners at v_c for the arc's length over v_c; and it accelerates at
/// μ·g out to the finish, v_f² = v_c² + 2·μ·g·L. The track's points fall on the joints
/// (lengths of whole steps), so the lap gives these times to the search's tolerance.
#[test]
fn a_point_mass_car_on_a_straight_and_a_circle_gives_the_closed_form_times() {
    let car = point_mass_car();
    let table = GgvTable::of(&car).unwrap();
    let (l, r, arc) = (100.0, 12.0, 36.0);
    let text = format!("kind,length_m,radius_m\nstraight,{l},\nleft,{arc},{r}\nstraight,{l},\n");
    let shape = parse(&text, "circle and straights", "cs.csv").unwrap();
    assert!(!shape.closed);
    let a = MU * G;
    let v_c = (a * r).sqrt();
    let s_star = l / 2.0 + v_c * v_c / (4.0 * a);
    let v_star = (2.0 * a * s_star).sqrt();
    let braking = (v_star - v_c) / a;
    let cornering = arc / v_c;
    let v_f = (v_c * v_c + 2.0 * a * l).sqrt();
    let total = v_star / a + braking + cornering + (v_f - v_c) / a;
    let lap = Lap::run(&car, &table, &shape.track(0.1)).unwrap();
    assert!(
        relative(lap.time_s, total) < 1e-5,
        "{} against {total}",
        lap.time_s
    );
    let corner = &lap.corners[0];
    assert_eq!(lap.corners.len(), 1);
    assert!(
        relative(corner.time_s, cornering) < 1e-5,
        "{} against {cornering}",
        corner.time_s
    );
    assert!(relative(corner.min_speed_mps, v_c) < 1e-6);
    let braking_time: f64 = lap
        .points
        .iter()
        .filter(|p| p.limit == LapLimit::Braking)
        .map(|p| p.dt_s)
        .sum();
    // The braking points are the ones before the circle; the step into it brakes too.
    assert!(
        (braking_time - braking).abs() < 2.0 * 0.1 / v_c,
        "braking {braking_time} against {braking}"
    );
    let end = lap.points.last().unwrap();
    assert!(
        relative(end.v_mps, v_f) < 1e-6,
        "{} against {v_f}",
        end.v_mps
    );
    let fastest = lap.points.iter().map(|p| p.v_mps).fold(0.0, f64::max);
    assert!(relative(fastest, v_f) < 1e-6);
    let braking_point = lap
        .points
        .iter()
        .find(|p| p.limit == LapLimit::Braking)
        .unwrap();
    assert!(
        relative(-braking_point.ax_mps2, a) < 1e-6,
        "{braking_point:?}"
    );
}

/// A stadium (straights of L, half circles of R, closed) for the point-mass car: on the half
/// circles v_c = √(μ·g·R), each πR/v_c long; on each straight it accelerates at μ·g from v_c
/// to v_p² = v_c² + μ·g·L and brakes back, each half (v_p − v_c)/(μ·g) long, so the flying lap
/// is 2·(πR/v_c + 2·(v_p − v_c)/(μ·g)). The joints fall between points here (the lengths are
/// not whole steps), which moves each joint by less than a step: the lap is within
/// 4·Δs/v_c of the closed form (measured: 6e-5 s at every resolution). The first lap from
/// standstill runs the first straight as in the test above.
#[test]
fn a_point_mass_car_on_a_stadium_gives_the_closed_form_lap() {
    let car = point_mass_car();
    let table = GgvTable::of(&car).unwrap();
    let (l, r) = (80.0, 12.0);
    let text = format!(
        "kind,length_m,radius_m\nstraight,{l},\nleft,{},{r}\nstraight,{l},\nleft,{},{r}\n",
        PI * r,
        PI * r
    );
    let shape = parse(&text, "stadium", "stadium.csv").unwrap();
    assert!(shape.closed);
    let a = MU * G;
    let v_c = (a * r).sqrt();
    let v_p = (v_c * v_c + a * l).sqrt();
    let braking = (v_p - v_c) / a;
    let flying = 2.0 * (PI * r / v_c + 2.0 * braking);
    let s_star = l / 2.0 + v_c * v_c / (4.0 * a);
    let v_star = (2.0 * a * s_star).sqrt();
    let first = flying - 2.0 * braking + v_star / a + (v_star - v_c) / a;
    for resolution in [0.2, 0.1, 0.05] {
        let track = shape.track(resolution);
        let lap = Lap::run(&car, &table, &track).unwrap();
        let bound = 4.0 * track.step_m / v_c;
        assert!(
            (lap.time_s - flying).abs() < bound,
            "every {resolution} m: {} against {flying}",
            lap.time_s
        );
        let first_lap = lap.first_lap.as_ref().unwrap().time_s;
        assert!(
            (first_lap - first).abs() < bound,
            "first lap {first_lap} against {first}"
        );
        let top = lap.points.iter().map(|p| p.v_mps).fold(0.0, f64::max);
        assert!(relative(top, v_p) < 1e-3, "{top} against {v_p}");
    }
}

/// The tabulated envelope against the car's limit search at speeds and lateral accelerations
/// between the table's: the driving and braking limits within 2 % of the braking limit at
/// a_y = 0 at that speed (the scale of the envelope there; the worst is where the limiting
/// wheel changes between two levels of a_y, a kink the linear look-up cuts, at speeds where the
/// powertrain limits the drive), the apex speed within 0.05 %; and the laps on the envelope and
/// on the direct search within 0.05 %.
#[test]
fn the_tabulated_envelope_keeps_to_the_direct_search() {
    for name in ["fs-ev.toml", "fs-combustion.toml"] {
        let setup = setup_with(name, &[]);
        let (car, table) = car_and_table(&setup);
        let direct = DirectSearch(&car);
        let top = car.top_speed_mps();
        let mut worst: f64 = 0.0;
        for i in 0..23 {
            let v = top * (0.013 + 0.043 * f64::from(i));
            let scale = direct.brake_mps2(v, 0.0);
            for u in [0.0, 0.17, 0.41, 0.63, 0.78, 0.87, 0.93, 0.97, 0.995] {
                for side in [1.0, -1.0] {
                    let ay = side * u * table.lateral_mps2(v);
                    for (t, d) in [
                        (table.drive_mps2(v, ay), direct.drive_mps2(v, ay)),
                        (table.brake_mps2(v, ay), direct.brake_mps2(v, ay)),
                    ] {
                        worst = worst.max((t - d).abs() / scale);
                    }
                }
            }
            for radius in [5.0, 9.0, 15.0, 30.0, 60.0] {
                let k = 1.0 / radius;
                let (t, d) = (table.apex_speed_mps(k), direct.apex_speed_mps(k));
                assert!(relative(t, d) < 5e-4, "{name} R {radius}: {t} against {d}");
            }
        }
        eprintln!(
            "{name}: worst envelope difference {:.3} % of the braking limit",
            100.0 * worst
        );
        assert!(worst < 0.02, "{name}: {worst}");
        for track in ["fs-autocross", "fs-endurance"] {
            let track = shipped_track(track, 9.0, 2.0);
            let on_table = Lap::run(&car, &table, &track).unwrap();
            let on_search = Lap::run(&car, &direct, &track).unwrap();
            eprintln!(
                "{name} {}: table {:.4} s, direct {:.4} s",
                track.name, on_table.time_s, on_search.time_s
            );
            assert!(relative(on_table.time_s, on_search.time_s) < 5e-4);
        }
    }
}

/// At the table's own speeds and levels of a_y, where its searches were foretold from the
/// levels below, the table holds what the car's limit search finds from nothing, to the
/// search's tolerance (1e-7 m/s², twice that between two searches), on the three shipped
/// setups (one with an axle that spins under drive at speed, fs-ev, and one with no spinning
/// stage, fs-combustion).
#[test]
fn the_tables_nodes_are_the_limit_searches_from_nothing() {
    for name in ["fs-ev.toml", "fs-combustion.toml", "audi-r8-ride.toml"] {
        let setup = setup_with(name, &[]);
        let (car, table) = car_and_table(&setup);
        let direct = DirectSearch(&car);
        let mut worst: f64 = 0.0;
        let mut v = 0.0;
        while v < table.top_speed_mps() {
            for side in [1.0, -1.0] {
                let lateral = table.lateral_mps2(v);
                for l in 0..=trackside::lap::envelope::LEVELS {
                    let t = 1.0 - l as f64 / trackside::lap::envelope::LEVELS as f64;
                    let ay = side * (1.0 - t * t) * lateral;
                    worst = worst
                        .max((table.drive_mps2(v, ay) - direct.drive_mps2(v, ay)).abs())
                        .max((table.brake_mps2(v, ay) - direct.brake_mps2(v, ay)).abs());
                }
            }
            v += trackside::lap::envelope::SPEED_STEP_MPS;
        }
        eprintln!("{name}: worst difference at the nodes {worst:e} m/s²");
        assert!(worst <= 2e-7, "{name}: {worst}");
    }
}

/// Halving the resolution (0.5 → 0.25 m) changes the autocross lap by less than 0.1 %.
#[test]
fn halving_the_resolution_changes_the_autocross_lap_by_less_than_a_tenth_of_a_percent() {
    for name in ["fs-ev.toml", "fs-combustion.toml"] {
        let setup = setup_with(name, &[]);
        let (car, table) = car_and_table(&setup);
        let at = |res: f64| {
            Lap::run(&car, &table, &shipped_track("fs-autocross", 9.0, res))
                .unwrap()
                .time_s
        };
        let (coarse, fine) = (at(0.5), at(0.25));
        eprintln!("{name}: {coarse:.5} s at 0.5 m, {fine:.5} s at 0.25 m");
        assert!(
            relative(coarse, fine) < 1e-3,
            "{name}: {coarse} against {fine}"
        );
    }
}

/// The laps of a setup on every shipped track.
fn times(setup: &Setup) -> Vec<(String, f64, Arc<Lap>)> {
    let (car, table) = car_and_table(setup);
    shipped::NAMES
        .iter()
        .map(|name| {
            let lap = Lap::run(&car, &table, &shipped_track(name, 9.125, 0.5)).unwrap();
            (name.to_string(), lap.time_s, Arc::new(lap))
        })
        .collect()
}

#[test]
fn more_power_is_never_slower_and_more_mass_is_slower_on_every_track() {
    for name in ["fs-ev.toml", "fs-combustion.toml"] {
        let base = times(&setup_with(name, &[]));
        let power = times(&setup_with(name, &["powertrain.power_cap_kw=120"]));
        let weaker = times(&setup_with(name, &["powertrain.power_cap_kw=40"]));
        let heavier = times(&setup_with(name, &["vehicle.mass_kg=310"]));
        for (((b, p), w), h) in base.iter().zip(&power).zip(&weaker).zip(&heavier) {
            // Within the limit searches' tolerance (1e-6 of each limit).
            assert!(
                p.1 <= b.1 * (1.0 + 1e-5),
                "{name} {}: {} with more power, {} before",
                b.0,
                p.1,
                b.1
            );
            assert!(
                w.1 >= b.1 * (1.0 - 1e-5),
                "{name} {}: {} with less power, {} before",
                b.0,
                w.1,
                b.1
            );
            assert!(h.1 > b.1, "{name} {}: {} heavier, {} before", b.0, h.1, b.1);
        }
    }
}

/// More downforce at the same drag: the corners (and the laps) are quicker.
#[test]
fn more_downforce_at_equal_drag_is_quicker_in_the_corners() {
    let base = times(&setup_with("fs-ev.toml", &[]));
    let more = times(&setup_with(
        "fs-ev.toml",
        &["aero.downforce_coefficient=4.3"],
    ));
    for (b, m) in base.iter().zip(&more) {
        assert!(m.1 < b.1, "{}: {} against {}", b.0, m.1, b.1);
        for (cb, cm) in b.2.corners.iter().zip(&m.2.corners) {
            assert!(
                cm.time_s < cb.time_s && cm.min_speed_mps > cb.min_speed_mps,
                "{} corner {}: {cm:?} against {cb:?}",
                b.0,
                cb.number
            );
        }
    }
}

/// The lap's bookkeeping: the steps' times add up to the lap, the sectors too, each step's
/// time is 2·Δs/(v₀ + v₁), the work at the wheels is Σ force·Δs, nothing is NaN.
#[test]
fn sectors_steps_and_work_add_up() {
    for name in ["fs-ev.toml", "fs-combustion.toml"] {
        let setup = setup_with(name, &[]);
        let laps = solve(&setup).laps.clone();
        let lap = laps.selected.as_ref().unwrap();
        let sum: f64 = lap.points.iter().map(|p| p.dt_s).sum();
        assert!(relative(sum, lap.time_s) < 1e-12);
        let sectors: f64 = lap.sectors.iter().map(|s| s.time_s).sum();
        assert!(relative(sectors, lap.time_s) < 1e-9);
        assert_eq!(lap.sectors.len(), 3);
        for w in lap.points.windows(2) {
            let (a, b) = (w[0], w[1]);
            assert!(relative(a.dt_s, 2.0 * lap.step_m / (a.v_mps + b.v_mps)) < 1e-12);
            assert!(relative(b.t_s, a.t_s + a.dt_s) < 1e-12 || a.t_s == 0.0 && b.t_s == a.dt_s);
            let work = a.wheel_power_w * a.dt_s;
            assert!((work - a.wheel_force_n * lap.step_m).abs() < 1e-6 * work.abs().max(1.0));
            for x in [
                a.v_mps,
                a.ax_mps2,
                a.ay_mps2,
                a.wheel_force_n,
                a.wheel_power_w,
            ] {
                assert!(x.is_finite());
            }
        }
        let endurance = laps.endurance.as_ref().unwrap();
        assert_eq!(
            endurance.laps,
            (22_000.0 / endurance.lap.length_m).round() as u32
        );
        let first = endurance.lap.first_lap.as_ref().unwrap().time_s;
        assert!(first > endurance.lap.time_s);
        let expected = 2.0 * first + f64::from(endurance.laps - 2) * endurance.lap.time_s;
        assert!(relative(endurance.time_s, expected) < 1e-12);
    }
}

/// `events.endurance_laps` replaces the distance; an open endurance track is refused by the
/// endurance and named; a missing track names its key and file while the other laps run.
#[test]
fn endurance_laps_and_track_problems() {
    let setup = setup_with("fs-ev.toml", &["events.endurance_laps=5"]);
    let laps = solve(&setup).laps.clone();
    let e = laps.endurance.as_ref().unwrap();
    assert_eq!((e.laps, e.runs), (5, 2));
    let setup = setup_with("fs-ev.toml", &["events.endurance_track=fs-autocross"]);
    let err = solve(&setup).laps.endurance.clone().unwrap_err();
    assert!(
        err.contains("events.endurance_track") && err.contains("open"),
        "{err}"
    );
    let setup = setup_with("fs-ev.toml", &["events.autocross_track=no-such-track.csv"]);
    let results = solve(&setup);
    let err = results.laps.autocross.clone().unwrap_err();
    assert!(
        err.starts_with("events.autocross_track: ") && err.contains("no-such-track.csv"),
        "{err}"
    );
    assert!(results.laps.endurance.is_ok());
    assert!(results.limits.skidpad.is_ok() && results.accel.splits.t_75m_s.is_some());
}

/// The selected lap: `--track`'s shape in place of the autocross track.
#[test]
fn a_selected_track_replaces_the_autocross_track_in_the_lap() {
    let mut setup = setup_with("fs-ev.toml", &[]);
    let skidpad: TrackShape = shipped::named("fs-skidpad", 9.125).unwrap().unwrap();
    setup.events.tracks.selected = Some(Arc::new(skidpad));
    let (car, table) = car_and_table(&setup);
    let laps = Laps::of(&car, &Ok(table), &LapInputs::of(&setup));
    assert_eq!(laps.selected.as_ref().unwrap().track, "fs-skidpad");
    assert_eq!(laps.autocross.as_ref().unwrap().track, "fs-autocross");
    assert_eq!(laps.tables[0].id, "lap_trace");
    assert!(laps.tables[0].title.contains("fs-skidpad"));
}

/// A car whose tyres cannot hold its powertrain's top speed (aero lift on the driven rear
/// axle, 0.5·ρ·2·5 m²·v² lifting its 1.56 kN of static load by 20 m/s) still has a lap: the
/// speed is held where the rear can still give the drive against drag, and that is its top.
#[test]
fn a_car_its_tyres_cannot_hold_at_its_top_speed_is_held_where_they_can() {
    let setup = setup_with(
        "fs-combustion.toml",
        &[
            "aero.downforce_coefficient=-2",
            "aero.front_balance_fraction=0",
            "aero.reference_area_m2=5",
        ],
    );
    let (car, table) = car_and_table(&setup);
    let held = table.top_speed_mps();
    assert!(held < car.top_speed_mps() && held > 5.0, "{held}");
    assert!(car.trim(held, 0.0, 0.0).feasible());
    assert!(!car.trim(held * 1.001, 0.0, 0.0).feasible());
    let lap = Lap::run(&car, &table, &shipped_track("fs-acceleration", 9.0, 0.5)).unwrap();
    // It closes in on that speed as a car closes in on a top speed its power sets, its tyres'
    // drive falling to what drag takes, and never passes it.
    let last = lap.points.last().unwrap();
    assert!(lap.points.iter().all(|p| p.v_mps <= held));
    assert!(
        relative(last.v_mps, held) < 1e-3,
        "{} against {held}",
        last.v_mps
    );
    assert_eq!(last.limit, LapLimit::DriveGrip);
}
