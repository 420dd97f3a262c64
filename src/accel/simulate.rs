//! The time-domain run. Each step solves the longitudinal load transfer together with the
//! acceleration it causes (the portfolio's §1.2.1 iteration, a fixed point that contracts
//! because μ·h/L < 1), then advances with the mean of the accelerations at the start and the
//! predicted end of the step (Heun). Within a step the acceleration is constant, so distance
//! and speed crossings are found exactly inside it, and a shift ends exactly when its time is up.

use std::f64::consts::PI;

use super::AccelInputs;
use crate::derived::G;
use crate::numeric::interpolate;
use crate::tyre::Operating;

/// What limits the drive force at an instant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Limit {
    /// The tyres at the target slip ratio on a driven axle.
    Tyre,
    /// The engine's torque (or the rev limiter in top gear).
    Engine,
    /// The power cap.
    PowerCap,
    /// A gear shift: no drive.
    Shift,
}

impl Limit {
    pub fn name(self) -> &'static str {
        match self {
            Limit::Tyre => "tyre",
            Limit::Engine => "engine",
            Limit::PowerCap => "power cap",
            Limit::Shift => "shift",
        }
    }
}

/// The state at the start of a step; the acceleration holds until the next sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub t_s: f64,
    pub x_m: f64,
    pub v_mps: f64,
    pub a_mps2: f64,
    /// Gear, 1-based.
    pub gear: usize,
    pub rpm: f64,
    pub drive_force_n: f64,
    pub fz_front_n: f64,
    pub fz_rear_n: f64,
    pub slip_ratio: f64,
    pub limit: Limit,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shift {
    pub t_s: f64,
    pub v_mps: f64,
    pub from_gear: usize,
    pub to_gear: usize,
}

/// One run from standstill.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    pub samples: Vec<Sample>,
    pub shifts: Vec<Shift>,
    /// The front axle lifted (its load would be negative) at some instant.
    pub wheelie: bool,
    /// The car could not reach the distance and the speed: out of time, or topped out in the
    /// last gear past the distance.
    pub stalled: bool,
    /// When the run ended (the end of the last sample's step), s.
    pub end_t_s: f64,
}

/// Tyres are evaluated at least at this speed: the driver's slip target sets the operating
/// point, and the Magic Formula's fade below VXLOW belongs to transient wheel models.
const TYRE_SPEED_FLOOR_MPS: f64 = 3.0;
/// The share of the rev limit over which the limiter fades the torque out.
const LIMITER_BAND: f64 = 0.01;
/// A run gives up after this long.
const TIME_LIMIT_S: f64 = 60.0;

/// Forces and acceleration at speed `v` in `gear` (None while shifting).
struct Balance {
    a: f64,
    drive: f64,
    fz: [f64; 2],
    rpm: f64,
    limit: Limit,
    wheelie: bool,
}

/// Engine speed, rpm, and the drive force the engine gives at the wheels in `gear` at `v`.
fn engine(i: &AccelInputs, gear: usize, v: f64) -> (f64, f64, Limit) {
    let ratio = i.overall_ratios[gear];
    let radius = drive_radius(i);
    let wheel = v * (1.0 + i.target_slip_ratio) / radius;
    let rpm = (wheel * ratio * 60.0 / (2.0 * PI)).max(i.launch_rpm);
    // The limiter takes the torque away over the last part below the limit, so the car settles
    // at the limiter speed instead of chattering against a hard cut from step to step.
    let fade = ((i.rev_limit_rpm - rpm) / (LIMITER_BAND * i.rev_limit_rpm)).clamp(0.0, 1.0);
    let mut torque = interpolate(&i.torque_rpm, &i.torque_nm, rpm) * fade;
    let mut limit = Limit::Engine;
    if let Some(cap) = i.power_cap_w {
        let omega = rpm * 2.0 * PI / 60.0;
        if omega > 0.0 && torque * omega > cap {
            torque = cap / omega;
            limit = Limit::PowerCap;
        }
    }
    (rpm, torque * ratio * i.efficiency / radius, limit)
}

/// The radius that sets the engine speed: the rear wheels unless only the front is driven.
fn drive_radius(i: &AccelInputs) -> f64 {
    if i.front_drive_fraction >= 1.0 {
        i.wheel_radius_m[0]
    } else {
        i.wheel_radius_m[1]
    }
}

/// Axle loads for acceleration `a` at speed `v`, and whether the front has lifted.
fn axle_loads(i: &AccelInputs, v: f64, a: f64) -> ([f64; 2], bool) {
    let normal = i.weight_n() * i.slope_rad.cos();
    let downforce = i.downforce_n_per_v2 * v * v;
    // Inertia and the slope's weight component both act at the CG height.
    let transfer = i.mass_kg * (a + G * i.slope_rad.sin()) * i.cg_height_m / i.wheelbase_m;
    let front = normal * i.front_weight_fraction + downforce * i.aero_front_fraction - transfer;
    let total = normal + downforce;
    if front < 0.0 {
        ([0.0, total], true)
    } else {
        ([front, total - front], false)
    }
}

fn balance(i: &AccelInputs, v: f64, gear: Option<usize>, a_guess: f64) -> Balance {
    let c_rr = i.rolling_base + (0.01 + 0.0095 * (v * 3.6 / 100.0).powi(2)) / i.pressure_bar;
    let normal_total = i.weight_n() * i.slope_rad.cos() + i.downforce_n_per_v2 * v * v;
    let resistance =
        i.drag_n_per_v2 * v * v + c_rr * normal_total + i.weight_n() * i.slope_rad.sin();
    let Some(gear) = gear else {
        let a = -resistance / (i.mass_kg + i.wheels_equivalent_mass_kg);
        let (fz, wheelie) = axle_loads(i, v, a);
        return Balance {
            a: settle(v, a),
            drive: 0.0,
            fz,
            rpm: 0.0,
            limit: Limit::Shift,
            wheelie,
        };
    };
    let ratio = i.overall_ratios[gear];
    let m_eq = i.mass_kg
        + i.wheels_equivalent_mass_kg
        + i.driveline_inertia_kgm2 * (ratio / drive_radius(i)).powi(2);
    let (rpm, engine_force, engine_limit) = engine(i, gear, v);
    let shares = [i.front_drive_fraction, 1.0 - i.front_drive_fraction];
    // The acceleration the forces give when the loads follow acceleration `a`.
    let response = |a: f64| {
        let (fz, wheelie) = axle_loads(i, v, a);
        let mut drive = 0.0;
        let mut limit = engine_limit;
        for axle in 0..2 {
            if shares[axle] <= 0.0 {
                continue;
            }
            let tyre = 2.0 * i.grip_scale * tyre_force(i, axle, fz[axle] / 2.0, v);
            let wanted = engine_force * shares[axle];
            if tyre < wanted {
                limit = Limit::Tyre;
            }
            drive += wanted.min(tyre).max(0.0);
        }
        let next = settle(v, (drive - resistance) / m_eq);
        Balance {
            a: next,
            drive,
            fz,
            rpm,
            limit,
            wheelie,
        }
    };
    // Solve a = response(a) by the secant method from the guess (the fixed point contracts,
    // μ·h/L < 1, so this takes a few evaluations).
    let (mut a0, mut b0) = (a_guess, response(a_guess));
    if (b0.a - a0).abs() < 1e-7 {
        return b0;
    }
    let (mut a1, mut b1) = (b0.a, response(b0.a));
    for _ in 0..30 {
        if (b1.a - a1).abs() < 1e-7 {
            break;
        }
        let (g0, g1) = (b0.a - a0, b1.a - a1);
        let next = if (g1 - g0).abs() > 1e-15 {
            a1 - g1 * (a1 - a0) / (g1 - g0)
        } else {
            b1.a
        };
        (a0, b0) = (a1, b1);
        a1 = next;
        b1 = response(a1);
    }
    b1
}

/// A car at rest does not roll backwards under its own resistance.
fn settle(v: f64, a: f64) -> f64 {
    if v <= 0.0 { a.max(0.0) } else { a }
}

/// Fx of one tyre of `axle` at load `fz_n` and the target slip ratio.
fn tyre_force(i: &AccelInputs, axle: usize, fz_n: f64, v: f64) -> f64 {
    let op = Operating {
        fz_n,
        kappa: i.target_slip_ratio,
        alpha_rad: 0.0,
        gamma_rad: 0.0,
        vx_mps: v.max(TYRE_SPEED_FLOOR_MPS),
        pressure_pa: Some(i.pressure_bar * 1e5),
    };
    i.tyres[axle].longitudinal_force(&op)
}

/// Whether to change up: at the rev limit, or once the next gear gives more drive at this speed.
fn should_shift(i: &AccelInputs, gear: usize, v: f64) -> bool {
    if gear + 1 >= i.overall_ratios.len() {
        return false;
    }
    let (rpm, now, _) = engine(i, gear, v);
    let (_, next, _) = engine(i, gear + 1, v);
    rpm >= i.rev_limit_rpm || next >= now
}

/// The step length that ends where the shift rule first holds, and whether it does within
/// `dt`: the shift point is found inside the step (bisection on the speed, ending just before
/// it so the step never sees the next gear's or the limiter's force), not at the next step.
fn until_shift(i: &AccelInputs, gear: usize, v: f64, a: f64, dt: f64) -> (f64, bool) {
    if a <= 0.0 || !should_shift(i, gear, v + a * dt) {
        return (dt, false);
    }
    let (mut lo, mut hi) = (v, v + a * dt);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if should_shift(i, gear, mid) {
            hi = mid
        } else {
            lo = mid
        }
    }
    (((lo - v) / a).clamp(0.0, dt), true)
}

/// Runs from standstill until the car has covered `distance_m` and reached `speed_mps`, with
/// time step `dt_s`.
pub fn simulate(i: &AccelInputs, dt_s: f64, distance_m: f64, speed_mps: f64) -> Run {
    let (mut t, mut x, mut v, mut gear) = (0.0, 0.0, 0.0, 0usize);
    let mut shift_left = 0.0;
    let mut shift_due = false;
    let mut a_guess = 0.0;
    let mut run = Run {
        samples: Vec::new(),
        shifts: Vec::new(),
        wheelie: false,
        stalled: false,
        end_t_s: 0.0,
    };
    while x < distance_m || v < speed_mps {
        // Past the distance in top gear without acceleration, the speed is out of reach.
        let topped_out = x >= distance_m
            && gear + 1 >= i.overall_ratios.len()
            && run.samples.last().is_some_and(|s| s.a_mps2 <= 0.0);
        if t > TIME_LIMIT_S || i.overall_ratios.is_empty() || topped_out {
            run.stalled = true;
            break;
        }
        if shift_left <= 0.0 && (shift_due || should_shift(i, gear, v)) {
            shift_due = false;
            run.shifts.push(Shift {
                t_s: t,
                v_mps: v,
                from_gear: gear + 1,
                to_gear: gear + 2,
            });
            gear += 1;
            shift_left = i.shift_time_s;
        }
        let shifting = shift_left > 0.0;
        let in_gear = (!shifting).then_some(gear);
        let start = balance(i, v, in_gear, a_guess);
        let h = if shifting {
            dt_s.min(shift_left)
        } else {
            let (h, due) = until_shift(i, gear, v, start.a, dt_s);
            shift_due = due;
            h
        };
        let end = balance(i, (v + start.a * h).max(0.0), in_gear, start.a);
        let a = 0.5 * (start.a + end.a);
        run.wheelie |= start.wheelie;
        run.samples.push(Sample {
            t_s: t,
            x_m: x,
            v_mps: v,
            a_mps2: a,
            gear: gear + 1,
            rpm: start.rpm,
            drive_force_n: start.drive,
            fz_front_n: start.fz[0],
            fz_rear_n: start.fz[1],
            slip_ratio: if shifting { 0.0 } else { i.target_slip_ratio },
            limit: start.limit,
        });
        x += v * h + 0.5 * a * h * h;
        v = (v + a * h).max(0.0);
        t += h;
        if shifting {
            shift_left -= h;
        }
        a_guess = end.a;
    }
    run.end_t_s = t;
    run
}
