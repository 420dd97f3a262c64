//! The Limits screen driven by real key events: snapshots at 80x24 and 120x40 of each chart
//! (`c`), each table (`d`) and other speeds (`v`, `V`), an edit through the screen's editor,
//! the numbers shown against the limits tables' own cells, and a car without a g-g-V.

use crate::common;

use common::tui::{builtin_app, go_to, key, press, screen, show, snapshot, view};
use crossterm::event::{KeyCode, KeyModifiers};

use std::sync::Arc;

use trackside::car::{CarInputs, Limits};
use trackside::table::{Cell, format_significant};
use trackside::tui::app::App;
use trackside::tui::screens::limits::LimitsScreen;

fn limits_app() -> App {
    let mut app = builtin_app();
    show::<LimitsScreen>(&mut app);
    app
}

fn limits(app: &App) -> &Limits {
    &app.results.as_ref().expect("results").limits
}

/// The cell of `key` in the row of table `id` where column `at` holds `value`.
fn cell(l: &Limits, id: &str, at: &str, value: &Cell, key: &str) -> Cell {
    let table = l.tables.iter().find(|t| t.id == id).unwrap();
    let column = |k: &str| table.columns.iter().position(|c| c.key == k).unwrap();
    let row = table.rows.iter().find(|r| &r[column(at)] == value).unwrap();
    row[column(key)].clone()
}

fn number(c: &Cell, digits: usize) -> String {
    match c {
        Cell::Number(v) => format_significant(*v, digits),
        other => panic!("not a number: {other:?}"),
    }
}

#[test]
fn start() {
    snapshot("start", &limits_app());
}

#[test]
fn charts_and_tables() {
    let mut app = limits_app();
    key(&mut app, KeyCode::Char('c'));
    snapshot("against_speed", &app);
    key(&mut app, KeyCode::Char('d'));
    snapshot("against_speed_per_speed", &app);
    key(&mut app, KeyCode::Char('c'));
    key(&mut app, KeyCode::Char('d'));
    let v = view::<LimitsScreen>(&app);
    assert_eq!((v.chart, v.table), (0, 0));
}

/// `v` steps up through the g-g-V's speeds, `V` back (from the first to the top speed).
#[test]
fn other_speeds() {
    let mut app = limits_app();
    for _ in 0..9 {
        key(&mut app, KeyCode::Char('v'));
    }
    snapshot("speed_10", &app);
    key(&mut app, KeyCode::Char('d'));
    snapshot("speed_10_per_speed", &app);
    let mut top = limits_app();
    press(&mut top, KeyCode::Char('V'), KeyModifiers::SHIFT);
    assert_eq!(view::<LimitsScreen>(&top).speed, 19);
    key(&mut top, KeyCode::Char('d'));
    snapshot("top_speed_per_speed", &top);
}

/// The header and the skidpad panel show the tables' own cells at the screen's precision.
#[test]
fn numbers_are_the_tables_cells() {
    let mut app = limits_app();
    for _ in 0..9 {
        key(&mut app, KeyCode::Char('v'));
    }
    let l = limits(&app);
    let speed = &l.ggv.as_ref().unwrap().speeds[9];
    let at = Cell::Number(speed.speed_mps);
    let of = |key: &str| cell(l, "limits_speed", "speed_mps", &at, key);
    let header = format!(
        " {} m/s · lateral {} g {} · drive {} g {} · brake {} g {}",
        format_significant(speed.speed_mps, 3),
        number(&of("lateral_max_g"), 3),
        of("lateral_limited_by").display(3),
        number(&of("drive_max_g"), 3),
        of("drive_limited_by").display(3),
        number(&of("brake_max_g"), 3),
        of("brake_limited_by").display(3),
    );
    for (w, h) in [(80, 24), (120, 40)] {
        let text = screen(&app, w, h);
        let line = text.lines().nth(1).unwrap();
        assert!(line.starts_with(&header), "{line}\n{header}");
        let mean = Cell::from("mean");
        let time = cell(l, "limits_skidpad", "lap", &mean, "time_s");
        assert!(text.contains(&number(&time, 4)), "{text}");
        let stiffness = cell(
            l,
            "limits_car",
            "key",
            &Cell::from("front_roll_stiffness_nm_per_rad"),
            "value",
        );
        assert!(text.contains(&number(&stiffness, 3)), "{text}");
    }
}

/// A stiffer front bar, nudged in the screen's editor, moves lateral load transfer off the
/// rear axle, which limits at 5 m/s: the lateral limit in the header rises to the new table's.
#[test]
fn a_front_bar_nudged_in_the_editor_raises_the_rear_limited_lateral_limit() {
    let mut app = limits_app();
    let before = limits(&app).ggv.as_ref().unwrap().speeds[0].clone();
    go_to(&mut app, "suspension.front.anti_roll_bar_nm_per_rad");
    for _ in 0..10 {
        press(&mut app, KeyCode::Right, KeyModifiers::SHIFT);
    }
    assert_eq!(
        app.setup.suspension.front.anti_roll_bar_nm_per_rad,
        10_000.0
    );
    let after = limits(&app).ggv.as_ref().unwrap().speeds[0].clone();
    let (b, a) = (
        before.lateral.as_ref().unwrap(),
        after.lateral.as_ref().unwrap(),
    );
    assert!(a.magnitude_mps2 > b.magnitude_mps2, "{a:?} not above {b:?}");
    let shown = format!(
        "lateral {} g",
        number(
            &cell(
                limits(&app),
                "limits_speed",
                "speed_mps",
                &Cell::Number(after.speed_mps),
                "lateral_max_g"
            ),
            3
        )
    );
    let text = screen(&app, 80, 24);
    assert!(text.lines().nth(1).unwrap().contains(&shown), "{text}");
    snapshot("front_bar_10000", &app);
}

/// Every chart and table at both sizes and at every speed, none showing NaN.
fn every_view(app: &mut App) -> Vec<String> {
    let mut frames = Vec::new();
    for _ in 0..2 {
        for _ in 0..2 {
            for _ in 0..21 {
                for (w, h) in [(80, 24), (120, 40)] {
                    let text = screen(app, w, h);
                    assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
                    frames.push(text);
                }
                key(app, KeyCode::Char('v'));
            }
            key(app, KeyCode::Char('d'));
        }
        key(app, KeyCode::Char('c'));
    }
    frames
}

/// A car too slow for a g-g-V (its top speed under 5 m/s at a 500 rpm rev limit) says why in
/// the header and the chart, and still shows its skidpad; no results at all say why too.
#[test]
fn a_car_without_a_ggv_says_why() {
    let mut app = limits_app();
    let setup = app.setup.clone();
    let results = app.results.as_mut().expect("results");
    let mut inputs = CarInputs::of(&setup);
    inputs.rev_limit_rpm = 500.0;
    results.limits = Arc::new(Limits::of(&inputs));
    let frames = every_view(&mut app);
    let why = "the top speed (0.902 m/s) is not above 5 m/s";
    assert!(
        frames[0].contains(&format!("no g-g-V: {why}")),
        "{}",
        frames[0]
    );
    assert!(frames[0].contains("No g-g-V diagram"), "{}", frames[0]);
    assert!(frames[0].contains("powertrain"), "{}", frames[0]);
    snapshot("no_ggv", &app);

    let mut none = limits_app();
    none.results = None;
    assert!(screen(&none, 80, 24).contains("No limits"));

    let mut far = limits_app();
    far.view_mut::<LimitsScreen>().unwrap().speed = 99;
    every_view(&mut far);
}

/// Help lists the screen's own keys.
#[test]
fn help_lists_the_speed_keys() {
    let mut app = limits_app();
    key(&mut app, KeyCode::Char('?'));
    let text = screen(&app, 120, 40);
    for line in [
        "next speed of the g-g-V",
        "the speed before",
        "next chart: g-g",
    ] {
        assert!(text.contains(line), "{line}: {text}");
    }
}
