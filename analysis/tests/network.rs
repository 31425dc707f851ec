//! Bond network on configurations with known answers.

mod common;
use common::*;
use spinner_analysis::network::{chirality::chirality, stats, BondGraph, Clusters};

const GAP: f64 = 0.01;

#[test]
fn triangular_lattice_has_z6_and_no_monomers() {
    let f = triangular(20, 24);
    let s = stats::frame_stats(&f, GAP);
    let n = 20 * 24;
    assert_eq!(s.n_atoms, n);
    assert_eq!(s.n_bonds, 3 * n, "each sphere has 6 bonds, each bond counted once");
    assert!((s.mean_z - 6.0).abs() < 1e-12);
    assert_eq!(s.monomer_fraction, 0.0);
    assert_eq!(s.branching_fraction, 1.0);
    assert_eq!(s.n_clusters, 1);
    assert_eq!(s.largest_fraction, 1.0);
    assert!(s.percolates, "the lattice spans the periodic box");
    // E - V + C on the torus: 3N - N + 1 (the two wrapping cycles included).
    assert_eq!(s.loops, 2 * n + 1);
    assert!((s.cycle_rank - (2 * n + 1) as f64 / n as f64).abs() < 1e-12);
}

#[test]
fn ring_has_one_loop_and_no_branching_point() {
    let f = frame(ring(12, [10.0, 10.0]), [20.0, 20.0]);
    let s = stats::frame_stats(&f, GAP);
    assert_eq!((s.n_bonds, s.n_clusters, s.loops), (12, 1, 1));
    assert_eq!(s.branching_fraction, 0.0);
    assert!(!s.percolates);
    assert!((s.mean_z - 2.0).abs() < 1e-12);
    assert!(s.chirality.abs() < 1e-12, "a ring is achiral: {}", s.chirality);
}

#[test]
fn theta_graph_has_two_loops_and_two_branching_points() {
    // A ring of 12 with a chain of 3 spheres along the diameter from sphere 0 to sphere 6.
    let mut p = ring(12, [10.0, 10.0]);
    let r = p[0][0] - 10.0;
    for k in 1..=3 {
        p.push([10.0 + r - 2.0 * r * k as f64 / 4.0, 10.0]);
    }
    let f = frame(p, [20.0, 20.0]);
    let s = stats::frame_stats(&f, GAP);
    assert_eq!(s.n_bonds, 16);
    assert_eq!(s.loops, 2);
    assert!((s.branching_fraction - 2.0 / 15.0).abs() < 1e-12);
    assert!(!s.percolates);
}

#[test]
fn wrapping_chain_percolates_with_one_loop() {
    let n = 10;
    let p: Vec<[f64; 2]> = (0..n).map(|k| [k as f64 + 0.3, 2.0 + 0.1 * (k as f64 * 0.5).sin() * 0.0]).collect();
    let f = frame(p, [n as f64, 8.0]);
    let s = stats::frame_stats(&f, GAP);
    assert_eq!((s.n_bonds, s.n_clusters, s.loops), (n, 1, 1));
    assert!(s.percolates);
    assert_eq!(stats::FrameStats { ..s.clone() }.csv_row().split(',').nth(5), Some("1"));
}

#[test]
fn chain_that_does_not_wrap_does_not_percolate() {
    let n = 10;
    // Starts near the box edge so that the chain crosses the periodic boundary without wrapping.
    let p: Vec<[f64; 2]> = (0..n).map(|k| [(k as f64 + 6.5) % 12.0, 2.0]).collect();
    let f = frame(p, [12.0, 8.0]);
    let s = stats::frame_stats(&f, GAP);
    assert_eq!((s.n_bonds, s.n_clusters, s.loops), (n - 1, 1, 0));
    assert!(!s.percolates);
    assert!(s.chirality.abs() < 1e-12, "a straight chain is achiral: {}", s.chirality);
}

#[test]
fn s_shaped_spiral_and_mirror_image_have_opposite_chirality() {
    let p = s_shape(6, 0.4, [20.0, 20.0]);
    let a = stats::frame_stats(&frame(p.clone(), [40.0, 40.0]), GAP);
    let b = stats::frame_stats(&frame(mirror_x(&p, 20.0), [40.0, 40.0]), GAP);
    assert_eq!(a.n_bonds, 13);
    assert_eq!(a.loops, 0);
    assert!(a.chirality.abs() > 0.05, "an S-shaped cluster is chiral: {}", a.chirality);
    assert!((a.chirality + b.chirality).abs() < 1e-12, "mirror image: {} vs {}", a.chirality, b.chirality);
    eprintln!("chirality: S shape {}, mirror image {}", a.chirality, b.chirality);
    // Across the periodic boundary the unwrapped cluster gives the same value.
    let shifted: Vec<[f64; 2]> = p.iter().map(|q| [(q[0] + 22.0) % 40.0, (q[1] + 30.0) % 40.0]).collect();
    let c = stats::frame_stats(&frame(shifted, [40.0, 40.0]), GAP);
    assert!((a.chirality - c.chirality).abs() < 1e-9);
}

#[test]
fn bond_gap_sets_which_pairs_bond() {
    // Two spheres with surface gap 0.02: bonded at --bond-gap 0.03, not at 0.01.
    let f = frame(vec![[1.0, 1.0], [2.02, 1.0]], [10.0, 10.0]);
    assert_eq!(BondGraph::build(&f, 0.01).bonds.len(), 0);
    assert_eq!(BondGraph::build(&f, 0.03).bonds.len(), 1);
}

#[test]
fn clusters_count_and_sizes() {
    let mut p = ring(12, [10.0, 10.0]);
    p.extend([[1.0, 1.0], [2.0, 1.0], [1.0, 18.0]]);
    let f = frame(p, [20.0, 20.0]);
    let g = BondGraph::build(&f, GAP);
    let cl = Clusters::find(&f, &g);
    assert_eq!(cl.size_histogram(), vec![(1, 1), (2, 1), (12, 1)]);
    let (c, bonds) = chirality(&g, &cl, &f.radius);
    assert_eq!(bonds, 12, "only clusters of 3 or more count");
    assert!(c.abs() < 1e-12);
}

#[test]
fn bond_angles_of_the_lattice_and_the_ring() {
    use spinner_analysis::network::angles::{angle_density, bond_angles_deg};
    // Six bonds per sphere: 15 pairs, 6 at 60 deg, 6 at 120 deg, 3 at 180 deg.
    let f = triangular(12, 14);
    let a = bond_angles_deg(&BondGraph::build(&f, GAP));
    assert_eq!(a.len(), 15 * f.len());
    for (theta, share) in [(60.0, 6.0 / 15.0), (120.0, 6.0 / 15.0), (180.0, 3.0 / 15.0)] {
        let c = a.iter().filter(|&&x| (x - theta).abs() < 1e-6).count();
        assert_eq!(c as f64, share * a.len() as f64, "angles at {theta}");
    }
    let d = angle_density(&a, 90);
    let total: f64 = d.iter().map(|p| p.1 * 2.0).sum();
    assert!((total - 1.0).abs() < 1e-12, "density integrates to 1");
    // A ring of 12: every interior angle is 150 deg.
    let r = frame(ring(12, [10.0, 10.0]), [20.0, 20.0]);
    let a = bond_angles_deg(&BondGraph::build(&r, GAP));
    assert_eq!(a.len(), 12);
    assert!(a.iter().all(|&x| (x - 150.0).abs() < 1e-9));
}

#[test]
fn cell_list_finds_the_same_pairs_as_all_pairs() {
    use spinner_analysis::geometry::{pairs_within, PeriodicBox};
    let mut rng = Rng(9);
    let bx = PeriodicBox::new([-3.0, 2.0], [12.0, 9.5]);
    let p: Vec<[f64; 2]> = (0..600).map(|_| [-3.0 + 12.0 * rng.next(), 2.0 + 9.5 * rng.next()]).collect();
    let mut fast = Vec::new();
    pairs_within(&bx, &p, 1.3, |i, j, d, _| fast.push((i, j, d)));
    fast.sort_by_key(|a| (a.0, a.1));
    let mut slow = Vec::new();
    for i in 0..p.len() {
        for j in i + 1..p.len() {
            let d = bx.delta(p[i], p[j]);
            if d[0] * d[0] + d[1] * d[1] < 1.3 * 1.3 {
                slow.push((i, j, d));
            }
        }
    }
    assert!(slow.len() > 1000);
    assert_eq!(fast.len(), slow.len());
    for (a, b) in fast.iter().zip(&slow) {
        assert_eq!((a.0, a.1), (b.0, b.1));
        assert!((a.2[0] - b.2[0]).abs() < 1e-12 && (a.2[1] - b.2[1]).abs() < 1e-12);
    }
}
