//! Results of a run: the stored time histories ([`Response`]) and the on-the-fly summary
//! ([`Summary`]: peaks and their times, seat comfort, lift-off warnings).

use std::io::{self, Write};

use serde::Serialize;
use serde::ser::SerializeMap;

use crate::analysis::comfort::{Comfort, ComfortMeter};
use crate::analysis::weighting::Weighting;
use crate::error::InputError;
use crate::model::vehicle::CORNERS;
use crate::pipeline::simulate::{COL_A, COL_ELEMENT, COL_X, COLUMNS, NCOL, Observer, Plan};

/// Every row of a run, stored row-major; memory is `rows × 42 × 8` bytes, reserved once.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Response {
    /// Time step (s).
    pub dt: f64,
    /// Vehicle speed of the run (m/s).
    pub speed: f64,
    /// Row-major data, [`NCOL`] values per row in [`COLUMNS`] order.
    pub data: Vec<f64>,
}

impl Observer for Response {
    fn start(&mut self, plan: &Plan) {
        self.dt = plan.dt;
        self.speed = plan.speed;
        self.data.clear();
        self.data.reserve_exact((plan.steps as usize + 1) * NCOL);
    }
    fn observe(&mut self, row: &[f64; NCOL]) {
        self.data.extend_from_slice(row);
    }
}

impl Response {
    /// Number of rows (steps + 1).
    pub fn len(&self) -> usize {
        self.data.len() / NCOL
    }

    /// Whether no row is stored.
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    /// Row `i`.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i * NCOL..(i + 1) * NCOL]
    }

    /// The values of column `c` (an index into [`COLUMNS`]).
    pub fn column(&self, c: usize) -> impl ExactSizeIterator<Item = f64> + '_ {
        self.data.chunks_exact(NCOL).map(move |r| r[c])
    }

    /// The values of the column named `name`, if it exists.
    pub fn column_by_name(&self, name: &str) -> Option<Vec<f64>> {
        crate::pipeline::simulate::column_index(name).map(|c| self.column(c).collect())
    }

    /// Writes the CSV: the header of [`COLUMNS`], then one line per row (SI units, rad).
    pub fn write_csv<W: Write>(&self, mut w: W) -> io::Result<()> {
        writeln!(w, "{}", COLUMNS.join(","))?;
        let mut line = String::with_capacity(NCOL * 24);
        for r in self.data.chunks_exact(NCOL) {
            line.clear();
            for (i, v) in r.iter().enumerate() {
                if i > 0 {
                    line.push(',');
                }
                push_number(&mut line, *v);
            }
            line.push('\n');
            w.write_all(line.as_bytes())?;
        }
        Ok(())
    }

    /// The CSV as a string.
    pub fn to_csv(&self) -> String {
        let mut out = Vec::new();
        // Writing to a Vec cannot fail.
        let _ = self.write_csv(&mut out);
        String::from_utf8(out).unwrap_or_default()
    }
}

fn push_number(s: &mut String, v: f64) {
    use std::fmt::Write as _;
    // Shortest representation that round-trips exactly.
    let _ = write!(s, "{v:e}");
}

/// A peak: largest |value| of a column and when it happened.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Peak {
    /// Largest absolute value (column's unit).
    pub value: f64,
    /// Time of the peak (s).
    pub time: f64,
}

/// Peaks of every column but `t`, serialised as `{column: value}` in column order.
#[derive(Debug, Clone, PartialEq)]
pub struct Peaks(pub [Peak; NCOL - 1]);

impl Peaks {
    /// The peak of a column by name.
    pub fn get(&self, name: &str) -> Option<Peak> {
        crate::pipeline::simulate::column_index(name)
            .filter(|&i| i > 0)
            .map(|i| self.0[i - 1])
    }
}

impl Serialize for Peaks {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(NCOL - 1))?;
        for (i, p) in self.0.iter().enumerate() {
            m.serialize_entry(COLUMNS[i + 1], &p.value)?;
        }
        m.end()
    }
}

/// The times of the peaks, serialised as `{column: time}`.
#[derive(Debug, Clone, PartialEq)]
pub struct PeakTimes<'a>(&'a Peaks);

impl Serialize for PeakTimes<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(NCOL - 1))?;
        for (i, p) in self.0.0.iter().enumerate() {
            m.serialize_entry(COLUMNS[i + 1], &p.time)?;
        }
        m.end()
    }
}

/// Accumulates peaks, the seat's ISO 2631-1 comfort and tyre lift-off while a run goes.
#[derive(Debug, Clone)]
pub struct Summary {
    peak_value: [f64; NCOL - 1],
    peak_time: [f64; NCOL - 1],
    meter: Option<ComfortMeter>,
    static_loads: [f64; 4],
    lift_first: [Option<f64>; 4],
    lift_steps: [u64; 4],
    dt: f64,
    seat_stretch: [f64; 8],
    seat_travel: Peak,
}

impl Default for Summary {
    fn default() -> Self {
        Self::new()
    }
}

impl Summary {
    /// An empty summary; it starts with the run.
    pub fn new() -> Self {
        Self {
            peak_value: [0.0; NCOL - 1],
            peak_time: [0.0; NCOL - 1],
            meter: None,
            static_loads: [0.0; 4],
            lift_first: [None; 4],
            lift_steps: [0; 4],
            dt: 0.0,
            seat_stretch: [0.0; 8],
            seat_travel: Peak::default(),
        }
    }

    /// Peaks of every column but `t`.
    pub fn peaks(&self) -> Peaks {
        let mut p = [Peak::default(); NCOL - 1];
        for (i, pk) in p.iter_mut().enumerate() {
            *pk = Peak {
                value: self.peak_value[i],
                time: self.peak_time[i],
            };
        }
        Peaks(p)
    }

    /// Peak seat travel: |x_seat − seat attachment point on the body| (m).
    pub fn seat_travel(&self) -> Peak {
        self.seat_travel
    }

    /// ISO 2631-1 figures of the seat's vertical acceleration (Wk).
    pub fn seat_comfort(&self) -> Option<Comfort> {
        self.meter.as_ref().map(|m| m.finish())
    }

    /// Lift-off warnings, one per wheel that left the ground.
    pub fn warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        for ((corner, first), steps) in CORNERS.iter().zip(self.lift_first).zip(self.lift_steps) {
            if let Some(t) = first {
                out.push(format!(
                    "wheel_{corner} leaves the ground at t = {t:.4} s ({:.4} s airborne in all); the linear tyre cannot lift off, so the response from then on is not physical",
                    steps as f64 * self.dt
                ));
            }
        }
        out
    }
}

impl Observer for Summary {
    fn start(&mut self, plan: &Plan) {
        *self = Self::new();
        self.dt = plan.dt;
        self.static_loads = plan.static_tyre_loads;
        self.seat_stretch = plan.seat_stretch;
        self.meter = ComfortMeter::new(Weighting::Wk, plan.dt).ok();
    }

    #[inline(always)]
    fn observe(&mut self, row: &[f64; NCOL]) {
        let t = row[0];
        // Most steps raise no peak: find that out with one vectorisable pass first.
        let raised = self
            .peak_value
            .iter()
            .zip(&row[1..])
            .fold(false, |any, (p, v)| any | (v.abs() > *p));
        if raised {
            for ((p, pt), &v) in self
                .peak_value
                .iter_mut()
                .zip(&mut self.peak_time)
                .zip(&row[1..])
            {
                let a = v.abs();
                if a > *p {
                    *p = a;
                    *pt = t;
                }
            }
        }
        if let Some(m) = self.meter.as_mut() {
            m.push(row[COL_A]);
        }
        let travel: f64 = self
            .seat_stretch
            .iter()
            .zip(&row[COL_X..COL_X + 8])
            .map(|(b, x)| b * x)
            .sum();
        if travel.abs() > self.seat_travel.value {
            self.seat_travel = Peak {
                value: travel.abs(),
                time: t,
            };
        }
        for i in 0..4 {
            // Tyre force is tension-positive; the tyre lifts when the dynamic tension
            // exceeds the static compression.
            if row[COL_ELEMENT + 5 + i] > self.static_loads[i] {
                self.lift_steps[i] += 1;
                if self.lift_first[i].is_none() {
                    self.lift_first[i] = Some(t);
                }
            }
        }
    }
}

/// One run's summary as `ridelab report --format json` prints it (one entry of `runs`).
#[derive(Debug, Clone, Serialize)]
pub struct RunSummary {
    /// Road profile name.
    pub road: String,
    /// Speed (km/h).
    pub speed_kmh: f64,
    /// Time step used (s).
    pub dt: f64,
    /// Peak |value| of every CSV column but `t`.
    pub peaks: Peaks,
    /// Time (s) of each peak.
    pub peak_times: serde_json::Value,
    /// ISO 2631-1 figures of the seat.
    pub seat_comfort: Comfort,
    /// Peak seat travel |x_seat − seat attachment point| (m).
    pub seat_travel: f64,
    /// Lift-off and crest-factor warnings.
    pub warnings: Vec<String>,
}

impl RunSummary {
    /// Builds the record of a finished run; refused if the summary saw no run.
    pub fn new(
        road: &str,
        speed_kmh: f64,
        plan: &Plan,
        summary: &Summary,
    ) -> Result<Self, InputError> {
        let peaks = summary.peaks();
        let peak_times = serde_json::to_value(PeakTimes(&peaks)).unwrap_or_default();
        let seat_comfort = summary
            .seat_comfort()
            .ok_or_else(|| InputError::new("dt", "no run was recorded"))?;
        let mut warnings = summary.warnings();
        if let Some(w) = seat_comfort.crest_warning() {
            warnings.push(format!("seat: {w}"));
        }
        Ok(Self {
            road: road.to_owned(),
            speed_kmh,
            dt: plan.dt,
            peaks,
            peak_times,
            seat_comfort,
            seat_travel: summary.seat_travel().value,
            warnings,
        })
    }
}
