//! `trackside sweep`: one setup solved at many points, each a set of values of some setup keys
//! (a full grid or a Latin hypercube), one CSV row per point.
//!
//! Every point is the setup with `--set KEY=VALUE` overrides, checked exactly like `report
//! --set` (a point that breaks a rule is a row with its reason), solved through the solve
//! graph, and read at the outputs' `report --json` paths. Points are solved in parallel and
//! written in point order; `--shard I/N` solves the points k with k mod N = I, so a job array
//! splits a sweep and the shards' rows, interleaved, are the whole sweep's. Nothing in a row
//! depends on a clock, the pool's size or the order the points finish in.

mod outputs;
mod points;
mod progress;
mod run;
mod solved;
mod vary;

pub use outputs::Outputs;
pub use points::{MAX_POINTS, Method, Shard, points};
pub use progress::bar;
pub use run::{Base, Row, Sweep, solve_point, written};
pub use solved::Solved;
pub use vary::Vary;

use crate::table::{Cell, Column, Table};

/// The column of the reason a point is not solved.
pub const REASON: &str = "reason";

/// The rows as the sweep's table: the varied keys, the outputs by their paths, the reason.
pub fn table(sweep: &Sweep, rows: Vec<Row>) -> Table {
    let columns = sweep
        .vary
        .iter()
        .map(|v| v.key)
        .chain(sweep.outputs.paths.iter().map(String::as_str))
        .map(|key| Column::new(key, key, ""))
        .chain([Column::new(REASON, "why the point is not solved", "")])
        .collect();
    let rows = rows
        .into_iter()
        .map(|row| {
            row.values
                .into_iter()
                .map(Cell::Number)
                .chain(row.outputs.into_iter().map(|v| Cell::optional(v, "")))
                .chain([row.reason.map_or(
                    Cell::Missing {
                        missing: String::new(),
                    },
                    Cell::Text,
                )])
                .collect()
        })
        .collect();
    Table {
        id: "sweep".into(),
        title: "Sweep".into(),
        columns,
        rows,
    }
}
