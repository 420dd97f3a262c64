//! The limits tables (`limits_speed`, `limits_ggv`, `limits_skidpad`, `limits_car`) and the
//! `limits` object of `report --json`: one model for screen, report and CSV.

use serde_json::{Value as Json, json};

use super::Limits;
use super::ggv::{Ggv, SpeedLimits};
use super::keys as k;
use super::roll::front_roll_stiffness_share;
use super::search::Limit;
use super::skidpad::{Lap, Skidpad};
use crate::derived::G;
use crate::table::{Cell, KEY, QUANTITY, Table, UNIT, VALUE};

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

    /// The `limits` object of `report --json`; a missing figure is null.
    pub fn json(&self) -> Json {
        let g = |l: &Result<Limit, String>| l.as_ref().ok().map(|l| l.magnitude_mps2 / G);
        let by = |l: &Result<Limit, String>| l.as_ref().ok().map(|l| l.limited_by.name());
        let ggv = match &self.ggv {
            Ok(ggv) => {
                let column =
                    |f: &dyn Fn(&SpeedLimits) -> Json| ggv.speeds.iter().map(f).collect::<Vec<_>>();
                json!({
                    "speeds_mps": column(&|s| json!(s.speed_mps)),
                    "lateral_max_g": column(&|s| json!(g(&s.lateral))),
                    "lateral_limited_by": column(&|s| json!(by(&s.lateral))),
                    "drive_max_g": column(&|s| json!(g(&s.drive))),
                    "drive_limited_by": column(&|s| json!(by(&s.drive))),
                    "brake_max_g": column(&|s| json!(g(&s.brake))),
                    "brake_limited_by": column(&|s| json!(by(&s.brake))),
                    "envelope": ggv.envelope.iter().map(|p| {
                        let a = p.acceleration_mps2();
                        json!({
                            "speed_mps": p.speed_mps,
                            "direction_deg": p.direction_rad.to_degrees(),
                            "ax_g": a.map(|a| a.0 / G),
                            "ay_g": a.map(|a| a.1 / G),
                            "limited_by": by(&p.limit),
                        })
                    }).collect::<Vec<_>>(),
                })
            }
            Err(e) => json!({ "error": e }),
        };
        let lap = |l: &Lap| {
            json!({
                "time_s": l.time_s,
                "speed_mps": l.speed_mps,
                "lateral_g": l.lateral_mps2 / G,
                "limited_by": l.limited_by.name(),
            })
        };
        let skidpad = match &self.skidpad {
            Ok(s) => {
                let mut j = lap(&mean_lap(s));
                j["radius_m"] = json!(s.radius_m);
                j["left"] = lap(&s.left);
                j["right"] = lap(&s.right);
                j
            }
            Err(e) => json!({ "radius_m": self.skidpad_radius_m, "error": e }),
        };
        let roll = self.car.roll_stiffness_nm_per_rad();
        json!({
            "top_speed_mps": self.car.top_speed_mps(),
            "roll_stiffness_nm_per_rad": { "front": roll[0], "rear": roll[1] },
            "ggv": ggv,
            "skidpad": skidpad,
        })
    }
}
