//! Solving off the drawing thread: the screen stays live while the analyses run, and a
//! burst of edits (a held arrow key) is solved once, for the latest setup.

use std::sync::mpsc::{Receiver, Sender, channel};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::setup::Setup;
use crate::solve::{Results, Solver};

/// The results of one request.
pub struct Answer {
    /// The number the request was sent with.
    pub request: u64,
    pub results: Results,
    pub took: Duration,
}

pub struct Worker {
    requests: Sender<(u64, Setup)>,
    answers: Receiver<Answer>,
    _thread: JoinHandle<()>,
}

impl Worker {
    pub fn start() -> Worker {
        let (requests, inbox) = channel::<(u64, Setup)>();
        let (outbox, answers) = channel();
        let thread = std::thread::spawn(move || {
            let mut solver = Solver::default();
            while let Ok(mut request) = inbox.recv() {
                // Only the newest of the waiting requests is worth solving.
                while let Ok(newer) = inbox.try_recv() {
                    request = newer;
                }
                let start = Instant::now();
                let results = solver.solve(&request.1);
                let answer = Answer {
                    request: request.0,
                    results,
                    took: start.elapsed(),
                };
                if outbox.send(answer).is_err() {
                    break;
                }
            }
        });
        Worker {
            requests,
            answers,
            _thread: thread,
        }
    }

    /// Asks for `setup` to be solved; false when the worker has stopped.
    pub fn request(&self, id: u64, setup: Setup) -> bool {
        self.requests.send((id, setup)).is_ok()
    }

    /// The answer to request `id` if it has come; older answers are dropped.
    pub fn answer(&self, id: u64) -> Option<Answer> {
        self.answers.try_iter().find(|a| a.request == id)
    }

    /// Waits for the answer to request `id`; `None` when the worker has stopped.
    pub fn wait(&self, id: u64) -> Option<Answer> {
        self.answers.iter().find(|a| a.request == id)
    }
}
