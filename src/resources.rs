//! Property files and road profiles loaded once and shared by every solve: keyed by path and
//! the file's modification time and length, so re-attaching a setup's files on a nudge reads
//! none of them again, while a file changed on disk (a `git pull`, another editor) is read anew.

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, UNIX_EPOCH};

/// Which version of a file was loaded; `None` for a path with no file on disk (a built-in
/// copy, which never changes). The modification time is the file system's stamp of the file,
/// kept as its distance after (`Ok`) or before (`Err`) the Unix epoch and compared for
/// equality only: no clock is read and no time enters a result.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Stamp {
    modified: Result<Duration, Duration>,
    len: u64,
}

fn stamp(path: &Path) -> Option<Stamp> {
    let meta = std::fs::metadata(path).ok()?;
    let modified = meta.modified().ok()?;
    Some(Stamp {
        modified: modified
            .duration_since(UNIX_EPOCH)
            .map_err(|before| before.duration()),
        len: meta.len(),
    })
}

/// One loaded file: its path, the version read, what it was read into.
type Loaded<T> = (PathBuf, Option<Stamp>, Arc<T>);

/// Loaded resources of one kind, the newest version of each path. A file that fails to load
/// is not kept, so its problem is reported again on the next attach.
#[derive(Debug)]
pub struct Resources<T> {
    loaded: Mutex<Vec<Loaded<T>>>,
}

impl<T> Resources<T> {
    pub const fn new() -> Resources<T> {
        Resources {
            loaded: Mutex::new(Vec::new()),
        }
    }

    /// The resource at `path`: the one loaded before when the file has not changed since,
    /// else what `load` makes of it.
    pub fn get(
        &self,
        path: &Path,
        load: impl FnOnce() -> Result<Arc<T>, String>,
    ) -> Result<Arc<T>, String> {
        let on_disk = stamp(path);
        let kept = self
            .lock()
            .iter()
            .find_map(|(p, s, value)| (p == path && *s == on_disk).then(|| Arc::clone(value)));
        if let Some(value) = kept {
            return Ok(value);
        }
        let value = load()?;
        let mut loaded = self.lock();
        loaded.retain(|(p, _, _)| p != path);
        loaded.push((path.to_path_buf(), on_disk, Arc::clone(&value)));
        Ok(value)
    }

    /// A panic while the list was held leaves it whole (every change is one push or one
    /// retain), so a poisoned lock is still good.
    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<Loaded<T>>> {
        self.loaded.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

impl<T> Default for Resources<T> {
    fn default() -> Self {
        Resources::new()
    }
}
