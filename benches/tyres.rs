//! `cargo bench --bench tyres`: one MF 6.1 combined-slip evaluation, and all four models over a
//! 10 000-point grid (issue 3 budgets: ≤ 200 ns per call, ≤ 5 ms for the grid); the cleat run of
//! the transient tyre (issue 7: 1 s simulated ≤ 5 ms).

use std::hint::black_box;
use std::sync::Arc;

use criterion::{Criterion, criterion_group, criterion_main};
use trackside::setup;
use trackside::tyre::axle::{Axle, AxleTyres};
use trackside::tyre::{Operating, Tyre};

fn grid(fz_n: f64) -> Vec<Operating> {
    (0..100)
        .flat_map(|i| {
            (0..100).map(move |j| Operating {
                fz_n,
                kappa: -0.3 + 0.006 * i as f64,
                alpha_rad: (-15.0 + 0.3 * j as f64).to_radians(),
                gamma_rad: 0.0,
                vx_mps: 15.0,
                pressure_pa: None,
            })
        })
        .collect()
}

fn bench_tyres(c: &mut Criterion) {
    let file = setup::builtin(&[]).unwrap();
    let axle = AxleTyres::new(&file.setup, Axle::Front);
    let mf = axle
        .mf
        .clone()
        .expect("the built-in setup has a property file");
    let op = Operating {
        fz_n: 700.0,
        kappa: 0.05,
        alpha_rad: 0.08,
        gamma_rad: 0.0,
        vx_mps: 15.0,
        pressure_pa: None,
    };
    c.bench_function("MF 6.1 combined slip, one call (forces and moments)", |b| {
        b.iter(|| mf.evaluate(black_box(&op)))
    });
    c.bench_function("MF 6.1 combined slip, one call (Fx, Fy only)", |b| {
        b.iter(|| mf.combined_forces(black_box(&op)))
    });
    // A fitted file without zero, one or two coefficients to shortcut (MFeval's car sample).
    let car = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/reference/tyre/MagicFormula61_Parameters.tir");
    if let Ok(file) = trackside::tyre::tir::PropertyFile::read(&car) {
        let car = trackside::tyre::mf::MagicFormula::from_file(&file).unwrap();
        let op = Operating { fz_n: 6752.0, ..op };
        c.bench_function(
            "MF 6.1 car sample file, one call (forces and moments)",
            |b| b.iter(|| car.evaluate(black_box(&op))),
        );
        c.bench_function("MF 6.1 car sample file, one call (Fx, Fy only)", |b| {
            b.iter(|| car.combined_forces(black_box(&op)))
        });
    }
    let points = grid(700.0);
    let models = [
        Tyre::Mf(Arc::clone(&mf)),
        Tyre::Simple(axle.simple),
        Tyre::Fiala(axle.matched.fiala),
        Tyre::Brush(axle.matched.brush),
    ];
    c.bench_function("all four models over a 10 000-point grid", |b| {
        b.iter(|| {
            for model in &models {
                for p in &points {
                    black_box(model.forces(black_box(p)));
                }
            }
        })
    });
    // Issue 7 budget: 1 s of simulated cleat run at the model's step ≤ 5 ms. At 10 m/s each of
    // the two runs (point contact, enveloped) covers the 10 m stretch in 1 s.
    let rolling = Operating {
        fz_n: axle.static_load_n,
        kappa: 0.0,
        alpha_rad: 0.0,
        vx_mps: 10.0,
        ..op
    };
    let ring = trackside::tyre::structure::structure(&mf, &rolling).unwrap();
    c.bench_function(
        "cleat run, 2 × 1 s simulated (point contact and enveloped, enveloping included)",
        |b| b.iter(|| trackside::tyre::cleat::cleat_run(&mf, &ring, black_box(&rolling))),
    );
    c.bench_function(
        "tyre analysis of the default setup (Tyres screen re-solve)",
        |b| {
            let inputs = trackside::tyre::axle::TyreInputs::of(&file.setup);
            b.iter(|| trackside::tyre::analysis::TyreAnalysis::new(black_box(&inputs)))
        },
    );
}

criterion_group!(benches, bench_tyres);
criterion_main!(benches);
