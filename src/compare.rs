//! Two setups side by side: the keys that differ, then every headline figure with the base's
//! value, the other's and the difference (`trackside compare`).

use serde_json::{Value as Json, json};

use crate::headline::{Better, Headline, headlines, value_at};
use crate::numeric::interpolate;
use crate::setup::{Setup, fields};
use crate::table::{Cell, Table, format_significant};

/// What a figure or a difference that does not exist is written as, in `compare` and the
/// workbench's Δ cells.
pub const NONE: &str = "(none)";

/// A key whose value differs, as each setup gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct ChangedKey {
    pub key: &'static str,
    pub base: String,
    pub other: String,
}

/// One headline figure of both setups.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    pub headline: Headline,
    pub base: Option<f64>,
    pub other: Option<f64>,
    /// Both are of the same thing ([`Headline::of`]: the lap times of one track); when not,
    /// there is no difference.
    pub comparable: bool,
}

impl Figure {
    /// Other − base, where both exist and are of the same thing.
    pub fn delta(&self) -> Option<f64> {
        if !self.comparable {
            return None;
        }
        Some(self.other? - self.base?)
    }

    /// Which setup the figure favours: "other", "base" or "same"; `None` where better has no
    /// meaning for the figure or a value is missing.
    pub fn better(&self) -> Option<&'static str> {
        let delta = self.delta()?;
        let sign = match self.headline.better {
            Better::Lower => -delta,
            Better::Higher => delta,
            Better::Neither => return None,
        };
        Some(if sign > 0.0 {
            "other"
        } else if sign < 0.0 {
            "base"
        } else {
            "same"
        })
    }

    /// How the other setup fares against the base, in a word: "better" or "worse"; `None`
    /// where they are the same, better has no meaning for the figure or a value is missing.
    pub fn verdict(&self) -> Option<&'static str> {
        match self.better()? {
            "other" => Some("better"),
            "base" => Some("worse"),
            _ => None,
        }
    }
}

/// A difference with its sign always written, its size to `digits` significant figures:
/// `+0.01230`, `-3.100`, `+0`.
pub fn signed(delta: f64, digits: usize) -> String {
    let sign = if delta < 0.0 { "-" } else { "+" };
    format!("{sign}{}", format_significant(delta.abs(), digits))
}

/// Other − base of two table cells, where both are numbers (or counts).
pub fn cell_delta(base: &Cell, other: &Cell) -> Option<f64> {
    let number = |cell: &Cell| match cell {
        Cell::Number(v) => Some(*v),
        Cell::Count(n) => Some(*n as f64),
        _ => None,
    };
    Some(number(other)? - number(base)?).filter(|d| d.is_finite())
}

/// The row of `base` that stands for `row` of `other`: the one whose cells in the columns
/// keyed `by` are the same (the key of a key/value table, an event's name, a case).
pub fn same_row<'a>(
    base: &'a Table,
    other: &Table,
    row: &[Cell],
    by: &[&str],
) -> Option<&'a [Cell]> {
    let index = |t: &Table, key: &str| t.columns.iter().position(|c| c.key == key);
    let wanted: Vec<(usize, &Cell)> = by
        .iter()
        .map(|key| Some((index(base, key)?, row.get(index(other, key)?)?)))
        .collect::<Option<_>>()?;
    base.rows
        .iter()
        .find(|r| wanted.iter().all(|(i, cell)| r.get(*i) == Some(*cell)))
        .map(Vec::as_slice)
}

/// Other − base of column `column` in the row of `base` that stands for `row` of `other`
/// (see [`same_row`]).
pub fn row_delta(
    base: &Table,
    other: &Table,
    row: &[Cell],
    by: &[&str],
    column: &str,
) -> Option<f64> {
    let base_row = same_row(base, other, row, by)?;
    let cell = |t: &Table, r: &[Cell]| {
        let i = t.columns.iter().position(|c| c.key == column)?;
        r.get(i).cloned()
    };
    cell_delta(&cell(base, base_row)?, &cell(other, row)?)
}

/// Other − base of column `column` at `row`'s value in column `along` (a speed, say): the
/// base's column read linearly between its rows either side of that value (increasing in
/// `along`) among the rows with `row`'s cells in the `by` columns (a layout), for tables
/// whose rows are at values that move with the setup. `None` outside the base's rows
/// (nothing is extrapolated) or where a cell is not a number.
pub fn delta_along(
    base: &Table,
    other: &Table,
    row: &[Cell],
    (by, along): (&[&str], &str),
    column: &str,
) -> Option<f64> {
    let number = |t: &Table, r: &[Cell], key: &str| match t.cell(r, key) {
        Cell::Number(v) if v.is_finite() => Some(v),
        _ => None,
    };
    let (x, y) = (number(other, row, along)?, number(other, row, column)?);
    let alike = |r: &[Cell]| {
        by.iter()
            .all(|key| base.cell(r, key) == other.cell(row, key))
    };
    let (xs, ys): (Vec<f64>, Vec<f64>) = base
        .rows
        .iter()
        .filter(|r| alike(r))
        .filter_map(|r| Some((number(base, r, along)?, number(base, r, column)?)))
        .unzip();
    let (first, last) = (*xs.first()?, *xs.last()?);
    let tolerance = 1e-9 * first.abs().max(last.abs()).max(1.0);
    let increasing = xs.windows(2).all(|w| w[1] > w[0]);
    (increasing && x >= first - tolerance && x <= last + tolerance)
        .then(|| y - interpolate(&xs, &ys, x))
        .filter(|d| d.is_finite())
}

/// The keys whose values differ between two setups, in the field table's order.
pub fn changed_keys(base: &Setup, other: &Setup) -> Vec<ChangedKey> {
    fields()
        .iter()
        .filter_map(|f| {
            let (a, b) = (f.value(base), f.value(other));
            (a != b).then(|| ChangedKey {
                key: f.key,
                base: a.display(),
                other: b.display(),
            })
        })
        .collect()
}

/// Every headline figure of two `report --json` documents.
pub fn figures(base: &Json, other: &Json) -> Vec<Figure> {
    headlines(base)
        .into_iter()
        .zip(headlines(other))
        .map(|((headline, b), (_, o))| Figure {
            headline,
            base: b,
            other: o,
            comparable: headline
                .of
                .is_none_or(|of| value_at(base, of) == value_at(other, of)),
        })
        .collect()
}

/// The `compare` object of `compare --json`.
pub fn json(changed: &[ChangedKey], figures: &[Figure]) -> Json {
    json!({
        "compare": {
            "changed_keys": changed.iter().map(|c| json!({
                "key": c.key, "base": c.base, "other": c.other,
            })).collect::<Vec<_>>(),
            "figures": figures.iter().map(|f| json!({
                "name": f.headline.name,
                "path": f.headline.path,
                "unit": f.headline.unit,
                "base": f.base,
                "other": f.other,
                "delta": f.delta(),
                "better": f.better(),
            })).collect::<Vec<_>>(),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn figure(better: Better, base: f64, other: f64) -> Figure {
        Figure {
            headline: Headline {
                path: "a.b",
                name: "b",
                unit: "s",
                better,
                of: None,
            },
            base: Some(base),
            other: Some(other),
            comparable: true,
        }
    }

    #[test]
    fn better_follows_the_figures_direction() {
        assert_eq!(figure(Better::Lower, 3.0, 2.5).better(), Some("other"));
        assert_eq!(figure(Better::Lower, 3.0, 3.5).better(), Some("base"));
        assert_eq!(figure(Better::Higher, 3.0, 3.5).better(), Some("other"));
        assert_eq!(figure(Better::Higher, 3.0, 3.0).better(), Some("same"));
        assert_eq!(figure(Better::Neither, 3.0, 3.5).better(), None);
        assert_eq!(figure(Better::Lower, 3.0, 3.5).delta(), Some(0.5));
    }

    fn speeds(rows: &[(f64, f64)]) -> Table {
        Table::of(
            "limits_speed",
            "limits",
            &[("speed_mps", "v", "m/s"), ("lateral_max_g", "lateral", "g")],
            rows.iter()
                .map(|&(v, g)| vec![Cell::Number(v), Cell::Number(g)])
                .collect(),
        )
    }

    /// The base read between its rows: a straight line through (10, 1.5) and (20, 1.7) is
    /// 1.6 at 15 m/s, so a setup at 1.65 there is 0.05 above it.
    #[test]
    fn a_difference_along_a_column_reads_the_base_between_its_rows() {
        let base = speeds(&[(10.0, 1.5), (20.0, 1.7), (30.0, 1.8)]);
        let other = speeds(&[(15.0, 1.65), (20.0, 1.6), (31.0, 1.9)]);
        let at = |i: usize| {
            delta_along(
                &base,
                &other,
                &other.rows[i],
                (&[], "speed_mps"),
                "lateral_max_g",
            )
        };
        assert!((at(0).unwrap() - 0.05).abs() < 1e-12);
        assert!((at(1).unwrap() + 0.1).abs() < 1e-12);
        assert_eq!(at(2), None, "31 m/s is past the base's last row");
    }

    /// Among the base's rows of the same layout only: AWD's line through (0.2, 3.4) and
    /// (0.3, 3.5) is 3.45 at 0.25 m, whatever RWD's rows say.
    #[test]
    fn a_difference_along_a_column_keeps_to_the_rows_alike_in_by() {
        let study = |rows: &[(&str, f64, f64)]| {
            Table::of(
                "accel_cg_study",
                "CG",
                &[
                    ("layout", "layout", ""),
                    ("cg_height_m", "CG", "m"),
                    ("t_75m_event_s", "event", "s"),
                ],
                rows.iter()
                    .map(|&(l, h, t)| vec![Cell::from(l), Cell::Number(h), Cell::Number(t)])
                    .collect(),
            )
        };
        let base = study(&[
            ("awd", 0.2, 3.4),
            ("awd", 0.3, 3.5),
            ("rwd", 0.2, 3.6),
            ("rwd", 0.3, 3.9),
        ]);
        let other = study(&[("awd", 0.25, 3.46), ("rwd", 0.25, 3.70)]);
        let at = |i: usize| {
            delta_along(
                &base,
                &other,
                &other.rows[i],
                (&["layout"], "cg_height_m"),
                "t_75m_event_s",
            )
            .unwrap()
        };
        assert!((at(0) - 0.01).abs() < 1e-12);
        assert!((at(1) + 0.05).abs() < 1e-12);
    }

    /// The lap times of two tracks have no difference; of one track they have.
    #[test]
    fn figures_of_different_things_have_no_difference() {
        let report = |track: &str, t: f64| json!({ "lap": { "track": track, "time_s": t } });
        let lap = |base: &Json, other: &Json| {
            figures(base, other)
                .into_iter()
                .find(|f| f.headline.path == "lap.time_s")
                .unwrap()
        };
        let across = lap(&report("fs-autocross", 52.4), &report("fs-endurance", 51.7));
        assert_eq!((across.base, across.other), (Some(52.4), Some(51.7)));
        assert_eq!((across.delta(), across.better()), (None, None));
        let same = lap(&report("fs-autocross", 52.4), &report("fs-autocross", 52.0));
        assert!((same.delta().unwrap() + 0.4).abs() < 1e-12);
        assert_eq!(same.better(), Some("other"));
    }
}
