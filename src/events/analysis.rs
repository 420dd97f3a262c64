//! The events analysis: each event's time from the analyses that solve it, scored, and the
//! endurance's energy from its laps.
//!
//! Acceleration: the acceleration run's 75 m event time (timed from the line, the car staged
//! 0.30 m behind it, D.9.2.3). Skidpad: the mean of the left and right steady laps of the
//! limits analysis (D.10.4.1). Autocross: the lap of the autocross track from standstill.
//! Endurance: the lap analysis's runs on the endurance track (each run's first lap from
//! standstill, the rest flying; the driver change not timed, D.12.8.3), its energy the same
//! laps' (each run's first lap's trace and the flying lap's for the others). Efficiency: from
//! the endurance time and CO₂, when the setup gives the competition's CO₂min.

use super::energy::{Energy, Source, Step, of_trace};
use super::points::{
    ACCELERATION, AUTOCROSS, ENDURANCE, EfficiencyScore, SKIDPAD, Score, efficiency,
};
use super::reason;
use super::settings::EventsSettings;
use crate::lap::analysis::Endurance;
use crate::lap::{LapPoint, Laps};
use crate::table::Table;

/// The four timed events' times, and the endurance's laps and energy, or why there are none.
#[derive(Debug, Clone, PartialEq)]
pub struct EventTimes {
    pub acceleration_s: Result<f64, String>,
    pub skidpad_s: Result<f64, String>,
    pub autocross_s: Result<f64, String>,
    pub endurance: Result<EnduranceRun, String>,
}

/// The endurance as the points and the energy see it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnduranceRun {
    pub time_s: f64,
    pub laps: u32,
    pub runs: u32,
    pub distance_m: f64,
    pub flying_lap_s: f64,
    pub first_lap_s: f64,
    /// One flying lap's, one lap from standstill's, and the whole endurance's.
    pub flying_lap: Energy,
    pub first_lap: Energy,
    pub total: Energy,
}

impl EnduranceRun {
    /// The endurance's time and energy: its runs' first laps from standstill, the others
    /// flying.
    pub fn of(endurance: &Endurance, source: &Source) -> Result<EnduranceRun, String> {
        let lap = &endurance.lap;
        let first = lap
            .first_lap
            .as_ref()
            .ok_or_else(|| format!("{}: the endurance needs a closed track", lap.track))?;
        let flying_lap = of_trace(&steps(&lap.points), source);
        let first_lap = of_trace(&steps(&first.points), source);
        let runs = endurance.runs;
        let total = first_lap
            .times(f64::from(runs))
            .plus(&flying_lap.times(f64::from(endurance.laps - runs)));
        Ok(EnduranceRun {
            time_s: endurance.time_s,
            laps: endurance.laps,
            runs,
            distance_m: endurance.distance_m,
            flying_lap_s: lap.time_s,
            first_lap_s: first.time_s,
            flying_lap,
            first_lap,
            total,
        })
    }
}

/// A lap's steps for the energy: each point's step runs at its constant force from its speed
/// to the next, so the power goes linearly from F·v₀ to F·v₁ = 2·P̄ − F·v₀, P̄ the step's
/// power at its mean speed.
fn steps(points: &[LapPoint]) -> Vec<Step> {
    points
        .iter()
        .map(|p| {
            let power_start_w = p.wheel_force_n * p.v_mps;
            Step {
                duration_s: p.dt_s,
                power_start_w,
                power_end_w: 2.0 * p.wheel_power_w - power_start_w,
            }
        })
        .collect()
}

impl EventTimes {
    /// The times the solved analyses give.
    pub fn of(
        acceleration_s: Option<f64>,
        skidpad: &Result<crate::car::skidpad::Skidpad, String>,
        laps: &Laps,
        source: &Source,
    ) -> EventTimes {
        EventTimes {
            acceleration_s: acceleration_s.ok_or_else(|| reason::NO_75M.to_string()),
            skidpad_s: skidpad
                .as_ref()
                .map(|s| s.time_s())
                .map_err(|e| format!("no skidpad: {e}")),
            autocross_s: laps
                .autocross
                .as_ref()
                .map(|l| l.time_s)
                .map_err(Clone::clone),
            endurance: laps
                .endurance
                .as_ref()
                .map_err(Clone::clone)
                .and_then(|e| EnduranceRun::of(e, source)),
        }
    }
}

/// Every event scored; a missing time leaves its event unscored with the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct Scores {
    pub acceleration: Result<Score, String>,
    pub skidpad: Result<Score, String>,
    pub autocross: Result<Score, String>,
    pub endurance: Result<Score, String>,
    pub efficiency: Result<EfficiencyScore, String>,
    /// The CO₂ the endurance used, kg, and the D.13.4.5 limit over its distance.
    pub co2_kg: Result<f64, String>,
    pub co2_limit_kg: Result<f64, String>,
}

/// A time scores when it is a positive finite number.
fn scored(
    time: &Result<f64, String>,
    t_min_s: f64,
    formula: super::points::Formula,
) -> Result<Score, String> {
    match time {
        Ok(t) if t.is_finite() && *t > 0.0 => Ok(formula.score(*t, t_min_s)),
        Ok(t) => Err(format!("the time {t} s cannot be scored")),
        Err(e) => Err(e.clone()),
    }
}

impl Scores {
    pub fn of(times: &EventTimes, settings: &EventsSettings) -> Scores {
        let endurance_s = times
            .endurance
            .as_ref()
            .map(|e| e.time_s)
            .map_err(Clone::clone);
        let co2_kg = times
            .endurance
            .as_ref()
            .map(|e| settings.co2_kg(&e.total))
            .map_err(Clone::clone);
        let co2_limit_kg = times
            .endurance
            .as_ref()
            .map(|e| settings.efficiency_limit().co2_limit_kg_per_100km * e.distance_m / 100e3)
            .map_err(Clone::clone);
        let efficiency = match (&endurance_s, &co2_kg, settings.efficiency_co2_min_kg) {
            (_, _, None) => Err(reason::NO_CO2_REFERENCE.to_string()),
            (Err(e), _, _) | (_, Err(e), _) => Err(e.clone()),
            (Ok(_), Ok(co2), _) if !(co2.is_finite() && *co2 > 0.0) => {
                Err(format!("the endurance used {co2} kg of CO2"))
            }
            (Ok(t), Ok(co2), Some(co2_min)) => {
                let distance_km = times.endurance.as_ref().map_or(0.0, |e| e.distance_m / 1e3);
                Ok(efficiency(
                    settings.efficiency_limit(),
                    distance_km,
                    *t,
                    settings.endurance_t_min_s,
                    *co2,
                    co2_min,
                    settings.efficiency_factor_max,
                ))
            }
        };
        Scores {
            acceleration: scored(
                &times.acceleration_s,
                settings.acceleration_t_min_s,
                ACCELERATION,
            ),
            skidpad: scored(&times.skidpad_s, settings.skidpad_t_min_s, SKIDPAD),
            autocross: scored(&times.autocross_s, settings.autocross_t_min_s, AUTOCROSS),
            endurance: scored(&endurance_s, settings.endurance_t_min_s, ENDURANCE),
            efficiency,
            co2_kg,
            co2_limit_kg,
        }
    }

    /// The points of every scored event; an unscored one counts nothing.
    pub fn points_total(&self) -> f64 {
        [
            &self.acceleration,
            &self.skidpad,
            &self.autocross,
            &self.endurance,
        ]
        .into_iter()
        .filter_map(|s| s.as_ref().ok().map(|s| s.points))
        .chain(self.efficiency.as_ref().ok().map(|e| e.points))
        .sum()
    }
}

/// The events analysis of a setup.
#[derive(Debug, Clone, PartialEq)]
pub struct Events {
    pub settings: EventsSettings,
    pub times: EventTimes,
    pub scores: Scores,
    /// `events`, `events_total`, `events_energy`.
    pub tables: Vec<Table>,
}

impl Events {
    pub fn of(times: EventTimes, settings: &EventsSettings) -> Events {
        let scores = Scores::of(&times, settings);
        let mut events = Events {
            settings: settings.clone(),
            times,
            scores,
            tables: Vec::new(),
        };
        events.tables = events.build_tables();
        events
    }
}
