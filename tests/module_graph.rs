//! The crate's module graph: which top-level module uses which (`crate::<module>` outside
//! comments), checked against the layers of docs/ARCHITECTURE.md: every arrow points to the
//! same or a lower layer, and there is no cycle. `bash scripts/module-graph.sh` prints the graph.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The layers, top first (docs/ARCHITECTURE.md).
const LAYERS: [&[&str]; 6] = [
    &["bridge", "lammps_sys"],
    &["solver"],
    &["coupling", "lubrication", "io", "setup"],
    &["fluid", "psm", "decomposition", "units"],
    &["lattice", "spheres", "params", "timing", "tau_error"],
    &["error", "random", "disjoint", "memory"],
];

fn layer_of(m: &str) -> usize {
    LAYERS.iter().position(|l| l.contains(&m)).unwrap_or_else(|| panic!("module {m} is in no layer of LAYERS"))
}

/// The Rust source of a top-level module: src/<m>.rs or every file under src/<m>/.
fn sources(src: &Path, m: &str) -> Vec<String> {
    let file = src.join(format!("{m}.rs"));
    if file.is_file() {
        return vec![std::fs::read_to_string(file).unwrap()];
    }
    let mut out = Vec::new();
    for e in std::fs::read_dir(src.join(m)).unwrap().flatten() {
        if e.path().extension().is_some_and(|x| x == "rs") {
            out.push(std::fs::read_to_string(e.path()).unwrap());
        }
    }
    out
}

/// `crate::<name>` references outside `//` comments.
fn uses(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for line in text.lines() {
        let code = line.split("//").next().unwrap_or("");
        let mut rest = code;
        while let Some(i) = rest.find("crate::") {
            let name: String = rest[i + 7..].chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
            out.insert(name);
            rest = &rest[i + 7..];
        }
    }
    out
}

pub fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let lib = std::fs::read_to_string(src.join("lib.rs")).unwrap();
    let modules: Vec<String> = lib
        .lines()
        .filter_map(|l| l.trim().strip_prefix("pub mod ").map(|m| m.trim_end_matches(';').to_string()))
        .collect();
    let mut g = BTreeMap::new();
    for m in &modules {
        let mut deps = BTreeSet::new();
        for text in sources(&src, m) {
            deps.extend(uses(&text).into_iter().filter(|d| d != m && modules.contains(d)));
        }
        g.insert(m.clone(), deps);
    }
    g
}

#[test]
fn modules_point_only_down_their_layers_and_have_no_cycle() {
    let g = graph();
    let mut upward = Vec::new();
    for (m, deps) in &g {
        println!("{m} -> {}", deps.iter().cloned().collect::<Vec<_>>().join(" "));
        for d in deps {
            if layer_of(d) < layer_of(m) {
                upward.push(format!("{m} -> {d}"));
            }
        }
    }
    assert!(upward.is_empty(), "arrows up the layers: {upward:?}");
    // a cycle within a layer: depth-first search for a back edge
    fn visit<'a>(
        m: &'a str,
        g: &'a BTreeMap<String, BTreeSet<String>>,
        state: &mut BTreeMap<&'a str, u8>,
        path: &mut Vec<&'a str>,
    ) -> Option<String> {
        match state.get(m) {
            Some(2) => return None,
            Some(1) => return Some(format!("{} -> {m}", path.join(" -> "))),
            _ => {}
        }
        state.insert(m, 1);
        path.push(m);
        for d in &g[m] {
            if let Some(c) = visit(d, g, state, path) {
                return Some(c);
            }
        }
        path.pop();
        state.insert(m, 2);
        None
    }
    let mut state = BTreeMap::new();
    for m in g.keys() {
        if let Some(cycle) = visit(m, &g, &mut state, &mut Vec::new()) {
            panic!("a cycle of modules: {cycle}");
        }
    }
}
