//! Tangent speed: the speed at which the CG sideslip of a steady turn is zero (portfolio §3.5,
//! Table 1; NOTES.md): V_t² = (N_δ·(V·Y_r) − Y_δ·(V·N_r))/(m·N_δ) = b·l·C_r/(m·a).
//!
//! The portfolio checked it in Adams by watching the bicycle as its speed rose; here a bicycle
//! is simulated the same way: on a constant radius R, with the speed ramping slowly, reading
//! the speed where β crosses zero, once with the linear tyres and once with the tyre curves.
//!
//! Choices: R is the radius on which the car at the formula's tangent speed pulls half its
//! lateral-acceleration limit (R = V_t²/(0.5·a_y,max); 0.5 g when there is no tyre curve), so
//! the nonlinear tyre is well inside its range but clearly off its linear slope. The speed
//! ramps by 0.25 % of V_t per second from 10 % below the expected crossing to 10 % above it
//! (80 s), starting in the steady turn; the β lag behind the ramp costs about
//! ramp × (time constant), below 0.1 % of V_t. A driver holds the radius: the steady-state
//! steer for R at each speed (the model's own trim) plus an integral correction on the yaw-rate
//! curvature r/V with a 1 s time constant.

use super::derivatives::Bicycle;
use super::nonlinear::Car;
use crate::numeric::rk4;

/// a_y at the formula's tangent speed on the chosen radius, as a fraction of the limit.
pub const LIMIT_FRACTION: f64 = 0.5;
/// a_y used instead when there is no lateral limit, m/s² (0.5 g).
pub const FALLBACK_AY_MPS2: f64 = 0.5 * crate::derived::G;
/// Speed ramp, fraction of the formula's tangent speed per second.
pub const RAMP_PER_S: f64 = 0.0025;
/// The ramp runs from (1 − WINDOW) to (1 + WINDOW) times the expected crossing.
pub const WINDOW: f64 = 0.1;
/// Integral gain of the driver on the curvature error, 1/s.
const DRIVER_GAIN_PER_S: f64 = 1.0;
/// Largest step, s, and largest step per unit of the fastest root.
const MAX_STEP_S: f64 = 0.01;
const MAX_STEP_ROOT: f64 = 0.5;
/// Nodes of the tabulated feed-forward steer over the ramp.
const STEER_NODES: usize = 33;
/// Most integration steps of one ramp: a stiffer car is not simulated.
const MAX_STEPS: f64 = 100_000.0;
/// The run is abandoned when |β| passes this, rad.
const LOST_SIDESLIP_RAD: f64 = 0.35;

/// One row of the tangent-speed table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentSpeed {
    /// V_t from the derivatives; `None` when the CG is not between the axles.
    pub formula_mps: Option<f64>,
    /// The radius and speed ramp of the simulations, m and m/s².
    pub radius_m: Option<f64>,
    pub ramp_mps2: Option<f64>,
    /// Where β crossed zero in the simulations, m/s.
    pub simulated_linear_mps: Option<f64>,
    pub simulated_nonlinear_mps: Option<f64>,
}

/// The formula, in the derivative form of NOTES.md.
pub fn formula(bike: &Bicycle) -> Option<f64> {
    if !(bike.is_usable() && bike.a_m > 0.0 && bike.b_m > 0.0) {
        return None;
    }
    let d = bike.derivatives(1.0);
    let squared = (d.n_delta_nm_per_rad * d.y_r_ns_per_rad
        - d.y_delta_n_per_rad * d.n_r_nms_per_rad)
        / (bike.mass_kg * d.n_delta_nm_per_rad);
    (squared.is_finite() && squared > 0.0).then(|| squared.sqrt())
}

/// The tangent speeds of one car; `car` is the same car on its tyre curves, when it has them.
pub fn tangent_speed(bike: &Bicycle, car: Option<&Car>) -> TangentSpeed {
    let Some(v_t) = formula(bike) else {
        return TangentSpeed {
            formula_mps: None,
            radius_m: None,
            ramp_mps2: None,
            simulated_linear_mps: None,
            simulated_nonlinear_mps: None,
        };
    };
    let ay = car
        .and_then(|c| c.limit())
        .map_or(FALLBACK_AY_MPS2, |(limit, _)| LIMIT_FRACTION * limit);
    let radius = v_t * v_t / ay;
    let ramp = RAMP_PER_S * v_t;
    let (m, l, a, b) = (bike.mass_kg, bike.wheelbase_m(), bike.a_m, bike.b_m);
    let (cf, cr) = (bike.cf_n_per_rad, bike.cr_n_per_rad);
    let linear = simulate(
        bike,
        radius,
        ramp,
        v_t,
        &|ay| Some((m * ay * b / (l * cf), m * ay * a / (l * cr))),
        &|alpha_f, alpha_r| (cf * alpha_f, cr * alpha_r),
    );
    let nonlinear = car.and_then(|car| {
        // Expected crossing: the rear slip equals b/R (β = b/R − α_r = 0).
        let rear_force = car.axles.rear.force(b / radius);
        let ay_zero = rear_force * l / (m * a);
        car.slips(ay_zero)?;
        simulate(
            bike,
            radius,
            ramp,
            (ay_zero * radius).sqrt(),
            &|ay| car.slips(ay),
            &|alpha_f, alpha_r| {
                (
                    car.axles.front.force(alpha_f),
                    car.axles.rear.force(alpha_r),
                )
            },
        )
    });
    TangentSpeed {
        formula_mps: Some(v_t),
        radius_m: Some(radius),
        ramp_mps2: Some(ramp),
        simulated_linear_mps: linear,
        simulated_nonlinear_mps: nonlinear,
    }
}

/// Ramps the speed through ±[`WINDOW`] of `expected_mps` on `radius_m` and returns the speed
/// where β crosses zero. `slips(a_y)` gives the steady axle slips, `forces(α_f, α_r)` the axle
/// forces.
fn simulate(
    bike: &Bicycle,
    radius_m: f64,
    ramp_mps2: f64,
    expected_mps: f64,
    slips: &dyn Fn(f64) -> Option<(f64, f64)>,
    forces: &dyn Fn(f64, f64) -> (f64, f64),
) -> Option<f64> {
    let (m, iz, l, a, b) = (
        bike.mass_kg,
        bike.yaw_inertia_kgm2,
        bike.wheelbase_m(),
        bike.a_m,
        bike.b_m,
    );
    let (v0, v1) = ((1.0 - WINDOW) * expected_mps, (1.0 + WINDOW) * expected_mps);
    if !(v0 > 0.0 && radius_m.is_finite() && radius_m > 0.0 && ramp_mps2 > 0.0) {
        return None;
    }
    // Feed-forward: the steady steer for R, tabulated over the ramp.
    let node_v = |k: usize| v0 + (v1 - v0) * k as f64 / (STEER_NODES - 1) as f64;
    let steer: Vec<f64> = (0..STEER_NODES)
        .map(|k| {
            let v = node_v(k);
            slips(v * v / radius_m).map(|(f, r)| l / radius_m + f - r)
        })
        .collect::<Option<_>>()?;
    let feed_forward = |v: f64| {
        let x =
            ((v - v0) / (v1 - v0) * (STEER_NODES - 1) as f64).clamp(0.0, (STEER_NODES - 1) as f64);
        let k = (x as usize).min(STEER_NODES - 2);
        steer[k] + (x - k as f64) * (steer[k + 1] - steer[k])
    };
    let speed = |t: f64| v0 + ramp_mps2 * t;
    let f = |t: f64, x: &[f64; 3]| {
        let (beta, r, correction) = (x[0], x[1], x[2]);
        let v = speed(t);
        let delta = feed_forward(v) + correction;
        let (front, rear) = forces(delta - beta - a * r / v, -beta + b * r / v);
        [
            (front + rear) / (m * v) - r - beta * ramp_mps2 / v,
            (a * front - b * rear) / iz,
            DRIVER_GAIN_PER_S * l * (1.0 / radius_m - r / v),
        ]
    };
    let (_, alpha_r0) = slips(v0 * v0 / radius_m)?;
    let mut x = [b / radius_m - alpha_r0, v0 / radius_m, 0.0];
    let (cf, cr) = (bike.cf_n_per_rad, bike.cr_n_per_rad);
    let fastest = (cf + cr) / (m * v0) + (a * a * cf + b * b * cr) / (iz * v0);
    let duration = (v1 - v0) / ramp_mps2;
    let steps = (duration / MAX_STEP_S.min(MAX_STEP_ROOT / fastest)).ceil();
    if steps.is_nan() || steps > MAX_STEPS {
        return None;
    }
    let steps = steps as usize;
    let h = duration / steps as f64;
    let mut t = 0.0;
    for _ in 0..steps {
        let next = rk4(&f, t, &x, h);
        if !next.iter().all(|v| v.is_finite()) || next[0].abs() > LOST_SIDESLIP_RAD {
            return None;
        }
        if x[0] > 0.0 && next[0] <= 0.0 {
            let fraction = x[0] / (x[0] - next[0]);
            return Some(speed(t + fraction * h));
        }
        x = next;
        t += h;
    }
    None
}
