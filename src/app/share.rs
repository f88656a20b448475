//! "Share with class": a dialog that builds a class link — the page address, `#`, the current
//! settings and the view entries chosen here (which controls to show and to lock,
//! predict-then-reveal, embedding, presentation mode, the language) — shows it as text, draws
//! its QR code large (dark modules on white with a 4-module quiet zone, in any theme) and
//! copies it. Escape or "Close" closes it.

use egui::{Color32, Context, RichText, Ui};

use super::class::{PanelGroup, link_entries};
use super::i18n::labels::word;
use super::i18n::{tr, trf};
use super::{PlatformRequest, RideLabApp};
use crate::settings::Key;

/// Modules of quiet zone around the code (the QR standard's four).
pub const QUIET: usize = 4;

/// The dialog's state: open or not, and the choices made in it.
#[derive(Debug, Default)]
pub struct ShareDialog {
    open: bool,
    shown: Vec<Key>,
    locked: Vec<Key>,
    reveal: bool,
    embed: bool,
    present: bool,
}

/// The QR code of `text` (error correction Medium): its size in modules and the modules, row by
/// row, `true` for dark; or why it cannot be made (a link too long for a QR code).
pub fn qr_modules(text: &str) -> Result<(usize, Vec<bool>), String> {
    let qr = qrcodegen::QrCode::encode_text(text, qrcodegen::QrCodeEcc::Medium).map_err(|_| {
        trf(
            "The link is too long for a QR code ({n} characters); share it as text, or show \
             fewer controls.",
            &[("n", &text.chars().count())],
        )
    })?;
    let n = usize::try_from(qr.size()).unwrap_or(0);
    let mut modules = Vec::with_capacity(n * n);
    for y in 0..qr.size() {
        for x in 0..qr.size() {
            modules.push(qr.get_module(x, y));
        }
    }
    Ok((n, modules))
}

impl RideLabApp {
    /// Opens the "Share with class" dialog, its choices taken from the view as it is.
    pub fn open_share(&mut self) {
        let all = self.panel_keys();
        let shown: Vec<Key> = all.into_iter().filter(|k| self.control_shown(*k)).collect();
        let locked = shown
            .iter()
            .copied()
            .filter(|k| self.control_locked(*k))
            .collect();
        self.share = ShareDialog {
            open: true,
            shown,
            locked,
            reveal: self.reveal_mode(),
            embed: self.embedded(),
            present: self.present(),
        };
    }

    /// Whether the "Share with class" dialog is open.
    pub fn share_open(&self) -> bool {
        self.share.open
    }

    /// Closes the dialog.
    pub fn close_share(&mut self) {
        self.share.open = false;
    }

    /// Every control the panel has now, in its order.
    fn panel_keys(&self) -> Vec<Key> {
        PanelGroup::ALL
            .iter()
            .flat_map(|g| g.keys(&self.settings))
            .collect()
    }

    /// The hash of the dialog's link: the settings, then `present`, `lang`, `controls`, `lock`,
    /// `reveal`, `embed` as chosen (`""` when there is nothing to carry).
    pub fn share_hash(&self) -> String {
        let d = &self.share;
        let all = self.panel_keys();
        let shown: Vec<Key> = all
            .iter()
            .copied()
            .filter(|k| d.shown.contains(k))
            .collect();
        let controls = (shown.len() < all.len()).then_some(shown.as_slice());
        let locked: Vec<Key> = shown
            .iter()
            .copied()
            .filter(|k| d.locked.contains(k))
            .collect();
        let mut entries: Vec<String> = Vec::new();
        let settings = self.settings_string();
        if !settings.is_empty() {
            entries.push(settings);
        }
        if d.present {
            entries.push("present=1".to_owned());
        }
        if self.language_chosen() {
            entries.push(format!("lang={}", self.language().code()));
        }
        entries.extend(link_entries(controls, &locked, d.reveal, d.embed));
        if entries.is_empty() {
            String::new()
        } else {
            format!("#{}", entries.join("&"))
        }
    }

    /// The dialog's whole link: the page address, then [`RideLabApp::share_hash`].
    pub fn share_link(&self) -> String {
        format!("{}{}", self.page_address(), self.share_hash())
    }

    /// Ticks or unticks control `key` in the dialog (`shown`, or `lock` when `lock`).
    pub fn share_choose(&mut self, key: Key, lock: bool, on: bool) {
        let d = &mut self.share;
        let list = if lock { &mut d.locked } else { &mut d.shown };
        list.retain(|k| *k != key);
        if on {
            list.push(key);
        }
    }
}

/// The "Share with class" button (beside "Copy link").
pub(super) fn button(app: &mut RideLabApp, ui: &mut Ui) {
    if ui
        .button(tr("Share with class"))
        .on_hover_text(tr(
            "A link and a QR code for students: choose the controls they see and lock, \
             predict-then-reveal, embedding",
        ))
        .clicked()
    {
        app.open_share();
    }
}

/// The dialog, while open.
pub(super) fn window(app: &mut RideLabApp, ctx: &Context) {
    if !app.share.open {
        return;
    }
    // Escape closes the dialog (and nothing else this frame).
    if ctx.input_mut(|i| i.consume_key(egui::Modifiers::NONE, egui::Key::Escape)) {
        app.close_share();
        return;
    }
    let screen = ctx.content_rect();
    let w = (screen.width() - 48.0).max(200.0);
    let h = (screen.height() - 48.0).max(200.0);
    let mut close = false;
    egui::Modal::new(egui::Id::unique("ridelab_share")).show(ctx, |ui| {
        ui.set_width(w);
        ui.set_height(h);
        let heading = ui.heading(tr("Share with class"));
        super::describe::heading(&heading, 2);
        let link = app.share_link();
        let qr = qr_modules(&link);
        let wide = w >= 760.0;
        if wide {
            let options_w = (w * 0.42).clamp(340.0, 480.0);
            let side = (w - options_w - 24.0).min(h - 60.0).max(120.0);
            ui.horizontal_top(|ui| {
                ui.vertical(|ui| {
                    ui.set_width(options_w);
                    link_row(app, ui, &link, &mut close);
                    ui.separator();
                    egui::ScrollArea::vertical()
                        .id_salt("ridelab_share_options")
                        .max_height(ui.available_height())
                        .show(ui, |ui| options(app, ui));
                });
                ui.separator();
                qr_view(ui, &qr, &link, side);
            });
        } else {
            egui::ScrollArea::vertical()
                .id_salt("ridelab_share_options")
                .max_height(h - 40.0)
                .show(ui, |ui| {
                    link_row(app, ui, &link, &mut close);
                    let side = (ui.available_width() - 8.0).min(h).max(120.0);
                    qr_view(ui, &qr, &link, side);
                    ui.separator();
                    options(app, ui);
                });
        }
    });
    if close {
        app.close_share();
    }
}

/// The link as text, "Copy link" and "Close".
fn link_row(app: &mut RideLabApp, ui: &mut Ui, link: &str, close: &mut bool) {
    let label = ui.label(RichText::new(tr("Class link")).strong());
    let mut text = link;
    ui.add(
        egui::TextEdit::multiline(&mut text)
            .desired_rows(2)
            .desired_width(f32::INFINITY)
            .id_salt("ridelab_share_link"),
    )
    .labelled_by(label.id);
    ui.horizontal(|ui| {
        if ui
            .button(RichText::new(tr("Copy link")).strong())
            .on_hover_text(tr("Copy the class link"))
            .clicked()
        {
            let hash = app.share_hash();
            app.outbox.push(PlatformRequest::CopyToClipboard(hash));
        }
        if ui.button(tr("Close")).clicked() {
            *close = true;
        }
    });
}

/// The choices: the controls to show and to lock, by group; reveal, embed, present.
fn options(app: &mut RideLabApp, ui: &mut Ui) {
    ui.add(
        egui::Label::new(tr(
            "Choose what the students see; the link and the code follow.",
        ))
        .wrap(),
    );
    let d = &mut app.share;
    ui.checkbox(
        &mut d.reveal,
        tr("Predict, then reveal: hide the comfort figures and the seat's curve until Reveal"),
    );
    ui.checkbox(
        &mut d.embed,
        tr("Embed: the plots and the chosen controls, no top bar"),
    );
    ui.checkbox(&mut d.present, tr("Presentation mode"));
    ui.add_space(4.0);
    ui.horizontal(|ui| {
        ui.label(RichText::new(tr("Controls to show")).strong());
        if ui.small_button(tr("Show all")).clicked() {
            app.share.shown = app.panel_keys();
        }
        if ui.small_button(tr("Show none")).clicked() {
            app.share.shown.clear();
        }
    });
    for g in PanelGroup::ALL {
        ui.label(RichText::new(g.title()).strong().small());
        for key in g.keys(&app.settings) {
            let d = &app.share;
            let mut shown = d.shown.contains(&key);
            let mut locked = d.locked.contains(&key);
            let (show_changed, lock_changed) = ui
                .horizontal(|ui| {
                    let s = ui
                        .checkbox(
                            &mut shown,
                            trf(
                                "{word} ({name})",
                                &[("word", &word(key)), ("name", &key.name())],
                            ),
                        )
                        .accessible_name(trf(
                            "Show {word} ({name})",
                            &[("word", &word(key)), ("name", &key.name())],
                        ))
                        .changed();
                    let l = ui
                        .add_enabled(shown, egui::Checkbox::new(&mut locked, tr("lock")))
                        .accessible_name(trf("Lock {name}", &[("name", &key.name())]))
                        .changed();
                    (s, l)
                })
                .inner;
            if show_changed {
                app.share_choose(key, false, shown);
            }
            if lock_changed {
                app.share_choose(key, true, locked);
            }
        }
    }
}

/// The QR code of `link` drawn `side` points wide, or why there is none.
fn qr_view(ui: &mut Ui, qr: &Result<(usize, Vec<bool>), String>, link: &str, side: f32) {
    let (n, modules) = match qr {
        Ok(q) => q,
        Err(e) => {
            ui.add(egui::Label::new(RichText::new(e.as_str()).color(super::theme::error())).wrap());
            return;
        }
    };
    let (rect, resp) = ui.allocate_exact_size(egui::vec2(side, side), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, Color32::WHITE);
    // Whole pixels per module, so that no seam shows between modules.
    let ppp = ui.ctx().pixels_per_point();
    let cells = (n + 2 * QUIET) as f32;
    let px = ((side * ppp / cells).floor()).max(1.0);
    let m = px / ppp;
    let origin = rect.center() - egui::vec2(m * cells / 2.0, m * cells / 2.0);
    let origin = egui::pos2(
        (origin.x * ppp).round() / ppp,
        (origin.y * ppp).round() / ppp,
    );
    for y in 0..*n {
        let mut x = 0;
        while x < *n {
            if modules[y * n + x] {
                let start = x;
                while x < *n && modules[y * n + x] {
                    x += 1;
                }
                let min = origin + egui::vec2((start + QUIET) as f32 * m, (y + QUIET) as f32 * m);
                let r = egui::Rect::from_min_size(min, egui::vec2((x - start) as f32 * m, m));
                painter.rect_filled(r, 0.0, Color32::BLACK);
            } else {
                x += 1;
            }
        }
    }
    let name = tr("QR code of the class link");
    resp.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, name));
    super::describe::expose(ui, resp.id, name, link);
}
