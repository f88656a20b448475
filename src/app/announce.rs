//! What the page says to screen readers (its polite live region, through the outbox's
//! [`super::PlatformRequest::Announce`]): each new run's result in one sentence, built from the
//! engine's [`RunSummary`], and the notices and refusals as they appear.

use super::format::format_sig;
use super::i18n::{error_text, num, tr, trf};
use crate::InputError;
use crate::model::contact::TyreContact;
use crate::pipeline::response::RunSummary;

/// One sentence for a finished run, e.g. "Road 1, 60 km/h: seat peak 18.1 mm at 0.52 s,
/// a_w 0.29 m/s², not uncomfortable." — then where a wheel leaves the road, if one does.
pub fn run_sentence(s: &RunSummary) -> String {
    let road = match s.road.strip_prefix("paper") {
        Some(n) if !n.is_empty() && n.chars().all(|c| c.is_ascii_digit()) => n,
        _ => s.road.as_str(),
    };
    let speed = num(&format_sig(s.speed_kmh, 4));
    let c = &s.seat_comfort;
    let aw = num(&format_sig(c.aw_rms, 2));
    let class = tr(c.class.label());
    let mut text = match s.peaks.get("x_seat") {
        Some(p) => trf(
            "Road {road}, {speed} km/h: seat peak {peak} mm at {time} s, a_w {aw} m/s², {class}.",
            &[
                ("road", &road),
                ("speed", &speed),
                ("peak", &num(&format_sig(1000.0 * p.value, 3))),
                ("time", &num(&format_sig(p.time, 2))),
                ("aw", &aw),
                ("class", &class),
            ],
        ),
        None => trf(
            "Road {road}, {speed} km/h: a_w {aw} m/s², {class}.",
            &[
                ("road", &road),
                ("speed", &speed),
                ("aw", &aw),
                ("class", &class),
            ],
        ),
    };
    if let Some(t) = s.first_liftoff_s {
        let time = num(&format_sig(t, 3));
        text.push(' ');
        text += &match s.tyre_contact {
            TyreContact::Liftoff => trf("A wheel leaves the road at {time} s.", &[("time", &time)]),
            TyreContact::Linear => trf(
                "From {time} s a real wheel would leave the road: the paper's linear tyre pulls \
                 it back, so the curves after that are not physical.",
                &[("time", &time)],
            ),
        };
    }
    text
}

/// The sentence for a run the engine refused.
pub fn refusal_sentence(e: &InputError) -> String {
    trf("No run: {error}", &[("error", &error_text(e))])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::i18n::{Lang, install, set_current};
    use crate::settings::Settings;

    /// The number after `word ` in `text` ("a_w 0.29 m/s²" → "0.29").
    fn after<'a>(text: &'a str, word: &str) -> &'a str {
        let rest = &text[text.find(word).unwrap() + word.len()..];
        rest.split(' ').next().unwrap()
    }

    #[test]
    fn the_run_sentence_is_one_text_its_language_reorders_with_its_decimal_mark() {
        let run = super::super::runs::compute(1, &Settings::default(), None).unwrap();
        let en = run_sentence(&run.summary);
        assert!(en.starts_with("Road 1, 60 km/h: seat peak "), "{en}");
        let (peak, time, aw) = (
            after(&en, "seat peak "),
            after(&en, " mm at "),
            after(&en, "a_w "),
        );
        assert!(peak.contains('.') && aw.contains('.'), "{en}");
        // The holes in another order, and every comfort class one word.
        let classes = crate::app::i18n::dynamic_keys()
            .into_iter()
            .filter(|k| k.ends_with("uncomfortable"))
            .map(|k| format!("{k:?}: \"KLASSE\""))
            .collect::<Vec<_>>()
            .join(", ");
        let table = format!(
            "{{\"Road {{road}}, {{speed}} km/h: seat peak {{peak}} mm at {{time}} s, a_w {{aw}} \
             m/s², {{class}}.\": \"Straße {{road}} bei {{speed}} km/h: a_w {{aw}} m/s², \
             {{class}}; Sitzspitze {{peak}} mm bei {{time}} s.\", {classes}}}"
        );
        install(Lang::De, &table).unwrap();
        set_current(Lang::De);
        let de = run_sentence(&run.summary);
        set_current(Lang::En);
        let comma = |s: &str| s.replace('.', ",");
        let want = format!(
            "Straße 1 bei 60 km/h: a_w {} m/s², KLASSE; Sitzspitze {} mm bei {} s.",
            comma(aw),
            comma(peak),
            comma(time)
        );
        assert!(de.starts_with(&want), "{de}\nwanted {want}");
    }
}
