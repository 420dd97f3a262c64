//! Telling a long computation that its answer is no longer wanted: the workbench's worker
//! asks "has a newer edit come?" between the re-solves of a study, so that an edit made
//! while the events sensitivity or the acceleration studies run does not wait for them.
//!
//! A stop is a question that, once it answers yes, keeps answering yes (a newer request
//! stays newer). A computation that checked it and was told to stop may skip work and give
//! a partial answer inside, so it asks once more at its end and, on yes, gives nothing: a
//! cut-short answer never reaches a cache, a table or a screen.

/// Whether to stop now.
pub type Stop<'a> = &'a (dyn Fn() -> bool + Sync);

/// The stop of a computation that always runs to its end (`report`, `export`, sweeps).
pub fn never() -> bool {
    false
}
