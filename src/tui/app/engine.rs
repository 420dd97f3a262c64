//! Where solves run: on this thread (tests, benchmarks: both waves at once) or on a worker
//! (the workbench: the first wave, then each second-wave part), and which request's answers
//! the screen waits for.

use std::time::{Duration, Instant};

use super::App;
use crate::setup::{Setup, files, rules};
use crate::solve::{Focus, Results, Solver};
use crate::tui::worker::Worker;

/// One solve's results and how long it took.
pub type Solved = (Results, Duration);

enum Place {
    Inline(Box<Solver>),
    Worker(Worker),
}

/// The solver and the last request sent to it.
pub struct Engine {
    place: Place,
    /// The number of the last solve asked for, whether its first answer is still to come, and
    /// whether its last (whole) one is.
    requested: u64,
    solving: bool,
    waiting: bool,
    /// How long the last request's first answer (what the shown screen reads) took, when the
    /// worker sent it ahead of the rest.
    first_took: Option<Duration>,
}

impl Default for Engine {
    fn default() -> Self {
        Engine {
            place: Place::Inline(Box::default()),
            requested: 0,
            solving: false,
            waiting: false,
            first_took: None,
        }
    }
}

impl Engine {
    /// Later solves go to a worker thread, so drawing never waits for one; it takes over this
    /// thread's solver, warm with what was solved here.
    pub fn start_worker(&mut self) {
        let solver = match std::mem::replace(&mut self.place, Place::Inline(Box::default())) {
            Place::Inline(solver) => solver,
            Place::Worker(_) => Box::default(),
        };
        self.place = Place::Worker(Worker::start(solver));
    }

    pub fn is_solving(&self) -> bool {
        self.solving
    }

    /// Asks for `setup`'s results: solved here at once and whole (`Some`), or sent to the
    /// worker, which answers what `focus` names first (`None`: they come through
    /// [`Engine::receive`]).
    pub fn solve(&mut self, setup: &Setup, focus: Focus) -> Option<Solved> {
        self.requested += 1;
        if let Place::Worker(worker) = &self.place
            && worker.request(self.requested, setup.clone(), focus)
        {
            self.solving = true;
            self.waiting = true;
            return None;
        }
        Some(self.solve_inline(setup))
    }

    /// An answer is still to come: the last request's first (`is_solving`) or a second-wave
    /// part of it.
    pub fn is_waiting(&self) -> bool {
        self.waiting
    }

    /// How long the last request's first answer took, when the rest came after it.
    pub fn first_took(&self) -> Option<Duration> {
        self.first_took
    }

    /// No answer is waited for any more (the setup breaks a rule, so it is not solved).
    pub fn forget(&mut self) {
        self.solving = false;
        self.waiting = false;
    }

    /// The worker's latest answer to the last request, if one has come.
    pub fn receive(&mut self) -> Option<Solved> {
        let Place::Worker(worker) = &self.place else {
            return None;
        };
        let answer = self
            .waiting
            .then(|| worker.answer(self.requested))
            .flatten()?;
        if self.solving {
            self.first_took = (!answer.is_whole()).then_some(answer.took);
        }
        self.solving = false;
        self.waiting = !answer.is_whole();
        Some((answer.results, answer.took))
    }

    /// Waits for the last request's whole answer (export needs every part); solves here
    /// should the worker have stopped. `None` when nothing is waited for.
    pub fn settle(&mut self, setup: &Setup) -> Option<Solved> {
        let Place::Worker(worker) = &self.place else {
            return None;
        };
        if !self.waiting {
            return None;
        }
        if self.solving {
            self.first_took = None;
        }
        let solved = match worker.wait(self.requested) {
            Some(answer) => (answer.results, answer.took),
            None => self.solve_inline(setup),
        };
        self.solving = false;
        self.waiting = false;
        Some(solved)
    }

    /// Solves on this thread; also the fallback should the worker have stopped.
    fn solve_inline(&mut self, setup: &Setup) -> Solved {
        self.solving = false;
        self.waiting = false;
        self.first_took = None;
        let start = Instant::now();
        let results = match &mut self.place {
            Place::Inline(solver) => solver.solve(setup),
            Place::Worker(_) => {
                let mut solver = Box::<Solver>::default();
                let results = solver.solve(setup);
                self.place = Place::Inline(solver);
                results
            }
        };
        (results, start.elapsed())
    }
}

impl App {
    /// The workbench's way: later solves run on a worker thread, so drawing never waits for
    /// one. (The first solve, in [`App::new`], ran here: the first frame has results.)
    pub fn with_worker(mut self) -> App {
        self.engine.start_worker();
        self.baseline_engine.start_worker();
        self.sweeper.start_worker();
        self
    }

    /// What the shown screen reads of the results, its baseline line's figures among them.
    pub fn focus(&self) -> Focus {
        self.screen().focus(self.baseline().is_some())
    }

    /// How long the shown screen's figures took to come, when the other parts came after them
    /// (`last_solve` is then the latest answer's time).
    pub fn first_answer_took(&self) -> Option<Duration> {
        self.engine.first_took()
    }

    /// A solve was asked for and the results the shown screen reads have not come yet (the
    /// first answer, or, after a screen change, the other screens' analyses).
    pub fn is_solving(&self) -> bool {
        self.engine.is_solving()
            || self
                .results
                .as_ref()
                .is_some_and(|r| !r.current.covers(self.focus().needs))
    }

    /// An answer to the last request is still to come (its first wave or a second-wave part),
    /// for the setup or for the baseline.
    pub fn is_waiting(&self) -> bool {
        self.engine.is_waiting() || self.baseline_engine.is_waiting()
    }

    /// Takes the workers' latest answers to the last requests, the setup's and the
    /// baseline's, if any have come; true when one did.
    pub fn receive(&mut self) -> bool {
        let setup = match self.engine.receive() {
            Some(solved) => {
                self.accept(solved);
                true
            }
            None => false,
        };
        let sweep = self.sweeper.receive();
        self.receive_baseline() || setup || sweep
    }

    /// Waits for the last request's results (export needs the current ones).
    pub(super) fn settle(&mut self) {
        if let Some(solved) = self.engine.settle(&self.solvable()) {
            self.accept(solved);
        }
    }

    /// Checks the rules between keys and, when they hold, solves. When only ride-only rules
    /// are broken (say `road = "profile"` without a file yet), the other analyses are solved
    /// with the last ride inputs that held, and the Ride screen alone shows the problems.
    pub(super) fn resolve(&mut self) {
        let base_dir = self.file.base_dir();
        let broken = rules::broken_rules(&self.setup);
        let files = files::attach(&mut self.setup, &base_dir);
        let ride_only = broken.iter().all(rules::BrokenRule::stops_ride_only)
            && files.iter().all(|(key, _)| rules::is_ride_only(key));
        self.problems = broken.into_iter().map(|b| (b.key, b.message)).collect();
        self.problems.extend(files);
        if self.problems.is_empty() {
            self.last_good_ride = Some(self.setup.ride.clone());
        }
        self.problems_stop_ride_only =
            !self.problems.is_empty() && ride_only && self.last_good_ride.is_some();
        if self.problems.is_empty() || self.problems_stop_ride_only {
            if let Some(solved) = self.engine.solve(&self.solvable(), self.focus()) {
                self.accept(solved);
            }
        } else {
            self.results = None;
            self.engine.forget();
            self.compare_with_baseline();
        }
    }

    /// What the analyses are solved on: the setup, with the last ride table that held while
    /// only ride-only rules are broken.
    fn solvable(&self) -> Setup {
        let mut setup = self.setup.clone();
        if self.problems_stop_ride_only
            && let Some(ride) = &self.last_good_ride
        {
            setup.ride = ride.clone();
        }
        setup
    }

    fn accept(&mut self, (results, took): Solved) {
        self.results = Some(results);
        self.last_solve = Some(took);
        self.compare_with_baseline();
    }
}
