//! Every setting's name, written once: the [`Key`] enum and its canonical names (MODEL.md),
//! and how each key's text is parsed into a typed [`Value`] at the edge.

use crate::error::{InputError, parse_number};
use crate::model::contact::TyreContact;
use crate::model::occupant::{OccupantModel, OccupantParam};
use crate::model::vehicle::{PARAMETERS, Param};
use crate::msg;
use crate::road::{Coherence, IsoClass, RoadKind, RoadParam, Side};
use crate::settings::Value;

/// Wheel corners in DOF order, for the wheel-mass overrides `m_wheel_fl` … `m_wheel_rr`.
const WHEEL_MASS_NAMES: [&str; 4] = ["m_wheel_fl", "m_wheel_rl", "m_wheel_fr", "m_wheel_rr"];

/// A setting a user can name: a vehicle parameter, a contact setting, a scenario setting or
/// a road setting. Parsed from text only where text arrives (URL hash, CLI, JS, files).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Key {
    /// A scalar vehicle parameter (`k_seat`, `l_front`, …).
    Param(Param),
    /// The mass override of one wheel (`m_wheel_fl`, …; corner 0 = fl, 1 = rl, 2 = fr, 3 = rr).
    WheelMass(usize),
    /// `tyre_contact`: `linear` or `liftoff`.
    TyreContact,
    /// `seat_stroke` (m, or `none`).
    SeatStroke,
    /// `k_seat_stop` (N/m).
    KSeatStop,
    /// `susp_stroke` (m, or `none`).
    SuspStroke,
    /// `k_susp_stop` (N/m).
    KSuspStop,
    /// `road`: the road kind.
    Road,
    /// `speed_kmh` (km/h).
    SpeedKmh,
    /// `dt` (s, or `auto`).
    Dt,
    /// `duration` (s, or `auto`).
    Duration,
    /// `gamma`: Newmark γ.
    Gamma,
    /// `beta`: Newmark β.
    Beta,
    /// A road setting (`bump_height`, `side`, …); it applies only to the roads that have it.
    RoadParam(RoadParam),
    /// `occupant`: `rigid` or `one_dof` (the seat column on a measured floor).
    Occupant,
    /// `occupant_mass` (kg), `occupant_m1` (kg), `occupant_k1` (N/m), `occupant_c1` (N·s/m);
    /// the last three may be `auto` (follow `occupant_mass`).
    OccupantParam(OccupantParam),
}

/// What a key's value is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A finite number.
    Number,
    /// A number, or the word given (`auto` for dt and duration, `none` for the strokes).
    NumberOr(&'static str),
    /// A road kind.
    Road,
    /// A side.
    Side,
    /// An ISO 8608 class.
    IsoClass,
    /// A coherence.
    Coherence,
    /// A tyre contact model.
    TyreContact,
    /// An unsigned integer (the seed).
    Seed,
    /// An occupant model.
    Occupant,
}

impl Key {
    /// Every key, in the order settings are listed (vehicle, wheel masses, contact,
    /// scenario, road).
    pub fn all() -> impl Iterator<Item = Key> {
        PARAMETERS
            .iter()
            .map(|p| Key::Param(p.param))
            .chain((0..4).map(Key::WheelMass))
            .chain([
                Key::TyreContact,
                Key::SeatStroke,
                Key::KSeatStop,
                Key::SuspStroke,
                Key::KSuspStop,
                Key::Occupant,
            ])
            .chain(OccupantParam::ALL.into_iter().map(Key::OccupantParam))
            .chain([
                Key::Road,
                Key::SpeedKmh,
                Key::Dt,
                Key::Duration,
                Key::Gamma,
                Key::Beta,
            ])
            .chain(RoadParam::ALL.into_iter().map(Key::RoadParam))
    }

    /// The canonical name.
    pub fn name(self) -> &'static str {
        match self {
            Key::Param(p) => p.name(),
            Key::WheelMass(c) => WHEEL_MASS_NAMES[c.min(3)],
            Key::TyreContact => "tyre_contact",
            Key::SeatStroke => "seat_stroke",
            Key::KSeatStop => "k_seat_stop",
            Key::SuspStroke => "susp_stroke",
            Key::KSuspStop => "k_susp_stop",
            Key::Road => "road",
            Key::SpeedKmh => "speed_kmh",
            Key::Dt => "dt",
            Key::Duration => "duration",
            Key::Gamma => "gamma",
            Key::Beta => "beta",
            Key::RoadParam(p) => p.name(),
            Key::Occupant => "occupant",
            Key::OccupantParam(p) => p.name(),
        }
    }

    /// The key called `name` (exact, after trimming), or `None`.
    pub fn from_name(name: &str) -> Option<Key> {
        let name = name.trim();
        Key::all().find(|k| k.name() == name)
    }

    /// The key called `name`, or an error naming it and listing the known names.
    pub fn parse(name: &str) -> Result<Key, InputError> {
        Key::from_name(name).ok_or_else(|| {
            if name.trim().is_empty() {
                return InputError::new(
                    "(empty name)",
                    msg!(
                        "a setting needs a name: an entry looks like name=value (e.g. k_seat=9000)"
                    ),
                );
            }
            let shown = name.trim();
            let message = match Key::closest(name) {
                Some(k) => msg!("unknown setting; did you mean {k}?", k = k),
                None => msg!(
                    "unknown setting (known: {names})",
                    names = Key::all().map(Key::name).collect::<Vec<_>>().join(", ")
                ),
            };
            InputError::new(shown, message)
        })
    }

    /// The known key a mistyped `name` most likely means, letter case aside: the only one it
    /// begins (`speed` → `speed_kmh`), else the only nearest one within one edit per three
    /// letters (at most two).
    pub fn closest(name: &str) -> Option<Key> {
        let typed = name.trim().to_ascii_lowercase();
        if typed.is_empty() {
            return None;
        }
        if typed.len() >= 3 {
            let mut begun = Key::all().filter(|k| k.name().starts_with(typed.as_str()));
            if let (Some(k), None) = (begun.next(), begun.next()) {
                return Some(k);
            }
        }
        let limit = (typed.chars().count() / 3).clamp(1, 2);
        let mut best: Option<(usize, Key)> = None;
        let mut tie = false;
        for k in Key::all() {
            let d = edit_distance(&typed, k.name());
            match best {
                Some((b, _)) if d > b => {}
                Some((b, _)) if d == b => tie = true,
                _ => {
                    best = Some((d, k));
                    tie = false;
                }
            }
        }
        best.filter(|&(d, _)| d <= limit && !tie).map(|(_, k)| k)
    }

    /// Whether the key belongs to the vehicle (parameter file), not to the scenario.
    pub fn is_vehicle(self) -> bool {
        matches!(
            self,
            Key::Param(_)
                | Key::WheelMass(_)
                | Key::TyreContact
                | Key::SeatStroke
                | Key::KSeatStop
                | Key::SuspStroke
                | Key::KSuspStop
                | Key::Occupant
                | Key::OccupantParam(_)
        )
    }

    /// What the key's value is.
    pub fn kind(self) -> Kind {
        match self {
            Key::Dt | Key::Duration => Kind::NumberOr("auto"),
            Key::SeatStroke | Key::SuspStroke => Kind::NumberOr("none"),
            Key::TyreContact => Kind::TyreContact,
            Key::Road => Kind::Road,
            Key::RoadParam(RoadParam::Side) => Kind::Side,
            Key::RoadParam(RoadParam::IsoClass) => Kind::IsoClass,
            Key::RoadParam(RoadParam::Coherence) => Kind::Coherence,
            Key::RoadParam(RoadParam::Seed) => Kind::Seed,
            Key::Occupant => Kind::Occupant,
            Key::OccupantParam(OccupantParam::Mass) => Kind::Number,
            Key::OccupantParam(_) => Kind::NumberOr("auto"),
            _ => Kind::Number,
        }
    }

    /// Parses `text` into this key's value: a finite number, `auto`/`none` where allowed, or
    /// one of the key's words (case-insensitive). The error names the key.
    pub fn value(self, text: &str) -> Result<Value, InputError> {
        let name = self.name();
        let t = text.trim();
        match self.kind() {
            Kind::Number => parse_number(name, t).map(Value::Number),
            Kind::NumberOr(word) if t.eq_ignore_ascii_case(word) => Ok(Value::Unset),
            Kind::NumberOr(word) => parse_number(name, t).map(Value::Number).map_err(|e| {
                InputError::new(
                    name,
                    msg!("{why} (or '{word}')", why => e.message, word = word),
                )
            }),
            Kind::Road => RoadKind::from_name(t).map(Value::Road),
            Kind::Side => Side::from_name(t).map(Value::Side),
            Kind::IsoClass => IsoClass::from_name(t).map(Value::IsoClass),
            Kind::Coherence => Coherence::from_name(t).map(Value::Coherence),
            Kind::TyreContact => TyreContact::from_name(t).map(Value::TyreContact),
            Kind::Occupant => OccupantModel::from_name(t).map(Value::Occupant),
            Kind::Seed => t.parse().map(Value::Seed).map_err(|_| {
                InputError::new(
                    name,
                    msg!(
                        "'{text}' is not a whole number from 0 to {value}",
                        text = text,
                        value = u64::MAX
                    ),
                )
            }),
        }
    }
}

impl std::fmt::Display for Key {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Levenshtein distance with adjacent transpositions counted as one edit (`k_seta` → `k_seat`).
fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    // rows i-2, i-1, i of the distance table
    let mut prev2 = vec![0; b.len() + 1];
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0; b.len() + 1];
    for i in 1..=a.len() {
        cur[0] = i;
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            cur[j] = (prev[j] + 1).min(cur[j - 1] + 1).min(prev[j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                cur[j] = cur[j].min(prev2[j - 2] + 1);
            }
        }
        std::mem::swap(&mut prev2, &mut prev);
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_round_trip() {
        let keys: Vec<Key> = Key::all().collect();
        for (i, k) in keys.iter().enumerate() {
            assert_eq!(Key::from_name(k.name()), Some(*k), "{k}");
            for other in &keys[i + 1..] {
                assert_ne!(k.name(), other.name());
            }
        }
        assert_eq!(Key::from_name("k_sat"), None);
        // Typos get the one nearest name; far or ambiguous ones the list.
        for (typo, want) in [
            ("k_seet", "k_seat"),
            ("k_sat", "k_seat"),
            ("K_SEAT", "k_seat"),
            ("k_seta", "k_seat"),
            ("speed", "speed_kmh"),
            ("tyre_contakt", "tyre_contact"),
            ("tire_contact", "tyre_contact"),
            ("sead", "seed"),
        ] {
            assert_eq!(Key::closest(typo).map(Key::name), Some(want), "{typo}");
            let e = Key::parse(typo).unwrap_err();
            assert_eq!(e.message, format!("unknown setting; did you mean {want}?"));
        }
        for far in ["x", "colour", "k_", "speed_mph_now", ""] {
            assert_eq!(Key::closest(far), None, "{far}");
        }
        let e = Key::parse("colour").unwrap_err();
        assert!(
            e.message.starts_with("unknown setting (known: k_seat, "),
            "{}",
            e.message
        );
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("ab", "ba"), 1);
        assert_eq!(Key::parse("").unwrap_err().field, "(empty name)");
    }

    #[test]
    fn values_parse_by_kind() {
        assert_eq!(Key::Dt.value("AUTO").unwrap(), Value::Unset);
        assert_eq!(Key::SeatStroke.value("none").unwrap(), Value::Unset);
        assert_eq!(Key::SeatStroke.value("0.01").unwrap(), Value::Number(0.01));
        assert_eq!(Key::Dt.value("auto-ish").unwrap_err().field, "dt");
        assert_eq!(
            Key::TyreContact.value("Liftoff").unwrap(),
            Value::TyreContact(TyreContact::Liftoff)
        );
        assert_eq!(Key::SpeedKmh.value("inf").unwrap_err().field, "speed_kmh");
        assert_eq!(
            Key::RoadParam(RoadParam::Seed)
                .value("-1")
                .unwrap_err()
                .field,
            "seed"
        );
    }
}
