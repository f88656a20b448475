//! `ridelab modes`: natural frequencies, damping ratios and mode shapes.

use crate::message::Message;
use std::fmt::Write as _;
use std::io::Write;

use crate::analysis::modes::Modes;
use crate::error::InputError;
use crate::model::assembly::Assembly;
use crate::model::vehicle::DOF_NAMES;

use super::output::write_out;
use super::setup::VehicleArgs;

/// Options of `modes`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// The vehicle.
    #[command(flatten)]
    pub vehicle: VehicleArgs,
}

/// Prints the modes of the (linear) vehicle.
pub fn run<W: Write>(a: &Args, out: &mut W) -> Result<(), InputError> {
    let s = a.vehicle.vehicle_only("the modes are the vehicle's own")?;
    let modes = Modes::of(&Assembly::new(&s.vehicle));
    let text = if a.json {
        serde_json::to_string_pretty(&modes)
            .map_err(|e| InputError::new("modes", Message::verbatim(e.to_string())))?
    } else {
        table(&modes)
    };
    write_out(out, &text)
}

fn table(modes: &Modes) -> String {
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
}
