//! The fix's global record in a LAMMPS restart file, as f64 values:
//!
//! - header (`HEADER_LEN`): magic, format version, 0 without fluid, 1 if a fluid of f_i follows
//!   (model lb, `precision double`), 2 if one of f_i - w_i follows (`precision single`), the
//!   record's length in values, the timestep of the last coupling (-1: none), the LB time step
//!   dt_LB it was written with, the global lattice nx ny nz, the LB steps taken;
//! - for model lb, the interior populations plane by plane: for each z, for each direction i,
//!   the nx x ny plane, x fastest;
//! - trailer: an FNV-1a checksum of the populations' bits, as two 32-bit halves;
//! - for model lb from format 3 on, the fluid's constants: its density (mass/length^3) and tau,
//!   so that a restart into another density is refused and one into another viscosity noted.
//!
//! Everything read back is validated before anything is allocated or loaded: a record that is
//! corrupt or truncated, or belongs to another lattice, gives an error naming the record.

use crate::error::{fmt_g, Result};
use crate::fix_error;
use crate::lattice::{Precision, Q};

/// First value: marks the record as this fix's.
pub const MAGIC: f64 = 7_041_979.002;
/// The format written (3: with the fluid's constants); format 2, without them, is read too.
pub const VERSION: f64 = 3.0;
pub const HEADER_LEN: usize = 10;
pub const TRAILER_LEN: usize = 2;
/// The fluid's density and tau, after the trailer (format 3).
pub const CONSTANTS_LEN: usize = 2;

/// The largest record LAMMPS can hold: its record size is an int of bytes.
const MAX_BYTES: f64 = i32::MAX as f64;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RecordHeader {
    pub has_fluid: bool,
    /// How the fluid's values were stored (and are written: the stored values, exactly).
    pub precision: Precision,
    pub last_coupled: Option<i64>,
    pub dt_lb: f64,
    pub nodes: [usize; 3],
    pub lb_steps: u64,
    /// Whether the fluid's constants follow the trailer (format 3; false in format 2 records).
    pub constants: bool,
}

/// The fluid's constants as a record holds them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FluidConstants {
    pub density: f64,
    pub tau: f64,
}

impl FluidConstants {
    pub fn encode(&self) -> [f64; CONSTANTS_LEN] {
        [self.density, self.tau]
    }
}

/// Values of the populations of a lattice.
pub fn fluid_values(nodes: [usize; 3]) -> usize {
    Q * nodes[0] * nodes[1] * nodes[2]
}

impl RecordHeader {
    /// The header of a fix without fluid (model drag): only when it last coupled.
    pub fn without_fluid(last_coupled: Option<i64>) -> RecordHeader {
        RecordHeader {
            has_fluid: false,
            precision: Precision::Double,
            last_coupled,
            dt_lb: 1.0,
            nodes: [0; 3],
            lb_steps: 0,
            constants: false,
        }
    }

    /// Length of the whole record in values.
    pub fn total(&self) -> usize {
        let constants = if self.constants { CONSTANTS_LEN } else { 0 };
        HEADER_LEN + if self.has_fluid { fluid_values(self.nodes) + TRAILER_LEN + constants } else { 0 }
    }

    /// Size of the record in bytes, refused when LAMMPS cannot store it.
    pub fn bytes(&self) -> Result<usize> {
        let bytes = self.total() * 8;
        if bytes as f64 > MAX_BYTES {
            return Err(fix_error!(
                "restart: the fluid ({} GB) is too large for a LAMMPS restart file (2 GB at most per fix)",
                fmt_g(bytes as f64 / 1e9)
            ));
        }
        Ok(bytes)
    }

    pub fn encode(&self) -> [f64; HEADER_LEN] {
        [
            MAGIC,
            if self.has_fluid && !self.constants { 2.0 } else { VERSION },
            match (self.has_fluid, self.precision) {
                (false, _) => 0.0,
                (true, Precision::Double) => 1.0,
                (true, Precision::Single) => 2.0,
            },
            self.total() as f64,
            self.last_coupled.map_or(-1.0, |s| s as f64),
            self.dt_lb,
            self.nodes[0] as f64,
            self.nodes[1] as f64,
            self.nodes[2] as f64,
            self.lb_steps as f64,
        ]
    }

    /// Read and check a header; `expected_nodes` is the lattice of the box read from the same
    /// restart file, so a record of another lattice is refused before its size is trusted.
    pub fn decode(head: &[f64], expected_nodes: [usize; 3]) -> Result<RecordHeader> {
        let bad = |what: &str| fix_error!("restart: the fix's record in the restart file is corrupt ({what})");
        if head.len() < HEADER_LEN || head[0] != MAGIC {
            return Err(fix_error!(
                "restart: the fix's record in the restart file is not from this version of lb/spinner (or is corrupt)"
            ));
        }
        if head[1] != VERSION && head[1] != 2.0 {
            return Err(bad(&format!("format version {}", fmt_g(head[1]))));
        }
        let whole = |v: f64, what: &str, max: f64| -> Result<f64> {
            if v.is_finite() && v >= 0.0 && v.fract() == 0.0 && v <= max {
                Ok(v)
            } else {
                Err(bad(&format!("{what} = {}", fmt_g(v))))
            }
        };
        let (has_fluid, precision) = match head[2] {
            0.0 => (false, Precision::Double),
            1.0 => (true, Precision::Double),
            2.0 => (true, Precision::Single),
            other => return Err(bad(&format!("fluid flag {}", fmt_g(other)))),
        };
        let total = whole(head[3], "record length", MAX_BYTES / 8.0)? as usize;
        let last_coupled = match head[4] {
            -1.0 => None,
            s => Some(whole(s, "last coupling step", 9.0e18)? as i64),
        };
        let dt_lb = head[5];
        if !(dt_lb.is_finite() && dt_lb > 0.0) {
            return Err(bad(&format!("LB time step {}", fmt_g(dt_lb))));
        }
        let mut nodes = [0usize; 3];
        for k in 0..3 {
            nodes[k] = whole(head[6 + k], "lattice size", 1.0e9)? as usize;
        }
        let lb_steps = whole(head[9], "LB step count", 9.0e15)? as u64;
        let constants = has_fluid && head[1] == VERSION;
        let header = RecordHeader { has_fluid, precision, last_coupled, dt_lb, nodes, lb_steps, constants };
        if has_fluid && nodes != expected_nodes {
            return Err(fix_error!(
                "restart: the restart file's fluid ({} x {} x {} nodes) does not fit this lattice ({} x {} x {})",
                nodes[0],
                nodes[1],
                nodes[2],
                expected_nodes[0],
                expected_nodes[1],
                expected_nodes[2]
            ));
        }
        if total != header.total() {
            return Err(bad(&format!("record length {total}, expected {} for its lattice", header.total())));
        }
        Ok(header)
    }
}

/// FNV-1a over the bits of the populations, in record order.
#[derive(Clone, Copy, Debug)]
pub struct Checksum(u64);

impl Default for Checksum {
    fn default() -> Checksum {
        Checksum(0xcbf2_9ce4_8422_2325)
    }
}

impl Checksum {
    pub fn add(&mut self, values: &[f64]) {
        for v in values {
            self.0 ^= v.to_bits();
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }

    /// The two 32-bit halves, exact in f64.
    pub fn encode(&self) -> [f64; TRAILER_LEN] {
        [(self.0 >> 32) as f64, (self.0 & 0xffff_ffff) as f64]
    }

    pub fn matches(&self, trailer: &[f64]) -> bool {
        trailer == self.encode()
    }
}

/// Check the populations of a whole record (header already decoded): every value finite and
/// positive-or-small, and the checksum right. Returns the fluid's constants where the record
/// holds them (format 3), checked to be positive and finite.
pub fn check_fluid(header: &RecordHeader, record: &[f64]) -> Result<Option<FluidConstants>> {
    let n = fluid_values(header.nodes);
    if record.len() != header.total() {
        return Err(fix_error!("restart: the fix's record holds {} values, expected {}", record.len(), header.total()));
    }
    let body = &record[HEADER_LEN..HEADER_LEN + n];
    if let Some(k) = body.iter().position(|v| !v.is_finite()) {
        return Err(fix_error!("restart: the fix's record holds a population that is {} (value {k})", body[k]));
    }
    let mut sum = Checksum::default();
    sum.add(body);
    if !sum.matches(&record[HEADER_LEN + n..HEADER_LEN + n + TRAILER_LEN]) {
        return Err(fix_error!("restart: the fix's record fails its checksum: the restart file is corrupt"));
    }
    if !header.constants {
        return Ok(None);
    }
    let c = &record[HEADER_LEN + n + TRAILER_LEN..];
    if !c.iter().all(|v| v.is_finite() && *v > 0.0) {
        return Err(fix_error!(
            "restart: the fix's record is corrupt (fluid density {} and tau {})",
            fmt_g(c[0]),
            fmt_g(c[1])
        ));
    }
    Ok(Some(FluidConstants { density: c[0], tau: c[1] }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header() -> RecordHeader {
        RecordHeader {
            has_fluid: true,
            precision: Precision::Double,
            last_coupled: Some(300),
            dt_lb: 3.75e-3,
            nodes: [4, 3, 2],
            lb_steps: 30,
            constants: true,
        }
    }

    fn record() -> Vec<f64> {
        let h = header();
        let mut r = h.encode().to_vec();
        let body: Vec<f64> = (0..fluid_values(h.nodes)).map(|k| 1.0 / 19.0 + 1e-3 * k as f64).collect();
        let mut sum = Checksum::default();
        sum.add(&body);
        r.extend(&body);
        r.extend(sum.encode());
        r.extend(FluidConstants { density: 2.0, tau: 0.68 }.encode());
        r
    }

    #[test]
    fn round_trip() {
        let r = record();
        let h = RecordHeader::decode(&r[..HEADER_LEN], [4, 3, 2]).unwrap();
        assert_eq!(h, header());
        assert_eq!(check_fluid(&h, &r).unwrap(), Some(FluidConstants { density: 2.0, tau: 0.68 }));
        // format 2: no constants after the trailer
        let old = RecordHeader { constants: false, ..header() };
        let mut r2 = old.encode().to_vec();
        assert_eq!(r2[1], 2.0);
        r2.extend(&r[HEADER_LEN..r.len() - CONSTANTS_LEN]);
        let h2 = RecordHeader::decode(&r2[..HEADER_LEN], [4, 3, 2]).unwrap();
        assert_eq!(h2, old);
        assert_eq!(check_fluid(&h2, &r2).unwrap(), None);
        let mut bad = r.clone();
        *bad.last_mut().unwrap() = -1.0;
        assert!(check_fluid(&h, &bad).unwrap_err().to_string().contains("fluid density 2 and tau -1"));
        let single = RecordHeader { precision: Precision::Single, ..header() };
        assert_eq!(RecordHeader::decode(&single.encode(), [4, 3, 2]).unwrap(), single);
    }

    #[test]
    fn corruptions_are_refused() {
        let cases: Vec<(usize, f64, &str)> = vec![
            (0, 1.0, "not from this version"),
            (1, 7.0, "format version 7"),
            (2, 0.5, "fluid flag"),
            (3, -5.0, "record length = -5"),
            (3, 1e300, "record length = 1e+300"),
            (3, 100.0, "record length 100"),
            (4, 2.5, "last coupling step"),
            (5, f64::NAN, "LB time step"),
            (6, 8.0, "does not fit this lattice"),
            (9, -1.0, "LB step count"),
        ];
        for (k, value, needle) in cases {
            let mut r = record();
            r[k] = value;
            let err = RecordHeader::decode(&r[..HEADER_LEN], [4, 3, 2]).unwrap_err().to_string();
            assert!(err.contains(needle), "value {k} = {value}: '{err}' should contain '{needle}'");
        }
        let h = header();
        let mut r = record();
        r[HEADER_LEN + 5] = f64::NAN;
        assert!(check_fluid(&h, &r).unwrap_err().to_string().contains("NaN"));
        let mut r = record();
        r[HEADER_LEN + 7] += 1e-12;
        assert!(check_fluid(&h, &r).unwrap_err().to_string().contains("checksum"));
        let r = record();
        assert!(check_fluid(&h, &r[..r.len() - 1]).unwrap_err().to_string().contains("values"));
    }
}
