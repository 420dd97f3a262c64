//! The base setup of a sweep solved once: the outputs are chosen from its whole results, the
//! parts they need found from its first wave, and every thread's solver starts as a copy of
//! its solver.

use crate::setup::Setup;
use crate::solve::{Results, Solver};

#[derive(Debug, Clone)]
pub struct Solved {
    /// The first wave, every second-wave part still to come.
    pub headline: Results,
    /// Both waves: what an output may name.
    pub whole: Results,
    /// The solver that solved both, every stage current.
    pub(super) solver: Solver,
}

impl Solved {
    pub fn of(setup: &Setup) -> Solved {
        let mut solver = Solver::default();
        let headline = solver.solve_headline(setup);
        let mut whole = headline.clone();
        solver.solve_rest(&mut whole);
        Solved {
            headline,
            whole,
            solver,
        }
    }
}
