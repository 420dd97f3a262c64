//! The car-at-its-limit analysis: the quasi-steady car, its g-g-V diagram and its skidpad.

use super::CarInputs;
use super::ggv::Ggv;
use super::skidpad::Skidpad;
use super::trim::Car;
use crate::table::Table;

#[derive(Debug, Clone, PartialEq)]
pub struct Limits {
    pub car: Car,
    pub ggv: Result<Ggv, String>,
    pub skidpad: Result<Skidpad, String>,
    pub skidpad_radius_m: f64,
    /// `limits_speed`, `limits_ggv`, `limits_skidpad`, `limits_car`.
    pub tables: Vec<Table>,
}

impl Limits {
    pub fn of(inputs: &CarInputs) -> Limits {
        Limits::on(inputs, Car::new(inputs))
    }

    /// The analysis of `car`, built from `inputs` (its wheel envelopes kept from an earlier
    /// car, [`Car::with_envelopes`]).
    pub fn on(inputs: &CarInputs, car: Car) -> Limits {
        let mut limits = Limits {
            ggv: Ggv::of(&car),
            skidpad: Skidpad::of(&car, inputs.skidpad_radius_m),
            skidpad_radius_m: inputs.skidpad_radius_m,
            car,
            tables: Vec::new(),
        };
        limits.tables = limits.build_tables();
        limits
    }
}
