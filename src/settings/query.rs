//! The `name=value&…` codec shared by the URL hash, localStorage and the CLI's `--set`:
//! percent-encoding, and parsing a query into typed entries — each refused entry named.

use crate::error::InputError;
use crate::message::Message;
use crate::msg;
use crate::settings::{Key, Value};

/// Percent-encodes everything but the URL-unreserved characters `A–Z a–z 0–9 - . _ ~`.
pub fn encode(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for b in text.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~') {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Decodes `%XX` escapes (and nothing else); refuses a broken escape or invalid UTF-8.
pub fn decode(text: &str) -> Result<String, Message> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .filter(|h| h.iter().all(u8::is_ascii_hexdigit))
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok());
            match hex {
                Some(b) => out.push(b),
                None => return Err(msg!("bad percent-escape in '{text}'", text = text)),
            }
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out)
        .map_err(|_| msg!("'{text}' is not valid UTF-8 once decoded", text = text))
}

/// Entries as `name=value&…`, percent-encoded, in the given order.
pub fn to_query(entries: &[(Key, Value)]) -> String {
    entries
        .iter()
        .map(|(k, v)| format!("{}={}", encode(k.name()), encode(&v.text(*k))))
        .collect::<Vec<_>>()
        .join("&")
}

/// Parses one `name=value` pair (already split from its neighbours) into a typed entry.
/// The error names the entry as it was written when its name cannot be read.
pub fn parse_entry(raw: &str) -> Result<(Key, Value), InputError> {
    let Some((n, v)) = raw.split_once('=') else {
        let shown = decode(raw).unwrap_or_else(|_| raw.to_owned());
        return Err(InputError::new(
            shown,
            msg!("not a setting: expected name=value"),
        ));
    };
    let name = decode(n).map_err(|e| InputError::new(n, e))?;
    if name.trim().is_empty() {
        let shown = decode(raw).unwrap_or_else(|_| raw.to_owned());
        return Err(InputError::new(
            shown,
            msg!("the entry has no name: an entry looks like name=value (e.g. road=paper2)"),
        ));
    }
    let key = Key::parse(&name)?;
    let text = decode(v).map_err(|e| InputError::new(key.name(), e))?;
    Ok((key, key.value(&text)?))
}

/// Parses `name=value&…` (a leading `#` or `?` is skipped; empty pieces between `&` are
/// ignored) into typed entries, in order, and the refusals — one per entry that is not
/// `name=value`, has an unknown or empty name, or a value its setting cannot take.
pub fn parse(text: &str) -> (Vec<(Key, Value)>, Vec<InputError>) {
    let text = text.trim();
    let text = text
        .strip_prefix('#')
        .or_else(|| text.strip_prefix('?'))
        .unwrap_or(text);
    let mut entries = Vec::new();
    let mut errors = Vec::new();
    for raw in text.split('&') {
        if raw.trim().is_empty() {
            continue;
        }
        match parse_entry(raw) {
            Ok(e) => entries.push(e),
            Err(e) => errors.push(e),
        }
    }
    (entries, errors)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_bad_entry_is_named() {
        let (entries, errors) = parse("#=paper9&k_seat=9000&&nonsense=1&road=paper9&flag&dt=%ZZ");
        assert_eq!(entries.len(), 1);
        let fields: Vec<&str> = errors.iter().map(|e| e.field.as_str()).collect();
        assert_eq!(
            fields,
            ["=paper9", "nonsense", "road", "flag", "dt"],
            "{errors:?}"
        );
        assert!(errors[0].message.contains("name=value"), "{}", errors[0]);
        assert!(!errors[0].message.contains("k_seat,"), "{}", errors[0]);
    }

    #[test]
    fn encoding_round_trips() {
        for t in ["a b", "x=y&z", "é", "100%", ""] {
            assert_eq!(decode(&encode(t)).unwrap(), t);
        }
        assert!(decode("%4").is_err());
    }
}
