//! Straight-line acceleration from standstill (portfolio §1, corrected by NOTES.md): the time
//! to 75 m (the Formula Student event, timed from the line with the car staged 0.30 m behind it)
//! and to 100 m, with the tyre at the driver's target slip ratio, load transfer solved at every
//! step, aero, rolling resistance, air density, slope, rotating inertia, gears with shift time,
//! the rev limiter and an optional power cap.

pub mod cg_study;
mod inputs;
mod powertrain;
pub mod sensitivity;
mod simulate;
mod splits;
mod studies;
mod study_inputs;
mod traction;

pub use inputs::AccelInputs;
pub use simulate::{Limit, Run, Sample, Shift, simulate};
pub use splits::{Accel, DT_S, Splits};
pub use studies::AccelStudies;
pub use study_inputs::StudyInputs;
