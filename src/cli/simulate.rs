//! `ridelab simulate`: one run, every time history as CSV (to a file or stdout), written row by
//! row as the run goes: memory independent of the run's length.

use crate::message::Message;
use std::io::Write;
use std::path::PathBuf;

use crate::error::InputError;
use crate::limits;
use crate::pipeline::response::{CsvWriter, RunSummary, Summary};

use super::output::quiet_pipe;
use super::setup::RunArgs;
use crate::msg;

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

/// Runs the scenario, streaming the CSV through a [`CsvWriter`] beside the [`Summary`];
/// warnings (a coarse fixed step, lift-off, crest factor) go to stderr once the run is done.
pub fn run<W: Write>(a: &Args, out: &mut W) -> Result<(), InputError> {
    let s = a.run.settings()?;
    let prepared = s.prepare(limits::CLI)?;
    let summarize = |plan, summary: &Summary| {
        let r = RunSummary::new(s.scenario.road.name(), s.scenario.speed_kmh, plan, summary)?;
        for w in &r.warnings {
            eprintln!("ridelab: warning: {w}");
        }
        Ok::<_, InputError>(())
    };
    match a.out.as_deref() {
        Some(path) if path.as_os_str() != "-" => {
            let f = std::fs::File::create(path).map_err(|e| {
                InputError::new(
                    "--out",
                    msg!("cannot create '{path}': {e}", path = path.display(), e = e),
                )
            })?;
            let mut obs = (CsvWriter::new(std::io::BufWriter::new(f)), Summary::new());
            let plan = prepared.run(&mut obs)?;
            summarize(&plan, &obs.1)?;
            obs.0
                .finish()
                .map(drop)
                .map_err(|e| InputError::new("--out", Message::verbatim(e.to_string())))
        }
        _ => {
            let mut obs = (
                CsvWriter::new(std::io::BufWriter::new(&mut *out)),
                Summary::new(),
            );
            let plan = prepared.run(&mut obs)?;
            summarize(&plan, &obs.1)?;
            quiet_pipe(obs.0.finish().map(drop), "--out")
        }
    }
}
