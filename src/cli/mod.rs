//! The headless commands behind `trackside check | report | export | plot | new | keys`.
//! Each returns the process exit code: 0 ok, 1 invalid input, 2 usage. Everything printed
//! that comes from the user (names, paths, quoted values) goes through [`printable`].

use std::fmt::Display;
use std::io::Write;
use std::path::Path;

use crate::baseline::{Baseline, Source};
use crate::file_io;
use crate::setup::{self, DEFAULT_SETUP_TOML, Override, SetupFile, fields};
use crate::solve::solve;
use crate::text::printable;
use crate::{export, report};

pub mod sweep;
pub mod tyre_eval;

pub const OK: u8 = 0;
pub const INVALID: u8 = 1;
pub const USAGE: u8 = 2;

/// Prints a message to stderr, control characters escaped.
fn complain(message: impl Display) {
    eprintln!("{}", printable(&message.to_string()));
}

/// The `--set KEY=VALUE` arguments; each one without `=` is named, and the exit code is 1.
pub fn overrides(args: &[String]) -> Result<Vec<Override>, u8> {
    let (good, bad): (Vec<_>, Vec<_>) = args
        .iter()
        .map(|a| a.parse::<Override>())
        .partition(Result::is_ok);
    if bad.is_empty() {
        return Ok(good.into_iter().filter_map(Result::ok).collect());
    }
    for message in bad.into_iter().filter_map(Result::err) {
        complain(format!("--set {message}"));
    }
    Err(INVALID)
}

/// Loads a setup (or the built-in default), printing what is wrong on failure.
pub fn open(path: Option<&Path>, overrides: &[Override]) -> Result<SetupFile, u8> {
    setup::load_or_builtin(path, overrides).map_err(|e| {
        complain(e);
        INVALID
    })
}

/// `--baseline OTHER.toml | git:REV` of the workbench opening `file`: loaded and checked,
/// printing what is wrong (as `check` does) on failure.
pub fn baseline(argument: Option<&str>, file: &SetupFile) -> Result<Option<Baseline>, u8> {
    let Some(argument) = argument else {
        return Ok(None);
    };
    crate::baseline::load(&Source::of(argument), file.path.as_deref())
        .map(Some)
        .map_err(|e| {
            complain(e);
            INVALID
        })
}

/// `--track FILE`: the track read (relative to the working folder, or a shipped track's name)
/// and selected for the lap; a file that is missing or not a track exits 1.
fn select_track(mut file: SetupFile, track: Option<&Path>) -> Result<SetupFile, u8> {
    let Some(track) = track else {
        return Ok(file);
    };
    let value = track.to_string_lossy();
    match crate::track::read::resolve(&value, Path::new("."), file.setup.events.skidpad_radius_m) {
        Ok(shape) => {
            file.setup.events.tracks.selected = Some(std::sync::Arc::new(shape));
            Ok(file)
        }
        Err(e) => {
            complain(format!("--track: {e}"));
            Err(INVALID)
        }
    }
}

/// The event tracks of a setup that could not be read: the lap says so, the other analyses
/// run; `report` and `export` name them on stderr too.
fn track_problems(file: &SetupFile) -> Vec<String> {
    let tracks = &file.setup.events.tracks;
    [&tracks.autocross, &tracks.endurance]
        .into_iter()
        .filter_map(|t| t.as_ref()?.as_ref().err().cloned())
        .collect()
}

fn warn_tracks(file: &SetupFile) {
    for problem in track_problems(file) {
        complain(format!("{}: {problem}", file.display_name()));
    }
}

/// `trackside check SETUP...`: every problem of every file; exit 1 if any.
pub fn check(paths: &[std::path::PathBuf]) -> u8 {
    let mut code = OK;
    for path in paths {
        match setup::load(path, &[]) {
            Ok(file) if !track_problems(&file).is_empty() => {
                warn_tracks(&file);
                code = INVALID;
            }
            Ok(file) => println!(
                "{}",
                printable(&format!(
                    "{}: ok ({})",
                    path.display(),
                    file.setup.meta.name
                ))
            ),
            Err(e) => {
                complain(e);
                code = INVALID;
            }
        }
    }
    code
}

/// `trackside report [SETUP] [--json] [--set KEY=VALUE]...`.
/// What `report` prints: everything, or the headline figures, or some tables (or both).
pub struct ReportRequest<'a> {
    pub json: bool,
    pub set: &'a [String],
    /// `--table ID`, in the order given; none: every table (unless `summary`).
    pub tables: &'a [String],
    pub summary: bool,
    /// `--track FILE`: the selected lap's track.
    pub track: Option<&'a Path>,
}

pub fn report(path: Option<&Path>, request: &ReportRequest) -> u8 {
    let file = match overrides(request.set)
        .and_then(|o| open(path, &o))
        .and_then(|f| select_track(f, request.track))
    {
        Ok(f) => f,
        Err(code) => return code,
    };
    warn_tracks(&file);
    let results = solve(&file.setup);
    let known: Vec<&str> = results.tables().iter().map(|t| t.id.as_str()).collect();
    let unknown: Vec<&String> = request
        .tables
        .iter()
        .filter(|id| !known.contains(&id.as_str()))
        .collect();
    if !unknown.is_empty() {
        for id in unknown {
            complain(format!("--table {id}: no such table"));
        }
        complain(format!("the tables are: {}", known.join(", ")));
        return INVALID;
    }
    let selection = report::Selection {
        tables: request.tables,
        summary: request.summary,
    };
    let text = if request.json {
        let json = report::json_selected(&file, &results, &selection);
        serde_json::to_string_pretty(&json).unwrap_or_default() + "\n"
    } else {
        report::text_selected(&file, &results, &selection)
    };
    print_out(&text)
}

/// `trackside compare BASE OTHER [--json]`: the keys that differ, then every headline figure
/// of both with the difference; exit 0 whatever differs.
pub fn compare(base: &Path, other: &Path, json: bool) -> u8 {
    let (base, other) = match (open(Some(base), &[]), open(Some(other), &[])) {
        (Ok(b), Ok(o)) => (b, o),
        (Err(code), _) | (_, Err(code)) => return code,
    };
    let report_of = |file: &SetupFile| report::json(file, &solve(&file.setup));
    let changed = crate::compare::changed_keys(&base.setup, &other.setup);
    let figures = crate::compare::figures(&report_of(&base), &report_of(&other));
    let text = if json {
        let doc = crate::compare::json(&changed, &figures);
        serde_json::to_string_pretty(&doc).unwrap_or_default() + "\n"
    } else {
        report::compare_text(&base, &other, &changed, &figures)
    };
    print_out(&text)
}

/// `trackside export [SETUP] --out DIR [--set KEY=VALUE]... [--track FILE]`.
pub fn export(path: Option<&Path>, out: &Path, set: &[String], track: Option<&Path>) -> u8 {
    let file = match overrides(set)
        .and_then(|o| open(path, &o))
        .and_then(|f| select_track(f, track))
    {
        Ok(f) => f,
        Err(code) => return code,
    };
    warn_tracks(&file);
    match export::export(&solve(&file.setup), out) {
        Ok(files) => {
            let list: String = files.iter().map(|f| format!("{}\n", f.display())).collect();
            print_out(&printable(&list))
        }
        Err(e) => {
            complain(format!("{}: cannot export: {e}", out.display()));
            INVALID
        }
    }
}

/// `trackside plot [SETUP] --out DIR [--set KEY=VALUE]... [--track FILE]`: every chart as
/// SVG, with the same checks and refusals as `export`.
pub fn plot(path: Option<&Path>, out: &Path, set: &[String], track: Option<&Path>) -> u8 {
    let file = match overrides(set)
        .and_then(|o| open(path, &o))
        .and_then(|f| select_track(f, track))
    {
        Ok(f) => f,
        Err(code) => return code,
    };
    warn_tracks(&file);
    let name = printable(&file.setup.meta.name);
    match crate::plot::plot(&solve(&file.setup), &name, out) {
        Ok(files) => {
            let list: String = files.iter().map(|f| format!("{}\n", f.display())).collect();
            print_out(&printable(&list))
        }
        Err(e) => {
            complain(format!("{}: cannot plot: {e}", out.display()));
            INVALID
        }
    }
}

/// `trackside new PATH [--force]`: the default setup, with its comments.
pub fn new(path: &Path, force: bool) -> u8 {
    if file_io::is_taken(path) && !force {
        complain(format!(
            "{}: exists; pass --force to overwrite it",
            path.display()
        ));
        return INVALID;
    }
    match file_io::atomic_write(path, DEFAULT_SETUP_TOML.as_bytes(), false) {
        Ok(()) => {
            println!("{}", printable(&format!("wrote {}", path.display())));
            OK
        }
        Err(e) => {
            complain(format!("{}: cannot write: {e}", path.display()));
            INVALID
        }
    }
}

/// `trackside tyre eval --grid IN.csv [--tir FILE | --setup SETUP [--axle A]] [--model M]
/// [--out OUT.csv]`: one tyre model on a grid of operating points (see [`tyre_eval`]).
pub fn tyre_eval(request: &tyre_eval::Request) -> u8 {
    tyre_eval::run(request)
}

/// `trackside sweep [SETUP] --vary KEY=FROM:TO:N... --out FILE.csv ...`: the setup solved at
/// every point of a grid or a Latin hypercube (see [`sweep`]).
pub fn sweep(request: &sweep::Request) -> u8 {
    sweep::run(request)
}

/// `trackside keys`: every setup key as a Markdown table (the README's setup reference).
pub fn keys() -> u8 {
    let default = setup::builtin(&[]).map(|f| f.setup).ok();
    let mut out =
        String::from("| key | unit | range | default (fs-ev) | meaning |\n|---|---|---|---|---|\n");
    for f in fields() {
        let value = default
            .as_ref()
            .map(|s| f.value(s).display())
            .unwrap_or_default();
        let required = if f.is_required() { "" } else { " (optional)" };
        out += &format!(
            "| `{}` | {} | {} | {} | {}{required} |\n",
            f.key,
            f.unit,
            f.range_summary(),
            value,
            f.label
        );
    }
    print_out(&out)
}

/// Prints to stdout; a closed pipe (`| head`) is not an error worth a panic.
fn print_out(text: &str) -> u8 {
    match write_stdout(text) {
        Ok(()) => OK,
        Err(e) => {
            complain(format!("cannot write output: {e}"));
            INVALID
        }
    }
}

/// Writes to stdout, the one way every command prints its output; a closed pipe (`| head`)
/// is not an error.
fn write_stdout(text: &str) -> std::io::Result<()> {
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e),
        _ => Ok(()),
    }
}
