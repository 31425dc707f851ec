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

/// Where the covers of every interior row (row `z ny + y - 1`) of one field are, for one
/// lattice: what depends on the covers' nodes and order only, so a field keeps it while only
/// its fractions change (`SolidField::row_index`).
#[derive(Clone, Debug, PartialEq)]
pub(super) struct RowIndex {
    /// The lattice it was built for.
    grid: Grid,
    /// The covers after the sorted run, by node, where the field does not keep that list
    /// (after `SolidField::add`); None: the field's `unsorted`.
    later: Option<Vec<u32>>,
    rows: Vec<RowCovers>,
}

impl RowIndex {
    /// A walk over the sorted run and one over the later covers, plane by plane.
    pub(super) fn new(grid: &Grid, field: &SolidField) -> RowIndex {
        let rows = vec![RowCovers::default(); grid.n[1] * grid.n[2]];
        let mut index = RowIndex { grid: grid.clone(), later: None, rows };
        row_ranges(grid, &field.nodes[..field.sorted], |&n| n, &mut index.rows, |r| &mut r.run);
        index.later_moved(field);
        index
    }

    /// The later covers' ranges again, the sorted run's kept: after `SolidField::patch`, which
    /// keeps the sorted run's nodes (a cover emptied there stays as a tombstone) and adds,
    /// moves or removes covers after it only.
    pub(super) fn later_moved(&mut self, field: &SolidField) {
        let sorted = field.sorted;
        self.later = (field.unsorted.len() != field.covers.len() - sorted).then(|| {
            let mut list: Vec<u32> = (sorted as u32..field.covers.len() as u32).collect();
            list.sort_unstable_by_key(|&c| field.nodes[c as usize]);
            list
        });
        let later = self.later.as_deref().unwrap_or(&field.unsorted);
        row_ranges(&self.grid, later, |&c| field.nodes[c as usize], &mut self.rows, |r| &mut r.later);
    }
}

/// For every interior row, the range of `list` (covers in node order, `node` of each) on the
/// row's interior nodes, as `range(row)`; plane by plane, in parallel where built so. The halo
/// nodes between rows are never covered by a mapping, but may be by `SolidField::add`: they are
/// skipped.
fn row_ranges<T: Sync>(
    grid: &Grid,
    list: &[T],
    node: impl Fn(&T) -> usize + Sync,
    rows: &mut [RowCovers],
    range: fn(&mut RowCovers) -> &mut Range<usize>,
) {
    let (nx, ny, len) = (grid.n[0], grid.n[1], list.len());
    let plane = |z: usize, rows: &mut [RowCovers]| {
        let first = grid.index(1, 1, z);
        let mut p = list.partition_point(|t| node(t) < first);
        for (y, row) in (1..=ny).zip(rows) {
            let (start, end) = (grid.index(1, y, z), grid.index(1, y, z) + nx);
            while p < len && node(&list[p]) < start {
                p += 1;
            }
            let from = p;
            while p < len && node(&list[p]) < end {
                p += 1;
            }
            *range(row) = from..p;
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

/// The covers of every interior row (row `z ny + y - 1`) of one field.
pub struct CoverRows<'a> {
    field: &'a SolidField,
    /// The field's index, or one of this lattice's where the field keeps one of another.
    index: Cow<'a, RowIndex>,
}

impl<'a> CoverRows<'a> {
    /// The field's index of its rows' covers on `grid`, built where the field has none (the
    /// first sweep since its covers moved) and kept by the field.
    pub fn new(grid: &Grid, field: &'a SolidField) -> CoverRows<'a> {
        let kept = field.row_index.get_or_init(|| RowIndex::new(grid, field));
        // a field swept on another lattice than its index's (not so in a run) gets one of its own
        let index = if kept.grid == *grid { Cow::Borrowed(kept) } else { Cow::Owned(RowIndex::new(grid, field)) };
        CoverRows { field, index }
    }

    /// The covers after the sorted run, by node.
    #[inline(always)]
    fn later(&self) -> &[u32] {
        self.index.later.as_deref().unwrap_or(&self.field.unsorted)
    }

    /// The sorted run's covers of row `z ny + y - 1`, if there is such a row (tombstones
    /// included; what `prefetch_solids` asks for ahead of the sweep).
    #[inline(always)]
    pub fn run_of(&self, row: usize) -> Option<&[super::solid_field::Cover]> {
        self.index.rows.get(row).map(|r| &self.field.covers[r.run.clone()])
    }

    /// The covers of row `z ny + y - 1`.
    #[inline(always)]
    pub fn row(&self, row: usize) -> RowCovers {
        self.index.rows[row].clone()
    }

    /// The covers of `covers` on nodes before `end`, taken off its front (a row's chunks are
    /// taken in order).
    #[inline(always)]
    pub fn take(&self, covers: &mut RowCovers, end: usize) -> RowCovers {
        let (nodes, later_covers) = (&self.field.nodes, self.later());
        let (run, later) = (covers.run.start, covers.later.start);
        while covers.run.start < covers.run.end && nodes[covers.run.start] < end {
            covers.run.start += 1;
        }
        while covers.later.start < covers.later.end && nodes[later_covers[covers.later.start] as usize] < end {
            covers.later.start += 1;
        }
        RowCovers { run: run..covers.run.start, later: later..covers.later.start }
    }

    /// The (node, cover index) of each cover of `covers` other than tombstones, in node order
    /// (the run's merged with the later ones). An iterator rather than a closure per cover:
    /// a closure is not inlined into the row kernel's instruction-set variants.
    #[inline(always)]
    pub fn in_node_order(&self, covers: &RowCovers) -> InNodeOrder<'_> {
        InNodeOrder { field: self.field, run: covers.run.clone(), later: &self.later()[covers.later.clone()] }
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
        // the index the field keeps (from an earlier sweep, where its covers have not moved
        // since) is the one its covers give now
        let kept = field.row_index.get().expect("CoverRows::new leaves the field its index");
        assert!(*kept == RowIndex::new(grid, field), "the field kept a stale index of its rows' covers");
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

    /// The field keeps its rows' index while a mapping changes fractions only, brings it up to
    /// date where a sphere is patched onto other nodes, and drops it where the covers are put
    /// in node order or a node is added; the next sweep's index is then built again, and a
    /// lattice other than the kept index's gets its own. Each is checked against a fresh index.
    #[test]
    fn the_rows_index_is_kept_while_no_cover_moves() {
        use crate::psm::mapping::map_spheres;
        // 40 spheres: one with new nodes is patched in (more than 1 in 32 assemble the field)
        let grid = Grid::single([48, 40, 12], ZBoundary::Walls { top_velocity: [0.0; 2] });
        let mut spheres = crate::psm::mapping::tests::random_spheres(40, [48.0, 40.0, 12.0], 1.5, 0.5, 3);
        let mut field = SolidField::empty(grid.n_nodes());
        map_spheres(&grid, &spheres, &mut field);
        assert!(field.row_index.get().is_none(), "a fresh mapping has no index yet");
        assert_rows_visit_every_cover(&grid, &field);
        let first = field.row_index.get().cloned().expect("the sweep's rows keep the index");
        // every sphere by 1e-9: new fractions on the same nodes
        spheres.iter_mut().for_each(|s| s.centre[0] += 1e-9);
        map_spheres(&grid, &spheres, &mut field);
        assert_eq!(field.remapped, spheres.len());
        assert!(field.row_index.get() == Some(&first), "fractions in place dropped the index");
        assert_rows_visit_every_cover(&grid, &field);
        // one sphere onto other nodes: patched in, the index brought up to date
        spheres[4].centre[1] += 1.3;
        map_spheres(&grid, &spheres, &mut field);
        assert!(field.patched, "the move was not patched in");
        assert!(field.row_index.get().is_some_and(|i| *i != first), "the patch left the index as it was");
        assert_rows_visit_every_cover(&grid, &field);
        // put in node order: the index dropped
        field.order_by_node();
        assert!(field.row_index.get().is_none(), "ordering kept the index");
        assert_rows_visit_every_cover(&grid, &field);
        // a node added by hand
        let free = (0..grid.n_nodes()).find(|&n| field.cover_of(n).is_none() && grid.coords(n).0 == 5).unwrap();
        field.add(free, 0, 0.25);
        assert!(field.row_index.get().is_none(), "an added node left the index");
        assert_rows_visit_every_cover(&grid, &field);
        // a lattice other than the kept index's: an index of its own, the kept one left alone
        let kept = field.row_index.get().cloned().unwrap();
        let other = Grid::single([48, 40, 10], ZBoundary::Walls { top_velocity: [0.0; 2] });
        let rows = CoverRows::new(&other, &field);
        assert!(*rows.index == RowIndex::new(&other, &field));
        assert!(field.row_index.get() == Some(&kept));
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
