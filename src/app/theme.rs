//! Looks for a projector: a light theme, large type, generous spacing, and the colours
//! shared by plots and readout (colour-blind-safe Okabe–Ito palette).

use egui::{Color32, FontFamily, FontId, TextStyle};

use crate::analysis::comfort::ComfortClass;

/// The colours of one theme (each checked in `contrast` against that theme's backgrounds).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Palette {
    /// Main text.
    pub text: Color32,
    /// Warnings and refusals.
    pub warn: Color32,
    /// Errors.
    pub error: Color32,
    /// Notice background.
    pub notice_fill: Color32,
    /// The live run.
    pub live: Color32,
    /// The run shown over the paper study when its speed is none of the paper's five.
    pub current: Color32,
    /// The pinned baseline (dashed).
    pub baseline: Color32,
    /// The time scrubber.
    pub cursor: Color32,
    /// The paper's five speeds (Okabe–Ito hues; odd ones also dashed).
    pub speeds: [Color32; 5],
    /// The wheels fl, rl, fr, rr.
    pub wheels: [Color32; 4],
    /// The comfort bands' labels.
    pub band_label: Color32,
    /// The comfort classes, not uncomfortable to extremely uncomfortable.
    pub classes: [Color32; 6],
}

/// The light theme: Okabe–Ito hues, the light ones darkened to 3:1 on the light panels.
pub const LIGHT: Palette = Palette {
    text: Color32::from_rgb(20, 20, 24),
    warn: Color32::from_rgb(175, 70, 0),
    error: Color32::from_rgb(190, 20, 20),
    notice_fill: Color32::from_rgb(255, 244, 225),
    live: Color32::from_rgb(0, 114, 178),
    current: Color32::from_rgb(20, 20, 24),
    baseline: Color32::from_rgb(110, 110, 110),
    cursor: Color32::from_rgb(200, 0, 120),
    speeds: [
        Color32::from_rgb(0, 114, 178),
        Color32::from_rgb(0, 158, 115),
        Color32::from_rgb(180, 120, 0),
        Color32::from_rgb(213, 94, 0),
        Color32::from_rgb(190, 80, 150),
    ],
    wheels: [
        Color32::from_rgb(0, 114, 178),
        Color32::from_rgb(50, 140, 200),
        Color32::from_rgb(213, 94, 0),
        Color32::from_rgb(180, 120, 0),
    ],
    band_label: Color32::from_rgb(120, 70, 0),
    // Green to red, dark enough for text (4.5:1) on the light panels.
    classes: [
        Color32::from_rgb(0, 120, 55),
        Color32::from_rgb(70, 115, 0),
        Color32::from_rgb(125, 100, 0),
        Color32::from_rgb(170, 85, 0),
        Color32::from_rgb(190, 50, 0),
        Color32::from_rgb(180, 0, 20),
    ],
};

/// The dark theme: the same hues, lightened to 3:1 (curves) and 4.5:1 (text) on the dark
/// panels.
pub const DARK: Palette = Palette {
    text: Color32::from_rgb(230, 230, 235),
    warn: Color32::from_rgb(255, 170, 80),
    error: Color32::from_rgb(255, 120, 120),
    notice_fill: Color32::from_rgb(36, 28, 12),
    live: Color32::from_rgb(86, 180, 233),
    current: Color32::from_rgb(235, 235, 240),
    baseline: Color32::from_rgb(160, 160, 160),
    cursor: Color32::from_rgb(255, 100, 200),
    speeds: [
        Color32::from_rgb(86, 180, 233),
        Color32::from_rgb(0, 190, 140),
        Color32::from_rgb(230, 170, 0),
        Color32::from_rgb(240, 130, 60),
        Color32::from_rgb(220, 140, 200),
    ],
    wheels: [
        Color32::from_rgb(86, 180, 233),
        Color32::from_rgb(130, 200, 240),
        Color32::from_rgb(240, 130, 60),
        Color32::from_rgb(230, 170, 0),
    ],
    band_label: Color32::from_rgb(230, 180, 90),
    classes: [
        Color32::from_rgb(60, 200, 110),
        Color32::from_rgb(160, 210, 40),
        Color32::from_rgb(230, 200, 40),
        Color32::from_rgb(255, 160, 50),
        Color32::from_rgb(255, 110, 60),
        Color32::from_rgb(255, 90, 100),
    ],
};

thread_local! {
    /// Whether the page draws the dark theme (set by [`apply`]; per thread, as the language).
    static DARK_ON: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// The colours of the theme drawn now.
pub fn palette() -> &'static Palette {
    if DARK_ON.with(std::cell::Cell::get) {
        &DARK
    } else {
        &LIGHT
    }
}

/// Main text colour.
pub fn text() -> Color32 {
    palette().text
}
/// Warnings and refusals.
pub fn warn() -> Color32 {
    palette().warn
}
/// Errors.
pub fn error() -> Color32 {
    palette().error
}
/// Notice background.
pub fn notice_fill() -> Color32 {
    palette().notice_fill
}

/// The frame of a notice (the notice area, the linear tyre's notice above the plots).
pub fn notice_frame() -> egui::Frame {
    egui::Frame::new()
        .fill(notice_fill())
        .stroke(egui::Stroke::new(1.0, warn()))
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
                &[("error", &super::i18n::error_text(e))],
            ))
            .color(error()),
        )
        .wrap(),
    );
}
/// The live run.
pub fn live() -> Color32 {
    palette().live
}
/// The run shown over the paper study when its speed is none of the paper's five.
pub fn current() -> Color32 {
    palette().current
}
/// The pinned baseline (dashed).
pub fn baseline() -> Color32 {
    palette().baseline
}
/// The time scrubber.
pub fn cursor() -> Color32 {
    palette().cursor
}
/// The paper's five speeds.
pub fn speeds() -> [Color32; 5] {
    palette().speeds
}
/// The wheels fl, rl, fr, rr.
pub fn wheels() -> [Color32; 4] {
    palette().wheels
}

/// Colour of a comfort class, green (not uncomfortable) to red (extremely uncomfortable).
pub fn class_color(c: ComfortClass) -> Color32 {
    let k = palette().classes;
    match c {
        ComfortClass::NotUncomfortable => k[0],
        ComfortClass::ALittleUncomfortable => k[1],
        ComfortClass::FairlyUncomfortable => k[2],
        ComfortClass::Uncomfortable => k[3],
        ComfortClass::VeryUncomfortable => k[4],
        ComfortClass::ExtremelyUncomfortable => k[5],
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
    /// The dark theme (the system prefers it).
    pub dark: bool,
}

impl Look {
    /// The look for a touch screen or not, presentation mode or not, and the system's theme.
    pub fn of(ctx: &egui::Context, touch: bool, present: bool) -> Self {
        Self {
            touch,
            present,
            dark: ctx.system_theme() == Some(egui::Theme::Dark),
        }
    }
}

/// Height (points = CSS px) of buttons, tabs, sliders and fields on a touch screen.
pub const TOUCH_TARGET: f32 = 44.0;

/// Sets the light theme and the type sizes and spacing of `look`, when `look` differs from the
/// one applied last (`applied`).
pub fn apply(ctx: &egui::Context, look: Look, applied: &mut Option<Look>) {
    if *applied == Some(look) {
        return;
    }
    ctx.set_theme(if look.dark {
        egui::Theme::Dark
    } else {
        egui::Theme::Light
    });
    DARK_ON.with(|d| d.set(look.dark));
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
