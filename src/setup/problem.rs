//! What is wrong with a setup, and where.

use std::fmt;

use crate::text::printable;

/// Where a problem sits: a place in the file, a `--set` override, or the file as a whole.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Location {
    At { line: usize, col: usize },
    Override,
    File,
}

/// One problem with one key.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    pub location: Location,
    /// Dotted key (`vehicle.mass_kg`), or the table for a table-level problem.
    pub key: String,
    pub message: String,
}

impl Problem {
    /// Problems in the file first, by line and column; then the file's own; then `--set`.
    fn place_order(&self) -> (u8, usize, usize) {
        match self.location {
            Location::At { line, col } => (0, line, col),
            Location::File => (1, 0, 0),
            Location::Override => (2, 0, 0),
        }
    }
}

/// Sorts problems in the order of their places (stable: one place keeps its order).
pub fn sort_by_place(problems: &mut [Problem]) {
    problems.sort_by_key(Problem::place_order);
}

/// Everything wrong with one setup file, each line `file:line:col: key: problem`, control
/// characters escaped (a key or value quoted from the file may hold any).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problems {
    pub file: String,
    pub problems: Vec<Problem>,
}

impl fmt::Display for Problems {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.problems.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            let place = match p.location {
                Location::At { line, col } => format!("{}:{line}:{col}: ", self.file),
                Location::Override => "--set ".to_string(),
                Location::File => format!("{}: ", self.file),
            };
            let line = format!("{place}{}: {}", p.key, p.message);
            write!(f, "{}", printable(&line))?;
        }
        Ok(())
    }
}

/// Why a setup could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum SetupError {
    #[error("{}: cannot read: {source}", printable(path))]
    Read {
        path: String,
        source: std::io::Error,
    },
    #[error("{0}")]
    Invalid(Problems),
}

/// The closest candidate to a misspelt name, if one is close enough to be a likely typo.
/// Cheap for any name: a candidate whose length is too far off is not compared letter by
/// letter, so a 1 MB name costs no more than a short one.
pub fn did_you_mean<'a>(
    name: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    let name_chars = name.chars().count();
    let distance = |c: &str| {
        let c_chars = c.chars().count();
        let apart = name_chars.abs_diff(c_chars);
        let shares_stem = name.len() >= 3 && (c.starts_with(name) || name.starts_with(c));
        let limit = (c.len().max(name.len()) / 3).max(2);
        if shares_stem {
            // One is the other with letters added at the end.
            Some(apart)
        } else if apart > limit {
            None
        } else {
            Some(edit_distance(name, c)).filter(|d| *d <= limit)
        }
    };
    candidates
        .into_iter()
        .filter_map(|c| distance(c).map(|d| (d, c)))
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// Levenshtein distance, in characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (above + 1)
                .min(row[j] + 1)
                .min(diagonal + usize::from(ca != *cb));
            diagonal = above;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions_catch_typos_and_ignore_strangers() {
        let keys = ["mass_kg", "cg_height_m", "wheelbase_m"];
        assert_eq!(did_you_mean("mas_kg", keys), Some("mass_kg"));
        assert_eq!(did_you_mean("cg_hieght_m", keys), Some("cg_height_m"));
        assert_eq!(did_you_mean("colour", keys), None);
        assert_eq!(did_you_mean("wheelbase", keys), Some("wheelbase_m"));
    }
}
