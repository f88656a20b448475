//! What the mirror costs per frame (`performance.now()` around the output hook, frames without
//! a tree included: egui builds none in them, `plugin`), read by the browser tests through
//! `window.wasmBindings.ridelab_a11y_stats()`.

use std::cell::RefCell;

use wasm_bindgen::prelude::*;

use super::mirror::Applied;

/// Frames kept for the percentiles (the last ones since the reset).
const KEPT: usize = 512;

/// Running figures over the frames since the last reset.
#[derive(Debug, Clone, Default)]
struct Stats {
    /// The last [`KEPT`] frames' times (ms), oldest overwritten first.
    recent: Vec<f64>,
    frames: u64,
    /// Frames whose tree was applied (the others were held back: `plugin::INTERVAL_MS`).
    applied: u64,
    total_ms: f64,
    /// Time spent in the frames whose tree was applied.
    applied_ms: f64,
    max_ms: f64,
    last_ms: f64,
    nodes: usize,
    changed: usize,
}

thread_local! {
    static STATS: RefCell<Stats> = RefCell::new(Stats::default());
}

/// Records one frame: `ms` spent, what the update did (`None`: held back).
pub fn record(ms: f64, applied: Option<Applied>) {
    STATS.with(|s| {
        let mut s = s.borrow_mut();
        if s.recent.len() < KEPT {
            s.recent.push(ms);
        } else {
            let i = (s.frames % KEPT as u64) as usize;
            s.recent[i] = ms;
        }
        s.frames += 1;
        s.total_ms += ms;
        s.max_ms = s.max_ms.max(ms);
        s.last_ms = ms;
        if let Some(a) = applied {
            s.applied += 1;
            s.applied_ms += ms;
            s.nodes = a.nodes;
            s.changed = a.changed;
        }
    });
}

/// The `q` quantile (0 to 1) of `sorted` (nearest rank), 0 for none.
fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return 0.0;
    }
    let rank = (q * sorted.len() as f64).ceil() as usize;
    sorted[rank.clamp(1, sorted.len()) - 1]
}

/// The mirror's figures as JSON: `frames`, `applied` (frames whose tree was built and applied),
/// `mean_ms` (over all frames), `applied_mean_ms` (over the applied ones), `p50_ms`, `p90_ms`
/// (over the last 512 frames), `max_ms`, `last_ms`, `nodes` (in the last frame's tree), `changed` (elements
/// created or changed in it). `reset` starts over.
#[wasm_bindgen]
pub fn ridelab_a11y_stats(reset: bool) -> String {
    STATS.with(|s| {
        let st = if reset {
            std::mem::take(&mut *s.borrow_mut())
        } else {
            s.borrow().clone()
        };
        let mean = if st.frames == 0 {
            0.0
        } else {
            st.total_ms / st.frames as f64
        };
        let applied_mean = if st.applied == 0 {
            0.0
        } else {
            st.applied_ms / st.applied as f64
        };
        let mut sorted = st.recent.clone();
        sorted.sort_by(f64::total_cmp);
        format!(
            "{{\"frames\":{},\"applied\":{},\"mean_ms\":{mean:.4},\"applied_mean_ms\":{applied_mean:.4},\"p50_ms\":{:.4},\"p90_ms\":{:.4},\"max_ms\":{:.4},\"last_ms\":{:.4},\"nodes\":{},\"changed\":{}}}",
            st.frames,
            st.applied,
            quantile(&sorted, 0.5),
            quantile(&sorted, 0.9),
            st.max_ms,
            st.last_ms,
            st.nodes,
            st.changed
        )
    })
}
