//! Property files are read once and shared: attaching a setup's files again (as every edit in
//! the workbench does) reads nothing, and a file changed on disk is read again.

use crate::common;

use std::sync::Arc;

use trackside::setup::{self, files};

#[test]
fn a_property_file_is_read_once_and_again_only_when_it_changes() {
    let source = common::root().join("assets/tyres/fs-slick-16x7.5-10.tir");
    let (dir, tir) = common::copy_to_temp(&source);
    let mut setup = setup::builtin(&[]).unwrap().setup;
    setup.tyres.front.tir = Some(tir.to_str().unwrap().to_string());
    let attach = |setup: &mut setup::Setup| {
        assert!(files::attach(setup, dir.path()).is_empty());
        Arc::clone(setup.tyres.front.property.as_ref().unwrap())
    };
    let first = attach(&mut setup);
    let again = attach(&mut setup);
    assert!(Arc::ptr_eq(&first, &again), "read again though unchanged");
    // The same file with one more comment line: another length, so it is read anew.
    let mut text = std::fs::read_to_string(&tir).unwrap();
    text.push_str("$ changed on disk\n");
    std::fs::write(&tir, text).unwrap();
    let changed = attach(&mut setup);
    assert!(
        !Arc::ptr_eq(&first, &changed),
        "a changed file was not read again"
    );
    assert_eq!(first.coefficients, changed.coefficients);
}

#[test]
fn a_broken_file_is_reported_on_every_attach() {
    let dir = tempfile::tempdir().unwrap();
    let tir = dir.path().join("broken.tir");
    std::fs::write(&tir, "[MODEL]\nFITTYP = x\n").unwrap();
    let mut setup = setup::builtin(&[]).unwrap().setup;
    setup.tyres.front.tir = Some(tir.to_str().unwrap().to_string());
    for _ in 0..2 {
        let problems = files::attach(&mut setup, dir.path());
        assert!(
            problems.iter().any(|(key, _)| key == "tyres.front.tir"),
            "{problems:?}"
        );
    }
}
