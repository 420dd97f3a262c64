//! Tangent speed (portfolio §3.5, Table 1): the formula against the simulated speed ramps.

use crate::common;

use trackside::car::loads::LoadModel;
use trackside::derived::G;
use trackside::handling::loaded::SteadyAxles;
use trackside::handling::nonlinear::{Axles, Car};
use trackside::handling::tangent::{LIMIT_FRACTION, RAMP_PER_S};
use trackside::handling::{Handling, HandlingInputs};
use trackside::setup;
use trackside::solve::solve;
use trackside::tyre::Tyre;
use trackside::tyre::axle::Axle;
use trackside::tyre::simple::SimpleMf;

fn inputs(name: &str) -> HandlingInputs {
    let setup = setup::load(&common::setup_path(name), &[]).unwrap().setup;
    let tyres = solve(&setup).tyres;
    HandlingInputs::of(
        &setup,
        [Axle::Front, Axle::Rear].map(|a| tyres.axle(a).chosen()),
    )
}

#[test]
fn simulated_linear_tangent_speed_is_within_half_a_percent_of_the_formula() {
    for name in ["fs-ev.toml", "fs-combustion.toml", "audi-r8-ride.toml"] {
        let inputs = inputs(name);
        let h = Handling::of(&inputs);
        let axles = SteadyAxles::new(&inputs, LoadModel::new(&inputs.loads)).unwrap();
        assert_eq!(h.trio.len(), 3);
        for case in &h.trio {
            let t = &case.tangent;
            let (m, l) = (case.bicycle.mass_kg, case.bicycle.wheelbase_m());
            let (a, b, cr) = (
                case.bicycle.a_m,
                case.bicycle.b_m,
                case.bicycle.cr_n_per_rad,
            );
            let formula = (b * l * cr / (m * a)).sqrt();
            assert!((t.formula_mps.unwrap() / formula - 1.0).abs() < 1e-12);
            let simulated = t.simulated_linear_mps.unwrap();
            assert!(
                (simulated / formula - 1.0).abs() < 0.005,
                "{name} {}: {simulated} vs {formula}",
                case.kind.name()
            );
            // The documented radius (half the limit on the curves at the tangent speed) and
            // ramp.
            let curves = axles.curves_at(formula).unwrap();
            let car = Car {
                bike: &case.bicycle,
                axles: Axles {
                    front: &curves[0],
                    rear: &curves[1],
                },
            };
            let limit = car.limit().unwrap().0;
            let radius = formula * formula / (LIMIT_FRACTION * limit);
            assert!((t.radius_m.unwrap() / radius - 1.0).abs() < 1e-12);
            assert!((t.ramp_mps2.unwrap() / (RAMP_PER_S * formula) - 1.0).abs() < 1e-12);
        }
    }
}

/// With the tyre curves β = b/R − α_r is zero where the rear axle's slip is b/R, so
/// a_y = l·F_r(b/R)/(m·a) and V = √(a_y·R), from the simple MF's closed form.
#[test]
fn simulated_nonlinear_tangent_speed_matches_the_tyre_closed_form() {
    let (b_coef, c, e, mu, fz0) = (12.0, 1.5, 0.3, 1.6, 700.0);
    for sensitivity in [0.0, -0.12] {
        let tyre = Tyre::Simple(SimpleMf {
            b: b_coef,
            c,
            mu_peak: mu,
            mu_load_sensitivity: sensitivity,
            fz_nominal_n: fz0,
            e,
            sh: 0.0,
            sv_n: 0.0,
        });
        let inputs = HandlingInputs {
            mass_kg: 285.0,
            wheelbase_m: 1.53,
            front_weight_fraction: 0.47,
            yaw_inertia_kgm2: 115.0,
            tyres: [tyre.clone(), tyre],
            pressure_pa: 0.83e5,
            grip_scale: 1.0,
            given_stiffness_n_per_rad: None,
            step_steer_rad: 0.043633,
            speeds_mps: vec![17.8816],
            loads: common::static_loads(285.0, 1.53, 0.47),
            static_camber_rad: [0.0, 0.0],
        };
        let h = Handling::of(&inputs);
        let fz_r = 285.0 * G * 0.53 / 2.0;
        let mu_r = mu * (1.0 + sensitivity * (fz_r - fz0) / fz0);
        for case in &h.trio {
            let t = &case.tangent;
            let (a, b, l, m) = (case.bicycle.a_m, case.bicycle.b_m, 1.53, 285.0);
            let radius = t.radius_m.unwrap();
            let x = b_coef * b / radius;
            let rear = 2.0 * mu_r * fz_r * (c * (x - e * (x - x.atan())).atan()).sin();
            let expected = (l * rear / (m * a) * radius).sqrt();
            let simulated = t.simulated_nonlinear_mps.unwrap();
            assert!(
                (simulated / expected - 1.0).abs() < 0.005,
                "{}: {simulated} vs {expected}",
                case.kind.name()
            );
            // The tyre softens: the crossing comes below the linear tangent speed.
            assert!(simulated < t.formula_mps.unwrap());
        }
    }
}
