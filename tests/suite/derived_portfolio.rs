//! Derived quantities against the portfolio's printed numbers (NOTES.md, §2.2-2.3), using
//! the audi-r8-ride setup, and against closed forms.

use crate::common;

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
    // Hand-worked wheels: no rim mass, a 4 kg tyre from r = 0.1 m to R = 0.2 m (thick ring):
    // I = ½·4·(0.2² + 0.1²) = 0.1 kg·m², rolling on 0.2 m: I/r² = 2.5 kg, four wheels 10 kg.
    // Engine side 0.01 kg·m² through 11.5 : 1 on 0.2 m: 0.01·11.5²/0.2² = 33.0625 kg.
    let mut sets: Vec<String> = [
        "powertrain.driveline_inertia_kgm2=0.01",
        "powertrain.final_drive_ratio=11.5",
        "powertrain.primary_ratio=1",
        "powertrain.gear_ratios=[1]",
    ]
    .map(String::from)
    .to_vec();
    for axle in ["front", "rear"] {
        for kv in [
            "rim_mass_kg=0",
            "tyre_mass_kg=4",
            "rim_radius_m=0.1",
            "tyre_radius_m=0.2",
            "loaded_radius_m=0.2",
        ] {
            sets.push(format!("wheels.{axle}.{kv}"));
        }
    }
    let overrides: Vec<setup::Override> = sets.iter().map(|s| s.parse().unwrap()).collect();
    let d = Derived::new(&setup::builtin(&overrides).unwrap().setup);
    assert!((d.front_wheel_inertia_kgm2 - 0.1).abs() < 1e-12);
    assert!((d.wheels_equivalent_mass_kg - 10.0).abs() < 1e-9);
    assert!((d.driveline_equivalent_mass_first_gear_kg - 33.0625).abs() < 1e-9);
    assert!((d.effective_mass_first_gear_kg - (285.0 + 10.0 + 33.0625)).abs() < 1e-9);
}
