//! Momentum exchange: the force and torque on each sphere from the nodes it covers (lattice
//! units; `units.rs` converts them).

use super::{Cover, CoverRows, SolidField, MAX_COVER};
use crate::lattice::Grid;
use nalgebra::Vector3;

/// Force and torque on one sphere entry in lattice units (torque about its centre).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SphereMomentum {
    pub force: [f64; 3],
    pub torque: [f64; 3],
}

/// The momentum each covered node gives each of its spheres in one sweep (lattice units),
/// indexed by cover: the first sphere's dense (the only sphere at most covered nodes), the
/// further ones apart and written only where a node has them, so a sweep writes, and the sums
/// read, 24 B per cover where one sphere covers the node (not 24 B times MAX_COVER).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MomentumExchange {
    pub first: Vec<[f64; 3]>,
    pub further: Vec<[[f64; 3]; MAX_COVER - 1]>,
}

impl MomentumExchange {
    /// Room for `covers` covers (entries are written by the sweep, not cleared here).
    pub fn resize(&mut self, covers: usize) {
        self.first.resize(covers, [0.0; 3]);
        self.further.resize(covers, [[0.0; 3]; MAX_COVER - 1]);
    }

    pub fn for_covers(covers: usize) -> MomentumExchange {
        let mut m = MomentumExchange::default();
        m.resize(covers);
        m
    }

    pub fn len(&self) -> usize {
        self.first.len()
    }

    pub fn is_empty(&self) -> bool {
        self.first.is_empty()
    }

    /// Sphere slot `slot` of cover `cover`.
    #[inline(always)]
    pub fn get(&self, cover: usize, slot: usize) -> [f64; 3] {
        if slot == 0 {
            self.first[cover]
        } else {
            self.further[cover][slot - 1]
        }
    }

    /// Bytes held.
    pub fn bytes(&self) -> usize {
        self.first.capacity() * std::mem::size_of::<[f64; 3]>()
            + self.further.capacity() * std::mem::size_of::<[[f64; 3]; MAX_COVER - 1]>()
    }
}

/// Sum the per-node momentum exchange of one sweep onto the spheres. `centres[j]` is entry j's
/// centre in lattice units. Each node contributes `F` and `(x_node - X) x F`, added in node
/// order (the order of each entry's slots), so the sums do not depend on the thread count. The
/// lattice is read in node order too, in bands of rows (see `Bands`): each band sums the entries
/// whose centres lie in it over the rows they can cover, visiting each row's covers in node
/// order (`CoverRows`), so the covers and the exchange are read as streams, as the sweep wrote
/// them. Only interior nodes count: the sweep writes the exchange of no other.
pub fn momentum_exchange(
    grid: &Grid,
    field: &SolidField,
    exchange: &MomentumExchange,
    centres: &[[f64; 3]],
    out: &mut [SphereMomentum],
) {
    out.fill(SphereMomentum::default());
    let bands = Bands::new(grid, field, centres);
    let cover_rows = CoverRows::new(grid, field);
    let ny = grid.n[1];
    let sum_band = |b: usize| {
        // indexed by entry (zeroing 48 B per entry costs less than an index per slot)
        let mut sums = vec![SphereMomentum::default(); centres.len()];
        let band = Band { b: b as u32, of: &bands.band, centres, exchange };
        // the covered rows are the interior ones
        let (y0, y1) = (bands.rows[b].0.max(1), bands.rows[b].1.min(ny));
        for z in 0..grid.n[2] {
            for y in y0..=y1 {
                let row = grid.index(0, y, z);
                let covers = cover_rows.row(z * ny + y - 1);
                if covers.later.is_empty() {
                    // (most rows) the run alone, without a closure per cover
                    for c in covers.run {
                        let cover = &field.covers[c];
                        if cover.count > 0 {
                            band.add(&mut sums, grid.position(field.nodes[c] - row, y, z), c, cover);
                        }
                    }
                } else {
                    cover_rows.for_each_in_node_order(&covers, |n, c, cover| {
                        band.add(&mut sums, grid.position(n - row, y, z), c, cover);
                    });
                }
            }
        }
        sums
    };
    #[cfg(feature = "parallel")]
    let sums: Vec<Vec<SphereMomentum>> = {
        use rayon::prelude::*;
        (0..bands.rows.len()).into_par_iter().map(sum_band).collect()
    };
    #[cfg(not(feature = "parallel"))]
    let sums: Vec<Vec<SphereMomentum>> = (0..bands.rows.len()).map(sum_band).collect();
    for (owned, sums) in bands.owned.iter().zip(sums) {
        for &j in owned {
            out[j as usize] = sums[j as usize];
        }
    }
}

/// What one band's sums read: the band's number, each entry's band, centre and the exchange.
struct Band<'a> {
    b: u32,
    of: &'a [u32],
    centres: &'a [[f64; 3]],
    exchange: &'a MomentumExchange,
}

impl Band<'_> {
    /// Add the loads of cover `c` (at `position`) to the band's entries among its spheres.
    #[inline(always)]
    fn add(&self, sums: &mut [SphereMomentum], position: [f64; 3], c: usize, cover: &Cover) {
        let pos = Vector3::from(position);
        for slot in 0..cover.count {
            let j = cover.sphere[slot] as usize;
            if self.of.get(j) != Some(&self.b) {
                continue;
            }
            let m = &mut sums[j];
            let lever = pos - Vector3::from(self.centres[j]);
            let f = Vector3::from(self.exchange.get(c, slot));
            let t = lever.cross(&f);
            for k in 0..3 {
                m.force[k] += f[k];
                m.torque[k] += t[k];
            }
        }
    }
}

/// The entries split by the rows of their centres, for `momentum_exchange`: each band sums its
/// own entries over the rows they can cover (its rows, widened by the radii and the mapping's
/// reach, from where the entry's nodes were mapped); one band over every row where the field
/// was not built by `map_spheres` and so cannot say where its entries' nodes are.
struct Bands {
    /// Each entry's band.
    band: Vec<u32>,
    /// Each band's entries, and the (first, last) rows it reads.
    owned: Vec<Vec<u32>>,
    rows: Vec<(usize, usize)>,
}

impl Bands {
    fn new(grid: &Grid, field: &SolidField, centres: &[[f64; 3]]) -> Bands {
        let last_row = grid.n[1] + 1;
        #[cfg(feature = "parallel")]
        let threads = rayon::current_num_threads();
        #[cfg(not(feature = "parallel"))]
        let threads = 1;
        // where each entry's nodes were computed (within the map tolerance of its centre)
        let known = field.from_mapped && field.mapped_at.len() == centres.len();
        let count = if known { threads.clamp(1, grid.n[1].div_ceil(16).max(1)) } else { 1 };
        let mut bands = Bands {
            band: Vec::with_capacity(centres.len()),
            owned: vec![Vec::new(); count],
            rows: vec![(usize::MAX, 0); count],
        };
        for j in 0..centres.len() {
            let (c, radius) = if known { field.mapped_at[j] } else { (centres[j], f64::INFINITY) };
            // the centre's row, from position(_, y, _) = offset + y - 1/2 (NaN goes to row 0)
            let row = (c[1] - grid.offset[1] as f64 + 0.5).clamp(0.0, last_row as f64);
            let b = ((row * count as f64 / (last_row + 1) as f64) as usize).min(count - 1);
            // the mapping's node box reaches radius + 1 from the centre, rounded outwards
            let reach = radius + 2.0;
            let (lo, hi) =
                ((row - reach).floor().max(0.0) as usize, (row + reach).ceil().min(last_row as f64) as usize);
            let rows = &mut bands.rows[b];
            *rows = (rows.0.min(lo), rows.1.max(hi));
            bands.band.push(b as u32);
            bands.owned[b].push(j as u32);
        }
        if !known {
            bands.rows[0] = (0, last_row);
        }
        bands
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lattice::ZBoundary;

    #[test]
    fn lever_arm() {
        let grid = Grid::single([8, 8, 8], ZBoundary::Periodic);
        let mut field = SolidField::empty(grid.n_nodes());
        let n = grid.index(3, 2, 1); // position (2.5, 1.5, 1.5)
        field.add(n, 0, 1.0);
        let exchange = MomentumExchange { first: vec![[0.0, 2.0, 0.0]], further: vec![[[0.0; 3]; MAX_COVER - 1]] };
        let mut out = [SphereMomentum::default()];
        momentum_exchange(&grid, &field, &exchange, &[[1.5, 1.5, 1.5]], &mut out);
        assert_eq!(out[0].force, [0.0, 2.0, 0.0]);
        // r = (1, 0, 0), F = (0, 2, 0): T = r x F = (0, 0, 2)
        assert_eq!(out[0].torque, [0.0, 0.0, 2.0]);
    }

    /// Each entry's sums over its slots (its nodes in node order), entry by entry: what the
    /// banded pass must give, to the bit.
    fn sums_by_slots(
        grid: &Grid,
        field: &SolidField,
        exchange: &MomentumExchange,
        centres: &[[f64; 3]],
    ) -> Vec<SphereMomentum> {
        let mut out = vec![SphereMomentum::default(); centres.len()];
        for (j, m) in out.iter_mut().enumerate() {
            for &(cover, slot) in field.sphere_slots.get(j).into_iter().flatten() {
                let (cover, slot) = (cover as usize, slot as usize);
                if field.covers[cover].sphere[slot] as usize != j {
                    continue; // evicted from a node of more than MAX_COVER entries
                }
                let (x, y, z) = grid.coords(field.nodes[cover]);
                let lever = Vector3::from(grid.position(x, y, z)) - Vector3::from(centres[j]);
                let f = Vector3::from(exchange.get(cover, slot));
                let t = lever.cross(&f);
                for k in 0..3 {
                    m.force[k] += f[k];
                    m.torque[k] += t[k];
                }
            }
        }
        out
    }

    /// Overlapping spheres (nodes of up to MAX_COVER and more entries), some centred off this
    /// rank's lattice, on 1 to 3 bands; then a field patched out of node order: the banded
    /// sums are the sums over each entry's slots, to the bit.
    #[test]
    fn the_banded_sums_are_the_sums_over_each_entrys_slots_bitwise() {
        use crate::psm::map_spheres;
        let grid = Grid {
            n: [40, 36, 12],
            offset: [3, 5, 0],
            global: [60, 60, 12],
            z_boundary: ZBoundary::Walls { top_velocity: [0.0; 2] },
        };
        let mut spheres = crate::psm::mapping::tests::random_spheres(150, [48.0, 46.0, 12.0], 1.5, 1.0, 17);
        let mut field = SolidField::empty(grid.n_nodes());
        field.set_map_tolerance(0.05);
        for round in 0..2 {
            map_spheres(&grid, &spheres, &mut field);
            if round == 1 {
                // spheres moved far enough to change nodes, patched in: tombstones and covers out
                // of node order (a sphere that shares a full cover has the field assembled again)
                let mut k = 0;
                while field.unsorted.is_empty() || field.tombstones == 0 {
                    spheres[k].centre[0] += 0.7;
                    map_spheres(&grid, &spheres, &mut field);
                    k += 1;
                }
            }
            let covers = field.covers.len();
            let value =
                |c: usize, k: usize| [(c * 7 + k) as f64 * 1e-3 - 0.5, 1.0 / (1 + c + k) as f64, (c % 13) as f64 - 6.0];
            let exchange = MomentumExchange {
                first: (0..covers).map(|c| value(c, 0)).collect(),
                further: (0..covers).map(|c| std::array::from_fn(|k| value(c, k + 1))).collect(),
            };
            let centres: Vec<[f64; 3]> = spheres.iter().map(|s| s.centre).collect();
            let expected = sums_by_slots(&grid, &field, &exchange, &centres);
            assert!(expected.iter().filter(|m| m.force != [0.0; 3]).count() > 100);
            assert!(field.covers.iter().any(|c| c.count == MAX_COVER), "no full cover: the test misses evictions");
            for threads in [1, 2, 3] {
                let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
                let mut out = vec![SphereMomentum::default(); centres.len()];
                pool.install(|| momentum_exchange(&grid, &field, &exchange, &centres, &mut out));
                assert_eq!(out, expected, "round {round}, {threads} threads");
            }
            if round == 0 {
                assert_eq!(field.out_of_order(), 0, "an assembled field is in node order");
            }
        }
    }
}
