//! Argument parsing and the subcommands of the `ridelab` binary (native only: files, stdout).

use std::fmt::Write as _;
use std::io::Write;

use crate::analysis::comfort::Comfort;
use crate::analysis::modes::Modes;
use crate::error::{InputError, parse_number};
use crate::model::assembly::Assembly;
use crate::model::vehicle::{DOF_NAMES, Vehicle};
use crate::pipeline::response::RunSummary;
use crate::pipeline::scenario::Scenario;
use crate::pipeline::study::{Report, paper_study, simulate};
use crate::road::RoadSpec;

/// Usage text.
pub const USAGE: &str = "\
usage: ridelab <command> [options]

commands:
  simulate [--road NAME] [--road-file FILE.csv] [--speed KMH] [--dt S] [--duration S]
           [--set name=value]... [--params FILE.json] [--out FILE.csv|-]
  report   [--format table|json|markdown] [--dt S] [--set name=value]... [--params FILE.json]
  comfort  FILE.csv [--column NAME] [--json]
  modes    [--json] [--set name=value]... [--params FILE.json]
  params   [--set name=value]... [--params FILE.json]
  tune     [--road NAME] [--speed KMH | --paper-speeds] [--metric vdv|aw|mtvv|peak] [--grid N]
           [--travel-limit M] [--combine worst|mean] [--json] [--set name=value]... [--params FILE.json]
  frf      [--speed KMH] [--fmin HZ] [--fmax HZ] [--points N] [--json] [--set name=value]...

roads: paper1 paper2 bump pothole step sine iso8608 measured (with --road-file)
";

/// Runs the command line `args` (without the program name), writing results to `out`.
pub fn run<W: Write>(args: &[String], out: &mut W) -> Result<(), InputError> {
    let Some((cmd, rest)) = args.split_first() else {
        return Err(InputError::new(
            "command",
            "missing (simulate, report, comfort, modes, params, tune, frf; see 'ridelab help')",
        ));
    };
    match cmd.as_str() {
        "simulate" => cmd_simulate(rest, out),
        "report" => cmd_report(rest, out),
        "comfort" => cmd_comfort(rest, out),
        "modes" => cmd_modes(rest, out),
        "params" => cmd_params(rest, out),
        "tune" => cmd_tune(rest, out),
        "frf" => cmd_frf(rest, out),
        "help" | "--help" | "-h" => write_out(out, USAGE),
        other => Err(InputError::new(
            "command",
            format!(
                "unknown command '{other}' (simulate, report, comfort, modes, params, tune, frf; see 'ridelab help')"
            ),
        )),
    }
}

fn write_out<W: Write>(out: &mut W, text: &str) -> Result<(), InputError> {
    match out.write_all(text.as_bytes()) {
        // A closed pipe (`ridelab report | head`) is the reader's choice, not an error.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => r.map_err(|e| InputError::new("output", e.to_string())),
    }
}

/// Parsed options: flags with values, `--set` pairs in order, positionals.
#[derive(Debug, Default)]
struct Opts {
    values: Vec<(String, String)>,
    sets: Vec<(String, String)>,
    flags: Vec<String>,
    positional: Vec<String>,
}

impl Opts {
    fn parse(args: &[String], with_value: &[&str], bare: &[&str]) -> Result<Self, InputError> {
        let mut o = Opts::default();
        let mut it = args.iter();
        while let Some(a) = it.next() {
            if let Some(name) = a.strip_prefix("--") {
                let (name, inline) = match name.split_once('=') {
                    Some((n, v)) => (n, Some(v.to_owned())),
                    None => (name, None),
                };
                if bare.contains(&name) {
                    o.flags.push(name.to_owned());
                    continue;
                }
                if name != "set" && !with_value.contains(&name) {
                    return Err(InputError::new(format!("--{name}"), "unknown option"));
                }
                let value = match inline {
                    Some(v) => v,
                    None => it
                        .next()
                        .cloned()
                        .ok_or_else(|| InputError::new(format!("--{name}"), "needs a value"))?,
                };
                if name == "set" {
                    let (k, v) = value.split_once('=').ok_or_else(|| {
                        InputError::new("--set", format!("expected name=value, got '{value}'"))
                    })?;
                    o.sets.push((k.trim().to_owned(), v.trim().to_owned()));
                } else {
                    o.values.push((name.to_owned(), value));
                }
            } else {
                o.positional.push(a.clone());
            }
        }
        Ok(o)
    }

    fn value(&self, name: &str) -> Option<&str> {
        self.values
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }

    fn flag(&self, name: &str) -> bool {
        self.flags.iter().any(|f| f == name)
    }
}

fn read_file(path: &str, field: &str) -> Result<String, InputError> {
    std::fs::read_to_string(path)
        .map_err(|e| InputError::new(field, format!("cannot read '{path}': {e}")))
}

/// Applies `--params FILE`, `--road`, `--road-file`, `--speed`, `--dt`, `--duration` and
/// the `--set` pairs (vehicle parameters first by name, else scenario/road settings).
fn setup(o: &Opts) -> Result<(Vehicle, Scenario), InputError> {
    let mut vehicle = match o.value("params") {
        Some(path) => Vehicle::from_json(&read_file(path, "--params")?)
            .map_err(|e| InputError::new(format!("{path}: {}", e.field), e.message))?,
        None => Vehicle::paper(),
    };
    let mut sc = Scenario::default();
    if let Some(path) = o.value("road-file") {
        let text = read_file(path, "--road-file")?;
        sc.road = RoadSpec::with_csv(&text)
            .map_err(|e| InputError::new(format!("{path}: {}", e.field), e.message))?;
        if let Some(r) = o.value("road")
            && r != "measured"
        {
            return Err(InputError::new(
                "--road",
                format!("'{r}' conflicts with --road-file (a measured road)"),
            ));
        }
    } else if let Some(r) = o.value("road") {
        if r == "measured" {
            return Err(InputError::new(
                "--road",
                "measured needs --road-file FILE.csv",
            ));
        }
        sc.set("road", r)?;
    }
    for (flag, name) in [
        ("speed", "speed_kmh"),
        ("dt", "dt"),
        ("duration", "duration"),
    ] {
        if let Some(v) = o.value(flag) {
            sc.set(name, v)
                .map_err(|e| InputError::new(format!("--{flag}"), e.message))?;
        }
    }
    for (k, v) in &o.sets {
        if set_contact_temporary(&mut vehicle, k, v)? {
            continue;
        }
        if Vehicle::is_parameter(k) {
            vehicle.set(k, parse_number(k, v)?)?;
        } else if k == "road" && v == "measured" {
            return Err(InputError::new(
                "road",
                "measured needs --road-file FILE.csv",
            ));
        } else if sc.is_setting(k) {
            sc.set(k, v)?;
        } else {
            return Err(InputError::new(
                k.as_str(),
                format!(
                    "unknown parameter or setting for road '{}' (vehicle: {}; scenario: road, speed_kmh, dt, duration, gamma, beta; road: {})",
                    sc.road.name(),
                    crate::model::vehicle::PARAMETERS
                        .iter()
                        .map(|p| p.name)
                        .collect::<Vec<_>>()
                        .join(", "),
                    sc.road.setting_names().join(", ")
                ),
            ));
        }
    }
    Ok((vehicle, sc))
}

/// TEMPORARY (physics branch, until the lead's typed settings take these names): applies
/// `--set` for the contact settings `tyre_contact` (`linear` | `liftoff`), `seat_stroke`,
/// `susp_stroke` (metres, or `none`), `k_seat_stop`, `k_susp_stop` (N/m). Returns whether
/// `name` was one of them.
fn set_contact_temporary(
    vehicle: &mut Vehicle,
    name: &str,
    value: &str,
) -> Result<bool, InputError> {
    use crate::model::contact::TyreContact;
    let mut c = vehicle.contact;
    let stroke = |v: &str| -> Result<Option<f64>, InputError> {
        if v.trim().eq_ignore_ascii_case("none") {
            Ok(None)
        } else {
            Ok(Some(parse_number(name, v)?))
        }
    };
    match name {
        "tyre_contact" => c.tyre_contact = TyreContact::from_name(value)?,
        "seat_stroke" => c.seat_stroke = stroke(value)?,
        "susp_stroke" => c.susp_stroke = stroke(value)?,
        "k_seat_stop" => c.k_seat_stop = parse_number(name, value)?,
        "k_susp_stop" => c.k_susp_stop = parse_number(name, value)?,
        _ => return Ok(false),
    }
    c.validate()?;
    vehicle.contact = c;
    Ok(true)
}

/// The options that set up a run (see [`setup`]).
const RUN_OPTIONS: [&str; 6] = ["road", "road-file", "speed", "dt", "duration", "params"];

fn no_positional(o: &Opts) -> Result<(), InputError> {
    match o.positional.first() {
        Some(p) => Err(InputError::new(p.as_str(), "unexpected argument")),
        None => Ok(()),
    }
}

fn cmd_simulate<W: Write>(args: &[String], out: &mut W) -> Result<(), InputError> {
    let o = Opts::parse(args, &[&RUN_OPTIONS[..], &["out"]].concat(), &[])?;
    no_positional(&o)?;
    let (vehicle, sc) = setup(&o)?;
    let (_, response, summary) = simulate(&vehicle, &sc)?;
    for w in &summary.warnings {
        eprintln!("ridelab: warning: {w}");
    }
    let io_err = |e: std::io::Error| InputError::new("--out", e.to_string());
    match o.value("out") {
        // A closed pipe (`ridelab simulate | head`) is the reader's choice, not an error.
        None | Some("-") => match response.write_csv(&mut *out) {
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
            r => r.map_err(io_err),
        },
        Some(path) => {
            let f = std::fs::File::create(path)
                .map_err(|e| InputError::new("--out", format!("cannot create '{path}': {e}")))?;
            response
                .write_csv(std::io::BufWriter::new(f))
                .map_err(io_err)
        }
    }
}

fn cmd_report<W: Write>(args: &[String], out: &mut W) -> Result<(), InputError> {
    let o = Opts::parse(args, &["format", "dt", "params"], &[])?;
    no_positional(&o)?;
    let (vehicle, _) = setup(&Opts {
        values: o
            .values
            .iter()
            .filter(|(n, _)| n == "params")
            .cloned()
            .collect(),
        sets: o.sets.clone(),
        ..Opts::default()
    })?;
    let dt = match o.value("dt") {
        None | Some("auto") => None,
        Some(v) => Some(crate::error::require_positive(
            "--dt",
            parse_number("--dt", v)?,
        )?),
    };
    let format = o.value("format").unwrap_or("table");
    if !["json", "table", "markdown"].contains(&format) {
        return Err(InputError::new(
            "--format",
            format!("unknown format '{format}' (table, json, markdown)"),
        ));
    }
    let report = paper_study(&vehicle, dt)?;
    let text = match format {
        "json" => serde_json::to_string_pretty(&report)
            .map_err(|e| InputError::new("report", e.to_string()))?,
        "markdown" => report_table(&report, true),
        _ => report_table(&report, false),
    };
    write_out(out, &text)?;
    write_out(out, "\n")
}

/// The report as a text or Markdown table, one line per road and speed.
pub fn report_table(report: &Report, markdown: bool) -> String {
    let cols: [(&str, &str); 15] = [
        ("road", ""),
        ("km/h", ""),
        ("seat mm", "x_seat"),
        ("body mm", "x_body"),
        ("pitch °", "x_pitch"),
        ("roll °", "x_roll"),
        ("a_seat m/s²", "a_seat"),
        ("a_body m/s²", "a_body"),
        ("f_seat N", "f_seat"),
        ("f_body N", "f_body"),
        ("m_pitch N·m", "m_pitch"),
        ("a_w m/s²", ""),
        ("VDV m/s^1.75", ""),
        ("class (a_w)", ""),
        ("paper's peak class", ""),
    ];
    // Beyond the paper: time off the road per wheel with lift-off tyres, stop figures with
    // strokes. The paper's linear table stays as it was.
    let liftoff = report.contact.tyre_contact == crate::model::contact::TyreContact::Liftoff;
    let stops = report.contact.seat_stroke.is_some() || report.contact.susp_stroke.is_some();
    let mut header: Vec<&str> = cols.iter().map(|c| c.0).collect();
    if liftoff {
        header.extend(["air fl s", "air rl s", "air fr s", "air rr s"]);
    }
    if stops {
        header.extend(["stop hits", "max stop N"]);
    }
    let mut rows: Vec<Vec<String>> = Vec::new();
    for r in &report.runs {
        let pk = |n: &str| r.peaks.get(n).map_or(f64::NAN, |p| p.value);
        let c = &r.seat_comfort;
        let mut extra = Vec::new();
        if liftoff {
            extra.extend((0..4).map(|i| format!("{:.4}", r.airborne_s.get(i))));
        }
        if stops {
            extra.push(r.end_stop_hits.to_string());
            extra.push(format!("{:.0}", r.max_stop_force_n));
        }
        rows.push(vec![
            r.road.clone(),
            format!("{:.0}", r.speed_kmh),
            format!("{:.2}", pk("x_seat") * 1e3),
            format!("{:.2}", pk("x_body") * 1e3),
            format!("{:.3}", pk("x_pitch").to_degrees()),
            format!("{:.4}", pk("x_roll").to_degrees()),
            format!("{:.3}", pk("a_seat")),
            format!("{:.3}", pk("a_body")),
            format!("{:.1}", pk("f_seat")),
            format!("{:.1}", pk("f_body")),
            format!("{:.1}", pk("m_pitch")),
            format!("{:.3}", c.aw_rms),
            format!("{:.3}", c.vdv),
            c.class.label().to_owned(),
            c.peak_class.label().to_owned(),
        ]);
        if let Some(row) = rows.last_mut() {
            row.extend(extra);
        }
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "RideLab — the paper's study (peak |value| of each quantity; seat comfort per ISO 2631-1)"
    );
    if !report.contact.is_linear() {
        let c = &report.contact;
        let stroke = |x: Option<f64>| x.map_or_else(|| "none".to_owned(), |v| format!("{v} m"));
        let _ = writeln!(
            s,
            "tyre_contact = {}, seat_stroke = {} (k_seat_stop {} N/m), susp_stroke = {} (k_susp_stop {} N/m)",
            c.tyre_contact.name(),
            stroke(c.seat_stroke),
            c.k_seat_stop,
            stroke(c.susp_stroke),
            c.k_susp_stop
        );
    }
    let _ = writeln!(
        s,
        "natural frequencies (Hz): {}",
        report
            .natural_frequencies_hz
            .iter()
            .map(|f| format!("{f:.3}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let _ = writeln!(s);
    if markdown {
        let _ = writeln!(s, "| {} |", header.join(" | "));
        let _ = writeln!(s, "|{}", "---|".repeat(header.len()));
        for r in &rows {
            let _ = writeln!(s, "| {} |", r.join(" | "));
        }
    } else {
        let widths: Vec<usize> = (0..header.len())
            .map(|i| {
                rows.iter()
                    .map(|r| r[i].chars().count())
                    .chain([header[i].chars().count()])
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let line = |cells: Vec<&str>| {
            cells
                .iter()
                .zip(&widths)
                .map(|(c, w)| format!("{c:>w$}", w = *w))
                .collect::<Vec<_>>()
                .join("  ")
        };
        let _ = writeln!(s, "{}", line(header.clone()));
        for r in &rows {
            let _ = writeln!(s, "{}", line(r.iter().map(|c| c.as_str()).collect()));
        }
    }
    let warnings: Vec<String> = report
        .runs
        .iter()
        .flat_map(|r: &RunSummary| {
            r.warnings
                .iter()
                .map(move |w| format!("{} {:.0} km/h: {w}", r.road, r.speed_kmh))
        })
        .collect();
    if !warnings.is_empty() {
        let _ = writeln!(s, "\nwarnings:");
        for w in warnings {
            let _ = writeln!(s, "  {w}");
        }
    }
    s
}

fn cmd_comfort<W: Write>(args: &[String], out: &mut W) -> Result<(), InputError> {
    let o = Opts::parse(args, &["column"], &["json"])?;
    let path = match o.positional.as_slice() {
        [p] => p.as_str(),
        [] => {
            return Err(InputError::new(
                "FILE.csv",
                "missing: ridelab comfort FILE.csv",
            ));
        }
        [_, extra, ..] => return Err(InputError::new(extra.as_str(), "unexpected argument")),
    };
    let text = read_file(path, "FILE.csv")?;
    let column = o.value("column").unwrap_or("a");
    let (t, a) = read_record(&text, column)
        .map_err(|e| InputError::new(format!("{path}: {}", e.field), e.message))?;
    let c = Comfort::of_samples(&t, &a)
        .map_err(|e| InputError::new(format!("{path}: {}", e.field), e.message))?;
    let text = if o.flag("json") {
        serde_json::to_string_pretty(&c).map_err(|e| InputError::new("comfort", e.to_string()))?
    } else {
        let mut s = String::new();
        let _ = writeln!(s, "ISO 2631-1 (Wk) assessment of '{column}' in {path}");
        let _ = writeln!(s, "  samples          {}", a.len());
        let _ = writeln!(s, "  duration         {:.3} s", t[t.len() - 1] - t[0]);
        let _ = writeln!(
            s,
            "  a_w (r.m.s.)     {:.4} m/s²  ({})",
            c.aw_rms,
            c.class.label()
        );
        let _ = writeln!(s, "  MTVV (1 s)       {:.4} m/s²", c.mtvv);
        let _ = writeln!(s, "  VDV              {:.4} m/s^1.75", c.vdv);
        let _ = writeln!(s, "  crest factor     {:.2}", c.crest_factor);
        let _ = writeln!(
            s,
            "  peak |a|         {:.4} m/s²  (paper's reading: {})",
            c.peak,
            c.peak_class.label()
        );
        if let Some(w) = c.crest_warning() {
            let _ = writeln!(s, "  warning: {w}");
        }
        s
    };
    write_out(out, &text)
}

/// Reads columns `t` and `column` of a CSV record. With a header line the columns are
/// found by name (`t` or `time`); without one, the first two columns are t and a.
pub fn read_record(text: &str, column: &str) -> Result<(Vec<f64>, Vec<f64>), InputError> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let Some((first_no, first)) = lines.next() else {
        return Err(InputError::new("csv", "the file is empty"));
    };
    let cells: Vec<&str> = first.split(',').map(str::trim).collect();
    let has_header = cells.iter().any(|c| c.parse::<f64>().is_err());
    let (ti, ai, ncols) = if has_header {
        let find = |names: &[&str]| cells.iter().position(|c| names.contains(c));
        let ti = find(&["t", "time", "t_s"]).ok_or_else(|| {
            InputError::new(
                format!("csv line {first_no}"),
                "no time column 't' in the header",
            )
        })?;
        let ai = find(&[column]).ok_or_else(|| {
            InputError::new(
                "--column",
                format!("no column '{column}' in the header ({})", cells.join(", ")),
            )
        })?;
        (ti, ai, cells.len())
    } else {
        if column != "a" {
            return Err(InputError::new(
                "--column",
                format!("the file has no header line, so there is no column '{column}'"),
            ));
        }
        (0, 1, cells.len())
    };
    let mut t = Vec::new();
    let mut a = Vec::new();
    let data = if has_header {
        None
    } else {
        Some((first_no, first))
    };
    for (no, line) in data.into_iter().chain(lines) {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if cells.len() < ncols.min(ti.max(ai) + 1) || cells.len() <= ti.max(ai) {
            return Err(InputError::new(
                format!("csv line {no}"),
                format!("expected {ncols} columns, found {}", cells.len()),
            ));
        }
        let field = format!("csv line {no}");
        t.push(parse_number(&field, cells[ti])?);
        a.push(parse_number(&field, cells[ai])?);
    }
    if a.len() < 2 {
        return Err(InputError::new("csv", "need at least 2 samples"));
    }
    Ok((t, a))
}

fn cmd_modes<W: Write>(args: &[String], out: &mut W) -> Result<(), InputError> {
    let o = Opts::parse(args, &["params"], &["json"])?;
    no_positional(&o)?;
    let (vehicle, _) = setup(&o)?;
    let modes = Modes::of(&Assembly::new(&vehicle));
    let text = if o.flag("json") {
        serde_json::to_string_pretty(&modes).map_err(|e| InputError::new("modes", e.to_string()))?
    } else {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{:>4}  {:>10}  {:>10}  {:>8}  {:<18}  shape ({})",
            "mode",
            "f (Hz)",
            "f_d (Hz)",
            "ζ",
            "dominant motion",
            DOF_NAMES.join(", ")
        );
        for (i, m) in modes.modes.iter().enumerate() {
            let shape: Vec<String> = m.shape.iter().map(|x| format!("{x:+.4}")).collect();
            let _ = writeln!(
                s,
                "{:>4}  {:>10.4}  {:>10.4}  {:>8.4}  {:<18}  {}",
                i + 1,
                m.frequency_hz,
                m.damped_frequency_hz,
                m.damping_ratio,
                m.label,
                shape.join(" ")
            );
        }
        s
    };
    write_out(out, &text)
}

fn cmd_params<W: Write>(args: &[String], out: &mut W) -> Result<(), InputError> {
    let o = Opts::parse(args, &["params"], &[])?;
    no_positional(&o)?;
    let (vehicle, _) = setup(&o)?;
    write_out(out, &vehicle.to_json())?;
    write_out(out, "\n")
}

fn parse_count(field: &str, text: &str) -> Result<usize, InputError> {
    text.trim()
        .parse::<usize>()
        .map_err(|_| InputError::new(field, format!("'{text}' is not a whole number")))
}

fn cmd_tune<W: Write>(args: &[String], out: &mut W) -> Result<(), InputError> {
    use crate::analysis::tune::{Combine, Metric, TuneSettings, tune};
    let o = Opts::parse(
        args,
        &[
            &RUN_OPTIONS[..],
            &["metric", "grid", "travel-limit", "combine"],
        ]
        .concat(),
        &["json", "paper-speeds"],
    )?;
    no_positional(&o)?;
    let (vehicle, sc) = setup(&o)?;
    let mut settings = TuneSettings::default();
    if let Some(m) = o.value("metric") {
        settings.metric =
            Metric::from_name(m).map_err(|e| InputError::new("--metric", e.message))?;
    }
    if let Some(g) = o.value("grid") {
        settings.grid = parse_count("--grid", g)?;
    }
    if let Some(l) = o.value("travel-limit") {
        settings.travel_limit = parse_number("--travel-limit", l)?;
    }
    settings.combine = match o.value("combine") {
        None | Some("worst") => Combine::Worst,
        Some("mean") => Combine::Mean,
        Some(other) => {
            return Err(InputError::new(
                "--combine",
                format!("unknown '{other}' (worst, mean)"),
            ));
        }
    };
    let scenarios = if o.flag("paper-speeds") {
        if o.value("speed").is_some() {
            return Err(InputError::new("--speed", "conflicts with --paper-speeds"));
        }
        crate::pipeline::scenario::PAPER_SPEEDS_KMH
            .iter()
            .map(|&v| Scenario {
                speed_kmh: v,
                ..sc.clone()
            })
            .collect()
    } else {
        vec![sc]
    };
    let map = tune(&vehicle, scenarios, settings)?;
    let text = if o.flag("json") {
        serde_json::to_string(&map).map_err(|e| InputError::new("tune", e.to_string()))?
    } else {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "seat tuning map: {} over k_seat {:.0}–{:.0} N/m × c_seat {:.0}–{:.0} N·s/m ({} × {}), travel limit {} m",
            map.metric.name(),
            map.k_seat[0],
            map.k_seat[map.k_seat.len() - 1],
            map.c_seat[0],
            map.c_seat[map.c_seat.len() - 1],
            map.k_seat.len(),
            map.c_seat.len(),
            map.travel_limit
        );
        match map.best {
            Some(b) => {
                let _ = writeln!(
                    s,
                    "best allowed: k_seat = {:.0} N/m, c_seat = {:.0} N·s/m: {} = {:.4}, travel {:.1} mm",
                    b.k_seat,
                    b.c_seat,
                    map.metric.name(),
                    b.value,
                    b.travel * 1e3
                );
            }
            None => {
                let _ = writeln!(s, "no cell keeps the seat travel within the limit");
            }
        }
        s
    };
    write_out(out, &text)?;
    write_out(out, "\n")
}

fn cmd_frf<W: Write>(args: &[String], out: &mut W) -> Result<(), InputError> {
    let o = Opts::parse(
        args,
        &["speed", "fmin", "fmax", "points", "params"],
        &["json"],
    )?;
    no_positional(&o)?;
    let (vehicle, sc) = setup(&Opts {
        values: o
            .values
            .iter()
            .filter(|(n, _)| n == "params" || n == "speed")
            .cloned()
            .collect(),
        sets: o.sets.clone(),
        ..Opts::default()
    })?;
    let num = |flag: &str, default: f64| -> Result<f64, InputError> {
        o.value(flag)
            .map_or(Ok(default), |v| parse_number(&format!("--{flag}"), v))
    };
    let points = o
        .value("points")
        .map_or(Ok(200), |p| parse_count("--points", p))?;
    let r = crate::analysis::frf::frequency_response(
        &vehicle,
        sc.speed_kmh,
        num("fmin", 0.1)?,
        num("fmax", 30.0)?,
        points,
    )?;
    let text = if o.flag("json") {
        serde_json::to_string(&r).map_err(|e| InputError::new("frf", e.to_string()))?
    } else {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{:>10}  {:>12}  {:>12}  {:>14}  {:>18}",
            "f (Hz)", "|seat/road|", "|body/road|", "|pitch| rad/m", "Wk·seat accel /m"
        );
        for i in 0..r.freq_hz.len() {
            let _ = writeln!(
                s,
                "{:>10.4}  {:>12.5}  {:>12.5}  {:>14.5}  {:>18.4}",
                r.freq_hz[i], r.seat[i], r.body[i], r.pitch_rad_per_m[i], r.seat_weighted_accel[i]
            );
        }
        s
    };
    write_out(out, &text)?;
    write_out(out, "\n")
}
