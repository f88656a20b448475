//! The `ridelab` command line: simulate, report, comfort, modes, params, tune, frf, completions.

use std::io::Write;
use std::process::ExitCode;

use ridelab::cli;

fn main() -> ExitCode {
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    match cli::run(std::env::args_os(), &mut out) {
        Ok(()) => {
            let _ = out.flush();
            ExitCode::SUCCESS
        }
        Err(e) => {
            let _ = out.flush();
            eprintln!("ridelab: {e}");
            ExitCode::from(2)
        }
    }
}
