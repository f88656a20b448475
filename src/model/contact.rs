//! Beyond the paper: how the tyres meet the road and where the seat and struts meet their end
//! stops (MODEL.md, "Beyond the paper"). The defaults keep the paper's linear model.

use serde::{Deserialize, Serialize};

use crate::error::{InputError, require_positive};

/// How a tyre meets the road.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TyreContact {
    /// `linear`: the paper's tyre, a linear spring and damper that may also pull on the road.
    #[default]
    Linear,
    /// `liftoff`: the tyre only pushes; a wheel whose tyre would pull leaves the road and flies.
    Liftoff,
}

impl TyreContact {
    /// Both models, the paper's first.
    pub const ALL: [TyreContact; 2] = [TyreContact::Linear, TyreContact::Liftoff];

    /// The canonical name: `linear` or `liftoff`.
    pub fn name(self) -> &'static str {
        match self {
            TyreContact::Linear => "linear",
            TyreContact::Liftoff => "liftoff",
        }
    }

    /// Parses `linear` or `liftoff` (case-insensitive); refusals name the field `tyre_contact`.
    pub fn from_name(text: &str) -> Result<Self, InputError> {
        let t = text.trim().to_ascii_lowercase();
        Self::ALL
            .into_iter()
            .find(|c| c.name() == t)
            .ok_or_else(|| {
                InputError::new(
                    "tyre_contact",
                    format!("'{text}' is not a tyre contact model: use linear or liftoff"),
                )
            })
    }
}

/// Tyre contact and end stops. SI units; the defaults are the paper's linear model (no stops).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Contact {
    /// `tyre_contact`: the tyre model. Default `linear` (the paper).
    pub tyre_contact: TyreContact,
    /// `seat_stroke` (m, > 0): seat travel from static, each way, before its end stop.
    /// Default `None`: unlimited (the paper).
    pub seat_stroke: Option<f64>,
    /// `k_seat_stop` (N/m, > 0): stiffness of the seat's end stops. Default 100 000.
    pub k_seat_stop: f64,
    /// `susp_stroke` (m, > 0): strut travel from static, each way, before its bump stop.
    /// Default `None`: unlimited (the paper).
    pub susp_stroke: Option<f64>,
    /// `k_susp_stop` (N/m, > 0): stiffness of each strut's bump stops. Default 200 000.
    pub k_susp_stop: f64,
}

impl Default for Contact {
    fn default() -> Self {
        Self {
            tyre_contact: TyreContact::Linear,
            seat_stroke: None,
            k_seat_stop: 100_000.0,
            susp_stroke: None,
            k_susp_stop: 200_000.0,
        }
    }
}

impl Contact {
    /// Whether the model is the paper's linear one: linear tyres and no end stops.
    pub fn is_linear(&self) -> bool {
        self.tyre_contact == TyreContact::Linear
            && self.seat_stroke.is_none()
            && self.susp_stroke.is_none()
    }

    /// Checks every field; the error names the first offending one.
    pub fn validate(&self) -> Result<(), InputError> {
        if let Some(s) = self.seat_stroke {
            require_positive("seat_stroke", s)?;
        }
        if let Some(s) = self.susp_stroke {
            require_positive("susp_stroke", s)?;
        }
        require_positive("k_seat_stop", self.k_seat_stop)?;
        require_positive("k_susp_stop", self.k_susp_stop)?;
        Ok(())
    }
}
