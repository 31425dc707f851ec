//! Free-draining drag, `model drag gamma gamma_r`: no fluid, each owned sphere feels
//! `F = -gamma v` and `T = -gamma_r omega`. It exercises the whole LAMMPS <-> Rust data path
//! with an answer known in closed form.

use crate::error::Result;

use super::{HydroCoupling, SphereLoads, Spheres};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drag {
    /// Translational drag coefficient (force / velocity).
    pub gamma: f64,
    /// Rotational drag coefficient (torque / angular velocity).
    pub gamma_r: f64,
}

impl HydroCoupling for Drag {
    fn couple(&mut self, _step: i64, spheres: &Spheres, loads: &mut SphereLoads) -> Result<()> {
        // Ghost entries get nothing: each owner computes its own sphere's drag exactly once.
        for i in 0..spheres.n_owned {
            let v = spheres.velocity(i);
            let w = spheres.angular_velocity(i);
            for k in 0..3 {
                loads.force[3 * i + k] = -self.gamma * v[k];
                loads.torque[3 * i + k] = -self.gamma_r * w[k];
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drag_opposes_motion_on_owned_spheres_only() {
        let x = [0.0; 6];
        let v = [1.0, -2.0, 0.5, 9.0, 9.0, 9.0];
        let w = [0.0, 0.0, 3.0, 9.0, 9.0, 9.0];
        let r = [0.5, 0.5];
        let tag = [1, 1];
        let s = Spheres::new(1, &x, &v, &w, &r, &tag).unwrap();
        let (mut f, mut t) = ([7.0; 6], [7.0; 6]);
        let mut loads = SphereLoads::new(2, &mut f, &mut t).unwrap();
        Drag { gamma: 2.0, gamma_r: 0.5 }.couple(0, &s, &mut loads).unwrap();
        assert_eq!(f, [-2.0, 4.0, -1.0, 0.0, 0.0, 0.0]);
        assert_eq!(t, [0.0, 0.0, -1.5, 0.0, 0.0, 0.0]);
    }

    #[test]
    fn mismatched_arrays_are_an_error() {
        let err = Spheres::new(1, &[0.0; 3], &[0.0; 2], &[0.0; 3], &[0.5], &[1]).unwrap_err();
        assert!(err.to_string().contains("array v"), "{err}");
    }
}
