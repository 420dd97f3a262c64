//! `trackside tyre eval` through the real binary: the CSV contract, each tyre source and model,
//! the MF 6.1 reference values, and the errors with their exit codes.
//!
//! Every test passes `--model` so that none depends on the model the shipped setups choose.

use crate::common;

use common::{shared, stderr, stdout, trackside};
use std::collections::HashMap;
use std::path::Path;

use trackside::setup;
use trackside::tyre::axle::{Axle, AxleTyres};
use trackside::tyre::mf::MagicFormula;
use trackside::tyre::tir::PropertyFile;
use trackside::tyre::{Forces, Operating};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const HEADER: &str = "Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps,Fx_N,Fy_N,Mz_Nm,Mx_Nm,My_Nm";
const HEADER_WITH_PRESSURE: &str =
    "Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps,P_Pa,Fx_N,Fy_N,Mz_Nm,Mx_Nm,My_Nm";
const PREFIX: &str = "trackside tyre eval: ";
/// The project's own property file (not the shared reference).
const FS_TIR: &str = "assets/tyres/fs-slick-16x7.5-10.tir";

/// Runs `trackside tyre eval ARGS`, expects exit 0, returns stdout.
fn eval_ok(args: &[&str]) -> String {
    let mut all = vec!["tyre", "eval"];
    all.extend_from_slice(args);
    let o = trackside(&all);
    assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
    assert!(o.stderr.is_empty(), "{args:?}: {}", stderr(&o));
    stdout(&o)
}

/// Runs `trackside tyre eval ARGS`, expects exit `code` and an empty stdout, returns stderr.
fn eval_fails(args: &[&str], code: i32) -> String {
    let mut all = vec!["tyre", "eval"];
    all.extend_from_slice(args);
    let o = trackside(&all);
    assert_eq!(o.status.code(), Some(code), "{args:?}: {}", stderr(&o));
    assert!(
        o.stdout.is_empty(),
        "{args:?} wrote to stdout: {}",
        stdout(&o)
    );
    stderr(&o)
}

/// An output CSV: its header line and, per row, column name → cell text.
struct Table {
    header: String,
    rows: Vec<HashMap<String, String>>,
}

impl Table {
    fn parse(text: &str) -> Table {
        let header = text.lines().next().expect("a header line").to_string();
        let mut reader = csv::Reader::from_reader(text.as_bytes());
        let names = reader.headers().expect("header").clone();
        let rows = reader
            .records()
            .map(|r| {
                let r = r.expect("row");
                names
                    .iter()
                    .zip(r.iter())
                    .map(|(n, v)| (n.to_string(), v.to_string()))
                    .collect()
            })
            .collect();
        Table { header, rows }
    }

    fn cell(&self, row: usize, column: &str) -> &str {
        &self.rows[row][column]
    }

    fn number(&self, row: usize, column: &str) -> f64 {
        let text = self.cell(row, column);
        text.parse()
            .unwrap_or_else(|_| panic!("row {row} {column}: {text:?} is not a number"))
    }
}

fn close(ours: f64, reference: f64, relative: f64, absolute: f64) -> bool {
    (ours - reference).abs() <= relative * reference.abs() + absolute
}

/// The operating points of a grid fixture, in its order (canonical column order only).
fn grid_points(fixture: &str, pressure_pa: Option<f64>) -> Vec<Operating> {
    let text = std::fs::read_to_string(Path::new(ROOT).join(fixture)).expect("fixture");
    text.lines()
        .skip(1)
        .map(|line| {
            let v: Vec<f64> = line
                .split(',')
                .map(|c| c.parse().expect("number"))
                .collect();
            Operating {
                fz_n: v[0],
                kappa: v[1],
                alpha_rad: v[2],
                gamma_rad: v[3],
                vx_mps: v[4],
                pressure_pa,
            }
        })
        .collect()
}

/// Checks each output row against the library's own forces (exact up to rounding noise; the
/// output prints every f64 so that it reads back the same) and the empty moment cells.
fn assert_rows_match(table: &Table, expected: &[Forces]) {
    assert_eq!(table.rows.len(), expected.len());
    for (i, f) in expected.iter().enumerate() {
        for (column, value) in [
            ("Fx_N", Some(f.fx_n)),
            ("Fy_N", Some(f.fy_n)),
            ("Mz_Nm", f.mz_nm),
            ("Mx_Nm", f.mx_nm),
            ("My_Nm", f.my_nm),
        ] {
            match value {
                None => assert_eq!(table.cell(i, column), "", "row {i} {column}"),
                Some(v) => {
                    let ours = table.number(i, column);
                    assert!(
                        close(ours, v, 1e-12, 1e-12),
                        "row {i} {column}: {ours} vs {v}"
                    );
                }
            }
        }
    }
}

fn fs_ev() -> AxleTyres {
    let file = setup::load(&Path::new(ROOT).join("setups/fs-ev.toml"), &[]).expect("fs-ev");
    AxleTyres::new(&file.setup, Axle::Front)
}

#[test]
fn mf61_matches_the_published_sanity_point_and_the_reference_rows() {
    let (Some(tir), Some(csv_path)) = (
        shared("reference/tyre/MagicFormula61_Parameters.tir"),
        shared("reference/tyre/mf61_car_reference.csv"),
    ) else {
        return;
    };
    let mut reader = csv::Reader::from_path(&csv_path).expect("reference csv");
    let names = reader.headers().expect("header").clone();
    let records: Vec<csv::StringRecord> = reader.records().map(|r| r.expect("row")).collect();
    let get = |r: &csv::StringRecord, name: &str| -> f64 {
        let i = names.iter().position(|n| n == name).expect(name);
        r[i].parse().expect("number")
    };
    // Data rows 1, 400, 3000 and 6000 (1-based): pure long., pure lat. and combined slip, at
    // several loads and both cambers.
    let picked: Vec<&csv::StringRecord> = [1, 400, 3000, 6000]
        .iter()
        .map(|&n| &records[n - 1])
        .collect();

    let dir = tempfile::tempdir().expect("temporary folder");
    let grid = dir.path().join("grid.csv");
    // The README's sanity point first, with the file's own pressure (empty P_Pa).
    let mut text = String::from("Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps,P_Pa\n");
    text += "6752,0.1,-0.0872664626,0,16.7,\n";
    for r in &picked {
        text += &format!(
            "{},{},{},{},{},{}\n",
            get(r, "Fz"),
            get(r, "kappa"),
            get(r, "alpha_rad"),
            get(r, "gamma_rad"),
            get(r, "Vx"),
            get(r, "P")
        );
    }
    std::fs::write(&grid, text).expect("write grid");

    let out = eval_ok(&[
        "--grid",
        grid.to_str().expect("utf-8 path"),
        "--tir",
        tir.to_str().expect("utf-8 path"),
    ]);
    let table = Table::parse(&out);
    assert_eq!(table.header, HEADER_WITH_PRESSURE);
    assert_eq!(table.rows.len(), 1 + picked.len());

    // Sanity point: Fx 6424.6 N, Fy 4453.7 N (±0.1 N).
    let (fx, fy) = (table.number(0, "Fx_N"), table.number(0, "Fy_N"));
    assert!((fx - 6424.6).abs() <= 0.1, "Fx {fx}");
    assert!((fy - 4453.7).abs() <= 0.1, "Fy {fy}");
    assert_eq!(table.cell(0, "P_Pa"), "");

    for (i, r) in picked.iter().enumerate() {
        let row = i + 1;
        assert_eq!(table.number(row, "P_Pa"), get(r, "P"));
        for (ours, theirs) in [
            ("Fx_N", "Fx"),
            ("Fy_N", "Fy"),
            ("Mz_Nm", "Mz"),
            ("Mx_Nm", "Mx"),
            ("My_Nm", "My"),
        ] {
            let (value, reference) = (table.number(row, ours), get(r, theirs));
            assert!(
                close(value, reference, 1e-6, 1e-3),
                "{} Fz {} κ {} α {} γ {}: {ours} {value} vs MFeval {reference}",
                &r[0],
                get(r, "Fz"),
                get(r, "kappa"),
                get(r, "alpha_rad"),
                get(r, "gamma_rad")
            );
        }
    }
}

#[test]
fn simple_model_of_a_setup_has_no_moments() {
    let out = eval_ok(&[
        "--grid",
        "tests/fixtures/tyre_eval/grid.csv",
        "--setup",
        "setups/fs-ev.toml",
        "--model",
        "simple",
    ]);
    assert!(out.starts_with(&format!("{HEADER}\n")), "{out}");
    let table = Table::parse(&out);
    assert_eq!(table.rows.len(), 5);
    for row in 0..table.rows.len() {
        for column in ["Mz_Nm", "Mx_Nm", "My_Nm"] {
            assert_eq!(table.cell(row, column), "", "row {row} {column}");
        }
    }
    // κ = α = 0: no force (fs-ev's simple MF has SH = SV = 0).
    let tyres = fs_ev();
    assert_eq!((tyres.simple.sh, tyres.simple.sv_n), (0.0, 0.0));
    assert_eq!(table.cell(0, "Fx_N"), "0");
    assert_eq!(table.cell(0, "Fy_N"), "0");
    // ISO-W: driving slip pushes forward, positive slip angle pulls to −y.
    assert!(table.number(1, "Fx_N") > 0.0);
    assert!(table.number(2, "Fy_N") < 0.0);
    // Wheel off the ground (Fz −50 N): no force.
    assert_eq!(table.number(4, "Fx_N"), 0.0);
    assert_eq!(table.number(4, "Fy_N"), 0.0);
    let expected: Vec<Forces> = grid_points("tests/fixtures/tyre_eval/grid.csv", None)
        .iter()
        .map(|op| tyres.simple.forces(op))
        .collect();
    assert_rows_match(&table, &expected);
}

#[test]
fn fiala_of_a_setup_has_my_but_no_mx_and_brush_neither() {
    let tyres = fs_ev();
    let points = grid_points("tests/fixtures/tyre_eval/grid.csv", Some(tyres.pressure_pa));

    let out = eval_ok(&[
        "--grid",
        "tests/fixtures/tyre_eval/grid.csv",
        "--setup",
        "setups/fs-ev.toml",
        "--model",
        "fiala",
    ]);
    let fiala = Table::parse(&out);
    assert_eq!(fiala.header, HEADER);
    for row in 0..4 {
        assert_eq!(fiala.cell(row, "Mx_Nm"), "", "row {row}");
        assert!(!fiala.cell(row, "My_Nm").is_empty(), "row {row}");
        assert!(!fiala.cell(row, "Mz_Nm").is_empty(), "row {row}");
    }
    let expected: Vec<Forces> = points
        .iter()
        .map(|op| tyres.matched().fiala.forces(op))
        .collect();
    assert_rows_match(&fiala, &expected);

    let out = eval_ok(&[
        "--grid",
        "tests/fixtures/tyre_eval/grid.csv",
        "--setup",
        "setups/fs-ev.toml",
        "--axle",
        "rear",
        "--model",
        "brush",
    ]);
    let brush = Table::parse(&out);
    let rear = AxleTyres::new(
        &setup::load(&Path::new(ROOT).join("setups/fs-ev.toml"), &[])
            .expect("fs-ev")
            .setup,
        Axle::Rear,
    );
    for row in 0..4 {
        assert_eq!(brush.cell(row, "Mx_Nm"), "", "row {row}");
        assert_eq!(brush.cell(row, "My_Nm"), "", "row {row}");
        assert!(!brush.cell(row, "Mz_Nm").is_empty(), "row {row}");
    }
    let expected: Vec<Forces> = points
        .iter()
        .map(|op| rear.matched().brush.forces(op))
        .collect();
    assert_rows_match(&brush, &expected);
}

#[test]
fn property_file_models_default_to_mf_and_match_fiala_and_brush_at_fnomin() {
    let file = PropertyFile::read(&Path::new(ROOT).join(FS_TIR)).expect("tir");
    let mf = MagicFormula::from_file(&file).expect("mf");
    let fz = mf.coefficients.fnomin;
    let dir = tempfile::tempdir().expect("temporary folder");
    let grid = dir.path().join("grid.csv");
    // Small slip (the stiffnesses), then pure lateral slip up to 0.4 rad (the peak).
    let mut text = String::from("Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps\n");
    text += &format!("{fz},0,0.002,0,15\n{fz},0.002,0,0,15\n");
    for i in 0..=80 {
        text += &format!("{fz},0,{},0,15\n", 0.005 * f64::from(i));
    }
    std::fs::write(&grid, text).expect("write grid");
    let grid = grid.to_str().expect("utf-8 path");

    let run = |model: Option<&str>| {
        let mut args = vec!["--grid", grid, "--tir", FS_TIR];
        if let Some(m) = model {
            args.extend(["--model", m]);
        }
        Table::parse(&eval_ok(&args))
    };
    let default = run(None);
    let mf_table = run(Some("mf"));
    assert_eq!(default.rows, mf_table.rows, "--tir defaults to mf");
    for column in ["Mz_Nm", "Mx_Nm", "My_Nm"] {
        assert!(!mf_table.cell(0, column).is_empty(), "MF has {column}");
    }
    let peak = |t: &Table| {
        (2..t.rows.len())
            .map(|r| t.number(r, "Fy_N").abs())
            .fold(0.0, f64::max)
    };
    let mf_peak = peak(&mf_table);

    for model in ["fiala", "brush"] {
        let t = run(Some(model));
        assert_eq!(t.cell(0, "Mx_Nm"), "", "{model}");
        for (row, column) in [(0, "Fy_N"), (1, "Fx_N")] {
            let (ours, reference) = (t.number(row, column), mf_table.number(row, column));
            assert!(
                close(ours, reference, 0.02, 0.0),
                "{model} {column} at small slip: {ours} vs MF {reference}"
            );
        }
        let model_peak = peak(&t);
        assert!(
            close(model_peak, mf_peak, 0.01, 0.0),
            "{model} peak |Fy| {model_peak} vs MF {mf_peak}"
        );
    }
}

#[test]
fn pressure_column_is_repeated_and_empty_cells_take_the_setups_pressure() {
    // A setup at 1.0 bar with the project's property file on both axles.
    let text = std::fs::read_to_string(Path::new(ROOT).join("setups/fs-ev.toml")).expect("fs-ev");
    let mut edited = String::new();
    for line in text.lines() {
        let trimmed = line.trim_start();
        if trimmed.starts_with("tir ") || trimmed.starts_with("tir=") {
            continue;
        }
        if trimmed.starts_with("pressure_bar") {
            edited += "pressure_bar = 1.0\n";
            continue;
        }
        edited += line;
        edited.push('\n');
        if trimmed.starts_with("[tyres.front]") || trimmed.starts_with("[tyres.rear]") {
            // Read relative to the temporary folder: absent there, so the built-in copy.
            edited += "tir = \"../assets/tyres/fs-slick-16x7.5-10.tir\"\n";
        }
    }
    let dir = tempfile::tempdir().expect("temporary folder");
    let setup_path = dir.path().join("one-bar.toml");
    std::fs::write(&setup_path, edited).expect("write setup");

    let out = eval_ok(&[
        "--grid",
        "tests/fixtures/tyre_eval/shuffled-with-pressure.csv",
        "--setup",
        setup_path.to_str().expect("utf-8 path"),
        "--model",
        "mf",
    ]);
    let table = Table::parse(&out);
    // Canonical column order whatever the grid's; P_Pa repeated as given.
    assert_eq!(table.header, HEADER_WITH_PRESSURE);
    assert!(
        out.lines()
            .nth(1)
            .expect("row")
            .starts_with("700,0.02,0.05,0,15,,")
    );
    assert_eq!(table.cell(1, "P_Pa"), "100000");
    // Empty P_Pa = the setup's 1.0 bar, not the file's 0.83 bar.
    for column in ["Fx_N", "Fy_N", "Mz_Nm", "Mx_Nm", "My_Nm"] {
        assert_eq!(table.cell(0, column), table.cell(1, column), "{column}");
    }
    assert_ne!(table.cell(0, "Fy_N"), table.cell(2, "Fy_N"));
}

#[test]
fn mf_needs_a_property_file_in_the_setup() {
    let text = std::fs::read_to_string(Path::new(ROOT).join("setups/fs-ev.toml")).expect("fs-ev");
    let edited: String = text
        .lines()
        .filter(|l| !l.trim_start().starts_with("tir"))
        .map(|l| {
            if l.trim_start().starts_with("model") {
                "model = \"simple\"\n".to_string()
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let dir = tempfile::tempdir().expect("temporary folder");
    let setup_path = dir.path().join("no-tir.toml");
    std::fs::write(&setup_path, edited).expect("write setup");
    let setup_arg = setup_path.to_str().expect("utf-8 path");

    let err = eval_fails(
        &[
            "--grid",
            "tests/fixtures/tyre_eval/grid.csv",
            "--setup",
            setup_arg,
            "--axle",
            "rear",
            "--model",
            "mf",
        ],
        1,
    );
    assert!(err.starts_with(PREFIX), "{err}");
    assert!(err.contains("tyres.rear.tir is not set"), "{err}");
    // The same setup's own model works.
    eval_ok(&[
        "--grid",
        "tests/fixtures/tyre_eval/grid.csv",
        "--setup",
        setup_arg,
    ]);
}

#[test]
fn bad_grids_name_the_place_and_exit_1() {
    let run = |fixture: &str| {
        eval_fails(
            &[
                "--grid",
                &format!("tests/fixtures/tyre_eval/{fixture}"),
                "--model",
                "simple",
            ],
            1,
        )
    };
    let err = run("bad-cell.csv");
    assert_eq!(
        err,
        format!("{PREFIX}tests/fixtures/tyre_eval/bad-cell.csv:4: Fz_N: \"abc\" is not a number\n")
    );
    let err = run("nan-cell.csv");
    assert!(
        err.contains("nan-cell.csv:3: alpha_rad: \"NaN\" is not a finite number"),
        "{err}"
    );
    let err = run("missing-columns.csv");
    assert!(err.starts_with(PREFIX), "{err}");
    assert!(
        err.contains("missing-columns.csv:1: missing columns gamma_rad, Vx_mps"),
        "{err}"
    );
    let err = run("extra-column.csv");
    assert!(
        err.contains("extra-column.csv:1: unknown column \"omega\""),
        "{err}"
    );
    let err = run("no-such-grid.csv");
    assert!(
        err.contains("no-such-grid.csv: cannot read the grid"),
        "{err}"
    );
}

#[test]
fn bad_tyre_sources_exit_1() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let tir = dir.path().join("broken.tir");
    std::fs::write(&tir, "[MODEL]\nFITTYP = 61\nLONGVL = fast\n").expect("write tir");
    let err = eval_fails(
        &[
            "--grid",
            "tests/fixtures/tyre_eval/grid.csv",
            "--tir",
            tir.to_str().expect("utf-8 path"),
        ],
        1,
    );
    assert!(err.starts_with(PREFIX), "{err}");
    assert!(err.contains("broken.tir:3: LONGVL"), "{err}");

    let err = eval_fails(
        &[
            "--grid",
            "tests/fixtures/tyre_eval/grid.csv",
            "--setup",
            "tests/fixtures/bad/several-errors.toml",
            "--model",
            "simple",
        ],
        1,
    );
    for line in err.lines() {
        assert!(line.starts_with(PREFIX), "{err}");
    }
    assert!(err.contains("vehicle.mass_kg"), "{err}");
}

#[test]
fn usage_errors_exit_2() {
    let grid = "tests/fixtures/tyre_eval/grid.csv";
    eval_fails(
        &[
            "--grid",
            grid,
            "--tir",
            FS_TIR,
            "--setup",
            "setups/fs-ev.toml",
        ],
        2,
    );
    eval_fails(&["--grid", grid, "--tir", FS_TIR, "--axle", "rear"], 2);
    eval_fails(&["--grid", grid, "--model", "pacejka"], 2);
    let err = eval_fails(&["--grid", grid, "--tir", FS_TIR, "--model", "simple"], 2);
    assert!(err.starts_with(PREFIX), "{err}");
    assert!(err.contains("--setup"), "{err}");
    // A usage error is found before the files are read.
    eval_fails(
        &[
            "--grid",
            "no-such-grid.csv",
            "--tir",
            "x.tir",
            "--model",
            "simple",
        ],
        2,
    );
}

#[test]
fn axle_without_setup_uses_the_built_in_setup() {
    let builtin = eval_ok(&[
        "--grid",
        "tests/fixtures/tyre_eval/grid.csv",
        "--axle",
        "rear",
        "--model",
        "simple",
    ]);
    let file = eval_ok(&[
        "--grid",
        "tests/fixtures/tyre_eval/grid.csv",
        "--setup",
        "setups/fs-ev.toml",
        "--axle",
        "rear",
        "--model",
        "simple",
    ]);
    assert_eq!(builtin, file);
}

#[test]
fn out_writes_the_file_and_nothing_to_stdout() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let out_path = dir.path().join("forces.csv");
    let args = [
        "--grid",
        "tests/fixtures/tyre_eval/grid.csv",
        "--setup",
        "setups/fs-ev.toml",
        "--model",
        "fiala",
    ];
    let printed = eval_ok(&args);
    let mut with_out = args.to_vec();
    with_out.extend(["--out", out_path.to_str().expect("utf-8 path")]);
    assert_eq!(eval_ok(&with_out), "");
    let written = std::fs::read_to_string(&out_path).expect("output file");
    assert_eq!(written, printed);
    // Only the output file is left in the folder (no temporary file).
    assert_eq!(std::fs::read_dir(dir.path()).expect("dir").count(), 1);

    let missing = dir.path().join("no-such-folder/forces.csv");
    let mut bad = args.to_vec();
    bad.extend(["--out", missing.to_str().expect("utf-8 path")]);
    let err = eval_fails(&bad, 1);
    assert!(err.contains("cannot write"), "{err}");
}

#[test]
fn grid_values_outside_their_physical_range_are_refused_with_their_line() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let grid = dir.path().join("grid.csv");
    std::fs::write(
        &grid,
        "Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps,P_Pa\n\
         700,1e300,0,0,15,\n\
         700,0,-1e300,0,15,\n\
         700,0,0,0.6,1e300,\n\
         -1e300,0,0,0,-15,\n\
         700,0,0,0,15,0\n\
         1e5,1.5,1.5707963267948966,-0.5,-200,1e6\n",
    )
    .expect("write grid");
    let name = grid.to_str().expect("utf-8 path");
    let err = eval_fails(&["--grid", name, "--model", "simple"], 1);
    let expected = [
        "2: kappa: 1e300 is out of range; allowed -1.5..=1.5",
        "3: alpha_rad: -1e300 is out of range; allowed -π/2..=π/2 rad",
        "4: gamma_rad: 0.6 is out of range; allowed -0.5..=0.5 rad",
        "4: Vx_mps: 1e300 is out of range; allowed -200..=200 m/s",
        "5: Fz_N: -1e300 is out of range; allowed -1e5..=1e5 N (100 kN; zero or less is off the ground)",
        "6: P_Pa: 0 is out of range; allowed 1e4..=1e6 Pa (0.1 to 10 bar; or empty for the model's own)",
    ]
    .map(|e| format!("{PREFIX}{name}:{e}\n"))
    .concat();
    assert_eq!(err, expected, "the last row, on every bound, is accepted");
}

#[test]
fn no_nan_or_inf_reaches_the_output() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let text = std::fs::read_to_string(Path::new(ROOT).join(FS_TIR)).expect("tir");
    for (key, value) in [("PKY2", "0"), ("FNOMIN", "1e-300")] {
        let edited: String = text
            .lines()
            .map(|l| {
                if l.split('=').next().is_some_and(|k| k.trim() == key) {
                    format!("{key} = {value}\n")
                } else {
                    format!("{l}\n")
                }
            })
            .collect();
        assert_ne!(edited, text, "{key} is in the file");
        let tir = dir.path().join(format!("{key}.tir"));
        std::fs::write(&tir, edited).expect("write tir");
        for model in ["mf", "fiala", "brush"] {
            let mut args = vec![
                "tyre",
                "eval",
                "--grid",
                "tests/fixtures/tyre_eval/grid.csv",
            ];
            args.extend(["--tir", tir.to_str().expect("utf-8 path"), "--model", model]);
            let o = trackside(&args);
            let case = format!("{key} = {value}, {model}");
            match o.status.code() {
                // The property file reader may refuse the value itself.
                Some(1) => assert!(stderr(&o).starts_with(PREFIX), "{case}: {}", stderr(&o)),
                Some(0) => {
                    let out = stdout(&o);
                    let table = Table::parse(&out);
                    for row in &table.rows {
                        for (column, cell) in row {
                            let finite =
                                cell.is_empty() || cell.parse::<f64>().is_ok_and(f64::is_finite);
                            assert!(finite, "{case}: {column} = {cell:?}");
                        }
                    }
                }
                code => panic!("{case}: exit {code:?}: {}", stderr(&o)),
            }
        }
    }
}
