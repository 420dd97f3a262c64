//! trackside's MF 6.1 against MFeval 4.3.1 on the same property file
//! (`../shared/reference/tyre/mf61_car_reference.csv`, use mode 111: combined slip, no turn
//! slip, α* = α, limit checks on): every row, pure and combined slip, 3 loads, 2 cambers.
//! And on the same file with every Fx/Fy/Mz scaling factor changed from 1, at two pressures
//! and at 16.7 and 3 m/s (`mf61_car_scaled_reference.csv`), at the same tolerances.

use crate::common;

use trackside::tyre::Operating;
use trackside::tyre::mf::{Evaluation, MagicFormula, Options, RollingMomentForm, SlipAngleMeasure};
use trackside::tyre::tir::PropertyFile;

/// How one output is read from an evaluation, and from the tyre at an operating point.
type Output = fn(&Evaluation) -> f64;
type TyreOutput = fn(&MagicFormula, &Operating) -> f64;

/// One row of the reference: the operating point and the peer's outputs by column name.
struct Row {
    case: String,
    op: Operating,
    values: std::collections::HashMap<String, f64>,
}

fn reference() -> Option<(MagicFormula, Vec<Row>)> {
    reference_of(
        "reference/tyre/MagicFormula61_Parameters.tir",
        "reference/tyre/mf61_car_reference.csv",
    )
}

/// The scaled file: every Fx/Fy/Mz scaling factor changed from 1.
fn scaled_reference() -> Option<(MagicFormula, Vec<Row>)> {
    reference_of(
        "reference/tyre/mf61_car_scaled.tir",
        "reference/tyre/mf61_car_scaled_reference.csv",
    )
}

fn reference_of(tir: &str, csv: &str) -> Option<(MagicFormula, Vec<Row>)> {
    let tir = common::shared(tir)?;
    let csv = common::shared(csv)?;
    let file = PropertyFile::read(&tir).expect("reference property file reads");
    let tyre = MagicFormula::from_file(&file).expect("reference property file is a MF tyre");
    let mut reader = csv::Reader::from_path(csv).expect("reference csv");
    let headers = reader.headers().expect("header").clone();
    let rows = reader
        .records()
        .map(|record| {
            let record = record.expect("row");
            let values: std::collections::HashMap<String, f64> = headers
                .iter()
                .zip(record.iter())
                .skip(1)
                .map(|(name, text)| (name.to_string(), text.parse::<f64>().expect("number")))
                .collect();
            let op = Operating {
                fz_n: values["Fz"],
                kappa: values["kappa"],
                alpha_rad: values["alpha_rad"],
                gamma_rad: values["gamma_rad"],
                vx_mps: values["Vx"],
                pressure_pa: Some(values["P"]),
            };
            Row {
                case: record[0].to_string(),
                op,
                values,
            }
        })
        .collect();
    Some((tyre, rows))
}

/// The largest error of `ours` against column `column` over all rows, as a multiple of the
/// allowed band `relative·|reference| + absolute` (≤ 1 passes), with the worst row.
fn worst(
    rows: &[Row],
    column: &str,
    relative: f64,
    absolute: f64,
    ours: impl Fn(&Row) -> f64,
) -> (f64, String) {
    rows.iter()
        .map(|row| {
            let reference = row.values[column];
            let ratio = (ours(row) - reference).abs() / (relative * reference.abs() + absolute);
            let place = format!(
                "{} Fz {} κ {} α {} γ {}: ours {} peer {}",
                row.case,
                row.op.fz_n,
                row.op.kappa,
                row.op.alpha_rad,
                row.op.gamma_rad,
                ours(row),
                reference
            );
            (ratio, place)
        })
        .fold((0.0, String::new()), |a, b| if b.0 > a.0 { b } else { a })
}

#[test]
fn forces_and_moments_match_mfeval_on_every_row() {
    let Some((tyre, rows)) = reference() else {
        return;
    };
    assert_eq!(rows.len(), 6498, "the reference grid has 6498 rows");
    let failures = forces_and_moments_against(&tyre, &rows);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn forces_and_moments_match_mfeval_with_every_scaling_factor_changed() {
    let Some((tyre, rows)) = scaled_reference() else {
        return;
    };
    assert_eq!(rows.len(), 1488, "the scaled reference grid has 1488 rows");
    let failures = forces_and_moments_against(&tyre, &rows);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Every force and moment, and the forces-only paths, against the peer: the failures.
fn forces_and_moments_against(tyre: &MagicFormula, rows: &[Row]) -> Vec<String> {
    let checks: [(&str, f64, f64, Output); 5] = [
        ("Fx", 1e-6, 1e-3, |e| e.fx_n),
        ("Fy", 1e-6, 1e-3, |e| e.fy_n),
        ("Mz", 1e-4, 1e-6, |e| e.mz_nm),
        ("Mx", 1e-6, 1e-6, |e| e.mx_nm),
        ("My", 1e-6, 1e-6, |e| e.my_nm),
    ];
    let mut failures = Vec::new();
    for (column, relative, absolute, output) in checks {
        let (ratio, place) = worst(rows, column, relative, absolute, |row| {
            output(&tyre.evaluate(&row.op))
        });
        eprintln!("{column}: worst {ratio:.2e} of the tolerance, at {place}");
        if ratio > 1.0 {
            failures.push(format!("{column}: {ratio:.3}× the tolerance at {place}"));
        }
    }
    // The pure-longitudinal path gives the same Fx on the α = 0 rows.
    let pure: Vec<Row> = rows
        .iter()
        .filter(|r| r.op.alpha_rad == 0.0)
        .map(|r| Row {
            case: r.case.clone(),
            op: r.op,
            values: r.values.clone(),
        })
        .collect();
    let (ratio, place) = worst(&pure, "Fx", 1e-6, 1e-3, |row| {
        tyre.pure_longitudinal_force(&row.op)
    });
    if ratio > 1.0 {
        failures.push(format!(
            "pure_longitudinal_force: {ratio:.3}× the tolerance at {place}"
        ));
    }
    // The forces-only path gives the same Fx and Fy.
    for (column, pick) in [("Fx", 0), ("Fy", 1)] {
        let (ratio, place) = worst(rows, column, 1e-6, 1e-3, |row| {
            let (fx, fy) = tyre.combined_forces(&row.op);
            [fx, fy][pick]
        });
        if ratio > 1.0 {
            failures.push(format!(
                "combined_forces {column}: {ratio:.3}× the tolerance at {place}"
            ));
        }
    }
    failures
}

#[test]
fn stiffnesses_friction_trail_and_rolling_radius_match_mfeval() {
    let Some((tyre, rows)) = reference() else {
        return;
    };
    let failures = stiffnesses_against(&tyre, &rows);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn stiffnesses_friction_trail_and_rolling_radius_match_mfeval_scaled() {
    let Some((tyre, rows)) = scaled_reference() else {
        return;
    };
    let failures = stiffnesses_against(&tyre, &rows);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Kxκ, Kyα, μ, trail, Mzr and Re against the peer: the failures.
fn stiffnesses_against(tyre: &MagicFormula, rows: &[Row]) -> Vec<String> {
    let checks: [(&str, TyreOutput); 7] = [
        ("Kxk", |t, op| t.evaluate(op).kxk_n),
        ("Kya", |t, op| t.evaluate(op).kya_n_per_rad),
        ("mux", |t, op| t.evaluate(op).mux),
        ("muy", |t, op| t.evaluate(op).muy),
        ("t", |t, op| t.evaluate(op).trail_m),
        ("Mzr", |t, op| t.evaluate(op).mzr_nm),
        ("Re", |t, op| t.rolling_radius(op).0),
    ];
    let mut failures = Vec::new();
    for (column, output) in checks {
        let (ratio, place) = worst(rows, column, 1e-6, 1e-9, |row| output(tyre, &row.op));
        eprintln!("{column}: worst {ratio:.2e} of the tolerance, at {place}");
        if ratio > 1.0 {
            failures.push(format!("{column}: {ratio:.3}× the tolerance at {place}"));
        }
    }
    failures
}

#[test]
fn the_published_sanity_figures_hold() {
    let Some((tyre, _)) = reference() else { return };
    // README of the reference: at Fz 6752 N, γ = 0, combined κ 0.1, α −5° → Fx 6424.6 N, Fy 4453.7 N;
    // Kya −137 436 N/rad, Kxk 222 210 N.
    let op = Operating {
        fz_n: 6752.0,
        kappa: 0.1,
        alpha_rad: (-5.0f64).to_radians(),
        gamma_rad: 0.0,
        vx_mps: 16.7,
        pressure_pa: None,
    };
    let e = tyre.evaluate(&op);
    assert!((e.fx_n - 6424.6).abs() < 0.1, "Fx {}", e.fx_n);
    assert!((e.fy_n - 4453.7).abs() < 0.1, "Fy {}", e.fy_n);
    assert!(
        (e.kya_n_per_rad + 137_436.0).abs() < 1.0,
        "Kya {}",
        e.kya_n_per_rad
    );
    assert!((e.kxk_n - 222_210.0).abs() < 1.0, "Kxk {}", e.kxk_n);
}

/// The largest relative difference of `column` between the peer's choice and an alternative.
fn largest_difference(
    tyre: &MagicFormula,
    other: &MagicFormula,
    rows: &[Row],
    output: Output,
) -> f64 {
    rows.iter()
        .map(|row| {
            let (a, b) = (
                output(&tyre.evaluate(&row.op)),
                output(&other.evaluate(&row.op)),
            );
            (a - b).abs() / a.abs().max(1.0)
        })
        .fold(0.0, f64::max)
}

#[test]
fn the_other_formulation_choices_are_offered_and_differ_by_a_stated_amount() {
    let Some((tyre, rows)) = reference() else {
        return;
    };
    // α* = tan α instead of α: the slip angle enters as tan α, 2.3 % larger at 15°, so Fy
    // differs by up to a few per cent past the linear range, and not at all at α = 0.
    let tangent = tyre.with_options(Options {
        slip_angle: SlipAngleMeasure::Tangent,
        ..Options::default()
    });
    let fy = largest_difference(&tyre, &tangent, &rows, |e| e.fy_n);
    eprintln!("α* = tan α: largest Fy difference {:.3} %", fy * 100.0);
    assert!(fy > 1e-4 && fy < 0.05, "Fy difference {fy}");
    // Book My: R0·Fz instead of R0·Fz0 in front, so My scales by Fz/Fz0: ×0.5 and ×1.5 at the
    // outer loads, unchanged at FNOMIN.
    let book = tyre.with_options(Options {
        rolling_moment: RollingMomentForm::Book,
        ..Options::default()
    });
    let at = |fz: f64, t: &MagicFormula| {
        t.evaluate(&Operating {
            fz_n: fz,
            kappa: 0.0,
            alpha_rad: 0.0,
            gamma_rad: 0.0,
            vx_mps: 16.7,
            pressure_pa: None,
        })
        .my_nm
    };
    for (fz, ratio) in [(3376.0, 0.5), (6752.0, 1.0), (10128.0, 1.5)] {
        assert!(
            (at(fz, &book) / at(fz, &tyre) - ratio).abs() < 1e-12,
            "book/paper My at {fz} N"
        );
    }
}

/// A quantity computed for one reference row.
type RowValue<'a> = &'a dyn Fn(&Row) -> f64;

#[test]
fn relaxation_lengths_and_carcass_stiffnesses_match_mfeval_on_every_row() {
    let Some((tyre, rows)) = reference() else {
        return;
    };
    let lengths = |row: &Row| {
        trackside::tyre::relaxation::relaxation_lengths(&tyre, &row.op).expect("an MF 6.1 file")
    };
    let stiffness = |row: &Row, k: usize| {
        trackside::tyre::relaxation::carcass_stiffnesses(&tyre, &row.op)[k].expect("given")
    };
    let checks: [(&str, RowValue); 4] = [
        ("Cx", &|r| stiffness(r, 0)),
        ("Cy", &|r| stiffness(r, 1)),
        ("sigmax", &|r| lengths(r).sigma_kappa_m),
        ("sigmay", &|r| lengths(r).sigma_alpha_m),
    ];
    for (column, ours) in checks {
        let (ratio, place) = worst(&rows, column, 1e-6, 1e-9, ours);
        eprintln!("{column}: worst {ratio:.2e} of the tolerance, at {place}");
        assert!(
            ratio <= 1.0,
            "{column}: {ratio:.3}× the tolerance at {place}"
        );
    }
}
