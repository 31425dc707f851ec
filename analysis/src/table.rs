//! Writing CSV tables to standard output or a file.

use std::io::Write;

/// Where a table goes: `--out FILE` or standard output.
pub fn sink(out: Option<&str>) -> Result<Box<dyn Write>, String> {
    match out {
        Some(p) => {
            let f = std::fs::File::create(p).map_err(|e| format!("cannot create {p}: {e}"))?;
            Ok(Box::new(std::io::BufWriter::new(f)))
        }
        None => Ok(Box::new(std::io::BufWriter::new(std::io::stdout().lock()))),
    }
}

/// A small CSV builder: header then rows of displayed values.
pub struct Table {
    pub text: String,
}

impl Table {
    pub fn new(header: &str) -> Table {
        Table { text: format!("{header}\n") }
    }
    pub fn row(&mut self, fields: &[&dyn std::fmt::Display]) {
        let s: Vec<String> = fields.iter().map(|f| f.to_string()).collect();
        self.text += &s.join(",");
        self.text.push('\n');
    }
    pub fn write_to(&self, out: Option<&str>) -> Result<(), String> {
        let mut w = sink(out)?;
        w.write_all(self.text.as_bytes()).and_then(|_| w.flush()).map_err(|e| format!("write error: {e}"))
    }
    pub fn save(&self, path: &std::path::Path) -> Result<(), String> {
        std::fs::write(path, &self.text).map_err(|e| format!("cannot write {}: {e}", path.display()))
    }
}
