//! Every number an analysis screen draws on its default view is in that setup's export: the
//! screens read the analyses' tables and compute nothing of their own. The CSV files are
//! written by the workbench's own export and read back as a script would.
//!
//! A number on screen is matched by the digits it shows: an exported value matches when it
//! rounds to the shown decimals, in the column's unit or in the engineering unit the screen
//! uses instead (km/h for m/s, bar for Pa, mm for m, kN for N, % for a fraction), in the
//! tables of the screen's own analysis less its sampled series (so a number the export lacks
//! is seldom matched by chance: the last test shows it). The setup's own values (the
//! pressure in the Tyres header) count as exported: they are the file beside the export.
//! Left out: numbers with fewer than three significant figures (gear digits, 0, 50: too
//! common to say anything), names (ISO 8608), the charts' axis ends (the view's range, padded
//! around the data), the Inputs panel, the Setup screen (the file itself) and the Sweep screen
//! (other setups: the points around this one), the tab bar and the three status rows.

use crate::common;
use common::tui::{key, screen};
use crossterm::event::KeyCode;
use trackside::setup;
use trackside::setup::fields::{Value, fields};
use trackside::tui::app::App;

/// Every number in the export of `app`'s results, by table id; the setup's own values under
/// the id `setup`.
fn exported(app: &App) -> Vec<(String, Vec<f64>)> {
    let dir = tempfile::tempdir().unwrap();
    let results = app.results.as_ref().expect("results");
    let files = trackside::export::export(results, dir.path()).unwrap();
    files
        .iter()
        .map(|path| {
            let mut reader = csv::Reader::from_path(path).unwrap();
            let numbers = reader
                .records()
                .flat_map(|r| {
                    r.unwrap()
                        .iter()
                        .filter_map(|c| c.parse::<f64>().ok())
                        .collect::<Vec<_>>()
                })
                .collect();
            let id = path.file_stem().unwrap().to_string_lossy().into_owned();
            (id, numbers)
        })
        .chain([("setup".to_string(), setup_values(app))])
        .collect()
}

fn setup_values(app: &App) -> Vec<f64> {
    fields()
        .iter()
        .flat_map(|f| match f.value(&app.file.setup) {
            Value::Real(v) => vec![v],
            Value::List(values) => values,
            _ => Vec::new(),
        })
        .collect()
}

/// The tables a screen's numbers come from, by id prefix.
fn sources(title: &str) -> &'static [&'static str] {
    match title {
        "Acceleration" => &["accel_"],
        "Ride" => &["ride_"],
        "Handling" => &["handling_"],
        "Tyres" => &["tyre_"],
        "Limits" => &["limits_"],
        "Lap" => &["lap_", "events"],
        other => panic!("no sources listed for the {other} screen"),
    }
}

/// A number as the screen shows it: its value and the half-width of its last digit.
#[derive(Debug, Clone, Copy)]
struct Shown {
    value: f64,
    half_step: f64,
}

/// The numbers of `line` with three or more significant figures.
fn numbers(line: &str) -> Vec<(String, Shown)> {
    let chars: Vec<char> = line.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let starts = chars[i].is_ascii_digit()
            && (i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '.'));
        if !starts {
            i += 1;
            continue;
        }
        let begin = if i > 0 && chars[i - 1] == '-' {
            i - 1
        } else {
            i
        };
        let mut end = i;
        while end < chars.len() && (chars[end].is_ascii_digit() || chars[end] == '.') {
            end += 1;
        }
        let glued = end < chars.len() && chars[end].is_alphabetic() && chars[end] != 'x'
            || chars[..begin].ends_with(&['I', 'S', 'O', ' ']);
        let text: String = chars[begin..end].iter().collect();
        let text = text.trim_end_matches('.').to_string();
        i = end;
        if glued {
            continue; // part of a name ("MF61", "ISO 8608"), not a figure
        }
        let Ok(value) = text.parse::<f64>() else {
            continue;
        };
        let digits: String = text.chars().filter(char::is_ascii_digit).collect();
        let significant = digits.trim_start_matches('0').len();
        if significant < 3 {
            continue;
        }
        let decimals = text.split_once('.').map_or(0, |(_, d)| d.len());
        let half_step = 0.5 * 10f64.powi(-(decimals as i32));
        out.push((text, Shown { value, half_step }));
    }
    out
}

/// Tables with more values than this are sampled series (traces, curves, cleat runs): any
/// number inside their range is in them somewhere, so matching against them proves nothing.
/// What a screen draws from them is a chart, whose axis ends are left out.
const MAX_VALUES: usize = 4000;

/// The factors from a table's unit to the units screens show.
const UNIT_FACTORS: [f64; 8] = [1.0, 3.6, 1e-5, 1e3, 1e-3, 100.0, -1.0, 1e-3 / 3.6];

fn found(shown: Shown, exported: &[(String, Vec<f64>)], sources: &[&str]) -> bool {
    let from = |id: &str| id == "setup" || sources.iter().any(|p| id.starts_with(p));
    let sampled = |values: &Vec<f64>| values.len() > MAX_VALUES;
    exported
        .iter()
        .filter(|(id, values)| from(id) && !sampled(values))
        .any(|(_, values)| {
            values.iter().any(|&v| {
                UNIT_FACTORS
                    .iter()
                    .any(|f| (v * f - shown.value).abs() <= shown.half_step * (1.0 + 1e-9) + 1e-12)
            })
        })
}

/// `row` without a chart's axis ends: a y-axis end fills the 7 columns after a panel's left
/// border, an x-axis row has 7 blank columns after it, then a number, its label and a number.
fn without_axes(row: &str) -> String {
    row.split('│')
        .map(|part| {
            let chars: Vec<char> = part.chars().collect();
            let y_end = chars.len() > 7
                && chars[..7].iter().any(char::is_ascii_digit)
                && chars[..7]
                    .iter()
                    .all(|c| c.is_ascii_digit() || ".- ".contains(*c));
            let x_axis = chars.len() > 8
                && chars[..7].iter().all(|c| *c == ' ')
                && (chars[7].is_ascii_digit() || chars[7] == '-')
                && part.trim_end().ends_with(|c: char| c.is_ascii_digit())
                && part.chars().any(char::is_alphabetic);
            if x_axis {
                String::new()
            } else if y_end {
                chars[7..].iter().collect()
            } else {
                part.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("│")
}

/// The rows of a drawn screen that show results: below the tab bar, outside the Inputs panel,
/// above the three status rows.
fn result_rows(text: &str) -> Vec<&str> {
    let rows: Vec<&str> = text.lines().collect();
    let mut kept = Vec::new();
    let mut inputs = false;
    for row in &rows[1..rows.len().saturating_sub(3)] {
        if row.starts_with("╭ Inputs") {
            inputs = true;
        }
        if !inputs {
            kept.push(*row);
        }
        if inputs && row.starts_with('╰') {
            inputs = false;
        }
    }
    kept
}

/// One number drawn on a screen.
struct Drawn {
    screen: &'static str,
    text: String,
    shown: Shown,
    row: String,
}

/// Every number of each analysis screen's default view, at `width` × `height`.
fn drawn(app: &mut App, width: u16, height: u16) -> Vec<Drawn> {
    let mut out = Vec::new();
    // The first screen is the Setup screen: the file itself.
    for index in 1..app.screens().len() {
        let title = app.screens()[index].title();
        // The Sweep screen's numbers are other setups' (the points around this one).
        if title == "Sweep" {
            continue;
        }
        let digit = char::from_digit(index as u32 + 1, 10).unwrap();
        key(app, KeyCode::Char(digit));
        let text = screen(app, width, height);
        for row in result_rows(&text) {
            for (number, shown) in numbers(&without_axes(row)) {
                out.push(Drawn {
                    screen: title,
                    text: number,
                    shown,
                    row: format!("{width}x{height} `{row}`"),
                });
            }
        }
    }
    out
}

fn shipped_apps() -> Vec<(&'static str, App)> {
    ["fs-ev", "fs-combustion"]
        .into_iter()
        .map(|name| {
            let path = common::setup_path(&format!("{name}.toml"));
            (name, App::new(setup::load(&path, &[]).unwrap()))
        })
        .collect()
}

#[test]
fn every_number_on_the_analysis_screens_is_in_the_export() {
    for (name, mut app) in shipped_apps() {
        let exported = exported(&app);
        for (w, h) in [(120, 40), (80, 24)] {
            let missing: Vec<String> = drawn(&mut app, w, h)
                .into_iter()
                .filter(|d| !found(d.shown, &exported, sources(d.screen)))
                .map(|d| format!("{}: {} in {}", d.screen, d.text, d.row))
                .collect();
            assert!(missing.is_empty(), "{name}:\n{}", missing.join("\n"));
        }
    }
}

/// The match is strict enough to catch a wrong number: the numbers moved by 1 % and six
/// steps of their last digit are mostly not found (the rest land on another real figure of
/// the same analysis), on every screen and over all of them.
#[test]
fn a_number_moved_by_one_percent_is_not_in_the_export() {
    let (_, mut app) = shipped_apps().remove(0);
    let exported = exported(&app);
    let numbers = drawn(&mut app, 120, 40);
    let (mut all, mut all_caught) = (0, 0);
    for screen in ["Acceleration", "Ride", "Handling", "Tyres", "Limits", "Lap"] {
        let on: Vec<&Drawn> = numbers.iter().filter(|d| d.screen == screen).collect();
        let caught = on
            .iter()
            .filter(|d| {
                let moved = Shown {
                    value: d.shown.value * 1.01 + 6.0 * d.shown.half_step,
                    ..d.shown
                };
                !found(moved, &exported, sources(screen))
            })
            .count();
        assert!(on.len() >= 8, "{screen}: only {} numbers drawn", on.len());
        assert!(
            caught * 3 > on.len(),
            "{screen}: {caught} of {} moved numbers caught",
            on.len()
        );
        (all, all_caught) = (all + on.len(), all_caught + caught);
    }
    assert!(
        all_caught * 10 > all * 6,
        "{all_caught} of {all} moved numbers caught"
    );
}
