//! A record's rows → sample times (s) and accelerations (m/s²), checked: numbers, time
//! strictly increasing, time unit.
//!
//! The time unit, when the header does not declare it, comes from the values:
//! - a first time of 10⁸ or more is a timestamp since 1970: the unit (s, ms, µs, ns) is the one
//!   that puts it between 2000 and 2100 (Sensor Logger's `time` is in ns); none fits → refused;
//! - otherwise the times are seconds from some start.
//!
//! Either way, a median step that makes no sense in seconds for an accelerometer (slower than
//! one sample per second, or faster than 1 MHz) is refused, with a hint to declare the unit.
//! Integer times (ns timestamps, ~1.7·10¹⁸) are differenced exactly before becoming f64.
//! Times may also be clock readings `HH:MM:SS.sss` or `HH:MM:SS:mmm` (seconds of the day).

use super::bounds::MAX_SAMPLES;
use super::detect::{Channel, Column, Layout, SourceFormat, TimeUnit};
use crate::error::InputError;
use crate::message::Message;
use crate::msg;
use crate::text::sheet::{Row, Sheet};

/// 2000-01-01T00:00:00Z and 2100-01-01T00:00:00Z (s since 1970): the window of plausible
/// timestamps.
const EPOCH_WINDOW_S: (f64, f64) = (946_684_800.0, 4_102_444_800.0);

/// A first time at or above this is read as a timestamp since 1970 (in some unit).
const EPOCH_THRESHOLD: f64 = 1e8;

/// Plausible sample steps of an accelerometer (s): 1 µs … 1 s.
const STEP_RANGE_S: (f64, f64) = (1e-6, 1.0);

/// Largest |acceleration| read (m/s², about 10 000 g): beyond it a value is no record of
/// vibration a person sits through (and its fourth power would overflow the VDV).
pub const MAX_ACCEL_M_S2: f64 = 1e5;

/// One acceleration channel of a record.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelData {
    /// `x`, `y`, `z` or the single column's name.
    pub name: String,
    /// The column it came from (for messages).
    pub column: Column,
    /// True if the header declared the unit.
    pub unit_declared: bool,
    /// Accelerations (m/s²) at the record's times.
    pub values: Vec<f64>,
}

/// A record as read: times, channels, where each sample is in the file.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// Which app or layout.
    pub format: SourceFormat,
    /// The file's name for messages (`"<name>: "` prefix), empty if none.
    pub name: Option<String>,
    /// Sample times (s) from the first sample (t[0] = 0), strictly increasing.
    pub t: Vec<f64>,
    /// Absolute time of the first sample (s since 1970, UTC), when the file has timestamps.
    pub epoch_s: Option<f64>,
    /// The time unit used.
    pub time_unit: TimeUnit,
    /// The time column.
    pub time_column: Column,
    /// CSV line of each sample.
    pub lines: Vec<usize>,
    /// One or three (x, y, z) channels.
    pub channels: Vec<ChannelData>,
    /// Remarks for the report's warnings.
    pub notes: Vec<Message>,
}

impl Record {
    /// The error field for the file as a whole: `"<name>: csv"`.
    pub fn file_field(&self) -> String {
        match &self.name {
            Some(n) => format!("{n}: csv"),
            None => "csv".into(),
        }
    }

    /// The error field for sample `i`'s line and the time column.
    pub fn time_field(&self, i: usize) -> String {
        format!(
            "{} line {}, {}",
            self.file_field(),
            self.lines.get(i).copied().unwrap_or(0),
            self.time_column.describe()
        )
    }

    /// Duration (s) from the first to the last sample.
    pub fn duration(&self) -> f64 {
        self.t.last().copied().unwrap_or(0.0)
    }
}

/// Reads a record from CSV `text` (`name`: the file name for messages; `column`:
/// `--column NAME`).
pub fn read_record(
    text: &str,
    name: Option<&str>,
    column: Option<&str>,
) -> Result<Record, InputError> {
    read_at_most(text, name, column, MAX_SAMPLES)
}

/// [`read_record`], refusing the row after `max` samples (naming its line) before storing it.
fn read_at_most(
    text: &str,
    name: Option<&str>,
    column: Option<&str>,
    max: usize,
) -> Result<Record, InputError> {
    let mut sheet = Sheet::open(text, name)?;
    let header = sheet.header().cloned();
    let field = |line: usize| match name {
        Some(n) => format!("{n}: csv line {line}"),
        None => format!("csv line {line}"),
    };
    let first_len = sheet.first_row_len();
    if header.is_none() && first_len.is_none() {
        return Err(InputError::new(
            sheet.file_field(),
            msg!("the file is empty"),
        ));
    }
    let layout = super::detect::layout(header.as_ref(), first_len.unwrap_or(0), column, &field)?;
    let mut reader = Reader::new(&layout, &field, max);
    while let Some(row) = sheet.next_row()? {
        reader.push(&row)?;
    }
    if reader.rel.is_empty() {
        return Err(InputError::new(
            sheet.file_field(),
            msg!("the file has a header but no data rows"),
        ));
    }
    reader.finish(name)
}

/// A raw time reading: an exact integer, a float, or a clock time (s of the day).
#[derive(Debug, Clone, Copy, PartialEq)]
enum RawTime {
    Int(i64),
    Float(f64),
    Clock(f64),
}

impl std::fmt::Display for RawTime {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RawTime::Int(i) => write!(f, "{i}"),
            RawTime::Float(v) => write!(f, "{v}"),
            RawTime::Clock(v) => write!(f, "{v} s of the day"),
        }
    }
}

impl RawTime {
    fn parse(cell: &str, decimal_comma: bool) -> Result<RawTime, Message> {
        if let Ok(i) = cell.parse::<i64>() {
            return Ok(RawTime::Int(i));
        }
        match crate::text::sheet::parse_cell(cell, decimal_comma) {
            Ok(v) => Ok(RawTime::Float(v)),
            Err(e) => parse_clock(cell).map(RawTime::Clock).ok_or(e),
        }
    }

    fn approx(&self) -> f64 {
        match *self {
            RawTime::Int(i) => i as f64,
            RawTime::Float(v) | RawTime::Clock(v) => v,
        }
    }

    /// `self − origin` in the best precision available.
    fn minus(&self, origin: &RawTime) -> f64 {
        match (self, origin) {
            (RawTime::Int(a), RawTime::Int(b)) => (i128::from(*a) - i128::from(*b)) as f64,
            _ => self.approx() - origin.approx(),
        }
    }
}

/// `HH:MM:SS`, `HH:MM:SS.sss` or `HH:MM:SS:mmm` → seconds of the day.
fn parse_clock(cell: &str) -> Option<f64> {
    let parts: Vec<&str> = cell.split(':').collect();
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    let (h, m, s, frac) = match parts.as_slice() {
        [h, m, s] => (*h, *m, *s, None),
        [h, m, s, f] => (*h, *m, *s, Some(*f)),
        _ => return None,
    };
    if !(digits(h) && digits(m) && h.len() <= 2 && m.len() == 2) {
        return None;
    }
    let (h, m): (f64, f64) = (h.parse().ok()?, m.parse().ok()?);
    let (s_int, s_frac) = match s.split_once('.') {
        Some((a, b)) if frac.is_none() && digits(b) => (a, Some(b)),
        None => (s, None),
        _ => return None,
    };
    if !(digits(s_int) && s_int.len() == 2) {
        return None;
    }
    let frac = frac.or(s_frac);
    let f = match frac {
        Some(f) if digits(f) && f.len() <= 9 => f.parse::<f64>().ok()? / 10f64.powi(f.len() as i32),
        Some(_) => return None,
        None => 0.0,
    };
    let sec: f64 = s_int.parse().ok()?;
    (h < 24.0 && m < 60.0 && sec < 61.0).then_some(h * 3600.0 + m * 60.0 + sec + f)
}

struct Reader<'l> {
    layout: &'l Layout,
    max: usize,
    field: &'l dyn Fn(usize) -> String,
    needed: usize,
    origin: Option<RawTime>,
    rel: Vec<f64>,
    raw_prev: Option<(RawTime, usize)>,
    lines: Vec<usize>,
    values: Vec<Vec<f64>>,
}

impl<'l> Reader<'l> {
    fn new(layout: &'l Layout, field: &'l dyn Fn(usize) -> String, max: usize) -> Self {
        let needed = layout
            .channels
            .iter()
            .map(|c| c.column.index)
            .chain([layout.time.index])
            .max()
            .unwrap_or(0)
            + 1;
        Self {
            layout,
            max,
            field,
            needed,
            origin: None,
            rel: Vec::new(),
            raw_prev: None,
            lines: Vec::new(),
            values: vec![Vec::new(); layout.channels.len()],
        }
    }

    fn at(&self, line: usize, c: &Column) -> String {
        format!("{}, {}", (self.field)(line), c.describe())
    }

    fn push(&mut self, row: &Row) -> Result<(), InputError> {
        if row.len() < self.needed {
            return Err(InputError::new(
                (self.field)(row.line),
                msg!(
                    "expected at least {needed} columns, found {row_len}",
                    needed = self.needed,
                    row_len = row.len()
                ),
            ));
        }
        if self.rel.len() >= self.max {
            return Err(InputError::new(
                (self.field)(row.line),
                msg!(
                    "the record has more than {max} samples, the most read from one file: cut it \
                     into parts",
                    max = self.max
                ),
            ));
        }
        let tc = &self.layout.time;
        let cell = row.cell(tc.index).unwrap_or("");
        let raw = RawTime::parse(cell, row.decimal_comma())
            .map_err(|m| InputError::new(self.at(row.line, tc), m))?;
        let origin = *self.origin.get_or_insert(raw);
        if matches!(origin, RawTime::Clock(_)) != matches!(raw, RawTime::Clock(_)) {
            return Err(InputError::new(
                self.at(row.line, tc),
                msg!(
                    "'{value}' mixes clock times and numbers in the time column",
                    value = crate::text::sheet::shown(cell)
                ),
            ));
        }
        let rel = raw.minus(&origin);
        let i = self.rel.len();
        if let (Some(&prev), Some((prev_cell, prev_line))) = (self.rel.last(), &self.raw_prev)
            && rel.partial_cmp(&prev) != Some(std::cmp::Ordering::Greater)
        {
            return Err(InputError::new(
                self.at(row.line, tc),
                msg!(
                    "time t[{i}] = {value} does not increase (previous {prev_cell} on line \
                     {prev_line}): the record must be sorted by time, without repeats",
                    i = i,
                    value = crate::text::sheet::shown(cell),
                    prev_cell = prev_cell,
                    prev_line = prev_line
                ),
            ));
        }
        for (k, ch) in self.layout.channels.iter().enumerate() {
            let v = row
                .number(ch.column.index)
                .map_err(|m| InputError::new(self.at(row.line, &ch.column), m))?
                * ch.scale;
            if v.abs() > MAX_ACCEL_M_S2 {
                return Err(InputError::new(
                    self.at(row.line, &ch.column),
                    msg!(
                        "{v} m/s² is beyond ±{MAX_ACCEL_M_S2} m/s² (about 10 000 g): not a \
                         vibration record",
                        v = format!("{:e}", v),
                        MAX_ACCEL_M_S2 = format!("{:e}", MAX_ACCEL_M_S2)
                    ),
                ));
            }
            self.values[k].push(v);
        }
        self.rel.push(rel);
        self.raw_prev = Some((raw, row.line));
        self.lines.push(row.line);
        Ok(())
    }

    fn finish(self, name: Option<&str>) -> Result<Record, InputError> {
        let layout = self.layout;
        if self.rel.len() < 2 {
            return Err(InputError::new(
                match name {
                    Some(n) => format!("{n}: csv"),
                    None => "csv".into(),
                },
                msg!(
                    "need at least 2 samples (found {rel_len})",
                    rel_len = self.rel.len()
                ),
            ));
        }
        let origin = self.origin.unwrap_or(RawTime::Float(0.0));
        let clock = matches!(origin, RawTime::Clock(_));
        let t0 = origin.approx();
        let unit = self.time_unit(t0, clock)?;
        let scale = unit.seconds();
        let t0_s = t0 * scale;
        let epoch_s =
            (!clock && (EPOCH_WINDOW_S.0..=EPOCH_WINDOW_S.1).contains(&t0_s)).then_some(t0_s);
        let t: Vec<f64> = self.rel.iter().map(|r| r * scale).collect();
        let channels = layout
            .channels
            .iter()
            .zip(self.values)
            .map(|(c, values): (&Channel, Vec<f64>)| ChannelData {
                name: c.name.clone(),
                column: c.column.clone(),
                unit_declared: c.unit_declared,
                values,
            })
            .collect();
        Ok(Record {
            format: layout.format,
            name: name.map(str::to_owned),
            t,
            epoch_s,
            time_unit: unit,
            time_column: layout.time.clone(),
            lines: self.lines,
            channels,
            notes: layout.notes.clone(),
        })
    }

    /// The time unit: declared, else from the first time `t0` (a timestamp since 1970, or
    /// seconds); then the median step must be a plausible accelerometer's.
    fn time_unit(&self, t0: f64, clock: bool) -> Result<TimeUnit, InputError> {
        let declared = self.layout.time_unit;
        let first_field = || self.at(self.lines[0], &self.layout.time);
        let unit = match declared {
            Some(u) => u,
            None if clock => TimeUnit::Seconds,
            None if t0.abs() >= EPOCH_THRESHOLD => TimeUnit::ALL
                .into_iter()
                .find(|u| (EPOCH_WINDOW_S.0..=EPOCH_WINDOW_S.1).contains(&(t0 * u.seconds())))
                .ok_or_else(|| {
                    InputError::new(
                        first_field(),
                        msg!(
                            "the first time {t0} cannot be seconds from the start, nor a \
                             timestamp since 1970 in s, ms, µs or ns (2000–2100)",
                            t0 = t0
                        ),
                    )
                })?,
            None => TimeUnit::Seconds,
        };
        let mut steps: Vec<f64> = self.rel.windows(2).map(|w| w[1] - w[0]).collect();
        let median = super::resample::median(&mut steps);
        let step_s = median * unit.seconds();
        if (STEP_RANGE_S.0..=STEP_RANGE_S.1).contains(&step_s) {
            return Ok(unit);
        }
        let hint = if declared.is_some() {
            msg!("check the unit in the header")
        } else {
            msg!(
                "if the times are not in {unit}, declare the unit in the header, e.g. 'time (ms)' \
                 or 't_ms'",
                unit = unit.symbol()
            )
        };
        Err(InputError::new(
            first_field(),
            msg!(
                "a median time step of {median} {symbol} (one sample every {step_s} s) cannot be \
                 an accelerometer's time in seconds: {hint}",
                median = median,
                symbol = unit.symbol(),
                step_s = format!("{:.3e}", step_s),
                hint => hint
            ),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clock_times() {
        assert_eq!(parse_clock("12:03:04.5"), Some(43384.5));
        assert_eq!(parse_clock("12:03:04:250"), Some(43384.25));
        assert_eq!(parse_clock("1:03:04"), Some(3784.0));
        assert_eq!(parse_clock("12:3:04"), None);
        assert_eq!(parse_clock("12:03"), None);
        assert_eq!(parse_clock("aa:bb:cc"), None);
        assert_eq!(parse_clock("25:00:00"), None);
    }

    #[test]
    fn sensor_logger_ns_are_exact() {
        let text = "time,seconds_elapsed,z,y,x\n\
                    1698241234567890123,0,0,0,0\n\
                    1698241234577890123,0.01,0,0,0\n";
        let r = read_record(text, Some("Accelerometer.csv"), None).unwrap();
        assert_eq!(r.time_unit, TimeUnit::Nanoseconds);
        assert_eq!(r.t, vec![0.0, 0.01]);
        let e = r.epoch_s.unwrap();
        assert!((e - 1_698_241_234.567_890_1).abs() < 1e-6, "{e}");
    }

    #[test]
    fn rows_beyond_the_bound_are_refused_at_their_line() {
        let text = "t,a\n0,1\n0.01,2\n0.02,3\n0.03,4\n";
        assert_eq!(read_at_most(text, None, None, 4).unwrap().t.len(), 4);
        let e = read_at_most(text, Some("f.csv"), None, 3).unwrap_err();
        assert_eq!(e.field, "f.csv: csv line 5");
        assert!(e.message.contains("more than 3 samples"), "{e}");
    }

    #[test]
    fn implausible_times_are_refused() {
        // ms without a unit: steps of 10 "s"
        let e = read_record("t,a\n0,1\n10,2\n20,3\n", Some("f.csv"), None).unwrap_err();
        assert_eq!(e.field, "f.csv: csv line 2, column 1 (t)");
        assert!(e.message.contains("cannot be"), "{e}");
        // a huge first time that is no timestamp
        let e = read_record("t,a\n1e25,1\n2e25,2\n", None, None).unwrap_err();
        assert!(e.message.contains("since 1970"), "{e}");
        // declared ms is fine
        let r = read_record("time (ms),a\n0,1\n10,2\n20,3\n", None, None).unwrap();
        assert_eq!(r.t, vec![0.0, 0.01, 0.02]);
    }
}
