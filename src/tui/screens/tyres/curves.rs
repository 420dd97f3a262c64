//! The steady charts of every model at one load: Fy(α), Fx(κ), Mz(α) and the friction circle,
//! all four on a wide terminal, else the one `c` selects.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::widgets::Widget;

use super::GLYPHS;
use crate::tui::theme::Theme;
use crate::tui::widgets::plot::{Plot, Series};
use crate::tyre::analysis::{Curve, LoadCase};

/// Draws the four charts in a 2 × 2 grid when `wide`, else chart `chart`.
pub(super) fn render(
    theme: &Theme,
    case: &LoadCase,
    chart: usize,
    wide: bool,
    area: Rect,
    buf: &mut Buffer,
) {
    if wide {
        let [top, bottom] = Layout::vertical([Constraint::Fill(1); 2]).areas(area);
        let [a, b] = Layout::horizontal([Constraint::Fill(1); 2]).areas(top);
        let [c, d] = Layout::horizontal([Constraint::Fill(1); 2]).areas(bottom);
        for (chart, place) in [a, b, c, d].into_iter().enumerate() {
            plot(theme, case, chart).render(place, buf);
        }
    } else {
        plot(theme, case, chart).render(area, buf);
    }
}

/// The models' curves, each in its model's style and glyph.
fn series<'a>(theme: &Theme, curves: &'a [Curve], names: &[&'static str]) -> Vec<Series<'a>> {
    curves
        .iter()
        .map(|c| {
            let i = names.iter().position(|n| *n == c.model).unwrap_or(0);
            Series {
                name: c.model,
                points: &c.points,
                style: theme.series(i),
                glyph: GLYPHS[i % GLYPHS.len()],
            }
        })
        .collect()
}

fn plot<'a>(theme: &'a Theme, case: &'a LoadCase, chart: usize) -> Plot<'a> {
    let names: Vec<&'static str> = case.summaries.iter().map(|s| s.model).collect();
    let (title, x_label, series) = match chart {
        0 => ("Fy(α), N", "α, deg", series(theme, &case.fy_alpha, &names)),
        1 => ("Fx(κ), N", "κ", series(theme, &case.fx_kappa, &names)),
        2 => (
            "Mz(α), N·m (models with Mz)",
            "α, deg",
            series(theme, &case.mz_alpha, &names),
        ),
        _ => {
            let mut series: Vec<Series> = Vec::new();
            for c in &case.circle {
                let i = names.iter().position(|n| *n == c.model).unwrap_or(0);
                let first = !series.iter().any(|s| s.name == c.model);
                series.push(Series {
                    name: if first { c.model } else { "" },
                    points: &c.points,
                    style: theme.series(i),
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
        theme,
    }
}
