//! Tests of the `ridelab` binary: every subcommand on good input, and every bad input
//! refused with exit code 2, one line on stderr naming the field, and no panic.

use std::path::PathBuf;
use std::process::{Command, Output};

fn ridelab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ridelab"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

fn ok(args: &[&str]) -> String {
    let o = ridelab(args);
    assert!(o.status.success(), "{args:?} failed: {}", stderr(&o));
    stdout(&o)
}

/// A scratch directory of its own for each test.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ridelab-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write(dir: &std::path::Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_owned()
}

/// The refusal contract: exit code 2, exactly one line on stderr that names `field`,
/// nothing on stdout, no panic.
fn refused(args: &[&str], field: &str) {
    let o = ridelab(args);
    let err = stderr(&o);
    assert_eq!(
        o.status.code(),
        Some(2),
        "{args:?}: exit {:?}, stderr {err}",
        o.status.code()
    );
    assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "{args:?}: stderr is not one line:\n{err}"
    );
    assert!(
        err.contains(field),
        "{args:?}: stderr does not name '{field}': {err}"
    );
    assert!(o.stdout.is_empty(), "{args:?}: wrote to stdout");
}

fn csv_rows(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn simulate_to_stdout_and_to_a_file() {
    let out = ok(&[
        "simulate",
        "--road",
        "paper2",
        "--speed",
        "90",
        "--dt",
        "0.001",
        "--duration",
        "1",
    ]);
    let (header, rows) = csv_rows(&out);
    assert_eq!(header.len(), 42);
    assert_eq!(header[0], "t");
    assert_eq!(header[1], "x_seat");
    assert_eq!(rows.len(), 1001);
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 42);
        assert!((r[0] - i as f64 * 1e-3).abs() < 1e-12);
    }
    let dir = scratch("simulate");
    let path = dir.join("out.csv");
    let p = path.to_str().unwrap();
    let o = ridelab(&[
        "simulate",
        "--speed",
        "120",
        "--set",
        "k_seat=9000",
        "--out",
        p,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(o.stdout.is_empty());
    let (header2, rows2) = csv_rows(&std::fs::read_to_string(&path).unwrap());
    assert_eq!(header2, header);
    // default duration: (17 m + 2.5 m)/(120/3.6 m/s) + 3 s
    let t_end = rows2.last().unwrap()[0];
    let want = 19.5 / (120.0 / 3.6) + 3.0;
    assert!(
        t_end >= want - 1e-9 && t_end < want + 0.01,
        "{t_end} vs {want}"
    );
    let seat_peak = rows2.iter().map(|r| r[1].abs()).fold(0.0, f64::max);
    assert!(seat_peak > 1e-3 && seat_peak < 0.02);
    // "-" is stdout
    let dash = ok(&[
        "simulate",
        "--road",
        "paper2",
        "--speed",
        "90",
        "--dt",
        "0.001",
        "--duration",
        "1",
        "--out",
        "-",
    ]);
    assert_eq!(dash, out);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn report_in_three_formats() {
    let json: serde_json::Value =
        serde_json::from_str(&ok(&["report", "--format", "json"])).unwrap();
    assert_eq!(json["natural_frequencies_hz"].as_array().unwrap().len(), 8);
    let runs = json["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 10);
    let seat60 = runs[0]["peaks"]["x_seat"].as_f64().unwrap();
    assert!(seat60 > 0.01 && seat60 < 0.02);

    let table = ok(&["report"]);
    assert_eq!(table, ok(&["report", "--format", "table"]));
    assert!(table.contains("natural frequencies (Hz)"));
    let lines: Vec<&str> = table
        .lines()
        .take_while(|l| !l.starts_with("warnings:"))
        .map(str::trim_start)
        .collect();
    assert_eq!(lines.iter().filter(|l| l.starts_with("paper1 ")).count(), 5);
    assert_eq!(lines.iter().filter(|l| l.starts_with("paper2 ")).count(), 5);
    // the seat peak of paper1 at 60 km/h, in mm with 2 decimals
    assert!(table.contains(&format!("{:.2}", seat60 * 1e3)), "{table}");

    let md = ok(&["report", "--format", "markdown"]);
    let rows: Vec<&str> = md.lines().filter(|l| l.starts_with('|')).collect();
    assert_eq!(rows.len(), 12, "header, separator and 10 runs:\n{md}");
    assert!(rows[1].starts_with("|---|"));
    assert!(rows[2].starts_with("| paper1 | 60 |"));
    // header and runs agree on their cells
    let ncell = rows[0].matches('|').count();
    assert!(
        rows[2..].iter().all(|r| r.matches('|').count() == ncell),
        "ragged table:\n{md}"
    );
}

#[test]
fn markdown_report_delimiter_row_matches_the_header() {
    let md = ok(&["report", "--format", "markdown", "--dt", "0.002"]);
    let rows: Vec<&str> = md.lines().filter(|l| l.starts_with('|')).collect();
    let cells = |r: &str| r.trim().trim_matches('|').split('|').count();
    assert_eq!(
        cells(rows[1]),
        cells(rows[0]),
        "delimiter row {} vs header {}",
        rows[1],
        rows[0]
    );
}

/// |Wk(j2πf)| from the four Annex A stages (MODEL.md), evaluated here with complex numbers.
fn wk(f: f64) -> f64 {
    use nalgebra::Complex;
    let tau = 2.0 * std::f64::consts::PI;
    let s = Complex::new(0.0, tau * f);
    let one = Complex::new(1.0, 0.0);
    let (w1, q1) = (tau * 0.4, 1.0 / 2f64.sqrt());
    let (w2, q2) = (tau * 100.0, 1.0 / 2f64.sqrt());
    let (w3, w4, q4) = (tau * 12.5, tau * 12.5, 0.63);
    let (w5, q5, w6, q6) = (tau * 2.37, 0.91, tau * 3.35, 0.91);
    let hh = s * s / (s * s + s * (w1 / q1) + w1 * w1);
    let hl = Complex::new(w2 * w2, 0.0) / (s * s + s * (w2 / q2) + w2 * w2);
    let ht = (one + s / w3) / (one + s / (q4 * w4) + s * s / (w4 * w4));
    let hs = (s * s + s * (w5 / q5) + w5 * w5) / (s * s + s * (w6 / q6) + w6 * w6);
    (hh * hl * ht * hs).norm()
}

#[test]
fn comfort_of_a_known_sine() {
    let dir = scratch("comfort");
    let (amp, f, dt, n) = (1.5, 4.0, 1e-3, 60_000);
    let mut csv = String::from("t,a\n");
    for i in 0..=n {
        let t = i as f64 * dt;
        csv.push_str(&format!(
            "{t},{}\n",
            amp * (2.0 * std::f64::consts::PI * f * t).sin()
        ));
    }
    let path = write(&dir, "sine.csv", &csv);
    let j: serde_json::Value = serde_json::from_str(&ok(&["comfort", &path, "--json"])).unwrap();
    let aw = amp / 2f64.sqrt() * wk(f);
    let got = j["aw_rms"].as_f64().unwrap();
    eprintln!("a_w = {got} vs A/√2·|Wk({f})| = {aw} (|Wk| = {})", wk(f));
    assert!((got / aw - 1.0).abs() < 5e-3, "a_w {got} vs {aw}");
    // a sine's VDV: (∫ (A_w sin)⁴ dt)^¼ = A_w (3T/8)^¼; MTVV ≈ a_w; crest ≈ √2
    let vdv = amp * wk(f) * (3.0 * 60.0 / 8.0f64).powf(0.25);
    assert!((j["vdv"].as_f64().unwrap() / vdv - 1.0).abs() < 1e-2, "{j}");
    assert!((j["mtvv"].as_f64().unwrap() / aw - 1.0).abs() < 3e-2, "{j}");
    // the samples straddle the crests: cos(2π·4 Hz·0.5 ms) = 0.99992
    assert!((j["peak"].as_f64().unwrap() / amp - 1.0).abs() < 1e-4);
    // the paper's reading classes the unweighted peak 1.5 m/s²: 1.25 … 2
    assert_eq!(j["peak_class"], "very uncomfortable");
    // a_w ≈ 1.03 m/s²: "uncomfortable" (0.8 … 1.25)
    assert_eq!(j["class"], "uncomfortable");
    // the text form, and a named column of a simulate CSV
    let text = ok(&["comfort", &path]);
    assert!(text.contains(&format!("{got:.4}")), "{text}");
    let sim = dir.join("sim.csv");
    ok(&["simulate", "--dt", "0.001", "--out", sim.to_str().unwrap()]);
    let seat: serde_json::Value = serde_json::from_str(&ok(&[
        "comfort",
        sim.to_str().unwrap(),
        "--column",
        "a_seat",
        "--json",
    ]))
    .unwrap();
    assert!(seat["aw_rms"].as_f64().unwrap() > 0.0);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn modes_text_and_json() {
    let text = ok(&["modes"]);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 9, "{text}");
    assert!(lines[1].trim_start().starts_with("1 "));
    let j: serde_json::Value = serde_json::from_str(&ok(&["modes", "--json"])).unwrap();
    let modes = j["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 8);
    let f: Vec<f64> = modes
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    assert!(f.windows(2).all(|w| w[0] <= w[1]));
    // a stiffer seat raises the seat mode
    let j2: serde_json::Value =
        serde_json::from_str(&ok(&["modes", "--json", "--set", "k_seat=30000"])).unwrap();
    let seat = |j: &serde_json::Value| {
        j["modes"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m["label"] == "seat")
            .map(|m| m["frequency_hz"].as_f64().unwrap())
    };
    assert!(seat(&j2).unwrap() > seat(&j).unwrap());
}

#[test]
fn params_round_trip() {
    let dir = scratch("params");
    let text = ok(&[
        "params",
        "--set",
        "k_seat=9000",
        "--set",
        "m_wheel_fl=55",
        "--set",
        "seat_from_left=0.75",
    ]);
    let j: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(j["k_seat"], 9000.0);
    assert_eq!(j["m_wheel_fl"], 55.0);
    assert_eq!(j["m_body"], 1500.0);
    let path = write(&dir, "car.json", &text);
    assert_eq!(ok(&["params", "--params", &path]), text);
    // the file drives the other commands too
    assert_ne!(ok(&["modes", "--params", &path]), ok(&["modes"]));
    let default = ok(&["params"]);
    let d: serde_json::Value = serde_json::from_str(&default).unwrap();
    assert_eq!(d["k_front"], 30000.0);
    assert_eq!(d["seat_from_left"], 0.4);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn bad_vehicle_and_scenario_inputs_are_refused() {
    refused(&["simulate", "--road", "motorway"], "road");
    refused(&["simulate", "--set", "k_spring=1"], "k_spring");
    refused(&["simulate", "--set", "k_seat=-1"], "k_seat");
    refused(&["simulate", "--set", "m_body=0"], "m_body");
    refused(&["simulate", "--set", "k_front=nan"], "k_front");
    refused(&["simulate", "--set", "k_front=abc"], "k_front");
    refused(&["simulate", "--speed", "0"], "speed");
    refused(&["simulate", "--speed", "-5"], "speed");
    refused(&["simulate", "--dt", "0"], "dt");
    refused(&["simulate", "--dt", "-1"], "dt");
    refused(&["simulate", "--duration", "0"], "duration");
    refused(&["simulate", "--dt", "1e-9"], "dt");
    refused(&["report", "--dt", "0"], "dt");
    refused(&["modes", "--set", "k_seat=-1"], "k_seat");
    refused(&["params", "--set", "m_body=0"], "m_body");
}

#[test]
fn bad_parameter_files_are_refused() {
    let dir = scratch("badparams");
    let malformed = write(&dir, "malformed.json", "{k_seat: 8000}");
    let truncated = write(
        &dir,
        "truncated.json",
        "{\"k_seat\": 8000,\n \"m_body\": 15",
    );
    let unknown = write(&dir, "unknown.json", "{\"k_seat\": 8000, \"k_sofa\": 1}");
    let string = write(&dir, "string.json", "{\"k_seat\": \"8000\"}");
    let negative = write(&dir, "negative.json", "{\"c_seat\": -3}");
    for cmd in ["simulate", "params"] {
        refused(&[cmd, "--params", &malformed], "parameters");
        refused(&[cmd, "--params", &truncated], "parameters");
        refused(&[cmd, "--params", &unknown], "k_sofa");
        refused(&[cmd, "--params", &string], "k_seat");
        refused(&[cmd, "--params", &negative], "c_seat");
        refused(&[cmd, "--params", "/nonexistent/car.json"], "--params");
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn bad_comfort_records_are_refused() {
    let dir = scratch("badcsv");
    let empty = write(&dir, "empty.csv", "");
    let truncated = write(&dir, "truncated.csv", "t,a\n0,1\n0.001,2\n0.002\n");
    let text = write(&dir, "text.csv", "t,a\n0,1\n0.001,abc\n0.002,3\n");
    let backwards = write(
        &dir,
        "backwards.csv",
        "t,a\n0,1\n0.002,2\n0.001,3\n0.003,1\n",
    );
    let repeated = write(&dir, "repeated.csv", "t,a\n0,1\n0.001,2\n0.001,3\n");
    let good = write(&dir, "good.csv", "t,a\n0,1\n0.001,2\n0.002,3\n");
    refused(&["comfort", &empty], "csv");
    refused(&["comfort", &truncated], "csv line 4");
    refused(&["comfort", &text], "csv line 3");
    refused(&["comfort", &backwards], "t[2]");
    refused(&["comfort", &repeated], "t[2]");
    refused(&["comfort", &good, "--column", "a_seat"], "--column");
    refused(&["comfort", &good, "--column"], "--column");
    refused(&["comfort", "/nonexistent/record.csv"], "FILE.csv");
    refused(&["comfort"], "FILE.csv");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn bad_options_and_formats_are_refused() {
    refused(&["simulate", "--bogus", "1"], "--bogus");
    refused(&["modes", "--fast"], "--fast");
    refused(&["simulate", "--speed"], "--speed");
    refused(&["simulate", "--set", "k_seat"], "--set");
    refused(&["report", "--format", "xml"], "--format");
}

#[test]
fn unknown_or_missing_command_is_refused_on_one_line() {
    refused(&["frobnicate"], "command");
    refused(&[], "command");
}

#[test]
fn report_with_tyres_that_leave_the_road_and_end_stops() {
    // the paper's table keeps its 15 columns
    let md = ok(&["report", "--format", "markdown"]);
    let header = md.lines().find(|l| l.starts_with("| road")).unwrap();
    assert_eq!(header.matches('|').count(), 16, "{header}");
    assert!(!header.contains("air"));

    let md = ok(&[
        "report",
        "--format",
        "markdown",
        "--set",
        "tyre_contact=liftoff",
    ]);
    let rows: Vec<&str> = md.lines().filter(|l| l.starts_with('|')).collect();
    assert_eq!(rows.len(), 12, "{md}");
    for col in ["air fl s", "air rl s", "air fr s", "air rr s"] {
        assert!(rows[0].contains(col), "{}", rows[0]);
    }
    assert!(!rows[0].contains("stop hits"));
    let ncell = rows[0].matches('|').count();
    assert!(rows[2..].iter().all(|r| r.matches('|').count() == ncell));
    assert!(md.contains("tyre_contact = liftoff"));
    // the front wheels of paper1 at 60 km/h are off the road for about 0.1 s
    let cells: Vec<&str> = rows[2].split('|').map(str::trim).collect();
    let air_fl: f64 = cells[16].parse().unwrap();
    assert!((0.08..0.12).contains(&air_fl), "{}", rows[2]);
    assert!(!md.contains("not physical"), "{md}");

    let table = ok(&[
        "report",
        "--set",
        "tyre_contact=liftoff",
        "--set",
        "seat_stroke=0.01",
    ]);
    assert!(
        table.contains("stop hits") && table.contains("max stop N"),
        "{table}"
    );
    assert!(table.contains("seat meets its end stop"), "{table}");

    let json: serde_json::Value = serde_json::from_str(&ok(&[
        "report",
        "--format",
        "json",
        "--set",
        "tyre_contact=liftoff",
        "--set",
        "susp_stroke=0.03",
    ]))
    .unwrap();
    assert_eq!(json["contact"]["tyre_contact"], "liftoff");
    let run = &json["runs"][0];
    assert_eq!(run["tyre_contact"], "liftoff");
    for w in ["wheel_fl", "wheel_rl", "wheel_fr", "wheel_rr"] {
        let total = run["airborne_s"][w].as_f64().unwrap();
        let sum: f64 = run["airborne_intervals"][w]
            .as_array()
            .unwrap()
            .iter()
            .map(|i| i[1].as_f64().unwrap() - i[0].as_f64().unwrap())
            .sum();
        assert!((total - sum).abs() < 1e-12, "{w}");
    }
    assert!(run["first_liftoff_s"].as_f64().unwrap() > 0.3);
    let mut hits = 0;
    for e in ["seat", "susp_fl", "susp_rl", "susp_fr", "susp_rr"] {
        hits += run["end_stops"][e]["hits"].as_u64().unwrap();
        assert!(run["end_stops"][e]["max_force_n"].is_number());
    }
    assert!(hits > 0);
    assert_eq!(run["end_stop_hits"].as_u64().unwrap(), hits);
    assert!(run["max_stop_force_n"].as_f64().unwrap() > 0.0);
    // paper2 at 60 km/h never lifts
    assert!(json["runs"][5]["first_liftoff_s"].is_null());

    // the linear run's airborne time is what its warnings say
    let lin: serde_json::Value =
        serde_json::from_str(&ok(&["report", "--format", "json"])).unwrap();
    let r0 = &lin["runs"][0];
    assert_eq!(r0["tyre_contact"], "linear");
    let w = r0["warnings"][0].as_str().unwrap();
    assert!(w.contains("set tyre_contact=liftoff"), "{w}");
    let air = r0["airborne_s"]["wheel_fl"].as_f64().unwrap();
    assert!(
        w.contains(&format!("({air:.4} s airborne in all)")),
        "{w} / {air}"
    );
}

#[test]
fn simulate_with_liftoff_keeps_the_csv_schema() {
    let csv = ok(&[
        "simulate",
        "--set",
        "tyre_contact=liftoff",
        "--dt",
        "1e-3",
        "--out",
        "-",
    ]);
    let mut lines = csv.lines();
    assert_eq!(lines.next().unwrap().split(',').count(), 42);
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 42);
        assert!(
            (r[0] - i as f64 * 1e-3).abs() < 1e-12,
            "rows stay on the grid"
        );
    }
    // off the road a tyre carries nothing: its dynamic force is its static load, the most
    // its column ever reads
    let col = 38; // force_tire_fl
    let max = rows.iter().map(|r| r[col]).fold(f64::MIN, f64::max);
    let at_max = rows.iter().filter(|r| r[col] == max).count();
    assert!(at_max > 50, "{at_max} rows carry the static load {max} N");
}

#[test]
fn bad_contact_settings_are_refused() {
    refused(&["report", "--set", "tyre_contact=sticky"], "tyre_contact");
    refused(&["simulate", "--set", "seat_stroke=0"], "seat_stroke");
    refused(&["simulate", "--set", "seat_stroke=-0.01"], "seat_stroke");
    refused(&["simulate", "--set", "susp_stroke=abc"], "susp_stroke");
    refused(&["simulate", "--set", "k_seat_stop=0"], "k_seat_stop");
    refused(&["simulate", "--set", "k_susp_stop=nan"], "k_susp_stop");
    // `none` clears a stroke
    ok(&[
        "params",
        "--set",
        "seat_stroke=0.01",
        "--set",
        "seat_stroke=none",
    ]);
}

/// [`refused`], and the stderr line.
fn refusal(args: &[&str], field: &str) -> String {
    refused(args, field);
    stderr(&ridelab(args))
}

#[test]
fn the_issues_steps_are_refused_not_panics() {
    // `--dt 1e-100 --duration 1e-100` panicked ("capacity overflow", exit 101).
    refused(
        &["simulate", "--dt", "1e-100", "--duration", "1e-100"],
        "dt",
    );
    // A step whose 1 s comfort window would hold 10⁹ samples.
    refused(&["simulate", "--dt", "1e-9", "--duration", "1e-4"], "dt");
    // A fixed step that steps over the bump: exit 0 and a flat response before.
    let err = refusal(
        &[
            "simulate",
            "--road",
            "bump",
            "--set",
            "bump_width=0.1",
            "--set",
            "bump_height=0.01",
            "--speed",
            "180",
            "--dt",
            "0.01",
        ],
        "dt",
    );
    assert!(
        err.contains("narrowest bump") && err.contains("4.000e-5"),
        "{err}"
    );
}

#[test]
fn simulate_streams_its_rows_and_warns_of_a_coarse_step() {
    let dir = scratch("stream");
    let out = dir.join("bump.csv");
    let o = ridelab(&[
        "simulate",
        "--road",
        "bump",
        "--set",
        "bump_width=0.1",
        "--set",
        "bump_height=0.01",
        "--speed",
        "180",
        "--dt",
        "0.001",
        "--duration",
        "0.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains(
            "ridelab: warning: dt = 0.001 s takes only 2.0 steps over the road's narrowest bump"
        ),
        "{err}"
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with("t,x_seat,"), "{}", lines[0]);
    assert_eq!(lines.len(), 1 + 501, "header and 501 rows (0.5 s at 1 ms)");
    // The same rows as the stored response's CSV: streaming changes nothing but memory.
    let o = ridelab(&[
        "simulate",
        "--road",
        "bump",
        "--set",
        "bump_width=0.1",
        "--set",
        "bump_height=0.01",
        "--speed",
        "180",
        "--dt",
        "0.001",
        "--duration",
        "0.5",
    ]);
    assert_eq!(stdout(&o), csv, "stdout and --out alike");
    let mut s = ridelab::settings::Settings::default();
    s.apply_query(
        "road=bump&bump_width=0.1&bump_height=0.01&speed_kmh=180&dt=0.001&duration=0.5",
        ridelab::limits::CLI,
    );
    let (_, resp, _) = ridelab::pipeline::study::simulate(&s.vehicle, &s.scenario).unwrap();
    assert_eq!(resp.to_csv(), csv);
    // the bump is in the road column: not stepped over
    let road_fl = lines[1..]
        .iter()
        .map(|l| l.split(',').nth(25).unwrap().parse::<f64>().unwrap())
        .fold(0.0, f64::max);
    assert!(road_fl > 0.005, "{road_fl}");
    let _ = std::fs::remove_dir_all(dir);
}
