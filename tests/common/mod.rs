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

/// A file under `../shared`, or `None` (with the reason printed) when it is absent.
/// With TRACKSIDE_REQUIRE_SHARED=1 (as in CI) a missing file fails the test instead.
pub fn shared(relative: &str) -> Option<PathBuf> {
    let path = root().join("../shared").join(relative);
    if path.exists() {
        return Some(path);
    }
    if std::env::var("TRACKSIDE_REQUIRE_SHARED").is_ok_and(|v| v == "1") {
        panic!(
            "{} is required (TRACKSIDE_REQUIRE_SHARED=1) but missing",
            path.display()
        );
    }
    eprintln!("skipped: {} is absent", path.display());
    None
}

/// Copies a file into a fresh temporary folder and returns both.
pub fn copy_to_temp(source: &Path) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("temporary folder");
    let target = dir.path().join(source.file_name().expect("file name"));
    std::fs::copy(source, &target).expect("copy");
    (dir, target)
}
