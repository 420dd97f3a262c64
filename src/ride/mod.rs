//! Ride optimisation (portfolio §2): a pitch-plane half car on a road, the RMS of the
//! contact-patch force variations, heave and pitch accelerations and suspension travels, the
//! per-metric damper optima (§2.3, Table 3), the cost ("cosh") function ranking of their
//! combinations with the refinement of cases 17-20 (§2.4, Tables 8-10), the travel check
//! (§2.5) and the theoretical ζ = 0.4 dampers beside the optimum (§2.6).
//!
//! Sources: portfolio §2.1-2.6 as corrected by `reference/NOTES.md` ("Half-car ride
//! conventions", the cost function); ISO 8608:2016 for the road classes. Random roads are solved
//! exactly in the frequency domain ([`frequency`]); profiles and bumps, and the travel check, in
//! the time domain ([`time`]). On profiles and bumps the wheels follow the road at one point or,
//! with `ride.tyre_contact = "enveloped"`, each axle's road as its tyre envelops it
//! ([`contact`]); a random road is never enveloped.
//!
//! Files: [`inputs`] (what is read from the setup), [`model`] (M, C, K, state space), [`modes`],
//! [`road`], [`contact`], [`frequency`], [`time`], [`optimise`], [`ranking`], [`travel`],
//! [`travel_road`], [`search`] (everything the setup's own dampers do not change), [`tables`].

pub mod contact;
pub mod frequency;
pub mod inputs;
pub mod keys;
pub mod model;
pub mod modes;
pub mod optimise;
pub mod ranking;
pub mod road;
pub mod search;
pub mod tables;
pub mod time;
pub mod travel;
pub mod travel_road;

use serde_json::{Value as Json, json};

pub use inputs::{AxleInputs, RideInputs};
pub use modes::Mode;
pub use optimise::{Optimum, SearchBox};
pub use ranking::{Case, Ranking};
pub use road::RoadInput;
pub use travel::TravelCheck;

use crate::table::{Cell, NOT_IN_TABLE, Rows, Table, json as table_json};
use frequency::{FrequencyDomain, GridSpec};
use model::{HalfCar, OUTPUTS};
use search::DamperSearch;
use time::TimeRoad;

/// Machine keys of the six outputs (order of [`model::OUTPUTS`]).
pub const OUTPUT_KEYS: [&str; OUTPUTS] = [
    "rear_patch_n",
    "front_patch_n",
    "heave_mps2",
    "pitch_radps2",
    "front_travel_m",
    "rear_travel_m",
];
/// Names of the six outputs.
pub const OUTPUT_NAMES: [&str; OUTPUTS] = [
    "rear patch force",
    "front patch force",
    "heave acceleration",
    "pitch acceleration",
    "front travel",
    "rear travel",
];
/// Units of the six outputs.
pub const OUTPUT_UNITS: [&str; OUTPUTS] = ["N", "N", "m/s²", "rad/s²", "m", "m"];

/// Seed of the synthesised ISO road's phases.
pub const ROAD_SEED: u64 = 8608;
/// Length of the synthesised road of the travel check, m (rounded up to 2^k samples).
pub const TRAVEL_ROAD_M: f64 = 160.0;
/// Points of each damper sweep and of the transfer-function chart.
pub const SWEEP_POINTS: usize = 41;
pub const TRANSFER_POINTS: usize = 121;
/// The transfer functions' frequency range, Hz (log grid).
pub const TRANSFER_HZ: [f64; 2] = [0.1, 100.0];

/// How the RMS values are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// ∫ |H|²·G_d dn on a random road.
    FrequencyDomain,
    /// A run over a profile or bump.
    TimeDomain,
}

impl Method {
    pub fn describe(self) -> &'static str {
        match self {
            Method::FrequencyDomain => "frequency domain, exact integral of |H|²·G_d",
            Method::TimeDomain => "time domain, exact stepping of the linear model",
        }
    }
}

/// RMS values of the six outputs at one damper pair.
#[derive(Debug, Clone, PartialEq)]
pub struct Metrics {
    pub dampers: [f64; 2],
    pub rms: [f64; OUTPUTS],
    /// The cost J of these dampers against the ranking's minima and weights.
    pub cost: f64,
    /// The weighted RMS ([`weighted_rms`]): comparable between setups, unlike J.
    pub weighted_rms: f64,
}

/// The minimum of the cost J itself over (C_f, C_r) in the search box, searched from the best
/// ranked case: the ranking compares a few combinations of the per-metric optima, and J's own
/// minimum lies between them.
#[derive(Debug, Clone, PartialEq)]
pub struct JOptimum {
    pub metrics: Metrics,
    /// The optimum lies on the search box's edge (a wider box might find a lower J).
    pub on_edge: bool,
}

/// How J is normalised, for the screen, the tables and `report`: it cannot be compared
/// between setups.
pub const COST_BASIS: &str = "J = Σ weight·RMS/RMS min, each RMS min this setup's own lowest over \
     the ranked cases: J compares dampers on this car, not one car with another (use the \
     weighted RMS for that)";
/// The fixed scales of the weighted RMS, in the cost's metric order: patch forces in kN,
/// accelerations in m/s² and rad/s².
pub const WEIGHTED_RMS_SCALES: [f64; 4] = [1000.0, 1000.0, 1.0, 1.0];
pub const WEIGHTED_RMS_BASIS: &str = "Σ weight·RMS/scale with fixed scales (patch forces in kN, \
     heave in m/s², pitch in rad/s²): comparable between setups";

/// The weighted sum of the absolute RMS values of the cost's four metrics
/// ([`WEIGHTED_RMS_SCALES`]): unlike J it does not depend on the setup's own minima.
pub fn weighted_rms(rms: &[f64; OUTPUTS], weights: [f64; 4]) -> f64 {
    (0..4)
        .map(|i| weights[i] * rms[i] / WEIGHTED_RMS_SCALES[i])
        .sum()
}

/// The theoretical ζ = 0.4 dampers (portfolio §2.3) beside the winner (§2.6).
#[derive(Debug, Clone, PartialEq)]
pub struct Theory {
    pub zeta: f64,
    pub metrics: Metrics,
    /// Winner − theory, [C_f, C_r], N·s/m.
    pub difference_ns_per_m: [f64; 2],
}

/// RMS of every output along one damper with the other held (a chart through the winner).
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// 0: C_f varies at the winner's C_r; 1: C_r varies at the winner's C_f.
    pub axle: usize,
    pub held_ns_per_m: f64,
    pub dampers_ns_per_m: Vec<f64>,
    pub rms: Vec<[f64; OUTPUTS]>,
    /// The cost J at each point, with the ranking's minima and the setup's weights.
    pub cost: Vec<f64>,
}

/// |H(f)| of the six outputs at the winner's dampers, road height under the front wheel as input.
#[derive(Debug, Clone, PartialEq)]
pub struct Transfer {
    pub f_hz: Vec<f64>,
    pub magnitude: Vec<[f64; OUTPUTS]>,
}

/// Everything the ride analysis found: the damper search, read through this (`Deref`: the
/// optima, ranking, best case, J optimum, theory, travel check, sweeps, transfer functions,
/// the best case's modes), and what the setup's own dampers give.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Modes at the setup's dampers (the best case's: `best_modes`).
    pub modes: Vec<Mode>,
    /// The setup's dampers.
    pub baseline: Metrics,
    pub search: DamperSearch,
}

impl std::ops::Deref for Solution {
    type Target = DamperSearch;

    fn deref(&self) -> &DamperSearch {
        &self.search
    }
}

impl Solution {
    pub fn method(&self) -> Method {
        self.evaluator.method()
    }

    /// What the tyres' enveloping found on each axle's road [front, rear] (its cams and the
    /// steps over their ELLIPS_MAX_STEP); `None` when the wheels follow the road at a point.
    pub fn enveloped(&self) -> Option<&[contact::AxleSteps; 2]> {
        self.evaluator.enveloped()
    }

    /// The steps over ELLIPS_MAX_STEP the figures rest on, one line per axle
    /// ([`contact::notes`]); none for point contact.
    pub fn road_notes(&self) -> Vec<String> {
        self.enveloped().map_or_else(Vec::new, contact::notes)
    }
}

/// The ride analysis of a setup.
#[derive(Debug, Clone, PartialEq)]
pub struct Ride {
    /// The road, and how the tyres meet it ([`RoadInput::describe_met`]).
    pub road: String,
    /// The analysis, or why it could not run (an unreadable profile, an impossible model).
    pub solution: Result<Solution, String>,
    /// `ride_metrics`, `ride_optima`, `ride_ranking`, `ride_cases`, `ride_travel`, `ride_modes`,
    /// `ride_winner`, `ride_dampers`.
    pub tables: Vec<Table>,
}

/// Evaluates all six RMS values at any dampers on the setup's road.
#[derive(Debug, Clone, PartialEq)]
pub enum Evaluator {
    Frequency(FrequencyDomain),
    Time(TimeRoad),
}

impl Evaluator {
    /// The evaluator of the setup's road: for profiles and bumps the road under both wheels at
    /// every time step, enveloped by the tyres here, once, when the setup asks for it.
    pub fn of(inputs: &RideInputs, car: &HalfCar) -> Result<Evaluator, String> {
        let v = inputs.speed_mps;
        if !(v.is_finite() && v > 0.0) {
            return Err(format!("the ride speed {v} m/s must be positive"));
        }
        Ok(match &inputs.road {
            RoadInput::Iso8608 { gd_n0_m3, .. } => Evaluator::Frequency(FrequencyDomain::new(
                car,
                *gd_n0_m3,
                v,
                inputs.band_cycles_per_m,
                GridSpec::DEFAULT,
            )),
            RoadInput::Profile { profile, .. } => {
                let profile = profile.as_ref().map_err(Clone::clone)?;
                Evaluator::Time(match inputs.contact.cams()? {
                    None => TimeRoad::profile(car, profile, v)?,
                    Some(cams) => TimeRoad::enveloped_profile(car, profile, &cams, v)?,
                })
            }
            RoadInput::Bump { height_m, length_m } => {
                let (h, l) = (*height_m, *length_m);
                Evaluator::Time(match inputs.contact.cams()? {
                    None => TimeRoad::bump(car, h, l, v)?,
                    Some(cams) => TimeRoad::enveloped_bump(car, h, l, &cams, v)?,
                })
            }
        })
    }

    pub fn rms(&self, car: &HalfCar, dampers: [f64; 2]) -> [f64; OUTPUTS] {
        match self {
            Evaluator::Frequency(f) => f.rms(dampers),
            Evaluator::Time(t) => t.run(car, dampers).rms,
        }
    }

    /// What the tyres' enveloping found on each axle's road, for a time-domain road.
    pub fn enveloped(&self) -> Option<&[contact::AxleSteps; 2]> {
        match self {
            Evaluator::Time(t) => t.enveloped.as_ref(),
            Evaluator::Frequency(_) => None,
        }
    }

    pub fn method(&self) -> Method {
        match self {
            Evaluator::Frequency(_) => Method::FrequencyDomain,
            Evaluator::Time(_) => Method::TimeDomain,
        }
    }
}

impl Ride {
    pub fn of(inputs: &RideInputs) -> Ride {
        Ride::with_search(inputs, &DamperSearch::of(inputs, None))
    }

    /// [`Ride::of`] with the damper search worked out before (a solver's stage): it must be
    /// `DamperSearch::of` these inputs (whatever their dampers).
    pub fn with_search(inputs: &RideInputs, search: &Result<DamperSearch, String>) -> Ride {
        let solution = search
            .as_ref()
            .map_err(Clone::clone)
            .and_then(|s| solve(inputs, s));
        let road = road_line(inputs);
        let tables = tables::tables(&solution, inputs);
        Ride {
            road,
            solution,
            tables,
        }
    }

    /// The `ride` object of `report --json`: the modes and the ranking read from their
    /// tables, the rest from the solution.
    pub fn json(&self) -> Json {
        let table = |id| Rows::of(&self.tables, id, NOT_IN_TABLE);
        let s = match &self.solution {
            Ok(s) => s,
            Err(e) => return json!({ "road": self.road, "error": e }),
        };
        let outputs = |rms: &[f64; OUTPUTS]| -> Json {
            OUTPUT_KEYS
                .iter()
                .zip(rms)
                .map(|(k, v)| (k.to_string(), json!(v)))
                .collect::<serde_json::Map<_, _>>()
                .into()
        };
        let metrics = |m: &Metrics| {
            json!({
                "cf_ns_per_m": m.dampers[0], "cr_ns_per_m": m.dampers[1],
                "rms": outputs(&m.rms), "cost": m.cost,
            })
        };
        // The ranking in the cases' own order; the table lists them lowest cost first.
        let cases = table(keys::CASES_TABLE);
        let case = |c: &Case| {
            let number = Cell::Count(c.number as u64);
            cases
                .all()
                .iter()
                .find(|row| cases.cell(row, keys::CASE) == number)
                .map_or(Json::Null, |row| {
                    let keys = [
                        keys::CASE,
                        keys::CF_NS_PER_M,
                        keys::CR_NS_PER_M,
                        keys::COST,
                        keys::RANK,
                        keys::MARK,
                    ];
                    Json::Object(table_json::object(cases, row, &keys))
                })
        };
        let axle_travel = |a: &travel::AxleTravel| {
            json!({
                "rms_m": a.rms_m, "three_sigma_m": a.three_sigma_m, "largest_m": a.largest_m,
                "clearance_m": a.clearance_m, "pass": a.pass,
            })
        };
        let best = &s.best;
        json!({
            "road": self.road,
            "road_notes": s.road_notes(),
            "method": s.method().describe(),
            "modes": table_json::objects_of(
                table(keys::MODES_TABLE),
                &[keys::MODE, keys::F_HZ, keys::ZETA, keys::UNDAMPED_F_HZ, keys::NOMINAL_ZETA],
            ),
            "baseline": metrics(&s.baseline),
            "optima": s.optima.iter().map(|o| json!({
                "metric": OUTPUT_KEYS[o.metric], "cf_ns_per_m": o.dampers[0],
                "cr_ns_per_m": o.dampers[1], "rms": o.rms, "iterations": o.iterations,
                "evaluations": o.evaluations, "on_edge": o.on_edge(),
            })).collect::<Vec<_>>(),
            "ranking": s.ranking.cases.iter().map(case).collect::<Vec<_>>(),
            "best": {
                "case": best.number, "cf_ns_per_m": best.dampers[0], "cr_ns_per_m": best.dampers[1],
                "cost": best.cost, "rms": outputs(&best.rms),
                "rms_min": OUTPUT_KEYS[..4].iter().zip(s.ranking.minima)
                    .map(|(k, v)| (k.to_string(), json!(v))).collect::<serde_json::Map<_, _>>(),
            },
            "j_optimum": {
                "cf_ns_per_m": s.j_optimum.metrics.dampers[0],
                "cr_ns_per_m": s.j_optimum.metrics.dampers[1],
                "cost": s.j_optimum.metrics.cost,
                "on_edge": s.j_optimum.on_edge,
                "rms": outputs(&s.j_optimum.metrics.rms),
            },
            "cost_basis": COST_BASIS,
            "weighted_rms": s.baseline.weighted_rms,
            "weighted_rms_best": weighted_rms(&s.best.rms, s.ranking.weights),
            "weighted_rms_j_optimum": s.j_optimum.metrics.weighted_rms,
            "weighted_rms_basis": WEIGHTED_RMS_BASIS,
            "theory": {
                "zeta": s.theory.zeta,
                "cf_ns_per_m": s.theory.metrics.dampers[0], "cr_ns_per_m": s.theory.metrics.dampers[1],
                "cost": s.theory.metrics.cost,
                "difference_cf_ns_per_m": s.theory.difference_ns_per_m[0],
                "difference_cr_ns_per_m": s.theory.difference_ns_per_m[1],
            },
            "travel_check": {
                "case": s.travel.case, "run": s.travel.run, "pass": s.travel.pass(),
                "front": axle_travel(&s.travel.front), "rear": axle_travel(&s.travel.rear),
            },
        })
    }
}

/// The road and how the tyres meet it, in one line.
fn road_line(inputs: &RideInputs) -> String {
    inputs
        .road
        .describe_met(inputs.contact.phrase(&inputs.road))
}

/// The ride analysis: the damper search `search` made for `inputs` (whatever their dampers),
/// with what the setup's own dampers give.
fn solve(inputs: &RideInputs, search: &DamperSearch) -> Result<Solution, String> {
    let baseline = search.metrics_at(inputs.dampers());
    let modes = modes::modes(&search.car, inputs.dampers(), inputs.critical())?;
    Ok(Solution {
        modes,
        baseline,
        search: search.clone(),
    })
}
