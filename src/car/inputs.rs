//! What the quasi-steady car reads from a setup, as plain numbers and the axle tyres.

use crate::derived::{
    Derived, G, air_density_kg_m3, axle_wheels_equivalent_mass_kg, driven_radius_m,
    front_drive_share,
};
use crate::setup::Setup;
use crate::setup::choice::Layout;
use crate::tyre::Tyre;
use crate::tyre::axle::{Axle, AxleTyres};

/// Every input of the quasi-steady car, SI units; `[front, rear]` per axle.
#[derive(Debug, Clone, PartialEq)]
pub struct CarInputs {
    /// Total mass with driver, kg: the load transfer uses it whole, not sprung and unsprung
    /// apart.
    pub mass_kg: f64,
    pub cg_height_m: f64,
    pub wheelbase_m: f64,
    pub front_weight_fraction: f64,
    pub track_m: [f64; 2],
    pub roll_centre_height_m: [f64; 2],
    /// Springs as the wheel rate of the axle, both wheels together, N/m.
    pub axle_wheel_rate_n_per_m: [f64; 2],
    /// Anti-roll bar as a roll stiffness at the wheels, N·m/rad.
    pub anti_roll_bar_nm_per_rad: [f64; 2],
    /// Both tyres of the axle, N/m.
    pub axle_tyre_stiffness_n_per_m: [f64; 2],
    /// Static camber, rad; negative tops the wheels inward.
    pub static_camber_rad: [f64; 2],
    /// ½·ρ·C_L·A and ½·ρ·C_D·A, N per (m/s)².
    pub downforce_n_per_v2: f64,
    pub drag_n_per_v2: f64,
    pub aero_front_fraction: f64,
    /// Height of the drag's line of action, m.
    pub centre_of_pressure_height_m: f64,
    /// c_rr = base + (1/p)·(0.01 + 0.0095·(v/100)²), p in bar, v in km/h (NOTES.md §1.2.2).
    pub rolling_base: f64,
    pub pressure_bar: f64,
    /// The setup's tyre model of each axle (`AxleTyres::chosen`).
    pub tyres: [Tyre; 2],
    /// Scales the tyres' friction, not their stiffness.
    pub grip_scale: f64,
    /// Loaded radius of each axle's wheels, m.
    pub wheel_radius_m: [f64; 2],
    /// Share of the drive torque on the front axle: 0 RWD, 1 FWD, the split for AWD.
    pub front_drive_fraction: f64,
    pub torque_rpm: Vec<f64>,
    pub torque_nm: Vec<f64>,
    /// Overall ratio engine : wheel of each gear (gear × primary × final drive).
    pub overall_ratios: Vec<f64>,
    pub efficiency: f64,
    pub rev_limit_rpm: f64,
    pub power_cap_w: Option<f64>,
    pub launch_rpm: f64,
    /// Σ I/r² of each axle's two wheels (front, rear), kg: what spinning them up adds to the
    /// mass the powertrain accelerates (Gillespie ch. 2, "effective mass"; the acceleration
    /// run's rule).
    pub wheels_equivalent_mass_kg: [f64; 2],
    /// Engine-side inertia, kg·m², seen at the wheels as I·i²/r² with r the driven radius
    /// (`derived::driven_radius_m`).
    pub driveline_inertia_kgm2: f64,
    pub driven_radius_m: f64,
    /// The drive is interrupted this long at each upshift, s.
    pub shift_time_s: f64,
    /// The front axle's share of the braking force.
    pub brake_front_share: f64,
    pub skidpad_radius_m: f64,
}

impl CarInputs {
    pub fn of(setup: &Setup) -> CarInputs {
        let tyres = Axle::BOTH.map(|axle| AxleTyres::new(setup, axle).chosen());
        CarInputs::with_tyres(setup, tyres)
    }

    /// The inputs of `setup` with the tyre of each axle given (the solve graph builds them
    /// once for every analysis).
    pub fn with_tyres(setup: &Setup, tyres: [Tyre; 2]) -> CarInputs {
        let (v, a, e, p, s) = (
            &setup.vehicle,
            &setup.aero,
            &setup.environment,
            &setup.powertrain,
            &setup.suspension,
        );
        let derived = Derived::new(setup);
        let rho = air_density_kg_m3(e.altitude_m, e.air_temperature_c);
        CarInputs {
            mass_kg: v.mass_kg,
            cg_height_m: v.cg_height_m,
            wheelbase_m: v.wheelbase_m,
            front_weight_fraction: v.front_weight_fraction,
            track_m: [v.track_front_m, v.track_rear_m],
            roll_centre_height_m: s.roll_centre_heights_m(),
            axle_wheel_rate_n_per_m: [
                derived.front.wheel_rate_n_per_m,
                derived.rear.wheel_rate_n_per_m,
            ],
            anti_roll_bar_nm_per_rad: [
                s.front.anti_roll_bar_nm_per_rad,
                s.rear.anti_roll_bar_nm_per_rad,
            ],
            axle_tyre_stiffness_n_per_m: [
                s.front.tyre_stiffness_n_per_m,
                s.rear.tyre_stiffness_n_per_m,
            ],
            static_camber_rad: [s.front.static_camber_rad, s.rear.static_camber_rad],
            downforce_n_per_v2: 0.5 * rho * a.downforce_coefficient * a.reference_area_m2,
            drag_n_per_v2: 0.5 * rho * a.drag_coefficient * a.reference_area_m2,
            aero_front_fraction: a.front_balance_fraction,
            // `aero.centre_of_pressure_height_m`, the CG height when the setup does not give it
            // (as the acceleration run reads it).
            centre_of_pressure_height_m: a.centre_of_pressure_height_m.unwrap_or(v.cg_height_m),
            rolling_base: setup.tyres.rolling_resistance_base,
            pressure_bar: setup.tyres.pressure_bar,
            tyres,
            grip_scale: e.grip_scale,
            wheel_radius_m: [
                setup.wheels.front.loaded_radius_m,
                setup.wheels.rear.loaded_radius_m,
            ],
            front_drive_fraction: match p.layout {
                Layout::Rwd => 0.0,
                Layout::Fwd => 1.0,
                Layout::Awd => p.front_torque_fraction,
            },
            torque_rpm: p.torque_rpm.clone(),
            torque_nm: p.torque_nm.clone(),
            overall_ratios: p
                .gear_ratios
                .iter()
                .map(|g| g * p.primary_ratio * p.final_drive_ratio)
                .collect(),
            efficiency: p.efficiency,
            rev_limit_rpm: p.rev_limit_rpm,
            power_cap_w: p.power_cap_kw.map(|kw| kw * 1e3),
            launch_rpm: p.launch_rpm,
            wheels_equivalent_mass_kg: axle_wheels_equivalent_mass_kg(setup),
            driveline_inertia_kgm2: p.driveline_inertia_kgm2,
            driven_radius_m: driven_radius_m(
                front_drive_share(setup),
                setup.wheels.front.loaded_radius_m,
                setup.wheels.rear.loaded_radius_m,
            ),
            shift_time_s: p.shift_time_s,
            brake_front_share: setup.brakes.front_share,
            skidpad_radius_m: setup.events.skidpad_radius_m,
        }
    }

    /// Static weight, N.
    pub fn weight_n(&self) -> f64 {
        self.mass_kg * G
    }

    /// CG to front axle a and to rear axle b, m.
    pub fn cg_to_axles_m(&self) -> (f64, f64) {
        let l = self.wheelbase_m;
        (
            l * (1.0 - self.front_weight_fraction),
            l * self.front_weight_fraction,
        )
    }

    /// Inflation pressure, Pa.
    pub fn pressure_pa(&self) -> f64 {
        self.pressure_bar * 1e5
    }
}
