//! The Sweep screen: the selected field swept over a range around its value, each headline
//! figure against it as a small chart with the setup's value marked (`o` moves them on by
//! one figure); or (`c`) a map of one figure over two fields, the field pinned with `p` down the
//! rows and the selected one across, shaded from low to high with the best cell marked (`o`
//! the next figure). `+` and `-` widen and narrow the range, in the field's coarse steps.
//! The points are solved on a worker of their own, one by one, and the next edit cancels
//! the rest (see [`crate::tui::sweeper`]).

mod curves;
mod map;

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::Widget;

use crate::headline::{HEADLINES, Headline};
use crate::setup::{Field, Kind, Setup, Value, field};
use crate::solve::Focus;
use crate::table::format_significant;
use crate::tui::app::{Action, App};
use crate::tui::keys::{Binding, Context, bind, ch};
use crate::tui::screens::{Fields, Screen, ViewAction};
use crate::tui::sweeper::{Point, Request};
use crate::tui::theme::Theme;
use crate::tui::widgets::editor::{message, unsolved};
use crate::tui::widgets::text::fit;

/// The range's half-width at first, in the field's coarse steps: 11 points.
pub const SPAN: usize = 5;
/// The widest range, in coarse steps either side.
pub const MAX_SPAN: usize = 10;

/// What the Sweep screen shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SweepScreen {
    /// The map of two fields rather than the curves of one.
    pub map: bool,
    /// The range either side of the value, in coarse steps.
    pub span: usize,
    /// The curves: the first figure shown; the map: the figure mapped (into [`HEADLINES`]).
    pub figure: usize,
    /// The map's rows: the field pinned with `p`.
    pub pinned: Option<&'static str>,
}

impl Default for SweepScreen {
    fn default() -> Self {
        SweepScreen {
            map: false,
            span: SPAN,
            figure: 0,
            pinned: None,
        }
    }
}

static MAP: Binding = bind(
    Context::Browse,
    &[ch('c')],
    "c",
    "the map of two fields, or the curves of one",
    Action::View(ViewAction::NextChart),
);
static PIN: Binding = bind(
    Context::Browse,
    &[ch('p')],
    "p",
    "pin the selected field as the map's rows",
    Action::View(ViewAction::PinField),
);
static FIGURE: Binding = bind(
    Context::Browse,
    &[ch('o')],
    "o",
    "the charts from the next figure on (the map: the next figure)",
    Action::View(ViewAction::NextFigure),
);
static WIDER: Binding = bind(
    Context::Browse,
    &[ch('+')],
    "+",
    "a wider range (coarse steps either side)",
    Action::View(ViewAction::Wider),
);
static NARROWER: Binding = bind(
    Context::Browse,
    &[ch('-')],
    "-",
    "a narrower range",
    Action::View(ViewAction::Narrower),
);

impl SweepScreen {
    /// The field the map's rows vary: the pinned one, when it is not the selected one.
    fn rows_field(&self, selected: &Field) -> Option<&'static Field> {
        self.pinned.filter(|k| *k != selected.key).and_then(field)
    }

    /// What the screen asks the sweep worker for, as the setup and the view are now; `None`
    /// while the setup breaks a rule or the selected field is not a number that is set.
    fn request(&self, app: &App) -> Option<Request> {
        if !app.problems.is_empty() {
            return None;
        }
        let across = app.field();
        let xs = values(across, &app.setup, self.span)?;
        let (keys, points, outputs) = if self.map {
            let down = self.rows_field(across)?;
            let ys = values(down, &app.setup, self.span)?;
            let points = ys
                .iter()
                .flat_map(|y| xs.iter().map(move |x| vec![*y, *x]))
                .collect();
            let figure = HEADLINES[self.figure % HEADLINES.len()].path;
            (vec![down.key, across.key], points, vec![figure])
        } else {
            let points = xs.iter().map(|x| vec![*x]).collect();
            let outputs = HEADLINES.iter().map(|h| h.path).collect();
            (vec![across.key], points, outputs)
        };
        Some(Request {
            setup: app.setup.clone(),
            dir: app.file.base_dir(),
            keys,
            points,
            outputs,
        })
    }
}

/// The values of `f` a sweep takes: its value and `span` coarse steps either side, held to
/// its range (a value at the range's end is taken once); `None` for a field that is not a
/// number, or an optional number that is not set.
pub fn values(f: &Field, setup: &Setup, span: usize) -> Option<Vec<f64>> {
    if !matches!(f.kind, Kind::Real { .. } | Kind::OptionalReal { .. }) {
        return None;
    }
    let span = span as i64;
    let mut values: Vec<f64> = (-span..=span)
        .filter_map(|k| match f.nudged(setup, k as f64, true) {
            Some(Value::Real(v)) => Some(v),
            _ => None,
        })
        .collect();
    values.dedup();
    (!values.is_empty()).then_some(values)
}

impl Screen for SweepScreen {
    fn title(&self) -> &'static str {
        "Sweep"
    }

    fn fields(&self) -> Fields {
        Fields::All
    }

    /// Nothing of the results: the sweep is solved by the sweep worker.
    fn focus(&self, _baseline: bool) -> Focus {
        Focus::DERIVED
    }

    fn keys(&self) -> Vec<&'static Binding> {
        vec![&MAP, &PIN, &FIGURE, &WIDER, &NARROWER]
    }

    fn act(&mut self, action: ViewAction, _setup: &Setup) {
        match action {
            ViewAction::NextChart => self.map = !self.map,
            ViewAction::NextFigure => self.figure = (self.figure + 1) % HEADLINES.len(),
            ViewAction::Wider => self.span = (self.span + 1).min(MAX_SPAN),
            ViewAction::Narrower => self.span = self.span.saturating_sub(1).max(1),
            _ => {}
        }
    }

    fn sweep(&self, app: &App) -> Option<Request> {
        self.request(app)
    }

    fn render(&self, app: &App, theme: &Theme, area: Rect, buf: &mut Buffer) {
        let header = Rect { height: 1, ..area };
        let body = Rect {
            y: area.y + 1,
            height: area.height.saturating_sub(1),
            ..area
        };
        let across = app.field();
        let problem = if !app.problems.is_empty() {
            Some(unsolved(app, "sweep"))
        } else if values(across, &app.setup, self.span).is_none() {
            Some(format!(
                "{} is not a number that is set: select a number key (↑/↓) to sweep it",
                across.key
            ))
        } else if self.map && self.rows_field(across).is_none() {
            Some(format!(
                "The map needs two fields: press p on the field for its rows, then select \
                 the field across ({} is selected{}).",
                across.key,
                self.pinned
                    .map_or(String::new(), |p| format!(", {p} is pinned"))
            ))
        } else {
            None
        };
        if let Some(problem) = problem {
            Line::styled(format!(" Sweep {}", across.key), theme.title()).render(header, buf);
            message(theme, problem).render(body, buf);
            return;
        }
        let Some(request) = app.sweep().request() else {
            return;
        };
        let points = app.sweep().points();
        let solved = points.iter().filter(|p| p.is_some()).count();
        let state = if solved < points.len() {
            format!(" · solving {solved}/{}…", points.len())
        } else {
            let broken = points.iter().filter(|p| matches!(p, Some(None))).count();
            match broken {
                0 => String::new(),
                n => format!(" · {n} point(s) break a rule (gaps)"),
            }
        };
        // What is still to come first, so a narrow terminal cuts the ranges, not that.
        let line = format!(
            " Sweep{state} · {}",
            axes_text(request, &app.setup, self.span)
        );
        let line = fit(&line, usize::from(area.width), theme.ellipsis());
        Line::styled(line, theme.title()).render(header, buf);
        if self.map {
            map::Map {
                setup: &app.setup,
                theme,
                request,
                points,
                figure: &HEADLINES[self.figure % HEADLINES.len()],
            }
            .render(body, buf);
        } else {
            curves::Curves {
                app,
                theme,
                request,
                points,
                first: self.figure,
            }
            .render(body, buf);
        }
    }
}

/// The swept keys with their ranges and the setup's values: `vehicle.mass_kg 235-335 kg
/// (now 285), 11 points`.
fn axes_text(request: &Request, setup: &Setup, span: usize) -> String {
    let axes: Vec<String> = request
        .keys
        .iter()
        .enumerate()
        .filter_map(|(i, key)| {
            let f = field(key)?;
            let column: Vec<f64> = request.points.iter().map(|p| p[i]).collect();
            let (low, high) = column
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                    (l.min(*v), h.max(*v))
                });
            let now = match f.value(setup) {
                Value::Real(v) => format_significant(v, 4),
                _ => "-".into(),
            };
            let unit = if f.unit == "-" { "" } else { f.unit };
            Some(format!(
                "{key} {}-{} {unit} (now {now})",
                format_significant(low, 4),
                format_significant(high, 4)
            ))
        })
        .collect();
    format!(
        "{}, {} points, ±{span} coarse steps",
        axes.join(" × "),
        request.points.len()
    )
}

/// The value of output `i` at a point, where it is solved and has one.
fn output(point: &Option<Point>, i: usize) -> Option<f64> {
    point.as_ref()?.as_ref()?.get(i).copied().flatten()
}

/// A headline figure's unit as written after a number (none for `-`).
fn unit(h: &Headline) -> &'static str {
    if h.unit == "-" { "" } else { h.unit }
}
