//! Times evaluation of a cubic 3-D B-spline at 1e6 sorted and random parameters.
//! `cargo run --release -p knotwork --example quick_eval` (the criterion benches in
//! `benches/` are the careful measurement; this is a quick look without Python).

use knotwork::{BSpline, Extrapolate, KnotDomain};
use std::time::Instant;

fn main() {
    let n = 50;
    let pts: Vec<f64> = (0..n * 3)
        .map(|i| ((i * 7919) % 101) as f64 / 50.0)
        .collect();
    let c = BSpline::clamped(pts, 3, 3, KnotDomain::Standard).expect("valid curve");
    let (a, b) = c.domain();
    let m: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let runs: usize = std::env::args()
        .nth(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(7);
    let us: Vec<f64> = (0..m)
        .map(|i| a + (b - a) * i as f64 / (m - 1) as f64)
        .collect();
    let mut random = us.clone();
    let mut seed = 1u64;
    for i in (1..m).rev() {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
        random.swap(i, (seed >> 33) as usize % (i + 1));
    }
    let mut out = vec![0.0; m * 3];
    for (name, u) in [("sorted", &us), ("random", &random)] {
        for threads in [1, 0] {
            knotwork::threads::set_num_threads(threads);
            let mut best = f64::MAX;
            for _ in 0..runs {
                let t0 = Instant::now();
                c.evaluate_into(u, &mut out, Extrapolate::No)
                    .expect("in domain");
                best = best.min(t0.elapsed().as_secs_f64());
            }
            println!(
                "{name} threads={} {:.2} ns/pt",
                knotwork::threads::num_threads(),
                best * 1e9 / m as f64
            );
        }
    }
}
