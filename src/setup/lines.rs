//! Places in a text: byte offset to line and column, without rescanning the text for each
//! place (a file with thousands of problems must not take quadratic time).

/// The start of every line of a text.
pub struct LineIndex<'a> {
    text: &'a str,
    /// Byte offset of each line's first byte; the first is 0.
    starts: Vec<usize>,
}

impl<'a> LineIndex<'a> {
    pub fn new(text: &'a str) -> LineIndex<'a> {
        let starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        LineIndex { text, starts }
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let mut offset = offset.min(self.text.len());
        while !self.text.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = self.starts.partition_point(|&s| s <= offset);
        let before = &self.text[self.starts[line - 1]..offset];
        let col = if before.is_ascii() {
            before.len()
        } else {
            before.chars().count()
        };
        (line, col + 1)
    }

    /// The end of the text.
    pub fn end(&self) -> (usize, usize) {
        self.line_col(self.text.len())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_column_are_one_based() {
        let lines = LineIndex::new("a = 1\nbb = 2\n");
        assert_eq!(lines.line_col(0), (1, 1));
        assert_eq!(lines.line_col(6), (2, 1));
        assert_eq!(lines.line_col(11), (2, 6));
        assert_eq!(lines.end(), (3, 1));
    }

    #[test]
    fn columns_count_characters() {
        let lines = LineIndex::new("x\nµµ = 1\n");
        assert_eq!(lines.line_col(2 + 4), (2, 3));
        assert_eq!(lines.line_col(3), (2, 1), "inside a character: its start");
    }
}
