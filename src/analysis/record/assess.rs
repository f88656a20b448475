//! ISO 2631-1 figures of a measured record: per-axis a_w, VDV, MTVV, crest factor (Wk on the
//! vertical axis, Wd on the horizontal ones), the vibration total value and its comfort
//! class, the health total value, and the warnings that go with them.
//!
//! Pipeline, per record (MODEL.md "ISO 2631-1 on measured records"):
//! 1. timing: rate 1/h from the mean step h, jitter; a gap (> 5 h) or a record shorter than
//!    [`super::prepared::MIN_DURATION_S`] or [`super::prepared::MIN_SAMPLES`] is refused
//!    ([`Prepared`]);
//! 2. uniform grid k·h (resampled only if a step departs from h by more than 1 %);
//! 3. per axis, the record's mean is subtracted: a static offset — 1 g of gravity on a
//!    phone's axes, a sensor bias — is not vibration. The Wk/Wd high-pass would remove it
//!    too, but a filter starting at rest sees it as a 9.81 m/s² step whose transient inflates
//!    a_w, VDV and MTVV; with the mean removed a record with gravity and the same record
//!    without it give the same figures (to rounding). For a record that has no offset (a
//!    `ridelab simulate` CSV) this changes nothing beyond rounding of the tiny mean;
//! 4. upsampling to ≥ 990 Hz (see [`super::resample`]) so that the bilinear weighting filters
//!    stay within 0.2 % of the analog Wk/Wd up to 20 Hz whatever the record's rate;
//! 5. weighting and the figures of the streaming ISO 2631-1 meter (a_w, VDV, MTVV, crest
//!    factor) on the analysis grid, one pass per axis ([`super::channel`]). `peak` (and `peak_class`, the paper's reading) is the largest |a| of the
//!    record's own samples on the uniform grid, as recorded — less the mean when the record
//!    holds gravity (1 g is no peak of vibration).
//!
//! Axes: [`super::orientation`]. Totals: a_v = √(Σ k² a_w²) with k = (1, 1, 1) for comfort (classed
//! on the Annex C bands) and k = (1.4, 1.4, 1) (horizontal, horizontal, vertical) for health.

use crate::message::Message;
use crate::msg;
use serde::Serialize;

use super::Axis;
use super::channel::{ChannelFigures, channel_figures};
use super::orientation::{Orientation, Role, single_gravity};
use super::prepared::{Prepared, RecordInfo, mean};
use super::seat::SeatTransmissibility;
use crate::analysis::comfort::{Comfort, ComfortClass};
use crate::analysis::weighting::Weighting;
use crate::error::InputError;

/// Weighting factors k (x, y, z roles: horizontal, horizontal, vertical) of the health total
/// value (ISO 2631-1 §7.2.3).
pub const K_HEALTH_HORIZONTAL: f64 = 1.4;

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
    pub warnings: Vec<Message>,
    /// SEAT against a floor record (`--floor`), if asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seat_transmissibility: Option<SeatTransmissibility>,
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
    pub warnings: Vec<Message>,
    /// SEAT against a floor record (`--floor`), if asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seat_transmissibility: Option<SeatTransmissibility>,
}

/// Axes of a three-axis record: orientation and the per-axis figures (with the plot lines
/// on request, in x, y, z order).
pub fn triaxial(
    p: &Prepared,
    vertical: Option<Axis>,
    fore_aft: Option<Axis>,
    lines: bool,
) -> Result<(Orientation, [ChannelFigures; 3]), InputError> {
    let m = p.means();
    let declared = p.record.channels.iter().all(|c| c.unit_declared);
    let o = Orientation::find([m[0], m[1], m[2]], vertical, fore_aft, declared)?;
    let fig = |a: Axis| {
        let w = o.role(a).weighting();
        channel_figures(&p.grid[a.index()], p.h, w, o.gravity, lines)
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
    Ok(triaxial_report_of(p, &o, &figs))
}

/// The three-axis report from the orientation and the per-axis figures of [`triaxial`].
pub fn triaxial_report_of(
    p: &Prepared,
    o: &Orientation,
    figs: &[ChannelFigures; 3],
) -> TriaxialReport {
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
            warnings.push(msg!("{axis} ({role}): {w}", axis = a, role => o.role(a).said(), w => w));
        }
    }
    TriaxialReport {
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
    }
}

/// The figures of a single-column record (Wk; the peak less the mean if the mean looks like
/// gravity), with the plot lines on request.
pub fn single(p: &Prepared, lines: bool) -> Result<ChannelFigures, InputError> {
    let gravity = single_gravity(mean(&p.grid[0]));
    channel_figures(&p.grid[0], p.h, Weighting::Wk, gravity, lines)
}

/// The single-column report of a prepared record (Wk).
pub fn single_report(p: &Prepared) -> Result<SingleReport, InputError> {
    Ok(single_report_of(p, &single(p, false)?))
}

/// The single-column report from the figures of [`single`].
pub fn single_report_of(p: &Prepared, f: &ChannelFigures) -> SingleReport {
    let gravity = single_gravity(f.offset);
    let mut warnings = p.warnings();
    if let Some(w) = f.comfort.crest_warning() {
        warnings.push(w);
    }
    SingleReport {
        comfort: f.comfort,
        column: p.record.channels[0].name.clone(),
        weighting: Weighting::Wk,
        offset_removed: f.offset,
        info: p.info(gravity),
        warnings,
        seat_transmissibility: None,
    }
}
