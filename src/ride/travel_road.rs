//! The road the travel check of a random road runs on (§2.5): an ISO 8608 road synthesised
//! ([`SynthRoad::iso8608`]) and put under both wheels ([`TimeRoad::synthesised`]). It reads the
//! road's G_d(n₀), the band, the speed and the wheelbase only, so the solver keeps it as a stage
//! of its own ([`crate::solve::Solver`]): an edit of the springs, dampers or masses does not
//! synthesise it again (its FFT of 2^14 samples and the rear wheel's road were a quarter of the
//! ride analysis).

use super::inputs::RideInputs;
use super::model::HalfCar;
use super::road::{RoadInput, SynthRoad};
use super::time::TimeRoad;
use super::{ROAD_SEED, TRAVEL_ROAD_M};

/// What the travel check's synthesised road reads.
#[derive(Debug, Clone, PartialEq)]
pub struct TravelRoadInputs {
    gd_n0_m3: f64,
    band_cycles_per_m: [f64; 2],
    speed_mps: f64,
    /// The half car's a + b, as the time domain reads it.
    wheelbase_m: f64,
}

impl TravelRoadInputs {
    /// `None` when the road is a profile or a bump (the travel check runs on that road) or the
    /// half car cannot be built (the ride analysis says why).
    pub fn of(inputs: &RideInputs) -> Option<TravelRoadInputs> {
        let RoadInput::Iso8608 { gd_n0_m3, .. } = inputs.road else {
            return None;
        };
        Some(TravelRoadInputs {
            gd_n0_m3,
            band_cycles_per_m: inputs.band_cycles_per_m,
            speed_mps: inputs.speed_mps,
            wheelbase_m: HalfCar::of(inputs).ok()?.wheelbase_m(),
        })
    }
}

/// The synthesised road under both wheels, with what it was made for.
#[derive(Debug, Clone, PartialEq)]
pub struct TravelRoad {
    pub inputs: TravelRoadInputs,
    pub road: TimeRoad,
    pub length_m: f64,
}

impl TravelRoad {
    /// [`TRAVEL_ROAD_M`] of road at a spacing of a tenth of the band's shortest wavelength, at
    /// most 10 mm, phases from [`ROAD_SEED`].
    pub fn of(inputs: &TravelRoadInputs) -> TravelRoad {
        let band = inputs.band_cycles_per_m;
        let dx = (0.1 / band[1]).min(0.01);
        let road = SynthRoad::iso8608(inputs.gd_n0_m3, band, TRAVEL_ROAD_M, dx, ROAD_SEED);
        TravelRoad {
            inputs: inputs.clone(),
            road: TimeRoad::synthesised(inputs.wheelbase_m, &road, inputs.speed_mps),
            length_m: road.length_m,
        }
    }
}
