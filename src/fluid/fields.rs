//! Macroscopic fields from the populations: density, velocity (with the Guo half-force shift),
//! totals over the interior nodes of a rank.

use super::Collision;
use crate::lattice::{moments, Q};
use crate::lattice::{Grid, Populations};

/// Total mass of the interior nodes (lattice units), summed with Neumaier's compensation so
/// that conservation can be checked to round-off of the dynamics, not of the sum.
pub fn total_mass(grid: &Grid, f: &Populations) -> f64 {
    let (mut sum, mut carry) = (0.0f64, 0.0f64);
    for (_, _, _, n) in grid.interior() {
        for i in 0..Q {
            let v = f.get(i, n);
            let t = sum + v;
            carry += if sum.abs() >= v.abs() { (sum - t) + v } else { (v - t) + sum };
            sum = t;
        }
    }
    sum + carry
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
            let (rho, j) = moments(&fi);
            let u = [0, 1, 2].map(|k| (j[k] - 0.5 * collision.body_force[k]) / rho);
            (rho, u)
        })
        .collect()
}

/// Totals over a rank's fluid: mass, kinetic energy (lattice units), fastest speed.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FluidSummary {
    pub mass: f64,
    pub kinetic_energy: f64,
    pub max_speed: f64,
}

pub fn summarize(grid: &Grid, f: &Populations, collision: &Collision) -> FluidSummary {
    let mut s = FluidSummary { mass: total_mass(grid, f), ..Default::default() };
    for (rho, u) in velocity_field(grid, f, collision) {
        let u2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        s.kinetic_energy += 0.5 * rho * u2;
        s.max_speed = s.max_speed.max(u2.sqrt());
    }
    s
}
