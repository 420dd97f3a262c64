//! `trackside report`: every table as aligned text, or everything as one JSON document.

use serde_json::{Map, Value as Json, json};

use crate::compare::{ChangedKey, Figure, NONE, signed};
use crate::headline::{HEADLINES, headlines};
use crate::setup::SetupFile;
use crate::solve::Results;
use crate::table::{Cell, Table, format_significant};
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

/// What a report holds beyond its header: with neither, everything.
#[derive(Debug, Clone, Copy, Default)]
pub struct Selection<'a> {
    /// These tables, in this order (ids the results have).
    pub tables: &'a [String],
    /// The headline figures of every analysis ([`crate::headline`]).
    pub summary: bool,
}

impl Selection<'_> {
    fn everything(&self) -> bool {
        self.tables.is_empty() && !self.summary
    }
}

/// The whole text report; text from the setup (names, notes, paths) has its control
/// characters escaped.
pub fn text(file: &SetupFile, results: &Results) -> String {
    text_selected(file, results, &Selection::default())
}

/// The text report of a selection: the headline figures first, then the tables asked for.
pub fn text_selected(file: &SetupFile, results: &Results, selection: &Selection) -> String {
    let mut out = format!(
        "trackside report: {}\nsetup: {}\n",
        printable(&file.setup.meta.name),
        printable(&file.display_name())
    );
    if selection.summary {
        // No blank line before the figures: the summary stays one screen (23 lines) long.
        out += &summary_text(&json(file, results));
    }
    for table in selected_tables(results, selection) {
        out.push('\n');
        out += &table_text(table);
    }
    out
}

/// The tables a selection asks for, in its order (every table when it names none and asks for
/// no summary).
fn selected_tables<'a>(results: &'a Results, selection: &Selection) -> Vec<&'a Table> {
    let all = results.tables();
    if selection.everything() {
        return all;
    }
    selection
        .tables
        .iter()
        .filter_map(|id| all.iter().find(|t| &t.id == id).copied())
        .collect()
}

/// The headline figures as aligned lines: name, value, unit; a figure the report lacks says
/// so instead of a number.
fn summary_text(report: &Json) -> String {
    let rows = headlines(report);
    let width = rows
        .iter()
        .map(|(h, _)| h.name.chars().count())
        .max()
        .unwrap_or(0);
    let mut out = String::from("Headline figures\n");
    for (h, value) in rows {
        let pad = " ".repeat(width - h.name.chars().count());
        let value = match value {
            Some(v) => {
                let unit = if h.unit == "-" { "" } else { h.unit };
                format!("{:>12} {unit}", format_significant(v, DIGITS))
            }
            None => format!("{:>12}", "(not found)"),
        };
        out += &format!("{}{pad}  {}\n", h.name, value.trim_end());
    }
    out
}

/// The analysis objects of the JSON report, in its order: what `headline` paths and
/// `sweep --outputs` start with.
pub const SECTIONS: &[&str] = &[
    "derived", "accel", "ride", "handling", "limits", "lap", "events",
];

/// One analysis object of the JSON report (a name of [`SECTIONS`]; any other is null), built
/// alone so that a caller that reads a few numbers need not serialise every table.
pub fn section_json(results: &Results, section: &str) -> Json {
    match section {
        "derived" => key_values(&results.derived.table),
        "accel" => {
            let mut accel = results.accel.json();
            let studies = results.accel_studies.as_ref().map(|s| s.json());
            if let (Json::Object(run), Some(Json::Object(studies))) = (&mut accel, studies) {
                run.extend(studies);
            }
            accel
        }
        "ride" => results.ride.json(),
        "handling" => {
            let mut handling = results.handling.json();
            handling["roll_stiffness_study"] = results.handling_roll.json();
            handling
        }
        "limits" => results.limits.json(),
        "lap" => results.laps.json(),
        "events" => {
            let mut events = results.events.json();
            if let Some(sensitivity) = &results.events_sensitivity {
                events["sensitivity"] = sensitivity.json();
            }
            events
        }
        _ => Json::Null,
    }
}

/// The analysis objects the headline figures are read from, alone (no tables): enough for
/// [`crate::headline::headlines`] and [`crate::compare::figures`], at a fraction of the
/// whole report's cost. A section a part still being solved will write is left out (its
/// figures are missing, not placeholders).
pub fn headline_json(results: &Results) -> Json {
    let to_come = |section: &str| {
        results
            .solving
            .iter()
            .any(|p| p.headline_sections().contains(&section))
    };
    let sections: Map<String, Json> = SECTIONS
        .iter()
        .filter(|s| {
            HEADLINES
                .iter()
                .any(|h| h.path.split('.').next() == Some(**s))
        })
        .filter(|s| !to_come(s))
        .map(|s| ((*s).to_string(), section_json(results, s)))
        .collect();
    Json::Object(sections)
}

/// The whole report as JSON: `setup`, one object per analysis, and every table (from both
/// waves' results: a part still being solved has no keys yet).
pub fn json(file: &SetupFile, results: &Results) -> Json {
    let tables: Map<String, Json> = results
        .tables()
        .into_iter()
        .map(|t| (t.id.clone(), serde_json::to_value(t).unwrap_or(Json::Null)))
        .collect();
    let mut report = Map::new();
    report.insert(
        "setup".into(),
        json!({ "name": file.setup.meta.name, "file": file.display_name() }),
    );
    for section in SECTIONS {
        report.insert((*section).into(), section_json(results, section));
    }
    report.insert("tables".into(), Json::Object(tables));
    Json::Object(report)
}

/// `trackside compare` as text: the two setups, the keys that differ, then every headline
/// figure with base, other and the signed difference, saying which is better where that has
/// a meaning (`+0.012 s (worse)`).
pub fn compare_text(
    base: &SetupFile,
    other: &SetupFile,
    changed: &[ChangedKey],
    figures: &[Figure],
) -> String {
    let mut out = format!(
        "trackside compare\nbase:  {} ({})\nother: {} ({})\n\n",
        printable(&base.display_name()),
        printable(&base.setup.meta.name),
        printable(&other.display_name()),
        printable(&other.setup.meta.name)
    );
    if changed.is_empty() {
        out += "No key differs.\n";
    } else {
        out += "Keys that differ (base -> other)\n";
        for c in changed {
            out += &format!(
                "{}: {} -> {}\n",
                c.key,
                printable(&c.base),
                printable(&c.other)
            );
        }
    }
    let value = |v: Option<f64>| v.map_or_else(|| NONE.into(), |v| format_significant(v, DIGITS));
    let rows: Vec<[String; 4]> = figures
        .iter()
        .map(|f| {
            let unit = if f.headline.unit == "-" {
                ""
            } else {
                f.headline.unit
            };
            let delta = match f.delta() {
                Some(d) => {
                    let verdict = f.verdict().map(|v| format!(" ({v})")).unwrap_or_default();
                    format!("{} {unit}{verdict}", signed(d, DIGITS - 1)).replace("  (", " (")
                }
                None => NONE.into(),
            };
            [
                f.headline.name.to_string(),
                value(f.base),
                value(f.other),
                delta,
            ]
        })
        .collect();
    let header = ["figure", "base", "other", "other - base"].map(String::from);
    let widths: Vec<usize> = (0..4)
        .map(|i| {
            rows.iter()
                .chain([&header])
                .map(|r| r[i].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    out += "\nHeadline figures\n";
    for row in std::iter::once(&header).chain(&rows) {
        let cells: Vec<String> = row
            .iter()
            .enumerate()
            .map(|(i, c)| {
                let pad = " ".repeat(widths[i] - c.chars().count());
                if i == 1 || i == 2 {
                    format!("{pad}{c}")
                } else {
                    format!("{c}{pad}")
                }
            })
            .collect();
        out += cells.join("  ").trim_end();
        out.push('\n');
    }
    out
}

/// The JSON report of a selection: with `--summary` the headline figures (`summary`, each
/// with `path`, `name`, `unit`, `value`), with `--table` only those tables under `tables`;
/// the analysis objects stay whole either way, since scripts read them by path.
pub fn json_selected(file: &SetupFile, results: &Results, selection: &Selection) -> Json {
    let mut report = json(file, results);
    if selection.everything() {
        return report;
    }
    let summary: Vec<Json> = headlines(&report)
        .into_iter()
        .map(|(h, value)| json!({ "path": h.path, "name": h.name, "unit": h.unit, "value": value }))
        .collect();
    let tables: Map<String, Json> = selected_tables(results, selection)
        .into_iter()
        .map(|t| (t.id.clone(), serde_json::to_value(t).unwrap_or(Json::Null)))
        .collect();
    if let Json::Object(object) = &mut report {
        object.insert("tables".into(), Json::Object(tables));
        if selection.summary {
            object.insert("summary".into(), Json::Array(summary));
        }
    }
    report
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
