//! Where things go on the screen: the arrangement chosen from the page's width (phone, tablet,
//! laptop, projector), presentation mode, the side panels' hide/show state, touch-sized
//! targets, and the rectangles of the three regions — controls, plots, readout — as drawn
//! (for `window.ridelab.layout()`: [`RideLabApp::layout_json`]).
//!
//! Breakpoints, on the width in CSS px (egui points at zoom 1: eframe's pixels per point is
//! the page's `devicePixelRatio` times the zoom factor):
//!
//! | mode | width | controls | readout | plots |
//! |------|-------|----------|---------|-------|
//! | phone | < 700 | a sheet from the bottom (half the height), opened by "Controls" | a condensed strip under the plots (class, a_w, VDV, main peaks); "All figures" opens the full readout in the sheet | one column, full width, scrolling |
//! | tablet | 700 – 1099 | left panel (340 px), hidden until "Controls" | the strip under the plots; "Readout" opens the full right panel (300 px) | 2 × 2 grid + road |
//! | laptop | 1100 – 1599 | left panel (320 px), shown; "Controls" hides it | right panel (270 px), shown; "Readout" hides it | 2 × 2 grid + road |
//! | projector | ≥ 1600 | left panel (500 px), shown | right panel (380 px), shown | 2 × 2 grid + road |
//!
//! Wherever the central area is narrower than [`COLUMN_BELOW`] (560 px: a tablet with its
//! controls open, a side panel dragged wide) the plots go into one scrolling column too.
//!
//! Presentation mode (`#present=1`, or "Present") hides the controls behind "Controls" and the
//! readout panel, puts the big comfort line above the plots, enlarges the type by 1.35 and
//! steps the speed with ← / → through the paper's speeds (60, 90, 120, 150, 180 km/h).
//! On a touch screen (reported by the platform, or seen by egui) buttons, tabs, sliders and
//! fields are 44 px high.

use egui::{Panel, Rect, RichText, Ui};

pub use super::mode::Mode;

use super::i18n::{Lang, num, tr, trf};

use super::format::{format_sig, text_width};
use super::theme::{self, Look};
use super::{PlatformRequest, RideLabApp, Tab, View, panel, plots, readout};
use crate::pipeline::scenario::PAPER_SPEEDS_KMH;
use crate::settings::{Key, Value};

/// The rectangles (egui points) of the three regions in the last frame, `None` when hidden.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Regions {
    /// The inputs: side panel or sheet.
    pub controls: Option<Rect>,
    /// The central area holding the plots (the time-history grid incl. the road plot, its
    /// view selector and legend; or the other tab's view), clipped to the screen.
    pub plots: Option<Rect>,
    /// The readout: side panel, strip, sheet, or the comfort line in presentation mode.
    pub readout: Option<Rect>,
    /// The whole screen.
    pub screen: Rect,
    /// CSS px per egui point (`ctx.zoom_factor()`).
    pub zoom: f32,
}

impl Default for Regions {
    fn default() -> Self {
        Self {
            controls: None,
            plots: None,
            readout: None,
            screen: Rect::NOTHING,
            zoom: 1.0,
        }
    }
}

/// The view's state — not model settings: never in the settings string (a link's
/// `present=1` is handled by [`RideLabApp::apply_hash`]).
#[derive(Debug, Clone, Default)]
pub struct ViewState {
    /// The arrangement of the last frame.
    mode: Option<Mode>,
    /// Presentation mode.
    present: bool,
    /// The platform says the screen is a touch screen.
    touch_hint: bool,
    /// Whether egui saw touches (or the hint) in the last frame.
    touch: bool,
    /// The user's choice for the controls in this mode (`None`: the mode's default).
    controls_open: Option<bool>,
    /// The user's choice for the full readout in this mode (`None`: the mode's default).
    readout_open: Option<bool>,
    /// What was drawn where in the last frame.
    regions: Regions,
    /// The style applied last.
    look: Option<Look>,
    /// Inputs one above the other (name, field, unit; then the slider) instead of a grid.
    pub(super) stacked_rows: bool,
}

impl RideLabApp {
    /// The arrangement of the last frame (`Projector` before the first).
    pub fn layout_mode(&self) -> Mode {
        self.layout.mode.unwrap_or(Mode::Projector)
    }

    /// Whether presentation mode is on.
    pub fn present(&self) -> bool {
        self.layout.present
    }

    /// Turns presentation mode on or off; the address follows (`present=1` in the hash
    /// while on). The controls and readout go back to the arrangement's defaults.
    pub fn set_present(&mut self, on: bool) {
        if self.layout.present != on {
            self.layout.present = on;
            self.layout.controls_open = None;
            self.layout.readout_open = None;
            self.hash_dirty = true;
        }
    }

    /// The platform's word on whether the screen is a touch screen (in the browser:
    /// `navigator.maxTouchPoints > 0` or `(pointer: coarse)`). egui's own sighting of a touch
    /// counts too.
    pub fn set_touch_screen(&mut self, touch: bool) {
        self.layout.touch_hint = touch;
    }

    /// Whether the last frame used touch-sized targets.
    pub fn touch_targets(&self) -> bool {
        self.layout.touch
    }

    /// Whether the controls are shown (side panel, or the sheet on a phone).
    pub fn controls_open(&self) -> bool {
        if !self.any_control_shown() {
            return false;
        }
        self.layout.controls_open.unwrap_or_else(|| {
            self.embedded() || !self.layout.present && self.layout_mode().controls_by_default()
        })
    }

    /// Shows or hides the controls (on a phone, the sheet; it replaces the full readout).
    pub fn set_controls_open(&mut self, open: bool) {
        self.layout.controls_open = Some(open);
        if open && self.layout_mode() == Mode::Phone {
            self.layout.readout_open = Some(false);
        }
    }

    /// Whether the full readout is shown (side panel, or the sheet on a phone) rather than
    /// the condensed strip.
    pub fn readout_open(&self) -> bool {
        self.layout
            .readout_open
            .unwrap_or_else(|| !self.layout.present && self.layout_mode().readout_by_default())
    }

    /// Shows the full readout or the condensed strip.
    pub fn set_readout_open(&mut self, open: bool) {
        self.layout.readout_open = Some(open);
        if open && self.layout_mode() == Mode::Phone {
            self.layout.controls_open = Some(false);
        }
    }

    /// The rectangles of the regions as drawn in the last frame.
    pub fn regions(&self) -> Regions {
        self.layout.regions
    }

    /// `window.ridelab.layout()`: JSON of the last frame's arrangement,
    /// `{"mode", "present", "touch", "tab", "embed", "reveal", "controls": [names] or null,
    /// "screen": R, "regions": {"controls": R,
    /// "plots": R, "readout": R}}`, each R `{"x", "y", "width", "height"}` in CSS px from the
    /// canvas's top-left corner (the page's, as the canvas fills it), or `null` when hidden.
    pub fn layout_json(&self) -> String {
        let r = &self.layout.regions;
        let zoom = if r.zoom > 0.0 { r.zoom } else { 1.0 };
        let css = |rect: Option<Rect>| match rect {
            Some(rect) => {
                let px = |v: f32| (f64::from(v * zoom) * 100.0).round() / 100.0;
                serde_json::json!({
                    "x": px(rect.min.x),
                    "y": px(rect.min.y),
                    "width": px(rect.width()),
                    "height": px(rect.height()),
                })
            }
            None => serde_json::Value::Null,
        };
        serde_json::json!({
            "mode": self.layout_mode().name(),
            "present": self.layout.present,
            "touch": self.layout.touch,
            "tab": self.tab.name(),
            "embed": self.embedded(),
            "reveal": self.reveal_mode(),
            "controls": self.shown_controls(),
            "screen": css(Some(r.screen)),
            "regions": {
                "controls": css(r.controls),
                "plots": css(r.plots),
                "readout": css(r.readout),
            },
        })
        .to_string()
    }

    /// Steps the speed to the next of the paper's speeds above (`up`) or below the current
    /// one (60, 90, 120, 150, 180 km/h); at either end nothing changes.
    pub fn step_speed(&mut self, up: bool) {
        let now = self.settings.scenario.speed_kmh;
        let next = if up {
            PAPER_SPEEDS_KMH.iter().copied().find(|v| *v > now + 1e-9)
        } else {
            PAPER_SPEEDS_KMH
                .iter()
                .rev()
                .copied()
                .find(|v| *v < now - 1e-9)
        };
        if let Some(v) = next
            && let Err(e) = self.set(Key::SpeedKmh, Value::Number(v))
        {
            self.notice(trf(
                "Speed step refused: {error}",
                &[("error", &super::i18n::error_text(&e))],
            ));
        }
    }
}

/// Draws the whole interface for the screen's width.
pub(super) fn show(app: &mut RideLabApp, ui: &mut Ui) {
    let ctx = ui.ctx().clone();
    let screen = ctx.content_rect();
    let mode = Mode::of_width(screen.width());
    let v = &mut app.layout;
    if v.mode != Some(mode) {
        // A new arrangement (a rotated phone, a resized window) starts from its defaults.
        v.mode = Some(mode);
        v.controls_open = None;
        v.readout_open = None;
    }
    v.touch = v.touch_hint || ctx.input(|i| i.has_touch_screen());
    theme::apply(&ctx, Look::of(&ctx, v.touch, v.present), &mut v.look);
    v.regions = Regions {
        screen,
        zoom: ctx.zoom_factor(),
        ..Regions::default()
    };
    if v.present {
        speed_keys(app, &ctx);
    }
    app.ensure_run();
    app.step_study(&ctx);

    if app.embedded() {
        super::class::embedded_bar(app, ui, mode);
    } else {
        Panel::top("ridelab_top").show(ui, |ui| top_bar(app, ui, mode));
    }
    let present = app.layout.present;
    if present {
        let r = Panel::top("ridelab_comfort_line")
            .show(ui, |ui| readout::comfort_line(app, ui))
            .response
            .rect;
        app.layout.regions.readout = Some(r);
    }
    let controls = app.controls_open();
    let full_readout = app.readout_open() && !present;
    if mode == Mode::Phone {
        let sheet_h = (screen.height() * 0.5).round();
        if controls {
            let r = sheet(
                app,
                ui,
                "ridelab_controls_sheet",
                sheet_h,
                tr("Close controls"),
                |app, ui| {
                    panel::show(app, ui);
                },
            );
            app.layout.regions.controls = Some(r);
        } else if full_readout {
            let r = sheet(
                app,
                ui,
                "ridelab_readout_sheet",
                sheet_h,
                tr("Close figures"),
                |app, ui| {
                    readout::show(app, ui);
                },
            );
            app.layout.regions.readout = Some(r);
        }
    } else if controls {
        let (w, min) = mode.controls_width();
        let r = Panel::left(("ridelab_inputs", mode))
            .resizable(true)
            .default_size(w)
            .min_size(min)
            .max_size((screen.width() * 0.5).max(min))
            .show(ui, |ui| panel::show(app, ui))
            .response
            .rect;
        app.layout.regions.controls = Some(r);
    }
    if !present && !(mode == Mode::Phone && (controls || full_readout)) {
        if full_readout {
            let (w, min) = mode.readout_width();
            let r = Panel::right(("ridelab_readout", mode))
                .resizable(true)
                .default_size(w)
                .min_size(min)
                .max_size((screen.width() * 0.5).max(min))
                .show(ui, |ui| readout::show(app, ui))
                .response
                .rect;
            app.layout.regions.readout = Some(r);
        } else {
            let r = Panel::bottom("ridelab_readout_strip")
                .show(ui, |ui| readout::strip(app, ui, mode))
                .response
                .rect;
            app.layout.regions.readout = Some(r);
        }
    }
    egui::CentralPanel::default().show(ui, |ui| central(app, ui, mode));
}

/// The phone's bottom sheet: a close button, then `contents`; returns its rectangle.
fn sheet(
    app: &mut RideLabApp,
    ui: &mut Ui,
    id: &'static str,
    height: f32,
    close: &str,
    contents: impl FnOnce(&mut RideLabApp, &mut Ui),
) -> Rect {
    Panel::bottom(id)
        .exact_size(height)
        .show(ui, |ui| {
            ui.horizontal(|ui| {
                if ui.button(RichText::new(close).strong()).clicked() {
                    app.set_controls_open(false);
                    app.set_readout_open(false);
                }
                ui.label(RichText::new(tr("The plots above follow.")).small());
            });
            contents(app, ui);
        })
        .response
        .rect
}

/// ← / → step the speed through the paper's speeds, unless a field has the keyboard.
fn speed_keys(app: &mut RideLabApp, ctx: &egui::Context) {
    if ctx.memory(|m| m.focused().is_some()) {
        return;
    }
    let (left, right) = ctx.input_mut(|i| {
        (
            i.consume_key(egui::Modifiers::NONE, egui::Key::ArrowLeft),
            i.consume_key(egui::Modifiers::NONE, egui::Key::ArrowRight),
        )
    });
    if right {
        app.step_speed(true);
    }
    if left {
        app.step_speed(false);
    }
}

/// A toggle button: drawn selected while `on`; returns whether it was clicked.
fn toggle(ui: &mut Ui, on: bool, text: &str, hover: &str) -> bool {
    ui.add(egui::Button::selectable(on, RichText::new(text).strong()).frame_when_inactive(true))
        .on_hover_text(hover)
        .clicked()
}

fn top_bar(app: &mut RideLabApp, ui: &mut Ui, mode: Mode) {
    ui.add_space(4.0);
    if app.layout.present {
        present_bar(app, ui, mode);
    } else {
        ui.horizontal_wrapped(|ui| {
            let h = ui.heading(match mode {
                Mode::Phone => "RideLab",
                Mode::Tablet => tr("RideLab — 8-DOF ride simulator"),
                // (The same text as `TITLE`, the window title, written here as the key.)
                Mode::Laptop | Mode::Projector => {
                    tr("RideLab — 8-DOF ride simulator (Newmark average acceleration, ISO 2631-1)")
                }
            });
            super::describe::heading(&h, 1);
            if mode == Mode::Phone {
                view_buttons(app, ui, mode);
                more_menu(app, ui);
            }
        });
        if mode != Mode::Phone {
            ui.horizontal_wrapped(|ui| {
                view_buttons(app, ui, mode);
                ui.separator();
                if mode == Mode::Tablet {
                    more_menu(app, ui);
                } else {
                    file_buttons(app, ui);
                }
            });
        }
    }
    app.notice_area(ui);
    ui.add_space(2.0);
}

/// Controls, Readout (not on a phone: the strip has "All figures"), Present, Save picture
/// (not on a phone: in "More").
fn view_buttons(app: &mut RideLabApp, ui: &mut Ui, mode: Mode) {
    let controls = app.controls_open();
    if toggle(ui, controls, tr("Controls"), tr("Show or hide the inputs")) {
        app.set_controls_open(!controls);
    }
    if mode != Mode::Phone {
        let readout = app.readout_open();
        if toggle(
            ui,
            readout,
            tr("Readout"),
            tr("Show all figures in a side panel, or the short strip under the plots"),
        ) {
            app.set_readout_open(!readout);
        }
    }
    if ui
        .button(RichText::new(tr("Present")).strong())
        .on_hover_text(tr(
            "Presentation mode: large plots and text; the left and right arrow keys step the speed",
        ))
        .clicked()
    {
        app.set_present(true);
    }
    if mode != Mode::Phone {
        save_picture_button(app, ui);
    }
}

fn save_picture_button(app: &mut RideLabApp, ui: &mut Ui) {
    if ui
        .button(RichText::new(tr("Save picture")).strong())
        .on_hover_text(tr(
            "Download a PNG of what is on the screen, named after the run",
        ))
        .clicked()
    {
        app.save_picture();
    }
}

/// The file actions in a menu (phone, tablet).
fn more_menu(app: &mut RideLabApp, ui: &mut Ui) {
    ui.menu_button(RichText::new(tr("More")).strong(), |ui| {
        save_picture_button(app, ui);
        file_buttons(app, ui);
    });
}

/// The language picker: each language by its own name.
fn language_picker(app: &mut RideLabApp, ui: &mut Ui) {
    let current = app.language();
    let label = ui.label(tr("Language"));
    let mut chosen = None;
    egui::ComboBox::from_id_salt("ridelab_language")
        .selected_text(current.endonym())
        .show_ui(ui, |ui| {
            for lang in Lang::ALL {
                if ui
                    .selectable_label(lang == current, lang.endonym())
                    .clicked()
                {
                    chosen = Some(lang);
                }
            }
        })
        .response
        .labelled_by(label.id)
        .on_hover_text(tr(
            "The language of the page (kept with the settings and in links)",
        ));
    if let Some(lang) = chosen {
        app.choose_language(lang);
    }
}

fn file_buttons(app: &mut RideLabApp, ui: &mut Ui) {
    language_picker(app, ui);
    super::keys::button(app, ui);
    if ui
        .button(tr("Copy link"))
        .on_hover_text(tr("Copy a link to these settings"))
        .clicked()
    {
        app.copy_link();
    }
    super::lessons::button(app, ui);
    super::share::button(app, ui);
    if ui
        .button(tr("Download CSV"))
        .on_hover_text(tr(
            "The current run, every column of `ridelab run` (SI units, rad)",
        ))
        .clicked()
    {
        app.download_csv();
    }
    if ui
        .button(tr("Download parameters"))
        .on_hover_text(tr("The vehicle as JSON, as `ridelab params` prints it"))
        .clicked()
    {
        app.download_parameters();
    }
    if ui
        .button(tr("Open parameters…"))
        .on_hover_text(tr(
            "Open a parameters JSON file (or a road profile CSV: x,z_left[,z_right]; \
             a CSV with a time column opens as a record)",
        ))
        .clicked()
    {
        app.outbox.push(PlatformRequest::OpenFile);
    }
    if ui
        .button(tr("Open record…"))
        .on_hover_text(super::record::open_record_hover())
        .clicked()
    {
        app.outbox.push(PlatformRequest::OpenRecord);
    }
}

/// Presentation mode's bar, one row on a projector: exit, the speed stepper, the tab and the
/// plotted quantity (menus, to leave the height to the plots), controls, picture.
fn present_bar(app: &mut RideLabApp, ui: &mut Ui, mode: Mode) {
    ui.horizontal_wrapped(|ui| {
        if ui
            .button(RichText::new(tr("Exit presentation")).strong())
            .clicked()
        {
            app.set_present(false);
        }
        ui.separator();
        if ui
            .button(RichText::new(tr("Slower")).strong())
            .on_hover_text(tr("The paper's speed below (left arrow key)"))
            .clicked()
        {
            app.step_speed(false);
        }
        ui.label(
            RichText::new(format!(
                "{} km/h",
                num(&format_sig(app.settings.scenario.speed_kmh, 4))
            ))
            .heading(),
        );
        if ui
            .button(RichText::new(tr("Faster")).strong())
            .on_hover_text(tr("The paper's speed above (right arrow key)"))
            .clicked()
        {
            app.step_speed(true);
        }
        ui.separator();
        let tab_label = ui.label(tr("Tab"));
        egui::ComboBox::from_id_salt("ridelab_present_tab")
            .selected_text(if mode == Mode::Phone {
                app.tab.short_label()
            } else {
                app.tab.label()
            })
            .show_ui(ui, |ui| {
                for tab in Tab::ALL {
                    ui.selectable_value(&mut app.tab, tab, tab.label());
                }
            })
            .response
            .labelled_by(tab_label.id);
        if app.tab == Tab::TimeHistories {
            let view_label = ui.label(tr("Show"));
            egui::ComboBox::from_id_salt("ridelab_present_view")
                .selected_text(app.view.label())
                .show_ui(ui, |ui| {
                    for view in View::ALL {
                        ui.selectable_value(&mut app.view, view, view.label());
                    }
                })
                .response
                .labelled_by(view_label.id);
        }
        ui.separator();
        let controls = app.controls_open();
        if toggle(ui, controls, tr("Controls"), tr("Show or hide the inputs")) {
            app.set_controls_open(!controls);
        }
        save_picture_button(app, ui);
    });
}

/// The tabs' titles: the full ones if they fit on one row, else the medium ones, else (and
/// always on a phone) the short ones, set close together (the flag).
fn tab_labels(ui: &Ui, mode: Mode) -> (fn(Tab) -> &'static str, bool) {
    if mode == Mode::Phone {
        return (Tab::short_label, true);
    }
    let pad = 2.0 * ui.spacing().button_padding.x + ui.spacing().item_spacing.x;
    let row = |label: fn(Tab) -> &'static str| -> f32 {
        Tab::ALL
            .iter()
            .map(|t| {
                // Strong text is a little wider than the regular one measured here.
                text_width(ui, label(*t), egui::TextStyle::Button) * 1.06 + pad
            })
            .sum()
    };
    let room = ui.available_width();
    if row(Tab::label) <= room {
        (Tab::label, false)
    } else if row(Tab::medium_label) <= room {
        (Tab::medium_label, false)
    } else {
        (Tab::short_label, true)
    }
}

/// How the short tab titles are set on one row: button padding and spacing (points), and the
/// titles' size if it must be smaller than the buttons' own.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ShortTabs {
    padding: f32,
    spacing: f32,
    size: Option<f32>,
}

/// The smallest the tab titles get to stay on one row: 0.8 of the buttons' size (16 px
/// buttons give 12.8 px titles, about the interface's small text, 13 px; Material's tabs are
/// 14 sp, iOS's tab bar 10 pt); narrower, the row wraps.
const SMALLEST_TAB_TITLES: f32 = 0.8;

/// The roomiest of a few paddings and spacings that puts every short tab title on one row of
/// the width available; if none does, the tightest with the titles made just small enough
/// (down to [`SMALLEST_TAB_TITLES`]); if even that does not, the roomiest, and the row wraps
/// (each tab still easy to tap).
fn short_tabs(ui: &Ui, label: fn(Tab) -> &'static str) -> ShortTabs {
    const STEPS: [(f32, f32); 3] = [(6.0, 4.0), (4.5, 3.0), (3.5, 2.0)];
    // Strong text is a little wider than the regular one measured here.
    let text: f32 = Tab::ALL
        .iter()
        .map(|t| text_width(ui, label(*t), egui::TextStyle::Button) * 1.06)
        .sum();
    let n = Tab::ALL.len() as f32;
    let room = ui.available_width();
    let chrome = |(p, s): (f32, f32)| n * 2.0 * p + (n - 1.0) * s;
    let set = |(padding, spacing): (f32, f32), size| ShortTabs {
        padding,
        spacing,
        size,
    };
    if let Some(step) = STEPS.into_iter().find(|&st| text + chrome(st) <= room) {
        return set(step, None);
    }
    let tightest = STEPS[STEPS.len() - 1];
    let scale = (room - chrome(tightest)) / text.max(1.0);
    if scale >= SMALLEST_TAB_TITLES {
        let size = egui::TextStyle::Button.resolve(ui.style()).size;
        // A little under the exact fit: the measure is an estimate.
        set(tightest, Some(size * scale * 0.98))
    } else {
        set(STEPS[0], None)
    }
}

/// Narrowest central area (CSS px) that gets the 2 × 2 grid; narrower, one scrolling column.
pub const COLUMN_BELOW: f32 = 560.0;

/// The tabs, then the tab's view; records the plots' region.
fn central(app: &mut RideLabApp, ui: &mut Ui, mode: Mode) {
    if !app.layout.present {
        // (Presentation mode has them in a menu of its bar.)
        let (label, short) = tab_labels(ui, mode);
        ui.horizontal_wrapped(|ui| {
            // The tabs form a tab list for screen readers (the page's mirror: role=tablist).
            ui.ctx().accesskit_node_builder(ui.unique_id(), |b| {
                b.set_role(egui::accesskit::Role::TabList);
                b.set_label(tr("Views"));
            });
            let mut size = None;
            if short {
                // The short tabs on one row of a 390 px phone (or a squeezed centre), set as
                // close as their language needs (French and Turkish need closer than English).
                let set = short_tabs(ui, label);
                ui.spacing_mut().button_padding.x = set.padding;
                ui.spacing_mut().item_spacing.x = set.spacing;
                size = set.size;
            }
            for tab in Tab::ALL {
                let mut title = RichText::new(label(tab)).strong();
                if let Some(size) = size {
                    title = title.size(size);
                }
                ui.selectable_value(&mut app.tab, tab, title)
                    .on_hover_text(tab.label());
            }
        });
        ui.separator();
    }
    let area = ui
        .available_rect_before_wrap()
        .intersect(app.layout.regions.screen);
    app.layout.regions.plots = Some(area);
    match app.tab {
        Tab::TimeHistories => {
            let arrangement = plots::Arrangement {
                // A phone, or a central area squeezed by the side panels (a tablet with its
                // controls open): one scrolling column rather than four cramped panels.
                column: mode == Mode::Phone || area.width() < COLUMN_BELOW,
                header: !app.layout.present,
            };
            plots::show(app, ui, arrangement);
        }
        other => super::tabs::show(app, other, ui),
    }
}
