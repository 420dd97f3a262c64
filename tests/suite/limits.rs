//! The quasi-steady car at its limit (`src/car/`) against closed forms, independent arithmetic
//! and a direct optimisation over the wheels' slips.

use crate::common;

use std::f64::consts::{PI, TAU};

use trackside::accel::{AccelInputs, simulate};
use trackside::car::search::largest_acceleration;
use trackside::car::{Car, CarInputs, Limiter, Limits};
use trackside::derived::{G, air_density_kg_m3, wheel_inertia_kgm2};
use trackside::numeric::interpolate;
use trackside::setup::choice::Layout;
use trackside::setup::{self, Override};
use trackside::table::Cell;
use trackside::tyre::axle::{Axle, AxleTyres, CURVE_SPEED_MPS};
use trackside::tyre::{Operating, Tyre};

/// A shipped setup with `sets` applied (`KEY=VALUE`, as `--set`).
fn setup_with(name: &str, sets: &[&str]) -> setup::Setup {
    let overrides: Vec<Override> = sets.iter().map(|s| s.parse().unwrap()).collect();
    setup::load(&common::setup_path(name), &overrides)
        .unwrap()
        .setup
}

/// The built-in car on the simple MF with no load sensitivity (a constant-μ tyre, μ = 1.6)
/// and no aero; rolling resistance as small as the keys allow (5 bar, no base term).
const CONSTANT_MU: [&str; 7] = [
    "tyres.model=simple",
    "tyres.front.simple_mu_load_sensitivity=0",
    "tyres.rear.simple_mu_load_sensitivity=0",
    "aero.downforce_coefficient=0",
    "aero.drag_coefficient=0",
    "tyres.rolling_resistance_base=0",
    "tyres.pressure_bar=5",
];
const MU: f64 = 1.6;

fn with(base: &[&str], more: &[&str]) -> Vec<String> {
    base.iter().chain(more).map(|s| s.to_string()).collect()
}

fn limits(sets: &[String]) -> Limits {
    let sets: Vec<&str> = sets.iter().map(String::as_str).collect();
    Limits::of(&CarInputs::of(&setup_with("fs-ev.toml", &sets)))
}

fn relative(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// With a constant-μ tyre each axle can give μ times its load whatever the load transfer, so
/// the lateral limit is μ·g, less what the drive force against rolling resistance R takes of
/// the axles' friction circles. The torque split asks the rear for 0.6 of the drive on 0.53
/// of the weight, so the rear's wheels spin at their limit first and the rising drive gives the
/// front more, until both axles are at their limit with the same share of their friction
/// used: a_y = √((μ·g)² − (R/m)²) (the powertrain has the drive for it at every speed; with a
/// fixed share of the drive on each axle it would be the lower √((μ·g)² − (φ_r·R/m_r)²)).
/// Any roll-stiffness distribution (none lifts a wheel here).
#[test]
fn constant_mu_lateral_limit_is_mu_g_at_every_speed_and_roll_stiffness() {
    for bars in [["0", "0"], ["20000", "0"], ["0", "15000"], ["8000", "8000"]] {
        let l = limits(&with(
            &CONSTANT_MU,
            &[
                &format!("suspension.front.anti_roll_bar_nm_per_rad={}", bars[0]),
                &format!("suspension.rear.anti_roll_bar_nm_per_rad={}", bars[1]),
            ],
        ));
        let ggv = l.ggv.as_ref().unwrap();
        let m = 285.0;
        for s in &ggv.speeds {
            let v = s.speed_mps;
            let c_rr = (0.01 + 0.0095 * (v * 3.6 / 100.0).powi(2)) / 5.0;
            let rolling = c_rr * m * G;
            let expected = ((MU * G).powi(2) - (rolling / m).powi(2)).sqrt();
            let lateral = s.lateral.as_ref().unwrap();
            assert!(
                relative(lateral.magnitude_mps2, expected) < 1e-6,
                "bars {bars:?}, {v} m/s: {} against {expected}",
                lateral.magnitude_mps2
            );
            assert!(relative(lateral.magnitude_mps2, MU * G) < 1e-5);
        }
    }
}

/// Skidpad on the constant-μ car: v = √(μ·g·R), one lap 2π·√(R/(μ·g)) (rolling resistance
/// takes about 1e-6 of it); left and right alike.
#[test]
fn constant_mu_skidpad_time_is_two_pi_root_r_over_mu_g() {
    for radius in ["9.125", "15"] {
        let l = limits(&with(
            &CONSTANT_MU,
            &[&format!("events.skidpad_radius_m={radius}")],
        ));
        let r: f64 = radius.parse().unwrap();
        let s = l.skidpad.as_ref().unwrap();
        let expected = TAU * (r / (MU * G)).sqrt();
        assert!(
            relative(s.time_s(), expected) < 1e-5,
            "{} against {expected}",
            s.time_s()
        );
        assert!(relative(s.left.speed_mps, (MU * G * r).sqrt()) < 1e-5);
        assert_eq!(s.left.time_s, s.right.time_s);
    }
}

/// With downforce ½ρ·C_L·A·v² split as the weight is (so each axle's grip grows with its share
/// of the lateral force), m·v²/R = μ·(m·g + ½ρ·C_L·A·v²), i.e.
/// v² = μ·g·R / (1 − μ·ρ·C_L·A·R/(2·m)).
#[test]
fn constant_mu_skidpad_with_downforce_follows_the_closed_form() {
    let l = limits(&with(
        &CONSTANT_MU,
        &[
            "aero.downforce_coefficient=3.3",
            "aero.front_balance_fraction=0.47",
            "events.skidpad_radius_m=20",
        ],
    ));
    let rho = air_density_kg_m3(110.0, 20.0);
    let (m, r, cl_a) = (285.0, 20.0, 3.3 * 1.1);
    let v2 = MU * G * r / (1.0 - MU * rho * cl_a * r / (2.0 * m));
    let s = l.skidpad.as_ref().unwrap();
    assert!(
        relative(s.left.speed_mps, v2.sqrt()) < 1e-5,
        "{} against {}",
        s.left.speed_mps,
        v2.sqrt()
    );
}

/// The lateral load transfer of each axle against the textbook formula worked here from the
/// setup's own numbers (Milliken RCVD ch. 18; Gillespie ch. 6): springs k = (2πf)²·m_sprung,
/// K = k·t²/4 + bar in series with the tyres' k_t·t²/4, roll axis under the CG, and the sum of
/// the wheel loads equal to weight plus downforce.
#[test]
fn lateral_load_transfer_is_the_textbook_formula_and_loads_sum_to_weight_plus_downforce() {
    let sets = [
        "suspension.front.anti_roll_bar_nm_per_rad=12000",
        "suspension.rear.anti_roll_bar_nm_per_rad=5000",
        "suspension.front.roll_centre_height_m=0.02",
        "suspension.rear.roll_centre_height_m=0.07",
    ];
    let setup = setup_with("fs-ev.toml", &sets);
    let car = Car::new(&CarInputs::of(&setup));
    let (m, h, l, f) = (285.0, 0.27, 1.53, 0.47);
    let (a, b) = (l * (1.0 - f), l * f);
    let track = [1.22, 1.18];
    let sprung = [m * f - 30.0, m * (1.0 - f) - 30.0];
    let frequency = [3.2, 3.5];
    let bar = [12000.0, 5000.0];
    let roll: Vec<f64> = (0..2)
        .map(|i| {
            let k = (2.0 * PI * frequency[i]).powi(2) * sprung[i];
            let springs = k * track[i] * track[i] / 4.0 + bar[i];
            let tyres = 260000.0 * track[i] * track[i] / 4.0;
            1.0 / (1.0 / springs + 1.0 / tyres)
        })
        .collect();
    let (z_f, z_r) = (0.02, 0.07);
    let z_axis = z_f + (z_r - z_f) * a / l;
    let share_f = roll[0] / (roll[0] + roll[1]);
    let ay = 1.3 * G;
    let expected = [
        m * ay / track[0] * (b / l * z_f + share_f * (h - z_axis)),
        m * ay / track[1] * (a / l * z_r + (1.0 - share_f) * (h - z_axis)),
    ];
    let v = 20.0;
    let trim = car.trim(v, 0.4 * G, ay);
    for i in 0..2 {
        let [left, right] = trim.wheel_loads_n[i];
        let transfer = (right - left) / 2.0;
        assert!(
            relative(transfer, expected[i]) < 1e-12,
            "axle {i}: {transfer} against {}",
            expected[i]
        );
        assert!(relative(car.roll_stiffness_nm_per_rad()[i], roll[i]) < 1e-12);
    }
    let rho = air_density_kg_m3(110.0, 20.0);
    let downforce = 0.5 * rho * 3.3 * 1.1 * v * v;
    let drag = 0.5 * rho * 1.3 * 1.1 * v * v;
    let total: f64 = trim.wheel_loads_n.iter().flatten().sum();
    assert!(relative(total, m * G + downforce) < 1e-12);
    // Longitudinal: the inertia at the CG and the drag at the CG height (the centre of
    // pressure until it has its own key) take (m·aₓ·h + D·h)/L off the front.
    let front = trim.wheel_loads_n[0][0] + trim.wheel_loads_n[0][1];
    let expected_front = m * G * f + 0.45 * downforce - (m * 0.4 * G * h + drag * h) / l;
    assert!(relative(front, expected_front) < 1e-12);
}

/// The lateral limit at aₓ = 0 of the built-in car on the simple MF with its load
/// sensitivity and no aero, with `sets` added.
fn load_sensitive_lateral(sets: &[&str]) -> (f64, Limiter) {
    let base = [
        "tyres.model=simple",
        "aero.downforce_coefficient=0",
        "aero.drag_coefficient=0",
    ];
    let l = limits(&with(&base, sets));
    let first = &l.ggv.as_ref().unwrap().speeds[0];
    let lateral = first.lateral.as_ref().unwrap();
    (lateral.magnitude_mps2, lateral.limited_by)
}

/// A load-sensitive tyre grips less per newton on the more loaded wheel, so more lateral load
/// transfer on an axle lowers its capacity: a stiffer front bar costs lateral grip where the
/// front limits, a wider track gains it.
#[test]
fn load_sensitive_tyre_front_roll_stiffness_costs_and_track_gains() {
    let soft = load_sensitive_lateral(&["suspension.front.anti_roll_bar_nm_per_rad=20000"]);
    let stiff = load_sensitive_lateral(&["suspension.front.anti_roll_bar_nm_per_rad=40000"]);
    assert_eq!(soft.1, Limiter::Front);
    assert_eq!(stiff.1, Limiter::Front);
    assert!(stiff.0 < soft.0, "{} not below {}", stiff.0, soft.0);
    let wide = load_sensitive_lateral(&[
        "suspension.front.anti_roll_bar_nm_per_rad=20000",
        "vehicle.track_front_m=1.32",
        "vehicle.track_rear_m=1.28",
    ]);
    assert!(wide.0 > soft.0, "{} not above {}", wide.0, soft.0);
    println!("lateral limit, m/s²: soft {soft:?}, stiff {stiff:?}, wide {wide:?}");
}

/// Wheel forces of `tyre` at load `fz`, camber `gamma` and slips (κ, α), ISO-W, N.
fn wheel_force(
    tyre: &Tyre,
    fz: f64,
    gamma: f64,
    pressure_pa: f64,
    kappa: f64,
    alpha: f64,
) -> [f64; 2] {
    let f = tyre.forces(&Operating {
        fz_n: fz,
        kappa,
        alpha_rad: alpha,
        gamma_rad: gamma,
        vx_mps: CURVE_SPEED_MPS,
        pressure_pa: Some(pressure_pa),
    });
    [f.fx_n, f.fy_n]
}

/// The support function of a wheel's set of forces, max over slips of F·u, for each direction
/// `u`: a polar grid of slips, then a pattern search on κ and α from the best grid point.
fn support(
    tyre: &Tyre,
    fz: f64,
    gamma: f64,
    pressure_pa: f64,
    directions: &[[f64; 2]],
) -> Vec<f64> {
    if fz <= 0.0 {
        return vec![0.0; directions.len()];
    }
    let mut grid = Vec::new();
    for i in 0..90 {
        let psi = TAU * i as f64 / 90.0;
        for j in 1..=30 {
            let s = 0.45 * j as f64 / 30.0;
            grid.push((s * psi.cos(), s * psi.sin()));
        }
    }
    let forces: Vec<[f64; 2]> = grid
        .iter()
        .map(|&(k, a)| wheel_force(tyre, fz, gamma, pressure_pa, k, a))
        .collect();
    directions
        .iter()
        .map(|u| {
            let dot = |f: [f64; 2]| f[0] * u[0] + f[1] * u[1];
            let best = (0..grid.len())
                .max_by(|&p, &q| dot(forces[p]).total_cmp(&dot(forces[q])))
                .unwrap();
            let (mut k, mut a) = grid[best];
            let mut value = dot(forces[best]);
            let mut step = 0.01;
            while step > 1e-7 {
                let mut moved = false;
                for (dk, da) in [(step, 0.0), (-step, 0.0), (0.0, step), (0.0, -step)] {
                    let trial = dot(wheel_force(tyre, fz, gamma, pressure_pa, k + dk, a + da));
                    if trial > value {
                        (k, a, value, moved) = (k + dk, a + da, trial, true);
                    }
                }
                if !moved {
                    step /= 2.0;
                }
            }
            value
        })
        .collect()
}

/// One axle's two wheels for the direct optimisation: the tyre at the axle's camber, the
/// inflation pressure and the surface's grip; the right wheel is the mirror image.
struct DirectAxle<'a> {
    tyre: &'a Tyre,
    gamma: f64,
    pressure_pa: f64,
    grip: f64,
}

impl DirectAxle<'_> {
    /// The support function of the axle's set of forces in each of `angles` (rad): the
    /// axle's forces are the Minkowski sum of its two wheels' sets, whose support functions
    /// add (Rockafellar, *Convex Analysis*, §13).
    fn support(&self, loads: [f64; 2], angles: &[f64]) -> Vec<f64> {
        let left: Vec<[f64; 2]> = angles.iter().map(|t| [t.cos(), t.sin()]).collect();
        let right: Vec<[f64; 2]> = angles.iter().map(|t| [t.cos(), -t.sin()]).collect();
        let h_left = support(self.tyre, loads[0], self.gamma, self.pressure_pa, &left);
        let h_right = support(self.tyre, loads[1], self.gamma, self.pressure_pa, &right);
        (0..angles.len())
            .map(|k| self.grip * (h_left[k] + h_right[k]))
            .collect()
    }

    /// For convex sets a force F belongs to the axle's when F·u ≤ h(u) for every direction u;
    /// directions within ±60° of F (2° apart) are checked.
    fn can_give(&self, loads: [f64; 2], force: [f64; 2]) -> bool {
        if force[0].hypot(force[1]) == 0.0 {
            return true;
        }
        let theta = force[1].atan2(force[0]);
        let angles: Vec<f64> = (-30..=30)
            .map(|k| theta + (2.0 * k as f64).to_radians())
            .collect();
        let h = self.support(loads, &angles);
        angles
            .iter()
            .zip(h)
            .all(|(t, h)| force[0] * t.cos() + force[1] * t.sin() <= h)
    }

    /// The largest drive force Fx the axle gives with the lateral force `y`: the smallest of
    /// (h(θ) − y·sin θ)/cos θ over directions θ with cos θ > 0 (every 2° within ±86°); `None`
    /// when the lateral force alone is beyond the axle (a lateral limit that lies at some drive
    /// rather than none is left out: the check is the stricter by that).
    fn largest_drive(&self, loads: [f64; 2], y: f64) -> Option<f64> {
        if !self.can_give(loads, [0.0, y]) {
            return None;
        }
        let angles: Vec<f64> = (-43..=43).map(|k| (2.0 * k as f64).to_radians()).collect();
        let h = self.support(loads, &angles);
        Some(
            angles
                .iter()
                .zip(h)
                .map(|(t, h)| (h - y * t.sin()) / t.cos())
                .fold(f64::INFINITY, f64::min),
        )
    }
}

/// The drive as the acceleration run shares it, worked here from the setup at one speed:
/// each axle's share of the drive force (the torque split over the loaded radii), the mass
/// each axle's drive spins up (its wheels' I/r² and its share of the engine side's
/// I·i²/r_driven², none while the clutch slips), and the powertrain's drive force.
struct DirectDrive {
    share: [f64; 2],
    rotating_mass_kg: [f64; 2],
    drive_force_n: f64,
}

impl DirectDrive {
    fn at(setup: &setup::Setup, car: &Car, v: f64) -> DirectDrive {
        let p = &setup.powertrain;
        let phi = match p.layout {
            Layout::Rwd => 0.0,
            Layout::Fwd => 1.0,
            Layout::Awd => p.front_torque_fraction,
        };
        let wheels = [&setup.wheels.front, &setup.wheels.rear];
        let r = wheels.map(|w| w.loaded_radius_m);
        let per_radius = phi / r[0] + (1.0 - phi) / r[1];
        let front = phi / r[0] / per_radius;
        let share = [front, 1.0 - front];
        let gear = car.gear_at(v).unwrap();
        let engine_side = if gear.clutch_slips {
            0.0
        } else {
            p.driveline_inertia_kgm2 * (gear.ratio * per_radius).powi(2)
        };
        DirectDrive {
            share,
            rotating_mass_kg: [0, 1].map(|a| {
                2.0 * wheel_inertia_kgm2(wheels[a]) / r[a].powi(2) + share[a] * engine_side
            }),
            drive_force_n: car.drive_force_n(v),
        }
    }
}

/// The largest |a| in direction `direction_deg` at `v` by the direct optimisation: bisection
/// on the magnitude between `bracket` (the lower end feasible, the upper not), with the
/// trim's wheel loads and lateral forces (the yaw balance) and its braking forces (the brake
/// balance). A drive is shared as the acceleration run shares it, worked here again: each
/// axle gives its share of the drive less its spin-up; an axle asked more than it gives spins
/// at its largest drive [`DirectAxle::largest_drive`] (the one that does so at the lower
/// drive first) and the other axle takes the rest, its share of the drive held to the
/// powertrain's.
fn direct_limit(
    setup: &setup::Setup,
    car: &Car,
    v: f64,
    direction_deg: f64,
    bracket: [f64; 2],
) -> f64 {
    direct_limit_of(setup, car, v, direction_deg, bracket, &[0, 1])
}

/// [`direct_limit`] asking only the axles `axles` (0 front, 1 rear) and not the powertrain
/// when it leaves one out: that axle's own limit, at its share of the drive.
fn direct_limit_of(
    setup: &setup::Setup,
    car: &Car,
    v: f64,
    direction_deg: f64,
    bracket: [f64; 2],
    axles: &[usize],
) -> f64 {
    let tyres = Axle::BOTH.map(|axle| AxleTyres::new(setup, axle).chosen());
    let camber = [
        setup.suspension.front.static_camber_rad,
        setup.suspension.rear.static_camber_rad,
    ];
    let axle = [0, 1].map(|i| DirectAxle {
        tyre: &tyres[i],
        gamma: -camber[i],
        pressure_pa: setup.tyres.pressure_bar * 1e5,
        grip: setup.environment.grip_scale,
    });
    let drive = DirectDrive::at(setup, car, v);
    let (sin, cos) = direction_deg.to_radians().sin_cos();
    let feasible = |a: f64| {
        let trim = car.trim(v, a * cos, a * sin);
        let loads = trim.wheel_loads_n;
        let fx: f64 = trim.axle_force_n.iter().map(|f| f[0]).sum();
        if fx <= 0.0 {
            return axles
                .iter()
                .all(|&i| axle[i].can_give(loads[i], trim.axle_force_n[i]));
        }
        let y = trim.axle_force_n.map(|f| f[1]);
        let spin_up = drive.rotating_mass_kg.map(|m| m * a * cos);
        let full = fx + spin_up[0] + spin_up[1];
        let x = [0, 1].map(|i| drive.share[i] * full - spin_up[i]);
        let fits = [0, 1].map(|i| axle[i].can_give(loads[i], [x[i], y[i]]));
        if axles.len() < 2 {
            return fits[axles[0]];
        }
        if fits == [true, true] {
            return full <= drive.drive_force_n;
        }
        if drive.share.contains(&0.0) {
            return false;
        }
        let spins_at = |(i, largest): &(usize, f64)| (largest + spin_up[*i]) / drive.share[*i];
        let first = (0..2)
            .filter(|&i| !fits[i])
            .map(|i| axle[i].largest_drive(loads[i], y[i]).map(|d| (i, d)))
            .collect::<Option<Vec<_>>>()
            .and_then(|s| {
                s.into_iter()
                    .min_by(|p, q| spins_at(p).total_cmp(&spins_at(q)))
            });
        let Some((spinning, largest)) = first else {
            return false;
        };
        let other = 1 - spinning;
        let rest = fx - largest;
        axle[other].can_give(loads[other], [rest, y[other]])
            && (rest + spin_up[other]) / drive.share[other] <= drive.drive_force_n
    };
    let [mut lo, mut hi] = bracket;
    assert!(
        feasible(lo),
        "{v} m/s, {direction_deg}°: {lo} m/s² is not feasible"
    );
    assert!(
        !feasible(hi),
        "{v} m/s, {direction_deg}°: {hi} m/s² is feasible"
    );
    while hi - lo > 1e-5 * hi {
        let mid = 0.5 * (lo + hi);
        if feasible(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

fn compare_with_direct(name: &str, sets: &[&str], points: &[(f64, f64)]) {
    let setup = setup_with(name, sets);
    let car = Car::new(&CarInputs::of(&setup));
    for &(v, direction_deg) in points {
        let (sin, cos) = direction_deg.to_radians().sin_cos();
        let tabulated = largest_acceleration(&car, v, cos, sin)
            .unwrap()
            .magnitude_mps2;
        let bracket = [0.985 * tabulated, 1.01 * tabulated];
        let direct = direct_limit(&setup, &car, v, direction_deg, bracket);
        println!("{name} at {v} m/s, {direction_deg}°: {tabulated} against {direct}");
        assert!(
            relative(tabulated, direct) < 0.005,
            "{name} {sets:?} at {v} m/s, {direction_deg}°: {tabulated} against {direct}"
        );
    }
}

/// The envelope (tabulated wheel envelopes, each axle's force shared in proportion to its
/// wheels' capacities) within 0.5 % of the direct optimisation over the wheels' slips, on a
/// load-sensitive simple MF with downforce and camber.
#[test]
fn envelope_matches_a_direct_optimisation_over_the_slips_simple_mf() {
    compare_with_direct(
        "fs-ev.toml",
        &[
            "tyres.model=simple",
            "suspension.front.anti_roll_bar_nm_per_rad=10000",
        ],
        &[(10.0, 90.0), (20.0, 40.0), (25.0, 200.0), (15.0, 300.0)],
    );
}

/// The same on the team's MF 6.1 slick (combined slip by the MF's own equations) with static
/// camber.
#[test]
fn envelope_matches_a_direct_optimisation_over_the_slips_mf() {
    compare_with_direct(
        "fs-ev.toml",
        &[
            "suspension.front.static_camber_rad=-0.02",
            "suspension.rear.static_camber_rad=-0.01",
        ],
        &[(12.0, 90.0), (22.0, 130.0), (34.0, 270.0), (10.0, 20.0)],
    );
}

/// The built-in car's skidpad is front-limited while its lateral limit at 5 m/s is
/// rear-limited: both hold, at their own speeds. Each axle's own lateral limit by the direct
/// optimisation over the slips (the other axle not asked): at 5 m/s the rear's is the lower,
/// at the skidpad's 12.6 m/s the front's, and there the front's own limit is the skidpad's
/// v²/R. The drag's pitch moment (D·h_cp/L off the front) and the downforce's 45 % front share
/// (against 47 % of the weight) load the rear more with speed; left and right are mirror
/// images (no camber), so both laps are alike.
#[test]
fn the_limiting_axle_changes_with_speed_and_the_skidpad_is_above_the_change() {
    let setup = setup_with("fs-ev.toml", &[]);
    let inputs = CarInputs::of(&setup);
    let car = Car::new(&inputs);
    let l = Limits::of(&inputs);
    let skidpad = l.skidpad.as_ref().unwrap();
    let first = &l.ggv.as_ref().unwrap().speeds[0];
    assert_eq!(first.speed_mps, 5.0);
    assert_eq!(first.lateral.as_ref().unwrap().limited_by, Limiter::Rear);
    assert_eq!(skidpad.left.limited_by, Limiter::Front);
    assert_eq!(skidpad.left, skidpad.right);
    // Each axle alone: the combined limit is feasible for both, 10 % above it for neither.
    let own = |v: f64, axle: usize| {
        let both = largest_acceleration(&car, v, 0.0, 1.0)
            .unwrap()
            .magnitude_mps2;
        direct_limit_of(&setup, &car, v, 90.0, [0.97 * both, 1.1 * both], &[axle])
    };
    let slow = [own(5.0, 0), own(5.0, 1)];
    let v_s = skidpad.left.speed_mps;
    let skid = [own(v_s, 0), own(v_s, 1)];
    println!("own limits, m/s²: 5 m/s {slow:?}, {v_s} m/s {skid:?}");
    assert!(
        slow[1] < slow[0],
        "5 m/s: rear {} not below front {}",
        slow[1],
        slow[0]
    );
    assert!(
        skid[0] < skid[1],
        "{v_s} m/s: front {} not below rear {}",
        skid[0],
        skid[1]
    );
    assert!(
        relative(skidpad.left.lateral_mps2, skid[0]) < 0.005,
        "skidpad {} against the front's own {}",
        skidpad.left.lateral_mps2,
        skid[0]
    );
    // Without the drag (its pitch moment) the rear limits on the skidpad too.
    let no_drag = limits(&with(&["aero.drag_coefficient=0"], &[]));
    assert_eq!(
        no_drag.skidpad.as_ref().unwrap().left.limited_by,
        Limiter::Rear
    );
}

/// The driving limit at a_y = 0 against the acceleration run (`accel::simulate`, the second
/// method: its own tyre curves, slip searches and powertrain) at the speeds from 5 to 12 m/s
/// the run passes, within 0.5 %: each of its samples is the balance of the car at that speed with the slip at
/// the tyre's peak (slip_mode = "peak"), the same wheel loads for the same aₓ. On the AWD
/// car the front axle spins at its limit while the powertrain's torque limits (the rear's
/// share); on the RWD car the rear's tyres limit; with the AWD car's final drive doubled on a
/// flat torque curve without the power cap, both axles' tyres do. Samples in a shift or in another gear than the one that gives the most
/// drive at their speed are left out, and so are those where the powertrain limits and its
/// torque at the run's engine speed is not its torque at the rolling wheels' (on the power
/// cap, or on a sloping torque curve): the run's engine turns faster than the rolling wheels
/// by their slip, which the steady car leaves out (`car::powertrain`; the run's drive is 1.6 %
/// below it at 16 m/s on the built-in car's power cap, 1.2 % above it at 12 m/s on the
/// combustion car's rising torque curve).
#[test]
fn the_driving_limit_is_the_acceleration_run_s_at_the_same_speed() {
    let cases: [(&str, &[&str], Limiter); 3] = [
        ("fs-ev.toml", &[], Limiter::Powertrain),
        ("fs-combustion.toml", &[], Limiter::Rear),
        (
            "fs-ev.toml",
            &[
                "powertrain.final_drive_ratio=23",
                "powertrain.torque_nm=[84, 84, 84, 84, 84]",
                "powertrain.power_cap_kw=2000",
            ],
            Limiter::Rear,
        ),
    ];
    for (name, sets, limiter) in cases {
        let setup = setup_with(name, sets);
        let inputs = CarInputs::of(&setup);
        let car = Car::new(&inputs);
        let accel = AccelInputs::of(&setup, inputs.tyres.clone());
        let run = simulate(&accel, 0.001, 150.0, 0.0);
        let shifting = |t: f64| {
            run.shifts
                .iter()
                .any(|s| t >= s.t_s && t <= s.t_s + setup.powertrain.shift_time_s)
        };
        let mut compared = 0;
        for target in [5.0, 6.0, 7.0, 8.0, 10.0, 12.0] {
            let Some(sample) = run.samples.iter().find(|s| s.v_mps >= target) else {
                continue;
            };
            let v = sample.v_mps;
            let best_gear = car.gear_at(v).map(|g| g.index + 1);
            if shifting(sample.t_s) || best_gear != Some(sample.gear) {
                continue;
            }
            let limit = largest_acceleration(&car, v, 1.0, 0.0).unwrap();
            let p = &setup.powertrain;
            let torque = |rpm: f64| {
                let full = interpolate(&p.torque_rpm, &p.torque_nm, rpm);
                let cap = p
                    .power_cap_kw
                    .map_or(f64::INFINITY, |kw| kw * 1e3 / (rpm * TAU / 60.0));
                full.min(cap)
            };
            let rolling_rpm = car.gear_at(v).unwrap().rpm;
            if limit.limited_by == Limiter::Powertrain
                && relative(torque(sample.rpm), torque(rolling_rpm)) > 1e-9
            {
                continue;
            }
            println!(
                "{name} {sets:?} at {v:.3} m/s: {} against the run's {} m/s² ({})",
                limit.magnitude_mps2,
                sample.a_mps2,
                limit.limited_by.name()
            );
            assert!(
                relative(limit.magnitude_mps2, sample.a_mps2) < 0.005,
                "{name} {sets:?} at {v} m/s: {} against the run's {}",
                limit.magnitude_mps2,
                sample.a_mps2
            );
            if v < 10.0 {
                assert_eq!(limit.limited_by, limiter, "{name} {sets:?} at {v} m/s");
            }
            compared += 1;
        }
        assert!(compared >= 3, "{name} {sets:?}: {compared} speeds compared");
    }
}

/// Every shipped setup has every figure, and older setups without the new keys take the
/// defaults.
#[test]
fn shipped_setups_have_every_figure_and_old_setups_take_the_defaults() {
    for name in ["fs-ev.toml", "fs-combustion.toml", "audi-r8-ride.toml"] {
        let l = Limits::of(&CarInputs::of(&setup_with(name, &[])));
        for table in &l.tables {
            for row in &table.rows {
                assert!(
                    row.iter().all(|c| !matches!(c, Cell::Missing { .. })),
                    "{name}: {} has a missing cell",
                    table.id
                );
            }
        }
        let json = l.json();
        assert!(json["skidpad"]["time_s"].as_f64().unwrap() > 3.0);
        assert_eq!(json["ggv"]["speeds_mps"].as_array().unwrap().len(), 20);
        assert_eq!(json["ggv"]["envelope"].as_array().unwrap().len(), 20 * 36);
    }
    let audi = setup_with("audi-r8-ride.toml", &[]);
    assert_eq!(audi.suspension.roll_centre_heights_m(), [0.03, 0.05]);
    assert_eq!(audi.suspension.front.anti_roll_bar_nm_per_rad, 0.0);
    assert_eq!(audi.suspension.rear.static_camber_rad, 0.0);
    assert_eq!(audi.brakes.front_share, 0.65);
    assert_eq!(audi.events.skidpad_radius_m, 9.125);
}

/// Keys the car reads, each with its own range from the field table.
const CAR_KEYS: [&str; 18] = [
    "vehicle.mass_kg",
    "vehicle.cg_height_m",
    "vehicle.wheelbase_m",
    "vehicle.front_weight_fraction",
    "vehicle.track_front_m",
    "vehicle.track_rear_m",
    "aero.downforce_coefficient",
    "aero.drag_coefficient",
    "aero.front_balance_fraction",
    "environment.grip_scale",
    "suspension.front.anti_roll_bar_nm_per_rad",
    "suspension.rear.roll_centre_height_m",
    "suspension.front.static_camber_rad",
    "brakes.front_share",
    "events.skidpad_radius_m",
    "powertrain.front_torque_fraction",
    "powertrain.final_drive_ratio",
    "tyres.pressure_bar",
];

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(24))]

    /// Random in-range values of the keys the car reads, on each tyre model: no panic, and
    /// every figure a number or missing with a reason of the model's, never a NaN.
    #[test]
    fn random_cars_give_numbers_or_reasons(
        picks in proptest::collection::vec((0usize..CAR_KEYS.len(), 0.0f64..=1.0), 1..6),
        model in 0usize..4,
    ) {
        let mut sets = vec![format!(
            "tyres.model={}",
            ["mf", "simple", "fiala", "brush"][model]
        )];
        for (k, t) in picks {
            let key = CAR_KEYS[k];
            let Some(setup::Kind::Real { min, max, .. }) = setup::field(key).map(|f| &f.kind) else {
                panic!("{key} is a number");
            };
            sets.push(format!("{key}={}", min + t * (max - min)));
        }
        let sets: Vec<&str> = sets.iter().map(String::as_str).collect();
        let overrides: Vec<Override> = sets.iter().map(|s| s.parse().unwrap()).collect();
        if let Ok(file) = setup::load(&common::setup_path("fs-ev.toml"), &overrides) {
            let l = Limits::of(&CarInputs::of(&file.setup));
            for table in &l.tables {
                for cell in table.rows.iter().flatten() {
                    if let Cell::Missing { missing } = cell {
                        proptest::prop_assert!(
                            !missing.contains("not finite"),
                            "{sets:?}: {} has a non-finite value", table.id
                        );
                    }
                }
            }
        }
    }
}

/// At its steady speed the skidpad asks the powertrain only for the drive that holds drag and
/// rolling resistance, which every final drive here gives: the gearing moves the top speed
/// (and with it the largest load a wheel can carry, which the wheel envelopes' loads were
/// once spread over) but not the skidpad time, to the skidpad search's tolerance (1e-9 m/s).
#[test]
fn the_skidpad_time_does_not_depend_on_the_gearing() {
    let time = |ratio: &str| {
        let sets = [format!("powertrain.final_drive_ratio={ratio}")];
        let skidpad = limits(&sets).skidpad.unwrap();
        (skidpad.left.time_s, skidpad.right.time_s)
    };
    let base = time("11.5");
    for ratio in ["9", "11.6", "14"] {
        let other = time(ratio);
        assert!(
            relative(other.0, base.0) < 1e-9 && relative(other.1, base.1) < 1e-9,
            "final drive {ratio}: {other:?} against {base:?}"
        );
    }
}

/// The car is its own mirror image: the right wheel is the left's mirror (an asymmetric
/// tyre's shifts point the same way, inward or outward, on both) at the same camber, and the
/// load transfer is the same either way, so a right turn asks of each axle what the left turn
/// asks, the wheels swapped. On the MF 6.1 reference tyre (horizontal and vertical shifts:
/// a side force at zero slip) with static camber, every trim at (v, aₓ, −a_y) is the one at
/// (v, aₓ, a_y) exactly, and so is the lateral limit: the lap envelope and the g-g-V work out
/// the left turns and take the right turns as theirs.
#[test]
fn a_right_turn_is_the_left_turn_mirrored_even_on_an_asymmetric_tyre() {
    let Some(tir) = common::shared("reference/tyre/MagicFormula61_Parameters.tir") else {
        return;
    };
    let tir = tir.to_str().unwrap();
    let setup = setup_with(
        "fs-ev.toml",
        &[
            &format!("tyres.front.tir={tir}"),
            &format!("tyres.rear.tir={tir}"),
            "suspension.front.static_camber_rad=-0.02",
            "suspension.rear.static_camber_rad=-0.01",
        ],
    );
    let tyre = AxleTyres::new(&setup, Axle::Front).chosen();
    let [_, fy] = wheel_force(&tyre, 1000.0, 0.0, setup.tyres.pressure_bar * 1e5, 0.0, 0.0);
    assert!(fy.abs() > 1.0, "the tyre's side force at zero slip, {fy} N");
    let car = Car::new(&CarInputs::of(&setup));
    for v in [3.0, 12.0, 25.0] {
        for ax in [-12.0, -3.0, 0.0, 2.0, 8.0] {
            for ay in [0.5, 5.0, 12.0, 18.0, 30.0] {
                let (left, right) = (car.trim(v, ax, ay), car.trim(v, ax, -ay));
                assert_eq!(left.limit(), right.limit(), "{v} m/s, ({ax}, {ay}) m/s²");
                assert_eq!(left.grip_utilisation(), right.grip_utilisation());
                assert_eq!(left.spinning, right.spinning);
            }
        }
        assert_eq!(
            largest_acceleration(&car, v, 0.0, 1.0),
            largest_acceleration(&car, v, 0.0, -1.0)
        );
    }
}

/// The MF takes no load above its FZMAX (the team's slick: 2.5 kN): its forces there are
/// FZMAX's, and so is the envelope, whose load grid ends on FZMAX instead of smoothing over the
/// kink. Its lateral capacity is the tyre's pure-slip peak (a fine scan of α to 0.6 rad) to
/// 0.1 % just below the clip, at it and above it, where a wheel of the built-in car runs at its
/// top speed.
#[test]
fn above_the_mfs_largest_load_the_envelope_is_the_clips() {
    use trackside::car::envelope::WheelEnvelope;
    let setup = setup_with("fs-ev.toml", &[]);
    let tyre = AxleTyres::new(&setup, Axle::Front).chosen();
    let Tyre::Mf(mf) = &tyre else {
        panic!("the built-in car runs on its MF slick");
    };
    let fz_max = mf.coefficients.fzmax;
    assert_eq!(fz_max, 2500.0);
    let pressure = setup.tyres.pressure_bar * 1e5;
    let envelope = WheelEnvelope::new(&tyre, 0.0, pressure, 1.0, 6000.0);
    let lateral_peak = |fz: f64| {
        (1..=20000)
            .map(|k| wheel_force(&tyre, fz, 0.0, pressure, 0.0, 0.6 * k as f64 / 20000.0)[1])
            .fold(0.0, |a: f64, f| a.max(f.abs()))
    };
    for fz in [2300.0, 2450.0, 2500.0, 3000.0, 4500.0] {
        let capacity = envelope.capacity_n(PI / 2.0, fz);
        let peak = lateral_peak(fz);
        assert!(
            relative(capacity, peak) < 1e-3,
            "{fz} N: {capacity} against the tyre's {peak}"
        );
    }
    assert_eq!(lateral_peak(4500.0), lateral_peak(fz_max));
    assert_eq!(
        envelope.capacity_n(PI / 2.0, 4500.0),
        envelope.capacity_n(PI / 2.0, fz_max)
    );
}

/// Fiala has no combined slip: its envelope is the friction ellipse of its pure-slip peaks
/// (found here by a fine scan), and the grip scale scales the whole envelope.
#[test]
fn fiala_envelope_is_the_ellipse_of_its_pure_slip_peaks() {
    use trackside::car::envelope::WheelEnvelope;
    let setup = setup_with("fs-ev.toml", &[]);
    let tyre = Tyre::Fiala(AxleTyres::new(&setup, Axle::Front).matched().fiala);
    let pressure = 0.83e5;
    let envelope = WheelEnvelope::new(&tyre, 0.0, pressure, 1.0, 3000.0);
    let scaled = WheelEnvelope::new(&tyre, 0.0, pressure, 0.7, 3000.0);
    for fz in [400.0, 800.0, 1500.0] {
        let peak = |axis: usize| {
            (1..=20000)
                .map(|k| {
                    let s = 0.5 * k as f64 / 20000.0;
                    let f = match axis {
                        0 => wheel_force(&tyre, fz, 0.0, pressure, s, 0.0),
                        _ => wheel_force(&tyre, fz, 0.0, pressure, 0.0, s),
                    };
                    f[axis].abs()
                })
                .fold(0.0, f64::max)
        };
        let (x, y) = (peak(0), peak(1));
        for angle_deg in [0.0f64, 30.0, 45.0, 100.0, 225.0] {
            let (sin, cos) = angle_deg.to_radians().sin_cos();
            let ellipse = 1.0 / ((cos / x).powi(2) + (sin / y).powi(2)).sqrt();
            let capacity = envelope.capacity_n(angle_deg.to_radians(), fz);
            // Linear between the table's 5° directions and cubic between its loads.
            assert!(
                relative(capacity, ellipse) < 2e-3,
                "{fz} N, {angle_deg}°: {capacity} against {ellipse}"
            );
            let ratio = scaled.capacity_n(angle_deg.to_radians(), fz) / capacity;
            assert!((ratio - 0.7).abs() < 1e-12);
        }
    }
}
