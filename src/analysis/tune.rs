//! The seat-tuning map's data: its settings ([`TuneSettings`]), the metric and how scenarios
//! combine, the computed map ([`TuneMap`]) and its best allowed cell. The runs that fill it are
//! in `pipeline::tune` (`TuneJob`, `tune`), above this folder.

use serde::Serialize;

use crate::analysis::comfort::Comfort;
use crate::error::InputError;
use crate::msg;

/// The seat figure the map shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Metric {
    /// Vibration dose value (m/s^1.75), ISO 2631-1 eq. (5).
    Vdv,
    /// Weighted r.m.s. acceleration a_w (m/s²).
    Aw,
    /// Maximum transient vibration value, 1 s running r.m.s. (m/s²).
    Mtvv,
    /// Peak unweighted seat acceleration (m/s²).
    Peak,
}

impl Metric {
    /// All metrics, VDV (the default) first.
    pub const ALL: [Metric; 4] = [Metric::Vdv, Metric::Aw, Metric::Mtvv, Metric::Peak];

    /// The CLI name.
    pub fn name(self) -> &'static str {
        match self {
            Metric::Vdv => "vdv",
            Metric::Aw => "aw",
            Metric::Mtvv => "mtvv",
            Metric::Peak => "peak",
        }
    }

    /// Parses `vdv`, `aw`, `mtvv` or `peak`; refusals name the field `metric`.
    pub fn from_name(text: &str) -> Result<Self, InputError> {
        Self::ALL
            .into_iter()
            .find(|m| m.name() == text.trim())
            .ok_or_else(|| {
                InputError::new(
                    "metric",
                    msg!("unknown metric '{text}' (vdv, aw, mtvv, peak)", text = text),
                )
            })
    }

    /// The metric's value from a seat's comfort figures.
    pub fn of_comfort(self, c: &Comfort) -> f64 {
        match self {
            Metric::Vdv => c.vdv,
            Metric::Aw => c.aw_rms,
            Metric::Mtvv => c.mtvv,
            Metric::Peak => c.peak,
        }
    }
}

/// How several scenarios (the paper's five speeds) combine into one cell value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Combine {
    /// The worst (largest) value and travel over the scenarios.
    Worst,
    /// The mean value; travel is still the worst.
    Mean,
}

impl Combine {
    /// The CLI name.
    pub fn name(self) -> &'static str {
        match self {
            Combine::Worst => "worst",
            Combine::Mean => "mean",
        }
    }

    /// Parses `worst` or `mean`; refusals name the field `combine`.
    pub fn from_name(text: &str) -> Result<Self, InputError> {
        match text.trim() {
            "worst" => Ok(Combine::Worst),
            "mean" => Ok(Combine::Mean),
            other => Err(InputError::new(
                "combine",
                msg!("unknown '{other}' (worst, mean)", other = other),
            )),
        }
    }
}

/// A range `MIN:MAX` of two numbers for `field` (checked as a range by
/// [`TuneSettings::validate`]), e.g. `2000:40000`.
pub fn parse_range(field: &str, text: &str) -> Result<(f64, f64), InputError> {
    let (lo, hi) = text.split_once(':').ok_or_else(|| {
        InputError::new(
            field,
            msg!("'{text}' is not MIN:MAX (e.g. 2000:40000)", text = text),
        )
    })?;
    let num = |t: &str| {
        t.trim().parse::<f64>().map_err(|_| {
            InputError::new(
                field,
                msg!(
                    "'{trim}' in '{text}' is not a number",
                    trim = t.trim(),
                    text = text
                ),
            )
        })
    };
    Ok((num(lo)?, num(hi)?))
}

/// Settings of a tuning map. Defaults: 2 000–40 000 N/m × 100–4 000 N·s/m, 32 × 32, VDV,
/// travel limit 0.05 m, worst over the scenarios.
#[derive(Debug, Clone, PartialEq)]
pub struct TuneSettings {
    /// Seat stiffness range (N/m), log-spaced.
    pub k_range: (f64, f64),
    /// Seat damping range (N·s/m), log-spaced.
    pub c_range: (f64, f64),
    /// Cells per axis.
    pub grid: usize,
    /// The metric.
    pub metric: Metric,
    /// Largest allowed seat travel (m).
    pub travel_limit: f64,
    /// How scenarios combine.
    pub combine: Combine,
}

impl Default for TuneSettings {
    fn default() -> Self {
        Self {
            k_range: (2000.0, 40_000.0),
            c_range: (100.0, 4000.0),
            grid: 32,
            metric: Metric::Vdv,
            travel_limit: 0.05,
            combine: Combine::Worst,
        }
    }
}

impl TuneSettings {
    /// Checks the settings, naming the offending field.
    pub fn validate(&self) -> Result<(), InputError> {
        for (name, (lo, hi)) in [("k_seat", self.k_range), ("c_seat", self.c_range)] {
            if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo) {
                return Err(InputError::new(
                    name,
                    msg!(
                        "range must satisfy 0 < min < max (got {lo} – {hi})",
                        lo = lo,
                        hi = hi
                    ),
                ));
            }
        }
        let max = crate::limits::MAX_TUNE_GRID;
        if !(2..=max).contains(&self.grid) {
            return Err(InputError::new(
                "grid",
                msg!(
                    "must be between 2 and {max} (got {grid})",
                    max = max,
                    grid = self.grid
                ),
            ));
        }
        crate::error::require_positive("travel_limit", self.travel_limit)?;
        Ok(())
    }

    /// The log-spaced axis values between `lo` and `hi`.
    pub fn axis(&self, (lo, hi): (f64, f64)) -> Vec<f64> {
        let n = self.grid;
        (0..n)
            .map(|i| lo * ((hi / lo).ln() * i as f64 / (n - 1) as f64).exp())
            .collect()
    }
}

/// The best allowed cell.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Best {
    /// Seat stiffness (N/m).
    pub k_seat: f64,
    /// Seat damping (N·s/m).
    pub c_seat: f64,
    /// Metric value.
    pub value: f64,
    /// Peak seat travel (m).
    pub travel: f64,
    /// Whether the cell lies on the grid's edge: the optimum may then lie outside the ranges
    /// searched (widen them to find it).
    pub on_edge: bool,
    /// Which ends of the ranges the cell lies on (`on_edge` is any of them).
    pub edges: Edges,
}

/// The ends of the searched ranges a cell lies on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct Edges {
    /// At the lowest seat stiffness searched.
    pub k_seat_low: bool,
    /// At the highest seat stiffness searched.
    pub k_seat_high: bool,
    /// At the lowest seat damping searched.
    pub c_seat_low: bool,
    /// At the highest seat damping searched.
    pub c_seat_high: bool,
}

impl Edges {
    /// The edges of cell (`i`, `j`) of an `n` × `m` grid.
    pub fn of_cell(i: usize, j: usize, n: usize, m: usize) -> Self {
        Self {
            k_seat_low: i == 0,
            k_seat_high: i + 1 == n,
            c_seat_low: j == 0,
            c_seat_high: j + 1 == m,
        }
    }

    /// Whether the cell lies on any edge.
    pub fn any(&self) -> bool {
        self.k_seat_low || self.k_seat_high || self.c_seat_low || self.c_seat_high
    }

    /// What to widen, in words: e.g. "k_seat is at the low end of its range and c_seat at the
    /// high end of its range"; empty inside the grid.
    pub fn describe(&self) -> String {
        let end = |low: bool, high: bool| match (low, high) {
            (true, _) => Some("low"),
            (_, true) => Some("high"),
            _ => None,
        };
        let parts: Vec<String> = [
            ("k_seat", end(self.k_seat_low, self.k_seat_high)),
            ("c_seat", end(self.c_seat_low, self.c_seat_high)),
        ]
        .into_iter()
        .filter_map(|(name, e)| e.map(|e| format!("{name} is at the {e} end of its range")))
        .collect();
        parts.join(" and ")
    }
}

/// Which cells of a square map are computed, for a map filled in any order — cell by cell on
/// the page's thread, row by row from web workers: the count, where to look for the next
/// missing cell, and the row-major index of the refused cell whose reason is the map's
/// `first_failure` (the first in row-major order, whatever order the rows came in). The
/// paper-road map (`pipeline::tune::TuneJob`) and the map on a floor (`seat::tune`) share it.
#[derive(Debug, Clone)]
pub struct Filling {
    /// Whether each cell (row-major) is computed.
    filled: Vec<bool>,
    /// Cells computed.
    done: usize,
    /// Where [`Filling::next_missing`] looks first.
    next: usize,
    /// The row-major index of the refused cell whose reason is the map's `first_failure`.
    first_failed: usize,
}

impl Filling {
    /// Nothing computed yet of `map`'s cells.
    pub fn new(map: &TuneMap) -> Self {
        Self {
            filled: vec![false; map.k_seat.len() * map.c_seat.len()],
            done: 0,
            next: 0,
            first_failed: usize::MAX,
        }
    }

    /// Cells computed so far.
    pub fn done(&self) -> usize {
        self.done
    }

    /// Whether every cell is computed.
    pub fn is_done(&self) -> bool {
        self.done >= self.filled.len()
    }

    /// Whether row `i` of a map of `n` cells per row is computed in full.
    pub fn row_done(&self, i: usize, n: usize) -> bool {
        self.filled
            .get(i * n..(i + 1) * n)
            .is_some_and(|row| row.iter().all(|&f| f))
    }

    /// The first cell (row-major) not yet computed, if any.
    pub fn next_missing(&mut self) -> Option<usize> {
        while self.next < self.filled.len() && self.filled[self.next] {
            self.next += 1;
        }
        (self.next < self.filled.len()).then_some(self.next)
    }

    /// Stores cell `index`'s result in `map` unless it is already there (a refused cell stays
    /// NaN and is counted with its reason); the last cell sets the map's best.
    pub fn put(&mut self, map: &mut TuneMap, index: usize, r: Result<(f64, f64), InputError>) {
        if self.filled.get(index) != Some(&false) {
            return;
        }
        let n = map.c_seat.len();
        let (i, j) = (index / n, index % n);
        match r {
            Ok((v, t)) => {
                map.values[i][j] = v;
                map.travel[i][j] = t;
            }
            Err(e) => {
                map.failed_cells += 1;
                if index < self.first_failed {
                    self.first_failed = index;
                    map.first_failure = Some(e);
                }
            }
        }
        self.filled[index] = true;
        self.done += 1;
        if self.is_done() {
            map.find_best();
        }
    }

    /// Stores row `i` computed elsewhere; cells already computed are kept. Refused, naming
    /// `grid`, for a row outside the map or of the wrong length (nothing changes then).
    pub fn put_row(
        &mut self,
        map: &mut TuneMap,
        i: usize,
        row: Vec<Result<(f64, f64), InputError>>,
    ) -> Result<(), InputError> {
        let n = map.c_seat.len();
        if i >= map.k_seat.len() || row.len() != n {
            return Err(InputError::new(
                "grid",
                msg!(
                    "row {i} of {row_len} cells does not fit a {n} × {n} map",
                    i = i,
                    row_len = row.len(),
                    n = n
                ),
            ));
        }
        for (j, r) in row.into_iter().enumerate() {
            self.put(map, i * n + j, r);
        }
        Ok(())
    }
}

/// A computed map, as `ridelab tune --json` prints it: `values[i][j]` at `k_seat[i]`,
/// `c_seat[j]`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TuneMap {
    /// The metric shown.
    pub metric: Metric,
    /// Stiffness axis (N/m).
    pub k_seat: Vec<f64>,
    /// Damping axis (N·s/m).
    pub c_seat: Vec<f64>,
    /// Metric values (NaN where a run was refused or not yet computed: see `failed_cells`).
    pub values: Vec<Vec<f64>>,
    /// Peak seat travel (m).
    pub travel: Vec<Vec<f64>>,
    /// Travel limit used (m).
    pub travel_limit: f64,
    /// Lowest value among cells within the travel limit; `None` if no cell is allowed.
    pub best: Option<Best>,
    /// Cells whose run was refused (left NaN).
    pub failed_cells: usize,
    /// Why the first refused cell was refused, if one was: a value, for an interface to say
    /// in its own language; in the JSON its English text (`field: message`).
    #[serde(serialize_with = "english_text")]
    pub first_failure: Option<InputError>,
}

/// A refusal in the JSON: its English text (`field: message`), or `null`.
fn english_text<S: serde::Serializer>(e: &Option<InputError>, s: S) -> Result<S::Ok, S::Error> {
    match e {
        Some(e) => s.collect_str(e),
        None => s.serialize_none(),
    }
}

impl TuneMap {
    /// The lowest finite value among the cells computed so far whose travel is within
    /// `limit` (m); `None` if no cell is allowed.
    pub fn best_within(&self, limit: f64) -> Option<Best> {
        let (n, m) = (self.k_seat.len(), self.c_seat.len());
        let mut best: Option<Best> = None;
        for (i, k) in self.k_seat.iter().enumerate() {
            for (j, c) in self.c_seat.iter().enumerate() {
                let (v, t) = (self.values[i][j], self.travel[i][j]);
                if v.is_finite() && t <= limit && best.is_none_or(|b| v < b.value) {
                    let edges = Edges::of_cell(i, j, n, m);
                    best = Some(Best {
                        k_seat: *k,
                        c_seat: *c,
                        value: v,
                        travel: t,
                        on_edge: edges.any(),
                        edges,
                    });
                }
            }
        }
        best
    }

    /// An empty map of `settings` (every cell NaN), its grids' size checked first.
    pub fn empty(settings: &TuneSettings) -> Result<Self, InputError> {
        settings.validate()?;
        let n = settings.grid;
        crate::limits::checked_len("grid", (2 * n * n) as f64, 8, crate::limits::CLI.max_bytes)?;
        Ok(Self {
            metric: settings.metric,
            k_seat: settings.axis(settings.k_range),
            c_seat: settings.axis(settings.c_range),
            values: vec![vec![f64::NAN; n]; n],
            travel: vec![vec![f64::NAN; n]; n],
            travel_limit: settings.travel_limit,
            best: None,
            failed_cells: 0,
            first_failure: None,
        })
    }

    /// Records the refusal of a cell's run: the count, and the first reason.
    pub fn record_failure(&mut self, e: &InputError) {
        self.failed_cells += 1;
        self.first_failure.get_or_insert_with(|| e.clone());
    }

    /// Sets `best` to [`TuneMap::best_within`] its travel limit.
    pub fn find_best(&mut self) {
        self.best = self.best_within(self.travel_limit);
    }
}
