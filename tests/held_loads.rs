//! `held_loads` through LAMMPS: `whole` is the default to the bit; `partial` on a virtual grid
//! gives the same run on 1 and 2 ranks, and is `whole` to the bit for a sphere that no block edge
//! or periodic boundary cuts; a spinner cut by a periodic boundary drifts under its held part
//! alone; bad grids are refused.

mod common;
use common::*;

/// Spinners of diameter 1 (density 10) at z = 0.5 in a 6 x 6 x 3 box (24 x 24 x 12 nodes),
/// dx = 0.25, tau = 0.68, nevery 10; only the fix moves them, in the plane.
fn input(atoms: &[[f64; 2]], keywords: &str, procs: &str, steps: usize) -> String {
    let mut s = format!(
        "units lj\natom_style sphere\natom_modify map array\nboundary p p f\ncomm_modify vel yes cutoff 1.5\n\
         {procs}\nregion box block 0 6 0 6 0 3\ncreate_box 1 box\n"
    );
    for a in atoms {
        s.push_str(&format!("create_atoms 1 single {} {} 0.5\n", a[0], a[1]));
    }
    s.push_str("set type 1 diameter 1.0 density 10.0\npair_style zero 1.0\npair_coeff * *\nfix nve all nve/sphere\n");
    s.push_str(&format!(
        "fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 nevery 10 torque 0 0 -0.41 {keywords}\n"
    ));
    s.push_str("fix plane all setforce NULL NULL 0.0\ncompute omz all property/atom omegaz\n");
    let mut cols = String::from("thermo_style custom step f_hydro[9]");
    for i in 1..=atoms.len() {
        s.push_str(&format!(
            "variable x{i} equal x[{i}]\nvariable y{i} equal y[{i}]\nvariable w{i} equal c_omz[{i}]\n"
        ));
        cols.push_str(&format!(" v_x{i} v_y{i} v_w{i}"));
    }
    s.push_str(&format!("{cols}\nthermo 50\nthermo_modify format float %.17g\ntimestep 0.000375\nrun {steps}\n"));
    s
}

fn rows(name: &str, np: usize, input: &str) -> Vec<Vec<f64>> {
    let run = run_lammps(&scratch(name), np, input, &[]);
    assert!(run.ok, "{name}: {}", run.text);
    thermo(&run.log)
}

/// Spheres across the periodic edges, across the blocks' edges at x, y = 3 and inside blocks.
const ATOMS: [[f64; 2]; 5] = [[0.3, 2.0], [2.9, 1.2], [4.5, 3.1], [1.5, 4.6], [4.6, 4.4]];

#[test]
fn whole_is_the_default_bitwise() {
    let default = run_lammps(&scratch("held_default"), 0, &input(&ATOMS, "", "", 200), &[]);
    let whole = run_lammps(&scratch("held_whole"), 0, &input(&ATOMS, "held_loads whole", "", 200), &[]);
    assert!(default.ok && whole.ok, "{}\n{}", default.text, whole.text);
    assert_eq!(thermo(&default.log), thermo(&whole.log));
}

/// A lone spinner in the middle of block (0, 0) of a 2 x 2 grid, far from every edge: the
/// same run as `whole`, bit for bit (and with the ranks' sub-domains on one rank, where only a
/// periodic boundary could cut it).
#[test]
fn a_sphere_no_edge_cuts_holds_its_whole_load() {
    let atom = [[1.5, 1.5]];
    let whole = rows("held_lone_whole", 0, &input(&atom, "", "", 300));
    for (name, keywords) in [("held_lone_grid", "held_loads partial 2 2"), ("held_lone_ranks", "held_loads partial")] {
        assert_eq!(whole, rows(name, 0, &input(&atom, keywords, "", 300)), "{keywords}");
    }
}

/// On a virtual 2 x 2 grid the run does not depend on the ranks: 1 rank and 2 ranks split
/// along x or y agree to round-off. And partial is not whole: the cut spinners drift.
#[test]
fn virtual_grid_runs_agree_on_one_and_two_ranks() {
    let keywords = "held_loads partial 2 2";
    let one = rows("held_grid1", 0, &input(&ATOMS, keywords, "", 600));
    let x_split = rows("held_grid2x", 2, &input(&ATOMS, keywords, "processors 2 1 1", 600));
    let y_split = rows("held_grid2y", 2, &input(&ATOMS, keywords, "processors 1 2 1", 600));
    assert_eq!(one.len(), 13);
    for other in [&x_split, &y_split] {
        assert_same_trajectories(&one, other, 3);
    }
    let whole = rows("held_grid_whole", 0, &input(&ATOMS, "", "", 600));
    let (p, w) = (&one[one.len() - 1], &whole[whole.len() - 1]);
    // sphere 2 at (2.9, 1.2) straddles x = 3: it drifts under its held half (measured 5.8e-4 in
    // 600 steps, where with whole loads it moved 2.4e-5, carried by its neighbours)
    let drift = (p[5] - w[5]).hypot(p[6] - w[6]);
    let moved = (w[5] - whole[0][5]).hypot(w[6] - whole[0][6]);
    assert!(drift > 2e-4 && drift > 10.0 * moved, "sphere 2: {drift} apart, {moved} moved with whole loads");
}

/// With the ranks' sub-domains, a spinner across the periodic edge x = 0 holds only the part
/// of its owned entry between LB steps, even on one rank: it drifts, where with whole loads it
/// barely moves (its image's part reaches it on LB steps only).
#[test]
fn a_spinner_across_a_periodic_edge_drifts_under_its_held_part() {
    let atom = [[0.1, 3.0]];
    let whole = run_lammps(&scratch("held_edge_whole"), 0, &input(&atom, "", "", 600), &[]);
    let partial = run_lammps(&scratch("held_edge_partial"), 0, &input(&atom, "held_loads partial", "", 600), &[]);
    assert!(whole.ok && partial.ok, "{}\n{}", whole.text, partial.text);
    // the setup table says which, and partial warns once that it is a control
    let warning = "WARNING: fix lb/spinner: held_loads partial: between LB updates";
    assert!(whole.log.contains("loads held between LB updates") && whole.log.contains("whole (keyword held_loads)"));
    assert!(!whole.text.contains(warning));
    assert!(partial.log.contains("partial: the ranks' sub-domains (keyword held_loads)"));
    assert_eq!(partial.log.matches(warning).count(), 1, "{}", partial.log);
    let (whole, partial) = (thermo(&whole.log), thermo(&partial.log));
    let start = &whole[0];
    let (w, p) = (&whole[whole.len() - 1], &partial[partial.len() - 1]);
    let moved = |r: &Vec<f64>| (r[2] - start[2]).hypot(r[3] - start[3]);
    // measured in 600 steps: 7.5e-6 (the lattice's anisotropy), 5.8e-4
    assert!(moved(w) < 2e-5, "whole: moved {}", moved(w));
    assert!(moved(p) > 2e-4 && moved(p) > 20.0 * moved(w), "partial: moved {}, whole {}", moved(p), moved(w));
    // both spin up alike: the torque is held whole either way up to the cut
    assert!(w[4] < -1e-2 && p[4] < -1e-2, "spin {} and {}", w[4], p[4]);
}

#[test]
fn a_grid_that_cuts_lattice_planes_is_refused() {
    let run = run_lammps(&scratch("held_bad_grid"), 0, &input(&ATOMS, "held_loads partial 5 2", "", 10), &[]);
    assert!(!run.ok);
    assert!(run.text.contains("held_loads partial 5 2: the lattice has 24 x 24 nodes along x and y"), "{}", run.text);
}
