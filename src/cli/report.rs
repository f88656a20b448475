//! `ridelab report`: the paper's study (both bump roads at the five speeds) as a table, JSON or
//! Markdown.

use crate::message::Message;
use std::fmt::Write as _;
use std::io::Write;

use crate::error::InputError;
use crate::model::contact::TyreContact;
use crate::pipeline::response::RunSummary;
use crate::pipeline::study::{Report, paper_study};
use crate::settings::{Key, Value};

use super::output::write_out;
use super::setup::VehicleArgs;

/// How the report is printed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Aligned text columns.
    Table,
    /// `{natural_frequencies_hz, runs: [...]}`, one entry per road and speed.
    Json,
    /// A Markdown table.
    Markdown,
}

fn parse_dt(text: &str) -> Result<Value, String> {
    Key::Dt.value(text).map_err(|e| e.to_string())
}

/// Options of `report`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
    /// Time step in s, or auto (the automatic step of each run).
    #[arg(long, allow_negative_numbers = true, value_name = "S|auto", value_parser = parse_dt)]
    pub dt: Option<Value>,
    /// The vehicle.
    #[command(flatten)]
    pub vehicle: VehicleArgs,
}

/// Runs the study with the vehicle and prints it.
pub fn run<W: Write>(a: &Args, out: &mut W) -> Result<(), InputError> {
    let s = a
        .vehicle
        .vehicle_only("the paper's study fixes the roads and the speeds (use --dt for the step)")?;
    let dt = match a.dt {
        None | Some(Value::Unset) => None,
        Some(v) => {
            let mut probe = s.clone();
            probe.set(Key::Dt, v)?;
            probe.scenario.dt
        }
    };
    let report = paper_study(&s.vehicle, dt)?;
    let text = match a.format {
        Format::Json => serde_json::to_string_pretty(&report)
            .map_err(|e| InputError::new("report", Message::verbatim(e.to_string())))?,
        Format::Markdown => report_table(&report, true),
        Format::Table => report_table(&report, false),
    };
    write_out(out, &text)?;
    write_out(out, "\n")
}

/// The report as a text or Markdown table, one line per road and speed, with the natural
/// frequencies above and the runs' warnings below.
pub fn report_table(report: &Report, markdown: bool) -> String {
    let (headers, rows) = study_rows(report);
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
    s.push_str(&render(&headers, &rows, markdown));
    s.push_str(&warnings_block(&report.runs));
    s
}

/// The column headers and one row of cells per run. Beyond the paper: the time off the road
/// per wheel with lift-off tyres, the end-stop figures with strokes; the paper's linear table
/// stays as it was.
fn study_rows(report: &Report) -> (Vec<&'static str>, Vec<Vec<String>>) {
    let liftoff = report.contact.tyre_contact == TyreContact::Liftoff;
    let stops = report.contact.seat_stroke.is_some() || report.contact.susp_stroke.is_some();
    let mut headers = vec![
        "road",
        "km/h",
        "seat mm",
        "body mm",
        "pitch °",
        "roll °",
        "a_seat m/s²",
        "a_body m/s²",
        "f_seat N",
        "f_body N",
        "m_pitch N·m",
        "a_w m/s²",
        "VDV m/s^1.75",
        "class (a_w)",
        "paper's peak class",
    ];
    if liftoff {
        headers.extend(["air fl s", "air rl s", "air fr s", "air rr s"]);
    }
    if stops {
        headers.extend(["stop hits", "max stop N"]);
    }
    let rows = report
        .runs
        .iter()
        .map(|r| {
            let pk = |n: &str| r.peaks.get(n).map_or(f64::NAN, |p| p.value);
            let c = &r.seat_comfort;
            let mut row = vec![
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
            ];
            if liftoff {
                row.extend((0..4).map(|i| format!("{:.4}", r.airborne_s.get(i))));
            }
            if stops {
                row.push(r.end_stop_hits.to_string());
                row.push(format!("{:.0}", r.max_stop_force_n));
            }
            row
        })
        .collect();
    (headers, rows)
}

/// A table of `rows` under `headers`: Markdown, or text columns right-aligned.
fn render(headers: &[&str], rows: &[Vec<String>], markdown: bool) -> String {
    let mut s = String::new();
    if markdown {
        let _ = writeln!(s, "| {} |", headers.join(" | "));
        let _ = writeln!(s, "|{}", "---|".repeat(headers.len()));
        for r in rows {
            let _ = writeln!(s, "| {} |", r.join(" | "));
        }
        return s;
    }
    let widths: Vec<usize> = (0..headers.len())
        .map(|i| {
            rows.iter()
                .map(|r| r[i].chars().count())
                .chain([headers[i].chars().count()])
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
    let _ = writeln!(s, "{}", line(headers.to_vec()));
    for r in rows {
        let _ = writeln!(s, "{}", line(r.iter().map(String::as_str).collect()));
    }
    s
}

/// The runs' warnings, each prefixed with its road and speed; empty without warnings.
fn warnings_block(runs: &[RunSummary]) -> String {
    let mut s = String::new();
    let warnings: Vec<String> = runs
        .iter()
        .flat_map(|r| {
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
