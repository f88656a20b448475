//! Decimation of long time histories for plotting: min/max per bucket keeps every peak
//! visible with at most [`MAX_POINTS`] points per line, and a cache so a run's lines are
//! decimated once, not every frame.

use std::collections::HashMap;

use crate::pipeline::response::Response;

/// Most points drawn per line.
pub const MAX_POINTS: usize = 2000;

/// Reduces (x, y) to at most `max_points` points: the series is cut into `max_points / 2`
/// consecutive buckets and each bucket contributes its minimum and maximum, in time order.
/// Shorter series are returned whole. The global extremes always survive. (The engine's
/// decimator, which also draws a record's lines: [`crate::analysis::record::decimate`].)
pub fn min_max(x: &[f64], y: &[f64], max_points: usize) -> Vec<[f64; 2]> {
    crate::analysis::record::decimate::min_max(x, y, max_points)
}

/// Decimated lines by (run id, column), scaled to display units.
#[derive(Debug, Default)]
pub struct PlotCache {
    lines: HashMap<(u64, usize), Vec<[f64; 2]>>,
}

impl PlotCache {
    /// The decimated line of column `col` of run `id`, times `scale` (computed on first use).
    pub fn get(&mut self, id: u64, response: &Response, col: usize, scale: f64) -> Vec<[f64; 2]> {
        self.lines
            .entry((id, col))
            .or_insert_with(|| {
                let t: Vec<f64> = response.column(0).collect();
                let y: Vec<f64> = response.column(col).map(|v| v * scale).collect();
                min_max(&t, &y, MAX_POINTS)
            })
            .clone()
    }

    /// Forgets every run not in `live`.
    pub fn retain(&mut self, live: &[u64]) {
        self.lines.retain(|(id, _), _| live.contains(id));
    }

    /// Number of cached lines.
    pub fn len(&self) -> usize {
        self.lines.len()
    }

    /// Whether nothing is cached.
    pub fn is_empty(&self) -> bool {
        self.lines.is_empty()
    }
}
