//! This rank's sub-grid from LAMMPS's processor grid and sub-domain bounds.

use crate::error::Result;

use crate::lattice::{Grid, ZBoundary};

/// LAMMPS's view of one rank's part of the box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Subdomain {
    pub lo: [f64; 3],
    pub hi: [f64; 3],
    pub sublo: [f64; 3],
    pub subhi: [f64; 3],
    pub procgrid: [i32; 3],
}

/// Processor grids `px py 1` with `px py = nprocs` whose sub-domains are whole numbers of dx.
fn working_grids(nodes: [usize; 3], nprocs: usize) -> Vec<String> {
    (1..=nprocs)
        .filter(|px| nprocs.is_multiple_of(*px))
        .map(|px| (px, nprocs / px))
        .filter(|&(px, py)| nodes[0].is_multiple_of(px) && nodes[1].is_multiple_of(py))
        .map(|(px, py)| format!("processors {px} {py} 1"))
        .collect()
}

/// The local grid of the rank owning `sub`, whose interior nodes are those with centres in
/// `[sublo, subhi)`. Refuses a split along z and sub-domains that are not whole numbers of dx.
pub fn local_grid(sub: &Subdomain, dx: f64, nodes: [usize; 3]) -> Result<Grid> {
    let nprocs = (sub.procgrid[0] * sub.procgrid[1] * sub.procgrid[2]) as usize;
    let suggestion = || {
        let options = working_grids(nodes, nprocs);
        if options.is_empty() {
            format!(
                "no split of {nprocs} ranks fits the {} x {} lattice; use a rank count that divides it",
                nodes[0], nodes[1]
            )
        } else {
            format!("use e.g. '{}'", options[0])
        }
    };
    if sub.procgrid[2] != 1 {
        return Err(crate::fix_error!(
            "cannot split the lattice along z (processor grid {} {} {}): {}",
            sub.procgrid[0],
            sub.procgrid[1],
            sub.procgrid[2],
            suggestion()
        ));
    }
    let mut n = [0usize; 3];
    let mut offset = [0usize; 3];
    for k in 0..2 {
        let first = (sub.sublo[k] - sub.lo[k]) / dx;
        let end = (sub.subhi[k] - sub.lo[k]) / dx;
        let (rf, re) = (first.round(), end.round());
        if (first - rf).abs() > 1e-6 || (end - re).abs() > 1e-6 {
            return Err(crate::fix_error!(
                "needs sub-domains that are whole numbers of dx: processor grid {} {} {} cuts {} at {} dx; {}",
                sub.procgrid[0],
                sub.procgrid[1],
                sub.procgrid[2],
                ["x", "y"][k],
                if (first - rf).abs() > 1e-6 { first } else { end },
                suggestion()
            ));
        }
        offset[k] = rf as usize;
        n[k] = (re - rf) as usize;
        if n[k] == 0 {
            return Err(crate::fix_error!("a sub-domain holds no lattice nodes along {}", ["x", "y"][k]));
        }
    }
    n[2] = nodes[2];
    Ok(Grid { n, offset, global: nodes, z_boundary: ZBoundary::Walls { top_velocity: [0.0; 2] } })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_like_lammps_and_refuses_bad_grids() {
        let sub = Subdomain {
            lo: [0.0; 3],
            hi: [6.0, 6.0, 3.0],
            sublo: [3.0, 0.0, 0.0],
            subhi: [6.0, 6.0, 3.0],
            procgrid: [2, 1, 1],
        };
        let g = local_grid(&sub, 0.25, [24, 24, 12]).unwrap();
        assert_eq!((g.n, g.offset), ([12, 24, 12], [12, 0, 0]));
        let odd = Subdomain { hi: [6.25, 6.0, 3.0], sublo: [3.125, 0.0, 0.0], subhi: [6.25, 6.0, 3.0], ..sub };
        let err = local_grid(&odd, 0.25, [25, 24, 12]).unwrap_err().to_string();
        assert!(err.contains("processor grid 2 1 1") && err.contains("processors 1 2 1"), "{err}");
        let z = Subdomain { procgrid: [1, 1, 2], ..sub };
        assert!(local_grid(&z, 0.25, [24, 24, 12]).unwrap_err().to_string().contains("along z"));
    }
}
