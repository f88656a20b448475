//! `ridelab frf`: the frequency response of seat, body and pitch to a harmonic road.

use crate::message::Message;
use std::fmt::Write as _;
use std::io::Write;

use crate::analysis::frf::frequency_response;
use crate::error::InputError;
use crate::settings::{Key, Value};

use super::output::write_out;
use super::setup::VehicleArgs;
use crate::msg;

fn parse_speed(text: &str) -> Result<Value, String> {
    Key::SpeedKmh.value(text).map_err(|e| e.to_string())
}

/// Options of `frf`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// Speed in km/h (sets the delay between the axles; default 60).
    #[arg(long, allow_negative_numbers = true, value_name = "KMH", value_parser = parse_speed)]
    pub speed: Option<Value>,
    /// Lowest frequency (Hz).
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "HZ",
        default_value_t = 0.1
    )]
    pub fmin: f64,
    /// Highest frequency (Hz).
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "HZ",
        default_value_t = 30.0
    )]
    pub fmax: f64,
    /// Number of frequencies, log-spaced.
    #[arg(long, value_name = "N", default_value_t = 200)]
    pub points: usize,
    /// JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// The vehicle.
    #[command(flatten)]
    pub vehicle: VehicleArgs,
}

/// Computes and prints the frequency response of the linear model.
pub fn run<W: Write>(a: &Args, out: &mut W) -> Result<(), InputError> {
    let extra: Vec<(Key, Value)> = a.speed.map(|v| (Key::SpeedKmh, v)).into_iter().collect();
    if let Some((k, _)) = a.vehicle.set.iter().find(|(k, _)| !k.is_vehicle()) {
        return Err(InputError::new(
            k.name(),
            msg!(
                "not a vehicle setting, and the frequency response has no road (use --speed for the axle delay)"
            ),
        ));
    }
    let s = a.vehicle.settings(&extra)?;
    let r = frequency_response(&s.vehicle, s.scenario.speed_kmh, a.fmin, a.fmax, a.points)?;
    let text = if a.json {
        serde_json::to_string(&r)
            .map_err(|e| InputError::new("frf", Message::verbatim(e.to_string())))?
    } else {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{:>10}  {:>12}  {:>12}  {:>14}  {:>18}",
            "f (Hz)", "|seat/road|", "|body/road|", "|pitch| rad/m", "Wk·seat accel /m"
        );
        for i in 0..r.freq_hz.len() {
            let _ = writeln!(
                s,
                "{:>10.4}  {:>12.5}  {:>12.5}  {:>14.5}  {:>18.4}",
                r.freq_hz[i], r.seat[i], r.body[i], r.pitch_rad_per_m[i], r.seat_weighted_accel[i]
            );
        }
        s
    };
    write_out(out, &text)?;
    write_out(out, "\n")
}
