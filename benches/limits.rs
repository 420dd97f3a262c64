//! `cargo bench --bench limits`: the quasi-steady car's tables (the wheel envelopes), the g-g-V
//! diagram (20 speeds × 36 directions and the per-speed limits), the skidpad and the whole
//! analysis (budgets: g-g-V ≤ 10 ms, skidpad ≤ 1 ms).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use trackside::car::ggv::Ggv;
use trackside::car::skidpad::Skidpad;
use trackside::car::{Car, CarInputs, Limits};
use trackside::setup;

fn inputs(name: &str) -> CarInputs {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("setups")
        .join(name);
    CarInputs::of(&setup::load(&path, &[]).unwrap().setup)
}

fn bench_limits(c: &mut Criterion) {
    for name in ["fs-ev.toml", "fs-combustion.toml"] {
        let inputs = inputs(name);
        let car = Car::new(&inputs);
        c.bench_function(
            &format!("limits: the car and its wheel envelopes, {name}"),
            |b| b.iter(|| Car::new(black_box(&inputs))),
        );
        c.bench_function(
            &format!("limits: g-g-V, 20 speeds x 36 directions, {name}"),
            |b| b.iter(|| Ggv::of(black_box(&car))),
        );
        c.bench_function(&format!("limits: skidpad, {name}"), |b| {
            b.iter(|| Skidpad::of(black_box(&car), inputs.skidpad_radius_m))
        });
        c.bench_function(
            &format!("limits: whole analysis (Limits::of), {name}"),
            |b| b.iter(|| Limits::of(black_box(&inputs))),
        );
    }
}

criterion_group!(benches, bench_limits);
criterion_main!(benches);
