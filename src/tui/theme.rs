//! Colours and symbols: colour unless NO_COLOR is set, Unicode unless `--ascii`.

use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::border;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Theme {
    pub color: bool,
    pub ascii: bool,
}

const ASCII_BORDER: border::Set<'static> = border::Set {
    top_left: "+",
    top_right: "+",
    bottom_left: "+",
    bottom_right: "+",
    vertical_left: "|",
    vertical_right: "|",
    horizontal_top: "-",
    horizontal_bottom: "-",
};

impl Theme {
    /// The levels of [`Theme::ramp`].
    pub const RAMP: usize = 5;

    /// Colour follows the NO_COLOR convention (<https://no-color.org>): set and not empty means none.
    pub fn from_env(ascii: bool) -> Theme {
        let no_color = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
        Theme {
            color: !no_color,
            ascii,
        }
    }

    fn fg(&self, color: Color) -> Style {
        if self.color {
            Style::new().fg(color)
        } else {
            Style::new()
        }
    }

    pub fn title(&self) -> Style {
        self.fg(Color::Cyan).add_modifier(Modifier::BOLD)
    }

    pub fn section(&self) -> Style {
        self.fg(Color::Yellow).add_modifier(Modifier::BOLD)
    }

    pub fn dim(&self) -> Style {
        if self.color {
            Style::new().fg(Color::DarkGray)
        } else {
            Style::new()
        }
    }

    pub fn error(&self) -> Style {
        self.fg(Color::Red).add_modifier(Modifier::BOLD)
    }

    pub fn changed(&self) -> Style {
        self.fg(Color::Magenta)
    }

    /// A difference from the baseline that is an improvement.
    pub fn better(&self) -> Style {
        self.fg(Color::Green)
    }

    /// A difference from the baseline that makes the figure worse.
    pub fn worse(&self) -> Style {
        self.fg(Color::Red)
    }

    /// The style of the `i`-th curve of a chart.
    pub fn series(&self, i: usize) -> Style {
        const COLORS: [Color; 4] = [Color::Cyan, Color::Yellow, Color::Magenta, Color::Green];
        self.fg(COLORS[i % COLORS.len()])
    }

    /// The style of the `i`-th of up to five categories told apart by colour alone (what
    /// limits a lap point), none of them the ramp's blue.
    pub fn category(&self, i: usize) -> Style {
        const COLORS: [Color; 5] = [
            Color::Cyan,
            Color::Green,
            Color::Magenta,
            Color::Red,
            Color::Yellow,
        ];
        self.fg(COLORS[i % COLORS.len()])
    }

    /// The style of level `i` of a ramp of [`Theme::RAMP`] levels, slow (blue) to fast (red).
    pub fn ramp(&self, i: usize) -> Style {
        const COLORS: [Color; Theme::RAMP] = [
            Color::Blue,
            Color::Cyan,
            Color::Green,
            Color::Yellow,
            Color::Red,
        ];
        self.fg(COLORS[i.min(Theme::RAMP - 1)])
    }

    /// The selected row: reversed, so it shows without colour too.
    pub fn selected(&self) -> Style {
        Style::new().add_modifier(Modifier::REVERSED)
    }

    pub fn border(&self) -> border::Set<'static> {
        if self.ascii {
            ASCII_BORDER
        } else {
            border::ROUNDED
        }
    }

    /// The text cursor drawn at the end of a typed value.
    pub fn cursor(&self) -> &'static str {
        if self.ascii { "_" } else { "▏" }
    }

    pub fn ellipsis(&self) -> &'static str {
        if self.ascii { "~" } else { "…" }
    }
}
