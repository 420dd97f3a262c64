//! Solving off the drawing thread: the screen stays live while the analyses run, a burst of
//! edits (a held arrow key) is solved once, for the latest setup, and the results come in
//! waves: what the shown screen reads first (its [`Focus`]), then the other screens' headline
//! figures, then each costly view as it lands. A newer request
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
use crate::solve::{Focus, Needs, Results, Solver};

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
        self.results.is_whole()
    }
}

/// A request: its number, the setup and what the shown screen reads.
type Request = (u64, Setup, Focus);

pub struct Worker {
    requests: Sender<Request>,
    /// The number of the newest request sent: a part being solved for another one stops.
    newest: Arc<AtomicU64>,
    answers: Receiver<Answer>,
    _thread: JoinHandle<()>,
}

impl Worker {
    /// A worker that goes on from `solver` (warm: what it has solved is not solved again).
    pub fn start(mut solver: Box<Solver>) -> Worker {
        let (requests, inbox) = channel::<Request>();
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
                let mut results = solver.solve_focused(&request.1, request.2);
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
                    if results.current != Needs::ALL {
                        // The other screens' analyses, re-running nothing solved for this one.
                        results = solver.solve_headline(&request.1);
                    } else if solver.solve_next_until(&mut results, &superseded).is_none() {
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

    /// Asks for `setup` to be solved, what `focus` names first; false when the worker has
    /// stopped.
    pub fn request(&self, id: u64, setup: Setup, focus: Focus) -> bool {
        self.newest.store(id, Ordering::Relaxed);
        self.requests.send((id, setup, focus)).is_ok()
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
        assert!(
            worker.request(1, older, Focus::ALL) && worker.request(2, newer.clone(), Focus::ALL)
        );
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

    #[test]
    fn a_focused_request_answers_the_screens_analyses_before_the_others() {
        use crate::solve::{Analysis, Needs};
        let setup = crate::setup::builtin(&[]).unwrap().setup;
        let worker = Worker::start(Box::default());
        assert!(worker.request(1, setup.clone(), Focus::ALL));
        worker.wait(1).expect("the setup's whole answer");
        let mut heavier = setup;
        heavier.vehicle.mass_kg += 1.0;
        let ride = Focus::on(Needs::of(&[Analysis::Ride]), &[]);
        assert!(worker.request(2, heavier.clone(), ride));
        let answers: Vec<Answer> = worker
            .answers
            .iter()
            .take_while(|a| !(a.request == 2 && a.is_whole()))
            .collect();
        // The ride alone first, then every analysis, then the parts one by one.
        let first = &answers[0].results;
        assert_eq!(first.current, ride.needs);
        assert_eq!(first.ride, solve(&heavier).ride);
        assert!(answers[1..].iter().all(|a| a.results.current == Needs::ALL));
        assert_eq!(answers.len(), 1 + Part::ALL.len());
    }
}
