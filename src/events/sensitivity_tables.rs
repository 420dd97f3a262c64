//! The sensitivity table `events_sensitivity` (one row per parameter and event) and the
//! `events.sensitivity` array of `report --json`.

use serde_json::{Map, Value as Json};

use super::keys as k;
use super::reason;
use super::sensitivity::{EVENTS, EventsSensitivity, Row};
use crate::table::{Cell, NOT_IN_TABLE, QUANTITY, Rows, Table, UNIT, VALUE, json as table_json};

const COLUMNS: [(&str, &str, &str); 9] = [
    (k::PARAMETER, "key", ""),
    (QUANTITY, "quantity", ""),
    (VALUE, "value", ""),
    (UNIT, "unit", ""),
    (k::STEP, "step", ""),
    (k::EVENT, "event", ""),
    (k::DT_S_PER_STEP, "Δt per step", "s"),
    (k::DPOINTS_PER_STEP, "Δpoints per step", "-"),
    (k::DENERGY_KWH_PER_STEP, "Δenergy per step", "kWh"),
];

fn cell(v: Option<f64>, why: &str) -> Cell {
    Cell::optional(v, why)
}

fn rows_of(r: &Row) -> Vec<Vec<Cell>> {
    let head = || {
        vec![
            Cell::from(r.key),
            Cell::from(r.label.as_str()),
            cell(r.value, reason::NOT_SET),
            Cell::from(r.unit),
            Cell::Number(r.step),
        ]
    };
    let unsolved = if r.value.is_none() {
        reason::NOT_SET
    } else {
        reason::NOT_SOLVED
    };
    let mut rows: Vec<Vec<Cell>> = EVENTS
        .iter()
        .zip(&r.events)
        .map(|(event, change)| {
            let mut row = head();
            let dt_why = if *event == k::EFFICIENCY {
                reason::SCORED_ON_CO2
            } else {
                unsolved
            };
            row.extend([
                Cell::from(*event),
                cell(change.dt_s, dt_why),
                cell(change.dpoints, unsolved),
                if *event == k::ENDURANCE {
                    cell(r.denergy_kwh, unsolved)
                } else {
                    cell(None, reason::ONLY_ENDURANCE)
                },
            ]);
            row
        })
        .collect();
    let mut total = head();
    total.extend([
        Cell::from(k::TOTAL),
        cell(None, reason::A_SUM),
        cell(r.dpoints_total, unsolved),
        cell(None, reason::ONLY_ENDURANCE),
    ]);
    rows.push(total);
    rows
}

impl EventsSensitivity {
    pub(super) fn table(&self) -> Table {
        Table::of(
            k::SENSITIVITY_TABLE,
            "What each setup change is worth in event time and points",
            &COLUMNS,
            self.rows.iter().flat_map(rows_of).collect(),
        )
    }

    /// One object per parameter, read from the sensitivity table: its key, value and step,
    /// and per event `dt_s_per_step` and `dpoints_per_step` (null where not solved).
    pub fn json(&self) -> Json {
        let rows = Rows::of(&self.tables, k::SENSITIVITY_TABLE, NOT_IN_TABLE);
        let mut parameters: Vec<Map<String, Json>> = Vec::new();
        for row in rows.all() {
            let parameter = table_json::value(&rows.cell(row, k::PARAMETER));
            if parameters.last().and_then(|p| p.get(k::PARAMETER)) != Some(&parameter) {
                let head = [k::PARAMETER, QUANTITY, VALUE, UNIT, k::STEP];
                parameters.push(table_json::object(rows, row, &head));
            }
            let Cell::Text(event) = rows.cell(row, k::EVENT) else {
                continue;
            };
            let keys: &[&str] = match event.as_str() {
                k::TOTAL => &[k::DPOINTS_PER_STEP],
                k::ENDURANCE => &[
                    k::DT_S_PER_STEP,
                    k::DPOINTS_PER_STEP,
                    k::DENERGY_KWH_PER_STEP,
                ],
                _ => &[k::DT_S_PER_STEP, k::DPOINTS_PER_STEP],
            };
            if let Some(object) = parameters.last_mut() {
                let changes = table_json::object(rows, row, keys);
                object.insert(event, Json::Object(changes));
            }
        }
        parameters.into_iter().map(Json::Object).collect()
    }
}
