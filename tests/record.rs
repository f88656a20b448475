//! Tests of measured accelerometer records (`ridelab::analysis::record`, `ridelab comfort`):
//! files written here in each app's published CSV layout, carrying sines of known amplitude,
//! checked against ISO 2631-1 Annex A typed in `tests/common` (never the engine's weighting).
//!
//! Fixture formats (as the apps export them; the writers below document each assumption):
//! - phyphox "Raw Data.csv" ("Acceleration with g" / "Acceleration (without g)"): a header
//!   of double-quoted cells `"Time (s)","Acceleration x (m/s^2)","Acceleration y (m/s^2)",
//!   "Acceleration z (m/s^2)","Absolute acceleration (m/s^2)"`, then one row per sensor
//!   event, numbers in Java's `0.000000000E0` form (`9.810000000E0`, `-1.234567890E-1`),
//!   time in s from the start of the experiment. Export menu variants: "Comma, decimal
//!   point", "Tabulator, decimal point", "Semicolon, decimal point", "Tabulator, decimal
//!   comma", "Semicolon, decimal comma" (the decimal-comma variants write `9,810000000E0`).
//! - Sensor Logger `Accelerometer.csv` (user acceleration, gravity removed, m/s²) and
//!   `TotalAcceleration.csv` (gravity included, m/s²): header `time,seconds_elapsed,z,y,x`,
//!   `time` an integer in ns since 1970, `seconds_elapsed` in s from the recording start.
//! - Physics Toolbox Suite g-force meter: header `time,gFx,gFy,gFz,TgF`, time in s from the
//!   start, accelerations in g with gravity included, TgF the magnitude.
//! - Generic: `t,x,y,z` (s, m/s²) and `t,a`; a file without header is `t,a`.

mod common;

use std::f64::consts::PI;
use std::process::Command;

use common::iso_weighting;
use proptest::prelude::*;
use ridelab::analysis::record::bounds::PLOT_POINTS;
use ridelab::analysis::record::{
    Axis, RecordOptions, RecordSeries, assess_record, assess_seat, open_record,
};
use serde_json::Value;

const G0: f64 = 9.80665;

/// Sines on the three record axes: frequency (Hz), amplitude (m/s²), phase (rad), and a
/// static part (m/s²: gravity).
#[derive(Clone, Copy)]
struct Signal {
    f: [f64; 3],
    amp: [f64; 3],
    phase: [f64; 3],
    stat: [f64; 3],
}

impl Signal {
    /// 1 Hz on x, 2 Hz on y, 4 Hz on z.
    fn standard() -> Self {
        Signal {
            f: [1.0, 2.0, 4.0],
            amp: [0.5, 0.3, 0.8],
            phase: [0.0; 3],
            stat: [0.0; 3],
        }
    }

    fn with_gravity(mut self, g: [f64; 3]) -> Self {
        self.stat = g;
        self
    }

    fn at(&self, t: f64) -> [f64; 3] {
        std::array::from_fn(|i| {
            self.stat[i] + self.amp[i] * (2.0 * PI * self.f[i] * t + self.phase[i]).sin()
        })
    }

    /// The expected a_w of axis i: A/√2 · |W(f)|.
    fn aw(&self, i: usize, vertical: bool) -> f64 {
        self.amp[i] / 2f64.sqrt() * iso_weighting(self.f[i], vertical)
    }
}

/// Sample times at `rate` Hz over `duration` s, each step jittered by up to ±`jitter` of the
/// nominal step (a deterministic xorshift), starting at `start`.
fn times(rate: f64, duration: f64, jitter: f64, start: f64) -> Vec<f64> {
    let h = 1.0 / rate;
    let n = (duration * rate).round() as usize;
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    (0..=n)
        .map(|i| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let u = (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            let j = if i == 0 || i == n {
                0.0
            } else {
                2.0 * jitter * u
            };
            start + (i as f64 + j) * h
        })
        .collect()
}

/// phyphox's number form: Java `0.000000000E0` (Rust's `{:.9E}` writes the same).
fn phyphox_number(v: f64, decimal_comma: bool) -> String {
    let s = format!("{v:.9E}");
    if decimal_comma {
        s.replace('.', ",")
    } else {
        s
    }
}

/// phyphox "Raw Data.csv": `sep` the delimiter, `decimal_comma` for the comma variants.
fn phyphox(sig: &Signal, t: &[f64], sep: &str, decimal_comma: bool) -> String {
    let head = [
        "Time (s)",
        "Acceleration x (m/s^2)",
        "Acceleration y (m/s^2)",
        "Acceleration z (m/s^2)",
        "Absolute acceleration (m/s^2)",
    ];
    let mut out: String = head
        .iter()
        .map(|h| format!("\"{h}\""))
        .collect::<Vec<_>>()
        .join(sep);
    out.push('\n');
    for &ti in t {
        let a = sig.at(ti);
        let abs = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        let cells: Vec<String> = [ti, a[0], a[1], a[2], abs]
            .iter()
            .map(|&v| phyphox_number(v, decimal_comma))
            .collect();
        out.push_str(&cells.join(sep));
        out.push('\n');
    }
    out
}

/// Sensor Logger `Accelerometer.csv` / `TotalAcceleration.csv`: `time` in ns since 1970
/// (the first sample at `epoch_ns`), `seconds_elapsed`, then z, y, x.
fn sensor_logger(sig: &Signal, t: &[f64], epoch_ns: i64) -> String {
    let mut out = String::from("time,seconds_elapsed,z,y,x\n");
    for &ti in t {
        let a = sig.at(ti);
        let ns = epoch_ns + (ti * 1e9).round() as i64;
        out.push_str(&format!(
            "{ns},{:.9},{:.9},{:.9},{:.9}\n",
            ti, a[2], a[1], a[0]
        ));
    }
    out
}

/// Physics Toolbox Suite g-force meter: `time,gFx,gFy,gFz,TgF`, time in s, values in g.
fn physics_toolbox(sig: &Signal, t: &[f64]) -> String {
    let mut out = String::from("time,gFx,gFy,gFz,TgF\n");
    for &ti in t {
        let a = sig.at(ti).map(|v| v / G0);
        let tg = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        out.push_str(&format!(
            "{ti:.6},{:.7},{:.7},{:.7},{tg:.7}\n",
            a[0], a[1], a[2]
        ));
    }
    out
}

/// Generic `t,x,y,z` (s, m/s²).
fn generic(sig: &Signal, t: &[f64]) -> String {
    let mut out = String::from("t,x,y,z\n");
    for &ti in t {
        let a = sig.at(ti);
        out.push_str(&format!("{ti},{},{},{}\n", a[0], a[1], a[2]));
    }
    out
}

fn json(text: &str, name: &str, opts: &RecordOptions) -> Value {
    let r = assess_record(text, Some(name), opts).unwrap_or_else(|e| panic!("{name}: {e}"));
    serde_json::from_str(&r.to_json()).unwrap()
}

fn f(v: &Value, path: &[&str]) -> f64 {
    let mut x = v;
    for p in path {
        x = &x[*p];
    }
    x.as_f64()
        .unwrap_or_else(|| panic!("{path:?} is not a number in {v}"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// Each axis's a_w within `tol` of A/√2·|W(f)| (Wk on `vertical`, Wd on the others).
fn check_axes(j: &Value, sig: &Signal, vertical: usize, tol: f64) {
    for (i, name) in ["x", "y", "z"].into_iter().enumerate() {
        let got = f(j, &["axes", name, "aw_rms"]);
        let want = sig.aw(i, i == vertical);
        eprintln!(
            "{name}: a_w {got:.6} vs {want:.6} ({:+.3} %)",
            100.0 * (got / want - 1.0)
        );
        assert!(rel(got, want) < tol, "{name}: a_w {got} vs {want}");
        let w = if i == vertical { "Wk" } else { "Wd" };
        assert_eq!(j["axes"][name]["weighting"], w);
    }
}

fn default() -> RecordOptions {
    RecordOptions::default()
}

#[test]
fn the_oracle_is_iso_table_3() {
    // ISO 2631-1 Table 3 (×1000): Wk 4 Hz 967, 12.5 Hz 902, 1 Hz 482; Wd 1 Hz 1011, 2 Hz 890
    for (fr, vertical, table) in [
        (4.0, true, 0.967),
        (12.5, true, 0.902),
        (1.0, true, 0.482),
        (1.0, false, 1.011),
        (2.0, false, 0.890),
        (20.0, false, 0.100),
    ] {
        let w = iso_weighting(fr, vertical);
        assert!(rel(w, table) < 0.006, "{fr} Hz: {w} vs {table}");
    }
}

#[test]
fn phyphox_with_gravity_and_jitter_matches_the_analog_weighting() {
    let sig = Signal::standard().with_gravity([0.0, 0.0, 9.81]);
    let t = times(100.0, 60.0, 0.1, 0.0048);
    let j = json(&phyphox(&sig, &t, ",", false), "Raw Data.csv", &default());
    eprintln!("{j}");
    assert_eq!(j["source_format"], "phyphox");
    assert_eq!(j["vertical"], "z");
    assert_eq!(j["fore_aft"], "x");
    assert_eq!(j["lateral"], "y");
    assert_eq!(j["gravity_removed"], true);
    assert_eq!(j["jitter"]["resampled"], true);
    assert!(f(&j, &["jitter", "max_percent"]) > 5.0);
    assert!(rel(f(&j, &["sample_rate_hz"]), 100.0) < 0.005, "{j}");
    assert!(rel(f(&j, &["duration_s"]), 60.0) < 1e-9);
    assert_eq!(f(&j, &["samples"]), t.len() as f64);
    check_axes(&j, &sig, 2, 0.02);
    // gravity is the z axis's offset, and not part of the peak
    assert!(rel(f(&j, &["axes", "z", "offset_removed"]), 9.81) < 1e-3);
    assert!(rel(f(&j, &["axes", "z", "peak"]), 0.8) < 0.01, "{j}");
    // totals from the per-axis a_w, and against the analog ones
    let aw: Vec<f64> = ["x", "y", "z"]
        .iter()
        .map(|a| f(&j, &["axes", a, "aw_rms"]))
        .collect();
    let av = (aw[0].powi(2) + aw[1].powi(2) + aw[2].powi(2)).sqrt();
    assert!(rel(f(&j, &["vibration_total_value"]), av) < 1e-12);
    let hv = ((1.4 * aw[0]).powi(2) + (1.4 * aw[1]).powi(2) + aw[2].powi(2)).sqrt();
    assert!(rel(f(&j, &["health_total_value"]), hv) < 1e-12);
    let analog_av =
        (sig.aw(0, false).powi(2) + sig.aw(1, false).powi(2) + sig.aw(2, true).powi(2)).sqrt();
    assert!(rel(av, analog_av) < 0.02);
    // a_v ≈ 0.68 m/s²: "fairly uncomfortable" (0.5 … 0.8)
    assert!((0.5..0.8).contains(&analog_av), "{analog_av}");
    assert_eq!(j["class"], "fairly uncomfortable");
    // a sine's VDV = A_w (3T/8)^¼, its MTVV ≈ a_w
    let vdv = sig.amp[2] * iso_weighting(4.0, true) * (3.0 * 60.0 / 8.0f64).powf(0.25);
    assert!(rel(f(&j, &["axes", "z", "vdv"]), vdv) < 0.02, "{j}");
    assert!(rel(f(&j, &["axes", "z", "mtvv"]), sig.aw(2, true)) < 0.03);
    for key in [
        "axes",
        "vibration_total_value",
        "health_total_value",
        "class",
        "sample_rate_hz",
        "duration_s",
        "source_format",
        "warnings",
    ] {
        assert!(j.get(key).is_some(), "missing {key}");
    }
    for key in [
        "aw_rms",
        "vdv",
        "mtvv",
        "crest_factor",
        "class",
        "peak",
        "peak_class",
    ] {
        assert!(j["axes"]["x"].get(key).is_some(), "axes.x lacks {key}");
    }
}

#[test]
fn content_up_to_20_hz_within_2_percent_at_100_hz() {
    // every axis carries the same frequency; exactly 100 Hz and jittered ±10 %
    for jitter in [0.0, 0.1] {
        for fr in [1.0, 2.0, 4.0, 8.0, 12.5, 16.0, 20.0] {
            let sig = Signal {
                f: [fr; 3],
                amp: [0.4, 0.6, 1.0],
                phase: [0.3, 1.1, 2.0],
                stat: [0.0; 3],
            };
            let t = times(100.0, 30.0, jitter, 0.0);
            let j = json(&generic(&sig, &t), "xyz.csv", &default());
            eprintln!("{fr} Hz, jitter {jitter}");
            check_axes(&j, &sig, 2, 0.02);
            assert!(
                j["warnings"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .all(|w| !w.as_str().unwrap().contains("below 100 Hz"))
            );
        }
    }
}

#[test]
fn phyphox_export_variants_give_the_same_numbers() {
    let sig = Signal::standard().with_gravity([0.0, 9.81, 0.0]);
    let t = times(200.0, 20.0, 0.05, 0.002);
    let variants = [
        (",", false),
        ("\t", false),
        (";", false),
        ("\t", true),
        (";", true),
    ];
    let base = json(&phyphox(&sig, &t, ",", false), "Raw Data.csv", &default());
    for (sep, comma) in variants {
        let j = json(&phyphox(&sig, &t, sep, comma), "Raw Data.csv", &default());
        assert_eq!(j["source_format"], "phyphox");
        for a in ["x", "y", "z"] {
            for k in ["aw_rms", "vdv", "mtvv", "peak"] {
                assert_eq!(
                    f(&j, &["axes", a, k]),
                    f(&base, &["axes", a, k]),
                    "{sep:?} {comma}: {a}.{k}"
                );
            }
        }
        // gravity on y: the phone stood upright; y is vertical (Wk), z fore-aft
        assert_eq!(j["vertical"], "y");
        assert_eq!(j["fore_aft"], "z");
        assert_eq!(j["axes"]["y"]["weighting"], "Wk");
    }
    // and the numbers are right: Wk on y (2 Hz), Wd on x (1 Hz) and z (4 Hz)
    for (i, a) in ["x", "y", "z"].iter().enumerate() {
        let want = sig.aw(i, i == 1);
        assert!(rel(f(&base, &["axes", a, "aw_rms"]), want) < 0.02, "{a}");
    }
}

#[test]
fn sensor_logger_ns_timestamps_give_duration_and_rate() {
    let sig = Signal::standard();
    let t = times(100.0, 10.0, 0.05, 0.0);
    let epoch_ns = 1_698_241_234_567_890_123i64;
    let user = sensor_logger(&sig, &t, epoch_ns);
    let j = json(&user, "Accelerometer.csv", &default());
    assert_eq!(j["source_format"], "sensor_logger");
    assert!(rel(f(&j, &["duration_s"]), 10.0) < 1e-9, "{j}");
    assert!(rel(f(&j, &["sample_rate_hz"]), 100.0) < 0.005, "{j}");
    assert!((f(&j, &["start_epoch_s"]) - 1_698_241_234.567_89).abs() < 1e-5);
    assert_eq!(j["gravity_removed"], false);
    // no gravity: z is taken as vertical, and the report says so
    assert_eq!(j["vertical"], "z");
    assert!(j["warnings"].to_string().contains("no gravity"), "{j}");
    // a_w within 2 % for the 2 Hz and 4 Hz axes of a 10 s record; 1 Hz (Wd, near the 0.4 Hz
    // band limit) needs a longer record for its start transient to fade: see phyphox above
    for (i, a) in ["y", "z"].iter().enumerate() {
        let i = i + 1;
        assert!(
            rel(f(&j, &["axes", a, "aw_rms"]), sig.aw(i, i == 2)) < 0.02,
            "{a}: {j}"
        );
    }
    // TotalAcceleration.csv: the same with gravity on z gives the same figures
    let total = sensor_logger(&sig.with_gravity([0.0, 0.0, G0]), &t, epoch_ns);
    let g = json(&total, "TotalAcceleration.csv", &default());
    assert_eq!(g["gravity_removed"], true);
    for a in ["x", "y", "z"] {
        for k in ["aw_rms", "vdv", "mtvv"] {
            let (with, without) = (f(&g, &["axes", a, k]), f(&j, &["axes", a, k]));
            assert!(rel(with, without) < 0.01, "{a}.{k}: {with} vs {without}");
        }
    }
    // --column z (today's single-column form) now reads the ns time right
    let c = json(
        &user,
        "Accelerometer.csv",
        &RecordOptions {
            column: Some("z".into()),
            ..default()
        },
    );
    assert_eq!(c["source_format"], "column");
    assert!(rel(f(&c, &["duration_s"]), 10.0) < 1e-9);
    assert!(rel(f(&c, &["aw_rms"]), sig.aw(2, true)) < 0.02, "{c}");
}

#[test]
fn physics_toolbox_g_units() {
    let sig = Signal::standard().with_gravity([0.0, 0.0, G0]);
    let t = times(100.0, 60.0, 0.03, 0.0);
    let j = json(&physics_toolbox(&sig, &t), "g-force.csv", &default());
    assert_eq!(j["source_format"], "physics_toolbox");
    assert_eq!(j["gravity_removed"], true);
    // the static 1 g read ×9.80665
    assert!(rel(f(&j, &["axes", "z", "offset_removed"]), G0) < 1e-5);
    check_axes(&j, &sig, 2, 0.02);
    // and the same figures as the record written in m/s²
    let m = json(&generic(&sig, &t), "xyz.csv", &default());
    for a in ["x", "y", "z"] {
        let (g, ms) = (f(&j, &["axes", a, "aw_rms"]), f(&m, &["axes", a, "aw_rms"]));
        assert!(rel(g, ms) < 1e-4, "{a}: {g} vs {ms}");
    }
}

#[test]
fn gravity_with_and_without_agree_also_tilted() {
    let sig = Signal::standard();
    let t = times(100.0, 30.0, 0.05, 0.0);
    let plain = json(&generic(&sig, &t), "plain.csv", &default());
    let theta = 30f64.to_radians();
    for g in [[0.0, 0.0, G0], [0.0, G0 * theta.sin(), G0 * theta.cos()]] {
        let j = json(&generic(&sig.with_gravity(g), &t), "g.csv", &default());
        assert_eq!(j["vertical"], "z");
        assert_eq!(j["gravity_removed"], true);
        for a in ["x", "y", "z"] {
            for k in ["aw_rms", "vdv", "mtvv", "crest_factor"] {
                let (with, without) = (f(&j, &["axes", a, k]), f(&plain, &["axes", a, k]));
                assert!(
                    rel(with, without) < 0.01,
                    "{g:?} {a}.{k}: {with} vs {without}"
                );
            }
        }
        let tilted = j["warnings"].to_string().contains("tilted");
        assert_eq!(tilted, g[1] != 0.0, "{j}");
    }
    // a filter at rest fed the raw 1 g would not agree: the test can tell
    let single = |stat: f64| {
        let mut s = String::from("t,a\n");
        for &ti in &t {
            s.push_str(&format!(
                "{ti},{}\n",
                stat + 0.8 * (2.0 * PI * 4.0 * ti).sin()
            ));
        }
        json(&s, "a.csv", &default())
    };
    let (a0, a1) = (single(0.0), single(G0));
    assert!(rel(f(&a0, &["aw_rms"]), f(&a1, &["aw_rms"])) < 0.01);
    assert!(
        rel(
            f(&a0, &["aw_rms"]),
            0.8 / 2f64.sqrt() * iso_weighting(4.0, true)
        ) < 0.02
    );
}

#[test]
fn axis_overrides() {
    let sig = Signal::standard().with_gravity([0.0, 0.0, G0]);
    let t = times(100.0, 30.0, 0.0, 0.0);
    let text = generic(&sig, &t);
    let j = json(
        &text,
        "xyz.csv",
        &RecordOptions {
            vertical: Some(Axis::X),
            fore_aft: Some(Axis::Y),
            ..default()
        },
    );
    assert_eq!(
        (j["vertical"].as_str(), j["fore_aft"].as_str()),
        (Some("x"), Some("y"))
    );
    assert_eq!(j["lateral"], "z");
    assert_eq!(j["axes"]["x"]["weighting"], "Wk");
    assert_eq!(j["axes"]["x"]["role"], "vertical");
    assert_eq!(j["axes"]["z"]["role"], "lateral");
    check_axes(&j, &sig, 0, 0.02);
    // gravity says z: the override is honoured with a warning
    assert!(
        j["warnings"].to_string().contains("gravity is mostly on z"),
        "{j}"
    );
    let e = assess_record(
        &text,
        Some("xyz.csv"),
        &RecordOptions {
            fore_aft: Some(Axis::Z),
            ..default()
        },
    )
    .unwrap_err();
    assert_eq!(e.field, "--fore-aft");
}

/// A floor record (Sensor Logger, ns timestamps) and a seat record = `gain` × the floor
/// signal shifted by `lag` s, starting `seat_start` s after the floor on the same clock and
/// lasting `seat_len` s. The floor's vertical (z) amplitude steps from 0.3 to 1.2 m/s² at
/// 8 s, so that a misaligned common span changes the ratio.
fn seat_pair(gain: f64, lag: f64, seat_start: f64, seat_len: f64) -> (String, String, String) {
    let floor_z = |t: f64| {
        let amp = if t < 8.0 { 0.3 } else { 1.2 };
        amp * (2.0 * PI * 4.0 * t).sin()
    };
    let epoch = 1_700_000_000_000_000_000i64;
    let row = |out: &mut String, t_abs: f64, t_rel: f64, z: f64| {
        let ns = epoch + (t_abs * 1e9).round() as i64;
        out.push_str(&format!("{ns},{t_rel:.6},{},{},{}\n", G0 + z, 0.01, -0.02));
    };
    let mut floor = String::from("time,seconds_elapsed,z,y,x\n");
    for i in 0..=2000 {
        let t = i as f64 * 0.01;
        row(&mut floor, t, t, floor_z(t));
    }
    let mut seat = String::from("time,seconds_elapsed,z,y,x\n");
    let n = (seat_len * 100.0).round() as usize;
    for i in 0..=n {
        let t = seat_start + i as f64 * 0.01;
        row(&mut seat, t, t - seat_start, gain * floor_z(t - lag));
    }
    // the same seat record with times from its own start only (no epoch): t,x,y,z
    let mut seat_rel = String::from("t,x,y,z\n");
    for i in 0..=n {
        let t = seat_start + i as f64 * 0.01;
        let z = G0 + gain * floor_z(t - lag);
        seat_rel.push_str(&format!("{},{},{},{}\n", t - seat_start, -0.02, 0.01, z));
    }
    (seat, floor, seat_rel)
}

#[test]
fn seat_of_a_known_gain_aligned_by_timestamps() {
    // the seat starts 5 s after the floor and stops 5 s before it: common span 5 … 15 s,
    // across the floor's amplitude step at 8 s
    let (seat, floor, seat_rel) = seat_pair(0.6, 0.0, 5.0, 10.0);
    let r = assess_seat(
        &seat,
        Some("seat.csv"),
        &floor,
        Some("floor.csv"),
        &default(),
    )
    .unwrap();
    let j: Value = serde_json::from_str(&r.to_json()).unwrap();
    let s = &j["seat_transmissibility"];
    eprintln!("{s}");
    assert_eq!(s["aligned_by"], "epoch");
    assert!((f(s, &["floor_offset_s"]) + 5.0).abs() < 1e-6);
    assert!((f(s, &["duration_s"]) - 10.0).abs() < 0.011);
    assert!(rel(f(s, &["aw_percent"]), 60.0) < 0.005, "{s}");
    assert!(rel(f(s, &["vdv_percent"]), 60.0) < 0.005, "{s}");
    assert_eq!(s["seat_axis"], "z");
    // the seat's own figures are there too
    assert!(j["axes"]["z"]["aw_rms"].as_f64().unwrap() > 0.0);
    // aligned by start instead (the seat file without timestamps) the span differs: the test
    // would notice a wrong alignment
    let r = assess_seat(
        &seat_rel,
        Some("seat.csv"),
        &floor,
        Some("floor.csv"),
        &default(),
    )
    .unwrap();
    let j: Value = serde_json::from_str(&r.to_json()).unwrap();
    let s = &j["seat_transmissibility"];
    assert_eq!(s["aligned_by"], "start");
    assert!(rel(f(s, &["aw_percent"]), 60.0) > 0.1, "{s}");
}

#[test]
fn seat_of_a_gain_and_phase_at_one_frequency() {
    // 4 Hz, the seat lagging 20 ms (29°) with gain 1.35: SEAT 135 %
    let (seat, floor, _) = seat_pair(1.35, 0.02, 9.0, 10.0);
    let r = assess_seat(
        &seat,
        Some("seat.csv"),
        &floor,
        Some("floor.csv"),
        &default(),
    )
    .unwrap();
    let RecordReportJson { aw, vdv } = seat_figures(&r.to_json());
    assert!(rel(aw, 135.0) < 0.01, "{aw}");
    assert!(rel(vdv, 135.0) < 0.01, "{vdv}");
    // aligned by start: two t,a records of different lengths share the shorter span
    let rec = |gain: f64, secs: usize| {
        let mut s = String::from("t,a\n");
        for i in 0..=secs * 200 {
            let t = i as f64 / 200.0;
            s.push_str(&format!("{t},{}\n", gain * (2.0 * PI * 6.0 * t).sin()));
        }
        s
    };
    let r = assess_seat(
        &rec(0.8, 12),
        Some("s.csv"),
        &rec(1.0, 20),
        Some("f.csv"),
        &default(),
    )
    .unwrap();
    let j: Value = serde_json::from_str(&r.to_json()).unwrap();
    let s = &j["seat_transmissibility"];
    assert_eq!(s["aligned_by"], "start");
    assert!((f(s, &["duration_s"]) - 12.0).abs() < 1e-9);
    assert!(rel(f(s, &["aw_percent"]), 80.0) < 1e-3, "{s}");
    // the single-column report keeps today's fields
    assert!(j["aw_rms"].as_f64().is_some() && j.get("axes").is_none());
}

struct RecordReportJson {
    aw: f64,
    vdv: f64,
}

fn seat_figures(json: &str) -> RecordReportJson {
    let j: Value = serde_json::from_str(json).unwrap();
    RecordReportJson {
        aw: f(&j, &["seat_transmissibility", "aw_percent"]),
        vdv: f(&j, &["seat_transmissibility", "vdv_percent"]),
    }
}

/// Checks the plot series against the report's figures: each line bounded and in time
/// order; the raw line's points are the record's samples (the signal written, within the
/// resampling's error `raw_tol`); the weighted line keeps the weighted peak (crest factor ×
/// a_w) and the running r.m.s. its maximum, MTVV, both to round-off (the same pass); with
/// `steady` (whole cycles in 1 s) the running r.m.s. settles at the analog a_w.
fn check_series(s: &RecordSeries, j: &Value, sig: &Signal, raw_tol: f64, steady: bool) {
    assert_eq!(s.axes.len(), 3);
    assert!(rel(s.sample_rate_hz, f(j, &["sample_rate_hz"])) < 1e-12);
    assert!((s.duration_s - f(j, &["duration_s"])).abs() < 1.5 / s.sample_rate_hz);
    for (i, ax) in s.axes.iter().enumerate() {
        let name = ["x", "y", "z"][i];
        assert_eq!(ax.axis, name);
        assert_eq!(ax.role.label(), j["axes"][name]["role"].as_str().unwrap());
        for line in [&ax.raw, &ax.weighted, &ax.running_rms] {
            assert!(
                line.len() <= PLOT_POINTS && line.len() > 100,
                "{name}: {}",
                line.len()
            );
            assert!(
                line.windows(2).all(|w| w[0][0] < w[1][0]),
                "{name}: time order"
            );
            assert!(line[0][0] < 0.01 * s.duration_s);
            assert!(line[line.len() - 1][0] > 0.99 * s.duration_s);
        }
        for &[t, v] in &ax.raw {
            let want = sig.at(t)[i];
            assert!(
                (v - want).abs() <= raw_tol * sig.amp[i],
                "{name} at {t}: {v} vs {want}"
            );
        }
        let offset = f(j, &["axes", name, "offset_removed"]);
        assert!(
            (ax.offset - offset).abs() <= 1e-12 * offset.abs().max(1.0),
            "{name}"
        );
        let peak = ax.weighted.iter().fold(0.0f64, |m, p| m.max(p[1].abs()));
        let aw = f(j, &["axes", name, "aw_rms"]);
        let crest = f(j, &["axes", name, "crest_factor"]);
        assert!(
            rel(peak, crest * aw) < 1e-9,
            "{name}: {peak} vs {}",
            crest * aw
        );
        let top = ax.running_rms.iter().fold(0.0f64, |m, p| m.max(p[1]));
        let mtvv = f(j, &["axes", name, "mtvv"]);
        assert!(rel(top, mtvv) < 1e-9, "{name}: {top} vs {mtvv}");
        if !steady {
            continue;
        }
        // a steady sine's running r.m.s. settles at its a_w after the first seconds
        let late: Vec<f64> = ax
            .running_rms
            .iter()
            .filter(|p| p[0] > 3.0)
            .map(|p| p[1])
            .collect();
        let want = sig.aw(i, ax.role.label() == "vertical");
        assert!(
            late.iter().all(|v| rel(*v, want) < 0.05),
            "{name}: settles at {want}"
        );
    }
}

#[test]
fn plot_series_agree_with_the_figures() {
    let sig = Signal::standard().with_gravity([0.0, 0.0, G0]);
    let t = times(100.0, 20.0, 0.05, 0.0);
    let text = phyphox(&sig, &t, ",", false);
    let opened = open_record(&text, Some("Raw Data.csv"), &default()).unwrap();
    let j = json(&text, "Raw Data.csv", &default());
    // the report is assess_record's
    let report = assess_record(&text, Some("Raw Data.csv"), &default()).unwrap();
    assert_eq!(opened.report, report);
    check_series(&opened.series, &j, &sig, 0.01, true);
}

/// Slow sines for a 1 Hz record (content below its 0.5 Hz Nyquist frequency).
fn slow_signal() -> Signal {
    Signal {
        f: [0.11, 0.17, 0.23],
        amp: [0.5, 0.3, 0.8],
        phase: [0.3, 0.7, 1.1],
        stat: [0.0, 0.0, G0],
    }
}

/// Counts the bytes this thread holds and their peak (a counting allocator over `System`),
/// so a test can bound the memory of one call whatever the other tests' threads do.
struct Counting;

thread_local! {
    static LIVE: std::cell::Cell<isize> = const { std::cell::Cell::new(0) };
    static PEAK: std::cell::Cell<isize> = const { std::cell::Cell::new(0) };
}

fn track(delta: isize) {
    let _ = LIVE.try_with(|l| {
        l.set(l.get() + delta);
        let _ = PEAK.try_with(|p| p.set(p.get().max(l.get())));
    });
}

unsafe impl std::alloc::GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        let p = unsafe { std::alloc::System.alloc(layout) };
        if !p.is_null() {
            track(layout.size() as isize);
        }
        p
    }

    unsafe fn dealloc(&self, p: *mut u8, layout: std::alloc::Layout) {
        unsafe { std::alloc::System.dealloc(p, layout) };
        track(-(layout.size() as isize));
    }
}

#[global_allocator]
static COUNTING: Counting = Counting;

/// The most bytes held at once by `f`, beyond what was held before it.
fn peak_bytes<R>(f: impl FnOnce() -> R) -> (R, usize) {
    let base = LIVE.with(|l| l.get());
    PEAK.with(|p| p.set(base));
    let r = f();
    (r, (PEAK.with(|p| p.get()) - base).max(0) as usize)
}

#[test]
fn memory_does_not_grow_with_the_upsampling() {
    // a 1 Hz record of 5 minutes is weighted at 990 Hz: 297 000 samples per axis, 2.4 MB
    // each if stored (twice: weighted and its running r.m.s.); streamed, the whole opening
    // (reading, grid, the three passes, the series) holds less than 2 MiB, and 15 minutes
    // hold less than 1 MiB more than 5
    let sig = slow_signal();
    let short = generic(&sig, &times(1.0, 300.0, 0.0, 0.0));
    let long = generic(&sig, &times(1.0, 900.0, 0.0, 0.0));
    let (r, short_peak) = peak_bytes(|| open_record(&short, Some("slow.csv"), &default()));
    assert_eq!(r.unwrap().series.axes.len(), 3);
    let (r, long_peak) = peak_bytes(|| open_record(&long, Some("slow.csv"), &default()));
    assert!(r.is_ok());
    eprintln!("peak: 5 min {short_peak} B, 15 min {long_peak} B");
    assert!(short_peak < 2 << 20, "{short_peak} B");
    assert!(
        long_peak < short_peak + (1 << 20),
        "{long_peak} B vs {short_peak} B"
    );
}

#[test]
fn series_are_bounded_whatever_the_rate_and_length() {
    // 10 minutes at 1 Hz (upsampled 990×: 594 000 samples per axis weighted) and at 1 kHz
    // (600 000 samples, not upsampled): both lines within the bound, the same figures as the
    // report, the report within 1 % of the analog weighting (the 1 Hz record's sines sit
    // in Wk/Wd's steep band-limiting skirt, where a 1 % error in f is 2 % in |W|: checked on
    // the exact frequencies written)
    let fast = Signal::standard().with_gravity([0.0, 0.0, G0]);
    for (rate, sig, steady) in [(1.0, slow_signal(), false), (1000.0, fast, true)] {
        let t = times(rate, 600.0, 0.0, 0.0);
        let text = generic(&sig, &t);
        let opened = open_record(&text, Some("long.csv"), &default()).unwrap();
        let j = json(&text, "long.csv", &default());
        let report = assess_record(&text, Some("long.csv"), &default()).unwrap();
        assert_eq!(opened.report, report, "{rate} Hz");
        check_series(&opened.series, &j, &sig, 1e-9, steady);
        check_axes(&j, &sig, 2, 0.01);
    }
}

#[test]
fn a_record_too_long_to_analyse_is_refused_at_its_last_line() {
    // 210 001 samples at 1 Hz: upsampled 990× that is 2.08·10⁸ samples per axis, over the
    // bound of 2·10⁸: refused naming the file and the last line, before any grid is built
    let n = 210_000;
    let mut text = String::from("t,a\n");
    for k in 0..=n {
        text.push_str(&format!("{k},{}\n", (k % 7) as f64 * 0.1));
    }
    let e = open_record(&text, Some("year.csv"), &default()).unwrap_err();
    assert_eq!(
        e.field,
        format!("year.csv: csv line {}, column 1 (t)", n + 2),
        "{e}"
    );
    assert!(
        e.message.contains("samples per axis") && e.message.contains("2e8"),
        "{e}"
    );
    let e2 = assess_record(&text, Some("year.csv"), &default()).unwrap_err();
    assert_eq!(e2, e);
}

#[test]
fn low_rate_and_headerless_records() {
    let sig = Signal::standard();
    let t = times(50.0, 20.0, 0.0, 0.0);
    let j = json(&generic(&sig, &t), "slow.csv", &default());
    let w = j["warnings"].to_string();
    assert!(w.contains("below 100 Hz") && w.contains("25.0 Hz"), "{w}");
    // a file without header is t,a: today's single-column JSON
    let mut s = String::new();
    for &ti in &times(200.0, 5.0, 0.0, 0.0) {
        s.push_str(&format!("{ti},{}\n", 0.5 * (2.0 * PI * 8.0 * ti).sin()));
    }
    let j = json(&s, "bare.csv", &default());
    assert_eq!(j["source_format"], "generic_single");
    assert!(
        rel(
            f(&j, &["aw_rms"]),
            0.5 / 2f64.sqrt() * iso_weighting(8.0, true)
        ) < 0.02
    );
    for key in [
        "aw_rms",
        "vdv",
        "mtvv",
        "crest_factor",
        "class",
        "peak",
        "peak_class",
    ] {
        assert!(j.get(key).is_some(), "{key}");
    }
}

fn refusal(text: &str, name: &str, opts: &RecordOptions) -> String {
    let e = assess_record(text, Some(name), opts).expect_err(name);
    assert!(!e.message.is_empty());
    e.to_string()
}

#[test]
fn refusals_name_file_line_and_column() {
    let sig = Signal::standard();
    let t = times(100.0, 3.0, 0.0, 0.0);
    let good = phyphox(&sig, &t, ",", false);
    // a cell that is no number: line 5, column 3
    let mut lines: Vec<String> = good.lines().map(str::to_owned).collect();
    let mut cells: Vec<String> = lines[4].split(',').map(str::to_owned).collect();
    cells[2] = "abc".into();
    lines[4] = cells.join(",");
    let e = refusal(&lines.join("\n"), "Raw Data.csv", &default());
    assert!(
        e.starts_with("Raw Data.csv: csv line 5, column 3 (Acceleration y (m/s^2)): 'abc'"),
        "{e}"
    );
    // a short row
    let e = refusal("t,a\n0,1\n0.01\n", "short.csv", &default());
    assert!(e.starts_with("short.csv: csv line 3"), "{e}");
    // time in ms without a unit: cannot be seconds
    let mut ms = String::from("time,x,y,z\n");
    for i in 0..300 {
        ms.push_str(&format!("{},0,0,{}\n", i * 10, (i as f64 * 0.3).sin()));
    }
    let e = refusal(&ms, "ms.csv", &default());
    assert!(
        e.starts_with("ms.csv: csv line 2, column 1 (time)") && e.contains("cannot be"),
        "{e}"
    );
    // declared, it is read
    let declared = ms.replacen("time,", "time (ms),", 1);
    let j = json(&declared, "ms.csv", &default());
    assert!(rel(f(&j, &["sample_rate_hz"]), 100.0) < 1e-9);
    // unknown units
    let e = refusal(
        "t,x (ft/s^2),y (ft/s^2),z (ft/s^2)\n0,0,0,0\n",
        "feet.csv",
        &default(),
    );
    assert!(
        e.starts_with("feet.csv: csv line 1, column 2 (x (ft/s^2))") && e.contains("unit"),
        "{e}"
    );
    let e = refusal("time (min),a\n0,1\n1,1\n", "min.csv", &default());
    assert!(
        e.starts_with("min.csv: csv line 1, column 1 (time (min))"),
        "{e}"
    );
}

#[test]
fn refusals_of_timing_shape_and_options() {
    let sig = Signal::standard();
    let t = times(100.0, 3.0, 0.0, 0.0);
    let good = phyphox(&sig, &t, ",", false);
    // non-monotonic time names the line and the sample
    let e = refusal("t,a\n0,1\n0.01,2\n0.03,1\n0.02,1\n", "back.csv", &default());
    assert!(
        e.starts_with("back.csv: csv line 5, column 1 (t)") && e.contains("t[3]"),
        "{e}"
    );
    // too short for the figures
    let mut short = String::from("t,a\n");
    for i in 0..50 {
        short.push_str(&format!("{},{}\n", i as f64 * 0.01, i % 3));
    }
    let e = refusal(&short, "half.csv", &default());
    assert!(
        e.starts_with("half.csv: csv") && e.contains("too short"),
        "{e}"
    );
    // a gap of 1 s in a 100 Hz record: refused naming both lines
    let mut gap = String::from("t,a\n");
    for i in 0..400 {
        let ti = if i < 200 {
            i as f64 * 0.01
        } else {
            1.0 + i as f64 * 0.01
        };
        gap.push_str(&format!("{ti},{}\n", (ti * 20.0).sin()));
    }
    let e = refusal(&gap, "gap.csv", &default());
    assert!(
        e.contains("line 201") && e.contains("line 202") && e.contains("gap"),
        "{e}"
    );
    // headers without a time or acceleration column
    let e = refusal("x,y,z\n0,0,1\n", "notime.csv", &default());
    assert!(
        e.starts_with("notime.csv: csv line 1") && e.contains("no time column"),
        "{e}"
    );
    let e = refusal("t,x,z\n0,0,1\n0.01,0,1\n", "two.csv", &default());
    assert!(e.contains("found only x, z"), "{e}");
    // empty and header-only files
    assert!(refusal("", "empty.csv", &default()).starts_with("empty.csv: csv"));
    assert!(refusal("t,a\n", "head.csv", &default()).contains("no data rows"));
    // a timestamp that is no date
    let e = refusal("t,a\n1e25,1\n2e25,1\n", "huge.csv", &default());
    assert!(e.contains("since 1970"), "{e}");
    // options that do not fit
    let mut one = String::from("t,a\n");
    for i in 0..300 {
        one.push_str(&format!("{},{}\n", i as f64 * 0.01, (i as f64).sin()));
    }
    let e = refusal(
        &one,
        "one.csv",
        &RecordOptions {
            vertical: Some(Axis::Y),
            ..default()
        },
    );
    assert!(e.starts_with("--vertical"), "{e}");
    let e = refusal(
        &good,
        "Raw Data.csv",
        &RecordOptions {
            column: Some("a_seat".into()),
            ..default()
        },
    );
    assert!(e.starts_with("--column") && e.contains("Time (s)"), "{e}");
    // SEAT of records that do not overlap in time
    let (seat, _, _) = seat_pair(1.0, 0.0, 30.0, 5.0);
    let (_, floor, _) = seat_pair(1.0, 0.0, 0.0, 5.0);
    let e = assess_seat(
        &seat,
        Some("seat.csv"),
        &floor,
        Some("floor.csv"),
        &default(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("floor.csv: csv") && e.contains("in common"),
        "{e}"
    );
}

fn ridelab(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_ridelab"))
        .args(args)
        .output()
        .expect("the binary runs")
}

#[test]
fn command_line_reads_the_apps_files() {
    let dir = std::env::temp_dir().join(format!("ridelab-record-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = |n: &str| dir.join(n).to_str().unwrap().to_owned();
    let sig = Signal::standard().with_gravity([0.0, 0.0, 9.81]);
    let t = times(100.0, 30.0, 0.05, 0.0);
    std::fs::write(path("Raw Data.csv"), phyphox(&sig, &t, ";", true)).unwrap();
    std::fs::write(
        path("Accelerometer.csv"),
        sensor_logger(&Signal::standard(), &t, 1_690_000_000_000_000_000),
    )
    .unwrap();
    let (seat, floor, _) = seat_pair(0.5, 0.0, 2.0, 10.0);
    std::fs::write(path("seat.csv"), seat).unwrap();
    std::fs::write(path("floor.csv"), floor).unwrap();

    let o = ridelab(&["comfort", &path("Raw Data.csv")]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    eprintln!("{text}");
    assert!(
        text.contains("vibration total value") && text.contains("fore-aft"),
        "{text}"
    );
    assert_eq!(
        text.lines()
            .filter(|l| l.trim_start().starts_with(['x', 'y', 'z']))
            .count(),
        3
    );

    let o = ridelab(&["comfort", &path("Accelerometer.csv"), "--json"]);
    assert!(o.status.success());
    let j: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["source_format"], "sensor_logger");
    assert!(rel(f(&j, &["duration_s"]), 30.0) < 1e-9);

    let o = ridelab(&[
        "comfort",
        &path("seat.csv"),
        "--floor",
        &path("floor.csv"),
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(
        rel(f(&j, &["seat_transmissibility", "aw_percent"]), 50.0) < 0.005,
        "{j}"
    );
    let o = ridelab(&["comfort", &path("seat.csv"), "--floor", &path("floor.csv")]);
    assert!(String::from_utf8(o.stdout).unwrap().contains("SEAT"));

    // refusals: exit 2, one line on stderr naming the file, line and column
    std::fs::write(path("bad.csv"), "t,x,y,z\n0,0,0,0\n0.01,0,zz,0\n").unwrap();
    for (args, needle) in [
        (
            vec!["comfort", &path("bad.csv")] as Vec<&str>,
            "bad.csv: csv line 3, column 3 (y)",
        ),
        (
            vec!["comfort", &path("Raw Data.csv"), "--vertical", "w"],
            "--vertical",
        ),
        (
            vec!["comfort", &path("seat.csv"), "--floor", "/nonexistent.csv"],
            "--floor",
        ),
    ] {
        let o = ridelab(&args);
        let err = String::from_utf8(o.stderr).unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(o.stdout.is_empty());
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn simulate_column_gives_the_analog_figures() {
    // `ridelab comfort run.csv --column a_seat` on a file in `ridelab simulate`'s layout (its
    // header, as the command writes it) whose a_seat is a 5 Hz sine of amplitude A at 1 kHz
    // over 60 s: a_w = A/√2·|Wk(5 Hz)|, VDV = B·(3T/8)^¼ and MTVV = B/√2 with B = A·|Wk|
    // (a steady sine: ∫ sin⁴ = 3T/8), the peak the largest |a| written (no gravity)
    let dir = std::env::temp_dir().join(format!("ridelab-record-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let sim = dir.join("run.csv");
    let sim = sim.to_str().unwrap();
    assert!(
        ridelab(&["simulate", "--road", "paper2", "--out", sim])
            .status
            .success()
    );
    let written = std::fs::read_to_string(sim).unwrap();
    let header = written.lines().next().unwrap().to_owned();
    let head: Vec<&str> = header.split(',').collect();
    let ai = head.iter().position(|c| *c == "a_seat").unwrap();
    assert_eq!(head[0], "t");
    let (f0, secs, rate) = (5.0, 60.0, 1000.0);
    let wk = iso_weighting(f0, true);
    let amp = 0.65 * 2f64.sqrt() / wk; // a_w 0.65 m/s²: mid "fairly uncomfortable"
    let mut text = header.clone() + "\n";
    let mut peak = 0.0f64;
    for k in 0..=(secs * rate) as usize {
        let t = k as f64 / rate;
        let a = amp * (2.0 * PI * f0 * t).sin();
        peak = peak.max(a.abs());
        let mut row = vec!["0".to_owned(); head.len()];
        row[0] = format!("{t}");
        row[ai] = format!("{a}");
        text.push_str(&row.join(","));
        text.push('\n');
    }
    std::fs::write(sim, text).unwrap();
    let o = ridelab(&["comfort", sim, "--column", "a_seat", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: Value = serde_json::from_slice(&o.stdout).unwrap();
    let b = amp * wk;
    let aw = b / 2f64.sqrt();
    let vdv = b * (3.0 * secs / 8.0).powf(0.25);
    for (k, want, tol) in [("aw_rms", aw, 5e-3), ("vdv", vdv, 5e-3), ("mtvv", aw, 1e-2)] {
        let got = f(&j, &[k]);
        assert!(rel(got, want) < tol, "{k}: {got} vs {want} ({j})");
    }
    assert_eq!(f(&j, &["peak"]), peak);
    assert_eq!(j["class"], "fairly uncomfortable");
    assert_eq!(j["column"], "a_seat");
    assert_eq!(j["weighting"], "Wk");
    let _ = std::fs::remove_dir_all(dir);
}

/// CSV-ish text: digits, separators, signs, exponents, quotes, comments, units, line ends.
fn csvish() -> impl Strategy<Value = String> {
    let token = prop_oneof![
        Just("t".to_owned()),
        Just("time".to_owned()),
        Just("x".to_owned()),
        Just("y".to_owned()),
        Just("z".to_owned()),
        Just("a".to_owned()),
        Just("gFx".to_owned()),
        Just("\"Time (s)\"".to_owned()),
        Just("(m/s^2)".to_owned()),
        Just("(g)".to_owned()),
        Just("seconds_elapsed".to_owned()),
        Just(",".to_owned()),
        Just(";".to_owned()),
        Just("\t".to_owned()),
        Just("\n".to_owned()),
        Just("\r\n".to_owned()),
        Just("#".to_owned()),
        Just("\"".to_owned()),
        Just("E-".to_owned()),
        Just("1698241234567890123".to_owned()),
        Just("NaN".to_owned()),
        Just("1e308".to_owned()),
        (-1e3f64..1e3).prop_map(|v| format!("{v}")),
        (0u32..100_000).prop_map(|v| format!("{}", v as f64 * 0.001)),
        "[0-9.,:;eE+-]{1,6}",
    ];
    prop::collection::vec(token, 0..120).prop_map(|v| v.concat())
}

/// A well-formed three-axis record with random rates, lengths, jitter and values.
fn record_text() -> impl Strategy<Value = String> {
    (
        1.0f64..2000.0,
        2usize..400,
        0.0f64..0.6,
        prop::collection::vec(-1e4f64..1e4, 3),
        any::<u64>(),
    )
        .prop_map(|(rate, n, jit, amp, seed)| {
            let mut s = seed | 1;
            let mut out = String::from("t,x,y,z\n");
            let mut t = 0.0;
            for i in 0..n {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                let u = (s >> 11) as f64 / (1u64 << 53) as f64;
                t += (1.0 + jit * (u - 0.5)) / rate;
                let v = |k: usize| amp[k] * ((i * (k + 3)) as f64 * 0.37).sin() * u;
                out.push_str(&format!("{t},{},{},{}\n", v(0), v(1), v(2)));
            }
            out
        })
}

/// Keys whose value is null (other than `start_epoch_s`, null when a file has no timestamps).
fn nulls(v: &Value) -> Vec<String> {
    let mut out = Vec::new();
    if let Value::Object(m) = v {
        for (k, x) in m {
            match x {
                Value::Null if k != "start_epoch_s" => out.push(k.clone()),
                _ => out.extend(nulls(x)),
            }
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        let _ = assess_record(&text, Some("r.csv"), &default());
        let _ = open_record(&text, None, &default());
        let _ = assess_seat(&text, None, &text, None, &default());
    }

    #[test]
    fn csvish_text_never_panics(text in csvish(), column in prop::option::of("[a-z]{1,3}")) {
        let opts = RecordOptions { column, ..default() };
        let result = assess_record(&text, Some("r.csv"), &opts);
        if let Err(e) = &result {
            // the command line prints one line: no message may break it
            prop_assert!(!e.to_string().contains(['\n', '\r']), "{e}");
        }
        if let Ok(r) = result {
            let j: Value = serde_json::from_str(&r.to_json()).unwrap();
            prop_assert!(j.is_object());
            // serde writes a non-finite number as null: there must be none
            prop_assert!(nulls(&j).is_empty(), "{:?} in {j}", nulls(&j));
        }
        let _ = ridelab::road::MeasuredProfile::parse_csv(&text);
    }

    #[test]
    fn valid_records_give_finite_figures(text in record_text()) {
        match assess_record(&text, None, &default()) {
            Ok(r) => {
                let j: Value = serde_json::from_str(&r.to_json()).unwrap();
                prop_assert!(nulls(&j).is_empty(), "{:?} in {j}", nulls(&j));
                let av = f(&j, &["vibration_total_value"]);
                prop_assert!(av.is_finite() && av >= 0.0);
                for a in ["x", "y", "z"] {
                    for k in ["aw_rms", "vdv", "mtvv", "crest_factor", "peak"] {
                        let v = f(&j, &["axes", a, k]);
                        prop_assert!(v.is_finite() && v >= 0.0, "{a}.{k} = {v}");
                    }
                }
                let o = open_record(&text, None, &default()).unwrap();
                prop_assert_eq!(o.report, r);
                for a in &o.series.axes {
                    for line in [&a.raw, &a.weighted, &a.running_rms] {
                        prop_assert!(line.len() <= PLOT_POINTS);
                        prop_assert!(line.iter().all(|p| p[0].is_finite() && p[1].is_finite()));
                    }
                }
            }
            Err(e) => prop_assert!(!e.message.is_empty()),
        }
    }
}
