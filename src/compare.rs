//! Two setups side by side: the keys that differ, then every headline figure with the base's
//! value, the other's and the difference (`trackside compare`).

use serde_json::{Value as Json, json};

use crate::headline::{Better, Headline, headlines};
use crate::setup::{Setup, fields};
use crate::table::{Cell, Table, format_significant};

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
}

impl Figure {
    /// Other − base, where both exist.
    pub fn delta(&self) -> Option<f64> {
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
        .map(|((headline, base), (_, other))| Figure {
            headline,
            base,
            other,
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
            },
            base: Some(base),
            other: Some(other),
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
}
