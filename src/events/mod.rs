//! The FS dynamic events scored: acceleration, skidpad, autocross and endurance times turned
//! into points by the FSAE Rules 2024 formulas, the endurance's energy from its lap traces,
//! the efficiency factor where the setup gives its references, and what each setup change is
//! worth in time and points.

pub mod analysis;
pub mod energy;
pub mod keys;
pub mod points;
pub mod reason;
pub mod sensitivity;
mod sensitivity_tables;
pub mod settings;
mod tables;

pub use analysis::{EventTimes, Events, Scores};
pub use sensitivity::{EventsSensitivity, SensitivityInputs, SensitivityRuns};
pub use settings::EventsSettings;
