//! The real binary: exit codes and output of every command on setups/ and the bad fixtures.

use crate::common;

use common::{stderr, stdout, trackside};

#[test]
fn check_accepts_every_shipped_setup() {
    let o = trackside(&[
        "check",
        "setups/fs-ev.toml",
        "setups/fs-combustion.toml",
        "setups/audi-r8-ride.toml",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stdout(&o).lines().count(), 3);
}

#[test]
fn check_reports_every_problem_with_its_place_and_exits_1() {
    let o = trackside(&[
        "check",
        "setups/fs-ev.toml",
        "tests/fixtures/bad/several-errors.toml",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.contains(
            "tests/fixtures/bad/several-errors.toml:10:11: vehicle.mass_kg: 0 is out of range"
        ),
        "{err}"
    );
    assert!(
        err.contains("several-errors.toml:26:14: environment.altitude_m: 9000 is out of range"),
        "{err}"
    );
    assert!(
        err.contains("environment.grip: unknown key; did you mean `environment.grip_scale`?"),
        "{err}"
    );
    assert!(stdout(&o).contains("setups/fs-ev.toml: ok"));
}

#[test]
fn check_of_every_bad_fixture_exits_1() {
    let dir = common::root().join("tests/fixtures/bad");
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let o = trackside(&["check", path.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(1), "{}", path.display());
        assert!(
            stderr(&o).starts_with(path.to_str().unwrap()) || stderr(&o).starts_with("--set"),
            "{}",
            stderr(&o)
        );
    }
}

#[test]
fn a_missing_file_is_an_input_error() {
    let o = trackside(&["check", "setups/no-such.toml"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("setups/no-such.toml: cannot read"));
}

#[test]
fn usage_errors_exit_2() {
    assert_eq!(trackside(&["check"]).status.code(), Some(2));
    assert_eq!(trackside(&["report", "--bogus"]).status.code(), Some(2));
    assert_eq!(
        trackside(&["export"]).status.code(),
        Some(2),
        "--out is required"
    );
}

#[test]
fn report_prints_the_derived_table() {
    let o = trackside(&["report", "setups/audi-r8-ride.toml"]);
    assert_eq!(o.status.code(), Some(0));
    let out = stdout(&o);
    assert!(out.contains("Derived quantities"));
    assert!(
        out.lines()
            .any(|l| l.starts_with("front_wheel_rate_n_per_m") && l.contains("64488")),
        "{out}"
    );
}

#[test]
fn report_json_has_the_derived_object_and_honours_set() {
    let o = trackside(&[
        "report",
        "setups/audi-r8-ride.toml",
        "--json",
        "--set",
        "ride.speed_kmh=50",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let delay = json["derived"]["wheelbase_delay_s"].as_f64().unwrap();
    assert!((delay - 2.65 / (50.0 / 3.6)).abs() < 1e-12);
    assert_eq!(json["setup"]["name"], "Audi R8, portfolio §2 ride car");
    assert!(json["tables"]["setup_derived"]["rows"].is_array());
}

#[test]
fn report_with_a_bad_set_exits_1_and_names_it() {
    let o = trackside(&["report", "--set", "vehicle.mass_kg=-1"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("--set vehicle.mass_kg: -1 is out of range"),
        "{}",
        stderr(&o)
    );
    let o = trackside(&["report", "--set", "vehicle.mass_kg"]);
    assert_eq!(o.status.code(), Some(1), "not KEY=VALUE is invalid input");
    assert_eq!(
        stderr(&o),
        "--set `vehicle.mass_kg` is not KEY=VALUE (e.g. vehicle.cg_height_m=0.30)\n"
    );
    let o = trackside(&["export", "--out", "/nonexistent", "--set", "x"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
}

#[test]
fn control_characters_from_a_setup_are_escaped() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("esc.toml");
    let text = trackside::setup::DEFAULT_SETUP_TOML.replacen(
        "name = \"FS EV, AWD, 4 hub motors\"",
        "name = \"\\u001b]0;TITLE\\u0007\\u001b[2J\"",
        1,
    );
    std::fs::write(&path, text).unwrap();
    let p = path.to_str().unwrap();
    let escaped = "\\u{1b}]0;TITLE\\u{7}\\u{1b}[2J";

    let o = trackside(&["check", p]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stdout(&o), format!("{p}: ok ({escaped})\n"));
    let o = trackside(&["report", p]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!o.stdout.contains(&0x1b), "no raw escape in the report");
    assert!(
        stdout(&o).starts_with(&format!("trackside report: {escaped}\n")),
        "{}",
        stdout(&o)
    );
    let o = trackside(&["report", p, "--set", "ride.road=\u{1b}[2J"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(!o.stderr.contains(&0x1b), "no raw escape in the messages");
    assert!(
        stderr(&o).contains("\"\\u{1b}[2J\" is not one of"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn help_describes_every_argument() {
    for command in [
        &[][..],
        &["check"],
        &["report"],
        &["export"],
        &["plot"],
        &["tyre", "eval"],
        &["new"],
        &["keys"],
    ] {
        let mut args = command.to_vec();
        args.push("-h");
        let o = trackside(&args);
        assert_eq!(o.status.code(), Some(0), "{command:?}");
        let help = stdout(&o);
        let mut in_list = false;
        for line in help.lines() {
            if line == "Arguments:" || line == "Options:" {
                in_list = true;
            } else if line.is_empty() {
                in_list = false;
            } else if in_list {
                // "  --name <VALUE>  what it does": the name, two spaces, then the description.
                let described = line.trim_start().split_once("  ").is_some();
                assert!(described, "{command:?}: {line:?} has no description");
            }
        }
    }
}

#[test]
fn export_writes_csv_with_units_in_the_header() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("csv");
    let mut args = vec![
        "export",
        "setups/fs-ev.toml",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend([
        "--set",
        "environment.altitude_m=0",
        "--set",
        "environment.air_temperature_c=15",
    ]);
    let o = trackside(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = std::fs::read_to_string(out.join("setup_derived.csv")).unwrap();
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    assert_eq!(
        reader.headers().unwrap().iter().collect::<Vec<_>>(),
        ["key", "quantity", "value", "unit", "source"]
    );
    let density = reader
        .records()
        .map(|r| r.unwrap())
        .find(|r| &r[0] == "air_density_kg_m3")
        .map(|r| r[2].parse::<f64>().unwrap())
        .unwrap();
    // ISA sea level: 1.2250 kg/m³.
    assert!((density - 1.2250).abs() < 1e-4, "{density}");
}

#[test]
fn new_writes_the_commented_default_and_refuses_to_overwrite() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("car.toml");
    let p = path.to_str().unwrap();
    assert_eq!(trackside(&["new", p]).status.code(), Some(0));
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.starts_with("# trackside setup"));
    assert_eq!(trackside(&["check", p]).status.code(), Some(0));
    assert_eq!(trackside(&["new", p]).status.code(), Some(1));
    assert_eq!(trackside(&["new", p, "--force"]).status.code(), Some(0));
}

#[test]
fn keys_lists_every_setup_key_and_the_readme_documents_them() {
    let o = trackside(&["keys"]);
    assert_eq!(o.status.code(), Some(0));
    let listing = stdout(&o);
    let readme = std::fs::read_to_string(common::root().join("README.md")).unwrap();
    for f in trackside::setup::fields() {
        assert!(listing.contains(&format!("`{}`", f.key)), "{}", f.key);
        assert!(
            readme.contains(&format!("`{}`", f.key)),
            "README does not document {}",
            f.key
        );
    }
}

#[test]
fn report_summary_gives_every_headline_figure_as_the_json_has_it() {
    let o = trackside(&["report", "setups/fs-combustion.toml", "--summary", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let summary: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let full = trackside(&["report", "setups/fs-combustion.toml", "--json"]);
    let full: serde_json::Value = serde_json::from_str(&stdout(&full)).unwrap();
    let figures = summary["summary"].as_array().unwrap();
    assert_eq!(figures.len(), trackside::headline::HEADLINES.len());
    for figure in figures {
        let path = figure["path"].as_str().unwrap();
        let value = figure["value"].as_f64();
        assert!(value.is_some(), "{path} has no value");
        assert_eq!(value, trackside::headline::number_at(&full, path), "{path}");
    }
    let text = stdout(&trackside(&[
        "report",
        "setups/fs-combustion.toml",
        "--summary",
    ]));
    assert!(text.lines().count() < 24, "one screen long:\n{text}");
    assert!(text.contains("acceleration event, 75 m"), "{text}");
    assert!(
        !text.contains("Acceleration splits"),
        "no tables unless asked for"
    );
}

#[test]
fn report_table_prints_the_named_tables_in_order_and_refuses_an_unknown_one() {
    let o = trackside(&["report", "--table", "ride_cost", "--table", "accel_splits"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = stdout(&o);
    let ride = text.find("J optimum").unwrap();
    let accel = text.find("Acceleration splits").unwrap();
    assert!(ride < accel);
    assert!(!text.contains("Tyre models compared"), "{text}");
    let o = trackside(&["report", "--table", "ride_costs"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--table ride_costs: no such table"));
    assert!(stderr(&o).contains("ride_cost,"));
}
