//! `trackside sweep [SETUP] --vary KEY=FROM:TO:N... [--method grid|lhs --samples N]
//! [--seed S] [--outputs LIST] --out FILE.csv [--jobs N] [--shard I/N]`: the setup solved at
//! every point of a grid or a Latin hypercube, one CSV row per point (see [`crate::sweep`]).

use std::path::Path;

use super::{INVALID, USAGE, complain, open, print_out, warn_tracks};
use crate::export::table_csv;
use crate::file_io::{atomic_write, write_target};
use crate::sweep::{self, Base, Method, Outputs, Shard, Solved, Sweep, Vary};
use crate::text::printable;

/// The seed of a Latin hypercube when `--seed` is not given.
pub const DEFAULT_SEED: u64 = 1;

/// What `sweep` was asked, as typed (checked by [`run`]).
pub struct Request<'a> {
    pub setup: Option<&'a Path>,
    pub vary: &'a [String],
    /// `--method lhs`.
    pub lhs: bool,
    pub samples: Option<usize>,
    pub seed: Option<u64>,
    pub outputs: Option<&'a str>,
    pub out: &'a Path,
    pub jobs: Option<usize>,
    pub shard: Option<&'a str>,
}

pub fn run(request: &Request) -> u8 {
    let method = match (request.lhs, request.samples, request.seed) {
        (true, Some(samples), seed) => Method::Lhs {
            samples,
            seed: seed.unwrap_or(DEFAULT_SEED),
        },
        (true, None, _) => {
            complain("--method lhs needs --samples N, the number of points");
            return USAGE;
        }
        (false, None, None) => Method::Grid,
        (false, _, _) => {
            complain("--samples and --seed are for --method lhs; a grid's points are its N values");
            return USAGE;
        }
    };
    let (vary, shard) = match (varies(request.vary), shard(request.shard)) {
        (Ok(vary), Ok(shard)) => (vary, shard),
        (Err(code), _) | (_, Err(code)) => return code,
    };
    let points = match sweep::points(&vary, method) {
        Ok(points) => points,
        Err(message) => {
            complain(message);
            return INVALID;
        }
    };
    // The base setup as it stands: it must load, and its solve tells which outputs exist.
    let Ok(file) = open(request.setup, &[]) else {
        return INVALID;
    };
    warn_tracks(&file);
    let solved = Solved::of(&file.setup);
    let outputs = match Outputs::choose(request.outputs, &solved.whole) {
        Ok(outputs) => outputs,
        Err(problems) => {
            problems.iter().for_each(complain);
            return INVALID;
        }
    };
    if let Err(e) = write_target(request.out, false) {
        complain(format!("{}: cannot write: {e}", request.out.display()));
        return INVALID;
    }
    let sweep = Sweep::new(Base::of(&file), vary, outputs, solved);
    let mine: Vec<Vec<f64>> = points
        .into_iter()
        .enumerate()
        .filter(|(k, _)| shard.holds(*k))
        .map(|(_, p)| p)
        .collect();
    let progress = sweep::bar(mine.len());
    let rows = match sweep.rows(&mine, request.jobs, &progress) {
        Ok(rows) => rows,
        Err(e) => {
            complain(format!("cannot start the sweep's threads: {e}"));
            return INVALID;
        }
    };
    progress.finish_and_clear();
    let broken = rows.iter().filter(|r| r.reason.is_some()).count();
    let text = match table_csv(&sweep::table(&sweep, rows)) {
        Ok(text) => text,
        Err(e) => {
            complain(format!("{}: cannot write: {e}", request.out.display()));
            return INVALID;
        }
    };
    if let Err(e) = atomic_write(request.out, text.as_bytes(), false) {
        complain(format!("{}: cannot write: {e}", request.out.display()));
        return INVALID;
    }
    print_out(&printable(&format!(
        "wrote {}: {} points, {broken} breaking a rule\n",
        request.out.display(),
        mine.len()
    )))
}

/// Every `--vary`, each problem named.
fn varies(texts: &[String]) -> Result<Vec<Vary>, u8> {
    let mut vary: Vec<Vary> = Vec::new();
    let mut bad = false;
    for text in texts {
        match Vary::parse(text) {
            Ok(v) if vary.iter().any(|w| w.key == v.key) => {
                complain(format!("--vary {}: varied twice", v.key));
                bad = true;
            }
            Ok(v) => vary.push(v),
            Err(message) => {
                complain(format!("--vary {message}"));
                bad = true;
            }
        }
    }
    if bad { Err(INVALID) } else { Ok(vary) }
}

fn shard(text: Option<&str>) -> Result<Shard, u8> {
    text.map_or(Ok(Shard::ALL), |t| {
        Shard::parse(t).map_err(|message| {
            complain(format!("--shard {message}"));
            INVALID
        })
    })
}
