//! Bezier evaluation (the scaled Bernstein form, four parameters in step) without Python:
//! 2-D curves of degree 3 and 10 at 1e3 and 1e6 parameters of `[0, 1]`, on one thread.
//!
//! `cargo bench -p knotwork --bench bezier` (quick sample sizes; see `eval.rs`).

// criterion_group! defines an undocumented `pub fn`.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use knotwork::{Bezier, Extrapolate};

mod common;
use common::{quick, Lcg};

fn bezier(c: &mut Criterion) {
    knotwork::threads::set_num_threads(1);
    let mut rng = Lcg(5);
    let mut g = c.benchmark_group("bezier_2d");
    quick(&mut g);
    for degree in [3usize, 10] {
        let control = (0..(degree + 1) * 2).map(|_| rng.next()).collect();
        let curve = Bezier::new(control, 2).unwrap();
        for m in [1_000usize, 1_000_000] {
            let us: Vec<f64> = (0..m).map(|i| i as f64 / (m - 1) as f64).collect();
            let mut out = vec![0.0; m * 2];
            g.throughput(Throughput::Elements(m as u64));
            g.bench_with_input(
                BenchmarkId::new(format!("degree{degree}"), m),
                &us,
                |b, us| {
                    b.iter(|| {
                        curve
                            .evaluate_into(black_box(us), &mut out, Extrapolate::No)
                            .unwrap()
                    })
                },
            );
        }
    }
    g.finish();
}

criterion_group!(benches, bezier);
criterion_main!(benches);
