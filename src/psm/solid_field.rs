//! The solid field of one LB step: for every node covered by spheres, which spheres, their
//! solid fractions and solid velocities. Uncovered nodes take the plain BGK path.

use super::LatticeSphere;

/// At most this many spheres share one node; more (a rare triple junction) keep the largest.
pub const MAX_COVER: usize = 4;

/// The spheres covering one node.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Cover {
    pub count: usize,
    /// Index of the sphere entry (owned + ghost order of the coupling call).
    pub sphere: [u32; MAX_COVER],
    /// Solid fraction eps_s of each sphere in this node; the sum is at most 1.
    pub eps: [f64; MAX_COVER],
}

const NONE: u32 = u32::MAX;

#[derive(Clone, Debug, Default)]
pub struct SolidField {
    node_cover: Vec<u32>,
    /// The covers, one per covered node.
    pub covers: Vec<Cover>,
    /// Node index of each cover.
    pub nodes: Vec<usize>,
    /// For each sphere entry, the (cover, slot) pairs it occupies: the momentum sums run per
    /// sphere, in parallel and in a fixed order.
    pub sphere_slots: Vec<Vec<(u32, u8)>>,
    /// The mapped spheres; the solid velocity of a node is computed from them where needed.
    pub spheres: Vec<LatticeSphere>,
}

impl SolidField {
    pub fn empty(n_nodes: usize) -> SolidField {
        SolidField {
            node_cover: vec![NONE; n_nodes],
            covers: Vec::new(),
            nodes: Vec::new(),
            sphere_slots: Vec::new(),
            spheres: Vec::new(),
        }
    }

    pub fn clear(&mut self) {
        for &n in &self.nodes {
            self.node_cover[n] = NONE;
        }
        self.covers.clear();
        self.nodes.clear();
        self.sphere_slots.iter_mut().for_each(Vec::clear);
    }

    /// Make room for `n` sphere entries.
    pub fn reserve_spheres(&mut self, n: usize) {
        if self.sphere_slots.len() < n {
            self.sphere_slots.resize_with(n, Vec::new);
        }
    }

    #[inline(always)]
    pub fn cover_of(&self, node: usize) -> Option<usize> {
        match self.node_cover[node] {
            NONE => None,
            c => Some(c as usize),
        }
    }

    /// Solid velocities u_s = v + omega x (x_node - X) of the spheres of `cover` at the node
    /// at `position` (lattice units).
    #[inline(always)]
    pub fn solid_velocities(&self, cover: &Cover, position: [f64; 3]) -> [[f64; 3]; MAX_COVER] {
        let mut u = [[0.0; 3]; MAX_COVER];
        for s in 0..cover.count {
            let sphere = &self.spheres[cover.sphere[s] as usize];
            let c = sphere.centre;
            u[s] = sphere.surface_velocity([position[0] - c[0], position[1] - c[1], position[2] - c[2]]);
        }
        u
    }

    /// Add sphere `sphere` with fraction `eps` to node `node`.
    pub fn add(&mut self, node: usize, sphere: u32, eps: f64) {
        let c = match self.cover_of(node) {
            Some(c) => c,
            None => {
                self.node_cover[node] = self.covers.len() as u32;
                self.covers.push(Cover::default());
                self.nodes.push(node);
                self.covers.len() - 1
            }
        };
        let cover = &mut self.covers[c];
        let slot = if cover.count < MAX_COVER {
            let k = cover.count;
            cover.sphere[k] = sphere;
            cover.eps[k] = eps;
            cover.count += 1;
            Some(k)
        } else {
            let (k, smallest) =
                (0..MAX_COVER)
                    .map(|k| (k, cover.eps[k]))
                    .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
            if eps > smallest {
                cover.sphere[k] = sphere;
                cover.eps[k] = eps;
                Some(k)
            } else {
                None
            }
        };
        if let Some(k) = slot {
            self.reserve_spheres(sphere as usize + 1);
            self.sphere_slots[sphere as usize].push((c as u32, k as u8));
        }
    }

    /// Rescale the fractions of nodes whose spheres add up past 1.
    pub fn cap_fractions(&mut self) {
        for cover in &mut self.covers {
            let total: f64 = cover.eps[..cover.count].iter().sum();
            if total > 1.0 {
                for e in &mut cover.eps[..cover.count] {
                    *e /= total;
                }
            }
        }
    }

    /// Total solid fraction of node `node`.
    pub fn fraction(&self, node: usize) -> f64 {
        self.cover_of(node).map_or(0.0, |c| self.covers[c].eps[..self.covers[c].count].iter().sum())
    }
}
