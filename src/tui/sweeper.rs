//! The Sweep screen's points, solved off the drawing thread: the setup at each point of one
//! or two keys' values, read at some headline figures, with only the analyses those figures
//! are written from (as `trackside sweep` solves a point). Points come one by one; the next
//! edit (any change of what is asked) cancels the rest of a sweep: the worker looks for a
//! newer request before each point.

use std::path::PathBuf;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::thread::JoinHandle;

use crate::setup::Setup;
use crate::solve::{Needs, Part, Solver};
use crate::sweep::{Outputs, solve_point, written};

/// A sweep to solve: `setup` (breaking no rule, its files read from `dir`) at each of
/// `points`, `points[k][i]` given to `keys[i]`, read at `outputs` (report paths).
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    pub setup: Setup,
    pub dir: PathBuf,
    pub keys: Vec<&'static str>,
    pub points: Vec<Vec<f64>>,
    pub outputs: Vec<&'static str>,
}

/// One point's outputs, in the request's order; `None` when the point breaks a rule (or a
/// key's range).
pub type Point = Option<Vec<Option<f64>>>;

impl Request {
    /// The point `k`, solved with `solver`.
    fn solve(&self, plan: &Plan, solver: &mut Solver, k: usize) -> Point {
        let setup = written(&self.setup, &self.dir, &self.keys, &self.points[k])?;
        let results = solve_point(solver, &setup, plan.needs, &plan.parts);
        Some(plan.outputs.values(&results))
    }

    /// What the outputs need solved.
    fn plan(&self) -> Plan {
        let outputs = Outputs {
            paths: self.outputs.iter().map(|p| p.to_string()).collect(),
        };
        let sections = outputs.sections();
        let parts = Part::ALL
            .into_iter()
            .filter(|p| p.headline_sections().iter().any(|s| sections.contains(s)))
            .collect();
        Plan {
            needs: Needs::of_sections(&sections),
            parts,
            outputs,
        }
    }
}

/// The analyses a request's outputs are written from: the first wave's, and the second
/// wave's parts that hold headline figures of theirs (the laps for the lap and events).
struct Plan {
    needs: Needs,
    parts: Vec<Part>,
    outputs: Outputs,
}

/// One solved point of request `id`.
struct Answer {
    id: u64,
    index: usize,
    point: Point,
}

enum Place {
    /// Tests: each request solved whole when it is asked.
    Inline(Box<Solver>),
    Worker {
        requests: Sender<Option<(u64, Request)>>,
        answers: Receiver<Answer>,
        _thread: JoinHandle<()>,
    },
}

/// The last sweep asked for and its points as they come.
pub struct Sweeper {
    place: Place,
    id: u64,
    /// Boxed: a setup is large, and the app it is part of is moved about.
    request: Option<Box<Request>>,
    /// One entry a point, `None` until it is solved.
    points: Vec<Option<Point>>,
}

impl Default for Sweeper {
    fn default() -> Self {
        Sweeper {
            place: Place::Inline(Box::default()),
            id: 0,
            request: None,
            points: Vec::new(),
        }
    }
}

impl Sweeper {
    /// Later sweeps are solved on a thread of their own.
    pub fn start_worker(&mut self) {
        let (requests, inbox) = channel::<Option<(u64, Request)>>();
        let (outbox, answers) = channel();
        let thread = std::thread::spawn(move || {
            let mut solver = Solver::default();
            let mut newer = None;
            while let Some(message) = newer.take().or_else(|| inbox.recv().ok()) {
                let mut message = message;
                while let Ok(later) = inbox.try_recv() {
                    message = later;
                }
                // `None`: the sweep is no longer shown; nothing to solve until asked again.
                let Some((id, request)) = message else {
                    continue;
                };
                let plan = request.plan();
                for index in 0..request.points.len() {
                    if let Ok(later) = inbox.try_recv() {
                        newer = Some(later);
                        break;
                    }
                    let point = request.solve(&plan, &mut solver, index);
                    if outbox.send(Answer { id, index, point }).is_err() {
                        return;
                    }
                }
            }
        });
        self.place = Place::Worker {
            requests,
            answers,
            _thread: thread,
        };
    }

    /// Asks for `request` (nothing new when it is the one asked last); `None` cancels the
    /// sweep being solved.
    pub fn ask(&mut self, request: Option<Request>) {
        if request.as_ref() == self.request.as_deref() {
            return;
        }
        self.id += 1;
        self.points = vec![None; request.as_ref().map_or(0, |r| r.points.len())];
        self.request = request.map(Box::new);
        match &mut self.place {
            Place::Worker { requests, .. } => {
                // A stopped worker leaves the points unsolved, which the screen says.
                let _ = requests.send(self.request.as_deref().map(|r| (self.id, r.clone())));
            }
            Place::Inline(solver) => {
                if let Some(request) = &self.request {
                    let plan = request.plan();
                    for (k, slot) in self.points.iter_mut().enumerate() {
                        *slot = Some(request.solve(&plan, solver, k));
                    }
                }
            }
        }
    }

    /// Takes the points that have come; true when any did.
    pub fn receive(&mut self) -> bool {
        let Place::Worker { answers, .. } = &self.place else {
            return false;
        };
        let mut any = false;
        for answer in answers.try_iter() {
            if answer.id == self.id
                && let Some(slot) = self.points.get_mut(answer.index)
            {
                *slot = Some(answer.point);
                any = true;
            }
        }
        any
    }

    /// The sweep asked last.
    pub fn request(&self) -> Option<&Request> {
        self.request.as_deref()
    }

    /// Its points in the request's order, `None` while still to come.
    pub fn points(&self) -> &[Option<Point>] {
        &self.points
    }

    /// Some points are still to come.
    pub fn is_solving(&self) -> bool {
        self.points.iter().any(Option::is_none)
    }
}
