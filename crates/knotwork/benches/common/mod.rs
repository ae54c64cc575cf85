//! What the benches share: a deterministic generator (no `rand` dependency).

/// A linear congruential generator of values in `[0, 1)` (Knuth's MMIX constants).
pub struct Lcg(pub u64);

impl Lcg {
    /// The next value in `[0, 1)`.
    pub fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}
