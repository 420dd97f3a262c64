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
        let car = Car::new(inputs);
        let skidpad = Skidpad::of(&car, inputs.skidpad_radius_m);
        Limits::with_skidpad(car, skidpad, inputs.skidpad_radius_m)
    }

    /// The analysis of `car` (its wheel envelopes may be kept from an earlier car,
    /// [`Car::with_envelopes`]) with its `skidpad` run on a circle of `skidpad_radius_m`,
    /// solved before (the solver's skidpad stage, which the events read too).
    pub fn with_skidpad(
        car: Car,
        skidpad: Result<Skidpad, String>,
        skidpad_radius_m: f64,
    ) -> Limits {
        let mut limits = Limits {
            ggv: Ggv::of(&car),
            skidpad,
            skidpad_radius_m,
            car,
            tables: Vec::new(),
        };
        limits.tables = limits.build_tables();
        limits
    }
}
