//! The one table model: every number a person sees, on screen, in `report` or in CSV,
//! comes from a [`Table`] built once by its analysis.

use serde::Serialize;

pub mod json;
mod rows;
pub use rows::Rows;

/// A column: its machine key (the CSV header and JSON name, with the unit in it) and label.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Column {
    pub key: String,
    pub label: String,
    /// Unit of the numbers in this column ("" for text, "-" for dimensionless).
    pub unit: String,
}

/// A value, or the reason it is missing.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Cell {
    Number(f64),
    /// A whole count (inputs, coefficients, nanoseconds), shown without decimals.
    Count(u64),
    Text(String),
    Missing {
        missing: String,
    },
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table {
    /// File stem of the CSV export and the JSON name: `setup_derived`.
    pub id: String,
    pub title: String,
    pub columns: Vec<Column>,
    pub rows: Vec<Vec<Cell>>,
}

impl Table {
    /// A table from its id, title, columns as (key, label, unit) and rows.
    pub fn of(
        id: &str,
        title: &str,
        columns: &[(&str, &str, &str)],
        rows: Vec<Vec<Cell>>,
    ) -> Table {
        Table {
            id: id.into(),
            title: title.into(),
            columns: columns
                .iter()
                .map(|(k, l, u)| Column::new(k, l, u))
                .collect(),
            rows,
        }
    }
}

/// The column keys of a key/value table (`setup_derived`, `accel_splits`, `limits_car`): one
/// row a quantity, named by its `key`, described by `quantity`, its `value` in `unit`.
pub const KEY: &str = "key";
pub const QUANTITY: &str = "quantity";
pub const VALUE: &str = "value";
pub const UNIT: &str = "unit";

/// Why a cell a reader asked for is not there: the table has no such column or row.
pub const NOT_IN_TABLE: &str = "not in the table";

impl Table {
    /// The cell of `row` in the column keyed `key`, or why there is none.
    pub fn cell(&self, row: &[Cell], key: &str) -> Cell {
        self.columns
            .iter()
            .position(|c| c.key == key)
            .and_then(|i| row.get(i).cloned())
            .unwrap_or(Cell::Missing {
                missing: NOT_IN_TABLE.into(),
            })
    }
}

impl Column {
    pub fn new(key: &str, label: &str, unit: &str) -> Self {
        Column {
            key: key.into(),
            label: label.into(),
            unit: unit.into(),
        }
    }
}

impl Cell {
    /// A number, or a missing value with its reason when it is not finite.
    pub fn number(v: f64, why_not: &str) -> Cell {
        if v.is_finite() {
            Cell::Number(v)
        } else {
            Cell::Missing {
                missing: why_not.into(),
            }
        }
    }

    /// A value that may not exist: the number (checked as [`Cell::number`]), or `why` it is
    /// missing.
    pub fn optional(v: Option<f64>, why: &str) -> Cell {
        match v {
            Some(x) => Cell::number(x, "not finite"),
            None => Cell::Missing {
                missing: why.into(),
            },
        }
    }

    /// The cell for people: numbers to `digits` significant figures.
    pub fn display(&self, digits: usize) -> String {
        match self {
            Cell::Number(v) => format_significant(*v, digits),
            Cell::Count(n) => n.to_string(),
            Cell::Text(t) => t.clone(),
            Cell::Missing { missing } => format!("n/a ({missing})"),
        }
    }
}

impl From<&str> for Cell {
    fn from(s: &str) -> Self {
        Cell::Text(s.into())
    }
}

impl From<f64> for Cell {
    fn from(v: f64) -> Self {
        Cell::Number(v)
    }
}

/// `v` with `digits` significant figures, without exponent for everyday magnitudes.
pub fn format_significant(v: f64, digits: usize) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let magnitude = v.abs().log10().floor() as i32;
    if !(-4..15).contains(&magnitude) {
        return format!("{:.*e}", digits.saturating_sub(1), v);
    }
    let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
    format!("{v:.decimals$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_figures() {
        assert_eq!(format_significant(64487.93, 5), "64488");
        assert_eq!(format_significant(0.095400, 4), "0.09540");
        assert_eq!(format_significant(1.2250, 4), "1.225");
        assert_eq!(format_significant(-1.23456, 3), "-1.23");
        assert_eq!(format_significant(0.0, 4), "0");
    }

    #[test]
    fn missing_values_say_why() {
        assert_eq!(
            Cell::number(f64::NAN, "no sprung mass").display(4),
            "n/a (no sprung mass)"
        );
    }
}
