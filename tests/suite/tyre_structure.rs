//! The structure of the MF-Swift-style tyre (the rigid ring and enveloping): what the property file
//! gives is used as written, the ring and residual in series give the file's overall static
//! stiffnesses, missing keys get their documented estimates, and bad values are refused at the
//! key and line.

use crate::common;

use common::tir_number as key;

use std::f64::consts::PI;

use trackside::tyre::Operating;
use trackside::tyre::mf::MagicFormula;
use trackside::tyre::structure::{Source, Structure, structure};
use trackside::tyre::tir::PropertyFile;

fn shared(path: &str) -> Option<String> {
    common::shared(path).map(|p| std::fs::read_to_string(p).unwrap())
}

fn car_text() -> Option<String> {
    shared("reference/tyre/MagicFormula61_Parameters.tir")
}

fn team_text() -> String {
    std::fs::read_to_string(common::root().join("assets/tyres/fs-slick-16x7.5-10.tir")).unwrap()
}

fn tyre(text: &str) -> MagicFormula {
    MagicFormula::from_file(&PropertyFile::parse(text, "test.tir").unwrap()).unwrap()
}

/// The file without the lines of `keys`.
fn without(text: &str, keys: &[&str]) -> String {
    text.lines()
        .filter(|l| {
            let k = l.split('=').next().unwrap_or("").trim();
            !keys.contains(&k)
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn at_nominal(mf: &MagicFormula) -> Operating {
    Operating {
        fz_n: mf.coefficients.fnomin,
        kappa: 0.0,
        alpha_rad: 0.0,
        gamma_rad: 0.0,
        vx_mps: 16.7,
        pressure_pa: None,
    }
}

fn source_of<'a>(s: &'a Structure, name: &str) -> &'a Source {
    &s.parameters.iter().find(|p| p.key == name).unwrap().source
}

fn value_of(s: &Structure, name: &str) -> f64 {
    s.parameters.iter().find(|p| p.key == name).unwrap().value
}

#[test]
fn the_sample_files_structure_is_used_as_written() {
    let Some(text) = car_text() else { return };
    let mf = tyre(&text);
    let s = structure(&mf, &at_nominal(&mf)).unwrap();
    for name in [
        "BELT_MASS",
        "BELT_IYY",
        "FREQ_LONG",
        "FREQ_WINDUP",
        "ELLIPS_ORDER",
    ] {
        assert_eq!(*source_of(&s, name), Source::File, "{name}");
    }
    let mass = key(&text, "BELT_MASS");
    let sidewall = mass * (2.0 * PI * key(&text, "FREQ_LONG")).powi(2);
    assert!((s.ring.sidewall_z_n_per_m / sidewall - 1.0).abs() < 1e-12);
    let windup = key(&text, "BELT_IYY") * (2.0 * PI * key(&text, "FREQ_WINDUP")).powi(2);
    assert!((s.ring.sidewall_windup_nm_per_rad / windup - 1.0).abs() < 1e-12);
    // Half the contact length from Q_RA1, Q_RA2 at the static deflection FNOMIN/c_z.
    let (r0, cz) = (
        key(&text, "UNLOADED_RADIUS"),
        key(&text, "VERTICAL_STIFFNESS"),
    );
    let rho = key(&text, "FNOMIN") / cz / r0;
    let a = r0 * (key(&text, "Q_RA2") * rho + key(&text, "Q_RA1") * rho.sqrt());
    assert!((s.half_contact_length_m - a).abs() < 1e-12, "{a}");
    // The cams: ELLIPS_LENGTH·R0 long, ELLIPS_SHIFT·a apart.
    assert!((s.cams.length_m - key(&text, "ELLIPS_LENGTH") * r0).abs() < 1e-12);
    assert!((s.cams.shift_m - key(&text, "ELLIPS_SHIFT") * a).abs() < 1e-12);
    assert_eq!(s.cams.max_step_m, key(&text, "ELLIPS_MAX_STEP"));
}

#[test]
fn ring_and_residual_in_series_give_the_files_overall_static_stiffnesses() {
    let mut files = vec![team_text()];
    files.extend(car_text());
    files.extend(shared("reference/tyre/more/mfeval_FSAE_Defaults.tir"));
    for text in files {
        let mf = tyre(&text);
        let s = structure(&mf, &at_nominal(&mf)).unwrap();
        // At FNOMIN and the nominal pressure the load and pressure terms vanish: the file's own
        // numbers.
        let (cz, cx) = s.ring.static_stiffnesses(s.slip_stiffness_n);
        let (file_cz, file_cx) = (
            key(&text, "VERTICAL_STIFFNESS"),
            key(&text, "LONGITUDINAL_STIFFNESS"),
        );
        assert!((cz / file_cz - 1.0).abs() < 1e-9, "{cz} against {file_cz}");
        assert!((cx / file_cx - 1.0).abs() < 1e-9, "{cx} against {file_cx}");
        assert!(s.residual_x_n_per_m > 0.0 && s.ring.residual_z_n_per_m > 0.0);
    }
}

#[test]
fn the_team_slick_gets_the_documented_estimates() {
    let text = team_text();
    let mf = tyre(&text);
    let s = structure(&mf, &at_nominal(&mf)).unwrap();
    let (r0, width) = (key(&text, "UNLOADED_RADIUS"), key(&text, "WIDTH"));
    let rim = key(&text, "RIM_RADIUS");
    // 10 kg/m² over the tread, at the mean of rim and free radius.
    let mass = 10.0 * 2.0 * PI * r0 * width;
    assert!((s.ring.belt_mass_kg - mass).abs() < 1e-12);
    assert!((s.ring.belt_inertia_kgm2 - mass * (0.5 * (r0 + rim)).powi(2)).abs() < 1e-12);
    // The sidewall holds 18 % of the vertical compliance.
    let cz = key(&text, "VERTICAL_STIFFNESS");
    assert!((s.ring.sidewall_z_n_per_m - cz / 0.18).abs() < 1e-6);
    for name in ["BELT_MASS", "FREQ_LONG", "FREQ_WINDUP", "ELLIPS_MAX_STEP"] {
        assert!(
            matches!(source_of(&s, name), Source::Estimated(_)),
            "{name}"
        );
    }
    // The estimated contact length is close to the patch that carries FNOMIN at the inflation
    // pressure over 80 % of the section width (a pressure-area argument, a second method).
    let patch = key(&text, "FNOMIN") / (key(&text, "INFLPRES") * 0.8 * width);
    assert!(
        (2.0 * s.half_contact_length_m / patch - 1.0).abs() < 0.10,
        "2a {} m against the pressure-area patch {patch} m",
        2.0 * s.half_contact_length_m
    );
    // ELLIPS_MAX_STEP: the sample's 25 mm scaled with R0.
    assert!((value_of(&s, "ELLIPS_MAX_STEP") - 0.025 * r0 / 0.3943).abs() < 1e-12);
}

#[test]
fn the_estimates_recover_the_sample_files_own_values_when_its_keys_are_removed() {
    // The estimates were calibrated on this file, so this checks that the formulas do what the
    // module documents (and catches a broken formula), not that they hold for every tyre.
    let Some(text) = car_text() else { return };
    let keys = [
        "BELT_MASS",
        "BELT_IYY",
        "FREQ_LONG",
        "FREQ_WINDUP",
        "Q_RA1",
        "Q_RA2",
    ];
    let mf = tyre(&without(&text, &keys));
    let s = structure(&mf, &at_nominal(&mf)).unwrap();
    let [long, _, windup] = s.ring.free_frequencies_hz();
    let close = |got: f64, want: f64, share: f64| (got / want - 1.0).abs() < share;
    assert!(
        close(s.ring.belt_mass_kg, key(&text, "BELT_MASS"), 0.12),
        "{}",
        s.ring.belt_mass_kg
    );
    assert!(close(
        s.ring.belt_inertia_kgm2,
        key(&text, "BELT_IYY"),
        0.12
    ));
    assert!(close(long, key(&text, "FREQ_LONG"), 0.10), "{long} Hz");
    assert!(
        close(windup, key(&text, "FREQ_WINDUP"), 0.15),
        "{windup} Hz"
    );
    let full = structure(&tyre(&text), &at_nominal(&mf)).unwrap();
    assert!(close(
        s.half_contact_length_m,
        full.half_contact_length_m,
        0.02
    ));
}

#[test]
fn zero_contact_length_coefficients_are_estimated_not_used() {
    // Fitting tools often write Q_RA1 = Q_RA2 = 0 as placeholders.
    let text = team_text().replace(
        "[STRUCTURAL]",
        "[CONTACT_PATCH]\nQ_RA1 = 0\nQ_RA2 = 0\n[STRUCTURAL]",
    );
    let mf = tyre(&text);
    let s = structure(&mf, &at_nominal(&mf)).unwrap();
    assert!(s.half_contact_length_m > 0.01);
    assert!(
        matches!(source_of(&s, "Q_RA1, Q_RA2"), Source::Estimated(how) if how.contains("no length"))
    );
}

#[test]
fn bad_structural_values_are_refused_at_the_key_and_line() {
    let text = team_text().replace(
        "[STRUCTURAL]",
        "[STRUCTURAL]\nFREQ_LONG = -80\nDAMP_LONG = 0.04",
    );
    let err = MagicFormula::from_file(&PropertyFile::parse(&text, "bad.tir").unwrap()).unwrap_err();
    let line = text
        .lines()
        .position(|l| l.starts_with("FREQ_LONG"))
        .unwrap()
        + 1;
    assert_eq!(
        err.to_string(),
        format!("bad.tir:{line}: FREQ_LONG: -80 is out of range; it must be greater than 0")
    );
    let text = team_text().replace("[STRUCTURAL]", "[STRUCTURAL]\nDAMP_WINDUP = -0.1");
    let err = MagicFormula::from_file(&PropertyFile::parse(&text, "bad.tir").unwrap()).unwrap_err();
    assert!(
        err.to_string()
            .ends_with("DAMP_WINDUP: -0.1 is out of range; it must be 0 or more"),
        "{err}"
    );
}

#[test]
fn a_sidewall_softer_than_the_whole_tyre_is_an_error_naming_the_keys() {
    let text = team_text().replace("[STRUCTURAL]", "[STRUCTURAL]\nFREQ_LONG = 20");
    let mf = tyre(&text);
    let why = structure(&mf, &at_nominal(&mf)).unwrap_err();
    assert!(
        why.contains("FREQ_LONG") && why.contains("VERTICAL_STIFFNESS"),
        "{why}"
    );
}
