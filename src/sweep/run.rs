//! Solving the points: each one's setup built through the setup layer's `--set` path, solved,
//! and its outputs read; in parallel over the points, the rows in point order.

use std::path::PathBuf;

use indicatif::ProgressBar;
use rayon::prelude::*;

use super::outputs::Outputs;
use super::vary::Vary;
use crate::setup::{DEFAULT_SETUP_TOML, Override, Problems, Setup, SetupFile, parse};
use crate::solve::{Part, Results, Solver};

/// The setup a sweep starts from, as text: every point is this text with its overrides, parsed
/// and checked like `report --set`.
#[derive(Debug, Clone)]
pub struct Base {
    /// The name in messages: the file's path, or `(built-in fs-ev)`.
    pub name: String,
    pub text: String,
    /// Where the setup's relative paths (`tir`, tracks) are read from.
    pub dir: PathBuf,
}

/// One point's row: the varied values, then each output (empty where there is no number), or
/// the reason the point breaks a rule.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub values: Vec<f64>,
    pub outputs: Vec<Option<f64>>,
    pub reason: Option<String>,
}

impl Base {
    /// The text a loaded setup was read from (the built-in default's for it), byte-order mark
    /// left out as the loader leaves it out.
    pub fn of(file: &SetupFile) -> Base {
        let text = file.disk_text.as_deref().unwrap_or(DEFAULT_SETUP_TOML);
        Base {
            name: file.display_name(),
            text: text.strip_prefix('\u{feff}').unwrap_or(text).to_string(),
            dir: file.base_dir(),
        }
    }

    /// The setup at one point: `values[i]` given to `vary[i]` as `--set KEY=VALUE`.
    pub fn at(&self, vary: &[Vary], values: &[f64]) -> Result<Setup, Problems> {
        let overrides: Vec<Override> = vary
            .iter()
            .zip(values)
            .map(|(v, x)| Override {
                key: v.key.to_string(),
                value: x.to_string(),
            })
            .collect();
        parse(&self.name, &self.text, &self.dir, &overrides).map(|(setup, _)| setup)
    }
}

/// What a sweep solves: the base, the varied keys and the outputs.
#[derive(Debug, Clone)]
pub struct Sweep {
    pub base: Base,
    pub vary: Vec<Vary>,
    pub outputs: Outputs,
    /// The second-wave parts the outputs read ([`Outputs::parts_needed`]): the others are
    /// not solved.
    pub parts: Vec<Part>,
}

impl Sweep {
    /// The rows of `points`, in their order whatever the pool: the points are shared out
    /// between the threads of a pool of the sweep's own (`jobs`, or one per core), each
    /// thread with its own solver, so a point whose neighbour changed only some inputs re-runs
    /// only the stages that read them. The pool is not rayon's global one: the solve's own
    /// stages run on threads of their own and hand their parallel parts (the events'
    /// sensitivity table) to the global pool, which must never wait on a sweep's point.
    /// `progress` counts the points solved.
    pub fn rows(
        &self,
        points: &[Vec<f64>],
        jobs: Option<usize>,
        progress: &ProgressBar,
    ) -> Result<Vec<Row>, rayon::ThreadPoolBuildError> {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(jobs.unwrap_or(0))
            .build()?;
        Ok(pool.install(|| {
            points
                .par_iter()
                .map_init(Solver::default, |solver, values| {
                    let row = self.row(solver, values);
                    progress.inc(1);
                    row
                })
                .collect()
        }))
    }

    fn row(&self, solver: &mut Solver, values: &[f64]) -> Row {
        match self.base.at(&self.vary, values) {
            Ok(setup) => Row {
                values: values.to_vec(),
                outputs: self
                    .outputs
                    .values(&solve_point(solver, &setup, &self.parts)),
                reason: None,
            },
            Err(problems) => Row {
                values: values.to_vec(),
                outputs: vec![None; self.outputs.paths.len()],
                reason: Some(reason(&problems)),
            },
        }
    }
}

/// The one place a sweep solves a point: through the solve graph, cached on the part of the
/// setup each stage reads; the first wave and the second wave's `parts`.
fn solve_point(solver: &mut Solver, setup: &Setup, parts: &[Part]) -> Results {
    let mut results = solver.solve_headline(setup);
    solver.solve_parts(&mut results, parts);
    results
}

/// Why a point is not solved, on one line: each problem as `key: message`, joined by `; `.
fn reason(problems: &Problems) -> String {
    problems
        .problems
        .iter()
        .map(|p| format!("{}: {}", p.key, p.message))
        .collect::<Vec<_>>()
        .join("; ")
}
