//! SEAT, the seat effective amplitude transmissibility (ISO 10326-1): the vertical weighted
//! vibration on the seat over that on the floor beneath it, from two records aligned in time.
//!
//! - Alignment: when both files carry absolute timestamps (Sensor Logger's `time`, epoch
//!   times in any unit) they are aligned on them; otherwise both are taken to start at the
//!   same instant (a phyphox or `t,a` record has only times from its own start).
//! - The figures are computed on the common time span only (at least 1 s), each record on
//!   its own uniform grid cut to that span, its mean removed and weighted with Wk from rest
//!   at the span's start, exactly as a whole record is (see [`super::channel`]).
//! - SEAT (%) = 100 · a_w(seat) / a_w(floor); the VDV form 100 · VDV(seat) / VDV(floor).
//! - Axes: the vertical axis of each record (its gravity axis, z, or `--vertical`, which
//!   applies to both), or the single column.

use serde::Serialize;

use super::channel::channel_figures;
use super::detect::SourceFormat;
use super::prepared::{MIN_DURATION_S, Prepared};
use crate::analysis::weighting::Weighting;
use crate::error::InputError;
use crate::msg;

/// How the seat and floor records were put on one time axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Alignment {
    /// By their absolute timestamps.
    Epoch,
    /// Both taken to start at the same instant.
    Start,
}

/// SEAT of a seat record over a floor record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeatTransmissibility {
    /// 100 · a_w,seat / a_w,floor (%), vertical, Wk.
    pub aw_percent: f64,
    /// 100 · VDV_seat / VDV_floor (%).
    pub vdv_percent: f64,
    /// a_w of the seat over the common span (m/s²).
    pub seat_aw: f64,
    /// a_w of the floor over the common span (m/s²).
    pub floor_aw: f64,
    /// VDV of the seat over the common span (m/s^1.75).
    pub seat_vdv: f64,
    /// VDV of the floor over the common span (m/s^1.75).
    pub floor_vdv: f64,
    /// How the records were aligned.
    pub aligned_by: Alignment,
    /// Start of the common span, in s from the seat record's first sample.
    pub start_s: f64,
    /// Length of the common span (s).
    pub duration_s: f64,
    /// The floor record's start relative to the seat record's (s; 0 when aligned by start).
    pub floor_offset_s: f64,
    /// The seat record's channel used (`z`, … or the column).
    pub seat_axis: String,
    /// The floor record's channel used.
    pub floor_axis: String,
    /// How the floor file was read.
    pub floor_format: SourceFormat,
    /// The floor record's sample rate (Hz).
    pub floor_sample_rate_hz: f64,
}

/// The common time span of a seat record and a floor record, on the seat record's clock.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Span {
    /// How the records were aligned.
    pub aligned_by: Alignment,
    /// The floor record's first sample on the seat record's clock (s).
    pub shift: f64,
    /// Start of the common span on the seat record's clock (s).
    pub lo: f64,
    /// End of the common span on the seat record's clock (s).
    pub hi: f64,
}

/// The span `seat` and `floor` share (by their timestamps, else their starts), at least
/// [`MIN_DURATION_S`] long; the refusal names the floor file and both spans.
pub fn common_span(seat: &Prepared, floor: &Prepared) -> Result<Span, InputError> {
    let (aligned_by, shift) = match (seat.record.epoch_s, floor.record.epoch_s) {
        (Some(s), Some(f)) => (Alignment::Epoch, f - s),
        _ => (Alignment::Start, 0.0),
    };
    let (ts, tf) = (seat.record.duration(), floor.record.duration());
    let lo = shift.max(0.0);
    let hi = ts.min(shift + tf);
    if hi - lo < MIN_DURATION_S {
        return Err(InputError::new(
            floor.record.file_field(),
            msg!(
                "the seat and floor records share {common_s} s (seat 0 … {ts} s, floor \
                 {shift} … {floor_end} s on the seat's clock, aligned by {how}); SEAT needs at least \
                 {MIN_DURATION_S} s in common",
                common_s = format!("{:.3}", (hi - lo).max(0.0)),
                ts = format!("{:.3}", ts),
                shift = format!("{:.3}", shift),
                floor_end = format!("{:.3}", shift + tf),
                how => match aligned_by {
                    Alignment::Epoch => msg!("their timestamps"),
                    Alignment::Start => msg!("their starts"),
                },
                MIN_DURATION_S = MIN_DURATION_S
            ),
        ));
    }
    Ok(Span {
        aligned_by,
        shift,
        lo,
        hi,
    })
}

/// SEAT from channel `seat_ch` of `seat` and `floor_ch` of `floor`; refusals name the floor
/// file (`floor_field`).
pub fn transmissibility(
    seat: &Prepared,
    seat_ch: usize,
    floor: &Prepared,
    floor_ch: usize,
) -> Result<SeatTransmissibility, InputError> {
    let Span {
        aligned_by,
        shift,
        lo,
        hi,
    } = common_span(seat, floor)?;
    let cut = |p: &Prepared, ch: usize, offset: f64| -> Vec<f64> {
        let g = &p.grid[ch];
        let k0 = ((lo - offset) / p.h - 1e-9).ceil().max(0.0) as usize;
        let k1 = (((hi - offset) / p.h + 1e-9).floor() as usize).min(g.len() - 1);
        g[k0.min(k1)..=k1].to_vec()
    };
    let s = cut(seat, seat_ch, 0.0);
    let f = cut(floor, floor_ch, shift);
    let sf = channel_figures(&s, seat.h, Weighting::Wk, true, false)?.comfort;
    let ff = channel_figures(&f, floor.h, Weighting::Wk, true, false)?.comfort;
    if !(ff.aw_rms > 0.0 && ff.vdv > 0.0) {
        return Err(InputError::new(
            floor.record.file_field(),
            msg!("the floor record has no vibration on the common span: SEAT is undefined"),
        ));
    }
    Ok(SeatTransmissibility {
        aw_percent: 100.0 * sf.aw_rms / ff.aw_rms,
        vdv_percent: 100.0 * sf.vdv / ff.vdv,
        seat_aw: sf.aw_rms,
        floor_aw: ff.aw_rms,
        seat_vdv: sf.vdv,
        floor_vdv: ff.vdv,
        aligned_by,
        start_s: lo,
        duration_s: hi - lo,
        floor_offset_s: shift,
        seat_axis: seat.record.channels[seat_ch].name.clone(),
        floor_axis: floor.record.channels[floor_ch].name.clone(),
        floor_format: floor.record.format,
        floor_sample_rate_hz: 1.0 / floor.h,
    })
}
