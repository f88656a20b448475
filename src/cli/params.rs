//! `ridelab params`: the vehicle as a parameter file (JSON).

use std::io::Write;

use crate::error::InputError;

use super::output::write_out;
use super::setup::VehicleArgs;

/// Options of `params`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// The vehicle.
    #[command(flatten)]
    pub vehicle: VehicleArgs,
}

/// Prints the vehicle's parameters as JSON.
pub fn run<W: Write>(a: &Args, out: &mut W) -> Result<(), InputError> {
    let s = a
        .vehicle
        .vehicle_only("a parameter file holds the vehicle only")?;
    write_out(out, &s.vehicle.to_json())?;
    write_out(out, "\n")
}
