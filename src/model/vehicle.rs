//! The vehicle: every parameter of the 8-DOF model, with the paper's Table I as default.

use crate::error::InputError;
use crate::model::contact::Contact;
use crate::model::occupant::Occupant;
use crate::msg;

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
///
/// As a parameter file (JSON) it reads and writes flat `name: value` pairs by the canonical
/// names of [`crate::settings::Key`]; reading one validates it.
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    /// Passenger and seat mass (kg). Default 80.
    pub m_seat: f64,
    /// Sprung body mass (kg). Default 1500.
    pub m_body: f64,
    /// Mass of each wheel (kg), unless a corner override is set. Default 50.
    pub m_wheel: f64,
    /// Front-left wheel mass override (kg). Default: none (uses `m_wheel`).
    pub m_wheel_fl: Option<f64>,
    /// Rear-left wheel mass override (kg). Default: none.
    pub m_wheel_rl: Option<f64>,
    /// Front-right wheel mass override (kg). Default: none.
    pub m_wheel_fr: Option<f64>,
    /// Rear-right wheel mass override (kg). Default: none.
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
    /// Tyre contact and end stops (beyond the paper). Default: the paper's linear tyres, no
    /// end stops.
    pub contact: Contact,
    /// The occupant of the seat column on a measured floor ([`crate::seat`]; the 8-DOF car
    /// does not use it). Default: rigid, Giacomin's 75 kg model for `one_dof`.
    pub occupant: Occupant,
}

impl Default for Vehicle {
    fn default() -> Self {
        Self::paper()
    }
}

/// Which group of the interface a parameter belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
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

/// Description of one scalar vehicle parameter (for the CLI, JSON files, URL hash and UI).
#[derive(Debug, Clone, Copy)]
pub struct ParamInfo {
    /// The parameter.
    pub param: Param,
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
    /// Whether zero is an allowed value (damping, seat position); otherwise the value must
    /// be > 0.
    pub zero_ok: bool,
    /// Largest accepted value, in the parameter's unit: beyond it the number describes no
    /// car (and would only make the run fail or overflow). The valid range is
    /// (0 or [0 if `zero_ok`], `max`].
    pub max: f64,
}

impl ParamInfo {
    /// Checks `value` against this parameter's own range; the error names the parameter.
    pub fn check(&self, value: f64) -> Result<f64, InputError> {
        let (name, unit) = (self.name, self.unit);
        if !value.is_finite() {
            return Err(InputError::new(
                name,
                msg!("{value} is not a finite number", value = value),
            ));
        }
        if self.zero_ok && value < 0.0 {
            return Err(InputError::new(
                name,
                msg!(
                    "must not be negative (got {value})",
                    value = format!("{:?}", value)
                ),
            ));
        }
        if !self.zero_ok && value <= 0.0 {
            return Err(InputError::new(
                name,
                msg!(
                    "must be greater than 0 (got {value})",
                    value = format!("{:?}", value)
                ),
            ));
        }
        if value > self.max {
            return Err(InputError::new(
                name,
                msg!(
                    "must be at most {max} {unit} (got {value})",
                    max = self.max,
                    unit = unit,
                    value = format!("{:?}", value)
                ),
            ));
        }
        Ok(value)
    }
}

/// The scalar parameters, written once: the [`Param`] enum, the [`PARAMETERS`] table (in
/// interface order) and the field each one reads and writes.
macro_rules! parameters {
    ($($variant:ident => $field:ident, $unit:literal, $meaning:literal, $group:ident,
       ($lo:expr, $hi:expr), log: $log:literal, zero_ok: $zero:literal, max: $max:expr;)*) => {
        /// A scalar vehicle parameter (a field of [`Vehicle`]), in interface order.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum Param {
            $(
                #[doc = concat!("`", stringify!($field), "` (", $unit, "): ", $meaning, ".")]
                $variant,
            )*
        }

        /// Every scalar vehicle parameter, in interface order (the order of [`Param`]).
        pub const PARAMETERS: &[ParamInfo] = &[
            $(ParamInfo {
                param: Param::$variant,
                name: stringify!($field),
                unit: $unit,
                meaning: $meaning,
                group: Group::$group,
                range: ($lo, $hi),
                log: $log,
                zero_ok: $zero,
                max: $max,
            },)*
        ];

        impl Vehicle {
            /// The value of parameter `p`.
            pub fn param(&self, p: Param) -> f64 {
                match p {
                    $(Param::$variant => self.$field,)*
                }
            }

            /// The field of parameter `p`, to write.
            fn param_mut(&mut self, p: Param) -> &mut f64 {
                match p {
                    $(Param::$variant => &mut self.$field,)*
                }
            }
        }
    };
}

parameters! {
    KSeat => k_seat, "N/m", "seat cushion stiffness", Seat, (1000.0, 100_000.0),
        log: true, zero_ok: false, max: 1e7;
    CSeat => c_seat, "N·s/m", "seat cushion damping", Seat, (10.0, 10_000.0),
        log: true, zero_ok: true, max: 1e6;
    MSeat => m_seat, "kg", "passenger and seat mass", Seat, (20.0, 200.0),
        log: false, zero_ok: false, max: 2000.0;
    KFront => k_front, "N/m", "each front suspension stiffness", Front, (5000.0, 200_000.0),
        log: true, zero_ok: false, max: 1e7;
    CFront => c_front, "N·s/m", "each front suspension damping", Front, (50.0, 20_000.0),
        log: true, zero_ok: true, max: 1e6;
    KRear => k_rear, "N/m", "each rear suspension stiffness", Rear, (5000.0, 200_000.0),
        log: true, zero_ok: false, max: 1e7;
    CRear => c_rear, "N·s/m", "each rear suspension damping", Rear, (50.0, 20_000.0),
        log: true, zero_ok: true, max: 1e6;
    KTireFront => k_tire_front, "N/m", "each front tyre stiffness", Tyres, (20_000.0, 1_000_000.0),
        log: true, zero_ok: false, max: 1e8;
    CTireFront => c_tire_front, "N·s/m", "each front tyre damping", Tyres, (1.0, 5000.0),
        log: true, zero_ok: true, max: 1e6;
    KTireRear => k_tire_rear, "N/m", "each rear tyre stiffness", Tyres, (20_000.0, 1_000_000.0),
        log: true, zero_ok: false, max: 1e8;
    CTireRear => c_tire_rear, "N·s/m", "each rear tyre damping", Tyres, (1.0, 5000.0),
        log: true, zero_ok: true, max: 1e6;
    MBody => m_body, "kg", "sprung body mass", Masses, (300.0, 5000.0),
        log: false, zero_ok: false, max: 1e5;
    MWheel => m_wheel, "kg", "mass of each wheel", Masses, (10.0, 200.0),
        log: false, zero_ok: false, max: 5000.0;
    IPitch => i_pitch, "kg·m²", "body pitch inertia", Masses, (200.0, 10_000.0),
        log: false, zero_ok: false, max: 1e6;
    IRoll => i_roll, "kg·m²", "body roll inertia", Masses, (200.0, 10_000.0),
        log: false, zero_ok: false, max: 1e6;
    LFront => l_front, "m", "centre of gravity to front axle", Geometry, (0.3, 3.0),
        log: false, zero_ok: false, max: 10.0;
    LRear => l_rear, "m", "centre of gravity to rear axle", Geometry, (0.3, 3.0),
        log: false, zero_ok: false, max: 10.0;
    LLeft => l_left, "m", "centre of gravity to left wheels", Geometry, (0.3, 1.5),
        log: false, zero_ok: false, max: 10.0;
    LRight => l_right, "m", "centre of gravity to right wheels", Geometry, (0.3, 1.5),
        log: false, zero_ok: false, max: 10.0;
    SeatFromFront => seat_from_front, "m", "seat behind the front axle", Geometry, (0.0, 3.0),
        log: false, zero_ok: true, max: 10.0;
    SeatFromLeft => seat_from_left, "m", "seat right of the left wheels", Geometry, (0.0, 1.5),
        log: false, zero_ok: true, max: 10.0;
}

impl Param {
    /// This parameter's description (name, unit, range).
    pub fn info(self) -> &'static ParamInfo {
        &PARAMETERS[self as usize]
    }

    /// The canonical name, e.g. `k_seat`.
    pub fn name(self) -> &'static str {
        self.info().name
    }
}

/// The range of a wheel-mass override: that of `m_wheel`.
pub fn wheel_mass_info() -> &'static ParamInfo {
    Param::MWheel.info()
}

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
            contact: Contact::default(),
            occupant: Occupant::default(),
        }
    }

    /// Builder: sets parameter `p`, panicking on a refused value. Meant for tests and
    /// examples with literal values; user input goes through [`crate::settings::Settings`].
    #[must_use]
    pub fn with(mut self, p: Param, value: f64) -> Self {
        if let Err(e) = self.set(p, value) {
            panic!("Vehicle::with: {e}");
        }
        self
    }

    /// Builder: sets the mass override of wheel `corner` (0 = fl, 1 = rl, 2 = fr, 3 = rr),
    /// panicking on a refused value (tests and examples).
    #[must_use]
    pub fn with_wheel_mass(mut self, corner: usize, kg: f64) -> Self {
        if let Err(e) = wheel_mass_info().check(kg) {
            panic!("Vehicle::with_wheel_mass: {e}");
        }
        *self.wheel_mass_override_mut(corner) = Some(kg);
        self
    }

    /// Sets parameter `p` after checking its own range, then the whole vehicle; on error
    /// nothing changes and the error names the field.
    pub fn set(&mut self, p: Param, value: f64) -> Result<(), InputError> {
        let mut next = self.clone();
        *next.param_mut(p) = p.info().check(value)?;
        next.validate()?;
        *self = next;
        Ok(())
    }

    /// Writes parameter `p` without any check (callers validate the whole vehicle after a
    /// batch of writes, see [`crate::settings::Settings::set_many`]).
    pub fn put(&mut self, p: Param, value: f64) {
        *self.param_mut(p) = value;
    }

    /// Wheelbase L_f + L_R (m).
    pub fn wheelbase(&self) -> f64 {
        self.l_front + self.l_rear
    }

    /// The mass overrides, corner order fl, rl, fr, rr (kg; `None` = `m_wheel`).
    pub fn wheel_mass_overrides(&self) -> [Option<f64>; 4] {
        [
            self.m_wheel_fl,
            self.m_wheel_rl,
            self.m_wheel_fr,
            self.m_wheel_rr,
        ]
    }

    /// The mass override of wheel `corner` (0 = fl … 3 = rr), to write.
    pub fn wheel_mass_override_mut(&mut self, corner: usize) -> &mut Option<f64> {
        match corner {
            0 => &mut self.m_wheel_fl,
            1 => &mut self.m_wheel_rl,
            2 => &mut self.m_wheel_fr,
            _ => &mut self.m_wheel_rr,
        }
    }

    /// Mass of wheel `corner` (0 = fl, 1 = rl, 2 = fr, 3 = rr), in kg.
    pub fn wheel_mass(&self, corner: usize) -> f64 {
        self.wheel_mass_overrides()[corner].unwrap_or(self.m_wheel)
    }

    /// Checks every field against its own range, then the geometry (the seat between the
    /// axles and the wheels) and the contact settings; the first offending field is named.
    pub fn validate(&self) -> Result<(), InputError> {
        for info in PARAMETERS {
            info.check(self.param(info.param))?;
        }
        for (corner, o) in self.wheel_mass_overrides().iter().enumerate() {
            if let Some(m) = o {
                wheel_mass_info().check(*m).map_err(|e| {
                    InputError::new(format!("m_wheel_{}", CORNERS[corner]), e.message)
                })?;
            }
        }
        if self.seat_from_front > self.wheelbase() {
            return Err(InputError::new(
                "seat_from_front",
                msg!(
                    "the seat must sit between the axles: {seat_from_front} m is behind the rear axle ({wheelbase} m from the front)",
                    seat_from_front = self.seat_from_front,
                    wheelbase = self.wheelbase()
                ),
            ));
        }
        let track = self.l_left + self.l_right;
        if self.seat_from_left > track {
            return Err(InputError::new(
                "seat_from_left",
                msg!(
                    "the seat must sit between the wheels: {seat_from_left} m is outside the track ({track} m)",
                    seat_from_left = self.seat_from_left,
                    track = track
                ),
            ));
        }
        self.occupant.validate(self.m_seat)?;
        self.contact.validate()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_and_the_enum_agree() {
        for (i, info) in PARAMETERS.iter().enumerate() {
            assert_eq!(info.param as usize, i, "{}", info.name);
            assert_eq!(info.param.name(), info.name);
            assert!(
                info.range.0 < info.range.1 && info.range.1 <= info.max,
                "{}",
                info.name
            );
        }
    }

    #[test]
    fn every_parameter_writes_its_own_field() {
        for info in PARAMETERS {
            let mut v = Vehicle::paper();
            let x = v.param(info.param);
            let y = x * 1.01 + if info.zero_ok { 0.0 } else { 1e-3 };
            v.put(info.param, y);
            assert_eq!(v.param(info.param), y, "{}", info.name);
            for other in PARAMETERS.iter().filter(|o| o.param != info.param) {
                assert_eq!(
                    v.param(other.param),
                    Vehicle::paper().param(other.param),
                    "writing {} changed {}",
                    info.name,
                    other.name
                );
            }
        }
    }

    #[test]
    fn values_beyond_the_range_are_refused_naming_the_field() {
        let mut v = Vehicle::paper();
        let e = v.set(Param::KSeat, 1e308).unwrap_err();
        assert_eq!(e.field, "k_seat");
        assert!(e.message.contains("at most"), "{e}");
        assert_eq!(v, Vehicle::paper());
        assert_eq!(v.set(Param::CSeat, -1.0).unwrap_err().field, "c_seat");
        assert!(v.set(Param::CSeat, 0.0).is_ok());
        assert_eq!(v.set(Param::MBody, 0.0).unwrap_err().field, "m_body");
    }
}
