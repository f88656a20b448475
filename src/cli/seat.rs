//! `ridelab seat`: the seat on a measured floor — the prediction (`--floor`), the seat
//! identified from a floor + seat pair (`--seat`), the standard inputs (`--input`), and the
//! tuning map on a floor (`--tune`).

use crate::message::Message;
use std::fmt::Write as _;
use std::io::Write;
use std::path::PathBuf;

use crate::analysis::record::{Axis, RecordOptions};
use crate::analysis::tune::TuneSettings;
use crate::error::InputError;
use crate::seat::inputs;
use crate::seat::report::{history, history_csv};
use crate::seat::tune::{Domain, FloorMetric, FloorTuneMap, tune_on_floor_in};
use crate::seat::{Floor, InputClass, RecordText, SeatColumn, SeatReport, seat_on_floor};

use super::output::{in_file, read_file, write_out};
use super::setup::VehicleArgs;
use crate::msg;

fn parse_vertical(text: &str) -> Result<Axis, String> {
    Axis::parse("--vertical", text).map_err(|e| e.message.to_string())
}

fn parse_input(text: &str) -> Result<InputClass, String> {
    InputClass::from_name("--input", text).map_err(|e| e.message.to_string())
}

/// `--domain`: `auto` (`None`: the frequency domain where it applies), `time` or `frequency`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DomainChoice(pub Option<Domain>);

fn parse_domain(text: &str) -> Result<DomainChoice, String> {
    match text.trim().to_ascii_lowercase().as_str() {
        "auto" => Ok(DomainChoice(None)),
        "time" => Ok(DomainChoice(Some(Domain::Time))),
        "frequency" => Ok(DomainChoice(Some(Domain::Frequency))),
        _ => Err(format!("unknown domain '{text}' (auto, time, frequency)")),
    }
}

fn parse_metric(text: &str) -> Result<FloorMetric, String> {
    FloorMetric::from_name(text).map_err(|e| e.message.to_string())
}

/// `MIN:MAX`, two numbers (checked as a range by [`TuneSettings::validate`]).
fn parse_range(text: &str) -> Result<(f64, f64), String> {
    let (lo, hi) = text
        .split_once(':')
        .ok_or_else(|| format!("'{text}' is not MIN:MAX (e.g. 2000:40000)"))?;
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|_| format!("'{}' in '{text}' is not a number", t.trim()))
    };
    Ok((num(lo)?, num(hi)?))
}

/// Options of `seat`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// The floor record (any format `ridelab comfort` reads); its vertical axis drives the seat.
    #[arg(long, value_name = "FLOOR.csv", conflicts_with = "input")]
    pub floor: Option<PathBuf>,
    /// A seat-pan record of the same ride: adds the seat identified from the pair and SEAT measured.
    #[arg(long, value_name = "SEAT.csv", requires = "floor")]
    pub seat: Option<PathBuf>,
    /// A standard input as the floor: EM1 … EM9 (no EM7), IT1 … IT4, AG1 … AG3.
    #[arg(long, value_name = "CLASS", value_parser = parse_input)]
    pub input: Option<InputClass>,
    /// Length of the standard input (s).
    #[arg(long, value_name = "S", default_value_t = inputs::DEFAULT_DURATION_S, requires = "input")]
    pub duration: f64,
    /// Seed of the standard input.
    #[arg(long, value_name = "N", default_value_t = inputs::DEFAULT_SEED, requires = "input")]
    pub seed: u64,
    /// Sample rate of the standard input (Hz).
    #[arg(long, value_name = "HZ", default_value_t = inputs::DEFAULT_RATE_HZ, requires = "input")]
    pub rate: f64,
    /// With --input: write the standard input (CSV t,a) here; with --floor: the predicted
    /// time history (CSV t,a_floor,a_seat,travel).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// The seat-tuning map on the floor (k_seat × c_seat).
    #[arg(long, conflicts_with = "seat")]
    pub tune: bool,
    /// The map's figure: aw, vdv or seat (SEAT %).
    #[arg(long, value_name = "METRIC", value_parser = parse_metric, default_value = "aw", requires = "tune")]
    pub metric: FloorMetric,
    /// The seat stiffness range of the map, log-spaced (N/m).
    #[arg(long, value_name = "MIN:MAX", value_parser = parse_range, default_value = "2000:40000", requires = "tune")]
    pub k_seat_range: (f64, f64),
    /// The seat damping range of the map, log-spaced (N·s/m).
    #[arg(long, value_name = "MIN:MAX", value_parser = parse_range, default_value = "100:4000", requires = "tune")]
    pub c_seat_range: (f64, f64),
    /// How the map's cells are computed: auto (the frequency domain for a_w and SEAT of a seat
    /// without seat_stroke, by Parseval on the floor's transform; else the time domain), time,
    /// or frequency.
    #[arg(long, value_name = "auto|time|frequency", value_parser = parse_domain, default_value = "auto", requires = "tune")]
    pub domain: DomainChoice,
    /// Cells per axis of the map.
    #[arg(long, value_name = "N", default_value_t = TuneSettings::default().grid, requires = "tune")]
    pub grid: usize,
    /// Largest allowed travel (m) on the map when the seat has no seat_stroke.
    #[arg(long, allow_negative_numbers = true, value_name = "M", default_value_t = TuneSettings::default().travel_limit, requires = "tune")]
    pub travel_limit: f64,
    /// The records' vertical axis (default: the one holding gravity, else z).
    #[arg(long, value_name = "x|y|z", value_parser = parse_vertical)]
    pub vertical: Option<Axis>,
    /// Read this one column (by header name) as the vertical acceleration.
    #[arg(long, value_name = "NAME")]
    pub column: Option<String>,
    /// JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// The vehicle whose seat (m_seat, k_seat, c_seat, seat_stroke, k_seat_stop, occupant…) is used.
    #[command(flatten)]
    pub vehicle: VehicleArgs,
}

/// Writes the standard input `class` to `path` (CSV t,a) and says so.
fn write_input<W: Write>(
    a: &Args,
    class: &InputClass,
    path: &std::path::Path,
    out: &mut W,
) -> Result<(), InputError> {
    if a.tune {
        return Err(InputError::new(
            "--out",
            msg!("with --input, --out writes the standard input; run --tune on it with --floor"),
        ));
    }
    let csv = class.csv(a.duration, a.rate, a.seed)?;
    std::fs::write(path, csv).map_err(|e| {
        InputError::new(
            "--out",
            msg!("cannot write '{path}': {e}", path = path.display(), e = e),
        )
    })?;
    write_out(
        out,
        &format!(
            "{}: {} s at {} Hz, seed {}, written to {}\n",
            class.spec.name,
            a.duration,
            a.rate,
            a.seed,
            path.display()
        ),
    )
}

/// Runs `seat`.
pub fn run<W: Write>(a: &Args, out: &mut W) -> Result<(), InputError> {
    let settings = a
        .vehicle
        .vehicle_only("the floor record is the scenario of `seat`")?;
    let vehicle = settings.vehicle;
    let options = RecordOptions {
        column: a.column.clone(),
        vertical: a.vertical,
        fore_aft: None,
    };
    // A standard input: written, or used as the floor.
    let (floor, report) = match (&a.input, &a.floor) {
        (Some(class), _) => {
            if let Some(path) = &a.out {
                return write_input(a, class, path, out);
            }
            let x = class.generate(a.duration, a.rate, a.seed)?;
            let mut floor = Floor::from_samples(&x, 1.0 / a.rate, "--input")?;
            floor.channel = class.spec.name.to_owned();
            let report = SeatReport::predict(&SeatColumn::of(&vehicle), &floor)?;
            (Some(floor), report)
        }
        (None, Some(path)) => {
            let text = read_file(path, "--floor")?;
            let name = path.display().to_string();
            let seat_text = a
                .seat
                .as_ref()
                .map(|p| read_file(p, "--seat").map(|t| (t, p.display().to_string())))
                .transpose()?;
            let report = seat_on_floor(
                RecordText {
                    text: &text,
                    name: Some(&name),
                },
                seat_text.as_ref().map(|(t, n)| RecordText {
                    text: t,
                    name: Some(n),
                }),
                &vehicle,
                &options,
            )?;
            let floor = if a.out.is_some() || a.tune {
                Some(Floor::from_text(&text, Some(&name), &options)?)
            } else {
                None
            };
            (floor, report)
        }
        (None, None) => {
            return Err(InputError::new(
                "--floor",
                msg!("give a floor record (--floor FLOOR.csv) or a standard input (--input EM1 …)"),
            ));
        }
    };
    let column = SeatColumn::of(&vehicle);
    if let (Some(path), Some(floor)) = (&a.out, &floor) {
        let csv = history_csv(&history(&column, floor)?);
        std::fs::write(path, csv).map_err(|e| {
            in_file(
                path,
                InputError::new("--out", msg!("cannot write: {e}", e = e)),
            )
        })?;
    }
    if a.tune {
        let settings = TuneSettings {
            k_range: a.k_seat_range,
            c_range: a.c_seat_range,
            grid: a.grid,
            travel_limit: a.travel_limit,
            ..TuneSettings::default()
        };
        let Some(floor) = &floor else {
            return Err(InputError::new(
                "--tune",
                msg!("needs a floor (--floor or --input)"),
            ));
        };
        let domain = a
            .domain
            .0
            .unwrap_or_else(|| Domain::fastest(&column, a.metric));
        let map = tune_on_floor_in(&column, floor, &settings, a.metric, domain, |n, f| {
            crate::pipeline::parallel::map(n, f)
        })?;
        let text = if a.json {
            serde_json::to_string(&map)
                .map_err(|e| InputError::new("tune", Message::verbatim(e.to_string())))?
        } else {
            summary(&map)
        };
        write_out(out, &text)?;
        return write_out(out, "\n");
    }
    let text = if a.json {
        report.to_json() + "\n"
    } else {
        report.text()
    };
    write_out(out, &text)
}

fn summary(m: &FloorTuneMap) -> String {
    let map = &m.map;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "seat tuning map on the floor (a_w {:.4} m/s², VDV {:.4} m/s^1.75): {} over k_seat {:.0}–{:.0} N/m × c_seat {:.0}–{:.0} N·s/m ({} × {}), travel limit {} m, {} domain",
        m.floor_aw_rms,
        m.floor_vdv,
        m.shown.name(),
        map.k_seat[0],
        map.k_seat[map.k_seat.len() - 1],
        map.c_seat[0],
        map.c_seat[map.c_seat.len() - 1],
        map.k_seat.len(),
        map.c_seat.len(),
        map.travel_limit,
        m.domain.name()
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
                m.shown.name(),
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
