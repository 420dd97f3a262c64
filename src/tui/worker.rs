//! Solving off the drawing thread: the screen stays live while the analyses run, a burst of
//! edits (a held arrow key) is solved once, for the latest setup, and the results come in
//! waves: the headline figures first, then each costly view as it lands. A newer request
//! supersedes the rest of an older one's second wave: the worker looks for one before each
//! part and, when there is one, leaves the old results and solves the new setup. The parts
//! made of many re-solves (the events sensitivity, the acceleration studies) also look
//! between their re-solves and give up at once ([`crate::stop`]), so a newer edit waits
//! for at most one re-solve, not the whole table.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::setup::Setup;
use crate::solve::{Results, Solver};

/// Results for one request: after its first wave, then after each second-wave part.
pub struct Answer {
    /// The number the request was sent with.
    pub request: u64,
    pub results: Results,
    /// From the request being taken up to these results.
    pub took: Duration,
}

impl Answer {
    /// Every part of the results is in (the request's last answer).
    pub fn is_whole(&self) -> bool {
        self.results.solving.is_empty()
    }
}

pub struct Worker {
    requests: Sender<(u64, Setup)>,
    /// The number of the newest request sent: a part being solved for another one stops.
    newest: Arc<AtomicU64>,
    answers: Receiver<Answer>,
    _thread: JoinHandle<()>,
}

impl Worker {
    /// A worker that goes on from `solver` (warm: what it has solved is not solved again).
    pub fn start(mut solver: Box<Solver>) -> Worker {
        let (requests, inbox) = channel::<(u64, Setup)>();
        let (outbox, answers) = channel();
        let newest = Arc::new(AtomicU64::new(0));
        let newest_seen = Arc::clone(&newest);
        let thread = std::thread::spawn(move || {
            let mut newer = None;
            while let Some(mut request) = newer.take().or_else(|| inbox.recv().ok()) {
                // Only the newest of the waiting requests is worth solving.
                while let Ok(later) = inbox.try_recv() {
                    request = later;
                }
                let start = Instant::now();
                let superseded = || newest_seen.load(Ordering::Relaxed) != request.0;
                let mut results = solver.solve_headline(&request.1);
                loop {
                    let answer = Answer {
                        request: request.0,
                        results: results.clone(),
                        took: start.elapsed(),
                    };
                    if outbox.send(answer).is_err() {
                        return;
                    }
                    if let Ok(later) = inbox.try_recv() {
                        newer = Some(later);
                        break;
                    }
                    if solver.solve_next_until(&mut results, &superseded).is_none() {
                        break;
                    }
                }
            }
        });
        Worker {
            requests,
            newest,
            answers,
            _thread: thread,
        }
    }

    /// Asks for `setup` to be solved; false when the worker has stopped.
    pub fn request(&self, id: u64, setup: Setup) -> bool {
        self.newest.store(id, Ordering::Relaxed);
        self.requests.send((id, setup)).is_ok()
    }

    /// The latest answer to request `id` that has come; older requests' answers are dropped.
    pub fn answer(&self, id: u64) -> Option<Answer> {
        self.answers.try_iter().filter(|a| a.request == id).last()
    }

    /// Waits for the whole answer to request `id`; `None` when the worker has stopped.
    pub fn wait(&self, id: u64) -> Option<Answer> {
        self.answers
            .iter()
            .find(|a| a.request == id && a.is_whole())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::{Part, solve};

    #[test]
    fn a_newer_edit_supersedes_the_second_wave_of_an_older_one() {
        let older = crate::setup::builtin(&[]).unwrap().setup;
        let mut newer = older.clone();
        newer.vehicle.mass_kg += 1.0;
        let worker = Worker::start(Box::default());
        // The second request is queued long before the first one's first wave is solved.
        assert!(worker.request(1, older) && worker.request(2, newer.clone()));
        let mut answers = Vec::new();
        for answer in worker.answers.iter() {
            let last = answer.request == 2 && answer.is_whole();
            answers.push(answer);
            if last {
                break;
            }
        }
        // Nothing of the first request's second wave came, and at most its first wave did.
        assert!(answers.iter().filter(|a| a.request == 1).count() <= 1);
        assert!(
            answers
                .iter()
                .all(|a| a.request == 2 || a.results.solving == Part::ALL)
        );
        // The newer request's answers come part by part, each with one part more.
        let parts: Vec<usize> = answers
            .iter()
            .filter(|a| a.request == 2)
            .map(|a| a.results.solving.len())
            .collect();
        assert_eq!(parts, [5, 4, 3, 2, 1, 0]);
        let whole = &answers.last().expect("the newer request's answers").results;
        let report = |r: &Results| {
            let file = crate::setup::builtin(&[]).unwrap();
            crate::report::json(&file, r).to_string()
        };
        assert_eq!(report(whole), report(&solve(&newer)));
    }
}
