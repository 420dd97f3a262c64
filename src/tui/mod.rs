//! The workbench: terminal setup, the event loop, state (`app`), keys, the screens and the
//! frame drawn around them (`ui`).

pub mod app;
pub mod ascii;
pub mod keys;
pub mod screens;
pub mod sweeper;
pub mod theme;
pub mod ui;
pub mod widgets;
pub mod worker;

use std::time::{Duration, Instant};

use crossterm::event::{self, DisableBracketedPaste, EnableBracketedPaste, Event, KeyEventKind};
use crossterm::execute;

use crate::baseline::Baseline;
use crate::setup::SetupFile;
use app::App;
use theme::Theme;

/// The longest a burst of queued events is read before the next frame is drawn.
const DRAIN_BUDGET: Duration = Duration::from_millis(30);

/// Runs the workbench, compared against `baseline` when there is one, until the user quits.
/// The terminal is restored on return and on panic.
/// Bracketed paste is on, so that a paste arrives as one piece of text and not as keys (a
/// pasted line break would otherwise press Enter, and a pasted `q` quit).
pub fn run(file: SetupFile, baseline: Option<Baseline>, theme: Theme) -> std::io::Result<()> {
    let mut terminal = ratatui::init();
    let ratatui_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        execute!(std::io::stdout(), DisableBracketedPaste).ok();
        ratatui_hook(info);
    }));
    execute!(std::io::stdout(), EnableBracketedPaste).ok();
    let app = App::new(file).with_worker().with_baseline(baseline);
    let result = event_loop(&mut terminal, app, &theme);
    execute!(std::io::stdout(), DisableBracketedPaste).ok();
    ratatui::restore();
    result
}

/// Draws when something changed: keys, a paste, a resize, or results coming from the worker.
/// Every event already queued is read before the next frame (within [`DRAIN_BUDGET`]), so a
/// burst of keys costs one frame and the screen shows where the burst ended; an answer from
/// the worker ends the reading at once, so its results are drawn however long the burst.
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
        let wait = if app.is_waiting() || app.sweep().is_solving() {
            5
        } else {
            200
        };
        redraw = false;
        if event::poll(Duration::from_millis(wait))? {
            let started = Instant::now();
            loop {
                let area = terminal.size()?;
                redraw |= handle(&mut app, event::read()?, ui::fits(area.width, area.height));
                // Results that have come are drawn whatever the queue still holds.
                let answered = app.receive();
                redraw |= answered;
                if app.quit
                    || answered
                    || started.elapsed() > DRAIN_BUDGET
                    || !event::poll(Duration::ZERO)?
                {
                    break;
                }
            }
        }
        redraw |= app.receive();
    }
    Ok(())
}

/// Applies one terminal event; true when the screen may have changed. While the terminal is
/// too small to draw the workbench, keys other than quit do nothing: the user cannot see
/// what they would change.
pub fn handle(app: &mut App, event: Event, fits: bool) -> bool {
    match event {
        Event::Key(key) if key.kind != KeyEventKind::Release => {
            if let Some(action) = keys::action_for(app, key)
                && (fits || action == app::Action::Quit || app.mode == app::Mode::ConfirmQuit)
            {
                app.update(action);
            }
            true
        }
        Event::Paste(text) if fits => {
            app.paste(&text);
            true
        }
        Event::Resize(..) => true,
        _ => false,
    }
}
