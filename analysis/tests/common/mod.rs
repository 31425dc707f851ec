//! Test fixtures: configurations with known answers and a small synthetic run directory.
#![allow(dead_code)]

use spinner_analysis::geometry::PeriodicBox;
use spinner_analysis::io::dump::{write_frame, Frame};
use std::path::{Path, PathBuf};

/// Deterministic pseudo-random numbers (splitmix64) in [0, 1).
pub struct Rng(pub u64);
impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A frame of unit-diameter spheres at `pos` in the box [0, l]^2.
pub fn frame(pos: Vec<[f64; 2]>, l: [f64; 2]) -> Frame {
    let n = pos.len();
    Frame {
        step: 0,
        bx: PeriodicBox::new([0.0, 0.0], l),
        id: (1..=n as i64).collect(),
        pos,
        unwrapped: true,
        radius: vec![0.5; n],
        vel: None,
    }
}

/// Touching spheres on a triangular lattice, nx by ny (ny even) filling its periodic box exactly.
pub fn triangular(nx: usize, ny: usize) -> Frame {
    let h = 3f64.sqrt() / 2.0;
    let mut p = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            p.push([i as f64 + 0.5 * (j % 2) as f64 + 0.25, j as f64 * h + 0.1]);
        }
    }
    frame(p, [nx as f64, ny as f64 * h])
}

/// A closed ring of n touching spheres (centre c).
pub fn ring(n: usize, c: [f64; 2]) -> Vec<[f64; 2]> {
    let r = 0.5 / (std::f64::consts::PI / n as f64).sin();
    (0..n)
        .map(|k| {
            let a = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

/// An S-shaped cluster (two arms related by a half turn about the centre `c`): a central bond
/// along x, then each arm a chain of `arm` touching spheres whose bonds turn by `turn` radians
/// each, both arms curling the same way.
pub fn s_shape(arm: usize, turn: f64, c: [f64; 2]) -> Vec<[f64; 2]> {
    let mut half = vec![[0.5, 0.0]];
    let mut phi: f64 = 0.0;
    for k in 0..arm {
        phi += turn;
        let q = half[k];
        half.push([q[0] + phi.cos(), q[1] + phi.sin()]);
    }
    let mut p: Vec<[f64; 2]> = half.iter().map(|q| [c[0] + q[0], c[1] + q[1]]).collect();
    p.extend(half.iter().map(|q| [c[0] - q[0], c[1] - q[1]]));
    p
}

pub fn mirror_x(p: &[[f64; 2]], x0: f64) -> Vec<[f64; 2]> {
    p.iter().map(|q| [2.0 * x0 - q[0], q[1]]).collect()
}

pub fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

pub fn write_dump(path: &Path, frames: &[Frame]) {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    for fr in frames {
        write_frame(&mut f, fr).unwrap();
    }
}

/// A slice file of an nx x ny lattice with spacing dx from a velocity function and a solid mask.
pub fn slice_text(
    nx: usize,
    ny: usize,
    dx: f64,
    step: i64,
    u: impl Fn(f64, f64) -> [f64; 2],
    solid: impl Fn(f64, f64) -> f64,
) -> String {
    let mut s = format!("# fix lb/spinner fluid slice: step {step} time 0 nodes {nx} {ny} dx {dx}\nx,y,z,ux,uy,uz,speed,vorticity_z,solid_fraction\n");
    for j in 0..ny {
        for i in 0..nx {
            let (x, y) = ((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
            let v = u(x, y);
            s += &format!(
                "{},{},0.5,{:e},{:e},0,{:e},0,{}\n",
                x,
                y,
                v[0],
                v[1],
                (v[0] * v[0] + v[1] * v[1]).sqrt(),
                solid(x, y)
            );
        }
    }
    s
}

/// A small run directory shaped like a spinner_gel one (test fixture only; no physics in it):
/// `frames` frames of `n` spheres that drift and rotate in small rigid groups, two slices and a
/// stress curve.
pub fn synthetic_run(dir: &Path, n: usize, frames: usize) {
    let l = (n as f64 * std::f64::consts::PI / 4.0 / 0.3).sqrt();
    std::fs::write(
        dir.join("run_info.txt"),
        format!("protocol spinner_gel\nL {l}\nphi 0.3\nRe 0.1\nN {n}\nd 1\ndt 0.001\nomega 0.5\nsteps_per_lap 12566\ndump_every 1000\nlaps 1\n"),
    )
    .unwrap();
    let mut rng = Rng(7);
    // Groups of 4 touching spheres (a rhombus) on a coarse grid.
    let groups = n / 4;
    let side = (groups as f64).sqrt().ceil() as usize;
    let cell = l / side as f64;
    let h = 3f64.sqrt() / 2.0;
    let shape = [[0.0, 0.0], [1.0, 0.0], [0.5, h], [1.5, h]];
    let mut centres = Vec::new();
    for g in 0..groups {
        centres.push([(g % side) as f64 * cell + 0.3 * cell, (g / side) as f64 * cell + 0.3 * cell, rng.next() - 0.5]);
    }
    let mut out = Vec::new();
    for k in 0..frames {
        let t = k as f64;
        let mut pos = Vec::new();
        let mut vel = Vec::new();
        for (g, c) in centres.iter().enumerate() {
            let w = c[2];
            let a = w * t;
            let drift = [0.3 * t * (g as f64).sin(), 0.3 * t * (g as f64).cos()];
            for s in shape {
                let r = [s[0] - 0.75, s[1] - 0.5 * h];
                let rr = [r[0] * a.cos() - r[1] * a.sin(), r[0] * a.sin() + r[1] * a.cos()];
                pos.push([c[0] + 0.75 + drift[0] + rr[0], c[1] + drift[1] + rr[1]]);
                vel.push([-w * rr[1], w * rr[0]]);
            }
        }
        let m = pos.len();
        let mut f = frame(pos, [l, l]);
        f.step = 1000 * k as i64;
        f.vel = Some(vel);
        f.id = (1..=m as i64).collect();
        out.push(f);
    }
    write_dump(&dir.join("particles.dump"), &out);
    for step in [0, 2000] {
        let amp = 1.0 + step as f64 / 1000.0;
        let text = slice_text(
            32,
            32,
            l / 32.0,
            step,
            |x, y| [amp * (2.0 * std::f64::consts::PI * y / l).sin(), 0.1 * (x / l)],
            |x, _| if x < 1.0 { 0.5 } else { 0.0 },
        );
        std::fs::write(dir.join(format!("slice.{step}.csv")), text).unwrap();
    }
    let mut s = String::from("direction,strain,sigma_xy\n");
    for k in 0..=20 {
        let g = 0.001 * k as f64;
        s += &format!("+x,{g},{}\n-x,{},{}\n", 2.0 * g, -g, -2.0 * g);
    }
    std::fs::write(dir.join("stress.csv"), s).unwrap();
}
