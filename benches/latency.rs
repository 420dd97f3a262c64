//! `cargo bench --bench latency`: what a nudge costs in the workbench. For each shipped setup,
//! every numeric field is nudged by its step 30 times (`LATENCY_NUDGES`) on a warm `Solver`
//! (up, back, up, …, so the value stays by the setup's) on each screen that shows the field
//! (the Setup screen shows them all; it is timed with a baseline pinned too, whose line
//! compares scores), each edit done as the workbench does it: the rules
//! between keys, the files attached, the shown screen's analyses and parts in its default
//! view (its `Focus`), then the other screens' analyses, the laps and, after the field's
//! first screen, the rest of the second wave part by part as the worker solves it. Prints,
//! per field and per analysis group (the stages the edit re-runs), p50, p99 and the maximum
//! of the time to the shown screen's numbers (the slowest of the field's screens at each
//! nudge), against the budgets; the time to every screen's headline figures, the laps' among
//! them, and to every part (p99); the same per screen; and each setup's cold solve. A
//! percentile is by nearest rank (the ⌈q·n⌉-th smallest time): a field's p99 over its 30
//! nudges is its largest, a screen's or a group's over all its fields' nudges leaves out the
//! slowest 1 %. Budgets are reported, not asserted.
//!
//! Last, an edit made while a costly part runs on the workbench's worker (the acceleration
//! studies, the events sensitivity): the mass nudged, and nudged back once that part has run
//! for 10 ms; the time from the second nudge to its first answer, which the part's stop
//! between its re-solves keeps short.

use std::path::Path;
use std::time::{Duration, Instant};

use trackside::setup::fields::{Field, Kind, Value, fields};
use trackside::setup::{self, Setup, files, rules};
use trackside::solve::{Focus, Needs, Part, Results, Solver};
use trackside::tui::screens::registry;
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
        ("car", solver.car.runs),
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

/// What one edit took, from the key: until the shown screen's numbers, until every screen's
/// headline figures (the laps' among them), until every part (when they were solved).
struct Took {
    screen: Duration,
    headline: Duration,
    whole: Option<Duration>,
}

/// The edit as the workbench makes it on a screen that reads `focus`; the rest of the second
/// wave too when `whole`. `None` when the new value breaks a rule (the analyses then wait, so
/// there is nothing to time).
fn edit(
    solver: &mut Solver,
    setup: &mut Setup,
    base_dir: &Path,
    (field, value): (&Field, Value),
    focus: Focus,
    whole: bool,
) -> Option<Took> {
    let start = Instant::now();
    field.apply(setup, value);
    let broken = !rules::check(setup).is_empty() || !files::attach(setup, base_dir).is_empty();
    if broken {
        return None;
    }
    std::hint::black_box(solver.solve_focused(setup, focus));
    let screen = start.elapsed();
    let mut results = solver.solve_headline(setup);
    solver.solve_parts(&mut results, &[Part::Laps]);
    let headline = start.elapsed();
    let whole = whole.then(|| {
        while solver.solve_next(&mut results).is_some() {}
        start.elapsed()
    });
    std::hint::black_box(results);
    Some(Took {
        screen,
        headline,
        whole,
    })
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
    /// Per nudge: until the slowest of the field's screens had its numbers, until every
    /// screen's headline figures, until every part.
    screen: Vec<Duration>,
    headline: Vec<Duration>,
    whole: Vec<Duration>,
    /// Until each screen's numbers, by screen.
    screens: Vec<(&'static str, Vec<Duration>)>,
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
fn poll(worker: &Worker, id: u64, wanted: impl Fn(&Results) -> bool) -> Option<Instant> {
    loop {
        if let Some(answer) = worker.answer(id) {
            if wanted(&answer.results) {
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
    // The workbench opens on the Setup screen.
    let focus = registry()[0].focus(false);
    let mut id = 1;
    worker.request(id, setup.clone(), focus);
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
        worker.request(id, edited.clone(), focus);
        // The part has just begun (every part before it is in).
        let begun = |r: &Results| r.current == Needs::ALL && r.solving.first() == Some(&part);
        if poll(&worker, id, begun).is_none() {
            continue;
        }
        std::thread::sleep(Duration::from_millis(10));
        id += 1;
        let start = Instant::now();
        edited.vehicle.mass_kg -= if heavier { 1.0 } else { -1.0 };
        worker.request(id, edited, focus);
        if let Some(answered) = poll(&worker, id, |_| true) {
            times.push(answered - start);
        }
        worker.wait(id);
    }
    times
}

/// The Setup screen with a baseline pinned: its baseline line compares scores.
const SETUP_AGAINST: &str = "Setup, with a baseline";

/// The views `field` is edited on, each with what it reads: every screen that shows it, in
/// its default view, and the Setup screen with a baseline.
fn views(field: &Field) -> Vec<(&'static str, Focus)> {
    let screens = registry();
    let mut views: Vec<_> = screens
        .iter()
        .filter(|s| s.fields().shows(field.key))
        .map(|s| (s.title(), s.focus(false)))
        .collect();
    views.push((SETUP_AGAINST, screens[0].focus(true)));
    views
}

/// The field nudged `nudges()` times on each screen that shows it, in the screens' default
/// views; `None` when a nudge breaks a rule between keys.
fn nudge_field(
    solver: &mut Solver,
    file: &setup::SetupFile,
    (name, field): (&'static str, &'static Field),
    [up, base]: [Value; 2],
) -> Option<Row> {
    let screens = views(field);
    let base_dir = file.base_dir();
    let mut setup = file.setup.clone();
    // The field before may have been left a step up (an odd number of edits): the setup is
    // solved as it is first, untimed, so that every timed edit moves this field alone and its
    // group is the stages this field's edit re-runs.
    if files::attach(&mut setup, &base_dir).is_empty() {
        solver.solve(&setup);
    }
    let mut row = Row {
        setup: name,
        key: field.key,
        group: String::new(),
        screen: Vec::new(),
        headline: Vec::new(),
        whole: Vec::new(),
        screens: screens.iter().map(|(v, _)| (*v, Vec::new())).collect(),
    };
    let mut edits = 0;
    for _ in 0..nudges() {
        let mut slowest = Duration::ZERO;
        for (k, (_, focus)) in screens.iter().enumerate() {
            let value = if edits % 2 == 0 { &up } else { &base };
            edits += 1;
            let before = runs(solver);
            let first = k == 0;
            let took = edit(
                solver,
                &mut setup,
                &base_dir,
                (field, value.clone()),
                *focus,
                first,
            )?;
            if row.group.is_empty() {
                row.group = group(&before, &runs(solver));
            }
            slowest = slowest.max(took.screen);
            row.screens[k].1.push(took.screen);
            if let Some(whole) = took.whole {
                row.headline.push(took.headline);
                row.whole.push(whole);
            }
        }
        row.screen.push(slowest);
    }
    Some(row)
}

fn print_fields(rows: &mut [Row]) {
    println!(
        "\nper field (ms; {} nudges on each screen that shows it; the shown screen's numbers (the slowest screen) p50 p99 max, budget p99 {ONE_ANALYSIS_MS} ms for one analysis, {HEADLINE_MS} ms otherwise; every screen's headline figures p99; every part p99, budget {ANYTHING_MS} ms):",
        nudges()
    );
    println!(
        "  {:<18} {:<44} {:>6} {:>6} {:>6}  {:<7} {:>6} {:>6}  group",
        "setup", "key", "p50", "p99", "max", "budget", "all", "whole"
    );
    for row in rows {
        let [p50, p99, max] = percentiles(&mut row.screen);
        let [_, headline, _] = percentiles(&mut row.headline);
        let [_, whole, _] = percentiles(&mut row.whole);
        let b = budget(&row.group);
        println!(
            "  {:<18} {:<44} {p50:6.2} {p99:6.2} {max:6.2}  {:<7} {headline:6.2} {whole:6.2}  {}",
            row.setup,
            row.key,
            verdict(p99, b),
            row.group
        );
    }
}

/// Every sample of `pick` in `rows`, together.
fn pooled<'r>(rows: impl Iterator<Item = &'r Row>, pick: fn(&Row) -> &[Duration]) -> Vec<Duration> {
    rows.flat_map(|r| pick(r).iter().copied()).collect()
}

fn print_groups(rows: &[Row]) {
    println!("\nper analysis group (every nudge of its fields, all setups):");
    println!(
        "  {:>6} {:>6} {:>6} {:>6}  {:<7} {:>6} {:>6}  {:<7} group",
        "fields", "p50", "p99", "max", "budget", "all", "whole", "50 ms"
    );
    let mut groups: Vec<&str> = rows.iter().map(|r| r.group.as_str()).collect();
    groups.sort_unstable();
    groups.dedup();
    let line = |members: &[&Row], budget: f64, name: &str| {
        let [p50, p99, max] = percentiles(&mut pooled(members.iter().copied(), |r| &r.screen));
        let [_, all, _] = percentiles(&mut pooled(members.iter().copied(), |r| &r.headline));
        let [_, whole, _] = percentiles(&mut pooled(members.iter().copied(), |r| &r.whole));
        println!(
            "  {:>6} {p50:6.2} {p99:6.2} {max:6.2}  {:<7} {all:6.2} {whole:6.2}  {:<7} {name}",
            members.len(),
            verdict(p99, budget),
            verdict(whole, ANYTHING_MS)
        );
    };
    for g in groups {
        let members: Vec<&Row> = rows.iter().filter(|r| r.group == g).collect();
        line(&members, budget(g), g);
    }
    let all: Vec<&Row> = rows.iter().collect();
    line(&all, HEADLINE_MS, "every nudge");
}

fn print_screens(rows: &[Row]) {
    println!("\nper screen (every nudge of the fields it shows, all setups), to its numbers:");
    println!(
        "  {:>6} {:>6} {:>6} {:>6}  screen",
        "fields", "p50", "p99", "max"
    );
    let titles = registry().iter().map(|s| s.title()).collect::<Vec<_>>();
    for title in titles.into_iter().chain([SETUP_AGAINST]) {
        let mut times: Vec<Duration> = rows
            .iter()
            .flat_map(|r| r.screens.iter().filter(|(t, _)| *t == title))
            .flat_map(|(_, times)| times.iter().copied())
            .collect();
        if times.is_empty() {
            continue;
        }
        let fields = rows
            .iter()
            .filter(|r| r.screens.iter().any(|(t, _)| *t == title))
            .count();
        let [p50, p99, max] = percentiles(&mut times);
        println!("  {fields:>6} {p50:6.2} {p99:6.2} {max:6.2}  {title}");
    }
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
            match nudge_field(&mut solver, file, (name, field), [up, base]) {
                Some(row) => rows.push(row),
                None => {
                    println!(
                        "  {name}: {} skipped: a nudge breaks a rule between keys",
                        field.key
                    );
                    // Back to a setup the analyses accept.
                    solver.solve(&file.setup);
                }
            }
        }
    }
    print_fields(&mut rows);
    print_groups(&rows);
    print_screens(&rows);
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
