//! A slice that threads write at disjoint indices: the one raw-pointer view the parallel passes
//! share (the sweep's output rows, the solid field's assembly). Every access is `unsafe`, with
//! the condition that no other thread touches the same index while it lasts.

/// Raw view of a mutable slice shared by the threads of one pass.
pub struct Disjoint<T> {
    ptr: *mut T,
    len: usize,
}

// SAFETY: the view hands out elements only through the unsafe accessors below, whose callers
// guarantee that no two threads touch one index at once.
unsafe impl<T: Send> Sync for Disjoint<T> {}
unsafe impl<T: Send> Send for Disjoint<T> {}

impl<T> Disjoint<T> {
    pub fn new(slice: &mut [T]) -> Disjoint<T> {
        Disjoint { ptr: slice.as_mut_ptr(), len: slice.len() }
    }

    /// Write element `i` (bounds checked in debug builds only: the sweep's hot path).
    ///
    /// # Safety
    /// `i < len`, and no other thread may access index `i` during the pass.
    #[inline(always)]
    pub unsafe fn write(&self, i: usize, value: T) {
        debug_assert!(i < self.len);
        self.ptr.add(i).write(value);
    }

    /// Write element `i`, bounds checked.
    ///
    /// # Safety
    /// No other thread may access index `i` during the pass.
    #[inline(always)]
    pub unsafe fn write_checked(&self, i: usize, value: T) {
        assert!(i < self.len);
        self.ptr.add(i).write(value);
    }

    /// # Safety
    /// No other thread may write index `i` while the reference lives.
    #[inline(always)]
    pub unsafe fn get(&self, i: usize) -> &T {
        assert!(i < self.len);
        &*self.ptr.add(i)
    }

    /// # Safety
    /// No other thread may access index `i` while the reference lives.
    #[inline(always)]
    #[allow(clippy::mut_from_ref)]
    pub unsafe fn get_mut(&self, i: usize) -> &mut T {
        assert!(i < self.len);
        &mut *self.ptr.add(i)
    }

    /// Write one field of element `i`, `field(element pointer)` giving the field's address
    /// (`std::ptr::addr_of_mut!((*element).name)`), bounds checked: threads may write
    /// different fields of one element at once.
    ///
    /// # Safety
    /// `field` returns a place inside the element, and no other thread may access that field
    /// during the pass.
    #[inline(always)]
    pub unsafe fn write_field<F>(&self, i: usize, field: impl FnOnce(*mut T) -> *mut F, value: F) {
        assert!(i < self.len);
        field(self.ptr.add(i)).write(value);
    }

    /// Read one field of element `i` (as `write_field`), bounds checked.
    ///
    /// # Safety
    /// `field` returns a place inside the element, and no other thread may write that field
    /// during the pass.
    #[inline(always)]
    pub unsafe fn read_field<F: Copy>(&self, i: usize, field: impl FnOnce(*const T) -> *const F) -> F {
        assert!(i < self.len);
        field(self.ptr.add(i)).read()
    }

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
