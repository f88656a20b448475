//! The egui interface, driven headless with egui_kittest: sliders and typed fields change
//! the run, refusals are visible and keep the old value, resets, pin/unpin, the hash codec
//! (round trip and garbage), the outbox and the JS handle.

#![cfg(not(target_arch = "wasm32"))]

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use proptest::prelude::*;
use ridelab::app::{PlatformRequest, RideLabApp, Settings, UI_MAX_STEPS, View};
use ridelab::model::vehicle::{PARAMETERS, Param, Vehicle};
use ridelab::pipeline::scenario::Scenario;
use ridelab::pipeline::study::summarize;
use ridelab::road::{RoadKind, RoadSpec, Side};

fn harness_with(app: RideLabApp) -> Harness<'static, RideLabApp> {
    Harness::builder()
        .with_size(egui::vec2(1800.0, 1400.0))
        .build_ui_state(|ui, app: &mut RideLabApp| app.ui(ui), app)
}

/// The app with the paper-study overlay (on by default, computed over several frames)
/// turned off, so that `Harness::run` settles.
fn quiet_app() -> RideLabApp {
    let mut app = RideLabApp::default();
    app.set_study_mode(false);
    app
}

fn harness() -> Harness<'static, RideLabApp> {
    harness_with(quiet_app())
}

fn peak_seat(app: &RideLabApp) -> f64 {
    app.summary()
        .expect("a run")
        .peaks
        .get("x_seat")
        .unwrap()
        .value
}

/// Types `text` into the field named `name` and presses Enter.
fn type_into(h: &mut Harness<'_, RideLabApp>, name: &str, text: &str) {
    h.get_by_label(name).focus();
    h.run();
    h.key_combination_modifiers(egui::Modifiers::COMMAND, &[egui::Key::A]);
    h.get_by_label(name).type_text(text);
    h.run();
    h.key_press(egui::Key::Enter);
    h.run();
}

#[test]
fn first_frame_shows_the_paper_run() {
    let mut h = harness();
    h.run();
    let app = h.state();
    assert!(app.summary().is_some());
    h.get_by_label_contains("RideLab — 8-DOF ride simulator");
    h.get_by_label("Seat tuning map");
    h.get_by_label_contains("a_w = ");
    h.get_by_label_contains("Paper's reading");
}

#[test]
fn moving_the_k_seat_slider_changes_the_run() {
    let mut h = harness();
    h.run();
    let before = peak_seat(h.state());
    h.get_by_label("k_seat slider").set_value_accesskit(30000.0);
    h.run();
    let app = h.state();
    assert!(
        (app.vehicle().k_seat - 30000.0).abs() < 1.0,
        "k_seat {}",
        app.vehicle().k_seat
    );
    let after = peak_seat(app);
    assert!(
        (after - before).abs() > 1e-6,
        "peak seat displacement {before} -> {after}"
    );
    // The run shown is the engine's run of the new settings.
    let expect = summarize(app.vehicle(), app.scenario()).unwrap();
    assert_eq!(
        app.handle_summary(),
        serde_json::to_string(&expect).unwrap()
    );
}

#[test]
fn typing_a_value_changes_the_run() {
    let mut h = harness();
    h.run();
    let before = peak_seat(h.state());
    type_into(&mut h, "k_seat", "12000");
    assert_eq!(h.state().vehicle().k_seat, 12000.0);
    assert!((peak_seat(h.state()) - before).abs() > 1e-6);
    assert!(h.state().field_error("k_seat").is_none());
}

#[test]
fn typing_a_negative_stiffness_is_refused_visibly() {
    let mut h = harness();
    h.run();
    let before = peak_seat(h.state());
    type_into(&mut h, "k_seat", "-5");
    let app = h.state();
    assert_eq!(app.vehicle().k_seat, 8000.0, "k_seat must be kept");
    assert_eq!(peak_seat(app), before);
    let msg = app.field_error("k_seat").expect("a refusal beside k_seat");
    assert!(msg.contains("k_seat"), "{msg}");
    // Visible on screen, naming the field.
    h.get_by_label_contains("k_seat: must be greater than 0");
}

#[test]
fn a_seat_behind_the_rear_axle_is_refused() {
    let mut h = harness();
    h.run();
    h.get_by_label("Geometry (where the seat sits)").click();
    h.run();
    type_into(&mut h, "seat_from_front", "2.6");
    assert_eq!(h.state().vehicle().seat_from_front, 1.0);
    h.get_by_label_contains("seat_from_front: the seat must sit between the axles");
}

#[test]
fn paper_defaults_restores_table_one() {
    let mut h = harness();
    h.run();
    h.get_by_label("k_seat slider").set_value_accesskit(20000.0);
    h.run();
    type_into(&mut h, "c_front", "3000");
    type_into(&mut h, "speed_kmh", "120");
    h.state_mut().set_value("road", "paper2").unwrap();
    h.run();
    assert_ne!(*h.state().vehicle(), Vehicle::paper());
    h.get_by_label("Paper defaults").click();
    h.run();
    let app = h.state();
    assert_eq!(*app.vehicle(), Vehicle::paper());
    assert_eq!(*app.scenario(), Scenario::default());
    assert_eq!(app.settings_string(), "");
}

#[test]
fn group_reset_restores_only_that_group() {
    let mut h = harness();
    h.run();
    h.state_mut().set_value("k_seat", "20000").unwrap();
    h.state_mut().set_value("k_front", "40000").unwrap();
    h.run();
    h.get_by_label("Reset seat").click();
    h.run();
    assert_eq!(h.state().vehicle().k_seat, 8000.0);
    assert_eq!(h.state().vehicle().k_front, 40000.0);
}

#[test]
fn pin_and_unpin_a_baseline() {
    let mut h = harness();
    h.run();
    assert!(h.query_by_label_contains("Δ").is_none());
    h.get_all_by_label("Pin as baseline")
        .next()
        .unwrap()
        .click();
    h.run();
    assert!(h.state().baseline_summary().is_some());
    h.state_mut().set_value("k_seat", "16000").unwrap();
    h.run();
    let app = h.state();
    let base = app
        .baseline_summary()
        .unwrap()
        .peaks
        .get("x_seat")
        .unwrap()
        .value;
    assert_ne!(base, peak_seat(app));
    // The readout shows the change in each figure, with a percentage.
    assert!(h.query_all_by_label_contains("Δ").count() > 10);
    h.get_by_label_contains("Baseline: paper defaults");
    h.get_all_by_label("Unpin baseline").next().unwrap().click();
    h.run();
    assert!(h.state().baseline_summary().is_none());
    assert!(h.query_by_label_contains("Δ").is_none());
}

#[test]
fn views_and_paper_study_overlay() {
    let mut h = harness();
    h.run();
    for v in View::ALL {
        h.get_by_label(v.label()).click();
        h.run();
        assert_eq!(h.state().view(), v);
    }
    h.get_by_label("Paper study: 60 … 180 km/h").click();
    // One run per frame: the five speeds arrive over a few frames.
    h.run_steps(8);
    assert_eq!(h.state().study_progress(), Some((5, 5)));
    let speeds: Vec<f64> = h
        .state()
        .study_summaries()
        .iter()
        .map(|(v, _)| *v)
        .collect();
    assert_eq!(speeds, vec![60.0, 90.0, 120.0, 150.0, 180.0]);
    for (v, s) in h.state().study_summaries() {
        let s = s.unwrap();
        assert_eq!(s.speed_kmh, v);
    }
}

#[test]
fn every_tab_opens() {
    let mut h = harness();
    h.run();
    for t in ridelab::app::Tab::ALL {
        h.get_by_label(t.label()).click();
        // Some views compute over several frames (the tuning map) or animate: step, not settle.
        h.run_steps(3);
        assert_eq!(h.state().tab(), t);
    }
}

#[test]
fn top_bar_requests() {
    let mut h = harness();
    h.run();
    h.state_mut().set_value("k_seat", "9000").unwrap();
    h.run();
    h.state_mut().take_outbox();
    h.get_by_label("Copy link").click();
    h.run();
    h.get_by_label("Download CSV").click();
    h.run();
    h.get_by_label("Download parameters").click();
    h.run();
    h.get_by_label("Open parameters…").click();
    h.run();
    let out = h.state_mut().take_outbox();
    assert_eq!(
        out[0],
        PlatformRequest::CopyToClipboard("#k_seat=9000".into())
    );
    match &out[1] {
        PlatformRequest::Download {
            filename,
            mime,
            contents,
        } => {
            assert_eq!(filename, "ridelab-paper1-60kmh.csv");
            assert_eq!(mime, "text/csv");
            assert!(contents.starts_with("t,x_seat,x_body"));
        }
        other => panic!("{other:?}"),
    }
    match &out[2] {
        PlatformRequest::Download { contents, .. } => {
            assert_eq!(Vehicle::from_json(contents).unwrap().k_seat, 9000.0)
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(out[3], PlatformRequest::OpenFile);
    assert_eq!(out.len(), 4);
}

#[test]
fn settings_changes_are_saved() {
    let mut app = RideLabApp::default();
    assert!(app.take_outbox().is_empty());
    app.handle_set("speed_kmh", "90").unwrap();
    let out = app.take_outbox();
    assert!(out.contains(&PlatformRequest::SaveSettings("speed_kmh=90".into())));
    assert!(out.contains(&PlatformRequest::SetHash("#speed_kmh=90".into())));
    assert!(app.take_outbox().is_empty());
    // A refusal saves nothing.
    assert!(app.handle_set("speed_kmh", "fast").is_err());
    assert!(app.take_outbox().is_empty());
    // Restoring brings the settings back.
    let back = RideLabApp::from_settings(Some("speed_kmh=90"));
    assert_eq!(back.scenario().speed_kmh, 90.0);
}

#[test]
fn bad_saved_settings_and_links_are_named_in_notices() {
    let app = RideLabApp::from_settings(Some("k_seat=abc&bogus=1&c_seat=700"));
    assert_eq!(app.vehicle().k_seat, 8000.0);
    assert_eq!(app.vehicle().c_seat, 700.0);
    let n = app.notices().join("\n");
    assert!(n.contains("k_seat") && n.contains("bogus"), "{n}");

    let mut h = harness();
    h.run();
    h.state_mut()
        .apply_hash("#k_seat=9000&speed_kmh=90&road=paper2&k_front=-3&nonsense");
    h.run();
    let app = h.state();
    assert_eq!(app.vehicle().k_seat, 9000.0);
    assert_eq!(app.vehicle().k_front, 30000.0);
    assert_eq!(app.scenario().speed_kmh, 90.0);
    assert_eq!(app.scenario().road.kind, RoadKind::Paper2);
    h.get_by_label_contains("Link: ignored k_front");
    h.get_by_label_contains("Link: ignored nonsense");
    // Dismiss them.
    h.get_all_by_label("Dismiss").next().unwrap().click();
    h.run();
    assert_eq!(h.state().notices().len(), 1);
}

/// A clock that advances 1 ms each time it is read, counting its reads.
fn ticking_clock() -> f64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static READS: AtomicU64 = AtomicU64::new(0);
    READS.fetch_add(1, Ordering::SeqCst) as f64
}

#[test]
fn restoring_with_a_clock_is_restoring_then_setting_it() {
    // The page restores with its clock in place (one run, timed); the result must be what
    // restoring and then setting the clock gave: the same settings, notices and run.
    for stored in [
        None,
        Some("speed_kmh=90"),
        Some("k_seat=abc&bogus=1&c_seat=700"),
        Some("lang=es&k_seat=9000&road=paper2"),
        Some("lang=xx&speed_kmh=-5"),
    ] {
        let mut before = RideLabApp::from_settings(stored);
        before.set_clock(ticking_clock);
        let now = RideLabApp::restore(stored, Some(ticking_clock));
        assert_eq!(
            now.settings_string(),
            before.settings_string(),
            "{stored:?}"
        );
        assert_eq!(now.notices(), before.notices(), "{stored:?}");
        assert_eq!(now.handle_summary(), before.handle_summary(), "{stored:?}");
        // The run was timed by the clock: two reads, 1 ms apart (reads interleave only
        // within this test, which holds the only reference to the clock).
        assert_eq!(now.last_run_ms(), 1.0, "{stored:?}");
    }
}

#[test]
fn empty_hash_keeps_restored_settings() {
    let mut app = RideLabApp::from_settings(Some("k_seat=9000"));
    app.apply_hash("");
    app.apply_hash("#");
    assert_eq!(app.vehicle().k_seat, 9000.0);
}

#[test]
fn handle_set_and_summary() {
    let mut app = RideLabApp::default();
    let expect = summarize(&Vehicle::paper(), &Scenario::default()).unwrap();
    assert_eq!(
        app.handle_summary(),
        serde_json::to_string(&expect).unwrap()
    );
    assert_eq!(app.handle_params(), Vehicle::paper().to_json());

    let e = app.handle_set("k_sat", "9000").unwrap_err();
    assert!(e.contains("k_sat"), "{e}");
    let e = app.handle_set("k_seat", "-5").unwrap_err();
    assert!(e.contains("k_seat"), "{e}");
    let e = app.handle_set("c_seat", "soft").unwrap_err();
    assert!(e.contains("c_seat"), "{e}");
    let e = app.handle_set("side", "up").unwrap_err();
    assert!(e.contains("side"), "{e}");
    let e = app.handle_set("dt", "1e-9").unwrap_err();
    assert!(e.contains("dt"), "{e}");
    assert_eq!(
        app.handle_summary(),
        serde_json::to_string(&expect).unwrap()
    );

    app.handle_set("k_seat", "9000").unwrap();
    app.handle_set("road", "bump").unwrap();
    app.handle_set("side", "left").unwrap();
    let v = Vehicle::paper().with(Param::KSeat, 9000.0);
    let sc = Scenario::new(
        RoadSpec {
            side: Side::Left,
            ..RoadSpec::new(RoadKind::Bump)
        },
        60.0,
    );
    let expect = summarize(&v, &sc).unwrap();
    assert_eq!(
        app.handle_summary(),
        serde_json::to_string(&expect).unwrap()
    );
    assert_eq!(app.settings_string(), "k_seat=9000&road=bump&side=left");
}

#[test]
fn handle_study_matches_the_report() {
    let app = RideLabApp::default();
    let json = app.handle_study(Some(2e-3)).unwrap();
    let expect = ridelab::pipeline::study::paper_study(&Vehicle::paper(), Some(2e-3)).unwrap();
    assert_eq!(json, serde_json::to_string(&expect).unwrap());
    assert!(app.handle_study(Some(-1.0)).unwrap_err().contains("dt"));
}

/// `studyAsync`'s parts: the study rebuilt from its text (as a web worker does), run by run,
/// and put together, is `study(dt)` byte for byte; with a vehicle off the paper's (so the text
/// must carry it) and tyres that leave the road, at a step and at the automatic step.
#[test]
fn the_study_by_parts_is_the_study() {
    use ridelab::app::study_request::{StudyRequest, workers_option};
    let mut app = RideLabApp::default();
    app.handle_set("k_seat", "12345.678").unwrap();
    app.handle_set("c_tire_rear", "321.5").unwrap();
    app.handle_set("tyre_contact", "liftoff").unwrap();
    for dt in [Some(2e-3), Some(0.1 / 37.0), None] {
        let whole = app.handle_study(dt).unwrap();
        let request = app.handle_study_request(dt).unwrap();
        let text = request.to_text();
        let rebuilt = StudyRequest::from_text(&text).unwrap();
        assert_eq!(rebuilt.dt.map(f64::to_bits), dt.map(f64::to_bits), "{text}");
        assert_eq!(rebuilt.settings.vehicle, *app.vehicle(), "{text}");
        // Backwards, as workers may finish in any order: the order is the index's.
        let mut runs: Vec<_> = (0..rebuilt.runs())
            .rev()
            .map(|i| (i, rebuilt.run_json(i)))
            .collect();
        runs.sort_by_key(|(i, _)| *i);
        let runs: Vec<_> = runs.into_iter().map(|(_, r)| r).collect();
        assert_eq!(runs.len(), 10);
        assert_eq!(request.report_json(&runs).unwrap(), whole, "dt {dt:?}");
        // Handed out longest first: every run once, in order of their steps.
        let order = request.longest_first();
        let mut sorted = order.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..10).collect::<Vec<_>>());
        let steps: Vec<u64> = ridelab::pipeline::study::paper_scenarios(dt)
            .iter()
            .map(|s| {
                ridelab::pipeline::prepared::Prepared::new(app.vehicle(), s, UI_MAX_STEPS)
                    .unwrap()
                    .plan
                    .steps
            })
            .collect();
        assert!(
            order.windows(2).all(|w| steps[w[0]] >= steps[w[1]]),
            "{order:?} {steps:?}"
        );
        assert!(steps[order[0]] > steps[order[9]], "{steps:?}");
        // A refused run is the study's error; a run missing is said, not filled in.
        let mut refused = runs.clone();
        refused[3] = Err("dt: the run was refused".to_owned());
        refused[7] = Err("other".to_owned());
        assert_eq!(
            request.report_json(&refused).unwrap_err(),
            "dt: the run was refused"
        );
        assert!(
            request
                .report_json(&runs[..9])
                .unwrap_err()
                .contains("9 of 10 runs")
        );
    }
    // Refused before any run, as study(dt) refuses.
    for dt in [-1.0, 2e-6, f64::NAN, 0.5] {
        assert_eq!(
            app.handle_study_request(Some(dt)).unwrap_err(),
            app.handle_study(Some(dt)).unwrap_err()
        );
    }
    assert!(
        StudyRequest::from_text("settings=k_seat%3D1")
            .unwrap_err()
            .to_string()
            .contains("study")
    );
    let bad = StudyRequest::from_text("study=1&settings=&dt=0.001&grid=3").unwrap_err();
    assert_eq!(bad.field, "grid");
    let bad = StudyRequest::from_text("study=1&settings=&dt=-3").unwrap_err();
    assert_eq!(bad.field, "dt");
    // A worker prepares a run when it makes it: a step too small for the page's budget is then
    // that run's refusal, the one study(dt) gives.
    let small = StudyRequest::from_text("study=1&settings=&dt=2e-6").unwrap();
    let whole = RideLabApp::default().handle_study(Some(2e-6)).unwrap_err();
    assert_eq!(small.run_json(0).unwrap_err(), whole);
    // The options: workers only, 1 to the most.
    let opt = |n: &str, v: &str| vec![(n.to_owned(), v.to_owned())];
    assert_eq!(workers_option(&[]).unwrap(), None);
    assert_eq!(workers_option(&opt("workers", "3")).unwrap(), Some(3));
    assert_eq!(
        workers_option(&opt("workers", "0")).unwrap_err().field,
        "workers"
    );
    let e = workers_option(&opt("grid", "8")).unwrap_err();
    assert_eq!(e.field, "grid");
    assert!(e.to_string().contains("known: workers"), "{e}");
}

#[test]
fn opened_files_are_checked() {
    let mut app = RideLabApp::default();
    app.file_opened("car.json", r#"{"k_seat": 9500, "c_seat": 650}"#);
    assert_eq!(app.vehicle().k_seat, 9500.0);
    app.file_opened("bad.json", r#"{"k_seat": -1}"#);
    assert_eq!(app.vehicle().k_seat, 9500.0);
    assert!(
        app.notices()
            .iter()
            .any(|n| n.contains("bad.json") && n.contains("k_seat"))
    );
    app.file_opened("typo.json", r#"{"k_seet": 1}"#);
    assert!(app.notices().iter().any(|n| n.contains("k_seet")));
    app.file_opened("road.csv", "x,z\n0,0\n10,0\n10.5,0.05\n11,0\n30,0\n");
    assert_eq!(app.scenario().road.kind, RoadKind::Measured);
    assert!(app.summary().is_some());
    app.file_opened("broken.csv", "x,z\n0,0\n0,1\n");
    assert!(
        app.notices()
            .iter()
            .any(|n| n.contains("broken.csv") && n.contains("csv line"))
    );
    assert_eq!(app.scenario().road.kind, RoadKind::Measured);
}

#[test]
fn long_runs_are_decimated_keeping_peaks() {
    use ridelab::app::decimate::{MAX_POINTS, min_max};
    let n = 100_000;
    let x: Vec<f64> = (0..n).map(|i| i as f64 * 1e-4).collect();
    let mut y: Vec<f64> = x.iter().map(|t| (40.0 * t).sin()).collect();
    y[31_337] = 7.0;
    y[77_001] = -9.0;
    let d = min_max(&x, &y, MAX_POINTS);
    assert!(d.len() <= MAX_POINTS);
    assert!(d.iter().any(|p| p[1] == 7.0) && d.iter().any(|p| p[1] == -9.0));
    assert!(d.windows(2).all(|w| w[0][0] <= w[1][0]));
}

// ---- hash codec ------------------------------------------------------------------------

fn road_value(kind: RoadKind, name: &str, u: f64, k: u64) -> String {
    match name {
        "side" => ["both", "left", "right"][(k % 3) as usize].to_owned(),
        "iso_class" => ["A", "B", "C", "D", "E", "F", "G", "H"][(k % 8) as usize].to_owned(),
        "coherence" => ["coherent", "independent"][(k % 2) as usize].to_owned(),
        "seed" => k.to_string(),
        "bump_height" if kind == RoadKind::Pothole => (0.2 * u).to_string(),
        "bump_height" | "bump2_height" => (0.4 * u - 0.2).to_string(),
        "amplitude" => (0.1 * u).to_string(),
        "bump_width" | "bump2_width" | "wavelength" => (0.01 + 3.0 * u).to_string(),
        "road_length" => (1.0 + 200.0 * u).to_string(),
        _ => (20.0 * u).to_string(),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// Random valid values for every name: settings_string → apply_hash on a fresh app
    /// gives the same settings.
    #[test]
    fn hash_round_trips_every_setting(
        us in proptest::collection::vec(0.0f64..1.0, 64),
        ks in proptest::collection::vec(any::<u64>(), 16),
        kind_i in 0usize..7,
        dt_auto in any::<bool>(),
        dur_auto in any::<bool>(),
    ) {
        let kind = RoadKind::ALL[kind_i];
        let mut s = Settings::default();
        // The seat at the front-left corner while the geometry changes, then placed inside it.
        s.set_text("seat_from_front", "0").unwrap();
        s.set_text("seat_from_left", "0").unwrap();
        for (i, p) in PARAMETERS.iter().enumerate() {
            let (lo, hi) = p.range;
            let v = lo + us[i] * (hi - lo);
            let v = match p.name {
                "seat_from_front" => us[i] * s.vehicle.wheelbase(),
                "seat_from_left" => us[i] * (s.vehicle.l_left + s.vehicle.l_right),
                _ => v,
            };
            prop_assert!(s.set_text(p.name, &v.to_string()).is_ok(), "{} = {}", p.name, v);
        }
        s.set_text("m_wheel_rr", &(20.0 + 60.0 * us[40]).to_string()).unwrap();
        s.set_text("road", kind.name()).unwrap();
        for (j, name) in RoadSpec::new(kind).settings().iter().enumerate() {
            let v = road_value(kind, name.name(), us[41 + j], ks[j]);
            prop_assert!(s.set_text(name.name(), &v).is_ok(), "{} = {}", name.name(), v);
        }
        s.set_text("speed_kmh", &(10.0 + 190.0 * us[50]).to_string()).unwrap();
        if !dt_auto { s.set_text("dt", &(1e-4 + 1e-3 * us[51]).to_string()).unwrap(); }
        if !dur_auto { s.set_text("duration", &(0.5 + 3.0 * us[52]).to_string()).unwrap(); }
        s.set_text("gamma", &(0.5 + 0.3 * us[53]).to_string()).unwrap();
        s.set_text("beta", &(0.25 + 0.1 * us[54]).to_string()).unwrap();

        let text = s.to_query();
        let mut fresh = Settings::default();
        let errors = fresh.apply_query(&text, UI_MAX_STEPS);
        if s.check_run(UI_MAX_STEPS).is_ok() {
            prop_assert!(errors.is_empty(), "{:?} from {}", errors, text);
            prop_assert_eq!(&fresh, &s, "{}", text);

            // Through the app's public boundary as well.
            let mut app = RideLabApp::default();
            app.apply_hash(&format!("#{text}"));
            prop_assert_eq!(app.settings(), &s);
            prop_assert_eq!(app.settings_string(), text);
        } else {
            // A link to a run the page refuses: entries are left out, each named, and what
            // is applied runs.
            prop_assert!(!errors.is_empty(), "{}", text);
            prop_assert!(fresh.check_run(UI_MAX_STEPS).is_ok(), "{}", text);
        }
    }

    /// Garbage never panics, and every setting that changes was validly named.
    #[test]
    fn garbage_hash_is_refused(raw in "\\PC{0,80}", pairs in proptest::collection::vec(("[a-z_0-9%]{0,12}", "[-+.eE0-9a-zA-Z%]{0,10}"), 0..6)) {
        let mut text = raw.clone();
        for (n, v) in &pairs {
            text.push('&');
            text.push_str(n);
            text.push('=');
            text.push_str(v);
        }
        let mut s = Settings::default();
        let _ = s.apply_query(&text, UI_MAX_STEPS);
        let decoded: String = text.split('&')
            .map(|e| ridelab::settings::query::decode(e).unwrap_or_default())
            .collect::<Vec<_>>()
            .join("&");
        for (key, value) in s.entries() {
            let (name, value) = (key.name(), value.text(key));
            let named = decoded.split('&').any(|e| {
                e.split_once('=').is_some_and(|(n, v)| n.trim() == name && (v == value || v.trim().parse::<f64>().ok() == value.parse::<f64>().ok()))
            });
            // A road chosen by the link brings its own defaults (not listed in entries).
            prop_assert!(named, "{name}={value} changed but not named in {text:?}");
        }
        let mut app = RideLabApp::default();
        app.apply_hash(&text);
        let _ = app.settings_string();
    }
}

#[test]
fn the_default_view_is_the_paper_study() {
    let app = RideLabApp::default();
    assert!(
        app.study_mode(),
        "the five paper speeds are overlaid by default"
    );
    let mut h = harness_with(app);
    h.run_steps(12);
    assert_eq!(h.state().study_progress(), Some((5, 5)));
    // The run shown (and summarised) is still the current scenario: paper1 at 60 km/h.
    let s = h.state().summary().expect("a run");
    assert_eq!((s.road.as_str(), s.speed_kmh), ("paper1", 60.0));
}
