//! The seat-tuning map: a heatmap of a seat metric over k_seat × c_seat, computed cell by
//! cell across frames with [`TuneJob::step`], with the travel limit hatched and contoured,
//! the current setting ringed and the best allowed cell starred; a click sets k and c.

use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Shape, Stroke, StrokeKind, pos2, vec2};

use super::{ExtrasAction, colour_scale, log_ticks, short_number};
use crate::analysis::tune::{Best, Combine, Metric, TuneMap, TuneSettings};
use crate::model::vehicle::{Param, Vehicle};
use crate::pipeline::scenario::{PAPER_SPEEDS_KMH, Scenario};
use crate::pipeline::tune::TuneJob;

/// Most cells computed in one frame.
const MAX_CELLS_PER_FRAME: usize = 16;

/// With a clock: milliseconds of computing per frame. The page keeps drawing (at worst at
/// ~15 frames per second) while the map fills as fast as the frames allow.
const COMPUTE_BUDGET_MS: f64 = 50.0;

/// The cell `(i, j)` (i along k_seat, left to right; j along c_seat, bottom to top) of a
/// `grid × grid` map drawn in `map_rect`.
pub fn cell_rect(map_rect: Rect, grid: usize, i: usize, j: usize) -> Rect {
    let n = grid.max(1) as f32;
    let (w, h) = (map_rect.width() / n, map_rect.height() / n);
    let x0 = map_rect.left() + i as f32 * w;
    let y1 = map_rect.bottom() - j as f32 * h;
    Rect::from_min_max(pos2(x0, y1 - h), pos2(x0 + w, y1))
}

/// The cell under the screen position `pos`, if it is inside the map.
pub fn cell_at(map_rect: Rect, grid: usize, pos: Pos2) -> Option<(usize, usize)> {
    if !map_rect.contains(pos) || grid == 0 {
        return None;
    }
    let n = grid as f32;
    let i = ((pos.x - map_rect.left()) / map_rect.width() * n).floor() as usize;
    let j = ((map_rect.bottom() - pos.y) / map_rect.height() * n).floor() as usize;
    Some((i.min(grid - 1), j.min(grid - 1)))
}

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
        }
    }
}

fn metric_label(m: Metric) -> &'static str {
    match m {
        Metric::Vdv => "VDV",
        Metric::Aw => "a_w (r.m.s.)",
        Metric::Mtvv => "MTVV",
        Metric::Peak => "peak acceleration",
    }
}

fn metric_unit(m: Metric) -> &'static str {
    match m {
        Metric::Vdv => "m/s^1.75",
        _ => "m/s²",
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

    /// The error that stopped the map, if any.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    fn key(&self, vehicle: &Vehicle, scenario: &Scenario) -> Key {
        // The map sweeps k_seat and c_seat itself: the vehicle's own values do not matter.
        let mut v = vehicle.clone();
        v.k_seat = 1.0;
        v.c_seat = 0.0;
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
        match TuneJob::new(&key.vehicle, key.scenarios.clone(), settings) {
            Ok(job) => {
                self.job = Some(job);
                self.error = None;
                self.running = true;
            }
            Err(e) => {
                self.job = None;
                self.error = Some(e.to_string());
                self.running = false;
            }
        }
        self.cells_per_frame = (MAX_CELLS_PER_FRAME / 2 / key.scenarios.len()).max(1);
        self.key = Some(key);
    }

    /// Computes this frame's share of cells, adapting the share to the last frame's length.
    fn advance(&mut self, ui: &egui::Ui) {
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
        self.best_line(ui);
        actions
    }

    fn controls(&mut self, ui: &mut egui::Ui, scenario: &Scenario) {
        ui.horizontal_wrapped(|ui| {
            ui.label("metric:");
            egui::ComboBox::from_id_salt("extras_tune_metric")
                .selected_text(metric_label(self.settings.metric))
                .show_ui(ui, |ui| {
                    for m in Metric::ALL {
                        ui.selectable_value(&mut self.settings.metric, m, metric_label(m));
                    }
                });
            ui.separator();
            ui.radio_value(
                &mut self.all_speeds,
                false,
                format!("{} at {:.0} km/h", scenario.road.name(), scenario.speed_kmh),
            );
            ui.radio_value(&mut self.all_speeds, true, "the paper's five speeds");
            if self.all_speeds {
                ui.selectable_value(&mut self.settings.combine, Combine::Worst, "worst");
                ui.selectable_value(&mut self.settings.combine, Combine::Mean, "mean");
            }
        });
        ui.horizontal_wrapped(|ui| {
            let mut mm = self.settings.travel_limit * 1000.0;
            ui.label("seat travel limit:");
            if ui
                .add(
                    egui::DragValue::new(&mut mm)
                        .range(1.0..=500.0)
                        .speed(0.5)
                        .suffix(" mm"),
                )
                .changed()
            {
                self.settings.travel_limit = mm / 1000.0;
            }
            ui.separator();
            ui.label("grid:");
            egui::ComboBox::from_id_salt("extras_tune_grid")
                .selected_text(format!("{0} × {0}", self.settings.grid))
                .show_ui(ui, |ui| {
                    for g in [8usize, 16, 24, 32, 48] {
                        ui.selectable_value(&mut self.settings.grid, g, format!("{g} × {g}"));
                    }
                });
            ui.separator();
            let (mut k0, mut k1) = self.settings.k_range;
            let (mut c0, mut c1) = self.settings.c_range;
            ui.label("k:");
            ui.add(
                egui::DragValue::new(&mut k0)
                    .range(100.0..=k1 * 0.99)
                    .speed(50.0),
            );
            ui.label("–");
            ui.add(
                egui::DragValue::new(&mut k1)
                    .range(k0 * 1.01..=1e7)
                    .speed(50.0),
            );
            ui.label("N/m   c:");
            ui.add(
                egui::DragValue::new(&mut c0)
                    .range(1.0..=c1 * 0.99)
                    .speed(10.0),
            );
            ui.label("–");
            ui.add(
                egui::DragValue::new(&mut c1)
                    .range(c0 * 1.01..=1e6)
                    .speed(10.0),
            );
            ui.label("N·s/m");
            self.settings.k_range = (k0, k1);
            self.settings.c_range = (c0, c1);
            ui.separator();
            ui.checkbox(&mut self.log_colours, "log colours");
        });
    }

    fn progress_row(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            let done = self.is_done();
            let p = self.progress() as f32;
            let text = if done {
                "map complete".to_owned()
            } else if self.running {
                format!("computing… {:.0} %", p * 100.0)
            } else {
                format!("cancelled at {:.0} %", p * 100.0)
            };
            let bar_w = ui.available_width().min(260.0);
            ui.add(egui::ProgressBar::new(p).text(text).desired_width(bar_w));
            if ui.button("Restart").clicked()
                && let Some(key) = self.key.clone()
            {
                self.restart(key);
            }
            if self.running {
                if ui.button("Cancel").clicked() {
                    self.running = false;
                }
            } else if !done && self.job.is_some() && ui.button("Resume").clicked() {
                self.running = true;
                ui.ctx().request_repaint();
            }
        });
    }

    fn best_line(&self, ui: &mut egui::Ui) {
        let Some(job) = &self.job else { return };
        let unit = metric_unit(job.map().metric);
        let limit_mm = self.settings.travel_limit * 1000.0;
        if !job.is_done() {
            ui.label("The best cell is marked when the map is complete.");
        } else if let Some(b) = self.best() {
            ui.label(format!(
                "Best (star) within {limit_mm:.0} mm of travel: k_seat = {:.0} N/m, c_seat = {:.0} N·s/m: {} = {:.4} {unit}, travel {:.1} mm. Click a cell to use it.",
                b.k_seat,
                b.c_seat,
                metric_label(job.map().metric),
                b.value,
                b.travel * 1000.0
            ));
            if b.on_edge {
                ui.colored_label(
                    ui.visuals().warn_fg_color,
                    format!(
                        "The best cell lies on the edge of the grid: {}, so the optimum may lie \
                         outside the ranges searched; widen that range. (A softer seat travels \
                         further: the travel limit and end stops, seat_stroke, are what hold it \
                         back.)",
                        b.edges.describe()
                    ),
                );
            }
        } else {
            ui.label(format!(
                "No cell keeps the seat travel within {limit_mm:.0} mm."
            ));
        }
    }

    fn heatmap(&mut self, ui: &mut egui::Ui, vehicle: &Vehicle) -> Option<Vec<ExtrasAction>> {
        let job = self.job.as_ref()?;
        let map = job.map();
        let width = ui.available_width().clamp(320.0, 900.0);
        let height = (width * 0.62).clamp(260.0, 560.0);
        let (response, painter) = ui.allocate_painter(vec2(width, height), Sense::click());
        let outer = response.rect;
        let g = MapGeometry::new(
            map,
            Rect::from_min_max(outer.min + vec2(62.0, 22.0), outer.max - vec2(100.0, 62.0)),
        );
        self.map_rect = Some(g.rect);
        let ink = Ink {
            text: ui.visuals().text_color(),
            font: FontId::proportional(11.0),
        };
        let limit = self.settings.travel_limit;
        let scale = ColourRange::of(map, self.log_colours);

        painter.rect_filled(g.rect, 0.0, ui.visuals().extreme_bg_color);
        draw_cells(&painter, &g, map, &scale, limit);
        draw_contour(&painter, &g, map, limit);
        painter.rect_stroke(g.rect, 0.0, Stroke::new(1.0, ink.text), StrokeKind::Outside);
        draw_axes(&painter, &g, &ink);
        draw_colour_legend(&painter, &g, map, &scale, &ink, limit);
        draw_markers(&painter, &g, &ink, vehicle, self.best());
        Some(interact(response, &painter, &g, map))
    }
}

/// Where the map lies on screen and how its log axes map to it.
struct MapGeometry {
    /// The cells' rectangle.
    rect: Rect,
    /// Cells per axis.
    n: usize,
    /// Stiffness and damping axis ranges (N/m, N·s/m).
    kr: (f64, f64),
    cr: (f64, f64),
}

impl MapGeometry {
    fn new(map: &TuneMap, rect: Rect) -> Self {
        let n = map.k_seat.len();
        Self {
            rect,
            n,
            kr: (map.k_seat[0], map.k_seat[n - 1]),
            cr: (map.c_seat[0], map.c_seat[n - 1]),
        }
    }

    /// Fractional cell index of `value` on a log axis spanning `(a, b)`.
    fn pos_of(&self, value: f64, (a, b): (f64, f64)) -> f64 {
        (value / a).ln() / (b / a).ln() * (self.n - 1) as f64
    }

    fn cell0(&self) -> Rect {
        cell_rect(self.rect, self.n, 0, 0)
    }

    /// Screen x of fractional stiffness index `u`.
    fn sx(&self, u: f64) -> f32 {
        let c = self.cell0();
        c.center().x + u as f32 * c.width()
    }

    /// Screen y of fractional damping index `u`.
    fn sy(&self, u: f64) -> f32 {
        let c = self.cell0();
        c.center().y - u as f32 * c.height()
    }

    /// The screen point of a (k_seat, c_seat) setting.
    fn point(&self, k: f64, c: f64) -> Pos2 {
        pos2(
            self.sx(self.pos_of(k, self.kr)),
            self.sy(self.pos_of(c, self.cr)),
        )
    }
}

/// Text colour and font of the map's labels.
struct Ink {
    text: Color32,
    font: FontId,
}

/// The colour scale over the computed cells, linear or logarithmic.
struct ColourRange {
    lo: f64,
    hi: f64,
    log: bool,
}

impl ColourRange {
    fn of(map: &TuneMap, log_wanted: bool) -> Self {
        let finite = || {
            map.values
                .iter()
                .flatten()
                .copied()
                .filter(|v| v.is_finite())
        };
        let lo = finite().fold(f64::INFINITY, f64::min);
        let hi = finite().fold(f64::NEG_INFINITY, f64::max);
        Self {
            lo,
            hi,
            log: log_wanted && lo > 0.0,
        }
    }

    /// Position 0 … 1 of `v` on the scale.
    fn norm(&self, v: f64) -> f32 {
        let (lo, hi) = (self.lo, self.hi);
        if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
            return 0.5;
        }
        if self.log {
            ((v.ln() - lo.ln()) / (hi.ln() - lo.ln())) as f32
        } else {
            ((v - lo) / (hi - lo)) as f32
        }
    }

    /// The value at position `t` (0 … 1) of the scale.
    fn at(&self, t: f64) -> f64 {
        if self.log {
            (self.lo.ln() + t * (self.hi.ln() - self.lo.ln())).exp()
        } else {
            self.lo + t * (self.hi - self.lo)
        }
    }
}

/// The coloured cells; cells beyond the travel limit hatched.
fn draw_cells(
    painter: &egui::Painter,
    g: &MapGeometry,
    map: &TuneMap,
    scale: &ColourRange,
    limit: f64,
) {
    let hatch = Stroke::new(1.2, Color32::from_rgba_unmultiplied(255, 255, 255, 170));
    for i in 0..g.n {
        for j in 0..g.n {
            let r = cell_rect(g.rect, g.n, i, j);
            let v = map.values[i][j];
            if !v.is_finite() {
                continue;
            }
            painter.rect_filled(r, 0.0, colour_scale(scale.norm(v)));
            if map.travel[i][j] > limit {
                painter.line_segment([r.left_bottom(), r.right_top()], hatch);
                painter.line_segment(
                    [
                        r.left_bottom() + vec2(r.width() * 0.5, 0.0),
                        r.right_top() + vec2(0.0, r.height() * 0.5),
                    ],
                    hatch,
                );
                painter.line_segment(
                    [
                        r.left_bottom() - vec2(0.0, r.height() * 0.5),
                        r.right_top() - vec2(r.width() * 0.5, 0.0),
                    ],
                    hatch,
                );
            }
        }
    }
}

/// The contour travel = limit through the cell centres (marching squares).
fn draw_contour(painter: &egui::Painter, g: &MapGeometry, map: &TuneMap, limit: f64) {
    let contour = Stroke::new(2.5, Color32::WHITE);
    let to_screen = |(x, y): (f64, f64)| pos2(g.sx(x), g.sy(y));
    for seg in contour_segments(&map.travel, limit) {
        painter.line_segment([to_screen(seg.0), to_screen(seg.1)], contour);
    }
}

/// Ticks at 1, 2, 5 × 10ⁿ on both log axes, and the axis titles.
fn draw_axes(painter: &egui::Painter, g: &MapGeometry, ink: &Ink) {
    let tick = Stroke::new(1.0, ink.text);
    let r = g.rect;
    for k in log_ticks(g.kr.0, g.kr.1) {
        let x = g.sx(g.pos_of(k, g.kr));
        painter.line_segment([pos2(x, r.bottom()), pos2(x, r.bottom() + 5.0)], tick);
        painter.text(
            pos2(x, r.bottom() + 6.0),
            Align2::CENTER_TOP,
            short_number(k),
            ink.font.clone(),
            ink.text,
        );
    }
    for c in log_ticks(g.cr.0, g.cr.1) {
        let y = g.sy(g.pos_of(c, g.cr));
        painter.line_segment([pos2(r.left() - 5.0, y), pos2(r.left(), y)], tick);
        painter.text(
            pos2(r.left() - 7.0, y),
            Align2::RIGHT_CENTER,
            short_number(c),
            ink.font.clone(),
            ink.text,
        );
    }
    painter.text(
        pos2(r.center().x, r.bottom() + 22.0),
        Align2::CENTER_TOP,
        "seat stiffness k_seat (N/m), log scale",
        FontId::proportional(12.0),
        ink.text,
    );
    painter.text(
        pos2(r.left() - 56.0, r.top() - 6.0),
        Align2::LEFT_BOTTOM,
        "seat damping c_seat (N·s/m), log scale",
        FontId::proportional(12.0),
        ink.text,
    );
}

/// The colour bar with five value ticks, its title, and the hatching note.
fn draw_colour_legend(
    painter: &egui::Painter,
    g: &MapGeometry,
    map: &TuneMap,
    scale: &ColourRange,
    ink: &Ink,
    limit: f64,
) {
    let tick = Stroke::new(1.0, ink.text);
    let bar = Rect::from_min_max(
        pos2(g.rect.right() + 14.0, g.rect.top()),
        pos2(g.rect.right() + 30.0, g.rect.bottom()),
    );
    let steps = 48;
    for s in 0..steps {
        let t0 = s as f32 / steps as f32;
        let r = Rect::from_min_max(
            pos2(
                bar.left(),
                bar.bottom() - bar.height() * (t0 + 1.0 / steps as f32),
            ),
            pos2(bar.right(), bar.bottom() - bar.height() * t0 + 0.5),
        );
        painter.rect_filled(r, 0.0, colour_scale(t0 + 0.5 / steps as f32));
    }
    painter.rect_stroke(bar, 0.0, tick, StrokeKind::Outside);
    if scale.hi > scale.lo {
        for s in 0..=4 {
            let t = s as f64 / 4.0;
            let y = bar.bottom() - bar.height() * t as f32;
            painter.line_segment([pos2(bar.right(), y), pos2(bar.right() + 4.0, y)], tick);
            painter.text(
                pos2(bar.right() + 6.0, y),
                Align2::LEFT_CENTER,
                format!("{:.3}", scale.at(t)),
                ink.font.clone(),
                ink.text,
            );
        }
    }
    painter.text(
        pos2(bar.left(), bar.top() - 6.0),
        Align2::LEFT_BOTTOM,
        format!("{} ({})", metric_label(map.metric), metric_unit(map.metric)),
        ink.font.clone(),
        ink.text,
    );
    painter.text(
        pos2(g.rect.center().x, g.rect.bottom() + 40.0),
        Align2::CENTER_TOP,
        format!(
            "hatched: travel > {:.0} mm; white line: travel = limit",
            limit * 1000.0
        ),
        ink.font.clone(),
        ink.text,
    );
}

/// The current setting (a ring, or a note when it is off the map) and the best allowed
/// cell (a star).
fn draw_markers(
    painter: &egui::Painter,
    g: &MapGeometry,
    ink: &Ink,
    vehicle: &Vehicle,
    best: Option<Best>,
) {
    let (ck, cc) = (
        g.pos_of(vehicle.k_seat, g.kr),
        g.pos_of(vehicle.c_seat, g.cr),
    );
    let span = -0.5..=(g.n as f64 - 0.5);
    if span.contains(&ck) && span.contains(&cc) {
        let p = g.point(vehicle.k_seat, vehicle.c_seat);
        painter.circle_stroke(p, 8.0, Stroke::new(3.5, Color32::BLACK));
        painter.circle_stroke(p, 8.0, Stroke::new(2.0, Color32::WHITE));
    } else {
        painter.text(
            g.rect.left_top() + vec2(4.0, 4.0),
            Align2::LEFT_TOP,
            "current setting is outside the map",
            ink.font.clone(),
            Color32::WHITE,
        );
    }
    if let Some(b) = best {
        star(
            painter,
            g.point(b.k_seat, b.c_seat),
            10.0,
            Color32::from_rgb(255, 80, 60),
        );
    }
}

/// Hover: the cell outlined with its figures; click: use the cell's setting.
fn interact(
    response: egui::Response,
    painter: &egui::Painter,
    g: &MapGeometry,
    map: &TuneMap,
) -> Vec<ExtrasAction> {
    let mut actions = Vec::new();
    let mut response = response;
    if let Some(pos) = response.hover_pos()
        && let Some((i, j)) = cell_at(g.rect, g.n, pos)
    {
        painter.rect_stroke(
            cell_rect(g.rect, g.n, i, j),
            0.0,
            Stroke::new(1.5, Color32::WHITE),
            StrokeKind::Inside,
        );
        let (k, c, v, t) = (
            map.k_seat[i],
            map.c_seat[j],
            map.values[i][j],
            map.travel[i][j],
        );
        let unit = metric_unit(map.metric);
        let name = metric_label(map.metric);
        response = response.on_hover_ui_at_pointer(|ui| {
            ui.label(format!("k_seat = {k:.0} N/m"));
            ui.label(format!("c_seat = {c:.0} N·s/m"));
            if v.is_finite() {
                ui.label(format!("{name} = {v:.4} {unit}"));
                ui.label(format!("seat travel = {:.1} mm", t * 1000.0));
            } else {
                ui.label("not computed yet");
            }
            ui.weak("click to use this setting");
        });
    }
    if response.clicked()
        && let Some(pos) = response.interact_pointer_pos()
        && let Some((i, j)) = cell_at(g.rect, g.n, pos)
    {
        actions.push(ExtrasAction::SetVehicle {
            param: Param::KSeat,
            value: map.k_seat[i],
        });
        actions.push(ExtrasAction::SetVehicle {
            param: Param::CSeat,
            value: map.c_seat[j],
        });
    }
    actions
}

/// A five-pointed star centred at `c`, outer radius `r`.
fn star(painter: &egui::Painter, c: Pos2, r: f32, fill: Color32) {
    let pts: Vec<Pos2> = (0..10)
        .map(|i| {
            let a = std::f32::consts::PI * (i as f32 / 5.0) - std::f32::consts::FRAC_PI_2;
            let rr = if i % 2 == 0 { r } else { r * 0.45 };
            c + vec2(a.cos(), a.sin()) * rr
        })
        .collect();
    // Non-convex: fill as five triangles around the centre plus the inner pentagon.
    for i in 0..5 {
        let (a, b, d) = (pts[(2 * i + 9) % 10], pts[2 * i], pts[2 * i + 1]);
        painter.add(Shape::convex_polygon(vec![a, b, d], fill, Stroke::NONE));
    }
    let inner: Vec<Pos2> = (0..5).map(|i| pts[2 * i + 1]).collect();
    painter.add(Shape::convex_polygon(inner, fill, Stroke::NONE));
    painter.add(Shape::closed_line(pts, Stroke::new(1.5, Color32::BLACK)));
}

/// Segments of the contour `field = level` through a grid of values at integer points
/// (`field[i][j]` at x = i, y = j), by marching squares; NaN squares are skipped.
pub fn contour_segments(field: &[Vec<f64>], level: f64) -> Vec<((f64, f64), (f64, f64))> {
    let mut out = Vec::new();
    let n = field.len();
    for i in 0..n.saturating_sub(1) {
        let m = field[i].len().min(field[i + 1].len());
        for j in 0..m.saturating_sub(1) {
            // Corners counter-clockwise from (i, j).
            let corners = [
                ((i as f64, j as f64), field[i][j]),
                (((i + 1) as f64, j as f64), field[i + 1][j]),
                (((i + 1) as f64, (j + 1) as f64), field[i + 1][j + 1]),
                ((i as f64, (j + 1) as f64), field[i][j + 1]),
            ];
            if corners.iter().any(|c| !c.1.is_finite()) {
                continue;
            }
            let mut cross = Vec::with_capacity(4);
            for e in 0..4 {
                let (pa, a) = corners[e];
                let (pb, b) = corners[(e + 1) % 4];
                if (a > level) != (b > level) {
                    let f = (level - a) / (b - a);
                    cross.push((pa.0 + f * (pb.0 - pa.0), pa.1 + f * (pb.1 - pa.1)));
                }
            }
            if cross.len() == 2 {
                out.push((cross[0], cross[1]));
            } else if cross.len() == 4 {
                out.push((cross[0], cross[1]));
                out.push((cross[2], cross[3]));
            }
        }
    }
    out
}
