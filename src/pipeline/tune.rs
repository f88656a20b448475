//! The runs behind the seat-tuning map ([`TuneMap`]): one prepared run per scenario and cell,
//! every cell sharing the roads built once.
//!
//! [`TuneJob`] computes the map one cell at a time, so the browser can spread it over frames
//! with a progress bar, or a row at a time elsewhere ([`TuneJob::row`], e.g. in a web worker)
//! to be put back with [`TuneJob::put_row`] in any order; [`tune`] computes it all at once (in
//! threads natively). A cell whose run is refused stays NaN, and the map keeps the count and
//! the reason of the first refused cell in row-major order, whatever order the rows came in
//! ([`TuneMap::failed_cells`], [`TuneMap::first_failure`]).

use crate::analysis::comfort::{Comfort, ComfortMeter};
use crate::analysis::tune::{Combine, Filling, TuneMap, TuneSettings};
use crate::analysis::weighting::Weighting;
use crate::error::InputError;
use crate::limits::{self, Budget, Footprint};
use crate::model::vehicle::{Param, Vehicle};
use crate::msg;
use crate::pipeline::plan::Plan;
use crate::pipeline::prepared::Prepared;
use crate::pipeline::row::{COL_A, COL_X, NCOL, Observer};
use crate::pipeline::scenario::Scenario;
use crate::road::Road;

/// What a map cell needs of a run — the seat's comfort and its peak travel — without the
/// full summary's 41 peaks and lift-off bookkeeping. The figures are those of
/// [`Summary`](crate::pipeline::summary::Summary): the same meter on the same rows.
#[derive(Debug, Default)]
struct SeatObserver {
    /// `None` before the run; the meter's refusal if it had one (carried, not dropped).
    meter: Option<Result<ComfortMeter, InputError>>,
    stretch: [f64; 8],
    travel: f64,
}

impl SeatObserver {
    fn comfort(&self) -> Result<Comfort, InputError> {
        match &self.meter {
            None => Err(InputError::new("dt", msg!("no run was recorded"))),
            Some(Err(e)) => Err(e.clone()),
            Some(Ok(m)) => Ok(m.finish()),
        }
    }
}

impl Observer for SeatObserver {
    fn footprint(&self, plan: &Plan) -> Footprint {
        Footprint {
            rows_stored: 0,
            window_samples: ComfortMeter::window_samples(plan.dt, plan.steps.saturating_add(1)),
        }
    }

    fn start(&mut self, plan: &Plan) {
        self.meter = Some(ComfortMeter::for_run(
            Weighting::Wk,
            plan.dt,
            plan.steps.saturating_add(1),
        ));
        self.stretch = plan.seat_stretch;
        self.travel = 0.0;
    }

    #[inline]
    fn observe(&mut self, row: &[f64; NCOL]) {
        if let Some(Ok(m)) = self.meter.as_mut() {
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

/// What every cell shares: the vehicle's other parameters, the scenarios and their roads
/// (built once), the settings and the budget.
#[derive(Debug, Clone)]
struct Shared {
    vehicle: Vehicle,
    scenarios: Vec<Scenario>,
    roads: Vec<Road>,
    settings: TuneSettings,
    budget: Budget,
}

impl Shared {
    /// Checks the settings and builds each scenario's road once (scenarios on the same road
    /// share it).
    fn new(
        vehicle: &Vehicle,
        scenarios: Vec<Scenario>,
        settings: TuneSettings,
        budget: Budget,
    ) -> Result<Self, InputError> {
        settings.validate()?;
        vehicle.validate()?;
        if scenarios.is_empty() {
            return Err(InputError::new(
                "speed_kmh",
                msg!("no scenario to tune for"),
            ));
        }
        let mut roads: Vec<Road> = Vec::with_capacity(scenarios.len());
        for (i, s) in scenarios.iter().enumerate() {
            s.validate()?;
            let same = scenarios[..i].iter().position(|p| p.road == s.road);
            roads.push(match same {
                Some(j) => roads[j].clone(),
                None => s.road.build()?,
            });
        }
        Ok(Self {
            vehicle: vehicle.clone(),
            scenarios,
            roads,
            settings,
            budget,
        })
    }

    /// The prepared runs of cell (`k`, `c`), one per scenario, each within the budget.
    fn prepare(&self, k: f64, c: f64) -> Result<Vec<Prepared>, InputError> {
        let mut v = self.vehicle.clone();
        v.set(Param::KSeat, k)?;
        v.set(Param::CSeat, c)?;
        self.scenarios
            .iter()
            .zip(&self.roads)
            .map(|(s, r)| Prepared::on_road(&v, s, r.clone(), self.budget))
            .collect()
    }

    /// Refuses a map whose runs would take more steps in all than the budget's
    /// [`Budget::max_tune_steps`]. The stiffest seat has the shortest automatic step, so the
    /// stiffest cell that can run bounds every cell's steps. A map none of whose stiffnesses
    /// can run is refused with the first refusal (not a blank map).
    fn check_size(&self, map: &TuneMap) -> Result<(), InputError> {
        let mut first_error = None;
        for &k in map.k_seat.iter().rev() {
            match self.prepare(k, map.c_seat[0]) {
                Ok(prepared) => {
                    let per_cell: u64 = prepared.iter().map(|p| p.plan.steps + 1).sum();
                    let cells = (map.k_seat.len() * map.c_seat.len()) as u64;
                    return self.budget.check_tune(cells, per_cell);
                }
                Err(e) => {
                    first_error.get_or_insert(e);
                }
            }
        }
        Err(first_error.unwrap_or_else(|| InputError::new("grid", msg!("the map has no cell"))))
    }

    /// Computes one cell: the combined metric and the worst travel over the scenarios.
    fn cell(&self, k: f64, c: f64) -> Result<(f64, f64), InputError> {
        let mut values = Vec::with_capacity(self.scenarios.len());
        let mut travel: f64 = 0.0;
        for p in self.prepare(k, c)? {
            let mut seat = SeatObserver::default();
            p.run(&mut seat)?;
            values.push(self.settings.metric.of_comfort(&seat.comfort()?));
            travel = travel.max(seat.travel);
        }
        let value = match self.settings.combine {
            Combine::Worst => values.iter().copied().fold(f64::NAN, f64::max),
            Combine::Mean => values.iter().sum::<f64>() / values.len().max(1) as f64,
        };
        Ok((value, travel))
    }
}

/// Computes one cell of `vehicle` with seat stiffness `k` (N/m) and damping `c` (N·s/m): the
/// combined metric and worst travel over `scenarios`, within the command line's budget.
pub fn cell(
    vehicle: &Vehicle,
    scenarios: &[Scenario],
    settings: &TuneSettings,
    k: f64,
    c: f64,
) -> Result<(f64, f64), InputError> {
    Shared::new(vehicle, scenarios.to_vec(), settings.clone(), limits::CLI)?.cell(k, c)
}

/// One row of a map, as [`TuneJob::row`] computes it: per cell, the combined metric and the
/// worst travel (m), or why the cell's run was refused.
pub type TuneRow = Vec<Result<(f64, f64), InputError>>;

/// A map being computed cell by cell (or row by row).
#[derive(Debug, Clone)]
pub struct TuneJob {
    shared: Shared,
    map: TuneMap,
    /// Which cells are computed.
    filling: Filling,
}

impl TuneJob {
    /// A job over `scenarios` (one, or the paper's five speeds) with `vehicle`'s other
    /// parameters, within the page's budget ([`limits::PAGE`]: the job is how the page
    /// computes its map, a cell per frame; see [`TuneJob::within`]).
    pub fn new(
        vehicle: &Vehicle,
        scenarios: Vec<Scenario>,
        settings: TuneSettings,
    ) -> Result<Self, InputError> {
        Self::within(vehicle, scenarios, settings, limits::PAGE)
    }

    /// As [`TuneJob::new`] within `budget`: each run within its steps and bytes, the whole
    /// map within its tuning steps. The roads are built here, once.
    pub fn within(
        vehicle: &Vehicle,
        scenarios: Vec<Scenario>,
        settings: TuneSettings,
        budget: Budget,
    ) -> Result<Self, InputError> {
        let shared = Shared::new(vehicle, scenarios, settings, budget)?;
        let map = TuneMap::empty(&shared.settings)?;
        shared.check_size(&map)?;
        Ok(Self {
            shared,
            filling: Filling::new(&map),
            map,
        })
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.shared.settings.grid * self.shared.settings.grid
    }

    /// Cells per axis (the map has `grid` rows of `grid` cells).
    pub fn grid(&self) -> usize {
        self.shared.settings.grid
    }

    /// Cells computed so far.
    pub fn cells_done(&self) -> usize {
        self.filling.done()
    }

    /// Fraction done, 0 to 1.
    pub fn progress(&self) -> f64 {
        self.filling.done() as f64 / self.cells() as f64
    }

    /// Whether every cell is computed.
    pub fn is_done(&self) -> bool {
        self.filling.is_done()
    }

    /// Whether row `i` (stiffness `k_seat[i]`) is computed in full.
    pub fn row_done(&self, i: usize) -> bool {
        self.filling.row_done(i, self.grid())
    }

    /// Computes the next cell not yet computed; returns false when the map was already
    /// complete. A cell whose run is refused stays NaN (shown blank) and is counted in the map
    /// with its reason.
    pub fn step(&mut self) -> bool {
        let Some(index) = self.filling.next_missing() else {
            return false;
        };
        let n = self.grid();
        let (i, j) = (index / n, index % n);
        let r = self.shared.cell(self.map.k_seat[i], self.map.c_seat[j]);
        self.filling.put(&mut self.map, index, r);
        true
    }

    /// Computes row `i` (stiffness `k_seat[i]`, every damping) without storing it: the same
    /// figures as [`TuneJob::step`] gives those cells. Empty for a row outside the map.
    pub fn row(&self, i: usize) -> TuneRow {
        let Some(&k) = self.map.k_seat.get(i) else {
            return Vec::new();
        };
        self.map
            .c_seat
            .iter()
            .map(|&c| self.shared.cell(k, c))
            .collect()
    }

    /// Stores row `i` as [`TuneJob::row`] computed it (here or in another job built from the
    /// same inputs); cells already computed are kept. Refused, naming `grid`, for a row
    /// outside the map or of the wrong length.
    pub fn put_row(&mut self, i: usize, row: TuneRow) -> Result<(), InputError> {
        self.filling.put_row(&mut self.map, i, row)
    }

    /// The map so far (cells not yet computed are NaN; `best` is set when done).
    pub fn map(&self) -> &TuneMap {
        &self.map
    }

    /// The map, taken out of the job.
    pub fn into_map(self) -> TuneMap {
        self.map
    }

    /// Computes every cell, a row of the map per task (natively on every core).
    fn fill(&mut self) {
        let n = self.grid();
        let job = &*self;
        let rows = crate::pipeline::parallel::map(n, |i| job.row(i));
        for (i, row) in rows.into_iter().enumerate() {
            let row = row.unwrap_or_else(|| {
                let e = InputError::new("tune", msg!("a worker computing a row of the map failed"));
                vec![Err(e); n]
            });
            // The row has the map's length: `put_row` cannot refuse it.
            let _ = self.put_row(i, row);
        }
    }
}

/// Computes a whole map within the command line's budget (natively over all cores).
pub fn tune(
    vehicle: &Vehicle,
    scenarios: Vec<Scenario>,
    settings: TuneSettings,
) -> Result<TuneMap, InputError> {
    tune_within(vehicle, scenarios, settings, limits::CLI)
}

/// As [`tune`] within `budget` (the page's handle `tuneMap` uses [`limits::PAGE`]).
pub fn tune_within(
    vehicle: &Vehicle,
    scenarios: Vec<Scenario>,
    settings: TuneSettings,
    budget: Budget,
) -> Result<TuneMap, InputError> {
    let mut job = TuneJob::within(vehicle, scenarios, settings, budget)?;
    job.fill();
    Ok(job.map)
}
