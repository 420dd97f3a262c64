//! The Limits screen's view (which chart, which table, which speed), its keys and its editor.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::Widget;

use super::Page;
use crate::car::ggv::SPEEDS;
use crate::setup::Setup;
use crate::solve::{Analysis, Focus, Needs};
use crate::tui::app::{Action, App};
use crate::tui::keys::{Binding, Context, bind, ch};
use crate::tui::screens::{Fields, Screen, ViewAction};
use crate::tui::theme::Theme;
use crate::tui::widgets::against::{Digits::Significant, Shown, also, shown};
use crate::tui::widgets::editor::{Input, input};

/// The compact editor: what the car at its limit reads most, each key with its short label
/// (saying which axle, where the field table's labels are the same front and rear).
pub const EDITOR: &[Input] = &[
    input("vehicle.mass_kg", "mass"),
    input("vehicle.cg_height_m", "CG height"),
    input("vehicle.front_weight_fraction", "front weight"),
    input("vehicle.track_front_m", "front track"),
    input("vehicle.track_rear_m", "rear track"),
    input("suspension.front.ride_frequency_hz", "f ride"),
    input("suspension.rear.ride_frequency_hz", "r ride"),
    input("suspension.front.anti_roll_bar_nm_per_rad", "f bar"),
    input("suspension.rear.anti_roll_bar_nm_per_rad", "r bar"),
    input("suspension.front.roll_centre_height_m", "f roll ctr"),
    input("suspension.rear.roll_centre_height_m", "r roll ctr"),
    input("aero.downforce_coefficient", "-CL"),
    input("aero.drag_coefficient", "CD"),
    input("aero.front_balance_fraction", "aero front"),
    input("tyres.model", "tyre model"),
    input("environment.grip_scale", "grip scale"),
    input("brakes.front_share", "front brake"),
    input("events.skidpad_radius_m", "skidpad R"),
];

/// The headline figures of the header, compared with the baseline's.
pub const AGAINST: &[Shown] = &[
    shown(
        "limits.ggv.lateral_max_g.0",
        "lateral at 5 m/s",
        Significant(3),
    ),
    shown("limits.top_speed_mps", "top speed", Significant(3)),
    also("limits.skidpad.time_s", "skidpad", Significant(4)),
    also("limits.skidpad.lateral_g", "skidpad a_y", Significant(4)),
];

/// What the Limits screen shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LimitsScreen {
    /// Index into [`LimitsScreen::CHARTS`]: the one chart of a narrow terminal (a wide one
    /// shows both).
    pub chart: usize,
    /// Index into [`LimitsScreen::TABLES`].
    pub table: usize,
    /// Index into the g-g-V's speeds.
    pub speed: usize,
}

impl LimitsScreen {
    pub const CHARTS: [&'static str; 2] = ["g-g at the speed", "limits against speed"];
    pub const TABLES: [&'static str; 2] = ["skidpad and car", "limits per speed"];
}

static CHART: Binding = bind(
    Context::Browse,
    &[ch('c')],
    "c",
    "next chart: g-g diagram, limits against speed (below 110x34)",
    Action::View(ViewAction::NextChart),
);
static TABLE: Binding = bind(
    Context::Browse,
    &[ch('d')],
    "d",
    "next table: skidpad and car, limits per speed",
    Action::View(ViewAction::NextTable),
);
static SPEED: Binding = bind(
    Context::Browse,
    &[ch('v')],
    "v",
    "next speed of the g-g-V",
    Action::View(ViewAction::NextSpeed),
);
static PREVIOUS_SPEED: Binding = bind(
    Context::Browse,
    &[ch('V')],
    "V",
    "the speed before",
    Action::View(ViewAction::PreviousSpeed),
);

impl Screen for LimitsScreen {
    fn title(&self) -> &'static str {
        "Limits"
    }

    fn focus(&self, _baseline: bool) -> Focus {
        Focus::on(Needs::of(&[Analysis::Limits]), &[])
    }

    fn fields(&self) -> Fields {
        Fields::These(EDITOR)
    }

    fn headlines(&self) -> &'static [Shown] {
        AGAINST
    }

    fn keys(&self) -> Vec<&'static Binding> {
        vec![&CHART, &TABLE, &SPEED, &PREVIOUS_SPEED]
    }

    fn act(&mut self, action: ViewAction, _setup: &Setup) {
        let next = |i: &mut usize, n: usize| *i = (*i + 1) % n;
        match action {
            ViewAction::NextChart => next(&mut self.chart, Self::CHARTS.len()),
            ViewAction::NextTable => next(&mut self.table, Self::TABLES.len()),
            ViewAction::NextSpeed => next(&mut self.speed, SPEEDS),
            ViewAction::PreviousSpeed => self.speed = (self.speed + SPEEDS - 1) % SPEEDS,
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
