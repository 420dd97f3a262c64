//! The roll-stiffness study as the table `handling_roll_study` and the
//! `handling.roll_stiffness_study` object of `report --json`.

use serde_json::{Value as Json, json};

use super::keys as k;
use super::roll_study::{BELOW_1G, RollPoint, RollSpeed, RollStudy};
use crate::derived::G;
use crate::table::{Cell, Rows, Table, json as table_json};

const WHY: &str = "not finite for this setup";

const COLUMNS: [(&str, &str, &str); 11] = [
    (k::V_MPS, "V", "m/s"),
    (k::POINT, "point", ""),
    (k::FRONT_SHARE, "front share of roll stiffness", "-"),
    (k::LATERAL_LIMIT_MPS2, "lateral limit", "m/s²"),
    (k::LATERAL_LIMIT_G, "lateral limit", "g"),
    (k::LIMITED_BY, "limiting axle", ""),
    (k::FRONT_LIMIT_MPS2, "front axle's own limit", "m/s²"),
    (k::FRONT_LIMIT_G, "front axle's own limit", "g"),
    (k::REAR_LIMIT_MPS2, "rear axle's own limit", "m/s²"),
    (k::REAR_LIMIT_G, "rear axle's own limit", "g"),
    (
        k::UNDERSTEER_GRADIENT_1G_DEG_PER_G,
        "understeer gradient at 1 g",
        "deg/g",
    ),
];

fn row(v_mps: f64, name: &str, p: &RollPoint) -> Vec<Cell> {
    let num = |v: f64| Cell::number(v, WHY);
    vec![
        num(v_mps),
        Cell::from(name),
        num(p.front_share),
        num(p.limit_mps2),
        num(p.limit_mps2 / G),
        Cell::from(p.limited_by.name()),
        num(p.axle_limits_mps2[0]),
        num(p.axle_limits_mps2[0] / G),
        num(p.axle_limits_mps2[1]),
        num(p.axle_limits_mps2[1] / G),
        Cell::optional(p.understeer_gradient_deg_per_g, BELOW_1G),
    ]
}

/// The keys of each point's object in JSON: the table's columns of it.
const POINT_KEYS: [&str; 6] = [
    k::FRONT_SHARE,
    k::LATERAL_LIMIT_MPS2,
    k::LIMITED_BY,
    k::FRONT_LIMIT_MPS2,
    k::REAR_LIMIT_MPS2,
    k::UNDERSTEER_GRADIENT_1G_DEG_PER_G,
];

impl RollStudy {
    /// `handling_roll_study`: per analysis speed the study's shares and then the setup's own
    /// (`point` "study" or "setup"); one row of missing cells saying why when there is none.
    pub(super) fn build_table(&self) -> Table {
        let mut rows: Vec<Vec<Cell>> = self
            .speeds
            .iter()
            .flat_map(|s| {
                s.points
                    .iter()
                    .map(|p| row(s.v_mps, k::STUDY_POINT, p))
                    .chain(std::iter::once(row(s.v_mps, k::SETUP_POINT, &s.setup)))
            })
            .collect();
        if let Some(why) = &self.unavailable {
            rows.push(vec![
                Cell::Missing {
                    missing: why.clone()
                };
                COLUMNS.len()
            ]);
        }
        Table::of(
            k::ROLL_STUDY_TABLE,
            "Handling: lateral limit and understeer gradient against the front share of roll \
             stiffness",
            &COLUMNS,
            rows,
        )
    }

    /// `handling.roll_stiffness_study`, its points read from the table (the best share and
    /// the verdict from the study).
    pub fn json(&self) -> Json {
        let table = Rows::whole(&self.table);
        let speed = |s: &RollSpeed| {
            let at = |point: &'static str| {
                let v_mps = Cell::Number(s.v_mps);
                table.all().iter().filter(move |row| {
                    table.cell(row, k::V_MPS) == v_mps
                        && table.cell(row, k::POINT) == Cell::from(point)
                })
            };
            let point = |row: &Vec<Cell>| Json::Object(table_json::object(table, row, &POINT_KEYS));
            json!({
                "v_mps": s.v_mps,
                "points": at(k::STUDY_POINT).map(point).collect::<Vec<_>>(),
                "setup": at(k::SETUP_POINT).next().map_or(Json::Null, point),
                "best_front_share": s.best_front_share,
                "best_lateral_limit_mps2": s.best_limit_mps2,
                "verdict": s.verdict.text(),
            })
        };
        json!({
            "setup_front_share": self.setup_front_share,
            "unavailable": self.unavailable,
            "speeds": self.speeds.iter().map(speed).collect::<Vec<_>>(),
        })
    }
}
