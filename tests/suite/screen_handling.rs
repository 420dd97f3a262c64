//! The Handling screen driven by real key events: snapshots at 80x24 and 120x40 of each table
//! (`d`), each chart (`c`) and the next speed (`v`), an edit through the screen's editor, and
//! the header against the results' own values.

use crate::common;

use common::tui::{builtin_app, go_to, key, screen, show, snapshot, view};
use crossterm::event::KeyCode;
use std::sync::Arc;

use trackside::handling::Handling;
use trackside::table::format_significant;
use trackside::tui::app::App;
use trackside::tui::screens::handling::HandlingScreen;

fn handling(app: &App) -> &Handling {
    &app.results.as_ref().expect("results").handling
}

fn handling_app() -> App {
    let mut app = builtin_app();
    show::<HandlingScreen>(&mut app);
    app
}

#[test]
fn start() {
    snapshot("start", &handling_app());
}

#[test]
fn tables() {
    let mut app = handling_app();
    for name in ["stability", "tangent_speed", "roll_stiffness"] {
        key(&mut app, KeyCode::Char('d'));
        snapshot(&format!("table_{name}"), &app);
    }
    key(&mut app, KeyCode::Char('d'));
    assert_eq!(view::<HandlingScreen>(&app).table, 0);
}

#[test]
fn charts() {
    let mut app = handling_app();
    for name in ["responses", "trim"] {
        key(&mut app, KeyCode::Char('c'));
        snapshot(&format!("chart_{name}"), &app);
    }
}

#[test]
fn next_speed() {
    let mut app = handling_app();
    key(&mut app, KeyCode::Char('v'));
    snapshot("next_speed", &app);
    key(&mut app, KeyCode::Char('c'));
    key(&mut app, KeyCode::Char('c'));
    key(&mut app, KeyCode::Char('d'));
    snapshot("next_speed_trim_stability", &app);
}

/// The header's K as the screen formats it.
fn shown_k(app: &App) -> String {
    let k = handling(app).setup_case().unwrap().stability.k_s2_per_m2;
    format!("K {} s²/m²", format_significant(k, 3))
}

#[test]
fn moving_weight_forward_with_the_editor_changes_k_and_balance() {
    let mut app = handling_app();
    go_to(&mut app, "vehicle.front_weight_fraction");
    let before = screen(&app, 120, 40);
    assert!(before.contains(" oversteer · "), "{before}");
    assert!(before.contains(&shown_k(&app)));
    for _ in 0..10 {
        key(&mut app, KeyCode::Right);
    }
    let after = screen(&app, 120, 40);
    let k = handling(&app).setup_case().unwrap().stability.k_s2_per_m2;
    assert!(k > 0.0, "more weight on the front axle understeers: K {k}");
    assert!(after.contains(" understeer · "), "{after}");
    assert!(after.contains(&shown_k(&app)), "{after}");
    assert!(after.contains("V_char "), "{after}");
}

#[test]
fn header_shows_the_results_own_values() {
    let file = trackside::setup::load(&common::setup_path("fs-combustion.toml"), &[]).unwrap();
    let mut app = App::new(file);
    show::<HandlingScreen>(&mut app);
    let h = handling(&app);
    let s = h.setup_case().unwrap().stability;
    let f = |v: f64| format_significant(v, 3);
    let [cf, cr] = h.cornering_stiffness_n_per_rad.unwrap();
    let speed = match (s.v_char_mps, s.v_crit_mps) {
        (Some(v), _) => format!("V_char {} m/s", f(v)),
        (_, Some(v)) => format!("V_crit {} m/s", f(v)),
        _ => panic!("fs-combustion is not neutral"),
    };
    let wide = format!(
        " {} · K {} s²/m² · {} deg/g · {speed} · C_f/C_r {}/{} N/rad (tyres) · {} m/s (v: next)",
        s.balance.name(),
        f(s.k_s2_per_m2),
        f(s.understeer_gradient_deg_per_g),
        f(cf),
        f(cr),
        f(h.speeds_mps[0]),
    );
    let text = screen(&app, 120, 40);
    assert_eq!(text.lines().nth(1), Some(wide.as_str()), "{text}");
    let narrow = screen(&app, 80, 24);
    let header = narrow.lines().nth(1).unwrap();
    assert!(
        header.starts_with(&format!(
            " {} · K {} s²/m² · {speed}",
            s.balance.name(),
            f(s.k_s2_per_m2)
        )),
        "{header}"
    );
    assert!(!text.contains("NaN") && !narrow.contains("NaN"));
}

/// Every chart and table of the screen at both sizes, none showing NaN.
fn every_view(app: &mut App) -> Vec<String> {
    let mut frames = Vec::new();
    for _ in 0..3 {
        for _ in 0..3 {
            for (w, h) in [(80, 24), (120, 40)] {
                let text = screen(app, w, h);
                assert!(!text.contains("NaN"), "{text}");
                frames.push(text);
            }
            key(app, KeyCode::Char('d'));
        }
        key(app, KeyCode::Char('c'));
    }
    frames
}

/// The builtin app with its handling results changed by `change`.
fn with_handling(change: impl FnOnce(&mut Handling)) -> App {
    let mut app = handling_app();
    let results = app.results.as_mut().expect("results");
    let mut h = (*results.handling).clone();
    change(&mut h);
    results.handling = Arc::new(h);
    app
}

#[test]
fn odd_results_say_why_and_never_panic() {
    let mut none = handling_app();
    none.results = None;
    assert!(every_view(&mut none)[0].contains("No handling analysis"));

    let reason = "no bicycle model: test";
    let mut empty = with_handling(|h| {
        h.trio.clear();
        h.tables.clear();
        h.cornering_stiffness_n_per_rad = None;
        h.unavailable = Some(reason.into());
    });
    let frames = every_view(&mut empty);
    assert!(
        frames[1].contains(&format!("balance n/a ({reason})")),
        "{}",
        frames[1]
    );
    assert!(
        frames[1].contains("C_f/C_r n/a (not finite)"),
        "{}",
        frames[1]
    );

    let mut bare = with_handling(|h| {
        h.speeds_mps.clear();
        h.simulated = false;
        for case in &mut h.trio {
            case.nonlinear = None;
            case.step_steer.clear();
            case.stability.k_s2_per_m2 = f64::NAN;
        }
        h.tables = trackside::handling::tables::all(h);
    });
    let frames = every_view(&mut bare);
    assert!(frames[1].contains("K n/a (not finite) · "), "{}", frames[1]);
    assert!(frames[1].contains("no analysis speed"), "{}", frames[1]);
    // The trim chart without tyre curves.
    assert!(frames[12].contains("n/a (not simulated)"), "{}", frames[12]);

    let mut far = handling_app();
    far.view_mut::<HandlingScreen>().unwrap().speed = 99;
    every_view(&mut far);
}
