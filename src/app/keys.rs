//! The keyboard alone: the "Keyboard shortcuts" list (its button, or `?`), the data table
//! (`T`), Escape closing them and a phone's controls sheet, and the list itself, where the
//! one-key shortcuts can be turned off (WCAG 2.1.4).

use egui::{Context, Key, RichText};

use super::RideLabApp;
use super::i18n::tr;
use super::mode::Mode;

/// The shortcuts, as listed: keys, what they do (in the page's language).
pub fn shortcuts() -> [(&'static str, &'static str); 10] {
    [
        (
            tr("Tab / Shift+Tab"),
            tr("the next / previous control, in reading order"),
        ),
        (
            tr("Enter or Space"),
            tr("press the button, tick the box, open the menu"),
        ),
        (
            tr("Left / Right (Down / Up) arrow"),
            tr("a slider or number one step down / up"),
        ),
        (
            tr("Page Down / Page Up"),
            tr("a slider a tenth of its range down / up"),
        ),
        (
            tr("Home / End"),
            tr("a slider to its lowest / highest value"),
        ),
        (
            tr("Escape"),
            tr("close this list, the data table, a menu or the phone's controls sheet"),
        ),
        ("?", tr("this list")),
        ("T", tr("the data table of the plots' figures")),
        (
            tr("Left / Right arrow, presenting"),
            tr("the paper's speed below / above"),
        ),
        (tr("Enter in a typed field"), tr("apply the value typed")),
    ]
}

/// The list's title (and its button's label).
fn title() -> &'static str {
    tr("Keyboard shortcuts")
}

/// `?` opens (or closes) the list and `T` the data table (unless the one-key shortcuts are
/// off); Escape closes the list, else the table, else the phone's controls sheet; not while a
/// text field takes the keys.
pub(super) fn handle(app: &mut RideLabApp, ctx: &Context) {
    // (Not `egui_wants_keyboard_input`: that is any focused widget, and a keyboard user always
    // has one.)
    if ctx.text_edit_focused() {
        return;
    }
    let typed = |i: &egui::InputState, key: Key, text: &[&str]| {
        i.key_pressed(key)
            || i.events
                .iter()
                .any(|e| matches!(e, egui::Event::Text(t) if text.contains(&t.as_str())))
    };
    let (question, table, escape) = ctx.input(|i| {
        let plain = !i.modifiers.ctrl && !i.modifiers.alt && !i.modifiers.command;
        (
            typed(i, Key::Questionmark, &["?"]),
            plain && typed(i, Key::T, &["t", "T"]),
            i.key_pressed(Key::Escape),
        )
    });
    if question && !app.single_keys_off {
        app.shortcuts_open = !app.shortcuts_open;
    } else if table && !app.single_keys_off {
        app.table_open = !app.table_open;
    } else if escape {
        if app.shortcuts_open {
            app.shortcuts_open = false;
        } else if app.table_open {
            app.table_open = false;
        } else if app.layout_mode() == Mode::Phone && app.controls_open() {
            app.set_controls_open(false);
        }
    }
}

/// The "Keyboard shortcuts" button (for the buttons row and the phone's "More" menu).
pub(super) fn button(app: &mut RideLabApp, ui: &mut egui::Ui) {
    if ui
        .button(title())
        .on_hover_text(tr("The keys that work the page (also ?)"))
        .clicked()
    {
        app.shortcuts_open = true;
    }
}

/// The list, while open.
pub(super) fn window(app: &mut RideLabApp, ctx: &Context) {
    if !app.shortcuts_open {
        return;
    }
    let mut open = true;
    let mut close = false;
    egui::Window::new(title())
        // The id of the English title (as `Window::new` makes it), whatever the language.
        .id(egui::Id::unique(Some("Keyboard shortcuts")))
        .open(&mut open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .show(ctx, |ui| {
            egui::Grid::new("ridelab_shortcuts")
                .num_columns(2)
                .striped(true)
                .show(ui, |ui| {
                    for (keys, what) in shortcuts() {
                        ui.label(RichText::new(keys).strong());
                        ui.label(what);
                        ui.end_row();
                    }
                });
            let mut on = !app.single_keys_off;
            ui.checkbox(&mut on, tr("One-key shortcuts (? and T)"))
                .on_hover_text(tr("Turn off if they get in the way of speech input"));
            app.single_keys_off = !on;
            if ui.button(tr("Close")).clicked() {
                close = true;
            }
        });
    if !open || close {
        app.shortcuts_open = false;
    }
}
