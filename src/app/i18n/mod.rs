//! The page's languages: English (the source text, compiled in) and Turkish, German, Spanish
//! and French (tables `assets/lang/xx.json`, fetched on first use and cached offline).
//!
//! Every string the interface shows goes through [`tr`] (a fixed text) or [`trf`] (a text with
//! `{name}` holes). The key *is* the English text (gettext style), so a missing entry falls back
//! to English by itself and the English page needs no table. `tests/i18n.rs` collects every
//! key from the source (`tr("…")`, `trf("…")`, [`dynamic_keys`]) into [`keys::KEYS`] and
//! `assets/lang/en.json`, and fails if a language lacks a key, has a key no longer used, loses
//! a `{hole}`, or leaves a text equal to English where it should not.
//!
//! The current language is per thread (the page has one; native tests run in parallel, each
//! on its own thread). Loaded tables live for the program (at most one per language).

pub mod keys;
pub mod labels;

use std::cell::{Cell, RefCell};
use std::collections::HashMap;
use std::fmt::Display;

/// A language of the page.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Lang {
    /// English (the source text).
    #[default]
    En,
    /// Turkish.
    Tr,
    /// German.
    De,
    /// Spanish.
    Es,
    /// French.
    Fr,
}

impl Lang {
    /// Every language, in the picker's order.
    pub const ALL: [Lang; 5] = [Lang::En, Lang::Tr, Lang::De, Lang::Es, Lang::Fr];

    /// The code used in links (`lang=de`), files (`lang/de.json`) and `language()`.
    pub fn code(self) -> &'static str {
        match self {
            Lang::En => "en",
            Lang::Tr => "tr",
            Lang::De => "de",
            Lang::Es => "es",
            Lang::Fr => "fr",
        }
    }

    /// The language's own name, as the picker shows it.
    pub fn endonym(self) -> &'static str {
        match self {
            Lang::En => "English",
            Lang::Tr => "Türkçe",
            Lang::De => "Deutsch",
            Lang::Es => "Español",
            Lang::Fr => "Français",
        }
    }

    /// The language of a code: `de`, `DE`, or a browser tag such as `de-AT` or `tr_TR`;
    /// `None` for a language the page does not have.
    pub fn from_code(code: &str) -> Option<Lang> {
        let primary = code
            .trim()
            .split(['-', '_'])
            .next()
            .unwrap_or("")
            .to_ascii_lowercase();
        Lang::ALL.into_iter().find(|l| l.code() == primary)
    }

    /// The decimal mark of numbers shown in this language (links, exports and the command
    /// line always use the point).
    pub fn decimal_mark(self) -> char {
        match self {
            Lang::En => '.',
            Lang::Tr | Lang::De | Lang::Es | Lang::Fr => ',',
        }
    }

    /// The table's address, relative to the page.
    pub fn url(self) -> String {
        format!("lang/{}.json", self.code())
    }
}

type Table = HashMap<&'static str, &'static str>;

thread_local! {
    static CURRENT: Cell<Lang> = const { Cell::new(Lang::En) };
    static TABLES: RefCell<HashMap<Lang, &'static Table>> = RefCell::new(HashMap::new());
}

/// The language the interface speaks now (on this thread).
pub fn current() -> Lang {
    CURRENT.with(Cell::get)
}

/// Whether `lang`'s table is there (English always is).
pub fn is_loaded(lang: Lang) -> bool {
    lang == Lang::En || TABLES.with(|t| t.borrow().contains_key(&lang))
}

/// Switches the interface to `lang`. Its table must have been installed ([`install`]);
/// without one the texts stay English until it is.
pub fn set_current(lang: Lang) {
    CURRENT.with(|c| c.set(lang));
}

/// Installs `lang`'s table from its JSON (`{"English text": "translation", …}`), replacing
/// any earlier one of that language. Returns the number of entries. A text that is not a
/// JSON object of strings is refused with the reason; nothing changes then.
pub fn install(lang: Lang, json: &str) -> Result<usize, String> {
    let parsed: HashMap<String, String> =
        serde_json::from_str(json).map_err(|e| format!("lang/{}.json: {e}", lang.code()))?;
    let n = parsed.len();
    let already = TABLES.with(|t| t.borrow().get(&lang).copied());
    if let Some(old) = already
        && old.len() == n
        && parsed
            .iter()
            .all(|(k, v)| old.get(k.as_str()) == Some(&v.as_str()))
    {
        // The same table again (a second app on this thread, a reload): nothing to leak.
        return Ok(n);
    }
    let table: Table = parsed
        .into_iter()
        .filter(|(_, v)| !v.is_empty())
        .map(|(k, v)| (&*k.leak(), &*v.leak()))
        .collect();
    let table: &'static Table = Box::leak(Box::new(table));
    TABLES.with(|t| t.borrow_mut().insert(lang, table));
    Ok(n)
}

/// The text of `key` (its English text) in the current language; the key itself in English
/// or where the table has no entry.
pub fn tr(key: &str) -> &str {
    let lang = current();
    if lang == Lang::En {
        return key;
    }
    TABLES.with(|t| {
        t.borrow()
            .get(&lang)
            .and_then(|table| table.get(key).copied())
            .unwrap_or(key)
    })
}

/// [`tr`] of `key`, then each `{name}` hole filled with its argument.
pub fn trf(key: &str, args: &[(&str, &dyn Display)]) -> String {
    crate::message::fill(tr(key), &mut |name| {
        args.iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v.to_string())
    })
}

/// An engine message in the current language: its template looked up like a key (English
/// where the table has none), its numbers with the language's decimal mark.
pub fn say(m: &crate::message::Message) -> String {
    m.render(&|t| tr(t).to_owned(), &|s| num(s))
}

/// A refusal in the current language: `field: reason`, with a record's `line N` and
/// `column N` in the field said in the language too.
pub fn error_text(e: &crate::InputError) -> String {
    format!("{}: {}", field_text(&e.field), say(&e.message))
}

/// An error's field as the page shows it: `line 3` and `column 2` (a record's or a file's
/// place) in the current language, the rest (names, files) as it is.
fn field_text(field: &str) -> String {
    if current() == Lang::En {
        return field.to_owned();
    }
    let mut out = String::with_capacity(field.len());
    let mut rest = field;
    while let Some((at, word)) = ["line ", "column "]
        .into_iter()
        .filter_map(|w| rest.find(w).map(|at| (at, w)))
        .min()
    {
        let after = &rest[at + word.len()..];
        let digits = after.len() - after.trim_start_matches(|c: char| c.is_ascii_digit()).len();
        let starts_word = !rest[..at].ends_with(|c: char| c.is_alphanumeric());
        if digits == 0 || !starts_word {
            // Not a place ("pipeline 3", "column x"): as it is.
            out.push_str(&rest[..at + word.len()]);
            rest = after;
            continue;
        }
        out.push_str(&rest[..at]);
        let n: &dyn Display = &&after[..digits];
        out.push_str(&if word == "line " {
            trf("line {n}", &[("n", n)])
        } else {
            trf("column {n}", &[("n", n)])
        });
        rest = &after[digits..];
    }
    out.push_str(rest);
    out
}

/// `text` (a number, or a text with numbers in it as formatted by Rust) with the current
/// language's decimal mark: each `.` between two digits becomes `,` where the language
/// writes a comma. Only for text shown on screen.
pub fn num(text: &str) -> String {
    let mark = current().decimal_mark();
    if mark == '.' || !text.contains('.') {
        return text.to_owned();
    }
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    for (i, &c) in chars.iter().enumerate() {
        let between_digits = c == '.'
            && i > 0
            && chars[i - 1].is_ascii_digit()
            && chars.get(i + 1).is_some_and(char::is_ascii_digit);
        out.push(if between_digits { mark } else { c });
    }
    out
}

/// A number typed in the page: the language's decimal mark is accepted beside the point
/// (`0,5` reads as `0.5` where the language writes a comma).
pub fn parse_text(text: &str) -> String {
    if current().decimal_mark() == ',' {
        text.replace(',', ".")
    } else {
        text.to_owned()
    }
}

/// A number typed in a drag value of the page: the point or the language's decimal mark
/// (`DragValue::custom_parser`).
pub fn parse_number(text: &str) -> Option<f64> {
    parse_text(text.trim()).parse().ok()
}

/// The keys that are not literals in a `tr("…")` call (texts made from the engine's tables:
/// the parameters' meanings, the roads' descriptions, the comfort classes, …), so the
/// key list has them.
pub fn dynamic_keys() -> Vec<&'static str> {
    labels::dynamic_keys()
}

/// The current language's table as JSON `{key: text}` (every key; English where the table
/// has no entry): `window.ridelab.strings()`.
pub fn strings_json() -> String {
    let map: serde_json::Map<String, serde_json::Value> = keys::KEYS
        .iter()
        .map(|k| ((*k).to_owned(), serde_json::Value::from(tr(k))))
        .collect();
    serde_json::Value::Object(map).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_and_browser_tags() {
        assert_eq!(Lang::from_code("de-AT"), Some(Lang::De));
        assert_eq!(Lang::from_code("TR_tr"), Some(Lang::Tr));
        assert_eq!(Lang::from_code("fr"), Some(Lang::Fr));
        assert_eq!(Lang::from_code("pt-BR"), None);
        assert_eq!(Lang::from_code(""), None);
        for l in Lang::ALL {
            assert_eq!(Lang::from_code(l.code()), Some(l));
        }
    }

    #[test]
    fn fallback_holes_and_decimal_mark() {
        install(
            Lang::De,
            r#"{"Speed": "Geschwindigkeit", "{n} runs": "{n} Läufe"}"#,
        )
        .unwrap();
        assert_eq!(tr("Speed"), "Speed");
        set_current(Lang::De);
        assert_eq!(tr("Speed"), "Geschwindigkeit");
        assert_eq!(tr("Not in the table"), "Not in the table");
        assert_eq!(trf("{n} runs", &[("n", &3)]), "3 Läufe");
        assert_eq!(
            num("a_w 0.29 m/s², ISO 2631-1, 1.5e-3"),
            "a_w 0,29 m/s², ISO 2631-1, 1,5e-3"
        );
        assert_eq!(num("v. 12"), "v. 12");
        assert_eq!(parse_text("0,5"), "0.5");
        assert!(
            install(Lang::De, "[1, 2]")
                .unwrap_err()
                .contains("lang/de.json")
        );
        set_current(Lang::En);
        assert_eq!(num("0.29"), "0.29");
    }

    #[test]
    fn an_error_s_place_and_reason_are_said_in_the_language() {
        install(
            Lang::Fr,
            r#"{"line {n}": "ligne {n}", "column {n}": "colonne {n}",
                "'{text}' is not a number": "« {text} » n'est pas un nombre"}"#,
        )
        .unwrap();
        let e = crate::InputError::new(
            "floor.csv: line 3, column 2 (a)",
            crate::msg!("'{text}' is not a number", text = "1.5x"),
        );
        assert_eq!(
            error_text(&e),
            "floor.csv: line 3, column 2 (a): '1.5x' is not a number"
        );
        set_current(Lang::Fr);
        assert_eq!(
            error_text(&e),
            "floor.csv: ligne 3, colonne 2 (a): « 1,5x » n'est pas un nombre"
        );
        // Not a place: a name that only contains the word, or the word without a number.
        let odd = crate::InputError::new(
            "pipeline 3, column x",
            crate::message::Message::verbatim("1.5"),
        );
        assert_eq!(error_text(&odd), "pipeline 3, column x: 1.5");
        set_current(Lang::En);
    }
}
