//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// The project's root folder.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A setup in `setups/`.
pub fn setup_path(name: &str) -> PathBuf {
    root().join("setups").join(name)
}

/// Copies a file into a fresh temporary folder and returns both.
pub fn copy_to_temp(source: &Path) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("temporary folder");
    let target = dir.path().join(source.file_name().expect("file name"));
    std::fs::copy(source, &target).expect("copy");
    (dir, target)
}
