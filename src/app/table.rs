//! The data table behind the plots: for the run shown, the paper study's five speeds and the
//! baseline, each panel's peak and its time (in the plotted view's units) and the seat's ISO
//! 2631-1 figures (a_w, VDV, comfort class) — the engine's run summaries, formatted, never
//! recomputed. Opened by its button above the plots or the key `T`, closed by Escape; drawn by
//! egui as a table in its AccessKit output (table, rows, column and row headers, cells), which
//! the page mirrors for screen readers.

use egui::accesskit::Role;
use egui::{Context, RichText, Ui, UiBuilder};

use super::RideLabApp;
use super::format::{format_sig, text_width};
use super::i18n::{num, tr, trf};
use super::view::{PANELS, column_of};
use crate::pipeline::response::RunSummary;
use crate::pipeline::simulate::COLUMNS;

/// The table's accessible name (and its window's title), in the page's language.
pub fn title() -> &'static str {
    tr("Figures behind the plots")
}

/// `v` to [`SIG`] significant digits with the page's decimal mark.
fn n(v: f64) -> String {
    num(&format_sig(v, SIG))
}

/// Significant digits of the figures (as the plots' descriptions give them).
const SIG: usize = 3;

/// The table as text: the column headers, then one row per run (its name first).
#[derive(Debug, Clone, PartialEq)]
pub struct Figures {
    /// Column headers, the first naming the runs' column.
    pub headers: Vec<String>,
    /// One row per run: its name, then one cell per header after the first.
    pub rows: Vec<Vec<String>>,
}

/// The row of one run named `name`: its four panels' peaks and times in `app`'s view, then the
/// seat's a_w, VDV and comfort class.
fn row(app: &RideLabApp, name: String, s: &RunSummary) -> Vec<String> {
    let mut cells = vec![name];
    // Predict-then-reveal: the seat's figures and comfort wait for "Reveal".
    let hidden = app.answer_hidden();
    let hide = || super::class::hidden_text().to_owned();
    for (_, dof, _) in PANELS {
        if hidden && dof == 0 {
            cells.extend([hide(), hide()]);
            continue;
        }
        let (col, scale, _) = column_of(app.view, dof);
        match s.peaks.get(COLUMNS[col]) {
            Some(p) => {
                cells.push(n(scale * p.value));
                cells.push(n(p.time));
            }
            None => cells.extend(["—".to_owned(), "—".to_owned()]),
        }
    }
    if hidden {
        cells.extend([hide(), hide(), hide()]);
        return cells;
    }
    let c = &s.seat_comfort;
    cells.push(n(c.aw_rms));
    cells.push(n(c.vdv));
    cells.push(tr(c.class.label()).to_owned());
    cells
}

/// The figures of what the plots show now: the five speeds (as computed so far) when the
/// paper study is on, the run shown (unless it is one of the five), the baseline.
pub fn figures(app: &RideLabApp) -> Figures {
    let mut headers = vec![tr("Run").to_owned()];
    for (title, dof, _) in PANELS {
        let (col, _, unit) = column_of(app.view, dof);
        headers.push(trf(
            "{title} {quantity} peak [{unit}]",
            &[
                ("title", &title()),
                ("quantity", &COLUMNS[col]),
                ("unit", &unit),
            ],
        ));
        headers.push(trf("{title} peak time [s]", &[("title", &title())]));
    }
    headers.push(tr("Seat a_w [m/s²]").to_owned());
    headers.push(tr("Seat VDV [m/s^1.75]").to_owned());
    headers.push(tr("Seat comfort (ISO 2631-1)").to_owned());
    let mut rows = Vec::new();
    let now = app.settings.scenario.speed_kmh;
    let mut shown_listed = false;
    if app.study_mode {
        for (v, r) in app.study_summaries() {
            let Ok(s) = r else { continue };
            let shown = (v - now).abs() < 1e-9;
            shown_listed |= shown;
            let speed = num(&format_sig(v, 4));
            let name = if shown {
                trf("{speed} km/h (shown)", &[("speed", &speed)])
            } else {
                format!("{speed} km/h")
            };
            rows.push(row(app, name, &s));
        }
    }
    if !shown_listed && let Some(s) = app.summary() {
        let name = trf(
            "{speed} km/h (shown)",
            &[("speed", &num(&format_sig(now, 4)))],
        );
        rows.push(row(app, name, s));
    }
    if let Some(b) = &app.baseline {
        let name = trf("baseline ({label})", &[("label", &b.label)]);
        rows.push(row(app, name, &b.run.summary));
    }
    Figures { headers, rows }
}

/// The "Data table" button (above the plots).
pub(super) fn button(app: &mut RideLabApp, ui: &mut Ui) {
    if ui
        .button(tr("Data table"))
        .on_hover_text(tr(
            "The figures behind the plots as a table: peaks, their times, a_w, VDV (also T)",
        ))
        .clicked()
    {
        app.table_open = true;
    }
}

/// The table's window, while open.
pub(super) fn window(app: &mut RideLabApp, ctx: &Context) {
    if !app.table_open {
        return;
    }
    let figures = figures(app);
    let view = app.view.in_sentence();
    let progress = app.study_progress().filter(|(done, all)| done < all);
    let mut open = true;
    let mut close = false;
    egui::Window::new(title())
        // The id of the English title (as `Window::new` makes it), whatever the language.
        .id(egui::Id::unique(Some("Figures behind the plots")))
        .open(&mut open)
        .collapsible(false)
        .resizable(true)
        .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .max_width(ctx.content_rect().width() - 16.0)
        .max_height(ctx.content_rect().height() - 16.0)
        .scroll([true, true])
        .show(ctx, |ui| {
            let mut note = trf(
                "Each panel's peak |value| and its time ({view} view); the seat's ISO 2631-1 \
                 weighted r.m.s. a_w, vibration dose value VDV and comfort class.",
                &[("view", &view)],
            );
            if let Some((done, all)) = progress {
                note += " ";
                note += &trf(
                    "Paper study: {done} of {all} speeds computed so far.",
                    &[("done", &done), ("all", &all)],
                );
            }
            ui.add(egui::Label::new(note).wrap());
            if figures.rows.is_empty() {
                ui.label(match app.run_error() {
                    Some(e) => super::announce::refusal_sentence(e),
                    None => tr("No run yet.").to_owned(),
                });
            } else {
                grid(ui, &figures);
            }
            if ui.button(tr("Close")).clicked() {
                close = true;
            }
        });
    if !open || close {
        app.table_open = false;
    }
}

/// Draws `f` as a table: a table node, a row node per line, header and data cells.
fn grid(ui: &mut Ui, f: &Figures) {
    let pad = ui.spacing().item_spacing.x * 2.0;
    let widths: Vec<f32> = (0..f.headers.len())
        .map(|c| {
            let head = text_width(ui, &f.headers[c], egui::TextStyle::Body);
            f.rows
                .iter()
                .filter_map(|r| r.get(c))
                .map(|t| text_width(ui, t, egui::TextStyle::Body))
                .fold(head.min(150.0), f32::max)
                + pad
        })
        .collect();
    let table = UiBuilder::new()
        .id_salt("ridelab_table")
        .accessibility_role(Role::Table)
        .accessibility_label(title());
    ui.scope_builder(table, |ui| {
        let line = |ui: &mut Ui, n: usize, cells: &[String], header: bool| {
            let row = UiBuilder::new()
                .id_salt(("ridelab_table_row", n))
                .layout(egui::Layout::left_to_right(egui::Align::Min))
                .accessibility_role(Role::Row);
            ui.scope_builder(row, |ui| {
                for (c, text) in cells.iter().enumerate() {
                    let role = match (header, c) {
                        (true, _) => Role::ColumnHeader,
                        (false, 0) => Role::RowHeader,
                        _ => Role::Cell,
                    };
                    let cell = UiBuilder::new()
                        .id_salt(("ridelab_table_cell", c))
                        .layout(egui::Layout::top_down(egui::Align::Min))
                        .accessibility_role(role);
                    ui.scope_builder(cell, |ui| {
                        let w = widths.get(c).copied().unwrap_or(80.0);
                        ui.set_width(w);
                        let text = RichText::new(text);
                        let text = if header || c == 0 {
                            text.strong()
                        } else {
                            text
                        };
                        ui.add(egui::Label::new(text).wrap());
                    });
                }
            });
        };
        line(ui, 0, &f.headers, true);
        ui.separator();
        for (n, r) in f.rows.iter().enumerate() {
            line(ui, n + 1, r, false);
        }
    });
}
