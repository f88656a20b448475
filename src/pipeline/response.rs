//! The stored time histories of a run ([`Response`]: every row, for the page's plots) and
//! the CSV of a run, stored ([`Response::write_csv`]) or streamed as the run goes
//! ([`CsvWriter`]: memory independent of the run's length).
//!
//! The summary of a run is in [`summary`](crate::pipeline::summary) (re-exported here).

use std::io::{self, Write};

use crate::limits::Footprint;
use crate::pipeline::plan::Plan;
use crate::pipeline::row::{COLUMNS, NCOL, Observer};

pub use crate::pipeline::summary::{
    EndStops, Peak, PeakTimes, Peaks, PerStop, PerWheel, RunSummary, StopStats, Summary,
};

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
    fn footprint(&self, plan: &Plan) -> Footprint {
        Footprint {
            rows_stored: plan.steps.saturating_add(1),
            window_samples: 0,
        }
    }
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

    /// The row at time `t` (s), interpolated linearly between the stored rows and clamped to
    /// the run; `None` for an empty response.
    pub fn row_at(&self, t: f64) -> Option<[f64; NCOL]> {
        let n = self.len();
        if n == 0 {
            return None;
        }
        let x = if self.dt > 0.0 && t.is_finite() {
            (t / self.dt).clamp(0.0, (n - 1) as f64)
        } else {
            0.0
        };
        let (i0, i1, f) = Self::bracket(x, n);
        let (a, b) = (self.row(i0), self.row(i1));
        let mut out = [0.0; NCOL];
        for (k, o) in out.iter_mut().enumerate() {
            *o = a[k] + (b[k] - a[k]) * f;
        }
        Some(out)
    }

    /// Column `col` at time `t` (s), interpolated linearly; `None` outside the run.
    pub fn value_at(&self, col: usize, t: f64) -> Option<f64> {
        let n = self.len();
        if n == 0 || self.dt <= 0.0 || !t.is_finite() || col >= NCOL {
            return None;
        }
        let x = t / self.dt;
        if x < 0.0 || x > (n - 1) as f64 {
            return None;
        }
        let (i0, i1, f) = Self::bracket(x, n);
        let (a, b) = (self.row(i0)[col], self.row(i1)[col]);
        Some(a + (b - a) * f)
    }

    /// The rows around fractional row index `x` (within 0 … n − 1) and the fraction between.
    fn bracket(x: f64, n: usize) -> (usize, usize, f64) {
        let i0 = (x.floor() as usize).min(n - 1);
        let i1 = (i0 + 1).min(n - 1);
        (i0, i1, x - i0 as f64)
    }

    /// The values of column `c` (an index into [`COLUMNS`]).
    pub fn column(&self, c: usize) -> impl ExactSizeIterator<Item = f64> + '_ {
        self.data.chunks_exact(NCOL).map(move |r| r[c])
    }

    /// The values of the column named `name`, if it exists.
    pub fn column_by_name(&self, name: &str) -> Option<Vec<f64>> {
        crate::pipeline::row::column_index(name).map(|c| self.column(c).collect())
    }

    /// Writes the CSV: the header of [`COLUMNS`], then one line per row (SI units, rad).
    pub fn write_csv<W: Write>(&self, mut w: W) -> io::Result<()> {
        writeln!(w, "{}", COLUMNS.join(","))?;
        let mut line = String::with_capacity(NCOL * 24);
        for r in self.data.chunks_exact(NCOL) {
            write_row(&mut w, &mut line, r)?;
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

/// Writes one CSV line of `row` through the scratch `line`.
fn write_row<W: Write>(w: &mut W, line: &mut String, row: &[f64]) -> io::Result<()> {
    line.clear();
    for (i, v) in row.iter().enumerate() {
        if i > 0 {
            line.push(',');
        }
        push_number(line, *v);
    }
    line.push('\n');
    w.write_all(line.as_bytes())
}

fn push_number(s: &mut String, v: f64) {
    use std::fmt::Write as _;
    // Shortest representation that round-trips exactly.
    let _ = write!(s, "{v:e}");
}

/// Writes the CSV of a run as it goes — the header at the start, one line per row — holding
/// nothing but one line: memory independent of the run's length. The first write error stops
/// the writing and is kept ([`CsvWriter::finish`] returns it); a closed pipe is one too.
#[derive(Debug)]
pub struct CsvWriter<W: Write> {
    out: W,
    line: String,
    error: Option<io::Error>,
    rows: u64,
}

impl<W: Write> CsvWriter<W> {
    /// A writer to `out` (wrap a file in a `BufWriter`).
    pub fn new(out: W) -> Self {
        Self {
            out,
            line: String::with_capacity(NCOL * 24),
            error: None,
            rows: 0,
        }
    }

    /// Rows written.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// Flushes and gives back the writer, or the first write error.
    pub fn finish(mut self) -> io::Result<W> {
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        self.out.flush()?;
        Ok(self.out)
    }

    fn record(&mut self, r: io::Result<()>) {
        if let Err(e) = r {
            self.error = Some(e);
        }
    }
}

impl<W: Write> Observer for CsvWriter<W> {
    fn start(&mut self, _plan: &Plan) {
        if self.error.is_none() {
            let r = writeln!(self.out, "{}", COLUMNS.join(","));
            self.record(r);
        }
    }

    fn observe(&mut self, row: &[f64; NCOL]) {
        if self.error.is_none() {
            let r = write_row(&mut self.out, &mut self.line, row);
            self.record(r);
            self.rows += 1;
        }
    }
}
