//! The "Lessons" window: five ready class lessons (title, learning goal, a question to predict,
//! what to look at, and the class link that sets the page up for it), as plain data
//! ([`lessons`]) for the window, the README's teacher notes and the tests.
//!
//! A lesson opens through the same path as a link ([`RideLabApp::apply_hash`]); what a link
//! cannot carry — the tab, the plotted quantity, the paper-study overlay — the lesson sets
//! directly. Every figure the texts quote was checked against the engine (`tests/ui_lessons.rs`).

use egui::{Context, Key, RichText, Ui};

use super::i18n::{tr, trf};
use super::{PlatformRequest, RideLabApp, Tab, View};

/// One class lesson. The texts are English keys already passed through [`tr`] (the current
/// language's text); `link` is a class link (`name=value&…`, without `#`), never translated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Lesson {
    /// A short stable name (`seat-vs-body`), for egui ids and the README.
    pub id: &'static str,
    /// The title.
    pub title: &'static str,
    /// What the students should take away.
    pub goal: &'static str,
    /// The question to answer before looking.
    pub question: &'static str,
    /// What to look at once the lesson is open (the figures quoted are the engine's).
    pub look_at: &'static str,
    /// The class link: model settings and view settings (`controls`, `reveal`, …).
    pub link: &'static str,
    /// The tab the lesson shows (a link cannot choose one).
    pub tab: Tab,
    /// The plotted quantity of the time histories.
    pub view: View,
    /// Whether the paper-study overlay (the five speeds) is on.
    pub study: bool,
}

/// The five lessons, in class order, in the current language.
pub fn lessons() -> [Lesson; 5] {
    [
        seat_vs_body(),
        five_speeds(),
        lift_off(),
        soft_or_hard_seat(),
        your_own_ride(),
    ]
}

/// Lesson 1: the seat amplifies the body's slow motions.
fn seat_vs_body() -> Lesson {
    Lesson {
        id: "seat-vs-body",
        title: tr("Why the seat moves more than the body"),
        goal: tr(
            "A seat is a second spring and mass on top of the body. It only filters \
             motions well above its own natural frequency; slower ones it passes on, or \
             even amplifies.",
        ),
        question: tr(
            "The car crosses paper road 1 (a 10 cm bump, then a 5 cm one) at \
             60 km/h. Will the seat cushion move less than the body, as much, or more?",
        ),
        look_at: tr(
            "Compare the peaks of the seat's and the body's displacement (the \
             plots and the readout): about 18 mm for the seat, 15 mm for the body, the \
             seat's a little later. The seat (80 kg on 8000 N/m) has its own natural \
             frequency near 1.6 Hz, close to the body's bounce and pitch (1.0 and 1.4 Hz), \
             so it swings with them. Now make the seat softer (k_seat 2000 N/m): its peak \
             falls below the body's.",
        ),
        link: "road=paper1&speed_kmh=60&controls=k_seat,c_seat",
        tab: Tab::TimeHistories,
        view: View::Displacement,
        study: false,
    }
}

/// Lesson 2: the slowest of the paper's speeds is the roughest.
fn five_speeds() -> Lesson {
    Lesson {
        id: "five-speeds",
        title: tr("A bump at five speeds"),
        goal: tr(
            "Faster is not always rougher. ISO 2631-1 rates comfort by the weighted \
             r.m.s. acceleration a_w of the seat, not by the highest peak.",
        ),
        question: tr(
            "The car crosses paper road 1 at 60, 90, 120, 150 and 180 km/h (the \
             paper's study, all five drawn). At which speed is the ride worst for the \
             seat? Write your guess down before you press Reveal.",
        ),
        look_at: tr(
            "After Reveal, step speed_kmh through the five speeds and read a_w in \
             the readout: it falls from 0.29 m/s² at 60 km/h to 0.11 m/s² at 180 km/h \
             (VDV from 0.84 to 0.30), and the seat's acceleration curves shrink the same \
             way. A short bump gives the car a brief push, and the faster it is crossed, \
             the shorter the push. The paper's peak reading calls 60 km/h \"extremely \
             uncomfortable\"; a_w says \"not uncomfortable\" at every speed.",
        ),
        link: "road=paper1&speed_kmh=60&controls=speed_kmh&reveal=1",
        tab: Tab::TimeHistories,
        view: View::Acceleration,
        study: true,
    }
}

/// Lesson 3: the linear tyre pulls on the road; with lift-off the wheels fly.
fn lift_off() -> Lesson {
    Lesson {
        id: "lift-off",
        title: tr("The wheels leave the road"),
        goal: tr(
            "See where the paper's linear tyre stops being physical: a real tyre can \
             push on the road but never pull on it.",
        ),
        question: tr(
            "A single bump, 10 cm high and 1 m long, at 120 km/h. Do the wheels \
             stay on the road? If they leave it, will the seat move more or less than the \
             paper's linear model says?",
        ),
        look_at: tr(
            "With tyre_contact = linear (the paper's tyre) the notice above the \
             plots says when a real wheel would be off the road: this tyre pulls the wheels \
             back down, with up to 4 kN at the front. Switch to lift-off (tyre_contact = \
             liftoff, or the notice's button): the front wheels fly for about 0.05 s (the \
             notice gives each wheel's time in the air, the road plot shades it), the seat's \
             peak rises from 11 to 17 mm and a_w from 0.16 to 0.24 m/s². Then lower \
             bump_height: below about 4.5 cm the wheels stay on the road at this speed.",
        ),
        link: "road=bump&speed_kmh=120&controls=tyre_contact,bump_height,speed_kmh",
        tab: Tab::TimeHistories,
        view: View::Displacement,
        study: false,
    }
}

/// Lesson 4: the seat-tuning map, and the end stops that limit a soft seat.
fn soft_or_hard_seat() -> Lesson {
    Lesson {
        id: "soft-or-hard-seat",
        title: tr("A soft or a hard seat"),
        goal: tr(
            "Find the seat stiffness and damping that give the smoothest ride, and \
             see why a real seat cannot be as soft as that: it runs out of travel.",
        ),
        question: tr(
            "The seat tuning map colours the seat's VDV (lower is smoother) for \
             each k_seat and c_seat on paper road 1 at 60 km/h. Where will the best seat \
             be: soft or stiff, lightly or heavily damped? And if the seat can move only \
             10 mm before it hits its end stops?",
        ),
        look_at: tr(
            "Without end stops the star (the best cell) sits in the softest, least \
             damped corner: k_seat 2000 N/m, c_seat 100 N·s/m, VDV 0.20 against 0.84 for \
             the paper's seat. That corner is the edge of the grid: the optimum may lie \
             beyond it. Now set seat_stroke to 0.01 m: that soft seat hits its stops and \
             its VDV jumps to 2.4; the best seat needs about five times more damping \
             (c_seat near 530 N·s/m, VDV 0.74). Click a cell to try that seat.",
        ),
        link: "road=paper1&speed_kmh=60&controls=k_seat,c_seat,seat_stroke",
        tab: Tab::TuningMap,
        view: View::Displacement,
        study: false,
    }
}

/// Lesson 5: a phone's record of a real ride, beside the model.
fn your_own_ride() -> Lesson {
    Lesson {
        id: "your-own-ride",
        title: tr("Your own ride"),
        goal: tr(
            "Measure a real ride with a phone and rate it as ISO 2631-1 does, next to \
             the model's seat.",
        ),
        question: tr("Before you measure: will your bus or car ride be \"not \
             uncomfortable\" (a_w below 0.315 m/s²) or worse? Is a rough road at low speed \
             worse than a smooth one at high speed?"),
        look_at: tr(
            "Lay the phone flat on the seat cushion, screen up. Record with \
             phyphox (\"Acceleration (without g)\") or Sensor Logger, at 100 Hz or more, \
             for a minute at a steady speed, and export the CSV. Open it here with \"Open \
             record…\" (or drop it on the page) and read the vertical axis (z, Wk): a_w, \
             its class, VDV. Tick \"Compare with the model\" and set speed_kmh to your \
             speed: the model drives an ISO 8608 class C road (a_w 0.17 m/s² at 50 km/h). \
             Each class up (iso_class D) doubles the road's roughness, and this linear \
             model's a_w doubles with it.",
        ),
        link: "road=iso8608&iso_class=C&speed_kmh=50&controls=speed_kmh,iso_class",
        tab: Tab::Record,
        view: View::Acceleration,
        study: false,
    }
}

/// The window's state.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct LessonsView {
    /// The window is open.
    open: bool,
    /// The lesson last opened (index into [`lessons`]).
    active: Option<usize>,
    /// The lesson whose text the window shows.
    shown: usize,
}

impl RideLabApp {
    /// Opens lesson `index` (of [`lessons`]): its class link through
    /// [`RideLabApp::apply_hash`], then its tab, plotted quantity and paper-study overlay.
    /// An index past the last lesson changes nothing.
    pub fn open_lesson(&mut self, index: usize) {
        let Some(lesson) = lessons().get(index).copied() else {
            return;
        };
        self.apply_hash(lesson.link);
        self.tab = lesson.tab;
        self.view = lesson.view;
        self.study_mode = lesson.study;
        self.lessons.active = Some(index);
        self.lessons.shown = index;
    }

    /// Leaves the lesson opened in this page: the whole panel again (every control, none
    /// fixed, the answer shown), the address without the lesson's view entries.
    pub fn leave_lesson(&mut self) {
        self.clear_class_restrictions();
        self.lessons.active = None;
        self.hash_dirty = true;
    }

    /// The lesson last opened (index into [`lessons`]), if any.
    pub fn active_lesson(&self) -> Option<usize> {
        self.lessons.active
    }

    /// Whether the "Lessons" window is open.
    pub fn lessons_open(&self) -> bool {
        self.lessons.open
    }

    /// Opens or closes the "Lessons" window.
    pub fn set_lessons_open(&mut self, open: bool) {
        self.lessons.open = open;
    }
}

/// The "Lessons" button (for the buttons row and the "More" menu).
pub(super) fn button(app: &mut RideLabApp, ui: &mut Ui) {
    if ui
        .button(tr("Lessons"))
        .on_hover_text(tr("Five ready lessons for a class, each with its link"))
        .clicked()
    {
        app.lessons.open = true;
    }
}

/// Escape closes the window (before the other windows' keys: it is on top), unless the
/// shortcuts list or the data table is open (Escape closes those first) or a text field
/// takes the keys.
pub(super) fn handle_escape(app: &mut RideLabApp, ctx: &Context) {
    if !app.lessons.open || app.shortcuts_open || app.table_open || ctx.text_edit_focused() {
        return;
    }
    if ctx.input_mut(|i| i.consume_key(egui::Modifiers::NONE, Key::Escape)) {
        app.lessons.open = false;
    }
}

/// The window, while open: a short introduction, the lessons' titles (one chosen), then the
/// chosen lesson: goal, question, what to look at, its buttons.
pub(super) fn window(app: &mut RideLabApp, ctx: &Context) {
    if !app.lessons.open {
        return;
    }
    let screen = ctx.content_rect();
    // A phone: nearly the whole width; wider screens: a column at the right.
    let width = (screen.width() - 24.0).clamp(160.0, 520.0);
    let mut open = true;
    let mut asked = Asked::default();
    let view = app.lessons;
    egui::Window::new(tr("Lessons"))
        .id(egui::Id::unique("ridelab_lessons"))
        .open(&mut open)
        .collapsible(false)
        // Not resizable, and its own scroll area below: the window takes the height of the
        // lesson shown, up to the screen's, and scrolls beyond it (a window's own scrolling
        // keeps its first height and hides the rest).
        .resizable(false)
        .default_width(width)
        .max_width(screen.width() - 16.0)
        .max_height(screen.height() - 32.0)
        .pivot(egui::Align2::RIGHT_TOP)
        .default_pos(screen.right_top() + egui::vec2(-12.0, 48.0))
        .constrain(true)
        .show(ctx, |ui| {
            egui::ScrollArea::vertical()
                .id_salt("ridelab_lessons_scroll")
                .max_height(screen.height() - 120.0)
                .min_scrolled_height(screen.height() - 120.0)
                .show(ui, |ui| asked = body(ui, view));
        });
    if let Some(i) = asked.show {
        app.lessons.shown = i;
    }
    if let Some(i) = asked.open {
        app.open_lesson(i);
    }
    if let Some(link) = asked.copy {
        app.outbox
            .push(PlatformRequest::CopyToClipboard(format!("#{link}")));
    }
    if !open || asked.close {
        app.lessons.open = false;
    }
}

/// What the window's buttons asked for this frame.
#[derive(Default)]
struct Asked {
    /// Show this lesson's text.
    show: Option<usize>,
    /// Open this lesson.
    open: Option<usize>,
    /// Copy this link.
    copy: Option<&'static str>,
    /// Close the window.
    close: bool,
}

/// The window's content.
fn body(ui: &mut Ui, view: LessonsView) -> Asked {
    let intro = tr(
        "Each lesson opens its settings (its class link) and the right tab. Ask the \
                    question first, let the class predict, then look.",
    );
    let open_hover = tr("Apply the lesson's settings (its class link) and show its tab");
    let copy_hover = tr("Copy the lesson's class link, to send to the class");
    let mut asked = Asked::default();
    let all = lessons();
    let shown = view.shown.min(all.len() - 1);
    ui.add(egui::Label::new(intro).wrap());
    ui.separator();
    for (i, lesson) in all.iter().enumerate() {
        let title = trf(
            "Lesson {n}: {title}",
            &[("n", &(i + 1)), ("title", &lesson.title)],
        );
        if ui.selectable_label(i == shown, title).clicked() {
            asked.show = Some(i);
        }
    }
    ui.separator();
    let lesson = &all[shown];
    let n = shown + 1;
    let h = ui.label(RichText::new(lesson.title).heading());
    super::describe::heading(&h, 2);
    section(ui, tr("Goal"), lesson.goal);
    section(ui, tr("Predict"), lesson.question);
    section(ui, tr("Look at"), lesson.look_at);
    ui.horizontal_wrapped(|ui| {
        let open = RichText::new(trf("Open lesson {n}", &[("n", &n)])).strong();
        if ui.button(open).on_hover_text(open_hover).clicked() {
            asked.open = Some(shown);
        }
        let copy = trf("Copy the link of lesson {n}", &[("n", &n)]);
        if ui.button(copy).on_hover_text(copy_hover).clicked() {
            asked.copy = Some(lesson.link);
        }
    });
    if view.active == Some(shown) {
        ui.label(RichText::new(tr("This lesson is open.")).italics());
    }
    ui.separator();
    if ui.button(tr("Close")).clicked() {
        asked.close = true;
    }
    asked
}

/// A lesson's part: its heading, then its text, wrapped.
fn section(ui: &mut Ui, heading: &str, text: &str) {
    ui.label(RichText::new(heading).strong());
    ui.add(egui::Label::new(text).wrap());
}
