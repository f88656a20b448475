//! What the page says to screen readers (its polite live region, through the outbox's
//! [`super::PlatformRequest::Announce`]): each new run's result in one sentence, built from the
//! engine's [`RunSummary`], and the notices and refusals as they appear.

use super::format::format_sig;
use crate::InputError;
use crate::model::contact::TyreContact;
use crate::pipeline::response::RunSummary;

/// One sentence for a finished run, e.g. "Road 1, 60 km/h: seat peak 18.1 mm at 0.52 s,
/// a_w 0.29 m/s², not uncomfortable." — then where a wheel leaves the road, if one does.
pub fn run_sentence(s: &RunSummary) -> String {
    let road = match s.road.strip_prefix("paper") {
        Some(n) if !n.is_empty() && n.chars().all(|c| c.is_ascii_digit()) => format!("Road {n}"),
        _ => format!("Road {}", s.road),
    };
    let mut text = format!("{road}, {} km/h:", format_sig(s.speed_kmh, 4));
    if let Some(p) = s.peaks.get("x_seat") {
        text += &format!(
            " seat peak {} mm at {} s,",
            format_sig(1000.0 * p.value, 3),
            format_sig(p.time, 2)
        );
    }
    let c = &s.seat_comfort;
    text += &format!(
        " a_w {} m/s², {}.",
        format_sig(c.aw_rms, 2),
        c.class.label()
    );
    if let Some(t) = s.first_liftoff_s {
        text += &match s.tyre_contact {
            TyreContact::Liftoff => format!(" A wheel leaves the road at {} s.", format_sig(t, 3)),
            TyreContact::Linear => format!(
                " From {} s a real wheel would leave the road: the paper's linear tyre pulls it \
                 back, so the curves after that are not physical.",
                format_sig(t, 3)
            ),
        };
    }
    text
}

/// The sentence for a run the engine refused.
pub fn refusal_sentence(e: &InputError) -> String {
    format!("No run: {e}")
}
