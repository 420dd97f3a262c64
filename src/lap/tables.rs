//! The lap tables (`lap_trace`, `lap_sectors`, `lap_corners`, of the selected lap) and the
//! `lap` object of `report --json`: one model for screen, report and CSV.

use std::sync::Arc;

use serde_json::{Value as Json, json};

use super::analysis::{Endurance, Laps};
use super::keys as k;
use super::{Lap, LapLimit};
use crate::table::{Cell, NOT_IN_TABLE, Rows, Table, json as table_json};

const WHY: &str = "not finite for this setup";

fn num(v: f64) -> Cell {
    Cell::number(v, WHY)
}

const TRACE_COLUMNS: [(&str, &str, &str); 15] = [
    (k::S_M, "distance", "m"),
    (k::X_M, "x", "m"),
    (k::Y_M, "y", "m"),
    (k::CURVATURE_PER_M, "curvature, left +", "1/m"),
    (k::V_MPS, "speed", "m/s"),
    (k::AX_MPS2, "longitudinal acceleration (step)", "m/s²"),
    (k::AY_MPS2, "lateral acceleration", "m/s²"),
    (k::GEAR, "gear", "-"),
    (k::RPM, "engine speed", "rpm"),
    (k::WHEEL_FORCE_N, "force at the wheels (step)", "N"),
    (k::WHEEL_POWER_W, "power at the wheels (step)", "W"),
    (k::DT_S, "step time", "s"),
    (k::T_S, "time", "s"),
    (k::LIMITED_BY, "limited by", ""),
    (k::LAP, "lap", ""),
];
const SECTOR_COLUMNS: [(&str, &str, &str); 4] = [
    (k::SECTOR, "sector", "-"),
    (k::START_M, "from", "m"),
    (k::END_M, "to", "m"),
    (k::TIME_S, "time", "s"),
];
const CORNER_COLUMNS: [(&str, &str, &str); 8] = [
    (k::CORNER, "corner", "-"),
    (k::DIRECTION, "direction", ""),
    (k::START_M, "from", "m"),
    (k::END_M, "to", "m"),
    (k::APEX_M, "slowest at", "m"),
    (k::MIN_RADIUS_M, "tightest radius", "m"),
    (k::MIN_SPEED_MPS, "slowest speed", "m/s"),
    (k::TIME_S, "time", "s"),
];

/// One row of missing cells saying why.
fn missing_row(columns: usize, why: &str) -> Vec<Vec<Cell>> {
    vec![vec![
        Cell::Missing {
            missing: why.into()
        };
        columns
    ]]
}

fn trace_rows(lap: &Lap) -> Vec<Vec<Cell>> {
    let flying = if lap.closed {
        "flying"
    } else {
        "standing start"
    };
    let laps = [(flying, &lap.points)]
        .into_iter()
        .chain(lap.first_lap.iter().map(|f| ("from standstill", &f.points)));
    laps.flat_map(|(name, points)| {
        points.iter().map(move |p| {
            vec![
                num(p.s_m),
                num(p.x_m),
                num(p.y_m),
                num(p.curvature_per_m),
                num(p.v_mps),
                num(p.ax_mps2),
                num(p.ay_mps2),
                p.gear.map_or_else(
                    || Cell::Missing {
                        missing: "beyond the rev limit".into(),
                    },
                    |g| Cell::Count(g as u64),
                ),
                Cell::optional(p.rpm, "beyond the rev limit"),
                num(p.wheel_force_n),
                num(p.wheel_power_w),
                num(p.dt_s),
                num(p.t_s),
                Cell::from(p.limit.name()),
                Cell::from(name),
            ]
        })
    })
    .collect()
}

fn direction(d: f64) -> &'static str {
    if d > 0.0 { "left" } else { "right" }
}

impl Laps {
    /// The tables of the selected lap `selected`; a lap without a solution holds one row of
    /// missing cells saying why.
    pub(super) fn build_tables(selected: &Result<Arc<Lap>, String>) -> Vec<Table> {
        let (trace, sectors, corners) = match selected {
            Ok(lap) => (
                trace_rows(lap),
                lap.sectors
                    .iter()
                    .map(|s| {
                        vec![
                            Cell::Count(s.number as u64),
                            num(s.start_m),
                            num(s.end_m),
                            num(s.time_s),
                        ]
                    })
                    .collect(),
                lap.corners
                    .iter()
                    .map(|c| {
                        vec![
                            Cell::Count(c.number as u64),
                            Cell::from(direction(c.direction)),
                            num(c.start_m),
                            num(c.end_m),
                            num(c.apex_m),
                            num(c.min_radius_m),
                            num(c.min_speed_mps),
                            num(c.time_s),
                        ]
                    })
                    .collect(),
            ),
            Err(e) => (
                missing_row(TRACE_COLUMNS.len(), e),
                missing_row(SECTOR_COLUMNS.len(), e),
                missing_row(CORNER_COLUMNS.len(), e),
            ),
        };
        let name = selected
            .as_ref()
            .map_or_else(|_| "(no track)".to_string(), |l| l.track.clone());
        vec![
            Table::of(
                k::TRACE_TABLE,
                &format!("Lap trace, {name}: each point, the step from it to the next"),
                &TRACE_COLUMNS,
                trace,
            ),
            Table::of(
                k::SECTORS_TABLE,
                &format!("Lap sectors, {name}"),
                &SECTOR_COLUMNS,
                sectors,
            ),
            Table::of(
                k::CORNERS_TABLE,
                &format!("Lap corners, {name} (radius at most 50 m)"),
                &CORNER_COLUMNS,
                corners,
            ),
        ]
    }

    /// The `lap` object of `report --json`: the selected lap, and the endurance; a part
    /// without a solution is `{"error": why}`.
    pub fn json(&self) -> Json {
        let mut lap = match &self.selected {
            Ok(lap) => {
                let mut json = lap_json(lap);
                let table = |id| Rows::of(&self.tables, id, NOT_IN_TABLE);
                json["sectors"] = table_json::objects(table(k::SECTORS_TABLE));
                json["corners"] = table_json::objects(table(k::CORNERS_TABLE));
                json
            }
            Err(e) => json!({ "error": e }),
        };
        lap["endurance"] = match &self.endurance {
            Ok(e) => endurance_json(e),
            Err(e) => json!({ "error": e }),
        };
        lap
    }
}

/// The selected lap's figures (its sectors and corners are read from their tables).
fn lap_json(lap: &Lap) -> Json {
    let (min_speed, max_speed) = lap.speed_range();
    let shares = lap.time_shares();
    json!({
        "track": lap.track,
        "source": lap.source,
        "closed": lap.closed,
        "length_m": lap.length_m,
        "step_m": lap.step_m,
        "points": lap.points.len(),
        "time_s": lap.time_s,
        "first_lap_time_s": lap.first_lap.as_ref().map(|f| f.time_s),
        "average_speed_mps": lap.length_m / lap.time_s,
        "max_speed_mps": max_speed,
        "min_speed_mps": min_speed,
        "time_share": LapLimit::ALL
            .iter()
            .zip(shares)
            .map(|(l, s)| (l.name().to_string(), json!(s)))
            .collect::<serde_json::Map<_, _>>(),
    })
}

fn endurance_json(e: &Endurance) -> Json {
    json!({
        "track": e.lap.track,
        "length_m": e.lap.length_m,
        "laps": e.laps,
        "runs": e.runs,
        "distance_m": e.distance_m,
        "flying_lap_s": e.lap.time_s,
        "first_lap_s": e.lap.first_lap.as_ref().map(|f| f.time_s),
        "time_s": e.time_s,
    })
}
