//! The cleat run of the transient view (the rigid ring on an enveloped road): a rig holds the axle at its
//! static loaded height and rolls the tyre at constant speed and free-rolling spin over the
//! shipped test road `assets/roads/cleat-step.csv` (a 15 mm cleat at 5 m, a 10 mm step up at
//! 12 m), once with point contact (the road under the wheel centre, as a tyre spring sees it)
//! and once on the road the tyre's elliptical cams envelop. The rigid ring turns either road
//! into the vertical and longitudinal force on the axle.

use super::Operating;
use super::envelope::{EffectiveRoad, envelop, point_contact};
use super::mf::MagicFormula;
use super::ring::{RingRun, RingSample};
use super::structure::Structure;
use super::transient::contact_force;
use crate::ride::road::{Profile, ROADS, parse_profile};

/// The shipped test road the run covers.
pub const CLEAT_ROAD: &str = "cleat-step.csv";
/// The stretch of the test road a run covers, m: from 1 m before the cleat to 2 m past the step.
pub const RUN_FROM_M: f64 = 4.0;
pub const RUN_TO_M: f64 = 14.0;
/// Spacing of the effective roads, m.
const ROAD_SPACING_M: f64 = 0.0025;

/// One of the two runs: the road the ring felt and what it did.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactRun {
    pub road: EffectiveRoad,
    pub samples: Vec<RingSample>,
    /// How the samples were thinned from the steps, when they were ([`RingRun::thinning`]).
    pub thinning: Option<String>,
}

/// Both runs at one load and speed.
#[derive(Debug, Clone, PartialEq)]
pub struct CleatRun {
    pub speed_mps: f64,
    pub fz_n: f64,
    /// The test road as written (x from the file's origin, m).
    pub profile: Profile,
    pub point: ContactRun,
    pub enveloped: ContactRun,
}

impl CleatRun {
    /// How the samples were thinned from the ring's steps, when they were (both runs take
    /// the same steps).
    pub fn thinning(&self) -> Option<&str> {
        self.point
            .thinning
            .as_deref()
            .or(self.enveloped.thinning.as_deref())
    }
}

/// The shipped test road (compiled in; a unit test reads it).
pub fn test_road() -> Profile {
    let text = ROADS
        .iter()
        .find(|(name, _)| *name == CLEAT_ROAD)
        .map_or("", |(_, text)| *text);
    parse_profile(text, CLEAT_ROAD).expect("the shipped cleat road is a valid profile")
}

/// Rolls the ring of `structure` over the test road at `op`'s speed and load, or says why the
/// roads cannot be made (cams the enveloping refuses) or the ring cannot roll over them (more
/// steps than [`super::ring::MAX_STEPS`]). Each run has at most [`super::ring::MAX_SAMPLES`]
/// samples.
pub fn cleat_run(
    mf: &MagicFormula,
    structure: &Structure,
    op: &Operating,
) -> Result<CleatRun, String> {
    let profile = test_road();
    let speed = op.vx_mps.abs().max(0.1);
    let point = point_contact(&profile, RUN_FROM_M, RUN_TO_M, ROAD_SPACING_M)?;
    let enveloped = envelop(
        &profile,
        &structure.cams,
        RUN_FROM_M,
        RUN_TO_M,
        ROAD_SPACING_M,
    )?;
    let run = |road: EffectiveRoad| -> Result<ContactRun, String> {
        let rolled = roll(mf, structure, op, speed, &road)?;
        Ok(ContactRun {
            road,
            thinning: rolled.thinning(),
            samples: rolled.samples,
        })
    };
    Ok(CleatRun {
        speed_mps: speed,
        fz_n: op.fz_n,
        point: run(point)?,
        enveloped: run(enveloped)?,
        profile,
    })
}

/// The ring's run over `road` at free-rolling spin.
fn roll(
    mf: &MagicFormula,
    structure: &Structure,
    op: &Operating,
    speed: f64,
    road: &EffectiveRoad,
) -> Result<RingRun, String> {
    let ring = &structure.ring;
    let omega = speed / ring.rolling_radius_m;
    let (w0, _, _) = road.at(RUN_FROM_M);
    ring.roll(
        speed,
        omega,
        (RUN_TO_M - RUN_FROM_M) / speed,
        |s| {
            let (w, beta, _) = road.at(RUN_FROM_M + s);
            (w - w0, beta)
        },
        contact_force(mf, op),
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_shipped_test_road_is_the_documented_one() {
        let road = super::test_road();
        assert_eq!(road.height_at(5.05), 0.015);
        assert_eq!(road.height_at(13.0), 0.010);
    }
}
