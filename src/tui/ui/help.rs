//! The help overlay, printed from the key table.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Block, Clear, Paragraph};

use super::centered;
use crate::tui::keys::{Context, help_lines};
use crate::tui::theme::Theme;

const SECTIONS: &[(Context, &str)] = &[
    (Context::Browse, "Workbench"),
    (Context::Typing, "Typing a value or name"),
    (Context::Question, "Questions"),
    (Context::Help, "Help"),
];

pub fn render(theme: &Theme, frame: &mut Frame, area: Rect) {
    let mut lines: Vec<Line> = Vec::new();
    for (context, title) in SECTIONS {
        if !lines.is_empty() {
            lines.push(Line::raw(""));
        }
        lines.push(Line::styled(*title, theme.section()));
        for (keys, help) in help_lines(*context) {
            lines.push(Line::raw(format!("{keys:<11}{help}")));
        }
    }
    let popup = centered(area, area.width.saturating_sub(4), area.height);
    frame.render_widget(Clear, popup);
    let block = Block::bordered().border_set(theme.border()).title(" Keys ");
    let inner = block.inner(popup);
    frame.render_widget(block, popup);
    let rows = inner.height as usize;
    if lines.len() <= rows {
        frame.render_widget(Paragraph::new(lines), inner);
        return;
    }
    // Two columns, split at a blank line where one falls near the middle.
    let half = lines.len().div_ceil(2);
    let split = (half..lines.len())
        .find(|i| lines[*i].width() == 0)
        .filter(|i| *i <= rows)
        .unwrap_or(half);
    let right = lines.split_off(split);
    let [left_area, right_area] =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(inner);
    frame.render_widget(Paragraph::new(lines), left_area);
    frame.render_widget(Paragraph::new(right), right_area);
}
