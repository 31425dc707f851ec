//! The command line: help for every subcommand, the table headers, errors and the report.

mod common;
use common::*;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_spinner-analysis"))
}

fn run_ok(args: &[&str]) -> String {
    let o = bin().args(args).output().unwrap();
    assert!(o.status.success(), "{args:?} failed: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

const SUBCOMMANDS: [&str; 14] = [
    "frames",
    "cluster-sizes",
    "gaps",
    "bond-angles",
    "gr",
    "sk",
    "msd",
    "cluster-rotation",
    "spectrum",
    "modulus",
    "shear-log",
    "report",
    "timelines",
    "tau-scan",
];

#[test]
fn every_subcommand_has_help() {
    for s in SUBCOMMANDS {
        let h = run_ok(&[s, "--help"]);
        assert!(h.contains("Usage: spinner-analysis"), "{s}: {h}");
    }
    let h = run_ok(&["--help"]);
    for s in SUBCOMMANDS {
        assert!(h.contains(s), "top-level help lists {s}");
    }
}

#[test]
fn tables_have_the_named_columns() {
    let dir = tmp("cli_tables");
    synthetic_run(&dir, 64, 4);
    let dump = dir.join("particles.dump").to_string_lossy().to_string();
    let slice = dir.join("slice.0.csv").to_string_lossy().to_string();
    let slice2 = dir.join("slice.2000.csv").to_string_lossy().to_string();
    let stress = dir.join("stress.csv").to_string_lossy().to_string();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["frames", &dump], "step,n_atoms,n_bonds,n_clusters,largest_fraction,percolates,mean_z,monomer_fraction,branching_fraction,loops,cycle_rank,chirality"),
        (vec!["cluster-sizes", &dump], "step,size,count"),
        (vec!["gaps", &dump], "step,min_gap,median_nearest_gap,pairs_closer"),
        (vec!["bond-angles", &dump, "--step", "2000"], "theta_deg,density"),
        (vec!["gr", &dump], "r,g"),
        (vec!["sk", &dump, "--kmax", "4"], "k,S"),
        (vec!["msd", &dump], "lag,msd"),
        (vec!["msd", &dump, "--time-unit", "laps"], "lag,msd"),
        (vec!["cluster-rotation", &dump], "size,omega_clu,count"),
        (vec!["spectrum", &slice], "k,E"),
        (vec!["spectrum", &slice, &slice2], "step,k,E"),
        (vec!["modulus", &stress], "direction,G,points"),
    ];
    for (args, header) in cases {
        let out = run_ok(&args);
        assert_eq!(out.lines().next(), Some(header), "{args:?}");
        assert!(out.lines().count() > 1, "{args:?} printed no rows");
    }
    // Four frames of 16 rigid rhombi of 4 touching spheres: 5 bonds and 2 loops each.
    let frames = run_ok(&["frames", &dump]);
    // (at step 0; the groups drift into one another later)
    for l in frames.lines().skip(1).take(1) {
        let w: Vec<&str> = l.split(',').collect();
        assert_eq!((w[2], w[3], w[9]), ("80", "16", "32"), "two triangles per group: {l}");
    }
    // Touching spheres: gap 0 within each group, its 5 bonds the pairs closer than 0.05.
    let gaps = run_ok(&["gaps", &dump]);
    let w: Vec<&str> = gaps.lines().nth(1).unwrap().split(',').collect();
    let (min, median): (f64, f64) = (w[1].parse().unwrap(), w[2].parse().unwrap());
    assert!(min.abs() < 1e-9 && median.abs() < 1e-9 && w[3] == "80", "{gaps}");
    // The groups rotate rigidly at their own rates: every size-4 cluster gives its omega; msd in
    // omega t from run_info.txt (omega 0.5, dt 0.001, dump every 1000: lag 0.5 per frame).
    let m = run_ok(&["msd", &dump]);
    assert!(m.lines().nth(1).unwrap().starts_with("0.5,"), "{m}");
    let laps = run_ok(&["msd", &dump, "--time-unit", "laps"]);
    let first: f64 = laps.lines().nth(1).unwrap().split(',').next().unwrap().parse().unwrap();
    assert!((first - 0.5 / (2.0 * std::f64::consts::PI)).abs() < 1e-12);
    let g = run_ok(&["modulus", &stress]);
    assert!(g.contains("+x,2,10") && g.contains("-x,2,10"), "{g}");
    // --out writes the file instead.
    let out = dir.join("f.csv").to_string_lossy().to_string();
    assert_eq!(run_ok(&["frames", &dump, "--out", &out]), "");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), frames);
}

/// msd's lag: in omega t when omega and dt are known, from the options as from run_info.txt;
/// without them in steps, and it says so on stderr (no silent dt of 1).
#[test]
fn msd_lag_is_in_omega_t_from_the_options_and_says_when_it_is_in_steps() {
    let dir = tmp("cli_msd_units");
    synthetic_run(&dir, 16, 3);
    std::fs::remove_file(dir.join("run_info.txt")).unwrap();
    let dump = dir.join("particles.dump").to_string_lossy().to_string();
    let first_lag = |args: &[&str]| -> (f64, String) {
        let o = bin().args(args).output().unwrap();
        assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
        let out = String::from_utf8(o.stdout).unwrap();
        let lag = out.lines().nth(1).unwrap().split(',').next().unwrap().parse().unwrap();
        (lag, String::from_utf8_lossy(&o.stderr).into_owned())
    };
    let (lag, note) = first_lag(&["msd", &dump]);
    assert_eq!(lag, 1000.0, "one dump interval in steps");
    assert!(note.contains("msd: lag in steps (no omega and dt: give --omega and --dt"), "{note}");
    let (lag, note) = first_lag(&["msd", &dump, "--omega", "0.5", "--dt", "0.001"]);
    assert!((lag - 0.5).abs() < 1e-12, "omega dt x 1000 steps: {lag}");
    assert!(note.contains("msd: lag in omega t"), "{note}");
    let (lag, _) = first_lag(&["msd", &dump, "--omega", "0.5"]);
    assert_eq!(lag, 1000.0, "no dt: steps");
}

#[test]
fn bad_input_is_a_clear_error() {
    let dir = tmp("cli_errors");
    let p = dir.join("bad.dump");
    std::fs::write(&p, "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\n").unwrap();
    let o = bin().args(["frames", p.to_str().unwrap()]).output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.starts_with("ERROR: ") && e.contains("bad.dump line 5:"), "{e}");
    let o = bin().args(["msd", p.to_str().unwrap(), "--time-unit", "tb"]).output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    let o = bin().args(["gr", "/nonexistent/x.dump"]).output().unwrap();
    assert!(String::from_utf8_lossy(&o.stderr).contains("cannot open /nonexistent/x.dump"));
    let o = bin().args(["frames"]).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "clap usage error");
}

/// The figures need a font; without one the report tests fail and say what to install.
fn need_font() {
    if spinner_analysis::plot::init_font().is_err() {
        panic!("no font for the figures: install fonts-dejavu-core (scripts/setup.sh)");
    }
}

#[test]
fn report_draws_every_figure_of_a_run_directory() {
    need_font();
    let dir = tmp("cli_report");
    synthetic_run(&dir, 200, 6);
    let out = dir.join("rep");
    run_ok(&["report", dir.to_str().unwrap(), "--out", out.to_str().unwrap(), "--snapshots", "3"]);
    let index = std::fs::read_to_string(out.join("index.md")).unwrap();
    let mut pngs = 0;
    for l in index.lines() {
        if let Some(rest) = l.strip_prefix("Data: [") {
            let csv = rest.split(']').next().unwrap();
            assert!(out.join(csv).is_file(), "{csv} listed but missing");
        }
        if let Some(p) = l.split("](").nth(1).filter(|_| l.starts_with("![")) {
            let png = p.trim_end_matches(')');
            let bytes = std::fs::read(out.join(png)).unwrap();
            assert_eq!(&bytes[1..4], b"PNG", "{png}");
            pngs += 1;
        }
    }
    for stem in [
        "largest_fraction",
        "coordination",
        "cycle_rank",
        "chirality",
        "cluster_sizes",
        "msd",
        "cluster_rotation",
        "snapshot_0",
        "bond_angles",
        "structure_factor",
        "gr",
        "gr_map",
        "sk_map",
        "z_distribution",
        "spectrum",
        "stress_strain",
    ] {
        assert!(index.contains(&format!("({stem}.png)")), "index lacks {stem}");
    }
    assert!(pngs >= 18, "{pngs} figures");
}

/// A sweep: a directory of run directories, each reported and the sweep's figures drawn over
/// them; a run with a truncated dump, without Re or without a modulus reported as far as it can
/// be, and said so.
#[test]
fn report_of_a_sweep_keeps_every_run_it_can() {
    need_font();
    let sweep = tmp("cli_sweep");
    for (name, re) in [("re0.1", "0.1"), ("re1", "1")] {
        let d = sweep.join(name);
        std::fs::create_dir_all(&d).unwrap();
        synthetic_run(&d, 64, 3);
        let info = std::fs::read_to_string(d.join("run_info.txt")).unwrap().replace("Re 0.1", &format!("Re {re}"));
        std::fs::write(d.join("run_info.txt"), info).unwrap();
    }
    // A run whose dump ends inside its last frame (still being written) is reported from its
    // complete frames, with a warning.
    let bad = sweep.join("re5_truncated");
    std::fs::create_dir_all(&bad).unwrap();
    synthetic_run(&bad, 64, 2);
    let text = std::fs::read_to_string(bad.join("particles.dump")).unwrap();
    std::fs::write(bad.join("particles.dump"), &text[..text.len() - 40]).unwrap();
    // A run without Re in its run_info.txt: reported, off the Re axes, said in the index; a run
    // whose stress.csv has no strain below the fit's 0.01: left out, with the reason.
    for name in ["no_re", "no_modulus"] {
        let d = sweep.join(name);
        std::fs::create_dir_all(&d).unwrap();
        synthetic_run(&d, 64, 2);
    }
    let info = std::fs::read_to_string(sweep.join("no_re/run_info.txt")).unwrap().replace("Re 0.1\n", "");
    std::fs::write(sweep.join("no_re/run_info.txt"), info).unwrap();
    std::fs::write(sweep.join("no_modulus/stress.csv"), "direction,strain,sigma_xy\n+x,0.02,1\n+x,0.03,2\n").unwrap();
    let o = bin().args(["report", sweep.to_str().unwrap(), "--snapshots", "2"]).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let warn = String::from_utf8_lossy(&o.stderr);
    assert!(
        warn.contains("re5_truncated/particles.dump: the last frame (from line ") && warn.contains("skipped"),
        "{warn}"
    );
    let idx = std::fs::read_to_string(sweep.join("report/index.md")).unwrap();
    for stem in ["sweep_mean_z", "sweep_cycle_rank", "sweep_modulus", "sweep_largest_fraction"] {
        assert!(idx.contains(&format!("({stem}.png)")), "sweep index lacks {stem}");
    }
    assert!(sweep.join("report/re1/index.md").is_file());
    assert!(!idx.contains("re5_truncated left out"), "{idx}");
    assert!(idx.contains("run no_re: run_info.txt gives no Re or phi, so it is not on the Re and phi axes"), "{idx}");
    assert!(
        idx.contains("run no_modulus left out: ")
            && idx.contains("no_modulus/stress.csv: direction +x: fewer than 2 distinct strains with |strain| < 0.01"),
        "{idx}"
    );
    let table = std::fs::read_to_string(sweep.join("report/sweep.csv")).unwrap();
    assert!(table.lines().any(|l| l.starts_with("no_re,NaN,0.3,")), "{table}");
    assert!(!table.lines().any(|l| l.starts_with("no_modulus,")), "{table}");
    let frames = std::fs::read_to_string(sweep.join("report/re5_truncated/frames.csv")).unwrap();
    assert_eq!(frames.lines().count(), 2, "the one complete frame of two: {frames}");
}

/// `timelines`: runs grouped into modes by run_info.txt, each mode's bonds per sphere and N_lc/N
/// the mean of its runs at equal omega t, with their range.
#[test]
fn timelines_average_each_mode_over_its_runs() {
    let base = tmp("cli_timelines");
    // four spheres in a 10 x 10 box: apart, then one touching pair or two
    let apart = vec![[1.0, 1.0], [5.0, 1.0], [1.0, 5.0], [5.0, 5.0]];
    let one_pair = vec![[1.0, 1.0], [2.0, 1.0], [1.0, 5.0], [5.0, 5.0]];
    let two_pairs = vec![[1.0, 1.0], [2.0, 1.0], [1.0, 5.0], [2.0, 5.0]];
    let runs = [("a1", "whole", 1, &one_pair), ("a2", "whole", 2, &two_pairs), ("b1", "partial 2 2", 1, &two_pairs)];
    let mut dirs = Vec::new();
    for (name, held, seed, later) in runs {
        let d = base.join(name);
        std::fs::create_dir_all(&d).unwrap();
        let info = format!(
            "protocol spinner_gel\nomega 0.5\ndt 0.001\nseed {seed}\nheld_loads {held}\nnevery 10\nlubrication off\n"
        );
        std::fs::write(d.join("run_info.txt"), info).unwrap();
        let mut frames = vec![frame(apart.clone(), [10.0, 10.0]), frame(later.clone(), [10.0, 10.0])];
        frames[1].step = 1000;
        write_dump(&d.join("particles.dump"), &frames);
        dirs.push(d.to_string_lossy().into_owned());
    }
    let out = base.join("cmp");
    let mut args = vec!["timelines"];
    args.extend(dirs.iter().map(String::as_str));
    args.extend(["--out", out.to_str().unwrap()]);
    run_ok(&args);
    let mean = std::fs::read_to_string(out.join("timelines_mean.csv")).unwrap();
    let rows: Vec<&str> = mean.lines().collect();
    assert_eq!(rows.len(), 5, "{mean}");
    // mode, omega t, runs, bonds per sphere (mean, min, max), N_lc / N (mean, min, max)
    assert!(
        rows.contains(&"\"lbspinner partial 2 2 nevery 10 lubrication off\",0.5,1,0.5,0.5,0.5,0.5,0.5,0.5"),
        "{mean}"
    );
    assert!(rows.contains(&"\"lbspinner whole nevery 10 lubrication off\",0.5,2,0.375,0.25,0.5,0.5,0.5,0.5"), "{mean}");
    assert!(rows.contains(&"\"lbspinner whole nevery 10 lubrication off\",0,2,0,0,0,0.25,0.25,0.25"), "{mean}");
    for png in ["bonds_per_sphere.png", "largest_fraction.png"] {
        assert_eq!(&std::fs::read(out.join(png)).unwrap()[1..4], b"PNG", "{png}");
    }
    assert_eq!(std::fs::read_to_string(out.join("timelines.csv")).unwrap().lines().count(), 7);
    // a run directory without omega and dt has no omega t
    std::fs::write(base.join("a1/run_info.txt"), "protocol spinner_gel\n").unwrap();
    let o = bin().args(&args).output().unwrap();
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("gives no omega and dt"));
}

/// `report` over a tree of runs in two modes (held_loads partial and whole) and a colloidal
/// gel: figures with the groups overlaid, and comparison.md with each group's numbers: the
/// percolation time of the partial runs, and for whole runs that did not percolate how far they
/// got, and the monomers at the end, all exact on hand-made frames.
#[test]
fn report_compares_the_modes_with_the_papers_numbers() {
    let base = tmp("cli_comparison");
    let l = [4.0, 10.0];
    // six spheres: four that end in a chain wrapping the box in x (percolation), two monomers
    let apart = vec![[0.5, 1.0], [2.5, 1.0], [0.5, 3.0], [2.5, 3.0], [0.5, 6.0], [2.5, 8.0]];
    let chain = vec![[0.5, 1.0], [1.5, 1.0], [2.5, 1.0], [3.5, 1.0], [0.5, 6.0], [2.5, 8.0]];
    let pair = vec![[0.5, 1.0], [1.5, 1.0], [0.5, 3.0], [2.5, 3.0], [0.5, 6.0], [2.5, 8.0]];
    let runs = [
        ("partial_s1", "spinner_gel", "partial 2 2", 1, &chain),
        ("partial_s2", "spinner_gel", "partial 2 2", 2, &chain),
        ("whole_s1", "spinner_gel", "whole", 1, &pair),
        ("colloid", "colloid_gel", "-", 1, &pair),
    ];
    for (name, protocol, held, seed, later) in runs {
        let d = base.join(name);
        std::fs::create_dir_all(&d).unwrap();
        let info =
            format!("protocol {protocol}\nRe 0.1\nomega 0.5\ndt 0.001\ntb 2.0\nseed {seed}\nheld_loads {held}\n");
        std::fs::write(d.join("run_info.txt"), info).unwrap();
        std::fs::write(d.join("wall_seconds.txt"), "12 laps 1 resume none\n30 laps 2 resume x\n").unwrap();
        let mut frames = vec![frame(apart.clone(), l), frame(later.clone(), l), frame(later.clone(), l)];
        frames[1].step = 1000;
        frames[2].step = 2000;
        write_dump(&d.join("particles.dump"), &frames);
    }
    // one sheared gel: G+ = 2, G- = 2.4 (rheology.in's stress.csv in RUNDIR/rheology)
    std::fs::create_dir_all(base.join("partial_s1/rheology")).unwrap();
    std::fs::write(
        base.join("partial_s1/rheology/stress.csv"),
        "direction,strain,sigma_xy\n+x,0,0\n+x,0.005,0.01\n-x,0,0\n-x,-0.005,-0.012\n",
    )
    .unwrap();
    run_ok(&["report", base.to_str().unwrap(), "--snapshots", "2"]);
    let md = std::fs::read_to_string(base.join("report/comparison.md")).unwrap();

    let row = |what: &str| -> Vec<String> {
        let line =
            md.lines().find(|l| l.starts_with(&format!("| {what}"))).unwrap_or_else(|| panic!("no row {what}:\n{md}"));
        line.split(" | ").map(|c| c.trim_matches(|ch| ch == '|' || ch == ' ').to_string()).collect()
    };
    let header = md.lines().find(|l| l.starts_with("| observable")).unwrap();
    assert!(
        header.contains("partial Re 0.1 (2 seeds)")
            && header.contains("whole Re 0.1 (1 seed)")
            && header.contains("colloidal gel (1 seed)"),
        "{header}"
    );
    // columns: observable, paper, partial, whole, colloidal gel (the order of the groups)
    let perc = row("Percolation omega t");
    assert_eq!(perc[2], "0.5 (0.5-0.5)", "{perc:?}");
    assert_eq!(perc[3], "none by omega t = 1.0: N_lc/N 0.333, bonds per sphere 0.167", "{perc:?}");
    assert_eq!(perc[4], "none by t / t_B = 1.0: N_lc/N 0.333, bonds per sphere 0.167", "{perc:?}");
    let mono = row("Monomers (Z = 0) at the end");
    assert_eq!((mono[2].as_str(), mono[3].as_str()), ("0.333 (0.333-0.333)", "0.667"), "{mono:?}");
    let g = row("Shear modulus G+ / G-");
    assert_eq!(g[2], "2.0000 / 2.4000", "{g:?}");
    assert_eq!(g[3], "no gel sheared (no percolated run)", "{g:?}");
    let wall = row("Run length reached");
    assert_eq!(wall[2], "1.0 (1.0-1.0); 42 (42-42) s", "{wall:?}");
    // whole did not percolate: its structure beside partial's at its bonds per sphere (1/6)
    assert!(
        md.contains("### At equal bonds per sphere: whole Re 0.1 (1 seed) at its end (0.167 bonds per sphere)"),
        "{md}"
    );
    // the figures overlay the groups, one series each
    let csv = std::fs::read_to_string(base.join("report/largest_fraction.csv")).unwrap();
    for label in ["partial Re 0.1 (2 seeds)", "whole Re 0.1 (1 seed)"] {
        assert!(csv.contains(&format!("\"{label}\",1,")), "{label} not in\n{csv}");
    }
    assert!(csv.contains("\"partial Re 0.1 (2 seeds)\",0.5,0.6666666666666666"), "{csv}");
    for png in ["largest_fraction", "msd", "bond_angles", "structure_factor", "monomer_fraction"] {
        assert_eq!(&std::fs::read(base.join(format!("report/{png}.png"))).unwrap()[1..4], b"PNG", "{png}");
    }
}

/// Options out of range are refused with the option and what is allowed, before anything is
/// allocated; a run directory stands for its particles.dump; a non-number in any dump column is
/// an error naming the column.
#[test]
fn nonsense_options_are_refused_with_the_option_named() {
    let dir = tmp("cli_ranges");
    synthetic_run(&dir, 64, 3);
    let dump = dir.join("particles.dump").to_string_lossy().to_string();
    let map = dir.join("m.csv").to_string_lossy().to_string();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["gr", &dump, "--dr", "1e-12"], "--rmax 10 and --dr 0.000000000001 make a histogram of 1.000e13 cells"),
        (vec!["gr", &dump, "--map", &map, "--map-bin", "1e-7"], "--map-rmax 5 and --map-bin 0.0000001 make a map of"),
        (vec!["sk", &dump, "--kmax", "1e5"], "--kmax 100000 in a "),
        (vec!["frames", &dump, "--bond-gap=-1"], "--bond-gap -1 must be at least 0 and below 1"),
        (vec!["frames", &dump, "--every", "0"], "--every 0 must be at least 1"),
        (vec!["gaps", &dump, "--close", "0"], "--close 0 must be positive"),
        (vec!["gaps", &dump, "--reach=-1"], "--reach -1 must be positive"),
        (vec!["msd", &dump, "--omega", "0"], "--omega 0 must be positive"),
        (vec!["msd", &dump, "--omega=-1"], "--omega -1 must be positive"),
        (vec!["msd", &dump, "--origins", "0"], "--origins 0 must be at least 1"),
        (vec!["report", dir.to_str().unwrap(), "--snapshots", "0"], "--snapshots 0 must be at least 1"),
        (vec!["report", dir.to_str().unwrap(), "--bond-gap=-5"], "--bond-gap -5 must be at least 0"),
        (vec!["bond-angles", &dump, "--bins", "1000000000"], "--bins 1000000000 make a histogram"),
    ];
    for (args, msg) in cases {
        let o = bin().args(&args).output().unwrap();
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {e}");
        assert!(e.contains(msg), "{args:?}: no '{msg}' in {e}");
    }
    // a run directory for a dump: its particles.dump
    assert_eq!(run_ok(&["frames", dir.to_str().unwrap()]), run_ok(&["frames", &dump]));
    let empty = tmp("cli_ranges_empty");
    let o = bin().args(["frames", empty.to_str().unwrap()]).output().unwrap();
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("is a directory without particles.dump[.gz]: pass the dump file")
    );
    // a word where a number belongs, in a column no subcommand reads
    let text = std::fs::read_to_string(&dump).unwrap();
    let first_atom = text.lines().position(|l| l.starts_with("ITEM: ATOMS")).unwrap() + 1;
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let mut w: Vec<String> = lines[first_atom].split_whitespace().map(String::from).collect();
    w[4] = "abc".into(); // z
    lines[first_atom] = w.join(" ");
    let bad = dir.join("bad.dump");
    std::fs::write(&bad, lines.join("\n") + "\n").unwrap();
    let o = bin().args(["frames", bad.to_str().unwrap()]).output().unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains(&format!("bad.dump line {}: bad number 'abc' in column 'z'", first_atom + 1)), "{e}");
}

#[test]
fn shear_log_fits_the_thermo_curve_of_a_log_in_its_strain_window() {
    // a LIGGGHTS-like log (shear.in's thermo: step v_strain_now v_sigma), a warning inside the
    // table: sigma = 5 gamma + 0.1 up to gamma = 0.02, then falling (bonds break)
    let dir = tmp("cli_shear_log");
    // (LIGGGHTS 3.8 labels v_strain_now "strain_n" and v_sigma "sigma")
    let mut s = String::from("LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0)\n    Step       strain_n          sigma \n");
    for k in 0..=40 {
        let g = 0.001 * k as f64;
        let sigma = if g <= 0.02 { 5.0 * g + 0.1 } else { 0.2 - 2.0 * (g - 0.02) };
        if k == 3 {
            s += "WARNING: something (../x.cpp:1)\n";
        }
        s += &format!("{} {g} {sigma}\n", 100 * k);
    }
    s += "Loop time of 1.5 on 1 procs for 4000 steps with 400 atoms\n";
    let log = dir.join("shear_run_mu0.log");
    std::fs::write(&log, s).unwrap();
    let out = run_ok(&["shear-log", log.to_str().unwrap()]);
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("run,G,intercept,points,peak_sigma,strain_at_peak"));
    let w: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(w[0], "shear_run_mu0");
    let num = |i: usize| w[i].parse::<f64>().unwrap();
    assert!((num(1) - 5.0).abs() < 1e-9 && (num(2) - 0.1).abs() < 1e-9, "{out}");
    assert_eq!(w[3], "9", "strains 0.003 to 0.011: {out}");
    assert!((num(4) - 0.2).abs() < 1e-12 && (num(5) - 0.02).abs() < 1e-12, "{out}");
    // a log without the columns, and an empty window, are errors that say so
    let o = bin().args(["shear-log", log.to_str().unwrap(), "--stress", "v_nope"]).output().unwrap();
    assert!(String::from_utf8_lossy(&o.stderr).contains("no thermo table with columns v_strain_now and v_nope"));
    let o = bin()
        .args(["shear-log", log.to_str().unwrap(), "--min-strain", "0.5", "--max-strain", "0.6"])
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&o.stderr).contains("fewer than 2 distinct strains"), "{o:?}");
}
