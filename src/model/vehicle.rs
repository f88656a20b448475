//! The vehicle: every parameter of the 8-DOF model, with the paper's Table I as default.

use serde::{Deserialize, Serialize};

use crate::error::{InputError, require_non_negative, require_positive};
use crate::model::contact::Contact;

/// Number of degrees of freedom of the full-vehicle model.
pub const NDOF: usize = 8;

/// Names of the degrees of freedom, in the order used everywhere (MODEL.md).
pub const DOF_NAMES: [&str; NDOF] = [
    "seat", "body", "pitch", "roll", "wheel_fl", "wheel_rl", "wheel_fr", "wheel_rr",
];

/// Names of the four wheel corners, in DOF order (wheel `i` is DOF `4 + i`).
pub const CORNERS: [&str; 4] = ["fl", "rl", "fr", "rr"];

/// Standard gravity (m/s²), used for the static loads only.
pub const GRAVITY: f64 = 9.80665;

/// All parameters of the full-vehicle model. SI units; defaults are the paper's Table I.
///
/// Sign conventions (MODEL.md): heights up, pitch θ positive when the front goes down,
/// roll φ positive when the left goes up.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Vehicle {
    /// Passenger and seat mass (kg). Default 80.
    pub m_seat: f64,
    /// Sprung body mass (kg). Default 1500.
    pub m_body: f64,
    /// Mass of each wheel (kg), unless a corner override is set. Default 50.
    pub m_wheel: f64,
    /// Front-left wheel mass override (kg). Default: none (uses `m_wheel`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub m_wheel_fl: Option<f64>,
    /// Rear-left wheel mass override (kg). Default: none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub m_wheel_rl: Option<f64>,
    /// Front-right wheel mass override (kg). Default: none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub m_wheel_fr: Option<f64>,
    /// Rear-right wheel mass override (kg). Default: none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub m_wheel_rr: Option<f64>,
    /// Body inertia about the lateral axis, pitch (kg·m²); the paper's "x axis". Default 1680.
    pub i_pitch: f64,
    /// Body inertia about the longitudinal axis, roll (kg·m²); the paper's "y axis". Default 1500.
    pub i_roll: f64,
    /// Seat cushion stiffness (N/m). Default 8000.
    pub k_seat: f64,
    /// Seat cushion damping (N·s/m). Default 600.
    pub c_seat: f64,
    /// Stiffness of each front suspension (N/m). Default 30000.
    pub k_front: f64,
    /// Damping of each front suspension (N·s/m). Default 1200.
    pub c_front: f64,
    /// Stiffness of each rear suspension (N/m). Default 20000.
    pub k_rear: f64,
    /// Damping of each rear suspension (N·s/m). Default 1000.
    pub c_rear: f64,
    /// Stiffness of each front tyre (N/m). Default 150000.
    pub k_tire_front: f64,
    /// Damping of each front tyre (N·s/m). Default 60.
    pub c_tire_front: f64,
    /// Stiffness of each rear tyre (N/m). Default 120000.
    pub k_tire_rear: f64,
    /// Damping of each rear tyre (N·s/m). Default 50 (Table I says "rear left"; it is both).
    pub c_tire_rear: f64,
    /// Distance from the centre of gravity G to the front axle, L_f (m). Default 1.4.
    pub l_front: f64,
    /// Distance from G to the rear axle, L_R (m). Default 1.1.
    pub l_rear: f64,
    /// Distance from G to the left wheels, L_l (m). Default 0.75.
    pub l_left: f64,
    /// Distance from G to the right wheels, L_r (m). Default 0.75.
    pub l_right: f64,
    /// Seat position behind the front axle, L_psf (m). Default 1.0.
    pub seat_from_front: f64,
    /// Seat position right of the left wheels, L_psl (m). Default 0.4.
    pub seat_from_left: f64,
    /// Beyond the paper: tyre contact (`linear` | `liftoff`) and the seat's and struts' end
    /// stops. Default [`Contact::paper`]: the paper's linear tyres, no stops. Left out of the
    /// JSON while it is the default.
    #[serde(default, skip_serializing_if = "Contact::is_paper")]
    pub contact: Contact,
}

impl Default for Vehicle {
    fn default() -> Self {
        Self::paper()
    }
}

/// Which group of the interface a parameter belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Group {
    /// Seat cushion stiffness and damping, seat mass.
    Seat,
    /// Front suspension.
    Front,
    /// Rear suspension.
    Rear,
    /// Tyres.
    Tyres,
    /// Masses and inertias.
    Masses,
    /// Geometry, including where the seat sits.
    Geometry,
}

/// Description of one named vehicle parameter (for the CLI, JSON files, URL hash and UI).
#[derive(Debug, Clone, Copy)]
pub struct ParamInfo {
    /// Canonical name (MODEL.md).
    pub name: &'static str,
    /// Unit, as shown to the user.
    pub unit: &'static str,
    /// What the parameter is.
    pub meaning: &'static str,
    /// Interface group.
    pub group: Group,
    /// Suggested slider range (min, max), in the parameter's unit.
    pub range: (f64, f64),
    /// Whether a slider should be logarithmic (stiffness, damping).
    pub log: bool,
    /// Whether zero is an allowed value (damping); otherwise the value must be > 0
    /// (positions of the seat may be 0).
    pub zero_ok: bool,
}

const fn p(
    name: &'static str,
    unit: &'static str,
    meaning: &'static str,
    group: Group,
    range: (f64, f64),
    log: bool,
    zero_ok: bool,
) -> ParamInfo {
    ParamInfo {
        name,
        unit,
        meaning,
        group,
        range,
        log,
        zero_ok,
    }
}

/// Every vehicle parameter, in interface order. Corner overrides of the wheel mass
/// (`m_wheel_fl` …) are accepted by [`Vehicle::set`] but are not listed here.
pub const PARAMETERS: &[ParamInfo] = &[
    p(
        "k_seat",
        "N/m",
        "seat cushion stiffness",
        Group::Seat,
        (1000.0, 100_000.0),
        true,
        false,
    ),
    p(
        "c_seat",
        "N·s/m",
        "seat cushion damping",
        Group::Seat,
        (10.0, 10_000.0),
        true,
        true,
    ),
    p(
        "m_seat",
        "kg",
        "passenger and seat mass",
        Group::Seat,
        (20.0, 200.0),
        false,
        false,
    ),
    p(
        "k_front",
        "N/m",
        "each front suspension stiffness",
        Group::Front,
        (5000.0, 200_000.0),
        true,
        false,
    ),
    p(
        "c_front",
        "N·s/m",
        "each front suspension damping",
        Group::Front,
        (50.0, 20_000.0),
        true,
        true,
    ),
    p(
        "k_rear",
        "N/m",
        "each rear suspension stiffness",
        Group::Rear,
        (5000.0, 200_000.0),
        true,
        false,
    ),
    p(
        "c_rear",
        "N·s/m",
        "each rear suspension damping",
        Group::Rear,
        (50.0, 20_000.0),
        true,
        true,
    ),
    p(
        "k_tire_front",
        "N/m",
        "each front tyre stiffness",
        Group::Tyres,
        (20_000.0, 1_000_000.0),
        true,
        false,
    ),
    p(
        "c_tire_front",
        "N·s/m",
        "each front tyre damping",
        Group::Tyres,
        (1.0, 5000.0),
        true,
        true,
    ),
    p(
        "k_tire_rear",
        "N/m",
        "each rear tyre stiffness",
        Group::Tyres,
        (20_000.0, 1_000_000.0),
        true,
        false,
    ),
    p(
        "c_tire_rear",
        "N·s/m",
        "each rear tyre damping",
        Group::Tyres,
        (1.0, 5000.0),
        true,
        true,
    ),
    p(
        "m_body",
        "kg",
        "sprung body mass",
        Group::Masses,
        (300.0, 5000.0),
        false,
        false,
    ),
    p(
        "m_wheel",
        "kg",
        "mass of each wheel",
        Group::Masses,
        (10.0, 200.0),
        false,
        false,
    ),
    p(
        "i_pitch",
        "kg·m²",
        "body pitch inertia",
        Group::Masses,
        (200.0, 10_000.0),
        false,
        false,
    ),
    p(
        "i_roll",
        "kg·m²",
        "body roll inertia",
        Group::Masses,
        (200.0, 10_000.0),
        false,
        false,
    ),
    p(
        "l_front",
        "m",
        "centre of gravity to front axle",
        Group::Geometry,
        (0.3, 3.0),
        false,
        false,
    ),
    p(
        "l_rear",
        "m",
        "centre of gravity to rear axle",
        Group::Geometry,
        (0.3, 3.0),
        false,
        false,
    ),
    p(
        "l_left",
        "m",
        "centre of gravity to left wheels",
        Group::Geometry,
        (0.3, 1.5),
        false,
        false,
    ),
    p(
        "l_right",
        "m",
        "centre of gravity to right wheels",
        Group::Geometry,
        (0.3, 1.5),
        false,
        false,
    ),
    p(
        "seat_from_front",
        "m",
        "seat behind the front axle",
        Group::Geometry,
        (0.0, 3.0),
        false,
        true,
    ),
    p(
        "seat_from_left",
        "m",
        "seat right of the left wheels",
        Group::Geometry,
        (0.0, 1.5),
        false,
        true,
    ),
];

/// Corner overrides of the wheel mass, in corner order.
pub const WHEEL_MASS_OVERRIDES: [&str; 4] =
    ["m_wheel_fl", "m_wheel_rl", "m_wheel_fr", "m_wheel_rr"];

/// The name → field table of the scalar parameters, written once for reading and writing.
macro_rules! scalar_fields {
    ($($field:ident),* $(,)?) => {
        impl Vehicle {
            /// The scalar field called `name`.
            fn scalar(&self, name: &str) -> Option<f64> {
                match name {
                    $(stringify!($field) => Some(self.$field),)*
                    _ => None,
                }
            }

            /// The scalar field called `name`, to write.
            fn scalar_mut(&mut self, name: &str) -> Option<&mut f64> {
                match name {
                    $(stringify!($field) => Some(&mut self.$field),)*
                    _ => None,
                }
            }
        }
    };
}

scalar_fields!(
    m_seat,
    m_body,
    m_wheel,
    i_pitch,
    i_roll,
    k_seat,
    c_seat,
    k_front,
    c_front,
    k_rear,
    c_rear,
    k_tire_front,
    c_tire_front,
    k_tire_rear,
    c_tire_rear,
    l_front,
    l_rear,
    l_left,
    l_right,
    seat_from_front,
    seat_from_left,
);

impl Vehicle {
    /// The paper's Table I.
    pub fn paper() -> Self {
        Self {
            m_seat: 80.0,
            m_body: 1500.0,
            m_wheel: 50.0,
            m_wheel_fl: None,
            m_wheel_rl: None,
            m_wheel_fr: None,
            m_wheel_rr: None,
            i_pitch: 1680.0,
            i_roll: 1500.0,
            k_seat: 8000.0,
            c_seat: 600.0,
            k_front: 30000.0,
            c_front: 1200.0,
            k_rear: 20000.0,
            c_rear: 1000.0,
            k_tire_front: 150_000.0,
            c_tire_front: 60.0,
            k_tire_rear: 120_000.0,
            c_tire_rear: 50.0,
            l_front: 1.4,
            l_rear: 1.1,
            l_left: 0.75,
            l_right: 0.75,
            seat_from_front: 1.0,
            seat_from_left: 0.4,
            contact: Contact::paper(),
        }
    }

    /// Builder: sets a parameter by name, panicking on a bad name or value.
    /// Meant for tests and examples with literal values; use [`Vehicle::set`] for user input.
    #[must_use]
    pub fn with(mut self, name: &str, value: f64) -> Self {
        if let Err(e) = self.set(name, value) {
            panic!("Vehicle::with: {e}");
        }
        self
    }

    /// Wheelbase L_f + L_R (m).
    pub fn wheelbase(&self) -> f64 {
        self.l_front + self.l_rear
    }

    /// Mass of wheel `corner` (0 = fl, 1 = rl, 2 = fr, 3 = rr), in kg.
    pub fn wheel_mass(&self, corner: usize) -> f64 {
        let o = [
            self.m_wheel_fl,
            self.m_wheel_rl,
            self.m_wheel_fr,
            self.m_wheel_rr,
        ];
        o[corner].unwrap_or(self.m_wheel)
    }

    /// The value of a parameter by canonical name, or `None` for an unknown name.
    pub fn get(&self, name: &str) -> Option<f64> {
        if let Some(i) = WHEEL_MASS_OVERRIDES.iter().position(|n| *n == name) {
            return Some(self.wheel_mass(i));
        }
        self.scalar(name)
    }

    /// Whether `name` is a vehicle parameter.
    pub fn is_parameter(name: &str) -> bool {
        Self::paper().get(name).is_some()
    }

    /// Sets a parameter by canonical name. Refuses an unknown name or a value out of its
    /// physical domain (a non-finite number, a mass, inertia, stiffness or length ≤ 0, a
    /// negative damping, a seat off the body) with an error naming the field; on error
    /// nothing changes.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), InputError> {
        let mut next = self.clone();
        next.set_field(name, value)?;
        next.validate()?;
        *self = next;
        Ok(())
    }

    /// Sets one field after checking its own domain, without the cross-field checks of
    /// [`Vehicle::validate`].
    fn set_field(&mut self, name: &str, value: f64) -> Result<(), InputError> {
        let next = self;
        if let Some(i) = WHEEL_MASS_OVERRIDES.iter().position(|n| *n == name) {
            require_positive(name, value)?;
            let slot = match i {
                0 => &mut next.m_wheel_fl,
                1 => &mut next.m_wheel_rl,
                2 => &mut next.m_wheel_fr,
                _ => &mut next.m_wheel_rr,
            };
            *slot = Some(value);
        } else {
            let info = PARAMETERS.iter().find(|p| p.name == name).ok_or_else(|| {
                InputError::new(
                    name,
                    format!(
                        "unknown parameter (known: {}, m_wheel_fl, m_wheel_rl, m_wheel_fr, m_wheel_rr)",
                        PARAMETERS.iter().map(|p| p.name).collect::<Vec<_>>().join(", ")
                    ),
                )
            })?;
            if info.zero_ok {
                require_non_negative(name, value)?;
            } else {
                require_positive(name, value)?;
            }
            let slot = next.scalar_mut(name).ok_or_else(|| {
                InputError::new(name, "listed in PARAMETERS but not a field of Vehicle")
            })?;
            *slot = value;
        }
        Ok(())
    }

    /// Checks every field; the first offending field is named in the error.
    pub fn validate(&self) -> Result<(), InputError> {
        for info in PARAMETERS {
            let v = self.get(info.name).unwrap_or(f64::NAN);
            if info.zero_ok {
                require_non_negative(info.name, v)?;
            } else {
                require_positive(info.name, v)?;
            }
        }
        for (i, name) in WHEEL_MASS_OVERRIDES.iter().enumerate() {
            require_positive(name, self.wheel_mass(i))?;
        }
        if self.seat_from_front > self.wheelbase() {
            return Err(InputError::new(
                "seat_from_front",
                format!(
                    "the seat must sit between the axles: {} m is behind the rear axle ({} m from the front)",
                    self.seat_from_front,
                    self.wheelbase()
                ),
            ));
        }
        let track = self.l_left + self.l_right;
        if self.seat_from_left > track {
            return Err(InputError::new(
                "seat_from_left",
                format!(
                    "the seat must sit between the wheels: {} m is outside the track ({track} m)",
                    self.seat_from_left
                ),
            ));
        }
        self.contact.validate()
    }

    /// Reads a parameter file (the JSON that `ridelab params` prints). Unknown fields,
    /// wrong types and out-of-domain values are refused naming the field. Fields left out
    /// keep the paper's values.
    pub fn from_json(text: &str) -> Result<Self, InputError> {
        let value: serde_json::Value = serde_json::from_str(text)
            .map_err(|e| InputError::new("parameters", format!("not valid JSON ({e})")))?;
        let obj = value.as_object().ok_or_else(|| {
            InputError::new("parameters", "expected a JSON object of name: number")
        })?;
        let mut v = Self::paper();
        for (name, val) in obj {
            // TEMPORARY (physics branch): the contact settings as the nested object that
            // `to_json` writes; the lead's typed settings will replace this.
            if name == "contact" {
                v.contact = serde_json::from_value(val.clone())
                    .map_err(|e| InputError::new("contact", e.to_string()))?;
                continue;
            }
            if !Self::is_parameter(name) {
                return Err(InputError::new(name.as_str(), "unknown parameter"));
            }
            let x = val.as_f64().ok_or_else(|| {
                InputError::new(name.as_str(), format!("expected a number, got {val}"))
            })?;
            v.set_field(name, x)?;
        }
        v.validate()?;
        Ok(v)
    }

    /// The parameters as pretty JSON (read back by [`Vehicle::from_json`]).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Static equilibrium under gravity: tyre loads (N, compression positive) in corner
    /// order fl, rl, fr, rr. Their sum is the total weight.
    pub fn static_tyre_loads(&self) -> [f64; 4] {
        crate::model::assembly::Assembly::new(self).static_tyre_loads()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_parameter_is_a_field() {
        for p in PARAMETERS {
            let mut v = Vehicle::paper();
            let x = v.get(p.name).expect("listed parameters can be read");
            let y = x * 1.01 + if p.zero_ok { 0.0 } else { 1e-3 };
            // Geometry may refuse a larger value (seat outside the body); any refusal is
            // about that, never an unknown field.
            match v.set(p.name, y) {
                Ok(()) => assert_eq!(v.get(p.name), Some(y), "{}", p.name),
                Err(e) => assert!(e.message.contains("seat"), "{}: {e}", p.name),
            }
        }
        assert_eq!(Vehicle::paper().get("nonsense"), None);
    }
}
