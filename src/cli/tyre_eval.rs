//! `trackside tyre eval`: one tyre model evaluated on a grid of operating points, CSV in and
//! CSV out, for scripts (DESIGN.md, "CLI contract").
//!
//! ```text
//! trackside tyre eval --grid IN.csv [--tir FILE | --setup SETUP [--axle front|rear]]
//!                     [--model mf|simple|fiala|brush] [--out OUT.csv]
//! ```
//!
//! # The grid
//!
//! A CSV file (comma separated, `.` decimals) whose first line is the header. It has the
//! columns `Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps` and optionally `P_Pa`, in any order; any
//! other column is an error naming it, and so is a missing or repeated one. Spaces around
//! names and values are ignored and blank lines are skipped. Every cell of the five required
//! columns must be a finite number (`nan` and `inf` are refused) within its column's physical
//! range ([`limits::LIMITS`]: |Fz| ≤ 100 kN, |κ| ≤ 1.5, |α| ≤ π/2, |γ| ≤ 0.5 rad,
//! |Vx| ≤ 200 m/s). A `P_Pa` cell may be empty; when it is given it must lie in 1e4..=1e6 Pa.
//!
//! * Axes ISO-W (TYDEX W), SI units: load N (positive pushes the tyre onto the road), slip
//!   ratio κ (positive when driving), slip and inclination angles in rad, wheel-centre speed
//!   m/s, inflation pressure Pa.
//! * A negative or zero `Fz_N` (down to -1e5 N) is accepted: the wheel is off the ground and
//!   every model gives zero force.
//! * An empty or absent `P_Pa` means "not given": with `--tir` the model uses its own nominal
//!   pressure (the file's INFLPRES); with a setup, the setup's `tyres.pressure_bar`, as the
//!   workbench does. Only the Magic Formula uses the pressure.
//!
//! A bad cell is reported as `FILE:LINE: COLUMN: "VALUE" is not a number` or
//! `FILE:LINE: COLUMN: 1e300 is out of range; allowed -1.5..=1.5` (lines count from 1, the
//! header being line 1); every problem is listed, up to [`MAX_PROBLEMS`].
//!
//! # The tyre
//!
//! * `--tir FILE`: a property file. `--model` defaults to `mf`; `fiala` and `brush` are matched
//!   to the file's Magic Formula at its nominal load FNOMIN (free rolling, κ = α = γ = 0,
//!   [`CURVE_SPEED_MPS`], the file's pressure), with the file's UNLOADED_RADIUS,
//!   VERTICAL_STIFFNESS and VERTICAL_DAMPING as the carcass ([`crate::tyre::matched`]).
//!   `simple` is a usage error: a property file has no simple Magic Formula coefficients.
//! * `--setup SETUP`, or neither flag for the built-in default setup: the tyre of `--axle`
//!   (default `front`) as the setup defines it ([`AxleTyres`]). `--model` defaults to the
//!   setup's `tyres.model`; `mf` needs `tyres.<axle>.tir`; `fiala` and `brush` are the setup's
//!   matched tyres (matched at the axle's static wheel load).
//!
//! # The output
//!
//! CSV to `--out` (written atomically: the whole file or nothing) or to stdout. One header row:
//! the input columns in the order `Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps` (then `P_Pa` if the
//! grid has it, its cells as given, empty ones empty), then `Fx_N,Fy_N,Mz_Nm,Mx_Nm,My_Nm`.
//! One row per grid row, in the grid's order. A cell is empty where the model has no such
//! output (the simple MF has no moments; Fiala has no Mx; Brush has neither Mx nor My).
//! Numbers are printed with the fewest digits that read back to the same `f64`, in exponent
//! form (`1.5e-7`) below 1e-5 and from 1e16 in magnitude; zero is printed `0`. No NaN or
//! infinity is ever written: an output the model cannot give as a finite number (a property
//! file whose coefficients divide by zero, say) is an empty cell.
//!
//! # Exit codes and messages
//!
//! 0 ok; 1 invalid input data (grid, setup or property file, or the output cannot be written);
//! 2 usage (flags that do not go together, `--model simple` with `--tir`; clap reports its own
//! usage errors with 2 as well). Errors go to stderr, each line prefixed
//! `trackside tyre eval: ` and with its control characters escaped ([`printable`]); nothing
//! is written to the output when there is an error.

mod limits;

use std::collections::HashMap;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::setup::{self, choice::TyreModel};
use crate::text::printable;
use crate::tyre::axle::{Axle, AxleTyres, CURVE_SPEED_MPS};
use crate::tyre::matched::{self, Carcass};
use crate::tyre::mf::MagicFormula;
use crate::tyre::tir::PropertyFile;
use crate::tyre::{Forces, Operating, Tyre};

/// What every message line starts with.
pub const PREFIX: &str = "trackside tyre eval: ";

use super::{INVALID, OK, USAGE};

/// The grid columns every row needs, in output order.
pub const REQUIRED_COLUMNS: [&str; 5] = ["Fz_N", "kappa", "alpha_rad", "gamma_rad", "Vx_mps"];
/// The optional pressure column.
pub const PRESSURE_COLUMN: &str = "P_Pa";
/// The columns the output adds.
pub const OUTPUT_COLUMNS: [&str; 5] = ["Fx_N", "Fy_N", "Mz_Nm", "Mx_Nm", "My_Nm"];
/// Grid problems listed before the rest are left out.
pub const MAX_PROBLEMS: usize = 20;

/// Where the tyre comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// A property file.
    Tir(PathBuf),
    /// A setup file, or the built-in default setup (`None`), and the axle whose tyre is used.
    Setup(Option<PathBuf>, Axle),
}

/// One `trackside tyre eval` invocation.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    pub grid: PathBuf,
    pub source: Source,
    /// `None`: the source's own model (`mf` for a property file, `tyres.model` for a setup).
    pub model: Option<TyreModel>,
    /// `None`: stdout.
    pub out: Option<PathBuf>,
}

/// Why the command failed: the message lines (without the prefix) and the exit code.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Failure {
    pub code: u8,
    pub lines: Vec<String>,
}

impl Failure {
    fn invalid(message: impl Into<String>) -> Failure {
        Failure {
            code: INVALID,
            lines: vec![message.into()],
        }
    }

    fn usage(message: impl Into<String>) -> Failure {
        Failure {
            code: USAGE,
            lines: vec![message.into()],
        }
    }

    /// Each line of a multi-line message (a setup's or a property file's problems) on its own.
    fn invalid_text(text: &str) -> Failure {
        Failure {
            code: INVALID,
            lines: text.lines().map(str::to_string).collect(),
        }
    }
}

/// A checked grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Whether the grid has a `P_Pa` column (the output repeats it only then).
    pub has_pressure: bool,
    /// One operating point per row; `pressure_pa` is `None` where the cell is empty or the
    /// grid has no `P_Pa` column.
    pub points: Vec<Operating>,
}

/// The model to evaluate and the pressure used where a row gives none.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluator {
    pub tyre: Tyre,
    /// `None`: the model's own nominal pressure.
    pub default_pressure_pa: Option<f64>,
}

/// Runs the command; prints the CSV or the errors and returns the exit code.
pub fn run(request: &Request) -> u8 {
    match evaluate(request).and_then(|csv| write_output(request.out.as_deref(), &csv)) {
        Ok(()) => OK,
        Err(failure) => {
            let mut stderr = std::io::stderr().lock();
            for line in &failure.lines {
                let _ = writeln!(stderr, "{PREFIX}{}", printable(line));
            }
            failure.code
        }
    }
}

/// The output CSV of a request, or why there is none.
pub fn evaluate(request: &Request) -> Result<String, Failure> {
    // Usage first: a wrong combination of flags is reported before any file is read.
    if matches!(request.source, Source::Tir(_)) && request.model == Some(TyreModel::Simple) {
        return Err(Failure::usage(
            "--model simple needs --setup: a property file has no simple Magic Formula \
             coefficients (use --setup SETUP --model simple, or --model mf|fiala|brush with --tir)",
        ));
    }
    let evaluator = evaluator(&request.source, request.model)?;
    let grid = read_grid(&request.grid)?;
    Ok(render(&grid, &evaluator))
}

/// The tyre model a source and `--model` choice give.
pub fn evaluator(source: &Source, model: Option<TyreModel>) -> Result<Evaluator, Failure> {
    match source {
        Source::Tir(path) => {
            let mf = read_tir(path)?;
            let tyre = match model.unwrap_or(TyreModel::Mf) {
                TyreModel::Mf => Tyre::Mf(mf),
                TyreModel::Simple => {
                    return Err(Failure::usage(
                        "--model simple needs --setup: a property file has no simple Magic \
                         Formula coefficients",
                    ));
                }
                matched_model => matched_to_file(&mf, path, matched_model)?,
            };
            Ok(Evaluator {
                tyre,
                default_pressure_pa: None,
            })
        }
        Source::Setup(path, axle) => {
            let file = setup::load_or_builtin(path.as_deref(), &[])
                .map_err(|e| Failure::invalid_text(&e.to_string()))?;
            let tyres = AxleTyres::new(&file.setup, *axle);
            let wanted = model.unwrap_or(tyres.model);
            let tyre = match wanted {
                TyreModel::Mf => match &tyres.mf {
                    Some(mf) => Tyre::Mf(Arc::clone(mf)),
                    None => {
                        return Err(Failure::invalid(format!(
                            "{}: tyres.{}.tir is not set; the Magic Formula (--model mf) needs \
                             a property file (name one in the setup, or pass --tir FILE)",
                            file.display_name(),
                            axle.name()
                        )));
                    }
                },
                TyreModel::Simple => Tyre::Simple(tyres.simple),
                TyreModel::Fiala => Tyre::Fiala(tyres.matched().fiala),
                TyreModel::Brush => Tyre::Brush(tyres.matched().brush),
            };
            Ok(Evaluator {
                tyre,
                default_pressure_pa: Some(tyres.pressure_pa),
            })
        }
    }
}

/// A property file as a Magic Formula tyre.
fn read_tir(path: &Path) -> Result<Arc<MagicFormula>, Failure> {
    let file = PropertyFile::read(path).map_err(|e| Failure::invalid_text(&e.to_string()))?;
    MagicFormula::from_file(&file)
        .map(Arc::new)
        .map_err(|e| Failure::invalid_text(&e.to_string()))
}

/// Fiala or Brush matched to a property file's tyre at its nominal load.
fn matched_to_file(mf: &Arc<MagicFormula>, path: &Path, model: TyreModel) -> Result<Tyre, Failure> {
    let c = &mf.coefficients;
    let reference = matched::reference(
        &Tyre::Mf(Arc::clone(mf)),
        &Operating {
            fz_n: c.fnomin,
            kappa: 0.0,
            alpha_rad: 0.0,
            gamma_rad: 0.0,
            vx_mps: CURVE_SPEED_MPS,
            pressure_pa: None,
        },
    );
    // The vertical stiffness sets the contact length only when the file gives no trail.
    if reference.trail_m.is_none() && (c.vertical_stiffness.is_nan() || c.vertical_stiffness <= 0.0)
    {
        return Err(Failure::invalid(format!(
            "{}: VERTICAL_STIFFNESS: missing or not greater than 0, and the tyre has no \
             pneumatic trail; matching a Fiala or Brush tyre needs one of them",
            path.display()
        )));
    }
    let matched = matched::derive(&reference, &Carcass::of_file(c), "MF");
    Ok(match model {
        TyreModel::Brush => Tyre::Brush(matched.brush),
        _ => Tyre::Fiala(matched.fiala),
    })
}

/// Reads and checks a grid file.
pub fn read_grid(path: &Path) -> Result<Grid, Failure> {
    let name = path.display().to_string();
    let text = crate::file_io::read_text(path)
        .map_err(|e| Failure::invalid(format!("{name}: cannot read the grid: {e}")))?;
    parse_grid(&text, &name).map_err(|lines| Failure {
        code: INVALID,
        lines,
    })
}

/// Parses and checks grid text; `name` names it in the messages. Returns every problem
/// (up to [`MAX_PROBLEMS`]) on failure.
pub fn parse_grid(text: &str, name: &str) -> Result<Grid, Vec<String>> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| vec![csv_problem(name, &e)])?
        .clone();
    let expected = expected_columns();
    if header.iter().all(str::is_empty) {
        return Err(vec![format!(
            "{name}:1: no header; the first line must name the columns ({expected})"
        )]);
    }

    // Column name → index in the row.
    let mut index: HashMap<&str, usize> = HashMap::new();
    let mut problems = Vec::new();
    let mut unknown = Vec::new();
    for (i, column) in header.iter().enumerate() {
        let known = REQUIRED_COLUMNS.contains(&column) || column == PRESSURE_COLUMN;
        if !known {
            unknown.push(format!("\"{column}\""));
        } else if index.insert(column, i).is_some() {
            problems.push(format!("{name}:1: column {column} appears more than once"));
        }
    }
    if !unknown.is_empty() {
        problems.push(format!(
            "{name}:1: unknown column{} {}; the grid takes {expected}",
            plural(unknown.len()),
            unknown.join(", ")
        ));
    }
    let missing: Vec<&str> = REQUIRED_COLUMNS
        .iter()
        .copied()
        .filter(|c| !index.contains_key(c))
        .collect();
    if !missing.is_empty() {
        problems.push(format!(
            "{name}:1: missing column{} {}; the grid takes {expected}",
            plural(missing.len()),
            missing.join(", ")
        ));
    }
    if !problems.is_empty() {
        return Err(problems);
    }

    let column = |c: &str| index[c];
    let required = REQUIRED_COLUMNS.map(column);
    let pressure = index.get(PRESSURE_COLUMN).copied();
    let mut points = Vec::new();
    let mut more = false;
    for record in reader.records() {
        if problems.len() >= MAX_PROBLEMS {
            more = true;
            break;
        }
        let record = match record {
            Ok(r) => r,
            Err(e) => {
                problems.push(csv_problem(name, &e));
                // A broken quote or invalid text leaves the rest unreadable.
                if !matches!(e.kind(), csv::ErrorKind::UnequalLengths { .. }) {
                    break;
                }
                continue;
            }
        };
        let line = record.position().map_or(0, csv::Position::line);
        let mut cell = |i: usize, column: &str, optional: bool| -> Option<f64> {
            let text = record.get(i).unwrap_or("");
            match parse_cell(text, column, optional) {
                Ok(v) => v,
                Err(problem) => {
                    problems.push(format!("{name}:{line}: {column}: {problem}"));
                    None
                }
            }
        };
        let values: Vec<Option<f64>> = required
            .iter()
            .zip(REQUIRED_COLUMNS)
            .map(|(&i, c)| cell(i, c, false))
            .collect();
        let pressure_pa = pressure.and_then(|i| cell(i, PRESSURE_COLUMN, true));
        if let [
            Some(fz_n),
            Some(kappa),
            Some(alpha_rad),
            Some(gamma_rad),
            Some(vx_mps),
        ] = values[..]
        {
            points.push(Operating {
                fz_n,
                kappa,
                alpha_rad,
                gamma_rad,
                vx_mps,
                pressure_pa,
            });
        }
    }
    if more {
        problems.push(format!(
            "{name}: stopped after the first {MAX_PROBLEMS} problems"
        ));
    }
    if problems.is_empty() {
        Ok(Grid {
            has_pressure: pressure.is_some(),
            points,
        })
    } else {
        Err(problems)
    }
}

/// One cell: a finite number within its column's range, or (for an optional column) empty.
/// The problem says what is wrong without the place.
fn parse_cell(text: &str, column: &str, optional: bool) -> Result<Option<f64>, String> {
    if text.is_empty() {
        return if optional {
            Ok(None)
        } else {
            Err("empty; a number is required".to_string())
        };
    }
    let value: f64 = text
        .parse()
        .map_err(|_| format!("\"{text}\" is not a number"))?;
    if !value.is_finite() {
        return Err(format!("\"{text}\" is not a finite number"));
    }
    limits::check(column, value)?;
    Ok(Some(value))
}

fn csv_problem(name: &str, e: &csv::Error) -> String {
    let line = e.position().map(csv::Position::line);
    let place = line.map_or_else(|| name.to_string(), |l| format!("{name}:{l}"));
    match e.kind() {
        csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => format!(
            "{place}: {len} cell{}, but the header has {expected_len}",
            plural(*len as usize)
        ),
        csv::ErrorKind::Utf8 { .. } => format!("{place}: not UTF-8 text"),
        _ => format!("{place}: {e}"),
    }
}

fn expected_columns() -> String {
    format!(
        "{} and optionally {PRESSURE_COLUMN}",
        REQUIRED_COLUMNS.join(",")
    )
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

/// The output CSV: the grid's columns, then the forces and moments of each row; an output
/// that is missing or not finite is an empty cell.
pub fn render(grid: &Grid, evaluator: &Evaluator) -> String {
    let mut header: Vec<&str> = REQUIRED_COLUMNS.to_vec();
    if grid.has_pressure {
        header.push(PRESSURE_COLUMN);
    }
    header.extend(OUTPUT_COLUMNS);
    let mut out = header.join(",");
    out.push('\n');
    for p in &grid.points {
        let forces = evaluator.forces(p);
        let mut cells: Vec<String> = [p.fz_n, p.kappa, p.alpha_rad, p.gamma_rad, p.vx_mps]
            .into_iter()
            .map(number)
            .collect();
        if grid.has_pressure {
            cells.push(p.pressure_pa.map(number).unwrap_or_default());
        }
        let outputs = [
            Some(forces.fx_n),
            Some(forces.fy_n),
            forces.mz_nm,
            forces.mx_nm,
            forces.my_nm,
        ];
        for output in outputs {
            cells.push(
                output
                    .filter(|v| v.is_finite())
                    .map(number)
                    .unwrap_or_default(),
            );
        }
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

impl Evaluator {
    /// Forces and moments at one grid point.
    pub fn forces(&self, p: &Operating) -> Forces {
        self.tyre.forces(&Operating {
            pressure_pa: p.pressure_pa.or(self.default_pressure_pa),
            ..*p
        })
    }
}

/// Shortest text that reads back to the same `f64`; exponent form for very small and very
/// large magnitudes, `0` for either zero.
pub fn number(v: f64) -> String {
    if v == 0.0 {
        "0".to_string()
    } else if v.is_finite() && !(1e-5..1e16).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Writes the CSV to `out` atomically, or to stdout (a closed pipe is not an error).
fn write_output(out: Option<&Path>, csv: &str) -> Result<(), Failure> {
    match out {
        Some(path) => crate::file_io::atomic_write(path, csv.as_bytes(), false)
            .map_err(|e| Failure::invalid(format!("{}: cannot write: {e}", path.display()))),
        None => super::write_stdout(csv)
            .map_err(|e| Failure::invalid(format!("cannot write the output: {e}"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_exactly() {
        for v in [
            1.0,
            -0.0872664626,
            6424.612345678901,
            1.5e-7,
            -3.2e-300,
            2.5e17,
            1e-5,
            f64::MIN_POSITIVE,
        ] {
            let text = number(v);
            assert_eq!(text.parse::<f64>().unwrap(), v, "{text}");
        }
        assert_eq!(number(-0.0), "0");
        assert_eq!(number(1.5e-7), "1.5e-7");
        assert_eq!(number(6752.0), "6752");
    }

    #[test]
    fn grid_columns_in_any_order_with_an_optional_pressure() {
        let grid = parse_grid(
            "Vx_mps, P_Pa ,Fz_N,kappa,alpha_rad,gamma_rad\n10,,1000,0.1,0,0\n\n10,83000,-5,0,0.1,0\n",
            "g.csv",
        )
        .unwrap();
        assert!(grid.has_pressure);
        assert_eq!(grid.points.len(), 2);
        assert_eq!(grid.points[0].fz_n, 1000.0);
        assert_eq!(grid.points[0].pressure_pa, None);
        assert_eq!(grid.points[1].fz_n, -5.0);
        assert_eq!(grid.points[1].pressure_pa, Some(83000.0));
    }

    #[test]
    fn grid_problems_name_the_place() {
        let err = parse_grid(
            "Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps\n1,0,0,0,1\n1,0,0,0,1\nabc,0,NaN,,1\n1,2\n",
            "g.csv",
        )
        .unwrap_err();
        assert_eq!(
            err,
            [
                "g.csv:4: Fz_N: \"abc\" is not a number",
                "g.csv:4: alpha_rad: \"NaN\" is not a finite number",
                "g.csv:4: gamma_rad: empty; a number is required",
                "g.csv:5: 2 cells, but the header has 5",
            ]
        );
        let err = parse_grid("Fz_N,kappa,alpha,Vx_mps,Vx_mps\n", "g.csv").unwrap_err();
        assert_eq!(err.len(), 3, "{err:?}");
        assert!(err[0].contains("Vx_mps appears more than once"), "{err:?}");
        assert!(err[1].contains("unknown column \"alpha\""), "{err:?}");
        assert!(
            err[2].contains("missing columns alpha_rad, gamma_rad"),
            "{err:?}"
        );
        let err = parse_grid("", "g.csv").unwrap_err();
        assert!(err[0].starts_with("g.csv:1: no header"), "{err:?}");
    }

    #[test]
    fn outputs_that_are_not_finite_are_empty_cells() {
        let grid = parse_grid(
            "Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps\n700,0.1,0.1,0,15\n",
            "g",
        )
        .unwrap();
        let broken = crate::tyre::simple::SimpleMf {
            b: f64::NAN,
            c: 1.5,
            mu_peak: 1.6,
            mu_load_sensitivity: 0.0,
            fz_nominal_n: 700.0,
            e: 0.0,
            sh: 0.0,
            sv_n: 0.0,
        };
        let evaluator = Evaluator {
            tyre: Tyre::Simple(broken),
            default_pressure_pa: None,
        };
        assert!(evaluator.forces(&grid.points[0]).fx_n.is_nan());
        let csv = render(&grid, &evaluator);
        assert_eq!(csv.lines().nth(1), Some("700,0.1,0.1,0,15,,,,,"));
    }

    #[test]
    fn problems_stop_after_the_limit() {
        let mut text = String::from("Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps\n");
        for _ in 0..50 {
            text += "x,0,0,0,1\n";
        }
        let err = parse_grid(&text, "g.csv").unwrap_err();
        assert_eq!(err.len(), MAX_PROBLEMS + 1);
        assert!(err[MAX_PROBLEMS].contains("stopped after the first"));
    }
}
