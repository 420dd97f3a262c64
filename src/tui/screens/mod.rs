//! The workbench's screens, one module each, and the one list they are registered in: the
//! tabs, the digit keys and the tab order all come from [`registry`].
//!
//! A screen owns what it shows (its view state: which chart, which table, which axle), the
//! keys that change that view and what they do, and its drawing. What every screen shares
//! (the tab line, the field info, the status line, the key bar, help) is drawn around it by
//! `tui::ui`.

pub mod accel;
pub mod handling;
pub mod lap;
pub mod limits;
pub mod ride;
pub mod setup;
pub mod sweep;
pub mod tyres;

use std::any::Any;

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;

use super::app::App;
use super::keys::Binding;
use super::sweeper::Request;
use super::theme::Theme;
use super::widgets::against::Shown;
use super::widgets::editor::Input;
use crate::setup::Setup;
use crate::solve::Focus;

/// The screens in tab order. A screen is listed once its analysis exists.
pub fn registry() -> Vec<Box<dyn Screen>> {
    vec![
        Box::new(setup::SetupScreen),
        Box::new(accel::AccelScreen::default()),
        Box::new(ride::RideScreen::default()),
        Box::new(handling::HandlingScreen::default()),
        Box::new(tyres::TyresScreen::default()),
        Box::new(limits::LimitsScreen::default()),
        Box::new(lap::LapScreen::default()),
        Box::new(sweep::SweepScreen::default()),
    ]
}

/// One tab of the workbench.
pub trait Screen: Any {
    /// The name in the tab line and in help.
    fn title(&self) -> &'static str;

    /// The setup fields the screen shows, which the field keys (move, nudge, type a value)
    /// reach while it is shown.
    fn fields(&self) -> Fields;

    /// What the screen reads of the results in its current view, with its baseline line
    /// when a `baseline` is pinned: solved first after an edit, and answered before the other
    /// screens' analyses.
    fn focus(&self, baseline: bool) -> Focus;

    /// The headline figures its header shows, compared with the baseline's when there is one
    /// (none: the screen has no headline figure).
    fn headlines(&self) -> &'static [Shown] {
        &[]
    }

    /// The screen's own keys in its current state, each changing something it shows; they
    /// are dispatched, listed in help and put in the key bar like the table's own.
    fn keys(&self) -> Vec<&'static Binding> {
        Vec::new()
    }

    /// What one of the screen's own keys asks of its view; the setup is there for views that
    /// count what it holds (the analysis speeds).
    fn act(&mut self, _action: ViewAction, _setup: &Setup) {}

    /// The sweep the screen shows, asked of the sweep worker whenever it changes (the Sweep
    /// screen; the others show none).
    fn sweep(&self, _app: &App) -> Option<Request> {
        None
    }

    /// Draws the screen into the frame's body.
    fn render(&self, app: &App, theme: &Theme, area: Rect, buf: &mut Buffer);
}

/// Which setup fields a screen shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fields {
    /// Every field (the Setup screen).
    All,
    /// The fields of the screen's compact editor.
    These(&'static [Input]),
    /// None: the field keys are not bound there.
    None,
}

impl Fields {
    /// Whether the screen shows any field, and so offers the field keys.
    pub fn any(self) -> bool {
        self != Fields::None
    }

    /// Whether the screen shows the field with this key.
    pub fn shows(self, key: &str) -> bool {
        match self {
            Fields::All => true,
            Fields::These(inputs) => inputs.iter().any(|i| i.key == key),
            Fields::None => false,
        }
    }
}

/// What a screen's own key asks of its view; each screen binds the ones it offers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ViewAction {
    NextChart,
    NextTable,
    /// Handling: the next analysis speed; Limits: the next speed of the g-g-V.
    NextSpeed,
    /// Limits: the speed before.
    PreviousSpeed,
    /// Tyres: the other axle, the next load, the next transient view, the cleat run's next
    /// stretch of road.
    OtherAxle,
    NextLoad,
    NextTransient,
    NextStretch,
    /// Lap: the track map by what limits or by speed.
    NextColouring,
    /// Sweep: the selected field becomes the map's rows (the app gives the screen the key).
    PinField,
    /// Sweep: the next figures (the map: the next figure), a wider or narrower range.
    NextFigure,
    Wider,
    Narrower,
}
