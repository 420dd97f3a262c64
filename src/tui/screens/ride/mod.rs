//! The Ride screen (issue 5 §3): a header with the road and the verdict, the compact editor, a
//! chart (the cost metrics against Cf or Cr through the winner, or |H(f)|) and one panel of
//! tables: the per-metric optima with the ranking matrix, the ranking list, the winner's cost
//! terms with the travel check, or the modes with the theoretical 0.4·Cc dampers.
//!
//! Everything drawn comes from `results.ride`; dampers are shown in N·s/m, as in the editor and the file.

mod screen;

pub use screen::RideScreen;
use screen::{AGAINST, EDITOR};

mod charts;
mod panels;

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use crate::ride::ranking::Source;
use crate::ride::{Method, Ride, Solution};
use crate::setup::fields::format_number;
use crate::table::format_significant;
use crate::tui::app::App;
use crate::tui::theme::Theme;
use crate::tui::widgets::editor::{analysis_layout, message, ride_unsolved, unsolved};
use crate::tui::widgets::text::fit;

/// The Ride screen drawn for one frame: the app's setup and results, shown as its view
/// says.
struct Page<'a> {
    app: &'a App,
    theme: &'a Theme,
    view: &'a RideScreen,
}

/// The four cost metrics in the ranking's order: name, short tag, chart glyph (the name's
/// first letter, upper case).
const METRICS: [(&str, &str, char); 4] = [
    ("rear patch", "rear", 'R'),
    ("front patch", "front", 'F'),
    ("heave", "heave", 'H'),
    ("pitch", "pitch", 'P'),
];
const AXLES: [&str; 2] = ["front", "rear"];
const DAMPER_NAMES: [&str; 2] = ["Cf", "Cr"];

/// Wide enough for the ranking list's sources beside a roomy chart.
fn is_wide(area: Rect) -> bool {
    area.width >= 110 && area.height >= 34
}

/// `v` to `digits` significant figures, or "n/a" when it is not finite: no NaN on screen.
fn sig(v: f64, digits: usize) -> String {
    if v.is_finite() {
        format_significant(v, digits)
    } else {
        "n/a".into()
    }
}

/// `v` with `decimals` decimals, or "n/a" when it is not finite.
fn fixed(v: f64, decimals: usize) -> String {
    if v.is_finite() {
        format!("{v:.decimals$}")
    } else {
        "n/a".into()
    }
}

/// A damper in N·s/m, the unit of the setup file and of the editor above the tables, to the
/// newton-second per metre.
fn damper(ns_per_m: f64) -> String {
    format!("{ns_per_m:.0}")
}

/// A length given in m, shown in mm.
fn mm(m: f64) -> String {
    fixed(m * 1e3, 1)
}

/// Where a ranking damper comes from, in a few letters: the metric's tag, or "r–f" for the
/// value half-way between the rear and front patch optima.
fn source_tag(source: Source, ascii: bool) -> String {
    match source {
        Source::Optimum(m) => METRICS[m].1.into(),
        Source::Between(a, b) => {
            let initial = |m: usize| METRICS[m].1.chars().next().unwrap_or('?');
            let dash = if ascii { '-' } else { '–' };
            format!("{}{dash}{}", initial(a), initial(b))
        }
    }
}

/// One table row: the first cell left-aligned, the others right-aligned with at least one
/// space before them, each cut to its column.
fn row<S: AsRef<str>>(cells: &[S], widths: &[usize], ellipsis: &str) -> String {
    cells
        .iter()
        .zip(widths)
        .enumerate()
        .map(|(k, (cell, &w))| {
            if k == 0 {
                format!("{:<w$}", fit(cell.as_ref(), w, ellipsis))
            } else {
                format!("{:>w$}", fit(cell.as_ref(), w.saturating_sub(1), ellipsis))
            }
        })
        .collect()
}

/// The first text that fits `width`, else the last one cut to it.
fn first_fitting(options: &[String], width: usize, ellipsis: &str) -> String {
    options
        .iter()
        .find(|t| t.chars().count() <= width)
        .cloned()
        .unwrap_or_else(|| fit(options.last().map_or("", String::as_str), width, ellipsis))
}

impl Widget for Page<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let (app, theme) = (self.app, self.theme);
        let [header, rest] = analysis_layout(app, theme, (EDITOR, AGAINST), area, buf);
        let results = match &app.results {
            Some(results) if !app.ride_stopped() => results,
            Some(_) => {
                message(self.theme, ride_unsolved(app)).render(rest, buf);
                return;
            }
            None => {
                message(self.theme, unsolved(app, "ride analysis")).render(rest, buf);
                return;
            }
        };
        let ride = &results.ride;
        let s = match &ride.solution {
            Ok(s) => s,
            Err(e) => {
                self.header(ride, None, header.width).render(header, buf);
                message(self.theme, format!("No ride analysis: {e}")).render(rest, buf);
                return;
            }
        };
        self.header(ride, Some(s), header.width).render(header, buf);
        let wide = is_wide(area);
        let [chart, panel] = Layout::horizontal([
            Constraint::Fill(1),
            Constraint::Length(if wide { 60 } else { 48 }),
        ])
        .areas(rest);
        self.chart(s).draw(&self, chart, buf);
        self.panel(s, panel, wide).render(panel, buf);
    }
}

/// The fewest columns the road's name keeps in the header before the speed and method go.
const MIN_ROAD_COLUMNS: usize = 12;

impl Page<'_> {
    /// Road, speed, method, the cost J at the setup's dampers, of the winner and of J's own
    /// optimum, and whether the winner's travel fits; the road's details, then the method and
    /// the speed, are left out when the line is short.
    fn header(&self, ride: &Ride, s: Option<&Solution>, width: u16) -> Line<'static> {
        let theme = self.theme;
        let speed = format!("{} km/h", format_number(self.app.setup.ride.speed_kmh));
        let (middle, verdict) = match s {
            Some(s) => {
                let method = match (s.method(), s.enveloped()) {
                    (Method::FrequencyDomain, _) => "frequency domain",
                    (Method::TimeDomain, None) => "time domain",
                    (Method::TimeDomain, Some(_)) => "time domain, enveloped",
                };
                let costs = format!(
                    "J setup {} · case {} {} · optimum {}",
                    fixed(s.baseline.cost, 4),
                    s.best.number,
                    fixed(s.best.cost, 4),
                    fixed(s.j_optimum.metrics.cost, 4)
                );
                let verdict = if s.travel.pass() {
                    Span::styled("PASS", theme.title())
                } else {
                    Span::styled("FAIL", theme.error())
                };
                let compact = format!(
                    "J setup {} · case {} {} · opt. {}",
                    fixed(s.baseline.cost, 4),
                    s.best.number,
                    fixed(s.best.cost, 4),
                    fixed(s.j_optimum.metrics.cost, 4)
                );
                let choices = [
                    format!(" · {speed} · {method} · {costs} · travel "),
                    format!(" · {speed} · {costs} · travel "),
                    format!(" · {compact} · travel "),
                ];
                let fits = |m: &&String| {
                    m.chars().count() + verdict.content.chars().count() + MIN_ROAD_COLUMNS
                        <= width as usize
                };
                let middle = choices.iter().find(fits).unwrap_or(&choices[2]).clone();
                (middle, verdict)
            }
            None => (
                format!(" · {speed} · "),
                Span::styled("no solution", theme.error()),
            ),
        };
        let room = (width as usize)
            .saturating_sub(1 + middle.chars().count() + verdict.content.chars().count());
        let short = ride.road.split(',').next().unwrap_or_default().to_string();
        // Steps over the tyres' ELLIPS_MAX_STEP are kept longer than the road's details.
        let notes: String = s
            .iter()
            .flat_map(|s| s.road_notes())
            .map(|n| format!("; {n}"))
            .collect();
        // Where even the short road does not fit, the road's kind, and whether the tyres
        // envelop it, say the most in the fewest columns.
        let kind = ride.road.split(' ').next().unwrap_or_default();
        let mut options = vec![
            format!("{}{notes}", ride.road),
            format!("{short}{notes}"),
            short,
        ];
        if s.is_some_and(|s| s.enveloped().is_some()) {
            options.push(format!("{kind}, enveloped"));
        }
        let road = first_fitting(&options, room, theme.ellipsis());
        Line::from(vec![
            Span::styled(format!(" {road}{middle}"), theme.title()),
            verdict,
        ])
    }
}
