//! The "Record" tab: a measured accelerometer record (a phone's export or a plain CSV) read and
//! assessed by the engine ([`crate::analysis::record`]). Per axis the recorded and the weighted
//! acceleration with its 1 s running r.m.s. over the ISO 2631-1 comfort bands; the figures in
//! the readout panel while the tab is shown; on request the model's seat at the current speed
//! overlaid on the record's vertical axis. Also the rule that routes an opened or dropped file
//! by its content ([`FileKind::of`]) and the hint shown while a file is dragged over the page.
//!
//! The engine does every computation (figures, weighting, running r.m.s., and the record's
//! lines decimated for drawing: [`record::open_record`]); this module lays out, and decimates
//! only the model's run for its overlay ([`super::decimate::min_max`]). The readout panel's
//! part is in [`readout`]. "Seat on this floor" — the page's seat on the record's vertical
//! axis or on a standard input, the seat record's identification, the map on the floor — is
//! in [`seat_floor`], [`seat_pair`] and [`seat_map`].

use egui::{RichText, Ui, Vec2b};
use egui_plot::{Line, LineStyle, Plot, Span};

pub mod floor_request;
mod readout;
mod seat_floor;
mod seat_map;
mod seat_pair;

pub(super) use readout::show as readout;

use super::format::format_sig;
use super::i18n::{num, tr, trf};
use super::legend::{LegendEntry, legend};
use super::runs::RunData;
use super::{RideLabApp, Tab, bands, decimate, theme};
use crate::analysis::comfort::{Comfort, running_rms, weighted};
use crate::analysis::record::{
    self, OpenedRecord, RecordOptions, RecordReport, Role, SourceFormat,
};
use crate::analysis::weighting::Weighting;
use crate::pipeline::simulate::COL_A;

/// What a file opened with "Open parameters…" or "Open road CSV…", or dropped on the page,
/// is read as ([`FileKind::of`]). "Open record…" always reads a record.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// A parameters JSON file (as `ridelab params` prints).
    Parameters,
    /// A road profile `x,z_left[,z_right]` (m), with or without a header.
    RoadProfile,
    /// An accelerometer record (phyphox, Sensor Logger, Physics Toolbox, `t,x,y,z`, `t,a`).
    Record,
}

impl FileKind {
    /// The routing rule, by content first:
    /// 1. parameters if the name ends in `.json` or the text (after a byte-order mark and
    ///    white space) starts with `{`;
    /// 2. else a record if its first row is a header naming a time column
    ///    ([`record::has_time_header`]: `t`, `time`, `Time (s)`, `seconds_elapsed`, …);
    /// 3. else a road profile (`x,z_left[,z_right]`; a file without a header is one too — a
    ///    headerless `t,a` record opens with "Open record…").
    pub fn of(name: &str, text: &str) -> FileKind {
        let body = text.trim_start_matches('\u{feff}').trim_start();
        if name.to_ascii_lowercase().ends_with(".json") || body.starts_with('{') {
            FileKind::Parameters
        } else if record::has_time_header(text) {
            FileKind::Record
        } else {
            FileKind::RoadProfile
        }
    }
}

/// State of the Record tab: the record shown, its decimated lines and the model overlay.
#[derive(Default)]
pub struct RecordView {
    loaded: Option<Loaded>,
    /// Overlay the model's seat acceleration on the record's vertical axis.
    compare: bool,
    /// Where the model's run starts on the record's time axis (s).
    shift_s: f64,
    /// The model's lines, for the run of this id.
    model: Option<(u64, Result<ModelLines, String>)>,
    /// "Seat on this floor".
    seat: seat_floor::SeatFloorView,
}

/// A record read and assessed.
struct Loaded {
    name: String,
    report: RecordReport,
    axes: Vec<AxisLines>,
    duration_s: f64,
}

/// One axis, decimated for drawing.
struct AxisLines {
    axis: String,
    role: Role,
    weighting: Weighting,
    offset: f64,
    /// Recorded − mean (m/s²): what is weighted.
    raw: Vec<[f64; 2]>,
    weighted: Vec<[f64; 2]>,
    rms: Vec<[f64; 2]>,
    /// The axis's ISO 2631-1 figures in the report (for the plot's description).
    comfort: Option<Comfort>,
}

impl AxisLines {
    fn title(&self) -> String {
        format!(
            "{} — {} ({})",
            self.axis,
            role_label(self.role),
            self.weighting.label()
        )
    }
}

/// An axis's role ([`Role::label`]) in the page's words.
pub(super) fn role_label(role: Role) -> &'static str {
    match role {
        Role::Vertical => tr("vertical"),
        Role::ForeAft => tr("fore-aft"),
        Role::Lateral => tr("lateral"),
    }
}

/// A record's format ([`SourceFormat::label`]) as the page shows it: the apps' names as they
/// are, the others in the page's words.
pub(super) fn format_label(f: SourceFormat) -> &'static str {
    match f {
        SourceFormat::PhysicsToolbox => tr("Physics Toolbox (g-force)"),
        SourceFormat::Column => tr("named column"),
        SourceFormat::Phyphox
        | SourceFormat::SensorLogger
        | SourceFormat::GenericXyz
        | SourceFormat::GenericSingle => f.label(),
    }
}

/// A figure as shown: `v` to `digits` significant digits ([`format_sig`]), with the page's
/// decimal mark.
pub(super) fn sig(v: f64, digits: usize) -> String {
    num(&format_sig(v, digits))
}

/// The model's seat: a_seat and its Wk-weighted 1 s running r.m.s., decimated.
struct ModelLines {
    speed_kmh: f64,
    a_seat: Vec<[f64; 2]>,
    rms: Vec<[f64; 2]>,
    comfort: Comfort,
    duration_s: f64,
}

impl Loaded {
    fn new(name: &str, opened: OpenedRecord) -> Self {
        let OpenedRecord { report, series } = opened;
        let figures: Vec<(String, Comfort)> = readout::axes_of(&report)
            .into_iter()
            .map(|(name, _, _, c, _)| (name, *c))
            .collect();
        let axes = series
            .axes
            .into_iter()
            .map(|a| AxisLines {
                comfort: figures.iter().find(|f| f.0 == a.axis).map(|f| f.1),
                raw: a.raw.iter().map(|&[t, v]| [t, v - a.offset]).collect(),
                axis: a.axis,
                role: a.role,
                weighting: a.weighting,
                offset: a.offset,
                weighted: a.weighted,
                rms: a.running_rms,
            })
            .collect();
        Self {
            name: name.to_owned(),
            duration_s: series.duration_s,
            report,
            axes,
        }
    }
}

fn model_lines(run: &RunData) -> Result<ModelLines, String> {
    let dt = run.plan.dt;
    let t: Vec<f64> = run.response.column(0).collect();
    let a: Vec<f64> = run.response.column(COL_A).collect();
    let aw = weighted(dt, &a).map_err(|e| crate::app::i18n::error_text(&e))?;
    let rms = running_rms(dt, &aw);
    Ok(ModelLines {
        speed_kmh: run.settings.scenario.speed_kmh,
        a_seat: decimate::min_max(&t, &a, decimate::MAX_POINTS),
        rms: decimate::min_max(&t, &rms, decimate::MAX_POINTS),
        comfort: run.summary.seat_comfort,
        duration_s: t.last().copied().unwrap_or(0.0),
    })
}

impl RideLabApp {
    /// The platform delivers a file chosen with "Open record…" ([`super::PlatformRequest::OpenRecord`]),
    /// or [`RideLabApp::file_opened`] routed one here ([`FileKind::Record`]): it is read as an
    /// accelerometer record with the engine's defaults (exactly what
    /// `ridelab comfort FILE --json` reports) and shown in the Record tab, which comes to the
    /// front. A refusal is a notice naming the file, the line and the column; nothing else
    /// changes (the record shown before stays).
    pub fn record_opened(&mut self, name: &str, text: &str) {
        match record::open_record(text, Some(name), &RecordOptions::default()) {
            Ok(opened) => {
                let loaded = Loaded::new(name, opened);
                self.record.seat.record_opened(name, text);
                self.notice(trf(
                    "Record loaded from {name} (shown in the Record tab).",
                    &[("name", &name)],
                ));
                self.record.loaded = Some(loaded);
                self.tab = Tab::Record;
            }
            Err(e) => self.notice(trf(
                "Could not open {name} as a record (nothing changed): {error}",
                &[
                    ("name", &name),
                    ("error", &crate::app::i18n::error_text(&e)),
                ],
            )),
        }
    }

    /// The report of the record shown in the Record tab, if one is open.
    pub fn record_report(&self) -> Option<&RecordReport> {
        self.record.loaded.as_ref().map(|l| &l.report)
    }

    /// The file name of the record shown, if one is open.
    pub fn record_name(&self) -> Option<&str> {
        self.record.loaded.as_ref().map(|l| l.name.as_str())
    }

    /// Whether the model's seat is overlaid on the record ("Compare with the model").
    pub fn record_compare(&self) -> bool {
        self.record.compare
    }

    /// Turns "Compare with the model" on or off.
    pub fn set_record_compare(&mut self, on: bool) {
        self.record.compare = on;
    }

    /// Where the model's run starts on the record's time axis (s).
    pub fn record_shift_s(&self) -> f64 {
        self.record.shift_s
    }

    /// Moves the model's run along the record's time axis (s; finite values only).
    pub fn set_record_shift_s(&mut self, shift_s: f64) {
        if shift_s.is_finite() {
            self.record.shift_s = shift_s;
        }
    }

    /// Brings the model lines up to date with the current run (computed once per run).
    fn refresh_model(&mut self) {
        // Run ids start at 1; a refused run (id 0 here) is not cached.
        let id = self.run.as_ref().map_or(0, |r| r.id);
        if id != 0 && self.record.model.as_ref().is_some_and(|(k, _)| *k == id) {
            return;
        }
        let lines = match &self.run {
            Ok(run) => model_lines(run),
            Err(e) => Err(trf(
                "the engine refused the run — {error}",
                &[("error", &crate::app::i18n::error_text(e))],
            )),
        };
        self.record.model = Some((id, lines));
    }
}

impl RecordView {
    /// The model lines when "Compare with the model" is on.
    fn overlay(&self) -> Option<&Result<ModelLines, String>> {
        self.compare
            .then_some(self.model.as_ref().map(|(_, m)| m))
            .flatten()
    }
}

/// "phyphox · 3 axes · 2401 samples at 200 Hz · 12 s".
fn info_line(l: &Loaded) -> String {
    let info = match &l.report {
        RecordReport::ThreeAxis(r) => &r.info,
        RecordReport::Single(r) => &r.info,
    };
    let axes = if l.axes.len() == 3 {
        tr("3 axes").to_owned()
    } else {
        trf(
            "column {name}",
            &[("name", &l.axes.first().map_or("a", |a| a.axis.as_str()))],
        )
    };
    trf(
        "{format} · {axes} · {samples} samples at {rate} Hz · {duration} s",
        &[
            ("format", &format_label(info.source_format)),
            ("axes", &axes),
            ("samples", &info.samples),
            ("rate", &sig(info.sample_rate_hz, 4)),
            ("duration", &sig(l.duration_s, 4)),
        ],
    )
}

/// Draws the tab.
pub(super) fn show(app: &mut RideLabApp, ui: &mut Ui) {
    toolbar(app, ui);
    if app.record.seat.shown {
        seat_floor::show(app, ui);
        return;
    }
    if app.record.loaded.is_none() {
        empty_state(app, ui);
        return;
    }
    if app.record.compare {
        app.refresh_model();
    }
    let view = &app.record;
    let shift = view.shift_s;
    let model = view.overlay();
    let Some(loaded) = &view.loaded else {
        return;
    };
    if let Some(Err(e)) = model {
        ui.colored_label(
            theme::error(),
            trf("No model run to compare: {error}", &[("error", e)]),
        );
    }
    let n = loaded.axes.len().max(1) as f32;
    let avail = ui.available_size();
    let gap = ui.spacing().item_spacing.y;
    let title_h = 22.0 + gap;
    let h = ((avail.y - n * title_h) / n - gap).max(140.0);
    let link = egui::Id::unique("ridelab_record_link");
    legend(ui, &record_legend(model.and_then(|m| m.as_ref().ok())));
    egui::ScrollArea::vertical()
        .auto_shrink([false, false])
        .show(ui, |ui| {
            for (i, axis) in loaded.axes.iter().enumerate() {
                ui.horizontal(|ui| {
                    ui.label(RichText::new(format!("{} [m/s²]", axis.title())).strong());
                    ui.label(
                        RichText::new(trf(
                            "recorded less its mean, {mean} m/s²",
                            &[("mean", &shown_mean(axis.offset))],
                        ))
                        .small(),
                    );
                });
                let overlay = match model {
                    Some(Ok(m)) if axis.role == Role::Vertical => Some(m),
                    _ => None,
                };
                let w = ui.available_width();
                axis_plot(ui, i, axis, overlay, shift, w, h, link);
            }
        });
}

/// A mean as shown: rounding residue below 10⁻⁹ m/s² (a record without offset) as 0.
fn shown_mean(v: f64) -> String {
    if v.abs() < 1e-9 {
        "0".to_owned()
    } else {
        sig(v, 4)
    }
}

/// The file, the comparison switch and the model's shift.
fn toolbar(app: &mut RideLabApp, ui: &mut Ui) {
    ui.horizontal_wrapped(|ui| {
        if ui
            .button(tr("Open record…"))
            .on_hover_text(open_record_hover())
            .clicked()
        {
            app.outbox.push(super::PlatformRequest::OpenRecord);
        }
        ui.toggle_value(&mut app.record.seat.shown, tr("Seat on this floor"))
            .on_hover_text(tr(
                "The page's seat driven by this record's vertical axis, or by a standard \
                 seat-test input (EM1 … AG3) without a file",
            ));
        if let Some(l) = &app.record.loaded {
            ui.label(RichText::new(&l.name).strong());
            ui.label(RichText::new(info_line(l)).small());
        }
    });
    if app.record.loaded.is_none() || app.record.seat.shown {
        return;
    }
    let speed = sig(app.settings.scenario.speed_kmh, 4);
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(
            &mut app.record.compare,
            trf(
                "Compare with the model (seat at {speed} km/h, the current speed)",
                &[("speed", &speed)],
            ),
        )
        .on_hover_text(tr(
            "Overlay the current run's a_seat and its Wk-weighted 1 s running r.m.s. on the \
             record's vertical axis, both starting at t = 0 (shift below)",
        ));
        if app.record.compare {
            ui.label(tr("model starts at"));
            ui.add(
                egui::DragValue::new(&mut app.record.shift_s)
                    .custom_parser(crate::app::i18n::parse_number)
                    .speed(0.05)
                    .range(-1.0e5..=1.0e5)
                    .suffix(" s"),
            );
        }
    });
}

/// The hover text of "Open record…" buttons, in the page's language.
pub(super) fn open_record_hover() -> &'static str {
    tr("An accelerometer record: phyphox \"Raw Data.csv\", \
     Sensor Logger Accelerometer.csv / TotalAcceleration.csv, Physics Toolbox, or a CSV t,x,y,z \
     or t,a (s, m/s²). Or drop the file on the page.")
}

fn empty_state(_app: &RideLabApp, ui: &mut Ui) {
    ui.add_space(12.0);
    ui.add(
        egui::Label::new(tr(
            "No record open. Bring your own ride: record the seat with a phone (phyphox \
             \"Acceleration (without g)\" or \"with g\", Sensor Logger, Physics Toolbox), then \
             open the CSV with \"Open record…\" or drop it on the page. RideLab gives its \
             ISO 2631-1 figures on three axes — the same as `ridelab comfort FILE` — and can \
             overlay the model's seat at the current speed.",
        ))
        .wrap(),
    );
}

/// The colours of the record's curves and of the model's.
const RAW_C: egui::Color32 = egui::Color32::from_rgb(160, 160, 160);
fn model_c() -> egui::Color32 {
    theme::speeds()[1]
}
fn model_rms_c() -> egui::Color32 {
    theme::speeds()[3]
}

/// One legend above the axes' plots (none inside a plot, where it would hide the curves).
fn record_legend(model: Option<&ModelLines>) -> Vec<LegendEntry> {
    let entry = |label: String, color, dashed| LegendEntry {
        label,
        color,
        dashed,
        strong: false,
    };
    let mut e = vec![
        entry(tr("recorded − mean").to_owned(), RAW_C, false),
        entry(
            tr("weighted (Wd on x, y; Wk on z)").to_owned(),
            theme::live(),
            false,
        ),
        entry(tr("1 s running r.m.s.").to_owned(), theme::text(), false),
    ];
    if let Some(m) = model {
        e.push(entry(model_seat_name(m), model_c(), false));
        e.push(entry(model_rms_name(m), model_rms_c(), true));
    }
    e
}

/// The name of the model's seat acceleration (legend and curve).
fn model_seat_name(m: &ModelLines) -> String {
    trf(
        "model a_seat at {speed} km/h",
        &[("speed", &sig(m.speed_kmh, 4))],
    )
}

/// The name of the model's running r.m.s. (legend and curve).
fn model_rms_name(m: &ModelLines) -> String {
    trf(
        "model 1 s r.m.s. (Wk) at {speed} km/h",
        &[("speed", &sig(m.speed_kmh, 4))],
    )
}

/// One axis: recorded − mean, weighted, running r.m.s., the comfort bands and, on the
/// vertical axis, the model.
#[allow(clippy::too_many_arguments)]
fn axis_plot(
    ui: &mut Ui,
    i: usize,
    axis: &AxisLines,
    model: Option<&ModelLines>,
    shift: f64,
    w: f32,
    h: f32,
    link: egui::Id,
) {
    let mut lines = vec![
        Line::new(tr("recorded − mean"), axis.raw.clone())
            .color(RAW_C)
            .width(1.0),
        Line::new(
            trf(
                "weighted ({weighting})",
                &[("weighting", &axis.weighting.label())],
            ),
            axis.weighted.clone(),
        )
        .color(theme::live())
        .width(1.4),
        Line::new(tr("1 s running r.m.s."), axis.rms.clone())
            .color(theme::text())
            .width(2.4),
    ];
    if let Some(m) = model {
        let moved = |p: &[[f64; 2]]| p.iter().map(|[t, v]| [t + shift, *v]).collect::<Vec<_>>();
        lines.push(
            Line::new(model_seat_name(m), moved(&m.a_seat))
                .color(model_c())
                .width(1.4),
        );
        lines.push(
            Line::new(model_rms_name(m), moved(&m.rms))
                .color(model_rms_c())
                .style(LineStyle::dashed_dense())
                .width(2.4),
        );
    }
    let resp = Plot::new(("ridelab_record", i))
        .width(w)
        .height(h)
        .link_axis(link, Vec2b::new(true, false))
        .link_cursor(link, Vec2b::new(true, false))
        .x_axis_label("t [s]")
        .y_axis_label("m/s²")
        .allow_scroll(false)
        .y_axis_min_width(48.0)
        .show(ui, |pui| {
            // The Annex C bands are for r.m.s. values: drawn above zero, under the running r.m.s.
            for (k, (lo, hi, _)) in bands::BANDS.iter().enumerate() {
                pui.span(
                    Span::new("", *lo..=*hi)
                        .axis(egui_plot::Axis::Y)
                        .fill(bands::band_fill(k)),
                );
            }
            for l in lines {
                pui.line(l);
            }
        });
    bands::labels_above_zero(ui, &resp.transform);
    if let Some(c) = &axis.comfort {
        let said = super::describe::record_axis(c, model.map(|m| (m.speed_kmh, &m.comfort)));
        let name = trf(
            "Plot of the record's axis {axis}",
            &[("axis", &axis.title())],
        );
        super::describe::expose(ui, resp.response.id, &name, &said);
    }
}

// ---- dragging a file over the page -----------------------------------------------------------

/// The hint shown while a file is dragged over the page (eframe fills
/// `RawInput::hovered_files` on `dragover`).
pub(super) fn drop_hint(ctx: &egui::Context) {
    if ctx.input(|i| i.raw.hovered_files.is_empty()) {
        return;
    }
    let screen = ctx.content_rect();
    ctx.layer_painter(egui::LayerId::new(
        egui::Order::Foreground,
        egui::Id::unique("ridelab_drop_dim"),
    ))
    .rect_filled(screen, 0.0, egui::Color32::from_black_alpha(120));
    egui::Area::new(egui::Id::unique("ridelab_drop_hint"))
        .order(egui::Order::Tooltip)
        .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .show(ctx, |ui| {
            egui::Frame::popup(ui.style())
                .inner_margin(16.0)
                .show(ui, |ui| {
                    ui.set_max_width(520.0);
                    ui.label(RichText::new(tr("Drop the file to open it")).heading());
                    ui.add(
                        egui::Label::new(tr(
                            "An accelerometer record (a CSV with a time column: phyphox, \
                             Sensor Logger, Physics Toolbox, t,x,y,z or t,a) opens in the \
                             Record tab; a road profile x,z_left[,z_right] becomes the \
                             measured road; a JSON file sets the parameters.",
                        ))
                        .wrap(),
                    );
                });
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_open_record_hover_names_the_formats() {
        assert!(open_record_hover().starts_with("An accelerometer record: phyphox"));
    }
}
