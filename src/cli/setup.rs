//! The options that set up a run, shared by the commands: `--params FILE`, `--set NAME=VALUE`,
//! `--road`, `--road-file`, `--speed`, `--dt`, `--duration`. Text becomes typed entries
//! here ([`Key`], [`Value`]) and one [`Settings::set_many`] applies them.

use std::path::PathBuf;

use crate::error::InputError;
use crate::model::vehicle::Vehicle;
use crate::road::{RoadKind, RoadSpec};
use crate::settings::{Key, Settings, Value};

use super::output::{in_file, read_file};
use crate::msg;

/// `NAME=VALUE` of `--set`, typed.
fn parse_set(text: &str) -> Result<(Key, Value), String> {
    if !text.contains('=') {
        return Err(format!("expected name=value, got '{text}'"));
    }
    let (name, value) = text.split_once('=').unwrap_or((text, ""));
    let key = Key::parse(name).map_err(|e| e.to_string())?;
    key.value(value.trim())
        .map(|v| (key, v))
        .map_err(|e| e.to_string())
}

fn parse_key(key: Key) -> impl Fn(&str) -> Result<Value, String> + Clone {
    move |text| key.value(text).map_err(|e| e.to_string())
}

/// The vehicle: a parameter file and `--set` entries.
#[derive(Debug, Clone, clap::Args)]
pub struct VehicleArgs {
    /// A parameter file (JSON, as `ridelab params` prints); names left out keep the paper's values.
    #[arg(long, value_name = "FILE.json")]
    pub params: Option<PathBuf>,
    /// Sets a parameter or setting by canonical name, e.g. k_seat=12000 (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_set)]
    pub set: Vec<(Key, Value)>,
}

impl VehicleArgs {
    /// The settings: the parameter file's vehicle (or the paper's), then `extra` and the
    /// `--set` entries in one batch.
    pub fn settings(&self, extra: &[(Key, Value)]) -> Result<Settings, InputError> {
        self.settings_on(Settings::default(), extra)
    }

    /// As [`VehicleArgs::settings`], starting from `base` (its vehicle replaced by the
    /// parameter file's, if one is given).
    fn settings_on(&self, mut s: Settings, extra: &[(Key, Value)]) -> Result<Settings, InputError> {
        if let Some(path) = &self.params {
            let text = read_file(path, "--params")?;
            s.vehicle = Vehicle::from_json(&text).map_err(|e| in_file(path, e))?;
        }
        let entries: Vec<(Key, Value)> = extra.iter().chain(&self.set).copied().collect();
        s.set_many(&entries)?;
        Ok(s)
    }

    /// As [`VehicleArgs::settings`] for a command that fixes the scenario itself (`what`
    /// says how): a `--set` of a scenario or road setting is refused.
    pub fn vehicle_only(&self, what: &str) -> Result<Settings, InputError> {
        if let Some((k, _)) = self.set.iter().find(|(k, _)| !k.is_vehicle()) {
            return Err(InputError::new(
                k.name(),
                msg!("not a vehicle setting, and {what}", what = what),
            ));
        }
        self.settings(&[])
    }
}

/// A run: the vehicle, the road and the speed, the integrator.
#[derive(Debug, Clone, clap::Args)]
pub struct RunArgs {
    /// The road (paper1, paper2, bump, pothole, step, sine, iso8608); its settings via --set.
    #[arg(long, value_name = "NAME", value_parser = parse_key(Key::Road))]
    pub road: Option<Value>,
    /// A measured road profile: CSV x,z_left[,z_right] in metres.
    #[arg(long, value_name = "FILE.csv")]
    pub road_file: Option<PathBuf>,
    /// Speed in km/h (default 60).
    #[arg(long, allow_negative_numbers = true, value_name = "KMH", value_parser = parse_key(Key::SpeedKmh))]
    pub speed: Option<Value>,
    /// Time step in s, or auto (default: 50 steps per shortest period and road feature).
    #[arg(long, allow_negative_numbers = true, value_name = "S|auto", value_parser = parse_key(Key::Dt))]
    pub dt: Option<Value>,
    /// Simulated time in s, or auto (default: until the rear axle clears the road, + 3 s).
    #[arg(long, allow_negative_numbers = true, value_name = "S|auto", value_parser = parse_key(Key::Duration))]
    pub duration: Option<Value>,
    /// The vehicle.
    #[command(flatten)]
    pub vehicle: VehicleArgs,
}

impl RunArgs {
    /// The settings of the run.
    pub fn settings(&self) -> Result<Settings, InputError> {
        let mut entries = Vec::new();
        let mut measured = None;
        if let Some(path) = &self.road_file {
            let text = read_file(path, "--road-file")?;
            measured = Some(RoadSpec::with_csv(&text).map_err(|e| in_file(path, e))?);
            if let Some(r) = self.road
                && r != Value::Road(RoadKind::Measured)
            {
                return Err(InputError::new(
                    "--road",
                    msg!(
                        "'{value}' conflicts with --road-file (a measured road)",
                        value = r.text(Key::Road)
                    ),
                ));
            }
        } else if let Some(r) = self.road {
            entries.push((Key::Road, r));
        }
        for (key, v) in [
            (Key::SpeedKmh, self.speed),
            (Key::Dt, self.dt),
            (Key::Duration, self.duration),
        ] {
            if let Some(v) = v {
                entries.push((key, v));
            }
        }
        let mut base = Settings::default();
        if let Some(road) = measured {
            base.scenario.road = road;
        }
        self.vehicle.settings_on(base, &entries)
    }
}
