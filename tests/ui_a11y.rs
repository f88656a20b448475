//! Accessibility of the interface, driven headless with egui_kittest: every control in egui's
//! AccessKit output has a name, on every tab of a phone (sheet closed and open), a laptop and
//! presentation mode; sliders carry their value with its unit; runs, notices and refusals are
//! announced through the outbox when announcements are on (never otherwise).

#![cfg(not(target_arch = "wasm32"))]

use egui::accesskit::Role;
use egui::vec2;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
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

/// Roles a user operates: each must have a name.
fn is_control(role: Role) -> bool {
    matches!(
        role,
        Role::Button
            | Role::DefaultButton
            | Role::CheckBox
            | Role::RadioButton
            | Role::Switch
            | Role::ComboBox
            | Role::EditableComboBox
            | Role::Slider
            | Role::SpinButton
            | Role::TextInput
            | Role::MultilineTextInput
            | Role::SearchInput
            | Role::Tab
            | Role::Link
            | Role::MenuItem
            | Role::ListBoxOption
    )
}

/// Every control (role, bounds) in the harness's AccessKit tree without a name.
fn unnamed(h: &Harness<'_, RideLabApp>) -> Vec<String> {
    h.root()
        .children_recursive()
        .filter_map(|n| {
            let ak = n.accesskit_node();
            let named = ak.label().is_some_and(|l| !l.trim().is_empty());
            (is_control(ak.role()) && !named).then(|| {
                format!(
                    "{:?} at {:?} (value {:?})",
                    ak.role(),
                    ak.data().bounds(),
                    ak.value()
                )
            })
        })
        .collect()
}

/// The labels of the tab buttons at this width: full, medium or short titles.
fn click_tab(h: &mut Harness<'_, RideLabApp>, t: Tab, what: &str) {
    let title = [t.label(), t.medium_label(), t.short_label()]
        .into_iter()
        .find(|l| h.query_by_label(l).is_some())
        .unwrap_or_else(|| panic!("{what}: no tab {}", t.label()));
    h.get_by_label(title).click();
    // Some views compute over several frames (the tuning map) or animate: step, not settle.
    h.run_steps(4);
    assert_eq!(h.state().tab(), t, "{what}");
}

/// Walks every tab of `h` and collects the unnamed controls of each.
fn walk_tabs(h: &mut Harness<'_, RideLabApp>, what: &str, missing: &mut Vec<String>) {
    for t in Tab::ALL {
        click_tab(h, t, what);
        missing.extend(
            unnamed(h)
                .into_iter()
                .map(|m| format!("{what}, {}: {m}", t.label())),
        );
    }
}

#[test]
fn every_control_has_a_name_on_every_tab_and_layout() {
    let mut missing = Vec::new();
    // A laptop: the controls panel and the readout beside the plots.
    let mut h = harness_at(1280.0, 720.0, quiet());
    h.run();
    walk_tabs(&mut h, "laptop", &mut missing);
    // A phone: the plots first, then its controls sheet.
    let mut app = quiet();
    app.set_touch_screen(true);
    let mut h = harness_at(390.0, 844.0, app);
    h.run();
    walk_tabs(&mut h, "phone", &mut missing);
    click_tab(&mut h, Tab::TimeHistories, "phone");
    h.get_by_label("Controls").click();
    h.run();
    assert!(h.state().regions().controls.is_some(), "the sheet is open");
    missing.extend(unnamed(&h).into_iter().map(|m| format!("phone sheet: {m}")));
    // Presentation mode (its tabs are in a menu of its bar), then its editor.
    let mut h = harness_at(1280.0, 720.0, quiet());
    h.state_mut().apply_hash("#present=1");
    h.run();
    missing.extend(
        unnamed(&h)
            .into_iter()
            .map(|m| format!("presentation: {m}")),
    );
    h.get_by_label("Controls").click();
    h.run();
    missing.extend(
        unnamed(&h)
            .into_iter()
            .map(|m| format!("presentation editor: {m}")),
    );
    assert!(
        missing.is_empty(),
        "{} unnamed controls:\n{}",
        missing.len(),
        missing.join("\n")
    );
}

#[test]
fn the_check_finds_an_unnamed_control() {
    // The walk above would pass on an empty tree: here it must catch an icon-only button.
    let mut h = Harness::builder()
        .with_size(vec2(200.0, 100.0))
        // (kittest's own check would stop at the unnamed button first.)
        .with_accessibility_check(false)
        .build_ui(|ui| {
            ui.add(egui::Button::new(""));
            ui.button("named").clicked();
        });
    h.run();
    let found: Vec<_> = h
        .root()
        .children_recursive()
        .filter(|n| is_control(n.accesskit_node().role()))
        .map(|n| n.accesskit_node().label())
        .collect();
    assert_eq!(found.len(), 2, "{found:?}");
    assert!(found.contains(&None), "{found:?}");
}

#[test]
fn sliders_say_their_value_with_its_unit() {
    let mut h = harness_at(1280.0, 720.0, quiet());
    h.run();
    h.state_mut().set_value("k_seat", "9000").unwrap();
    h.run();
    let slider = h.get_by_label("k_seat slider");
    let ak = slider.accesskit_node();
    assert_eq!(ak.role(), Role::Slider);
    assert_eq!(ak.numeric_value(), Some(9000.0));
    assert_eq!(ak.value().as_deref(), Some("9000 N/m"));
    let speed = h.get_by_label("speed_kmh slider");
    assert_eq!(
        speed.accesskit_node().value().as_deref(),
        Some("60 km/h"),
        "the paper's speed"
    );
}

/// The live-region sentences in `out`.
fn announced(out: &[PlatformRequest]) -> Vec<&str> {
    out.iter()
        .filter_map(|r| match r {
            PlatformRequest::Announce(t) => Some(t.as_str()),
            _ => None,
        })
        .collect()
}

#[test]
fn each_run_and_each_notice_is_announced_once_announcements_are_on() {
    let mut app = quiet();
    app.handle_set("speed_kmh", "90").unwrap();
    assert!(
        announced(&app.take_outbox()).is_empty(),
        "off by default (the CLI-like uses and the other tests see no announcements)"
    );
    app.set_announcements(true);
    app.handle_set("speed_kmh", "72").unwrap();
    let out = app.take_outbox();
    let said = announced(&out);
    assert_eq!(said.len(), 1, "{said:?}");
    let s = app.summary().unwrap();
    // The sentence carries the run's own figures (rounded as written here).
    let seat_mm = 1000.0 * s.peaks.get("x_seat").unwrap().value;
    assert!(
        said[0].starts_with("Road 1, 72 km/h: seat peak "),
        "{}",
        said[0]
    );
    assert!(
        said[0].contains(&format!("{:.1} mm", seat_mm))
            || said[0].contains(&format!("{:.0} mm", seat_mm)),
        "{seat_mm} mm in {}",
        said[0]
    );
    assert!(said[0].contains("a_w "), "{}", said[0]);
    assert!(
        said[0].contains(s.seat_comfort.class.label()),
        "{}",
        said[0]
    );
    // A refusal is said too, naming the field.
    assert!(app.handle_set("speed_kmh", "fast").is_err());
    let out = app.take_outbox();
    let said = announced(&out);
    assert_eq!(said.len(), 1, "{said:?}");
    assert!(said[0].contains("speed_kmh"), "{}", said[0]);
    // A refused link entry reaches the live region as its notice does.
    app.apply_hash("#bogus_name=1");
    let out = app.take_outbox();
    let said = announced(&out).join(" ");
    assert!(
        app.notices().iter().any(|n| said.contains(n.as_str())),
        "{said:?} vs {:?}",
        app.notices()
    );
}

#[test]
fn the_tabs_form_a_tab_list_and_panels_have_headings() {
    let mut h = harness_at(1280.0, 720.0, quiet());
    h.run();
    let lists: Vec<_> = h
        .root()
        .children_recursive()
        .filter(|n| n.accesskit_node().role() == Role::TabList)
        .collect();
    assert_eq!(lists.len(), 1, "one tab list");
    let tabs: Vec<String> = lists[0]
        .children()
        .filter_map(|n| n.accesskit_node().label())
        .collect();
    assert_eq!(tabs.len(), Tab::ALL.len(), "{tabs:?}");
    for (name, t) in tabs.iter().zip(Tab::ALL) {
        assert!(
            [t.label(), t.medium_label(), t.short_label()].contains(&name.as_str()),
            "{name} is not tab {} (in order, inside the list)",
            t.label()
        );
    }
    let headings: Vec<String> = h
        .root()
        .children_recursive()
        .filter(|n| n.accesskit_node().role() == Role::Heading)
        .filter_map(|n| n.accesskit_node().label())
        .collect();
    assert!(
        headings.iter().any(|t| t.starts_with("RideLab"))
            && headings.iter().any(|t| t == "Run figures"),
        "{headings:?}"
    );
}

#[test]
fn plots_have_a_name_and_a_description_in_numbers() {
    let mut h = harness_at(1280.0, 720.0, quiet());
    h.run();
    let images: Vec<(String, String)> = h
        .root()
        .children_recursive()
        .filter(|n| n.accesskit_node().role() == Role::Image)
        .map(|n| {
            let ak = n.accesskit_node();
            (
                ak.label().unwrap_or_default(),
                ak.description().unwrap_or_default(),
            )
        })
        .collect();
    assert_eq!(images.len(), 5, "four panels and the road: {images:?}");
    let seat = images
        .iter()
        .find(|(name, _)| name.starts_with("Plot of seat vertical"))
        .expect("the seat's plot");
    let s = h.state().summary().unwrap();
    let p = s.peaks.get("x_seat").unwrap();
    // Its description gives the run's peak (mm) and time, as the engine found them.
    let mm = 1000.0 * p.value;
    assert!(
        seat.1.contains(&format!("{mm:.1} mm")) || seat.1.contains(&format!("{mm:.0} mm")),
        "{mm} in {}",
        seat.1
    );
    assert!(seat.1.contains(" s"), "{}", seat.1);
}

#[test]
fn question_mark_lists_the_shortcuts_and_escape_closes_the_list_and_the_phone_sheet() {
    let mut h = harness_at(1280.0, 720.0, quiet());
    h.run();
    assert!(!h.state().shortcuts_open());
    h.event(egui::Event::Text("?".into()));
    h.run();
    assert!(h.state().shortcuts_open());
    assert!(
        h.query_by_label("Page Down / Page Up").is_some(),
        "the list is shown"
    );
    h.key_press(egui::Key::Escape);
    h.run();
    assert!(!h.state().shortcuts_open());
    // Its button opens it too.
    h.get_by_label("Keyboard shortcuts").click();
    h.run();
    assert!(h.state().shortcuts_open());

    let mut app = quiet();
    app.set_touch_screen(true);
    let mut h = harness_at(390.0, 844.0, app);
    h.run();
    h.get_by_label("Controls").click();
    h.run();
    assert!(h.state().controls_open());
    h.key_press(egui::Key::Escape);
    h.run();
    assert!(!h.state().controls_open(), "Escape closes the sheet");
}

#[test]
fn reduced_motion_stops_what_moves_by_itself() {
    let mut app = quiet();
    assert!(
        app.animates_by_itself(),
        "the modes view oscillates by default"
    );
    app.set_reduced_motion(false);
    assert!(app.animates_by_itself());
    app.set_reduced_motion(true);
    assert!(!app.animates_by_itself());
}

/// The text of a table cell: the values of the labels in it.
fn cell_text(n: &egui_kittest::Node<'_>) -> String {
    n.children_recursive()
        .filter(|c| c.accesskit_node().role() == Role::Label)
        .filter_map(|c| c.accesskit_node().value())
        .collect::<Vec<_>>()
        .join(" ")
}

/// The rows of the table named `name`: each row's cells' texts, header row first.
fn table_rows(h: &Harness<'_, RideLabApp>, name: &str) -> Vec<Vec<(Role, String)>> {
    let table = h
        .root()
        .children_recursive()
        .find(|n| n.accesskit_node().role() == Role::Table)
        .expect("a table node");
    assert_eq!(table.accesskit_node().label().as_deref(), Some(name));
    table
        .children_recursive()
        .filter(|n| n.accesskit_node().role() == Role::Row)
        .map(|row| {
            row.children_recursive()
                .filter(|c| {
                    matches!(
                        c.accesskit_node().role(),
                        Role::Cell | Role::RowHeader | Role::ColumnHeader
                    )
                })
                .map(|c| (c.accesskit_node().role(), cell_text(&c)))
                .collect()
        })
        .collect()
}

/// Whether `text` is `want` to 3 significant digits (half a unit of the third digit).
fn close_to(text: &str, want: f64) -> bool {
    let Ok(got) = text.parse::<f64>() else {
        return false;
    };
    (got - want).abs() <= 0.005 * want.abs() + 1e-12
}

#[test]
fn the_data_table_gives_each_runs_figures_as_the_engine_found_them() {
    // The paper study on (the default): the five speeds and the run shown.
    let mut h = harness_at(1280.0, 720.0, RideLabApp::default());
    for _ in 0..40 {
        h.step();
        if h.state().study_progress() == Some((5, 5)) {
            break;
        }
    }
    h.run();
    assert_eq!(h.state().study_progress(), Some((5, 5)));
    assert!(!h.state().table_open());
    h.get_by_label("Data table").click();
    h.run();
    assert!(h.state().table_open(), "its button opens it");
    let rows = table_rows(&h, "Figures behind the plots");
    let header = &rows[0];
    assert_eq!(header.len(), 12, "{header:?}");
    assert!(header.iter().all(|(r, _)| *r == Role::ColumnHeader));
    assert!(header[1].1.contains("x_seat") && header[1].1.contains("[mm]"));
    assert!(header[5].1.contains("x_pitch") && header[5].1.contains("[deg]"));
    assert_eq!(
        rows.len(),
        6,
        "header and the five speeds (60 is the run shown)"
    );
    let studies = h.state().study_summaries();
    assert_eq!(studies.len(), 5);
    let deg = 180.0 / std::f64::consts::PI;
    for (v, s) in &studies {
        let s = s.as_ref().unwrap();
        let row = rows
            .iter()
            .find(|r| r[0].1.starts_with(&format!("{v} km/h")))
            .unwrap_or_else(|| panic!("no row for {v} km/h: {rows:?}"));
        assert_eq!(row[0].0, Role::RowHeader);
        assert!(row[1..].iter().all(|(r, _)| *r == Role::Cell));
        for (i, (col, scale)) in [
            ("x_seat", 1000.0),
            ("x_body", 1000.0),
            ("x_pitch", deg),
            ("x_roll", deg),
        ]
        .into_iter()
        .enumerate()
        {
            let p = s.peaks.get(col).unwrap();
            let (peak, time) = (&row[1 + 2 * i].1, &row[2 + 2 * i].1);
            assert!(
                close_to(peak, scale * p.value),
                "{v} km/h {col}: {peak} vs {}",
                scale * p.value
            );
            assert!(
                close_to(time, p.time),
                "{v} km/h {col} time: {time} vs {}",
                p.time
            );
        }
        let c = &s.seat_comfort;
        assert!(
            close_to(&row[9].1, c.aw_rms),
            "a_w {} vs {}",
            row[9].1,
            c.aw_rms
        );
        assert!(
            close_to(&row[10].1, c.vdv),
            "VDV {} vs {}",
            row[10].1,
            c.vdv
        );
        assert_eq!(row[11].1, c.class.label());
    }
    let shown = rows.iter().filter(|r| r[0].1.ends_with("(shown)")).count();
    assert_eq!(shown, 1, "the run shown is marked once");
    assert!(unnamed(&h).is_empty(), "{:?}", unnamed(&h));
    // Escape closes it; T opens it again, and the velocity view changes its columns.
    h.key_press(egui::Key::Escape);
    h.run();
    assert!(!h.state().table_open(), "Escape closes it");
    h.state_mut().set_view(ridelab::app::View::Velocity);
    // With a control focused, as a keyboard user always has one.
    h.get_by_label("speed_kmh slider").focus();
    h.run();
    h.key_press(egui::Key::T);
    h.run();
    assert!(h.state().table_open(), "T opens it, a slider focused");
    let rows = table_rows(&h, "Figures behind the plots");
    assert!(rows[0][1].1.contains("v_seat") && rows[0][1].1.contains("[mm/s]"));
    let s = h.state().summary().unwrap().clone();
    let row = rows.iter().find(|r| r[0].1 == "60 km/h (shown)").unwrap();
    assert!(close_to(
        &row[1].1,
        1000.0 * s.peaks.get("v_seat").unwrap().value
    ));
}

#[test]
fn the_one_key_shortcuts_can_be_turned_off() {
    let mut h = harness_at(1280.0, 720.0, quiet());
    h.run();
    h.get_by_label("Keyboard shortcuts").click();
    h.run();
    h.get_by_label("One-key shortcuts (? and T)").click();
    h.run();
    h.key_press(egui::Key::Escape);
    h.run();
    assert!(!h.state().shortcuts_open());
    h.event(egui::Event::Text("t".into()));
    h.event(egui::Event::Text("?".into()));
    h.run();
    assert!(
        !h.state().table_open() && !h.state().shortcuts_open(),
        "off"
    );
}

/// The (name, description) of every image node of `h`.
fn images(h: &Harness<'_, RideLabApp>) -> Vec<(String, String)> {
    h.root()
        .children_recursive()
        .filter(|n| n.accesskit_node().role() == Role::Image)
        .map(|n| {
            let ak = n.accesskit_node();
            (
                ak.label().unwrap_or_default(),
                ak.description().unwrap_or_default(),
            )
        })
        .collect()
}

/// The number right after `after` in `text`.
fn number_after(text: &str, after: &str) -> f64 {
    let rest = text
        .split_once(after)
        .unwrap_or_else(|| panic!("no {after:?} in {text}"))
        .1;
    let end = rest
        .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e'))
        .unwrap_or(rest.len());
    rest[..end]
        .parse()
        .unwrap_or_else(|_| panic!("no number after {after:?} in {text}"))
}

#[test]
fn the_other_tabs_plots_are_described_in_numbers() {
    use ridelab::analysis::frf::frequency_response;
    use ridelab::analysis::modes::Modes;
    use ridelab::model::assembly::Assembly;
    use ridelab::model::vehicle::Vehicle;
    let mut h = harness_at(1280.0, 900.0, quiet());
    h.run();
    // Frequency response: the seat's peak, found here by a plain scan of the engine's curve.
    click_tab(&mut h, Tab::FrequencyResponse, "laptop");
    let imgs = images(&h);
    let t = imgs
        .iter()
        .find(|(n, _)| n == "Plot of the transmissibility")
        .unwrap_or_else(|| panic!("{imgs:?}"));
    let fr = frequency_response(&Vehicle::paper(), 60.0, 0.1, 30.0, 400).unwrap();
    let (i, top) = fr
        .seat
        .iter()
        .enumerate()
        .fold((0, 0.0), |b, (i, &v)| if v > b.1 { (i, v) } else { b });
    assert!(
        close_to(
            &format!("{}", number_after(&t.1, "Seat |z_seat/z_road|: peak ")),
            top
        ),
        "{top} in {}",
        t.1
    );
    let f = number_after(
        &t.1,
        &format!(
            "|z_seat/z_road|: peak {} at ",
            number_after(&t.1, "Seat |z_seat/z_road|: peak ")
        ),
    );
    assert!(
        (f - fr.freq_hz[i]).abs() <= 0.005 * fr.freq_hz[i],
        "{} Hz in {}",
        fr.freq_hz[i],
        t.1
    );
    assert!(t.1.contains("natural frequencies marked at "), "{}", t.1);
    assert!(
        imgs.iter()
            .any(|(n, d)| n.starts_with("Plot of the seat's Wk-weighted")
                && d.contains(" m/s² per m at ")),
        "{imgs:?}"
    );
    // Modes: the eight, with their frequencies.
    click_tab(&mut h, Tab::Modes, "laptop");
    let imgs = images(&h);
    let m = imgs
        .iter()
        .find(|(n, _)| n == "Drawing of the mode shape")
        .unwrap_or_else(|| panic!("{imgs:?}"));
    let modes = Modes::of(&Assembly::new(&Vehicle::paper()));
    assert!(m.1.contains("The 8 modes: "), "{}", m.1);
    for (k, mode) in modes.modes.iter().enumerate() {
        let said = number_after(&m.1, &format!("{} {} ", k + 1, mode.label));
        assert!(
            close_to(&said.to_string(), mode.frequency_hz),
            "mode {}: {} Hz in {}",
            k + 1,
            mode.frequency_hz,
            m.1
        );
    }
    // The tuning map: its ranges and how far it is computed, as it fills.
    click_tab(&mut h, Tab::TuningMap, "laptop");
    // (A button the keyboard chooses cells of, named by its chosen cell.)
    let maps: Vec<(String, String)> = h
        .root()
        .children_recursive()
        .filter(|n| n.accesskit_node().role() == Role::Button)
        .map(|n| {
            let ak = n.accesskit_node();
            (
                ak.label().unwrap_or_default(),
                ak.description().unwrap_or_default(),
            )
        })
        .filter(|(n, _)| n.starts_with("Seat tuning map: k_seat "))
        .collect();
    let map = maps.first().unwrap_or_else(|| panic!("no map button"));
    assert!(map.1.contains("The arrow keys choose a cell"), "{}", map.1);
    assert!(
        map.1.contains(" over k_seat ") && map.1.contains(" cells"),
        "{}",
        map.1
    );
    assert!(
        map.1.contains("The seat now (the cross): k_seat 8000 N/m"),
        "{}",
        map.1
    );
}
