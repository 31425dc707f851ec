//! Hints to the memory system: software prefetches and the fence after streaming stores. Both
//! change no value the program reads, only when lines arrive or leave.

/// Ask for the cache line holding `p` (any address: a prefetch never faults).
#[inline(always)]
pub fn prefetch<T>(p: *const T) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: a prefetch has no preconditions and reads nothing into the program.
    unsafe {
        std::arch::x86_64::_mm_prefetch(p as *const i8, std::arch::x86_64::_MM_HINT_T0)
    };
    #[cfg(not(target_arch = "x86_64"))]
    let _ = p;
}

/// Ask for every cache line of `items`.
#[inline(always)]
pub fn prefetch_all<T>(items: &[T]) {
    prefetch_bytes(items.as_ptr() as *const u8, std::mem::size_of_val(items));
}

/// Ask for every cache line of the `bytes` bytes from `first` (an address only: nothing is read
/// through it, so it may be one a slice had).
#[inline(always)]
pub fn prefetch_bytes(first: *const u8, bytes: usize) {
    if bytes == 0 {
        return;
    }
    // the line of every 64th byte, and of the last (the bytes need not start a line)
    for offset in (0..bytes).step_by(64) {
        prefetch(first.wrapping_add(offset));
    }
    prefetch(first.wrapping_add(bytes - 1));
}

/// Order this thread's streaming (non-temporal) stores before anything it does next.
#[inline(always)]
pub fn fence() {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: sfence has no preconditions.
    unsafe {
        std::arch::x86_64::_mm_sfence()
    };
}
