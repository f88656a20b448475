//! What the mirror costs per frame (`performance.now()` around the output hook), read by the
//! browser tests through `window.wasmBindings.ridelab_a11y_stats()`.

use std::cell::RefCell;

use wasm_bindgen::prelude::*;

use super::mirror::Applied;

/// Running figures over the frames since the last reset.
#[derive(Debug, Clone, Copy, Default)]
struct Stats {
    frames: u64,
    total_ms: f64,
    max_ms: f64,
    last_ms: f64,
    nodes: usize,
    changed: usize,
}

thread_local! {
    static STATS: RefCell<Stats> = RefCell::new(Stats::default());
}

/// Records one frame: `ms` spent, what the update did.
pub fn record(ms: f64, applied: Applied) {
    STATS.with(|s| {
        let mut s = s.borrow_mut();
        s.frames += 1;
        s.total_ms += ms;
        s.max_ms = s.max_ms.max(ms);
        s.last_ms = ms;
        s.nodes = applied.nodes;
        s.changed = applied.changed;
    });
}

/// The mirror's figures as JSON: `frames`, `mean_ms`, `max_ms`, `last_ms`, `nodes` (in the
/// last frame's tree), `changed` (elements created or changed in it). `reset` starts over.
#[wasm_bindgen]
pub fn ridelab_a11y_stats(reset: bool) -> String {
    STATS.with(|s| {
        let st = *s.borrow();
        if reset {
            *s.borrow_mut() = Stats::default();
        }
        let mean = if st.frames == 0 {
            0.0
        } else {
            st.total_ms / st.frames as f64
        };
        format!(
            "{{\"frames\":{},\"mean_ms\":{mean:.4},\"max_ms\":{:.4},\"last_ms\":{:.4},\"nodes\":{},\"changed\":{}}}",
            st.frames, st.max_ms, st.last_ms, st.nodes, st.changed
        )
    })
}
