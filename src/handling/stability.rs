//! Stability factor, understeer gradient, characteristic and critical speeds, neutral steer
//! point and static margin, in the portfolio's derivative forms (§3.4, §3.5 as corrected in
//! NOTES.md); RCVD ch. 5.

use super::derivatives::Bicycle;
use crate::derived::G;

/// Steady-state steer character, from the sign of K.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Balance {
    Understeer,
    Neutral,
    Oversteer,
}

impl Balance {
    pub fn name(self) -> &'static str {
        match self {
            Balance::Understeer => "understeer",
            Balance::Neutral => "neutral",
            Balance::Oversteer => "oversteer",
        }
    }
}

/// The speed-independent figures of one car.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stability {
    /// K = m·N_β / (l·(Y_δ·N_β − Y_β·N_δ)), s²/m² (portfolio §3.4); > 0 understeer.
    pub k_s2_per_m2: f64,
    /// dδ/da_y beyond Ackermann, K·l·g, in degrees of steer per g.
    pub understeer_gradient_deg_per_g: f64,
    pub balance: Balance,
    /// V_char = sqrt((−N_β·V·Y_r + Y_β·V·N_r)/(N_β·m)) = 1/√K when K > 0 (portfolio §3.4).
    pub v_char_mps: Option<f64>,
    /// V_crit = 1/√(−K) when K < 0, the same expression with the sign of N_β.
    pub v_crit_mps: Option<f64>,
    /// Neutral steer point aft of the front axle, fraction of l: a/l − N_β/(Y_β·l) (§3.5).
    pub nsp_fraction: f64,
    /// −N_β/(Y_β·l): NSP behind the CG, fraction of l; positive = understeer.
    pub static_margin: f64,
}

impl Stability {
    /// `None` when the bicycle is not usable (see [`Bicycle::is_usable`]).
    pub fn of(bike: &Bicycle) -> Option<Stability> {
        if !bike.is_usable() {
            return None;
        }
        let l = bike.wheelbase_m();
        let m = bike.mass_kg;
        // Y_r and N_r scale with 1/V: V·Y_r and V·N_r are the derivatives at 1 m/s.
        let d = bike.derivatives(1.0);
        let n_beta = d.n_beta_nm_per_rad;
        let k = m * n_beta
            / (l * (d.y_delta_n_per_rad * n_beta - d.y_beta_n_per_rad * d.n_delta_nm_per_rad));
        let speed_squared =
            (-n_beta * d.y_r_ns_per_rad + d.y_beta_n_per_rad * d.n_r_nms_per_rad) / (n_beta * m);
        let speed = (n_beta != 0.0).then(|| speed_squared.abs().sqrt());
        let balance = if n_beta > 0.0 {
            Balance::Understeer
        } else if n_beta < 0.0 {
            Balance::Oversteer
        } else {
            Balance::Neutral
        };
        let static_margin = -n_beta / (d.y_beta_n_per_rad * l);
        Some(Stability {
            k_s2_per_m2: k,
            understeer_gradient_deg_per_g: (k * l * G).to_degrees(),
            balance,
            v_char_mps: speed.filter(|_| balance == Balance::Understeer),
            v_crit_mps: speed.filter(|_| balance == Balance::Oversteer),
            nsp_fraction: bike.a_m / l + static_margin,
            static_margin,
        })
    }
}
