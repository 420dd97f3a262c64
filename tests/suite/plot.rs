//! `trackside plot`: every file is SVG (an XML parse), draws every series of its table with
//! all of its rows, carries the setup's name, repeats byte for byte, and fails as `export`
//! does. The expected series are counted here from the CSV files `export` writes, read with
//! the csv crate, apart from the plot code.

use crate::common;

use std::collections::BTreeMap;
use std::os::unix::fs::PermissionsExt;
use std::path::Path;

use common::{root, stderr, stdout, trackside};

/// The name of the built-in setup, in every title.
const SETUP_NAME: &str = "FS EV, AWD, 4 hub motors";

/// A CSV file as text cells.
struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Csv {
    fn read(dir: &Path, id: &str) -> Csv {
        let mut reader = csv::Reader::from_path(dir.join(format!("{id}.csv"))).expect(id);
        let header = reader.headers().unwrap().iter().map(String::from).collect();
        let rows = reader
            .records()
            .map(|r| r.unwrap().iter().map(String::from).collect())
            .collect();
        Csv { header, rows }
    }

    fn col(&self, key: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == key)
            .unwrap_or_else(|| panic!("no column {key}"))
    }

    /// The rows whose `filters` cells are as given (numbers compared as numbers).
    fn select(&self, filters: &[(&str, &str)]) -> Vec<&Vec<String>> {
        let columns: Vec<(usize, &str)> = filters.iter().map(|(k, v)| (self.col(k), *v)).collect();
        self.rows
            .iter()
            .filter(|row| columns.iter().all(|(i, v)| same(&row[*i], v)))
            .collect()
    }

    /// How many selected rows have a number in every one of `keys`.
    fn count(&self, filters: &[(&str, &str)], keys: &[&str]) -> usize {
        let columns: Vec<usize> = keys.iter().map(|k| self.col(k)).collect();
        self.select(filters)
            .into_iter()
            .filter(|row| columns.iter().all(|i| row[*i].parse::<f64>().is_ok()))
            .count()
    }

    /// The distinct values of `key` among the selected rows, in order of appearance.
    fn distinct(&self, filters: &[(&str, &str)], key: &str) -> Vec<String> {
        let i = self.col(key);
        let mut seen: Vec<String> = Vec::new();
        for row in self.select(filters) {
            if !seen.iter().any(|s| same(s, &row[i])) {
                seen.push(row[i].clone());
            }
        }
        seen
    }
}

fn same(a: &str, b: &str) -> bool {
    match (a.parse::<f64>(), b.parse::<f64>()) {
        (Ok(x), Ok(y)) => (x - y).abs() <= 1e-9 * x.abs().max(1.0),
        _ => a == b,
    }
}

/// What an SVG file draws: the point count of each series line (2 px wide, in drawing
/// order), the dots, every text, and the canvas size.
struct Drawn {
    lines: Vec<Vec<(f64, f64)>>,
    dots: usize,
    texts: Vec<String>,
    size: (f64, f64),
}

fn drawn(path: &Path) -> Drawn {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text)
        .unwrap_or_else(|e| panic!("{}: not XML: {e}", path.display()));
    let svg = doc.root_element();
    assert_eq!(svg.tag_name().name(), "svg", "{}", path.display());
    let size = |a: &str| svg.attribute(a).and_then(|v| v.parse().ok()).unwrap();
    let mut result = Drawn {
        lines: Vec::new(),
        dots: 0,
        texts: Vec::new(),
        size: (size("width"), size("height")),
    };
    for node in doc.descendants().filter(|n| n.is_element()) {
        match node.tag_name().name() {
            "polyline" if node.attribute("stroke-width") == Some("2") => {
                let points = node
                    .attribute("points")
                    .unwrap()
                    .split_whitespace()
                    .map(|p| {
                        let (x, y) = p.split_once(',').unwrap();
                        (x.parse().unwrap(), y.parse().unwrap())
                    })
                    .collect();
                result.lines.push(points);
            }
            "circle" => result.dots += 1,
            "text" => result
                .texts
                .push(node.text().unwrap_or("").trim().to_string()),
            _ => {}
        }
    }
    result
}

/// Every figure's expected series lengths, from the CSV files in `csv`.
fn expected(csv: &Path) -> BTreeMap<String, Vec<usize>> {
    let mut e = BTreeMap::new();
    let trace = Csv::read(csv, "accel_trace");
    e.insert(
        "accel_vat".into(),
        ["v_mps", "a_mps2", "x_m"]
            .iter()
            .map(|k| trace.count(&[], &["t_s", k]))
            .collect(),
    );
    let cg = Csv::read(csv, "accel_cg_study");
    e.insert(
        "accel_cg_study".into(),
        cg.distinct(&[], "layout")
            .iter()
            .map(|l| cg.count(&[("layout", l)], &["cg_height_m", "t_75m_event_s"]))
            .collect(),
    );
    let per_case = |t: &Csv, speed: Option<&str>, x: &str, ys: &[&str]| -> Vec<usize> {
        let mut counts = Vec::new();
        for case in t.distinct(&[], "case") {
            for y in ys {
                let mut filters = vec![("case", case.as_str())];
                filters.extend(speed.map(|v| ("v_mps", v)));
                counts.push(t.count(&filters, &[x, y]));
            }
        }
        counts
    };
    let step = Csv::read(csv, "handling_step_steer");
    let ys = ["r_closed_form_rad_per_s", "r_nonlinear_rad_per_s"];
    let counts = step
        .distinct(&[], "v_mps")
        .iter()
        .flat_map(|v| per_case(&step, Some(v), "t_s", &ys))
        .collect();
    e.insert("handling_step_steer".into(), counts);
    let responses = Csv::read(csv, "handling_responses");
    let gains = [
        "yaw_rate_gain_per_s",
        "lateral_accel_gain_mps2_per_rad",
        "curvature_gain_per_m_per_rad",
        "sideslip_gain_rad_per_rad",
    ];
    let counts = gains
        .iter()
        .flat_map(|g| per_case(&responses, None, "v_mps", &[g]))
        .collect();
    e.insert("handling_responses".into(), counts);
    let trim = Csv::read(csv, "handling_trim");
    let counts = trim
        .distinct(&[], "v_mps")
        .iter()
        .flat_map(|v| per_case(&trim, Some(v), "ay_mps2", &["steer_rad", "sideslip_rad"]))
        .collect();
    e.insert("handling_trim".into(), counts);
    let curves = Csv::read(csv, "tyre_curves");
    let transient = Csv::read(csv, "tyre_transient");
    let cleat = Csv::read(csv, "tyre_cleat");
    for axle in ["front", "rear"] {
        for (stem, sweep, x, y) in [
            ("tyre_fy_alpha", "alpha", "alpha_deg", "fy_n"),
            ("tyre_fx_kappa", "kappa", "kappa", "fx_n"),
            ("tyre_mz_alpha", "alpha", "alpha_deg", "mz_nm"),
            ("tyre_friction_circle", "friction_circle", "fx_n", "fy_n"),
        ] {
            let on = [("axle", axle), ("sweep", sweep)];
            let mut counts = Vec::new();
            for load in curves.distinct(&on, "load_factor") {
                let at = [on[0], on[1], ("load_factor", load.as_str())];
                for model in curves.distinct(&at, "model") {
                    let of = [at[0], at[1], at[2], ("model", model.as_str())];
                    if sweep == "friction_circle" {
                        for alpha in curves.distinct(&of, "alpha_deg") {
                            let one = [of[0], of[1], of[2], of[3], ("alpha_deg", alpha.as_str())];
                            counts.push(curves.count(&one, &[x, y]));
                        }
                    } else {
                        counts.push(curves.count(&of, &[x, y]));
                    }
                }
            }
            counts.retain(|n| *n > 0);
            e.insert(format!("{stem}_{axle}"), counts);
        }
        let mut counts = Vec::new();
        for step in ["slip angle", "slip ratio"] {
            let on = [("axle", axle), ("step", step)];
            let models = transient.distinct(&on, "model");
            for load in transient.distinct(&on, "load_factor") {
                for model in &models {
                    let of = [
                        on[0],
                        on[1],
                        ("load_factor", load.as_str()),
                        ("model", model),
                    ];
                    counts.push(transient.count(&of, &["s_m", "relaxed_n"]));
                }
            }
        }
        counts.retain(|n| *n > 0);
        e.insert(format!("tyre_transient_{axle}"), counts);
        let along = |contact: &str, y: &str| {
            cleat.count(&[("axle", axle), ("contact", contact)], &["x_m", y])
        };
        e.insert(
            format!("tyre_cleat_{axle}"),
            vec![
                along("point", "road_z_m"),
                along("enveloped", "effective_z_m"),
                along("point", "fz_axle_n"),
                along("enveloped", "fz_axle_n"),
                along("point", "fx_axle_n"),
                along("enveloped", "fx_axle_n"),
            ],
        );
    }
    let ggv = Csv::read(csv, "limits_ggv");
    let counts = ggv
        .distinct(&[], "speed_mps")
        .iter()
        .map(|v| ggv.count(&[("speed_mps", v)], &["ay_g", "ax_g"]))
        .collect();
    e.insert("limits_ggv".into(), counts);
    let speed = Csv::read(csv, "limits_speed");
    let limit = |k: &str| speed.count(&[], &["speed_mps", k]);
    e.insert(
        "limits_speed".into(),
        vec![
            limit("lateral_max_g"),
            limit("drive_max_g"),
            limit("brake_max_g"),
        ],
    );
    e.insert("limits_skidpad".into(), vec![limit("lateral_max_g")]);
    let lap = Csv::read(csv, "lap_trace");
    let counts = lap
        .distinct(&[], "lap")
        .iter()
        .map(|l| lap.count(&[("lap", l)], &["s_m", "v_mps"]))
        .collect();
    e.insert("lap_speed".into(), counts);
    e.insert("lap_map".into(), Vec::new());
    e.insert("ride_cases".into(), Vec::new());
    e
}

fn export_and_plot(dir: &Path) -> (std::path::PathBuf, std::path::PathBuf) {
    let (csv, svg) = (dir.join("csv"), dir.join("svg"));
    for (command, out) in [("export", &csv), ("plot", &svg)] {
        let o = trackside(&[command, "--out", out.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(0), "{command}: {}", stderr(&o));
    }
    (csv, svg)
}

#[test]
fn every_plot_is_svg_and_draws_every_row_of_its_series() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, svg) = export_and_plot(dir.path());
    let expected = expected(&csv);
    let mut seen = 0;
    for entry in std::fs::read_dir(&svg).unwrap() {
        let path = entry.unwrap().path();
        let stem = path.file_stem().unwrap().to_str().unwrap().to_string();
        let d = drawn(&path);
        assert!(
            d.texts.iter().any(|t| t.contains(SETUP_NAME)),
            "{stem}: no title with the setup's name"
        );
        for line in &d.lines {
            for &(x, y) in line {
                assert!(
                    (0.0..=d.size.0).contains(&x) && (0.0..=d.size.1).contains(&y),
                    "{stem}: point {x},{y} off the canvas"
                );
            }
        }
        let counts: Vec<usize> = d.lines.iter().map(Vec::len).collect();
        match stem.as_str() {
            // Not tables: the sweeps (four metrics and J) and |H(f)| (four metrics), each
            // series over the same dampers or frequencies.
            "ride_rms_cf" | "ride_rms_cr" | "ride_transfer" => {
                let n = if stem == "ride_transfer" { 4 } else { 5 };
                assert_eq!(counts.len(), n, "{stem}");
                assert!(
                    counts.iter().all(|c| *c == counts[0] && *c > 10),
                    "{stem}: {counts:?}"
                );
            }
            _ => assert_eq!(
                Some(&counts),
                expected.get(&stem),
                "{stem}: the series drawn against the CSV's"
            ),
        }
        let dots = match stem.as_str() {
            "lap_map" => Csv::read(&csv, "lap_trace").count(&[], &["x_m", "y_m", "v_mps"]),
            "limits_skidpad" => {
                Csv::read(&csv, "limits_skidpad").count(&[], &["speed_mps", "lateral_g"])
            }
            _ => 0,
        };
        assert_eq!(d.dots, dots, "{stem}: dots");
        seen += 1;
    }
    assert_eq!(seen, expected.len() + 3, "a file for every chart");
}

#[test]
fn the_distance_rises_and_every_ranking_case_is_a_labelled_cell() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, svg) = export_and_plot(dir.path());
    // x(t) is the third line of accel_vat: time runs right, distance up (SVG y down).
    let d = drawn(&svg.join("accel_vat.svg"));
    let x_of_t = &d.lines[2];
    assert!(
        x_of_t
            .windows(2)
            .all(|w| w[1].0 >= w[0].0 && w[1].1 <= w[0].1)
    );
    assert!(x_of_t.first().unwrap().1 > x_of_t.last().unwrap().1 + 100.0);
    // Each case's J, to three decimals, is written in its cell.
    let cases = Csv::read(&csv, "ride_cases");
    let d = drawn(&svg.join("ride_cases.svg"));
    let cost = cases.col("cost");
    assert!(!cases.rows.is_empty());
    for row in &cases.rows {
        let j = format!("{:.3}", row[cost].parse::<f64>().unwrap());
        assert!(d.texts.contains(&j), "J {j} is in no cell");
    }
}

#[test]
fn two_runs_write_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    for out in [&a, &b] {
        let o = trackside(&[
            "plot",
            "--out",
            out.to_str().unwrap(),
            "--set",
            "ride.speed_kmh=80",
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    }
    let mut names: Vec<_> = std::fs::read_dir(&a)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    names.sort();
    assert!(names.len() > 20);
    for name in names {
        let (x, y) = (
            std::fs::read(a.join(&name)).unwrap(),
            std::fs::read(b.join(&name)).unwrap(),
        );
        assert!(x == y, "{name:?} differs between runs");
    }
}

#[test]
fn bad_input_and_unwritable_targets_exit_1_with_a_message() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("svg");
    let out_arg = out.to_str().unwrap();
    let o = trackside(&["plot", "--out", out_arg, "--set", "vehicle.mass_kg=0"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("--set vehicle.mass_kg"),
        "{}",
        stderr(&o)
    );
    let o = trackside(&["plot", "--out", out_arg, "--set", "vehicle.mass_kg"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("is not KEY=VALUE"), "{}", stderr(&o));
    let o = trackside(&[
        "plot",
        "tests/fixtures/bad/several-errors.toml",
        "--out",
        out_arg,
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("vehicle.mass_kg"), "{}", stderr(&o));
    let o = trackside(&["plot", "--out", out_arg, "--track", "no-such-track.csv"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--track"), "{}", stderr(&o));
    assert!(!out.exists(), "nothing is written for a bad setup");
    // A file where the folder should be.
    let file = dir.path().join("taken");
    std::fs::write(&file, "mine\n").unwrap();
    let o = trackside(&["plot", "--out", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("cannot plot"), "{}", stderr(&o));
    // A read-only plot is not replaced.
    std::fs::create_dir(&out).unwrap();
    let locked = out.join("accel_vat.svg");
    std::fs::write(&locked, "mine\n").unwrap();
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o444)).unwrap();
    let o = trackside(&["plot", "--out", out_arg]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("is read-only"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&locked).unwrap(), "mine\n");
}

#[test]
fn the_readme_lists_every_plot_file() {
    let dir = tempfile::tempdir().unwrap();
    let o = trackside(&["plot", "--out", dir.path().to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let section = readme
        .split("\n## Plots\n")
        .nth(1)
        .expect("a Plots section")
        .split("\n## ")
        .next()
        .unwrap();
    for line in stdout(&o).lines() {
        let name = Path::new(line).file_name().unwrap().to_str().unwrap();
        let generic = name
            .replace("_front.svg", "_AXLE.svg")
            .replace("_rear.svg", "_AXLE.svg");
        assert!(
            section.contains(&format!("`{name}`")) || section.contains(&format!("`{generic}`")),
            "README's Plots section does not list {name}"
        );
    }
}
