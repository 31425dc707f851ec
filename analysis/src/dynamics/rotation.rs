//! Cluster rotation: the rigid-body angular velocity of each cluster,
//! omega_clu = sum m (r x (v - V)) / sum m |r|^2 about the centre of mass (masses ~ a^3),
//! for clusters of 2 or more spheres that do not wrap the box.

use crate::io::dump::Frame;
use crate::network::Clusters;

/// (cluster size, omega_clu) for each cluster of the frame.
pub fn cluster_omegas(frame: &Frame, cl: &Clusters) -> Result<Vec<(usize, f64)>, String> {
    let vel = frame.vel.as_ref().ok_or("cluster rotation needs the velocity columns vx vy in the dump")?;
    let mut out = Vec::new();
    for (c, m) in cl.members.iter().enumerate() {
        if m.len() < 2 || cl.wraps[c] {
            continue;
        }
        let com = cl.centre(c, &frame.radius);
        let (mut vc, mut mt) = ([0.0, 0.0], 0.0);
        for &i in m {
            let w = frame.radius[i].powi(3);
            vc[0] += w * vel[i][0];
            vc[1] += w * vel[i][1];
            mt += w;
        }
        vc = [vc[0] / mt, vc[1] / mt];
        let (mut l, mut inertia) = (0.0, 0.0);
        for &i in m {
            let w = frame.radius[i].powi(3);
            let r = [cl.unwrapped[i][0] - com[0], cl.unwrapped[i][1] - com[1]];
            let v = [vel[i][0] - vc[0], vel[i][1] - vc[1]];
            l += w * (r[0] * v[1] - r[1] * v[0]);
            inertia += w * (r[0] * r[0] + r[1] * r[1]);
        }
        if inertia > 0.0 {
            out.push((m.len(), l / inertia));
        }
    }
    Ok(out)
}

/// Mean omega_clu per cluster size over many samples: (size, mean omega, count).
pub fn by_size(samples: &[(usize, f64)]) -> Vec<(usize, f64, usize)> {
    let mut acc = std::collections::BTreeMap::<usize, (f64, usize)>::new();
    for &(s, w) in samples {
        let e = acc.entry(s).or_insert((0.0, 0));
        e.0 += w;
        e.1 += 1;
    }
    acc.into_iter().map(|(s, (w, c))| (s, w / c as f64, c)).collect()
}
