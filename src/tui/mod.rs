//! The workbench: terminal setup, the event loop, state (`app`), keys and drawing (`ui`).

pub mod app;
pub mod keys;
pub mod theme;
pub mod ui;

use crossterm::event::{self, Event, KeyEventKind};

use crate::setup::SetupFile;
use app::App;
use theme::Theme;

/// Runs the workbench until the user quits. The terminal is restored on return and on panic.
pub fn run(file: SetupFile, theme: Theme) -> std::io::Result<()> {
    let mut terminal = ratatui::init();
    let result = event_loop(&mut terminal, App::new(file), &theme);
    ratatui::restore();
    result
}

fn event_loop(
    terminal: &mut ratatui::DefaultTerminal,
    mut app: App,
    theme: &Theme,
) -> std::io::Result<()> {
    while !app.quit {
        terminal.draw(|frame| ui::render(&app, theme, frame))?;
        if let Event::Key(key) = event::read()?
            && key.kind != KeyEventKind::Release
            && let Some(action) = keys::action_for(&app.mode, key)
        {
            app.update(action);
        }
    }
    Ok(())
}
