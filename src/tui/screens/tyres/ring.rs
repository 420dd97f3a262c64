//! The rigid ring's panel under the transient views (`d`): every structural parameter with
//! its source (the property file, or estimated and how), and the numbers derived from them,
//! with the check that the ring in series gives the tyre's overall static stiffnesses.
//!
//! A wide terminal lists one parameter a row with its source and the derived numbers in a
//! column at the right; a small one sets both out in two columns without the sources (the
//! estimates keep their "~"), and gives the panel the whole view when the charts would not
//! keep six rows.

use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph};

use super::{number, wrapped_rows};
use crate::tui::theme::Theme;
use crate::tui::widgets::editor::message;
use crate::tui::widgets::text::fit;
use crate::tyre::analysis::LoadCase;
use crate::tyre::structure::{Parameter, Source, Structure};

/// The narrowest terminal for the one-parameter-a-row form, and the chart rows it keeps.
const ROWS_MIN_WIDTH: u16 = 110;
const ROWS_CHART_ROWS: u16 = 12;
/// The fewest chart rows worth drawing above the two-column form.
const MIN_CHART_ROWS: u16 = 6;
/// Widths of a parameter's name, value and unit, and of a derived number's label, value
/// and check.
const KEY_WIDTH: usize = 22;
const VALUE_WIDTH: usize = 7;
const UNIT_WIDTH: usize = 5;
const PARAMETER_WIDTH: usize = 1 + KEY_WIDTH + 1 + VALUE_WIDTH + 1 + UNIT_WIDTH;
/// The least of a source worth showing in the two-column form.
const MIN_SOURCE_WIDTH: usize = 8;
const LABEL_WIDTH: usize = 16;
const DERIVED_VALUE_WIDTH: usize = 10;
const DERIVED_WIDTH: usize = 1 + LABEL_WIDTH + 1 + DERIVED_VALUE_WIDTH + 1 + 6;
/// Space between columns.
const GAP: usize = 2;
/// The ring in series matches the overall static stiffness within this share.
const MATCH_SHARE: f64 = 0.005;
/// The two-column form's note on what it leaves out.
const FOOTNOTE: &str = "~ estimated; how: at 110 columns, or in tyre_ring.csv (e export)";

/// How the panel sets out its rows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Form {
    /// One parameter a row with its source, the derived numbers in a column at the right.
    Rows,
    /// Parameters, then the derived numbers, two a row, without the sources.
    Columns,
}

fn reason(why: &str) -> String {
    format!("No rigid ring: {why}.")
}

/// The form for `structure` in the screen's `area`, and the panel's height.
fn form(structure: &Structure, area: Rect) -> (Form, u16) {
    let parameters = structure.parameters.len() as u16;
    let derived = derived(structure).len() as u16;
    let free = area.height.saturating_sub(1);
    let rows = parameters.max(derived) + 2;
    if area.width >= ROWS_MIN_WIDTH && free >= rows + ROWS_CHART_ROWS {
        return (Form::Rows, rows);
    }
    let columns = parameters.div_ceil(2) + derived.div_ceil(2) + 1 + 2;
    if free < columns + MIN_CHART_ROWS {
        (Form::Columns, free)
    } else {
        (Form::Columns, columns)
    }
}

/// The panel's height in the screen's `area` (header, charts and panel).
pub(super) fn height(case: &LoadCase, area: Rect) -> u16 {
    match case.ring() {
        Ok(ring) => form(&ring.structure, area).1,
        Err(why) => (2 + wrapped_rows(&reason(why), area.width.saturating_sub(2)))
            .min(area.height.saturating_sub(1)),
    }
}

/// The panel, `width` wide, under the charts of the screen's `area`.
pub(super) fn panel(theme: &Theme, case: &LoadCase, area: Rect, width: u16) -> Paragraph<'static> {
    let ring = match case.ring() {
        Ok(ring) => ring,
        Err(why) => {
            return message(theme, reason(why)).block(block(theme).title(" Rigid ring "));
        }
    };
    let s = &ring.structure;
    let width = usize::from(width.saturating_sub(2));
    let fz = number(case.fz_n, 4);
    let (lines, title) = if form(s, area).0 == Form::Rows {
        (
            rows(theme, s, width),
            format!(
                " Rigid ring at Fz {fz} N: structural parameters (~ estimated: how) and \
                 derived numbers "
            ),
        )
    } else {
        (
            columns(theme, s, width),
            format!(" Rigid ring at Fz {fz} N (~ estimated) "),
        )
    };
    Paragraph::new(lines).block(block(theme).title(title))
}

fn block(theme: &Theme) -> Block<'static> {
    Block::bordered().border_set(theme.border())
}

/// One parameter a row with its source, and the derived numbers at the right.
fn rows(theme: &Theme, s: &Structure, width: usize) -> Vec<Line<'static>> {
    let left = width.saturating_sub(DERIVED_WIDTH + GAP);
    let derived = derived(s);
    let count = s.parameters.len().max(derived.len());
    (0..count)
        .map(|i| {
            let mut spans = match s.parameters.get(i) {
                Some(p) => vec![parameter(theme, p, left, true)],
                None => vec![Span::raw(" ".repeat(left))],
            };
            spans.push(Span::raw(" ".repeat(GAP)));
            if let Some(d) = derived.get(i) {
                spans.extend(d.spans(theme));
            }
            Line::from(spans)
        })
        .collect()
}

/// The parameters two a row (with their sources cut to fit when there is room for some),
/// then the derived numbers two a row, then the footnote.
fn columns(theme: &Theme, s: &Structure, width: usize) -> Vec<Line<'static>> {
    let column = width.saturating_sub(GAP) / 2;
    let source = column >= PARAMETER_WIDTH + GAP + MIN_SOURCE_WIDTH;
    let pad = |spans: &mut Vec<Span<'static>>| {
        let used: usize = spans.iter().map(|s| s.content.chars().count()).sum();
        spans.push(Span::raw(" ".repeat(column.saturating_sub(used) + GAP)));
    };
    let half = s.parameters.len().div_ceil(2);
    let mut lines: Vec<Line<'static>> = (0..half)
        .map(|i| {
            let mut spans = vec![parameter(theme, &s.parameters[i], column, source)];
            if let Some(p) = s.parameters.get(i + half) {
                pad(&mut spans);
                spans.push(parameter(theme, p, column, source));
            }
            Line::from(spans)
        })
        .collect();
    let derived = derived(s);
    let half = derived.len().div_ceil(2);
    lines.extend((0..half).map(|i| {
        let mut spans = derived[i].spans(theme);
        if let Some(d) = derived.get(i + half) {
            pad(&mut spans);
            spans.extend(d.spans(theme));
        }
        Line::from(spans)
    }));
    lines.push(Line::styled(
        fit(FOOTNOTE, width, theme.ellipsis()),
        theme.dim(),
    ));
    lines
}

/// A parameter cut to `width`: "~" and dim when estimated, with its source when `source`
/// (the file, or how it was estimated).
fn parameter(theme: &Theme, p: &Parameter, width: usize, source: bool) -> Span<'static> {
    let (mark, style, how) = match p.source {
        Source::File => (' ', Style::new(), "file"),
        Source::Estimated(how) => ('~', theme.dim(), how),
    };
    let unit = if p.unit == "-" { "" } else { p.unit };
    let mut text = format!(
        "{mark}{:<KEY_WIDTH$} {:>VALUE_WIDTH$} {unit:<UNIT_WIDTH$}",
        p.key,
        number(p.value, 3)
    );
    if source {
        text.push_str(&format!("{:GAP$}{how}", ""));
    }
    Span::styled(
        format!("{:<width$}", fit(text.trim_end(), width, theme.ellipsis())),
        style,
    )
}

/// One derived number, and for the ring's static stiffnesses the overall one it must match.
struct Derived {
    label: &'static str,
    value: String,
    /// The relative difference from the overall stiffness.
    off_by: Option<f64>,
}

impl Derived {
    fn new(label: &'static str, value: String) -> Derived {
        Derived {
            label,
            value,
            off_by: None,
        }
    }

    /// The ring's static stiffness `ring_n_per_m` checked against the overall one.
    fn checked(label: &'static str, ring_n_per_m: f64, overall_n_per_m: f64) -> Derived {
        Derived {
            off_by: Some(ring_n_per_m / overall_n_per_m - 1.0),
            ..Derived::new(label, stiffness(ring_n_per_m))
        }
    }

    fn spans(&self, theme: &Theme) -> Vec<Span<'static>> {
        let mut spans = vec![Span::raw(format!(
            " {:<LABEL_WIDTH$} {:>DERIVED_VALUE_WIDTH$}",
            self.label, self.value
        ))];
        match self.off_by {
            Some(off) if off.abs() <= MATCH_SHARE => spans.push(Span::styled(" ok", theme.dim())),
            Some(off) => {
                let text = if off.is_finite() {
                    format!(" {:+.1}%", 100.0 * off)
                } else {
                    format!(" n/a ({})", super::NOT_FINITE)
                };
                spans.push(Span::styled(text, theme.error()));
            }
            None => {}
        }
        spans
    }
}

fn stiffness(n_per_m: f64) -> String {
    format!("{} kN/m", number(n_per_m / 1e3, 3))
}

/// The ring's derived numbers, in the panel's units (Hz, mm, kN/m, N).
fn derived(s: &Structure) -> Vec<Derived> {
    s.derived()
        .into_iter()
        .map(|d| {
            let value = match d.unit {
                "m" => format!("{} mm", number(d.value * 1e3, 3)),
                "N/m" => stiffness(d.value),
                unit => format!("{} {unit}", number(d.value, 3)),
            };
            match d.overall {
                Some(overall) => Derived::checked(d.name, d.value, overall),
                None => Derived::new(d.name, value),
            }
        })
        .collect()
}
