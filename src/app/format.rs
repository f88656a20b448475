//! Numbers and text as shown: significant digits, a setting's value, and the width a text
//! takes on one line (what a row's fit is judged by).

use egui::Ui;

use crate::settings::{Key, Value};

/// A setting's value as shown to people: numbers to 6 significant digits.
pub fn display_value(v: Value, key: Key) -> String {
    match v {
        Value::Number(x) => format_sig(x, 6),
        other => other.text(key),
    }
}

/// `v` with at most `sig` significant digits, without trailing zeros or exponent for
/// ordinary magnitudes.
pub fn format_sig(v: f64, sig: usize) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v == 0.0 {
            "0".to_owned()
        } else {
            v.to_string()
        };
    }
    let mag = v.abs().log10().floor() as i32;
    if !(-4..=9).contains(&mag) {
        return format!("{:.*e}", sig.saturating_sub(1), v);
    }
    let decimals = (sig as i32 - 1 - mag).max(0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        s
    }
}

/// The width (points) of `text` on one line in `style`: what a row's fit is judged by.
pub fn text_width(ui: &Ui, text: &str, style: egui::TextStyle) -> f32 {
    let font = style.resolve(ui.style());
    ui.painter()
        .layout_no_wrap(text.to_owned(), font, egui::Color32::BLACK)
        .size()
        .x
}
