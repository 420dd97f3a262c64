//! Derived quantities against the portfolio's printed numbers (NOTES.md, §2.2-2.3), using
//! the audi-r8-ride setup, and against closed forms.

mod common;

use trackside::derived::Derived;
use trackside::setup;

fn audi() -> Derived {
    let file = setup::load(&common::setup_path("audi-r8-ride.toml"), &[]).unwrap();
    Derived::new(&file.setup)
}

/// `value` within half a unit of the last printed digit of `printed`.
fn assert_printed(value: f64, printed: f64, decimals: i32, what: &str) {
    let half = 0.5 * 10f64.powi(-decimals);
    assert!(
        (value - printed).abs() <= half,
        "{what}: {value} is not {printed} to {decimals} decimals"
    );
}

#[test]
fn spring_rates_match_the_portfolio() {
    let d = audi();
    // k = 64.488 / 105.422 N/mm (portfolio §2.3).
    assert_printed(
        d.front.wheel_rate_n_per_m / 1000.0,
        64.488,
        3,
        "front k [N/mm]",
    );
    assert_printed(
        d.rear.wheel_rate_n_per_m / 1000.0,
        105.422,
        3,
        "rear k [N/mm]",
    );
}

#[test]
fn critical_and_first_guess_dampers_match_the_portfolio() {
    let d = audi();
    assert_printed(
        d.front.critical_damping_ns_per_m / 1000.0,
        13.685,
        3,
        "front Cc [N·s/mm]",
    );
    assert_printed(
        d.rear.critical_damping_ns_per_m / 1000.0,
        19.739,
        3,
        "rear Cc [N·s/mm]",
    );
    assert_printed(
        d.front.first_guess_damper_ns_per_m / 1000.0,
        5.474,
        3,
        "front 0.4·Cc [N·s/mm]",
    );
    assert_printed(
        d.rear.first_guess_damper_ns_per_m / 1000.0,
        7.896,
        3,
        "rear 0.4·Cc [N·s/mm]",
    );
}

#[test]
fn wheelbase_delay_and_cg_position_match_the_portfolio() {
    let d = audi();
    assert_printed(
        d.wheelbase_delay_s,
        0.0954,
        4,
        "delay 2.65 m at 100 km/h [s]",
    );
    // a = 2650 mm · 0.56 = 1484 mm, b = 1166 mm (§2.1).
    assert_printed(d.cg_to_front_m * 1000.0, 1484.0, 0, "a [mm]");
    assert_printed(d.cg_to_rear_m * 1000.0, 1166.0, 0, "b [mm]");
    // Table 1: 1485 kg sprung.
    assert_printed(d.sprung_mass_kg, 1485.0, 0, "sprung mass [kg]");
}

#[test]
fn sprung_basis_uses_axle_mass_less_unsprung() {
    // With the usual definition the front rate uses 726 − 75 = 651 kg: k = (2π·1.5)²·651.
    let set = "suspension.frequency_mass_basis=sprung".parse().unwrap();
    let file = setup::load(&common::setup_path("audi-r8-ride.toml"), &[set]).unwrap();
    let d = Derived::new(&file.setup);
    let expected = (2.0 * std::f64::consts::PI * 1.5f64).powi(2) * 651.0;
    assert!((d.front.wheel_rate_n_per_m - expected).abs() < 1e-6);
}

#[test]
fn equivalent_mass_adds_i_over_r_squared() {
    let file = setup::builtin(&[]).unwrap();
    let s = &file.setup;
    let d = Derived::new(s);
    let w = &s.wheels.front;
    // Closed form for the default's identical wheels: 4·I/r², I from disc + thick ring.
    let i = 0.5 * w.rim_mass_kg * w.rim_radius_m.powi(2)
        + 0.5 * w.tyre_mass_kg * (w.tyre_radius_m.powi(2) + w.rim_radius_m.powi(2));
    assert!((d.wheels_equivalent_mass_kg - 4.0 * i / w.loaded_radius_m.powi(2)).abs() < 1e-9);
    let pt = &s.powertrain;
    let ratio = pt.gear_ratios[0] * pt.primary_ratio * pt.final_drive_ratio;
    let driveline = pt.driveline_inertia_kgm2 * ratio.powi(2) / w.loaded_radius_m.powi(2);
    assert!(
        (d.effective_mass_first_gear_kg
            - (s.vehicle.mass_kg + d.wheels_equivalent_mass_kg + driveline))
            .abs()
            < 1e-9
    );
}
