//! The roll-stiffness question (Milliken RCVD ch. 18, "tuning with roll stiffness"): the
//! lateral limit and the understeer gradient at 1 g against the front axle's share of the roll
//! stiffness, 30 % to 70 %, at each analysis speed, on the quasi-steady car's steady turns
//! ([`super::loaded`]), with the verdict the numbers give.
//!
//! Only the share enters the load transfer (the roll angle does not move the CG), so the study
//! sets it directly: more at the front moves lateral load transfer onto the front axle, which
//! on a load-sensitive tyre loses grip and the rear gains it. The limit is the smaller of the
//! axles' own limits (each axle's largest steady force over its share m·s_i of the car), the
//! understeer gradient the total d(α_f − α_r)/da_y at 1 g, each axle's dα_i/da_y from the
//! partial derivatives of its force at the slip and loads of 1 g (the trim's
//! (m·b/(l·C_f) − m·a/(l·C_r))·g with C_i its steady curve's slope). Each figure is worked out
//! directly on the tyres (the peaks by golden-section search, the slip at 1 g by bisection),
//! not from the tabulated curves of the main analysis.

use rayon::prelude::*;

use super::inputs::HandlingInputs;
use super::loaded::SteadyAxles;
use super::nonlinear::LimitAxle;
use crate::car::loads::LoadModel;
use crate::derived::G;
use crate::table::Table;

/// The study's front shares: from `LOWEST_SHARE` in `SHARE_STEP` steps, `SHARES` of them.
pub const LOWEST_SHARE: f64 = 0.30;
pub const SHARE_STEP: f64 = 0.05;
pub const SHARES: usize = 9;
/// The lateral acceleration the understeer gradient is read at, m/s².
pub const GRADIENT_AT_MPS2: f64 = G;
/// A best share within this of the setup's is "keep it".
const KEEP_WITHIN: f64 = 0.01;
/// A limit that moves less than this over the span "hardly matters", m/s² (0.005 g).
const NO_EFFECT_MPS2: f64 = 0.005 * G;
/// Bisection steps for the slip at 1 g (1e-9 of the peak slip).
const SLIP_STEPS: usize = 30;
/// Steps of the central differences: slip, rad, and lateral acceleration, a share of it.
const SLOPE_STEP_RAD: f64 = 1e-5;
const ACCELERATION_STEP: f64 = 1e-4;

/// Why the understeer gradient at 1 g is missing.
pub const BELOW_1G: &str = "the lateral limit is below 1 g";

/// The car at one front share and speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollPoint {
    pub front_share: f64,
    /// Each axle's own limit, m/s²: its largest steady force over m·s_i.
    pub axle_limits_mps2: [f64; 2],
    /// The smaller of the two, and whose it is.
    pub limit_mps2: f64,
    pub limited_by: LimitAxle,
    /// At [`GRADIENT_AT_MPS2`], deg/g; `None` when the limit is below it.
    pub understeer_gradient_deg_per_g: Option<f64>,
}

/// The study at one analysis speed.
#[derive(Debug, Clone, PartialEq)]
pub struct RollSpeed {
    pub v_mps: f64,
    /// At the study's shares, lowest first.
    pub points: Vec<RollPoint>,
    /// At the setup's own share.
    pub setup: RollPoint,
    /// Where the limit is highest over the span (both axles at their limits together, when
    /// that is inside it; linear between the study's shares), and the limit there.
    pub best_front_share: f64,
    pub best_limit_mps2: f64,
    pub verdict: Verdict,
}

/// What to do with the split at one speed, and what the split does to the balance.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    pub advice: String,
    pub balance: String,
}

impl Verdict {
    /// The whole verdict as one paragraph.
    pub fn text(&self) -> String {
        format!("{} {}", self.advice, self.balance)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct RollStudy {
    /// The setup's front share of the roll stiffness.
    pub setup_front_share: f64,
    /// At each analysis speed where the car has steady curves.
    pub speeds: Vec<RollSpeed>,
    /// Why `speeds` is empty.
    pub unavailable: Option<String>,
    /// `handling_roll_study`.
    pub table: Table,
}

/// The study's shares.
pub fn shares() -> [f64; SHARES] {
    std::array::from_fn(|k| LOWEST_SHARE + SHARE_STEP * k as f64)
}

impl RollStudy {
    pub fn of(inputs: &HandlingInputs) -> RollStudy {
        let setup_front_share = inputs.loads.front_roll_stiffness_share();
        let speeds: Vec<RollSpeed> = inputs
            .speeds()
            .into_iter()
            .filter_map(|v| speed(inputs, v, setup_front_share))
            .collect();
        let unavailable = speeds.is_empty().then(|| {
            "no steady curves: the car needs an analysis speed and tyres with a positive \
             cornering stiffness"
                .to_string()
        });
        let mut study = RollStudy {
            setup_front_share,
            speeds,
            unavailable,
            table: Table::of("", "", &[], Vec::new()),
        };
        study.table = study.build_table();
        study
    }
}

/// The car with front share `share` at `v_mps`, or `None` without steady curves.
fn point(inputs: &HandlingInputs, v_mps: f64, share: f64) -> Option<RollPoint> {
    let axles = SteadyAxles::new(
        inputs,
        LoadModel::with_front_roll_share(&inputs.loads, share),
    )?;
    let peaks = [0, 1].map(|i| axles.peak(i, v_mps));
    let axle_limits_mps2 = [0, 1].map(|i| peaks[i].1 / axles.share_mass_kg(i));
    if axle_limits_mps2
        .iter()
        .any(|a| !(a.is_finite() && *a > 0.0))
    {
        return None;
    }
    let (limit_mps2, limited_by) = if axle_limits_mps2[0] <= axle_limits_mps2[1] {
        (axle_limits_mps2[0], LimitAxle::Front)
    } else {
        (axle_limits_mps2[1], LimitAxle::Rear)
    };
    let gradient = (limit_mps2 >= GRADIENT_AT_MPS2).then(|| {
        // On the steady line F_i(α, a_y) = m·s_i·a_y, so dα/da_y = (m·s_i − ∂F/∂a_y)/(∂F/∂α),
        // the partials at the loads of 1 g, the slip where the axle gives its share of it.
        let a = GRADIENT_AT_MPS2;
        let compliance = |i: usize| {
            let mass = axles.share_mass_kg(i);
            let force = |alpha: f64, ay: f64| axles.force_with_loads_of(i, v_mps, alpha, ay);
            let (mut lo, mut hi) = (0.0, peaks[i].0);
            for _ in 0..SLIP_STEPS {
                let mid = 0.5 * (lo + hi);
                if force(mid, a) < mass * a {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let alpha = 0.5 * (lo + hi);
            let h = SLOPE_STEP_RAD.min(0.5 * alpha.max(SLOPE_STEP_RAD));
            let by_slip = (force(alpha + h, a) - force(alpha - h, a)) / (2.0 * h);
            let da = a * ACCELERATION_STEP;
            let by_ay = (force(alpha, a + da) - force(alpha, a - da)) / (2.0 * da);
            (mass - by_ay) / by_slip
        };
        ((compliance(0) - compliance(1)) * G).to_degrees()
    });
    Some(RollPoint {
        front_share: share,
        axle_limits_mps2,
        limit_mps2,
        limited_by,
        understeer_gradient_deg_per_g: gradient.filter(|g| g.is_finite()),
    })
}

/// The study at one speed.
fn speed(inputs: &HandlingInputs, v_mps: f64, setup_share: f64) -> Option<RollSpeed> {
    // Each share is its own car: side by side on the solve's rayon threads.
    let points: Vec<RollPoint> = shares()
        .into_par_iter()
        .map(|share| point(inputs, v_mps, share))
        .collect::<Option<_>>()?;
    let setup = point(inputs, v_mps, setup_share)?;
    let (best_front_share, best_limit_mps2) = best(&points);
    let verdict = verdict(&points, &setup, best_front_share, best_limit_mps2);
    Some(RollSpeed {
        v_mps,
        points,
        setup,
        best_front_share,
        best_limit_mps2,
        verdict,
    })
}

/// Where the axles' own limits cross (the front's falls with the front share, the rear's
/// rises), linear between the study's shares; the better end when they do not cross inside.
fn best(points: &[RollPoint]) -> (f64, f64) {
    let gap = |p: &RollPoint| p.axle_limits_mps2[0] - p.axle_limits_mps2[1];
    for pair in points.windows(2) {
        let (g0, g1) = (gap(&pair[0]), gap(&pair[1]));
        if g0 >= 0.0 && g1 <= 0.0 && g0 > g1 {
            let t = g0 / (g0 - g1);
            let lerp = |a: f64, b: f64| a + t * (b - a);
            let share = lerp(pair[0].front_share, pair[1].front_share);
            let limit = lerp(pair[0].axle_limits_mps2[0], pair[1].axle_limits_mps2[0]);
            return (share, limit);
        }
    }
    let top = points.iter().fold(
        &points[0],
        |b, p| if p.limit_mps2 > b.limit_mps2 { p } else { b },
    );
    (top.front_share, top.limit_mps2)
}

fn percent(share: f64) -> String {
    format!("{:.1} %", share * 100.0)
}

fn g(mps2: f64) -> String {
    format!("{:.3} g", mps2 / G)
}

/// What to do with the roll-stiffness split at this speed, and what it does to the balance.
fn verdict(points: &[RollPoint], setup: &RollPoint, best: f64, top: f64) -> Verdict {
    let (low, high) = (&points[0], &points[points.len() - 1]);
    let spread = points
        .iter()
        .map(|p| p.limit_mps2)
        .fold(f64::NEG_INFINITY, f64::max)
        - points
            .iter()
            .map(|p| p.limit_mps2)
            .fold(f64::INFINITY, f64::min);
    let advice = if spread < NO_EFFECT_MPS2 {
        format!(
            "The split hardly moves the limit: under 0.005 g from {} to {} front.",
            percent(low.front_share),
            percent(high.front_share)
        )
    } else if (best - setup.front_share).abs() <= KEEP_WITHIN {
        format!(
            "Keep the split: the limit ({}) is highest near the setup's {} front, where both \
             axles reach their limits together.",
            g(setup.limit_mps2),
            percent(setup.front_share)
        )
    } else {
        format!(
            "Stiffen the {} in roll: the limit rises from {} at the setup's {} front to {} at \
             {}{}.",
            if best < setup.front_share {
                "rear"
            } else {
                "front"
            },
            g(setup.limit_mps2),
            percent(setup.front_share),
            g(top),
            percent(best),
            if best <= low.front_share || best >= high.front_share {
                " (the study's end)"
            } else {
                ", where both axles reach their limits together"
            }
        )
    };
    let balance = match (
        low.understeer_gradient_deg_per_g,
        high.understeer_gradient_deg_per_g,
    ) {
        (Some(lo), Some(hi)) => format!(
            "Understeer gradient at 1 g: {lo:+.2} deg/g at {} to {hi:+.2} deg/g at {} front \
             ({:+.2} deg/g per +10 %).",
            percent(low.front_share),
            percent(high.front_share),
            (hi - lo) / (high.front_share - low.front_share) * 0.1
        ),
        _ => format!("No understeer gradient at 1 g over the whole span ({BELOW_1G} somewhere)."),
    };
    Verdict { advice, balance }
}
