//! ISO 2631-1 figures of a measured record: per-axis a_w, VDV, MTVV, crest factor (Wk on the
//! vertical axis, Wd on the horizontal ones), the vibration total value and its comfort
//! class, the health total value, and the warnings that go with them.
//!
//! Pipeline, per record (MODEL.md "ISO 2631-1 on measured records"):
//! 1. timing: rate 1/h from the mean step h, jitter; a gap (> 5 h) or a record shorter than
//!    [`MIN_DURATION_S`] or [`MIN_SAMPLES`] is refused;
//! 2. uniform grid k·h (resampled only if a step departs from h by more than 1 %);
//! 3. per axis, the record's mean is subtracted: a static offset — 1 g of gravity on a
//!    phone's axes, a sensor bias — is not vibration. The Wk/Wd high-pass would remove it
//!    too, but a filter starting at rest sees it as a 9.81 m/s² step whose transient inflates
//!    a_w, VDV and MTVV; with the mean removed a record with gravity and the same record
//!    without it give the same figures (to rounding). For a record that has no offset (a
//!    `ridelab simulate` CSV) this changes nothing beyond rounding of the tiny mean;
//! 4. upsampling to ≥ 990 Hz (see [`super::resample`]) so that the bilinear weighting filters
//!    stay within 0.2 % of the analog Wk/Wd up to 20 Hz whatever the record's rate;
//! 5. weighting and the figures of [`ComfortMeter`] (a_w, VDV, MTVV, crest factor) on the
//!    analysis grid. `peak` (and `peak_class`, the paper's reading) is the largest |a| of the
//!    record's own samples on the uniform grid, as recorded — less the mean when the record
//!    holds gravity (1 g is no peak of vibration).
//!
//! Axes: the vertical one is the axis holding gravity when the record has it (the axis
//! means have a norm within 0.7–1.3 g: the axis with the largest |mean|), else z; fore-aft
//! is x when z is vertical, else z; the remaining axis is lateral. `--vertical` and
//! `--fore-aft` override. Totals: a_v = √(Σ k² a_w²) with k = (1, 1, 1) for comfort (classed
//! on the Annex C bands) and k = (1.4, 1.4, 1) (horizontal, horizontal, vertical) for health.

use serde::Serialize;

use super::Axis;
use super::extract::Record;
use super::resample::{self, Timing, Upsampler};
use crate::analysis::comfort::{Comfort, ComfortClass, ComfortMeter, running_rms};
use crate::analysis::weighting::{Weighting, WeightingFilter};
use crate::error::InputError;

use super::detect::{STANDARD_GRAVITY, SourceFormat};

/// Shortest record assessed (s): MTVV needs its 1 s window.
pub const MIN_DURATION_S: f64 = 1.0;

/// Fewest samples assessed.
pub const MIN_SAMPLES: usize = 10;

/// Below this rate (Hz) a record gets a warning (100 Hz less 1 % for phone clock drift).
pub const LOW_RATE_HZ: f64 = 99.0;

/// Weighting factors k (x, y, z roles: horizontal, horizontal, vertical) of the health total
/// value (ISO 2631-1 §7.2.3).
pub const K_HEALTH_HORIZONTAL: f64 = 1.4;

/// Gravity is found when the norm of the axis means is within this range of g.
const GRAVITY_BAND: (f64, f64) = (0.7, 1.3);

/// The part an axis plays for the seated person (ISO 2631-1 Fig. 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Role {
    /// Vertical (Wk, k = 1).
    Vertical,
    /// Fore-aft (Wd; health k = 1.4).
    ForeAft,
    /// Lateral (Wd; health k = 1.4).
    Lateral,
}

impl Role {
    /// The weighting of this role (seat surface, seated).
    pub fn weighting(&self) -> Weighting {
        match self {
            Role::Vertical => Weighting::Wk,
            _ => Weighting::Wd,
        }
    }

    /// `vertical`, `fore-aft`, `lateral`.
    pub fn label(&self) -> &'static str {
        match self {
            Role::Vertical => "vertical",
            Role::ForeAft => "fore-aft",
            Role::Lateral => "lateral",
        }
    }
}

/// Figures of one axis of a three-axis record.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AxisFigures {
    /// a_w, VDV, MTVV, crest factor, class, peak, peak_class (the single-axis fields).
    #[serde(flatten)]
    pub comfort: Comfort,
    /// What the axis is for the person.
    pub role: Role,
    /// The weighting applied (Wk vertical, Wd horizontal).
    pub weighting: Weighting,
    /// The mean subtracted before weighting (m/s²): gravity's share, bias.
    pub offset_removed: f64,
}

/// The three axes, by the record's axis names.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Axes {
    /// The record's x axis.
    pub x: AxisFigures,
    /// The record's y axis.
    pub y: AxisFigures,
    /// The record's z axis.
    pub z: AxisFigures,
}

impl Axes {
    /// The figures of `axis`.
    pub fn get(&self, axis: Axis) -> &AxisFigures {
        match axis {
            Axis::X => &self.x,
            Axis::Y => &self.y,
            Axis::Z => &self.z,
        }
    }
}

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
                format!(
                    "the record is too short for ISO 2631-1 figures: {n} samples over {:.3} s \
                     (needs at least {MIN_SAMPLES} samples and {MIN_DURATION_S} s, the MTVV \
                     window)",
                    record.duration()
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
    pub fn warnings(&self) -> Vec<String> {
        let mut w = self.record.notes.clone();
        let fs = 1.0 / self.h;
        if fs < LOW_RATE_HZ {
            w.push(format!(
                "sample rate {fs:.1} Hz is below 100 Hz: the record holds nothing above \
                 {:.1} Hz (its Nyquist frequency) while Wk and Wd weight vibration up to \
                 80 Hz, so content above {:.1} Hz is missing from the figures, and the \
                 phone's own anti-alias filtering near {:.1} Hz may lower them further",
                fs / 2.0,
                fs / 2.0,
                fs / 2.0
            ));
        }
        if self.timing.resampled && self.timing.rms_percent > 10.0 {
            w.push(format!(
                "uneven sampling (step jitter {:.1} % r.m.s., up to {:.1} %): resampled onto \
                 a uniform {:.4} s grid; content near {:.0} Hz is less certain",
                self.timing.rms_percent,
                self.timing.max_percent,
                self.h,
                0.25 / self.h
            ));
        }
        w
    }
}

/// The weighted figures of one channel and, on request, its plot series.
#[derive(Debug, Clone)]
pub struct ChannelFigures {
    /// The figures.
    pub comfort: Comfort,
    /// The mean removed (m/s²).
    pub offset: f64,
    /// Weighted acceleration (m/s²) on the record's grid, if asked for.
    pub weighted: Vec<f64>,
    /// 1 s running r.m.s. of the weighted acceleration (m/s²) on the record's grid, if asked.
    pub running_rms: Vec<f64>,
}

/// The mean of `v` (0 for an empty slice).
pub fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

/// Figures of `values` on a uniform grid of step `h` (s) weighted with `w`, the mean
/// removed and upsampled to ≥ 990 Hz; the peak is of |a − mean| if `gravity`, else of |a|;
/// `series` also keeps the weighted signal and its running r.m.s., decimated back to the
/// grid.
pub fn channel_figures(
    values: &[f64],
    h: f64,
    w: Weighting,
    gravity: bool,
    series: bool,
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
    up.run(&x, |v| meter.push(v));
    let mut comfort = meter.finish();
    comfort.peak = peak;
    comfort.peak_class = ComfortClass::of(peak);
    let (mut weighted, mut rms) = (Vec::new(), Vec::new());
    if series {
        let mut filter = WeightingFilter::new(w, dt)?;
        let mut fine = Vec::with_capacity(values.len() * l);
        up.run(&x, |v| fine.push(filter.process(v)));
        let fine_rms = running_rms(dt, &fine);
        weighted = fine.iter().step_by(l).copied().collect();
        rms = fine_rms.iter().step_by(l).copied().collect();
    }
    Ok(ChannelFigures {
        comfort,
        offset,
        weighted,
        running_rms: rms,
    })
}

/// Which record axis is vertical, fore-aft, lateral, whether gravity was found, and the
/// warnings about it.
#[derive(Debug, Clone, PartialEq)]
pub struct Orientation {
    /// The vertical axis.
    pub vertical: Axis,
    /// The fore-aft axis.
    pub fore_aft: Axis,
    /// The lateral axis.
    pub lateral: Axis,
    /// True if the axis means add up to about 1 g.
    pub gravity: bool,
    /// Remarks for the report.
    pub warnings: Vec<String>,
}

impl Orientation {
    /// From the axis means (m/s², x, y, z) and the overrides.
    pub fn find(
        means: [f64; 3],
        vertical: Option<Axis>,
        fore_aft: Option<Axis>,
        units_declared: bool,
    ) -> Result<Self, InputError> {
        let mut warnings = Vec::new();
        let norm = means.iter().map(|m| m * m).sum::<f64>().sqrt();
        let gravity =
            (GRAVITY_BAND.0 * STANDARD_GRAVITY..=GRAVITY_BAND.1 * STANDARD_GRAVITY).contains(&norm);
        let strongest = Axis::ALL
            .into_iter()
            .max_by(|a, b| means[a.index()].abs().total_cmp(&means[b.index()].abs()))
            .unwrap_or(Axis::Z);
        let vertical = match (vertical, gravity) {
            (Some(v), true) if v != strongest => {
                warnings.push(format!(
                    "gravity is mostly on {strongest} ({:.2} m/s²), but {v} is taken as vertical \
                     (--vertical)",
                    means[strongest.index()]
                ));
                v
            }
            (Some(v), _) => v,
            (None, true) => strongest,
            (None, false) => {
                warnings.push(
                    "no gravity in the record to find the vertical axis: z is taken as vertical \
                     (set --vertical x|y|z if the phone was not lying flat)"
                        .to_owned(),
                );
                Axis::Z
            }
        };
        if gravity {
            let share = means[vertical.index()].abs() / norm;
            if share < 20f64.to_radians().cos() {
                warnings.push(format!(
                    "gravity is split over the axes (the vertical axis {vertical} holds {:.0} % \
                     of it: the phone is tilted {:.0}° from it), so the phone's axes are not \
                     the seat's; the figures are per phone axis",
                    100.0 * share,
                    share.clamp(-1.0, 1.0).acos().to_degrees()
                ));
            }
        } else if norm >= 0.3 * STANDARD_GRAVITY {
            warnings.push(format!(
                "a static offset of {norm:.2} m/s² that is not 1 g: check the units (it was \
                 removed with the means)"
            ));
        } else if !units_declared && (0.7..=1.3).contains(&norm) {
            warnings.push(format!(
                "the axis means add up to {norm:.2} m/s², about 1 g if the values were in g: \
                 without a unit in the header they are read as m/s² (name the columns e.g. \
                 'x (g)')"
            ));
        }
        let fore_aft = match fore_aft {
            Some(f) if f == vertical => {
                return Err(InputError::new(
                    "--fore-aft",
                    format!("{f} is also the vertical axis"),
                ));
            }
            Some(f) => f,
            None if vertical == Axis::Z => Axis::X,
            None => Axis::Z,
        };
        let lateral = Axis::ALL
            .into_iter()
            .find(|a| *a != vertical && *a != fore_aft)
            .unwrap_or(Axis::Y);
        Ok(Self {
            vertical,
            fore_aft,
            lateral,
            gravity,
            warnings,
        })
    }

    /// The role of `axis`.
    pub fn role(&self, axis: Axis) -> Role {
        if axis == self.vertical {
            Role::Vertical
        } else if axis == self.fore_aft {
            Role::ForeAft
        } else {
            Role::Lateral
        }
    }
}

/// Report of a three-axis record (the JSON of `ridelab comfort FILE --json`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TriaxialReport {
    /// The record itself.
    #[serde(flatten)]
    pub info: RecordInfo,
    /// The record's axis that is vertical.
    pub vertical: Axis,
    /// The record's axis that is fore-aft.
    pub fore_aft: Axis,
    /// The record's axis that is lateral.
    pub lateral: Axis,
    /// Per-axis figures.
    pub axes: Axes,
    /// a_v = √(a_wx² + a_wy² + a_wz²) (m/s²), comfort (k = 1).
    pub vibration_total_value: f64,
    /// √(1.4² a_w,h1² + 1.4² a_w,h2² + a_w,v²) (m/s²), health.
    pub health_total_value: f64,
    /// Comfort class of `vibration_total_value`.
    pub class: ComfortClass,
    /// Everything the figures should be read with.
    pub warnings: Vec<String>,
    /// SEAT against a floor record (`--floor`), if asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seat_transmissibility: Option<super::seat::SeatTransmissibility>,
}

/// Report of a single-column record: today's `Comfort` fields and the record's info.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SingleReport {
    /// a_w, VDV, MTVV, crest factor, class, peak, peak_class.
    #[serde(flatten)]
    pub comfort: Comfort,
    /// The column assessed.
    pub column: String,
    /// The weighting applied (Wk).
    pub weighting: Weighting,
    /// The mean subtracted before weighting (m/s²).
    pub offset_removed: f64,
    /// The record itself.
    #[serde(flatten)]
    pub info: RecordInfo,
    /// Everything the figures should be read with.
    pub warnings: Vec<String>,
    /// SEAT against a floor record (`--floor`), if asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seat_transmissibility: Option<super::seat::SeatTransmissibility>,
}

/// Axes of a three-axis record: orientation and the per-axis figures (with series on
/// request, in x, y, z order).
pub fn triaxial(
    p: &Prepared,
    vertical: Option<Axis>,
    fore_aft: Option<Axis>,
    series: bool,
) -> Result<(Orientation, [ChannelFigures; 3]), InputError> {
    let m = p.means();
    let declared = p.record.channels.iter().all(|c| c.unit_declared);
    let o = Orientation::find([m[0], m[1], m[2]], vertical, fore_aft, declared)?;
    let fig = |a: Axis| {
        let w = o.role(a).weighting();
        channel_figures(&p.grid[a.index()], p.h, w, o.gravity, series)
    };
    let figs = [fig(Axis::X)?, fig(Axis::Y)?, fig(Axis::Z)?];
    Ok((o, figs))
}

/// The three-axis report of a prepared record.
pub fn triaxial_report(
    p: &Prepared,
    vertical: Option<Axis>,
    fore_aft: Option<Axis>,
) -> Result<TriaxialReport, InputError> {
    let (o, figs) = triaxial(p, vertical, fore_aft, false)?;
    let axis = |a: Axis| {
        let f = &figs[a.index()];
        let role = o.role(a);
        AxisFigures {
            comfort: f.comfort,
            role,
            weighting: role.weighting(),
            offset_removed: f.offset,
        }
    };
    let axes = Axes {
        x: axis(Axis::X),
        y: axis(Axis::Y),
        z: axis(Axis::Z),
    };
    let total = |kh: f64| {
        Axis::ALL
            .into_iter()
            .map(|a| {
                let f = axes.get(a);
                let k = if f.role == Role::Vertical { 1.0 } else { kh };
                (k * f.comfort.aw_rms).powi(2)
            })
            .sum::<f64>()
            .sqrt()
    };
    let av = total(1.0);
    let mut warnings = p.warnings();
    warnings.extend(o.warnings.iter().cloned());
    for a in Axis::ALL {
        if let Some(w) = axes.get(a).comfort.crest_warning() {
            warnings.push(format!("{a} ({}): {w}", o.role(a).label()));
        }
    }
    Ok(TriaxialReport {
        info: p.info(o.gravity),
        vertical: o.vertical,
        fore_aft: o.fore_aft,
        lateral: o.lateral,
        axes,
        vibration_total_value: av,
        health_total_value: total(K_HEALTH_HORIZONTAL),
        class: ComfortClass::of(av),
        warnings,
        seat_transmissibility: None,
    })
}

/// Whether a single channel's mean looks like gravity (|mean| within 0.7–1.3 g).
pub fn single_gravity(mean: f64) -> bool {
    (GRAVITY_BAND.0 * STANDARD_GRAVITY..=GRAVITY_BAND.1 * STANDARD_GRAVITY).contains(&mean.abs())
}

/// The single-column report of a prepared record (Wk).
pub fn single_report(p: &Prepared) -> Result<SingleReport, InputError> {
    let gravity = single_gravity(mean(&p.grid[0]));
    let f = channel_figures(&p.grid[0], p.h, Weighting::Wk, gravity, false)?;
    let mut warnings = p.warnings();
    if let Some(w) = f.comfort.crest_warning() {
        warnings.push(w);
    }
    Ok(SingleReport {
        comfort: f.comfort,
        column: p.record.channels[0].name.clone(),
        weighting: Weighting::Wk,
        offset_removed: f.offset,
        info: p.info(gravity),
        warnings,
        seat_transmissibility: None,
    })
}
