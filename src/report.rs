//! `trackside report`: every table as aligned text, or everything as one JSON document.

use serde_json::{Map, Value as Json, json};

use crate::setup::SetupFile;
use crate::solve::Results;
use crate::table::{Cell, Table};
use crate::text::printable;

/// Significant figures in text reports and on screen.
pub const DIGITS: usize = 5;

/// A table as aligned plain text, title first, control characters in its cells escaped.
pub fn table_text(table: &Table) -> String {
    let header: Vec<String> = table
        .columns
        .iter()
        .map(|c| match c.unit.as_str() {
            "" => c.label.clone(),
            unit => format!("{} [{unit}]", c.label),
        })
        .collect();
    let cells: Vec<Vec<String>> = table
        .rows
        .iter()
        .map(|r| {
            r.iter()
                .map(|c| printable(&c.display(DIGITS)).into_owned())
                .collect()
        })
        .collect();
    let widths: Vec<usize> = (0..header.len())
        .map(|i| {
            cells
                .iter()
                .map(|r| r.get(i).map_or(0, |c| c.chars().count()))
                .chain([header[i].chars().count()])
                .max()
                .unwrap_or(0)
        })
        .collect();
    let numeric: Vec<bool> = (0..header.len())
        .map(|i| {
            table
                .rows
                .iter()
                .any(|r| matches!(r.get(i), Some(Cell::Number(_) | Cell::Count(_))))
        })
        .collect();
    let line = |row: &[String]| {
        row.iter()
            .enumerate()
            .map(|(i, c)| {
                let pad = widths[i].saturating_sub(c.chars().count());
                if numeric[i] {
                    format!("{}{c}", " ".repeat(pad))
                } else {
                    format!("{c}{}", " ".repeat(pad))
                }
            })
            .collect::<Vec<_>>()
            .join("  ")
            .trim_end()
            .to_string()
    };
    let mut out = format!("{}\n", printable(&table.title));
    out += &line(&header);
    out.push('\n');
    out += &widths
        .iter()
        .map(|w| "-".repeat(*w))
        .collect::<Vec<_>>()
        .join("  ");
    out.push('\n');
    for row in &cells {
        out += &line(row);
        out.push('\n');
    }
    out
}

/// The whole text report; text from the setup (names, notes, paths) has its control
/// characters escaped.
pub fn text(file: &SetupFile, results: &Results) -> String {
    let mut out = format!(
        "trackside report: {}\nsetup: {}\n",
        printable(&file.setup.meta.name),
        printable(&file.display_name())
    );
    for table in results.tables() {
        out.push('\n');
        out += &table_text(table);
    }
    out
}

/// The whole report as JSON: `setup`, one object per analysis, and every table.
pub fn json(file: &SetupFile, results: &Results) -> Json {
    let tables: Map<String, Json> = results
        .tables()
        .into_iter()
        .map(|t| (t.id.clone(), serde_json::to_value(t).unwrap_or(Json::Null)))
        .collect();
    let mut accel = results.accel.json();
    if let (Json::Object(run), Json::Object(studies)) = (&mut accel, results.accel_studies.json()) {
        run.extend(studies);
    }
    json!({
        "setup": { "name": file.setup.meta.name, "file": file.display_name() },
        "derived": key_values(&results.derived.table),
        "accel": accel,
        "ride": results.ride.json(),
        "handling": results.handling.json(),
        "tables": tables,
    })
}

/// A key/value table (`key` and `value` columns) as one JSON object; missing values are null.
pub fn key_values(table: &Table) -> Json {
    let column = |name: &str| table.columns.iter().position(|c| c.key == name);
    let (Some(k), Some(v)) = (column("key"), column("value")) else {
        return Json::Null;
    };
    let object: Map<String, Json> = table
        .rows
        .iter()
        .filter_map(|row| match (&row[k], &row[v]) {
            (Cell::Text(key), Cell::Number(x)) => Some((key.clone(), json!(x))),
            (Cell::Text(key), _) => Some((key.clone(), Json::Null)),
            _ => None,
        })
        .collect();
    Json::Object(object)
}
