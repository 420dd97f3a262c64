//! The Lap screen's tables: the events and their points (`events`, `events_energy`), what a
//! step of each key is worth in event time and in points (`events_sensitivity`), and the
//! selected lap's sectors and corners (`lap_sectors`, `lap_corners`). A missing cell shows
//! `n/a` and its reason is said under the table, once.

use ratatui::layout::Rect;
use ratatui::text::Line;

use super::screen::EDITOR;
use super::{points_total, reader};
use crate::compare::NONE;
use crate::events::EventsSensitivity;
use crate::events::keys as event_key;
use crate::events::sensitivity::EVENTS;
use crate::lap::keys as lap_key;
use crate::solve::Results;
use crate::table::{Cell, QUANTITY, Rows, Table, UNIT};
use crate::text::short_number;
use crate::tui::app::App;
use crate::tui::theme::Theme;
use crate::tui::widgets::against::{self, Digits, in_few_letters, table_delta};
use crate::tui::widgets::text::fit;

/// Significant figures of times and points.
const DIGITS: usize = 4;
/// Shown while the sensitivity table is still being solved.
pub(super) const SOLVING: &str = "sensitivity: solving…";

/// The lines of one table: cells right-aligned in their columns, the first left-aligned,
/// each missing cell `n/a` with its reason kept for the notes under the table.
struct Grid<'t> {
    widths: Vec<usize>,
    notes: Vec<String>,
    theme: &'t Theme,
}

impl<'t> Grid<'t> {
    fn new(widths: &[usize], theme: &'t Theme) -> Grid<'t> {
        Grid {
            widths: widths.to_vec(),
            notes: Vec::new(),
            theme,
        }
    }

    /// A cell's text: a number with `digits` significant figures, `n/a` for a missing one.
    fn text(&mut self, cell: &Cell, digits: usize) -> String {
        match cell {
            Cell::Missing { missing } => {
                if !self.notes.contains(missing) {
                    self.notes.push(missing.clone());
                }
                "n/a".to_string()
            }
            other => other.display(digits),
        }
    }

    fn line(&self, texts: &[String]) -> String {
        let ellipsis = self.theme.ellipsis();
        texts
            .iter()
            .zip(&self.widths)
            .enumerate()
            .map(|(i, (t, w))| {
                // The first column keeps a space after it, the others one before them.
                let t = fit(t, w.saturating_sub(usize::from(i != 1)), ellipsis);
                if i == 0 {
                    format!("{t:<w$}")
                } else {
                    format!("{t:>w$}")
                }
            })
            .collect()
    }

    fn header(&self, texts: &[&str]) -> Line<'static> {
        let texts: Vec<String> = texts.iter().map(|t| (*t).to_string()).collect();
        Line::styled(self.line(&texts), self.theme.section())
    }

    fn row(&self, texts: &[String]) -> Line<'static> {
        Line::raw(self.line(texts))
    }

    /// The reasons of the missing cells shown, one line each (wrapped by the panel).
    fn notes(&self) -> Vec<Line<'static>> {
        self.notes
            .iter()
            .map(|why| Line::styled(format!("n/a: {why}"), self.theme.dim()))
            .collect()
    }
}

/// Text with the non-ASCII signs of this screen spelt in ASCII under `--ascii`.
fn plain(text: &str, theme: &Theme) -> String {
    if theme.ascii {
        text.replace('Δ', "d").replace('·', ".").replace('…', "...")
    } else {
        text.to_string()
    }
}

/// Each event's time, its reference T_min (and on a wide panel T_max and the event's
/// maximum), its points and the points lost to T_min, the points total, and the endurance's
/// laps and energy. With a baseline, the differences of the times and the points from the
/// baseline's take the places of T_max and the points lost (narrow: of T_min too).
pub(super) fn events_and_points(
    app: &App,
    results: &Results,
    wide: bool,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let events = &results.events;
    let rows = reader(&events.tables, event_key::EVENTS_TABLE);
    let against = app.baseline().is_some();
    // (heading, column key, width, whether the column is the difference from the baseline)
    let columns: &[(&str, &str, usize, bool)] = match (wide, against) {
        (true, false) => &[
            ("event", "", 13, false),
            ("time s", event_key::TIME_S, 8, false),
            ("T_min s", event_key::T_MIN_S, 8, false),
            ("T_max s", event_key::T_MAX_S, 8, false),
            ("points", event_key::POINTS, 8, false),
            ("of", event_key::MAX_POINTS, 7, false),
            ("lost", event_key::POINTS_LOST, 8, false),
        ],
        (true, true) => &[
            ("event", "", 13, false),
            ("time s", event_key::TIME_S, 8, false),
            ("Δ s", event_key::TIME_S, 8, true),
            ("T_min s", event_key::T_MIN_S, 8, false),
            ("points", event_key::POINTS, 8, false),
            ("of", event_key::MAX_POINTS, 7, false),
            ("Δ pts", event_key::POINTS, 8, true),
        ],
        (false, false) => &[
            ("event", "", 13, false),
            ("time s", event_key::TIME_S, 8, false),
            ("T_min s", event_key::T_MIN_S, 8, false),
            ("points", event_key::POINTS, 8, false),
            ("lost", event_key::POINTS_LOST, 8, false),
        ],
        (false, true) => &[
            ("event", "", 13, false),
            ("time s", event_key::TIME_S, 8, false),
            ("Δ s", event_key::TIME_S, 8, true),
            ("points", event_key::POINTS, 8, false),
            ("Δ pts", event_key::POINTS, 8, true),
        ],
    };
    let widths: Vec<usize> = columns.iter().map(|c| c.2).collect();
    let mut grid = Grid::new(&widths, theme);
    let headings: Vec<String> = columns.iter().map(|c| plain(c.0, theme)).collect();
    let mut lines = vec![grid.header(&headings.iter().map(String::as_str).collect::<Vec<_>>())];
    for event in EVENTS {
        let mut texts = vec![event.to_string()];
        for (_, key, _, delta) in &columns[1..] {
            let text = match (delta, rows.table, rows.find(&[(event_key::EVENT, event)])) {
                (true, Some(table), Some(row)) => table_delta(
                    app,
                    table,
                    row,
                    (&[event_key::EVENT], key),
                    Digits::Significant(DIGITS),
                )
                .unwrap_or_default(),
                (true, ..) => NONE.into(),
                (false, ..) => {
                    let cell = rows.lookup(&[(event_key::EVENT, event)], key);
                    grid.text(&cell, DIGITS)
                }
            };
            texts.push(text);
        }
        lines.push(grid.row(&texts));
    }
    let mut total = vec!["total".to_string()];
    total.extend(
        columns[1..]
            .iter()
            .map(|(_, key, _, delta)| match (*key, delta) {
                (event_key::POINTS, false) => points_total(results).display(DIGITS),
                (event_key::POINTS, true) => points_delta(app),
                _ => String::new(),
            }),
    );
    lines.push(Line::styled(grid.line(&total), theme.title()));
    if !against {
        lines.push(Line::styled(
            "lost: the points lost to T_min".to_string(),
            theme.dim(),
        ));
    }
    let energy = reader(&events.tables, event_key::ENERGY_TABLE);
    let of = |key: &str| energy.lookup(&[(event_key::PART, event_key::ENDURANCE)], key);
    let drawn = if events.settings.is_electric() {
        format!("{} kWh net", grid.text(&of(event_key::NET_KWH), 3))
    } else {
        format!("{} l of fuel", grid.text(&of(event_key::FUEL_L), 3))
    };
    lines.push(Line::raw(format!(
        "endurance {} laps, {} m: {drawn}",
        grid.text(&of(event_key::LAPS), 0),
        grid.text(&of(event_key::DISTANCE_M), 4),
    )));
    lines.extend(grid.notes());
    lines
}

/// The points total's difference from the baseline's, as the header's line has it.
fn points_delta(app: &App) -> String {
    let figure = app.against("events.points_total");
    match figure.and_then(|f| Some((f.delta()?, f.other?))) {
        Some((d, total)) => against::signed(d, total, Digits::Significant(DIGITS)),
        None => NONE.into(),
    }
}

/// The parameters of the sensitivity table in its order, each with its short label (the
/// editors' where the key is in one).
fn parameters(rows: Rows) -> Vec<(String, String)> {
    let mut keys: Vec<(String, String)> = Vec::new();
    for row in rows.all() {
        let Cell::Text(key) = rows.cell(row, event_key::PARAMETER) else {
            continue;
        };
        if keys.iter().any(|(k, _)| *k == key) {
            continue;
        }
        let label = EDITOR
            .iter()
            .find(|i| i.key == key)
            .map_or_else(|| rows.cell(row, QUANTITY).display(0), |i| i.label.into());
        keys.push((key, label));
    }
    keys
}

/// The timed events' columns of the sensitivity tables.
const TIMED: [(&str, &str); 4] = [
    ("accel", event_key::ACCELERATION),
    ("skid", event_key::SKIDPAD),
    ("autox", event_key::AUTOCROSS),
    ("endur", event_key::ENDURANCE),
];

/// Said in place of the table while the sensitivity is being solved.
fn solving(theme: &Theme) -> Vec<Line<'static>> {
    vec![
        Line::styled(plain(SOLVING, theme), theme.title()),
        Line::raw("(nine whole re-solves; the rest of the screen is current)"),
    ]
}

/// A change with its sign at `decimals` decimals; one that rounds to nothing is `0`.
fn signed(v: f64, decimals: usize) -> String {
    let text = format!("{v:+.decimals$}");
    if text[1..].chars().all(|c| c == '0' || c == '.') {
        "0".to_string()
    } else {
        text
    }
}

/// A change of time in ms: tenths below 100 ms, whole ms above (a timed FS run is given to
/// the ms).
fn signed_ms(dt_s: f64) -> String {
    let ms = dt_s * 1000.0;
    signed(ms, if ms.abs() < 100.0 { 1 } else { 0 })
}

/// Per key: the step and each timed event's change of time over it, in ms.
pub(super) fn sensitivity_time(
    sensitivity: Option<&EventsSensitivity>,
    width: u16,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let Some(sensitivity) = sensitivity else {
        return solving(theme);
    };
    let rows = reader(&sensitivity.tables, event_key::SENSITIVITY_TABLE);
    let value = 6;
    let step = 11;
    let label = (width as usize)
        .saturating_sub(step + 4 * value)
        .clamp(8, 14);
    let mut widths = vec![label, step];
    widths.extend([value; 4]);
    let mut grid = Grid::new(&widths, theme);
    let mut header = vec![plain("Δt, ms", theme), "per step".to_string()];
    header.extend(TIMED.iter().map(|(short, _)| (*short).to_string()));
    let mut lines = vec![Line::styled(grid.line(&header), theme.section())];
    for (key, name) in parameters(rows) {
        let of = |event: &str, column: &str| {
            rows.lookup(
                &[(event_key::PARAMETER, &key), (event_key::EVENT, event)],
                column,
            )
        };
        let step = match (
            of(event_key::TOTAL, event_key::STEP),
            of(event_key::TOTAL, UNIT),
        ) {
            (Cell::Number(s), Cell::Text(unit)) if unit == "-" => short_number(s),
            (Cell::Number(s), Cell::Text(unit)) => {
                plain(&format!("{} {unit}", short_number(s)), theme)
            }
            (other, _) => grid.text(&other, 3),
        };
        let mut texts = vec![name, step];
        for (_, event) in TIMED {
            texts.push(match of(event, event_key::DT_S_PER_STEP) {
                Cell::Number(dt) => signed_ms(dt),
                missing => grid.text(&missing, 3),
            });
        }
        lines.push(grid.row(&texts));
    }
    lines.extend(grid.notes());
    lines
}

/// Per key: each event's change of points over its step, and the total's.
pub(super) fn sensitivity_points(
    sensitivity: Option<&EventsSensitivity>,
    width: u16,
    wide: bool,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let Some(sensitivity) = sensitivity else {
        return solving(theme);
    };
    let rows = reader(&sensitivity.tables, event_key::SENSITIVITY_TABLE);
    let mut columns: Vec<(&str, &str)> = TIMED.to_vec();
    if wide {
        columns.push(("effic", event_key::EFFICIENCY));
    }
    columns.push(("total", event_key::TOTAL));
    let value = 7;
    let label = (width as usize)
        .saturating_sub(value * columns.len())
        .clamp(8, 14);
    let mut widths = vec![label];
    widths.extend(std::iter::repeat_n(value, columns.len()));
    let mut grid = Grid::new(&widths, theme);
    let mut header = vec![plain("Δpoints", theme)];
    header.extend(columns.iter().map(|(short, _)| (*short).to_string()));
    let mut lines = vec![Line::styled(grid.line(&header), theme.section())];
    for (key, name) in parameters(rows) {
        let mut texts = vec![name];
        for (_, event) in &columns {
            let cell = rows.lookup(
                &[(event_key::PARAMETER, &key), (event_key::EVENT, event)],
                event_key::DPOINTS_PER_STEP,
            );
            texts.push(match cell {
                Cell::Number(dp) => signed(dp, 2),
                missing => grid.text(&missing, 3),
            });
        }
        lines.push(grid.row(&texts));
    }
    if !wide {
        lines.push(Line::styled(
            "total: with the efficiency's".to_string(),
            theme.dim(),
        ));
    }
    lines.extend(grid.notes());
    lines
}

/// A column of a table drawn from its rows: its heading, its column key, its width and
/// whether it is the difference from the baseline's row.
type Column = (&'static str, &'static str, usize, bool);

/// The baseline's lap table of the same id is another track's (its title names the track):
/// its rows are other sectors and corners.
fn on_another_track(app: &App, table: &Table) -> bool {
    app.baseline()
        .and_then(|b| b.table(&table.id))
        .is_some_and(|base| base.title != table.title)
}

/// The texts of `row`'s `columns`, a difference read against the baseline's row with the same
/// cells in the `by` columns of its table of the same title (of the same track: `(none)`
/// where the baseline's lap is on another).
fn texts(
    app: &App,
    grid: &mut Grid,
    rows: Rows,
    row: &[Cell],
    (columns, by): (&[Column], &[&str]),
    digits: usize,
) -> Vec<String> {
    let same_lap = rows.table.is_some_and(|t| !on_another_track(app, t));
    columns
        .iter()
        .map(|&(_, key, width, delta)| {
            let text = match (delta, rows.table) {
                (true, Some(_)) if !same_lap => NONE.into(),
                (true, Some(table)) => {
                    table_delta(app, table, row, (by, key), Digits::Significant(digits))
                        .unwrap_or_default()
                }
                (true, None) => NONE.into(),
                (false, _) => return grid.text(&rows.cell(row, key), digits),
            };
            // A narrow difference column says it in fewer letters.
            if width < 7 {
                in_few_letters(text)
            } else {
                text
            }
        })
        .collect()
}

/// The sectors' times, then the corners that fit (direction, slowest point, tightest radius,
/// slowest speed, time) and how many more the CSV holds. With a baseline, each sector's and
/// each corner's time and each corner's slowest speed have their difference from the
/// baseline's same sector or corner beside them (the tightest radius, the track's, makes room).
pub(super) fn sectors_and_corners(
    app: &App,
    results: &Results,
    area: Rect,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let against = app.baseline().is_some();
    let tables = &results.laps.tables;
    let width = area.width.saturating_sub(2) as usize;
    let sector_columns: &[Column] = if against {
        &[
            ("sector", lap_key::SECTOR, 0, false),
            ("from m", lap_key::START_M, 8, false),
            ("to m", lap_key::END_M, 8, false),
            ("time s", lap_key::TIME_S, 8, false),
            ("Δ s", lap_key::TIME_S, 8, true),
        ]
    } else {
        &[
            ("sector", lap_key::SECTOR, 0, false),
            ("from m", lap_key::START_M, 8, false),
            ("to m", lap_key::END_M, 8, false),
            ("time s", lap_key::TIME_S, 8, false),
        ]
    };
    let corner_columns: &[Column] = if against {
        &[
            ("corner", lap_key::CORNER, 0, false),
            ("turn", lap_key::DIRECTION, 6, false),
            ("apex m", lap_key::APEX_M, 7, false),
            ("v m/s", lap_key::MIN_SPEED_MPS, 6, false),
            ("Δ v", lap_key::MIN_SPEED_MPS, 6, true),
            ("time s", lap_key::TIME_S, 7, false),
            ("Δ s", lap_key::TIME_S, 7, true),
        ]
    } else {
        &[
            ("corner", lap_key::CORNER, 0, false),
            ("turn", lap_key::DIRECTION, 6, false),
            ("apex m", lap_key::APEX_M, 8, false),
            ("R min m", lap_key::MIN_RADIUS_M, 8, false),
            ("v m/s", lap_key::MIN_SPEED_MPS, 8, false),
            ("time s", lap_key::TIME_S, 8, false),
        ]
    };
    // The first column takes what the others leave, and at least six.
    let widths = |columns: &[Column]| -> Vec<usize> {
        let rest: usize = columns[1..].iter().map(|c| c.2).sum();
        std::iter::once(width.saturating_sub(rest).max(6))
            .chain(columns[1..].iter().map(|c| c.2))
            .collect()
    };
    let headings =
        |columns: &[Column]| -> Vec<String> { columns.iter().map(|c| plain(c.0, theme)).collect() };
    let sectors = reader(tables, lap_key::SECTORS_TABLE);
    let mut grid = Grid::new(&widths(sector_columns), theme);
    let mut lines = vec![Line::styled(
        grid.line(&headings(sector_columns)),
        theme.section(),
    )];
    for row in sectors.all() {
        let texts = texts(
            app,
            &mut grid,
            sectors,
            row,
            (sector_columns, &[lap_key::SECTOR]),
            DIGITS,
        );
        lines.push(grid.row(&texts));
    }
    let corners = reader(tables, lap_key::CORNERS_TABLE);
    let mut corner_grid = Grid::new(&widths(corner_columns), theme);
    lines.push(Line::styled(
        corner_grid.line(&headings(corner_columns)),
        theme.section(),
    ));
    let tables = [sectors.table, corners.table];
    let other_track = tables.iter().flatten().any(|t| on_another_track(app, t));
    let notes = 1 + usize::from(other_track);
    let room = (area.height.saturating_sub(2) as usize).saturating_sub(lines.len() + notes);
    let all = corners.all();
    for row in all.iter().take(room) {
        let texts = texts(
            app,
            &mut corner_grid,
            corners,
            row,
            (corner_columns, &[lap_key::CORNER]),
            3,
        );
        lines.push(corner_grid.row(&texts));
    }
    if all.len() > room {
        lines.push(Line::styled(
            format!("{} more in lap_corners.csv (e: export)", all.len() - room),
            theme.dim(),
        ));
    }
    if other_track {
        lines.push(Line::styled(
            "Δ (none): the baseline's lap is on another track".to_string(),
            theme.dim(),
        ));
    }
    lines.extend(grid.notes());
    lines.extend(corner_grid.notes());
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Until the sensitivity is solved both of its views say so, in ASCII too.
    #[test]
    fn a_sensitivity_being_solved_says_so() {
        for (ascii, said) in [(false, SOLVING), (true, "sensitivity: solving...")] {
            let theme = Theme {
                color: false,
                ascii,
            };
            for lines in [
                sensitivity_time(None, 47, &theme),
                sensitivity_points(None, 47, false, &theme),
                sensitivity_points(None, 60, true, &theme),
            ] {
                assert_eq!(lines[0].to_string(), said);
            }
        }
    }

    #[test]
    fn changes_are_signed_and_a_change_that_rounds_away_is_zero() {
        assert_eq!(signed(0.3849, 2), "+0.38");
        assert_eq!(signed(-2.27e-13, 2), "0");
        assert_eq!(signed_ms(0.00316), "+3.2");
        assert_eq!(signed_ms(-4.932), "-4932");
        assert_eq!(signed_ms(0.0), "0");
    }
}
