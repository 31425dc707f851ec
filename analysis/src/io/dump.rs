//! LAMMPS text dumps (`dump custom`), read one frame at a time.
//!
//! Columns are found by name from the `ITEM: ATOMS` header: `id`, positions `xu yu` (unwrapped,
//! preferred), `x y`, or the scaled `xsu ysu` / `xs ys`, `radius` (or `diameter`), and optionally `vx vy`. The box comes from
//! `ITEM: BOX BOUNDS` (orthogonal; x and y periodic). Atoms are sorted by id in each frame.

use crate::geometry::PeriodicBox;
use std::io::BufRead;

/// One dump frame, projected on the x-y plane.
#[derive(Clone, Debug)]
pub struct Frame {
    pub step: i64,
    pub bx: PeriodicBox,
    pub id: Vec<i64>,
    /// Positions: unwrapped (`xu yu`) when the dump has them, else as written (`x y`).
    pub pos: Vec<[f64; 2]>,
    pub unwrapped: bool,
    pub radius: Vec<f64>,
    /// Velocities `vx vy` when the dump has them.
    pub vel: Option<Vec<[f64; 2]>>,
}

impl Frame {
    pub fn len(&self) -> usize {
        self.pos.len()
    }
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }
    /// Mean diameter (1 when the frame is empty).
    pub fn mean_diameter(&self) -> f64 {
        if self.radius.is_empty() {
            1.0
        } else {
            2.0 * self.radius.iter().sum::<f64>() / self.radius.len() as f64
        }
    }
}

/// Column indices found in an `ITEM: ATOMS` header.
#[derive(Clone, Debug, PartialEq)]
struct Columns {
    n: usize,
    id: usize,
    x: usize,
    y: usize,
    unwrapped: bool,
    scaled: bool,
    radius: usize,
    radius_is_diameter: bool,
    vel: Option<(usize, usize)>,
}

impl Columns {
    fn from_header(names: &[&str]) -> Result<Columns, String> {
        let find = |name: &str| names.iter().position(|c| *c == name);
        let id = find("id").ok_or("no 'id' column in ITEM: ATOMS")?;
        // Unwrapped before wrapped, unscaled before scaled (xs = (x - lo) / L).
        let pairs = [
            ("xu", "yu", true, false),
            ("x", "y", false, false),
            ("xsu", "ysu", true, true),
            ("xs", "ys", false, true),
        ];
        let Some((x, y, unwrapped, scaled)) = pairs.iter().find_map(|&(a, b, u, sc)| Some((find(a)?, find(b)?, u, sc)))
        else {
            return Err("no position columns (xu yu, x y, xsu ysu or xs ys) in ITEM: ATOMS".into());
        };
        let (radius, radius_is_diameter) = match (find("radius"), find("diameter")) {
            (Some(r), _) => (r, false),
            (None, Some(d)) => (d, true),
            _ => return Err("no 'radius' or 'diameter' column in ITEM: ATOMS".into()),
        };
        let vel = match (find("vx"), find("vy")) {
            (Some(a), Some(b)) => Some((a, b)),
            _ => None,
        };
        Ok(Columns { n: names.len(), id, x, y, unwrapped, scaled, radius, radius_is_diameter, vel })
    }
}

/// Streaming reader over the frames of one dump file.
pub struct DumpReader {
    path: String,
    input: Box<dyn BufRead>,
    line_no: usize,
    buf: String,
    /// Next line already read (a lookahead after the atoms of a frame).
    done: bool,
    /// Whether the last line read ended with a line break.
    ended: bool,
    /// Take a last frame the file ends within (a dump still being written) as the end of the
    /// dump instead of an error; its first line and the error are kept in `partial_tail`.
    pub tolerate_partial_tail: bool,
    pub partial_tail: Option<(usize, String)>,
}

impl DumpReader {
    /// Open a dump (gzip when the name ends in .gz). A run directory stands for its
    /// particles.dump[.gz].
    pub fn open(path: &str) -> Result<DumpReader, String> {
        Self::open_with_progress(path, None)
    }

    /// The dump file `path` names: itself, or the particles.dump[.gz] of a run directory.
    pub fn resolve(path: &str) -> Result<String, String> {
        let p = std::path::Path::new(path);
        if !p.is_dir() {
            return Ok(path.to_string());
        }
        ["particles.dump", "particles.dump.gz"]
            .iter()
            .map(|n| p.join(n))
            .find(|f| f.is_file())
            .map(|f| f.to_string_lossy().into_owned())
            .ok_or_else(|| format!("{path} is a directory without particles.dump[.gz]: pass the dump file"))
    }

    /// Open a dump; `bar` is advanced by the bytes read from disk.
    pub fn open_with_progress(path: &str, bar: Option<indicatif::ProgressBar>) -> Result<DumpReader, String> {
        let path = Self::resolve(path)?;
        let input = super::open_text(&path, bar)?;
        Ok(Self::from_reader(&path, input))
    }

    /// Read from any buffered source; `path` is used in messages.
    pub fn from_reader(path: &str, input: Box<dyn BufRead>) -> DumpReader {
        DumpReader {
            path: path.to_string(),
            input,
            line_no: 0,
            buf: String::new(),
            done: false,
            ended: true,
            tolerate_partial_tail: false,
            partial_tail: None,
        }
    }

    fn err(&self, msg: impl std::fmt::Display) -> String {
        format!("{} line {}: {}", self.path, self.line_no, msg)
    }

    /// The next line without its end, or None at end of file.
    fn next_line(&mut self) -> Result<Option<&str>, String> {
        self.buf.clear();
        let n = self
            .input
            .read_line(&mut self.buf)
            .map_err(|e| format!("{} line {}: read error: {}", self.path, self.line_no + 1, e))?;
        if n == 0 {
            return Ok(None);
        }
        self.ended = self.buf.ends_with('\n');
        self.line_no += 1;
        Ok(Some(self.buf.trim_end_matches(['\n', '\r'])))
    }

    fn expect_line(&mut self, what: &str) -> Result<String, String> {
        match self.next_line()? {
            Some(l) => Ok(l.to_string()),
            None => {
                self.line_no += 1;
                Err(self.err(format!("unexpected end of file, expected {what}")))
            }
        }
    }

    fn expect_item(&mut self, item: &str) -> Result<String, String> {
        let line = self.expect_line(&format!("'ITEM: {item}'"))?;
        let rest = line.trim().strip_prefix("ITEM:").map(str::trim);
        match rest {
            Some(r) if r.starts_with(item) => Ok(r[item.len()..].trim().to_string()),
            _ => Err(self.err(format!("expected 'ITEM: {item}', found '{}'", clip(&line)))),
        }
    }

    fn parse<T: std::str::FromStr>(&self, s: &str, what: &str) -> Result<T, String> {
        s.parse::<T>().map_err(|_| self.err(format!("bad {what} '{}'", clip(s))))
    }

    /// Read the next frame; Ok(None) at a clean end of file.
    pub fn next_frame(&mut self) -> Result<Option<Frame>, String> {
        if self.done {
            return Ok(None);
        }
        // ITEM: TIMESTEP (skip blank lines between frames)
        let first = loop {
            match self.next_line()? {
                None => {
                    self.done = true;
                    return Ok(None);
                }
                Some(l) if l.trim().is_empty() => continue,
                Some(l) => break l.trim().to_string(),
            }
        };
        if first != "ITEM: TIMESTEP" {
            self.done = true;
            return Err(self.err(format!("expected 'ITEM: TIMESTEP', found '{}'", clip(&first))));
        }
        let start = self.line_no;
        let mut result = self.frame_body();
        // a frame whose last line has no line break is cut off where the file ends
        if result.is_ok() && !self.ended {
            result = Err(self.err("the file ends inside this line (no line break): a frame still being written?"));
        }
        if let Err(e) = result {
            self.done = true;
            // the file ends within this frame: the end of a dump still being written
            if self.tolerate_partial_tail && (!self.ended || self.next_line().ok().flatten().is_none()) {
                self.partial_tail = Some((start, e));
                return Ok(None);
            }
            return Err(e);
        }
        result.map(Some)
    }

    fn frame_body(&mut self) -> Result<Frame, String> {
        let line = self.expect_line("the timestep")?;
        let step: i64 = self.parse(line.trim(), "timestep")?;
        self.expect_item("NUMBER OF ATOMS")?;
        let line = self.expect_line("the number of atoms")?;
        let n: usize = self.parse(line.trim(), "number of atoms")?;
        let bounds = self.expect_item("BOX BOUNDS")?;
        if bounds.split_whitespace().any(|w| w == "xy" || w == "xz" || w == "yz") {
            return Err(self.err("triclinic boxes are not supported (orthogonal box expected)"));
        }
        let mut lo = [0.0f64; 3];
        let mut hi = [0.0f64; 3];
        for d in 0..3 {
            let line = self.expect_line("box bounds 'lo hi'")?;
            let w: Vec<&str> = line.split_whitespace().collect();
            if w.len() != 2 {
                return Err(self.err(format!("expected 2 numbers 'lo hi' for the box, found '{}'", clip(&line))));
            }
            lo[d] = self.parse(w[0], "box bound")?;
            hi[d] = self.parse(w[1], "box bound")?;
            if hi[d].partial_cmp(&lo[d]) != Some(std::cmp::Ordering::Greater)
                || !lo[d].is_finite()
                || !hi[d].is_finite()
            {
                return Err(self.err(format!("box bounds '{}' are not lo < hi", clip(&line))));
            }
        }
        let header = self.expect_item("ATOMS")?;
        let names: Vec<&str> = header.split_whitespace().collect();
        let cols = Columns::from_header(&names).map_err(|e| self.err(e))?;
        let bx = PeriodicBox::new([lo[0], lo[1]], [hi[0] - lo[0], hi[1] - lo[1]]);
        let mut rows: Vec<(i64, [f64; 2], f64, [f64; 2])> = Vec::with_capacity(n.min(1 << 24));
        for _ in 0..n {
            let line = self.expect_line("an atom line")?;
            let mut fields = [""; 64];
            let mut count = 0;
            for w in line.split_whitespace() {
                if count < fields.len() {
                    fields[count] = w;
                }
                count += 1;
            }
            if count != cols.n || count > fields.len() {
                return Err(self.err(format!("expected {} columns ({}), found {}", cols.n, header, count)));
            }
            let id: i64 = self.parse(fields[cols.id], "id")?;
            let mut x: f64 = self.parse(fields[cols.x], "x")?;
            let mut y: f64 = self.parse(fields[cols.y], "y")?;
            if cols.scaled {
                x = bx.lo[0] + x * bx.len[0];
                y = bx.lo[1] + y * bx.len[1];
            }
            let mut r: f64 = self.parse(fields[cols.radius], "radius")?;
            if cols.radius_is_diameter {
                r *= 0.5;
            }
            if !x.is_finite() || !y.is_finite() || !r.is_finite() || r < 0.0 {
                return Err(self.err("non-finite position or negative radius"));
            }
            let v = match cols.vel {
                Some((a, b)) => [self.parse(fields[a], "vx")?, self.parse(fields[b], "vy")?],
                None => [0.0, 0.0],
            };
            // the columns read above have their own messages; every other must be a number too
            for (k, w) in fields[..count].iter().enumerate() {
                if w.parse::<f64>().is_err() {
                    return Err(self.err(format!("bad number '{}' in column '{}'", clip(w), names[k])));
                }
            }
            rows.push((id, [x, y], r, v));
        }
        rows.sort_by_key(|r| r.0);
        if let Some(w) = rows.windows(2).find(|w| w[0].0 == w[1].0) {
            return Err(self.err(format!("atom id {} appears twice in the frame of step {step}", w[0].0)));
        }
        Ok(Frame {
            step,
            bx,
            id: rows.iter().map(|r| r.0).collect(),
            pos: rows.iter().map(|r| r.1).collect(),
            unwrapped: cols.unwrapped,
            radius: rows.iter().map(|r| r.2).collect(),
            vel: cols.vel.map(|_| rows.iter().map(|r| r.3).collect()),
        })
    }
}

impl Iterator for DumpReader {
    type Item = Result<Frame, String>;
    fn next(&mut self) -> Option<Self::Item> {
        self.next_frame().transpose()
    }
}

/// Read every frame of a dump.
pub fn read_all(path: &str) -> Result<Vec<Frame>, String> {
    DumpReader::open(path)?.collect()
}

/// Read the frame with timestep `step` (the last frame when None).
pub fn read_step(path: &str, step: Option<i64>) -> Result<Frame, String> {
    let mut last = None;
    let mut reader = DumpReader::open(path)?;
    reader.tolerate_partial_tail = true;
    while let Some(f) = reader.next_frame()? {
        if Some(f.step) == step {
            return Ok(f);
        }
        last = Some(f);
    }
    if let Some((line, e)) = reader.partial_tail {
        if last.is_none() {
            return Err(e);
        }
        eprintln!(
            "WARNING: {}: the last frame (from line {line}) is incomplete, a dump still being written: skipped",
            reader.path
        );
    }
    match (step, last) {
        (None, Some(f)) => Ok(f),
        (None, None) => Err(format!("{path} line 1: no frames in the dump (empty file)")),
        (Some(s), _) => Err(format!("{path}: no frame with step {s}")),
    }
}

/// Write a frame as a LAMMPS text dump (for test fixtures and converted data).
pub fn write_frame(w: &mut impl std::io::Write, f: &Frame) -> std::io::Result<()> {
    writeln!(w, "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}", f.step, f.len())?;
    writeln!(w, "ITEM: BOX BOUNDS pp pp ff")?;
    for d in 0..2 {
        writeln!(w, "{} {}", f.bx.lo[d], f.bx.lo[d] + f.bx.len[d])?;
    }
    writeln!(w, "-0.5 0.5")?;
    writeln!(w, "ITEM: ATOMS id type x y z xu yu vx vy omegaz radius")?;
    for i in 0..f.len() {
        let p = f.pos[i];
        let wp = f.bx.wrap(p);
        let v = f.vel.as_ref().map_or([0.0, 0.0], |v| v[i]);
        writeln!(w, "{} 1 {} {} 0 {} {} {} {} 0 {}", f.id[i], wp[0], wp[1], p[0], p[1], v[0], v[1], f.radius[i])?;
    }
    Ok(())
}

fn clip(s: &str) -> String {
    let head: String = s.chars().take(60).flat_map(char::escape_debug).collect();
    if s.chars().count() > 60 {
        format!("{head}...")
    } else {
        head
    }
}

/// A dump reader with a progress bar on standard error (bytes of the file; shown for files over
/// 20 MB when standard error is a terminal). Call `finish_and_clear` on the bar at the end.
pub fn open_with_bar(path: &str) -> Result<(DumpReader, indicatif::ProgressBar), String> {
    let size = std::fs::metadata(path).map_err(|e| format!("cannot open {path}: {e}"))?.len();
    let bar = if size > 20_000_000 {
        let b = indicatif::ProgressBar::new(size);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} [{elapsed_precise}] {wide_bar} {bytes}/{total_bytes} {msg}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    Ok((DumpReader::open_with_progress(path, Some(bar.clone()))?, bar))
}

/// Call `f` on every frame of the dump (every `every`-th frame), with a progress bar.
pub fn for_each_frame(
    path: &str,
    every: usize,
    mut f: impl FnMut(Frame) -> Result<(), String>,
) -> Result<usize, String> {
    let path = &DumpReader::resolve(path)?;
    let (mut reader, bar) = open_with_bar(path)?;
    reader.tolerate_partial_tail = true;
    let mut count = 0;
    for k in 0.. {
        let Some(fr) = reader.next_frame().inspect_err(|_| bar.finish_and_clear())? else { break };
        if k % every.max(1) != 0 {
            continue;
        }
        bar.set_message(format!("frame {} (step {})", k, fr.step));
        f(fr).inspect_err(|_| bar.finish_and_clear())?;
        count += 1;
    }
    bar.finish_and_clear();
    if let Some((line, e)) = reader.partial_tail {
        if count == 0 {
            return Err(e);
        }
        eprintln!(
            "WARNING: {path}: the last frame (from line {line}) is incomplete, a dump still being written: skipped"
        );
    }
    if count == 0 {
        return Err(format!("{path} line 1: no frames in the dump (empty file)"));
    }
    Ok(count)
}
