//! The workbench's state and `update(Action)`: everything the keys do, without drawing.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use crate::export;
use crate::setup::files;
use crate::setup::rules::{self, Broken};
use crate::setup::{self, Field, Kind, SaveError, Setup, SetupFile, Value, fields};
use crate::solve::{Results, Solver};
use crate::tui::worker::{Answer, Worker};
use crate::tyre::analysis::LOAD_FACTORS;
use crate::tyre::axle::Axle;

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
                "driver.slip_mode",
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

const UNDO_LIMIT: usize = 1000;

/// Where solves run: on this thread (tests, benchmarks) or on a worker (the workbench).
enum Engine {
    Inline(Box<Solver>),
    Worker(Worker),
}

pub struct App {
    /// The setup as loaded or last saved, with its document.
    pub file: SetupFile,
    /// The setup being edited.
    pub setup: Setup,
    undo: Vec<Setup>,
    redo: Vec<Setup>,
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
    /// The number of the last solve asked for, and whether its answer is still to come.
    requested: u64,
    solving: bool,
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
            undo: Vec::new(),
            redo: Vec::new(),
            selected: 0,
            screen: Screen::Setup,
            tyre_view: TyreView::default(),
            accel_view: AccelView::default(),
            ride_view: RideView::default(),
            handling_view: HandlingView::default(),
            mode: Mode::Browse,
            status: None,
            engine: Engine::Inline(Box::default()),
            requested: 0,
            solving: false,
            results: None,
            problems: Vec::new(),
            last_solve: None,
            quit: false,
        };
        app.resolve();
        app
    }

    /// The workbench's way: later solves run on a worker thread, so drawing never waits for
    /// one. (The first solve, in [`App::new`], ran here: the first frame has results.)
    pub fn with_worker(mut self) -> App {
        self.engine = Engine::Worker(Worker::start());
        self
    }

    /// A solve was asked for and its results have not come yet.
    pub fn is_solving(&self) -> bool {
        self.solving
    }

    /// Takes the worker's answer to the last request, if it has come; true when it did.
    pub fn receive(&mut self) -> bool {
        let Engine::Worker(worker) = &self.engine else {
            return false;
        };
        match self
            .solving
            .then(|| worker.answer(self.requested))
            .flatten()
        {
            Some(answer) => {
                self.accept(answer);
                true
            }
            None => false,
        }
    }

    /// Waits for the last request's results (export needs the current ones).
    fn settle(&mut self) {
        if let (Engine::Worker(worker), true) = (&self.engine, self.solving) {
            match worker.wait(self.requested) {
                Some(answer) => self.accept(answer),
                None => self.solve_inline(),
            }
        }
    }

    fn accept(&mut self, answer: Answer) {
        self.results = Some(answer.results);
        self.last_solve = Some(answer.took);
        self.solving = false;
    }

    /// Solves on this thread; also the fallback should the worker have stopped.
    fn solve_inline(&mut self) {
        if !matches!(self.engine, Engine::Inline(_)) {
            self.engine = Engine::Inline(Box::default());
        }
        if let Engine::Inline(solver) = &mut self.engine {
            let start = Instant::now();
            self.results = Some(solver.solve(&self.setup));
            self.last_solve = Some(start.elapsed());
        }
        self.solving = false;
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

    pub fn update(&mut self, action: Action) {
        match self.mode.clone() {
            Mode::Browse => self.browse(action),
            Mode::Editing { buffer, .. } => self.edit(action, buffer),
            Mode::Prompt {
                purpose, buffer, ..
            } => self.prompt(action, purpose, buffer),
            Mode::ConfirmQuit => match action {
                Action::Yes => self.quit = true,
                Action::No | Action::Cancel => self.mode = Mode::Browse,
                _ => {}
            },
            Mode::ConfirmOverwrite { target } => match action {
                Action::Yes => {
                    self.mode = Mode::Browse;
                    self.save(target, true);
                }
                Action::Reload if target.is_none() => {
                    self.mode = Mode::Browse;
                    self.reload();
                }
                Action::No | Action::Cancel => {
                    self.mode = Mode::Browse;
                    self.info("not saved");
                }
                _ => {}
            },
            Mode::Help => {
                if action == Action::Cancel {
                    self.mode = Mode::Browse;
                }
            }
        }
    }

    /// Text pasted at once (the terminal's bracketed paste). It goes into the value or file
    /// name being typed, as if typed, except that it never presses a key: a value is one line,
    /// so a paste of several lines is refused whole (one trailing line break, as copied with a
    /// line, is dropped) and control characters are left out.
    pub fn paste(&mut self, text: &str) {
        let (buffer, error) = match &mut self.mode {
            Mode::Editing { buffer, error } | Mode::Prompt { buffer, error, .. } => (buffer, error),
            _ => {
                self.info("to paste a value, press Enter to edit the field first");
                return;
            }
        };
        let line = text
            .strip_suffix('\n')
            .map(|t| t.strip_suffix('\r').unwrap_or(t))
            .unwrap_or(text);
        if line.contains(['\n', '\r']) {
            *error = Some("a paste of several lines is not taken: a value is one line".into());
            return;
        }
        buffer.extend(line.chars().filter(|c| !c.is_control()));
        *error = None;
    }

    fn browse(&mut self, action: Action) {
        match action {
            Action::Move(n) => self.move_selection(n),
            Action::Nudge { steps, coarse } => self.nudge(steps, coarse),
            Action::StartEdit => {
                let buffer = match self.field().value(&self.setup) {
                    Value::Absent => String::new(),
                    v => v.display(),
                };
                self.mode = Mode::Editing {
                    buffer,
                    error: None,
                };
            }
            Action::Undo => self.step_history(true),
            Action::Redo => self.step_history(false),
            Action::Save => self.save(None, false),
            Action::SaveAs => self.start_prompt(Purpose::SaveAs),
            Action::Export => self.start_prompt(Purpose::Export),
            Action::Tab(step) => {
                let n = Screen::ALL.len() as i32;
                let i = Screen::ALL
                    .iter()
                    .position(|s| *s == self.screen)
                    .unwrap_or(0) as i32;
                self.show(Screen::ALL[(i + step).rem_euclid(n) as usize]);
            }
            Action::GoToScreen(i) => match Screen::ALL.get(i) {
                Some(s) => self.show(*s),
                None => self.error(format!("there is no screen {}", i + 1)),
            },
            Action::TyreAxle | Action::TyreLoad | Action::TyreTransient | Action::TyreZoom => {
                self.tyre_action(action)
            }
            Action::NextChart | Action::NextTable | Action::NextSpeed => self.view_action(action),
            Action::Help => self.mode = Mode::Help,
            Action::Quit if self.is_dirty() => self.mode = Mode::ConfirmQuit,
            Action::Quit => self.quit = true,
            _ => {}
        }
    }

    /// Moves the field cursor: through the screen's compact editor, or through every field.
    fn move_selection(&mut self, n: i32) {
        let editor = self.screen.editor();
        if editor.is_empty() {
            let last = fields().len() as i64 - 1;
            self.selected = (self.selected as i64 + n as i64).clamp(0, last) as usize;
            return;
        }
        let at = editor
            .iter()
            .position(|k| *k == self.field().key)
            .unwrap_or(0) as i64;
        let next = (at + n as i64).clamp(0, editor.len() as i64 - 1) as usize;
        self.select(editor[next]);
    }

    fn select(&mut self, key: &str) {
        if let Some(i) = fields().iter().position(|f| f.key == key) {
            self.selected = i;
        }
    }

    /// Switches screens; a screen with an editor starts on its first field unless the
    /// selected field is one of its own.
    fn show(&mut self, screen: Screen) {
        self.screen = screen;
        let editor = screen.editor();
        if let Some(first) = editor.first()
            && !editor.contains(&self.field().key)
        {
            self.select(first);
        }
    }

    fn view_action(&mut self, action: Action) {
        let next = |i: &mut usize, n: usize| *i = (*i + 1) % n;
        match (self.screen, action) {
            (Screen::Tyres, Action::NextChart)
                if self.tyre_view.transient == TyreTransient::CleatRun =>
            {
                next(
                    &mut self.tyre_view.cleat_chart,
                    TyreView::CLEAT_CHARTS.len(),
                )
            }
            (Screen::Tyres, Action::NextChart) => {
                next(&mut self.tyre_view.chart, TyreView::CHARTS.len())
            }
            (Screen::Tyres, _) => self.tyre_view.details = !self.tyre_view.details,
            (Screen::Acceleration, Action::NextChart) => {
                next(&mut self.accel_view.chart, AccelView::CHARTS.len())
            }
            (Screen::Acceleration, _) => next(&mut self.accel_view.table, AccelView::TABLES.len()),
            (Screen::Ride, Action::NextChart) => {
                next(&mut self.ride_view.chart, RideView::CHARTS.len())
            }
            (Screen::Ride, _) => next(&mut self.ride_view.table, RideView::TABLES.len()),
            (Screen::Handling, Action::NextSpeed) => next(
                &mut self.handling_view.speed,
                self.setup.handling.speeds_mps.len().max(1),
            ),
            (_, Action::NextSpeed) => self.info("that key works on the Handling screen"),
            (Screen::Handling, Action::NextChart) => {
                next(&mut self.handling_view.chart, HandlingView::CHARTS.len())
            }
            (Screen::Handling, _) => {
                next(&mut self.handling_view.table, HandlingView::TABLES.len())
            }
            (Screen::Setup, _) => self.info("the Setup screen has no charts or views"),
        }
    }

    fn tyre_action(&mut self, action: Action) {
        if self.screen != Screen::Tyres {
            self.info("that key works on the Tyres screen");
            return;
        }
        let view = &mut self.tyre_view;
        match action {
            Action::TyreAxle => {
                view.axle = match view.axle {
                    Axle::Front => Axle::Rear,
                    Axle::Rear => Axle::Front,
                }
            }
            Action::TyreLoad => view.load = (view.load + 1) % LOAD_FACTORS.len(),
            Action::TyreZoom => view.cleat_zoom += 1,
            _ => view.transient = view.transient.next(),
        }
    }

    fn nudge(&mut self, steps: i32, coarse: bool) {
        let f = self.field();
        match f.nudged(&self.setup, steps as f64, coarse) {
            Some(v) if v == f.value(&self.setup) => self.info(format!("{} is at its limit", f.key)),
            Some(v) => self.apply(f, v),
            None => {
                let why = match f.kind {
                    Kind::OptionalReal { .. } => "is not set",
                    _ => "is not nudged",
                };
                self.info(format!("{} {why}; press Enter to type a value", f.key));
            }
        }
    }

    fn edit(&mut self, action: Action, mut buffer: String) {
        match action {
            Action::Submit => {
                let f = self.field();
                match f.parse(&buffer) {
                    Ok(v) => {
                        self.mode = Mode::Browse;
                        if v != f.value(&self.setup) {
                            self.apply(f, v);
                        }
                    }
                    Err(e) => {
                        self.mode = Mode::Editing {
                            buffer,
                            error: Some(e),
                        }
                    }
                }
            }
            Action::Cancel => self.mode = Mode::Browse,
            _ => {
                if type_into(&mut buffer, action) {
                    self.mode = Mode::Editing {
                        buffer,
                        error: None,
                    };
                }
            }
        }
    }

    fn prompt(&mut self, action: Action, purpose: Purpose, mut buffer: String) {
        match action {
            Action::Submit if buffer.trim().is_empty() => {
                self.mode = Mode::Prompt {
                    purpose,
                    buffer,
                    error: Some("type a name first".into()),
                };
            }
            Action::Submit => {
                self.mode = Mode::Browse;
                let path = PathBuf::from(buffer.trim());
                match purpose {
                    Purpose::SaveAs => self.save(Some(path), false),
                    Purpose::Export => self.export(&path),
                }
            }
            Action::Cancel => self.mode = Mode::Browse,
            _ => {
                if type_into(&mut buffer, action) {
                    self.mode = Mode::Prompt {
                        purpose,
                        buffer,
                        error: None,
                    };
                }
            }
        }
    }

    fn start_prompt(&mut self, purpose: Purpose) {
        let stem = self
            .file
            .path
            .as_ref()
            .and_then(|p| p.file_stem())
            .map_or_else(|| "fs-ev".to_string(), |s| s.to_string_lossy().into_owned());
        let dir = self
            .file
            .path
            .as_ref()
            .and_then(|p| p.parent())
            .map(PathBuf::from)
            .unwrap_or_default();
        let name = match purpose {
            Purpose::SaveAs => format!("{stem}-copy.toml"),
            Purpose::Export => format!("{stem}-csv"),
        };
        let buffer = dir.join(name).display().to_string();
        self.mode = Mode::Prompt {
            purpose,
            buffer,
            error: None,
        };
    }

    /// Applies an edit as one undo step and re-solves.
    fn apply(&mut self, f: &Field, value: Value) {
        let before = self.setup.clone();
        f.apply(&mut self.setup, value);
        if self.setup == before {
            return;
        }
        self.undo.push(before);
        if self.undo.len() > UNDO_LIMIT {
            self.undo.remove(0);
        }
        self.redo.clear();
        self.status = None;
        self.resolve();
    }

    fn step_history(&mut self, back: bool) {
        let (from, to) = if back {
            (&mut self.undo, &mut self.redo)
        } else {
            (&mut self.redo, &mut self.undo)
        };
        match from.pop() {
            Some(setup) => {
                to.push(std::mem::replace(&mut self.setup, setup));
                self.info(if back { "undone" } else { "redone" });
                self.resolve();
            }
            None => self.info(if back {
                "nothing to undo"
            } else {
                "nothing to redo"
            }),
        }
    }

    /// Checks the rules between keys and, when they hold, solves.
    fn resolve(&mut self) {
        let base_dir = self.file.base_dir();
        self.problems = rules::check(&self.setup);
        self.problems
            .extend(files::attach(&mut self.setup, &base_dir));
        if !self.problems.is_empty() {
            self.results = None;
            self.solving = false;
            return;
        }
        self.requested += 1;
        match &self.engine {
            Engine::Worker(worker) if worker.request(self.requested, self.setup.clone()) => {
                self.solving = true
            }
            _ => self.solve_inline(),
        }
    }

    /// Saves to the file (`target` None) or to a new path.
    fn save(&mut self, target: Option<PathBuf>, force: bool) {
        if !self.problems.is_empty() {
            let n = self.problems.len();
            self.error(format!(
                "not saved: the setup breaks {n} rule(s), listed on the Setup screen"
            ));
            return;
        }
        let old_base = self.file.base_dir();
        let result = match &target {
            Some(path) => self.file.save_as(path, &self.setup, force),
            None => self.file.save(&self.setup, force),
        };
        match result {
            Ok(()) => {
                self.info(format!("saved {}", self.file.display_name()));
                if target.is_some() {
                    // Relative paths now lead from the new folder, in the history too.
                    let new_base = self.file.base_dir();
                    for setup in self.undo.iter_mut().chain(self.redo.iter_mut()) {
                        setup::rebase_paths(setup, &old_base, &new_base);
                    }
                    self.setup = self.file.setup.clone();
                    self.resolve();
                }
            }
            Err(SaveError::NoPath) => self.start_prompt(Purpose::SaveAs),
            Err(
                e @ (SaveError::ChangedOnDisk(_) | SaveError::Exists(_) | SaveError::ReadOnly(_)),
            ) => {
                let answers = if matches!(e, SaveError::ChangedOnDisk(_)) {
                    "y overwrite, r reload, n keep editing"
                } else {
                    "y/n"
                };
                self.status = Some(Status {
                    text: format!("{e}? ({answers})"),
                    error: true,
                });
                self.mode = Mode::ConfirmOverwrite { target };
            }
            Err(e) => self.error(e.to_string()),
        }
    }

    /// Reads the setup file again, as it is on disk now. The setup being edited becomes an
    /// undo step, so nothing typed is lost.
    fn reload(&mut self) {
        let Some(path) = self.file.path.clone() else {
            return;
        };
        match setup::load(&path, &[]) {
            Ok(file) => {
                self.undo
                    .push(std::mem::replace(&mut self.setup, file.setup.clone()));
                self.redo.clear();
                self.file = file;
                self.info(format!(
                    "reloaded {}; u brings your edits back",
                    path.display()
                ));
                self.resolve();
            }
            Err(e) => self.error(format!("cannot reload: {e}")),
        }
    }

    fn export(&mut self, dir: &std::path::Path) {
        self.settle();
        let Some(results) = &self.results else {
            self.error("nothing to export: the setup breaks a rule (see the Setup screen)".into());
            return;
        };
        match export::export(results, dir) {
            Ok(files) => self.info(format!(
                "exported {} CSV file(s) to {}",
                files.len(),
                dir.display()
            )),
            Err(e) => self.error(format!("export to {} failed: {e}", dir.display())),
        }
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

/// Applies a typing action to a buffer; false for actions that are not typing.
fn type_into(buffer: &mut String, action: Action) -> bool {
    match action {
        Action::Input(c) => buffer.push(c),
        Action::Backspace => {
            buffer.pop();
        }
        Action::Clear => buffer.clear(),
        _ => return false,
    }
    true
}
