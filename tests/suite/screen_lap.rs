//! The Lap screen driven by real key events: snapshots at 80x24 and 120x40 of each chart
//! (`c`), each table (`d`) and the map by speed (`m`), an edit through the screen's editor,
//! the numbers shown against the analyses' own values and tables, a combustion car, a setup
//! whose track cannot be read.

use crate::common;

use common::setup_path;
use common::tui::{builtin_app, go_to, key, press, screen, show, snapshot, typed, view};
use crossterm::event::{KeyCode, KeyModifiers};

use trackside::setup;
use trackside::table::{Cell, Table};
use trackside::tui::app::App;
use trackside::tui::screens::lap::{LapScreen, MapColouring};

fn lap_app() -> App {
    let mut app = builtin_app();
    show::<LapScreen>(&mut app);
    app
}

/// The cell of column `key` in the row of `table` whose columns hold these texts.
fn cell(table: &Table, at: &[(&str, &str)], key: &str) -> Cell {
    let column = |k: &str| table.columns.iter().position(|c| c.key == k).unwrap();
    let row = table
        .rows
        .iter()
        .find(|r| at.iter().all(|(k, v)| r[column(k)] == Cell::from(*v)))
        .unwrap();
    row[column(key)].clone()
}

fn table<'a>(tables: &'a [Table], id: &str) -> &'a Table {
    tables.iter().find(|t| t.id == id).unwrap()
}

/// Every chart and table at both sizes, in both map colourings, none showing NaN or inf.
fn every_view(app: &mut App) -> Vec<String> {
    let mut frames = Vec::new();
    for _ in 0..2 {
        for _ in 0..2 {
            for _ in 0..LapScreen::TABLES.len() {
                for (w, h) in [(80, 24), (120, 40)] {
                    let text = screen(app, w, h);
                    assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
                    frames.push(text);
                }
                key(app, KeyCode::Char('d'));
            }
            key(app, KeyCode::Char('c'));
        }
        key(app, KeyCode::Char('m'));
    }
    frames
}

#[test]
fn start() {
    snapshot("start", &lap_app());
}

#[test]
fn charts_and_tables() {
    let mut app = lap_app();
    key(&mut app, KeyCode::Char('c'));
    snapshot("speed", &app);
    for name in ["sensitivity_time", "sensitivity_points", "sectors_corners"] {
        key(&mut app, KeyCode::Char('d'));
        snapshot(name, &app);
    }
    key(&mut app, KeyCode::Char('c'));
    key(&mut app, KeyCode::Char('d'));
    let v = view::<LapScreen>(&app);
    assert_eq!((v.chart, v.table), (0, 0));
}

/// `m` colours the map by speed: in glyphs, the digits of five speed bands; back again.
#[test]
fn the_map_by_speed() {
    let mut app = lap_app();
    key(&mut app, KeyCode::Char('m'));
    assert_eq!(view::<LapScreen>(&app).colouring, MapColouring::Speed);
    snapshot("map_speed", &app);
    let text = screen(&app, 120, 40);
    let lap = app.results.as_ref().unwrap().laps.selected.clone().unwrap();
    let (_, fastest) = lap.speed_range();
    assert!(
        text.contains(&format!("{fastest:.1} m/s")),
        "the legend ends at the top speed {fastest}: {text}"
    );
    key(&mut app, KeyCode::Char('m'));
    assert_eq!(view::<LapScreen>(&app).colouring, MapColouring::Limit);
}

/// The header's lap time and points total, the events table's times and points and the
/// sensitivity table's figures are the analyses' own, at the screen's precision.
#[test]
fn numbers_are_the_analyses_own() {
    let mut app = lap_app();
    let results = app.results.as_ref().unwrap();
    let lap = results.laps.selected.as_ref().unwrap();
    let header = format!(
        " {} lap {} s · centre line, no racing line · {} points",
        lap.track,
        Cell::Number(lap.time_s).display(4),
        Cell::Number(results.events.scores.points_total()).display(4),
    );
    let events = table(&results.events.tables, "events").clone();
    let sensitivity = table(
        &results.events_sensitivity.as_ref().unwrap().tables,
        "events_sensitivity",
    )
    .clone();
    for (w, h) in [(80, 24), (120, 40)] {
        let text = screen(&app, w, h);
        let line = text.lines().nth(1).unwrap();
        assert!(line.starts_with(&header), "{line}\n{header}");
        for event in ["acceleration", "skidpad", "autocross", "endurance"] {
            let row = text
                .lines()
                .find(|l| l.contains(&format!("│{event} ")))
                .unwrap();
            for key in ["time_s", "t_min_s", "points", "points_lost"] {
                let shown = cell(&events, &[("event", event)], key).display(4);
                assert!(
                    row.contains(&format!(" {shown}")),
                    "{event} {key} {shown}: {row}"
                );
            }
        }
    }
    key(&mut app, KeyCode::Char('d'));
    let text = screen(&app, 80, 24);
    let mass = text.lines().find(|l| l.contains("│mass ")).unwrap();
    let dt = |event: &str| match cell(
        &sensitivity,
        &[("parameter", "vehicle.mass_kg"), ("event", event)],
        "dt_s_per_step",
    ) {
        Cell::Number(dt) => dt * 1000.0,
        other => panic!("{other:?}"),
    };
    for (event, shown) in [
        ("acceleration", format!("{:+.1}", dt("acceleration"))),
        ("skidpad", format!("{:+.1}", dt("skidpad"))),
        ("autocross", format!("{:+.1}", dt("autocross"))),
        ("endurance", format!("{:+.0}", dt("endurance"))),
    ] {
        assert!(
            mass.contains(&format!(" {shown}")),
            "{event} {shown}: {mass}"
        );
    }
    assert!(mass.contains(" 1 kg "), "the step: {mass}");
    key(&mut app, KeyCode::Char('d'));
    let text = screen(&app, 80, 24);
    let mass = text.lines().find(|l| l.contains("│mass ")).unwrap();
    let total = match cell(
        &sensitivity,
        &[("parameter", "vehicle.mass_kg"), ("event", "total")],
        "dpoints_per_step",
    ) {
        Cell::Number(dp) => dp,
        other => panic!("{other:?}"),
    };
    assert!(total < 0.0, "10 kg more costs points: {total}");
    assert!(mass.ends_with(&format!("{total:+.2}│")), "{total}: {mass}");
}

/// More mass, nudged in the screen's editor, is a slower lap: the header shows the new lap's
/// time, slower than before.
#[test]
fn mass_nudged_in_the_editor_slows_the_lap() {
    let mut app = lap_app();
    let time = |app: &App| {
        app.results
            .as_ref()
            .unwrap()
            .laps
            .selected
            .as_ref()
            .unwrap()
            .time_s
    };
    let before = time(&app);
    go_to(&mut app, "vehicle.mass_kg");
    for _ in 0..3 {
        press(&mut app, KeyCode::Right, KeyModifiers::SHIFT);
    }
    assert_eq!(app.setup.vehicle.mass_kg, 315.0);
    let after = time(&app);
    assert!(after > before, "{after} not above {before}");
    let text = screen(&app, 80, 24);
    let shown = format!("lap {} s", Cell::Number(after).display(4));
    assert!(text.lines().nth(1).unwrap().contains(&shown), "{text}");
    snapshot("mass_315", &app);
}

/// The combustion car (no power cap: its sensitivity row says so) in every view.
#[test]
fn the_combustion_car_in_every_view() {
    let mut app = App::new(setup::load(&setup_path("fs-combustion.toml"), &[]).unwrap());
    show::<LapScreen>(&mut app);
    let frames = every_view(&mut app);
    assert!(frames[0].contains("l of fuel"), "{}", frames[0]);
    let sensitivity = frames.iter().find(|f| f.contains("Δt, ms")).unwrap();
    assert!(
        sensitivity.contains("n/a: not set in this setup"),
        "{sensitivity}"
    );
}

/// An autocross track that cannot be read: the header and the charts say why, the events
/// table says why the autocross has no time, and every view still draws.
#[test]
fn a_track_that_cannot_be_read_says_why() {
    let mut app = lap_app();
    go_to(&mut app, "events.autocross_track");
    key(&mut app, KeyCode::Enter);
    press(&mut app, KeyCode::Char('u'), KeyModifiers::CONTROL);
    typed(&mut app, "no-such-track.csv");
    key(&mut app, KeyCode::Enter);
    let why = match &app.results.as_ref().unwrap().laps.selected {
        Err(why) => why.clone(),
        Ok(_) => panic!("a lap on a missing track"),
    };
    let frames = every_view(&mut app);
    let text = screen(&app, 120, 40);
    assert!(
        text.contains(&format!("no lap: {}", &why[..20])),
        "{why}: {text}"
    );
    assert!(text.contains("No lap: "), "{text}");
    assert!(
        frames[0].contains("autocross") && frames[0].contains("n/a"),
        "{}",
        frames[0]
    );

    let mut none = lap_app();
    none.results = None;
    assert!(screen(&none, 80, 24).contains("No lap"));
}

/// Help lists the screen's own keys.
#[test]
fn help_lists_the_lap_keys() {
    let mut app = lap_app();
    key(&mut app, KeyCode::Char('?'));
    let text = screen(&app, 120, 40);
    for line in [
        "track map by what limits or by speed",
        "next table: events",
        "next chart: track map",
    ] {
        assert!(text.contains(line), "{line}: {text}");
    }
}
