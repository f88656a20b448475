//! A floor record ready to drive the seat column: the vertical axis of a measured record
//! (or a generated one), its mean removed, upsampled to the analysis rate exactly as
//! `ridelab comfort` does, with its own ISO 2631-1 figures.
//!
//! The reading, the vertical-axis rule and the upsampling are the record pipeline's
//! ([`crate::analysis::record`]): a record gives the same floor figures here as its vertical
//! axis gets from `ridelab comfort`.

use serde::Serialize;

use crate::analysis::comfort::{Comfort, ComfortClass, ComfortMeter};
use crate::analysis::record::RecordOptions;
use crate::analysis::record::orientation::Orientation;
use crate::analysis::record::prepared::{MIN_DURATION_S, MIN_SAMPLES, Prepared, mean};
use crate::analysis::record::resample::{Upsampler, upsample_factor};
use crate::analysis::weighting::Weighting;
use crate::error::InputError;
use crate::message::Message;
use crate::msg;

/// Most samples on the analysis grid (10⁷: 2.8 h at 1 kHz, 80 MB).
pub const MAX_FINE_SAMPLES: usize = 10_000_000;

/// A floor acceleration on the analysis grid.
#[derive(Debug, Clone)]
pub struct Floor {
    /// Vertical floor acceleration a_f (m/s²), mean removed, on the analysis grid k·dt.
    pub a: Vec<f64>,
    /// Analysis step dt = h / factor (s).
    pub dt: f64,
    /// Upsampling factor L from the record's grid (1 at ≥ 990 Hz).
    pub factor: usize,
    /// The record's own grid step h (s).
    pub h: f64,
    /// ISO 2631-1 figures of the floor (Wk); `peak` is of the record's samples less the mean.
    pub comfort: Comfort,
    /// The mean removed (m/s²): gravity's share, a bias.
    pub offset_removed: f64,
    /// The channel used (`z`, … or the column's name).
    pub channel: String,
    /// Remarks for the report (from reading the record).
    pub warnings: Vec<Message>,
}

/// What the report says about the floor record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FloorInfo {
    /// The channel used.
    pub channel: String,
    /// First to last sample (s).
    pub duration_s: f64,
    /// The record's rate 1/h (Hz).
    pub sample_rate_hz: f64,
    /// The rate the seat and the weighting filters ran at (Hz).
    pub analysis_rate_hz: f64,
    /// The mean removed (m/s²).
    pub offset_removed: f64,
}

/// The vertical channel of a prepared record: the single column, or the axis the record
/// pipeline takes as vertical (the gravity axis, z, or `options.vertical`); with its
/// warnings.
pub fn vertical_channel(
    p: &Prepared,
    options: &RecordOptions,
) -> Result<(usize, Vec<Message>), InputError> {
    if p.grid.len() != 3 {
        return Ok((0, Vec::new()));
    }
    let m = p.means();
    let o = Orientation::find([m[0], m[1], m[2]], options.vertical, None, true)?;
    Ok((o.vertical.index(), o.warnings))
}

impl Floor {
    /// Reads CSV `text` (`name`: the file name in messages) with the record reader and takes
    /// its vertical channel.
    pub fn from_text(
        text: &str,
        name: Option<&str>,
        options: &RecordOptions,
    ) -> Result<Self, InputError> {
        let p = crate::analysis::record::prepare(text, name, options)?;
        Self::from_prepared(&p, options)
    }

    /// The vertical channel of a prepared record.
    pub fn from_prepared(p: &Prepared, options: &RecordOptions) -> Result<Self, InputError> {
        let (ch, mut warnings) = vertical_channel(p, options)?;
        let mut w = p.warnings();
        w.append(&mut warnings);
        let mut floor = Self::from_samples(&p.grid[ch], p.h, &p.record.file_field())?;
        floor.channel = p.record.channels[ch].name.clone();
        floor.warnings = w;
        Ok(floor)
    }

    /// A floor from samples on a uniform grid of step `h` (s); refusals name `field`.
    pub fn from_samples(values: &[f64], h: f64, field: &str) -> Result<Self, InputError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(InputError::new(
                field,
                msg!("sample step {h} s is not > 0", h = h),
            ));
        }
        let n = values.len();
        let duration = n.saturating_sub(1) as f64 * h;
        if n < MIN_SAMPLES || duration < MIN_DURATION_S {
            return Err(InputError::new(
                field,
                msg!(
                    "the floor record is too short: {n} samples over {duration} s (needs at \
                     least {MIN_SAMPLES} samples and {MIN_DURATION_S} s)",
                    n = n,
                    duration = format!("{:.3}", duration),
                    MIN_SAMPLES = MIN_SAMPLES,
                    MIN_DURATION_S = MIN_DURATION_S
                ),
            ));
        }
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return Err(InputError::new(
                field,
                msg!("sample {i} is not a finite number", i = i),
            ));
        }
        let factor = upsample_factor(h);
        let fine = (n - 1).saturating_mul(factor).saturating_add(1);
        if fine > MAX_FINE_SAMPLES {
            return Err(InputError::new(
                field,
                msg!(
                    "the floor record is too long: {fine} samples at {rate} Hz (at most \
                     {MAX_FINE_SAMPLES}); cut it",
                    fine = fine,
                    rate = format!("{:.0}", factor as f64 / h),
                    MAX_FINE_SAMPLES = MAX_FINE_SAMPLES
                ),
            ));
        }
        let offset = mean(values);
        let x: Vec<f64> = values.iter().map(|v| v - offset).collect();
        let dt = h / factor as f64;
        let mut a = Vec::with_capacity(fine);
        Upsampler::new(factor).run(&x, |v| a.push(v));
        let mut meter = ComfortMeter::new(Weighting::Wk, dt)?;
        a.iter().for_each(|&v| meter.push(v));
        let mut comfort = meter.finish();
        comfort.peak = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        comfort.peak_class = ComfortClass::of(comfort.peak);
        Ok(Self {
            a,
            dt,
            factor,
            h,
            comfort,
            offset_removed: offset,
            channel: "a".to_owned(),
            warnings: Vec::new(),
        })
    }

    /// Samples of the record's own grid (every `factor`-th analysis sample).
    pub fn grid_len(&self) -> usize {
        (self.a.len() - 1) / self.factor + 1
    }

    /// The report's block about the record.
    pub fn info(&self) -> FloorInfo {
        FloorInfo {
            channel: self.channel.clone(),
            duration_s: (self.a.len() - 1) as f64 * self.dt,
            sample_rate_hz: 1.0 / self.h,
            analysis_rate_hz: 1.0 / self.dt,
            offset_removed: self.offset_removed,
        }
    }
}
