//! The README's command-line examples, run as written: each line of the `sh` block under
//! "## The command line" that starts with `ridelab` (`;` separates two commands, `>` sends the
//! output to a file), in a scratch folder holding the files the examples name — a measured road,
//! a phyphox export, Sensor Logger exports, a seat and its floor — written here in the apps'
//! formats. The one change: the tuning maps run on a 3 × 3 grid (`--grid 32` would take minutes
//! in a debug build).

#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The example lines of the README's command-line section.
fn readme_examples() -> Vec<String> {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("README.md");
    let section = readme
        .split("\n## The command line\n")
        .nth(1)
        .expect("a '## The command line' section");
    let block = section
        .split("```sh\n")
        .nth(1)
        .and_then(|b| b.split("\n```").next())
        .expect("an sh block in the section");
    block
        .lines()
        .map(|l| match l.find(" #") {
            Some(i) => l[..i].trim(),
            None => l.trim(),
        })
        .filter(|l| l.starts_with("ridelab "))
        .map(str::to_owned)
        .collect()
}

/// Shell words: spaces separate, double quotes group.
fn words(command: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut word = String::new();
    let (mut quoted, mut any) = (false, false);
    for c in command.chars() {
        match c {
            '"' => {
                quoted = !quoted;
                any = true;
            }
            ' ' if !quoted => {
                if any {
                    out.push(std::mem::take(&mut word));
                    any = false;
                }
            }
            c => {
                word.push(c);
                any = true;
            }
        }
    }
    assert!(!quoted, "unbalanced quotes in {command:?}");
    if any {
        out.push(word);
    }
    out
}

/// A sine of `amp` at `freq`.
fn sine(amp: f64, freq: f64, t: f64) -> f64 {
    amp * (2.0 * PI * freq * t).sin()
}

/// Sensor Logger (`time` in ns since 1970, `seconds_elapsed`, then z, y, x) at 100 Hz for
/// 10 s from `epoch_ns`, the axes given as functions of time.
fn sensor_logger(epoch_ns: i64, axes: impl Fn(f64) -> [f64; 3]) -> String {
    let mut s = String::from("time,seconds_elapsed,z,y,x\n");
    for i in 0..=1000 {
        let t = f64::from(i) / 100.0;
        let [x, y, z] = axes(t);
        let ns = epoch_ns + i64::from(i) * 10_000_000;
        let _ = writeln!(s, "{ns},{t},{z},{y},{x}");
    }
    s
}

/// The files the examples name.
fn fixtures(dir: &Path) {
    let write = |name: &str, text: String| std::fs::write(dir.join(name), text).unwrap();
    // A measured road: a 30 mm bump under the left wheels at 20 m.
    let mut road = String::from("x,z_left,z_right\n");
    for i in 0..=1200 {
        let x = f64::from(i) * 0.05;
        let z = if (20.0..20.5).contains(&x) {
            0.015 * (1.0 - (2.0 * PI * (x - 20.0) / 0.5).cos())
        } else {
            0.0
        };
        let _ = writeln!(road, "{x},{z},0");
    }
    write("measured.csv", road);
    // phyphox "Acceleration (with g)", 200 Hz for 10 s, quoted headers with units.
    let mut phyphox = String::from(
        "\"Time (s)\",\"Acceleration x (m/s^2)\",\"Acceleration y (m/s^2)\",\
         \"Acceleration z (m/s^2)\",\"Absolute acceleration (m/s^2)\"\n",
    );
    for i in 0..=2000 {
        let t = f64::from(i) / 200.0;
        let (x, y, z) = (
            sine(0.3, 2.0, t),
            sine(0.2, 3.0, t),
            9.81 + sine(0.5, 5.0, t),
        );
        let abs = (x * x + y * y + z * z).sqrt();
        let _ = writeln!(phyphox, "{t:.9E},{x:.9E},{y:.9E},{z:.9E},{abs:.9E}");
    }
    write("Raw Data.csv", phyphox);
    let epoch = 1_765_000_000_000_000_000_i64;
    let floor = |t: f64| [sine(0.2, 2.0, t), sine(0.1, 3.0, t), sine(0.8, 4.0, t)];
    write("Accelerometer.csv", sensor_logger(epoch, floor));
    write("floor.csv", sensor_logger(epoch, floor));
    write(
        "seat.csv",
        sensor_logger(epoch, |t| floor(t).map(|a| 0.7 * a)),
    );
    // Two phones on a seat (`ridelab seat --floor … --seat …`): 2 min at 100 Hz, the floor a
    // flat-spectrum multisine (0.5–20 Hz every 0.05 Hz), the seat pan its exact steady
    // response through a 1-DOF seat of f_n 1.8 Hz, ζ 0.3.
    let (mut ride_floor, mut ride_seat) = (String::from("t,a\n"), String::from("t,a\n"));
    let tones: Vec<(f64, f64, f64, f64)> = (10..=400)
        .map(|k| {
            let f = f64::from(k) * 0.05;
            let phase = 2.0 * PI * ((f64::from(k) * 0.618_034).fract());
            let r = f / 1.8;
            let (nr, ni, dr, di) = (1.0, 0.6 * r, 1.0 - r * r, 0.6 * r);
            let d = dr * dr + di * di;
            let (tr, ti) = ((nr * dr + ni * di) / d, (ni * dr - nr * di) / d);
            (f, phase, tr.hypot(ti), ti.atan2(tr))
        })
        .collect();
    for i in 0..=12_000 {
        let t = f64::from(i) / 100.0;
        let (mut a, mut b) = (0.0, 0.0);
        for &(f, p, g, q) in &tones {
            a += 0.05 * (2.0 * PI * f * t + p).sin();
            b += 0.05 * g * (2.0 * PI * f * t + p + q).sin();
        }
        let _ = writeln!(ride_floor, "{t},{a}");
        let _ = writeln!(ride_seat, "{t},{b}");
    }
    write("ride_floor.csv", ride_floor);
    write("ride_seat.csv", ride_seat);
    // Upright in a holder: gravity on y, the car's vertical.
    write(
        "TotalAcceleration.csv",
        sensor_logger(epoch, |t| {
            [
                sine(0.2, 2.0, t),
                9.81 + sine(0.6, 4.0, t),
                sine(0.3, 1.5, t),
            ]
        }),
    );
}

/// Runs one command of an example line in `dir`; returns what it wrote (stdout, or the file
/// after `>`).
fn run(dir: &Path, command: &str) -> String {
    let mut args = words(command);
    assert_eq!(args.remove(0), "ridelab", "{command}");
    run_args(dir, args, command)
}

/// `ridelab ARGS` in `dir` (`command` names it in messages).
fn run_args(dir: &Path, mut args: Vec<String>, command: &str) -> String {
    let redirect = args.iter().position(|a| a == ">").map(|i| {
        let target = args.split_off(i)[1].clone();
        // An absolute target (a system folder) lands in the scratch folder under its name.
        dir.join(Path::new(&target).file_name().unwrap())
    });
    if args[0] == "tune" || (args[0] == "seat" && args.iter().any(|a| a == "--tune")) {
        match args.iter().position(|a| a == "--grid") {
            Some(i) => args[i + 1] = "3".into(),
            None => args.extend(["--grid".into(), "3".into()]),
        }
    }
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_ridelab"))
        .args(&args)
        .current_dir(dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "README example `{command}` failed ({:?}): {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8(out.stdout).expect("UTF-8 output");
    match redirect {
        Some(path) => {
            std::fs::write(&path, &stdout).unwrap();
            stdout
        }
        None => stdout,
    }
}

fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ridelab-readme-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn the_readme_command_line_examples_run_as_written() {
    let lines = readme_examples();
    assert!(lines.len() >= 15, "examples found: {lines:#?}");
    let dir = scratch();
    fixtures(&dir);
    for line in &lines {
        for command in line.split("; ") {
            let printed = run(&dir, command);
            let args = words(command);
            let has = |flag: &str| args.iter().any(|a| a == flag);
            if let Some(i) = args.iter().position(|a| a == "--out") {
                let target = &args[i + 1];
                let csv = if target == "-" {
                    printed.clone()
                } else {
                    std::fs::read_to_string(dir.join(target)).expect(target)
                };
                let header = match (args[1].as_str(), has("--input")) {
                    ("seat", true) => "t,a\n",
                    ("seat", false) => "t,a_floor,a_seat,travel\n",
                    _ => "t,x_seat,x_body,",
                };
                assert!(
                    csv.starts_with(header) && csv.lines().count() > 100,
                    "`{command}`: {} lines",
                    csv.lines().count()
                );
            } else {
                assert!(!printed.trim().is_empty(), "`{command}` printed nothing");
            }
            if has("--json") {
                let v: serde_json::Value = serde_json::from_str(&printed)
                    .unwrap_or_else(|e| panic!("`{command}`: not JSON ({e})"));
                assert!(v.is_object(), "`{command}`");
            }
        }
    }
    // What the examples say they do.
    let comfort = |file: &str, extra: &[&str]| -> serde_json::Value {
        let mut args = vec!["comfort", file, "--json"];
        args.extend(extra);
        let what = format!("ridelab {}", args.join(" "));
        let args = args.into_iter().map(str::to_owned).collect();
        serde_json::from_str(&run_args(&dir, args, &what)).unwrap()
    };
    let phyphox = comfort("Raw Data.csv", &[]);
    assert_eq!(phyphox["source_format"], "phyphox", "{phyphox}");
    assert!(phyphox["axes"]["x"].is_object() && phyphox["axes"]["z"].is_object());
    let upright = comfort(
        "TotalAcceleration.csv",
        &["--vertical", "y", "--fore-aft", "z"],
    );
    // The phone's y is the car's vertical (Wk), its z the fore-aft (Wd), as the comment says;
    // y holds gravity, and the 0.6 m/s² at 4 Hz on it gives the largest a_w.
    let axis = |name: &str, key: &str| upright["axes"][name][key].clone();
    assert_eq!(axis("y", "role"), "vertical", "{upright}");
    assert_eq!(axis("y", "weighting"), "Wk");
    assert_eq!(axis("z", "role"), "fore-aft");
    assert_eq!(axis("x", "role"), "lateral");
    let aw = |name: &str| axis(name, "aw_rms").as_f64().unwrap();
    assert!(aw("y") > aw("x") && aw("y") > aw("z"), "{upright}");
    assert!((axis("y", "offset_removed").as_f64().unwrap() - 9.81).abs() < 1e-9);
    let car: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("car.json")).unwrap()).unwrap();
    assert_eq!(
        car["k_seat"], 8000.0,
        "the paper's seat in `ridelab params > car.json`"
    );
    seat_examples_say_what_they_do(&dir);
    let completion = std::fs::read_to_string(dir.join("ridelab")).unwrap();
    assert!(completion.contains("ridelab") && completion.contains("simulate"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// What the `ridelab seat` examples say: the two-phone pair identifies the seat it was made
/// from; the worked example's softer seat isolates EM1 where the paper's amplifies it.
fn seat_examples_say_what_they_do(dir: &Path) {
    // The two-phone example identifies the seat the records were made from.
    let ride = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec![
            "seat",
            "--floor",
            "ride_floor.csv",
            "--seat",
            "ride_seat.csv",
            "--json",
        ];
        args.extend(extra);
        let what = format!("ridelab {}", args.join(" "));
        serde_json::from_str(&run_args(
            dir,
            args.into_iter().map(str::to_owned).collect(),
            &what,
        ))
        .unwrap()
    };
    let id = ride(&[]);
    let f_n = id["identified"]["f_n_hz"].as_f64().unwrap();
    let zeta = id["identified"]["zeta"].as_f64().unwrap();
    assert!(
        (f_n / 1.8 - 1.0).abs() < 0.02 && (zeta / 0.3 - 1.0).abs() < 0.1,
        "{f_n} {zeta}"
    );
    // The softer, better damped seat of the worked example isolates EM1, the paper's amplifies.
    let seat = |extra: &[&str]| -> f64 {
        let mut args = vec!["seat", "--floor", "em1.csv", "--json"];
        args.extend(extra);
        let what = format!("ridelab {}", args.join(" "));
        let v: serde_json::Value = serde_json::from_str(&run_args(
            dir,
            args.into_iter().map(str::to_owned).collect(),
            &what,
        ))
        .unwrap();
        v["seat_percent"].as_f64().unwrap()
    };
    assert!(seat(&[]) > 100.0 && seat(&["--set", "k_seat=4000", "--set", "c_seat=800"]) < 100.0);
}
