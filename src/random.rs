//! A xorshift stream: the reproducible random numbers of the tests and the benchmark workloads.

/// Marsaglia's xorshift64 (13, 7, 17): uniform numbers in [0, 1), the same stream for a seed
/// on every machine.
pub struct XorShift(u64);

impl XorShift {
    /// A stream from a non-zero seed.
    pub fn new(seed: u64) -> XorShift {
        assert!(seed != 0, "xorshift needs a non-zero seed");
        XorShift(seed)
    }

    pub fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}
