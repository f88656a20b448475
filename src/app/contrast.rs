//! WCAG 2.1 contrast of the interface's colours (relative luminance, ratio), and the tests
//! that hold them to 4.5:1 for text and 3:1 for curves and the focus ring (1.4.3, 1.4.11):
//! the app's theme on its backgrounds, and the page's own dark parts (`web/index.html`: the
//! loading text and the error box before the app draws, the mirror's focus ring over it).
//!
//! The app draws the light theme, or the dark one when the system prefers dark (`theme::apply`),
//! each with its own palette (`theme::LIGHT`, `theme::DARK`) checked here against that theme's
//! backgrounds. The page around the canvas is dark, and is checked as well.

use egui::Color32;

/// WCAG relative luminance of an sRGB colour.
pub fn luminance(c: Color32) -> f64 {
    let lin = |v: u8| {
        let s = f64::from(v) / 255.0;
        if s <= 0.04045 {
            s / 12.92
        } else {
            ((s + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * lin(c.r()) + 0.7152 * lin(c.g()) + 0.0722 * lin(c.b())
}

/// WCAG contrast ratio of two colours (1 to 21).
pub fn ratio(a: Color32, b: Color32) -> f64 {
    let (la, lb) = (luminance(a), luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// The page's focus ring (`web/index.html`, `#ridelab_a11y .ak-c:focus-visible`): a yellow
/// outline in a black border, so one of them stands out on any background.
pub const FOCUS_RING: [Color32; 2] = [Color32::from_rgb(0xff, 0xd3, 0x3d), Color32::BLACK];

#[cfg(test)]
mod tests {
    use super::super::theme;
    use super::*;

    /// Each theme: its name, egui's visuals and the app's palette.
    fn themes() -> [(&'static str, egui::Visuals, theme::Palette); 2] {
        [
            ("light", egui::Visuals::light(), theme::LIGHT),
            ("dark", egui::Visuals::dark(), theme::DARK),
        ]
    }

    /// A theme's backgrounds: panels and windows, plots and fields, the notices.
    fn backgrounds(v: &egui::Visuals, p: &theme::Palette) -> [(&'static str, Color32); 3] {
        [
            ("panel", v.panel_fill),
            ("field", v.extreme_bg_color),
            ("notice", p.notice_fill),
        ]
    }

    #[test]
    fn ratios_match_the_wcag_examples() {
        // Closed forms: black on white is 21:1, a colour on itself 1:1, #767676 on white 4.54:1.
        assert!((ratio(Color32::BLACK, Color32::WHITE) - 21.0).abs() < 1e-9);
        assert!((ratio(theme::live(), theme::live()) - 1.0).abs() < 1e-12);
        assert!((ratio(Color32::from_gray(0x76), Color32::WHITE) - 4.54).abs() < 0.01);
    }

    #[test]
    fn text_has_4_5_to_1_on_every_background() {
        for (name, v, p) in themes() {
            for (what, c) in [
                ("text", p.text),
                ("warning", p.warn),
                ("error", p.error),
                ("band label", p.band_label),
                ("egui's text", v.text_color()),
            ] {
                for (bg_name, bg) in backgrounds(&v, &p) {
                    let r = ratio(c, bg);
                    assert!(r >= 4.5, "{name}: {what} on {bg_name}: {r:.2}:1");
                }
            }
            // The comfort class is written in its colour on the panels.
            for c in p.classes {
                for bg in [v.panel_fill, v.extreme_bg_color] {
                    let r = ratio(c, bg);
                    assert!(r >= 4.5, "{name}: class {c:?} on {bg:?}: {r:.2}:1");
                }
            }
        }
    }

    #[test]
    fn curves_and_the_focus_ring_have_3_to_1() {
        for (name, v, p) in themes() {
            let mut curves = vec![
                ("live", p.live),
                ("current", p.current),
                ("baseline", p.baseline),
                ("cursor", p.cursor),
            ];
            curves.extend(p.speeds.iter().map(|c| ("speed", *c)));
            curves.extend(p.wheels.iter().map(|c| ("wheel", *c)));
            for (what, c) in curves {
                for bg in [v.panel_fill, v.extreme_bg_color] {
                    let r = ratio(c, bg);
                    assert!(r >= 3.0, "{name}: {what} {c:?} on {bg:?}: {r:.2}:1");
                }
            }
            // The ring on the app's panels and on the page's dark background.
            for bg in [v.panel_fill, Color32::from_rgb(0x1b, 0x1f, 0x24)] {
                let best = FOCUS_RING.iter().map(|c| ratio(*c, bg)).fold(0.0, f64::max);
                assert!(best >= 3.0, "{name}: focus ring on {bg:?}: {best:.2}:1");
            }
        }
    }

    /// The page shell, as served.
    const INDEX_HTML: &str = include_str!("../../web/index.html");

    /// The colour `#rrggbb` after `key` in the CSS rule that starts with `selector`.
    fn css_colour(selector: &str, key: &str) -> Color32 {
        let rule = INDEX_HTML
            .split_once(&format!("{selector} {{"))
            .and_then(|(_, rest)| rest.split_once('}'))
            .unwrap_or_else(|| panic!("no rule {selector} in web/index.html"))
            .0;
        let hex = rule
            .split_once(key)
            .and_then(|(_, rest)| rest.split_once('#'))
            .map(|(_, rest)| &rest[..6])
            .unwrap_or_else(|| panic!("no {key} #rrggbb in {selector}: {rule}"));
        let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).unwrap();
        Color32::from_rgb(byte(0), byte(2), byte(4))
    }

    #[test]
    fn the_pages_dark_theme_has_4_5_to_1_text_and_a_3_to_1_focus_ring() {
        // Closed form of the parser's input: the page's background as the test reads it.
        let page = css_colour("html, body", "background:");
        assert_eq!(page, Color32::from_rgb(0x1b, 0x1f, 0x24));
        let text = css_colour("html, body", " color:");
        let r = ratio(text, page);
        assert!(r >= 4.5, "the loading text on the page: {r:.2}:1");
        let error_bg = css_colour("#ridelab_error", "background:");
        let error_text = css_colour("#ridelab_error", " color:");
        let r = ratio(error_text, error_bg);
        assert!(r >= 4.5, "the error box's text: {r:.2}:1");
        let border = css_colour("#ridelab_error", "border: 2px solid");
        let r = ratio(border, page);
        assert!(r >= 3.0, "the error box's border on the page: {r:.2}:1");
        // The focus ring the page draws is the one checked above, on both themes.
        let ring = css_colour("#ridelab_a11y .ak-c:focus-visible", "outline:");
        let halo = css_colour("#ridelab_a11y .ak-c:focus-visible", "box-shadow:");
        assert_eq!([ring, halo], FOCUS_RING, "the ring in web/index.html");
        let v = egui::Visuals::light();
        for bg in [page, error_bg, v.panel_fill, v.extreme_bg_color] {
            let best = FOCUS_RING.iter().map(|c| ratio(*c, bg)).fold(0.0, f64::max);
            assert!(best >= 3.0, "focus ring on {bg:?}: {best:.2}:1");
        }
    }

    #[test]
    fn a_dark_system_gets_the_checked_dark_colours_a_light_one_the_light() {
        let ctx = egui::Context::default();
        let mut applied = None;
        for (dark, theme_want, palette_want) in [
            (true, egui::Theme::Dark, theme::DARK),
            (false, egui::Theme::Light, theme::LIGHT),
            (true, egui::Theme::Dark, theme::DARK),
        ] {
            let look = theme::Look {
                touch: false,
                present: false,
                dark,
            };
            let input = || egui::RawInput {
                system_theme: Some(theme_want),
                ..Default::default()
            };
            for _ in 0..2 {
                let mut out = ctx.run_ui(input(), |ui| theme::apply(ui.ctx(), look, &mut applied));
                out.textures_delta.clear();
            }
            assert_eq!(ctx.theme(), theme_want);
            let v = ctx.global_style().visuals.clone();
            assert_eq!(v.dark_mode, dark);
            let egui_default = if dark {
                egui::Visuals::dark()
            } else {
                egui::Visuals::light()
            };
            assert_eq!(v.panel_fill, egui_default.panel_fill);
            assert_eq!(*theme::palette(), palette_want);
        }
    }
}
