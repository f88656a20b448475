//! The settings of a session (vehicle + scenario) and their `name=value&…` codec, shared by
//! the URL hash, localStorage and the JS handle.
//!
//! Every change goes through [`Settings::set`], which hands the value to
//! [`Vehicle::set`] or [`Scenario::set`]: the engine's validation is the one rule.

use crate::error::{InputError, parse_number};
use crate::model::vehicle::{PARAMETERS, Vehicle, WHEEL_MASS_OVERRIDES};
use crate::pipeline::scenario::{SCENARIO_NAMES, Scenario};
use crate::road::{RoadKind, RoadSpec};

/// Everything a user can set: the vehicle and the scenario (road, speed, integrator).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Settings {
    /// The vehicle parameters (Table I by default).
    pub vehicle: Vehicle,
    /// Road, speed, dt, duration, γ, β.
    pub scenario: Scenario,
}

impl Settings {
    /// The value of any setting as text (vehicle parameters in Rust's shortest round-trip
    /// form), or `None` for an unknown name.
    pub fn get(&self, name: &str) -> Option<String> {
        if Vehicle::is_parameter(name) {
            return self.vehicle.get(name).map(|v| v.to_string());
        }
        self.scenario.get(name)
    }

    /// Whether `name` is a vehicle parameter, a scenario setting or a setting of the current road.
    pub fn is_name(&self, name: &str) -> bool {
        Vehicle::is_parameter(name) || self.scenario.is_setting(name)
    }

    /// Sets one setting from text: a vehicle parameter (a finite number, then
    /// [`Vehicle::set`]) or a scenario / road setting ([`Scenario::set`]). On error nothing
    /// changes and the error names the field.
    ///
    /// `road=measured` is refused here: a measured profile comes from a CSV file
    /// (see `RideLabApp::file_opened`), it cannot travel in a link.
    pub fn set(&mut self, name: &str, value: &str) -> Result<(), InputError> {
        if Vehicle::is_parameter(name) {
            let v = parse_number(name, value)?;
            return self.vehicle.set(name, v);
        }
        if name == "road"
            && RoadKind::from_name(value).ok() == Some(RoadKind::Measured)
            && self.scenario.road.kind != RoadKind::Measured
        {
            return Err(InputError::new(
                "road",
                "a measured road comes from a CSV file: use \"Open road CSV…\" in the Road group",
            ));
        }
        if !self.scenario.is_setting(name) {
            let mut known: Vec<&str> = PARAMETERS.iter().map(|p| p.name).collect();
            known.extend(SCENARIO_NAMES);
            known.extend(self.scenario.road.setting_names());
            return Err(InputError::new(
                name,
                format!(
                    "unknown setting for the {} road (known: {})",
                    self.scenario.road.name(),
                    known.join(", ")
                ),
            ));
        }
        self.scenario.set(name, value)
    }

    /// Every setting that differs from the defaults, as (name, value) in a fixed order:
    /// vehicle parameters in [`PARAMETERS`] order, wheel-mass overrides, then `road`,
    /// `speed_kmh`, `dt`, `duration`, `gamma`, `beta`, then the road's own settings that
    /// differ from that road's defaults. A measured road is not listed (its profile is a file).
    pub fn entries(&self) -> Vec<(String, String)> {
        let mut out = Vec::new();
        let paper = Vehicle::paper();
        for info in PARAMETERS {
            let v = self.vehicle.get(info.name);
            if v != paper.get(info.name)
                && let Some(v) = v
            {
                out.push((info.name.to_owned(), v.to_string()));
            }
        }
        let overrides = [
            self.vehicle.m_wheel_fl,
            self.vehicle.m_wheel_rl,
            self.vehicle.m_wheel_fr,
            self.vehicle.m_wheel_rr,
        ];
        for (name, o) in WHEEL_MASS_OVERRIDES.iter().zip(overrides) {
            if let Some(v) = o {
                out.push(((*name).to_owned(), v.to_string()));
            }
        }
        let sc = &self.scenario;
        let def = Scenario::default();
        if sc.road.kind == RoadKind::Measured {
            // Not representable as text; the rest of the scenario still is.
        } else if sc.road.kind != def.road.kind {
            out.push(("road".to_owned(), sc.road.name().to_owned()));
        }
        for name in ["speed_kmh", "dt", "duration", "gamma", "beta"] {
            let v = sc.get(name);
            if v != def.get(name)
                && let Some(v) = v
            {
                out.push((name.to_owned(), v));
            }
        }
        if sc.road.kind != RoadKind::Measured {
            let road_def = RoadSpec::new(sc.road.kind);
            for name in sc.road.setting_names() {
                let v = sc.road.get(name);
                if v != road_def.get(name)
                    && let Some(v) = v
                {
                    out.push(((*name).to_owned(), v));
                }
            }
        }
        out
    }

    /// The non-default settings as `name=value&…` (percent-encoded), or `""` for all defaults.
    pub fn to_query(&self) -> String {
        self.entries()
            .iter()
            .map(|(n, v)| format!("{}={}", encode(n), encode(v)))
            .collect::<Vec<_>>()
            .join("&")
    }

    /// Applies `name=value&…` (a leading `#` or `?` is skipped) on top of the current
    /// settings. `road` entries are applied first (a new road starts from its defaults),
    /// then the others in order; vehicle entries refused only because of another entry
    /// (a seat behind a rear axle that a later entry moves) are retried until nothing more
    /// applies. Returns the refused entries; the valid ones are applied regardless.
    pub fn apply_query(&mut self, text: &str) -> Vec<InputError> {
        let text = text.trim();
        let text = text
            .strip_prefix('#')
            .or_else(|| text.strip_prefix('?'))
            .unwrap_or(text);
        let mut errors = Vec::new();
        let mut pending: Vec<(String, String)> = Vec::new();
        for raw in text.split('&') {
            if raw.trim().is_empty() {
                continue;
            }
            let Some((n, v)) = raw.split_once('=') else {
                let shown = decode(raw).unwrap_or_else(|_| raw.to_owned());
                errors.push(InputError::new(shown, "expected name=value"));
                continue;
            };
            match (decode(n), decode(v)) {
                (Ok(n), Ok(v)) => pending.push((n.trim().to_owned(), v)),
                (Err(e), _) => errors.push(InputError::new(n, e)),
                (Ok(n), Err(e)) => errors.push(InputError::new(n, e)),
            }
        }
        // The road first: choosing a road resets that road's settings.
        let (roads, rest): (Vec<_>, Vec<_>) = pending.into_iter().partition(|(n, _)| n == "road");
        for (n, v) in roads {
            if let Err(e) = self.set(&n, &v) {
                errors.push(e);
            }
        }
        let mut todo: Vec<(String, String, Option<InputError>)> =
            rest.into_iter().map(|(n, v)| (n, v, None)).collect();
        loop {
            let mut progress = false;
            for item in todo.iter_mut() {
                match self.set(&item.0, &item.1) {
                    Ok(()) => {
                        progress = true;
                        item.2 = None;
                        item.0.clear();
                    }
                    Err(e) => item.2 = Some(e),
                }
            }
            todo.retain(|(n, _, _)| !n.is_empty());
            // Only vehicle entries can depend on each other (the seat between the axles).
            todo.retain(|(n, _, e)| {
                if Vehicle::is_parameter(n) {
                    true
                } else {
                    if let Some(e) = e {
                        errors.push(e.clone());
                    }
                    false
                }
            });
            if !progress || todo.is_empty() {
                break;
            }
        }
        errors.extend(todo.into_iter().filter_map(|(_, _, e)| e));
        errors
    }
}

/// Percent-encodes everything but the URL-unreserved characters `A–Z a–z 0–9 - . _ ~`.
pub fn encode(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for b in text.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~') {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Decodes `%XX` escapes (and nothing else); refuses a broken escape or invalid UTF-8.
pub fn decode(text: &str) -> Result<String, String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .filter(|h| h.iter().all(u8::is_ascii_hexdigit))
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok());
            match hex {
                Some(b) => out.push(b),
                None => return Err(format!("bad percent-escape in '{text}'")),
            }
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("'{text}' is not valid UTF-8 once decoded"))
}
