//! The readout panel while the Record tab shows a record ("Seat on this floor" has its own,
//! [`super::seat_floor::readout`]): the record itself (format, samples,
//! rates, duration, gravity), the vibration and health total values, the model's seat beside
//! the record's vertical axis ("Compare with the model"), per axis a_w with its class, VDV,
//! MTVV, crest factor, peak and mean, and the warnings.

use egui::{RichText, Ui};

use super::{ModelLines, format_label, role_label, shown_mean, sig};
use crate::analysis::comfort::Comfort;
use crate::analysis::record::{self, RecordReport, Role, TriaxialReport};
use crate::analysis::weighting::Weighting;
use crate::app::i18n::{tr, trf};
use crate::app::{RideLabApp, theme};

/// The record's figures in the readout panel (while the Record tab is shown); `false` if no
/// record is open (the panel then shows the run's readout).
pub(in crate::app) fn show(app: &mut RideLabApp, ui: &mut Ui) -> bool {
    if app.record.seat.shown {
        super::seat_floor::readout(app, ui);
        return true;
    }
    if app.record.loaded.is_none() {
        return false;
    }
    if app.record.compare {
        app.refresh_model();
    }
    let view = &app.record;
    let model = view.overlay().and_then(|m| m.as_ref().ok());
    let Some(l) = &view.loaded else {
        return false;
    };
    egui::ScrollArea::vertical()
        .auto_shrink([false, false])
        .show(ui, |ui| {
            ui.add_space(4.0);
            ui.heading(tr("Record readout"));
            ui.add(egui::Label::new(RichText::new(&l.name).strong()).wrap());
            record_info(ui, &l.report);
            ui.add_space(6.0);
            let axes = axes_of(&l.report);
            if let RecordReport::ThreeAxis(r) = &l.report {
                totals_frame(ui, r);
            }
            if let Some(m) = model {
                ui.add_space(4.0);
                let vertical = axes.iter().find(|a| a.1 == Role::Vertical);
                model_frame(ui, m, vertical, l.duration_s);
            }
            ui.add_space(4.0);
            axis_table(ui, &axes);
            let warnings = l.report.warnings();
            if !warnings.is_empty() {
                ui.add_space(6.0);
                ui.label(RichText::new(tr("Warnings")).strong().color(theme::warn()));
                for w in warnings {
                    ui.add(
                        egui::Label::new(
                            RichText::new(crate::app::i18n::say(w)).color(theme::warn()),
                        )
                        .wrap(),
                    );
                }
            }
        });
    true
}

/// One axis of a report: name, role, weighting, figures, mean removed.
type AxisRow<'r> = (String, Role, Weighting, &'r Comfort, f64);

/// A figure of the axis table: how to show it for one axis.
type Cell = fn(&AxisRow<'_>) -> String;

pub(super) fn axes_of(report: &RecordReport) -> Vec<AxisRow<'_>> {
    match report {
        RecordReport::ThreeAxis(r) => record::Axis::ALL
            .into_iter()
            .map(|a| {
                let f = r.axes.get(a);
                (
                    a.to_string(),
                    f.role,
                    f.weighting,
                    &f.comfort,
                    f.offset_removed,
                )
            })
            .collect(),
        RecordReport::Single(r) => vec![(
            r.column.clone(),
            Role::Vertical,
            r.weighting,
            &r.comfort,
            r.offset_removed,
        )],
    }
}

/// Source format, samples, rates, duration, gravity.
fn record_info(ui: &mut Ui, report: &RecordReport) {
    let info = match report {
        RecordReport::ThreeAxis(r) => &r.info,
        RecordReport::Single(r) => &r.info,
    };
    let rate = |hz: f64| format!("{} Hz", sig(hz, 4));
    let mut rows = vec![
        (
            tr("source format"),
            format_label(info.source_format).to_owned(),
        ),
        (tr("samples"), info.samples.to_string()),
        (tr("sample rate"), rate(info.sample_rate_hz)),
        (tr("duration"), format!("{} s", sig(info.duration_s, 4))),
    ];
    if info.analysis_rate_hz > info.sample_rate_hz * 1.001 {
        rows.push((tr("weighted at (upsampled)"), rate(info.analysis_rate_hz)));
    }
    if info.jitter.resampled {
        rows.push((
            tr("step jitter (resampled)"),
            trf(
                "{value} % r.m.s.",
                &[("value", &sig(info.jitter.rms_percent, 2))],
            ),
        ));
    }
    rows.push((
        tr("gravity"),
        if info.gravity_removed {
            tr("removed with the means")
        } else {
            tr("none found")
        }
        .to_owned(),
    ));
    egui::Grid::new("record_info")
        .num_columns(2)
        .spacing([10.0, 2.0])
        .show(ui, |ui| {
            for (label, value) in rows {
                ui.label(RichText::new(label).small());
                ui.label(RichText::new(value).small());
                ui.end_row();
            }
        });
}

/// The vibration total value (classed) and the health total value.
fn totals_frame(ui: &mut Ui, r: &TriaxialReport) {
    egui::Frame::new()
        .stroke(egui::Stroke::new(2.0, theme::class_color(r.class)))
        .inner_margin(8.0)
        .corner_radius(6.0)
        .show(ui, |ui| {
            ui.label(RichText::new(tr("Vibration total value (comfort, k = 1, 1, 1)")).strong());
            ui.label(
                RichText::new(format!(
                    "a_v = {} m/s² — {}",
                    sig(r.vibration_total_value, 4),
                    tr(r.class.label())
                ))
                .size(20.0)
                .strong()
                .color(theme::class_color(r.class)),
            );
            ui.label(trf(
                "Health total value (k = 1.4, 1.4, 1): {value} m/s²",
                &[("value", &sig(r.health_total_value, 4))],
            ));
        });
}

/// Per axis a headline "z (vertical, Wk): a_w = 0.3536 m/s² — not uncomfortable" (in the
/// class's colour), then one table of VDV, MTVV, crest factor, peak and mean by axis.
fn axis_table(ui: &mut Ui, axes: &[AxisRow<'_>]) {
    for (axis, role, w, c, _) in axes {
        ui.add(
            egui::Label::new(
                RichText::new(format!(
                    "{axis} ({}, {}): a_w = {} m/s² — {}",
                    role_label(*role),
                    w.label(),
                    sig(c.aw_rms, 4),
                    tr(c.class.label())
                ))
                .strong()
                .color(theme::class_color(c.class)),
            )
            .wrap(),
        );
    }
    ui.add_space(4.0);
    let rows: [(&str, Cell); 5] = [
        ("VDV [m/s^1.75]", |a| sig(a.3.vdv, 4)),
        ("MTVV (1 s) [m/s²]", |a| sig(a.3.mtvv, 4)),
        (tr("crest factor"), |a| sig(a.3.crest_factor, 3)),
        (tr("peak |a − mean| [m/s²]"), |a| sig(a.3.peak, 4)),
        (tr("mean removed [m/s²]"), |a| shown_mean(a.4)),
    ];
    egui::Grid::new("record_axes")
        .num_columns(1 + axes.len())
        .striped(true)
        .spacing([10.0, 3.0])
        .show(ui, |ui| {
            ui.label("");
            for a in axes {
                ui.label(RichText::new(&a.0).strong());
            }
            ui.end_row();
            for (label, value) in rows {
                ui.label(RichText::new(label).small());
                for a in axes {
                    ui.label(RichText::new(value(a)).monospace());
                }
                ui.end_row();
            }
        });
}

/// The model's seat at the current speed beside the record's vertical axis.
fn model_frame(ui: &mut Ui, m: &ModelLines, vertical: Option<&AxisRow<'_>>, record_s: f64) {
    let c = &m.comfort;
    egui::Frame::new()
        .stroke(egui::Stroke::new(1.5, theme::speeds()[1]))
        .inner_margin(6.0)
        .corner_radius(4.0)
        .show(ui, |ui| {
            ui.add(
                egui::Label::new(
                    RichText::new(trf(
                        "Model seat (Wk) at {speed} km/h, the current speed: a_w = {aw} m/s² — \
                         {class}; VDV {vdv} m/s^1.75; MTVV {mtvv} m/s²",
                        &[
                            ("speed", &sig(m.speed_kmh, 4)),
                            ("aw", &sig(c.aw_rms, 4)),
                            ("class", &tr(c.class.label())),
                            ("vdv", &sig(c.vdv, 4)),
                            ("mtvv", &sig(c.mtvv, 4)),
                        ],
                    ))
                    .color(theme::class_color(c.class)),
                )
                .wrap(),
            );
            if let Some((axis, _, _, rc, _)) = vertical {
                ui.add(
                    egui::Label::new(
                        RichText::new(trf(
                            "Record, vertical axis {axis}: a_w = {aw} m/s², VDV {vdv} m/s^1.75 \
                             over {record} s; the model's run lasts {model} s (VDV grows with \
                             duration)",
                            &[
                                ("axis", axis),
                                ("aw", &sig(rc.aw_rms, 4)),
                                ("vdv", &sig(rc.vdv, 4)),
                                ("record", &sig(record_s, 4)),
                                ("model", &sig(m.duration_s, 3)),
                            ],
                        ))
                        .small(),
                    )
                    .wrap(),
                );
            }
        });
}
