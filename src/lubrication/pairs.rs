//! All pairs within the outer cutoff among one rank's spheres, found with a cell search, each pair
//! computed once over all ranks (the fix's reverse communication brings the share of a ghost
//! entry to its owner, so Newton's third law holds exactly).

use crate::error::Result;

use super::near_pairs::{add_pairs, search_pairs, PassScratch};
use super::{wall_lubrication, LubricationCutoffs};
use crate::coupling::{SphereLoads, Spheres};

/// Add the lubrication corrections of every pair of `spheres` (equal radii) closer than the
/// outer cutoff to `loads`, in a fluid of dynamic viscosity `eta`, by a fresh cell search (the
/// reference for `NearPairs`, which keeps its list across DEM steps; both add the pairs in the
/// order (i, j)).
pub fn lubricate(spheres: &Spheres, eta: f64, cut: LubricationCutoffs, loads: &mut SphereLoads) -> Result<()> {
    let pairs = search_pairs(spheres, cut.outer)?;
    add_pairs(&pairs, spheres, eta, cut, loads, &mut PassScratch::default());
    Ok(())
}

/// Add the sphere-wall corrections of every owned sphere within the outer cutoff of the walls at
/// `zlo` and `zhi` (each sphere once, on its owner; ghosts are skipped).
pub fn lubricate_walls(
    spheres: &Spheres,
    eta: f64,
    cut: LubricationCutoffs,
    walls: [f64; 2],
    loads: &mut SphereLoads,
) -> Result<()> {
    for i in 0..spheres.n_owned {
        for wall_z in walls {
            let (a, x) = (spheres.radius[i], spheres.position(i));
            let (u, w) = (spheres.velocity(i), spheres.angular_velocity(i));
            if let Some((f, t)) = wall_lubrication(a, x, u, w, wall_z, eta, cut) {
                for k in 0..3 {
                    loads.force[3 * i + k] += f[k];
                    loads.torque[3 * i + k] += t[k];
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three spheres on one rank, one of them also present as a periodic image (ghost): every
    /// close pair is computed exactly once, and the loads sum to zero force.
    #[test]
    fn each_pair_once_and_momentum_conserved() {
        // 1 and 2 close; 3 far; a ghost image of 1 (tag 1) close to 3
        let x = [0.0, 0.0, 0.0, 1.01, 0.0, 0.0, 5.0, 0.0, 0.0, 6.02, 0.0, 0.0];
        let v = [0.1, 0.0, 0.0, -0.1, 0.0, 0.0, 0.0, 0.2, 0.0, 0.1, 0.0, 0.0];
        let w = [0.0; 12];
        let r = [0.5; 4];
        let tag = [1, 2, 3, 1];
        let s = Spheres::new(3, &x, &v, &w, &r, &tag).unwrap();
        let (mut f, mut t) = ([0.0; 12], [0.0; 12]);
        let mut loads = SphereLoads::new(4, &mut f, &mut t).unwrap();
        let cut = LubricationCutoffs::new(1e-3, 0.25);
        lubricate(&s, 1.0, cut, &mut loads).unwrap();
        // pair 1-2 approaching along x: pushed apart
        assert!(f[0] < 0.0 && f[3] > 0.0);
        assert_eq!(f[0], -f[3]);
        // pair 3 - image of 1 (tag 3 > 1, ghost): computed on the rank of the smaller tag,
        // which is the owner of 1, where 3 is owned and 1 ... here both ranks are this one:
        // owned 3 with ghost 1 is computed iff 3 < 1: no. Its mirror (owned 1 with a ghost
        // image of 3) is where it lives; so nothing lands on entries 2 and 3 here.
        assert_eq!(&f[6..12], &[0.0; 6]);
        let total: f64 = f.iter().sum();
        assert!(total.abs() < 1e-15);
    }

    #[test]
    fn unequal_radii_are_refused() {
        let x = [0.0, 0.0, 0.0, 1.11, 0.0, 0.0];
        let s = Spheres::new(2, &x, &[0.0; 6], &[0.0; 6], &[0.5, 0.6], &[1, 2]).unwrap();
        let (mut f, mut t) = ([0.0; 6], [0.0; 6]);
        let mut loads = SphereLoads::new(2, &mut f, &mut t).unwrap();
        let err = lubricate(&s, 1.0, LubricationCutoffs::new(1e-3, 0.25), &mut loads).unwrap_err().to_string();
        assert!(err.contains("equal spheres only") && err.contains("0.6"), "{err}");
    }
}
