//! Macroscopic fields from the populations: density, velocity (with the Guo half-force shift),
//! totals over the interior nodes of a rank.

use super::Collision;
use crate::lattice::{moments, Stored, Q, W};
use crate::lattice::{Grid, Populations};
use crate::with_storage;

/// Total mass of the interior nodes (lattice units), summed with Neumaier's compensation so
/// that conservation can be checked to round-off of the dynamics, not of the sum.
pub fn total_mass(grid: &Grid, f: &Populations) -> f64 {
    let mut mass = Compensated::default();
    for (_, _, _, n) in grid.interior() {
        for i in 0..Q {
            mass.add(f.get(i, n));
        }
    }
    mass.total()
}

/// Density and velocity of every interior node, in the order of `Grid::interior`, from the
/// stored post-collision populations: `u = (j* - F/2) / rho`, which for Guo forcing is the
/// velocity of the step just taken. Needs no halo, so it is the same on any number of ranks.
pub fn velocity_field(grid: &Grid, f: &Populations, collision: &Collision) -> Vec<(f64, [f64; 3])> {
    let mut fi = [0.0; Q];
    grid.interior()
        .map(|(_, _, _, n)| {
            for (i, v) in fi.iter_mut().enumerate() {
                *v = f.get(i, n);
            }
            node_velocity(&fi, collision)
        })
        .collect()
}

/// A node's density and velocity `(j* - F/2) / rho` from its populations.
#[inline(always)]
fn node_velocity(fi: &[f64; Q], collision: &Collision) -> (f64, [f64; 3]) {
    let (rho, j) = moments(fi);
    (rho, [0, 1, 2].map(|k| (j[k] - 0.5 * collision.body_force[k]) / rho))
}

/// Totals over a rank's fluid: mass, kinetic energy (lattice units), fastest speed.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FluidSummary {
    pub mass: f64,
    pub kinetic_energy: f64,
    pub max_speed: f64,
}

/// The totals over this rank's interior nodes (`total_mass`, and from `velocity_field` the
/// kinetic energy and fastest speed), in one pass without the field itself: z planes in
/// parallel where built so, each plane's sums added in node order and the planes' in plane
/// order, so the totals are the same on any number of threads; they agree with `total_mass`
/// and a sum over `velocity_field` to round-off.
pub fn summarize(grid: &Grid, f: &Populations, collision: &Collision) -> FluidSummary {
    let planes: Vec<PlaneSums> = with_storage!(&f.data, data => {
        let plane = |z: usize| plane_sums(grid, data, f.stride, collision, z);
        #[cfg(feature = "parallel")]
        {
            use rayon::prelude::*;
            (0..grid.n[2]).into_par_iter().map(plane).collect()
        }
        #[cfg(not(feature = "parallel"))]
        {
            (0..grid.n[2]).map(plane).collect()
        }
    });
    let mut mass = Compensated::default();
    let mut s = FluidSummary::default();
    for p in planes {
        mass.add(p.mass.sum);
        mass.add(p.mass.carry);
        s.kinetic_energy += p.kinetic_energy;
        s.max_speed = s.max_speed.max(p.max_speed);
    }
    s.mass = mass.total();
    s
}

/// Neumaier's compensated sum.
#[derive(Clone, Copy, Default)]
struct Compensated {
    sum: f64,
    carry: f64,
}

impl Compensated {
    #[inline(always)]
    fn add(&mut self, v: f64) {
        let t = self.sum + v;
        self.carry += if self.sum.abs() >= v.abs() { (self.sum - t) + v } else { (v - t) + self.sum };
        self.sum = t;
    }

    fn total(self) -> f64 {
        self.sum + self.carry
    }
}

/// One z plane's share of `summarize`.
struct PlaneSums {
    mass: Compensated,
    kinetic_energy: f64,
    max_speed: f64,
}

fn plane_sums<T: Stored>(grid: &Grid, data: &[T], stride: usize, collision: &Collision, z: usize) -> PlaneSums {
    let mut p = PlaneSums { mass: Compensated::default(), kinetic_energy: 0.0, max_speed: 0.0 };
    let mut fi = [0.0; Q];
    for y in 1..=grid.n[1] {
        let row = grid.index(1, y, z);
        for n in row..row + grid.n[0] {
            for (i, v) in fi.iter_mut().enumerate() {
                *v = data[i * stride + n].load(W[i]);
                p.mass.add(*v);
            }
            let (rho, u) = node_velocity(&fi, collision);
            let u2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
            p.kinetic_energy += 0.5 * rho * u2;
            p.max_speed = p.max_speed.max(u2.sqrt());
        }
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lattice::{Precision, ZBoundary};
    use crate::psm::{SolidOperator, Weighting};

    /// On a stirred fluid in both precisions: the one-pass totals are `total_mass` and the sums
    /// over `velocity_field` (the fastest speed exactly, the sums to round-off).
    #[test]
    fn one_pass_totals_are_the_fields() {
        for precision in [Precision::Double, Precision::Single] {
            let grid = Grid::single([9, 7, 5], ZBoundary::Walls { top_velocity: [0.0; 2] });
            let collision = Collision {
                tau: 0.8,
                body_force: [1e-5, -2e-5, 0.0],
                solid: SolidOperator::Superposition,
                weighting: Weighting::SolidFraction,
            };
            let mut f = Populations::at_rest(&grid, 1.0, precision);
            for (x, y, z, n) in grid.interior() {
                let u = [0.01 * (x as f64).sin(), 0.02 * (y as f64 * z as f64).cos(), 0.005 * x as f64 / 9.0];
                f.set_equilibrium(n, 1.0 + 0.01 * ((x + 2 * y + 3 * z) % 5) as f64, u);
            }
            let s = summarize(&grid, &f, &collision);
            let field = velocity_field(&grid, &f, &collision);
            let kinetic: f64 = field.iter().map(|(rho, u)| 0.5 * rho * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2])).sum();
            let fastest =
                field.iter().map(|(_, u)| (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt()).fold(0.0, f64::max);
            let mass = total_mass(&grid, &f);
            assert!((s.mass - mass).abs() <= 1e-14 * mass, "{precision:?}: mass {} against {mass}", s.mass);
            assert!(
                (s.kinetic_energy - kinetic).abs() <= 1e-12 * kinetic && kinetic > 1e-3,
                "{precision:?}: {}",
                s.kinetic_energy
            );
            assert_eq!(s.max_speed, fastest, "{precision:?}");
        }
    }
}
