//! The second wave of a solve: the laps (the Lap screen's figures) and the costly views that
//! one screen shows, each a part made of stages cached on what they read.
//! [`Solver::solve_rest`] runs the missing parts side by side (the sensitivity table scored
//! once the laps are in); [`Solver::solve_next`] one at a time, the laps first and then the
//! cheapest, so that the workbench can show each as it lands and drop the rest when a newer
//! edit comes.

use std::sync::Arc;

use super::cached::{Cached, Same};
use super::fork::fork;
use super::needs::{Analysis, Needs};
use super::{
    EventParts, HandlingParts, LapParts, LapsWave, Results, SensitivityParts, Solver, TyreParts,
    score_events,
};
use crate::accel::{AccelStudies, StudyInputs};
use crate::car::Car;
use crate::events::{Events, EventsSensitivity, SensitivityInputs, SensitivityRuns};
use crate::handling::tangent::TangentSpeed;
use crate::handling::{Handling, HandlingInputs};
use crate::lap::{GgvTable, LapInputs, Laps};
use crate::stop::{Stop, never};
use crate::tyre::analysis::TyreAnalysis;
use crate::tyre::axle::AxleSet;
use crate::tyre::cleat_runs::{CleatInputs, CleatRuns};
use crate::tyre::comparison::SteadyTyres;
use crate::tyre::responses::StepResponses;

/// A view of the second wave.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// The lap envelope, the autocross and endurance laps and the events scored with them
    /// (the Lap screen).
    Laps,
    /// The handling cars' tangent-speed simulations (the Handling screen's tangent table).
    TangentSpeeds,
    /// The transient tyre's cleat runs and the `tyre_cleat` table (the Tyres screen's cleat
    /// view).
    CleatRuns,
    /// The acceleration CG study, sensitivity table and slip study.
    AccelStudies,
    /// The events' sensitivity table: a whole re-solve per parameter.
    EventsSensitivity,
}

impl Part {
    /// Every part, the laps first (a screen's headline figures, and the events the
    /// sensitivity table compares against), then cheapest first: the order
    /// [`Solver::solve_next`] takes them in.
    pub const ALL: [Part; 5] = [
        Part::Laps,
        Part::TangentSpeeds,
        Part::CleatRuns,
        Part::AccelStudies,
        Part::EventsSensitivity,
    ];

    /// What a screen or the status line calls the part.
    pub fn name(self) -> &'static str {
        match self {
            Part::Laps => "laps",
            Part::TangentSpeeds => "tangent speeds",
            Part::CleatRuns => "cleat runs",
            Part::AccelStudies => "acceleration studies",
            Part::EventsSensitivity => "events sensitivity",
        }
    }

    /// The first-wave analyses the part is solved from: a focused solve makes them current
    /// before it solves the part.
    pub const fn needs(self) -> Needs {
        match self {
            // The laps drive the car; the events they are scored in also time its skidpad
            // run and the acceleration run; the sensitivity table compares against them.
            Part::Laps | Part::EventsSensitivity => {
                Needs::of(&[Analysis::Accel, Analysis::Car, Analysis::Events])
            }
            Part::TangentSpeeds => Needs::of(&[Analysis::Handling]),
            Part::CleatRuns => Needs::of(&[Analysis::Tyres]),
            // Their inputs are the setup's own values and the axle tyres.
            Part::AccelStudies => Needs::of(&[]),
        }
    }

    /// The part is among `parts` or solved for one of them (the laps for the events
    /// sensitivity, which compares against the events scored with them).
    pub fn needed_by(self, parts: &[Part]) -> bool {
        parts.contains(&self) || self == Part::Laps && parts.contains(&Part::EventsSensitivity)
    }

    /// The report sections whose headline figures this part writes: until it comes, the
    /// first wave's are placeholders (the events scored without their laps).
    pub fn headline_sections(self) -> &'static [&'static str] {
        match self {
            Part::Laps => &["lap", "events"],
            _ => &[],
        }
    }
}

/// What the second wave reads: its stages' inputs and the first wave's outputs it builds on.
#[derive(Debug, Clone)]
pub struct SecondWave {
    pub(super) study: StudyInputs,
    pub(super) handling_inputs: HandlingInputs,
    /// The handling analysis the tangent speeds complete.
    pub(super) handling: Arc<Handling>,
    pub(super) cleat: CleatInputs,
    /// The Tyres analysis's other stages and its transient speed.
    pub(super) axles: Arc<AxleSet>,
    pub(super) steady: Arc<SteadyTyres>,
    pub(super) steps: Arc<StepResponses>,
    pub(super) speed_mps: f64,
    pub(super) sensitivity: SensitivityInputs,
    pub(super) laps: LapsWave,
}

/// A part's output, to be put into the results.
enum Landed {
    /// The laps and the events scored with them.
    Laps(Arc<Laps>, Arc<Events>),
    TangentSpeeds(Arc<Handling>),
    CleatRuns(Arc<TyreAnalysis>),
    AccelStudies(Arc<AccelStudies>),
    EventsSensitivity(Arc<EventsSensitivity>),
}

impl Results {
    fn land(&mut self, landed: Landed) {
        let part = match landed {
            Landed::Laps(laps, events) => {
                self.laps = laps;
                self.events = events;
                Part::Laps
            }
            Landed::TangentSpeeds(handling) => {
                self.handling = handling;
                Part::TangentSpeeds
            }
            Landed::CleatRuns(tyres) => {
                self.tyres = tyres;
                Part::CleatRuns
            }
            Landed::AccelStudies(studies) => {
                self.accel_studies = Some(studies);
                Part::AccelStudies
            }
            Landed::EventsSensitivity(table) => {
                self.events_sensitivity = Some(table);
                Part::EventsSensitivity
            }
        };
        self.solving.retain(|p| *p != part);
    }
}

/// The cache slots of the second wave, borrowed apart so that parts run side by side.
struct Slots<'a> {
    lap_envelope: &'a mut Cached<Same<Car>, Result<GgvTable, String>>,
    laps: &'a mut Cached<LapParts, Laps>,
    events: &'a mut Cached<EventParts, Events>,
    accel_studies: &'a mut Cached<StudyInputs, AccelStudies>,
    tangent_speeds: &'a mut Cached<HandlingInputs, Vec<TangentSpeed>>,
    handling_whole: &'a mut Cached<HandlingParts, Handling>,
    tyre_cleat: &'a mut Cached<CleatInputs, CleatRuns>,
    tyres: &'a mut Cached<TyreParts, TyreAnalysis>,
    sensitivity_runs: &'a mut Cached<SensitivityInputs, SensitivityRuns>,
    events_sensitivity: &'a mut Cached<SensitivityParts, EventsSensitivity>,
}

impl Solver {
    fn slots(&mut self) -> (Slots<'_>, Option<&(u64, SecondWave)>) {
        let slots = Slots {
            lap_envelope: &mut self.lap_envelope,
            laps: &mut self.laps,
            events: &mut self.events,
            accel_studies: &mut self.accel_studies,
            tangent_speeds: &mut self.tangent_speeds,
            handling_whole: &mut self.handling_whole,
            tyre_cleat: &mut self.tyre_cleat,
            tyres: &mut self.tyres,
            sensitivity_runs: &mut self.sensitivity_runs,
            events_sensitivity: &mut self.events_sensitivity,
        };
        (slots, self.second.as_ref())
    }

    /// Puts into `results` the parts whose stages are current (nothing to run: an edit that
    /// does not touch them), leaving the others in [`Results::solving`].
    pub(super) fn take_current(&mut self, results: &mut Results, second: &SecondWave) {
        let mut slots = self.slots().0;
        for part in Part::ALL {
            // The sensitivity table compares against the setup's events, which need the laps.
            if part == Part::EventsSensitivity && results.is_solving(Part::Laps) {
                continue;
            }
            let events = Arc::clone(&results.events);
            if let Some(landed) = slots.current(part, second, &events) {
                results.land(landed);
            }
        }
    }

    /// Solves every part `results` is still waiting for, side by side; nothing when
    /// `results` are not this solver's last.
    pub fn solve_rest(&mut self, results: &mut Results) {
        let generation = results.generation;
        let (mut slots, Some((last, second))) = self.slots() else {
            return;
        };
        if *last != generation {
            return;
        }
        let Slots {
            lap_envelope,
            laps,
            events: event_scores,
            accel_studies,
            tangent_speeds,
            handling_whole,
            tyre_cleat,
            tyres,
            sensitivity_runs,
            events_sensitivity,
        } = &mut slots;
        let wanted = |part| results.is_solving(part);
        // The sensitivity's re-solves do not read the laps: they start with the rest, and only
        // their table, scored against the setup's events, waits for the laps.
        let (landed, runs): (Vec<Landed>, _) = std::thread::scope(|s| {
            let lapped = wanted(Part::Laps).then(|| {
                fork(s, true, || {
                    laps_part(lap_envelope, laps, event_scores, &second.laps)
                })
            });
            let tangent = wanted(Part::TangentSpeeds).then(|| {
                fork(s, true, || {
                    tangent_part(tangent_speeds, handling_whole, second)
                })
            });
            let cleats = wanted(Part::CleatRuns)
                .then(|| fork(s, true, || cleat_part(tyre_cleat, tyres, second)));
            let studies = wanted(Part::AccelStudies).then(|| {
                fork(s, true, || {
                    Landed::AccelStudies(accel_studies.get(second.study.clone(), AccelStudies::of))
                })
            });
            let runs = wanted(Part::EventsSensitivity).then(|| {
                fork(s, true, || {
                    sensitivity_runs.get(second.sensitivity.clone(), SensitivityRuns::of)
                })
            });
            let landed = [
                lapped.map(|f| f.join()),
                tangent.map(|f| f.join()),
                cleats.map(|f| f.join()),
                studies.map(|f| f.join()),
            ]
            .into_iter()
            .flatten()
            .collect();
            (landed, runs.map(|f| f.join()))
        });
        for l in landed {
            results.land(l);
        }
        if let Some(runs) = runs {
            let events = Arc::clone(&results.events);
            results.land(sensitivity_table(events_sensitivity, runs, events));
        }
    }

    /// Solves the first part `results` is still waiting for and puts it in; the part, or
    /// `None` when nothing is left (or `results` are not this solver's last: a newer solve
    /// has superseded them).
    pub fn solve_next(&mut self, results: &mut Results) -> Option<Part> {
        self.solve_next_until(results, &never)
    }

    /// [`Solver::solve_next`], given up when `stop` says so during the part's re-solves
    /// (the events sensitivity, the acceleration studies): then `None`, the part still in
    /// [`Results::solving`] and nothing of it kept.
    pub fn solve_next_until(&mut self, results: &mut Results, stop: Stop) -> Option<Part> {
        let part = *results.solving.first()?;
        self.solve_part(results, part, stop).then_some(part)
    }

    /// Solves the `parts` of the second wave `results` are still waiting for, one after
    /// another in [`Part::ALL`]'s order, and the laps before the events sensitivity (which
    /// compares against the events scored with them); the others stay to be solved.
    pub fn solve_parts(&mut self, results: &mut Results, parts: &[Part]) {
        let asked = |p: Part| p.needed_by(parts);
        for part in Part::ALL.into_iter().filter(|p| asked(*p)) {
            if results.is_solving(part) && !self.solve_part(results, part, &never) {
                return;
            }
        }
    }

    /// Solves `part` into `results`; false when `results` are not this solver's last or
    /// `stop` said stop.
    fn solve_part(&mut self, results: &mut Results, part: Part, stop: Stop) -> bool {
        let generation = results.generation;
        let (mut slots, Some((last, second))) = self.slots() else {
            return false;
        };
        if *last != generation {
            return false;
        }
        let events = Arc::clone(&results.events);
        let Some(landed) = slots.solve(part, second, &events, stop) else {
            return false;
        };
        results.land(landed);
        true
    }
}

impl Slots<'_> {
    /// `part` from its stages' kept outputs, when they are current.
    fn current(&mut self, part: Part, w: &SecondWave, events: &Arc<Events>) -> Option<Landed> {
        let current = match part {
            Part::Laps => current_laps(self.lap_envelope, self.laps, &w.laps).is_some(),
            Part::TangentSpeeds => self.tangent_speeds.current(&w.handling_inputs).is_some(),
            Part::CleatRuns => self.tyre_cleat.current(&w.cleat).is_some(),
            Part::AccelStudies => self.accel_studies.current(&w.study).is_some(),
            Part::EventsSensitivity => self.sensitivity_runs.current(&w.sensitivity).is_some(),
        };
        // Current stages answer at once (and what puts them together is cached too).
        if current {
            self.solve(part, w, events, &never)
        } else {
            None
        }
    }

    /// `part` solved, or `None` when `stop` stopped its re-solves; the events sensitivity
    /// compares against the setup's `events`.
    fn solve(
        &mut self,
        part: Part,
        w: &SecondWave,
        events: &Arc<Events>,
        stop: Stop,
    ) -> Option<Landed> {
        Some(match part {
            Part::Laps => laps_part(self.lap_envelope, self.laps, self.events, &w.laps),
            Part::TangentSpeeds => tangent_part(self.tangent_speeds, self.handling_whole, w),
            Part::CleatRuns => cleat_part(self.tyre_cleat, self.tyres, w),
            Part::AccelStudies => Landed::AccelStudies(
                self.accel_studies
                    .try_get(w.study.clone(), |i| AccelStudies::unless_stopped(i, stop))?,
            ),
            Part::EventsSensitivity => {
                let runs = self.sensitivity_runs.try_get(w.sensitivity.clone(), |i| {
                    SensitivityRuns::unless_stopped(i, stop)
                })?;
                sensitivity_table(self.events_sensitivity, runs, Arc::clone(events))
            }
        })
    }
}

fn tangent_part(
    speeds: &mut Cached<HandlingInputs, Vec<TangentSpeed>>,
    whole: &mut Cached<HandlingParts, Handling>,
    w: &SecondWave,
) -> Landed {
    let tangent = speeds.get(w.handling_inputs.clone(), |i| w.handling.tangent_speeds(i));
    let parts = HandlingParts {
        handling: Same(Arc::clone(&w.handling)),
        tangent: Same(tangent),
    };
    Landed::TangentSpeeds(whole.get(parts, |p| p.handling.0.with_tangent(&p.tangent.0)))
}

fn cleat_part(
    cleat: &mut Cached<CleatInputs, CleatRuns>,
    tyres: &mut Cached<TyreParts, TyreAnalysis>,
    w: &SecondWave,
) -> Landed {
    let runs = cleat.get(w.cleat.clone(), CleatRuns::of);
    Landed::CleatRuns(assemble_tyres(tyres, w, Some(runs), true))
}

/// The laps of `w` when the lap envelope and the laps are kept.
pub(super) fn current_laps(
    envelope: &Cached<Same<Car>, Result<GgvTable, String>>,
    laps: &Cached<LapParts, Laps>,
    w: &LapsWave,
) -> Option<Arc<Laps>> {
    let table = envelope.current(&Same(Arc::clone(&w.car)))?;
    laps.current(&LapParts::of(&w.car, table, &w.inputs))
}

/// The laps of `car` on the tracks of `inputs`, through the lap envelope's and the laps'
/// stages.
pub(super) fn solve_laps(
    envelope: &mut Cached<Same<Car>, Result<GgvTable, String>>,
    laps: &mut Cached<LapParts, Laps>,
    car: &Arc<Car>,
    inputs: &LapInputs,
) -> Arc<Laps> {
    let table = envelope.get(Same(Arc::clone(car)), |c| GgvTable::of(&c.0));
    laps.get(LapParts::of(car, table, inputs), |p| {
        Laps::of(&p.car.0, &p.table.0, &p.inputs)
    })
}

fn laps_part(
    envelope: &mut Cached<Same<Car>, Result<GgvTable, String>>,
    laps: &mut Cached<LapParts, Laps>,
    events: &mut Cached<EventParts, Events>,
    w: &LapsWave,
) -> Landed {
    let laps = solve_laps(envelope, laps, &w.car, &w.inputs);
    let events = score_events(events, w, &laps, true);
    Landed::Laps(laps, events)
}

/// The sensitivity table: the re-solves scored against the setup's `events`.
fn sensitivity_table(
    table: &mut Cached<SensitivityParts, EventsSensitivity>,
    runs: Arc<SensitivityRuns>,
    events: Arc<Events>,
) -> Landed {
    let parts = SensitivityParts {
        runs: Same(runs),
        events: Same(events),
    };
    Landed::EventsSensitivity(table.get(parts, |p| EventsSensitivity::of(&p.runs.0, &p.events.0)))
}

/// The Tyres analysis of the first wave: with the cleat runs when they are current, else
/// without (they are still to come).
pub(super) fn first_tyres(
    tyres: &mut Cached<TyreParts, TyreAnalysis>,
    cleat: &Cached<CleatInputs, CleatRuns>,
    w: &SecondWave,
    wanted: bool,
) -> Arc<TyreAnalysis> {
    assemble_tyres(tyres, w, cleat.current(&w.cleat), wanted)
}

/// The Tyres analysis put together from its stages, with the cleat runs when they are in.
fn assemble_tyres(
    tyres: &mut Cached<TyreParts, TyreAnalysis>,
    w: &SecondWave,
    cleats: Option<Arc<CleatRuns>>,
    wanted: bool,
) -> Arc<TyreAnalysis> {
    let parts = TyreParts {
        axles: Same(Arc::clone(&w.axles)),
        steady: Same(Arc::clone(&w.steady)),
        steps: Same(Arc::clone(&w.steps)),
        cleats: cleats.map(Same),
        speed_mps: w.speed_mps,
    };
    tyres.get_if(wanted, parts, |p| {
        TyreAnalysis::assemble(
            Arc::clone(&p.axles.0),
            &p.steady.0,
            &p.steps.0,
            p.cleats.as_ref().map(|c| &*c.0),
            p.speed_mps,
        )
    })
}
