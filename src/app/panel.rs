//! The controls (a side panel, or the phone's sheet): the inputs, grouped and collapsible,
//! each with its unit, a slider and a typed field, a "Reset" per group and "Paper defaults" at
//! the top; the speed first. Every change goes through [`RideLabApp::set`] with a typed key
//! and value; a refusal is shown in red under its group.
//!
//! A panel wide enough ([`GRID_FROM`]) lays each input out on one grid row (name, slider,
//! field, unit); a narrower one (phone, laptop) stacks it: name, field and unit, then the
//! slider across the whole width, so that a finger has room.

use egui::{CollapsingHeader, RichText, Slider, SliderClamping, TextEdit, Ui};

use super::class::PanelGroup;
use super::format::{display_value, format_sig};
use super::i18n::{labels, num, parse_text, tr, trf};
use super::{ResetScope, RideLabApp, theme};
use crate::model::contact::TyreContact;
use crate::model::vehicle::{Group, PARAMETERS};
use crate::road::{Coherence, IsoClass, RoadKind, RoadParam, Side};
use crate::settings::{Key, Value};

/// Width of the name column.
const NAME_W: f32 = 140.0;
/// Width of the name when the rows are stacked.
const NAME_W_STACKED: f32 = 120.0;
/// Width of a typed field.
const FIELD_W: f32 = 90.0;
/// Narrowest panel (points) that lays an input out on one grid row.
pub const GRID_FROM: f32 = 430.0;

/// Lays rows out in a four-column grid, or one under the other when `stacked`.
fn rows<R>(
    stacked: bool,
    ui: &mut Ui,
    id: impl egui::AsIdSalt,
    add: impl FnOnce(&mut Ui) -> R,
) -> R {
    if stacked {
        ui.vertical(add).inner
    } else {
        egui::Grid::new(id)
            .num_columns(4)
            .spacing([8.0, 6.0])
            .show(ui, add)
            .inner
    }
}

/// An empty grid cell (nothing when stacked).
fn filler(app: &RideLabApp, ui: &mut Ui) {
    if !app.layout.stacked_rows {
        ui.label("");
    }
}

/// Draws the panel.
pub(super) fn show(app: &mut RideLabApp, ui: &mut Ui) {
    egui::ScrollArea::vertical()
        .id_salt("ridelab_controls_scroll")
        .auto_shrink([false, false])
        .show(ui, |ui| {
            app.layout.stacked_rows = ui.available_width() < GRID_FROM;
            ui.add_space(4.0);
            let restricted = app.controls_restricted();
            ui.horizontal_wrapped(|ui| {
                if (restricted || app.reveal_mode())
                    && app.active_lesson().is_some()
                    && ui
                        .button(RichText::new(tr("Whole panel")).strong())
                        .on_hover_text(tr(
                            "Leave the lesson: every control again, the figures shown",
                        ))
                        .clicked()
                {
                    app.leave_lesson();
                }
                if !restricted
                    && ui
                        .button(RichText::new(tr("Paper defaults")).strong())
                        .on_hover_text(tr(
                            "Table I of the paper, paper road 1 at 60 km/h, automatic dt",
                        ))
                        .clicked()
                {
                    app.reset_all();
                }
                ui.label(RichText::new(tr("Drag a slider or type a value, then Enter.")).small());
            });
            ui.add_space(4.0);
            if app.group_shown(PanelGroup::Speed) {
                CollapsingHeader::new(RichText::new(tr("Speed")).strong())
                    .id_salt("speed")
                    .default_open(true)
                    .show(ui, |ui| speed_group(app, ui));
            }
            // The model choice beyond the paper, near the top where it is seen.
            if app.group_shown(PanelGroup::Contact) {
                CollapsingHeader::new(RichText::new(tr("Tyre contact and end stops")).strong())
                    .id_salt("contact")
                    .default_open(true)
                    .show(ui, |ui| contact_group(app, ui));
            }
            let groups = [
                (Group::Seat, "Seat", tr("Seat"), true),
                (
                    Group::Front,
                    "Front suspension",
                    tr("Front suspension"),
                    true,
                ),
                (Group::Rear, "Rear suspension", tr("Rear suspension"), true),
                (Group::Tyres, "Tyres", tr("Tyres"), false),
                (
                    Group::Masses,
                    "Masses and inertias",
                    tr("Masses and inertias"),
                    false,
                ),
                (
                    Group::Geometry,
                    "Geometry (where the seat sits)",
                    tr("Geometry (where the seat sits)"),
                    false,
                ),
            ];
            for (group, salt, title, open) in groups {
                if !app.group_shown(PanelGroup::Vehicle(group)) {
                    continue;
                }
                CollapsingHeader::new(RichText::new(title).strong())
                    .id_salt(salt)
                    .default_open(open || restricted)
                    .show(ui, |ui| vehicle_group(app, ui, group));
            }
            if app.group_shown(PanelGroup::Road) {
                CollapsingHeader::new(RichText::new(tr("Road")).strong())
                    .id_salt("road")
                    .default_open(true)
                    .show(ui, |ui| road_group(app, ui));
            }
            if app.group_shown(PanelGroup::Advanced) {
                CollapsingHeader::new(RichText::new(tr("Advanced (integrator)")).strong())
                    .id_salt("advanced")
                    // (Open when a class link shows only some controls: they are what it is about.)
                    .default_open(restricted)
                    .show(ui, |ui| advanced_group(app, ui));
            }
        });
}

fn vehicle_group(app: &mut RideLabApp, ui: &mut Ui, group: Group) {
    let infos: Vec<_> = PARAMETERS.iter().filter(|p| p.group == group).collect();
    rows(
        app.layout.stacked_rows,
        ui,
        ("vgrid", format!("{group:?}")),
        |ui| {
            for info in &infos {
                number_row(
                    app,
                    ui,
                    Key::Param(info.param),
                    info.unit,
                    info.meaning,
                    Some((info.range, info.log)),
                );
                ui.end_row();
            }
        },
    );
    let names: Vec<Key> = infos.iter().map(|p| Key::Param(p.param)).collect();
    if group == Group::Geometry {
        let v = &app.settings.vehicle;
        ui.label(
            RichText::new(trf(
                "Wheelbase {wheelbase} m, track {track} m. The seat must sit between the axles and the wheels.",
                &[
                    ("wheelbase", &num(&format_sig(v.wheelbase(), 4))),
                    ("track", &num(&format_sig(v.l_left + v.l_right, 4))),
                ],
            ))
            .small(),
        );
    }
    errors_for(app, ui, &names);
    if !app.controls_restricted() && ui.button(group_reset(group)).clicked() {
        app.reset(ResetScope::Vehicle(group));
    }
}

fn group_reset(g: Group) -> &'static str {
    match g {
        Group::Seat => tr("Reset seat"),
        Group::Front => tr("Reset front suspension"),
        Group::Rear => tr("Reset rear suspension"),
        Group::Tyres => tr("Reset tyres"),
        Group::Masses => tr("Reset masses"),
        Group::Geometry => tr("Reset geometry"),
    }
}

/// One row: name (hover: meaning), slider (if a range is given), typed field, unit; stacked:
/// name, field and unit, then the slider across the width.
fn number_row(
    app: &mut RideLabApp,
    ui: &mut Ui,
    key: Key,
    unit: &str,
    meaning: &str,
    slider: Option<((f64, f64), bool)>,
) {
    if !app.control_shown(key) {
        return;
    }
    if app.layout.stacked_rows {
        ui.horizontal(|ui| {
            let label = name_label(app, ui, key, meaning);
            text_field(app, ui, key, label.id, FIELD_W);
            ui.label(RichText::new(unit).small());
        });
        if slider.is_some() {
            ui.scope(|ui| {
                ui.spacing_mut().slider_width = (ui.available_width() - 12.0).max(80.0);
                slider_widget(app, ui, key, unit, meaning, slider);
            });
        }
        ui.add_space(4.0);
        return;
    }
    let label = name_label(app, ui, key, meaning);
    slider_widget(app, ui, key, unit, meaning, slider);
    text_field(app, ui, key, label.id, FIELD_W);
    ui.label(RichText::new(unit).small());
}

/// The slider of setting `key` over `slider`'s range (an empty cell without one).
fn slider_widget(
    app: &mut RideLabApp,
    ui: &mut Ui,
    key: Key,
    unit: &str,
    meaning: &str,
    slider: Option<((f64, f64), bool)>,
) {
    let name = key.name();
    let current: f64 = app
        .settings
        .get(key)
        .and_then(Value::as_number)
        .unwrap_or(f64::NAN);
    match slider {
        Some(((lo, hi), log)) if current.is_finite() => {
            let mut v = current;
            let r = ui
                .add_enabled(
                    !app.control_locked(key),
                    Slider::new(&mut v, lo..=hi)
                        .logarithmic(log)
                        .clamping(SliderClamping::Never)
                        .show_value(false),
                )
                .accessible_name(format!("{name} slider"))
                .on_hover_text(format!(
                    "{} ({} … {} {unit})",
                    labels::hover(key, meaning),
                    num(&lo.to_string()),
                    num(&hi.to_string())
                ));
            // A screen reader says the value with its unit ("8000 N/m": aria-valuetext) and
            // what the slider is, in words ("Seat stiffness (k_p)").
            let said = format!("{} {unit}", num(&super::format::format_sig(current, 6)));
            let words = match labels::symbol(key) {
                "" => labels::word(key).to_owned(),
                sym => format!("{} ({sym})", labels::word(key)),
            };
            r.ctx.accesskit_node_builder(r.id, |b| {
                b.set_value(said.trim_end());
                b.set_description(words);
            });
            if r.changed() && v != current {
                // Refusals are shown under the group.
                let _ = app.set(key, Value::Number(v));
            }
        }
        _ => filler(app, ui),
    }
}

/// A setting in words ("Seat stiffness"), with its canonical name (`k_seat`) in small type
/// under it, left-aligned in a fixed-width cell; the paper's symbol and the meaning on hover.
/// The returned label (the canonical name) names the setting's field, the same in every
/// language; the field's description says it in words.
fn name_label(app: &RideLabApp, ui: &mut Ui, key: Key, meaning: &str) -> egui::Response {
    let w = if app.layout.stacked_rows {
        NAME_W_STACKED
    } else {
        NAME_W
    };
    // The words laid out first, so that the cell is as tall as they and the name under them
    // (a three-line label centred in a one-line cell ran into the next row).
    let words = egui::WidgetText::from(fitted_words(ui, labels::word(key), w)).into_galley(
        ui,
        Some(egui::TextWrapMode::Wrap),
        w,
        egui::TextStyle::Body,
    );
    let name_h = ui.text_style_height(&egui::TextStyle::Small);
    let h = ui
        .spacing()
        .interact_size
        .y
        .max(22.0)
        .max(words.size().y + name_h);
    ui.allocate_ui_with_layout(
        egui::vec2(w, h),
        egui::Layout::left_to_right(egui::Align::Center),
        |ui| {
            ui.set_min_width(w);
            ui.vertical(|ui| {
                ui.spacing_mut().item_spacing.y = 0.0;
                ui.add(egui::Label::new(words));
                ui.label(RichText::new(key.name()).monospace().small().weak())
            })
            .inner
        },
    )
    .inner
    .on_hover_text(labels::hover(key, meaning))
}

/// A setting's words in bold, in a smaller size where the longest word would not fit `width`
/// (a German compound such as "Endanschlagsteifigkeit"): wrapped between words, never inside
/// one, down to 70 % of the body size.
fn fitted_words(ui: &Ui, words: &str, width: f32) -> RichText {
    let text = RichText::new(words).strong();
    let longest = words
        .split_whitespace()
        .map(|word| super::format::text_width(ui, word, egui::TextStyle::Body))
        .fold(0.0, f32::max);
    if longest <= width {
        return text;
    }
    let size = egui::TextStyle::Body.resolve(ui.style()).size;
    // A little under the exact ratio: the label's own layout rounds glyph positions.
    text.size((size * 0.98 * width / longest).max(size * 0.7))
}

/// A typed field for setting `name`: shows the value; while focused holds the text being
/// typed; commits on Enter or when focus leaves (or at once when an assistive technology
/// sets the whole value).
fn text_field(app: &mut RideLabApp, ui: &mut Ui, key: Key, label: egui::Id, width: f32) {
    let shown = app
        .settings
        .get(key)
        .map(|v| num(&display_value(v, key)))
        .unwrap_or_default();
    let mut text = app.edits.get(&key).cloned().unwrap_or(shown);
    let size = [width, ui.spacing().interact_size.y.max(22.0)];
    let field = TextEdit::singleline(&mut text).id_salt(("field", key.name()));
    // (A locked control in a disabled scope; the ordinary one as before, no scope in the grid.)
    let r = if app.control_locked(key) {
        ui.add_enabled_ui(false, |ui| ui.add_sized(size, field))
            .inner
    } else {
        ui.add_sized(size, field)
    }
    .labelled_by(label);
    r.ctx
        .accesskit_node_builder(r.id, |b| b.set_description(labels::word(key)));
    if r.changed() {
        app.edits.insert(key, text.clone());
    }
    let commit = r.lost_focus() || (r.changed() && !r.has_focus());
    if commit {
        if let Some(t) = app.edits.remove(&key) {
            // Text typed by the user: parsed here, at the edge.
            let _ = key
                .value(parse_text(t.trim()).as_str())
                .map_err(|e| app.refuse(key, &e))
                .and_then(|v| app.set(key, v).map_err(drop));
        }
    } else if !r.has_focus() {
        app.edits.remove(&key);
    }
}

/// The refusals of the inputs `keys`, in red.
fn errors_for(app: &RideLabApp, ui: &mut Ui, keys: &[Key]) {
    for k in keys {
        if let Some(msg) = app.field_errors.get(k) {
            ui.add(egui::Label::new(RichText::new(msg.as_str()).color(theme::error())).wrap());
        }
    }
}

/// Slider range, log flag and meaning of a numeric road setting (interface only; the
/// engine's checks decide what is valid).
fn road_setting_info(kind: RoadKind, p: RoadParam) -> Option<((f64, f64), bool, &'static str)> {
    use RoadParam as R;
    Some(match p {
        R::RoadStart => ((0.0, 50.0), false, tr("where the first feature begins")),
        R::BumpHeight if kind == RoadKind::Pothole => ((0.0, 0.3), false, tr("pothole depth")),
        R::BumpHeight if kind == RoadKind::Step => {
            ((-0.3, 0.3), false, tr("step height (negative: step down)"))
        }
        R::BumpHeight => (
            (-0.3, 0.3),
            false,
            tr("first bump height (negative: a dip)"),
        ),
        R::BumpWidth if kind == RoadKind::Step => ((0.01, 5.0), true, tr("length of the ramp")),
        R::BumpWidth => ((0.05, 5.0), true, tr("first bump width")),
        R::Bump2Height => ((-0.3, 0.3), false, tr("second bump height (0: none)")),
        R::Bump2Width => ((0.05, 5.0), true, tr("second bump width")),
        R::BumpSpacing => ((0.0, 50.0), false, tr("gap from the end of the first bump")),
        R::Amplitude => ((0.0, 0.1), false, tr("sine amplitude")),
        R::Wavelength => ((0.1, 50.0), true, tr("sine wavelength")),
        R::RoadLength => ((1.0, 1000.0), true, tr("length of the stretch")),
        R::Side | R::IsoClass | R::Seed | R::Coherence => return None,
    })
}

fn road_group(app: &mut RideLabApp, ui: &mut Ui) {
    let kind = app.settings.scenario.road.kind;
    let road_locked = app.control_locked(Key::Road);
    ui.horizontal(|ui| {
        if !app.control_shown(Key::Road) {
            return;
        }
        if road_locked {
            ui.disable();
        }
        let label = ui.label(tr("profile"));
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
                        .selectable_label(
                            k == kind,
                            format!("{} — {}", k.name(), tr(k.description())),
                        )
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
            let _ = app.set(Key::Road, Value::Road(k));
        }
    });
    ui.label(RichText::new(tr(kind.description())).small().italics());
    let params: Vec<RoadParam> = app.settings.scenario.road.settings().to_vec();
    rows(app.layout.stacked_rows, ui, "road_grid", |ui| {
        for p in &params {
            let key = Key::RoadParam(*p);
            if let Some((range, log, meaning)) = road_setting_info(kind, *p) {
                number_row(app, ui, key, "m", meaning, Some((range, log)));
            } else {
                choice_row(app, ui, key);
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
        ui.label(trf("Measured profile: {n} points.", &[("n", &n)]));
    }
    let mut keys: Vec<Key> = params.iter().map(|p| Key::RoadParam(*p)).collect();
    keys.push(Key::Road);
    errors_for(app, ui, &keys);
    ui.horizontal(|ui| {
        if app.controls_restricted() {
            return;
        }
        if ui.button(tr("Reset road")).clicked() {
            app.reset(ResetScope::Road);
        }
        if ui
            .button(tr("Open road CSV…"))
            .on_hover_text(tr("A measured profile: lines x,z_left[,z_right] in metres"))
            .clicked()
        {
            app.outbox.push(super::PlatformRequest::OpenFile);
        }
    });
}

/// The values of a setting with a fixed set of them (side, ISO class, coherence, tyre
/// contact), with their labels; empty for a free value (the seed).
fn options(key: Key) -> Vec<(Value, &'static str)> {
    match key {
        Key::RoadParam(RoadParam::Side) => Side::ALL
            .iter()
            .map(|s| (Value::Side(*s), s.name()))
            .collect(),
        Key::RoadParam(RoadParam::IsoClass) => IsoClass::ALL
            .iter()
            .map(|c| (Value::IsoClass(*c), c.name()))
            .collect(),
        Key::RoadParam(RoadParam::Coherence) => [Coherence::Coherent, Coherence::Independent]
            .iter()
            .map(|c| (Value::Coherence(*c), c.name()))
            .collect(),
        Key::TyreContact => vec![
            (
                Value::TyreContact(TyreContact::Linear),
                tr("paper (linear: the tyre may pull)"),
            ),
            (
                Value::TyreContact(TyreContact::Liftoff),
                tr("lift-off (the wheel may leave the road)"),
            ),
        ],
        _ => Vec::new(),
    }
}

/// A row for a setting with a fixed set of values (side, ISO class, coherence) or a
/// free text (seed).
fn choice_row(app: &mut RideLabApp, ui: &mut Ui, key: Key) {
    if !app.control_shown(key) {
        return;
    }
    if app.layout.stacked_rows {
        ui.horizontal(|ui| choice_cells(app, ui, key));
    } else {
        choice_cells(app, ui, key);
    }
}

fn choice_cells(app: &mut RideLabApp, ui: &mut Ui, key: Key) {
    let name = key.name();
    let meaning = match key {
        Key::RoadParam(RoadParam::Side) => tr("which wheel track the feature lies on"),
        Key::RoadParam(RoadParam::IsoClass) => {
            tr("ISO 8608 roughness class, A (very good) to H (very poor)")
        }
        Key::RoadParam(RoadParam::Coherence) => {
            tr("same profile under both tracks, or independent")
        }
        Key::RoadParam(RoadParam::Seed) => tr("random road seed (whole number)"),
        _ => "",
    };
    let label = name_label(app, ui, key, meaning);
    let current = app.settings.get(key);
    let options = options(key);
    if options.is_empty() {
        filler(app, ui);
        text_field(app, ui, key, label.id, FIELD_W);
        filler(app, ui);
        return;
    }
    let shown = current.map(|v| v.text(key)).unwrap_or_default();
    let mut chosen = None;
    let combo = |ui: &mut Ui| {
        egui::ComboBox::from_id_salt(("choice", name))
            .selected_text(shown)
            .show_ui(ui, |ui| {
                for (v, text) in &options {
                    if ui.selectable_label(Some(*v) == current, *text).clicked() {
                        chosen = Some(*v);
                    }
                }
            })
            .response
            .labelled_by(label.id)
    };
    if app.control_locked(key) {
        ui.add_enabled_ui(false, combo);
    } else {
        combo(ui);
    }
    if let Some(v) = chosen
        && Some(v) != current
    {
        let _ = app.set(key, v);
    }
    filler(app, ui);
    filler(app, ui);
}

/// Tyre contact (the paper's linear tyre or lift-off) and the seat and strut end stops.
fn contact_group(app: &mut RideLabApp, ui: &mut Ui) {
    let current = app.settings.vehicle.contact.tyre_contact;
    let shown = app.control_shown(Key::TyreContact);
    let locked = app.control_locked(Key::TyreContact);
    ui.horizontal_wrapped(|ui| {
        if !shown {
            return;
        }
        if locked {
            ui.disable();
        }
        ui.label(RichText::new(tr("Tyre contact:")).strong());
        for (v, text) in options(Key::TyreContact) {
            let on = v == Value::TyreContact(current);
            if ui
                .selectable_label(on, text)
                .on_hover_text(tr(
                    "tyre_contact: linear is the paper's model (the tyre may pull the wheel \
                     onto the road); liftoff lets a wheel leave the road and fly",
                ))
                .clicked()
                && !on
            {
                let _ = app.set(Key::TyreContact, v);
            }
        }
    });
    rows(app.layout.stacked_rows, ui, "contact_grid", |ui| {
        for (stroke, k_stop, travel, stop) in [
            (
                Key::SeatStroke,
                Key::KSeatStop,
                tr("seat: travel from static, each way, before the end stop"),
                tr("seat: end-stop stiffness"),
            ),
            (
                Key::SuspStroke,
                Key::KSuspStop,
                tr("each strut: travel from static, each way, before the end stop"),
                tr("each strut: end-stop stiffness"),
            ),
        ] {
            optional_row(app, ui, stroke, "m", travel, "none", 0.05);
            ui.end_row();
            number_row(app, ui, k_stop, "N/m", stop, Some(((1e4, 1e7), true)));
            ui.end_row();
        }
    });
    errors_for(
        app,
        ui,
        &[
            Key::TyreContact,
            Key::SeatStroke,
            Key::KSeatStop,
            Key::SuspStroke,
            Key::KSuspStop,
        ],
    );
    if !app.controls_restricted() && ui.button(tr("Reset tyre contact and stops")).clicked() {
        app.reset(ResetScope::Contact);
    }
}

/// A row for a number that may be unset (`word`: "auto" for dt and duration, "none" for a
/// stroke): a checkbox for the word, the typed field and the unit. Unticking starts from
/// `start` (or what the run used, for dt and duration).
fn optional_row(
    app: &mut RideLabApp,
    ui: &mut Ui,
    key: Key,
    unit: &str,
    meaning: &str,
    word: &str,
    start: f64,
) {
    if !app.control_shown(key) {
        return;
    }
    if app.layout.stacked_rows {
        ui.horizontal(|ui| optional_cells(app, ui, key, unit, meaning, word, start));
    } else {
        optional_cells(app, ui, key, unit, meaning, word, start);
    }
}

fn optional_cells(
    app: &mut RideLabApp,
    ui: &mut Ui,
    key: Key,
    unit: &str,
    meaning: &str,
    word: &str,
    start: f64,
) {
    let label = name_label(app, ui, key, meaning);
    let unset = app.settings.get(key) == Some(Value::Unset);
    let mut ticked = unset;
    let shown_word = match word {
        "auto" => tr("auto"),
        "none" => tr("none"),
        other => other,
    };
    if ui
        .add_enabled(
            !app.control_locked(key),
            egui::Checkbox::new(&mut ticked, shown_word),
        )
        .changed()
    {
        let value = if ticked {
            Value::Unset
        } else {
            // Start from the value the automatic choice used.
            let used = app.current().map(|run| match key {
                Key::Dt => run.plan.dt,
                Key::Duration => run.plan.duration,
                _ => start,
            });
            Value::Number(used.unwrap_or(start))
        };
        let _ = app.set(key, value);
    }
    text_field(app, ui, key, label.id, FIELD_W);
    ui.label(RichText::new(unit).small());
}

fn speed_group(app: &mut RideLabApp, ui: &mut Ui) {
    rows(app.layout.stacked_rows, ui, "speed_grid", |ui| {
        number_row(
            app,
            ui,
            Key::SpeedKmh,
            "km/h",
            tr("vehicle speed, constant"),
            Some(((10.0, 200.0), false)),
        );
        ui.end_row();
    });
    errors_for(app, ui, &[Key::SpeedKmh]);
    if !app.controls_restricted() && ui.button(tr("Reset speed")).clicked() {
        app.reset(ResetScope::Speed);
    }
}

fn advanced_group(app: &mut RideLabApp, ui: &mut Ui) {
    rows(app.layout.stacked_rows, ui, "adv_grid", |ui| {
        for (key, meaning) in [
            (
                Key::Dt,
                tr("time step: auto (50 steps per shortest period and road feature) or a value"),
            ),
            (
                Key::Duration,
                tr("simulated time: auto (rear axle clears the road + 3 s) or a value"),
            ),
        ] {
            optional_row(app, ui, key, "s", meaning, "auto", 1e-3);
            ui.end_row();
        }
        number_row(
            app,
            ui,
            Key::Gamma,
            "",
            tr("Newmark γ (½: average acceleration; > ½ adds numerical damping)"),
            Some(((0.5, 1.0), false)),
        );
        ui.end_row();
        number_row(
            app,
            ui,
            Key::Beta,
            "",
            tr("Newmark β (¼: average acceleration, unconditionally stable)"),
            Some(((0.01, 0.5), false)),
        );
        ui.end_row();
    });
    if let Some(run) = app.current() {
        ui.label(
            RichText::new(if run.plan.auto_dt {
                trf(
                    "This run: dt = {dt} s (auto), {steps} steps, {duration} s simulated.",
                    &[
                        ("dt", &num(&format_sig(run.plan.dt, 4))),
                        ("steps", &run.plan.steps),
                        ("duration", &num(&format_sig(run.plan.duration, 4))),
                    ],
                )
            } else {
                trf(
                    "This run: dt = {dt} s, {steps} steps, {duration} s simulated.",
                    &[
                        ("dt", &num(&format_sig(run.plan.dt, 4))),
                        ("steps", &run.plan.steps),
                        ("duration", &num(&format_sig(run.plan.duration, 4))),
                    ],
                )
            })
            .small(),
        );
    }
    errors_for(app, ui, &[Key::Dt, Key::Duration, Key::Gamma, Key::Beta]);
    if !app.controls_restricted() && ui.button(tr("Reset integrator")).clicked() {
        app.reset(ResetScope::Advanced);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rows `text` is laid out in at `width`, as the label lays it out.
    fn rows(ui: &Ui, text: RichText, width: f32) -> Vec<String> {
        let galley = egui::WidgetText::from(text).into_galley(
            ui,
            Some(egui::TextWrapMode::Wrap),
            width,
            egui::TextStyle::Body,
        );
        galley
            .rows
            .iter()
            .map(|r| r.glyphs.iter().map(|g| g.chr).collect::<String>())
            .collect()
    }

    #[test]
    fn a_long_compound_is_made_smaller_never_broken_inside_the_word() {
        let ctx = egui::Context::default();
        let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
            {
                let words = "Endanschlagsteifigkeit Sitz";
                // Plain, the compound is wider than the column: broken inside the word.
                let plain = rows(ui, RichText::new(words).strong(), NAME_W_STACKED);
                assert!(
                    plain
                        .iter()
                        .any(|r| !words.split(' ').any(|w| r.trim() == w)),
                    "the test needs a word wider than the column: {plain:?}"
                );
                // Fitted: each row is whole words.
                for width in [NAME_W, NAME_W_STACKED] {
                    let fitted = rows(ui, fitted_words(ui, words, width), width);
                    for r in &fitted {
                        assert!(
                            r.split_whitespace()
                                .all(|w| words.split(' ').any(|x| x == w)),
                            "{width}: {fitted:?}"
                        );
                    }
                }
                // A label that fits is left as it is.
                let fits = fitted_words(ui, "Seat stiffness", NAME_W);
                let plain = RichText::new("Seat stiffness").strong();
                assert_eq!(rows(ui, fits, 40.0), rows(ui, plain, 40.0));
            }
        });
        out.textures_delta.clear();
    }
}
