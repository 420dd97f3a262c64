//! The Ride screen driven by key events: snapshots of every panel (`d`) and chart (`c`) at
//! 80x24 and 120x40, an edit in its editor re-solving, and the travel check failing for the
//! portfolio's Audi R8.

use crate::common;

use common::tui::{builtin_app, key, screen, show, snapshot, view};
use std::sync::Arc;

use common::tui::go_to;
use crossterm::event::KeyCode;
use trackside::ride::Ride;
use trackside::tui::app::App;
use trackside::tui::screens::ride::RideScreen;

fn ride_app() -> App {
    let mut app = builtin_app();
    show::<RideScreen>(&mut app);
    app
}

/// Presses `d` until the panel `name` shows.
fn panel(app: &mut App, name: &str) {
    while RideScreen::TABLES[view::<RideScreen>(app).table] != name {
        key(app, KeyCode::Char('d'));
    }
}

/// Presses `c` until the chart `name` shows.
fn chart(app: &mut App, name: &str) {
    while RideScreen::CHARTS[view::<RideScreen>(app).chart] != name {
        key(app, KeyCode::Char('c'));
    }
}

#[test]
fn snapshot_start() {
    snapshot("ride_start", &ride_app());
}

#[test]
fn snapshot_every_panel() {
    let mut app = ride_app();
    for (name, file) in [
        ("ranking list", "ride_list"),
        ("winner", "ride_winner"),
        ("modes", "ride_modes"),
    ] {
        panel(&mut app, name);
        snapshot(file, &app);
    }
}

#[test]
fn snapshot_every_chart() {
    let mut app = ride_app();
    for (name, file) in [
        ("RMS against Cr", "ride_chart_cr"),
        ("|H(f)|", "ride_chart_h"),
    ] {
        chart(&mut app, name);
        snapshot(file, &app);
    }
}

#[test]
fn the_audi_r8_fails_the_travel_check() {
    let file = trackside::setup::load(&common::setup_path("audi-r8-ride.toml"), &[]).unwrap();
    let mut app = App::new(file);
    show::<RideScreen>(&mut app);
    panel(&mut app, "winner");
    snapshot("ride_audi_winner", &app);
    for (w, h) in [(80, 24), (120, 40)] {
        let text = screen(&app, w, h);
        assert!(text.contains("travel FAIL"), "{text}");
        // Largest travel 28.6 mm front, 30.3 mm rear against 20 mm.
        let travel = |axle: &str| {
            let row = format!("│{axle} ");
            text.lines()
                .find(|l| l.contains(&row) && !l.contains("patch"))
                .unwrap()
        };
        let front = travel("front");
        assert!(
            front.contains("28.6") && front.contains("20.0") && front.contains("FAIL"),
            "{front}"
        );
        let rear = travel("rear");
        assert!(rear.contains("30.3") && rear.contains("FAIL"), "{rear}");
    }
}

#[test]
fn an_edit_in_the_editor_resolves_and_changes_the_numbers() {
    let mut app = ride_app();
    panel(&mut app, "winner");
    // The editor starts on the front damper; the fifth field is the ride speed.
    assert_eq!(app.field().key, "suspension.front.damper_ns_per_m");
    for _ in 0..4 {
        key(&mut app, KeyCode::Down);
    }
    assert_eq!(app.field().key, "ride.speed_kmh");
    let before = screen(&app, 120, 40);
    let speed = app.setup.ride.speed_kmh;
    key(&mut app, KeyCode::Right);
    assert_eq!(app.setup.ride.speed_kmh, speed + 1.0);
    let after = screen(&app, 120, 40);
    assert!(after.contains(&format!("{} km/h", speed + 1.0)), "{after}");
    let rms = |text: &str| {
        text.lines()
            .find(|l| l.contains("heave m/s²"))
            .map(str::to_string)
            .unwrap()
    };
    assert_ne!(rms(&before), rms(&after), "the heave RMS did not change");
}

/// Every panel and chart at both sizes: no NaN or infinity shown, and `more` found somewhere.
fn every_view_is_clean(app: &mut App, more: &str) {
    let mut found = false;
    for _ in 0..RideScreen::TABLES.len() {
        for _ in 0..RideScreen::CHARTS.len() {
            for (w, h) in [(80, 24), (120, 40)] {
                let text = screen(app, w, h);
                assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
                found |= text.contains(more);
            }
            key(app, KeyCode::Char('c'));
        }
        key(app, KeyCode::Char('d'));
    }
    assert!(found, "{more:?} never shown");
}

/// Replaces the ride analysis of the app's results.
fn with_ride(app: &mut App, change: impl FnOnce(&mut Ride)) {
    let results = app.results.as_mut().expect("results");
    let mut ride = (*results.ride).clone();
    change(&mut ride);
    results.ride = Arc::new(ride);
}

#[test]
fn nothing_shown_is_nan() {
    every_view_is_clean(&mut ride_app(), "travel PASS");
}

#[test]
fn a_failed_analysis_or_a_broken_rule_is_said_in_words() {
    let mut app = ride_app();
    with_ride(&mut app, |ride| {
        ride.solution = Err("the profile is empty".into())
    });
    every_view_is_clean(&mut app, "No ride analysis: the profile is empty");
    snapshot("ride_no_solution", &app);

    let mut app = ride_app();
    go_to(&mut app, "ride.weight_heave");
    key(&mut app, KeyCode::Right);
    // A ride-only rule: the Ride screen names it, the other screens stay solved.
    assert!(app.problems_stop_ride_only && app.results.is_some());
    let text = screen(&app, 80, 24);
    assert!(
        text.contains("No ride analysis: ride.weight_rear_patch: the four"),
        "{text}"
    );
}

#[test]
fn degenerate_numbers_show_as_missing_and_never_panic() {
    let mut app = ride_app();
    with_ride(&mut app, |ride| {
        let s = ride.solution.as_mut().unwrap();
        s.modes[0].zeta = f64::INFINITY;
        let s = &mut s.search;
        s.ranking.minima = [0.0; 4];
        s.ranking.cases.truncate(2);
        s.ranking.cases.iter_mut().for_each(|c| c.cost = f64::NAN);
        s.best.cost = f64::NAN;
        s.best.rms = [f64::NAN; 6];
        s.best_modes.clear();
        s.travel.front.largest_m = f64::NAN;
        s.sweeps[0].rms.iter_mut().for_each(|r| *r = [f64::NAN; 6]);
        s.transfer.magnitude.iter_mut().for_each(|h| *h = [0.0; 6]);
    });
    every_view_is_clean(&mut app, "n/a");
}
