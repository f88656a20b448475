//! What a plot of a record needs, computed by the engine so that an interface draws and never
//! analyses: per axis the acceleration as recorded, the weighted acceleration and its 1 s
//! running r.m.s. (the curve whose maximum is MTVV) — from the same weighting pass as the
//! figures ([`super::channel`]), each line decimated to at most
//! [`PLOT_POINTS`](super::bounds::PLOT_POINTS) points (min and max per bucket: every peak
//! kept) whatever the record's rate or length.

use serde::Serialize;

use super::Axis;
use super::channel::{ChannelFigures, ChannelLines};
use super::orientation::{Orientation, Role};
use super::prepared::Prepared;
use crate::analysis::weighting::Weighting;

/// One axis of a record, ready to plot: lines of `[t (s) from the first sample, m/s²]`.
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
    /// Acceleration as recorded (m/s², gravity included), from the uniform grid.
    pub raw: Vec<[f64; 2]>,
    /// Weighted acceleration (m/s²), the mean removed, at the analysis rate.
    pub weighted: Vec<[f64; 2]>,
    /// 1 s running r.m.s. of the weighted acceleration (m/s²), at the analysis rate.
    pub running_rms: Vec<[f64; 2]>,
}

/// A record's plot series.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RecordSeries {
    /// 1 / h (Hz): the record's rate.
    pub sample_rate_hz: f64,
    /// First to last sample (s).
    pub duration_s: f64,
    /// One or three (x, y, z) axes.
    pub axes: Vec<AxisSeries>,
}

fn axis_series(axis: String, role: Role, f: ChannelFigures) -> AxisSeries {
    let ChannelLines {
        raw,
        weighted,
        running_rms,
    } = f.lines.unwrap_or(ChannelLines {
        raw: Vec::new(),
        weighted: Vec::new(),
        running_rms: Vec::new(),
    });
    AxisSeries {
        axis,
        role,
        weighting: role.weighting(),
        offset: f.offset,
        raw,
        weighted,
        running_rms,
    }
}

fn record_series(p: &Prepared, axes: Vec<AxisSeries>) -> RecordSeries {
    RecordSeries {
        sample_rate_hz: 1.0 / p.h,
        duration_s: (p.grid[0].len().saturating_sub(1)) as f64 * p.h,
        axes,
    }
}

/// The series of a three-axis record from the figures of
/// [`triaxial`](super::assess::triaxial) with lines.
pub fn triaxial_series(p: &Prepared, o: &Orientation, figs: [ChannelFigures; 3]) -> RecordSeries {
    let axes = Axis::ALL
        .into_iter()
        .zip(figs)
        .map(|(a, f)| axis_series(a.to_string(), o.role(a), f))
        .collect();
    record_series(p, axes)
}

/// The series of a single-column record from the figures of
/// [`single`](super::assess::single) with lines.
pub fn single_series(p: &Prepared, f: ChannelFigures) -> RecordSeries {
    let name = p.record.channels[0].name.clone();
    record_series(p, vec![axis_series(name, Role::Vertical, f)])
}
