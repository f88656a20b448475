//! The page's language as the app holds it: chosen by a link (`lang=xx`), the saved settings,
//! the picker, or the browser's language on a first visit; its table asked of the platform
//! ([`PlatformRequest::LoadLanguage`]) and installed when it arrives
//! ([`RideLabApp::language_loaded`]). Until then, and if it never comes, the page speaks
//! English.

use super::i18n::{self, Lang, trf};
use super::{PlatformRequest, RideLabApp};

impl RideLabApp {
    /// The language the page speaks (or is about to, once its table has arrived).
    pub fn language(&self) -> Lang {
        self.lang
    }

    /// Whether a language was chosen (link, saved settings, picker): then `lang=xx` is kept
    /// with the settings and travels in links. A first visit follows the browser instead.
    pub fn language_chosen(&self) -> bool {
        self.lang_chosen
    }

    /// Chooses `lang` (the picker, a link, the saved settings): kept with the settings.
    pub fn choose_language(&mut self, lang: Lang) {
        let changed = !self.lang_chosen || self.lang != lang;
        self.lang_chosen = true;
        self.switch_language(lang);
        if changed {
            self.settings_dirty = true;
        }
    }

    /// The browser's language (`navigator.language`, e.g. `de-AT`), on a first visit: used
    /// when nothing chose a language, not kept (a later visit follows the browser again).
    pub fn set_browser_language(&mut self, tag: &str) {
        if !self.lang_chosen
            && let Some(lang) = Lang::from_code(tag)
        {
            self.switch_language(lang);
        }
    }

    fn switch_language(&mut self, lang: Lang) {
        self.lang = lang;
        if i18n::is_loaded(lang) {
            i18n::set_current(lang);
        } else {
            self.outbox.push(PlatformRequest::LoadLanguage {
                code: lang.code().to_owned(),
                url: lang.url(),
            });
        }
    }

    /// The platform delivers the table of language `code` (the text of `lang/xx.json`), or
    /// why it could not. Installed and spoken at once if it is still the language wanted;
    /// a failure is a notice, and the page stays in the language it speaks.
    pub fn language_loaded(&mut self, code: &str, table: Result<&str, String>) {
        let Some(lang) = Lang::from_code(code) else {
            return;
        };
        match table.and_then(|json| i18n::install(lang, json)) {
            Ok(_) => {
                if self.lang == lang {
                    i18n::set_current(lang);
                    // The link's notices again, in the language it asked for.
                    if let Some((hash, said)) = self.relink.take() {
                        for s in said {
                            if let Some(i) = self.notices.iter().position(|n| *n == s) {
                                self.notices.remove(i);
                            }
                        }
                        self.apply_hash(&hash);
                    }
                }
            }
            Err(e) => self.notice(trf(
                "The {language} texts could not be loaded ({why}); the page stays in English.",
                &[("language", &lang.endonym()), ("why", &e)],
            )),
        }
    }
}
