//! All pairs within the outer cutoff among one rank's spheres, found with a cell list, each pair
//! computed once over all ranks (the fix's reverse communication brings the share of a ghost
//! entry to its owner, so Newton's third law holds exactly).

use crate::error::Result;

use super::{pair_lubrication, wall_lubrication, LubricationCutoffs};
use crate::coupling::{SphereLoads, Spheres};

/// Should this rank compute the pair of entries `i < j`? Owned-owned: yes. Owned-ghost: only on
/// the rank where the owned sphere has the smaller ID (the other rank sees the mirror case).
/// Ghost-ghost, or a sphere and its own periodic image: no.
fn computes_pair(spheres: &Spheres, i: usize, j: usize) -> bool {
    let (owned_i, owned_j) = (i < spheres.n_owned, j < spheres.n_owned);
    let (ti, tj) = (spheres.tag[i], spheres.tag[j]);
    if ti == tj {
        return false;
    }
    match (owned_i, owned_j) {
        (true, true) => true,
        (true, false) => ti < tj,
        (false, true) => tj < ti,
        (false, false) => false,
    }
}

/// Add the lubrication corrections of every pair of `spheres` (equal radii) closer than the
/// outer cutoff to `loads`, in a fluid of dynamic viscosity `eta`.
pub fn lubricate(spheres: &Spheres, eta: f64, cut: LubricationCutoffs, loads: &mut SphereLoads) -> Result<()> {
    let n = spheres.len();
    if n < 2 {
        return Ok(());
    }
    let a_max = spheres.radius.iter().cloned().fold(0.0, f64::max);
    let cell = 2.0 * a_max + cut.outer;
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for i in 0..n {
        let x = spheres.position(i);
        for k in 0..3 {
            lo[k] = lo[k].min(x[k]);
            hi[k] = hi[k].max(x[k]);
        }
    }
    let dims: [usize; 3] = [0, 1, 2].map(|k| (((hi[k] - lo[k]) / cell).floor() as usize + 1).max(1));
    let cell_of =
        |x: [f64; 3]| -> [usize; 3] { [0, 1, 2].map(|k| (((x[k] - lo[k]) / cell) as usize).min(dims[k] - 1)) };
    let flat = |c: [usize; 3]| (c[2] * dims[1] + c[1]) * dims[0] + c[0];
    // head of each cell's list, next entry in the same cell
    let mut head = vec![usize::MAX; dims[0] * dims[1] * dims[2]];
    let mut next = vec![usize::MAX; n];
    for i in (0..n).rev() {
        let c = flat(cell_of(spheres.position(i)));
        next[i] = head[c];
        head[c] = i;
    }
    for i in 0..n {
        let xi = spheres.position(i);
        let ci = cell_of(xi);
        for dz in -1i64..=1 {
            for dy in -1i64..=1 {
                for dx in -1i64..=1 {
                    let c = [ci[0] as i64 + dx, ci[1] as i64 + dy, ci[2] as i64 + dz];
                    if (0..3).any(|k| c[k] < 0 || c[k] >= dims[k] as i64) {
                        continue;
                    }
                    let mut j = head[flat([c[0] as usize, c[1] as usize, c[2] as usize])];
                    while j != usize::MAX {
                        if j > i && computes_pair(spheres, i, j) {
                            add_pair(spheres, i, j, eta, cut, loads)?;
                        }
                        j = next[j];
                    }
                }
            }
        }
    }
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

fn add_pair(
    spheres: &Spheres,
    i: usize,
    j: usize,
    eta: f64,
    cut: LubricationCutoffs,
    loads: &mut SphereLoads,
) -> Result<()> {
    let (ai, aj) = (spheres.radius[i], spheres.radius[j]);
    if (ai - aj).abs() > 1e-9 * ai.max(aj) {
        return Err(crate::fix_error!(
            "lubrication supports equal spheres only: spheres {} and {} have radii {ai} and {aj}",
            spheres.tag[i],
            spheres.tag[j]
        ));
    }
    let load = pair_lubrication(
        ai,
        spheres.position(i),
        spheres.position(j),
        spheres.velocity(i),
        spheres.velocity(j),
        spheres.angular_velocity(i),
        spheres.angular_velocity(j),
        eta,
        cut,
    );
    if let Some(p) = load {
        for k in 0..3 {
            loads.force[3 * i + k] += p.force[k];
            loads.force[3 * j + k] -= p.force[k];
            loads.torque[3 * i + k] += p.torque1[k];
            loads.torque[3 * j + k] += p.torque2[k];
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
