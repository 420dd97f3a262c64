//! The Ride screen (issue 5 §3): a header with the road and the verdict, the compact editor, a
//! chart (the cost metrics against Cf or Cr through the winner, or |H(f)|) and one panel of
//! tables: the per-metric optima with the ranking matrix, the ranking list, the winner's cost
//! terms with the travel check, or the modes with the theoretical 0.4·Cc dampers.
//!
//! Everything drawn comes from `results.ride`; dampers are shown in N·s/mm.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget};

use super::editor::{analysis_layout, message, unsolved};
use super::plot::{Plot, Series, Y_LABELS};
use super::text::fit;
use crate::ride::optimise::Bound;
use crate::ride::ranking::{Case, Ranking, Source};
use crate::ride::{Method, OUTPUT_UNITS, Ride, Solution};
use crate::setup::fields::format_number;
use crate::table::format_significant;
use crate::tui::app::{App, RideView, Screen};
use crate::tui::theme::Theme;

pub struct RideScreen<'a> {
    pub app: &'a App,
    pub theme: &'a Theme,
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

/// A damper given in N·s/m, shown in N·s/mm.
fn damper(ns_per_m: f64) -> String {
    sig(ns_per_m / 1e3, 3)
}

/// A difference to 3 significant figures with its sign.
fn signed(v: f64) -> String {
    if v > 0.0 {
        format!("+{}", sig(v, 3))
    } else {
        sig(v, 3)
    }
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

impl Widget for RideScreen<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let (app, theme) = (self.app, self.theme);
        let [header, rest] = analysis_layout(app, theme, Screen::Ride, area, buf);
        let Some(results) = &app.results else {
            message(self.theme, unsolved(app, "ride analysis")).render(rest, buf);
            return;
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

impl RideScreen<'_> {
    /// Road, speed, method, the winner and its cost J, and whether its travel fits; the road's
    /// details are left out when the line is short.
    fn header(&self, ride: &Ride, s: Option<&Solution>, width: u16) -> Line<'static> {
        let theme = self.theme;
        let speed = format!("{} km/h", format_number(self.app.setup.ride.speed_kmh));
        let (middle, verdict) = match s {
            Some(s) => {
                let method = match (s.method, &s.enveloped) {
                    (Method::FrequencyDomain, _) => "frequency domain",
                    (Method::TimeDomain, None) => "time domain",
                    (Method::TimeDomain, Some(_)) => "time domain, enveloped",
                };
                let best = format!("case {} J {}", s.best.number, fixed(s.best.cost, 4));
                let verdict = if s.travel.pass() {
                    Span::styled("PASS", theme.title())
                } else {
                    Span::styled("FAIL", theme.error())
                };
                (format!(" · {speed} · {method} · {best} · travel "), verdict)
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
        let options = [
            format!("{}{notes}", ride.road),
            format!("{short}{notes}"),
            short,
        ];
        let road = first_fitting(&options, room, theme.ellipsis());
        Line::from(vec![
            Span::styled(format!(" {road}{middle}"), theme.title()),
            verdict,
        ])
    }

    /// The chart `c` selects.
    fn chart(&self, s: &Solution) -> Chart {
        match self.app.ride_view.chart {
            axle @ (0 | 1) => self.sweep(s, axle),
            _ => self.transfer(s),
        }
    }

    /// RMS/RMS min of the cost metrics and J along one damper, the other held at the
    /// winner's; the winner's and the setup's dampers marked.
    fn sweep(&self, s: &Solution, axle: usize) -> Chart {
        let sweep = &s.sweeps[axle];
        let r = &s.ranking;
        let x: Vec<f64> = sweep.dampers_ns_per_m.iter().map(|c| c / 1e3).collect();
        let along = |y: &dyn Fn(&[f64; 6]) -> f64| -> Vec<(f64, f64)> {
            x.iter()
                .zip(&sweep.rms)
                .map(|(x, rms)| (*x, y(rms)))
                .collect()
        };
        let mut curves: Vec<Curve> = (0..4)
            .map(|m| Curve::metric(m, self.theme, along(&|rms| rms[m] / r.minima[m])))
            .collect();
        curves.push(Curve {
            glyph: 'J',
            names: ["J cost".into(), "J".into()],
            style: Style::new().add_modifier(Modifier::BOLD),
            points: x.iter().copied().zip(sweep.cost.iter().copied()).collect(),
        });
        let (name, held) = (DAMPER_NAMES[axle], DAMPER_NAMES[1 - axle]);
        let held_at = damper(sweep.held_ns_per_m);
        Chart {
            titles: vec![
                format!("RMS/RMS min and J against {name}, {held} held at {held_at} N·s/mm"),
                format!("RMS/RMS min against {name}, {held} {held_at}"),
                format!("RMS/min against {name}"),
            ],
            x_label: if axle == 0 {
                "Cf, N·s/mm"
            } else {
                "Cr, N·s/mm"
            },
            curves,
            marks: vec![
                (s.best.dampers[axle] / 1e3, "best".into()),
                (s.baseline.dampers[axle] / 1e3, "setup".into()),
            ],
        }
    }

    /// |H(f)| of the cost metrics at the winner's dampers, each over its own peak, against
    /// log10 f; the modes' frequencies marked.
    fn transfer(&self, s: &Solution) -> Chart {
        let t = &s.transfer;
        let curves = (0..4)
            .map(|m| {
                let peak = t
                    .magnitude
                    .iter()
                    .map(|h| h[m])
                    .filter(|h| h.is_finite())
                    .fold(0.0, f64::max);
                let points = t
                    .f_hz
                    .iter()
                    .zip(&t.magnitude)
                    .map(|(f, h)| (f.log10(), h[m] / peak))
                    .collect();
                Curve::metric(m, self.theme, points)
            })
            .collect();
        Chart {
            titles: vec![
                "|H(f)|/peak at the best dampers, road under the front wheel".into(),
                "|H(f)|/peak at the best dampers".into(),
                "|H(f)|/peak".into(),
            ],
            x_label: "log10(f/Hz)",
            curves,
            marks: s
                .best_modes
                .iter()
                .map(|m| (m.f_hz.log10(), sig(m.f_hz, 2)))
                .collect(),
        }
    }

    /// The panel `d` selects.
    fn panel(&self, s: &Solution, area: Rect, wide: bool) -> Paragraph<'static> {
        let which = self.app.ride_view.table;
        let next = RideView::TABLES[(which + 1) % RideView::TABLES.len()];
        let mut block = Block::bordered()
            .border_set(self.theme.border())
            .title(format!(" {} (d: {next}) ", RideView::TABLES[which]));
        let width = area.width.saturating_sub(2) as usize;
        let lines = match which {
            0 => {
                block = block.title_bottom(self.matrix_legend(&s.ranking, width));
                self.matrix(s, width, wide)
            }
            1 => self.list(&s.ranking, area.height.saturating_sub(3) as usize, wide),
            2 => self.winner(s, width),
            _ => self.modes(s),
        };
        Paragraph::new(lines).block(block)
    }

    fn heading(&self, cells: &[&str], widths: &[usize]) -> Line<'static> {
        Line::styled(
            row(cells, widths, self.theme.ellipsis()),
            self.theme.section(),
        )
    }

    /// The mark drawn after a matrix cost and its style: best three, worst three.
    fn mark(&self, mark: &str) -> (char, Style) {
        match (mark, self.theme.ascii) {
            ("best", false) => ('▲', self.theme.title()),
            ("best", true) => ('+', self.theme.title()),
            ("worst", false) => ('▼', self.theme.error()),
            ("worst", true) => ('-', self.theme.error()),
            _ => (' ', Style::new()),
        }
    }

    fn matrix_legend(&self, r: &Ranking, width: usize) -> String {
        let (best, worst) = (self.mark("best").0, self.mark("worst").0);
        let mut legend = format!(" {best} best three  {worst} worst three  C in N·s/mm ");
        let between = r
            .cf_values
            .iter()
            .chain(&r.cr_values)
            .find_map(|(_, s)| match s {
                Source::Between(a, b) => Some((*s, *a, *b)),
                Source::Optimum(_) => None,
            });
        if let Some((source, a, b)) = between {
            let extra = format!(
                " {} half-way {}-{} ",
                source_tag(source, self.theme.ascii),
                METRICS[a].1,
                METRICS[b].1
            );
            let extra = if legend.chars().count() + extra.chars().count() < width {
                extra
            } else {
                format!(" {} half-way ", source_tag(source, self.theme.ascii))
            };
            if legend.chars().count() + extra.chars().count() < width {
                legend += &extra;
            }
        }
        legend
    }

    /// The per-metric optima above the cost matrix (rows Cf, columns Cr, the dampers in the
    /// optima's order with the refinement's value after the first of its pair).
    fn matrix(&self, s: &Solution, width: usize, wide: bool) -> Vec<Line<'static>> {
        let (theme, r) = (self.theme, &s.ranking);
        let e = theme.ellipsis();
        let n = r.cr_values.len();
        let cell = if 12 + n * 8 <= width { 8 } else { 7 };
        let tag = if 12 + n * cell <= width { 6 } else { 5 };
        let optima_widths = [tag, 6, 6, 13, width.saturating_sub(tag + 25)];
        let mut lines = vec![self.heading(
            &["metric", "Cf", "Cr", "min RMS", "on edge"],
            &optima_widths,
        )];
        for o in &s.optima {
            let edge: Vec<String> = o
                .bounds
                .iter()
                .zip(AXLES)
                .filter_map(|(b, axle)| {
                    b.map(|b| match b {
                        Bound::Min => format!("{axle} ζ min"),
                        Bound::Max => format!("{axle} ζ max"),
                    })
                })
                .collect();
            let edge = if edge.is_empty() {
                "no".into()
            } else {
                edge.join(", ")
            };
            let cells = [
                METRICS[o.metric].1.to_string(),
                damper(o.dampers[0]),
                damper(o.dampers[1]),
                format!("{} {}", sig(o.rms, 4), OUTPUT_UNITS[o.metric]),
                edge,
            ];
            lines.push(Line::raw(row(&cells, &optima_widths, e)));
        }
        let mut head = vec![Span::styled(
            format!("{:<w$}", "J: Cf╲Cr", w = tag + 6),
            theme.section(),
        )];
        head.extend(
            r.cr_values.iter().map(|(cr, _)| {
                Span::styled(format!("{:>cell$}", damper(*cr) + " "), theme.section())
            }),
        );
        lines.push(Line::from(head));
        if wide {
            let mut tags = format!("{:tag$}", "");
            for (_, source) in &r.cr_values {
                tags += &format!("{:>cell$}", source_tag(*source, theme.ascii) + " ");
            }
            lines.push(Line::styled(tags, theme.dim()));
        }
        for (cf, source) in &r.cf_values {
            let label = [source_tag(*source, theme.ascii), damper(*cf)];
            let mut spans = vec![Span::raw(row(&label, &[tag, 6], e))];
            spans.extend(r.cr_values.iter().map(|(cr, _)| match r.at(*cf, *cr) {
                Some(c) => {
                    let (mark, style) = self.mark(r.mark(c));
                    let text = format!("{}{mark}", fixed(c.cost, cell - 4));
                    Span::styled(format!("{text:>cell$}"), style)
                }
                None => Span::styled(format!("{:>cell$}", "n/a "), theme.dim()),
            }));
            lines.push(Line::from(spans));
        }
        lines
    }

    /// The cases from the lowest cost, the middle left out when `rows` is too few.
    fn list(&self, r: &Ranking, rows: usize, wide: bool) -> Vec<Line<'static>> {
        let e = self.theme.ellipsis();
        // An empty first cell: every column, the rank's too, is right-aligned.
        let mut widths = vec![0, 3, 5, 10, 10, 8];
        let mut head = vec!["", "#", "case", "Cf N·s/mm", "Cr N·s/mm", "J"];
        if wide {
            widths.extend([8, 8]);
            head.extend(["Cf from", "Cr from"]);
        }
        let mut lines = vec![self.heading(&head, &widths)];
        let sorted = r.sorted();
        let line = |c: &Case| {
            let mut cells = vec![
                String::new(),
                c.rank.to_string(),
                c.number.to_string(),
                damper(c.dampers[0]),
                damper(c.dampers[1]),
                fixed(c.cost, 4),
            ];
            if wide {
                cells.extend(c.sources.map(|s| source_tag(s, self.theme.ascii)));
            }
            let mark = r.mark(c);
            Line::from(vec![
                Span::raw(row(&cells, &widths, e)),
                Span::styled(format!(" {mark}"), self.mark(mark).1),
            ])
        };
        if sorted.len() <= rows {
            lines.extend(sorted.iter().map(|c| line(c)));
            return lines;
        }
        // The best first, then the worst three after a line saying what is left out.
        let top = rows.saturating_sub(4);
        let bottom = sorted.len().saturating_sub(3).max(top);
        lines.extend(sorted[..top].iter().map(|c| line(c)));
        let dots = if self.theme.ascii { ":" } else { "⋮" };
        lines.push(Line::styled(
            format!("{dots:>3} ranks {}-{bottom} left out", top + 1),
            self.theme.dim(),
        ));
        lines.extend(sorted[bottom..].iter().map(|c| line(c)));
        lines
    }

    /// The winner's cost terms (the portfolio's case-20 table) and its travel check.
    fn winner(&self, s: &Solution, width: usize) -> Vec<Line<'static>> {
        let (theme, r, best) = (self.theme, &s.ranking, &s.best);
        let e = theme.ellipsis();
        let widths = [13, 7, 7, 7, 5, 7];
        let mut lines = vec![
            Line::styled(
                format!(
                    "case {}: Cf {} Cr {} N·s/mm, J {}",
                    best.number,
                    damper(best.dampers[0]),
                    damper(best.dampers[1]),
                    fixed(best.cost, 4)
                ),
                theme.title(),
            ),
            self.heading(
                &["metric, unit", "RMS", "min", "ratio", "w", "term"],
                &widths,
            ),
        ];
        for m in 0..4 {
            let ratio = best.rms[m] / r.minima[m];
            let cells = [
                format!("{} {}", METRICS[m].0, OUTPUT_UNITS[m]),
                sig(best.rms[m], 5),
                sig(r.minima[m], 5),
                fixed(ratio, 4),
                fixed(r.weights[m], 2),
                fixed(r.weights[m] * ratio, 4),
            ];
            lines.push(Line::raw(row(&cells, &widths, e)));
        }
        let total = [
            "J = Σ term".to_string(),
            String::new(),
            String::new(),
            String::new(),
            fixed(r.weights.iter().sum(), 2),
            fixed(best.cost, 4),
        ];
        lines.push(Line::styled(row(&total, &widths, e), theme.title()));
        let widths = [10, 6, 6, 8, 10];
        lines.push(self.heading(&["travel mm", "RMS", "3σ", "largest", "clearance"], &widths));
        for (axle, a) in [("front", &s.travel.front), ("rear", &s.travel.rear)] {
            let cells = [
                axle.to_string(),
                mm(a.rms_m),
                mm(a.three_sigma_m),
                mm(a.largest_m),
                mm(a.clearance_m),
            ];
            let verdict = if a.pass {
                Span::styled(" PASS", theme.title())
            } else {
                Span::styled(" FAIL", theme.error())
            };
            lines.push(Line::from(vec![
                Span::raw(row(&cells, &widths, e)),
                verdict,
            ]));
        }
        lines.push(Line::styled(fit(&s.travel.run, width, e), theme.dim()));
        lines
    }

    /// Modal f and ζ beside the nominal ζ (c/Cc), at the setup's and the winner's dampers;
    /// then the setup's, the theoretical and the winner's dampers with their cost J.
    fn modes(&self, s: &Solution) -> Vec<Line<'static>> {
        let e = self.theme.ellipsis();
        let widths = [15, 6, 6, 7, 6, 6];
        let mut lines = vec![
            self.heading(&["", "setup dampers", "best"], &[15, 19, 12]),
            self.heading(&["mode", "f Hz", "ζ", "ζ nom", "f Hz", "ζ"], &widths),
        ];
        for m in &s.modes {
            let best = s.best_modes.iter().find(|b| b.name == m.name);
            let cells = [
                m.name.to_string(),
                sig(m.f_hz, 4),
                fixed(m.zeta, 3),
                fixed(m.nominal_zeta, 3),
                best.map_or("n/a".into(), |b| sig(b.f_hz, 4)),
                best.map_or("n/a".into(), |b| fixed(b.zeta, 3)),
            ];
            lines.push(Line::raw(row(&cells, &widths, e)));
        }
        lines.push(Line::raw(""));
        let widths = [10, 8, 8, 8, 12];
        let theory = &s.theory;
        let cc = format!("{}·Cc", format_number(theory.zeta));
        let difference = format!("best−{cc}");
        lines.push(self.heading(&["N·s/mm", "setup", &cc, "best", &difference], &widths));
        for (j, axle) in AXLES.iter().enumerate() {
            let cells = [
                axle.to_string(),
                damper(s.baseline.dampers[j]),
                damper(theory.metrics.dampers[j]),
                damper(s.best.dampers[j]),
                signed(theory.difference_ns_per_m[j] / 1e3),
            ];
            lines.push(Line::raw(row(&cells, &widths, e)));
        }
        let costs = [
            "J".to_string(),
            fixed(s.baseline.cost, 4),
            fixed(theory.metrics.cost, 4),
            fixed(s.best.cost, 4),
        ];
        lines.push(Line::raw(row(&costs, &widths, e)));
        lines
    }
}

/// One curve of a chart and its legend entry.
struct Curve {
    glyph: char,
    /// Legend names, long and short; each starts with the glyph.
    names: [String; 2],
    style: Style,
    points: Vec<(f64, f64)>,
}

impl Curve {
    /// Cost metric `m`'s curve.
    fn metric(m: usize, theme: &Theme, points: Vec<(f64, f64)>) -> Curve {
        let (name, tag, glyph) = METRICS[m];
        let capital = |word: &str| format!("{glyph}{}", &word[1..]);
        Curve {
            glyph,
            names: [capital(name), capital(tag)],
            style: theme.series(m),
            points,
        }
    }
}

/// A chart before drawing: the plot's curves (in legend order; the last is drawn on top) and
/// marks, with titles from long to short.
struct Chart {
    titles: Vec<String>,
    x_label: &'static str,
    curves: Vec<Curve>,
    marks: Vec<(f64, String)>,
}

impl Chart {
    /// The plot, with the legend written over its bottom border (the plot's own legend row
    /// holds the marks' labels).
    fn draw(mut self, screen: &RideScreen, area: Rect, buf: &mut Buffer) {
        let theme = screen.theme;
        let next = RideView::CHARTS[(screen.app.ride_view.chart + 1) % RideView::CHARTS.len()];
        let room = area.width.saturating_sub(4) as usize;
        let title = first_fitting(&self.titles, room, theme.ellipsis());
        let hint = format!(" (c: {next})");
        let title = if title.chars().count() + hint.chars().count() <= room {
            title + &hint
        } else {
            title
        };
        self.join_close_marks(area.width.saturating_sub(2 + Y_LABELS) as f64);
        Plot {
            title,
            x_label: self.x_label,
            // The plot draws its first series on top.
            series: self
                .curves
                .iter()
                .rev()
                .map(|c| Series {
                    name: "",
                    points: &c.points,
                    style: c.style,
                    glyph: c.glyph,
                })
                .collect(),
            marks: std::mem::take(&mut self.marks),
            band: Vec::new(),
            theme,
        }
        .render(area, buf);
        if area.height >= 2 && area.width > 4 {
            let legend = self.legend(room);
            buf.set_line(area.x + 2, area.bottom() - 1, &legend, room as u16);
        }
    }

    /// Sorts the marks and joins the labels of those too close for both ("best/setup", a
    /// repeated label once), as the plot leaves out a label that would run into the one before.
    fn join_close_marks(&mut self, columns: f64) {
        let xs = self.curves.iter().flat_map(|c| &c.points).map(|p| p.0);
        let (lo, hi) = xs
            .filter(|x| x.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(x), hi.max(x))
            });
        let column = |x: f64| (x - lo) / (hi - lo) * (columns - 1.0);
        self.marks.retain(|(x, _)| x.is_finite());
        self.marks.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut joined: Vec<(f64, String)> = Vec::new();
        for (x, label) in std::mem::take(&mut self.marks) {
            match joined.iter_mut().rev().find(|(_, l)| !l.is_empty()) {
                Some((at, first))
                    if column(x) - column(*at) < first.chars().count() as f64 + 1.0
                        && first.split('/').any(|part| part == label) =>
                {
                    joined.push((x, String::new()));
                }
                Some((at, first))
                    if column(x) - column(*at) < first.chars().count() as f64 + 1.0
                        && column(*at)
                            + (first.chars().count() + label.chars().count() + 1) as f64
                            <= columns =>
                {
                    *first = format!("{first}/{label}");
                    joined.push((x, String::new()));
                }
                _ => joined.push((x, label)),
            }
        }
        self.marks = joined;
    }

    /// ` Rear patch Front patch … `, each name in its curve's style; short names when the long
    /// ones do not fit `width`.
    fn legend(&self, width: usize) -> Line<'static> {
        let length = |k: usize| -> usize {
            self.curves
                .iter()
                .map(|c| c.names[k].chars().count() + 1)
                .sum()
        };
        let k = usize::from(length(0) + 1 > width);
        let mut spans = vec![Span::raw(" ")];
        for c in &self.curves {
            spans.push(Span::styled(c.names[k].clone(), c.style));
            spans.push(Span::raw(" "));
        }
        Line::from(spans)
    }
}
