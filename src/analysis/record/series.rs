//! What a plot of a record needs, computed by the engine so that an interface draws and never
//! analyses: per axis the acceleration as recorded, the weighted acceleration and its 1 s
//! running r.m.s. (the curve whose maximum is MTVV), on the record's uniform time grid.

use serde::Serialize;

use super::assess::{Prepared, Role, channel_figures, triaxial};
use crate::analysis::weighting::Weighting;
use crate::error::InputError;

/// One axis of a record, ready to plot.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AxisSeries {
    /// `x`, `y`, `z`, or the single column's name.
    pub axis: String,
    /// Vertical, fore-aft or lateral (a single column is vertical).
    pub role: Role,
    /// The weighting applied.
    pub weighting: Weighting,
    /// The mean removed before weighting (m/s²).
    pub offset: f64,
    /// Acceleration as recorded (m/s², gravity included), on the grid.
    pub raw: Vec<f64>,
    /// Weighted acceleration (m/s²), the mean removed, on the grid.
    pub weighted: Vec<f64>,
    /// 1 s running r.m.s. of `weighted` (m/s²), on the grid.
    pub running_rms: Vec<f64>,
}

/// A record's plot series.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RecordSeries {
    /// Grid times (s) from the first sample: k·h.
    pub t: Vec<f64>,
    /// 1 / h (Hz).
    pub sample_rate_hz: f64,
    /// One or three (x, y, z) axes.
    pub axes: Vec<AxisSeries>,
}

/// The series of a prepared record (`vertical`, `fore_aft`: the overrides).
pub fn series(
    p: &Prepared,
    vertical: Option<super::Axis>,
    fore_aft: Option<super::Axis>,
) -> Result<RecordSeries, InputError> {
    let n = p.grid[0].len();
    let t: Vec<f64> = (0..n).map(|k| k as f64 * p.h).collect();
    let axes = if p.grid.len() == 3 {
        let (o, figs) = triaxial(p, vertical, fore_aft, true)?;
        super::Axis::ALL
            .into_iter()
            .zip(figs)
            .map(|(a, f)| {
                let role = o.role(a);
                AxisSeries {
                    axis: a.to_string(),
                    role,
                    weighting: role.weighting(),
                    offset: f.offset,
                    raw: p.grid[a.index()].clone(),
                    weighted: f.weighted,
                    running_rms: f.running_rms,
                }
            })
            .collect()
    } else {
        let gravity = super::assess::single_gravity(super::assess::mean(&p.grid[0]));
        let f = channel_figures(&p.grid[0], p.h, Weighting::Wk, gravity, true)?;
        vec![AxisSeries {
            axis: p.record.channels[0].name.clone(),
            role: Role::Vertical,
            weighting: Weighting::Wk,
            offset: f.offset,
            raw: p.grid[0].clone(),
            weighted: f.weighted,
            running_rms: f.running_rms,
        }]
    };
    Ok(RecordSeries {
        t,
        sample_rate_hz: 1.0 / p.h,
        axes,
    })
}
