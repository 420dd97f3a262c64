//! The Tyres screen's view (axle, load, chart, transient view, stretch of the cleat run,
//! details) and its keys, offered only in the views where they change what is shown.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::Widget;

use super::Page;
use crate::setup::Setup;
use crate::solve::{Analysis, Focus, Needs, Part};
use crate::tui::app::{Action, App};
use crate::tui::keys::{Binding, Context, bind, ch};
use crate::tui::screens::{Fields, Screen, ViewAction};
use crate::tui::theme::Theme;
use crate::tyre::analysis::LOAD_FACTORS;
use crate::tyre::axle::Axle;

/// Which charts the Tyres screen shows: the steady curves, or one of the MF-Swift-style tyre's
/// transient views (`t` steps through them in this order).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TyreTransient {
    /// Fy(α), Fx(κ), Mz(α) and the friction circle of every model.
    #[default]
    Off,
    /// Fy after a slip-angle step and Fx after a slip-ratio step: steady, slip relaxation and
    /// the rigid ring.
    StepResponses,
    /// The ring rolling over the shipped test road, point contact against enveloped.
    CleatRun,
}

impl TyreTransient {
    /// The view `t` goes to from this one.
    pub fn next(self) -> TyreTransient {
        match self {
            TyreTransient::Off => TyreTransient::StepResponses,
            TyreTransient::StepResponses => TyreTransient::CleatRun,
            TyreTransient::CleatRun => TyreTransient::Off,
        }
    }

    /// What the view is called in the key hints.
    pub fn name(self) -> &'static str {
        match self {
            TyreTransient::Off => "curves",
            TyreTransient::StepResponses => "steps",
            TyreTransient::CleatRun => "cleat",
        }
    }
}

/// What the Tyres screen shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TyresScreen {
    pub axle: Axle,
    /// Index into [`LOAD_FACTORS`].
    pub load: usize,
    /// Which steady chart the narrow layout shows: index into [`TyresScreen::CHARTS`].
    pub chart: usize,
    /// Which chart of the cleat run a small terminal shows: index into
    /// [`TyresScreen::CLEAT_CHARTS`].
    pub cleat_chart: usize,
    /// Which stretch of the cleat run the charts show: 0 the whole run, k the k-th obstacle
    /// (counted round the obstacles the test road has).
    pub cleat_zoom: usize,
    /// The details instead of the comparison table: the derivation of Fiala and Brush, or in
    /// the transient views the rigid ring's parameters.
    pub details: bool,
    pub transient: TyreTransient,
}

impl TyresScreen {
    pub const CHARTS: [&'static str; 4] = ["Fy(α)", "Fx(κ)", "Mz(α)", "friction circle"];
    pub const CLEAT_CHARTS: [&'static str; 3] = ["road", "Fz", "Fx"];

    pub fn load_factor(&self) -> f64 {
        LOAD_FACTORS[self.load]
    }
}

impl Default for TyresScreen {
    fn default() -> Self {
        TyresScreen {
            axle: Axle::Front,
            load: 1,
            chart: 0,
            cleat_chart: 0,
            cleat_zoom: 0,
            details: false,
            transient: TyreTransient::Off,
        }
    }
}

static AXLE: Binding = bind(
    Context::Browse,
    &[ch('a')],
    "a",
    "the other axle",
    Action::View(ViewAction::OtherAxle),
);
static LOAD: Binding = bind(
    Context::Browse,
    &[ch('f')],
    "f",
    "next load (0.5, 1, 1.5 × static)",
    Action::View(ViewAction::NextLoad),
);
static TRANSIENT: Binding = bind(
    Context::Browse,
    &[ch('t')],
    "t",
    "step responses, cleat run, curves",
    Action::View(ViewAction::NextTransient),
);
static CHART: Binding = bind(
    Context::Browse,
    &[ch('c')],
    "c",
    "next chart (one at a time below 110x34)",
    Action::View(ViewAction::NextChart),
);
static CLEAT_CHART: Binding = bind(
    Context::Browse,
    &[ch('c')],
    "c",
    "next chart: road, Fz, Fx (one at a time when small)",
    Action::View(ViewAction::NextChart),
);
static STRETCH: Binding = bind(
    Context::Browse,
    &[ch('z')],
    "z",
    "the whole run, around the cleat, around the step",
    Action::View(ViewAction::NextStretch),
);
static DERIVATION: Binding = bind(
    Context::Browse,
    &[ch('d')],
    "d",
    "the derivation of Fiala and Brush, or the comparison",
    Action::View(ViewAction::NextTable),
);
static RING: Binding = bind(
    Context::Browse,
    &[ch('d')],
    "d",
    "the rigid ring's parameters, or the comparison",
    Action::View(ViewAction::NextTable),
);

impl Screen for TyresScreen {
    fn title(&self) -> &'static str {
        "Tyres"
    }

    /// The tyre comparison and step responses; the cleat runs too while their view is shown.
    fn focus(&self, _baseline: bool) -> Focus {
        let parts: &'static [Part] = if self.transient == TyreTransient::CleatRun {
            &[Part::CleatRuns]
        } else {
            &[]
        };
        Focus::on(Needs::of(&[Analysis::Tyres]), parts)
    }

    /// The Tyres screen shows no field: its loads, pressure and files follow the setup, which
    /// other screens edit.
    fn fields(&self) -> Fields {
        Fields::None
    }

    /// `c` where a chart is shown one at a time (not in the step responses, which show both),
    /// `z` only in the cleat run.
    fn keys(&self) -> Vec<&'static Binding> {
        match self.transient {
            TyreTransient::Off => vec![&AXLE, &LOAD, &TRANSIENT, &CHART, &DERIVATION],
            TyreTransient::StepResponses => vec![&AXLE, &LOAD, &TRANSIENT, &RING],
            TyreTransient::CleatRun => {
                vec![&AXLE, &LOAD, &TRANSIENT, &CLEAT_CHART, &STRETCH, &RING]
            }
        }
    }

    fn act(&mut self, action: ViewAction, _setup: &Setup) {
        let next = |i: &mut usize, n: usize| *i = (*i + 1) % n;
        match action {
            ViewAction::OtherAxle => {
                self.axle = match self.axle {
                    Axle::Front => Axle::Rear,
                    Axle::Rear => Axle::Front,
                }
            }
            ViewAction::NextLoad => next(&mut self.load, LOAD_FACTORS.len()),
            ViewAction::NextTransient => self.transient = self.transient.next(),
            ViewAction::NextStretch => self.cleat_zoom += 1,
            ViewAction::NextChart if self.transient == TyreTransient::CleatRun => {
                next(&mut self.cleat_chart, Self::CLEAT_CHARTS.len())
            }
            ViewAction::NextChart => next(&mut self.chart, Self::CHARTS.len()),
            ViewAction::NextTable => self.details = !self.details,
            _ => {}
        }
    }

    fn render(&self, app: &App, theme: &Theme, area: Rect, buf: &mut Buffer) {
        Page {
            app,
            theme,
            view: self,
        }
        .render(area, buf);
    }
}
