//! Class links, driven headless with egui_kittest: `controls=` shows exactly the named controls
//! (and refuses an unknown name with a notice naming it), `lock=` draws them disabled,
//! `reveal=1` hides the comfort figures and the seat's curve until "Reveal" (a new run hides
//! them again), `embed=1` drops the top bar; the view entries travel in the address and in
//! "Copy link" but never in the saved settings; the "Share with class" dialog builds the link
//! and its QR code, which decodes back to the link.

#![cfg(not(target_arch = "wasm32"))]

use egui::vec2;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use ridelab::app::share::{QUIET, qr_modules};
use ridelab::app::{PlatformRequest, RideLabApp};
use ridelab::settings::Key;

/// A laptop screen: the controls and the readout panels are open.
fn laptop(app: RideLabApp) -> Harness<'static, RideLabApp> {
    Harness::builder()
        .with_size(vec2(1280.0, 720.0))
        .build_ui_state(|ui, app: &mut RideLabApp| app.ui(ui), app)
}

/// The app (without the paper-study overlay, so frames settle) after the link `hash`.
fn linked(hash: &str) -> RideLabApp {
    let mut app = RideLabApp::default();
    app.set_study_mode(false);
    app.set_page_address("https://example.org/ridelab/");
    app.apply_hash(hash);
    app
}

fn key(name: &str) -> Key {
    Key::from_name(name).expect(name)
}

#[test]
fn controls_shows_exactly_the_named_controls() {
    let mut h = laptop(linked("#controls=k_seat,c_seat,speed_kmh"));
    h.run();
    for shown in ["k_seat slider", "c_seat slider", "speed_kmh slider"] {
        h.get_by_label(shown);
    }
    for absent in [
        "m_seat slider",
        "k_front slider",
        "bump_height slider",
        "gamma slider",
    ] {
        assert!(h.query_by_label(absent).is_none(), "{absent} is shown");
    }
    // The groups without a shown control, and the buttons that change hidden settings.
    for absent in [
        "Front suspension",
        "Road",
        "Tyres",
        "Paper defaults",
        "Reset seat",
        "Reset speed",
    ] {
        assert!(h.query_by_label(absent).is_none(), "{absent:?} is shown");
    }
    let app = h.state();
    assert_eq!(
        app.shown_controls(),
        Some(vec!["k_seat", "c_seat", "speed_kmh"])
    );
    assert!(app.notices().is_empty(), "{:?}", app.notices());
    let json: serde_json::Value = serde_json::from_str(&app.layout_json()).unwrap();
    assert_eq!(
        json["controls"],
        serde_json::json!(["k_seat", "c_seat", "speed_kmh"])
    );
    assert_eq!(json["embed"], false);
    assert_eq!(json["reveal"], false);
}

#[test]
fn the_ordinary_page_has_every_control_and_the_reset_buttons() {
    let mut h = laptop(linked(""));
    h.run();
    for shown in [
        "k_seat slider",
        "k_front slider",
        "Paper defaults",
        "Reset seat",
    ] {
        h.get_by_label(shown);
    }
    let json: serde_json::Value = serde_json::from_str(&h.state().layout_json()).unwrap();
    assert!(json["controls"].is_null());
}

#[test]
fn an_unknown_control_is_named_in_a_notice_and_the_rest_kept() {
    let mut h = laptop(linked("#controls=k_seet,c_seat"));
    h.run();
    let notices = h.state().notices().to_vec();
    assert!(
        notices
            .iter()
            .any(|n| n.starts_with("Link: ignored controls=k_seet") && n.contains("k_seat")),
        "{notices:?}"
    );
    h.get_by_label("c_seat slider");
    assert!(h.query_by_label("k_seat slider").is_none());
    // The address no longer carries the bad name.
    assert_eq!(h.state().address_hash(), "#controls=c_seat");
}

#[test]
fn a_bad_flag_is_refused_with_a_notice() {
    let app = linked("#reveal=maybe&embed=2");
    let notices = app.notices();
    assert!(
        notices
            .iter()
            .any(|n| n.starts_with("Link: ignored reveal=maybe"))
    );
    assert!(
        notices
            .iter()
            .any(|n| n.starts_with("Link: ignored embed=2"))
    );
    assert!(!app.reveal_mode() && !app.embedded());
}

#[test]
fn a_locked_control_is_disabled_and_a_click_changes_nothing() {
    let mut h = laptop(linked("#controls=k_seat,speed_kmh&lock=k_seat"));
    h.run();
    let slider = h.get_by_label("k_seat slider");
    assert!(
        slider.accesskit_node().is_disabled(),
        "k_seat is not locked"
    );
    slider.click();
    h.run();
    assert_eq!(h.state().vehicle().k_seat, 8000.0, "the paper's k_seat");
    // The unlocked speed slider does move on the same click (the test can fail).
    let speed = h.get_by_label("speed_kmh slider");
    assert!(!speed.accesskit_node().is_disabled());
    speed.click();
    h.run();
    assert_ne!(h.state().scenario().speed_kmh, 60.0);
    // The JS handle's set still works on a locked control.
    h.state_mut().handle_set("k_seat", "9000").unwrap();
    assert_eq!(h.state().vehicle().k_seat, 9000.0);
}

/// Whether any label of the tree contains `text`.
fn shows(h: &Harness<'_, RideLabApp>, text: &str) -> bool {
    h.query_by_label_contains(text).is_some()
}

#[test]
fn reveal_hides_the_answer_until_reveal_and_a_new_run_hides_it_again() {
    let mut h = laptop(linked("#reveal=1"));
    h.run();
    let class = h.state().summary().unwrap().seat_comfort.class.label();
    assert!(h.state().answer_hidden());
    assert!(!shows(&h, "a_w = "), "a_w shown before Reveal");
    assert!(
        !shows(&h, &format!("— {class}")),
        "class shown before Reveal"
    );
    assert!(!shows(&h, "MTVV (1 s)"));
    assert!(!shows(&h, "seat displacement"));
    // The seat's plot describes nothing.
    let seat_plot = h.get_by_label_contains("Plot of seat vertical");
    let said = seat_plot.accesskit_node().description().unwrap_or_default();
    assert!(!said.contains("peak"), "{said}");
    // The body's plot still shows its figures.
    let body_plot = h.get_by_label_contains("Plot of body vertical");
    assert!(
        body_plot
            .accesskit_node()
            .description()
            .unwrap_or_default()
            .contains("peak")
    );
    h.get_by_label("Reveal").click();
    h.run();
    assert!(!h.state().answer_hidden());
    assert!(shows(&h, "a_w = "), "a_w hidden after Reveal");
    assert!(shows(&h, &format!("— {class}")));
    assert!(shows(&h, "MTVV (1 s)"));
    // A changed setting hides it again, and the live region does not say it.
    h.state_mut().set_announcements(true);
    h.state_mut().set_value("speed_kmh", "90").unwrap();
    let said: Vec<String> = h
        .state_mut()
        .take_outbox()
        .into_iter()
        .filter_map(|r| match r {
            PlatformRequest::Announce(t) => Some(t),
            _ => None,
        })
        .collect();
    assert_eq!(said.len(), 1, "{said:?}");
    assert!(
        said[0].contains("90 km/h") && !said[0].contains("a_w"),
        "{said:?}"
    );
    h.run();
    assert!(h.state().answer_hidden());
    assert!(!shows(&h, "a_w = "), "a_w shown after a new run");
}

#[test]
fn the_view_entries_travel_in_the_address_and_copy_link_but_not_in_the_saved_settings() {
    let link = "#k_seat=9000&controls=k_seat,speed_kmh&lock=k_seat&reveal=1";
    let mut h = laptop(linked(link));
    h.run();
    assert_eq!(h.state().address_hash(), link);
    h.state_mut().take_outbox();
    h.get_by_label("Copy link").click();
    h.run();
    let copied: Vec<_> = h
        .state_mut()
        .take_outbox()
        .into_iter()
        .filter(|r| matches!(r, PlatformRequest::CopyToClipboard(_)))
        .collect();
    assert_eq!(
        copied,
        vec![PlatformRequest::CopyToClipboard(link.to_owned())]
    );
    let saved = h.state().saved_string();
    assert_eq!(saved, "k_seat=9000");
    // A later plain visit (the saved settings, no hash) is the ordinary page; view entries in
    // the saved settings are not restored either.
    for stored in [
        saved.as_str(),
        "k_seat=9000&controls=k_seat&reveal=1&embed=1",
    ] {
        let app = RideLabApp::from_settings(Some(stored));
        assert!(!app.controls_restricted(), "{stored}");
        assert!(!app.reveal_mode() && !app.embedded(), "{stored}");
        assert!(app.locked_controls().is_empty());
        assert_eq!(app.vehicle().k_seat, 9000.0);
    }
}

#[test]
fn embed_has_no_top_bar_but_the_plots_and_the_controls() {
    let mut h = laptop(linked("#embed=1&controls=k_seat"));
    h.run();
    assert!(
        h.query_by_label("Copy link").is_none(),
        "the top bar is drawn"
    );
    assert!(h.query_by_label("Present").is_none());
    h.get_by_label("k_seat slider");
    let r = h.state().regions();
    assert!(r.plots.is_some() && r.controls.is_some());
    let json: serde_json::Value = serde_json::from_str(&h.state().layout_json()).unwrap();
    assert_eq!(json["embed"], true);
    // Notices are still shown.
    let mut h = laptop(linked("#embed=1&controls=bogus_name"));
    h.run();
    h.get_by_label_contains("Link: ignored controls=bogus_name");
}

/// Decodes the QR code of the module matrix `(n, modules)`, drawn as a grayscale image with
/// the quiet zone and `px` pixels per module.
fn decode(n: usize, modules: &[bool], px: usize) -> String {
    let side = (n + 2 * QUIET) * px;
    let image = rqrr::PreparedImage::prepare_from_greyscale(side, side, |x, y| {
        let (mx, my) = (x / px, y / px);
        let dark = (QUIET..QUIET + n).contains(&mx)
            && (QUIET..QUIET + n).contains(&my)
            && modules[(my - QUIET) * n + (mx - QUIET)];
        if dark { 0 } else { 255 }
    });
    let mut image = image;
    let grids = image.detect_grids();
    assert_eq!(grids.len(), 1, "one QR code found");
    grids[0].decode().expect("the code decodes").1
}

/// Every filled rectangle (rect, colour) of the last frame's shapes.
fn painted_rects(h: &Harness<'_, RideLabApp>) -> Vec<(egui::Rect, egui::Color32)> {
    fn walk(shape: &egui::Shape, out: &mut Vec<(egui::Rect, egui::Color32)>) {
        match shape {
            egui::Shape::Rect(r) => out.push((r.rect, r.fill)),
            egui::Shape::Vec(v) => v.iter().for_each(|s| walk(s, out)),
            _ => {}
        }
    }
    let mut out = Vec::new();
    for c in &h.output().shapes {
        walk(&c.shape, &mut out);
    }
    out
}

/// Decodes the QR code the dialog painted in `area`: a white square with black rectangles on
/// it, rasterised at one pixel per point.
fn decode_painted(h: &Harness<'_, RideLabApp>, area: egui::Rect) -> String {
    let rects = painted_rects(h);
    assert!(
        rects
            .iter()
            .any(|(r, c)| *c == egui::Color32::WHITE && (r.width() - area.width()).abs() < 1.0),
        "no white square under the code"
    );
    let dark: Vec<egui::Rect> = rects
        .iter()
        .filter(|(r, c)| *c == egui::Color32::BLACK && area.expand(0.5).contains_rect(*r))
        .map(|(r, _)| *r)
        .collect();
    assert!(dark.len() > 50, "{} dark modules painted", dark.len());
    let side = area.width().round() as usize;
    let mut image = vec![255u8; side * side];
    for r in &dark {
        let (x0, y0) = (
            (r.min.x - area.min.x).round(),
            (r.min.y - area.min.y).round(),
        );
        let (x1, y1) = (
            (r.max.x - area.min.x).round(),
            (r.max.y - area.min.y).round(),
        );
        for y in (y0 as usize)..(y1 as usize).min(side) {
            for x in (x0 as usize)..(x1 as usize).min(side) {
                image[y * side + x] = 0;
            }
        }
    }
    let mut prepared =
        rqrr::PreparedImage::prepare_from_greyscale(side, side, |x, y| image[y * side + x]);
    let grids = prepared.detect_grids();
    assert_eq!(grids.len(), 1, "one QR code in the painted square");
    grids[0].decode().expect("the painted code decodes").1
}

#[test]
fn the_dialog_builds_the_link_and_its_qr_code_decodes_to_it() {
    let mut h = laptop(linked("#k_seat=9000"));
    h.run();
    h.get_by_label("Share with class").click();
    h.run();
    assert!(h.state().share_open());
    // Show only the seat's stiffness and the speed, lock the stiffness, reveal.
    h.get_by_label("Show none").click();
    h.run();
    h.get_by_label("Show Seat stiffness (k_seat)").click();
    h.run();
    h.get_by_label("Show Speed (speed_kmh)").click();
    h.run();
    h.get_by_label("Lock k_seat").click();
    h.run();
    h.get_by_label_contains("Predict, then reveal").click();
    h.run();
    let link = h.state().share_link();
    assert_eq!(
        link,
        "https://example.org/ridelab/#k_seat=9000&controls=speed_kmh,k_seat&lock=k_seat&reveal=1"
    );
    let qr = h.get_by_label("QR code of the class link");
    assert_eq!(
        qr.accesskit_node().description().as_deref(),
        Some(link.as_str())
    );
    let side = qr.rect().width();
    assert!(side >= 300.0, "QR code {side} points wide");
    assert!((qr.rect().height() - side).abs() < 1.0, "a square");
    // The code the dialog paints is the link's: its black rectangles on the white square, as
    // drawn in the last frame, rasterised and decoded.
    assert_eq!(decode_painted(&h, qr.rect()), link);
    let (n, modules) = qr_modules(&link).unwrap();
    assert_eq!(decode(n, &modules, 4), link);
    // "Copy link" in the dialog copies the class link's hash.
    h.state_mut().take_outbox();
    // (The dialog's button, below the top bar's.)
    let copy = h
        .get_all_by_label("Copy link")
        .max_by(|a, b| a.rect().min.y.total_cmp(&b.rect().min.y))
        .unwrap();
    assert!(copy.rect().min.y > 60.0, "the top bar's button");
    copy.click();
    h.run();
    assert!(
        h.state_mut()
            .take_outbox()
            .contains(&PlatformRequest::CopyToClipboard(
                "#k_seat=9000&controls=speed_kmh,k_seat&lock=k_seat&reveal=1".to_owned()
            ))
    );
    // Escape closes it; the page's own view is unchanged.
    h.key_press(egui::Key::Escape);
    h.run();
    assert!(!h.state().share_open());
    assert!(!h.state().controls_restricted());
    // The link, opened, is the class view.
    let app = linked(link.split_once('#').unwrap().1);
    assert_eq!(app.shown_controls(), Some(vec!["speed_kmh", "k_seat"]));
    assert!(app.control_locked(key("k_seat")) && app.reveal_mode());
}

#[test]
fn a_qr_code_decodes_at_every_size_and_a_too_long_link_is_refused() {
    for text in [
        "https://example.org/#speed_kmh=90",
        &format!("https://example.org/#{}", "k_seat=9000&".repeat(40)),
    ] {
        let (n, modules) = qr_modules(text).unwrap();
        assert_eq!(modules.len(), n * n);
        assert!(n >= 21 && (n - 17) % 4 == 0, "a QR version's size, got {n}");
        assert_eq!(decode(n, &modules, 3), text);
    }
    let long = format!("https://example.org/#{}", "x".repeat(3000));
    let e = qr_modules(&long).unwrap_err();
    assert!(e.contains("too long for a QR code"), "{e}");
}

#[test]
fn an_empty_controls_list_leaves_the_plots_alone() {
    let mut h = laptop(linked("#controls=&embed=1"));
    h.run();
    let app = h.state();
    assert_eq!(app.shown_controls(), Some(vec![]));
    assert!(!app.controls_open(), "an empty controls panel is drawn");
    assert!(app.regions().controls.is_none());
    assert!(app.regions().plots.is_some());
    assert!(h.query_by_label("speed_kmh slider").is_none());
    assert_eq!(app.address_hash(), "#controls=&embed=1");
}

#[test]
fn an_embedded_phone_can_open_its_controls_again() {
    let mut h = Harness::builder()
        .with_size(vec2(390.0, 844.0))
        .build_ui_state(
            |ui, app: &mut RideLabApp| app.ui(ui),
            linked("#embed=1&controls=k_seat"),
        );
    h.run();
    assert!(h.state().controls_open(), "the chosen controls are shown");
    h.get_by_label("k_seat slider");
    h.get_by_label("Close controls").click();
    h.run();
    assert!(!h.state().controls_open());
    assert!(h.query_by_label("More").is_none(), "the top bar is drawn");
    h.get_by_label("Controls").click();
    h.run();
    assert!(h.state().controls_open());
    h.get_by_label("k_seat slider");
}
