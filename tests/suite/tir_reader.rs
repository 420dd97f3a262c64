//! The `.tir` reader (`trackside::tyre::tir`): syntax, errors, units and format detection on
//! small hand-written fixtures in `tests/fixtures/tir/`, and on the real property files in
//! `../shared/reference/tyre/` (skipped when absent unless `TRACKSIDE_REQUIRE_SHARED=1`).

use crate::common;

use std::path::PathBuf;

use proptest::prelude::*;
use trackside::tyre::tir::{Format, PropertyFile, TirError, TirValue};

fn fixture(name: &str) -> PathBuf {
    common::root().join("tests/fixtures/tir").join(name)
}

fn read_fixture(name: &str) -> PropertyFile {
    PropertyFile::read(&fixture(name)).unwrap_or_else(|e| panic!("{name} should read:\n{e}"))
}

fn fixture_error(name: &str) -> TirError {
    match PropertyFile::read(&fixture(name)) {
        Ok(_) => panic!("{name} should be refused"),
        Err(e) => e,
    }
}

/// The messages of an error, one per line, with the file name cut down to `name.tir`.
fn messages(error: &TirError) -> Vec<String> {
    let file = error.file().to_string();
    let short = PathBuf::from(&file)
        .file_name()
        .map(|name| name.to_string_lossy().into_owned())
        .unwrap_or_default();
    error
        .to_string()
        .lines()
        .map(|line| line.replace(&file, &short))
        .collect()
}

const SI_HEADER: &str = "[UNITS]\nLENGTH = 'meter'\nFORCE = 'newton'\nANGLE = 'radian'\n";

// ---------------------------------------------------------------- syntax

#[test]
fn crlf_file_reads_like_lf() {
    let bytes = std::fs::read(fixture("crlf_mf61.tir")).expect("fixture");
    assert!(
        bytes.windows(2).any(|w| w == b"\r\n"),
        "the fixture lost its CRLF line ends"
    );
    let file = read_fixture("crlf_mf61.tir");
    assert_eq!(file.format(), Format::Mf61);
    assert_eq!(file.text("TYRESIDE"), Some("LEFT"));
    assert_eq!(file.number("UNLOADED_RADIUS"), Some(0.2286));
    assert_eq!(file.number("PDY1"), Some(2.45));
    assert_eq!(file.line_of("PDY1"), Some(25));
    assert!(file.keys().all(|key| !key.contains('\r')));
}

#[test]
fn units_mass_and_inertia_mass_live_apart() {
    let file = read_fixture("crlf_mf61.tir");
    assert_eq!(file.unit("mass"), Some("kg"));
    assert_eq!(file.number("MASS"), Some(4.2));
    assert_eq!(file.section_of("MASS"), Some("INERTIA"));
    assert!(
        !file.keys().any(|key| key == "LENGTH"),
        "[UNITS] keys are not in keys()"
    );
}

#[test]
fn comment_lines_and_trailing_dollar_and_bang_comments_are_ignored() {
    let file = read_fixture("comments_mf52.tir");
    assert_eq!(file.format(), Format::Mf52);
    assert_eq!(file.number("FITTYP"), Some(21.0));
    assert_eq!(file.text("FILE_FORMAT"), Some("ASCII"));
    assert_eq!(file.number("RIM_RADIUS"), Some(0.127));
    assert_eq!(file.number("VERTICAL_STIFFNESS"), Some(87500.0));
    assert_eq!(file.number("PCX1"), Some(1.6));
    assert_eq!(file.number("PHX1"), Some(-2.5e-4));
    assert_eq!(file.text("USER_NOTE"), Some("costs $20 ! per set"));
}

#[test]
fn keys_and_sections_are_case_insensitive_and_stored_upper_case() {
    let file = read_fixture("comments_mf52.tir");
    assert_eq!(file.number("fittyp"), Some(21.0));
    assert_eq!(file.number("FitTyp"), Some(21.0));
    assert_eq!(file.section_of("FITTYP"), Some("MODEL"));
    assert!(file.keys().any(|key| key == "FITTYP"));
    assert_eq!(file.line_of("fittyp"), Some(11));
}

#[test]
fn lookups_of_absent_keys_or_the_other_type_give_none() {
    let file = read_fixture("comments_mf52.tir");
    assert_eq!(file.number("NO_SUCH_KEY"), None);
    assert_eq!(file.line_of("NO_SUCH_KEY"), None);
    assert_eq!(file.number("FILE_FORMAT"), None, "a text is not a number");
    assert_eq!(file.text("FNOMIN"), None, "a number is not a text");
    assert_eq!(file.value("FNOMIN"), Some(&TirValue::Number(800.0)));
}

#[test]
fn keys_come_in_file_order() {
    let file = read_fixture("crlf_mf61.tir");
    let keys: Vec<&str> = file.keys().collect();
    assert_eq!(keys.first(), Some(&"FILE_TYPE"));
    assert_eq!(keys.last(), Some(&"PDY1"));
    assert_eq!(keys.len(), 10);
}

#[test]
fn byte_order_mark_and_latin1_comments_are_accepted() {
    let text = format!("\u{feff}[MODEL]\nFITTYP = 61 $ 20 \u{b0}C\n{SI_HEADER}");
    let file = PropertyFile::parse(&text, "bom.tir").expect("reads");
    assert_eq!(file.number("FITTYP"), Some(61.0));

    let dir = tempfile::tempdir().expect("temporary folder");
    let path = dir.path().join("latin1.tir");
    std::fs::write(&path, b"[MODEL]\nFITTYP = 62 $ 20 \xb0C\n").expect("write");
    let file = PropertyFile::read(&path).expect("a Latin-1 comment does not stop the reader");
    assert_eq!(file.format(), Format::Mf62);
}

// ---------------------------------------------------------------- formats

#[test]
fn pac2002_file_is_detected_without_fittyp_and_keeps_its_shape_table() {
    let file = read_fixture("pac2002.tir");
    assert_eq!(file.format(), Format::Pac2002);
    assert_eq!(file.format().label(), "PAC2002");
    assert_eq!(file.number("MBELT"), Some(2.1));
    assert_eq!(
        file.text("CONTACT_MODEL"),
        None,
        "a commented-out key is absent"
    );
    let shape = file.table("shape").expect("[SHAPE] table");
    assert_eq!(shape.columns, ["radial", "width"]);
    assert_eq!(
        shape.rows,
        [vec![1.0, 0.0], vec![1.0, 0.5], vec![0.95, 1.0]]
    );
    assert_eq!(shape.line, 18);
}

#[test]
fn pac2002_is_recognised_in_any_case() {
    let text = "[MODEL]\nPROPERTY_FILE_FORMAT = 'pac2002'\n";
    let file = PropertyFile::parse(text, "lower.tir").expect("reads");
    assert_eq!(file.format(), Format::Pac2002);
}

#[test]
fn format_labels_name_the_versions() {
    let labels: Vec<&str> = [Format::Mf52, Format::Mf61, Format::Mf62, Format::Pac2002]
        .iter()
        .map(Format::label)
        .collect();
    assert_eq!(labels, ["MF 5.2", "MF 6.1", "MF 6.2", "PAC2002"]);
    assert_eq!(Format::Mf61.to_string(), "MF 6.1");
}

#[test]
fn fittyp_6_21_61_62_are_told_apart() {
    for (fittyp, format) in [
        (6, Format::Mf52),
        (21, Format::Mf52),
        (61, Format::Mf61),
        (62, Format::Mf62),
    ] {
        let file =
            PropertyFile::parse(&format!("[MODEL]\nFITTYP = {fittyp}\n"), "f.tir").expect("reads");
        assert_eq!(file.format(), format, "FITTYP {fittyp}");
    }
}

#[test]
fn unsupported_fittyp_names_the_supported_ones() {
    let error = fixture_error("fittyp5.tir");
    assert_eq!(
        messages(&error),
        [
            "fittyp5.tir:5: FITTYP: FITTYP 5 is not supported; supported: 6, 21 (MF 5.2), 61 (MF 6.1), \
          62 (MF 6.2), or PROPERTY_FILE_FORMAT 'PAC2002'"
        ],
        "the [DEFLECTION_LOAD_CURVE] table itself is no problem"
    );
}

#[test]
fn a_file_without_fittyp_or_pac2002_is_refused() {
    let error =
        PropertyFile::parse("[MODEL]\nPROPERTY_FILE_FORMAT = 'USER'\n", "user.tir").unwrap_err();
    let text = error.to_string();
    assert!(
        text.starts_with("user.tir:2: PROPERTY_FILE_FORMAT: 'USER' and no FITTYP"),
        "{text}"
    );

    let error = PropertyFile::parse("[MODEL]\nUSE_MODE = 4\n", "none.tir").unwrap_err();
    let text = error.to_string();
    assert!(
        text.starts_with("none.tir: FITTYP: missing"),
        "no line for a missing key: {text}"
    );
    assert!(text.contains("61 (MF 6.1)"), "{text}");
}

#[test]
fn fittyp_as_text_is_refused() {
    let error = PropertyFile::parse("[MODEL]\nFITTYP = '61'\n", "t.tir").unwrap_err();
    assert!(
        error
            .to_string()
            .starts_with("t.tir:2: FITTYP: must be a number"),
        "{error}"
    );
}

// ---------------------------------------------------------------- errors

#[test]
fn empty_values_are_reported_with_line_and_key() {
    let error = fixture_error("empty_value.tir");
    assert_eq!(
        messages(&error),
        [
            "empty_value.tir:7: WIDTH: has no value",
            "empty_value.tir:8: RIM_RADIUS: has no value"
        ]
    );
    assert_eq!(error.problems().len(), 2);
    assert_eq!(error.problems()[0].line, Some(7));
    assert_eq!(error.problems()[0].key.as_deref(), Some("WIDTH"));
}

#[test]
fn duplicate_keys_name_both_lines_in_one_section_or_two() {
    let error = fixture_error("duplicate_key.tir");
    assert_eq!(
        messages(&error),
        [
            "duplicate_key.tir:8: FNOMIN: given twice: first on line 6, again here",
            "duplicate_key.tir:13: PCY1: given twice: first on line 10 in [LATERAL_COEFFICIENTS], \
             again here in [ALIGNING_COEFFICIENTS]; lookups ignore sections, so a key may appear only once",
        ]
    );
}

#[test]
fn non_numeric_values_are_reported_each() {
    let error = fixture_error("non_numeric.tir");
    assert_eq!(
        messages(&error),
        [
            "non_numeric.tir:5: TYRESIDE: `LEFT` is not a number (texts must be in single quotes, e.g. 'meter')",
            "non_numeric.tir:7: MASS: `kg` is not a number (texts must be in single quotes, e.g. 'meter')",
            "non_numeric.tir:10: PDX1: `1,45` is not a number (texts must be in single quotes, e.g. 'meter')",
            "non_numeric.tir:11: PDX2: unexpected `-0.1` after the closing quote",
        ]
    );
}

#[test]
fn lines_that_are_nothing_known_are_reported() {
    let text = "[MODEL]\nFITTYP = 61\nthis is not tyre data\n[BROKEN\n1.0 2.0\nBAD KEY = 1\n= 3\nA = 'open\n";
    let error = PropertyFile::parse(text, "odd.tir").unwrap_err();
    let lines = messages(&error);
    assert_eq!(lines.len(), 6, "{lines:#?}");
    assert!(lines[0].starts_with("odd.tir:3: cannot understand `this is not tyre data`"));
    assert!(lines[1].starts_with("odd.tir:4: `[BROKEN` is not a section header"));
    assert!(lines[2].starts_with("odd.tir:5: a row of numbers outside a table"));
    assert!(lines[3].starts_with("odd.tir:6: `BAD KEY` is not a key name"));
    assert!(lines[4].starts_with("odd.tir:7: `=` without a key name"));
    assert!(lines[5].starts_with("odd.tir:8: A: the text `'open` has no closing quote"));
}

#[test]
fn table_rows_must_be_numbers_matching_the_header() {
    let text = "[MODEL]\nFITTYP = 61\n[SHAPE]\n{radial width}\n1.0 0.0\n1.0\n1.0 x\n";
    let lines = messages(&PropertyFile::parse(text, "shape.tir").unwrap_err());
    assert_eq!(lines.len(), 2, "{lines:#?}");
    assert!(lines[0].starts_with(
        "shape.tir:6: table row: expected 2 numbers (columns {radial width} on line 4), found 1"
    ));
    assert!(lines[1].starts_with("shape.tir:7: table row: `x` is not a number"));
}

#[test]
fn unreadable_file_error_names_the_file() {
    let path = fixture("no_such_file.tir");
    let error = PropertyFile::read(&path).unwrap_err();
    assert!(matches!(error, TirError::Io { .. }));
    let text = error.to_string();
    assert!(
        text.starts_with(&format!("{}: cannot read the file", path.display())),
        "{text}"
    );
}

// ---------------------------------------------------------------- units

#[test]
fn non_si_units_are_converted_for_dimensional_keys_only() {
    // Exactly equal, as if the file had been written in SI: the decimal point is moved.
    let file = read_fixture("units_converted.tir");
    assert_eq!(file.unit("LENGTH"), Some("mm"));
    assert_eq!(file.number("UNLOADED_RADIUS"), Some(0.262));
    assert_eq!(file.number("WIDTH"), Some(0.1905));
    assert_eq!(file.number("FNOMIN"), Some(1100.0));
    assert_eq!(file.number("VERTICAL_STIFFNESS"), Some(1.0e5));
    assert_eq!(file.number("NOMPRES"), Some(83_000.0));
    assert_eq!(file.number("MASS"), Some(9.5));
    assert_eq!(file.number("IYY"), Some(0.4));
    assert_eq!(file.number("LONGVL"), Some(11.1));
    assert_eq!(file.number("FREQ_LAT"), Some(40.0));
    // Dimensionless: as written.
    assert_eq!(file.number("PCY1"), Some(1.35));
    assert_eq!(file.number("QSX1"), Some(0.002));
    assert_eq!(file.number("ALPMAX"), Some(0.3));
    assert_eq!(file.number("MC_CONTOUR_A"), Some(0.0));
    assert_eq!(
        file.table("SHAPE").map(|t| t.rows.clone()),
        Some(vec![vec![1.0, 0.0], vec![0.9, 1.0]])
    );
}

#[test]
fn unsupported_units_are_refused_with_the_accepted_ones() {
    let lines = messages(&fixture_error("units_inch.tir"));
    assert_eq!(lines.len(), 2, "{lines:#?}");
    assert!(
        lines[0].starts_with("units_inch.tir:4: LENGTH: 'inch' is not a supported unit; accepted"),
        "{}",
        lines[0]
    );
    assert!(
        lines[0].contains("'meter'") && lines[0].contains("'mm'"),
        "{}",
        lines[0]
    );
    assert!(
        lines[1].starts_with("units_inch.tir:5: FORCE: 'pound_force' is not a supported unit"),
        "{}",
        lines[1]
    );
    assert!(
        lines[1].contains("'newton'") && lines[1].contains("'kN'"),
        "{}",
        lines[1]
    );
}

#[test]
fn degrees_are_refused_because_coefficients_carry_angle_units() {
    let text = "[UNITS]\nANGLE = 'deg'\n[MODEL]\nFITTYP = 61\n[SLIP_ANGLE_RANGE]\nALPMAX = 30\n";
    let error = PropertyFile::parse(text, "deg.tir").unwrap_err();
    let text = error.to_string();
    assert!(
        text.starts_with("deg.tir:2: ANGLE: 'deg' is not supported"),
        "{text}"
    );
    assert!(text.contains("'radian'"), "{text}");
}

#[test]
fn keys_of_unknown_dimensions_block_a_non_si_conversion() {
    let text = "[UNITS]\nLENGTH = 'mm'\n[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC2002'\n\
                [ALIGNING_COEFFICIENTS]\nQTZ1 = 0.2\nMY_OWN_KEY = 0\n";
    let lines = messages(&PropertyFile::parse(text, "qtz.tir").unwrap_err());
    assert_eq!(
        lines.len(),
        1,
        "a zero of unknown dimensions is fine: {lines:#?}"
    );
    assert!(
        lines[0].starts_with("qtz.tir:6: QTZ1: its physical dimensions are not known"),
        "{}",
        lines[0]
    );
    assert!(lines[0].contains("LENGTH 'mm'"), "{}", lines[0]);

    // The same file in SI is read as written.
    let si = text.replace("'mm'", "'meter'");
    let file = PropertyFile::parse(&si, "qtz.tir").expect("SI file reads");
    assert_eq!(file.number("QTZ1"), Some(0.2));
}

#[test]
fn tables_other_than_shape_block_a_non_si_conversion() {
    let text = "[UNITS]\nFORCE = 'kN'\n[MODEL]\nFITTYP = 61\n[DEFLECTION_LOAD_CURVE]\n{pen fz}\n0 0\n0.01 9\n";
    let lines = messages(&PropertyFile::parse(text, "curve.tir").unwrap_err());
    assert_eq!(lines.len(), 1, "{lines:#?}");
    assert!(
        lines[0].starts_with("curve.tir:6: the table [DEFLECTION_LOAD_CURVE] cannot be converted")
    );
}

#[test]
fn unknown_units_quantity_is_refused() {
    let text = "[UNITS]\nPRESSURE = 'pascal'\n[MODEL]\nFITTYP = 61\n";
    let error = PropertyFile::parse(text, "p.tir").unwrap_err();
    assert!(
        error
            .to_string()
            .starts_with("p.tir:2: PRESSURE: is not a [UNITS] quantity"),
        "{error}"
    );
}

#[test]
fn all_problems_are_reported_together_in_line_order() {
    let text = "[UNITS]\nLENGTH = 'inch'\n[MODEL]\nFITTYP = 5\n[DIMENSION]\nWIDTH =\nWIDTH = 0.2\n";
    let lines = messages(&PropertyFile::parse(text, "many.tir").unwrap_err());
    let places: Vec<&str> = lines
        .iter()
        .map(|l| l.split(' ').next().unwrap_or(""))
        .collect();
    assert_eq!(
        places,
        ["many.tir:2:", "many.tir:4:", "many.tir:6:", "many.tir:7:"],
        "{lines:#?}"
    );
}

// ---------------------------------------------------------------- real files in ../shared

fn shared_file(relative: &str) -> Option<Result<PropertyFile, TirError>> {
    let path = common::shared(&format!("reference/tyre/{relative}"))?;
    Some(PropertyFile::read(&path))
}

fn shared_ok(relative: &str) -> Option<PropertyFile> {
    shared_file(relative)
        .map(|result| result.unwrap_or_else(|e| panic!("{relative} should read:\n{e}")))
}

#[test]
fn shared_mf61_reference_file() {
    let Some(file) = shared_ok("MagicFormula61_Parameters.tir") else {
        return;
    };
    assert_eq!(file.format(), Format::Mf61);
    assert_eq!(file.line_of("FITTYP"), Some(14));
    assert_eq!(file.number("FNOMIN"), Some(6752.0));
    assert_eq!(file.number("UNLOADED_RADIUS"), Some(0.3943));
    assert_eq!(file.number("NOMPRES"), Some(260_000.0));
    assert_eq!(file.number("LONGITUDINAL_STIFFNESS"), Some(391219.8116));
    assert_eq!(file.number("PCY1"), Some(1.4759));
    assert_eq!(file.number("QSY4"), Some(4e-5));
    assert_eq!(file.number("GRAVITY"), Some(-9.81));
    assert_eq!(file.number("MASS"), Some(17.451));
    assert_eq!(file.unit("MASS"), Some("kg"));
    assert_eq!(file.text("TYRESIDE"), Some("RIGHT"));
    assert_eq!(file.number("QDRP1"), Some(1.0));
}

#[test]
fn shared_mf52_file() {
    let Some(file) = shared_ok("more/mfeval_MagicFormula52_Parameters.tir") else {
        return;
    };
    assert_eq!(file.format(), Format::Mf52);
    assert_eq!(file.number("FITTYP"), Some(6.0));
    assert_eq!(file.number("FNOMIN"), Some(9416.6));
    assert_eq!(file.number("PHX1"), Some(8.731e-5));
    let shape = file.table("SHAPE").expect("[SHAPE]");
    assert_eq!(shape.rows.len(), 4);
    assert_eq!(shape.rows[3], [0.9, 1.0]);
}

#[test]
fn shared_mf62_file() {
    let Some(file) = shared_ok("more/mfeval_MagicFormula62_Parameters.tir") else {
        return;
    };
    assert_eq!(file.format(), Format::Mf62);
    assert_eq!(file.number("FNOMIN"), Some(6752.0));
    assert!(file.number("Q_FCY2").is_some());
    assert!(file.number("ENV_C1").is_some());
}

#[test]
fn shared_fsae_defaults_file() {
    let Some(file) = shared_ok("more/mfeval_FSAE_Defaults.tir") else {
        return;
    };
    assert_eq!(file.format(), Format::Mf61);
    assert_eq!(file.number("UNLOADED_RADIUS"), Some(0.26));
    assert_eq!(file.number("WIDTH"), Some(0.1905));
    assert_eq!(file.number("FNOMIN"), Some(1000.0));
    assert_eq!(file.number("PDY1"), Some(3.0));
    assert_eq!(file.text("TYRESIDE"), Some("Left"));
}

#[test]
fn shared_chrono_pac2002_file() {
    let Some(file) = shared_ok("more/chrono_mf_185_80R14_PAC2002.tir") else {
        return;
    };
    assert_eq!(file.format(), Format::Pac2002);
    assert_eq!(file.text("PROPERTY_FILE_FORMAT"), Some("PAC2002"));
    assert_eq!(file.number("FITTYP"), None);
    assert_eq!(file.number("FNOMIN"), Some(3800.0));
    assert_eq!(file.number("VERTICAL_STIFFNESS"), Some(1.75e5));
    assert_eq!(file.number("PDX3"), Some(9.9376e-6));
    assert_eq!(file.number("QTZ1"), Some(0.2));
    assert_eq!(file.number("MBELT"), Some(3.5));
    assert_eq!(file.text("CONTACT_MODEL"), None, "commented out with !");
    assert_eq!(file.table("SHAPE").map(|t| t.rows.len()), Some(4));
}

#[test]
fn shared_teasit_obfuscated_file_lists_every_empty_value() {
    let Some(result) = shared_file("more/teasit_obfuscated_MF61_FS.tir") else {
        return;
    };
    let Err(error) = result else {
        panic!("the obfuscated file has empty values")
    };
    let lines = messages(&error);
    assert_eq!(lines.len(), 53, "{lines:#?}");
    assert!(
        lines.iter().all(|line| line.ends_with(": has no value")),
        "{lines:#?}"
    );
    assert_eq!(
        lines[0],
        "teasit_obfuscated_MF61_FS.tir:18: ROAD_INCREMENT: has no value"
    );
    assert!(lines.contains(&"teasit_obfuscated_MF61_FS.tir:23: WIDTH: has no value".to_string()));
    assert!(
        lines.contains(&"teasit_obfuscated_MF61_FS.tir:29: INFLPRES: has no value".to_string())
    );
    assert!(lines.contains(&"teasit_obfuscated_MF61_FS.tir:112: FZMIN: has no value".to_string()));
}

// ---------------------------------------------------------------- properties

/// Lines that look like `.tir` content, to reach deeper than random text does.
fn tir_like_line() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("[UNITS]".to_string()),
        Just("[MODEL]".to_string()),
        Just("[SHAPE]".to_string()),
        Just("{radial width}".to_string()),
        Just("FITTYP = 61".to_string()),
        Just("PROPERTY_FILE_FORMAT = 'PAC2002'".to_string()),
        Just("LENGTH = 'mm'".to_string()),
        Just("FORCE = 'kN'".to_string()),
        Just("ANGLE = 'deg'".to_string()),
        "[A-Z_]{1,12} *= *[-+0-9.eE]{0,12}",
        "[A-Z_]{1,12} *= *'[^'\n\r]{0,10}'? *[$!]?.{0,5}",
        "[-+0-9.eE ]{1,20}",
        "[\\[\\]{}'$!= a-zA-Z0-9_.\t-]{0,30}",
        "\\PC{0,30}",
    ]
}

proptest! {
    #[test]
    fn random_text_never_panics(text in "\\PC{0,400}") {
        let _ = PropertyFile::parse(&text, "random.tir");
    }

    #[test]
    fn tir_like_text_never_panics(lines in prop::collection::vec(tir_like_line(), 0..40), crlf: bool) {
        let text = lines.join(if crlf { "\r\n" } else { "\n" });
        match PropertyFile::parse(&text, "like.tir") {
            Ok(file) => {
                for key in file.keys() {
                    prop_assert!(file.value(key).is_some());
                    prop_assert!(file.number(key).is_none_or(f64::is_finite));
                }
            }
            Err(error) => {
                prop_assert!(!error.problems().is_empty());
                for line in error.to_string().lines() {
                    prop_assert!(line.starts_with("like.tir"), "{}", line);
                }
            }
        }
    }

    #[test]
    fn written_numbers_read_back_exactly(
        values in prop::collection::btree_map("[A-Z][A-Z0-9_]{0,10}", -1e12f64..1e12, 1..20),
    ) {
        let mut text = String::from("[MODEL]\nFITTYP = 62\n[LATERAL_COEFFICIENTS]\n");
        let values: Vec<(String, f64)> = values.into_iter().filter(|(key, _)| key != "FITTYP").collect();
        for (key, value) in &values {
            text.push_str(&format!("{key} = {value} $ comment\n"));
        }
        let file = PropertyFile::parse(&text, "round.tir").map_err(|e| TestCaseError::fail(e.to_string()))?;
        for (key, value) in &values {
            prop_assert_eq!(file.number(&key.to_lowercase()), Some(*value));
        }
    }
}
