//! The seat-tuning map on a floor: a seat figure over k_seat × c_seat (log-spaced, the map
//! types of [`crate::analysis::tune`]) with the seat's largest travel, the seat column
//! driven by a measured or standard floor record; the best cell within the travel limit
//! (`seat_stroke` when the seat has end stops, else the settings' limit) and its edges.
//!
//! Every cell is one time-domain prediction ([`super::predict`]) on the same prepared
//! floor (read and upsampled once); rows of the map run on every core natively.

use serde::Serialize;

use super::column::SeatColumn;
use super::floor::Floor;
use super::predict::predict;
use crate::analysis::tune::{Metric, TuneMap, TuneSettings};
use crate::error::InputError;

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
                    format!("unknown metric '{text}' (aw, vdv, seat)"),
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

/// A map on a floor.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FloorTuneMap {
    /// What `map.values` hold (`seat`: SEAT in %, the map's `metric` then says `aw`).
    pub shown: FloorMetric,
    /// The floor's a_w (m/s²).
    pub floor_aw_rms: f64,
    /// The floor's VDV (m/s^1.75).
    pub floor_vdv: f64,
    /// The map, its best cell and edges.
    pub map: TuneMap,
}

/// The map of `metric` over `settings`' ranges for `column` (its other settings) on `floor`.
pub fn tune_on_floor(
    column: &SeatColumn,
    floor: &Floor,
    settings: &TuneSettings,
    metric: FloorMetric,
) -> Result<FloorTuneMap, InputError> {
    settings.validate()?;
    column.validate()?;
    let ks = settings.axis(settings.k_range);
    let cs = settings.axis(settings.c_range);
    let limit = column.seat_stroke.unwrap_or(settings.travel_limit);
    let floor_aw = floor.comfort.aw_rms;
    if metric == FloorMetric::Seat && floor_aw <= 0.0 {
        return Err(InputError::new(
            "--floor",
            "the floor record has no vibration: SEAT is undefined",
        ));
    }
    let cell = |k: f64, c: f64| -> Result<(f64, f64), InputError> {
        let col = SeatColumn {
            k_seat: k,
            c_seat: c,
            ..*column
        };
        let p = predict(&col, floor, |_| {})?;
        let v = match metric {
            FloorMetric::Aw => p.seat.aw_rms,
            FloorMetric::Vdv => p.seat.vdv,
            FloorMetric::Seat => 100.0 * p.seat.aw_rms / floor_aw,
        };
        Ok((v, p.travel_max_m))
    };
    // A refusal of the run itself (not of one cell) surfaces here.
    cell(ks[0], cs[0])?;
    let rows = crate::pipeline::parallel::map(ks.len(), |i| {
        cs.iter()
            .map(|&c| cell(ks[i], c).unwrap_or((f64::NAN, f64::NAN)))
            .collect::<Vec<_>>()
    });
    let n = settings.grid;
    let mut map = TuneMap {
        metric: metric.base(),
        k_seat: ks,
        c_seat: cs,
        values: vec![vec![f64::NAN; n]; n],
        travel: vec![vec![f64::NAN; n]; n],
        travel_limit: limit,
        best: None,
    };
    for (i, row) in rows.into_iter().enumerate() {
        for (j, (v, t)) in row.into_iter().flatten().enumerate() {
            map.values[i][j] = v;
            map.travel[i][j] = t;
        }
    }
    map.best = map.best_within(limit);
    Ok(FloorTuneMap {
        shown: metric,
        floor_aw_rms: floor_aw,
        floor_vdv: floor.comfort.vdv,
        map,
    })
}
