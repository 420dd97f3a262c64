//! The workbench: terminal setup, the event loop, state (`app`), keys and drawing (`ui`).

pub mod app;
pub mod keys;
pub mod theme;
pub mod ui;
pub mod worker;

use std::time::Duration;

use crossterm::event::{self, Event, KeyEventKind};

use crate::setup::SetupFile;
use app::App;
use theme::Theme;

/// Runs the workbench until the user quits. The terminal is restored on return and on panic.
pub fn run(file: SetupFile, theme: Theme) -> std::io::Result<()> {
    let mut terminal = ratatui::init();
    let result = event_loop(&mut terminal, App::new(file).with_worker(), &theme);
    ratatui::restore();
    result
}

/// Draws when something changed: a key, a resize, or results coming from the worker.
fn event_loop(
    terminal: &mut ratatui::DefaultTerminal,
    mut app: App,
    theme: &Theme,
) -> std::io::Result<()> {
    let mut redraw = true;
    while !app.quit {
        if redraw {
            terminal.draw(|frame| ui::render(&app, theme, frame))?;
        }
        let wait = if app.is_solving() { 5 } else { 200 };
        redraw = false;
        if event::poll(Duration::from_millis(wait))? {
            redraw = true;
            if let Event::Key(key) = event::read()?
                && key.kind != KeyEventKind::Release
                && let Some(action) = keys::action_for(&app.mode, key)
            {
                app.update(action);
            }
        }
        redraw |= app.receive();
    }
    Ok(())
}
