//! What is wrong with a setup, and where.

use std::fmt;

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

/// Everything wrong with one setup file, each line `file:line:col: key: problem`.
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
            match p.location {
                Location::At { line, col } => write!(f, "{}:{line}:{col}: ", self.file)?,
                Location::Override => write!(f, "--set ")?,
                Location::File => write!(f, "{}: ", self.file)?,
            }
            write!(f, "{}: {}", p.key, p.message)?;
        }
        Ok(())
    }
}

/// Why a setup could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum SetupError {
    #[error("{path}: cannot read: {source}")]
    Read {
        path: String,
        source: std::io::Error,
    },
    #[error("{0}")]
    Invalid(Problems),
}

/// 1-based line and column (in characters) of a byte offset.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = before[line_start..].chars().count() + 1;
    (line, col)
}

/// The closest candidate to a misspelt name, if one is close enough to be a likely typo.
pub fn did_you_mean<'a>(
    name: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    let close = |d: usize, c: &str| d <= (c.len().max(name.len()) / 3).max(2);
    let shares_stem = |c: &str| name.len() >= 3 && (c.starts_with(name) || name.starts_with(c));
    candidates
        .into_iter()
        .map(|c| (edit_distance(name, c), c))
        .filter(|(d, c)| close(*d, c) || shares_stem(c))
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
    fn line_and_column_are_one_based() {
        let text = "a = 1\nbb = 2\n";
        assert_eq!(line_col(text, 0), (1, 1));
        assert_eq!(line_col(text, 6), (2, 1));
        assert_eq!(line_col(text, 11), (2, 6));
    }

    #[test]
    fn suggestions_catch_typos_and_ignore_strangers() {
        let keys = ["mass_kg", "cg_height_m", "wheelbase_m"];
        assert_eq!(did_you_mean("mas_kg", keys), Some("mass_kg"));
        assert_eq!(did_you_mean("cg_hieght_m", keys), Some("cg_height_m"));
        assert_eq!(did_you_mean("colour", keys), None);
        assert_eq!(did_you_mean("wheelbase", keys), Some("wheelbase_m"));
    }
}
