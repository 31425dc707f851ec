//! Clusters (connected components, by union-find), their unwrapped coordinates and winding.
//!
//! A breadth-first walk over each cluster gives every sphere an image offset; a bond whose two
//! ends disagree with their offsets closes a cycle that wraps the periodic box, and the cluster
//! percolates (non-zero winding in x or y).

use super::BondGraph;
use crate::io::dump::Frame;
use petgraph::unionfind::UnionFind;

#[derive(Clone, Debug)]
pub struct Clusters {
    /// Cluster label of each sphere (0..count).
    pub label: Vec<usize>,
    /// Members of each cluster.
    pub members: Vec<Vec<usize>>,
    /// Whether each cluster wraps the box in x or y.
    pub wraps: Vec<bool>,
    /// Positions unwrapped within each cluster (meaningful for clusters that do not wrap).
    pub unwrapped: Vec<[f64; 2]>,
}

impl Clusters {
    pub fn find(frame: &Frame, g: &BondGraph) -> Clusters {
        let n = g.n;
        let mut uf = UnionFind::<usize>::new(n);
        for b in &g.bonds {
            uf.union(b.i, b.j);
        }
        let roots = uf.into_labeling();
        let mut label = vec![usize::MAX; n];
        let mut members: Vec<Vec<usize>> = Vec::new();
        let mut root_label = vec![usize::MAX; n];
        for i in 0..n {
            let r = roots[i];
            if root_label[r] == usize::MAX {
                root_label[r] = members.len();
                members.push(Vec::new());
            }
            label[i] = root_label[r];
            members[label[i]].push(i);
        }
        // Image offsets by a walk over each cluster.
        let bx = &frame.bx;
        let mut offset: Vec<Option<[i32; 2]>> = vec![None; n];
        let mut wraps = vec![false; members.len()];
        let mut unwrapped = frame.pos.clone();
        let mut queue = std::collections::VecDeque::new();
        for (c, m) in members.iter().enumerate() {
            let root = m[0];
            offset[root] = Some([0, 0]);
            queue.push_back(root);
            while let Some(i) = queue.pop_front() {
                let oi = offset[i].unwrap_or([0, 0]);
                for &k in &g.adjacency[i] {
                    let (j, _, s) = g.neighbour(k, i);
                    let oj = [oi[0] + s[0], oi[1] + s[1]];
                    match offset[j] {
                        None => {
                            offset[j] = Some(oj);
                            queue.push_back(j);
                        }
                        Some(o) if o != oj => wraps[c] = true,
                        _ => {}
                    }
                }
            }
            for &i in m {
                let o = offset[i].unwrap_or([0, 0]);
                unwrapped[i] = [frame.pos[i][0] + o[0] as f64 * bx.len[0], frame.pos[i][1] + o[1] as f64 * bx.len[1]];
            }
        }
        Clusters { label, members, wraps, unwrapped }
    }

    pub fn count(&self) -> usize {
        self.members.len()
    }

    pub fn largest(&self) -> usize {
        self.members.iter().map(Vec::len).max().unwrap_or(0)
    }

    /// Size of the cluster of each sphere.
    pub fn size_of_each(&self) -> Vec<usize> {
        self.label.iter().map(|&c| self.members[c].len()).collect()
    }

    /// Number of clusters of each size: (size, count), sizes increasing.
    pub fn size_histogram(&self) -> Vec<(usize, usize)> {
        let mut h = std::collections::BTreeMap::new();
        for m in &self.members {
            *h.entry(m.len()).or_insert(0) += 1;
        }
        h.into_iter().collect()
    }

    /// Mass-weighted centre of mass of cluster c (unwrapped), weights a^3.
    pub fn centre(&self, c: usize, radius: &[f64]) -> [f64; 2] {
        let (mut s, mut w) = ([0.0, 0.0], 0.0);
        for &i in &self.members[c] {
            let m = radius[i].powi(3).max(1e-300);
            s[0] += m * self.unwrapped[i][0];
            s[1] += m * self.unwrapped[i][1];
            w += m;
        }
        [s[0] / w, s[1] / w]
    }
}
