//! `cargo bench`: solving the default setup, and drawing each screen into a TestBackend.

use criterion::{Criterion, criterion_group, criterion_main};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use std::hint::black_box;
use trackside::accel::{Accel, AccelStudies, StudyInputs};
use trackside::setup;
use trackside::solve::{Solver, solve};
use trackside::tui::app::{Action, App};
use trackside::tui::theme::Theme;
use trackside::tui::ui;
use trackside::tyre::axle::Axle;

fn bench_solve(c: &mut Criterion) {
    let file = setup::builtin(&[]).unwrap();
    c.bench_function("solve default setup (cold)", |b| {
        b.iter(|| solve(black_box(&file.setup)))
    });
    let mut solver = Solver::default();
    c.bench_function("solve default setup (cached, unchanged)", |b| {
        b.iter(|| solver.solve(black_box(&file.setup)))
    });
    for name in ["fs-ev.toml", "fs-combustion.toml"] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("setups")
            .join(name);
        let setup = setup::load(&path, &[]).unwrap().setup;
        let tyres = solve(&setup).tyres;
        let study = StudyInputs::of(
            &setup,
            [Axle::Front, Axle::Rear].map(|a| tyres.axle(a).chosen()),
        );
        c.bench_function(&format!("acceleration run, {name}"), |b| {
            b.iter(|| Accel::of(black_box(&study.run)))
        });
        c.bench_function(&format!("CG study and sensitivity, {name}"), |b| {
            b.iter(|| AccelStudies::of(black_box(&study)))
        });
    }
    c.bench_function("load and check the default setup", |b| {
        b.iter(|| setup::builtin(&[]).unwrap())
    });
}

fn bench_render(c: &mut Criterion) {
    let mut app = App::new(setup::builtin(&[]).unwrap());
    let theme = Theme {
        color: true,
        ascii: false,
    };
    for screen in 0..app.screens().len() {
        app.update(Action::GoToScreen(screen));
        let title = app.screen().title();
        for (w, h) in [(80, 24), (120, 40)] {
            let mut terminal = Terminal::new(TestBackend::new(w, h)).unwrap();
            c.bench_function(&format!("render {title} screen {w}x{h}"), |b| {
                b.iter(|| terminal.draw(|f| ui::render(&app, &theme, f)).unwrap().area)
            });
        }
    }
}

criterion_group!(benches, bench_solve, bench_render);
criterion_main!(benches);
