//! The events analysis on the shipped setups: the points table adds up, the effects go the
//! right way, the sensitivity table agrees with whole re-solves of the edited setup, the
//! endurance energy obeys the lap's energy balance, and the JSON names of the contract.

use crate::common;

use trackside::car::Car;
use trackside::events::EventsSensitivity;
use trackside::report;
use trackside::setup::{Override, SetupFile, builtin, load};
use trackside::solve::{Results, solve};
use trackside::table::Cell;

fn overrides(sets: &[(&str, String)]) -> Vec<Override> {
    sets.iter()
        .map(|(key, value)| Override {
            key: (*key).into(),
            value: value.clone(),
        })
        .collect()
}

fn file(name: Option<&str>, sets: &[(&str, String)]) -> SetupFile {
    let sets = overrides(sets);
    match name {
        Some(n) => load(&common::setup_path(n), &sets).unwrap(),
        None => builtin(&sets).unwrap(),
    }
}

const SETUPS: [Option<&str>; 3] = [None, Some("fs-ev.toml"), Some("fs-combustion.toml")];

fn number(cell: &Cell) -> Option<f64> {
    match cell {
        Cell::Number(v) => Some(*v),
        _ => None,
    }
}

#[test]
fn the_points_table_sums_to_points_total() {
    for name in SETUPS {
        let f = file(name, &[]);
        let results = solve(&f.setup);
        let table = &results.events.tables[0];
        assert_eq!(table.id, "events");
        let points = table
            .columns
            .iter()
            .position(|c| c.key == "points")
            .unwrap();
        let events = &table.rows;
        let sum: f64 = events.iter().filter_map(|r| number(&r[points])).sum();
        let json = report::json(&f, &results);
        let reported = json["events"]["points_total"].as_f64().unwrap();
        assert!(
            (reported - sum).abs() < 1e-9,
            "{name:?}: {sum} against {reported}"
        );
        // The four timed events are scored on every shipped setup.
        assert_eq!(
            events
                .iter()
                .filter(|r| number(&r[points]).is_some())
                .count(),
            4,
            "{name:?}"
        );
    }
}

/// The sensitivity table of a whole solve (both waves).
fn sensitivity(results: &Results) -> &EventsSensitivity {
    results
        .events_sensitivity
        .as_deref()
        .expect("solve() has the second wave too")
}

fn times(results: &Results) -> [f64; 4] {
    let t = &results.events.times;
    [
        *t.acceleration_s.as_ref().unwrap(),
        *t.skidpad_s.as_ref().unwrap(),
        *t.autocross_s.as_ref().unwrap(),
        t.endurance.as_ref().unwrap().time_s,
    ]
}

#[test]
fn more_mass_is_slower_in_every_event_and_costs_points() {
    for name in [Some("fs-ev.toml"), Some("fs-combustion.toml")] {
        let base = file(name, &[]);
        let mass = base.setup.vehicle.mass_kg;
        let heavy = file(name, &[("vehicle.mass_kg", format!("{}", mass + 10.0))]);
        let (light, heavy) = (solve(&base.setup), solve(&heavy.setup));
        for (event, (a, b)) in ["acceleration", "skidpad", "autocross", "endurance"]
            .iter()
            .zip(times(&light).iter().zip(times(&heavy)))
        {
            assert!(b > *a, "{name:?} {event}: {a} s light, {b} s heavy");
        }
        let points = |r: &Results| r.events.scores.points_total();
        assert!(
            points(&heavy) < points(&light),
            "{name:?}: {} points light, {} heavy",
            points(&light),
            points(&heavy)
        );
        // The sensitivity table says the same per kilogram.
        let row = &sensitivity(&light).rows[0];
        assert_eq!(row.key, "vehicle.mass_kg");
        for change in &row.events[..4] {
            assert!(change.dt_s.unwrap() > 0.0, "{name:?}: {row:?}");
            assert!(change.dpoints.unwrap() <= 0.0, "{name:?}: {row:?}");
        }
        assert!(row.dpoints_total.unwrap() < 0.0);
    }
}

/// Each row moves its key by one step in the inputs; a whole solve of the setup with the key
/// set one step up (through `--set`, the field table and the rules) must find the same times.
#[test]
fn sensitivity_rows_agree_with_whole_re_solves_of_the_edited_setup() {
    for name in [Some("fs-ev.toml"), Some("fs-combustion.toml")] {
        let base = file(name, &[]);
        let results = solve(&base.setup);
        let t0 = times(&results);
        for row in &sensitivity(&results).rows {
            let Some(value) = row.value else {
                assert_eq!(row.key, "powertrain.power_cap_kw");
                assert!(row.events.iter().all(|c| c.dt_s.is_none()));
                continue;
            };
            let moved = value + row.step;
            let edited = file(name, &[(row.key, format!("{moved}"))]);
            let t1 = times(&solve(&edited.setup));
            for i in 0..4 {
                let direct = t1[i] - t0[i];
                let table = row.events[i].dt_s.unwrap();
                assert!(
                    (direct - table).abs() <= 1e-9 * t0[i],
                    "{name:?} {}: event {i}: {direct} s by a whole solve, {table} s in the table",
                    row.key
                );
            }
        }
    }
}

/// Over a closed flying lap the car ends as fast as it started, so the work at the wheels,
/// driving less braking, is the work against drag and rolling resistance:
/// W⁺ − W⁻ = Σ (D + R)(v̄)·Δs over the lap's steps (v̄ = Δs/Δt of each step).
#[test]
fn a_flying_lap_s_net_work_at_the_wheels_is_the_road_load_s() {
    for name in [Some("fs-ev.toml"), Some("fs-combustion.toml")] {
        let f = file(name, &[]);
        let results = solve(&f.setup);
        let car = Car::new(&trackside::car::CarInputs::of(&f.setup));
        let endurance = results.laps.endurance.as_ref().unwrap();
        let lap = &endurance.lap;
        let step = lap.step_m;
        let road_load: f64 = lap
            .points
            .iter()
            .map(|p| car.resistance_n(step / p.dt_s) * step)
            .sum();
        let energy = results.events.times.endurance.as_ref().unwrap().flying_lap;
        let net = energy.wheel_propulsive_j - energy.wheel_braking_j;
        assert!(
            (net - road_load).abs() <= 1e-6 * road_load,
            "{name:?}: {net} J at the wheels, {road_load} J of road load"
        );
        assert!(energy.wheel_braking_j > 0.0);
    }
}

#[test]
fn co2_follows_the_rules_conversion_factors() {
    // D.13.4.1: 0.65 kg per kWh from the accumulator, 2.31 kg per litre of petrol.
    let ev = report::json(&file(None, &[]), &solve(&file(None, &[]).setup));
    let e = &ev["events"]["endurance"];
    let co2 = e["co2_kg"].as_f64().unwrap();
    assert!((co2 - 0.65 * e["energy_kwh"].as_f64().unwrap()).abs() < 1e-9);
    assert!(
        (e["energy_kwh"].as_f64().unwrap()
            - (e["drawn_kwh"].as_f64().unwrap() - e["regenerated_kwh"].as_f64().unwrap()))
        .abs()
            < 1e-9
    );
    let ic_file = file(Some("fs-combustion.toml"), &[]);
    let ic = report::json(&ic_file, &solve(&ic_file.setup));
    let e = &ic["events"]["endurance"];
    let litres = e["fuel_l"].as_f64().unwrap();
    assert!((e["co2_kg"].as_f64().unwrap() - 2.31 * litres).abs() < 1e-9);
    // Fuel: the wheels' driving work over the drivetrain's 0.88, at 300 g/kWh, 0.745 kg/l.
    let from_wheels = e["wheel_propulsive_kwh"].as_f64().unwrap() / 0.88 * 0.300 / 0.745;
    assert!((litres - from_wheels).abs() < 1e-9 * litres);
    assert_eq!(e["regenerated_kwh"].as_f64(), Some(0.0));
}

#[test]
fn efficiency_is_scored_when_the_competition_s_least_co2_is_given() {
    let f = file(
        Some("fs-combustion.toml"),
        &[("events.efficiency_co2_min_kg", "5".into())],
    );
    let json = report::json(&f, &solve(&f.setup));
    let events = &json["events"];
    let e = &events["efficiency"];
    let endurance = &events["endurance"];
    let (t, t_min) = (
        endurance["time_s"].as_f64().unwrap(),
        endurance["t_min_s"].as_f64().unwrap(),
    );
    let (co2, limit) = (
        e["co2_kg"].as_f64().unwrap(),
        e["co2_limit_kg"].as_f64().unwrap(),
    );
    // D.13.4.5: 60.06 kg per 100 km over the endurance distance.
    let distance_km = endurance["distance_m"].as_f64().unwrap() / 1e3;
    assert!((limit - 60.06 * distance_km / 100.0).abs() < 1e-9);
    assert!(co2 > 5.0 && co2 < limit && t <= 1.45 * t_min);
    // D.13.4.4-6 worked from the reported times and masses, EF_max 1.
    let factor = (t_min / t) * (5.0 / co2);
    let factor_min = 5.0 / (1.45 * limit);
    let points = 100.0 * (factor - factor_min) / (1.0 - factor_min);
    assert!((e["points"].as_f64().unwrap() - points).abs() < 1e-9);
    let total = events["points_total"].as_f64().unwrap();
    let four: f64 = ["acceleration", "skidpad", "autocross", "endurance"]
        .iter()
        .map(|k| events[k]["points"].as_f64().unwrap())
        .sum();
    assert!((total - four - points).abs() < 1e-9);
}

#[test]
fn the_json_has_the_contract_s_names() {
    let f = file(None, &[]);
    let json = report::json(&f, &solve(&f.setup));
    let events = &json["events"];
    for event in ["acceleration", "skidpad", "autocross", "endurance"] {
        assert!(events[event]["time_s"].is_number(), "{event}");
        assert!(events[event]["points"].is_number(), "{event}");
    }
    assert!(events["endurance"]["energy_kwh"].is_number());
    assert!(events["endurance"]["laps"].is_u64());
    assert!(events["points_total"].is_number());
    let sensitivity = events["sensitivity"].as_array().unwrap();
    let keys: Vec<&str> = sensitivity
        .iter()
        .map(|r| r["parameter"].as_str().unwrap())
        .collect();
    assert_eq!(
        keys,
        [
            "vehicle.mass_kg",
            "vehicle.cg_height_m",
            "aero.downforce_coefficient",
            "aero.drag_coefficient",
            "aero.front_balance_fraction",
            "suspension.front.anti_roll_bar_nm_per_rad",
            "environment.grip_scale",
            "powertrain.power_cap_kw",
            "powertrain.final_drive_ratio",
        ]
    );
    for row in sensitivity {
        for event in ["acceleration", "skidpad", "autocross", "endurance"] {
            assert!(row[event]["dt_s_per_step"].is_number(), "{row}");
            assert!(row[event]["dpoints_per_step"].is_number(), "{row}");
        }
        // Every key is one `--set` takes.
        assert!(trackside::setup::field(row["parameter"].as_str().unwrap()).is_some());
    }
    let results = solve(&f.setup);
    let ids: Vec<&str> = results
        .tables()
        .into_iter()
        .map(|t| t.id.as_str())
        .filter(|id| id.starts_with("events"))
        .collect();
    assert_eq!(
        ids,
        [
            "events",
            "events_total",
            "events_energy",
            "events_sensitivity"
        ]
    );
}

#[test]
fn more_grip_and_more_power_are_never_slower() {
    let f = file(None, &[]);
    let results = solve(&f.setup);
    let rows = &sensitivity(&results).rows;
    for key in ["environment.grip_scale", "powertrain.power_cap_kw"] {
        let row = rows.iter().find(|r| r.key == key).unwrap();
        for change in &row.events[..4] {
            assert!(change.dt_s.unwrap() <= 1e-9, "{row:?}");
        }
    }
}
