//! The help overlay, printed from the keys offered on the screen shown: the field keys where
//! it shows fields, the screen's own keys, the keys of every screen, then typing, questions
//! and help itself. It takes two columns where they fit whole, and scrolls otherwise.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Block, Clear, Paragraph};

use super::{MIN_HEIGHT, centered};
use crate::tui::app::App;
use crate::tui::keys::{self, Binding, Context};
use crate::tui::theme::Theme;

/// The width of the keys column.
const LABEL_WIDTH: usize = 11;
/// Columns between the two halves of a page shown side by side.
const COLUMN_GAP: u16 = 2;
/// Rows of the frame that are not the body: the tab line, the field info, the status line
/// and the key bar.
const FRAME_ROWS: u16 = 4;

/// The sections of help on the screen shown: a title and its bindings.
fn sections(app: &App) -> Vec<(String, Vec<&'static Binding>)> {
    let screen = app.screen();
    let mut sections = Vec::new();
    if screen.fields().any() {
        sections.push(("Fields".to_string(), keys::table(Context::Fields).collect()));
    }
    let own = screen.keys();
    if !own.is_empty() {
        sections.push((format!("{} screen", screen.title()), own));
    }
    let mut contexts = vec![(Context::Browse, "Every screen")];
    if app.baseline().is_some() {
        contexts.push((Context::Baseline, "With a baseline"));
    }
    contexts.extend([
        (Context::Typing, "Typing a value or name"),
        (Context::Question, "Questions"),
        (Context::Help, "Help"),
    ]);
    for (context, title) in contexts {
        sections.push((title.to_string(), keys::table(context).collect()));
    }
    sections
}

/// The help page, one line per binding, a blank line between sections.
fn lines(app: &App, theme: &Theme) -> Vec<Line<'static>> {
    let screens = app.screens().len();
    let mut lines = Vec::new();
    for (title, bindings) in sections(app) {
        if !lines.is_empty() {
            lines.push(Line::raw(""));
        }
        lines.push(Line::styled(title, theme.section()));
        for b in bindings {
            let label = keys::label(b, screens);
            lines.push(Line::raw(format!("{label:<LABEL_WIDTH$}{}", b.help)));
        }
    }
    lines
}

/// Rows of help text in a terminal `height` rows high (inside the overlay's border).
fn rows(height: u16) -> usize {
    usize::from(height.saturating_sub(FRAME_ROWS + 2))
}

/// The furthest help scrolls: until its last line shows in the smallest terminal.
pub fn last_scroll(app: &App) -> usize {
    let sections = sections(app);
    // A title line per section, a line per binding, a blank line between sections.
    let page: usize = sections.iter().map(|(_, b)| b.len() + 1).sum::<usize>() + sections.len() - 1;
    page.saturating_sub(rows(MIN_HEIGHT))
}

pub fn render(app: &App, theme: &Theme, frame: &mut Frame, area: Rect, scroll: usize) {
    let mut lines = lines(app, theme);
    let popup = centered(area, area.width.saturating_sub(4), area.height);
    frame.render_widget(Clear, popup);
    let rows = usize::from(popup.height.saturating_sub(2));
    let block = Block::bordered().border_set(theme.border());
    if lines.len() <= rows {
        let block = block.title(" Keys ");
        frame.render_widget(Paragraph::new(lines).block(block), popup);
        return;
    }
    let columns = popup.width.saturating_sub(2);
    if let Some((left_end, right_start)) = split_point(&lines, rows) {
        let widest = |part: &[Line]| part.iter().map(Line::width).max().unwrap_or(0) as u16;
        let left_width = widest(&lines[..left_end]) + COLUMN_GAP;
        if left_width + widest(&lines[right_start..]) <= columns {
            let block = block.title(" Keys ");
            let inner = block.inner(popup);
            frame.render_widget(block, popup);
            let [left_area, right_area] =
                Layout::horizontal([Constraint::Length(left_width), Constraint::Fill(1)])
                    .areas(inner);
            let right = lines.split_off(right_start);
            lines.truncate(left_end);
            frame.render_widget(Paragraph::new(lines), left_area);
            frame.render_widget(Paragraph::new(right), right_area);
            return;
        }
    }
    let top = scroll.min(lines.len() - rows);
    let title = format!(
        " Keys: lines {}-{} of {} (↑↓ PgUp PgDn scroll) ",
        top + 1,
        top + rows,
        lines.len()
    );
    let shown: Vec<Line> = lines.into_iter().skip(top).take(rows).collect();
    frame.render_widget(Paragraph::new(shown).block(block.title(title)), popup);
}

/// Where the page splits into two columns of at most `rows` lines: at a blank line near the
/// middle where one falls (left out), else in the middle. `None` when two columns do not hold
/// it; otherwise the end of the left column and the start of the right.
fn split_point(lines: &[Line], rows: usize) -> Option<(usize, usize)> {
    let half = lines.len().div_ceil(2);
    let split = (half..lines.len())
        .find(|i| lines[*i].width() == 0)
        .filter(|i| *i <= rows)
        .unwrap_or(half);
    let blank = usize::from(lines.get(split).is_some_and(|l| l.width() == 0));
    (split <= rows && lines.len() - split - blank <= rows).then_some((split, split + blank))
}
