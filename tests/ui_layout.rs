//! The interface on any screen, driven headless with egui_kittest: the arrangement chosen by
//! width (phone 390 × 844, tablet 768 × 1024, laptop 1280 × 720, projector 1920 × 1080),
//! the phone's controls sheet with a finger drag on a slider, touch-sized targets, the shared
//! legends, presentation mode from a link with the arrow keys, "Save picture" and `layout()`.

#![cfg(not(target_arch = "wasm32"))]

use egui::{Pos2, Rect, pos2, vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use ridelab::app::layout::Mode;
use ridelab::app::{PlatformRequest, RideLabApp, Tab};

fn harness_at(w: f32, h: f32, app: RideLabApp) -> Harness<'static, RideLabApp> {
    Harness::builder()
        .with_size(vec2(w, h))
        .build_ui_state(|ui, app: &mut RideLabApp| app.ui(ui), app)
}

/// The app without the paper-study overlay (computed over frames), so that `run` settles.
fn quiet() -> RideLabApp {
    let mut app = RideLabApp::default();
    app.set_study_mode(false);
    app
}

fn screen(w: f32, h: f32) -> Rect {
    Rect::from_min_size(Pos2::ZERO, vec2(w, h))
}

/// `r` lies inside `outer` (to half a point).
fn inside(r: Rect, outer: Rect) -> bool {
    outer.expand(0.5).contains_rect(r)
}

/// A finger on the screen, as eframe reports one in the browser: a touch event and the
/// primary pointer it drives. Frames pass between the press, each move and the release.
fn finger_drag(h: &mut Harness<'_, RideLabApp>, from: Pos2, to: Pos2) {
    let touch = |phase, pos| egui::Event::Touch {
        device_id: egui::TouchDeviceId(1),
        id: egui::TouchId(1),
        phase,
        pos,
        force: None,
    };
    h.event(egui::Event::PointerButton {
        pos: from,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    });
    h.event(touch(egui::TouchPhase::Start, from));
    h.step();
    for i in 1..=8 {
        let p = from + (to - from) * (i as f32 / 8.0);
        h.event(egui::Event::PointerMoved(p));
        h.event(touch(egui::TouchPhase::Move, p));
        h.step();
    }
    h.event(egui::Event::PointerButton {
        pos: to,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.event(egui::Event::PointerGone);
    h.event(touch(egui::TouchPhase::End, to));
    h.run();
}

#[test]
fn breakpoints() {
    assert_eq!(Mode::of_width(320.0), Mode::Phone);
    assert_eq!(Mode::of_width(699.0), Mode::Phone);
    assert_eq!(Mode::of_width(700.0), Mode::Tablet);
    assert_eq!(Mode::of_width(1099.0), Mode::Tablet);
    assert_eq!(Mode::of_width(1100.0), Mode::Laptop);
    assert_eq!(Mode::of_width(1599.0), Mode::Laptop);
    assert_eq!(Mode::of_width(1600.0), Mode::Projector);
    assert_eq!(Mode::of_width(3840.0), Mode::Projector);
}

#[test]
fn a_phone_shows_the_plots_first_and_full_width() {
    let (w, ht) = (390.0, 844.0);
    let mut h = harness_at(w, ht, RideLabApp::default());
    h.run_steps(10);
    let app = h.state();
    assert_eq!(app.layout_mode(), Mode::Phone);
    let r = app.regions();
    let plots = r.plots.expect("plots drawn");
    assert!(plots.width() >= 0.9 * w, "plots {plots:?}");
    assert!(plots.height() >= ht / 3.0, "plots {plots:?}");
    assert!(
        r.controls.is_none(),
        "the controls wait behind their button"
    );
    let readout = r.readout.expect("the condensed readout");
    assert!(
        readout.min.y >= plots.max.y - 1.0,
        "readout {readout:?} under plots {plots:?}"
    );
    for region in [plots, readout] {
        assert!(inside(region, screen(w, ht)), "{region:?} overflows");
    }
    // A short heading: the title does not eat the first screen.
    h.get_by_label("RideLab");
    assert!(h.query_by_label_contains("8-DOF ride simulator").is_none());
    // The condensed readout: class with a_w, VDV, the main peaks.
    let class = app.summary().unwrap().seat_comfort.class.label();
    h.get_by_label_contains(&format!("— {class}"));
    h.get_by_label_contains("VDV ");
    // The paper's car on road 1 at 60 km/h (README): seat 18.07 mm, pitch 0.783°, 2.55 m/s².
    h.get_by_label("seat 18.1 mm");
    h.get_by_label("pitch 0.783 deg");
    h.get_by_label("seat acc. 2.55 m/s²");
    // Every tab reachable without scrolling sideways.
    for t in Tab::ALL {
        let rect = h.get_by_label(t.short_label()).rect();
        assert!(inside(rect, screen(w, ht)), "tab {} at {rect:?}", t.label());
    }
}

#[test]
fn the_phone_controls_open_from_their_button_and_a_finger_drag_changes_the_run() {
    let (w, ht) = (390.0, 844.0);
    let mut app = quiet();
    app.set_touch_screen(true);
    let mut h = harness_at(w, ht, app);
    h.run();
    assert!(!h.state().controls_open());
    let button = h.get_by_label("Controls").rect();
    assert!(button.height() >= 44.0, "touch target {button:?}");
    h.get_by_label("Controls").click();
    h.run();
    let r = h.state().regions();
    let controls = r.controls.expect("the sheet is open");
    assert!(inside(controls, screen(w, ht)), "sheet {controls:?}");
    let plots = r.plots.unwrap();
    assert!(
        plots.width() >= 0.9 * w && plots.height() >= 150.0,
        "plots {plots:?}"
    );
    assert!(
        controls.min.y >= plots.max.y - 1.0,
        "the sheet comes up from the bottom"
    );

    let slider = h.get_by_label("speed_kmh slider").rect();
    assert!(
        inside(slider, controls),
        "speed slider {slider:?} in the sheet"
    );
    assert!(slider.width() >= 0.6 * w, "a full-width slider: {slider:?}");
    assert!(slider.height() >= 44.0, "touch target {slider:?}");
    let before = h.state().summary().unwrap().speed_kmh;
    let y = slider.center().y;
    let at = |f: f32| pos2(slider.left() + f * slider.width(), y);
    finger_drag(&mut h, at(0.3), at(0.8));
    let app = h.state();
    let after = app.summary().unwrap().speed_kmh;
    assert!(after > before + 50.0, "speed {before} -> {after} km/h");
    assert_eq!(app.scenario().speed_kmh, after);
    assert!(app.touch_targets());

    h.get_by_label("Close controls").click();
    h.run();
    assert!(h.state().regions().controls.is_none());
}

#[test]
fn a_tablet_gives_the_plots_most_of_the_width_and_opens_the_panels_on_demand() {
    let (w, ht) = (768.0, 1024.0);
    let mut h = harness_at(w, ht, quiet());
    h.run();
    assert_eq!(h.state().layout_mode(), Mode::Tablet);
    let r = h.state().regions();
    let plots = r.plots.unwrap();
    assert!(plots.width() >= 0.6 * w, "plots {plots:?}");
    assert!(r.controls.is_none());
    assert!(
        r.readout.unwrap().min.y >= plots.max.y - 1.0,
        "the strip under the plots"
    );
    h.get_by_label("RideLab — 8-DOF ride simulator");

    h.get_by_label("Controls").click();
    h.run();
    let r = h.state().regions();
    let controls = r.controls.expect("controls shown");
    assert!(
        controls.max.x <= r.plots.unwrap().min.x + 1.0,
        "controls on the left"
    );
    // Squeezed below 560 px the panels go one under the other (a scrolling column).
    let seat = h.get_by_label("Seat displacement — x_seat [mm]").rect();
    let body = h.get_by_label("Body displacement — x_body [mm]").rect();
    assert!(
        body.min.y > seat.max.y + 100.0,
        "seat {seat:?}, body {body:?}"
    );
    h.get_by_label("Readout").click();
    h.run();
    let r = h.state().regions();
    let readout = r.readout.unwrap();
    assert!(
        readout.min.x >= r.plots.unwrap().max.x - 1.0,
        "readout on the right"
    );
    h.get_by_label_contains("a_w = ");
    for region in [r.controls.unwrap(), r.plots.unwrap(), readout] {
        assert!(inside(region, screen(w, ht)), "{region:?} overflows");
    }
}

#[test]
fn on_a_laptop_and_a_projector_the_plots_take_half_the_screen_and_panels_hide() {
    for (w, ht, mode) in [
        (1280.0, 720.0, Mode::Laptop),
        (1920.0, 1080.0, Mode::Projector),
    ] {
        let mut h = harness_at(w, ht, quiet());
        h.run();
        assert_eq!(h.state().layout_mode(), mode);
        let r = h.state().regions();
        let plots = r.plots.unwrap();
        assert!(
            plots.width() >= 0.5 * w && plots.height() >= 0.5 * ht,
            "{w}x{ht}: plots {plots:?}"
        );
        let (controls, readout) = (r.controls.unwrap(), r.readout.unwrap());
        assert!(controls.max.x <= plots.min.x + 1.0 && readout.min.x >= plots.max.x - 1.0);
        for region in [controls, plots, readout] {
            assert!(
                inside(region, screen(w, ht)),
                "{w}x{ht}: {region:?} overflows"
            );
        }
        h.get_by_label("Controls").click();
        h.run();
        h.get_by_label("Readout").click();
        h.run();
        let r = h.state().regions();
        assert!(r.controls.is_none(), "{w}x{ht}: controls hidden");
        let wider = r.plots.unwrap();
        assert!(
            wider.width() > plots.width() + 200.0,
            "{wider:?} vs {plots:?}"
        );
        assert!(
            r.readout.unwrap().min.y >= wider.max.y - 1.0,
            "the strip instead"
        );
    }
}

#[test]
fn legends_are_shared_above_the_plots_and_none_is_inside_one() {
    let mut h = harness_at(1280.0, 720.0, RideLabApp::default());
    h.run_steps(10);
    assert_eq!(h.state().study_progress(), Some((5, 5)));
    let title = h.get_by_label("Seat displacement — x_seat [mm]").rect();
    for v in [60, 90, 120, 150, 180] {
        // Exactly one label per speed: egui_plot's own legend would add one per panel.
        let labels: Vec<Rect> = h
            .get_all_by_label(&format!("{v} km/h"))
            .map(|n| n.rect())
            .collect();
        assert_eq!(labels.len(), 1, "{v} km/h: {labels:?}");
        assert!(
            labels[0].max.y <= title.min.y + 1.0,
            "legend above the panels"
        );
    }
    assert!(h.query_by_label_contains("(now)").is_none());
    // A speed off the paper's five (a slider dragged) is drawn over them, and named.
    h.state_mut().set_value("speed_kmh", "75").unwrap();
    h.run_steps(10);
    assert_eq!(h.get_all_by_label("75 km/h (now)").count(), 1);
    let road = h.get_by_label("Road under the wheels [mm]").rect();
    for corner in ["fl", "rl", "fr", "rr"] {
        let labels: Vec<Rect> = h
            .get_all_by_label(&format!("road_{corner}"))
            .map(|n| n.rect())
            .collect();
        assert_eq!(labels.len(), 1, "road_{corner}: {labels:?}");
        assert!(
            (labels[0].center().y - road.center().y).abs() < 30.0,
            "road_{corner} beside the road plot's title"
        );
    }
}

#[test]
fn presentation_mode_from_a_link_steps_the_speed_with_the_arrow_keys() {
    let (w, ht) = (1280.0, 720.0);
    let mut h = harness_at(w, ht, quiet());
    h.state_mut().apply_hash("#present=1");
    h.run();
    let app = h.state_mut();
    assert!(app.present());
    assert!(app.notices().is_empty(), "{:?}", app.notices());
    assert_eq!(app.settings_string(), "", "present is not a model setting");
    assert!(
        app.take_outbox()
            .contains(&PlatformRequest::SetHash("#present=1".into()))
    );
    let r = app.regions();
    assert!(r.controls.is_none(), "the editor waits behind its button");
    let plots = r.plots.unwrap();
    assert!(
        plots.area() >= 0.7 * w * ht,
        "plots {plots:?}: {:.0} % of the screen",
        100.0 * plots.area() / (w * ht)
    );
    h.get_by_label_contains("Seat: a_w = ");
    // The linear tyre's notice (paper1 at 60 km/h lifts its wheels) on one row: its text and
    // both buttons side by side, so the plots keep the room.
    let text = h.get_by_label_contains("Not physical after").rect();
    let leave = h.get_by_label("Let them leave the road").rect();
    let compare = h.get_by_label("Pin, then switch").rect();
    for b in [leave, compare] {
        assert!(
            (b.center().y - text.center().y).abs() < 0.5 * b.height(),
            "{b:?} beside {text:?}"
        );
    }

    let speed = |h: &Harness<'_, RideLabApp>| h.state().summary().unwrap().speed_kmh;
    for (key, want) in [
        (egui::Key::ArrowRight, 90.0),
        (egui::Key::ArrowRight, 120.0),
        (egui::Key::ArrowLeft, 90.0),
        (egui::Key::ArrowRight, 120.0),
        (egui::Key::ArrowRight, 150.0),
        (egui::Key::ArrowRight, 180.0),
        (egui::Key::ArrowRight, 180.0),
    ] {
        h.key_press(key);
        h.run();
        assert_eq!(speed(&h), want, "after {key:?}");
    }
    // The bar shows the speed (the legend too).
    assert!(
        h.get_all_by_label("180 km/h")
            .any(|n| n.rect().max.y < 80.0),
        "the speed in the bar"
    );
    let out = h.state_mut().take_outbox();
    assert!(out.contains(&PlatformRequest::SetHash("#speed_kmh=180&present=1".into())));

    // The editor behind its button.
    h.get_by_label("Controls").click();
    h.run();
    assert!(h.state().regions().controls.is_some());
    h.get_by_label("Exit presentation").click();
    h.run();
    let app = h.state_mut();
    assert!(!app.present());
    assert!(
        app.take_outbox()
            .contains(&PlatformRequest::SetHash("#speed_kmh=180".into()))
    );
    // Arrow keys are the sliders' again outside presentation mode.
    h.key_press(egui::Key::ArrowLeft);
    h.run();
    assert_eq!(speed(&h), 180.0);
}

#[test]
fn present_in_a_link_is_a_view_setting() {
    let mut app = RideLabApp::from_settings(Some("k_seat=9000"));
    app.apply_hash("#present=1");
    assert!(app.present());
    assert_eq!(
        app.vehicle().k_seat,
        9000.0,
        "a view-only link keeps the settings"
    );
    app.apply_hash("#c_seat=700&present=1");
    assert_eq!(
        (app.vehicle().k_seat, app.vehicle().c_seat),
        (8000.0, 700.0)
    );
    assert_eq!(app.settings_string(), "c_seat=700");
    assert_eq!(app.address_hash(), "#c_seat=700&present=1");
    assert!(app.notices().is_empty(), "{:?}", app.notices());
    app.apply_hash("#present=0");
    assert!(!app.present());
    assert_eq!(app.address_hash(), "#c_seat=700");
    app.apply_hash("#present=maybe");
    assert!(!app.present());
    assert!(
        app.notices()
            .iter()
            .any(|n| n.contains("present=maybe") && n.contains("1 or 0")),
        "{:?}",
        app.notices()
    );
    // "Copy link" carries the model only: students get the ordinary view.
    app.set_present(true);
    app.take_outbox();
    let mut h = harness_at(1920.0, 1080.0, app);
    h.run();
    h.get_by_label("Exit presentation").click();
    h.run();
    h.get_by_label("Copy link").click();
    h.run();
    let out = h.state_mut().take_outbox();
    assert!(out.contains(&PlatformRequest::CopyToClipboard("#c_seat=700".into())));
}

#[test]
fn save_picture_asks_the_platform_for_a_png_named_after_the_run() {
    let mut h = harness_at(1280.0, 720.0, quiet());
    h.run();
    h.state_mut().take_outbox();
    h.get_by_label("Save picture").click();
    h.run();
    h.state_mut().set_value("speed_kmh", "90").unwrap();
    h.state_mut().set_value("road", "paper2").unwrap();
    h.state_mut().take_outbox();
    h.run();
    h.get_by_label("Save picture").click();
    h.run();
    let out = h.state_mut().take_outbox();
    assert_eq!(
        out,
        vec![PlatformRequest::SavePicture {
            filename: "ridelab-paper2-90kmh.png".into()
        }]
    );
    // On a phone it waits in "More".
    let mut h = harness_at(390.0, 844.0, quiet());
    h.run();
    assert!(h.query_by_label("Save picture").is_none());
    h.get_by_label("More").click();
    h.run();
    h.get_by_label("Save picture").click();
    h.run();
    let out = h.state_mut().take_outbox();
    assert_eq!(
        out,
        vec![PlatformRequest::SavePicture {
            filename: "ridelab-paper1-60kmh.png".into()
        }]
    );
}

#[test]
fn layout_json_gives_the_regions_in_css_px() {
    let mut h = harness_at(390.0, 844.0, quiet());
    h.run();
    let json: serde_json::Value = serde_json::from_str(&h.state().layout_json()).unwrap();
    assert_eq!(json["mode"], "phone");
    assert_eq!(json["present"], false);
    assert_eq!(json["tab"], "Time histories");
    assert_eq!(json["screen"]["width"], 390.0);
    assert_eq!(json["screen"]["height"], 844.0);
    let regions = &json["regions"];
    assert!(regions["controls"].is_null());
    let plots = h.state().regions().plots.unwrap();
    let num = |v: &serde_json::Value| v.as_f64().unwrap();
    assert!((num(&regions["plots"]["x"]) - f64::from(plots.min.x)).abs() < 0.01);
    assert!((num(&regions["plots"]["y"]) - f64::from(plots.min.y)).abs() < 0.01);
    assert!((num(&regions["plots"]["width"]) - f64::from(plots.width())).abs() < 0.01);
    assert!((num(&regions["plots"]["height"]) - f64::from(plots.height())).abs() < 0.01);
    assert!(num(&regions["readout"]["height"]) > 20.0);
    // A tap on a tab switches it (and layout() says so).
    h.get_by_label("Tuning").click();
    h.run_steps(3);
    let json: serde_json::Value = serde_json::from_str(&h.state().layout_json()).unwrap();
    assert_eq!(json["tab"], "Seat tuning map");
}

/// Every widget drawn (label, button, slider, plot, …) starts and ends inside the screen's
/// width: nothing is cut at the right edge (vertically, scrolled content may run on).
fn nothing_past_the_edges(h: &Harness<'_, RideLabApp>, w: f32, what: &str) {
    use egui_kittest::kittest::{By, NodeT};
    let nodes: Vec<_> = h.query_all(By::new()).collect();
    assert!(nodes.len() > 30, "{what}: only {} nodes", nodes.len());
    for n in nodes {
        let Some(b) = n.accesskit_node().bounding_box() else {
            continue;
        };
        let r = Rect::from_min_max(
            pos2(b.x0 as f32, b.y0 as f32),
            pos2(b.x1 as f32, b.y1 as f32),
        );
        if r.width() <= 0.0 || r.height() <= 0.0 {
            continue;
        }
        assert!(
            r.min.x >= -0.5 && r.max.x <= w + 0.5,
            "{what}: {:?} \"{}\" at {r:?} crosses the screen's edge (width {w})",
            n.accesskit_node().role(),
            n.accesskit_node()
                .label()
                .or(n.accesskit_node().value())
                .unwrap_or_default()
        );
    }
}

#[test]
fn nothing_is_cut_at_the_right_edge_of_a_phone_or_a_tablet() {
    for (w, ht) in [(390.0, 844.0), (360.0, 740.0), (768.0, 1024.0)] {
        let mut app = RideLabApp::default();
        app.set_touch_screen(true);
        let mut h = harness_at(w, ht, app);
        h.run_steps(10);
        nothing_past_the_edges(&h, w, &format!("{w}x{ht}"));
        h.get_by_label("Controls").click();
        h.run_steps(3);
        nothing_past_the_edges(&h, w, &format!("{w}x{ht} with the controls"));
    }
}

#[test]
fn every_tab_fits_a_phone_a_tablet_and_a_laptop() {
    for (w, ht, touch) in [
        (390.0, 844.0, true),
        (768.0, 1024.0, true),
        (1280.0, 720.0, false),
    ] {
        let mut app = quiet();
        app.set_touch_screen(touch);
        let mut h = harness_at(w, ht, app);
        h.run();
        for t in Tab::ALL {
            // The title that fits the width: full, medium or short.
            let title = [t.label(), t.medium_label(), t.short_label()]
                .into_iter()
                .find(|l| h.query_by_label(l).is_some())
                .unwrap_or_else(|| panic!("{w}: no tab {}", t.label()));
            h.get_by_label(title).click();
            // Some views compute over several frames (the tuning map) or animate: step, not settle.
            h.run_steps(4);
            assert_eq!(h.state().tab(), t);
            nothing_past_the_edges(&h, w, &format!("{w}x{ht} {}", t.label()));
        }
    }
}

/// A phone's screen (CSS px).
const PHONE: (f32, f32) = (390.0, 844.0);

/// The app on a touch phone with its controls sheet opened by its button.
fn phone_with_the_sheet_open() -> Harness<'static, RideLabApp> {
    let mut app = quiet();
    app.set_touch_screen(true);
    let mut h = harness_at(PHONE.0, PHONE.1, app);
    h.run();
    h.get_by_label("Controls").click();
    h.run();
    h
}

#[test]
fn on_a_phone_the_linear_tyres_notice_is_short_and_comes_under_the_seat() {
    let (w, _) = PHONE;
    let mut h = phone_with_the_sheet_open();
    let controls = h.state().regions().controls.expect("the sheet is open");
    // The seat's panel comes first, above the sheet, and the notice under it.
    let seat = h.get_by_label_contains("Seat displacement").rect();
    assert!(
        seat.max.y <= controls.min.y,
        "seat title {seat:?}, sheet {controls:?}"
    );
    let notice = h.get_by_label_contains("Not physical after").rect();
    assert!(
        notice.min.y > seat.max.y + 100.0,
        "notice {notice:?} under the seat's plot {seat:?}"
    );
    assert!(
        h.query_by_label_contains("would be off it").is_none(),
        "the long form is for wider screens"
    );
    // Its two buttons on one row, inside the screen.
    let leave = h.get_by_label("Let them leave the road").rect();
    let compare = h.get_by_label("Pin, then switch").rect();
    assert!(
        (leave.center().y - compare.center().y).abs() < 1.0,
        "{leave:?} {compare:?}"
    );
    assert!(compare.max.x <= w, "{compare:?}");
    // And it works as the long one: the notice's switch (scrolled to, as a finger would).
    h.get_by_label("Close controls").click();
    h.run();
    h.get_by_label("Let them leave the road").click();
    h.run();
    assert_eq!(
        h.state().vehicle().contact.tyre_contact,
        ridelab::model::contact::TyreContact::Liftoff
    );
}

#[test]
fn presenting_on_a_tablet_the_notice_takes_two_rows_inside_the_screen() {
    let (w, ht) = (768.0, 1024.0);
    let mut h = harness_at(w, ht, quiet());
    h.state_mut().apply_hash("#present=1");
    h.run();
    let text = h.get_by_label_contains("Not physical after").rect();
    let leave = h.get_by_label("Let them leave the road").rect();
    let compare = h.get_by_label("Pin, then switch").rect();
    assert!(
        leave.min.y >= text.max.y - 0.5,
        "buttons under the text: {leave:?} {text:?}"
    );
    for r in [text, leave, compare] {
        assert!(inside(r, screen(w, ht)), "{r:?} inside {w} x {ht}");
    }
}

#[test]
fn on_a_phone_a_swipe_after_a_slider_drag_scrolls_the_controls_at_once() {
    let mut h = phone_with_the_sheet_open();
    let slider = h.get_by_label("speed_kmh slider").rect();
    let at = |f: f32| pos2(slider.left() + f * slider.width(), slider.center().y);
    finger_drag(&mut h, at(0.3), at(0.6));
    // Then, as a student would, a swipe up through the inputs from the hint's text.
    let top = h.get_by_label("Paper defaults").rect();
    let from = h
        .get_by_label_contains("Drag a slider or type")
        .rect()
        .center();
    finger_drag(&mut h, from, from - vec2(0.0, 220.0));
    let moved = h
        .query_by_label("Paper defaults")
        .is_none_or(|n| n.rect().min.y < top.min.y - 100.0);
    assert!(
        moved,
        "the first swipe did not scroll: Paper defaults at {top:?}"
    );
}

#[test]
fn no_two_texts_of_the_controls_overlap_at_any_size() {
    // A three-line name ("Suspension end-stop stiffness" over k_susp_stop) once ran into the
    // next row at laptop and projector sizes.
    // (A tall window too, so that every group's rows are on screen. Not a phone: its sheet
    // lies over the plots, whose texts are under it.)
    for (w, ht) in [(1280.0, 720.0), (1920.0, 1080.0), (1280.0, 3000.0)] {
        let mut h = harness_at(w, ht, quiet());
        h.run();
        // (Once the arrangement for the size is known.)
        h.state_mut().set_controls_open(true);
        h.run();
        let panel = h.state().regions().controls.expect("the controls are open");
        let texts: Vec<(String, Rect)> = h
            .query_all_by_role(egui::accesskit::Role::Label)
            .map(|n| {
                let ak = n.accesskit_node();
                let text = ak.label().or_else(|| ak.value()).unwrap_or_default();
                (text, n.rect())
            })
            .filter(|(_, r)| panel.contains_rect(*r))
            .collect();
        assert!(
            texts.len() > 12,
            "{w}: {} texts in the controls",
            texts.len()
        );
        for (i, (a, ra)) in texts.iter().enumerate() {
            for (b, rb) in &texts[i + 1..] {
                let o = ra.intersect(*rb);
                assert!(
                    !(o.width() > 1.0 && o.height() > 1.0),
                    "{w} px: {a:?} at {ra:?} overlaps {b:?} at {rb:?}"
                );
            }
        }
    }
}
