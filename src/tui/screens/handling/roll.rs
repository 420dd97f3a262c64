//! The Handling screen's roll-stiffness table: the study's rows at the selected speed (the
//! `handling_roll_study` table's cells) under its verdict.

use ratatui::text::Line;

use super::tables::speed_head;
use super::{DIGITS, number};
use crate::handling::RollStudy;
use crate::handling::keys as k;
use crate::handling::tables::NOT_FINITE;
use crate::table::Cell;
use crate::tui::theme::Theme;
use crate::tui::widgets::text::fit;

/// The limit in g differs from share to share in the third decimal.
const LIMIT_DIGITS: usize = 4;

/// The study's rows at `v` (the setup's own share last, marked; on a wide panel each axle's own
/// limit too), then the verdict: its advice, and on a wide panel the balance too.
pub(super) fn roll_table(
    study: &RollStudy,
    v: Option<f64>,
    width: u16,
    wide: bool,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let inner = width.saturating_sub(2) as usize;
    let table = &study.table;
    let column = |key: &str| table.columns.iter().position(|c| c.key == key);
    let cell = |row: &[Cell], key: &str| {
        column(key)
            .and_then(|i| row.get(i).cloned())
            .unwrap_or(Cell::Missing {
                missing: NOT_FINITE.into(),
            })
    };
    let rows: Vec<&Vec<Cell>> = table
        .rows
        .iter()
        .filter(|row| v.is_some_and(|v| cell(row, k::V_MPS) == Cell::Number(v)))
        .collect();
    let Some(speed) = v.and_then(|v| study.speeds.iter().find(|s| s.v_mps == v)) else {
        let why = study.unavailable.as_deref().unwrap_or(NOT_FINITE);
        return vec![Line::styled(format!("n/a ({why})"), theme.error())];
    };
    let mut columns: Vec<(&str, &str, usize)> = vec![
        (k::LATERAL_LIMIT_G, "limit g", LIMIT_DIGITS),
        (k::LIMITED_BY, "axle", DIGITS),
    ];
    if wide {
        columns.extend([
            (k::FRONT_LIMIT_G, "front g", LIMIT_DIGITS),
            (k::REAR_LIMIT_G, "rear g", LIMIT_DIGITS),
        ]);
    }
    columns.push((k::UNDERSTEER_GRADIENT_1G_DEG_PER_G, "US°/g 1 g", DIGITS));
    let value = 10;
    let label = inner.saturating_sub(value * columns.len());
    let ellipsis = theme.ellipsis();
    let mut head = format!("{:<label$}", fit(&speed_head(v), label, ellipsis));
    for (_, name, _) in &columns {
        head += &format!("{name:>value$}");
    }
    let mut lines = vec![Line::styled(head, theme.section())];
    // On a narrow panel every other share of the study, so the verdict keeps its room.
    let step = if wide { 1 } else { 2 };
    let shown = rows
        .iter()
        .enumerate()
        .filter(|(i, row)| cell(row, k::POINT) == Cell::from(k::SETUP_POINT) || i % step == 0);
    for (_, row) in shown {
        let share = match cell(row, k::FRONT_SHARE) {
            Cell::Number(s) => format!("{} %", number(s * 100.0)),
            missing => missing.display(DIGITS),
        };
        let name = if cell(row, k::POINT) == Cell::from(k::SETUP_POINT) {
            format!("setup {share}")
        } else {
            format!("front {share}")
        };
        let mut text = format!("{:<label$}", fit(&name, label, ellipsis));
        for (key, _, digits) in &columns {
            let shown = fit(&cell(row, key).display(*digits), value - 1, ellipsis);
            text += &format!("{shown:>value$}");
        }
        let style = if cell(row, k::POINT) == Cell::from(k::SETUP_POINT) {
            theme.title()
        } else {
            ratatui::style::Style::default()
        };
        lines.push(Line::styled(text, style));
    }
    let verdict = if wide {
        speed.verdict.text()
    } else {
        speed.verdict.advice.clone()
    };
    lines.extend(wrap(&verdict, inner).into_iter().map(Line::raw));
    lines
}

/// `text` in lines of at most `width` characters, broken between words.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split(' ') {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line += word;
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}
