//! The mode machine: what each action does in the mode the keys are in.

use std::path::PathBuf;

use super::{Action, App, Mode, Purpose};
use crate::setup::{Field, Kind, Value, fields};
use crate::tui::screens::sweep::SweepScreen;
use crate::tui::screens::{Fields, ViewAction};
use crate::tui::ui::help;

impl App {
    pub fn update(&mut self, action: Action) {
        self.act(action);
        self.ask_sweep();
    }

    fn act(&mut self, action: Action) {
        match self.mode.clone() {
            Mode::Browse => self.browse(action),
            Mode::Editing { buffer, .. } => self.edit(action, buffer),
            Mode::Prompt {
                purpose, buffer, ..
            } => self.prompt(action, purpose, buffer),
            Mode::ConfirmQuit => match action {
                Action::Yes => self.quit = true,
                Action::No | Action::Cancel => self.mode = Mode::Browse,
                _ => {}
            },
            Mode::ConfirmOverwrite { target } => match action {
                Action::Yes => {
                    self.mode = Mode::Browse;
                    self.save(target, true);
                }
                Action::Reload if target.is_none() => {
                    self.mode = Mode::Browse;
                    self.reload();
                }
                Action::No | Action::Cancel => {
                    self.mode = Mode::Browse;
                    self.info("not saved");
                }
                _ => {}
            },
            Mode::Help { scroll } => match action {
                Action::Scroll(n) => {
                    let last = help::last_scroll(self) as i64;
                    let scroll = (scroll as i64).saturating_add(n as i64).clamp(0, last);
                    self.mode = Mode::Help {
                        scroll: scroll as usize,
                    };
                }
                Action::Cancel => self.mode = Mode::Browse,
                _ => {}
            },
        }
    }

    /// Text pasted at once (the terminal's bracketed paste). It goes into the value or file
    /// name being typed, as if typed, except that it never presses a key: a value is one line,
    /// so a paste of several lines is refused whole (one trailing line break, as copied with a
    /// line, is dropped) and control characters are left out.
    pub fn paste(&mut self, text: &str) {
        let (buffer, error) = match &mut self.mode {
            Mode::Editing { buffer, error } | Mode::Prompt { buffer, error, .. } => (buffer, error),
            _ => {
                self.info("to paste a value, press Enter to edit the field first");
                return;
            }
        };
        let line = text
            .strip_suffix('\n')
            .map(|t| t.strip_suffix('\r').unwrap_or(t))
            .unwrap_or(text);
        if line.contains(['\n', '\r']) {
            *error = Some("a paste of several lines is not taken: a value is one line".into());
            return;
        }
        buffer.extend(line.chars().filter(|c| !c.is_control()));
        *error = None;
    }

    fn browse(&mut self, action: Action) {
        match action {
            Action::Move(n) => self.move_selection(n),
            Action::Nudge { .. } | Action::StartEdit if !self.shows_selected() => {}
            Action::Nudge { steps, coarse } => self.nudge(steps, coarse),
            Action::StartEdit => {
                let buffer = match self.field().value(&self.setup) {
                    Value::Absent => String::new(),
                    v => v.display(),
                };
                self.mode = Mode::Editing {
                    buffer,
                    error: None,
                };
            }
            Action::Undo => self.step_history(true),
            Action::Redo => self.step_history(false),
            Action::Save => self.save(None, false),
            Action::SaveAs => self.start_prompt(Purpose::SaveAs),
            Action::Export => self.start_prompt(Purpose::Export),
            Action::Tab(step) => {
                let n = self.screens.len() as i32;
                self.show((self.current as i32 + step).rem_euclid(n) as usize);
            }
            Action::GoToScreen(i) if i < self.screens.len() => self.show(i),
            Action::GoToScreen(i) => self.error(format!("there is no screen {}", i + 1)),
            Action::View(ViewAction::PinField) => self.pin_sweep_field(),
            Action::View(view) => self.screens[self.current].act(view, &self.setup),
            Action::Apply(found) => self.apply_found(found),
            Action::PinBaseline => self.pin_baseline(),
            Action::ClearBaseline => self.clear_baseline(),
            Action::Help => self.mode = Mode::Help { scroll: 0 },
            Action::Quit if self.is_dirty() => self.mode = Mode::ConfirmQuit,
            Action::Quit => self.quit = true,
            _ => {}
        }
    }

    /// The selected field becomes the Sweep map's rows (the field selected next goes across).
    fn pin_sweep_field(&mut self) {
        let key = self.field().key;
        if let Some(sweep) = self.view_mut::<SweepScreen>() {
            sweep.pinned = Some(key);
        }
        self.info(format!("{key}: the map's rows; ↑/↓ the field across"));
    }

    /// Whether the screen shown shows the selected field: the field keys change only what
    /// can be seen.
    fn shows_selected(&self) -> bool {
        self.screen().fields().shows(self.field().key)
    }

    /// Moves the field cursor: through every field, or through the screen's compact editor.
    fn move_selection(&mut self, n: i32) {
        let editor = match self.screen().fields() {
            Fields::All => {
                let last = fields().len() as i64 - 1;
                self.selected = (self.selected as i64 + n as i64).clamp(0, last) as usize;
                return;
            }
            Fields::These(inputs) => inputs,
            Fields::None => return,
        };
        let at = editor
            .iter()
            .position(|i| i.key == self.field().key)
            .unwrap_or(0) as i64;
        let next = (at + n as i64).clamp(0, editor.len() as i64 - 1) as usize;
        self.select(editor[next].key);
    }

    fn select(&mut self, key: &str) {
        if let Some(i) = fields().iter().position(|f| f.key == key) {
            self.selected = i;
        }
    }

    /// Switches to screen `index`; a screen with an editor starts on its first field unless
    /// the selected field is one of its own.
    fn show(&mut self, index: usize) {
        self.current = index;
        if let Fields::These(editor) = self.screen().fields()
            && let Some(first) = editor.first()
            && !editor.iter().any(|i| i.key == self.field().key)
        {
            self.select(first.key);
        }
    }

    fn nudge(&mut self, steps: i32, coarse: bool) {
        let f = self.field();
        match f.nudged(&self.setup, steps as f64, coarse) {
            Some(v) if v == f.value(&self.setup) => self.info(format!("{} is at its limit", f.key)),
            Some(v) => self.apply(f, v),
            None => {
                let why = match f.kind {
                    Kind::OptionalReal { .. } => "is not set",
                    _ => "is not nudged",
                };
                self.info(format!("{} {why}; press Enter to type a value", f.key));
            }
        }
    }

    fn edit(&mut self, action: Action, mut buffer: String) {
        match action {
            Action::Submit => {
                let f = self.field();
                match f.parse(&buffer) {
                    Ok(v) => {
                        self.mode = Mode::Browse;
                        if let Some(literal) = f.literal(&buffer) {
                            self.file.typed.insert(f.key, literal);
                        }
                        if v != f.value(&self.setup) {
                            self.apply(f, v);
                        }
                    }
                    Err(e) => {
                        self.mode = Mode::Editing {
                            buffer,
                            error: Some(e),
                        }
                    }
                }
            }
            Action::Cancel => self.mode = Mode::Browse,
            _ => {
                if type_into(&mut buffer, action) {
                    self.mode = Mode::Editing {
                        buffer,
                        error: None,
                    };
                }
            }
        }
    }

    fn prompt(&mut self, action: Action, purpose: Purpose, mut buffer: String) {
        match action {
            Action::Submit if buffer.trim().is_empty() => {
                self.mode = Mode::Prompt {
                    purpose,
                    buffer,
                    error: Some("type a name first".into()),
                };
            }
            Action::Submit => {
                self.mode = Mode::Browse;
                let path = PathBuf::from(buffer.trim());
                match purpose {
                    Purpose::SaveAs => self.save(Some(path), false),
                    Purpose::Export => self.export(&path),
                }
            }
            Action::Cancel => self.mode = Mode::Browse,
            _ => {
                if type_into(&mut buffer, action) {
                    self.mode = Mode::Prompt {
                        purpose,
                        buffer,
                        error: None,
                    };
                }
            }
        }
    }

    /// Applies an edit as one undo step and re-solves.
    fn apply(&mut self, f: &Field, value: Value) {
        self.apply_all(&[(f, value)]);
    }

    /// Applies edits together as one undo step and re-solves; false when they change nothing.
    pub(super) fn apply_all(&mut self, edits: &[(&Field, Value)]) -> bool {
        let before = self.setup.clone();
        for (f, value) in edits {
            f.apply(&mut self.setup, value.clone());
        }
        if self.setup == before {
            return false;
        }
        self.history.record(before);
        self.status = None;
        self.resolve();
        true
    }
}

/// Applies a typing action to a buffer; false for actions that are not typing.
fn type_into(buffer: &mut String, action: Action) -> bool {
    match action {
        Action::Input(c) => buffer.push(c),
        Action::Backspace => {
            buffer.pop();
        }
        Action::Clear => buffer.clear(),
        _ => return false,
    }
    true
}
