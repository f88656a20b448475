//! Everything a user can set — the vehicle and the scenario — by typed key ([`Key`]) and typed
//! value ([`Value`]): the one check every edge goes through (CLI `--set`, parameter files, the
//! URL hash, stored settings, `window.ridelab.set`), and the `name=value&…` codec ([`query`]).
//!
//! A value is accepted only if it is valid on its own (its documented range: [`Settings::write`])
//! and, with the other settings, leads to a run the engine accepts ([`Settings::check_run`]).
//! [`Settings::set_many`] applies a batch at once and validates once; [`Settings::apply`] is the
//! lenient form for links and stored settings: it drops what is refused, naming each entry.

mod file;
mod key;
pub mod query;
mod value;

pub use key::{Key, Kind};
pub use value::Value;

use crate::error::InputError;
use crate::limits::Budget;
use crate::model::vehicle::{Vehicle, wheel_mass_info};
use crate::msg;
use crate::pipeline::prepared::Prepared;
use crate::pipeline::scenario::{
    Scenario, check_beta, check_dt, check_duration, check_gamma, check_speed,
};
use crate::pipeline::simulate::Plan;
use crate::road::{RoadKind, RoadSpec};

/// Longest end-stop stroke accepted (m).
pub const MAX_STROKE_M: f64 = 1.0;
/// Stiffest end stop accepted (N/m).
pub const MAX_STOP_STIFFNESS: f64 = 1e9;

/// Everything a user can set: the vehicle and the scenario (road, speed, integrator).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Settings {
    /// The vehicle parameters (Table I by default), with tyre contact and end stops.
    pub vehicle: Vehicle,
    /// Road, speed, dt, duration, γ, β.
    pub scenario: Scenario,
}

fn bounded(key: Key, x: f64, zero_ok: bool, max: f64, unit: &str) -> Result<f64, InputError> {
    let name = key.name();
    if !x.is_finite() {
        return Err(InputError::new(
            name,
            msg!("{x} is not a finite number", x = x),
        ));
    }
    if x < 0.0 || (x == 0.0 && !zero_ok) {
        let x = format!("{x:?}");
        let said = if zero_ok {
            msg!("must not be negative (got {x})", x = x)
        } else {
            msg!("must be greater than 0 (got {x})", x = x)
        };
        return Err(InputError::new(name, said));
    }
    if x > max {
        return Err(InputError::new(
            name,
            msg!(
                "must be at most {max} {unit} (got {x})",
                max = max,
                unit = unit,
                x = format!("{:?}", x)
            ),
        ));
    }
    Ok(x)
}

impl Settings {
    /// The value of `key`, or `None` for a road setting the current road does not have.
    /// A wheel-mass key gives the wheel's mass (its override or `m_wheel`).
    pub fn get(&self, key: Key) -> Option<Value> {
        let v = &self.vehicle;
        let c = &v.contact;
        let sc = &self.scenario;
        let road = &sc.road;
        Some(match key {
            Key::Param(p) => Value::Number(v.param(p)),
            Key::WheelMass(corner) => Value::Number(v.wheel_mass(corner.min(3))),
            Key::TyreContact => Value::TyreContact(c.tyre_contact),
            Key::SeatStroke => Value::optional(c.seat_stroke),
            Key::KSeatStop => Value::Number(c.k_seat_stop),
            Key::SuspStroke => Value::optional(c.susp_stroke),
            Key::KSuspStop => Value::Number(c.k_susp_stop),
            Key::Road => Value::Road(road.kind),
            Key::SpeedKmh => Value::Number(sc.speed_kmh),
            Key::Dt => Value::optional(sc.dt),
            Key::Duration => Value::optional(sc.duration),
            Key::Gamma => Value::Number(sc.gamma),
            Key::Beta => Value::Number(sc.beta),
            Key::Occupant => Value::Occupant(v.occupant.model),
            Key::OccupantParam(p) => Value::optional(v.occupant.get(p)),
            Key::RoadParam(p) if !road.has(p) => return None,
            Key::RoadParam(p) => {
                use crate::road::RoadParam as R;
                match p {
                    R::Side => Value::Side(road.side),
                    R::IsoClass => Value::IsoClass(road.iso_class),
                    R::Coherence => Value::Coherence(road.coherence),
                    R::Seed => Value::Seed(road.seed),
                    _ => Value::Number(road.number(p)?),
                }
            }
        })
    }

    /// The value of `key` as text (see [`Value::text`]).
    pub fn get_text(&self, key: Key) -> Option<String> {
        self.get(key).map(|v| v.text(key))
    }

    /// Writes one value after checking it on its own — its type and its documented range —
    /// without the checks that involve other settings (see [`Settings::validate`]). On error
    /// nothing changes and the error names the key.
    ///
    /// Choosing another road starts it from its own defaults; `road = measured` is refused
    /// unless a measured profile is loaded (it comes from a CSV file, not from text).
    pub fn write(&mut self, key: Key, value: Value) -> Result<(), InputError> {
        let name = key.name();
        if !value.fits(key) {
            return Err(InputError::new(
                name,
                msg!(
                    "'{value}' is not a value of this setting",
                    value = value.text(key)
                ),
            ));
        }
        let number = value.as_number();
        let v = &mut self.vehicle;
        let sc = &mut self.scenario;
        match (key, value) {
            (Key::Param(p), Value::Number(x)) => v.put(p, p.info().check(x)?),
            (Key::WheelMass(corner), Value::Number(x)) => {
                let kg = wheel_mass_info()
                    .check(x)
                    .map_err(|e| InputError::new(name, e.message))?;
                *v.wheel_mass_override_mut(corner.min(3)) = Some(kg);
            }
            (Key::TyreContact, Value::TyreContact(t)) => v.contact.tyre_contact = t,
            (Key::SeatStroke, _) => {
                v.contact.seat_stroke = number
                    .map(|x| bounded(key, x, false, MAX_STROKE_M, "m"))
                    .transpose()?;
            }
            (Key::SuspStroke, _) => {
                v.contact.susp_stroke = number
                    .map(|x| bounded(key, x, false, MAX_STROKE_M, "m"))
                    .transpose()?;
            }
            (Key::KSeatStop, Value::Number(x)) => {
                v.contact.k_seat_stop = bounded(key, x, false, MAX_STOP_STIFFNESS, "N/m")?;
            }
            (Key::KSuspStop, Value::Number(x)) => {
                v.contact.k_susp_stop = bounded(key, x, false, MAX_STOP_STIFFNESS, "N/m")?;
            }
            (Key::Occupant, Value::Occupant(m)) => v.occupant.model = m,
            (Key::OccupantParam(p), _) => v.occupant.put(p, number)?,
            (Key::Road, Value::Road(kind)) if kind == sc.road.kind => {}
            (Key::Road, Value::Road(RoadKind::Measured)) => {
                return Err(InputError::new(
                    "road",
                    msg!(
                        "a measured road comes from a CSV file (x,z_left[,z_right]): open one \
                     with \"Open road CSV…\" in the page or --road-file on the command line"
                    ),
                ));
            }
            (Key::Road, Value::Road(kind)) => sc.road = RoadSpec::new(kind),
            (Key::SpeedKmh, Value::Number(x)) => sc.speed_kmh = check_speed(x)?,
            (Key::Dt, _) => sc.dt = number.map(check_dt).transpose()?,
            (Key::Duration, _) => sc.duration = number.map(check_duration).transpose()?,
            (Key::Gamma, Value::Number(x)) => sc.gamma = check_gamma(x)?,
            (Key::Beta, Value::Number(x)) => sc.beta = check_beta(x)?,
            (Key::RoadParam(p), _) => {
                use crate::road::RoadParam as R;
                if !sc.road.has(p) {
                    return Err(sc.road.not_a_setting(p));
                }
                let mut next = sc.road.clone();
                match (p, value) {
                    (R::Side, Value::Side(s)) => next.side = s,
                    (R::IsoClass, Value::IsoClass(c)) => next.iso_class = c,
                    (R::Coherence, Value::Coherence(c)) => next.coherence = c,
                    (R::Seed, Value::Seed(s)) => next.seed = s,
                    (_, Value::Number(x)) => {
                        if let Some(slot) = next.number_mut(p) {
                            *slot = x;
                        }
                    }
                    _ => {}
                }
                next.check(p)?;
                sc.road = next;
            }
            // `fits` has matched every key with its value type above.
            _ => {}
        }
        Ok(())
    }

    /// The checks that involve several settings: the vehicle (the seat between the axles and
    /// the wheels), the scenario (Newmark γ and β together) and the road (every setting).
    pub fn validate(&self) -> Result<(), InputError> {
        self.vehicle.validate()?;
        self.scenario.validate()?;
        self.scenario.road.build().map(drop)
    }

    /// Checks that the engine accepts the run these settings lead to within `budget`
    /// ([`crate::limits::CLI`] for the command line, [`crate::limits::PAGE`] for the page: its
    /// steps, and the bytes of the rows it stores and of the comfort window), and gives its
    /// plan. The error names the setting to change and says which way (a high speed: lower
    /// it; a tiny dt: raise it; a long duration: shorten it).
    pub fn check_run(&self, budget: Budget) -> Result<Plan, InputError> {
        self.prepare(budget).map(|p| p.plan)
    }

    /// As [`Settings::check_run`], keeping what it built (the road, the assembly, the modes,
    /// the plan, the factored integrator) for the run itself.
    pub fn prepare(&self, budget: Budget) -> Result<Prepared, InputError> {
        self.validate()?;
        Prepared::new(&self.vehicle, &self.scenario, budget)
    }

    /// Sets one value: [`Settings::write`], then [`Settings::validate`]. On error nothing
    /// changes and the error names the field.
    pub fn set(&mut self, key: Key, value: Value) -> Result<(), InputError> {
        self.set_many(&[(key, value)])
    }

    /// Parses `text` for the setting called `name` and sets it (text arriving at an edge: a
    /// test, a typed field). Errors name the setting.
    pub fn set_text(&mut self, name: &str, text: &str) -> Result<(), InputError> {
        let key = Key::parse(name)?;
        self.set(key, key.value(text)?)
    }

    /// Applies the settings string `encoded` (`query::encode` of [`Settings::to_query`], the
    /// text a web worker rebuilds a job from) as one batch ([`Settings::set_many`]); refused
    /// naming `field` if it does not decode, else the first refused entry.
    pub fn set_encoded(&mut self, field: &str, encoded: &str) -> Result<(), InputError> {
        let text = query::decode(encoded).map_err(|e| InputError::new(field, e))?;
        let (entries, errors) = query::parse(&text);
        if let Some(e) = errors.into_iter().next() {
            return Err(e);
        }
        self.set_many(&entries)
    }

    /// Applies a batch at once — `road` entries first (a new road starts from its defaults),
    /// then the others in order — and validates once, so entries that constrain each other
    /// (moving both axles and the seat) need no particular order. All or nothing: on error
    /// nothing changes and the error names the first refused entry or field.
    pub fn set_many(&mut self, entries: &[(Key, Value)]) -> Result<(), InputError> {
        let mut next = self.clone();
        let roads = entries.iter().filter(|(k, _)| *k == Key::Road);
        let rest = entries.iter().filter(|(k, _)| *k != Key::Road);
        for (k, v) in roads.chain(rest) {
            next.write(*k, *v)?;
        }
        next.validate()?;
        *self = next;
        Ok(())
    }

    /// The lenient form of [`Settings::set_many`] for links and stored settings: every entry
    /// that is refused — on its own, or because the run it leads to would be refused (within
    /// `budget`) — is left out, and its error returned; the others are applied. The result
    /// always passes [`Settings::check_run`] if `self` did.
    pub fn apply(&mut self, entries: &[(Key, Value)], budget: Budget) -> Vec<InputError> {
        let mut errors = Vec::new();
        // Each entry on its own (road first, as set_many applies them).
        let mut probe = self.clone();
        let mut kept: Vec<(Key, Value)> = Vec::new();
        let roads = entries.iter().filter(|(k, _)| *k == Key::Road);
        let rest = entries.iter().filter(|(k, _)| *k != Key::Road);
        for (k, v) in roads.chain(rest) {
            match probe.write(*k, *v) {
                Ok(()) => kept.push((*k, *v)),
                Err(e) => errors.push(e),
            }
        }
        // Together: drop the entry the refusal names (else the last one) until the run is
        // accepted. Each round drops one entry, so this ends.
        loop {
            let mut next = self.clone();
            let result = next
                .set_many(&kept)
                .and_then(|()| next.check_run(budget).map(drop));
            match result {
                Ok(()) => {
                    *self = next;
                    return errors;
                }
                Err(e) => {
                    let Some(i) = kept
                        .iter()
                        .rposition(|(k, _)| k.name() == e.field)
                        .or_else(|| kept.len().checked_sub(1))
                    else {
                        // Nothing left to drop: `self` itself is refused; keep it as it is.
                        errors.push(e);
                        return errors;
                    };
                    let (k, v) = kept.remove(i);
                    errors.push(if k.name() == e.field {
                        e
                    } else {
                        InputError::new(k.name(), msg!("{value} refused: {field}: {why}", value = v.text(k), field = e.field, why => e.message))
                    });
                }
            }
        }
    }

    /// Parses a settings string (`name=value&…`, see [`query::parse`]) and applies what the
    /// engine accepts ([`Settings::apply`], runs within `budget`); returns every refusal, from
    /// the parse and from the check, in order.
    pub fn apply_query(&mut self, text: &str, budget: Budget) -> Vec<InputError> {
        let (entries, mut errors) = query::parse(text);
        errors.extend(self.apply(&entries, budget));
        errors
    }

    /// Every setting that differs from the defaults, as (key, value) in [`Key::all`] order:
    /// vehicle parameters, wheel-mass overrides, contact, then `road`, `speed_kmh`, `dt`,
    /// `duration`, `gamma`, `beta`, then the road's own settings that differ from that
    /// road's defaults. A measured road is not listed (its profile is a file).
    pub fn entries(&self) -> Vec<(Key, Value)> {
        let defaults = Settings {
            scenario: Scenario {
                road: RoadSpec::new(self.scenario.road.kind),
                ..Scenario::default()
            },
            ..Settings::default()
        };
        let overrides = self.vehicle.wheel_mass_overrides();
        Key::all()
            .filter_map(|k| {
                let v = match k {
                    Key::WheelMass(c) => Value::Number(overrides[c]?),
                    Key::Road if self.scenario.road.kind == RoadKind::Measured => return None,
                    Key::Road => {
                        let v = self.get(k)?;
                        return (v != Value::Road(Scenario::default().road.kind)).then_some((k, v));
                    }
                    Key::RoadParam(_) if self.scenario.road.kind == RoadKind::Measured => {
                        return None;
                    }
                    _ => self.get(k)?,
                };
                (matches!(k, Key::WheelMass(_)) || defaults.get(k) != Some(v)).then_some((k, v))
            })
            .collect()
    }

    /// The non-default settings as `name=value&…` (percent-encoded), or `""` for all defaults.
    pub fn to_query(&self) -> String {
        query::to_query(&self.entries())
    }
}
