//! How the wheels meet a profile or bump road (`ride.tyre_contact`): at one point, or through
//! each axle's tyre enveloping the road with the MF-Swift tandem of elliptical cams
//! ([`crate::tyre::envelope`]).
//!
//! A tyre does not follow a short obstacle at one point: its contact patch wraps around it, so a
//! sharp cleat edge is felt as a rounded ramp that starts before the edge and ends after it.
//! With `tyre_contact = "enveloped"` each axle's wheel of the half car rolls on that axle's
//! effective road height w(x) instead of the raw road; front and rear tyres may differ, so each
//! axle has its own cams and its own effective road. The cams come from the axle's property file
//! keys (ELLIPS_*, Q_RA*) or their documented estimates ([`enveloping_cams`]), at the axle's
//! static wheel load and one tyre's vertical stiffness.
//!
//! The ISO 8608 random road is not enveloped: it is solved exactly in the frequency domain from
//! its PSD, where the cams' nonlinear filter has no transfer function, and its travel check's
//! synthesised road stays with point contact too. The road line says so.

use super::road::{Profile, RoadInput, bump_height_at};
use crate::derived::Derived;
use crate::setup::Setup;
use crate::setup::choice::TyreContact;
use crate::setup::model::{AxleSuspension, AxleTyre, Wheel};
use crate::tyre::envelope::{Cams, EffectiveRoad, Step, envelop};
use crate::tyre::structure::enveloping_cams;

/// Spacing of the samples a (1 − cos) bump is enveloped from, m, at most.
pub const BUMP_SAMPLE_M: f64 = 1e-3;
/// Intervals over a bump's length, at least (for bumps shorter than 100 mm).
const BUMP_INTERVALS_MIN: f64 = 100.0;
/// Steps listed in one axle's note; the rest are counted.
const STEPS_LISTED: usize = 3;
const AXLES: [&str; 2] = ["front", "rear"];

/// How the wheels meet a profile or bump road.
#[derive(Debug, Clone, PartialEq)]
pub enum Contact {
    /// Each wheel follows the road at one point under its centre.
    Point,
    /// Each axle's wheel rolls on the road its tyre envelops; the cams of the front and rear
    /// tyre, or why they could not be found.
    Enveloped([Result<Cams, String>; 2]),
}

impl Contact {
    /// The contact `setup` asks for, with each axle's cams read from its tyre (the property file
    /// [`crate::setup::files::attach`] read, else the estimates) at the static axle loads of
    /// `derived`, so a change of tyre re-runs the ride analysis and the analysis never reads a
    /// file.
    pub fn of(setup: &Setup, derived: &Derived) -> Contact {
        match setup.ride.tyre_contact {
            TyreContact::Point => Contact::Point,
            TyreContact::Enveloped => {
                let (tyres, wheels, suspension) = (&setup.tyres, &setup.wheels, &setup.suspension);
                Contact::Enveloped([
                    axle_cams(
                        &tyres.front,
                        &wheels.front,
                        &suspension.front,
                        derived.front_axle_load_n,
                    ),
                    axle_cams(
                        &tyres.rear,
                        &wheels.rear,
                        &suspension.rear,
                        derived.rear_axle_load_n,
                    ),
                ])
            }
        }
    }

    /// How the wheels meet `road`, for the road line: `None` for point contact.
    pub fn phrase(&self, road: &RoadInput) -> Option<&'static str> {
        match (self, road) {
            (Contact::Point, _) => None,
            (Contact::Enveloped(_), RoadInput::Iso8608 { .. }) => {
                Some("not enveloped: a random road is solved in the frequency domain")
            }
            (Contact::Enveloped(_), _) => Some("enveloped by the tyres"),
        }
    }

    /// The cams [front, rear] of an enveloped contact, `None` for point contact, or why an
    /// axle's cams could not be found.
    pub fn cams(&self) -> Result<Option<[Cams; 2]>, String> {
        match self {
            Contact::Point => Ok(None),
            Contact::Enveloped([front, rear]) => {
                let named = |axle: &str, cams: &Result<Cams, String>| {
                    cams.clone()
                        .map_err(|e| format!("the {axle} tyre's enveloping cams: {e}"))
                };
                Ok(Some([named("front", front)?, named("rear", rear)?]))
            }
        }
    }
}

/// One axle's cams: the tyre's property file (if any) and free radius, the static load on one
/// wheel (half the axle's) and one tyre's vertical stiffness (the suspension's tyre stiffness is
/// both tyres of the axle).
fn axle_cams(
    tyre: &AxleTyre,
    wheel: &Wheel,
    suspension: &AxleSuspension,
    axle_load_n: f64,
) -> Result<Cams, String> {
    enveloping_cams(
        tyre.property.as_deref(),
        wheel.tyre_radius_m,
        0.5 * axle_load_n,
        0.5 * suspension.tyre_stiffness_n_per_m,
    )
}

/// How far ahead of (and behind) its centre a cam tandem reaches the road, l_s/2 + a_e, m: the
/// effective road differs from the raw one only within this distance of a feature.
pub fn reach_m(cams: &Cams) -> f64 {
    0.5 * cams.shift_m + cams.length_m
}

/// The road as a tyre with `cams` feels it ([`envelop`]), sampled `spacing_m` apart over the
/// stretch where it can differ from `road`: from the cams' reach before the first sample to their
/// reach after the last. Beyond that the cams rest on level road only, so the effective road is
/// level at the road's end heights there, as [`EffectiveRoad::at`] holds its end values.
pub fn envelop_road(road: &Profile, cams: &Cams, spacing_m: f64) -> Result<EffectiveRoad, String> {
    let reach = reach_m(cams);
    let (first, last) = match (road.x_m.first(), road.x_m.last()) {
        (Some(first), Some(last)) => (*first, *last),
        _ => return Err("enveloping: the road has no samples".into()),
    };
    envelop(road, cams, first - reach, last + reach, spacing_m)
}

/// The (1 − cos) bump as a profile from its start (x = 0) to its end, at most
/// [`BUMP_SAMPLE_M`] apart and at least 100 intervals over its length. A profile is level beyond
/// its ends, so the cams find level road before and after the bump however long they are.
pub fn bump_profile(height_m: f64, length_m: f64) -> Profile {
    let intervals = (length_m / BUMP_SAMPLE_M).ceil().max(BUMP_INTERVALS_MIN) as usize;
    let x_m: Vec<f64> = (0..=intervals)
        .map(|k| length_m * k as f64 / intervals as f64)
        .collect();
    let z_m = x_m
        .iter()
        .map(|&x| bump_height_at(height_m, length_m, x))
        .collect();
    Profile { x_m, z_m }
}

/// What enveloping found on one axle's road: its cams and the road steps over their
/// ELLIPS_MAX_STEP, where the enveloping model no longer holds.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleSteps {
    pub cams: Cams,
    pub steps: Vec<Step>,
}

/// One note per axle with steps over its ELLIPS_MAX_STEP (one for both when the tyres and the
/// steps are the same), e.g. "front: a 15 mm step up at 5.00 m is over ELLIPS_MAX_STEP
/// 12.9 mm". Positions are along the road as given (from a bump's start).
pub fn notes(axles: &[AxleSteps; 2]) -> Vec<String> {
    if axles[0] == axles[1] {
        return axle_note("front and rear", &axles[0]).into_iter().collect();
    }
    AXLES
        .iter()
        .zip(axles)
        .filter_map(|(axle, steps)| axle_note(axle, steps))
        .collect()
}

fn axle_note(axle: &str, found: &AxleSteps) -> Option<String> {
    let limit = format!("over ELLIPS_MAX_STEP {:.1} mm", found.cams.max_step_m * 1e3);
    let listed: Vec<String> = found.steps.iter().take(STEPS_LISTED).map(step).collect();
    let more = found.steps.len().saturating_sub(STEPS_LISTED);
    match (listed.as_slice(), more) {
        ([], _) => None,
        ([one], _) => Some(format!("{axle}: a {one} is {limit}")),
        (many, 0) => Some(format!("{axle}: {} are {limit}", many.join(", "))),
        (many, more) => Some(format!(
            "{axle}: {} and {more} more are {limit}",
            many.join(", ")
        )),
    }
}

/// "15 mm step up at 5.00 m".
fn step(s: &Step) -> String {
    let way = if s.rise_m > 0.0 { "up" } else { "down" };
    format!(
        "{:.0} mm step {way} at {:.2} m",
        s.rise_m.abs() * 1e3,
        s.x_m
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cams(max_step_m: f64) -> Cams {
        Cams {
            length_m: 0.2,
            height_m: 0.2,
            order: 1.8,
            shift_m: 0.02,
            max_step_m,
        }
    }

    #[test]
    fn a_sampled_bump_is_the_bump_at_its_samples() {
        let p = bump_profile(0.02, 0.5);
        assert_eq!(p.x_m.len(), 501);
        assert_eq!(p.z_m[0], 0.0);
        assert!((p.z_m[250] - 0.02).abs() < 1e-15);
        assert!((p.x_m[500] - 0.5).abs() < 1e-15);
        assert_eq!(bump_profile(0.02, 0.01).x_m.len(), 101);
    }

    #[test]
    fn notes_name_the_axle_the_step_and_the_limit() {
        let up = Step {
            x_m: 5.0025,
            rise_m: 0.015,
        };
        let down = Step {
            x_m: 5.0975,
            rise_m: -0.015,
        };
        let front = AxleSteps {
            cams: cams(0.0129),
            steps: vec![up],
        };
        let rear = AxleSteps {
            cams: cams(0.02),
            steps: Vec::new(),
        };
        assert_eq!(
            notes(&[front.clone(), rear]),
            ["front: a 15 mm step up at 5.00 m is over ELLIPS_MAX_STEP 12.9 mm"]
        );
        let both = AxleSteps {
            steps: vec![up, down, up, down],
            ..front
        };
        assert_eq!(
            notes(&[both.clone(), both]),
            [
                "front and rear: 15 mm step up at 5.00 m, 15 mm step down at 5.10 m, 15 mm step \
                 up at 5.00 m and 1 more are over ELLIPS_MAX_STEP 12.9 mm"
            ]
        );
    }
}
