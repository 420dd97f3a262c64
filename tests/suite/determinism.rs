//! `report` and `export` repeat byte for byte: the solve has no clock, no random numbers and no
//! order that depends on threads. Runs the real binary on every shipped setup and the built-in.

use crate::common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use common::{stderr, trackside};

/// Every shipped setup (`setups/*.toml`) as a path relative to the root, and `None` for the
/// built-in default.
fn setups() -> Vec<Option<String>> {
    let mut files: Vec<String> = std::fs::read_dir(common::root().join("setups"))
        .expect("setups/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| format!("setups/{}", p.file_name().unwrap().to_string_lossy()))
        .collect();
    files.sort();
    assert!(files.len() >= 3, "{files:?}");
    std::iter::once(None)
        .chain(files.into_iter().map(Some))
        .collect()
}

/// `args` with the setup in front of them, when there is one.
fn with_setup<'a>(setup: &'a Option<String>, args: &[&'a str]) -> Vec<&'a str> {
    let mut all: Vec<&str> = vec![args[0]];
    all.extend(setup.as_deref());
    all.extend(&args[1..]);
    all
}

fn report_json(setup: &Option<String>) -> Vec<u8> {
    let o = trackside(&with_setup(setup, &["report", "--json"]));
    assert_eq!(o.status.code(), Some(0), "{setup:?}: {}", stderr(&o));
    o.stdout
}

/// Every file of an export folder, by name, with its bytes.
fn export(setup: &Option<String>, out: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let out_arg = out.to_str().expect("UTF-8 temporary path");
    let o = trackside(&with_setup(setup, &["export", "--out", out_arg]));
    assert_eq!(o.status.code(), Some(0), "{setup:?}: {}", stderr(&o));
    std::fs::read_dir(out)
        .expect("export folder")
        .map(|e| {
            let path = e.expect("entry").path();
            let bytes = std::fs::read(&path).expect("exported file");
            (PathBuf::from(path.file_name().unwrap()), bytes)
        })
        .collect()
}

#[test]
fn two_json_reports_of_every_shipped_setup_are_byte_identical() {
    for setup in setups() {
        let first = report_json(&setup);
        let second = report_json(&setup);
        assert!(!first.is_empty(), "{setup:?}");
        assert!(first == second, "{setup:?}: two reports differ");
    }
}

#[test]
fn two_exports_of_every_shipped_setup_are_identical() {
    for setup in setups() {
        let dir = tempfile::tempdir().expect("temporary folder");
        let first = export(&setup, &dir.path().join("first"));
        let second = export(&setup, &dir.path().join("second"));
        assert!(
            first.contains_key(Path::new("tyre_comparison.csv")),
            "{setup:?}"
        );
        let names = |m: &BTreeMap<PathBuf, Vec<u8>>| m.keys().cloned().collect::<Vec<_>>();
        assert_eq!(names(&first), names(&second), "{setup:?}");
        for (name, bytes) in &first {
            assert!(
                *bytes == second[name],
                "{setup:?}: {} differs between two exports",
                name.display()
            );
        }
    }
}
