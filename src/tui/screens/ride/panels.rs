//! The Ride screen's panels: the per-metric optima with the ranking matrix, the ranking list,
//! the winner's cost terms with the travel check, and the modes with the 0.4·Cc dampers.

use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph};

use super::RideScreen;
use super::{AXLES, METRICS, Page, damper, fixed, mm, row, sig, source_tag};
use crate::compare::NONE;
use crate::ride::keys;
use crate::ride::optimise::Bound;
use crate::ride::ranking::{Case, Ranking, Source};
use crate::ride::{OUTPUT_UNITS, Solution};
use crate::setup::fields::format_number;
use crate::table::Cell;
use crate::tui::widgets::against::{Digits, table_delta};
use crate::tui::widgets::text::fit;

impl Page<'_> {
    /// The panel `d` selects.
    pub(super) fn panel(&self, s: &Solution, area: Rect, wide: bool) -> Paragraph<'static> {
        let which = self.view.table;
        let next = RideScreen::TABLES[(which + 1) % RideScreen::TABLES.len()];
        let mut block = Block::bordered()
            .border_set(self.theme.border())
            .title(format!(" {} (d: {next}) ", RideScreen::TABLES[which]));
        let width = area.width.saturating_sub(2) as usize;
        let lines = match which {
            0 => {
                block = block.title_bottom(self.matrix_legend(&s.ranking, width));
                self.matrix(s, width, wide)
            }
            1 => self.list(&s.ranking, area.height.saturating_sub(3) as usize, wide),
            2 => self.winner(s, width, area.height.saturating_sub(2) as usize),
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
            (keys::BEST_MARK, false) => ('▲', self.theme.title()),
            (keys::BEST_MARK, true) => ('+', self.theme.title()),
            (keys::WORST_MARK, false) => ('▼', self.theme.error()),
            (keys::WORST_MARK, true) => ('-', self.theme.error()),
            _ => (' ', Style::new()),
        }
    }

    fn matrix_legend(&self, r: &Ranking, width: usize) -> String {
        let (best, worst) = (self.mark(keys::BEST_MARK).0, self.mark(keys::WORST_MARK).0);
        let mut legend = format!(" {best} best three  {worst} worst three  C in N·s/m ");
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
        // With a baseline, the difference of each minimum from the baseline's takes the
        // place of the box edge.
        let optima = self
            .app
            .results
            .as_ref()
            .and_then(|r| r.ride.tables.iter().find(|t| t.id == keys::OPTIMA_TABLE));
        let against = self.app.baseline().is_some();
        let last = if against { "Δ min RMS" } else { "on edge" };
        let mut lines =
            vec![self.heading(&["metric", "Cf", "Cr", "min RMS", last], &optima_widths)];
        for (k, o) in s.optima.iter().enumerate() {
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
                match optima.and_then(|t| Some((t, t.rows.get(k)?))) {
                    Some((t, row)) if against => table_delta(
                        self.app,
                        t,
                        row,
                        (&[keys::METRIC], keys::RMS_MIN),
                        Digits::Significant(4),
                    )
                    .unwrap_or_default(),
                    _ if against => NONE.into(),
                    _ => edge,
                },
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
        let mut head = vec!["", "#", "case", "Cf N·s/m", "Cr N·s/m", "J"];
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

    /// The winner's cost terms (the portfolio's case-20 table) and its travel check; where
    /// `rows` leave room, J's own optimum and what J is measured against, below the terms.
    fn winner(&self, s: &Solution, width: usize, rows: usize) -> Vec<Line<'static>> {
        let (theme, r, best) = (self.theme, &s.ranking, &s.best);
        let e = theme.ellipsis();
        let widths = [13, 7, 7, 7, 5, 7];
        let mut lines = vec![
            Line::styled(
                format!(
                    "case {}: Cf {} Cr {} N·s/m, J {}",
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
        let optimum = &s.j_optimum.metrics;
        let mut cost_notes = vec![Line::styled(
            fit(
                &format!(
                    "J optimum: Cf {} Cr {} N·s/m, J {}",
                    damper(optimum.dampers[0]),
                    damper(optimum.dampers[1]),
                    fixed(optimum.cost, 4)
                ),
                width,
                e,
            ),
            theme.title(),
        )];
        cost_notes.push(Line::styled(
            fit(
                &format!(
                    "J is against this car's own minima; to compare cars, weighted RMS {}",
                    sig(s.baseline.weighted_rms, 4)
                ),
                width,
                e,
            ),
            theme.dim(),
        ));
        let mut travel = Vec::new();
        let widths = [10, 6, 6, 8, 10];
        travel.push(self.heading(&["travel mm", "RMS", "3σ", "largest", "clearance"], &widths));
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
            travel.push(Line::from(vec![
                Span::raw(row(&cells, &widths, e)),
                verdict,
            ]));
        }
        travel.push(Line::styled(fit(&s.travel.run, width, e), theme.dim()));
        let room = rows.saturating_sub(lines.len() + travel.len());
        lines.extend(cost_notes.into_iter().take(room));
        lines.extend(travel);
        lines
    }

    /// Modal f and ζ beside the nominal ζ (c/Cc), at the setup's and the winner's dampers
    /// (with a baseline: the setup's, each with its difference from the baseline's same mode,
    /// in the winner's and the nominal ζ's place); then the setup's, the theoretical and the winner's dampers with
    /// their cost J.
    fn modes(&self, s: &Solution) -> Vec<Line<'static>> {
        // With a baseline: each difference has a column as wide as its value and a space.
        const AGAINST_WIDTHS: [usize; 5] = [15, 6, 7, 6, 7];
        let e = self.theme.ellipsis();
        let widths = [15, 6, 6, 7, 6, 6];
        let against = self.app.baseline().is_some();
        let mut lines = if against {
            vec![
                self.heading(&["", "setup dampers, Δ from base"], &[15, 27]),
                self.heading(&["mode", "f Hz", "Δ f", "ζ", "Δ ζ"], &AGAINST_WIDTHS),
            ]
        } else {
            vec![
                self.heading(&["", "setup dampers", "best"], &[15, 19, 12]),
                self.heading(&["mode", "f Hz", "ζ", "ζ nom", "f Hz", "ζ"], &widths),
            ]
        };
        let table = self
            .app
            .results
            .as_ref()
            .and_then(|r| r.ride.tables.iter().find(|t| t.id == keys::MODES_TABLE));
        let delta = |mode: &str, key: &str, digits: Digits| {
            let row = table.and_then(|t| {
                let row = t
                    .rows
                    .iter()
                    .find(|r| t.cell(r, keys::MODE) == Cell::from(mode))?;
                Some((t, row))
            });
            match row {
                Some((t, row)) => {
                    table_delta(self.app, t, row, (&[keys::MODE], key), digits).unwrap_or_default()
                }
                None => NONE.into(),
            }
        };
        for m in &s.modes {
            let cells = if against {
                [
                    m.name.to_string(),
                    sig(m.f_hz, 4),
                    delta(m.name, keys::F_HZ, Digits::Significant(4)),
                    fixed(m.zeta, 3),
                    delta(m.name, keys::ZETA, Digits::Decimals(3)),
                ]
                .to_vec()
            } else {
                let best = s.best_modes.iter().find(|b| b.name == m.name);
                [
                    m.name.to_string(),
                    sig(m.f_hz, 4),
                    fixed(m.zeta, 3),
                    fixed(m.nominal_zeta, 3),
                    best.map_or("n/a".into(), |b| sig(b.f_hz, 4)),
                    best.map_or("n/a".into(), |b| fixed(b.zeta, 3)),
                ]
                .to_vec()
            };
            let widths: &[usize] = if against { &AGAINST_WIDTHS } else { &widths };
            lines.push(Line::raw(row(&cells, widths, e)));
        }
        lines.push(Line::raw(""));
        let widths = [10, 8, 8, 8, 12];
        let theory = &s.theory;
        let cc = format!("{}·Cc", format_number(theory.zeta));
        let difference = format!("best−{cc}");
        lines.push(self.heading(&["N·s/m", "setup", &cc, "best", &difference], &widths));
        for (j, axle) in AXLES.iter().enumerate() {
            let cells = [
                axle.to_string(),
                damper(s.baseline.dampers[j]),
                damper(theory.metrics.dampers[j]),
                damper(s.best.dampers[j]),
                format!("{:+.0}", theory.difference_ns_per_m[j]),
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
