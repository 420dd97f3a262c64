//! The workbench against a baseline: `--baseline OTHER.toml` and `--baseline git:REV`, the
//! pin (`b`) and clear (`B`) keys, every header's line against the baseline, the Δ columns
//! and the Setup screen's marks, driven by real key events and drawn at 80x24 and 120x40.

use crate::common;

use std::path::Path;
use std::process::Command;

use common::tui::{builtin_app, go_to, key, screen, screen_with, show, snapshot, typed};
use common::{setup_path, stderr, trackside};
use crossterm::event::KeyCode;
use serde_json::Value;
use trackside::baseline::{self, Source};
use trackside::headline::{HEADLINES, number_at};
use trackside::setup;
use trackside::tui::app::App;
use trackside::tui::screens::accel::AccelScreen;
use trackside::tui::screens::lap::LapScreen;
use trackside::tui::screens::registry;
use trackside::tui::screens::ride::RideScreen;
use trackside::tui::theme::Theme;

/// The FS EV setup in the workbench, against the combustion car as its baseline, both named
/// as a user in the project's folder names them (tests run there).
fn ev_against_combustion() -> App {
    let ev = setup::load(Path::new("setups/fs-ev.toml"), &[]).unwrap();
    let combustion = Path::new("setups/fs-combustion.toml");
    let base = baseline::load(&Source::File(combustion), None).unwrap();
    App::new(ev).with_baseline(Some(base))
}

/// `report --json` of a setup file, from the real binary.
fn report(path: &Path) -> Value {
    let o = trackside(&["report", path.to_str().unwrap(), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    serde_json::from_slice(&o.stdout).unwrap()
}

/// The number after `Δ` that follows `name ` on the screen's baseline line (the line that
/// starts ` base`), as drawn.
fn drawn_delta(text: &str, name: &str) -> f64 {
    let line = text
        .lines()
        .find(|l| l.starts_with(" base"))
        .unwrap_or_else(|| panic!("no baseline line in\n{text}"));
    let after = line
        .split(&format!("{name} "))
        .nth(1)
        .unwrap_or_else(|| panic!("{name} not in {line:?}"));
    let delta = after
        .split('Δ')
        .nth(1)
        .unwrap_or_else(|| panic!("no Δ after {name} in {line:?}"));
    let number: String = delta
        .chars()
        .take_while(|c| c.is_ascii_digit() || matches!(c, '+' | '-' | '.'))
        .collect();
    number.parse().unwrap_or_else(|_| panic!("{delta:?}"))
}

#[test]
fn every_screen_compares_headline_figures_only() {
    for screen in registry() {
        for shown in screen.headlines() {
            assert!(
                HEADLINES.iter().any(|h| h.path == shown.path),
                "{}: {} is not a headline figure",
                screen.title(),
                shown.path
            );
        }
    }
}

#[test]
fn the_screens_against_a_baseline_file() {
    let mut app = ev_against_combustion();
    snapshot("setup_against_combustion", &app);
    show::<AccelScreen>(&mut app);
    snapshot("acceleration_against_combustion", &app);
    show::<RideScreen>(&mut app);
    snapshot("ride_against_combustion", &app);
}

#[test]
fn the_header_delta_is_the_difference_of_two_reports() {
    let base = report(&setup_path("fs-combustion.toml"));
    let other = report(&setup_path("fs-ev.toml"));
    let delta = |path: &str| number_at(&other, path).unwrap() - number_at(&base, path).unwrap();
    let mut app = ev_against_combustion();
    for (index, name, path, decimals) in [
        (1, "FS event", "accel.t_75m_event_s", 3),
        (1, "0-100 m", "accel.t_100m_s", 3),
        (2, "J setup", "ride.baseline.cost", 4),
        (6, "lap", "lap.time_s", 2),
    ] {
        app.update(trackside::tui::app::Action::GoToScreen(index));
        let text = screen(&app, 120, 40);
        let drawn = drawn_delta(&text, name);
        let scale = 10f64.powi(decimals);
        assert!(
            (drawn - (delta(path) * scale).round() / scale).abs() < 0.5 / scale,
            "{path}: drawn {drawn}, the reports differ by {}",
            delta(path)
        );
        assert_ne!(delta(path), 0.0, "{path}: the two setups should differ");
    }
}

#[test]
fn without_colour_better_and_worse_are_words() {
    let mut app = ev_against_combustion();
    show::<AccelScreen>(&mut app);
    let plain = Theme {
        color: false,
        ascii: false,
    };
    for (w, h) in [(80, 24), (120, 40)] {
        let text = screen_with(&app, &plain, w, h);
        let line = text.lines().find(|l| l.starts_with(" base")).unwrap();
        assert!(
            line.contains("(better)") || line.contains("(worse)"),
            "{w}x{h}: {line:?}"
        );
        assert!(line.chars().count() <= usize::from(w), "{line:?}");
    }
}

#[test]
fn no_header_line_is_cut_with_a_baseline() {
    let mut app = ev_against_combustion();
    for index in 0..app.screens().len() {
        app.update(trackside::tui::app::Action::GoToScreen(index));
        for (w, h) in [(80, 24), (120, 40)] {
            let text = screen(&app, w, h);
            for line in text.lines().take(3) {
                assert!(line.chars().count() <= usize::from(w), "{line:?}");
                assert!(!line.contains("NaN"), "{line:?}");
            }
        }
    }
}

/// The built-in setup pinned as the baseline (285 kg), then nudged 5 kg heavier: the same
/// analysis speeds, cases, modes and CG heights on both sides.
fn pinned_then_5_kg_heavier() -> App {
    let mut app = builtin_app();
    key(&mut app, KeyCode::Char('b'));
    go_to(&mut app, "vehicle.mass_kg");
    for _ in 0..5 {
        key(&mut app, KeyCode::Right);
    }
    assert_eq!(app.setup.vehicle.mass_kg, 290.0);
    app
}

/// `report --json` of the built-in setup at `mass`, kg.
fn report_at_mass(mass: &str) -> Value {
    report_with(&[&format!("vehicle.mass_kg={mass}")])
}

/// `report --json` of the built-in setup with each `KEY=VALUE` of `set`.
fn report_with(set: &[&str]) -> Value {
    let mut args = vec!["report", "--json"];
    for s in set {
        args.extend(["--set", s]);
    }
    let o = trackside(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn pin_then_edit_shows_the_edits_effect_and_clear_takes_it_away() {
    let mut app = builtin_app();
    key(&mut app, KeyCode::Char('b'));
    let status = app.status.clone().unwrap().text;
    assert!(status.starts_with("baseline pinned: "), "{status}");
    let pinned = app.baseline().unwrap().results.as_ref().unwrap().generation;
    // Every figure is its own baseline.
    for h in HEADLINES {
        let f = app.against(h.path).unwrap();
        assert!(f.delta().is_none_or(|d| d == 0.0), "{}: {f:?}", h.path);
    }
    go_to(&mut app, "vehicle.mass_kg");
    for _ in 0..5 {
        key(&mut app, KeyCode::Right);
    }
    assert_eq!(app.setup.vehicle.mass_kg, 290.0);
    // The baseline is not solved again by an edit.
    assert_eq!(
        app.baseline().unwrap().results.as_ref().unwrap().generation,
        pinned
    );
    // The effect of the edit, from two independent solves of the built-in setup.
    let (before, after) = (report_at_mass("285"), report_at_mass("290"));
    let effect = |path: &str| number_at(&after, path).unwrap() - number_at(&before, path).unwrap();
    let event = app.against("accel.t_75m_event_s").unwrap();
    assert!((event.delta().unwrap() - effect("accel.t_75m_event_s")).abs() < 1e-12);
    assert_eq!(event.verdict(), Some("worse"), "more mass, a slower run");
    show::<AccelScreen>(&mut app);
    let text = screen(&app, 120, 40);
    let drawn = drawn_delta(&text, "FS event");
    assert!((drawn - (effect("accel.t_75m_event_s") * 1e3).round() / 1e3).abs() < 5e-4);
    snapshot("acceleration_pinned_then_mass_290", &app);
    show::<LapScreen>(&mut app);
    let drawn = drawn_delta(&screen(&app, 120, 40), "lap");
    assert!((drawn - (effect("lap.time_s") * 100.0).round() / 100.0).abs() < 5e-3);

    key(&mut app, KeyCode::Char('B'));
    assert_eq!(app.status.clone().unwrap().text, "baseline cleared");
    assert!(app.baseline().is_none() && app.against("lap.time_s").is_none());
    for (w, h) in [(80, 24), (120, 40)] {
        let text = screen(&app, w, h);
        let against = text.lines().any(|l| l.starts_with(" base"));
        assert!(!text.contains('Δ') && !against, "{text}");
    }
}

#[test]
fn the_setup_screen_marks_the_keys_that_differ_with_the_baseline_value() {
    let mut app = builtin_app();
    key(&mut app, KeyCode::Char('b'));
    go_to(&mut app, "vehicle.cg_height_m");
    key(&mut app, KeyCode::Right);
    key(&mut app, KeyCode::Right);
    let text = screen(&app, 80, 24);
    let line = text.lines().find(|l| l.contains("CG height")).unwrap();
    assert!(
        line.contains('≠') && line.contains("0.27 →") && line.contains("0.28"),
        "{line}"
    );
    assert!(text.contains("1 key differs"), "{text}");
    assert!(
        text.contains("baseline 0.27"),
        "the field info names it too:\n{text}"
    );
    snapshot("setup_pinned_then_cg_up", &app);
}

#[test]
fn help_and_the_key_bar_show_the_baseline_keys() {
    let mut app = builtin_app();
    key(&mut app, KeyCode::Char('?'));
    let help = screen(&app, 120, 40);
    assert!(help.contains("baseline: pin this setup"), "{help}");
    assert!(
        !help.contains("clear the baseline"),
        "no baseline, nothing to clear"
    );
    key(&mut app, KeyCode::Esc);
    assert!(!screen(&app, 80, 24).contains("b/B"));
    key(&mut app, KeyCode::Char('b'));
    let bar = screen(&app, 80, 24);
    assert!(
        bar.lines().last().unwrap().ends_with("q quit  b/B Δ"),
        "{bar}"
    );
    key(&mut app, KeyCode::Char('?'));
    let help = screen(&app, 120, 40);
    assert!(
        help.contains("With a baseline") && help.contains("clear the baseline"),
        "{help}"
    );
}

#[test]
fn a_setup_that_breaks_a_rule_is_not_pinned() {
    let mut app = builtin_app();
    go_to(&mut app, "ride.weight_heave");
    key(&mut app, KeyCode::Right);
    assert!(!app.problems.is_empty());
    key(&mut app, KeyCode::Char('b'));
    assert!(app.baseline().is_none());
    assert!(
        app.status
            .clone()
            .unwrap()
            .text
            .starts_with("nothing to pin")
    );
    // Without a baseline, B is not bound.
    let status = app.status.clone();
    key(&mut app, KeyCode::Char('B'));
    assert_eq!(app.status, status);
}

/// Runs git in `dir` with a fixed identity, so a commit needs no configuration.
fn git(dir: &Path, args: &[&str]) {
    let o = Command::new("git")
        .args([
            "-c",
            "user.name=t",
            "-c",
            "user.email=t@t",
            "-c",
            "commit.gpgsign=false",
        ])
        .args(args)
        .current_dir(dir)
        .output()
        .expect("git runs");
    assert!(o.status.success(), "git {args:?}: {}", stderr(&o));
}

#[test]
fn git_rev_is_the_setup_as_committed() {
    let dir = tempfile::tempdir().unwrap();
    let cars = dir.path().join("cars");
    std::fs::create_dir(&cars).unwrap();
    let file = cars.join("car.toml");
    std::fs::copy(setup_path("fs-ev.toml"), &file).unwrap();
    git(dir.path(), &["init", "-q"]);
    git(dir.path(), &["add", "."]);
    git(dir.path(), &["commit", "-q", "-m", "car"]);
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.contains("mass_kg = 285"));
    std::fs::write(&file, text.replace("mass_kg = 285", "mass_kg = 301")).unwrap();

    let opened = setup::load(&file, &[]).unwrap();
    assert_eq!(opened.setup.vehicle.mass_kg, 301.0);
    let base = baseline::load(&Source::of("git:HEAD"), Some(&file)).unwrap();
    assert_eq!(base.label, "git:HEAD");
    assert_eq!(base.setup.vehicle.mass_kg, 285.0);
    // The baseline is the committed file: only the edited key differs.
    let changed = trackside::compare::changed_keys(&base.setup, &opened.setup);
    assert_eq!(changed.len(), 1, "{changed:?}");
    assert_eq!(changed[0].key, "vehicle.mass_kg");

    // A revision without the file, and one that does not exist, are named.
    std::fs::write(dir.path().join("other.txt"), "x").unwrap();
    git(dir.path(), &["add", "other.txt"]);
    git(dir.path(), &["commit", "-q", "-m", "other"]);
    git(dir.path(), &["rm", "-q", "--cached", "cars/car.toml"]);
    git(dir.path(), &["commit", "-q", "-m", "car gone"]);
    let error = baseline::load(&Source::of("git:HEAD"), Some(&file))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("car.toml") && error.contains("cars/car.toml is not in revision `HEAD`"),
        "{error}"
    );
    let error = baseline::load(&Source::of("git:nope"), Some(&file))
        .unwrap_err()
        .to_string();
    assert!(error.contains("no revision `nope`"), "{error}");
    // The first commit has it still.
    let base = baseline::load(&Source::of("git:HEAD~2"), Some(&file)).unwrap();
    assert_eq!(base.setup.vehicle.mass_kg, 285.0);
}

#[test]
fn a_committed_setup_that_fails_validation_is_placed_in_its_revision() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("car.toml");
    let good = std::fs::read_to_string(setup_path("fs-ev.toml")).unwrap();
    std::fs::write(&file, good.replace("mass_kg = 285", "mass_kg = -3")).unwrap();
    git(dir.path(), &["init", "-q"]);
    git(dir.path(), &["add", "."]);
    git(dir.path(), &["commit", "-q", "-m", "bad"]);
    std::fs::write(&file, &good).unwrap();
    let error = baseline::load(&Source::of("git:HEAD"), Some(&file))
        .unwrap_err()
        .to_string();
    let line = good.lines().position(|l| l.starts_with("mass_kg")).unwrap() + 1;
    assert!(
        error.starts_with(&format!("HEAD:car.toml:{line}:")) && error.contains("vehicle.mass_kg"),
        "{error}"
    );
}

#[test]
fn the_workbench_refuses_a_bad_baseline_before_it_starts() {
    // Outside a git repository (the search for one stops at the temporary folder).
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("car.toml");
    std::fs::copy(setup_path("fs-ev.toml"), &file).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_trackside"))
        .args([file.to_str().unwrap(), "--baseline", "git:HEAD~1"])
        .env("GIT_CEILING_DIRECTORIES", dir.path().parent().unwrap())
        .output()
        .unwrap();
    let message = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{message}");
    assert!(
        message.contains("car.toml")
            && message.contains("git:HEAD~1")
            && message.contains("not in a git repository"),
        "{message}"
    );

    // The built-in setup is in no revision.
    let o = trackside(&["--baseline", "git:HEAD"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("built-in setup"), "{}", stderr(&o));

    // A baseline file that fails validation: `check`'s messages, the same exit code.
    let bad = dir.path().join("bad.toml");
    let good = std::fs::read_to_string(setup_path("fs-ev.toml")).unwrap();
    std::fs::write(&bad, good.replace("cg_height_m = 0.27", "cg_height_m = 9")).unwrap();
    let bad = bad.to_str().unwrap();
    let check = trackside(&["check", bad]);
    let o = trackside(&["setups/fs-ev.toml", "--baseline", bad]);
    assert_eq!(o.status.code(), check.status.code());
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(stderr(&o), stderr(&check));
    assert!(stderr(&o).contains("vehicle.cg_height_m"), "{}", stderr(&o));

    // A missing one, as for the setup itself.
    let o = trackside(&["setups/fs-ev.toml", "--baseline", "setups/no-such.toml"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("setups/no-such.toml"), "{}", stderr(&o));
}

#[test]
fn on_the_worker_the_laps_figures_are_compared_once_both_sides_laps_have_come() {
    let base = report(&setup_path("fs-combustion.toml"));
    let other = report(&setup_path("fs-ev.toml"));
    let mut app = ev_against_combustion().with_worker();
    // An edit and its undo: the setup is solved again on the worker, its laps after the
    // first wave, while the baseline's are solved on a worker of its own.
    go_to(&mut app, "vehicle.mass_kg");
    key(&mut app, KeyCode::Right);
    key(&mut app, KeyCode::Char('u'));
    let start = std::time::Instant::now();
    while app.is_waiting() {
        app.receive();
        assert!(
            start.elapsed().as_secs() < 120,
            "no answer from the workers"
        );
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    show::<LapScreen>(&mut app);
    let text = screen(&app, 120, 40);
    for (name, path) in [("lap", "lap.time_s"), ("points", "events.points_total")] {
        let delta = number_at(&other, path).unwrap() - number_at(&base, path).unwrap();
        let drawn = drawn_delta(&text, name);
        // Drawn to 4 significant figures of the larger value, about 0.1 at most.
        assert!(
            (drawn - delta).abs() < 0.1,
            "{path}: {drawn} against {delta}\n{text}"
        );
        assert_ne!(delta, 0.0, "{path}");
    }
    for index in 0..app.screens().len() {
        app.update(trackside::tui::app::Action::GoToScreen(index));
        let text = screen(&app, 120, 40);
        assert!(!text.contains("Δ…"), "screen {index} still waits:\n{text}");
    }
}

#[test]
fn the_handling_stability_table_has_the_setup_cars_delta() {
    // Pinned, then 5 kg heavier: the same analysis speeds on both sides.
    let mut app = pinned_then_5_kg_heavier();
    show::<trackside::tui::screens::handling::HandlingScreen>(&mut app);
    key(&mut app, KeyCode::Char('d'));
    let text = screen(&app, 80, 24);
    assert!(text.contains("Δ setup"), "{text}");
    let row = text
        .lines()
        .find(|l| l.contains("stat margin"))
        .unwrap_or_else(|| panic!("no static margin row in\n{text}"));
    let drawn: f64 = row
        .split_whitespace()
        .rev()
        .find_map(|w| w.trim_matches('│').parse().ok())
        .unwrap_or_else(|| panic!("no number in {row:?}"));
    let path = "handling.static_margin";
    let (base, other) = (report_at_mass("285"), report_at_mass("290"));
    let (b, o) = (
        number_at(&base, path).unwrap(),
        number_at(&other, path).unwrap(),
    );
    // Written to three significant figures of the larger value.
    assert!(
        (drawn - (o - b)).abs() <= 0.006 * b.abs().max(o.abs()),
        "{path}: drawn {drawn}, the reports differ by {}\n{row}",
        o - b
    );
    assert_ne!(o, b, "the mass moves the static margin");
}

/// The rows of the panel titled `title`, as drawn: each line's text between the panel's
/// borders, from the line under the title to the panel's foot.
fn panel_rows(text: &str, title: &str) -> Vec<String> {
    let lines: Vec<Vec<char>> = text.lines().map(|l| l.chars().collect()).collect();
    let top = lines
        .iter()
        .position(|l| l.iter().collect::<String>().contains(title))
        .unwrap_or_else(|| panic!("no panel {title:?} in\n{text}"));
    let title_at = lines[top]
        .windows(title.chars().count())
        .position(|w| w.iter().collect::<String>() == title)
        .unwrap();
    let left = lines[top][..title_at]
        .iter()
        .rposition(|c| *c == '╭')
        .unwrap();
    lines[top + 1..]
        .iter()
        .take_while(|l| l.get(left) == Some(&'│'))
        .map(|l| l[left + 1..].iter().take_while(|c| **c != '│').collect())
        .collect()
}

/// The number a `report --json` table holds at row `row`, column `key`.
fn table_number(report: &Value, table: &str, row: usize, key: &str) -> f64 {
    let t = &report["tables"][table];
    let column = t["columns"]
        .as_array()
        .unwrap()
        .iter()
        .position(|c| c["key"] == key)
        .unwrap_or_else(|| panic!("{table} has no column {key}"));
    t["rows"][row][column].as_f64().unwrap()
}

#[test]
fn the_limits_at_each_speed_have_the_baselines_at_the_same_speed() {
    // Pinned at the built-in final drive, then a longer one: the top speed, so every speed of
    // the g-g-V but the first, moves; the baseline's limits are read between its speeds.
    let mut app = builtin_app();
    key(&mut app, KeyCode::Char('b'));
    go_to(&mut app, "powertrain.final_drive_ratio");
    key(&mut app, KeyCode::Enter);
    for _ in 0..8 {
        key(&mut app, KeyCode::Backspace);
    }
    typed(&mut app, "4");
    key(&mut app, KeyCode::Enter);
    assert_eq!(app.setup.powertrain.final_drive_ratio, 4.0);
    show::<trackside::tui::screens::limits::LimitsScreen>(&mut app);
    key(&mut app, KeyCode::Char('d'));
    let text = screen(&app, 120, 40);
    let rows = panel_rows(&text, "limits per speed");
    let (before, after) = (
        report_with(&[]),
        report_with(&["powertrain.final_drive_ratio=4"]),
    );
    let speeds = |r: &Value| -> Vec<f64> {
        (0..r["tables"]["limits_speed"]["rows"]
            .as_array()
            .unwrap()
            .len())
            .map(|i| table_number(r, "limits_speed", i, "speed_mps"))
            .collect()
    };
    let (base_v, other_v) = (speeds(&before), speeds(&after));
    assert!(other_v.last() > base_v.last(), "the top speed moves up");
    let mut compared = (0, 0);
    for (k, row) in rows.iter().skip(1).enumerate().take(other_v.len()) {
        // The mark and v in 7 columns, then each limit in 10 (its number and the letter of
        // what limits it) and its Δ in 7.
        let chars: Vec<char> = row.chars().collect();
        let at = |from: usize, n: usize| chars[from..from + n].iter().collect::<String>();
        let v = other_v[k];
        let drawn_v: f64 = at(1, 6).trim().parse().unwrap();
        assert!((drawn_v - v).abs() <= 0.005 * v, "{row}");
        for (i, key) in ["lateral_max_g", "drive_max_g", "brake_max_g"]
            .iter()
            .enumerate()
        {
            let drawn = at(7 + 17 * i + 10, 7);
            let drawn = drawn.trim();
            if v > base_v[base_v.len() - 1] {
                assert_eq!(drawn, "(none)", "past the baseline's top speed: {row}");
                compared.1 += 1;
                continue;
            }
            // The baseline's limit at v, straight between its speeds either side.
            let j = base_v.iter().rposition(|b| *b <= v).unwrap();
            let at = |r: usize| table_number(&before, "limits_speed", r, key);
            let base_at_v = if j + 1 < base_v.len() {
                let t = (v - base_v[j]) / (base_v[j + 1] - base_v[j]);
                at(j) + t * (at(j + 1) - at(j))
            } else {
                at(j)
            };
            let expected = table_number(&after, "limits_speed", k, key) - base_at_v;
            let drawn: f64 = drawn
                .parse()
                .unwrap_or_else(|_| panic!("{drawn:?} in {row}"));
            assert!(
                (drawn - expected).abs() <= 0.0051,
                "{key} at {v} m/s: drawn {drawn}, expected {expected}\n{row}"
            );
            compared.0 += 1;
        }
    }
    assert!(
        compared.0 >= 30 && compared.1 >= 3,
        "{compared:?}\n{}",
        rows.join("\n")
    );
}

#[test]
fn the_lap_sectors_have_the_baselines_times_beside_them() {
    let mut app = pinned_then_5_kg_heavier();
    show::<LapScreen>(&mut app);
    for _ in 0..3 {
        key(&mut app, KeyCode::Char('d'));
    }
    let text = screen(&app, 120, 40);
    let rows = panel_rows(&text, "sectors and corners");
    assert!(rows[0].trim_end().ends_with("Δ s"), "{}", rows[0]);
    let (base, other) = (report_at_mass("285"), report_at_mass("290"));
    let sectors = other["tables"]["lap_sectors"]["rows"]
        .as_array()
        .unwrap()
        .len();
    assert!(sectors >= 2, "{sectors} sectors");
    for k in 0..sectors {
        let expected = table_number(&other, "lap_sectors", k, "time_s")
            - table_number(&base, "lap_sectors", k, "time_s");
        let drawn: f64 = rows[1 + k]
            .split_whitespace()
            .last()
            .and_then(|w| w.parse().ok())
            .unwrap_or_else(|| panic!("no Δ in {:?}", rows[1 + k]));
        assert!(
            (drawn - expected).abs() <= 0.0051,
            "sector {}: drawn {drawn}, expected {expected}",
            k + 1
        );
        assert!(expected > 0.0, "5 kg more is slower in every sector");
    }
}

/// The `tyre_comparison` row of `report` for the front axle at its static load and `model`.
fn front_static(report: &Value, model: &str, key: &str) -> f64 {
    let rows = report["tables"]["tyre_comparison"]["rows"]
        .as_array()
        .unwrap();
    let k = rows
        .iter()
        .position(|r| r[0] == "front" && r[1] == 1.0 && r[3] == model)
        .unwrap_or_else(|| panic!("no front static row of {model}"));
    table_number(report, "tyre_comparison", k, key)
}

#[test]
fn the_tyres_screen_compares_the_load_it_shows_with_the_baselines() {
    let mut app = pinned_then_5_kg_heavier();
    show::<trackside::tui::screens::tyres::TyresScreen>(&mut app);
    let text = screen(&app, 120, 40);
    let (base, other) = (report_at_mass("285"), report_at_mass("290"));
    let effect =
        |model: &str, key: &str| front_static(&other, model, key) - front_static(&base, model, key);
    // The header's line: the wheel load and the reference model's peak, to four figures.
    let fz = effect("Magic Formula 6.1", "fz_n");
    assert!(
        (drawn_delta(&text, "Fz") - fz).abs() <= 0.05,
        "{fz}\n{text}"
    );
    let fy = effect("Magic Formula 6.1", "peak_fy_n");
    assert!(
        (drawn_delta(&text, "|Fy|max") - fy).abs() <= 0.5,
        "{fy}\n{text}"
    );
    assert!(fz > 0.0 && fy > 0.0, "5 kg more loads the front tyre more");
    // The table: each model's peak |Fy| against the baseline's same model.
    let rows = panel_rows(&text, "Comparison at this load");
    assert!(rows[0].contains("Δ|Fy|"), "{}", rows[0]);
    for model in ["Magic Formula 6.1", "Simple MF", "Fiala", "Brush"] {
        let row = rows
            .iter()
            .find(|r| r.starts_with(model))
            .unwrap_or_else(|| panic!("no {model} row"));
        // ΔFx, Δ|Fy|, ΔCα are the last three numbers.
        let deltas: Vec<f64> = row
            .split_whitespace()
            .rev()
            .take(3)
            .map(|w| w.parse().unwrap())
            .collect();
        let expected = effect(model, "peak_fy_n");
        assert!(
            (deltas[1] - expected).abs() <= 0.5,
            "{model}: drawn {}, expected {expected}\n{row}",
            deltas[1]
        );
    }
}

/// The first row of a report table whose column `by` holds `value`, its number in `key`.
fn row_number(report: &Value, table: &str, (by, value): (&str, &str), key: &str) -> f64 {
    let t = &report["tables"][table];
    let column = |k: &str| {
        t["columns"]
            .as_array()
            .unwrap()
            .iter()
            .position(|c| c["key"] == k)
            .unwrap_or_else(|| panic!("{table} has no column {k}"))
    };
    let row = t["rows"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r[column(by)] == value)
        .unwrap_or_else(|| panic!("{table} has no {by} {value}"));
    row[column(key)].as_f64().unwrap()
}

/// The last number of the panel row that starts with `label`.
fn last_number(rows: &[String], label: &str) -> f64 {
    let row = rows
        .iter()
        .find(|r| r.trim_start().starts_with(label))
        .unwrap_or_else(|| panic!("no {label:?} row in\n{}", rows.join("\n")));
    row.split_whitespace()
        .rev()
        .find_map(|w| w.parse().ok())
        .unwrap_or_else(|| panic!("no number in {row:?}"))
}

#[test]
fn the_ride_modes_the_tangent_speeds_and_the_cg_study_have_their_deltas() {
    // Pinned, then 5 kg heavier: the same cases, modes and CG heights on both sides.
    let mut app = pinned_then_5_kg_heavier();
    let (base, other) = (report_at_mass("285"), report_at_mass("290"));
    let effect = |table: &str, by: (&str, &str), key: &str| {
        row_number(&other, table, by, key) - row_number(&base, table, by, key)
    };

    show::<RideScreen>(&mut app);
    for _ in 0..3 {
        key(&mut app, KeyCode::Char('d'));
    }
    let rows = panel_rows(&screen(&app, 120, 40), "modes");
    assert!(
        rows[1].contains("Δ f") && rows[1].contains("Δ ζ"),
        "{}",
        rows[1]
    );
    for mode in ["body heave", "body pitch"] {
        let row = rows.iter().find(|r| r.starts_with(mode)).unwrap();
        let numbers: Vec<f64> = row[mode.len()..]
            .split_whitespace()
            .map(|w| w.parse().unwrap())
            .collect();
        let (df, dzeta) = (
            effect("ride_modes", ("mode", mode), "f_hz"),
            effect("ride_modes", ("mode", mode), "zeta"),
        );
        // f to four figures (three decimals), ζ to three decimals.
        assert!((numbers[1] - df).abs() <= 5.1e-4, "{mode}: Δ f {df}\n{row}");
        assert!(
            (numbers[3] - dzeta).abs() <= 5.1e-4,
            "{mode}: Δ ζ {dzeta}\n{row}"
        );
        // The springs follow the ride frequency, which the mass does not move, but the same
        // dampers on a heavier car damp it less: the modes move.
        assert!(dzeta < 0.0 && df != 0.0, "{mode}: Δ f {df}, Δ ζ {dzeta}");
    }

    show::<trackside::tui::screens::handling::HandlingScreen>(&mut app);
    key(&mut app, KeyCode::Char('d'));
    key(&mut app, KeyCode::Char('d'));
    let rows = panel_rows(&screen(&app, 120, 40), "tangent speed");
    assert!(rows[0].contains("Δ setup"), "{}", rows[0]);
    let dv = effect("handling_tangent_speed", ("case", "setup"), "v_formula_mps");
    let drawn = last_number(&rows, "formula");
    assert!((drawn - dv).abs() <= 0.0051, "formula: drawn {drawn}, {dv}");

    show::<AccelScreen>(&mut app);
    key(&mut app, KeyCode::Char('d'));
    let text = screen(&app, 120, 40);
    let rows = panel_rows(&text, "CG height study");
    // The setup's own height, marked; its event time against the baseline's at that height.
    let own = rows
        .iter()
        .find(|r| r.trim_start().starts_with('▸'))
        .unwrap_or_else(|| panic!("no marked row in\n{text}"));
    let words: Vec<&str> = own.split_whitespace().collect();
    let height: f64 = words[1].parse::<f64>().unwrap() / 1e3;
    let at = |r: &Value| {
        let t = &r["tables"]["accel_cg_study"];
        t["rows"]
            .as_array()
            .unwrap()
            .iter()
            .find(|row| row[0] == "awd" && (row[1].as_f64().unwrap() - height).abs() < 1e-9)
            .unwrap_or_else(|| panic!("no AWD row at {height} m"))[2]
            .as_f64()
            .unwrap()
    };
    let expected = at(&other) - at(&base);
    let drawn: f64 = words[4].parse().unwrap();
    assert!(
        (drawn - expected).abs() <= 5.1e-4,
        "event at {height} m: drawn {drawn}, {expected}\n{own}"
    );
    assert!(expected > 0.0, "more mass, a slower run");
}

#[test]
fn a_baseline_lap_on_another_track_has_no_sector_or_corner_deltas() {
    let file = setup::builtin(&[]).unwrap();
    let other = setup::builtin(&["events.autocross_track=fs-endurance".parse().unwrap()])
        .unwrap()
        .setup;
    assert_ne!(
        file.setup.events.autocross_track,
        other.events.autocross_track
    );
    let base = baseline::Baseline {
        label: "endurance as the autocross".into(),
        setup: other,
    };
    let mut app = App::new(file).with_baseline(Some(base));
    show::<LapScreen>(&mut app);
    for _ in 0..3 {
        key(&mut app, KeyCode::Char('d'));
    }
    let text = screen(&app, 120, 40);
    // The header's lap time: two tracks' times, side by side, with no difference.
    let line = text.lines().find(|l| l.starts_with(" base")).unwrap();
    let after = line.split(" lap ").nth(1).unwrap_or_default();
    assert_eq!(after.split_whitespace().nth(1), Some("Δ(none)"), "{line}");
    let rows = panel_rows(&text, "sectors and corners");
    assert!(
        rows.iter()
            .any(|r| r.contains("the baseline's lap is on another track")),
        "{text}"
    );
    // The sectors' Δ column holds no number.
    for row in &rows[1..4] {
        assert!(row.trim_end().ends_with("(none)"), "{row}");
    }
}
