//! The notice above the time histories when a wheel leaves the road: with the paper's linear
//! tyre, where the curves stop being physical and a one-click switch to the lift-off tyre (or
//! to compare, the linear run pinned first); with lift-off, how long each wheel flew. Its
//! three forms fit the full grid, a phone's column and presentation mode's one row.

use egui::{RichText, Ui};

use super::RideLabApp;
use super::format::{format_sig, text_width};
use super::i18n::{num, tr, trf};
use super::runs::RunData;
use super::theme;
use crate::model::contact::TyreContact;
use crate::model::vehicle::DOF_NAMES;
use crate::settings::{Key, Value};

/// Above the plots: with the paper's linear tyre, where a wheel would leave the road (the
/// curves after it are not physical) and a one-click switch to the lift-off model — or to
/// compare, the linear run pinned as the baseline first; with lift-off, how long each wheel
/// flew.
pub(super) fn contact_notice(app: &mut RideLabApp, ui: &mut Ui, run: &RunData, form: NoticeForm) {
    let s = &run.summary;
    let Some(first) = s.first_liftoff_s else {
        return;
    };
    let flights: Vec<String> = (0..4)
        .filter(|&i| *s.airborne_s.get(i) > 0.0)
        .map(|i| {
            format!(
                "{} {} s",
                DOF_NAMES[4 + i],
                num(&format_sig(*s.airborne_s.get(i), 2))
            )
        })
        .collect();
    if s.tyre_contact == TyreContact::Liftoff {
        ui.label(
            RichText::new(trf(
                "Lift-off model: a wheel first leaves the road at {time} s; time in the air: \
                 {flights}.",
                &[
                    ("time", &num(&format_sig(first, 3))),
                    ("flights", &flights.join(", ")),
                ],
            ))
            .small(),
        );
        return;
    }
    let mut switch = None;
    let (text, leave, compare) = notice_words(form, first, &flights);
    theme::notice_frame().show(ui, |ui| {
        // One row only where the text and both buttons fit on it (else two rows).
        let one_row = form == NoticeForm::OneRow && fits_one_row(ui, &text, leave, compare);
        let text = RichText::new(&text).color(theme::text());
        let buttons = |ui: &mut Ui, switch: &mut Option<bool>| {
            if ui
                .button(leave)
                .on_hover_text(tr("tyre_contact = liftoff: the tyre only pushes"))
                .clicked()
            {
                *switch = Some(false);
            }
            if ui
                .button(compare)
                .on_hover_text(tr("The linear run stays drawn dashed as the baseline"))
                .clicked()
            {
                *switch = Some(true);
            }
        };
        if one_row {
            ui.horizontal(|ui| {
                ui.add(egui::Label::new(text).extend());
                buttons(ui, &mut switch);
            });
        } else {
            ui.add(egui::Label::new(text).wrap());
            ui.horizontal_wrapped(|ui| buttons(ui, &mut switch));
        }
    });
    if let Some(pin) = switch {
        if pin {
            app.pin_baseline();
        }
        let _ = app.set(Key::TyreContact, Value::TyreContact(TyreContact::Liftoff));
    }
}

/// The notice's text and its two buttons' labels in `form`.
fn notice_words(
    form: NoticeForm,
    first: f64,
    flights: &[String],
) -> (String, &'static str, &'static str) {
    let compact = form != NoticeForm::Full;
    let time = num(&format_sig(first, 3));
    let text = if form == NoticeForm::OneRow {
        trf(
            "Not physical after {time} s: the paper's tyre pulls the wheels back.",
            &[("time", &time)],
        )
    } else if compact {
        trf(
            "Not physical after {time} s: the paper's linear tyre pulls the wheels back onto the \
             road.",
            &[("time", &time)],
        )
    } else {
        trf(
            "The paper's linear tyre pulls the wheels back onto the road: from {time} s a real \
             wheel would be off it ({flights}), so the curves after that are not physical.",
            &[("time", &time), ("flights", &flights.join(", "))],
        )
    };
    let (leave, compare) = if compact {
        (tr("Let them leave the road"), tr("Pin, then switch"))
    } else {
        (
            tr("Let the wheels leave the road"),
            tr("Compare: pin this run, then switch"),
        )
    };
    (text, leave, compare)
}

/// Whether `text` and buttons `a` and `b` fit on one row of `ui`.
fn fits_one_row(ui: &Ui, text: &str, a: &str, b: &str) -> bool {
    let width = |t: &str, style| text_width(ui, t, style);
    let pad = 2.0 * ui.spacing().button_padding.x + ui.spacing().item_spacing.x;
    width(text, egui::TextStyle::Body)
        + width(a, egui::TextStyle::Button)
        + width(b, egui::TextStyle::Button)
        + 2.0 * pad
        + ui.spacing().item_spacing.x
        <= ui.available_width()
}

/// How much room the linear tyre's notice takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum NoticeForm {
    /// Above the plots: the wheels' times off the road and the two buttons.
    Full,
    /// A phone's column, under the seat's plot: two short lines, two short buttons on one row
    /// (the wheels' times are in the readout's warnings).
    Short,
    /// Presentation mode: the short text and its buttons on one row, the plots keep the room.
    OneRow,
}
