//! The Handling screen's charts: step steer, yaw-rate gain against speed, trim.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

use super::{NO_SPEED, number};
use crate::handling::tables::{NO_STEADY_STATE, NO_TYRE_CURVE, NOT_FINITE, NOT_SIMULATED};
use crate::handling::{CaseKind, Handling, StepCase};
use crate::tui::theme::Theme;
use crate::tui::widgets::plot::{Plot, Series};

/// The step-steer chart runs to this many times the slowest settling time of the trio, so the
/// transient fills the chart rather than its first tenth.
const SHOWN_SETTLING_TIMES: f64 = 3.0;
/// The yaw-rate gain chart stops at this many times the neutral car's largest gain: an
/// oversteering car's gain grows without bound towards V_crit.
const GAIN_CAP: f64 = 2.0;

/// A case's place in the trio, for its colour and glyph.
fn case_index(kind: CaseKind) -> usize {
    CaseKind::ALL.iter().position(|k| *k == kind).unwrap_or(0)
}

/// A curve's glyph: the case's initial, upper case for the main curve (linear, or δ) and lower
/// case for the second (tyre curves, or β).
fn glyph(case: usize, main: bool) -> char {
    let initial = ['S', 'N', 'O'][case % 3];
    if main {
        initial
    } else {
        initial.to_ascii_lowercase()
    }
}

fn curve_style(theme: &Theme, case: usize, main: bool) -> Style {
    let style = theme.series(case);
    if main {
        style
    } else {
        style.add_modifier(Modifier::DIM)
    }
}

/// One curve of a chart, owned until it is drawn.
pub(super) struct Curve {
    case: usize,
    main: bool,
    points: Vec<(f64, f64)>,
}

/// A chart's curves and marks, and what to say when it has nothing to draw.
pub(super) struct Chart {
    title: String,
    /// Added to the title where it fits.
    more: &'static str,
    x_label: &'static str,
    curves: Vec<Curve>,
    marks: Vec<(f64, String)>,
    empty: String,
}

impl Chart {
    pub(super) fn render(&self, theme: &Theme, area: Rect, buf: &mut Buffer) {
        let long = format!("{}; {}", self.title, self.more);
        let title = if long.chars().count() + 4 <= area.width as usize {
            long
        } else {
            self.title.clone()
        };
        if self.curves.iter().all(|c| c.points.is_empty()) {
            Paragraph::new(format!("n/a ({})", self.empty))
                .wrap(Wrap { trim: true })
                .block(
                    Block::bordered()
                        .border_set(theme.border())
                        .title(format!(" {title} ")),
                )
                .render(area, buf);
            return;
        }
        let series = self
            .curves
            .iter()
            .map(|c| Series {
                name: "",
                points: &c.points,
                style: curve_style(theme, c.case, c.main),
                glyph: glyph(c.case, c.main),
            })
            .collect();
        Plot {
            title,
            x_label: self.x_label,
            series,
            marks: self.marks.clone(),
            band: Vec::new(),
            theme,
        }
        .render(area, buf);
        self.legend(theme, area, buf);
    }

    /// The cases' glyphs and names on the bottom border, leaving the row above the curves to
    /// the marks' labels.
    fn legend(&self, theme: &Theme, area: Rect, buf: &mut Buffer) {
        if area.height < 3 || area.width < 4 {
            return;
        }
        let mut cases: Vec<usize> = self.curves.iter().map(|c| c.case).collect();
        cases.dedup();
        let mut spans = vec![Span::raw(" ")];
        for case in cases {
            let name = CaseKind::ALL[case % 3].name();
            spans.push(Span::styled(
                format!("{} {name}", glyph(case, true)),
                curve_style(theme, case, true),
            ));
            spans.push(Span::raw("  "));
        }
        spans.pop();
        spans.push(Span::raw(" "));
        let row = Rect {
            x: area.x + 1,
            y: area.bottom() - 1,
            width: area.width - 2,
            height: 1,
        };
        Line::from(spans).render(row, buf);
    }
}

/// Yaw rate against time after the step steer, closed form (upper case) and on the tyre curves
/// (lower case), the setup car's settling time marked.
pub(super) fn step_chart(h: &Handling, v: Option<f64>) -> Chart {
    let steps: Vec<(usize, &StepCase)> = h
        .trio
        .iter()
        .filter_map(|c| Some((case_index(c.kind), c.step_at(v?)?)))
        .collect();
    let end = steps
        .iter()
        .filter_map(|(_, s)| s.linear.metrics.settling_time_s)
        .reduce(f64::max)
        .map(|t| SHOWN_SETTLING_TIMES * t);
    let shown = |t: f64| end.is_none_or(|end| t <= end);
    let mut curves = Vec::new();
    let mut marks = Vec::new();
    for (case, step) in &steps {
        let s = &step.linear;
        let points = |r: &[f64]| -> Vec<(f64, f64)> {
            s.t_s
                .iter()
                .zip(r)
                .filter(|(t, _)| shown(**t))
                .map(|(&t, &r)| (t, r))
                .collect()
        };
        curves.push(Curve {
            case: *case,
            main: true,
            points: points(&s.r_closed_form_rad_per_s),
        });
        if let Some(n) = &step.nonlinear {
            curves.push(Curve {
                case: *case,
                main: false,
                points: points(&n.trace.r_rad_per_s),
            });
        }
        if *case == 0
            && let Some(t) = s.metrics.settling_time_s
        {
            marks.push((t, "S settled".to_string()));
        }
    }
    let at = v.map_or_else(|| "no speed".to_string(), |v| format!("{} m/s", number(v)));
    Chart {
        title: format!("r rad/s at {at}; s n o: tyre"),
        more: "upper case closed form, lower case on the tyre curves",
        x_label: "t, s",
        curves,
        marks,
        empty: if v.is_some() { NOT_FINITE } else { NO_SPEED }.into(),
    }
}

/// Steady-state yaw-rate gain r/δ against speed, with V_char and V_crit marked.
pub(super) fn gain_chart(h: &Handling) -> Chart {
    let cap = h
        .trio
        .iter()
        .find(|c| c.kind == CaseKind::Neutral)
        .and_then(|c| {
            c.responses
                .iter()
                .filter_map(|p| p.yaw_rate_per_s)
                .reduce(f64::max)
        })
        .map(|g| GAIN_CAP * g);
    let below_cap = |g: f64| cap.is_none_or(|cap| g <= cap);
    let mut marks = Vec::new();
    let curves = h
        .trio
        .iter()
        .map(|c| {
            let case = case_index(c.kind);
            let initial = glyph(case, true);
            let s = &c.stability;
            for (speed, name) in [(s.v_char_mps, "V_char"), (s.v_crit_mps, "V_crit")] {
                if let Some(speed) = speed {
                    marks.push((speed, format!("{initial} {name}")));
                }
            }
            let points = c
                .responses
                .iter()
                .filter_map(|p| Some((p.v_mps, p.yaw_rate_per_s.filter(|g| below_cap(*g))?)))
                .collect();
            Curve {
                case,
                main: true,
                points,
            }
        })
        .collect();
    marks.sort_by(|a, b| a.0.total_cmp(&b.0));
    Chart {
        title: "steady r/δ, 1/s".into(),
        more: "cut at twice the neutral car's largest gain",
        x_label: "V, m/s",
        curves,
        marks,
        empty: NO_STEADY_STATE.into(),
    }
}

/// Trim on the tyre curves at the selected speed: steer angle δ (upper case) and sideslip β
/// (lower case) against lateral acceleration, a handling diagram; where each car's trim turns
/// unstable is marked.
pub(super) fn trim_chart(h: &Handling, v: Option<f64>) -> Chart {
    let mut curves = Vec::new();
    let mut marks = Vec::new();
    for c in &h.trio {
        let case = case_index(c.kind);
        let Some(trim) = c
            .nonlinear
            .as_ref()
            .and_then(|n| n.trims.iter().find(|t| Some(t.v_mps) == v))
        else {
            continue;
        };
        let of = |angle: fn(&crate::handling::nonlinear::TrimPoint) -> f64| -> Vec<(f64, f64)> {
            trim.points
                .iter()
                .map(|p| (p.ay_mps2, angle(p).to_degrees()))
                .collect()
        };
        curves.push(Curve {
            case,
            main: true,
            points: of(|p| p.steer_rad),
        });
        curves.push(Curve {
            case,
            main: false,
            points: of(|p| p.sideslip_rad),
        });
        if let Some(ay) = trim.stability_lost_mps2 {
            marks.push((ay, glyph(case, true).to_string()));
        }
    }
    marks.sort_by(|a, b| a.0.total_cmp(&b.0));
    let at = v.map_or_else(|| "no speed".to_string(), |v| format!("{} m/s", number(v)));
    Chart {
        title: format!("δ SNO, β sno, deg at {at}"),
        more: "┊ where the trim turns unstable",
        x_label: "a_y, m/s²",
        curves,
        marks,
        empty: if h.simulated {
            NO_TYRE_CURVE
        } else {
            NOT_SIMULATED
        }
        .into(),
    }
}
