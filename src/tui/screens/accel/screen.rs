//! The Acceleration screen's view (which chart, which table), its keys and its editor.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::Widget;

use super::Page;
use crate::setup::Setup;
use crate::solve::{Analysis, Focus, Needs, Part};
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
    input("vehicle.mass_kg", "mass"),
    input("vehicle.cg_height_m", "CG height"),
    input("aero.downforce_coefficient", "-CL"),
    input("aero.drag_coefficient", "CD"),
    input("aero.front_balance_fraction", "aero front"),
    input("powertrain.layout", "layout"),
    input("powertrain.gear_ratios", "gears"),
    input("powertrain.final_drive_ratio", "final drive"),
    input("powertrain.shift_time_s", "shift time"),
    input("driver.target_slip_ratio", "slip target"),
    input("driver.slip_mode", "slip mode"),
    input("powertrain.front_torque_fraction", "front torque"),
    input("powertrain.power_cap_kw", "power cap"),
];

/// The headline figures of the header, compared with the baseline's.
pub const AGAINST: &[Shown] = &[
    shown("accel.t_75m_event_s", "FS event", Decimals(3)),
    shown("accel.t_100m_s", "0-100 m", Decimals(3)),
    shown("accel.t_0_100kmh_s", "0-100 km/h", Decimals(3)),
    also("accel.v_75m_kmh", "v at 75 m", Significant(4)),
];

/// What the Acceleration screen shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct AccelScreen {
    /// Index into [`AccelScreen::CHARTS`]: the one chart of a narrow terminal, the lower of
    /// the two (under v(t)) of a wide one.
    pub chart: usize,
    /// Index into [`AccelScreen::TABLES`].
    pub table: usize,
}

impl AccelScreen {
    pub const CHARTS: [&'static str; 3] = ["v(t)", "a(t)", "x(t)"];
    pub const TABLES: [&'static str; 3] = ["splits", "CG height study", "sensitivity"];
}

static CHART: Binding = bind(
    Context::Browse,
    &[ch('c')],
    "c",
    "next chart: v(t), a(t), x(t) (below 110x34)",
    Action::View(ViewAction::NextChart),
);
static TABLE: Binding = bind(
    Context::Browse,
    &[ch('d')],
    "d",
    "next table: splits, CG study, sensitivity",
    Action::View(ViewAction::NextTable),
);

static QUICKEST_SLIP: Binding = bind(
    Context::Browse,
    &[ch('o')],
    "o",
    "apply the quickest fixed slip target (one undo step)",
    Action::Apply(Found::QuickestSlipTarget),
);

impl Screen for AccelScreen {
    fn title(&self) -> &'static str {
        "Acceleration"
    }

    /// The run; the studies too while a table of theirs is shown.
    fn focus(&self, _baseline: bool) -> Focus {
        let parts: &'static [Part] = if self.table == 0 {
            &[]
        } else {
            &[Part::AccelStudies]
        };
        Focus::on(Needs::of(&[Analysis::Accel]), parts)
    }

    fn fields(&self) -> Fields {
        Fields::These(EDITOR)
    }

    fn headlines(&self) -> &'static [Shown] {
        AGAINST
    }

    fn keys(&self) -> Vec<&'static Binding> {
        vec![&CHART, &TABLE, &QUICKEST_SLIP]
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
