//! The Tyres screen: every model of the selected axle overlaid at one load (Fy(α), Fx(κ),
//! Mz(α), friction circle), and the comparison table or the derivation of Fiala and Brush.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

use super::plot::{Plot, Series};
use crate::table::format_significant;
use crate::tui::app::{App, TyreView};
use crate::tui::theme::Theme;
use crate::tyre::analysis::{
    Curve, LoadCase, RELAXED_MF, TRANSIENT_ALPHA_DEG, TRANSIENT_KAPPA, TyreAnalysis,
};
use crate::tyre::axle::AxleTyres;

pub struct TyresScreen<'a> {
    pub app: &'a App,
    pub theme: &'a Theme,
}

/// Glyphs of the models in ASCII charts and legends, in model order.
const GLYPHS: [char; 4] = ['*', '+', 'o', 'x'];

/// Wide enough for all four charts at once.
fn is_wide(area: Rect) -> bool {
    area.width >= 110 && area.height >= 34
}

impl Widget for TyresScreen<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let (app, theme) = (self.app, self.theme);
        let Some(results) = &app.results else {
            let text = format!(
                "No tyre results: the setup breaks {} rule(s); they are listed on the Setup screen.",
                app.problems.len()
            );
            Paragraph::new(text)
                .style(theme.error())
                .wrap(Wrap { trim: true })
                .render(area, buf);
            return;
        };
        let analysis = &results.tyres;
        let view = app.tyre_view;
        let Some(case) = analysis.case(view.axle, view.load_factor()) else {
            return;
        };
        let table_height = if view.details {
            // Every derivation row and the wrapped list of defaulted coefficients, leaving the
            // chart at least six rows.
            let axle = analysis.axle(view.axle);
            let width = area.width.saturating_sub(2).max(1) as usize;
            let defaulted = defaulted_text(axle).chars().count().div_ceil(width);
            let rows = axle.matched.steps.len().div_ceil(2) + defaulted + 2;
            (rows as u16).min(area.height.saturating_sub(7))
        } else {
            3 + case.summaries.len() as u16
        };
        let [header, charts, table] = Layout::vertical([
            Constraint::Length(1),
            Constraint::Min(6),
            Constraint::Length(table_height),
        ])
        .areas(area);
        self.header(analysis, case, view).render(header, buf);
        if view.transient {
            self.transient(case, charts, buf);
        } else if is_wide(area) {
            let [top, bottom] = Layout::vertical([Constraint::Fill(1); 2]).areas(charts);
            let [a, b] = Layout::horizontal([Constraint::Fill(1); 2]).areas(top);
            let [c, d] = Layout::horizontal([Constraint::Fill(1); 2]).areas(bottom);
            for (chart, place) in [a, b, c, d].into_iter().enumerate() {
                self.chart(case, chart).render(place, buf);
            }
        } else {
            self.chart(case, view.chart).render(charts, buf);
        }
        if view.details {
            self.derivation(analysis, view, table.width)
                .render(table, buf);
        } else {
            self.comparison(case, is_wide(area)).render(table, buf);
        }
    }
}

impl TyresScreen<'_> {
    fn header(&self, analysis: &TyreAnalysis, case: &LoadCase, view: TyreView) -> Line<'static> {
        let axle = analysis.axle(view.axle);
        let file = match &axle.mf {
            Some(mf) => mf.format.label().to_string(),
            None => "no property file".into(),
        };
        let mut spans = vec![
            Span::styled(format!(" {} axle ", view.axle.name()), self.theme.title()),
            Span::raw(format!(
                "Fz {} N ({} × static) · {} bar · {} m/s · γ 0 · {file}   ",
                format_significant(case.fz_n, 4),
                view.load_factor(),
                format_significant(axle.pressure_pa / 1e5, 3),
                crate::tyre::axle::CURVE_SPEED_MPS,
            )),
        ];
        if let Some(clipped) = clipped(axle, case.fz_n) {
            spans.push(Span::styled(format!("{clipped}   "), self.theme.error()));
        }
        spans.push(Span::styled(
            "a axle · f load · c chart · d derivation · t transient",
            self.theme.dim(),
        ));
        Line::from(spans)
    }

    fn series<'a>(&self, curves: &'a [Curve], names: &[&'static str]) -> Vec<Series<'a>> {
        curves
            .iter()
            .map(|c| {
                let i = names.iter().position(|n| *n == c.model).unwrap_or(0);
                Series {
                    name: c.model,
                    points: &c.points,
                    style: self.theme.series(i),
                    glyph: GLYPHS[i % GLYPHS.len()],
                }
            })
            .collect()
    }

    fn chart<'a>(&'a self, case: &'a LoadCase, chart: usize) -> Plot<'a> {
        let names: Vec<&'static str> = case.summaries.iter().map(|s| s.model).collect();
        let (title, x_label, series) = match chart {
            0 => ("Fy(α), N", "α, deg", self.series(&case.fy_alpha, &names)),
            1 => ("Fx(κ), N", "κ", self.series(&case.fx_kappa, &names)),
            2 => (
                "Mz(α), N·m (models with Mz)",
                "α, deg",
                self.series(&case.mz_alpha, &names),
            ),
            _ => {
                let mut series: Vec<Series> = Vec::new();
                for c in &case.circle {
                    let i = names.iter().position(|n| *n == c.model).unwrap_or(0);
                    let first = !series.iter().any(|s| s.name == c.model);
                    series.push(Series {
                        name: if first { c.model } else { "" },
                        points: &c.points,
                        style: self.theme.series(i),
                        glyph: GLYPHS[i % GLYPHS.len()],
                    });
                }
                ("Fx against Fy, N, κ swept at α 2, 5, 10°", "Fy, N", series)
            }
        };
        Plot {
            title: title.into(),
            x_label,
            series,
            marks: Vec::new(),
            band: Vec::new(),
            theme: self.theme,
        }
    }

    /// Fy after the slip-angle step and Fx after the slip-ratio step, steady against relaxed,
    /// side by side, with the relaxation length and the 63 % distance marked.
    fn transient(&self, case: &LoadCase, area: Rect, buf: &mut Buffer) {
        let t = match &case.transient {
            Ok(t) => t,
            Err(why) => {
                Paragraph::new(format!("No transient view: {why}."))
                    .style(self.theme.error())
                    .wrap(Wrap { trim: true })
                    .render(area, buf);
                return;
            }
        };
        let [left, right] = Layout::horizontal([Constraint::Fill(1); 2]).areas(area);
        let steps = [
            (
                &t.alpha_step,
                format!("Fy, N, α stepped {TRANSIENT_ALPHA_DEG}°"),
            ),
            (&t.kappa_step, format!("Fx, N, κ stepped {TRANSIENT_KAPPA}")),
        ];
        for ((response, title), place) in steps.into_iter().zip([left, right]) {
            let steady: Vec<(f64, f64)> = response
                .points
                .iter()
                .map(|p| (p.s_m, p.steady_n))
                .collect();
            let relaxed: Vec<(f64, f64)> = response
                .points
                .iter()
                .map(|p| (p.s_m, p.relaxed_n))
                .collect();
            let mut marks = vec![(response.sigma_m, "σ".to_string())];
            if let Some(d) = response.distance_63_m {
                marks.push((d, "63%".into()));
            }
            Plot {
                title: format!("{title}: σ {} m", format_significant(response.sigma_m, 3)),
                x_label: "rolled distance, m",
                series: vec![
                    Series {
                        name: RELAXED_MF,
                        points: &relaxed,
                        style: self.theme.series(0),
                        glyph: GLYPHS[0],
                    },
                    Series {
                        name: "steady MF",
                        points: &steady,
                        style: self.theme.series(1),
                        glyph: GLYPHS[1],
                    },
                ],
                marks,
                band: Vec::new(),
                theme: self.theme,
            }
            .render(place, buf);
        }
    }

    fn comparison(&self, case: &LoadCase, wide: bool) -> Paragraph<'static> {
        let n = |v: f64| format_significant(v, 4);
        let mut head = format!(
            "{:<18}{:>8}{:>7}{:>8}{:>6}{:>8}{:>8}{:>7}{:>7}",
            "model", "Fx max", "κ", "|Fy|max", "α°", "Cα N/rd", "Cκ N", "|Mz|", "cost"
        );
        if wide {
            head.push_str(&format!(
                "{:>6}{:>5} {:<15}{}",
                "μx", "μy", "combined slip", "camber"
            ));
        }
        let mut lines = vec![Line::styled(head, self.theme.section())];
        for s in &case.summaries {
            let mz = s
                .peak_mz_nm
                .map_or_else(|| "none".to_string(), |v| format_significant(v, 3));
            let mut row = format!(
                "{:<18}{:>8}{:>7}{:>8}{:>6}{:>8}{:>8}{:>7}{:>7}",
                s.model,
                n(s.peak_fx_n),
                format_significant(s.kappa_at_peak_fx, 2),
                n(s.peak_fy_n),
                format_significant(s.alpha_at_peak_fy_rad.to_degrees(), 2),
                n(s.cornering_stiffness_n_per_rad),
                n(s.slip_stiffness_n),
                mz,
                format!("{:.0}ns", s.cost_ns),
            );
            if wide {
                let t = crate::tyre::tables::traits(s.model);
                row.push_str(&format!(
                    "{:>6}{:>5} {:<15}{}",
                    format_significant(s.peak_fx_n / case.fz_n, 3),
                    format_significant(s.peak_fy_n / case.fz_n, 3),
                    t.combined,
                    t.camber,
                ));
            }
            lines.push(Line::raw(row));
        }
        Paragraph::new(lines).block(
            Block::bordered()
                .border_set(self.theme.border())
                .title(" Comparison at this load (cost: measured per call) "),
        )
    }

    fn derivation(
        &self,
        analysis: &TyreAnalysis,
        view: TyreView,
        width: u16,
    ) -> Paragraph<'static> {
        let axle = analysis.axle(view.axle);
        let mut lines = vec![Line::styled(defaulted_text(axle), self.theme.dim())];
        let steps = &axle.matched.steps;
        let half = steps.len().div_ceil(2);
        let column = (width as usize).saturating_sub(4) / 2;
        for i in 0..half {
            let cell = |j: usize| {
                steps.get(j).map_or(String::new(), |s| {
                    let text = format!(
                        "{} {} = {} {}: {}",
                        s.model,
                        s.parameter,
                        format_significant(s.value, 4),
                        s.unit,
                        s.from
                    );
                    text.chars().take(column.saturating_sub(1)).collect()
                })
            };
            lines.push(Line::raw(format!(
                "{:<column$} {}",
                cell(i),
                cell(i + half)
            )));
        }
        Paragraph::new(lines).wrap(Wrap { trim: false }).block(
            Block::bordered()
                .border_set(self.theme.border())
                .title(format!(
                    " Fiala and Brush matched at the static load, {} N ",
                    format_significant(axle.static_load_n, 4)
                )),
        )
    }
}

/// What the property file left to the standard's defaults, for the derivation view.
fn defaulted_text(axle: &AxleTyres) -> String {
    match &axle.mf {
        Some(mf) if mf.defaulted.is_empty() => {
            format!("{}: every coefficient from the file", mf.format.label())
        }
        Some(mf) => format!(
            "{}: {} coefficients took the standard's default: {}",
            mf.format.label(),
            mf.defaulted.len(),
            mf.defaulted.join(" ")
        ),
        None => "no property file: Fiala and Brush are matched to the simple MF".into(),
    }
}

/// What the property file clips: the MF is evaluated at its range limits, so say so.
fn clipped(axle: &AxleTyres, fz_n: f64) -> Option<String> {
    let c = &axle.mf.as_ref()?.coefficients;
    let bar = |pa: f64| format_significant(pa / 1e5, 3);
    let mut said = Vec::new();
    if !(c.presmin..=c.presmax).contains(&axle.pressure_pa) {
        let at = axle.pressure_pa.clamp(c.presmin, c.presmax);
        said.push(format!(
            "MF at {} bar, the file's limit ({}-{} bar)",
            bar(at),
            bar(c.presmin),
            bar(c.presmax)
        ));
    }
    if fz_n > c.fzmax {
        said.push(format!("MF at FZMAX {} N", format_significant(c.fzmax, 4)));
    }
    (!said.is_empty()).then(|| said.join(" · "))
}
