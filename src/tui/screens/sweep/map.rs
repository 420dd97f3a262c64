//! The Sweep screen's map: one headline figure over two fields, the pinned one down the rows
//! and the selected one across, each cell shaded from the figure's lowest to its highest
//! (five levels: a ramp of colours, and shade characters that read without colour), the best
//! cell marked `*` where better has a meaning and the setup's own cell `o`. A cell that breaks
//! a rule is an `x`; one still to come stays blank.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use super::{output, unit};
use crate::headline::{Better, Headline};
use crate::setup::{Setup, Value, field};
use crate::table::format_significant;
use crate::tui::sweeper::{Point, Request};
use crate::tui::theme::Theme;

/// The row labels' width: a value of 4 significant figures and a space.
const LABEL: u16 = 9;

pub struct Map<'a> {
    pub setup: &'a Setup,
    pub theme: &'a Theme,
    pub request: &'a Request,
    pub points: &'a [Option<Point>],
    pub figure: &'a Headline,
}

impl Map<'_> {
    /// The distinct values of key `i` in the points' order.
    fn axis(&self, i: usize) -> Vec<f64> {
        let mut values: Vec<f64> = Vec::new();
        for p in &self.request.points {
            if !values.contains(&p[i]) {
                values.push(p[i]);
            }
        }
        values
    }

    /// The shade characters, lowest to highest.
    fn shades(&self) -> [char; 5] {
        if self.theme.ascii {
            ['.', ':', '+', '#', '@']
        } else {
            ['·', '░', '▒', '▓', '█']
        }
    }
}

/// The index of the best of `values` (lowest or highest), `None` where better has no
/// meaning or there is no value.
pub fn best(values: &[Option<f64>], better: Better) -> Option<usize> {
    let candidates = values
        .iter()
        .enumerate()
        .filter_map(|(k, v)| Some((k, (*v)?)));
    match better {
        Better::Lower => candidates
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(k, _)| k),
        Better::Higher => candidates
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(k, _)| k),
        Better::Neither => None,
    }
}

impl Widget for Map<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let (ys, xs) = (self.axis(0), self.axis(1));
        // The setup's own point: its values of the two keys.
        let now: Vec<f64> = self
            .request
            .keys
            .iter()
            .filter_map(|k| match field(k)?.value(self.setup) {
                Value::Real(v) => Some(v),
                _ => None,
            })
            .collect();
        let values: Vec<Option<f64>> = self.points.iter().map(|p| output(p, 0)).collect();
        let finite = values.iter().flatten();
        let low = finite.clone().copied().fold(f64::INFINITY, f64::min);
        let high = finite.copied().fold(f64::NEG_INFINITY, f64::max);
        let best = best(&values, self.figure.better);
        let dim = self.theme.dim();
        let u = unit(self.figure);
        // The legend: the figure, its range and the best cell.
        let mut legend = format!(" {}", self.figure.name);
        if low.is_finite() {
            legend += &format!(
                ": {}-{} {u}",
                format_significant(low, 4),
                format_significant(high, 4)
            );
        }
        match (best, self.figure.better) {
            (Some(k), _) => {
                let at = &self.request.points[k];
                legend += &format!(
                    "; best {} {u} at {} {}, {} {} (marked *)",
                    values[k].map_or("-".into(), |v| format_significant(v, 4)),
                    self.request.keys[0],
                    format_significant(at[0], 4),
                    self.request.keys[1],
                    format_significant(at[1], 4)
                );
            }
            (None, Better::Neither) => legend += "; neither higher nor lower is better",
            (None, _) => {}
        }
        Line::styled(legend, self.theme.section()).render(Rect { height: 1, ..area }, buf);
        let shades = self.shades();
        Line::from(vec![
            Span::styled(" low ", dim),
            Span::raw(shades.iter().collect::<String>()),
            // Semicolons: `--ascii` spells a middle dot as `*`, the best cell's mark.
            Span::styled(" high; * best; o the setup; x breaks a rule", dim),
        ])
        .render(
            Rect {
                y: area.y + 1,
                height: 1,
                ..area
            },
            buf,
        );
        // Cells: as wide as there is room for, at least 1 and at most 6 characters.
        let grid_top = area.y + 3;
        let room = area.width.saturating_sub(LABEL + 1);
        let cell_width = (room / xs.len().max(1) as u16).clamp(1, 6);
        let rows_room = area.height.saturating_sub(5);
        let cell_height = (rows_room / ys.len().max(1) as u16).clamp(1, 2);
        let top_label = format!("{} ↓ / {} →", self.request.keys[0], self.request.keys[1]);
        buf.set_stringn(
            area.x + 1,
            area.y + 2,
            top_label,
            area.width as usize - 1,
            dim,
        );
        for (iy, y) in ys.iter().enumerate() {
            let row_y = grid_top + iy as u16 * cell_height;
            if row_y + cell_height > area.y + area.height - 1 {
                break;
            }
            let label = format!("{:>8} ", format_significant(*y, 4));
            buf.set_stringn(area.x, row_y, label, LABEL as usize, dim);
            for ix in 0..xs.len() {
                let k = iy * xs.len() + ix;
                let x0 = area.x + LABEL + ix as u16 * cell_width;
                let (glyph, style) = match (self.points.get(k), values.get(k).copied().flatten()) {
                    (Some(None) | None, _) => (' ', dim),
                    (Some(Some(_)), Some(v)) => {
                        let t = if high > low {
                            (v - low) / (high - low)
                        } else {
                            0.5
                        };
                        let level = ((t * 5.0).floor() as usize).min(4);
                        (shades[level], self.theme.ramp(level))
                    }
                    (Some(Some(_)), None) => ('x', dim),
                };
                let mark = if best == Some(k) {
                    Some('*')
                } else if self.request.points[k] == now {
                    Some('o')
                } else {
                    None
                };
                for dy in 0..cell_height {
                    for dx in 0..cell_width {
                        let c = match mark {
                            Some(m) if dx == cell_width / 2 && dy == 0 => m,
                            _ => glyph,
                        };
                        let cell_style = if best == Some(k) {
                            self.theme.selected()
                        } else {
                            style
                        };
                        buf[(x0 + dx, row_y + dy)].set_char(c).set_style(cell_style);
                    }
                }
            }
        }
        // The columns' values under the grid: the first, the middle and the last.
        let under = grid_top + ys.len() as u16 * cell_height;
        if under < area.y + area.height {
            // Each where its column starts, left out where it would run into the one before.
            let mut free_from = 0;
            for ix in [0, xs.len() / 2, xs.len() - 1] {
                let text = format_significant(xs[ix], 4);
                let x0 = area.x + LABEL + ix as u16 * cell_width;
                let end = x0 + text.chars().count() as u16;
                if x0 >= free_from && end <= area.x + area.width {
                    buf.set_stringn(x0, under, text, 8, dim);
                    free_from = end + 1;
                }
            }
        }
    }
}
