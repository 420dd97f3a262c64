//! The Handling screen (portfolio §3): the setup's balance in a header line, a compact editor,
//! one chart (`c`: step steer, steady-state yaw-rate gain against speed, trim on the tyre
//! curves) beside one table (`d`: derivatives, stability and step steer, tangent speed), all for
//! the setup's car, the neutral car and the opposite car at the selected analysis speed (`v`).
//! Everything shown is read from the results; the numbers in the tables are the handling
//! tables' own cells, with their reasons when missing.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

use super::editor::{analysis_layout, unsolved};
use super::plot::{Plot, Series};
use super::text::fit;
use crate::handling::derivatives::DESCRIBE;
use crate::handling::stability::Stability;
use crate::handling::tables::{
    NO_STEADY_STATE, NO_TYRE_CURVE, NOT_FINITE, NOT_OVERSTEER, NOT_SIMULATED, NOT_UNDERSTEER,
};
use crate::handling::{Case, CaseKind, Handling, StepCase};
use crate::table::{Cell, Table};
use crate::tui::app::{App, HandlingView, Screen};
use crate::tui::theme::Theme;

pub struct HandlingScreen<'a> {
    pub app: &'a App,
    pub theme: &'a Theme,
}

/// Wide enough for long row labels and the tables' notes.
fn is_wide(area: Rect) -> bool {
    area.width >= 110 && area.height >= 34
}

/// The step-steer chart runs to this many times the slowest settling time of the trio, so the
/// transient fills the chart rather than its first tenth.
const SHOWN_SETTLING_TIMES: f64 = 3.0;
/// The yaw-rate gain chart stops at this many times the neutral car's largest gain: an
/// oversteering car's gain grows without bound towards V_crit.
const GAIN_CAP: f64 = 2.0;
/// Significant figures in the tables; the tangent speeds differ in the fourth.
const DIGITS: usize = 3;
const TANGENT_DIGITS: usize = 4;
/// Why a chart at the selected speed is empty when the setup has no analysis speed.
const NO_SPEED: &str = "no analysis speed";

impl Widget for HandlingScreen<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let (app, theme) = (self.app, self.theme);
        let [header, rest] = analysis_layout(app, theme, Screen::Handling, area, buf);
        let Some(results) = &app.results else {
            self.message(unsolved(app, "handling analysis"))
                .render(rest, buf);
            return;
        };
        let h = &*results.handling;
        let v = selected_speed(h, app.handling_view.speed);
        self.header(h, v, header.width).render(header, buf);
        if h.trio.is_empty() {
            let why = h.unavailable.as_deref().unwrap_or(NOT_FINITE);
            self.message(format!("No handling analysis: {why}."))
                .render(rest, buf);
            return;
        }
        let wide = is_wide(area);
        let [chart, table] = Layout::horizontal([
            Constraint::Fill(1),
            Constraint::Length(if wide { 64 } else { 44 }),
        ])
        .areas(rest);
        match app.handling_view.chart % HandlingView::CHARTS.len() {
            // A wide terminal has room for the step steer at every analysis speed (up to 3).
            0 if wide && h.speeds_mps.len() > 1 => {
                let speeds = &h.speeds_mps[..h.speeds_mps.len().min(3)];
                let places = Layout::vertical(vec![Constraint::Fill(1); speeds.len()]).split(chart);
                for (place, &speed) in places.iter().zip(speeds) {
                    step_chart(h, Some(speed)).render(theme, *place, buf);
                }
            }
            0 => step_chart(h, v).render(theme, chart, buf),
            1 => gain_chart(h).render(theme, chart, buf),
            _ => trim_chart(h, v).render(theme, chart, buf),
        }
        let which = app.handling_view.table % HandlingView::TABLES.len();
        let layout = Columns::new(table.width, wide, which);
        let lines = match which {
            0 => derivatives_table(h, v, layout, theme),
            1 => stability_table(h, v, layout, theme),
            _ => tangent_table(h, layout, theme),
        };
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .block(self.block(which))
            .render(table, buf);
    }
}

impl HandlingScreen<'_> {
    fn message(&self, text: String) -> Paragraph<'static> {
        Paragraph::new(text)
            .style(self.theme.error())
            .wrap(Wrap { trim: true })
    }

    /// Balance, K, V_char or V_crit, the axle stiffnesses and the selected speed; the less
    /// important parts are left out when the line is too long.
    fn header(&self, h: &Handling, speed: Option<f64>, width: u16) -> Line<'static> {
        let mut parts = match h.setup_case() {
            Some(case) => stability_parts(&case.stability),
            None => vec![(
                0,
                format!(
                    "balance n/a ({})",
                    h.unavailable.as_deref().unwrap_or(NOT_FINITE)
                ),
            )],
        };
        parts.push((2, stiffness_text(h)));
        parts.push((1, speed_text(h, speed)));
        Line::styled(
            fit(
                &join_to_fit(parts, width as usize),
                width as usize,
                self.theme.ellipsis(),
            ),
            self.theme.title(),
        )
    }

    fn block(&self, which: usize) -> Block<'static> {
        let tables = HandlingView::TABLES;
        Block::bordered()
            .border_set(self.theme.border())
            .title(format!(
                " {} (d: {}) ",
                tables[which],
                tables[(which + 1) % tables.len()]
            ))
    }
}

/// The analysis speed `v` has selected, m/s, the index kept in range.
fn selected_speed(h: &Handling, index: usize) -> Option<f64> {
    let n = h.speeds_mps.len();
    (n > 0).then(|| h.speeds_mps[index % n])
}

/// A number as the screen shows it: `DIGITS` significant figures, or why it is missing.
fn number(v: f64) -> String {
    Cell::number(v, NOT_FINITE).display(DIGITS)
}

/// A number and its unit, or why the number is missing.
fn quantity(v: f64, unit: &str) -> String {
    match Cell::number(v, NOT_FINITE) {
        Cell::Number(v) => format!("{} {unit}", number(v)),
        missing => missing.display(DIGITS),
    }
}

/// The header's parts from the setup car's stability, each with its priority (0 always shown).
fn stability_parts(s: &Stability) -> Vec<(u8, String)> {
    let speed = match (s.v_char_mps, s.v_crit_mps) {
        (Some(v), _) => format!("V_char {}", quantity(v, "m/s")),
        (_, Some(v)) => format!("V_crit {}", quantity(v, "m/s")),
        _ => format!("V_char, V_crit n/a ({NOT_UNDERSTEER}, {NOT_OVERSTEER})"),
    };
    vec![
        (0, s.balance.name().to_string()),
        (0, format!("K {}", quantity(s.k_s2_per_m2, "s²/m²"))),
        (3, quantity(s.understeer_gradient_deg_per_g, "deg/g")),
        (0, speed),
    ]
}

/// The axle cornering stiffnesses and where they come from.
fn stiffness_text(h: &Handling) -> String {
    match h.cornering_stiffness_n_per_rad {
        Some([f, r]) => format!(
            "C_f/C_r {}/{} N/rad ({})",
            number(f),
            number(r),
            if h.stiffness_given { "given" } else { "tyres" }
        ),
        None => format!("C_f/C_r n/a ({NOT_FINITE})"),
    }
}

/// The selected speed, and the key to the next one when there is one.
fn speed_text(h: &Handling, speed: Option<f64>) -> String {
    match speed {
        None => NO_SPEED.into(),
        Some(v) if h.speeds_mps.len() < 2 => format!("{} m/s", number(v)),
        Some(v) => format!("{} m/s (v: next)", number(v)),
    }
}

/// The parts joined by " · ", dropping the highest-numbered priority first until they fit.
fn join_to_fit(mut parts: Vec<(u8, String)>, width: usize) -> String {
    loop {
        let texts: Vec<&str> = parts.iter().map(|(_, t)| t.as_str()).collect();
        let text = format!(" {}", texts.join(" · "));
        let drop = parts
            .iter()
            .enumerate()
            .filter(|(_, (priority, _))| *priority > 0)
            .max_by_key(|(_, (priority, _))| *priority)
            .map(|(i, _)| i);
        match drop {
            Some(i) if text.chars().count() > width => {
                parts.remove(i);
            }
            _ => return text,
        }
    }
}

/// A case's place in the trio, for its colour and glyph.
fn case_index(kind: CaseKind) -> usize {
    CaseKind::ALL.iter().position(|k| *k == kind).unwrap_or(0)
}

/// A curve's glyph: the case's initial, upper case for the main curve (linear, or δ) and lower
/// case for the second (tyre curves, or β).
fn glyph(case: usize, main: bool) -> char {
    let initial = ['S', 'N', 'O'][case % 3];
    if main {
        initial
    } else {
        initial.to_ascii_lowercase()
    }
}

fn curve_style(theme: &Theme, case: usize, main: bool) -> Style {
    let style = theme.series(case);
    if main {
        style
    } else {
        style.add_modifier(Modifier::DIM)
    }
}

/// One curve of a chart, owned until it is drawn.
struct Curve {
    case: usize,
    main: bool,
    points: Vec<(f64, f64)>,
}

/// A chart's curves and marks, and what to say when it has nothing to draw.
struct Chart {
    title: String,
    /// Added to the title where it fits.
    more: &'static str,
    x_label: &'static str,
    curves: Vec<Curve>,
    marks: Vec<(f64, String)>,
    empty: String,
}

impl Chart {
    fn render(&self, theme: &Theme, area: Rect, buf: &mut Buffer) {
        let long = format!("{}; {}", self.title, self.more);
        let title = if long.chars().count() + 4 <= area.width as usize {
            long
        } else {
            self.title.clone()
        };
        if self.curves.iter().all(|c| c.points.is_empty()) {
            Paragraph::new(format!("n/a ({})", self.empty))
                .wrap(Wrap { trim: true })
                .block(
                    Block::bordered()
                        .border_set(theme.border())
                        .title(format!(" {title} ")),
                )
                .render(area, buf);
            return;
        }
        let series = self
            .curves
            .iter()
            .map(|c| Series {
                name: "",
                points: &c.points,
                style: curve_style(theme, c.case, c.main),
                glyph: glyph(c.case, c.main),
            })
            .collect();
        Plot {
            title,
            x_label: self.x_label,
            series,
            marks: self.marks.clone(),
            band: Vec::new(),
            theme,
        }
        .render(area, buf);
        self.legend(theme, area, buf);
    }

    /// The cases' glyphs and names on the bottom border, leaving the row above the curves to
    /// the marks' labels.
    fn legend(&self, theme: &Theme, area: Rect, buf: &mut Buffer) {
        if area.height < 3 || area.width < 4 {
            return;
        }
        let mut cases: Vec<usize> = self.curves.iter().map(|c| c.case).collect();
        cases.dedup();
        let mut spans = vec![Span::raw(" ")];
        for case in cases {
            let name = CaseKind::ALL[case % 3].name();
            spans.push(Span::styled(
                format!("{} {name}", glyph(case, true)),
                curve_style(theme, case, true),
            ));
            spans.push(Span::raw("  "));
        }
        spans.pop();
        spans.push(Span::raw(" "));
        let row = Rect {
            x: area.x + 1,
            y: area.bottom() - 1,
            width: area.width - 2,
            height: 1,
        };
        Line::from(spans).render(row, buf);
    }
}

fn step_at(case: &Case, v_mps: f64) -> Option<&StepCase> {
    case.step_steer.iter().find(|s| s.linear.v_mps == v_mps)
}

/// Yaw rate against time after the step steer, closed form (upper case) and on the tyre curves
/// (lower case), the setup car's settling time marked.
fn step_chart(h: &Handling, v: Option<f64>) -> Chart {
    let steps: Vec<(usize, &StepCase)> = h
        .trio
        .iter()
        .filter_map(|c| Some((case_index(c.kind), step_at(c, v?)?)))
        .collect();
    let end = steps
        .iter()
        .filter_map(|(_, s)| s.linear.metrics.settling_time_s)
        .reduce(f64::max)
        .map(|t| SHOWN_SETTLING_TIMES * t);
    let shown = |t: f64| end.is_none_or(|end| t <= end);
    let mut curves = Vec::new();
    let mut marks = Vec::new();
    for (case, step) in &steps {
        let s = &step.linear;
        let points = |r: &[f64]| -> Vec<(f64, f64)> {
            s.t_s
                .iter()
                .zip(r)
                .filter(|(t, _)| shown(**t))
                .map(|(&t, &r)| (t, r))
                .collect()
        };
        curves.push(Curve {
            case: *case,
            main: true,
            points: points(&s.r_closed_form_rad_per_s),
        });
        if let Some(n) = &step.nonlinear {
            curves.push(Curve {
                case: *case,
                main: false,
                points: points(&n.trace.r_rad_per_s),
            });
        }
        if *case == 0
            && let Some(t) = s.metrics.settling_time_s
        {
            marks.push((t, "S settled".to_string()));
        }
    }
    let at = v.map_or_else(|| "no speed".to_string(), |v| format!("{} m/s", number(v)));
    Chart {
        title: format!("r rad/s at {at}; s n o: tyre"),
        more: "upper case closed form, lower case on the tyre curves",
        x_label: "t, s",
        curves,
        marks,
        empty: if v.is_some() { NOT_FINITE } else { NO_SPEED }.into(),
    }
}

/// Steady-state yaw-rate gain r/δ against speed, with V_char and V_crit marked.
fn gain_chart(h: &Handling) -> Chart {
    let cap = h
        .trio
        .iter()
        .find(|c| c.kind == CaseKind::Neutral)
        .and_then(|c| {
            c.responses
                .iter()
                .filter_map(|p| p.yaw_rate_per_s)
                .reduce(f64::max)
        })
        .map(|g| GAIN_CAP * g);
    let below_cap = |g: f64| cap.is_none_or(|cap| g <= cap);
    let mut marks = Vec::new();
    let curves = h
        .trio
        .iter()
        .map(|c| {
            let case = case_index(c.kind);
            let initial = glyph(case, true);
            let s = &c.stability;
            for (speed, name) in [(s.v_char_mps, "V_char"), (s.v_crit_mps, "V_crit")] {
                if let Some(speed) = speed {
                    marks.push((speed, format!("{initial} {name}")));
                }
            }
            let points = c
                .responses
                .iter()
                .filter_map(|p| Some((p.v_mps, p.yaw_rate_per_s.filter(|g| below_cap(*g))?)))
                .collect();
            Curve {
                case,
                main: true,
                points,
            }
        })
        .collect();
    marks.sort_by(|a, b| a.0.total_cmp(&b.0));
    Chart {
        title: "steady r/δ, 1/s".into(),
        more: "cut at twice the neutral car's largest gain",
        x_label: "V, m/s",
        curves,
        marks,
        empty: NO_STEADY_STATE.into(),
    }
}

/// Trim on the tyre curves at the selected speed: steer angle δ (upper case) and sideslip β
/// (lower case) against lateral acceleration, a handling diagram; where each car's trim turns
/// unstable is marked.
fn trim_chart(h: &Handling, v: Option<f64>) -> Chart {
    let mut curves = Vec::new();
    let mut marks = Vec::new();
    for c in &h.trio {
        let case = case_index(c.kind);
        let Some(trim) = c
            .nonlinear
            .as_ref()
            .and_then(|n| n.trims.iter().find(|t| Some(t.v_mps) == v))
        else {
            continue;
        };
        let of = |angle: fn(&crate::handling::nonlinear::TrimPoint) -> f64| -> Vec<(f64, f64)> {
            trim.points
                .iter()
                .map(|p| (p.ay_mps2, angle(p).to_degrees()))
                .collect()
        };
        curves.push(Curve {
            case,
            main: true,
            points: of(|p| p.steer_rad),
        });
        curves.push(Curve {
            case,
            main: false,
            points: of(|p| p.sideslip_rad),
        });
        if let Some(ay) = trim.stability_lost_mps2 {
            marks.push((ay, glyph(case, true).to_string()));
        }
    }
    marks.sort_by(|a, b| a.0.total_cmp(&b.0));
    let at = v.map_or_else(|| "no speed".to_string(), |v| format!("{} m/s", number(v)));
    Chart {
        title: format!("δ SNO, β sno, deg at {at}"),
        more: "┊ where the trim turns unstable",
        x_label: "a_y, m/s²",
        curves,
        marks,
        empty: if h.simulated {
            NO_TYRE_CURVE
        } else {
            NOT_SIMULATED
        }
        .into(),
    }
}

/// The widths of a table whose columns are the trio: a label, then one value per case.
#[derive(Debug, Clone, Copy)]
struct Columns {
    label: usize,
    value: usize,
    wide: bool,
}

impl Columns {
    /// The derivatives have short labels and values, so narrower columns; a wide terminal gets
    /// the tables' own long labels.
    fn new(panel_width: u16, wide: bool, which: usize) -> Columns {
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
struct CaseTable<'a> {
    theme: &'a Theme,
    columns: Columns,
    lines: Vec<Line<'static>>,
    /// (label, case, reason) of each cell shown as a bare "n/a".
    missing: Vec<(String, &'static str, String)>,
}

impl<'a> CaseTable<'a> {
    /// Starts with the heading: `head` over the labels, then the trio's names.
    fn new(theme: &'a Theme, columns: Columns, head: &str, trio: &[Case]) -> CaseTable<'a> {
        let value = columns.value;
        let mut text = format!(
            "{:<w$}",
            fit(head, columns.label, theme.ellipsis()),
            w = columns.label
        );
        for case in trio {
            text += &format!("{:>value$}", case.kind.name());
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

fn table<'h>(h: &'h Handling, id: &str) -> Option<&'h Table> {
    h.tables.iter().find(|t| t.id == id)
}

/// One handling table's row per case (at speed `v` when the table has speeds).
struct CaseRows<'h> {
    table: Option<&'h Table>,
    rows: Vec<(&'static str, Option<&'h Vec<Cell>>)>,
}

impl<'h> CaseRows<'h> {
    fn of(h: &'h Handling, id: &str, v: Option<f64>) -> CaseRows<'h> {
        let table = table(h, id);
        let column = |key: &str| table.and_then(|t| t.columns.iter().position(|c| c.key == key));
        let (case_column, speed_column) = (column("case"), column("v_mps"));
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

    /// A row per `(key, short label)`.
    fn rows(&self, out: &mut CaseTable, keys: &[(&str, &str)], digits: usize) {
        for (key, short) in keys {
            out.row(
                &self.label(key, short, out.columns),
                &self.cells(key),
                digits,
            );
        }
    }
}

fn speed_head(v: Option<f64>) -> String {
    v.map_or_else(|| "no speed".into(), |v| format!("at {} m/s", number(v)))
}

/// The six derivatives with their units (and names and signs when wide), then the axle
/// stiffnesses and the CG position of each car.
fn derivatives_table(
    h: &Handling,
    v: Option<f64>,
    columns: Columns,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let rows = CaseRows::of(h, "handling_derivatives", v);
    let mut out = CaseTable::new(theme, columns, &speed_head(v), &h.trio);
    for d in &DESCRIBE {
        out.row(
            &format!("{} {}", d.symbol, d.unit),
            &rows.cells(d.key),
            DIGITS,
        );
        out.note(&format!("{}; {}", d.name, d.sign));
    }
    out.section("axles and CG");
    for (key, label) in [
        ("cf_n_per_rad", "C_f N/rad"),
        ("cr_n_per_rad", "C_r N/rad"),
        ("a_m", "a m"),
    ] {
        out.row(label, &rows.cells(key), DIGITS);
    }
    out.finish()
}

/// K, understeer gradient, V_char or V_crit, NSP and static margin, then the linear step
/// steer's figures; when wide, V_char and V_crit apart, the step steer on the tyre curves and
/// the nonlinear limit.
fn stability_table(
    h: &Handling,
    v: Option<f64>,
    columns: Columns,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let rows = CaseRows::of(h, "handling_derivatives", v);
    let mut out = CaseTable::new(theme, columns, &speed_head(v), &h.trio);
    out.section("stability");
    rows.rows(
        &mut out,
        &[
            ("k_s2_per_m2", "K s²/m²"),
            ("understeer_gradient_deg_per_g", "US deg/g"),
        ],
        DIGITS,
    );
    if columns.wide {
        rows.rows(
            &mut out,
            &[("v_char_mps", "V_char m/s"), ("v_crit_mps", "V_crit m/s")],
            DIGITS,
        );
    } else {
        let either: Vec<_> = rows
            .cells("v_char_mps")
            .into_iter()
            .zip(rows.cells("v_crit_mps"))
            .map(|((case, v_char), (_, v_crit))| (case, either(v_char, v_crit)))
            .collect();
        out.row("V_ch/cr m/s", &either, DIGITS);
    }
    rows.rows(
        &mut out,
        &[("nsp_fraction", "NSP /l"), ("static_margin", "stat margin")],
        DIGITS,
    );
    out.section("step steer");
    if columns.wide {
        rows.rows(&mut out, &[("form", "form")], DIGITS);
    }
    rows.rows(
        &mut out,
        &[
            ("wn_rad_per_s", "ω_n rad/s"),
            ("zeta", "ζ"),
            ("overshoot_fraction", "overshoot"),
            ("rise_time_s", "rise s"),
            ("settling_time_s", "settling s"),
        ],
        DIGITS,
    );
    if columns.wide {
        rows.rows(
            &mut out,
            &[
                ("r_ss_rad_per_s", "r_ss rad/s"),
                ("nonlinear_r_ss_rad_per_s", ""),
                ("nonlinear_overshoot_fraction", ""),
                ("nonlinear_rise_time_s", ""),
                ("nonlinear_settling_time_s", ""),
            ],
            DIGITS,
        );
        out.section("tyre curves");
        rows.rows(
            &mut out,
            &[
                ("ay_limit_mps2", ""),
                ("limited_by", ""),
                ("stability_lost_mps2", ""),
            ],
            DIGITS,
        );
    }
    out.finish()
}

/// V_char where it exists, else V_crit, else both reasons.
fn either(v_char: Cell, v_crit: Cell) -> Cell {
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
/// differences from the formula (portfolio §3.5, Table 1).
fn tangent_table(h: &Handling, columns: Columns, theme: &Theme) -> Vec<Line<'static>> {
    let rows = CaseRows::of(h, "handling_tangent_speed", None);
    let mut out = CaseTable::new(theme, columns, "case", &h.trio);
    rows.rows(&mut out, &[("a_m", "a m")], DIGITS);
    rows.rows(
        &mut out,
        &[
            ("v_formula_mps", "formula m/s"),
            ("v_sim_linear_mps", "linear m/s"),
        ],
        TANGENT_DIGITS,
    );
    rows.rows(&mut out, &[("linear_difference_pct", "Δ linear %")], DIGITS);
    rows.rows(
        &mut out,
        &[("v_sim_nonlinear_mps", "tyre m/s")],
        TANGENT_DIGITS,
    );
    rows.rows(
        &mut out,
        &[
            ("nonlinear_difference_pct", "Δ tyre %"),
            ("radius_m", "radius m"),
            ("ramp_mps2", "ramp m/s²"),
        ],
        DIGITS,
    );
    out.note(
        "the speed where the CG sideslip β is zero; simulated: a slow speed ramp on a \
         constant radius",
    );
    out.finish()
}
