//! The `ridelab` command line (native only): argument parsing with clap (per-command `--help`,
//! `--version`, shell completions), one module per command, results to `out`.
//!
//! Every refusal — a usage error found by clap or an input the engine refuses — comes back
//! as one [`InputError`] naming the option or field; `main` prints it on one line of stderr
//! and exits with code 2.

mod comfort;
mod frf;
mod modes;
mod output;
mod params;
mod report;
mod seat;
mod setup;
mod simulate;
mod tune;

use crate::message::Message;
use std::ffi::OsString;
use std::io::Write;

use clap::{CommandFactory, Parser, Subcommand};

use crate::error::InputError;
use crate::msg;
pub use report::report_table;

/// RideLab: an 8-DOF full-vehicle ride simulator (Newmark average acceleration, ISO 2631-1).
#[derive(Debug, Parser)]
#[command(name = "ridelab", version, about, propagate_version = true)]
#[command(
    after_help = "Settings (--set NAME=VALUE) use MODEL.md's canonical names; \
    `ridelab params` prints the vehicle's.\nRoads: paper1 paper2 bump pothole step sine iso8608, \
    or a measured profile with --road-file."
)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run one scenario and write every time history as CSV.
    Simulate(simulate::Args),
    /// The paper's study: both bump roads at the five speeds, as a table, JSON or Markdown.
    Report(report::Args),
    /// ISO 2631-1 comfort figures of a measured acceleration record (CSV).
    Comfort(comfort::Args),
    /// Natural frequencies, damping ratios and mode shapes.
    Modes(modes::Args),
    /// The vehicle parameters as JSON (a parameter file for --params).
    Params(params::Args),
    /// Seat-tuning map: a seat comfort metric over k_seat × c_seat.
    Tune(tune::Args),
    /// Frequency response of seat, body and pitch to a harmonic road.
    Frf(frf::Args),
    /// The seat on a measured floor: prediction, identification from a seat record, standard inputs, tuning.
    Seat(seat::Args),
    /// Prints a shell completion script (bash, zsh, fish, elvish, powershell).
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
}

/// Runs the command line `args` (with the program name first), writing results to `out`.
/// `--help` and `--version` are results too: written to `out`, `Ok`.
pub fn run<I, T, W>(args: I, out: &mut W) -> Result<(), InputError>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
    W: Write,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => return usage(e, out),
    };
    match cli.command {
        Command::Simulate(a) => simulate::run(&a, out),
        Command::Report(a) => report::run(&a, out),
        Command::Comfort(a) => comfort::run(&a, out),
        Command::Modes(a) => modes::run(&a, out),
        Command::Params(a) => params::run(&a, out),
        Command::Tune(a) => tune::run(&a, out),
        Command::Frf(a) => frf::run(&a, out),
        Command::Seat(a) => seat::run(&a, out),
        Command::Completions { shell } => {
            let mut buf = Vec::new();
            clap_complete::generate(shell, &mut Cli::command(), "ridelab", &mut buf);
            output::write_out(out, &String::from_utf8_lossy(&buf))
        }
    }
}

/// The commands, for refusals.
const COMMANDS: &str =
    "simulate, report, comfort, modes, params, tune, frf, seat, completions; see 'ridelab --help'";

/// A clap error: help and version go to `out`; a usage error becomes one line naming the
/// option (clap's message without its usage block and tips).
fn usage<W: Write>(e: clap::Error, out: &mut W) -> Result<(), InputError> {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            output::write_out(out, &e.render().to_string())
        }
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand | ErrorKind::MissingSubcommand => Err(
            InputError::new("command", msg!("missing ({COMMANDS})", COMMANDS = COMMANDS)),
        ),
        ErrorKind::InvalidSubcommand => Err(InputError::new(
            "command",
            msg!(
                "{value} ({COMMANDS})",
                value = one_line(&e),
                COMMANDS = COMMANDS
            ),
        )),
        _ => {
            let text = one_line(&e);
            let option = text
                .split(['\'', ' '])
                .find(|w| w.starts_with("--") || w.starts_with('<'))
                .map(|w| w.split([' ', '=']).next().unwrap_or(w).to_owned())
                .unwrap_or_else(|| "arguments".to_owned());
            Err(InputError::new(option, Message::verbatim(text)))
        }
    }
}

/// clap's message on one line: the lines before "Usage:", without "error: " and tips.
fn one_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let mut parts = Vec::new();
    for line in text.lines() {
        let l = line.trim();
        if l.starts_with("Usage:") || l.starts_with("For more information") {
            break;
        }
        if l.is_empty() || l.starts_with("tip:") {
            continue;
        }
        parts.push(l.strip_prefix("error: ").unwrap_or(l).to_owned());
    }
    if parts.is_empty() {
        "bad arguments".to_owned()
    } else {
        parts.join(" ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_command_line_definition_is_consistent() {
        Cli::command().debug_assert();
    }
}
