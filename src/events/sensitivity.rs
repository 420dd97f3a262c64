//! What each setup change is worth in event time and points: for one step of each key (the
//! field table's step, up; down at the top of its range), the change of every event's time
//! and points. Each key is moved in the setup itself, through the field table as `--set`
//! moves it, and everything an event time comes from is solved again from that setup (the
//! axle tyres, the acceleration run, the quasi-steady car with its skidpad and g-g-V, the
//! autocross and endurance laps; the car's wheel envelopes are the setup's own where the key
//! leaves them as they are), the keys in parallel, then scored against the setup's own
//! solved events. Nothing is linearised, and a key's couplings come with it (a mass at a
//! given ride frequency stiffens the springs; a CG height moves the drag's line of action
//! when the setup gives none).
//!
//! Two stages: the re-solves ([`SensitivityRuns`], keyed on the setup less what no event
//! reads) and the table ([`EventsSensitivity`], the runs scored against the setup's events),
//! so that a change of a reference time re-scores the runs without solving them again.
//!
//! The front roll-stiffness share is derived (springs, bars, tracks and tyres): the table
//! varies the front anti-roll bar, a key, and says how far its step moves the share.

use std::sync::OnceLock;

use rayon::prelude::*;

use super::analysis::{EventTimes, Events, Scores};
use super::keys;
use super::settings::{EventsSettings, kwh};
use crate::accel::{AccelInputs, splits_of};
use crate::car::envelope::WheelEnvelope;
use crate::car::roll::{front_roll_stiffness_share, roll_stiffness_nm_per_rad};
use crate::car::skidpad::Skidpad;
use crate::car::trim::{EnvelopeInputs, axle_envelopes};
use crate::car::{Car, CarInputs};
use crate::lap::{GgvTable, LapInputs, Laps};
use crate::setup::fields::{Kind, Value, field};
use crate::setup::{Setup, rules};
use crate::stop::{Stop, never};
use crate::tyre::axle::{AxleSet, TyreInputs};

/// What the re-solves read: the setup less what no event time or energy depends on (its
/// name and notes, the ride and handling analyses' own keys, the dampers and travel, the
/// scores' reference values), so that an edit of those does not solve the table again.
#[derive(Debug, Clone, PartialEq)]
pub struct SensitivityInputs {
    pub setup: Setup,
}

impl SensitivityInputs {
    pub fn of(setup: &Setup) -> SensitivityInputs {
        let mut setup = setup.clone();
        if let Some(blank) = BLANK.as_ref() {
            setup.meta.clone_from(&blank.meta);
            setup.ride.clone_from(&blank.ride);
            setup.handling.clone_from(&blank.handling);
        }
        for axle in [&mut setup.suspension.front, &mut setup.suspension.rear] {
            axle.damper_ns_per_m = 0.0;
            axle.clearance_m = 0.0;
        }
        let e = &mut setup.events;
        e.acceleration_t_min_s = 0.0;
        e.skidpad_t_min_s = 0.0;
        e.autocross_t_min_s = 0.0;
        e.endurance_t_min_s = 0.0;
        e.efficiency_co2_min_kg = None;
        e.efficiency_factor_max = 0.0;
        // `--track` selects the lap report and export show; the events do not read it.
        e.tracks.selected = None;
        SensitivityInputs { setup }
    }
}

/// The built-in setup, whose name, ride and handling keys stand in for every setup's.
static BLANK: std::sync::LazyLock<Option<Setup>> =
    std::sync::LazyLock::new(|| crate::setup::builtin(&[]).map(|f| f.setup).ok());

/// The keys of the table and their names.
const PARAMETERS: [(&str, &str); 9] = [
    ("vehicle.mass_kg", "mass"),
    ("vehicle.cg_height_m", "CG height"),
    (
        "aero.downforce_coefficient",
        "downforce -C_L (C_L·A at the setup's area)",
    ),
    (
        "aero.drag_coefficient",
        "drag C_D (C_D·A at the setup's area)",
    ),
    ("aero.front_balance_fraction", "aero balance, front"),
    (
        "suspension.front.anti_roll_bar_nm_per_rad",
        "front anti-roll bar",
    ),
    ("environment.grip_scale", "grip scale"),
    ("powertrain.power_cap_kw", "power cap"),
    ("powertrain.final_drive_ratio", "final drive"),
];

/// The events of a row, in table order.
pub const EVENTS: [&str; 5] = [
    keys::ACCELERATION,
    keys::SKIDPAD,
    keys::AUTOCROSS,
    keys::ENDURANCE,
    keys::EFFICIENCY,
];

/// One key moved by one step and re-solved.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    pub key: &'static str,
    pub label: String,
    pub unit: &'static str,
    /// The setup's value; `None` when the setup leaves the key out (and nothing is solved).
    pub value: Option<f64>,
    pub step: f64,
    /// +1 when the run moved the value one step up, −1 one step down (at the top of its
    /// range).
    pub direction: f64,
    /// The event times at the moved value, or the rule the moved setup breaks.
    pub times: Option<Result<EventTimes, String>>,
}

/// Every key's re-solve.
#[derive(Debug, Clone, PartialEq)]
pub struct SensitivityRuns {
    pub runs: Vec<Run>,
}

impl SensitivityRuns {
    pub fn of(inputs: &SensitivityInputs) -> SensitivityRuns {
        SensitivityRuns::until(inputs, &never)
    }

    /// The re-solves, or `None` when `stop` said stop before they were done (the keys not
    /// yet begun are not solved).
    pub fn unless_stopped(inputs: &SensitivityInputs, stop: Stop) -> Option<SensitivityRuns> {
        let runs = SensitivityRuns::until(inputs, stop);
        (!stop()).then_some(runs)
    }

    /// The re-solves, a key begun only while `stop` says go on.
    fn until(inputs: &SensitivityInputs, stop: Stop) -> SensitivityRuns {
        let setup = &inputs.setup;
        let moved: Vec<Option<(f64, f64)>> = PARAMETERS
            .iter()
            .map(|(key, _)| moved(key, setup))
            .collect();
        let kept = KeptEnvelopes::of(setup);
        let times: Vec<Option<Result<EventTimes, String>>> = PARAMETERS
            .par_iter()
            .zip(&moved)
            .map(|((key, _), m)| {
                let (v, _) = (*m)?;
                if stop() {
                    return None;
                }
                let mut edited = setup.clone();
                field(key)?.apply(&mut edited, Value::Real(v));
                Some(match rules::check(&edited).first() {
                    Some((key, message)) => Err(format!("the moved setup breaks {key}: {message}")),
                    None => Ok(solve_times(&edited, &kept)),
                })
            })
            .collect();
        let runs = PARAMETERS
            .iter()
            .zip(moved)
            .zip(times)
            .map(|((&(key, name), m), times)| {
                let (step, _, unit) = step_and_max(key);
                Run {
                    key,
                    label: label(key, name, setup, m),
                    unit,
                    value: value(key, setup),
                    step,
                    direction: m.map_or(1.0, |(_, d)| d),
                    times,
                }
            })
            .collect();
        SensitivityRuns { runs }
    }
}

/// The key's value in the setup, `None` when it is left out.
fn value(key: &str, setup: &Setup) -> Option<f64> {
    match field(key)?.value(setup) {
        Value::Real(v) => Some(v),
        _ => None,
    }
}

/// The step of a key and the top of its range, from the field table.
fn step_and_max(key: &str) -> (f64, f64, &'static str) {
    match field(key).map(|f| (&f.kind, f.unit)) {
        Some((Kind::Real { step, max, .. } | Kind::OptionalReal { step, max, .. }, unit)) => {
            (*step, *max, unit)
        }
        _ => (f64::NAN, f64::NAN, "-"),
    }
}

/// The value one step up (down at the top of the range) and the direction; `None` when the
/// setup does not give the key.
fn moved(key: &str, setup: &Setup) -> Option<(f64, f64)> {
    let value = value(key, setup)?;
    let (step, max, _) = step_and_max(key);
    Some(if value + step > max {
        (value - step, -1.0)
    } else {
        (value + step, 1.0)
    })
}

/// The key's name; the anti-roll bar's says how its step moves the derived front share of
/// the roll stiffness.
fn label(key: &str, name: &str, setup: &Setup, moved: Option<(f64, f64)>) -> String {
    match (key, moved) {
        ("suspension.front.anti_roll_bar_nm_per_rad", Some((to, _))) => {
            let share = |v: f64| {
                let mut car = CarInputs::of(setup);
                car.anti_roll_bar_nm_per_rad[0] = v;
                front_roll_stiffness_share(roll_stiffness_nm_per_rad(&car))
            };
            format!(
                "{name} (front roll-stiffness share {:.4} to {:.4})",
                share(setup.suspension.front.anti_roll_bar_nm_per_rad),
                share(to)
            )
        }
        (_, None) => format!("{name} (not set in this setup)"),
        _ => name.to_string(),
    }
}

/// The event times of the edited setup, solved as the solve graph solves them.
fn solve_times(setup: &Setup, kept: &KeptEnvelopes) -> EventTimes {
    let tyres = AxleSet::of(&TyreInputs::of(setup)).chosen();
    let acceleration_s = splits_of(&AccelInputs::of(setup, tyres.clone()))
        .0
        .t_75m_event_s;
    let inputs = CarInputs::with_tyres(setup, tyres);
    let car = Car::with_envelopes(&inputs, kept.for_car(&inputs));
    let skidpad = Skidpad::of(&car, inputs.skidpad_radius_m);
    let table = GgvTable::of(&car);
    let laps = Laps::of(&car, &table, &LapInputs::of(setup));
    EventTimes::of(
        acceleration_s,
        &skidpad,
        &laps,
        &EventsSettings::of(setup).source(),
    )
}

/// The setup's own wheel envelopes, built once (by the first re-solve that asks) for the moved
/// setups that leave them as they are (a CG height, aero balance or anti-roll bar step): the
/// same tables as building them anew, a few milliseconds fewer per such key.
struct KeptEnvelopes {
    inputs: EnvelopeInputs,
    envelopes: OnceLock<[WheelEnvelope; 2]>,
}

impl KeptEnvelopes {
    fn of(setup: &Setup) -> KeptEnvelopes {
        let tyres = AxleSet::of(&TyreInputs::of(setup)).chosen();
        KeptEnvelopes {
            inputs: EnvelopeInputs::of(&CarInputs::with_tyres(setup, tyres)),
            envelopes: OnceLock::new(),
        }
    }

    /// The wheel envelopes of the car of `inputs`: the kept ones when they are its.
    fn for_car(&self, inputs: &CarInputs) -> [WheelEnvelope; 2] {
        let wanted = EnvelopeInputs::of(inputs);
        if wanted == self.inputs {
            self.envelopes
                .get_or_init(|| axle_envelopes(&self.inputs))
                .clone()
        } else {
            axle_envelopes(&wanted)
        }
    }
}

/// One event's change over one step; `None` where either side has no time or score.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Change {
    pub dt_s: Option<f64>,
    pub dpoints: Option<f64>,
}

/// One parameter's row.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub key: &'static str,
    pub label: String,
    pub unit: &'static str,
    /// The setup's value; `None` when the setup leaves the key out.
    pub value: Option<f64>,
    pub step: f64,
    /// In [`EVENTS`] order.
    pub events: [Change; 5],
    pub dpoints_total: Option<f64>,
    /// The endurance's net energy, kWh.
    pub denergy_kwh: Option<f64>,
}

/// The sensitivity table: each run scored against the setup's events.
#[derive(Debug, Clone, PartialEq)]
pub struct EventsSensitivity {
    pub rows: Vec<Row>,
    /// `events_sensitivity`.
    pub tables: Vec<crate::table::Table>,
}

impl EventsSensitivity {
    pub fn of(runs: &SensitivityRuns, base: &Events) -> EventsSensitivity {
        let rows = runs.runs.iter().map(|r| row(r, base)).collect();
        let mut table = EventsSensitivity {
            rows,
            tables: Vec::new(),
        };
        table.tables = vec![table.table()];
        table
    }
}

fn times_of(t: &EventTimes) -> [Option<f64>; 5] {
    [
        t.acceleration_s.as_ref().ok().copied(),
        t.skidpad_s.as_ref().ok().copied(),
        t.autocross_s.as_ref().ok().copied(),
        t.endurance.as_ref().ok().map(|e| e.time_s),
        None,
    ]
}

fn points_of(s: &Scores) -> [Option<f64>; 5] {
    [
        s.acceleration.as_ref().ok().map(|x| x.points),
        s.skidpad.as_ref().ok().map(|x| x.points),
        s.autocross.as_ref().ok().map(|x| x.points),
        s.endurance.as_ref().ok().map(|x| x.points),
        s.efficiency.as_ref().ok().map(|x| x.points),
    ]
}

fn energy_of(t: &EventTimes) -> Option<f64> {
    t.endurance.as_ref().ok().map(|e| kwh(e.total.net_j()))
}

/// The run against the setup's events, per step up: (moved − setup)·direction.
fn row(run: &Run, base: &Events) -> Row {
    let mut row = Row {
        key: run.key,
        label: run.label.clone(),
        unit: run.unit,
        value: run.value,
        step: run.step,
        events: [Change::default(); 5],
        dpoints_total: None,
        denergy_kwh: None,
    };
    let Some(Ok(times)) = &run.times else {
        return row;
    };
    let scores = Scores::of(times, &base.settings);
    let per_step = |moved: Option<f64>, setup: Option<f64>| Some((moved? - setup?) * run.direction);
    let (t1, t0) = (times_of(times), times_of(&base.times));
    let (p1, p0) = (points_of(&scores), points_of(&base.scores));
    row.events = std::array::from_fn(|i| Change {
        dt_s: per_step(t1[i], t0[i]),
        dpoints: per_step(p1[i], p0[i]),
    });
    row.dpoints_total = per_step(
        Some(scores.points_total()),
        Some(base.scores.points_total()),
    );
    row.denergy_kwh = per_step(energy_of(times), energy_of(&base.times));
    row
}
