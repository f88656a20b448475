//! The readout: the run's figures — peaks, ISO 2631-1 comfort of the seat (colour-coded),
//! the paper's peak reading, seat travel, natural frequencies, warnings — and, with a pinned
//! baseline, the change of each figure (Δ and %). In full (a side panel, or the phone's
//! sheet), as a condensed strip under the plots (class, a_w, VDV, the main peaks), or as the
//! big comfort line of presentation mode.

use egui::{RichText, Ui};

use super::format::format_sig;
use super::i18n::{num, tr, trf};
use super::mode::Mode;
use super::{RideLabApp, theme};
use crate::pipeline::response::RunSummary;

/// A text in the page's language, made when shown.
type Words = fn() -> &'static str;

/// A figure of the readout: label (in the page's language), unit, and how to read it from a
/// summary.
struct Figure {
    label: Words,
    unit: &'static str,
    get: fn(&RunSummary) -> f64,
    /// A figure of the seat's response (hidden with the answer, `reveal=1`).
    seat: bool,
}

fn peak(s: &RunSummary, name: &str) -> f64 {
    s.peaks.get(name).map_or(f64::NAN, |p| p.value)
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

const FIGURES: &[Figure] = &[
    Figure {
        label: || tr("seat displacement"),
        unit: "mm",
        get: |s| 1000.0 * peak(s, "x_seat"),
        seat: true,
    },
    Figure {
        label: || tr("body displacement"),
        unit: "mm",
        get: |s| 1000.0 * peak(s, "x_body"),
        seat: false,
    },
    Figure {
        label: || tr("pitch"),
        unit: "deg",
        get: |s| DEG * peak(s, "x_pitch"),
        seat: false,
    },
    Figure {
        label: || tr("roll"),
        unit: "deg",
        get: |s| DEG * peak(s, "x_roll"),
        seat: false,
    },
    Figure {
        label: || tr("seat velocity"),
        unit: "mm/s",
        get: |s| 1000.0 * peak(s, "v_seat"),
        seat: true,
    },
    Figure {
        label: || tr("body velocity"),
        unit: "mm/s",
        get: |s| 1000.0 * peak(s, "v_body"),
        seat: false,
    },
    Figure {
        label: || tr("seat acceleration"),
        unit: "m/s²",
        get: |s| peak(s, "a_seat"),
        seat: true,
    },
    Figure {
        label: || tr("body acceleration"),
        unit: "m/s²",
        get: |s| peak(s, "a_body"),
        seat: false,
    },
    Figure {
        label: || "f_seat",
        unit: "N",
        get: |s| peak(s, "f_seat"),
        seat: true,
    },
    Figure {
        label: || "f_body",
        unit: "N",
        get: |s| peak(s, "f_body"),
        seat: false,
    },
    Figure {
        label: || "m_pitch",
        unit: "N·m",
        get: |s| peak(s, "m_pitch"),
        seat: false,
    },
    Figure {
        label: || "m_roll",
        unit: "N·m",
        get: |s| peak(s, "m_roll"),
        seat: false,
    },
    Figure {
        label: || tr("seat travel"),
        unit: "mm",
        get: |s| 1000.0 * s.seat_travel,
        seat: true,
    },
];

const COMFORT: &[Figure] = &[
    Figure {
        label: || tr("a_w (r.m.s., Wk)"),
        unit: "m/s²",
        get: |s| s.seat_comfort.aw_rms,
        seat: false,
    },
    Figure {
        label: || "VDV",
        unit: "m/s^1.75",
        get: |s| s.seat_comfort.vdv,
        seat: false,
    },
    Figure {
        label: || tr("MTVV (1 s)"),
        unit: "m/s²",
        get: |s| s.seat_comfort.mtvv,
        seat: false,
    },
    Figure {
        label: || tr("crest factor"),
        unit: "",
        get: |s| s.seat_comfort.crest_factor,
        seat: false,
    },
];

/// Draws the panel (the record's figures instead while the Record tab shows a record).
pub(super) fn show(app: &mut RideLabApp, ui: &mut Ui) {
    if app.tab == super::Tab::Record && super::record::readout(app, ui) {
        return;
    }
    egui::ScrollArea::vertical()
        .auto_shrink([false, false])
        .show(ui, |ui| body(app, ui));
}

fn body(app: &mut RideLabApp, ui: &mut Ui) {
    ui.add_space(4.0);
    let h = ui.heading(tr("Run figures"));
    super::describe::heading(&h, 2);
    let Some(run) = app.current().cloned() else {
        if let Some(e) = app.run_error() {
            theme::refusal(ui, e);
        }
        return;
    };
    let s = &run.summary;
    ui.label(RichText::new(run_line(&run)).small());
    ui.add_space(6.0);
    let hidden = app.answer_hidden();
    if hidden {
        super::class::reveal_box(app, ui);
    } else {
        comfort_frame(ui, &s.seat_comfort);
    }
    ui.add_space(6.0);
    ui.horizontal(|ui| {
        if app.baseline.is_some() {
            if ui.button(tr("Unpin baseline")).clicked() {
                app.unpin_baseline();
            }
        } else if ui.button(tr("Pin as baseline")).clicked() {
            app.pin_baseline();
        }
    });
    let base = app
        .baseline
        .as_ref()
        .map(|b| (b.label.clone(), b.run.summary.clone()));
    if let Some((label, _)) = &base {
        ui.label(RichText::new(trf("Baseline: {label} (dashed)", &[("label", label)])).small());
    }
    let base = base.map(|(_, b)| b);
    ui.add_space(4.0);
    ui.label(RichText::new(tr("Peaks")).strong());
    let figs: Vec<&Figure> = FIGURES.iter().filter(|f| !(hidden && f.seat)).collect();
    figure_grid(
        ui,
        "peaks_grid",
        tr("peak |value|"),
        &figs,
        s,
        base.as_ref(),
    );
    ui.add_space(6.0);
    if !hidden {
        ui.label(RichText::new(tr("Seat comfort figures")).strong());
        let figs: Vec<&Figure> = COMFORT.iter().collect();
        figure_grid(
            ui,
            "comfort_grid",
            tr("seat, whole run"),
            &figs,
            s,
            base.as_ref(),
        );
        ui.add_space(6.0);
    }
    ui.label(RichText::new(tr("Natural frequencies (undamped)")).strong());
    for m in &run.modes.modes {
        ui.label(
            RichText::new(format!(
                "{} Hz {}",
                num(&format_sig(m.frequency_hz, 3)),
                super::i18n::labels::mode_label(&m.label)
            ))
            .monospace(),
        );
    }
    if !s.warnings.is_empty() {
        ui.add_space(6.0);
        ui.label(RichText::new(tr("Warnings")).strong().color(theme::warn()));
        for w in &s.warnings {
            ui.add(
                egui::Label::new(RichText::new(crate::app::i18n::say(w)).color(theme::warn()))
                    .wrap(),
            );
        }
    }
}

/// "paper1 at 60 km/h · dt 2.09 ms (auto) · 1650 steps · 1.2 ms".
fn run_line(run: &super::runs::RunData) -> String {
    let sc = &run.settings.scenario;
    let speed = num(&format_sig(sc.speed_kmh, 4));
    let dt = num(&format_sig(run.plan.dt * 1000.0, 3));
    let args: &[(&str, &dyn std::fmt::Display)] = &[
        ("road", &sc.road.name()),
        ("speed", &speed),
        ("dt", &dt),
        ("steps", &run.plan.steps),
    ];
    let mut line = if run.plan.auto_dt {
        trf(
            "{road} at {speed} km/h · dt {dt} ms (auto) · {steps} steps",
            args,
        )
    } else {
        trf("{road} at {speed} km/h · dt {dt} ms · {steps} steps", args)
    };
    if run.ms > 0.0 {
        line += &format!(" · {} ms", num(&format_sig(run.ms, 2)));
    }
    line
}

/// The comfort class, colour-coded, with the paper's peak reading beside it.
fn comfort_frame(ui: &mut Ui, c: &crate::analysis::comfort::Comfort) {
    egui::Frame::new()
        .stroke(egui::Stroke::new(2.0, theme::class_color(c.class)))
        .inner_margin(8.0)
        .corner_radius(6.0)
        .show(ui, |ui| {
            ui.label(RichText::new(tr("Seat comfort (ISO 2631-1, Wk)")).strong());
            ui.label(
                RichText::new(trf(
                    "a_w = {aw} m/s² — {class}",
                    &[
                        ("aw", &num(&format_sig(c.aw_rms, 3))),
                        ("class", &tr(c.class.label())),
                    ],
                ))
                .size(20.0)
                .strong()
                .color(theme::class_color(c.class)),
            );
            ui.label(
                RichText::new(trf(
                    "Paper's reading (peak unweighted |a| = {peak} m/s²): {class}",
                    &[
                        ("peak", &num(&format_sig(c.peak, 3))),
                        ("class", &tr(c.peak_class.label())),
                    ],
                ))
                .color(theme::class_color(c.peak_class)),
            )
            .on_hover_text(tr(
                "The paper classed the peak unweighted acceleration on the ISO bands; \
                 ISO 2631-1 classes the weighted r.m.s. a_w (above).",
            ));
        });
}

/// A striped grid of figures of `s`, with the change against `base` when one is pinned.
fn figure_grid(
    ui: &mut Ui,
    id: &str,
    header: &str,
    figs: &[&Figure],
    s: &RunSummary,
    base: Option<&RunSummary>,
) {
    egui::Grid::new(id)
        .num_columns(if base.is_some() { 3 } else { 2 })
        .striped(true)
        .spacing([10.0, 4.0])
        .show(ui, |ui| {
            ui.label(RichText::new(header).small());
            ui.label("");
            if base.is_some() {
                ui.label(RichText::new(tr("Δ vs baseline")).small());
            }
            ui.end_row();
            for f in figs {
                let v = (f.get)(s);
                ui.label((f.label)());
                ui.label(
                    RichText::new(format!("{} {}", num(&format_sig(v, 4)), f.unit)).monospace(),
                );
                if let Some(b) = base {
                    ui.label(RichText::new(delta(v, (f.get)(b))).monospace());
                }
                ui.end_row();
            }
        });
}

/// The main peaks of the condensed strip (indices in [`FIGURES`]) and their short names: seat
/// and body displacement, pitch, seat acceleration.
const MAIN_PEAKS: [(usize, Words); 4] = [
    (0, || tr("seat")),
    (1, || tr("body")),
    (2, || tr("pitch")),
    (6, || tr("seat acc.")),
];

/// A label kept whole: a wrapping row moves it to the next line rather than breaking it,
/// unless it is wider than the whole row.
fn whole(ui: &mut Ui, text: RichText) -> egui::Response {
    let width = egui::WidgetText::from(text.clone())
        .into_galley(
            ui,
            Some(egui::TextWrapMode::Extend),
            f32::INFINITY,
            egui::TextStyle::Body,
        )
        .size()
        .x;
    let mode = if width <= ui.max_rect().width() {
        egui::TextWrapMode::Extend
    } else {
        egui::TextWrapMode::Wrap
    };
    ui.add(egui::Label::new(text).wrap_mode(mode))
}

/// The condensed readout under the plots (phone, tablet): the comfort class with a_w and VDV,
/// then the main peaks of the run shown, and a button for all the figures.
pub(super) fn strip(app: &mut RideLabApp, ui: &mut Ui, mode: Mode) {
    ui.add_space(2.0);
    let Some(run) = app.current().cloned() else {
        if let Some(e) = app.run_error() {
            theme::refusal(ui, e);
        }
        return;
    };
    let s = &run.summary;
    let c = &s.seat_comfort;
    let color = theme::class_color(c.class);
    // Rows as high as their text (the button alone keeps its touch-sized height).
    let button_h = ui.spacing().interact_size.y;
    ui.spacing_mut().interact_size.y = 0.0;
    let hidden = app.answer_hidden();
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.y = 2.0;
        if hidden {
            whole(ui, RichText::new(super::class::hidden_text()).strong());
            ui.spacing_mut().interact_size.y = button_h;
            super::class::reveal_button(app, ui);
            return;
        }
        let (rect, _) = ui.allocate_exact_size(egui::vec2(6.0, 20.0), egui::Sense::hover());
        ui.painter().rect_filled(rect, 2.0, color);
        whole(
            ui,
            RichText::new(trf(
                "a_w {aw} m/s² — {class}",
                &[
                    ("aw", &num(&format_sig(c.aw_rms, 3))),
                    ("class", &tr(c.class.label())),
                ],
            ))
            .strong()
            .color(color),
        );
        whole(
            ui,
            RichText::new(format!("VDV {} m/s^1.75", num(&format_sig(c.vdv, 3)))).strong(),
        );
    });
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.y = 2.0;
        let sc = &run.settings.scenario;
        whole(
            ui,
            RichText::new(format!("{} km/h:", num(&format_sig(sc.speed_kmh, 4)))).small(),
        );
        for (i, name) in MAIN_PEAKS {
            let f = &FIGURES[i];
            if hidden && f.seat {
                continue;
            }
            let value = num(&format_sig((f.get)(s), 3));
            whole(
                ui,
                RichText::new(format!("{} {value} {}", name(), f.unit)).small(),
            );
        }
        if !s.warnings.is_empty() {
            let n = s.warnings.len();
            let text = if n == 1 {
                tr("1 warning").to_owned()
            } else {
                trf("{n} warnings", &[("n", &n)])
            };
            whole(ui, RichText::new(text).small().color(theme::warn()));
        }
        let more = if mode == Mode::Phone {
            tr("All figures")
        } else {
            tr("Readout panel")
        };
        ui.spacing_mut().interact_size.y = button_h;
        if ui
            .button(more)
            .on_hover_text(tr("Every peak, comfort figure and natural frequency"))
            .clicked()
        {
            app.set_readout_open(true);
        }
    });
    ui.add_space(2.0);
}

/// Presentation mode's big comfort line: a_w and its class, VDV, the paper's reading.
pub(super) fn comfort_line(app: &mut RideLabApp, ui: &mut Ui) {
    let Some(run) = app.current().cloned() else {
        if let Some(e) = app.run_error() {
            theme::refusal(ui, e);
        }
        return;
    };
    if app.answer_hidden() {
        ui.horizontal_wrapped(|ui| super::class::reveal_button(app, ui));
        return;
    }
    let c = &run.summary.seat_comfort;
    let color = theme::class_color(c.class);
    let big = ui.text_style_height(&egui::TextStyle::Heading);
    ui.horizontal_wrapped(|ui| {
        whole(
            ui,
            RichText::new(trf(
                "Seat: a_w = {aw} m/s² — {class}",
                &[
                    ("aw", &num(&format_sig(c.aw_rms, 3))),
                    ("class", &tr(c.class.label())),
                ],
            ))
            .size(big)
            .strong()
            .color(color),
        );
        whole(
            ui,
            RichText::new(format!("VDV {} m/s^1.75", num(&format_sig(c.vdv, 3))))
                .size(big * 0.85)
                .strong(),
        );
        whole(
            ui,
            RichText::new(trf(
                "(paper's peak reading: {class})",
                &[("class", &tr(c.peak_class.label()))],
            ))
            .color(theme::class_color(c.peak_class)),
        );
    });
}

/// "Δ +1.23 (+4.5 %)".
pub fn delta(now: f64, before: f64) -> String {
    let d = now - before;
    let pct = if before != 0.0 {
        format!(" ({:+.1} %)", 100.0 * d / before)
    } else {
        String::new()
    };
    let sign = if d >= 0.0 { "+" } else { "" };
    num(&format!("Δ {sign}{}{pct}", format_sig(d, 3)))
}
