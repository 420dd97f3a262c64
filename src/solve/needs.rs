//! Which of the first wave's analyses a solve needs. A screen or a report needs them all; a
//! sweep's outputs name a few sections of the report, and the analyses none of them is
//! written from are not re-run: they keep the output of the last setup they ran for, which
//! nothing of the sweep reads.

/// A first-wave analysis that a solve may leave out; the derived quantities and the axle
/// tyres never are (microseconds, and most analyses read the tyres).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Analysis {
    Accel,
    Ride,
    /// The handling analysis and its roll-stiffness study.
    Handling,
    Limits,
    /// The event scores (in the first wave, without the laps until they land).
    Events,
    /// The Tyres screen's analysis (the steady comparison, the step responses): no report
    /// section is written from it, only tables.
    Tyres,
}

/// The first wave's analyses that must be current.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Needs(u8);

impl Needs {
    pub const ALL: Needs = Needs(u8::MAX);

    /// What the report sections `sections` ([`crate::report::SECTIONS`]) are written from:
    /// each its own analysis; the laps and events also the car's limits and the acceleration
    /// run (the lap envelope is the limits', the acceleration event's time the run's).
    pub fn of_sections(sections: &[&str]) -> Needs {
        let has = |s: &str| sections.contains(&s);
        let laps = has("lap") || has("events");
        [
            (Analysis::Accel, has("accel") || laps),
            (Analysis::Ride, has("ride")),
            (Analysis::Handling, has("handling")),
            (Analysis::Limits, has("limits") || laps),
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
