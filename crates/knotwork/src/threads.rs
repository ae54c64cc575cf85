//! The thread pool that parallel kernels run on.
//!
//! By default rayon's global pool (one thread per core). `set_num_threads(n)` or the
//! environment variable `KNOTWORK_NUM_THREADS` (read once, at first use) limits it:
//! the kernels then run inside a dedicated pool of `n` threads.

use std::sync::{Arc, OnceLock, RwLock};

fn pool_slot() -> &'static RwLock<Option<Arc<rayon::ThreadPool>>> {
    static SLOT: OnceLock<RwLock<Option<Arc<rayon::ThreadPool>>>> = OnceLock::new();
    SLOT.get_or_init(|| {
        let n = std::env::var("KNOTWORK_NUM_THREADS")
            .ok()
            .and_then(|v| v.trim().parse::<usize>().ok())
            .filter(|&n| n > 0);
        RwLock::new(n.and_then(build))
    })
}

fn build(n: usize) -> Option<Arc<rayon::ThreadPool>> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .ok()
        .map(Arc::new)
}

/// Limits the parallel kernels to `n` threads (`0`: back to one per core).
pub fn set_num_threads(n: usize) {
    let pool = if n == 0 { None } else { build(n) };
    // A poisoned lock only means a panic elsewhere while it was held; the slot itself
    // is always a valid value, so take it over.
    let mut slot = pool_slot().write().unwrap_or_else(|e| e.into_inner());
    *slot = pool;
}

/// The number of threads the parallel kernels use.
pub fn num_threads() -> usize {
    let slot = pool_slot().read().unwrap_or_else(|e| e.into_inner());
    match slot.as_ref() {
        Some(pool) => pool.current_num_threads(),
        None => rayon::current_num_threads(),
    }
}

/// Runs `f` on the configured pool.
pub(crate) fn install<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    let pool = pool_slot()
        .read()
        .unwrap_or_else(|e| e.into_inner())
        .clone();
    match pool {
        Some(pool) => pool.install(f),
        None => f(),
    }
}
