//! Straight-line acceleration from standstill (portfolio §1, corrected by NOTES.md): the time
//! to 75 m (the Formula Student event, timed from the line with the car staged 0.30 m behind it)
//! and to 100 m, with each driven axle giving the smaller of its tyre's and the powertrain's
//! force (the tyre held at the driver's target slip or at its peak), load transfer solved at
//! every step, aero, rolling resistance, air density, slope, rotating inertia, gears with shift
//! time, the rev limiter and an optional power cap.

pub mod cg_study;
mod inputs;
pub mod keys;
mod powertrain;
pub mod sensitivity;
mod simulate;
pub mod slip_study;
mod splits;
mod studies;
mod study_inputs;
mod traction;

pub use inputs::AccelInputs;
pub use simulate::{Limit, Run, Sample, Shift, simulate};
pub use splits::{Accel, DT_S, Splits, TIME_KEYS};
pub use studies::AccelStudies;
pub use study_inputs::{StudyInputs, splits_of};
