//! The portfolio's three cases (§3.2; NOTES.md: the understeer, neutral and oversteer cars):
//! the setup's car, the car with its CG at the neutral steer point (N_β = 0, so
//! a = l·C_r/(C_f + C_r)), and the car with the CG moved the same distance past neutral.
//! Mass, yaw inertia, wheelbase and axle tyres stay the setup's (see the module notes).

use super::derivatives::Bicycle;

/// Which of the three cars.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CaseKind {
    /// The setup's own CG.
    Setup,
    /// CG at the neutral steer point.
    Neutral,
    /// CG as far past the neutral steer point as the setup's is before it.
    Opposite,
}

impl CaseKind {
    pub const ALL: [CaseKind; 3] = [CaseKind::Setup, CaseKind::Neutral, CaseKind::Opposite];

    pub fn name(self) -> &'static str {
        match self {
            CaseKind::Setup => "setup",
            CaseKind::Neutral => "neutral",
            CaseKind::Opposite => "opposite",
        }
    }
}

/// CG to front axle of the neutral car, m: where b·C_r = a·C_f.
pub fn neutral_cg_to_front_m(bike: &Bicycle) -> f64 {
    bike.wheelbase_m() * bike.cr_n_per_rad / (bike.cf_n_per_rad + bike.cr_n_per_rad)
}

/// The setup's bicycle with its CG moved for `kind`.
pub fn moved(bike: &Bicycle, kind: CaseKind) -> Bicycle {
    let l = bike.wheelbase_m();
    let neutral = neutral_cg_to_front_m(bike);
    let a = match kind {
        CaseKind::Setup => bike.a_m,
        CaseKind::Neutral => neutral,
        CaseKind::Opposite => 2.0 * neutral - bike.a_m,
    };
    Bicycle {
        a_m: a,
        b_m: l - a,
        ..*bike
    }
}
