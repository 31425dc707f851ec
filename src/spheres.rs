//! The sphere data handed across the bridge: flat `[x0 y0 z0 x1 ...]` arrays, owned spheres first.

use crate::error::{Error, Result};

/// Kinematics of the spheres one rank sees: `n_owned` owned spheres, then ghosts.
#[derive(Clone, Copy, Debug)]
pub struct Spheres<'a> {
    pub n_owned: usize,
    /// Centre positions (length), 3 per sphere.
    pub x: &'a [f64],
    /// Velocities (length/time), 3 per sphere.
    pub v: &'a [f64],
    /// Angular velocities (1/time), 3 per sphere.
    pub omega: &'a [f64],
    /// Radii (length), 1 per sphere.
    pub radius: &'a [f64],
    /// LAMMPS atom IDs, 1 per sphere (a ghost has its owner's ID).
    pub tag: &'a [i64],
}

impl<'a> Spheres<'a> {
    /// Check the array lengths agree; the error names the array at fault.
    pub fn new(
        n_owned: usize,
        x: &'a [f64],
        v: &'a [f64],
        omega: &'a [f64],
        radius: &'a [f64],
        tag: &'a [i64],
    ) -> Result<Spheres<'a>> {
        let n = radius.len();
        for (name, len, per) in [("x", x.len(), 3), ("v", v.len(), 3), ("omega", omega.len(), 3), ("tag", tag.len(), 1)]
        {
            if len != per * n {
                return Err(Error::Internal(format!(
                    "sphere array {name} has {len} values, expected {} for {n} spheres",
                    per * n
                )));
            }
        }
        if n_owned > n {
            return Err(Error::Internal(format!("{n_owned} owned spheres but only {n} entries")));
        }
        Ok(Spheres { n_owned, x, v, omega, radius, tag })
    }

    /// Number of entries, owned and ghost.
    pub fn len(&self) -> usize {
        self.radius.len()
    }

    pub fn is_empty(&self) -> bool {
        self.radius.is_empty()
    }

    pub fn position(&self, i: usize) -> [f64; 3] {
        [self.x[3 * i], self.x[3 * i + 1], self.x[3 * i + 2]]
    }

    pub fn velocity(&self, i: usize) -> [f64; 3] {
        [self.v[3 * i], self.v[3 * i + 1], self.v[3 * i + 2]]
    }

    pub fn angular_velocity(&self, i: usize) -> [f64; 3] {
        [self.omega[3 * i], self.omega[3 * i + 1], self.omega[3 * i + 2]]
    }
}

/// Force and torque on every sphere entry (LAMMPS units), 3 values each, filled by a model.
#[derive(Debug)]
pub struct SphereLoads<'a> {
    pub force: &'a mut [f64],
    pub torque: &'a mut [f64],
}

impl<'a> SphereLoads<'a> {
    pub fn new(n: usize, force: &'a mut [f64], torque: &'a mut [f64]) -> Result<SphereLoads<'a>> {
        if force.len() != 3 * n || torque.len() != 3 * n {
            return Err(Error::Internal(format!(
                "force/torque arrays have {}/{} values, expected {} for {n} spheres",
                force.len(),
                torque.len(),
                3 * n
            )));
        }
        force.fill(0.0);
        torque.fill(0.0);
        Ok(SphereLoads { force, torque })
    }
}
