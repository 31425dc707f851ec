//! The per-frame network statistics of the `frames` table.

use super::{chirality::chirality, BondGraph, Clusters};
use crate::io::dump::Frame;

#[derive(Clone, Debug, PartialEq)]
pub struct FrameStats {
    pub step: i64,
    pub n_atoms: usize,
    pub n_bonds: usize,
    pub n_clusters: usize,
    /// N_lc / N.
    pub largest_fraction: f64,
    pub percolates: bool,
    pub mean_z: f64,
    /// Fraction with Z = 0.
    pub monomer_fraction: f64,
    /// Fraction with Z >= 3.
    pub branching_fraction: f64,
    /// Independent cycles of the periodic bond graph: bonds - spheres + clusters.
    pub loops: usize,
    /// loops / spheres.
    pub cycle_rank: f64,
    pub chirality: f64,
}

pub const FRAMES_HEADER: &str = "step,n_atoms,n_bonds,n_clusters,largest_fraction,percolates,mean_z,monomer_fraction,branching_fraction,loops,cycle_rank,chirality";

impl FrameStats {
    pub fn csv_row(&self) -> String {
        format!(
            "{},{},{},{},{},{},{},{},{},{},{},{}",
            self.step,
            self.n_atoms,
            self.n_bonds,
            self.n_clusters,
            self.largest_fraction,
            self.percolates as u8,
            self.mean_z,
            self.monomer_fraction,
            self.branching_fraction,
            self.loops,
            self.cycle_rank,
            self.chirality
        )
    }
}

/// Everything about one frame's network: graph, clusters and the statistics.
pub struct Network {
    pub graph: BondGraph,
    pub clusters: Clusters,
    pub stats: FrameStats,
}

pub fn analyse(frame: &Frame, gap: f64) -> Network {
    let graph = BondGraph::build(frame, gap);
    let clusters = Clusters::find(frame, &graph);
    let stats = frame_stats_of(frame, &graph, &clusters);
    Network { graph, clusters, stats }
}

pub fn frame_stats(frame: &Frame, gap: f64) -> FrameStats {
    analyse(frame, gap).stats
}

pub fn frame_stats_of(frame: &Frame, g: &BondGraph, cl: &Clusters) -> FrameStats {
    let n = g.n;
    let nf = n.max(1) as f64;
    let z: Vec<usize> = (0..n).map(|i| g.z(i)).collect();
    let loops = g.bonds.len() + cl.count() - n;
    FrameStats {
        step: frame.step,
        n_atoms: n,
        n_bonds: g.bonds.len(),
        n_clusters: cl.count(),
        largest_fraction: cl.largest() as f64 / nf,
        percolates: cl.wraps.iter().any(|&w| w),
        mean_z: 2.0 * g.bonds.len() as f64 / nf,
        monomer_fraction: z.iter().filter(|&&z| z == 0).count() as f64 / nf,
        branching_fraction: z.iter().filter(|&&z| z >= 3).count() as f64 / nf,
        loops,
        cycle_rank: loops as f64 / nf,
        chirality: chirality(g, cl, &frame.radius).0,
    }
}
