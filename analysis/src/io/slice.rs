//! The fix's fluid slices (`slice.<step>.csv`): a `#` comment line
//! (`# fix lb/spinner fluid slice: step S time T nodes NX NY dx DX`), a header naming the columns
//! (`x,y,z,ux,uy,uz,speed,vorticity_z,solid_fraction`), one line per node, x fastest.

use std::io::Read;

#[derive(Clone, Debug)]
pub struct Slice {
    pub step: Option<i64>,
    pub nx: usize,
    pub ny: usize,
    pub dx: f64,
    /// Position (x, y) of node (0, 0).
    pub origin: [f64; 2],
    /// In-plane velocity per node, index x + nx * y.
    pub u: Vec<[f64; 2]>,
    pub solid_fraction: Vec<f64>,
}

/// Read a slice file (plain or .gz).
pub fn read_slice(path: &str) -> Result<Slice, String> {
    let mut text = String::new();
    super::open_text(path, None)?.read_to_string(&mut text).map_err(|e| format!("{path}: read error: {e}"))?;
    parse_slice(path, &text)
}

fn number(path: &str, line: u64, name: &str, s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(format!("{path} line {line}: bad {name} '{}'", s.chars().take(40).collect::<String>())),
    }
}

/// Parse the text of a slice file; `path` names it in messages.
pub fn parse_slice(path: &str, text: &str) -> Result<Slice, String> {
    let mut step = None;
    let mut nodes: Option<(usize, usize)> = None;
    for l in text.lines().take_while(|l| l.starts_with('#')) {
        let w: Vec<&str> = l.split_whitespace().collect();
        for (k, key) in w.iter().enumerate() {
            match *key {
                "step" => step = w.get(k + 1).and_then(|s| s.parse().ok()),
                "nodes" => {
                    nodes = match (w.get(k + 1).and_then(|s| s.parse().ok()), w.get(k + 2).and_then(|s| s.parse().ok()))
                    {
                        (Some(a), Some(b)) => Some((a, b)),
                        _ => None,
                    }
                }
                _ => {}
            }
        }
    }
    let mut rdr =
        csv::ReaderBuilder::new().comment(Some(b'#')).trim(csv::Trim::All).flexible(true).from_reader(text.as_bytes());
    let header = rdr.headers().map_err(|e| csv_err(path, &e))?.clone();
    let header_line = text.lines().take_while(|l| l.starts_with('#')).count() as u64 + 1;
    let col = |name: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| {
            format!("{path} line {header_line}: no '{name}' column in the header (x,y,ux,uy,solid_fraction needed)")
        })
    };
    let (cx, cy, cux, cuy, cs) = (col("x")?, col("y")?, col("ux")?, col("uy")?, col("solid_fraction")?);
    let mut xy = Vec::new();
    let mut last_line = header_line;
    let mut u = Vec::new();
    let mut solid = Vec::new();
    for rec in rdr.records() {
        let rec = rec.map_err(|e| csv_err(path, &e))?;
        let line = rec.position().map_or(0, |p| p.line());
        last_line = line;
        if rec.len() != header.len() {
            return Err(format!("{path} line {line}: expected {} fields, found {}", header.len(), rec.len()));
        }
        let get = |c: usize, name: &str| number(path, line, name, &rec[c]);
        xy.push([get(cx, "x")?, get(cy, "y")?]);
        u.push([get(cux, "ux")?, get(cuy, "uy")?]);
        solid.push(get(cs, "solid_fraction")?);
    }
    if xy.is_empty() {
        return Err(format!("{path} line {}: no data lines after the header", header_line + 1));
    }
    // Lattice size: from the comment, else from the first row (x fastest).
    let (nx, ny) = match nodes {
        Some(n) => n,
        None => {
            let nx = xy.iter().take_while(|p| p[1] == xy[0][1]).count();
            (nx, xy.len() / nx)
        }
    };
    if nx == 0 || ny == 0 || nx * ny != xy.len() {
        return Err(format!(
            "{path} line {last_line}: the {} data lines do not make the {nx} x {ny} lattice (truncated file?)",
            xy.len()
        ));
    }
    let dx = if nx > 1 {
        xy[1][0] - xy[0][0]
    } else if ny > 1 {
        xy[nx][1] - xy[0][1]
    } else {
        1.0
    };
    if dx.is_nan() || dx <= 0.0 {
        return Err(format!("{path} line {}: node spacing {dx} is not positive (x must run fastest)", header_line + 2));
    }
    for (i, p) in xy.iter().enumerate() {
        let (ix, iy) = (i % nx, i / nx);
        let expect = [xy[0][0] + ix as f64 * dx, xy[0][1] + iy as f64 * dx];
        if (p[0] - expect[0]).abs() > 1e-3 * dx || (p[1] - expect[1]).abs() > 1e-3 * dx {
            return Err(format!(
                "{path} line {}: node at ({}, {}) is not node ({ix}, {iy}) of a regular {nx} x {ny} lattice (x fastest)",
                header_line + 1 + i as u64,
                p[0],
                p[1]
            ));
        }
    }
    Ok(Slice { step, nx, ny, dx, origin: xy[0], u, solid_fraction: solid })
}

pub(crate) fn csv_err(path: &str, e: &csv::Error) -> String {
    match e.position() {
        Some(p) => format!("{path} line {}: {e}", p.line()),
        None => format!("{path}: {e}"),
    }
}
