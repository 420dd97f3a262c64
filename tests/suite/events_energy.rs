//! The endurance energy against synthetic traces whose integrals are known in closed form.

use std::f64::consts::{PI, TAU};

use trackside::events::energy::{Source, Step, of_trace};

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-12)
}

const ELECTRIC: Source = Source::Electric {
    drivetrain_efficiency: 0.95,
    motor_inverter_efficiency: 0.9,
    regen_share: 0.6,
    regen_power_limit_w: 20e3,
};

/// Steps between the samples of a power history p(t) over [0, duration].
fn steps(p: impl Fn(f64) -> f64, duration: f64, n: u32) -> Vec<Step> {
    (0..n)
        .map(|i| {
            let (t0, t1) = (
                duration * f64::from(i) / f64::from(n),
                duration * f64::from(i + 1) / f64::from(n),
            );
            Step {
                duration_s: t1 - t0,
                power_start_w: p(t0),
                power_end_w: p(t1),
            }
        })
        .collect()
}

/// A constant force F from standstill at constant acceleration a for T: v = a·t, the power
/// F·a·t linear in time, the work F·x = F·a·T²/2 whatever the number of steps.
#[test]
fn constant_force_from_standstill_is_force_times_distance() {
    let (force, accel, duration) = (1500.0, 6.0, 3.0);
    let work = force * 0.5 * accel * duration * duration;
    for n in [1, 7, 300] {
        let trace = steps(|t| force * accel * t, duration, n);
        let e = of_trace(&trace, &ELECTRIC);
        assert!(close(e.wheel_propulsive_j, work, 1e-12));
        assert_eq!(e.wheel_braking_j, 0.0);
        assert!(close(e.drawn_j, work / (0.95 * 0.9), 1e-12));
        assert_eq!(e.regenerated_j, 0.0);
        let fuel = Source::Fuel {
            drivetrain_efficiency: 0.88,
            bsfc_kg_per_j: 300e-3 / 3.6e6,
            fuel_energy_j_per_kg: 44e6,
        };
        let f = of_trace(&trace, &fuel);
        let kg = work / 0.88 * 300e-3 / 3.6e6;
        assert!(close(f.fuel_kg, kg, 1e-12));
        assert!(close(f.drawn_j, kg * 44e6, 1e-12));
        assert!(close(f.net_j(), kg * 44e6, 1e-12));
    }
}

/// The power changing sign inside a step: from −1 kW to +3 kW over 1 s it crosses zero at
/// 0.25 s, so W⁺ = ½·0.75·3000 = 1125 J and W⁻ = ½·0.25·1000 = 125 J (a trapezoid over the
/// whole step would say 1500 and 500).
#[test]
fn a_step_that_changes_sign_is_split_at_the_crossing() {
    let trace = [Step {
        duration_s: 1.0,
        power_start_w: -1000.0,
        power_end_w: 3000.0,
    }];
    let e = of_trace(&trace, &ELECTRIC);
    assert!(close(e.wheel_propulsive_j, 1125.0, 1e-12));
    assert!(close(e.wheel_braking_j, 125.0, 1e-12));
    // Regeneration 0.6·0.95·0.9 = 0.513 of the braking work, never near its 20 kW cap.
    assert!(close(e.regenerated_j, 0.513 * 125.0, 1e-12));
}

/// P = P₀·sin(ωt) over one period: W⁺ = W⁻ = 2·P₀/ω = P₀·T/π. The recovered power k·P₀·sin θ
/// (k = s·η_d·η_mi) is capped at P_c from θ_c = asin(P_c/(k·P₀)) to π − θ_c, so over the
/// braking half E_regen = (1/ω)·[2·k·P₀·(1 − cos θ_c) + P_c·(π − 2·θ_c)].
#[test]
fn a_sine_of_power_with_the_regeneration_capped() {
    let (p0, period) = (60e3, 10.0);
    let omega = TAU / period;
    let trace = steps(|t| p0 * (omega * t).sin(), period, 4000);
    let e = of_trace(&trace, &ELECTRIC);
    assert!(close(e.wheel_propulsive_j, p0 * period / PI, 1e-6));
    assert!(close(e.wheel_braking_j, p0 * period / PI, 1e-6));
    let k = 0.6 * 0.95 * 0.9;
    let cap = 20e3;
    let theta_c = (cap / (k * p0)).asin();
    let regen = (2.0 * k * p0 * (1.0 - theta_c.cos()) + cap * (PI - 2.0 * theta_c)) / omega;
    assert!(
        close(e.regenerated_j, regen, 1e-6),
        "{} {regen}",
        e.regenerated_j
    );
    assert!(close(e.drawn_j, p0 * period / PI / (0.95 * 0.9), 1e-6));
    // Without the cap, all of k·W⁻ comes back.
    let uncapped = Source::Electric {
        drivetrain_efficiency: 0.95,
        motor_inverter_efficiency: 0.9,
        regen_share: 0.6,
        regen_power_limit_w: 1e9,
    };
    let u = of_trace(&trace, &uncapped);
    assert!(close(u.regenerated_j, k * p0 * period / PI, 1e-6));
    // And with no regenerating share, nothing.
    let none = Source::Electric {
        drivetrain_efficiency: 0.95,
        motor_inverter_efficiency: 0.9,
        regen_share: 0.0,
        regen_power_limit_w: 20e3,
    };
    assert_eq!(of_trace(&trace, &none).regenerated_j, 0.0);
}

#[test]
fn laps_add_up() {
    let trace = [Step {
        duration_s: 2.0,
        power_start_w: 4000.0,
        power_end_w: -13500.0,
    }];
    let lap = of_trace(&trace, &ELECTRIC);
    let three = lap.times(3.0);
    assert!(close(three.net_j(), 3.0 * lap.net_j(), 1e-12));
    assert!(close(lap.plus(&lap).drawn_j, 2.0 * lap.drawn_j, 1e-12));
}
