//! Handling: the linear bicycle model's derivative analysis (portfolio §3, with the conventions
//! and corrections of `../shared/reference/NOTES.md`, "Bicycle-model conventions"), checked
//! against simulation, and the same car on the setup's nonlinear tyre curves.
//!
//! * [`derivatives`]: the stability derivatives Y_β, Y_r, Y_δ, N_β, N_r, N_δ (portfolio §3.3.1;
//!   Milliken & Milliken, *Race Car Vehicle Dynamics* (RCVD) ch. 5, with positive stiffnesses).
//! * [`stability`]: stability factor K, understeer gradient, characteristic or critical speed,
//!   neutral steer point and static margin (portfolio §3.4-3.5; RCVD ch. 5).
//! * [`responses`]: steady-state curvature, yaw-rate, lateral-acceleration and sideslip gains
//!   against speed (portfolio §3.4, Plots 6-7; Pacejka, *Tire and Vehicle Dynamics*, ch. 1).
//! * [`step_steer`]: the yaw-rate response to a step steer in closed form (under-, critically
//!   and over-damped, unstable) and by RK4 integration (portfolio §3.3.1-3.3.3).
//! * [`trio`]: the setup's car, the neutral car (N_β = 0) and the car with the CG moved the same
//!   distance past neutral (portfolio §3.2's three cases).
//! * [`tangent`]: tangent speed from the formula and from a simulated speed ramp on a constant
//!   radius (portfolio §3.5, Table 1).
//! * [`roll_study`]: the lateral limit and the understeer gradient at 1 g against the front
//!   share of roll stiffness, with the verdict for the car.
//! * [`nonlinear`]: the bicycle on the lateral curves of the quasi-steady car ([`loaded`]: each
//!   axle's effective characteristic, with the lateral load transfer and downforce at the
//!   analysis speed): trim against lateral acceleration (a handling diagram, Pacejka ch. 1.3),
//!   local derivatives, the limit, where stability is lost, and the step steer beside the
//!   linear one (portfolio §3.3.4, Plot 5).
//!
//! Assumptions of the linear analysis, as in portfolio §3.1: constant forward speed (except the
//! tangent-speed ramp), no load transfer, roll, pitch, suspension or aerodynamic effects; small
//! angles in the kinematics. The nonlinear analysis keeps the kinematics and adds the wheel
//! loads of the quasi-steady car (`crate::car::loads`). Moving the CG in the trio keeps mass,
//! yaw inertia and the axle tyres (their cornering stiffness and their curves, the setup car's
//! at its loads), as the portfolio's cases do.

mod analysis;
pub mod axle;
pub mod derivatives;
mod inputs;
pub mod keys;
pub mod loaded;
pub mod nonlinear;
pub mod responses;
pub mod roll_study;
mod roll_study_tables;
pub mod stability;
pub mod step_steer;
pub mod tables;
pub mod tangent;
pub mod trio;

pub use analysis::{Case, Handling, SpeedCurves, StepCase};
pub use derivatives::{Bicycle, Derivatives};
pub use inputs::HandlingInputs;
pub use roll_study::RollStudy;
pub use trio::CaseKind;
