//! The "Lessons" window and what each lesson claims: every lesson's class link is accepted
//! without a notice, the menu opens a lesson (its settings, its tab), Escape closes the window,
//! and each figure or behaviour a lesson's text states is checked against the engine — with
//! expectations written here (the paper's geometry, static loads from Table I, the model's
//! linearity), not values copied from the program.

#![cfg(not(target_arch = "wasm32"))]

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use ridelab::analysis::comfort::ComfortClass;
use ridelab::app::{PlatformRequest, RideLabApp, Tab, View, lessons};
use ridelab::model::contact::TyreContact;
use ridelab::pipeline::response::RunSummary;
use ridelab::pipeline::scenario::PAPER_SPEEDS_KMH;
use ridelab::pipeline::study::{simulate, summarize};
use ridelab::road::RoadKind;
use ridelab::settings::{Key, Settings};

/// The view settings a class link may carry (README, "Class links and embedding").
const VIEW: [&str; 6] = ["present", "lang", "controls", "lock", "reveal", "embed"];

/// The app after lesson `i`'s link alone.
fn linked(i: usize) -> RideLabApp {
    let mut app = RideLabApp::default();
    app.set_study_mode(false);
    app.apply_hash(&format!("#{}", lessons()[i].link));
    app
}

/// The settings of lesson `i` with `extra` (`name=value&…`) on top.
fn lesson_settings(i: usize, extra: &str) -> Settings {
    let mut app = linked(i);
    for entry in extra.split('&').filter(|e| !e.is_empty()) {
        let (name, value) = entry.split_once('=').unwrap();
        app.set_value(name, value)
            .unwrap_or_else(|e| panic!("{entry}: {e}"));
    }
    app.settings().clone()
}

fn run(s: &Settings) -> RunSummary {
    summarize(&s.vehicle, &s.scenario).unwrap()
}

fn peak(s: &RunSummary, name: &str) -> f64 {
    s.peaks.get(name).unwrap().value
}

fn harness(w: f32, h: f32) -> Harness<'static, RideLabApp> {
    let mut app = RideLabApp::default();
    app.set_study_mode(false);
    Harness::builder()
        .with_size(egui::vec2(w, h))
        .build_ui_state(|ui, app: &mut RideLabApp| app.ui(ui), app)
}

#[test]
fn five_lessons_each_with_every_part() {
    let all = lessons();
    assert!(all.len() >= 5);
    for l in &all {
        for (part, text) in [
            ("title", l.title),
            ("goal", l.goal),
            ("question", l.question),
            ("look_at", l.look_at),
        ] {
            assert!(!text.trim().is_empty(), "{}: empty {part}", l.id);
        }
        assert!(l.question.contains('?'), "{}: the question asks", l.id);
        assert!(
            !l.link.starts_with('#'),
            "{}: the link is the hash body",
            l.id
        );
    }
    let tabs: Vec<Tab> = all.iter().map(|l| l.tab).collect();
    assert!(tabs.contains(&Tab::TuningMap) && tabs.contains(&Tab::Record));
}

#[test]
fn every_lesson_link_is_accepted_without_a_notice() {
    for (i, l) in lessons().iter().enumerate() {
        let app = linked(i);
        assert!(app.notices().is_empty(), "{}: {:?}", l.id, app.notices());
        assert!(app.run_error().is_none(), "{}: {:?}", l.id, app.run_error());
        for entry in l.link.split('&') {
            let (name, value) = entry.split_once('=').expect("name=value");
            if VIEW.contains(&name) {
                // The controls a class link shows or locks are real settings.
                if name == "controls" || name == "lock" {
                    for c in value.split(',') {
                        assert!(Key::from_name(c).is_some(), "{}: {c} is no setting", l.id);
                    }
                }
                continue;
            }
            // Each model entry is the setting's value now.
            let key = Key::from_name(name).unwrap_or_else(|| panic!("{}: {name}", l.id));
            assert_eq!(
                app.settings().get(key),
                Some(key.value(value).unwrap()),
                "{}: {entry}",
                l.id
            );
        }
        // Nothing else differs from the defaults: the link starts the lesson afresh.
        let mut fresh = RideLabApp::default();
        fresh.apply_hash(&format!("#{}", l.link));
        fresh.set_value("k_seat", "9000").unwrap();
        fresh.apply_hash(&format!("#{}", l.link));
        assert_eq!(fresh.settings(), app.settings(), "{}", l.id);
    }
}

#[test]
fn opening_a_lesson_from_the_menu_applies_it_and_escape_closes_the_menu() {
    let mut h = harness(1800.0, 1400.0);
    h.run();
    h.state_mut().set_value("k_seat", "12000").unwrap();
    h.get_by_label("Lessons").click();
    h.run();
    assert!(h.state().lessons_open());
    h.get_by_label_contains("Each lesson opens its settings");
    h.get_by_label("Lesson 3: The wheels leave the road")
        .click();
    h.run();
    h.get_by_label("Open lesson 3").click();
    h.run();
    let app = h.state();
    assert_eq!(app.active_lesson(), Some(2));
    assert_eq!(app.scenario().road.kind, RoadKind::Bump);
    assert_eq!(app.scenario().speed_kmh, 120.0);
    assert_eq!(
        app.vehicle().k_seat,
        8000.0,
        "the lesson starts from the defaults"
    );
    assert_eq!(app.tab(), Tab::TimeHistories);
    assert_eq!(app.view(), View::Displacement);
    assert!(app.notices().is_empty(), "{:?}", app.notices());
    // "A single bump, 10 cm high and 1 m long".
    assert_eq!(app.scenario().road.bump_height, 0.10);
    assert_eq!(app.scenario().road.bump_width, 1.0);
    // "the notice above the plots says when a real wheel would be off the road", and its
    // button switches to lift-off, whose notice gives the time in the air.
    h.get_by_label_contains("The paper's linear tyre pulls the wheels back onto the road");
    h.get_by_label("Let the wheels leave the road").click();
    h.run();
    assert_eq!(
        h.state().vehicle().contact.tyre_contact,
        TyreContact::Liftoff
    );
    h.get_by_label_contains("Lift-off model: a wheel first leaves the road");

    // The tuning-map lesson shows its tab, the record lesson its own.
    h.get_by_label("Lesson 4: A soft or a hard seat").click();
    h.run();
    h.get_by_label("Open lesson 4").click();
    // The map computes over many frames: step, not settle.
    h.run_steps(4);
    assert_eq!(h.state().tab(), Tab::TuningMap);
    assert_eq!(h.state().scenario().road.kind, RoadKind::Paper1);
    assert!(h.state().tune_progress() > 0.0, "the map is being computed");
    h.get_by_label("Lesson 5: Your own ride").click();
    h.run_steps(4);
    h.get_by_label("Open lesson 5").click();
    h.run_steps(4);
    assert_eq!(h.state().tab(), Tab::Record);
    h.run();
    assert_eq!(h.state().scenario().road.kind, RoadKind::Random);
    h.get_by_label_contains("No record open.");

    // The lesson's link, for the class.
    h.state_mut().take_outbox();
    h.get_by_label("Copy the link of lesson 5").click();
    h.run();
    let out = h.state_mut().take_outbox();
    let want = format!("#{}", lessons()[4].link);
    assert!(
        out.contains(&PlatformRequest::CopyToClipboard(want)),
        "{out:?}"
    );

    h.key_press(egui::Key::Escape);
    h.run();
    assert!(!h.state().lessons_open());
    assert!(
        h.query_by_label_contains("Each lesson opens its settings")
            .is_none()
    );
}

#[test]
fn on_a_phone_the_lessons_fit_the_width_and_open_from_more() {
    let mut h = harness(390.0, 844.0);
    h.run();
    h.get_by_label("More").click();
    h.run();
    h.get_by_label("Lessons").click();
    h.run();
    assert!(h.state().lessons_open());
    h.get_by_label("Lesson 1: Why the seat moves more than the body")
        .click();
    h.run();
    for text in [
        "Each lesson opens its settings",
        "Compare the peaks of the seat",
    ] {
        let r = h.get_by_label_contains(text).rect();
        assert!(
            r.min.x >= 0.0 && r.max.x <= 390.0,
            "{text}: {r:?} is wider than the phone"
        );
    }
    // The lesson is taller than the phone: the window scrolls to its buttons.
    h.get_by_label("Open lesson 1").scroll_to_me();
    h.run();
    let r = h.get_by_label("Open lesson 1").rect();
    assert!(r.max.y <= 844.0 && r.max.x <= 390.0, "{r:?}");
    h.get_by_label("Open lesson 1").click();
    h.run();
    assert_eq!(h.state().active_lesson(), Some(0));
    h.get_by_label("Close").scroll_to_me();
    h.run();
    h.get_by_label("Close").click();
    h.run();
    assert!(!h.state().lessons_open());
}

/// Lesson 1: the seat moves more than the body, and more than the point of the body it is
/// mounted on; a soft seat moves less than the body.
#[test]
fn lesson_1_the_seat_moves_more_than_the_body() {
    let s = lesson_settings(0, "");
    let (_, response, summary) = simulate(&s.vehicle, &s.scenario).unwrap();
    let seat = peak(&summary, "x_seat");
    let body = peak(&summary, "x_body");
    assert!(seat > body, "seat {seat} body {body}");
    // "about 18 mm for the seat, 15 mm for the body, the seat's a little later".
    assert!((seat * 1000.0 - 18.0).abs() < 0.5, "{seat}");
    assert!((body * 1000.0 - 15.0).abs() < 0.5, "{body}");
    let t = |n: &str| summary.peaks.get(n).unwrap().time;
    assert!(t("x_seat") > t("x_body"));
    // The seat's mount on the body: z_f − (L_f − L_psf) θ + (L_l − L_psl) φ (Table I:
    // 1.4 − 1.0 m, 0.75 − 0.4 m). The seat amplifies its mount's motion.
    let zf = response.column_by_name("x_body").unwrap();
    let th = response.column_by_name("x_pitch").unwrap();
    let ph = response.column_by_name("x_roll").unwrap();
    let mount = (0..zf.len())
        .map(|i| (zf[i] - 0.4 * th[i] + 0.35 * ph[i]).abs())
        .fold(0.0, f64::max);
    assert!(seat > 1.1 * mount, "seat {seat} mount {mount}");
    // The seat alone: √(k/m)/2π with Table I's 8000 N/m and 80 kg, "near 1.6 Hz".
    let f_seat = (s.vehicle.k_seat / s.vehicle.m_seat).sqrt() / (2.0 * std::f64::consts::PI);
    assert!((f_seat - 1.6).abs() < 0.05, "{f_seat}");
    // "make the seat softer (k_seat 2000 N/m): its peak falls below the body's".
    let soft = run(&lesson_settings(0, "k_seat=2000"));
    assert!(peak(&soft, "x_seat") < peak(&soft, "x_body"));
}

/// Lesson 2: the slowest of the paper's speeds is the worst for comfort on paper road 1.
#[test]
fn lesson_2_the_slowest_crossing_is_the_roughest() {
    let runs: Vec<RunSummary> = PAPER_SPEEDS_KMH
        .iter()
        .map(|v| run(&lesson_settings(1, &format!("speed_kmh={v}"))))
        .collect();
    assert_eq!(PAPER_SPEEDS_KMH, [60.0, 90.0, 120.0, 150.0, 180.0]);
    for w in runs.windows(2) {
        assert!(w[1].seat_comfort.aw_rms < w[0].seat_comfort.aw_rms);
        assert!(w[1].seat_comfort.vdv < w[0].seat_comfort.vdv);
        assert!(peak(&w[1], "a_seat") < peak(&w[0], "a_seat"));
    }
    let (first, last) = (&runs[0].seat_comfort, &runs[4].seat_comfort);
    // "from 0.29 m/s² at 60 km/h to 0.11 m/s² at 180 km/h (VDV from 0.84 to 0.30)".
    assert!((first.aw_rms - 0.29).abs() < 0.005, "{}", first.aw_rms);
    assert!((last.aw_rms - 0.11).abs() < 0.005, "{}", last.aw_rms);
    assert!((first.vdv - 0.84).abs() < 0.005, "{}", first.vdv);
    assert!((last.vdv - 0.30).abs() < 0.005, "{}", last.vdv);
    assert_eq!(first.peak_class, ComfortClass::ExtremelyUncomfortable);
    for r in &runs {
        // ISO 2631-1: below 0.315 m/s² is "not uncomfortable".
        assert!(r.seat_comfort.aw_rms < 0.315);
        assert_eq!(r.seat_comfort.class, ComfortClass::NotUncomfortable);
    }
}

/// Table I's static load on the front-left tyre (N): its wheel, the body's share on the front
/// axle (G 1.4 m behind it, 1.1 m ahead of the rear one; centred), the seat's (1.0 m behind
/// the front axle, 0.4 m right of the left wheels on a 1.5 m track).
fn static_load_front_left() -> f64 {
    let g = 9.80665;
    50.0 * g + 1500.0 * g * (1.1 / 2.5) / 2.0 + 80.0 * g * (1.5 / 2.5) * (1.1 / 1.5)
}

/// Lesson 3: with lift-off the wheels really fly (the tyre then carries nothing); the linear
/// tyre instead pulls on the road.
#[test]
fn lesson_3_the_wheels_leave_the_road_only_with_liftoff() {
    let load = static_load_front_left();
    let max_tension = |extra: &str| {
        let s = lesson_settings(2, extra);
        let (_, response, summary) = simulate(&s.vehicle, &s.scenario).unwrap();
        let f = response.column_by_name("force_tire_fl").unwrap();
        (f.into_iter().fold(f64::MIN, f64::max), summary)
    };
    let (linear_pull, linear) = max_tension("");
    assert_eq!(linear.tyre_contact, TyreContact::Linear);
    // The paper's tyre pulls: its tension beyond static exceeds the static load ("up to
    // 4 kN at the front").
    assert!(linear_pull > 1.5 * load, "{linear_pull} vs {load}");
    assert!(
        ((linear_pull - load) / 1000.0 - 4.0).abs() < 0.3,
        "{linear_pull}"
    );

    let (lifted, liftoff) = max_tension("tyre_contact=liftoff");
    assert_eq!(liftoff.tyre_contact, TyreContact::Liftoff);
    // Off the road it carries nothing: its force relative to static is +the static load.
    assert!((lifted - load).abs() < 0.01 * load, "{lifted} vs {load}");
    assert!(liftoff.first_liftoff_s.is_some());
    for air in [liftoff.airborne_s.wheel_fl, liftoff.airborne_s.wheel_fr] {
        // "the front wheels fly for about 0.05 s".
        assert!((air - 0.05).abs() < 0.01, "{air}");
    }
    // "the seat's peak rises from 11 to 17 mm and a_w from 0.16 to 0.24 m/s²".
    let (a, b) = (peak(&linear, "x_seat"), peak(&liftoff, "x_seat"));
    assert!(
        (a * 1000.0 - 11.0).abs() < 0.5 && (b * 1000.0 - 17.0).abs() < 0.5,
        "{a} {b}"
    );
    let (a, b) = (linear.seat_comfort.aw_rms, liftoff.seat_comfort.aw_rms);
    assert!(
        (a - 0.16).abs() < 0.005 && (b - 0.24).abs() < 0.005,
        "{a} {b}"
    );

    // "below about 4.5 cm the wheels stay on the road at this speed".
    let low = run(&lesson_settings(2, "tyre_contact=liftoff&bump_height=0.04"));
    assert!(low.first_liftoff_s.is_none(), "{:?}", low.airborne_s);
    let high = run(&lesson_settings(2, "tyre_contact=liftoff&bump_height=0.05"));
    assert!(high.first_liftoff_s.is_some());
}

/// Lesson 4: without stops the softest, least damped seat is the smoothest; with 10 mm to the
/// stops it hits them and needs more damping.
#[test]
fn lesson_4_a_soft_seat_wins_until_it_hits_its_stops() {
    let vdv = |extra: &str| run(&lesson_settings(3, extra)).seat_comfort.vdv;
    let paper = vdv("");
    let corner = vdv("k_seat=2000&c_seat=100");
    assert!((paper - 0.84).abs() < 0.005 && (corner - 0.20).abs() < 0.005);
    // The corner beats the rest of a coarse grid over the map's ranges (2000–40000 N/m,
    // 100–4000 N·s/m).
    for k in [2000.0, 6000.0, 15000.0, 40000.0] {
        for c in [100.0, 350.0, 1200.0, 4000.0] {
            if (k, c) != (2000.0, 100.0) {
                assert!(vdv(&format!("k_seat={k}&c_seat={c}")) > corner, "{k} {c}");
            }
        }
    }
    // With seat_stroke 0.01 m the soft seat hits its stops and "its VDV jumps to 2.4".
    let stopped = run(&lesson_settings(
        3,
        "k_seat=2000&c_seat=100&seat_stroke=0.01",
    ));
    assert!(stopped.end_stops.seat.hits > 0);
    assert!(
        (stopped.seat_comfort.vdv - 2.4).abs() < 0.1,
        "{}",
        stopped.seat_comfort.vdv
    );
    // "the best seat needs about five times more damping (c_seat near 530, VDV 0.74)".
    let with_stops = |c: f64| vdv(&format!("k_seat=2000&c_seat={c}&seat_stroke=0.01"));
    let best = with_stops(530.0);
    assert!((best - 0.74).abs() < 0.01, "{best}");
    for c in [100.0, 250.0, 400.0, 700.0, 1000.0, 2000.0] {
        assert!(with_stops(c) > best, "c_seat {c}");
    }
}

/// Lesson 5: the model's road class C at 50 km/h, and each class doubling the model's a_w
/// (ISO 8608: each class doubles the road's amplitude; the model is linear).
#[test]
fn lesson_5_each_road_class_doubles_the_models_aw() {
    let aw = |class: &str| {
        run(&lesson_settings(4, &format!("iso_class={class}")))
            .seat_comfort
            .aw_rms
    };
    let (b, c, d) = (aw("B"), aw("C"), aw("D"));
    assert!((c - 0.17).abs() < 0.005, "{c}");
    assert!(
        (c / b - 2.0).abs() < 0.01 && (d / c - 2.0).abs() < 0.01,
        "{b} {c} {d}"
    );
}

/// Lesson 5's steps: a phone's record opens in the Record tab the lesson shows.
#[test]
fn lesson_5_a_phone_record_opens_in_its_tab() {
    let mut app = RideLabApp::default();
    app.open_lesson(4);
    assert_eq!(app.tab(), Tab::Record);
    // A phyphox "Acceleration (without g)" export: 100 Hz, 60 s, a 4 Hz shake on z.
    let mut csv = String::from(
        "\"Time (s)\",\"Linear Acceleration x (m/s^2)\",\"Linear Acceleration y (m/s^2)\",\
         \"Linear Acceleration z (m/s^2)\"\n",
    );
    for i in 0..6000 {
        let t = i as f64 / 100.0;
        let z = 0.5 * (2.0 * std::f64::consts::PI * 4.0 * t).sin();
        csv.push_str(&format!("{t},0.0,0.0,{z}\n"));
    }
    app.file_opened("Raw Data.csv", &csv);
    assert_eq!(
        app.notices(),
        ["Record loaded from Raw Data.csv (shown in the Record tab)."]
    );
    assert_eq!(app.tab(), Tab::Record);
}

/// The README's teacher notes give every lesson's title and link.
#[test]
fn the_readme_lists_every_lesson() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let notes = &readme[readme
        .find("## Teacher notes")
        .expect("a Teacher notes section")..];
    for l in lessons() {
        assert!(notes.contains(l.title), "{}", l.title);
        assert!(notes.contains(&format!("#{}", l.link)), "{}", l.link);
    }
}

#[test]
fn a_lesson_opened_in_the_page_can_be_left_for_the_whole_panel_a_class_link_cannot() {
    let i = lessons()
        .iter()
        .position(|l| l.link.contains("controls="))
        .expect("a lesson that shows only some controls");
    let mut h = harness(1600.0, 1000.0);
    h.run();
    h.state_mut().open_lesson(i);
    h.run();
    assert!(h.state().controls_restricted());
    h.get_by_label("Whole panel").click();
    h.run();
    let app = h.state();
    assert!(!app.controls_restricted() && !app.reveal_mode());
    assert_eq!(app.shown_controls(), None);
    assert_eq!(app.active_lesson(), None);
    let hash = app.address_hash();
    assert!(
        !hash.contains("controls=") && !hash.contains("reveal="),
        "{hash}"
    );
    // The lesson's settings stay: only the view is whole again.
    assert_eq!(app.settings(), &lesson_settings(i, ""));
    assert!(h.query_by_label("Whole panel").is_none());
    // A student's class link has no way out of the teacher's view in the panel.
    let mut app = linked(i);
    app.set_study_mode(false);
    let mut s = Harness::builder()
        .with_size(egui::vec2(1600.0, 1000.0))
        .build_ui_state(|ui, app: &mut RideLabApp| app.ui(ui), app);
    s.run();
    assert!(s.state().controls_restricted());
    assert!(s.query_by_label("Whole panel").is_none());
}
