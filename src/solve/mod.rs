//! `Results = solve(&Setup)`: every analysis, each a stage cached on the part of the setup it
//! reads, in two waves.
//!
//! The first wave has every screen's headline figures but the Lap screen's: the derived
//! quantities; the axle tyres (matched, cheap), which acceleration and handling read; then side
//! by side ([`fork`]) the acceleration run, ride, handling without its tangent-speed
//! simulations and its roll-stiffness study, the limits of the quasi-steady car, the steady
//! tyre comparison and the transient tyre's step responses; last the Tyres analysis put
//! together from its stages' outputs, and the event scores (without the laps, until they land;
//! with them when they are kept). The second wave ([`second`]) has the laps first (the lap
//! envelope, the autocross and endurance laps and the events scored with them: the Lap
//! screen's figures), then the costly views one screen shows: the acceleration studies, the
//! tangent-speed simulations, the cleat runs and the events' sensitivity table.
//! [`Solver::solve`] runs both; [`Solver::solve_headline`] the first, whose [`Results`] list
//! the parts still to solve ([`Results::solving`]), and [`Solver::solve_next`] solves them one
//! by one (the workbench's worker, which shows each as it lands).
//!
//! A stage whose inputs did not change is not re-run. An analysis joins by adding its inputs
//! type (a plain copy of the setup values it reads), a [`Cached`] slot in [`Solver`] and a
//! field in [`Results`]. Results are shared through `Arc`, so a worker thread can hand them to
//! the screens unchanged. There is no clock in here: the same setup gives the same results.

mod cached;
mod fork;
mod needs;
mod second;
#[cfg(test)]
mod tests;

use std::sync::Arc;

pub use cached::Cached;
use cached::Same;
use fork::fork;
pub use needs::{Analysis, Focus, Needs};
pub use second::Part;
use second::SecondWave;

use crate::accel::{Accel, AccelStudies, StudyInputs};
use crate::car::envelope::WheelEnvelope;
use crate::car::skidpad::Skidpad;
use crate::car::trim::{EnvelopeInputs, axle_envelopes};
use crate::car::{Car, CarInputs, Limits};
use crate::derived::Derived;
use crate::events::{
    EventTimes, Events, EventsSensitivity, EventsSettings, SensitivityInputs, SensitivityRuns,
};
use crate::handling::tangent::TangentSpeed;
use crate::handling::{Handling, HandlingInputs, RollStudy};
use crate::lap::{GgvTable, LapInputs, Laps};
use crate::ride::search::DamperSearch;
use crate::ride::travel_road::{TravelRoad, TravelRoadInputs};
use crate::ride::{Ride, RideInputs};
use crate::setup::Setup;
use crate::table::Table;
use crate::tyre::analysis::TyreAnalysis;
use crate::tyre::axle::{AxleSet, TyreInputs};
use crate::tyre::cleat_runs::{CleatInputs, CleatRuns};
use crate::tyre::comparison::SteadyTyres;
use crate::tyre::responses::{StepResponses, TransientInputs};

/// One solve's output. `generation` counts solves, so a screen can tell a current result
/// from a stale one. After the first wave alone ([`Solver::solve_headline`]) the parts in
/// `solving` are still to come: the laps say they are being solved (and the events are
/// scored without them), `accel_studies` and `events_sensitivity` are `None`, the handling
/// cars carry the tangent-speed formula only and the rings no cleat run.
#[derive(Debug, Clone)]
pub struct Results {
    pub generation: u64,
    pub derived: Arc<Derived>,
    pub tyres: Arc<TyreAnalysis>,
    pub accel: Arc<Accel>,
    pub accel_studies: Option<Arc<AccelStudies>>,
    pub ride: Arc<Ride>,
    pub handling: Arc<Handling>,
    pub handling_roll: Arc<RollStudy>,
    pub limits: Arc<Limits>,
    pub laps: Arc<Laps>,
    pub events: Arc<Events>,
    pub events_sensitivity: Option<Arc<EventsSensitivity>>,
    /// The second-wave parts still being solved, in the order they will be.
    pub solving: Vec<Part>,
    /// The first-wave analyses solved for this setup; the others hold the last setup's they
    /// ran for (a solve of some: [`Solver::solve_focused`], [`Solver::solve_needed`]).
    pub current: Needs,
}

impl Results {
    /// Every table, in report and export order (a part still being solved has none yet).
    pub fn tables(&self) -> Vec<&Table> {
        let mut tables = vec![&self.derived.table];
        tables.extend(self.tyres.tables.iter().map(|t| &**t));
        tables.extend(self.accel.tables.iter());
        tables.extend(self.accel_studies.iter().flat_map(|s| s.tables.iter()));
        tables.extend(self.ride.tables.iter());
        tables.extend(self.handling.tables.iter());
        tables.push(&self.handling_roll.table);
        tables.extend(self.limits.tables.iter());
        tables.extend(self.laps.tables.iter());
        tables.extend(self.events.tables.iter());
        tables.extend(self.events_sensitivity.iter().flat_map(|s| s.tables.iter()));
        tables
    }

    /// `part` is still being solved.
    pub fn is_solving(&self, part: Part) -> bool {
        self.solving.contains(&part)
    }

    /// Every analysis and every part is solved for this setup.
    pub fn is_whole(&self) -> bool {
        self.current == Needs::ALL && self.solving.is_empty()
    }
}

/// What the Tyres analysis is put together from: its stages' outputs, by identity (the cleat
/// runs once the second wave has them).
#[derive(Debug, Clone, PartialEq)]
pub struct TyreParts {
    axles: Same<AxleSet>,
    steady: Same<SteadyTyres>,
    steps: Same<StepResponses>,
    cleats: Option<Same<CleatRuns>>,
    speed_mps: f64,
}

/// The skidpad run of the car (by identity) on a circle.
#[derive(Debug, Clone, PartialEq)]
pub struct SkidpadParts {
    car: Same<Car>,
    radius_m: f64,
}

/// What the limits are put together from: the car and its skidpad run (by identity), and the
/// circle's radius.
#[derive(Debug, Clone, PartialEq)]
pub struct LimitsParts {
    car: Same<Car>,
    skidpad: Same<Result<Skidpad, String>>,
    radius_m: f64,
}

impl SkidpadParts {
    fn of(car: &Arc<Car>, radius_m: f64) -> SkidpadParts {
        SkidpadParts {
            car: Same(Arc::clone(car)),
            radius_m,
        }
    }

    /// The limits on this car with its skidpad run `skidpad`.
    fn with(&self, skidpad: &Arc<Result<Skidpad, String>>) -> LimitsParts {
        LimitsParts {
            car: self.car.clone(),
            skidpad: Same(Arc::clone(skidpad)),
            radius_m: self.radius_m,
        }
    }
}

/// What the laps are solved from: the car, its envelope (by identity) and the tracks and lap
/// settings.
#[derive(Debug, Clone, PartialEq)]
pub struct LapParts {
    car: Same<Car>,
    table: Same<Result<GgvTable, String>>,
    inputs: LapInputs,
}

impl LapParts {
    fn of(car: &Arc<Car>, table: Arc<Result<GgvTable, String>>, inputs: &LapInputs) -> LapParts {
        LapParts {
            car: Same(Arc::clone(car)),
            table: Same(table),
            inputs: inputs.clone(),
        }
    }
}

/// What the events are scored from: the analyses that time them (by identity) and the
/// `[events]` settings.
#[derive(Debug, Clone, PartialEq)]
pub struct EventParts {
    accel: Same<Accel>,
    skidpad: Same<Result<Skidpad, String>>,
    laps: Same<Laps>,
    settings: EventsSettings,
}

/// What the sensitivity table is scored from: its re-solves and the setup's events, by
/// identity.
#[derive(Debug, Clone, PartialEq)]
pub struct SensitivityParts {
    runs: Same<SensitivityRuns>,
    events: Same<Events>,
}

/// The handling analysis whole: the first wave's, with its tangent-speed simulations.
#[derive(Debug, Clone, PartialEq)]
pub struct HandlingParts {
    handling: Same<Handling>,
    tangent: Same<Vec<TangentSpeed>>,
}

/// What the laps and the events with them are solved from: the car and its skidpad run, the
/// tracks and lap settings, the acceleration run and the `[events]` settings.
#[derive(Debug, Clone)]
pub struct LapsWave {
    car: Arc<Car>,
    skidpad: Arc<Result<Skidpad, String>>,
    inputs: LapInputs,
    accel: Arc<Accel>,
    settings: EventsSettings,
}

/// The events scored from the analyses that time them, `laps` among them; when not `wanted`,
/// the last scores kept ([`Cached::get_if`]).
fn score_events(
    cache: &mut Cached<EventParts, Events>,
    w: &LapsWave,
    laps: &Arc<Laps>,
    wanted: bool,
) -> Arc<Events> {
    let parts = EventParts {
        accel: Same(Arc::clone(&w.accel)),
        skidpad: Same(Arc::clone(&w.skidpad)),
        laps: Same(Arc::clone(laps)),
        settings: w.settings.clone(),
    };
    cache.get_if(wanted, parts, |p| {
        let times = EventTimes::of(
            p.accel.0.splits.t_75m_event_s,
            &p.skidpad.0,
            &p.laps.0,
            &p.settings.source(),
        );
        Events::of(times, &p.settings)
    })
}

/// Solves setups one after another, re-running only what changed. A clone shares the outputs
/// kept (a sweep's threads each start from the base setup's solve).
#[derive(Debug, Default, Clone)]
pub struct Solver {
    generation: u64,
    /// What the second wave of the last solve reads, with that solve's generation.
    second: Option<(u64, SecondWave)>,
    pub derived: Cached<Setup, Derived>,
    pub axle_tyres: Cached<TyreInputs, AxleSet>,
    pub tyre_steady: Cached<AxleSet, SteadyTyres>,
    pub tyre_steps: Cached<TransientInputs, StepResponses>,
    pub tyre_cleat: Cached<CleatInputs, CleatRuns>,
    pub tyres: Cached<TyreParts, TyreAnalysis>,
    pub accel: Cached<crate::accel::AccelInputs, Accel>,
    pub accel_studies: Cached<StudyInputs, AccelStudies>,
    pub travel_road: Cached<Option<TravelRoadInputs>, Option<TravelRoad>>,
    pub ride_search: Cached<RideInputs, Result<DamperSearch, String>>,
    pub ride: Cached<RideInputs, Ride>,
    pub handling: Cached<HandlingInputs, Handling>,
    pub tangent_speeds: Cached<HandlingInputs, Vec<TangentSpeed>>,
    pub handling_whole: Cached<HandlingParts, Handling>,
    pub handling_roll: Cached<HandlingInputs, RollStudy>,
    pub wheel_envelopes: Cached<EnvelopeInputs, [WheelEnvelope; 2]>,
    pub car: Cached<CarInputs, Car>,
    pub skidpad: Cached<SkidpadParts, Result<Skidpad, String>>,
    pub limits: Cached<LimitsParts, Limits>,
    pub lap_envelope: Cached<Same<Car>, Result<GgvTable, String>>,
    pub laps: Cached<LapParts, Laps>,
    pub events: Cached<EventParts, Events>,
    pub sensitivity_runs: Cached<SensitivityInputs, SensitivityRuns>,
    pub events_sensitivity: Cached<SensitivityParts, EventsSensitivity>,
}

impl Solver {
    /// Both waves: every analysis of `setup` (what `report`, `export` and `compare` write).
    pub fn solve(&mut self, setup: &Setup) -> Results {
        let mut results = self.solve_headline(setup);
        self.solve_rest(&mut results);
        results
    }

    /// The first wave: every screen's headline figures but the laps', with the second-wave
    /// parts whose stages are current; the others are listed in [`Results::solving`], for
    /// [`Solver::solve_next`], [`Solver::solve_parts`] or [`Solver::solve_rest`].
    pub fn solve_headline(&mut self, setup: &Setup) -> Results {
        self.solve_needed(setup, Needs::ALL)
    }

    /// What one screen shows first: the first wave of the analyses `focus` names, then its
    /// parts; the other analyses keep the output of the last setup they ran for
    /// ([`Results::current`] says which are this setup's) until [`Solver::solve_headline`]
    /// solves them, which re-runs nothing this solved.
    pub fn solve_focused(&mut self, setup: &Setup, focus: Focus) -> Results {
        let laps_too = Part::Laps.needed_by(focus.parts);
        let mut results = self.solve_first_wave(setup, focus.needs, laps_too);
        self.solve_parts(&mut results, focus.parts);
        results
    }

    /// The first wave with only the analyses `needs` names made current: the others keep
    /// the output of the last setup they ran for (a sweep reads none of them).
    pub fn solve_needed(&mut self, setup: &Setup, needs: Needs) -> Results {
        self.solve_first_wave(setup, needs, false)
    }

    /// [`Solver::solve_needed`], with the laps too when `laps_too` (and the car is needed):
    /// they are then run on the car's thread as soon as it is built, beside the analyses
    /// the events wait for, and the first wave's events are scored with them.
    fn solve_first_wave(&mut self, setup: &Setup, needs: Needs, laps_too: bool) -> Results {
        let needs = needs.with_car();
        self.generation += 1;
        // Derived quantities read most of the setup and cost microseconds: keyed on all of it.
        let derived = self.derived.get(setup.clone(), Derived::new);
        let axles = self.axle_tyres.get(TyreInputs::of(setup), AxleSet::of);
        let chosen = axles.chosen();
        let study = StudyInputs::of(setup, chosen.clone());
        let car_inputs = CarInputs::with_tyres(setup, chosen.clone());
        let handling_inputs = HandlingInputs::with_car(setup, chosen, &car_inputs);
        let ride_inputs = RideInputs::of(setup);
        let lap_inputs = LapInputs::of(setup);
        let transient = TransientInputs::of(setup, &axles);
        // The car (its wheel envelopes, its skidpad run) is the limits', the laps' and the
        // events'.
        let car_wanted = needs.has(Analysis::Car);
        let laps_on_car_thread = laps_too && car_wanted;
        let runs = (
            self.accel.would_run(needs.has(Analysis::Accel), &study.run),
            self.ride.would_run(needs.has(Analysis::Ride), &ride_inputs),
            self.handling
                .would_run(needs.has(Analysis::Handling), &handling_inputs),
            self.tyre_steady
                .would_run(needs.has(Analysis::Tyres), &axles),
            // The laps, when asked, run on the car's thread whether or not the car is current.
            self.car_would_run(car_wanted, needs.has(Analysis::Limits), &car_inputs)
                || laps_on_car_thread,
            self.handling_roll
                .would_run(needs.has(Analysis::Handling), &handling_inputs),
            self.tyre_steps
                .would_run(needs.has(Analysis::Tyres), &transient),
        );
        let (accel, ride, (handling, handling_roll), (car, skidpad, limits), steady, steps) =
            std::thread::scope(|s| {
                let accel = fork(s, runs.0, || {
                    self.accel
                        .get_if(needs.has(Analysis::Accel), study.run.clone(), Accel::of)
                });
                let ride = fork(s, runs.1, || {
                    // The damper search outlasts the dampers' edits, its travel road the springs'
                    // and masses' too: each a stage of its own, asked for when what reads it runs.
                    let (search, road) = (&mut self.ride_search, &mut self.travel_road);
                    self.ride
                        .get_if(needs.has(Analysis::Ride), ride_inputs, |i| {
                            let search = search.get(i.without_dampers(), |key| {
                                let road = road.get(TravelRoadInputs::of(key), |r| {
                                    r.as_ref().map(TravelRoad::of)
                                });
                                DamperSearch::of(key, (*road).as_ref())
                            });
                            Ride::with_search(i, &search)
                        })
                });
                let roll_inputs = handling_inputs.clone();
                let roll = fork(s, runs.5, || {
                    self.handling_roll.get_if(
                        needs.has(Analysis::Handling),
                        roll_inputs,
                        RollStudy::of,
                    )
                });
                let handling = fork(s, runs.2, || {
                    self.handling.get_if(
                        needs.has(Analysis::Handling),
                        handling_inputs.clone(),
                        Handling::without_tangent,
                    )
                });
                let limits = fork(s, runs.4, || {
                    // The wheel envelopes outlast most edits of the car (the CG, the springs).
                    let envelopes = self.wheel_envelopes.get_if(
                        car_wanted,
                        EnvelopeInputs::of(&car_inputs),
                        axle_envelopes,
                    );
                    let radius_m = car_inputs.skidpad_radius_m;
                    let car = self.car.get_if(car_wanted, car_inputs, |i| {
                        Car::with_envelopes(i, (*envelopes).clone())
                    });
                    let at = SkidpadParts::of(&car, radius_m);
                    let skidpad = self.skidpad.get_if(car_wanted, at.clone(), |p| {
                        Skidpad::of(&p.car.0, p.radius_m)
                    });
                    let parts = at.with(&skidpad);
                    let limits = self.limits.get_if(needs.has(Analysis::Limits), parts, |p| {
                        Limits::with_skidpad((*p.car.0).clone(), (*p.skidpad.0).clone(), p.radius_m)
                    });
                    if laps_on_car_thread {
                        second::solve_laps(
                            &mut self.lap_envelope,
                            &mut self.laps,
                            &car,
                            &lap_inputs,
                        );
                    }
                    (car, skidpad, limits)
                });
                let steady = fork(s, runs.3, || {
                    self.tyre_steady.get_if(
                        needs.has(Analysis::Tyres),
                        (*axles).clone(),
                        SteadyTyres::of,
                    )
                });
                let steps = fork(s, runs.6, || {
                    self.tyre_steps.get_if(
                        needs.has(Analysis::Tyres),
                        transient.clone(),
                        StepResponses::of,
                    )
                });
                (
                    accel.join(),
                    ride.join(),
                    (handling.join(), roll.join()),
                    limits.join(),
                    steady.join(),
                    steps.join(),
                )
            });
        let laps = LapsWave {
            car,
            skidpad,
            inputs: lap_inputs,
            accel: Arc::clone(&accel),
            settings: EventsSettings::of(setup),
        };
        // The laps are the second wave's first part; until they land, the events are scored
        // without them (the Lap screen says they are being solved).
        let laps_now = second::current_laps(&self.lap_envelope, &self.laps, &laps)
            .unwrap_or_else(|| Arc::new(Laps::solving()));
        let events = score_events(
            &mut self.events,
            &laps,
            &laps_now,
            needs.has(Analysis::Events),
        );
        let second = SecondWave {
            study,
            handling_inputs,
            handling: Arc::clone(&handling),
            cleat: CleatInputs::of(transient.clone(), &steps),
            axles,
            steady,
            steps,
            speed_mps: transient.speed_mps,
            sensitivity: SensitivityInputs::of(setup),
            laps,
        };
        let mut results = Results {
            generation: self.generation,
            derived,
            tyres: second::first_tyres(
                &mut self.tyres,
                &self.tyre_cleat,
                &second,
                needs.has(Analysis::Tyres),
            ),
            accel,
            accel_studies: None,
            ride,
            handling,
            handling_roll,
            limits,
            laps: laps_now,
            events,
            events_sensitivity: None,
            solving: Part::ALL.to_vec(),
            current: needs,
        };
        // A solve of some analyses takes only the parts it asks for (`solve_parts`): a part
        // current on analyses it left as they were would land the events scored again.
        if needs == Needs::ALL {
            self.take_current(&mut results, &second);
        }
        self.second = Some((self.generation, second));
        results
    }

    /// Whether the car's stages (the car, its skidpad run, the limits on them) would run for
    /// `inputs`, the car's when `car_wanted` and the limits' when `limits_wanted`.
    fn car_would_run(&self, car_wanted: bool, limits_wanted: bool, inputs: &CarInputs) -> bool {
        let Some(car) = self.car.current(inputs) else {
            return self.car.would_run(car_wanted, inputs);
        };
        let at = SkidpadParts::of(&car, inputs.skidpad_radius_m);
        let Some(skidpad) = self.skidpad.current(&at) else {
            return self.skidpad.would_run(car_wanted, &at);
        };
        self.limits.would_run(limits_wanted, &at.with(&skidpad))
    }
}

/// One solve from scratch.
pub fn solve(setup: &Setup) -> Results {
    Solver::default().solve(setup)
}
