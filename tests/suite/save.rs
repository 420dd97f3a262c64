//! Saving keeps the user's comments and key order, is atomic, and does not overwrite a
//! file that someone else changed.

use crate::common;

use trackside::file_io::temp_path;
use trackside::setup::choice::TyreModel;
use trackside::setup::{self, SaveError};

#[test]
fn save_round_trip_keeps_comments_and_changes_only_the_edited_value() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let original = std::fs::read_to_string(&path).unwrap();
    let mut file = setup::load(&path, &[]).unwrap();
    let mut edited = file.setup.clone();
    edited.vehicle.cg_height_m = 0.31;
    edited.powertrain.torque_nm = vec![84.0, 84.0, 80.0, 64.0, 50.0];
    file.save(&edited, false).unwrap();

    let saved = std::fs::read_to_string(&path).unwrap();
    let changed: Vec<(&str, &str)> = original
        .lines()
        .zip(saved.lines())
        .filter(|(a, b)| a != b)
        .collect();
    assert_eq!(original.lines().count(), saved.lines().count());
    assert_eq!(
        changed,
        vec![
            ("cg_height_m = 0.27", "cg_height_m = 0.31"),
            (
                "torque_nm = [84, 84, 78, 64, 50]",
                "torque_nm = [84, 84, 80, 64, 50]"
            ),
        ]
    );
    assert_eq!(setup::load(&path, &[]).unwrap().setup, edited);
}

#[test]
fn an_edited_value_keeps_its_trailing_comment() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let mut file = setup::load(&path, &[]).unwrap();
    let mut edited = file.setup.clone();
    edited.vehicle.mass_kg = 290.5;
    file.save(&edited, false).unwrap();
    let saved = std::fs::read_to_string(&path).unwrap();
    assert!(
        saved.contains("mass_kg = 290.5                 # car 215 kg + driver 70 kg"),
        "{saved}"
    );
}

#[test]
fn an_interrupted_save_leaves_the_old_file_intact() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let original = std::fs::read_to_string(&path).unwrap();
    let mut file = setup::load(&path, &[]).unwrap();
    // Make the write of the temporary file fail: a folder stands where it would go.
    std::fs::create_dir(temp_path(&path)).unwrap();
    let mut edited = file.setup.clone();
    edited.vehicle.mass_kg = 300.0;
    let err = file.save(&edited, false).unwrap_err();
    assert!(matches!(err, SaveError::Io { .. }), "{err}");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), original);
    // The setup in memory still knows it is unsaved.
    assert_ne!(file.setup, edited);
}

#[test]
fn a_file_changed_on_disk_is_not_overwritten_without_force() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let mut file = setup::load(&path, &[]).unwrap();
    let theirs = std::fs::read_to_string(&path)
        .unwrap()
        .replace("cg_height_m = 0.27", "cg_height_m = 0.26");
    std::fs::write(&path, &theirs).unwrap();
    let mut edited = file.setup.clone();
    edited.vehicle.mass_kg = 300.0;
    assert!(matches!(
        file.save(&edited, false),
        Err(SaveError::ChangedOnDisk(_))
    ));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), theirs);
    file.save(&edited, true).unwrap();
    assert_eq!(
        setup::load(&path, &[]).unwrap().setup.vehicle.mass_kg,
        300.0
    );
}

#[test]
fn save_as_refuses_an_existing_file_without_force() {
    let (dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let mut file = setup::load(&path, &[]).unwrap();
    let setup = file.setup.clone();
    assert!(matches!(
        file.save_as(&path, &setup, false),
        Err(SaveError::Exists(_))
    ));
    let copy = dir.path().join("copy.toml");
    file.save_as(&copy, &setup, false).unwrap();
    assert_eq!(file.path.as_deref(), Some(copy.as_path()));
    assert_eq!(
        std::fs::read_to_string(&copy).unwrap(),
        std::fs::read_to_string(&path).unwrap()
    );
}

#[test]
fn clearing_an_optional_key_removes_it_and_setting_it_adds_it() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let mut file = setup::load(&path, &[]).unwrap();
    let mut edited = file.setup.clone();
    edited.powertrain.power_cap_kw = None;
    edited.tyres.model = TyreModel::Simple;
    edited.tyres.front.tir = None;
    edited.tyres.front.property = None;
    edited.suspension.front.ride_frequency_hz = None;
    edited.suspension.front.wheel_rate_n_per_m = Some(42000.0);
    file.save(&edited, false).unwrap();
    let saved = std::fs::read_to_string(&path).unwrap();
    // The cleared key's line stays as a comment, with the user's note after it.
    assert!(
        saved.contains("# power_cap_kw = 80             # FS rules: 80 kW from the accumulator\n"),
        "{saved}"
    );
    assert!(!saved.lines().any(|l| l.starts_with("power_cap_kw")));
    assert!(saved.contains("wheel_rate_n_per_m = 42000"));
    assert_eq!(setup::load(&path, &[]).unwrap().setup, edited);
}

/// The comment lines above a cleared key stay where they were, and so does the next key's own
/// comment; a cleared key that was last in its table leaves its line before the next table.
#[test]
fn clearing_an_optional_key_keeps_the_comments_above_it() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let shipped = std::fs::read_to_string(&path).unwrap();
    let commented = shipped.replace(
        "drag_coefficient = 1.3\n",
        "# measured in the tunnel, 2026\ncentre_of_pressure_height_m = 0.25 # at 60 km/h\n\
             # the rest from CFD\ndrag_coefficient = 1.3\n",
    );
    std::fs::write(&path, &commented).unwrap();
    let mut file = setup::load(&path, &[]).unwrap();
    assert_eq!(file.setup.aero.centre_of_pressure_height_m, Some(0.25));
    let mut edited = file.setup.clone();
    edited.aero.centre_of_pressure_height_m = None;
    file.save(&edited, false).unwrap();
    let saved = std::fs::read_to_string(&path).unwrap();
    assert!(
        saved.contains(
            "downforce\n# measured in the tunnel, 2026\n\
             # centre_of_pressure_height_m = 0.25 # at 60 km/h\n\
             # the rest from CFD\ndrag_coefficient = 1.3\n"
        ),
        "{saved}"
    );
    assert_eq!(setup::load(&path, &[]).unwrap().setup, edited);
}

#[test]
fn clearing_the_last_key_of_a_table_keeps_its_line_before_the_next_table() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let shipped = std::fs::read_to_string(&path).unwrap();
    let last = "front_balance_fraction = 0.45 # front axle's share of the downforce\n";
    std::fs::write(
        &path,
        shipped.replace(
            last,
            &format!("{last}centre_of_pressure_height_m = 0.25 # CFD\n"),
        ),
    )
    .unwrap();
    let mut file = setup::load(&path, &[]).unwrap();
    let mut edited = file.setup.clone();
    edited.aero.centre_of_pressure_height_m = None;
    file.save(&edited, false).unwrap();
    let saved = std::fs::read_to_string(&path).unwrap();
    assert!(
        saved.contains(&format!(
            "{last}# centre_of_pressure_height_m = 0.25 # CFD\n\n[environment]"
        )),
        "{saved}"
    );
    assert_eq!(setup::load(&path, &[]).unwrap().setup, edited);
}

/// A typed value is saved as it was typed: `40000` stays an integer, `4.50e1` keeps its form;
/// a nudged value is written as a number again.
#[test]
fn a_typed_number_is_saved_as_written() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let mut file = setup::load(&path, &[]).unwrap();
    let mut edited = file.setup.clone();
    edited.suspension.front.ride_frequency_hz = None;
    edited.suspension.front.wheel_rate_n_per_m = Some(40000.0);
    edited.vehicle.mass_kg = 45.0 * 6.5;
    file.typed
        .insert("suspension.front.wheel_rate_n_per_m", "40000".into());
    file.typed.insert("vehicle.mass_kg", "2.925e2".into());
    file.save(&edited, false).unwrap();
    let saved = std::fs::read_to_string(&path).unwrap();
    assert!(saved.contains("wheel_rate_n_per_m = 40000\n"), "{saved}");
    assert!(saved.contains("mass_kg = 2.925e2 "), "{saved}");
    assert!(file.typed.is_empty());
    assert_eq!(setup::load(&path, &[]).unwrap().setup, edited);
}

#[test]
fn a_save_keeps_crlf_line_endings_and_a_byte_order_mark() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let original = std::fs::read_to_string(&path).unwrap();
    let windows = format!("\u{feff}{}", original.replace('\n', "\r\n"));
    std::fs::write(&path, &windows).unwrap();
    let mut file = setup::load(&path, &[]).unwrap();
    let mut edited = file.setup.clone();
    edited.vehicle.cg_height_m = 0.31;
    file.save(&edited, false).unwrap();
    let saved = std::fs::read_to_string(&path).unwrap();
    assert!(saved.starts_with('\u{feff}'));
    assert_eq!(saved.matches('\n').count(), saved.matches("\r\n").count());
    assert_eq!(
        saved,
        windows.replace("cg_height_m = 0.27", "cg_height_m = 0.31")
    );
}

#[test]
fn a_save_of_an_lf_file_without_a_mark_stays_so() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    let original = std::fs::read_to_string(&path).unwrap();
    let mut file = setup::load(&path, &[]).unwrap();
    let mut edited = file.setup.clone();
    edited.vehicle.cg_height_m = 0.31;
    file.save(&edited, false).unwrap();
    let saved = std::fs::read_to_string(&path).unwrap();
    assert!(!saved.contains('\r') && !saved.starts_with('\u{feff}'));
    assert_eq!(
        saved,
        original.replace("cg_height_m = 0.27", "cg_height_m = 0.31")
    );
}

#[test]
fn save_as_into_another_folder_rebases_relative_paths_so_the_file_passes_check() {
    let dir = tempfile::tempdir().unwrap();
    let tyres = dir.path().join("tyres");
    std::fs::create_dir(&tyres).unwrap();
    std::fs::copy(
        common::root().join("assets/tyres/fs-slick-16x7.5-10.tir"),
        tyres.join("slick.tir"),
    )
    .unwrap();
    let text = std::fs::read_to_string(common::setup_path("fs-ev.toml"))
        .unwrap()
        .replace("../assets/tyres/fs-slick-16x7.5-10.tir", "tyres/slick.tir");
    let path = dir.path().join("car.toml");
    std::fs::write(&path, text).unwrap();
    let mut file = setup::load(&path, &[]).unwrap();
    let setup = file.setup.clone();
    let deeper = dir.path().join("sub/dir");
    std::fs::create_dir_all(&deeper).unwrap();
    let copy = deeper.join("new.toml");
    file.save_as(&copy, &setup, false).unwrap();

    let saved = std::fs::read_to_string(&copy).unwrap();
    assert_eq!(
        saved.matches("tir = \"../../tyres/slick.tir\"").count(),
        2,
        "{saved}"
    );
    let reloaded = setup::load(&copy, &[]).unwrap();
    assert_eq!(
        reloaded.setup.tyres.front.tir.as_deref(),
        Some("../../tyres/slick.tir")
    );
    assert!(reloaded.setup.tyres.front.property.is_some());
    // Saving back beside the original writes the original words again.
    let mut file = reloaded;
    let setup = file.setup.clone();
    let back = dir.path().join("back.toml");
    file.save_as(&back, &setup, false).unwrap();
    assert_eq!(
        setup::load(&back, &[])
            .unwrap()
            .setup
            .tyres
            .rear
            .tir
            .as_deref(),
        Some("tyres/slick.tir")
    );
}

/// A value typed with the field's own unit, as copied from a data sheet, is taken; another
/// unit is refused with the unit the key is in.
#[test]
fn a_value_typed_with_its_unit_is_taken() {
    use trackside::setup::fields::{Value, field};
    let parse = |key: &str, text: &str| field(key).unwrap().parse(text);
    assert_eq!(parse("vehicle.mass_kg", "275 kg"), Ok(Value::Real(275.0)));
    assert_eq!(parse("vehicle.mass_kg", "275kg"), Ok(Value::Real(275.0)));
    assert_eq!(
        parse("aero.reference_area_m2", "1.1 m²"),
        Ok(Value::Real(1.1))
    );
    assert_eq!(
        parse("aero.reference_area_m2", "1.1 m2"),
        Ok(Value::Real(1.1))
    );
    let damper = "suspension.front.damper_ns_per_m";
    assert_eq!(parse(damper, "2200 N·s/m"), Ok(Value::Real(2200.0)));
    assert_eq!(parse(damper, "2200 N*s/m"), Ok(Value::Real(2200.0)));
    assert_eq!(
        parse("powertrain.torque_nm", "84, 84, 78 N·m"),
        Ok(Value::List(vec![84.0, 84.0, 78.0]))
    );
    let lb = parse("vehicle.mass_kg", "275 lb").unwrap_err();
    assert!(lb.contains("kg"), "{lb}");
    let km = parse("vehicle.wheelbase_m", "1.53 km").unwrap_err();
    assert!(km.contains("not a number"), "{km}");
    assert_eq!(
        field("vehicle.mass_kg")
            .unwrap()
            .literal("275 kg")
            .as_deref(),
        Some("275")
    );
}
