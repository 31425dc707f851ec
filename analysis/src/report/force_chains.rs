//! Force chains (Fig. 4a) from rheology.in's outputs: `bonds.<direction>.dump` (dump local:
//! id1 id2 distance force fx fy fz, force > 0 compression) and `particles.<direction>.dump`
//! (the spheres at the same strain, in the sheared, tilted box).

use super::{Figure, Index};
use crate::io::local::{read_contacts, read_particles};
use crate::plot::{force_chains, ForceSegment};
use crate::table::Table;
use std::path::Path;

/// One contact of the figure: ids, force and the segment from sphere 1 to the nearest image of 2.
#[derive(Clone, Debug)]
pub struct Chain {
    pub id1: i64,
    pub id2: i64,
    pub force: f64,
    pub distance: f64,
    pub a: [f64; 2],
    pub b: [f64; 2],
}

/// The contacts of `bonds` placed on the spheres of `particles` (minimum image in the tilted box).
pub fn chains(bonds: &str, particles: &str) -> Result<(crate::io::local::Particles, Vec<Chain>), String> {
    let p = read_particles(particles)?;
    let (_, contacts) = read_contacts(bonds)?;
    let mut v = Vec::with_capacity(contacts.len());
    for c in contacts {
        let find = |id: i64| {
            p.pos
                .get(&id)
                .map(|q| q.0)
                .ok_or_else(|| format!("{bonds} line {}: atom id {id} is not in {particles}", c.line))
        };
        let (a, b) = (find(c.id1)?, find(c.id2)?);
        let d = p.bx.delta(a, b);
        v.push(Chain {
            id1: c.id1,
            id2: c.id2,
            force: c.force,
            distance: c.distance,
            a,
            b: [a[0] + d[0], a[1] + d[1]],
        });
    }
    Ok((p, v))
}

/// The figure for one shear direction (`plus_x` or `minus_x`), when its files are there.
pub fn figure(dir: &Path, direction: &str, out: &Path, index: &mut Index) -> Result<(), String> {
    let bonds = dir.join(format!("bonds.{direction}.dump"));
    if !bonds.is_file() {
        index.notes.push(format!("no bonds.{direction}.dump: no force chains for that direction (Fig. 4a)"));
        return Ok(());
    }
    let particles = dir.join(format!("particles.{direction}.dump"));
    if !particles.is_file() {
        index.notes.push(format!(
            "bonds.{direction}.dump without particles.{direction}.dump: no positions for the force chains (Fig. 4a)"
        ));
        return Ok(());
    }
    let (p, ch) = chains(&bonds.to_string_lossy(), &particles.to_string_lossy())?;
    let stem = format!("force_chains_{direction}");
    let mut t = Table::new("id1,id2,force,distance,x1,y1,x2,y2");
    for c in &ch {
        t.row(&[&c.id1, &c.id2, &c.force, &c.distance, &c.a[0], &c.a[1], &c.b[0], &c.b[1]]);
    }
    // Each contact as two halves, from each sphere towards the other: a contact across the
    // periodic boundary shows on both sides of the cell.
    let mut segs = Vec::with_capacity(2 * ch.len());
    for c in &ch {
        let mid = [0.5 * (c.a[0] + c.b[0]), 0.5 * (c.a[1] + c.b[1])];
        segs.push(ForceSegment { a: c.a, b: mid, force: c.force });
        let b0 = p.pos[&c.id2].0;
        let half = [b0[0] - 0.5 * (c.b[0] - c.a[0]), b0[1] - 0.5 * (c.b[1] - c.a[1])];
        segs.push(ForceSegment { a: b0, b: half, force: c.force });
    }
    let spheres: Vec<([f64; 2], f64)> = p.pos.values().cloned().collect();
    let gamma = p.bx.xy / p.bx.len[1];
    let ncomp = ch.iter().filter(|c| c.force > 0.0).count();
    let sign = if direction == "minus_x" { "-x" } else { "+x" };
    let title =
        format!("Force chains at gamma = {gamma:.3} (shear {sign}; red compression, blue tension, width by |force|)");
    Figure { fig: "4a", stem: &stem, title: &title }.write(out, &t.text, index, |png| {
        let stretched = ch.iter().filter(|c| c.force < 0.0).count();
        let caption =
            format!("Force chains, shear {sign}, gamma = {gamma:.3}: {ncomp} compressed, {stretched} stretched");
        force_chains(png, &caption, &p.bx, &spheres, &segs)
    })
}
