//! Driving the workbench in tests: key events into `App::update`, frames drawn into a
//! TestBackend, insta snapshots at 80x24 and 120x40.

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use trackside::setup;
use trackside::tui::keys;
use trackside::tui::theme::Theme;
use trackside::tui::ui;
use trackside::tui::{app::App, screens::Screen};

pub fn press(app: &mut App, code: KeyCode, modifiers: KeyModifiers) {
    if let Some(action) = keys::action_for(app, KeyEvent::new(code, modifiers)) {
        app.update(action);
    }
}

pub fn key(app: &mut App, code: KeyCode) {
    press(app, code, KeyModifiers::NONE);
}

pub fn typed(app: &mut App, text: &str) {
    text.chars().for_each(|c| key(app, KeyCode::Char(c)));
}

pub fn builtin_app() -> App {
    App::new(setup::builtin(&[]).unwrap())
}

/// Moves the cursor to a field by pressing ↓ from the top.
pub fn go_to(app: &mut App, key_name: &str) {
    key(app, KeyCode::Home);
    while app.field().key != key_name {
        let before = app.selected;
        key(app, KeyCode::Down);
        assert_ne!(before, app.selected, "{key_name} not reached");
    }
}

pub fn screen(app: &App, width: u16, height: u16) -> String {
    let theme = Theme {
        color: false,
        ascii: false,
    };
    screen_with(app, &theme, width, height)
}

/// The screen drawn with `theme`, each row's trailing spaces trimmed.
pub fn screen_with(app: &App, theme: &Theme, width: u16, height: u16) -> String {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).unwrap();
    terminal.draw(|f| ui::render(app, theme, f)).unwrap();
    let buffer = terminal.backend().buffer();
    (0..height)
        .map(|y| {
            (0..width)
                .map(|x| buffer[(x, y)].symbol())
                .collect::<String>()
                .trim_end()
                .to_string()
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Snapshots of the screen at 80x24 and 120x40, named after the test file that calls this.
#[track_caller]
pub fn snapshot(name: &str, app: &App) {
    // The calling test file's stem (`screen_lap` for `tests/suite/screen_lap.rs`): every file
    // is a module of one test crate, so the crate's name no longer tells them apart.
    let caller = std::path::Path::new(std::panic::Location::caller().file())
        .file_stem()
        .and_then(|s| s.to_str())
        .expect("a test file's name")
        .to_owned();
    for (w, h) in [(80, 24), (120, 40)] {
        let text = screen(app, w, h);
        // The solve time is measured, so it changes from run to run.
        let filters = vec![
            (r"solved in \d+\.\d\d ms", "solved in [t] ms"),
            // A setup loaded by path shows it: keep only the part inside the project.
            (r" /\S*/setups/", " setups/"),
        ];
        // Files are named `<test file>__<name>_<size>.snap` in `tests/suite/snapshots`,
        // whichever test file calls this.
        insta::with_settings!({
            filters => filters,
            snapshot_path => "../snapshots",
            prepend_module_to_snapshot => false,
        }, {
            insta::assert_snapshot!(
                format!("{caller}__{name}_{w}x{h}"),
                text
            );
        });
    }
}

/// Switches to the screen of type `T` with its digit key, as a user would.
pub fn show<T: Screen>(app: &mut App) {
    let index = app
        .screens()
        .iter()
        .position(|s| (&**s as &dyn std::any::Any).is::<T>())
        .expect("a registered screen");
    let digit = char::from_digit(index as u32 + 1, 10).expect("screens 1..9");
    key(app, KeyCode::Char(digit));
    assert_eq!(app.current_screen(), index);
}

/// The view of the registered screen of type `T`.
pub fn view<T: Screen>(app: &App) -> &T {
    app.view::<T>().expect("a registered screen")
}
