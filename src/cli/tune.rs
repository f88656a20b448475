//! `ridelab tune`: the seat-tuning map, a seat comfort metric over k_seat × c_seat.

use crate::message::Message;
use std::fmt::Write as _;
use std::io::Write;

use crate::analysis::tune::{Combine, Metric, TuneMap, TuneSettings};
use crate::error::InputError;
use crate::pipeline::scenario::{PAPER_SPEEDS_KMH, Scenario};
use crate::pipeline::tune::tune;

use super::output::write_out;
use super::setup::RunArgs;

fn parse_metric(text: &str) -> Result<Metric, String> {
    Metric::from_name(text).map_err(|e| e.message.to_string())
}

/// `MIN:MAX`, two numbers (checked as a range by [`TuneSettings::validate`]).
fn parse_range(text: &str) -> Result<(f64, f64), String> {
    crate::analysis::tune::parse_range("range", text).map_err(|e| e.message.to_string())
}

fn parse_combine(text: &str) -> Result<Combine, String> {
    Combine::from_name(text).map_err(|e| e.message.to_string())
}

/// Options of `tune`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// The scenario (and the vehicle whose seat is tuned).
    #[command(flatten)]
    pub run: RunArgs,
    /// Combine the paper's five speeds instead of one --speed.
    #[arg(long, conflicts_with = "speed")]
    pub paper_speeds: bool,
    /// The seat figure: vdv, aw, mtvv or peak.
    #[arg(long, value_name = "METRIC", value_parser = parse_metric, default_value = "vdv")]
    pub metric: Metric,
    /// The seat stiffness range searched, log-spaced (N/m).
    #[arg(long, value_name = "MIN:MAX", value_parser = parse_range, default_value = "2000:40000")]
    pub k_seat_range: (f64, f64),
    /// The seat damping range searched, log-spaced (N·s/m).
    #[arg(long, value_name = "MIN:MAX", value_parser = parse_range, default_value = "100:4000")]
    pub c_seat_range: (f64, f64),
    /// Cells per axis.
    #[arg(long, value_name = "N", default_value_t = TuneSettings::default().grid)]
    pub grid: usize,
    /// Largest allowed seat travel (m).
    #[arg(long, allow_negative_numbers = true, value_name = "M", default_value_t = TuneSettings::default().travel_limit)]
    pub travel_limit: f64,
    /// How several speeds combine: worst or mean.
    #[arg(long, value_name = "HOW", value_parser = parse_combine, default_value = "worst")]
    pub combine: Combine,
    /// JSON instead of a summary.
    #[arg(long)]
    pub json: bool,
}

/// Computes the map and prints it (JSON) or its best cell.
pub fn run<W: Write>(a: &Args, out: &mut W) -> Result<(), InputError> {
    let s = a.run.settings()?;
    let settings = TuneSettings {
        metric: a.metric,
        grid: a.grid,
        travel_limit: a.travel_limit,
        combine: a.combine,
        k_range: a.k_seat_range,
        c_range: a.c_seat_range,
    };
    let scenarios = if a.paper_speeds {
        PAPER_SPEEDS_KMH
            .iter()
            .map(|&v| Scenario {
                speed_kmh: v,
                ..s.scenario.clone()
            })
            .collect()
    } else {
        vec![s.scenario.clone()]
    };
    let map = tune(&s.vehicle, scenarios, settings)?;
    let text = if a.json {
        serde_json::to_string(&map)
            .map_err(|e| InputError::new("tune", Message::verbatim(e.to_string())))?
    } else {
        summary(&map)
    };
    write_out(out, &text)?;
    write_out(out, "\n")
}

fn summary(map: &TuneMap) -> String {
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
    if map.failed_cells > 0 {
        let _ = writeln!(
            s,
            "{} of {} cells refused (left blank); the first: {}",
            map.failed_cells,
            map.k_seat.len() * map.c_seat.len(),
            map.first_failure
                .as_ref()
                .map_or_else(|| "?".to_owned(), ToString::to_string)
        );
    }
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
            if b.edges.any() {
                let _ = writeln!(
                    s,
                    "on the grid's edge: {}, so the optimum may lie outside the grid (widen it with --k-seat-range / --c-seat-range)",
                    b.edges.describe()
                );
            }
        }
        None => {
            let _ = writeln!(s, "no cell keeps the seat travel within the limit");
        }
    }
    s
}
