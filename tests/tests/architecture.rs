//! The crates' top-level modules depend on each other in one direction: no module reaches,
//! through `crate::` paths, a module that reaches it back (docs/architecture.md, "Layers
//! inside core" and "Folders inside host").
//!
//! The graph is read from the sources: every `crate::name` outside comments and outside
//! `#[cfg(test)]` code is an edge from the file's top-level module to `name`. Tests may
//! reach anywhere, so they are left out.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::Path;

type Graph = BTreeMap<String, BTreeSet<String>>;

/// The `crate::` edges of the top-level modules under `src`.
fn module_graph(src: &Path) -> Graph {
    let mut graph = Graph::new();
    let mut stack = vec![src.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in fs::read_dir(&dir).expect("read the source tree") {
            let path = entry.expect("a directory entry").path();
            if path.is_dir() {
                stack.push(path);
                continue;
            }
            if path.extension().is_none_or(|e| e != "rs") {
                continue;
            }
            let rel = path.strip_prefix(src).expect("under src");
            let first = rel.components().next().expect("a component");
            let first = first.as_os_str().to_string_lossy();
            if first == "lib.rs" || first == "main.rs" {
                continue;
            }
            let module = first.trim_end_matches(".rs").to_string();
            let text = fs::read_to_string(&path).expect("read a source file");
            // NOTE: everything from the first `#[cfg(test)]` on is test code in this
            // workspace's layout (a file's tests come last).
            let code = text.split("#[cfg(test)]").next().unwrap_or("");
            let edges = graph.entry(module.clone()).or_default();
            for line in code.lines() {
                let line = line.trim_start();
                if line.starts_with("//") {
                    continue;
                }
                for (i, _) in line.match_indices("crate::") {
                    if line[..i].ends_with(|c: char| c.is_alphanumeric() || c == '_') {
                        continue;
                    }
                    let target: String = line[i + 7..]
                        .chars()
                        .take_while(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || *c == '_')
                        .collect();
                    if !target.is_empty() && target != module {
                        edges.insert(target);
                    }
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
    assert_eq!(cycles(&graph), vec![], "{graph:#?}");
}

#[test]
fn host_modules_have_no_cycles() {
    let graph = module_graph(&workspace().join("host/src"));
    assert!(graph.contains_key("run") && graph["run"].contains("analysis"));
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
