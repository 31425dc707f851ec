//! `held_loads partial`: the part of each sphere's load that LAMMPS-LBM-PSM holds between LB
//! updates, as a control (docs/GELATION.md). On LB steps every sphere gets its whole load; in
//! between only the part from the nodes of its owner's sub-domain on the centre's side of
//! every periodic boundary.
//!
//! With the ranks' sub-domains that part is the owned entry's own load (a ghost entry's nodes
//! lie on another rank or across a periodic boundary). With a virtual grid of Px x Py blocks,
//! each entry whose nodes may reach past its block is mapped as two pieces, one clipped to the
//! nodes inside the block that holds its centre and one to the others (`NodeClip`): the first
//! is the entry's held part, the two together its whole load. An entry whose centre lies outside
//! the box is a periodic image: its nodes are across a periodic boundary and it holds nothing.

use crate::error::Result;
use crate::fix_error;
use crate::params::HeldLoads;
use crate::psm::{LatticeSphere, NodeClip, SphereMomentum};

/// The virtual grid's blocks: `width` nodes along x and y each, `nodes` in all.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Blocks {
    width: [usize; 2],
    nodes: [usize; 2],
}

impl Blocks {
    /// The blocks of a Px x Py grid over a lattice of `nodes` nodes along x and y; an error
    /// unless both split into whole lattice planes.
    pub fn new([px, py]: [u32; 2], nodes: [usize; 2]) -> Result<Blocks> {
        let (px, py) = (px as usize, py as usize);
        if !nodes[0].is_multiple_of(px) || !nodes[1].is_multiple_of(py) {
            return Err(fix_error!(
                "held_loads partial {px} {py}: the lattice has {} x {} nodes along x and y, which {px} x {py} \
                 equal blocks do not split into whole lattice planes (Px must divide {} and Py {})",
                nodes[0],
                nodes[1],
                nodes[0],
                nodes[1]
            ));
        }
        Ok(Blocks { width: [nodes[0] / px, nodes[1] / py], nodes })
    }

    /// The block that holds lattice position `centre` (from the box's lower corner), as its
    /// node ranges along x and y; None outside the box (a periodic image).
    fn holding(&self, centre: [f64; 3]) -> Option<[[usize; 2]; 2]> {
        let range = |k: usize| {
            let node = centre[k].floor();
            (node >= 0.0 && node < self.nodes[k] as f64).then(|| {
                let first = (node as usize / self.width[k]) * self.width[k];
                [first, first + self.width[k]]
            })
        };
        Some([range(0)?, range(1)?])
    }
}

/// What an entry holds between LB updates.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Held {
    /// Its whole load (an owned entry, or one inside its block).
    All,
    /// Nothing (a ghost of the ranks' sub-domains, or a periodic image).
    Nothing,
    /// Its piece inside its block; `rest` is the index of the piece outside it.
    Inside { rest: usize },
}

/// `held_loads` for the coupling calls of one fix: the mode, the virtual grid's blocks, and for
/// the last call the spheres' clips (the entries, then the pieces outside their blocks) and
/// what each entry holds.
#[derive(Clone, Debug)]
pub struct HeldParts {
    mode: HeldLoads,
    blocks: Option<Blocks>,
    held: Vec<Held>,
    clips: Vec<Option<NodeClip>>,
}

impl HeldParts {
    /// `mode` on a lattice of `nodes` nodes along x and y; an error for a virtual grid whose
    /// blocks are not whole lattice planes.
    pub fn new(mode: HeldLoads, nodes: [usize; 2]) -> Result<HeldParts> {
        let blocks = match mode {
            HeldLoads::Partial(Some(grid)) => Some(Blocks::new(grid, nodes)?),
            _ => None,
        };
        Ok(HeldParts { mode, blocks, held: Vec::new(), clips: Vec::new() })
    }

    /// Prepare the entries `spheres` (the first `n_owned` owned) for mapping: with a virtual
    /// grid, the pieces outside their blocks are appended to `spheres`, and `clips` then says
    /// how to map each.
    pub fn split(&mut self, n_owned: usize, spheres: &mut Vec<LatticeSphere>) {
        let n = spheres.len();
        self.held.clear();
        self.clips.clear();
        match (self.mode, self.blocks) {
            (HeldLoads::Whole, _) => {}
            (HeldLoads::Partial(_), None) => {
                self.held.extend((0..n).map(|j| if j < n_owned { Held::All } else { Held::Nothing }));
            }
            (HeldLoads::Partial(_), Some(blocks)) => {
                self.clips.resize(n, None);
                for j in 0..n {
                    let s = spheres[j];
                    let Some(block) = blocks.holding(s.centre) else {
                        self.held.push(Held::Nothing);
                        continue;
                    };
                    // the nodes the mapping may look at (`node_box`: radius + 1 around the centre)
                    let inside = (0..2).all(|k| {
                        (s.centre[k] - s.radius - 1.0).floor() >= block[k][0] as f64
                            && (s.centre[k] + s.radius + 1.0).ceil() < block[k][1] as f64
                    });
                    if inside {
                        self.held.push(Held::All);
                        continue;
                    }
                    let clip = NodeClip { x: block[0], y: block[1], inside: true };
                    self.clips[j] = Some(clip);
                    self.held.push(Held::Inside { rest: spheres.len() });
                    spheres.push(s);
                    self.clips.push(Some(NodeClip { inside: false, ..clip }));
                }
            }
        }
    }

    /// The clips of the spheres `split` prepared (empty: none clipped).
    pub fn clips(&self) -> &[Option<NodeClip>] {
        &self.clips
    }

    /// Whether the loads are held partially.
    pub fn is_partial(&self) -> bool {
        self.mode != HeldLoads::Whole
    }

    /// The whole load of entry `j` from the mapped spheres' momenta (with whole held loads,
    /// entry j's own).
    pub fn whole(&self, j: usize, momentum: &[SphereMomentum]) -> SphereMomentum {
        let mut m = momentum[j];
        if let Some(Held::Inside { rest }) = self.held.get(j) {
            m.add(momentum[*rest].force, momentum[*rest].torque);
        }
        m
    }

    /// The held part of entry `j` (held_loads partial only).
    pub fn held(&self, j: usize, momentum: &[SphereMomentum]) -> SphereMomentum {
        match self.held[j] {
            Held::All | Held::Inside { .. } => momentum[j],
            Held::Nothing => SphereMomentum::default(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::decomposition::LocalTransport;
    use crate::fluid::{Collision, LbFluid};
    use crate::lattice::{Grid, ZBoundary};
    use crate::psm::{SolidOperator, Weighting};

    /// One LB step from rest of a fluid on a 32 x 16 x 12 lattice with `spheres` mapped with
    /// `clips`: the momentum exchange onto each.
    fn one_step(spheres: &[LatticeSphere], clips: &[Option<NodeClip>]) -> Vec<SphereMomentum> {
        let grid = Grid::single([32, 16, 12], ZBoundary::Walls { top_velocity: [0.0; 2] });
        let collision = Collision {
            tau: 0.68,
            body_force: [0.0; 3],
            solid: SolidOperator::Superposition,
            weighting: Weighting::SolidFraction,
        };
        let mut fluid = LbFluid::new(grid, collision);
        fluid.map_clipped(spheres, clips);
        fluid.step(&mut LocalTransport).unwrap();
        fluid.sphere_momentum()
    }

    fn sphere(x: f64, y: f64) -> LatticeSphere {
        LatticeSphere { centre: [x, y, 2.0], radius: 2.0, velocity: [0.0; 3], omega: [0.0; 3] }
    }

    #[test]
    fn blocks_must_be_whole_lattice_planes() {
        assert!(Blocks::new([2, 4], [64, 64]).is_ok());
        let err = Blocks::new([3, 3], [64, 64]).unwrap_err().to_string();
        assert!(err.contains("held_loads partial 3 3: the lattice has 64 x 64 nodes"), "{err}");
        assert!(err.contains("Px must divide 64 and Py 64"), "{err}");
    }

    #[test]
    fn each_entry_is_split_at_its_blocks_edges() {
        // inside block (0, 0); across x = 16; across y = 16; a periodic image; across x = 0
        let mut spheres =
            vec![sphere(8.0, 8.0), sphere(15.2, 8.0), sphere(4.0, 16.5), sphere(-1.0, 8.0), sphere(1.0, 8.0)];
        let mut parts = HeldParts::new(HeldLoads::Partial(Some([2, 2])), [32, 32]).unwrap();
        parts.split(5, &mut spheres);
        assert_eq!(spheres.len(), 8);
        assert_eq!(parts.held[0], Held::All);
        assert_eq!(parts.held[1], Held::Inside { rest: 5 });
        assert_eq!(parts.clips[1], Some(NodeClip { x: [0, 16], y: [0, 16], inside: true }));
        assert_eq!(parts.clips[5], Some(NodeClip { x: [0, 16], y: [0, 16], inside: false }));
        assert_eq!(parts.clips[2], Some(NodeClip { x: [0, 16], y: [16, 32], inside: true }));
        assert_eq!(parts.held[3], Held::Nothing);
        assert_eq!(parts.clips[3], None);
        assert_eq!(parts.held[4], Held::Inside { rest: 7 });
        assert_eq!(spheres[5], spheres[1]);
        // the ranks' sub-domains: owned entries hold all, ghosts nothing
        let mut spheres = vec![sphere(8.0, 8.0), sphere(15.2, 8.0)];
        let mut ranks = HeldParts::new(HeldLoads::Partial(None), [32, 32]).unwrap();
        ranks.split(1, &mut spheres);
        assert_eq!((spheres.len(), ranks.held.clone(), ranks.clips().len()), (2, vec![Held::All, Held::Nothing], 0));
        let mut whole = HeldParts::new(HeldLoads::Whole, [32, 32]).unwrap();
        whole.split(1, &mut spheres);
        assert!(!whole.is_partial() && whole.held.is_empty() && whole.clips().is_empty());
        // a rank without spheres still holds (nothing): its held arrays are then empty too
        parts.split(0, &mut Vec::new());
        assert!(parts.is_partial());
    }

    /// The held part of a sphere that the edge x = 16 of block (1, 0) cuts is the sum over its
    /// nodes on that side: in the first step from rest each node's momentum exchange depends on
    /// its own populations only, which a fluid where no node beyond the edge is solid gives alike,
    /// so that fluid's load on the sphere is the held part to the bit. Both parts add up to the
    /// load of the sphere mapped whole (round-off: another order of the sum).
    #[test]
    fn the_held_part_is_the_sum_over_the_nodes_inside_the_block() {
        let s = LatticeSphere {
            centre: [16.7, 7.3, 4.1],
            radius: 2.0,
            velocity: [0.01, -0.02, 0.0],
            omega: [0.0, 0.0, -0.004],
        };
        let mut spheres = vec![s];
        let mut parts = HeldParts::new(HeldLoads::Partial(Some([2, 1])), [32, 16]).unwrap();
        parts.split(1, &mut spheres);
        assert_eq!(spheres.len(), 2, "the sphere reaches across x = 16");
        let both = one_step(&spheres, parts.clips());
        let held = parts.held(0, &both);
        let inside_only = one_step(&[s], &[Some(NodeClip { x: [16, 32], y: [0, 16], inside: true })]);
        assert_eq!(held, inside_only[0]);
        let whole = one_step(&[s], &[])[0];
        let sum = parts.whole(0, &both);
        let scale = whole.force.iter().chain(&whole.torque).fold(0.0f64, |m, v| m.max(v.abs()));
        for k in 0..3 {
            assert!((sum.force[k] - whole.force[k]).abs() <= 1e-14 * scale, "force {k}: {sum:?} vs {whole:?}");
            assert!((sum.torque[k] - whole.torque[k]).abs() <= 1e-14 * scale, "torque {k}: {sum:?} vs {whole:?}");
        }
        // the other part is not negligible: the edge cuts the sphere near its middle
        assert!((held.torque[2] - whole.torque[2]).abs() > 0.2 * whole.torque[2].abs(), "{held:?} vs {whole:?}");
    }
}
