//! What an acceleration run is worth: event and standstill times, speeds at the marks, shifts,
//! and how much of the run the tyres limited; as tables and the JSON `accel` object.

use serde_json::{Map, Value as Json, json};

use super::keys as k;
use super::{AccelInputs, Limit, Run, Sample, simulate};
use crate::setup::choice::{Choice, SlipMode};
use crate::table::{
    Cell, Column, KEY, NOT_IN_TABLE, QUANTITY, Rows, Table, UNIT, VALUE, json as table_json,
};

/// Time step of the run, s: halving it changes t(100 m) by less than 1 ms (a test holds this;
/// shifts and crossings are found inside the step, and Heun's method is second order away from
/// the rev limiter). 20 ms keeps one run under 0.3 ms.
pub const DT_S: f64 = 0.02;
/// The FS acceleration event: 75 m, the car staged 0.30 m behind the start line.
pub const EVENT_M: f64 = 75.0;
pub const STAGING_M: f64 = 0.30;
const KMH: f64 = 3.6;
/// A run goes on until both the farthest mark and 100 km/h are reached.
pub const RUN_DISTANCE_M: f64 = if EVENT_M + STAGING_M > 100.0 {
    EVENT_M + STAGING_M
} else {
    100.0
};
pub const RUN_SPEED_MPS: f64 = 100.0 / KMH;

/// The keys of the splits table's times from standstill and over the event: the
/// Acceleration screen's header shows them.
pub const TIME_KEYS: [&str; 4] = [k::T_75M_EVENT_S, k::T_75M_S, k::T_100M_S, k::T_0_100KMH_S];

/// The splits of one run; `None` where the run never got there (all of them in the default,
/// which stands in for a run a stopped study skipped).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Splits {
    pub t_75m_event_s: Option<f64>,
    pub t_75m_s: Option<f64>,
    pub t_100m_s: Option<f64>,
    pub t_0_100kmh_s: Option<f64>,
    pub v_75m_kmh: Option<f64>,
    pub v_100m_kmh: Option<f64>,
    /// Share of the time to 100 m the tyres limited the drive.
    pub limited_by_tyre_fraction: Option<f64>,
    pub wheelie: bool,
}

/// The acceleration analysis of a setup.
#[derive(Debug, Clone, PartialEq)]
pub struct Accel {
    pub run: Run,
    pub splits: Splits,
    /// What held the driven tyres' slip while they limited.
    pub slip_mode: SlipMode,
    /// `accel_splits`, `accel_trace`.
    pub tables: Vec<Table>,
}

impl Accel {
    pub fn of(inputs: &AccelInputs) -> Accel {
        let run = simulate(inputs, DT_S, RUN_DISTANCE_M, RUN_SPEED_MPS);
        let splits = Splits::of(&run);
        let tables = vec![
            splits_table(&splits, &run),
            trace_table(&run, splits.t_100m_s),
        ];
        Accel {
            run,
            splits,
            slip_mode: inputs.slip_mode,
            tables,
        }
    }

    /// The splits table (`accel_splits`).
    pub fn splits_table(&self) -> Option<&Table> {
        self.tables.iter().find(|t| t.id == k::SPLITS_TABLE)
    }

    /// The `accel` object of `report --json`, read from the splits table (the shifts' gears
    /// and the slip mode, which it holds only as text, from the run).
    pub fn json(&self) -> Json {
        let splits = Rows::of(&self.tables, k::SPLITS_TABLE, NOT_IN_TABLE);
        let figure = |key: &str| splits.lookup(&[(KEY, key)], VALUE);
        let mut accel: Map<String, Json> = TIME_KEYS
            .into_iter()
            .chain([k::V_75M_KMH, k::V_100M_KMH, k::LIMITED_BY_TYRE_FRACTION])
            .map(|key| (key.to_string(), table_json::value(&figure(key))))
            .collect();
        accel.insert(k::WHEELIE.into(), table_json::flag(&figure(k::WHEELIE)));
        let shifts = self.run.shifts.iter().enumerate().map(|(n, sh)| {
            json!({
                "t_s": table_json::value(&figure(&shift_key(n, "t_s"))),
                "v_kmh": table_json::value(&figure(&shift_key(n, "v_kmh"))),
                "from_gear": sh.from_gear,
                "to_gear": sh.to_gear,
            })
        });
        accel.insert("shifts".into(), shifts.collect());
        accel.insert("slip_mode".into(), json!(self.slip_mode.word()));
        Json::Object(accel)
    }
}

/// The splits table's key of the `n`th shift's (from 0) `what`: `shift_1_t_s`.
fn shift_key(n: usize, what: &str) -> String {
    format!("shift_{}_{what}", n + 1)
}

impl Splits {
    pub fn of(run: &Run) -> Splits {
        let at = |x| time_at_distance(run, x);
        let t_100 = at(100.0);
        Splits {
            t_75m_event_s: at(EVENT_M + STAGING_M)
                .zip(at(STAGING_M))
                .map(|(end, start)| end - start),
            t_75m_s: at(EVENT_M),
            t_100m_s: t_100,
            t_0_100kmh_s: time_at_speed(run, 100.0 / KMH),
            v_75m_kmh: at(EVENT_M).map(|t| speed_at(run, t) * KMH),
            v_100m_kmh: t_100.map(|t| speed_at(run, t) * KMH),
            limited_by_tyre_fraction: t_100.map(|t| tyre_limited_time(run, t) / t),
            wheelie: run.wheelie,
        }
    }
}

/// The samples with the time each one lasts.
fn steps(run: &Run) -> impl Iterator<Item = (&super::Sample, f64)> {
    run.samples.iter().enumerate().map(|(k, s)| {
        let end = run.samples.get(k + 1).map_or(run.end_t_s, |n| n.t_s);
        (s, end - s.t_s)
    })
}

/// When the car reaches distance `x`, solved inside the step (constant acceleration there).
pub fn time_at_distance(run: &Run, x: f64) -> Option<f64> {
    steps(run).find_map(|(s, h)| {
        let left = x - s.x_m;
        let tau = if s.a_mps2.abs() > 1e-12 {
            (-s.v_mps + (s.v_mps * s.v_mps + 2.0 * s.a_mps2 * left).max(0.0).sqrt()) / s.a_mps2
        } else if s.v_mps > 0.0 {
            left / s.v_mps
        } else {
            f64::INFINITY
        };
        (left >= 0.0 && tau <= h + 1e-12).then_some(s.t_s + tau)
    })
}

/// When the car reaches speed `v`, solved inside the step.
pub fn time_at_speed(run: &Run, v: f64) -> Option<f64> {
    steps(run).find_map(|(s, h)| {
        let tau = if s.a_mps2 > 0.0 {
            (v - s.v_mps) / s.a_mps2
        } else {
            f64::INFINITY
        };
        (v >= s.v_mps && tau <= h + 1e-12).then_some(s.t_s + tau)
    })
}

/// Speed at time `t`.
pub fn speed_at(run: &Run, t: f64) -> f64 {
    steps(run)
        .find(|(s, h)| t >= s.t_s && t <= s.t_s + h)
        .map_or(0.0, |(s, _)| s.v_mps + s.a_mps2 * (t - s.t_s))
}

/// How long the tyres limited the drive before time `t`.
fn tyre_limited_time(run: &Run, t: f64) -> f64 {
    steps(run)
        .filter(|(s, _)| s.limit == Limit::Tyre && s.t_s < t)
        .map(|(s, h)| h.min(t - s.t_s))
        .sum()
}

fn splits_table(s: &Splits, run: &Run) -> Table {
    let value = |v: Option<f64>| Cell::optional(v, "not reached");
    let [event, t75, t100, t0_100] = TIME_KEYS;
    let mut rows = vec![
        row(
            event,
            "FS event, 75 m from the line",
            value(s.t_75m_event_s),
            "s",
        ),
        row(t75, "0-75 m from standstill", value(s.t_75m_s), "s"),
        row(t100, "0-100 m from standstill", value(s.t_100m_s), "s"),
        row(t0_100, "0-100 km/h", value(s.t_0_100kmh_s), "s"),
        row(k::V_75M_KMH, "speed at 75 m", value(s.v_75m_kmh), "km/h"),
        row(k::V_100M_KMH, "speed at 100 m", value(s.v_100m_kmh), "km/h"),
        row(
            k::LIMITED_BY_TYRE_FRACTION,
            "share of the time tyre-limited",
            value(s.limited_by_tyre_fraction),
            "-",
        ),
        row(
            k::WHEELIE,
            "front axle lifted (1 = yes)",
            Cell::Count(u64::from(s.wheelie)),
            "-",
        ),
    ];
    for (n, sh) in run.shifts.iter().enumerate() {
        let what = format!("shift {}→{}", sh.from_gear, sh.to_gear);
        rows.push(row(
            &shift_key(n, "t_s"),
            &format!("{what} at"),
            Cell::Number(sh.t_s),
            "s",
        ));
        rows.push(row(
            &shift_key(n, "v_kmh"),
            &format!("{what} speed"),
            Cell::Number(sh.v_mps * KMH),
            "km/h",
        ));
    }
    Table {
        id: k::SPLITS_TABLE.into(),
        title: "Acceleration splits".into(),
        columns: vec![
            Column::new(KEY, "key", ""),
            Column::new(QUANTITY, "quantity", ""),
            Column::new(VALUE, "value", ""),
            Column::new(UNIT, "unit", ""),
        ],
        rows,
    }
}

fn row(key: &str, quantity: &str, value: Cell, unit: &str) -> Vec<Cell> {
    vec![
        Cell::from(key),
        Cell::from(quantity),
        value,
        Cell::from(unit),
    ]
}

/// The run's samples, and a last row at 100 m (the run's last sample is the step before it),
/// at the time the splits solve inside that step: the step's constant acceleration carries the
/// sample to 100 m; the loads, the force and the slips are the step's.
fn trace_table(run: &Run, t_100m_s: Option<f64>) -> Table {
    let columns = vec![
        Column::new(k::T_S, "t", "s"),
        Column::new(k::X_M, "x", "m"),
        Column::new(k::V_MPS, "v", "m/s"),
        Column::new(k::A_MPS2, "a", "m/s²"),
        Column::new(k::GEAR, "gear", "-"),
        Column::new(k::RPM, "engine speed", "rpm"),
        Column::new(k::DRIVE_FORCE_N, "drive force", "N"),
        Column::new(k::FZ_FRONT_N, "Fz front axle", "N"),
        Column::new(k::FZ_REAR_N, "Fz rear axle", "N"),
        Column::new(k::SLIP_RATIO, "slip ratio, driven", "-"),
        Column::new(k::LIMIT, "limited by", ""),
        Column::new(k::SLIP_RATIO_FRONT, "slip ratio front", "-"),
        Column::new(k::SLIP_RATIO_REAR, "slip ratio rear", "-"),
    ];
    let before = run.samples.partition_point(|s| s.x_m < 100.0);
    let at_100m = t_100m_s
        .filter(|_| run.samples.get(before).is_none_or(|s| s.x_m > 100.0))
        .and_then(|t_s| {
            let step = run.samples.get(before.checked_sub(1)?)?;
            Some(Sample {
                t_s,
                x_m: 100.0,
                v_mps: speed_at(run, t_s),
                ..*step
            })
        });
    let (early, late) = run.samples.split_at(before);
    let rows = (early.iter().chain(at_100m.as_ref()).chain(late))
        .map(|s| {
            vec![
                Cell::Number(s.t_s),
                Cell::Number(s.x_m),
                Cell::Number(s.v_mps),
                Cell::number(s.a_mps2, "not finite"),
                Cell::Count(s.gear as u64),
                Cell::number(s.rpm, "not finite"),
                Cell::number(s.drive_force_n, "not finite"),
                Cell::number(s.fz_front_n, "not finite"),
                Cell::number(s.fz_rear_n, "not finite"),
                Cell::Number(s.slip_ratio),
                Cell::from(s.limit.name()),
                Cell::Number(s.slip_ratio_front),
                Cell::Number(s.slip_ratio_rear),
            ]
        })
        .collect();
    Table {
        id: k::TRACE_TABLE.into(),
        title: "Acceleration trace".into(),
        columns,
        rows,
    }
}
