//! Drawing the frame around the screen shown: the tab line, the selected field's range, the
//! status line, the key bar and the overlays (help, prompts, questions).

pub mod help;

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Wrap};

use super::app::{App, Mode, Purpose};
use super::ascii;
use super::keys;
use super::theme::Theme;
use super::widgets::text::fit;
use crate::setup::Kind;
use crate::setup::fields::format_number;
use crate::solve::Needs;

/// The smallest terminal every screen is drawn for.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;

/// Whether the workbench can be drawn in a terminal of this size.
pub fn fits(width: u16, height: u16) -> bool {
    width >= MIN_WIDTH && height >= MIN_HEIGHT
}

/// Draws the frame; with `--ascii`, every glyph left is then spelt in ASCII.
pub fn render(app: &App, theme: &Theme, frame: &mut Frame) {
    draw(app, theme, frame);
    if theme.ascii {
        let area = frame.area();
        ascii::asciify(frame.buffer_mut(), area);
    }
}

fn draw(app: &App, theme: &Theme, frame: &mut Frame) {
    let area = frame.area();
    if !fits(area.width, area.height) {
        let question = if app.mode == Mode::ConfirmQuit {
            "quit and lose the unsaved changes? (y/n)"
        } else {
            "no key edits the setup until it is larger; q quits"
        };
        let text = format!(
            "terminal too small: {}x{}; trackside needs at least {MIN_WIDTH}x{MIN_HEIGHT}; \
             {question}",
            area.width, area.height
        );
        frame.render_widget(Paragraph::new(text).wrap(Wrap { trim: true }), area);
        return;
    }
    // The range line and the status line take a second row when their text is longer than
    // the terminal is wide, so that a reason or a unit is never cut.
    let (info_text, status_text) = (info_line(app, theme), status_line(app, theme));
    let rows = |line: &Line| (line.width() as u16).div_ceil(area.width).clamp(1, 2);
    let [tabs, body, info, status, bar] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Min(0),
        Constraint::Length(rows(&info_text)),
        Constraint::Length(rows(&status_text)),
        Constraint::Length(1),
    ])
    .areas(area);
    frame.render_widget(tab_line(app, theme, area.width), tabs);
    app.screen().render(app, theme, body, frame.buffer_mut());
    frame.render_widget(Paragraph::new(info_text).wrap(Wrap { trim: false }), info);
    frame.render_widget(
        Paragraph::new(status_text).wrap(Wrap { trim: false }),
        status,
    );
    frame.render_widget(key_bar(app, theme), bar);
    match &app.mode {
        Mode::Help { scroll } => help::render(app, theme, frame, body, *scroll),
        Mode::Prompt {
            purpose,
            buffer,
            error,
        } => prompt(theme, frame, body, *purpose, buffer, error.as_deref()),
        Mode::ConfirmQuit => question(app, theme, frame, body, "Quit and discard unsaved changes?"),
        Mode::ConfirmOverwrite { .. } => {
            let text = app
                .status
                .as_ref()
                .map_or("Overwrite?", |s| s.text.as_str());
            question(app, theme, frame, body, text)
        }
        Mode::Browse | Mode::Editing { .. } => {}
    }
}

/// The narrowest room the setup's name is given on the tab line, its two leading spaces
/// included.
const NAME_ROOM: usize = 8;

/// The tabs, then the setup's name in the room left, cut with an ellipsis; the program's name
/// before them where it leaves the name room (at 80 columns it does not).
fn tab_line<'a>(app: &App, theme: &Theme, width: u16) -> Line<'a> {
    let brand = Span::styled(" trackside ", theme.title());
    let tabs_width: usize = app
        .screens()
        .iter()
        .enumerate()
        .map(|(i, s)| format!(" {} {} ", i + 1, s.title()).chars().count())
        .sum();
    let mut spans = Vec::new();
    if brand.width() + tabs_width + NAME_ROOM <= width as usize {
        spans.push(brand);
    }
    for (i, s) in app.screens().iter().enumerate() {
        let label = format!(" {} {} ", i + 1, s.title());
        let style = if i == app.current_screen() {
            theme.selected()
        } else {
            theme.dim()
        };
        spans.push(Span::styled(label, style));
    }
    let used: usize = spans.iter().map(Span::width).sum();
    let room = (width as usize).saturating_sub(used + 2);
    let name = fit(&app.setup.meta.name, room, theme.ellipsis());
    spans.push(Span::raw(format!("  {name}")));
    Line::from(spans)
}

/// The selected key's range and steps, or why a typed value was refused.
fn info_line<'a>(app: &App, theme: &Theme) -> Line<'a> {
    if let Mode::Editing { error: Some(e), .. } = &app.mode {
        return Line::styled(format!(" {}: {e}", app.field().key), theme.error());
    }
    let f = app.field();
    // "a number, " goes without saying before a range.
    let expected = f.expected();
    let expected = expected.strip_prefix("a number, ").unwrap_or(&expected);
    let mut text = format!(" {}: {expected}", f.key);
    if let Kind::Real { step, coarse, .. } | Kind::OptionalReal { step, coarse, .. } = f.kind {
        text += &format!(
            "; step {} (Shift {})",
            format_number(step),
            format_number(coarse)
        );
    }
    if let Some(b) = app.baseline() {
        let base = f.value(&b.setup);
        if base != f.value(&app.setup) {
            text += &format!(" · baseline {}", base.display());
        }
    }
    match app.problem_for(f.key) {
        Some(p) => Line::styled(format!(" {}: {p}", f.key), theme.error()),
        None => Line::styled(text, theme.dim()),
    }
}

fn status_line<'a>(app: &App, theme: &Theme) -> Line<'a> {
    let mut spans = vec![Span::raw(format!(" {}", app.file.display_name()))];
    if app.is_dirty() {
        spans.push(Span::styled(" [modified]", theme.changed()));
    }
    match (&app.results, app.last_solve) {
        _ if app.is_solving() => spans.push(Span::styled(
            " · solving… (the numbers shown are the last setup's)",
            theme.changed(),
        )),
        (Some(results), Some(t)) => {
            let ms = |t: std::time::Duration| t.as_secs_f64() * 1e3;
            spans.push(Span::raw(match app.first_answer_took() {
                Some(first) if results.is_whole() => format!(
                    " · solved: this screen in {:.2} ms, all in {:.2} ms",
                    ms(first),
                    ms(t)
                ),
                Some(first) => format!(" · this screen solved in {:.2} ms", ms(first)),
                None => format!(" · solved in {:.2} ms", ms(t)),
            }));
            if app.problems_stop_ride_only {
                spans.push(Span::styled(
                    format!(" but Ride: {} problem(s)", app.problems.len()),
                    theme.error(),
                ));
            }
            if !results.is_whole() {
                let others = (results.current != Needs::ALL).then_some("other screens");
                let parts: Vec<&str> = others
                    .into_iter()
                    .chain(results.solving.iter().map(|p| p.name()))
                    .collect();
                spans.push(Span::styled(
                    format!(" · solving: {}", parts.join(", ")),
                    theme.changed(),
                ));
            }
        }
        _ => spans.push(Span::styled(
            format!(" · not solved: {} problem(s)", app.problems.len()),
            theme.error(),
        )),
    }
    if let Some(b) = app.baseline() {
        spans.push(Span::raw(format!(" · Δ vs {}", b.label)));
        if b.is_solving() {
            spans.push(Span::styled(" (solving…)", theme.changed()));
        }
    }
    if let Some(s) = &app.status
        && !matches!(app.mode, Mode::ConfirmOverwrite { .. })
    {
        let style = if s.error {
            theme.error()
        } else {
            Style::default()
        };
        spans.push(Span::styled(format!(" · {}", s.text), style));
    }
    Line::from(spans)
}

fn key_bar<'a>(app: &App, theme: &Theme) -> Line<'a> {
    let mut spans = vec![Span::raw(" ")];
    for (keys, word) in keys::bar(app) {
        spans.push(Span::styled(keys, theme.title()));
        spans.push(Span::raw(format!(" {word}  ")));
    }
    Line::from(spans)
}

/// A box of `width`×`height` in the middle of `area`.
fn centered(area: Rect, width: u16, height: u16) -> Rect {
    area.centered(
        Constraint::Length(width.min(area.width)),
        Constraint::Length(height.min(area.height)),
    )
}

fn prompt(
    theme: &Theme,
    frame: &mut Frame,
    area: Rect,
    purpose: Purpose,
    buffer: &str,
    error: Option<&str>,
) {
    let title = match purpose {
        Purpose::SaveAs => " Save as: file name ",
        Purpose::Export => " Export CSV: folder ",
    };
    let popup = centered(area, 70, 5);
    frame.render_widget(Clear, popup);
    let mut lines = vec![Line::raw(format!("{buffer}{}", theme.cursor()))];
    if let Some(e) = error {
        lines.push(Line::styled(e.to_string(), theme.error()));
    }
    let block = Block::bordered().border_set(theme.border()).title(title);
    frame.render_widget(Paragraph::new(lines).block(block), popup);
}

fn question(app: &App, theme: &Theme, frame: &mut Frame, area: Rect, text: &str) {
    let popup = centered(area, 70, 5);
    frame.render_widget(Clear, popup);
    let hint: Vec<String> = keys::bar(app)
        .iter()
        .map(|(k, w)| format!("{k} {w}"))
        .collect();
    let lines = vec![
        Line::raw(text.to_string()),
        Line::styled(hint.join("   "), theme.dim()),
    ];
    let block = Block::bordered()
        .border_set(theme.border())
        .title(" Confirm ");
    frame.render_widget(
        Paragraph::new(lines).wrap(Wrap { trim: true }).block(block),
        popup,
    );
}
