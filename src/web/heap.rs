//! The test build's heap counter, `window.ridelab.heapInUse()`: the bytes the program has
//! allocated and not yet freed (a counting wrapper around the system allocator). The wasm
//! linear memory only ever grows — its size is the allocator's high-water mark, which large
//! short-lived buffers (a screenshot's copies) and fragmentation raise without a leak — so the
//! monkey test checks this count for leaks and reports the linear memory beside it. Only in the
//! test build (cargo feature `test-locator`); the published bundle keeps the plain allocator.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use wasm_bindgen::prelude::*;

use super::handle::RideLab;

/// Bytes allocated and not yet freed.
static IN_USE: AtomicUsize = AtomicUsize::new(0);

/// The system allocator, counting what it hands out and takes back in [`IN_USE`].
struct Counting;

// SAFETY: every call is forwarded unchanged to `System`; the counter only observes sizes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract for `layout` is passed on as is.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            IN_USE.fetch_add(layout.size(), Ordering::Relaxed);
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: as for `alloc`.
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            IN_USE.fetch_add(layout.size(), Ordering::Relaxed);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` and `layout` come from this allocator, as the caller guarantees.
        unsafe { System.dealloc(ptr, layout) };
        IN_USE.fetch_sub(layout.size(), Ordering::Relaxed);
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: as for `dealloc`; on failure the old block stays allocated and counted.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            IN_USE.fetch_sub(layout.size(), Ordering::Relaxed);
            IN_USE.fetch_add(new_size, Ordering::Relaxed);
        }
        p
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

#[wasm_bindgen(js_class = RideLab)]
impl RideLab {
    /// Bytes of heap allocated and not yet freed (test build only).
    #[wasm_bindgen(js_name = heapInUse)]
    pub fn heap_in_use(&self) -> f64 {
        IN_USE.load(Ordering::Relaxed) as f64
    }
}
