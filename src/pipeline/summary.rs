//! The on-the-fly summary of a run ([`Summary`]: peaks and their times, seat comfort, time
//! off the road, end-stop hits, warnings) and the record it gives ([`RunSummary`], one entry of
//! `ridelab report --format json`), with their per-wheel and per-stop types.

use serde::Serialize;
use serde::ser::SerializeMap;

use crate::analysis::comfort::{Comfort, ComfortMeter};
use crate::analysis::weighting::Weighting;
use crate::error::InputError;
use crate::limits::Footprint;
use crate::message::Message;
use crate::model::assembly::ElementKind;
use crate::model::contact::TyreContact;
use crate::model::piecewise::{ElementState, STOP_NAMES, stop_index};
use crate::model::vehicle::CORNERS;
use crate::msg;
use crate::pipeline::plan::Plan;
use crate::pipeline::row::{COL_A, COL_ELEMENT, COL_X, COLUMNS, ContactEvent, NCOL, Observer};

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
        crate::pipeline::row::column_index(name)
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

/// End-stop figures of one element over a run.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct StopStats {
    /// Times the stop was met (from free travel onto either stop).
    pub hits: u32,
    /// Largest force of the stop itself (N, magnitude), at the output rows.
    pub max_force_n: f64,
}

/// One value per wheel, serialised as `{wheel_fl, wheel_rl, wheel_fr, wheel_rr}` (DOF order).
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct PerWheel<T> {
    /// Front left.
    pub wheel_fl: T,
    /// Rear left.
    pub wheel_rl: T,
    /// Front right.
    pub wheel_fr: T,
    /// Rear right.
    pub wheel_rr: T,
}

impl<T> PerWheel<T> {
    /// From values in corner order fl, rl, fr, rr.
    pub fn from_corners([fl, rl, fr, rr]: [T; 4]) -> Self {
        Self {
            wheel_fl: fl,
            wheel_rl: rl,
            wheel_fr: fr,
            wheel_rr: rr,
        }
    }

    /// The value of corner `i` (0 = fl, 1 = rl, 2 = fr, 3 = rr).
    pub fn get(&self, i: usize) -> &T {
        match i {
            0 => &self.wheel_fl,
            1 => &self.wheel_rl,
            2 => &self.wheel_fr,
            _ => &self.wheel_rr,
        }
    }
}

/// One value per end-stop element, serialised as `{seat, susp_fl, susp_rl, susp_fr, susp_rr}`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct PerStop<T> {
    /// The seat's end stops.
    pub seat: T,
    /// The front-left strut's bump and rebound stops.
    pub susp_fl: T,
    /// The rear-left strut's.
    pub susp_rl: T,
    /// The front-right strut's.
    pub susp_fr: T,
    /// The rear-right strut's.
    pub susp_rr: T,
}

impl<T> PerStop<T> {
    /// From values in the order of [`STOP_NAMES`].
    pub fn from_array([seat, susp_fl, susp_rl, susp_fr, susp_rr]: [T; 5]) -> Self {
        Self {
            seat,
            susp_fl,
            susp_rl,
            susp_fr,
            susp_rr,
        }
    }

    /// The value of element `i` in the order of [`STOP_NAMES`] (0 = seat, 1 = susp_fl, …).
    pub fn get(&self, i: usize) -> &T {
        match i {
            0 => &self.seat,
            1 => &self.susp_fl,
            2 => &self.susp_rl,
            3 => &self.susp_fr,
            _ => &self.susp_rr,
        }
    }
}

/// End-stop figures per element, serialised as `{seat, susp_fl, susp_rl, susp_fr, susp_rr}`.
pub type EndStops = PerStop<StopStats>;

impl<T: Clone> PerStop<T> {
    /// The values in the order of [`STOP_NAMES`].
    pub fn to_array(&self) -> [T; 5] {
        [0, 1, 2, 3, 4].map(|i| self.get(i).clone())
    }
}

/// Accumulates peaks, the seat's ISO 2631-1 comfort, time off the road and end-stop hits
/// while a run goes.
///
/// Time off the road: with `tyre_contact = liftoff` the flights between the located
/// lift-off and landing events; with the paper's `linear` tyre the rows where the tyre's
/// dynamic tension exceeds its static load (where the real tyre would have left the road),
/// one step each.
#[derive(Debug, Clone)]
pub struct Summary {
    peak_value: [f64; NCOL - 1],
    peak_time: [f64; NCOL - 1],
    /// The seat's comfort meter: `None` before the run, the meter's refusal if it had one.
    meter: Option<Result<ComfortMeter, InputError>>,
    static_loads: [f64; 4],
    lift_first: [Option<f64>; 4],
    lift_steps: [u64; 4],
    dt: f64,
    seat_stretch: [f64; 8],
    seat_travel: Peak,
    tyre_contact: TyreContact,
    air_open: [Option<f64>; 4],
    air: [Vec<[f64; 2]>; 4],
    stops: [StopStats; 5],
    stop_open: [Option<f64>; 5],
    stop_spans: [Vec<[f64; 2]>; 5],
    stop_stroke: [Option<f64>; 5],
    stop_k: [f64; 5],
    stop_stretch: [[f64; 8]; 5],
    any_stop: bool,
    last_t: f64,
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
            tyre_contact: TyreContact::Linear,
            air_open: [None; 4],
            air: Default::default(),
            stops: [StopStats::default(); 5],
            stop_open: [None; 5],
            stop_spans: Default::default(),
            stop_stroke: [None; 5],
            stop_k: [0.0; 5],
            stop_stretch: [[0.0; 8]; 5],
            any_stop: false,
            last_t: 0.0,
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
        self.meter
            .as_ref()
            .and_then(|m| m.as_ref().ok())
            .map(ComfortMeter::finish)
    }

    /// The seat's comfort figures, or why there are none: no run was recorded, or the
    /// meter's own refusal (which the plan's checks rule out).
    pub fn comfort(&self) -> Result<Comfort, InputError> {
        match &self.meter {
            None => Err(InputError::new("dt", msg!("no run was recorded"))),
            Some(Err(e)) => Err(e.clone()),
            Some(Ok(m)) => Ok(m.finish()),
        }
    }

    /// The tyre contact mode of the run.
    pub fn tyre_contact(&self) -> TyreContact {
        self.tyre_contact
    }

    /// Intervals [start, end] (s) each wheel spent off the road, corner order. A flight still
    /// going at the end of the run ends there (with the linear tyre: one step after the last
    /// row, each row counting one step).
    pub fn airborne_intervals(&self) -> [Vec<[f64; 2]>; 4] {
        let mut out = self.air.clone();
        let end = match self.tyre_contact {
            TyreContact::Linear => self.last_t + self.dt,
            TyreContact::Liftoff => self.last_t,
        };
        for (o, open) in out.iter_mut().zip(self.air_open) {
            if let Some(t0) = open {
                o.push([t0, end]);
            }
        }
        out
    }

    /// Intervals [start, end] (s) each end stop was engaged (located switches), in the order
    /// of [`STOP_NAMES`]; one still engaged at the end of the run ends there.
    pub fn end_stop_intervals(&self) -> [Vec<[f64; 2]>; 5] {
        let mut out = self.stop_spans.clone();
        for (o, open) in out.iter_mut().zip(self.stop_open) {
            if let Some(t0) = open {
                o.push([t0, self.last_t]);
            }
        }
        out
    }

    /// Time (s) each wheel spent off the road, corner order: with `liftoff` the sum of its
    /// located flights; with the linear tyre the steps where its dynamic tension exceeds its
    /// static load, times dt (what the warnings call "airborne in all").
    pub fn airborne_s(&self) -> [f64; 4] {
        match self.tyre_contact {
            TyreContact::Linear => self.lift_steps.map(|n| n as f64 * self.dt),
            TyreContact::Liftoff => self
                .airborne_intervals()
                .map(|v| v.iter().fold(0.0, |sum, [a, b]| sum + (b - a))),
        }
    }

    /// The first time (s) any wheel left the road, if one did.
    pub fn first_liftoff(&self) -> Option<f64> {
        self.airborne_intervals()
            .iter()
            .filter_map(|v| v.first().map(|i| i[0]))
            .reduce(f64::min)
    }

    /// End-stop hits and largest stop forces, in the order of [`STOP_NAMES`].
    pub fn end_stops(&self) -> [StopStats; 5] {
        self.stops
    }

    /// Lift-off warnings, one per wheel that left the ground, and a line per end stop hit.
    pub fn warnings(&self) -> Vec<Message> {
        let mut out = Vec::new();
        match self.tyre_contact {
            TyreContact::Linear => {
                for ((corner, first), steps) in
                    CORNERS.iter().zip(self.lift_first).zip(self.lift_steps)
                {
                    if let Some(t) = first {
                        out.push(msg!("wheel_{corner} leaves the ground at t = {t} s ({value} s airborne in all); the linear tyre cannot lift off, so the response from then on is not physical; set tyre_contact=liftoff to let the wheel leave the road", corner = corner, t = format!("{:.4}", t), value = format!("{:.4}", steps as f64 * self.dt)));
                    }
                }
            }
            TyreContact::Liftoff => {
                let air = self.airborne_intervals();
                for (corner, flights) in CORNERS.iter().zip(&air) {
                    if let Some(first) = flights.first() {
                        let total = flights.iter().fold(0.0, |sum, [a, b]| sum + (b - a));
                        let (t, total) = (format!("{:.4}", first[0]), format!("{:.4}", total));
                        out.push(if flights.len() == 1 {
                            msg!("wheel_{corner} leaves the road at t = {t} s: {total} s off the road in one flight (tyre_contact=liftoff)", corner = corner, t = t, total = total)
                        } else {
                            msg!("wheel_{corner} leaves the road at t = {t} s: {total} s off the road in {flights} flights (tyre_contact=liftoff)", corner = corner, t = t, total = total, flights = flights.len())
                        });
                    }
                }
            }
        }
        for (name, st) in STOP_NAMES.iter().zip(&self.stops) {
            if st.hits > 0 {
                let force = format!("{:.0}", st.max_force_n);
                out.push(if st.hits == 1 {
                    msg!("{name} meets its end stop once, largest stop force {max_force_n} N", name = name, max_force_n = force)
                } else {
                    msg!("{name} meets its end stop {hits} times, largest stop force {max_force_n} N", name = name, hits = st.hits, max_force_n = force)
                });
            }
        }
        out
    }
}

impl Observer for Summary {
    fn footprint(&self, plan: &Plan) -> Footprint {
        Footprint {
            rows_stored: 0,
            window_samples: ComfortMeter::window_samples(plan.dt, plan.steps.saturating_add(1)),
        }
    }

    fn start(&mut self, plan: &Plan) {
        *self = Self::new();
        self.dt = plan.dt;
        self.static_loads = plan.static_tyre_loads;
        self.seat_stretch = plan.seat_stretch;
        self.meter = Some(ComfortMeter::for_run(
            Weighting::Wk,
            plan.dt,
            plan.steps.saturating_add(1),
        ));
        self.tyre_contact = plan.contact.tyre_contact;
        let c = &plan.contact;
        self.stop_stroke = [
            c.seat_stroke,
            c.susp_stroke,
            c.susp_stroke,
            c.susp_stroke,
            c.susp_stroke,
        ];
        self.stop_k = [
            c.k_seat_stop,
            c.k_susp_stop,
            c.k_susp_stop,
            c.k_susp_stop,
            c.k_susp_stop,
        ];
        self.stop_stretch = plan.stop_stretch;
        self.any_stop = self.stop_stroke.iter().any(Option::is_some);
    }

    #[inline(always)]
    fn observe(&mut self, row: &[f64; NCOL]) {
        let t = row[0];
        self.last_t = t;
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
        if let Some(Ok(m)) = self.meter.as_mut() {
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
        if self.tyre_contact == TyreContact::Linear {
            for i in 0..4 {
                // Tyre force is tension-positive; the tyre lifts when the dynamic tension
                // exceeds the static compression.
                let up = row[COL_ELEMENT + 5 + i] > self.static_loads[i];
                self.lift_steps[i] += u64::from(up);
                // (nothing is stored on the common path: only where the wheel changes state)
                if up != self.air_open[i].is_some() {
                    self.lift_switch(i, up, t);
                }
            }
        }
        if self.any_stop {
            self.observe_stops(row);
        }
    }

    fn switch(&mut self, event: &ContactEvent) {
        match event.element {
            ElementKind::Tyre(i) => match event.to {
                ElementState::Airborne => {
                    self.air_open[i].get_or_insert(event.t);
                }
                _ => self.close_flight(i, event.t),
            },
            kind => {
                if let Some(i) = stop_index(kind) {
                    if event.from == ElementState::Free {
                        self.stops[i].hits += 1;
                        self.stop_open[i].get_or_insert(event.t);
                    } else if event.to == ElementState::Free
                        && let Some(t0) = self.stop_open[i].take()
                    {
                        self.stop_spans[i].push([t0, event.t]);
                    }
                }
            }
        }
    }
}

impl Summary {
    /// Wheel `i` of the linear tyre starts (`up`) or ends a time off the road at `t`.
    #[cold]
    fn lift_switch(&mut self, i: usize, up: bool, t: f64) {
        if up {
            self.lift_first[i].get_or_insert(t);
            self.air_open[i] = Some(t);
        } else {
            self.close_flight(i, t);
        }
    }

    /// Ends wheel `i`'s open time off the road at `t`, if one is open.
    fn close_flight(&mut self, i: usize, t: f64) {
        if let Some(t0) = self.air_open[i].take() {
            self.air[i].push([t0, t]);
        }
    }

    /// The stops' own forces at this row: k·(|s| − stroke) beyond the stroke.
    fn observe_stops(&mut self, row: &[f64; NCOL]) {
        for i in 0..5 {
            if let Some(stroke) = self.stop_stroke[i] {
                let s: f64 = self.stop_stretch[i]
                    .iter()
                    .zip(&row[COL_X..COL_X + 8])
                    .map(|(b, x)| b * x)
                    .sum();
                let f = self.stop_k[i] * (s.abs() - stroke).max(0.0);
                if f > self.stops[i].max_force_n {
                    self.stops[i].max_force_n = f;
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
    /// A fixed step too coarse for the road or the vehicle, lift-off, end-stop and crest-factor
    /// warnings.
    pub warnings: Vec<Message>,
    /// Tyre contact of the run: `linear` (the paper) or `liftoff`.
    pub tyre_contact: TyreContact,
    /// Time (s) each wheel spent off the road. With `liftoff` the located flights; with the
    /// paper's linear tyre the time its dynamic tension exceeds its static load (where a real
    /// tyre would be off the road; the linear one pulls on it), counted in whole steps.
    pub airborne_s: PerWheel<f64>,
    /// First time (s) any wheel left the road, or null.
    pub first_liftoff_s: Option<f64>,
    /// Each wheel's times off the road as [t_start, t_end] (s).
    pub airborne_intervals: PerWheel<Vec<[f64; 2]>>,
    /// End-stop hits and largest stop force (N) of the seat and each strut.
    pub end_stops: EndStops,
    /// When each end stop was engaged, as [t_start, t_end] (s) per element.
    pub end_stop_intervals: PerStop<Vec<[f64; 2]>>,
    /// End-stop hits of all elements.
    pub end_stop_hits: u32,
    /// Largest force of any end stop (N).
    pub max_stop_force_n: f64,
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
        let seat_comfort = summary.comfort()?;
        let mut warnings = plan.warnings();
        warnings.extend(summary.warnings());
        if let Some(w) = seat_comfort.crest_warning() {
            warnings.push(msg!("seat: {w}", w => w));
        }
        let stops = summary.end_stops();
        Ok(Self {
            road: road.to_owned(),
            speed_kmh,
            dt: plan.dt,
            peaks,
            peak_times,
            seat_comfort,
            seat_travel: summary.seat_travel().value,
            warnings,
            tyre_contact: summary.tyre_contact(),
            airborne_s: PerWheel::from_corners(summary.airborne_s()),
            first_liftoff_s: summary.first_liftoff(),
            airborne_intervals: PerWheel::from_corners(summary.airborne_intervals()),
            end_stops: EndStops::from_array(stops),
            end_stop_intervals: PerStop::from_array(summary.end_stop_intervals()),
            end_stop_hits: stops.iter().map(|s| s.hits).sum(),
            max_stop_force_n: stops.iter().map(|s| s.max_force_n).fold(0.0, f64::max),
        })
    }
}
