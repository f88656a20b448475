//! Text alternatives of the plots for screen readers: each plot gets a name (its title) and a
//! description in numbers — each curve's peak and its time, from the engine's run summaries,
//! and the ISO 2631-1 comfort lines where they are drawn — in egui's AccessKit output (an
//! image node), which the page mirrors.

use egui::Ui;

use super::RideLabApp;
use super::format::format_sig;
use super::runs::RunData;
use crate::pipeline::response::RunSummary;
use crate::pipeline::simulate::COLUMNS;

/// Names plot `id` `name` and describes it with `description` (a role=img node).
pub(super) fn expose(ui: &Ui, id: egui::Id, name: &str, description: &str) {
    ui.ctx().accesskit_node_builder(id, |b| {
        b.set_role(egui::accesskit::Role::Image);
        b.set_label(name);
        b.set_description(description);
    });
}

/// Marks the label `r` a heading of `level` (1 the page's title, 2 a panel's).
pub(super) fn heading(r: &egui::Response, level: usize) {
    r.ctx.accesskit_node_builder(r.id, |b| {
        // A label's text is its value; a heading's is its name.
        if let Some(text) = b.value().map(str::to_owned) {
            b.set_label(text);
        }
        b.set_role(egui::accesskit::Role::Heading);
        b.set_level(level);
    });
}

/// "peak 18.1 mm at 0.52 s" for column `col` of `s`, in display units (`scale`, `unit`).
fn peak_text(s: &RunSummary, col: usize, scale: f64, unit: &str) -> Option<String> {
    let p = s.peaks.get(COLUMNS[col])?;
    Some(format!(
        "peak {} {unit} at {} s",
        format_sig(scale * p.value, 3),
        format_sig(p.time, 3)
    ))
}

/// The description of a time-history plot of column `col`: the peak of each curve drawn
/// (the five speeds of the paper study, the run shown, the baseline), then `extra`.
pub(super) fn curves(
    app: &RideLabApp,
    run: &RunData,
    col: usize,
    scale: f64,
    unit: &str,
    extra: &str,
) -> String {
    let mut parts: Vec<String> = Vec::new();
    let now = run.settings.scenario.speed_kmh;
    let study = app.study.as_ref().filter(|_| app.study_mode);
    let mut current_listed = false;
    if let Some(study) = study {
        for (v, r) in &study.runs {
            if let Some(Ok(r)) = r
                && let Some(p) = peak_text(&r.summary, col, scale, unit)
            {
                let mark = if (v - now).abs() < 1e-9 {
                    current_listed = true;
                    " (the run shown)"
                } else {
                    ""
                };
                parts.push(format!("{} km/h{mark}: {p}", format_sig(*v, 4)));
            }
        }
    }
    if !current_listed && let Some(p) = peak_text(&run.summary, col, scale, unit) {
        parts.push(format!("{} km/h (the run shown): {p}", format_sig(now, 4)));
    }
    if let Some(b) = &app.baseline
        && let Some(p) = peak_text(&b.run.summary, col, scale, unit)
    {
        parts.push(format!("baseline ({}): {p}", b.label));
    }
    let mut text = parts.join("; ");
    if !extra.is_empty() {
        text += ". ";
        text += extra;
    }
    text
}

/// The comfort lines drawn on the seat's and body's accelerations: "ISO 2631-1 comfort
/// lines at 0.315, 0.5, … m/s²; the seat's a_w is 0.29 m/s², not uncomfortable".
pub(super) fn comfort_lines(run: &RunData, edges: &[f64]) -> String {
    let list: Vec<String> = edges.iter().map(|e| format_sig(*e, 3)).collect();
    let c = &run.summary.seat_comfort;
    format!(
        "ISO 2631-1 comfort lines at ±{} m/s²; the seat's weighted a_w is {} m/s², {}",
        list.join(", "),
        format_sig(c.aw_rms, 2),
        c.class.label()
    )
}
