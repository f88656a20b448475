//! "Tuning map on this floor" in "Seat on this floor": the seat figure (a_w, VDV or SEAT)
//! over k_seat × c_seat on the floor in use, computed by the engine cell by cell across
//! frames ([`FloorTuneJob`]) and drawn by the tuning tab's heat map
//! ([`crate::app::extras::Heatmap`]); a click on a cell sets k_seat and c_seat through the
//! one path of every setting. The travel limit is `seat_stroke` when the seat has end stops,
//! else the limit set here; refused cells are counted with the engine's first reason. A
//! linear seat's a_w and SEAT are computed in the frequency domain ([`Domain::fastest`],
//! [`crate::seat::spectral`]); VDV and a seat with end stops in the time domain.

use egui::Ui;

use super::floor_request::FloorMapRequest;
use crate::analysis::tune::{Best, TuneSettings};
use crate::app::extras::tune::{edges_in_words, grid_picker, travel_limit_field, workers_failed};
use crate::app::extras::{ExtrasAction, Heatmap};
use crate::app::i18n::{num, tr, trf};
use crate::app::{RideLabApp, describe};
use crate::seat::SeatColumn;
use crate::seat::tune::{Domain, FloorMetric, FloorTuneJob};
use crate::settings::{Key, Value};

/// Milliseconds of computing per frame with a clock (the page keeps drawing).
const COMPUTE_BUDGET_MS: f64 = 40.0;
/// Cells per frame without a clock (native tests).
const CELLS_PER_FRAME: usize = 8;

/// What a map was computed from; a change restarts it.
#[derive(Debug, Clone, PartialEq)]
struct MapKey {
    /// The seat column, its k_seat and c_seat neutralised (the map sweeps them).
    column: SeatColumn,
    floor_id: u64,
    settings: TuneSettings,
    metric: FloorMetric,
}

/// State of the map on the floor.
pub(in crate::app) struct FloorMapView {
    /// The map is shown (and computed).
    pub(in crate::app) on: bool,
    metric: FloorMetric,
    /// Ranges, grid, and the travel limit (m) when the seat has no end stops.
    settings: TuneSettings,
    job: Option<FloorTuneJob>,
    key: Option<MapKey>,
    error: Option<String>,
    /// The job's id while its rows are with the page's workers (the tuning tab's runner).
    remote: Option<u64>,
    /// Why the map is computed on the page's thread although there are workers.
    notice: Option<String>,
}

impl Default for FloorMapView {
    fn default() -> Self {
        Self {
            on: false,
            metric: FloorMetric::Seat,
            settings: TuneSettings::default(),
            job: None,
            key: None,
            error: None,
            remote: None,
            notice: None,
        }
    }
}

fn metric_text(m: FloorMetric) -> (&'static str, &'static str) {
    match m {
        FloorMetric::Aw => (tr("seat a_w"), "m/s²"),
        FloorMetric::Vdv => (tr("seat VDV"), "m/s^1.75"),
        FloorMetric::Seat => ("SEAT", "%"),
    }
}

impl RideLabApp {
    /// Fraction of the map on the floor computed (0 to 1; 0 when it is off).
    pub fn seat_floor_map_progress(&self) -> f64 {
        let m = &self.record.seat.map;
        match (&m.job, m.on) {
            (Some(j), true) => j.progress(),
            _ => 0.0,
        }
    }

    /// Starts the map again when its inputs changed, and computes this frame's share.
    fn advance_floor_map(&mut self, ui: &Ui) {
        let mut column = SeatColumn::of(&self.settings.vehicle);
        column.k_seat = 1.0;
        column.c_seat = 0.0;
        let clock = self.clock;
        let Some(floor_id) = self.record.seat.floor().map(|b| b.id) else {
            return;
        };
        // The limit only selects among computed cells: it does not restart the map.
        let mut settings = self.record.seat.map.settings.clone();
        settings.travel_limit = 1.0;
        let key = MapKey {
            column,
            floor_id,
            settings,
            metric: self.record.seat.map.metric,
        };
        if self.record.seat.map.key.as_ref() != Some(&key) {
            let floor = self
                .record
                .seat
                .floor()
                .map_or_else(|| Err(tr("no floor").to_owned()), |b| b.floor.clone());
            // A linear seat's a_w and SEAT in the frequency domain (one inverse FFT a cell).
            let domain = Domain::fastest(&column, key.metric);
            let job = floor.and_then(|f| {
                FloorTuneJob::in_domain(column, f, &key.settings, key.metric, domain)
                    .map_err(|e| crate::app::i18n::error_text(&e))
            });
            // The text for the page's workers, when there are some that work (it carries a
            // record's whole CSV).
            let workers = self.tabs.tune.runner.is_some() && self.record.seat.map.notice.is_none();
            let source = workers.then(|| self.record.seat.floor_text()).flatten();
            let request = source.map(|floor| FloorMapRequest {
                settings: self.settings.clone(),
                tune: key.settings.clone(),
                metric: key.metric,
                domain,
                floor,
            });
            let view = &mut self.record.seat.map;
            if let (Some(id), Some(runner)) = (view.remote.take(), self.tabs.tune.runner.as_mut()) {
                runner.cancel(id);
            }
            (view.job, view.error) = match job {
                Ok(j) => (Some(j), None),
                Err(e) => (None, Some(e)),
            };
            view.key = Some(key);
            // The rows to the page's workers, when there are some that work.
            if let (Some(runner), Some(job), Some(request), None) = (
                self.tabs.tune.runner.as_mut(),
                view.job.as_ref(),
                request,
                view.notice.as_ref(),
            ) {
                let rows: Vec<usize> = (0..job.grid()).collect();
                match runner.start(&request.to_text(), &rows, runner.workers()) {
                    Ok(id) => view.remote = Some(id),
                    Err(reason) => view.notice = Some(workers_failed(&reason)),
                }
            }
        }
        let view = &mut self.record.seat.map;
        let Some(job) = view.job.as_mut() else {
            return;
        };
        if job.is_done() {
            view.remote = None;
            return;
        }
        if let (Some(id), Some(runner)) = (view.remote, self.tabs.tune.runner.as_mut()) {
            for (i, row) in runner.poll(id) {
                // A row that does not fit is left to be computed here.
                let _ = job.put_row(i, row);
            }
            match runner.failure() {
                Some(reason) => {
                    view.remote = None;
                    view.notice = Some(workers_failed(&reason));
                }
                None => {
                    if job.is_done() {
                        view.remote = None;
                    } else {
                        // The runner asks for a frame when a row arrives; this is the net.
                        ui.ctx()
                            .request_repaint_after(std::time::Duration::from_millis(100));
                    }
                    return;
                }
            }
        }
        match clock {
            Some(now) => {
                let start = now();
                while now() - start < COMPUTE_BUDGET_MS && job.step() {}
            }
            None => {
                for _ in 0..CELLS_PER_FRAME {
                    if !job.step() {
                        break;
                    }
                }
            }
        }
        ui.ctx().request_repaint();
    }
}

/// The map's controls, progress, heat map and best cell, when it is on.
pub(super) fn show(app: &mut RideLabApp, ui: &mut Ui) {
    if !app.record.seat.map.on {
        return;
    }
    ui.add_space(6.0);
    let h = ui.heading(tr("The seat tuning map on this floor"));
    describe::heading(&h, 3);
    controls(app, ui);
    app.advance_floor_map(ui);
    let vehicle = app.settings.vehicle.clone();
    let stroke = vehicle.contact.seat_stroke;
    let view = &app.record.seat.map;
    if let Some(e) = &view.error {
        ui.colored_label(ui.visuals().error_fg_color, e);
        return;
    }
    let Some(job) = &view.job else {
        return;
    };
    if let Some(n) = &view.notice {
        ui.colored_label(ui.visuals().warn_fg_color, n);
    }
    let done = job.is_done();
    let p = job.progress() as f32;
    let text = progress_text(done, p, job.map().domain);
    ui.add(
        egui::ProgressBar::new(p)
            .text(text)
            .desired_width(ui.available_width().min(260.0)),
    );
    let out = job.map();
    let map = &out.map;
    let limit = stroke.unwrap_or(view.settings.travel_limit);
    let best = done.then(|| map.best_within(limit)).flatten();
    let (name, unit) = metric_text(out.shown);
    let (_, actions) = Heatmap {
        map,
        travel_limit: limit,
        log_colours: true,
        best,
        label: Some((name, unit)),
    }
    .ui(ui, &vehicle);
    crate::app::extras::heatmap::refused_cells_line(ui, map);
    let by = if stroke.is_some() {
        "seat_stroke"
    } else {
        tr("the travel limit")
    };
    best_lines(ui, done.then_some(best), limit, by, (name, unit));
    for a in actions {
        match a {
            ExtrasAction::SetVehicle { param, value } => {
                if let Err(e) = app.set(Key::Param(param), Value::Number(value)) {
                    app.notice(trf(
                        "Tuning map on this floor: {error}",
                        &[("error", &crate::app::i18n::error_text(&e))],
                    ));
                }
            }
        }
    }
}

/// The progress bar's text: done or how far, and in which domain the cells are computed.
fn progress_text(done: bool, p: f32, domain: Domain) -> String {
    let domain = match domain {
        Domain::Frequency => tr("frequency domain"),
        Domain::Time => tr("time domain"),
    };
    if done {
        trf("map complete ({domain})", &[("domain", &domain)])
    } else {
        trf(
            "computing… {percent} % ({domain})",
            &[
                ("percent", &num(&format!("{:.0}", p * 100.0))),
                ("domain", &domain),
            ],
        )
    }
}

/// The best cell within `limit` (m) in words, set `by` the seat's stroke or the travel limit;
/// `best` is `None` until the map is complete.
fn best_lines(
    ui: &mut Ui,
    best: Option<Option<Best>>,
    limit: f64,
    by: &str,
    (name, unit): (&str, &str),
) {
    let limit_mm = limit * 1000.0;
    match best {
        None => {
            ui.label(tr("The best cell is marked when the map is complete."));
        }
        Some(Some(b)) => {
            ui.label(trf(
                "Best (star) within {limit} mm of travel ({by}): k_seat = {k} N/m, c_seat = \
                 {c} N·s/m: {metric} = {value} {unit}, travel {travel} mm. Click a cell to use it.",
                &[
                    ("limit", &num(&format!("{limit_mm:.0}"))),
                    ("by", &by),
                    ("k", &num(&format!("{:.0}", b.k_seat))),
                    ("c", &num(&format!("{:.0}", b.c_seat))),
                    ("metric", &name),
                    ("value", &num(&format!("{:.4}", b.value))),
                    ("unit", &unit),
                    ("travel", &num(&format!("{:.1}", b.travel * 1000.0))),
                ],
            ));
            if b.on_edge {
                ui.colored_label(
                    ui.visuals().warn_fg_color,
                    trf(
                        "The best cell lies on the edge of the grid: {edges}; widen that range.",
                        &[("edges", &edges_in_words(&b.edges))],
                    ),
                );
            }
        }
        Some(None) => {
            ui.label(trf(
                "No cell keeps the seat travel within {limit} mm ({by}).",
                &[("limit", &num(&format!("{limit_mm:.0}"))), ("by", &by)],
            ));
        }
    }
}

/// Metric, grid and travel limit (the ranges are `ridelab seat --tune`'s: k_seat 2000–40 000
/// N/m, c_seat 100–4000 N·s/m, log-spaced).
fn controls(app: &mut RideLabApp, ui: &mut Ui) {
    let has_stroke = app.settings.vehicle.contact.seat_stroke.is_some();
    let view = &mut app.record.seat.map;
    let s = &mut view.settings;
    ui.horizontal_wrapped(|ui| {
        let name = ui.label(tr("figure:")).id;
        egui::ComboBox::from_id_salt("ridelab_seat_map_metric")
            .selected_text(metric_text(view.metric).0)
            .show_ui(ui, |ui| {
                for m in FloorMetric::ALL {
                    if ui
                        .selectable_label(view.metric == m, metric_text(m).0)
                        .clicked()
                    {
                        view.metric = m;
                    }
                }
            })
            .response
            .labelled_by(name);
        grid_picker(ui, "ridelab_seat_map_grid", &mut s.grid, &[8, 16, 24, 32]);
        if !has_stroke {
            travel_limit_field(ui, tr("travel limit:"), &mut s.travel_limit);
        }
    });
}
