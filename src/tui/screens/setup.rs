//! The Setup screen: every field grouped by table, beside the derived quantities.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

use crate::compare::{ChangedKey, changed_keys};
use crate::report::DIGITS;
use crate::setup::{Kind, fields};
use crate::table::{Cell, KEY, VALUE};
use crate::tui::app::App;
use crate::tui::screens::{Fields, Screen};
use crate::tui::theme::Theme;

use crate::solve::{Analysis, Focus, Needs, Part};
use crate::tui::widgets::against::{
    self,
    Digits::{Decimals, Significant},
    Shown, also, shown, table_delta,
};
use crate::tui::widgets::editor::{field_line, value_text};
use crate::tui::widgets::text::fit;

/// The Setup screen: it shows every field, so it has no view of its own and no keys beyond
/// the field keys.
pub struct SetupScreen;

impl Screen for SetupScreen {
    fn title(&self) -> &'static str {
        "Setup"
    }

    /// The derived quantities (always solved); with a baseline, the figures its line
    /// compares: the points and the lap (the laps and the events scored with them), the
    /// acceleration event, the skidpad (the limits) and the ride's cost.
    fn focus(&self, baseline: bool) -> Focus {
        const AGAINST: Focus = Focus::on(
            Needs::of(&[Analysis::Accel, Analysis::Ride, Analysis::Limits]),
            &[Part::Laps],
        );
        if baseline { AGAINST } else { Focus::DERIVED }
    }

    fn fields(&self) -> Fields {
        Fields::All
    }

    fn headlines(&self) -> &'static [Shown] {
        AGAINST
    }

    fn render(&self, app: &App, theme: &Theme, area: Rect, buf: &mut Buffer) {
        Page { app, theme }.render(area, buf);
    }
}

/// The Setup screen drawn for one frame.
struct Page<'a> {
    app: &'a App,
    theme: &'a Theme,
}

/// One line of the field list.
enum Row {
    Section(&'static str),
    Field(usize),
}

const VALUE_WIDTH: usize = 9;
const UNIT_WIDTH: usize = 8;
/// The fewest letters of a label kept beside the baseline's value.
const MIN_LABEL: usize = 6;
/// The fewest letters of a derived quantity's label kept beside the Δ columns.
const MIN_DERIVED_LABEL: usize = 14;
/// The width from which the derived quantities have their Δ columns against a baseline.
const WIDE_AGAINST: u16 = 110;

/// The figures the Setup screen compares with the baseline's: a setup's scores, the most
/// telling first (the Setup screen has no header of its own: the first three stand for it).
const AGAINST: &[Shown] = &[
    shown("events.points_total", "points", Significant(4)),
    shown("lap.time_s", "lap", Significant(4)),
    shown("accel.t_75m_event_s", "FS event", Decimals(3)),
    also("limits.skidpad.time_s", "skidpad", Significant(4)),
    also("ride.baseline.cost", "J setup", Decimals(4)),
];

impl Widget for Page<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let changed = self
            .app
            .baseline()
            .map(|b| changed_keys(&b.setup, &self.app.setup));
        let note = changed.as_ref().map(|c| match c.len() {
            0 => "no key differs".to_string(),
            1 => "1 key differs (≠)".to_string(),
            n => format!("{n} keys differ (≠)"),
        });
        let against = against::line(self.app, self.theme, AGAINST, note.as_deref(), area.width);
        let [header, area] = Layout::vertical([
            Constraint::Length(u16::from(against.is_some())),
            Constraint::Min(0),
        ])
        .areas(area);
        if let Some(line) = against {
            line.render(header, buf);
        }
        // With a baseline and room for the derived quantities' Δ columns, the panels share
        // the width evenly.
        let left = if changed.is_some() && area.width >= WIDE_AGAINST {
            50
        } else {
            54
        };
        let [left, right] = Layout::horizontal([
            Constraint::Percentage(left),
            Constraint::Percentage(100 - left),
        ])
        .areas(area);
        self.render_fields(left, changed.as_deref().unwrap_or_default(), buf);
        self.render_derived(right, buf);
    }
}

impl Page<'_> {
    /// The fields, each that differs from the baseline (`changed`) marked with its baseline
    /// value.
    fn render_fields(&self, area: Rect, changed: &[ChangedKey], buf: &mut Buffer) {
        let (app, theme) = (self.app, self.theme);
        let block = Block::bordered()
            .border_set(theme.border())
            .title(" Setup ");
        let inner = block.inner(area);
        block.render(area, buf);

        let mut rows = Vec::new();
        for (i, f) in fields().iter().enumerate() {
            if i == 0 || fields()[i - 1].section() != f.section() {
                rows.push(Row::Section(f.section()));
            }
            rows.push(Row::Field(i));
        }
        let selected_row = rows
            .iter()
            .position(|r| matches!(r, Row::Field(i) if *i == app.selected))
            .unwrap_or(0);
        let height = inner.height as usize;
        let offset = selected_row
            .saturating_sub(height / 2)
            .min(rows.len().saturating_sub(height));

        let width = inner.width as usize;
        let label_width = width.saturating_sub(4 + VALUE_WIDTH + 1 + UNIT_WIDTH);
        let lines: Vec<Line> = rows
            .iter()
            .skip(offset)
            .take(height)
            .map(|row| match row {
                Row::Section(s) => Line::styled(format!("[{s}]"), theme.section()),
                Row::Field(i) => {
                    let base = changed.iter().find(|c| c.key == fields()[*i].key);
                    self.field_line(*i, label_width, base.map(|c| c.base.as_str()))
                }
            })
            .collect();
        Paragraph::new(lines).render(inner, buf);
    }

    /// `!*  label   value unit`; text and paths use the label's spare room for the value. A
    /// value that differs from the baseline's (`base`) is marked `≠` and has the baseline's
    /// value before it, `base →`, in the label's room (a text's only in the field info line
    /// when it would not leave a word of the label).
    fn field_line(&self, index: usize, label_width: usize, base: Option<&str>) -> Line<'static> {
        let (app, theme) = (self.app, self.theme);
        let f = &fields()[index];
        let selected = index == app.selected;
        let is_text = matches!(f.kind, Kind::Text { .. } | Kind::Path { .. });
        let (label_width, value_width) = if is_text {
            let used = f.label.chars().count().min(label_width);
            (used, label_width + VALUE_WIDTH + UNIT_WIDTH - used)
        } else {
            (label_width, VALUE_WIDTH)
        };
        let value = value_text(app, theme, f, selected, value_width);
        let unit = if f.unit == "-" { "" } else { f.unit };
        let mark = if base.is_some() { "≠" } else { " " };
        // The baseline's value where it leaves the label a few letters.
        let was = base
            .map(|b| format!(" {b} →"))
            .filter(|w| !is_text && w.chars().count() + MIN_LABEL <= label_width)
            .unwrap_or_default();
        let label_room = label_width - was.chars().count();
        let label = format!(
            "{:<label_room$}{was}",
            fit(f.label, label_room, theme.ellipsis())
        );
        let body = if is_text {
            format!("{mark}{label:<label_width$} {value:<value_width$}")
        } else {
            format!("{mark}{label:<label_width$} {value:>value_width$} {unit:<UNIT_WIDTH$}")
        };
        field_line(app, theme, f, selected, body)
    }

    /// Derived quantities; a front/rear pair shares one line.
    fn render_derived(&self, area: Rect, buf: &mut Buffer) {
        let (app, theme) = (self.app, self.theme);
        let block = Block::bordered()
            .border_set(theme.border())
            .title(" Derived ");
        let inner = block.inner(area);
        block.render(area, buf);
        let mut problems = vec![];
        if !app.problems.is_empty() {
            let head = if app.problems_stop_ride_only {
                "Ride not solved; the setup breaks:"
            } else {
                "Not solved; the setup breaks:"
            };
            problems.push(Line::styled(head, theme.error()));
            for (key, message) in &app.problems {
                problems.push(Line::styled(format!("{key}: {message}"), theme.error()));
            }
        }
        let Some(results) = &app.results else {
            Paragraph::new(problems)
                .wrap(Wrap { trim: true })
                .render(inner, buf);
            return;
        };
        let inner = if problems.is_empty() {
            inner
        } else {
            // Rows the wrapped lines take, near enough: each line's width over the panel's.
            let width = usize::from(inner.width.max(1));
            let rows: usize = problems.iter().map(|l| l.width().div_ceil(width)).sum();
            let height = (rows as u16).min(inner.height / 2);
            let paragraph = Paragraph::new(problems).wrap(Wrap { trim: true });
            let [top, rest] =
                Layout::vertical([Constraint::Length(height), Constraint::Min(0)]).areas(inner);
            paragraph.render(top, buf);
            rest
        };
        let table = &results.derived.table;
        let rows = &table.rows;
        let (value_width, unit_width) = (8, 5);
        let label_width = (inner.width as usize).saturating_sub(2 * value_width + unit_width + 3);
        // With a baseline and room for them, each value's difference from the baseline's.
        let against = app.baseline().is_some() && label_width >= MIN_DERIVED_LABEL + 18;
        let label_width = label_width - if against { 18 } else { 0 };
        let delta = |row: Option<&Vec<Cell>>| match row {
            Some(row) if against => {
                let d = table_delta(app, table, row, (&[KEY], VALUE), Significant(DIGITS));
                format!(" {:>8}", d.unwrap_or_default())
            }
            _ => String::new(),
        };
        let line = |label: &str, front: String, rear: String, unit: &str, deltas: String| {
            let label = fit(label, label_width, theme.ellipsis());
            Line::raw(format!(
                "{label:<label_width$} {front:>value_width$} {rear:>value_width$} {unit:<unit_width$}{deltas}"
            ))
        };
        let text = |row: &[Cell], i: usize| row[i].display(DIGITS);
        let mut head = format!(
            "{:<label_width$} {:>value_width$} {:>value_width$}",
            "", "front", "rear"
        );
        if against {
            head += &format!(" {:unit_width$} {:>8} {:>8}", "", "Δ front", "Δ rear");
        }
        let mut lines = vec![Line::styled(head, theme.dim())];
        for row in rows {
            let key = text(row, 0);
            if key.starts_with("rear_") {
                continue;
            }
            let partner = key
                .strip_prefix("front_")
                .and_then(|rest| rows.iter().find(|r| text(r, 0) == format!("rear_{rest}")));
            let label = text(row, 1);
            lines.push(match partner {
                Some(rear) => line(
                    label.trim_start_matches("front "),
                    text(row, 2),
                    text(rear, 2),
                    &text(row, 3),
                    delta(Some(row)) + &delta(Some(rear)),
                ),
                None => line(
                    &label,
                    text(row, 2),
                    String::new(),
                    &text(row, 3),
                    delta(Some(row)),
                ),
            });
        }
        let height = inner.height as usize;
        if lines.len() > height {
            let hidden = lines.len() - height + 1;
            lines.truncate(height - 1);
            lines.push(Line::styled(
                format!("{hidden} more: see `trackside report`"),
                theme.dim(),
            ));
        }
        Paragraph::new(lines).render(inner, buf);
    }
}
