//! The Limits screen's tables: the skidpad and the car's roll figures, and the limits at each
//! speed, from the `limits_skidpad`, `limits_car` and `limits_speed` tables.

use ratatui::layout::Rect;
use ratatui::text::Line;

use super::{DIGITS, reader, shown};
use crate::car::Limits;
use crate::car::keys as k;
use crate::compare::NONE;
use crate::table::{Cell, KEY, VALUE};
use crate::tui::app::App;
use crate::tui::theme::Theme;
use crate::tui::widgets::against::{Digits, in_few_letters, table_delta, table_delta_along};
use crate::tui::widgets::text::fit;

/// The skidpad's figures differ in the fourth figure between setups worth comparing.
const SKIDPAD_DIGITS: usize = 4;

/// A line of a label and right-aligned values.
fn line(
    label: &str,
    values: &[String],
    label_width: usize,
    value_width: usize,
    theme: &Theme,
) -> String {
    let mut text = format!(
        "{:<label_width$}",
        fit(label, label_width.saturating_sub(1), theme.ellipsis())
    );
    for v in values {
        let v = fit(v, value_width.saturating_sub(1), theme.ellipsis());
        text += &format!("{v:>value_width$}");
    }
    text
}

/// The skidpad's laps (left, right and their mean, the FS time) and the car's roll stiffness,
/// its front share and the lateral load transfer per g of each axle. With a baseline, the
/// mean's difference from the baseline's takes the place of the right lap (the mirror image
/// of the left).
pub(super) fn skidpad_and_car(
    app: &App,
    limits: &Limits,
    width: u16,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let inner = width.saturating_sub(2) as usize;
    let value = 8;
    let label = inner.saturating_sub(3 * value);
    let skidpad = reader(limits, k::SKIDPAD_TABLE);
    let against = app.baseline().is_some();
    let shown_laps: &[&str] = if against {
        &[k::LEFT, k::MEAN]
    } else {
        &[k::LEFT, k::RIGHT, k::MEAN]
    };
    let laps: Vec<&Vec<Cell>> = shown_laps
        .iter()
        .filter_map(|lap| skidpad.find(&[(k::LAP, lap)]))
        .collect();
    let mut heads: Vec<String> = shown_laps.iter().map(|l| (*l).to_string()).collect();
    if against {
        heads.push("Δ mean".into());
    }
    let radius = laps.first().map_or_else(
        || format!("{} m", limits.skidpad_radius_m),
        |row| {
            format!(
                "{} m",
                shown(&skidpad.cell(row, k::RADIUS_M), SKIDPAD_DIGITS)
            )
        },
    );
    let mut lines = vec![Line::styled(
        line(&format!("R {radius}"), &heads, label, value, theme),
        theme.section(),
    )];
    match &limits.skidpad {
        Err(why) => lines.push(Line::styled(format!("n/a ({why})"), theme.error())),
        Ok(_) => {
            for (name, key) in [
                ("lap s", k::TIME_S),
                ("speed m/s", k::SPEED_MPS),
                ("a_y g", k::LATERAL_G),
            ] {
                let mut values: Vec<String> = laps
                    .iter()
                    .map(|row| shown(&skidpad.cell(row, key), SKIDPAD_DIGITS))
                    .collect();
                if against {
                    let mean = skidpad.table.zip(laps.last());
                    values.push(mean.map_or_else(
                        || NONE.into(),
                        |(table, row)| {
                            table_delta(
                                app,
                                table,
                                row,
                                (&[k::LAP], key),
                                Digits::Significant(SKIDPAD_DIGITS),
                            )
                            .unwrap_or_default()
                        },
                    ));
                }
                lines.push(Line::raw(line(name, &values, label, value, theme)));
            }
            // Left and right are mirror images: one limiter, said once.
            let by = laps.last().map_or_else(String::new, |row| {
                shown(&skidpad.cell(row, k::LIMITED_BY), 0)
            });
            lines.push(Line::raw(line(
                "limited by",
                &[by],
                inner.saturating_sub(12),
                12,
                theme,
            )));
        }
    }
    let car = reader(limits, k::CAR_TABLE);
    let pair = |front: &str, rear: &str| -> Vec<String> {
        [front, rear]
            .iter()
            .map(|key| {
                car.find(&[(KEY, key)])
                    .map_or_else(String::new, |row| shown(&car.cell(row, VALUE), DIGITS))
            })
            .collect()
    };
    let car_label = inner.saturating_sub(2 * value);
    lines.push(Line::styled(
        line(
            "the car",
            &["front".into(), "rear".into()],
            car_label,
            value,
            theme,
        ),
        theme.section(),
    ));
    for (name, front, rear) in [
        (
            "roll stiffness N·m/rad",
            k::FRONT_ROLL_STIFFNESS_NM_PER_RAD,
            k::REAR_ROLL_STIFFNESS_NM_PER_RAD,
        ),
        (
            "load transfer per g, N",
            k::FRONT_LATERAL_TRANSFER_N_PER_G,
            k::REAR_LATERAL_TRANSFER_N_PER_G,
        ),
    ] {
        lines.push(Line::raw(line(
            name,
            &pair(front, rear),
            car_label,
            value,
            theme,
        )));
    }
    let share = car
        .find(&[(KEY, k::FRONT_ROLL_STIFFNESS_SHARE)])
        .map_or_else(String::new, |row| shown(&car.cell(row, VALUE), DIGITS));
    lines.push(Line::raw(line(
        "front share of roll stiffness",
        &[share],
        inner.saturating_sub(value),
        value,
        theme,
    )));
    lines
}

/// The lateral, driving and braking limits at the speeds around the selected one (marked),
/// each with what limits it: a letter on a narrow panel (the key under the rows), the word on
/// a wide one. With a baseline, each limit has its difference from the baseline's at the same
/// speed beside it (read between the baseline's speeds, which move with its top speed); a
/// narrow panel then makes room by leaving out what limits each.
pub(super) fn at_each_speed(
    app: &App,
    limits: &Limits,
    speed: Option<usize>,
    area: Rect,
    wide: bool,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let rows = reader(limits, k::SPEED_TABLE);
    let all: Vec<&Vec<Cell>> = rows
        .all()
        .iter()
        .filter(|r| rows.number(r, k::SPEED_MPS).is_some())
        .collect();
    let Some(selected) = speed.filter(|i| *i < all.len()) else {
        let why = match &limits.ggv {
            Err(why) => why.clone(),
            Ok(_) => super::NOT_IN_TABLE.to_string(),
        };
        return vec![Line::styled(format!("n/a ({why})"), theme.error())];
    };
    let against = app.baseline().is_some();
    // The width of a limit, with what limits it where it is shown, and of its difference
    // (narrow with a baseline: 39 columns in all).
    let (value, delta) = match (wide, against) {
        (true, false) => (17, 0),
        (false, false) => (10, 0),
        (true, true) => (10, 7),
        (false, true) => (5, 6),
    };
    // Narrow with a baseline, what limits each is left out and the speeds and the limits are
    // written to four characters at most (the limits to 0.01 g), so each keeps a space
    // before it.
    let compact = against && !wide;
    let speed_width = if compact { 5 } else { 6 };
    // Narrow with a baseline, the headings are short and the legend says the unit.
    let heads = if compact {
        ["lat", "drv", "brk"]
    } else {
        ["lateral g", "drive g", "brake g"]
    };
    let mut head = format!(" {:>speed_width$}", "v m/s");
    for name in heads {
        head += &format!("{name:>value$}");
        if against {
            head += &format!("{:>delta$}", "Δ");
        }
    }
    let mut lines = vec![Line::styled(head, theme.section())];
    let legend = usize::from(!wide);
    let room = (area.height.saturating_sub(2) as usize)
        .saturating_sub(1 + legend)
        .max(1);
    let first = selected
        .saturating_sub(room / 2)
        .min(all.len().saturating_sub(room));
    for (k, row) in all.iter().enumerate().skip(first).take(room) {
        let limit = |key: &str, by: &str| {
            let by = match rows.cell(row, by) {
                Cell::Text(_) if compact => String::new(),
                Cell::Text(t) if wide && !against => format!(" {t}"),
                Cell::Text(t) => format!(" {}", t.chars().next().unwrap_or(' ')),
                _ => String::new(),
            };
            let v = match rows.cell(row, key) {
                Cell::Number(g) if compact => format!("{g:.2}"),
                Cell::Number(g) => Cell::Number(g).display(DIGITS),
                _ => "n/a".into(),
            };
            let mut text = format!(
                "{:>value$}",
                fit(&format!("{v}{by}"), value - 1, theme.ellipsis())
            );
            if against {
                // Compact, to 0.01 g as the limits are.
                let digits = if compact {
                    Digits::Decimals(2)
                } else {
                    Digits::Significant(DIGITS)
                };
                let d = rows
                    .table
                    .and_then(|t| table_delta_along(app, t, row, (&[], k::SPEED_MPS, key), digits))
                    .unwrap_or_default();
                let d = if compact { in_few_letters(d) } else { d };
                text += &format!("{:>delta$}", fit(&d, delta - 1, theme.ellipsis()));
            }
            text
        };
        let mark = match (k == selected, theme.ascii) {
            (false, _) => " ",
            (true, false) => "▸",
            (true, true) => ">",
        };
        let text = format!(
            "{mark}{:>speed_width$}{}{}{}",
            shown(&rows.cell(row, k::SPEED_MPS), DIGITS),
            limit(k::LATERAL_MAX_G, k::LATERAL_LIMITED_BY),
            limit(k::DRIVE_MAX_G, k::DRIVE_LIMITED_BY),
            limit(k::BRAKE_MAX_G, k::BRAKE_LIMITED_BY),
        );
        lines.push(if k == selected {
            Line::styled(text, theme.title())
        } else {
            Line::raw(text)
        });
    }
    if !wide {
        let legend = if compact {
            "g; Δ: the baseline's at the same speed"
        } else {
            "f front, r rear, p powertrain"
        };
        lines.push(Line::styled(legend.to_string(), theme.dim()));
    }
    lines
}
