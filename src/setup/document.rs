//! Reading a setup document against the field table: unknown keys, types, ranges and
//! missing keys, every problem at once and each with its place in the file.

use std::collections::BTreeSet;
use std::ops::Range;

use toml_edit::{Document, Item, TableLike};

use super::fields::{Field, Kind, Value, field, fields, sections};
use super::lines::LineIndex;
use super::problem::{Location, Problem, did_you_mean};

/// A parsed setup file with byte spans, and the keys that `--set` replaced.
pub struct Spanned<'a> {
    pub doc: &'a Document<String>,
    /// The lines of the document's text.
    pub lines: &'a LineIndex<'a>,
    pub overridden: &'a BTreeSet<String>,
}

impl Spanned<'_> {
    fn location(&self, key: &str, span: Option<Range<usize>>) -> Location {
        if self.overridden.contains(key) {
            return Location::Override;
        }
        match span {
            Some(span) => {
                let (line, col) = self.lines.line_col(span.start);
                Location::At { line, col }
            }
            None => Location::File,
        }
    }

    /// The end of the file, where a missing table would be added.
    fn end_of_file(&self) -> Location {
        let (line, col) = self.lines.end();
        Location::At { line, col }
    }

    /// The place of a key's value, or of the nearest table that holds it.
    pub fn locate(&self, key: &str) -> Location {
        let mut table: &dyn TableLike = self.doc.as_table();
        let mut span = None;
        for segment in key.split('.') {
            match table.get(segment) {
                Some(item) => {
                    span = item.span().or(span);
                    match item.as_table_like() {
                        Some(t) => table = t,
                        None => break,
                    }
                }
                None => break,
            }
        }
        self.location(key, span)
    }

    fn problem(&self, key: &str, span: Option<Range<usize>>, message: String) -> Problem {
        Problem {
            location: self.location(key, span),
            key: key.to_string(),
            message,
        }
    }

    /// Every problem the field table can see on its own.
    pub fn check(&self) -> Vec<Problem> {
        let mut problems = Vec::new();
        self.check_table("", self.doc.as_table(), &mut problems);
        self.check_missing(&mut problems);
        problems
    }

    fn check_table(&self, path: &str, table: &dyn TableLike, problems: &mut Vec<Problem>) {
        let names = children(path);
        // The known names are listed once, at the first unknown key that has no near match.
        let mut listed_at: Option<String> = None;
        for (name, item) in table.iter() {
            let key = join(path, name);
            let span = table
                .key(name)
                .and_then(|k| k.span())
                .or_else(|| item.span());
            if let Some(f) = field(&key) {
                if self.overridden.contains(&key) {
                    continue;
                }
                if let Err(message) = read_value(f, item).and_then(|v| f.check(&v)) {
                    problems.push(self.problem(&key, item.span().or(span), message));
                }
            } else if is_section(&key) {
                match item.as_table_like() {
                    Some(t) => self.check_table(&key, t, problems),
                    None => {
                        problems.push(self.problem(&key, span, format!("[{key}] must be a table")))
                    }
                }
            } else {
                let (kind, place) = if path.is_empty() {
                    ("table", String::new())
                } else {
                    ("key", format!(" in [{path}]"))
                };
                let problem = self.problem(&key, span, String::new());
                let message = match (did_you_mean(name, names.iter().copied()), &listed_at) {
                    (Some(near), _) => {
                        format!("unknown {kind}; did you mean `{}`?", join(path, near))
                    }
                    (None, Some(there)) => {
                        format!("unknown {kind}{place}; known {kind}s listed {there}")
                    }
                    (None, None) => {
                        listed_at = Some(match problem.location {
                            Location::At { line, .. } => format!("at line {line}"),
                            _ => "above".to_string(),
                        });
                        format!("unknown {kind}{place}; known {kind}s: {}", names.join(", "))
                    }
                };
                problems.push(Problem { message, ..problem });
            }
        }
    }

    fn check_missing(&self, problems: &mut Vec<Problem>) {
        for &section in sections() {
            let required: Vec<&Field> = fields()
                .iter()
                .filter(|f| f.section() == section && f.is_required())
                .collect();
            if required.is_empty() {
                continue;
            }
            match lookup_table(self.doc.as_table(), section) {
                None => problems.push(Problem {
                    location: self.end_of_file(),
                    key: section.to_string(),
                    message: format!(
                        "missing table [{section}] (keys: {})",
                        required
                            .iter()
                            .map(|f| f.name())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                }),
                Some(table) => {
                    let absent = |f: &&&Field| {
                        !table.contains_key(f.name()) && !self.overridden.contains(f.key)
                    };
                    for f in required.iter().filter(absent) {
                        let span = table_span(self.doc.as_table(), section);
                        problems.push(self.problem(
                            f.key,
                            span,
                            format!(
                                "missing required key `{}` in [{section}]; expected {}",
                                f.name(),
                                f.expected()
                            ),
                        ));
                    }
                }
            }
        }
    }
}

/// A field's value as written in the document, before range checks.
pub fn read_value(f: &Field, item: &Item) -> Result<Value, String> {
    let Some(value) = item.as_value() else {
        return Err(format!("expected {}, found a table", f.expected()));
    };
    let number = |v: &toml_edit::Value| match v {
        toml_edit::Value::Float(x) => Some(*x.value()),
        toml_edit::Value::Integer(i) => Some(*i.value() as f64),
        _ => None,
    };
    let wrong = || format!("expected {}, found {}", f.expected(), describe(value));
    match &f.kind {
        Kind::Real { .. } | Kind::OptionalReal { .. } => {
            number(value).map(Value::Real).ok_or_else(wrong)
        }
        Kind::Choice { .. } | Kind::Text { .. } | Kind::Path { .. } => value
            .as_str()
            .map(|s| Value::Text(s.to_string()))
            .ok_or_else(wrong),
        Kind::List { .. } => {
            let array = value.as_array().ok_or_else(wrong)?;
            array
                .iter()
                .enumerate()
                .map(|(i, v)| {
                    number(v).ok_or_else(|| {
                        format!("entry {}: expected a number, found {}", i + 1, describe(v))
                    })
                })
                .collect::<Result<Vec<_>, _>>()
                .map(Value::List)
        }
    }
}

fn describe(value: &toml_edit::Value) -> String {
    let kind = match value {
        toml_edit::Value::String(_) => "a string",
        toml_edit::Value::Integer(_) => "an integer",
        toml_edit::Value::Float(_) => "a number",
        toml_edit::Value::Boolean(_) => "a boolean",
        toml_edit::Value::Datetime(_) => "a date",
        toml_edit::Value::Array(_) => "a list",
        toml_edit::Value::InlineTable(_) => "a table",
    };
    format!("{kind} `{}`", value.to_string().trim())
}

fn join(path: &str, name: &str) -> String {
    if path.is_empty() {
        name.to_string()
    } else {
        format!("{path}.{name}")
    }
}

/// A table that holds keys, or one that holds such tables (`wheels` holds `wheels.front`).
fn is_section(key: &str) -> bool {
    sections().iter().any(|s| {
        s.strip_prefix(key)
            .is_some_and(|rest| rest.is_empty() || rest.starts_with('.'))
    })
}

/// The names allowed directly inside the table at `path`.
fn children(path: &str) -> Vec<&'static str> {
    let prefix = if path.is_empty() {
        String::new()
    } else {
        format!("{path}.")
    };
    let mut names: Vec<&'static str> = Vec::new();
    let all = fields().iter().map(|f| f.key);
    for key in all {
        if let Some(rest) = key.strip_prefix(prefix.as_str()) {
            let name = rest.split('.').next().unwrap_or(rest);
            let name = &key[prefix.len()..prefix.len() + name.len()];
            if !names.contains(&name) {
                names.push(name);
            }
        }
    }
    names
}

fn lookup_table<'t>(root: &'t dyn TableLike, path: &str) -> Option<&'t dyn TableLike> {
    path.split('.')
        .try_fold(root, |t, seg| t.get(seg)?.as_table_like())
}

fn table_span(root: &dyn TableLike, path: &str) -> Option<Range<usize>> {
    let (parent, name) = match path.rsplit_once('.') {
        Some((p, n)) => (lookup_table(root, p)?, n),
        None => (root, path),
    };
    parent
        .key(name)
        .and_then(|k| k.span())
        .or_else(|| parent.get(name)?.span())
}
