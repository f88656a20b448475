//! Which axis of a record is which for the seated person (ISO 2631-1 Fig. 1): vertical,
//! fore-aft, lateral, from gravity in the axis means or the overrides, and the warnings about
//! a tilted phone or a static offset that is not 1 g.
//!
//! The vertical axis is the one holding gravity when the record has it (the axis means have
//! a norm within 0.7–1.3 g: the axis with the largest |mean|), else z; fore-aft is x when z
//! is vertical, else z; the remaining axis is lateral. `--vertical` and `--fore-aft`
//! override.

use serde::Serialize;

use super::Axis;
use super::detect::STANDARD_GRAVITY;
use crate::analysis::weighting::Weighting;
use crate::error::InputError;
use crate::message::Message;
use crate::msg;

/// Gravity is found when the norm of the axis means is within this range of g.
const GRAVITY_BAND: (f64, f64) = (0.7, 1.3);

/// The part an axis plays for the seated person (ISO 2631-1 Fig. 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Role {
    /// Vertical (Wk, k = 1).
    Vertical,
    /// Fore-aft (Wd; health k = 1.4).
    ForeAft,
    /// Lateral (Wd; health k = 1.4).
    Lateral,
}

impl Role {
    /// The weighting of this role (seat surface, seated).
    pub fn weighting(&self) -> Weighting {
        match self {
            Role::Vertical => Weighting::Wk,
            _ => Weighting::Wd,
        }
    }

    /// `vertical`, `fore-aft`, `lateral`.
    pub fn label(&self) -> &'static str {
        match self {
            Role::Vertical => "vertical",
            Role::ForeAft => "fore-aft",
            Role::Lateral => "lateral",
        }
    }

    /// The role in words (a message, so that the page says it in its language).
    pub fn said(&self) -> Message {
        match self {
            Role::Vertical => msg!("vertical"),
            Role::ForeAft => msg!("fore-aft"),
            Role::Lateral => msg!("lateral"),
        }
    }
}

/// Which record axis is vertical, fore-aft, lateral, whether gravity was found, and the
/// warnings about it.
#[derive(Debug, Clone, PartialEq)]
pub struct Orientation {
    /// The vertical axis.
    pub vertical: Axis,
    /// The fore-aft axis.
    pub fore_aft: Axis,
    /// The lateral axis.
    pub lateral: Axis,
    /// True if the axis means add up to about 1 g.
    pub gravity: bool,
    /// Remarks for the report.
    pub warnings: Vec<Message>,
}

impl Orientation {
    /// From the axis means (m/s², x, y, z) and the overrides.
    pub fn find(
        means: [f64; 3],
        vertical: Option<Axis>,
        fore_aft: Option<Axis>,
        units_declared: bool,
    ) -> Result<Self, InputError> {
        let mut warnings = Vec::new();
        let norm = means.iter().map(|m| m * m).sum::<f64>().sqrt();
        let gravity =
            (GRAVITY_BAND.0 * STANDARD_GRAVITY..=GRAVITY_BAND.1 * STANDARD_GRAVITY).contains(&norm);
        let strongest = Axis::ALL
            .into_iter()
            .max_by(|a, b| means[a.index()].abs().total_cmp(&means[b.index()].abs()))
            .unwrap_or(Axis::Z);
        let vertical = match (vertical, gravity) {
            (Some(v), true) if v != strongest => {
                warnings.push(msg!(
                    "gravity is mostly on {strongest} ({value} m/s²), but {v} is taken as vertical \
                     (--vertical)",
                    strongest = strongest,
                    value = format!("{:.2}", means[strongest.index()]),
                    v = v
                ));
                v
            }
            (Some(v), _) => v,
            (None, true) => strongest,
            (None, false) => {
                warnings.push(msg!(
                    "no gravity in the record to find the vertical axis: z is taken as vertical \
                     (set --vertical x|y|z if the phone was not lying flat)"
                ));
                Axis::Z
            }
        };
        if gravity {
            let share = means[vertical.index()].abs() / norm;
            if share < 20f64.to_radians().cos() {
                warnings.push(msg!(
                    "gravity is split over the axes (the vertical axis {vertical} holds {value} % \
                     of it: the phone is tilted {value2}° from it), so the phone's axes are not \
                     the seat's; the figures are per phone axis",
                    vertical = vertical,
                    value = format!("{:.0}", 100.0 * share),
                    value2 = format!("{:.0}", share.clamp(-1.0, 1.0).acos().to_degrees())
                ));
            }
        } else if norm >= 0.3 * STANDARD_GRAVITY {
            warnings.push(msg!(
                "a static offset of {norm} m/s² that is not 1 g: check the units (it was \
                 removed with the means)",
                norm = format!("{:.2}", norm)
            ));
        } else if !units_declared && (0.7..=1.3).contains(&norm) {
            warnings.push(msg!(
                "the axis means add up to {norm} m/s², about 1 g if the values were in g: \
                 without a unit in the header they are read as m/s² (name the columns e.g. \
                 'x (g)')",
                norm = format!("{:.2}", norm)
            ));
        }
        let fore_aft = match fore_aft {
            Some(f) if f == vertical => {
                return Err(InputError::new(
                    "--fore-aft",
                    msg!("{f} is also the vertical axis", f = f),
                ));
            }
            Some(f) => f,
            None if vertical == Axis::Z => Axis::X,
            None => Axis::Z,
        };
        let lateral = Axis::ALL
            .into_iter()
            .find(|a| *a != vertical && *a != fore_aft)
            .unwrap_or(Axis::Y);
        Ok(Self {
            vertical,
            fore_aft,
            lateral,
            gravity,
            warnings,
        })
    }

    /// The role of `axis`.
    pub fn role(&self, axis: Axis) -> Role {
        if axis == self.vertical {
            Role::Vertical
        } else if axis == self.fore_aft {
            Role::ForeAft
        } else {
            Role::Lateral
        }
    }
}

/// Whether a single channel's mean looks like gravity (|mean| within 0.7–1.3 g).
pub fn single_gravity(mean: f64) -> bool {
    (GRAVITY_BAND.0 * STANDARD_GRAVITY..=GRAVITY_BAND.1 * STANDARD_GRAVITY).contains(&mean.abs())
}
