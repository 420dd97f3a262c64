//! Stages side by side: a stage whose output is cached is read on this thread, one that has to
//! run gets a scoped thread of its own, so independent analyses run in parallel and a solve
//! that re-runs nothing starts no thread.

use std::thread::{Scope, ScopedJoinHandle};

/// A stage started by [`fork`].
pub enum Fork<'s, T> {
    Ready(T),
    Running(ScopedJoinHandle<'s, T>),
}

/// Runs `stage` on a thread of `scope` when `stale`, else here and now.
pub fn fork<'s, T: Send + 's>(
    scope: &'s Scope<'s, '_>,
    stale: bool,
    stage: impl FnOnce() -> T + Send + 's,
) -> Fork<'s, T> {
    if stale {
        Fork::Running(scope.spawn(stage))
    } else {
        Fork::Ready(stage())
    }
}

impl<T> Fork<'_, T> {
    /// The stage's output; a panic inside it is a bug, passed on rather than hidden.
    pub fn join(self) -> T {
        match self {
            Fork::Ready(out) => out,
            Fork::Running(thread) => thread
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic)),
        }
    }
}
