//! The report's force chains (Fig. 4a, rheology.in's dump local in a sheared, tilted box) and
//! single-sphere checks (Figs. 1d-f, from single_spinner.sh and lubrication_check.sh runs), each
//! on synthetic run outputs with a known answer.

mod common;
use common::*;
use proptest::prelude::*;
use spinner_analysis::io::lammps_log::Log;
use spinner_analysis::io::local::parse_last_frame;
use spinner_analysis::report::calibration::{far_field, near_contact, stokes_scale, theory};
use std::path::Path;
use std::process::Command;

fn report(dir: &Path, out: &Path) -> Result<String, String> {
    let o = Command::new(env!("CARGO_BIN_EXE_spinner-analysis"))
        .args(["report", dir.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    if o.status.success() {
        Ok(std::fs::read_to_string(out.join("index.md")).unwrap())
    } else {
        Err(String::from_utf8_lossy(&o.stderr).to_string())
    }
}

/// Rows of a CSV file as maps column -> text.
fn csv_rows(path: &Path) -> Vec<std::collections::HashMap<String, String>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let head: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    lines.map(|l| head.iter().cloned().zip(l.split(',').map(String::from)).collect()).collect()
}

fn num(r: &std::collections::HashMap<String, String>, k: &str) -> f64 {
    r[k].parse().unwrap_or_else(|_| panic!("{k} = {}", r[k]))
}

/// A 10 x 10 cell tilted by xy = 1 (strain 0.1), as write_dump prints it (bounding box).
const TILTED_BOX: &str = "ITEM: BOX BOUNDS xy xz yz pp pp ff\n0 11 1\n0 10 0\n-0.5 0.5 0\n";

fn particles_dump(atoms: &[(i64, f64, f64)]) -> String {
    let mut s = format!(
        "ITEM: TIMESTEP\n4000\nITEM: NUMBER OF ATOMS\n{}\n{TILTED_BOX}ITEM: ATOMS id type x y z radius\n",
        atoms.len()
    );
    for &(id, x, y) in atoms {
        s += &format!("{id} 1 {x} {y} 0.5 0.5\n");
    }
    s
}

fn bonds_dump(bonds: &[(i64, i64, f64, f64)]) -> String {
    let mut s = format!(
        "ITEM: TIMESTEP\n4000\nITEM: NUMBER OF ENTRIES\n{}\n{TILTED_BOX}ITEM: ENTRIES c_bids[1] c_bids[2] c_bpair[1] c_bpair[2] c_bpair[3] c_bpair[4] c_bpair[5]\n",
        bonds.len()
    );
    for &(a, b, d, f) in bonds {
        s += &format!("{a} {b} {d} {f} 0 0 0\n");
    }
    s
}

#[test]
fn force_chains_cross_the_tilted_periodic_cell() {
    let dir = tmp("force_chains");
    // 1-2 across the top edge: the image of 2 is shifted by (xy, Ly) = (1, 10), so the contact
    // is (0.3, 0.96), length 1.00578 (the orthogonal minimum image would give (-0.7, 0.96), 1.188).
    // 5-6 across the side edge (Lx = 10): (0.99, 0). 3-4 inside the cell.
    let atoms = [(1, 2.0, 9.8), (2, 1.3, 0.76), (3, 3.0, 5.0), (4, 3.99, 5.0), (5, 9.7, 2.0), (6, 0.69, 2.0)];
    std::fs::write(dir.join("particles.plus_x.dump"), particles_dump(&atoms)).unwrap();
    let bonds = [(1, 2, 0.3f64.hypot(0.96), -0.5), (3, 4, 0.99, 2.0), (5, 6, 0.99, 1.0)];
    std::fs::write(dir.join("bonds.plus_x.dump"), bonds_dump(&bonds)).unwrap();
    std::fs::write(dir.join("stress.csv"), "direction,strain,sigma_xy\n+x,0,0\n+x,0.005,0.01\n+x,0.01,0.02\n").unwrap();
    let out = dir.join("rep");
    let index = report(&dir, &out).unwrap();
    assert!(index.contains("(force_chains_plus_x.png)") && index.contains("gamma = 0.100"), "{index}");
    assert!(index.contains("(stress_strain.png)"), "stress.csv gives Fig. 4b: {index}");
    assert!(index.contains("no bonds.minus_x.dump"), "{index}");
    assert_eq!(&std::fs::read(out.join("force_chains_plus_x.png")).unwrap()[1..4], b"PNG");
    let rows = csv_rows(&out.join("force_chains_plus_x.csv"));
    assert_eq!(rows.len(), 3);
    for (r, b) in rows.iter().zip(&bonds) {
        assert_eq!((num(r, "id1") as i64, num(r, "id2") as i64, num(r, "force")), (b.0, b.1, b.3));
        let len = (num(r, "x2") - num(r, "x1")).hypot(num(r, "y2") - num(r, "y1"));
        assert!((len - b.2).abs() < 1e-9, "segment {len} vs distance {} for {b:?}", b.2);
    }
    assert!((num(&rows[0], "x2") - num(&rows[0], "x1") - 0.3).abs() < 1e-9);
    assert!((num(&rows[0], "y2") - num(&rows[0], "y1") - 0.96).abs() < 1e-9);
    // rheology.sh's layout: the same files in RUNDIR/rheology/.
    let run = tmp("force_chains_rundir");
    std::fs::create_dir_all(run.join("rheology")).unwrap();
    for f in ["particles.plus_x.dump", "bonds.plus_x.dump", "stress.csv"] {
        std::fs::copy(dir.join(f), run.join("rheology").join(f)).unwrap();
    }
    let idx = report(&run, &run.join("rep")).unwrap();
    assert!(idx.contains("(force_chains_plus_x.png)") && idx.contains("(stress_strain.png)"), "{idx}");
    assert_eq!(
        std::fs::read(run.join("rep/force_chains_plus_x.csv")).unwrap(),
        std::fs::read(out.join("force_chains_plus_x.csv")).unwrap()
    );
    // A contact naming a sphere the particle dump lacks: the file and the line.
    std::fs::write(dir.join("bonds.plus_x.dump"), bonds_dump(&[(3, 4, 0.99, 2.0), (1, 99, 1.0, 1.0)])).unwrap();
    let e = report(&dir, &out).unwrap_err();
    assert!(e.contains("bonds.plus_x.dump line 11: atom id 99 is not in"), "{e}");
    // An id rounded by dump local's %g (1234567 printed as 1.23457e+06).
    std::fs::write(
        dir.join("bonds.plus_x.dump"),
        bonds_dump(&[(3, 4, 0.99, 2.0)]).replace("\n3 4 ", "\n1.23457e+06 4 "),
    )
    .unwrap();
    let e = report(&dir, &out).unwrap_err();
    assert!(e.contains("bonds.plus_x.dump line 10: atom id '1234570' is not an exact id"), "{e}");
    // A truncated contact file.
    let text = bonds_dump(&bonds);
    std::fs::write(dir.join("bonds.plus_x.dump"), &text[..text.len() - 10]).unwrap();
    let e = report(&dir, &out).unwrap_err();
    assert!(e.contains("bonds.plus_x.dump line 12:"), "{e}");
}

/// A LAMMPS-like log: a command echo, a thermo table and an optional RESULT line.
fn log_text(columns: &str, rows: &[Vec<f64>], result: Option<&str>) -> String {
    let mut s = format!(
        "LAMMPS (29 Sep 2021)\nrun 30000\nPer MPI rank memory allocation (min/avg/max) = 3 | 3 | 3 Mbytes\n{columns}\n"
    );
    for (k, r) in rows.iter().enumerate() {
        if k == 1 {
            s += "WARNING: a warning inside the table (../x.cpp:1)\n";
        }
        s += &r.iter().map(|v| format!("{v}")).collect::<Vec<_>>().join(" ");
        s.push('\n');
    }
    s += "Loop time of 12.3 on 2 procs for 30000 steps with 1 atoms\n\n";
    if let Some(r) = result {
        s += &format!("RESULT {r}\n");
    }
    s
}

#[test]
fn single_spinner_alpha_and_speed_profile() {
    let root = tmp("calibration_root");
    let ss = root.join("single_spinner");
    let alpha = 1.31;
    let omega = |ta: f64| -ta / (alpha * std::f64::consts::PI);
    for (ta, h, with_result) in [(0.1, 3, true), (0.2, 3, true), (0.41, 3, true), (0.8, 3, false), (0.41, 6, true)] {
        let d = ss.join(format!("Ta{ta}_h{h}"));
        std::fs::create_dir_all(&d).unwrap();
        let w = omega(ta);
        let rows: Vec<Vec<f64>> = (0..4)
            .map(|k| vec![2000.0 * k as f64, 0.75 * k as f64, w * (1.0 - 0.5f64.powi(k + 3)), 1.3, 0.0, 0.0])
            .collect();
        let mut rows = rows;
        rows.last_mut().unwrap()[2] = w;
        let res = format!("Ta {ta} h {h} omega {w} alpha {}", ta / (std::f64::consts::PI * w.abs()));
        std::fs::write(
            d.join("log.lammps"),
            log_text("   Step Time v_omega v_alpha f_hydro[6] f_hydro[8]", &rows, with_result.then_some(res.as_str())),
        )
        .unwrap();
        if (ta - 0.41f64).abs() < 1e-12 {
            // The rotlet of the unbounded fluid, |v| = omega d^3 / (8 r^2), about the box centre
            // (8, 8); solid nodes inside the sphere carry junk that must be left out.
            let text = slice_text(
                64,
                64,
                0.25,
                30000,
                |x, y| {
                    let (dx, dy) = (x - 8.0, y - 8.0);
                    let r2 = dx * dx + dy * dy;
                    if r2 < 0.25 {
                        return [100.0, 100.0];
                    }
                    let v = w.abs() * 0.125 / r2;
                    [-v * dy / r2.sqrt(), v * dx / r2.sqrt()]
                },
                |x, y| if (x - 8.0).hypot(y - 8.0) < 0.5 { 1.0 } else { 0.0 },
            );
            std::fs::write(d.join("slice.30000.csv"), text).unwrap();
        }
    }
    let out = root.join("rep");
    let index = report(&root, &out).unwrap();
    for stem in ["alpha_fit", "speed_profile"] {
        assert!(index.contains(&format!("({stem}.png)")), "{stem}: {index}");
    }
    let rows = csv_rows(&out.join("alpha_fit.csv"));
    assert_eq!(rows.len(), 5);
    for r in &rows {
        assert!((num(r, "alpha_fit") - alpha).abs() < 1e-9, "fit over h = 3 d: {r:?}");
        assert!((num(r, "alpha_single") - alpha).abs() < 1e-9, "{r:?}");
    }
    // Ta0.8_h3 has no RESULT line: Ta and h from its name, omega from the thermo table.
    let r08 = rows.iter().find(|r| r["run"] == "Ta0.8_h3").unwrap();
    assert!((num(r08, "omega") - omega(0.8).abs()).abs() < 1e-12);
    // The profile follows 0.125 (r/d)^-2: ring means of a 1/r^2 field over the nodes (0.25 d
    // apart) of rings 0.25 d wide, within 3% from r = 1.25 d (node sampling; the ring curvature
    // alone gives 0.2%), within 1% on average beyond 3 d.
    let prof = csv_rows(&out.join("speed_profile.csv"));
    let (mut checked, mut far, mut nfar) = (0, 0.0, 0);
    for r in &prof {
        let rr = num(r, "r_over_d");
        let rel = num(r, "speed_over_omega_d") / (0.125 / (rr * rr)) - 1.0;
        if (1.25..7.5).contains(&rr) {
            assert!(rel.abs() < 0.03, "r = {rr}: {rel}");
            checked += 1;
        }
        if (3.0..7.5).contains(&rr) {
            far += rel.abs();
            nfar += 1;
        }
    }
    assert!(checked >= 2 * 25, "{checked} rings checked over two h");
    assert!(far / (nfar as f64) < 0.01, "mean |dev| beyond 3 d: {}", far / nfar as f64);
    assert!(prof.iter().all(|r| num(r, "speed_over_omega_d") < 1.0), "solid nodes left out");
    assert!(!index.contains("(1f)"), "no lubrication runs here: {index}");
}

#[test]
fn lubrication_loads_against_theory() {
    // The near-contact forms at xi = h / a = 0.01 (gap 0.005 d), by hand: X^A_11 = 25 + (9/40) ln 100
    // + 0.9954 + (3/112) 0.01 ln 100, Y^A_11 = ln(100)/6 + 0.9983, Y^C_11 = ln(100)/5 + 0.7028 + (47/250) 0.01 ln 100.
    for (m, v) in [("normal", 27.032796819575708), ("sliding", 1.7658283643313486), ("rotation", 1.632491757147276)] {
        assert!((near_contact(m, 0.01) - v).abs() < 1e-12, "{m}");
        assert!((theory(m, 0.005) - v).abs() < 1e-12, "{m}: near form above the far series at contact");
        // Far away the series wins and tends to the single sphere's 1.
        assert!((theory(m, 50.0) - 1.0).abs() < 1e-3 && theory(m, 50.0) == far_field(m, 100.0), "{m}");
    }
    let dir = tmp("lubrication_check");
    let lub = dir.join("lubrication_check");
    std::fs::create_dir_all(&lub).unwrap();
    // Normal approach at U = 0.02 from gap 1 to 0.0025 with the load exactly the theory's.
    let sc = stokes_scale("normal");
    let rows: Vec<Vec<f64>> = (0..=100)
        .map(|k| {
            let g = 1.0 - 0.9975 * k as f64 / 100.0;
            vec![100.0 * k as f64, g, if k == 0 { 0.0 } else { -sc * theory("normal", g) }, 0.0, 0.0]
        })
        .collect();
    let head = "Step v_g v_fx v_fy v_tz";
    std::fs::write(lub.join("normal_lub1.log"), log_text(head, &rows, Some("mode normal lub 1 gap 0.0025"))).unwrap();
    // Sliding at two gaps (one run with only its thermo table), the single sphere 10% over Stokes.
    let ss = stokes_scale("sliding");
    for (g, with_result) in [(0.01, true), (0.1, false)] {
        let fy = -ss * 2.0 * theory("sliding", g);
        let res = format!("mode sliding lub 1 gap {g} fx 0 fy {fy} tz 0");
        std::fs::write(
            lub.join(format!("sliding_lub1_gap{g}.log")),
            log_text(
                head,
                &[vec![0.0, g, 0.0, 0.0, 0.0], vec![8000.0, g, 0.0, fy, 0.0]],
                with_result.then_some(res.as_str()),
            ),
        )
        .unwrap();
    }
    std::fs::write(
        lub.join("single_sliding.log"),
        log_text(
            head,
            &[vec![8000.0, 1.0, 0.0, -1.1 * ss, 0.0]],
            Some(&format!("mode sliding lub 0 gap 1 fx 0 fy {} tz 0", -1.1 * ss)),
        ),
    )
    .unwrap();
    let out = dir.join("rep");
    let index = report(&dir, &out).unwrap();
    assert!(index.contains("(lubrication_normal.png)") && index.contains("(lubrication_sliding.png)"), "{index}");
    assert!(index.contains("no rotation_*.log"), "{index}");
    let n = csv_rows(&out.join("lubrication_normal.csv"));
    // Step 0 and the first 0.05 d of the approach are left out.
    assert!(n.iter().all(|r| num(r, "gap_over_d") < 0.95 + 1e-12) && n.len() >= 90, "{} rows", n.len());
    for r in &n {
        assert!((num(r, "load_over_stokes") / num(r, "theory") - 1.0).abs() < 1e-9, "{r:?}");
    }
    let s = csv_rows(&out.join("lubrication_sliding.csv"));
    assert_eq!(s.len(), 2);
    for r in &s {
        assert!((num(r, "load_over_stokes") / num(r, "theory") - 2.0).abs() < 1e-9, "{r:?}");
        assert!((num(r, "box_excess") - 0.1).abs() < 1e-9, "{r:?}");
        // reference = (theory + E)(1 - n^2) + X^A n^2, n = 0.015 / (d + gap) (the squeeze part).
        let (g, n2) = (num(r, "gap_over_d"), (0.015 / (1.0 + num(r, "gap_over_d"))).powi(2));
        let want = (num(r, "theory") + 0.1) * (1.0 - n2) + theory("normal", g) * n2;
        assert!((num(r, "reference") - want).abs() < 1e-9, "{r:?}");
    }
}

fn valid_bonds() -> String {
    bonds_dump(&[(1, 2, 1.0, -0.5), (3, 4, 0.99, 2.0), (5, 6, 0.99, 1.0)])
}

/// A damaged contact dump is read or refused with the file and the line, never a panic.
fn check_local(bytes: Vec<u8>) {
    let text = String::from_utf8_lossy(&bytes);
    if let Err(e) = parse_last_frame("b.dump", &text, "ENTRIES") {
        assert!(e.starts_with("b.dump line "), "{e}");
    }
    let _ = Log::parse("x.log", &text);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn contact_dump_truncated_anywhere(cut in 0usize..600) {
        let v = valid_bonds().into_bytes();
        check_local(v[..cut.min(v.len())].to_vec());
    }

    #[test]
    fn contact_dump_with_bytes_replaced(edits in prop::collection::vec((0usize..600, any::<u8>()), 1..6)) {
        let mut v = valid_bonds().into_bytes();
        for (at, b) in edits {
            let n = v.len();
            v[at % n] = b;
        }
        check_local(v);
    }

    #[test]
    fn log_with_bytes_replaced(edits in prop::collection::vec((0usize..400, any::<u8>()), 1..8)) {
        let mut v = log_text("Step v_g v_fx v_fy v_tz", &[vec![0.0, 1.0, 2.0, 3.0, 4.0], vec![100.0, 0.9, 2.0, 3.0, 4.0]], Some("gap 0.9 fy 3")).into_bytes();
        for (at, b) in edits {
            let n = v.len();
            v[at % n] = b;
        }
        let log = Log::parse("x.log", &String::from_utf8_lossy(&v));
        for t in &log.thermo {
            prop_assert!(t.rows.iter().all(|r| r.len() == t.columns.len()));
        }
    }
}
