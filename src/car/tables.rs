//! The limits tables (`limits_speed`, `limits_ggv`, `limits_skidpad`, `limits_car`) and the
//! `limits` object of `report --json`: one model for screen, report and CSV.

use serde_json::{Map, Value as Json, json};

use super::Limits;
use super::ggv::{Ggv, SpeedLimits};
use super::keys as k;
use super::roll::front_roll_stiffness_share;
use super::search::Limit;
use super::skidpad::{Lap, Skidpad};
use crate::derived::G;
use crate::table::{Cell, KEY, NOT_IN_TABLE, QUANTITY, Rows, Table, UNIT, VALUE, json};

const WHY: &str = "not finite for this setup";

fn num(v: f64) -> Cell {
    Cell::number(v, WHY)
}

/// One row of missing cells saying why.
fn missing_row(columns: usize, why: &str) -> Vec<Vec<Cell>> {
    vec![vec![
        Cell::Missing {
            missing: why.into()
        };
        columns
    ]]
}

/// A limit as (g, what limits), or the reason twice.
fn limit_cells(limit: &Result<Limit, String>) -> [Cell; 2] {
    match limit {
        Ok(l) => [num(l.magnitude_mps2 / G), Cell::from(l.limited_by.name())],
        Err(e) => [0, 1].map(|_| Cell::Missing { missing: e.clone() }),
    }
}

const SPEED_COLUMNS: [(&str, &str, &str); 7] = [
    (k::SPEED_MPS, "speed", "m/s"),
    (k::LATERAL_MAX_G, "lateral limit, ax = 0", "g"),
    (k::LATERAL_LIMITED_BY, "lateral limited by", ""),
    (k::DRIVE_MAX_G, "driving limit, ay = 0", "g"),
    (k::DRIVE_LIMITED_BY, "driving limited by", ""),
    (k::BRAKE_MAX_G, "braking limit, ay = 0", "g"),
    (k::BRAKE_LIMITED_BY, "braking limited by", ""),
];
const GGV_COLUMNS: [(&str, &str, &str); 5] = [
    (k::SPEED_MPS, "speed", "m/s"),
    (k::DIRECTION_DEG, "direction from +ax to +ay", "deg"),
    (k::AX_G, "ax at the limit", "g"),
    (k::AY_G, "ay at the limit", "g"),
    (k::LIMITED_BY, "limited by", ""),
];
const SKIDPAD_COLUMNS: [(&str, &str, &str); 6] = [
    (k::LAP, "lap", ""),
    (k::TIME_S, "lap time", "s"),
    (k::SPEED_MPS, "speed", "m/s"),
    (k::LATERAL_G, "lateral acceleration", "g"),
    (k::RADIUS_M, "radius", "m"),
    (k::LIMITED_BY, "limited by", ""),
];

fn speed_rows(ggv: &Ggv) -> Vec<Vec<Cell>> {
    ggv.speeds
        .iter()
        .map(|s: &SpeedLimits| {
            let mut row = vec![num(s.speed_mps)];
            for limit in [&s.lateral, &s.drive, &s.brake] {
                row.extend(limit_cells(limit));
            }
            row
        })
        .collect()
}

fn ggv_rows(ggv: &Ggv) -> Vec<Vec<Cell>> {
    ggv.envelope
        .iter()
        .map(|p| {
            let mut row = vec![num(p.speed_mps), num(p.direction_rad.to_degrees())];
            match &p.limit {
                Ok(l) => {
                    let (sin, cos) = p.direction_rad.sin_cos();
                    row.extend([
                        num(l.magnitude_mps2 * cos / G),
                        num(l.magnitude_mps2 * sin / G),
                        Cell::from(l.limited_by.name()),
                    ])
                }
                Err(e) => row.extend([0, 1, 2].map(|_| Cell::Missing { missing: e.clone() })),
            }
            row
        })
        .collect()
}

/// The mean lap: the FS time, and the steady speed that would drive it.
fn mean_lap(s: &Skidpad) -> Lap {
    let time_s = s.time_s();
    let speed_mps = std::f64::consts::TAU * s.radius_m / time_s;
    Lap {
        speed_mps,
        lateral_mps2: speed_mps * speed_mps / s.radius_m,
        time_s,
        limited_by: s.left.limited_by,
    }
}

fn skidpad_rows(s: &Skidpad) -> Vec<Vec<Cell>> {
    [
        (k::LEFT, s.left),
        (k::RIGHT, s.right),
        (k::MEAN, mean_lap(s)),
    ]
    .into_iter()
    .map(|(name, lap)| {
        vec![
            Cell::from(name),
            num(lap.time_s),
            num(lap.speed_mps),
            num(lap.lateral_mps2 / G),
            num(s.radius_m),
            Cell::from(lap.limited_by.name()),
        ]
    })
    .collect()
}

impl Limits {
    /// Every limits table; a part without a solution holds one row of missing cells saying why.
    pub(super) fn build_tables(&self) -> Vec<Table> {
        let (speed, ggv) = match &self.ggv {
            Ok(g) => (speed_rows(g), ggv_rows(g)),
            Err(e) => (
                missing_row(SPEED_COLUMNS.len(), e),
                missing_row(GGV_COLUMNS.len(), e),
            ),
        };
        let skidpad = match &self.skidpad {
            Ok(s) => skidpad_rows(s),
            Err(e) => missing_row(SKIDPAD_COLUMNS.len(), e),
        };
        vec![
            Table::of(
                k::SPEED_TABLE,
                "Limits at each speed",
                &SPEED_COLUMNS,
                speed,
            ),
            Table::of(
                k::GGV_TABLE,
                "g-g-V envelope: the largest acceleration in each direction",
                &GGV_COLUMNS,
                ggv,
            ),
            Table::of(
                k::SKIDPAD_TABLE,
                "Skidpad: steady-state limit on the circle",
                &SKIDPAD_COLUMNS,
                skidpad,
            ),
            self.car_table(),
        ]
    }

    fn car_table(&self) -> Table {
        let car = &self.car;
        let roll = car.roll_stiffness_nm_per_rad();
        let transfer = car.load_model().lateral_transfer_n(G);
        let row = |key: &str, label: &str, value: f64, unit: &str| {
            vec![
                Cell::from(key),
                Cell::from(label),
                num(value),
                Cell::from(unit),
            ]
        };
        Table::of(
            k::CAR_TABLE,
            "The quasi-steady car",
            &[
                (KEY, "key", ""),
                (QUANTITY, "quantity", ""),
                (VALUE, "value", ""),
                (UNIT, "unit", ""),
            ],
            vec![
                row(k::TOP_SPEED_MPS, "top speed", car.top_speed_mps(), "m/s"),
                row(
                    k::FRONT_ROLL_STIFFNESS_NM_PER_RAD,
                    "front roll stiffness",
                    roll[0],
                    "N·m/rad",
                ),
                row(
                    k::REAR_ROLL_STIFFNESS_NM_PER_RAD,
                    "rear roll stiffness",
                    roll[1],
                    "N·m/rad",
                ),
                row(
                    k::FRONT_ROLL_STIFFNESS_SHARE,
                    "front share of roll stiffness",
                    front_roll_stiffness_share(roll),
                    "-",
                ),
                row(
                    k::FRONT_LATERAL_TRANSFER_N_PER_G,
                    "front lateral load transfer per g",
                    transfer[0],
                    "N",
                ),
                row(
                    k::REAR_LATERAL_TRANSFER_N_PER_G,
                    "rear lateral load transfer per g",
                    transfer[1],
                    "N",
                ),
            ],
        )
    }

    /// The `limits` object of `report --json`, read from the limits tables; a missing figure
    /// is null, a part without a solution `{"error": why}`.
    pub fn json(&self) -> Json {
        let table = |id| Rows::of(&self.tables, id, NOT_IN_TABLE);
        let ggv = match &self.ggv {
            Ok(_) => {
                let speeds = table(k::SPEED_TABLE);
                let mut ggv: Map<String, Json> = [
                    k::LATERAL_MAX_G,
                    k::LATERAL_LIMITED_BY,
                    k::DRIVE_MAX_G,
                    k::DRIVE_LIMITED_BY,
                    k::BRAKE_MAX_G,
                    k::BRAKE_LIMITED_BY,
                ]
                .into_iter()
                .map(|key| (key.to_string(), json::column(speeds, key)))
                .collect();
                ggv.insert("speeds_mps".into(), json::column(speeds, k::SPEED_MPS));
                ggv.insert("envelope".into(), json::objects(table(k::GGV_TABLE)));
                Json::Object(ggv)
            }
            Err(e) => json!({ "error": e }),
        };
        let skidpad = match &self.skidpad {
            Ok(_) => {
                let laps = table(k::SKIDPAD_TABLE);
                let lap = |name| {
                    laps.find(&[(k::LAP, name)]).map_or_else(Map::new, |row| {
                        let keys = [k::TIME_S, k::SPEED_MPS, k::LATERAL_G, k::LIMITED_BY];
                        json::object(laps, row, &keys)
                    })
                };
                let mut skidpad = lap(k::MEAN);
                let radius = laps.lookup(&[(k::LAP, k::MEAN)], k::RADIUS_M);
                skidpad.insert(k::RADIUS_M.into(), json::value(&radius));
                skidpad.insert(k::LEFT.into(), Json::Object(lap(k::LEFT)));
                skidpad.insert(k::RIGHT.into(), Json::Object(lap(k::RIGHT)));
                Json::Object(skidpad)
            }
            Err(e) => json!({ "radius_m": self.skidpad_radius_m, "error": e }),
        };
        let car = table(k::CAR_TABLE);
        let figure = |key| json::value(&car.lookup(&[(KEY, key)], VALUE));
        json!({
            "top_speed_mps": figure(k::TOP_SPEED_MPS),
            "roll_stiffness_nm_per_rad": {
                "front": figure(k::FRONT_ROLL_STIFFNESS_NM_PER_RAD),
                "rear": figure(k::REAR_ROLL_STIFFNESS_NM_PER_RAD),
            },
            "ggv": ggv,
            "skidpad": skidpad,
        })
    }
}
