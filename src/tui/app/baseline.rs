//! The baseline the setup is compared against: loaded with `--baseline` or pinned with a key.
//! It is solved once, on a worker of its own (an edit of the setup never re-solves it), and
//! its headline figures are compared with the setup's each time either side's results come:
//! a first wave, or a second-wave part (the laps hold the lap and events figures).

use serde_json::Value as Json;

use super::App;
use crate::compare::{self, Figure, changed_keys};
use crate::report::headline_json;
use crate::setup::Setup;
use crate::solve::{Focus, Results};
use crate::table::Table;

/// The setup compared against, its results once solved and every headline figure of both.
pub struct Baseline {
    /// What the status line calls it: a file's path, `git:REV`, `the pinned setup`.
    pub label: String,
    pub setup: Setup,
    /// Its results: `None` until the first wave is solved, then with the parts of the second
    /// wave as they come.
    pub results: Option<Results>,
    /// The report objects its headline figures are read from, as of its latest part.
    report: Option<Json>,
    /// Every headline figure, the baseline's value as `base`, the setup's shown as `other`.
    figures: Vec<Figure>,
    /// The setup's results the figures were compared with: their generation and how many
    /// parts were still to come (a part that comes may hold headline figures).
    compared: Option<(u64, usize)>,
    /// A part of either side's is still being solved: a figure missing now may yet come.
    pending: bool,
}

impl Baseline {
    /// The figure at a headline path ([`crate::headline::HEADLINES`]); `None` for any other
    /// path.
    pub fn figure(&self, path: &str) -> Option<&Figure> {
        self.figures.iter().find(|f| f.headline.path == path)
    }

    /// Its table `id`, once solved (a second-wave part's once that part is).
    pub fn table(&self, id: &str) -> Option<&Table> {
        self.results
            .as_ref()?
            .tables()
            .into_iter()
            .find(|t| t.id == id)
    }

    /// Its first wave is still being solved: there is nothing to compare yet.
    pub fn is_solving(&self) -> bool {
        self.results.is_none()
    }

    /// Some of it is still being solved: its first wave or a second-wave part.
    pub fn is_partial(&self) -> bool {
        self.results.as_ref().is_none_or(|r| !r.is_whole())
    }

    /// A figure missing on either side may still come: a part of the baseline's or of the
    /// setup's results is being solved.
    pub fn is_pending(&self) -> bool {
        self.pending
    }
}

impl App {
    /// Starts with `baseline` (from `--baseline`), solved like the setup: on the worker once
    /// [`App::with_worker`] has started one, else here at once.
    pub fn with_baseline(mut self, baseline: Option<crate::baseline::Baseline>) -> App {
        if let Some(b) = baseline {
            self.set_baseline(b.label, b.setup, None);
        }
        self
    }

    /// The baseline, if there is one.
    pub fn baseline(&self) -> Option<&Baseline> {
        self.baseline.as_ref()
    }

    /// A headline figure of the baseline and of the results shown, where there is a baseline
    /// with results.
    pub fn against(&self, path: &str) -> Option<&Figure> {
        self.baseline.as_ref()?.figure(path)
    }

    /// The setup as it is now becomes the baseline. Its results are the ones shown when they
    /// are whole and current (nothing is solved again); otherwise it is solved on its own.
    pub(super) fn pin_baseline(&mut self) {
        if !self.problems.is_empty() {
            self.error(format!(
                "nothing to pin: the setup breaks {} rule(s), listed on the Setup screen",
                self.problems.len()
            ));
            return;
        }
        let results = self
            .results
            .clone()
            .filter(|r| r.is_whole() && !self.is_waiting());
        let edits = changed_keys(&self.file.setup, &self.setup).len();
        let state = match edits {
            0 => format!("{} as saved", self.file.display_name()),
            n => format!("the setup with {n} unsaved change(s)"),
        };
        self.set_baseline("the pinned setup".into(), self.setup.clone(), results);
        self.info(format!("baseline pinned: {state}; B clears it"));
    }

    /// No baseline any more (the key is offered only while there is one).
    pub(super) fn clear_baseline(&mut self) {
        self.baseline = None;
        self.baseline_engine.forget();
        self.info("baseline cleared");
    }

    /// Makes `setup` the baseline, with its `results` when they are known, else solving it.
    fn set_baseline(&mut self, label: String, setup: Setup, results: Option<Results>) {
        self.baseline = Some(Baseline {
            label,
            setup,
            results: None,
            report: None,
            figures: Vec::new(),
            compared: None,
            pending: true,
        });
        match results {
            Some(results) => {
                self.baseline_engine.forget();
                self.accept_baseline(results);
            }
            None => {
                let setup = self.baseline.as_ref().map(|b| b.setup.clone());
                if let Some(solved) = setup.and_then(|s| self.baseline_engine.solve(&s, Focus::ALL))
                {
                    self.accept_baseline(solved.0);
                }
            }
        }
    }

    /// Takes the baseline worker's latest answer, if one has come; true when it did.
    pub(super) fn receive_baseline(&mut self) -> bool {
        match self.baseline_engine.receive() {
            Some((results, _)) if self.baseline.is_some() => {
                self.accept_baseline(results);
                true
            }
            _ => false,
        }
    }

    fn accept_baseline(&mut self, results: Results) {
        if let Some(b) = &mut self.baseline {
            b.report = Some(headline_json(&results));
            b.compared = None;
            b.results = Some(results);
        }
        self.compare_with_baseline();
    }

    /// Compares the results shown with the baseline's, figure by figure (after either has
    /// changed).
    pub(super) fn compare_with_baseline(&mut self) {
        let Some(b) = &mut self.baseline else {
            return;
        };
        let (Some(base), Some(results)) = (&b.report, &self.results) else {
            b.figures.clear();
            b.compared = None;
            return;
        };
        let now = (results.generation, results.solving.len());
        if b.compared != Some(now) {
            b.figures = compare::figures(base, &headline_json(results));
            b.compared = Some(now);
        }
        b.pending = b.is_partial() || !results.is_whole();
    }
}
