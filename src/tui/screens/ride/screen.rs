//! The Ride screen's view (which chart, which table), its keys and its editor.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::Widget;

use super::Page;
use crate::setup::Setup;
use crate::solve::{Analysis, Focus, Needs};
use crate::tui::app::{Action, App, Found};
use crate::tui::keys::{Binding, Context, bind, ch};
use crate::tui::screens::{Fields, Screen, ViewAction};
use crate::tui::theme::Theme;
use crate::tui::widgets::against::{
    Digits::{Decimals, Significant},
    Shown, also, shown,
};
use crate::tui::widgets::editor::{Input, input};

/// The compact editor: the setup keys that matter here, with their short labels.
pub const EDITOR: &[Input] = &[
    input("suspension.front.damper_ns_per_m", "Cf damper"),
    input("suspension.rear.damper_ns_per_m", "Cr damper"),
    input("suspension.front.ride_frequency_hz", "f ride"),
    input("suspension.rear.ride_frequency_hz", "r ride"),
    input("ride.speed_kmh", "speed"),
    input("ride.road", "road"),
    input("ride.road_class", "ISO class"),
    input("ride.road_profile", "profile"),
    input("ride.weight_rear_patch", "w rear Fz"),
    input("ride.weight_front_patch", "w front Fz"),
    input("ride.weight_heave", "w heave"),
    input("ride.weight_pitch", "w pitch"),
];

/// The headline figures of the header, compared with the baseline's.
pub const AGAINST: &[Shown] = &[
    shown("ride.baseline.cost", "J setup", Decimals(4)),
    shown("ride.best.cost", "best case", Decimals(4)),
    shown("ride.j_optimum.cost", "optimum", Decimals(4)),
    also("ride.weighted_rms", "weighted RMS", Significant(4)),
];

/// What the Ride screen shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RideScreen {
    /// Index into [`RideScreen::CHARTS`].
    pub chart: usize,
    /// Index into [`RideScreen::TABLES`].
    pub table: usize,
}

impl RideScreen {
    pub const CHARTS: [&'static str; 3] = ["RMS against Cf", "RMS against Cr", "|H(f)|"];
    pub const TABLES: [&'static str; 4] = ["ranking matrix", "ranking list", "winner", "modes"];
}

static CHART: Binding = bind(
    Context::Browse,
    &[ch('c')],
    "c",
    "next chart: RMS against Cf, against Cr, |H(f)|",
    Action::View(ViewAction::NextChart),
);
static TABLE: Binding = bind(
    Context::Browse,
    &[ch('d')],
    "d",
    "next table: ranking matrix, list, winner, modes",
    Action::View(ViewAction::NextTable),
);

static WINNER: Binding = bind(
    Context::Browse,
    &[ch('w')],
    "w",
    "apply the winning case's dampers (one undo step)",
    Action::Apply(Found::RideWinner),
);
static OPTIMUM: Binding = bind(
    Context::Browse,
    &[ch('o')],
    "o",
    "apply the J optimum's dampers (one undo step)",
    Action::Apply(Found::RideOptimum),
);

impl Screen for RideScreen {
    fn title(&self) -> &'static str {
        "Ride"
    }

    fn focus(&self, _baseline: bool) -> Focus {
        Focus::on(Needs::of(&[Analysis::Ride]), &[])
    }

    fn fields(&self) -> Fields {
        Fields::These(EDITOR)
    }

    fn headlines(&self) -> &'static [Shown] {
        AGAINST
    }

    fn keys(&self) -> Vec<&'static Binding> {
        vec![&CHART, &TABLE, &WINNER, &OPTIMUM]
    }

    fn act(&mut self, action: ViewAction, _setup: &Setup) {
        match action {
            ViewAction::NextChart => self.chart = (self.chart + 1) % Self::CHARTS.len(),
            ViewAction::NextTable => self.table = (self.table + 1) % Self::TABLES.len(),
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
