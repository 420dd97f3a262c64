//! The Lap screen: the selected track's quasi-steady lap and what it is worth in points. A
//! header with the track, its lap time and the points total; the compact editor; one chart
//! (`c`: the track map coloured by what limits or by speed (`m`); the speed along the lap with
//! what limits it in a band under it) beside one table (`d`: the events and their points, the
//! sensitivity of the times and of the points, the sectors and corners). A wide terminal
//! shows both charts. The lap is read from the lap analysis (`Results::laps`), the numbers of
//! the tables from the `events`, `events_energy`, `events_sensitivity`, `lap_sectors` and
//! `lap_corners` tables, so they are the numbers in the CSV.

mod charts;
mod map;
mod screen;
mod tables;

use screen::{AGAINST, EDITOR};
pub use screen::{LapScreen, MapColouring};

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

use crate::events::EventsSensitivity;
use crate::events::keys as event_key;
use crate::lap::{Lap, LapLimit};
use crate::solve::{Part, Results};
use crate::table::{Cell, KEY, Rows, Table, VALUE};
use crate::tui::app::App;
use crate::tui::theme::Theme;
use crate::tui::widgets::editor::{analysis_layout, message, solving, unsolved};
use crate::tui::widgets::text::{fit, join_to_fit};

/// Why a cell is missing when its table has no such row or column.
const NOT_IN_TABLE: &str = "not in the events or lap tables";

/// The Lap screen drawn for one frame.
struct Page<'a> {
    app: &'a App,
    theme: &'a Theme,
    view: &'a LapScreen,
}

/// Wide enough for both charts beside the table.
fn is_wide(area: Rect) -> bool {
    area.width >= 110 && area.height >= 34
}

/// The letter and the colour index of what limits a lap point, in [`LapLimit::ALL`] order.
fn limit_glyph(limit: LapLimit) -> (char, usize) {
    let i = LapLimit::ALL.iter().position(|l| *l == limit).unwrap_or(0);
    (['L', 'D', 'P', 'T', 'B'][i], i)
}

/// The legend of the limit letters, each item in its colour.
fn limit_legend(theme: &Theme) -> Vec<(String, Style)> {
    LapLimit::ALL
        .iter()
        .map(|l| {
            let (glyph, colour) = limit_glyph(*l);
            (format!("{glyph} {}", l.name()), theme.category(colour))
        })
        .collect()
}

/// Legend items laid out in lines of at most `width` columns, two spaces apart, or one where
/// that takes fewer lines; each item whole (an item wider than a line has a line of its own,
/// cut) and in its own style.
fn legend_lines(items: &[(String, Style)], width: usize, theme: &Theme) -> Vec<Line<'static>> {
    let lay_out = |gap: &'static str| {
        let mut lines: Vec<(usize, Vec<Span<'static>>)> = Vec::new();
        for (item, style) in items {
            let size = item.chars().count();
            match lines.last_mut() {
                Some((used, spans)) if *used + gap.len() + size <= width => {
                    spans.push(Span::raw(gap));
                    spans.push(Span::styled(item.clone(), *style));
                    *used += gap.len() + size;
                }
                _ => lines.push((
                    size.min(width),
                    vec![Span::styled(fit(item, width, theme.ellipsis()), *style)],
                )),
            }
        }
        lines
            .into_iter()
            .map(|(_, spans)| Line::from(spans))
            .collect::<Vec<_>>()
    };
    let (wide, narrow) = (lay_out("  "), lay_out(" "));
    if narrow.len() < wide.len() {
        narrow
    } else {
        wide
    }
}

/// One of the events' or the laps' tables, its cells read by column key.
fn reader<'a>(tables: &'a [Table], id: &str) -> Rows<'a> {
    Rows::of(tables, id, NOT_IN_TABLE)
}

/// The dynamic events' points total, as its table (`events_total`) has it.
fn points_total(results: &Results) -> Cell {
    reader(&results.events.tables, event_key::TOTAL_TABLE)
        .lookup(&[(KEY, event_key::POINTS_TOTAL)], VALUE)
}

impl Widget for Page<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let (app, theme) = (self.app, self.theme);
        let [header, rest] = analysis_layout(app, theme, (EDITOR, AGAINST), area, buf);
        let Some(results) = &app.results else {
            message(theme, unsolved(app, "lap")).render(rest, buf);
            return;
        };
        self.header(results, header.width).render(header, buf);
        if results.is_solving(Part::Laps) {
            solving(theme, Part::Laps).render(rest, buf);
            return;
        }
        let wide = is_wide(area);
        let table_width = if wide { 62 } else { 49 };
        let lap = results.laps.selected.as_deref();
        let colouring = self.view.colouring;
        let table = if wide {
            let [top, bottom] =
                Layout::vertical([Constraint::Fill(3), Constraint::Fill(2)]).areas(rest);
            let [map, table] =
                Layout::horizontal([Constraint::Fill(1), Constraint::Length(table_width)])
                    .areas(top);
            self.chart(lap, 0, colouring, map, buf);
            self.chart(lap, 1, colouring, bottom, buf);
            table
        } else {
            let [chart, table] =
                Layout::horizontal([Constraint::Fill(1), Constraint::Length(table_width)])
                    .areas(rest);
            self.chart(lap, self.view.chart, colouring, chart, buf);
            table
        };
        // The one read of the sensitivity: it is solved after the rest, and until it is the
        // view says so.
        let sensitivity: Option<&EventsSensitivity> = results.events_sensitivity.as_deref();
        let which = self.view.table % LapScreen::TABLES.len();
        let inner = table.width.saturating_sub(2);
        let lines = match which {
            0 => tables::events_and_points(app, results, wide, theme),
            1 => tables::sensitivity_time(sensitivity, inner, theme),
            2 => tables::sensitivity_points(sensitivity, inner, wide, theme),
            _ => tables::sectors_and_corners(app, results, table, theme),
        };
        let names = LapScreen::TABLES;
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .block(Block::bordered().border_set(theme.border()).title(format!(
                " {} (d: {}) ",
                names[which],
                names[(which + 1) % names.len()]
            )))
            .render(table, buf);
    }
}

impl Page<'_> {
    /// Chart `which` of [`LapScreen::CHARTS`], or why the lap has none.
    fn chart(
        &self,
        lap: Result<&Lap, &String>,
        which: usize,
        colouring: MapColouring,
        area: Rect,
        buf: &mut Buffer,
    ) {
        let theme = self.theme;
        match lap {
            Err(why) => message(theme, format!("No lap: {why}.")).render(area, buf),
            Ok(lap) if which.is_multiple_of(LapScreen::CHARTS.len()) => {
                map::TrackMap {
                    lap,
                    colouring,
                    theme,
                }
                .render(area, buf);
            }
            Ok(lap) => charts::speed(lap, theme).render(area, buf),
        }
    }

    /// The track, its lap time, that the car follows the centre line, the points total and
    /// the endurance; the less important parts left out when the line is too long.
    fn header(&self, results: &Results, width: u16) -> Line<'static> {
        let parts = match &results.laps.selected {
            Ok(lap) => {
                let time = if lap.closed { "flying lap" } else { "lap" };
                let mut parts = vec![
                    (
                        0,
                        format!(
                            "{} {time} {} s",
                            lap.track,
                            Cell::Number(lap.time_s).display(4)
                        ),
                    ),
                    (1, "centre line, no racing line".to_string()),
                    (2, format!("{} points", points_total(results).display(4))),
                ];
                let energy = reader(&results.events.tables, event_key::ENERGY_TABLE);
                if let Ok(run) = &results.events.times.endurance {
                    let net = energy.lookup(
                        &[(event_key::PART, event_key::ENDURANCE)],
                        event_key::NET_KWH,
                    );
                    let net = match net {
                        Cell::Number(kwh) => format!(", {} kWh", Cell::Number(kwh).display(3)),
                        _ => String::new(),
                    };
                    parts.push((
                        3,
                        format!("endurance {} s{net}", Cell::Number(run.time_s).display(4)),
                    ));
                }
                parts
            }
            Err(why) => vec![(0, format!("no lap: {why}"))],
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
