//! The disk, guarded: every input file is read through [`read_input`] and every output file
//! is written through [`atomic_write`], so that no file can block, exhaust memory or lose data.
//!
//! - Only regular files are read. A FIFO would block the program forever and a device such
//!   as `/dev/urandom` would never end, so both are refused before they are opened.
//! - An input file over [`MAX_INPUT_BYTES`] is refused: a setup, a property file, a grid or a
//!   road profile is at most a few hundred kilobytes.
//! - Only regular files are replaced. A FIFO, a device, a folder or a symbolic link to nothing
//!   is never overwritten, and a read-only file is refused with [`WriteRefusal::ReadOnly`], so
//!   the caller can ask before it forces the write (the workbench does).
//! - A write goes to a new temporary file beside the target, is flushed, then renamed over it:
//!   readers see the old file or the new one, never half of either.

use std::fs::{self, File, OpenOptions};
use std::io::{self, Read, Write};
use std::path::{Path, PathBuf};

/// The largest input file read: 8 MiB.
pub const MAX_INPUT_BYTES: u64 = 8 * 1024 * 1024;

/// Reads a whole input file, refusing anything that is not a regular file of at most
/// [`MAX_INPUT_BYTES`].
pub fn read_input(path: &Path) -> io::Result<Vec<u8>> {
    let meta = fs::metadata(path)?;
    if !meta.is_file() {
        return Err(not_regular(&meta));
    }
    too_large_check(meta.len())?;
    let file = File::open(path)?;
    // The file may have been replaced or may grow between the look and the read.
    if !file.metadata()?.is_file() {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            "is not a regular file",
        ));
    }
    let mut bytes = Vec::with_capacity(usize::try_from(meta.len()).unwrap_or(0));
    file.take(MAX_INPUT_BYTES + 1).read_to_end(&mut bytes)?;
    too_large_check(bytes.len() as u64)?;
    Ok(bytes)
}

fn too_large_check(len: u64) -> io::Result<()> {
    if len > MAX_INPUT_BYTES {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            format!(
                "is larger than {} MiB, the most trackside reads from one file",
                MAX_INPUT_BYTES / (1024 * 1024)
            ),
        ));
    }
    Ok(())
}

/// Why a file is not written.
#[derive(Debug, thiserror::Error)]
pub enum WriteRefusal {
    /// The target is read-only; writing it needs the user's word.
    #[error("is read-only")]
    ReadOnly,
    /// A FIFO, device, socket, folder or a symbolic link to nothing: never replaced.
    #[error("{0}")]
    NotRegular(String),
    #[error("{0}")]
    Io(#[from] io::Error),
}

impl From<WriteRefusal> for io::Error {
    fn from(refusal: WriteRefusal) -> io::Error {
        match refusal {
            WriteRefusal::Io(e) => e,
            WriteRefusal::ReadOnly => {
                io::Error::new(io::ErrorKind::PermissionDenied, refusal.to_string())
            }
            WriteRefusal::NotRegular(_) => {
                io::Error::new(io::ErrorKind::InvalidInput, refusal.to_string())
            }
        }
    }
}

/// Whether anything at all is at `path`: a file, a folder, a special file or a link,
/// including a symbolic link to nothing (which `Path::exists` calls absent).
pub fn is_taken(path: &Path) -> bool {
    fs::symlink_metadata(path).is_ok()
}

/// Where a write to `path` lands: the file a symbolic link points to, or `path` itself.
/// Refuses what must not be replaced; `allow_read_only` lets a read-only file through.
pub fn write_target(path: &Path, allow_read_only: bool) -> Result<PathBuf, WriteRefusal> {
    let link = match fs::symlink_metadata(path) {
        Ok(link) => link,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(path.to_path_buf()),
        Err(e) => return Err(e.into()),
    };
    let (target, meta) = if link.file_type().is_symlink() {
        match fs::metadata(path) {
            Ok(meta) => (fs::canonicalize(path)?, meta),
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                return Err(WriteRefusal::NotRegular(
                    "is a symbolic link to a file that does not exist; \
                     remove the link or name the file itself"
                        .into(),
                ));
            }
            Err(e) => return Err(e.into()),
        }
    } else {
        (path.to_path_buf(), link)
    };
    if !meta.is_file() {
        return Err(WriteRefusal::NotRegular(format!(
            "{}; trackside only replaces regular files",
            not_regular(&meta)
        )));
    }
    if meta.permissions().readonly() && !allow_read_only {
        return Err(WriteRefusal::ReadOnly);
    }
    Ok(target)
}

/// Writes `bytes` to `path` so that readers see either the old or the new file, never half.
/// A symbolic link is followed (the file it points to is replaced) and an existing file's
/// permissions are kept. What [`write_target`] refuses is not written; `allow_read_only`
/// replaces a read-only file (keeping it read-only).
pub fn atomic_write(path: &Path, bytes: &[u8], allow_read_only: bool) -> Result<(), WriteRefusal> {
    let path = write_target(path, allow_read_only)?;
    let temp = temp_path(&path);
    let result = (|| {
        // A new file only: a leftover temporary file (or a link planted there) is not followed.
        let mut file = OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&temp)?;
        file.write_all(bytes)?;
        if let Ok(meta) = fs::metadata(&path) {
            file.set_permissions(meta.permissions())?;
        }
        file.sync_all()?;
        drop(file);
        fs::rename(&temp, &path)?;
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            File::open(dir).and_then(|d| d.sync_all()).ok();
        }
        Ok(())
    })();
    if result.is_err() && fs::symlink_metadata(&temp).is_ok_and(|m| m.is_file()) {
        fs::remove_file(&temp).ok();
    }
    result.map_err(WriteRefusal::Io)
}

/// The temporary file a save writes before renaming it over `path`.
pub fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.trackside-{}.tmp", std::process::id()))
}

/// An error saying what kind of special file `meta` describes.
fn not_regular(meta: &fs::Metadata) -> io::Error {
    io::Error::new(
        io::ErrorKind::InvalidInput,
        format!("is {}, not a regular file", kind_of(meta)),
    )
}

#[cfg(unix)]
fn kind_of(meta: &fs::Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let t = meta.file_type();
    if t.is_dir() {
        "a folder"
    } else if t.is_fifo() {
        "a named pipe (FIFO)"
    } else if t.is_char_device() || t.is_block_device() {
        "a device"
    } else if t.is_socket() {
        "a socket"
    } else {
        "a special file"
    }
}

#[cfg(not(unix))]
fn kind_of(meta: &fs::Metadata) -> &'static str {
    if meta.is_dir() {
        "a folder"
    } else {
        "a special file"
    }
}

/// Reads an input file as UTF-8 text (see [`read_input`]); invalid UTF-8 is an error that
/// names the line and the byte within it (both from 1).
pub fn read_text(path: &Path) -> io::Result<String> {
    String::from_utf8(read_input(path)?).map_err(|e| {
        let bytes = e.as_bytes();
        let at = e.utf8_error().valid_up_to();
        let line_start = bytes[..at]
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |i| i + 1);
        let line = bytes[..at].iter().filter(|&&b| b == b'\n').count() + 1;
        io::Error::new(
            io::ErrorKind::InvalidData,
            format!(
                "is not UTF-8 text: line {line}, byte {} is 0x{:02x}",
                at - line_start + 1,
                bytes[at]
            ),
        )
    })
}
