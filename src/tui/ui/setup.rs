//! The Setup screen: every field grouped by table, beside the derived quantities.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

use crate::report::DIGITS;
use crate::setup::fields;
use crate::tui::app::{App, Mode};
use crate::tui::theme::Theme;

pub struct SetupScreen<'a> {
    pub app: &'a App,
    pub theme: &'a Theme,
}

/// One line of the field list.
enum Row {
    Section(&'static str),
    Field(usize),
}

const VALUE_WIDTH: usize = 11;
const UNIT_WIDTH: usize = 8;

impl Widget for SetupScreen<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let [left, right] =
            Layout::horizontal([Constraint::Percentage(56), Constraint::Percentage(44)])
                .areas(area);
        self.render_fields(left, buf);
        self.render_derived(right, buf);
    }
}

impl SetupScreen<'_> {
    fn render_fields(&self, area: Rect, buf: &mut Buffer) {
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
        let label_width = width.saturating_sub(3 + VALUE_WIDTH + 1 + UNIT_WIDTH);
        let lines: Vec<Line> = rows
            .iter()
            .skip(offset)
            .take(height)
            .map(|row| match row {
                Row::Section(s) => Line::styled(format!("[{s}]"), theme.section()),
                Row::Field(i) => self.field_line(*i, label_width),
            })
            .collect();
        Paragraph::new(lines).render(inner, buf);
    }

    fn field_line(&self, index: usize, label_width: usize) -> Line<'static> {
        let (app, theme) = (self.app, self.theme);
        let f = &fields()[index];
        let selected = index == app.selected;
        let value = match (&app.mode, selected) {
            (Mode::Editing { buffer, .. }, true) => format!("{buffer}{}", theme.cursor()),
            _ => f.value(&app.setup).display(),
        };
        let dirty = if app.is_field_dirty(f) { "*" } else { " " };
        let problem = if app.problem_for(f.key).is_some() {
            "!"
        } else {
            " "
        };
        let unit = if f.unit == "-" { "" } else { f.unit };
        let label = fit(f.label, label_width, theme.ellipsis());
        let value = fit_left(&value, VALUE_WIDTH, theme.ellipsis());
        let mut style = Style::default();
        if app.is_field_dirty(f) {
            style = theme.changed();
        }
        if selected {
            style = style.patch(theme.selected());
        }
        let mut spans = vec![
            Span::styled(problem, theme.error()),
            Span::styled(dirty, theme.changed()),
            Span::styled(
                format!(" {label:<label_width$}{value:>VALUE_WIDTH$} {unit:<UNIT_WIDTH$}"),
                style,
            ),
        ];
        if selected && matches!(app.mode, Mode::Editing { .. }) {
            spans[2] = Span::styled(spans[2].content.clone().into_owned(), theme.selected());
        }
        Line::from(spans)
    }

    fn render_derived(&self, area: Rect, buf: &mut Buffer) {
        let (app, theme) = (self.app, self.theme);
        let block = Block::bordered()
            .border_set(theme.border())
            .title(" Derived ");
        let inner = block.inner(area);
        block.render(area, buf);
        let mut lines: Vec<Line> = Vec::new();
        if !app.problems.is_empty() {
            lines.push(Line::styled("Not solved; the setup breaks:", theme.error()));
            for (key, message) in &app.problems {
                lines.push(Line::styled(format!("{key}: {message}"), theme.error()));
            }
            Paragraph::new(lines)
                .wrap(Wrap { trim: true })
                .render(inner, buf);
            return;
        }
        let Some(results) = &app.results else { return };
        let width = inner.width as usize;
        let (value_width, unit_width) = (9, 6);
        let label_width = width.saturating_sub(value_width + unit_width + 2);
        for row in &results.derived.table.rows {
            let label = fit(&row[1].display(DIGITS), label_width, theme.ellipsis());
            let value = row[2].display(DIGITS);
            let unit = row[3].display(DIGITS);
            lines.push(Line::raw(format!(
                "{label:<label_width$} {value:>value_width$} {unit:<unit_width$}"
            )));
        }
        Paragraph::new(lines).render(inner, buf);
    }
}

/// Cuts text to `width` characters, marking the cut.
fn fit(text: &str, width: usize, ellipsis: &str) -> String {
    if text.chars().count() <= width {
        return text.to_string();
    }
    let kept: String = text.chars().take(width.saturating_sub(1)).collect();
    format!("{kept}{ellipsis}")
}

/// Like [`fit`] but keeps the end (the cursor end of a typed value).
fn fit_left(text: &str, width: usize, ellipsis: &str) -> String {
    let n = text.chars().count();
    if n <= width {
        return text.to_string();
    }
    let kept: String = text.chars().skip(n - width + 1).collect();
    format!("{ellipsis}{kept}")
}
