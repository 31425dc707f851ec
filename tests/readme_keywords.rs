//! The README's keyword table is the fix's keyword table (`lbspinner::params::KEYWORDS`): the
//! same keywords in the same order, each with its values' kind, its default, and the marks
//! "model lb only" and "needs `lubrication`" exactly where they apply.

use lbspinner::params::KEYWORDS;

/// The rows of the README's table under `| keyword | values | meaning | default |`.
fn readme_rows() -> Vec<[String; 4]> {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let mut lines = readme.lines().skip_while(|l| !l.starts_with("| keyword | values | meaning | default |")).skip(2);
    let mut rows = Vec::new();
    for line in lines.by_ref().take_while(|l| l.starts_with('|')) {
        let cells: Vec<String> = line.trim_matches('|').split(" | ").map(|c| c.trim().to_string()).collect();
        assert_eq!(cells.len(), 4, "README keyword row with {} cells: {line}", cells.len());
        rows.push([cells[0].clone(), cells[1].clone(), cells[2].clone(), cells[3].clone()]);
    }
    assert!(!rows.is_empty(), "README.md has no keyword table");
    rows
}

#[test]
fn the_readme_table_is_the_keyword_table() {
    let rows = readme_rows();
    let names: Vec<String> = rows.iter().map(|r| r[0].trim_matches('`').to_string()).collect();
    let expected: Vec<&str> = KEYWORDS.iter().map(|k| k.name).collect();
    assert_eq!(names, expected, "README keywords against params::KEYWORDS");
    for (row, k) in rows.iter().zip(KEYWORDS) {
        let [_, values, meaning, default] = row;
        assert_eq!(values, k.kind, "README values of {}", k.name);
        let default_ok =
            default == k.default || [" (", ": "].iter().any(|s| default.starts_with(&format!("{}{s}", k.default)));
        assert!(default_ok, "README default of {}: '{default}', params.rs: '{}'", k.name, k.default);
        assert_eq!(meaning.contains("model lb only"), k.lb_only, "README: is {} for model lb only?", k.name);
        let needs = meaning.contains("needs `lubrication`");
        assert_eq!(needs, k.needs == Some("lubrication"), "README: does {} need lubrication?", k.name);
    }
}
