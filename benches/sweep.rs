//! `cargo bench --bench sweep`: sweep throughput, points per second, on the built-in setup
//! with every core, as `trackside sweep` runs (each point's setup checked like `--set`,
//! solved, its outputs read; no file written). Three sweeps: accel outputs over the final
//! drive (a key only the acceleration stages and the events read), accel outputs over the
//! mass (a key every analysis reads) and the headline figures of every analysis over the
//! mass. Budgets are reported, not asserted.

use std::time::Instant;

use trackside::setup;
use trackside::solve::solve;
use trackside::sweep::{Base, Method, Outputs, Solved, Sweep, Vary, points};

const ACCEL: &str = "accel.t_75m_event_s,accel.t_100m_s,accel.t_0_100kmh_s,accel.v_75m_kmh";

fn main() {
    let file = setup::builtin(&[]).expect("the built-in setup loads");
    let base = solve(&file.setup);
    let cases = [
        (
            "accel outputs, final drive varied",
            Some(ACCEL),
            "powertrain.final_drive_ratio=8:12:400",
            500.0,
        ),
        (
            "accel outputs, mass varied",
            Some(ACCEL),
            "vehicle.mass_kg=260:310:400",
            500.0,
        ),
        (
            "every analysis's headline figures, mass varied",
            None,
            "vehicle.mass_kg=260:310:60",
            20.0,
        ),
    ];
    // What a point is made of, one at a time: its setup (written into the base's and checked,
    // as a point that breaks no rule is), and a cold solve of every analysis (what a point
    // would cost if no stage could be kept).
    let sweep_base = Base::of(&file);
    let vary = [Vary::parse("vehicle.mass_kg=285:285:1").expect("a good --vary")];
    let start = Instant::now();
    for _ in 0..20 {
        sweep_base.at(&vary, &[285.0]).expect("the setup holds");
    }
    let parse_ms = start.elapsed().as_secs_f64() * 1e3 / 20.0;
    let start = Instant::now();
    for _ in 0..3 {
        solve(&file.setup);
    }
    let solve_ms = start.elapsed().as_secs_f64() * 1e3 / 3.0;
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!(
        "one point's setup (written, checked): {parse_ms:.2} ms; one cold solve: {solve_ms:.0} ms; \
         load average {}",
        load.split_whitespace()
            .take(3)
            .collect::<Vec<_>>()
            .join(" ")
    );
    println!("| sweep | points | time | points/s | budget |\n|---|---|---|---|---|");
    for (name, outputs, vary, budget) in cases {
        let vary = vec![Vary::parse(vary).expect("a good --vary")];
        let outputs = Outputs::choose(outputs, &base).expect("known outputs");
        let sweep = Sweep::new(Base::of(&file), vary, outputs, Solved::of(&file.setup));
        let points = points(&sweep.vary, Method::Grid).expect("a grid");
        let start = Instant::now();
        let rows = sweep
            .rows(&points, None, &indicatif::ProgressBar::hidden())
            .expect("a pool");
        let seconds = start.elapsed().as_secs_f64();
        assert!(rows.iter().all(|r| r.reason.is_none()));
        let rate = rows.len() as f64 / seconds;
        let verdict = if rate >= budget { "met" } else { "**not met**" };
        println!(
            "| {name} | {} | {seconds:.2} s | {rate:.1} | {budget} points/s: {verdict} |",
            rows.len()
        );
    }
}
