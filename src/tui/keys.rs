//! The one key table: it dispatches key presses and it is what the help overlay and the
//! key bar print, so help cannot drift from behaviour.

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use super::app::{Action, Mode};

/// Where a binding applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Context {
    /// Moving around and editing by keys.
    Browse,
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

const fn key(code: KeyCode) -> Key {
    Key {
        code,
        modifiers: KeyModifiers::NONE,
    }
}
const fn shift(code: KeyCode) -> Key {
    Key {
        code,
        modifiers: KeyModifiers::SHIFT,
    }
}
const fn ctrl(c: char) -> Key {
    Key {
        code: KeyCode::Char(c),
        modifiers: KeyModifiers::CONTROL,
    }
}
const fn ch(c: char) -> Key {
    key(KeyCode::Char(c))
}

const fn bind(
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
    const fn in_bar(self, keys: &'static str, word: &'static str) -> Binding {
        Binding {
            bar: Some((keys, word)),
            ..self
        }
    }
}

use Context::{Browse, Help, Question, Typing};
use KeyCode::{
    BackTab, Backspace, Down, End, Enter, Esc, Home, Left, PageDown, PageUp, Right, Tab, Up,
};

pub static BINDINGS: &[Binding] = &[
    bind(
        Browse,
        &[key(Up), ch('k')],
        "↑/k",
        "previous field",
        Action::Move(-1),
    ),
    bind(
        Browse,
        &[key(Down), ch('j')],
        "↓/j",
        "next field",
        Action::Move(1),
    )
    .in_bar("↑↓", "move"),
    bind(
        Browse,
        &[key(PageUp)],
        "PgUp",
        "ten fields up",
        Action::Move(-10),
    ),
    bind(
        Browse,
        &[key(PageDown)],
        "PgDn",
        "ten fields down",
        Action::Move(10),
    ),
    bind(
        Browse,
        &[key(Home), ch('g')],
        "Home/g",
        "first field",
        Action::Move(i32::MIN),
    ),
    bind(
        Browse,
        &[key(End), ch('G')],
        "End/G",
        "last field",
        Action::Move(i32::MAX),
    ),
    bind(
        Browse,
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
        Browse,
        &[key(Right), ch('l')],
        "→/l",
        "nudge up one step",
        Action::Nudge {
            steps: 1,
            coarse: false,
        },
    ),
    bind(
        Browse,
        &[shift(Left), ch('H')],
        "Shift-←/H",
        "nudge down a coarse step",
        Action::Nudge {
            steps: -1,
            coarse: true,
        },
    ),
    bind(
        Browse,
        &[shift(Right), ch('L')],
        "Shift-→/L",
        "nudge up a coarse step",
        Action::Nudge {
            steps: 1,
            coarse: true,
        },
    ),
    bind(
        Browse,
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
        &[ch('1'), ch('2'), ch('3'), ch('4'), ch('5')],
        "1..5",
        "go to screen N",
        Action::GoTo,
    ),
    bind(
        Browse,
        &[ch('a')],
        "a",
        "Tyres: the other axle",
        Action::TyreAxle,
    ),
    bind(
        Browse,
        &[ch('f')],
        "f",
        "Tyres: next load (0.5, 1, 1.5 × static)",
        Action::TyreLoad,
    ),
    bind(
        Browse,
        &[ch('t')],
        "t",
        "Tyres: step responses, cleat run, curves",
        Action::TyreTransient,
    ),
    bind(
        Browse,
        &[ch('z')],
        "z",
        "Tyres cleat run: whole run, cleat, step",
        Action::TyreZoom,
    ),
    bind(
        Browse,
        &[ch('c')],
        "c",
        "next chart (Tyres: one at a time when narrow)",
        Action::NextChart,
    ),
    bind(
        Browse,
        &[ch('d')],
        "d",
        "next table (Tyres: derivation or ring)",
        Action::NextTable,
    ),
    bind(
        Browse,
        &[ch('v')],
        "v",
        "Handling: next analysis speed",
        Action::NextSpeed,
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
        Mode::Help => Help,
    }
}

/// The action for a key press in a mode; typed characters become `Action::Input`.
/// A digit bound to `Action::GoTo` becomes `Action::GoToScreen`.
pub fn action_for(mode: &Mode, event: KeyEvent) -> Option<Action> {
    let context = context(mode);
    let pressed = normalised(Key {
        code: event.code,
        modifiers: event.modifiers,
    });
    let found = BINDINGS
        .iter()
        .filter(|b| b.context == context)
        .find(|b| b.keys.iter().any(|k| normalised(*k) == pressed));
    match (found.map(|b| b.action), event.code) {
        (Some(Action::GoTo), KeyCode::Char(c)) => {
            c.to_digit(10).map(|d| Action::GoToScreen(d as usize - 1))
        }
        (Some(action), _) => Some(action),
        (None, KeyCode::Char(c))
            if context == Typing && !event.modifiers.contains(KeyModifiers::CONTROL) =>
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

/// Help lines for one context: (keys, what they do).
pub fn help_lines(context: Context) -> impl Iterator<Item = (&'static str, &'static str)> {
    BINDINGS
        .iter()
        .filter(move |b| b.context == context)
        .map(|b| (b.label, b.help))
}

/// The key bar for a context: (keys, word).
pub fn bar(context: Context) -> Vec<(&'static str, &'static str)> {
    BINDINGS
        .iter()
        .filter(|b| b.context == context)
        .filter_map(|b| b.bar)
        .collect()
}
