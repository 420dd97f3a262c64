//! The sensitivity table `events_sensitivity` (one row per parameter and event) and the
//! `events.sensitivity` array of `report --json`.

use serde_json::{Value as Json, json};

use super::keys as k;
use super::reason;
use super::sensitivity::{EVENTS, EventsSensitivity, Row};
use crate::table::{Cell, QUANTITY, Table, UNIT, VALUE};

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

    /// One object per parameter: its key, value and step, and per event `dt_s_per_step` and
    /// `dpoints_per_step` (null where not solved).
    pub fn json(&self) -> Json {
        Json::Array(
            self.rows
                .iter()
                .map(|r| {
                    let mut object = json!({
                        "parameter": r.key,
                        "quantity": r.label,
                        "value": r.value,
                        "unit": r.unit,
                        "step": r.step,
                        "total": { "dpoints_per_step": r.dpoints_total },
                    });
                    for (event, change) in EVENTS.iter().zip(&r.events) {
                        let mut e = json!({
                            "dt_s_per_step": change.dt_s,
                            "dpoints_per_step": change.dpoints,
                        });
                        if *event == "endurance" {
                            e["denergy_kwh_per_step"] = json!(r.denergy_kwh);
                        }
                        object[*event] = e;
                    }
                    object
                })
                .collect(),
        )
    }
}
