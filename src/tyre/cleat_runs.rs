//! The cleat runs of the transient tyre at each axle's static load: the most expensive view of
//! the Tyres screen, a stage of the solve on its own so that only an edit of what it reads
//! (the property files, the static loads, the pressure, the ride speed) re-runs it.

use std::sync::Arc;

use super::axle::Axle;
use super::cleat::{CleatRun, cleat_run};
use super::responses::{StepResponses, TransientInputs};
use super::tables;
use crate::table::Table;

/// What the cleat runs read: the transient tyre, and for each axle whether its rigid ring
/// exists at the static load (the step responses found it; without a ring there is no run).
#[derive(Debug, Clone, PartialEq)]
pub struct CleatInputs {
    pub transient: TransientInputs,
    /// Front, rear.
    pub has_ring: [bool; 2],
}

impl CleatInputs {
    pub fn of(transient: TransientInputs, steps: &StepResponses) -> CleatInputs {
        let has_ring = transient.axles.each_ref().map(|a| {
            steps
                .cases
                .iter()
                .any(|c| c.axle == a.axle && c.load_factor == 1.0 && c.ring().is_some())
        });
        CleatInputs {
            transient,
            has_ring,
        }
    }
}

/// The cleat run of every axle that has a rigid ring, with the `tyre_cleat` table.
#[derive(Debug, Clone, PartialEq)]
pub struct CleatRuns {
    /// Front, then rear; an axle without a ring has none.
    pub runs: Vec<(Axle, Result<CleatRun, String>)>,
    pub table: Arc<Table>,
}

impl CleatRuns {
    pub fn of(inputs: &CleatInputs) -> CleatRuns {
        let speed = inputs.transient.speed_mps;
        let run = |i: usize| {
            let axle = &inputs.transient.axles[i];
            let mf = axle.mf.as_ref().filter(|_| inputs.has_ring[i])?;
            let rolling = axle.rolling(1.0, speed);
            let run = super::structure::structure(mf, &rolling)
                .and_then(|structure| cleat_run(mf, &structure, &rolling));
            Some((axle.axle, run))
        };
        // The rear axle's run on a second thread: each takes a few ms.
        let (front, rear) = std::thread::scope(|scope| {
            let rear = scope.spawn(|| run(1));
            (run(0), rear.join())
        });
        // A panic inside the run is a bug; surface it rather than hide it.
        let rear = rear.unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        let runs: Vec<_> = front.into_iter().chain(rear).collect();
        CleatRuns {
            table: Arc::new(tables::cleat(&runs)),
            runs,
        }
    }

    /// The run of `axle`, or why there is none.
    pub fn of_axle(&self, axle: Axle) -> Result<CleatRun, String> {
        self.runs.iter().find(|(a, _)| *a == axle).map_or_else(
            || Err("the file makes no rigid ring".into()),
            |(_, r)| r.clone(),
        )
    }
}
