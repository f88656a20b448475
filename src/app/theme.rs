//! Looks for a projector: a light theme, large type, generous spacing, and the colours
//! shared by plots and readout (colour-blind-safe Okabe–Ito palette).

use egui::{Color32, FontFamily, FontId, TextStyle};

use crate::analysis::comfort::ComfortClass;

/// Main text colour.
pub const TEXT: Color32 = Color32::from_rgb(20, 20, 24);
/// Warnings and refusals.
pub const WARN: Color32 = Color32::from_rgb(175, 70, 0);
/// Errors.
pub const ERROR: Color32 = Color32::from_rgb(190, 20, 20);
/// Notice background.
pub const NOTICE_FILL: Color32 = Color32::from_rgb(255, 244, 225);

/// The frame of a notice (the notice area, the linear tyre's notice above the plots).
pub fn notice_frame() -> egui::Frame {
    egui::Frame::new()
        .fill(NOTICE_FILL)
        .stroke(egui::Stroke::new(1.0, WARN))
        .inner_margin(6.0)
        .corner_radius(4.0)
}

/// "The engine refused this run — …" in the error colour, wrapped: what a view shows instead of
/// a run the engine refused.
pub fn refusal(ui: &mut egui::Ui, e: &crate::InputError) {
    ui.add(
        egui::Label::new(
            egui::RichText::new(super::i18n::trf(
                "The engine refused this run — {error}",
                &[("error", e)],
            ))
            .color(ERROR),
        )
        .wrap(),
    );
}
/// The live run.
pub const LIVE: Color32 = Color32::from_rgb(0, 114, 178);
/// The run shown over the paper study when its speed is none of the paper's five.
pub const CURRENT: Color32 = Color32::from_rgb(20, 20, 24);
/// The pinned baseline (dashed).
pub const BASELINE: Color32 = Color32::from_rgb(110, 110, 110);
/// The time scrubber.
pub const CURSOR: Color32 = Color32::from_rgb(200, 0, 120);
/// Five colours for the paper's five speeds (Okabe–Ito hues, the light ones darkened to 3:1 on
/// the panel's background: `contrast` tests it; odd ones are also dashed).
pub const SPEEDS: [Color32; 5] = [
    Color32::from_rgb(0, 114, 178),
    Color32::from_rgb(0, 158, 115),
    Color32::from_rgb(180, 120, 0),
    Color32::from_rgb(213, 94, 0),
    Color32::from_rgb(190, 80, 150),
];
/// Four colours for the wheels fl, rl, fr, rr.
pub const WHEELS: [Color32; 4] = [
    Color32::from_rgb(0, 114, 178),
    Color32::from_rgb(50, 140, 200),
    Color32::from_rgb(213, 94, 0),
    Color32::from_rgb(180, 120, 0),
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

/// What the style depends on: a touch screen (finger-sized targets) and presentation mode
/// (larger type).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Look {
    /// Targets about 44 CSS px high (Apple's and Google's guidance for a fingertip).
    pub touch: bool,
    /// Type about 1.35× larger, for the back of a classroom.
    pub present: bool,
}

/// Height (points = CSS px) of buttons, tabs, sliders and fields on a touch screen.
pub const TOUCH_TARGET: f32 = 44.0;

/// Sets the light theme and the type sizes and spacing of `look`, when `look` differs from the
/// one applied last (`applied`).
pub fn apply(ctx: &egui::Context, look: Look, applied: &mut Option<Look>) {
    if *applied == Some(look) {
        return;
    }
    if applied.is_none() {
        ctx.set_theme(egui::Theme::Light);
    }
    *applied = Some(look);
    let k = if look.present { 1.35 } else { 1.0 };
    ctx.all_styles_mut(|style| {
        // Slider and drag-value numbers with the page's decimal mark.
        style.number_formatter = egui::style::NumberFormatter::new(|v, decimals| {
            super::i18n::num(&egui::emath::format_with_decimals_in_range(v, decimals))
        });
        style.text_styles = [
            (
                TextStyle::Heading,
                FontId::new(24.0 * k, FontFamily::Proportional),
            ),
            (
                TextStyle::Body,
                FontId::new(16.0 * k, FontFamily::Proportional),
            ),
            (
                TextStyle::Button,
                FontId::new(16.0 * k, FontFamily::Proportional),
            ),
            (
                TextStyle::Monospace,
                FontId::new(15.0 * k, FontFamily::Monospace),
            ),
            (
                TextStyle::Small,
                FontId::new(13.0 * k, FontFamily::Proportional),
            ),
        ]
        .into();
        style.spacing = egui::style::Spacing::default();
        let s = &mut style.spacing;
        s.item_spacing = egui::vec2(8.0, 6.0);
        s.slider_width = 150.0;
        if look.touch {
            s.button_padding = egui::vec2(12.0, 8.0);
            s.interact_size.y = TOUCH_TARGET;
            s.slider_rail_height = 10.0;
            s.icon_width = 22.0;
            s.icon_width_inner = 12.0;
            s.scroll.bar_width = 12.0;
        } else {
            s.button_padding = egui::vec2(8.0, 4.0);
            s.interact_size.y = 24.0 * k.min(1.2);
        }
    });
}
