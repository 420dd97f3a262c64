//! Time-domain integration of the half car over a road: profiles, bumps and synthesised ISO roads,
//! each wheel on the raw road (point contact) or, for profiles and bumps, on its axle's road as
//! the tyre envelops it ([`super::contact`]), found once when the road is prepared.
//!
//! The road is taken as linear between time steps (first-order hold) and the linear system is
//! stepped exactly for such an input: with the augmented matrix [[A, B, 0], [0, 0, I], [0, 0, 0]]·dt,
//! its exponential holds Φ = e^(A·dt), Γ₀ and Γ₁, and x_{k+1} = Φ·x_k + Γ₀·w_k + Γ₁·(w_{k+1} − w_k)/dt.
//! On a synthesised road (which repeats every L) the run starts in the periodic steady state,
//! x₀ = (I − Φᴺ)⁻¹·x_N(from rest), so one period's mean square is the RMS with no transient.
//!
//! A run over a profile or bump takes at most [`MAX_RUN_STEPS`] steps: the optimisation and the
//! ranking run it some 800 times, so a longer one (a long road at walking pace, a very stiff
//! tyre) is refused before its road is sampled, saying how many steps it would take and what
//! shortens it. A synthesised road has at most 2^18 samples (160 m at 1 mm) and needs no limit.

use nalgebra::SMatrix;

use super::contact::{AxleSteps, bump_profile, envelop_road, reach_m};
use super::model::{HalfCar, Mat8, OUTPUTS};
use super::road::{Profile, SynthRoad, bump_height_at};
use crate::table::format_significant;
use crate::tyre::envelope::{Cams, EffectiveRoad};

/// Steps per period of the highest wheel-hop estimate, at least.
const STEPS_PER_HOP_PERIOD: f64 = 30.0;
/// Steps over the bump's length, at least.
const STEPS_PER_BUMP: f64 = 40.0;
/// A bump run goes on this long after the rear wheel has left the bump, s.
pub const BUMP_SETTLE_S: f64 = 3.0;
/// Most time steps of one run over a profile or bump (8 MB of road inputs, and a few seconds
/// for the whole optimisation): 60 m of profile at 1 km/h takes about 100 000.
pub const MAX_RUN_STEPS: usize = 500_000;

/// The stepping matrices of one damper pair, each kept by columns so that a step works on all
/// the rows of a column at once (the processor's vector lanes); every row's sum is still added
/// column by column in order, as a row-by-row product would.
#[derive(Debug, Clone, PartialEq)]
struct Stepper {
    /// Φ's columns: `phi[j][i]` = Φ(i, j).
    phi: [[f64; 8]; 8],
    /// Γ₀'s and Γ₁'s columns, one per wheel input.
    gamma0: [[f64; 8]; 2],
    gamma1: [[f64; 8]; 2],
    /// The outputs' C and D by columns.
    c: [[f64; OUTPUTS]; 8],
    d: [[f64; OUTPUTS]; 2],
    phi_matrix: Mat8,
}

impl Stepper {
    fn new(car: &HalfCar, dampers: [f64; 2], dt: f64) -> Stepper {
        let ss = car.state_space(dampers);
        let mut aug = SMatrix::<f64, 12, 12>::zeros();
        aug.fixed_view_mut::<8, 8>(0, 0).copy_from(&(ss.a * dt));
        aug.fixed_view_mut::<8, 2>(0, 8).copy_from(&(ss.b * dt));
        aug[(8, 10)] = dt;
        aug[(9, 11)] = dt;
        let e = aug.exp();
        let phi_matrix: Mat8 = e.fixed_view::<8, 8>(0, 0).into_owned();
        Stepper {
            phi: std::array::from_fn(|j| std::array::from_fn(|i| e[(i, j)])),
            gamma0: std::array::from_fn(|j| std::array::from_fn(|i| e[(i, 8 + j)])),
            // The exponential's ẇ block multiplies (w_{k+1} − w_k)/dt; fold the 1/dt in.
            gamma1: std::array::from_fn(|j| std::array::from_fn(|i| e[(i, 10 + j)] / dt)),
            c: std::array::from_fn(|j| std::array::from_fn(|i| ss.c[(i, j)])),
            d: std::array::from_fn(|j| std::array::from_fn(|i| ss.d[(i, j)])),
            phi_matrix,
        }
    }

    #[inline(always)]
    fn step(&self, x: &[f64; 8], w: [f64; 2], w_next: [f64; 2]) -> [f64; 8] {
        let dw = [w_next[0] - w[0], w_next[1] - w[1]];
        let mut v = [0.0; 8];
        for (column, xj) in self.phi.iter().zip(x) {
            for (v, p) in v.iter_mut().zip(column) {
                *v += p * xj;
            }
        }
        for (i, v) in v.iter_mut().enumerate() {
            *v = *v
                + self.gamma0[0][i] * w[0]
                + self.gamma0[1][i] * w[1]
                + self.gamma1[0][i] * dw[0]
                + self.gamma1[1][i] * dw[1];
        }
        v
    }

    #[inline(always)]
    fn outputs(&self, x: &[f64; 8], w: [f64; 2]) -> [f64; OUTPUTS] {
        let mut v: [f64; OUTPUTS] =
            std::array::from_fn(|i| self.d[0][i] * w[0] + self.d[1][i] * w[1]);
        for (column, xj) in self.c.iter().zip(x) {
            for (v, c) in v.iter_mut().zip(column) {
                *v += c * xj;
            }
        }
        v
    }
}

/// RMS and largest absolute value of the six outputs over a run.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeRun {
    pub rms: [f64; OUTPUTS],
    pub largest: [f64; OUTPUTS],
    pub duration_s: f64,
    pub steps: usize,
}

/// The road under both wheels at every time step, prepared once for any dampers.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeRoad {
    pub dt_s: f64,
    /// [w_f, w_r] at t = k·dt.
    inputs: Vec<[f64; 2]>,
    /// The inputs repeat (a synthesised road): start in the periodic steady state.
    periodic: bool,
    /// What the tyres' enveloping found on each axle's road [front, rear]; `None` for point
    /// contact.
    pub enveloped: Option<[AxleSteps; 2]>,
}

impl TimeRoad {
    /// One period of a synthesised road at `speed_mps`: the front wheel on the samples, the rear
    /// wheel l behind it (point contact: a random road is not enveloped).
    pub fn synthesised(wheelbase_m: f64, road: &SynthRoad, speed_mps: f64) -> TimeRoad {
        let l = wheelbase_m;
        TimeRoad {
            dt_s: road.dx_m / speed_mps,
            inputs: (0..road.heights_m.len())
                .map(|k| {
                    let x = k as f64 * road.dx_m;
                    [road.heights_m[k], road.height_at(x - l)]
                })
                .collect(),
            periodic: true,
            enveloped: None,
        }
    }

    /// The car driven over the whole profile: the front wheel from its first sample until the
    /// rear wheel reaches its last; the road is level beyond the ends.
    /// Errors when the run would take more than [`MAX_RUN_STEPS`] steps.
    pub fn profile(car: &HalfCar, profile: &Profile, speed_mps: f64) -> Result<TimeRoad, String> {
        let height = |x| profile.height_at(x);
        Ok(Run::profile(car, profile, speed_mps)?.roll(height, height))
    }

    /// [`TimeRoad::profile`] with each wheel on its axle's enveloped road, `cams` [front, rear]:
    /// the same time steps, so its RMS values compare with point contact's one for one.
    pub fn enveloped_profile(
        car: &HalfCar,
        profile: &Profile,
        cams: &[Cams; 2],
        speed_mps: f64,
    ) -> Result<TimeRoad, String> {
        Run::profile(car, profile, speed_mps)?.enveloped(profile, cams)
    }

    /// A (1 − cos) bump: from the front wheel reaching it until [`BUMP_SETTLE_S`] after the rear
    /// wheel has left it. Errors when the run would take more than [`MAX_RUN_STEPS`] steps.
    pub fn bump(
        car: &HalfCar,
        height_m: f64,
        length_m: f64,
        speed_mps: f64,
    ) -> Result<TimeRoad, String> {
        let height = |x| bump_height_at(height_m, length_m, x);
        Ok(Run::bump(car, length_m, speed_mps, [0.0, 0.0])?.roll(height, height))
    }

    /// A (1 − cos) bump felt through the tyres: the bump sampled ([`bump_profile`]) and enveloped
    /// for each axle, `cams` [front, rear]. The run starts as the front cams reach the bump and
    /// ends [`BUMP_SETTLE_S`] after the rear cams have left it.
    pub fn enveloped_bump(
        car: &HalfCar,
        height_m: f64,
        length_m: f64,
        cams: &[Cams; 2],
        speed_mps: f64,
    ) -> Result<TimeRoad, String> {
        Run::bump(car, length_m, speed_mps, cams.map(|c| reach_m(&c)))?
            .enveloped(&bump_profile(height_m, length_m), cams)
    }

    /// The run with dampers [C_f, C_r].
    pub fn run(&self, car: &HalfCar, dampers: [f64; 2]) -> TimeRun {
        let stepper = Stepper::new(car, dampers, self.dt_s);
        let n = self.inputs.len();
        let start = if self.periodic {
            self.periodic_start(&stepper)
        } else {
            static_state(car, self.inputs[0])
        };
        let mut x = start;
        let mut sum_sq = [0.0; OUTPUTS];
        let mut largest = [0.0f64; OUTPUTS];
        for k in 0..n {
            let y = stepper.outputs(&x, self.inputs[k]);
            for i in 0..OUTPUTS {
                sum_sq[i] += y[i] * y[i];
                largest[i] = largest[i].max(y[i].abs());
            }
            if k + 1 < n {
                x = stepper.step(&x, self.inputs[k], self.inputs[k + 1]);
            }
        }
        // A period of a repeating road is N steps long; a run's N samples span N − 1 steps.
        let steps = if self.periodic { n } else { n - 1 };
        TimeRun {
            rms: sum_sq.map(|s| (s / n as f64).sqrt()),
            largest,
            duration_s: steps as f64 * self.dt_s,
            steps,
        }
    }

    /// x₀ = (I − Φᴺ)⁻¹·x_N with x_N the state after one period from rest.
    fn periodic_start(&self, stepper: &Stepper) -> [f64; 8] {
        let n = self.inputs.len();
        let mut x = [0.0; 8];
        for k in 0..n {
            x = stepper.step(&x, self.inputs[k], self.inputs[(k + 1) % n]);
        }
        let mut phi_n = stepper.phi_matrix;
        let mut done = 1;
        while done < n {
            phi_n *= phi_n;
            done *= 2;
        }
        let system = Mat8::identity() - phi_n;
        let rhs = nalgebra::SVector::<f64, 8>::from(x);
        match system.lu().solve(&rhs) {
            Some(x0) if x0.iter().all(|v| v.is_finite()) && done == n => {
                std::array::from_fn(|i| x0[i])
            }
            _ => x,
        }
    }
}

/// The front wheel's positions of a run over a profile or bump, x₀ + k·v·dt for k = 0..=steps,
/// the rear wheel l behind it.
struct Run {
    dt_s: f64,
    x0_m: f64,
    steps: usize,
    speed_mps: f64,
    wheelbase_m: f64,
}

impl Run {
    /// Over the whole profile: steps no longer than its closest samples nor 1/30 of the fastest
    /// wheel-hop period, from the front wheel on the first sample to the rear wheel on the last.
    fn profile(car: &HalfCar, profile: &Profile, speed_mps: f64) -> Result<Run, String> {
        let l = car.wheelbase_m();
        let (_, hop) = car.mode_bounds_rad_s();
        let dt = (profile.min_spacing_m() / speed_mps)
            .min(2.0 * std::f64::consts::PI / hop / STEPS_PER_HOP_PERIOD);
        let duration = (profile.length_m() + l) / speed_mps;
        Ok(Run {
            dt_s: dt,
            x0_m: profile.x_m[0],
            steps: steps_within_limit(PROFILE_RUN, duration, dt, speed_mps)?,
            speed_mps,
            wheelbase_m: l,
        })
    }

    /// Over a bump of `length_m` starting at x = 0, with [`STEPS_PER_BUMP`] steps over it at
    /// least: from `reach_m[0]` before it (the front tyre's first touch) until [`BUMP_SETTLE_S`]
    /// after the rear wheel is `reach_m[1]` past it.
    fn bump(
        car: &HalfCar,
        length_m: f64,
        speed_mps: f64,
        reach_m: [f64; 2],
    ) -> Result<Run, String> {
        let l = car.wheelbase_m();
        let (_, hop) = car.mode_bounds_rad_s();
        let dt = (length_m / speed_mps / STEPS_PER_BUMP)
            .min(2.0 * std::f64::consts::PI / hop / STEPS_PER_HOP_PERIOD);
        let duration = (reach_m[0] + length_m + reach_m[1] + l) / speed_mps + BUMP_SETTLE_S;
        Ok(Run {
            dt_s: dt,
            x0_m: -reach_m[0],
            steps: steps_within_limit(BUMP_RUN, duration, dt, speed_mps)?,
            speed_mps,
            wheelbase_m: l,
        })
    }

    /// The road heights under the front and rear wheel at every step.
    fn roll(&self, front: impl Fn(f64) -> f64, rear: impl Fn(f64) -> f64) -> TimeRoad {
        TimeRoad {
            dt_s: self.dt_s,
            inputs: (0..=self.steps)
                .map(|k| {
                    let x = self.x0_m + k as f64 * self.dt_s * self.speed_mps;
                    [front(x), rear(x - self.wheelbase_m)]
                })
                .collect(),
            periodic: false,
            enveloped: None,
        }
    }

    /// Each axle's wheel on its enveloped `road`, found once at the run's spacing v·dt.
    fn enveloped(&self, road: &Profile, cams: &[Cams; 2]) -> Result<TimeRoad, String> {
        let spacing = self.dt_s * self.speed_mps;
        let front = envelop_road(road, &cams[0], spacing)?;
        let rear = envelop_road(road, &cams[1], spacing)?;
        let mut time_road = self.roll(|x| front.at(x).0, |x| rear.at(x).0);
        let found = |road: EffectiveRoad, cams: Cams| AxleSteps {
            cams,
            steps: road.steps_over_max,
        };
        time_road.enveloped = Some([found(front, cams[0]), found(rear, cams[1])]);
        Ok(time_road)
    }
}

/// What a run goes over, and what makes it take fewer steps, for the refusal.
struct RunKind {
    road: &'static str,
    fewer: &'static str,
}

const PROFILE_RUN: RunKind = RunKind {
    road: "profile",
    fewer: "a higher ride speed, a shorter profile or softer tyres take fewer",
};
const BUMP_RUN: RunKind = RunKind {
    road: "bump",
    fewer: "a longer bump, a lower ride speed or softer tyres take fewer",
};

/// The steps of `dt_s` a run of `duration_s` takes, or why it is not run: more than
/// [`MAX_RUN_STEPS`], or a step that is not a positive time (a model without finite modes).
fn steps_within_limit(
    kind: RunKind,
    duration_s: f64,
    dt_s: f64,
    speed_mps: f64,
) -> Result<usize, String> {
    let steps = (duration_s / dt_s).ceil();
    let road = kind.road;
    if !(dt_s > 0.0 && steps.is_finite()) {
        return Err(format!(
            "the time-domain run over the {road} has no finite time step ({dt_s} s): the \
             half car's wheel-hop mode is not finite"
        ));
    }
    if steps > MAX_RUN_STEPS as f64 {
        return Err(format!(
            "the time-domain run over the {road} would take {steps:.3e} steps of {} ms \
             ({duration_s:.1} s at {:.1} km/h), more than the {MAX_RUN_STEPS} a run may take; {}",
            format_significant(dt_s * 1e3, 3),
            speed_mps * 3.6,
            kind.fewer
        ));
    }
    Ok(steps as usize)
}

/// The static state with the wheels on road heights `w`: K·q = B_q·w, q̇ = 0.
fn static_state(car: &HalfCar, w: [f64; 2]) -> [f64; 8] {
    let q = car
        .stiffness()
        .lu()
        .solve(&(car.road_input() * nalgebra::SVector::<f64, 2>::from(w)));
    let mut x = [0.0; 8];
    if let Some(q) = q {
        for i in 0..4 {
            x[i] = q[i];
        }
    }
    x
}
