//! Fiala (portfolio §4.2) and brush (portfolio §4.3) tyre models against closed forms worked out
//! by hand, finite-difference slopes, a direct numerical integration of the brush contact line,
//! and property tests (friction ellipse, no NaN).

use proptest::prelude::*;
use trackside::tyre::{Forces, Operating, brush::Brush, fiala::Fiala};

fn op(fz_n: f64, kappa: f64, alpha_rad: f64) -> Operating {
    Operating {
        fz_n,
        kappa,
        alpha_rad,
        gamma_rad: 0.0,
        vx_mps: 15.0,
        pressure_pa: None,
    }
}

fn fiala(mu0: f64, mu1: f64) -> Fiala {
    Fiala {
        unloaded_radius_m: 0.26,
        carcass_radius_m: 0.1,
        vertical_stiffness_n_per_m: 120_000.0,
        vertical_damping_ratio: 0.05,
        slip_stiffness_n: 30_000.0,
        cornering_stiffness_n_per_rad: 20_000.0,
        camber_stiffness_n_per_rad: 1_000.0,
        rolling_resistance_m: 0.01,
        mu0,
        mu1,
    }
}

/// Isotropic brush: C_Fκ = C_Fα and μx = μy.
fn brush_iso() -> Brush {
    Brush {
        half_length_m: 0.08,
        slip_stiffness_n: 30_000.0,
        cornering_stiffness_n_per_rad: 30_000.0,
        mu_x: 1.5,
        mu_y: 1.5,
    }
}

/// Anisotropic brush.
fn brush_aniso() -> Brush {
    Brush {
        half_length_m: 0.07,
        slip_stiffness_n: 40_000.0,
        cornering_stiffness_n_per_rad: 30_000.0,
        mu_x: 1.4,
        mu_y: 1.6,
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

fn assert_rel(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        rel(got, want) <= tol,
        "{what}: got {got}, want {want} (rel {})",
        rel(got, want)
    );
}

fn all_finite(f: &Forces) -> bool {
    f.fx_n.is_finite()
        && f.fy_n.is_finite()
        && f.mz_nm.expect("Fiala and Brush have Mz").is_finite()
        && f.mx_nm.is_none_or(f64::is_finite)
        && f.my_nm.is_none_or(f64::is_finite)
}

/// Central difference of `g` at 0.
fn slope(g: impl Fn(f64) -> f64) -> f64 {
    let h = 1e-7;
    (g(h) - g(-h)) / (2.0 * h)
}

// ---------------------------------------------------------------- Fiala

/// dFx/dκ, dFy/dα and dMz/dα at zero slip, by central differences.
fn zero_slip_slopes(forces: impl Fn(f64, f64) -> Forces) -> (f64, f64, f64) {
    let mz = |a| forces(0.0, a).mz_nm.expect("Fiala and Brush have Mz");
    (
        slope(|k| forces(k, 0.0).fx_n),
        slope(|a| forces(0.0, a).fy_n),
        slope(mz),
    )
}

#[test]
fn fiala_slopes_at_zero_equal_the_stiffnesses() {
    // μ0 ≠ μ1 on purpose: the linear terms do not depend on μ.
    let t = fiala(1.6, 1.2);
    let fz = 1000.0;
    let (dfx, dfy, dmz) = zero_slip_slopes(|k, a| t.forces(&op(fz, k, a)));
    assert_rel(dfx, 30_000.0, 1e-4, "dFx/dκ = Cs");
    // ISO-W: α > 0 gives Fy < 0.
    assert_rel(dfy, -20_000.0, 1e-4, "dFy/dα = −Cα");
    // dMz/dα = Cα·2R2/3 = 20000·0.2/3 = 1333.333… N·m/rad.
    assert_rel(dmz, 4000.0 / 3.0, 1e-4, "dMz/dα = Cα·2R2/3");
}

#[test]
fn fiala_lateral_peak_is_mu_fz_reached_at_alpha_star() {
    // μ0 = μ1 = 1.5 so μ is constant; μFz = 1500 N, 3μFz/Cα = 4500/20000 = 0.225,
    // α* = atan(0.225) = 0.221314442… rad; H(α*) = 1 − 1 = 0 → |Fy| = μFz, Mz = 0.
    let t = fiala(1.5, 1.5);
    let fz = 1000.0;
    let alpha_star = 0.225_f64.atan();
    let at = t.forces(&op(fz, 0.0, alpha_star));
    assert_rel(at.fy_n, -1500.0, 1e-12, "Fy(α*)");
    assert!(
        at.mz_nm.expect("Fiala and Brush have Mz").abs() < 1e-9,
        "Mz(α*) = {}",
        at.mz_nm.expect("Fiala and Brush have Mz")
    );

    // Below α* strictly less and increasing, above exactly μFz with Mz = 0.
    let mut last = 0.0;
    for i in 1..1000 {
        let a = alpha_star * f64::from(i) / 1000.0;
        let fy = -t.forces(&op(fz, 0.0, a)).fy_n;
        assert!(fy > last && fy < 1500.0, "α = {a}: |Fy| = {fy}");
        last = fy;
    }
    for a in [alpha_star * 1.001, 0.3, 0.6, 1.2] {
        let f = t.forces(&op(fz, 0.0, a));
        assert_eq!(f.fy_n, -1500.0, "α = {a}");
        assert_eq!(f.mz_nm.expect("Fiala and Brush have Mz"), 0.0, "α = {a}");
    }
}

#[test]
fn fiala_lateral_hand_point() {
    // Fz = 1000 N, Cα = 20000 N/rad, μ0 = μ1 = 1.5, R2 = 0.1 m, α = 0.05 rad.
    // tan 0.05 = 0.05 + 0.05³/3 + 2·0.05⁵/15 + … = 0.0500417084
    // 3μFz = 4500 N;  x = Cα·tanα/(3μFz) = 1000.834168/4500 = 0.2224075928
    // H = 1 − x = 0.7775924072;  H² = 0.6046499538;  H³ = 0.4701712115
    // Fy = −μFz·(1 − H³) = −1500·0.5298287885 = −794.7431827 N
    // Mz = 2·μFz·R2·(1 − H)·H³ = 300·0.2224075928·0.4701712115 = 31.3708942 N·m
    let t = fiala(1.5, 1.5);
    let f = t.forces(&op(1000.0, 0.0, 0.05));
    assert_rel(f.fy_n, -794.743_182_7, 1e-8, "Fy");
    assert_rel(
        f.mz_nm.expect("Fiala and Brush have Mz"),
        31.370_894_2,
        1e-8,
        "Mz",
    );
    assert_eq!(f.fx_n, 0.0);
}

#[test]
fn fiala_longitudinal_hand_points() {
    // μ0 = μ1 = 1.5, Fz = 1000 N, Cs = 30000 N: S* = 1500/60000 = 0.025.
    // κ = 0.02 ≤ S*: Fx = 30000·0.02 = 600 N.
    // κ = 0.1 > S*: Fx = 1500 − 1500²/(4·0.1·30000) = 1500 − 2250000/12000 = 1312.5 N.
    // At S* both branches give μFz/2 = 750 N.
    let t = fiala(1.5, 1.5);
    assert_rel(
        t.forces(&op(1000.0, 0.02, 0.0)).fx_n,
        600.0,
        1e-12,
        "linear",
    );
    assert_rel(
        t.forces(&op(1000.0, 0.1, 0.0)).fx_n,
        1312.5,
        1e-12,
        "sliding",
    );
    assert_rel(t.forces(&op(1000.0, 0.025, 0.0)).fx_n, 750.0, 1e-12, "S*");
    assert_rel(
        t.forces(&op(1000.0, 0.025 * (1.0 + 1e-9), 0.0)).fx_n,
        750.0,
        1e-8,
        "just above S*",
    );

    // μ0 = 1.6, μ1 = 1.2, κ = 0.1, α = 0: S_Lα = 0.1, μ = 1.6 − 0.1·0.4 = 1.56, μFz = 1560 N,
    // S* = 1560/60000 = 0.026 < 0.1: Fx = 1560 − 1560²/12000 = 1560 − 202.8 = 1357.2 N.
    let t = fiala(1.6, 1.2);
    assert_rel(t.forces(&op(1000.0, 0.1, 0.0)).fx_n, 1357.2, 1e-12, "μ(S)");
    // S_Lα ≥ 1 is clamped: κ = 3 → μ = μ1 = 1.2, μFz = 1200 N,
    // Fx = 1200 − 1200²/(4·3·30000) = 1200 − 4 = 1196 N.
    assert_rel(
        t.forces(&op(1000.0, 3.0, 0.0)).fx_n,
        1196.0,
        1e-12,
        "clamped S",
    );
    // Friction is shared through S_Lα = sqrt(κ² + tan²α): κ = 0.06, tanα = 0.08 → S = 0.1,
    // the same μ = 1.56 as above: Fx = 1560 − 1560²/(4·0.06·30000) = 1560 − 338 = 1222 N.
    let alpha = 0.08_f64.atan();
    assert_rel(
        t.forces(&op(1000.0, 0.06, alpha)).fx_n,
        1222.0,
        1e-9,
        "shared μ",
    );
}

#[test]
fn fiala_is_odd_in_slip() {
    let t = fiala(1.6, 1.2);
    for fz in [300.0, 1000.0, 4000.0] {
        for k in [1e-4, 0.01, 0.03, 0.2, 0.9, 2.0] {
            for a in [0.0, 1e-4, 0.02, 0.1, 0.25, 0.7] {
                let p = t.forces(&op(fz, k, a));
                let m = t.forces(&op(fz, -k, -a));
                assert_rel(m.fx_n, -p.fx_n, 1e-12, "Fx(−κ)");
                if a != 0.0 {
                    assert_rel(m.fy_n, -p.fy_n, 1e-12, "Fy(−α)");
                }
                assert!(
                    (m.mz_nm.expect("Fiala and Brush have Mz")
                        + p.mz_nm.expect("Fiala and Brush have Mz"))
                    .abs()
                        <= 1e-12 * p.mz_nm.expect("Fiala and Brush have Mz").abs().max(1.0)
                );
            }
        }
    }
}

/// At α = ±1e-5: Mz has the sign of α, Fy the opposite one, and −Mz/Fy is the trail at zero
/// slip to 1e-3.
fn assert_small_alpha_trail(forces: impl Fn(f64) -> Forces, trail: f64) {
    for a in [1e-5, -1e-5] {
        let f = forces(a);
        let mz = f.mz_nm.expect("Fiala and Brush have Mz");
        assert_eq!(mz.signum(), a.signum(), "Mz has the sign of α");
        assert_eq!(f.fy_n.signum(), -a.signum(), "Fy opposes α");
        assert_rel(-mz / f.fy_n, trail, 1e-3, "trail");
    }
}

#[test]
fn fiala_mz_sign_and_trail_at_small_alpha() {
    // Small α: −Mz/Fy = 2R2·H³/(1 + H + H²) → 2R2/3 = 0.0666… m; relative error ≈ 2x with
    // x = Cα·α/(3μFz) = 20000·1e-5/4800 ≈ 4e-5.
    let t = fiala(1.6, 1.2);
    assert_rel(t.pneumatic_trail_at_zero_m(), 0.2 / 3.0, 1e-15, "2R2/3");
    assert_small_alpha_trail(
        |a| t.forces(&op(1000.0, 0.0, a)),
        t.pneumatic_trail_at_zero_m(),
    );
}

#[test]
fn fiala_rolling_resistance_and_edge_cases() {
    let t = fiala(1.6, 1.2);
    // My = −Cr·Fz·sign(Vx) = −0.01·1000 = −10 N·m rolling forward.
    let mut o = op(1000.0, 0.0, 0.0);
    assert_eq!(t.forces(&o).my_nm, Some(-10.0));
    assert_eq!(t.forces(&o).mx_nm, None);
    o.vx_mps = -3.0;
    assert_eq!(t.forces(&o).my_nm, Some(10.0));
    o.vx_mps = 0.0;
    assert_eq!(t.forces(&o).my_nm, Some(0.0));
    // Between 0.125 and 0.5 m/s it fades in as ξ − sin(2πξ)/(2π): a quarter of the way
    // (0.21875 m/s) gives 0.25 − 1/(2π) = 0.0908451, halfway one half, and it meets the full
    // moment at 0.5 m/s with no jump anywhere.
    for (vx, share) in [
        (0.1, 0.0),
        (0.125, 0.0),
        (0.21875, 0.25 - 1.0 / std::f64::consts::TAU),
        (0.3125, 0.5),
        (0.5, 1.0),
        (0.7, 1.0),
    ] {
        o.vx_mps = vx;
        let my = t.forces(&o).my_nm.unwrap();
        assert!((my + 10.0 * share).abs() < 1e-12, "Vx {vx}: My {my}");
    }
    let my_at = |vx_mps: f64| {
        let o = Operating {
            vx_mps,
            ..op(1000.0, 0.0, 0.0)
        };
        t.forces(&o).my_nm.unwrap()
    };
    let steps: Vec<f64> = (0..=400)
        .map(|k| my_at(-0.6 + 1.2 * f64::from(k) / 400.0))
        .collect();
    let largest_jump = steps
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .fold(0.0, f64::max);
    // The steepest part of the fade is 2·10 N·m over 0.375 m/s, 0.16 N·m a 3 mm/s step; a
    // switch of sign at standstill would be 20 N·m.
    assert!(
        largest_jump < 0.2,
        "My jumps by {largest_jump} N·m between 3 mm/s steps"
    );
    // Camber has no effect.
    let mut c = op(1000.0, 0.05, 0.05);
    let flat = t.forces(&c);
    c.gamma_rad = 0.1;
    assert_eq!(t.forces(&c), flat);

    for fz in [0.0, -500.0, f64::NAN] {
        assert_eq!(
            t.forces(&op(fz, 0.1, 0.1)),
            Forces {
                mz_nm: Some(0.0),
                my_nm: Some(0.0),
                ..Forces::default()
            },
            "Fz = {fz}"
        );
    }
    let half_pi = std::f64::consts::FRAC_PI_2;
    for (k, a) in [
        (-1.0, 0.0),
        (-1.0, half_pi),
        (0.0, -half_pi),
        (-3.0, 0.3),
        (50.0, 1.0),
    ] {
        let f = t.forces(&op(1000.0, k, a));
        assert!(all_finite(&f), "κ = {k}, α = {a}: {f:?}");
    }
    // Locked wheel: S_Lα = 1 → μ1; Fx = −(1200 − 1200²/(4·1·30000)) = −(1200 − 12) = −1188 N.
    assert_rel(
        t.forces(&op(1000.0, -1.0, 0.0)).fx_n,
        -1188.0,
        1e-12,
        "locked",
    );
    // α = ±π/2: full sliding at μ1·Fz.
    assert_rel(
        t.forces(&op(1000.0, 0.0, half_pi)).fy_n,
        -1200.0,
        1e-12,
        "α = π/2",
    );
    assert_rel(
        t.forces(&op(1000.0, 0.0, -half_pi)).fy_n,
        1200.0,
        1e-12,
        "α = −π/2",
    );
}

// ---------------------------------------------------------------- Brush

#[test]
fn brush_slopes_at_zero_equal_the_stiffnesses() {
    let t = brush_aniso();
    let fz = 1000.0;
    let (dfx, dfy, dmz) = zero_slip_slopes(|k, a| t.forces(&op(fz, k, a)));
    assert_rel(dfx, 40_000.0, 1e-4, "dFx/dκ = C_Fκ");
    assert_rel(dfy, -30_000.0, 1e-4, "dFy/dα = −C_Fα");
    // dMz/dα = C_Fα·a/3 = 30000·0.07/3 = 700 N·m/rad.
    assert_rel(dmz, 700.0, 1e-4, "dMz/dα = C_Fα·a/3");
}

#[test]
fn brush_pure_side_slip_hand_point() {
    // a = 0.08 m, C_Fα = 30000 N/rad, μy = 1.5, Fz = 1000 N: θ = C_Fα/(3μFz) = 30000/4500 = 20/3.
    // θσ = 0.5 → σy = tanα = 0.075 (κ = 0).
    // Fy = −μFz·(1 − (1 − 0.5)³) = −1500·0.875 = −1312.5 N
    // Mz = μFz·a·θσ·(1 − θσ)³ = 1500·0.08·0.5·0.125 = 7.5 N·m  (trail 7.5/1312.5 = a/14)
    let t = brush_iso();
    let f = t.forces(&op(1000.0, 0.0, 0.075_f64.atan()));
    assert_rel(f.fy_n, -1312.5, 1e-12, "Fy");
    assert_rel(f.mz_nm.expect("Fiala and Brush have Mz"), 7.5, 1e-12, "Mz");
    assert_rel(
        -f.mz_nm.expect("Fiala and Brush have Mz") / f.fy_n,
        0.08 / 14.0,
        1e-12,
        "trail a/14",
    );
    assert_eq!(f.fx_n, 0.0);
    assert_eq!((f.mx_nm, f.my_nm), (None, None));
}

#[test]
fn brush_pure_longitudinal_hand_point() {
    // C_Fκ = 40000 N, μx = 1.4, Fz = 1000 N: 3μFz = 4200 N. φx = 0.5 → σx = 0.5·4200/40000
    // = 0.0525 → κ = σx/(1 − σx) = 0.0525/0.9475. Fx = 1400·0.875 = 1225 N, Fy = Mz = 0.
    let t = brush_aniso();
    let f = t.forces(&op(1000.0, 0.0525 / 0.9475, 0.0));
    assert_rel(f.fx_n, 1225.0, 1e-12, "Fx");
    assert_eq!(f.fy_n.abs(), 0.0);
    assert_eq!(f.mz_nm.expect("Fiala and Brush have Mz").abs(), 0.0);
}

#[test]
fn brush_full_sliding_gives_mu_fz() {
    let fz = 1000.0;
    // Pure side slip beyond θ·tanα = 1, i.e. tanα > 4500/30000 = 0.15: |Fy| = 1500 N, Mz = 0.
    let t = brush_iso();
    for tan_a in [0.15, 0.1500001, 0.2, 1.0] {
        let f = t.forces(&op(fz, 0.0, f64::atan(tan_a)));
        assert_rel(f.fy_n, -1500.0, 1e-12, "Fy");
        assert!(
            f.mz_nm.expect("Fiala and Brush have Mz").abs() < 1e-9,
            "Mz = {}",
            f.mz_nm.expect("Fiala and Brush have Mz")
        );
    }
    // Combined, isotropic: κ = 0.3, tanα = 0.3 → σ = 0.3·√2/1.3 = 0.326, θσ = 2.2 > 1:
    // resultant = μFz = 1500 N, direction of (σx, σy) = 45°.
    let f = t.forces(&op(fz, 0.3, 0.3_f64.atan()));
    assert_rel(f.fx_n.hypot(f.fy_n), 1500.0, 1e-12, "|F|");
    assert_rel(f.fx_n, -f.fy_n, 1e-12, "45°");
    // Anisotropic: on the ellipse.
    let t = brush_aniso();
    let f = t.forces(&op(fz, 0.2, -0.25));
    let e = (f.fx_n / 1400.0).hypot(f.fy_n / 1600.0);
    assert_rel(e, 1.0, 1e-12, "ellipse");
}

#[test]
fn brush_mz_sign_and_trail_at_small_alpha() {
    // t(φ) = a·(1 − φ)³/(3 − 3φ + φ²) ≈ (a/3)·(1 − 2φ); φ = 30000·1e-5/(3·1.6·1000) ≈ 6e-5.
    let t = brush_aniso();
    assert_rel(t.pneumatic_trail_at_zero_m(), 0.07 / 3.0, 1e-15, "a/3");
    assert_small_alpha_trail(
        |a| t.forces(&op(1000.0, 0.0, a)),
        t.pneumatic_trail_at_zero_m(),
    );
}

/// Integrates the rigid-carcass brush along the contact line: adhesion force per length
/// c_p·(a − x)·|σ| (deflection grows from the leading edge x = a), capped by μ·p(x) with
/// p(x) = 3Fz/(4a)·(1 − x²/a²); force along the slip direction. Returns (Fx, Fy, Mz) in ISO-W
/// with Mz = Σ x·dFy (the y·dFx term is left out, as in the model).
fn integrate_isotropic(c_f: f64, mu: f64, a: f64, fz: f64, kappa: f64, alpha: f64) -> [f64; 3] {
    let c_p = c_f / (2.0 * a * a);
    let sx = kappa / (1.0 + kappa);
    let sy = alpha.tan() / (1.0 + kappa);
    let s = sx.hypot(sy);
    let n = 200_000;
    let dx = 2.0 * a / f64::from(n);
    let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let x = -a + (f64::from(i) + 0.5) * dx;
        let p = 3.0 * fz / (4.0 * a) * (1.0 - x * x / (a * a));
        let q = (c_p * (a - x) * s).min(mu * p) * dx;
        fx += q * sx / s;
        fy -= q * sy / s;
        mz -= x * q * sy / s;
    }
    [fx, fy, mz]
}

#[test]
fn brush_matches_direct_integration_of_the_contact_line() {
    let t = brush_iso();
    let fz = 1000.0;
    let cases = [
        (0.0, 0.01),
        (0.0, 0.05),
        (0.0, 0.12),
        (0.02, 0.03),
        (-0.03, 0.04),
        (0.05, -0.02),
    ];
    for (k, a) in cases {
        let f = t.forces(&op(fz, k, a));
        let [fx, fy, mz] = integrate_isotropic(30_000.0, 1.5, 0.08, fz, k, a);
        assert!(
            (f.fx_n - fx).abs() < 1e-4 * 1500.0,
            "κ {k} α {a}: Fx {} vs {fx}",
            f.fx_n
        );
        assert!(
            (f.fy_n - fy).abs() < 1e-4 * 1500.0,
            "κ {k} α {a}: Fy {} vs {fy}",
            f.fy_n
        );
        assert!(
            (f.mz_nm.expect("Fiala and Brush have Mz") - mz).abs() < 1e-4 * 40.0,
            "κ {k} α {a}: Mz {} vs {mz}",
            f.mz_nm.expect("Fiala and Brush have Mz")
        );
    }
}

#[test]
fn brush_and_fiala_agree_in_pure_side_slip() {
    // Fiala's lateral equations are the parabolic brush with a = 2·R2 and tanα as the slip.
    let fi = fiala(1.5, 1.5);
    let br = Brush {
        half_length_m: 0.2,
        slip_stiffness_n: 30_000.0,
        cornering_stiffness_n_per_rad: 20_000.0,
        mu_x: 1.5,
        mu_y: 1.5,
    };
    for i in -30..=30 {
        let a = f64::from(i) * 0.01;
        let f = fi.forces(&op(1200.0, 0.0, a));
        let b = br.forces(&op(1200.0, 0.0, a));
        assert!(
            (f.fy_n - b.fy_n).abs() < 1e-9,
            "α {a}: {} vs {}",
            f.fy_n,
            b.fy_n
        );
        assert!(
            (f.mz_nm.expect("Fiala and Brush have Mz") - b.mz_nm.expect("Fiala and Brush have Mz"))
                .abs()
                < 1e-9,
            "α {a}: {} vs {}",
            f.mz_nm.expect("Fiala and Brush have Mz"),
            b.mz_nm.expect("Fiala and Brush have Mz")
        );
    }
}

#[test]
fn brush_locked_wheel_and_edge_cases() {
    let t = brush_aniso();
    let fz = 1000.0;
    // κ = −1, α = 0: full sliding backwards, Fx = −μx·Fz = −1400 N.
    let f = t.forces(&op(fz, -1.0, 0.0));
    assert_rel(f.fx_n, -1400.0, 1e-12, "locked Fx");
    assert_eq!(
        (
            f.fy_n.abs(),
            f.mz_nm.expect("Fiala and Brush have Mz").abs()
        ),
        (0.0, 0.0)
    );
    // κ = −1, α = 0.1: on the ellipse, direction of (C_Fκ·κ/μx, C_Fα·tanα/μy).
    for k in [-1.0, -1.0 + 1e-12, -2.5] {
        let f = t.forces(&op(fz, k, 0.1));
        let (ux, uy) = (f.fx_n / 1400.0, -f.fy_n / 1600.0);
        assert_rel(ux.hypot(uy), 1.0, 1e-12, "ellipse");
        let want = (30_000.0 * 0.1_f64.tan() / 1.6) / (40_000.0 * k / 1.4);
        assert_rel(uy / ux, want, 1e-12, "direction");
        assert_eq!(f.mz_nm.expect("Fiala and Brush have Mz").abs(), 0.0);
    }
    // Zero slip and missing load.
    assert_eq!(
        t.forces(&op(fz, 0.0, 0.0)),
        Forces {
            mz_nm: Some(0.0),
            ..Forces::default()
        }
    );
    for fz in [0.0, -1.0, f64::NAN] {
        assert_eq!(
            t.forces(&op(fz, 0.1, 0.1)),
            Forces {
                mz_nm: Some(0.0),
                ..Forces::default()
            },
            "Fz = {fz}"
        );
    }
    let half_pi = std::f64::consts::FRAC_PI_2;
    for (k, a) in [
        (-1.0, half_pi),
        (-1.0, -half_pi),
        (0.0, half_pi),
        (1e6, 0.0),
    ] {
        let f = t.forces(&op(fz, k, a));
        assert!(all_finite(&f), "κ = {k}, α = {a}: {f:?}");
    }
    // Tiny load: full sliding with a finite direction.
    let f = t.forces(&op(1e-300, 0.1, 0.1));
    assert!(all_finite(&f) && f.fx_n > 0.0 && f.fy_n < 0.0, "{f:?}");
}

// ---------------------------------------------------------------- properties

proptest! {
    #[test]
    fn brush_stays_inside_the_friction_ellipse(
        kappa in -0.9..2.0_f64,
        alpha in -0.5..0.5_f64,
        fz in 100.0..5000.0_f64,
        c_k in 5_000.0..200_000.0_f64,
        c_a in 5_000.0..200_000.0_f64,
        mu_x in 0.3..3.0_f64,
        mu_y in 0.3..3.0_f64,
    ) {
        let t = Brush {
            half_length_m: 0.06,
            slip_stiffness_n: c_k,
            cornering_stiffness_n_per_rad: c_a,
            mu_x,
            mu_y,
        };
        let f = t.forces(&op(fz, kappa, alpha));
        prop_assert!(all_finite(&f));
        let e = (f.fx_n / (mu_x * fz)).powi(2) + (f.fy_n / (mu_y * fz)).powi(2);
        prop_assert!(e <= 1.0 + 1e-12, "ellipse {}", e);
        // Mz has the sign of α (or is zero) and the trail is within [0, a/3].
        prop_assert!(f.mz_nm.expect("Fiala and Brush have Mz") * alpha >= 0.0);
        if f.fy_n != 0.0 {
            let trail = -f.mz_nm.expect("Fiala and Brush have Mz") / f.fy_n;
            prop_assert!((-1e-15..=0.02 + 1e-15).contains(&trail), "trail {}", trail);
        }
    }

    #[test]
    fn no_nan_for_any_input(
        kappa in prop_oneof![-5.0..5.0_f64, Just(-1.0), Just(0.0)],
        alpha in prop_oneof![
            -std::f64::consts::FRAC_PI_2..std::f64::consts::FRAC_PI_2,
            Just(std::f64::consts::FRAC_PI_2),
            Just(-std::f64::consts::FRAC_PI_2),
            Just(0.0),
        ],
        fz in prop_oneof![-5000.0..10_000.0_f64, Just(0.0)],
        vx in -30.0..30.0_f64,
    ) {
        let mut o = op(fz, kappa, alpha);
        o.vx_mps = vx;
        for f in [brush_iso().forces(&o), brush_aniso().forces(&o), fiala(1.6, 1.2).forces(&o)] {
            prop_assert!(all_finite(&f), "{:?} at {:?}", f, o);
        }
    }

    #[test]
    fn fiala_odd_symmetry(
        kappa in -2.0..2.0_f64,
        alpha in -1.0..1.0_f64,
        fz in 100.0..5000.0_f64,
    ) {
        let t = fiala(1.6, 1.2);
        let p = t.forces(&op(fz, kappa, alpha));
        let m = t.forces(&op(fz, -kappa, -alpha));
        prop_assert!((p.fx_n + m.fx_n).abs() <= 1e-12 * p.fx_n.abs().max(1.0));
        prop_assert!((p.fy_n + m.fy_n).abs() <= 1e-12 * p.fy_n.abs().max(1.0));
        prop_assert!((p.mz_nm.expect("Fiala and Brush have Mz") + m.mz_nm.expect("Fiala and Brush have Mz")).abs() <= 1e-12 * p.mz_nm.expect("Fiala and Brush have Mz").abs().max(1.0));
    }
}
