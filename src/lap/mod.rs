//! The quasi-steady lap on the g-g-V envelope of the car (`crate::car`): the car follows the
//! track's centre line (no racing line), at each point as fast as its limits allow.
//!
//! The method (as OpenLAP and the point-mass lap simulators, with the four-wheel car's
//! envelope in place of a friction circle; Milliken RCVD ch. 18 for the g-g-V):
//! 1. apex speeds: at each point the fastest steady speed on its curvature,
//!    v²·|κ| = a_y,max(v) at aₓ = 0 (the drive force holding drag and rolling resistance),
//!    capped at the top speed;
//! 2. a forward pass from the start: v² grows by 2·aₓ·Δs with aₓ the driving limit at the
//!    local speed and lateral acceleration v²·κ (what the tyres leave at that a_y, and the
//!    powertrain's (F_drive − D − R)/m), by Heun's method over each step, held to the apex
//!    speeds;
//! 3. a backward pass from the end, alike with the braking limit;
//! 4. the speed is the lower of the two passes. An open track (autocross, acceleration)
//!    starts from standstill and finishes flying; a closed one (endurance, skidpad) is a
//!    flying lap, both passes starting at the slowest apex (where the speed is the apex speed
//!    whatever came before), and its first lap from standstill is the flying lap held to a
//!    forward pass from rest.
//!
//! Each step between two points runs at constant acceleration (v² linear in s), so its time
//! is 2·Δs/(v₀ + v₁), its acceleration (v₁² − v₀²)/(2·Δs) and the force at the wheels
//! m·aₓ + D + R at its mean speed.

pub mod analysis;
pub mod envelope;
pub mod keys;
pub mod passes;
pub mod search;
pub mod tables;

pub use analysis::{Endurance, LapInputs, LapSettings, Laps};
pub use envelope::{DirectSearch, Envelope, GgvTable};

/// What holds the car back at a point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LapLimit {
    /// At the apex speed of the point's curvature.
    LateralGrip,
    /// Accelerating as hard as the tyres let it.
    DriveGrip,
    /// Accelerating as hard as the powertrain lets it.
    Power,
    /// At the top speed.
    TopSpeed,
    /// Braking for what comes.
    Braking,
}

impl LapLimit {
    pub const ALL: [LapLimit; 5] = [
        LapLimit::LateralGrip,
        LapLimit::DriveGrip,
        LapLimit::Power,
        LapLimit::TopSpeed,
        LapLimit::Braking,
    ];

    pub fn name(self) -> &'static str {
        match self {
            LapLimit::LateralGrip => "lateral grip",
            LapLimit::DriveGrip => "drive grip",
            LapLimit::Power => "power",
            LapLimit::TopSpeed => "top speed",
            LapLimit::Braking => "braking",
        }
    }
}

/// One point of a lap. `ax_mps2`, `wheel_force_n`, `wheel_power_w` and `dt_s` describe the
/// step from this point to the next (the last point of an open track repeats the last step's
/// and has `dt_s` 0), so Σ `wheel_power_w`·`dt_s` = Σ `wheel_force_n`·Δs, the work at the
/// wheels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LapPoint {
    pub s_m: f64,
    pub x_m: f64,
    pub y_m: f64,
    pub curvature_per_m: f64,
    pub v_mps: f64,
    pub ax_mps2: f64,
    /// v²·κ, m/s², left positive.
    pub ay_mps2: f64,
    /// The gear the powertrain gives the most drive force in at this speed (1 the first) and
    /// its engine speed; `None` beyond the last gear's rev limit.
    pub gear: Option<usize>,
    pub rpm: Option<f64>,
    /// m·aₓ + drag + rolling resistance: positive driving, negative braking, N.
    pub wheel_force_n: f64,
    /// The wheel force times the step's mean speed, W.
    pub wheel_power_w: f64,
    pub dt_s: f64,
    /// Time from the start of the lap to this point, s.
    pub t_s: f64,
    pub limit: LapLimit,
}

/// A stretch of the lap between two distances.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sector {
    /// From 1.
    pub number: usize,
    pub start_m: f64,
    pub end_m: f64,
    pub time_s: f64,
}

/// A corner: a run of points curving the same way tighter than [`CORNER_RADIUS_M`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corner {
    /// From 1, in driving order.
    pub number: usize,
    /// Left turns positive: +1 or −1.
    pub direction: f64,
    pub start_m: f64,
    pub end_m: f64,
    /// Where the car is slowest in it.
    pub apex_m: f64,
    pub min_speed_mps: f64,
    /// The tightest radius in it, m.
    pub min_radius_m: f64,
    pub time_s: f64,
}

/// A point curves enough to be part of a corner when its radius is at most this, m (the FS
/// courses' constant turns are at most 45 m across, their sweepers some 50 m).
pub const CORNER_RADIUS_M: f64 = 50.0;

/// One solved lap of a track.
#[derive(Debug, Clone, PartialEq)]
pub struct Lap {
    /// The track's name and where it came from.
    pub track: String,
    pub source: String,
    pub closed: bool,
    pub length_m: f64,
    pub step_m: f64,
    /// An open track: from standstill to the finish. A closed one: a flying lap.
    pub time_s: f64,
    /// The timed lap's points (a closed track's flying lap).
    pub points: Vec<LapPoint>,
    pub sectors: Vec<Sector>,
    pub corners: Vec<Corner>,
    /// A closed track's first lap, from standstill at the line to the line again (flying
    /// into the next lap); `None` for an open track.
    pub first_lap: Option<FirstLap>,
}

/// A closed track's lap from standstill.
#[derive(Debug, Clone, PartialEq)]
pub struct FirstLap {
    pub time_s: f64,
    pub points: Vec<LapPoint>,
}

impl Lap {
    /// The lap's slowest and fastest speed, m/s.
    pub fn speed_range(&self) -> (f64, f64) {
        self.points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.v_mps), hi.max(p.v_mps))
            })
    }

    /// The share of the lap's time each limit holds the car, in [`LapLimit::ALL`] order.
    pub fn time_shares(&self) -> [f64; 5] {
        let mut shares = [0.0; 5];
        for p in &self.points {
            let i = LapLimit::ALL
                .iter()
                .position(|l| *l == p.limit)
                .unwrap_or(0);
            shares[i] += p.dt_s;
        }
        shares.map(|t| t / self.time_s)
    }
}
