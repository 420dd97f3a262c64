//! The Lap screen's view (which chart, which table, how the map is coloured), its keys and its
//! editor.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::Widget;

use super::Page;
use crate::setup::Setup;
use crate::solve::{Focus, Needs, Part};
use crate::tui::app::{Action, App};
use crate::tui::keys::{Binding, Context, bind, ch};
use crate::tui::screens::{Fields, Screen, ViewAction};
use crate::tui::theme::Theme;
use crate::tui::widgets::against::{Digits::Significant, Shown, shown};
use crate::tui::widgets::editor::{Input, input};

/// The compact editor: the keys an engineer tunes for the lap and the points, each with its
/// short label (the labels of the Limits screen where the key is the same).
pub const EDITOR: &[Input] = &[
    input("vehicle.mass_kg", "mass"),
    input("vehicle.cg_height_m", "CG height"),
    input("aero.downforce_coefficient", "-CL"),
    input("aero.drag_coefficient", "CD"),
    input("aero.front_balance_fraction", "aero front"),
    input("suspension.front.anti_roll_bar_nm_per_rad", "f bar"),
    input("suspension.rear.anti_roll_bar_nm_per_rad", "r bar"),
    input("environment.grip_scale", "grip scale"),
    input("powertrain.power_cap_kw", "power cap"),
    input("powertrain.final_drive_ratio", "final drive"),
    input("events.autocross_track", "autocross"),
    input("events.endurance_track", "endurance"),
];

/// How the track map is coloured.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MapColouring {
    /// By what limits the car (the letters of the ASCII map).
    #[default]
    Limit,
    /// By speed, in five bands from the lap's slowest to its fastest point.
    Speed,
}

/// The headline figures of the header, compared with the baseline's.
pub const AGAINST: &[Shown] = &[
    shown("lap.time_s", "lap", Significant(4)),
    shown("events.points_total", "points", Significant(4)),
    shown("events.endurance.energy_kwh", "endurance", Significant(3)),
];

/// What the Lap screen shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LapScreen {
    /// Index into [`LapScreen::CHARTS`]: the one chart of a narrow terminal (a wide one shows
    /// both).
    pub chart: usize,
    /// Index into [`LapScreen::TABLES`].
    pub table: usize,
    pub colouring: MapColouring,
}

impl LapScreen {
    pub const CHARTS: [&'static str; 2] = ["track map", "v(s)"];
    pub const TABLES: [&'static str; 4] = [
        "events and points",
        "sensitivity: time",
        "sensitivity: points",
        "sectors and corners",
    ];
}

static CHART: Binding = bind(
    Context::Browse,
    &[ch('c')],
    "c",
    "next chart: track map, v(s) with its limit band (below 110x34)",
    Action::View(ViewAction::NextChart),
);
static TABLE: Binding = bind(
    Context::Browse,
    &[ch('d')],
    "d",
    "next table: events, sensitivity time, points, sectors",
    Action::View(ViewAction::NextTable),
);
static COLOURING: Binding = bind(
    Context::Browse,
    &[ch('m')],
    "m",
    "track map by what limits or by speed",
    Action::View(ViewAction::NextColouring),
);

impl Screen for LapScreen {
    fn title(&self) -> &'static str {
        "Lap"
    }

    /// The laps and the events scored with them; the sensitivity too while a table of its
    /// is shown.
    fn focus(&self, _baseline: bool) -> Focus {
        let parts: &'static [Part] = match self.table % Self::TABLES.len() {
            1 | 2 => &[Part::Laps, Part::EventsSensitivity],
            _ => &[Part::Laps],
        };
        Focus::on(Needs::of(&[]), parts)
    }

    fn fields(&self) -> Fields {
        Fields::These(EDITOR)
    }

    fn headlines(&self) -> &'static [Shown] {
        AGAINST
    }

    fn keys(&self) -> Vec<&'static Binding> {
        vec![&CHART, &TABLE, &COLOURING]
    }

    fn act(&mut self, action: ViewAction, _setup: &Setup) {
        let next = |i: &mut usize, n: usize| *i = (*i + 1) % n;
        match action {
            ViewAction::NextChart => next(&mut self.chart, Self::CHARTS.len()),
            ViewAction::NextTable => next(&mut self.table, Self::TABLES.len()),
            ViewAction::NextColouring => {
                self.colouring = match self.colouring {
                    MapColouring::Limit => MapColouring::Speed,
                    MapColouring::Speed => MapColouring::Limit,
                }
            }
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
