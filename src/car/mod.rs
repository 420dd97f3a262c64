//! The quasi-steady four-wheel car at its limit (Milliken RCVD ch. 18; Gillespie ch. 6): wheel
//! loads with longitudinal and lateral load transfer and downforce, each wheel's force envelope
//! from the setup's tyre model with combined slip, the trim at (v, aₓ, a_y), the g-g-V diagram
//! and the skidpad. The lap-time analysis builds on [`Car`].

pub mod envelope;
pub mod ggv;
pub mod inputs;
pub mod keys;
pub mod limits;
pub mod loads;
pub mod powertrain;
pub mod resistance;
pub mod roll;
pub mod search;
pub mod skidpad;
pub mod tables;
pub mod trim;

pub use inputs::CarInputs;
pub use limits::Limits;
pub use trim::{Car, Limiter, Trim};
