//! Which columns of a record's header are the time and the accelerations, in which units,
//! and which app wrote it.
//!
//! Header cells are split into a name and a unit: `"Acceleration x (m/s^2)"` → name
//! `acceleration x`, unit `m/s^2` (a trailing `(…)` or `[…]`). Names are compared
//! case-insensitively, word by word (words split at spaces, `_`, `-`, `.`, `/`).
//!
//! - Time: the first cell whose unit is a time unit (`s`, `ms`, `us`/`µs`, `ns`: phyphox's
//!   `Time (s)`, in any language), or whose name is `t`, `time`, `timestamp`, `elapsed`,
//!   `seconds_elapsed`, optionally with a unit word (`t_s`, `time_ms`, `time_ns`). Without a
//!   declared unit the unit comes from the values (see [`super::extract`]).
//! - Axes: cells whose last word is `x`, `y` or `z` and whose other words are acceleration
//!   words (`a`, `acc`, `accel`, `acceleration`, `linear`, `total`, `user`, `g`, `gf`) or who
//!   declare an acceleration unit (`Beschleunigung x (m/s^2)`); also one-word `ax`, `accx`,
//!   `gfx`. All three of x, y, z are needed for a three-axis record.
//! - Single column: `a` (`acc`, `accel`, `acceleration`), or the column named by
//!   `--column`; a file without a header is `t,a` in its first two columns.
//! - Acceleration units: `m/s^2` (`m/s²`, `m/s2`, `m s^-2`) ×1, `g` ×9.80665, `mg`
//!   ×0.00980665, `cm/s^2` (`gal`) ×0.01; a `g`/`gF` word or prefix (`gFx`) means g. A cell
//!   without a unit is m/s² (Sensor Logger's `x,y,z`, the generic forms). Any other unit is
//!   refused, and so is a value beyond ±10⁵ m/s² (see [`super::extract`]).

use serde::Serialize;

use crate::error::InputError;
use crate::message::Message;
use crate::msg;
use crate::text::sheet::{Header, shown};

/// Standard gravity g₀ (m/s²), ISO 80000-3: the factor of g-unit records.
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// The app or layout a record was read as.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SourceFormat {
    /// phyphox "Raw Data.csv": `"Time (s)","Acceleration x (m/s^2)",…` (any of its CSV
    /// variants).
    Phyphox,
    /// Sensor Logger `Accelerometer.csv` / `TotalAcceleration.csv`:
    /// `time,seconds_elapsed,z,y,x`, `time` in ns since the epoch.
    SensorLogger,
    /// Physics Toolbox Suite g-force meter: `time,gFx,gFy,gFz,TgF` in g.
    PhysicsToolbox,
    /// A header with a time column and x, y, z acceleration columns.
    GenericXyz,
    /// `t,a` (with a header) or two columns without a header.
    GenericSingle,
    /// One column chosen by name (`--column NAME`).
    Column,
}

impl SourceFormat {
    /// A short description for text output.
    pub fn label(&self) -> &'static str {
        match self {
            SourceFormat::Phyphox => "phyphox",
            SourceFormat::SensorLogger => "Sensor Logger",
            SourceFormat::PhysicsToolbox => "Physics Toolbox (g-force)",
            SourceFormat::GenericXyz => "t,x,y,z",
            SourceFormat::GenericSingle => "t,a",
            SourceFormat::Column => "named column",
        }
    }
}

/// A unit of the time column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TimeUnit {
    /// Seconds.
    Seconds,
    /// Milliseconds.
    Milliseconds,
    /// Microseconds.
    Microseconds,
    /// Nanoseconds.
    Nanoseconds,
}

impl TimeUnit {
    /// Seconds per unit.
    pub fn seconds(&self) -> f64 {
        match self {
            TimeUnit::Seconds => 1.0,
            TimeUnit::Milliseconds => 1e-3,
            TimeUnit::Microseconds => 1e-6,
            TimeUnit::Nanoseconds => 1e-9,
        }
    }

    /// The unit's symbol.
    pub fn symbol(&self) -> &'static str {
        match self {
            TimeUnit::Seconds => "s",
            TimeUnit::Milliseconds => "ms",
            TimeUnit::Microseconds => "µs",
            TimeUnit::Nanoseconds => "ns",
        }
    }

    /// All units, largest first.
    pub const ALL: [TimeUnit; 4] = [
        TimeUnit::Seconds,
        TimeUnit::Milliseconds,
        TimeUnit::Microseconds,
        TimeUnit::Nanoseconds,
    ];
}

/// A column of the file: its index (from 0) and its label for messages.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// Index of the cell in a row (from 0).
    pub index: usize,
    /// The header cell, or `t`/`a` for a file without a header.
    pub label: String,
}

impl Column {
    /// `column N (label)`, N from 1, for messages.
    pub fn describe(&self) -> String {
        format!("column {} ({})", self.index + 1, self.label)
    }
}

/// An acceleration channel: where it is and how to get m/s².
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// `x`, `y`, `z`, or the single column's name.
    pub name: String,
    /// Where it is in the file.
    pub column: Column,
    /// Factor to m/s² (1 for m/s², 9.80665 for g).
    pub scale: f64,
    /// True if the header declared the unit (a `(…)` unit or a g-word).
    pub unit_declared: bool,
}

/// The result of reading a header: format, time column and unit, channels, notes.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Which app or layout.
    pub format: SourceFormat,
    /// The time column.
    pub time: Column,
    /// The time unit if the header declares it; `None` = decided from the values.
    pub time_unit: Option<TimeUnit>,
    /// One channel, or three (x, y, z in that order).
    pub channels: Vec<Channel>,
    /// Remarks for the report's warnings (e.g. ignored columns).
    pub notes: Vec<Message>,
}

/// A header cell split into words and unit.
struct Cell<'h> {
    raw: &'h str,
    words: Vec<String>,
    unit: Option<String>,
}

impl<'h> Cell<'h> {
    fn new(raw: &'h str) -> Self {
        let t = raw.trim();
        let (name, unit) = split_unit(t);
        let words = name
            .split(|c: char| !c.is_alphanumeric())
            .filter(|w| !w.is_empty())
            .map(str::to_lowercase)
            .collect();
        Cell {
            raw: t,
            words,
            unit: unit.map(str::to_owned),
        }
    }

    fn column(&self, index: usize) -> Column {
        Column {
            index,
            label: shown(self.raw),
        }
    }
}

/// `"Time (s)"` → (`"Time"`, `Some("s")`); also `[…]`.
fn split_unit(t: &str) -> (&str, Option<&str>) {
    for (open, close) in [('(', ')'), ('[', ']')] {
        if t.ends_with(close)
            && let Some(i) = t.rfind(open)
        {
            let unit = t[i + open.len_utf8()..t.len() - close.len_utf8()].trim();
            return (t[..i].trim(), Some(unit));
        }
    }
    (t, None)
}

fn time_unit_symbol(s: &str) -> Option<TimeUnit> {
    match s.trim().to_lowercase().as_str() {
        "s" | "sec" | "secs" | "second" | "seconds" => Some(TimeUnit::Seconds),
        "ms" | "msec" | "millisecond" | "milliseconds" => Some(TimeUnit::Milliseconds),
        "us" | "µs" | "μs" | "usec" | "microseconds" => Some(TimeUnit::Microseconds),
        "ns" | "nsec" | "nanoseconds" => Some(TimeUnit::Nanoseconds),
        _ => None,
    }
}

/// Is `cell` a time column? `Some(Ok(unit))` if so (unit `None` = from the values),
/// `Some(Err(..))` for a time name with an unknown unit, `None` otherwise.
fn time_of(cell: &Cell) -> Option<Result<Option<TimeUnit>, Message>> {
    let w: Vec<&str> = cell.words.iter().map(String::as_str).collect();
    let time_name = matches!(
        w.as_slice(),
        ["t" | "time" | "timestamp" | "elapsed", ..] | ["seconds", "elapsed"]
    );
    if let Some(unit) = &cell.unit {
        if let Some(u) = time_unit_symbol(unit) {
            return Some(Ok(Some(u)));
        }
        if time_name {
            return Some(Err(msg!(
                "unknown time unit '{unit}' (s, ms, us or ns are read)",
                unit = shown(unit)
            )));
        }
        return None;
    }
    match w.as_slice() {
        ["seconds", "elapsed"] => Some(Ok(Some(TimeUnit::Seconds))),
        ["t" | "time" | "timestamp" | "elapsed"] => Some(Ok(None)),
        ["t" | "time" | "timestamp" | "elapsed", u] => time_unit_symbol(u).map(|u| Ok(Some(u))),
        _ => None,
    }
}

const ACCEL_WORDS: [&str; 11] = [
    "a",
    "acc",
    "accel",
    "acceleration",
    "accelerometer",
    "linear",
    "total",
    "user",
    "g",
    "gf",
    "gforce",
];

fn axis_letter(w: &str) -> Option<usize> {
    match w {
        "x" => Some(0),
        "y" => Some(1),
        "z" => Some(2),
        _ => None,
    }
}

/// Is `cell` an x/y/z acceleration? Returns the axis (0, 1, 2) and whether the words say g.
fn axis_of(cell: &Cell) -> Option<(usize, bool)> {
    let (last, rest) = cell.words.split_last()?;
    let g_word = |w: &str| w == "g" || w == "gf" || w == "gforce";
    if let Some(axis) = axis_letter(last) {
        let declared_accel = cell
            .unit
            .as_deref()
            .is_some_and(|u| accel_scale(u).is_some());
        let fillers = rest.iter().all(|w| ACCEL_WORDS.contains(&w.as_str()));
        if rest.is_empty() || fillers || declared_accel {
            return Some((axis, rest.iter().any(|w| g_word(w))));
        }
        return None;
    }
    if !rest.is_empty() {
        return None;
    }
    // one word: a prefix and the axis letter (ax, accx, gfx)
    let mut chars = last.chars();
    let letter = chars.next_back()?;
    let prefix = chars.as_str();
    let axis = axis_letter(letter.encode_utf8(&mut [0; 4]))?;
    ["a", "acc", "accel", "g", "gf"]
        .contains(&prefix)
        .then_some((axis, g_word(prefix)))
}

/// Factor to m/s² of an acceleration unit, `None` if unknown.
pub fn accel_scale(unit: &str) -> Option<f64> {
    let u: String = unit
        .chars()
        .filter(|c| !c.is_whitespace() && *c != '·' && *c != '*' && *c != '⋅')
        .collect::<String>()
        .to_lowercase()
        .replace('²', "^2")
        .replace("⁻", "^-")
        .replace("^-^2", "^-2");
    match u.as_str() {
        "m/s^2" | "m/s2" | "m/s/s" | "ms^-2" | "m/sec^2" | "m/sec2" => Some(1.0),
        "g" | "gee" | "g0" => Some(STANDARD_GRAVITY),
        "mg" => Some(STANDARD_GRAVITY * 1e-3),
        "cm/s^2" | "cm/s2" | "gal" => Some(1e-2),
        _ => None,
    }
}

fn is_single_name(cell: &Cell) -> bool {
    matches!(
        cell.words
            .iter()
            .map(String::as_str)
            .collect::<Vec<_>>()
            .as_slice(),
        ["a" | "acc" | "accel" | "acceleration"]
    )
}

/// The header's cells with what messages need.
struct Cells<'h> {
    cells: Vec<Cell<'h>>,
    line: usize,
    field: &'h dyn Fn(usize) -> String,
}

impl<'h> Cells<'h> {
    fn new(header: &'h Header, field: &'h dyn Fn(usize) -> String) -> Self {
        Self {
            cells: header.cells.iter().map(|c| Cell::new(c)).collect(),
            line: header.line,
            field,
        }
    }

    /// The error field of the header's cell `i`.
    fn at(&self, i: usize) -> String {
        format!(
            "{}, {}",
            (self.field)(self.line),
            self.cells[i].column(i).describe()
        )
    }

    fn listing(&self) -> String {
        self.cells
            .iter()
            .map(|c| shown(c.raw))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The first time column and its declared unit.
    fn time(&self) -> Result<(Column, Option<TimeUnit>), InputError> {
        for (i, c) in self.cells.iter().enumerate() {
            match time_of(c) {
                Some(Ok(unit)) => return Ok((c.column(i), unit)),
                Some(Err(m)) => return Err(InputError::new(self.at(i), m)),
                None => {}
            }
        }
        Err(InputError::new(
            (self.field)(self.line),
            msg!(
                "no time column 't' in the header ({listing}): name it t, time, t_s or 'Time (s)'",
                listing = self.listing()
            ),
        ))
    }

    /// Channel `name` from cell `i`, its unit from the cell (`g_words`: the name says g).
    fn channel(&self, i: usize, name: &str, g_words: bool) -> Result<Channel, InputError> {
        let (scale, unit_declared) = match &self.cells[i].unit {
            Some(u) => (
                accel_scale(u).ok_or_else(|| {
                    InputError::new(
                        self.at(i),
                        msg!(
                            "unknown acceleration unit '{value}' (m/s^2, g, mg or cm/s^2 are read)",
                            value = shown(u)
                        ),
                    )
                })?,
                true,
            ),
            None if g_words => (STANDARD_GRAVITY, true),
            None => (1.0, false),
        };
        Ok(Channel {
            name: name.to_owned(),
            column: self.cells[i].column(i),
            scale,
            unit_declared,
        })
    }

    /// The column named `name` (`--column`): exact, then any case, then without its unit.
    fn named(&self, name: &str, time: &Column) -> Result<Channel, InputError> {
        let c = &self.cells;
        let i = c
            .iter()
            .position(|c| c.raw == name)
            .or_else(|| c.iter().position(|c| c.raw.eq_ignore_ascii_case(name)))
            .or_else(|| {
                c.iter()
                    .position(|c| split_unit(c.raw).0.eq_ignore_ascii_case(name.trim()))
            })
            .ok_or_else(|| {
                InputError::new(
                    "--column",
                    msg!(
                        "no column '{value}' in the header ({listing})",
                        value = shown(name),
                        listing = self.listing()
                    ),
                )
            })?;
        if i == time.index {
            return Err(InputError::new(
                "--column",
                msg!("'{value}' is the time column", value = shown(name)),
            ));
        }
        self.channel(i, name, axis_of(&c[i]).is_some_and(|(_, g)| g))
    }

    /// The first x, y and z acceleration cells (index, g-words), other than the time.
    fn axes(&self, time: &Column) -> [Option<(usize, bool)>; 3] {
        let mut axes = [None; 3];
        for (i, c) in self.cells.iter().enumerate() {
            if i == time.index {
                continue;
            }
            if let Some((a, g)) = axis_of(c)
                && axes[a].is_none()
            {
                axes[a] = Some((i, g));
            }
        }
        axes
    }

    /// The refusal of a header without accelerations.
    fn no_accelerations(&self, axes: [Option<(usize, bool)>; 3]) -> InputError {
        let found: Vec<&str> = ["x", "y", "z"]
            .into_iter()
            .zip(axes)
            .filter_map(|(n, a)| a.map(|_| n))
            .collect();
        let found = if found.is_empty() {
            Message::verbatim("")
        } else {
            msg!(" (found only {axes})", axes = found.join(", "))
        };
        InputError::new(
            (self.field)(self.line),
            msg!(
                "no acceleration columns x, y, z or a{found} in the header ({listing}); name one with \
                 --column NAME",
                found => found,
                listing = self.listing()
            ),
        )
    }
}

/// True if `header` names a time column by the rule of [`layout`] (a time unit such as
/// `Time (s)`, or a name `t`, `time`, `timestamp`, `elapsed`, `seconds_elapsed`, `t_s`, …),
/// even one with an unknown unit (which [`layout`] then refuses, naming the column). A road
/// profile (`x,z_left[,z_right]`) has none: this is how the page tells the two apart.
pub fn names_time(header: &Header) -> bool {
    header
        .cells
        .iter()
        .any(|c| time_of(&Cell::new(c)).is_some())
}

/// Reads the layout from the header (or its absence: `first_len` cells in the first row).
/// `column` is `--column NAME`. `field` builds error fields for a line.
pub fn layout(
    header: Option<&Header>,
    first_len: usize,
    column: Option<&str>,
    field: &dyn Fn(usize) -> String,
) -> Result<Layout, InputError> {
    let Some(header) = header else {
        return headerless(first_len, column);
    };
    let cells = Cells::new(header, field);
    let (time, time_unit) = cells.time()?;
    let layout = |format, channels| Layout {
        format,
        time: time.clone(),
        time_unit,
        channels,
        notes: Vec::new(),
    };
    if let Some(name) = column {
        return Ok(layout(
            SourceFormat::Column,
            vec![cells.named(name, &time)?],
        ));
    }
    let axes = cells.axes(&time);
    if let [Some(x), Some(y), Some(z)] = axes {
        let channels = ["x", "y", "z"]
            .into_iter()
            .zip([x, y, z])
            .map(|(name, (i, g))| cells.channel(i, name, g))
            .collect::<Result<Vec<_>, _>>()?;
        let format = format_of(&cells.cells, &time, &channels);
        return Ok(layout(format, channels));
    }
    if let Some(i) = cells.cells.iter().position(is_single_name) {
        let channel = cells.channel(i, "a", false)?;
        return Ok(layout(SourceFormat::GenericSingle, vec![channel]));
    }
    Err(cells.no_accelerations(axes))
}

fn headerless(first_len: usize, column: Option<&str>) -> Result<Layout, InputError> {
    if let Some(name) = column
        && name != "a"
    {
        return Err(InputError::new(
            "--column",
            msg!(
                "the file has no header line, so there is no column '{name}'",
                name = name
            ),
        ));
    }
    let mut notes = Vec::new();
    if first_len > 2 {
        notes.push(msg!(
            "no header line: column 1 is read as t (s) and column 2 as a (m/s²); the other \
             {value} columns are ignored (a header t,x,y,z gives three axes)",
            value = first_len - 2
        ));
    }
    Ok(Layout {
        format: if column.is_some() {
            SourceFormat::Column
        } else {
            SourceFormat::GenericSingle
        },
        time: Column {
            index: 0,
            label: "t".into(),
        },
        time_unit: None,
        channels: vec![Channel {
            name: "a".into(),
            column: Column {
                index: 1,
                label: "a".into(),
            },
            scale: 1.0,
            unit_declared: false,
        }],
        notes,
    })
}

fn format_of(cells: &[Cell], time: &Column, channels: &[Channel]) -> SourceFormat {
    let words = |c: &Channel| cells[c.column.index].words.join(" ");
    if channels
        .iter()
        .zip(["gfx", "gfy", "gfz"])
        .all(|(c, w)| words(c) == w)
    {
        return SourceFormat::PhysicsToolbox;
    }
    let has_elapsed = cells.iter().any(|c| c.words == ["seconds", "elapsed"]);
    if has_elapsed
        && channels
            .iter()
            .all(|c| cells[c.column.index].words.len() == 1 && cells[c.column.index].unit.is_none())
    {
        return SourceFormat::SensorLogger;
    }
    let time_cell = &cells[time.index];
    let time_in_s = time_cell
        .unit
        .as_deref()
        .and_then(time_unit_symbol)
        .is_some();
    let axes_in_ms2 = channels.iter().all(|c| {
        cells[c.column.index]
            .unit
            .as_deref()
            .is_some_and(|u| accel_scale(u) == Some(1.0))
            && cells[c.column.index].words.len() > 1
    });
    if time_in_s && axes_in_ms2 && time_cell.raw.contains('(') {
        return SourceFormat::Phyphox;
    }
    SourceFormat::GenericXyz
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header(cells: &[&str]) -> Header {
        Header {
            line: 1,
            cells: cells.iter().map(|c| c.to_string()).collect(),
        }
    }

    fn lay(cells: &[&str]) -> Result<Layout, InputError> {
        layout(Some(&header(cells)), cells.len(), None, &|l| {
            format!("csv line {l}")
        })
    }

    #[test]
    fn app_headers() {
        let p = lay(&[
            "Time (s)",
            "Acceleration x (m/s^2)",
            "Acceleration y (m/s^2)",
            "Acceleration z (m/s^2)",
            "Absolute acceleration (m/s^2)",
        ])
        .unwrap();
        assert_eq!(p.format, SourceFormat::Phyphox);
        assert_eq!(p.time_unit, Some(TimeUnit::Seconds));
        assert_eq!(
            p.channels
                .iter()
                .map(|c| c.column.index)
                .collect::<Vec<_>>(),
            [1, 2, 3]
        );
        let s = lay(&["time", "seconds_elapsed", "z", "y", "x"]).unwrap();
        assert_eq!(s.format, SourceFormat::SensorLogger);
        assert_eq!((s.time.index, s.time_unit), (0, None));
        assert_eq!(
            s.channels
                .iter()
                .map(|c| c.column.index)
                .collect::<Vec<_>>(),
            [4, 3, 2]
        );
        let t = lay(&["time", "gFx", "gFy", "gFz", "TgF"]).unwrap();
        assert_eq!(t.format, SourceFormat::PhysicsToolbox);
        assert!(t.channels.iter().all(|c| c.scale == STANDARD_GRAVITY));
        let de = lay(&[
            "Zeit (s)",
            "Beschleunigung x (m/s^2)",
            "Beschleunigung y (m/s^2)",
            "Beschleunigung z (m/s^2)",
        ])
        .unwrap();
        assert_eq!(de.format, SourceFormat::Phyphox);
        let g = lay(&["t_ms", "ax (g)", "ay (g)", "az (g)"]).unwrap();
        assert_eq!(g.time_unit, Some(TimeUnit::Milliseconds));
        assert_eq!(g.format, SourceFormat::GenericXyz);
        assert!(
            g.channels
                .iter()
                .all(|c| c.scale == STANDARD_GRAVITY && c.unit_declared)
        );
    }

    #[test]
    fn refusals_name_the_column() {
        let e = lay(&["t", "x (ft/s^2)", "y", "z"]).unwrap_err();
        assert_eq!(e.field, "csv line 1, column 2 (x (ft/s^2))");
        let e = lay(&["time (min)", "a"]).unwrap_err();
        assert!(e.field.contains("column 1"), "{e}");
        let e = lay(&["x_seat", "a_seat"]).unwrap_err();
        assert!(e.message.contains("no time column"), "{e}");
        let e = lay(&["t", "x_seat", "a_seat"]).unwrap_err();
        assert!(e.message.contains("--column"), "{e}");
        let e = lay(&["t", "x", "z"]).unwrap_err();
        assert!(e.message.contains("found only x, z"), "{e}");
    }

    #[test]
    fn simulate_header_is_not_three_axes() {
        // x_seat … are displacements of `ridelab simulate`, not axes
        let e = lay(&["t", "x_seat", "x_body", "v_seat", "a_seat"]).unwrap_err();
        assert!(e.message.contains("no acceleration columns"));
        let c = layout(
            Some(&header(&["t", "x_seat", "a_seat"])),
            3,
            Some("a_seat"),
            &|l| format!("csv line {l}"),
        )
        .unwrap();
        assert_eq!(c.channels[0].column.index, 2);
        assert_eq!(c.format, SourceFormat::Column);
        let e = layout(Some(&header(&["t", "a"])), 2, Some("t"), &|l| {
            format!("{l}")
        })
        .unwrap_err();
        assert_eq!(e.field, "--column");
    }

    #[test]
    fn units() {
        assert_eq!(accel_scale("m/s²"), Some(1.0));
        assert_eq!(accel_scale("m s^-2"), Some(1.0));
        assert_eq!(accel_scale("m·s⁻²"), Some(1.0));
        assert_eq!(accel_scale("G"), Some(STANDARD_GRAVITY));
        assert_eq!(accel_scale("ft/s^2"), None);
    }
}
