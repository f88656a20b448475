//! Beyond the paper: how the tyres meet the road and where the seat and the struts stop.
//!
//! The paper's tyre is a linear spring that also pulls on the road, and its seat and struts
//! travel without limit. These settings make the model physical (MODEL.md, "Beyond the
//! paper"); their defaults keep the paper's linear model, so the paper's study is unchanged.
//! The elements they switch on are in [`crate::model::piecewise`].

use serde::{Deserialize, Serialize};

use crate::error::{InputError, require_positive};
use crate::msg;

/// How a tyre meets the road.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TyreContact {
    /// The paper's linear tyre: it always touches the road and may pull on it (name
    /// `linear`). Default.
    #[default]
    Linear,
    /// A tyre that pushes only: deflection δ = δ_static + (u − z_w), in contact while δ > 0,
    /// pushing with max(0, k_t δ + c_t δ̇); off the road it carries nothing and the wheel
    /// flies (name `liftoff`).
    Liftoff,
}

impl TyreContact {
    /// Every mode, in the order shown to the user.
    pub const ALL: [TyreContact; 2] = [TyreContact::Linear, TyreContact::Liftoff];

    /// The canonical name: `linear` or `liftoff`.
    pub fn name(self) -> &'static str {
        match self {
            TyreContact::Linear => "linear",
            TyreContact::Liftoff => "liftoff",
        }
    }

    /// The mode called `text` (case and surrounding spaces ignored); an error naming
    /// `tyre_contact` otherwise.
    pub fn from_name(text: &str) -> Result<Self, InputError> {
        Self::ALL
            .into_iter()
            .find(|m| m.name().eq_ignore_ascii_case(text.trim()))
            .ok_or_else(|| {
                InputError::new(
                    "tyre_contact",
                    msg!(
                        "unknown tyre contact '{text}' (linear, liftoff)",
                        text = text
                    ),
                )
            })
    }
}

/// Tyre contact and end stops. SI units; the defaults are the paper's linear model.
///
/// An end stop acts on an element's stretch from static equilibrium, `s = B·q` (the seat's
/// row, or a strut's: MODEL.md): beyond `|s| > stroke` it adds `k_stop·(|s| − stroke)`
/// against the motion, in parallel with the element's own spring and damper.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Contact {
    /// How the tyres meet the road (`tyre_contact`): `linear` (the paper: the tyre may pull)
    /// or `liftoff`. Default `linear`.
    pub tyre_contact: TyreContact,
    /// Seat travel (m) from static, each way, before its end stop (`seat_stroke`), measured on
    /// the seat cushion's stretch (seat minus its attachment point on the body). `None` =
    /// unlimited. Default `None`.
    pub seat_stroke: Option<f64>,
    /// Stiffness of the seat's end stops (N/m, `k_seat_stop`). Default 100 000.
    pub k_seat_stop: f64,
    /// Strut travel (m) from static, each way, before its bump or rebound stop
    /// (`susp_stroke`), measured on each strut's stretch (body corner minus wheel). `None` =
    /// unlimited. Default `None`.
    pub susp_stroke: Option<f64>,
    /// Stiffness of each strut's bump and rebound stops (N/m, `k_susp_stop`). Default 200 000.
    pub k_susp_stop: f64,
}

impl Default for Contact {
    fn default() -> Self {
        Self::paper()
    }
}

impl Contact {
    /// The paper's model: linear tyres, no end stops.
    pub const fn paper() -> Self {
        Self {
            tyre_contact: TyreContact::Linear,
            seat_stroke: None,
            k_seat_stop: 100_000.0,
            susp_stroke: None,
            k_susp_stop: 200_000.0,
        }
    }

    /// Whether these are the paper's settings (linear tyres, no strokes, default stop
    /// stiffnesses).
    pub fn is_paper(&self) -> bool {
        *self == Self::paper()
    }

    /// Whether the model stays linear: linear tyres and no end stop (the stop stiffnesses
    /// then play no part). The run takes the paper's fast linear path.
    pub fn is_linear(&self) -> bool {
        self.tyre_contact == TyreContact::Linear
            && self.seat_stroke.is_none()
            && self.susp_stroke.is_none()
    }

    /// Checks every field: strokes finite and > 0 when set, stiffnesses finite and > 0. The
    /// error names the field.
    pub fn validate(&self) -> Result<(), InputError> {
        if let Some(s) = self.seat_stroke {
            require_positive("seat_stroke", s)?;
        }
        require_positive("k_seat_stop", self.k_seat_stop)?;
        if let Some(s) = self.susp_stroke {
            require_positive("susp_stroke", s)?;
        }
        require_positive("k_susp_stop", self.k_susp_stop)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_bad_ones_are_refused() {
        for m in TyreContact::ALL {
            assert_eq!(TyreContact::from_name(m.name()), Ok(m));
        }
        assert_eq!(TyreContact::default(), TyreContact::Linear);
        let e = TyreContact::from_name("sticky").unwrap_err();
        assert_eq!(e.field, "tyre_contact");
        assert!(e.message.contains("linear, liftoff"), "{e}");
    }

    #[test]
    fn defaults_are_the_paper_and_linear() {
        let c = Contact::default();
        assert!(c.is_paper() && c.is_linear());
        assert_eq!(c.k_seat_stop, 100_000.0);
        assert_eq!(c.k_susp_stop, 200_000.0);
        let lift = Contact {
            tyre_contact: TyreContact::Liftoff,
            ..c
        };
        assert!(!lift.is_linear());
        let stop = Contact {
            seat_stroke: Some(0.01),
            ..c
        };
        assert!(!stop.is_linear());
        // the stop stiffness alone changes nothing while no stroke is set
        let stiff = Contact {
            k_susp_stop: 1e6,
            ..c
        };
        assert!(stiff.is_linear() && !stiff.is_paper());
    }

    #[test]
    fn validation_names_the_field() {
        let c = Contact::paper();
        for (field, bad) in [
            (
                "seat_stroke",
                Contact {
                    seat_stroke: Some(0.0),
                    ..c
                },
            ),
            (
                "seat_stroke",
                Contact {
                    seat_stroke: Some(f64::NAN),
                    ..c
                },
            ),
            (
                "susp_stroke",
                Contact {
                    susp_stroke: Some(-0.01),
                    ..c
                },
            ),
            (
                "k_seat_stop",
                Contact {
                    k_seat_stop: 0.0,
                    ..c
                },
            ),
            (
                "k_susp_stop",
                Contact {
                    k_susp_stop: f64::INFINITY,
                    ..c
                },
            ),
        ] {
            assert_eq!(bad.validate().unwrap_err().field, field);
        }
        assert!(c.validate().is_ok());
    }

    #[test]
    fn serde_uses_the_canonical_names() {
        let c = Contact {
            tyre_contact: TyreContact::Liftoff,
            seat_stroke: Some(0.02),
            ..Contact::paper()
        };
        let j = serde_json::to_value(c).unwrap();
        assert_eq!(j["tyre_contact"], "liftoff");
        assert_eq!(j["seat_stroke"], 0.02);
        let back: Contact = serde_json::from_value(j).unwrap();
        assert_eq!(back, c);
        assert!(serde_json::from_str::<Contact>(r#"{"tyre_contact":"glue"}"#).is_err());
        assert!(serde_json::from_str::<Contact>(r#"{"seat_strok":1}"#).is_err());
    }
}
