//! The ride's damper search (portfolio §2.3-2.6): the per-metric optima, the ranking of their
//! combinations, the J optimum, the ζ = 0.4 dampers, the travel check at the best case, the
//! damper sweeps, the modes and transfer functions at the best case. None of it reads the
//! setup's own dampers (they give the baseline and its modes, [`super::Ride`]), so the solver
//! keeps the search as a stage of its own, keyed on the ride's inputs without them
//! ([`RideInputs::without_dampers`]): a damper edit re-runs none of it.

use std::sync::atomic::{AtomicUsize, Ordering};

use super::inputs::RideInputs;
use super::model::{HalfCar, OUTPUTS};
use super::optimise::{self, Optimum, SearchBox};
use super::ranking::{self, Case, Ranking};
use super::road::RoadInput;
use super::time::TimeRun;
use super::travel::TravelCheck;
use super::travel_road::{TravelRoad, TravelRoadInputs};
use super::{
    Evaluator, JOptimum, Metrics, Mode, ROAD_SEED, SWEEP_POINTS, Sweep, TRANSFER_HZ,
    TRANSFER_POINTS, Theory, Transfer, contact, frequency, modes, road_line, weighted_rms,
};
use crate::derived::FIRST_GUESS_ZETA;

/// What the damper search found, with the model it searched.
#[derive(Debug, Clone, PartialEq)]
pub struct DamperSearch {
    pub car: HalfCar,
    /// The cost's weights (the ranking's minima are in `ranking`).
    pub weights: [f64; 4],
    pub evaluator: Evaluator,
    /// Per metric, in the portfolio's order (rear patch, front patch, heave, pitch).
    pub optima: [Optimum; 4],
    pub ranking: Ranking,
    pub best: Case,
    pub j_optimum: JOptimum,
    pub theory: Theory,
    pub travel: TravelCheck,
    pub sweeps: [Sweep; 2],
    pub transfer: Transfer,
    pub best_modes: Vec<Mode>,
    /// Model evaluations of the optimisation and ranking.
    pub evaluations: usize,
}

impl DamperSearch {
    /// The search for `inputs` (whatever their dampers), the travel check on `road` when it was
    /// made for them. An error says why the model cannot be searched.
    pub fn of(inputs: &RideInputs, road: Option<&TravelRoad>) -> Result<DamperSearch, String> {
        let inputs = inputs.without_dampers();
        let car = HalfCar::of(&inputs)?;
        let evaluator = Evaluator::of(&inputs, &car)?;
        let critical = inputs.critical();
        if critical.iter().any(|c| !(c.is_finite() && *c > 0.0)) {
            return Err("the critical damping of an axle is not positive".into());
        }
        let evaluations = AtomicUsize::new(0);
        let eval = |d: [f64; 2]| {
            evaluations.fetch_add(1, Ordering::Relaxed);
            evaluator.rms(&car, d)
        };
        let search = SearchBox::of(critical, inputs.search_zeta);
        let optima = optimise::optimise(search, eval);
        let optimal = [0, 1].map(|axle| std::array::from_fn(|m| optima[m].dampers[axle]));
        let ranking = Ranking::of(optimal, inputs.weights, critical, eval);
        let best = ranking
            .best()
            .cloned()
            .ok_or("the ranking has no finite cost")?;
        let metrics = |dampers: [f64; 2], rms: [f64; OUTPUTS]| {
            metrics(dampers, rms, &ranking, inputs.weights)
        };
        let theory_dampers = critical.map(|c| FIRST_GUESS_ZETA * c);
        let theory = Theory {
            zeta: FIRST_GUESS_ZETA,
            metrics: metrics(theory_dampers, evaluator.rms(&car, theory_dampers)),
            difference_ns_per_m: [0, 1].map(|j| best.dampers[j] - theory_dampers[j]),
        };

        // From the best case on, the J optimum, the travel run and the damper sweeps are
        // independent: worked out side by side on rayon's threads.
        let (j_optimum, (run, sweeps)) = rayon::join(
            || {
                let (j_dampers, _, j_bounds) =
                    optimise::minimise_from(search, best.dampers, best.cost, |d| {
                        metrics(d, evaluator.rms(&car, d)).cost
                    });
                JOptimum {
                    metrics: metrics(j_dampers, evaluator.rms(&car, j_dampers)),
                    on_edge: j_bounds.iter().any(Option::is_some),
                }
            },
            || {
                rayon::join(
                    || travel_run(&inputs, &car, &evaluator, road, best.dampers),
                    || {
                        let rms = |d| evaluator.rms(&car, d);
                        let cost = |r: &[f64; OUTPUTS]| metrics(best.dampers, *r).cost;
                        [0, 1].map(|axle| damper_sweep(search, best.dampers, axle, rms, cost))
                    },
                )
            },
        );
        let (run, described) = run?;
        let travel = TravelCheck::of(
            &run,
            [inputs.front.clearance_m, inputs.rear.clearance_m],
            best.number,
            best.dampers,
            described,
        );

        let f_hz: Vec<f64> = (0..TRANSFER_POINTS)
            .map(|k| {
                let t = k as f64 / (TRANSFER_POINTS - 1) as f64;
                TRANSFER_HZ[0] * (TRANSFER_HZ[1] / TRANSFER_HZ[0]).powf(t)
            })
            .collect();
        let magnitude = f_hz
            .iter()
            .map(|&f| {
                frequency::transfer(&car, inputs.speed_mps, best.dampers, f).map(|h| h.norm())
            })
            .collect();
        let best_modes = modes::modes(&car, best.dampers, critical)?;
        let evaluations = evaluations.into_inner();
        Ok(DamperSearch {
            car,
            evaluator,
            optima,
            best,
            j_optimum,
            theory,
            travel,
            sweeps,
            transfer: Transfer { f_hz, magnitude },
            best_modes,
            evaluations,
            ranking,
            weights: inputs.weights,
        })
    }

    /// The RMS values and cost of `dampers`.
    pub fn metrics_at(&self, dampers: [f64; 2]) -> Metrics {
        let rms = self.evaluator.rms(&self.car, dampers);
        metrics(dampers, rms, &self.ranking, self.weights)
    }
}

/// `rms` at `dampers` with their cost J against the ranking's minima and their weighted RMS.
fn metrics(
    dampers: [f64; 2],
    rms: [f64; OUTPUTS],
    ranking: &Ranking,
    weights: [f64; 4],
) -> Metrics {
    Metrics {
        dampers,
        rms,
        cost: ranking::cost(std::array::from_fn(|i| rms[i]), ranking.minima, weights),
        weighted_rms: weighted_rms(&rms, weights),
    }
}

/// The travel check's run at the best case's `dampers` and the road it was run on, in words:
/// the road of the time domain, or for the frequency domain an ISO 8608 road synthesised
/// (`road` when it was made for these inputs).
fn travel_run(
    inputs: &RideInputs,
    car: &HalfCar,
    evaluator: &Evaluator,
    road: Option<&TravelRoad>,
    dampers: [f64; 2],
) -> Result<(TimeRun, String), String> {
    match evaluator {
        Evaluator::Frequency(_) => {
            let (RoadInput::Iso8608 { class, .. }, Some(wanted)) =
                (&inputs.road, TravelRoadInputs::of(inputs))
            else {
                return Err("a frequency-domain road that is not ISO 8608".into());
            };
            let made;
            let road = match road.filter(|r| r.inputs == wanted) {
                Some(road) => road,
                None => {
                    made = TravelRoad::of(&wanted);
                    &made
                }
            };
            let run = road.road.run(car, dampers);
            let described = format!(
                "synthesised ISO 8608 class {} road, {:.0} m, seed {ROAD_SEED}",
                crate::setup::choice::Choice::word(*class),
                road.length_m
            );
            Ok((run, described))
        }
        Evaluator::Time(t) => {
            let notes = t.enveloped.iter().flat_map(contact::notes);
            let notes = notes.map(|n| format!("; {n}"));
            let described = std::iter::once(road_line(inputs)).chain(notes).collect();
            Ok((t.run(car, dampers), described))
        }
    }
}

/// The RMS values (`rms`) and their cost (`cost`) along the search box on `axle`, the other
/// damper held at the best case's (`best`).
fn damper_sweep(
    search: SearchBox,
    best: [f64; 2],
    axle: usize,
    rms: impl Fn([f64; 2]) -> [f64; OUTPUTS],
    cost: impl Fn(&[f64; OUTPUTS]) -> f64,
) -> Sweep {
    let dampers_ns_per_m: Vec<f64> = (0..SWEEP_POINTS)
        .map(|k| {
            let t = k as f64 / (SWEEP_POINTS - 1) as f64;
            search.lo[axle] + t * (search.hi[axle] - search.lo[axle])
        })
        .collect();
    let rms: Vec<[f64; OUTPUTS]> = dampers_ns_per_m
        .iter()
        .map(|&c| {
            let mut d = best;
            d[axle] = c;
            rms(d)
        })
        .collect();
    Sweep {
        axle,
        held_ns_per_m: best[1 - axle],
        dampers_ns_per_m,
        cost: rms.iter().map(cost).collect(),
        rms,
    }
}
