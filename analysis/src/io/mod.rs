//! Readers for the files a run directory holds. Every error names the file and the line.

pub mod dump;
pub mod lammps_log;
pub mod local;
pub mod run_info;
pub mod slice;
pub mod stress;

use std::io::{BufRead, BufReader, Read};

/// Open `path` for buffered reading, through gzip when the name ends in `.gz`.
/// `counter` (if given) is advanced by the bytes read from the file itself (for progress bars).
pub fn open_text(path: &str, counter: Option<indicatif::ProgressBar>) -> Result<Box<dyn BufRead>, String> {
    let file = std::fs::File::open(path).map_err(|e| format!("cannot open {path}: {e}"))?;
    let raw: Box<dyn Read> = match counter {
        Some(bar) => Box::new(bar.wrap_read(file)),
        None => Box::new(file),
    };
    if path.ends_with(".gz") {
        Ok(Box::new(BufReader::with_capacity(1 << 16, flate2::read::MultiGzDecoder::new(raw))))
    } else {
        Ok(Box::new(BufReader::with_capacity(1 << 16, raw)))
    }
}
