//! The engine's bounds at every edge (issue 18, `src/limits.rs`): the cases the outside review
//! found — each failed (a panic, a silent wrong answer, an unbounded allocation) before the
//! limits module — and a property test drawing tiny and huge steps, durations, speeds and road
//! settings together at every edge, asserting no panic and an answer or a refusal, with the
//! memory the run would allocate within its budget (the planned sizes, not timings).

use proptest::prelude::*;
use ridelab::analysis::comfort::ComfortMeter;
use ridelab::analysis::tune::TuneSettings;
use ridelab::analysis::weighting::Weighting;
use ridelab::app::RideLabApp;
use ridelab::limits::{self, Budget, CLI, Footprint, PAGE};
use ridelab::model::vehicle::Vehicle;
use ridelab::pipeline::scenario::Scenario;
use ridelab::pipeline::study::{paper_scenarios, summarize};
use ridelab::pipeline::tune::TuneJob;
use ridelab::settings::Settings;

/// The settings of a `name=value&…` text, every entry required to be accepted on its own.
fn settings(text: &str) -> Settings {
    let mut s = Settings::default();
    for entry in text.split('&') {
        let (k, v) = ridelab::settings::query::parse_entry(entry).unwrap();
        s.set(k, v).unwrap_or_else(|e| panic!("{entry}: {e}"));
    }
    s
}

#[test]
fn a_tiny_step_and_duration_are_refused_instead_of_overflowing_the_comfort_window() {
    // `ridelab simulate --dt 1e-100 --duration 1e-100` panicked: "capacity overflow" in
    // ComfortMeter::new, its 1 s window being round(1/dt) samples.
    let sc = Scenario::default().with_dt(1e-100).with_duration(1e-100);
    let e = summarize(&Vehicle::paper(), &sc).unwrap_err();
    assert_eq!(e.field, "dt", "{e}");
    // `set("dt", 1e-100)` after `set("duration", 1e-100)`: refused, naming the smallest step.
    let mut s = Settings::default();
    s.set_text("duration", "1e-100").unwrap();
    let e = s.set_text("dt", "1e-100").unwrap_err();
    assert_eq!(e.field, "dt");
    assert!(e.message.contains("1e-7"), "{e}");
    // The meter itself refuses such a step rather than overflow.
    assert_eq!(
        ComfortMeter::new(Weighting::Wk, 1e-100).unwrap_err().field,
        "dt"
    );
}

#[test]
fn a_step_whose_comfort_window_would_be_gigabytes_is_refused() {
    // `dt=1e-9&duration=1e-4`: 10⁵ steps, under the page's step limit, but a 1 s window of
    // 10⁹ samples (8 GB: wasm aborted).
    let mut s = Settings::default();
    let errors = s.apply_query("dt=1e-9&duration=1e-4", PAGE);
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert_eq!(errors[0].field, "dt", "{}", errors[0]);
    assert_eq!(s.scenario.dt, None, "the step is left out");
    assert_eq!(
        ComfortMeter::new(Weighting::Wk, 1e-9).unwrap_err().field,
        "dt"
    );
    // At the smallest step the window is bounded by the run's rows, not by 1 s of samples.
    assert_eq!(ComfortMeter::window_samples(limits::MIN_DT_S, 1001), 1001);
    assert_eq!(
        ComfortMeter::window_samples(1e-3, 10_000_000),
        1000,
        "1 s at 1 ms"
    );
}

#[test]
fn the_page_starts_with_a_run_from_links_that_trapped_it() {
    // `#dt=1e-100&duration=1e-100` and `#dt=1e-9&duration=1e-4` never finished starting.
    for link in ["#dt=1e-100&duration=1e-100", "#dt=1e-9&duration=1e-4"] {
        let mut app = RideLabApp::from_settings(None);
        app.apply_hash(link);
        assert!(app.summary().is_some(), "{link}: {:?}", app.run_error());
        let notices = app.notices().join("\n");
        assert!(notices.contains("ignored dt"), "{link}: {notices}");
    }
    // `set("duration", 1e-100)` then `set("dt", 1e-100)`: the second is refused, the run kept.
    let mut app = RideLabApp::default();
    app.handle_set("duration", "1e-100").unwrap();
    let e = app.handle_set("dt", "1e-100").unwrap_err();
    assert!(e.starts_with("dt"), "{e}");
    assert!(app.summary().is_some());
}

#[test]
fn a_fixed_step_that_steps_over_the_bump_is_refused_naming_it_and_the_step_that_resolves_it() {
    // `--road bump --set bump_width=0.1 --set bump_height=0.01 --speed 180 --dt 0.01`: the
    // bump passes in 2 ms, between two steps: the seat never moved, exit 0, no warning.
    let s = settings("road=bump&bump_width=0.1&bump_height=0.01&speed_kmh=180&dt=0.01");
    let e = s.check_run(CLI).unwrap_err();
    assert_eq!(e.field, "dt", "{e}");
    // 0.1 m at 50 m/s = 2 ms; 50 steps over it: 4e-5 s.
    for part in ["narrowest bump", "0.1 m", "2.000e-3", "4.000e-5"] {
        assert!(e.message.contains(part), "{part}: {e}");
    }
    // The same refusal at the page's edge: the link's dt is left out, naming it.
    let mut page = Settings::default();
    let errors = page.apply_query(
        "road=bump&bump_width=0.1&bump_height=0.01&speed_kmh=180&dt=0.01",
        PAGE,
    );
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(
        errors[0].message.contains("narrowest bump"),
        "{}",
        errors[0]
    );
    assert_eq!(page.scenario.dt, None);
}

#[test]
fn a_coarse_fixed_step_is_run_with_a_warning_naming_the_feature() {
    // 1 ms over the 2 ms bump: 2 steps, seen but coarse.
    let s = settings("road=bump&bump_width=0.1&bump_height=0.01&speed_kmh=180&dt=0.001");
    let r = summarize(&s.vehicle, &s.scenario).unwrap();
    let w = r
        .warnings
        .iter()
        .find(|w| w.contains("narrowest bump"))
        .unwrap_or_else(|| panic!("{:?}", r.warnings));
    assert!(w.contains("2.0 steps") && w.contains("4.000e-5"), "{w}");
    // The seat does move: the bump is in the rows.
    assert!(r.peaks.get("road_fl").unwrap().value > 0.0);
    // At the step that resolves it (50 steps over it), no warning about the road.
    let s = settings("road=bump&bump_width=0.1&bump_height=0.01&speed_kmh=180&dt=4e-5");
    let r = summarize(&s.vehicle, &s.scenario).unwrap();
    assert!(
        !r.warnings.iter().any(|w| w.contains("narrowest bump")),
        "{:?}",
        r.warnings
    );
    // The automatic step never warns.
    let r = summarize(&Vehicle::paper(), &Scenario::default()).unwrap();
    assert!(!r.warnings.iter().any(|w| w.contains("steps over")));
}

#[test]
fn the_pages_study_uses_the_pages_step_limit() {
    // `window.ridelab.study(dt)` used the command line's limit: a small dt froze the tab.
    let e = RideLabApp::study_json(Some(2e-6), &Vehicle::paper()).unwrap_err();
    assert!(e.starts_with("dt: ") && e.contains("the page"), "{e}");
    assert!(e.contains("250000"), "{e}");
    let e = RideLabApp::study_json(Some(1e-100), &Vehicle::paper()).unwrap_err();
    assert!(e.starts_with("dt: "), "{e}");
}

#[test]
fn failed_tuning_cells_are_counted_with_their_reason() {
    // A conditionally stable Newmark member (β < γ/2) at a fixed step: the stiffest seats
    // make the fastest mode too fast for the step, and their cells are refused.
    let mut sc = Scenario::default().with_dt(0.02).with_newmark(0.5, 0.01);
    sc.duration = Some(2.0);
    let settings = TuneSettings {
        k_range: (2000.0, 2e6),
        c_range: (100.0, 4000.0),
        grid: 4,
        ..TuneSettings::default()
    };
    let map = ridelab::pipeline::tune::tune(&Vehicle::paper(), vec![sc], settings).unwrap();
    let cells = 16;
    assert!(
        map.failed_cells > 0 && map.failed_cells < cells,
        "{} failed",
        map.failed_cells
    );
    let why = map.first_failure.as_ref().unwrap().to_string();
    assert!(
        why.starts_with("dt: ") && why.contains("only stable"),
        "{why}"
    );
    let blank = map.values.iter().flatten().filter(|v| v.is_nan()).count();
    assert_eq!(
        blank, map.failed_cells,
        "every blank cell is a counted failure"
    );
}

#[test]
fn a_tuning_map_beyond_its_budget_is_refused_before_it_starts() {
    let refusal = |sc: &Scenario, grid, budget| {
        let settings = TuneSettings {
            grid,
            ..TuneSettings::default()
        };
        TuneJob::within(&Vehicle::paper(), vec![sc.clone()], settings, budget)
            .err()
            .map(|e| e.to_string())
    };
    // 256 × 256 cells of ~42 000 steps: 2.8·10⁹ steps, more than the command line's 2·10⁹.
    let sc = Scenario::default().with_dt(1e-4);
    let e = refusal(&sc, 256, CLI).expect("refused");
    assert!(
        e.starts_with("grid: ") && e.contains("the command line"),
        "{e}"
    );
    // 40 × 40 cells of ~210 000 steps (each within the page's 250 000 per run): 3.4·10⁸
    // steps, more than the page's 2.56·10⁸; the command line takes it.
    let sc = Scenario::default().with_dt(2e-5);
    let e = refusal(&sc, 40, PAGE).expect("refused");
    assert!(e.starts_with("grid: ") && e.contains("the page"), "{e}");
    assert_eq!(refusal(&sc, 40, CLI), None);
}

/// What a run of `plan` allocates at `budget`'s edge: its rows if it stores them, and the seat
/// comfort window.
fn planned(plan: &ridelab::pipeline::simulate::Plan, budget: Budget) -> Footprint {
    let rows = plan.steps + 1;
    Footprint {
        rows_stored: if budget.stores_rows { rows } else { 0 },
        window_samples: ComfortMeter::window_samples(plan.dt, rows),
    }
}

/// A number drawn log-uniformly over many decades, or one of the edge values.
fn wide(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => (lo.log10()..hi.log10()).prop_map(|e| 10f64.powf(e)),
        1 => prop::sample::select(vec![lo, hi, 0.0, -1.0, 1e-300, 1e300, f64::MIN_POSITIVE]),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn every_edge_answers_or_refuses_within_its_budget(
        dt in wide(1e-120, 1e3),
        auto_dt in any::<bool>(),
        duration in wide(1e-120, 1e7),
        auto_duration in any::<bool>(),
        speed in wide(1e-6, 1e6),
        road in prop::sample::select(vec!["paper1", "paper2", "bump", "pothole", "step", "sine"]),
        width in wide(1e-9, 1e5),
        height in wide(1e-9, 10.0),
    ) {
        let mut text = format!("road={road}&speed_kmh={speed:e}");
        let feature = match road {
            "bump" | "pothole" | "step" => Some(("bump_width", "bump_height")),
            "sine" => Some(("wavelength", "amplitude")),
            _ => None,
        };
        if let Some((w, h)) = feature {
            text.push_str(&format!("&{w}={width:e}&{h}={height:e}"));
        }
        if !auto_dt {
            text.push_str(&format!("&dt={dt:e}"));
        }
        if !auto_duration {
            text.push_str(&format!("&duration={duration:e}"));
        }
        for budget in [CLI, PAGE] {
            // The link and stored settings: whatever is kept passes the run's check.
            let mut linked = Settings::default();
            let _ = linked.apply_query(&text, budget);
            let plan = linked.check_run(budget);
            prop_assert!(plan.is_ok(), "{text}: {plan:?}");
            // set_many then check_run: an answer within the budget, or a refusal.
            let (entries, parse_errors) = ridelab::settings::query::parse(&text);
            prop_assert!(parse_errors.is_empty(), "{text}: {parse_errors:?}");
            let mut s = Settings::default();
            if s.set_many(&entries).is_ok() {
                match s.check_run(budget) {
                    Ok(plan) => {
                        prop_assert!(plan.steps <= budget.max_steps, "{text}");
                        prop_assert!(plan.dt >= limits::MIN_DT_S && plan.dt <= limits::MAX_DT_S, "{text}: {}", plan.dt);
                        let f = planned(&plan, budget);
                        prop_assert!(f.bytes() <= budget.max_bytes, "{text}: {f:?}");
                        prop_assert!(f.window_samples <= limits::MAX_COMFORT_WINDOW);
                    }
                    Err(e) => prop_assert!(!e.field.is_empty() && !e.message.is_empty()),
                }
            }
        }
        // The command line's own parser (`ridelab simulate --speed … --dt … --duration …`), as a
        // function: the same refusal as the settings' check, or (for a short run) the CSV.
        let mut args = vec!["ridelab".to_owned(), "simulate".to_owned(), "--road".to_owned(), road.to_owned()];
        args.extend(["--speed".to_owned(), format!("{speed:e}")]);
        if let Some((w, h)) = feature {
            args.extend(["--set".to_owned(), format!("{w}={width:e}"), "--set".to_owned(), format!("{h}={height:e}")]);
        }
        if !auto_dt {
            args.extend(["--dt".to_owned(), format!("{dt:e}")]);
        }
        if !auto_duration {
            args.extend(["--duration".to_owned(), format!("{duration:e}")]);
        }
        let (entries, _) = ridelab::settings::query::parse(&text);
        let mut s = Settings::default();
        let checked = s.set_many(&entries).and_then(|()| s.check_run(CLI));
        match checked {
            Err(e) => {
                let got = ridelab::cli::run(&args, &mut std::io::sink());
                prop_assert!(got.is_err(), "{args:?}: accepted, but the settings refuse: {e}");
            }
            Ok(plan) if plan.steps <= 2000 => {
                let mut out = Vec::new();
                let got = ridelab::cli::run(&args, &mut out);
                prop_assert!(got.is_ok(), "{args:?}: {got:?}");
                let rows = out.iter().filter(|b| **b == b'\n').count() as u64;
                prop_assert_eq!(rows, plan.steps + 2, "header and steps + 1 rows");
            }
            Ok(_) => {}
        }
        // The page's study and its runs: each planned within the page's budget or refused.
        if !auto_dt {
            for sc in paper_scenarios(Some(dt)) {
                let s = Settings { scenario: sc, ..Settings::default() };
                if let Ok(plan) = s.check_run(PAGE) {
                    prop_assert!(plan.steps <= PAGE.max_steps);
                    prop_assert!(planned(&plan, PAGE).bytes() <= PAGE.max_bytes);
                }
            }
            if ridelab::pipeline::scenario::check_dt(dt).is_err() {
                prop_assert!(RideLabApp::study_json(Some(dt), &Vehicle::paper()).is_err());
            }
        }
    }

    #[test]
    fn tuning_settings_answer_or_refuse(
        k_lo in wide(1e-3, 1e9),
        k_hi in wide(1e-3, 1e9),
        c_lo in wide(1e-3, 1e7),
        c_hi in wide(1e-3, 1e7),
        grid in 0usize..400,
        travel in wide(1e-9, 10.0),
        dt in wide(1e-9, 10.0),
    ) {
        let settings = TuneSettings {
            k_range: (k_lo, k_hi),
            c_range: (c_lo, c_hi),
            grid,
            travel_limit: travel,
            ..TuneSettings::default()
        };
        let sc = Scenario::default().with_dt(dt).with_duration(1.0);
        for budget in [CLI, PAGE] {
            if let Ok(job) = TuneJob::within(&Vehicle::paper(), vec![sc.clone()], settings.clone(), budget) {
                prop_assert!(job.cells() <= limits::MAX_TUNE_GRID * limits::MAX_TUNE_GRID);
                prop_assert!((2..=limits::MAX_TUNE_GRID).contains(&grid));
                prop_assert!(job.map().failed_cells == 0);
            }
        }
    }
}
