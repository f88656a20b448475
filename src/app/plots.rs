//! The "Time histories" tab: the paper's four panels (seat, body, pitch, roll) in a 2×2
//! grid (or one column on a phone) with linked time axes and cursors, the view selector, the
//! paper-study overlay, the ISO 2631-1 comfort bands on accelerations, and the road under the
//! four wheels. One shared legend above the panels and one beside the road plot's title:
//! no legend inside a plot, so none hides a curve.

use egui::{Color32, RichText, Ui, Vec2b};
use egui_plot::{Line, LineStyle, Plot, Span, VLine};

use super::contact_notice::{NoticeForm, contact_notice};
use super::format::format_sig;
use super::i18n::{num, tr, trf};
use super::legend::{LegendEntry, legend, legend_items, text_rows};
use super::runs::RunData;
use super::view::{PANELS, column_of};
use super::{RideLabApp, View, bands, theme};
use crate::model::contact::TyreContact;
use crate::model::vehicle::DOF_NAMES;
use crate::pipeline::simulate::COL_ROAD;

/// Name of the quantity plotted in panel `dof` (`f_seat`, `x_pitch`, …).
fn quantity(view: View, dof: usize) -> &'static str {
    let (col, _, _) = column_of(view, dof);
    crate::pipeline::simulate::COLUMNS[col]
}

/// How the tab is laid out.
#[derive(Debug, Clone, Copy)]
pub struct Arrangement {
    /// One column of full-width panels in a vertical scroll (a phone); plots do not pan or
    /// zoom, so that a finger's drag scrolls the column.
    pub column: bool,
    /// The row of view selector, paper-study toggle and pin (off in presentation mode, whose
    /// bar has the view selector).
    pub header: bool,
}

/// Draws the tab.
pub(super) fn show(app: &mut RideLabApp, ui: &mut Ui, arrangement: Arrangement) {
    if arrangement.header {
        header(app, ui, arrangement.column);
    }
    let Some(run) = app.current().cloned() else {
        if let Some(e) = app.run_error() {
            theme::refusal(ui, e);
        }
        return;
    };
    let live_ids = live_ids(app);
    app.plot_cache.retain(&live_ids);
    legend(ui, &legend_entries(app, &run, arrangement.column));
    if !arrangement.column {
        let form = if app.present() {
            NoticeForm::OneRow
        } else {
            NoticeForm::Full
        };
        contact_notice(app, ui, &run, form);
    }
    let link = egui::Id::unique("ridelab_time_link");
    let clicked = if arrangement.column {
        column(app, ui, &run, link)
    } else {
        grid(app, ui, &run, link)
    };
    if let Some(t) = clicked {
        app.set_time_s(t);
    }
}

/// The view selector, the paper-study toggle and the baseline pin.
fn header(app: &mut RideLabApp, ui: &mut Ui, compact: bool) {
    ui.horizontal_wrapped(|ui| {
        if compact {
            let label = ui.label(RichText::new(tr("Show")).strong());
            egui::ComboBox::from_id_salt("ridelab_view")
                .selected_text(app.view.label())
                .show_ui(ui, |ui| {
                    for v in View::ALL {
                        ui.selectable_value(&mut app.view, v, v.label());
                    }
                })
                .response
                .labelled_by(label.id);
        } else {
            ui.label(RichText::new(tr("Show")).strong());
            for v in View::ALL {
                ui.selectable_value(&mut app.view, v, v.label());
            }
            ui.separator();
        }
        let study_label = if compact {
            tr("5 speeds")
        } else {
            tr("Paper study: 60 … 180 km/h")
        };
        ui.checkbox(&mut app.study_mode, study_label)
            .on_hover_text(tr(
                "Overlay the paper's five speeds on the current road (figures 4–11)",
            ));
        if let Some((done, all)) = app.study_progress()
            && done < all
        {
            ui.spinner();
            ui.label(trf(
                "computing {done}/{all}…",
                &[("done", &done), ("all", &all)],
            ));
        }
        if !compact {
            ui.separator();
        }
        let (pin, unpin) = if compact {
            (tr("Pin"), tr("Unpin"))
        } else {
            (tr("Pin as baseline"), tr("Unpin"))
        };
        if app.baseline.is_some() {
            if ui
                .button(unpin)
                .on_hover_text(tr("Remove the baseline"))
                .clicked()
            {
                app.unpin_baseline();
            }
        } else if ui
            .button(pin)
            .on_hover_text(tr(
                "Keep this run drawn dashed and show the changes against it",
            ))
            .clicked()
        {
            app.pin_baseline();
        }
        super::table::button(app, ui);
    });
}

/// The curves of the four panels: the baseline, then the five speeds (the current one
/// strong) or the live run. `compact` (a phone): the unit once, after the last speed.
fn legend_entries(app: &RideLabApp, run: &RunData, compact: bool) -> Vec<LegendEntry> {
    let mut entries = Vec::new();
    if let Some(b) = &app.baseline {
        entries.push(LegendEntry {
            label: baseline_label(&b.label),
            color: theme::baseline(),
            dashed: true,
            strong: false,
        });
    }
    if app.study_mode {
        let now = run.settings.scenario.speed_kmh;
        let speeds = crate::pipeline::scenario::PAPER_SPEEDS_KMH;
        for (i, v) in speeds.iter().enumerate() {
            let unit = if compact && i + 1 < speeds.len() {
                ""
            } else {
                " km/h"
            };
            entries.push(LegendEntry {
                label: format!("{v:.0}{unit}"),
                color: theme::speeds()[i % theme::speeds().len()],
                // Told apart by line style too, not by colour alone.
                dashed: i % 2 == 1,
                strong: (v - now).abs() < 1e-9,
            });
        }
        if !is_paper_speed(now) {
            entries.push(LegendEntry {
                label: current_label(now),
                color: theme::current(),
                dashed: false,
                strong: true,
            });
        }
    } else {
        entries.push(LegendEntry {
            label: speed_label(run.settings.scenario.speed_kmh),
            color: theme::live(),
            dashed: false,
            strong: true,
        });
    }
    entries
}

/// Whether `speed` (km/h) is one of the paper's five.
fn is_paper_speed(speed: f64) -> bool {
    crate::pipeline::scenario::PAPER_SPEEDS_KMH
        .iter()
        .any(|v| (v - speed).abs() < 1e-9)
}

/// The legend name of the run shown when its speed is not one of the paper's.
fn current_label(speed: f64) -> String {
    trf(
        "{speed} km/h (now)",
        &[("speed", &num(&format_sig(speed, 4)))],
    )
}

/// The legend name of the live run: "60 km/h".
fn speed_label(speed: f64) -> String {
    format!("{} km/h", num(&format_sig(speed, 4)))
}

/// The legend name of the pinned baseline: "baseline (k_seat 12000)".
fn baseline_label(label: &str) -> String {
    trf("baseline ({label})", &[("label", &label)])
}

/// The legend of the road plot: the four wheels (rear ones dashed, as drawn).
fn road_entries() -> Vec<LegendEntry> {
    ["fl", "rl", "fr", "rr"]
        .iter()
        .enumerate()
        .map(|(i, corner)| LegendEntry {
            label: format!("road_{corner}"),
            color: theme::wheels()[i],
            dashed: i % 2 == 1,
            strong: false,
        })
        .collect()
}

/// The road plot's title with its legend beside it, and what the shading means when a wheel
/// leaves (or, with the linear tyre, would leave) the road.
fn road_title(ui: &mut Ui, run: &RunData) {
    text_rows(ui, |ui| {
        ui.label(RichText::new(tr("Road under the wheels [mm]")).strong());
        ui.add_space(8.0);
        legend_items(ui, &road_entries());
        if run.summary.first_liftoff_s.is_some() {
            ui.add_space(8.0);
            ui.label(RichText::new(match run.summary.tyre_contact {
                TyreContact::Liftoff => tr("shaded: the wheel is in the air"),
                TyreContact::Linear => tr("shaded: a real tyre would be off the road"),
            }));
        }
    });
}

/// The panel's title in words, then its column and unit: `Seat displacement — x_seat [mm]`.
fn panel_title(app: &RideLabApp, ui: &mut Ui, dof: usize) {
    let (_, _, unit) = column_of(app.view, dof);
    ui.label(
        RichText::new(format!(
            "{} — {} [{unit}]",
            super::view::quantity_words(app.view, dof),
            quantity(app.view, dof)
        ))
        .strong(),
    );
}

/// The 2×2 grid and the road under it, sized to the space left; returns the time clicked.
fn grid(app: &mut RideLabApp, ui: &mut Ui, run: &RunData, link: egui::Id) -> Option<f64> {
    let avail = ui.available_size();
    let gap = ui.spacing().item_spacing;
    let title_h = ui.text_style_height(&egui::TextStyle::Body) + 4.0;
    let road_h = (avail.y * 0.22).clamp(110.0, 260.0);
    let panel_h = ((avail.y - road_h - 3.0 * title_h - 4.0 * gap.y) / 2.0).max(120.0);
    let panel_w = ((avail.x - gap.x) / 2.0).max(160.0);
    let mut clicked_t = None;
    for row in 0..2 {
        ui.horizontal(|ui| {
            for col in 0..2 {
                let dof = PANELS[row * 2 + col].1;
                ui.allocate_ui(egui::vec2(panel_w, panel_h + title_h), |ui| {
                    ui.vertical(|ui| {
                        panel_title(app, ui, dof);
                        let shape = PlotShape::fixed(panel_w, panel_h);
                        if let Some(t) = panel(app, ui, run, dof, shape, link) {
                            clicked_t = Some(t);
                        }
                    });
                });
            }
        });
    }
    road_title(ui, run);
    let shape = PlotShape::fixed(avail.x, road_h);
    if let Some(t) = road_plot(app, ui, run, shape, link) {
        clicked_t = Some(t);
    }
    clicked_t
}

/// The four panels and the road one under the other, full width, in a vertical scroll (a
/// phone); returns the time tapped.
fn column(app: &mut RideLabApp, ui: &mut Ui, run: &RunData, link: egui::Id) -> Option<f64> {
    let visible_h = ui.available_height();
    let mut clicked_t = None;
    egui::ScrollArea::vertical()
        .id_salt("ridelab_plot_column")
        .auto_shrink([false, false])
        .show(ui, |ui| {
            let w = ui.available_width();
            // About two and a half panels on the first screen, never too flat to read.
            let h = (visible_h / 2.4).clamp(150.0, 300.0);
            for (n, (_, dof, _)) in PANELS.into_iter().enumerate() {
                panel_title(app, ui, dof);
                if let Some(t) = panel(app, ui, run, dof, PlotShape::scrolling(w, h), link) {
                    clicked_t = Some(t);
                }
                ui.add_space(4.0);
                if n == 0 {
                    // Under the seat, not above it: the seat's curve stays on the first
                    // screen when the controls sheet is open.
                    contact_notice(app, ui, run, NoticeForm::Short);
                }
            }
            road_title(ui, run);
            if let Some(t) = road_plot(app, ui, run, PlotShape::scrolling(w, h), link) {
                clicked_t = Some(t);
            }
        });
    clicked_t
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

/// A plot's size and whether it pans and zooms.
#[derive(Debug, Clone, Copy)]
struct PlotShape {
    w: f32,
    h: f32,
    /// In a scrolling column: only clicks (taps move the time cursor); drags scroll.
    scrolling: bool,
}

impl PlotShape {
    fn fixed(w: f32, h: f32) -> Self {
        Self {
            w,
            h,
            scrolling: false,
        }
    }

    fn scrolling(w: f32, h: f32) -> Self {
        Self {
            w,
            h,
            scrolling: true,
        }
    }
}

fn base_plot(
    id: (&'static str, usize),
    shape: PlotShape,
    link: egui::Id,
    unit: &str,
) -> Plot<'static> {
    let plot = Plot::new(id)
        .width(shape.w)
        .height(shape.h)
        .link_axis(link, Vec2b::new(true, false))
        .link_cursor(link, Vec2b::new(true, false))
        .x_axis_label("t [s]")
        .y_axis_label(unit.to_owned())
        .allow_scroll(false)
        .y_axis_min_width(48.0);
    if shape.scrolling {
        plot.allow_drag(false)
            .allow_zoom(false)
            .allow_boxed_zoom(false)
            .sense(egui::Sense::click())
    } else {
        plot
    }
}

/// One of the four panels; returns the time clicked, if any.
fn panel(
    app: &mut RideLabApp,
    ui: &mut Ui,
    run: &RunData,
    dof: usize,
    shape: PlotShape,
    link: egui::Id,
) -> Option<f64> {
    let view = app.view;
    let (col, scale, unit) = column_of(view, dof);
    let mut lines: Vec<Line<'static>> = Vec::new();
    if let Some(b) = &app.baseline {
        let pts = app.plot_cache.get(b.run.id, &b.run.response, col, scale);
        lines.push(
            Line::new(baseline_label(&b.label), pts)
                .color(theme::baseline())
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
        let now = run.settings.scenario.speed_kmh;
        for (i, (v, r)) in study.runs.iter().enumerate() {
            if let Some(Ok(r)) = r {
                let pts = app.plot_cache.get(r.id, &r.response, col, scale);
                // The current speed (stepped in presentation mode) drawn strongest.
                let width = if (v - now).abs() < 1e-9 { 3.0 } else { 1.8 };
                lines.push(
                    Line::new(format!("{v:.0} km/h"), pts)
                        .color(theme::speeds()[i % theme::speeds().len()])
                        .style(if i % 2 == 1 {
                            LineStyle::dashed_loose()
                        } else {
                            LineStyle::Solid
                        })
                        .width(width),
                );
            }
        }
        if !is_paper_speed(now) {
            // A speed off the paper's five (a slider dragged): the run shown, on top.
            let pts = app.plot_cache.get(run.id, &run.response, col, scale);
            lines.push(
                Line::new(current_label(now), pts)
                    .color(theme::current())
                    .width(2.6),
            );
        }
    } else {
        let pts = app.plot_cache.get(run.id, &run.response, col, scale);
        lines.push(
            Line::new(speed_label(run.settings.scenario.speed_kmh), pts)
                .color(theme::live())
                .width(2.0),
        );
    }
    // Predict-then-reveal: the seat's curves wait for "Reveal".
    let hidden = dof == 0 && app.answer_hidden();
    if hidden {
        lines.clear();
    }
    let bands = view == View::Acceleration && dof < 2;
    let time_s = app.time_s;
    let resp = base_plot(("ridelab_panel", dof), shape, link, unit).show(ui, |pui| {
        if bands {
            for (i, (lo, hi, _)) in bands::BANDS.iter().enumerate() {
                let fill = bands::band_fill(i);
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
        bands::signed_labels(ui, &resp.transform);
    }
    // (The comfort lines' description names the seat's a_w: not while it is hidden.)
    let extra = if bands && !app.answer_hidden() {
        let edges: Vec<f64> = bands::BANDS.iter().map(|b| b.0).collect();
        super::describe::comfort_lines(run, &edges)
    } else {
        String::new()
    };
    let text = if hidden {
        super::class::hidden_text().to_owned()
    } else {
        super::describe::curves(app, run, col, scale, unit, &extra)
    };
    // (Worded apart from the title above it, which is its own label.)
    let name = plot_name(dof, quantity(view, dof), unit);
    super::describe::expose(ui, resp.response.id, &name, &text);
    resp.inner
}

/// The accessible name of panel `dof`'s plot: "Plot of seat vertical, x_seat in mm".
fn plot_name(dof: usize, quantity: &str, unit: &str) -> String {
    let args: &[(&str, &dyn std::fmt::Display)] = &[("quantity", &quantity), ("unit", &unit)];
    match dof {
        0 => trf("Plot of seat vertical, {quantity} in {unit}", args),
        1 => trf("Plot of body vertical, {quantity} in {unit}", args),
        2 => trf("Plot of pitch, {quantity} in {unit}", args),
        _ => trf("Plot of roll, {quantity} in {unit}", args),
    }
}

/// The road profile under the four wheels vs time; returns the time clicked, if any.
fn road_plot(
    app: &mut RideLabApp,
    ui: &mut Ui,
    run: &RunData,
    shape: PlotShape,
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
                .color(theme::wheels()[i])
                .style(style)
                .width(1.6),
        );
    }
    let time_s = app.time_s;
    let s = &run.summary;
    let shade = |corner: usize| {
        Color32::from_rgba_unmultiplied(
            theme::wheels()[corner].r(),
            theme::wheels()[corner].g(),
            theme::wheels()[corner].b(),
            40,
        )
    };
    let resp = base_plot(("ridelab_road", 0), shape, link, "mm").show(ui, |pui| {
        for corner in 0..4 {
            for [a, b] in s.airborne_intervals.get(corner) {
                pui.span(
                    Span::new(
                        trf("{wheel} off the road", &[("wheel", &DOF_NAMES[4 + corner])]),
                        *a..=*b,
                    )
                    .axis(egui_plot::Axis::X)
                    .fill(shade(corner)),
                );
            }
        }
        lines_and_cursor(pui, lines, time_s)
    });
    let text = super::describe::curves(app, run, COL_ROAD, 1000.0, "mm", "");
    super::describe::expose(
        ui,
        resp.response.id,
        tr("Plot of the road under the wheels in mm"),
        &text,
    );
    resp.inner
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
        pui.vline(VLine::new("", time_s).color(theme::cursor()).width(1.0));
    }
    if pui.response().clicked() {
        pui.pointer_coordinate().map(|p| p.x)
    } else {
        None
    }
}
