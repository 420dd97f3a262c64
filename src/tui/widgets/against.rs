//! The line under an analysis screen's header while there is a baseline: each headline figure
//! of the screen with the baseline's value and the difference, signed, coloured better or
//! worse where that has a meaning and said in words where there is room (always without
//! colour: `Δ+0.012 s (worse)`). A short line leaves out, in turn, the baseline's name, its
//! values, the units, the words (when colour says it), then the last figures; it never cuts a
//! number.

use ratatui::style::Style;
use ratatui::text::{Line, Span};

use crate::compare::{Figure, NONE, delta_along, row_delta};
use crate::table::{Cell, Table, format_significant};
use crate::tui::app::{App, Baseline};
use crate::tui::ascii::spelling;
use crate::tui::theme::Theme;

/// How a figure is written on its screen, so its baseline value and difference are written
/// alike.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Digits {
    Decimals(usize),
    /// Significant figures of the value; the difference keeps the value's decimals.
    Significant(usize),
}

/// A headline figure a screen shows: its path in [`crate::headline::HEADLINES`], the short
/// name it goes by there and whether the header's own line has it (the others are the
/// screen's analysis's other headline figures, shown where there is room).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shown {
    pub path: &'static str,
    pub name: &'static str,
    pub digits: Digits,
    pub in_header: bool,
}

/// A figure the header's line shows.
pub const fn shown(path: &'static str, name: &'static str, digits: Digits) -> Shown {
    Shown {
        path,
        name,
        digits,
        in_header: true,
    }
}

/// A figure the header's line does not show, compared where there is room after the others.
pub const fn also(path: &'static str, name: &'static str, digits: Digits) -> Shown {
    Shown {
        in_header: false,
        ..shown(path, name, digits)
    }
}

/// How much of each figure is written, fullest first: each level leaves out one more thing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Detail {
    /// The baseline's name, its value, the unit and the words.
    Full,
    NoName,
    NoValue,
    NoUnit,
    /// The difference alone, coloured.
    NoWords,
}

impl Detail {
    const ALL: [Detail; 5] = [
        Detail::Full,
        Detail::NoName,
        Detail::NoValue,
        Detail::NoUnit,
        Detail::NoWords,
    ];

    fn name(self) -> bool {
        self == Detail::Full
    }

    fn value(self) -> bool {
        self <= Detail::NoName
    }

    fn unit(self) -> bool {
        self <= Detail::NoValue
    }

    fn words(self) -> bool {
        self <= Detail::NoUnit
    }
}

/// The baseline line for `shown` (in priority order), `None` without a baseline; `note`
/// (the Setup screen's count of keys that differ) goes first and is always kept.
pub fn line(
    app: &App,
    theme: &Theme,
    shown: &[Shown],
    note: Option<&str>,
    width: u16,
) -> Option<Line<'static>> {
    let baseline = app.baseline()?;
    let figures: Vec<(Shown, Figure)> = shown
        .iter()
        .filter_map(|s| Some((*s, app.against(s.path)?.clone())))
        .collect();
    Some(compared(baseline, theme, &figures, note, width))
}

/// The baseline line of figures a screen compares itself (the Tyres screen's, of the load it
/// shows), each with how it is shown, in priority order.
pub fn compared(
    baseline: &Baseline,
    theme: &Theme,
    figures: &[(Shown, Figure)],
    note: Option<&str>,
    width: u16,
) -> Line<'static> {
    let width = usize::from(width);
    if baseline.is_solving() {
        return Line::styled(format!(" base {}: solving…", baseline.label), theme.dim());
    }
    let figures: Vec<(&Shown, &Figure)> = figures.iter().map(|(s, f)| (s, f)).collect();
    if figures.is_empty() {
        return Line::styled(
            format!(
                " base {}: nothing to compare until the setup is solved",
                baseline.label
            ),
            theme.dim(),
        );
    }
    // Without colour, better and worse are said in words or not at all.
    let details: Vec<Detail> = Detail::ALL
        .into_iter()
        .filter(|d| d.words() || theme.color)
        .collect();
    let last = details[details.len() - 1];
    // The header's own figures as fully as they fit, the others after them where they fit
    // too; then, at the least detail, fewer of the header's own.
    let header = figures.iter().filter(|(s, _)| s.in_header).count().max(1);
    let tries = details
        .iter()
        .flat_map(|d| (header..=figures.len()).rev().map(move |n| (*d, n)))
        .chain((1..header).rev().map(|n| (last, n)));
    for (detail, n) in tries {
        let spans = spans(baseline, note, &figures[..n], detail, theme);
        if Line::from(spans.clone()).width() <= width {
            return Line::from(spans);
        }
    }
    let one = &figures[..figures.len().min(1)];
    Line::from(spans(baseline, note, one, last, theme))
}

/// The line's spans, each spelt in ASCII under `--ascii` before it is measured: the frame's
/// own spelling takes the room of a longer spelling from runs of spaces, which this line has
/// none of, and would cut it at a `+`.
fn spans(
    baseline: &Baseline,
    note: Option<&str>,
    figures: &[(&Shown, &Figure)],
    detail: Detail,
    theme: &Theme,
) -> Vec<Span<'static>> {
    let mut spans = written_spans(baseline, note, figures, detail, theme);
    if theme.ascii {
        for span in &mut spans {
            let text: String = span
                .content
                .chars()
                .map(|c| {
                    if c.is_ascii() {
                        c.to_string()
                    } else {
                        spelling(c).to_string()
                    }
                })
                .collect();
            span.content = text.into();
        }
    }
    spans
}

fn written_spans(
    baseline: &Baseline,
    note: Option<&str>,
    figures: &[(&Shown, &Figure)],
    detail: Detail,
    theme: &Theme,
) -> Vec<Span<'static>> {
    let head = if detail.name() {
        format!(" base {}: ", baseline.label)
    } else {
        " base: ".to_string()
    };
    let mut spans = vec![Span::styled(head, theme.dim())];
    if let Some(note) = note {
        spans.push(Span::raw(format!("{note} · ")));
    }
    for (i, (shown, figure)) in figures.iter().enumerate() {
        if i > 0 {
            spans.push(Span::raw(" · "));
        }
        let unit = match figure.headline.unit {
            "-" => "",
            unit => unit,
        };
        let mut name = shown.name.to_string();
        if detail.value() {
            let value = figure
                .base
                .map_or(NONE.into(), |v| written(v, shown.digits));
            name += &format!(" {value}");
        }
        spans.push(Span::raw(format!("{name} ")));
        let (delta, style) = match figure.delta() {
            None if baseline.is_pending() => ("Δ…".to_string(), theme.dim()),
            None => ("Δ(none)".to_string(), theme.dim()),
            Some(d) => {
                let reference = figure
                    .base
                    .unwrap_or(d)
                    .abs()
                    .max(figure.other.unwrap_or(d).abs());
                let mut text = format!("Δ{}", signed(d, reference, shown.digits));
                if detail.unit() && !unit.is_empty() {
                    text += &format!(" {unit}");
                }
                if let (true, Some(word)) = (detail.words(), figure.verdict()) {
                    text += &format!(" ({word})");
                }
                (text, verdict_style(figure, theme))
            }
        };
        spans.push(Span::styled(delta, style));
    }
    spans
}

fn verdict_style(figure: &Figure, theme: &Theme) -> Style {
    match figure.verdict() {
        Some("better") => theme.better(),
        Some(_) => theme.worse(),
        None => Style::default(),
    }
}

/// The Δ column's cell for `row` of `table`: column `column` against the baseline's row with
/// the same cells in the `by` columns, written with the decimals of the row's own value at
/// `digits`; `(none)` where either has no number there, `…` while the baseline is solved.
/// `None` without a baseline.
pub fn table_delta(
    app: &App,
    table: &Table,
    row: &[Cell],
    (by, column): (&[&str], &str),
    digits: Digits,
) -> Option<String> {
    delta_text(app, table, (row, column), digits, |base| {
        row_delta(base, table, row, by, column)
    })
}

/// [`table_delta`] for a table whose rows are at values that move with the setup (the
/// limits at each speed, the CG heights of a study): column `column` against the baseline's
/// at `row`'s value of `along`, read between the baseline's rows with the same cells in the
/// `by` columns; `(none)` outside them.
pub fn table_delta_along(
    app: &App,
    table: &Table,
    row: &[Cell],
    (by, along, column): (&[&str], &str, &str),
    digits: Digits,
) -> Option<String> {
    delta_text(app, table, (row, column), digits, |base| {
        delta_along(base, table, row, (by, along), column)
    })
}

/// A Δ cell's text for a column too narrow for `(none)`: `none`.
pub fn in_few_letters(delta: String) -> String {
    if delta == NONE { "none".into() } else { delta }
}

/// The text of a difference `delta` finds against the baseline's table of the same id.
fn delta_text(
    app: &App,
    table: &Table,
    (row, column): (&[Cell], &str),
    digits: Digits,
    delta: impl Fn(&Table) -> Option<f64>,
) -> Option<String> {
    let baseline = app.baseline()?;
    let Some(base) = baseline.table(&table.id) else {
        return Some(if baseline.is_partial() { "…" } else { NONE }.into());
    };
    let value = table
        .columns
        .iter()
        .position(|c| c.key == column)
        .and_then(|i| row.get(i));
    Some(match (delta(base), value) {
        // Written with the decimals of the larger of the two values.
        (Some(d), Some(Cell::Number(v))) => signed(d, v.abs().max((v - d).abs()), digits),
        (Some(d), Some(Cell::Count(_))) => signed(d, 1.0, Digits::Decimals(0)),
        _ => NONE.into(),
    })
}

/// The decimals `value` is written with at `digits`.
fn decimals(value: f64, digits: Digits) -> usize {
    match digits {
        Digits::Decimals(n) => n,
        Digits::Significant(n) if value != 0.0 && value.is_finite() => {
            let magnitude = value.abs().log10().floor() as i32;
            (n as i32 - 1 - magnitude).clamp(0, 9) as usize
        }
        Digits::Significant(n) => n.saturating_sub(1),
    }
}

/// A value as its screen writes it.
pub fn written(value: f64, digits: Digits) -> String {
    match digits {
        Digits::Decimals(n) => format!("{value:.n$}"),
        Digits::Significant(n) => format_significant(value, n),
    }
}

/// A difference, its sign always written, with the decimals of `reference` (the value it is
/// a difference of) as its screen writes it: `+0.012`, `-3.1`; none at all is `0`.
pub fn signed(delta: f64, reference: f64, digits: Digits) -> String {
    if delta == 0.0 {
        return "0".into();
    }
    let decimals = decimals(reference, digits);
    let sign = if delta < 0.0 { '-' } else { '+' };
    format!("{sign}{:.decimals$}", delta.abs())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_difference_keeps_the_decimals_of_its_value() {
        assert_eq!(signed(0.0123, 3.479, Digits::Decimals(3)), "+0.012");
        assert_eq!(signed(-3.21, 567.9, Digits::Significant(4)), "-3.2");
        assert_eq!(
            signed(-0.000012, -0.000111, Digits::Significant(3)),
            "-0.000012"
        );
        assert_eq!(signed(120.4, 38759.0, Digits::Significant(3)), "+120");
        assert_eq!(signed(0.0, 1.0, Digits::Decimals(2)), "0");
        assert_eq!(signed(1e-4, 1.0, Digits::Decimals(2)), "+0.00");
    }
}
