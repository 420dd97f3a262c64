//! A screen's compact editor: the setup keys that matter there, in columns, edited with the
//! same keys and checks as the Setup screen.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

use super::against::{self, Shown};
use super::text::{fit, fit_left};
use crate::setup::fields::field;
use crate::setup::{Field, Value};
use crate::solve::Part;
use crate::tui::app::{App, Mode};
use crate::tui::theme::Theme;

/// A field of a compact editor: its setup key and the short label it goes by there (the Setup
/// screen and `trackside keys` give the full one). Short enough to be whole at 80 columns, and
/// unambiguous on its screen: `Cf damper`, `Cr damper`, not `damper …` twice.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Input {
    pub key: &'static str,
    pub label: &'static str,
}

pub const fn input(key: &'static str, label: &'static str) -> Input {
    Input { key, label }
}

pub struct Editor<'a> {
    pub app: &'a App,
    pub theme: &'a Theme,
    pub inputs: &'static [Input],
}

/// The narrowest column a field is drawn in.
pub const COLUMN_WIDTH: u16 = 26;
const VALUE_WIDTH: usize = 8;

/// The frame of an analysis screen: a header line, with a baseline the line against it (its
/// `shown` figures, drawn here), the compact editor of the setup `keys` (drawn here) and the
/// rest; returns the header and the rest.
pub fn analysis_layout(
    app: &App,
    theme: &Theme,
    (inputs, shown): (&'static [Input], &[Shown]),
    area: Rect,
    buf: &mut Buffer,
) -> [Rect; 2] {
    let against = against::line(app, theme, shown, None, area.width);
    let [header, baseline, editor, rest] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Length(u16::from(against.is_some())),
        Constraint::Length(Editor::height(inputs, area.width)),
        Constraint::Min(0),
    ])
    .areas(area);
    if let Some(line) = against {
        line.render(baseline, buf);
    }
    Editor { app, theme, inputs }.render(editor, buf);
    [header, rest]
}

/// Why an analysis screen has no results: the setup breaks rules between keys.
/// An error or a reason (no results, a failed analysis), in the error style, wrapped to its
/// area.
pub fn message(theme: &Theme, text: impl Into<String>) -> Paragraph<'static> {
    Paragraph::new(text.into())
        .style(theme.error())
        .wrap(Wrap { trim: true })
}

/// Where a second-wave part is still being solved: its name and so, never a number.
pub fn solving(theme: &Theme, part: Part) -> Paragraph<'static> {
    Paragraph::new(format!("{}: solving…", part.name()))
        .style(theme.dim())
        .wrap(Wrap { trim: true })
}

pub fn unsolved(app: &App, analysis: &str) -> String {
    format!(
        "No {analysis}: the setup breaks {} rule(s); they are listed on the Setup screen.",
        app.problems.len()
    )
}

/// Why the Ride screen has no results while the other screens have: the broken rules, each
/// with its key, read ride keys only.
pub fn ride_unsolved(app: &App) -> String {
    let problems: Vec<String> = app
        .problems
        .iter()
        .map(|(key, message)| format!("{key}: {message}"))
        .collect();
    format!(
        "No ride analysis: {}. The other screens are solved with the last ride inputs that held.",
        problems.join("; ")
    )
}

impl Editor<'_> {
    /// Rows the editor needs at `width`, its border included.
    pub fn height(inputs: &[Input], width: u16) -> u16 {
        let columns = (width.saturating_sub(2) / COLUMN_WIDTH).max(1) as usize;
        inputs.len().div_ceil(columns) as u16 + 2
    }

    /// The width a label has in a column `width` wide beside a value in `unit`: the flags, the
    /// value and the whole unit come first, with a space on either side of the value.
    pub fn label_width(width: usize, unit: &str) -> usize {
        let unit = if unit == "-" { 0 } else { unit.chars().count() };
        width.saturating_sub(2 + 1 + VALUE_WIDTH + 1 + unit)
    }

    /// The column width at a terminal `width` columns wide.
    pub fn column_width(width: u16) -> usize {
        let inner = width.saturating_sub(2);
        let columns = (inner / COLUMN_WIDTH).max(1);
        (inner / columns) as usize
    }
}

impl Widget for Editor<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let block = Block::bordered()
            .border_set(self.theme.border())
            .title(" Inputs (↑↓ select, ←→ nudge, Enter type) ");
        let inner = block.inner(area);
        block.render(area, buf);
        let columns = (inner.width / COLUMN_WIDTH).max(1) as usize;
        let width = inner.width as usize / columns;
        let rows = self.inputs.len().div_ceil(columns);
        for (i, input) in self.inputs.iter().enumerate() {
            let (row, column) = (i % rows, i / rows);
            if row >= inner.height as usize {
                continue;
            }
            let place = Rect {
                x: inner.x + (column * width) as u16,
                y: inner.y + row as u16,
                width: width as u16,
                height: 1,
            };
            Paragraph::new(self.cell(input, width)).render(place, buf);
        }
    }
}

/// A field's value cut to `width`, or the text being typed into it (cut at its start, so the
/// cursor shows).
pub fn value_text(app: &App, theme: &Theme, f: &Field, selected: bool, width: usize) -> String {
    match (&app.mode, selected) {
        (Mode::Editing { buffer, .. }, true) => fit_left(
            &format!("{buffer}{}", theme.cursor()),
            width,
            theme.ellipsis(),
        ),
        _ => fit(&f.value(&app.setup).display(), width, theme.ellipsis()),
    }
}

impl Editor<'_> {
    /// `*label value unit`, the selected field highlighted, a changed one marked; the unit
    /// whole, a space between the label and the value.
    fn cell(&self, input: &Input, width: usize) -> Line<'static> {
        let (app, theme) = (self.app, self.theme);
        let Some(f) = field(input.key) else {
            return Line::styled(format!("unknown key {}", input.key), theme.error());
        };
        let selected = app.field().key == f.key;
        let unit = if f.unit == "-" { "" } else { f.unit };
        let value = match f.value(&app.setup) {
            // "(not set)" is one column too wide for the value.
            Value::Absent if !selected || app.mode == Mode::Browse => "not set".to_string(),
            _ => value_text(app, theme, f, selected, VALUE_WIDTH),
        };
        let label_width = Editor::label_width(width, f.unit);
        let label = fit(input.label, label_width, theme.ellipsis());
        field_line(
            app,
            theme,
            f,
            selected,
            format!("{label:<label_width$} {value:>VALUE_WIDTH$} {unit}"),
        )
    }
}

/// A field's line: `!` when it breaks a rule, `*` when it differs from the file, then `body`,
/// highlighted when selected and coloured when changed.
pub fn field_line(
    app: &App,
    theme: &Theme,
    f: &Field,
    selected: bool,
    body: String,
) -> Line<'static> {
    let dirty = app.is_field_dirty(f);
    let mut style = if dirty {
        theme.changed()
    } else {
        Style::default()
    };
    if selected {
        style = style.patch(theme.selected());
    }
    let flag = if app.problem_for(f.key).is_some() {
        "!"
    } else {
        " "
    };
    Line::from(vec![
        Span::styled(flag, theme.error()),
        Span::styled(if dirty { "*" } else { " " }, theme.changed()),
        Span::styled(body, style),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::screens::{Fields, registry};

    /// Every compact editor's labels are whole at 80 columns beside their value and whole
    /// unit, and no two are the same on one screen.
    #[test]
    fn every_editor_label_is_whole_and_unambiguous_at_80_columns() {
        let width = Editor::column_width(80);
        for screen in registry() {
            let Fields::These(inputs) = screen.fields() else {
                continue;
            };
            for (n, i) in inputs.iter().enumerate() {
                let f = field(i.key).expect("a setup key");
                let room = Editor::label_width(width, f.unit);
                assert!(
                    i.label.chars().count() <= room,
                    "{}: `{}` is longer than {room} columns",
                    screen.title(),
                    i.label
                );
                assert!(
                    inputs[..n].iter().all(|o| o.label != i.label),
                    "{}: `{}` twice",
                    screen.title(),
                    i.label
                );
            }
        }
    }
}
