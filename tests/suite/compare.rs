//! `trackside compare`: a setup against itself changes nothing; against a copy with one key
//! changed it lists that key, and every figure's difference is the difference of the two
//! setups' own `report --json` values.

use crate::common;

use common::{stderr, stdout, trackside};
use serde_json::Value;
use trackside::headline::{HEADLINES, number_at};

fn json_of(args: &[&str]) -> Value {
    let o = trackside(args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    serde_json::from_str(&stdout(&o)).unwrap()
}

#[test]
fn a_setup_compared_with_itself_differs_nowhere() {
    let doc = json_of(&[
        "compare",
        "setups/fs-combustion.toml",
        "setups/fs-combustion.toml",
        "--json",
    ]);
    let compare = &doc["compare"];
    assert_eq!(compare["changed_keys"].as_array().unwrap().len(), 0);
    let figures = compare["figures"].as_array().unwrap();
    assert_eq!(figures.len(), HEADLINES.len());
    for f in figures {
        assert_eq!(f["delta"].as_f64(), Some(0.0), "{f}");
        assert!(f["better"].is_null() || f["better"] == "same", "{f}");
    }
}

#[test]
fn one_changed_key_is_listed_and_the_deltas_are_those_of_two_reports() {
    let (_dir, copy) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let text = std::fs::read_to_string(&copy)
        .unwrap()
        .replace("cg_height_m = 0.27", "cg_height_m = 0.31");
    std::fs::write(&copy, text).unwrap();
    let copy = copy.to_str().unwrap();
    let doc = json_of(&["compare", "setups/fs-ev.toml", copy, "--json"]);
    let changed = doc["compare"]["changed_keys"].as_array().unwrap();
    assert_eq!(changed.len(), 1);
    assert_eq!(changed[0]["key"], "vehicle.cg_height_m");
    assert_eq!(
        (changed[0]["base"].as_str(), changed[0]["other"].as_str()),
        (Some("0.27"), Some("0.31"))
    );

    let base = json_of(&["report", "setups/fs-ev.toml", "--json"]);
    let other = json_of(&["report", copy, "--json"]);
    for f in doc["compare"]["figures"].as_array().unwrap() {
        let path = f["path"].as_str().unwrap();
        let (b, o) = (
            number_at(&base, path).unwrap(),
            number_at(&other, path).unwrap(),
        );
        assert_eq!(f["base"].as_f64(), Some(b), "{path}");
        assert_eq!(f["other"].as_f64(), Some(o), "{path}");
        // JSON numbers read back to within an ulp, so the difference is compared to 1e-12.
        let delta = f["delta"].as_f64().unwrap();
        assert!(
            (delta - (o - b)).abs() <= 1e-12 * b.abs().max(o.abs()),
            "{path}"
        );
    }
    let acceleration = &doc["compare"]["figures"][0];
    assert_eq!(acceleration["path"], "accel.t_75m_event_s");
    let verdict = if acceleration["delta"].as_f64().unwrap() > 0.0 {
        "base"
    } else {
        "other"
    };
    assert_eq!(acceleration["better"], verdict);
}

#[test]
fn the_text_says_which_is_better_in_words() {
    let (_dir, copy) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let text = std::fs::read_to_string(&copy)
        .unwrap()
        .replace("mass_kg = 285 ", "mass_kg = 295 ");
    std::fs::write(&copy, text).unwrap();
    let o = trackside(&["compare", "setups/fs-ev.toml", copy.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("vehicle.mass_kg: 285 -> 295"), "{out}");
    let line = out
        .lines()
        .find(|l| l.starts_with("acceleration event, 75 m"))
        .unwrap();
    assert!(
        line.contains(" s (worse)") && line.contains("  +0."),
        "{line}"
    );
}

#[test]
fn a_missing_setup_exits_1() {
    let o = trackside(&["compare", "setups/fs-ev.toml", "setups/nope.toml"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("nope.toml"), "{}", stderr(&o));
}
