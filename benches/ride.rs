//! `cargo bench --bench ride`: one damper evaluation (all six RMS values), the optimisation with
//! the ranking, and the whole ride analysis (budgets: ≤ 20 µs and ≤ 10 ms).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use trackside::ride::model::HalfCar;
use trackside::ride::optimise::{SearchBox, optimise};
use trackside::ride::ranking::Ranking;
use trackside::ride::road::RoadInput;
use trackside::ride::{Evaluator, Ride, RideInputs};
use trackside::setup;

fn inputs(name: &str) -> RideInputs {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("setups")
        .join(name);
    let file = setup::load(&path, &[]).unwrap();
    RideInputs::of(&file.setup)
}

fn bench_ride(c: &mut Criterion) {
    for name in ["audi-r8-ride.toml", "fs-ev.toml"] {
        let r = inputs(name);
        let car = HalfCar::of(&r).unwrap();
        let evaluator = Evaluator::of(&r, &car).unwrap();
        c.bench_function(
            &format!("ride: one (Cf, Cr) evaluation, six RMS, {name}"),
            |b| b.iter(|| evaluator.rms(&car, black_box(r.dampers()))),
        );
        c.bench_function(&format!("ride: optimisation + ranking, {name}"), |b| {
            b.iter(|| {
                let eval = |d| evaluator.rms(&car, d);
                let optima = optimise(SearchBox::of(r.critical(), r.search_zeta), eval);
                let optimal = [0, 1].map(|axle| std::array::from_fn(|m| optima[m].dampers[axle]));
                Ranking::of(optimal, r.weights, r.critical(), eval)
            })
        });
        c.bench_function(&format!("ride: whole analysis (Ride::of), {name}"), |b| {
            b.iter(|| Ride::of(black_box(&r)))
        });
    }
    let mut bump = inputs("fs-ev.toml");
    bump.road = RoadInput::Bump {
        height_m: 0.02,
        length_m: 0.5,
    };
    c.bench_function("ride: whole analysis (Ride::of), fs-ev over a bump", |b| {
        b.iter(|| Ride::of(black_box(&bump)))
    });
}

criterion_group!(benches, bench_ride);
criterion_main!(benches);
