//! The seat-tuning map on a floor: a seat figure over k_seat × c_seat (log-spaced, the map
//! types of [`crate::analysis::tune`]) with the seat's largest travel, the seat column
//! driven by a measured or standard floor record; the best cell within the travel limit
//! (`seat_stroke` when the seat has end stops, else the settings' limit) and its edges.
//!
//! Every cell is one time-domain prediction ([`super::predict`]) on the same prepared
//! floor (read and upsampled once); the caller says how rows run (the command line: on every
//! core, by `pipeline::parallel`). A cell whose prediction is refused stays NaN, and the map
//! keeps the count and the first reason ([`TuneMap::failed_cells`],
//! [`TuneMap::first_failure`]), as the paper-road map does.

use serde::Serialize;

use super::column::SeatColumn;
use super::floor::Floor;
use super::predict::predict;
use super::spectral::{FloorSpectrum, WK_RING_S};
use crate::analysis::tune::{Filling, Metric, TuneMap, TuneSettings};
use crate::error::InputError;
use crate::msg;

/// The seat figure a floor map shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FloorMetric {
    /// Seat a_w (m/s²).
    Aw,
    /// Seat VDV (m/s^1.75).
    Vdv,
    /// SEAT = 100·a_w,seat/a_w,floor (%).
    Seat,
}

impl FloorMetric {
    /// All, in the order listed.
    pub const ALL: [FloorMetric; 3] = [FloorMetric::Aw, FloorMetric::Vdv, FloorMetric::Seat];

    /// The name (`aw`, `vdv`, `seat`).
    pub fn name(self) -> &'static str {
        match self {
            FloorMetric::Aw => "aw",
            FloorMetric::Vdv => "vdv",
            FloorMetric::Seat => "seat",
        }
    }

    /// Parses a name; the refusal names `--metric`.
    pub fn from_name(text: &str) -> Result<Self, InputError> {
        Self::ALL
            .into_iter()
            .find(|m| m.name().eq_ignore_ascii_case(text.trim()))
            .ok_or_else(|| {
                InputError::new(
                    "--metric",
                    msg!("unknown metric '{text}' (aw, vdv, seat)", text = text),
                )
            })
    }

    /// The comfort metric of the underlying map (`seat` is a_w scaled by the floor's).
    pub fn base(self) -> Metric {
        match self {
            FloorMetric::Vdv => Metric::Vdv,
            _ => Metric::Aw,
        }
    }
}

/// How a map's cells are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Domain {
    /// One time-domain prediction per cell ([`super::predict`]): every figure, end stops.
    Time,
    /// By Parseval on the floor's transform ([`super::spectral`]): a_w and SEAT of a linear
    /// seat only (no `seat_stroke`), the travel by one inverse FFT per cell.
    Frequency,
}

impl Domain {
    /// The name (`time`, `frequency`).
    pub fn name(self) -> &'static str {
        match self {
            Domain::Time => "time",
            Domain::Frequency => "frequency",
        }
    }

    /// The frequency domain when it gives `metric` for `column` (a linear seat, a_w or SEAT),
    /// else the time domain.
    pub fn fastest(column: &SeatColumn, metric: FloorMetric) -> Self {
        if column.seat_stroke.is_none() && metric != FloorMetric::Vdv {
            Domain::Frequency
        } else {
            Domain::Time
        }
    }
}

/// A map on a floor.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FloorTuneMap {
    /// What `map.values` hold (`seat`: SEAT in %, the map's `metric` then says `aw`).
    pub shown: FloorMetric,
    /// How the cells were computed.
    pub domain: Domain,
    /// The floor's a_w (m/s²).
    pub floor_aw_rms: f64,
    /// The floor's VDV (m/s^1.75).
    pub floor_vdv: f64,
    /// The map, its best cell and edges.
    pub map: TuneMap,
}

/// One cell: the metric and the largest travel of `column` with `k`, `c` on `floor`.
fn cell(
    column: &SeatColumn,
    floor: &Floor,
    metric: FloorMetric,
    k: f64,
    c: f64,
) -> Result<(f64, f64), InputError> {
    let col = SeatColumn {
        k_seat: k,
        c_seat: c,
        ..*column
    };
    let p = predict(&col, floor, |_| {})?;
    let v = match metric {
        FloorMetric::Aw => p.seat.aw_rms,
        FloorMetric::Vdv => p.seat.vdv,
        FloorMetric::Seat => 100.0 * p.seat.aw_rms / floor.comfort.aw_rms,
    };
    Ok((v, p.travel_max_m))
}

/// The empty map (NaN cells) after the checks every map makes.
fn empty_map(
    column: &SeatColumn,
    floor: &Floor,
    settings: &TuneSettings,
    metric: FloorMetric,
) -> Result<FloorTuneMap, InputError> {
    settings.validate()?;
    column.validate()?;
    if metric == FloorMetric::Seat && floor.comfort.aw_rms <= 0.0 {
        return Err(InputError::new(
            "--floor",
            msg!("the floor record has no vibration: SEAT is undefined"),
        ));
    }
    let n = settings.grid;
    let k_seat = settings.axis(settings.k_range);
    let c_seat = settings.axis(settings.c_range);
    // A refusal of the run itself (not of one cell) surfaces here.
    cell(column, floor, metric, k_seat[0], c_seat[0])?;
    Ok(FloorTuneMap {
        shown: metric,
        domain: Domain::Time,
        floor_aw_rms: floor.comfort.aw_rms,
        floor_vdv: floor.comfort.vdv,
        map: TuneMap {
            metric: metric.base(),
            k_seat,
            c_seat,
            values: vec![vec![f64::NAN; n]; n],
            travel: vec![vec![f64::NAN; n]; n],
            travel_limit: column.seat_stroke.unwrap_or(settings.travel_limit),
            best: None,
            failed_cells: 0,
            first_failure: None,
        },
    })
}

/// A row of the map: the cells (value, travel) of one k_seat index, or why a cell's
/// prediction was refused.
pub type Row = Vec<Result<(f64, f64), InputError>>;

/// The map of `metric` over `settings`' ranges for `column` (its other settings) on `floor`.
/// `rows(n, f)` computes the n rows `f(0) … f(n − 1)` in order (e.g. on every core with
/// `pipeline::parallel::map`; `None` for a row that failed):
/// [`sequential`] runs them here. Refused cells and failed rows stay NaN and are counted in
/// the map's `failed_cells` with the first reason in `first_failure`.
pub fn tune_on_floor<R>(
    column: &SeatColumn,
    floor: &Floor,
    settings: &TuneSettings,
    metric: FloorMetric,
    rows: R,
) -> Result<FloorTuneMap, InputError>
where
    R: FnOnce(usize, &(dyn Fn(usize) -> Row + Sync)) -> Vec<Option<Row>>,
{
    tune_on_floor_in(column, floor, settings, metric, Domain::Time, rows)
}

/// [`tune_on_floor`] with its cells computed in `domain` (refused as
/// [`FloorTuneJob::in_domain`] refuses it); the map says which in its `domain`.
pub fn tune_on_floor_in<R>(
    column: &SeatColumn,
    floor: &Floor,
    settings: &TuneSettings,
    metric: FloorMetric,
    domain: Domain,
    rows: R,
) -> Result<FloorTuneMap, InputError>
where
    R: FnOnce(usize, &(dyn Fn(usize) -> Row + Sync)) -> Vec<Option<Row>>,
{
    let mut out = empty_map(column, floor, settings, metric)?;
    let spectrum = spectrum_for(column, floor, settings, metric, domain)?;
    out.domain = domain;
    let map = &mut out.map;
    let (ks, cs) = (&map.k_seat, &map.c_seat);
    let row = |i: usize| -> Row {
        cs.iter()
            .map(|&c| cell_in(column, floor, metric, spectrum.as_ref(), ks[i], c))
            .collect()
    };
    let computed = rows(ks.len(), &row);
    for (i, row) in computed.into_iter().enumerate() {
        let Some(row) = row else {
            let e = InputError::new("tune", msg!("a worker computing a row of the map failed"));
            for _ in 0..map.c_seat.len() {
                map.record_failure(&e);
            }
            continue;
        };
        for (j, r) in row.into_iter().enumerate() {
            match r {
                Ok((v, t)) => {
                    map.values[i][j] = v;
                    map.travel[i][j] = t;
                }
                Err(e) => map.record_failure(&e),
            }
        }
    }
    map.best = map.best_within(map.travel_limit);
    Ok(out)
}

/// Rows one after the other, on the calling thread (for [`tune_on_floor`]).
pub fn sequential(n: usize, f: &(dyn Fn(usize) -> Row + Sync)) -> Vec<Option<Row>> {
    (0..n).map(|i| Some(f(i))).collect()
}

/// The floor's transform for a map in `domain` (`None` in the time domain), padded for the
/// ring-out of the least damped seat of `settings`' ranges; the frequency domain refused for a
/// seat with end stops or the VDV metric.
fn spectrum_for(
    column: &SeatColumn,
    floor: &Floor,
    settings: &TuneSettings,
    metric: FloorMetric,
    domain: Domain,
) -> Result<Option<FloorSpectrum>, InputError> {
    Ok(match domain {
        Domain::Time => None,
        Domain::Frequency if Domain::fastest(column, metric) == Domain::Frequency => {
            // The pan mode decays with the time constant 2·m_seat/c_seat (the occupant's,
            // 2·m1/c1, is shorter at the defaults and is bounded by it unless c1 is tiny).
            let c_min = settings.c_range.0.min(settings.c_range.1);
            let mut tau = 2.0 * column.m_seat / c_min;
            if column.occupant.model == crate::model::occupant::OccupantModel::OneDof {
                let o = &column.occupant;
                if o.c1() > 0.0 {
                    tau = tau.max(2.0 * o.m1() / o.c1());
                }
            }
            Some(FloorSpectrum::new(floor, 20.0 * tau + WK_RING_S)?)
        }
        Domain::Frequency => {
            return Err(InputError::new(
                "--domain",
                msg!(
                    "the frequency domain gives a_w and SEAT of a seat without end stops \
                     (seat_stroke) only; use the time domain"
                ),
            ));
        }
    })
}

/// One cell: in the frequency domain with `spectrum`, else by a time-domain prediction.
fn cell_in(
    column: &SeatColumn,
    floor: &Floor,
    metric: FloorMetric,
    spectrum: Option<&FloorSpectrum>,
    k: f64,
    c: f64,
) -> Result<(f64, f64), InputError> {
    let Some(sp) = spectrum else {
        return cell(column, floor, metric, k, c);
    };
    let col = SeatColumn {
        k_seat: k,
        c_seat: c,
        ..*column
    };
    col.validate()?;
    let (aw, travel) = sp.aw_and_travel(&col);
    let v = match metric {
        FloorMetric::Seat => 100.0 * aw / floor.comfort.aw_rms,
        _ => aw,
    };
    Ok((v, travel))
}

/// A map on a floor computed cell by cell (for the page: one cell per slice of a frame).
#[derive(Debug, Clone)]
pub struct FloorTuneJob {
    column: SeatColumn,
    floor: Floor,
    metric: FloorMetric,
    /// The floor's transform in the frequency domain.
    spectrum: Option<FloorSpectrum>,
    out: FloorTuneMap,
    /// Which cells are computed.
    filling: Filling,
}

impl FloorTuneJob {
    /// A job over `settings`' ranges for `column` on `floor`.
    pub fn new(
        column: SeatColumn,
        floor: Floor,
        settings: &TuneSettings,
        metric: FloorMetric,
    ) -> Result<Self, InputError> {
        Self::in_domain(column, floor, settings, metric, Domain::Time)
    }

    /// A job whose cells are computed in `domain`; the frequency domain is refused for a seat
    /// with end stops or the VDV metric ([`Domain::fastest`] picks it when it applies).
    pub fn in_domain(
        column: SeatColumn,
        floor: Floor,
        settings: &TuneSettings,
        metric: FloorMetric,
        domain: Domain,
    ) -> Result<Self, InputError> {
        let mut out = empty_map(&column, &floor, settings, metric)?;
        let spectrum = spectrum_for(&column, &floor, settings, metric, domain)?;
        out.domain = domain;
        Ok(Self {
            column,
            floor,
            metric,
            spectrum,
            filling: Filling::new(&out.map),
            out,
        })
    }

    /// One cell in the job's domain.
    fn cell(&self, k: f64, c: f64) -> Result<(f64, f64), InputError> {
        cell_in(
            &self.column,
            &self.floor,
            self.metric,
            self.spectrum.as_ref(),
            k,
            c,
        )
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.out.map.k_seat.len() * self.out.map.c_seat.len()
    }

    /// Cells per axis.
    pub fn grid(&self) -> usize {
        self.out.map.k_seat.len()
    }

    /// Fraction done, 0 to 1.
    pub fn progress(&self) -> f64 {
        self.filling.done() as f64 / self.cells() as f64
    }

    /// Whether every cell is computed.
    pub fn is_done(&self) -> bool {
        self.filling.is_done()
    }

    /// Whether every cell of row `i` (k_seat index) is computed.
    pub fn row_done(&self, i: usize) -> bool {
        self.filling.row_done(i, self.out.map.c_seat.len())
    }

    /// Computes row `i` (k_seat index) without storing it (what a worker does).
    pub fn row(&self, i: usize) -> Row {
        let k = self.out.map.k_seat.get(i).copied().unwrap_or(f64::NAN);
        self.out
            .map
            .c_seat
            .iter()
            .map(|&c| self.cell(k, c))
            .collect()
    }

    /// Stores row `i` computed elsewhere ([`FloorTuneJob::row`]); refused when it is not a
    /// row of this map (nothing changes then). Cells already computed keep their value.
    pub fn put_row(&mut self, i: usize, row: Row) -> Result<(), InputError> {
        self.filling.put_row(&mut self.out.map, i, row)
    }

    /// Computes the next cell not yet computed (a refused cell stays NaN and is counted in
    /// the map's `failed_cells`); false when already complete.
    pub fn step(&mut self) -> bool {
        let Some(index) = self.filling.next_missing() else {
            return false;
        };
        let n = self.out.map.c_seat.len();
        let (k, c) = (
            self.out.map.k_seat[index / n],
            self.out.map.c_seat[index % n],
        );
        let r = self.cell(k, c);
        self.filling.put(&mut self.out.map, index, r);
        true
    }

    /// The map so far (cells not yet computed are NaN; `best` is set when done).
    pub fn map(&self) -> &FloorTuneMap {
        &self.out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::vehicle::Vehicle;
    use crate::seat::inputs::InputClass;

    #[test]
    fn the_job_gives_the_map_of_tune_on_floor() {
        let x = InputClass::from_name("input", "EM8")
            .unwrap()
            .generate(20.0, 200.0, 4)
            .unwrap();
        let floor = Floor::from_samples(&x, 1.0 / 200.0, "em8").unwrap();
        let column = SeatColumn::of(&Vehicle::paper());
        let settings = TuneSettings {
            grid: 3,
            ..TuneSettings::default()
        };
        let all = tune_on_floor(&column, &floor, &settings, FloorMetric::Seat, sequential).unwrap();
        let mut job = FloorTuneJob::new(column, floor, &settings, FloorMetric::Seat).unwrap();
        while job.step() {}
        assert_eq!(job.map(), &all);
        assert!(all.map.values.iter().flatten().all(|v| v.is_finite()));
        assert_eq!(all.map.failed_cells, 0);
        assert_eq!(all.map.first_failure, None);
        // SEAT is a_w over the floor's a_w: the best cell is the lowest a_w within the limit
        let best = all.map.best.unwrap();
        for (i, row) in all.map.values.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                if all.map.travel[i][j] <= all.map.travel_limit {
                    assert!(best.value <= *v);
                }
            }
        }
    }

    #[test]
    fn rows_computed_elsewhere_in_any_order_give_the_same_map() {
        let x = InputClass::from_name("input", "EM1")
            .unwrap()
            .generate(12.0, 200.0, 3)
            .unwrap();
        let floor = Floor::from_samples(&x, 1.0 / 200.0, "em1").unwrap();
        let column = SeatColumn::of(&Vehicle::paper());
        let settings = TuneSettings {
            grid: 4,
            ..TuneSettings::default()
        };
        let job = || {
            FloorTuneJob::in_domain(
                column,
                floor.clone(),
                &settings,
                FloorMetric::Seat,
                Domain::Frequency,
            )
            .unwrap()
        };
        let mut here = job();
        while here.step() {}
        let mut there = job();
        // Rows from "workers", last first; one cell stepped here before they arrive.
        assert!(there.step());
        for i in (0..there.grid()).rev() {
            let row = job().row(i);
            there.put_row(i, row).unwrap();
            assert!(there.row_done(i));
        }
        assert!(there.is_done() && !there.step());
        assert_eq!(there.map(), here.map());
        assert!(there.put_row(9, Vec::new()).is_err());
    }

    #[test]
    fn failed_rows_are_counted_with_their_reason_not_left_silently_nan() {
        let x = InputClass::from_name("input", "EM1")
            .unwrap()
            .generate(12.0, 200.0, 2)
            .unwrap();
        let floor = Floor::from_samples(&x, 1.0 / 200.0, "em1").unwrap();
        let column = SeatColumn::of(&Vehicle::paper());
        let settings = TuneSettings {
            grid: 3,
            ..TuneSettings::default()
        };
        // A runner whose worker for row 1 fails (returns no row).
        let map = tune_on_floor(&column, &floor, &settings, FloorMetric::Aw, |n, f| {
            (0..n).map(|i| (i != 1).then(|| f(i))).collect()
        })
        .unwrap();
        assert_eq!(map.map.failed_cells, 3);
        assert!(
            map.map.first_failure.as_ref().is_some_and(|e| e
                .to_string()
                .contains("a worker computing a row of the map failed")),
            "{:?}",
            map.map.first_failure
        );
        assert!(map.map.values[1].iter().all(|v| v.is_nan()));
        assert!(map.map.values[0].iter().all(|v| v.is_finite()));
        let json = serde_json::to_value(&map).unwrap();
        assert_eq!(json["map"]["failed_cells"], 3);
    }

    /// The frequency-domain cells against the time-domain ones (rigid and one_dof occupant,
    /// a_w and SEAT, EM1 60 s at 200 Hz, 4 × 4 over the default ranges, f_n 0.8 … 3.6 Hz,
    /// ζ 0.02 … 3.5): the figure within 0.5 % (measured 0.12 %: the analog against the digital
    /// Wk), the travel within 1 % (0.55 %: the record's instants against every sub-step).
    #[test]
    fn the_frequency_domain_map_of_a_linear_seat_is_the_time_domains() {
        use crate::model::occupant::OccupantModel;
        let x = InputClass::from_name("input", "EM1")
            .unwrap()
            .generate(60.0, 200.0, 5)
            .unwrap();
        let floor = Floor::from_samples(&x, 1.0 / 200.0, "em1").unwrap();
        let settings = TuneSettings {
            grid: 4,
            ..TuneSettings::default()
        };
        for occupant in [OccupantModel::Rigid, OccupantModel::OneDof] {
            let mut column = SeatColumn::of(&Vehicle::paper());
            column.occupant.model = occupant;
            for metric in [FloorMetric::Aw, FloorMetric::Seat] {
                let time = tune_on_floor(&column, &floor, &settings, metric, sequential).unwrap();
                let mut job = FloorTuneJob::in_domain(
                    column,
                    floor.clone(),
                    &settings,
                    metric,
                    Domain::Frequency,
                )
                .unwrap();
                while job.step() {}
                let freq = job.map();
                assert_eq!(freq.domain, Domain::Frequency);
                let (mut worst_v, mut worst_t) = (0.0f64, 0.0f64);
                for i in 0..4 {
                    for j in 0..4 {
                        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
                        worst_v = worst_v.max(rel(freq.map.values[i][j], time.map.values[i][j]));
                        worst_t = worst_t.max(rel(freq.map.travel[i][j], time.map.travel[i][j]));
                    }
                }
                eprintln!(
                    "{occupant:?} {metric:?}: worst value {worst_v:.2e}, travel {worst_t:.2e}"
                );
                assert!(worst_v < 0.005, "{occupant:?} {metric:?}: value {worst_v}");
                assert!(worst_t < 0.01, "{occupant:?} {metric:?}: travel {worst_t}");
            }
        }
        // Not for VDV, nor with end stops.
        let mut stops = SeatColumn::of(&Vehicle::paper());
        stops.seat_stroke = Some(0.02);
        for (column, metric) in [
            (SeatColumn::of(&Vehicle::paper()), FloorMetric::Vdv),
            (stops, FloorMetric::Aw),
        ] {
            let e = FloorTuneJob::in_domain(
                column,
                floor.clone(),
                &settings,
                metric,
                Domain::Frequency,
            )
            .unwrap_err();
            assert_eq!(e.field, "--domain");
            assert_eq!(Domain::fastest(&column, metric), Domain::Time);
        }
    }
}
