//! The Tyres screen: every model of the selected axle overlaid at one load (Fy(α), Fx(κ),
//! Mz(α), friction circle) over the comparison table or the derivation of Fiala and Brush, and
//! the MF-Swift-style tyre's transient views (`t`): the step responses and the cleat run, over
//! the comparison or the rigid ring's parameters (`d`).

mod against;
mod screen;

pub use screen::{TyreTransient, TyresScreen};

mod cleat;
mod curves;
mod ring;
mod steps;
mod tables;

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use crate::solve::Part;
use crate::table::Cell;
use crate::tui::app::App;
use crate::tui::theme::Theme;
use crate::tui::widgets::against::compared;
use crate::tui::widgets::editor::{message, solving};
use crate::tui::widgets::text::fit;
use crate::tyre::analysis::{LoadCase, TyreAnalysis};
use crate::tyre::axle::CURVE_SPEED_MPS;

/// The Tyres screen drawn for one frame: the app's setup and results, shown as its view
/// says.
struct Page<'a> {
    app: &'a App,
    theme: &'a Theme,
    view: &'a TyresScreen,
}

/// Glyphs of the models in ASCII charts and legends, in model order.
const GLYPHS: [char; 4] = ['*', '+', 'o', 'x'];
/// Why a number is not shown.
const NOT_FINITE: &str = "not finite";

/// Wide enough for all four steady charts at once.
fn is_wide(area: Rect) -> bool {
    area.width >= 110 && area.height >= 34
}

/// `v` to `digits` significant figures, or why it is missing: no NaN or inf on screen.
fn number(v: f64, digits: usize) -> String {
    Cell::number(v, NOT_FINITE).display(digits)
}

/// Rows `text` takes wrapped at word boundaries to `width` columns.
fn wrapped_rows(text: &str, width: u16) -> u16 {
    let width = usize::from(width.max(1));
    let mut rows = 1;
    let mut used = 0;
    for word in text.split_whitespace() {
        let n = word.chars().count();
        if used > 0 && used + 1 + n > width {
            rows += 1;
            used = 0;
        }
        used += if used > 0 { 1 + n } else { n };
        rows += (used.saturating_sub(1) / width) as u16;
        used = (used - 1) % width + 1;
    }
    rows
}

/// Writes the first of `options` that fits into the bottom border of a chart drawn at `area`
/// (the last one cut to fit when none does).
fn note_on_border(theme: &Theme, options: &[String], style: Style, area: Rect, buf: &mut Buffer) {
    let room = usize::from(area.width.saturating_sub(4));
    if room < 8 || area.height < 3 {
        return;
    }
    let text = options
        .iter()
        .find(|t| t.chars().count() + 2 <= room)
        .cloned()
        .unwrap_or_else(|| {
            let last = options.last().map_or("", String::as_str);
            fit(last, room - 2, theme.ellipsis())
        });
    let row = area.y + area.height - 1;
    buf.set_stringn(area.x + 2, row, format!(" {text} "), room, style);
}

/// The fewest rows a chart is drawn in (its border, legend and axis take five).
const MIN_CHART_ROWS: u16 = 9;

impl Widget for Page<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let (app, theme) = (self.app, self.theme);
        let Some(results) = &app.results else {
            let text = format!(
                "No tyre results: the setup breaks {} rule(s); they are listed on the Setup screen.",
                app.problems.len()
            );
            message(theme, text).render(area, buf);
            return;
        };
        let analysis = &results.tyres;
        let view = *self.view;
        let Some(case) = analysis.case(view.axle, view.load_factor()) else {
            return;
        };
        let wide = is_wide(area);
        let transient = view.transient != TyreTransient::Off;
        let axle = analysis.axle(view.axle);
        let mut panel_height = match (view.details, transient) {
            (false, _) => tables::comparison_height(case),
            (true, false) => tables::derivation_height(axle, area),
            (true, true) => ring::height(case, area),
        };
        // A chart squeezed under the details would be a line or two of curve: the details
        // take the whole screen instead (`d` brings the chart back).
        let chart_rows = area
            .height
            .saturating_sub(1 + u16::from(app.baseline().is_some()) + panel_height);
        if view.details && chart_rows < MIN_CHART_ROWS {
            panel_height = area
                .height
                .saturating_sub(1 + u16::from(app.baseline().is_some()));
        }
        let against = app
            .baseline()
            .map(|b| compared(b, theme, &against::figures_at(app, case), None, area.width));
        let [header, base, charts, panel] = Layout::vertical([
            Constraint::Length(1),
            Constraint::Length(u16::from(against.is_some())),
            Constraint::Min(0),
            Constraint::Length(panel_height),
        ])
        .areas(area);
        if let Some(line) = against {
            line.render(base, buf);
        }
        let one_chart = match view.transient {
            TyreTransient::Off => !wide,
            TyreTransient::StepResponses => false,
            TyreTransient::CleatRun => !cleat::shows_all(charts),
        };
        self.header(analysis, case, view, one_chart, header.width)
            .render(header, buf);
        if charts.height > 0 {
            match (view.transient, &case.transient) {
                (TyreTransient::Off, _) => {
                    curves::render(theme, case, view.chart, wide, charts, buf)
                }
                (_, Err(why)) => {
                    message(theme, format!("No transient view: {why}.")).render(charts, buf)
                }
                (TyreTransient::StepResponses, Ok(t)) => steps::render(theme, t, charts, buf),
                (TyreTransient::CleatRun, _) if results.is_solving(Part::CleatRuns) => {
                    solving(theme, Part::CleatRuns).render(charts, buf)
                }
                (TyreTransient::CleatRun, Ok(t)) => cleat::render(theme, t, &view, charts, buf),
            }
        }
        match (view.details, transient) {
            (false, _) => tables::comparison(app, theme, case, wide).render(panel, buf),
            (true, false) => tables::derivation(theme, axle, panel.width).render(panel, buf),
            (true, true) => ring::panel(theme, case, area, panel.width).render(panel, buf),
        }
    }
}

impl Page<'_> {
    /// The axle, load, pressure, speed and file, and the keys (`c` when `one_chart` is shown
    /// at a time); the camber and then the file are left out when that makes the keys fit
    /// `width`.
    fn header(
        &self,
        analysis: &TyreAnalysis,
        case: &LoadCase,
        view: TyresScreen,
        one_chart: bool,
        width: u16,
    ) -> Line<'static> {
        let axle = analysis.axle(view.axle);
        let file = match &axle.mf {
            Some(mf) => mf.format.label().to_string(),
            None => "no property file".into(),
        };
        // The transient views roll at the setup's ride speed, the curves at a cornering speed.
        let speed = match view.transient {
            TyreTransient::Off => CURVE_SPEED_MPS.to_string(),
            _ => number(analysis.transient_speed_mps, 3),
        };
        let name = format!(" {} axle ", view.axle.name());
        let clipped = case.mf_clipping.as_ref().map(|c| format!("{c}   "));
        let hints = hints(view, one_chart);
        let parts = vec![
            (
                0,
                format!(
                    "wheel Fz {} N ({} × static)",
                    number(case.fz_n, 4),
                    view.load_factor()
                ),
            ),
            (0, format!("{} bar", number(axle.pressure_pa / 1e5, 3))),
            (0, format!("{speed} m/s")),
            (2, "γ 0".to_string()),
            (1, file),
        ];
        let used = [&name, clipped.as_deref().unwrap_or(""), &hints]
            .iter()
            .map(|t| t.chars().count())
            .sum::<usize>();
        let info = join_to_fit(parts, usize::from(width).saturating_sub(used));
        let mut spans = vec![Span::styled(name, self.theme.title()), Span::raw(info)];
        if let Some(clipped) = clipped {
            spans.push(Span::styled(clipped, self.theme.error()));
        }
        spans.push(Span::styled(hints, self.theme.dim()));
        Line::from(spans)
    }
}

/// The parts joined by " · " and followed by a gap, leaving out the highest-numbered priority
/// first until the text fits `room`; all of them when even the parts of priority 0 do not fit
/// (the line is cut at the screen's edge then).
fn join_to_fit(mut parts: Vec<(u8, String)>, room: usize) -> String {
    let text = |parts: &[(u8, String)]| {
        let texts: Vec<&str> = parts.iter().map(|(_, t)| t.as_str()).collect();
        format!("{}   ", texts.join(" · "))
    };
    let essential: Vec<(u8, String)> = parts.iter().filter(|p| p.0 == 0).cloned().collect();
    if text(&essential).chars().count() > room {
        return text(&parts);
    }
    while text(&parts).chars().count() > room {
        let Some(last) = parts
            .iter()
            .enumerate()
            .filter(|(_, (priority, _))| *priority > 0)
            .max_by_key(|(_, (priority, _))| *priority)
            .map(|(i, _)| i)
        else {
            break;
        };
        parts.remove(last);
    }
    text(&parts)
}

/// The keys of the Tyres screen, each with what it shows next; `c` only when `one_chart` is
/// shown at a time, `z` only in the cleat run.
fn hints(view: TyresScreen, one_chart: bool) -> String {
    let details = match (view.details, view.transient) {
        (true, _) => "comparison",
        (false, TyreTransient::Off) => "derivation",
        (false, _) => "ring",
    };
    let chart = if one_chart { "c chart · " } else { "" };
    let zoom = if view.transient == TyreTransient::CleatRun {
        "z zoom · "
    } else {
        ""
    };
    format!(
        "a axle · f load · {chart}{zoom}d {details} · t {}",
        view.transient.next().name()
    )
}

#[cfg(test)]
mod tests {
    use super::{join_to_fit, wrapped_rows};

    #[test]
    fn the_header_leaves_out_the_least_important_parts_only_when_that_makes_it_fit() {
        let parts = || vec![(0, "aaaa".to_string()), (2, "bb".into()), (1, "cc".into())];
        assert_eq!(join_to_fit(parts(), 20), "aaaa · bb · cc   ");
        assert_eq!(join_to_fit(parts(), 12), "aaaa · cc   ");
        assert_eq!(join_to_fit(parts(), 7), "aaaa   ");
        assert_eq!(join_to_fit(parts(), 3), "aaaa · bb · cc   ");
    }

    #[test]
    fn wrapping_counts_rows_as_the_paragraph_breaks_them() {
        assert_eq!(wrapped_rows("", 10), 1);
        assert_eq!(wrapped_rows("four five", 9), 1);
        assert_eq!(wrapped_rows("four five", 8), 2);
        assert_eq!(wrapped_rows("abcdefghijkl", 5), 3);
    }
}
