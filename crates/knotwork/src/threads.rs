//! The thread pool that parallel kernels run on.
//!
//! With the `parallel` feature (on by default): rayon's global pool (one thread per
//! core). `set_num_threads(n)` or the environment variable `KNOTWORK_NUM_THREADS` (read
//! once, at first use) limits it: the kernels then run inside a dedicated pool of `n`
//! threads. Without the feature rayon is not a dependency and everything runs on the
//! calling thread, in the same chunks, so to the same bits.

#[cfg(feature = "parallel")]
mod pool {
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

    pub fn set_num_threads(n: usize) {
        let pool = if n == 0 { None } else { build(n) };
        // A poisoned lock only means a panic elsewhere while it was held; the slot
        // itself is always a valid value, so take it over.
        let mut slot = pool_slot().write().unwrap_or_else(|e| e.into_inner());
        *slot = pool;
    }

    pub fn num_threads() -> usize {
        let slot = pool_slot().read().unwrap_or_else(|e| e.into_inner());
        match slot.as_ref() {
            Some(pool) => pool.current_num_threads(),
            None => rayon::current_num_threads(),
        }
    }

    pub fn install<R: Send>(f: impl FnOnce() -> R + Send) -> R {
        let pool = pool_slot()
            .read()
            .unwrap_or_else(|e| e.into_inner())
            .clone();
        match pool {
            Some(pool) => pool.install(f),
            None => f(),
        }
    }
}

/// Limits the parallel kernels to `n` threads (`0`: back to one per core). Without the
/// `parallel` feature there is one thread and this does nothing.
pub fn set_num_threads(n: usize) {
    #[cfg(feature = "parallel")]
    pool::set_num_threads(n);
    #[cfg(not(feature = "parallel"))]
    let _ = n;
}

/// The number of threads the parallel kernels use (1 without the `parallel` feature).
pub fn num_threads() -> usize {
    #[cfg(feature = "parallel")]
    return pool::num_threads();
    #[cfg(not(feature = "parallel"))]
    1
}

/// Runs `work` on matching chunks of `chunk` parameters and `chunk * width` outputs, on
/// the configured threads (in order on the calling thread without the `parallel`
/// feature). The chunks are the same either way, so the results are too. A parameter
/// is any item (a `u`, a surface's `[u, v]` pair).
pub(crate) fn for_each_chunk<T: Sync>(
    us: &[T],
    out: &mut [f64],
    chunk: usize,
    width: usize,
    work: &(impl Fn(&[T], &mut [f64]) + Sync),
) {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        pool::install(|| {
            us.par_chunks(chunk)
                .zip(out.par_chunks_mut(chunk * width))
                .for_each(|(u, o)| work(u, o))
        });
    }
    #[cfg(not(feature = "parallel"))]
    for (u, o) in us.chunks(chunk).zip(out.chunks_mut(chunk * width)) {
        work(u, o);
    }
}
