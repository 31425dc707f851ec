//! `run_info.txt`: one `key value` pair per line.

use std::collections::BTreeMap;

#[derive(Clone, Debug, Default)]
pub struct RunInfo {
    pub values: BTreeMap<String, String>,
}

impl RunInfo {
    pub fn read(path: &str) -> Result<RunInfo, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {path}: {e}"))?;
        let mut values = BTreeMap::new();
        for (i, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let mut it = line.splitn(2, char::is_whitespace);
            let key = it.next().unwrap_or_default();
            let value = it.next().map(str::trim).unwrap_or_default();
            if value.is_empty() {
                return Err(format!("{path} line {}: expected 'key value', found '{line}'", i + 1));
            }
            values.insert(key.to_string(), value.to_string());
        }
        Ok(RunInfo { values })
    }

    /// The run_info.txt in the directory holding `file`, if there is one.
    pub fn beside(file: &str) -> Result<Option<RunInfo>, String> {
        let dir = std::path::Path::new(file).parent().unwrap_or(std::path::Path::new("."));
        let p = dir.join("run_info.txt");
        if p.is_file() {
            Self::read(&p.to_string_lossy()).map(Some)
        } else {
            Ok(None)
        }
    }

    pub fn get_f64(&self, key: &str) -> Option<f64> {
        self.values.get(key).and_then(|v| v.parse().ok())
    }

    /// omega * dt: multiplies a step count to give omega t.
    pub fn omega_dt(&self) -> Option<f64> {
        Some(self.get_f64("omega")? * self.get_f64("dt")?)
    }
}

/// How a dump step is shown as time: omega t when run_info.txt gives omega and dt, else steps.
#[derive(Clone, Copy, Debug)]
pub struct TimeAxis {
    pub omega_dt: Option<f64>,
    /// The spin rate, when run_info.txt gives it (rates are then shown over omega).
    pub omega: Option<f64>,
}

impl TimeAxis {
    pub fn from_info(info: Option<&RunInfo>) -> TimeAxis {
        TimeAxis { omega_dt: info.and_then(|i| i.omega_dt()), omega: info.and_then(|i| i.get_f64("omega")) }
    }
    pub fn time(&self, step: i64) -> f64 {
        self.omega_dt.map_or(step as f64, |w| w * step as f64)
    }
    pub fn label(&self) -> &'static str {
        if self.omega_dt.is_some() {
            "omega t"
        } else {
            "step"
        }
    }
}
