//! The events tables (`events`, `events_total`, `events_energy`) and the `events` object of
//! `report --json`: one model for screen, report and CSV.

use serde_json::{Value as Json, json};

use super::analysis::{EnduranceRun, Events};
use super::energy::Energy;
use super::keys as k;
use super::points::{EfficiencyScore, Score};
use super::reason;
use super::settings::kwh;
use crate::table::{
    Cell, KEY, NOT_IN_TABLE, QUANTITY, Rows, Table, UNIT, VALUE, json as table_json,
};

const WHY: &str = "not finite for this setup";

fn num(v: f64) -> Cell {
    Cell::number(v, WHY)
}

fn missing(why: &str) -> Cell {
    Cell::Missing {
        missing: why.into(),
    }
}

const EVENT_COLUMNS: [(&str, &str, &str); 7] = [
    (k::EVENT, "event", ""),
    (k::TIME_S, "time", "s"),
    (k::T_MIN_S, "T_min (reference)", "s"),
    (k::T_MAX_S, "T_max (base points)", "s"),
    (k::POINTS, "points", "-"),
    (k::MAX_POINTS, "of", "-"),
    (k::POINTS_LOST, "lost to T_min", "-"),
];

const ENERGY_COLUMNS: [(&str, &str, &str); 11] = [
    (k::PART, "part", ""),
    (k::TIME_S, "time", "s"),
    (k::DISTANCE_M, "distance", "m"),
    (
        k::WHEEL_PROPULSIVE_KWH,
        "work at the wheels, driving",
        "kWh",
    ),
    (k::WHEEL_BRAKING_KWH, "work at the wheels, braking", "kWh"),
    (k::DRAWN_KWH, "drawn (accumulator or fuel)", "kWh"),
    (k::REGENERATED_KWH, "regenerated", "kWh"),
    (k::NET_KWH, "used, net", "kWh"),
    (k::FUEL_L, "fuel", "l"),
    (k::CO2_KG, "CO2 (D.13.4.1)", "kg"),
    (k::LAPS, "laps", "-"),
];

fn score_row(name: &str, score: &Result<Score, String>) -> Vec<Cell> {
    match score {
        Ok(s) => vec![
            Cell::from(name),
            num(s.time_s),
            num(s.t_min_s),
            num(s.t_max_s),
            num(s.points),
            num(s.max_points),
            num(s.points_lost()),
        ],
        Err(e) => [Cell::from(name), missing(e)]
            .into_iter()
            .chain((2..EVENT_COLUMNS.len()).map(|_| missing(reason::NOT_SCORED)))
            .collect(),
    }
}

fn efficiency_row(efficiency: &Result<EfficiencyScore, String>) -> Vec<Cell> {
    let not_timed = || missing(reason::SCORED_ON_CO2);
    match efficiency {
        Ok(e) => vec![
            Cell::from(k::EFFICIENCY),
            not_timed(),
            not_timed(),
            not_timed(),
            num(e.points),
            num(100.0),
            num(100.0 - e.points),
        ],
        Err(why) => vec![
            Cell::from(k::EFFICIENCY),
            not_timed(),
            not_timed(),
            not_timed(),
            missing(why),
            missing(reason::NOT_SCORED),
            missing(reason::NOT_SCORED),
        ],
    }
}

impl Events {
    pub(super) fn build_tables(&self) -> Vec<Table> {
        vec![self.events_table(), self.total_table(), self.energy_table()]
    }

    /// The points total alone, for CSV: the `events` table's numeric columns each hold one
    /// kind of figure, so its sum is not a row of it.
    fn total_table(&self) -> Table {
        let row = vec![
            Cell::from(k::POINTS_TOTAL),
            Cell::from("points of the dynamic events scored"),
            num(self.scores.points_total()),
            Cell::from("-"),
        ];
        Table::of(
            k::TOTAL_TABLE,
            "FS dynamic events: the points total",
            &[
                (KEY, "key", ""),
                (QUANTITY, "quantity", ""),
                (VALUE, "value", ""),
                (UNIT, "unit", ""),
            ],
            vec![row],
        )
    }

    fn events_table(&self) -> Table {
        let s = &self.scores;
        let rows = vec![
            score_row(k::ACCELERATION, &s.acceleration),
            score_row(k::SKIDPAD, &s.skidpad),
            score_row(k::AUTOCROSS, &s.autocross),
            score_row(k::ENDURANCE, &s.endurance),
            efficiency_row(&s.efficiency),
        ];
        // No total row (a numeric column holds one kind of figure): the sum is JSON
        // `events.points_total`, the headline figure.
        Table::of(
            k::EVENTS_TABLE,
            "FS dynamic events: time and points (FSAE Rules 2024 D.9-D.13); their sum is JSON events.points_total",
            &EVENT_COLUMNS,
            rows,
        )
    }

    fn energy_table(&self) -> Table {
        let rows = match &self.times.endurance {
            Ok(run) => {
                let laps = |n: f64| Cell::Number(n);
                vec![
                    self.energy_row(
                        k::FLYING_LAP,
                        run.flying_lap_s,
                        run_lap_m(run),
                        &run.flying_lap,
                        laps(1.0),
                    ),
                    self.energy_row(
                        k::FIRST_LAP,
                        run.first_lap_s,
                        run_lap_m(run),
                        &run.first_lap,
                        laps(1.0),
                    ),
                    self.energy_row(
                        k::ENDURANCE,
                        run.time_s,
                        run.distance_m,
                        &run.total,
                        laps(f64::from(run.laps)),
                    ),
                ]
            }
            Err(e) => vec![
                [Cell::from(k::ENDURANCE), missing(e)]
                    .into_iter()
                    .chain((2..ENERGY_COLUMNS.len()).map(|_| missing(reason::NO_ENDURANCE)))
                    .collect(),
            ],
        };
        let title = if self.settings.is_electric() {
            "Endurance energy (electric: from the accumulator, regeneration returned)"
        } else {
            "Endurance energy (fuel: the heating value of the fuel burnt)"
        };
        Table::of(k::ENERGY_TABLE, title, &ENERGY_COLUMNS, rows)
    }

    fn energy_row(
        &self,
        part: &str,
        time_s: f64,
        distance_m: f64,
        e: &Energy,
        laps: Cell,
    ) -> Vec<Cell> {
        vec![
            Cell::from(part),
            num(time_s),
            num(distance_m),
            num(kwh(e.wheel_propulsive_j)),
            num(kwh(e.wheel_braking_j)),
            num(kwh(e.drawn_j)),
            num(kwh(e.regenerated_j)),
            num(kwh(e.net_j())),
            num(self.settings.fuel_l(e)),
            num(self.settings.co2_kg(e)),
            laps,
        ]
    }

    /// The `events` object, read from the events tables: each event's `time_s` and `points`
    /// (null with an `error` where it is not scored), the endurance's `energy_kwh` and
    /// `laps`, `points_total`.
    pub fn json(&self) -> Json {
        let s = &self.scores;
        let table = |id| Rows::of(&self.tables, id, NOT_IN_TABLE);
        let events = table(k::EVENTS_TABLE);
        let score = |event: &str, score: &Result<Score, String>| match score {
            Ok(_) => events.find(&[(k::EVENT, event)]).map_or(Json::Null, |row| {
                let keys = [
                    k::TIME_S,
                    k::POINTS,
                    k::MAX_POINTS,
                    k::POINTS_LOST,
                    k::T_MIN_S,
                    k::T_MAX_S,
                ];
                Json::Object(table_json::object(events, row, &keys))
            }),
            Err(e) => json!({ "time_s": null, "points": null, "error": e }),
        };
        let mut endurance = score(k::ENDURANCE, &s.endurance);
        if let (Json::Object(object), Ok(run)) = (&mut endurance, &self.times.endurance) {
            let energy = table(k::ENERGY_TABLE);
            let part =
                |part: &str, key: &str| table_json::value(&energy.lookup(&[(k::PART, part)], key));
            object.extend(
                energy
                    .find(&[(k::PART, k::ENDURANCE)])
                    .map(|row| {
                        table_json::object(
                            energy,
                            row,
                            &[
                                k::DISTANCE_M,
                                k::WHEEL_PROPULSIVE_KWH,
                                k::WHEEL_BRAKING_KWH,
                                k::DRAWN_KWH,
                                k::REGENERATED_KWH,
                                k::FUEL_L,
                                k::CO2_KG,
                            ],
                        )
                    })
                    .unwrap_or_default(),
            );
            object.insert("energy_kwh".into(), part(k::ENDURANCE, k::NET_KWH));
            object.insert("energy_per_lap_kwh".into(), part(k::FLYING_LAP, k::NET_KWH));
            object.insert("laps".into(), json!(run.laps));
            object.insert("runs".into(), json!(run.runs));
        }
        let efficiency_points = events.lookup(&[(k::EVENT, k::EFFICIENCY)], k::POINTS);
        let efficiency = match &s.efficiency {
            Ok(e) => json!({
                "points": table_json::value(&efficiency_points),
                "factor": e.factor,
                "factor_min": e.factor_min,
                "factor_max": e.factor_max,
                "co2_kg": s.co2_kg.as_ref().ok(),
                "co2_limit_kg": s.co2_limit_kg.as_ref().ok(),
            }),
            Err(why) => json!({
                "points": null,
                "error": why,
                "co2_kg": s.co2_kg.as_ref().ok(),
                "co2_limit_kg": s.co2_limit_kg.as_ref().ok(),
            }),
        };
        let total = table(k::TOTAL_TABLE).lookup(&[(KEY, k::POINTS_TOTAL)], VALUE);
        json!({
            "energy_source": crate::setup::choice::Choice::word(self.settings.energy_source),
            "acceleration": score(k::ACCELERATION, &s.acceleration),
            "skidpad": score(k::SKIDPAD, &s.skidpad),
            "autocross": score(k::AUTOCROSS, &s.autocross),
            "endurance": endurance,
            "efficiency": efficiency,
            "points_total": table_json::value(&total),
        })
    }
}

/// One lap's length: the endurance distance over its laps.
fn run_lap_m(run: &EnduranceRun) -> f64 {
    run.distance_m / f64::from(run.laps)
}
