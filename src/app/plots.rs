//! The "Time histories" tab: the paper's four panels (seat, body, pitch, roll) in a 2×2
//! grid with linked time axes and cursors, the view selector, the paper-study overlay,
//! the ISO 2631-1 comfort bands on accelerations, and the road under the four wheels.

use egui::{Color32, RichText, Ui, Vec2b};
use egui_plot::{Corner, Legend, Line, LineStyle, Plot, Span, VLine};

use super::runs::RunData;
use super::{RideLabApp, View, theme};
use crate::pipeline::simulate::{COL_A, COL_F, COL_ROAD, COL_V, COL_X};

/// The ISO 2631-1 Annex C band edges (m/s²) and the class from each edge up.
pub(super) const BANDS: [(f64, f64, &str); 5] = [
    (0.315, 0.5, "a little uncomfortable"),
    (0.5, 0.8, "fairly uncomfortable"),
    (0.8, 1.25, "uncomfortable"),
    (1.25, 2.0, "very uncomfortable"),
    (2.0, 1e6, "extremely uncomfortable"),
];

/// One of the four panels: title, DOF index (0 seat … 3 roll), whether angular.
const PANELS: [(&str, usize, bool); 4] = [
    ("Seat vertical", 0, false),
    ("Body vertical", 1, false),
    ("Pitch", 2, true),
    ("Roll", 3, true),
];

/// Column, scale to display units and unit of panel `dof` in `view`.
pub fn column_of(view: View, dof: usize) -> (usize, f64, &'static str) {
    let angular = dof >= 2;
    let deg = 180.0 / std::f64::consts::PI;
    match view {
        View::Displacement if angular => (COL_X + dof, deg, "deg"),
        View::Displacement => (COL_X + dof, 1000.0, "mm"),
        View::Velocity if angular => (COL_V + dof, deg, "deg/s"),
        View::Velocity => (COL_V + dof, 1000.0, "mm/s"),
        View::Acceleration if angular => (COL_A + dof, deg, "deg/s²"),
        View::Acceleration => (COL_A + dof, 1.0, "m/s²"),
        View::Force if angular => (COL_F + dof, 1.0, "N·m"),
        View::Force => (COL_F + dof, 1.0, "N"),
    }
}

/// Name of the quantity plotted in panel `dof` (`f_seat`, `x_pitch`, …).
fn quantity(view: View, dof: usize) -> &'static str {
    let (col, _, _) = column_of(view, dof);
    crate::pipeline::simulate::COLUMNS[col]
}

/// Draws the tab.
pub(super) fn show(app: &mut RideLabApp, ui: &mut Ui) {
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("Show").strong());
        for v in View::ALL {
            ui.selectable_value(&mut app.view, v, v.label());
        }
        ui.separator();
        ui.checkbox(&mut app.study_mode, "Paper study: 60 … 180 km/h")
            .on_hover_text("Overlay the paper's five speeds on the current road (figures 4–11)");
        if let Some((done, all)) = app.study_progress()
            && done < all
        {
            ui.spinner();
            ui.label(format!("computing {done}/{all}…"));
        }
        ui.separator();
        if app.baseline.is_some() {
            if ui
                .button("Unpin")
                .on_hover_text("Remove the baseline")
                .clicked()
            {
                app.unpin_baseline();
            }
        } else if ui
            .button("Pin as baseline")
            .on_hover_text("Keep this run drawn dashed and show the changes against it")
            .clicked()
        {
            app.pin_baseline();
        }
    });
    let Some(run) = app.current().cloned() else {
        if let Some(e) = app.run_error() {
            ui.colored_label(theme::ERROR, format!("The engine refused this run — {e}"));
        }
        return;
    };
    let live_ids = live_ids(app);
    app.plot_cache.retain(&live_ids);

    let avail = ui.available_size();
    let gap = ui.spacing().item_spacing;
    let title_h = 22.0;
    let road_h = (avail.y * 0.22).clamp(120.0, 260.0);
    let panel_h = ((avail.y - road_h - 3.0 * title_h - 4.0 * gap.y) / 2.0).max(140.0);
    let panel_w = ((avail.x - gap.x) / 2.0).max(200.0);
    let link = egui::Id::unique("ridelab_time_link");
    let mut clicked_t = None;

    for row in 0..2 {
        ui.horizontal(|ui| {
            for col in 0..2 {
                let (title, dof, _) = PANELS[row * 2 + col];
                ui.allocate_ui(egui::vec2(panel_w, panel_h + title_h), |ui| {
                    ui.vertical(|ui| {
                        let (_, _, unit) = column_of(app.view, dof);
                        ui.label(
                            RichText::new(format!(
                                "{title} — {} [{unit}]",
                                quantity(app.view, dof)
                            ))
                            .strong(),
                        );
                        if let Some(t) = panel(app, ui, &run, dof, panel_w, panel_h, link) {
                            clicked_t = Some(t);
                        }
                    });
                });
            }
        });
    }
    ui.label(
        RichText::new("Road under the wheels — road_fl, road_rl, road_fr, road_rr [mm]").strong(),
    );
    if let Some(t) = road_plot(app, ui, &run, avail.x, road_h, link) {
        clicked_t = Some(t);
    }
    if let Some(t) = clicked_t {
        app.set_time_s(t);
    }
}

/// The ids of the runs on screen (for the plot cache).
fn live_ids(app: &RideLabApp) -> Vec<u64> {
    let mut ids = Vec::new();
    if let Some(r) = app.current() {
        ids.push(r.id);
    }
    if let Some(b) = &app.baseline {
        ids.push(b.run.id);
    }
    if let Some(s) = &app.study {
        for (_, r) in &s.runs {
            if let Some(Ok(r)) = r {
                ids.push(r.id);
            }
        }
    }
    ids
}

fn base_plot(
    id: (&'static str, usize),
    w: f32,
    h: f32,
    link: egui::Id,
    unit: &str,
) -> Plot<'static> {
    Plot::new(id)
        .width(w)
        .height(h)
        .legend(
            Legend::default()
                .position(Corner::RightTop)
                .follow_insertion_order(true),
        )
        .link_axis(link, Vec2b::new(true, false))
        .link_cursor(link, Vec2b::new(true, false))
        .x_axis_label("t [s]")
        .y_axis_label(unit.to_owned())
        .allow_scroll(false)
        .y_axis_min_width(48.0)
}

/// One of the four panels; returns the time clicked, if any.
#[allow(clippy::too_many_arguments)]
fn panel(
    app: &mut RideLabApp,
    ui: &mut Ui,
    run: &RunData,
    dof: usize,
    w: f32,
    h: f32,
    link: egui::Id,
) -> Option<f64> {
    let view = app.view;
    let (col, scale, unit) = column_of(view, dof);
    let mut lines: Vec<Line<'static>> = Vec::new();
    if let Some(b) = &app.baseline {
        let pts = app.plot_cache.get(b.run.id, &b.run.response, col, scale);
        lines.push(
            Line::new(format!("baseline ({})", b.label), pts)
                .color(theme::BASELINE)
                .style(LineStyle::dashed_dense())
                .width(1.5),
        );
    }
    let study = if app.study_mode {
        app.study.clone()
    } else {
        None
    };
    if let Some(study) = &study {
        for (i, (v, r)) in study.runs.iter().enumerate() {
            if let Some(Ok(r)) = r {
                let pts = app.plot_cache.get(r.id, &r.response, col, scale);
                lines.push(
                    Line::new(format!("{v:.0} km/h"), pts)
                        .color(theme::SPEEDS[i % theme::SPEEDS.len()])
                        .width(1.8),
                );
            }
        }
    } else {
        let pts = app.plot_cache.get(run.id, &run.response, col, scale);
        lines.push(
            Line::new(
                format!(
                    "{} km/h",
                    super::format_sig(run.settings.scenario.speed_kmh, 4)
                ),
                pts,
            )
            .color(theme::LIVE)
            .width(2.0),
        );
    }
    let bands = view == View::Acceleration && dof < 2;
    let time_s = app.time_s;
    let resp = base_plot(("ridelab_panel", dof), w, h, link, unit).show(ui, |pui| {
        if bands {
            for (i, (lo, hi, _)) in BANDS.iter().enumerate() {
                let fill = band_fill(i);
                pui.span(Span::new("", *lo..=*hi).axis(egui_plot::Axis::Y).fill(fill));
                pui.span(
                    Span::new("", -*hi..=-*lo)
                        .axis(egui_plot::Axis::Y)
                        .fill(fill),
                );
            }
        }
        lines_and_cursor(pui, lines, time_s)
    });
    if bands {
        band_labels(ui, &resp);
    }
    resp.inner
}

pub(super) fn band_fill(i: usize) -> Color32 {
    let c = [
        Color32::from_rgba_unmultiplied(150, 200, 0, 28),
        Color32::from_rgba_unmultiplied(230, 200, 0, 32),
        Color32::from_rgba_unmultiplied(240, 140, 0, 34),
        Color32::from_rgba_unmultiplied(230, 70, 0, 34),
        Color32::from_rgba_unmultiplied(200, 0, 20, 34),
    ];
    c[i.min(c.len() - 1)]
}

/// Labels the band edges that are on screen, at the right edge of the plot.
fn band_labels(ui: &Ui, resp: &egui_plot::PlotResponse<Option<f64>>) {
    let tr = &resp.transform;
    let frame = *tr.frame();
    let b = tr.bounds();
    let painter = ui.painter().with_clip_rect(frame);
    let font = egui::FontId::proportional(12.0);
    for (lo, _, name) in BANDS {
        for sign in [1.0, -1.0] {
            let y = sign * lo;
            if y > b.min()[1] && y < b.max()[1] {
                let pos = tr.position_from_point(&egui_plot::PlotPoint::new(b.min()[0], y));
                let anchor = if sign > 0.0 {
                    egui::Align2::LEFT_BOTTOM
                } else {
                    egui::Align2::LEFT_TOP
                };
                painter.text(
                    egui::pos2(frame.left() + 4.0, pos.y),
                    anchor,
                    format!("{lo} m/s² {name}"),
                    font.clone(),
                    Color32::from_rgb(120, 70, 0),
                );
            }
        }
    }
}

/// The road profile under the four wheels vs time; returns the time clicked, if any.
fn road_plot(
    app: &mut RideLabApp,
    ui: &mut Ui,
    run: &RunData,
    w: f32,
    h: f32,
    link: egui::Id,
) -> Option<f64> {
    let mut lines = Vec::new();
    for (i, corner) in ["fl", "rl", "fr", "rr"].iter().enumerate() {
        let pts = app
            .plot_cache
            .get(run.id, &run.response, COL_ROAD + i, 1000.0);
        let style = if i % 2 == 1 {
            LineStyle::dashed_loose()
        } else {
            LineStyle::Solid
        };
        lines.push(
            Line::new(format!("road_{corner}"), pts)
                .color(theme::WHEELS[i])
                .style(style)
                .width(1.6),
        );
    }
    let time_s = app.time_s;
    base_plot(("ridelab_road", 0), w, h, link, "mm")
        .show(ui, |pui| lines_and_cursor(pui, lines, time_s))
        .inner
}

/// Draws `lines` and the shared time cursor at `time_s` (s); returns the time clicked, which
/// moves the cursor.
fn lines_and_cursor<'a>(
    pui: &mut egui_plot::PlotUi<'a>,
    lines: Vec<egui_plot::Line<'a>>,
    time_s: f64,
) -> Option<f64> {
    for l in lines {
        pui.line(l);
    }
    if time_s > 0.0 {
        pui.vline(VLine::new("", time_s).color(theme::CURSOR).width(1.0));
    }
    if pui.response().clicked() {
        pui.pointer_coordinate().map(|p| p.x)
    } else {
        None
    }
}
