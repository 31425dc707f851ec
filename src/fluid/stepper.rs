//! One LB fluid with its solid field: the stages of an LB step (halo exchange, sweep, momentum
//! sums) around the pure kernels.

use crate::error::Result;

use super::{stream_collide, Collision, Unstable};
use crate::decomposition::{exchange_halo, Transport};
use crate::lattice::{Arithmetic, Grid, Populations, Precision};
use crate::params::arithmetic_fits;
use crate::psm::{
    map_clipped_spheres, map_spheres, momentum_exchange, LatticeSphere, MomentumExchange, NodeClip, SolidField,
    SphereMomentum,
};
use crate::timing::timed;

pub struct LbFluid {
    pub grid: Grid,
    pub collision: Collision,
    /// Post-collision populations of the last step (the halo is refreshed before each sweep).
    pub f: Populations,
    scratch: Populations,
    pub solids: SolidField,
    /// The loads of each row's covered nodes on their spheres, from the last sweep.
    pub exchange: MomentumExchange,
    /// LB steps taken.
    pub steps: u64,
    /// Seconds in the halo exchange and in the sweep, accumulated over steps.
    pub halo_seconds: f64,
    pub sweep_seconds: f64,
    /// The sweep's arithmetic (`set_arithmetic`).
    arithmetic: Arithmetic,
}

impl LbFluid {
    /// A fluid at rest at unit density, stored in double precision.
    pub fn new(grid: Grid, collision: Collision) -> LbFluid {
        LbFluid::with_precision(grid, collision, Precision::Double)
    }

    /// A fluid at rest at unit density, stored in `precision`.
    pub fn with_precision(grid: Grid, collision: Collision, precision: Precision) -> LbFluid {
        // both grids fresh (not a clone), so that both get huge pages (`Populations::at_rest`)
        let f = Populations::at_rest(&grid, 1.0, precision);
        let scratch = Populations::at_rest(&grid, 1.0, precision);
        let solids = SolidField::empty(grid.n_nodes());
        LbFluid {
            grid,
            collision,
            f,
            scratch,
            solids,
            exchange: MomentumExchange::default(),
            steps: 0,
            halo_seconds: 0.0,
            sweep_seconds: 0.0,
            arithmetic: Arithmetic::Double,
        }
    }

    /// Sweep in `arithmetic` from the next step on. f32 arithmetic needs single-precision
    /// populations and a sweep the row kernel takes whole: the superposition solid operator (the
    /// others collide each covered node on its own, in f64) and no body force.
    pub fn set_arithmetic(&mut self, arithmetic: Arithmetic) -> Result<()> {
        arithmetic_fits(arithmetic, self.f.precision(), self.collision.solid)?;
        if arithmetic == Arithmetic::Single && self.collision.body_force != [0.0; 3] {
            return Err(crate::fix_error!("arithmetic single has no body force (the sweep then goes node by node)"));
        }
        self.arithmetic = arithmetic;
        Ok(())
    }

    /// The sweep's arithmetic.
    pub fn arithmetic(&self) -> Arithmetic {
        self.arithmetic
    }

    /// Map spheres onto the lattice for the next step.
    pub fn map(&mut self, spheres: &[LatticeSphere]) {
        map_spheres(&self.grid, spheres, &mut self.solids);
    }

    /// `map` with sphere `j` limited to the nodes `clips[j]` keeps (`map_clipped_spheres`).
    pub fn map_clipped(&mut self, spheres: &[LatticeSphere], clips: &[Option<NodeClip>]) {
        map_clipped_spheres(&self.grid, spheres, clips, &mut self.solids);
    }

    /// Put every covered node at equilibrium with the fraction-weighted solid velocity
    /// (start-up: the fluid inside a sphere moves with it).
    pub fn equilibrate_solid_nodes(&mut self) {
        for (cover, &n) in self.solids.covers().iter().zip(self.solids.nodes()) {
            if cover.count == 0 {
                continue; // a tombstone: its node is not covered
            }
            let (x, y, z) = self.grid.coords(n);
            let solid = self.solids.solid_velocities(cover, self.grid.position(x, y, z));
            let mut u = [0.0; 3];
            for s in 0..cover.count {
                for k in 0..3 {
                    u[k] += cover.eps[s] * solid[s][k];
                }
            }
            self.f.set_equilibrium(n, 1.0, u);
        }
    }

    /// One LB step: halo exchange, then stream and collide every interior node. Returns the
    /// first node of this rank the sweep found unstable, if any (the step is taken anyway).
    pub fn step(&mut self, transport: &mut dyn Transport) -> Result<Option<Unstable>> {
        timed(&mut self.halo_seconds, || exchange_halo(&self.grid, &mut self.f, transport))?;
        let unstable = timed(&mut self.sweep_seconds, || {
            let src = (&self.f, self.arithmetic);
            stream_collide(&self.grid, &self.collision, src, &mut self.scratch, &self.solids, &mut self.exchange)
        });
        std::mem::swap(&mut self.f, &mut self.scratch);
        self.steps += 1;
        Ok(unstable)
    }

    /// Bytes held on this rank: two population grids, the solid field and the exchange.
    pub fn memory_bytes(&self) -> usize {
        let populations = self.f.bytes() + self.scratch.bytes();
        let covers = self.solids.cover_bytes();
        let nodes = self.grid.n_nodes() * std::mem::size_of::<u32>();
        populations + covers + nodes + self.exchange.bytes()
    }

    /// Force and torque (lattice units) of the last step on each mapped sphere entry (torque
    /// about the centre it was mapped at).
    pub fn sphere_momentum(&self) -> Vec<SphereMomentum> {
        let mut out = vec![SphereMomentum::default(); self.solids.spheres().len()];
        momentum_exchange(&self.exchange, &mut out);
        out
    }
}
