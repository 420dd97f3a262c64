//! Quantities that follow directly from the setup: static loads, air, rotating inertia,
//! springs and dampers. Formulas: portfolio §1.4, §1.5, §2.1-2.3 as corrected in NOTES.md.

use std::f64::consts::PI;

use crate::setup::Setup;
use crate::setup::choice::{FrequencyMassBasis, Layout};
use crate::setup::model::{AxleSuspension, Wheel};
use crate::table::{Cell, Column, Table};

/// Standard gravity [m/s²].
pub const G: f64 = 9.80665;
/// Sea-level standard pressure [Pa].
pub const P0_PA: f64 = 101_325.0;
/// Temperature lapse rate [K/m].
pub const LAPSE_K_PER_M: f64 = 0.0065;
/// Molar mass of dry air [kg/mol].
pub const AIR_MOLAR_MASS: f64 = 0.028_964_4;
/// Universal gas constant [J/(mol·K)].
pub const GAS_CONSTANT: f64 = 8.314_46;

/// Air pressure at `altitude_m` with the local temperature `temperature_c` (NOTES.md §1.4):
/// p = p₀·(1 − L·h/T₀)^(g·M/(R·L)), T₀ = T + 273.15 + L·h.
pub fn air_pressure_pa(altitude_m: f64, temperature_c: f64) -> f64 {
    let t0 = temperature_c + 273.15 + LAPSE_K_PER_M * altitude_m;
    let exponent = G * AIR_MOLAR_MASS / (GAS_CONSTANT * LAPSE_K_PER_M);
    P0_PA * (1.0 - LAPSE_K_PER_M * altitude_m / t0).powf(exponent)
}

/// Ideal-gas density ρ = p·M/(R·T) at the local temperature (portfolio §1.4).
pub fn air_density_kg_m3(altitude_m: f64, temperature_c: f64) -> f64 {
    air_pressure_pa(altitude_m, temperature_c) * AIR_MOLAR_MASS
        / (GAS_CONSTANT * (temperature_c + 273.15))
}

/// Spin inertia of one wheel: rim as a disc, tyre as a thick ring (NOTES.md §1.5):
/// I = ½·m_rim·r_rim² + ½·m_tyre·(r_tyre² + r_rim²).
pub fn wheel_inertia_kgm2(w: &Wheel) -> f64 {
    0.5 * w.rim_mass_kg * w.rim_radius_m.powi(2)
        + 0.5 * w.tyre_mass_kg * (w.tyre_radius_m.powi(2) + w.rim_radius_m.powi(2))
}

/// The radius that turns the driven wheels' road speed into the engine's: for a torque split
/// with front share s (0 RWD, 1 FWD), 1/r = s/r_front + (1 − s)/r_rear. The split's power
/// balance T·ω_in = Σ s_a·T·ω_a puts its input at ω_in = Σ s_a·ω_a, and ω_a = v/r_a rolling.
pub fn driven_radius_m(front_share: f64, front_radius_m: f64, rear_radius_m: f64) -> f64 {
    1.0 / (front_share / front_radius_m + (1.0 - front_share) / rear_radius_m)
}

/// The front axle's share of the drive torque: 0 RWD, 1 FWD, the setup's split for AWD.
pub fn front_drive_share(s: &Setup) -> f64 {
    match s.powertrain.layout {
        Layout::Rwd => 0.0,
        Layout::Fwd => 1.0,
        Layout::Awd => s.powertrain.front_torque_fraction,
    }
}

/// Σ I/r² of each axle's two wheels (front, rear), kg: what spinning them up adds to the mass
/// a drive accelerates (Gillespie ch. 2, "effective mass").
pub fn axle_wheels_equivalent_mass_kg(s: &Setup) -> [f64; 2] {
    [&s.wheels.front, &s.wheels.rear]
        .map(|w| 2.0 * wheel_inertia_kgm2(w) / w.loaded_radius_m.powi(2))
}

/// Wheel rate from ride frequency, k = (2πf)²·m (portfolio §2.3).
pub fn wheel_rate_from_frequency(frequency_hz: f64, mass_kg: f64) -> f64 {
    (2.0 * PI * frequency_hz).powi(2) * mass_kg
}

/// Critical damping Cc = 2·sqrt(k·m) (portfolio §2.3).
pub fn critical_damping(rate_n_per_m: f64, mass_kg: f64) -> f64 {
    2.0 * (rate_n_per_m * mass_kg).sqrt()
}

/// The portfolio's first-guess damping ratio (§2.3).
pub const FIRST_GUESS_ZETA: f64 = 0.4;

/// One axle's spring and damper figures.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleRide {
    /// Static sprung mass on the axle [kg].
    pub sprung_mass_kg: f64,
    /// The mass k and Cc are computed with (sprung or whole axle, per the setup).
    pub rate_mass_kg: f64,
    pub wheel_rate_n_per_m: f64,
    pub ride_frequency_hz: f64,
    pub critical_damping_ns_per_m: f64,
    pub first_guess_damper_ns_per_m: f64,
    /// The setup's damper as a fraction of critical.
    pub damping_ratio: f64,
}

/// Everything on the Setup screen's right-hand side.
#[derive(Debug, Clone, PartialEq)]
pub struct Derived {
    pub cg_to_front_m: f64,
    pub cg_to_rear_m: f64,
    pub front_axle_load_n: f64,
    pub rear_axle_load_n: f64,
    pub sprung_mass_kg: f64,
    pub air_pressure_pa: f64,
    pub air_density_kg_m3: f64,
    pub front_wheel_inertia_kgm2: f64,
    pub rear_wheel_inertia_kgm2: f64,
    pub total_wheel_inertia_kgm2: f64,
    /// Σ I/r² of the four wheels [kg].
    pub wheels_equivalent_mass_kg: f64,
    /// Engine-side inertia seen at the wheels in first gear [kg].
    pub driveline_equivalent_mass_first_gear_kg: f64,
    /// Mass plus every rotating equivalent mass, first gear [kg].
    pub effective_mass_first_gear_kg: f64,
    pub front: AxleRide,
    pub rear: AxleRide,
    pub wheelbase_delay_s: f64,
    pub table: Table,
}

impl Derived {
    pub fn new(s: &Setup) -> Derived {
        let v = &s.vehicle;
        let front_mass = v.mass_kg * v.front_weight_fraction;
        let rear_mass = v.mass_kg - front_mass;
        let sprung =
            v.mass_kg - s.suspension.front.unsprung_mass_kg - s.suspension.rear.unsprung_mass_kg;
        let basis = s.suspension.frequency_mass_basis;
        let front = axle_ride(&s.suspension.front, front_mass, basis);
        let rear = axle_ride(&s.suspension.rear, rear_mass, basis);

        let i_front = wheel_inertia_kgm2(&s.wheels.front);
        let i_rear = wheel_inertia_kgm2(&s.wheels.rear);
        let [front_eq, rear_eq] = axle_wheels_equivalent_mass_kg(s);
        let wheels_eq = front_eq + rear_eq;
        let pt = &s.powertrain;
        let overall_first = pt.gear_ratios.first().copied().unwrap_or(1.0)
            * pt.primary_ratio
            * pt.final_drive_ratio;
        let driven_radius = driven_radius_m(
            front_drive_share(s),
            s.wheels.front.loaded_radius_m,
            s.wheels.rear.loaded_radius_m,
        );
        let driveline_eq =
            pt.driveline_inertia_kgm2 * overall_first.powi(2) / driven_radius.powi(2);
        let pressure = air_pressure_pa(s.environment.altitude_m, s.environment.air_temperature_c);

        let mut d = Derived {
            cg_to_front_m: v.wheelbase_m * (1.0 - v.front_weight_fraction),
            cg_to_rear_m: v.wheelbase_m * v.front_weight_fraction,
            front_axle_load_n: front_mass * G,
            rear_axle_load_n: rear_mass * G,
            sprung_mass_kg: sprung,
            air_pressure_pa: pressure,
            air_density_kg_m3: air_density_kg_m3(
                s.environment.altitude_m,
                s.environment.air_temperature_c,
            ),
            front_wheel_inertia_kgm2: i_front,
            rear_wheel_inertia_kgm2: i_rear,
            total_wheel_inertia_kgm2: 2.0 * (i_front + i_rear),
            wheels_equivalent_mass_kg: wheels_eq,
            driveline_equivalent_mass_first_gear_kg: driveline_eq,
            effective_mass_first_gear_kg: v.mass_kg + wheels_eq + driveline_eq,
            front,
            rear,
            wheelbase_delay_s: v.wheelbase_m / (s.ride.speed_kmh / 3.6),
            table: Table {
                id: String::new(),
                title: String::new(),
                columns: vec![],
                rows: vec![],
            },
        };
        d.table = d.build_table();
        d
    }

    fn build_table(&self) -> Table {
        let row = |key: &str, label: &str, value: f64, unit: &str, source: &str| {
            vec![
                Cell::from(key),
                Cell::from(label),
                Cell::number(value, "not defined for this setup"),
                Cell::from(unit),
                Cell::from(source),
            ]
        };
        let mut rows = vec![
            row(
                "cg_to_front_m",
                "a, CG to front axle",
                self.cg_to_front_m,
                "m",
                "portfolio §2.1",
            ),
            row(
                "cg_to_rear_m",
                "b, CG to rear axle",
                self.cg_to_rear_m,
                "m",
                "portfolio §2.1",
            ),
            row(
                "front_axle_load_n",
                "front axle load",
                self.front_axle_load_n,
                "N",
                "m·g·f",
            ),
            row(
                "rear_axle_load_n",
                "rear axle load",
                self.rear_axle_load_n,
                "N",
                "m·g·(1-f)",
            ),
            row(
                "sprung_mass_kg",
                "sprung mass",
                self.sprung_mass_kg,
                "kg",
                "m - unsprung",
            ),
            row(
                "air_pressure_pa",
                "air pressure",
                self.air_pressure_pa,
                "Pa",
                "portfolio §1.4",
            ),
            row(
                "air_density_kg_m3",
                "air density",
                self.air_density_kg_m3,
                "kg/m³",
                "portfolio §1.4",
            ),
            row(
                "front_wheel_inertia_kgm2",
                "front I, one wheel",
                self.front_wheel_inertia_kgm2,
                "kg·m²",
                "portfolio §1.5",
            ),
            row(
                "rear_wheel_inertia_kgm2",
                "rear I, one wheel",
                self.rear_wheel_inertia_kgm2,
                "kg·m²",
                "portfolio §1.5",
            ),
            row(
                "total_wheel_inertia_kgm2",
                "I, four wheels",
                self.total_wheel_inertia_kgm2,
                "kg·m²",
                "portfolio §1.5",
            ),
            row(
                "wheels_equivalent_mass_kg",
                "wheels eq. mass",
                self.wheels_equivalent_mass_kg,
                "kg",
                "ΣI/r²",
            ),
            row(
                "driveline_equivalent_mass_first_gear_kg",
                "drive eq. mass, 1st",
                self.driveline_equivalent_mass_first_gear_kg,
                "kg",
                "I·i²/r²",
            ),
            row(
                "effective_mass_first_gear_kg",
                "eff. mass, 1st",
                self.effective_mass_first_gear_kg,
                "kg",
                "m + eq. masses",
            ),
        ];
        for (axle, a) in [("front", &self.front), ("rear", &self.rear)] {
            rows.extend([
                row(
                    &format!("{axle}_sprung_mass_kg"),
                    &format!("{axle} sprung mass"),
                    a.sprung_mass_kg,
                    "kg",
                    "axle mass - unsprung",
                ),
                row(
                    &format!("{axle}_wheel_rate_n_per_m"),
                    &format!("{axle} wheel rate"),
                    a.wheel_rate_n_per_m,
                    "N/m",
                    "portfolio §2.3",
                ),
                row(
                    &format!("{axle}_ride_frequency_hz"),
                    &format!("{axle} ride frequency"),
                    a.ride_frequency_hz,
                    "Hz",
                    "portfolio §2.3",
                ),
                row(
                    &format!("{axle}_critical_damping_ns_per_m"),
                    &format!("{axle} Cc"),
                    a.critical_damping_ns_per_m,
                    "N·s/m",
                    "portfolio §2.3",
                ),
                row(
                    &format!("{axle}_first_guess_damper_ns_per_m"),
                    &format!("{axle} 0.4·Cc"),
                    a.first_guess_damper_ns_per_m,
                    "N·s/m",
                    "portfolio §2.3",
                ),
                row(
                    &format!("{axle}_damping_ratio"),
                    &format!("{axle} zeta, setup"),
                    a.damping_ratio,
                    "-",
                    "c/Cc",
                ),
            ]);
        }
        rows.push(row(
            "wheelbase_delay_s",
            "rear delay l/V",
            self.wheelbase_delay_s,
            "s",
            "portfolio §2.2",
        ));
        Table {
            id: "setup_derived".into(),
            title: "Derived quantities".into(),
            columns: vec![
                Column::new("key", "key", ""),
                Column::new("quantity", "quantity", ""),
                Column::new("value", "value", ""),
                Column::new("unit", "unit", ""),
                Column::new("source", "source", ""),
            ],
            rows,
        }
    }
}

fn axle_ride(s: &AxleSuspension, axle_mass_kg: f64, basis: FrequencyMassBasis) -> AxleRide {
    let sprung = axle_mass_kg - s.unsprung_mass_kg;
    let m = match basis {
        FrequencyMassBasis::Sprung => sprung,
        FrequencyMassBasis::Axle => axle_mass_kg,
    };
    let (k, f) = match (s.ride_frequency_hz, s.wheel_rate_n_per_m) {
        (Some(f), _) => (wheel_rate_from_frequency(f, m), f),
        (None, Some(k)) => (k, (k / m).sqrt() / (2.0 * PI)),
        (None, None) => (f64::NAN, f64::NAN),
    };
    let cc = critical_damping(k, m);
    AxleRide {
        sprung_mass_kg: sprung,
        rate_mass_kg: m,
        wheel_rate_n_per_m: k,
        ride_frequency_hz: f,
        critical_damping_ns_per_m: cc,
        first_guess_damper_ns_per_m: FIRST_GUESS_ZETA * cc,
        damping_ratio: s.damper_ns_per_m / cc,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standard_atmosphere_at_sea_level() {
        // ISA: 101325 Pa and 1.2250 kg/m³ at 0 m, 15 °C.
        assert!((air_pressure_pa(0.0, 15.0) - 101_325.0).abs() < 1e-9);
        assert!((air_density_kg_m3(0.0, 15.0) - 1.2250).abs() < 1.2250e-3);
    }

    #[test]
    fn standard_atmosphere_aloft() {
        // ISA table: 1000 m, 8.5 °C: 89 875 Pa, 1.1117 kg/m³.
        assert!((air_pressure_pa(1000.0, 8.5) - 89_875.0).abs() < 10.0);
        assert!((air_density_kg_m3(1000.0, 8.5) - 1.1117).abs() < 1e-3);
    }

    #[test]
    fn disc_and_ring_inertia() {
        // Rim alone: a disc, ½·m·r². Tyre alone: thick ring, ½·m·(R² + r²).
        let rim = Wheel {
            rim_mass_kg: 2.0,
            tyre_mass_kg: 0.0,
            rim_radius_m: 0.1,
            tyre_radius_m: 0.2,
            loaded_radius_m: 0.19,
        };
        assert!((wheel_inertia_kgm2(&rim) - 0.01).abs() < 1e-12);
        let tyre = Wheel {
            rim_mass_kg: 0.0,
            tyre_mass_kg: 4.0,
            ..rim
        };
        assert!((wheel_inertia_kgm2(&tyre) - 0.5 * 4.0 * (0.04 + 0.01)).abs() < 1e-12);
    }
}
