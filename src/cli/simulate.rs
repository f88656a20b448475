//! `ridelab simulate`: one run, every time history as CSV (to a file or stdout).

use std::io::Write;
use std::path::PathBuf;

use crate::error::InputError;
use crate::pipeline::study::simulate;

use super::output::quiet_pipe;
use super::setup::RunArgs;

/// Options of `simulate`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// The run.
    #[command(flatten)]
    pub run: RunArgs,
    /// Where the CSV goes: a file, or - for stdout (the default).
    #[arg(long, value_name = "FILE.csv|-")]
    pub out: Option<PathBuf>,
}

/// Runs the scenario and writes the CSV; warnings (lift-off, crest factor) go to stderr.
pub fn run<W: Write>(a: &Args, out: &mut W) -> Result<(), InputError> {
    let s = a.run.settings()?;
    let (_, response, summary) = simulate(&s.vehicle, &s.scenario)?;
    for w in &summary.warnings {
        eprintln!("ridelab: warning: {w}");
    }
    match a.out.as_deref() {
        None => quiet_pipe(response.write_csv(&mut *out), "--out"),
        Some(p) if p.as_os_str() == "-" => quiet_pipe(response.write_csv(&mut *out), "--out"),
        Some(path) => {
            let f = std::fs::File::create(path).map_err(|e| {
                InputError::new("--out", format!("cannot create '{}': {e}", path.display()))
            })?;
            response
                .write_csv(std::io::BufWriter::new(f))
                .map_err(|e| InputError::new("--out", e.to_string()))
        }
    }
}
