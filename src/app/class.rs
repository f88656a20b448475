//! Class links: the view settings a teacher's link carries — which controls the panel shows
//! (`controls=k_seat,c_seat`), which of them are fixed (`lock=`), predict-then-reveal
//! (`reveal=1`) and embedding without the top bar (`embed=1`) — their parsing from a link,
//! their link form, and the predicates the panel, the readout, the plots, the table and the
//! live region ask ([`RideLabApp::control_shown`], [`RideLabApp::answer_hidden`], …).
//!
//! They come only from links ([`RideLabApp::apply_hash`]) and travel in the address and in
//! "Copy link", never in the saved settings: a later plain visit is the ordinary page.

use egui::{RichText, Ui};

use super::RideLabApp;
use super::format::format_sig;
use super::i18n::{tr, trf};
use crate::model::vehicle::{Group, PARAMETERS};
use crate::pipeline::response::RunSummary;
use crate::settings::{Key, Settings};

/// The class view's state (none of it is a model setting).
#[derive(Debug, Default)]
pub struct ClassView {
    /// The controls the panel shows (`None`: all of them).
    controls: Option<Vec<Key>>,
    /// The controls shown but fixed.
    lock: Vec<Key>,
    /// Predict, then reveal: the answer waits for "Reveal".
    reveal: bool,
    /// The run whose answer the student revealed.
    revealed: Option<u64>,
    /// Embedded in another page: no top bar.
    embed: bool,
    /// The page's address without its hash (set by the platform), for the class link's QR code.
    page_address: String,
}

/// A group of the controls panel, in the panel's order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PanelGroup {
    /// The speed.
    Speed,
    /// Tyre contact and end stops.
    Contact,
    /// One group of vehicle parameters (Table I).
    Vehicle(Group),
    /// The road and its settings.
    Road,
    /// The integrator (dt, duration, γ, β).
    Advanced,
}

impl PanelGroup {
    /// Every group, in the panel's order.
    pub const ALL: [PanelGroup; 10] = [
        PanelGroup::Speed,
        PanelGroup::Contact,
        PanelGroup::Vehicle(Group::Seat),
        PanelGroup::Vehicle(Group::Front),
        PanelGroup::Vehicle(Group::Rear),
        PanelGroup::Vehicle(Group::Tyres),
        PanelGroup::Vehicle(Group::Masses),
        PanelGroup::Vehicle(Group::Geometry),
        PanelGroup::Road,
        PanelGroup::Advanced,
    ];

    /// The group's heading, as the panel shows it.
    pub fn title(self) -> &'static str {
        match self {
            PanelGroup::Speed => tr("Speed"),
            PanelGroup::Contact => tr("Tyre contact and end stops"),
            PanelGroup::Vehicle(Group::Seat) => tr("Seat"),
            PanelGroup::Vehicle(Group::Front) => tr("Front suspension"),
            PanelGroup::Vehicle(Group::Rear) => tr("Rear suspension"),
            PanelGroup::Vehicle(Group::Tyres) => tr("Tyres"),
            PanelGroup::Vehicle(Group::Masses) => tr("Masses and inertias"),
            PanelGroup::Vehicle(Group::Geometry) => tr("Geometry (where the seat sits)"),
            PanelGroup::Road => tr("Road"),
            PanelGroup::Advanced => tr("Advanced (integrator)"),
        }
    }

    /// The controls of the group for `settings` (the road's depend on the road kind).
    pub fn keys(self, settings: &Settings) -> Vec<Key> {
        match self {
            PanelGroup::Speed => vec![Key::SpeedKmh],
            PanelGroup::Contact => vec![
                Key::TyreContact,
                Key::SeatStroke,
                Key::KSeatStop,
                Key::SuspStroke,
                Key::KSuspStop,
            ],
            PanelGroup::Vehicle(g) => PARAMETERS
                .iter()
                .filter(|p| p.group == g)
                .map(|p| Key::Param(p.param))
                .collect(),
            PanelGroup::Road => std::iter::once(Key::Road)
                .chain(
                    settings
                        .scenario
                        .road
                        .settings()
                        .iter()
                        .map(|p| Key::RoadParam(*p)),
                )
                .collect(),
            PanelGroup::Advanced => vec![Key::Dt, Key::Duration, Key::Gamma, Key::Beta],
        }
    }
}

/// Whether the panel can have a control for `key` (the wheel-mass overrides and the occupant
/// settings have none there).
fn is_panel_control(key: Key) -> bool {
    !matches!(
        key,
        Key::WheelMass(_) | Key::Occupant | Key::OccupantParam(_)
    )
}

/// The controls named in `list` (`k_seat,c_seat`, decoded); the bad names, each as the
/// refused entry `name=bad (why)`.
fn parse_controls(name: &str, list: &str) -> (Vec<Key>, Vec<String>) {
    let mut keys = Vec::new();
    let mut errors = Vec::new();
    for item in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        match Key::parse(item) {
            Ok(k) if is_panel_control(k) => {
                if !keys.contains(&k) {
                    keys.push(k);
                }
            }
            Ok(_) => errors.push(trf(
                "{name}={item} (the controls panel has no control for {item})",
                &[("name", &name), ("item", &item)],
            )),
            Err(e) => errors.push(trf(
                "{name}={item} ({why})",
                &[
                    ("name", &name),
                    ("item", &item),
                    ("why", &super::i18n::say(&e.message)),
                ],
            )),
        }
    }
    (keys, errors)
}

/// `1`/`true`/`on`/`` → on, `0`/`false`/`off` → off.
fn parse_flag(v: &str) -> Option<bool> {
    match v.trim().to_ascii_lowercase().as_str() {
        "1" | "true" | "on" | "" => Some(true),
        "0" | "false" | "off" => Some(false),
        _ => None,
    }
}

/// Joins `keys`' canonical names with commas.
fn names(keys: &[Key]) -> String {
    keys.iter().map(|k| k.name()).collect::<Vec<_>>().join(",")
}

/// The link entries of a class view: `controls=…` (when restricted), `lock=…`, `reveal=1`,
/// `embed=1`, in that order.
pub(super) fn link_entries(
    controls: Option<&[Key]>,
    lock: &[Key],
    reveal: bool,
    embed: bool,
) -> Vec<String> {
    let mut out = Vec::new();
    if let Some(c) = controls {
        out.push(format!("controls={}", names(c)));
    }
    if !lock.is_empty() {
        out.push(format!("lock={}", names(lock)));
    }
    if reveal {
        out.push("reveal=1".to_owned());
    }
    if embed {
        out.push("embed=1".to_owned());
    }
    out
}

impl RideLabApp {
    /// Applies the class view entry `name=value` of a link (`controls`, `lock`, `reveal`,
    /// `embed`); the refusals, each as `name=value (why)`. The good names of a list are kept.
    pub(super) fn apply_class_entry(&mut self, name: &str, value: &str) -> Vec<String> {
        match name {
            "controls" => {
                let (keys, errors) = parse_controls(name, value);
                self.class.controls = Some(keys);
                self.hash_dirty = true;
                errors
            }
            "lock" => {
                let (keys, errors) = parse_controls(name, value);
                self.class.lock = keys;
                self.hash_dirty = true;
                errors
            }
            "reveal" | "embed" => match parse_flag(value) {
                Some(on) => {
                    if name == "reveal" {
                        self.class.reveal = on;
                        self.class.revealed = None;
                    } else {
                        self.class.embed = on;
                    }
                    self.hash_dirty = true;
                    Vec::new()
                }
                None => vec![trf(
                    "{name}={value} ({name} takes 1 or 0; the view is unchanged)",
                    &[("name", &name), ("value", &value)],
                )],
            },
            _ => Vec::new(),
        }
    }

    /// The class view's entries for the address and "Copy link" (see [`link_entries`]).
    pub(super) fn class_entries(&self) -> Vec<String> {
        let c = &self.class;
        link_entries(c.controls.as_deref(), &c.lock, c.reveal, c.embed)
    }

    /// Back to the whole page: every control, none fixed, no predict-then-reveal (the
    /// embedding stays as the link said).
    pub(super) fn clear_class_restrictions(&mut self) {
        self.class.controls = None;
        self.class.lock.clear();
        self.class.reveal = false;
        self.class.revealed = None;
    }

    /// Whether the controls panel shows only some controls (a link's `controls=`).
    pub fn controls_restricted(&self) -> bool {
        self.class.controls.is_some()
    }

    /// The canonical names of the controls the panel shows, or `None` for all of them.
    pub fn shown_controls(&self) -> Option<Vec<&'static str>> {
        self.class
            .controls
            .as_ref()
            .map(|c| c.iter().map(|k| k.name()).collect())
    }

    /// The canonical names of the locked controls (shown but fixed).
    pub fn locked_controls(&self) -> Vec<&'static str> {
        self.class.lock.iter().map(|k| k.name()).collect()
    }

    /// Whether the panel shows the control of `key`.
    pub fn control_shown(&self, key: Key) -> bool {
        self.class
            .controls
            .as_ref()
            .is_none_or(|c| c.contains(&key))
    }

    /// Whether the control of `key` is fixed (drawn disabled; the JS handle still sets it).
    pub fn control_locked(&self, key: Key) -> bool {
        self.class.lock.contains(&key)
    }

    /// Whether the panel shows group `g` (it has a shown control).
    pub(super) fn group_shown(&self, g: PanelGroup) -> bool {
        g.keys(&self.settings)
            .into_iter()
            .any(|k| self.control_shown(k))
    }

    /// Whether the page has any control to show (`controls=` with no name: the plots alone).
    pub(super) fn any_control_shown(&self) -> bool {
        self.class.controls.as_ref().is_none_or(|c| !c.is_empty())
    }

    /// Whether predict-then-reveal is on (`reveal=1`).
    pub fn reveal_mode(&self) -> bool {
        self.class.reveal
    }

    /// Whether the answer — the comfort class, a_w, VDV, MTVV and the seat's curve — is
    /// hidden: predict-then-reveal is on and the student has not pressed "Reveal" for the
    /// run shown (each new run hides it again).
    pub fn answer_hidden(&self) -> bool {
        self.class.reveal
            && self
                .class
                .revealed
                .is_none_or(|id| Some(id) != self.run_id())
    }

    /// "Reveal": shows the answer of the run shown (and says it to screen readers).
    pub fn reveal_answer(&mut self) {
        self.class.revealed = self.run_id();
        if self.announce
            && let Ok(r) = &self.run
        {
            let text = super::announce::run_sentence(&r.summary);
            self.say(text);
        }
    }

    /// The id of the run shown (a new one for each run), or `None` if the engine refused the
    /// settings.
    pub fn run_id(&self) -> Option<u64> {
        self.current().map(|r| r.id)
    }

    /// Whether the page is embedded (`embed=1`): no top bar.
    pub fn embedded(&self) -> bool {
        self.class.embed
    }

    /// The platform tells the page's address (origin, path and query; no hash), which the
    /// class link and its QR code start with.
    pub fn set_page_address(&mut self, address: &str) {
        self.class.page_address = address.split('#').next().unwrap_or("").to_owned();
    }

    /// The page's address as the platform told it (`""` before).
    pub fn page_address(&self) -> &str {
        &self.class.page_address
    }
}

/// Embedded (`embed=1`): instead of the top bar, the notices, and on a phone whose controls
/// sheet was closed a button to open it again (nothing when there is neither).
pub(super) fn embedded_bar(app: &mut RideLabApp, ui: &mut Ui, mode: super::mode::Mode) {
    let reopen =
        mode == super::mode::Mode::Phone && app.any_control_shown() && !app.controls_open();
    if !reopen && app.notices.is_empty() {
        return;
    }
    egui::Panel::top("ridelab_top").show(ui, |ui| {
        if reopen && ui.button(RichText::new(tr("Controls")).strong()).clicked() {
            app.set_controls_open(true);
        }
        app.notice_area(ui);
    });
}

/// The live region's sentence for a run whose answer is hidden.
pub(super) fn hidden_run_sentence(s: &RunSummary) -> String {
    trf(
        "New run at {speed} km/h. The comfort figures and the seat's curve are hidden until \
         Reveal.",
        &[("speed", &super::i18n::num(&format_sig(s.speed_kmh, 4)))],
    )
}

/// Where the figures would be: what is hidden and the "Reveal" button.
pub(super) fn reveal_box(app: &mut RideLabApp, ui: &mut Ui) {
    egui::Frame::new()
        .stroke(egui::Stroke::new(
            1.0,
            ui.visuals().widgets.noninteractive.fg_stroke.color,
        ))
        .inner_margin(8.0)
        .corner_radius(6.0)
        .show(ui, |ui| {
            ui.label(RichText::new(tr("Make your prediction first")).strong());
            ui.add(
                egui::Label::new(tr(
                    "The comfort class, a_w, VDV, MTVV and the seat's curve are hidden until \
                     you press Reveal.",
                ))
                .wrap(),
            );
            reveal_button(app, ui);
        });
}

/// The "Reveal" button alone (the strip, the presentation line).
pub(super) fn reveal_button(app: &mut RideLabApp, ui: &mut Ui) {
    if ui
        .button(RichText::new(tr("Reveal")).strong())
        .on_hover_text(tr(
            "Show the comfort figures and the seat's curve of this run",
        ))
        .clicked()
    {
        app.reveal_answer();
    }
}

/// The text shown in place of a hidden figure.
pub(super) fn hidden_text() -> &'static str {
    tr("hidden until Reveal")
}
