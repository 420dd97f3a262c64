//! The workbench's `--baseline`: another setup file, or the setup file as committed at a git
//! revision (`git:REV`), loaded and checked like any setup, to compare the setup against.

pub mod git;

use std::path::Path;

use crate::setup::{self, Setup, SetupError, base_dir_of};

/// What `--baseline` names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Source<'a> {
    File(&'a Path),
    /// `git:REV`: the setup file being opened, as committed at REV.
    Git(&'a str),
}

impl<'a> Source<'a> {
    /// `git:REV` is a revision; anything else a file (`./git:x` for a file of that name).
    pub fn of(argument: &'a str) -> Source<'a> {
        match argument.strip_prefix("git:") {
            Some(rev) => Source::Git(rev),
            None => Source::File(Path::new(argument)),
        }
    }
}

/// A baseline setup, checked, with the name the workbench calls it by.
#[derive(Debug, Clone)]
pub struct Baseline {
    /// The file's path, or `git:REV`.
    pub label: String,
    pub setup: Setup,
}

/// Why a baseline could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum BaselineError {
    /// The file cannot be read or is not a valid setup: the same messages as `check`.
    #[error("{0}")]
    Setup(#[from] SetupError),
    /// Not a git revision's file (no repository, no such revision, not in it, no git).
    #[error("{0}")]
    Git(String),
}

/// Loads the baseline `source` names; `setup_path` is the file the workbench opens (`None`:
/// the built-in setup, which no revision holds).
pub fn load(source: &Source, setup_path: Option<&Path>) -> Result<Baseline, BaselineError> {
    match source {
        Source::File(path) => Ok(Baseline {
            label: path.display().to_string(),
            setup: setup::load(path, &[])?.setup,
        }),
        Source::Git(rev) => {
            let path = setup_path.ok_or_else(|| {
                BaselineError::Git(format!(
                    "--baseline git:{rev}: the built-in setup is in no git repository; \
                     open a setup file to compare it with a revision of itself"
                ))
            })?;
            let committed = git::committed(path, rev).map_err(BaselineError::Git)?;
            // Problems are placed in `REV:PATH`, as `git show` names the file.
            let name = format!("{rev}:{}", committed.repo_path);
            let text = committed
                .text
                .strip_prefix('\u{feff}')
                .unwrap_or(&committed.text);
            let (setup, _) = setup::parse(&name, text, &base_dir_of(Some(path)), &[])
                .map_err(SetupError::Invalid)?;
            Ok(Baseline {
                label: format!("git:{rev}"),
                setup,
            })
        }
    }
}
