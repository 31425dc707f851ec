//! Runs that must stop with a clear error, or be made right (issue "Reliability"): run splits,
//! restarts that do not fit or are corrupt, boxes and timesteps that change, a second fix, an
//! unstable fluid (on 1 and 2 ranks, all ranks stopping together), spheres through a wall, and
//! the memory a restart write takes per rank.

mod common;
use common::*;
use std::process::Command;

/// Spheres of diameter 1 (density 10) at z = 0.5 in an L x L x 3 box with the paper's lattice
/// (dx = 0.25, tau = 0.68), moved only by the fix; `fix_extra` is appended to the fix line.
fn lb_input(l: f64, atoms: &[[f64; 3]], fix_extra: &str, body: &str) -> String {
    let mut s = format!(
        "units lj\natom_style sphere\natom_modify map array\nboundary p p f\ncomm_modify vel yes cutoff 1.5\n\
         region box block 0 {l} 0 {l} 0 3\ncreate_box 1 box\n"
    );
    for a in atoms {
        s.push_str(&format!("create_atoms 1 single {} {} {}\n", a[0], a[1], a[2]));
    }
    s.push_str(&format!(
        "set type 1 diameter 1.0 density 10.0\npair_style zero 1.0\npair_coeff * *\nfix nve all nve/sphere\n\
         fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 nevery 10 torque 0 0 -0.41 {fix_extra}\n\
         fix plane all setforce NULL NULL 0.0\ncompute omz all property/atom omegaz\n\
         variable x1 equal x[1]\nvariable u2 equal vy[2]\nvariable w1 equal c_omz[1]\n\
         thermo_style custom step v_x1 v_u2 v_w1 f_hydro[1] f_hydro[9]\nthermo_modify format float %.17g\n\
         timestep 0.000375\n{body}\n"
    ));
    s
}

const TWO: [[f64; 3]; 2] = [[1.2, 3.0, 0.5], [4.1, 1.9, 0.5]];

fn fails_with(name: &str, np: usize, input: &str, needle: &str) -> Run {
    let run = run_lammps(&scratch(name), np, input, &[]);
    assert!(!run.ok, "{name}: the run should fail\n{}", run.text);
    assert!(run.code.is_some(), "{name}: killed by a signal\n{}", run.text);
    let line = run.text.lines().find(|l| l.contains("ERROR")).unwrap_or("");
    assert!(line.contains(needle), "{name}: the error should contain '{needle}', got '{line}'\n{}", run.text);
    run
}

/// `run 5` sixty times takes exactly the LB steps of `run 300`: the same trajectory, bitwise.
#[test]
fn sixty_short_runs_equal_one_long_run() {
    let whole = run_lammps(&scratch("split_whole"), 0, &lb_input(6.0, &TWO, "", "thermo 300\nrun 300"), &[]);
    assert!(whole.ok, "{}", whole.text);
    let split = run_lammps(
        &scratch("split_sixty"),
        0,
        &lb_input(6.0, &TWO, "", "thermo 5\nrun 5 every 5 NULL\nrun 295 every 5 NULL"),
        &[],
    );
    // `run N every M NULL` runs N steps as N/M runs of M steps, each with its own setup
    assert!(split.ok, "{}", split.text);
    let a = thermo(&whole.log);
    let b = thermo(&split.log);
    let (end_a, end_b) = (a.last().unwrap(), b.last().unwrap());
    assert_eq!(end_a[0], 300.0);
    assert_eq!(end_b[0], 300.0);
    assert_eq!(split.log.matches("Loop time of").count(), 60, "{}", split.log);
    assert_eq!(end_a, end_b, "run 300 vs 60 x run 5");
}

#[test]
fn a_second_fix_and_duplicate_or_overflowing_keywords_are_refused() {
    let two = lb_input(6.0, &TWO, "", "fix hydro2 all lb/spinner dx 0.25 density 1 viscosity 1\nrun 10");
    fails_with("two_fixes", 0, &two, "Only one fix lb/spinner");
    fails_with("duplicate", 0, &lb_input(6.0, &TWO, "nevery 5", "run 10"), "keyword nevery is given twice");
    let wrap = lb_input(6.0, &TWO, "", "run 10").replace("nevery 10", "nevery 4294967297");
    fails_with("nevery_wrap", 0, &wrap, "nevery must be an integer from 1 to 2147483647, got 4294967297");
    let huge = lb_input(6.0, &TWO, "", "run 10").replace("dx 0.25", "dx 1e300");
    fails_with("huge_dx", 0, &huge, "2 dx = 2e+300");
    fails_with("slice_outside", 0, &lb_input(6.0, &TWO, "output 10 s 5.0", "run 10"), "output height Z = 5 is outside");
}

#[test]
fn boxes_and_timesteps_that_change_are_refused() {
    let between = lb_input(6.0, &TWO, "", "run 10\nchange_box all x final 0 6.5\nrun 10");
    fails_with("change_box", 0, &between, "box that changed between runs");
    let during = lb_input(6.0, &TWO, "", "fix grow all deform 1 x final 0 6.5\nrun 20");
    fails_with("deform", 0, &during, "box that changes during a run");
    let dt =
        lb_input(6.0, &TWO, "", "fix adapt all dt/reset 1 1e-5 1e-3 0.001 units box\nvelocity all set 1 0 0\nrun 20");
    fails_with("dt_reset", 0, &dt, "timestep that changes during a run");
    let timestep = lb_input(6.0, &TWO, "", "run 10\ntimestep 0.0005\nrun 10");
    fails_with("timestep", 0, &timestep, "LB time step nevery * dt changed");
}

/// A spinner driven far past what the lattice can carry: every rank stops at the same step
/// with the node and its value, on 1 rank and on 2 (no hang).
#[test]
fn an_unstable_fluid_stops_every_rank_with_the_node() {
    let input = lb_input(6.0, &TWO, "", "thermo 100\nrun 4000").replace("torque 0 0 -0.41", "torque 0 0 -2e5");
    let one = fails_with("unstable_1", 0, &input, "fluid is unstable at step");
    let two = fails_with("unstable_2", 2, &input, "fluid is unstable at step");
    for run in [&one, &two] {
        let line = run.text.lines().find(|l| l.contains("ERROR")).unwrap();
        assert!(line.contains("node (i, j, k) = (") && line.contains("Mach"), "{line}");
        assert!(!line.contains("on proc"), "all ranks stop together (error->all): {line}");
    }
    let step = |run: &Run| {
        let line = run.text.lines().find(|l| l.contains("ERROR")).unwrap().to_string();
        line.split("at step ").nth(1).unwrap().split(':').next().unwrap().to_string()
    };
    assert_eq!(step(&one), step(&two), "1 and 2 ranks stop at the same step");
}

#[test]
fn a_sphere_through_a_wall_is_reported_once() {
    let run = run_lammps(&scratch("wall"), 0, &lb_input(6.0, &[[1.2, 3.0, 0.3], [4.0, 2.0, 0.5]], "", "run 30"), &[]);
    assert!(run.ok, "{}", run.text);
    let warnings: Vec<&str> = run.stdout.lines().filter(|l| l.contains("overlaps the wall")).collect();
    assert_eq!(warnings.len(), 1, "{}", run.stdout);
    assert!(
        warnings[0].contains("sphere 1 overlaps the wall at zlo = 0 (centre z = 0.3, radius 0.5)"),
        "{}",
        warnings[0]
    );
    // on 2 ranks, each with a sphere through the wall: still one warning, the lowest rank's
    let both = [[1.2, 3.0, 0.3], [4.0, 2.0, 0.4]];
    let run = run_lammps(&scratch("wall_np2"), 2, &lb_input(6.0, &both, "", "run 30"), &[]);
    assert!(run.ok, "{}", run.text);
    assert_eq!(run.stdout.lines().filter(|l| l.contains("overlaps the wall")).count(), 1, "{}", run.stdout);
}

#[test]
fn memory_usage_includes_the_fluid() {
    let mbytes = |run: &Run| -> f64 {
        let line = run.log.lines().find(|l| l.contains("Per MPI rank memory allocation")).unwrap();
        line.split('=').nth(1).unwrap().split_whitespace().next().unwrap().parse().unwrap()
    };
    let lb = run_lammps(&scratch("memory_lb"), 0, &lb_input(6.0, &TWO, "", "run 10"), &[]);
    let drag = lb_input(6.0, &TWO, "model drag 1 1", "run 10");
    let drag = run_lammps(&scratch("memory_drag"), 0, &drag, &[]);
    assert!(lb.ok && drag.ok, "{}\n{}", lb.text, drag.text);
    // two population grids of 26 x 26 x 12 nodes (halo included), 19 doubles each
    let fluid = 2.0 * 19.0 * 8.0 * (26.0 * 26.0 * 12.0) / 1048576.0;
    let extra = mbytes(&lb) - mbytes(&drag);
    assert!(extra >= fluid && extra < 1.5 * fluid, "memory of lb - drag = {extra} MB, fluid {fluid} MB");
}

/// Write a restart of the two-sphere run, then read it back with `edit` applied to the file's
/// bytes; returns the second run.
fn read_back(name: &str, edit: &dyn Fn(&mut Vec<u8>, usize)) -> Run {
    let dir = scratch(name);
    let first = lb_input(6.0, &TWO, "", "run 20\nwrite_restart state.restart");
    let run1 = run_lammps(&dir, 0, &first, &[]);
    assert!(run1.ok, "{}", run1.text);
    let path = dir.join("state.restart");
    let mut bytes = std::fs::read(&path).unwrap();
    let magic = 7_041_979.002f64.to_le_bytes();
    let at = bytes.windows(8).position(|w| w == magic).expect("the fix's record in the restart file");
    edit(&mut bytes, at);
    std::fs::write(&path, &bytes).unwrap();
    let second = "read_restart state.restart\ncomm_modify vel yes cutoff 1.5\npair_style zero 1.0\npair_coeff * *\n\
                  fix nve all nve/sphere\n\
                  fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 nevery 10 torque 0 0 -0.41\n\
                  timestep 0.000375\nrun 10\n";
    run_lammps(&dir, 0, second, &[])
}

fn put(bytes: &mut [u8], at: usize, value: f64) {
    bytes[at..at + 8].copy_from_slice(&value.to_le_bytes());
}

#[test]
fn restarts_that_do_not_fit_or_are_corrupt_are_refused() {
    let intact = read_back("restart_intact", &|_, _| {});
    assert!(intact.ok, "{}", intact.text);
    type Edit = Box<dyn Fn(&mut Vec<u8>, usize)>;
    let cases: Vec<(&str, Edit, &str)> = vec![
        ("count", Box::new(|b, at| put(b, at + 3 * 8, 12345.0)), "record length 12345"),
        ("negative", Box::new(|b, at| put(b, at + 3 * 8, -8.0)), "record length = -8"),
        ("lattice", Box::new(|b, at| put(b, at + 6 * 8, 1e9)), "does not fit this lattice"),
        (
            "random",
            Box::new(|b, at| {
                let mut state = 0x2545_f491_4f6c_dd1du64;
                for byte in &mut b[at + 8..at + 80] {
                    state ^= state << 13;
                    state ^= state >> 7;
                    state ^= state << 17;
                    *byte = state as u8;
                }
            }),
            "the fix's record in the restart file is corrupt (format version",
        ),
        ("nan", Box::new(|b, at| put(b, at + 500 * 8, f64::NAN)), "population that is NaN"),
        (
            "bit_flip",
            Box::new(|b, at| {
                b[at + 900 * 8] ^= 1;
            }),
            "fails its checksum",
        ),
        (
            "truncated",
            Box::new(|b, at| {
                b.truncate(at + 2000 * 8);
            }),
            // LAMMPS reads the fix's record before the fix sees it, and stops
            "Unexpected end of file while reading file",
        ),
    ];
    for (name, edit, needle) in cases {
        let run = read_back(&format!("restart_{name}"), edit.as_ref());
        assert!(!run.ok, "{name}: the run should fail\n{}", run.text);
        assert!(run.code.is_some(), "{name}: killed by a signal\n{}", run.text);
        assert!(!run.text.contains("panicked"), "{name}: a Rust panic\n{}", run.text);
        let line = run.text.lines().find(|l| l.contains("ERROR")).unwrap_or("");
        assert!(!line.is_empty() && line.contains(needle), "{name}: '{line}' should contain '{needle}'\n{}", run.text);
    }
    // the LB time step must be the one the fluid was written with
    let dir = scratch("restart_other_dt");
    let run1 = run_lammps(&dir, 0, &lb_input(6.0, &TWO, "", "run 20\nwrite_restart state.restart"), &[]);
    assert!(run1.ok, "{}", run1.text);
    let second = "read_restart state.restart\ncomm_modify vel yes cutoff 1.5\npair_style zero 1.0\npair_coeff * *\n\
                  fix nve all nve/sphere\n\
                  fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 nevery 5 torque 0 0 -0.41\nrun 10\n";
    let run2 = run_lammps(&dir, 0, second, &[]);
    assert!(!run2.ok && run2.text.contains("written with an LB time step of 0.00375"), "{}", run2.text);
    // another fluid density is refused; another viscosity (tau) is allowed, with a note
    let with_fluid = |density: &str, viscosity: &str| {
        second
            .replace("nevery 5", "nevery 10")
            .replace("density 1.0 viscosity 1.0", &format!("density {density} viscosity {viscosity}"))
    };
    let denser = run_lammps(&dir, 0, &with_fluid("2.0", "2.0"), &[]);
    assert!(!denser.ok, "{}", denser.text);
    assert!(
        denser.text.contains("restart: the fluid was written with density 1 but this fix has density 2"),
        "{}",
        denser.text
    );
    let thicker = run_lammps(&dir, 0, &with_fluid("1.0", "1.5"), &[]);
    assert!(thicker.ok, "{}", thicker.text);
    let note = "WARNING: fix lb/spinner: restart: the viscosity changed: tau 0.68 when the fluid was written, 0.77 now";
    assert_eq!(thicker.log.matches(note).count(), 1, "{}", thicker.log);
    assert!(!run_lammps(&dir, 0, &with_fluid("1.0", "1.0"), &[]).text.contains("viscosity changed"));
}

/// Peak resident memory of each rank of `input` on 2 ranks (kB), from getrusage of a wrapper.
fn peak_rss_per_rank(name: &str, input: &str) -> Vec<u64> {
    let dir = scratch(name);
    std::fs::write(dir.join("in.test"), input).unwrap();
    // one write(2) per rank, so mpirun cannot interleave the two ranks' lines
    let wrapper = "import os, resource, subprocess, sys\n\
                   code = subprocess.run(sys.argv[1:]).returncode\n\
                   os.write(2, b'MAXRSS %d\\n' % resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)\n\
                   sys.exit(code)\n";
    let out = Command::new("mpirun")
        .args(["-np", "2", "--oversubscribe", "/usr/bin/python3", "-c", wrapper, lmp(), "-in", "in.test"])
        .args(["-log", "log.test", "-screen", "none"])
        .current_dir(&dir)
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        .env("RAYON_NUM_THREADS", "1")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    stderr.lines().filter_map(|l| l.strip_prefix("MAXRSS ")).map(|v| v.trim().parse().unwrap()).collect()
}

/// A restart write gathers the fluid plane by plane onto rank 0: no rank holds the global
/// lattice, so its peak memory grows by far less than the global populations.
#[test]
fn a_restart_write_keeps_each_rank_near_its_own_sub_grid() {
    let l = 48.0; // 192 x 192 x 12 nodes: 67 MB of populations in all
    let global_kb = 19.0 * 8.0 * 192.0 * 192.0 * 12.0 / 1024.0;
    let plain = peak_rss_per_rank("rss_plain", &lb_input(l, &TWO, "", "run 20"));
    let write = peak_rss_per_rank("rss_write", &lb_input(l, &TWO, "", "run 20\nwrite_restart state.restart"));
    assert_eq!(plain.len(), 2);
    assert_eq!(write.len(), 2);
    for (a, b) in plain.iter().zip(&write) {
        let extra = *b as f64 - *a as f64;
        assert!(
            extra < 0.25 * global_kb,
            "a restart write grew a rank by {extra} kB; the global populations are {global_kb} kB"
        );
    }
}

/// Every run ends with the fix's timing table: its phases, per LB update and per DEM step.
#[test]
fn a_run_ends_with_the_fix_timing_table() {
    for np in [0, 2] {
        let input = lb_input(6.0, &TWO, "lubrication 0.001 0.25", "run 40");
        let run = run_lammps(&scratch(&format!("timing_{np}")), np, &input, &[]);
        assert!(run.ok, "{}", run.text);
        assert!(
            run.log.contains("fix lb/spinner timing of this run (40 steps, 5 LB updates at nevery 10"),
            "{}",
            run.log
        );
        for phase in ["mapping", "halo exchange", "sweep", "forces", "fluid output", "lubrication", "held loads"] {
            assert!(run.log.lines().any(|l| l.trim_start().starts_with(phase)), "no '{phase}' row\n{}", run.log);
        }
        let lub = run.log.lines().find(|l| l.trim_start().starts_with("lubrication")).unwrap();
        assert!(lub.contains("ms per DEM step"), "{lub}");
    }
}

/// A sphere that `fix adapt` shrinks below 2 dx during a run stops every rank together, at the
/// first LB step after, with its tag and diameter (the setup check alone saw it at 1 d).
#[test]
fn a_sphere_shrunk_below_2_dx_during_a_run_stops_all_ranks() {
    let body = "variable dia equal 1.0-0.7*step/200\nfix shrink all adapt 10 atom diameter v_dia\nthermo 50\nrun 400";
    // fix adapt needs spheres of dynamic radius; 1 - 0.7 step / 200 falls below 0.5 after step 142
    let input = lb_input(6.0, &TWO, "", body).replace("atom_style sphere\n", "atom_style sphere 1\n");
    for np in [0, 2] {
        let run = fails_with(&format!("shrink_np{np}"), np, &input, "less than 2 dx = 0.5");
        assert!(run.text.contains("is 0.475 across at step 150, less than 2 dx"), "{}", run.text);
    }
}

/// The lattice is split over the ranks at the fix's first setup, along the sub-domains then
/// (so `balance` before the first run is followed). Sub-domains that move later would put
/// spheres where their rank has no fluid: `balance` between runs is refused at the next setup,
/// `fix balance` at the first coupling after it moves a cut, on every rank (no hang), and
/// `comm_style tiled` at init.
#[test]
fn load_balancing_that_moves_the_subdomains_is_refused() {
    let split = |body: &str, atoms: &[[f64; 3]]| {
        lb_input(6.0, atoms, "", body).replace("region box", "processors 2 1 1\nregion box")
    };
    let before = run_lammps(&scratch("balance_before"), 2, &split("balance 1.0 x 0.375\nrun 20", &TWO), &[]);
    assert!(before.ok, "balance before the first run is followed\n{}", before.text);
    fails_with(
        "balance_between",
        2,
        &split("run 10\nbalance 1.0 x 0.375\nrun 10", &TWO),
        "cannot follow sub-domains that moved since the fluid was built (balance, fix balance)",
    );
    // fix balance splits the two spheres at its setup (before the fix's: followed); then the
    // second crosses the cut, and fix balance moves the cut during the run
    let lopsided = [[1.2, 3.0, 0.5], [2.1, 1.9, 0.5]];
    let run = fails_with(
        "fix_balance",
        2,
        &split(
            "fix bal all balance 20 1.05 shift x 5 1.05\ngroup second id 2\nvelocity second set -10 0 0\nrun 300",
            &lopsided,
        ),
        "cannot follow sub-domains that moved at step ",
    );
    assert!(run.text.contains("balance before the fix's first run"), "{}", run.text);
    fails_with("tiled", 0, &lb_input(6.0, &TWO, "", "comm_style tiled\nrun 10"), "requires comm_style brick");
}

/// The fix's thermo totals after `delete_atoms` between runs: the setup line of the next run
/// at the same step sums the loads of the spheres that remain (the per-atom loads summed by
/// `compute reduce`), not the totals cached at that step before the deletion.
#[test]
fn thermo_totals_after_delete_atoms_are_the_remaining_spheres() {
    let body = "compute fsum all reduce sum f_hydro[1] f_hydro[6]\n\
                thermo_style custom step f_hydro[1] c_fsum[1] f_hydro[6] c_fsum[2]\n\
                thermo_modify format float %.17g\nthermo 10\nrun 20\n\
                group gone id 2\ndelete_atoms group gone\nrun 0";
    let run = run_lammps(&scratch("delete_totals"), 0, &lb_input(6.0, &TWO, "", body), &[]);
    assert!(run.ok, "{}", run.text);
    let rows = thermo(&run.log);
    let last = rows.last().expect("thermo rows");
    assert_eq!(last[0], 20.0);
    // one sphere left: the fix's total equals the per-atom sum, force and torque alike
    assert_eq!(last[1].to_bits(), last[2].to_bits(), "force total {} vs per-atom sum {}", last[1], last[2]);
    assert_eq!(last[3].to_bits(), last[4].to_bits(), "torque total {} vs per-atom sum {}", last[3], last[4]);
    let before = &rows[rows.len() - 2];
    assert!(before[3] != last[3], "the deleted sphere's torque is still in the total: {before:?} {last:?}");
}
