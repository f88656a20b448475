//! `map` over indices on every core natively (scoped threads, round-robin), in order on wasm32.

/// `(0..n).map(f)`, with the indices dealt round-robin to the available cores; results come
/// back in index order. An index whose worker panicked gives `None`. On wasm32 (no threads)
/// it runs in order on the calling thread.
pub fn map<T, F>(n: usize, f: F) -> Vec<Option<T>>
where
    T: Send,
    F: Fn(usize) -> T + Sync,
{
    #[cfg(not(target_arch = "wasm32"))]
    {
        let threads = std::thread::available_parallelism()
            .map_or(1, |t| t.get())
            .clamp(1, n.max(1));
        if threads > 1 {
            let mut out: Vec<Option<T>> = (0..n).map(|_| None).collect();
            let f = &f;
            std::thread::scope(|scope| {
                let handles: Vec<_> = (0..threads)
                    .map(|w| {
                        scope.spawn(move || {
                            (w..n)
                                .step_by(threads)
                                .map(|i| (i, f(i)))
                                .collect::<Vec<_>>()
                        })
                    })
                    .collect();
                for h in handles {
                    // A worker that panicked leaves its slots `None`.
                    for (i, r) in h.join().unwrap_or_default() {
                        out[i] = Some(r);
                    }
                }
            });
            return out;
        }
    }
    (0..n).map(|i| Some(f(i))).collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn results_come_back_in_order() {
        let v = super::map(37, |i| i * i);
        assert_eq!(v, (0..37).map(|i| Some(i * i)).collect::<Vec<_>>());
        assert!(super::map(0, |i| i).is_empty());
    }
}
