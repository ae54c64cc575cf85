//! Basis-matrix kernels without Python: the dense `(m, n_basis)` matrix (20 cubic basis
//! functions) and the sparse one (first index + `degree + 1` values, 100 functions), at
//! 1e3 and 1e6 parameters of a non-uniform knot vector, on one thread.
//!
//! `cargo bench -p knotwork --bench basis` (quick sample sizes; see `eval.rs`).

// criterion_group! defines an undocumented `pub fn`.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use knotwork::basis;

mod common;
use common::{quick, Lcg};

/// `m` sorted parameters of the domain `[a, b]`.
fn params(a: f64, b: f64, m: usize) -> Vec<f64> {
    let mut rng = Lcg(11);
    let mut u: Vec<f64> = (0..m).map(|_| a + (b - a) * rng.next()).collect();
    u.sort_by(f64::total_cmp);
    u
}

fn dense(c: &mut Criterion) {
    knotwork::threads::set_num_threads(1);
    let (p, n) = (3, 20);
    let kv = common::knots(n, p, &mut Lcg(7));
    let (a, b) = kv.domain(p).unwrap();
    let mut g = c.benchmark_group("basis_dense_cubic_20");
    quick(&mut g);
    for m in [1_000usize, 1_000_000] {
        let us = params(a, b, m);
        let mut out = vec![0.0; m * n];
        g.throughput(Throughput::Elements(m as u64));
        g.bench_with_input(BenchmarkId::from_parameter(m), &us, |bch, us| {
            bch.iter(|| basis::dense_into(&kv, p, black_box(us), &mut out).unwrap())
        });
    }
    g.finish();
}

fn sparse(c: &mut Criterion) {
    knotwork::threads::set_num_threads(1);
    let (p, n) = (3, 100);
    let kv = common::knots(n, p, &mut Lcg(7));
    let (a, b) = kv.domain(p).unwrap();
    let mut g = c.benchmark_group("basis_sparse_cubic_100");
    quick(&mut g);
    for m in [1_000usize, 1_000_000] {
        let us = params(a, b, m);
        let mut first = vec![0usize; m];
        let mut values = vec![0.0; m * (p + 1)];
        g.throughput(Throughput::Elements(m as u64));
        g.bench_with_input(BenchmarkId::from_parameter(m), &us, |bch, us| {
            bch.iter(|| {
                basis::sparse_into(&kv, p, black_box(us), 0, &mut first, &mut values).unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, dense, sparse);
criterion_main!(benches);
