//! The seat-tuning heatmap: a seat metric over k_seat × c_seat on log axes, the cells
//! coloured on a linear or log scale, those beyond the travel limit hatched, the limit's
//! contour ([`crate::analysis::contour`]), the current setting ringed and the best allowed
//! cell starred; hover names a cell's figures, a click asks to use its k and c.

use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Shape, Stroke, StrokeKind, pos2, vec2};

use super::{ExtrasAction, colour_scale, log_ticks, short_number};
use crate::analysis::contour::contour_segments;
use crate::analysis::tune::{Best, Metric, TuneMap};
use crate::app::i18n::{num, tr, trf};
use crate::model::vehicle::{Param, Vehicle};

/// Says how many of `map`'s cells the engine refused (they are left blank) and why the first
/// was, in the interface's language; nothing when none was.
pub fn refused_cells_line(ui: &mut egui::Ui, map: &TuneMap) {
    if map.failed_cells == 0 {
        return;
    }
    let reason = map
        .first_failure
        .as_ref()
        .map_or_else(|| "?".to_owned(), crate::app::i18n::error_text);
    ui.colored_label(
        ui.visuals().warn_fg_color,
        trf(
            "{failed} of {cells} cells refused (left blank); the first: {reason}",
            &[
                ("failed", &map.failed_cells),
                ("cells", &(map.k_seat.len() * map.c_seat.len())),
                ("reason", &reason),
            ],
        ),
    );
}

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

pub(super) fn metric_label(m: Metric) -> &'static str {
    match m {
        Metric::Vdv => "VDV",
        Metric::Aw => tr("a_w (r.m.s.)"),
        Metric::Mtvv => "MTVV",
        Metric::Peak => tr("peak acceleration"),
    }
}

pub(super) fn metric_unit(m: Metric) -> &'static str {
    match m {
        Metric::Vdv => "m/s^1.75",
        _ => "m/s²",
    }
}

/// A map as shown: the cells so far, the travel limit (m), the colour scale and the best cell.
pub struct Heatmap<'m> {
    /// The map (cells not yet computed are NaN).
    pub map: &'m TuneMap,
    /// The seat travel limit (m): cells beyond it hatched, its contour drawn.
    pub travel_limit: f64,
    /// Colours on a log scale.
    pub log_colours: bool,
    /// The best cell within the limit, once the map is complete.
    pub best: Option<Best>,
    /// The name and unit of what the cells hold when it is not the map's own metric (the
    /// map on a floor shows SEAT in %); `None`: the metric's.
    pub label: Option<(&'static str, &'static str)>,
}

impl Heatmap<'_> {
    /// Draws the map; returns its cells' rectangle and the actions of a click on a cell.
    pub fn ui(&self, ui: &mut egui::Ui, vehicle: &Vehicle) -> (Rect, Vec<ExtrasAction>) {
        let map = self.map;
        let width = ui.available_width().clamp(320.0, 900.0);
        let height = (width * 0.62).clamp(260.0, 560.0);
        let (response, painter) = ui.allocate_painter(vec2(width, height), Sense::click());
        let outer = response.rect;
        let g = MapGeometry::new(
            map,
            Rect::from_min_max(outer.min + vec2(62.0, 22.0), outer.max - vec2(100.0, 62.0)),
        );
        let ink = Ink {
            text: ui.visuals().text_color(),
            font: FontId::proportional(11.0),
        };
        let limit = self.travel_limit;
        let scale = ColourRange::of(map, self.log_colours);

        painter.rect_filled(g.rect, 0.0, ui.visuals().extreme_bg_color);
        draw_cells(&painter, &g, map, &scale, limit);
        draw_contour(&painter, &g, map, limit);
        painter.rect_stroke(g.rect, 0.0, Stroke::new(1.0, ink.text), StrokeKind::Outside);
        draw_axes(&painter, &g, &ink);
        let label = self
            .label
            .unwrap_or((metric_label(map.metric), metric_unit(map.metric)));
        draw_colour_legend(&painter, &g, &scale, &ink, limit, label);
        draw_markers(&painter, &g, &ink, vehicle, self.best);
        let said = crate::app::describe::tune_map(
            map,
            label.0,
            label.1,
            self.best.as_ref(),
            (vehicle.k_seat, vehicle.c_seat),
        );
        let chosen = keyboard_cell(ui, &response, &g, vehicle);
        if response.has_focus() {
            ring(&painter, cell_rect(g.rect, g.n, chosen.0, chosen.1));
        }
        // A button (Enter or a screen reader's click uses the chosen cell; the arrows choose
        // it: the page's mirror passes them on for this class of node), named by its cell.
        let cell = cell_words(map, chosen, label);
        let name = trf("Seat tuning map: {cell}", &[("cell", &cell)]);
        let hint = tr("The arrow keys choose a cell, Enter uses its k_seat and c_seat.");
        ui.ctx().accesskit_node_builder(response.id, |b| {
            b.set_role(egui::accesskit::Role::Button);
            b.set_class_name(KEYBOARD_MAP_CLASS);
            b.set_label(name.as_str());
            b.set_description(format!("{said} {hint}"));
        });
        // Enter or Space on the focused map use the chosen cell, wherever the pointer is.
        let keyed = response.has_focus()
            && ui.input(|i| i.key_pressed(egui::Key::Enter) || i.key_pressed(egui::Key::Space));
        let chosen = (chosen, keyed);
        (g.rect, interact(response, &painter, &g, map, label, chosen))
    }
}

/// The AccessKit class of a map whose cells the arrow keys choose (`web/a11y` passes the
/// arrows of its DOM node on to egui).
pub const KEYBOARD_MAP_CLASS: &str = "ridelab-keyboard-map";

/// The cell the keyboard has chosen: kept per map in egui's memory, first the one nearest
/// the current setting; the arrows move it while the map has the focus (Home / End: the
/// softest / stiffest k_seat).
fn keyboard_cell(
    ui: &egui::Ui,
    response: &egui::Response,
    g: &MapGeometry,
    vehicle: &Vehicle,
) -> (usize, usize) {
    let n = g.n.max(1);
    let nearest = |v: f64, r: (f64, f64)| {
        let u = g.pos_of(v, r).round();
        if u.is_finite() {
            u.clamp(0.0, (n - 1) as f64) as usize
        } else {
            0
        }
    };
    let id = response.id.with("keyboard cell");
    let (mut i, mut j) = ui
        .data(|d| d.get_temp::<(usize, usize)>(id))
        .unwrap_or((nearest(vehicle.k_seat, g.kr), nearest(vehicle.c_seat, g.cr)));
    (i, j) = (i.min(n - 1), j.min(n - 1));
    if response.has_focus() {
        ui.memory_mut(|m| {
            m.set_focus_lock_filter(
                response.id,
                egui::EventFilter {
                    horizontal_arrows: true,
                    vertical_arrows: true,
                    ..Default::default()
                },
            );
        });
        ui.input(|input| {
            use egui::Key;
            for (key, di, dj) in [
                (Key::ArrowLeft, -1, 0),
                (Key::ArrowRight, 1, 0),
                (Key::ArrowDown, 0, -1),
                (Key::ArrowUp, 0, 1),
            ] {
                let times = input.num_presses(key) as i64;
                i = (i as i64 + di * times).clamp(0, n as i64 - 1) as usize;
                j = (j as i64 + dj * times).clamp(0, n as i64 - 1) as usize;
            }
            if input.key_pressed(Key::Home) {
                i = 0;
            }
            if input.key_pressed(Key::End) {
                i = n - 1;
            }
        });
    }
    ui.data_mut(|d| d.insert_temp(id, (i, j)));
    (i, j)
}

/// A ring around `cell` that shows on every cell colour (black inside white).
fn ring(painter: &egui::Painter, cell: Rect) {
    painter.rect_stroke(
        cell,
        0.0,
        Stroke::new(3.0, Color32::BLACK),
        StrokeKind::Outside,
    );
    painter.rect_stroke(
        cell.expand(3.0),
        0.0,
        Stroke::new(2.0, Color32::WHITE),
        StrokeKind::Outside,
    );
}

/// "k_seat 8000 N/m, c_seat 500 N·s/m: SEAT 52,3 %, travel 31,0 mm" (or "not computed yet").
fn cell_words(map: &TuneMap, (i, j): (usize, usize), (name, unit): (&str, &str)) -> String {
    let (k, c, v, t) = (
        map.k_seat[i],
        map.c_seat[j],
        map.values[i][j],
        map.travel[i][j],
    );
    let at = num(&format!("k_seat {k:.0} N/m, c_seat {c:.0} N·s/m"));
    if v.is_finite() {
        trf(
            "{at}: {name} {value} {unit}, travel {travel} mm",
            &[
                ("at", &at),
                ("name", &name),
                ("value", &num(&format!("{v:.4}"))),
                ("unit", &unit),
                ("travel", &num(&format!("{:.1}", t * 1000.0))),
            ],
        )
    } else {
        trf("{at}: not computed yet", &[("at", &at)])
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
            num(&short_number(k)),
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
            num(&short_number(c)),
            ink.font.clone(),
            ink.text,
        );
    }
    painter.text(
        pos2(r.center().x, r.bottom() + 22.0),
        Align2::CENTER_TOP,
        tr("seat stiffness k_seat (N/m), log scale"),
        FontId::proportional(12.0),
        ink.text,
    );
    painter.text(
        pos2(r.left() - 56.0, r.top() - 6.0),
        Align2::LEFT_BOTTOM,
        tr("seat damping c_seat (N·s/m), log scale"),
        FontId::proportional(12.0),
        ink.text,
    );
}

/// The colour bar with five value ticks, its title, and the hatching note.
fn draw_colour_legend(
    painter: &egui::Painter,
    g: &MapGeometry,
    scale: &ColourRange,
    ink: &Ink,
    limit: f64,
    (name, unit): (&str, &str),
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
                num(&format!("{:.3}", scale.at(t))),
                ink.font.clone(),
                ink.text,
            );
        }
    }
    painter.text(
        pos2(bar.left(), bar.top() - 6.0),
        Align2::LEFT_BOTTOM,
        format!("{name} ({unit})"),
        ink.font.clone(),
        ink.text,
    );
    painter.text(
        pos2(g.rect.center().x, g.rect.bottom() + 40.0),
        Align2::CENTER_TOP,
        trf(
            "hatched: travel > {limit} mm; white line: travel = limit",
            &[("limit", &num(&format!("{:.0}", limit * 1000.0)))],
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
            tr("current setting is outside the map"),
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
    (name, unit): (&str, &str),
    (chosen, keyed): ((usize, usize), bool),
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
        response = response.on_hover_ui_at_pointer(|ui| {
            ui.label(num(&format!("k_seat = {k:.0} N/m")));
            ui.label(num(&format!("c_seat = {c:.0} N·s/m")));
            if v.is_finite() {
                ui.label(format!("{name} = {} {unit}", num(&format!("{v:.4}"))));
                ui.label(trf(
                    "seat travel = {travel} mm",
                    &[("travel", &num(&format!("{:.1}", t * 1000.0)))],
                ));
            } else {
                ui.label(tr("not computed yet"));
            }
            ui.weak(tr("click to use this setting"));
        });
    }
    // A click on a cell, or Enter / a screen reader's click on the map: its chosen cell.
    let clicked =
        response.clicked().then(
            || match response.interact_pointer_pos().filter(|_| !keyed) {
                Some(pos) => cell_at(g.rect, g.n, pos),
                None => Some(chosen),
            },
        );
    if let Some(Some((i, j))) = clicked {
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
