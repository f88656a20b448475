//! The report of the seat on a floor: what `ridelab seat --floor FLOOR [--seat SEAT] --json`
//! prints and the page's `window.ridelab.seatOnFloor(floorCsv, seatCsv?)` returns.
//!
//! JSON fields (contract): `floor.aw_rms`, `seat.aw_rms`, `seat.vdv`, `seat_percent`,
//! `vdv_seat_percent`, `travel_max_m`, `end_stop_hits`; with a seat record
//! `identified.f_n_hz`, `identified.zeta`, `identified.k_seat`, `identified.c_seat`,
//! `identified.coherence_mean`, `measured.seat_percent`, `identified.seat_percent`.

use crate::message::Message;
use crate::msg;
use serde::Serialize;

use super::column::SeatColumn;
use super::floor::{Floor, FloorInfo, vertical_channel};
use super::identify::{Identified, aligned_pair, identify};
use super::predict::{Prediction, Sample, predict};
use crate::analysis::comfort::Comfort;
use crate::analysis::record::seat::{Alignment, transmissibility};
use crate::analysis::record::{RecordOptions, prepare};
use crate::error::InputError;
use crate::model::occupant::OccupantModel;
use crate::model::vehicle::Vehicle;

/// A record's text and its file name (for messages).
#[derive(Debug, Clone, Copy)]
pub struct RecordText<'a> {
    /// The CSV text.
    pub text: &'a str,
    /// The file name, if any.
    pub name: Option<&'a str>,
}

/// The seat column used, with its 1-DOF figures.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ColumnInfo {
    /// The parameters.
    #[serde(flatten)]
    pub column: SeatColumn,
    /// √(k_seat/m_seat)/2π (Hz).
    pub f_n_hz: f64,
    /// c_seat/(2√(k_seat·m_seat)).
    pub zeta: f64,
}

/// SEAT measured from the two records (ISO 10326-1, as `ridelab comfort SEAT --floor FLOOR`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Measured {
    /// 100·a_w,seat/a_w,floor (%).
    pub seat_percent: f64,
    /// 100·VDV_seat/VDV_floor (%).
    pub vdv_seat_percent: f64,
    /// Seat a_w over the common span (m/s²).
    pub seat_aw_rms: f64,
    /// Floor a_w over the common span (m/s²).
    pub floor_aw_rms: f64,
    /// How the records were aligned.
    pub aligned_by: Alignment,
    /// The common span (s).
    pub duration_s: f64,
}

/// The seat on a floor.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeatReport {
    /// The floor's ISO 2631-1 figures (Wk).
    pub floor: Comfort,
    /// The predicted seat pan's figures (Wk).
    pub seat: Comfort,
    /// SEAT = 100·a_w,seat/a_w,floor (%).
    pub seat_percent: f64,
    /// 100·VDV_seat/VDV_floor (%).
    pub vdv_seat_percent: f64,
    /// 100·MTVV_seat/MTVV_floor (%).
    pub mtvv_seat_percent: f64,
    /// Largest |r| (m).
    pub travel_max_m: f64,
    /// End-stop hits.
    pub end_stop_hits: usize,
    /// Sub-steps per analysis step.
    pub substeps: usize,
    /// The seat column.
    pub column: ColumnInfo,
    /// The floor record.
    pub record: FloorInfo,
    /// The seat identified from a seat record (with `--seat`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub identified: Option<Identified>,
    /// SEAT measured from the two records (with `--seat`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub measured: Option<Measured>,
    /// What the figures should be read with.
    pub warnings: Vec<Message>,
}

fn percent(a: f64, b: f64) -> f64 {
    if b > 0.0 { 100.0 * a / b } else { f64::NAN }
}

impl SeatReport {
    /// The report of `column` predicted on `floor` (no seat record).
    pub fn predict(column: &SeatColumn, floor: &Floor) -> Result<Self, InputError> {
        Self::predict_with(column, floor, |_| {})
    }

    /// [`SeatReport::predict`] with `sink` seeing every analysis-grid sample of the predicted
    /// time history (the page draws it from the same run that gives the figures).
    pub fn predict_with(
        column: &SeatColumn,
        floor: &Floor,
        sink: impl FnMut(Sample),
    ) -> Result<Self, InputError> {
        let p = predict(column, floor, sink)?;
        Ok(Self::of_prediction(column, floor, &p))
    }

    /// The report of prediction `p` of `column` on `floor` (not generic: one copy).
    fn of_prediction(column: &SeatColumn, floor: &Floor, p: &Prediction) -> Self {
        let mut warnings = floor.warnings.clone();
        if let Some(w) = p.seat.crest_warning() {
            warnings.push(msg!("seat: {w}", w => w));
        }
        if floor.comfort.aw_rms <= 0.0 {
            warnings.push(msg!("the floor record has no vibration: SEAT is undefined"));
        }
        if column.seat_stroke.is_some() && p.end_stop_hits > 0 {
            warnings.push(msg!(
                "the seat met its end stops {end_stop_hits} times (seat_stroke {value} m)",
                end_stop_hits = p.end_stop_hits,
                value = column.seat_stroke.unwrap_or(0.0)
            ));
        }
        Self {
            floor: floor.comfort,
            seat: p.seat,
            seat_percent: percent(p.seat.aw_rms, floor.comfort.aw_rms),
            vdv_seat_percent: percent(p.seat.vdv, floor.comfort.vdv),
            mtvv_seat_percent: percent(p.seat.mtvv, floor.comfort.mtvv),
            travel_max_m: p.travel_max_m,
            end_stop_hits: p.end_stop_hits,
            substeps: p.substeps,
            column: ColumnInfo {
                column: *column,
                f_n_hz: column.natural_frequency_hz(),
                zeta: column.damping_ratio(),
            },
            record: floor.info(),
            identified: None,
            measured: None,
            warnings,
        }
    }

    /// Pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }

    /// The text report.
    pub fn text(&self) -> String {
        let c = &self.column;
        let mut s = String::new();
        s.push_str(&format!(
            "Seat on the floor record (channel {}, {:.1} s at {:.1} Hz; seat and weighting at {:.0} Hz)\n",
            self.record.channel,
            self.record.duration_s,
            self.record.sample_rate_hz,
            self.record.analysis_rate_hz
        ));
        s.push_str(&format!(
            "seat column: m_seat {} kg, k_seat {} N/m, c_seat {} N·s/m (f_n {:.2} Hz, ζ {:.3}), occupant {}",
            c.column.m_seat,
            c.column.k_seat,
            c.column.c_seat,
            c.f_n_hz,
            c.zeta,
            c.column.occupant.model.name()
        ));
        if c.column.occupant.model == OccupantModel::OneDof {
            let o = &c.column.occupant;
            s.push_str(&format!(
                " (m1 {:.1} kg, k1 {:.0} N/m, c1 {:.0} N·s/m)",
                o.m1(),
                o.k1(),
                o.c1()
            ));
        }
        if let Some(st) = c.column.seat_stroke {
            s.push_str(&format!(", stroke ±{st} m"));
        }
        s.push('\n');
        s.push_str(&format!(
            "{:<8} {:>10} {:>12} {:>10}\n",
            "", "a_w m/s²", "VDV m/s^1.75", "MTVV m/s²"
        ));
        for (name, f) in [("floor", &self.floor), ("seat", &self.seat)] {
            s.push_str(&format!(
                "{name:<8} {:>10.4} {:>12.4} {:>10.4}\n",
                f.aw_rms, f.vdv, f.mtvv
            ));
        }
        s.push_str(&format!(
            "SEAT {:.1} % (VDV form {:.1} %); largest travel {:.4} m; end-stop hits {}\n",
            self.seat_percent, self.vdv_seat_percent, self.travel_max_m, self.end_stop_hits
        ));
        if let (Some(id), Some(m)) = (&self.identified, &self.measured) {
            s.push_str(&format!(
                "identified from the seat record: f_n {:.3} Hz, ζ {:.3} → k_seat {:.0} N/m, \
                 c_seat {:.0} N·s/m for m_seat {} kg (mean coherence {:.2}, {} averages, \
                 Δf {:.3} Hz)\n",
                id.f_n_hz,
                id.zeta,
                id.k_seat,
                id.c_seat,
                id.m_seat,
                id.coherence_mean,
                id.averages,
                id.resolution_hz
            ));
            s.push_str(&format!(
                "SEAT measured {:.1} %, predicted by the identified seat {:.1} %\n",
                m.seat_percent, id.seat_percent
            ));
        }
        for w in &self.warnings {
            s.push_str(&format!("warning: {w}\n"));
        }
        s
    }
}

/// The seat of `vehicle` (its seat column and occupant) on the floor record `floor`; with
/// `seat`, the seat identified from the pair and SEAT measured. `options` apply to both
/// records. This is what `ridelab seat --floor … [--seat …] --json` prints.
pub fn seat_on_floor(
    floor: RecordText,
    seat: Option<RecordText>,
    vehicle: &Vehicle,
    options: &RecordOptions,
) -> Result<SeatReport, InputError> {
    let column = SeatColumn::of(vehicle);
    column.validate()?;
    let floor_p = prepare(floor.text, floor.name, options)?;
    let fl = Floor::from_prepared(&floor_p, options)?;
    let mut report = SeatReport::predict(&column, &fl)?;
    if let Some(seat) = seat {
        let seat_p = prepare(seat.text, seat.name, options)?;
        let (sch, _) = vertical_channel(&seat_p, options)?;
        let (fch, _) = vertical_channel(&floor_p, options)?;
        let t = transmissibility(&seat_p, sch, &floor_p, fch)?;
        let (f, s, h) = aligned_pair(&seat_p, sch, &floor_p, fch)?;
        let field = seat_p.record.file_field();
        let mut id = identify(&f, &s, h, column.m_seat, &field)?;
        let fitted = SeatColumn {
            k_seat: id.k_seat,
            c_seat: id.c_seat,
            seat_stroke: None,
            occupant: crate::model::occupant::Occupant::default(),
            ..column
        };
        let span_floor = Floor::from_samples(&f, h, &floor_p.record.file_field())?;
        let p = predict(&fitted, &span_floor, |_| {})?;
        id.seat_percent = percent(p.seat.aw_rms, span_floor.comfort.aw_rms);
        report.measured = Some(Measured {
            seat_percent: t.aw_percent,
            vdv_seat_percent: t.vdv_percent,
            seat_aw_rms: t.seat_aw,
            floor_aw_rms: t.floor_aw,
            aligned_by: t.aligned_by,
            duration_s: t.duration_s,
        });
        report.identified = Some(id);
    }
    Ok(report)
}

/// The predicted time history on the record's grid: rows (t s, a_floor m/s², a_seat m/s²,
/// travel m).
pub fn history(column: &SeatColumn, floor: &Floor) -> Result<Vec<[f64; 4]>, InputError> {
    let mut rows = Vec::with_capacity(floor.grid_len());
    predict(column, floor, |s: Sample| {
        if s.index.is_multiple_of(floor.factor) {
            rows.push([s.index as f64 * floor.dt, s.a_floor, s.a_seat, s.travel]);
        }
    })?;
    Ok(rows)
}

/// The history as CSV `t,a_floor,a_seat,travel`.
pub fn history_csv(rows: &[[f64; 4]]) -> String {
    let mut out = String::with_capacity(48 * rows.len() + 32);
    out.push_str("t,a_floor,a_seat,travel\n");
    for r in rows {
        out.push_str(&format!("{},{},{},{}\n", r[0], r[1], r[2], r[3]));
    }
    out
}

/// The JSON of [`seat_on_floor`] on CSV texts, the records' own columns read: what the
/// page's `window.ridelab.seatOnFloor(floorCsv, seatCsv?)` returns with the page's vehicle,
/// and what `ridelab seat --floor FLOOR [--seat SEAT] --json` prints (the file names enter
/// only the messages). The error is `field: message`, naming the file (`floorCsv` or
/// `seatCsv`, the handle's arguments), the line and the column of bad input.
pub fn seat_on_floor_json(
    floor_csv: &str,
    seat_csv: Option<&str>,
    vehicle: &Vehicle,
) -> Result<String, InputError> {
    seat_on_floor(
        RecordText {
            text: floor_csv,
            name: Some("floorCsv"),
        },
        seat_csv.map(|text| RecordText {
            text,
            name: Some("seatCsv"),
        }),
        vehicle,
        &RecordOptions::default(),
    )
    .map(|r| r.to_json())
}
