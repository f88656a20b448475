//! The source reads top-down: no import cycle between files, and each top-level folder uses
//! only the ones below it (error < limits < text < model, road < solver < analysis < pipeline <
//! seat < settings < cli, app < web). The checker reads the `use` lines and the paths of
//! `src/**/*.rs` (`crate::…`, `super::…`, `self::…`, and a `mod.rs`'s own children by name);
//! it uses nothing of the engine.
//!
//! What counts as "a uses b": a path in a (outside its `#[cfg(test)]` module and comments)
//! that names an item of b, or names b itself. A folder's front — `mod.rs`, `lib.rs` — may
//! declare, re-export and compose its own children: those edges are not counted (they are
//! the tree, not a use), so a child using its `mod.rs` is fine while that `mod.rs` only
//! composes; two files of a folder using each other, or a child reaching a sibling that uses
//! it, is a cycle.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A file's module path: `src/app/record/mod.rs` → `["app", "record"]`.
fn module_of(root: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(root).unwrap().with_extension("");
    let mut segs: Vec<String> = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if matches!(segs.last().map(String::as_str), Some("mod" | "lib")) {
        segs.pop();
    }
    segs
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

/// The text that is code outside tests: line comments dropped, the `#[cfg(test)] mod` cut.
fn code_of(text: &str) -> String {
    let body = match text.find("#[cfg(test)]\nmod ") {
        Some(i) => &text[..i],
        None => text,
    };
    body.lines()
        .map(|l| match l.find("//") {
            Some(i) => &l[..i],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Splits the inside of a `{…}` use group at its top-level commas.
fn group_items(inner: &str) -> Vec<String> {
    let (mut depth, mut cur, mut out) = (0, String::new(), Vec::new());
    for c in inner.chars() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            _ => {}
        }
        if c == ',' && depth == 0 {
            out.push(std::mem::take(&mut cur));
        } else {
            cur.push(c);
        }
    }
    out.push(cur);
    out
}

/// Every path starting with `crate`, `super` or `self`, as segments; a use group
/// `a::{b, c::d}` gives `a::b` and `a::c::d` (nested groups stop at their prefix).
fn paths_in(code: &str) -> Vec<Vec<String>> {
    let chars: Vec<char> = code.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let starts = ["crate::", "super::", "self::"].iter().find(|k| {
            let k: Vec<char> = k.chars().collect();
            chars[i..].starts_with(&k)
                && (i == 0 || !(is_ident(chars[i - 1]) || chars[i - 1] == ':'))
        });
        if starts.is_none() {
            i += 1;
            continue;
        }
        // segments separated by `::`
        let mut segs = Vec::new();
        let mut j = i;
        loop {
            let s = j;
            while j < chars.len() && is_ident(chars[j]) {
                j += 1;
            }
            if j > s {
                segs.push(chars[s..j].iter().collect::<String>());
            }
            if chars[j..].starts_with(&[':', ':']) {
                j += 2;
                if j < chars.len() && chars[j] == '{' {
                    let (mut depth, start) = (0, j);
                    while j < chars.len() {
                        match chars[j] {
                            '{' => depth += 1,
                            '}' => depth -= 1,
                            _ => {}
                        }
                        j += 1;
                        if depth == 0 {
                            break;
                        }
                    }
                    let inner: String = chars[start + 1..j - 1].iter().collect();
                    for item in group_items(&inner) {
                        let item = item.split(" as ").next().unwrap_or("").trim().to_owned();
                        let head = item.split("::{").next().unwrap_or("");
                        let mut p = segs.clone();
                        p.extend(
                            head.split("::")
                                .map(|s| s.trim().to_owned())
                                .filter(|s| !s.is_empty()),
                        );
                        out.push(p);
                    }
                    segs.clear();
                    break;
                }
                continue;
            }
            break;
        }
        if !segs.is_empty() {
            out.push(segs);
        }
        i = j.max(i + 1);
    }
    out
}

/// The child modules a file declares (`mod x;`, `pub mod x;`, `pub(crate) mod x;`).
fn children_of(code: &str) -> Vec<String> {
    code.lines()
        .filter_map(|l| {
            let l = l.trim();
            let l = match l.strip_prefix("pub") {
                Some(r) if r.starts_with('(') => r.split_once(')').map_or(r, |(_, r)| r),
                Some(r) => r,
                None => l,
            };
            l.trim_start()
                .strip_prefix("mod ")
                .and_then(|r| r.strip_suffix(';'))
                .map(|n| n.trim().to_owned())
        })
        .collect()
}

/// Files (relative to `root`) and the files each uses.
type Graph = BTreeMap<String, BTreeSet<String>>;

fn graph(root: &Path) -> Graph {
    let mut files = Vec::new();
    rust_files(root, &mut files);
    files.retain(|f| f.file_name().is_some_and(|n| n != "main.rs"));
    let modules: BTreeMap<Vec<String>, String> = files
        .iter()
        .map(|f| {
            let rel = f
                .strip_prefix(root)
                .unwrap()
                .to_string_lossy()
                .replace('\\', "/");
            (module_of(root, f), rel)
        })
        .collect();
    let resolve = |segs: &[String]| {
        (0..=segs.len())
            .rev()
            .find_map(|n| modules.get(&segs[..n]).cloned())
    };
    let mut g = Graph::new();
    for f in &files {
        let rel = f
            .strip_prefix(root)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        let me = module_of(root, f);
        let code = code_of(&std::fs::read_to_string(f).unwrap());
        let front = rel.ends_with("mod.rs") || rel.ends_with("lib.rs");
        let mut uses = BTreeSet::new();
        for p in paths_in(&code) {
            let mut at = me.clone();
            let mut rest = p.as_slice();
            if rest.first().is_some_and(|s| s == "crate") {
                at.clear();
                rest = &rest[1..];
            }
            while let Some(s) = rest.first().filter(|s| *s == "super" || *s == "self") {
                if s == "super" {
                    at.pop();
                }
                rest = &rest[1..];
            }
            at.extend(rest.iter().filter(|s| *s != "self").cloned());
            if let Some(t) = resolve(&at) {
                uses.insert(t);
            }
        }
        for c in children_of(&code) {
            let named = code.match_indices(&format!("{c}::")).any(|(i, _)| {
                let before = code[..i].chars().next_back();
                !before.is_some_and(|b| is_ident(b) || b == ':')
            }) || code.contains(&format!("use {c};"))
                || code.contains(&format!("use {c}::"));
            let mut child = me.clone();
            child.push(c);
            if let (true, Some(t)) = (named, modules.get(&child)) {
                uses.insert(t.clone());
            }
        }
        uses.remove(&rel);
        if front {
            // a folder's front may declare, re-export and compose its own children
            uses.retain(|t| {
                let mut m = module_of(root, &root.join(t));
                m.pop();
                m != me
            });
        }
        g.insert(rel, uses);
    }
    g
}

/// The strongly connected components of more than one node (Tarjan).
fn cycles(g: &Graph) -> Vec<Vec<String>> {
    struct T<'g> {
        g: &'g Graph,
        index: BTreeMap<&'g str, usize>,
        low: BTreeMap<&'g str, usize>,
        stack: Vec<&'g str>,
        on: BTreeSet<&'g str>,
        out: Vec<Vec<String>>,
    }
    fn visit<'g>(t: &mut T<'g>, v: &'g str) {
        let n = t.index.len();
        t.index.insert(v, n);
        t.low.insert(v, n);
        t.stack.push(v);
        t.on.insert(v);
        for w in t.g.get(v).into_iter().flatten() {
            let w = w.as_str();
            if !t.index.contains_key(w) {
                visit(t, w);
                let lw = t.low[w];
                let lv = t.low.get_mut(v).unwrap();
                *lv = (*lv).min(lw);
            } else if t.on.contains(w) {
                let iw = t.index[w];
                let lv = t.low.get_mut(v).unwrap();
                *lv = (*lv).min(iw);
            }
        }
        if t.low[v] == t.index[v] {
            let mut c = Vec::new();
            while let Some(w) = t.stack.pop() {
                t.on.remove(w);
                c.push(w.to_owned());
                if w == v {
                    break;
                }
            }
            if c.len() > 1 {
                c.sort();
                t.out.push(c);
            }
        }
    }
    let mut t = T {
        g,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in g.keys() {
        if !t.index.contains_key(v.as_str()) {
            visit(&mut t, v);
        }
    }
    t.out
}

/// The edges inside each cycle, for the message.
fn describe(g: &Graph, cs: &[Vec<String>]) -> String {
    cs.iter()
        .map(|c| {
            c.iter()
                .map(|a| {
                    let inside: Vec<&str> = g[a]
                        .iter()
                        .filter(|b| c.contains(b))
                        .map(String::as_str)
                        .collect();
                    format!("  {a} uses {}", inside.join(", "))
                })
                .collect::<Vec<_>>()
                .join("\n")
        })
        .collect::<Vec<_>>()
        .join("\n  --\n")
}

/// The top-level folder (or root file) a file is in: `app/record/mod.rs` → `app`,
/// `error.rs` → `error`.
fn unit(file: &str) -> &str {
    match file.split_once('/') {
        Some((top, _)) => top,
        None => file.trim_end_matches(".rs"),
    }
}

/// The layers, lowest first; a folder may use only folders of a lower layer.
const LAYERS: &[&[&str]] = &[
    &["error"],
    &["limits"],
    &["text"],
    &["model", "road"],
    &["solver"],
    &["analysis"],
    &["pipeline"],
    &["seat"],
    &["settings"],
    &["cli", "app"],
    &["web"],
];

/// Uses against the layers that are known and being moved (each with its reason); any other
/// is a failure.
const KNOWN: &[(&str, &str, &str)] = &[];

fn layer(u: &str) -> Option<usize> {
    LAYERS.iter().position(|l| l.contains(&u))
}

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

#[test]
fn no_file_uses_a_file_that_uses_it_back() {
    let g = graph(&src());
    assert!(g.len() > 50, "read {} files", g.len());
    let cs = cycles(&g);
    assert!(
        cs.is_empty(),
        "import cycles between files:\n{}",
        describe(&g, &cs)
    );
}

#[test]
fn folders_use_only_the_ones_below() {
    let g = graph(&src());
    let mut folders = Graph::new();
    let mut wrong = Vec::new();
    for (a, uses) in &g {
        for b in uses {
            let (ua, ub) = (unit(a), unit(b));
            if ua == ub || ua == "lib" || ub == "lib" {
                continue;
            }
            if KNOWN.iter().any(|(f, to, _)| f == a && *to == ub) {
                continue;
            }
            folders
                .entry(ua.to_owned())
                .or_default()
                .insert(ub.to_owned());
            if let (Some(la), Some(lb)) = (layer(ua), layer(ub))
                && lb >= la
            {
                wrong.push(format!("{a} uses {b}: {ub} is not below {ua}"));
            }
        }
    }
    let cs = cycles(&folders);
    assert!(
        cs.is_empty(),
        "cycles between folders:\n{}",
        describe(&folders, &cs)
    );
    assert!(
        wrong.is_empty(),
        "uses against the layers:\n{}",
        wrong.join("\n")
    );
}

/// The checker on a small tree written here: it must see a cycle through a use group, a
/// sibling reached through `super::`, and a cycle through a `mod.rs` that uses its child's
/// sibling — and not count a front composing its children.
#[test]
fn the_checker_finds_the_cycles_it_is_for() {
    let dir = std::env::temp_dir().join(format!("ridelab-layers-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let w = |p: &str, t: &str| {
        let p = dir.join(p);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, t).unwrap();
    };
    w("lib.rs", "pub mod a;\npub mod b;\n");
    w(
        "a/mod.rs",
        "//! a\nmod x;\nmod y;\npub use x::X;\npub fn f() { y::g(); }\n",
    );
    w("a/x.rs", "use super::y::{self, Y};\npub struct X;\n");
    w(
        "a/y.rs",
        "use crate::a::{x::X, f};\npub struct Y;\npub fn g() {}\n",
    );
    w("b/mod.rs", "mod p;\nmod q;\npub use p::P;\n");
    w(
        "b/p.rs",
        "use super::q::Q; // comment: crate::a::x\npub struct P;\n",
    );
    w(
        "b/q.rs",
        "pub struct Q;\n#[cfg(test)]\nmod tests { use super::super::p::P; }\n",
    );
    let g = graph(&dir);
    assert_eq!(g["a/x.rs"], BTreeSet::from(["a/y.rs".to_owned()]));
    assert_eq!(
        g["a/y.rs"],
        BTreeSet::from(["a/mod.rs".to_owned(), "a/x.rs".to_owned()])
    );
    assert!(
        g["a/mod.rs"].is_empty(),
        "a front's children are not counted"
    );
    assert_eq!(g["b/p.rs"], BTreeSet::from(["b/q.rs".to_owned()]));
    assert!(g["b/q.rs"].is_empty(), "tests and comments are not counted");
    assert_eq!(
        cycles(&g),
        vec![vec!["a/x.rs".to_owned(), "a/y.rs".to_owned()]]
    );
    let _ = std::fs::remove_dir_all(&dir);
}
