//! The CG-height study and the sensitivity table together: run side by side on two threads,
//! as tables and JSON.

use serde_json::{Value as Json, json};

use super::cg_study::CgStudy;
use super::sensitivity::{Sensitivity, sensitivities};
use super::study_inputs::StudyInputs;
use crate::setup::choice::Choice;
use crate::table::{Cell, Column, Table};

#[derive(Debug, Clone, PartialEq)]
pub struct AccelStudies {
    pub cg: CgStudy,
    pub sensitivity: Vec<Sensitivity>,
    /// `accel_cg_study`, `accel_sensitivity`.
    pub tables: Vec<Table>,
}

impl AccelStudies {
    pub fn of(inputs: &StudyInputs) -> AccelStudies {
        let (cg, sensitivity) = std::thread::scope(|scope| {
            let cg = scope.spawn(|| CgStudy::of(inputs));
            let sensitivity = sensitivities(inputs);
            (cg.join(), sensitivity)
        });
        // A panic inside the study is a bug; surface it rather than hide it.
        let cg = cg.unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        let tables = vec![cg_table(&cg), sensitivity_table(&sensitivity)];
        AccelStudies {
            cg,
            sensitivity,
            tables,
        }
    }

    /// `cg_study` and `sensitivity`, beside the run's own keys in the `accel` object.
    pub fn json(&self) -> Json {
        json!({
            "cg_study": {
                "verdict": self.cg.verdict.text(),
                "points": self.cg.points.iter().map(|p| json!({
                    "layout": p.layout.word(),
                    "cg_height_m": p.cg_height_m,
                    "t_75m_event_s": p.splits.t_75m_event_s,
                    "t_75m_s": p.splits.t_75m_s,
                    "t_100m_s": p.splits.t_100m_s,
                    "wheelie": p.splits.wheelie,
                })).collect::<Vec<_>>(),
            },
            "sensitivity": self.sensitivity.iter().map(|s| json!({
                "parameter": s.key,
                "value": s.value,
                "unit": s.unit,
                "step": s.step,
                "dt_100m_s_per_step": s.dt_100m_s,
                "dt_75m_event_s_per_step": s.dt_75m_event_s,
                "dt_100m_s_per_unit": s.dt_100m_s_per_unit(),
            })).collect::<Vec<_>>(),
        })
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
        id: "accel_cg_study".into(),
        title: "CG height study".into(),
        columns: vec![
            Column::new("layout", "layout", ""),
            Column::new("cg_height_m", "CG height", "m"),
            Column::new("t_75m_event_s", "FS event", "s"),
            Column::new("t_75m_s", "0-75 m", "s"),
            Column::new("t_100m_s", "0-100 m", "s"),
            Column::new("launch_fz_rear_n", "rear load at launch", "N"),
            Column::new("launch_drive_force_n", "drive force at launch", "N"),
            Column::new("wheelie", "front lifts", ""),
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
            ]
        })
        .collect();
    Table {
        id: "accel_sensitivity".into(),
        title: "What each input is worth".into(),
        columns: vec![
            Column::new("parameter", "key", ""),
            Column::new("quantity", "quantity", ""),
            Column::new("value", "value", ""),
            Column::new("unit", "unit", ""),
            Column::new("step", "step", ""),
            Column::new("dt_100m_ms_per_step", "Δt 100 m per step", "ms"),
            Column::new("dt_75m_event_ms_per_step", "Δt event per step", "ms"),
            Column::new("dt_100m_s_per_unit", "Δt 100 m per unit", "s"),
        ],
        rows,
    }
}
