//! Times evaluation of 2-D Bezier curves of degree 3 and 10 at 1e6 sorted and random
//! parameters, into a reused buffer. `cargo run --release -p knotwork --example
//! quick_bezier` (a quick look without Python; `benches/bezier.rs` is the careful one).

use knotwork::{Bezier, Extrapolate};
use std::time::Instant;

fn main() {
    let m: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let sorted: Vec<f64> = (0..m).map(|i| i as f64 / (m - 1) as f64).collect();
    let mut random = sorted.clone();
    let mut seed = 1u64;
    for i in (1..m).rev() {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
        random.swap(i, (seed >> 33) as usize % (i + 1));
    }
    knotwork::threads::set_num_threads(1);
    for degree in [3usize, 10] {
        let control: Vec<f64> = (0..(degree + 1) * 2)
            .map(|i| ((i * 7919) % 101) as f64 / 50.0)
            .collect();
        let b = Bezier::new(control, 2).expect("valid curve");
        let mut out = vec![0.0; m * 2];
        for (name, u) in [("sorted", &sorted), ("random", &random)] {
            let mut best = f64::MAX;
            for _ in 0..9 {
                let t0 = Instant::now();
                b.evaluate_into(u, &mut out, Extrapolate::No)
                    .expect("in [0, 1]");
                best = best.min(t0.elapsed().as_secs_f64());
            }
            println!("degree {degree} {name}: {:.2} ns/pt", best * 1e9 / m as f64);
        }
    }
}
