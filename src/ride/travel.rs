//! Suspension travel check for the winning dampers (portfolio §2.5): RMS, 3σ and the largest
//! travel of the time-domain run against the clearance. The portfolio's criterion is the largest
//! travel ("cannot exceed 20mm"); trackside compares the largest |travel| (bump or rebound) with
//! the clearance, and shows 3σ beside it.

use super::model::{FRONT_TRAVEL, REAR_TRAVEL};
use super::time::TimeRun;

/// One axle's travel figures, m.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleTravel {
    pub rms_m: f64,
    pub three_sigma_m: f64,
    pub largest_m: f64,
    pub clearance_m: f64,
    /// largest ≤ clearance.
    pub pass: bool,
}

/// The travel check of one case.
#[derive(Debug, Clone, PartialEq)]
pub struct TravelCheck {
    /// The case number checked.
    pub case: usize,
    pub dampers: [f64; 2],
    /// Which run the figures come from.
    pub run: String,
    pub front: AxleTravel,
    pub rear: AxleTravel,
}

impl TravelCheck {
    pub fn of(
        run: &TimeRun,
        clearance_m: [f64; 2],
        case: usize,
        dampers: [f64; 2],
        described: String,
    ) -> TravelCheck {
        let axle = |out: usize, clearance_m: f64| AxleTravel {
            rms_m: run.rms[out],
            three_sigma_m: 3.0 * run.rms[out],
            largest_m: run.largest[out],
            clearance_m,
            pass: run.largest[out] <= clearance_m,
        };
        TravelCheck {
            case,
            dampers,
            run: described,
            front: axle(FRONT_TRAVEL, clearance_m[0]),
            rear: axle(REAR_TRAVEL, clearance_m[1]),
        }
    }

    pub fn pass(&self) -> bool {
        self.front.pass && self.rear.pass
    }
}
