//! The one key table: it dispatches key presses and it is what the help overlay and the
//! key bar print, so help cannot drift from behaviour. The bindings here work on every
//! screen (or on every screen that edits fields); each screen adds its own
//! ([`Screen::keys`]), offered only where they change what it shows.

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use super::app::{Action, App, Mode};

/// Where a binding applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Context {
    /// Browsing, on every screen: undo, save, switching screens, help, quit.
    Browse,
    /// Browsing, on a screen that shows fields: moving between them and editing them.
    Fields,
    /// Browsing with a baseline: clearing it.
    Baseline,
    /// Typing a value, a file name or a folder.
    Typing,
    /// A yes/no question.
    Question,
    /// The help overlay.
    Help,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Key {
    pub code: KeyCode,
    pub modifiers: KeyModifiers,
}

pub struct Binding {
    pub context: Context,
    pub keys: &'static [Key],
    /// How the keys are written in help: "←/h".
    pub label: &'static str,
    pub help: &'static str,
    pub action: Action,
    /// (keys, word) for the key bar at the bottom of the screen, for the bindings shown there.
    pub bar: Option<(&'static str, &'static str)>,
}

pub const fn key(code: KeyCode) -> Key {
    Key {
        code,
        modifiers: KeyModifiers::NONE,
    }
}
pub const fn shift(code: KeyCode) -> Key {
    Key {
        code,
        modifiers: KeyModifiers::SHIFT,
    }
}
pub const fn ctrl(c: char) -> Key {
    Key {
        code: KeyCode::Char(c),
        modifiers: KeyModifiers::CONTROL,
    }
}
pub const fn ch(c: char) -> Key {
    key(KeyCode::Char(c))
}

pub const fn bind(
    context: Context,
    keys: &'static [Key],
    label: &'static str,
    help: &'static str,
    action: Action,
) -> Binding {
    Binding {
        context,
        keys,
        label,
        help,
        action,
        bar: None,
    }
}

impl Binding {
    pub const fn in_bar(self, keys: &'static str, word: &'static str) -> Binding {
        Binding {
            bar: Some((keys, word)),
            ..self
        }
    }
}

use Context::{Baseline, Browse, Fields, Help, Question, Typing};
use KeyCode::{
    BackTab, Backspace, Down, End, Enter, Esc, Home, Left, PageDown, PageUp, Right, Tab, Up,
};

pub static BINDINGS: &[Binding] = &[
    bind(
        Fields,
        &[key(Up), ch('k')],
        "↑/k",
        "previous field",
        Action::Move(-1),
    ),
    bind(
        Fields,
        &[key(Down), ch('j')],
        "↓/j",
        "next field",
        Action::Move(1),
    )
    .in_bar("↑↓", "move"),
    bind(
        Fields,
        &[key(PageUp)],
        "PgUp",
        "ten fields up",
        Action::Move(-10),
    ),
    bind(
        Fields,
        &[key(PageDown)],
        "PgDn",
        "ten fields down",
        Action::Move(10),
    ),
    bind(
        Fields,
        &[key(Home), ch('g')],
        "Home/g",
        "first field",
        Action::Move(i32::MIN),
    ),
    bind(
        Fields,
        &[key(End), ch('G')],
        "End/G",
        "last field",
        Action::Move(i32::MAX),
    ),
    bind(
        Fields,
        &[key(Left), ch('h')],
        "←/h",
        "nudge down one step",
        Action::Nudge {
            steps: -1,
            coarse: false,
        },
    )
    .in_bar("←→", "nudge"),
    bind(
        Fields,
        &[key(Right), ch('l')],
        "→/l",
        "nudge up one step",
        Action::Nudge {
            steps: 1,
            coarse: false,
        },
    ),
    bind(
        Fields,
        &[shift(Left), ch('H')],
        "Shift-←/H",
        "nudge down a coarse step",
        Action::Nudge {
            steps: -1,
            coarse: true,
        },
    ),
    bind(
        Fields,
        &[shift(Right), ch('L')],
        "Shift-→/L",
        "nudge up a coarse step",
        Action::Nudge {
            steps: 1,
            coarse: true,
        },
    ),
    bind(
        Fields,
        &[key(Enter)],
        "Enter",
        "type a value",
        Action::StartEdit,
    )
    .in_bar("Enter", "edit"),
    bind(
        Browse,
        &[ch('u'), ctrl('z')],
        "u/Ctrl-z",
        "undo",
        Action::Undo,
    )
    .in_bar("u", "undo"),
    bind(Browse, &[ctrl('r')], "Ctrl-r", "redo", Action::Redo),
    bind(Browse, &[ctrl('s')], "Ctrl-s", "save", Action::Save).in_bar("^S", "save"),
    bind(
        Browse,
        &[ch('S')],
        "S",
        "save as a new file",
        Action::SaveAs,
    ),
    bind(
        Browse,
        &[ch('e')],
        "e",
        "export every table as CSV",
        Action::Export,
    )
    .in_bar("e", "export"),
    bind(Browse, &[key(Tab)], "Tab", "next screen", Action::Tab(1)),
    bind(
        Browse,
        &[key(BackTab), shift(BackTab)],
        "Shift-Tab",
        "previous screen",
        Action::Tab(-1),
    ),
    bind(
        Browse,
        &[
            ch('1'),
            ch('2'),
            ch('3'),
            ch('4'),
            ch('5'),
            ch('6'),
            ch('7'),
            ch('8'),
            ch('9'),
        ],
        "1..N",
        "go to screen N",
        Action::GoTo,
    ),
    bind(Browse, &[ch('?')], "?", "help", Action::Help).in_bar("?", "help"),
    bind(
        Browse,
        &[ch('q'), ctrl('c')],
        "q",
        "quit (asks if unsaved)",
        Action::Quit,
    )
    .in_bar("q", "quit"),
    bind(
        Browse,
        &[ch('b')],
        "b",
        "baseline: pin this setup",
        Action::PinBaseline,
    ),
    bind(
        Baseline,
        &[ch('B')],
        "B",
        "clear the baseline",
        Action::ClearBaseline,
    )
    .in_bar("b/B", "Δ"),
    bind(Typing, &[key(Enter)], "Enter", "accept", Action::Submit).in_bar("Enter", "accept"),
    bind(
        Typing,
        &[key(Esc), ctrl('c')],
        "Esc",
        "cancel",
        Action::Cancel,
    )
    .in_bar("Esc", "cancel"),
    bind(
        Typing,
        &[key(Backspace)],
        "Backspace",
        "delete a character",
        Action::Backspace,
    ),
    bind(Typing, &[ctrl('u')], "Ctrl-u", "clear", Action::Clear).in_bar("^U", "clear"),
    bind(Question, &[ch('y')], "y", "yes", Action::Yes).in_bar("y", "yes"),
    bind(Question, &[ch('n')], "n", "no", Action::No).in_bar("n", "no"),
    bind(
        Question,
        &[ch('r')],
        "r",
        "reload from disk",
        Action::Reload,
    )
    .in_bar("r", "reload"),
    bind(
        Question,
        &[key(Esc), ctrl('c')],
        "Esc",
        "back to the workbench",
        Action::Cancel,
    )
    .in_bar("Esc", "back"),
    bind(
        Help,
        &[key(Up), ch('k')],
        "↑/k",
        "scroll up a line",
        Action::Scroll(-1),
    ),
    bind(
        Help,
        &[key(Down), ch('j')],
        "↓/j",
        "scroll down a line",
        Action::Scroll(1),
    )
    .in_bar("↑↓", "scroll"),
    bind(
        Help,
        &[key(PageUp)],
        "PgUp",
        "scroll up ten lines",
        Action::Scroll(-10),
    ),
    bind(
        Help,
        &[key(PageDown)],
        "PgDn",
        "scroll down ten lines",
        Action::Scroll(10),
    ),
    bind(
        Help,
        &[key(Home), ch('g')],
        "Home/g",
        "the top",
        Action::Scroll(i32::MIN),
    ),
    bind(
        Help,
        &[key(End), ch('G')],
        "End/G",
        "the end",
        Action::Scroll(i32::MAX),
    ),
    bind(
        Help,
        &[ch('?'), key(Esc), ch('q'), ctrl('c')],
        "?/Esc",
        "close help",
        Action::Cancel,
    )
    .in_bar("?/Esc", "close"),
];

/// The context a mode reads keys in.
pub fn context(mode: &Mode) -> Context {
    match mode {
        Mode::Browse => Browse,
        Mode::Editing { .. } | Mode::Prompt { .. } => Typing,
        Mode::ConfirmQuit | Mode::ConfirmOverwrite { .. } => Question,
        Mode::Help { .. } => Help,
    }
}

/// The bindings of one context in the table, in table order.
pub fn table(context: Context) -> impl Iterator<Item = &'static Binding> {
    BINDINGS.iter().filter(move |b| b.context == context)
}

/// What the keys do now: in the app's mode, on its screen. Browsing, that is the screen's
/// own keys, the field keys where the screen shows fields, the keys of every screen and, with
/// a baseline, the key that clears it.
pub fn offered(app: &App) -> Vec<&'static Binding> {
    let context = context(&app.mode);
    let screen = app.screen();
    let own = match context {
        Browse => screen.keys(),
        _ => Vec::new(),
    };
    let fields = context == Browse && screen.fields().any();
    let baseline = context == Browse && app.baseline().is_some();
    own.into_iter()
        .chain(BINDINGS.iter().filter(|b| {
            b.context == context
                || (fields && b.context == Fields)
                || (baseline && b.context == Baseline)
        }))
        .collect()
}

/// The action for a key press, from the keys [`offered`] now; typed characters become
/// `Action::Input`. A digit bound to `Action::GoTo` becomes `Action::GoToScreen` when there
/// is a screen with that number.
pub fn action_for(app: &App, event: KeyEvent) -> Option<Action> {
    let pressed = normalised(Key {
        code: event.code,
        modifiers: event.modifiers,
    });
    let found = offered(app)
        .into_iter()
        .find(|b| b.keys.iter().any(|k| normalised(*k) == pressed));
    match (found.map(|b| b.action), event.code) {
        (Some(Action::GoTo), KeyCode::Char(c)) => c
            .to_digit(10)
            .map(|d| d as usize - 1)
            .filter(|i| *i < app.screens().len())
            .map(Action::GoToScreen),
        (Some(action), _) => Some(action),
        (None, KeyCode::Char(c))
            if context(&app.mode) == Typing && !event.modifiers.contains(KeyModifiers::CONTROL) =>
        {
            Some(Action::Input(c))
        }
        _ => None,
    }
}

/// A typed character carries its own case, so Shift is ignored for characters
/// (terminals differ in whether they report it).
fn normalised(k: Key) -> Key {
    match k.code {
        KeyCode::Char(_) => Key {
            code: k.code,
            modifiers: k.modifiers - KeyModifiers::SHIFT,
        },
        _ => k,
    }
}

/// How a binding's keys are written in help; the digits name as many screens as there are.
pub fn label(binding: &Binding, screens: usize) -> String {
    match binding.action {
        Action::GoTo => format!("1..{screens}"),
        _ => binding.label.to_string(),
    }
}

/// The key bar for what the keys do now: (keys, word).
pub fn bar(app: &App) -> Vec<(&'static str, &'static str)> {
    offered(app).into_iter().filter_map(|b| b.bar).collect()
}
