//! The seat-tuning view: its controls (metric, speeds, travel limit, grid, ranges), the map
//! computed row by row by a [`RowRunner`] when the platform gives one (the page's web workers)
//! or cell by cell across frames with [`TuneJob::step`] (alone, or when the runner fails: then
//! with a notice), its progress and the best allowed cell in words; the map itself is drawn by
//! [`super::heatmap`], where a click on a cell sets k and c.

use egui::Rect;

use super::ExtrasAction;
use super::heatmap::{Heatmap, metric_label, metric_unit};
use crate::analysis::tune::{Best, Combine, Edges, Metric, TuneMap, TuneSettings};
use crate::app::i18n::{num, tr, trf};
use crate::app::tune_request::{RowRunner, TuneRequest};
use crate::model::vehicle::Vehicle;
use crate::pipeline::scenario::{PAPER_SPEEDS_KMH, Scenario};
use crate::pipeline::tune::TuneJob;
use crate::settings::Settings;

/// Most cells computed in one frame.
const MAX_CELLS_PER_FRAME: usize = 16;

/// With a clock: milliseconds of computing per frame. The page keeps drawing (at worst at
/// ~15 frames per second) while the map fills as fast as the frames allow.
const COMPUTE_BUDGET_MS: f64 = 50.0;

/// What the map was computed from; a change restarts the map.
#[derive(Debug, Clone, PartialEq)]
struct Key {
    vehicle: Vehicle,
    scenarios: Vec<Scenario>,
    settings: TuneSettings,
}

/// The seat-tuning view: its settings, the job and the cached map.
#[derive(Debug)]
pub struct TuneView {
    /// Ranges, grid, metric, travel limit (m) and how speeds combine.
    pub settings: TuneSettings,
    /// Whether the map covers the paper's five speeds on the current road (else the
    /// scenario's own speed).
    pub all_speeds: bool,
    /// Whether the colours follow log10 of the value.
    pub log_colours: bool,
    job: Option<TuneJob>,
    key: Option<Key>,
    running: bool,
    error: Option<String>,
    cells_per_frame: usize,
    map_rect: Option<Rect>,
    /// A millisecond clock (the page's `performance.now()`); without one, a cell count
    /// per frame adapted to the frame length is used.
    pub clock: Option<fn() -> f64>,
    /// Where rows are computed off the frame loop (the page's web workers), if anywhere.
    pub runner: Option<Box<dyn RowRunner>>,
    /// The job's id and text while its rows are with the runner.
    remote: Option<(u64, String)>,
    /// Why the map is computed here and not by the runner, once it failed.
    notice: Option<String>,
}

impl Default for TuneView {
    fn default() -> Self {
        Self {
            settings: TuneSettings::default(),
            all_speeds: false,
            log_colours: true,
            job: None,
            key: None,
            running: false,
            error: None,
            cells_per_frame: 8,
            map_rect: None,
            clock: None,
            runner: None,
            remote: None,
            notice: None,
        }
    }
}

impl TuneView {
    /// The screen rectangle of the heatmap drawn in the last frame.
    pub fn map_rect(&self) -> Option<Rect> {
        self.map_rect
    }

    /// The map so far (cells not yet computed are NaN).
    pub fn map(&self) -> Option<&TuneMap> {
        self.job.as_ref().map(TuneJob::map)
    }

    /// Whether every cell is computed.
    pub fn is_done(&self) -> bool {
        self.job.as_ref().is_some_and(TuneJob::is_done)
    }

    /// Fraction computed, 0 to 1.
    pub fn progress(&self) -> f64 {
        self.job.as_ref().map_or(0.0, TuneJob::progress)
    }

    /// The best cell within the travel limit, once the map is complete.
    pub fn best(&self) -> Option<Best> {
        let job = self.job.as_ref().filter(|j| j.is_done())?;
        job.map().best_within(self.settings.travel_limit)
    }

    /// Why the map is computed on the page's thread although a runner was given, if it is.
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref()
    }

    /// The error that stopped the map, if any.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    fn key(&self, vehicle: &Vehicle, scenario: &Scenario) -> Key {
        // The map sweeps k_seat and c_seat itself: the vehicle's own values do not matter
        // (the lowest of the ranges: valid values, for the runner's text).
        let mut v = vehicle.clone();
        v.k_seat = self.settings.k_range.0;
        v.c_seat = self.settings.c_range.0;
        let scenarios = if self.all_speeds {
            PAPER_SPEEDS_KMH
                .iter()
                .map(|&s| Scenario {
                    speed_kmh: s,
                    ..scenario.clone()
                })
                .collect()
        } else {
            vec![scenario.clone()]
        };
        let mut settings = self.settings.clone();
        // The limit only selects among computed cells.
        settings.travel_limit = 1.0;
        if !self.all_speeds {
            settings.combine = Combine::Worst;
        }
        Key {
            vehicle: v,
            scenarios,
            settings,
        }
    }

    fn restart(&mut self, key: Key) {
        let mut settings = key.settings.clone();
        settings.travel_limit = self.settings.travel_limit.max(1e-6);
        if let (Some((id, _)), Some(runner)) = (self.remote.take(), self.runner.as_mut()) {
            runner.cancel(id);
        }
        let request = TuneRequest {
            settings: Settings {
                vehicle: key.vehicle.clone(),
                scenario: key.scenarios[0].clone(),
            },
            paper_speeds: self.all_speeds,
            tune: settings.clone(),
        };
        match TuneJob::new(&key.vehicle, key.scenarios.clone(), settings) {
            Ok(job) => {
                self.job = Some(job);
                self.error = None;
                self.running = true;
                self.hand_out(request.to_text());
            }
            Err(e) => {
                self.job = None;
                self.error = Some(crate::app::i18n::error_text(&e));
                self.running = false;
            }
        }
        self.cells_per_frame = (MAX_CELLS_PER_FRAME / 2 / key.scenarios.len()).max(1);
        self.key = Some(key);
    }

    /// Hands the job's rows not yet computed to the runner, if there is one that works and
    /// the job has a text (`text`, or the one it was handed out with).
    fn hand_out(&mut self, text: Option<String>) {
        let (Some(runner), Some(job)) = (self.runner.as_mut(), self.job.as_ref()) else {
            return;
        };
        let Some(text) = text.or_else(|| self.remote.take().map(|(_, t)| t)) else {
            return;
        };
        if self.notice.is_some() {
            return;
        }
        let rows: Vec<usize> = (0..job.grid()).filter(|&i| !job.row_done(i)).collect();
        match runner.start(&text, &rows, runner.workers()) {
            Ok(id) => self.remote = Some((id, text)),
            Err(reason) => self.fall_back(&reason),
        }
    }

    fn fall_back(&mut self, reason: &str) {
        self.remote = None;
        self.notice = Some(workers_failed(reason));
    }

    /// Collects the rows the runner finished; false when the map is computed here.
    fn collect(&mut self, ui: &egui::Ui) -> bool {
        let (Some((id, _)), Some(runner), Some(job)) = (
            self.remote.as_ref(),
            self.runner.as_mut(),
            self.job.as_mut(),
        ) else {
            return false;
        };
        for (i, row) in runner.poll(*id) {
            // A row that does not fit is left to be computed here.
            let _ = job.put_row(i, row);
        }
        if let Some(reason) = runner.failure() {
            self.fall_back(&reason);
            return false;
        }
        if job.is_done() {
            self.running = false;
            self.remote = None;
        } else if self.running {
            // The runner asks for a frame when a row arrives; this is the safety net.
            ui.ctx()
                .request_repaint_after(std::time::Duration::from_millis(100));
        }
        true
    }

    /// Computes this frame's share of cells, adapting the share to the last frame's length.
    fn advance(&mut self, ui: &egui::Ui) {
        if self.collect(ui) {
            return;
        }
        let Some(job) = self.job.as_mut() else {
            return;
        };
        if !self.running || job.is_done() {
            self.running = false;
            return;
        }
        if let Some(now) = self.clock {
            let start = now();
            while now() - start < COMPUTE_BUDGET_MS && job.step() {}
            if job.is_done() {
                self.running = false;
            }
            ui.ctx().request_repaint();
            return;
        }
        let frame = ui.input(|i| i.unstable_dt);
        if frame > 0.06 {
            self.cells_per_frame = (self.cells_per_frame * 3 / 4).max(1);
        } else if frame < 0.03 {
            self.cells_per_frame = (self.cells_per_frame + 1).min(MAX_CELLS_PER_FRAME);
        }
        for _ in 0..self.cells_per_frame {
            if !job.step() {
                break;
            }
        }
        if job.is_done() {
            self.running = false;
        }
        ui.ctx().request_repaint();
    }

    /// Draws the controls and the map; a click on a cell returns the actions setting
    /// `k_seat` and `c_seat` to that cell's values.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        vehicle: &Vehicle,
        scenario: &Scenario,
    ) -> Vec<ExtrasAction> {
        let mut actions = Vec::new();
        self.controls(ui, scenario);
        let key = self.key(vehicle, scenario);
        if self.key.as_ref() != Some(&key) {
            self.restart(key);
        }
        self.advance(ui);
        self.progress_row(ui);
        if let Some(e) = &self.error {
            ui.colored_label(ui.visuals().error_fg_color, e);
            return actions;
        }
        if let Some(a) = self.heatmap(ui, vehicle) {
            actions = a;
        }
        if let Some(job) = &self.job {
            super::heatmap::refused_cells_line(ui, job.map());
        }
        self.best_line(ui);
        actions
    }

    fn controls(&mut self, ui: &mut egui::Ui, scenario: &Scenario) {
        ui.horizontal_wrapped(|ui| {
            let name = ui.label(tr("metric:")).id;
            egui::ComboBox::from_id_salt("extras_tune_metric")
                .selected_text(metric_label(self.settings.metric))
                .show_ui(ui, |ui| {
                    for m in Metric::ALL {
                        ui.selectable_value(&mut self.settings.metric, m, metric_label(m));
                    }
                })
                .response
                .labelled_by(name);
            ui.separator();
            ui.radio_value(
                &mut self.all_speeds,
                false,
                trf(
                    "{road} at {speed} km/h",
                    &[
                        ("road", &scenario.road.name()),
                        ("speed", &num(&format!("{:.0}", scenario.speed_kmh))),
                    ],
                ),
            );
            ui.radio_value(&mut self.all_speeds, true, tr("the paper's five speeds"));
            if self.all_speeds {
                ui.selectable_value(&mut self.settings.combine, Combine::Worst, tr("worst"));
                ui.selectable_value(&mut self.settings.combine, Combine::Mean, tr("mean"));
            }
        });
        ui.horizontal_wrapped(|ui| {
            travel_limit_field(
                ui,
                tr("seat travel limit:"),
                &mut self.settings.travel_limit,
            );
            ui.separator();
            grid_picker(
                ui,
                "extras_tune_grid",
                &mut self.settings.grid,
                &[8, 16, 24, 32, 48],
            );
            ui.separator();
            let (mut k0, mut k1) = self.settings.k_range;
            let (mut c0, mut c1) = self.settings.c_range;
            ui.label("k:");
            ui.add(
                egui::DragValue::new(&mut k0)
                    .custom_parser(crate::app::i18n::parse_number)
                    .range(100.0..=k1 * 0.99)
                    .speed(50.0),
            )
            .accessible_name(tr("k_seat from (N/m)"));
            ui.label("–");
            ui.add(
                egui::DragValue::new(&mut k1)
                    .custom_parser(crate::app::i18n::parse_number)
                    .range(k0 * 1.01..=1e7)
                    .speed(50.0),
            )
            .accessible_name(tr("k_seat to (N/m)"));
            ui.label("N/m   c:");
            ui.add(
                egui::DragValue::new(&mut c0)
                    .custom_parser(crate::app::i18n::parse_number)
                    .range(1.0..=c1 * 0.99)
                    .speed(10.0),
            )
            .accessible_name(tr("c_seat from (N·s/m)"));
            ui.label("–");
            ui.add(
                egui::DragValue::new(&mut c1)
                    .custom_parser(crate::app::i18n::parse_number)
                    .range(c0 * 1.01..=1e6)
                    .speed(10.0),
            )
            .accessible_name(tr("c_seat to (N·s/m)"));
            ui.label("N·s/m");
            self.settings.k_range = (k0, k1);
            self.settings.c_range = (c0, c1);
            ui.separator();
            ui.checkbox(&mut self.log_colours, tr("log colours"));
        });
    }

    fn progress_row(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            let done = self.is_done();
            let p = self.progress() as f32;
            let percent = num(&format!("{:.0}", p * 100.0));
            let text = if done {
                tr("map complete").to_owned()
            } else if self.running {
                match (&self.remote, &self.runner) {
                    (Some(_), Some(r)) => trf(
                        "computing on {workers} workers… {percent} %",
                        &[("workers", &r.workers()), ("percent", &percent)],
                    ),
                    _ => trf("computing… {percent} %", &[("percent", &percent)]),
                }
            } else {
                trf("cancelled at {percent} %", &[("percent", &percent)])
            };
            let bar_w = ui.available_width().min(260.0);
            ui.add(egui::ProgressBar::new(p).text(text).desired_width(bar_w));
            if ui.button(tr("Restart")).clicked()
                && let Some(key) = self.key.clone()
            {
                self.restart(key);
            }
            if self.running {
                if ui.button(tr("Cancel")).clicked() {
                    self.running = false;
                    if let (Some((id, _)), Some(r)) = (&self.remote, self.runner.as_mut()) {
                        r.cancel(*id);
                    }
                }
            } else if !done && self.job.is_some() && ui.button(tr("Resume")).clicked() {
                self.running = true;
                self.hand_out(None);
                ui.ctx().request_repaint();
            }
        });
        if let Some(notice) = &self.notice {
            ui.colored_label(ui.visuals().warn_fg_color, notice);
        }
    }

    fn best_line(&self, ui: &mut egui::Ui) {
        let Some(job) = &self.job else { return };
        let unit = metric_unit(job.map().metric);
        let limit_mm = self.settings.travel_limit * 1000.0;
        if !job.is_done() {
            ui.label(tr("The best cell is marked when the map is complete."));
        } else if let Some(b) = self.best() {
            ui.label(trf(
                "Best (star) within {limit} mm of travel: k_seat = {k} N/m, c_seat = {c} N·s/m: {metric} = {value} {unit}, travel {travel} mm. Click a cell to use it.",
                &[
                    ("limit", &num(&format!("{limit_mm:.0}"))),
                    ("k", &num(&format!("{:.0}", b.k_seat))),
                    ("c", &num(&format!("{:.0}", b.c_seat))),
                    ("metric", &metric_label(job.map().metric)),
                    ("value", &num(&format!("{:.4}", b.value))),
                    ("unit", &unit),
                    ("travel", &num(&format!("{:.1}", b.travel * 1000.0))),
                ],
            ));
            if b.on_edge {
                ui.colored_label(
                    ui.visuals().warn_fg_color,
                    trf(
                        "The best cell lies on the edge of the grid: {edges}, so the optimum may lie \
                         outside the ranges searched; widen that range. (A softer seat travels \
                         further: the travel limit and end stops, seat_stroke, are what hold it \
                         back.)",
                        &[("edges", &edges_in_words(&b.edges))],
                    ),
                );
            }
        } else {
            ui.label(trf(
                "No cell keeps the seat travel within {limit} mm.",
                &[("limit", &num(&format!("{limit_mm:.0}")))],
            ));
        }
    }

    fn heatmap(&mut self, ui: &mut egui::Ui, vehicle: &Vehicle) -> Option<Vec<ExtrasAction>> {
        let job = self.job.as_ref()?;
        let best = self.best();
        let shown = Heatmap {
            map: job.map(),
            travel_limit: self.settings.travel_limit,
            log_colours: self.log_colours,
            best,
            label: None,
        };
        let (rect, actions) = shown.ui(ui, vehicle);
        self.map_rect = Some(rect);
        Some(actions)
    }
}

/// The edges of the grid a best cell lies on, in the page's words (what
/// [`Edges::describe`] says in English): "k_seat is at the low end of its range and c_seat is
/// at the high end of its range"; empty inside the grid.
/// Why a map is computed on the page's thread although a runner was given (this map's and the
/// map on a floor's notice).
pub(crate) fn workers_failed(reason: &str) -> String {
    trf(
        "The map is computed on the page's thread (slower): the workers did not run ({reason}).",
        &[("reason", &reason)],
    )
}

pub(crate) fn edges_in_words(e: &Edges) -> String {
    let k = if e.k_seat_low {
        Some(tr("k_seat is at the low end of its range"))
    } else if e.k_seat_high {
        Some(tr("k_seat is at the high end of its range"))
    } else {
        None
    };
    let c = if e.c_seat_low {
        Some(tr("c_seat is at the low end of its range"))
    } else if e.c_seat_high {
        Some(tr("c_seat is at the high end of its range"))
    } else {
        None
    };
    match (k, c) {
        (Some(k), Some(c)) => trf("{first} and {second}", &[("first", &k), ("second", &c)]),
        (Some(one), None) | (None, Some(one)) => one.to_owned(),
        (None, None) => String::new(),
    }
}

/// The "grid:" choice of a tuning map (n × n cells, n from `choices`), labelled for
/// accessibility; `salt` keeps two maps' pickers apart.
pub(crate) fn grid_picker(ui: &mut egui::Ui, salt: &str, grid: &mut usize, choices: &[usize]) {
    let name = ui.label(tr("grid:")).id;
    egui::ComboBox::from_id_salt(salt)
        .selected_text(format!("{0} × {0}", *grid))
        .show_ui(ui, |ui| {
            for &g in choices {
                ui.selectable_value(grid, g, format!("{g} × {g}"));
            }
        })
        .response
        .labelled_by(name);
}

/// A travel limit `limit_m` (m) edited in millimetres, 1 to 500 mm, labelled `label`.
pub(crate) fn travel_limit_field(ui: &mut egui::Ui, label: &str, limit_m: &mut f64) {
    let mut mm = *limit_m * 1000.0;
    let name = ui.label(label).id;
    if ui
        .add(
            egui::DragValue::new(&mut mm)
                .custom_parser(crate::app::i18n::parse_number)
                .range(1.0..=500.0)
                .speed(0.5)
                .suffix(" mm"),
        )
        .labelled_by(name)
        .changed()
    {
        *limit_m = mm / 1000.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn edges(k_low: bool, k_high: bool, c_low: bool, c_high: bool) -> Edges {
        Edges {
            k_seat_low: k_low,
            k_seat_high: k_high,
            c_seat_low: c_low,
            c_seat_high: c_high,
        }
    }

    #[test]
    fn the_edges_in_english_words_are_the_engines() {
        assert_eq!(
            edges_in_words(&edges(true, false, false, true)),
            "k_seat is at the low end of its range and c_seat is at the high end of its range"
        );
        assert_eq!(
            edges_in_words(&edges(false, false, true, false)),
            "c_seat is at the low end of its range"
        );
        assert_eq!(edges_in_words(&edges(false, false, false, false)), "");
        // Every combination reads as the engine's own description (the CLI's words).
        for bits in 0..16u8 {
            let e = edges(bits & 1 != 0, bits & 2 != 0, bits & 4 != 0, bits & 8 != 0);
            assert_eq!(edges_in_words(&e), e.describe(), "{e:?}");
        }
    }
}
