//! The egui interface of RideLab: inputs, the paper's four time histories, the comfort readout
//! — arranged for the screen by [`layout`] (phone, tablet, laptop, projector, presentation
//! mode) — and the platform boundary for the browser glue.
//!
//! It depends on `egui`, `egui_plot` and the engine only, so native tests drive it headless
//! with `egui_kittest`; the `eframe::App` glue lives in `crate::web` (wasm32 only) and talks
//! to the app through plain Rust: [`RideLabApp::from_settings`], [`RideLabApp::apply_hash`],
//! [`RideLabApp::settings_string`], [`RideLabApp::take_outbox`] ([`PlatformRequest`]),
//! [`RideLabApp::file_opened`] and the JS handle (`handle_*`).
//!
//! Every change of a setting — slider, typed field, link, file, JS handle, extras view — goes
//! through one path ([`RideLabApp::set`] with a typed [`Key`] and [`Value`] → the engine's
//! [`Settings::set`] and [`Settings::check_run`]), which re-runs the engine at once and asks the
//! platform to save. Text is parsed only where it arrives ([`RideLabApp::set_value`]).

mod announce;
mod bands;
mod class;
mod contact_notice;
#[cfg(test)]
mod contrast;
pub mod decimate;
mod describe;
pub mod extras;
mod format;
mod handle;
pub mod i18n;
mod io;
mod keys;
mod language;
pub mod layout;
mod legend;
mod lessons;
mod mode;
mod panel;
mod plots;
mod readout;
mod record;
mod runs;
pub mod share;
pub mod study_request;
mod tab;
mod table;
mod tabs;
mod theme;
pub mod tune_request;
mod view;

use std::collections::HashMap;
use std::sync::Arc;

pub use crate::settings::Settings;

use crate::InputError;
use crate::model::contact::Contact;
use crate::model::vehicle::{Group, PARAMETERS, Vehicle};
use crate::pipeline::response::RunSummary;
use crate::pipeline::scenario::Scenario;
use crate::road::RoadSpec;
use crate::settings::{Key, Value};
use format::display_value;
pub use lessons::{Lesson, lessons};
pub use record::FileKind;
pub use record::floor_request;
pub use runs::UI_MAX_STEPS;
use runs::{Baseline, RunData, RunResult, Study};
pub use tab::Tab;
pub use view::View;

/// What the app asks of the platform (the browser glue), collected by
/// [`RideLabApp::take_outbox`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PlatformRequest {
    /// Write this settings string (the `name=value&…` form) to localStorage now. Emitted
    /// whenever the settings change (at most once per frame or call).
    SaveSettings(String),
    /// Replace the page's URL hash with this (`#name=value&…`, or `""` for all defaults:
    /// clear the hash). Emitted with every `SaveSettings`; use `history.replaceState` so it
    /// does not fire `hashchange` (if it does, [`RideLabApp::apply_hash`] is a no-op for the
    /// current state anyway).
    SetHash(String),
    /// Copy this text to the clipboard. For "Copy link" it is the hash `#…` (or `""` for
    /// the defaults): prepend `location.origin + location.pathname`.
    CopyToClipboard(String),
    /// Offer a file for download.
    Download {
        /// Suggested file name, e.g. `ridelab-paper1-60kmh.csv`.
        filename: String,
        /// MIME type, e.g. `text/csv`.
        mime: String,
        /// The file's text.
        contents: String,
    },
    /// Open a file picker (accept `.json` parameter files and `.csv` road profiles or
    /// records) and hand the chosen file to [`RideLabApp::file_opened`] (routed by content,
    /// [`FileKind::of`]).
    OpenFile,
    /// Download a PNG picture of the app as it is drawn (the frame after this request),
    /// named `filename` (e.g. `ridelab-paper1-60kmh.png`).
    SavePicture {
        /// Suggested file name.
        filename: String,
    },
    /// Open a file picker for an accelerometer record (`.csv`, `.txt`) and hand the chosen
    /// file to [`RideLabApp::record_opened`] ("Open record…").
    OpenRecord,
    /// Open a file picker for a seat-pan record (`.csv`, `.txt`) and hand the chosen file to
    /// [`RideLabApp::seat_record_opened`] ("Open seat record…" in "Seat on this floor").
    OpenSeatRecord,
    /// Say this sentence to screen readers (the page's polite live region): each new run's
    /// result and the notices (`announce`).
    Announce(String),
    /// Fetch the table of a language (`url`, relative to the page, e.g. `lang/de.json`) and
    /// hand its text, or why it failed, to [`RideLabApp::language_loaded`] with `code`.
    LoadLanguage {
        /// The language's code (`de`).
        code: String,
        /// Where its table is.
        url: String,
    },
}

/// Which part of the settings a "Reset" button restores.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ResetScope {
    /// One vehicle group (Table I values).
    Vehicle(Group),
    /// The current road's settings (its defaults; the kind stays).
    Road,
    /// Tyre contact and end stops (the paper's linear tyre, no stops).
    Contact,
    /// The speed (60 km/h).
    Speed,
    /// dt, duration, γ, β (automatic, ½, ¼).
    Advanced,
}

/// The RideLab user interface state.
pub struct RideLabApp {
    settings: Settings,
    run: RunResult,
    baseline: Option<Baseline>,
    study: Option<Study>,
    study_mode: bool,
    view: View,
    tab: Tab,
    time_s: f64,
    notices: Vec<String>,
    /// A link applied before its language's table arrived, and the notices it gave then.
    relink: Option<(String, Vec<String>)>,
    field_errors: HashMap<Key, String>,
    edits: HashMap<Key, String>,
    outbox: Vec<PlatformRequest>,
    settings_dirty: bool,
    hash_dirty: bool,
    clock: Option<fn() -> f64>,
    next_id: u64,
    layout: layout::ViewState,
    plot_cache: decimate::PlotCache,
    tabs: tabs::TabViews,
    record: record::RecordView,
    /// Say each run's result and the notices through the outbox ([`PlatformRequest::Announce`]).
    announce: bool,
    /// The "Keyboard shortcuts" list is open (`keys`).
    shortcuts_open: bool,
    /// The data table of the plots' figures is open (`table`).
    table_open: bool,
    /// The one-key shortcuts (`?`, `T`) are off (WCAG 2.1.4: they can be turned off).
    single_keys_off: bool,
    /// The language the page speaks ([`language`]).
    lang: i18n::Lang,
    /// Whether a link, the saved settings or the picker chose it.
    lang_chosen: bool,
    /// The "Lessons" window ([`lessons`]).
    lessons: lessons::LessonsView,
    /// The class link's view (`controls`, `lock`, `reveal`, `embed`) and "Share with class".
    class: class::ClassView,
    /// The "Share with class" dialog.
    share: share::ShareDialog,
}

impl Default for RideLabApp {
    fn default() -> Self {
        Self::assemble(Settings::default(), None)
    }
}

impl RideLabApp {
    /// The app on `settings` with everything else at its start, the run of `settings` made
    /// (the one run of start-up, timed when `clock` is given).
    fn assemble(settings: Settings, clock: Option<fn() -> f64>) -> Self {
        let run = runs::compute(1, &settings, clock);
        let mut tabs = tabs::TabViews::default();
        tabs.tune.clock = clock;
        Self {
            settings,
            run,
            baseline: None,
            study: None,
            study_mode: true,
            view: View::Displacement,
            tab: Tab::TimeHistories,
            time_s: 0.0,
            notices: Vec::new(),
            relink: None,
            field_errors: HashMap::new(),
            edits: HashMap::new(),
            outbox: Vec::new(),
            settings_dirty: false,
            hash_dirty: false,
            clock,
            next_id: 1,
            layout: layout::ViewState::default(),
            plot_cache: decimate::PlotCache::default(),
            tabs,
            record: record::RecordView::default(),
            announce: false,
            shortcuts_open: false,
            table_open: false,
            single_keys_off: false,
            lang: i18n::Lang::En,
            lang_chosen: false,
            lessons: lessons::LessonsView::default(),
            class: class::ClassView::default(),
            share: share::ShareDialog::default(),
        }
    }
}

/// The window title / page heading.
pub const TITLE: &str = "RideLab — 8-DOF ride simulator (Newmark average acceleration, ISO 2631-1)";

impl RideLabApp {
    /// Draw the whole interface into `ui`, arranged for its width ([`layout`]).
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        // This frame speaks the app's language (English until its table has arrived).
        let lang = self.lang;
        i18n::set_current(if i18n::is_loaded(lang) {
            lang
        } else {
            i18n::Lang::En
        });
        lessons::handle_escape(self, ui.ctx());
        share::window(self, ui.ctx());
        keys::handle(self, ui.ctx());
        layout::show(self, ui);
        keys::window(self, ui.ctx());
        lessons::window(self, ui.ctx());
        table::window(self, ui.ctx());
        record::drop_hint(ui.ctx());
    }

    /// The user asked for less motion (`prefers-reduced-motion: reduce`): nothing moves by
    /// itself — the modes view starts still (drawn at its extreme; its "animate" box restarts
    /// it) and the car animation waits for Play, as it always does.
    pub fn set_reduced_motion(&mut self, reduce: bool) {
        if reduce {
            self.tabs.modes.animate = false;
            self.tabs.car.playing = false;
        }
    }

    /// Whether anything animates by itself (the modes view's oscillation, the car playing).
    pub fn animates_by_itself(&self) -> bool {
        self.tabs.modes.animate || self.tabs.car.playing
    }

    /// Whether the "Keyboard shortcuts" list is open.
    pub fn shortcuts_open(&self) -> bool {
        self.shortcuts_open
    }

    /// Whether the data table of the plots' figures is open.
    pub fn table_open(&self) -> bool {
        self.table_open
    }

    /// Opens or closes the data table of the plots' figures.
    pub fn set_table_open(&mut self, open: bool) {
        self.table_open = open;
    }

    fn notice_area(&mut self, ui: &mut egui::Ui) {
        let mut dismiss = None;
        for (i, n) in self.notices.iter().enumerate() {
            theme::notice_frame().show(ui, |ui| {
                ui.horizontal(|ui| {
                    if ui.button(i18n::tr("Dismiss")).clicked() {
                        dismiss = Some(i);
                    }
                    ui.add(egui::Label::new(egui::RichText::new(n).color(theme::text())).wrap());
                });
            });
        }
        if let Some(i) = dismiss {
            self.notices.remove(i);
        }
        if self.notices.len() > 1 && ui.button(i18n::tr("Dismiss all notices")).clicked() {
            self.notices.clear();
        }
    }

    // ---- the one path for changes ------------------------------------------------------

    /// Sets one setting, exactly as the interface does: the engine checks the value on its own
    /// and the run it leads to ([`Settings::set`], [`Settings::check_run`] within the page's
    /// step limit); on success the run is redone at once and the settings saved (a
    /// `SaveSettings` request); on error nothing changes and the message, naming the field,
    /// is shown beside the input of `key`.
    pub fn set(&mut self, key: Key, value: Value) -> Result<(), InputError> {
        let mut next = self.settings.clone();
        let checked = next
            .set(key, value)
            .and_then(|()| next.check_run(UI_MAX_STEPS).map(drop))
            .map_err(runs::page_limit_note);
        if let Err(e) = checked {
            self.refuse(key, &e);
            return Err(e);
        }
        self.field_errors.remove(&key);
        if next != self.settings {
            self.settings = next;
            self.settings_changed();
        }
        Ok(())
    }

    /// Sets the setting called `name` from text (a typed field, the JS handle, a test): the
    /// text is parsed here, then [`RideLabApp::set`]. Refusals name the field.
    pub fn set_value(&mut self, name: &str, text: &str) -> Result<(), InputError> {
        let key = Key::parse(name)?;
        let value = key.value(text).inspect_err(|e| self.refuse(key, e))?;
        self.set(key, value)
    }

    /// Shows refusal `e` of a change to `key` beside its input, with the value kept.
    fn refuse(&mut self, key: Key, e: &InputError) {
        let kept = self
            .settings
            .get(key)
            .map(|v| {
                i18n::trf(
                    " — kept {value}",
                    &[("value", &i18n::num(&display_value(v, key)))],
                )
            })
            .unwrap_or_default();
        let msg = if e.field == key.name() {
            format!("{}{kept}", i18n::error_text(e))
        } else {
            i18n::trf(
                "{name} refused: {error}{kept}",
                &[
                    ("name", &key.name()),
                    ("error", &i18n::error_text(e)),
                    ("kept", &kept),
                ],
            )
        };
        self.say(msg.clone());
        self.field_errors.insert(key, msg);
    }

    /// Restores everything to the paper's defaults (Table I, paper road 1 at 60 km/h).
    pub fn reset_all(&mut self) {
        self.field_errors.clear();
        self.edits.clear();
        if self.settings != Settings::default() {
            self.settings = Settings::default();
            self.settings_changed();
        }
    }

    /// Restores one group to its defaults (a refused result is shown as a notice and nothing
    /// changes).
    pub fn reset(&mut self, scope: ResetScope) {
        let mut next = self.settings.clone();
        let mut keys: Vec<Key> = Vec::new();
        match scope {
            ResetScope::Vehicle(group) => {
                let paper = Vehicle::paper();
                for info in PARAMETERS.iter().filter(|p| p.group == group) {
                    next.vehicle.put(info.param, paper.param(info.param));
                    keys.push(Key::Param(info.param));
                }
                if group == Group::Masses {
                    for corner in 0..4 {
                        *next.vehicle.wheel_mass_override_mut(corner) = None;
                        keys.push(Key::WheelMass(corner));
                    }
                }
            }
            ResetScope::Contact => {
                next.vehicle.contact = Contact::default();
                keys.extend([
                    Key::TyreContact,
                    Key::SeatStroke,
                    Key::KSeatStop,
                    Key::SuspStroke,
                    Key::KSuspStop,
                ]);
            }
            ResetScope::Road => {
                if next.scenario.road.measured.is_none() {
                    next.scenario.road = RoadSpec::new(next.scenario.road.kind);
                }
                keys.extend(
                    next.scenario
                        .road
                        .settings()
                        .iter()
                        .map(|p| Key::RoadParam(*p)),
                );
                keys.push(Key::Road);
            }
            ResetScope::Speed => {
                next.scenario.speed_kmh = Scenario::default().speed_kmh;
                keys.push(Key::SpeedKmh);
            }
            ResetScope::Advanced => {
                let d = Scenario::default();
                next.scenario.dt = d.dt;
                next.scenario.duration = d.duration;
                next.scenario.gamma = d.gamma;
                next.scenario.beta = d.beta;
                keys.extend([Key::Dt, Key::Duration, Key::Gamma, Key::Beta]);
            }
        }
        if let Err(e) = next.check_run(UI_MAX_STEPS).map_err(runs::page_limit_note) {
            self.notice(i18n::trf(
                "Reset refused (nothing changed): {error}",
                &[("error", &i18n::error_text(&e))],
            ));
            return;
        }
        for k in keys {
            self.field_errors.remove(&k);
            self.edits.remove(&k);
        }
        if next != self.settings {
            self.settings = next;
            self.settings_changed();
        }
    }

    /// Replaces the settings wholesale (file, link), re-running and saving if they changed.
    fn replace_settings(&mut self, next: Settings) {
        if next != self.settings {
            self.settings = next;
            self.edits.clear();
            self.settings_changed();
        }
    }

    fn settings_changed(&mut self) {
        self.settings_dirty = true;
        self.recompute();
    }

    fn recompute(&mut self) {
        self.next_id += 1;
        self.run = runs::compute(self.next_id, &self.settings, self.clock);
        self.clamp_time();
        if self.announce {
            let text = match &self.run {
                Ok(r) if self.answer_hidden() => class::hidden_run_sentence(&r.summary),
                Ok(r) => announce::run_sentence(&r.summary),
                Err(e) => announce::refusal_sentence(e),
            };
            self.say(text);
        }
    }

    /// Turns on the announcements for screen readers: from now on each new run's result, each
    /// notice and each refusal also go to the outbox as [`PlatformRequest::Announce`] (the
    /// page's live region). Off by default.
    pub fn set_announcements(&mut self, on: bool) {
        self.announce = on;
    }

    /// Queues `text` for the live region, after what this frame already says.
    fn say(&mut self, text: String) {
        if !self.announce {
            return;
        }
        let queued = self.outbox.iter_mut().find_map(|r| match r {
            PlatformRequest::Announce(t) => Some(t),
            _ => None,
        });
        match queued {
            Some(t) if !t.contains(&text) => {
                t.push(' ');
                t.push_str(&text);
            }
            Some(_) => {}
            None => self.outbox.push(PlatformRequest::Announce(text)),
        }
    }

    fn clamp_time(&mut self) {
        if let Ok(r) = &self.run {
            let end = r.plan.duration;
            if self.time_s > end {
                self.time_s = end;
            }
        }
    }

    /// Re-runs if the settings differ from those of the run shown (a safety net: every
    /// change already re-runs).
    fn ensure_run(&mut self) {
        let stale = match &self.run {
            Ok(r) => r.settings != self.settings,
            Err(_) => false,
        };
        if stale {
            self.recompute();
        }
    }

    /// In paper-study mode, computes one missing speed per frame and asks for another frame.
    fn step_study(&mut self, ctx: &egui::Context) {
        if !self.study_mode {
            return;
        }
        let key = Study::key_of(&self.settings);
        if self.study.as_ref().is_none_or(|s| s.key != key) {
            self.study = Some(Study::new(&self.settings));
        }
        if let Some(study) = self.study.as_mut()
            && study.step(&mut self.next_id, self.clock)
        {
            ctx.request_repaint();
        }
    }

    // ---- baseline ---------------------------------------------------------------------

    /// Pins the current run as the baseline (drawn dashed; the readout shows the changes).
    /// Does nothing if the current run failed.
    pub fn pin_baseline(&mut self) {
        if let Ok(r) = &self.run {
            let entries = r.settings.entries();
            let label = if entries.is_empty() {
                i18n::tr("paper defaults").to_owned()
            } else {
                entries
                    .iter()
                    .take(3)
                    .map(|(k, v)| format!("{k}={}", display_value(*v, *k)))
                    .collect::<Vec<_>>()
                    .join(", ")
                    + if entries.len() > 3 { ", …" } else { "" }
            };
            self.baseline = Some(Baseline {
                run: Arc::clone(r),
                label,
            });
        }
    }

    /// Removes the baseline.
    pub fn unpin_baseline(&mut self) {
        self.baseline = None;
    }

    // ---- read-only state (tests, glue) -------------------------------------------------

    /// The current settings.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The current vehicle.
    pub fn vehicle(&self) -> &Vehicle {
        &self.settings.vehicle
    }

    /// The current scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.settings.scenario
    }

    /// The summary of the run shown, or `None` if the engine refused the settings.
    pub fn summary(&self) -> Option<&RunSummary> {
        self.run.as_ref().ok().map(|r| &r.summary)
    }

    /// Why the engine refused the current settings, if it did.
    pub fn run_error(&self) -> Option<&InputError> {
        self.run.as_ref().err()
    }

    /// The pinned baseline's summary, if one is pinned.
    pub fn baseline_summary(&self) -> Option<&RunSummary> {
        self.baseline.as_ref().map(|b| &b.run.summary)
    }

    /// The messages in the notice area (bad link entries, file errors, …).
    pub fn notices(&self) -> &[String] {
        &self.notices
    }

    /// The refusal shown beside the input of the setting called `name`, if any.
    pub fn field_error(&self, name: &str) -> Option<&str> {
        Key::from_name(name)
            .and_then(|k| self.field_errors.get(&k))
            .map(String::as_str)
    }

    /// The time (s) of the shared scrubber (VLine on the plots, the animation's time).
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Moves the shared scrubber.
    pub fn set_time_s(&mut self, t: f64) {
        if t.is_finite() {
            self.time_s = t.max(0.0);
        }
    }

    /// The plotted quantity.
    pub fn view(&self) -> View {
        self.view
    }

    /// Chooses the plotted quantity.
    pub fn set_view(&mut self, view: View) {
        self.view = view;
    }

    /// The central tab shown.
    pub fn tab(&self) -> Tab {
        self.tab
    }

    /// Fraction of the seat-tuning map computed (0 to 1); it advances while its tab is shown.
    pub fn tune_progress(&self) -> f64 {
        self.tabs.tune.progress()
    }

    /// Whether the paper-study overlay (five speeds) is on.
    pub fn study_mode(&self) -> bool {
        self.study_mode
    }

    /// Turns the paper-study overlay on or off.
    pub fn set_study_mode(&mut self, on: bool) {
        self.study_mode = on;
    }

    /// Paper-study progress: (runs done, 5), or `None` when the overlay is off.
    pub fn study_progress(&self) -> Option<(usize, usize)> {
        if !self.study_mode {
            return None;
        }
        let key = Study::key_of(&self.settings);
        Some(match &self.study {
            Some(s) if s.key == key => (s.done(), s.runs.len()),
            _ => (0, crate::pipeline::scenario::PAPER_SPEEDS_KMH.len()),
        })
    }

    /// Summaries of the paper-study runs computed so far: (speed km/h, summary or error).
    pub fn study_summaries(&self) -> Vec<(f64, Result<RunSummary, InputError>)> {
        let key = Study::key_of(&self.settings);
        match &self.study {
            Some(s) if s.key == key => s
                .runs
                .iter()
                .filter_map(|(v, r)| {
                    r.as_ref().map(|r| {
                        (
                            *v,
                            r.as_ref().map(|d| d.summary.clone()).map_err(Clone::clone),
                        )
                    })
                })
                .collect(),
            _ => Vec::new(),
        }
    }

    /// Hands the seat-tuning map a place to compute its rows off the frame loop (the page's
    /// web workers); without one, the map is computed a few cells per frame.
    pub fn set_tune_runner(&mut self, runner: Box<dyn tune_request::RowRunner>) {
        self.tabs.tune.runner = Some(runner);
    }

    /// Injects a millisecond clock (e.g. `performance.now()`), used to time runs.
    /// Never `std::time::Instant` here: it panics on wasm32.
    pub fn set_clock(&mut self, now_ms: fn() -> f64) {
        self.clock = Some(now_ms);
        self.tabs.tune.clock = Some(now_ms);
        // The run made before the clock was there is timed again, so lastRunMs() is real
        // from the first frame.
        self.recompute();
    }

    /// Wall time (ms) of the last run, 0 without a clock.
    pub fn last_run_ms(&self) -> f64 {
        self.run.as_ref().map(|r| r.ms).unwrap_or(0.0)
    }

    fn current(&self) -> Option<&Arc<RunData>> {
        self.run.as_ref().ok()
    }

    fn notice(&mut self, text: impl Into<String>) {
        let text = text.into();
        if !self.notices.contains(&text) {
            self.say(text.clone());
            self.notices.push(text);
        }
        const MAX: usize = 8;
        if self.notices.len() > MAX {
            let extra = self.notices.len() - MAX;
            self.notices.drain(..extra);
        }
    }
}
