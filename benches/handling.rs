//! `cargo bench --bench handling`: the handling analysis of the shipped setups. Budgets
//! (budgets): the linear analysis ≤ 1 ms; the nonlinear trim and all simulations ≤ 20 ms.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use trackside::handling::{Handling, HandlingInputs};
use trackside::setup;
use trackside::solve::solve;
use trackside::tyre::axle::Axle;

fn bench_handling(c: &mut Criterion) {
    for name in ["fs-ev.toml", "fs-combustion.toml", "audi-r8-ride.toml"] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("setups")
            .join(name);
        let setup = setup::load(&path, &[]).unwrap().setup;
        let tyres = solve(&setup).tyres;
        let inputs = HandlingInputs::of(
            &setup,
            [Axle::Front, Axle::Rear].map(|a| tyres.axle(a).chosen()),
        );
        c.bench_function(&format!("handling linear (closed forms), {name}"), |b| {
            b.iter(|| Handling::linear(black_box(&inputs)))
        });
        c.bench_function(
            &format!("handling full (linear, trim, all simulations), {name}"),
            |b| b.iter(|| Handling::of(black_box(&inputs))),
        );
    }
}

criterion_group!(benches, bench_handling);
criterion_main!(benches);
