//! The parameter file: a vehicle as flat JSON `{ "name": value, … }` by canonical name
//! (what `ridelab params` prints and `--params` / "Open parameters…" read). Reading one
//! checks every entry and validates the whole vehicle, so a `Vehicle` that deserialises is valid.

use serde::de::Error as _;
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::error::InputError;
use crate::model::vehicle::Vehicle;
use crate::msg;
use crate::settings::{Key, Settings, Value};

/// The JSON value of one setting: a number, `null` for an unset stroke, or a word.
fn json_of(key: Key, v: Value) -> serde_json::Value {
    match v {
        Value::Number(x) => serde_json::json!(x),
        Value::Unset => serde_json::Value::Null,
        other => serde_json::Value::String(other.text(key)),
    }
}

/// The typed value of one JSON entry for `key`; the error names the key.
fn value_of(key: Key, json: &serde_json::Value) -> Result<Value, InputError> {
    match json {
        serde_json::Value::Number(n) => n
            .as_f64()
            .ok_or_else(|| InputError::new(key.name(), msg!("{n} is not a finite number", n = n)))
            .and_then(|x| key.value(&x.to_string())),
        // Words (`liftoff`, `none`) are strings; a number must be a JSON number.
        serde_json::Value::String(s) if key.kind() != crate::settings::Kind::Number => key.value(s),
        serde_json::Value::Null if matches!(key.kind(), crate::settings::Kind::NumberOr(_)) => {
            Ok(Value::Unset)
        }
        other => Err(InputError::new(
            key.name(),
            msg!("expected a number, got {other}", other = other),
        )),
    }
}

impl Vehicle {
    /// The vehicle's settings as (key, value), every vehicle key in [`Key::all`] order
    /// (wheel-mass overrides only when set).
    pub fn entries(&self) -> Vec<(Key, Value)> {
        let s = Settings {
            vehicle: self.clone(),
            ..Settings::default()
        };
        let overrides = self.wheel_mass_overrides();
        Key::all()
            .filter(|k| k.is_vehicle())
            .filter(|k| !matches!(k, Key::WheelMass(c) if overrides[*c].is_none()))
            .filter_map(|k| s.get(k).map(|v| (k, v)))
            .collect()
    }

    /// Reads a parameter file. Unknown names, scenario settings, wrong types and refused
    /// values are refused naming the field; names left out keep the paper's values.
    pub fn from_json(text: &str) -> Result<Self, InputError> {
        let value: serde_json::Value = serde_json::from_str(text)
            .map_err(|e| InputError::new("parameters", msg!("not valid JSON ({e})", e = e)))?;
        Self::from_json_value(&value)
    }

    fn from_json_value(value: &serde_json::Value) -> Result<Self, InputError> {
        let obj = value.as_object().ok_or_else(|| {
            InputError::new("parameters", msg!("expected a JSON object of name: number"))
        })?;
        let mut entries = Vec::with_capacity(obj.len());
        for (name, json) in obj {
            let key = match Key::from_name(name) {
                Some(k) if k.is_vehicle() => k,
                Some(_) => {
                    return Err(InputError::new(
                        name.as_str(),
                        msg!(
                            "not a vehicle parameter (a scenario setting: give it with --set or in a link)"
                        ),
                    ));
                }
                None => {
                    let said = match Key::closest(name).filter(|k| k.is_vehicle()) {
                        Some(k) => msg!("unknown parameter; did you mean {k}?", k = k),
                        None => msg!("unknown parameter"),
                    };
                    return Err(InputError::new(name.as_str(), said));
                }
            };
            entries.push((key, value_of(key, json)?));
        }
        let mut s = Settings::default();
        s.set_many(&entries)?;
        Ok(s.vehicle)
    }

    /// The parameters as pretty JSON (read back by [`Vehicle::from_json`]).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}

impl Serialize for Vehicle {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let entries = self.entries();
        let mut m = s.serialize_map(Some(entries.len()))?;
        for (k, v) in entries {
            m.serialize_entry(k.name(), &json_of(k, v))?;
        }
        m.end()
    }
}

impl<'de> Deserialize<'de> for Vehicle {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let value = serde_json::Value::deserialize(d)?;
        Vehicle::from_json_value(&value).map_err(D::Error::custom)
    }
}
