//! Random setups: valid ones never panic and never give a non-finite derived quantity;
//! invalid ones are refused with a message naming the key.

use proptest::prelude::*;
use trackside::events;
use trackside::handling::roll_study;
use trackside::handling::tables as reason;
use trackside::setup::{self, Kind, Override, SetupError, fields};
use trackside::solve::solve;
use trackside::table::Cell;

/// Indices of the numeric fields and their ranges.
/// Why a cell may be empty in a valid setup: the model has no such output, or the car never
/// reaches that distance or speed.
const STRUCTURAL: &[&str] = &[
    "model has no Mz",
    "model has no Mx",
    "model has no My",
    "no property file",
    "not reached",
    // Tyres: relaxation lengths belong to the transient model only.
    "steady-state model",
    // Tyres: the cost per call is measured by a benchmark, never inside the solve.
    trackside::tyre::tables::COST_MEASURED_BY,
    // Ride: travel is checked, not optimised; a matrix cell off the case list; a mode of the
    // winner's car with no counterpart at the setup's dampers; the J row's sum-only columns.
    "not optimised",
    "not a case",
    "no match",
    "a sum",
    // Handling: what a linear or simulated car may lack by its nature.
    reason::NOT_SIMULATED,
    reason::NO_STEADY_STATE,
    reason::NOT_UNDERSTEER,
    reason::NOT_OVERSTEER,
    reason::UNSTABLE,
    reason::NOT_SETTLED,
    reason::CG_OUTSIDE,
    reason::NO_CROSSING,
    reason::NO_TYRE_CURVE,
    reason::SPUN,
    reason::BEYOND_STABLE_TRIM,
    reason::STABLE_TO_LIMIT,
    reason::NO_STIFFNESS_LEFT,
];

fn numeric_fields() -> Vec<(usize, f64, f64)> {
    fields()
        .iter()
        .enumerate()
        .filter_map(|(i, f)| match f.kind {
            Kind::Real { min, max, .. } | Kind::OptionalReal { min, max, .. } => {
                Some((i, min, max))
            }
            _ => None,
        })
        .collect()
}

fn overrides(picks: &[(usize, f64)]) -> Vec<Override> {
    let numeric = numeric_fields();
    picks
        .iter()
        .map(|(pick, t)| {
            let (i, min, max) = numeric[pick % numeric.len()];
            Override {
                key: fields()[i].key.to_string(),
                value: format!("{}", min + t * (max - min)),
            }
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn in_range_values_solve_to_finite_numbers_or_name_the_rule(
        picks in prop::collection::vec((0usize..1000, 0.0f64..=1.0), 1..12)
    ) {
        match setup::builtin(&overrides(&picks)) {
            Ok(file) => {
                let results = solve(&file.setup);
                // An event without a time says why in the words of the analysis that has none
                // (the limits' skidpad, the laps).
                let times = &results.events.times;
                let upstream: Vec<&String> = [
                    times.skidpad_s.as_ref().err(),
                    times.autocross_s.as_ref().err(),
                    times.endurance.as_ref().err(),
                ]
                .into_iter()
                .flatten()
                .collect();
                for table in results.tables() {
                    for row in &table.rows {
                        for cell in row {
                            // A quantity of a valid setup is always a finite number; a cell
                            // is missing only where the model or sweep has no such output.
                            match cell {
                                Cell::Number(v) => prop_assert!(v.is_finite(), "{row:?}"),
                                // The limits say in their own words where a car has none
                                // (a speed it cannot hold, a top speed below the diagram's
                                // lowest); `tests/suite/limits.rs` checks those reasons.
                                // The laps too (a car that cannot move off, say), on the
                                // limits' car; `tests/suite/lap.rs` checks theirs. The roll study
                                // has no understeer gradient at 1 g for a car that never
                                // reaches 1 g.
                                Cell::Missing { missing } => prop_assert!(
                                    STRUCTURAL.contains(&missing.as_str())
                                        || table.id.starts_with("limits_")
                                        || (table.id.starts_with("events")
                                            && (events::reason::ALL.contains(&missing.as_str())
                                                || upstream.contains(&missing)))
                                        || (table.id.starts_with("lap_")
                                            && !missing.contains("NaN"))
                                        || (table.id == "handling_roll_study"
                                            && missing == roll_study::BELOW_1G),
                                    "missing value: {row:?}"
                                ),
                                Cell::Text(_) | Cell::Count(_) => {}
                            }
                        }
                    }
                }
            }
            Err(SetupError::Invalid(p)) => {
                prop_assert!(!p.problems.is_empty());
                for problem in &p.problems {
                    prop_assert!(trackside::setup::field(&problem.key).is_some(), "{problem:?}");
                }
            }
            Err(e) => prop_assert!(false, "unexpected {e}"),
        }
    }

    #[test]
    fn out_of_range_values_are_refused_with_the_key_and_range(
        pick in 0usize..1000, below in any::<bool>(), by in 1e-6f64..1e6
    ) {
        let numeric = numeric_fields();
        let (i, min, max) = numeric[pick % numeric.len()];
        let value = if below { min - by * (1.0 + min.abs()) } else { max + by * (1.0 + max.abs()) };
        let key = fields()[i].key;
        let err = setup::builtin(&[Override { key: key.into(), value: format!("{value}") }]).err();
        let text = err.map(|e| e.to_string()).unwrap_or_default();
        prop_assert!(text.contains(&format!("--set {key}: ")) && text.contains("out of range; allowed"), "{text}");
    }

    #[test]
    fn any_text_for_any_key_is_an_answer_not_a_panic(pick in 0usize..1000, text in ".{0,12}") {
        let f = &fields()[pick % fields().len()];
        let _ = f.parse(&text);
        let _ = setup::builtin(&[Override { key: f.key.into(), value: text }]);
    }
}
