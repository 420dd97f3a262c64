//! How a setup file's text is laid out beyond its TOML: the line ending and a byte-order
//! mark. A save writes them back as they were, so a file edited on Windows stays a Windows
//! file and `git diff` shows only the values that changed.

/// The line ending and byte-order mark of a file's text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TextForm {
    /// Lines end in CR LF (the first line break decides).
    pub crlf: bool,
    /// The text starts with a UTF-8 byte-order mark.
    pub bom: bool,
}

const BOM: char = '\u{feff}';

impl TextForm {
    /// The form of `text` as read from disk.
    pub fn of(text: &str) -> TextForm {
        TextForm {
            crlf: text.find('\n').is_some_and(|i| text[..i].ends_with('\r')),
            bom: text.starts_with(BOM),
        }
    }

    /// `text` (as the TOML writer makes it: LF, no mark) in this form.
    pub fn apply(self, text: String) -> String {
        let text = match text.strip_prefix(BOM) {
            Some(rest) => rest.to_string(),
            None => text,
        };
        let text = if self.crlf {
            text.replace("\r\n", "\n").replace('\n', "\r\n")
        } else {
            text
        };
        if self.bom {
            format!("{BOM}{text}")
        } else {
            text
        }
    }
}
