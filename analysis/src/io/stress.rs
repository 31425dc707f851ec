//! Rheology curves `stress.csv`: header `direction,strain,sigma_xy`, direction `+x` or `-x`.

use super::slice::csv_err;

#[derive(Clone, Debug, PartialEq)]
pub struct StressPoint {
    pub direction: String,
    pub strain: f64,
    pub sigma_xy: f64,
}

pub fn read_stress(path: &str) -> Result<Vec<StressPoint>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {path}: {e}"))?;
    parse_stress(path, &text)
}

pub fn parse_stress(path: &str, text: &str) -> Result<Vec<StressPoint>, String> {
    let mut rdr =
        csv::ReaderBuilder::new().comment(Some(b'#')).trim(csv::Trim::All).flexible(true).from_reader(text.as_bytes());
    let header = rdr.headers().map_err(|e| csv_err(path, &e))?.clone();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| format!("{path} line 1: no '{name}' column (header must be direction,strain,sigma_xy)"))
    };
    let (cd, cs, cx) = (col("direction")?, col("strain")?, col("sigma_xy")?);
    let mut out = Vec::new();
    for rec in rdr.records() {
        let rec = rec.map_err(|e| csv_err(path, &e))?;
        let line = rec.position().map_or(0, |p| p.line());
        if rec.len() != header.len() {
            return Err(format!("{path} line {line}: expected {} fields, found {}", header.len(), rec.len()));
        }
        let num = |c: usize, name: &str| -> Result<f64, String> {
            rec[c]
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("{path} line {line}: bad {name} '{}'", &rec[c]))
        };
        let direction = rec[cd].to_string();
        if direction != "+x" && direction != "-x" {
            return Err(format!("{path} line {line}: direction '{direction}' is not +x or -x"));
        }
        out.push(StressPoint { direction, strain: num(cs, "strain")?, sigma_xy: num(cx, "sigma_xy")? });
    }
    if out.is_empty() {
        return Err(format!("{path} line 2: no data lines after the header"));
    }
    Ok(out)
}
