//! The fonts the page ships (`src/web/fonts.rs`, subsets in `assets/fonts/`): each face covers
//! every character of the program's text, the subsets are real subsets, and the Ubuntu
//! derivative carries the name its licence asks for.

#![cfg(not(target_arch = "wasm32"))]

#[path = "../src/web/fonts.rs"]
mod fonts;

use std::collections::BTreeSet;
use std::path::Path;

use egui::epaint::text::{Fonts, TextOptions};
use egui::{FontData, FontDefinitions, FontFamily, FontId};

/// Every non-ASCII character of `src/**/*.rs` outside `//` comment lines: the text the
/// program can show (labels, units, notices, error messages). The same rule as
/// `scripts/subset-fonts.py`.
fn program_chars() -> BTreeSet<char> {
    fn walk(dir: &Path, out: &mut BTreeSet<char>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let text = std::fs::read_to_string(&path).unwrap();
                for line in text.lines().filter(|l| !l.trim_start().starts_with("//")) {
                    out.extend(line.chars().filter(|c| !c.is_ascii()));
                }
            }
        }
    }
    let mut out = BTreeSet::new();
    walk(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src"), &mut out);
    out
}

/// Every non-ASCII character of the language tables (`assets/lang/*.json`): the texts of the
/// page in Turkish, German, Spanish and French (ğ, ş, ı, İ, ß, œ, «, the narrow no-break space …).
fn language_chars() -> BTreeSet<char> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/lang");
    let mut out = BTreeSet::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let text = std::fs::read_to_string(entry.unwrap().path()).unwrap();
        out.extend(text.chars().filter(|c| !c.is_ascii() && !c.is_control()));
    }
    out
}

#[test]
fn both_families_cover_every_character_of_the_five_languages() {
    let chars = language_chars();
    for c in ['ğ', 'ş', 'ı', 'İ', 'ß', 'ñ', 'é'] {
        assert!(
            chars.contains(&c),
            "{c:?} not found in assets/lang: the scan is broken"
        );
    }
    let mut page = fonts_of(fonts::definitions(true));
    for font in [BODY, MONO] {
        let gaps = missing(&mut page, &font, chars.iter().copied());
        assert!(
            gaps.is_empty(),
            "{:?} text has no glyph for {gaps:?} of the language tables",
            font.family
        );
    }
}

/// egui's fonts with `defs`.
fn fonts_of(defs: FontDefinitions) -> Fonts {
    Fonts::new(TextOptions::default(), defs)
}

/// egui's fonts with only `bytes` as the proportional face.
fn one_face(bytes: &'static [u8]) -> Fonts {
    let mut defs = FontDefinitions::empty();
    defs.font_data.insert(
        "face".to_owned(),
        std::sync::Arc::new(FontData::from_static(bytes)),
    );
    defs.families
        .insert(FontFamily::Proportional, vec!["face".to_owned()]);
    fonts_of(defs)
}

/// The characters of `chars` that `fonts` has no glyph for in `font`'s family.
fn missing(fonts: &mut Fonts, font: &FontId, chars: impl IntoIterator<Item = char>) -> String {
    let mut view = fonts.with_pixels_per_point(1.0);
    chars
        .into_iter()
        .filter(|c| !view.has_glyph(font, *c))
        .collect()
}

const BODY: FontId = FontId::new(16.0, FontFamily::Proportional);
const MONO: FontId = FontId::new(15.0, FontFamily::Monospace);

#[test]
fn the_program_text_has_non_ascii_characters_to_check() {
    let chars = program_chars();
    for c in ['·', '²', 'θ', 'φ', '—', '…', '×', '≤', '≥'] {
        assert!(
            chars.contains(&c),
            "{c:?} not found in src/: the scan is broken"
        );
    }
}

#[test]
fn both_families_cover_every_character_of_the_program_text() {
    let chars: Vec<char> = (' '..='~').chain(program_chars()).collect();
    let mut page = fonts_of(fonts::definitions(true));
    for font in [BODY, MONO] {
        let gaps = missing(&mut page, &font, chars.iter().copied());
        assert!(
            gaps.is_empty(),
            "{:?} text has no glyph for {gaps:?}: run scripts/subset-fonts.py",
            font.family
        );
    }
}

#[test]
fn both_families_cover_the_scientific_characters() {
    // What a course page or a new label may use: units, Greek, operators, arrows,
    // super- and subscripts, quotes, egui's replacement glyph.
    let wanted = "²³¹⁰⁴⁵⁶⁷⁸⁹⁻⁺₀₁₂₃₄₅₆₇₈₉·×÷±°µμ½¼¾√∫∑∂∞≈≠≤≥−→←↑↓⇒ΔΣΩαβγδζθλπφψωé€“”‘’—–…•◻";
    let mut page = fonts_of(fonts::definitions(true));
    for font in [BODY, MONO] {
        let gaps = missing(&mut page, &font, wanted.chars());
        assert!(gaps.is_empty(), "{:?}: no glyph for {gaps:?}", font.family);
    }
}

#[test]
fn each_face_draws_its_own_role() {
    // The body text is Ubuntu's, the figures Hack's, for what each face has: Latin-1 and Greek.
    let own = "aZ09é·°²µΔθφ—…";
    for bytes in [fonts::PROPORTIONAL, fonts::MONOSPACE] {
        assert_eq!(missing(&mut one_face(bytes), &BODY, own.chars()), "");
    }
    // Ubuntu Light has no arrows: they come from Hack in both families.
    assert_eq!(
        missing(&mut one_face(fonts::PROPORTIONAL), &BODY, "→".chars()),
        "→"
    );
}

#[test]
fn the_faces_are_subsets() {
    // Cyrillic and CJK are left out (eframe draws such text with the browser's fonts).
    for bytes in [fonts::PROPORTIONAL, fonts::MONOSPACE] {
        assert_eq!(missing(&mut one_face(bytes), &BODY, "Жд中".chars()), "Жд中");
    }
    // egui's originals are 361 676 and 309 408 bytes.
    assert!(
        fonts::PROPORTIONAL.len() < 150_000,
        "{}",
        fonts::PROPORTIONAL.len()
    );
    assert!(
        fonts::MONOSPACE.len() < 150_000,
        "{}",
        fonts::MONOSPACE.len()
    );
}

#[test]
fn the_ubuntu_subset_is_named_a_derivative() {
    // Ubuntu Font Licence 1.0, 2(c): a modified version keeps the name and appends
    // "derivative X". Name records on the Windows platform are UTF-16BE.
    let utf16: Vec<u8> = "Ubuntu Light derivative RideLab"
        .encode_utf16()
        .flat_map(u16::to_be_bytes)
        .collect();
    let found = fonts::PROPORTIONAL
        .windows(utf16.len())
        .any(|w| w == utf16.as_slice());
    assert!(
        found,
        "the name table lacks \"Ubuntu Light derivative RideLab\""
    );
    // The licence text travels with the files.
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/fonts");
    let ufl = std::fs::read_to_string(dir.join("UFL.txt")).unwrap();
    assert!(ufl.contains("UBUNTU FONT LICENCE Version 1.0"));
    let hack = std::fs::read_to_string(dir.join("Hack-LICENSE.txt")).unwrap();
    assert!(hack.contains("MIT License") && hack.contains("BITSTREAM VERA LICENSE"));
}

#[test]
fn the_page_fonts_put_each_face_in_egui_default_roles() {
    let defs = fonts::definitions(true);
    assert_eq!(
        defs.families[&FontFamily::Proportional],
        [fonts::PROPORTIONAL_NAME, fonts::MONOSPACE_NAME]
    );
    assert_eq!(
        defs.families[&FontFamily::Monospace],
        [fonts::MONOSPACE_NAME, fonts::PROPORTIONAL_NAME]
    );
}

/// Hinting is each face's own setting: on where asked (below devicePixelRatio 2), off
/// otherwise, and nothing else of the faces changes.
#[test]
fn the_page_fonts_hint_only_where_asked() {
    assert!(fonts::hinting_at(1.0) && fonts::hinting_at(1.5));
    assert!(!fonts::hinting_at(2.0) && !fonts::hinting_at(3.0));
    for hinting in [true, false] {
        let defs = fonts::definitions(hinting);
        for name in [fonts::PROPORTIONAL_NAME, fonts::MONOSPACE_NAME] {
            let tweak = &defs.font_data[name].tweak;
            assert_eq!(tweak.hinting, Some(hinting), "{name}");
            assert_eq!(tweak.scale, egui::FontTweak::default().scale, "{name}");
        }
    }
}
