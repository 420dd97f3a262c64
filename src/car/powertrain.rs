//! The drive force the powertrain can give at the wheels at a steady speed, and the top speed.
//!
//! It mirrors the acceleration run's engine (`accel::simulate`): engine speed from the wheel
//! speed through the gear's overall ratio (never below the launch speed, the clutch slipping),
//! the full-load torque interpolated on the curve, held to the power cap at the shaft, then
//! T·i·η/r at the wheels, r the driven radius (`derived::driven_radius_m`: the torque split's
//! input speed turns with the driven wheels' mean 1/r).
//! Two differences, both of a steady state: the wheels roll without the driver's slip target,
//! and a gear gives nothing above its rev limit (no limiter fade). The drive force at v is the
//! largest over the gears.

use std::f64::consts::PI;

use super::CarInputs;
use crate::numeric::interpolate;

/// One gear at one speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gear {
    /// From 0, the first gear.
    pub index: usize,
    /// Overall ratio engine : wheel.
    pub ratio: f64,
    /// Engine (motor) speed, rpm.
    pub rpm: f64,
    /// The wheels turn the engine slower than the launch speed: the clutch slips, holding the
    /// engine there (and its inertia is not spun up).
    pub clutch_slips: bool,
    /// Full-load drive force at the wheels in this gear, N.
    pub drive_force_n: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Powertrain {
    torque_rpm: Vec<f64>,
    torque_nm: Vec<f64>,
    /// The torque curve's largest value, N·m (NaN-free: infinite when a torque is not a
    /// number).
    most_torque_nm: f64,
    overall_ratios: Vec<f64>,
    efficiency: f64,
    rev_limit_rpm: f64,
    power_cap_w: Option<f64>,
    launch_rpm: f64,
    drive_radius_m: f64,
}

/// Speeds the top-speed search steps through, m/s.
const SEARCH_STEP_MPS: f64 = 0.5;

impl Powertrain {
    pub fn of(inputs: &CarInputs) -> Powertrain {
        Powertrain {
            torque_rpm: inputs.torque_rpm.clone(),
            torque_nm: inputs.torque_nm.clone(),
            most_torque_nm: inputs
                .torque_nm
                .iter()
                .map(|t| if t.is_nan() { f64::INFINITY } else { *t })
                .fold(f64::NEG_INFINITY, f64::max),
            overall_ratios: inputs.overall_ratios.clone(),
            efficiency: inputs.efficiency,
            rev_limit_rpm: inputs.rev_limit_rpm,
            power_cap_w: inputs.power_cap_w,
            launch_rpm: inputs.launch_rpm,
            drive_radius_m: inputs.driven_radius_m,
        }
    }

    /// The largest drive force at the wheels at `v_mps` over the gears, N (0 beyond the last
    /// gear's rev limit).
    pub fn drive_force_n(&self, v_mps: f64) -> f64 {
        self.best_gear(v_mps).map_or(0.0, |g| g.drive_force_n)
    }

    /// The gear that gives the largest drive force at `v_mps`, with its engine speed and that
    /// force (the lowest such gear when two give the same); `None` beyond the last gear's rev
    /// limit.
    ///
    /// A gear whose most drive force (the curve's largest torque through its ratio) is below
    /// the best one's so far cannot be it, and is not worked out: the same gear as trying
    /// them all.
    pub fn best_gear(&self, v_mps: f64) -> Option<Gear> {
        let mut best: Option<Gear> = None;
        for index in 0..self.overall_ratios.len() {
            if let Some(b) = best
                && self.most_drive_force_n(index) < b.drive_force_n
            {
                continue;
            }
            match (best, self.in_gear(index, v_mps)) {
                (Some(b), Some(g)) if b.drive_force_n >= g.drive_force_n => {}
                (_, Some(g)) => best = Some(g),
                (_, None) => {}
            }
        }
        best
    }

    /// Above any drive force gear `index` gives, N: the torque curve's largest value through
    /// the gear (a hair over, for the interpolation's rounding); infinite when a ratio, the
    /// efficiency or the radius is not positive, so that no gear is passed over then.
    fn most_drive_force_n(&self, index: usize) -> f64 {
        let ratio = self.overall_ratios[index];
        if !(ratio > 0.0 && self.efficiency > 0.0 && self.drive_radius_m > 0.0) {
            return f64::INFINITY;
        }
        let most = self.most_torque_nm * ratio * self.efficiency / self.drive_radius_m;
        most + most.abs() * 1e-9
    }

    /// Gear `index` (from 0) at `v_mps`, or `None` when it is beyond its rev limit there (or
    /// there is no such gear).
    pub fn in_gear(&self, index: usize, v_mps: f64) -> Option<Gear> {
        let ratio = *self.overall_ratios.get(index)?;
        let rolling_rpm = v_mps / self.drive_radius_m * ratio * 60.0 / (2.0 * PI);
        let rpm = rolling_rpm.max(self.launch_rpm);
        if rpm > self.rev_limit_rpm {
            return None;
        }
        let mut torque = interpolate(&self.torque_rpm, &self.torque_nm, rpm);
        let omega = rpm * 2.0 * PI / 60.0;
        if let Some(cap) = self.power_cap_w
            && omega > 0.0
            && torque * omega > cap
        {
            torque = cap / omega;
        }
        Some(Gear {
            index,
            ratio,
            rpm,
            clutch_slips: rolling_rpm < self.launch_rpm,
            drive_force_n: torque * ratio * self.efficiency / self.drive_radius_m,
        })
    }

    /// The speed at which the last gear reaches the rev limit, m/s.
    fn rev_limited_speed_mps(&self) -> f64 {
        let last = self.overall_ratios.last().copied().unwrap_or(f64::NAN);
        self.rev_limit_rpm * 2.0 * PI / 60.0 * self.drive_radius_m / last
    }

    /// Top speed, m/s: where the drive force falls to `resistance_n(v)`, or the last gear's
    /// rev limit, whichever comes first; always a speed the drive force still holds.
    pub fn top_speed_mps(&self, resistance_n: impl Fn(f64) -> f64) -> f64 {
        let surplus = |v: f64| self.drive_force_n(v) - resistance_n(v);
        let rev_limited = self.rev_limited_speed_mps() * (1.0 - 1e-9);
        let mut lo = 0.0;
        while lo + SEARCH_STEP_MPS < rev_limited {
            let hi = lo + SEARCH_STEP_MPS;
            if surplus(hi) < 0.0 {
                return bisect_last_positive(surplus, lo, hi);
            }
            lo = hi;
        }
        if surplus(rev_limited) >= 0.0 {
            rev_limited
        } else {
            bisect_last_positive(surplus, lo, rev_limited)
        }
    }
}

/// The lower end of a bracket [lo, hi] with f(lo) ≥ 0 > f(hi), narrowed to 1e-9 m/s.
fn bisect_last_positive(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    while hi - lo > 1e-9 {
        let mid = 0.5 * (lo + hi);
        if f(mid) >= 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every gear worked out, the lowest of the best kept: what `best_gear` passes gears over
    /// to find.
    fn every_gear_tried(p: &Powertrain, v_mps: f64) -> Option<Gear> {
        (0..p.overall_ratios.len())
            .filter_map(|index| p.in_gear(index, v_mps))
            .fold(None, |best: Option<Gear>, g| match best {
                Some(b) if b.drive_force_n >= g.drive_force_n => Some(b),
                _ => Some(g),
            })
    }

    /// The six-speed car as shipped, held to a power cap, and on a torque curve with a dip
    /// (where a higher gear beats a lower one well below the rev limit): the same gear, rpm
    /// and force as trying every gear, at every 0.05 m/s to beyond the top gear's rev limit.
    #[test]
    fn the_best_gear_is_the_best_of_every_gear_tried() {
        let path =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("setups/fs-combustion.toml");
        let cases: [&[&str]; 3] = [
            &[],
            &["powertrain.power_cap_kw=35"],
            &["powertrain.torque_nm=[40, 30, 55, 25, 63, 35, 58, 52]"],
        ];
        for sets in cases {
            let overrides: Vec<crate::setup::Override> =
                sets.iter().map(|s| s.parse().unwrap()).collect();
            let setup = crate::setup::load(&path, &overrides).unwrap().setup;
            let p = Powertrain::of(&CarInputs::of(&setup));
            let mut gears_seen = std::collections::BTreeSet::new();
            for k in 0..=1400 {
                let v = k as f64 * 0.05;
                let best = p.best_gear(v);
                assert_eq!(best, every_gear_tried(&p, v), "{sets:?} at {v} m/s");
                gears_seen.extend(best.map(|g| g.index));
            }
            assert_eq!(
                gears_seen.len(),
                6,
                "{sets:?}: every gear is the best somewhere"
            );
        }
    }
}
