//! What the ride analysis reads from a setup, as plain numbers (and the road profile's samples,
//! read relative to the setup's folder, and the tyres' enveloping cams).

use super::contact::Contact;
use super::road::{Profile, RoadInput, iso8608_gd_n0_m3};
use crate::derived::Derived;
use crate::setup::Setup;
use crate::setup::choice::RoadKind;

/// One axle's ride inputs, both wheels together.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleInputs {
    /// Static sprung mass on the axle, kg.
    pub sprung_mass_kg: f64,
    pub unsprung_mass_kg: f64,
    /// Wheel rate k = (2πf)²·m or as given (portfolio §2.3, [`crate::derived::AxleRide`]).
    pub wheel_rate_n_per_m: f64,
    /// Cc = 2·sqrt(k·m) on the setup's mass basis (portfolio §2.3).
    pub critical_damping_ns_per_m: f64,
    /// The setup's damper (the baseline).
    pub damper_ns_per_m: f64,
    pub tyre_stiffness_n_per_m: f64,
    pub clearance_m: f64,
}

/// Every input of the ride analysis, SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct RideInputs {
    pub wheelbase_m: f64,
    /// Pitch inertia of the sprung mass about its CG.
    pub pitch_inertia_kgm2: f64,
    pub front: AxleInputs,
    pub rear: AxleInputs,
    pub speed_mps: f64,
    pub road: RoadInput,
    /// Point contact or each axle's enveloped road, for profiles and bumps.
    pub contact: Contact,
    /// Spatial band of the random road, cycles/m.
    pub band_cycles_per_m: [f64; 2],
    /// Cost weights in the portfolio's order (Table 5): rear patch, front patch, heave, pitch.
    pub weights: [f64; 4],
    /// Damper search box as damping ratios of each axle's Cc.
    pub search_zeta: [f64; 2],
}

impl RideInputs {
    /// The inputs of `setup`, with the road profile [`crate::setup::files::attach`] read.
    pub fn of(setup: &Setup) -> RideInputs {
        let derived = Derived::new(setup);
        let axle =
            |ride: &crate::derived::AxleRide, s: &crate::setup::model::AxleSuspension| AxleInputs {
                sprung_mass_kg: ride.sprung_mass_kg,
                unsprung_mass_kg: s.unsprung_mass_kg,
                wheel_rate_n_per_m: ride.wheel_rate_n_per_m,
                critical_damping_ns_per_m: ride.critical_damping_ns_per_m,
                damper_ns_per_m: s.damper_ns_per_m,
                tyre_stiffness_n_per_m: s.tyre_stiffness_n_per_m,
                clearance_m: s.clearance_m,
            };
        let r = &setup.ride;
        let road = match r.road {
            RoadKind::Iso8608 => RoadInput::Iso8608 {
                class: r.road_class,
                gd_n0_m3: iso8608_gd_n0_m3(r.road_class),
            },
            RoadKind::Profile => {
                let file = r.road_profile.clone().unwrap_or_default();
                let profile = match &r.profile {
                    _ if file.is_empty() => Err(
                        "road = \"profile\" needs ride.road_profile, a CSV file of x_m,z_m".into(),
                    ),
                    Some(profile) => Ok(Profile::clone(profile)),
                    None => Err(format!("road profile \"{file}\" was not read")),
                };
                RoadInput::Profile { file, profile }
            }
            RoadKind::Bump => RoadInput::Bump {
                height_m: r.bump_height_m,
                length_m: r.bump_length_m,
            },
        };
        RideInputs {
            wheelbase_m: setup.vehicle.wheelbase_m,
            pitch_inertia_kgm2: setup.vehicle.pitch_inertia_kgm2,
            front: axle(&derived.front, &setup.suspension.front),
            rear: axle(&derived.rear, &setup.suspension.rear),
            speed_mps: r.speed_kmh / 3.6,
            road,
            contact: Contact::of(setup, &derived),
            band_cycles_per_m: [r.band_min_cycles_per_m, r.band_max_cycles_per_m],
            weights: [
                r.weight_rear_patch,
                r.weight_front_patch,
                r.weight_heave,
                r.weight_pitch,
            ],
            search_zeta: [r.search_zeta_min, r.search_zeta_max],
        }
    }

    /// These inputs with no dampers: what the damper search reads ([`super::search`]).
    pub fn without_dampers(&self) -> RideInputs {
        let mut inputs = self.clone();
        inputs.front.damper_ns_per_m = 0.0;
        inputs.rear.damper_ns_per_m = 0.0;
        inputs
    }

    /// The setup's dampers [C_f, C_r].
    pub fn dampers(&self) -> [f64; 2] {
        [self.front.damper_ns_per_m, self.rear.damper_ns_per_m]
    }

    /// Critical dampings [Cc_f, Cc_r].
    pub fn critical(&self) -> [f64; 2] {
        [
            self.front.critical_damping_ns_per_m,
            self.rear.critical_damping_ns_per_m,
        ]
    }
}
