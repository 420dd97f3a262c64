//! The Sweep screen driven by real key events: each point's figures against a whole solve of
//! the setup at that point, the map's best cell against the lowest of those solves, the next
//! edit cancelling a sweep on the worker, and snapshots at 80x24 and 120x40 of the curves and
//! the map. The range is narrowed before the screen is shown (each point is a whole solve, and
//! the tests' build is unoptimised).

use crate::common;

use common::tui::{builtin_app, go_to, key, screen, show, snapshot};
use crossterm::event::KeyCode;

use trackside::headline::{HEADLINES, number_at};
use trackside::report;
use trackside::setup::Setup;
use trackside::solve::solve;
use trackside::tui::app::App;
use trackside::tui::screens::sweep::SweepScreen;

/// The built-in setup with `key` selected and the Sweep screen set up by `view` (before it
/// is shown, so only that sweep is solved), then shown.
fn sweeping(key_name: &str, view: impl FnOnce(&mut SweepScreen)) -> App {
    let mut app = builtin_app();
    go_to(&mut app, key_name);
    view(app.view_mut::<SweepScreen>().unwrap());
    show::<SweepScreen>(&mut app);
    app
}

/// Every headline figure of a whole solve of `setup`, as `report --json` has it.
fn figures(setup: &Setup) -> Vec<Option<f64>> {
    let file = trackside::setup::builtin(&[]).unwrap();
    let json = report::json(&file, &solve(setup));
    HEADLINES.iter().map(|h| number_at(&json, h.path)).collect()
}

fn close(a: Option<f64>, b: Option<f64>) -> bool {
    match (a, b) {
        (Some(a), Some(b)) => (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0),
        (a, b) => a == b,
    }
}

#[test]
fn each_point_has_the_figures_of_a_whole_solve_of_the_setup_there() {
    let app = sweeping("vehicle.mass_kg", |s| s.span = 1);
    let request = app.sweep().request().expect("a sweep of the mass");
    assert_eq!(request.keys, ["vehicle.mass_kg"]);
    let values: Vec<f64> = request.points.iter().map(|p| p[0]).collect();
    // The value and one coarse step (10 kg) either side.
    assert_eq!(values, [275.0, 285.0, 295.0]);
    for (at, point) in request.points.iter().zip(app.sweep().points()) {
        let mut setup = app.setup.clone();
        setup.vehicle.mass_kg = at[0];
        let shown = point.clone().expect("solved").expect("no rule broken");
        for ((h, shown), whole) in HEADLINES.iter().zip(shown).zip(figures(&setup)) {
            assert!(
                close(shown, whole),
                "{} at {at:?}: {shown:?} against {whole:?}",
                h.path
            );
        }
    }
    // The curve of the event time falls with the mass, as the whole solves say.
    let text = screen(&app, 120, 40);
    assert!(text.contains("Sweep · vehicle.mass_kg 275.0-295.0 kg (now 285.0), 3 points"));
    assert!(text.contains("acceleration event, 75 m (s)"), "{text}");
}

#[test]
fn the_map_marks_the_lowest_event_time_of_the_whole_solves() {
    let app = sweeping("vehicle.cg_height_m", |s| {
        s.span = 1;
        s.map = true;
        s.pinned = Some("vehicle.mass_kg");
    });
    let request = app.sweep().request().expect("a map");
    assert_eq!(request.keys, ["vehicle.mass_kg", "vehicle.cg_height_m"]);
    assert_eq!(request.outputs, ["accel.t_75m_event_s"]);
    assert_eq!(request.points.len(), 9);
    let times: Vec<(f64, &Vec<f64>)> = request
        .points
        .iter()
        .map(|at| {
            let mut setup = app.setup.clone();
            setup.vehicle.mass_kg = at[0];
            setup.vehicle.cg_height_m = at[1];
            (figures(&setup)[0].unwrap(), at)
        })
        .collect();
    let (best, at) = times
        .iter()
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .expect("nine points");
    let text = screen(&app, 120, 40);
    let expected = format!(
        "best {} s at vehicle.mass_kg {}, vehicle.cg_height_m {}",
        trackside::table::format_significant(*best, 4),
        trackside::table::format_significant(at[0], 4),
        trackside::table::format_significant(at[1], 4),
    );
    assert!(text.contains(&expected), "{expected}\n{text}");
    // The lightest car with the lowest CG: the AWD car's quickest launch.
    assert_eq!(**at, [275.0, 0.25]);
    snapshot("map", &app);
}

#[test]
fn the_curves_at_80x24_and_120x40() {
    let app = sweeping("vehicle.mass_kg", |s| s.span = 1);
    snapshot("curves", &app);
}

#[test]
fn a_field_that_is_not_a_number_or_a_map_without_a_pin_says_what_to_do() {
    let mut app = builtin_app();
    show::<SweepScreen>(&mut app);
    assert!(app.sweep().request().is_none());
    assert!(screen(&app, 80, 24).contains("meta.name is not a number that is set"));
    key(&mut app, KeyCode::Char('c'));
    key(&mut app, KeyCode::Down);
    key(&mut app, KeyCode::Down);
    assert_eq!(app.field().key, "vehicle.mass_kg");
    assert!(app.sweep().request().is_none());
    assert!(screen(&app, 120, 40).contains("The map needs two fields: press p"));
}

#[test]
fn on_the_worker_the_next_edit_cancels_the_sweep_and_its_points_are_the_new_setups() {
    let mut app = sweeping("vehicle.mass_kg", |s| s.span = 1).with_worker();
    // An edit of another key: the sweep of the mass is asked again, for the new setup.
    key(&mut app, KeyCode::Down);
    key(&mut app, KeyCode::Right);
    key(&mut app, KeyCode::Up);
    assert_eq!(app.field().key, "vehicle.mass_kg");
    let asked = app.sweep().request().expect("a sweep").clone();
    assert_eq!(asked.setup, app.setup);
    // Until its points come (they are taken in by `receive`), each chart says so.
    let waiting = screen(&app, 120, 40);
    assert!(waiting.contains("Sweep · solving 0/3…"), "{waiting}");
    assert_eq!(waiting.matches("│solving…").count(), 12, "{waiting}");
    let start = std::time::Instant::now();
    while app.sweep().is_solving() {
        app.receive();
        assert!(start.elapsed().as_secs() < 300, "no points from the worker");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    let first = app.sweep().points()[0].clone().unwrap().unwrap();
    let mut setup = app.setup.clone();
    setup.vehicle.mass_kg = asked.points[0][0];
    let whole = figures(&setup);
    assert!(close(first[0], whole[0]), "{first:?} against {whole:?}");
    // Leaving the screen cancels the sweep.
    key(&mut app, KeyCode::Char('2'));
    assert!(app.sweep().request().is_none());
}

#[test]
fn points_that_break_a_rule_are_gaps_the_header_counts() {
    // The ride cost weights must sum to one: every point but the setup's own breaks it.
    let app = sweeping("ride.weight_heave", |s| s.span = 1);
    let request = app.sweep().request().expect("a sweep");
    let broken: Vec<bool> = app
        .sweep()
        .points()
        .iter()
        .map(|p| matches!(p, Some(None)))
        .collect();
    let by_the_rules: Vec<bool> = request
        .points
        .iter()
        .map(|at| {
            let mut setup = app.setup.clone();
            setup.ride.weight_heave = at[0];
            !trackside::setup::rules::broken_rules(&setup).is_empty()
        })
        .collect();
    assert_eq!(broken, by_the_rules);
    assert_eq!(broken, [true, false, true]);
    let text = screen(&app, 120, 40);
    assert!(text.contains("2 point(s) break a rule (gaps)"), "{text}");
}
