//! The attack suite: generators of bad and extreme inputs (setup text, `--set` values,
//! property files, road profiles, tyre grids, keys and pastes). Whatever they make, the
//! answer is a result or an error that names its place: never a panic, an abort, a run without
//! end, a non-finite number in an output, or a raw control character in a message.
//!
//! `ATTACK_CASES` sets the cases per generator (default 24, so that `cargo test` stays
//! quick); the README gives the figures of a long run.

use crate::common;

use std::path::Path;

use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};
use proptest::prelude::*;
use trackside::cli::tyre_eval;
use trackside::ride::road::parse_profile;
use trackside::setup::{self, DEFAULT_SETUP_TOML, Override, SetupError};
use trackside::solve::solve;
use trackside::table::Cell;
use trackside::tui::{app::App, handle};
use trackside::tyre::tir::PropertyFile;

/// Values that have broken programs before: extremes, non-numbers, a decimal comma.
const EXTREMES: &[&str] = &[
    "0",
    "-0",
    "-1",
    "1e300",
    "-1e300",
    "1e-300",
    "1e308",
    "4e-324",
    "1e999",
    "nan",
    "inf",
    "-inf",
    "1,53",
    "\"text\"",
    "[]",
    "true",
    "99999999999999999999",
];

/// Numbers only, for files whose values are read as numbers.
const EXTREME_NUMBERS: &[f64] = &[
    0.0, -0.0, -1.0, 1e300, -1e300, 1e-300, 1e308, 4e-324, 1e9, -1e9, 1e-9,
];

fn cases() -> u32 {
    std::env::var("ATTACK_CASES")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(24)
}

/// A message may hold line breaks and tabs, never another control character.
fn assert_printable(text: &str) -> Result<(), TestCaseError> {
    prop_assert!(
        !text
            .chars()
            .any(|c| c.is_control() && c != '\n' && c != '\t'),
        "raw control character in {text:?}"
    );
    Ok(())
}

/// Every number a solved setup's tables hold is finite.
fn assert_finite_results(file: &setup::SetupFile) -> Result<(), TestCaseError> {
    for table in solve(&file.setup).tables() {
        for row in &table.rows {
            for cell in row {
                if let Cell::Number(v) = cell {
                    prop_assert!(v.is_finite(), "{}: {row:?}", table.id);
                }
            }
        }
    }
    Ok(())
}

/// Lines of the default setup that hold a `key = value`.
fn value_lines() -> Vec<usize> {
    DEFAULT_SETUP_TOML
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim_start().starts_with(['#', '[']) && l.contains('='))
        .map(|(i, _)| i)
        .collect()
}

#[derive(Debug, Clone)]
enum Mutation {
    /// The value on a line replaced by one of [`EXTREMES`].
    Value(usize, usize),
    /// A line written twice (a duplicate key).
    Duplicate(usize),
    /// Bytes put into a line.
    Bytes(usize, Vec<u8>),
    /// A line removed.
    Remove(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 0..EXTREMES.len()).prop_map(|(l, v)| Mutation::Value(l, v)),
        any::<usize>().prop_map(Mutation::Duplicate),
        (any::<usize>(), prop::collection::vec(any::<u8>(), 1..6))
            .prop_map(|(l, b)| Mutation::Bytes(l, b)),
        any::<usize>().prop_map(Mutation::Remove),
    ]
}

fn mutate(mutations: &[Mutation]) -> Vec<u8> {
    let values = value_lines();
    let mut lines: Vec<Vec<u8>> = DEFAULT_SETUP_TOML
        .lines()
        .map(|l| l.as_bytes().to_vec())
        .collect();
    for m in mutations {
        let pick = |i: usize, n: usize| i % n.max(1);
        match m {
            Mutation::Value(l, v) => {
                let at = values[pick(*l, values.len())].min(lines.len() - 1);
                let text = String::from_utf8_lossy(&lines[at]).into_owned();
                if let Some((key, _)) = text.split_once('=') {
                    lines[at] = format!("{key}= {}", EXTREMES[*v]).into_bytes();
                }
            }
            Mutation::Duplicate(l) => {
                let at = pick(*l, lines.len());
                let line = lines[at].clone();
                lines.insert(at, line);
            }
            Mutation::Bytes(l, bytes) => {
                let at = pick(*l, lines.len());
                let line = &mut lines[at];
                let cut = pick(bytes.len(), line.len() + 1);
                line.splice(cut..cut, bytes.iter().copied());
            }
            Mutation::Remove(l) => {
                if lines.len() > 1 {
                    let at = pick(*l, lines.len());
                    lines.remove(at);
                }
            }
        }
    }
    lines.join(&b'\n')
}

/// Writes `bytes` as a file in a new folder and loads it as a setup.
fn load_bytes(
    bytes: &[u8],
    name: &str,
) -> (tempfile::TempDir, Result<setup::SetupFile, SetupError>) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, bytes).unwrap();
    let loaded = setup::load(&path, &[]);
    (dir, loaded)
}

fn the_slick() -> String {
    std::fs::read_to_string(common::root().join("assets/tyres/fs-slick-16x7.5-10.tir")).unwrap()
}

/// Lines of the team's property file that give a number.
fn tir_number_lines(text: &str) -> Vec<usize> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| {
            l.split_once('=').is_some_and(|(_, v)| {
                v.split(['$', '!'])
                    .next()
                    .is_some_and(|n| n.trim().parse::<f64>().is_ok())
            })
        })
        .map(|(i, _)| i)
        .collect()
}

fn key_event() -> impl Strategy<Value = Event> {
    let codes = prop_oneof![
        Just(KeyCode::Up),
        Just(KeyCode::Down),
        Just(KeyCode::Left),
        Just(KeyCode::Right),
        Just(KeyCode::Enter),
        Just(KeyCode::Esc),
        Just(KeyCode::Tab),
        Just(KeyCode::BackTab),
        Just(KeyCode::Backspace),
        Just(KeyCode::Home),
        Just(KeyCode::End),
        Just(KeyCode::PageDown),
        // Every letter but `e`: an export writes CSV folders wherever the test runs.
        "[0-9a-df-z?]".prop_map(|s| KeyCode::Char(s.chars().next().unwrap_or('a'))),
    ];
    let modifiers = prop_oneof![
        4 => Just(KeyModifiers::NONE),
        1 => Just(KeyModifiers::SHIFT),
    ];
    prop_oneof![
        9 => (codes, modifiers).prop_map(|(c, m)| Event::Key(KeyEvent::new(c, m))),
        1 => "(\\PC|\n|\u{1b}){0,40}".prop_map(Event::Paste),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases()))]

    #[test]
    fn a_mutated_setup_loads_or_names_its_problems(
        mutations in prop::collection::vec(mutation(), 1..4)
    ) {
        let (_dir, loaded) = load_bytes(&mutate(&mutations), "attack.toml");
        match loaded {
            Ok(file) => assert_finite_results(&file)?,
            Err(e) => {
                let text = e.to_string();
                prop_assert!(text.contains("attack.toml"), "{text}");
                assert_printable(&text)?;
                prop_assert!(text.len() < 20_000, "{} bytes of messages", text.len());
            }
        }
    }

    #[test]
    fn any_set_value_is_taken_or_refused_with_its_key(
        pick in any::<usize>(), value in 0..EXTREMES.len()
    ) {
        let fields = setup::fields();
        let key = fields[pick % fields.len()].key;
        let set = Override { key: key.into(), value: EXTREMES[value].into() };
        match setup::builtin(&[set]) {
            Ok(file) => assert_finite_results(&file)?,
            Err(e) => {
                let text = e.to_string();
                prop_assert!(text.contains(key), "{text}");
                assert_printable(&text)?;
            }
        }
    }

    #[test]
    fn a_property_file_with_an_extreme_value_is_refused_or_gives_finite_results(
        line in any::<usize>(), value in 0..EXTREME_NUMBERS.len()
    ) {
        let text = the_slick();
        let numbers = tir_number_lines(&text);
        let at = numbers[line % numbers.len()];
        let mutated: Vec<String> = text
            .lines()
            .enumerate()
            .map(|(i, l)| match l.split_once('=') {
                Some((key, _)) if i == at => format!("{key}= {:e}", EXTREME_NUMBERS[value]),
                _ => l.to_string(),
            })
            .collect();
        let dir = tempfile::tempdir().unwrap();
        let tir = dir.path().join("attack.tir");
        std::fs::write(&tir, mutated.join("\n")).unwrap();
        let tir_key = |axle: &str| Override {
            key: format!("tyres.{axle}.tir"),
            value: format!("\"{}\"", tir.display()),
        };
        match setup::builtin(&[tir_key("front"), tir_key("rear")]) {
            Ok(file) => assert_finite_results(&file)?,
            Err(e) => {
                let text = e.to_string();
                prop_assert!(text.contains("attack.tir"), "{text}");
                assert_printable(&text)?;
            }
        }
        // The file on its own, as `tyre eval --tir` reads it.
        if let Err(e) = PropertyFile::read(&tir) {
            assert_printable(&e.to_string())?;
        }
    }

    #[test]
    fn a_road_profile_with_extreme_rows_is_refused_or_rides_finitely(
        rows in prop::collection::vec((0..EXTREME_NUMBERS.len(), -0.05f64..0.05), 2..8),
        step in 0..EXTREME_NUMBERS.len(),
    ) {
        let mut text = String::from("x_m,z_m\n");
        let mut x = 0.0;
        for (i, (dx, z)) in rows.iter().enumerate() {
            let z = if i % 3 == 2 { EXTREME_NUMBERS[*dx] } else { *z };
            text += &format!("{x:e},{z:e}\n");
            x += EXTREME_NUMBERS[(step + dx) % EXTREME_NUMBERS.len()].abs().max(0.1);
        }
        if parse_profile(&text, "attack.csv").is_ok() {
            let dir = tempfile::tempdir().unwrap();
            let road = dir.path().join("attack.csv");
            std::fs::write(&road, &text).unwrap();
            let sets = [
                Override { key: "ride.road".into(), value: "\"profile\"".into() },
                Override {
                    key: "ride.road_profile".into(),
                    value: format!("\"{}\"", road.display()),
                },
            ];
            if let Ok(file) = setup::builtin(&sets) {
                assert_finite_results(&file)?;
            }
        }
    }

    #[test]
    fn a_tyre_grid_with_extreme_rows_is_refused_or_evaluated_finitely(
        rows in prop::collection::vec(prop::collection::vec(0..EXTREME_NUMBERS.len(), 5), 1..6),
        model in 0usize..4,
    ) {
        let mut text = String::from("Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps\n");
        for row in &rows {
            let cells: Vec<String> = row.iter().map(|&i| format!("{:e}", EXTREME_NUMBERS[i])).collect();
            text += &(cells.join(",") + "\n");
        }
        let model = [
            trackside::setup::choice::TyreModel::Mf,
            trackside::setup::choice::TyreModel::Simple,
            trackside::setup::choice::TyreModel::Fiala,
            trackside::setup::choice::TyreModel::Brush,
        ][model];
        let source = tyre_eval::Source::Setup(None, trackside::tyre::axle::Axle::Front);
        let evaluator = tyre_eval::evaluator(&source, Some(model)).unwrap();
        match tyre_eval::parse_grid(&text, "attack.csv") {
            Ok(grid) => {
                let csv = tyre_eval::render(&grid, &evaluator);
                let lower = csv.to_lowercase();
                prop_assert!(!lower.contains("nan") && !lower.contains("inf"), "{csv}");
            }
            Err(lines) => {
                for line in &lines {
                    prop_assert!(line.contains("attack.csv"), "{line}");
                    assert_printable(line)?;
                }
            }
        }
    }

    #[test]
    fn keys_and_pastes_never_panic_quit_unasked_or_show_a_non_number(
        events in prop::collection::vec(key_event(), 1..40)
    ) {
        let mut app = App::new(setup::builtin(&[]).unwrap());
        for event in events {
            let was_dirty = app.is_dirty();
            let asked = app.mode == trackside::tui::app::Mode::ConfirmQuit;
            handle(&mut app, event, true);
            prop_assert!(!app.quit || !was_dirty || asked, "quit with unsaved edits unasked");
            if app.quit {
                break;
            }
        }
        let screen = common::tui::screen(&app, 80, 24);
        prop_assert!(!screen.contains("NaN") && !screen.contains("inf "), "{screen}");
    }
}

#[test]
fn the_suite_reads_the_files_it_mutates() {
    assert!(Path::new(&common::root().join("assets/tyres/fs-slick-16x7.5-10.tir")).is_file());
    assert!(value_lines().len() > 50);
    assert!(tir_number_lines(&the_slick()).len() > 100);
}
