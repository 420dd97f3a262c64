//! The Handling screen's view (which chart, which table, which speed), its keys and its editor.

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
use crate::tui::widgets::against::{Digits::Significant, Shown, also, shown};
use crate::tui::widgets::editor::{Input, input};

/// The compact editor: the setup keys that matter here, with their short labels.
pub const EDITOR: &[Input] = &[
    input("vehicle.mass_kg", "mass"),
    input("vehicle.front_weight_fraction", "front weight"),
    input("vehicle.wheelbase_m", "wheelbase"),
    input("vehicle.yaw_inertia_kgm2", "yaw Izz"),
    input("tyres.model", "tyre model"),
    input("tyres.pressure_bar", "pressure"),
    input("environment.grip_scale", "grip scale"),
    input("handling.cornering_stiffness", "Cf, Cr from"),
    input("handling.front_cornering_stiffness_n_per_rad", "Cf tyres"),
    input("handling.rear_cornering_stiffness_n_per_rad", "Cr tyres"),
    input("handling.step_steer_rad", "steer step"),
    input("handling.speeds_mps", "speeds"),
];

/// The headline figures of the header, compared with the baseline's.
pub const AGAINST: &[Shown] = &[
    shown("handling.k_s2_per_m2", "K", Significant(3)),
    shown(
        "handling.cornering_stiffness_n_per_rad.front",
        "C_f",
        Significant(3),
    ),
    shown(
        "handling.cornering_stiffness_n_per_rad.rear",
        "C_r",
        Significant(3),
    ),
    also("handling.static_margin", "static margin", Significant(3)),
    also(
        "handling.tangent_speed.0.formula_mps",
        "tangent speed",
        Significant(4),
    ),
];

/// What the Handling screen shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct HandlingScreen {
    /// Index into [`HandlingScreen::CHARTS`].
    pub chart: usize,
    /// Index into [`HandlingScreen::TABLES`].
    pub table: usize,
    /// Index into the setup's analysis speeds, for the step-steer chart.
    pub speed: usize,
}

impl HandlingScreen {
    pub const CHARTS: [&'static str; 3] = ["step steer", "responses against speed", "trim"];
    pub const TABLES: [&'static str; 4] = [
        "derivatives",
        "stability and step steer",
        "tangent speed",
        "roll stiffness",
    ];
}

static CHART: Binding = bind(
    Context::Browse,
    &[ch('c')],
    "c",
    "next chart: step steer, responses, trim",
    Action::View(ViewAction::NextChart),
);
static TABLE: Binding = bind(
    Context::Browse,
    &[ch('d')],
    "d",
    "next table: derivatives, stability, tangent speed, roll study",
    Action::View(ViewAction::NextTable),
);
static SPEED: Binding = bind(
    Context::Browse,
    &[ch('v')],
    "v",
    "next analysis speed",
    Action::View(ViewAction::NextSpeed),
);

impl Screen for HandlingScreen {
    fn title(&self) -> &'static str {
        "Handling"
    }

    /// The handling analysis and its roll study; the tangent-speed simulations too while
    /// their table is shown.
    fn focus(&self, _baseline: bool) -> Focus {
        let parts: &'static [Part] = if self.table % Self::TABLES.len() == 2 {
            &[Part::TangentSpeeds]
        } else {
            &[]
        };
        Focus::on(Needs::of(&[Analysis::Handling]), parts)
    }

    fn fields(&self) -> Fields {
        Fields::These(EDITOR)
    }

    fn headlines(&self) -> &'static [Shown] {
        AGAINST
    }

    fn keys(&self) -> Vec<&'static Binding> {
        vec![&CHART, &TABLE, &SPEED]
    }

    fn act(&mut self, action: ViewAction, setup: &Setup) {
        let next = |i: &mut usize, n: usize| *i = (*i + 1) % n;
        match action {
            ViewAction::NextChart => next(&mut self.chart, Self::CHARTS.len()),
            ViewAction::NextTable => next(&mut self.table, Self::TABLES.len()),
            ViewAction::NextSpeed => next(&mut self.speed, setup.handling.speeds_mps.len().max(1)),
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
