//! The workbench driven by real key events: `App::update` sequences without drawing, and
//! insta snapshots of the Setup screen at 80x24 and 120x40 (ratatui TestBackend).

use crate::common;

use common::tui::{builtin_app, go_to, key, press, screen, screen_with, show, snapshot, typed};
use crossterm::event::{KeyCode, KeyModifiers};
use trackside::setup;
use trackside::tui::app::{Action, App, Mode};
use trackside::tui::keys::{self, Context};
use trackside::tui::screens::accel::AccelScreen;
use trackside::tui::screens::handling::HandlingScreen;
use trackside::tui::screens::ride::RideScreen;
use trackside::tui::screens::tyres::TyresScreen;
use trackside::tui::theme::Theme;

#[test]
fn nudges_use_the_field_steps_and_undo_redo_walk_back_and_forth() {
    let mut app = builtin_app();
    go_to(&mut app, "vehicle.mass_kg");
    key(&mut app, KeyCode::Right);
    assert_eq!(app.setup.vehicle.mass_kg, 286.0);
    press(&mut app, KeyCode::Right, KeyModifiers::SHIFT);
    assert_eq!(app.setup.vehicle.mass_kg, 296.0);
    key(&mut app, KeyCode::Char('h'));
    assert_eq!(app.setup.vehicle.mass_kg, 295.0);
    assert!(app.is_dirty());
    key(&mut app, KeyCode::Char('u'));
    key(&mut app, KeyCode::Char('u'));
    assert_eq!(app.setup.vehicle.mass_kg, 286.0);
    press(&mut app, KeyCode::Char('r'), KeyModifiers::CONTROL);
    assert_eq!(app.setup.vehicle.mass_kg, 296.0);
    press(&mut app, KeyCode::Char('z'), KeyModifiers::CONTROL);
    key(&mut app, KeyCode::Char('u'));
    assert_eq!(app.setup.vehicle.mass_kg, 285.0);
    assert!(!app.is_dirty());
}

#[test]
fn nudging_stops_at_the_range_and_does_not_drift() {
    let mut app = builtin_app();
    go_to(&mut app, "vehicle.cg_height_m");
    for _ in 0..7 {
        key(&mut app, KeyCode::Right);
    }
    // 0.27 + 7 × 0.005, with no binary noise.
    assert_eq!(app.setup.vehicle.cg_height_m, 0.305);
    go_to(&mut app, "vehicle.front_weight_fraction");
    for _ in 0..100 {
        press(&mut app, KeyCode::Right, KeyModifiers::SHIFT);
    }
    assert_eq!(app.setup.vehicle.front_weight_fraction, 0.95);
}

#[test]
fn choices_cycle_with_the_arrows() {
    let mut app = builtin_app();
    go_to(&mut app, "powertrain.layout");
    key(&mut app, KeyCode::Right);
    assert_eq!(app.setup.powertrain.layout, setup::choice::Layout::Fwd);
    key(&mut app, KeyCode::Right);
    assert_eq!(app.setup.powertrain.layout, setup::choice::Layout::Rwd);
}

#[test]
fn a_typed_value_is_checked_and_a_bad_one_changes_nothing() {
    let mut app = builtin_app();
    go_to(&mut app, "vehicle.wheelbase_m");
    key(&mut app, KeyCode::Enter);
    press(&mut app, KeyCode::Char('u'), KeyModifiers::CONTROL);
    typed(&mut app, "9");
    key(&mut app, KeyCode::Enter);
    match &app.mode {
        Mode::Editing { error: Some(e), .. } => {
            assert!(e.contains("9 is out of range; allowed 0.5..=5 m"), "{e}")
        }
        other => panic!("expected an inline error, got {other:?}"),
    }
    assert_eq!(app.setup.vehicle.wheelbase_m, 1.53);
    key(&mut app, KeyCode::Backspace);
    typed(&mut app, "1.6");
    key(&mut app, KeyCode::Enter);
    assert_eq!(app.mode, Mode::Browse);
    assert_eq!(app.setup.vehicle.wheelbase_m, 1.6);
    // Esc leaves a value alone.
    key(&mut app, KeyCode::Enter);
    typed(&mut app, "77");
    key(&mut app, KeyCode::Esc);
    assert_eq!(app.setup.vehicle.wheelbase_m, 1.6);
}

#[test]
fn a_rule_broken_by_an_edit_is_shown_and_blocks_saving_not_editing() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let mut app = App::new(setup::load(&path, &[]).unwrap());
    go_to(&mut app, "ride.weight_heave");
    key(&mut app, KeyCode::Right);
    // The cost weights are the ride analysis's alone: the other analyses stay solved.
    assert!(app.problems_stop_ride_only);
    assert!(
        app.problem_for("ride.weight_rear_patch")
            .unwrap()
            .contains("sum to 101.0 %")
    );
    press(&mut app, KeyCode::Char('s'), KeyModifiers::CONTROL);
    assert!(app.status.as_ref().unwrap().text.starts_with("not saved"));
    key(&mut app, KeyCode::Left);
    assert!(app.problems.is_empty() && app.results.is_some());
}

#[test]
fn quit_asks_only_when_there_are_unsaved_changes() {
    let mut app = builtin_app();
    key(&mut app, KeyCode::Char('q'));
    assert!(app.quit);

    let mut app = builtin_app();
    go_to(&mut app, "vehicle.mass_kg");
    key(&mut app, KeyCode::Right);
    key(&mut app, KeyCode::Char('q'));
    assert_eq!(app.mode, Mode::ConfirmQuit);
    key(&mut app, KeyCode::Char('n'));
    assert!(!app.quit);
    key(&mut app, KeyCode::Char('q'));
    key(&mut app, KeyCode::Char('y'));
    assert!(app.quit);
}

#[test]
fn ctrl_s_saves_and_asks_before_overwriting_a_file_changed_on_disk() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let mut app = App::new(setup::load(&path, &[]).unwrap());
    go_to(&mut app, "vehicle.mass_kg");
    key(&mut app, KeyCode::Right);
    press(&mut app, KeyCode::Char('s'), KeyModifiers::CONTROL);
    assert!(!app.is_dirty());
    assert_eq!(
        setup::load(&path, &[]).unwrap().setup.vehicle.mass_kg,
        286.0
    );

    let theirs = std::fs::read_to_string(&path)
        .unwrap()
        .replace("notes =", "notes = \"theirs\" #");
    std::fs::write(&path, &theirs).unwrap();
    key(&mut app, KeyCode::Right);
    press(&mut app, KeyCode::Char('s'), KeyModifiers::CONTROL);
    assert!(matches!(app.mode, Mode::ConfirmOverwrite { .. }));
    key(&mut app, KeyCode::Char('n'));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), theirs);
    press(&mut app, KeyCode::Char('s'), KeyModifiers::CONTROL);
    key(&mut app, KeyCode::Char('y'));
    assert_eq!(
        setup::load(&path, &[]).unwrap().setup.vehicle.mass_kg,
        287.0
    );
}

#[test]
fn a_file_changed_on_disk_can_be_reloaded_and_the_edits_come_back_with_undo() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let mut app = App::new(setup::load(&path, &[]).unwrap());
    go_to(&mut app, "vehicle.mass_kg");
    key(&mut app, KeyCode::Right);
    let theirs = std::fs::read_to_string(&path)
        .unwrap()
        .replace("cg_height_m = 0.27", "cg_height_m = 0.26");
    std::fs::write(&path, &theirs).unwrap();
    press(&mut app, KeyCode::Char('s'), KeyModifiers::CONTROL);
    assert!(screen(&app, 120, 40).contains("r reload"));
    key(&mut app, KeyCode::Char('r'));
    assert_eq!(app.mode, Mode::Browse);
    assert_eq!(app.setup.vehicle.cg_height_m, 0.26);
    assert_eq!(app.setup.vehicle.mass_kg, 285.0);
    assert!(!app.is_dirty());
    assert_eq!(std::fs::read_to_string(&path).unwrap(), theirs);
    key(&mut app, KeyCode::Char('u'));
    assert_eq!(app.setup.vehicle.mass_kg, 286.0);
    assert_eq!(app.setup.vehicle.cg_height_m, 0.27);
}

#[test]
fn the_built_in_setup_saves_under_a_typed_name_and_exports_csv() {
    let dir = tempfile::tempdir().unwrap();
    let mut app = builtin_app();
    press(&mut app, KeyCode::Char('s'), KeyModifiers::CONTROL);
    assert!(matches!(app.mode, Mode::Prompt { .. }));
    press(&mut app, KeyCode::Char('u'), KeyModifiers::CONTROL);
    let target = dir.path().join("mine.toml");
    typed(&mut app, target.to_str().unwrap());
    key(&mut app, KeyCode::Enter);
    assert_eq!(app.file.path.as_deref(), Some(target.as_path()));
    assert!(
        std::fs::read_to_string(&target)
            .unwrap()
            .contains("# trackside setup")
    );

    key(&mut app, KeyCode::Char('e'));
    press(&mut app, KeyCode::Char('u'), KeyModifiers::CONTROL);
    let out = dir.path().join("csv");
    typed(&mut app, out.to_str().unwrap());
    key(&mut app, KeyCode::Enter);
    assert!(out.join("setup_derived.csv").is_file(), "{:?}", app.status);
}

/// Help's line for a binding, as the overlay prints it.
fn help_line(app: &App, b: &keys::Binding) -> String {
    format!("{:<11}{}", keys::label(b, app.screens().len()), b.help)
}

#[test]
fn help_on_every_screen_lists_what_works_there_and_is_whole_at_80x24() {
    let mut app = builtin_app();
    for index in 0..app.screens().len() {
        app.update(Action::GoToScreen(index));
        let mut expected: Vec<String> = keys::offered(&app)
            .into_iter()
            .chain(
                [Context::Typing, Context::Question, Context::Help]
                    .into_iter()
                    .flat_map(keys::table),
            )
            .map(|b| help_line(&app, b))
            .collect();
        expected.dedup();
        key(&mut app, KeyCode::Char('?'));
        let wide = screen(&app, 120, 40);
        // The smallest terminal shows it all, a page at a time.
        let mut small = String::new();
        for _ in 0..8 {
            small += &screen(&app, 80, 24);
            key(&mut app, KeyCode::PageDown);
        }
        let title = app.screen().title();
        for line in &expected {
            assert!(
                wide.contains(line),
                "{title} help at 120x40 misses {line:?}\n{wide}"
            );
            assert!(
                small.contains(line),
                "{title} help at 80x24 misses {line:?}"
            );
        }
        key(&mut app, KeyCode::Esc);
        assert_eq!(app.mode, Mode::Browse);
    }
}

#[test]
fn help_scrolls_and_stops_at_its_ends() {
    let mut app = builtin_app();
    key(&mut app, KeyCode::Char('?'));
    let top = screen(&app, 80, 24);
    assert!(top.contains("Keys: lines 1-18 of"), "{top}");
    key(&mut app, KeyCode::Up);
    assert_eq!(screen(&app, 80, 24), top, "nothing above the top");
    key(&mut app, KeyCode::Down);
    assert!(screen(&app, 80, 24).contains("Keys: lines 2-19 of"));
    key(&mut app, KeyCode::End);
    let end = screen(&app, 80, 24);
    assert!(end.contains("close help"), "{end}");
    key(&mut app, KeyCode::Up);
    assert_ne!(
        screen(&app, 80, 24),
        end,
        "one up from the end moves at once"
    );
    key(&mut app, KeyCode::Home);
    assert_eq!(screen(&app, 80, 24), top);
}

#[test]
fn a_screen_binds_only_the_keys_that_change_what_it_shows() {
    let mut app = builtin_app();
    // The Setup screen has no views: the Tyres and Handling keys do nothing there.
    for c in ['a', 'f', 't', 'z', 'v', 'c', 'd'] {
        key(&mut app, KeyCode::Char(c));
    }
    assert_eq!(app.status, None);
    let help_of = |app: &mut App| {
        key(app, KeyCode::Char('?'));
        let text = screen(app, 120, 40);
        key(app, KeyCode::Esc);
        text
    };
    assert!(!help_of(&mut app).contains("next analysis speed"));
    show::<TyresScreen>(&mut app);
    let tyres_help = help_of(&mut app);
    assert!(tyres_help.contains("Tyres screen") && tyres_help.contains("the other axle"));
    assert!(!tyres_help.contains("nudge") && !tyres_help.contains("next analysis speed"));
    assert!(
        !screen(&app, 80, 24).contains("nudge"),
        "the key bar offers no field keys"
    );
}

#[test]
fn the_tyres_screen_edits_no_field_it_does_not_show() {
    let mut app = builtin_app();
    show::<HandlingScreen>(&mut app);
    key(&mut app, KeyCode::Down);
    assert_eq!(app.field().key, "vehicle.front_weight_fraction");
    show::<TyresScreen>(&mut app);
    let before = screen(&app, 80, 24);
    for code in [KeyCode::Right, KeyCode::Left, KeyCode::Enter, KeyCode::Down] {
        key(&mut app, code);
    }
    press(&mut app, KeyCode::Right, KeyModifiers::SHIFT);
    assert_eq!(app.mode, Mode::Browse);
    assert!(!app.is_dirty());
    assert_eq!(app.field().key, "vehicle.front_weight_fraction");
    assert_eq!(screen(&app, 80, 24), before);
    // Back on a screen that shows it, the field edits as before.
    show::<HandlingScreen>(&mut app);
    key(&mut app, KeyCode::Right);
    assert!(app.is_dirty());
}

#[test]
fn a_small_terminal_is_told_so() {
    let app = builtin_app();
    assert!(screen(&app, 79, 24).contains("terminal too small: 79x24"));
    assert!(screen(&app, 80, 23).contains("needs at least 80x24"));
}

#[test]
fn snapshot_start() {
    snapshot("setup_start", &builtin_app());
}

#[test]
fn snapshot_after_move_and_nudge() {
    let mut app = builtin_app();
    go_to(&mut app, "vehicle.cg_height_m");
    key(&mut app, KeyCode::Right);
    key(&mut app, KeyCode::Right);
    snapshot("setup_nudged", &app);
}

#[test]
fn snapshot_bad_value_typed() {
    let mut app = builtin_app();
    go_to(&mut app, "vehicle.mass_kg");
    key(&mut app, KeyCode::Enter);
    press(&mut app, KeyCode::Char('u'), KeyModifiers::CONTROL);
    typed(&mut app, "-5");
    key(&mut app, KeyCode::Enter);
    snapshot("setup_bad_value", &app);
}

#[test]
fn snapshot_after_undo() {
    let mut app = builtin_app();
    go_to(&mut app, "suspension.front.damper_ns_per_m");
    press(&mut app, KeyCode::Right, KeyModifiers::SHIFT);
    key(&mut app, KeyCode::Char('u'));
    snapshot("setup_undone", &app);
}

#[test]
fn snapshot_help() {
    let mut app = builtin_app();
    key(&mut app, KeyCode::Char('?'));
    snapshot("setup_help", &app);
}

#[test]
fn snapshot_tyres_help_scrolled_to_its_end() {
    let mut app = builtin_app();
    show::<TyresScreen>(&mut app);
    key(&mut app, KeyCode::Char('?'));
    key(&mut app, KeyCode::End);
    snapshot("tyres_help_end", &app);
}

#[test]
fn snapshot_broken_rule() {
    let mut app = builtin_app();
    go_to(&mut app, "ride.weight_pitch");
    press(&mut app, KeyCode::Right, KeyModifiers::SHIFT);
    snapshot("setup_broken_rule", &app);
}

#[test]
fn snapshot_tyres() {
    let mut app = builtin_app();
    show::<TyresScreen>(&mut app);
    snapshot("tyres_start", &app);
}

#[test]
fn snapshot_tyres_rear_heavy_load_derivation() {
    let mut app = builtin_app();
    show::<TyresScreen>(&mut app);
    for c in ['a', 'f', 'c', 'd'] {
        key(&mut app, KeyCode::Char(c));
    }
    snapshot("tyres_rear_derivation", &app);
}

#[test]
fn a_tyre_edit_re_solves_the_tyres_screen() {
    let mut app = builtin_app();
    show::<TyresScreen>(&mut app);
    let before = screen(&app, 120, 40);
    // The Handling screen's editor has the pressure; the Tyres screen shows the result.
    show::<HandlingScreen>(&mut app);
    go_to(&mut app, "tyres.pressure_bar");
    key(&mut app, KeyCode::Right);
    show::<TyresScreen>(&mut app);
    let after = screen(&app, 120, 40);
    assert!(
        before.contains("0.830 bar") && after.contains("0.840 bar"),
        "{after}"
    );
    let peak = |text: &str| {
        text.lines()
            .find(|l| l.contains("Magic Formula 6.1 ") && l.contains("yes"))
            .map(str::to_string)
    };
    assert_ne!(
        peak(&before),
        peak(&after),
        "the MF row follows the pressure"
    );
}

#[test]
fn snapshot_acceleration() {
    let mut app = builtin_app();
    show::<AccelScreen>(&mut app);
    snapshot("acceleration_start", &app);
}

#[test]
fn snapshot_acceleration_cg_study_and_sensitivity() {
    let mut app = builtin_app();
    show::<AccelScreen>(&mut app);
    key(&mut app, KeyCode::Char('d'));
    key(&mut app, KeyCode::Char('c'));
    snapshot("acceleration_cg_study", &app);
    key(&mut app, KeyCode::Char('d'));
    key(&mut app, KeyCode::Char('c'));
    snapshot("acceleration_sensitivity", &app);
}

#[test]
fn the_acceleration_editor_moves_among_its_own_inputs_and_an_edit_re_solves() {
    let mut app = builtin_app();
    show::<AccelScreen>(&mut app);
    assert_eq!(app.field().key, "vehicle.mass_kg");
    key(&mut app, KeyCode::End);
    assert_eq!(app.field().key, "powertrain.power_cap_kw");
    key(&mut app, KeyCode::Home);
    key(&mut app, KeyCode::Down);
    assert_eq!(app.field().key, "vehicle.cg_height_m");
    let event = |app: &App| {
        app.results
            .as_ref()
            .unwrap()
            .accel
            .splits
            .t_75m_event_s
            .unwrap()
    };
    let (before, text_before) = (event(&app), screen(&app, 80, 24));
    // The built-in AWD car loses time as the CG rises (its CG study says so).
    press(&mut app, KeyCode::Right, KeyModifiers::SHIFT);
    assert!(event(&app) > before);
    assert_ne!(text_before, screen(&app, 80, 24));
    assert!(screen(&app, 80, 24).contains(&format!("FS event {:.3} s", event(&app))));
    // The Setup screen keeps the field the editor left selected.
    key(&mut app, KeyCode::Char('1'));
    assert_eq!(app.field().key, "vehicle.cg_height_m");
}

#[test]
fn on_the_worker_an_edit_shows_as_solving_until_its_own_results_arrive() {
    let mut app = builtin_app().with_worker();
    show::<AccelScreen>(&mut app);
    key(&mut app, KeyCode::Down);
    assert_eq!(app.field().key, "vehicle.cg_height_m");
    for _ in 0..5 {
        key(&mut app, KeyCode::Right);
    }
    assert!(app.is_solving());
    assert!(screen(&app, 80, 24).contains("solving…"));
    let start = std::time::Instant::now();
    while !app.receive() {
        assert!(start.elapsed().as_secs() < 20, "no answer from the worker");
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    assert!(!app.is_solving());
    // The answer is for the setup as it is now, the same as solving it here.
    let here = trackside::solve::solve(&app.setup);
    let shown = &app.results.as_ref().unwrap().accel.splits;
    assert_eq!(shown.t_75m_event_s, here.accel.splits.t_75m_event_s);
    assert!(screen(&app, 80, 24).contains("solved in"));
}

/// The worker answers the shown screen's analyses first: until the others come, a screen
/// that reads them says its numbers are the last setup's.
#[test]
fn a_screen_whose_analyses_are_still_to_come_says_its_numbers_are_the_last_setups() {
    let mut app = builtin_app();
    show::<RideScreen>(&mut app);
    let mut heavier = app.setup.clone();
    heavier.vehicle.mass_kg += 10.0;
    let mut solver = trackside::solve::Solver::default();
    solver.solve(&app.setup);
    app.results = Some(solver.solve_focused(&heavier, app.focus()));
    assert!(!app.is_solving());
    assert!(screen(&app, 120, 40).contains("solving: other screens"));
    show::<HandlingScreen>(&mut app);
    assert!(app.is_solving());
    assert!(screen(&app, 120, 40).contains("the numbers shown are the last setup's"));
    app.results = Some(solver.solve_headline(&heavier));
    assert!(!app.is_solving());
}

#[test]
fn a_rule_on_ride_keys_only_stops_the_ride_screen_alone() {
    let mut app = builtin_app();
    go_to(&mut app, "ride.road");
    key(&mut app, KeyCode::Right);
    assert_eq!(app.setup.ride.road, setup::choice::RoadKind::Profile);
    assert_eq!(app.problems.len(), 1, "{:?}", app.problems);
    assert!(app.problems_stop_ride_only);
    let ride = screen_of::<RideScreen>(&mut app);
    assert!(
        ride.contains("No ride analysis: ride.road_profile"),
        "{ride}"
    );
    // The others are solved, and an edit elsewhere re-solves them while the ride waits.
    let accel_before = screen_of::<AccelScreen>(&mut app);
    assert!(
        !accel_before.contains("No acceleration run"),
        "{accel_before}"
    );
    go_to(&mut app, "vehicle.mass_kg");
    press(&mut app, KeyCode::Right, KeyModifiers::SHIFT);
    let accel_after = screen_of::<AccelScreen>(&mut app);
    assert_ne!(accel_before, accel_after);
    assert!(app.problems_stop_ride_only);
    // Export would write the last good ride's results: refused while a rule is broken.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("csv");
    key(&mut app, KeyCode::Char('e'));
    press(&mut app, KeyCode::Char('u'), KeyModifiers::CONTROL);
    typed(&mut app, out.to_str().unwrap());
    key(&mut app, KeyCode::Enter);
    assert!(!out.exists());
    let status = &app.status.as_ref().unwrap().text;
    assert!(status.starts_with("nothing to export"), "{status}");
    // Back to the ISO road: everything solved again.
    go_to(&mut app, "ride.road");
    key(&mut app, KeyCode::Left);
    assert!(app.problems.is_empty() && !app.problems_stop_ride_only);
    assert!(!screen_of::<RideScreen>(&mut app).contains("No ride analysis"));
}

#[test]
fn a_rule_that_reads_other_keys_stops_every_screen() {
    let mut app = builtin_app();
    // A wheel rate beside the ride frequency: the spring, which every analysis reads.
    go_to(&mut app, "suspension.front.wheel_rate_n_per_m");
    key(&mut app, KeyCode::Enter);
    typed(&mut app, "30000");
    key(&mut app, KeyCode::Enter);
    assert!(!app.problems.is_empty());
    assert!(!app.problems_stop_ride_only);
    assert!(app.results.is_none());
    assert!(screen_of::<AccelScreen>(&mut app).contains("No acceleration run"));
}

/// The screen `T` drawn at 120x40, then back to the Setup screen.
fn screen_of<T: trackside::tui::screens::Screen>(app: &mut App) -> String {
    show::<T>(app);
    let text = screen(app, 120, 40);
    key(app, KeyCode::Char('1'));
    text
}

#[test]
fn ascii_means_ascii_in_every_cell_of_every_screen_and_view() {
    let theme = Theme {
        color: false,
        ascii: true,
    };
    let mut app = builtin_app();
    for index in 0..app.screens().len() {
        app.update(Action::GoToScreen(index));
        let views: Vec<Action> = keys::offered(&app)
            .into_iter()
            .filter(|b| matches!(b.action, Action::View(_)))
            .map(|b| b.action)
            .collect();
        let mut frames = vec![];
        for action in std::iter::once(None).chain(views.into_iter().map(Some)) {
            // Each view key a few times: the tables and charts it cycles through.
            for _ in 0..4 {
                if let Some(action) = action {
                    app.update(action);
                }
                frames.push(screen_with(&app, &theme, 80, 24));
                frames.push(screen_with(&app, &theme, 120, 40));
            }
        }
        key(&mut app, KeyCode::Char('?'));
        frames.push(screen_with(&app, &theme, 80, 24));
        key(&mut app, KeyCode::Esc);
        for frame in frames {
            let odd: String = frame.chars().filter(|c| !c.is_ascii()).collect();
            assert!(
                odd.is_empty(),
                "{} draws {odd:?}\n{frame}",
                app.screen().title()
            );
        }
    }
}

#[test]
fn the_ride_keys_apply_the_winner_or_the_optimum_as_one_undo_step() {
    let mut app = builtin_app();
    show::<RideScreen>(&mut app);
    let solution = |app: &App| app.results.as_ref().unwrap().ride.solution.clone().unwrap();
    let before = solution(&app);
    let (setup_dampers, optimum) = (before.baseline.dampers, before.j_optimum.metrics.clone());
    key(&mut app, KeyCode::Char('o'));
    let after = solution(&app);
    assert_eq!(after.baseline.dampers, optimum.dampers.map(f64::round));
    // Re-solved at its own dampers, the setup's J is the optimum's (rounded to 1 N·s/m).
    assert!(
        (after.baseline.cost - optimum.cost).abs() < 1e-5,
        "{after:?}"
    );
    let status = &app.status.as_ref().unwrap().text;
    assert!(
        status.starts_with("applied the J optimum's dampers"),
        "{status}"
    );
    key(&mut app, KeyCode::Char('u'));
    assert_eq!(solution(&app).baseline.dampers, setup_dampers);
    key(&mut app, KeyCode::Char('w'));
    assert_eq!(
        solution(&app).baseline.dampers,
        before.best.dampers.map(f64::round)
    );
    assert!((solution(&app).baseline.cost - before.best.cost).abs() < 1e-5);
}

#[test]
fn the_acceleration_key_applies_the_quickest_fixed_slip_and_its_time_follows() {
    let mut app = builtin_app();
    show::<AccelScreen>(&mut app);
    let slip = app
        .results
        .as_ref()
        .unwrap()
        .accel_studies
        .as_ref()
        .unwrap()
        .slip
        .clone();
    key(&mut app, KeyCode::Char('o'));
    assert_eq!(app.setup.driver.slip_mode, setup::choice::SlipMode::Target);
    assert_eq!(app.setup.driver.target_slip_ratio, slip.best_target_slip);
    // The setup's own run now is the study's run at that target.
    let run = &app.results.as_ref().unwrap().accel.splits;
    assert_eq!(run.t_75m_event_s, slip.at_best_target.t_75m_event_s);
    key(&mut app, KeyCode::Char('u'));
    assert_eq!(app.setup.driver.slip_mode, setup::choice::SlipMode::Peak);
}
