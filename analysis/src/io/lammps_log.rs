//! LAMMPS log files: the thermo tables (a header line starting with `Step`, rows of numbers,
//! ended by `Loop time`) and the `RESULT key value ...` lines the project's inputs print.

use std::collections::BTreeMap;

/// One thermo table (one `run`).
#[derive(Clone, Debug, Default)]
pub struct Thermo {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Thermo {
    /// The column `name`, else the one LIGGGHTS 3.8 labels it by: a variable's `v_` dropped and
    /// the rest cut to 8 characters (`v_strain_now` is `strain_n`, `v_sigma` is `sigma`).
    pub fn column(&self, name: &str) -> Option<usize> {
        let bare = name.strip_prefix("v_").unwrap_or(name);
        let short: String = bare.chars().take(8).collect();
        self.columns.iter().position(|c| c == name).or_else(|| self.columns.iter().position(|c| *c == short))
    }
}

#[derive(Clone, Debug, Default)]
pub struct Log {
    pub path: String,
    pub thermo: Vec<Thermo>,
    /// The `RESULT` lines, key -> value.
    pub results: Vec<BTreeMap<String, String>>,
}

impl Log {
    pub fn read(path: &str) -> Result<Log, String> {
        let bytes = std::fs::read(path).map_err(|e| format!("cannot read {path}: {e}"))?;
        Ok(Self::parse(path, &String::from_utf8_lossy(&bytes)))
    }

    pub fn parse(path: &str, text: &str) -> Log {
        let mut log = Log { path: path.into(), ..Default::default() };
        let mut inside = false;
        for line in text.lines() {
            let w: Vec<&str> = line.split_whitespace().collect();
            if w.first() == Some(&"RESULT") {
                let mut m = BTreeMap::new();
                for kv in w[1..].chunks(2) {
                    if let [k, v] = kv {
                        m.insert(k.to_string(), v.to_string());
                    }
                }
                log.results.push(m);
                inside = false;
            } else if w.first() == Some(&"Step") && w.iter().all(|s| s.parse::<f64>().is_err()) {
                log.thermo.push(Thermo { columns: w.iter().map(|s| s.to_string()).collect(), rows: vec![] });
                inside = true;
            } else if w.first() == Some(&"Loop") {
                inside = false;
            } else if inside {
                // Warnings may interleave with the rows: keep only full rows of numbers.
                let t = log.thermo.last_mut().expect("inside a table");
                let v: Option<Vec<f64>> = w.iter().map(|s| s.parse().ok()).collect();
                if let Some(v) = v.filter(|v| v.len() == t.columns.len()) {
                    t.rows.push(v);
                }
            }
        }
        log
    }

    /// A number of the last RESULT line.
    pub fn result(&self, key: &str) -> Option<f64> {
        self.results.last()?.get(key)?.parse().ok()
    }

    /// The last value of thermo column `name` (over all tables).
    pub fn last_thermo(&self, name: &str) -> Option<f64> {
        self.thermo.iter().rev().find_map(|t| Some(t.rows.last()?[t.column(name)?]))
    }

    /// Every row of column pair (a, b), over all tables.
    pub fn thermo_pairs(&self, a: &str, b: &str) -> Vec<(f64, f64)> {
        let mut v = Vec::new();
        for t in &self.thermo {
            if let (Some(i), Some(j)) = (t.column(a), t.column(b)) {
                v.extend(t.rows.iter().map(|r| (r[i], r[j])));
            }
        }
        v
    }
}
