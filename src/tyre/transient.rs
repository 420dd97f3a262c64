//! Step responses of the relaxed tyre: Fy after a step in slip angle and Fx
//! after a step in slip ratio, rolling at constant speed and load, against the steady Magic
//! Formula, with the distance the force takes to reach 63 % of its new value.

use super::Operating;
use super::mf::MagicFormula;
use super::relaxation::{Deflection, RelaxationLengths};
use super::structure::Structure;

/// The slip that steps from zero at distance 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepInput {
    SlipAngle { alpha_rad: f64 },
    SlipRatio { kappa: f64 },
}

/// One sample of a response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransientPoint {
    pub s_m: f64,
    pub t_s: f64,
    /// The steady force at the stepped slip and the relaxed one, N.
    pub steady_n: f64,
    pub relaxed_n: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StepResponse {
    pub input: StepInput,
    /// The relaxation length of the stepped slip, m.
    pub sigma_m: f64,
    pub points: Vec<TransientPoint>,
    /// Rolled distance until the relaxed force first reaches 63.2 % (1 − 1/e) of the steady
    /// one, m, interpolated between samples.
    pub distance_63_m: Option<f64>,
    /// How the samples were thinned from the rigid ring's steps, when they were
    /// ([`super::ring::RingRun::thinning`]).
    pub thinning: Option<String>,
}

/// Samples of a response, and how many relaxation lengths it covers.
const SAMPLES: usize = 240;
const LENGTHS: f64 = 6.0;
const SHARE_63: f64 = 1.0 - 1.0 / std::f64::consts::E;

/// The response to `input` rolling at `op` (its load, pressure, inclination and speed).
pub fn step_response(
    mf: &MagicFormula,
    op: &Operating,
    lengths: &RelaxationLengths,
    input: StepInput,
) -> StepResponse {
    let speed = op.vx_mps.abs().max(1e-3);
    let (sigma_m, vsx, vsy, stepped) = match input {
        StepInput::SlipAngle { alpha_rad } => (
            lengths.sigma_alpha_m,
            0.0,
            speed * alpha_rad.tan(),
            Operating { alpha_rad, ..*op },
        ),
        StepInput::SlipRatio { kappa } => (
            lengths.sigma_kappa_m,
            speed * kappa,
            0.0,
            Operating { kappa, ..*op },
        ),
    };
    let force = |op: &Operating| {
        let (fx, fy) = mf.combined_forces(op);
        match input {
            StepInput::SlipAngle { .. } => fy,
            StepInput::SlipRatio { .. } => fx,
        }
    };
    let steady_n = force(&stepped);
    let ds = LENGTHS * sigma_m / SAMPLES as f64;
    let mut state = Deflection::default();
    let mut points = Vec::with_capacity(SAMPLES + 1);
    for k in 0..=SAMPLES {
        let (kappa, alpha_rad) = state.slips(lengths);
        let relaxed_n = force(&Operating {
            kappa,
            alpha_rad,
            ..*op
        });
        let s_m = k as f64 * ds;
        points.push(TransientPoint {
            s_m,
            t_s: s_m / speed,
            steady_n,
            relaxed_n,
        });
        state = state.advance(lengths, ds / speed, speed, vsx, vsy);
    }
    StepResponse {
        input,
        sigma_m,
        distance_63_m: crossing(&points, SHARE_63 * steady_n),
        points,
        thinning: None,
    }
}

/// Fx on the axle after a step in slip ratio to `kappa` with the rigid ring (stage 2): the rim
/// spin steps to Vx·(1 + κ)/Re at distance 0 on a flat road. `sigma_m` is the chain's own
/// relaxation length Kxκ/c_x (sidewall, wind-up, residual and contact patch in series), which
/// the slip relaxation of stage 1 uses as σκ. Errors when the ring cannot roll that far
/// ([`super::ring::MAX_STEPS`]).
pub fn ring_kappa_step(
    mf: &MagicFormula,
    op: &Operating,
    structure: &Structure,
    kappa: f64,
) -> Result<StepResponse, String> {
    let ring = &structure.ring;
    let speed = op.vx_mps.abs().max(1e-3);
    let sigma_m = structure.slip_stiffness_n / structure.overall_x_n_per_m;
    let stepped = Operating { kappa, ..*op };
    let steady_n = mf.combined_forces(&stepped).0;
    let omega = speed * (1.0 + kappa) / ring.rolling_radius_m;
    let run = ring.roll(
        speed,
        omega,
        LENGTHS * sigma_m / speed,
        |_| (0.0, 0.0),
        contact_force(mf, op),
    )?;
    let points: Vec<TransientPoint> = run
        .samples
        .iter()
        .map(|p| TransientPoint {
            s_m: p.s_m,
            t_s: p.t_s,
            steady_n,
            relaxed_n: p.fx_axle_n,
        })
        .collect();
    Ok(StepResponse {
        input: StepInput::SlipRatio { kappa },
        sigma_m,
        distance_63_m: crossing(&points, SHARE_63 * steady_n),
        points,
        thinning: run.thinning(),
    })
}

/// The Magic Formula's longitudinal force at a contact slip κ and load Fz (N), the rest of
/// `op` held, as the rigid ring's contact patch takes it.
pub fn contact_force(mf: &MagicFormula, op: &Operating) -> impl Fn(f64, f64) -> f64 {
    move |kappa, fz_n| {
        mf.pure_longitudinal_force(&Operating {
            fz_n,
            kappa,
            alpha_rad: 0.0,
            ..*op
        })
    }
}

/// Where the relaxed force first reaches `level` (same sign as the steady force), m.
fn crossing(points: &[TransientPoint], level: f64) -> Option<f64> {
    let reached = |p: &TransientPoint| p.relaxed_n * level.signum() >= level.abs();
    let k = points.iter().position(reached)?;
    let (a, b) = (points.get(k.checked_sub(1)?)?, &points[k]);
    let share = (level - a.relaxed_n) / (b.relaxed_n - a.relaxed_n);
    Some(a.s_m + share * (b.s_m - a.s_m))
}
