//! The workbench's state: the setup being edited, the screens, the mode the keys are in and
//! the results shown. What the actions do is in `update`, undo and redo in `history`, the file
//! on disk in `files`, solving in `engine`.

mod engine;
mod files;
mod history;
mod update;

use std::path::PathBuf;
use std::time::Duration;

use crate::setup::rules::Broken;
use crate::setup::{Field, Setup, SetupFile, fields};
use crate::solve::Results;
use crate::tyre::analysis::LOAD_FACTORS;
use crate::tyre::axle::Axle;
use engine::Engine;
use history::History;

/// What a key asks for. The key table in `keys.rs` maps keys to these.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Action {
    /// Move the field cursor by this many fields (`i32::MIN`/`MAX`: first/last).
    Move(i32),
    Nudge {
        steps: i32,
        coarse: bool,
    },
    StartEdit,
    Input(char),
    Backspace,
    Clear,
    Submit,
    Cancel,
    Undo,
    Redo,
    Save,
    SaveAs,
    Export,
    /// Next (1) or previous (-1) screen.
    Tab(i32),
    /// A digit key; `keys::action_for` turns it into `GoToScreen`.
    GoTo,
    GoToScreen(usize),
    /// Tyres screen: the other axle, the next load, the next transient view, the cleat run's
    /// next stretch of road.
    TyreAxle,
    TyreLoad,
    TyreTransient,
    TyreZoom,
    /// The screen's next chart, and its next table (or view).
    NextChart,
    NextTable,
    /// Handling screen: the next analysis speed.
    NextSpeed,
    Help,
    Quit,
    Yes,
    No,
    /// Reads the setup file again (offered when it changed on disk).
    Reload,
}

/// What the keys are doing now.
#[derive(Debug, Clone, PartialEq)]
pub enum Mode {
    Browse,
    /// Typing a new value for the selected field; `error` says why the last try was refused.
    Editing {
        buffer: String,
        error: Option<String>,
    },
    /// Typing a file or folder name.
    Prompt {
        purpose: Purpose,
        buffer: String,
        error: Option<String>,
    },
    ConfirmQuit,
    /// The file changed on disk (`target` None) or the save-as target exists.
    ConfirmOverwrite {
        target: Option<PathBuf>,
    },
    Help,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Purpose {
    SaveAs,
    Export,
}

/// The workbench's screens, in tab order. A screen is listed once its analysis exists.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Screen {
    Setup,
    Acceleration,
    Ride,
    Handling,
    Tyres,
}

impl Screen {
    pub const ALL: &'static [Screen] = &[
        Screen::Setup,
        Screen::Acceleration,
        Screen::Ride,
        Screen::Handling,
        Screen::Tyres,
    ];

    pub fn title(self) -> &'static str {
        match self {
            Screen::Setup => "Setup",
            Screen::Acceleration => "Acceleration",
            Screen::Ride => "Ride",
            Screen::Handling => "Handling",
            Screen::Tyres => "Tyres",
        }
    }

    /// The setup keys the screen's compact editor offers (none: the screen has no editor).
    pub fn editor(self) -> &'static [&'static str] {
        match self {
            Screen::Acceleration => &[
                "vehicle.mass_kg",
                "vehicle.cg_height_m",
                "aero.downforce_coefficient",
                "aero.drag_coefficient",
                "aero.front_balance_fraction",
                "powertrain.layout",
                "powertrain.gear_ratios",
                "powertrain.final_drive_ratio",
                "powertrain.shift_time_s",
                "driver.target_slip_ratio",
                "powertrain.front_torque_fraction",
                "powertrain.power_cap_kw",
            ],
            Screen::Ride => &[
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
            ],
            Screen::Handling => &[
                "vehicle.mass_kg",
                "vehicle.front_weight_fraction",
                "vehicle.wheelbase_m",
                "vehicle.yaw_inertia_kgm2",
                "tyres.model",
                "tyres.pressure_bar",
                "environment.grip_scale",
                "handling.cornering_stiffness",
                "handling.front_cornering_stiffness_n_per_rad",
                "handling.rear_cornering_stiffness_n_per_rad",
                "handling.step_steer_rad",
                "handling.speeds_mps",
            ],
            Screen::Setup | Screen::Tyres => &[],
        }
    }
}

/// What the Ride screen shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RideView {
    /// Index into [`RideView::CHARTS`].
    pub chart: usize,
    /// Index into [`RideView::TABLES`].
    pub table: usize,
}

impl RideView {
    pub const CHARTS: [&'static str; 3] = ["RMS against Cf", "RMS against Cr", "|H(f)|"];
    pub const TABLES: [&'static str; 4] = ["ranking matrix", "ranking list", "winner", "modes"];
}

/// What the Handling screen shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct HandlingView {
    /// Index into [`HandlingView::CHARTS`].
    pub chart: usize,
    /// Index into [`HandlingView::TABLES`].
    pub table: usize,
    /// Index into the setup's analysis speeds, for the step-steer chart.
    pub speed: usize,
}

impl HandlingView {
    pub const CHARTS: [&'static str; 3] = ["step steer", "responses against speed", "trim"];
    pub const TABLES: [&'static str; 3] =
        ["derivatives", "stability and step steer", "tangent speed"];
}

/// What the Acceleration screen shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct AccelView {
    /// Index into [`AccelView::CHARTS`]: the one chart of a narrow terminal, the lower of the
    /// two (under v(t)) of a wide one.
    pub chart: usize,
    /// Index into [`AccelView::TABLES`].
    pub table: usize,
}

impl AccelView {
    pub const CHARTS: [&'static str; 3] = ["v(t)", "a(t)", "x(t)"];
    pub const TABLES: [&'static str; 3] = ["splits", "CG height study", "sensitivity"];
}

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
pub struct TyreView {
    pub axle: Axle,
    /// Index into [`LOAD_FACTORS`].
    pub load: usize,
    /// Which steady chart the narrow layout shows: index into [`TyreView::CHARTS`].
    pub chart: usize,
    /// Which chart of the cleat run a small terminal shows: index into
    /// [`TyreView::CLEAT_CHARTS`].
    pub cleat_chart: usize,
    /// Which stretch of the cleat run the charts show: 0 the whole run, k the k-th obstacle
    /// (counted round the obstacles the test road has).
    pub cleat_zoom: usize,
    /// The details instead of the comparison table: the derivation of Fiala and Brush, or in
    /// the transient views the rigid ring's parameters.
    pub details: bool,
    pub transient: TyreTransient,
}

impl TyreView {
    pub const CHARTS: [&'static str; 4] = ["Fy(α)", "Fx(κ)", "Mz(α)", "friction circle"];
    pub const CLEAT_CHARTS: [&'static str; 3] = ["road", "Fz on the axle", "Fx on the axle"];

    pub fn load_factor(&self) -> f64 {
        LOAD_FACTORS[self.load]
    }
}

impl Default for TyreView {
    fn default() -> Self {
        TyreView {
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

/// A one-line message in the status bar.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Status {
    pub text: String,
    pub error: bool,
}

pub struct App {
    /// The setup as loaded or last saved, with its document.
    pub file: SetupFile,
    /// The setup being edited.
    pub setup: Setup,
    history: History,
    /// Index into [`fields`] of the selected field.
    pub selected: usize,
    pub screen: Screen,
    pub tyre_view: TyreView,
    pub accel_view: AccelView,
    pub ride_view: RideView,
    pub handling_view: HandlingView,
    pub mode: Mode,
    pub status: Option<Status>,
    engine: Engine,
    /// The current setup's results; `None` while it breaks a rule between keys. While
    /// [`App::is_solving`], these are the previous setup's.
    pub results: Option<Results>,
    /// Rules between keys the current setup breaks.
    pub problems: Vec<Broken>,
    pub last_solve: Option<Duration>,
    pub quit: bool,
}

impl App {
    pub fn new(file: SetupFile) -> App {
        let setup = file.setup.clone();
        let mut app = App {
            file,
            setup,
            history: History::default(),
            selected: 0,
            screen: Screen::Setup,
            tyre_view: TyreView::default(),
            accel_view: AccelView::default(),
            ride_view: RideView::default(),
            handling_view: HandlingView::default(),
            mode: Mode::Browse,
            status: None,
            engine: Engine::default(),
            results: None,
            problems: Vec::new(),
            last_solve: None,
            quit: false,
        };
        app.resolve();
        app
    }

    pub fn field(&self) -> &'static Field {
        &fields()[self.selected]
    }

    /// Unsaved changes against the file.
    pub fn is_dirty(&self) -> bool {
        self.setup != self.file.setup
    }

    pub fn is_field_dirty(&self, f: &Field) -> bool {
        f.value(&self.setup) != f.value(&self.file.setup)
    }

    /// The broken rule that names this key, if any.
    pub fn problem_for(&self, key: &str) -> Option<&str> {
        self.problems
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, m)| m.as_str())
    }

    fn info(&mut self, text: impl Into<String>) {
        self.status = Some(Status {
            text: text.into(),
            error: false,
        });
    }

    fn error(&mut self, text: String) {
        self.status = Some(Status { text, error: true });
    }
}
