//! "Seat on this floor" in the Record tab, driven headless with egui_kittest: a standard input
//! (chosen without a file) or an opened record's vertical axis drives the page's seat; moving
//! the k_seat slider changes the readout's SEAT, a_w, VDV and travel, which match the engine's
//! `seat::` results computed here from the same inputs through its public API (the physics is
//! tested in tests/seat.rs; these test the wiring); a seat record of the same ride adds the
//! identification, whose "Use these values" sets k_seat and c_seat; a pair without relation
//! is refused as a notice with the engine's reason; the map on the floor fills and its best
//! cell is the engine's. `handle_seat_on_floor` (`window.ridelab.seatOnFloor`) prints what
//! `ridelab seat --floor … [--seat …] --json` prints.

#![cfg(not(target_arch = "wasm32"))]

mod common;

use std::process::Command;

use common::rel;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use ridelab::analysis::record::RecordOptions;
use ridelab::analysis::tune::TuneSettings;
use ridelab::app::{RideLabApp, Tab};
use ridelab::model::vehicle::Vehicle;
use ridelab::seat::report::history;
use ridelab::seat::tune::{Domain, FloorMetric, FloorTuneJob, sequential, tune_on_floor};
use ridelab::seat::{Floor, InputClass, RecordText, SeatColumn, SeatReport, seat_on_floor};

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
    node.value()
        .or_else(|| node.label())
        .expect("a text")
        .to_string()
}

/// The number shown after `prefix` in the one label containing it.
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

/// The readout's figures: SEAT %, seat a_w, seat VDV, floor a_w, travel (mm), end-stop hits.
fn shown_figures(h: &Harness<'_, RideLabApp>) -> [f64; 6] {
    [
        shown_number(h, "Predicted SEAT:"),
        shown_number(h, "Seat a_w:"),
        shown_number(h, "Seat VDV:"),
        shown_number(h, "Floor a_w:"),
        shown_number(h, "Largest seat travel:"),
        shown_number(h, "End-stop hits:"),
    ]
}

/// The same figures from the engine's report.
fn report_figures(r: &SeatReport) -> [f64; 6] {
    [
        r.seat_percent,
        r.seat.aw_rms,
        r.seat.vdv,
        r.floor.aw_rms,
        r.travel_max_m * 1000.0,
        r.end_stop_hits as f64,
    ]
}

/// Shown (4 significant figures) against the engine's.
fn assert_figures(h: &Harness<'_, RideLabApp>, want: &SeatReport, what: &str) {
    let shown = shown_figures(h);
    let want = report_figures(want);
    for (i, (s, w)) in shown.iter().zip(want).enumerate() {
        assert!(
            rel(*s, w) < 1e-3 || (*s - w).abs() < 1e-9,
            "{what}: figure {i}: shown {s}, engine {w}"
        );
    }
}

/// The engine's report for the paper's vehicle with `k_seat` on `floor`.
fn engine_report(k_seat: f64, floor: &Floor) -> SeatReport {
    let mut v = Vehicle::paper();
    v.k_seat = k_seat;
    SeatReport::predict(&SeatColumn::of(&v), floor).unwrap()
}

/// A standard input's floor as the page makes it.
fn standard_floor(name: &str, duration: f64, rate: f64, seed: u64) -> Floor {
    let x = InputClass::from_name("input", name)
        .unwrap()
        .generate(duration, rate, seed)
        .unwrap();
    Floor::from_samples(&x, 1.0 / rate, "input").unwrap()
}

fn open_section(h: &mut Harness<'_, RideLabApp>) {
    h.get_by_label("Record").click();
    h.run();
    assert_eq!(h.state().tab(), Tab::Record);
    h.get_by_label("Seat on this floor").click();
    h.run();
    assert!(h.state().seat_floor_shown());
    h.get_by_label("Seat on the floor");
}

#[test]
fn a_standard_input_drives_the_seat_and_the_slider_moves_the_figures() {
    let mut h = harness();
    h.run();
    open_section(&mut h);
    // EM1, 120 s at 200 Hz, seed 1 (ridelab seat --input's defaults), without a file.
    let floor = standard_floor("EM1", 120.0, 200.0, 1);
    h.get_by_label_contains("Floor: EM1, 120 s at 200 Hz, seed 1");
    let before = shown_figures(&h);
    assert_figures(&h, &engine_report(8000.0, &floor), "EM1, k_seat 8000");
    // The same slider as the model's: the figures follow it.
    h.get_by_label("k_seat slider").set_value_accesskit(20000.0);
    h.run();
    assert_eq!(h.state().vehicle().k_seat, 20000.0);
    let after = shown_figures(&h);
    assert!(
        after[0] > before[0] && after[1] != before[1] && after[4] < before[4],
        "a stiffer seat transmits more of EM1 and travels less: {before:?} → {after:?}"
    );
    assert_figures(&h, &engine_report(20000.0, &floor), "EM1, k_seat 20000");
    // Another class: the combo box names it; a shorter record through the duration field.
    h.get_by_label("class:").click();
    h.run();
    h.get_by_label("AG2").click_accesskit();
    h.run();
    h.get_by_label("duration:").set_value_accesskit(30.0);
    h.run();
    h.get_by_label_contains("Floor: AG2, 30 s at 200 Hz, seed 1");
    let ag2 = standard_floor("AG2", 30.0, 200.0, 1);
    assert_figures(&h, &engine_report(20000.0, &ag2), "AG2 30 s, k_seat 20000");
    // The plot of the seat over the floor is named for screen readers.
    h.get_by_label("Plot of the predicted seat acceleration over the floor's");
    // A rate the class cannot have is the engine's refusal, not a clamp.
    h.get_by_label("rate:").set_value_accesskit(20.0);
    h.run();
    let refused = label_text(&h, "No prediction on this floor");
    assert!(
        refused.contains("20 Hz") && refused.contains("must be above"),
        "{refused}"
    );
}

/// `t,a` CSV of (t, a) rows.
fn csv(rows: impl Iterator<Item = (f64, f64)>) -> String {
    let mut s = String::from("t,a\n");
    for (t, a) in rows {
        s.push_str(&format!("{t},{a}\n"));
    }
    s
}

/// A floor record (EM8 at 100 Hz, 120 s) and the seat pan of a seat with k_seat `k` on it.
fn pair(k: f64) -> (String, String) {
    let rate = 100.0;
    let floor_text = InputClass::from_name("input", "EM8")
        .unwrap()
        .csv(120.0, rate, 7)
        .unwrap();
    let floor = Floor::from_text(&floor_text, None, &RecordOptions::default()).unwrap();
    let mut v = Vehicle::paper();
    v.k_seat = k;
    let rows = history(&SeatColumn::of(&v), &floor).unwrap();
    let seat_text = csv(rows.iter().map(|r| (r[0], r[2])));
    (floor_text, seat_text)
}

#[test]
fn a_record_and_its_seat_record_identify_the_seat_and_use_these_values_sets_it() {
    let k_true = 12_000.0;
    let (floor_text, seat_text) = pair(k_true);
    let mut h = harness();
    h.run();
    // The seat record needs its floor first.
    h.state_mut().seat_record_opened("seat.csv", &seat_text);
    h.run();
    assert!(
        h.state()
            .notices()
            .iter()
            .any(|n| n.contains("seat.csv") && n.contains("open the floor record")),
        "{:?}",
        h.state().notices()
    );
    h.state_mut().file_opened("floor.csv", &floor_text);
    h.run();
    h.get_by_label("Seat on this floor").click();
    h.run();
    h.get_by_label_contains("Floor: the record floor.csv");
    let floor =
        Floor::from_text(&floor_text, Some("floor.csv"), &RecordOptions::default()).unwrap();
    assert_figures(&h, &engine_report(8000.0, &floor), "floor.csv, k_seat 8000");
    h.get_by_label("Open seat record…");
    h.state_mut().seat_record_opened("seat.csv", &seat_text);
    h.run();
    // The engine's identification from the same pair.
    let want = seat_on_floor(
        RecordText {
            text: &floor_text,
            name: Some("floor.csv"),
        },
        Some(RecordText {
            text: &seat_text,
            name: Some("seat.csv"),
        }),
        &Vehicle::paper(),
        &RecordOptions::default(),
    )
    .unwrap();
    let id = want.identified.unwrap();
    let f_n = shown_number(&h, "Identified f_n:");
    let zeta = shown_number(&h, "Identified ζ:");
    let k = shown_number(&h, "Identified k_seat:");
    let c = shown_number(&h, "Identified c_seat:");
    for (s, w, what) in [
        (f_n, id.f_n_hz, "f_n"),
        (zeta, id.zeta, "ζ"),
        (k, id.k_seat, "k"),
        (c, id.c_seat, "c"),
    ] {
        assert!(rel(s, w) < 1e-3, "{what}: shown {s}, engine {w}");
    }
    // The pair came from a known seat: √(k/m)/2π.
    let f_true = (k_true / 80.0f64).sqrt() / (2.0 * std::f64::consts::PI);
    assert!(rel(f_n, f_true) < 0.03, "f_n {f_n} vs {f_true}");
    let measured = shown_number(&h, "SEAT measured:");
    assert!(rel(measured, want.measured.unwrap().seat_percent) < 1e-3);
    assert!(
        h.state()
            .notices()
            .iter()
            .any(|n| n.starts_with("Seat identified from seat.csv")),
        "{:?}",
        h.state().notices()
    );
    h.get_by_label("Plot of the measured and the fitted seat transmissibility over frequency");
    h.get_by_label("Plot of the coherence between the floor and seat records over frequency");
    // "Use these values": k_seat and c_seat through the settings (the link carries them).
    h.get_by_label("Use these values").click();
    h.run();
    let v = h.state().vehicle().clone();
    assert!(rel(v.k_seat, id.k_seat) < 1e-12 && rel(v.c_seat, id.c_seat) < 1e-12);
    let link = h.state().settings_string();
    assert!(
        link.contains("k_seat=") && link.contains("c_seat="),
        "{link}"
    );
    let mut fitted = v.clone();
    fitted.k_seat = id.k_seat;
    fitted.c_seat = id.c_seat;
    let r = SeatReport::predict(&SeatColumn::of(&fitted), &floor).unwrap();
    assert_figures(&h, &r, "floor.csv, the identified seat");
}

/// Every control in the section (floor record, seat record identified, map on) has a name.
#[test]
fn every_control_of_the_section_has_a_name() {
    use egui::accesskit::Role;
    let (floor_text, seat_text) = pair(12_000.0);
    let mut h = harness();
    h.run();
    h.state_mut().file_opened("floor.csv", &floor_text);
    h.state_mut().show_seat_floor(true);
    h.state_mut().seat_record_opened("seat.csv", &seat_text);
    h.run();
    h.get_by_label("Tuning map on this floor").click();
    h.run_steps(3);
    h.get_by_label("Standard input").click();
    h.run_steps(3);
    let unnamed: Vec<String> = h
        .root()
        .children_recursive()
        .filter_map(|n| {
            let ak = n.accesskit_node();
            let control = matches!(
                ak.role(),
                Role::Button
                    | Role::CheckBox
                    | Role::RadioButton
                    | Role::ComboBox
                    | Role::Slider
                    | Role::SpinButton
                    | Role::TextInput
                    | Role::Tab
            );
            let named = ak.label().is_some_and(|l| !l.trim().is_empty());
            (control && !named).then(|| format!("{:?} {:?}", ak.role(), ak.value()))
        })
        .collect();
    assert!(unnamed.is_empty(), "{unnamed:?}");
    // The spin buttons of the standard input are named by their labels.
    for name in ["duration:", "seed:", "rate:", "class:", "figure:", "grid:"] {
        h.get_by_label(name);
    }
}

#[test]
fn a_pair_without_relation_is_refused_with_the_engines_reason() {
    let (floor_text, _) = pair(12_000.0);
    let other = InputClass::from_name("input", "EM8")
        .unwrap()
        .csv(120.0, 100.0, 99)
        .unwrap();
    let mut h = harness();
    h.run();
    h.state_mut().file_opened("floor.csv", &floor_text);
    h.state_mut().show_seat_floor(true);
    h.state_mut().seat_record_opened("other.csv", &other);
    h.run();
    let notice = h
        .state()
        .notices()
        .iter()
        .find(|n| n.starts_with("Could not identify the seat from other.csv"))
        .cloned()
        .unwrap_or_else(|| panic!("{:?}", h.state().notices()));
    assert!(notice.contains("too little coherence"), "{notice}");
    assert!(h.query_by_label("Use these values").is_none());
    // Nothing changed in the settings.
    assert_eq!(h.state().settings_string(), "");
}

/// A 10-second EM1 floor, its tuning map on an 8 × 8 grid, computed to the end.
fn fill_an_8_by_8_map(h: &mut Harness<'_, RideLabApp>) {
    h.run();
    open_section(h);
    h.get_by_label("duration:").set_value_accesskit(10.0);
    h.run();
    h.get_by_label("Tuning map on this floor").click();
    h.run_steps(2);
    h.get_by_label("grid:").click();
    h.run_steps(2);
    h.get_by_label("8 × 8").click();
    for _ in 0..40 {
        h.run_steps(1);
        if h.state().seat_floor_map_progress() >= 1.0 {
            break;
        }
    }
    h.run_steps(1);
    assert_eq!(h.state().seat_floor_map_progress(), 1.0);
}

#[test]
fn the_map_on_the_floor_fills_and_its_best_cell_is_the_engines() {
    let mut h = harness();
    fill_an_8_by_8_map(&mut h);
    let floor = standard_floor("EM1", 10.0, 200.0, 1);
    let settings = TuneSettings {
        grid: 8,
        ..TuneSettings::default()
    };
    // The page computes a linear seat's SEAT in the frequency domain; the engine's job the same.
    let column = SeatColumn::of(&Vehicle::paper());
    let domain = Domain::fastest(&column, FloorMetric::Seat);
    assert_eq!(domain, Domain::Frequency);
    let mut job =
        FloorTuneJob::in_domain(column, floor.clone(), &settings, FloorMetric::Seat, domain)
            .unwrap();
    while job.step() {}
    let best = job.map().map.best_within(settings.travel_limit).unwrap();
    // … and its cells are the time domain's to 0.5 %.
    let time = tune_on_floor(&column, &floor, &settings, FloorMetric::Seat, sequential).unwrap();
    for (a, b) in job
        .map()
        .map
        .values
        .iter()
        .flatten()
        .zip(time.map.values.iter().flatten())
    {
        assert!(rel(*a, *b) < 0.005, "{a} vs {b}");
    }
    h.get_by_label_contains("map complete (frequency domain)");
    let line = label_text(&h, "Best (star) within");
    let k = shown_number(&h, "k_seat =");
    let c = shown_number(&h, "c_seat =");
    assert!(
        rel(k, best.k_seat) < 1e-3 && rel(c, best.c_seat) < 1e-3,
        "{line} vs {best:?}"
    );
    let seat = shown_number(&h, ": SEAT =");
    assert!(rel(seat, best.value) < 1e-3, "{line} vs {best:?}");
}

fn cli(args: &[&str]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_ridelab"))
        .args(args)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

#[test]
fn the_seat_on_floor_handle_prints_what_the_cli_prints() {
    let dir = std::env::temp_dir().join(format!("ridelab-ui-seat-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (floor_text, seat_text) = pair(12_000.0);
    let (fp, sp) = (dir.join("floor.csv"), dir.join("seat.csv"));
    std::fs::write(&fp, &floor_text).unwrap();
    std::fs::write(&sp, &seat_text).unwrap();
    let (fps, sps) = (fp.to_str().unwrap(), sp.to_str().unwrap());
    let mut app = RideLabApp::default();
    let page = app.handle_seat_on_floor(&floor_text, None).unwrap();
    assert_eq!(
        page.trim_end(),
        cli(&["seat", "--floor", fps, "--json"]).trim_end()
    );
    let page = app
        .handle_seat_on_floor(&floor_text, Some(&seat_text))
        .unwrap();
    assert_eq!(
        page.trim_end(),
        cli(&["seat", "--floor", fps, "--seat", sps, "--json"]).trim_end()
    );
    // The page's settings.
    app.set_value("k_seat", "15000").unwrap();
    let page = app.handle_seat_on_floor(&floor_text, None).unwrap();
    assert_eq!(
        page.trim_end(),
        cli(&["seat", "--floor", fps, "--json", "--set", "k_seat=15000"]).trim_end()
    );
    std::fs::remove_dir_all(&dir).ok();
    // Bad input names the file, the line and the column.
    let bad = "t,a\n0,1\n0.01,x\n";
    let e = app.handle_seat_on_floor(bad, None).unwrap_err();
    assert!(
        e.contains("floorCsv") && e.contains("line 3") && e.contains("column 2"),
        "{e}"
    );
    let e = app
        .handle_seat_on_floor(&floor_text, Some(bad))
        .unwrap_err();
    assert!(
        e.contains("seatCsv") && e.contains("line 3") && e.contains("column 2"),
        "{e}"
    );
}

/// Jobs handed to the stand-in: (id, text, rows still to compute).
type Jobs = std::rc::Rc<std::cell::RefCell<Vec<(u64, String, Vec<usize>)>>>;

/// A stand-in for the page's workers: rows of the job rebuilt from its text, as a worker does.
struct Workers {
    jobs: Jobs,
}

impl ridelab::app::tune_request::RowRunner for Workers {
    fn start(&mut self, text: &str, rows: &[usize], _workers: usize) -> Result<u64, String> {
        let mut jobs = self.jobs.borrow_mut();
        let id = jobs.len() as u64 + 1;
        jobs.push((id, text.to_owned(), rows.to_vec()));
        Ok(id)
    }

    fn poll(&mut self, id: u64) -> Vec<(usize, ridelab::pipeline::tune::TuneRow)> {
        let mut jobs = self.jobs.borrow_mut();
        let Some((_, text, rows)) = jobs.iter_mut().find(|j| j.0 == id) else {
            return Vec::new();
        };
        let Some(i) = (!rows.is_empty()).then(|| rows.remove(0)) else {
            return Vec::new();
        };
        let job = ridelab::app::floor_request::FloorMapRequest::from_text(text)
            .unwrap()
            .job()
            .unwrap();
        let flat = ridelab::app::tune_request::FlatRow::of(&job.row(i));
        vec![(i, flat.row())]
    }

    fn cancel(&mut self, id: u64) {
        if let Some(j) = self.jobs.borrow_mut().iter_mut().find(|j| j.0 == id) {
            j.2.clear();
        }
    }

    fn failure(&self) -> Option<String> {
        None
    }

    fn workers(&self) -> usize {
        2
    }
}

#[test]
fn the_map_on_the_floor_is_computed_by_the_workers_and_is_the_page_s_own() {
    let jobs: Jobs = std::rc::Rc::default();
    let mut app = RideLabApp::default();
    app.set_study_mode(false);
    app.set_tune_runner(Box::new(Workers { jobs: jobs.clone() }));
    let mut h = Harness::builder()
        .with_size(egui::vec2(1800.0, 1400.0))
        .build_ui_state(|ui, app: &mut RideLabApp| app.ui(ui), app);
    fill_an_8_by_8_map(&mut h);
    // The 8 × 8 map's rows went to the workers, as a floor map's text.
    let started: Vec<(String, Vec<usize>)> = jobs
        .borrow()
        .iter()
        .map(|(_, t, _)| (t.clone(), Vec::new()))
        .collect();
    let text = &started.last().expect("the map was handed to the workers").0;
    assert!(
        text.starts_with(ridelab::app::floor_request::PREFIX),
        "{text}"
    );
    assert!(jobs.borrow().iter().all(|(_, _, rows)| rows.is_empty()));
    // The same best cell as the engine's job on the page's floor.
    let floor = standard_floor("EM1", 10.0, 200.0, 1);
    let settings = TuneSettings {
        grid: 8,
        ..TuneSettings::default()
    };
    let column = SeatColumn::of(&Vehicle::paper());
    let mut job = FloorTuneJob::in_domain(
        column,
        floor,
        &settings,
        FloorMetric::Seat,
        Domain::Frequency,
    )
    .unwrap();
    while job.step() {}
    let best = job.map().map.best_within(settings.travel_limit).unwrap();
    h.get_by_label_contains("map complete (frequency domain)");
    let k = shown_number(&h, "k_seat =");
    let seat = shown_number(&h, ": SEAT =");
    assert!(rel(k, best.k_seat) < 1e-3 && rel(seat, best.value) < 1e-3);
}
