//! What the benches share: a deterministic generator (no `rand` dependency), the
//! non-uniform knots and curves they run on, and the quick criterion settings.

// Each bench compiles this module on its own and uses a part of it.
#![allow(dead_code)]

use std::time::Duration;

use knotwork::{BSpline, KnotVector};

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

/// Clamped knots for `n` basis functions of `degree` whose interior knots are spaced
/// 0.5..1.5 apart (non-uniform, as a fitted curve's are), drawn from `rng`.
pub fn knots(n: usize, degree: usize, rng: &mut Lcg) -> KnotVector {
    let mut t = vec![0.0; degree + 1];
    let mut x = 0.0;
    for _ in 0..n - degree {
        x += 0.5 + rng.next();
        t.push(x);
    }
    let last = *t.last().unwrap();
    t.extend(std::iter::repeat_n(last, degree));
    KnotVector::new(t).unwrap()
}

/// A clamped curve of `degree` on `n` control points in `dim` dimensions, on [`knots`]
/// and with coordinates in `[-1, 1)`.
pub fn curve(n: usize, dim: usize, degree: usize) -> BSpline {
    let mut rng = Lcg(7);
    let kv = knots(n, degree, &mut rng);
    let control = (0..n * dim).map(|_| rng.next() * 2.0 - 1.0).collect();
    BSpline::new(kv, control, dim, degree).unwrap()
}

/// Quick settings: 10 samples, 0.3 s warm-up, 1 s of measurement per benchmark.
pub fn quick<M: criterion::measurement::Measurement>(g: &mut criterion::BenchmarkGroup<'_, M>) {
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1));
}
