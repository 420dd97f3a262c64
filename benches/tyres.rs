//! `cargo bench --bench tyres`: one MF 6.1 combined-slip evaluation, and all four models over a
//! 10 000-point grid (issue 3 budgets: ≤ 200 ns per call, ≤ 5 ms for the grid); the cleat run of
//! the transient tyre (issue 7: 1 s simulated ≤ 5 ms); and the cost per call of every model of
//! the Tyres comparison, which the solve does not measure (it has no clock), so `report` and
//! `export` repeat exactly.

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
        Tyre::Fiala(axle.matched().fiala),
        Tyre::Brush(axle.matched().brush),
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
    // The stages of the Tyres analysis a tyre edit re-runs, one by one.
    use trackside::tyre::{analysis, axle, cleat_runs, comparison, responses};
    let inputs = axle::TyreInputs::of(&file.setup);
    let axles = Arc::new(axle::AxleSet::of(&inputs));
    let transient = responses::TransientInputs::of(&file.setup, &axles);
    let steps = responses::StepResponses::of(&transient);
    let cleat = cleat_runs::CleatInputs::of(transient.clone(), &steps);
    let cleats = cleat_runs::CleatRuns::of(&cleat);
    let steady = comparison::SteadyTyres::of(&axles);
    c.bench_function("tyre stage: the axle tyres (matching)", |b| {
        b.iter(|| axle::AxleSet::of(black_box(&inputs)))
    });
    c.bench_function("tyre stage: the steady comparison (curves, tables)", |b| {
        b.iter(|| comparison::SteadyTyres::of(black_box(&axles)))
    });
    c.bench_function("tyre stage: the step responses (relaxation, ring)", |b| {
        b.iter(|| responses::StepResponses::of(black_box(&transient)))
    });
    c.bench_function("tyre stage: the cleat runs (two axles, two threads)", |b| {
        b.iter(|| cleat_runs::CleatRuns::of(black_box(&cleat)))
    });
    c.bench_function("tyre stage: putting the analysis together", |b| {
        b.iter(|| {
            analysis::TyreAnalysis::assemble(
                Arc::clone(&axles),
                &steady,
                &steps,
                Some(&cleats),
                16.7,
            )
        })
    });
}

/// The 20 × 25 grid of combined slips (κ and α within ±0.2) about `at_rest` that the cost per
/// call is the mean over.
fn cost_grid(at_rest: &Operating) -> Vec<Operating> {
    let sweep =
        |half: f64, n: usize| (0..n).map(move |i| -half + 2.0 * half * i as f64 / (n - 1) as f64);
    sweep(0.2, 20)
        .flat_map(|k| {
            sweep(0.2, 25).map(move |a| Operating {
                kappa: k,
                alpha_rad: a,
                ..*at_rest
            })
        })
        .collect()
}

/// The Tyres comparison's cost column: one call of each model of the default setup's front
/// axle at its static load, cycling through the cost grid; the MF-Swift-style tyre's one lag
/// step with the Magic Formula at the lagged slips, and one step of its rigid ring.
fn bench_costs(c: &mut Criterion) {
    use trackside::tyre::axle::CURVE_SPEED_MPS;
    use trackside::tyre::relaxation::{Deflection, relaxation_lengths};
    let file = setup::builtin(&[]).unwrap();
    let axle = AxleTyres::new(&file.setup, Axle::Front);
    let at_rest = Operating {
        fz_n: axle.static_load_n,
        kappa: 0.0,
        alpha_rad: 0.0,
        gamma_rad: 0.0,
        vx_mps: CURVE_SPEED_MPS,
        pressure_pa: Some(axle.pressure_pa),
    };
    let grid = cost_grid(&at_rest);
    let mut group = c.benchmark_group("cost per call");
    for model in axle.models() {
        let mut i = 0;
        group.bench_function(model.name(), |b| {
            b.iter(|| {
                i = (i + 1) % grid.len();
                model.forces(black_box(&grid[i]))
            })
        });
    }
    let mf = axle
        .mf
        .clone()
        .expect("the built-in setup has a property file");
    let lengths = relaxation_lengths(&mf, &at_rest).unwrap();
    let v = at_rest.vx_mps;
    let (mut i, mut state) = (0, Deflection::default());
    group.bench_function("MF-Swift-style: lag step and MF", |b| {
        b.iter(|| {
            i = (i + 1) % grid.len();
            let op = &grid[i];
            state =
                black_box(state).advance(&lengths, 1e-3, v, op.kappa * v, op.alpha_rad.tan() * v);
            let (kappa, alpha_rad) = state.slips(&lengths);
            mf.combined_forces(&Operating {
                kappa,
                alpha_rad,
                ..*op
            })
        })
    });
    group.finish();
    // The ring's step: 0.1 s of rolling on a flat road at the ride speed, over its step count.
    let rolling = Operating {
        vx_mps: file.setup.ride.speed_kmh / 3.6,
        ..at_rest
    };
    let ring = trackside::tyre::structure::structure(&mf, &rolling)
        .unwrap()
        .ring;
    let speed = rolling.vx_mps.abs().max(1.0);
    let roll = || {
        ring.roll(
            speed,
            speed / ring.rolling_radius_m,
            0.1,
            |_| (0.0, 0.0),
            trackside::tyre::transient::contact_force(&mf, &rolling),
        )
    };
    let steps = roll().map_or(0, |run| run.steps);
    c.bench_function(
        &format!("MF-Swift-style rigid ring: 0.1 s rolling = {steps} steps"),
        |b| b.iter(|| black_box(roll())),
    );
}

criterion_group!(benches, bench_tyres, bench_costs);
criterion_main!(benches);
