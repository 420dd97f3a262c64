//! Checks that involve more than one key (each key's own range is in the field table).

use super::choice::{RoadKind, StiffnessSource, TyreModel};
use super::model::{AxleSuspension, Setup, Wheel};

/// A rule broken: the key to point at and what is wrong.
pub type Broken = (String, String);

/// Every cross-key rule this setup breaks.
pub fn check(setup: &Setup) -> Vec<Broken> {
    let mut broken = Vec::new();
    let mut fail = |key: &str, message: String| broken.push((key.to_string(), message));

    for (axle, wheel) in [("front", &setup.wheels.front), ("rear", &setup.wheels.rear)] {
        check_wheel(axle, wheel, &mut fail);
    }
    for (axle, t) in [("front", &setup.tyres.front), ("rear", &setup.tyres.rear)] {
        all_or_none(axle, "Fiala", &t.fiala.entries(), &mut fail);
        all_or_none(axle, "Brush", &t.brush.entries(), &mut fail);
    }
    for (axle, s) in [
        ("front", &setup.suspension.front),
        ("rear", &setup.suspension.rear),
    ] {
        check_spring(axle, s, &mut fail);
    }

    let axle_loads = [
        (
            "front",
            setup.vehicle.mass_kg * setup.vehicle.front_weight_fraction,
            setup.suspension.front.unsprung_mass_kg,
        ),
        (
            "rear",
            setup.vehicle.mass_kg * (1.0 - setup.vehicle.front_weight_fraction),
            setup.suspension.rear.unsprung_mass_kg,
        ),
    ];
    for (axle, load_kg, unsprung_kg) in axle_loads {
        if unsprung_kg >= 0.8 * load_kg {
            fail(
                &format!("suspension.{axle}.unsprung_mass_kg"),
                format!(
                    "{unsprung_kg} kg unsprung leaves too little sprung mass on the {axle} axle \
                     (static axle mass {load_kg:.1} kg); unsprung must stay below 80 % of it"
                ),
            );
        }
    }

    let pt = &setup.powertrain;
    if pt.torque_rpm.len() != pt.torque_nm.len() {
        fail(
            "powertrain.torque_nm",
            format!(
                "has {} entries but torque_rpm has {}; give one torque per speed",
                pt.torque_nm.len(),
                pt.torque_rpm.len()
            ),
        );
    }
    if let Some(i) = pt.torque_rpm.windows(2).position(|w| w[1] <= w[0]) {
        fail(
            "powertrain.torque_rpm",
            format!(
                "speeds must rise strictly; entry {} ({}) is not above entry {} ({})",
                i + 2,
                pt.torque_rpm[i + 1],
                i + 1,
                pt.torque_rpm[i]
            ),
        );
    }
    if let Some(i) = pt.gear_ratios.windows(2).position(|w| w[1] >= w[0]) {
        fail(
            "powertrain.gear_ratios",
            format!(
                "each gear must be taller than the one before; gear {} ({}) is not below gear {} ({})",
                i + 2,
                pt.gear_ratios[i + 1],
                i + 1,
                pt.gear_ratios[i]
            ),
        );
    }
    if let Some(&top) = pt.torque_rpm.last()
        && pt.rev_limit_rpm > top
    {
        fail(
            "powertrain.rev_limit_rpm",
            format!(
                "{} rpm is beyond the torque curve, which ends at {top} rpm",
                pt.rev_limit_rpm
            ),
        );
    }
    if pt.launch_rpm >= pt.rev_limit_rpm {
        fail(
            "powertrain.launch_rpm",
            format!(
                "{} rpm must be below the rev limit ({} rpm)",
                pt.launch_rpm, pt.rev_limit_rpm
            ),
        );
    }

    let ride = &setup.ride;
    if ride.band_min_cycles_per_m >= ride.band_max_cycles_per_m {
        fail(
            "ride.band_max_cycles_per_m",
            format!(
                "{} must be above band_min_cycles_per_m ({})",
                ride.band_max_cycles_per_m, ride.band_min_cycles_per_m
            ),
        );
    }
    if ride.search_zeta_min >= ride.search_zeta_max {
        fail(
            "ride.search_zeta_max",
            format!(
                "{} must be above search_zeta_min ({})",
                ride.search_zeta_max, ride.search_zeta_min
            ),
        );
    }
    let weights =
        ride.weight_rear_patch + ride.weight_front_patch + ride.weight_heave + ride.weight_pitch;
    if (weights - 1.0).abs() > 1e-3 {
        fail(
            "ride.weight_rear_patch",
            format!(
                "the four cost weights sum to {:.1} %; they must sum to 100 %",
                weights * 100.0
            ),
        );
    }
    if ride.road == RoadKind::Profile && ride.road_profile.is_none() {
        fail(
            "ride.road_profile",
            "road = \"profile\" needs road_profile, a CSV file of x_m,z_m".into(),
        );
    }

    if setup.tyres.model == TyreModel::Mf {
        for (axle, t) in [("front", &setup.tyres.front), ("rear", &setup.tyres.rear)] {
            if t.tir.is_none() {
                fail(
                    &format!("tyres.{axle}.tir"),
                    "model = \"mf\" needs a .tir property file for each axle".into(),
                );
            }
        }
    }

    let h = &setup.handling;
    if h.cornering_stiffness == StiffnessSource::Given {
        for (key, v) in [
            (
                "handling.front_cornering_stiffness_n_per_rad",
                h.front_cornering_stiffness_n_per_rad,
            ),
            (
                "handling.rear_cornering_stiffness_n_per_rad",
                h.rear_cornering_stiffness_n_per_rad,
            ),
        ] {
            if v.is_none() {
                fail(
                    key,
                    "cornering_stiffness = \"given\" needs both axle stiffnesses".into(),
                );
            }
        }
    }

    // The files a setup names are read (and checked) by `files::attach`.
    broken
}

/// Explicit model parameters are a set: all given, or none (then the model is matched).
fn all_or_none(
    axle: &str,
    model: &str,
    entries: &[(&str, Option<f64>)],
    fail: &mut impl FnMut(&str, String),
) {
    let missing: Vec<&str> = entries
        .iter()
        .filter(|(_, v)| v.is_none())
        .map(|(k, _)| *k)
        .collect();
    if !missing.is_empty() && missing.len() < entries.len() {
        let given = entries
            .iter()
            .find(|(_, v)| v.is_some())
            .map_or("", |(k, _)| *k);
        fail(
            &format!("tyres.{axle}.{given}"),
            format!(
                "explicit {model} parameters come as a set: also give {} (or remove them all to match {model} to the reference tyre)",
                missing.join(", ")
            ),
        );
    }
}

fn check_wheel(axle: &str, w: &Wheel, fail: &mut impl FnMut(&str, String)) {
    if w.rim_radius_m >= w.tyre_radius_m {
        fail(
            &format!("wheels.{axle}.rim_radius_m"),
            format!(
                "{} m must be below the tyre radius ({} m)",
                w.rim_radius_m, w.tyre_radius_m
            ),
        );
    }
    if w.loaded_radius_m > w.tyre_radius_m || w.loaded_radius_m <= w.rim_radius_m {
        fail(
            &format!("wheels.{axle}.loaded_radius_m"),
            format!(
                "{} m must lie between the rim radius ({} m) and the unloaded tyre radius ({} m)",
                w.loaded_radius_m, w.rim_radius_m, w.tyre_radius_m
            ),
        );
    }
}

fn check_spring(axle: &str, s: &AxleSuspension, fail: &mut impl FnMut(&str, String)) {
    match (s.ride_frequency_hz, s.wheel_rate_n_per_m) {
        (Some(_), Some(_)) => fail(
            &format!("suspension.{axle}.wheel_rate_n_per_m"),
            "give ride_frequency_hz or wheel_rate_n_per_m, not both".into(),
        ),
        (None, None) => fail(
            &format!("suspension.{axle}.ride_frequency_hz"),
            "missing: give ride_frequency_hz or wheel_rate_n_per_m".into(),
        ),
        _ => {}
    }
}
