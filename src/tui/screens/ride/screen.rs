//! The Ride screen's view (which chart, which table), its keys and its editor.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::Widget;

use super::Page;
use crate::setup::Setup;
use crate::tui::app::{Action, App};
use crate::tui::keys::{Binding, Context, bind, ch};
use crate::tui::screens::{Fields, Screen, ViewAction};
use crate::tui::theme::Theme;

/// The setup keys of the screen's compact editor.
pub const EDITOR: &[&str] = &[
    "suspension.front.damper_ns_per_m",
    "suspension.rear.damper_ns_per_m",
    "suspension.front.ride_frequency_hz",
    "suspension.rear.ride_frequency_hz",
    "vehicle.pitch_inertia_kgm2",
    "ride.speed_kmh",
    "ride.road",
    "ride.road_class",
    "ride.weight_rear_patch",
    "ride.weight_front_patch",
    "ride.weight_heave",
    "ride.weight_pitch",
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

impl Screen for RideScreen {
    fn title(&self) -> &'static str {
        "Ride"
    }

    fn fields(&self) -> Fields {
        Fields::These(EDITOR)
    }

    fn keys(&self) -> Vec<&'static Binding> {
        vec![&CHART, &TABLE]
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
