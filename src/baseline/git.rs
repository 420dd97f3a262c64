//! A file's text as committed at a revision: `git show REV:PATH`, with PATH the file's path
//! from the repository's root, asked of git in the file's own folder (so the repository is
//! the one the file is in, wherever trackside runs).

use std::path::Path;
use std::process::{Command, Output};

use crate::file_io::MAX_INPUT_BYTES;
use crate::setup::base_dir_of;

/// A committed file: its path in the repository and its text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Committed {
    /// From the repository's root, as `git show REV:PATH` names it.
    pub repo_path: String,
    pub text: String,
}

/// `path` as committed at `rev`. Every refusal names the file and the revision: git is not
/// there, the file is in no repository, the revision is unknown, the file is not in it, or
/// its text is too large or not UTF-8.
pub fn committed(path: &Path, rev: &str) -> Result<Committed, String> {
    let shown = path.display();
    // A revision git would read as an option is none.
    if rev.is_empty() || rev.starts_with('-') {
        return Err(format!("{shown}: git:{rev}: not a revision"));
    }
    let name = path
        .file_name()
        .ok_or_else(|| format!("{shown}: not a file name, so not read from git:{rev}"))?
        .to_string_lossy();
    let dir = base_dir_of(Some(path));
    let prefix = git(&dir, &["rev-parse", "--show-prefix"])
        .map_err(|e| format!("{shown}: cannot read git:{rev}: cannot run git: {e}"))?;
    if !prefix.status.success() {
        return Err(format!(
            "{shown}: cannot read git:{rev}: the file is not in a git repository{}",
            why(&prefix.stderr)
        ));
    }
    let repo_path = format!("{}{name}", String::from_utf8_lossy(&prefix.stdout).trim());
    let commit = format!("{rev}^{{commit}}");
    let known = git(&dir, &["rev-parse", "--verify", "--quiet", &commit])
        .map_err(|e| format!("{shown}: cannot read git:{rev}: cannot run git: {e}"))?;
    if !known.status.success() {
        return Err(format!(
            "{shown}: cannot read git:{rev}: no revision `{rev}` in its repository"
        ));
    }
    let spec = format!("{rev}:{repo_path}");
    let show = git(&dir, &["show", &spec])
        .map_err(|e| format!("{shown}: cannot read git:{rev}: cannot run git: {e}"))?;
    if !show.status.success() {
        return Err(format!(
            "{shown}: cannot read git:{rev}: {repo_path} is not in revision `{rev}`"
        ));
    }
    if show.stdout.len() as u64 > MAX_INPUT_BYTES {
        return Err(format!(
            "{spec}: is larger than {} MiB, the most trackside reads from one file",
            MAX_INPUT_BYTES / (1024 * 1024)
        ));
    }
    let text = String::from_utf8(show.stdout).map_err(|_| format!("{spec}: is not UTF-8 text"))?;
    Ok(Committed { repo_path, text })
}

/// Runs git in `dir`; its output is taken whole (a setup is small).
fn git(dir: &Path, args: &[&str]) -> std::io::Result<Output> {
    Command::new("git").arg("-C").arg(dir).args(args).output()
}

/// git's first line of complaint, in parentheses, unless it only says "not a git repository"
/// again (a folder git may not read, say, it names).
fn why(stderr: &[u8]) -> String {
    let text = String::from_utf8_lossy(stderr);
    let line = text.lines().next().unwrap_or_default().trim();
    let line = line.strip_prefix("fatal: ").unwrap_or(line);
    if line.is_empty() || line.starts_with("not a git repository") {
        String::new()
    } else {
        format!(" ({line})")
    }
}
