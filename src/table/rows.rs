//! A screen's reader of one table: its cells by column key and its rows by the texts in their
//! key columns, with why a cell is missing when the table has no such row, column or table.

use super::{Cell, Table};

/// One table of an analysis's list, found by its id (the reader of a table the list lacks
/// reads every cell as missing, with `missing` as the reason).
#[derive(Debug, Clone, Copy)]
pub struct Rows<'a> {
    pub table: Option<&'a Table>,
    /// Why a cell is missing when the table has no such row or column.
    missing: &'static str,
}

impl<'a> Rows<'a> {
    /// The table `id` of `tables`; `missing` says why a cell it lacks is missing.
    pub fn of(tables: &'a [Table], id: &str, missing: &'static str) -> Rows<'a> {
        Rows {
            table: tables.iter().find(|t| t.id == id),
            missing,
        }
    }

    /// A reader of `table` itself.
    pub fn whole(table: &'a Table) -> Rows<'a> {
        Rows {
            table: Some(table),
            missing: super::NOT_IN_TABLE,
        }
    }

    pub fn all(self) -> &'a [Vec<Cell>] {
        self.table.map_or(&[], |t| t.rows.as_slice())
    }

    fn not_there(self) -> Cell {
        Cell::Missing {
            missing: self.missing.into(),
        }
    }

    /// The cell of `row` in column `key`.
    pub fn cell(self, row: &[Cell], key: &str) -> Cell {
        let Some(table) = self.table else {
            return self.not_there();
        };
        match table.columns.iter().position(|c| c.key == key) {
            Some(i) => row.get(i).cloned().unwrap_or_else(|| self.not_there()),
            None => self.not_there(),
        }
    }

    /// The number in `row`'s column `key`, if it is one.
    pub fn number(self, row: &[Cell], key: &str) -> Option<f64> {
        match self.cell(row, key) {
            Cell::Number(v) => Some(v),
            _ => None,
        }
    }

    /// The first row whose columns hold these texts.
    pub fn find(self, keys: &[(&str, &str)]) -> Option<&'a Vec<Cell>> {
        self.all().iter().find(|row| {
            keys.iter()
                .all(|(key, value)| self.cell(row, key) == Cell::from(*value))
        })
    }

    /// The cell in column `key` of the row [`Rows::find`] finds, or why there is none.
    pub fn lookup(self, keys: &[(&str, &str)], key: &str) -> Cell {
        self.find(keys)
            .map_or_else(|| self.not_there(), |row| self.cell(row, key))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn events() -> Vec<Table> {
        vec![Table::of(
            "events",
            "events",
            &[("event", "event", ""), ("time_s", "time", "s")],
            vec![
                vec!["skidpad".into(), Cell::Number(4.9)],
                vec!["acceleration".into(), Cell::Number(3.5)],
            ],
        )]
    }

    #[test]
    fn cells_are_read_by_key_and_rows_by_their_texts() {
        let tables = events();
        let rows = Rows::of(&tables, "events", "not in the events");
        assert_eq!(
            rows.lookup(&[("event", "acceleration")], "time_s"),
            Cell::Number(3.5)
        );
        let row = rows.find(&[("event", "skidpad")]).unwrap();
        assert_eq!(rows.number(row, "time_s"), Some(4.9));
        assert_eq!(rows.number(row, "event"), None);
    }

    #[test]
    fn what_is_not_there_says_why() {
        let tables = events();
        let missing = Cell::Missing {
            missing: "not in the events".into(),
        };
        let rows = Rows::of(&tables, "events", "not in the events");
        assert_eq!(rows.lookup(&[("event", "endurance")], "time_s"), missing);
        assert_eq!(rows.lookup(&[("event", "skidpad")], "points"), missing);
        let absent = Rows::of(&tables, "laps", "not in the events");
        assert!(absent.all().is_empty());
        assert_eq!(absent.cell(&[Cell::Number(1.0)], "time_s"), missing);
    }
}
