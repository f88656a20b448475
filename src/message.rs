//! The engine's messages: an English template with `{name}` holes and the values that fill
//! them, so that a page in another language can say the same thing in its own words.
//!
//! The engine speaks English ([`Message`]'s `Display`: the command line, JSON, the handle's
//! errors). The page looks the template up in its language's table (the template *is* the key,
//! as for the page's own texts) and fills the holes itself, with its decimal mark in the
//! numbers ([`Message::render`]). Templates are written with [`msg!`](crate::msg), which the
//! key scanner of `tests/i18n.rs` collects; a text that is not one of ours (a parser's error,
//! an operating system's) travels as [`Message::verbatim`] and is shown as it is.

use std::fmt;

/// A value in a message's hole.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Arg {
    /// A name, a number, a file, a line: shown as it is (numbers with the page's decimal mark).
    Plain(String),
    /// Another message (a reason inside a sentence), itself said in the page's language.
    Nested(Message),
}

/// An English template with `{name}` holes and their values; see the module's text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Message {
    template: &'static str,
    args: Vec<(&'static str, Arg)>,
}

/// The template of a text that is not one of ours.
const VERBATIM: &str = "{text}";

impl Message {
    /// A message from its template and holes (see [`msg!`](crate::msg)).
    pub fn new(template: &'static str, args: Vec<(&'static str, Arg)>) -> Self {
        Self { template, args }
    }

    /// A text that is not one of the engine's templates (a parser's or the system's), shown
    /// as it is in every language.
    pub fn verbatim(text: impl Into<String>) -> Self {
        Self {
            template: VERBATIM,
            args: vec![("text", Arg::Plain(text.into()))],
        }
    }

    /// The English template (the key of its translations).
    pub fn template(&self) -> &'static str {
        self.template
    }

    /// Whether this is a text that is not one of the engine's templates.
    pub fn is_verbatim(&self) -> bool {
        self.template == VERBATIM
    }

    /// The holes' names and values.
    pub fn args(&self) -> &[(&'static str, Arg)] {
        &self.args
    }

    /// The message with `lookup(template)` as its template's words (a translation, or the
    /// template itself) and each plain value passed through `plain` (e.g. the page's decimal
    /// mark); nested messages are rendered the same way. A hole the words lack is dropped;
    /// a `{…}` the args do not fill stays as written.
    pub fn render(
        &self,
        lookup: &dyn Fn(&'static str) -> String,
        plain: &dyn Fn(&str) -> String,
    ) -> String {
        let words = if self.is_verbatim() {
            VERBATIM.to_owned()
        } else {
            lookup(self.template)
        };
        fill(&words, &mut |name| {
            let (_, arg) = self.args.iter().find(|(n, _)| *n == name)?;
            Some(match arg {
                Arg::Plain(s) if self.is_verbatim() => s.clone(),
                Arg::Plain(s) => plain(s),
                Arg::Nested(m) => m.render(lookup, plain),
            })
        })
    }

    /// The English text.
    pub fn english(&self) -> String {
        self.render(&|t| t.to_owned(), &|s| s.to_owned())
    }

    /// Whether the English text contains `pattern`.
    pub fn contains(&self, pattern: &str) -> bool {
        self.english().contains(pattern)
    }

    /// Whether the English text starts with `prefix`.
    pub fn starts_with(&self, prefix: &str) -> bool {
        self.english().starts_with(prefix)
    }

    /// Whether the English text is empty.
    pub fn is_empty(&self) -> bool {
        self.english().is_empty()
    }
}

impl fmt::Display for Message {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.english())
    }
}

impl PartialEq<str> for Message {
    fn eq(&self, other: &str) -> bool {
        self.english() == other
    }
}

impl PartialEq<&str> for Message {
    fn eq(&self, other: &&str) -> bool {
        self.english() == *other
    }
}

impl PartialEq<String> for Message {
    fn eq(&self, other: &String) -> bool {
        self.english() == *other
    }
}

impl serde::Serialize for Message {
    /// The English text (the JSON of the command line and of the page's handle).
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.english())
    }
}

/// `words` with each `{name}` hole replaced by `value(name)`, in one pass: a value is never
/// searched for holes again (a typed name such as `{known}` inside a refusal stays as typed).
/// A `{…}` that `value` does not fill, or that is not a name (letters, digits, `_`), stays as
/// written.
pub fn fill(words: &str, value: &mut dyn FnMut(&str) -> Option<String>) -> String {
    let mut out = String::with_capacity(words.len());
    let mut rest = words;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        let hole = after.find('}').and_then(|close| {
            let name = &after[..close];
            let is_name = !name.is_empty() && name.chars().all(|c| c.is_alphanumeric() || c == '_');
            is_name.then(|| value(name)).flatten().map(|v| (v, close))
        });
        match hole {
            Some((v, close)) => {
                out.push_str(&v);
                rest = &after[close + 1..];
            }
            None => {
                out.push('{');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// A [`Message`](crate::message::Message): `msg!("must be greater than 0 (got {value})", value
/// = v)`. `name = value` fills a hole with anything `Display`; `name => message` with another
/// [`Message`](crate::message::Message), said in the page's language too. The template must
/// be a literal: `tests/i18n.rs` collects it as a key of the page's tables.
#[macro_export]
macro_rules! msg {
    ($template:literal $(, $name:ident $op:tt $value:expr)* $(,)?) => {
        $crate::message::Message::new(
            $template,
            vec![$((stringify!($name), $crate::msg!(@arg $op $value))),*],
        )
    };
    (@arg = $value:expr) => {
        $crate::message::Arg::Plain(::std::string::ToString::to_string(&$value))
    };
    (@arg => $value:expr) => {
        $crate::message::Arg::Nested(::std::convert::Into::<$crate::message::Message>::into($value))
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn holes_are_filled_in_the_words_given_nested_messages_too() {
        let inner = crate::msg!("must be greater than 0 (got {value})", value = -5.5);
        let m = crate::msg!("{field} refused: {why}", field = "k_seat", why => inner.clone());
        assert_eq!(
            m.english(),
            "k_seat refused: must be greater than 0 (got -5.5)"
        );
        assert_eq!(m.to_string(), m.english());
        let said = m.render(
            &|t| match t {
                "{field} refused: {why}" => "{why} — {field} abgelehnt".to_owned(),
                "must be greater than 0 (got {value})" => {
                    "muss größer als 0 sein ({value})".to_owned()
                }
                other => other.to_owned(),
            },
            &|s| s.replace('.', ","),
        );
        assert_eq!(said, "muss größer als 0 sein (-5,5) — k_seat abgelehnt");
        assert!(m.contains("got -5.5") && m.starts_with("k_seat") && !m.is_empty());
        assert_eq!(inner, "must be greater than 0 (got -5.5)");
    }

    #[test]
    fn holes_are_filled_in_one_pass_so_a_value_is_never_read_as_a_hole() {
        let m = crate::msg!(
            "'{name}' is not a setting (known: {known})",
            name = "{known}",
            known = "k_seat, c_seat"
        );
        assert_eq!(
            m.english(),
            "'{known}' is not a setting (known: k_seat, c_seat)"
        );
        let mut seen = Vec::new();
        let out = fill("{a} {b} {a} {c} {} {x y} {unclosed", &mut |n| {
            seen.push(n.to_owned());
            (n != "c").then(|| format!("<{n}{{b}}>"))
        });
        assert_eq!(out, "<a{b}> <b{b}> <a{b}> {c} {} {x y} {unclosed");
        assert_eq!(seen, ["a", "b", "a", "c"]);
    }

    #[test]
    fn a_verbatim_text_is_shown_as_it_is_in_every_language() {
        let m = Message::verbatim("line 1.5: {oops}");
        let said = m.render(&|_| "ÜBERSETZT".to_owned(), &|s| s.replace('.', ","));
        assert_eq!(said, "line 1.5: {oops}");
        assert!(m.is_verbatim());
        assert_eq!(serde_json::to_string(&m).unwrap(), "\"line 1.5: {oops}\"");
    }
}
