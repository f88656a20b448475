//! `ridelab comfort`: ISO 2631-1 figures of a measured acceleration record (CSV).

use std::fmt::Write as _;
use std::io::Write;
use std::path::PathBuf;

use crate::analysis::comfort::Comfort;
use crate::error::{InputError, parse_number};

use super::output::{read_file, write_out};

/// Options of `comfort`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// The record: CSV with a time column and an acceleration column (m/s²).
    #[arg(value_name = "FILE.csv")]
    pub file: PathBuf,
    /// The acceleration column (default `a`).
    #[arg(long, value_name = "NAME")]
    pub column: Option<String>,
    /// JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Reads the record and prints its figures.
pub fn run<W: Write>(a: &Args, out: &mut W) -> Result<(), InputError> {
    let text = read_file(&a.file, "FILE.csv")?;
    let path = a.file.display().to_string();
    let column = a.column.as_deref().unwrap_or("a");
    let (t, acc) = read_record(&text, column)
        .map_err(|e| InputError::new(format!("{path}: {}", e.field), e.message))?;
    let c = Comfort::of_samples(&t, &acc)
        .map_err(|e| InputError::new(format!("{path}: {}", e.field), e.message))?;
    let text = if a.json {
        serde_json::to_string_pretty(&c).map_err(|e| InputError::new("comfort", e.to_string()))?
    } else {
        let mut s = String::new();
        let _ = writeln!(s, "ISO 2631-1 (Wk) assessment of '{column}' in {path}");
        let _ = writeln!(s, "  samples          {}", acc.len());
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
