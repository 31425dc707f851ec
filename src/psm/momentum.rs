//! Momentum exchange: the force and torque on each sphere from the nodes it covers (lattice
//! units; `units.rs` converts them). The sweep sums each row's covered nodes onto the spheres
//! they cover as it goes (`RowLoads`); the totals then add the rows, in row order.

use crate::memory::prefetch_all;
use std::ops::{Mul, Sub};

/// Force and torque on one sphere entry in lattice units (torque about its centre).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SphereMomentum {
    pub force: [f64; 3],
    pub torque: [f64; 3],
}

impl SphereMomentum {
    /// Add the momentum `force` a node gives the sphere at lever arm `lever` (the node's
    /// position less the sphere's centre, `LatticeSphere::lever`), and its torque `lever x force`.
    #[inline(always)]
    pub fn add_node(&mut self, lever: [f64; 3], force: [f64; 3]) {
        self.add(force, cross(lever, force));
    }

    /// Add a node's momentum `force` and its torque `torque` (`cross(lever, force)`).
    #[inline(always)]
    pub fn add(&mut self, force: [f64; 3], torque: [f64; 3]) {
        for d in 0..3 {
            self.force[d] += force[d];
            self.torque[d] += torque[d];
        }
    }
}

/// The cross product `a x b`, of single values or of lanes of nodes (the same operations in the
/// same order, so that the row kernel's torques are the node path's to the bit).
#[inline(always)]
pub fn cross<V: Copy + Mul<Output = V> + Sub<Output = V>>(a: [V; 3], b: [V; 3]) -> [V; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// The load one row of the lattice gives one sphere entry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RowLoad {
    pub sphere: u32,
    pub load: SphereMomentum,
}

/// What one row's covered nodes give their spheres, summed in node order: each node adds its
/// momentum exchange `F` and `(x_node - X) x F` to each of its spheres, X the sphere's centre.
/// A sphere's nodes in a row are one run (a sphere is convex), which other spheres overlap at
/// their shared nodes only, so the entry a node adds to is looked for among the last
/// `RECENT` entries only; a sphere not among them starts a new entry (also right where an
/// eviction from a full cover splits its run: the totals then add both entries, in row order).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RowLoads(pub Vec<RowLoad>);

/// How many of a row's last entries `RowLoads::add` looks through.
const RECENT: usize = 4;

impl RowLoads {
    pub fn clear(&mut self) {
        self.0.clear();
    }

    /// Add the momentum `force` that a node gives sphere `sphere`, at lever arm `lever` (the
    /// node's position less the sphere's centre, `LatticeSphere::lever`).
    #[inline(always)]
    pub fn add(&mut self, sphere: u32, lever: [f64; 3], force: [f64; 3]) {
        let (k, mut load) = self.latest(sphere);
        load.add_node(lever, force);
        self.put(k, sphere, load);
    }

    /// Where the next node of sphere `sphere` adds, and the sum there so far: the latest entry
    /// of the sphere among the last `RECENT` entries, or None for a new one (starting at zero).
    /// A new entry is not written until `put`: the row's list was last touched a sweep ago,
    /// and reading back a fresh entry would wait for its line to come from memory.
    #[inline(always)]
    pub fn latest(&self, sphere: u32) -> (Option<usize>, SphereMomentum) {
        // every recent entry compared, without stopping at a match: a loop that stops where it
        // finds one is a branch the CPU mispredicts at every other run of nodes
        let n = self.0.len();
        let mut latest = None;
        for k in n.saturating_sub(RECENT)..n {
            latest = if self.0[k].sphere == sphere { Some(k) } else { latest };
        }
        (latest, latest.map_or(SphereMomentum::default(), |k| self.0[k].load))
    }

    /// Write the sum `load` of sphere `sphere` where `latest` said (None: a new entry).
    #[inline(always)]
    pub fn put(&mut self, at: Option<usize>, sphere: u32, load: SphereMomentum) {
        match at {
            Some(k) => self.0[k].load = load,
            None => self.0.push(RowLoad { sphere, load }),
        }
    }
}

/// The loads of one sweep, row by row (row `z ny + y - 1` of the interior), each row's written
/// by the sweep of that row alone.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MomentumExchange {
    pub rows: Vec<RowLoads>,
}

impl MomentumExchange {
    /// Room for `rows` rows (each row's loads are written by the sweep, not cleared here).
    pub fn resize(&mut self, rows: usize) {
        self.rows.resize_with(rows, RowLoads::default);
    }

    /// Bytes held.
    pub fn bytes(&self) -> usize {
        self.rows.capacity() * std::mem::size_of::<RowLoads>()
            + self.rows.iter().map(|r| r.0.capacity() * std::mem::size_of::<RowLoad>()).sum::<usize>()
    }
}

/// The force and torque on each sphere entry from one sweep. The rows go in two parts of about
/// equal numbers of loads, each part's loads added in row order (the two in parallel with the
/// `parallel` feature), and the second part's sums then added to the first's: the split depends
/// on the rows only, so the sums are the same on any number of threads. Entries no covered node
/// names get zero.
pub fn momentum_exchange(exchange: &MomentumExchange, out: &mut [SphereMomentum]) {
    let rows = &exchange.rows;
    let (first, second) = rows.split_at(halfway(rows));
    let mut later = vec![SphereMomentum::default(); out.len()];
    let sum = |rows: &[RowLoads], out: &mut [SphereMomentum]| {
        out.fill(SphereMomentum::default());
        for (i, row) in rows.iter().enumerate() {
            // each row's list is its own allocation, last written during the sweep (most of
            // them out of the caches by its end): ask for the lists a few rows ahead
            if let Some(next) = rows.get(i + SUM_AHEAD) {
                prefetch_all(&next.0);
            }
            for e in &row.0 {
                out[e.sphere as usize].add(e.load.force, e.load.torque);
            }
        }
    };
    #[cfg(feature = "parallel")]
    rayon::join(|| sum(first, out), || sum(second, &mut later));
    #[cfg(not(feature = "parallel"))]
    {
        sum(first, out);
        sum(second, &mut later);
    }
    for (o, l) in out.iter_mut().zip(&later) {
        o.add(l.force, l.torque);
    }
}

/// How many rows ahead `momentum_exchange` asks for a row's loads: after a paper-size sweep
/// (480 x 480 x 12, 7334 spheres) the sums took 0.47-1.31 ms asking 2, 4 or 8 rows ahead
/// against 0.71-2.17 ms without (`sweep_time spheres`, a temporary build alternating the
/// four, 1 and 2 threads, 2026-12-25); 4 is in the middle.
const SUM_AHEAD: usize = 4;

/// The first row of the second part: where the loads of the rows before reach half of all.
fn halfway(rows: &[RowLoads]) -> usize {
    let total: usize = rows.iter().map(|r| r.0.len()).sum();
    if total == 0 {
        return 0;
    }
    let mut before = 0;
    rows.iter()
        .position(|r| {
            before += r.0.len();
            2 * before >= total
        })
        .map_or(rows.len(), |k| k + 1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    fn exchange_for_rows(rows: usize) -> MomentumExchange {
        let mut m = MomentumExchange::default();
        m.resize(rows);
        m
    }

    #[test]
    fn lever_arm() {
        let mut row = RowLoads::default();
        // r = (1, 0, 0), F = (0, 2, 0)
        row.add(0, [1.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
        let exchange = MomentumExchange { rows: vec![row] };
        let mut out = [SphereMomentum::default()];
        momentum_exchange(&exchange, &mut out);
        assert_eq!(out[0].force, [0.0, 2.0, 0.0]);
        // T = r x F = (0, 0, 2)
        assert_eq!(out[0].torque, [0.0, 0.0, 2.0]);
    }

    /// Each sphere's nodes are added in node order within a row, the rows in row order within
    /// each of the two parts (split where half of the loads are in the rows before), and the
    /// second part's sums to the first's, whatever the spheres' order along the row.
    #[test]
    fn rows_add_in_node_order_then_row_order() {
        let f = |k: u32| [1.0 / (k + 3) as f64, 0.1 * k as f64, 1e-3 * (k * k) as f64];
        let lever = |k: u32, s: u32| [0.5 + k as f64 - 1.25 * s as f64, (k % 3) as f64, 1.75];
        // four rows: spheres 2, 0, 2, 1, 0 along the first (3 loads); 1 alone; 0 and 2; 1 and 2
        let rows = [vec![2, 0, 2, 1, 0], vec![1], vec![0, 2, 2], vec![1, 2]];
        let mut exchange = exchange_for_rows(rows.len());
        let mut k = 0;
        // the sums of each part: rows 0 and 1 (4 of the 8 loads), then rows 2 and 3
        let mut parts = [[SphereMomentum::default(); 4]; 2];
        for (r, spheres) in rows.iter().enumerate() {
            let mut partial = [SphereMomentum::default(); 4];
            for &s in spheres {
                exchange.rows[r].add(s, lever(k, s), f(k));
                let t = Vector3::from(lever(k, s)).cross(&Vector3::from(f(k)));
                for d in 0..3 {
                    partial[s as usize].force[d] += f(k)[d];
                    partial[s as usize].torque[d] += t[d];
                }
                k += 1;
            }
            let part = &mut parts[usize::from(r >= 2)];
            for s in 0..3 {
                if spheres.contains(&(s as u32)) {
                    for d in 0..3 {
                        part[s].force[d] += partial[s].force[d];
                        part[s].torque[d] += partial[s].torque[d];
                    }
                }
            }
            let distinct: std::collections::BTreeSet<_> = spheres.iter().collect();
            assert_eq!(exchange.rows[r].0.len(), distinct.len());
        }
        assert_eq!(halfway(&exchange.rows), 2);
        let mut expected = parts[0];
        for s in 0..4 {
            expected[s].add(parts[1][s].force, parts[1][s].torque);
        }
        let mut out = [SphereMomentum::default(); 4];
        momentum_exchange(&exchange, &mut out);
        assert_eq!(out, expected);
        assert_eq!(out[3], SphereMomentum::default());
        // rows without loads, or none at all
        assert_eq!(halfway(&exchange_for_rows(3).rows), 0);
        assert_eq!(halfway(&[]), 0);
    }
}
