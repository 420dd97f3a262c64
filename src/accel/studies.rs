//! The CG-height study, the sensitivity table and the slip study together: run side by side
//! on threads, as tables and JSON.

use serde_json::{Map, Value as Json, json};

use super::cg_study::CgStudy;
use super::keys as k;
use super::sensitivity::{Sensitivity, sensitivities_with};
use super::slip_study::SlipStudy;
use super::study_inputs::{Runs, StudyInputs};
use crate::setup::choice::Choice;
use crate::stop::Stop;
use crate::table::{
    Cell, Column, KEY, NOT_IN_TABLE, QUANTITY, Rows, Table, UNIT, VALUE, json as table_json,
};

#[derive(Debug, Clone, PartialEq)]
pub struct AccelStudies {
    pub cg: CgStudy,
    pub sensitivity: Vec<Sensitivity>,
    pub slip: SlipStudy,
    /// `accel_cg_study`, `accel_sensitivity`, `accel_slip_study`.
    pub tables: Vec<Table>,
}

impl AccelStudies {
    pub fn of(inputs: &StudyInputs) -> AccelStudies {
        AccelStudies::with_runs(inputs, &Runs::new(&inputs.run))
    }

    /// The studies, or `None` when `stop` said stop before they were done.
    pub fn unless_stopped(inputs: &StudyInputs, stop: Stop) -> Option<AccelStudies> {
        let runs = Runs::until(&inputs.run, stop);
        let studies = AccelStudies::with_runs(inputs, &runs);
        (!runs.stopped()).then_some(studies)
    }

    fn with_runs(inputs: &StudyInputs, runs: &Runs) -> AccelStudies {
        let (cg, slip, sensitivity) = std::thread::scope(|scope| {
            let cg = scope.spawn(|| CgStudy::with_runs(inputs, runs));
            let slip = scope.spawn(|| SlipStudy::with_runs(&inputs.run, runs));
            let sensitivity = sensitivities_with(inputs, runs);
            (cg.join(), slip.join(), sensitivity)
        });
        // A panic inside a study is a bug; surface it rather than hide it.
        let cg = cg.unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        let slip = slip.unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        let tables = vec![
            cg_table(&cg),
            sensitivity_table(&sensitivity),
            slip_table(&slip),
        ];
        AccelStudies {
            cg,
            sensitivity,
            slip,
            tables,
        }
    }

    /// `cg_study`, `sensitivity` and the slip study's keys, beside the run's own keys in the
    /// `accel` object, read from the studies' tables (where a table holds a time in ms, the
    /// JSON's seconds and the CG study's verdict from the studies).
    pub fn json(&self) -> Json {
        let table = |id| Rows::of(&self.tables, id, NOT_IN_TABLE);
        let slip = table(k::SLIP_STUDY_TABLE);
        let mut studies: Map<String, Json> = [
            k::BEST_TARGET_SLIP,
            k::BEST_TARGET_SLIP_T_75M_EVENT_S,
            k::BEST_TARGET_SLIP_T_100M_S,
            k::SETUP_TARGET_SLIP_T_75M_EVENT_S,
            k::PEAK_SLIP_T_75M_EVENT_S,
        ]
        .into_iter()
        .map(|key| {
            let value = slip.lookup(&[(KEY, key)], VALUE);
            (key.to_string(), table_json::value(&value))
        })
        .collect();
        studies.insert(
            "setup_target_slip_loss_s".into(),
            json!(self.slip.setup_target_loss_s()),
        );
        let cg = table(k::CG_STUDY_TABLE);
        let points = cg.all().iter().map(|row| {
            let keys = [
                k::LAYOUT,
                k::CG_HEIGHT_M,
                k::T_75M_EVENT_S,
                k::T_75M_S,
                k::T_100M_S,
            ];
            let mut point = table_json::object(cg, row, &keys);
            point.insert(
                k::WHEELIE.into(),
                table_json::flag(&cg.cell(row, k::WHEELIE)),
            );
            Json::Object(point)
        });
        studies.insert(
            "cg_study".into(),
            json!({ "verdict": self.cg.verdict.text(), "points": points.collect::<Vec<_>>() }),
        );
        let sensitivity = table(k::SENSITIVITY_TABLE);
        let parameters = self
            .sensitivity
            .iter()
            .filter_map(|s| Some((sensitivity.find(&[(k::PARAMETER, s.key)])?, s)))
            .map(|(row, s)| {
                let keys = [k::PARAMETER, VALUE, UNIT, k::STEP, k::DT_100M_S_PER_UNIT];
                let mut parameter = table_json::object(sensitivity, row, &keys);
                parameter.insert("dt_100m_s_per_step".into(), json!(s.dt_100m_s));
                parameter.insert("dt_75m_event_s_per_step".into(), json!(s.dt_75m_event_s));
                Json::Object(parameter)
            });
        studies.insert("sensitivity".into(), parameters.collect());
        Json::Object(studies)
    }
}

fn reached(v: Option<f64>) -> Cell {
    Cell::optional(v, "not reached")
}

fn cg_table(cg: &CgStudy) -> Table {
    let rows = cg
        .points
        .iter()
        .map(|p| {
            vec![
                Cell::from(p.layout.word()),
                Cell::Number(p.cg_height_m),
                reached(p.splits.t_75m_event_s),
                reached(p.splits.t_75m_s),
                reached(p.splits.t_100m_s),
                Cell::number(p.launch_fz_rear_n, "no launch"),
                Cell::number(p.launch_drive_force_n, "no launch"),
                Cell::from(if p.splits.wheelie { "yes" } else { "no" }),
            ]
        })
        .collect();
    Table {
        id: k::CG_STUDY_TABLE.into(),
        title: "CG height study".into(),
        columns: vec![
            Column::new(k::LAYOUT, "layout", ""),
            Column::new(k::CG_HEIGHT_M, "CG height", "m"),
            Column::new(k::T_75M_EVENT_S, "FS event", "s"),
            Column::new(k::T_75M_S, "0-75 m", "s"),
            Column::new(k::T_100M_S, "0-100 m", "s"),
            Column::new(k::LAUNCH_FZ_REAR_N, "rear load at launch", "N"),
            Column::new(k::LAUNCH_DRIVE_FORCE_N, "drive force at launch", "N"),
            Column::new(k::WHEELIE, "front lifts", ""),
        ],
        rows,
    }
}

fn sensitivity_table(rows: &[Sensitivity]) -> Table {
    let ms = |v: Option<f64>| reached(v.map(|s| s * 1e3));
    let rows = rows
        .iter()
        .map(|s| {
            vec![
                Cell::from(s.key),
                Cell::from(s.label),
                Cell::Number(s.value),
                Cell::from(s.unit),
                Cell::Number(s.step),
                ms(s.dt_100m_s),
                ms(s.dt_75m_event_s),
                reached(s.dt_100m_s_per_unit()),
                Cell::Text(
                    s.derived_from
                        .map_or(String::new(), |d| format!("derived: {d}")),
                ),
            ]
        })
        .collect();
    Table {
        id: k::SENSITIVITY_TABLE.into(),
        title: "What each input is worth (parameter: a setup key `--set` takes, unless derived_from names the keys it is made of)".into(),
        columns: vec![
            Column::new(k::PARAMETER, "key", ""),
            Column::new(QUANTITY, "quantity", ""),
            Column::new(VALUE, "value", ""),
            Column::new(UNIT, "unit", ""),
            Column::new(k::STEP, "step", ""),
            Column::new(k::DT_100M_MS_PER_STEP, "Δt 100 m per step", "ms"),
            Column::new(k::DT_75M_EVENT_MS_PER_STEP, "Δt event per step", "ms"),
            Column::new(k::DT_100M_S_PER_UNIT, "Δt 100 m per unit", "s"),
            Column::new(k::DERIVED_FROM, "a setup key, or derived from", ""),
        ],
        rows,
    }
}

fn slip_table(slip: &SlipStudy) -> Table {
    let row = |key: &str, quantity: &str, value: Cell, unit: &str| {
        vec![
            Cell::from(key),
            Cell::from(quantity),
            value,
            Cell::from(unit),
        ]
    };
    let rows = vec![
        row(
            k::SETUP_TARGET_SLIP,
            "the setup's target slip",
            Cell::Number(slip.setup_target_slip),
            "-",
        ),
        row(
            k::SETUP_TARGET_SLIP_T_75M_EVENT_S,
            "FS event, driver at that target",
            reached(slip.at_setup_target.t_75m_event_s),
            "s",
        ),
        row(
            k::BEST_TARGET_SLIP,
            "quickest fixed target slip",
            Cell::Number(slip.best_target_slip),
            "-",
        ),
        row(
            k::BEST_TARGET_SLIP_T_75M_EVENT_S,
            "FS event, driver at the quickest",
            reached(slip.at_best_target.t_75m_event_s),
            "s",
        ),
        row(
            k::BEST_TARGET_SLIP_T_100M_S,
            "0-100 m, driver at the quickest",
            reached(slip.at_best_target.t_100m_s),
            "s",
        ),
        row(
            k::SETUP_TARGET_SLIP_LOSS_MS,
            "the setup's target loses",
            reached(slip.setup_target_loss_s().map(|s| s * 1e3)),
            "ms",
        ),
        row(
            k::PEAK_SLIP_T_75M_EVENT_S,
            "FS event, traction control at peak",
            reached(slip.at_peak.t_75m_event_s),
            "s",
        ),
    ];
    Table {
        id: k::SLIP_STUDY_TABLE.into(),
        title: "What the driver's slip is worth".into(),
        columns: vec![
            Column::new(KEY, "key", ""),
            Column::new(QUANTITY, "quantity", ""),
            Column::new(VALUE, "value", ""),
            Column::new(UNIT, "unit", ""),
        ],
        rows,
    }
}
