//! Undo and redo: the setups before each edit, the oldest dropped past [`UNDO_LIMIT`].

use std::collections::VecDeque;

use super::App;
use crate::setup::Setup;

/// Edits kept for undo; a long session drops its oldest steps rather than grow without end.
pub const UNDO_LIMIT: usize = 1000;

/// The setups to go back to (newest last) and forward to again (newest last). Together they
/// never hold more than the limit: an edit clears the redo side, undo and redo move one setup
/// from one side to the other.
#[derive(Debug, Clone)]
pub struct History {
    undo: VecDeque<Setup>,
    redo: Vec<Setup>,
    limit: usize,
}

impl Default for History {
    fn default() -> Self {
        History::with_limit(UNDO_LIMIT)
    }
}

impl History {
    pub fn with_limit(limit: usize) -> History {
        History {
            undo: VecDeque::new(),
            redo: Vec::new(),
            limit,
        }
    }

    /// Records the setup as it was before an edit (or a reload) as one undo step; what could
    /// be redone is gone.
    pub fn record(&mut self, before: Setup) {
        self.undo.push_back(before);
        if self.undo.len() > self.limit {
            self.undo.pop_front();
        }
        self.redo.clear();
    }

    /// Puts the previous setup in `current`, keeping `current` for redo; false when there is
    /// nothing to undo.
    pub fn undo(&mut self, current: &mut Setup) -> bool {
        match self.undo.pop_back() {
            Some(setup) => {
                self.redo.push(std::mem::replace(current, setup));
                true
            }
            None => false,
        }
    }

    /// Puts the setup last undone in `current`, keeping `current` for undo; false when there
    /// is nothing to redo.
    pub fn redo(&mut self, current: &mut Setup) -> bool {
        match self.redo.pop() {
            Some(setup) => {
                self.undo.push_back(std::mem::replace(current, setup));
                true
            }
            None => false,
        }
    }

    /// Every setup kept, for changes that must reach the whole history (save-as rebasing
    /// relative paths onto the new folder).
    pub fn setups_mut(&mut self) -> impl Iterator<Item = &mut Setup> {
        self.undo.iter_mut().chain(self.redo.iter_mut())
    }
}

impl App {
    /// Undo (`back`) or redo, with a word in the status line either way.
    pub(super) fn step_history(&mut self, back: bool) {
        let moved = if back {
            self.history.undo(&mut self.setup)
        } else {
            self.history.redo(&mut self.setup)
        };
        match (moved, back) {
            (true, true) => self.info("undone"),
            (true, false) => self.info("redone"),
            (false, true) => self.info("nothing to undo"),
            (false, false) => self.info("nothing to redo"),
        }
        if moved {
            self.resolve();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::History;
    use crate::setup::Setup;

    fn with_mass(mass_kg: f64) -> Setup {
        let mut setup = crate::setup::builtin(&[]).unwrap().setup;
        setup.vehicle.mass_kg = mass_kg;
        setup
    }

    #[test]
    fn the_oldest_step_is_dropped_past_the_limit_and_an_edit_clears_redo() {
        let mut history = History::with_limit(2);
        for mass in [1.0, 2.0, 3.0] {
            history.record(with_mass(mass));
        }
        let mut current = with_mass(4.0);
        assert!(history.undo(&mut current));
        assert_eq!(current.vehicle.mass_kg, 3.0);
        assert!(history.undo(&mut current));
        assert_eq!(current.vehicle.mass_kg, 2.0);
        assert!(!history.undo(&mut current), "1.0 went past the limit");
        assert!(history.redo(&mut current));
        assert_eq!(current.vehicle.mass_kg, 3.0);
        history.record(with_mass(5.0));
        assert!(!history.redo(&mut current));
    }
}
