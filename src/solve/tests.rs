use super::*;

#[test]
fn an_unchanged_setup_is_not_solved_again() {
    let mut setup = crate::setup::builtin(&[]).unwrap().setup;
    let mut solver = Solver::default();
    let first = solver.solve(&setup);
    let second = solver.solve(&setup);
    assert_eq!(solver.derived.runs, 1);
    assert!(Arc::ptr_eq(&first.derived, &second.derived));
    assert!(second.generation > first.generation);
    setup.vehicle.mass_kg += 1.0;
    solver.solve(&setup);
    assert_eq!(solver.derived.runs, 2);
}

#[test]
fn an_edit_re_runs_only_the_analyses_that_read_it() {
    let mut setup = crate::setup::builtin(&[]).unwrap().setup;
    let mut solver = Solver::default();
    solver.solve(&setup);
    // The final drive is read by the acceleration run only.
    setup.powertrain.final_drive_ratio += 0.5;
    solver.solve(&setup);
    assert_eq!(solver.accel.runs, 2);
    assert_eq!(solver.accel_studies.runs, 2);
    let tyre_stages = |s: &Solver| (s.tyre_steady.runs, s.tyre_steps.runs, s.tyre_cleat.runs);
    assert_eq!(tyre_stages(&solver), (1, 1, 1));
    assert_eq!((solver.ride.runs, solver.handling.runs), (1, 1));
    // A damper is read by the ride analysis only.
    setup.suspension.front.damper_ns_per_m += 100.0;
    solver.solve(&setup);
    assert_eq!(
        (solver.ride.runs, solver.accel.runs, solver.handling.runs),
        (2, 2, 1)
    );
    assert_eq!((solver.handling_roll.runs, solver.limits.runs), (1, 2));
}

#[test]
fn a_roll_stiffness_edit_re_runs_the_car_and_handling_on_it_only() {
    let mut setup = crate::setup::builtin(&[]).unwrap().setup;
    let mut solver = Solver::default();
    solver.solve(&setup);
    let runs = |s: &Solver| {
        (
            s.handling.runs,
            s.handling_roll.runs,
            s.limits.runs,
            s.accel.runs,
            s.ride.runs,
        )
    };
    // An anti-roll bar moves lateral load transfer: the car at its limit and the
    // nonlinear handling on it.
    setup.suspension.front.anti_roll_bar_nm_per_rad += 1000.0;
    solver.solve(&setup);
    assert_eq!(runs(&solver), (2, 2, 2, 1, 1));
    // The brake balance is the quasi-steady car's alone.
    setup.brakes.front_share += 0.01;
    solver.solve(&setup);
    assert_eq!(runs(&solver), (2, 2, 3, 1, 1));
}

/// The wheel envelopes are read from the tyres, camber, pressure, grip and how far the tables
/// reach on the tyre's load grid: an anti-roll bar, CG or mass edit keeps them on the MF slick
/// (its table reaches its FZMAX whatever the car), a camber edit builds them anew; on the
/// simple MF (a table every 1 kN to the largest wheel load) a small mass edit keeps them and
/// a large one builds them anew. The car on kept envelopes is the car built from nothing.
#[test]
fn the_wheel_envelopes_outlast_the_car_edits_that_leave_them_as_they_are() {
    let mut setup = crate::setup::builtin(&[]).unwrap().setup;
    let mut solver = Solver::default();
    solver.solve(&setup);
    let runs = |s: &Solver| (s.wheel_envelopes.runs, s.limits.runs);
    let from_nothing = |setup: &Setup| crate::car::Limits::of(&crate::car::CarInputs::of(setup));
    setup.suspension.front.anti_roll_bar_nm_per_rad += 1000.0;
    setup.vehicle.cg_height_m += 0.01;
    let kept = solver.solve(&setup);
    assert_eq!(runs(&solver), (1, 2));
    assert_eq!(*kept.limits, from_nothing(&setup));
    setup.vehicle.mass_kg += 100.0;
    let kept = solver.solve(&setup);
    assert_eq!(runs(&solver), (1, 3));
    assert_eq!(*kept.limits, from_nothing(&setup));
    setup.suspension.rear.static_camber_rad -= 0.005;
    solver.solve(&setup);
    assert_eq!(runs(&solver), (2, 4));
    setup.tyres.model = crate::setup::choice::TyreModel::Simple;
    solver.solve(&setup);
    assert_eq!(runs(&solver), (3, 5));
    // 1 kg is 9.8 N of a reach of some 7 kN in steps of 1 kN; 300 kg, 2.9 kN.
    setup.vehicle.mass_kg += 1.0;
    let kept = solver.solve(&setup);
    assert_eq!(runs(&solver), (3, 6));
    assert_eq!(*kept.limits, from_nothing(&setup));
    setup.vehicle.mass_kg += 300.0;
    solver.solve(&setup);
    assert_eq!(runs(&solver), (4, 7));
}

/// The ride's damper search does not read the setup's dampers and its travel road reads the
/// road, band, speed and wheelbase only: a damper edit re-runs neither, a spring edit the search
/// only, a road-class edit both. The ride on kept stages is the ride from nothing.
#[test]
fn the_ride_search_outlasts_damper_edits_and_its_road_spring_edits() {
    let mut setup = crate::setup::builtin(&[]).unwrap().setup;
    let mut solver = Solver::default();
    solver.solve(&setup);
    let runs = |s: &Solver| (s.travel_road.runs, s.ride_search.runs, s.ride.runs);
    let from_nothing = |setup: &Setup| Ride::of(&RideInputs::of(setup));
    setup.suspension.front.damper_ns_per_m += 150.0;
    let kept = solver.solve(&setup);
    assert_eq!(runs(&solver), (1, 1, 2));
    assert_eq!(*kept.ride, from_nothing(&setup));
    setup.suspension.rear.tyre_stiffness_n_per_m += 5000.0;
    let kept = solver.solve(&setup);
    assert_eq!(runs(&solver), (1, 2, 3));
    assert_eq!(*kept.ride, from_nothing(&setup));
    setup.ride.road_class = crate::setup::choice::RoadClass::C;
    let kept = solver.solve(&setup);
    assert_eq!(runs(&solver), (2, 3, 4));
    assert_eq!(*kept.ride, from_nothing(&setup));
}

#[test]
fn a_lap_setting_re_runs_the_laps_only_and_a_car_edit_the_envelope_too() {
    let mut setup = crate::setup::builtin(&[]).unwrap().setup;
    let mut solver = Solver::default();
    solver.solve(&setup);
    let runs = |s: &Solver| (s.limits.runs, s.lap_envelope.runs, s.laps.runs);
    assert_eq!(runs(&solver), (1, 1, 1));
    setup.events.lap_resolution_m = 0.25;
    solver.solve(&setup);
    assert_eq!(runs(&solver), (1, 1, 2));
    setup.vehicle.mass_kg += 5.0;
    solver.solve(&setup);
    assert_eq!(runs(&solver), (2, 2, 3));
    solver.solve(&setup);
    assert_eq!(runs(&solver), (2, 2, 3));
}

#[test]
fn the_tyre_stages_re_run_only_on_what_they_read() {
    let mut setup = crate::setup::builtin(&[]).unwrap().setup;
    let mut solver = Solver::default();
    solver.solve(&setup);
    let runs = |s: &Solver| {
        (
            s.axle_tyres.runs,
            s.tyre_steady.runs,
            s.tyre_steps.runs,
            s.tyre_cleat.runs,
            s.accel.runs,
            s.handling.runs,
        )
    };
    // The simple MF is matched and compared, but the setup drives on the Magic Formula
    // and the transient tyre never reads it.
    setup.tyres.front.simple_b += 1.0;
    solver.solve(&setup);
    assert_eq!(runs(&solver), (2, 2, 1, 1, 1, 1));
    // The ride speed is the transient tyre's rolling speed only (and the ride's).
    setup.ride.speed_kmh += 5.0;
    solver.solve(&setup);
    assert_eq!(runs(&solver), (2, 2, 2, 2, 1, 1));
    // Another model for the car: the axle tyres, and what drives on them.
    setup.tyres.model = crate::setup::choice::TyreModel::Fiala;
    solver.solve(&setup);
    assert_eq!(runs(&solver), (3, 3, 2, 2, 2, 2));
    // The analysis is put together once per solve, twice where the cleat runs are solved
    // again (without them in the first wave, with them in the second): the first solve and
    // the ride speed's.
    assert_eq!(solver.tyres.runs, 6);
}

#[test]
fn the_event_stages_re_run_only_on_what_they_read() {
    let mut setup = crate::setup::builtin(&[]).unwrap().setup;
    let mut solver = Solver::default();
    solver.solve(&setup);
    let runs = |s: &Solver| {
        (
            s.events.runs,
            s.sensitivity_runs.runs,
            s.events_sensitivity.runs,
        )
    };
    // The events are scored twice where the laps are solved again: without them in the first
    // wave, with them when the laps land.
    assert_eq!(runs(&solver), (2, 1, 1));
    // A damper is read by the ride only.
    setup.suspension.front.damper_ns_per_m += 100.0;
    solver.solve(&setup);
    assert_eq!(runs(&solver), (2, 1, 1));
    // A reference time re-scores the events (with the kept laps) and the table, and solves
    // nothing again.
    setup.events.autocross_t_min_s += 1.0;
    solver.solve(&setup);
    assert_eq!(runs(&solver), (3, 1, 2));
    assert_eq!(solver.laps.runs, 1);
    // The mass is read by everything.
    setup.vehicle.mass_kg += 1.0;
    solver.solve(&setup);
    assert_eq!(runs(&solver), (5, 2, 3));
}

/// The built-in setup and the shipped combustion car (a gearbox, another tyre file).
fn shipped() -> Vec<crate::setup::SetupFile> {
    let combustion = concat!(env!("CARGO_MANIFEST_DIR"), "/setups/fs-combustion.toml");
    vec![
        crate::setup::builtin(&[]).unwrap(),
        crate::setup::load(std::path::Path::new(combustion), &[]).unwrap(),
    ]
}

#[test]
fn the_first_wave_has_every_headline_figure_but_the_laps_which_come_first_after_it() {
    for file in shipped() {
        let mut solver = Solver::default();
        let mut results = solver.solve_headline(&file.setup);
        assert_eq!(results.solving, Part::ALL, "{}", file.display_name());
        let whole = solve(&file.setup);
        let figures = |r: &Results| crate::headline::headlines(&crate::report::json(&file, r));
        // The parts that write headline figures say so: the others' sections are whole.
        let written_by = |part: Part, path: &str| {
            part.headline_sections()
                .iter()
                .any(|s| path.split('.').next() == Some(*s))
        };
        let of_the_laps = |path: &str| written_by(Part::Laps, path);
        assert!(
            Part::ALL[1..]
                .iter()
                .all(|p| p.headline_sections().is_empty())
        );
        let first = figures(&results);
        // The headline objects leave the laps' figures out while the laps are to come.
        let headline_first = crate::headline::headlines(&crate::report::headline_json(&results));
        assert_eq!(solver.solve_next(&mut results), Some(Part::Laps));
        let after_laps = figures(&results);
        for (i, (((h, at_first), (_, with_laps)), (_, at_whole))) in first
            .into_iter()
            .zip(after_laps)
            .zip(figures(&whole))
            .enumerate()
        {
            let name = file.display_name();
            assert!(at_whole.is_some(), "{name}: {}", h.path);
            assert_eq!(with_laps, at_whole, "{name}: {}", h.path);
            let (_, in_headline_first) = headline_first[i];
            if of_the_laps(h.path) {
                assert_eq!(in_headline_first, None, "{name}: {}", h.path);
            } else {
                assert_eq!(at_first, at_whole, "{name}: {}", h.path);
                assert_eq!(in_headline_first, at_whole, "{name}: {}", h.path);
            }
        }
    }
}

#[test]
fn the_second_wave_part_by_part_completes_a_whole_solve() {
    for file in shipped() {
        let mut solver = Solver::default();
        let mut results = solver.solve_headline(&file.setup);
        let mut landed = Vec::new();
        while let Some(part) = solver.solve_next(&mut results) {
            landed.push(part);
        }
        assert_eq!(landed, Part::ALL);
        assert!(results.solving.is_empty());
        let report = |r: &Results| crate::report::json(&file, r).to_string();
        assert_eq!(report(&results), report(&solve(&file.setup)));
    }
}

#[test]
fn an_edit_that_no_part_reads_has_the_whole_results_in_its_first_wave() {
    let mut setup = crate::setup::builtin(&[]).unwrap().setup;
    let mut solver = Solver::default();
    solver.solve(&setup);
    // A damper is read by the ride only.
    setup.suspension.front.damper_ns_per_m += 100.0;
    let first = solver.solve_headline(&setup);
    assert!(first.solving.is_empty());
    assert!(first.accel_studies.is_some() && first.events_sensitivity.is_some());
    // The final drive is the acceleration run's and the car's: the laps, the run's studies
    // and the events' table again.
    setup.powertrain.final_drive_ratio += 0.5;
    let first = solver.solve_headline(&setup);
    assert_eq!(
        first.solving,
        [Part::Laps, Part::AccelStudies, Part::EventsSensitivity]
    );
    assert!(first.accel_studies.is_none() && first.events_sensitivity.is_none());
}

#[test]
fn a_newer_solve_supersedes_the_second_wave_of_an_older_one() {
    let mut setup = crate::setup::builtin(&[]).unwrap().setup;
    let mut solver = Solver::default();
    let mut older = solver.solve_headline(&setup);
    setup.vehicle.mass_kg += 1.0;
    let mut newer = solver.solve_headline(&setup);
    assert_eq!(solver.solve_next(&mut older), None);
    solver.solve_rest(&mut older);
    assert_eq!(older.solving, Part::ALL);
    solver.solve_rest(&mut newer);
    assert!(newer.solving.is_empty());
}

#[test]
fn a_solve_of_some_sections_makes_them_current_and_re_runs_no_other_analysis() {
    let setup = crate::setup::builtin(&[]).unwrap().setup;
    // The mass is read by every analysis: each would re-run.
    let mut heavier = setup.clone();
    heavier.vehicle.mass_kg += 15.0;
    let whole = solve(&heavier);
    let runs = |s: &Solver| {
        [
            s.accel.runs,
            s.ride.runs,
            s.handling.runs,
            s.handling_roll.runs,
            s.limits.runs,
            s.tyre_steady.runs,
            s.tyre_steps.runs,
            s.tyres.runs,
            s.events.runs,
        ]
    };
    for section in crate::report::SECTIONS {
        let needs = Needs::of_sections(&[section]);
        let mut solver = Solver::default();
        solver.solve(&setup);
        let before = runs(&solver);
        let mut results = solver.solve_needed(&heavier, needs);
        // The second-wave parts that complete the section, as a sweep's outputs ask for.
        let parts = match *section {
            "accel" => vec![Part::AccelStudies],
            "handling" => vec![Part::TangentSpeeds],
            "lap" => vec![Part::Laps],
            "events" => vec![Part::Laps, Part::EventsSensitivity],
            _ => vec![],
        };
        solver.solve_parts(&mut results, &parts);
        assert_eq!(
            crate::report::section_json(&results, section),
            crate::report::section_json(&whole, section),
            "{section}"
        );
        let wanted = [
            needs.has(Analysis::Accel),
            needs.has(Analysis::Ride),
            needs.has(Analysis::Handling),
            needs.has(Analysis::Handling),
            needs.has(Analysis::Limits),
            needs.has(Analysis::Tyres),
            needs.has(Analysis::Tyres),
            needs.has(Analysis::Tyres),
            // The laps part scores the events with its laps.
            needs.has(Analysis::Events) || parts.contains(&Part::Laps),
        ];
        for ((after, before), wanted) in runs(&solver).into_iter().zip(before).zip(wanted) {
            assert_eq!(after > before, wanted, "{section}: {:?}", runs(&solver));
        }
    }
}

#[test]
fn a_part_stopped_during_its_re_solves_is_left_to_solve_and_nothing_of_it_is_kept() {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let setup = crate::setup::builtin(&[]).unwrap().setup;
    let mut solver = Solver::default();
    let mut results = solver.solve_headline(&setup);
    for part in [Part::Laps, Part::TangentSpeeds, Part::CleatRuns] {
        assert_eq!(solver.solve_next(&mut results), Some(part));
    }
    for part in [Part::AccelStudies, Part::EventsSensitivity] {
        let runs = |s: &Solver| (s.accel_studies.runs, s.sensitivity_runs.runs);
        let before = runs(&solver);
        // Go on for the first look, stop from the second: the part is cut short mid-way.
        let looks = AtomicUsize::new(0);
        let stop = || looks.fetch_add(1, Ordering::Relaxed) >= 1;
        assert_eq!(solver.solve_next_until(&mut results, &stop), None);
        assert!(looks.load(Ordering::Relaxed) >= 2, "{part:?} looked once");
        assert_eq!(results.solving.first(), Some(&part));
        assert_eq!(runs(&solver), before, "{part:?} kept a cut-short run");
        assert_eq!(solver.solve_next(&mut results), Some(part));
    }
    let report = |r: &Results| {
        let file = crate::setup::builtin(&[]).unwrap();
        crate::report::json(&file, r).to_string()
    };
    assert_eq!(report(&results), report(&solve(&setup)));
}

/// An analysis's tables in `results` (the Tyres analysis's, the events' with the laps').
fn analysis_tables(results: &Results, analysis: Analysis) -> Vec<&Table> {
    match analysis {
        Analysis::Accel => results.accel.tables.iter().collect(),
        Analysis::Ride => results.ride.tables.iter().collect(),
        Analysis::Handling => {
            let mut tables: Vec<&Table> = results.handling.tables.iter().collect();
            tables.push(&results.handling_roll.table);
            tables
        }
        // The car has no table of its own (`limits_car` is the limits').
        Analysis::Car => Vec::new(),
        Analysis::Limits => results.limits.tables.iter().collect(),
        Analysis::Events => results.events.tables.iter().collect(),
        Analysis::Tyres => results.tyres.tables.iter().map(|t| &**t).collect(),
    }
}

/// What each screen shows (in every view of its) comes first and is this setup's, the same
/// as a solve from nothing; the other analyses are the last setup's, and solving them after
/// re-runs nothing the focused solve ran. The mass is read by every analysis.
#[test]
fn a_screens_focus_is_solved_first_and_the_rest_re_runs_none_of_it() {
    let setup = crate::setup::builtin(&[]).unwrap().setup;
    let mut heavier = setup.clone();
    heavier.vehicle.mass_kg += 15.0;
    let before = solve(&setup);
    let before_first = Solver::default().solve_headline(&setup);
    let whole = solve(&heavier);
    let mut foci = vec![
        Focus::on(Needs::of(&[Analysis::Ride]), &[]),
        Focus::on(Needs::of(&[Analysis::Accel]), &[Part::AccelStudies]),
        Focus::on(Needs::of(&[Analysis::Handling]), &[Part::TangentSpeeds]),
        Focus::on(Needs::of(&[Analysis::Tyres]), &[Part::CleatRuns]),
        Focus::on(Needs::of(&[]), &[Part::Laps, Part::EventsSensitivity]),
    ];
    for baseline in [false, true] {
        for screen in crate::tui::screens::registry() {
            let focus = screen.focus(baseline);
            if !foci.contains(&focus) {
                foci.push(focus);
            }
        }
    }
    for focus in foci {
        let mut solver = Solver::default();
        solver.solve(&setup);
        let focused = solver.solve_focused(&heavier, focus);
        assert_eq!(focused.current, focus.needs, "{focus:?}");
        assert!(focus.parts.iter().all(|p| !focused.is_solving(*p)));
        // From nothing: the first wave, then the focus's parts.
        let mut reference = Solver::default();
        let mut fresh = reference.solve_headline(&heavier);
        reference.solve_parts(&mut fresh, focus.parts);
        for analysis in Analysis::ALL {
            let tables = analysis_tables(&focused, analysis);
            if focus.needs.has(analysis) {
                assert_eq!(tables, analysis_tables(&fresh, analysis), "{focus:?}");
            } else {
                // The last setup's, as its first wave or its whole solve left them.
                let last = [&before_first, &before].map(|r| analysis_tables(r, analysis));
                assert!(last.contains(&tables), "{focus:?}: {analysis:?}");
            }
        }
        if focus.parts.contains(&Part::Laps) {
            assert_eq!(focused.laps.tables, whole.laps.tables, "{focus:?}");
        }
        let runs = |s: &Solver| {
            [
                s.accel.runs,
                s.ride.runs,
                s.handling.runs,
                s.limits.runs,
                s.tyre_steady.runs,
                s.lap_envelope.runs,
                s.laps.runs,
            ]
        };
        let ran = runs(&solver);
        let mut rest = solver.solve_headline(&heavier);
        assert_eq!(rest.current, Needs::ALL);
        let stages = [
            Analysis::Accel,
            Analysis::Ride,
            Analysis::Handling,
            Analysis::Limits,
            Analysis::Tyres,
        ];
        let again = runs(&solver);
        for (k, analysis) in stages.into_iter().enumerate() {
            assert_eq!(again[k] == ran[k], focus.needs.has(analysis), "{focus:?}");
        }
        // The laps a focus solved are kept (the car they drive is the same).
        if focus.parts.contains(&Part::Laps) {
            assert_eq!(again[5..], ran[5..], "{focus:?}");
            assert!(!rest.is_solving(Part::Laps));
        }
        while solver.solve_next(&mut rest).is_some() {}
        let report = |r: &Results| {
            let file = crate::setup::builtin(&[]).unwrap();
            crate::report::json(&file, r).to_string()
        };
        assert!(rest.is_whole());
        assert_eq!(report(&rest), report(&whole), "{focus:?}");
    }
}
