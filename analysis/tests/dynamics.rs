//! MSD of ballistic and diffusive trajectories; angular velocity of a rigidly rotating cluster.

mod common;
use common::*;
use spinner_analysis::dynamics::{msd, rotation};
use spinner_analysis::io::dump::read_all;
use spinner_analysis::network::{BondGraph, Clusters};

fn slope(m: &[(i64, f64)]) -> f64 {
    msd::loglog_slope(&m.iter().map(|&(l, v)| (l as f64, v)).collect::<Vec<_>>())
}

#[test]
fn ballistic_msd_has_slope_2_and_the_speed() {
    let mut rng = Rng(11);
    let n = 500;
    let l = 50.0;
    let v: Vec<[f64; 2]> = (0..n).map(|_| [rng.next() - 0.5, rng.next() - 0.5]).collect();
    let p0: Vec<[f64; 2]> = (0..n).map(|_| [rng.next() * l, rng.next() * l]).collect();
    let mut t = msd::Trajectories::new();
    for k in 0..60 {
        let mut f =
            frame(p0.iter().zip(&v).map(|(p, v)| [p[0] + v[0] * k as f64, p[1] + v[1] * k as f64]).collect(), [l, l]);
        f.step = 10 * k;
        t.push(&f).unwrap();
    }
    let m = msd::msd(&t, 100).unwrap();
    assert!((slope(&m) - 2.0).abs() < 1e-9, "slope {}", slope(&m));
    // MSD(lag) = <v^2> (lag / 10)^2 exactly.
    let v2 = v.iter().map(|v| v[0] * v[0] + v[1] * v[1]).sum::<f64>() / n as f64;
    let (lag, val) = m[29];
    assert!((val - v2 * (lag as f64 / 10.0).powi(2)).abs() < 1e-9 * val);
}

#[test]
fn diffusive_msd_has_slope_1_also_from_wrapped_positions() {
    let mut rng = Rng(5);
    let (n, l, nf) = (2000, 30.0, 200);
    let mut p: Vec<[f64; 2]> = (0..n).map(|_| [rng.next() * l, rng.next() * l]).collect();
    let dir = tmp("msd_wrapped");
    let mut frames = Vec::new();
    for k in 0..nf {
        if k > 0 {
            for q in p.iter_mut() {
                q[0] += rng.next() - 0.5;
                q[1] += rng.next() - 0.5;
            }
        }
        let mut f = frame(p.clone(), [l, l]);
        f.step = k;
        frames.push(f);
    }
    // A dump with only wrapped x y: the reader's frames are unwrapped by the minimum image.
    let path = dir.join("wrapped.dump");
    let mut text = String::new();
    for f in &frames {
        text += &format!("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS pp pp ff\n0 {l}\n0 {l}\n-1 1\nITEM: ATOMS id x y radius\n", f.step, n);
        for (i, q) in f.pos.iter().enumerate() {
            let w = f.bx.wrap(*q);
            text += &format!("{} {} {} 0.5\n", i + 1, w[0], w[1]);
        }
    }
    std::fs::write(&path, text).unwrap();
    let mut t = msd::Trajectories::new();
    for f in read_all(path.to_str().unwrap()).unwrap() {
        assert!(!f.unwrapped);
        t.push(&f).unwrap();
    }
    let m = msd::msd(&t, 100).unwrap();
    let s = slope(&m[..100]);
    assert!((s - 1.0).abs() < 0.05, "diffusive slope {s}");
    // Steps uniform in [-1/2, 1/2]: MSD = 2 lag / 12.
    let (lag, val) = m[49];
    assert!((val / (lag as f64 / 6.0) - 1.0).abs() < 0.05, "MSD({lag}) = {val}");
}

#[test]
fn rigidly_rotating_cluster_gives_its_omega_across_the_boundary() {
    let omega = -0.37;
    let vc = [0.2, -0.1];
    let l = 30.0;
    // An S-shaped cluster centred near the box corner, so that it is split by both boundaries.
    let p = s_shape(5, 0.4, [0.5, 29.8]);
    let com =
        [p.iter().map(|q| q[0]).sum::<f64>() / p.len() as f64, p.iter().map(|q| q[1]).sum::<f64>() / p.len() as f64];
    let vel: Vec<[f64; 2]> =
        p.iter().map(|q| [vc[0] - omega * (q[1] - com[1]), vc[1] + omega * (q[0] - com[0])]).collect();
    let mut f = frame(p.iter().map(|q| [q[0].rem_euclid(l), q[1].rem_euclid(l)]).collect(), [l, l]);
    f.vel = Some(vel);
    let g = BondGraph::build(&f, 0.01);
    let cl = Clusters::find(&f, &g);
    assert_eq!(cl.count(), 1);
    let w = rotation::cluster_omegas(&f, &cl).unwrap();
    assert_eq!(w.len(), 1);
    assert_eq!(w[0].0, 12);
    assert!((w[0].1 - omega).abs() < 1e-12, "omega_clu {} vs {omega}", w[0].1);
}
