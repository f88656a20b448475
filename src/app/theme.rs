//! Looks for a projector: a light theme, large type, generous spacing, and the colours
//! shared by plots and readout (colour-blind-safe Okabe–Ito palette).

use egui::{Color32, FontFamily, FontId, TextStyle};

use crate::analysis::comfort::ComfortClass;

/// Main text colour.
pub const TEXT: Color32 = Color32::from_rgb(20, 20, 24);
/// Warnings and refusals.
pub const WARN: Color32 = Color32::from_rgb(190, 80, 0);
/// Errors.
pub const ERROR: Color32 = Color32::from_rgb(190, 20, 20);
/// Notice background.
pub const NOTICE_FILL: Color32 = Color32::from_rgb(255, 244, 225);
/// The live run.
pub const LIVE: Color32 = Color32::from_rgb(0, 114, 178);
/// The pinned baseline (dashed).
pub const BASELINE: Color32 = Color32::from_rgb(110, 110, 110);
/// The time scrubber.
pub const CURSOR: Color32 = Color32::from_rgb(200, 0, 120);
/// Five colours for the paper's five speeds.
pub const SPEEDS: [Color32; 5] = [
    Color32::from_rgb(0, 114, 178),
    Color32::from_rgb(0, 158, 115),
    Color32::from_rgb(230, 159, 0),
    Color32::from_rgb(213, 94, 0),
    Color32::from_rgb(204, 121, 167),
];
/// Four colours for the wheels fl, rl, fr, rr.
pub const WHEELS: [Color32; 4] = [
    Color32::from_rgb(0, 114, 178),
    Color32::from_rgb(86, 180, 233),
    Color32::from_rgb(213, 94, 0),
    Color32::from_rgb(230, 159, 0),
];

/// Colour of a comfort class, green (not uncomfortable) to red (extremely uncomfortable).
pub fn class_color(c: ComfortClass) -> Color32 {
    match c {
        ComfortClass::NotUncomfortable => Color32::from_rgb(0, 130, 60),
        ComfortClass::ALittleUncomfortable => Color32::from_rgb(100, 150, 0),
        ComfortClass::FairlyUncomfortable => Color32::from_rgb(170, 140, 0),
        ComfortClass::Uncomfortable => Color32::from_rgb(220, 120, 0),
        ComfortClass::VeryUncomfortable => Color32::from_rgb(215, 60, 0),
        ComfortClass::ExtremelyUncomfortable => Color32::from_rgb(190, 0, 20),
    }
}

/// Sets the light theme and the type sizes once per context.
pub fn apply_once(ctx: &egui::Context, done: &mut bool) {
    if *done {
        return;
    }
    *done = true;
    ctx.set_theme(egui::Theme::Light);
    ctx.all_styles_mut(|style| {
        style.text_styles = [
            (
                TextStyle::Heading,
                FontId::new(24.0, FontFamily::Proportional),
            ),
            (TextStyle::Body, FontId::new(16.0, FontFamily::Proportional)),
            (
                TextStyle::Button,
                FontId::new(16.0, FontFamily::Proportional),
            ),
            (
                TextStyle::Monospace,
                FontId::new(15.0, FontFamily::Monospace),
            ),
            (
                TextStyle::Small,
                FontId::new(13.0, FontFamily::Proportional),
            ),
        ]
        .into();
        style.spacing.item_spacing = egui::vec2(8.0, 6.0);
        style.spacing.button_padding = egui::vec2(8.0, 4.0);
        style.spacing.slider_width = 150.0;
        style.spacing.interact_size.y = 24.0;
    });
}
