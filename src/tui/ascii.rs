//! `--ascii` means ASCII in every cell: a drawn frame's non-ASCII glyphs spelt in ASCII.
//!
//! The screens draw with the project's own symbols (`ζ`, `N·s/m`, `m/s²`, `▲`, arrows); the
//! theme already swaps borders, chart markers and the ellipsis. What is left is spelt out here,
//! once, after the whole frame is drawn, so that no screen (nor one added later) can miss a
//! glyph: `ζ` becomes `zeta`, `²` `^2`, `·` `*`. A spelling longer than its glyph takes the room
//! from the spaces after it on its row (a run of spaces keeps one; on a border, from its run of
//! dashes), so columns stay apart; what
//! still does not fit before the row's next border or its end is cut, marked `~`.

use ratatui::buffer::{Buffer, Cell};
use ratatui::layout::Rect;

/// The ASCII spelling of a glyph; `?` for one with none.
pub fn spelling(glyph: char) -> &'static str {
    match glyph {
        'α' => "alpha",
        'β' => "beta",
        'γ' => "gamma",
        'δ' => "delta",
        'ε' => "eps",
        'ζ' => "zeta",
        'η' => "eta",
        'θ' => "theta",
        'κ' => "kappa",
        'λ' => "lambda",
        'μ' | 'µ' => "mu",
        'ξ' => "xi",
        'π' => "pi",
        'ρ' => "rho",
        'σ' => "sigma",
        'τ' => "tau",
        'φ' => "phi",
        'ψ' => "psi",
        'ω' => "omega",
        'Γ' => "Gamma",
        'Δ' => "d",
        'Σ' => "sum",
        'Φ' => "Phi",
        'Ω' => "Omega",
        '²' => "^2",
        '³' => "^3",
        '¹' => "^1",
        '⁴' => "^4",
        '°' => "deg",
        '±' => "+/-",
        '√' => "sqrt",
        '≤' => "<=",
        '≥' => ">=",
        '≈' => "~=",
        '≠' => "!=",
        '∞' => "inf",
        '…' => "...",
        '§' => "S",
        'ₓ' => "x",
        'ᵧ' => "y",
        '·' | '×' => "*",
        '–' | '−' | '─' | '━' => "-",
        '│' | '┃' | '▏' => "|",
        '┊' | '⋮' => ":",
        '╭' | '╮' | '╰' | '╯' | '┌' | '┐' | '└' | '┘' | '┼' | '├' | '┤' | '┬' | '┴' => {
            "+"
        }
        '╲' => "\\",
        '╱' => "/",
        '▲' | '↑' => "^",
        '▼' | '↓' => "v",
        '←' => "<",
        '→' | '▸' => ">",
        '•' => "o",
        '█' | '▓' | '▒' | '░' => "#",
        // A Braille dot pattern (a chart the theme did not turn into ASCII marks).
        '\u{2801}'..='\u{28ff}' => ".",
        '\u{2800}' => " ",
        _ => "?",
    }
}

/// Spells every non-ASCII glyph of `area` in ASCII, row by row.
pub fn asciify(buffer: &mut Buffer, area: Rect) {
    for y in area.top()..area.bottom() {
        let row: Vec<Cell> = (area.left()..area.right())
            .map(|x| buffer[(x, y)].clone())
            .collect();
        for (x, cell) in (area.left()..).zip(spelt_row(&row)) {
            buffer[(x, y)] = cell;
        }
    }
}

/// One row spelt in ASCII, as wide as it came.
fn spelt_row(row: &[Cell]) -> Vec<Cell> {
    let mut out: Vec<Cell> = Vec::with_capacity(row.len());
    // Characters written beyond the glyphs they stand for, still to be taken from spaces.
    let mut debt = 0usize;
    for cell in row {
        let symbol = cell.symbol();
        let spelt: String = if symbol.is_ascii() {
            symbol.to_string()
        } else {
            symbol.chars().map(spelling).collect()
        };
        let mut chars = spelt.chars();
        let Some(first) = chars.next() else {
            out.push(cell.clone());
            continue;
        };
        let is_filler = first == ' ' || first == '-';
        if debt > 0 && is_filler && out.last().is_some_and(|c| c.symbol().starts_with(first)) {
            debt -= 1;
            continue;
        }
        if debt > 0 && (first == '|' || first == '+') {
            cut(&mut out, debt);
            debt = 0;
        }
        out.push(with_symbol(cell, first));
        // A spelling longer than its glyph: one more cell per extra character.
        for c in chars {
            out.push(with_symbol(cell, c));
            debt += 1;
        }
    }
    if debt > 0 {
        cut(&mut out, debt);
    }
    out.truncate(row.len());
    out
}

/// Takes the last `n` cells off `out`, marking the cut with `~`.
fn cut(out: &mut Vec<Cell>, n: usize) {
    out.truncate(out.len().saturating_sub(n));
    if let Some(last) = out.last_mut() {
        last.set_symbol("~");
    }
}

fn with_symbol(cell: &Cell, c: char) -> Cell {
    let mut cell = cell.clone();
    cell.set_char(c);
    cell
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spelt(text: &str) -> String {
        let row: Vec<Cell> = text
            .chars()
            .map(|c| {
                let mut cell = Cell::default();
                cell.set_char(c);
                cell
            })
            .collect();
        spelt_row(&row).iter().map(Cell::symbol).collect()
    }

    #[test]
    fn a_longer_spelling_takes_its_room_from_the_spaces_after_it() {
        assert_eq!(spelt("ζ max    1.0|"), "zeta max 1.0|");
        assert_eq!(spelt("N·s/m  m/s²  |"), "N*s/m  m/s^2 |");
        assert_eq!(spelt("╭ ζ ────╮"), "+ zeta -+");
    }

    #[test]
    fn what_does_not_fit_before_a_border_is_cut_and_marked() {
        assert_eq!(spelt("|ζζ|x"), "|z~|x");
        assert_eq!(spelt("ab ζ"), "ab ~");
    }

    #[test]
    fn every_cell_is_ascii_and_the_row_keeps_its_width() {
        let text = "╭─ α β γ ▲▼ ←→ ⣿ 漢 ─╮";
        let out = spelt(text);
        assert!(out.is_ascii(), "{out}");
        assert_eq!(out.chars().count(), text.chars().count());
    }
}
