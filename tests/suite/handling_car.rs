//! The handling analysis on the quasi-steady car (`src/handling/loaded.rs`, `roll_study.rs`):
//! the lateral limit and the understeer gradient at 1 g against closed forms of the simple
//! Magic Formula with the textbook load transfer, worked here; the roll-stiffness study against
//! the analysis of setups whose anti-roll bars give the study's end shares; the g-g-V.

use crate::common;

use std::f64::consts::PI;

use trackside::car::{CarInputs, Limits};
use trackside::derived::{G, air_density_kg_m3};
use trackside::handling::nonlinear::LimitAxle;
use trackside::handling::{Handling, HandlingInputs, RollStudy};
use trackside::setup::{self, Override, Setup};
use trackside::tyre::axle::{Axle, AxleTyres};

/// fs-ev, `sets` applied (`KEY=VALUE`, as `--set`).
fn setup_with(sets: &[&str]) -> Setup {
    let overrides: Vec<Override> = sets.iter().map(|s| s.parse().unwrap()).collect();
    setup::load(&common::setup_path("fs-ev.toml"), &overrides)
        .unwrap()
        .setup
}

fn inputs(setup: &Setup) -> HandlingInputs {
    let tyres = Axle::BOTH.map(|a| AxleTyres::new(setup, a).chosen());
    HandlingInputs::of(setup, tyres)
}

/// The simple MF of fs-ev (B 12, C 1.5, E 0, no shifts, μ0 1.6 at 700 N, load sensitivity
/// −0.12), whose peak is at the same slip at every load.
const SIMPLE: &str = "tyres.model=simple";
const B: f64 = 12.0;
const C: f64 = 1.5;
const MU0: f64 = 1.6;
const SENSITIVITY: f64 = -0.12;
const FZ0: f64 = 700.0;

/// fs-ev's numbers: mass, CG height, wheelbase, front weight share, roll centres, springs
/// (ride frequency on the sprung mass, 30 kg unsprung per axle), tyres, aero.
const M: f64 = 285.0;
const H: f64 = 0.27;
const L: f64 = 1.53;
const F: f64 = 0.47;

/// Roll stiffness of each axle, N·m/rad: springs k·t²/4 (k = (2πf)²·m_sprung) plus the bar,
/// in series with the tyres' k_t·t²/4 (Milliken RCVD ch. 16).
fn roll_stiffness(bars: [f64; 2], track: [f64; 2]) -> [f64; 2] {
    let sprung = [M * F - 30.0, M * (1.0 - F) - 30.0];
    let frequency = [3.2, 3.5];
    std::array::from_fn(|i| {
        let k = (2.0 * PI * frequency[i]).powi(2) * sprung[i];
        let springs = k * track[i] * track[i] / 4.0 + bars[i];
        let tyres = 260_000.0 * track[i] * track[i] / 4.0;
        1.0 / (1.0 / springs + 1.0 / tyres)
    })
}

/// The bar that gives axle `axle` the roll stiffness `target` (the series with the tyres
/// undone), N·m/rad.
fn bar_for(axle: usize, target: f64, track: [f64; 2]) -> f64 {
    let without = roll_stiffness([0.0; 2], track)[axle];
    let tyres = 260_000.0 * track[axle] * track[axle] / 4.0;
    let springs = 1.0 / (1.0 / without - 1.0 / tyres);
    1.0 / (1.0 / target - 1.0 / tyres) - springs
}

/// The car on the simple MF worked by hand at speed `v`: each axle's own limit, the limit and
/// its axle, and the understeer gradient at 1 g, deg/g.
struct Closed {
    axle_limits: [f64; 2],
    limit: f64,
    axle: LimitAxle,
    gradient_1g: f64,
}

fn closed_form(bars: [f64; 2], track: [f64; 2], v: f64) -> Closed {
    let (a, b) = (L * (1.0 - F), L * F);
    let roll = roll_stiffness(bars, track);
    let (z_f, z_r) = (0.03, 0.05);
    let z_axis = z_f + (z_r - z_f) * a / L;
    let share = roll[0] / (roll[0] + roll[1]);
    // Load transfer per m/s² of a_y (Milliken RCVD ch. 18.4).
    let transfer = [
        M / track[0] * (b / L * z_f + share * (H - z_axis)),
        M / track[1] * (a / L * z_r + (1.0 - share) * (H - z_axis)),
    ];
    let q = 0.5 * air_density_kg_m3(110.0, 20.0) * v * v;
    let (downforce, drag) = (q * 3.3 * 1.1, q * 1.3 * 1.1);
    let axle_load = [
        M * G * F + 0.45 * downforce - drag * H / L,
        M * G * (1.0 - F) + 0.55 * downforce + drag * H / L,
    ];
    let share_mass = [M * b / L, M * a / L];
    // The two wheels' peaks at once (same slip at every load): P(a) = Σ μ(Fz)·Fz with
    // μ(Fz)·Fz = μ0·((1 − s)·Fz + s·Fz²/Fz0), Fz = N/2 ∓ T·a.
    let peaks = |i: usize, ay: f64| {
        [-1.0, 1.0]
            .map(|side| {
                let fz = axle_load[i] / 2.0 + side * transfer[i] * ay;
                MU0 * ((1.0 - SENSITIVITY) * fz + SENSITIVITY * fz * fz / FZ0)
            })
            .iter()
            .sum::<f64>()
    };
    let peaks_slope = |i: usize, ay: f64| 4.0 * MU0 * SENSITIVITY * transfer[i].powi(2) * ay / FZ0;
    // P(a) = m·s·a: A·a² − m·s·a + P(0) = 0 with A = 2·μ0·s·T²/Fz0 < 0, the positive root.
    let axle_limits = [0, 1].map(|i| {
        let qa = 2.0 * MU0 * SENSITIVITY * transfer[i].powi(2) / FZ0;
        let (qb, qc) = (share_mass[i], peaks(i, 0.0));
        (qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa)
    });
    let (limit, axle) = if axle_limits[0] <= axle_limits[1] {
        (axle_limits[0], LimitAxle::Front)
    } else {
        (axle_limits[1], LimitAxle::Rear)
    };
    // At 1 g: sin(C·atan(B·α)) = m·s·a/P(a), so dα/da = (m·s/P − m·s·a·P'/P²)/Y'(α).
    let compliance = |i: usize| {
        let (p, dp) = (peaks(i, G), peaks_slope(i, G));
        let y = share_mass[i] * G / p;
        let alpha = ((y.asin() / C).tan()) / B;
        let dy = (C * (B * alpha).atan()).cos() * C * B / (1.0 + (B * alpha).powi(2));
        (share_mass[i] / p - share_mass[i] * G * dp / (p * p)) / dy
    };
    Closed {
        axle_limits,
        limit,
        axle,
        gradient_1g: ((compliance(0) - compliance(1)) * G).to_degrees(),
    }
}

/// The setup car's limit, limiting axle and understeer gradient at 1 g at `v` from the
/// handling analysis' trim on its curves.
fn analysed(h: &Handling, v: f64) -> (f64, LimitAxle, f64) {
    let case = h.setup_case().unwrap();
    let trim = case.nonlinear.as_ref().unwrap().at(v).unwrap();
    let curves = h.curves.iter().find(|c| c.v_mps == v).unwrap();
    let at_1g = curves.car(&case.bicycle).trim(v, G).unwrap();
    (
        trim.limit_mps2,
        trim.limit_axle,
        at_1g.understeer_gradient_deg_per_g.unwrap(),
    )
}

fn simple_car(bars: [f64; 2], track: [f64; 2]) -> Setup {
    setup_with(&[
        SIMPLE,
        &format!("suspension.front.anti_roll_bar_nm_per_rad={}", bars[0]),
        &format!("suspension.rear.anti_roll_bar_nm_per_rad={}", bars[1]),
        &format!("vehicle.track_front_m={}", track[0]),
        &format!("vehicle.track_rear_m={}", track[1]),
    ])
}

/// On the load-sensitive simple MF the analysis' limit, limiting axle and understeer gradient
/// at 1 g (the trim on the curves, and the roll study at the setup's share) equal the closed
/// form, at both analysis speeds (downforce and drag's pitch moment in the loads); a stiffer
/// front bar lowers the front axle's capacity and raises the gradient at 1 g, a wider track
/// raises the limit.
#[test]
fn load_transfer_on_the_simple_mf_follows_the_closed_form() {
    let cars = [
        ([0.0, 0.0], [1.22, 1.18]),
        ([20_000.0, 0.0], [1.22, 1.18]),
        ([20_000.0, 0.0], [1.32, 1.28]),
    ];
    let mut results = Vec::new();
    for (bars, track) in cars {
        let inputs = inputs(&simple_car(bars, track));
        let h = Handling::of(&inputs);
        let study = RollStudy::of(&inputs);
        for (k, &v) in h.speeds_mps.iter().enumerate() {
            let closed = closed_form(bars, track, v);
            let (limit, axle, gradient) = analysed(&h, v);
            println!(
                "bars {bars:?} track {track:?} {v} m/s: limit {limit} ({}) against {} ({}), \
                 gradient {gradient} against {}",
                axle.name(),
                closed.limit,
                closed.axle.name(),
                closed.gradient_1g
            );
            assert!((limit / closed.limit - 1.0).abs() < 1e-6);
            assert_eq!(axle, closed.axle);
            assert!((gradient - closed.gradient_1g).abs() < 1e-4);
            let setup = &study.speeds[k].setup;
            for i in 0..2 {
                assert!((setup.axle_limits_mps2[i] / closed.axle_limits[i] - 1.0).abs() < 1e-6);
            }
            let study_gradient = setup.understeer_gradient_deg_per_g.unwrap();
            assert!((study_gradient - closed.gradient_1g).abs() < 1e-4);
            results.push((closed.axle_limits, closed.limit, closed.gradient_1g));
        }
    }
    let speeds = results.len() / cars.len();
    for k in 0..speeds {
        let (soft, stiff, wide) = (results[k], results[speeds + k], results[2 * speeds + k]);
        assert!(
            stiff.0[0] < soft.0[0],
            "front capacity {:?} {:?}",
            stiff.0,
            soft.0
        );
        assert!(
            stiff.2 > soft.2,
            "gradient {} not above {}",
            stiff.2,
            soft.2
        );
        assert!(wide.1 > stiff.1, "limit {} not above {}", wide.1, stiff.1);
    }
}

/// The study's end points (30 % and 70 % of the roll stiffness at the front) against the
/// analysis of the team's car (MF 6.1) with the anti-roll bar that gives that share: the same
/// limit, axle and understeer gradient at 1 g at every analysis speed.
#[test]
fn roll_study_end_points_agree_with_the_trims_at_those_shares() {
    let track = [1.22, 1.18];
    let base = roll_stiffness([0.0; 2], track);
    let study = RollStudy::of(&inputs(&setup_with(&[])));
    let ends = [
        (0, "suspension.rear", bar_for(1, base[0] * 0.7 / 0.3, track)),
        (
            study.speeds[0].points.len() - 1,
            "suspension.front",
            bar_for(0, base[1] * 0.7 / 0.3, track),
        ),
    ];
    for (index, axle, bar) in ends {
        let setup = setup_with(&[&format!("{axle}.anti_roll_bar_nm_per_rad={bar}")]);
        let inputs = inputs(&setup);
        let share = inputs.loads.front_roll_stiffness_share();
        let h = Handling::of(&inputs);
        for s in &study.speeds {
            let point = &s.points[index];
            assert!((point.front_share - share).abs() < 1e-9, "{share}");
            let (limit, limited_by, gradient) = analysed(&h, s.v_mps);
            println!(
                "{} m/s, {share}: limit {} against {limit}, gradient {:?} against {gradient}",
                s.v_mps, point.limit_mps2, point.understeer_gradient_deg_per_g
            );
            assert!((point.limit_mps2 / limit - 1.0).abs() < 1e-6);
            assert_eq!(point.limited_by, limited_by);
            assert!((point.understeer_gradient_deg_per_g.unwrap() - gradient).abs() < 1e-4);
        }
    }
}

/// On a constant-μ tyre without aero the handling limit is μ·g whatever the roll stiffness
/// (each axle's grip is μ times its load, which load transfer only moves between its wheels).
#[test]
fn constant_mu_handling_limit_is_mu_g_at_every_roll_stiffness() {
    for bars in [["0", "0"], ["30000", "0"], ["0", "30000"]] {
        let setup = setup_with(&[
            SIMPLE,
            "tyres.front.simple_mu_load_sensitivity=0",
            "tyres.rear.simple_mu_load_sensitivity=0",
            "aero.downforce_coefficient=0",
            "aero.drag_coefficient=0",
            &format!("suspension.front.anti_roll_bar_nm_per_rad={}", bars[0]),
            &format!("suspension.rear.anti_roll_bar_nm_per_rad={}", bars[1]),
        ]);
        let h = Handling::of(&inputs(&setup));
        for &v in &h.speeds_mps {
            let (limit, ..) = analysed(&h, v);
            assert!(
                (limit / (MU0 * G) - 1.0).abs() < 1e-8,
                "{bars:?} {v}: {limit}"
            );
        }
    }
}

/// The handling's lateral limit at an analysis speed against the g-g-V's at the same speed on
/// the team's car: the bicycle turns both wheels of an axle at one slip angle, free rolling,
/// where the quasi-steady car lets each wheel reach its own peak while it drives against the
/// resistance, so the handling limit is the lower. At speed the drag's drive moves off the
/// axle at its lateral limit (its wheels spin, the other axle drives), which widens the gap to
/// 1.3 % at 35.8 m/s; it stays below 1.5 %.
#[test]
fn handling_limit_is_just_below_the_ggv_lateral_limit() {
    let setup = setup_with(&[]);
    let h = Handling::of(&inputs(&setup));
    let limits = Limits::of(&CarInputs::of(&setup));
    for &v in &h.speeds_mps {
        let (limit, ..) = analysed(&h, v);
        let car = &limits.car;
        let ggv = trackside::car::search::largest_acceleration(car, v, 0.0, 1.0)
            .unwrap()
            .magnitude_mps2;
        println!("{v} m/s: handling {limit}, g-g-V {ggv}");
        assert!(limit <= ggv && limit > 0.985 * ggv, "{limit} against {ggv}");
    }
}
