//! Properties every tyre model must have whatever its coefficients: odd symmetry of the Magic
//! Formula without shifts, combined slip bounded by the pure-slip peaks, the matched Fiala and
//! Brush models reproducing the stiffnesses and peaks they were derived from, and no NaN or
//! infinity anywhere in the input space.

use crate::common;

use std::path::Path;
use std::sync::{Arc, LazyLock};

use proptest::prelude::*;
use trackside::tyre::matched::{self, Carcass, Matched};
use trackside::tyre::mf::MagicFormula;
use trackside::tyre::simple::SimpleMf;
use trackside::tyre::tir::PropertyFile;
use trackside::tyre::{Forces, Operating, Tyre};

const TEAM_FILE: &str = "assets/tyres/fs-slick-16x7.5-10.tir";
const CAR_FILE: &str = "reference/tyre/MagicFormula61_Parameters.tir";
const VX: f64 = 15.0;
const TEAM_FNOMIN: f64 = 700.0;

fn read_mf(path: &Path) -> MagicFormula {
    let file = PropertyFile::read(path).expect("property file reads");
    MagicFormula::from_file(&file).expect("property file is a Magic Formula tyre")
}

/// The team's own tyre, as the file gives it.
static TEAM: LazyLock<MagicFormula> =
    LazyLock::new(|| read_mf(&Path::new(env!("CARGO_MANIFEST_DIR")).join(TEAM_FILE)));

/// The reference car tyre, as the file gives it (non-zero shifts), when `../shared` holds it.
static CAR: LazyLock<Option<MagicFormula>> =
    LazyLock::new(|| common::shared(CAR_FILE).map(|p| read_mf(&p)));

/// Fiala and Brush derived from the team tyre at its nominal load.
static TEAM_MATCHED: LazyLock<Matched> = LazyLock::new(|| derive_at(&TEAM, TEAM_FNOMIN));

fn op(fz_n: f64, kappa: f64, alpha_rad: f64, gamma_rad: f64) -> Operating {
    Operating {
        fz_n,
        kappa,
        alpha_rad,
        gamma_rad,
        vx_mps: VX,
        pressure_pa: None,
    }
}

fn carcass(mf: &MagicFormula) -> Carcass {
    Carcass {
        unloaded_radius_m: mf.coefficients.unloaded_radius,
        vertical_stiffness_n_per_m: 130_000.0,
        vertical_damping_ns_per_m: 50.0,
    }
}

/// Fiala and Brush matched to `mf` at the free-rolling point at load `fz`.
fn derive_at(mf: &MagicFormula, fz: f64) -> Matched {
    let r = matched::reference(&Tyre::Mf(Arc::new(mf.clone())), &op(fz, 0.0, 0.0, 0.0));
    matched::derive(&r, &carcass(mf), "MF")
}

/// Every shift coefficient of Fx, Fy and the trail set to zero, and the two sign-dependent
/// curvature terms too: PEX4 multiplies sgn(κ) in Ex (4.E14) and PEY3 multiplies sgn(α) in Ey
/// (4.E24), so they make the curves asymmetric by design (a tyre that is rounder when driving
/// than braking); with them the curve is not odd even without any shift.
fn without_shifts(mf: &MagicFormula) -> MagicFormula {
    let mut mf = mf.clone();
    let c = &mut mf.coefficients;
    for v in [
        &mut c.phx1,
        &mut c.phx2,
        &mut c.pvx1,
        &mut c.pvx2,
        &mut c.rhx1,
        &mut c.phy1,
        &mut c.phy2,
        &mut c.phy3,
        &mut c.pvy1,
        &mut c.pvy2,
        &mut c.pvy3,
        &mut c.pvy4,
        &mut c.rhy1,
        &mut c.rhy2,
        &mut c.rvy1,
        &mut c.rvy2,
        &mut c.rvy3,
        &mut c.rvy4,
        &mut c.rvy5,
        &mut c.rvy6,
        &mut c.qhz1,
        &mut c.qhz2,
        &mut c.qhz3,
        &mut c.qhz4,
        &mut c.pex4,
        &mut c.pey3,
    ] {
        *v = 0.0;
    }
    mf
}

/// Largest `f` on [lo, hi]: a dense scan of `n` intervals (no refinement; the callers allow for
/// the scan's resolution in their tolerance).
fn scan_max(f: impl Fn(f64) -> f64, lo: f64, hi: f64, n: usize) -> f64 {
    (0..=n)
        .map(|i| f(lo + (hi - lo) * i as f64 / n as f64))
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Largest `f` on [lo, hi]: a 4000-interval scan, then golden-section refinement about the best
/// point, so a smooth peak is found to far below 1e-6 relative.
fn peak(f: impl Fn(f64) -> f64, lo: f64, hi: f64) -> f64 {
    const N: usize = 4000;
    let step = (hi - lo) / N as f64;
    let (x0, y0) = (0..=N)
        .map(|i| lo + step * i as f64)
        .map(|x| (x, f(x)))
        .fold(
            (lo, f64::NEG_INFINITY),
            |a, b| if b.1 > a.1 { b } else { a },
        );
    let (mut a, mut b) = ((x0 - step).max(lo), (x0 + step).min(hi));
    let r = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..80 {
        let (c, d) = (b - r * (b - a), a + r * (b - a));
        if f(c) >= f(d) { b = d } else { a = c }
    }
    f(0.5 * (a + b)).max(y0)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

// ---------------------------------------------------------------------------------------------
// 1. Odd symmetry. With every shift zero, γ = 0 and no sign-dependent curvature, each Magic
// Formula term is an odd function of its slip (sin, atan and the polynomial B·x − E·(B·x −
// atan B·x) are odd; the load factors are even), so Fy(−α) = −Fy(α) and Fx(−κ) = −Fx(κ)
// follow from the equations themselves. The clipping ranges are symmetric in both files.
// ---------------------------------------------------------------------------------------------

/// The team file already has every shift at zero, and PEX4 = PEY3 = 0 (no sign-dependent
/// curvature), so the file as read is the symmetric tyre: zeroing in code changes nothing.
#[test]
fn team_file_has_no_shifts_and_no_sign_dependent_curvature() {
    assert_eq!(TEAM.coefficients, without_shifts(&TEAM).coefficients);
    assert_eq!(TEAM.coefficients.pex4, 0.0);
    assert_eq!(TEAM.coefficients.pey3, 0.0);
    assert_eq!(TEAM.coefficients.fnomin, TEAM_FNOMIN);
}

fn assert_odd(mf: &MagicFormula, fz: f64, kappa: f64, alpha: f64) -> Result<(), TestCaseError> {
    let close = |a: f64, b: f64| (a + b).abs() <= 1e-9 * a.abs() + 1e-9;
    let fy = |a| mf.evaluate(&op(fz, 0.0, a, 0.0)).fy_n;
    let fx = |k| mf.evaluate(&op(fz, k, 0.0, 0.0)).fx_n;
    let (fy_p, fy_m) = (fy(alpha), fy(-alpha));
    let (fx_p, fx_m) = (fx(kappa), fx(-kappa));
    prop_assert!(
        close(fy_p, fy_m),
        "Fy(α {alpha}) {fy_p} vs Fy(−α) {fy_m} at Fz {fz}"
    );
    prop_assert!(
        close(fx_p, fx_m),
        "Fx(κ {kappa}) {fx_p} vs Fx(−κ) {fx_m} at Fz {fz}"
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn team_mf_is_odd_in_pure_slip(
        fz in 200.0..2000.0f64,
        kappa in 0.0..1.2f64,
        alpha in 0.0..0.5f64,
    ) {
        assert_odd(&without_shifts(&TEAM), fz, kappa, alpha)?;
    }

    #[test]
    fn car_mf_without_shifts_is_odd_in_pure_slip(
        fz in 200.0..2000.0f64,
        kappa in 0.0..1.2f64,
        alpha in 0.0..1.0f64,
    ) {
        if let Some(car) = CAR.as_ref() {
            assert_odd(&without_shifts(car), fz, kappa, alpha)?;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// 2. Friction limit. Combined slip only reduces a force: Fx = Gxα·Fx0, Fy = Gyκ·Fy0 + SVyκ
// with the weighting functions G ≤ 1, so |Fx(κ, α)| stays below the pure-slip peak of Fx
// and |Fy(κ, α)| below that of Fy, at the same load and camber. The pure peaks come from a
// 2000-interval scan of κ' ∈ [−1, 1] and α' ∈ [−0.4, 0.4] without refinement; the 0.1 %
// tolerance covers the scan's resolution (the curve is flat at its top, so the error is far
// smaller than that).
// ---------------------------------------------------------------------------------------------

fn assert_within_pure_peaks(
    mf: &MagicFormula,
    fz: f64,
    kappa: f64,
    alpha: f64,
    gamma: f64,
) -> Result<(), TestCaseError> {
    const TOL: f64 = 1e-3;
    let peak_fx = scan_max(
        |k| mf.evaluate(&op(fz, k, 0.0, gamma)).fx_n.abs(),
        -1.0,
        1.0,
        2000,
    );
    let peak_fy = scan_max(
        |a| mf.evaluate(&op(fz, 0.0, a, gamma)).fy_n.abs(),
        -0.4,
        0.4,
        2000,
    );
    let e = mf.evaluate(&op(fz, kappa, alpha, gamma));
    prop_assert!(
        e.fx_n.abs() <= peak_fx * (1.0 + TOL),
        "|Fx| {} > pure peak {peak_fx} (ratio {}) at Fz {fz} κ {kappa} α {alpha} γ {gamma}",
        e.fx_n.abs(),
        e.fx_n.abs() / peak_fx
    );
    prop_assert!(
        e.fy_n.abs() <= peak_fy * (1.0 + TOL),
        "|Fy| {} > pure peak {peak_fy} (ratio {}) at Fz {fz} κ {kappa} α {alpha} γ {gamma}",
        e.fy_n.abs(),
        e.fy_n.abs() / peak_fy
    );
    Ok(())
}

const TWO_DEG: f64 = 2.0 * std::f64::consts::PI / 180.0;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn team_combined_forces_stay_within_pure_peaks(
        fz in 200.0..2000.0f64,
        kappa in -0.5..0.5f64,
        alpha in -0.3..0.3f64,
        cambered in any::<bool>(),
    ) {
        let gamma = if cambered { TWO_DEG } else { 0.0 };
        assert_within_pure_peaks(&TEAM, fz, kappa, alpha, gamma)?;
    }

    /// The car file with only the combined-slip Fy shift RHY1, RHY2 set to zero (every other
    /// shift, including RHX1 and the κ-induced side force RVY1-RVY6, as in the file): then
    /// Gyκ ≤ 1 and the friction limit holds. With RHY1, RHY2 as in the file the bound does not
    /// hold, by the Magic Formula's own form: SHyκ = RHY1 + RHY2·dfz enters
    /// Gyκ = cos(Cyκ·atan(Byκ·(κ + SHyκ) − …)) / Gyκ,0 (4.E58-4.E63), so Gyκ = 1/Gyκ,0 > 1 at
    /// κ = −SHyκ and |Fy| exceeds the pure peak there: measured 0.63 % at Fz 200 N, 0.31 % at
    /// FNOMIN (γ = 0), 0.88 % at 200 N and γ = 2° (e.g. Fz 200, κ 0.01478, α −0.14520: |Fy|
    /// 231.57 N against a pure peak of 230.38 N). RHX1 does the same to Fx, by at most 0.054 %.
    #[test]
    fn car_without_rhy_combined_forces_stay_within_pure_peaks(
        fz in 200.0..2000.0f64,
        kappa in -0.5..0.5f64,
        alpha in -0.3..0.3f64,
        cambered in any::<bool>(),
    ) {
        if let Some(car) = CAR_WITHOUT_RHY.as_ref() {
            let gamma = if cambered { TWO_DEG } else { 0.0 };
            assert_within_pure_peaks(car, fz, kappa, alpha, gamma)?;
        }
    }
}

/// The car tyre with RHY1 = RHY2 = 0 (see `car_without_rhy_combined_forces_stay_within_pure_peaks`).
static CAR_WITHOUT_RHY: LazyLock<Option<MagicFormula>> = LazyLock::new(|| {
    CAR.clone().map(|mut mf| {
        mf.coefficients.rhy1 = 0.0;
        mf.coefficients.rhy2 = 0.0;
        mf
    })
});

// ---------------------------------------------------------------------------------------------
// 3. Stiffnesses. By construction (matched::derive) Brush C_Fκ, C_Fα and Fiala Cs, Cα are the
// reference's slopes at zero slip, and both models are linear there with exactly those slopes
// (Fiala: Fx = Cs·κ, Fy ≈ −Cα·tan α; Brush: F ≈ 3φ). The reference's slopes, in turn, are
// finite differences of the MF, whose analytic Kxκ (4.E15) and Kyα (4.E25) they must match.
// ---------------------------------------------------------------------------------------------

#[test]
fn matched_models_have_the_mf_stiffnesses_at_zero_slip() {
    let m = &*TEAM_MATCHED;
    let fz = TEAM_FNOMIN;
    let e = TEAM.evaluate(&op(fz, 0.0, 0.0, 0.0));
    let (kxk, kya) = (e.kxk_n, e.kya_n_per_rad.abs());
    assert!(
        kxk > 0.0 && kya > 0.0,
        "MF stiffnesses Kxκ {kxk}, |Kyα| {kya}"
    );

    let h = 1e-7;
    let slope = |f: &dyn Fn(f64) -> f64| (f(h) - f(-h)) / (2.0 * h);
    let fiala = Tyre::Fiala(m.fiala);
    let brush = Tyre::Brush(m.brush);
    for (name, tyre) in [("Fiala", &fiala), ("Brush", &brush)] {
        let fx_slope = slope(&|k| tyre.forces(&op(fz, k, 0.0, 0.0)).fx_n);
        let fy_slope = -slope(&|a| tyre.forces(&op(fz, 0.0, a, 0.0)).fy_n);
        eprintln!(
            "{name}: dFx/dκ {fx_slope:.3} (MF Kxκ {kxk:.3}), −dFy/dα {fy_slope:.3} (MF |Kyα| {kya:.3})"
        );
        assert!(
            rel(fx_slope, kxk) < 1e-4,
            "{name} dFx/dκ {fx_slope} vs MF Kxκ {kxk}"
        );
        assert!(
            rel(fy_slope, kya) < 1e-4,
            "{name} −dFy/dα {fy_slope} vs MF |Kyα| {kya}"
        );
    }
    // The parameters themselves, against the MF's analytic stiffnesses.
    for (what, got, want) in [
        ("Fiala Cs", m.fiala.slip_stiffness_n, kxk),
        ("Fiala Cα", m.fiala.cornering_stiffness_n_per_rad, kya),
        ("Brush C_Fκ", m.brush.slip_stiffness_n, kxk),
        ("Brush C_Fα", m.brush.cornering_stiffness_n_per_rad, kya),
    ] {
        assert!(rel(got, want) < 1e-4, "{what} {got} vs MF {want}");
    }
}

// ---------------------------------------------------------------------------------------------
// 4. Peaks. By construction Brush μx·Fz, μy·Fz are the MF's pure-slip peaks (a brush reaches
// μ·Fz at full sliding) and Fiala μ0 is solved so that its lateral peak equals the MF's. Each
// model is derived at the load it is checked at. Fiala has one μ for both directions, so its
// longitudinal peak differs from the MF's; that difference is printed, not asserted.
// ---------------------------------------------------------------------------------------------

#[test]
fn matched_models_have_the_mf_peaks_at_their_load() {
    for factor in [0.5, 1.0, 1.5] {
        let fz = factor * TEAM_FNOMIN;
        let m = derive_at(&TEAM, fz);
        let fx_of = |t: &Tyre, k: f64| t.forces(&op(fz, k, 0.0, 0.0)).fx_n.abs();
        let fy_of = |t: &Tyre, a: f64| t.forces(&op(fz, 0.0, a, 0.0)).fy_n.abs();
        let mf = Tyre::Mf(Arc::new(TEAM.clone()));
        let fiala = Tyre::Fiala(m.fiala);
        let brush = Tyre::Brush(m.brush);
        let peak_fx = |t: &Tyre| peak(|k| fx_of(t, k), -1.0, 1.0);
        let peak_fy = |t: &Tyre| peak(|a| fy_of(t, a), -0.4, 0.4);

        let (mf_fx, mf_fy) = (peak_fx(&mf), peak_fy(&mf));
        let (fiala_fx, fiala_fy) = (peak_fx(&fiala), peak_fy(&fiala));
        let (brush_fx, brush_fy) = (peak_fx(&brush), peak_fy(&brush));
        eprintln!(
            "Fz {fz:.0} N: peak Fx MF {mf_fx:.1}, Brush {brush_fx:.1}, Fiala {fiala_fx:.1} \
             (Fiala {:+.2} % from MF, not asserted); peak |Fy| MF {mf_fy:.1}, Brush {brush_fy:.1}, \
             Fiala {fiala_fy:.1}",
            100.0 * (fiala_fx / mf_fx - 1.0)
        );
        for (what, got, want) in [
            ("Fiala lateral", fiala_fy, mf_fy),
            ("Brush lateral", brush_fy, mf_fy),
            ("Brush longitudinal", brush_fx, mf_fx),
        ] {
            assert!(
                rel(got, want) < 0.01,
                "{what} peak {got} vs MF {want} at Fz {fz}"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// 5. No NaN. Every model must give finite outputs anywhere, including no load, negative load
// (wheel off the ground), standstill, reversing, locked or spinning wheels and slip beyond the
// file's ranges (which the MF clips). The simple MF is the portfolio's setup without a file.
// ---------------------------------------------------------------------------------------------

const SIMPLE: SimpleMf = SimpleMf {
    b: 12.0,
    c: 1.5,
    mu_peak: 1.6,
    mu_load_sensitivity: -0.12,
    fz_nominal_n: 700.0,
    e: 0.0,
    sh: 0.0,
    sv_n: 0.0,
};

fn check_finite(op: &Operating) -> Result<(), String> {
    let finite = |name: &str, f: &Forces| {
        let values = [
            ("Fx", Some(f.fx_n)),
            ("Fy", Some(f.fy_n)),
            ("Mz", f.mz_nm),
            ("Mx", f.mx_nm),
            ("My", f.my_nm),
        ];
        match values
            .iter()
            .find(|(_, v)| v.is_some_and(|v| !v.is_finite()))
        {
            Some((what, v)) => Err(format!("{name} {what} = {v:?} at {op:?}")),
            None => Ok(()),
        }
    };
    let m = &*TEAM_MATCHED;
    finite("MF", &TEAM.forces(op))?;
    finite("Simple MF", &SIMPLE.forces(op))?;
    finite("Fiala", &m.fiala.forces(op))?;
    finite("Brush", &m.brush.forces(op))?;
    let e = TEAM.evaluate(op);
    for (what, v) in [
        ("Kxκ", e.kxk_n),
        ("Kyα", e.kya_n_per_rad),
        ("μx", e.mux),
        ("μy", e.muy),
        ("trail", e.trail_m),
        ("Mzr", e.mzr_nm),
    ] {
        if !v.is_finite() {
            return Err(format!("MF evaluate {what} = {v} at {op:?}"));
        }
    }
    Ok(())
}

/// The edges random sampling rarely hits exactly.
#[test]
fn no_model_gives_nan_at_the_edges() {
    for fz_n in [-100.0, 0.0, 1e-9, 700.0, 5000.0] {
        for kappa in [-1.5, -1.0, 0.0, 1.5] {
            for alpha_rad in [-1.5, 0.0, 1.5] {
                for vx_mps in [-30.0, -1.0, 0.0, 1e-9, 60.0] {
                    let op = Operating {
                        fz_n,
                        kappa,
                        alpha_rad,
                        gamma_rad: 0.1,
                        vx_mps,
                        pressure_pa: None,
                    };
                    if let Err(message) = check_finite(&op) {
                        panic!("{message}");
                    }
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn no_model_gives_nan(
        fz_n in -100.0..5000.0f64,
        kappa in -1.5..1.5f64,
        alpha_rad in -1.5..1.5f64,
        gamma_rad in -0.1..0.1f64,
        vx_mps in -30.0..60.0f64,
    ) {
        let op = Operating { fz_n, kappa, alpha_rad, gamma_rad, vx_mps, pressure_pa: None };
        check_finite(&op).map_err(TestCaseError::fail)?;
    }
}

// ---------------------------------------------------------------------------------------------
// 6. One load, many slips. A slip search at one load takes the curve Fx(κ) with the load's
// factors worked out once (`Tyre::longitudinal_curve`); it must be the very number the point
// evaluation gives, bit for bit, on every model and wherever the MF clips or fades (negative
// and low speeds, loads past FZMAX, slips past KPUMIN..KPUMAX, off-nominal pressure).
// ---------------------------------------------------------------------------------------------

const SCALED_FILE: &str = "reference/tyre/mf61_car_scaled.tir";

static SCALED: LazyLock<Option<MagicFormula>> =
    LazyLock::new(|| common::shared(SCALED_FILE).map(|p| read_mf(&p)));

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn the_curve_at_one_load_is_the_point_evaluation(
        fz_n in -100.0..6000.0f64,
        kappa in -2.0..2.0f64,
        gamma_rad in -0.1..0.1f64,
        vx_mps in -5.0..40.0f64,
        pressure_bar in 0.5..1.5f64,
    ) {
        let m = &*TEAM_MATCHED;
        let mut tyres = vec![
            Tyre::Mf(Arc::new(TEAM.clone())),
            Tyre::Simple(SIMPLE),
            Tyre::Fiala(m.fiala),
            Tyre::Brush(m.brush),
        ];
        tyres.extend(
            [CAR.as_ref(), SCALED.as_ref()]
                .into_iter()
                .flatten()
                .map(|mf| Tyre::Mf(Arc::new(mf.clone()))),
        );
        let at = Operating {
            fz_n,
            kappa,
            alpha_rad: 0.0,
            gamma_rad,
            vx_mps,
            pressure_pa: Some(pressure_bar * 1e5),
        };
        for tyre in &tyres {
            // The curve reads neither the slip nor the slip angle it is made at.
            let curve = tyre.longitudinal_curve(&Operating { kappa: 0.3, alpha_rad: 0.2, ..at });
            let (point, along) = (tyre.longitudinal_force(&at), curve.force(kappa));
            prop_assert_eq!(point.to_bits(), along.to_bits(), "{}: {} vs {} at {:?}", tyre.name(), point, along, at);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// The slope a Newton step along the curve takes against central differences of the force
    /// (h = 1e-6, an error of order h²·F‴ ~ 1e-6 N), on the MF files and the simple MF, which
    /// have their own derivative; the force beside it is the point evaluation's, bit for bit.
    #[test]
    fn the_curve_slope_is_the_derivative_of_its_force(
        fz_n in 50.0..4000.0f64,
        kappa in -0.8..0.8f64,
        gamma_rad in -0.1..0.1f64,
        vx_mps in prop_oneof![0.05..0.9f64, 3.0..40.0f64, -30.0..-3.0f64],
    ) {
        let tyres: Vec<MagicFormula> = [Some(&*TEAM), CAR.as_ref(), SCALED.as_ref()]
            .into_iter()
            .flatten()
            .cloned()
            .collect();
        let curved = SimpleMf { e: 0.4, sh: 0.005, sv_n: 15.0, ..SIMPLE };
        let tyres = tyres
            .into_iter()
            .map(|mf| Tyre::Mf(Arc::new(mf)))
            .chain([Tyre::Simple(SIMPLE), Tyre::Simple(curved)]);
        for tyre in tyres {
            let at = op(fz_n, kappa, 0.0, gamma_rad);
            let at = Operating { vx_mps, ..at };
            let curve = tyre.longitudinal_curve(&at);
            let (force, slope) = curve.force_and_slope(kappa);
            prop_assert_eq!(force.to_bits(), tyre.longitudinal_force(&at).to_bits());
            let h = 1e-6;
            let numeric = (curve.force(kappa + h) - curve.force(kappa - h)) / (2.0 * h);
            // Where the clamp or the E switch at κ + SHx = 0 lies inside the difference, the
            // two sides differ: those points are left to the next case.
            let (below, above) = (curve.force_and_slope(kappa - h).1, curve.force_and_slope(kappa + h).1);
            prop_assume!((below - above).abs() <= 1e-3 * slope.abs() + 1.0);
            prop_assert!(
                (slope - numeric).abs() <= 1e-6 * slope.abs() + 1e-3,
                "{}: {} vs {} at {:?}", tyre.name(), slope, numeric, at
            );
        }
    }
}
