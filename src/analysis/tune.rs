//! The seat-tuning map: a seat comfort metric over a k_seat × c_seat grid, with seat travel.
//!
//! [`TuneJob`] computes the map one cell at a time, so the browser can spread it over
//! frames with a progress bar; [`tune`] computes it all at once (in threads natively).

use serde::Serialize;

use crate::analysis::comfort::{Comfort, ComfortMeter};
use crate::analysis::weighting::Weighting;
use crate::error::InputError;
use crate::model::vehicle::{Param, Vehicle};
use crate::pipeline::response::RunSummary;
use crate::pipeline::scenario::Scenario;
use crate::pipeline::simulate::{COL_A, COL_X, NCOL, Observer, Plan, run};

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
                    format!("unknown metric '{text}' (vdv, aw, mtvv, peak)"),
                )
            })
    }

    /// The metric's value for one run.
    pub fn of(self, r: &RunSummary) -> f64 {
        self.of_comfort(&r.seat_comfort)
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

/// What a map cell needs of a run — the seat's comfort and its peak travel — without the
/// full summary's 41 peaks and lift-off bookkeeping. The figures are those of
/// [`Summary`](crate::pipeline::response::Summary): the same meter on the same rows.
#[derive(Debug, Clone, Default)]
struct SeatObserver {
    meter: Option<ComfortMeter>,
    stretch: [f64; 8],
    travel: f64,
}

impl Observer for SeatObserver {
    fn start(&mut self, plan: &Plan) {
        self.meter = ComfortMeter::new(Weighting::Wk, plan.dt).ok();
        self.stretch = plan.seat_stretch;
        self.travel = 0.0;
    }

    #[inline]
    fn observe(&mut self, row: &[f64; NCOL]) {
        if let Some(m) = self.meter.as_mut() {
            m.push(row[COL_A]);
        }
        let travel: f64 = self
            .stretch
            .iter()
            .zip(&row[COL_X..COL_X + 8])
            .map(|(b, x)| b * x)
            .sum();
        self.travel = self.travel.max(travel.abs());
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
                    format!("range must satisfy 0 < min < max (got {lo} – {hi})"),
                ));
            }
        }
        if !(2..=256).contains(&self.grid) {
            return Err(InputError::new(
                "grid",
                format!("must be between 2 and 256 (got {})", self.grid),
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
    /// Metric values (NaN where a run was refused).
    pub values: Vec<Vec<f64>>,
    /// Peak seat travel (m).
    pub travel: Vec<Vec<f64>>,
    /// Travel limit used (m).
    pub travel_limit: f64,
    /// Lowest value among cells within the travel limit; `None` if no cell is allowed.
    pub best: Option<Best>,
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

    fn find_best(&mut self) {
        self.best = self.best_within(self.travel_limit);
    }
}

/// A map being computed cell by cell.
#[derive(Debug, Clone)]
pub struct TuneJob {
    vehicle: Vehicle,
    scenarios: Vec<Scenario>,
    settings: TuneSettings,
    map: TuneMap,
    next: usize,
}

/// Computes one cell: the combined metric and worst travel over `scenarios`.
pub fn cell(
    vehicle: &Vehicle,
    scenarios: &[Scenario],
    settings: &TuneSettings,
    k: f64,
    c: f64,
) -> Result<(f64, f64), InputError> {
    let mut v = vehicle.clone();
    v.set(Param::KSeat, k)?;
    v.set(Param::CSeat, c)?;
    let mut values = Vec::with_capacity(scenarios.len());
    let mut travel: f64 = 0.0;
    for s in scenarios {
        let mut seat = SeatObserver::default();
        run(&v, s, &mut seat)?;
        let comfort = seat
            .meter
            .as_ref()
            .map(ComfortMeter::finish)
            .ok_or_else(|| InputError::new("dt", "no run was recorded"))?;
        values.push(settings.metric.of_comfort(&comfort));
        travel = travel.max(seat.travel);
    }
    let value = match settings.combine {
        Combine::Worst => values.iter().copied().fold(f64::NAN, f64::max),
        Combine::Mean => values.iter().sum::<f64>() / values.len().max(1) as f64,
    };
    Ok((value, travel))
}

impl TuneJob {
    /// A job over `scenarios` (one, or the paper's five speeds) with `vehicle`'s other
    /// parameters.
    pub fn new(
        vehicle: &Vehicle,
        scenarios: Vec<Scenario>,
        settings: TuneSettings,
    ) -> Result<Self, InputError> {
        settings.validate()?;
        vehicle.validate()?;
        if scenarios.is_empty() {
            return Err(InputError::new("speed_kmh", "no scenario to tune for"));
        }
        for s in &scenarios {
            s.validate()?;
        }
        let n = settings.grid;
        let map = TuneMap {
            metric: settings.metric,
            k_seat: settings.axis(settings.k_range),
            c_seat: settings.axis(settings.c_range),
            values: vec![vec![f64::NAN; n]; n],
            travel: vec![vec![f64::NAN; n]; n],
            travel_limit: settings.travel_limit,
            best: None,
        };
        Ok(Self {
            vehicle: vehicle.clone(),
            scenarios,
            settings,
            map,
            next: 0,
        })
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.settings.grid * self.settings.grid
    }

    /// Fraction done, 0 to 1.
    pub fn progress(&self) -> f64 {
        self.next as f64 / self.cells() as f64
    }

    /// Whether every cell is computed.
    pub fn is_done(&self) -> bool {
        self.next >= self.cells()
    }

    /// Computes the next cell; returns false when the map was already complete. A cell
    /// whose run is refused stays NaN (shown blank).
    pub fn step(&mut self) -> bool {
        if self.is_done() {
            return false;
        }
        let n = self.settings.grid;
        let (i, j) = (self.next / n, self.next % n);
        let (k, c) = (self.map.k_seat[i], self.map.c_seat[j]);
        if let Ok((v, t)) = cell(&self.vehicle, &self.scenarios, &self.settings, k, c) {
            self.map.values[i][j] = v;
            self.map.travel[i][j] = t;
        }
        self.next += 1;
        if self.is_done() {
            self.map.find_best();
        }
        true
    }

    /// The map so far (cells not yet computed are NaN; `best` is set when done).
    pub fn map(&self) -> &TuneMap {
        &self.map
    }
}

/// Computes a whole map (natively over all cores).
pub fn tune(
    vehicle: &Vehicle,
    scenarios: Vec<Scenario>,
    settings: TuneSettings,
) -> Result<TuneMap, InputError> {
    let mut job = TuneJob::new(vehicle, scenarios, settings)?;
    // Surface a refusal of the scenario itself (e.g. too many steps) instead of a blank map.
    cell(
        &job.vehicle,
        &job.scenarios,
        &job.settings,
        job.map.k_seat[0],
        job.map.c_seat[0],
    )?;
    fill(&mut job);
    job.map.find_best();
    Ok(job.map)
}

/// Computes every cell, a row of the map per task (natively on every core).
fn fill(job: &mut TuneJob) {
    let n = job.settings.grid;
    let (vehicle, scenarios, settings) = (&job.vehicle, &job.scenarios, &job.settings);
    let (ks, cs) = (&job.map.k_seat, &job.map.c_seat);
    let rows = crate::pipeline::parallel::map(n, |i| {
        cs.iter()
            .map(|&c| cell(vehicle, scenarios, settings, ks[i], c).unwrap_or((f64::NAN, f64::NAN)))
            .collect::<Vec<_>>()
    });
    for (i, row) in rows.into_iter().enumerate() {
        for (j, (v, t)) in row.into_iter().flatten().enumerate() {
            job.map.values[i][j] = v;
            job.map.travel[i][j] = t;
        }
    }
    job.next = n * n;
}
