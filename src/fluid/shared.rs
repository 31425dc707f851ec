//! A slice that threads write at disjoint indices.

/// Raw view of a mutable slice, shared by the threads of one sweep. Each thread writes only the
/// indices of the nodes it owns, so no two threads touch the same element.
pub struct SharedMut<T> {
    ptr: *mut T,
    len: usize,
}

unsafe impl<T: Send> Sync for SharedMut<T> {}
unsafe impl<T: Send> Send for SharedMut<T> {}

impl<T> SharedMut<T> {
    pub fn new(slice: &mut [T]) -> SharedMut<T> {
        SharedMut { ptr: slice.as_mut_ptr(), len: slice.len() }
    }

    /// # Safety
    /// No other thread may access index `i` during the sweep.
    #[inline(always)]
    pub unsafe fn write(&self, i: usize, value: T) {
        debug_assert!(i < self.len);
        self.ptr.add(i).write(value);
    }
}

impl<T> SharedMut<T> {
    /// Address of element `i` (for alignment).
    #[inline(always)]
    pub fn address(&self, i: usize) -> usize {
        self.ptr.wrapping_add(i) as usize
    }

    /// `len` elements from `start` as a mutable slice.
    ///
    /// # Safety
    /// No other thread may access these indices while the slice lives.
    #[inline(always)]
    #[allow(clippy::mut_from_ref)]
    pub unsafe fn slice_mut(&self, start: usize, len: usize) -> &mut [T] {
        debug_assert!(start + len <= self.len);
        std::slice::from_raw_parts_mut(self.ptr.add(start), len)
    }
}
