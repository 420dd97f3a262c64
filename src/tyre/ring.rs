//! The in-plane rigid ring, the second stage of the MF-Swift-style transient tyre (Pacejka, Tire
//! and Vehicle Dynamics 2012 ch. 9; Besselink, Schmeitz and Pacejka 2010): the belt (tread band)
//! is a rigid ring of mass m_b and polar inertia I_b, held to the rim by sidewall springs and
//! dampers, and rests on the road through a vertical residual spring and a contact-patch slip
//! lag. The rim is held by a rig: it moves forward at a constant speed V, at the static loaded
//! height, and spins at a constant Ω; the wheel's own spin dynamics are left out.
//!
//! Axes ISO-W with z up: x forward, rotations positive in the rolling direction (forward rolling
//! has Ω > 0). SI units throughout.
//!
//! States: the belt centre's displacement relative to the rim centre, forward x_b and upward
//! z_b (m), the belt's wind-up angle relative to the rim θ_b (rad), their rates, and the
//! contact-patch deflection u (m).
//!
//! * Road: at the contact point's distance s = V·t from the start, the effective road height w
//!   (m, up) and slope β (rad, dw/ds = tan β).
//! * Vertical: the residual compression is ρ_r = w + F0/c_z − z_b with 1/c_z = 1/c_bz + 1/c_rz,
//!   so that at rest on a flat road (w = 0, z_b = F0/c_bz) the residual compression is F0/c_rz
//!   and the residual spring carries exactly F0. Its rate is dρ_r/dt = V·tan β − ż_b, and the
//!   road pushes the belt up with F_rz = max(0, c_rz·ρ_r + k_rz·dρ_r/dt) while ρ_r > 0, and 0
//!   once the belt has lifted off (ρ_r ≤ 0). The belt obeys
//!   m_b·z̈_b = F_rz − c_bz·z_b − k_bz·ż_b. No gravity acts on the belt: its weight (m_b·g, about
//!   24 N for an FS slick) is counted in the static load F0.
//! * Slip: the belt's contact point slides along the road's tangent (cos β, sin β) at
//!   V_sx = (V + ẋ_b)·cos β + ż_b·sin β − r_e·(Ω + θ̇_b) (ISO: V_sx = V_cx − Ω·r_e, negative
//!   when driving), with the effective rolling radius r_e(F_rz) = r_e0 + (dr_e/dF)·(F_rz − F0).
//!   The effective road's curvature (the rotation of the effective plane, β̇ = V·dβ/ds), which
//!   MF-Swift adds to the rolling speed, is left out: the enveloping computes it, the ring does
//!   not use it.
//! * Contact-patch lag, in deflection form as in [`super::relaxation`] (which writes its slip
//!   velocity with the opposite sign, Vsx = κ·|Vx|): du/dt + |V|·u/σ_c = −V_sx, with the
//!   lagged slip κ_c = u/σ_c and the contact force Fx_c = fx(κ_c, F_rz). Off the road
//!   (F_rz = 0) the force is 0 and no slip builds up: du/dt = −|V|·u/σ_c. Nothing divides by
//!   the speed: at V = 0 the deflection integrates the slip velocity, and the force follows the
//!   tyre's own saturation.
//! * Longitudinal and vertical: F_rz is the vertical part of the normal force, which tilts with
//!   the effective road, and Fx_c acts along its tangent:
//!   m_b·ẍ_b = Fx_c·cos β − F_rz·tan β − c_bx·x_b − k_bx·ẋ_b and the vertical equation above
//!   gains Fx_c·sin β.
//! * Wind-up: I_b·θ̈_b = −Fx_c·r_l − c_bθ·θ_b − k_bθ·θ̇_b, r_l the loaded radius: a driving force
//!   at the road holds the belt back against the rim.
//!
//! On the rim the sidewalls exert Fx = c_bx·x_b + k_bx·ẋ_b (forward), Fz = c_bz·z_b + k_bz·ż_b
//! (up) and the wind-up torque c_bθ·θ_b + k_bθ·θ̇_b (in the rolling direction; −Fx·r_l in steady
//! driving).
//!
//! Integration: classical fixed-step RK4. The step resolves the fastest of the in-contact
//! vertical, wind-up and longitudinal modes with at least 40 steps per period (for an overdamped
//! mode, its fast real root), takes at least 8 steps per contact lag time σ_c/|V|, and is at most
//! 0.5 ms. RK4 then lowers the fastest mode's frequency by (ωh)⁴/120 ≈ 5·10⁻⁶ of itself and
//! damps it by (ωh)⁶/144 ≈ 10⁻⁷ per step. The modes counted include the patch's own stiffness
//! Kxκ/σ_c, which ties the belt to the road while the tread sticks (about 173 Hz coupled
//! longitudinal/wind-up for an FS slick at standstill).
//!
//! Size: a run takes at most [`MAX_STEPS`] steps (about a third of a second of computing; the
//! team's slick rolls the 10 m cleat run at 1 km/h in some 260 000) and is refused before it
//! starts when it would take more, or when the step is not a positive time (a stiffness or
//! damping so large that no step resolves it), saying so. It returns at most [`MAX_SAMPLES`]
//! samples: a longer run keeps one sample every k steps, the smallest k that fits, and says so
//! ([`RingRun::thinning`]).

use std::f64::consts::TAU;

use crate::table::format_significant;

/// Steps per period of the fastest sidewall mode.
const STEPS_PER_PERIOD: f64 = 40.0;
/// Steps per contact lag time σ_c/|V|.
const STEPS_PER_LAG: f64 = 8.0;
/// The longest step, s.
const MAX_STEP_S: f64 = 0.5e-3;
/// Most integration steps of one run.
pub const MAX_STEPS: usize = 1_000_000;
/// Most samples one run returns (the team's slick takes 3662 steps over the cleat run at
/// 60 km/h, all of them kept).
pub const MAX_SAMPLES: usize = 4001;

/// The in-plane rigid ring at one static load, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ring {
    pub belt_mass_kg: f64,
    /// Belt polar moment of inertia (BELT_IYY), kg·m².
    pub belt_inertia_kgm2: f64,
    /// Sidewall stiffnesses: longitudinal and vertical (N/m), wind-up (N·m/rad).
    pub sidewall_x_n_per_m: f64,
    pub sidewall_z_n_per_m: f64,
    pub sidewall_windup_nm_per_rad: f64,
    /// Sidewall dampings: N·s/m, N·s/m, N·m·s/rad.
    pub damping_x_ns_per_m: f64,
    pub damping_z_ns_per_m: f64,
    pub damping_windup_nms_per_rad: f64,
    /// Residual vertical stiffness below the belt, N/m, and its damping, N·s/m.
    pub residual_z_n_per_m: f64,
    pub residual_damping_z_ns_per_m: f64,
    /// Relaxation length of the contact-patch slip lag, m: half the contact length plus the residual longitudinal compliance as length (a + Kxκ/c_rx).
    pub contact_lag_m: f64,
    /// Kxκ at the static load, N: with σ_c it sets the contact patch's own stiffness Kxκ/σ_c,
    /// which the integration step resolves.
    pub slip_stiffness_n: f64,
    /// Static load, N, the loaded radius there (lever arm of Fx about the belt centre), m, the effective rolling radius there, m, and its slope with load, m/N.
    pub static_load_n: f64,
    pub loaded_radius_m: f64,
    pub rolling_radius_m: f64,
    pub rolling_radius_per_n: f64,
}

/// The ring's state: the belt relative to the rim, and the contact-patch deflection.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RingState {
    /// Belt centre displacement relative to the rim centre, forward x_b and upward z_b, m.
    pub x_m: f64,
    pub z_m: f64,
    /// Belt wind-up angle θ_b relative to the rim, rad, positive in the rolling direction.
    pub windup_rad: f64,
    /// Their rates, m/s, m/s and rad/s.
    pub x_rate_mps: f64,
    pub z_rate_mps: f64,
    pub windup_rate_radps: f64,
    /// Contact-patch deflection u, m: the lagged slip is u/σ_c.
    pub contact_m: f64,
}

/// One sample of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RingSample {
    /// Time since the start, s, and the distance the rim has covered, m.
    pub t_s: f64,
    pub s_m: f64,
    /// Forces of the sidewalls on the axle: forward and upward, N.
    pub fx_axle_n: f64,
    pub fz_axle_n: f64,
    /// Wind-up torque of the sidewalls on the rim, N·m, positive in the rolling direction.
    pub windup_nm: f64,
    /// Road forces on the belt: longitudinal Fx_c and normal F_rz, N.
    pub fx_contact_n: f64,
    pub fz_contact_n: f64,
    /// The lagged slip ratio κ_c = u/σ_c the contact force is evaluated at.
    pub kappa_contact: f64,
}

/// What one run of the ring gave: its samples, and how they were taken from the steps.
#[derive(Debug, Clone, PartialEq)]
pub struct RingRun {
    /// From t = 0 every `stride` steps, and the last step.
    pub samples: Vec<RingSample>,
    /// The integration step, s, and how many were taken.
    pub step_s: f64,
    pub steps: usize,
    /// Steps between two samples: 1 unless the run has more than [`MAX_SAMPLES`] steps.
    pub stride: usize,
}

impl RingRun {
    /// Why the samples are fewer than the steps, for the tables and the screen ("one sample
    /// every 55 steps of 0.164 ms"): `None` when every step is kept.
    pub fn thinning(&self) -> Option<String> {
        (self.stride > 1).then(|| {
            format!(
                "one sample every {} steps of {} ms",
                self.stride,
                format_significant(self.step_s * 1e3, 3)
            )
        })
    }
}

/// How the rig moves the rim: forward speed V, m/s, and spin Ω, rad/s.
#[derive(Debug, Clone, Copy)]
struct Rim {
    speed_mps: f64,
    spin_radps: f64,
}

/// The effective road under the contact point at one instant.
#[derive(Debug, Clone, Copy)]
struct Road {
    height_m: f64,
    tan_slope: f64,
    cos_slope: f64,
}

impl Road {
    /// From the road closure's (w, β), m and rad.
    fn new((height_m, slope_rad): (f64, f64)) -> Self {
        Road {
            height_m,
            tan_slope: slope_rad.tan(),
            cos_slope: slope_rad.cos(),
        }
    }
}

/// The road's forces on the belt at one state.
#[derive(Debug, Clone, Copy)]
struct Contact {
    fx_n: f64,
    fz_n: f64,
    kappa: f64,
}

/// The forces of the sidewalls on the rim (the belt feels the opposite).
#[derive(Debug, Clone, Copy)]
struct Sidewall {
    fx_n: f64,
    fz_n: f64,
    windup_nm: f64,
}

impl RingState {
    /// `self + h·rate`, field by field.
    fn plus(&self, rate: &RingState, h: f64) -> RingState {
        RingState {
            x_m: self.x_m + h * rate.x_m,
            z_m: self.z_m + h * rate.z_m,
            windup_rad: self.windup_rad + h * rate.windup_rad,
            x_rate_mps: self.x_rate_mps + h * rate.x_rate_mps,
            z_rate_mps: self.z_rate_mps + h * rate.z_rate_mps,
            windup_rate_radps: self.windup_rate_radps + h * rate.windup_rate_radps,
            contact_m: self.contact_m + h * rate.contact_m,
        }
    }
}

/// The steps of `step_s` that reach `duration_s`, or why the run is not made: a step that is
/// not a positive time, or more than [`MAX_STEPS`] of them.
fn steps_within_limit(duration_s: f64, step_s: f64) -> Result<usize, String> {
    let steps = (duration_s / step_s).ceil();
    if !(step_s > 0.0 && steps.is_finite()) {
        return Err(format!(
            "the rigid ring has no finite integration step ({step_s} s): its stiffnesses, \
             dampings or masses give no finite fastest mode"
        ));
    }
    if steps > MAX_STEPS as f64 {
        return Err(format!(
            "the rigid ring would take {steps:.3e} steps of {} ms over {} s, more than the \
             {MAX_STEPS} a run may take (its fastest mode needs that short a step)",
            format_significant(step_s * 1e3, 3),
            format_significant(duration_s, 3)
        ));
    }
    Ok(steps as usize)
}

/// The magnitude of the fastest root of m·λ² + k·λ + c = 0, rad/s: the natural frequency of an
/// underdamped mode, the fast real root of an overdamped one.
fn fastest_root(stiffness: f64, damping: f64, mass: f64) -> f64 {
    let omega = (stiffness / mass).sqrt();
    let zeta = damping / (2.0 * (stiffness * mass).sqrt());
    if zeta > 1.0 {
        omega * (zeta + (zeta * zeta - 1.0).sqrt())
    } else {
        omega
    }
}

impl Ring {
    /// Rim-fixed, free-tyre (no road contact) natural frequencies, Hz: longitudinal, vertical,
    /// wind-up, √(c_bx/m_b), √(c_bz/m_b), √(c_bθ/I_b) over 2π (these are the property file's
    /// FREQ_LONG, FREQ_LONG, FREQ_WINDUP by construction).
    pub fn free_frequencies_hz(&self) -> [f64; 3] {
        [
            self.sidewall_x_n_per_m / self.belt_mass_kg,
            self.sidewall_z_n_per_m / self.belt_mass_kg,
            self.sidewall_windup_nm_per_rad / self.belt_inertia_kgm2,
        ]
        .map(|omega_squared| omega_squared.sqrt() / TAU)
    }

    /// Vertical natural frequency in road contact, rim fixed, Hz: the belt between the sidewall
    /// and the residual spring, √((c_bz + c_rz)/m_b)/2π.
    pub fn vertical_contact_frequency_hz(&self) -> f64 {
        ((self.sidewall_z_n_per_m + self.residual_z_n_per_m) / self.belt_mass_kg).sqrt() / TAU
    }

    /// Overall static stiffnesses of the chain, N/m: vertical c_z = 1/(1/c_bz + 1/c_rz), and
    /// longitudinal for a tyre of slip stiffness `kxk_n` (N per unit slip), the sidewall, the
    /// wind-up and the contact patch in series: 1/(1/c_bx + r_l·r_e/c_bθ + σ_c/Kxκ). The wind-up
    /// term is r_l·r_e rather than r_l²: Fx acts at the loaded radius, while the belt's rotation
    /// moves the contact point by the effective rolling radius.
    pub fn static_stiffnesses(&self, kxk_n: f64) -> (f64, f64) {
        let vertical = 1.0 / (1.0 / self.sidewall_z_n_per_m + 1.0 / self.residual_z_n_per_m);
        let longitudinal = 1.0
            / (1.0 / self.sidewall_x_n_per_m
                + self.loaded_radius_m * self.rolling_radius_m / self.sidewall_windup_nm_per_rad
                + self.contact_lag_m / kxk_n);
        (vertical, longitudinal)
    }

    /// The model's integration step at speed V, s: 40 steps per period of the fastest of the
    /// in-contact vertical, wind-up and longitudinal modes, 8 per contact lag time σ_c/|V|, and
    /// at most 0.5 ms.
    pub fn step_s(&self, speed_mps: f64) -> f64 {
        // The contact patch's own stiffness Kxκ/σ_c stiffens the longitudinal and wind-up
        // modes while the tread sticks (at low speed).
        let patch = self.slip_stiffness_n / self.contact_lag_m;
        let lever = self.loaded_radius_m * self.rolling_radius_m;
        let fastest = [
            fastest_root(
                self.sidewall_z_n_per_m + self.residual_z_n_per_m,
                self.damping_z_ns_per_m + self.residual_damping_z_ns_per_m,
                self.belt_mass_kg,
            ),
            fastest_root(
                self.sidewall_windup_nm_per_rad + lever * patch,
                self.damping_windup_nms_per_rad,
                self.belt_inertia_kgm2,
            ),
            fastest_root(
                self.sidewall_x_n_per_m + patch,
                self.damping_x_ns_per_m,
                self.belt_mass_kg,
            ),
        ]
        .into_iter()
        .fold(0.0, f64::max);
        let modes = TAU / (STEPS_PER_PERIOD * fastest);
        let lag = self.contact_lag_m / (STEPS_PER_LAG * speed_mps.abs());
        MAX_STEP_S.min(modes).min(lag)
    }

    /// The static state on a flat road: the belt pushed up by F0/c_bz, at rest, no slip.
    pub fn static_state(&self) -> RingState {
        RingState {
            z_m: self.static_load_n / self.sidewall_z_n_per_m,
            ..RingState::default()
        }
    }

    /// Rolls the ring for `duration_s` at `speed_mps` with the rim spin `omega_radps`, starting
    /// from the static state; see [`Ring::roll_from`].
    pub fn roll(
        &self,
        speed_mps: f64,
        omega_radps: f64,
        duration_s: f64,
        road: impl Fn(f64) -> (f64, f64),
        fx: impl Fn(f64, f64) -> f64,
    ) -> Result<RingRun, String> {
        self.roll_from(
            self.static_state(),
            speed_mps,
            omega_radps,
            duration_s,
            road,
            fx,
        )
    }

    /// Rolls the ring from `start` for `duration_s` (a duration, so that a run at standstill is
    /// defined) at `speed_mps` with the rim spin `omega_radps`. `road(s)` gives the effective
    /// road (w m, β rad) at the contact point's distance s from the start, and `fx(κ, Fz)` the
    /// tyre's steady longitudinal force, N. Steps of [`Ring::step_s`] from t = 0 to the first
    /// step at or past `duration_s`, sampled every step or, past [`MAX_SAMPLES`], every k-th;
    /// refused when that takes more than [`MAX_STEPS`] steps.
    pub fn roll_from(
        &self,
        start: RingState,
        speed_mps: f64,
        omega_radps: f64,
        duration_s: f64,
        road: impl Fn(f64) -> (f64, f64),
        fx: impl Fn(f64, f64) -> f64,
    ) -> Result<RingRun, String> {
        let rim = Rim {
            speed_mps,
            spin_radps: omega_radps,
        };
        let h = self.step_s(speed_mps);
        let steps = steps_within_limit(duration_s.max(0.0), h)?;
        let stride = if steps < MAX_SAMPLES {
            1
        } else {
            steps.div_ceil(MAX_SAMPLES - 2)
        };
        let road_at = |t: f64| Road::new(road(speed_mps * t));
        let mut samples = Vec::with_capacity(steps / stride + 2);
        let mut state = start;
        let mut road_now = road_at(0.0);
        for k in 0..steps {
            let t = k as f64 * h;
            let (road_mid, road_end) = (road_at(t + 0.5 * h), road_at(t + h));
            let contact = self.contact(&state, rim, &road_now, &fx);
            if k % stride == 0 {
                samples.push(self.sample(t, speed_mps, &state, &contact));
            }
            let k1 = self.rate(&state, rim, &road_now, &contact);
            let k2 = self.rate_at(&state.plus(&k1, 0.5 * h), rim, &road_mid, &fx);
            let k3 = self.rate_at(&state.plus(&k2, 0.5 * h), rim, &road_mid, &fx);
            let k4 = self.rate_at(&state.plus(&k3, h), rim, &road_end, &fx);
            state = state
                .plus(&k1, h / 6.0)
                .plus(&k2, h / 3.0)
                .plus(&k3, h / 3.0)
                .plus(&k4, h / 6.0);
            road_now = road_end;
        }
        let t = steps as f64 * h;
        let contact = self.contact(&state, rim, &road_now, &fx);
        samples.push(self.sample(t, speed_mps, &state, &contact));
        Ok(RingRun {
            samples,
            step_s: h,
            steps,
            stride,
        })
    }

    /// The overall static deflection F0/c_z, m: how far the rim centre sits below its unloaded
    /// height over a flat road.
    fn static_deflection_m(&self) -> f64 {
        self.static_load_n * (1.0 / self.sidewall_z_n_per_m + 1.0 / self.residual_z_n_per_m)
    }

    /// The road's forces on the belt at `state`: the residual spring and damper while in
    /// contact (never pulling), and the tyre's force at the lagged slip.
    fn contact(
        &self,
        state: &RingState,
        rim: Rim,
        road: &Road,
        fx: &impl Fn(f64, f64) -> f64,
    ) -> Contact {
        let compression = road.height_m + self.static_deflection_m() - state.z_m;
        let compression_rate = rim.speed_mps * road.tan_slope - state.z_rate_mps;
        let fz_n = if compression > 0.0 {
            (self.residual_z_n_per_m * compression
                + self.residual_damping_z_ns_per_m * compression_rate)
                .max(0.0)
        } else {
            0.0
        };
        let kappa = state.contact_m / self.contact_lag_m;
        let fx_n = if fz_n > 0.0 { fx(kappa, fz_n) } else { 0.0 };
        Contact { fx_n, fz_n, kappa }
    }

    /// The sidewalls' forces on the rim at `state`.
    fn sidewall(&self, state: &RingState) -> Sidewall {
        Sidewall {
            fx_n: self.sidewall_x_n_per_m * state.x_m + self.damping_x_ns_per_m * state.x_rate_mps,
            fz_n: self.sidewall_z_n_per_m * state.z_m + self.damping_z_ns_per_m * state.z_rate_mps,
            windup_nm: self.sidewall_windup_nm_per_rad * state.windup_rad
                + self.damping_windup_nms_per_rad * state.windup_rate_radps,
        }
    }

    /// The state's rate of change with the road's forces `contact` already known.
    fn rate(&self, state: &RingState, rim: Rim, road: &Road, contact: &Contact) -> RingState {
        let rolling_radius =
            self.rolling_radius_m + self.rolling_radius_per_n * (contact.fz_n - self.static_load_n);
        let sin_slope = road.tan_slope * road.cos_slope;
        // The belt's contact point slides along the road's tangent (cos β, sin β).
        let slip_velocity = (rim.speed_mps + state.x_rate_mps) * road.cos_slope
            + state.z_rate_mps * sin_slope
            - rolling_radius * (rim.spin_radps + state.windup_rate_radps);
        // Off the road the tread is free: its deflection relaxes and no slip builds up.
        let slip_input = if contact.fz_n > 0.0 {
            -slip_velocity
        } else {
            0.0
        };
        let sidewall = self.sidewall(state);
        RingState {
            x_m: state.x_rate_mps,
            z_m: state.z_rate_mps,
            windup_rad: state.windup_rate_radps,
            x_rate_mps: (contact.fx_n * road.cos_slope
                - contact.fz_n * road.tan_slope
                - sidewall.fx_n)
                / self.belt_mass_kg,
            z_rate_mps: (contact.fz_n + contact.fx_n * sin_slope - sidewall.fz_n)
                / self.belt_mass_kg,
            windup_rate_radps: (-contact.fx_n * self.loaded_radius_m - sidewall.windup_nm)
                / self.belt_inertia_kgm2,
            contact_m: slip_input - rim.speed_mps.abs() * state.contact_m / self.contact_lag_m,
        }
    }

    /// The state's rate of change.
    fn rate_at(
        &self,
        state: &RingState,
        rim: Rim,
        road: &Road,
        fx: &impl Fn(f64, f64) -> f64,
    ) -> RingState {
        self.rate(state, rim, road, &self.contact(state, rim, road, fx))
    }

    /// The outputs at time `t`.
    fn sample(&self, t: f64, speed_mps: f64, state: &RingState, contact: &Contact) -> RingSample {
        let sidewall = self.sidewall(state);
        RingSample {
            t_s: t,
            s_m: speed_mps * t,
            fx_axle_n: sidewall.fx_n,
            fz_axle_n: sidewall.fz_n,
            windup_nm: sidewall.windup_nm,
            fx_contact_n: contact.fx_n,
            fz_contact_n: contact.fz_n,
            kappa_contact: contact.kappa,
        }
    }
}
