//! Measured acceleration records — phone exports and plain CSV — read and assessed per
//! ISO 2631-1 on three axes, with SEAT against a floor record (ISO 10326-1).
//!
//! | file | what |
//! |------|------|
//! | [`bounds`] | the sizes a record may have (samples read, samples analysed, plot points) |
//! | [`detect`] | the header → format, time column and unit, acceleration columns and units |
//! | [`extract`] | rows → times (s) and accelerations (m/s²), checked |
//! | [`resample`] | rate, jitter, gaps; uniform grid; upsampling to ≥ 990 Hz |
//! | [`prepared`] | a record after its timing checks, on its uniform grid; its info block |
//! | [`orientation`] | which axis is vertical, fore-aft, lateral; gravity |
//! | [`channel`] | one channel's weighting pass: figures and, from the same pass, plot lines |
//! | [`decimate`] | min/max decimation for drawing, as the samples come |
//! | [`assess`] | per-axis a_w, VDV, MTVV, crest factor; totals; the reports |
//! | [`seat`] | SEAT of a seat record over a floor record |
//! | [`series`] | plot series: raw, weighted, 1 s running r.m.s., bounded |
//! | [`text`] | the text report |
//!
//! The files use each other top-down in this order (bounds, detect, extract, resample,
//! prepared, orientation, decimate, channel, seat, assess, series, text): none reaches back.
//!
//! Formats read (as their apps export them): phyphox "Raw Data.csv" in all its CSV
//! variants (comma / tab / semicolon, decimal point or comma), Sensor Logger
//! `Accelerometer.csv` and `TotalAcceleration.csv`, Physics Toolbox Suite's g-force
//! `time,gFx,gFy,gFz,TgF`, generic `t,x,y,z` and `t,a` (a file without header is `t,a`),
//! and any column by name. The CSV tokenising ([`crate::text::sheet`]) is shared with the
//! road-profile reader.
//!
//! Entry points: [`assess_record`] (what `ridelab comfort FILE --json` prints and
//! `window.ridelab.assessRecord(csvText)` returns), [`open_record`] (the same report and the
//! plot series, from one reading and one weighting pass per axis), [`assess_seat`]
//! (`--floor`), [`has_time_header`] (a record or a road profile?).

pub mod assess;
pub mod bounds;
pub mod channel;
pub mod decimate;
pub mod detect;
pub mod extract;
pub mod orientation;
pub mod prepared;
pub mod resample;
pub mod seat;
pub mod series;
pub mod text;

use serde::Serialize;

pub use assess::{SingleReport, TriaxialReport};
pub use detect::SourceFormat;
pub use orientation::Role;
pub use prepared::{Prepared, RecordInfo};
pub use seat::SeatTransmissibility;
pub use series::{AxisSeries, RecordSeries};

use crate::error::InputError;
use crate::message::Message;
use crate::msg;
use orientation::Orientation;

/// An axis of the record (the phone's or the sensor's own x, y, z).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    /// x.
    X,
    /// y.
    Y,
    /// z.
    Z,
}

impl Axis {
    /// x, y, z.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// 0, 1, 2.
    pub fn index(&self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    /// Parses `x`, `y` or `z` (any case) for option `field`.
    pub fn parse(field: &str, text: &str) -> Result<Axis, InputError> {
        match text.trim().to_ascii_lowercase().as_str() {
            "x" => Ok(Axis::X),
            "y" => Ok(Axis::Y),
            "z" => Ok(Axis::Z),
            _ => Err(InputError::new(
                field,
                msg!("'{text}' is not an axis (x, y or z)", text = text),
            )),
        }
    }
}

impl std::fmt::Display for Axis {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        })
    }
}

/// How to read and orient a record. The default reads the file's own columns.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RecordOptions {
    /// Assess this one column (by header name) with Wk, as a single-axis record
    /// (`--column NAME`); `None` = find the axes.
    pub column: Option<String>,
    /// The record's vertical axis (`--vertical`); `None` = the gravity axis, else z.
    pub vertical: Option<Axis>,
    /// The record's fore-aft axis (`--fore-aft`); `None` = x if z is vertical, else z.
    pub fore_aft: Option<Axis>,
}

/// The report of a record: three-axis, or a single column (today's `Comfort` fields and
/// more). Serialises as the one or the other object, untagged: a three-axis report has
/// `axes`, a single-column one `aw_rms` at the top.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum RecordReport {
    /// A record with x, y, z.
    ThreeAxis(TriaxialReport),
    /// One column.
    Single(SingleReport),
}

impl RecordReport {
    /// The report as pretty-printed JSON (what `ridelab comfort --json` prints).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }

    /// The warnings of the report.
    pub fn warnings(&self) -> &[Message] {
        match self {
            RecordReport::ThreeAxis(r) => &r.warnings,
            RecordReport::Single(r) => &r.warnings,
        }
    }

    fn set_seat(&mut self, t: SeatTransmissibility) {
        match self {
            RecordReport::ThreeAxis(r) => r.seat_transmissibility = Some(t),
            RecordReport::Single(r) => r.seat_transmissibility = Some(t),
        }
    }
}

/// True if `text` opens with a header row that names a time column ([`detect::names_time`]:
/// `t`, `time`, `Time (s)`, `seconds_elapsed`, …). The page routes a dropped CSV by it: a
/// record has such a header, a road profile (`x,z_left[,z_right]`, with or without a
/// header) has not. A text without a header row (a headerless `t,a` record reads only when
/// asked for as a record) or an unreadable one gives `false`.
pub fn has_time_header(text: &str) -> bool {
    crate::text::sheet::Sheet::open(text, None)
        .ok()
        .and_then(|s| s.header().map(detect::names_time))
        .unwrap_or(false)
}

/// Reads `text` (`name`: the file name used in messages) into a checked record on its
/// uniform grid.
pub fn prepare(
    text: &str,
    name: Option<&str>,
    options: &RecordOptions,
) -> Result<Prepared, InputError> {
    let record = extract::read_record(text, name, options.column.as_deref())?;
    if record.channels.len() == 1 {
        for (flag, given) in [
            ("--vertical", options.vertical.is_some()),
            ("--fore-aft", options.fore_aft.is_some()),
        ] {
            if given {
                return Err(InputError::new(
                    flag,
                    msg!(
                        "applies to three-axis records; {file} has the single column '{column}'",
                        file => name.map_or_else(|| msg!("this record"), Message::verbatim),
                        column = record.channels[0].name
                    ),
                ));
            }
        }
    }
    Prepared::new(record)
}

fn report_of(p: &Prepared, options: &RecordOptions) -> Result<RecordReport, InputError> {
    if p.grid.len() == 3 {
        Ok(RecordReport::ThreeAxis(assess::triaxial_report(
            p,
            options.vertical,
            options.fore_aft,
        )?))
    } else {
        Ok(RecordReport::Single(assess::single_report(p)?))
    }
}

/// The ISO 2631-1 report of the CSV record `text`; `name` (a file name) is used in messages.
/// This is exactly what `ridelab comfort FILE --json` prints.
pub fn assess_record(
    text: &str,
    name: Option<&str>,
    options: &RecordOptions,
) -> Result<RecordReport, InputError> {
    report_of(&prepare(text, name, options)?, options)
}

/// The report of the seat record with its SEAT over the floor record
/// (`ridelab comfort SEAT --floor FLOOR --json`). The options apply to both records.
pub fn assess_seat(
    seat_text: &str,
    seat_name: Option<&str>,
    floor_text: &str,
    floor_name: Option<&str>,
    options: &RecordOptions,
) -> Result<RecordReport, InputError> {
    let seat = prepare(seat_text, seat_name, options)?;
    let floor = prepare(floor_text, floor_name, options)?;
    let mut report = report_of(&seat, options)?;
    let t = seat::transmissibility(
        &seat,
        vertical_channel(&seat, options)?,
        &floor,
        vertical_channel(&floor, options)?,
    )?;
    report.set_seat(t);
    Ok(report)
}

/// The channel SEAT uses: the single column, or the vertical axis.
fn vertical_channel(p: &Prepared, options: &RecordOptions) -> Result<usize, InputError> {
    if p.grid.len() != 3 {
        return Ok(0);
    }
    let m = p.means();
    let o = Orientation::find([m[0], m[1], m[2]], options.vertical, None, true)?;
    Ok(o.vertical.index())
}

/// A record read once and assessed: its report (exactly [`assess_record`]'s) and its plot
/// series, both from one weighting pass per axis.
#[derive(Debug, Clone, PartialEq)]
pub struct OpenedRecord {
    /// The ISO 2631-1 report.
    pub report: RecordReport,
    /// The plot series, each line bounded ([`bounds::PLOT_POINTS`]).
    pub series: RecordSeries,
}

/// The report and the plot series of the CSV record `text` (what the page shows when a
/// record is opened): the file is read and put on its grid once, each axis weighted once.
pub fn open_record(
    text: &str,
    name: Option<&str>,
    options: &RecordOptions,
) -> Result<OpenedRecord, InputError> {
    let p = prepare(text, name, options)?;
    if p.grid.len() == 3 {
        let (o, figs) = assess::triaxial(&p, options.vertical, options.fore_aft, true)?;
        let report = RecordReport::ThreeAxis(assess::triaxial_report_of(&p, &o, &figs));
        let series = series::triaxial_series(&p, &o, figs);
        Ok(OpenedRecord { report, series })
    } else {
        let f = assess::single(&p, true)?;
        let report = RecordReport::Single(assess::single_report_of(&p, &f));
        let series = series::single_series(&p, f);
        Ok(OpenedRecord { report, series })
    }
}
