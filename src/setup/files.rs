//! Reads the files a setup names (tyre property files, the road profile) and attaches them
//! to it, so the analyses never touch the disk. Each file is read once and kept in a
//! [`Resources`] cache (keyed by path, modification time and length), so re-attaching on an
//! edit reads nothing unless the file changed.
//!
//! A path is read relative to the setup's folder. When that file does not exist and the path
//! points into `assets/tyres/` or `assets/roads/` at a file trackside ships, the built-in copy
//! is used, so the built-in setup and setups made by `trackside new` work wherever they are.

use std::path::Path;
use std::sync::Arc;

use super::Setup;
use crate::resources::Resources;
use crate::ride::road::{Profile, read_profile};
use crate::tyre::mf::MagicFormula;
use crate::tyre::tir::PropertyFile;

/// Every property file and road profile the process has read, shared by all setups.
static PROPERTY_FILES: Resources<MagicFormula> = Resources::new();
static ROAD_PROFILES: Resources<Profile> = Resources::new();

/// Reads `tyres.front.tir`, `tyres.rear.tir` and `ride.road_profile` into the setup; returns
/// (key, problem) for each file that is missing or broken (and leaves it unattached).
pub fn attach(setup: &mut Setup, base_dir: &Path) -> Vec<(String, String)> {
    let mut problems = Vec::new();
    let ride = &mut setup.ride;
    ride.profile = match ride.road_profile.as_deref().map(|p| {
        ROAD_PROFILES.get(&base_dir.join(p), || {
            read_profile(p, base_dir).map(Arc::new)
        })
    }) {
        None => None,
        Some(Ok(profile)) => Some(profile),
        Some(Err(problem)) => {
            problems.push(("ride.road_profile".to_string(), problem));
            None
        }
    };
    for (axle, tyre) in [
        ("front", &mut setup.tyres.front),
        ("rear", &mut setup.tyres.rear),
    ] {
        let cached = |p: &str| PROPERTY_FILES.get(&base_dir.join(p), || read(p, base_dir));
        tyre.property = match tyre.tir.as_deref().map(cached) {
            None => None,
            Some(Ok(mf)) => Some(mf),
            Some(Err(problem)) => {
                problems.push((format!("tyres.{axle}.tir"), problem));
                None
            }
        };
    }
    problems
}

/// One property file as a Magic Formula tyre.
pub fn read(path: &str, base_dir: &Path) -> Result<Arc<MagicFormula>, String> {
    let full = base_dir.join(path);
    let file = if crate::file_io::is_taken(&full) {
        PropertyFile::read(&full)
    } else if let Some(text) = crate::assets::tyre_file(path) {
        PropertyFile::parse(text, &format!("(built-in) {path}"))
    } else {
        return Err(format!(
            "file \"{path}\" not found (looked in {})",
            full.display()
        ));
    };
    let file = file.map_err(|e| e.to_string())?;
    MagicFormula::from_file(&file)
        .map(Arc::new)
        .map_err(|e| e.to_string())
}
