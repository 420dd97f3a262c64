//! J's own minimum and the weighted RMS: the J optimum is no worse than the best ranked case
//! and than any point of a fine grid over the search box (a second method), and the weighted
//! RMS is the weighted sum of the absolute RMS values, so it compares one car with another.

use crate::common;

use trackside::ride::model::HalfCar;
use trackside::ride::ranking::cost;
use trackside::ride::{
    Evaluator, Ride, RideInputs, SearchBox, Solution, WEIGHTED_RMS_SCALES, weighted_rms,
};
use trackside::setup::{self, Override};

const SETUPS: [&str; 3] = ["fs-ev.toml", "fs-combustion.toml", "audi-r8-ride.toml"];
/// Grid points per axle of the check.
const GRID: usize = 41;

fn inputs(name: &str, overrides: &[Override]) -> RideInputs {
    let file = setup::load(&common::setup_path(name), overrides).unwrap();
    RideInputs::of(&file.setup)
}

fn solution(inputs: &RideInputs) -> Solution {
    Ride::of(inputs).solution.unwrap()
}

/// J at any dampers, against the ranking's minima and weights.
fn j_at(inputs: &RideInputs, s: &Solution, dampers: [f64; 2]) -> f64 {
    let car = HalfCar::of(inputs).unwrap();
    let rms = Evaluator::of(inputs, &car).unwrap().rms(&car, dampers);
    cost(
        std::array::from_fn(|i| rms[i]),
        s.ranking.minima,
        s.ranking.weights,
    )
}

#[test]
fn the_j_optimum_is_no_worse_than_the_ranking_or_any_point_of_a_fine_grid() {
    for name in SETUPS {
        let inputs = inputs(name, &[]);
        let s = solution(&inputs);
        let optimum = &s.j_optimum.metrics;
        assert!(
            optimum.cost <= s.best.cost,
            "{name}: {optimum:?} against {:?}",
            s.best
        );
        assert!(!s.j_optimum.on_edge, "{name}");
        let car = HalfCar::of(&inputs).unwrap();
        let evaluator = Evaluator::of(&inputs, &car).unwrap();
        let search = SearchBox::of(inputs.critical(), inputs.search_zeta);
        let mut lowest = (f64::INFINITY, [0.0; 2]);
        for i in 0..GRID {
            for j in 0..GRID {
                let t = [i, j].map(|k| k as f64 / (GRID - 1) as f64);
                let d = search.dampers(t);
                let rms = evaluator.rms(&car, d);
                let j_grid = cost(
                    std::array::from_fn(|m| rms[m]),
                    s.ranking.minima,
                    s.ranking.weights,
                );
                if j_grid < lowest.0 {
                    lowest = (j_grid, d);
                }
            }
        }
        assert!(
            optimum.cost <= lowest.0 * (1.0 + 1e-6),
            "{name}: the grid finds J {} at {:?}, the optimum {} at {:?}",
            lowest.0,
            lowest.1,
            optimum.cost,
            optimum.dampers
        );
    }
}

#[test]
fn on_the_built_in_car_j_has_a_lower_point_than_the_ranked_winner() {
    // A point found by hand between the ranked cases: 1672/1900 N·s/m.
    let inputs = inputs("fs-ev.toml", &[]);
    let s = solution(&inputs);
    let by_hand = j_at(&inputs, &s, [1672.0, 1900.0]);
    assert!(by_hand < s.best.cost, "{by_hand} against {}", s.best.cost);
    assert!(s.j_optimum.metrics.cost <= by_hand);
}

#[test]
fn the_weighted_rms_is_the_weighted_sum_of_the_absolute_values() {
    let inputs = inputs("fs-ev.toml", &[]);
    let s = solution(&inputs);
    let rms = s.baseline.rms;
    let w = s.ranking.weights;
    let by_hand = w[0] * rms[0] / 1000.0 + w[1] * rms[1] / 1000.0 + w[2] * rms[2] + w[3] * rms[3];
    assert_eq!(WEIGHTED_RMS_SCALES, [1000.0, 1000.0, 1.0, 1.0]);
    assert!((weighted_rms(&rms, w) - by_hand).abs() < 1e-12);
}

#[test]
fn more_unsprung_mass_is_worse_by_the_weighted_rms() {
    // J is normalised by each setup's own minima, so it cannot tell one car from another; the
    // weighted RMS can: a heavier front wheel makes the front patch force vary more.
    let base = inputs("fs-ev.toml", &[]);
    let heavier = inputs(
        "fs-ev.toml",
        &[Override {
            key: "suspension.front.unsprung_mass_kg".into(),
            value: "40".into(),
        }],
    );
    let (a, b) = (solution(&base), solution(&heavier));
    assert!(b.baseline.rms[1] > a.baseline.rms[1]);
    assert!(
        weighted_rms(&b.baseline.rms, b.ranking.weights)
            > weighted_rms(&a.baseline.rms, a.ranking.weights)
    );
}
