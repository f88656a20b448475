//! `ridelab simulate` streams its rows: the heap it uses does not grow with the run's length.
//! A counting allocator (this test binary's global allocator) records the peak of live bytes
//! while the command line runs 10⁴ and then 10⁵ steps into a file; the peaks must agree to a
//! few kilobytes (a stored run would differ by 90 000 rows × 336 bytes = 30 MB). Sizes, not
//! timings. One test in this binary, so nothing else allocates meanwhile.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is forwarded to the system allocator unchanged; only counters are kept.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: forwarded as is.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let live = LIVE.fetch_add(layout.size(), Ordering::SeqCst) + layout.size();
            PEAK.fetch_max(live, Ordering::SeqCst);
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded as is.
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::SeqCst);
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Peak live heap bytes above the live bytes at the start, while `ridelab simulate` runs
/// `duration` s at dt = 1 ms into `out`.
fn peak_of_simulate(duration: &str, out: &std::path::Path) -> usize {
    let args = [
        "ridelab",
        "simulate",
        "--dt",
        "1e-3",
        "--duration",
        duration,
        "--out",
        out.to_str().unwrap(),
    ];
    let base = LIVE.load(Ordering::SeqCst);
    PEAK.store(base, Ordering::SeqCst);
    ridelab::cli::run(args, &mut std::io::sink()).unwrap();
    PEAK.load(Ordering::SeqCst) - base
}

#[test]
fn simulate_memory_does_not_grow_with_the_run() {
    let out = std::env::temp_dir().join(format!("ridelab-stream-{}.csv", std::process::id()));
    let short = peak_of_simulate("10", &out);
    let rows_short = std::fs::read_to_string(&out).unwrap().lines().count();
    let long = peak_of_simulate("100", &out);
    let rows_long = std::fs::read_to_string(&out).unwrap().lines().count();
    let _ = std::fs::remove_file(&out);
    assert_eq!(
        (rows_short, rows_long),
        (10_002, 100_002),
        "header and rows"
    );
    eprintln!("peak heap: {short} bytes at 10^4 steps, {long} bytes at 10^5 steps");
    assert!(
        long <= short + 16 * 1024,
        "the heap grew with the run: {short} → {long} bytes"
    );
    // And a stored run of the same length would have needed 30 MB more.
    assert!(long < 1 << 20, "{long} bytes");
}
