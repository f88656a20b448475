//! The ISO 2631-1 Annex C comfort bands as drawn on plots: their edges and classes, the fill
//! of each band and the labels of the edges on screen (on both signs of an acceleration, or
//! above zero for r.m.s. values).

use egui::{Color32, Ui};
use egui_plot::PlotTransform;

use super::i18n::{num, tr};

/// The ISO 2631-1 Annex C band edges (m/s²) and the class from each edge up (the English
/// class names of [`crate::analysis::comfort::ComfortClass::label`]: shown through `tr`).
pub const BANDS: [(f64, f64, &str); 5] = [
    (0.315, 0.5, "a little uncomfortable"),
    (0.5, 0.8, "fairly uncomfortable"),
    (0.8, 1.25, "uncomfortable"),
    (1.25, 2.0, "very uncomfortable"),
    (2.0, 1e6, "extremely uncomfortable"),
];

/// The fill of band `i` (0 = a little uncomfortable), darker up the classes.
pub fn band_fill(i: usize) -> Color32 {
    let c = [
        Color32::from_rgba_unmultiplied(150, 200, 0, 28),
        Color32::from_rgba_unmultiplied(230, 200, 0, 32),
        Color32::from_rgba_unmultiplied(240, 140, 0, 34),
        Color32::from_rgba_unmultiplied(230, 70, 0, 34),
        Color32::from_rgba_unmultiplied(200, 0, 20, 34),
    ];
    c[i.min(c.len() - 1)]
}

/// The label of the band edge `lo` (m/s²) of class `name`: "0.315 m/s² a little uncomfortable".
fn edge_label(lo: f64, name: &str) -> String {
    format!("{} m/s² {}", num(&lo.to_string()), tr(name))
}

/// Labels the band edges on screen, above +edge and below −edge (the bands drawn on both
/// signs of an acceleration), at the plot's left edge.
pub fn signed_labels(ui: &Ui, transform: &PlotTransform) {
    let frame = *transform.frame();
    let b = transform.bounds();
    let painter = ui.painter().with_clip_rect(frame);
    let font = egui::FontId::proportional(12.0);
    for (lo, _, name) in BANDS {
        for sign in [1.0, -1.0] {
            let y = sign * lo;
            if y > b.min()[1] && y < b.max()[1] {
                let pos = transform.position_from_point(&egui_plot::PlotPoint::new(b.min()[0], y));
                let anchor = if sign > 0.0 {
                    egui::Align2::LEFT_BOTTOM
                } else {
                    egui::Align2::LEFT_TOP
                };
                painter.text(
                    egui::pos2(frame.left() + 4.0, pos.y),
                    anchor,
                    edge_label(lo, name),
                    font.clone(),
                    super::theme::palette().band_label,
                );
            }
        }
    }
}

/// Names the band edges on screen, at the plot's left edge, leaving out those too close to
/// the one below to be read.
pub fn labels_above_zero(ui: &Ui, transform: &PlotTransform) {
    let frame = *transform.frame();
    let b = transform.bounds();
    let painter = ui.painter().with_clip_rect(frame);
    let font = egui::FontId::proportional(12.0);
    let mut below = f32::INFINITY;
    for (lo, _, name) in BANDS {
        if !(lo > b.min()[1] && lo < b.max()[1]) {
            continue;
        }
        let y = transform
            .position_from_point(&egui_plot::PlotPoint::new(b.min()[0], lo))
            .y;
        if below - y < 15.0 {
            continue;
        }
        below = y;
        // Above its edge, or below it when the edge is near the top of the plot.
        let anchor = if y - frame.top() < 16.0 {
            egui::Align2::LEFT_TOP
        } else {
            egui::Align2::LEFT_BOTTOM
        };
        painter.text(
            egui::pos2(frame.left() + 4.0, y),
            anchor,
            edge_label(lo, name),
            font.clone(),
            super::theme::palette().band_label,
        );
    }
}
