//! The CSV conventions the README promises to pandas and Excel users, checked on every table
//! of the built-in and every shipped setup: ASCII snake_case headers, a numeric column holds
//! numbers or nothing (text goes to its own column), and the acceleration trace reaches 100 m.

use crate::common;

use std::sync::LazyLock;

use trackside::setup;
use trackside::solve::{Results, solve};
use trackside::table::{Cell, Table};

/// The built-in and every shipped setup, each solved once for all the tests here.
static SOLVED: LazyLock<Vec<(String, Results)>> = LazyLock::new(|| {
    let mut files = vec![setup::builtin(&[]).expect("built-in")];
    for name in ["fs-ev.toml", "fs-combustion.toml", "audi-r8-ride.toml"] {
        files.push(setup::load(&common::setup_path(name), &[]).expect("shipped setup"));
    }
    std::thread::scope(|s| {
        let solving: Vec<_> = (files.iter())
            .map(|f| s.spawn(|| (f.setup.meta.name.clone(), solve(&f.setup))))
            .collect();
        solving
            .into_iter()
            .map(|h| h.join().expect("solved"))
            .collect()
    })
});

fn every_table(check: impl Fn(&str, &Table)) {
    for (name, results) in SOLVED.iter() {
        for table in results.tables() {
            check(name, table);
        }
    }
}

#[test]
fn headers_are_ascii_snake_case() {
    every_table(|setup, table| {
        for c in &table.columns {
            let snake = !c.key.is_empty()
                && c.key.starts_with(|ch: char| ch.is_ascii_lowercase())
                && c.key
                    .chars()
                    .all(|ch| ch.is_ascii_lowercase() || ch.is_ascii_digit() || ch == '_');
            assert!(snake, "{setup}: {}: header `{}`", table.id, c.key);
        }
    });
}

#[test]
fn a_numeric_column_holds_numbers_or_nothing() {
    every_table(|setup, table| {
        for (i, c) in table.columns.iter().enumerate() {
            let cells = || table.rows.iter().filter_map(|r| r.get(i));
            let numbers = cells().any(|x| matches!(x, Cell::Number(_) | Cell::Count(_)));
            let text = cells().find(|x| matches!(x, Cell::Text(_)));
            assert!(
                !(numbers && text.is_some()),
                "{setup}: {}: column `{}` mixes numbers and text ({text:?})",
                table.id,
                c.key
            );
        }
    });
}

/// A total row is one whose every number is the sum of its column over the other rows.
#[test]
fn no_table_has_a_total_row() {
    every_table(|setup, table| {
        let number = |c: &Cell| match c {
            Cell::Number(v) => Some(*v),
            Cell::Count(n) => Some(*n as f64),
            _ => None,
        };
        if table.rows.len() < 3 {
            return;
        }
        let sums: Vec<f64> = (0..table.columns.len())
            .map(|i| {
                table
                    .rows
                    .iter()
                    .filter_map(|r| r.get(i).and_then(number))
                    .sum()
            })
            .collect();
        for (r, row) in table.rows.iter().enumerate() {
            let totals: Vec<bool> = (row.iter().enumerate())
                .filter_map(|(i, cell)| {
                    let v = number(cell)?;
                    let others = sums[i] - v;
                    Some((v - others).abs() <= 1e-9 * v.abs().max(1.0))
                })
                .collect();
            assert!(
                totals.is_empty() || !totals.iter().all(|t| *t),
                "{setup}: {}: row {r} is a total row: {row:?}",
                table.id
            );
        }
    });
}

/// The trace's last row is at 100 m (the distance the run is timed to), not a step short.
#[test]
fn the_acceleration_trace_reaches_100_m() {
    for (name, results) in SOLVED.iter() {
        let trace = results
            .tables()
            .into_iter()
            .find(|t| t.id == "accel_trace")
            .expect("accel_trace");
        let x = trace.columns.iter().position(|c| c.key == "x_m").unwrap();
        let last = match trace.rows.last().and_then(|r| r.get(x)) {
            Some(Cell::Number(v)) => *v,
            other => panic!("{name}: last x {other:?}"),
        };
        assert!(
            (last - 100.0).abs() < 1e-9,
            "{name}: the trace ends at {last} m"
        );
    }
}
