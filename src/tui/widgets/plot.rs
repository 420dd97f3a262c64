//! A small line chart: Braille dots (2 × 4 a cell) in colour or, with `--ascii` or `NO_COLOR`,
//! one character a cell, each series with its own glyph so curves stay apart without colour.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Widget};

use crate::table::format_significant;
use crate::tui::theme::Theme;
use crate::tui::widgets::text::fit;

/// One curve.
pub struct Series<'a> {
    pub name: &'a str,
    pub points: &'a [(f64, f64)],
    pub style: Style,
    /// The character drawn for this series in ASCII mode and in its legend.
    pub glyph: char,
}

pub struct Plot<'a> {
    pub title: String,
    pub x_label: &'a str,
    pub series: Vec<Series<'a>>,
    /// Vertical marks at x, labelled at the top, drawn behind the curves.
    pub marks: Vec<(f64, String)>,
    /// One character a column under the curves: each entry holds from its x on (sorted by x).
    pub band: Vec<(f64, char, Style)>,
    pub theme: &'a Theme,
}

/// Width of the y tick labels.
pub const Y_LABELS: u16 = 7;

/// A y tick label in the room beside the chart (a space before the curves): three
/// significant figures, fewer where they would not fit (`-0.0157` as `-0.016`, `-7.14e-5` as
/// `-7e-5`).
fn y_label(value: f64) -> String {
    let room = usize::from(Y_LABELS) - 1;
    (1..=3)
        .rev()
        .map(|digits| format_significant(value, digits))
        .find(|text| text.chars().count() <= room)
        .unwrap_or_else(|| format_significant(value, 1))
}

impl Plot<'_> {
    fn bounds(&self) -> Option<([f64; 2], [f64; 2])> {
        let points = self
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|(x, y)| x.is_finite() && y.is_finite());
        let (mut x, mut y) = (
            [f64::INFINITY, f64::NEG_INFINITY],
            [f64::INFINITY, f64::NEG_INFINITY],
        );
        for &(px, py) in points {
            x = [x[0].min(px), x[1].max(px)];
            y = [y[0].min(py), y[1].max(py)];
        }
        if x[0] >= x[1] {
            return None;
        }
        if y[0] >= y[1] {
            y = [y[0] - 1.0, y[0] + 1.0];
        }
        let pad = 0.05 * (y[1] - y[0]);
        // A curve that starts from zero (a speed, a distance) keeps zero as its floor.
        let floor = if y[0] >= 0.0 {
            (y[0] - pad).max(0.0)
        } else {
            y[0] - pad
        };
        Some((x, [floor, y[1] + pad]))
    }
}

impl Widget for Plot<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let block = Block::bordered()
            .border_set(self.theme.border())
            .title(format!(" {} ", self.title));
        let inner = block.inner(area);
        block.render(area, buf);
        if inner.width <= Y_LABELS + 4 || inner.height < 4 {
            return;
        }
        let legend: Vec<Span> = self
            .series
            .iter()
            .filter(|s| !s.name.is_empty())
            .map(|s| Span::styled(format!("{} {}  ", s.glyph, s.name), s.style))
            .collect();
        Line::from(legend).render(Rect { height: 1, ..inner }, buf);
        let Some((xb, yb)) = self.bounds() else {
            Line::from("no finite points to draw").render(
                Rect {
                    y: inner.y + 1,
                    height: 1,
                    ..inner
                },
                buf,
            );
            return;
        };
        let band_rows = u16::from(!self.band.is_empty() && inner.height > 6);
        let plot = Rect {
            x: inner.x + Y_LABELS,
            y: inner.y + 1,
            width: inner.width - Y_LABELS,
            height: inner.height - 2 - band_rows,
        };
        let dim = self.theme.dim();
        for (row, value) in [(plot.y, yb[1]), (plot.y + plot.height - 1, yb[0])] {
            let text = format!("{:>6} ", y_label(value));
            buf.set_stringn(inner.x, row, text, Y_LABELS as usize, dim);
        }
        // The ends' values at the ends, the axis label between them with a space either side
        // (cut with an ellipsis before it ever touches a value).
        let (low, high) = (format_significant(xb[0], 3), format_significant(xb[1], 3));
        let room =
            (plot.width as usize).saturating_sub(low.chars().count() + high.chars().count() + 2);
        let label = fit(self.x_label, room, self.theme.ellipsis());
        let x_axis = format!("{low} {label:^room$} {high}");
        buf.set_stringn(
            plot.x,
            plot.y + plot.height + band_rows,
            x_axis,
            plot.width as usize,
            dim,
        );
        if band_rows > 0 {
            self.draw_band(buf, plot, xb);
        }
        self.draw_marks(buf, plot, xb, false);
        // Without colour, Braille dots of overlaid curves cannot be told apart: each series
        // then draws its own glyph, one a cell.
        let glyphs = self.theme.ascii || !self.theme.color;
        let canvas = Canvas::new(plot, xb, yb, glyphs);
        canvas.draw(buf, &self.series, dim);
        // Labels go over the curves, so they stay readable.
        self.draw_marks(buf, plot, xb, true);
    }
}

impl Plot<'_> {
    /// The column of `x` in `plot`, if inside it.
    fn column(plot: Rect, xb: [f64; 2], x: f64) -> Option<u16> {
        let c = ((x - xb[0]) / (xb[1] - xb[0]) * f64::from(plot.width - 1)).round();
        (c >= 0.0 && c < f64::from(plot.width)).then_some(c as u16)
    }

    fn draw_band(&self, buf: &mut Buffer, plot: Rect, xb: [f64; 2]) {
        let row = plot.y + plot.height;
        for c in 0..plot.width {
            let x = xb[0] + (f64::from(c) + 0.5) / f64::from(plot.width) * (xb[1] - xb[0]);
            if let Some((_, glyph, style)) = self.band.iter().rev().find(|(from, ..)| *from <= x) {
                buf[(plot.x + c, row)].set_char(*glyph).set_style(*style);
            }
        }
    }

    /// The marks' lines (behind the curves), or their labels (over them) on the row above the
    /// curves (the legend row, or the top row of the curves when there is a legend), each label
    /// left out where it would run into the previous one.
    fn draw_marks(&self, buf: &mut Buffer, plot: Rect, xb: [f64; 2], labels: bool) {
        let dim = self.theme.dim();
        let has_legend = self.series.iter().any(|s| !s.name.is_empty());
        let label_row = if has_legend { plot.y } else { plot.y - 1 };
        let line = if self.theme.ascii { ':' } else { '┊' };
        let mut free_from = 0;
        for (x, label) in &self.marks {
            let Some(c) = Self::column(plot, xb, *x) else {
                continue;
            };
            if !labels {
                for r in 0..plot.height {
                    buf[(plot.x + c, plot.y + r)].set_char(line).set_style(dim);
                }
                continue;
            }
            let width = label.chars().count() as u16;
            if c >= free_from && c + width <= plot.width {
                buf.set_stringn(plot.x + c, label_row, label, width as usize, dim);
                free_from = c + width + 1;
            }
        }
    }
}

/// Maps data to dots and writes them into cells.
struct Canvas {
    area: Rect,
    x: [f64; 2],
    y: [f64; 2],
    glyphs: bool,
    /// Dots a cell: (2, 4) for Braille, (1, 1) for ASCII.
    dots: (u16, u16),
}

impl Canvas {
    fn new(area: Rect, x: [f64; 2], y: [f64; 2], glyphs: bool) -> Canvas {
        Canvas {
            area,
            x,
            y,
            glyphs,
            dots: if glyphs { (1, 1) } else { (2, 4) },
        }
    }

    fn dot(&self, (px, py): (f64, f64)) -> (f64, f64) {
        let w = (self.area.width * self.dots.0) as f64 - 1.0;
        let h = (self.area.height * self.dots.1) as f64 - 1.0;
        (
            (px - self.x[0]) / (self.x[1] - self.x[0]) * w,
            (self.y[1] - py) / (self.y[1] - self.y[0]) * h,
        )
    }

    fn draw(&self, buf: &mut Buffer, series: &[Series], axis_style: Style) {
        let (w, h) = (self.area.width as usize, self.area.height as usize);
        // Braille bit masks (or the ASCII glyph) and the series that drew last, per cell.
        let mut cells: Vec<(u8, Option<usize>)> = vec![(0, None); w * h];
        let zero = self.dot((0.0, 0.0));
        let mut axes = Vec::new();
        if (self.y[0]..=self.y[1]).contains(&0.0) {
            axes.extend((0..w).map(|c| (c, (zero.1 as usize) / self.dots.1 as usize, '-')));
        }
        if (self.x[0]..=self.x[1]).contains(&0.0) {
            axes.extend((0..h).map(|r| ((zero.0 as usize) / self.dots.0 as usize, r, '|')));
        }
        for (c, r, glyph) in axes {
            if c < w && r < h {
                buf[(self.area.x + c as u16, self.area.y + r as u16)]
                    .set_char(if self.glyphs { glyph } else { '·' })
                    .set_style(axis_style);
            }
        }
        // The first series is drawn last, so it stays on top where curves overlap.
        for (index, s) in series.iter().enumerate().rev() {
            let finite: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .collect();
            for pair in finite.windows(2) {
                let (a, b) = (self.dot(pair[0]), self.dot(pair[1]));
                let steps = (b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil().max(1.0) as usize;
                for i in 0..=steps {
                    let t = i as f64 / steps as f64;
                    let (dx, dy) = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
                    let (dx, dy) = (dx.round() as usize, dy.round() as usize);
                    let (c, r) = (dx / self.dots.0 as usize, dy / self.dots.1 as usize);
                    if c < w && r < h {
                        let cell = &mut cells[r * w + c];
                        cell.0 |= braille_bit(dx % 2, dy % 4);
                        cell.1 = Some(index);
                    }
                }
            }
        }
        for (i, (bits, owner)) in cells.iter().enumerate() {
            let Some(owner) = owner else { continue };
            let glyph = if self.glyphs {
                series[*owner].glyph
            } else {
                char::from_u32(0x2800 + *bits as u32).unwrap_or('*')
            };
            let (c, r) = ((i % w) as u16, (i / w) as u16);
            buf[(self.area.x + c, self.area.y + r)]
                .set_char(glyph)
                .set_style(series[*owner].style);
        }
    }
}

/// The Braille dot at column `x` (0-1) and row `y` (0-3) of a cell.
fn braille_bit(x: usize, y: usize) -> u8 {
    const BITS: [[u8; 2]; 4] = [[0x01, 0x08], [0x02, 0x10], [0x04, 0x20], [0x40, 0x80]];
    BITS[y][x]
}

#[cfg(test)]
mod tests {
    use super::y_label;

    #[test]
    fn y_labels_keep_a_space_before_the_curves() {
        assert_eq!(y_label(3.65), "3.65");
        assert_eq!(y_label(43060.0), "43060");
        assert_eq!(y_label(-0.0157), "-0.016");
        assert_eq!(y_label(-7.14e-5), "-7e-5");
        assert_eq!(y_label(0.824), "0.824");
    }
}
