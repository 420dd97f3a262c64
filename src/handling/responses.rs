//! Steady-state responses to steer against speed (portfolio §3.4, Plots 6-7; NOTES.md;
//! Pacejka 2012 §1.3): (1/R)/δ = (1/l)/(1 + K·V²), r/δ = V·(1/R)/δ, a_y/δ = V²·(1/R)/δ, and the
//! sideslip β/δ = (1/R)/δ · (b − m·a·V²/(l·C_r)) (β = b/R − α_r with α_r = m·a·a_y/(l·C_r)).

use super::derivatives::Bicycle;

/// Speeds of the response curves: 0 to 45 m/s in 0.5 m/s steps.
pub const SPEED_MAX_MPS: f64 = 45.0;
pub const SPEED_STEP_MPS: f64 = 0.5;

/// The gains at one speed; `None` at and above V_crit, where no stable steady state exists.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResponsePoint {
    pub v_mps: f64,
    /// (1/R)/δ, 1/(m·rad).
    pub curvature_per_m_per_rad: Option<f64>,
    /// r/δ, 1/s.
    pub yaw_rate_per_s: Option<f64>,
    /// a_y/δ, m/s² per rad.
    pub lateral_accel_mps2_per_rad: Option<f64>,
    /// β/δ, rad/rad.
    pub sideslip_rad_per_rad: Option<f64>,
}

/// The speeds of the response curves.
pub fn speeds() -> impl Iterator<Item = f64> {
    let n = (SPEED_MAX_MPS / SPEED_STEP_MPS).round() as usize;
    (0..=n).map(|i| i as f64 * SPEED_STEP_MPS)
}

/// The gains of `bike` with stability factor `k_s2_per_m2` at every response speed.
pub fn responses(bike: &Bicycle, k_s2_per_m2: f64) -> Vec<ResponsePoint> {
    speeds().map(|v| at(bike, k_s2_per_m2, v)).collect()
}

/// The gains at one speed.
pub fn at(bike: &Bicycle, k_s2_per_m2: f64, v_mps: f64) -> ResponsePoint {
    let l = bike.wheelbase_m();
    let denominator = 1.0 + k_s2_per_m2 * v_mps * v_mps;
    let curvature = (denominator > 0.0).then(|| 1.0 / (l * denominator));
    let rear_slip_per_curvature = bike.mass_kg * bike.a_m * v_mps * v_mps / (l * bike.cr_n_per_rad);
    ResponsePoint {
        v_mps,
        curvature_per_m_per_rad: curvature,
        yaw_rate_per_s: curvature.map(|c| c * v_mps),
        lateral_accel_mps2_per_rad: curvature.map(|c| c * v_mps * v_mps),
        sideslip_rad_per_rad: curvature.map(|c| c * (bike.b_m - rear_slip_per_curvature)),
    }
}
