//! Single-frame LAMMPS dumps read as tables: `dump local` contact files (rheology.in's
//! `bonds.<direction>.dump`, `ITEM: ENTRIES` columns) and `write_dump custom` particle files
//! (`ITEM: ATOMS`), whose box may be tilted (`ITEM: BOX BOUNDS xy xz yz ...`, the sheared box).
//! Every error names the file and the line.

/// The periodic box in the x-y plane, tilted by `xy` (x of the top edge minus x of the bottom).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TiltedBox {
    pub lo: [f64; 2],
    pub len: [f64; 2],
    pub xy: f64,
}

impl TiltedBox {
    /// Minimum-image displacement from a to b (images shifted by (xy, Ly) and (Lx, 0)).
    pub fn delta(&self, a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
        let mut d = [b[0] - a[0], b[1] - a[1]];
        let ny = (d[1] / self.len[1]).round();
        d[0] -= ny * self.xy;
        d[1] -= ny * self.len[1];
        d[0] -= self.len[0] * (d[0] / self.len[0]).round();
        d
    }
    /// The four corners, counter-clockwise from (xlo, ylo).
    pub fn corners(&self) -> [[f64; 2]; 4] {
        let [x0, y0] = self.lo;
        let [lx, ly] = self.len;
        [[x0, y0], [x0 + lx, y0], [x0 + lx + self.xy, y0 + ly], [x0 + self.xy, y0 + ly]]
    }
}

/// One frame of a dump as a table of numbers.
#[derive(Clone, Debug)]
pub struct TableFrame {
    pub step: i64,
    pub bx: TiltedBox,
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
    /// File line of the first row (rows follow one per line).
    pub first_line: usize,
}

impl TableFrame {
    /// Index of the first of `names` the header has.
    pub fn column(&self, path: &str, names: &[&str]) -> Result<usize, String> {
        names.iter().find_map(|n| self.columns.iter().position(|c| c == n)).ok_or_else(|| {
            format!(
                "{path} line {}: no {} column in the header ({})",
                self.first_line - 1,
                names.iter().map(|n| format!("'{n}'")).collect::<Vec<_>>().join(" or "),
                self.columns.join(" ")
            )
        })
    }
}

/// The last frame of a dump whose column header is `ITEM: <item> ...` (ATOMS or ENTRIES).
pub fn read_last_frame(path: &str, item: &str) -> Result<TableFrame, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read {path}: {e}"))?;
    parse_last_frame(path, &String::from_utf8_lossy(&bytes), item)
}

pub fn parse_last_frame(path: &str, text: &str, item: &str) -> Result<TableFrame, String> {
    let lines: Vec<&str> = text.lines().collect();
    let mut k = 0;
    let mut last = None;
    let err = |line: usize, msg: String| format!("{path} line {line}: {msg}");
    let get = |k: usize, what: &str| -> Result<&str, String> {
        lines.get(k).map(|l| l.trim()).ok_or_else(|| err(k + 1, format!("unexpected end of file, expected {what}")))
    };
    while k < lines.len() {
        if lines[k].trim().is_empty() {
            k += 1;
            continue;
        }
        if get(k, "'ITEM: TIMESTEP'")? != "ITEM: TIMESTEP" {
            return Err(err(k + 1, format!("expected 'ITEM: TIMESTEP', found '{}'", clip(lines[k]))));
        }
        let step: i64 = get(k + 1, "the timestep")?.parse().map_err(|_| err(k + 2, "bad timestep".into()))?;
        let count_item = get(k + 2, "'ITEM: NUMBER OF ...'")?;
        if !count_item.starts_with("ITEM: NUMBER OF") {
            return Err(err(k + 3, format!("expected 'ITEM: NUMBER OF ATOMS/ENTRIES', found '{}'", clip(count_item))));
        }
        let n: usize = get(k + 3, "the number of rows")?
            .parse()
            .map_err(|_| err(k + 4, format!("bad number of rows '{}'", clip(lines[k + 3]))))?;
        let bounds = get(k + 4, "'ITEM: BOX BOUNDS'")?;
        let Some(bw) = bounds.strip_prefix("ITEM: BOX BOUNDS") else {
            return Err(err(k + 5, format!("expected 'ITEM: BOX BOUNDS', found '{}'", clip(bounds))));
        };
        let tilted = bw.split_whitespace().any(|w| w == "xy");
        let mut b = [[0.0f64; 3]; 3];
        for (d, row) in b.iter_mut().enumerate() {
            let l = get(k + 5 + d, "box bounds")?;
            let w: Vec<f64> = l
                .split_whitespace()
                .map(|s| s.parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| err(k + 6 + d, format!("bad box bounds '{}'", clip(l))))?;
            let want = if tilted { 3 } else { 2 };
            if w.len() != want || w.iter().any(|v| !v.is_finite()) {
                return Err(err(k + 6 + d, format!("expected {want} numbers for the box, found '{}'", clip(l))));
            }
            row[..want].copy_from_slice(&w);
        }
        // LAMMPS writes the bounding box of a tilted cell: undo it (xz, yz enter x and y).
        let (xy, xz, yz) = (b[0][2], b[1][2], b[2][2]);
        let xlo = b[0][0] - 0f64.min(xy).min(xz).min(xy + xz);
        let xhi = b[0][1] - 0f64.max(xy).max(xz).max(xy + xz);
        let ylo = b[1][0] - 0f64.min(yz);
        let yhi = b[1][1] - 0f64.max(yz);
        if xhi <= xlo || yhi <= ylo {
            return Err(err(k + 6, "box bounds are not lo < hi".into()));
        }
        let bx = TiltedBox { lo: [xlo, ylo], len: [xhi - xlo, yhi - ylo], xy };
        let header = get(k + 8, &format!("'ITEM: {item}'"))?;
        let Some(cols) = header.strip_prefix(&format!("ITEM: {item}")) else {
            return Err(err(k + 9, format!("expected 'ITEM: {item} ...', found '{}'", clip(header))));
        };
        let columns: Vec<String> = cols.split_whitespace().map(String::from).collect();
        if columns.is_empty() {
            return Err(err(k + 9, format!("'ITEM: {item}' names no columns")));
        }
        let first = k + 10;
        let mut rows = Vec::with_capacity(n.min(1 << 22));
        for r in 0..n {
            let line = first + r;
            let l = get(line - 1, "a data line")?;
            let v: Vec<f64> = l
                .split_whitespace()
                .map(|s| s.parse::<f64>().ok().filter(|v| v.is_finite()))
                .collect::<Option<_>>()
                .ok_or_else(|| err(line, format!("bad number in '{}'", clip(l))))?;
            if v.len() != columns.len() {
                return Err(err(
                    line,
                    format!("expected {} columns ({}), found {}", columns.len(), cols.trim(), v.len()),
                ));
            }
            rows.push(v);
        }
        last = Some(TableFrame { step, bx, columns, rows, first_line: first });
        k = first - 1 + n;
    }
    last.ok_or_else(|| format!("{path} line 1: no frames (empty file)"))
}

/// A contact of rheology.in's `dump local`: ids, centre distance, radial force (> 0 compression).
#[derive(Clone, Debug, PartialEq)]
pub struct Contact {
    pub id1: i64,
    pub id2: i64,
    pub distance: f64,
    pub force: f64,
    /// File line, for messages.
    pub line: usize,
}

/// Contacts of the last frame of a `dump local` file with columns
/// `c_bids[1] c_bids[2] c_bpair[1] c_bpair[2] ...` (id1 id2 distance force).
pub fn read_contacts(path: &str) -> Result<(i64, Vec<Contact>), String> {
    let f = read_last_frame(path, "ENTRIES")?;
    let c1 = f.column(path, &["c_bids[1]", "patom1"])?;
    let c2 = f.column(path, &["c_bids[2]", "patom2"])?;
    let cd = f.column(path, &["c_bpair[1]", "dist"])?;
    let cf = f.column(path, &["c_bpair[2]", "force"])?;
    let mut v = Vec::with_capacity(f.rows.len());
    for (r, row) in f.rows.iter().enumerate() {
        let line = f.first_line + r;
        // dump local prints compute values with %g (6 digits): ids from 1e6 on are rounded.
        for &id in &[row[c1], row[c2]] {
            if id != id.round() || !(1.0..1e6).contains(&id) {
                return Err(format!(
                    "{path} line {line}: atom id '{id}' is not an exact id from 1 to 999999 (dump local writes %g; for more atoms add 'dump_modify ... format float %.10g')"
                ));
            }
        }
        v.push(Contact { id1: row[c1] as i64, id2: row[c2] as i64, distance: row[cd], force: row[cf], line });
    }
    Ok((f.step, v))
}

/// Spheres of a single-frame particle dump (id, x y or xu yu, radius or diameter).
#[derive(Clone, Debug)]
pub struct Particles {
    pub step: i64,
    pub bx: TiltedBox,
    pub pos: std::collections::HashMap<i64, ([f64; 2], f64)>,
}

pub fn read_particles(path: &str) -> Result<Particles, String> {
    let f = read_last_frame(path, "ATOMS")?;
    let ci = f.column(path, &["id"])?;
    let cx = f.column(path, &["x", "xu"])?;
    let cy = f.column(path, &["y", "yu"])?;
    let (cr, scale) = match f.column(path, &["radius"]) {
        Ok(c) => (c, 1.0),
        Err(e) => (f.column(path, &["diameter"]).map_err(|_| e)?, 0.5),
    };
    let mut pos = std::collections::HashMap::new();
    for (r, row) in f.rows.iter().enumerate() {
        let id = row[ci].round() as i64;
        if pos.insert(id, ([row[cx], row[cy]], row[cr] * scale)).is_some() {
            return Err(format!("{path} line {}: atom id {id} appears twice", f.first_line + r));
        }
    }
    Ok(Particles { step: f.step, bx: f.bx, pos })
}

fn clip(s: &str) -> String {
    s.chars().take(60).collect()
}
