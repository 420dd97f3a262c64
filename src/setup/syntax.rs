//! A TOML syntax error as a setup problem. toml_edit's error has a place and a message but
//! names no key, so the lines up to the error are read here, just enough to know the table
//! and the key each line belongs to (and, for a key given twice, where it was first given).

use std::ops::Range;

use super::fields::field;
use super::lines::LineIndex;
use super::problem::{Location, Problem};

/// The problem for a parse error with `message` at `span` (the file's start when none).
pub fn problem(
    text: &str,
    lines: &LineIndex,
    message: &str,
    span: Option<Range<usize>>,
) -> Problem {
    let (line, col) = lines.line_col(span.map_or(0, |s| s.start));
    let (scan, here) = Scan::to_line(text, line);
    let key = scan.key(here.as_ref());
    let message = message.trim();
    let message = if message.starts_with("duplicate key") {
        let what = if here.as_ref().is_some_and(|h| h.is_table) {
            "table"
        } else {
            "key"
        };
        match scan.first_definition(&key, line) {
            Some(first) => {
                format!("{what} given twice: first at line {first}, again at line {line}")
            }
            None => format!("{what} given twice"),
        }
    } else {
        let value = here.as_ref().and_then(|h| h.value.as_deref());
        let hint = value.and_then(decimal_comma).map_or_else(
            || message.to_string(),
            |written| {
                let fixed = written.replace(',', ".");
                format!("\"{written}\" is not a number; use a decimal point: {fixed}")
            },
        );
        match field(&key) {
            Some(f) => format!("{hint}; allowed: {}", f.expected()),
            None => hint,
        }
    };
    Problem {
        location: Location::At { line, col },
        key,
        message,
    }
}

/// The key (or table, for a header line) a line belongs to.
struct Here {
    key: String,
    is_table: bool,
    /// The text after `=` on a `key = value` line.
    value: Option<String>,
}

/// What the lines read so far have opened.
#[derive(Default)]
struct Scan {
    /// The table of the last `[header]`, dotted; empty before the first.
    table: String,
    /// The key of the statement a continued line belongs to.
    statement: Option<String>,
    /// Open `[` and `{` of the current value.
    depth: usize,
    /// The closing quotes of an open multi-line string.
    string: Option<&'static str>,
    /// Every header and key, with its line.
    defined: Vec<Definition>,
}

struct Definition {
    line: usize,
    key: String,
    is_table: bool,
}

impl Scan {
    /// Reads lines 1 to `line`; what the last one belongs to.
    fn to_line(text: &str, line: usize) -> (Scan, Option<Here>) {
        let mut scan = Scan::default();
        let mut here = None;
        for (i, content) in text.split('\n').take(line).enumerate() {
            here = scan.line(i + 1, content);
        }
        (scan, here)
    }

    /// The key of a line, or the table it is in, or `toml`.
    fn key(&self, here: Option<&Here>) -> String {
        match here {
            Some(h) => h.key.clone(),
            None if self.table.is_empty() => "toml".to_string(),
            None => self.table.clone(),
        }
    }

    fn line(&mut self, number: usize, content: &str) -> Option<Here> {
        if self.depth > 0 || self.string.is_some() {
            self.value(content);
            return self.statement.clone().map(|key| Here {
                key,
                is_table: false,
                value: None,
            });
        }
        let trimmed = content.trim_start();
        if let Some(rest) = trimmed.strip_prefix('[') {
            let inner = rest.strip_prefix('[').unwrap_or(rest);
            let end = outside_quotes(inner, ']')
                .or_else(|| outside_quotes(inner, '#'))
                .unwrap_or(inner.len());
            self.table = dotted(&inner[..end]);
            self.statement = None;
            self.defined.push(Definition {
                line: number,
                key: self.table.clone(),
                is_table: true,
            });
            return Some(Here {
                key: self.table.clone(),
                is_table: true,
                value: None,
            });
        }
        if trimmed.starts_with('#') {
            return None;
        }
        let eq = outside_quotes(trimmed, '=')?;
        let name = dotted(&trimmed[..eq]);
        if name.is_empty() {
            return None;
        }
        let key = if self.table.is_empty() {
            name
        } else {
            format!("{}.{name}", self.table)
        };
        self.defined.push(Definition {
            line: number,
            key: key.clone(),
            is_table: false,
        });
        self.statement = Some(key.clone());
        let value = &trimmed[eq + 1..];
        self.value(value);
        Some(Here {
            key,
            is_table: false,
            value: Some(value.to_string()),
        })
    }

    /// Follows brackets and strings through (part of) a value.
    fn value(&mut self, text: &str) {
        let mut rest = text;
        while !rest.is_empty() {
            if let Some(close) = self.string {
                match rest.find(close) {
                    Some(i) => {
                        self.string = None;
                        rest = &rest[i + close.len()..];
                    }
                    None => return,
                }
                continue;
            }
            let Some(c) = rest.chars().next() else {
                return;
            };
            let mut next = c.len_utf8();
            match c {
                '#' => return,
                '"' | '\'' => {
                    let triple = if c == '"' { "\"\"\"" } else { "'''" };
                    if rest.starts_with(triple) {
                        self.string = Some(triple);
                        next = 3;
                    } else {
                        next = string_end(rest, c).unwrap_or(rest.len());
                    }
                }
                '[' | '{' => self.depth += 1,
                ']' | '}' => self.depth = self.depth.saturating_sub(1),
                _ => {}
            }
            rest = &rest[next..];
        }
    }

    /// The line where `key` (or a table or key it clashes with) was first given, before `line`.
    fn first_definition(&self, key: &str, line: usize) -> Option<usize> {
        let below = |outer: &str, inner: &str| {
            inner.len() > outer.len()
                && inner.starts_with(outer)
                && inner.as_bytes()[outer.len()] == b'.'
        };
        self.defined
            .iter()
            .take_while(|d| d.line < line)
            .find(|d| d.key == key || below(key, &d.key) || (!d.is_table && below(&d.key, key)))
            .map(|d| d.line)
    }
}

/// The byte after the closing quote of the one-line string that `text` starts with.
fn string_end(text: &str, quote: char) -> Option<usize> {
    let mut escaped = false;
    for (i, c) in text.char_indices().skip(1) {
        match c {
            '\\' if quote == '"' && !escaped => escaped = true,
            c if c == quote && !escaped => return Some(i + 1),
            _ => escaped = false,
        }
    }
    None
}

/// The first `wanted` outside quotes.
fn outside_quotes(text: &str, wanted: char) -> Option<usize> {
    let mut i = 0;
    while let Some(c) = text[i..].chars().next() {
        if c == wanted {
            return Some(i);
        }
        i += match c {
            '"' | '\'' => string_end(&text[i..], c)?,
            c => c.len_utf8(),
        };
    }
    None
}

/// A written key (`a . "b"`) as a dotted key (`a.b`).
fn dotted(raw: &str) -> String {
    let mut parts = Vec::new();
    let mut rest = raw;
    loop {
        let end = outside_quotes(rest, '.').unwrap_or(rest.len());
        let part = rest[..end].trim();
        let unquoted = ['"', '\'']
            .iter()
            .find_map(|&q| part.strip_prefix(q).and_then(|p| p.strip_suffix(q)))
            .unwrap_or(part);
        parts.push(unquoted);
        if end == rest.len() {
            break;
        }
        rest = &rest[end + 1..];
    }
    parts.join(".")
}

/// A number written with a decimal comma (`1,53`), as written.
fn decimal_comma(value: &str) -> Option<&str> {
    let value = value.split('#').next().unwrap_or("").trim();
    let (whole, fraction) = value.split_once(',')?;
    let digits = whole.strip_prefix(['+', '-']).unwrap_or(whole);
    let all_digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    (all_digits(digits) && all_digits(fraction)).then_some(value)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn problem_of(text: &str) -> Problem {
        let error = toml_edit::Document::parse(text.to_string()).unwrap_err();
        problem(text, &LineIndex::new(text), error.message(), error.span())
    }

    #[test]
    fn a_duplicate_key_names_the_key_and_both_lines() {
        let p = problem_of("[meta]\nname = \"x\"\n\n[vehicle]\nmass_kg = 1\n\"mass_kg\" = 2\n");
        assert_eq!(p.key, "vehicle.mass_kg");
        assert_eq!(p.location, Location::At { line: 6, col: 1 });
        assert_eq!(
            p.message,
            "key given twice: first at line 5, again at line 6"
        );
    }

    #[test]
    fn a_duplicate_table_names_the_table() {
        let p = problem_of("[vehicle]\nmass_kg = 1\n[aero]\n[ vehicle ]\n");
        assert_eq!(p.key, "vehicle");
        assert_eq!(
            p.message,
            "table given twice: first at line 1, again at line 4"
        );
        let p = problem_of("vehicle.mass_kg = 1\n[vehicle]\n");
        assert_eq!(
            p.message,
            "table given twice: first at line 1, again at line 2"
        );
        let p = problem_of("[x]\na = 1\na.b = 2\n");
        assert_eq!(p.key, "x.a.b");
    }

    #[test]
    fn a_bad_value_names_its_key_and_range() {
        let p = problem_of("[vehicle]\nmass_kg = 1e999\n");
        assert_eq!(p.key, "vehicle.mass_kg");
        assert_eq!(
            p.message,
            "floating-point number overflowed; allowed: a number, 50..=5000 kg"
        );
        let p = problem_of("[powertrain]\ngear_ratios = [3, # first\n \"]\", 2,\n 1e999]\n");
        assert_eq!(p.key, "powertrain.gear_ratios");
        assert_eq!(p.location, Location::At { line: 4, col: 2 });
    }

    #[test]
    fn a_decimal_comma_is_pointed_out() {
        let p = problem_of("[vehicle]\nwheelbase_m = 1,53  # m\n");
        assert_eq!(p.key, "vehicle.wheelbase_m");
        assert_eq!(
            p.message,
            "\"1,53\" is not a number; use a decimal point: 1.53; allowed: a number, 0.5..=5 m"
        );
    }

    #[test]
    fn strings_and_headers_are_followed() {
        let p = problem_of("[meta]\nnotes = \"\"\"\n[vehicle]\nx = 1\n\"\"\"\nname = \"a\n");
        assert_eq!(p.key, "meta.name");
        let p = problem_of("[tyres.\"front\"\nsimple_b = 1\n");
        assert_eq!(p.key, "tyres.front");
        let p = problem_of("= 1\n");
        assert_eq!(p.key, "toml");
    }
}
