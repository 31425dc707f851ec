//! The solid field of one LB step: for every node covered by spheres, which spheres, their
//! solid fractions and solid velocities. Uncovered nodes take the plain BGK path.

use super::cover_rows::RowIndex;
use super::LatticeSphere;
use crate::disjoint::Disjoint;
use crate::memory::{prefetch, prefetch_all};
use std::sync::atomic::{AtomicU32, Ordering::Relaxed};

/// At most this many spheres share one node; more (a rare triple junction) keep the largest.
pub const MAX_COVER: usize = 4;

/// The spheres covering one node.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Cover {
    pub count: usize,
    /// Index of the sphere entry (owned + ghost order of the coupling call).
    pub sphere: [u32; MAX_COVER],
    /// Solid fraction eps_s of each sphere in this node; the sum is at most 1.
    pub eps: [f64; MAX_COVER],
}

const NONE: u32 = u32::MAX;

/// How long one mapping's stages took, in seconds: the pass over the entries (parallel), and
/// putting its outcome into the field (the shared covers capped, the entries with new nodes
/// patched in or the field assembled again; in part serial).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MappingTimes {
    pub pass: f64,
    pub apply: f64,
}

#[derive(Clone, Debug, Default)]
pub struct SolidField {
    node_cover: Vec<u32>,
    /// The covers, one per covered node: the first `sorted` in node order, the rest (patched in
    /// since) in any order. A cover of the sorted run whose node lost its last sphere stays as
    /// a tombstone (count 0, no node points to it), so the run stays in node order.
    pub(super) covers: Vec<Cover>,
    /// Node index of each cover.
    pub(super) nodes: Vec<usize>,
    /// For each sphere entry, the (cover, slot) pairs it occupies, in node order (the order in
    /// which the momentum sums add its nodes' loads).
    pub(super) sphere_slots: Vec<Vec<(u32, u8)>>,
    /// The mapped spheres; the solid velocity of a node is computed from them where needed.
    pub(super) spheres: Vec<LatticeSphere>,
    /// Where each row's covers are (`CoverRows`): built by the first sweep after the field was
    /// assembled, ordered or added to, which drop it (`covers_moved`); kept while fractions
    /// change in place, and brought up to date by `patch` (the later covers' ranges only).
    pub(super) row_index: std::sync::OnceLock<RowIndex>,
    /// Each sphere entry's (node, eps) in lattice order, as last computed (kept buffers).
    pub(super) mapped: Vec<Vec<(usize, f64)>>,
    /// Each entry's sphere (centre, radius) where its nodes were last computed.
    pub(super) mapped_at: Vec<super::mapping::MappedAt>,
    /// Whether the field is `map_spheres`'s from `mapped` (false where it was built otherwise,
    /// with `add`: the next mapping then starts afresh).
    pub(super) from_mapped: bool,
    /// How far (lattice units, along each axis) a sphere may move before it is mapped again.
    pub(super) tolerance: f64,
    /// Entries whose fractions the last mapping computed afresh.
    pub remapped: usize,
    /// Whether the last mapping patched entries with new nodes in (`patch`).
    pub(super) patched: bool,
    /// Assemblies of the whole field from every entry's nodes (`assemble`) so far: the full
    /// mappings, as against the kept, updated and patched entries of the others.
    pub assemblies: u64,
    /// How long the last `map_spheres` took, stage by stage.
    pub times: MappingTimes,
    /// Each entry's nodes that other entries cover too (the assembly's scratch).
    shared: Vec<Vec<SharedNode>>,
    /// Entries with a slot in a full cover (MAX_COVER spheres, where `assemble` may have left
    /// one out), as the last assembly made them: `patch` gives up on a full cover and
    /// `update_in_place` changes no cover's spheres, so this holds until the next assembly.
    in_full_cover: Vec<bool>,
    /// How many covers, from the first, are in node order (`assemble`, `order_by_node`); `add`
    /// and `patch` put new ones after them.
    pub(super) sorted: usize,
    /// Tombstones among the sorted covers.
    pub(super) tombstones: usize,
    /// The covers after the sorted run, by node (`patch` keeps it; stale after `add`).
    pub(super) unsorted: Vec<u32>,
    /// The buffers `order_by_node` fills (kept, so their pages stay mapped).
    spare: (Vec<Cover>, Vec<usize>),
}

impl SolidField {
    pub fn empty(n_nodes: usize) -> SolidField {
        SolidField {
            node_cover: vec![NONE; n_nodes],
            covers: Vec::new(),
            nodes: Vec::new(),
            sphere_slots: Vec::new(),
            spheres: Vec::new(),
            row_index: std::sync::OnceLock::new(),
            mapped: Vec::new(),
            mapped_at: Vec::new(),
            from_mapped: false,
            tolerance: 0.0,
            remapped: 0,
            patched: false,
            assemblies: 0,
            times: MappingTimes::default(),
            shared: Vec::new(),
            in_full_cover: Vec::new(),
            sorted: 0,
            tombstones: 0,
            unsorted: Vec::new(),
            spare: (Vec::new(), Vec::new()),
        }
    }

    pub fn clear(&mut self) {
        self.covers_moved();
        for &n in &self.nodes {
            self.node_cover[n] = NONE;
        }
        self.covers.clear();
        self.nodes.clear();
        self.sphere_slots.iter_mut().for_each(Vec::clear);
        self.from_mapped = false;
        (self.sorted, self.tombstones) = (0, 0);
        self.unsorted.clear();
    }

    /// How far (lattice units, along each axis) a sphere may move from where its fractions were
    /// computed before `map_spheres` computes them again: 0 (the default) computes again every
    /// sphere that moved at all, which leaves the field exactly a fresh mapping's.
    pub fn set_map_tolerance(&mut self, tolerance: f64) {
        assert!(tolerance >= 0.0, "map tolerance {tolerance} is negative");
        self.tolerance = tolerance;
    }

    /// Make room for `n` sphere entries.
    pub fn reserve_spheres(&mut self, n: usize) {
        if self.sphere_slots.len() < n {
            self.sphere_slots.resize_with(n, Vec::new);
        }
    }

    #[inline(always)]
    pub fn cover_of(&self, node: usize) -> Option<usize> {
        match self.node_cover[node] {
            NONE => None,
            c => Some(c as usize),
        }
    }

    /// Covered nodes (covers less tombstones).
    pub fn covered_nodes(&self) -> usize {
        self.covers.len() - self.tombstones
    }

    /// Covers out of node order, and tombstones: what `order_by_node` would tidy.
    pub fn out_of_order(&self) -> usize {
        self.covers.len() - self.sorted + self.tombstones
    }

    /// Solid velocities u_s = v + omega x (x_node - X) of the spheres of `cover` at the node
    /// at `position` (lattice units).
    #[inline(always)]
    pub fn solid_velocities(&self, cover: &Cover, position: [f64; 3]) -> [[f64; 3]; MAX_COVER] {
        let mut u = [[0.0; 3]; MAX_COVER];
        for s in 0..cover.count {
            let sphere = &self.spheres[cover.sphere[s] as usize];
            u[s] = sphere.surface_velocity(sphere.lever(position));
        }
        u
    }

    /// The covers, one per covered node (tombstones, count 0, among them: `nodes`).
    #[inline(always)]
    pub fn covers(&self) -> &[Cover] {
        &self.covers
    }

    /// The node of each cover.
    #[inline(always)]
    pub fn nodes(&self) -> &[usize] {
        &self.nodes
    }

    /// The mapped sphere entries (owned + ghost order of the coupling call).
    #[inline(always)]
    pub fn spheres(&self) -> &[LatticeSphere] {
        &self.spheres
    }

    /// Set the sphere entries whose solid velocities the covers' nodes take (a mapping sets
    /// its spheres; a field built with `add` needs them set).
    pub fn set_spheres(&mut self, spheres: &[LatticeSphere]) {
        self.spheres.clear();
        self.spheres.extend_from_slice(spheres);
    }

    /// Bytes the covers take.
    pub fn cover_bytes(&self) -> usize {
        self.covers.capacity() * std::mem::size_of::<Cover>()
    }

    /// Drop the rows' index of the covers (`row_index`): a cover is about to be added, removed
    /// or moved.
    #[inline]
    fn covers_moved(&mut self) {
        self.row_index.take();
    }

    /// Add sphere `sphere` with fraction `eps` to node `node`.
    pub fn add(&mut self, node: usize, sphere: u32, eps: f64) {
        self.covers_moved();
        self.from_mapped = false;
        let c = match self.cover_of(node) {
            Some(c) => c,
            None => {
                self.node_cover[node] = self.covers.len() as u32;
                self.covers.push(Cover::default());
                self.nodes.push(node);
                self.covers.len() - 1
            }
        };
        let slot = add_to_cover(&mut self.covers[c], sphere, eps);
        if let Some(k) = slot {
            self.reserve_spheres(sphere as usize + 1);
            self.sphere_slots[sphere as usize].push((c as u32, k as u8));
        }
    }

    /// Rescale the fractions of nodes whose spheres add up past 1.
    pub fn cap_fractions(&mut self) {
        self.covers.iter_mut().for_each(cap_fractions);
    }

    /// Total solid fraction of node `node`.
    pub fn fraction(&self, node: usize) -> f64 {
        self.cover_of(node).map_or(0.0, |c| self.covers[c].eps[..self.covers[c].count].iter().sum())
    }
}

/// A node of one sphere entry that other entries cover too: its place in the entry's node list
/// and where the entry ended up (`SHARED_REJECTED`: left out, MAX_COVER larger ones hold it).
#[derive(Clone, Copy, Debug)]
struct SharedNode {
    index: u32,
    cover: u32,
    slot: u8,
}

const SHARED_REJECTED: u8 = u8::MAX;

/// `node_cover` as atomics: the assembly's threads claim nodes through it.
fn atomic(node_cover: &mut [u32]) -> &[AtomicU32] {
    // SAFETY: AtomicU32 has the size, alignment and bit validity of u32, and the exclusive
    // borrow keeps every other access out while the view lives.
    unsafe { &*(node_cover as *mut [u32] as *const [AtomicU32]) }
}

/// Run `f` on every element of `items` with its index, in parallel where built so.
fn each_mut<T: Send, F: Fn(usize, &mut T) + Sync + Send>(items: &mut [T], f: F) {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        items.par_iter_mut().enumerate().for_each(|(j, t)| f(j, t));
    }
    #[cfg(not(feature = "parallel"))]
    items.iter_mut().enumerate().for_each(|(j, t)| f(j, t));
}

/// Number the claimed nodes (those whose `node_cover` is not NONE) in node order, in place:
/// each becomes its rank among them. Returns how many there are.
fn number_in_node_order(node_cover: &mut [u32]) -> usize {
    const SPAN: usize = 1 << 15;
    let count = |span: &[u32]| span.iter().filter(|&&c| c != NONE).count();
    let number = |(span, mut next): (&mut [u32], usize)| {
        for c in span.iter_mut().filter(|c| **c != NONE) {
            *c = next as u32;
            next += 1;
        }
    };
    #[cfg(feature = "parallel")]
    let counts: Vec<usize> = {
        use rayon::prelude::*;
        node_cover.par_chunks(SPAN).map(count).collect()
    };
    #[cfg(not(feature = "parallel"))]
    let counts: Vec<usize> = node_cover.chunks(SPAN).map(count).collect();
    let mut firsts = Vec::with_capacity(counts.len());
    let mut total = 0;
    for n in counts {
        firsts.push(total);
        total += n;
    }
    assert!(total < NONE as usize, "{total} covered nodes do not fit a u32 index");
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        node_cover.par_chunks_mut(SPAN).zip(firsts).for_each(number);
    }
    #[cfg(not(feature = "parallel"))]
    node_cover.chunks_mut(SPAN).zip(firsts).for_each(number);
    total
}

impl SolidField {
    /// Whether entry `j`, with node list `old` in this field, can take node list `new` in place:
    /// the same nodes, none of them in a full cover (where `assemble` may leave some out, by
    /// fraction).
    pub(super) fn on_the_same_nodes(&self, j: usize, old: &[(usize, f64)], new: &[(usize, f64)]) -> bool {
        let Some(slots) = self.sphere_slots.get(j) else { return false };
        old.len() == new.len()
            && slots.len() == old.len()
            && old.iter().zip(new).all(|(a, b)| a.0 == b.0)
            && !self.in_full_cover.get(j).copied().unwrap_or(true)
    }

    /// Cap the `shared` covers (any order, repeats allowed) of the entries whose new fractions
    /// `write_in_place` put in place (`updated[j]`), as `assemble` caps them: a cover whose
    /// spheres all moved in place is capped as it is, and one with another sphere rebuilt from
    /// the node lists of all its entries (but one that a changed entry left, which `patch`
    /// rebuilds after).
    pub(super) fn cap_shared_covers(&mut self, shared: Vec<u32>, updated: &[bool]) {
        let shared = once_each(&shared, self.covers.len());
        let covers = Disjoint::new(&mut self.covers);
        let (mapped, nodes) = (&self.mapped, &self.nodes);
        let rebuild = |c: u32| {
            // SAFETY: each shared cover comes once
            let cover = unsafe { covers.get_mut(c as usize) };
            if cover.sphere[..cover.count].iter().all(|&j| updated[j as usize]) {
                // every slot holds its entry's new fraction
                cap_fractions(cover);
                return;
            }
            let n = nodes[c as usize];
            for k in 0..cover.count {
                let list = &mapped[cover.sphere[k] as usize];
                match list.binary_search_by_key(&n, |e| e.0) {
                    Ok(i) => cover.eps[k] = list[i].1,
                    // an entry with new nodes has left this one: `patch` rebuilds the cover
                    Err(_) => return,
                }
            }
            cap_fractions(cover);
        };
        // the shared covers are a few percent of all, scattered: each one read is a miss, asked
        // for `CAP_AHEAD` covers before it is needed
        let run = |run: &[u32]| {
            for (i, &c) in run.iter().enumerate() {
                if let Some(&next) = run.get(i + CAP_AHEAD) {
                    ask_for_cover(covers.address(next as usize));
                }
                rebuild(c);
            }
        };
        #[cfg(feature = "parallel")]
        {
            use rayon::prelude::*;
            shared.par_chunks(CAP_RUN).for_each(run);
        }
        #[cfg(not(feature = "parallel"))]
        run(&shared);
    }

    /// Patch in `changed` entries (ascending) whose node lists in `mapped` are new (their old
    /// nodes are those of their slots): each node an entry left, kept or joined has its cover's
    /// spheres and fractions rebuilt from the node lists, as `assemble` builds them (entries in
    /// order, capped), empty covers are filled from the end, and the slots follow. False where a
    /// touched cover holds or would hold MAX_COVER entries (where `assemble` may leave some out):
    /// the field is then half patched and must be assembled again.
    pub(super) fn patch(&mut self, changed: &[usize]) -> bool {
        // the sorted run's nodes stay (tombstones keep theirs): its ranges in the rows' index
        // hold, the later covers' are found again below
        let index = self.row_index.take();
        let Some(touched) = self.move_entries(changed) else { return false };
        let Some(holes) = self.refresh_covers(&touched, changed) else { return false };
        for (i, &j) in changed.iter().enumerate() {
            // the next entry's nodes' covers (its own, and its covers, are in cache from the
            // first pass)
            if let Some(&next) = changed.get(i + 1) {
                self.ask_for_node_covers(next);
            }
            let slots = &mut self.sphere_slots[j];
            slots.clear();
            for &(n, _) in &self.mapped[j] {
                let c = self.node_cover[n] as usize;
                let k = self.covers[c].sphere[..self.covers[c].count].iter().position(|&s| s as usize == j);
                slots.push((c as u32, k.expect("entry j is in the cover of its node") as u8));
            }
        }
        self.fill_holes(&holes);
        self.unsorted.clear();
        self.unsorted.extend(self.sorted as u32..self.covers.len() as u32);
        let nodes = &self.nodes;
        self.unsorted.sort_unstable_by_key(|&c| nodes[c as usize]);
        if let Some(mut index) = index {
            index.later_moved(self);
            let _ = self.row_index.set(index);
        }
        true
    }

    /// `patch`'s first pass: each changed entry leaves the covers of the nodes it left and
    /// joins those of the nodes it joined (spheres in entry order). A node it kept whose cover
    /// is its alone takes its new fraction here (capped, as `refresh_covers` would); the other
    /// covers it touched are returned (sorted, once each), or None where one holds or would
    /// hold MAX_COVER entries.
    fn move_entries(&mut self, changed: &[usize]) -> Option<Vec<usize>> {
        let mut touched: Vec<usize> = Vec::new();
        for (i, &j) in changed.iter().enumerate() {
            self.ask_ahead(changed, i);
            // the old nodes' covers are the entry's slots' (a covered node keeps its cover here)
            let old: Vec<(usize, usize)> =
                self.sphere_slots[j].iter().map(|&(c, _)| (self.nodes[c as usize], c as usize)).collect();
            let (mut a, mut b) = (0, 0);
            while a < old.len() || b < self.mapped[j].len() {
                let (o, m) = (old.get(a).copied(), self.mapped[j].get(b).map(|e| e.0));
                let j = j as u32;
                if let Some((o, c)) = o.filter(|&(o, _)| Some(o) == m) {
                    debug_assert_eq!(self.node_cover[o] as usize, c);
                    let cover = &mut self.covers[c];
                    if cover.count == MAX_COVER {
                        return None;
                    }
                    if cover.count == 1 {
                        cover.eps[0] = self.mapped[j as usize][b].1;
                        cap_fractions(cover);
                    } else {
                        touched.push(c);
                    }
                    (a, b) = (a + 1, b + 1);
                } else if let Some((o, c)) = o.filter(|&(o, _)| m.is_none_or(|m| o < m)) {
                    // left node o
                    debug_assert_eq!(self.node_cover[o] as usize, c);
                    let cover = &mut self.covers[c];
                    let k = cover.sphere[..cover.count].iter().position(|&s| s == j)?;
                    if cover.count == MAX_COVER {
                        return None;
                    }
                    cover.sphere.copy_within(k + 1..cover.count, k);
                    cover.count -= 1;
                    touched.push(c);
                    a += 1;
                } else {
                    // joined node m
                    let c = self.cover_for(m.expect("a node of the new list"));
                    let cover = &mut self.covers[c];
                    if cover.count + 1 >= MAX_COVER {
                        return None;
                    }
                    let k = cover.sphere[..cover.count].partition_point(|&s| s < j);
                    cover.sphere.copy_within(k..cover.count, k + 1);
                    cover.sphere[k] = j;
                    cover.count += 1;
                    touched.push(c);
                    b += 1;
                }
            }
        }
        touched.sort_unstable();
        touched.dedup();
        Some(touched)
    }

    /// Ask for what `move_entries` reads of the changed entries after the `i`th, one miss after
    /// another if read cold: the slots and new node list of the one after next, and the old
    /// covers (and their nodes) and the new nodes' covers of the next.
    fn ask_ahead(&self, changed: &[usize], i: usize) {
        if let Some(&j) = changed.get(i + 2) {
            prefetch_all(&self.sphere_slots[j]);
            prefetch_all(&self.mapped[j]);
        }
        if let Some(&j) = changed.get(i + 1) {
            for &(c, _) in &self.sphere_slots[j] {
                ask_for_cover(&self.covers[c as usize] as *const Cover as usize);
                prefetch(&self.nodes[c as usize]);
            }
            self.ask_for_node_covers(j);
        }
    }

    /// Ask for the `node_cover` entries of entry `j`'s (new) nodes.
    fn ask_for_node_covers(&self, j: usize) {
        for &(n, _) in &self.mapped[j] {
            prefetch(&self.node_cover[n]);
        }
    }

    /// The cover of node `m`: its own, its tombstone in the sorted run, else a new one after
    /// the others.
    fn cover_for(&mut self, m: usize) -> usize {
        if let Some(c) = self.cover_of(m) {
            return c;
        }
        match self.nodes[..self.sorted].binary_search(&m) {
            Ok(c) => {
                debug_assert_eq!(self.covers[c].count, 0, "a node without a cover has a tombstone");
                self.tombstones -= 1;
                self.node_cover[m] = c as u32;
                c
            }
            Err(_) => {
                self.node_cover[m] = self.covers.len() as u32;
                self.covers.push(Cover::default());
                self.nodes.push(m);
                self.covers.len() - 1
            }
        }
    }

    /// `patch`'s second pass: the fractions of the `touched` covers from the node lists
    /// (capped), and the slots of the unchanged entries in them. The covers left empty (the
    /// holes, ascending), or None where a list lacks a node its cover names.
    fn refresh_covers(&mut self, touched: &[usize], changed: &[usize]) -> Option<Vec<usize>> {
        let is_changed = |s: u32| changed.binary_search(&(s as usize)).is_ok();
        let mut holes = Vec::new();
        for &c in touched {
            let n = self.nodes[c];
            let cover = &mut self.covers[c];
            if cover.count == 0 {
                holes.push(c);
                continue;
            }
            for k in 0..cover.count {
                let e = cover.sphere[k] as usize;
                let list = &self.mapped[e];
                let i = if is_changed(e as u32) {
                    list.binary_search_by_key(&n, |e| e.0).ok()?
                } else {
                    // an unchanged entry's slot of this cover (its slots are as they were, the
                    // covers not yet moved), found by a scan (a binary search by node reads a
                    // node per step, each a miss), and its place in the list is the slot's where
                    // the entry has a slot for every node of its list (not so where an assembly
                    // left it out of a full cover)
                    let slots = &mut self.sphere_slots[e];
                    let i = slots.iter().position(|&(s, _)| s as usize == c)?;
                    slots[i] = (c as u32, k as u8);
                    if slots.len() == list.len() {
                        i
                    } else {
                        list.binary_search_by_key(&n, |e| e.0).ok()?
                    }
                };
                debug_assert_eq!(list[i].0, n);
                cover.eps[k] = list[i].1;
            }
            cap_fractions(cover);
        }
        Some(holes)
    }

    /// Empty covers: tombstones in the sorted run, filled from the end after it (last first).
    fn fill_holes(&mut self, holes: &[usize]) {
        for &hole in holes.iter().rev() {
            self.node_cover[self.nodes[hole]] = NONE;
            if hole < self.sorted {
                self.covers[hole] = Cover::default();
                self.tombstones += 1;
                continue;
            }
            let last = self.covers.len() - 1;
            if hole != last {
                let (cover, n) = (self.covers[last], self.nodes[last]);
                for k in 0..cover.count {
                    let slots = &mut self.sphere_slots[cover.sphere[k] as usize];
                    let i =
                        slots.binary_search_by_key(&n, |&(c, _)| self.nodes[c as usize]).expect("a slot of the cover");
                    slots[i].0 = hole as u32;
                }
                self.covers[hole] = cover;
                self.nodes[hole] = n;
                self.node_cover[n] = hole as u32;
            }
            self.covers.pop();
            self.nodes.pop();
        }
    }

    /// Put the covers in node order, so that the sweep, which visits the nodes in order, reads
    /// them as one stream: each cover moves to its node's rank among the covered nodes, and the
    /// slots follow. Nothing else changes.
    pub(super) fn order_by_node(&mut self) {
        self.covers_moved();
        let total = number_in_node_order(&mut self.node_cover);
        assert_eq!(total, self.covered_nodes(), "every cover but the tombstones has its own node");
        let (mut covers, mut nodes) = std::mem::take(&mut self.spare);
        covers.resize(total, Cover::default());
        nodes.resize(total, 0);
        {
            let (to_covers, to_nodes) = (Disjoint::new(&mut covers), Disjoint::new(&mut nodes));
            let (node_cover, from_covers, from_nodes) = (&self.node_cover, &self.covers, &self.nodes);
            let place = |c: usize| {
                if from_covers[c].count == 0 {
                    return; // a tombstone
                }
                let (n, k) = (from_nodes[c], node_cover[from_nodes[c]] as usize);
                // SAFETY: each covered node has one cover, so each rank k comes once
                unsafe {
                    to_covers.write_checked(k, from_covers[c]);
                    to_nodes.write_checked(k, n);
                }
            };
            #[cfg(feature = "parallel")]
            {
                use rayon::prelude::*;
                (0..from_covers.len()).into_par_iter().for_each(place);
            }
            #[cfg(not(feature = "parallel"))]
            (0..from_covers.len()).for_each(place);
            let (node_cover, old_nodes) = (&self.node_cover, &self.nodes);
            each_mut(&mut self.sphere_slots, |_, slots| {
                for slot in slots.iter_mut() {
                    slot.0 = node_cover[old_nodes[slot.0 as usize]];
                }
            });
        }
        self.spare = (std::mem::replace(&mut self.covers, covers), std::mem::replace(&mut self.nodes, nodes));
        (self.sorted, self.tombstones) = (total, 0);
        self.unsorted.clear();
    }

    /// Build the field from each sphere entry's (node, eps) list in lattice order: the same
    /// covers, slots and capped fractions as adding the entries one by one in entry order
    /// (`add`, then `cap_fractions`), with the nodes of one entry alone (nearly all) assembled in
    /// parallel. A node that several entries cover is found by letting every entry claim its
    /// nodes, then reading back who holds each: an entry that finds another holding one of its
    /// nodes reports the pair, and those nodes are assembled serially, entry by entry in order.
    /// The covers come in node order.
    pub(super) fn assemble(&mut self, mapped: Vec<Vec<(usize, f64)>>) {
        self.covers_moved();
        self.assemblies += 1;
        let n_entries = mapped.len();
        self.shared.resize_with(n_entries.max(self.shared.len()), Vec::new);
        self.reserve_spheres(n_entries);
        self.sphere_slots.truncate(n_entries);
        let mut shared = std::mem::take(&mut self.shared);
        self.claim(&mapped, &mut shared[..n_entries]);
        let shared_covers = share_nodes(&mapped, &mut shared[..n_entries]);
        self.in_full_cover.clear();
        self.in_full_cover.resize(n_entries, false);
        for (_, c) in shared_covers.iter().filter(|(_, c)| c.count == MAX_COVER) {
            c.sphere.iter().for_each(|&j| self.in_full_cover[j as usize] = true);
        }
        shared[..n_entries].iter_mut().for_each(|s| s.sort_unstable_by_key(|f| f.index));
        // covers in node order: every claimed node's cover is its rank among the claimed nodes
        let total = number_in_node_order(&mut self.node_cover);
        debug_assert_eq!(
            total,
            mapped.iter().zip(&shared).map(|(m, s)| m.len() - s.len()).sum::<usize>() + shared_covers.len()
        );
        self.covers.resize(total, Cover::default());
        self.nodes.resize(total, 0);
        self.write_alone_covers(&mapped, &shared);
        for &(n, c) in &shared_covers {
            let k = self.node_cover[n] as usize;
            self.covers[k] = c;
            self.nodes[k] = n;
        }
        (self.sorted, self.tombstones) = (total, 0);
        self.unsorted.clear();
        self.shared = shared;
        self.mapped = mapped;
    }

    /// `assemble`'s first pass: every node of every entry claimed by one of its entries (the
    /// last to write), and in `shared[j]` entry j's nodes that another entry holds.
    fn claim(&mut self, mapped: &[Vec<(usize, f64)>], shared: &mut [Vec<SharedNode>]) {
        {
            let cover = atomic(&mut self.node_cover);
            // the last mapping's nodes are free again
            #[cfg(feature = "parallel")]
            {
                use rayon::prelude::*;
                self.nodes.par_iter().for_each(|&n| cover[n].store(NONE, Relaxed));
            }
            #[cfg(not(feature = "parallel"))]
            self.nodes.iter().for_each(|&n| cover[n].store(NONE, Relaxed));
            // claim, then read back; the threads are joined between the two passes
            each_mut(shared, |j, _| {
                for &(n, _) in &mapped[j] {
                    cover[n].store(j as u32, Relaxed);
                }
            });
            each_mut(shared, |j, found| {
                found.clear();
                for (i, &(n, _)) in mapped[j].iter().enumerate() {
                    let holder = cover[n].load(Relaxed);
                    if holder != j as u32 {
                        found.push(SharedNode { index: i as u32, cover: holder, slot: 0 });
                    }
                }
            });
        }
    }

    /// `assemble`'s last pass: the covers of the nodes one entry covers, and every entry's slots.
    fn write_alone_covers(&mut self, mapped: &[Vec<(usize, f64)>], shared: &[Vec<SharedNode>]) {
        let n_entries = mapped.len();
        {
            let covers = Disjoint::new(&mut self.covers);
            let nodes = Disjoint::new(&mut self.nodes);
            let node_cover = &self.node_cover;
            each_mut(&mut self.sphere_slots[..n_entries], |j, slots| {
                slots.clear();
                let mut shared = shared[j].iter().peekable();
                for (i, &(n, eps)) in mapped[j].iter().enumerate() {
                    let c = node_cover[n];
                    if let Some(f) = shared.next_if(|f| f.index as usize == i) {
                        if f.slot != SHARED_REJECTED {
                            slots.push((c, f.slot));
                        }
                        continue;
                    }
                    let mut alone = Cover { count: 1, ..Cover::default() };
                    alone.sphere[0] = j as u32;
                    alone.eps[0] = eps;
                    cap_fractions(&mut alone);
                    // SAFETY: the cover of a node of entry j's alone is written by entry j alone
                    unsafe {
                        covers.write_checked(c as usize, alone);
                        nodes.write_checked(c as usize, n);
                    }
                    slots.push((c, 0));
                }
            });
        }
    }
}

/// Put one entry's new fractions `new`, on the nodes of its `slots` (as `on_the_same_nodes`
/// found), into its slots of `covers`, and cap the covers it holds alone; push its shared covers
/// to `shared` (for `SolidField::cap_shared_covers`).
///
/// # Safety
/// No other thread accesses these slots, or writes a cover's count, while this runs (a slot
/// is one entry's; each thread writes its own entries').
pub(super) unsafe fn write_in_place(
    covers: &Disjoint<Cover>,
    slots: &[(u32, u8)],
    new: &[(usize, f64)],
    shared: &mut Vec<u32>,
) {
    for (&(c, k), &(_, eps)) in slots.iter().zip(new) {
        // SAFETY: the caller's promise
        let count = unsafe {
            covers.write_field(c as usize, |cover| std::ptr::addr_of_mut!((*cover).eps[k as usize]), eps);
            covers.read_field(c as usize, |cover| std::ptr::addr_of!((*cover).count))
        };
        if count > 1 {
            shared.push(c);
        } else {
            // SAFETY: a cover of one entry is that entry's alone
            cap_fractions(unsafe { covers.get_mut(c as usize) });
        }
    }
}

/// Ask for the covers of `slots` (an entry's, before `write_in_place`): the lines of each
/// cover's first and last byte (a cover may straddle two).
pub(super) fn ask_for_covers(covers: &Disjoint<Cover>, slots: &[(u32, u8)]) {
    for &(c, _) in slots {
        ask_for_cover(covers.address(c as usize));
    }
}

/// Ask for the cover at address `first`: the lines of its first and last byte (a cover may
/// straddle two).
#[inline(always)]
fn ask_for_cover(first: usize) {
    prefetch(first as *const u8);
    prefetch((first + std::mem::size_of::<Cover>() - 1) as *const u8);
}

/// `assemble`'s second pass: the covers of the nodes several entries cover (node, cover), in
/// node order, and in `shared[j]` each of entry j's shared nodes with its cover and slot.
fn share_nodes(mapped: &[Vec<(usize, f64)>], shared: &mut [Vec<SharedNode>]) -> Vec<(usize, Cover)> {
    // every entry of each shared node: (node, entry, place in the entry's list)
    let mut sharing: Vec<(usize, u32, u32)> = Vec::new();
    for (j, found) in shared[..].iter().enumerate() {
        for f in found {
            let n = mapped[j][f.index as usize].0;
            sharing.push((n, j as u32, f.index));
            let holder = f.cover as usize;
            let i = mapped[holder].binary_search_by_key(&n, |&(m, _)| m).expect("the holder covers the node");
            sharing.push((n, holder as u32, i as u32));
        }
    }
    sharing.sort_unstable();
    sharing.dedup();
    shared[..].iter_mut().for_each(Vec::clear);
    let mut shared_covers: Vec<(usize, Cover)> = Vec::new();
    for (k, &(n, j, i)) in sharing.iter().enumerate() {
        if k == 0 || sharing[k - 1].0 != n {
            shared_covers.push((n, Cover::default()));
        }
        let g = shared_covers.len() - 1;
        let slot = add_to_cover(&mut shared_covers[g].1, j, mapped[j as usize][i as usize].1);
        shared[j as usize].push(SharedNode {
            index: i,
            cover: g as u32,
            slot: slot.map_or(SHARED_REJECTED, |k| k as u8),
        });
    }
    for (_, c) in &mut shared_covers {
        cap_fractions(c);
    }
    shared_covers
}

/// Add sphere `sphere` with fraction `eps` to `cover`: the slot it takes, or None where the
/// cover is full of larger fractions (then the smallest gives way to a larger one).
fn add_to_cover(cover: &mut Cover, sphere: u32, eps: f64) -> Option<usize> {
    if cover.count < MAX_COVER {
        let k = cover.count;
        cover.sphere[k] = sphere;
        cover.eps[k] = eps;
        cover.count += 1;
        return Some(k);
    }
    let (k, smallest) =
        (0..MAX_COVER).map(|k| (k, cover.eps[k])).fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
    (eps > smallest).then(|| {
        cover.sphere[k] = sphere;
        cover.eps[k] = eps;
        k
    })
}

/// Rescale the fractions of a cover whose spheres add up past 1.
fn cap_fractions(cover: &mut Cover) {
    let total: f64 = cover.eps[..cover.count].iter().sum();
    if total > 1.0 {
        for e in &mut cover.eps[..cover.count] {
            *e /= total;
        }
    }
}

/// How many shared covers ahead `cap_shared_covers` asks for, and how many one task takes.
const CAP_AHEAD: usize = 16;
const CAP_RUN: usize = 1024;

/// The covers of `covers` (indices below `n`, repeats allowed) once each, ascending.
fn once_each(covers: &[u32], n: usize) -> Vec<u32> {
    let mut seen = vec![0u64; n.div_ceil(64)];
    for &c in covers {
        seen[c as usize / 64] |= 1 << (c % 64);
    }
    let mut out = Vec::with_capacity(covers.len());
    for (w, &word) in seen.iter().enumerate() {
        let mut bits = word;
        while bits != 0 {
            out.push((w * 64) as u32 + bits.trailing_zeros());
            bits &= bits - 1;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    /// Covers named several times, in any order, across words of the bitmap: each once, ascending.
    #[test]
    fn once_each_gives_each_cover_once_in_order() {
        assert_eq!(super::once_each(&[70, 5, 3, 5, 64, 3, 0, 63, 70], 71), vec![0, 3, 5, 63, 64, 70]);
        assert!(super::once_each(&[], 10).is_empty());
    }
}
