//! The worker pools of the pipelines, kept between calls.
//!
//! A pool's threads carry the arithmetic mode (a thread-local, set when each thread starts)
//! and warm allocator arenas; building a pool per call would spawn and join its threads every
//! time. A call leases an idle pool of its (thread count, arithmetic mode), or builds one, and
//! hands it back when done: a pool serves one call at a time, so a call's per-thread predicate
//! counters are its own even when several threads of the process run pipelines at once (a
//! pool handed back by a call that panicked has its workers' counters cleared first). Idle
//! pools are kept until the process exits (as many per configuration as ever ran at once).

use super::ShadowError;
use crate::num::filter::{self, Arithmetic};
use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

type Key = (Option<usize>, &'static str);

static IDLE: OnceLock<Mutex<HashMap<Key, Vec<rayon::ThreadPool>>>> = OnceLock::new();

fn idle() -> std::sync::MutexGuard<'static, HashMap<Key, Vec<rayon::ThreadPool>>> {
    IDLE.get_or_init(|| Mutex::new(HashMap::new()))
        .lock()
        .unwrap_or_else(|p| p.into_inner())
}

/// A pool leased by one call; back to the idle set when dropped (also while unwinding).
pub(crate) struct Lease {
    key: Key,
    pool: Option<rayon::ThreadPool>,
}

impl std::ops::Deref for Lease {
    type Target = rayon::ThreadPool;
    fn deref(&self) -> &rayon::ThreadPool {
        self.pool.as_ref().expect("leased pool")
    }
}

impl Drop for Lease {
    fn drop(&mut self) {
        if let Some(p) = self.pool.take() {
            if std::thread::panicking() {
                // The call stopped half-way (a panic in f64 mode, caught by the pipeline):
                // a worker may hold counts it never handed over. A call that returns, with
                // `Ok` or `Err`, has harvested every unit of work it ran.
                p.broadcast(|_| {
                    filter::take();
                });
            }
            idle().entry(self.key).or_default().push(p);
        }
    }
}

/// A pool of `threads` workers (rayon's default count for `None`) in arithmetic `mode`, for
/// this call alone, its workers' predicate counters at zero.
pub(crate) fn lease(threads: Option<usize>, mode: Arithmetic) -> Result<Lease, ShadowError> {
    let key = (threads, mode.name());
    let kept = idle().get_mut(&key).and_then(Vec::pop);
    let pool = match kept {
        Some(p) => p,
        None => {
            let mut builder = rayon::ThreadPoolBuilder::new().start_handler(move |_| {
                filter::set_arithmetic(mode);
            });
            if let Some(t) = threads {
                builder = builder.num_threads(t);
            }
            builder
                .build()
                .map_err(|e| ShadowError::Inconsistent(format!("thread pool: {e}")))?
        }
    };
    Ok(Lease {
        key,
        pool: Some(pool),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::num::filter::{Pred, Stats};

    #[test]
    fn a_kept_pool_is_leased_with_its_mode_and_clear_counters() {
        // A call that stops half-way (a panic in f64 mode) leaves counts on a worker.
        let stopped = std::panic::catch_unwind(|| {
            let l = lease(Some(1), Arithmetic::Exact).unwrap();
            l.install(|| {
                filter::record(Pred::Orient2d, false);
                panic!("half-way");
            })
        });
        assert!(stopped.is_err());
        let l = lease(Some(1), Arithmetic::Exact).unwrap();
        assert_eq!(l.install(filter::take), Stats::default());
        assert_eq!(l.install(filter::arithmetic), Arithmetic::Exact);
    }

    #[test]
    fn simultaneous_calls_get_distinct_pools() {
        let a = lease(Some(1), Arithmetic::F64).unwrap();
        let b = lease(Some(1), Arithmetic::F64).unwrap();
        assert_ne!(
            a.install(|| std::thread::current().id()),
            b.install(|| std::thread::current().id())
        );
    }
}
