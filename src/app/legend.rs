//! The shared legend: coloured swatches and labels in a wrapping row drawn outside the plots
//! (above a tab's panels, beside the road plot's title, above a record's axes), so that no
//! legend inside a plot hides a curve.

use egui::{Color32, RichText, Ui};

use super::theme;

/// One entry of a shared legend (drawn outside the plots by [`legend`]).
pub struct LegendEntry {
    /// The curve's name.
    pub label: String,
    /// Its colour.
    pub color: Color32,
    /// Drawn dashed.
    pub dashed: bool,
    /// Drawn bold (the current speed).
    pub strong: bool,
}

/// A row of coloured swatches and labels (wraps on a narrow screen).
pub fn legend(ui: &mut Ui, entries: &[LegendEntry]) {
    text_rows(ui, |ui| legend_items(ui, entries));
}

/// A wrapping row of text only: its lines as high as the text, not as a (touch-sized) button.
pub fn text_rows<R>(ui: &mut Ui, add: impl FnOnce(&mut Ui) -> R) -> R {
    ui.scope(|ui| {
        ui.spacing_mut().interact_size.y = 0.0;
        ui.horizontal_wrapped(add).inner
    })
    .inner
}

pub fn legend_items(ui: &mut Ui, entries: &[LegendEntry]) {
    for e in entries {
        legend_item(ui, e);
    }
}

/// One swatch and its label, allocated as one piece so that a wrapping row moves them to the
/// next line together (a nested horizontal layout would not wrap).
fn legend_item(ui: &mut Ui, e: &LegendEntry) {
    let text = RichText::new(e.label.as_str()).color(theme::text());
    let text = if e.strong { text.strong() } else { text };
    let galley = egui::WidgetText::from(text).into_galley(
        ui,
        Some(egui::TextWrapMode::Extend),
        f32::INFINITY,
        egui::TextStyle::Body,
    );
    let (swatch_w, gap, after) = (24.0, 4.0, 6.0);
    let size = egui::vec2(
        swatch_w + gap + galley.size().x + after,
        galley.size().y.max(12.0),
    );
    let (rect, response) = ui.allocate_exact_size(size, egui::Sense::hover());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, galley.text()));
    let y = rect.center().y;
    let stroke = egui::Stroke::new(if e.strong { 4.0 } else { 3.0 }, e.color);
    let ends = [
        egui::pos2(rect.left(), y),
        egui::pos2(rect.left() + swatch_w, y),
    ];
    if e.dashed {
        ui.painter()
            .extend(egui::Shape::dashed_line(&ends, stroke, 5.0, 3.0));
    } else {
        ui.painter().line_segment(ends, stroke);
    }
    let pos = egui::pos2(rect.left() + swatch_w + gap, y - galley.size().y / 2.0);
    ui.painter().galley(pos, galley, theme::text());
}
