//! Progress and cancel of a long run (the uncertainty study, the optimisation), owned by the
//! library: the run counts its work into a [`Progress`] and stops with
//! [`Error::Cancelled`](crate::Error::Cancelled) at its next check once it is cancelled. The CLI
//! shows the count with an indicatif bar; the GUI keeps a [`Tally`] in its job and cancels it.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// What a long run reports to, from any of its threads.
pub trait Progress: Sync {
    /// The work in all, in the run's own units (model evaluations).
    fn set_length(&self, total: u64);
    /// `done` more units finished.
    fn inc(&self, done: u64);
    /// True once the run should stop.
    fn is_cancelled(&self) -> bool;
}

/// Progress counted without being shown, cancelled from any thread by [`Tally::cancel`].
#[derive(Debug, Default)]
pub struct Tally {
    done: AtomicU64,
    total: AtomicU64,
    cancelled: AtomicBool,
}

impl Tally {
    /// Units finished so far.
    pub fn done(&self) -> u64 {
        self.done.load(Ordering::Relaxed)
    }

    /// The work in all; 0 until the run has said.
    pub fn total(&self) -> u64 {
        self.total.load(Ordering::Relaxed)
    }

    pub fn cancel(&self) {
        self.cancelled.store(true, Ordering::Relaxed);
    }
}

impl Progress for Tally {
    fn set_length(&self, total: u64) {
        self.total.store(total, Ordering::Relaxed);
    }

    fn inc(&self, done: u64) {
        self.done.fetch_add(done, Ordering::Relaxed);
    }

    fn is_cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }
}
