//! A record after its timing checks, on its uniform grid: what every assessment starts from
//! (read once per opened file), with the record's info block and the warnings that do not
//! depend on the axes.
//!
//! Checks, in order: a gap (a step over 5× the median) is refused with its lines; a record
//! shorter than [`MIN_DURATION_S`] or [`MIN_SAMPLES`] is refused; a record whose analysis
//! (duration × analysis rate) exceeds [`MAX_ANALYSIS_SAMPLES`] samples per axis is refused
//! naming its last line, before the grid is built. Then the channels go on the grid k·h
//! (resampled only if a step departs from h by more than 1 %).

use serde::Serialize;

use super::bounds::MAX_ANALYSIS_SAMPLES;
use super::detect::SourceFormat;
use super::extract::Record;
use super::resample::{self, Timing};
use crate::error::InputError;
use crate::message::Message;
use crate::msg;

/// Shortest record assessed (s): MTVV needs its 1 s window.
pub const MIN_DURATION_S: f64 = 1.0;

/// Fewest samples assessed.
pub const MIN_SAMPLES: usize = 10;

/// Below this rate (Hz) a record gets a warning (100 Hz less 1 % for phone clock drift).
pub const LOW_RATE_HZ: f64 = 99.0;

/// What every report says about the record itself.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RecordInfo {
    /// Which app or layout it was read as.
    pub source_format: SourceFormat,
    /// Samples in the file.
    pub samples: usize,
    /// First to last sample (s).
    pub duration_s: f64,
    /// 1 / the mean step (Hz).
    pub sample_rate_hz: f64,
    /// Rate the weighting filters ran at (Hz): the record's, or upsampled to ≥ 990 Hz.
    pub analysis_rate_hz: f64,
    /// Step statistics and whether the record was resampled.
    pub jitter: Timing,
    /// Absolute time of the first sample (s since 1970 UTC), if the file has timestamps.
    pub start_epoch_s: Option<f64>,
    /// True if the record held gravity (a static 1 g), removed with the means.
    pub gravity_removed: bool,
}

/// A record after timing checks, on its uniform grid.
#[derive(Debug, Clone)]
pub struct Prepared {
    /// The record as read.
    pub record: Record,
    /// Its timing.
    pub timing: Timing,
    /// The grid step h (s).
    pub h: f64,
    /// Each channel on the grid k·h (m/s², as recorded: gravity included).
    pub grid: Vec<Vec<f64>>,
}

impl Prepared {
    /// Checks the timing (gaps, length) and puts the channels on the uniform grid.
    pub fn new(record: Record) -> Result<Self, InputError> {
        let timing = resample::timing(&record.t);
        let h = timing.step_s;
        let med = timing.median_step_s;
        if let Some(i) = resample::find_gap(&record.t, med) {
            return Err(resample::gap_error(
                record.time_field(i),
                &record.t,
                &record.lines,
                i,
                med,
            ));
        }
        let n = record.t.len();
        if n < MIN_SAMPLES || record.duration() < MIN_DURATION_S {
            return Err(InputError::new(
                record.file_field(),
                msg!(
                    "the record is too short for ISO 2631-1 figures: {n} samples over {duration} s \
                     (needs at least {MIN_SAMPLES} samples and {MIN_DURATION_S} s, the MTVV \
                     window)",
                    n = n,
                    duration = format!("{:.3}", record.duration()),
                    MIN_SAMPLES = MIN_SAMPLES,
                    MIN_DURATION_S = MIN_DURATION_S
                ),
            ));
        }
        let rate = resample::upsample_factor(h) as f64 / h;
        let analysis = record.duration() * rate;
        if !analysis.is_finite() || analysis > MAX_ANALYSIS_SAMPLES {
            return Err(InputError::new(
                record.time_field(n - 1),
                msg!(
                    "the record lasts {duration} s: at the analysis rate of {rate} Hz that is \
                     {analysis} samples per axis, more than the {MAX_ANALYSIS_SAMPLES} \
                     assessed (about {hours} h at 1 kHz); cut the record into parts",
                    duration = format!("{:.0}", record.duration()),
                    rate = format!("{:.0}", rate),
                    analysis = format!("{:.3e}", analysis),
                    MAX_ANALYSIS_SAMPLES = format!("{:.0e}", MAX_ANALYSIS_SAMPLES),
                    hours = format!("{:.0}", MAX_ANALYSIS_SAMPLES / 1000.0 / 3600.0)
                ),
            ));
        }
        let grid = if timing.resampled {
            let chans: Vec<&[f64]> = record
                .channels
                .iter()
                .map(|c| c.values.as_slice())
                .collect();
            resample::to_uniform(&record.t, &chans, h)
        } else {
            record.channels.iter().map(|c| c.values.clone()).collect()
        };
        Ok(Self {
            record,
            timing,
            h,
            grid,
        })
    }

    /// The rate the weighting filters run at (Hz).
    pub fn analysis_rate_hz(&self) -> f64 {
        resample::upsample_factor(self.h) as f64 / self.h
    }

    /// The record's info block; `gravity` from [`Orientation`].
    pub fn info(&self, gravity: bool) -> RecordInfo {
        RecordInfo {
            source_format: self.record.format,
            samples: self.record.t.len(),
            duration_s: self.record.duration(),
            sample_rate_hz: 1.0 / self.h,
            analysis_rate_hz: self.analysis_rate_hz(),
            jitter: self.timing,
            start_epoch_s: self.record.epoch_s,
            gravity_removed: gravity,
        }
    }

    /// Means of the channels on the grid (m/s²).
    pub fn means(&self) -> Vec<f64> {
        self.grid
            .iter()
            .map(|v| v.iter().sum::<f64>() / v.len().max(1) as f64)
            .collect()
    }

    /// Warnings that do not depend on the axes: notes from reading, the rate.
    pub fn warnings(&self) -> Vec<Message> {
        let mut w = self.record.notes.clone();
        let fs = 1.0 / self.h;
        if fs < LOW_RATE_HZ {
            w.push(msg!(
                "sample rate {fs} Hz is below 100 Hz: the record holds nothing above \
                 {nyquist} Hz (its Nyquist frequency) while Wk and Wd weight vibration up to \
                 80 Hz, so content above {nyquist} Hz is missing from the figures, and the \
                 phone's own anti-alias filtering near {nyquist} Hz may lower them further",
                fs = format!("{:.1}", fs),
                nyquist = format!("{:.1}", fs / 2.0)
            ));
        }
        if self.timing.resampled && self.timing.rms_percent > 10.0 {
            w.push(msg!("uneven sampling (step jitter {rms_percent} % r.m.s., up to {max_percent} %): resampled onto \
                 a uniform {h} s grid; content near {value} Hz is less certain", rms_percent = format!("{:.1}", self.timing.rms_percent), max_percent = format!("{:.1}", self.timing.max_percent), h = format!("{:.4}", self.h), value = format!("{:.0}", 0.25 / self.h)));
        }
        w
    }
}

/// The mean of `v` (0 for an empty slice).
pub fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}
