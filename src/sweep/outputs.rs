//! `--outputs LIST`: the numbers a sweep writes for each point, named by their paths in
//! `report --json` (`accel.t_75m_event_s`); by default the headline figures.

use std::collections::BTreeSet;

use serde_json::{Map, Value as Json};

use super::Solved;
use crate::headline::{HEADLINES, number_at};
use crate::report::{SECTIONS, section_json};
use crate::setup::problem::did_you_mean;
use crate::solve::{Part, Results};

/// The outputs of a sweep, in column order.
#[derive(Debug, Clone, PartialEq)]
pub struct Outputs {
    pub paths: Vec<String>,
}

impl Outputs {
    /// The paths asked for (comma separated), or the headline figures. A headline figure is
    /// always known (a setup whose track cannot be read has no lap time, and says why); any
    /// other path must name a number (or a value the base setup leaves empty) in one of the
    /// report's analysis objects of `base`, the base setup's solve. Every unknown path is
    /// named with the nearest known one.
    pub fn choose(list: Option<&str>, base: &Results) -> Result<Outputs, Vec<String>> {
        let paths: Vec<String> = match list {
            None => HEADLINES.iter().map(|h| h.path.to_string()).collect(),
            Some(list) => list.split(',').map(|p| p.trim().to_string()).collect(),
        };
        let known = number_paths(base);
        let mut problems = Vec::new();
        let mut seen = BTreeSet::new();
        for path in &paths {
            if !seen.insert(path.as_str()) {
                problems.push(format!("--outputs {path}: named twice"));
            } else if !known.contains(path) && !HEADLINES.iter().any(|h| h.path == path) {
                let near = did_you_mean(path, known.iter().map(String::as_str));
                problems.push(match near {
                    Some(n) => format!("--outputs {path}: no such number; did you mean `{n}`?"),
                    None => format!("--outputs {path}: no such number"),
                });
            }
        }
        if problems.is_empty() {
            return Ok(Outputs { paths });
        }
        let headlines: Vec<&str> = HEADLINES.iter().map(|h| h.path).collect();
        problems.push(format!(
            "the outputs are the number paths of `trackside report --json` under {}; \
             the headline figures: {}",
            SECTIONS.join(", "),
            headlines.join(", ")
        ));
        Err(problems)
    }

    /// The report's analysis objects these outputs read, in report order.
    pub fn sections(&self) -> Vec<&'static str> {
        SECTIONS
            .iter()
            .copied()
            .filter(|s| self.paths.iter().any(|p| p.split('.').next() == Some(*s)))
            .collect()
    }

    /// The second-wave parts these outputs read: each part whose landing moves an output or
    /// gives it a value, found by landing the parts of the base setup's second wave one by one
    /// on a copy of its first wave (`solved.headline`), from a copy of its solver, whose
    /// stages are all current. A sweep solves the first wave and these parts only.
    pub fn parts_needed(&self, solved: &Solved) -> Vec<Part> {
        // Each part solved again on a copy of the first wave, from the solver's current
        // stages: cheap, and the outputs it moves are the ones it writes.
        let mut solver = solved.solver.clone();
        let mut results = solved.headline.clone();
        let mut needed = Vec::new();
        loop {
            let before = self.values(&results);
            let Some(part) = solver.solve_next(&mut results) else {
                return needed;
            };
            if self.values(&results) != before {
                needed.push(part);
            }
        }
    }

    /// Each output's value at one point; `None` where the report has no number there.
    pub fn values(&self, results: &Results) -> Vec<Option<f64>> {
        let report: Map<String, Json> = self
            .sections()
            .into_iter()
            .map(|s| (s.to_string(), section_json(results, s)))
            .collect();
        let report = Json::Object(report);
        self.paths.iter().map(|p| number_at(&report, p)).collect()
    }
}

/// Every path of the analysis objects that holds a number or nothing (null): what an output
/// may name.
fn number_paths(results: &Results) -> BTreeSet<String> {
    let mut paths = BTreeSet::new();
    for section in SECTIONS {
        collect(&section_json(results, section), section, &mut paths);
    }
    paths
}

fn collect(node: &Json, path: &str, into: &mut BTreeSet<String>) {
    match node {
        Json::Number(_) | Json::Null => {
            into.insert(path.to_string());
        }
        Json::Object(map) => {
            for (key, value) in map {
                collect(value, &format!("{path}.{key}"), into);
            }
        }
        Json::Array(items) => {
            for (i, value) in items.iter().enumerate() {
                collect(value, &format!("{path}.{i}"), into);
            }
        }
        Json::Bool(_) | Json::String(_) => {}
    }
}

#[cfg(test)]
mod wave_tests {
    use super::*;
    use crate::solve::solve;

    #[test]
    fn an_output_needs_the_parts_that_move_it_only() {
        let setup = crate::setup::builtin(&[]).unwrap().setup;
        let solved = Solved::of(&setup);
        let whole = solve(&setup);
        assert_eq!(
            solved.whole.tables().len(),
            whole.tables().len(),
            "solved whole, every part's tables are there"
        );
        let of = |list: &str| Outputs::choose(Some(list), &solved.whole).unwrap();
        assert_eq!(of("accel.t_75m_event_s").parts_needed(&solved), []);
        assert_eq!(
            of("events.points_total").parts_needed(&solved),
            [Part::Laps]
        );
        assert_eq!(
            of("accel.best_target_slip").parts_needed(&solved),
            [Part::AccelStudies]
        );
        let headlines = Outputs::choose(None, &whole).unwrap();
        assert_eq!(headlines.parts_needed(&solved), [Part::Laps]);
    }
}
