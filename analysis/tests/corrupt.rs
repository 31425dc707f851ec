//! Truncated, corrupt and column-less inputs give an error naming the file and the line, never a
//! panic: a kept corpus (tests/corpus, expected messages in expected.tsv) and property tests
//! that mutate valid files at random.

use proptest::prelude::*;
use spinner_analysis::io::dump::{DumpReader, Frame};
use spinner_analysis::io::slice::{parse_slice, read_slice};
use spinner_analysis::io::stress::read_stress;
use std::path::Path;

fn read_dump_all(path: &str) -> Result<Vec<Frame>, String> {
    let frames: Vec<Frame> = DumpReader::open(path)?.collect::<Result<_, _>>()?;
    if frames.is_empty() {
        return Err(format!("{path} line 1: no frames in the dump (empty file)"));
    }
    Ok(frames)
}

#[test]
fn corpus_of_bad_files_gives_file_and_line() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus");
    let list = std::fs::read_to_string(dir.join("expected.tsv")).unwrap();
    let mut checked = 0;
    for line in list.lines().filter(|l| !l.starts_with('#')) {
        let w: Vec<&str> = line.split('\t').collect();
        let path = dir.join(w[0]).to_string_lossy().to_string();
        let err = if w[0].starts_with("dump/") {
            read_dump_all(&path).map(|_| ())
        } else if w[0].starts_with("slice/") {
            read_slice(&path).map(|_| ())
        } else {
            read_stress(&path).map(|_| ())
        }
        .expect_err(&format!("{} must be refused", w[0]));
        assert!(err.starts_with(&path), "{}: message does not start with the file: {err}", w[0]);
        let line_no: usize = w[1].parse().unwrap();
        if line_no > 0 {
            assert!(err.contains(&format!(" line {line_no}:")), "{}: expected line {line_no}: {err}", w[0]);
        } else {
            assert!(err.contains(" line "), "{}: no line number: {err}", w[0]);
        }
        assert!(err.contains(w[2]), "{}: expected '{}' in: {err}", w[0], w[2]);
        checked += 1;
    }
    assert!(checked >= 25, "corpus has {checked} files");
}

fn valid_dump() -> String {
    let mut s = String::new();
    for step in [0, 100] {
        s += &format!("ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n4\nITEM: BOX BOUNDS pp pp ff\n0 8\n0 8\n-0.5 0.5\nITEM: ATOMS id type x y xu yu radius vx vy\n");
        for i in 1..=4 {
            s += &format!("{i} 1 {}.5 2.25 {}.5 2.25 0.5 0.1 -0.2\n", i, i);
        }
    }
    s
}

fn valid_slice() -> String {
    let mut s = String::from(
        "# fix lb/spinner fluid slice: step 5 time 0 nodes 3 2 dx 1\nx,y,z,ux,uy,uz,speed,vorticity_z,solid_fraction\n",
    );
    for j in 0..2 {
        for i in 0..3 {
            s += &format!("{}.5,{}.5,0.5,1e-3,2e-3,0,3e-3,0,{}\n", i, j, if i == 1 { 0.5 } else { 0.0 });
        }
    }
    s
}

fn check_dump_bytes(bytes: Vec<u8>) {
    let r = DumpReader::from_reader("mutated.dump", Box::new(std::io::Cursor::new(bytes)));
    for f in r {
        match f {
            Ok(f) => assert!(f.pos.iter().all(|p| p[0].is_finite() && p[1].is_finite())),
            Err(e) => {
                assert!(e.starts_with("mutated.dump line "), "{e}");
                break;
            }
        }
    }
}

fn check_slice_text(text: &str) {
    if let Err(e) = parse_slice("mutated.csv", text) {
        assert!(e.starts_with("mutated.csv line "), "{e}");
    }
}

#[test]
fn valid_inputs_parse() {
    let frames: Vec<Frame> =
        DumpReader::from_reader("v.dump", Box::new(std::io::Cursor::new(valid_dump().into_bytes())))
            .collect::<Result<_, _>>()
            .unwrap();
    assert_eq!(frames.len(), 2);
    assert!(frames[0].unwrapped && frames[0].vel.is_some());
    let s = parse_slice("v.csv", &valid_slice()).unwrap();
    assert_eq!((s.nx, s.ny), (3, 2));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn dump_truncated_anywhere(cut in 0usize..2000) {
        let v = valid_dump().into_bytes();
        check_dump_bytes(v[..cut.min(v.len())].to_vec());
    }

    #[test]
    fn dump_with_bytes_replaced(edits in prop::collection::vec((0usize..2000, any::<u8>()), 1..6)) {
        let mut v = valid_dump().into_bytes();
        for (at, b) in edits {
            let n = v.len();
            v[at % n] = b;
        }
        check_dump_bytes(v);
    }

    #[test]
    fn dump_with_lines_dropped_or_repeated(line in 0usize..40, repeat in any::<bool>()) {
        let mut lines: Vec<String> = valid_dump().lines().map(String::from).collect();
        let k = line % lines.len();
        if repeat { let l = lines[k].clone(); lines.insert(k, l); } else { lines.remove(k); }
        check_dump_bytes(lines.join("\n").into_bytes());
    }

    #[test]
    fn slice_truncated_or_edited(cut in 0usize..600, edits in prop::collection::vec((0usize..600, "[0-9a-z,.#\\- \n]"), 0..4)) {
        let mut chars: Vec<char> = valid_slice().chars().collect();
        for (at, s) in edits {
            let n = chars.len();
            chars[at % n] = s.chars().next().unwrap_or('x');
        }
        let text: String = chars.into_iter().take(cut).collect();
        check_slice_text(&text);
    }
}

#[test]
fn gzip_dump_reads_like_the_plain_one() {
    use std::io::Write;
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("gz_dump");
    std::fs::create_dir_all(&dir).unwrap();
    let plain = dir.join("p.dump");
    let gz = dir.join("p.dump.gz");
    std::fs::write(&plain, valid_dump()).unwrap();
    let mut e = flate2::write::GzEncoder::new(std::fs::File::create(&gz).unwrap(), flate2::Compression::default());
    e.write_all(valid_dump().as_bytes()).unwrap();
    e.finish().unwrap();
    let a = read_dump_all(plain.to_str().unwrap()).unwrap();
    let b = read_dump_all(gz.to_str().unwrap()).unwrap();
    assert_eq!(a.len(), 2);
    for (x, y) in a.iter().zip(&b) {
        assert_eq!((x.step, &x.pos, &x.radius), (y.step, &y.pos, &y.radius));
    }
}

#[test]
fn scaled_and_unscaled_columns_give_the_same_positions() {
    let head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n-2 6\n1 5\n-0.5 0.5\n";
    let scaled = format!("{head}ITEM: ATOMS id xs ys radius\n2 0.25 0.5 0.5\n1 0.75 0.125 0.5\n");
    let plain = format!("{head}ITEM: ATOMS id radius y x\n1 0.5 1.5 4\n2 0.5 3 0\n");
    let read = |t: String| {
        DumpReader::from_reader("s.dump", Box::new(std::io::Cursor::new(t.into_bytes()))).next().unwrap().unwrap()
    };
    let (a, b) = (read(scaled), read(plain));
    assert_eq!(a.id, vec![1, 2]);
    assert_eq!(a.pos, b.pos);
    assert_eq!(a.pos, vec![[4.0, 1.5], [0.0, 3.0]]);
}
