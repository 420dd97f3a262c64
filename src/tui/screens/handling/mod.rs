//! The Handling screen (portfolio §3): the setup's balance in a header line, a compact editor,
//! one chart (`c`: step steer, steady-state yaw-rate gain against speed, trim on the tyre
//! curves) beside one table (`d`: derivatives, stability and step steer, tangent speed, the
//! roll-stiffness study), all for the setup's car, the neutral car and the opposite car at the
//! selected analysis speed (`v`).
//! Everything shown is read from the results; the numbers in the tables are the handling
//! tables' own cells, with their reasons when missing.

mod screen;

pub use screen::HandlingScreen;
use screen::{AGAINST, EDITOR};

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

mod charts;
mod roll;
mod tables;

use crate::handling::Handling;
use crate::handling::stability::Stability;
use crate::handling::tables::{NOT_FINITE, NOT_OVERSTEER, NOT_UNDERSTEER};
use crate::solve::Part;
use crate::table::Cell;
use crate::tui::app::App;
use crate::tui::theme::Theme;
use crate::tui::widgets::editor::{analysis_layout, message, unsolved};
use crate::tui::widgets::text::{fit, join_to_fit};
use charts::{gain_chart, step_chart, trim_chart};
use tables::{Columns, derivatives_table, stability_table, tangent_table};

/// Significant figures on the screen.
const DIGITS: usize = 3;
/// Why a chart at the selected speed is empty when the setup has no analysis speed.
const NO_SPEED: &str = "no analysis speed";

/// The Handling screen drawn for one frame: the app's setup and results, shown as its view
/// says.
struct Page<'a> {
    app: &'a App,
    theme: &'a Theme,
    view: &'a HandlingScreen,
}

/// Wide enough for long row labels and the tables' notes.
fn is_wide(area: Rect) -> bool {
    area.width >= 110 && area.height >= 34
}

impl Widget for Page<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let (app, theme) = (self.app, self.theme);
        let [header, rest] = analysis_layout(app, theme, (EDITOR, AGAINST), area, buf);
        let Some(results) = &app.results else {
            message(self.theme, unsolved(app, "handling analysis")).render(rest, buf);
            return;
        };
        let h = &*results.handling;
        let v = selected_speed(h, self.view.speed);
        self.header(h, v, header.width).render(header, buf);
        if h.trio.is_empty() {
            let why = h.unavailable.as_deref().unwrap_or(NOT_FINITE);
            message(self.theme, format!("No handling analysis: {why}.")).render(rest, buf);
            return;
        }
        let wide = is_wide(area);
        let [chart, table] = Layout::horizontal([
            Constraint::Fill(1),
            Constraint::Length(if wide { 64 } else { 44 }),
        ])
        .areas(rest);
        match self.view.chart % HandlingScreen::CHARTS.len() {
            // A wide terminal has room for the step steer at every analysis speed (up to 3).
            0 if wide && h.speeds_mps.len() > 1 => {
                let speeds = &h.speeds_mps[..h.speeds_mps.len().min(3)];
                let places = Layout::vertical(vec![Constraint::Fill(1); speeds.len()]).split(chart);
                for (place, &speed) in places.iter().zip(speeds) {
                    step_chart(h, Some(speed)).render(theme, *place, buf);
                }
            }
            0 => step_chart(h, v).render(theme, chart, buf),
            1 => gain_chart(h).render(theme, chart, buf),
            _ => trim_chart(h, v).render(theme, chart, buf),
        }
        let which = self.view.table % HandlingScreen::TABLES.len();
        let layout = Columns::new(table.width, wide, which);
        let lines = match which {
            0 => derivatives_table(app, h, v, layout, theme),
            1 => stability_table(app, h, v, layout, theme),
            2 if results.is_solving(Part::TangentSpeeds) => vec![Line::styled(
                format!("{}: solving…", Part::TangentSpeeds.name()),
                theme.dim(),
            )],
            2 => tangent_table(app, h, layout, theme),
            _ => roll::roll_table(&results.handling_roll, v, table.width, wide, theme),
        };
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .block(self.block(which))
            .render(table, buf);
    }
}

impl Page<'_> {
    /// Balance, K, V_char or V_crit, the axle stiffnesses and the selected speed; the less
    /// important parts are left out when the line is too long.
    fn header(&self, h: &Handling, speed: Option<f64>, width: u16) -> Line<'static> {
        let mut parts = match h.setup_case() {
            Some(case) => stability_parts(&case.stability),
            None => vec![(
                0,
                format!(
                    "balance n/a ({})",
                    h.unavailable.as_deref().unwrap_or(NOT_FINITE)
                ),
            )],
        };
        parts.push((2, stiffness_text(h)));
        parts.push((1, speed_text(h, speed)));
        Line::styled(
            fit(
                &join_to_fit(parts, width as usize),
                width as usize,
                self.theme.ellipsis(),
            ),
            self.theme.title(),
        )
    }

    fn block(&self, which: usize) -> Block<'static> {
        let tables = HandlingScreen::TABLES;
        Block::bordered()
            .border_set(self.theme.border())
            .title(format!(
                " {} (d: {}) ",
                tables[which],
                tables[(which + 1) % tables.len()]
            ))
    }
}

/// The analysis speed `v` has selected, m/s, the index kept in range.
fn selected_speed(h: &Handling, index: usize) -> Option<f64> {
    let n = h.speeds_mps.len();
    (n > 0).then(|| h.speeds_mps[index % n])
}

/// A number as the screen shows it: `DIGITS` significant figures, or why it is missing.
fn number(v: f64) -> String {
    Cell::number(v, NOT_FINITE).display(DIGITS)
}

/// A number and its unit, or why the number is missing.
fn quantity(v: f64, unit: &str) -> String {
    match Cell::number(v, NOT_FINITE) {
        Cell::Number(v) => format!("{} {unit}", number(v)),
        missing => missing.display(DIGITS),
    }
}

/// The header's parts from the setup car's stability, each with its priority (0 always shown).
fn stability_parts(s: &Stability) -> Vec<(u8, String)> {
    let speed = match (s.v_char_mps, s.v_crit_mps) {
        (Some(v), _) => format!("V_char {}", quantity(v, "m/s")),
        (_, Some(v)) => format!("V_crit {}", quantity(v, "m/s")),
        _ => format!("V_char, V_crit n/a ({NOT_UNDERSTEER}, {NOT_OVERSTEER})"),
    };
    vec![
        (0, s.balance.name().to_string()),
        (0, format!("K {}", quantity(s.k_s2_per_m2, "s²/m²"))),
        (3, quantity(s.understeer_gradient_deg_per_g, "deg/g")),
        (0, speed),
    ]
}

/// The axle cornering stiffnesses and where they come from.
fn stiffness_text(h: &Handling) -> String {
    match h.cornering_stiffness_n_per_rad {
        Some([f, r]) => format!(
            "C_f/C_r {}/{} N/rad ({})",
            number(f),
            number(r),
            if h.stiffness_given { "given" } else { "tyres" }
        ),
        None => format!("C_f/C_r n/a ({NOT_FINITE})"),
    }
}

/// The selected speed, and the key to the next one when there is one.
fn speed_text(h: &Handling, speed: Option<f64>) -> String {
    match speed {
        None => NO_SPEED.into(),
        Some(v) if h.speeds_mps.len() < 2 => format!("{} m/s", number(v)),
        Some(v) => format!("{} m/s (v: next)", number(v)),
    }
}
