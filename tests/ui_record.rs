//! The Record tab, driven headless with egui_kittest: an accelerometer record written here
//! (sines of known amplitude on t,x,y,z at 200 Hz) opens in the Record tab and its a_w figures
//! match A/√2·|W(f)| with W typed from ISO 2631-1 Annex A in `tests/common` (never the
//! engine's weighting); a broken record is named (file, line, column) and changes nothing;
//! files are routed by content (record, road profile, parameters); "Compare with the model"
//! draws the model's seat; the drop hint shows while a file hovers; `handle_assess_record`
//! (`window.ridelab.assessRecord`) prints what `ridelab comfort FILE --json` prints.

#![cfg(not(target_arch = "wasm32"))]

mod common;

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::process::Command;

use common::{iso_weighting, rel};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use ridelab::app::{FileKind, PlatformRequest, RideLabApp, Tab};
use ridelab::road::RoadKind;
use serde_json::Value;

/// Standard gravity (m/s²), on the record's z axis (a phone lying flat).
const G0: f64 = 9.80665;
/// Sine frequencies (Hz) on x, y, z.
const F: [f64; 3] = [1.5, 2.5, 4.0];
/// Sine amplitudes (m/s²) on x, y, z.
const AMP: [f64; 3] = [0.3, 0.2, 0.8];

/// `t,x,y,z` at `rate` Hz over `secs` s: a sine on each axis, gravity on z.
fn xyz_record(rate: f64, secs: f64) -> String {
    let mut s = String::from("t,x,y,z\n");
    let n = (rate * secs).round() as usize;
    for k in 0..=n {
        let t = k as f64 / rate;
        let a: [f64; 3] = std::array::from_fn(|i| AMP[i] * (2.0 * PI * F[i] * t).sin());
        writeln!(s, "{t},{},{},{}", a[0], a[1], G0 + a[2]).unwrap();
    }
    s
}

/// The expected a_w of axis i (z vertical: Wk; x, y horizontal: Wd): A/√2·|W(f)|.
fn expected_aw(i: usize) -> f64 {
    AMP[i] / 2f64.sqrt() * iso_weighting(F[i], i == 2)
}

fn harness() -> Harness<'static, RideLabApp> {
    let mut app = RideLabApp::default();
    app.set_study_mode(false);
    Harness::builder()
        .with_size(egui::vec2(1800.0, 1400.0))
        .build_ui_state(|ui, app: &mut RideLabApp| app.ui(ui), app)
}

/// The text of the one label containing `part`.
fn label_text(h: &Harness<'_, RideLabApp>, part: &str) -> String {
    let node = h.get_by_label_contains(part).accesskit_node();
    // AccessKit keeps a Label's text in its value, a button's in its label.
    node.value()
        .or_else(|| node.label())
        .expect("a text")
        .to_string()
}

/// The number shown after `prefix` in the one label containing it ("… a_w = 0.3536 m/s² …").
fn shown_number(h: &Harness<'_, RideLabApp>, prefix: &str) -> f64 {
    let text = label_text(h, prefix);
    let rest = &text[text.find(prefix).unwrap() + prefix.len()..];
    let num: String = rest
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || *c == '.' || *c == '-' || *c == 'e')
        .collect();
    num.parse()
        .unwrap_or_else(|e| panic!("'{num}' in '{text}': {e}"))
}

#[test]
fn an_opened_record_shows_its_iso_figures() {
    let mut h = harness();
    h.run();
    assert_eq!(h.state().tab(), Tab::TimeHistories);
    h.state_mut()
        .file_opened("ride.csv", &xyz_record(200.0, 20.0));
    h.run();
    assert_eq!(h.state().tab(), Tab::Record);
    assert_eq!(h.state().record_name(), Some("ride.csv"));
    // The per-axis headlines, with the axis roles and weightings.
    let z = shown_number(&h, "z (vertical, Wk): a_w =");
    let x = shown_number(&h, "x (fore-aft, Wd): a_w =");
    let y = shown_number(&h, "y (lateral, Wd): a_w =");
    for (i, shown) in [x, y, z].into_iter().enumerate() {
        let want = expected_aw(i);
        eprintln!("axis {i}: shown a_w {shown}, A/√2·|W(f)| {want}");
        assert!(rel(shown, want) < 0.02, "axis {i}: {shown} vs {want}");
    }
    // The totals: a_v = √Σ a_w², health with k = 1.4 on the horizontal axes.
    let av = shown_number(&h, "a_v =");
    let want_av = (0..3).map(|i| expected_aw(i).powi(2)).sum::<f64>().sqrt();
    assert!(rel(av, want_av) < 0.02, "a_v {av} vs {want_av}");
    let hv = shown_number(&h, "Health total value (k = 1.4, 1.4, 1):");
    let want_hv = (1.4f64 * expected_aw(0))
        .hypot(1.4 * expected_aw(1))
        .hypot(expected_aw(2));
    assert!(rel(hv, want_hv) < 0.02, "health {hv} vs {want_hv}");
    // Rate, duration, format; the three plots titled with the roles.
    // The readout's record block; the tab's line above the plots.
    for cell in [
        "t,x,y,z",
        "4001",
        "200 Hz",
        "20 s",
        "removed with the means",
    ] {
        h.get_by_label(cell);
    }
    let info = label_text(&h, "samples at");
    assert!(info.contains("4001 samples at 200 Hz · 20 s"), "{info}");
    for title in [
        "x — fore-aft (Wd) [m/s²]",
        "y — lateral (Wd) [m/s²]",
        "z — vertical (Wk) [m/s²]",
    ] {
        h.get_by_label(title);
    }
    // One legend above the three plots (none inside a plot): recorded, weighted, running
    // r.m.s.; each plot's title says its weighting.
    assert_eq!(h.get_all_by_label("1 s running r.m.s.").count(), 1);
    assert_eq!(h.get_all_by_label("recorded − mean").count(), 1);
    h.get_by_label("weighted (Wd on x, y; Wk on z)");
    // The readout of the run comes back on the other tabs.
    h.get_by_label("Time histories").click();
    h.run();
    assert!(h.query_by_label("Record readout").is_none());
    h.get_by_label("Readout");
}

#[test]
fn a_single_column_record_opens_too() {
    let mut s = String::from("time,a\n");
    for k in 0..=2000 {
        let t = k as f64 / 100.0;
        writeln!(s, "{t},{}", 0.5 * (2.0 * PI * 6.0 * t).sin()).unwrap();
    }
    let mut h = harness();
    h.state_mut().file_opened("one.csv", &s);
    h.run();
    let aw = shown_number(&h, "a (vertical, Wk): a_w =");
    let want = 0.5 / 2f64.sqrt() * iso_weighting(6.0, true);
    assert!(rel(aw, want) < 0.02, "{aw} vs {want}");
    h.get_by_label("a — vertical (Wk) [m/s²]");
}

#[test]
fn a_broken_record_is_named_and_changes_nothing() {
    let mut app = RideLabApp::default();
    app.file_opened("ride.csv", &xyz_record(200.0, 5.0));
    let before = app.record_report().cloned();
    let settings = app.settings().clone();
    // Line 5 (the header is line 1), column 3 (y) is not a number.
    let mut bad = xyz_record(200.0, 5.0);
    let mut lines: Vec<String> = bad.lines().map(str::to_owned).collect();
    lines[4] = "0.015,0.1,abc,9.8".to_owned();
    bad = lines.join("\n");
    let opens: [fn(&mut RideLabApp, &str, &str); 2] =
        [RideLabApp::file_opened, RideLabApp::record_opened];
    for open in opens {
        open(&mut app, "bad.csv", &bad);
        let n = app
            .notices()
            .iter()
            .find(|n| n.contains("bad.csv"))
            .cloned()
            .unwrap_or_default();
        assert!(
            n.contains("line 5") && n.contains("column 3") && n.contains("abc"),
            "{n}"
        );
        assert_eq!(app.record_name(), Some("ride.csv"));
        assert_eq!(app.record_report().cloned(), before);
        assert_eq!(app.settings(), &settings);
    }
    // A record too short for MTVV is refused as a whole, naming the file.
    app.record_opened("short.csv", "t,x,y,z\n0,0,0,9.8\n0.1,0,0,9.8\n");
    assert!(
        app.notices()
            .iter()
            .any(|n| n.contains("short.csv") && n.contains("too short")),
        "{:?}",
        app.notices()
    );
    assert_eq!(app.record_name(), Some("ride.csv"));
}

const PHYPHOX_HEADER: &str = "\"Time (s)\",\"Acceleration x (m/s^2)\",\"Acceleration y \
     (m/s^2)\",\"Acceleration z (m/s^2)\",\"Absolute acceleration (m/s^2)\"";

/// A phyphox "Raw Data.csv" (comma, decimal point) of the same sines.
fn phyphox_record() -> String {
    let mut s = format!("{PHYPHOX_HEADER}\n");
    for k in 0..=1000 {
        let t = k as f64 / 100.0;
        let a: [f64; 3] = std::array::from_fn(|i| AMP[i] * (2.0 * PI * F[i] * t).sin());
        let z = G0 + a[2];
        let abs = (a[0] * a[0] + a[1] * a[1] + z * z).sqrt();
        writeln!(s, "{t:.9E},{:.9E},{:.9E},{z:.9E},{abs:.9E}", a[0], a[1]).unwrap();
    }
    s
}

#[test]
fn files_are_routed_by_content() {
    let road = "x,z_left,z_right\n0,0,0\n10,0,0\n10.5,0.05,0.04\n11,0,0\n30,0,0\n";
    let cases = [
        ("road.csv", road, FileKind::RoadProfile),
        (
            "headerless.csv",
            "0,0\n10,0.01\n20,0\n",
            FileKind::RoadProfile,
        ),
        ("Raw Data.csv", &phyphox_record()[..], FileKind::Record),
        ("anything.txt", "t,x,y,z\n0,0,0,1\n", FileKind::Record),
        (
            "Accelerometer.csv",
            "time,seconds_elapsed,z,y,x\n1,0,0,0,0\n",
            FileKind::Record,
        ),
        ("x.csv", "Time (min),a\n0,0\n", FileKind::Record),
        ("car.json", "not json at all", FileKind::Parameters),
        (
            "params.txt",
            "\u{feff}  {\"k_seat\": 9000}",
            FileKind::Parameters,
        ),
    ];
    for (name, text, kind) in cases {
        assert_eq!(FileKind::of(name, text), kind, "{name}");
    }
    // The effects: each goes where it belongs and leaves the rest alone.
    let mut app = RideLabApp::default();
    app.file_opened("road.csv", road);
    assert_eq!(app.scenario().road.kind, RoadKind::Measured);
    assert!(app.record_name().is_none());
    assert_eq!(app.tab(), Tab::TimeHistories);
    app.file_opened("Raw Data.csv", &phyphox_record());
    assert_eq!(app.record_name(), Some("Raw Data.csv"));
    assert_eq!(app.tab(), Tab::Record);
    assert_eq!(app.scenario().road.kind, RoadKind::Measured);
    let aw_z = match app.record_report().unwrap() {
        ridelab::analysis::record::RecordReport::ThreeAxis(r) => r.axes.z.comfort.aw_rms,
        other => panic!("{other:?}"),
    };
    assert!(rel(aw_z, expected_aw(2)) < 0.02, "{aw_z}");
    app.file_opened("params.txt", r#"{"k_seat": 9000}"#);
    assert_eq!(app.vehicle().k_seat, 9000.0);
    assert_eq!(app.record_name(), Some("Raw Data.csv"));
    // A CSV with a time column but no accelerations is a record, refused as one.
    app.file_opened("sim.csv", "t,x_seat\n0,0\n1,0\n");
    assert!(
        app.notices()
            .iter()
            .any(|n| n.contains("sim.csv") && n.contains("as a record") && n.contains("line 1")),
        "{:?}",
        app.notices()
    );
}

#[test]
fn compare_with_the_model_draws_the_models_seat() {
    let mut h = harness();
    h.state_mut()
        .file_opened("ride.csv", &xyz_record(200.0, 10.0));
    h.run();
    assert!(h.query_by_label_contains("model a_seat").is_none());
    h.get_by_label_contains("Compare with the model (seat at 60 km/h, the current speed)")
        .click();
    h.run();
    assert!(h.state().record_compare());
    // The model's two curves in the vertical axis' legend (and only there).
    h.get_by_label("model a_seat at 60 km/h");
    h.get_by_label("model 1 s r.m.s. (Wk) at 60 km/h");
    // The readout compares: the model's a_w is the run's seat a_w.
    let aw_model = shown_number(&h, "Model seat (Wk) at 60 km/h, the current speed: a_w =");
    let aw_run = h.state().summary().unwrap().seat_comfort.aw_rms;
    assert!(rel(aw_model, aw_run) < 1e-3, "{aw_model} vs {aw_run}");
    // Another speed: the overlay follows the run.
    h.state_mut().set_value("speed_kmh", "90").unwrap();
    h.run();
    h.get_by_label("model a_seat at 90 km/h");
    assert!(h.query_by_label("model a_seat at 60 km/h").is_none());
    let aw_90 = shown_number(&h, "at 90 km/h, the current speed: a_w =");
    let run_90 = h.state().summary().unwrap().seat_comfort.aw_rms;
    assert!(rel(aw_90, run_90) < 1e-3, "{aw_90} vs {run_90}");
    // The shift is the user's; a non-finite one is ignored.
    h.state_mut().set_record_shift_s(2.5);
    h.state_mut().set_record_shift_s(f64::NAN);
    assert_eq!(h.state().record_shift_s(), 2.5);
    h.run();
    h.state_mut().set_record_compare(false);
    h.run();
    assert!(h.query_by_label_contains("model a_seat").is_none());
}

#[test]
fn the_record_buttons_ask_for_the_record_picker() {
    let mut h = harness();
    h.run();
    h.get_by_label("Open record…").click();
    h.run();
    assert_eq!(
        h.state_mut().take_outbox(),
        vec![PlatformRequest::OpenRecord]
    );
    // The empty Record tab explains and offers the same button.
    h.get_by_label("Record").click();
    h.run();
    h.get_by_label_contains("No record open");
    let buttons = h.get_all_by_label("Open record…").count();
    assert_eq!(buttons, 2);
}

#[test]
fn a_hovering_file_shows_the_drop_hint() {
    let mut h = harness();
    h.run();
    assert!(h.query_by_label("Drop the file to open it").is_none());
    h.input_mut().hovered_files.push(egui::HoveredFile {
        mime: "text/csv".into(),
        ..Default::default()
    });
    // egui repaints while a file hovers: step, not settle.
    h.run_steps(2);
    h.get_by_label("Drop the file to open it");
    h.input_mut().hovered_files.clear();
    h.run();
    assert!(h.query_by_label("Drop the file to open it").is_none());
}

/// Runs `ridelab comfort PATH --json`.
fn cli_json(path: &std::path::Path) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_ridelab"))
        .args(["comfort", path.to_str().unwrap(), "--json"])
        .output()
        .expect("the binary runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

#[test]
fn assess_record_handle_prints_what_the_cli_prints() {
    let dir = std::env::temp_dir().join(format!("ridelab-ui-record-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text) in [
        ("ride.csv", xyz_record(200.0, 8.0)),
        ("Raw Data.csv", phyphox_record()),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, &text).unwrap();
        let cli = cli_json(&path);
        let handle = RideLabApp::handle_assess_record(&text).unwrap();
        assert_eq!(handle.trim_end(), cli.trim_end(), "{name}");
        let v: Value = serde_json::from_str(&handle).unwrap();
        let aw = v["axes"]["z"]["aw_rms"].as_f64().unwrap();
        assert!(rel(aw, expected_aw(2)) < 0.02, "{name}: {aw}");
    }
    std::fs::remove_dir_all(&dir).ok();
    // Bad input: the message names the line and the column.
    let e = RideLabApp::handle_assess_record("t,x,y,z\n0,0,0,9.8\n0.01,0,x,9.8\n").unwrap_err();
    assert!(e.contains("line 3") && e.contains("column 3"), "{e}");
    // recordSummary: null, then the record shown.
    let mut app = RideLabApp::default();
    assert_eq!(app.handle_record_summary(), "null");
    let text = xyz_record(200.0, 8.0);
    app.file_opened("ride.csv", &text);
    let s: Value = serde_json::from_str(&app.handle_record_summary()).unwrap();
    assert_eq!(s["name"], "ride.csv");
    assert_eq!(s["shown"], true);
    let assessed: Value =
        serde_json::from_str(&RideLabApp::handle_assess_record(&text).unwrap()).unwrap();
    assert_eq!(s["report"], assessed);
}
