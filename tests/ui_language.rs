//! The page's languages, driven headless with egui_kittest: `lang=de` in a link asks the
//! platform for `lang/de.json`, the table's texts then appear on screen (read from the table
//! file itself, not from the app), numbers take the decimal comma, the typed comma is read,
//! the language is kept with the settings and in links, a bad code or a failed fetch is a
//! notice and the page stays English.

#![cfg(not(target_arch = "wasm32"))]

use std::collections::BTreeMap;

use egui::vec2;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use ridelab::app::i18n::Lang;
use ridelab::app::{PlatformRequest, RideLabApp, Tab};

fn table_text(code: &str) -> String {
    let path = format!("{}/assets/lang/{code}.json", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn table(code: &str) -> BTreeMap<String, String> {
    serde_json::from_str(&table_text(code)).unwrap()
}

fn quiet() -> RideLabApp {
    let mut app = RideLabApp::default();
    app.set_study_mode(false);
    app
}

fn harness(app: RideLabApp) -> Harness<'static, RideLabApp> {
    Harness::builder()
        .with_size(vec2(1280.0, 720.0))
        .build_ui_state(|ui, app: &mut RideLabApp| app.ui(ui), app)
}

/// The language tables the app asked the platform for: (code, url).
fn loads(app: &mut RideLabApp) -> Vec<(String, String)> {
    app.take_outbox()
        .into_iter()
        .filter_map(|r| match r {
            PlatformRequest::LoadLanguage { code, url } => Some((code, url)),
            _ => None,
        })
        .collect()
}

#[test]
fn a_link_chooses_german_and_the_page_speaks_it_with_a_decimal_comma() {
    let de = table("de");
    let mut app = quiet();
    app.apply_hash("#speed_kmh=72.5&present=1&lang=de");
    assert_eq!(app.language(), Lang::De);
    assert_eq!(
        loads(&mut app),
        vec![("de".to_owned(), "lang/de.json".to_owned())]
    );
    app.language_loaded("de", Ok(&table_text("de")));
    let mut h = harness(app);
    h.run();
    // The presentation bar's buttons, in the table's words.
    let exit = &de["Exit presentation"];
    assert_ne!(exit, "Exit presentation");
    assert!(h.query_by_label(exit).is_some(), "no button {exit:?}");
    assert!(h.query_by_label("Exit presentation").is_none());
    // The speed, with a comma.
    let shown = |text: &str| {
        h.root()
            .children_recursive()
            .any(|n| n.accesskit_node().value().as_deref() == Some(text))
    };
    assert!(shown("72,5 km/h"));
    assert!(!shown("72.5 km/h"));
    // Kept with the settings and in the link; the model's text keeps the point.
    let saved = h.state().saved_string();
    assert!(
        saved.contains("speed_kmh=72.5") && saved.contains("lang=de"),
        "{saved}"
    );
    assert!(h.state().address_hash().contains("lang=de"));
    // The next visit (saved settings, no hash) speaks German again.
    let mut next = RideLabApp::from_settings(Some(&saved));
    assert_eq!(next.language(), Lang::De);
    assert!(next.notices().is_empty(), "{:?}", next.notices());
    assert_eq!(loads(&mut next).len(), 0, "the table is already there");
}

#[test]
fn a_typed_comma_is_read_in_a_language_that_writes_one() {
    let mut app = quiet();
    app.apply_hash("#lang=fr");
    app.language_loaded("fr", Ok(&table_text("fr")));
    let mut h = harness(app);
    h.run();
    // The typed field of the seat's mass (named by its setting name in every language; its
    // words in French are on screen).
    assert!(
        h.query_by_label(&table("fr")["Seat and passenger mass"])
            .is_some()
    );
    let words = "m_seat";
    let is_field =
        |n: &egui_kittest::Node<'_>| n.accesskit_node().role() == egui::accesskit::Role::TextInput;
    fn field<'h>(
        h: &'h Harness<'static, RideLabApp>,
        words: &'h str,
        is_field: impl Fn(&egui_kittest::Node<'_>) -> bool,
    ) -> egui_kittest::Node<'h> {
        h.get_all_by_label(words)
            .find(|n| is_field(n))
            .unwrap_or_else(|| panic!("no field named {words:?}"))
    }
    field(&h, words, is_field).focus();
    h.run();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    field(&h, words, is_field).type_text("82,5");
    h.key_press(egui::Key::Enter);
    h.run();
    assert_eq!(h.state().vehicle().m_seat, 82.5);
}

#[test]
fn a_bad_code_and_a_failed_fetch_leave_the_page_in_english() {
    let mut app = quiet();
    app.apply_hash("#lang=xx");
    assert_eq!(app.language(), Lang::En);
    assert!(
        app.notices().iter().any(|n| n.contains("lang=xx")),
        "{:?}",
        app.notices()
    );
    app.apply_hash("#lang=es");
    app.language_loaded("es", Err("lang/es.json: HTTP 404".to_owned()));
    assert!(
        app.notices().iter().any(|n| n.contains("HTTP 404")),
        "{:?}",
        app.notices()
    );
    let mut h = harness(app);
    h.run();
    assert!(h.query_by_label("Copy link").is_some());
}

#[test]
fn the_browser_language_counts_only_on_a_first_visit() {
    let mut app = quiet();
    app.set_browser_language("tr-TR");
    assert_eq!(app.language(), Lang::Tr);
    assert!(!app.language_chosen());
    assert!(!app.saved_string().contains("lang="));
    let mut chosen = RideLabApp::from_settings(Some("lang=es"));
    chosen.set_browser_language("tr-TR");
    assert_eq!(chosen.language(), Lang::Es);
}

/// The leaf nodes with a text (labels, buttons, …) that the screen shows at least partly:
/// (text, rectangle).
fn texts_on_screen(h: &Harness<'_, RideLabApp>, screen: egui::Rect) -> Vec<(String, egui::Rect)> {
    h.root()
        .children_recursive()
        .filter(|n| n.children().next().is_none())
        .filter(|n| {
            use egui::accesskit::Role;
            matches!(
                n.accesskit_node().role(),
                Role::Label
                    | Role::Button
                    | Role::CheckBox
                    | Role::RadioButton
                    | Role::Tab
                    | Role::Link
            )
        })
        .filter_map(|n| {
            let label = n.accesskit_node().label()?;
            let r = n.rect();
            (!label.trim().is_empty()
                && r.width() > 0.5
                && r.height() > 0.5
                && r.intersects(screen))
            .then_some((label, r))
        })
        .collect()
}

#[test]
fn each_language_s_first_screen_has_no_text_cut_off_at_the_edge_nor_overlapping() {
    for code in ["en", "tr", "de", "es", "fr"] {
        for (size, w, hgt) in [("phone", 390.0, 844.0), ("laptop", 1280.0, 720.0)] {
            let mut app = quiet();
            app.apply_hash(&format!("#lang={code}"));
            if code != "en" {
                app.language_loaded(code, Ok(&table_text(code)));
            }
            let mut h = Harness::builder()
                .with_size(vec2(w, hgt))
                .build_ui_state(|ui, app: &mut RideLabApp| app.ui(ui), app);
            h.run();
            let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, vec2(w, hgt));
            let texts = texts_on_screen(&h, screen);
            assert!(
                texts.len() > 10,
                "{code} {size}: only {} texts",
                texts.len()
            );
            let cut: Vec<_> = texts
                .iter()
                .filter(|(_, r)| r.max.x > screen.max.x + 0.5 || r.min.x < -0.5)
                .collect();
            assert!(
                cut.is_empty(),
                "{code} at {size} size: cut at the edge: {cut:?}"
            );
            let mut overlaps = Vec::new();
            for (i, (a, ra)) in texts.iter().enumerate() {
                for (b, rb) in &texts[i + 1..] {
                    let o = ra.intersect(*rb);
                    if o.width() > 1.0 && o.height() > 1.0 {
                        overlaps.push((a.clone(), b.clone()));
                    }
                }
            }
            assert!(
                overlaps.is_empty(),
                "{code} at {size} size: overlapping texts: {overlaps:?}"
            );
        }
    }
}

#[test]
fn the_engine_s_reasons_are_said_in_the_page_s_language_with_its_decimal_mark() {
    // A link the engine refuses, in German: the notice is the table's sentence around the
    // table's reason, the number in it with a comma (the engine's English has "-5.0").
    let de = table("de");
    let mut app = quiet();
    app.apply_hash("#lang=de");
    app.language_loaded("de", Ok(&table_text("de")));
    app.apply_hash("#lang=de&k_seat=-5");
    let reason = de["must be greater than 0 (got {x})"].replace("{x}", "-5,0");
    let expected = de["Link: ignored {entry}"].replace("{entry}", &format!("k_seat: {reason}"));
    assert_ne!(reason, "must be greater than 0 (got -5,0)");
    assert!(
        app.notices().iter().any(|n| n == &expected),
        "{expected:?} not in {:?}",
        app.notices()
    );
    // A reason inside a reason (a fixed step too coarse for the road): both in German.
    app.apply_hash("#lang=de&road=bump&bump_width=0.1&bump_height=0.01&speed_kmh=180&dt=0.01");
    let bump = &de["the road's narrowest bump"];
    let outer = de["{dt} s steps over {describe} in {steps} steps, so the run can miss it entirely; use dt ≤ {largest_dt} s ({STEPS_PER_PERIOD} steps over it) or dt=auto"]
        .split('{')
        .next()
        .unwrap_or_default()
        .to_owned();
    let refused = app.notices().join("\n");
    assert!(refused.contains(bump.as_str()), "{bump:?} not in {refused}");
    assert!(
        refused.contains("0,01") && !refused.contains("0.01 s"),
        "{refused}"
    );
    assert!(
        outer.is_empty() || refused.contains(outer.trim()),
        "{outer:?} not in {refused}"
    );
    // English is the engine's own text (the language is the thread's: back to English).
    ridelab::app::i18n::set_current(Lang::En);
    let mut en = quiet();
    en.apply_hash("#k_seat=-5");
    assert!(
        en.notices()
            .iter()
            .any(|n| n == "Link: ignored k_seat: must be greater than 0 (got -5.0)"),
        "{:?}",
        en.notices()
    );
}

#[test]
fn a_first_visit_link_s_notices_are_said_again_once_its_language_arrives() {
    // The table is fetched after the link is read: its refusal is said again in German.
    let de = table("de");
    let mut app = quiet();
    app.apply_hash("#lang=de&k_seat=-5");
    assert_eq!(app.notices().len(), 1, "{:?}", app.notices());
    app.language_loaded("de", Ok(&table_text("de")));
    let reason = de["must be greater than 0 (got {x})"].replace("{x}", "-5,0");
    let expected = de["Link: ignored {entry}"].replace("{entry}", &format!("k_seat: {reason}"));
    assert_eq!(app.notices(), [expected]);
    // The link's settings are the same, and the address keeps the language.
    assert_eq!(app.vehicle().k_seat, 8000.0);
    assert!(app.address_hash().contains("lang=de"));
    ridelab::app::i18n::set_current(Lang::En);
}

#[test]
fn the_readout_names_the_modes_in_the_page_s_language() {
    let de = table("de");
    let mut app = quiet();
    app.apply_hash("#lang=de");
    app.language_loaded("de", Ok(&table_text("de")));
    let mut h = Harness::builder()
        .with_size(vec2(1920.0, 1400.0))
        .build_ui_state(|ui, app: &mut RideLabApp| app.ui(ui), app);
    h.run();
    let bounce = &de["body bounce"];
    assert_ne!(bounce, "body bounce");
    assert!(
        h.query_by_label_contains(&format!(" Hz {bounce}"))
            .is_some(),
        "no mode line naming {bounce:?}"
    );
    assert!(h.query_by_label_contains(" Hz body bounce").is_none());
    ridelab::app::i18n::set_current(Lang::En);
}

#[test]
fn a_phone_has_its_tabs_on_one_row_in_every_language() {
    for code in ["en", "de", "es", "fr", "tr"] {
        let mut app = quiet();
        app.apply_hash(&format!("#lang={code}"));
        if code != "en" {
            app.language_loaded(code, Ok(&table_text(code)));
        }
        let mut h = Harness::builder()
            .with_size(vec2(390.0, 844.0))
            .build_ui_state(|ui, app: &mut RideLabApp| app.ui(ui), app);
        h.run();
        let rects: Vec<_> = Tab::ALL
            .iter()
            .map(|t| h.get_by_label(t.short_label()).rect())
            .collect();
        let top = rects[0].min.y;
        for (t, r) in Tab::ALL.iter().zip(&rects) {
            assert!(
                (r.min.y - top).abs() < 1.0 && r.max.x <= 390.0,
                "{code}: tab {} at {r:?}, the first at y = {top}",
                t.short_label()
            );
            // Still a comfortable target for a finger (WCAG 2.5.8: 24 × 24 CSS px).
            assert!(r.width() >= 24.0 && r.height() >= 24.0, "{code}: {r:?}");
        }
        ridelab::app::i18n::set_current(Lang::En);
    }
}
