//! `trackside export` and the workbench's `e`: every table as one CSV file.
//!
//! Comma separated, '.' decimals, one header row whose names carry the unit, no index
//! column; a missing value is an empty cell.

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
            Cell::Number(v) => v.to_string(),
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
