//! Closed forms: the team's tyre file against its coefficients worked by hand, and the simple
//! Magic Formula against the portfolio's own formula (§3.3.4).

use std::path::Path;

use trackside::tyre::Operating;
use trackside::tyre::mf::MagicFormula;
use trackside::tyre::simple::SimpleMf;
use trackside::tyre::tir::PropertyFile;

fn team_tyre() -> MagicFormula {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/tyres/fs-slick-16x7.5-10.tir");
    MagicFormula::from_file(&PropertyFile::read(&path).unwrap()).unwrap()
}

fn at_nominal(kappa: f64, alpha_rad: f64) -> Operating {
    Operating {
        fz_n: 700.0,
        kappa,
        alpha_rad,
        gamma_rad: 0.0,
        vx_mps: 15.0,
        pressure_pa: None,
    }
}

fn close(got: f64, want: f64, relative: f64, what: &str) {
    assert!(
        (got - want).abs() <= relative * want.abs(),
        "{what}: {got} against {want}"
    );
}

#[test]
fn the_team_file_has_the_stiffnesses_friction_trail_and_radius_its_coefficients_give() {
    let e = team_tyre().evaluate(&at_nominal(0.0, 0.0));
    // At FNOMIN dfz = 0 and dpi = 0 (INFLPRES = NOMPRES):
    // Kyα = PKY1·Fz0·sin(PKY4·atan(Fz/(PKY2·Fz0))) = −36·700·sin(2·atan(1/2)) = −36·700·0.8.
    close(e.kya_n_per_rad, -20_160.0, 1e-12, "Kyα");
    // Kxκ = Fz·PKX1·exp(PKX3·dfz) = 700·34.
    close(e.kxk_n, 23_800.0, 1e-12, "Kxκ");
    // μx = PDX1, μy = PDY1.
    close(e.mux, 1.75, 1e-12, "μx");
    close(e.muy, 1.65, 1e-12, "μy");
    // Trail at zero slip: Dt = QDZ1·R0·Fz/Fz0 = 0.1·0.2032 (cos α' = 15/(15 + 1e-6)).
    close(e.trail_m, 0.02032, 1e-6, "trail");
    // My = −R0·Fz0·QSY1·(Fz/Fz0)^QSY7 = −0.2032·700·0.012.
    close(e.my_nm, -1.70688, 1e-12, "My");
    // Re = R0·Q_RE0 − (Fz0/Cz)·(DREFF·atan(BREFF·Fz/Fz0) + FREFF·Fz/Fz0), Q_V1 = 0.
    let re = 0.2032 - (700.0 / 130_000.0) * (0.25 * 8f64.atan() + 0.07);
    close(
        team_tyre().rolling_radius(&at_nominal(0.0, 0.0)).0,
        re,
        1e-12,
        "Re",
    );
}

#[test]
fn the_team_file_peaks_where_its_shape_factors_say() {
    // Fy0 = Dy·sin(Cy·atan(Bα − E·(Bα − atan Bα))) peaks where Cy·atan(·) = π/2, with
    // By = |Kyα|/(Cy·Dy) = 20160/(1.45·1.65·700) and E = PEY1 = −0.5 (no shifts, PEY3 = 0):
    // solve 1.5·x − 0.5·atan(x) = tan(π/(2·1.45)) for x = By·α by bisection.
    let target = (std::f64::consts::PI / (2.0 * 1.45)).tan();
    let (mut lo, mut hi) = (0.0, 10.0);
    for _ in 0..100 {
        let x = 0.5 * (lo + hi);
        if 1.5 * x - 0.5 * f64::atan(x) < target {
            lo = x
        } else {
            hi = x
        }
    }
    let by = 20_160.0 / (1.45 * 1.65 * 700.0);
    let alpha_peak = 0.5 * (lo + hi) / by;
    let tyre = team_tyre();
    let fy = |a: f64| tyre.evaluate(&at_nominal(0.0, a)).fy_n.abs();
    // The peak value is Dy = μy·Fz = 1155 N, and the curve is lower on either side.
    close(fy(alpha_peak), 1.65 * 700.0, 1e-12, "peak |Fy|");
    assert!(fy(alpha_peak - 1e-3) < fy(alpha_peak) && fy(alpha_peak + 1e-3) < fy(alpha_peak));
    // About 7.5° as assets/tyres/README.md says.
    assert!(
        (alpha_peak.to_degrees() - 7.5).abs() < 0.1,
        "{}°",
        alpha_peak.to_degrees()
    );
}

#[test]
fn the_simple_mf_reproduces_the_portfolio_adams_tyre() {
    // Portfolio §3.3.4, front tyre: 6355.899·SIN(1.4·ATAN(0.10398·α + 2·(0.10398·α − ATAN(0.10398·α))))
    // with α in degrees, i.e. D 6355.899 N, C 1.4, B 0.10398 per degree, E −2.
    let portfolio = |alpha_deg: f64| {
        let bx = 0.10398 * alpha_deg;
        6355.899 * (1.4 * (bx + 2.0 * (bx - bx.atan())).atan()).sin()
    };
    let fz = 7000.0;
    let tyre = SimpleMf {
        b: 0.10398 * 180.0 / std::f64::consts::PI,
        c: 1.4,
        mu_peak: 6355.899 / fz,
        mu_load_sensitivity: 0.0,
        fz_nominal_n: fz,
        e: -2.0,
        sh: 0.0,
        sv_n: 0.0,
    };
    for alpha_deg in [0.5f64, 1.0, 2.0, 4.0, 8.0, 12.0] {
        let op = Operating {
            fz_n: fz,
            kappa: 0.0,
            alpha_rad: alpha_deg.to_radians(),
            gamma_rad: 0.0,
            vx_mps: 20.0,
            pressure_pa: None,
        };
        // ISO-W: a positive slip angle gives a negative Fy.
        close(
            -tyre.forces(&op).fy_n,
            portfolio(alpha_deg),
            1e-12,
            &format!("α {alpha_deg}°"),
        );
    }
}
