//! Each setting in words ("Seat stiffness"), with the paper's symbol beside it: what a control
//! and its hover text say, in the page's language, next to the canonical name (`k_seat`).

use super::tr;
use crate::analysis::comfort::ComfortClass;
use crate::model::occupant::OccupantParam;
use crate::model::vehicle::{PARAMETERS, Param};
use crate::road::{RoadKind, RoadParam};
use crate::settings::Key;

/// The English words of setting `key` (the key of [`tr`]).
pub fn word_en(key: Key) -> &'static str {
    use OccupantParam as O;
    use Param as P;
    use RoadParam as R;
    match key {
        Key::Param(p) => match p {
            P::KSeat => "Seat stiffness",
            P::CSeat => "Seat damping",
            P::MSeat => "Seat and passenger mass",
            P::KFront => "Front spring stiffness",
            P::CFront => "Front damping",
            P::KRear => "Rear spring stiffness",
            P::CRear => "Rear damping",
            P::KTireFront => "Front tyre stiffness",
            P::CTireFront => "Front tyre damping",
            P::KTireRear => "Rear tyre stiffness",
            P::CTireRear => "Rear tyre damping",
            P::MBody => "Body mass",
            P::MWheel => "Wheel mass",
            P::IPitch => "Pitch inertia",
            P::IRoll => "Roll inertia",
            P::LFront => "Distance to front axle",
            P::LRear => "Distance to rear axle",
            P::LLeft => "Distance to left wheels",
            P::LRight => "Distance to right wheels",
            P::SeatFromFront => "Seat behind front axle",
            P::SeatFromLeft => "Seat from left wheels",
        },
        Key::WheelMass(0) => "Front-left wheel mass",
        Key::WheelMass(1) => "Rear-left wheel mass",
        Key::WheelMass(2) => "Front-right wheel mass",
        Key::WheelMass(_) => "Rear-right wheel mass",
        Key::TyreContact => "Tyre contact",
        Key::SeatStroke => "Seat travel",
        Key::KSeatStop => "Seat end-stop stiffness",
        Key::SuspStroke => "Suspension travel",
        Key::KSuspStop => "Suspension end-stop stiffness",
        Key::Road => "Road",
        Key::SpeedKmh => "Speed",
        Key::Dt => "Time step",
        Key::Duration => "Duration",
        Key::Gamma => "Newmark gamma",
        Key::Beta => "Newmark beta",
        Key::Occupant => "Occupant model",
        Key::OccupantParam(p) => match p {
            O::Mass => "Occupant mass",
            O::M1 => "Occupant moving mass",
            O::K1 => "Occupant stiffness",
            O::C1 => "Occupant damping",
        },
        Key::RoadParam(p) => match p {
            R::RoadStart => "Road start",
            R::BumpHeight => "Bump height",
            R::BumpWidth => "Bump width",
            R::Bump2Height => "Second bump height",
            R::Bump2Width => "Second bump width",
            R::BumpSpacing => "Bump spacing",
            R::Side => "Side",
            R::Amplitude => "Amplitude",
            R::Wavelength => "Wavelength",
            R::RoadLength => "Road length",
            R::IsoClass => "ISO 8608 class",
            R::Seed => "Random seed",
            R::Coherence => "Left-right coherence",
        },
    }
}

/// Setting `key` in the page's words ("Seat stiffness", "Sitzsteifigkeit").
pub fn word(key: Key) -> &'static str {
    tr(word_en(key))
}

/// The paper's symbol of setting `key` (`k_p`, `v`, `Δt`), or `""` where the paper has none.
pub fn symbol(key: Key) -> &'static str {
    use Param as P;
    match key {
        Key::Param(p) => match p {
            P::KSeat => "k_p",
            P::CSeat => "c_p",
            P::MSeat => "m_p",
            P::KFront => "k_fl, k_fr",
            P::CFront => "c_fl, c_fr",
            P::KRear => "k_rl, k_rr",
            P::CRear => "c_rl, c_rr",
            P::KTireFront => "k_tfl, k_tfr",
            P::CTireFront => "c_tfl, c_tfr",
            P::KTireRear => "k_trl, k_trr",
            P::CTireRear => "c_trl, c_trr",
            P::MBody => "m_f",
            P::MWheel => "m_w",
            P::IPitch => "I_x",
            P::IRoll => "I_y",
            P::LFront => "L_f",
            P::LRear => "L_R",
            P::LLeft => "L_l",
            P::LRight => "L_r",
            P::SeatFromFront => "L_psf",
            P::SeatFromLeft => "L_psl",
        },
        Key::SpeedKmh => "v",
        Key::Dt => "Δt",
        Key::Duration => "T",
        Key::Gamma => "γ",
        Key::Beta => "β",
        Key::RoadParam(RoadParam::BumpHeight) => "E₁",
        Key::RoadParam(RoadParam::BumpWidth) => "G₁",
        Key::RoadParam(RoadParam::Bump2Height) => "E₂",
        Key::RoadParam(RoadParam::Bump2Width) => "G₂",
        Key::RoadParam(RoadParam::BumpSpacing) => "A",
        Key::RoadParam(RoadParam::RoadStart) => "B",
        _ => "",
    }
}

/// The hover text of a control: its words, the paper's symbol and the canonical name
/// ("Seat stiffness (k_p) · k_seat"), then what it is.
pub fn hover(key: Key, meaning: &str) -> String {
    let sym = symbol(key);
    let head = if sym.is_empty() {
        format!("{} · {}", word(key), key.name())
    } else {
        format!("{} ({sym}) · {}", word(key), key.name())
    };
    if meaning.is_empty() {
        head
    } else {
        format!("{head}\n{}", tr(meaning))
    }
}

/// The keys made at run time from the engine's tables: every setting's words, the
/// parameters' meanings, the roads' descriptions, the comfort classes, the value names.
pub fn dynamic_keys() -> Vec<&'static str> {
    let mut out: Vec<&'static str> = Key::all().map(word_en).collect();
    out.extend(PARAMETERS.iter().map(|p| p.meaning));
    out.extend(RoadKind::ALL.iter().map(|k| k.description()));
    out.extend(
        [
            ComfortClass::NotUncomfortable,
            ComfortClass::ALittleUncomfortable,
            ComfortClass::FairlyUncomfortable,
            ComfortClass::Uncomfortable,
            ComfortClass::VeryUncomfortable,
            ComfortClass::ExtremelyUncomfortable,
        ]
        .iter()
        .map(ComfortClass::label),
    );
    out.sort_unstable();
    out.dedup();
    out
}

/// A mode's name (`crate::analysis::modes::label`: "body bounce", "wheel hop front", …) in
/// the page's language; a name the list does not know is shown as it is.
pub fn mode_label(label: &str) -> &str {
    match label {
        "seat" => tr("seat"),
        "body bounce" => tr("body bounce"),
        "pitch" => tr("pitch"),
        "roll" => tr("roll"),
        "wheel hop front" => tr("wheel hop front"),
        "wheel hop rear" => tr("wheel hop rear"),
        "wheel tramp front" => tr("wheel tramp front"),
        "wheel tramp rear" => tr("wheel tramp rear"),
        other => other,
    }
}
