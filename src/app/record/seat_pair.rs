//! "Open seat record…" in "Seat on this floor": a seat-pan record of the same ride as the
//! floor record opened (a second phone on the seat), from which the engine identifies the seat
//! ([`crate::seat::seat_on_floor`]: H1 and coherence by Welch, the coherence-weighted 1-DOF
//! fit, f_n, ζ and the k_seat, c_seat they give for m_seat, SEAT measured and predicted by the
//! fitted seat). Here: measured vs fitted |H1| with its random-error band and the coherence
//! over frequency, the figures, and "Use these values", which sets k_seat and c_seat through
//! the one path of every setting ([`RideLabApp::set`]: link, save and re-run as a slider).
//! A pair the engine refuses (too little coherence, too short, no overlap) is a notice with
//! the engine's reason.

use egui::{RichText, Ui};
use egui_plot::{Line, LineStyle, Plot};

use super::sig;
use crate::analysis::record::RecordOptions;
use crate::app::i18n::{num, tr, trf};
use crate::app::legend::{LegendEntry, legend};
use crate::app::{RideLabApp, Tab, describe, theme};
use crate::model::vehicle::Param;
use crate::seat::identify::{Identified, MIN_COHERENCE};
use crate::seat::report::Measured;
use crate::seat::{RecordText, seat_on_floor};
use crate::settings::{Key, Value};

/// The seat record and, once computed, its identification.
pub(in crate::app) struct Pair {
    name: String,
    text: String,
    /// (m_seat it was identified for, floor id) and the result.
    result: Option<((f64, u64), Result<Identification, String>)>,
}

/// What the pair gives.
pub(in crate::app) struct Identification {
    identified: Identified,
    measured: Measured,
}

impl RideLabApp {
    /// The platform delivers a file chosen with "Open seat record…"
    /// ([`crate::app::PlatformRequest::OpenSeatRecord`]): a seat-pan record of the ride of the
    /// floor record open in the Record tab. The engine identifies the seat from the pair; a
    /// refusal (a broken file, too little coherence, too short, no overlap in time) is a
    /// notice with the engine's reason, and the figures shown before go.
    pub fn seat_record_opened(&mut self, name: &str, text: &str) {
        if self.record.seat.record_floor.is_none() {
            self.notice(trf(
                "Seat record {name} not used: open the floor record of the same ride first \
                 (\"Open record…\"), then the seat record.",
                &[("name", &name)],
            ));
            return;
        }
        self.record.seat.pair = Some(Pair {
            name: name.to_owned(),
            text: text.to_owned(),
            result: None,
        });
        self.record.seat.shown = true;
        self.tab = Tab::Record;
        match self.refresh_pair() {
            Some(Ok(id)) => {
                let msg = trf(
                    "Seat identified from {name}: f_n {f} Hz, ζ {zeta} (k_seat {k} N/m, c_seat \
                     {c} N·s/m for m_seat {m} kg).",
                    &[
                        ("name", &name),
                        ("f", &sig(id.f_n_hz, 3)),
                        ("zeta", &sig(id.zeta, 3)),
                        ("k", &sig(id.k_seat, 4)),
                        ("c", &sig(id.c_seat, 4)),
                        ("m", &sig(id.m_seat, 4)),
                    ],
                );
                self.notice(msg);
            }
            Some(Err(e)) => {
                let msg = trf(
                    "Could not identify the seat from {name}: {error}",
                    &[("name", &name), ("error", &e)],
                );
                self.notice(msg);
            }
            None => {}
        }
    }

    /// Identifies the seat from the pair when m_seat or the floor record changed since.
    fn refresh_pair(&mut self) -> Option<Result<&Identified, &str>> {
        let m_seat = self.settings.vehicle.m_seat;
        let view = &mut self.record.seat;
        let floor = view.record_floor.as_ref()?;
        let pair = view.pair.as_mut()?;
        let key = (m_seat, floor.built.id);
        if pair.result.as_ref().is_none_or(|(k, _)| *k != key) {
            let result = seat_on_floor(
                RecordText {
                    text: &floor.text,
                    name: Some(&floor.name),
                },
                Some(RecordText {
                    text: &pair.text,
                    name: Some(&pair.name),
                }),
                &self.settings.vehicle,
                &RecordOptions::default(),
            )
            .map_err(|e| crate::app::i18n::error_text(&e))
            .and_then(|r| match (r.identified, r.measured) {
                (Some(identified), Some(measured)) => Ok(Identification {
                    identified,
                    measured,
                }),
                _ => Err(tr("the engine gave no identification").to_owned()),
            });
            pair.result = Some((key, result));
        }
        pair.result
            .as_ref()
            .map(|(_, r)| r.as_ref().map(|i| &i.identified).map_err(String::as_str))
    }

    /// The seat identified from the seat record (brought up to date with m_seat), or the
    /// engine's refusal; `None` without a seat record.
    pub fn seat_identified(&mut self) -> Option<Result<&Identified, &str>> {
        self.refresh_pair()
    }

    /// "Use these values": k_seat and c_seat of the identified seat, set as a slider sets them.
    fn use_identified(&mut self, k: f64, c: f64) {
        for (param, v) in [(Param::KSeat, k), (Param::CSeat, c)] {
            if let Err(e) = self.set(Key::Param(param), Value::Number(v)) {
                self.notice(trf(
                    "Use these values: {error}",
                    &[("error", &crate::app::i18n::error_text(&e))],
                ));
                return;
            }
        }
    }
}

fn measured_c() -> egui::Color32 {
    theme::live()
}
fn fitted_c() -> egui::Color32 {
    theme::speeds()[1]
}
fn coherence_c() -> egui::Color32 {
    theme::speeds()[3]
}

/// The transfer plots, in the central area.
pub(super) fn show(app: &mut RideLabApp, ui: &mut Ui) {
    let Some(result) = app
        .refresh_pair()
        .map(|r| r.cloned().map_err(str::to_owned))
    else {
        return;
    };
    let name = app
        .record
        .seat
        .pair
        .as_ref()
        .map_or("", |p| p.name.as_str());
    ui.add_space(6.0);
    let h = ui.heading(trf("Seat identified from {name}", &[("name", &name)]));
    describe::heading(&h, 3);
    let id = match result {
        Ok(id) => id,
        Err(e) => {
            ui.add(
                egui::Label::new(
                    RichText::new(trf("Not identified: {error}", &[("error", &e)]))
                        .color(theme::error()),
                )
                .wrap(),
            );
            return;
        }
    };
    let h = (ui.available_height() * 0.35).clamp(160.0, 300.0);
    h1_plot(ui, &id, h);
    coherence_plot(ui, &id, h * 0.6);
}

/// (f, y) points over the spectrum's bins.
fn points(id: &Identified, y: &[f64]) -> Vec<[f64; 2]> {
    id.spectrum
        .f_hz
        .iter()
        .zip(y)
        .map(|(f, v)| [*f, *v])
        .collect()
}

fn entry(label: &str, color: egui::Color32, dashed: bool) -> LegendEntry {
    LegendEntry {
        label: label.to_owned(),
        color,
        dashed,
        strong: false,
    }
}

/// Measured |H1| with its random-error band, and the fitted seat's |T|.
fn h1_plot(ui: &mut Ui, id: &Identified, h: f32) {
    let s = &id.spectrum;
    legend(
        ui,
        &[
            entry(tr("measured |H1| = |G_fs / G_ff|"), measured_c(), false),
            entry(tr("its random-error band"), measured_c(), true),
            entry(tr("fitted 1-DOF seat |T|"), fitted_c(), false),
        ],
    );
    let resp = Plot::new("ridelab_seat_pair_h1")
        .height(h)
        .x_axis_label("f [Hz]")
        .y_axis_label(tr("|seat / floor|"))
        .include_y(0.0)
        .allow_scroll(false)
        .y_axis_min_width(48.0)
        .show(ui, |p| {
            p.line(
                Line::new(tr("measured |H1|"), points(id, &s.h1_abs))
                    .color(measured_c())
                    .width(1.4),
            );
            for (label, y) in [(tr("|H1| low"), &s.h1_low), (tr("|H1| high"), &s.h1_high)] {
                p.line(
                    Line::new(label, points(id, y))
                        .color(measured_c())
                        .style(LineStyle::dashed_dense())
                        .width(0.8),
                );
            }
            p.line(
                Line::new(tr("fitted |T|"), points(id, &s.fitted_abs))
                    .color(fitted_c())
                    .width(2.0),
            );
        });
    describe::expose(
        ui,
        resp.response.id,
        tr("Plot of the measured and the fitted seat transmissibility over frequency"),
        &trf(
            "{bins} bins from {from} to {to} Hz; fitted f_n {f} Hz, ζ {zeta}",
            &[
                ("bins", &s.f_hz.len()),
                ("from", &sig(id.band_hz.0, 3)),
                ("to", &sig(id.band_hz.1, 3)),
                ("f", &sig(id.f_n_hz, 3)),
                ("zeta", &sig(id.zeta, 3)),
            ],
        ),
    );
}

/// The coherence over frequency, with the threshold of the fit.
fn coherence_plot(ui: &mut Ui, id: &Identified, h: f32) {
    legend(
        ui,
        &[
            entry(tr("coherence γ²"), coherence_c(), false),
            entry(tr("γ² needed to enter the fit"), theme::text(), true),
        ],
    );
    let resp = Plot::new("ridelab_seat_pair_coherence")
        .height(h)
        .x_axis_label("f [Hz]")
        .y_axis_label("γ²")
        .include_y(0.0)
        .include_y(1.0)
        .allow_scroll(false)
        .y_axis_min_width(48.0)
        .show(ui, |p| {
            p.line(
                Line::new(tr("coherence"), points(id, &id.spectrum.coherence))
                    .color(coherence_c())
                    .width(1.4),
            );
            let f = &id.spectrum.f_hz;
            let ends = [f.first(), f.last()].map(|x| [x.copied().unwrap_or(0.0), MIN_COHERENCE]);
            p.line(
                Line::new(tr("fit threshold"), ends.to_vec())
                    .color(theme::text())
                    .style(LineStyle::dashed_dense()),
            );
        });
    describe::expose(
        ui,
        resp.response.id,
        tr("Plot of the coherence between the floor and seat records over frequency"),
        &trf(
            "mean γ² {mean} over the fit band; {bins} bins fitted (γ² ≥ {min})",
            &[
                ("mean", &sig(id.coherence_mean, 3)),
                ("bins", &id.bins_fitted),
                ("min", &num(&MIN_COHERENCE.to_string())),
            ],
        ),
    );
}

/// The identified figures and "Use these values", in the readout panel.
pub(super) fn readout(app: &mut RideLabApp, ui: &mut Ui) {
    let Some(result) = app
        .refresh_pair()
        .map(|r| r.cloned().map_err(str::to_owned))
    else {
        return;
    };
    ui.add_space(8.0);
    ui.label(RichText::new(tr("Identified from the seat record")).strong());
    let id = match result {
        Ok(id) => id,
        Err(e) => {
            ui.add(egui::Label::new(RichText::new(e).color(theme::error())).wrap());
            return;
        }
    };
    let measured = app
        .record
        .seat
        .pair
        .as_ref()
        .and_then(|p| p.result.as_ref())
        .and_then(|(_, r)| r.as_ref().ok())
        .map(|i| i.measured.seat_percent);
    let rows = [
        trf(
            "Identified f_n: {value} Hz",
            &[("value", &sig(id.f_n_hz, 4))],
        ),
        trf("Identified ζ: {value}", &[("value", &sig(id.zeta, 4))]),
        trf(
            "Identified k_seat: {k} N/m (m_seat {m} kg)",
            &[("k", &sig(id.k_seat, 5)), ("m", &sig(id.m_seat, 4))],
        ),
        trf(
            "Identified c_seat: {value} N·s/m",
            &[("value", &sig(id.c_seat, 5))],
        ),
        trf(
            "Mean coherence: {mean} ({n} averages, Δf {df} Hz)",
            &[
                ("mean", &sig(id.coherence_mean, 3)),
                ("n", &id.averages),
                ("df", &sig(id.resolution_hz, 3)),
            ],
        ),
        trf(
            "SEAT measured: {value} %",
            &[("value", &measured.map_or("—".to_owned(), |m| sig(m, 4)))],
        ),
        trf(
            "SEAT of the fitted seat: {value} %",
            &[("value", &sig(id.seat_percent, 4))],
        ),
    ];
    for row in rows {
        ui.add(egui::Label::new(RichText::new(row).monospace()).wrap());
    }
    if ui
        .button(tr("Use these values"))
        .on_hover_text(tr(
            "Set k_seat and c_seat to the identified seat's (undo: Paper defaults, or the sliders)",
        ))
        .clicked()
    {
        app.use_identified(id.k_seat, id.c_seat);
    }
}
