//! Where each row's covers are: for every interior row of the lattice, the range of the sorted
//! run's covers and the range of the later covers (by node) on its interior nodes. The passes
//! that go row by row (the sweep's PSM passes, the momentum sums) then visit exactly the covered
//! nodes of a row, or of a chunk of it, with the covers read in the order they are stored,
//! instead of testing the cover index of every node.

use super::solid_field::SolidField;
use crate::lattice::Grid;
use std::borrow::Cow;
use std::ops::Range;

/// The covers of one row, or of a run of nodes within it: a range of the sorted run, and a
/// range of `CoverRows::later`. Tombstones (count 0) may lie in the run's range.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct RowCovers {
    pub run: Range<usize>,
    pub later: Range<usize>,
}

impl RowCovers {
    /// No cover (not even a tombstone) in these nodes.
    pub fn is_empty(&self) -> bool {
        self.run.is_empty() && self.later.is_empty()
    }
}

/// The covers of every interior row (row `z ny + y - 1`) of one field.
pub struct CoverRows<'a> {
    field: &'a SolidField,
    /// The covers after the sorted run, by node: the field's list, or a sorted copy where
    /// the field does not keep it (after `SolidField::add`).
    later: Cow<'a, [u32]>,
    rows: Vec<RowCovers>,
}

impl<'a> CoverRows<'a> {
    /// One walk over the covers, plane by plane (in parallel).
    pub fn new(grid: &Grid, field: &'a SolidField) -> CoverRows<'a> {
        let (nx, ny, nz) = (grid.n[0], grid.n[1], grid.n[2]);
        let sorted = field.sorted;
        let later: Cow<[u32]> = if field.unsorted.len() == field.covers.len() - sorted {
            Cow::Borrowed(&field.unsorted)
        } else {
            let mut list: Vec<u32> = (sorted as u32..field.covers.len() as u32).collect();
            list.sort_unstable_by_key(|&c| field.nodes[c as usize]);
            Cow::Owned(list)
        };
        let mut rows = vec![RowCovers::default(); ny * nz];
        if !field.covers.is_empty() {
            let (nodes, later) = (&field.nodes[..sorted], &*later);
            let later_node = |k: usize| field.nodes[later[k] as usize];
            let plane = |z: usize, rows: &mut [RowCovers]| {
                let first = grid.index(1, 1, z);
                let mut p = nodes.partition_point(|&n| n < first);
                let mut q = later.partition_point(|&c| field.nodes[c as usize] < first);
                for (y, row) in (1..=ny).zip(rows) {
                    let (start, end) = (grid.index(1, y, z), grid.index(1, y, z) + nx);
                    // the halo nodes between rows are never covered by a mapping, but may be
                    // by `SolidField::add`: skip them
                    while p < nodes.len() && nodes[p] < start {
                        p += 1;
                    }
                    let lo = p;
                    while p < nodes.len() && nodes[p] < end {
                        p += 1;
                    }
                    while q < later.len() && later_node(q) < start {
                        q += 1;
                    }
                    let lo_later = q;
                    while q < later.len() && later_node(q) < end {
                        q += 1;
                    }
                    *row = RowCovers { run: lo..p, later: lo_later..q };
                }
            };
            #[cfg(feature = "parallel")]
            {
                use rayon::prelude::*;
                rows.par_chunks_mut(ny).enumerate().for_each(|(z, rows)| plane(z, rows));
            }
            #[cfg(not(feature = "parallel"))]
            rows.chunks_mut(ny).enumerate().for_each(|(z, rows)| plane(z, rows));
        }
        CoverRows { field, later, rows }
    }

    /// The sorted run's covers of row `z ny + y - 1`, if there is such a row (tombstones
    /// included; what `prefetch_solids` asks for ahead of the sweep).
    #[inline(always)]
    pub fn run_of(&self, row: usize) -> Option<&[super::solid_field::Cover]> {
        self.rows.get(row).map(|r| &self.field.covers[r.run.clone()])
    }

    /// The covers of row `z ny + y - 1`.
    #[inline(always)]
    pub fn row(&self, row: usize) -> RowCovers {
        self.rows[row].clone()
    }

    /// The covers of `covers` on nodes before `end`, taken off its front (a row's chunks are
    /// taken in order).
    #[inline(always)]
    pub fn take(&self, covers: &mut RowCovers, end: usize) -> RowCovers {
        let nodes = &self.field.nodes;
        let (run, later) = (covers.run.start, covers.later.start);
        while covers.run.start < covers.run.end && nodes[covers.run.start] < end {
            covers.run.start += 1;
        }
        while covers.later.start < covers.later.end && nodes[self.later[covers.later.start] as usize] < end {
            covers.later.start += 1;
        }
        RowCovers { run: run..covers.run.start, later: later..covers.later.start }
    }

    /// The (node, cover index) of each cover of `covers` other than tombstones, in node order
    /// (the run's merged with the later ones). An iterator rather than a closure per cover:
    /// a closure is not inlined into the row kernel's instruction-set variants.
    #[inline(always)]
    pub fn in_node_order(&self, covers: &RowCovers) -> InNodeOrder<'_> {
        InNodeOrder { field: self.field, run: covers.run.clone(), later: &self.later[covers.later.clone()] }
    }
}

/// `CoverRows::in_node_order`.
pub struct InNodeOrder<'a> {
    field: &'a SolidField,
    run: Range<usize>,
    later: &'a [u32],
}

impl Iterator for InNodeOrder<'_> {
    type Item = (usize, usize);

    #[inline(always)]
    fn next(&mut self) -> Option<(usize, usize)> {
        let SolidField { covers, nodes, .. } = self.field;
        loop {
            let c = match (self.run.start < self.run.end, self.later.first()) {
                (true, Some(&l)) if nodes[l as usize] < nodes[self.run.start] => {
                    self.later = &self.later[1..];
                    l as usize
                }
                (true, _) => {
                    self.run.start += 1;
                    self.run.start - 1
                }
                (false, Some(&l)) => {
                    self.later = &self.later[1..];
                    l as usize
                }
                (false, None) => return None,
            };
            if covers[c].count > 0 {
                return Some((nodes[c], c));
            }
        }
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::lattice::ZBoundary;

    /// The rows' covers, visited row by row in node order, are the field's covered interior
    /// nodes in node order, each once; and a row taken in chunks gives the same covers, chunk
    /// by chunk, each on nodes of its own chunk.
    pub(in crate::psm) fn assert_rows_visit_every_cover(grid: &Grid, field: &SolidField) {
        let rows = CoverRows::new(grid, field);
        let (nx, ny) = (grid.n[0], grid.n[1]);
        let mut expected = Vec::new();
        for (x, y, z, n) in grid.interior() {
            let _ = (x, y, z);
            if let Some(c) = field.cover_of(n) {
                expected.push((n, c));
            }
        }
        let (mut in_order, mut by_chunks) = (Vec::new(), Vec::new());
        for z in 0..grid.n[2] {
            for y in 1..=ny {
                let mut covers = rows.row(z * ny + y - 1);
                in_order.extend(rows.in_node_order(&covers));
                let start = grid.index(1, y, z);
                let mut row = Vec::new();
                for first in (0..nx).step_by(7).map(|x| start + x) {
                    let end = (first + 7).min(start + nx);
                    let chunk = rows.take(&mut covers, end);
                    for (n, c) in rows.in_node_order(&chunk) {
                        assert!((first..end).contains(&n), "node {n} is not in chunk {first}..{end}");
                        row.push((n, c));
                    }
                }
                assert!(covers.is_empty(), "the chunks leave covers of row (y, z) = ({y}, {z})");
                by_chunks.extend(row);
            }
        }
        assert_eq!(in_order, expected);
        assert_eq!(by_chunks, expected);
    }

    #[test]
    fn rows_of_an_added_field_leave_out_the_halo_nodes() {
        // `add` keeps no list of the later covers, and may cover halo nodes
        let grid = Grid::single([5, 4, 3], ZBoundary::Periodic);
        let mut field = SolidField::empty(grid.n_nodes());
        let nodes =
            [grid.index(3, 2, 1), grid.index(0, 2, 1), grid.index(1, 1, 0), grid.index(6, 4, 2), grid.index(5, 4, 2)];
        for (k, &n) in nodes.iter().enumerate() {
            field.add(n, k as u32, 0.5);
        }
        assert_rows_visit_every_cover(&grid, &field);
        let rows = CoverRows::new(&grid, &field);
        let mut visited = Vec::new();
        for row in 0..grid.n[1] * grid.n[2] {
            visited.extend(rows.in_node_order(&rows.row(row)).map(|(n, _)| n));
        }
        // node order, the halo nodes (x = 0 and x = nx + 1) left out
        assert_eq!(visited, vec![grid.index(1, 1, 0), grid.index(3, 2, 1), grid.index(5, 4, 2)]);
    }
}
