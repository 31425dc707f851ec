//! Parts of a covered chunk's work that the row kernel can be told to leave out, so that
//! `sweep_time spheres` measures what each part costs within one process: sweeps without a part
//! and with it in turn, a few milliseconds apart, where separate runs of two builds move by more
//! than the parts cost with this host's drift. Only with the `leave-out` feature, and the
//! sweep's results are then wrong; without the feature nothing is ever left out and `left_out`
//! is a constant false that compiles away.

/// The parts, as bits of the set `leave_out` takes.
pub mod part {
    /// The loads on the spheres and the shared nodes' further spheres (`covered_nodes`; with a
    /// solid operator other than superposition, the covered nodes' whole collision).
    pub const LOAD_SUMS: u32 = 1;
    /// Each node's first-sphere weight, solid velocity and lever arm (`first_spheres`; the
    /// covered nodes' bits, covers and spheres are still found).
    pub const SET_UP: u32 = 2;
    /// The blocks' superposition term of the first sphere.
    pub const TERM: u32 = 4;
    /// The covers and spheres asked for a row ahead (`prefetch_solids`).
    pub const PREFETCH: u32 = 8;
    /// Every covered chunk swept as a fluid chunk (the rows still split their covers by chunk).
    pub const CHUNKS: u32 = 16;
}

#[cfg(feature = "leave-out")]
static LEFT_OUT: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);

/// Leave out the parts in `parts` (bits of `part`) from the next sweeps on, 0 for none.
#[cfg(feature = "leave-out")]
pub fn leave_out(parts: u32) {
    LEFT_OUT.store(parts, std::sync::atomic::Ordering::Relaxed);
}

/// Whether the sweep leaves out `part`.
#[inline(always)]
pub(super) fn left_out(part: u32) -> bool {
    #[cfg(feature = "leave-out")]
    return LEFT_OUT.load(std::sync::atomic::Ordering::Relaxed) & part != 0;
    #[cfg(not(feature = "leave-out"))]
    {
        let _ = part;
        false
    }
}
