//! Mapping spheres onto the lattice: for each sphere, the nodes of this rank's interior it
//! covers, with its solid fraction. A pass of its own, before the sweep; the solid velocity of
//! a node is computed from the sphere where the sweep needs it.

use super::cells::{nearest_face2, ColumnCells};
use super::cut_cells::CutColumns;
use super::fraction::sampled_column_chords;
use super::momentum::cross;
use super::solid_field::{ask_for_covers, write_in_place};
use super::{MappingTimes, SolidField};
use crate::disjoint::Disjoint;
use crate::lattice::Grid;
use crate::memory::{prefetch_all, prefetch_bytes};
use std::cmp::Ordering::{Equal, Less};

#[cfg(test)]
use super::fraction::SAMPLES;

/// A sphere in lattice units: position from the global lattice origin (box lo), velocity in
/// dx per LB step, angular velocity in radians per LB step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LatticeSphere {
    pub centre: [f64; 3],
    pub radius: f64,
    pub velocity: [f64; 3],
    pub omega: [f64; 3],
}

impl LatticeSphere {
    /// The offset of `position` from the centre (the lever arm of a load there).
    #[inline(always)]
    pub fn lever(&self, position: [f64; 3]) -> [f64; 3] {
        let c = self.centre;
        [position[0] - c[0], position[1] - c[1], position[2] - c[2]]
    }

    /// Solid velocity u_s = v + omega x r at offset r from the centre.
    #[inline(always)]
    pub fn surface_velocity(&self, r: [f64; 3]) -> [f64; 3] {
        let (v, w) = (self.velocity, cross(self.omega, r));
        [v[0] + w[0], v[1] + w[1], v[2] + w[2]]
    }

    /// `surface_velocity` along a row of nodes at lever arms (r_x, `ry`, `rz`): the parts
    /// that do not depend on r_x formed once, `RowVelocity::at` giving the same bits.
    #[inline(always)]
    pub fn along_row(&self, ry: f64, rz: f64) -> RowVelocity {
        let (v, w) = (self.velocity, self.omega);
        // v + omega x r = (v_x + (w_y r_z - w_z r_y), v_y + (w_z r_x - w_x r_z), v_z + (w_x r_y - w_y r_x))
        RowVelocity {
            x: v[0] + (w[1] * rz - w[2] * ry),
            vy: v[1],
            vz: v[2],
            wy: w[1],
            wz: w[2],
            wx_rz: w[0] * rz,
            wx_ry: w[0] * ry,
        }
    }
}

/// A sphere's surface velocity along one row of the lattice (`LatticeSphere::along_row`).
#[derive(Clone, Copy, Debug, Default)]
pub struct RowVelocity {
    x: f64,
    vy: f64,
    vz: f64,
    wy: f64,
    wz: f64,
    wx_rz: f64,
    wx_ry: f64,
}

impl RowVelocity {
    /// The surface velocity at lever arm x component `rx`.
    #[inline(always)]
    pub fn at(&self, rx: f64) -> [f64; 3] {
        [self.x, self.vy + (self.wz * rx - self.wx_rz), self.vz + (self.wx_ry - self.wy * rx)]
    }
}

/// The lattice box a sphere can cover on this rank, as inclusive (first, last) node ranges
/// (halo counting) in x, y and z; None where it misses this rank's interior.
pub(super) fn node_box(grid: &Grid, s: &LatticeSphere) -> Option<[(usize, usize); 3]> {
    // local node x (halo counting) has global centre offset + x - 1/2
    let range = |k: usize, lo_local: usize, hi_local: usize| {
        let base = if k == 2 { grid.offset[k] as f64 + 0.5 } else { grid.offset[k] as f64 - 0.5 };
        let first = ((s.centre[k] - s.radius - 1.0 - base).floor().max(lo_local as f64)) as usize;
        let last = (s.centre[k] + s.radius + 1.0 - base).ceil();
        if last < lo_local as f64 {
            return (1, 0);
        }
        (first, (last as usize).min(hi_local))
    };
    let b = [range(0, 1, grid.n[0]), range(1, 1, grid.n[1]), range(2, 0, grid.n[2] - 1)];
    b.iter().all(|&(first, last)| first <= last).then_some(b)
}

/// One thread's scratch for `sphere_nodes`: the heights of a sphere's layers of nodes from its
/// centre, the node at the bottom layer of each column it covers, the fractions of those
/// columns' cells (column by column), and the chords and cut cells of the columns at hand.
struct BoxScratch {
    heights: Vec<f64>,
    bottoms: Vec<usize>,
    fractions: Vec<f64>,
    columns: CutColumns,
    /// AVX-512 for the cells' decisions, the cut columns' chords and the cut cells' clipping
    /// (where the CPU has it)
    wide: bool,
}

impl Default for BoxScratch {
    fn default() -> BoxScratch {
        #[cfg(target_arch = "x86_64")]
        let wide = std::arch::is_x86_feature_detected!("avx512f");
        #[cfg(not(target_arch = "x86_64"))]
        let wide = false;
        BoxScratch::with_avx512(wide)
    }
}

impl BoxScratch {
    /// A scratch using AVX-512 or not (`wide` only where the CPU has it; tests take the other
    /// path with false).
    fn with_avx512(wide: bool) -> BoxScratch {
        BoxScratch {
            heights: Vec::new(),
            bottoms: Vec::new(),
            fractions: Vec::new(),
            columns: CutColumns::with_pairs(wide),
            wide,
        }
    }
}

/// Nodes of one sphere, (node index, eps) in lattice order, into `out`: bitwise those of
/// `reference_sphere_nodes`. Column by column the cells are decided whole, outside or cut by
/// their distance, and the cut cells share their column's chords and are clipped together
/// (`CutColumns`); the fractions are then read out layer by layer, in lattice order.
fn sphere_nodes(grid: &Grid, s: &LatticeSphere, scratch: &mut BoxScratch, out: &mut Vec<(usize, f64)>) {
    out.clear();
    let Some([(x0, x1), (y0, y1), (z0, z1)]) = node_box(grid, s) else { return };
    let BoxScratch { heights, bottoms, fractions, columns, wide } = scratch;
    let c = s.centre;
    heights.clear();
    heights.extend((z0..=z1).map(|z| grid.position(x0, y0, z)[2] - c[2]));
    bottoms.clear();
    fractions.clear();
    let layers = heights.len();
    let cells = ColumnCells::new(s.radius, heights, *wide);
    for y in y0..=y1 {
        for x in x0..=x1 {
            let p = grid.position(x, y, z0);
            let (ox, oy) = (p[0] - c[0], p[1] - c[1]);
            let rho2 = ox * ox + oy * oy;
            if cells.outside(rho2) {
                continue; // every cell of the column is outside
            }
            // this column's cells are fractions[first..first + layers]: +0 unless set below
            let first = fractions.len();
            bottoms.push(grid.index(x, y, z0));
            fractions.resize(first + layers, 0.0);
            let (chords, cut) = columns.start();
            // the whole cells set, the cut ones (filled in by `columns`) listed
            cells.decide((rho2, nearest_face2(ox) + nearest_face2(oy)), fractions, first, cut);
            if !cut.is_empty() {
                // SAFETY: `wide` only where the CPU has AVX-512F (`BoxScratch::with_avx512`)
                unsafe { sampled_column_chords(ox, oy, s.radius, *wide, chords) };
            }
            columns.finish(fractions);
        }
    }
    columns.flush(fractions);
    // in lattice order: layer by layer, and in a layer the columns as they came (y, then x); a
    // cell of fraction +0 is left out
    let plane = grid.index(0, 0, 1);
    for layer in 0..layers {
        for (k, &bottom) in bottoms.iter().enumerate() {
            let e = fractions[k * layers + layer];
            if e > 0.0 {
                out.push((bottom + layer * plane, e));
            }
        }
    }
}

/// The covers are put back in node order once more than this share of them (1 / this) are out of
/// it or tombstones (`SolidField::out_of_order`): the sweep reads a cover out of order at the
/// cost of a cache miss, and the ordering costs about a fifth of a sweep.
const UNORDERED_SHARE: usize = 32;

/// A sphere's (centre, radius) where its fractions were computed, and the clip they were
/// computed in.
pub(super) type MappedAt = ([f64; 3], f64, Option<NodeClip>);

/// A part of the lattice that one entry's mapping is limited to: the nodes whose global
/// indices are in `x[0]..x[1]` and `y[0]..y[1]` (`inside`), or every other node (`!inside`).
/// Two entries of the same sphere, one clipped inside a block and one outside it, cover between
/// them exactly the nodes that one entry without a clip covers, with the same fractions: the
/// loads of the two are the parts of the sphere's load from either side of the block's edges
/// (`held_loads partial`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NodeClip {
    pub x: [usize; 2],
    pub y: [usize; 2],
    pub inside: bool,
}

impl NodeClip {
    /// Whether the node of global indices (`gx`, `gy`) is kept.
    pub fn keeps(&self, gx: usize, gy: usize) -> bool {
        let within = (self.x[0]..self.x[1]).contains(&gx) && (self.y[0]..self.y[1]).contains(&gy);
        within == self.inside
    }
}

/// What a mapping did with one entry.
#[derive(Clone, Copy, PartialEq)]
enum Remap {
    /// Not moved past the tolerance: its nodes and fractions are kept.
    Kept,
    /// Computed again, on the same nodes (none in a full cover): new fractions in place.
    InPlace,
    /// Computed again, otherwise: the field is patched (`SolidField::patch`) or assembled
    /// again.
    Changed,
}

/// Map all spheres onto `field`. Sphere `j` of `spheres` is entry `j`. An entry whose sphere
/// has moved no more than the field's tolerance (`SolidField::set_map_tolerance`) along each
/// axis since its fractions were computed, with the same radius, keeps them; the others are
/// computed again (at tolerance 0, every sphere that moved at all). The field then equals
/// `reference_map_spheres`'s for the spheres as they were when each entry was computed, node by
/// node and sphere by sphere, to the bit (the covers may come in another order).
pub fn map_spheres(grid: &Grid, spheres: &[LatticeSphere], field: &mut SolidField) {
    map_clipped_spheres(grid, spheres, &[], field)
}

/// `map_spheres` with entry `j` limited to the nodes `clips[j]` keeps (no clip where `clips`
/// is shorter or the clip is None). An entry whose clip changed is computed again.
pub fn map_clipped_spheres(grid: &Grid, spheres: &[LatticeSphere], clips: &[Option<NodeClip>], field: &mut SolidField) {
    let n = spheres.len();
    let fresh = !field.from_mapped || field.mapped_at.len() != n;
    let tolerance = field.tolerance;
    let mut mapped = std::mem::take(&mut field.mapped);
    let mut mapped_at = std::mem::take(&mut field.mapped_at);
    mapped.resize_with(n, Vec::new);
    mapped_at.resize(n, ([f64::NAN; 3], f64::NAN, None));
    // an entry on the same nodes writes its fractions into its slots as it goes (a slot is one
    // entry's, and no count changes in this pass)
    let mut cover_store = std::mem::take(&mut field.covers);
    let covers = Disjoint::new(&mut cover_store);
    let old = &*field;
    // a fresh mapping has nothing to ask for
    let ahead =
        if fresh { AskAhead::new(&[], &[], &covers) } else { AskAhead::new(&mapped, &old.sphere_slots, &covers) };
    let remap = |j: usize, (list, at): (&mut Vec<(usize, f64)>, &mut MappedAt), pass: &mut RemapPass| {
        let s = &spheres[j];
        let clip = clips.get(j).copied().flatten();
        // NaN (a fresh entry) counts as moved
        let within = |k: usize| matches!((s.centre[k] - at.0[k]).abs().partial_cmp(&tolerance), Some(Less | Equal));
        let moved = at.1 != s.radius || at.2 != clip || !(0..3).all(within);
        if !fresh && !moved {
            return Remap::Kept;
        }
        ahead.ask_before(j);
        *at = (s.centre, s.radius, clip);
        let new = &mut pass.new;
        sphere_nodes(grid, s, &mut pass.scratch, new);
        if let Some(clip) = clip {
            new.retain(|&(node, _)| {
                let (x, y, _) = grid.coords(node);
                let (gx, gy) = grid.global_xy(x, y);
                clip.keeps(gx, gy)
            });
        }
        let outcome = if !fresh && old.on_the_same_nodes(j, list, new) {
            // SAFETY: entry j's slots are its own, and this pass writes no count
            unsafe { write_in_place(&covers, &old.sphere_slots[j], new, &mut pass.shared) };
            Remap::InPlace
        } else {
            Remap::Changed
        };
        std::mem::swap(list, new);
        outcome
    };
    let start = std::time::Instant::now();
    #[cfg(feature = "parallel")]
    let passes: Vec<RemapPass> = {
        use rayon::prelude::*;
        mapped
            .par_iter_mut()
            .zip(mapped_at.par_iter_mut())
            .enumerate()
            .fold(RemapPass::default, |mut pass, (j, entry)| {
                let outcome = remap(j, entry, &mut pass);
                pass.outcomes.push((j as u32, outcome));
                pass
            })
            .collect()
    };
    #[cfg(not(feature = "parallel"))]
    let passes: Vec<RemapPass> = {
        let mut pass = RemapPass::default();
        for (j, entry) in mapped.iter_mut().zip(mapped_at.iter_mut()).enumerate() {
            let outcome = remap(j, entry, &mut pass);
            pass.outcomes.push((j as u32, outcome));
        }
        vec![pass]
    };
    let passed = std::time::Instant::now();
    field.covers = cover_store;
    let (outcome, shared) = RemapPass::merge(passes, n);
    apply_remaps(field, mapped, &outcome, shared, fresh);
    field.times = MappingTimes { pass: (passed - start).as_secs_f64(), apply: passed.elapsed().as_secs_f64() };
    field.mapped_at = mapped_at;
    field.from_mapped = true;
    field.set_spheres(spheres);
}

/// What the mapping pass asks for ahead of the entry it computes: the old node lists (where
/// they are at the start: the pass swaps each entry's as it goes, so they are kept as addresses
/// and never read through) and covers of the next entry, and the slots of the one after.
struct AskAhead<'a> {
    lists: Vec<(usize, usize)>,
    slots: &'a [Vec<(u32, u8)>],
    covers: &'a Disjoint<super::Cover>,
}

impl<'a> AskAhead<'a> {
    /// For the entries' node lists `mapped` and their `slots`.
    fn new(mapped: &[Vec<(usize, f64)>], slots: &'a [Vec<(u32, u8)>], covers: &'a Disjoint<super::Cover>) -> Self {
        let lines = |list: &Vec<(usize, f64)>| (list.as_ptr() as usize, std::mem::size_of_val(list.as_slice()));
        AskAhead { lists: mapped.iter().map(lines).collect(), slots, covers }
    }

    /// Before entry `j` is computed.
    fn ask_before(&self, j: usize) {
        if let Some(slots) = self.slots.get(j + 2) {
            prefetch_all(slots);
        }
        if let (Some(slots), Some(&(first, bytes))) = (self.slots.get(j + 1), self.lists.get(j + 1)) {
            prefetch_bytes(first as *const u8, bytes);
            ask_for_covers(self.covers, slots);
        }
    }
}

/// One thread's part of a mapping pass: its scratch, the new node list of the entry at hand,
/// the outcome of each entry it took, and the shared covers of its entries put in place. The
/// scratch (two columns' chords and cells, about 2 kB) is boxed: rayon's fold moves the pass
/// at every entry, and a move of the scratch itself was a copy of it per sphere.
#[derive(Default)]
struct RemapPass {
    scratch: Box<BoxScratch>,
    new: Vec<(usize, f64)>,
    outcomes: Vec<(u32, Remap)>,
    shared: Vec<u32>,
}

impl RemapPass {
    /// The outcome of each of the `n` entries, and the shared covers, from all threads' parts.
    fn merge(passes: Vec<RemapPass>, n: usize) -> (Vec<Remap>, Vec<u32>) {
        let mut outcome = vec![Remap::Kept; n];
        let mut shared = Vec::new();
        for pass in passes {
            pass.outcomes.iter().for_each(|&(j, o)| outcome[j as usize] = o);
            shared.extend(pass.shared);
        }
        (outcome, shared)
    }
}

/// Put the new node lists `mapped` into `field` as each entry's outcome says: kept entries as
/// they are, fractions in place (written in the pass; `shared`: their covers that other entries
/// hold too, to be capped), and the entries with new nodes patched in (a few, serially) or
/// the whole field assembled again (many, a fresh start, or a patch that cannot be made).
fn apply_remaps(
    field: &mut SolidField,
    mapped: Vec<Vec<(usize, f64)>>,
    outcome: &[Remap],
    shared: Vec<u32>,
    fresh: bool,
) {
    let n = outcome.len();
    field.remapped = outcome.iter().filter(|&&o| o != Remap::Kept).count();
    let changed: Vec<usize> = (0..n).filter(|&j| outcome[j] == Remap::Changed).collect();
    // a few changed entries are patched in, serially; many, or a fresh start, assembled again
    field.patched = false;
    if fresh || changed.len() > n / 32 {
        field.assemble(mapped);
    } else {
        field.mapped = mapped;
        let updated: Vec<bool> = outcome.iter().map(|&o| o == Remap::InPlace).collect();
        field.cap_shared_covers(shared, &updated);
        if !changed.is_empty() {
            field.patched = field.patch(&changed);
            if !field.patched {
                let mapped = std::mem::take(&mut field.mapped);
                field.assemble(mapped);
            } else if field.out_of_order() > field.covers.len() / UNORDERED_SHARE {
                field.order_by_node();
            }
        }
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::lattice::ZBoundary;
    use crate::psm::Cover;

    /// Along a row, the surface velocity from the row's parts is `surface_velocity` to the bit.
    #[test]
    fn row_velocity_is_the_surface_velocity_bitwise() {
        let s = LatticeSphere {
            centre: [7.3, 8.1, 2.2],
            radius: 2.0,
            velocity: [0.011, -0.003, 0.0007],
            omega: [0.0013, -0.0021, 0.0037],
        };
        let (ry, rz) = (0.9 - 8.1, 3.5 - 2.2);
        let row = s.along_row(ry, rz);
        for k in 0..40 {
            let rx = 0.5 + k as f64 * 0.37 - 7.3;
            let (a, b) = (row.at(rx), s.surface_velocity([rx, ry, rz]));
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "r_x = {rx}");
        }
    }

    #[test]
    fn mapped_volume_is_the_sphere_volume_and_velocity_rigid() {
        let grid = Grid::single([16, 16, 12], ZBoundary::Walls { top_velocity: [0.0; 2] });
        let s = LatticeSphere {
            centre: [7.3, 8.1, 2.0],
            radius: 2.0,
            velocity: [0.01, 0.0, 0.0],
            omega: [0.0, 0.0, -0.002],
        };
        let mut field = SolidField::empty(grid.n_nodes());
        map_spheres(&grid, &[s], &mut field);
        let volume: f64 = field.nodes.iter().map(|&n| field.fraction(n)).sum();
        let exact = 4.0 / 3.0 * std::f64::consts::PI * 8.0;
        assert!((volume - exact).abs() < 0.01 * exact, "{volume} vs {exact}");
        // a node on the +x side of the centre moves with v + omega x r: u_y = -0.002 * r_x
        for (c, &n) in field.covers.iter().zip(&field.nodes) {
            let (x, y, z) = grid.coords(n);
            let p = grid.position(x, y, z);
            let u = field.solid_velocities(c, p)[0];
            assert!((u[0] - (0.01 + 0.002 * (p[1] - 8.1))).abs() < 1e-15);
            assert!((u[1] - (-0.002 * (p[0] - 7.3))).abs() < 1e-15);
        }
    }

    /// Column by column with shared chords gives each node bitwise the fraction of the cell on
    /// its own, in the same order, and bitwise the reference mapping's nodes.
    #[test]
    fn shared_chords_give_the_cell_fractions_exactly() {
        use crate::psm::{reference_sphere_nodes, solid_fraction};
        let grid = Grid::single([16, 16, 12], ZBoundary::Walls { top_velocity: [0.0; 2] });
        // without AVX-512 (chords row by row, columns clipped one at a time), and with it where
        // this CPU has it
        let mut ways = vec![false];
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx512f") {
            ways.push(true);
        } else {
            eprintln!("shared_chords_give_the_cell_fractions_exactly: no AVX-512, its path is not checked");
        }
        for wide in ways {
            let mut scratch = BoxScratch::with_avx512(wide);
            for (centre, radius) in [[7.3, 8.1, 2.0], [0.2, 15.9, 5.55], [8.0, 8.0, 6.0], [3.1, 4.7, 1.0]]
                .into_iter()
                .flat_map(|c| [2.0, 2.65, 0.9].map(|r| (c, r)))
            {
                let s = LatticeSphere { centre, radius, velocity: [0.0; 3], omega: [0.0; 3] };
                let mut mapped = Vec::new();
                sphere_nodes(&grid, &s, &mut scratch, &mut mapped);
                let mut direct = Vec::new();
                for (x, y, z, n) in grid.interior() {
                    let p = grid.position(x, y, z);
                    let eps = solid_fraction([p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]], radius, SAMPLES);
                    if eps > 0.0 {
                        direct.push((n, eps));
                    }
                }
                // the lattice is not periodic here: nodes near the edges are those of this rank only
                let reference = reference_sphere_nodes(&grid, &s);
                let case = format!("centre {centre:?}, radius {radius}, AVX-512 {wide}");
                assert_eq!(mapped.len(), direct.len(), "{case}");
                assert_eq!(reference.len(), direct.len(), "{case}");
                for ((a, b), c) in mapped.iter().zip(&direct).zip(&reference) {
                    assert_eq!((a.0, a.1.to_bits()), (b.0, b.1.to_bits()), "{case}");
                    assert_eq!((a.0, a.1.to_bits()), (c.0, c.1.to_bits()), "{case}");
                }
            }
        }
    }

    #[test]
    fn touching_spheres_share_nodes_with_fractions_capped() {
        let grid = Grid::single([16, 8, 8], ZBoundary::Walls { top_velocity: [0.0; 2] });
        let a = LatticeSphere { centre: [6.0, 4.0, 4.0], radius: 2.0, velocity: [0.0; 3], omega: [0.0; 3] };
        let b = LatticeSphere { centre: [9.9, 4.0, 4.0], ..a };
        let mut field = SolidField::empty(grid.n_nodes());
        map_spheres(&grid, &[a, b], &mut field);
        assert!(field.covers.iter().any(|c| c.count == 2));
        for &n in &field.nodes {
            assert!(field.fraction(n) <= 1.0 + 1e-12);
        }
    }

    /// Node by node the same spheres with the same fractions in the same order, and sphere by
    /// sphere the same (node, slot) list, to the bit.
    fn assert_same_field(grid: &Grid, a: &SolidField, b: &SolidField, entries: usize) {
        assert_eq!(a.covered_nodes(), b.covered_nodes());
        for n in 0..grid.n_nodes() {
            match (a.cover_of(n), b.cover_of(n)) {
                (None, None) => {}
                (Some(ca), Some(cb)) => {
                    let (x, y) = (&a.covers[ca], &b.covers[cb]);
                    assert_eq!((a.nodes[ca], b.nodes[cb]), (n, n));
                    assert_eq!(x.count, y.count, "node {n}");
                    assert_eq!(x.sphere[..x.count], y.sphere[..y.count], "node {n}");
                    let bits = |c: &Cover| c.eps[..c.count].iter().map(|e| e.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(x), bits(y), "node {n}");
                }
                other => panic!("node {n}: covers {other:?}"),
            }
        }
        for j in 0..entries {
            let list = |f: &SolidField| {
                f.sphere_slots.get(j).into_iter().flatten().map(|&(c, k)| (f.nodes[c as usize], k)).collect::<Vec<_>>()
            };
            assert_eq!(list(a), list(b), "entry {j}");
        }
    }

    /// Random spheres: centres in `size`, radii in [r0, r0 + dr).
    pub(in crate::psm) fn random_spheres(
        count: usize,
        size: [f64; 3],
        r0: f64,
        dr: f64,
        seed: u64,
    ) -> Vec<LatticeSphere> {
        let mut stream = crate::random::XorShift::new(seed);
        let mut rand = move || stream.next_f64();
        (0..count)
            .map(|_| LatticeSphere {
                centre: [rand() * size[0], rand() * size[1], rand() * size[2]],
                radius: r0 + dr * rand(),
                velocity: [0.0; 3],
                omega: [0.0; 3],
            })
            .collect()
    }

    /// The parallel assembly equals adding node by node in entry order: spheres overlapping
    /// freely (nodes of two, three and more than MAX_COVER spheres, so fractions are capped and
    /// entries left out), spheres past the lattice's edges, and one field remapped again and
    /// again, by either path.
    #[test]
    fn fast_mapping_equals_the_reference_node_by_node() {
        use crate::psm::reference_map_spheres;
        let grid = Grid {
            n: [20, 16, 12],
            offset: [3, 5, 0],
            global: [40, 40, 12],
            z_boundary: ZBoundary::Walls { top_velocity: [0.0; 2] },
        };
        let mut fast = SolidField::empty(grid.n_nodes());
        let mut slow = SolidField::empty(grid.n_nodes());
        let mut evicted = 0;
        for (seed, count, r0) in [(1, 40, 2.0), (2, 400, 1.5), (3, 5, 2.0), (4, 0, 2.0), (5, 120, 3.0)] {
            let spheres = random_spheres(count, [30.0, 28.0, 12.0], r0, 1.0, seed);
            map_spheres(&grid, &spheres, &mut fast);
            reference_map_spheres(&grid, &spheres, &mut slow);
            assert_same_field(&grid, &fast, &slow, spheres.len());
            assert!(fast.nodes.windows(2).all(|w| w[0] < w[1]), "an assembled field's covers are in node order");
            let pairs: usize = spheres.iter().map(|s| crate::psm::reference_sphere_nodes(&grid, s).len()).sum();
            evicted += pairs - fast.covers.iter().map(|c| c.count).sum::<usize>();
            // and the other way round on the same fields
            reference_map_spheres(&grid, &spheres, &mut fast);
            map_spheres(&grid, &spheres, &mut slow);
            assert_same_field(&grid, &fast, &slow, spheres.len());
            assert!(slow.nodes.windows(2).all(|w| w[0] < w[1]));
        }
        assert!(evicted > 0, "no node of more than MAX_COVER spheres: the test misses the eviction");
    }

    /// A field mapped again and again as spheres move (some by 1e-9, keeping their nodes; some
    /// sharing nodes; some far enough to change nodes), are reordered, or come and go, equals a
    /// fresh mapping of the spheres as they are, to the bit; only moved entries are computed.
    #[test]
    fn remapping_only_moved_spheres_equals_a_fresh_mapping() {
        use crate::psm::reference_map_spheres;
        let grid = Grid::single([40, 32, 12], ZBoundary::Walls { top_velocity: [0.0; 2] });
        let at =
            |x: f64, y: f64| LatticeSphere { centre: [x, y, 3.3], radius: 2.0, velocity: [0.0; 3], omega: [0.0; 3] };
        // apart from one another, except entries 4 and 5, which share nodes
        let mut spheres =
            vec![at(5.2, 5.1), at(15.3, 5.7), at(25.1, 6.2), at(5.6, 16.4), at(15.2, 16.1), at(19.3, 16.2)];
        let mut field = SolidField::empty(grid.n_nodes());
        let mut fresh = SolidField::empty(grid.n_nodes());
        map_spheres(&grid, &spheres, &mut field);
        assert_eq!(field.remapped, 6);
        let mut check = |spheres: &[LatticeSphere], field: &mut SolidField, remapped: usize| {
            map_spheres(&grid, spheres, field);
            reference_map_spheres(&grid, spheres, &mut fresh);
            assert_same_field(&grid, field, &fresh, spheres.len());
            assert_eq!(field.remapped, remapped);
            assert_eq!(field.spheres, spheres);
        };
        // the full assemblies (the fix's timing table counts them): the first mapping, then
        // only where entries change nodes (here any: more than 6 / 32) or their number changes
        assert_eq!(field.assemblies, 1);
        check(&spheres, &mut field, 0);
        spheres[0].centre[0] += 1e-9; // same nodes, alone: in place
        spheres[2].centre[2] -= 1e-9;
        check(&spheres, &mut field, 2);
        spheres[4].centre[1] += 1e-9; // shares nodes with entry 5, which keeps its fractions
        check(&spheres, &mut field, 1);
        spheres[4].centre[0] -= 1e-9; // both sharing entries in place: their covers capped
        spheres[5].centre[1] -= 1e-9;
        check(&spheres, &mut field, 2);
        assert_eq!(field.assemblies, 1);
        spheres[1].centre[0] += 0.4; // new nodes
        check(&spheres, &mut field, 1);
        assert_eq!(field.assemblies, 2);
        spheres.swap(0, 3); // reordered entries
        check(&spheres, &mut field, 2);
        spheres.pop();
        check(&spheres, &mut field, 5);
        assert_eq!(field.assemblies, 4);
        // velocities alone change nothing but the velocities
        spheres[2].velocity = [0.01, 0.0, 0.0];
        check(&spheres, &mut field, 0);
    }

    /// With a tolerance, a sphere keeps its fractions until it has moved past it (along some
    /// axis) from where they were computed, and is then mapped where it is.
    #[test]
    fn a_tolerance_keeps_fractions_until_a_sphere_has_moved_past_it() {
        use crate::psm::reference_map_spheres;
        let grid = Grid::single([24, 24, 12], ZBoundary::Walls { top_velocity: [0.0; 2] });
        let first = [LatticeSphere { centre: [9.3, 10.1, 4.4], radius: 2.0, velocity: [0.0; 3], omega: [0.0; 3] }];
        let mut field = SolidField::empty(grid.n_nodes());
        field.set_map_tolerance(0.05);
        map_spheres(&grid, &first, &mut field);
        let mut then = SolidField::empty(grid.n_nodes());
        reference_map_spheres(&grid, &first, &mut then);
        let mut now = first;
        for (dx, remapped) in [(0.02, 0), (0.02, 0), (0.02, 1)] {
            now[0].centre[0] += dx;
            map_spheres(&grid, &now, &mut field);
            assert_eq!(field.remapped, remapped, "moved {}", now[0].centre[0] - first[0].centre[0]);
            if remapped == 0 {
                assert_same_field(&grid, &field, &then, 1);
            }
        }
        reference_map_spheres(&grid, &now, &mut then);
        assert_same_field(&grid, &field, &then, 1);
        assert_eq!(field.spheres, now);
    }

    /// One sphere at a time moving among overlapping spheres (joining and leaving nodes that
    /// others cover) is patched into the field, and spheres moved a little get new fractions in
    /// place, alone or shared; the field stays equal to a fresh mapping's.
    #[test]
    fn patching_a_moved_sphere_in_equals_a_fresh_mapping() {
        use crate::psm::reference_map_spheres;
        let grid = Grid {
            n: [24, 20, 12],
            offset: [2, 3, 0],
            global: [40, 40, 12],
            z_boundary: ZBoundary::Walls { top_velocity: [0.0; 2] },
        };
        let mut spheres = random_spheres(40, [28.0, 24.0, 12.0], 1.5, 1.0, 7);
        let mut field = SolidField::empty(grid.n_nodes());
        let mut fresh = SolidField::empty(grid.n_nodes());
        map_spheres(&grid, &spheres, &mut field);
        let mut stream = crate::random::XorShift::new(99);
        let mut rand = move || stream.next_f64();
        let (mut patched, mut reordered, mut most_tombstones, mut most_unsorted, mut kept) = (0, 0, 0, 0, 0);
        for step in 0..200 {
            // one sphere far enough to change nodes, and every other step a few by 1e-6 (new
            // fractions in place, in covers alone and shared)
            let j = (rand() * spheres.len() as f64) as usize;
            for k in 0..3 {
                spheres[j].centre[k] += 0.8 * (rand() - 0.5);
            }
            for _ in 0..(step % 2) * 5 {
                let i = (rand() * spheres.len() as f64) as usize;
                spheres[i].centre[(rand() * 3.0) as usize] += 1e-6;
            }
            let out_of_order = field.out_of_order();
            map_spheres(&grid, &spheres, &mut field);
            patched += field.patched as usize;
            // the rows' index that the last step's check built (as a sweep would) is kept
            // through a patch, and checked against a fresh one below
            kept += (field.patched && field.row_index.get().is_some()) as usize;
            reordered += (field.patched && field.out_of_order() < out_of_order) as usize;
            reference_map_spheres(&grid, &spheres, &mut fresh);
            assert_same_field(&grid, &field, &fresh, spheres.len());
            assert_eq!(field.nodes.len(), field.covers.len());
            let mut tombstones = 0;
            for (c, &n) in field.nodes.iter().enumerate() {
                if field.covers[c].count > 0 {
                    assert_eq!(field.cover_of(n), Some(c));
                } else {
                    assert!(c < field.sorted && field.cover_of(n).is_none(), "cover {c} is a tombstone");
                    tombstones += 1;
                }
            }
            assert_eq!(tombstones, field.tombstones);
            most_tombstones = most_tombstones.max(tombstones);
            most_unsorted = most_unsorted.max(field.unsorted.len());
            // the sorted run is in node order, and every covered node is visited once, in order
            assert!(field.nodes[..field.sorted].windows(2).all(|w| w[0] < w[1]), "step {step}");
            assert!(field.out_of_order() <= field.covers.len() / UNORDERED_SHARE);
            assert!(field.unsorted.len() == field.covers.len() - field.sorted);
            crate::psm::cover_rows::tests::assert_rows_visit_every_cover(&grid, &field);
            if step == 150 {
                let before = field.clone();
                field.order_by_node();
                assert_same_field(&grid, &field, &before, spheres.len());
                assert!(field.nodes.windows(2).all(|w| w[0] < w[1]));
                assert_eq!(field.out_of_order(), 0);
            }
        }
        assert!(patched > 60, "patched {patched} of 200");
        assert!(kept > 50, "the rows' index kept over {kept} of {patched} patches");
        assert!(reordered > 2, "put in node order {reordered} times after a patch");
        assert!(most_tombstones > 0 && most_unsorted > 0, "tombstones {most_tombstones}, unsorted {most_unsorted}");
    }
}
