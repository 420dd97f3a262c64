//! `trackside sweep`, the real binary: its rows against `report --json --set` at the same
//! points, shards against the whole run, one thread against two, rule-breaking points and bad
//! arguments; a point written into the base setup against the same point the `--set` way.

use crate::common;

use common::{stderr, stdout, trackside};
use serde_json::Value as Json;
use trackside::sweep::{Base, Method, Vary, points};

/// Runs `sweep` with `args` into a fresh CSV file; returns the output and the file's text.
fn sweep(args: &[&str]) -> (std::process::Output, String) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep.csv");
    let mut all = vec!["sweep"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--out", out.to_str().unwrap()]);
    let o = trackside(&all);
    let text = std::fs::read_to_string(&out).unwrap_or_default();
    (o, text)
}

/// The CSV's header and rows, split by the csv crate (a reason may hold commas, quoted).
fn read_csv(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header = reader.headers().unwrap().iter().map(String::from).collect();
    let rows = reader
        .records()
        .map(|r| r.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

/// The number at a dotted path of a `report --json` document, read here apart from the
/// project's own reader.
fn at<'a>(report: &'a Json, path: &str) -> &'a Json {
    path.split('.').fold(report, |node, step| match node {
        Json::Array(items) => step.parse::<usize>().map_or(&Json::Null, |i| &items[i]),
        _ => &node[step],
    })
}

#[test]
fn grid_rows_equal_report_json_with_set_at_the_same_points() {
    let (o, text) = sweep(&[
        "--vary",
        "vehicle.mass_kg=270:290:3",
        "--vary",
        "aero.drag_coefficient=1.2:1.4:2",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // Quiet when stderr is not a terminal: no progress bar in a log.
    assert_eq!(stderr(&o), "");
    assert!(
        stdout(&o).contains("6 points, 0 breaking a rule"),
        "{}",
        stdout(&o)
    );
    let (header, rows) = read_csv(&text);
    assert_eq!(header[..2], ["vehicle.mass_kg", "aero.drag_coefficient"]);
    assert_eq!(header.last().unwrap(), "reason");
    // The default outputs are the headline figures, every analysis's.
    for path in [
        "accel.t_75m_event_s",
        "ride.best.cost",
        "events.points_total",
    ] {
        assert!(header.contains(&path.to_string()), "{header:?}");
    }
    // The grid: the first key slowest, both ends exact.
    let grid: Vec<(&str, &str)> = rows.iter().map(|r| (&*r[0], &*r[1])).collect();
    assert_eq!(
        grid,
        [
            ("270", "1.2"),
            ("270", "1.4"),
            ("280", "1.2"),
            ("280", "1.4"),
            ("290", "1.2"),
            ("290", "1.4")
        ]
    );
    // A sample of the points, each against a report of its own.
    for row in [&rows[1], &rows[4]] {
        let mass = format!("vehicle.mass_kg={}", row[0]);
        let drag = format!("aero.drag_coefficient={}", row[1]);
        let r = trackside(&["report", "--json", "--set", &mass, "--set", &drag]);
        assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
        let report: Json = serde_json::from_str(&stdout(&r)).unwrap();
        for (path, cell) in header[2..header.len() - 1].iter().zip(&row[2..]) {
            match at(&report, path).as_f64() {
                // The CSV keeps 12 significant digits.
                Some(v) => {
                    let c: f64 = cell.parse().unwrap_or_else(|_| panic!("{path}: {cell:?}"));
                    assert!((c - v).abs() <= 1e-11 * v.abs(), "{path}: {c} against {v}");
                }
                None => assert_eq!(cell, "", "{path}"),
            }
        }
        assert_eq!(row.last().unwrap(), "");
    }
}

#[test]
fn shards_interleaved_are_the_whole_run_and_the_pool_size_changes_nothing() {
    // Damper values re-run the ride alone: cheap points after each thread's first.
    let vary = [
        "--vary",
        "suspension.front.damper_ns_per_m=1200:2000:5",
        "--vary",
        "suspension.rear.damper_ns_per_m=1500:2500:2",
    ];
    let run = |extra: &[&str]| {
        let args: Vec<&str> = vary.iter().chain(extra).copied().collect();
        let (o, text) = sweep(&args);
        assert_eq!(o.status.code(), Some(0), "{extra:?}: {}", stderr(&o));
        text
    };
    let one = run(&["--jobs", "1"]);
    let two = run(&["--jobs", "2"]);
    assert_eq!(one, two);
    let (header, rows) = read_csv(&one);
    assert_eq!(rows.len(), 10);
    let shards: Vec<(Vec<String>, Vec<Vec<String>>)> = (0..3)
        .map(|i| read_csv(&run(&["--shard", &format!("{i}/3"), "--jobs", "2"])))
        .collect();
    // Point k is in shard k mod 3, as its row (k div 3).
    let mut merged = Vec::new();
    for k in 0..rows.len() {
        let (shard_header, shard_rows) = &shards[k % 3];
        assert_eq!(shard_header, &header);
        merged.push(shard_rows[k / 3].clone());
    }
    assert_eq!(shards.iter().map(|s| s.1.len()).sum::<usize>(), 10);
    assert_eq!(merged, rows);
    // A Latin hypercube is the same for any pool, each point inside the box.
    let lhs = |jobs: &str| {
        let (o, text) = sweep(&[
            "--vary",
            "suspension.front.damper_ns_per_m=1200:2000",
            "--method",
            "lhs",
            "--samples",
            "6",
            "--outputs",
            "ride.baseline.cost",
            "--jobs",
            jobs,
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        text
    };
    let lhs_one = lhs("1");
    assert_eq!(lhs_one, lhs("2"));
    let (_, samples) = read_csv(&lhs_one);
    let mut strata: Vec<usize> = samples
        .iter()
        .map(|r| {
            let c: f64 = r[0].parse().unwrap();
            assert!((1200.0..=2000.0).contains(&c), "{c}");
            ((c - 1200.0) / 800.0 * 6.0) as usize
        })
        .collect();
    strata.sort_unstable();
    assert_eq!(strata, [0, 1, 2, 3, 4, 5]);
}

#[test]
fn a_point_that_breaks_a_rule_is_a_row_with_the_reason_report_gives() {
    let (o, text) = sweep(&[
        "--vary",
        "vehicle.mass_kg=40:285:2",
        "--vary",
        "vehicle.front_weight_fraction=0.1:0.47:2",
        "--outputs",
        "accel.t_75m_event_s",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("4 points, 3 breaking a rule"),
        "{}",
        stdout(&o)
    );
    let (_, rows) = read_csv(&text);
    for row in &rows {
        let r = trackside(&[
            "report",
            "--summary",
            "--set",
            &format!("vehicle.mass_kg={}", row[0]),
            "--set",
            &format!("vehicle.front_weight_fraction={}", row[1]),
        ]);
        if row[3].is_empty() {
            assert_eq!(r.status.code(), Some(0));
            assert!(row[2].parse::<f64>().is_ok(), "{row:?}");
        } else {
            // The same problems `--set` reports, on one line, and no output.
            assert_eq!(r.status.code(), Some(1));
            let err = stderr(&r);
            let reported: Vec<&str> = err
                .lines()
                .map(|l| l.strip_prefix("--set ").unwrap_or(l))
                .collect();
            assert_eq!(row[3], reported.join("; "));
            assert_eq!(row[2], "");
        }
    }
    assert!(rows[0][3].contains("40 is out of range"), "{:?}", rows[0]);
    assert!(rows[2][3].contains("breaks the rule"), "{:?}", rows[2]);
}

#[test]
fn bad_arguments_exit_1_naming_the_problem() {
    let cases: [(&[&str], &str); 6] = [
        (
            &["--vary", "vehicle.mas_kg=270:300:3"],
            "did you mean `vehicle.mass_kg`?",
        ),
        (&["--vary", "tyres.model=1:2:3"], "number keys only"),
        (&["--vary", "vehicle.mass_kg=270:300"], "a grid needs N"),
        (
            &["--vary", "vehicle.mass_kg=270:x:3"],
            "`x` is not a number",
        ),
        (
            &["--vary", "vehicle.mass_kg=270:300:3", "--shard", "2/2"],
            "is not I/N",
        ),
        (
            &[
                "--vary",
                "vehicle.mass_kg=270:300:3",
                "--outputs",
                "accel.t_75m_evnt_s",
            ],
            "did you mean `accel.t_75m_event_s`?",
        ),
    ];
    for (args, message) in cases {
        let (o, text) = sweep(args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(stderr(&o).contains(message), "{args:?}: {}", stderr(&o));
        assert_eq!(text, "", "{args:?}: nothing written");
    }
    let (o, _) = sweep(&["--vary", "vehicle.mass_kg=1:2", "--method", "lhs"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("needs --samples"), "{}", stderr(&o));
}

#[test]
fn a_point_written_into_the_base_setup_is_the_setup_set_gives() {
    // A wide grid over keys read by rules (the mass and the weight split), by the files (the
    // shipped skidpad track, here the autocross's, follows the skidpad radius) and by nothing
    // else, out of range too.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("skidpad-laps.toml");
    let text = std::fs::read_to_string(common::setup_path("fs-ev.toml")).unwrap();
    let text = text.replace("[events]\n", "[events]\nautocross_track = \"fs-skidpad\"\n");
    std::fs::write(&path, text).unwrap();
    let file = trackside::setup::load(&path, &[]).unwrap();
    assert_eq!(file.setup.events.autocross_track, "fs-skidpad");
    let base = Base::of(&file);
    let vary: Vec<Vary> = [
        "vehicle.mass_kg=40:400:4",
        "vehicle.front_weight_fraction=0.05:0.8:4",
        "events.skidpad_radius_m=0.5:30:3",
        "aero.downforce_coefficient=-3:3.3:2",
    ]
    .iter()
    .map(|v| Vary::parse(v).unwrap())
    .collect();
    let (mut kept, mut refused) = (0, 0);
    for values in points(&vary, Method::Grid).unwrap() {
        let written = base.at(&vary, &values);
        assert_eq!(written, base.parsed(&vary, &values), "{values:?}");
        match written {
            Ok(_) => kept += 1,
            Err(_) => refused += 1,
        }
    }
    assert!(
        kept >= 10 && refused >= 10,
        "{kept} kept, {refused} refused"
    );
}
