//! No module of any workspace crate imports a module that imports it back.
//!
//! Every `crate::`, `super::` and `self::` path in each crate's `src/` (comments and string
//! literals removed, `use` groups expanded) is resolved to the module it names. A path from
//! module `a::b::x` to `a::c::y` is an arrow between the siblings `a::b` and `a::c` (the
//! children of their deepest common ancestor); the test fails on any circle of arrows among
//! the children of one module, naming the files and the names that tie them.
//!
//! Run it alone with `cargo test -p xtask --test module_cycles`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A module path inside one crate: `[]` is the crate root, `["commands", "ceti"]` is
/// `crate::commands::ceti`.
type ModPath = Vec<String>;

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask sits in the workspace").into()
}

/// The crates' `src` folders: every workspace member with a `src/lib.rs` or `src/main.rs`.
fn crate_sources(root: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(root).expect("workspace folder") {
        let src = entry.expect("entry").path().join("src");
        if src.join("lib.rs").is_file() || src.join("main.rs").is_file() {
            out.push(src);
        }
    }
    out.sort();
    out
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("source folder") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The module a file is, from its place under `src` (`lib.rs` is the root, `a/mod.rs` and
/// `a.rs` are `a`); `main.rs` beside a `lib.rs` is a crate of its own and has no siblings.
fn module_of(src: &Path, file: &Path) -> Option<ModPath> {
    let rel = file.strip_prefix(src).ok()?;
    let mut parts: ModPath = rel.iter().map(|p| p.to_string_lossy().into_owned()).collect();
    let last = parts.pop()?;
    match last.as_str() {
        "lib.rs" if parts.is_empty() => {}
        "main.rs" if parts.is_empty() => return None,
        "mod.rs" => {}
        other => parts.push(other.trim_end_matches(".rs").to_string()),
    }
    Some(parts)
}

/// Source text with comments, string and character literals blanked (lengths kept).
fn code_only(text: &str) -> String {
    let b = text.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i..].starts_with(b"//") {
            while i < b.len() && b[i] != b'\n' {
                out.push(b' ');
                i += 1;
            }
        } else if b[i..].starts_with(b"/*") {
            let mut depth = 0;
            while i < b.len() {
                if b[i..].starts_with(b"/*") {
                    depth += 1;
                    out.extend(b"  ");
                    i += 2;
                } else if b[i..].starts_with(b"*/") {
                    depth -= 1;
                    out.extend(b"  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    out.push(if b[i] == b'\n' { b'\n' } else { b' ' });
                    i += 1;
                }
            }
        } else if b[i] == b'r' && raw_string_hashes(&b[i..]).is_some() {
            let hashes = raw_string_hashes(&b[i..]).expect("checked");
            let close: Vec<u8> =
                std::iter::once(b'"').chain(std::iter::repeat_n(b'#', hashes)).collect();
            let start = i;
            i += 2 + hashes;
            while i < b.len() && !b[i..].starts_with(&close) {
                i += 1;
            }
            i = (i + close.len()).min(b.len());
            out.extend(std::iter::repeat_n(b' ', i - start));
        } else if b[i] == b'"' {
            out.push(b' ');
            i += 1;
            while i < b.len() && b[i] != b'"' {
                if b[i] == b'\\' {
                    out.push(b' ');
                    i += 1;
                }
                out.push(b' ');
                i += 1;
            }
            out.push(b' ');
            i += 1;
        } else if b[i] == b'\'' && char_literal_len(&b[i..]).is_some() {
            let n = char_literal_len(&b[i..]).expect("checked");
            out.extend(std::iter::repeat_n(b' ', n));
            i += n;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// `Some(number of #)` if `b` opens a raw string `r"`, `r#"`, ...
fn raw_string_hashes(b: &[u8]) -> Option<usize> {
    let hashes = b[1..].iter().take_while(|c| **c == b'#').count();
    (b.get(1 + hashes) == Some(&b'"')).then_some(hashes)
}

/// Length of a character literal at the start of `b` (`'a'`, `'\n'`, `'\u{..}'`), or `None`
/// for a lifetime.
fn char_literal_len(b: &[u8]) -> Option<usize> {
    if b.get(1) == Some(&b'\\') {
        let end = b.get(3..)?.iter().position(|c| *c == b'\'')?;
        return Some(end + 4);
    }
    let ch = (1..=4).rev().find_map(|n| std::str::from_utf8(&b[1..(1 + n).min(b.len())]).ok())?;
    let c = ch.chars().next()?;
    let len = c.len_utf8();
    (b.get(1 + len) == Some(&b'\'')).then_some(len + 2)
}

fn is_ident(c: u8) -> bool {
    c.is_ascii_alphanumeric() || c == b'_'
}

/// The paths a group `{a::b, c, d::{e, f}}` (or a plain `a::b`) starting at `b[i]` names,
/// each as its segments; `i` ends after what was read.
fn read_paths(b: &[u8], i: &mut usize, prefix: &[String], out: &mut Vec<Vec<String>>) {
    let skip_ws = |i: &mut usize| {
        while *i < b.len() && b[*i].is_ascii_whitespace() {
            *i += 1;
        }
    };
    let mut path: Vec<String> = prefix.to_vec();
    loop {
        skip_ws(i);
        if *i < b.len() && b[*i] == b'{' {
            *i += 1;
            loop {
                skip_ws(i);
                if *i >= b.len() {
                    return;
                }
                if b[*i] == b'}' {
                    *i += 1;
                    return;
                }
                if b[*i] == b',' {
                    *i += 1;
                    continue;
                }
                let before = *i;
                read_paths(b, i, &path, out);
                if *i == before {
                    *i += 1;
                }
            }
        }
        let start = *i;
        while *i < b.len() && is_ident(b[*i]) {
            *i += 1;
        }
        if *i == start {
            out.push(path);
            return;
        }
        path.push(String::from_utf8_lossy(&b[start..*i]).into_owned());
        let mut j = *i;
        while j < b.len() && b[j].is_ascii_whitespace() {
            j += 1;
        }
        if b[j..].starts_with(b"::") {
            *i = j + 2;
        } else {
            out.push(path);
            return;
        }
    }
}

/// Inline `mod NAME {` blocks: for each byte, the inline modules it is inside.
fn inline_modules(code: &str) -> Vec<(usize, usize, String)> {
    let b = code.as_bytes();
    let mut spans = Vec::new();
    let mut open: Vec<(usize, String, usize)> = Vec::new(); // (start, name, depth)
    let mut depth = 0usize;
    let mut i = 0;
    while i < b.len() {
        let at_word = i == 0 || !is_ident(b[i - 1]);
        if at_word && b[i..].starts_with(b"mod ") {
            let mut j = i + 4;
            let s = j;
            while j < b.len() && is_ident(b[j]) {
                j += 1;
            }
            let name = code[s..j].to_string();
            while j < b.len() && b[j].is_ascii_whitespace() {
                j += 1;
            }
            if b.get(j) == Some(&b'{') {
                depth += 1;
                open.push((j, name, depth));
                i = j + 1;
                continue;
            }
        }
        match b[i] {
            b'{' => depth += 1,
            b'}' => {
                if open.last().is_some_and(|o| o.2 == depth) {
                    let (start, name, _) = open.pop().expect("checked");
                    spans.push((start, i, name));
                }
                depth = depth.saturating_sub(1);
            }
            _ => {}
        }
        i += 1;
    }
    spans
}

/// Every module path named from `module` (a file's module) by `crate::`, `super::` and
/// `self::` paths in `code`, resolved to absolute paths, with the name that follows.
fn references(module: &ModPath, code: &str) -> Vec<ModPath> {
    let b = code.as_bytes();
    let inline = inline_modules(code);
    let mut out = Vec::new();
    for keyword in ["crate", "super", "self"] {
        let mut from = 0;
        while let Some(pos) = code[from..].find(keyword) {
            let at = from + pos;
            from = at + keyword.len();
            let before_ok =
                at == 0 || !(is_ident(b[at - 1]) || b[at - 1] == b'$' || b[at - 1] == b':');
            if !before_ok || !code[from..].trim_start().starts_with("::") {
                continue;
            }
            // The module this occurrence is in: the file's and its enclosing inline modules.
            let mut here = module.clone();
            let mut enclosing: Vec<&(usize, usize, String)> =
                inline.iter().filter(|(s, e, _)| *s < at && at < *e).collect();
            enclosing.sort_by_key(|(s, _, _)| *s);
            here.extend(enclosing.iter().map(|(_, _, n)| n.clone()));
            let mut i = at;
            let mut paths = Vec::new();
            read_paths(b, &mut i, &[], &mut paths);
            for p in paths {
                if let Some(abs) = resolve(&here, &p) {
                    out.push(abs);
                }
            }
        }
    }
    out
}

/// The absolute path a relative path `p` (starting with crate, super or self) names from
/// module `here`.
fn resolve(here: &ModPath, p: &[String]) -> Option<ModPath> {
    let mut it = p.iter().peekable();
    let mut base: ModPath = match it.next()?.as_str() {
        "crate" => Vec::new(),
        "self" => here.clone(),
        "super" => here[..here.len().checked_sub(1)?].to_vec(),
        _ => return None,
    };
    while it.peek().is_some_and(|s| *s == "super") {
        it.next();
        base.pop()?;
    }
    base.extend(it.cloned());
    Some(base)
}

/// The arrows between sibling modules: (parent, from child, to child) -> names that tie them.
type Arrows = BTreeMap<(ModPath, String, String), BTreeSet<String>>;

fn arrows_of_crate(src: &Path) -> (Arrows, BTreeMap<ModPath, PathBuf>) {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let mut modules: BTreeMap<ModPath, PathBuf> = BTreeMap::new();
    let mut texts = Vec::new();
    for f in &files {
        if let Some(m) = module_of(src, f) {
            modules.insert(m.clone(), f.clone());
            texts.push((m, code_only(&std::fs::read_to_string(f).expect("readable source"))));
        }
    }
    let mut arrows = Arrows::new();
    for (from, code) in &texts {
        for target in references(from, code) {
            // The module `target` names: its longest prefix that is a file module, or one
            // segment below a known module (an inline module or an item).
            let common = from.iter().zip(&target).take_while(|(a, b)| a == b).count();
            if common >= from.len() || common >= target.len() {
                continue; // an ancestor or a descendant: not a sibling
            }
            let parent: ModPath = from[..common].to_vec();
            let a = from[common].clone();
            let b = target[common].clone();
            let mut child = parent.clone();
            child.push(b.clone());
            if !modules.contains_key(&child) {
                continue; // an item of the parent (a re-export or a type), not a module
            }
            let name = target.get(common + 1).cloned().unwrap_or_else(|| b.clone());
            arrows.entry((parent, a, b)).or_default().insert(name);
        }
    }
    (arrows, modules)
}

/// Strongly connected components of more than one node (Tarjan).
fn circles(
    nodes: &BTreeSet<String>,
    edges: &BTreeMap<String, BTreeSet<String>>,
) -> Vec<Vec<String>> {
    struct State<'a> {
        edges: &'a BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<String, usize>,
        low: BTreeMap<String, usize>,
        stack: Vec<String>,
        on: BTreeSet<String>,
        next: usize,
        out: Vec<Vec<String>>,
    }
    fn visit(v: &str, s: &mut State) {
        s.index.insert(v.into(), s.next);
        s.low.insert(v.into(), s.next);
        s.next += 1;
        s.stack.push(v.into());
        s.on.insert(v.into());
        for w in s.edges.get(v).cloned().unwrap_or_default() {
            if !s.index.contains_key(&w) {
                visit(&w, s);
                let l = s.low[&w].min(s.low[v]);
                s.low.insert(v.into(), l);
            } else if s.on.contains(&w) {
                let l = s.index[&w].min(s.low[v]);
                s.low.insert(v.into(), l);
            }
        }
        if s.low[v] == s.index[v] {
            let mut comp = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on.remove(&w);
                let done = w == v;
                comp.push(w);
                if done {
                    break;
                }
            }
            if comp.len() > 1 {
                comp.sort();
                s.out.push(comp);
            }
        }
    }
    let mut s = State {
        edges,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        next: 0,
        out: Vec::new(),
    };
    for n in nodes {
        if !s.index.contains_key(n) {
            visit(n, &mut s);
        }
    }
    s.out
}

/// The circles of one crate, each described with its files and the names on each arrow.
fn crate_circles(src: &Path) -> Vec<String> {
    let (arrows, modules) = arrows_of_crate(src);
    let mut by_parent: BTreeMap<ModPath, BTreeMap<String, BTreeSet<String>>> = BTreeMap::new();
    for (parent, a, b) in arrows.keys() {
        by_parent
            .entry(parent.clone())
            .or_default()
            .entry(a.clone())
            .or_default()
            .insert(b.clone());
    }
    let mut out = Vec::new();
    for (parent, edges) in &by_parent {
        let nodes: BTreeSet<String> = edges
            .iter()
            .flat_map(|(a, bs)| std::iter::once(a.clone()).chain(bs.iter().cloned()))
            .collect();
        for circle in circles(&nodes, edges) {
            let file = |m: &String| {
                let mut p = parent.clone();
                p.push(m.clone());
                modules.get(&p).map(|f| f.display().to_string()).unwrap_or_else(|| m.clone())
            };
            let mut lines = vec![format!("circle of {} modules:", circle.len())];
            for ((p, a, b), names) in &arrows {
                if p == parent && circle.contains(a) && circle.contains(b) {
                    let names: Vec<&str> = names.iter().map(String::as_str).collect();
                    lines.push(format!("  {} -> {}: {}", file(a), file(b), names.join(", ")));
                }
            }
            out.push(lines.join("\n"));
        }
    }
    out
}

#[test]
fn no_module_imports_a_module_that_imports_it() {
    let root = workspace_root();
    let crates = crate_sources(&root);
    assert!(crates.len() >= 18, "found {} crates under {}", crates.len(), root.display());
    let found: Vec<String> = crates.iter().flat_map(|src| crate_circles(src)).collect();
    assert!(found.is_empty(), "module circles:\n{}", found.join("\n"));
}

/// The reader finds a planted circle, and only through code: a comment or a string naming
/// a module is no arrow.
#[test]
fn a_planted_circle_is_found() {
    let dir = tempfile::tempdir().expect("temp folder");
    let src = dir.path().join("src");
    std::fs::create_dir_all(src.join("outer")).expect("folders");
    let write = |name: &str, text: &str| std::fs::write(src.join(name), text).expect("write");
    write("lib.rs", "pub mod a;\npub mod b;\npub mod c;\npub mod outer;\n");
    write("a.rs", "use crate::{b::B, outer::inner::X};\npub struct A;\n");
    write("b.rs", "pub struct B(super::c::C);\n// crate::a::A in a comment\n");
    write(
        "c.rs",
        "pub struct C;\nconst S: &str = \"crate::a::A\";\nmod tests { use super::super::a::A; }\n",
    );
    write("outer/mod.rs", "pub mod inner;\npub mod other;\n");
    write("outer/inner.rs", "pub struct X(super::other::Y);\n");
    write("outer/other.rs", "pub struct Y;\nfn f() -> crate::outer::inner::X { todo!() }\n");
    let found = crate_circles(&src);
    assert_eq!(found.len(), 2, "{found:#?}");
    assert!(found.iter().any(|c| c.contains("a.rs -> ") && c.contains("c.rs -> ")), "{found:#?}");
    assert!(
        found.iter().any(|c| c.contains("inner.rs -> ") && c.contains("other.rs -> ")),
        "{found:#?}"
    );
    // Without the test module's import of `a`, the first circle is gone.
    write("c.rs", "pub struct C;\nconst S: &str = \"crate::a::A\";\n");
    let found = crate_circles(&src);
    assert_eq!(found.len(), 1, "{found:#?}");
}
