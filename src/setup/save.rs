//! Saving: only changed keys are rewritten, comments stay, and the file is replaced
//! atomically (write beside, flush, rename) so an interrupted save leaves the old file whole.

use std::fs::{self, File};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use super::load::SetupFile;
use super::model::Setup;
use super::write::write_setup;

#[derive(Debug, thiserror::Error)]
pub enum SaveError {
    #[error("{0} changed on disk since it was loaded; save again to overwrite it")]
    ChangedOnDisk(String),
    #[error("{0} exists; save again to overwrite it")]
    Exists(String),
    #[error("the built-in setup has no file; save it under a name")]
    NoPath,
    #[error("cannot save {path}: {source}")]
    Io { path: String, source: io::Error },
}

impl SetupFile {
    /// Saves to the file it came from. Refuses, unless `force`, when the file on disk is no
    /// longer what was loaded or last saved.
    pub fn save(&mut self, setup: &Setup, force: bool) -> Result<(), SaveError> {
        let path = self.path.clone().ok_or(SaveError::NoPath)?;
        if !force {
            let on_disk = fs::read_to_string(&path).ok();
            if on_disk != self.disk_text {
                return Err(SaveError::ChangedOnDisk(path.display().to_string()));
            }
        }
        self.write_to(&path, setup)
    }

    /// Saves under a new name; refuses, unless `force`, to replace an existing file.
    pub fn save_as(&mut self, path: &Path, setup: &Setup, force: bool) -> Result<(), SaveError> {
        if !force && path.exists() {
            return Err(SaveError::Exists(path.display().to_string()));
        }
        self.write_to(path, setup)?;
        self.path = Some(path.to_path_buf());
        Ok(())
    }

    fn write_to(&mut self, path: &Path, setup: &Setup) -> Result<(), SaveError> {
        let mut doc = self.doc.clone();
        write_setup(&mut doc, &self.setup, setup);
        let text = doc.to_string();
        atomic_write(path, text.as_bytes()).map_err(|source| SaveError::Io {
            path: path.display().to_string(),
            source,
        })?;
        self.doc = doc;
        self.setup = setup.clone();
        self.disk_text = Some(text);
        Ok(())
    }
}

/// The temporary file a save writes before renaming it over `path`.
pub fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.trackside-{}.tmp", std::process::id()))
}

/// Writes `bytes` to `path` so that readers see either the old or the new file, never half.
/// A symbolic link is followed (the file it points to is replaced) and an existing file's
/// permissions are kept.
pub fn atomic_write(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let resolved = fs::canonicalize(path).ok();
    let path = resolved.as_deref().unwrap_or(path);
    let temp = temp_path(path);
    let result = (|| {
        let mut file = File::create(&temp)?;
        file.write_all(bytes)?;
        if let Ok(meta) = fs::metadata(path) {
            file.set_permissions(meta.permissions())?;
        }
        file.sync_all()?;
        drop(file);
        fs::rename(&temp, path)?;
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            File::open(dir).and_then(|d| d.sync_all()).ok();
        }
        Ok(())
    })();
    if result.is_err() && temp.is_file() {
        fs::remove_file(&temp).ok();
    }
    result
}
