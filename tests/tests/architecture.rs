//! The crates' top-level modules depend on each other in one direction: no module reaches,
//! through `crate::` paths, a module that reaches it back (docs/architecture.md, "Layers
//! inside core" and "Folders inside host").
//!
//! The graph is read from the sources: every `crate::name` outside comments and outside
//! `#[cfg(test)]` code is an edge from the file's top-level module to `name`, and a path
//! through a root re-export (`crate::HostError`, from `pub use error::HostError;` in
//! `lib.rs`) an edge to the module the name comes from. Tests may reach anywhere, so they
//! are left out (code after `#[cfg(test)]`, and the files `#[cfg(test)] mod tests;`
//! declares).

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::Path;

type Graph = BTreeMap<String, BTreeSet<String>>;

/// The names the crate root re-exports, each with the top-level module it comes from:
/// `pub use error::HostError;` in `lib.rs` makes `crate::HostError` a path into `error`.
fn root_reexports(src: &Path) -> BTreeMap<String, String> {
    let lib = fs::read_to_string(src.join("lib.rs")).expect("read lib.rs");
    let mut names = BTreeMap::new();
    for line in lib.lines() {
        let Some(path) = line.trim().strip_prefix("pub use ") else {
            continue;
        };
        let path = path.trim_end_matches(';').trim();
        let path = path.strip_prefix("self::").unwrap_or(path);
        let Some((module, rest)) = path.split_once("::") else {
            continue;
        };
        let items: Vec<&str> = match rest.strip_prefix('{') {
            Some(group) => group.trim_end_matches('}').split(',').collect(),
            None => vec![rest],
        };
        for item in items {
            // `a::B as C` re-exports `C`.
            let name = item.rsplit([':', ' ']).next().unwrap_or("").trim();
            if !name.is_empty() && name != "*" && name != "self" {
                names.insert(name.to_string(), module.to_string());
            }
        }
    }
    names
}

/// The files that `#[cfg(test)] mod name;` in `path` declares (the module's tests).
fn test_children(path: &Path, text: &str) -> Vec<std::path::PathBuf> {
    let dir = path.parent().expect("a parent");
    let stem = path.file_stem().expect("a stem").to_string_lossy();
    let dir = if stem == "mod" || stem == "lib" || stem == "main" {
        dir.to_path_buf()
    } else {
        dir.join(&*stem)
    };
    let mut out = Vec::new();
    let mut lines = text.lines().map(str::trim);
    while let Some(line) = lines.next() {
        if line != "#[cfg(test)]" {
            continue;
        }
        let Some(next) = lines.next() else { break };
        let next = next.strip_prefix("pub ").unwrap_or(next);
        if let Some(name) = next.strip_prefix("mod ").and_then(|n| n.strip_suffix(';')) {
            out.push(dir.join(format!("{name}.rs")));
            out.push(dir.join(name));
        }
    }
    out
}

/// The first segments of the paths in a `crate::{...}` group (`group` starts after the
/// `{`), up to its closing brace.
fn group_heads(group: &str) -> Vec<String> {
    let mut heads = Vec::new();
    let mut depth = 0;
    let mut item = String::new();
    for c in group.chars() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => break,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                heads.push(std::mem::take(&mut item));
                continue;
            }
            _ => {}
        }
        if depth == 0 {
            item.push(c);
        }
    }
    heads.push(item);
    heads
        .iter()
        .map(|h| {
            let h = h.trim();
            h.split(|c: char| !(c.is_alphanumeric() || c == '_'))
                .next()
                .unwrap_or("")
                .to_string()
        })
        .filter(|h| !h.is_empty())
        .collect()
}

/// The `crate::` edges of the top-level modules under `src`. A path through a root
/// re-export (`crate::HostError`) is an edge to the module it comes from.
fn module_graph(src: &Path) -> Graph {
    let reexports = root_reexports(src);
    let mut files = Vec::new();
    let mut stack = vec![src.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in fs::read_dir(&dir).expect("read the source tree") {
            let path = entry.expect("a directory entry").path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                files.push(path);
            }
        }
    }
    let texts: BTreeMap<_, _> = files
        .iter()
        .map(|p| {
            (
                p.clone(),
                fs::read_to_string(p).expect("read a source file"),
            )
        })
        .collect();
    let tests: Vec<_> = texts
        .iter()
        .flat_map(|(p, t)| test_children(p, t))
        .collect();
    let mut graph = Graph::new();
    for (path, text) in &texts {
        if tests.iter().any(|t| path.starts_with(t)) {
            continue;
        }
        let rel = path.strip_prefix(src).expect("under src");
        let first = rel.components().next().expect("a component");
        let first = first.as_os_str().to_string_lossy();
        if first == "lib.rs" || first == "main.rs" {
            continue;
        }
        let module = first.trim_end_matches(".rs").to_string();
        // NOTE: everything from the first `#[cfg(test)]` on is test code in this
        // workspace's layout (a file's tests come last).
        let code = text.split("#[cfg(test)]").next().unwrap_or("");
        let code: Vec<&str> = code
            .lines()
            .map(str::trim_start)
            .filter(|l| !l.starts_with("//"))
            .collect();
        let code = code.join("\n");
        let edges = graph.entry(module.clone()).or_default();
        for (i, _) in code.match_indices("crate::") {
            if code[..i].ends_with(|c: char| c.is_alphanumeric() || c == '_') {
                continue;
            }
            let after = &code[i + 7..];
            let heads = match after.strip_prefix('{') {
                Some(group) => group_heads(group),
                None => vec![
                    after
                        .chars()
                        .take_while(|c| c.is_alphanumeric() || *c == '_')
                        .collect(),
                ],
            };
            for head in heads {
                let target = match reexports.get(&head) {
                    Some(m) => m.clone(),
                    None if head.starts_with(|c: char| c.is_ascii_lowercase()) => head,
                    None => continue,
                };
                if target != module {
                    edges.insert(target);
                }
            }
        }
    }
    graph
}

/// Whether `to` can be reached from `from` along the edges.
fn reaches(graph: &Graph, from: &str, to: &str) -> bool {
    let mut seen = BTreeSet::new();
    let mut todo = vec![from.to_string()];
    while let Some(m) = todo.pop() {
        for next in graph.get(&m).into_iter().flatten() {
            if next == to {
                return true;
            }
            if seen.insert(next.clone()) {
                todo.push(next.clone());
            }
        }
    }
    false
}

fn cycles(graph: &Graph) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for (a, edges) in graph {
        for b in edges {
            if a < b && reaches(graph, b, a) {
                out.push((a.clone(), b.clone()));
            }
        }
    }
    out
}

fn workspace() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the workspace root")
}

#[test]
fn core_modules_have_no_cycles() {
    let graph = module_graph(&workspace().join("core/src"));
    assert!(graph.contains_key("sim") && graph["sim"].contains("contact"));
    // `crate::{ParamError, ValidRange}` reaches `error` through the root re-export.
    assert!(graph["alignment"].contains("error"));
    assert_eq!(cycles(&graph), vec![], "{graph:#?}");
}

#[test]
fn host_modules_have_no_cycles() {
    let graph = module_graph(&workspace().join("host/src"));
    assert!(graph.contains_key("run") && graph["run"].contains("analysis"));
    // `crate::{HostError, limits}`: both the group's members, one through the re-export.
    assert!(graph["sweep"].contains("error") && graph["sweep"].contains("limits"));
    assert_eq!(cycles(&graph), vec![], "{graph:#?}");
}

/// The reader finds a cycle when there is one (so the two tests above can fail).
#[test]
fn a_cycle_is_found() {
    let mut graph = Graph::new();
    graph.entry("a".into()).or_default().insert("b".into());
    graph.entry("b".into()).or_default().insert("c".into());
    assert!(cycles(&graph).is_empty());
    graph.entry("c".into()).or_default().insert("a".into());
    assert_eq!(
        cycles(&graph),
        vec![("a".into(), "b".into()), ("b".into(), "c".into())]
    );
}
