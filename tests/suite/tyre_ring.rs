//! The in-plane rigid ring against closed forms: the free sidewall modes and
//! the in-contact vertical mode by their periods, the static series stiffnesses, the series
//! chain's relaxation length after a step in slip, the steady force it settles on (linear tyre
//! and the team's Magic Formula), and a model that stays finite at standstill and in lift-off.

use crate::common;

use std::f64::consts::TAU;

use trackside::tyre::Operating;
use trackside::tyre::mf::MagicFormula;
use trackside::tyre::ring::{Ring, RingSample, RingState};
use trackside::tyre::tir::PropertyFile;

/// Damping ratio the damped rings give each sidewall mode.
const ZETA: f64 = 0.05;

/// A damper of ratio `zeta` for stiffness `c` on mass `m`, N·s/m (or N·m·s/rad).
fn damper(zeta: f64, c: f64, m: f64) -> f64 {
    2.0 * zeta * (c * m).sqrt()
}

/// An FS slick (16x7.5-10) at 700 N, with sidewall damping ratio `zeta` and residual damping
/// d_r = 0.5 ms when `zeta` > 0.
fn fs_slick(zeta: f64) -> Ring {
    let (m, i, cb, cw, crz) = (2.4, 0.066, 730e3, 27e3, 158e3);
    Ring {
        belt_mass_kg: m,
        belt_inertia_kgm2: i,
        sidewall_x_n_per_m: cb,
        sidewall_z_n_per_m: cb,
        sidewall_windup_nm_per_rad: cw,
        damping_x_ns_per_m: damper(zeta, cb, m),
        damping_z_ns_per_m: damper(zeta, cb, m),
        damping_windup_nms_per_rad: damper(zeta, cw, i),
        residual_z_n_per_m: crz,
        residual_damping_z_ns_per_m: if zeta > 0.0 { 0.5e-3 * crz } else { 0.0 },
        contact_lag_m: 0.03,
        slip_stiffness_n: 23_800.0,
        static_load_n: 700.0,
        loaded_radius_m: 0.198,
        rolling_radius_m: 0.201,
        rolling_radius_per_n: -1.5e-6,
    }
}

/// The property file's in-plane and wind-up frequencies of the car tyre, Hz.
const CAR_FREQ_LONG: f64 = 80.0;
const CAR_FREQ_WINDUP: f64 = 70.0;

/// A passenger-car tyre at 4 kN whose sidewalls are built from FREQ_LONG and FREQ_WINDUP.
fn car_tyre(zeta: f64) -> Ring {
    let (m, i, crz) = (7.0, 0.6, 600e3);
    let cb = m * (TAU * CAR_FREQ_LONG).powi(2);
    let cw = i * (TAU * CAR_FREQ_WINDUP).powi(2);
    Ring {
        belt_mass_kg: m,
        belt_inertia_kgm2: i,
        sidewall_x_n_per_m: cb,
        sidewall_z_n_per_m: cb,
        sidewall_windup_nm_per_rad: cw,
        damping_x_ns_per_m: damper(zeta, cb, m),
        damping_z_ns_per_m: damper(zeta, cb, m),
        damping_windup_nms_per_rad: damper(zeta, cw, i),
        residual_z_n_per_m: crz,
        residual_damping_z_ns_per_m: if zeta > 0.0 { 0.5e-3 * crz } else { 0.0 },
        contact_lag_m: 0.05,
        slip_stiffness_n: 80_000.0,
        static_load_n: 4000.0,
        loaded_radius_m: 0.29,
        rolling_radius_m: 0.30,
        rolling_radius_per_n: -1e-6,
    }
}

fn flat(_: f64) -> (f64, f64) {
    (0.0, 0.0)
}

/// A road one metre below the tyre: never touched.
fn far_below(_: f64) -> (f64, f64) {
    (-1.0, 0.0)
}

/// The rim spin that gives the slip ratio κ at speed V: Ω·r_e = V·(1 + κ).
fn spin(ring: &Ring, speed_mps: f64, kappa: f64) -> f64 {
    speed_mps * (1.0 + kappa) / ring.rolling_radius_m
}

/// The series chain's compliance per unit force, m/N, for slip stiffness `kxk`: the sidewall, the
/// wind-up (Fx at r_l turns the belt, which moves the contact point by r_e) and the patch.
fn series_compliance(ring: &Ring, kxk: f64) -> f64 {
    1.0 / ring.sidewall_x_n_per_m
        + ring.loaded_radius_m * ring.rolling_radius_m / ring.sidewall_windup_nm_per_rad
        + ring.contact_lag_m / kxk
}

/// The brief's form of the same, with r_l² for the wind-up.
fn series_compliance_rl2(ring: &Ring, kxk: f64) -> f64 {
    1.0 / ring.sidewall_x_n_per_m
        + ring.loaded_radius_m.powi(2) / ring.sidewall_windup_nm_per_rad
        + ring.contact_lag_m / kxk
}

/// The mean period of `signal`, s, from its upward zero crossings (interpolated).
fn period_s(samples: &[RingSample], signal: impl Fn(&RingSample) -> f64) -> f64 {
    let crossings: Vec<f64> = samples
        .windows(2)
        .filter_map(|w| {
            let (a, b) = (signal(&w[0]), signal(&w[1]));
            (a < 0.0 && b >= 0.0).then(|| w[0].t_s + a / (a - b) * (w[1].t_s - w[0].t_s))
        })
        .collect();
    assert!(crossings.len() > 10, "{} crossings", crossings.len());
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

/// Where `signal` first reaches `level` (a positive level), by distance, m.
fn distance_to(samples: &[RingSample], level: f64, signal: impl Fn(&RingSample) -> f64) -> f64 {
    let k = samples
        .iter()
        .position(|p| signal(p) >= level)
        .expect("the level is reached");
    let (a, b) = (&samples[k - 1], &samples[k]);
    a.s_m + (level - signal(a)) / (signal(b) - signal(a)) * (b.s_m - a.s_m)
}

fn finite(p: &RingSample) -> bool {
    [
        p.t_s,
        p.s_m,
        p.fx_axle_n,
        p.fz_axle_n,
        p.windup_nm,
        p.fx_contact_n,
        p.fz_contact_n,
        p.kappa_contact,
    ]
    .iter()
    .all(|v| v.is_finite())
}

fn team_tyre() -> MagicFormula {
    let path = common::root().join("assets/tyres/fs-slick-16x7.5-10.tir");
    MagicFormula::from_file(&PropertyFile::read(&path).unwrap()).unwrap()
}

/// The team tyre's pure Fx at slip κ and load Fz, rolling at V.
fn mf_fx(mf: &MagicFormula, speed_mps: f64, kappa: f64, fz_n: f64) -> f64 {
    mf.pure_longitudinal_force(&Operating {
        fz_n,
        kappa,
        alpha_rad: 0.0,
        gamma_rad: 0.0,
        vx_mps: speed_mps,
        pressure_pa: None,
    })
}

#[test]
fn free_belt_vibrates_at_the_sidewall_frequencies() {
    for (name, ring, expected) in [
        {
            let r = fs_slick(0.0);
            let long = (r.sidewall_x_n_per_m / r.belt_mass_kg).sqrt() / TAU;
            let windup = (r.sidewall_windup_nm_per_rad / r.belt_inertia_kgm2).sqrt() / TAU;
            ("FS slick", r, [long, long, windup])
        },
        (
            "car",
            car_tyre(0.0),
            [CAR_FREQ_LONG, CAR_FREQ_LONG, CAR_FREQ_WINDUP],
        ),
    ] {
        let computed = ring.free_frequencies_hz();
        for (c, e) in computed.iter().zip(expected) {
            assert!(
                (c / e - 1.0).abs() < 1e-12,
                "{name}: {computed:?} {expected:?}"
            );
        }
        // Rim fixed, no road, undamped: displaced and let go, the three modes are apart.
        let start = RingState {
            x_m: 1e-3,
            z_m: 1e-3,
            windup_rad: 1e-3,
            ..RingState::default()
        };
        let samples = ring
            .roll_from(start, 0.0, 0.0, 0.5, far_below, |k, _| 3e4 * k)
            .unwrap()
            .samples;
        assert!(
            samples
                .iter()
                .all(|p| p.fz_contact_n == 0.0 && p.fx_contact_n == 0.0)
        );
        let measured = [
            1.0 / period_s(&samples, |p| p.fx_axle_n),
            1.0 / period_s(&samples, |p| p.fz_axle_n),
            1.0 / period_s(&samples, |p| p.windup_nm),
        ];
        eprintln!("{name}: measured {measured:?} Hz, expected {expected:?} Hz");
        for (m, e) in measured.iter().zip(expected) {
            assert!(
                (m / e - 1.0).abs() < 5e-3,
                "{name}: {measured:?} {expected:?}"
            );
        }
    }
}

#[test]
fn belt_on_the_road_vibrates_at_the_in_contact_vertical_frequency() {
    let ring = fs_slick(0.0);
    let expected =
        ((ring.sidewall_z_n_per_m + ring.residual_z_n_per_m) / ring.belt_mass_kg).sqrt() / TAU;
    assert!((ring.vertical_contact_frequency_hz() / expected - 1.0).abs() < 1e-12);
    // Pressed 0.5 mm further up than at rest: the residual spring stays compressed throughout.
    let mut start = ring.static_state();
    start.z_m += 0.5e-3;
    let samples = ring
        .roll_from(start, 0.0, 0.0, 0.5, flat, |k, _| 3e4 * k)
        .unwrap()
        .samples;
    assert!(samples.iter().all(|p| p.fz_contact_n > 0.0));
    let measured = 1.0 / period_s(&samples, |p| p.fz_axle_n - ring.static_load_n);
    eprintln!("in contact: measured {measured} Hz, expected {expected} Hz");
    assert!((measured / expected - 1.0).abs() < 5e-3);
}

#[test]
fn turned_slowly_at_standstill_the_rim_meets_the_series_longitudinal_stiffness() {
    let ring = fs_slick(ZETA);
    let kxk = 23_800.0;
    // The rim turns 2.5 mrad/s: its contact point moves r_e·Ω·t, 0.5 mm in the second.
    let omega = 2.5e-3;
    let samples = ring
        .roll(0.0, omega, 1.0, flat, |k, _| kxk * k)
        .unwrap()
        .samples;
    let (mid, last) = (&samples[samples.len() / 2], &samples[samples.len() - 1]);
    let measured =
        (last.fx_axle_n - mid.fx_axle_n) / (ring.rolling_radius_m * omega * (last.t_s - mid.t_s));
    let exact = 1.0 / series_compliance(&ring, kxk);
    let brief = 1.0 / series_compliance_rl2(&ring, kxk);
    eprintln!("static cx: measured {measured} N/m, r_l·r_e form {exact}, r_l² form {brief}");
    assert!((measured / exact - 1.0).abs() < 1e-3);
    assert!((measured / brief - 1.0).abs() < 1e-2);
    let (_, cx) = ring.static_stiffnesses(kxk);
    assert!((cx / exact - 1.0).abs() < 1e-12);
    // The wind-up carries the same force at the loaded radius.
    assert!((-last.windup_nm / (ring.loaded_radius_m * last.fx_axle_n) - 1.0).abs() < 1e-3);
}

#[test]
fn on_a_flat_road_the_static_state_carries_the_static_load_and_a_raised_road_adds_cz_delta() {
    let ring = fs_slick(ZETA);
    let f0 = ring.static_load_n;
    let speed = 10.0;
    let free = spin(&ring, speed, 0.0);
    let rolled = ring
        .roll(speed, free, 0.2, flat, |k, _| 23_800.0 * k)
        .unwrap()
        .samples;
    for p in &rolled {
        assert!((p.fz_axle_n / f0 - 1.0).abs() < 1e-12, "{p:?}");
        assert!((p.fz_contact_n / f0 - 1.0).abs() < 1e-12, "{p:?}");
        assert!(p.fx_axle_n.abs() < 1e-9, "{p:?}");
    }
    // The road rises by δ over 1 m (a half cosine), then stays: Fz grows by c_z·δ.
    let (delta, length) = (2e-3, 1.0);
    let ramp = move |s: f64| {
        if s < length {
            let phase = std::f64::consts::PI * s / length;
            let slope = 0.5 * delta * std::f64::consts::PI / length * phase.sin();
            (0.5 * delta * (1.0 - phase.cos()), slope.atan())
        } else {
            (delta, 0.0)
        }
    };
    let samples = ring
        .roll(5.0, spin(&ring, 5.0, 0.0), 0.6, ramp, |k, _| 23_800.0 * k)
        .unwrap()
        .samples;
    let cz = 1.0 / (1.0 / ring.sidewall_z_n_per_m + 1.0 / ring.residual_z_n_per_m);
    let last = samples.last().unwrap();
    eprintln!(
        "raised road: ΔFz {} N, c_z·δ {} N",
        last.fz_axle_n - f0,
        cz * delta
    );
    assert!(((last.fz_axle_n - f0) / (cz * delta) - 1.0).abs() < 1e-2);
    assert!(((last.fz_contact_n - f0) / (cz * delta) - 1.0).abs() < 1e-2);
    let (computed, _) = ring.static_stiffnesses(23_800.0);
    assert!((computed / cz - 1.0).abs() < 1e-12);
}

#[test]
fn a_slip_step_at_low_speed_relaxes_over_the_series_relaxation_length() {
    let ring = fs_slick(ZETA);
    let (kxk, kappa, speed) = (23_800.0, 0.01, 1.0);
    let sigma = kxk * series_compliance(&ring, kxk);
    let sigma_brief = kxk * series_compliance_rl2(&ring, kxk);
    let samples = ring
        .roll(
            speed,
            spin(&ring, speed, kappa),
            8.0 * sigma / speed,
            flat,
            |k, _| kxk * k,
        )
        .unwrap()
        .samples;
    let steady = kxk * kappa;
    let d63 = distance_to(&samples, (1.0 - (-1.0f64).exp()) * steady, |p| p.fx_axle_n);
    eprintln!("63 % at {d63} m; σ {sigma} m (r_l·r_e), {sigma_brief} m (r_l²)");
    assert!((d63 / sigma - 1.0).abs() < 0.03);
    assert!((d63 / sigma_brief - 1.0).abs() < 0.03);
}

#[test]
fn at_any_speed_a_slip_step_settles_on_the_steady_force() {
    for (name, ring, kxk) in [
        ("FS slick", fs_slick(ZETA), 23_800.0),
        ("car", car_tyre(ZETA), 80_000.0),
    ] {
        let kappa = 0.01;
        let sigma = kxk * series_compliance(&ring, kxk);
        for speed in [1.0, 10.0, 30.0] {
            let samples = ring
                .roll(
                    speed,
                    spin(&ring, speed, kappa),
                    20.0 * sigma / speed + 0.3,
                    flat,
                    |k, _| kxk * k,
                )
                .unwrap()
                .samples;
            let steady = kxk * kappa;
            let last = samples.last().unwrap();
            let torque = -last.windup_nm / ring.loaded_radius_m;
            eprintln!(
                "{name} at {speed} m/s: Fx axle {} contact {} torque/r_l {} steady {steady}",
                last.fx_axle_n, last.fx_contact_n, torque
            );
            for f in [last.fx_axle_n, last.fx_contact_n, torque] {
                assert!(
                    (f / steady - 1.0).abs() < 1e-3,
                    "{name} at {speed}: {last:?}"
                );
            }
            assert!((last.kappa_contact / kappa - 1.0).abs() < 1e-3);
        }
    }
}

#[test]
fn with_the_team_magic_formula_a_slip_step_settles_on_the_steady_force() {
    let mf = team_tyre();
    let ring = fs_slick(ZETA);
    let (speed, kappa) = (15.0, 0.03);
    let samples = ring
        .roll(speed, spin(&ring, speed, kappa), 0.3, flat, |k, fz| {
            mf_fx(&mf, speed, k, fz)
        })
        .unwrap()
        .samples;
    let steady = mf_fx(&mf, speed, kappa, ring.static_load_n);
    let last = samples.last().unwrap();
    eprintln!(
        "MF step: Fx axle {} N, steady MF {steady} N",
        last.fx_axle_n
    );
    assert!((last.fx_axle_n / steady - 1.0).abs() < 5e-3);
}

#[test]
fn at_standstill_nothing_is_nan_or_infinite() {
    let mf = team_tyre();
    let ring = fs_slick(ZETA);
    // Parked: the static state stays.
    let parked = ring
        .roll(0.0, 0.0, 0.5, flat, |k, fz| mf_fx(&mf, 0.0, k, fz))
        .unwrap()
        .samples;
    assert!(parked.iter().all(finite));
    let last = parked.last().unwrap();
    assert!((last.fz_axle_n / ring.static_load_n - 1.0).abs() < 1e-12);
    assert!(last.fx_axle_n.abs() < 1e-9);
    // Spun at standstill: the deflection grows without bound, the force stays finite.
    for fx in [
        &(|k: f64, fz: f64| mf_fx(&mf, 0.0, k, fz)) as &dyn Fn(f64, f64) -> f64,
        &|k: f64, _| 23_800.0 * k,
    ] {
        let spun = ring.roll(0.0, 20.0, 0.5, flat, fx).unwrap().samples;
        assert!(spun.iter().all(finite));
    }
}

#[test]
fn a_dip_deeper_than_the_static_deflection_lifts_the_belt_off() {
    let ring = fs_slick(ZETA);
    let deflection =
        ring.static_load_n * (1.0 / ring.sidewall_z_n_per_m + 1.0 / ring.residual_z_n_per_m);
    // A 15 mm dip (about three static deflections) 0.3 m long, from s = 0.5 m.
    let (depth, start, length) = (15e-3, 0.5, 0.3);
    assert!(depth > 2.0 * deflection);
    let dip = move |s: f64| {
        if (start..start + length).contains(&s) {
            let phase = TAU * (s - start) / length;
            let slope = -0.5 * depth * TAU / length * phase.sin();
            (-0.5 * depth * (1.0 - phase.cos()), slope.atan())
        } else {
            (0.0, 0.0)
        }
    };
    let mf = team_tyre();
    let speed = 10.0;
    let samples = ring
        .roll(speed, spin(&ring, speed, 0.02), 0.3, dip, |k, fz| {
            mf_fx(&mf, speed, k, fz)
        })
        .unwrap()
        .samples;
    assert!(samples.iter().all(finite));
    assert!(samples.iter().all(|p| p.fz_contact_n >= 0.0));
    let airborne: Vec<_> = samples.iter().filter(|p| p.fz_contact_n == 0.0).collect();
    eprintln!(
        "lift-off over {} of {} samples",
        airborne.len(),
        samples.len()
    );
    assert!(!airborne.is_empty());
    assert!(airborne.iter().all(|p| p.fx_contact_n == 0.0));
    let last = samples.last().unwrap();
    assert!((last.fz_contact_n / ring.static_load_n - 1.0).abs() < 1e-2);
}

#[test]
fn the_step_resolves_the_fastest_mode_and_the_contact_lag() {
    let ring = fs_slick(ZETA);
    // The FS slick's fastest mode is the wind-up held by the sticking patch as well:
    // √((27 000 + r_l·r_e·Kxκ/σ_c)/0.066)/2π = 150 Hz.
    let patch = 23_800.0 / 0.03;
    let windup_hz = ((27e3 + 0.198 * 0.201 * patch) / 0.066_f64).sqrt() / TAU;
    let at_rest = ring.step_s(0.0);
    assert!(
        (at_rest * 40.0 * windup_hz - 1.0).abs() < 1e-12,
        "{at_rest}"
    );
    // At 30 m/s the lag time 0.03/30 = 1 ms takes 8 steps.
    assert!((ring.step_s(30.0) - 1e-3 / 8.0).abs() < 1e-15);
    // A soft tyre is held to 0.5 ms.
    let soft = Ring {
        sidewall_x_n_per_m: 1e3,
        sidewall_z_n_per_m: 1e3,
        sidewall_windup_nm_per_rad: 1e2,
        residual_z_n_per_m: 1e3,
        slip_stiffness_n: 1.0,
        ..ring
    };
    assert_eq!(soft.step_s(0.0), 0.5e-3);
}

/// The mean wall time of a 1 s run, over 200 runs.
fn time_run(
    ring: &Ring,
    speed_mps: f64,
    omega_radps: f64,
    fx: impl Fn(f64, f64) -> f64 + Copy,
) -> std::time::Duration {
    let runs = 200;
    let started = std::time::Instant::now();
    let total: f64 = (0..runs)
        .map(|_| {
            let samples = ring
                .roll(speed_mps, omega_radps, 1.0, flat, fx)
                .unwrap()
                .samples;
            samples.last().map_or(0.0, |p| p.fx_axle_n)
        })
        .sum();
    assert!(total.is_finite());
    started.elapsed() / runs
}

#[test]
#[ignore = "timing: cargo test --release --test suite tyre_ring:: -- --ignored --nocapture"]
fn one_second_with_the_magic_formula() {
    let mf = team_tyre();
    let ring = fs_slick(ZETA);
    let speed = 15.0;
    let omega = spin(&ring, speed, 0.03);
    let with_mf = time_run(&ring, speed, omega, |k, fz| mf_fx(&mf, speed, k, fz));
    let linear = time_run(&ring, speed, omega, |k, _| 23_800.0 * k);
    let started = std::time::Instant::now();
    let calls = 100_000;
    let sum: f64 = (0..calls)
        .map(|i| mf_fx(&mf, speed, 0.03 + 1e-9 * i as f64, 700.0))
        .sum();
    let per_call = started.elapsed() / calls;
    eprintln!(
        "1 s at {speed} m/s: step {:.4} ms, {} steps; {with_mf:?} per run with the MF, \
         {linear:?} with a linear tyre; one MF Fx {per_call:?} ({sum:.0})",
        ring.step_s(speed) * 1e3,
        (1.0 / ring.step_s(speed)).ceil()
    );
}
