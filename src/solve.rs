//! `Results = solve(&Setup)`: every analysis, each cached on the part of the setup it reads.
//!
//! An analysis joins by adding its inputs type (a plain copy of the setup values it reads),
//! a [`Cached`] slot in [`Solver`] and a field in [`Results`]. Results are shared through
//! `Arc`, so a worker thread can hand them to the screens unchanged.

use std::sync::Arc;

use crate::accel::{Accel, AccelInputs, AccelStudies, StudyInputs};
use crate::derived::Derived;
use crate::handling::{Handling, HandlingInputs};
use crate::ride::{Ride, RideInputs};
use crate::setup::Setup;
use crate::table::Table;
use crate::tyre::analysis::TyreAnalysis;
use crate::tyre::axle::{Axle, TyreInputs};

/// One solve's output. `generation` counts solves, so a screen can tell a current result
/// from a stale one.
#[derive(Debug, Clone)]
pub struct Results {
    pub generation: u64,
    pub derived: Arc<Derived>,
    pub tyres: Arc<TyreAnalysis>,
    pub accel: Arc<Accel>,
    pub accel_studies: Arc<AccelStudies>,
    pub ride: Arc<Ride>,
    pub handling: Arc<Handling>,
}

impl Results {
    /// Every table, in report and export order.
    pub fn tables(&self) -> Vec<&Table> {
        let mut tables = vec![&self.derived.table];
        tables.extend(self.tyres.tables.iter());
        tables.extend(self.accel.tables.iter());
        tables.extend(self.accel_studies.tables.iter());
        tables.extend(self.ride.tables.iter());
        tables.extend(self.handling.tables.iter());
        tables
    }
}

/// Remembers the last inputs and output of one analysis.
#[derive(Debug)]
pub struct Cached<I, O> {
    last: Option<(I, Arc<O>)>,
    /// How many times the analysis actually ran.
    pub runs: u64,
}

impl<I, O> Default for Cached<I, O> {
    fn default() -> Self {
        Cached {
            last: None,
            runs: 0,
        }
    }
}

impl<I: PartialEq, O> Cached<I, O> {
    /// The output for `inputs`, running `analysis` only when they changed.
    pub fn get(&mut self, inputs: I, analysis: impl FnOnce(&I) -> O) -> Arc<O> {
        if let Some((last_inputs, out)) = &self.last
            && *last_inputs == inputs
        {
            return Arc::clone(out);
        }
        let out = Arc::new(analysis(&inputs));
        self.runs += 1;
        self.last = Some((inputs, Arc::clone(&out)));
        out
    }
}

/// Solves setups one after another, re-running only what changed.
#[derive(Debug, Default)]
pub struct Solver {
    generation: u64,
    pub derived: Cached<Setup, Derived>,
    pub tyres: Cached<TyreInputs, TyreAnalysis>,
    pub accel: Cached<AccelInputs, Accel>,
    pub accel_studies: Cached<StudyInputs, AccelStudies>,
    pub ride: Cached<RideInputs, Ride>,
    pub handling: Cached<HandlingInputs, Handling>,
}

impl Solver {
    pub fn solve(&mut self, setup: &Setup) -> Results {
        self.generation += 1;
        // Derived quantities read most of the setup and cost microseconds: keyed on all of it.
        let derived = self.derived.get(setup.clone(), Derived::new);
        let tyres = self.tyres.get(TyreInputs::of(setup), TyreAnalysis::new);
        let chosen = [Axle::Front, Axle::Rear].map(|a| tyres.axle(a).chosen());
        let study = StudyInputs::of(setup, chosen.clone());
        let accel = self.accel.get(study.run.clone(), Accel::of);
        let accel_studies = self.accel_studies.get(study, AccelStudies::of);
        let ride = self.ride.get(RideInputs::of(setup), Ride::of);
        let handling = self
            .handling
            .get(HandlingInputs::of(setup, chosen), Handling::of);
        Results {
            generation: self.generation,
            derived,
            tyres,
            accel,
            accel_studies,
            ride,
            handling,
        }
    }
}

/// One solve from scratch.
pub fn solve(setup: &Setup) -> Results {
    Solver::default().solve(setup)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unchanged_setup_is_not_solved_again() {
        let mut setup = crate::setup::builtin(&[]).unwrap().setup;
        let mut solver = Solver::default();
        let first = solver.solve(&setup);
        let second = solver.solve(&setup);
        assert_eq!(solver.derived.runs, 1);
        assert!(Arc::ptr_eq(&first.derived, &second.derived));
        assert!(second.generation > first.generation);
        setup.vehicle.mass_kg += 1.0;
        solver.solve(&setup);
        assert_eq!(solver.derived.runs, 2);
    }

    #[test]
    fn an_edit_re_runs_only_the_analyses_that_read_it() {
        let mut setup = crate::setup::builtin(&[]).unwrap().setup;
        let mut solver = Solver::default();
        solver.solve(&setup);
        // The final drive is read by the acceleration run only.
        setup.powertrain.final_drive_ratio += 0.5;
        solver.solve(&setup);
        assert_eq!(solver.accel.runs, 2);
        assert_eq!(solver.accel_studies.runs, 2);
        assert_eq!(
            (solver.tyres.runs, solver.ride.runs, solver.handling.runs),
            (1, 1, 1)
        );
        // A damper is read by the ride analysis only.
        setup.suspension.front.damper_ns_per_m += 100.0;
        solver.solve(&setup);
        assert_eq!(
            (solver.ride.runs, solver.accel.runs, solver.handling.runs),
            (2, 2, 1)
        );
    }
}
