//! One stage's cache: the last inputs and output of an analysis, and a key that compares an
//! earlier stage's output by identity.

use std::sync::Arc;

/// Remembers the last inputs and output of one analysis.
#[derive(Debug)]
pub struct Cached<I, O> {
    last: Option<(I, Arc<O>)>,
    /// How many times the analysis actually ran.
    pub runs: u64,
}

impl<I: Clone, O> Clone for Cached<I, O> {
    fn clone(&self) -> Self {
        Cached {
            last: self.last.clone(),
            runs: self.runs,
        }
    }
}

impl<I, O> Default for Cached<I, O> {
    fn default() -> Self {
        Cached {
            last: None,
            runs: 0,
        }
    }
}

impl<I: PartialEq, O> Cached<I, O> {
    /// The output for `inputs`, running `analysis` only when they changed.
    pub fn get(&mut self, inputs: I, analysis: impl FnOnce(&I) -> O) -> Arc<O> {
        if let Some(out) = self.current(&inputs) {
            return out;
        }
        let out = analysis(&inputs);
        self.keep(inputs, out)
    }

    /// As [`Cached::get`], for an analysis that may be stopped ([`crate::stop`]): when it
    /// gives nothing, so does this, and the cache keeps what it had.
    pub fn try_get(&mut self, inputs: I, analysis: impl FnOnce(&I) -> Option<O>) -> Option<Arc<O>> {
        if let Some(out) = self.current(&inputs) {
            return Some(out);
        }
        let out = analysis(&inputs)?;
        Some(self.keep(inputs, out))
    }

    /// Keeps `out` as the output for `inputs`.
    fn keep(&mut self, inputs: I, out: O) -> Arc<O> {
        let out = Arc::new(out);
        self.runs += 1;
        self.last = Some((inputs, Arc::clone(&out)));
        out
    }

    /// The output for `inputs` when `wanted`; when not, the last output kept, whatever it
    /// was for (running `analysis` only when there is none yet): for a solve that reads
    /// other stages only ([`super::Needs`]).
    pub fn get_if(&mut self, wanted: bool, inputs: I, analysis: impl FnOnce(&I) -> O) -> Arc<O> {
        match self.kept() {
            Some(kept) if !wanted => kept,
            _ => self.get(inputs, analysis),
        }
    }

    /// The last output kept, whatever it was for.
    fn kept(&self) -> Option<Arc<O>> {
        self.last.as_ref().map(|(_, out)| Arc::clone(out))
    }

    /// Whether [`Cached::get_if`] would run the analysis.
    pub fn would_run(&self, wanted: bool, inputs: &I) -> bool {
        self.last.is_none() || wanted && self.current(inputs).is_none()
    }

    /// The output kept for `inputs`, when they are the last ones.
    pub fn current(&self, inputs: &I) -> Option<Arc<O>> {
        match &self.last {
            Some((last_inputs, out)) if last_inputs == inputs => Some(Arc::clone(out)),
            _ => None,
        }
    }
}

/// An earlier stage's output as a key: equal when it is the same output (the stage did not
/// re-run), so a stage that only puts others together never compares their contents.
#[derive(Debug)]
pub struct Same<T>(pub Arc<T>);

impl<T> Clone for Same<T> {
    fn clone(&self) -> Self {
        Same(Arc::clone(&self.0))
    }
}

impl<T> PartialEq for Same<T> {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}
