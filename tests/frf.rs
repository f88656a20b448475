//! The frequency response against direct time-domain runs on a sine road, its low-frequency
//! limit, and the `ridelab frf` / `ridelab tune` command lines.

use ridelab::analysis::frf::frequency_response;
use ridelab::analysis::tune::{Metric, TuneSettings};
use ridelab::model::vehicle::{Param, Vehicle};
use ridelab::pipeline::scenario::Scenario;
use ridelab::pipeline::study::simulate;
use ridelab::pipeline::tune::tune;
use ridelab::road::{RoadKind, RoadSpec};

/// Steady-state amplitude of a column over the last whole periods before `t_end` (s).
fn amplitude(t: &[f64], x: &[f64], t_start: f64, t_end: f64) -> f64 {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (ti, xi) in t.iter().zip(x) {
        if *ti >= t_start && *ti <= t_end {
            lo = lo.min(*xi);
            hi = hi.max(*xi);
        }
    }
    (hi - lo) / 2.0
}

#[test]
fn frequency_response_matches_a_time_domain_sine_road() {
    let v = Vehicle::paper();
    let speed_kmh = 72.0; // 20 m/s
    let speed = speed_kmh / 3.6;
    let amp = 0.01;
    for f in [1.2, 3.0, 9.0] {
        let wavelength = speed / f;
        let road = RoadSpec {
            amplitude: amp,
            wavelength,
            road_start: 5.0,
            road_length: 400.0,
            ..RoadSpec::new(RoadKind::Sine)
        };
        // Fine enough that the integrator's own period error is far below 1 %.
        let dt = 1.0 / (f * 400.0);
        let sc = Scenario::new(road, speed_kmh)
            .with_dt(dt)
            .with_duration(19.0);
        let (_, resp, _) = simulate(&v, &sc).unwrap();
        let t = resp.column_by_name("t").unwrap();
        // Both axles on the sine from (5 + 2.5) / 20 = 0.375 s; transients (ζ ≥ 0.1 at
        // ≥ 0.9 Hz) have decayed by 12 s. Measure over whole periods in [12, 19] s.
        let t0 = 19.0 - (7.0 * f).floor() / f;
        let frf = frequency_response(&v, speed_kmh, f, f * 1.0001, 2).unwrap();
        for (col, expected) in [("x_seat", frf.seat[0]), ("x_body", frf.body[0])] {
            let x = resp.column_by_name(col).unwrap();
            let got = amplitude(&t, &x, t0, 19.0) / amp;
            let rel = (got - expected).abs() / expected;
            assert!(
                rel < 0.01,
                "{col} at {f} Hz: time domain {got:.6} vs frequency response {expected:.6} ({:.3} %)",
                rel * 100.0
            );
        }
        let pitch = resp.column_by_name("x_pitch").unwrap();
        let got = amplitude(&t, &pitch, t0, 19.0) / amp;
        let expected = frf.pitch_rad_per_m[0];
        assert!(
            (got - expected).abs() / expected < 0.01,
            "pitch at {f} Hz: {got} vs {expected}"
        );
    }
}

#[test]
fn frequency_response_tends_to_one_at_low_frequency() {
    let r = frequency_response(&Vehicle::paper(), 90.0, 0.01, 30.0, 50).unwrap();
    assert!((r.seat[0] - 1.0).abs() < 1e-3, "seat {}", r.seat[0]);
    assert!((r.body[0] - 1.0).abs() < 1e-3, "body {}", r.body[0]);
    // Above the wheel hop the body is isolated.
    assert!(*r.body.last().unwrap() < 0.01);
    // The weighted seat acceleration is ω² |Wk| |H|: zero at zero frequency.
    assert!(r.seat_weighted_accel[0] < 1e-3);
}

#[test]
fn frequency_response_refuses_bad_input() {
    let v = Vehicle::paper();
    for (fmin, fmax, n, field) in [
        (0.0, 30.0, 10, "fmin"),
        (1.0, 0.5, 10, "fmax"),
        (0.1, 30.0, 1, "points"),
        (f64::NAN, 30.0, 10, "fmin"),
    ] {
        let e = frequency_response(&v, 60.0, fmin, fmax, n).unwrap_err();
        assert_eq!(e.field, field, "{e}");
    }
    assert_eq!(
        frequency_response(&v, 0.0, 0.1, 30.0, 10)
            .unwrap_err()
            .field,
        "speed_kmh"
    );
}

#[test]
fn tuning_map_best_cell_is_the_brute_force_minimum() {
    let v = Vehicle::paper();
    let sc = Scenario::new(RoadSpec::new(RoadKind::Paper2), 90.0);
    let mut settings = TuneSettings {
        grid: 5,
        metric: Metric::Aw,
        ..TuneSettings::default()
    };
    // A travel limit at the median travel, so that it excludes about half the cells.
    let first = tune(&v, vec![sc.clone()], settings.clone()).unwrap();
    let mut travels: Vec<f64> = first.travel.iter().flatten().copied().collect();
    travels.sort_by(f64::total_cmp);
    settings.travel_limit = travels[travels.len() / 2];
    let map = tune(&v, vec![sc.clone()], settings.clone()).unwrap();
    // Brute force, written here: every cell's run, the lowest a_w within the travel limit.
    let mut best: Option<(f64, f64, f64)> = None;
    let mut excluded = 0;
    for (i, &k) in map.k_seat.iter().enumerate() {
        for (j, &c) in map.c_seat.iter().enumerate() {
            let car = v.clone().with(Param::KSeat, k).with(Param::CSeat, c);
            let r = ridelab::pipeline::study::summarize(&car, &sc).unwrap();
            assert_eq!(map.values[i][j], r.seat_comfort.aw_rms);
            assert_eq!(map.travel[i][j], r.seat_travel);
            if r.seat_travel > settings.travel_limit {
                excluded += 1;
                continue;
            }
            if best.is_none_or(|b| r.seat_comfort.aw_rms < b.2) {
                best = Some((k, c, r.seat_comfort.aw_rms));
            }
        }
    }
    assert!(excluded > 0, "the limit should exclude some cells");
    let (k, c, value) = best.expect("an allowed cell");
    let b = map.best.expect("a best cell");
    assert_eq!((b.k_seat, b.c_seat, b.value), (k, c, value));
}

/// `ridelab ARGS`'s standard output, the command having succeeded.
fn ridelab_ok(args: &[&str]) -> String {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_ridelab"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn tune_and_frf_command_lines() {
    let j: serde_json::Value = serde_json::from_str(&ridelab_ok(&[
        "tune", "--grid", "4", "--json", "--speed", "120",
    ]))
    .unwrap();
    assert_eq!(j["metric"], "vdv");
    assert_eq!(j["k_seat"].as_array().unwrap().len(), 4);
    assert_eq!(j["values"].as_array().unwrap().len(), 4);
    assert_eq!(j["values"][0].as_array().unwrap().len(), 4);
    assert!((j["k_seat"][0].as_f64().unwrap() - 2000.0).abs() < 1e-9);
    assert!((j["c_seat"][3].as_f64().unwrap() - 4000.0).abs() < 1e-9);
    assert!(j["best"]["value"].as_f64().unwrap() > 0.0);
    // The edge flags agree with the best cell's place on the axes.
    let best = &j["best"];
    let (kb, cb) = (
        best["k_seat"].as_f64().unwrap(),
        best["c_seat"].as_f64().unwrap(),
    );
    let axis = |name: &str| -> Vec<f64> {
        j[name]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    let (ks, cs) = (axis("k_seat"), axis("c_seat"));
    assert_eq!(best["edges"]["k_seat_low"], kb == ks[0]);
    assert_eq!(best["edges"]["k_seat_high"], kb == ks[3]);
    assert_eq!(best["edges"]["c_seat_low"], cb == cs[0]);
    assert_eq!(best["edges"]["c_seat_high"], cb == cs[3]);
    assert_eq!(
        best["on_edge"],
        kb == ks[0] || kb == ks[3] || cb == cs[0] || cb == cs[3]
    );

    let j: serde_json::Value = serde_json::from_str(&ridelab_ok(&[
        "frf", "--points", "7", "--json", "--fmin", "0.5", "--fmax", "20",
    ]))
    .unwrap();
    for key in ["freq_hz", "seat", "body", "pitch_rad_per_m"] {
        assert_eq!(j[key].as_array().unwrap().len(), 7, "{key}");
    }
    for bad in [
        vec!["tune", "--metric", "comfort"],
        vec!["tune", "--grid", "1"],
        vec!["tune", "--grid", "x"],
        vec!["tune", "--travel-limit", "-1"],
        vec!["tune", "--k-seat-range", "5000:100"],
        vec!["tune", "--k-seat-range", "2000"],
        vec!["tune", "--c-seat-range", "100:lots"],
        vec!["tune", "--c-seat-range", "0:100"],
        vec!["tune", "--paper-speeds", "--speed", "60"],
        vec!["frf", "--fmin", "0"],
        vec!["frf", "--points", "-3"],
    ] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_ridelab"))
            .args(&bad)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.lines().count(), 1, "{bad:?}: {err}");
    }
}

#[test]
fn tune_ranges_from_the_command_line() {
    // Ranges from the command line: the axes span them; a best cell on the edge is said.
    let text = ridelab_ok(&[
        "tune",
        "--grid",
        "3",
        "--k-seat-range",
        "500:1000",
        "--c-seat-range",
        "50:80",
    ]);
    assert!(
        text.contains("k_seat 500–1000 N/m × c_seat 50–80 N·s/m (3 × 3)"),
        "{text}"
    );
    // A 3 × 3 grid: a best cell anywhere but the middle is on an edge, and the text says which.
    let edge_line = text.lines().find(|l| l.starts_with("on the grid's edge: "));
    let best_line = text
        .lines()
        .find(|l| l.starts_with("best allowed: "))
        .expect(&text);
    let middle = best_line.contains("k_seat = 707 N/m") && best_line.contains("c_seat = 63 N·s/m");
    assert_eq!(edge_line.is_none(), middle, "{text}");
    if let Some(l) = edge_line {
        assert!(
            l.contains("end of its range") && l.contains("--k-seat-range"),
            "{l}"
        );
    }
}

#[test]
fn a_curves_peak_is_its_largest_finite_sample_and_where_it_is() {
    use ridelab::analysis::frf::{FrequencyResponse, FrfPeak};
    let fr = FrequencyResponse {
        freq_hz: vec![0.5, 1.0, 2.0, 4.0],
        seat: vec![1.0, 3.0, f64::NAN, 2.0],
        body: vec![f64::NAN; 4],
        pitch_rad_per_m: vec![0.1, 0.2, 0.4, 0.8],
        seat_weighted_accel: Vec::new(),
    };
    assert_eq!(
        fr.peak(&fr.seat),
        Some(FrfPeak {
            f_hz: 1.0,
            value: 3.0
        })
    );
    assert_eq!(
        fr.peak(&fr.pitch_rad_per_m),
        Some(FrfPeak {
            f_hz: 4.0,
            value: 0.8
        })
    );
    assert_eq!(fr.peak(&fr.body), None, "no finite sample");
    assert_eq!(fr.peak(&fr.seat_weighted_accel), None, "empty");
    // On the paper's vehicle the seat's transmissibility peaks near its body-bounce and seat
    // modes (1 to 3 Hz), above the static 1 (rigid) of the lowest frequency.
    let fr = frequency_response(&Vehicle::paper(), 60.0, 0.1, 30.0, 400).unwrap();
    let p = fr.peak(&fr.seat).unwrap();
    assert!(
        p.value > fr.seat[0] && p.f_hz > 0.5 && p.f_hz < 10.0,
        "{p:?}"
    );
}
