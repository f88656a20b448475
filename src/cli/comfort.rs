//! `ridelab comfort`: ISO 2631-1 figures of a measured acceleration record (CSV from a phone
//! app or `ridelab simulate`): three axes, totals, and SEAT against a floor record.

use std::io::Write;
use std::path::PathBuf;

use crate::analysis::record::{Axis, RecordOptions, assess_record, assess_seat};
use crate::error::InputError;

use super::output::{read_file, write_out};

fn parse_vertical(text: &str) -> Result<Axis, String> {
    Axis::parse("--vertical", text).map_err(|e| e.message.to_string())
}

fn parse_fore_aft(text: &str) -> Result<Axis, String> {
    Axis::parse("--fore-aft", text).map_err(|e| e.message.to_string())
}

/// Options of `comfort`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// The record: phyphox, Sensor Logger, Physics Toolbox, `t,a` or `t,x,y,z` CSV.
    #[arg(value_name = "FILE.csv")]
    pub file: PathBuf,
    /// Assess one column by its header name (Wk), as a single-axis record.
    #[arg(long, value_name = "NAME")]
    pub column: Option<String>,
    /// The record's vertical axis (default: the one holding gravity, else z).
    #[arg(long, value_name = "x|y|z", value_parser = parse_vertical)]
    pub vertical: Option<Axis>,
    /// The record's fore-aft axis (default: x if z is vertical, else z).
    #[arg(long, value_name = "x|y|z", value_parser = parse_fore_aft)]
    pub fore_aft: Option<Axis>,
    /// A floor record measured with the seat's: adds SEAT (ISO 10326-1), a_w- and VDV-based.
    #[arg(long, value_name = "FLOOR.csv")]
    pub floor: Option<PathBuf>,
    /// JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Reads the record (and the floor record) and prints the figures.
pub fn run<W: Write>(a: &Args, out: &mut W) -> Result<(), InputError> {
    let text = read_file(&a.file, "FILE.csv")?;
    let path = a.file.display().to_string();
    let options = RecordOptions {
        column: a.column.clone(),
        vertical: a.vertical,
        fore_aft: a.fore_aft,
    };
    let report = match &a.floor {
        Some(floor) => {
            let floor_text = read_file(floor, "--floor")?;
            let floor_name = floor.display().to_string();
            assess_seat(&text, Some(&path), &floor_text, Some(&floor_name), &options)?
        }
        None => assess_record(&text, Some(&path), &options)?,
    };
    let text = if a.json {
        report.to_json()
    } else {
        report.text(&path)
    };
    write_out(out, &text)
}
