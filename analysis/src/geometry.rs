//! The periodic box in the x-y plane and a cell list for pair searches.

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeriodicBox {
    pub lo: [f64; 2],
    pub len: [f64; 2],
}

impl PeriodicBox {
    pub fn new(lo: [f64; 2], len: [f64; 2]) -> PeriodicBox {
        PeriodicBox { lo, len }
    }
    pub fn area(&self) -> f64 {
        self.len[0] * self.len[1]
    }
    /// The position mapped into [lo, lo + len).
    pub fn wrap(&self, p: [f64; 2]) -> [f64; 2] {
        let mut q = p;
        for d in 0..2 {
            q[d] = self.lo[d] + (p[d] - self.lo[d]).rem_euclid(self.len[d]);
            if q[d] >= self.lo[d] + self.len[d] {
                q[d] = self.lo[d];
            }
        }
        q
    }
    /// Minimum-image displacement from a to b.
    pub fn delta(&self, a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
        let mut d = [b[0] - a[0], b[1] - a[1]];
        for (dk, lk) in d.iter_mut().zip(self.len) {
            *dk -= lk * (*dk / lk).round();
        }
        d
    }
    /// Integer image shift s with b + s L = a + d, for a displacement d from a to (an image of) b.
    pub fn image_shift(&self, a: [f64; 2], b: [f64; 2], d: [f64; 2]) -> [i32; 2] {
        [((a[0] + d[0] - b[0]) / self.len[0]).round() as i32, ((a[1] + d[1] - b[1]) / self.len[1]).round() as i32]
    }
}

/// Every pair (i < j) closer than `cutoff` under the minimum image, with the displacement from i
/// to j. A cell list when the box holds at least 3 cells a side, all pairs otherwise.
pub fn pairs_within(
    bx: &PeriodicBox,
    pos: &[[f64; 2]],
    cutoff: f64,
    mut visit: impl FnMut(usize, usize, [f64; 2], f64),
) {
    let n = pos.len();
    let rc2 = cutoff * cutoff;
    let ncell = [(bx.len[0] / cutoff).floor() as usize, (bx.len[1] / cutoff).floor() as usize];
    if ncell[0] < 3 || ncell[1] < 3 || n < 64 {
        for i in 0..n {
            for j in i + 1..n {
                let d = bx.delta(pos[i], pos[j]);
                let r2 = d[0] * d[0] + d[1] * d[1];
                if r2 < rc2 {
                    visit(i, j, d, r2);
                }
            }
        }
        return;
    }
    let wrapped: Vec<[f64; 2]> = pos.iter().map(|&p| bx.wrap(p)).collect();
    let cell_of = |p: [f64; 2]| -> usize {
        let cx = (((p[0] - bx.lo[0]) / bx.len[0] * ncell[0] as f64) as usize).min(ncell[0] - 1);
        let cy = (((p[1] - bx.lo[1]) / bx.len[1] * ncell[1] as f64) as usize).min(ncell[1] - 1);
        cx + ncell[0] * cy
    };
    // Counting sort of the atoms by cell.
    let ncells = ncell[0] * ncell[1];
    let mut start = vec![0usize; ncells + 1];
    let cells: Vec<usize> = wrapped.iter().map(|&p| cell_of(p)).collect();
    for &c in &cells {
        start[c + 1] += 1;
    }
    for c in 0..ncells {
        start[c + 1] += start[c];
    }
    let mut fill = start.clone();
    let mut order = vec![0usize; n];
    for (i, &c) in cells.iter().enumerate() {
        order[fill[c]] = i;
        fill[c] += 1;
    }
    // Half stencil: the cell itself and 4 of its 8 neighbours.
    const STENCIL: [(isize, isize); 5] = [(0, 0), (1, 0), (-1, 1), (0, 1), (1, 1)];
    for cy in 0..ncell[1] {
        for cx in 0..ncell[0] {
            let c = cx + ncell[0] * cy;
            for &(ox, oy) in &STENCIL {
                let nx = (cx as isize + ox).rem_euclid(ncell[0] as isize) as usize;
                let ny = (cy as isize + oy).rem_euclid(ncell[1] as isize) as usize;
                let c2 = nx + ncell[0] * ny;
                for a in start[c]..start[c + 1] {
                    let i = order[a];
                    let b0 = if c2 == c { a + 1 } else { start[c2] };
                    for &j in &order[b0..start[c2 + 1]] {
                        let d = bx.delta(wrapped[i], wrapped[j]);
                        let r2 = d[0] * d[0] + d[1] * d[1];
                        if r2 < rc2 {
                            if i < j {
                                visit(i, j, d, r2)
                            } else {
                                visit(j, i, [-d[0], -d[1]], r2)
                            }
                        }
                    }
                }
            }
        }
    }
}
