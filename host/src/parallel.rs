//! A fixed pool of worker threads over a slice: each worker takes the next item until none
//! is left. The sweeps and the report run whole simulations per item, so a shared counter
//! is all the scheduling they need; results come back in item order, whatever finished
//! first, which keeps every output independent of the thread count.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// `f` of every item on `jobs` threads, in item order. After the first error no further
/// item is started (those running finish); the error of the lowest failed item is returned.
///
/// # Errors
///
/// The first (by item order) error of `f`.
pub fn try_map<T, R, E>(
    items: &[T],
    jobs: usize,
    f: impl Fn(&T) -> Result<R, E> + Sync,
) -> Result<Vec<R>, E>
where
    T: Sync,
    R: Send,
    E: Send,
{
    let next = AtomicUsize::new(0);
    let slots: Mutex<Vec<Option<Result<R, E>>>> =
        Mutex::new((0..items.len()).map(|_| None).collect());
    let work = || {
        loop {
            let k = next.fetch_add(1, Ordering::Relaxed);
            let Some(item) = items.get(k) else { break };
            let r = f(item);
            if r.is_err() {
                next.store(items.len(), Ordering::Relaxed);
            }
            slots.lock().unwrap_or_else(|p| p.into_inner())[k] = Some(r);
        }
    };
    std::thread::scope(|scope| {
        let mut started = 0;
        for _ in 0..jobs.clamp(1, items.len().max(1)) {
            // NOTE: a worker needs no large stack: `plant::build` constructs each plant on
            // a thread of its own, and a step is bounded (tests/tests/stack.rs).
            let worker = std::thread::Builder::new();
            if worker.spawn_scoped(scope, work).is_ok() {
                started += 1;
            }
        }
        if started == 0 {
            work();
        }
    });
    // NOTE: items never started (after an error) are `None`; an earlier `Err` precedes them.
    slots
        .into_inner()
        .unwrap_or_else(|p| p.into_inner())
        .into_iter()
        .map_while(|r| r)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_come_in_item_order_for_any_thread_count() {
        let items: Vec<u64> = (0..50).collect();
        for jobs in [1, 2, 7, 100] {
            let r: Result<Vec<u64>, ()> = try_map(&items, jobs, |&x| Ok(x * x));
            assert_eq!(r.unwrap(), items.iter().map(|x| x * x).collect::<Vec<_>>());
        }
    }

    #[test]
    fn the_first_error_is_returned() {
        let items: Vec<u32> = (0..20).collect();
        let r = try_map(&items, 1, |&x| if x >= 5 { Err(x) } else { Ok(x) });
        assert_eq!(r, Err(5));
        let empty: Vec<u32> = Vec::new();
        assert_eq!(try_map(&empty, 4, |&x| Ok::<_, ()>(x)), Ok(vec![]));
    }
}
