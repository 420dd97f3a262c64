//! The quasi-steady car and its trim at (v, aₓ, a_y): what each axle must give and whether its
//! two wheels can.
//!
//! Forces (Milliken RCVD ch. 18, the quasi-steady "g-g" car):
//! - lateral, from the yaw moment balance with no yaw acceleration: F_yf = m·a_y·b/L,
//!   F_yr = m·a_y·a/L (the bicycle model's split; the yaw moment of unequal left and right
//!   longitudinal forces and the steer angle's tilt of the front forces are neglected);
//! - longitudinal, F_x = m·aₓ + D + R on level ground (D the drag, R the rolling resistance
//!   c_rr·(W + downforce), NOTES.md §1.2.2): when negative, from the brakes by the brake
//!   balance; when positive, from the driven axles as the acceleration run drives them
//!   (`accel::simulate`): the powertrain's drive T (at the wheels) gives each axle its share
//!   s_a (the torque split turned into force shares by the loaded radii), of which the axle's
//!   rotating mass m_a (its wheels' I/r², its share of the engine side's) takes m_a·aₓ to spin
//!   up, and its tyres give the rest, at most X_a, the axle's largest drive force at its lateral
//!   force (an undriven axle's tyres spin its wheels up: −m_a·aₓ). So T = F_x + Σ m_a·aₓ while
//!   every axle grips. When the split asks more of one driven axle than its tyres give, its
//!   wheels spin at their limit (it gives X_a, its excess drive spinning its wheels) and T
//!   rises until the other axle makes up F_x: T = (F_x − X_a + m_b·aₓ)/s_b. T is held to the
//!   powertrain's drive force at v, so that its limit is the lap's (F − D − R)/m_eff.
//!
//! An axle's force is shared between its two wheels in the axle force's direction, each in
//! proportion to its capacity in that direction (the wheel's envelope at its load), so the
//! axle can give the force when its magnitude is at most the sum of the two capacities. Its
//! utilisation is that magnitude over the sum. The left wheel is the tyre as its model
//! describes it, the right its mirror image (so a conicity or camber thrust points the same
//! way, inward or outward, on both), each at the axle's static camber. So the car is its own
//! mirror image: a right turn asks of each axle what the left turn asks, the wheels swapped,
//! to the last bit (`tests/suite/limits.rs`), and the limit searches (the g-g-V, the skidpad,
//! the lap's envelope) work the left turns out and take the right turns as theirs.

use super::CarInputs;
use super::envelope::{DIRECTION_STEP_RAD, DIRECTIONS, LoadGrid, WheelEnvelope, direction_sin_cos};
use super::loads::{LEFT, LoadModel, RIGHT, WheelLoads};
use super::powertrain::{Gear, Powertrain};
use super::resistance::Resistance;
use super::roll::roll_stiffness_nm_per_rad;
use crate::tyre::Tyre;

/// What stops the car at a limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Limiter {
    /// The front axle's tyres.
    Front,
    /// The rear axle's tyres.
    Rear,
    /// The drive force the powertrain has at this speed.
    Powertrain,
}

impl Limiter {
    pub fn name(self) -> &'static str {
        match self {
            Limiter::Front => "front",
            Limiter::Rear => "rear",
            Limiter::Powertrain => "powertrain",
        }
    }
}

/// One trim point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trim {
    pub wheel_loads_n: WheelLoads,
    /// (Fx, Fy) each axle must give, vehicle axes, N.
    pub axle_force_n: [[f64; 2]; 2],
    /// Each axle's force over what its two wheels can give in its direction (1 for an axle
    /// whose wheels spin at their limit).
    pub axle_utilisation: [f64; 2],
    /// The driven axle whose wheels spin at their limit while the drive rises for the other
    /// axle's share, if any.
    pub spinning: Option<Spin>,
    /// The drive the powertrain must give over what it has at this speed (0 when braking).
    pub powertrain_utilisation: f64,
}

/// A driven axle whose wheels spin at their limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spin {
    /// 0 front, 1 rear.
    pub axle: usize,
    /// Its lateral force over its lateral limit (the farthest its capacity reaches sideways):
    /// it has drive to give while this is below 1.
    pub lateral_utilisation: f64,
}

impl Trim {
    /// The most utilised of the axles and the powertrain, and its utilisation. An axle whose
    /// wheels spin is at its limit but does not stop the car (more drive still reaches the
    /// other axle) until it has no drive left to give: it counts with its lateral utilisation.
    /// A utilisation that is not a number counts as infinite: nothing holds it.
    pub fn limit(&self) -> (Limiter, f64) {
        self.axles()
            .chain([(Limiter::Powertrain, self.powertrain_utilisation)])
            .map(|(limiter, u)| (limiter, holding_nothing_if_nan(u)))
            .fold((Limiter::Front, f64::NEG_INFINITY), |best, p| {
                if p.1 > best.1 { p } else { best }
            })
    }

    /// How close the tyres are to their limit, the powertrain aside: the most utilised axle
    /// (a spinning one by its lateral utilisation), and, while one spins, the powertrain too
    /// (the other axle's share of the drive is then all more drive gives).
    pub fn grip_utilisation(&self) -> f64 {
        let axles = self
            .axles()
            .map(|p| holding_nothing_if_nan(p.1))
            .fold(f64::NEG_INFINITY, f64::max);
        match self.spinning {
            Some(_) => axles.max(holding_nothing_if_nan(self.powertrain_utilisation)),
            None => axles,
        }
    }

    /// Each axle and its utilisation, a spinning axle's its lateral utilisation.
    fn axles(&self) -> impl Iterator<Item = (Limiter, f64)> {
        [Limiter::Front, Limiter::Rear]
            .into_iter()
            .zip(self.axle_utilisation)
            .enumerate()
            .map(|(i, (limiter, utilisation))| match self.spinning {
                Some(spin) if spin.axle == i => (limiter, spin.lateral_utilisation),
                _ => (limiter, utilisation),
            })
    }

    /// Every axle and the powertrain can give what the point asks.
    pub fn feasible(&self) -> bool {
        self.limit().1 <= 1.0
    }
}

/// A wheel can carry at most the whole car and the downforce at this multiple of the top
/// speed: the envelope tables reach that far.
const LOAD_TABLE_SPEED_MARGIN: f64 = 1.1;

/// What the two axles' wheel envelopes are built from: each axle's tyre and static camber,
/// the pressure, the grip scale and how far each axle's table reaches: the largest load a wheel
/// can carry rounded up on its tyre's load grid, or its clip ([`LoadGrid::reach_n`]). Most setup
/// keys the car reads (the CG, the springs and bars, the brake balance; on the MF the mass,
/// the aero and the gearing too) leave them as they are, so the solver keeps the envelopes as
/// their own stage.
#[derive(Debug, Clone, PartialEq)]
pub struct EnvelopeInputs {
    tyres: [Tyre; 2],
    static_camber_rad: [f64; 2],
    pressure_pa: f64,
    grip_scale: f64,
    reach_n: [f64; 2],
}

impl EnvelopeInputs {
    pub fn of(inputs: &CarInputs) -> EnvelopeInputs {
        let resistance = Resistance::of(inputs);
        let top_speed_mps = Powertrain::of(inputs).top_speed_mps(|v| resistance.at(v));
        let fastest = top_speed_mps * LOAD_TABLE_SPEED_MARGIN;
        let max_load_n = inputs.weight_n() + inputs.downforce_n_per_v2.max(0.0) * fastest * fastest;
        EnvelopeInputs {
            tyres: inputs.tyres.clone(),
            static_camber_rad: inputs.static_camber_rad,
            pressure_pa: inputs.pressure_pa(),
            grip_scale: inputs.grip_scale,
            reach_n: inputs
                .tyres
                .each_ref()
                .map(|tyre| LoadGrid::of(tyre).reach_n(max_load_n)),
        }
    }
}

/// The front and rear wheels' envelopes.
pub fn axle_envelopes(inputs: &EnvelopeInputs) -> [WheelEnvelope; 2] {
    let envelope = |i: usize| {
        WheelEnvelope::new(
            &inputs.tyres[i],
            // ISO-W inclination of the left wheel: its top inward is a positive γ.
            -inputs.static_camber_rad[i],
            inputs.pressure_pa,
            inputs.grip_scale,
            inputs.reach_n[i],
        )
    };
    // Axles on the same tyre at the same camber share one table; two are built side by side.
    let shared = inputs.tyres[1] == inputs.tyres[0]
        && inputs.static_camber_rad[1] == inputs.static_camber_rad[0];
    if shared {
        let front = envelope(0);
        [front.clone(), front]
    } else {
        let (front, rear) = rayon::join(|| envelope(0), || envelope(1));
        [front, rear]
    }
}

/// The quasi-steady four-wheel car.
#[derive(Debug, Clone, PartialEq)]
pub struct Car {
    loads: LoadModel,
    resistance: Resistance,
    mass_kg: f64,
    /// F_yf = m·a_y·lateral_share[0], F_yr = m·a_y·lateral_share[1].
    lateral_share: [f64; 2],
    /// Each axle's share of the drive force (the torque split turned into forces by the loaded
    /// radii), and the front axle's of a braking force.
    drive_share: [f64; 2],
    front_brake_share: f64,
    powertrain: Powertrain,
    top_speed_mps: f64,
    envelopes: [WheelEnvelope; 2],
    roll_stiffness_nm_per_rad: [f64; 2],
    /// Σ I/r² of each axle's wheels, kg.
    wheels_equivalent_mass_kg: [f64; 2],
    /// I/r² of the engine-side inertia, kg per (overall ratio)².
    driveline_mass_per_ratio2_kg: f64,
    shift_time_s: f64,
}

impl Car {
    pub fn new(inputs: &CarInputs) -> Car {
        Car::with_envelopes(inputs, axle_envelopes(&EnvelopeInputs::of(inputs)))
    }

    /// The car of `inputs` on wheel envelopes already built from them
    /// ([`EnvelopeInputs::of`], [`axle_envelopes`]).
    pub fn with_envelopes(inputs: &CarInputs, envelopes: [WheelEnvelope; 2]) -> Car {
        let (a, b) = inputs.cg_to_axles_m();
        let l = inputs.wheelbase_m;
        let [r_front, r_rear] = inputs.wheel_radius_m;
        let phi = inputs.front_drive_fraction;
        let front_drive_share = (phi / r_front) / (phi / r_front + (1.0 - phi) / r_rear);
        let drive_share = [front_drive_share, 1.0 - front_drive_share];
        let resistance = Resistance::of(inputs);
        let powertrain = Powertrain::of(inputs);
        let top_speed_mps = powertrain.top_speed_mps(|v| resistance.at(v));
        Car {
            loads: LoadModel::of(inputs),
            resistance,
            mass_kg: inputs.mass_kg,
            lateral_share: [b / l, a / l],
            drive_share,
            front_brake_share: inputs.brake_front_share,
            powertrain,
            top_speed_mps,
            envelopes,
            roll_stiffness_nm_per_rad: roll_stiffness_nm_per_rad(inputs),
            wheels_equivalent_mass_kg: inputs.wheels_equivalent_mass_kg,
            driveline_mass_per_ratio2_kg: inputs.driveline_inertia_kgm2
                / (inputs.driven_radius_m * inputs.driven_radius_m),
            shift_time_s: inputs.shift_time_s,
        }
    }

    /// The mass the powertrain accelerates at `v_mps`: the car's, the wheels' I/r² and the
    /// engine-side inertia's I·i²/r² in the gear of [`Car::gear_at`] (none while the clutch
    /// slips at the launch speed), kg (Gillespie ch. 2, "effective mass"; the acceleration
    /// run's rule). The trim itself (what the tyres give) takes the car's mass alone.
    pub fn effective_mass_kg(&self, v_mps: f64) -> f64 {
        self.effective_mass_in(self.gear_at(v_mps).as_ref())
    }

    /// [`Car::effective_mass_kg`] in `gear` (none: beyond the rev limit, the engine side
    /// uncoupled), kg.
    pub fn effective_mass_in(&self, gear: Option<&Gear>) -> f64 {
        self.mass_kg
            + self.wheels_equivalent_mass_kg.iter().sum::<f64>()
            + self.driveline_mass_kg(gear)
    }

    /// The engine side's I·i²/r² in `gear`, kg: none while the clutch slips or beyond the rev
    /// limit (no gear).
    fn driveline_mass_kg(&self, gear: Option<&Gear>) -> f64 {
        gear.filter(|g| !g.clutch_slips).map_or(0.0, |g| {
            self.driveline_mass_per_ratio2_kg * g.ratio * g.ratio
        })
    }

    /// The rotating mass each axle's drive spins up at `v_mps` in the gear of [`Car::gear_at`],
    /// kg: its wheels' I/r² and its share of the engine side's, as the acceleration run has it
    /// (`accel::powertrain::rotating_mass_kg`; the shares of [`Car::effective_mass_kg`]).
    fn rotating_mass_kg(&self, v_mps: f64) -> [f64; 2] {
        let driveline = self.driveline_mass_kg(self.gear_at(v_mps).as_ref());
        [0, 1].map(|a| self.wheels_equivalent_mass_kg[a] + self.drive_share[a] * driveline)
    }

    /// How long the drive is interrupted at an upshift, s.
    pub fn shift_time_s(&self) -> f64 {
        self.shift_time_s
    }

    /// Mass with driver, kg.
    pub fn mass_kg(&self) -> f64 {
        self.mass_kg
    }

    /// The largest drive force the powertrain gives at the wheels at `v_mps`, N.
    pub fn drive_force_n(&self, v_mps: f64) -> f64 {
        self.powertrain.drive_force_n(v_mps)
    }

    /// The gear the powertrain gives the most drive force in at `v_mps` (`None` beyond the
    /// last gear's rev limit).
    pub fn gear_at(&self, v_mps: f64) -> Option<Gear> {
        self.powertrain.best_gear(v_mps)
    }

    /// Gear `index` (from 0) at `v_mps`, `None` beyond its rev limit.
    pub fn in_gear(&self, index: usize, v_mps: f64) -> Option<Gear> {
        self.powertrain.in_gear(index, v_mps)
    }

    /// Drag plus rolling resistance at `v_mps`, N.
    pub fn resistance_n(&self, v_mps: f64) -> f64 {
        self.resistance.at(v_mps)
    }

    /// The speed where the drive force meets the resistance, or the last gear's rev limit, m/s.
    pub fn top_speed_mps(&self) -> f64 {
        self.top_speed_mps
    }

    /// Roll stiffness of the front and the rear axle, N·m/rad.
    pub fn roll_stiffness_nm_per_rad(&self) -> [f64; 2] {
        self.roll_stiffness_nm_per_rad
    }

    /// The wheel loads and what the car asks of its axles at speed `v_mps` and accelerations
    /// (`ax_mps2`, `ay_mps2`).
    pub fn trim(&self, v_mps: f64, ax_mps2: f64, ay_mps2: f64) -> Trim {
        self.at_speed(v_mps).trim(ax_mps2, ay_mps2)
    }

    /// The car at one speed, with what depends on the speed alone worked out once.
    pub fn at_speed(&self, v_mps: f64) -> AtSpeed<'_> {
        AtSpeed {
            car: self,
            v_mps,
            resistance_n: self.resistance.at(v_mps),
            drive_force_n: self.powertrain.drive_force_n(v_mps),
            rotating_mass_kg: self.rotating_mass_kg(v_mps),
        }
    }

    /// The loads alone (what the trim's load transfer gives), for checks and the tables.
    pub fn load_model(&self) -> &LoadModel {
        &self.loads
    }
}

/// The car at one speed: trims at that speed cost only the loads and the envelope look-ups.
#[derive(Debug, Clone, Copy)]
pub struct AtSpeed<'a> {
    car: &'a Car,
    v_mps: f64,
    resistance_n: f64,
    drive_force_n: f64,
    rotating_mass_kg: [f64; 2],
}

/// A spinning axle's largest drive force is found to this distance of its lateral force from
/// the one asked, N (about 1e-9 of it).
const DRIVE_TOLERANCE_N: f64 = 1e-6;
/// Newton steps on a segment of the envelope at most (it takes two or three).
const SEGMENT_STEPS: usize = 50;

impl AtSpeed<'_> {
    /// The wheel loads and what the car asks of its axles at accelerations (`ax_mps2`,
    /// `ay_mps2`).
    pub fn trim(&self, ax_mps2: f64, ay_mps2: f64) -> Trim {
        let mut trim = self.split(ax_mps2, ay_mps2);
        let car = self.car;
        if self.longitudinal_n(ax_mps2) <= 0.0 {
            return trim;
        }
        let spin_up = self.rotating_mass_kg.map(|m| m * ax_mps2);
        let spinning = self.first_to_spin(
            &trim.wheel_loads_n,
            &trim.axle_force_n,
            &trim.axle_utilisation,
            &spin_up,
        );
        if let Some((a, largest, lateral_utilisation)) = spinning {
            let b = 1 - a;
            let fx = trim.axle_force_n[0][0] + trim.axle_force_n[1][0];
            trim.axle_force_n[a][0] = largest;
            trim.axle_force_n[b][0] = fx - largest;
            trim.axle_utilisation[a] = 1.0;
            trim.axle_utilisation[b] =
                self.utilisation(b, trim.wheel_loads_n[b], trim.axle_force_n[b]);
            trim.spinning = Some(Spin {
                axle: a,
                lateral_utilisation,
            });
            let drive = (trim.axle_force_n[b][0] + spin_up[b]) / car.drive_share[b];
            trim.powertrain_utilisation = drive / self.drive_force_n;
        }
        trim
    }

    /// [`AtSpeed::trim`] with each axle held to its share of the drive, none spinning: what
    /// the axles are asked before any gives way, and whether they can.
    pub fn split(&self, ax_mps2: f64, ay_mps2: f64) -> Trim {
        let car = self.car;
        let loads = car.loads.wheel_loads_n(self.v_mps, ax_mps2, ay_mps2);
        let fx = self.longitudinal_n(ax_mps2);
        let fy = car.mass_kg * ay_mps2;
        let (x, drive) = if fx > 0.0 {
            // The drive T spins up the rotating masses as well: each axle's tyres give its
            // share of T less its own spin-up (an undriven axle's tyres spin its wheels up).
            let spin_up = self.rotating_mass_kg.map(|m| m * ax_mps2);
            let drive = fx + spin_up[0] + spin_up[1];
            (
                [0, 1].map(|a| car.drive_share[a] * drive - spin_up[a]),
                drive,
            )
        } else {
            let front = car.front_brake_share;
            ([front * fx, (1.0 - front) * fx], 0.0)
        };
        let axle_force_n = [0, 1].map(|i| [x[i], fy * car.lateral_share[i]]);
        Trim {
            wheel_loads_n: loads,
            axle_force_n,
            axle_utilisation: [0, 1].map(|i| self.utilisation(i, loads[i], axle_force_n[i])),
            spinning: None,
            powertrain_utilisation: drive / self.drive_force_n,
        }
    }

    /// The longitudinal force the tyres give the car at `ax_mps2`, F_x = m·aₓ + D + R, N: a
    /// drive when positive, braking otherwise.
    fn longitudinal_n(&self, ax_mps2: f64) -> f64 {
        self.car.mass_kg * ax_mps2 + self.resistance_n
    }

    /// What axle `axle`'s two wheels can give in the direction `angle_rad` at their loads, N.
    fn capacity_n(&self, axle: usize, angle_rad: f64, loads: [f64; 2]) -> f64 {
        let envelope = &self.car.envelopes[axle];
        // The right wheel is the mirror image: its capacity at θ is the tyre's at −θ.
        envelope.capacity_n(angle_rad, loads[LEFT]) + envelope.capacity_n(-angle_rad, loads[RIGHT])
    }

    /// Axle `axle`'s force (Fx, Fy) over what its wheels can give in its direction; infinite
    /// for a tyre without a usable envelope, which gives nothing.
    fn utilisation(&self, axle: usize, loads: [f64; 2], [x, y]: [f64; 2]) -> f64 {
        let magnitude = (x * x + y * y).sqrt();
        if magnitude == 0.0 {
            return 0.0;
        }
        holding_nothing_if_nan(magnitude / self.capacity_n(axle, y.atan2(x), loads))
    }

    /// The driven axle whose wheels spin first as the drive rises, when the split asks more of
    /// it than its tyres give at its lateral force and the other axle is driven too, with the
    /// most drive force its tyres give there (it spins once its share of the drive, less its
    /// spin-up `spin_up`, exceeds that) and its lateral utilisation; `None` when no axle spins.
    /// An axle asked a lateral force beyond its lateral limit gives the drive at that limit,
    /// its lateral utilisation above 1 (the point is beyond it, as continuously in the
    /// acceleration as the search for the limit needs).
    fn first_to_spin(
        &self,
        loads: &WheelLoads,
        forces: &[[f64; 2]; 2],
        utilisation: &[f64; 2],
        spin_up: &[f64; 2],
    ) -> Option<(usize, f64, f64)> {
        let share = self.car.drive_share;
        if share.contains(&0.0) {
            return None;
        }
        let mut first: Option<(usize, f64, f64)> = None;
        for a in 0..2 {
            if utilisation[a] <= 1.0 || forces[a][0] <= 0.0 {
                continue;
            }
            let (largest, lateral) = self.largest_drive_n(a, loads[a], forces[a]);
            let spins_at = |i: usize, x: f64| (x + spin_up[i]) / share[i];
            if first.is_none_or(|(i, x, _)| spins_at(a, largest) < spins_at(i, x)) {
                first = Some((a, largest, lateral));
            }
        }
        first
    }

    /// The largest drive force axle `axle` gives with the lateral force of `[x, y]`, a force
    /// beyond its wheels (x > 0), N, and the lateral force over the axle's lateral limit (the
    /// farthest its capacity reaches sideways, at the table's directions from the asked force's
    /// to the lateral one). The axle's capacity is linear in the angle between the table's
    /// directions, so the boundary point whose lateral force is y is found segment by segment
    /// from the asked force's direction towards the lateral one, then by Newton's method on its
    /// segment. Beyond the lateral limit: the drive at the limit and a utilisation above 1,
    /// both continuous across it (infinite when not a number).
    fn largest_drive_n(&self, axle: usize, loads: [f64; 2], [x, y]: [f64; 2]) -> (f64, f64) {
        let envelope = &self.car.envelopes[axle];
        // A right turn is a left turn with the wheels swapped: the right wheel is the mirror.
        let (loads, y) = if y < 0.0 {
            ([loads[RIGHT], loads[LEFT]], -y)
        } else {
            (loads, y)
        };
        let [left, right] = loads.map(|fz| envelope.at_load(fz));
        // The right wheel is the mirror image: its capacity at θ is the tyre's at −θ.
        let radius = |k: i64| left.node_capacity_n(k) + right.node_capacity_n(-k);
        let lateral = (DIRECTIONS / 4) as i64;
        let node = |k: i64| {
            let (sin, cos) = direction_sin_cos(k as usize);
            BoundaryNode {
                radius_n: radius(k),
                sin,
                cos,
            }
        };
        let mut k = ((y.atan2(x) / DIRECTION_STEP_RAD).floor() as i64).clamp(0, lateral - 1);
        let (mut from, mut to) = (node(k), node(k + 1));
        // The farthest the boundary reaches sideways at the directions walked, and the drive
        // there: the axle's lateral limit once the walk has passed it.
        let mut top = if from.reach() > to.reach() { from } else { to };
        while !to.reaches(y) {
            if k + 1 >= lateral {
                // No drive leaves the lateral force: the axle is beyond, by as much as its
                // lateral force is beyond its lateral limit (NaN: infinitely).
                return (
                    top.radius_n * top.cos,
                    holding_nothing_if_nan(y / top.reach()),
                );
            }
            k += 1;
            (from, to) = (to, node(k + 1));
            if to.reach() > top.reach() {
                top = to;
            }
        }
        (boundary_drive_n(&from, &to, y), y / top.reach())
    }
}

/// A direction of the envelope table with the axle's capacity there.
#[derive(Clone, Copy)]
struct BoundaryNode {
    radius_n: f64,
    sin: f64,
    cos: f64,
}

impl BoundaryNode {
    /// How far the capacity reaches sideways, N.
    fn reach(&self) -> f64 {
        self.radius_n * self.sin
    }

    /// The capacity reaches the lateral force `y` (N) sideways; not when it is not a number.
    fn reaches(&self, y: f64) -> bool {
        self.reach() >= y
    }
}

/// Where the boundary between two neighbouring table directions (its radius linear in the
/// angle) has the lateral force `y`, its longitudinal force, N: Newton's method in the share t
/// of the step, bracketed; the angle t·Δ is small (Δ = 5°), so sin and cos of it are their
/// Taylor series (to 1e-11), the directions' own sines and cosines known.
fn boundary_drive_n(from: &BoundaryNode, to: &BoundaryNode, y: f64) -> f64 {
    let step = DIRECTION_STEP_RAD;
    let rise = to.radius_n - from.radius_n;
    let at = |t: f64| {
        let u = t * step;
        let u2 = u * u;
        let sin_u = u * (1.0 - u2 / 6.0 * (1.0 - u2 / 20.0 * (1.0 - u2 / 42.0)));
        let cos_u = 1.0 - u2 / 2.0 * (1.0 - u2 / 12.0 * (1.0 - u2 / 30.0));
        let sin = from.sin * cos_u + from.cos * sin_u;
        let cos = from.cos * cos_u - from.sin * sin_u;
        let r = from.radius_n + rise * t;
        (r * sin - y, rise * sin + r * cos * step, r * cos)
    };
    let (g0, g1) = (from.reach() - y, to.reach() - y);
    let (mut lo, mut hi) = (0.0, 1.0);
    let mut t = if g0 >= 0.0 { 0.0 } else { -g0 / (g1 - g0) };
    for _ in 0..SEGMENT_STEPS {
        let (g, slope, _) = at(t);
        if g.abs() <= DRIVE_TOLERANCE_N {
            break;
        }
        if g < 0.0 {
            lo = t;
        } else {
            hi = t;
        }
        let newton = t - g / slope;
        t = if newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
    }
    at(t).2
}

/// A utilisation that is not a number (a tyre without a usable envelope, a powertrain without
/// drive) as infinite: nothing holds it.
fn holding_nothing_if_nan(utilisation: f64) -> f64 {
    if utilisation.is_nan() {
        f64::INFINITY
    } else {
        utilisation
    }
}
