//! Which of the first wave's analyses a solve needs. A report needs them all; a sweep's
//! outputs name a few sections of the report, and the analyses none of them is written from
//! are not re-run: they keep the output of the last setup they ran for, which nothing of the
//! sweep reads. A screen's [`Focus`] names what it shows, solved first and answered at once
//! ([`super::Solver::solve_focused`]); the other screens' analyses follow.

use super::Part;

/// A first-wave analysis that a solve may leave out; the derived quantities and the axle
/// tyres never are (microseconds, and most analyses read the tyres).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Analysis {
    Accel,
    Ride,
    /// The handling analysis and its roll-stiffness study.
    Handling,
    /// The quasi-steady car: its wheel envelopes and its skidpad run, which the limits, the
    /// laps and the events read.
    Car,
    /// The car's g-g-V diagram and the limits' tables (on the car).
    Limits,
    /// The event scores (in the first wave, without the laps until they land).
    Events,
    /// The Tyres screen's analysis (the steady comparison, the step responses): no report
    /// section is written from it, only tables.
    Tyres,
}

impl Analysis {
    pub const ALL: [Analysis; 7] = [
        Analysis::Accel,
        Analysis::Ride,
        Analysis::Handling,
        Analysis::Car,
        Analysis::Limits,
        Analysis::Events,
        Analysis::Tyres,
    ];
}

/// The first wave's analyses that must be current.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Needs(u8);

impl Needs {
    pub const ALL: Needs = Needs::of(&Analysis::ALL);

    /// Just these analyses.
    pub const fn of(analyses: &[Analysis]) -> Needs {
        let mut bits = 0;
        let mut i = 0;
        while i < analyses.len() {
            bits |= 1 << analyses[i] as u8;
            i += 1;
        }
        Needs(bits)
    }

    /// Both sets of analyses.
    pub const fn and(self, other: Needs) -> Needs {
        Needs(self.0 | other.0)
    }

    /// Every analysis `other` names is in this set.
    pub fn covers(self, other: Needs) -> bool {
        other.0 & !self.0 == 0
    }

    /// These analyses and the car when the limits are among them (they are solved on it).
    pub const fn with_car(self) -> Needs {
        if self.0 & Needs::of(&[Analysis::Limits]).0 != 0 {
            self.and(Needs::of(&[Analysis::Car]))
        } else {
            self
        }
    }

    /// What the report sections `sections` ([`crate::report::SECTIONS`]) are written from:
    /// each its own analysis; the laps and events also the car and the acceleration run (the
    /// lap envelope is the car's, the acceleration event's time the run's).
    pub fn of_sections(sections: &[&str]) -> Needs {
        let has = |s: &str| sections.contains(&s);
        let laps = has("lap") || has("events");
        [
            (Analysis::Accel, has("accel") || laps),
            (Analysis::Ride, has("ride")),
            (Analysis::Handling, has("handling")),
            (Analysis::Car, has("limits") || laps),
            (Analysis::Limits, has("limits")),
            (Analysis::Events, has("events")),
        ]
        .into_iter()
        .filter(|(_, needed)| *needed)
        .fold(Needs(0), |needs, (a, _)| Needs(needs.0 | Needs::bit(a)))
    }

    /// Whether `analysis` must be current.
    pub fn has(self, analysis: Analysis) -> bool {
        self.0 & Needs::bit(analysis) != 0
    }

    fn bit(analysis: Analysis) -> u8 {
        1 << analysis as u8
    }
}

/// What one screen shows: the first-wave analyses its header and view read and the
/// second-wave parts its view shows, each part with the analyses it is solved from (the laps
/// with the car and the acceleration run their events are timed by), so that a focused solve
/// never puts a part on a stale analysis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Focus {
    pub needs: Needs,
    pub parts: &'static [Part],
}

impl Focus {
    /// Everything: no screen in particular (the baseline, a screen that shows no analysis).
    pub const ALL: Focus = Focus {
        needs: Needs::ALL,
        parts: &[],
    };

    /// Nothing beyond the derived quantities, which every solve makes current.
    pub const DERIVED: Focus = Focus {
        needs: Needs::of(&[]),
        parts: &[],
    };

    /// The analyses `needs` and the `parts`, with what the parts are solved from.
    pub const fn on(needs: Needs, parts: &'static [Part]) -> Focus {
        let mut all = needs;
        let mut i = 0;
        while i < parts.len() {
            all = all.and(parts[i].needs());
            i += 1;
        }
        Focus {
            needs: all.with_car(),
            parts,
        }
    }
}
