//! The ride analysis against the portfolio's printed numbers (§2.2-2.4, as listed in NOTES.md).

use crate::common;

use trackside::ride::ranking::{Ranking, Source, cost};
use trackside::ride::{Ride, RideInputs};
use trackside::setup;

/// Portfolio Table 5: rear patch, front patch, heave, pitch.
const WEIGHTS: [f64; 4] = [0.50, 0.30, 0.15, 0.05];
/// Portfolio Table 3 (RMS_min per metric) and Table 6.
const MINIMA: [f64; 4] = [581.9202, 331.1292, 476.9012, 20.188];

fn audi() -> RideInputs {
    let file = setup::load(&common::setup_path("audi-r8-ride.toml"), &[]).unwrap();
    RideInputs::of(&file.setup)
}

#[test]
fn cost_function_reproduces_cases_1_14_and_20() {
    // Portfolio Table 6 (case 1), Table 8 "case 14 results" and Table 11 (case 20).
    let cases = [
        ([581.9202, 336.7607, 511.2261, 24.5895], 1.026799595),
        ([584.1046, 331.5535, 492.6065, 26.5311], 1.022911174),
        ([582.8248, 332.5625, 500.152, 25.6035], 1.022801569),
    ];
    for (rms, printed) in cases {
        let j = cost(rms, MINIMA, WEIGHTS);
        assert!((j - printed).abs() < 5e-10, "J = {j}, portfolio {printed}");
    }
}

#[test]
fn springs_dampers_and_delay_of_the_audi() {
    let r = audi();
    // Portfolio §2.3: k 64.488 / 105.422 N/mm, Cc 13.685 / 19.739 N·s/mm; §2.2: 2.65 m at 100 km/h.
    assert!((r.front.wheel_rate_n_per_m / 1e3 - 64.488).abs() < 5e-4);
    assert!((r.rear.wheel_rate_n_per_m / 1e3 - 105.422).abs() < 5e-4);
    assert!((r.front.critical_damping_ns_per_m / 1e3 - 13.685).abs() < 5e-4);
    assert!((r.rear.critical_damping_ns_per_m / 1e3 - 19.739).abs() < 5e-4);
    assert!((r.wheelbase_m / r.speed_mps - 0.0954).abs() < 5e-5);
    let ride = Ride::of(&r);
    let s = ride.solution.as_ref().unwrap();
    // 0.4·Cc = 5.474 / 7.896 N·s/mm, the theoretical dampers of §2.3 and §2.6.
    assert!((s.theory.metrics.dampers[0] / 1e3 - 5.474).abs() < 5e-4);
    assert!((s.theory.metrics.dampers[1] / 1e3 - 7.896).abs() < 5e-4);
}

#[test]
fn refinement_and_case_numbers_follow_the_portfolio() {
    // Table 3 optima (N·s/mm): Cf 4.1786, 5.5676, 8.6679, 0.8253; Cr 8.4696, 9.8983, 11.259, 8.9002.
    let optimal = [
        [4178.6, 5567.6, 8667.9, 825.3],
        [8469.6, 9898.3, 11259.0, 8900.2],
    ];
    let ranking = Ranking::of(optimal, WEIGHTS, [13685.0, 19739.0], |d| {
        [d[0], d[1], 1.0, 1.0, 0.0, 0.0].map(|v| v + 1.0)
    });
    assert_eq!(ranking.cases.len(), 20);
    let at = |n: usize| ranking.cases[n - 1].dampers;
    assert_eq!(at(1), [4178.6, 8469.6]);
    assert_eq!(at(2), [5567.6, 8469.6]); // Table 8: case 2 is row 5.5676, column 8.4696
    assert_eq!(at(14), [5567.6, 8900.2]);
    // Tables 9 and 10: the intermediate Cf = 4.8731 gives cases 17-20, case 20 at Cr = 8.9002.
    let r = ranking.refinement.unwrap();
    assert_eq!(r.axle, 0);
    assert!((r.value_ns_per_m - 4873.1).abs() < 1e-9);
    assert_eq!(at(17), [r.value_ns_per_m, 8469.6]);
    assert_eq!(at(20), [r.value_ns_per_m, 8900.2]);
    // Table 10's rows: 4.1786, 4.8731, 5.5676, 8.6679, 0.8253.
    let rows: Vec<f64> = ranking.cf_values.iter().map(|(v, _)| *v).collect();
    assert_eq!(rows, vec![4178.6, 4873.1, 5567.6, 8667.9, 825.3]);
    assert_eq!(ranking.cf_values[1].1, Source::Between(0, 1));
}

#[test]
fn the_audi_ranking_is_consistent() {
    let ride = Ride::of(&audi());
    let s = ride.solution.as_ref().unwrap();
    // Each metric's minimum over the cases is its optimum (the diagonal cases hold them), so
    // every case costs at least Σw = 1 and the minima equal Table-3-style optima.
    for (i, o) in s.optima.iter().enumerate() {
        assert!((s.ranking.minima[i] / o.rms - 1.0).abs() < 1e-9, "{i}");
    }
    assert!(s.ranking.cases.iter().all(|c| c.cost >= 1.0 - 1e-12));
    assert!(s.best.cost <= s.theory.metrics.cost);
    assert!(s.best.cost <= s.baseline.cost);
    let mut ranks: Vec<usize> = s.ranking.cases.iter().map(|c| c.rank).collect();
    ranks.sort_unstable();
    assert_eq!(ranks, (1..=s.ranking.cases.len()).collect::<Vec<_>>());
}

#[test]
fn tables_have_the_agreed_ids() {
    let ride = Ride::of(&audi());
    let ids: Vec<&str> = ride.tables.iter().map(|t| t.id.as_str()).collect();
    assert_eq!(
        ids,
        [
            "ride_metrics",
            "ride_optima",
            "ride_ranking",
            "ride_cases",
            "ride_travel",
            "ride_modes",
            "ride_winner",
            "ride_dampers",
            "ride_cost"
        ]
    );
    for t in &ride.tables {
        assert!(
            t.rows.iter().all(|r| r.len() == t.columns.len()),
            "{}",
            t.id
        );
    }
}
