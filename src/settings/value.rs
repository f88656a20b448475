//! A setting's typed value ([`Value`]) and its text form for links, files and the CLI.

use crate::model::contact::TyreContact;
use crate::model::occupant::OccupantModel;
use crate::road::{Coherence, IsoClass, RoadKind, Side};
use crate::settings::key::{Key, Kind};

/// The value of one setting, typed. Which variant a key takes: [`Key::kind`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// A number in the key's unit.
    Number(f64),
    /// No number: `auto` (dt, duration: chosen by the engine) or `none` (a stroke: no end stop).
    Unset,
    /// A road kind.
    Road(RoadKind),
    /// A side of the road.
    Side(Side),
    /// An ISO 8608 class.
    IsoClass(IsoClass),
    /// Coherent or independent random tracks.
    Coherence(Coherence),
    /// The tyre contact model.
    TyreContact(TyreContact),
    /// A random road seed.
    Seed(u64),
    /// The occupant model of the seat column.
    Occupant(OccupantModel),
}

impl Value {
    /// `Number(x)` for `Some(x)`, [`Value::Unset`] for `None`.
    pub fn optional(v: Option<f64>) -> Value {
        v.map_or(Value::Unset, Value::Number)
    }

    /// The number, if this is one.
    pub fn as_number(self) -> Option<f64> {
        match self {
            Value::Number(x) => Some(x),
            _ => None,
        }
    }

    /// The text form, as [`Key::value`] reads it back: numbers in Rust's shortest round-trip
    /// form, `auto`/`none` for [`Value::Unset`] (the word of `key`), canonical names otherwise.
    pub fn text(self, key: Key) -> String {
        match self {
            Value::Number(x) => x.to_string(),
            Value::Unset => match key.kind() {
                Kind::NumberOr(word) => word.to_owned(),
                _ => "none".to_owned(),
            },
            Value::Road(r) => r.name().to_owned(),
            Value::Side(s) => s.name().to_owned(),
            Value::IsoClass(c) => c.name().to_owned(),
            Value::Coherence(c) => c.name().to_owned(),
            Value::TyreContact(c) => c.name().to_owned(),
            Value::Seed(s) => s.to_string(),
            Value::Occupant(m) => m.name().to_owned(),
        }
    }

    /// Whether this value has the type `key` takes.
    pub fn fits(self, key: Key) -> bool {
        matches!(
            (key.kind(), self),
            (Kind::Number, Value::Number(_))
                | (Kind::NumberOr(_), Value::Number(_) | Value::Unset)
                | (Kind::Road, Value::Road(_))
                | (Kind::Side, Value::Side(_))
                | (Kind::IsoClass, Value::IsoClass(_))
                | (Kind::Coherence, Value::Coherence(_))
                | (Kind::TyreContact, Value::TyreContact(_))
                | (Kind::Seed, Value::Seed(_))
                | (Kind::Occupant, Value::Occupant(_))
        )
    }
}

impl From<f64> for Value {
    fn from(x: f64) -> Self {
        Value::Number(x)
    }
}
