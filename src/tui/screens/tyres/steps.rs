//! The step-responses view: Fy after the slip-angle step and Fx after the slip-ratio step,
//! side by side, the steady Magic Formula against the slip relaxation and (Fx) the rigid ring,
//! with the relaxation length and the 63 % distances marked.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::widgets::Widget;

use super::{GLYPHS, note_on_border, number, wrapped_rows};
use crate::tui::theme::Theme;
use crate::tui::widgets::editor::message;
use crate::tui::widgets::plot::{Plot, Series, Y_LABELS};
use crate::tyre::analysis::{TRANSIENT_ALPHA_DEG, TRANSIENT_KAPPA, Transient};
use crate::tyre::ring::MAX_SAMPLES;
use crate::tyre::transient::{StepResponse, TransientPoint};

/// The curves' names: the stage-1 tyre (slip relaxation), the stage-2 tyre (the rigid ring's
/// Fx on the axle) and the steady Magic Formula at the stepped slip.
const RELAXED: &str = "relaxed";
const RING: &str = "rigid ring";
const STEADY: &str = "steady MF";
const X_LABEL: &str = "rolled distance, m";
/// Rows kept under the charts for why there is no rigid ring (or how its samples were thinned),
/// at most.
const REASON_ROWS: u16 = 3;

pub(super) fn render(theme: &Theme, t: &Transient, area: Rect, buf: &mut Buffer) {
    let reason = match &t.ring {
        Err(why) => Some(format!("No rigid ring on the Fx chart: {why}.")),
        Ok(ring) => (ring.kappa_step.thinning.as_ref())
            .map(|how| format!("The rigid ring is drawn from {how}, at most {MAX_SAMPLES} a run.")),
    };
    let reason_rows = reason
        .as_deref()
        .map_or(0, |r| wrapped_rows(r, area.width).min(REASON_ROWS));
    let [charts, below] =
        Layout::vertical([Constraint::Min(0), Constraint::Length(reason_rows)]).areas(area);
    let [left, right] = Layout::horizontal([Constraint::Fill(1); 2]).areas(charts);
    lateral(theme, t, left, buf);
    longitudinal(theme, t, right, buf);
    if let Some(reason) = reason {
        message(theme, reason).render(below, buf);
    }
}

/// Fy after the slip-angle step: the ring is in-plane, so the lateral force relaxes by the
/// slip lag alone, as the chart's note says.
fn lateral(theme: &Theme, t: &Transient, area: Rect, buf: &mut Buffer) {
    let r = &t.alpha_step;
    let (relaxed, steady) = (curve(r, |p| p.relaxed_n), curve(r, |p| p.steady_n));
    Plot {
        title: title(format!("Fy, N, α stepped {TRANSIENT_ALPHA_DEG}°"), r, area),
        x_label: X_LABEL,
        series: vec![
            series(theme, RELAXED, &relaxed, 0),
            series(theme, STEADY, &steady, 1),
        ],
        marks: marks(r),
        band: Vec::new(),
        theme,
    }
    .render(area, buf);
    let notes = [
        "the ring is in-plane only: the lateral response is the slip relaxation",
        "the ring is in-plane: Fy is the slip relaxation",
        "ring in-plane: Fy is slip lag only",
    ];
    note_on_border(theme, &notes.map(String::from), theme.dim(), area, buf);
}

/// Fx after the slip-ratio step: the slip relaxation, the rigid ring's force on the axle (when
/// the file makes a ring) and the steady force, with the ring's 63 % distance marked where it
/// falls in another column than the slip relaxation's.
fn longitudinal(theme: &Theme, t: &Transient, area: Rect, buf: &mut Buffer) {
    let r = &t.kappa_step;
    let ring = t.ring.as_ref().ok().map(|ring| &ring.kappa_step);
    let (relaxed, steady) = (curve(r, |p| p.relaxed_n), curve(r, |p| p.steady_n));
    let ring_curve = ring.map_or_else(Vec::new, |g| curve(g, |p| p.relaxed_n));
    let mut series = vec![series(theme, RELAXED, &relaxed, 0)];
    if ring.is_some() {
        series.push(self::series(theme, RING, &ring_curve, 2));
    }
    series.push(self::series(theme, STEADY, &steady, 1));
    let mut marks = marks(r);
    if let Some(g) = ring
        && let Some(d) = g.distance_63_m
        && r.distance_63_m
            .is_none_or(|own| apart(own, d, &series, area))
    {
        marks.push((d, "ring 63%".into()));
        marks.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    Plot {
        title: title(format!("Fx, N, κ stepped {TRANSIENT_KAPPA}"), r, area),
        x_label: X_LABEL,
        series,
        marks,
        band: Vec::new(),
        theme,
    }
    .render(area, buf);
    if let Some(g) = ring {
        let reach = reach(g);
        let sigma = number(g.sigma_m, 3);
        let notes = [
            format!("rigid ring on the axle: σ {sigma} m (Kxκ/c_x), {reach}"),
            format!("rigid ring: σ {sigma} m, {reach}"),
            format!("ring: {reach}"),
        ];
        note_on_border(theme, &notes, theme.dim(), area, buf);
    }
}

/// A chart's title: what stepped and the relaxation length, and the 63 % distance where the
/// chart at `area` has room for it.
fn title(stepped: String, r: &StepResponse, area: Rect) -> String {
    let short = format!("{stepped}: σ {} m", number(r.sigma_m, 3));
    let long = format!("{short}, {}", reach(r));
    if long.chars().count() + 4 <= usize::from(area.width) {
        long
    } else {
        short
    }
}

/// Where the response reaches 63 % of the steady force.
fn reach(r: &StepResponse) -> String {
    match r.distance_63_m {
        Some(d) => format!("63 % at {} m", number(d, 3)),
        None => "63 % not reached".into(),
    }
}

/// The samples of `r` as (rolled distance, force) points.
fn curve(r: &StepResponse, force: impl Fn(&TransientPoint) -> f64) -> Vec<(f64, f64)> {
    r.points.iter().map(|p| (p.s_m, force(p))).collect()
}

fn series<'a>(theme: &Theme, name: &'a str, points: &'a [(f64, f64)], i: usize) -> Series<'a> {
    Series {
        name,
        points,
        style: theme.series(i),
        glyph: GLYPHS[i],
    }
}

/// The relaxation length and the 63 % distance of a response.
fn marks(r: &StepResponse) -> Vec<(f64, String)> {
    let mut marks = vec![(r.sigma_m, "σ".to_string())];
    if let Some(d) = r.distance_63_m {
        marks.push((d, "63%".into()));
    }
    marks
}

/// Whether distances `a` and `b` fall in different columns of a chart drawn at `area` over
/// the distances `series` span.
fn apart(a: f64, b: f64, series: &[Series], area: Rect) -> bool {
    let span = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .filter(|x| x.is_finite())
        .fold(0.0, f64::max);
    let columns = f64::from(area.width.saturating_sub(2 + Y_LABELS).max(2) - 1);
    span > 0.0 && (a - b).abs() / span * columns >= 1.0
}
