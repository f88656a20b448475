//! The occupant on the seat pan, for the seat column driven by a measured floor
//! ([`crate::seat`]): `rigid` (the paper's: all of `m_seat` moves with the pan) or `one_dof`
//! (part of `m_seat`, the occupant's moving mass m1, rides on k1, c1 above the pan).
//!
//! Defaults (MODEL.md, "The seat on a measured floor"): the mass-scaled 1-DOF model of
//! Giacomin (Int. J. Ind. Ergon. 37, 2007) at a body mass M of 75 kg,
//! m1 = 0.6949·M^1.0485 = 64.3 kg, k1 = 6701.58·M^0.47 = 51.0 kN/m, c1 = 63.45·M^0.74 =
//! 1549 N·s/m (4.48 Hz, ζ 0.43). Each of m1, k1, c1 follows `occupant_mass` unless set
//! (`auto` = follow it). The 8-DOF car does not use the occupant: it is the seat column's.

use serde::{Deserialize, Serialize};

use crate::error::InputError;
use crate::msg;

/// Body mass of the default occupant, M (kg).
pub const DEFAULT_BODY_MASS: f64 = 75.0;

/// How the occupant moves on the pan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OccupantModel {
    /// All of `m_seat` moves with the seat pan (name `rigid`; the paper's). Default.
    #[default]
    Rigid,
    /// The occupant's moving mass m1 rides on k1, c1 above the pan; the pan carries
    /// `m_seat` − m1 (name `one_dof`).
    OneDof,
}

impl OccupantModel {
    /// Every model, in the order shown to the user.
    pub const ALL: [OccupantModel; 2] = [OccupantModel::Rigid, OccupantModel::OneDof];

    /// The canonical name: `rigid` or `one_dof`.
    pub fn name(self) -> &'static str {
        match self {
            OccupantModel::Rigid => "rigid",
            OccupantModel::OneDof => "one_dof",
        }
    }

    /// The model called `text` (case and surrounding spaces ignored); an error naming
    /// `occupant` otherwise.
    pub fn from_name(text: &str) -> Result<Self, InputError> {
        Self::ALL
            .into_iter()
            .find(|m| m.name().eq_ignore_ascii_case(text.trim()))
            .ok_or_else(|| {
                InputError::new(
                    "occupant",
                    msg!(
                        "unknown occupant model '{text}' (rigid, one_dof)",
                        text = text
                    ),
                )
            })
    }
}

/// A number of the occupant model, by its setting name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum OccupantParam {
    /// `occupant_mass`: body mass M (kg) that m1, k1, c1 follow. Range (0, 300].
    Mass,
    /// `occupant_m1`: moving mass m1 (kg), or `auto`. Range (0, 300].
    M1,
    /// `occupant_k1`: stiffness k1 (N/m) under m1, or `auto`. Range (0, 10⁷].
    K1,
    /// `occupant_c1`: damping c1 (N·s/m) under m1, or `auto`. Range [0, 10⁶].
    C1,
}

impl OccupantParam {
    /// All of them, in the order listed.
    pub const ALL: [OccupantParam; 4] = [
        OccupantParam::Mass,
        OccupantParam::M1,
        OccupantParam::K1,
        OccupantParam::C1,
    ];

    /// The canonical name.
    pub fn name(self) -> &'static str {
        match self {
            OccupantParam::Mass => "occupant_mass",
            OccupantParam::M1 => "occupant_m1",
            OccupantParam::K1 => "occupant_k1",
            OccupantParam::C1 => "occupant_c1",
        }
    }

    /// The unit.
    pub fn unit(self) -> &'static str {
        match self {
            OccupantParam::Mass | OccupantParam::M1 => "kg",
            OccupantParam::K1 => "N/m",
            OccupantParam::C1 => "N·s/m",
        }
    }

    /// Largest accepted value, in the unit.
    pub fn max(self) -> f64 {
        match self {
            OccupantParam::Mass | OccupantParam::M1 => 300.0,
            OccupantParam::K1 => 1e7,
            OccupantParam::C1 => 1e6,
        }
    }

    /// Whether 0 is accepted (damping only).
    pub fn zero_ok(self) -> bool {
        self == OccupantParam::C1
    }

    /// Checks `x` against the documented range; the error names the setting.
    pub fn check(self, x: f64) -> Result<f64, InputError> {
        let name = self.name();
        if !x.is_finite() {
            return Err(InputError::new(
                name,
                msg!("{x} is not a finite number", x = x),
            ));
        }
        if x < 0.0 || (x == 0.0 && !self.zero_ok()) {
            let x = format!("{x:?}");
            let said = if self.zero_ok() {
                msg!("must not be negative (got {x})", x = x)
            } else {
                msg!("must be greater than 0 (got {x})", x = x)
            };
            return Err(InputError::new(name, said));
        }
        if x > self.max() {
            return Err(InputError::new(
                name,
                msg!(
                    "must be at most {max} {unit} (got {x})",
                    max = self.max(),
                    unit = self.unit(),
                    x = format!("{:?}", x)
                ),
            ));
        }
        Ok(x)
    }
}

/// The occupant. SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Occupant {
    /// `occupant`: `rigid` or `one_dof`. Default `rigid`.
    pub model: OccupantModel,
    /// `occupant_mass`: body mass M (kg) that m1, k1, c1 follow by Giacomin's formulas.
    /// Default 75.
    pub mass: f64,
    /// `occupant_m1`: moving mass m1 (kg); `None` = 0.6949·M^1.0485 (64.3 kg at 75 kg).
    pub m1: Option<f64>,
    /// `occupant_k1`: stiffness k1 (N/m) under m1; `None` = 6701.58·M^0.47 (51.0 kN/m).
    pub k1: Option<f64>,
    /// `occupant_c1`: damping c1 (N·s/m) under m1; `None` = 63.45·M^0.74 (1549 N·s/m).
    pub c1: Option<f64>,
}

impl Default for Occupant {
    fn default() -> Self {
        Self {
            model: OccupantModel::Rigid,
            mass: DEFAULT_BODY_MASS,
            m1: None,
            k1: None,
            c1: None,
        }
    }
}

impl Occupant {
    /// Giacomin's moving mass for body mass `m` (kg): 0.6949·M^1.0485.
    pub fn giacomin_m1(m: f64) -> f64 {
        0.6949 * m.powf(1.0485)
    }

    /// Giacomin's stiffness for body mass `m` (N/m): 6701.58·M^0.47.
    pub fn giacomin_k1(m: f64) -> f64 {
        6701.58 * m.powf(0.47)
    }

    /// Giacomin's damping for body mass `m` (N·s/m): 63.45·M^0.74.
    pub fn giacomin_c1(m: f64) -> f64 {
        63.45 * m.powf(0.74)
    }

    /// The moving mass m1 in use (kg).
    pub fn m1(&self) -> f64 {
        self.m1.unwrap_or_else(|| Self::giacomin_m1(self.mass))
    }

    /// The stiffness k1 in use (N/m).
    pub fn k1(&self) -> f64 {
        self.k1.unwrap_or_else(|| Self::giacomin_k1(self.mass))
    }

    /// The damping c1 in use (N·s/m).
    pub fn c1(&self) -> f64 {
        self.c1.unwrap_or_else(|| Self::giacomin_c1(self.mass))
    }

    /// The value of `p` as set (`None` for m1, k1, c1 following the mass).
    pub fn get(&self, p: OccupantParam) -> Option<f64> {
        match p {
            OccupantParam::Mass => Some(self.mass),
            OccupantParam::M1 => self.m1,
            OccupantParam::K1 => self.k1,
            OccupantParam::C1 => self.c1,
        }
    }

    /// Sets `p` (`None`: m1, k1 or c1 follow the mass again; the mass needs a number),
    /// checked against its range; on error nothing changes.
    pub fn put(&mut self, p: OccupantParam, x: Option<f64>) -> Result<(), InputError> {
        let x = x.map(|x| p.check(x)).transpose()?;
        match (p, x) {
            (OccupantParam::Mass, Some(m)) => self.mass = m,
            (OccupantParam::Mass, None) => {
                return Err(InputError::new(p.name(), msg!("needs a number (kg)")));
            }
            (OccupantParam::M1, x) => self.m1 = x,
            (OccupantParam::K1, x) => self.k1 = x,
            (OccupantParam::C1, x) => self.c1 = x,
        }
        Ok(())
    }

    /// Checks the ranges and, for `one_dof`, that the pan keeps a mass: `m_seat` − m1 > 0.
    pub fn validate(&self, m_seat: f64) -> Result<(), InputError> {
        OccupantParam::Mass.check(self.mass)?;
        for p in [OccupantParam::M1, OccupantParam::K1, OccupantParam::C1] {
            if let Some(x) = self.get(p) {
                p.check(x)?;
            }
        }
        if self.model == OccupantModel::OneDof && m_seat - self.m1() <= 0.0 {
            return Err(InputError::new(
                "occupant_m1",
                msg!(
                    "the occupant's moving mass m1 = {m1} kg must be less than m_seat = {m_seat} \
                     kg (the pan carries m_seat − m1): lower occupant_m1 or occupant_mass, or \
                     raise m_seat",
                    m1 = format!("{:.1}", self.m1()),
                    m_seat = m_seat
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_giacomins_at_75_kg() {
        let o = Occupant::default();
        assert!((o.m1() - 64.3).abs() < 0.05, "{}", o.m1());
        assert!((o.k1() - 51_000.0).abs() < 50.0, "{}", o.k1());
        assert!((o.c1() - 1549.0).abs() < 1.0, "{}", o.c1());
        let wn = (o.k1() / o.m1()).sqrt();
        assert!((wn / (2.0 * std::f64::consts::PI) - 4.48).abs() < 0.01);
        assert!((o.c1() / (2.0 * o.m1() * wn) - 0.43).abs() < 0.005);
    }

    #[test]
    fn one_dof_needs_a_pan_mass() {
        let mut o = Occupant {
            model: OccupantModel::OneDof,
            ..Occupant::default()
        };
        assert!(o.validate(80.0).is_ok());
        assert_eq!(o.validate(60.0).unwrap_err().field, "occupant_m1");
        o.model = OccupantModel::Rigid;
        assert!(o.validate(60.0).is_ok());
        assert_eq!(
            o.put(OccupantParam::K1, Some(-1.0)).unwrap_err().field,
            "occupant_k1"
        );
        assert!(o.put(OccupantParam::Mass, None).is_err());
        assert_eq!(
            OccupantModel::from_name(" ONE_DOF ").unwrap(),
            OccupantModel::OneDof
        );
    }
}
