//! The lap through the real binary: `--track` on `report` and `export`, bad track files
//! refused at their line with exit 1, and a setup naming a track that is not there (the lap
//! says why, the other analyses run, `check` names it).

use crate::common;

use common::{stderr, stdout, trackside};

fn json(args: &[&str]) -> serde_json::Value {
    let o = trackside(args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    serde_json::from_str(&stdout(&o)).unwrap()
}

#[test]
fn report_track_selects_the_lap_and_keeps_the_contract_keys() {
    let report = json(&["report", "--json", "--track", "fs-skidpad"]);
    let lap = &report["lap"];
    for key in ["track", "length_m", "time_s", "sectors"] {
        assert!(!lap[key].is_null(), "lap.{key}");
    }
    assert_eq!(lap["track"], "fs-skidpad");
    assert_eq!(lap["closed"], true);
    let skidpad = report["limits"]["skidpad"]["left"]["time_s"]
        .as_f64()
        .unwrap();
    let time = lap["time_s"].as_f64().unwrap();
    assert!(
        (time / skidpad - 1.0).abs() < 1e-3,
        "{time} against {skidpad}"
    );
    assert!(
        report["tables"]["lap_trace"]["rows"]
            .as_array()
            .unwrap()
            .len()
            > 100
    );
    // Without --track: the setup's autocross track.
    let plain = json(&["report", "--json"]);
    assert_eq!(plain["lap"]["track"], "fs-autocross");
    assert_eq!(plain["lap"]["endurance"]["track"], "fs-endurance");
}

#[test]
fn a_bad_track_file_exits_1_naming_its_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.csv");
    std::fs::write(&file, "x_m,y_m\n0,0\n1,0\n# a comment\n2,oops\n").unwrap();
    let path = file.to_str().unwrap();
    for command in [
        vec!["report", "--track", path],
        vec![
            "export",
            "--out",
            dir.path().to_str().unwrap(),
            "--track",
            path,
        ],
    ] {
        let o = trackside(&command);
        assert_eq!(o.status.code(), Some(1), "{command:?}");
        assert!(
            stderr(&o).contains(&format!("{path}:5: y_m: `oops` is not a number")),
            "{}",
            stderr(&o)
        );
    }
    let o = trackside(&["report", "--track", "no/such/track.csv"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("no/such/track.csv"), "{}", stderr(&o));
}

#[test]
fn export_writes_the_lap_tables_of_the_selected_track() {
    let dir = tempfile::tempdir().unwrap();
    let track = dir.path().join("oval.csv");
    std::fs::write(
        &track,
        "kind,length_m,radius_m\nstraight,50,\nleft,31.41592653589793,10\nstraight,50,\nleft,31.41592653589793,10\n",
    )
    .unwrap();
    let out = dir.path().join("csv");
    let o = trackside(&[
        "export",
        "--out",
        out.to_str().unwrap(),
        "--track",
        track.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let trace = std::fs::read_to_string(out.join("lap_trace.csv")).unwrap();
    assert!(
        trace.starts_with("s_m,x_m,y_m,curvature_per_m,v_mps,"),
        "{trace}"
    );
    let sectors = std::fs::read_to_string(out.join("lap_sectors.csv")).unwrap();
    assert_eq!(sectors.lines().count(), 4, "{sectors}");
    assert!(out.join("lap_corners.csv").exists());
}

#[test]
fn a_missing_setup_track_is_named_and_the_other_analyses_run() {
    let dir = tempfile::tempdir().unwrap();
    let setup = dir.path().join("car.toml");
    let text = std::fs::read_to_string(common::setup_path("fs-combustion.toml")).unwrap();
    let text = text.replacen(
        "[events]\n",
        "[events]\nautocross_track = \"gone.csv\"\n",
        1,
    );
    assert!(text.contains("gone.csv"));
    std::fs::write(&setup, text).unwrap();
    let path = setup.to_str().unwrap();
    let o = trackside(&["report", path, "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("events.autocross_track"),
        "{}",
        stderr(&o)
    );
    let report: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let error = report["lap"]["error"].as_str().unwrap();
    assert!(
        error.starts_with("events.autocross_track: ") && error.contains("gone.csv"),
        "{error}"
    );
    assert!(report["accel"]["t_75m_s"].as_f64().is_some());
    assert!(report["lap"]["endurance"]["time_s"].as_f64().is_some());
    let o = trackside(&["check", path]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("events.autocross_track"),
        "{}",
        stderr(&o)
    );
}
