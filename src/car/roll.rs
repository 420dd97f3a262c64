//! Roll stiffness per axle (Milliken RCVD ch. 16 and 18; Gillespie ch. 6).
//!
//! The springs of an axle as its wheel rate k (both wheels together, so each wheel has k/2 at
//! half the track): K_spring = 2·(k/2)·(t/2)² = k·t²/4. The anti-roll bar adds its own roll
//! stiffness at the wheels, and the tyres are in series with both:
//! K_φ = (K_spring + K_bar)·K_tyre / (K_spring + K_bar + K_tyre), K_tyre = k_tyre·t²/4 with
//! k_tyre both tyres of the axle.

use super::CarInputs;

/// Roll stiffness of each axle, N·m/rad, `[front, rear]`.
pub fn roll_stiffness_nm_per_rad(inputs: &CarInputs) -> [f64; 2] {
    std::array::from_fn(|i| {
        let quarter_track_squared = inputs.track_m[i].powi(2) / 4.0;
        let suspension = inputs.axle_wheel_rate_n_per_m[i] * quarter_track_squared
            + inputs.anti_roll_bar_nm_per_rad[i];
        let tyres = inputs.axle_tyre_stiffness_n_per_m[i] * quarter_track_squared;
        suspension * tyres / (suspension + tyres)
    })
}

/// The front axle's share of the roll stiffness, K_φf / (K_φf + K_φr).
pub fn front_roll_stiffness_share(roll_stiffness_nm_per_rad: [f64; 2]) -> f64 {
    let [front, rear] = roll_stiffness_nm_per_rad;
    front / (front + rear)
}
