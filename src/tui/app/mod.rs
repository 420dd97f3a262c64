//! The workbench's state: the setup being edited, the screens, the mode the keys are in and
//! the results shown. What the actions do is in `update`, undo and redo in `history`, the file
//! on disk in `files`, solving in `engine`.

mod apply;
mod baseline;
mod engine;
mod files;
mod history;
mod update;

use std::any::Any;
use std::path::PathBuf;
use std::time::Duration;

use super::screens::{Screen, ViewAction, registry};
use super::sweeper::Sweeper;
use crate::setup::rules::Broken;
use crate::setup::{Field, Setup, SetupFile, fields};
use crate::solve::Results;
pub use baseline::Baseline;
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
    /// One of the current screen's own keys.
    View(ViewAction),
    Help,
    /// Help: scroll by this many lines (`i32::MIN`/`MAX`: to the top/end).
    Scroll(i32),
    Quit,
    Yes,
    No,
    /// Reads the setup file again (offered when it changed on disk).
    Reload,
    /// Puts into the setup what an analysis found (one undo step).
    Apply(Found),
    /// The setup as it is now becomes the baseline every header compares against.
    PinBaseline,
    ClearBaseline,
}

/// What an analysis found that a key puts into the setup.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Found {
    /// Ride: the winning case's dampers.
    RideWinner,
    /// Ride: the dampers of the lowest J.
    RideOptimum,
    /// Acceleration: the quickest fixed slip target (a driver who holds it).
    QuickestSlipTarget,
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
    /// The help overlay, scrolled down by `scroll` lines.
    Help {
        scroll: usize,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Purpose {
    SaveAs,
    Export,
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
    /// The screens in tab order ([`registry`]), each with its own view, and which is shown.
    screens: Vec<Box<dyn Screen>>,
    current: usize,
    pub mode: Mode,
    pub status: Option<Status>,
    engine: Engine,
    /// The current setup's results; `None` while it breaks a rule between keys. While
    /// [`App::is_solving`], these are the previous setup's.
    pub results: Option<Results>,
    /// Rules between keys the current setup breaks.
    pub problems: Vec<Broken>,
    /// The broken rules read ride keys only: the other analyses are solved on
    /// [`App::last_good_ride`], and only the Ride screen waits for the rules to hold.
    pub problems_stop_ride_only: bool,
    /// The `[ride]` table of the last setup that broke no rule.
    last_good_ride: Option<crate::setup::model::Ride>,
    /// The setup compared against, solved by an engine of its own.
    baseline: Option<Baseline>,
    baseline_engine: Engine,
    /// The Sweep screen's points, solved by a worker of their own while it is shown.
    sweeper: Sweeper,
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
            screens: registry(),
            current: 0,
            mode: Mode::Browse,
            status: None,
            engine: Engine::default(),
            results: None,
            problems: Vec::new(),
            problems_stop_ride_only: false,
            last_good_ride: None,
            baseline: None,
            baseline_engine: Engine::default(),
            sweeper: Sweeper::default(),
            last_solve: None,
            quit: false,
        };
        app.resolve();
        app
    }

    /// The sweep the Sweep screen shows and its points so far.
    pub fn sweep(&self) -> &Sweeper {
        &self.sweeper
    }

    /// Asks the sweep worker for what the screen shown sweeps (nothing, when it sweeps
    /// nothing: a sweep being solved is cancelled).
    fn ask_sweep(&mut self) {
        let request = self.screen().sweep(self);
        self.sweeper.ask(request);
    }

    /// The screen shown.
    pub fn screen(&self) -> &dyn Screen {
        &*self.screens[self.current]
    }

    /// Every screen, in tab order.
    pub fn screens(&self) -> &[Box<dyn Screen>] {
        &self.screens
    }

    /// The index of the screen shown into [`App::screens`].
    pub fn current_screen(&self) -> usize {
        self.current
    }

    /// The registered screen of type `T`, with its view as it is now.
    pub fn view<T: Screen>(&self) -> Option<&T> {
        self.screens
            .iter()
            .find_map(|s| (&**s as &dyn Any).downcast_ref::<T>())
    }

    /// The registered screen of type `T`, to set its view directly.
    pub fn view_mut<T: Screen>(&mut self) -> Option<&mut T> {
        self.screens
            .iter_mut()
            .find_map(|s| (&mut **s as &mut dyn Any).downcast_mut::<T>())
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

    /// The ride analysis shown would not be the current setup's: a rule is broken.
    pub fn ride_stopped(&self) -> bool {
        !self.problems.is_empty()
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
