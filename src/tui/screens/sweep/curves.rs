//! The Sweep screen's curves: each headline figure against the swept field, as many small
//! charts as fit, from the figure the view starts at; the setup's value marked on each.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::{Block, Paragraph, Widget};

use super::{output, unit};
use crate::headline::HEADLINES;
use crate::setup::{Value, field};
use crate::tui::app::App;
use crate::tui::sweeper::{Point, Request};
use crate::tui::theme::Theme;
use crate::tui::widgets::plot::{Plot, Series};

/// The smallest chart worth drawing: a name, a curve and its axis.
const MIN_WIDTH: u16 = 36;
const MIN_HEIGHT: u16 = 8;

pub struct Curves<'a> {
    pub app: &'a App,
    pub theme: &'a Theme,
    pub request: &'a Request,
    pub points: &'a [Option<Point>],
    /// Index into [`HEADLINES`] of the first chart.
    pub first: usize,
}

impl Widget for Curves<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let columns = (area.width / MIN_WIDTH).max(1);
        let rows = (area.height / MIN_HEIGHT).max(1);
        let (width, height) = (area.width / columns, area.height / rows);
        let key = self.request.keys[0];
        let now = field(key).map(|f| f.value(&self.app.setup));
        let marks = match now {
            Some(Value::Real(v)) => vec![(v, "now".to_string())],
            _ => Vec::new(),
        };
        let cells = (0..rows).flat_map(|r| (0..columns).map(move |c| (r, c)));
        for (k, (r, c)) in cells.enumerate() {
            if k >= HEADLINES.len() {
                break;
            }
            let h = &HEADLINES[(self.first + k) % HEADLINES.len()];
            let Some(i) = self.request.outputs.iter().position(|p| *p == h.path) else {
                continue;
            };
            let curve: Vec<(f64, f64)> = self
                .request
                .points
                .iter()
                .zip(self.points)
                .filter_map(|(at, point)| Some((at[0], output(point, i)?)))
                .collect();
            let title = match unit(h) {
                "" => h.name.to_string(),
                u => format!("{} ({u})", h.name),
            };
            let cell = Rect {
                x: area.x + c * width,
                y: area.y + r * height,
                width,
                height,
            };
            if curve.is_empty() {
                let why = if self.points.iter().any(Option::is_none) {
                    "solving…"
                } else {
                    "no number at any point"
                };
                Paragraph::new(why)
                    .style(self.theme.dim())
                    .block(
                        Block::bordered()
                            .border_set(self.theme.border())
                            .title(format!(" {title} ")),
                    )
                    .render(cell, buf);
                continue;
            }
            Plot {
                title,
                x_label: key,
                series: vec![Series {
                    name: "",
                    points: &curve,
                    style: self.theme.series(0),
                    glyph: '*',
                }],
                marks: marks.clone(),
                band: Vec::new(),
                theme: self.theme,
            }
            .render(cell, buf);
        }
    }
}
