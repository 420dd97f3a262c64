//! The other property-file versions: MF 6.2 (same force and moment equations as 6.1), MF 5.2
//! and PAC2002 (their own camber shift, Mz and My), evaluated on the shared sample files.

use crate::common;

use trackside::tyre::Operating;
use trackside::tyre::mf::MagicFormula;
use trackside::tyre::tir::PropertyFile;

fn tyre(relative: &str) -> Option<MagicFormula> {
    let path = common::shared(relative)?;
    let file = PropertyFile::read(&path).expect("sample file reads");
    Some(MagicFormula::from_file(&file).expect("sample file is a Magic Formula tyre"))
}

fn at(fz_n: f64, kappa: f64, alpha_rad: f64, gamma_rad: f64) -> Operating {
    Operating {
        fz_n,
        kappa,
        alpha_rad,
        gamma_rad,
        vx_mps: 16.7,
        pressure_pa: None,
    }
}

#[test]
fn the_mf62_sample_gives_the_mf61_reference_forces() {
    // MFeval ships the 6.2 file as the 6.1 car tyre plus the 6.2-only loaded-radius keys, and
    // 6.2 keeps the 6.1 force and moment equations, so the 6.1 reference rows hold for it.
    let Some(mf62) = tyre("reference/tyre/more/mfeval_MagicFormula62_Parameters.tir") else {
        return;
    };
    let Some(csv) = common::shared("reference/tyre/mf61_car_reference.csv") else {
        return;
    };
    let mut reader = csv::Reader::from_path(csv).unwrap();
    let headers = reader.headers().unwrap().clone();
    let column = |name: &str| headers.iter().position(|h| h == name).unwrap();
    let (fz, k, a, g, fx, fy, mz) = (
        column("Fz"),
        column("kappa"),
        column("alpha_rad"),
        column("gamma_rad"),
        column("Fx"),
        column("Fy"),
        column("Mz"),
    );
    let mut rows = 0;
    for record in reader.records().step_by(37) {
        let r = record.unwrap();
        let v = |i: usize| r[i].parse::<f64>().unwrap();
        let e = mf62.evaluate(&at(v(fz), v(k), v(a), v(g)));
        assert!(
            (e.fx_n - v(fx)).abs() <= 1e-6 * v(fx).abs() + 1e-3,
            "Fx {} vs {}",
            e.fx_n,
            v(fx)
        );
        assert!(
            (e.fy_n - v(fy)).abs() <= 1e-6 * v(fy).abs() + 1e-3,
            "Fy {} vs {}",
            e.fy_n,
            v(fy)
        );
        assert!(
            (e.mz_nm - v(mz)).abs() <= 1e-4 * v(mz).abs() + 1e-6,
            "Mz {} vs {}",
            e.mz_nm,
            v(mz)
        );
        rows += 1;
    }
    assert!(rows > 150);
}

/// At FNOMIN, γ = 0 and nominal pressure, μy = PDY1·LMUY (4.E23 with dfz = dpi = 0), and the
/// pure-slip |Fy| peaks at Dy = μy·Fz give or take the vertical shift SVy = Fz·PVY1·LVY·LMUY.
fn lateral_peak_is_d(mf: &MagicFormula, pdy1: f64, pvy1: f64) {
    let fz = mf.nominal_load_n();
    let e = mf.evaluate(&at(fz, 0.0, 0.0, 0.0));
    assert!((e.muy - pdy1).abs() < 1e-12, "μy {} vs PDY1 {pdy1}", e.muy);
    let peak = (0..=2000)
        .map(|i| {
            mf.evaluate(&at(fz, 0.0, -0.4 + 0.0004 * i as f64, 0.0))
                .fy_n
                .abs()
        })
        .fold(0.0, f64::max);
    let dy = pdy1 * fz;
    assert!(
        (peak - dy).abs() <= (pvy1 * fz).abs() + 1e-3 * dy,
        "peak {peak} vs Dy {dy}"
    );
}

#[test]
fn mf52_and_pac2002_samples_peak_at_their_d() {
    // PDY1, PVY1 as the files give them (LMUY = 1, LVY = 1 in both).
    if let Some(mf) = tyre("reference/tyre/more/mfeval_MagicFormula52_Parameters.tir") {
        assert_eq!(mf.equations, trackside::tyre::mf::Equations::Mf52);
        lateral_peak_is_d(&mf, 0.8271, 0.005978);
    }
    if let Some(mf) = tyre("reference/tyre/more/chrono_mf_185_80R14_PAC2002.tir") {
        assert_eq!(mf.equations, trackside::tyre::mf::Equations::Mf52);
        lateral_peak_is_d(&mf, 0.94002, 0.031255);
    }
}

#[test]
fn mf52_camber_shift_follows_phy3() {
    // MF 5.2 shifts the Fy curve by PHY3·γ (its own camber term, which 6.1 replaced by Kyγ0/Kyα):
    // removing PHY3 must change Fy at a cambered point, and leave the upright point alone.
    let Some(mut mf) = tyre("reference/tyre/more/mfeval_MagicFormula52_Parameters.tir") else {
        return;
    };
    let fz = mf.nominal_load_n();
    let (upright, cambered) = (at(fz, 0.0, 0.02, 0.0), at(fz, 0.0, 0.02, 0.05));
    let before = (mf.evaluate(&upright).fy_n, mf.evaluate(&cambered).fy_n);
    assert_ne!(mf.coefficients.phy3, 0.0);
    mf.coefficients.phy3 = 0.0;
    assert_eq!(mf.evaluate(&upright).fy_n, before.0);
    assert_ne!(mf.evaluate(&cambered).fy_n, before.1);
}

#[test]
fn mf52_rolling_moment_is_the_mf_tyre_manual_form() {
    // MF 5.2: My = −R0·Fz·LMY·(QSY1 + QSY2·Fx/Fz0 + QSY3·|Vx/V0| + QSY4·(Vx/V0)⁴), with the
    // sample's R0 0.4 m, QSY1 0.01 and QSY2-4 zero: −0.4·Fz·0.01, proportional to the load
    // (the 6.1 paper form would be R0·Fz0·(Fz/Fz0)^QSY7 instead).
    let Some(mf) = tyre("reference/tyre/more/mfeval_MagicFormula52_Parameters.tir") else {
        return;
    };
    for fz in [2000.0, 9416.6, 12000.0] {
        let my = mf.evaluate(&at(fz, 0.0, 0.0, 0.0)).my_nm;
        assert!((my - (-0.4 * fz * 0.01)).abs() < 1e-9, "My {my} at {fz} N");
    }
}
