//! A Verlet list of the near pairs: every pair of entries whose surface gap was below the outer
//! cutoff plus a skin when the list was built, found by a cell search. It stays valid while no
//! entry has moved more than half the skin since then (two spheres then close their gap by at
//! most one skin), so the lubrication pass of a DEM step walks the list instead of searching.
//! It is rebuilt when an entry moved further, or when the entries are not the ones of the build
//! (their number, owned count, tags or radii differ: LAMMPS reorders atoms and makes new
//! ghosts when it reneighbours), or when the cutoff changed.
//!
//! The pairs are kept sorted by (i, j), and the loads are added in that order, so the result is
//! the same to the bit as that of any complete search visiting the pairs in the same order.

use crate::error::Result;
use crate::fluid::Isa;
use crate::spheres::{SphereLoads, Spheres};

use super::cell_search::{add_pairs, search_pairs, PassScratch};
use super::simd_pass::moved_beyond;
use super::LubricationCutoffs;

/// The skin, in sphere radii. The spheres of the runs this fix is for move slowly on the DEM
/// time scale (a spinner moves ~1e-6 d per DEM step), so a thin skin costs few rebuilds, while
/// the list's extra pairs (gap between the outer cutoff and outer + skin) are walked every step.
/// On `lb_bench`'s monolayer at the outer cutoff d/4, 0.05 a lists 5838 pairs and 0.1 a 6331,
/// and the paper-size pass takes about a tenth less time. The fastest sphere sets how often the
/// list is rebuilt (a cell search, about 2 ms for 7334 spheres): in the main job (Re = 0.5,
/// 130 spinners, 0.1 a) once per ~900 DEM steps, LAMMPS's own reneighbouring 7 times less
/// often; at Re = 0.1 the spheres move about 5 times less per step. Internal: it changes the
/// cost only, never a result.
pub const SKIN_PER_RADIUS: f64 = 0.05;

/// Rebuild when an entry has moved this fraction of the skin: just under half, so that round-off
/// in the distances cannot hide a pair that came within the cutoff.
const MOVE_LIMIT: f64 = 0.49;

/// The persistent list of near pairs and what it was built for.
#[derive(Debug, Default)]
pub struct NearPairs {
    /// Entry pairs i < j this rank computes, sorted.
    pairs: Vec<[u32; 2]>,
    /// Positions, tags and radii of the entries at the build, and the owned count.
    built_x: Vec<f64>,
    built_tag: Vec<i64>,
    built_radius: Vec<f64>,
    built_owned: usize,
    /// The outer cutoff and skin of the build (NaN: never built).
    built_outer: f64,
    skin: f64,
    builds: u64,
    passes: u64,
    scratch: PassScratch,
}

impl NearPairs {
    pub fn new() -> NearPairs {
        NearPairs { built_outer: f64::NAN, ..NearPairs::default() }
    }

    /// A list whose pass runs the kernel of instruction set `isa` (`NearPairs::new` takes the
    /// widest this CPU has); refused if this CPU lacks it. Every one gives the same loads.
    pub fn with_isa(isa: Isa) -> Result<NearPairs> {
        if !Isa::available().contains(&isa) {
            return Err(crate::fix_error!("lubrication: this CPU cannot run the {isa:?} kernel"));
        }
        Ok(NearPairs { scratch: PassScratch::with_isa(isa), ..NearPairs::new() })
    }

    /// The instruction set of the pass.
    pub fn isa(&self) -> Isa {
        self.scratch.isa
    }

    /// Lists built so far, and lubrication passes made.
    pub fn builds(&self) -> u64 {
        self.builds
    }

    pub fn passes(&self) -> u64 {
        self.passes
    }

    /// Pairs in the list now.
    pub fn len(&self) -> usize {
        self.pairs.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// Add the lubrication corrections of every pair of `spheres` (equal radii) closer than the
    /// outer cutoff to `loads`, in a fluid of dynamic viscosity `eta`, rebuilding the list first
    /// if it is stale.
    pub fn lubricate(
        &mut self,
        spheres: &Spheres,
        eta: f64,
        cut: LubricationCutoffs,
        loads: &mut SphereLoads,
    ) -> Result<()> {
        if self.stale(spheres, cut.outer) {
            let a_max = spheres.radius.iter().cloned().fold(0.0, f64::max);
            self.build(spheres, cut.outer, SKIN_PER_RADIUS * a_max)?;
        }
        self.passes += 1;
        add_pairs(&self.pairs, spheres, eta, cut, loads, &mut self.scratch);
        Ok(())
    }

    /// Whether the list was built for other entries or another cutoff, or an entry has moved
    /// more than `MOVE_LIMIT` skins since the build.
    fn stale(&self, spheres: &Spheres, outer: f64) -> bool {
        if self.built_outer != outer
            || spheres.n_owned != self.built_owned
            || spheres.tag != self.built_tag.as_slice()
            || spheres.radius != self.built_radius.as_slice()
        {
            return true;
        }
        // a NaN position counts as moved
        moved_beyond(self.scratch.isa, spheres.x, &self.built_x, (MOVE_LIMIT * self.skin).powi(2))
    }

    /// Build the list of pairs with a gap below `outer + skin` by a cell search.
    fn build(&mut self, spheres: &Spheres, outer: f64, skin: f64) -> Result<()> {
        self.pairs = search_pairs(spheres, outer + skin)?;
        self.built_x.clear();
        self.built_x.extend_from_slice(spheres.x);
        self.built_tag.clear();
        self.built_tag.extend_from_slice(spheres.tag);
        self.built_radius.clear();
        self.built_radius.extend_from_slice(spheres.radius);
        self.built_owned = spheres.n_owned;
        self.built_outer = outer;
        self.skin = skin;
        self.builds += 1;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::cell_search::computes_pair;
    use super::super::resistance::pair_geometry;
    use super::super::simd_pass::BLOCK;
    use super::*;
    use crate::lubrication::pair_lubrication;

    const A: f64 = 0.5;
    const L: f64 = 12.0;
    const CUT: LubricationCutoffs = LubricationCutoffs { inner: 1e-3, outer: 0.25, sliding: 0.25, rotation: 0.25 };

    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    }

    /// A monolayer of owned spheres (tag, centre) in a periodic L x L box, dense enough that many
    /// pairs sit near the cutoff; spheres near x = 0 also appear as ghosts at x + L.
    struct Layer {
        tag: Vec<i64>,
        x: Vec<[f64; 3]>,
        v: Vec<[f64; 3]>,
        w: Vec<[f64; 3]>,
    }

    impl Layer {
        fn new(rng: &mut Rng) -> Layer {
            let mut x: Vec<[f64; 3]> = Vec::new();
            while x.len() < 70 {
                let p = [(rng.next() + 0.5) * L, (rng.next() + 0.5) * L, 0.5 + 0.05 * rng.next()];
                let free = x.iter().all(|q| {
                    let d: Vec<f64> = (0..3).map(|k| p[k] - q[k]).collect();
                    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() > 2.0 * A + 0.02
                });
                if free {
                    x.push(p);
                }
            }
            let n = x.len();
            let mut r3 = || [rng.next(), rng.next(), rng.next()];
            let v = (0..n).map(|_| r3()).collect();
            let w = (0..n).map(|_| r3()).collect();
            Layer { tag: (1..=n as i64).collect(), x, v, w }
        }

        /// Entries as LAMMPS hands them over: owned spheres in `order`, then the ghost images
        /// (x + L) of those within `ghost_reach` of x = 0, in the same order.
        fn entries(&self, order: &[usize], ghost_reach: f64) -> (usize, Vec<f64>, Vec<f64>, Vec<f64>, Vec<i64>) {
            let ghosts: Vec<usize> = order.iter().cloned().filter(|&i| self.x[i][0] < ghost_reach).collect();
            let (mut x, mut v, mut w, mut tag) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
            for (k, &i) in order.iter().chain(&ghosts).enumerate() {
                let shift = if k < order.len() { 0.0 } else { L };
                x.extend_from_slice(&[self.x[i][0] + shift, self.x[i][1], self.x[i][2]]);
                v.extend_from_slice(&self.v[i]);
                w.extend_from_slice(&self.w[i]);
                tag.push(self.tag[i]);
            }
            (order.len(), x, v, w, tag)
        }
    }

    /// Every pair this rank computes, in the order (i, j), without any search.
    fn all_pairs(s: &Spheres) -> Vec<[u32; 2]> {
        let n = s.len();
        (0..n)
            .flat_map(|i| (i + 1..n).map(move |j| [i as u32, j as u32]))
            .filter(|&[i, j]| computes_pair(s, i as usize, j as usize))
            .collect()
    }

    /// The pairs within the cutoff now (entry tags, so they compare across reorders).
    fn interacting(s: &Spheres) -> Vec<(i64, i64)> {
        let mut p: Vec<(i64, i64)> = all_pairs(s)
            .into_iter()
            .filter(|&[i, j]| pair_geometry(A, s.position(i as usize), s.position(j as usize), &CUT).is_some())
            .map(|[i, j]| (s.tag[i as usize].min(s.tag[j as usize]), s.tag[i as usize].max(s.tag[j as usize])))
            .collect();
        p.sort_unstable();
        p
    }

    /// Over 80 DEM steps of moving spheres (each moves up to ~0.2 skin per step, mostly in a
    /// direction of its own, so the list lives several steps and pairs cross the cutoff inside
    /// its life), a reorder of the entries, a ghost that appears, and one sphere jumping two
    /// skins: the list gives bitwise the loads of all pairs computed without a search, of the
    /// fresh cell search, and of `pair_lubrication` pair by pair.
    #[test]
    fn the_list_gives_the_loads_of_the_complete_search_bitwise() {
        let mut rng = Rng(0x9e3779b97f4a7c15);
        let mut layer = Layer::new(&mut rng);
        let n_owned = layer.x.len();
        let mut order: Vec<usize> = (0..n_owned).collect();
        let mut ghost_reach = 1.5;
        let mut list = NearPairs::new();
        let (mut at_build, mut changed_inside_a_life, mut forced) = (Vec::new(), 0, 0);
        let step_size = 0.3 * SKIN_PER_RADIUS * A;
        let drift: Vec<[f64; 2]> = (0..n_owned).map(|_| [rng.next(), rng.next()]).collect();
        for step in 0..80 {
            let builds_before = list.builds();
            let mut must_build = step == 0;
            match step {
                30 => {
                    // LAMMPS reorders atoms: same positions, other entry order
                    order.reverse();
                    order.swap(3, 17);
                    must_build = true;
                }
                50 => {
                    // a new ghost: the entry count changes
                    ghost_reach = 2.0;
                    must_build = true;
                }
                65 => {
                    // one sphere jumps two skins in a step
                    layer.x[order[5]][1] += 2.0 * SKIN_PER_RADIUS * A;
                    must_build = true;
                }
                _ => {
                    // each sphere drifts its own way, with some noise
                    for (p, d) in layer.x.iter_mut().zip(&drift) {
                        for k in 0..2 {
                            p[k] += step_size * (d[k] + 0.5 * rng.next());
                        }
                    }
                }
            }
            for (c, _) in layer.v.iter_mut().zip(0..) {
                c[0] += 0.1 * rng.next();
            }
            let (owned, x, v, w, tag) = layer.entries(&order, ghost_reach);
            let radius = vec![A; tag.len()];
            let s = Spheres::new(owned, &x, &v, &w, &radius, &tag).unwrap();
            let n = s.len();
            let (mut f, mut t) = (vec![0.0; 3 * n], vec![0.0; 3 * n]);
            list.lubricate(&s, 1.3, CUT, &mut SphereLoads::new(n, &mut f, &mut t).unwrap()).unwrap();
            let (mut f_all, mut t_all) = (vec![0.0; 3 * n], vec![0.0; 3 * n]);
            let mut loads = SphereLoads::new(n, &mut f_all, &mut t_all).unwrap();
            add_pairs(&all_pairs(&s), &s, 1.3, CUT, &mut loads, &mut PassScratch::default());
            let (mut f_cell, mut t_cell) = (vec![0.0; 3 * n], vec![0.0; 3 * n]);
            super::super::lubricate(&s, 1.3, CUT, &mut SphereLoads::new(n, &mut f_cell, &mut t_cell).unwrap()).unwrap();
            // and pair by pair with `pair_lubrication` (whose modes the pair tests check)
            let (mut f_pair, mut t_pair) = (vec![0.0; 3 * n], vec![0.0; 3 * n]);
            for [i, j] in all_pairs(&s).into_iter().map(|p| p.map(|e| e as usize)) {
                let (u, om) = ((s.velocity(i), s.velocity(j)), (s.angular_velocity(i), s.angular_velocity(j)));
                if let Some(p) = pair_lubrication(A, s.position(i), s.position(j), u.0, u.1, om.0, om.1, 1.3, CUT) {
                    for k in 0..3 {
                        f_pair[3 * i + k] += p.force[k];
                        t_pair[3 * i + k] += p.torque1[k];
                        f_pair[3 * j + k] -= p.force[k];
                        t_pair[3 * j + k] += p.torque2[k];
                    }
                }
            }
            assert_eq!((&f, &t), (&f_pair, &t_pair), "step {step}: against pair_lubrication");
            assert!(f.iter().any(|&v| v != 0.0), "step {step}: no pair acts");
            assert_eq!(f, f_all, "step {step}: forces");
            assert_eq!(t, t_all, "step {step}: torques");
            assert_eq!((&f, &t), (&f_cell, &t_cell), "step {step}: against the cell search");
            let built = list.builds() > builds_before;
            if must_build {
                assert!(built, "step {step}: the list must be rebuilt");
                forced += 1;
            }
            let now = interacting(&s);
            if built {
                at_build = now;
            } else if now != at_build {
                changed_inside_a_life += 1;
            }
        }
        eprintln!("{} builds, pairs changed inside a life {changed_inside_a_life} times", list.builds());
        assert_eq!(forced, 4);
        // the list is reused, and pairs came within (or left) the cutoff while it was
        assert!(list.builds() < 40, "{} builds in 80 steps", list.builds());
        assert!(changed_inside_a_life >= 5, "pairs changed inside a list's life only {changed_inside_a_life} times");
        assert_eq!(list.passes(), 80);
    }

    /// The pass of every instruction set this CPU runs gives bitwise the loads of the baseline
    /// kernel and of `pair_lubrication` pair by pair, on a layer with pairs in and beyond the
    /// cutoff, overlapping pairs, a block that is not full, and per-mode cutoffs.
    #[test]
    fn every_instruction_set_gives_the_baseline_loads_bitwise() {
        let mut rng = Rng(0x2545f4914f6cdd1d);
        let mut layer = Layer::new(&mut rng);
        // squeeze a few pairs into overlap and below the inner cutoff
        for k in 0..6 {
            let (p, q) = (layer.x[2 * k], &mut layer.x[2 * k + 1]);
            *q = [p[0] + 2.0 * A - 0.01 + 0.003 * k as f64, p[1], p[2]];
        }
        let order: Vec<usize> = (0..layer.x.len()).collect();
        let (owned, x, v, w, tag) = layer.entries(&order, 1.5);
        let radius = vec![A; tag.len()];
        let s = Spheres::new(owned, &x, &v, &w, &radius, &tag).unwrap();
        let n = s.len();
        let pairs = all_pairs(&s);
        assert!(pairs.len() > 300 && !pairs.len().is_multiple_of(BLOCK), "{} pairs", pairs.len());
        let cuts = [CUT, LubricationCutoffs { inner: 1e-3, outer: 0.25, sliding: 0.12, rotation: 0.07 }];
        let cuts = [cuts[0], cuts[1], LubricationCutoffs { sliding: 0.07, rotation: 0.12, ..cuts[1] }];
        assert!(Isa::available().contains(&Isa::Baseline));
        for cut in cuts {
            let loads_of = |isa: Isa| {
                let (mut f, mut t) = (vec![0.0; 3 * n], vec![0.0; 3 * n]);
                let mut loads = SphereLoads::new(n, &mut f, &mut t).unwrap();
                add_pairs(&pairs, &s, 1.3, cut, &mut loads, &mut PassScratch::with_isa(isa));
                (f, t)
            };
            let (mut f_pair, mut t_pair) = (vec![0.0; 3 * n], vec![0.0; 3 * n]);
            let mut acting = 0;
            for &[i, j] in &pairs {
                let (i, j) = (i as usize, j as usize);
                let (u, om) = ((s.velocity(i), s.velocity(j)), (s.angular_velocity(i), s.angular_velocity(j)));
                if let Some(p) = pair_lubrication(A, s.position(i), s.position(j), u.0, u.1, om.0, om.1, 1.3, cut) {
                    acting += 1;
                    for k in 0..3 {
                        f_pair[3 * i + k] += p.force[k];
                        t_pair[3 * i + k] += p.torque1[k];
                        f_pair[3 * j + k] -= p.force[k];
                        t_pair[3 * j + k] += p.torque2[k];
                    }
                }
            }
            assert!(acting >= 20 && acting < pairs.len(), "{acting} of {} pairs act", pairs.len());
            let baseline = loads_of(Isa::Baseline);
            assert_eq!(baseline, (f_pair, t_pair), "{cut:?}: baseline against pair_lubrication");
            for isa in Isa::available() {
                let (f, t) = loads_of(isa);
                let same = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
                assert!(same(&f, &baseline.0) && same(&t, &baseline.1), "{isa:?}, {cut:?}: not the baseline loads");
                assert_eq!(NearPairs::with_isa(isa).unwrap().isa(), isa);
            }
            eprintln!("{:?}: {acting} of {} pairs act, bitwise on {:?}", cut, pairs.len(), Isa::available());
        }
    }

    /// The move check flags exactly the entries past the limit (or at NaN), wherever they sit in
    /// the groups of its loop, on every instruction set.
    #[test]
    fn the_move_check_is_the_same_on_every_instruction_set() {
        let mut rng = Rng(11);
        let built: Vec<f64> = (0..3 * 37).map(|_| rng.next()).collect();
        let limit: f64 = 0.02;
        for isa in Isa::available() {
            assert!(!moved_beyond(isa, &built, &built, limit * limit));
            for entry in [0, 15, 16, 31, 32, 36] {
                for (k, scale, expect) in [(0, 0.999, false), (1, 1.001, true), (2, 1.001, true)] {
                    let mut x = built.clone();
                    x[3 * entry + k] += scale * limit;
                    assert_eq!(moved_beyond(isa, &x, &built, limit * limit), expect, "{isa:?} entry {entry}");
                }
                let mut x = built.clone();
                x[3 * entry + 1] = f64::NAN;
                assert!(moved_beyond(isa, &x, &built, limit * limit), "{isa:?} entry {entry} at NaN");
            }
        }
    }

    /// Spheres that do not move: one build, however many passes; a changed cutoff rebuilds.
    #[test]
    fn a_still_configuration_is_searched_once() {
        let mut rng = Rng(7);
        let layer = Layer::new(&mut rng);
        let order: Vec<usize> = (0..layer.x.len()).collect();
        let (owned, x, v, w, tag) = layer.entries(&order, 1.5);
        let radius = vec![A; tag.len()];
        let s = Spheres::new(owned, &x, &v, &w, &radius, &tag).unwrap();
        let n = s.len();
        let mut list = NearPairs::new();
        let (mut f, mut t) = (vec![0.0; 3 * n], vec![0.0; 3 * n]);
        for _ in 0..10 {
            list.lubricate(&s, 1.0, CUT, &mut SphereLoads::new(n, &mut f, &mut t).unwrap()).unwrap();
        }
        assert_eq!(list.builds(), 1);
        assert!(!list.is_empty());
        let wider = LubricationCutoffs::new(1e-3, 0.3);
        list.lubricate(&s, 1.0, wider, &mut SphereLoads::new(n, &mut f, &mut t).unwrap()).unwrap();
        assert_eq!(list.builds(), 2);
    }
}
