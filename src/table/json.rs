//! Tables as the JSON report's values: the report's analysis objects read the numbers and
//! texts of their tables' cells, so a figure in `report --json` is the cell the table, the
//! CSV and the screen have.

use serde_json::{Map, Value as Json};

use super::{Cell, Rows};

/// A cell as JSON: its number, whole count or text; null for a missing value.
pub fn value(cell: &Cell) -> Json {
    match cell {
        Cell::Number(v) => Json::from(*v),
        Cell::Count(n) => Json::from(*n),
        Cell::Text(t) => Json::from(t.as_str()),
        Cell::Missing { .. } => Json::Null,
    }
}

/// A yes/no column's cell (`yes`/`no`, or a count 1/0) as a JSON bool; null otherwise.
pub fn flag(cell: &Cell) -> Json {
    match cell {
        Cell::Text(t) if t == "yes" => Json::Bool(true),
        Cell::Text(t) if t == "no" => Json::Bool(false),
        Cell::Count(n) => Json::Bool(*n != 0),
        _ => Json::Null,
    }
}

/// One row as an object: the row's cell in each column of `keys`, named by its key.
pub fn object(table: Rows, row: &[Cell], keys: &[&str]) -> Map<String, Json> {
    named(table, row, keys.iter().map(|key| (*key, *key)))
}

/// One row as an object of JSON names other than the column keys: for each
/// `(name, column key)` of `fields`, the row's cell.
pub fn renamed(table: Rows, row: &[Cell], fields: &[(&str, &str)]) -> Map<String, Json> {
    named(table, row, fields.iter().copied())
}

fn named<'k>(
    table: Rows,
    row: &[Cell],
    fields: impl Iterator<Item = (&'k str, &'k str)>,
) -> Map<String, Json> {
    fields
        .map(|(name, key)| (name.to_string(), value(&table.cell(row, key))))
        .collect()
}

/// Every row of `table` as an object of all its columns, named by their keys, in order.
pub fn objects(table: Rows) -> Json {
    let keys: Vec<&str> = table
        .table
        .map(|t| t.columns.iter().map(|c| c.key.as_str()).collect())
        .unwrap_or_default();
    objects_of(table, &keys)
}

/// Every row of `table` as an object of the columns `keys` ([`object`]), in order.
pub fn objects_of(table: Rows, keys: &[&str]) -> Json {
    table
        .all()
        .iter()
        .map(|row| Json::Object(object(table, row, keys)))
        .collect()
}

/// The column `key` of every row of `table`, in order.
pub fn column(table: Rows, key: &str) -> Json {
    table
        .all()
        .iter()
        .map(|row| value(&table.cell(row, key)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::Table;

    #[test]
    fn cells_become_json_values_and_missing_ones_null() {
        assert_eq!(value(&Cell::Number(1.5)), Json::from(1.5));
        assert_eq!(value(&Cell::Count(3)).to_string(), "3");
        assert_eq!(value(&Cell::from("front")), Json::from("front"));
        let missing = Cell::Missing {
            missing: "not reached".into(),
        };
        assert_eq!(value(&missing), Json::Null);
        assert_eq!(flag(&Cell::from("yes")), Json::Bool(true));
        assert_eq!(flag(&Cell::Count(0)), Json::Bool(false));
        assert_eq!(flag(&Cell::from("FAIL")), Json::Null);
    }

    #[test]
    fn rows_become_objects_named_by_their_columns() {
        let table = Table::of(
            "laps",
            "laps",
            &[("lap", "lap", ""), ("time_s", "time", "s")],
            vec![
                vec!["left".into(), Cell::Number(5.1)],
                vec!["right".into(), Cell::Number(5.2)],
            ],
        );
        let rows = Rows::whole(&table);
        assert_eq!(
            objects(rows).to_string(),
            r#"[{"lap":"left","time_s":5.1},{"lap":"right","time_s":5.2}]"#
        );
        assert_eq!(column(rows, "time_s").to_string(), "[5.1,5.2]");
        let named = renamed(
            rows,
            &table.rows[1],
            &[("seconds", "time_s"), ("x", "none")],
        );
        assert_eq!(
            Json::Object(named).to_string(),
            r#"{"seconds":5.2,"x":null}"#
        );
    }
}
