//! Saving keeps the user's comments and key order, is atomic, and does not overwrite a
//! file that someone else changed.

mod common;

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
    assert!(!saved.contains("power_cap_kw"));
    assert!(saved.contains("wheel_rate_n_per_m = 42000"));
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
