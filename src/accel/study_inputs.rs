//! What the CG-height study and the sensitivity table read: the run's inputs and the few setup
//! values a re-solve needs to change one of them (density from altitude, the AWD split, the
//! final drive). Both studies re-solve the full run; nothing is linearised.

use super::splits::{RUN_DISTANCE_M, RUN_SPEED_MPS};
use std::sync::OnceLock;

use super::{AccelInputs, DT_S, Sample, Splits, simulate};
use crate::derived::air_density_kg_m3;
use crate::setup::Setup;
use crate::setup::choice::Layout;
use crate::stop::{Stop, never};
use crate::tyre::Tyre;

#[derive(Debug, Clone, PartialEq)]
pub struct StudyInputs {
    pub run: AccelInputs,
    pub layout: Layout,
    /// The front torque share when the study runs the car as AWD: the setup's, or for a
    /// two-wheel-drive setup (share 0 or 1) the static front weight fraction.
    pub awd_front_torque_fraction: f64,
    pub altitude_m: f64,
    pub air_temperature_c: f64,
    pub final_drive_ratio: f64,
}

impl StudyInputs {
    pub fn of(setup: &Setup, tyres: [Tyre; 2]) -> StudyInputs {
        StudyInputs {
            run: AccelInputs::of(setup, tyres),
            layout: setup.powertrain.layout,
            awd_front_torque_fraction: match setup.powertrain.front_torque_fraction {
                share if share > 0.0 && share < 1.0 => share,
                _ => setup.vehicle.front_weight_fraction,
            },
            altitude_m: setup.environment.altitude_m,
            air_temperature_c: setup.environment.air_temperature_c,
            final_drive_ratio: setup.powertrain.final_drive_ratio,
        }
    }

    /// Air density of the run, kg/m³.
    pub fn air_density_kg_m3(&self) -> f64 {
        air_density_kg_m3(self.altitude_m, self.air_temperature_c)
    }

    /// The run's inputs with the car driven as `layout`.
    pub fn with_layout(&self, layout: Layout) -> AccelInputs {
        AccelInputs {
            front_drive_fraction: match layout {
                Layout::Rwd => 0.0,
                Layout::Fwd => 1.0,
                Layout::Awd => self.awd_front_torque_fraction,
            },
            ..self.run.clone()
        }
    }
}

/// What a study keeps of one full run: its splits and its launch (first driven) sample.
pub type Outcome = (Splits, Option<Sample>);

/// The splits of one full run of `inputs`, the launch sample beside them.
pub fn splits_of(inputs: &AccelInputs) -> Outcome {
    let run = simulate(inputs, DT_S, RUN_DISTANCE_M, RUN_SPEED_MPS);
    let launch = run.samples.first().copied();
    (Splits::of(&run), launch)
}

/// The studies' runs, with the run of the setup's own inputs made once (when first asked for)
/// and shared: the CG study's point at the setup's height and layout and the slip study's run
/// in the setup's own slip mode are that run, and a parameter the run does not read is worth
/// nothing without a run.
pub struct Runs<'a> {
    own_inputs: &'a AccelInputs,
    own: OnceLock<Outcome>,
    /// Once it says stop, the other runs are skipped (their outcome reached nothing) and the
    /// studies made of them are dropped ([`crate::stop`]).
    stop: Stop<'a>,
}

impl<'a> Runs<'a> {
    pub fn new(own_inputs: &'a AccelInputs) -> Runs<'a> {
        Runs::until(own_inputs, &never)
    }

    /// Runs whose work ends when `stop` says so.
    pub fn until(own_inputs: &'a AccelInputs, stop: Stop<'a>) -> Runs<'a> {
        Runs {
            own_inputs,
            own: OnceLock::new(),
            stop,
        }
    }

    /// Whether the runs were told to stop: what they gave since is not to be used.
    pub fn stopped(&self) -> bool {
        (self.stop)()
    }

    /// The outcome of the setup's own run.
    pub fn own(&self) -> &Outcome {
        self.own.get_or_init(|| splits_of(self.own_inputs))
    }

    /// The outcome of a run of `inputs`: the setup's own when they are its inputs exactly.
    pub fn of(&self, inputs: &AccelInputs) -> Outcome {
        if inputs == self.own_inputs {
            self.own().clone()
        } else if self.stopped() {
            Outcome::default()
        } else {
            splits_of(inputs)
        }
    }
}
