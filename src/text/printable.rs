//! User text (setup names, notes, paths, quoted values) made safe to print on a terminal.

use std::borrow::Cow;
use std::fmt::Write as _;

/// `s` with every control character other than `\n` and `\t` written as a Rust-style escape
/// (`\u{1b}`), so that text from a file cannot move the cursor, retitle the window or clear
/// the screen. Text without such characters is returned as it is.
pub fn printable(s: &str) -> Cow<'_, str> {
    if !s.chars().any(needs_escape) {
        return Cow::Borrowed(s);
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        if needs_escape(c) {
            let _ = write!(out, "\\u{{{:x}}}", u32::from(c));
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

fn needs_escape(c: char) -> bool {
    c.is_control() && c != '\n' && c != '\t'
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escape_sequences_are_written_out() {
        assert_eq!(printable("\u{1b}]0;TITLE\u{7}"), "\\u{1b}]0;TITLE\\u{7}");
        assert_eq!(printable("\u{1b}[2J"), "\\u{1b}[2J");
        assert_eq!(printable("a\rb\u{7f}\u{9b}"), "a\\u{d}b\\u{7f}\\u{9b}");
    }

    #[test]
    fn ordinary_text_is_borrowed_unchanged() {
        let text = "FS EV, 4 hub motors\n\tµ = 1.6 · 44 %";
        assert!(matches!(printable(text), Cow::Borrowed(t) if t == text));
    }
}
