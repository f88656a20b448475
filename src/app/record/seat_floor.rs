//! The Record tab's "Seat on this floor" (MODEL.md, "The seat on a measured floor"): the
//! page's seat — the same seat settings and sliders (m_seat, k_seat, c_seat, seat_stroke,
//! k_seat_stop, the occupant) — driven by the vertical axis of the record opened, or by a
//! standard seat-test input (EM1 … AG3, [`crate::seat::inputs`]) made here without a file.
//!
//! The engine predicts ([`SeatReport::predict_with`]: the figures and the time history from
//! one run), again whenever the seat's settings or the floor change; this module keeps the
//! floor, decimates the history for drawing ([`crate::app::decimate::min_max`]) and lays out
//! the plot of the predicted seat acceleration over the floor's and, in the readout panel,
//! SEAT, a_w, VDV, the largest travel and the end-stop hits. The seat record's
//! identification is [`super::seat_pair`]'s, the map on the floor [`super::seat_map`]'s.

use egui::{RichText, Ui};
use egui_plot::{Line, Plot};

pub use super::floor_request::InputChoice;
use super::seat_map::FloorMapView;
use super::seat_pair::Pair;
use super::sig;
use crate::analysis::record::RecordOptions;
use crate::app::i18n::{tr, trf};
use crate::app::legend::{LegendEntry, legend};
use crate::app::{PlatformRequest, RideLabApp, decimate, describe, theme};
use crate::seat::inputs::CLASSES;
use crate::seat::predict::Sample;
use crate::seat::{Floor, SeatColumn, SeatReport};

/// Where the seat's floor comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FloorSource {
    /// The vertical axis of the record open in the tab.
    Record,
    /// A standard seat-test input made here ([`InputChoice`]).
    #[default]
    Standard,
}

/// A floor made ready by the engine, with the id its results are cached under.
pub(super) struct Built {
    /// Changes with every new floor.
    pub(super) id: u64,
    /// The floor, or why it could not be made.
    pub(super) floor: Result<Floor, String>,
    /// What the floor is ([`FloorLabel::text`]).
    pub(super) label: FloorLabel,
}

/// What a floor is, put in words when shown (in the page's language of the moment).
#[derive(Debug, Clone, PartialEq)]
pub(super) enum FloorLabel {
    /// The record `name`, and its vertical axis when the engine read it.
    Record {
        /// The file's name.
        name: String,
        /// The vertical axis (channel), if the floor was made.
        axis: Option<String>,
    },
    /// A standard input.
    Standard(InputChoice),
}

impl FloorLabel {
    /// "the record ride.csv, axis z", "EM1, 120 s at 200 Hz, seed 1".
    pub(super) fn text(&self) -> String {
        match self {
            FloorLabel::Record {
                name,
                axis: Some(axis),
            } => trf(
                "the record {name}, axis {axis}",
                &[("name", name), ("axis", axis)],
            ),
            FloorLabel::Record { name, axis: None } => trf("the record {name}", &[("name", name)]),
            FloorLabel::Standard(choice) => trf(
                "{class}, {duration} s at {rate} Hz, seed {seed}",
                &[
                    ("class", &choice.name()),
                    ("duration", &sig(choice.duration_s, 6)),
                    ("rate", &sig(choice.rate_hz, 6)),
                    ("seed", &choice.seed),
                ],
            ),
        }
    }
}

/// The floor record opened in the tab: its text (the seat record is identified against it).
pub(super) struct RecordFloor {
    pub(super) name: String,
    pub(super) text: String,
    pub(super) built: Built,
}

/// The predicted seat on the floor: the report and its lines, decimated.
pub(super) struct Lines {
    pub(super) report: SeatReport,
    floor: Vec<[f64; 2]>,
    seat: Vec<[f64; 2]>,
}

/// State of "Seat on this floor".
#[derive(Default)]
pub struct SeatFloorView {
    /// The section is shown in the tab (instead of the record's axes).
    pub(super) shown: bool,
    source: FloorSource,
    /// The standard input's choice.
    pub(super) input: InputChoice,
    pub(super) record_floor: Option<RecordFloor>,
    standard: Option<(InputChoice, Built)>,
    next_id: u64,
    lines: Option<((SeatColumn, u64), Result<Lines, String>)>,
    /// The seat record and its identification.
    pub(super) pair: Option<Pair>,
    /// The tuning map on the floor.
    pub(super) map: FloorMapView,
}

impl SeatFloorView {
    fn new_id(&mut self) -> u64 {
        self.next_id += 1;
        self.next_id
    }

    /// A record was opened in the tab: its vertical axis becomes the seat's floor.
    pub(super) fn record_opened(&mut self, name: &str, text: &str) {
        let floor = Floor::from_text(text, Some(name), &RecordOptions::default())
            .map_err(|e| crate::app::i18n::error_text(&e));
        let label = FloorLabel::Record {
            name: name.to_owned(),
            axis: floor.as_ref().ok().map(|f| f.channel.clone()),
        };
        let id = self.new_id();
        self.record_floor = Some(RecordFloor {
            name: name.to_owned(),
            text: text.to_owned(),
            built: Built { id, floor, label },
        });
        // A seat record belongs to the ride of the floor it was opened with.
        self.pair = None;
        self.source = FloorSource::Record;
    }

    /// The floor in use, made if it is a standard input not made yet.
    /// Where the floor in use comes from, for a worker to make it again.
    pub(super) fn floor_text(&self) -> Option<super::floor_request::FloorText> {
        use super::floor_request::FloorText;
        match self.source {
            FloorSource::Standard => self.standard.as_ref().map(|(c, _)| FloorText::Standard(*c)),
            FloorSource::Record => self.record_floor.as_ref().map(|r| FloorText::Record {
                name: r.name.clone(),
                text: r.text.clone(),
            }),
        }
    }

    pub(super) fn floor(&mut self) -> Option<&Built> {
        self.make_standard();
        self.current()
    }

    /// Makes the standard input when it is the source and its choice changed.
    fn make_standard(&mut self) {
        let choice = self.input;
        if self.source != FloorSource::Standard
            || self.standard.as_ref().is_some_and(|(c, _)| *c == choice)
        {
            return;
        }
        let id = self.new_id();
        let built = Built {
            id,
            floor: choice.floor(),
            label: FloorLabel::Standard(choice),
        };
        self.standard = Some((choice, built));
    }

    /// The floor in use as last made.
    fn current(&self) -> Option<&Built> {
        match self.source {
            FloorSource::Record => self.record_floor.as_ref().map(|r| &r.built),
            FloorSource::Standard => self.standard.as_ref().map(|(_, b)| b),
        }
    }

    /// The predicted seat, once [`RideLabApp::refresh_seat_floor`] has run.
    pub(super) fn lines(&self) -> Option<&Result<Lines, String>> {
        self.lines.as_ref().map(|(_, l)| l)
    }
}

/// The prediction of `column` on `floor` with its lines on the record's grid, decimated.
fn predict_lines(column: &SeatColumn, floor: &Floor) -> Result<Lines, String> {
    let n = floor.grid_len();
    let (mut t, mut af, mut aseat) = (
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
    );
    let report = SeatReport::predict_with(column, floor, |s: Sample| {
        if s.index.is_multiple_of(floor.factor) {
            t.push(s.index as f64 * floor.dt);
            af.push(s.a_floor);
            aseat.push(s.a_seat);
        }
    })
    .map_err(|e| crate::app::i18n::error_text(&e))?;
    Ok(Lines {
        report,
        floor: decimate::min_max(&t, &af, decimate::MAX_POINTS),
        seat: decimate::min_max(&t, &aseat, decimate::MAX_POINTS),
    })
}

impl RideLabApp {
    /// Brings "Seat on this floor" up to date: the floor (a standard input is made when its
    /// choice changes) and the prediction with the current seat settings (again only when
    /// they or the floor change).
    pub(super) fn refresh_seat_floor(&mut self) {
        let column = SeatColumn::of(&self.settings.vehicle);
        let view = &mut self.record.seat;
        view.make_standard();
        let Some(built) = view.current() else {
            view.lines = None;
            return;
        };
        let key = (column, built.id);
        if view.lines.as_ref().is_some_and(|(k, _)| *k == key) {
            return;
        }
        let lines = match &built.floor {
            Ok(f) => predict_lines(&column, f),
            Err(e) => Err(e.clone()),
        };
        view.lines = Some((key, lines));
    }

    /// Whether "Seat on this floor" is shown in the Record tab.
    pub fn seat_floor_shown(&self) -> bool {
        self.record.seat.shown
    }

    /// Shows "Seat on this floor" in the Record tab (and brings the tab to the front), or the
    /// record's axes again.
    pub fn show_seat_floor(&mut self, on: bool) {
        self.record.seat.shown = on;
        if on {
            self.tab = crate::app::Tab::Record;
        }
    }
}

/// The section in the tab's central area.
pub(super) fn show(app: &mut RideLabApp, ui: &mut Ui) {
    app.refresh_seat_floor();
    egui::ScrollArea::vertical()
        .id_salt("ridelab_seat_floor_scroll")
        .auto_shrink([false, false])
        .show(ui, |ui| {
            let h = ui.heading(tr("The seat on this floor"));
            describe::heading(&h, 2);
            ui.add(
                egui::Label::new(
                    RichText::new(tr(
                        "The page's seat (the Seat sliders, seat_stroke, the occupant) driven by \
                         a floor's vertical acceleration: the record opened, or a standard \
                         seat-test input. The figures are in the readout panel; they follow \
                         every slider.",
                    ))
                    .small(),
                )
                .wrap(),
            );
            source_rows(app, ui);
            column_line(app, ui);
            ui.horizontal_wrapped(|ui| {
                let has_record = app.record.seat.source == FloorSource::Record
                    && app.record.seat.record_floor.is_some();
                let open = ui
                    .add_enabled(has_record, egui::Button::new(tr("Open seat record…")))
                    .on_hover_text(tr(
                        "A seat-pan record of the same ride (a second phone on the seat): the \
                         seat's f_n, ζ, k_seat and c_seat identified from the pair",
                    ))
                    .on_disabled_hover_text(tr("Open the floor record first (\"Open record…\")"));
                if open.clicked() {
                    app.outbox.push(PlatformRequest::OpenSeatRecord);
                }
                ui.toggle_value(&mut app.record.seat.map.on, tr("Tuning map on this floor"))
                    .on_hover_text(tr("The seat figure over k_seat × c_seat on this floor"));
            });
            ui.add_space(4.0);
            match app.record.seat.lines() {
                Some(Ok(l)) => history_plot(ui, l),
                Some(Err(e)) => {
                    ui.colored_label(
                        theme::error(),
                        trf("No prediction on this floor: {error}", &[("error", e)]),
                    );
                }
                None => {
                    ui.label(tr("Open a record, or choose a standard input."));
                }
            }
            super::seat_pair::show(app, ui);
            super::seat_map::show(app, ui);
        });
}

/// The floor's source, and the standard input's class, length, seed and rate.
fn source_rows(app: &mut RideLabApp, ui: &mut Ui) {
    let view = &mut app.record.seat;
    ui.horizontal_wrapped(|ui| {
        ui.label(tr("Floor:"));
        if let Some(name) = view.record_floor.as_ref().map(|r| r.name.clone()) {
            let on = view.source == FloorSource::Record;
            if ui
                .radio(
                    on,
                    trf("the record's vertical axis ({name})", &[("name", &name)]),
                )
                .clicked()
            {
                view.source = FloorSource::Record;
            }
        }
        if ui
            .radio(view.source == FloorSource::Standard, tr("Standard input"))
            .clicked()
        {
            view.source = FloorSource::Standard;
        }
    });
    if view.source != FloorSource::Standard {
        return;
    }
    let choice = &mut view.input;
    ui.horizontal_wrapped(|ui| {
        let name = ui.label(tr("class:")).id;
        egui::ComboBox::from_id_salt("ridelab_seat_input_class")
            .selected_text(choice.name())
            .show_ui(ui, |ui| {
                for (i, c) in CLASSES.iter().enumerate() {
                    let text = match c.alias {
                        Some(a) => format!("{} = {a}", c.name),
                        None => c.name.to_owned(),
                    };
                    ui.selectable_value(&mut choice.class, i, text);
                }
            })
            .response
            .labelled_by(name)
            .on_hover_text(tr(
                "ISO 7096 earth-moving machinery (EM), EN 13490 industrial trucks (IT), ISO \
                 5007 tractors (AG): the class's PSD, as tabulated by HVLab",
            ));
        let name = ui.label(tr("duration:")).id;
        ui.add(
            egui::DragValue::new(&mut choice.duration_s)
                .custom_parser(crate::app::i18n::parse_number)
                .range(0.0..=1.0e5)
                .speed(1.0)
                .suffix(" s"),
        )
        .labelled_by(name);
        let name = ui.label(tr("seed:")).id;
        ui.add(
            egui::DragValue::new(&mut choice.seed)
                .custom_parser(crate::app::i18n::parse_number)
                .speed(1.0),
        )
        .labelled_by(name);
        let name = ui.label(tr("rate:")).id;
        ui.add(
            egui::DragValue::new(&mut choice.rate_hz)
                .custom_parser(crate::app::i18n::parse_number)
                .range(1.0..=1.0e5)
                .speed(1.0)
                .suffix(" Hz"),
        )
        .labelled_by(name);
    });
}

/// The seat column in use, in words.
fn column_line(app: &RideLabApp, ui: &mut Ui) {
    let c = SeatColumn::of(&app.settings.vehicle);
    let (m, k, cs, f, zeta) = (
        sig(c.m_seat, 4),
        sig(c.k_seat, 5),
        sig(c.c_seat, 5),
        sig(c.natural_frequency_hz(), 3),
        sig(c.damping_ratio(), 3),
    );
    let occupant = c.occupant.model.name();
    let mut args: Vec<(&str, &dyn std::fmt::Display)> = vec![
        ("m", &m),
        ("k", &k),
        ("c", &cs),
        ("f", &f),
        ("zeta", &zeta),
        ("occupant", &occupant),
    ];
    let stroke = c.seat_stroke.map(|s| sig(s * 1000.0, 4));
    let text = match &stroke {
        Some(stroke) => {
            args.push(("stroke", stroke));
            trf(
                "Seat: m_seat {m} kg, k_seat {k} N/m, c_seat {c} N·s/m (f_n {f} Hz, ζ {zeta}), \
                 occupant {occupant}, end stops at ±{stroke} mm — change them with the Seat \
                 sliders in the controls.",
                &args,
            )
        }
        None => trf(
            "Seat: m_seat {m} kg, k_seat {k} N/m, c_seat {c} N·s/m (f_n {f} Hz, ζ {zeta}), \
             occupant {occupant} — change them with the Seat sliders in the controls.",
            &args,
        ),
    };
    ui.add(egui::Label::new(RichText::new(text).small()).wrap());
}

const FLOOR_C: egui::Color32 = egui::Color32::from_rgb(160, 160, 160);
fn seat_c() -> egui::Color32 {
    theme::live()
}

/// The predicted seat acceleration over the floor's.
fn history_plot(ui: &mut Ui, l: &Lines) {
    let entry = |label: &str, color| LegendEntry {
        label: label.to_owned(),
        color,
        dashed: false,
        strong: false,
    };
    legend(
        ui,
        &[
            entry(tr("floor a_f (measured or standard)"), FLOOR_C),
            entry(tr("predicted seat pan a_s"), seat_c()),
        ],
    );
    let h = (ui.available_height() * 0.5).clamp(180.0, 360.0);
    let resp = Plot::new("ridelab_seat_floor_history")
        .height(h)
        .x_axis_label("t [s]")
        .y_axis_label("m/s²")
        .allow_scroll(false)
        .y_axis_min_width(48.0)
        .show(ui, |p| {
            p.line(
                Line::new(tr("floor a_f"), l.floor.clone())
                    .color(FLOOR_C)
                    .width(1.0),
            );
            p.line(
                Line::new(tr("predicted seat a_s"), l.seat.clone())
                    .color(seat_c())
                    .width(1.4),
            );
        });
    let r = &l.report;
    describe::expose(
        ui,
        resp.response.id,
        tr("Plot of the predicted seat acceleration over the floor's"),
        &trf(
            "floor a_w {floor_aw} m/s², peak {floor_peak} m/s²; seat a_w {seat_aw} m/s², peak \
             {seat_peak} m/s²; SEAT {seat} %",
            &[
                ("floor_aw", &sig(r.floor.aw_rms, 4)),
                ("floor_peak", &sig(r.floor.peak, 4)),
                ("seat_aw", &sig(r.seat.aw_rms, 4)),
                ("seat_peak", &sig(r.seat.peak, 4)),
                ("seat", &sig(r.seat_percent, 4)),
            ],
        ),
    );
}

/// The figures in the readout panel while "Seat on this floor" is shown.
pub(super) fn readout(app: &mut RideLabApp, ui: &mut Ui) {
    app.refresh_seat_floor();
    egui::ScrollArea::vertical()
        .auto_shrink([false, false])
        .show(ui, |ui| {
            ui.add_space(4.0);
            let h = ui.heading(tr("Seat on the floor"));
            describe::heading(&h, 2);
            let label = app
                .record
                .seat
                .floor()
                .map_or_else(|| tr("no floor").to_owned(), |b| b.label.text());
            ui.add(
                egui::Label::new(
                    RichText::new(trf("Floor: {floor}", &[("floor", &label)])).small(),
                )
                .wrap(),
            );
            match app.record.seat.lines() {
                Some(Ok(l)) => figures(ui, &l.report),
                Some(Err(e)) => {
                    ui.colored_label(theme::error(), e);
                }
                None => {
                    ui.label(tr("Open a record, or choose a standard input."));
                }
            }
            super::seat_pair::readout(app, ui);
        });
}

/// SEAT, the seat's and the floor's a_w and VDV, the travel, the end-stop hits, warnings.
fn figures(ui: &mut Ui, r: &SeatReport) {
    let big = RichText::new(trf(
        "Predicted SEAT: {seat} % (VDV form {vdv} %)",
        &[
            ("seat", &sig(r.seat_percent, 4)),
            ("vdv", &sig(r.vdv_seat_percent, 4)),
        ],
    ))
    .size(18.0)
    .strong()
    .color(theme::class_color(r.seat.class));
    ui.add(egui::Label::new(big).wrap());
    let rows = [
        trf(
            "Seat a_w: {value} m/s² — {class}",
            &[
                ("value", &sig(r.seat.aw_rms, 4)),
                ("class", &tr(r.seat.class.label())),
            ],
        ),
        trf(
            "Seat VDV: {value} m/s^1.75",
            &[("value", &sig(r.seat.vdv, 4))],
        ),
        trf(
            "Seat MTVV: {value} m/s²",
            &[("value", &sig(r.seat.mtvv, 4))],
        ),
        trf(
            "Floor a_w: {value} m/s²",
            &[("value", &sig(r.floor.aw_rms, 4))],
        ),
        trf(
            "Floor VDV: {value} m/s^1.75",
            &[("value", &sig(r.floor.vdv, 4))],
        ),
        trf(
            "Largest seat travel: {value} mm",
            &[("value", &sig(r.travel_max_m * 1000.0, 4))],
        ),
        trf("End-stop hits: {n}", &[("n", &r.end_stop_hits)]),
    ];
    for row in rows {
        ui.add(egui::Label::new(RichText::new(row).monospace()).wrap());
    }
    ui.label(
        RichText::new(tr(
            "SEAT = 100·a_w,seat / a_w,floor (ISO 10326-1): below 100 % the seat isolates, \
             above it amplifies.",
        ))
        .small(),
    );
    for w in &r.warnings {
        ui.add(
            egui::Label::new(RichText::new(crate::app::i18n::say(w)).color(theme::warn())).wrap(),
        );
    }
}
