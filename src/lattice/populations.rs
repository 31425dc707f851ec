//! Populations f_i of every node, structure of arrays: plane `i` holds f_i of all nodes.

use super::{equilibrium, Grid, Q};

#[derive(Clone, Debug)]
pub struct Populations {
    pub n_nodes: usize,
    pub data: Vec<f64>,
}

impl Populations {
    /// Every node at rest at density `rho`.
    pub fn at_rest(grid: &Grid, rho: f64) -> Populations {
        let n_nodes = grid.n_nodes();
        let mut data = vec![0.0; Q * n_nodes];
        let mut feq = [0.0; Q];
        equilibrium(rho, [0.0; 3], &mut feq);
        for i in 0..Q {
            data[i * n_nodes..(i + 1) * n_nodes].fill(feq[i]);
        }
        Populations { n_nodes, data }
    }

    #[inline(always)]
    pub fn get(&self, i: usize, node: usize) -> f64 {
        self.data[i * self.n_nodes + node]
    }

    /// Set node `node` to the equilibrium at (rho, u).
    pub fn set_equilibrium(&mut self, node: usize, rho: f64, u: [f64; 3]) {
        let mut feq = [0.0; Q];
        equilibrium(rho, u, &mut feq);
        for (i, f) in feq.iter().enumerate() {
            self.data[i * self.n_nodes + node] = *f;
        }
    }
}
