//! One channel's weighting pass: its samples on the uniform grid, less their mean, upsampled
//! to the analysis rate (≥ 990 Hz, [`super::resample`]) and streamed once through the
//! ISO 2631-1 meter; on request the plot series from the same pass — the recorded samples,
//! the weighted acceleration and its 1 s running r.m.s., each decimated as it comes
//! ([`super::decimate`]) to at most [`PLOT_POINTS`] points. Nothing of the upsampled signal
//! is stored: memory is the grid's, the interpolator's taps and the 1 s window, whatever the
//! upsampling factor.

use super::bounds::PLOT_POINTS;
use super::decimate::MinMax;
use super::prepared::mean;
use super::resample::{self, Upsampler};
use crate::analysis::comfort::{Comfort, ComfortClass, ComfortMeter};
use crate::analysis::weighting::Weighting;
use crate::error::InputError;

/// A channel's plot lines, `[t (s), value (m/s²)]` from the record's first sample, each of at
/// most [`PLOT_POINTS`] points (min and max per bucket).
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelLines {
    /// The acceleration as recorded (gravity included), from the uniform grid.
    pub raw: Vec<[f64; 2]>,
    /// The weighted acceleration (the mean removed), from every sample at the analysis rate.
    pub weighted: Vec<[f64; 2]>,
    /// Its 1 s running r.m.s. (the curve whose maximum is MTVV), from every such sample.
    pub running_rms: Vec<[f64; 2]>,
}

/// The weighted figures of one channel and, on request, its plot lines.
#[derive(Debug, Clone)]
pub struct ChannelFigures {
    /// The figures.
    pub comfort: Comfort,
    /// The mean removed (m/s²).
    pub offset: f64,
    /// The plot lines, if asked for.
    pub lines: Option<ChannelLines>,
}

/// Figures of `values` on a uniform grid of step `h` (s) weighted with `w`, the mean
/// removed and upsampled to ≥ 990 Hz; the peak is of |a − mean| if `gravity`, else of |a|;
/// `lines` also gives the plot lines, from the same pass.
pub fn channel_figures(
    values: &[f64],
    h: f64,
    w: Weighting,
    gravity: bool,
    lines: bool,
) -> Result<ChannelFigures, InputError> {
    let offset = mean(values);
    let x: Vec<f64> = values.iter().map(|v| v - offset).collect();
    let peak = if gravity { &x } else { values }
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    let up = Upsampler::new(resample::upsample_factor(h));
    let l = up.factor();
    let dt = h / l as f64;
    let mut meter = ComfortMeter::new(w, dt)?;
    let lines = if lines {
        // the upsampler gives (n − 1)·L + 1 samples, the k-th at k·dt
        let fine = values.len().saturating_sub(1) * l + 1;
        let mut weighted = MinMax::new(fine, PLOT_POINTS);
        let mut rms = MinMax::new(fine, PLOT_POINTS);
        let mut k = 0usize;
        up.run(&x, |v| {
            let (aw, r) = meter.step(v);
            let t = k as f64 * dt;
            weighted.push(t, aw);
            rms.push(t, r);
            k += 1;
        });
        let mut raw = MinMax::new(values.len(), PLOT_POINTS);
        for (k, &v) in values.iter().enumerate() {
            raw.push(k as f64 * h, v);
        }
        Some(ChannelLines {
            raw: raw.finish(),
            weighted: weighted.finish(),
            running_rms: rms.finish(),
        })
    } else {
        up.run(&x, |v| meter.push(v));
        None
    };
    let mut comfort = meter.finish();
    comfort.peak = peak;
    comfort.peak_class = ComfortClass::of(peak);
    Ok(ChannelFigures {
        comfort,
        offset,
        lines,
    })
}
