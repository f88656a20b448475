//! The platform boundary: settings string (localStorage), URL hash, outbox of requests,
//! files opened (routed by content) and downloads. Plain Rust — the browser glue does the I/O.

use super::i18n::{Lang, tr, trf};
use super::runs::{UI_MAX_STEPS, page_limit_note};
use super::{FileKind, PlatformRequest, RideLabApp};
use crate::model::vehicle::Vehicle;
use crate::road::RoadSpec;
use crate::settings::Settings;

impl RideLabApp {
    /// Restores a session from the persisted settings string (the `name=value&…` form of
    /// [`RideLabApp::settings_string`]): the paper's defaults plus every stored entry that
    /// the engine accepts ([`Settings::apply`]). Each entry left out — not `name=value`, an
    /// unknown name, a refused value, or a run the engine would refuse — is named in a notice,
    /// and the cleaned settings are saved so that it does not come back. Never panics; the
    /// page always has a run.
    pub fn from_settings(text: Option<&str>) -> Self {
        Self::restore(text, None)
    }

    /// [`RideLabApp::from_settings`] with a millisecond clock in place from the start
    /// ([`RideLabApp::set_clock`]): the restored settings are run once, and that run is
    /// timed (the page's start-up makes one run, not one for the defaults, one for the
    /// stored settings and one more to time it).
    pub fn restore(text: Option<&str>, clock: Option<fn() -> f64>) -> Self {
        let Some(text) = text else {
            return Self::assemble(Settings::default(), clock);
        };
        // The view entries saved with the settings (`lang`): taken out before the codec.
        let (view, model) = split_view(text);
        let mut s = Settings::default();
        let refused = apply_text(&mut s, &model);
        let mut app = Self::assemble(s, clock);
        // The view first (the language the notices are said in), then the model's refusals.
        let mut errors: Vec<String> = app
            .apply_view(&view, ViewSource::Saved)
            .into_iter()
            .collect();
        errors.extend(refused.iter().map(super::i18n::error_text));
        for e in &errors {
            app.notice(trf("Saved settings: ignored {entry}", &[("entry", e)]));
        }
        if !errors.is_empty() {
            app.settings_dirty = true;
        }
        app
    }

    /// Applies a deep link (`#k_seat=9000&speed_kmh=90&road=paper2`) on top of the
    /// defaults: the settings become the defaults plus the link's entries that the engine
    /// accepts ([`Settings::apply`]). Every entry left out gets a notice naming it and saying
    /// why, and the address is rewritten without it. An empty hash (`""` or `"#"`) changes
    /// nothing, so the glue may call this on every load.
    ///
    /// The view settings ([`VIEW_NAMES`]: `present=1`, `lang=de`, …) are not model ones: they
    /// are taken out here, before the settings codec ([`RideLabApp::apply_view`]). A link of
    /// view entries only (`#present=1`) changes only the view, like an empty hash.
    ///
    /// A link that names a language whose table is not there yet (`#lang=tr&k_seat=-5` on a
    /// first visit) is applied again once the table arrives, its notices then said in that
    /// language ([`RideLabApp::language_loaded`]).
    pub fn apply_hash(&mut self, hash: &str) {
        let before = self.notices.len();
        self.apply_hash_now(hash);
        self.relink = (self.lang != super::i18n::current()).then(|| {
            (
                hash.to_owned(),
                self.notices[before.min(self.notices.len())..].to_vec(),
            )
        });
    }

    fn apply_hash_now(&mut self, hash: &str) {
        let body = hash.trim().trim_start_matches('#');
        if body.trim().is_empty() {
            return;
        }
        let (view, model) = split_view(body);
        let view_errors = self.apply_view(&view, ViewSource::Link);
        for e in &view_errors {
            self.notice(trf("Link: ignored {entry}", &[("entry", e)]));
        }
        if !view_errors.is_empty() {
            // Rewrite the address without the ignored entry.
            self.hash_dirty = true;
        }
        let body = model.as_str();
        if body.trim().is_empty() {
            return;
        }
        let mut s = Settings::default();
        if let Some(road) = self.measured_road() {
            // A measured profile cannot travel in a link; keep the loaded one if the link
            // names it (`road=measured` is otherwise refused).
            if body.split('&').any(|e| e == "road=measured") {
                s.scenario.road = road;
            }
        }
        let errors = apply_text(&mut s, body);
        for e in &errors {
            self.notice(trf(
                "Link: ignored {entry}",
                &[("entry", &super::i18n::error_text(e))],
            ));
        }
        self.replace_settings(s);
        if !errors.is_empty() {
            // Rewrite the address (and the stored settings) without the ignored entries.
            self.settings_dirty = true;
        }
    }

    /// Applies view entries (`name`, decoded value) from a link or the saved settings; the
    /// refusals, each as `name=value (why)`.
    fn apply_view(&mut self, entries: &[(String, String)], from: ViewSource) -> Vec<String> {
        let mut errors = Vec::new();
        for (name, value) in entries {
            let v = value.trim();
            match name.as_str() {
                "present" if from == ViewSource::Link => match v {
                    "1" | "true" | "on" | "" => self.set_present(true),
                    "0" | "false" | "off" => self.set_present(false),
                    other => errors.push(trf(
                        "present={value} (present takes 1 or 0; presentation mode unchanged)",
                        &[("value", &other)],
                    )),
                },
                "lang" => match Lang::from_code(v) {
                    Some(lang) => self.choose_language(lang),
                    None => errors.push(trf(
                        "lang={value} (the page speaks en, tr, de, es and fr; language unchanged)",
                        &[("value", &v)],
                    )),
                },
                "controls" | "lock" | "reveal" | "embed" if from == ViewSource::Link => {
                    errors.extend(self.apply_class_entry(name, v));
                }
                _ => {}
            }
        }
        errors
    }

    fn measured_road(&self) -> Option<RoadSpec> {
        let road = &self.settings.scenario.road;
        road.measured.is_some().then(|| road.clone())
    }

    /// Every non-default setting (vehicle parameters, scenario, road settings) as
    /// `name=value&…`, in a fixed order, percent-encoded; `""` for all defaults.
    /// A measured road profile is not included (it is a file).
    pub fn settings_string(&self) -> String {
        self.settings.to_query()
    }

    /// The requests for the platform since the last call (downloads, clipboard, file
    /// picker, and `SaveSettings` + `SetHash` when the settings changed, `SetHash` alone
    /// when presentation mode was turned on or off).
    pub fn take_outbox(&mut self) -> Vec<PlatformRequest> {
        if self.settings_dirty {
            self.settings_dirty = false;
            self.hash_dirty = false;
            let s = self.saved_string();
            self.outbox.push(PlatformRequest::SaveSettings(s));
            self.outbox
                .push(PlatformRequest::SetHash(self.address_hash()));
        } else if self.hash_dirty {
            self.hash_dirty = false;
            self.outbox
                .push(PlatformRequest::SetHash(self.address_hash()));
        }
        std::mem::take(&mut self.outbox)
    }

    /// What localStorage keeps: the settings, then the view entries that are kept with them
    /// (`lang=de` when a language other than English was chosen).
    pub fn saved_string(&self) -> String {
        let mut s = self.settings_string();
        if self.language_chosen() {
            push_entry(&mut s, &format!("lang={}", self.language().code()));
        }
        s
    }

    /// The page address's hash: the settings, `present=1` while presenting, `lang=xx` once a
    /// language was chosen, then a class link's view entries (`controls`, `lock`, `reveal`,
    /// `embed`: `class`) so that a reload keeps them (`""` for the defaults in the ordinary
    /// view).
    pub fn address_hash(&self) -> String {
        let mut s = self.settings_string();
        if self.present() {
            push_entry(&mut s, "present=1");
        }
        if self.language_chosen() {
            push_entry(&mut s, &format!("lang={}", self.language().code()));
        }
        for e in self.class_entries() {
            push_entry(&mut s, &e);
        }
        if s.is_empty() { s } else { format!("#{s}") }
    }

    /// The platform delivers a file the user opened ([`PlatformRequest::OpenFile`]) or
    /// dropped on the page.
    ///
    /// It is routed by its content ([`FileKind::of`]): a `.json` name or a text starting with
    /// `{` is a parameters file (as `ridelab params` prints), checked field by field —
    /// parameters left out take the paper's values; a CSV whose header names a time column
    /// (`t`, `time`, `Time (s)`, `seconds_elapsed`, …) is an accelerometer record, shown in
    /// the Record tab ([`RideLabApp::record_opened`]); any other CSV, with or without a
    /// header, is a road profile (`x,z_left[,z_right]` in m, becomes the `measured` road).
    /// A refusal is shown as a notice naming the file and the field (line, column), and
    /// nothing changes.
    pub fn file_opened(&mut self, name: &str, contents: &str) {
        match FileKind::of(name, contents) {
            FileKind::Parameters => self.open_parameters(name, contents),
            FileKind::RoadProfile => self.open_road(name, contents),
            FileKind::Record => self.record_opened(name, contents),
        }
    }

    /// A road profile CSV becomes the `measured` road.
    fn open_road(&mut self, name: &str, contents: &str) {
        let checked = RoadSpec::with_csv(contents).and_then(|road| {
            let mut s = self.settings.clone();
            s.scenario.road = road;
            s.check_run(UI_MAX_STEPS).map_err(page_limit_note)?;
            Ok(s)
        });
        match checked {
            Ok(s) => {
                let n = s.scenario.road.measured.as_ref().map_or(0, |m| m.x.len());
                self.replace_settings(s);
                self.notice(trf(
                    "Road profile loaded from {name}: {n} points (road = measured). \
                     Links do not carry the profile.",
                    &[("name", &name), ("n", &n)],
                ));
            }
            Err(e) => self.notice(trf(
                "Could not open {name} as a road CSV: {error} (an accelerometer record needs a \
                 time column in its header, or \"Open record…\")",
                &[("name", &name), ("error", &super::i18n::error_text(&e))],
            )),
        }
    }

    /// A parameters JSON file replaces the vehicle.
    fn open_parameters(&mut self, name: &str, contents: &str) {
        let checked = Vehicle::from_json(contents).and_then(|v| {
            let mut s = self.settings.clone();
            s.vehicle = v;
            s.check_run(UI_MAX_STEPS).map_err(page_limit_note)?;
            Ok(s)
        });
        match checked {
            Ok(s) => {
                self.replace_settings(s);
                self.field_errors.clear();
                self.notice(trf("Parameters loaded from {name}.", &[("name", &name)]));
            }
            Err(e) => self.notice(trf(
                "Could not open {name} as parameters (nothing changed): {error}",
                &[("name", &name), ("error", &super::i18n::error_text(&e))],
            )),
        }
    }

    /// "Copy link": the hash of the current settings, for the platform to prefix with the
    /// page address. Presentation mode stays out: students following the teacher's link get
    /// the ordinary view; a class link's view entries (`class`) stay in.
    pub(super) fn copy_link(&mut self) {
        let mut s = self.settings_string();
        if self.language_chosen() {
            push_entry(&mut s, &format!("lang={}", self.language().code()));
        }
        for e in self.class_entries() {
            push_entry(&mut s, &e);
        }
        let hash = if s.is_empty() {
            String::new()
        } else {
            format!("#{s}")
        };
        self.outbox.push(PlatformRequest::CopyToClipboard(hash));
    }

    /// The download name of the current run's CSV, e.g. `ridelab-paper1-60kmh.csv`.
    pub fn csv_filename(&self) -> String {
        self.run_filename("csv")
    }

    /// The name of a file about the current run: `ridelab-<road>-<speed>kmh.<ext>`.
    pub fn run_filename(&self, ext: &str) -> String {
        let sc = &self.settings.scenario;
        let speed = super::format::format_sig(sc.speed_kmh, 6).replace('.', "_");
        format!("ridelab-{}-{speed}kmh.{ext}", sc.road.name())
    }

    /// "Save picture": asks the platform for a PNG of the next frame, named after the run
    /// (`ridelab-paper1-60kmh.png`).
    pub fn save_picture(&mut self) {
        let filename = self.run_filename("png");
        self.outbox.push(PlatformRequest::SavePicture { filename });
    }

    /// "Download CSV": the current run, the CLI's columns.
    pub(super) fn download_csv(&mut self) {
        let Some(run) = self.current() else {
            self.notice(tr("No run to download: the engine refused the settings."));
            return;
        };
        let contents = run.response.to_csv();
        let filename = self.csv_filename();
        self.outbox.push(PlatformRequest::Download {
            filename,
            mime: "text/csv".to_owned(),
            contents,
        });
    }

    /// "Download parameters": the vehicle as JSON.
    pub(super) fn download_parameters(&mut self) {
        self.outbox.push(PlatformRequest::Download {
            filename: "ridelab-parameters.json".to_owned(),
            mime: "application/json".to_owned(),
            contents: self.settings.vehicle.to_json(),
        });
    }
}

/// The view settings: they travel in links (and some in the saved settings) but are not the
/// model's, so the settings codec never sees them.
pub const VIEW_NAMES: [&str; 6] = ["present", "lang", "controls", "lock", "reveal", "embed"];

/// Where view entries come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ViewSource {
    /// A link (`#…`).
    Link,
    /// The saved settings (localStorage).
    Saved,
}

/// Appends `entry` to a `name=value&…` string.
fn push_entry(s: &mut String, entry: &str) {
    if !s.is_empty() {
        s.push('&');
    }
    s.push_str(entry);
}

/// Splits the view entries ([`VIEW_NAMES`], in order; decoded) off a hash body: (them, the
/// rest).
fn split_view(body: &str) -> (Vec<(String, String)>, String) {
    let mut view = Vec::new();
    let mut rest = Vec::new();
    for entry in body.split('&') {
        let (name, value) = entry.split_once('=').unwrap_or((entry, ""));
        let name = crate::settings::query::decode(name).unwrap_or_default();
        let name = name.trim();
        if VIEW_NAMES.contains(&name) {
            let value = crate::settings::query::decode(value).unwrap_or_else(|_| value.to_owned());
            view.push((name.to_owned(), value));
        } else {
            rest.push(entry);
        }
    }
    (view, rest.join("&"))
}

/// Applies a settings string with the page's step limit; every refusal, in order.
fn apply_text(s: &mut Settings, text: &str) -> Vec<crate::InputError> {
    s.apply_query(text, UI_MAX_STEPS)
        .into_iter()
        .map(page_limit_note)
        .collect()
}
