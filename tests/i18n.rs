//! The language tables are complete: every text the interface shows is a key (the English text
//! in a `tr("…")` or `trf("…")` call, or one the engine's tables give: `dynamic_keys`), the key
//! list `src/app/i18n/keys.rs` and `assets/lang/en.json` are those keys, and each other
//! language (`assets/lang/{tr,de,es,fr}.json`) has every key, no stale one, the same `{holes}`,
//! and a text of its own — equal to English only where `tests/i18n_same*.txt` say so (names,
//! units, symbols) or the key has no word to translate.
//!
//! `RIDELAB_WRITE_LANG=1 cargo test --test i18n` rewrites `keys.rs` and `en.json` from the
//! source (the other languages are translated by hand).

#![cfg(feature = "app")]

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use ridelab::app::i18n::{self, Lang};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// Reads the Rust string literal that starts at `s[0] == '"'`: its value and the bytes read.
fn string_literal(s: &str) -> Option<(String, usize)> {
    let mut out = String::new();
    let mut it = s.char_indices().skip(1).peekable();
    while let Some((i, c)) = it.next() {
        match c {
            '"' => return Some((out, i + 1)),
            '\\' => {
                let (_, e) = it.next()?;
                match e {
                    'n' => out.push('\n'),
                    't' => out.push('\t'),
                    '\\' => out.push('\\'),
                    '"' => out.push('"'),
                    '\'' => out.push('\''),
                    '0' => out.push('\0'),
                    '\n' => {
                        while it.peek().is_some_and(|(_, c)| c.is_whitespace()) {
                            it.next();
                        }
                    }
                    'u' => {
                        let mut hex = String::new();
                        it.next(); // '{'
                        for (_, h) in it.by_ref() {
                            if h == '}' {
                                break;
                            }
                            hex.push(h);
                        }
                        out.push(char::from_u32(u32::from_str_radix(&hex, 16).ok()?)?);
                    }
                    other => panic!("unexpected escape \\{other}"),
                }
            }
            c => out.push(c),
        }
    }
    None
}

/// Every key in the source: the first argument of `tr("…")` / `trf("…")` when it is a
/// literal, and the template of each engine message (`msg!("…")`, outside the command line). A call whose argument is not a literal is fine (its keys come from
/// `dynamic_keys` or another literal).
fn source_keys() -> BTreeSet<String> {
    let mut files = Vec::new();
    rust_files(&root().join("src"), &mut files);
    let mut keys = BTreeSet::new();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        // Tests of the i18n and message modules themselves use made-up keys.
        let text = if f.ends_with("i18n/mod.rs") || f.ends_with("src/message.rs") {
            &text[..text.find("#[cfg(test)]").unwrap_or(text.len())]
        } else {
            text.as_str()
        };
        // The command line speaks English only: its own messages are not the page's keys.
        let calls: &[&str] = if f.starts_with(root().join("src/cli")) {
            &["tr(", "trf("]
        } else {
            &["tr(", "trf(", "msg!("]
        };
        for &call in calls {
            let mut from = 0;
            while let Some(i) = text[from..].find(call) {
                let at = from + i;
                from = at + call.len();
                let before = text[..at].chars().next_back();
                if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
                    continue; // attr(", …
                }
                // The literal may start on the next line (rustfmt breaks long calls).
                let lit = text[at + call.len()..].trim_start();
                if !lit.starts_with('"') {
                    continue; // tr(name): a key from elsewhere
                }
                let (key, _) = string_literal(lit)
                    .unwrap_or_else(|| panic!("{}: unterminated literal", f.display()));
                keys.insert(key);
            }
        }
    }
    for k in i18n::dynamic_keys() {
        keys.insert(k.to_owned());
    }
    keys
}

fn lang_path(code: &str) -> PathBuf {
    root().join("assets/lang").join(format!("{code}.json"))
}

fn read_table(code: &str) -> BTreeMap<String, String> {
    let path = lang_path(code);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn keys_rs(keys: &BTreeSet<String>) -> String {
    let mut s = String::from(
        "//! Every key of the interface's texts (generated by `RIDELAB_WRITE_LANG=1 cargo test --test i18n`;\n\
         //! the test fails when this list and the source differ).\n\n\
         /// The keys, sorted.\npub const KEYS: &[&str] = &[\n",
    );
    for k in keys {
        s.push_str(&format!("    {k:?},\n"));
    }
    s.push_str("];\n");
    s
}

fn en_json(keys: &BTreeSet<String>) -> String {
    let map: BTreeMap<&str, &str> = keys.iter().map(|k| (k.as_str(), k.as_str())).collect();
    serde_json::to_string_pretty(&map).unwrap() + "\n"
}

fn holes(s: &str) -> BTreeMap<String, usize> {
    let mut out = BTreeMap::new();
    let mut rest = s;
    while let Some(i) = rest.find('{') {
        rest = &rest[i + 1..];
        if let Some(j) = rest.find('}') {
            let name = &rest[..j];
            if !name.is_empty() && name.chars().all(|c| c.is_alphanumeric() || c == '_') {
                *out.entry(name.to_owned()).or_insert(0) += 1;
            }
            rest = &rest[j + 1..];
        }
    }
    out
}

/// Whether `key` has a word to translate: a run of three or more lower-case letters outside
/// its `{holes}` (so "SEAT", "VDV", "a_w", "km/h", "{n} %" need not change).
fn has_words(key: &str) -> bool {
    let mut stripped = String::new();
    let mut depth = 0;
    for c in key.chars() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            c if depth == 0 => stripped.push(c),
            _ => {}
        }
    }
    let mut run = 0;
    for c in stripped.chars() {
        if c.is_lowercase() {
            run += 1;
            if run >= 3 {
                return true;
            }
        } else {
            run = 0;
        }
    }
    false
}

/// `tests/i18n_same*.txt`: lines `code<TAB>key` (or `*<TAB>key` for every language) of texts
/// that stay as in English (`\n` for a line break in the key).
fn same_as_english() -> BTreeSet<(String, String)> {
    let mut text = String::new();
    for e in std::fs::read_dir(root().join("tests")).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if name.starts_with("i18n_same") && name.ends_with(".txt") {
            text.push_str(&std::fs::read_to_string(&p).unwrap());
            text.push('\n');
        }
    }
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .filter_map(|l| l.split_once('\t'))
        .map(|(c, k)| (c.to_owned(), k.replace("\\n", "\n")))
        .collect()
}

#[test]
fn key_list_and_english_table_follow_the_source() {
    let keys = source_keys();
    assert!(keys.len() > 50, "only {} keys found", keys.len());
    let keys_path = root().join("src/app/i18n/keys.rs");
    if std::env::var_os("RIDELAB_WRITE_LANG").is_some() {
        std::fs::write(&keys_path, keys_rs(&keys)).unwrap();
        std::fs::write(lang_path("en"), en_json(&keys)).unwrap();
    }
    let listed: BTreeSet<String> = i18n::keys::KEYS.iter().map(|k| (*k).to_owned()).collect();
    let missing: Vec<_> = keys.difference(&listed).take(10).collect();
    let stale: Vec<_> = listed.difference(&keys).take(10).collect();
    assert!(
        missing.is_empty() && stale.is_empty(),
        "src/app/i18n/keys.rs is out of date (run RIDELAB_WRITE_LANG=1 cargo test --test i18n): \
         missing {missing:?}, no longer used {stale:?}"
    );
    let en = read_table("en");
    let en_keys: BTreeSet<String> = en.keys().cloned().collect();
    assert_eq!(en_keys, keys, "assets/lang/en.json is out of date");
    for (k, v) in &en {
        assert_eq!(k, v, "en.json: the English text is the key");
    }
}

#[test]
fn every_language_has_every_key_in_its_own_words() {
    let keys = source_keys();
    let same = same_as_english();
    let mut problems = Vec::new();
    for lang in Lang::ALL.into_iter().filter(|l| *l != Lang::En) {
        let code = lang.code();
        let table = read_table(code);
        for k in &keys {
            match table.get(k) {
                None => problems.push(format!("{code}: missing {k:?}")),
                Some(v) if v.trim().is_empty() => problems.push(format!("{code}: empty {k:?}")),
                Some(v) => {
                    if holes(v) != holes(k) {
                        problems.push(format!("{code}: {k:?} → {v:?} changes the {{holes}}"));
                    }
                    let allowed = !has_words(k)
                        || same.contains(&(code.to_owned(), k.clone()))
                        || same.contains(&("*".to_owned(), k.clone()));
                    if v == k && !allowed {
                        problems.push(format!("{code}: {k:?} is left in English"));
                    }
                }
            }
        }
        for k in table.keys().filter(|k| !keys.contains(*k)) {
            problems.push(format!("{code}: {k:?} is no longer used"));
        }
        let json = std::fs::read_to_string(lang_path(code)).unwrap();
        i18n::install(lang, &json).unwrap();
    }
    let n = problems.len();
    problems.truncate(40);
    assert!(
        n == 0,
        "{n} problems in the language tables:\n{}",
        problems.join("\n")
    );
}

#[test]
fn a_translated_text_reaches_the_caller_and_missing_keys_fall_back() {
    let table = read_table("de");
    let (k, v) = table
        .iter()
        .find(|(k, v)| k != v && holes(k).is_empty())
        .expect("a translated key");
    let json = std::fs::read_to_string(lang_path("de")).unwrap();
    i18n::install(Lang::De, &json).unwrap();
    i18n::set_current(Lang::De);
    assert_eq!(i18n::tr(k), v.as_str());
    assert_eq!(i18n::tr("no such key, ever"), "no such key, ever");
    let strings: BTreeMap<String, String> = serde_json::from_str(&i18n::strings_json()).unwrap();
    assert_eq!(strings.get(k.as_str()), Some(v));
    assert_eq!(strings.len(), i18n::keys::KEYS.len());
    i18n::set_current(Lang::En);
}
