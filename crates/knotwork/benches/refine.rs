//! Knot refinement without Python: 1,000 knots inserted in one pass (The NURBS Book,
//! A5.4) into a cubic 3-D curve on 100 control points, against the same knots inserted
//! one at a time (A5.1), the way a per-knot API (tinyspline, scipy's `insert`) does it.
//!
//! `cargo bench -p knotwork --bench refine` (quick sample sizes; see `eval.rs`).

// criterion_group! defines an undocumented `pub fn`.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use knotwork::BSpline;

mod common;
use common::{curve, quick};

/// `r` new knots, sorted, spread evenly over the domain (none on an existing knot).
fn new_knots(c: &BSpline, r: usize) -> Vec<f64> {
    let (a, b) = c.domain();
    (0..r)
        .map(|i| a + (b - a) * (i as f64 + 0.5 + 1e-3) / r as f64)
        .collect()
}

fn refine(c: &mut Criterion) {
    let cu = curve(100, 3, 3);
    let x = new_knots(&cu, 1_000);
    let mut g = c.benchmark_group("refine_cubic_3d_1000_knots");
    quick(&mut g);
    g.throughput(Throughput::Elements(x.len() as u64));
    g.bench_function("refine (A5.4)", |b| {
        b.iter(|| cu.refine(black_box(&x)).unwrap())
    });
    g.bench_function("insert_knot loop (A5.1)", |b| {
        b.iter(|| {
            let mut c = cu.clone();
            for &u in black_box(&x) {
                c = c.insert_knot(u, 1).unwrap();
            }
            c
        })
    });
    g.finish();
}

criterion_group!(benches, refine);
criterion_main!(benches);
