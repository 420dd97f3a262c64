//! The Limits screen's charts: the g-g diagram at the selected speed and the limits against
//! speed, from the `limits_ggv` and `limits_speed` tables.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::widgets::Widget;

use super::{DIGITS, reader, speeds};
use crate::car::Limits;
use crate::car::keys as k;
use crate::table::Cell;
use crate::tui::theme::Theme;
use crate::tui::widgets::plot::{Plot, Series};

/// What limits a point, as the charts draw it: its glyph and colour index.
fn limiter_glyph(name: &str) -> (char, usize) {
    match name {
        "front" => ('f', 0),
        "rear" => ('r', 1),
        _ => ('p', 2),
    }
}

/// One curve, owned until it is drawn.
struct Curve {
    name: String,
    glyph: char,
    style: Style,
    points: Vec<(f64, f64)>,
}

/// A chart before drawing.
pub(super) struct Chart<'t> {
    title: String,
    /// The title where the long one does not fit.
    short_title: String,
    x_label: &'static str,
    curves: Vec<Curve>,
    marks: Vec<(f64, String)>,
    band: Vec<(f64, char, Style)>,
    theme: &'t Theme,
}

impl Chart<'_> {
    pub(super) fn render(self, area: Rect, buf: &mut Buffer) {
        let series = self
            .curves
            .iter()
            .map(|c| Series {
                name: &c.name,
                points: &c.points,
                style: c.style,
                glyph: c.glyph,
            })
            .collect();
        let title = if self.title.chars().count() + 4 <= area.width as usize {
            self.title
        } else {
            self.short_title
        };
        Plot {
            title,
            x_label: self.x_label,
            series,
            marks: self.marks,
            band: self.band,
            theme: self.theme,
        }
        .render(area, buf);
    }
}

/// The speed the view selects, m/s.
fn speed_of(limits: &Limits, speed: Option<usize>) -> Option<f64> {
    speed.and_then(|i| speeds(limits).get(i).copied())
}

/// The envelope at the selected speed: aₓ up, a_y across, in g, its outline split where what
/// limits it changes (front, rear, powertrain), each part in that limiter's glyph and colour.
pub(super) fn gg<'t>(limits: &Limits, speed: Option<usize>, theme: &'t Theme) -> Chart<'t> {
    let v = speed_of(limits, speed);
    let rows = reader(limits, k::GGV_TABLE);
    let points: Vec<(f64, f64, String)> = rows
        .all()
        .iter()
        .filter(|row| v.is_some() && rows.number(row, k::SPEED_MPS) == v)
        .filter_map(|row| {
            let ax = rows.number(row, k::AX_G)?;
            let ay = rows.number(row, k::AY_G)?;
            let by = match rows.cell(row, k::LIMITED_BY) {
                Cell::Text(t) => t,
                _ => return None,
            };
            Some((ay, ax, by))
        })
        .collect();
    let mut curves: Vec<Curve> = Vec::new();
    let mut named: Vec<String> = Vec::new();
    // Each point's limiter holds from it to the next point, round the closed outline.
    for (k, (ay, ax, by)) in points.iter().enumerate() {
        let next = &points[(k + 1) % points.len()];
        let continues = curves
            .last()
            .is_some_and(|c| c.glyph == limiter_glyph(by).0);
        if continues {
            if let Some(c) = curves.last_mut() {
                c.points.push((next.0, next.1));
            }
            continue;
        }
        let (glyph, colour) = limiter_glyph(by);
        let name = if named.contains(by) {
            String::new()
        } else {
            named.push(by.clone());
            by.clone()
        };
        curves.push(Curve {
            name,
            glyph,
            style: theme.series(colour),
            points: vec![(*ay, *ax), (next.0, next.1)],
        });
    }
    let at = v.map_or_else(
        || "no speed".to_string(),
        |v| format!("{} m/s", Cell::Number(v).display(DIGITS)),
    );
    Chart {
        title: format!("g-g at {at}: aₓ, g, against a_y"),
        short_title: format!("g-g at {at}: aₓ, g"),
        x_label: "a_y, g",
        curves,
        marks: Vec::new(),
        band: Vec::new(),
        theme,
    }
}

/// The lateral limit (L), the driving limit (D) and the braking limit (B) against speed, in g,
/// the selected speed and the skidpad's marked, and under the curves the axle that limits the
/// lateral acceleration.
pub(super) fn against_speed<'t>(
    limits: &Limits,
    speed: Option<usize>,
    theme: &'t Theme,
) -> Chart<'t> {
    let rows = reader(limits, k::SPEED_TABLE);
    let series = |key: &str| -> Vec<(f64, f64)> {
        rows.all()
            .iter()
            .filter_map(|row| Some((rows.number(row, k::SPEED_MPS)?, rows.number(row, key)?)))
            .collect()
    };
    let curves = [
        ("lateral", 'L', k::LATERAL_MAX_G),
        ("drive", 'D', k::DRIVE_MAX_G),
        ("brake", 'B', k::BRAKE_MAX_G),
    ]
    .into_iter()
    .enumerate()
    .map(|(i, (name, glyph, key))| Curve {
        name: name.into(),
        glyph,
        style: theme.series(i),
        points: series(key),
    })
    .collect();
    let band = rows
        .all()
        .iter()
        .filter_map(|row| {
            let v = rows.number(row, k::SPEED_MPS)?;
            let Cell::Text(by) = rows.cell(row, k::LATERAL_LIMITED_BY) else {
                return None;
            };
            let (glyph, colour) = limiter_glyph(&by);
            Some((v, glyph, theme.series(colour)))
        })
        .collect();
    let mut marks = Vec::new();
    let skidpad = reader(limits, k::SKIDPAD_TABLE);
    if let Some(v) = skidpad
        .find(&[(k::LAP, k::MEAN)])
        .and_then(|row| skidpad.number(row, k::SPEED_MPS))
    {
        marks.push((v, "skid".to_string()));
    }
    if let Some(v) = speed_of(limits, speed) {
        marks.push((v, "v".to_string()));
    }
    marks.sort_by(|a, b| a.0.total_cmp(&b.0));
    Chart {
        title: "limits, g; under them the lateral limit's axle".into(),
        short_title: "limits, g; band: lateral axle".into(),
        x_label: "v, m/s",
        curves,
        marks,
        band,
        theme,
    }
}
