//! The fonts the page ships: subsets of egui's two default faces (`assets/fonts/`, made by
//! `scripts/subset-fonts.py`), a third of their size, in egui's default roles.
//!
//! Proportional text is Ubuntu Light (as a "derivative RideLab", Ubuntu Font Licence 1.0),
//! monospace is Hack (MIT / Bitstream Vera licence), as with egui's `default_fonts`; each
//! falls back to the other (Ubuntu Light has no arrows and few operators). What neither has,
//! eframe draws with the browser's fonts. `tests/fonts.rs` checks both families cover every
//! character of the program's text.

use std::sync::Arc;

use egui::{FontData, FontDefinitions, FontFamily};

/// Ubuntu Light, subset: Latin-1 and Extended-A, Greek, punctuation, super/subscripts,
/// letterlike symbols, number forms.
pub const PROPORTIONAL: &[u8] =
    include_bytes!("../../assets/fonts/UbuntuDerivativeRideLab-Light.ttf");
/// Hack, subset: Latin-1, Greek, punctuation, super/subscripts, arrows, mathematical
/// operators, a few shapes and the program's other characters.
pub const MONOSPACE: &[u8] = include_bytes!("../../assets/fonts/Hack-Regular-subset.ttf");

/// egui's name of the proportional face.
pub const PROPORTIONAL_NAME: &str = "Ubuntu Light derivative RideLab";
/// egui's name of the monospace face.
pub const MONOSPACE_NAME: &str = "Hack";

/// Device pixels per CSS px from which glyphs are drawn unhinted: at two or more pixels per
/// point grid-fitting the outlines changes little that can be seen (macOS never hints; egui
/// drew unhinted before 0.33), and skrifa's autohinter was a third of the glyph rasterising
/// of the first frame on a phone (CPU profile of the page's start at devicePixelRatio 3, CPU
/// throttled 4×).
pub const UNHINTED_FROM_DPR: f64 = 2.0;

/// Whether glyphs are hinted on a screen of `dpr` device pixels per CSS px.
pub fn hinting_at(dpr: f64) -> bool {
    dpr < UNHINTED_FROM_DPR
}

/// egui's font set for the page: the two faces above in egui's default roles, each the
/// other's fallback; `hinting`: grid-fit the glyphs (see [`UNHINTED_FROM_DPR`]).
pub fn definitions(hinting: bool) -> FontDefinitions {
    let mut defs = FontDefinitions::empty();
    for (name, bytes) in [
        (PROPORTIONAL_NAME, PROPORTIONAL),
        (MONOSPACE_NAME, MONOSPACE),
    ] {
        let data = FontData::from_static(bytes).tweak(egui::FontTweak {
            hinting: Some(hinting),
            ..egui::FontTweak::default()
        });
        defs.font_data.insert(name.to_owned(), Arc::new(data));
    }
    let family = |names: &[&str]| names.iter().map(|n| (*n).to_owned()).collect();
    defs.families.insert(
        FontFamily::Proportional,
        family(&[PROPORTIONAL_NAME, MONOSPACE_NAME]),
    );
    defs.families.insert(
        FontFamily::Monospace,
        family(&[MONOSPACE_NAME, PROPORTIONAL_NAME]),
    );
    defs
}
