//! `trackside export` and the workbench's `e`: every table as one CSV file.
//!
//! Comma separated, '.' decimals, one header row whose names carry the unit, no index
//! column; a missing value is an empty cell. A number is written rounded to 12 significant
//! digits, in the shortest form that reads back as that rounded value (`4.48`, not
//! `4.479999999999992`): the last digits of a double are floating-point noise, not results.

use std::path::{Path, PathBuf};

use crate::file_io::atomic_write;
use crate::solve::Results;
use crate::table::{Cell, Table};

/// A table as CSV text.
pub fn table_csv(table: &Table) -> Result<String, csv::Error> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(table.columns.iter().map(|c| c.key.as_str()))?;
    for row in &table.rows {
        writer.write_record(row.iter().map(|c| match c {
            Cell::Number(v) => csv_number(*v),
            Cell::Count(n) => n.to_string(),
            Cell::Text(t) => t.clone(),
            Cell::Missing { .. } => String::new(),
        }))?;
    }
    let bytes = writer.into_inner().map_err(|e| e.into_error())?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

/// Writes every table into `dir` (created if needed); returns the files written.
pub fn export(results: &Results, dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir)?;
    results
        .tables()
        .into_iter()
        .map(|table| {
            let path = dir.join(format!("{}.csv", table.id));
            let text = table_csv(table).map_err(std::io::Error::other)?;
            atomic_write(&path, text.as_bytes(), false)?;
            Ok(path)
        })
        .collect()
}

/// A number for a CSV cell: rounded to 12 significant digits, shortest form; empty when it
/// is not finite (a table never holds such a number, but a file must never show one).
pub fn csv_number(v: f64) -> String {
    if !v.is_finite() {
        return String::new();
    }
    let rounded: f64 = format!("{v:.11e}").parse().unwrap_or(v);
    rounded.to_string()
}

#[cfg(test)]
mod tests {
    use super::csv_number;

    #[test]
    fn numbers_lose_their_floating_point_noise_and_keep_twelve_digits() {
        assert_eq!(csv_number(4.479999999999992), "4.48");
        assert_eq!(csv_number(0.1 + 0.2), "0.3");
        assert_eq!(csv_number(123.456_789_012_345_6), "123.456789012");
        assert_eq!(csv_number(-2.5e-7), "-0.00000025");
        assert_eq!(csv_number(0.0), "0");
        assert_eq!(csv_number(f64::NAN), "");
    }
}
