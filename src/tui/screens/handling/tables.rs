//! The Handling screen's tables, one column per case of the trio.

use ratatui::text::Line;

use super::{DIGITS, number};
use crate::compare::{NONE, same_row};
use crate::handling::derivatives::DESCRIBE;
use crate::handling::keys as k;
use crate::handling::tables::NOT_FINITE;
use crate::handling::{Case, Handling};
use crate::table::{Cell, Table};
use crate::tui::app::App;
use crate::tui::theme::Theme;
use crate::tui::widgets::against::{Digits, table_delta};
use crate::tui::widgets::text::fit;

/// Significant figures of the tangent speeds, which differ in the fourth.
const TANGENT_DIGITS: usize = 4;

/// The widths of a table whose columns are the trio: a label, then one value per case.
#[derive(Debug, Clone, Copy)]
pub(super) struct Columns {
    label: usize,
    value: usize,
    wide: bool,
}

impl Columns {
    /// The derivatives have short labels and values, so narrower columns; a wide terminal gets
    /// the tables' own long labels.
    pub(super) fn new(panel_width: u16, wide: bool, which: usize) -> Columns {
        let inner = panel_width.saturating_sub(2) as usize;
        let value = match (which, wide) {
            (0, _) => 9,
            (_, true) => 11,
            (_, false) => 10,
        };
        Columns {
            label: inner.saturating_sub(3 * value),
            value,
            wide,
        }
    }
}

/// Lines of a table with a column per case, collecting why cells are missing for notes at its
/// foot when "n/a (reason)" does not fit the cell.
pub(super) struct CaseTable<'a> {
    theme: &'a Theme,
    columns: Columns,
    lines: Vec<Line<'static>>,
    /// (label, case, reason) of each cell shown as a bare "n/a".
    missing: Vec<(String, &'static str, String)>,
}

impl<'a> CaseTable<'a> {
    /// Starts with the heading: `head` over the labels, then the trio's names.
    fn new(theme: &'a Theme, columns: Columns, head: &str, trio: &[Case]) -> CaseTable<'a> {
        let names: Vec<&str> = trio.iter().map(|c| c.kind.name()).collect();
        CaseTable::named(theme, columns, head, &names)
    }

    /// Starts with the heading: `head` over the labels, then the columns' `names`.
    fn named(theme: &'a Theme, columns: Columns, head: &str, names: &[&str]) -> CaseTable<'a> {
        let value = columns.value;
        let mut text = format!(
            "{:<w$}",
            fit(head, columns.label, theme.ellipsis()),
            w = columns.label
        );
        for name in names {
            text += &format!("{name:>value$}");
        }
        CaseTable {
            theme,
            columns,
            lines: vec![Line::styled(text, theme.section())],
            missing: Vec::new(),
        }
    }

    /// A section heading, on a wide terminal only.
    fn section(&mut self, text: &str) {
        if self.columns.wide {
            self.lines
                .push(Line::styled(text.to_string(), self.theme.section()));
        }
    }

    /// A dim note under a row, on a wide terminal only.
    fn note(&mut self, text: &str) {
        if self.columns.wide {
            self.dim(text);
        }
    }

    /// Dim text wrapped to the table's width, its lines indented.
    fn dim(&mut self, text: &str) {
        let width = self.columns.label + 3 * self.columns.value;
        let mut line = String::new();
        for word in text.split(' ') {
            if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
                self.lines
                    .push(Line::styled(std::mem::take(&mut line), self.theme.dim()));
            }
            line += if line.is_empty() { "  " } else { " " };
            line += word;
        }
        self.lines.push(Line::styled(line, self.theme.dim()));
    }

    fn row(&mut self, label: &str, cells: &[(&'static str, Cell)], digits: usize) {
        let (width, ellipsis) = (self.columns.label, self.theme.ellipsis());
        let mut text = format!("{:<width$}", fit(label, width.saturating_sub(1), ellipsis));
        for (case, cell) in cells {
            let shown = self.show(label, case, cell, digits);
            text += &format!("{shown:>w$}", w = self.columns.value);
        }
        self.lines.push(Line::raw(text));
    }

    /// A cell cut to its column, keeping one space before it.
    fn show(&mut self, label: &str, case: &'static str, cell: &Cell, digits: usize) -> String {
        let room = self.columns.value - 1;
        let text = cell.display(digits);
        match cell {
            Cell::Missing { missing } if text.chars().count() > room => {
                self.missing
                    .push((label.trim().to_string(), case, missing.clone()));
                "n/a".into()
            }
            _ => fit(&text, room, self.theme.ellipsis()),
        }
    }

    /// The lines, with a note for each missing reason and label (its cases listed).
    fn finish(mut self) -> Vec<Line<'static>> {
        let mut notes: Vec<(String, String, Vec<&str>)> = Vec::new();
        for (label, case, reason) in std::mem::take(&mut self.missing) {
            match notes
                .iter_mut()
                .find(|(l, r, _)| *l == label && *r == reason)
            {
                Some((_, _, cases)) => cases.push(case),
                None => notes.push((label, reason, vec![case])),
            }
        }
        for (label, reason, cases) in notes {
            self.dim(&format!("n/a {label} ({}): {reason}", cases.join(", ")));
        }
        self.lines
    }
}

pub(super) fn table<'h>(h: &'h Handling, id: &str) -> Option<&'h Table> {
    h.tables.iter().find(|t| t.id == id)
}

/// One handling table's row per case (at speed `v` when the table has speeds).
pub(super) struct CaseRows<'h> {
    table: Option<&'h Table>,
    rows: Vec<(&'static str, Option<&'h Vec<Cell>>)>,
}

impl<'h> CaseRows<'h> {
    fn of(h: &'h Handling, id: &str, v: Option<f64>) -> CaseRows<'h> {
        let table = table(h, id);
        let column = |key: &str| table.and_then(|t| t.columns.iter().position(|c| c.key == key));
        let (case_column, speed_column) = (column(k::CASE), column(k::V_MPS));
        let rows = h
            .trio
            .iter()
            .map(|c| {
                let name = c.kind.name();
                let row = table.and_then(|t| {
                    t.rows.iter().find(|row| {
                        let case = case_column.and_then(|i| row.get(i));
                        let speed = speed_column.map(|i| row.get(i));
                        case == Some(&Cell::from(name))
                            && speed.is_none_or(|s| v.is_some_and(|v| s == Some(&Cell::Number(v))))
                    })
                });
                (name, row)
            })
            .collect();
        CaseRows { table, rows }
    }

    /// Each case's cell of column `key`.
    fn cells(&self, key: &str) -> Vec<(&'static str, Cell)> {
        let index = self
            .table
            .and_then(|t| t.columns.iter().position(|c| c.key == key));
        self.rows
            .iter()
            .map(|(case, row)| {
                let cell = row
                    .zip(index)
                    .and_then(|(row, i)| row.get(i).cloned())
                    .unwrap_or(Cell::Missing {
                        missing: NOT_FINITE.into(),
                    });
                (*case, cell)
            })
            .collect()
    }

    /// The setup car's difference in column `key` from the baseline's setup car at the same
    /// speed.
    fn delta(&self, app: &App, key: &str, digits: usize) -> String {
        let setup = self.rows.first().and_then(|(_, row)| *row);
        match self.table.zip(setup) {
            Some((table, row)) => table_delta(
                app,
                table,
                row,
                (self.by(), key),
                Digits::Significant(digits),
            )
            .unwrap_or_default(),
            None => NONE.into(),
        }
    }

    /// The columns that find the baseline's row of a case: the case, and the speed where the
    /// table has one.
    fn by(&self) -> &'static [&'static str] {
        let has_speeds = self
            .table
            .is_some_and(|t| t.columns.iter().any(|c| c.key == k::V_MPS));
        if has_speeds {
            &[k::CASE, k::V_MPS]
        } else {
            &[k::CASE]
        }
    }

    /// Each case's cell of column `key`; with a baseline, the first two cars' and the setup
    /// car's difference from the baseline's in place of the third (none for a word).
    fn cells_against(&self, app: &App, key: &str, digits: usize) -> Vec<(&'static str, Cell)> {
        let mut cells = self.cells(key);
        if app.baseline().is_some() {
            let setup_is_text = matches!(cells.first(), Some((_, Cell::Text(_))));
            cells.truncate(2);
            let delta = if setup_is_text {
                String::new()
            } else {
                self.delta(app, key, digits)
            };
            cells.push((AGAINST, Cell::Text(delta)));
        }
        cells
    }

    /// A row per `(key, short label)`, against the baseline where there is one.
    fn rows_against(&self, app: &App, out: &mut CaseTable, keys: &[(&str, &str)], digits: usize) {
        for (key, short) in keys {
            let label = self.label(key, short, out.columns);
            out.row(&label, &self.cells_against(app, key, digits), digits);
        }
    }

    /// Under the table, why its Δ column is empty: the baseline has no analysis at `v`.
    fn note_missing(&self, app: &App, out: &mut CaseTable, v: Option<f64>) {
        if app.baseline().is_some() && !self.in_baseline(app) {
            out.dim(&format!(
                "Δ (none): the baseline has no analysis {}",
                speed_head(v)
            ));
        }
    }

    /// Whether the baseline has the setup car's row (at the same speed), once it is solved.
    fn in_baseline(&self, app: &App) -> bool {
        let setup = self.rows.first().and_then(|(_, row)| *row);
        let base = app
            .baseline()
            .and_then(|b| b.table(self.table?.id.as_str()));
        match (self.table, setup, base) {
            (Some(table), Some(row), Some(base)) => same_row(base, table, row, self.by()).is_some(),
            _ => app.baseline().is_some_and(|b| b.is_solving()),
        }
    }

    /// The column's own label and unit on a wide terminal, else `short`.
    fn label(&self, key: &str, short: &str, columns: Columns) -> String {
        let column = self
            .table
            .and_then(|t| t.columns.iter().find(|c| c.key == key));
        match column {
            Some(c) if columns.wide => match c.unit.as_str() {
                "" | "-" => c.label.clone(),
                unit => format!("{}, {unit}", c.label),
            },
            _ => short.to_string(),
        }
    }
}

/// The third column's name with a baseline: the setup car's difference from the baseline's.
const AGAINST: &str = "Δ setup";

/// A table of the three cars, or with a baseline of the first two and the setup car's
/// difference from the baseline's (see [`CaseRows::cells_against`]).
fn case_table<'a>(
    app: &App,
    h: &Handling,
    theme: &'a Theme,
    columns: Columns,
    head: &str,
) -> CaseTable<'a> {
    if app.baseline().is_some() {
        let mut names: Vec<&str> = h.trio.iter().map(|c| c.kind.name()).collect();
        names.truncate(2);
        names.push(AGAINST);
        CaseTable::named(theme, columns, head, &names)
    } else {
        CaseTable::new(theme, columns, head, &h.trio)
    }
}

pub(super) fn speed_head(v: Option<f64>) -> String {
    v.map_or_else(|| "no speed".into(), |v| format!("at {} m/s", number(v)))
}

/// The six derivatives with their units (and names and signs when wide), then the axle
/// stiffnesses and the CG position of each car. With a baseline, the setup car's difference
/// from the baseline's takes the place of the opposite car.
pub(super) fn derivatives_table(
    app: &App,
    h: &Handling,
    v: Option<f64>,
    columns: Columns,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let rows = CaseRows::of(h, k::DERIVATIVES_TABLE, v);
    let mut out = case_table(app, h, theme, columns, &speed_head(v));
    for d in &DESCRIBE {
        let cells = rows.cells_against(app, d.key, DIGITS);
        out.row(&format!("{} {}", d.symbol, d.unit), &cells, DIGITS);
        out.note(&format!("{}; {}", d.name, d.sign));
    }
    out.section("axles and CG");
    for (key, label) in [
        (k::CF_N_PER_RAD, "C_f N/rad"),
        (k::CR_N_PER_RAD, "C_r N/rad"),
        (k::A_M, "a m"),
    ] {
        out.row(label, &rows.cells_against(app, key, DIGITS), DIGITS);
    }
    rows.note_missing(app, &mut out, v);
    out.finish()
}

/// K, understeer gradient, V_char or V_crit, NSP and static margin, then the linear step
/// steer's figures; when wide, V_char and V_crit apart, the step steer on the tyre curves and
/// the nonlinear limit.
pub(super) fn stability_table(
    app: &App,
    h: &Handling,
    v: Option<f64>,
    columns: Columns,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let rows = CaseRows::of(h, k::DERIVATIVES_TABLE, v);
    let mut out = case_table(app, h, theme, columns, &speed_head(v));
    out.section("stability");
    rows.rows_against(
        app,
        &mut out,
        &[
            (k::K_S2_PER_M2, "K s²/m²"),
            (k::UNDERSTEER_GRADIENT_DEG_PER_G, "US deg/g"),
        ],
        DIGITS,
    );
    if columns.wide {
        rows.rows_against(
            app,
            &mut out,
            &[(k::V_CHAR_MPS, "V_char m/s"), (k::V_CRIT_MPS, "V_crit m/s")],
            DIGITS,
        );
    } else {
        // With a baseline, the Δ of the one the setup car has.
        let setup_has_v_char = matches!(
            rows.cells(k::V_CHAR_MPS).first(),
            Some((_, Cell::Number(_)))
        );
        let against = if setup_has_v_char {
            k::V_CHAR_MPS
        } else {
            k::V_CRIT_MPS
        };
        let either: Vec<_> = rows
            .cells_against(app, k::V_CHAR_MPS, DIGITS)
            .into_iter()
            .zip(rows.cells_against(app, k::V_CRIT_MPS, DIGITS))
            .zip(rows.cells_against(app, against, DIGITS))
            .map(|(((case, v_char), (_, v_crit)), (_, delta))| match case {
                AGAINST => (case, delta),
                _ => (case, either(v_char, v_crit)),
            })
            .collect();
        out.row("V_ch/cr m/s", &either, DIGITS);
    }
    rows.rows_against(
        app,
        &mut out,
        &[
            (k::NSP_FRACTION, "NSP /l"),
            (k::STATIC_MARGIN, "stat margin"),
        ],
        DIGITS,
    );
    out.section("step steer");
    if columns.wide {
        rows.rows_against(app, &mut out, &[(k::FORM, "form")], DIGITS);
    }
    rows.rows_against(
        app,
        &mut out,
        &[
            (k::WN_RAD_PER_S, "ω_n rad/s"),
            (k::ZETA, "ζ"),
            (k::OVERSHOOT_FRACTION, "overshoot"),
            (k::RISE_TIME_S, "rise s"),
            (k::SETTLING_TIME_S, "settling s"),
        ],
        DIGITS,
    );
    if columns.wide {
        rows.rows_against(
            app,
            &mut out,
            &[
                (k::R_SS_RAD_PER_S, "r_ss rad/s"),
                (k::NONLINEAR_R_SS_RAD_PER_S, ""),
                (k::NONLINEAR_OVERSHOOT_FRACTION, ""),
                (k::NONLINEAR_RISE_TIME_S, ""),
                (k::NONLINEAR_SETTLING_TIME_S, ""),
            ],
            DIGITS,
        );
        out.section("tyre curves");
        rows.rows_against(
            app,
            &mut out,
            &[
                (k::AY_LIMIT_MPS2, ""),
                (k::LIMITED_BY, ""),
                (k::STABILITY_LOST_MPS2, ""),
            ],
            DIGITS,
        );
    }
    rows.note_missing(app, &mut out, v);
    out.finish()
}

/// V_char where it exists, else V_crit, else both reasons.
pub(super) fn either(v_char: Cell, v_crit: Cell) -> Cell {
    match (&v_char, &v_crit) {
        (Cell::Number(_), _) => v_char,
        (_, Cell::Number(_)) => v_crit,
        (Cell::Missing { missing: a }, Cell::Missing { missing: b }) => Cell::Missing {
            missing: format!("{a}, {b}"),
        },
        _ => v_char,
    }
}

/// Tangent speed per case: the formula, the simulated linear and tyre-curve cars and their
/// differences from the formula (portfolio §3.5, Table 1). With a baseline, the setup car's
/// difference from the baseline's takes the place of the opposite car.
pub(super) fn tangent_table(
    app: &App,
    h: &Handling,
    columns: Columns,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let rows = CaseRows::of(h, k::TANGENT_SPEED_TABLE, None);
    let mut out = case_table(app, h, theme, columns, "case");
    rows.rows_against(app, &mut out, &[(k::A_M, "a m")], DIGITS);
    rows.rows_against(
        app,
        &mut out,
        &[
            (k::V_FORMULA_MPS, "formula m/s"),
            (k::V_SIM_LINEAR_MPS, "linear m/s"),
        ],
        TANGENT_DIGITS,
    );
    rows.rows_against(
        app,
        &mut out,
        &[(k::LINEAR_DIFFERENCE_PCT, "Δ linear %")],
        DIGITS,
    );
    rows.rows_against(
        app,
        &mut out,
        &[(k::V_SIM_NONLINEAR_MPS, "tyre m/s")],
        TANGENT_DIGITS,
    );
    rows.rows_against(
        app,
        &mut out,
        &[
            (k::NONLINEAR_DIFFERENCE_PCT, "Δ tyre %"),
            (k::RADIUS_M, "radius m"),
            (k::RAMP_MPS2, "ramp m/s²"),
        ],
        DIGITS,
    );
    out.note(
        "the speed where the CG sideslip β is zero; simulated: a slow speed ramp on a \
         constant radius",
    );
    out.finish()
}
