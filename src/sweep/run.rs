//! Solving the points: each one's setup written into the base setup and checked (or, where a
//! check refuses it, built the `--set` way for its words), solved, and its outputs read; in
//! parallel over the points, the rows in point order.

use std::path::{Path, PathBuf};

use indicatif::ProgressBar;
use rayon::prelude::*;

use super::outputs::Outputs;
use super::solved::Solved;
use super::vary::Vary;
use crate::setup::files::attach;
use crate::setup::rules::broken_rules;
use crate::setup::{DEFAULT_SETUP_TOML, Override, Problems, Setup, SetupFile, field, parse};
use crate::solve::{Needs, Part, Results, Solver};

/// The setup a sweep starts from: its text, every point being this text with its overrides,
/// parsed and checked like `report --set`; and that text's setup, the short way to a point
/// that breaks no rule.
#[derive(Debug, Clone)]
pub struct Base {
    /// The name in messages: the file's path, or `(built-in fs-ev)`.
    pub name: String,
    pub text: String,
    /// Where the setup's relative paths (`tir`, tracks) are read from.
    pub dir: PathBuf,
    /// `text` parsed and checked, with its files.
    setup: Setup,
}

/// `base` (a setup that breaks no rule, its files read from `dir`) with `values[i]` given to
/// `keys[i]`, each parsed and checked as `--set` parses it, the rules between keys and the
/// files checked again; `None` when any refuses it.
pub fn written(base: &Setup, dir: &Path, keys: &[&str], values: &[f64]) -> Option<Setup> {
    let mut setup = base.clone();
    for (key, x) in keys.iter().zip(values) {
        let f = field(key)?;
        let value = f.parse(&x.to_string()).ok()?;
        f.apply(&mut setup, value);
    }
    let files = attach(&mut setup, dir);
    (files.is_empty() && broken_rules(&setup).is_empty()).then_some(setup)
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
            setup: file.setup.clone(),
        }
    }

    /// The setup at one point: `values[i]` given to `vary[i]` as `--set KEY=VALUE`. A point
    /// that breaks no rule is the base's setup with the values written in, each parsed and
    /// checked as `--set` parses it, the rules between keys and the files checked again;
    /// one that breaks a rule goes the `--set` way, for its words ([`Base::parsed`]).
    pub fn at(&self, vary: &[Vary], values: &[f64]) -> Result<Setup, Problems> {
        match self.written(vary, values) {
            Some(setup) => Ok(setup),
            None => self.parsed(vary, values),
        }
    }

    /// The base's setup with the point's values written in; `None` when a value, a rule
    /// between keys or a file refuses it.
    fn written(&self, vary: &[Vary], values: &[f64]) -> Option<Setup> {
        let keys: Vec<&str> = vary.iter().map(|v| v.key).collect();
        written(&self.setup, &self.dir, &keys, values)
    }

    /// The setup at one point the `--set` way: the base's text parsed with the values as
    /// overrides and checked whole.
    pub fn parsed(&self, vary: &[Vary], values: &[f64]) -> Result<Setup, Problems> {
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
    /// The first wave's analyses the outputs are written from: the others are not re-run.
    pub needs: Needs,
    /// The second-wave parts the outputs read ([`Outputs::parts_needed`]): the others are
    /// not solved.
    pub parts: Vec<Part>,
    /// The base setup solved whole: each thread's solver starts as a copy, so its first point
    /// re-runs only what the outputs need of what that point changed.
    warm: Solver,
}

impl Sweep {
    /// A sweep of `base` (`solved`: its setup solved) over `vary`, solving what `outputs`
    /// read.
    pub fn new(base: Base, vary: Vec<Vary>, outputs: Outputs, solved: Solved) -> Sweep {
        Sweep {
            base,
            vary,
            needs: Needs::of_sections(&outputs.sections()),
            parts: outputs.parts_needed(&solved),
            outputs,
            warm: solved.solver,
        }
    }

    /// The rows of `points`, in their order whatever the pool: the points are shared out
    /// between the threads of a pool of the sweep's own (`jobs`, or one per core), each
    /// thread with its own solver (a copy of the base's), so a point whose neighbour changed
    /// only some inputs re-runs only the stages that read them. The pool is not rayon's global
    /// one: the solve's own stages run on threads of their own and hand their parallel parts
    /// (the events' sensitivity table) to the global pool, which must never wait on a sweep's
    /// point.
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
                .map_init(
                    || self.warm.clone(),
                    |solver, values| {
                        let row = self.row(solver, values);
                        progress.inc(1);
                        row
                    },
                )
                .collect()
        }))
    }

    fn row(&self, solver: &mut Solver, values: &[f64]) -> Row {
        match self.base.at(&self.vary, values) {
            Ok(setup) => Row {
                values: values.to_vec(),
                outputs: self
                    .outputs
                    .values(&solve_point(solver, &setup, self.needs, &self.parts)),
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
/// setup each stage reads; the first wave's analyses the outputs need and the second wave's
/// `parts`.
pub fn solve_point(solver: &mut Solver, setup: &Setup, needs: Needs, parts: &[Part]) -> Results {
    let mut results = solver.solve_needed(setup, needs);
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
