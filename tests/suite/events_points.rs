//! The FS event scores against hand-worked values of the FSAE Rules 2024 formulas (D.9.4,
//! D.10.4, D.11.4, D.12.13, D.13.4) and against the scores a competition published for its
//! times.

use trackside::events::points::{
    ACCELERATION, AUTOCROSS, COMBUSTION_LIMIT, ELECTRIC_LIMIT, ENDURANCE, Formula, SKIDPAD,
    efficiency,
};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn every_event_gives_its_maximum_at_t_min_and_its_base_at_t_max() {
    // D.1.1: 100, 75, 125 and 275 points; the bases of D.9.4.3, D.10.4.3, D.11.4.3 and the
    // 25 lap points of a finished endurance (D.12.13.2-3).
    let cases: [(Formula, f64, f64); 4] = [
        (ACCELERATION, 100.0, 4.5),
        (SKIDPAD, 75.0, 3.5),
        (AUTOCROSS, 125.0, 6.5),
        (ENDURANCE, 275.0, 25.0),
    ];
    for (formula, max, base) in cases {
        let t_min = 10.0;
        let at_min = formula.score(t_min, t_min);
        assert!(close(at_min.points, max, 1e-12), "{formula:?}");
        assert!(close(at_min.points_lost(), 0.0, 1e-12));
        let t_max = formula.t_max_factor * t_min;
        for slow in [t_max, t_max * 1.01, t_max * 3.0] {
            let s = formula.score(slow, t_min);
            assert!(close(s.points, base, 1e-12), "{formula:?} at {slow}");
            assert!(close(s.points_lost(), max - base, 1e-12));
        }
    }
    assert_eq!(
        (
            ACCELERATION.t_max_factor,
            SKIDPAD.t_max_factor,
            AUTOCROSS.t_max_factor,
            ENDURANCE.t_max_factor
        ),
        (1.5, 1.25, 1.45, 1.45)
    );
}

#[test]
fn mid_values_worked_by_hand() {
    // Acceleration, T_min 4 s, T 5 s: T_max 6 s, (6/5 − 1)/(6/4 − 1) = 0.2/0.5 = 0.4,
    // 95.5·0.4 + 4.5 = 42.7.
    assert!(close(ACCELERATION.score(5.0, 4.0).points, 42.7, 1e-9));
    // Skidpad, T_min 5 s, T 5.5 s: T_max 6.25 s, (6.25/5.5)² = 1.2913223, 1.25² − 1 = 0.5625,
    // 0.2913223/0.5625 = 0.5179063, 71.5·0.5179063 + 3.5 = 40.53030.
    assert!(close(SKIDPAD.score(5.5, 5.0).points, 40.53030, 1e-4));
    // Autocross, T_min 50 s, T 60 s: T_max 72.5 s, (72.5/60 − 1)/0.45 = 0.2083333/0.45 =
    // 0.4629630, 118.5·0.4629630 + 6.5 = 61.36111.
    assert!(close(AUTOCROSS.score(60.0, 50.0).points, 61.36111, 1e-4));
    // Endurance, T_min 1400 s, T 1600 s: T_max 2030 s, (2030/1600 − 1)/0.45 = 0.26875/0.45 =
    // 0.5972222, 250·0.5972222 + 25 = 174.30556.
    let e = ENDURANCE.score(1600.0, 1400.0);
    assert!(close(e.points, 174.30556, 1e-4));
    assert!(close(e.points_lost(), 275.0 - 174.30556, 1e-4));
    assert!(close(e.t_max_s, 2030.0, 1e-9));
}

#[test]
fn a_car_quicker_than_the_reference_sets_t_min_itself() {
    let s = AUTOCROSS.score(48.0, 50.0);
    assert_eq!(s.t_min_s, 48.0);
    assert!(close(s.points, 125.0, 1e-12));
}

#[test]
fn scores_go_down_as_the_time_goes_up() {
    for formula in [ACCELERATION, SKIDPAD, AUTOCROSS, ENDURANCE] {
        let mut last = f64::INFINITY;
        for i in 0..200 {
            let p = formula.score(10.0 + 0.05 * f64::from(i), 10.0).points;
            assert!(p <= last, "{formula:?}");
            last = p;
        }
    }
}

/// The 2017 Formula SAE Electric competition's published times and scores (the five fastest
/// of acceleration and skidpad, seven of autocross, four of endurance), as recorded in
/// jzerez/lap_sim, `assets/competition_info/competition_info_raw.m` ("ELECTRIC 2017"). The
/// formulas and T_max factors of that year are the 2024 ones. Times are published to the
/// millisecond and scores to 0.01 (endurance 0.1), so each score may differ by what half a
/// millisecond is worth plus half its last digit.
#[test]
fn published_scores_of_a_competition_follow_from_its_times() {
    let check = |formula: Formula, times: &[f64], scores: &[f64], digit: f64| {
        let t_min = times.iter().copied().fold(f64::INFINITY, f64::min);
        for (t, published) in times.iter().zip(scores) {
            let p = formula.score(*t, t_min).points;
            let per_half_ms = 0.5
                * (formula.score(t - 5e-4, t_min).points - formula.score(t + 5e-4, t_min).points)
                    .abs();
            assert!(
                close(p, *published, per_half_ms + 0.5 * digit + 1e-9),
                "{formula:?}: {t} s scores {p}, published {published}"
            );
        }
    };
    check(
        ACCELERATION,
        &[4.095, 4.126, 4.221, 4.722, 4.728],
        &[100.0, 97.85, 91.43, 61.96, 61.63],
        0.01,
    );
    check(
        SKIDPAD,
        &[5.465, 5.518, 5.522, 5.748, 5.908],
        &[75.0, 71.21, 70.92, 55.93, 46.34],
        0.01,
    );
    check(
        AUTOCROSS,
        &[56.927, 57.274, 57.567, 58.950, 69.846, 70.788, 86.029],
        &[125.0, 122.69, 120.76, 111.9, 54.38, 50.24, 6.5],
        0.01,
    );
    check(
        ENDURANCE,
        &[1490.355, 1507.560, 1533.580, 2199.416],
        &[275.0, 265.8, 252.3, 25.0],
        0.1,
    );
}

#[test]
fn efficiency_worked_by_hand() {
    // An electric car over 22 km: T_min 1400 s, its time 1540 s (1.1·T_min); CO₂min 2.6 kg
    // (4 kWh at 0.65 kg/kWh), its own 3.25 kg (5 kWh); EF_max 1.
    // EF = (1/1.1)·(2.6/3.25) = 0.9090909·0.8 = 0.7272727 (D.13.4.4).
    // CO₂ limit 20.02 kg/100 km · 0.22 = 4.4044 kg; EF_min = (1/1.45)·2.6/4.4044 = 0.4071164.
    // Points 100·(0.7272727 − 0.4071164)/(1 − 0.4071164) = 100·0.3201563/0.5928836 = 53.9999.
    let e = efficiency(ELECTRIC_LIMIT, 22.0, 1540.0, 1400.0, 3.25, 2.6, 1.0);
    assert!(close(e.factor, 0.7272727, 1e-6));
    assert!(close(e.factor_min, 0.4071164, 1e-6));
    assert!(close(e.points, 53.9999, 1e-3));
    // Slower than 1.45·T_min (D.13.3.1), or above the limit (D.13.3.2): no points.
    assert_eq!(
        efficiency(ELECTRIC_LIMIT, 22.0, 2100.0, 1400.0, 3.25, 2.6, 1.0).points,
        0.0
    );
    assert_eq!(
        efficiency(ELECTRIC_LIMIT, 22.0, 1540.0, 1400.0, 4.5, 2.6, 1.0).points,
        0.0
    );
    // The reference car itself (T_min and CO₂min) has EF 1 and the full 100.
    let best = efficiency(COMBUSTION_LIMIT, 22.0, 1400.0, 1400.0, 8.0, 8.0, 1.0);
    assert!(close(best.factor, 1.0, 1e-12) && close(best.points, 100.0, 1e-9));
    // D.13.4.5: 26 l of petrol per 100 km at 2.31 kg/l is 60.06 kg.
    assert!(close(
        COMBUSTION_LIMIT.co2_limit_kg_per_100km,
        26.0 * 2.31,
        1e-9
    ));
}
