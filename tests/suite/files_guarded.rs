//! Files that must not block, exhaust memory or be lost: only regular files are read or
//! replaced, input files have a size limit, and read-only targets are refused or asked about.
#![cfg(unix)]

use crate::common;

use std::os::unix::fs::PermissionsExt;
use std::path::Path;
use std::process::Command;

use common::{stderr, trackside};
use trackside::file_io::MAX_INPUT_BYTES;
use trackside::setup::{self, SaveError};

fn mkfifo(path: &Path) {
    let status = Command::new("mkfifo").arg(path).status().unwrap();
    assert!(status.success());
}

fn is_fifo(path: &Path) -> bool {
    use std::os::unix::fs::FileTypeExt;
    std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_fifo())
}

fn read_only(path: &Path) {
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o444)).unwrap();
}

#[test]
fn a_fifo_as_the_setup_is_refused_without_blocking() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("setup.toml");
    mkfifo(&fifo);
    let o = trackside(&["check", fifo.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("is a named pipe (FIFO), not a regular file"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_device_as_the_setup_is_refused() {
    let o = trackside(&["check", "/dev/urandom"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("is a device"), "{}", stderr(&o));
}

#[test]
fn an_oversized_setup_is_refused_with_the_limit() {
    let dir = tempfile::tempdir().unwrap();
    let big = dir.path().join("big.toml");
    let comment_line = format!("# {}\n", "x".repeat(1000));
    let lines = (MAX_INPUT_BYTES as usize) / comment_line.len() + 2;
    std::fs::write(&big, comment_line.repeat(lines)).unwrap();
    let o = trackside(&["check", big.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("is larger than 8 MiB"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_setup_that_is_not_utf8_is_refused_with_its_line_and_byte() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("latin1.toml");
    std::fs::write(&path, b"[meta]\nname = \"Caf\xe9\"\n").unwrap();
    let o = trackside(&["check", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("is not UTF-8 text: line 2, byte 12 is 0xe9"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn new_with_force_does_not_replace_a_fifo() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("car.toml");
    mkfifo(&fifo);
    let o = trackside(&["new", fifo.to_str().unwrap(), "--force"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("trackside only replaces regular files"),
        "{}",
        stderr(&o)
    );
    assert!(is_fifo(&fifo));
}

#[test]
fn new_without_force_does_not_replace_a_dangling_symlink() {
    let dir = tempfile::tempdir().unwrap();
    let link = dir.path().join("car.toml");
    std::os::unix::fs::symlink(dir.path().join("nowhere.toml"), &link).unwrap();
    let o = trackside(&["new", link.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("exists"), "{}", stderr(&o));
    assert!(std::fs::symlink_metadata(&link).unwrap().is_symlink());
    // With --force it is still refused: the link leads nowhere a file could be kept.
    let o = trackside(&["new", link.to_str().unwrap(), "--force"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(!dir.path().join("nowhere.toml").exists());
}

#[test]
fn tyre_eval_does_not_replace_a_fifo_or_a_read_only_file() {
    let dir = tempfile::tempdir().unwrap();
    let grid = dir.path().join("grid.csv");
    std::fs::write(
        &grid,
        "Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps\n700,0,0.05,0,15\n",
    )
    .unwrap();
    let fifo = dir.path().join("out-fifo.csv");
    mkfifo(&fifo);
    let locked = dir.path().join("out-locked.csv");
    std::fs::write(&locked, "keep me\n").unwrap();
    read_only(&locked);
    for (out, why) in [(&fifo, "regular files"), (&locked, "is read-only")] {
        let o = trackside(&[
            "tyre",
            "eval",
            "--grid",
            grid.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(1), "{}", out.display());
        assert!(stderr(&o).contains(why), "{}", stderr(&o));
    }
    assert!(is_fifo(&fifo));
    assert_eq!(std::fs::read_to_string(&locked).unwrap(), "keep me\n");
}

#[test]
fn saving_a_read_only_setup_asks_first_and_keeps_it_read_only() {
    let (_dir, path) = common::copy_to_temp(&common::setup_path("fs-ev.toml"));
    read_only(&path);
    let original = std::fs::read_to_string(&path).unwrap();
    let mut file = setup::load(&path, &[]).unwrap();
    let mut edited = file.setup.clone();
    edited.vehicle.mass_kg = 300.0;
    let err = file.save(&edited, false).unwrap_err();
    assert!(matches!(err, SaveError::ReadOnly(_)), "{err}");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), original);
    // The user's yes.
    file.save(&edited, true).unwrap();
    assert_eq!(
        setup::load(&path, &[]).unwrap().setup.vehicle.mass_kg,
        300.0
    );
    assert!(std::fs::metadata(&path).unwrap().permissions().readonly());
}

#[test]
fn export_does_not_replace_a_read_only_csv() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("csv");
    std::fs::create_dir(&out).unwrap();
    let locked = out.join("setup_derived.csv");
    std::fs::write(&locked, "mine\n").unwrap();
    read_only(&locked);
    let o = trackside(&["export", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("is read-only"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&locked).unwrap(), "mine\n");
}
