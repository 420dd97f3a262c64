//! What the acceleration run reads from a setup, as plain numbers and the driven tyres.

use crate::derived::{
    G, air_density_kg_m3, axle_wheels_equivalent_mass_kg, driven_radius_m, front_drive_share,
};
use crate::setup::Setup;
use crate::setup::choice::SlipMode;
use crate::tyre::Tyre;

/// Every input of one acceleration run, SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct AccelInputs {
    pub mass_kg: f64,
    pub cg_height_m: f64,
    pub wheelbase_m: f64,
    pub front_weight_fraction: f64,
    /// ½·ρ·C_L·A and ½·ρ·C_D·A, N per (m/s)².
    pub downforce_n_per_v2: f64,
    pub drag_n_per_v2: f64,
    pub aero_front_fraction: f64,
    /// Height the drag acts at, m: its pitch moment F_D·h_cp unloads the front axle.
    pub centre_of_pressure_height_m: f64,
    /// Road slope, rad, positive uphill.
    pub slope_rad: f64,
    /// c_rr = base + (1/p)·(0.01 + 0.0095·(v/100)²), p in bar, v in km/h (NOTES.md §1.2.2).
    pub rolling_base: f64,
    pub pressure_bar: f64,
    /// The tyre of each axle (front, rear) and its loaded radius, m.
    pub tyres: [Tyre; 2],
    pub wheel_radius_m: [f64; 2],
    /// Share of the drive torque on the front axle: 0 RWD, 1 FWD, the split for AWD.
    pub front_drive_fraction: f64,
    /// Scales the tyres' friction, not their slip stiffness: F_g(κ) = g·F(κ/g) (1 dry).
    pub grip_scale: f64,
    /// What sets a driven tyre's slip while the tyre limits: the target, or its peak.
    pub slip_mode: SlipMode,
    pub target_slip_ratio: f64,
    /// Σ I/r² of each axle's two wheels (front, rear), kg.
    pub wheels_equivalent_mass_kg: [f64; 2],
    /// Engine-side inertia, kg·m² (adds I·i²/r² in each gear).
    pub driveline_inertia_kgm2: f64,
    pub torque_rpm: Vec<f64>,
    pub torque_nm: Vec<f64>,
    /// Overall ratio engine : wheel of each gear (gear × primary × final drive).
    pub overall_ratios: Vec<f64>,
    pub efficiency: f64,
    pub shift_time_s: f64,
    pub rev_limit_rpm: f64,
    pub power_cap_w: Option<f64>,
    pub launch_rpm: f64,
}

impl AccelInputs {
    /// The inputs of `setup`, with the tyre each axle uses (`AxleTyres::chosen`).
    pub fn of(setup: &Setup, tyres: [Tyre; 2]) -> AccelInputs {
        let (v, a, e, p) = (
            &setup.vehicle,
            &setup.aero,
            &setup.environment,
            &setup.powertrain,
        );
        let rho = air_density_kg_m3(e.altitude_m, e.air_temperature_c);
        let radius = [
            setup.wheels.front.loaded_radius_m,
            setup.wheels.rear.loaded_radius_m,
        ];
        AccelInputs {
            mass_kg: v.mass_kg,
            cg_height_m: v.cg_height_m,
            wheelbase_m: v.wheelbase_m,
            front_weight_fraction: v.front_weight_fraction,
            downforce_n_per_v2: 0.5 * rho * a.downforce_coefficient * a.reference_area_m2,
            drag_n_per_v2: 0.5 * rho * a.drag_coefficient * a.reference_area_m2,
            aero_front_fraction: a.front_balance_fraction,
            centre_of_pressure_height_m: a.centre_of_pressure_height_m.unwrap_or(v.cg_height_m),
            slope_rad: e.slope_deg.to_radians(),
            rolling_base: setup.tyres.rolling_resistance_base,
            pressure_bar: setup.tyres.pressure_bar,
            tyres,
            wheel_radius_m: radius,
            front_drive_fraction: front_drive_share(setup),
            grip_scale: e.grip_scale,
            slip_mode: setup.driver.slip_mode,
            target_slip_ratio: setup.driver.target_slip_ratio,
            wheels_equivalent_mass_kg: axle_wheels_equivalent_mass_kg(setup),
            driveline_inertia_kgm2: p.driveline_inertia_kgm2,
            torque_rpm: p.torque_rpm.clone(),
            torque_nm: p.torque_nm.clone(),
            overall_ratios: p
                .gear_ratios
                .iter()
                .map(|g| g * p.primary_ratio * p.final_drive_ratio)
                .collect(),
            efficiency: p.efficiency,
            shift_time_s: p.shift_time_s,
            rev_limit_rpm: p.rev_limit_rpm,
            power_cap_w: p.power_cap_kw.map(|kw| kw * 1e3),
            launch_rpm: p.launch_rpm,
        }
    }

    /// Static weight on the road, N.
    pub fn weight_n(&self) -> f64 {
        self.mass_kg * G
    }

    /// Each axle's share of the drive torque (front, rear).
    pub fn drive_shares(&self) -> [f64; 2] {
        [self.front_drive_fraction, 1.0 - self.front_drive_fraction]
    }

    /// The radius that turns road speed into driven-wheel speed ([`driven_radius_m`]).
    pub fn driven_radius_m(&self) -> f64 {
        driven_radius_m(
            self.front_drive_fraction,
            self.wheel_radius_m[0],
            self.wheel_radius_m[1],
        )
    }
}
