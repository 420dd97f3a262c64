//! `cargo bench --bench latency`: what a nudge costs in the workbench. For each shipped setup,
//! every numeric field is nudged by its step 30 times (`LATENCY_NUDGES`) on a warm `Solver`
//! (up, back, up, …, so the value stays by the setup's), each edit done as the workbench does
//! it: the rules between keys, the files attached, the first wave (every screen's headline
//! figures but the Lap screen's), then the second wave part by part as the worker solves it,
//! the laps first (the Lap screen's). Prints p50, p99 and the maximum of the headline figures
//! (until the laps have landed) per field and per analysis group (the stages that edit
//! re-runs), the p99 of the first wave alone and of the whole answer, against the budgets, and
//! each setup's cold solve. With 30 samples p99 is the second-largest time. Budgets are
//! reported, not asserted.
//!
//! Last, an edit made while a costly part runs on the workbench's worker (the acceleration
//! studies, the events sensitivity): the mass nudged, and nudged back once that part has run
//! for 10 ms; the time from the second nudge to its first answer, which the part's stop
//! between its re-solves keeps short.

use std::path::Path;
use std::time::{Duration, Instant};

use trackside::setup::fields::{Field, Kind, Value, fields};
use trackside::setup::{self, Setup, files, rules};
use trackside::solve::{Part, Solver};
use trackside::tui::worker::Worker;

/// Nudges per field; `LATENCY_NUDGES` takes fewer (or more) on a busy machine.
fn nudges() -> usize {
    std::env::var("LATENCY_NUDGES")
        .ok()
        .and_then(|n| n.parse().ok())
        .filter(|&n| n > 0)
        .unwrap_or(30)
}
/// Budgets, ms: an edit read by one cheap analysis, the headline numbers of any edit, anything.
const ONE_ANALYSIS_MS: f64 = 5.0;
const HEADLINE_MS: f64 = 16.0;
const ANYTHING_MS: f64 = 50.0;
const COLD_MS: f64 = 50.0;

/// How many times each stage of `solver` has run, by name.
fn runs(solver: &Solver) -> Vec<(&'static str, u64)> {
    vec![
        ("axle tyres", solver.axle_tyres.runs),
        ("tyre steady", solver.tyre_steady.runs),
        ("tyre steps", solver.tyre_steps.runs),
        ("tyre cleat", solver.tyre_cleat.runs),
        ("accel", solver.accel.runs),
        ("accel studies", solver.accel_studies.runs),
        ("ride", solver.ride.runs),
        ("handling", solver.handling.runs),
        ("tangent speeds", solver.tangent_speeds.runs),
        ("roll study", solver.handling_roll.runs),
        ("wheel envelopes", solver.wheel_envelopes.runs),
        ("limits", solver.limits.runs),
        ("lap envelope", solver.lap_envelope.runs),
        ("laps", solver.laps.runs),
        ("events", solver.events.runs),
        ("events sensitivity", solver.sensitivity_runs.runs),
    ]
}

/// The stages that ran between two counts, joined: the field's analysis group.
fn group(before: &[(&'static str, u64)], after: &[(&'static str, u64)]) -> String {
    let ran: Vec<&str> = before
        .iter()
        .zip(after)
        .filter(|(b, a)| a.1 > b.1)
        .map(|(b, _)| b.0)
        .collect();
    if ran.is_empty() {
        "derived only".into()
    } else {
        ran.join(" + ")
    }
}

/// The edit as the workbench makes it: (until the first wave, until every screen's headline
/// figures, the laps' among them, until every part);
/// `None` when the new value breaks a rule (the analyses then wait, so there is nothing to
/// time) or the field has no nudge here.
fn edit(
    solver: &mut Solver,
    setup: &mut Setup,
    base_dir: &Path,
    field: &Field,
    value: Value,
) -> Option<[Duration; 3]> {
    let start = Instant::now();
    field.apply(setup, value);
    let broken = !rules::check(setup).is_empty() || !files::attach(setup, base_dir).is_empty();
    if broken {
        return None;
    }
    let mut results = solver.solve_headline(setup);
    let first = start.elapsed();
    let mut headline = first;
    while let Some(part) = solver.solve_next(&mut results) {
        if part == Part::Laps {
            headline = start.elapsed();
        }
    }
    std::hint::black_box(results);
    Some([first, headline, start.elapsed()])
}

/// p50, p99 and the maximum of `times`, ms.
fn percentiles(times: &mut [Duration]) -> [f64; 3] {
    times.sort();
    let at = |q: f64| {
        let i = ((q * times.len() as f64).ceil() as usize).clamp(1, times.len()) - 1;
        times[i].as_secs_f64() * 1e3
    };
    [at(0.5), at(0.99), at(1.0)]
}

struct Row {
    setup: &'static str,
    key: &'static str,
    group: String,
    /// Until the first wave, until every headline figure, until every part.
    first: Vec<Duration>,
    times: Vec<Duration>,
    whole: Vec<Duration>,
}

fn budget(group: &str) -> f64 {
    if group.contains('+') {
        HEADLINE_MS
    } else {
        ONE_ANALYSIS_MS
    }
}

fn verdict(p99: f64, budget: f64) -> &'static str {
    if p99 <= budget { "met" } else { "NOT MET" }
}

/// Until the worker's latest answer to `id` passes `wanted`; `None` when it went past.
fn poll(worker: &Worker, id: u64, wanted: impl Fn(&[Part]) -> bool) -> Option<Instant> {
    loop {
        if let Some(answer) = worker.answer(id) {
            if wanted(&answer.results.solving) {
                return Some(Instant::now());
            }
            if answer.is_whole() {
                return None;
            }
        }
        std::thread::sleep(Duration::from_micros(200));
    }
}

/// An edit while `part` runs on a worker: the time from the edit to its first answer.
fn edit_during(setup: &Setup, part: Part) -> Vec<Duration> {
    let worker = Worker::start(Box::default());
    let mut id = 1;
    worker.request(id, setup.clone());
    worker.wait(id);
    let mut times = Vec::new();
    let mut heavier = false;
    while times.len() < nudges() {
        heavier = !heavier;
        let mut edited = setup.clone();
        if heavier {
            edited.vehicle.mass_kg += 1.0;
        }
        id += 1;
        worker.request(id, edited.clone());
        // The part has just begun (every part before it is in).
        if poll(&worker, id, |solving| solving.first() == Some(&part)).is_none() {
            continue;
        }
        std::thread::sleep(Duration::from_millis(10));
        id += 1;
        let start = Instant::now();
        edited.vehicle.mass_kg -= if heavier { 1.0 } else { -1.0 };
        worker.request(id, edited);
        if let Some(answered) = poll(&worker, id, |_| true) {
            times.push(answered - start);
        }
        worker.wait(id);
    }
    times
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let setups = [
        ("fs-ev (built-in)", setup::builtin(&[]).unwrap()),
        (
            "fs-combustion",
            setup::load(&root.join("setups/fs-combustion.toml"), &[]).unwrap(),
        ),
        (
            "audi-r8-ride",
            setup::load(&root.join("setups/audi-r8-ride.toml"), &[]).unwrap(),
        ),
    ];
    let mut rows = Vec::new();
    println!("cold solve (every analysis, a new Solver), 5 runs each:");
    for (name, file) in &setups {
        let mut cold: Vec<Duration> = (0..5)
            .map(|_| {
                let start = Instant::now();
                std::hint::black_box(Solver::default().solve(&file.setup));
                start.elapsed()
            })
            .collect();
        let [p50, _, max] = percentiles(&mut cold);
        println!(
            "  {name:<18} p50 {p50:6.2} ms  max {max:6.2} ms  budget {COLD_MS} ms: {}",
            verdict(max, COLD_MS)
        );
    }
    for (name, file) in &setups {
        let base_dir = file.base_dir();
        let mut solver = Solver::default();
        solver.solve(&file.setup);
        for field in fields() {
            if !matches!(field.kind, Kind::Real { .. } | Kind::OptionalReal { .. }) {
                continue;
            }
            let base = field.value(&file.setup);
            let Some(up) = field.nudged(&file.setup, 1.0, false) else {
                continue;
            };
            let mut setup = file.setup.clone();
            let (mut first, mut times, mut whole) = (Vec::new(), Vec::new(), Vec::new());
            let mut group_name = String::new();
            for i in 0..nudges() {
                let value = if i % 2 == 0 { up.clone() } else { base.clone() };
                let before = runs(&solver);
                let Some([wave, headline, all]) =
                    edit(&mut solver, &mut setup, &base_dir, field, value)
                else {
                    break;
                };
                if i == 0 {
                    group_name = group(&before, &runs(&solver));
                }
                first.push(wave);
                times.push(headline);
                whole.push(all);
            }
            if times.len() < nudges() {
                println!(
                    "  {name}: {} skipped: a nudge breaks a rule between keys",
                    field.key
                );
                // Back to a setup the analyses accept.
                solver.solve(&file.setup);
                continue;
            }
            rows.push(Row {
                setup: name,
                key: field.key,
                group: group_name,
                first,
                times,
                whole,
            });
        }
    }
    println!(
        "\nper field (ms; {} nudges; headline figures p50 p99 max, budget p99 {ONE_ANALYSIS_MS} ms for one analysis, {HEADLINE_MS} ms otherwise; the first wave (every screen but Lap) p99; every part p99, budget {ANYTHING_MS} ms):",
        nudges()
    );
    println!(
        "  {:<18} {:<44} {:>6} {:>6} {:>6}  {:<7} {:>6} {:>6}  group",
        "setup", "key", "p50", "p99", "max", "budget", "first", "whole"
    );
    for row in &mut rows {
        let [p50, p99, max] = percentiles(&mut row.times);
        let [_, first, _] = percentiles(&mut row.first);
        let [_, whole, _] = percentiles(&mut row.whole);
        let b = budget(&row.group);
        println!(
            "  {:<18} {:<44} {p50:6.2} {p99:6.2} {max:6.2}  {:<7} {first:6.2} {whole:6.2}  {}",
            row.setup,
            row.key,
            verdict(p99, b),
            row.group
        );
    }
    println!("\nper analysis group (every nudge of its fields, all setups):");
    println!(
        "  {:>6} {:>6} {:>6} {:>6}  {:<7} {:>6} {:>6}  {:<7} group",
        "fields", "p50", "p99", "max", "budget", "first", "whole", "50 ms"
    );
    let mut groups: Vec<String> = rows.iter().map(|r| r.group.clone()).collect();
    groups.sort();
    groups.dedup();
    let (mut all, mut all_first, mut all_whole) = (Vec::new(), Vec::new(), Vec::new());
    for g in &groups {
        let members: Vec<&Row> = rows.iter().filter(|r| &r.group == g).collect();
        let mut times: Vec<Duration> = members
            .iter()
            .flat_map(|r| r.times.iter().copied())
            .collect();
        let mut first: Vec<Duration> = members
            .iter()
            .flat_map(|r| r.first.iter().copied())
            .collect();
        let mut whole: Vec<Duration> = members
            .iter()
            .flat_map(|r| r.whole.iter().copied())
            .collect();
        all.extend(times.iter().copied());
        all_first.extend(first.iter().copied());
        all_whole.extend(whole.iter().copied());
        let [p50, p99, max] = percentiles(&mut times);
        let [_, first, _] = percentiles(&mut first);
        let [_, whole, _] = percentiles(&mut whole);
        println!(
            "  {:>6} {p50:6.2} {p99:6.2} {max:6.2}  {:<7} {first:6.2} {whole:6.2}  {:<7} {g}",
            members.len(),
            verdict(p99, budget(g)),
            verdict(whole, ANYTHING_MS)
        );
    }
    let [p50, p99, max] = percentiles(&mut all);
    let [_, first, _] = percentiles(&mut all_first);
    let [_, whole, _] = percentiles(&mut all_whole);
    println!(
        "  {:>6} {p50:6.2} {p99:6.2} {max:6.2}  {:<7} {first:6.2} {whole:6.2}  {:<7} every nudge",
        rows.len(),
        verdict(p99, HEADLINE_MS),
        verdict(whole, ANYTHING_MS)
    );
    println!(
        "\nan edit while a costly part runs on the worker (the mass nudged back 10 ms into it; {} edits), to its first answer, ms:",
        nudges()
    );
    for (name, file) in &setups {
        for part in [Part::AccelStudies, Part::EventsSensitivity] {
            let [p50, p99, max] = percentiles(&mut edit_during(&file.setup, part));
            println!(
                "  {name:<18} during the {:<22} p50 {p50:6.2} p99 {p99:6.2} max {max:6.2}",
                part.name()
            );
        }
    }
}
