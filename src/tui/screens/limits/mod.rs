//! The Limits screen: the quasi-steady car at its limit. A header with the selected speed's
//! limits (`v`, `V`), the compact editor, one chart (`c`: the g-g diagram at the selected
//! speed, its outline in the colour and glyph of what limits it; the lateral, driving and
//! braking limits against speed, the lateral limit's axle under it) beside one table (`d`: the
//! skidpad and the car's roll figures; the limits at each speed around the selected one). A
//! wide terminal shows both charts. Every number is a cell of the limits tables
//! (`limits_speed`, `limits_ggv`, `limits_skidpad`, `limits_car`), so it is the number in the
//! CSV.

mod charts;
mod screen;
mod tables;

pub use screen::LimitsScreen;
use screen::{AGAINST, EDITOR};

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget, Wrap};

use crate::car::Limits;
use crate::car::keys as k;
use crate::table::{Cell, KEY, Rows, VALUE};
use crate::tui::app::App;
use crate::tui::theme::Theme;
use crate::tui::widgets::editor::{analysis_layout, message, unsolved};
use crate::tui::widgets::text::{fit, join_to_fit};

/// Significant figures on the screen.
const DIGITS: usize = 3;
/// Why a cell is missing when its table has no such row or column.
const NOT_IN_TABLE: &str = "not in the limits tables";

/// The Limits screen drawn for one frame.
struct Page<'a> {
    app: &'a App,
    theme: &'a Theme,
    view: &'a LimitsScreen,
}

/// Wide enough for both charts beside the table.
fn is_wide(area: Rect) -> bool {
    area.width >= 110 && area.height >= 34
}

/// One of the limits tables, its cells read by column key.
fn reader<'a>(limits: &'a Limits, id: &str) -> Rows<'a> {
    Rows::of(&limits.tables, id, NOT_IN_TABLE)
}

/// The g-g-V's speeds, m/s, from `limits_speed` (none when it has no solution).
fn speeds(limits: &Limits) -> Vec<f64> {
    let rows = reader(limits, k::SPEED_TABLE);
    rows.all()
        .iter()
        .filter_map(|row| rows.number(row, k::SPEED_MPS))
        .collect()
}

/// The selected speed's index into [`speeds`], kept in range.
fn selected(limits: &Limits, index: usize) -> Option<usize> {
    let n = speeds(limits).len();
    (n > 0).then(|| index % n)
}

/// A cell as the screen shows it.
fn shown(cell: &Cell, digits: usize) -> String {
    cell.display(digits)
}

impl Widget for Page<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let (app, theme) = (self.app, self.theme);
        let [header, rest] = analysis_layout(app, theme, (EDITOR, AGAINST), area, buf);
        let Some(results) = &app.results else {
            message(theme, unsolved(app, "limits")).render(rest, buf);
            return;
        };
        let limits = &*results.limits;
        let speed = selected(limits, self.view.speed);
        self.header(limits, speed, header.width).render(header, buf);
        let wide = is_wide(area);
        let [chart, table] = Layout::horizontal([
            Constraint::Fill(1),
            Constraint::Length(if wide { 62 } else { 42 }),
        ])
        .areas(rest);
        if let Err(why) = &limits.ggv {
            message(theme, format!("No g-g-V diagram: {why}.")).render(chart, buf);
        } else if wide {
            let [top, bottom] =
                Layout::vertical([Constraint::Fill(3), Constraint::Fill(2)]).areas(chart);
            charts::gg(limits, speed, theme).render(top, buf);
            charts::against_speed(limits, speed, theme).render(bottom, buf);
        } else {
            match self.view.chart % LimitsScreen::CHARTS.len() {
                0 => charts::gg(limits, speed, theme).render(chart, buf),
                _ => charts::against_speed(limits, speed, theme).render(chart, buf),
            }
        }
        let which = self.view.table % LimitsScreen::TABLES.len();
        let lines = match which {
            0 => tables::skidpad_and_car(app, limits, table.width, theme),
            _ => tables::at_each_speed(app, limits, speed, table, wide, theme),
        };
        let names = LimitsScreen::TABLES;
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .block(
                ratatui::widgets::Block::bordered()
                    .border_set(theme.border())
                    .title(format!(
                        " {} (d: {}) ",
                        names[which],
                        names[(which + 1) % names.len()]
                    )),
            )
            .render(table, buf);
    }
}

impl Page<'_> {
    /// The selected speed and its lateral, driving and braking limits with what limits each,
    /// and the top speed; the less important parts left out when the line is too long.
    fn header(&self, limits: &Limits, speed: Option<usize>, width: u16) -> Line<'static> {
        let rows = reader(limits, k::SPEED_TABLE);
        let row = speed.and_then(|i| {
            rows.all()
                .iter()
                .filter(|r| rows.number(r, k::SPEED_MPS).is_some())
                .nth(i)
        });
        let parts = match row {
            Some(row) => {
                let limit = |name: &str, key: &str, by: &str| {
                    let value = match rows.cell(row, key) {
                        Cell::Number(g) => format!("{} g", Cell::Number(g).display(DIGITS)),
                        missing => shown(&missing, DIGITS),
                    };
                    format!("{name} {value} {}", shown(&rows.cell(row, by), DIGITS))
                };
                let car = reader(limits, k::CAR_TABLE);
                let top = car
                    .find(&[(KEY, k::TOP_SPEED_MPS)])
                    .map(|r| shown(&car.cell(r, VALUE), DIGITS))
                    .unwrap_or_default();
                vec![
                    (
                        0,
                        format!("{} m/s", shown(&rows.cell(row, k::SPEED_MPS), DIGITS)),
                    ),
                    (0, limit("lateral", k::LATERAL_MAX_G, k::LATERAL_LIMITED_BY)),
                    (1, limit("drive", k::DRIVE_MAX_G, k::DRIVE_LIMITED_BY)),
                    (1, limit("brake", k::BRAKE_MAX_G, k::BRAKE_LIMITED_BY)),
                    (2, format!("top speed {top} m/s")),
                    (3, "v/V: speed".to_string()),
                ]
            }
            None => vec![(
                0,
                match &limits.ggv {
                    Err(why) => format!("no g-g-V: {why}"),
                    Ok(_) => format!("no g-g-V: {NOT_IN_TABLE}"),
                },
            )],
        };
        Line::styled(
            fit(
                &join_to_fit(parts, width as usize),
                width as usize,
                self.theme.ellipsis(),
            ),
            self.theme.title(),
        )
    }
}
