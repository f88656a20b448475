//! The left panel: the inputs, grouped and collapsible, each with its unit, a slider and a
//! typed field, a "Reset" per group and "Paper defaults" at the top. Every change goes
//! through [`RideLabApp::set_value`]; a refusal is shown in red under its group.

use egui::{CollapsingHeader, RichText, Slider, SliderClamping, TextEdit, Ui};

use super::{ResetScope, RideLabApp, format_sig, theme};
use crate::model::vehicle::{Group, PARAMETERS};
use crate::road::{Coherence, IsoClass, RoadKind, Side};

/// Width of the name column.
const NAME_W: f32 = 140.0;
/// Width of a typed field.
const FIELD_W: f32 = 90.0;

/// Draws the panel.
pub(super) fn show(app: &mut RideLabApp, ui: &mut Ui) {
    egui::ScrollArea::vertical()
        .auto_shrink([false, false])
        .show(ui, |ui| {
            ui.add_space(4.0);
            ui.horizontal(|ui| {
                if ui
                    .button(RichText::new("Paper defaults").strong())
                    .on_hover_text("Table I of the paper, paper road 1 at 60 km/h, automatic dt")
                    .clicked()
                {
                    app.reset_all();
                }
                ui.label(RichText::new("Drag a slider or type a value, then Enter.").small());
            });
            ui.add_space(4.0);
            let groups = [
                (Group::Seat, "Seat", true),
                (Group::Front, "Front suspension", true),
                (Group::Rear, "Rear suspension", true),
                (Group::Tyres, "Tyres", false),
                (Group::Masses, "Masses and inertias", false),
                (Group::Geometry, "Geometry (where the seat sits)", false),
            ];
            for (group, title, open) in groups {
                CollapsingHeader::new(RichText::new(title).strong())
                    .id_salt(title)
                    .default_open(open)
                    .show(ui, |ui| vehicle_group(app, ui, group));
            }
            CollapsingHeader::new(RichText::new("Road").strong())
                .id_salt("road")
                .default_open(true)
                .show(ui, |ui| road_group(app, ui));
            CollapsingHeader::new(RichText::new("Speed").strong())
                .id_salt("speed")
                .default_open(true)
                .show(ui, |ui| speed_group(app, ui));
            CollapsingHeader::new(RichText::new("Advanced (integrator)").strong())
                .id_salt("advanced")
                .default_open(false)
                .show(ui, |ui| advanced_group(app, ui));
        });
}

fn vehicle_group(app: &mut RideLabApp, ui: &mut Ui, group: Group) {
    let infos: Vec<_> = PARAMETERS.iter().filter(|p| p.group == group).collect();
    egui::Grid::new(("vgrid", format!("{group:?}")))
        .num_columns(4)
        .spacing([8.0, 6.0])
        .show(ui, |ui| {
            for info in &infos {
                number_row(
                    app,
                    ui,
                    info.name,
                    info.unit,
                    info.meaning,
                    Some((info.range, info.log)),
                );
                ui.end_row();
            }
        });
    let names: Vec<&str> = infos.iter().map(|p| p.name).collect();
    if group == Group::Geometry {
        let v = &app.settings.vehicle;
        ui.label(
            RichText::new(format!(
                "Wheelbase {} m, track {} m. The seat must sit between the axles and the wheels.",
                format_sig(v.wheelbase(), 4),
                format_sig(v.l_left + v.l_right, 4)
            ))
            .small(),
        );
    }
    errors_for(app, ui, &names);
    if ui.button(format!("Reset {}", group_title(group))).clicked() {
        app.reset(ResetScope::Vehicle(group));
    }
}

fn group_title(g: Group) -> &'static str {
    match g {
        Group::Seat => "seat",
        Group::Front => "front suspension",
        Group::Rear => "rear suspension",
        Group::Tyres => "tyres",
        Group::Masses => "masses",
        Group::Geometry => "geometry",
    }
}

/// One row: name (hover: meaning), slider (if a range is given), typed field, unit.
fn number_row(
    app: &mut RideLabApp,
    ui: &mut Ui,
    name: &str,
    unit: &str,
    meaning: &str,
    slider: Option<((f64, f64), bool)>,
) {
    let label = name_label(ui, name, meaning);
    let current: f64 = app
        .settings
        .get(name)
        .and_then(|t| t.parse().ok())
        .unwrap_or(f64::NAN);
    match slider {
        Some(((lo, hi), log)) if current.is_finite() => {
            let mut v = current;
            let r = ui
                .add(
                    Slider::new(&mut v, lo..=hi)
                        .logarithmic(log)
                        .clamping(SliderClamping::Never)
                        .show_value(false),
                )
                .accessible_name(format!("{name} slider"))
                .on_hover_text(format!("{meaning} ({lo} … {hi} {unit})"));
            if r.changed() && v != current {
                // Refusals are shown under the group.
                let _ = app.set_number(name, v);
            }
        }
        _ => {
            ui.label("");
        }
    }
    text_field(app, ui, name, label.id, FIELD_W);
    ui.label(RichText::new(unit).small());
}

/// The name of a setting, left-aligned in a fixed-width cell, its meaning on hover.
fn name_label(ui: &mut Ui, name: &str, meaning: &str) -> egui::Response {
    ui.allocate_ui_with_layout(
        egui::vec2(NAME_W, 22.0),
        egui::Layout::left_to_right(egui::Align::Center),
        |ui| {
            ui.set_min_width(NAME_W);
            ui.label(RichText::new(name).monospace().strong())
        },
    )
    .inner
    .on_hover_text(meaning)
}

/// A typed field for setting `name`: shows the value; while focused holds the text being
/// typed; commits on Enter or when focus leaves (or at once when an assistive technology
/// sets the whole value).
fn text_field(app: &mut RideLabApp, ui: &mut Ui, name: &str, label: egui::Id, width: f32) {
    let shown = app
        .settings
        .get(name)
        .map(|t| super::display_value(&t))
        .unwrap_or_default();
    let mut text = app.edits.get(name).cloned().unwrap_or(shown);
    let r = ui
        .add_sized(
            [width, 22.0],
            TextEdit::singleline(&mut text).id_salt(("field", name)),
        )
        .labelled_by(label);
    if r.changed() {
        app.edits.insert(name.to_owned(), text.clone());
    }
    let commit = r.lost_focus() || (r.changed() && !r.has_focus());
    if commit {
        if let Some(t) = app.edits.remove(name) {
            let _ = app.set_value(name, t.trim());
        }
    } else if !r.has_focus() {
        app.edits.remove(name);
    }
}

/// The refusals of the inputs `names`, in red.
fn errors_for(app: &RideLabApp, ui: &mut Ui, names: &[&str]) {
    for n in names {
        if let Some(msg) = app.field_errors.get(*n) {
            ui.add(egui::Label::new(RichText::new(msg.as_str()).color(theme::ERROR)).wrap());
        }
    }
}

/// Slider range, log flag, unit and meaning of a numeric road setting (interface only; the
/// engine's checks decide what is valid).
fn road_setting_info(kind: RoadKind, name: &str) -> Option<((f64, f64), bool, &'static str)> {
    Some(match name {
        "road_start" => ((0.0, 50.0), false, "where the first feature begins"),
        "bump_height" if kind == RoadKind::Pothole => ((0.0, 0.3), false, "pothole depth"),
        "bump_height" if kind == RoadKind::Step => {
            ((-0.3, 0.3), false, "step height (negative: step down)")
        }
        "bump_height" => ((-0.3, 0.3), false, "first bump height (negative: a dip)"),
        "bump_width" if kind == RoadKind::Step => ((0.01, 5.0), true, "length of the ramp"),
        "bump_width" => ((0.05, 5.0), true, "first bump width"),
        "bump2_height" => ((-0.3, 0.3), false, "second bump height (0: none)"),
        "bump2_width" => ((0.05, 5.0), true, "second bump width"),
        "bump_spacing" => ((0.0, 50.0), false, "gap from the end of the first bump"),
        "amplitude" => ((0.0, 0.1), false, "sine amplitude"),
        "wavelength" => ((0.1, 50.0), true, "sine wavelength"),
        "road_length" => ((1.0, 1000.0), true, "length of the stretch"),
        _ => return None,
    })
}

fn road_group(app: &mut RideLabApp, ui: &mut Ui) {
    let kind = app.settings.scenario.road.kind;
    ui.horizontal(|ui| {
        let label = ui.label("profile");
        let mut chosen = None;
        egui::ComboBox::from_id_salt("road_kind")
            .selected_text(kind.name())
            .width(140.0)
            .show_ui(ui, |ui| {
                for k in RoadKind::ALL {
                    if k == RoadKind::Measured && kind != RoadKind::Measured {
                        continue;
                    }
                    if ui
                        .selectable_label(k == kind, format!("{} — {}", k.name(), k.description()))
                        .clicked()
                    {
                        chosen = Some(k);
                    }
                }
            })
            .response
            .labelled_by(label.id);
        if let Some(k) = chosen
            && k != kind
        {
            let _ = app.set_value("road", k.name());
        }
    });
    ui.label(RichText::new(kind.description()).small().italics());
    let names: Vec<&'static str> = app.settings.scenario.road.setting_names().to_vec();
    egui::Grid::new("road_grid")
        .num_columns(4)
        .spacing([8.0, 6.0])
        .show(ui, |ui| {
            for name in &names {
                if let Some((range, log, meaning)) = road_setting_info(kind, name) {
                    number_row(app, ui, name, "m", meaning, Some((range, log)));
                } else {
                    choice_row(app, ui, name);
                }
                ui.end_row();
            }
        });
    if kind == RoadKind::Measured {
        let n = app
            .settings
            .scenario
            .road
            .measured
            .as_ref()
            .map_or(0, |m| m.x.len());
        ui.label(format!("Measured profile: {n} points."));
    }
    let mut names_err = names.clone();
    names_err.push("road");
    errors_for(app, ui, &names_err);
    ui.horizontal(|ui| {
        if ui.button("Reset road").clicked() {
            app.reset(ResetScope::Road);
        }
        if ui
            .button("Open road CSV…")
            .on_hover_text("A measured profile: lines x,z_left[,z_right] in metres")
            .clicked()
        {
            app.outbox.push(super::PlatformRequest::OpenFile);
        }
    });
}

/// A row for a setting with a fixed set of values (side, ISO class, coherence) or a
/// free text (seed).
fn choice_row(app: &mut RideLabApp, ui: &mut Ui, name: &str) {
    let options: Vec<&'static str> = match name {
        "side" => Side::ALL.iter().map(|s| s.name()).collect(),
        "iso_class" => IsoClass::ALL.iter().map(|c| c.name()).collect(),
        "coherence" => vec![Coherence::Coherent.name(), Coherence::Independent.name()],
        _ => Vec::new(),
    };
    let meaning = match name {
        "side" => "which wheel track the feature lies on",
        "iso_class" => "ISO 8608 roughness class, A (very good) to H (very poor)",
        "coherence" => "same profile under both tracks, or independent",
        "seed" => "random road seed (whole number)",
        _ => "",
    };
    let label = name_label(ui, name, meaning);
    let current = app.settings.get(name).unwrap_or_default();
    if options.is_empty() {
        ui.label("");
        text_field(app, ui, name, label.id, FIELD_W);
        ui.label("");
        return;
    }
    let mut chosen = None;
    egui::ComboBox::from_id_salt(("choice", name))
        .selected_text(current.clone())
        .show_ui(ui, |ui| {
            for o in &options {
                if ui.selectable_label(*o == current, *o).clicked() {
                    chosen = Some(*o);
                }
            }
        })
        .response
        .labelled_by(label.id);
    if let Some(o) = chosen
        && o != current
    {
        let _ = app.set_value(name, o);
    }
    ui.label("");
    ui.label("");
}

fn speed_group(app: &mut RideLabApp, ui: &mut Ui) {
    egui::Grid::new("speed_grid")
        .num_columns(4)
        .spacing([8.0, 6.0])
        .show(ui, |ui| {
            number_row(
                app,
                ui,
                "speed_kmh",
                "km/h",
                "vehicle speed, constant",
                Some(((10.0, 200.0), false)),
            );
            ui.end_row();
        });
    errors_for(app, ui, &["speed_kmh"]);
    if ui.button("Reset speed").clicked() {
        app.reset(ResetScope::Speed);
    }
}

fn advanced_group(app: &mut RideLabApp, ui: &mut Ui) {
    egui::Grid::new("adv_grid")
        .num_columns(4)
        .spacing([8.0, 6.0])
        .show(ui, |ui| {
            for (name, unit, meaning) in [
                (
                    "dt",
                    "s",
                    "time step: auto (50 steps per shortest period and road feature) or a value",
                ),
                (
                    "duration",
                    "s",
                    "simulated time: auto (rear axle clears the road + 3 s) or a value",
                ),
            ] {
                let label = name_label(ui, name, meaning);
                let is_auto = app.settings.get(name).as_deref() == Some("auto");
                let mut auto = is_auto;
                let r = ui.checkbox(&mut auto, "auto");
                if r.changed() {
                    let value = if auto {
                        "auto".to_owned()
                    } else {
                        // Start from the value the automatic choice used.
                        app.current()
                            .map(|run| {
                                if name == "dt" {
                                    run.plan.dt
                                } else {
                                    run.plan.duration
                                }
                            })
                            .map_or_else(|| "0.001".to_owned(), |v| format_sig(v, 4))
                    };
                    let _ = app.set_value(name, &value);
                }
                text_field(app, ui, name, label.id, FIELD_W);
                ui.label(RichText::new(unit).small());
                ui.end_row();
            }
            number_row(
                app,
                ui,
                "gamma",
                "",
                "Newmark γ (½: average acceleration; > ½ adds numerical damping)",
                Some(((0.5, 1.0), false)),
            );
            ui.end_row();
            number_row(
                app,
                ui,
                "beta",
                "",
                "Newmark β (¼: average acceleration, unconditionally stable)",
                Some(((0.01, 0.5), false)),
            );
            ui.end_row();
        });
    if let Some(run) = app.current() {
        ui.label(
            RichText::new(format!(
                "This run: dt = {} s{}, {} steps, {} s simulated.",
                format_sig(run.plan.dt, 4),
                if run.plan.auto_dt { " (auto)" } else { "" },
                run.plan.steps,
                format_sig(run.plan.duration, 4)
            ))
            .small(),
        );
    }
    errors_for(app, ui, &["dt", "duration", "gamma", "beta"]);
    if ui.button("Reset integrator").clicked() {
        app.reset(ResetScope::Advanced);
    }
}
