//! The panels under the steady charts: the comparison of every model at this load, and the
//! derivation of Fiala and Brush from the axle's reference tyre.

use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Block, Paragraph, Wrap};

use super::against::base_summary;
use super::number;
use crate::compare::NONE;
use crate::tui::app::App;
use crate::tui::theme::Theme;
use crate::tui::widgets::against::Digits::Significant;
use crate::tui::widgets::against::signed;
use crate::tui::widgets::text::fit_words;
use crate::tyre::analysis::{LoadCase, Summary};
use crate::tyre::axle::AxleTyres;

/// Rows of the comparison: its border, the heading and one row a model.
pub(super) fn comparison_height(case: &LoadCase) -> u16 {
    3 + case.summaries.len() as u16
}

/// Rows of the derivation: every derivation row and the wrapped list of defaulted
/// coefficients, leaving the charts at least six rows of `area`.
pub(super) fn derivation_height(axle: &AxleTyres, area: Rect) -> u16 {
    let width = area.width.saturating_sub(2).max(1) as usize;
    let defaulted = defaulted_text(axle).chars().count().div_ceil(width);
    let rows = axle.matched().steps.len().div_ceil(2) + defaulted + 2;
    (rows as u16).min(area.height.saturating_sub(7))
}

/// Peaks, stiffnesses and (when `wide`) friction and capabilities of every model. With a
/// baseline, the difference of each model's peak |Fy| from the baseline's same model at its
/// load of this axle and factor (wide: of the peak Fx and the cornering stiffness too, in
/// the capabilities' place: they are the model's, the same on both sides).
pub(super) fn comparison(
    app: &App,
    theme: &Theme,
    case: &LoadCase,
    wide: bool,
) -> Paragraph<'static> {
    let n = |v: f64| number(v, 4);
    let against = app.baseline().is_some();
    let mut head = format!(
        "{:<18}{:>8}{:>7}{:>8}{:>6}{:>8}{:>8}{:>7}",
        "model", "Fx max", "κ", "|Fy|max", "α°", "Cα N/rd", "Cκ N", "|Mz|"
    );
    if wide {
        head.push_str(&format!("{:>6}{:>5}", "μx", "μy"));
    }
    match (wide, against) {
        (true, false) => head.push_str(&format!(" {:<15}{}", "combined slip", "camber")),
        (true, true) => head.push_str(&format!("{:>8}{:>8}{:>8}", "ΔFx", "Δ|Fy|", "ΔCα")),
        (false, true) => head.push_str(&format!("{:>8}", "Δ|Fy|")),
        (false, false) => {}
    }
    let mut lines = vec![Line::styled(head, theme.section())];
    for s in &case.summaries {
        let mz = s
            .peak_mz_nm
            .map_or_else(|| "none".to_string(), |v| number(v, 3));
        let mut row = format!(
            "{:<18}{:>8}{:>7}{:>8}{:>6}{:>8}{:>8}{:>7}",
            s.model,
            n(s.peak_fx_n),
            number(s.kappa_at_peak_fx, 2),
            n(s.peak_fy_n),
            number(s.alpha_at_peak_fy_rad.to_degrees(), 2),
            n(s.cornering_stiffness_n_per_rad),
            n(s.slip_stiffness_n),
            mz,
        );
        if wide {
            let [mu_x, mu_y] = case.friction(s);
            row.push_str(&format!("{:>6}{:>5}", number(mu_x, 3), number(mu_y, 3)));
        }
        let base = base_summary(app, case, s.model);
        let delta = |read: fn(&Summary) -> f64| match base {
            Some(b) if (read(s) - read(b)).is_finite() => signed(
                read(s) - read(b),
                read(s).abs().max(read(b).abs()),
                Significant(4),
            ),
            Some(_) => NONE.into(),
            None if app.baseline().is_some_and(|b| b.is_partial()) => "…".into(),
            None => NONE.into(),
        };
        match (wide, against) {
            (true, false) => {
                let t = crate::tyre::tables::traits(s.model);
                row.push_str(&format!(" {:<15}{}", t.combined, t.camber));
            }
            (true, true) => row.push_str(&format!(
                "{:>8}{:>8}{:>8}",
                delta(|s| s.peak_fx_n),
                delta(|s| s.peak_fy_n),
                delta(|s| s.cornering_stiffness_n_per_rad)
            )),
            (false, true) => row.push_str(&format!("{:>8}", delta(|s| s.peak_fy_n))),
            (false, false) => {}
        }
        lines.push(Line::raw(row));
    }
    Paragraph::new(lines).block(
        Block::bordered()
            .border_set(theme.border())
            .title(" Comparison at this load (cost per call: cargo bench --bench tyres) "),
    )
}

/// How Fiala and Brush were matched, in two columns of a panel `width` wide.
pub(super) fn derivation(theme: &Theme, axle: &AxleTyres, width: u16) -> Paragraph<'static> {
    let mut lines = vec![Line::styled(defaulted_text(axle), theme.dim())];
    let steps = &axle.matched().steps;
    let half = steps.len().div_ceil(2);
    let column = (width as usize).saturating_sub(4) / 2;
    for i in 0..half {
        let cell = |j: usize| {
            steps.get(j).map_or(String::new(), |s| {
                let text = format!(
                    "{} {} = {} {}: {}",
                    s.model,
                    s.parameter,
                    number(s.value, 4),
                    s.unit,
                    s.from
                );
                fit_words(&text, column.saturating_sub(1), theme.ellipsis())
            })
        };
        lines.push(Line::raw(format!(
            "{:<column$} {}",
            cell(i),
            cell(i + half)
        )));
    }
    Paragraph::new(lines).wrap(Wrap { trim: false }).block(
        Block::bordered().border_set(theme.border()).title(format!(
            " Fiala and Brush matched at the static load, {} N ",
            number(axle.static_load_n, 4)
        )),
    )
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
