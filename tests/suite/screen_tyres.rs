//! The Tyres screen's transient views driven by key events: `t` through the step responses,
//! the cleat run and back, `c` through the cleat charts of a small terminal, `d` to the rigid
//! ring's panel; snapshots at 80x24 and 120x40, the reasons shown when a view has nothing to
//! draw, and no NaN or inf anywhere.

use crate::common;

use common::tui::{builtin_app, screen, show, snapshot, typed, view};
use trackside::setup::{self, Override};
use trackside::tui::app::App;
use trackside::tui::screens::tyres::{TyreTransient, TyresScreen};

fn tyres_app() -> App {
    let mut app = builtin_app();
    show::<TyresScreen>(&mut app);
    app
}

/// The built-in setup with its front tyre's property file given `extra` structural keys.
fn app_with_front_keys(extra: &str) -> (tempfile::TempDir, App) {
    let source = common::root().join("assets/tyres/fs-slick-16x7.5-10.tir");
    let (dir, path) = common::copy_to_temp(&source);
    let text = std::fs::read_to_string(&path).unwrap();
    let text = text.replace("[STRUCTURAL]\n", &format!("[STRUCTURAL]\n{extra}\n"));
    std::fs::write(&path, text).unwrap();
    let file = setup::builtin(&[Override {
        key: "tyres.front.tir".into(),
        value: path.display().to_string(),
    }])
    .unwrap();
    let mut app = App::new(file);
    show::<TyresScreen>(&mut app);
    (dir, app)
}

#[test]
fn t_cycles_the_step_responses_the_cleat_run_and_back_to_the_curves() {
    let mut app = tyres_app();
    for expected in [
        TyreTransient::StepResponses,
        TyreTransient::CleatRun,
        TyreTransient::Off,
    ] {
        typed(&mut app, "t");
        assert_eq!(view::<TyresScreen>(&app).transient, expected);
    }
}

#[test]
fn snapshot_step_responses() {
    let mut app = tyres_app();
    typed(&mut app, "t");
    snapshot("tyres_steps", &app);
}

#[test]
fn snapshot_cleat_run() {
    let mut app = tyres_app();
    typed(&mut app, "tt");
    snapshot("tyres_cleat", &app);
}

#[test]
fn snapshot_ring_panel_under_the_step_responses_and_the_cleat_run() {
    let mut app = tyres_app();
    typed(&mut app, "td");
    snapshot("tyres_steps_ring", &app);
    typed(&mut app, "t");
    snapshot("tyres_cleat_ring", &app);
}

#[test]
fn the_step_responses_show_the_rigid_ring_and_say_the_ring_is_in_plane() {
    let mut app = tyres_app();
    typed(&mut app, "t");
    let text = screen(&app, 120, 40);
    assert!(text.contains("rigid ring"), "{text}");
    assert!(text.contains("the ring is in-plane"), "{text}");
    // The transient views roll at the ride speed (60 km/h), not the curves' 15 m/s.
    assert!(text.contains("· 16.7 m/s ·"), "{text}");
}

#[test]
fn a_small_terminal_shows_one_cleat_chart_and_c_steps_through_them() {
    let mut app = tyres_app();
    typed(&mut app, "tt");
    for (i, title) in ["Road height, mm", "Fz on the axle, N", "Fx on the axle, N"]
        .into_iter()
        .enumerate()
    {
        assert_eq!(view::<TyresScreen>(&app).cleat_chart, i);
        let text = screen(&app, 80, 24);
        assert!(text.contains(title), "{text}");
        let next = TyresScreen::CLEAT_CHARTS[(i + 1) % 3];
        assert!(text.contains(&format!("(c: {next})")), "{text}");
        typed(&mut app, "c");
    }
    assert_eq!(view::<TyresScreen>(&app).cleat_chart, 0);
    // The steady view keeps its own chart.
    assert_eq!(view::<TyresScreen>(&app).chart, 0);
}

#[test]
fn the_cleat_run_reports_the_edges_over_the_enveloping_limit() {
    let mut app = tyres_app();
    typed(&mut app, "tt");
    let text = screen(&app, 120, 40);
    // The team's slick has no ELLIPS_MAX_STEP: the sample's 25 mm scaled with R0 is 12.9 mm,
    // under the 15 mm cleat and over the 10 mm step.
    assert!(
        text.contains("Road edges at 5.00 m (+15.0 mm), 5.10 m (-15.0 mm) are over"),
        "{text}"
    );
    assert!(
        text.contains("ELLIPS_MAX_STEP ~12.9 mm (estimated)"),
        "{text}"
    );
    assert!(
        text.contains("15 mm cleat") && text.contains("10 mm step"),
        "{text}"
    );
}

#[test]
fn the_cleat_run_away_from_the_static_load_says_why_it_is_missing() {
    let mut app = tyres_app();
    typed(&mut app, "ttf");
    let text = screen(&app, 80, 24);
    assert!(
        text.contains("No cleat run: the cleat run is at the static load (f)."),
        "{text}"
    );
}

#[test]
fn a_file_that_makes_no_ring_says_why_in_every_transient_view() {
    // A 10 Hz sidewall on a 2.4 kg belt is far softer than the whole tyre.
    let (_dir, mut app) = app_with_front_keys("FREQ_LONG = 10");
    typed(&mut app, "t");
    let steps = screen(&app, 80, 24);
    assert!(
        steps.contains("No rigid ring on the Fx chart: the sidewall"),
        "{steps}"
    );
    typed(&mut app, "t");
    let cleat = screen(&app, 80, 24);
    assert!(
        cleat.contains("No cleat run: the file makes no rigid ring"),
        "{cleat}"
    );
    typed(&mut app, "d");
    let panel = screen(&app, 120, 40);
    assert!(panel.contains("No rigid ring: the sidewall"), "{panel}");
}

#[test]
fn the_ring_panel_marks_the_estimates_and_shows_the_file_values() {
    let (_dir, mut app) = app_with_front_keys("BELT_MASS = 2.5");
    typed(&mut app, "td");
    let text = screen(&app, 120, 40);
    let row = |key: &str| {
        text.lines()
            .find(|l| l.contains(&format!("{key} ")))
            .unwrap_or_else(|| panic!("no {key} row in\n{text}"))
            .to_string()
    };
    assert!(row("BELT_MASS").contains(" BELT_MASS") && row("BELT_MASS").contains("file"));
    assert!(row("BELT_IYY").contains("~BELT_IYY"), "{text}");
    assert!(row("LONGITUDINAL_STIFFNESS").contains("file"), "{text}");
    assert!(text.contains("c_x ring series"), "{text}");
    assert!(!text.contains("Comparison at this load"), "{text}");
    // `d` again brings the comparison back.
    typed(&mut app, "d");
    assert!(screen(&app, 120, 40).contains("Comparison at this load"));
}

#[test]
fn no_view_shows_nan_or_inf_at_any_axle_load_or_size() {
    let no_file = {
        let set = |key: &str, value: &str| Override {
            key: key.into(),
            value: value.into(),
        };
        let file = setup::builtin(&[set("tyres.model", "simple"), set("tyres.front.tir", "none")])
            .unwrap();
        let mut app = App::new(file);
        show::<TyresScreen>(&mut app);
        app
    };
    for mut app in [no_file, tyres_app()] {
        for _view in 0..3 {
            for _details in 0..2 {
                for _axle in 0..2 {
                    for _load in 0..3 {
                        for (w, h) in [(80, 24), (100, 30), (120, 40), (160, 50)] {
                            let text = screen(&app, w, h);
                            for bad in ["NaN", "inf"] {
                                assert!(!text.contains(bad), "{bad} at {w}x{h}:\n{text}");
                            }
                        }
                        typed(&mut app, "f");
                    }
                    typed(&mut app, "a");
                }
                typed(&mut app, "d");
            }
            typed(&mut app, "t");
        }
    }
}

#[test]
fn z_zooms_the_cleat_run_onto_each_obstacle_and_back_to_the_whole_run() {
    let mut app = tyres_app();
    typed(&mut app, "tt");
    assert!(screen(&app, 120, 40).contains("4.00") && screen(&app, 120, 40).contains("14.0"));
    typed(&mut app, "z");
    let cleat = screen(&app, 120, 40);
    // The test road's cleat is at 5 m: the view spans 0.5 m before it to 1.5 m after.
    assert!(cleat.contains("around the 15 mm cleat (z)"), "{cleat}");
    assert!(cleat.contains("4.50") && cleat.contains("6.50"), "{cleat}");
    snapshot("tyres_cleat_zoomed", &app);
    typed(&mut app, "z");
    let step = screen(&app, 120, 40);
    assert!(step.contains("around the 10 mm step (z)"), "{step}");
    assert!(step.contains("11.5") && step.contains("13.5"), "{step}");
    typed(&mut app, "z");
    assert!(screen(&app, 120, 40).contains("the whole run (z)"));
}
