//! The workbench's input that must not lose a user's edits: pastes arrive as text (never as
//! keys that accept, quit or answer), and a terminal too small to draw in edits nothing.

use crate::common;

use common::tui::{builtin_app, go_to, key};
use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};
use trackside::tui::app::Mode;
use trackside::tui::handle;

fn paste(app: &mut trackside::tui::app::App, text: &str) {
    handle(app, Event::Paste(text.to_string()), true);
}

fn buffer(app: &trackside::tui::app::App) -> &str {
    match &app.mode {
        Mode::Editing { buffer, .. } => buffer,
        other => panic!("not editing: {other:?}"),
    }
}

#[test]
fn a_pasted_line_break_does_not_accept_quit_or_answer() {
    let mut app = builtin_app();
    go_to(&mut app, "vehicle.mass_kg");
    key(&mut app, KeyCode::Right);
    assert!(app.is_dirty());
    go_to(&mut app, "meta.notes");
    key(&mut app, KeyCode::Enter);
    let before = buffer(&app).to_string();
    paste(&mut app, "\nqy");
    assert!(!app.quit);
    assert_eq!(
        buffer(&app),
        before,
        "a paste of several lines is refused whole"
    );
    assert!(
        matches!(&app.mode, Mode::Editing { error: Some(e), .. } if e.contains("several lines"))
    );
    key(&mut app, KeyCode::Esc);
    assert!(app.is_dirty(), "the unsaved edit is still there");
}

#[test]
fn a_long_paste_is_taken_whole_and_one_trailing_line_break_is_dropped() {
    let mut app = builtin_app();
    go_to(&mut app, "meta.notes");
    key(&mut app, KeyCode::Enter);
    let before = buffer(&app).to_string();
    let long = "x".repeat(10_000);
    paste(&mut app, &format!("{long}\r\n"));
    assert_eq!(buffer(&app), format!("{before}{long}"));
}

#[test]
fn a_paste_drops_control_characters() {
    let mut app = builtin_app();
    go_to(&mut app, "vehicle.mass_kg");
    key(&mut app, KeyCode::Enter);
    key(&mut app, KeyCode::Char('u'));
    handle(
        &mut app,
        Event::Key(KeyEvent::new(KeyCode::Char('u'), KeyModifiers::CONTROL)),
        true,
    );
    paste(&mut app, "2\u{1b}[2J90");
    assert_eq!(buffer(&app), "2[2J90");
}

#[test]
fn a_paste_while_browsing_changes_nothing() {
    let mut app = builtin_app();
    paste(&mut app, "qy\n");
    assert!(!app.quit);
    assert_eq!(app.mode, Mode::Browse);
    assert!(!app.is_dirty());
}

#[test]
fn keys_edit_nothing_while_the_terminal_is_too_small() {
    let mut app = builtin_app();
    go_to(&mut app, "vehicle.mass_kg");
    for code in [KeyCode::Right, KeyCode::Enter, KeyCode::Char('u')] {
        handle(&mut app, Event::Key(KeyEvent::from(code)), false);
    }
    handle(&mut app, Event::Paste("1".into()), false);
    assert!(!app.is_dirty());
    assert_eq!(app.mode, Mode::Browse);
    // q still quits (and asks first when there are unsaved changes, which can be answered).
    key(&mut app, KeyCode::Right);
    handle(
        &mut app,
        Event::Key(KeyEvent::from(KeyCode::Char('q'))),
        false,
    );
    assert_eq!(app.mode, Mode::ConfirmQuit);
    handle(
        &mut app,
        Event::Key(KeyEvent::from(KeyCode::Char('y'))),
        false,
    );
    assert!(app.quit);
}

#[test]
fn a_setup_name_with_escape_sequences_draws_no_control_character() {
    let name = trackside::setup::Override {
        key: "meta.name".into(),
        value: "\u{1b}]0;TITLE\u{7}\u{1b}[2J car".into(),
    };
    let app = trackside::tui::app::App::new(trackside::setup::builtin(&[name]).unwrap());
    assert!(app.setup.meta.name.contains('\u{1b}'));
    let screen = common::tui::screen(&app, 120, 40);
    assert!(
        !screen.contains(|c: char| c.is_control() && c != '\n'),
        "{screen:?}"
    );
    assert!(screen.contains("car"));
}
