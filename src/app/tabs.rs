//! The other central tabs — the record (`super::record`), seat tuning map, frequency response, modes, animation, about —
//! drawn by [`super::extras`]; their requests ([`ExtrasAction`]) go through the same path
//! as a slider, and the animation shares the plots' time scrubber (`time_s`).

use egui::Ui;

use super::extras::{Extras, ExtrasAction};
use super::i18n::trf;
use super::{RideLabApp, Tab, theme};

/// State of the extra views.
pub type TabViews = Extras;

/// Draws tab `tab`.
pub(super) fn show(app: &mut RideLabApp, tab: Tab, ui: &mut Ui) {
    let vehicle = app.settings.vehicle.clone();
    let scenario = app.settings.scenario.clone();
    match tab {
        Tab::TimeHistories => {}
        Tab::Record => super::record::show(app, ui),
        Tab::TuningMap => {
            let actions = app.tabs.tune_ui(ui, &vehicle, &scenario);
            for a in actions {
                match a {
                    ExtrasAction::SetVehicle { param, value } => {
                        let key = crate::settings::Key::Param(param);
                        if let Err(e) = app.set(key, crate::settings::Value::Number(value)) {
                            app.notice(trf(
                                "Tuning map: {error}",
                                &[("error", &crate::app::i18n::error_text(&e))],
                            ));
                        }
                    }
                }
            }
        }
        Tab::FrequencyResponse => app.tabs.frf_ui(ui, &vehicle, &scenario),
        Tab::Modes => app.tabs.modes_ui(ui, &vehicle),
        Tab::Animation => match app.current().cloned() {
            Some(run) => {
                let mut t = app.time_s;
                app.tabs.car.marks = super::extras::ContactMarks::of(&run.summary);
                app.tabs.car_ui(ui, &vehicle, &run.response, &mut t);
                app.set_time_s(t);
            }
            None => {
                let msg = app
                    .run_error()
                    .map(|e| {
                        trf(
                            "No run to animate — {error}",
                            &[("error", &crate::app::i18n::error_text(e))],
                        )
                    })
                    .unwrap_or_default();
                ui.colored_label(theme::error(), msg);
            }
        },
        Tab::About => app.tabs.about_ui(ui),
    }
}
