//! B-spline evaluation kernels without Python: a cubic 3-D curve on 100 control points
//! and non-uniform knots, at 1e3 and 1e6 parameters in sorted and in random order,
//! points and derivatives, on one thread (and on two for the sorted 1e6 points).
//!
//! `cargo bench -p knotwork --bench eval`. The sample sizes are small on purpose
//! (the whole `cargo bench` runs in a few minutes on two cores); pass
//! `-- --sample-size 50 --measurement-time 5` for a careful run.

// criterion_group! defines an undocumented `pub fn`.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use knotwork::{BSpline, Extrapolate};

mod common;
use common::{curve, quick, Lcg};

/// `m` parameters of `c`'s domain: sorted, and the same values in random order.
fn params(c: &BSpline, m: usize) -> (Vec<f64>, Vec<f64>) {
    let (a, b) = c.domain();
    let mut rng = Lcg(11);
    let random: Vec<f64> = (0..m).map(|_| a + (b - a) * rng.next()).collect();
    let mut sorted = random.clone();
    sorted.sort_by(f64::total_cmp);
    (sorted, random)
}

fn eval(c: &mut Criterion) {
    let cu = curve(100, 3, 3);
    let mut g = c.benchmark_group("eval_cubic_3d");
    quick(&mut g);
    for m in [1_000usize, 1_000_000] {
        let (sorted, random) = params(&cu, m);
        let mut out = vec![0.0; m * 3];
        g.throughput(Throughput::Elements(m as u64));
        for (order, us) in [("sorted", &sorted), ("random", &random)] {
            knotwork::threads::set_num_threads(1);
            g.bench_with_input(
                BenchmarkId::new(format!("{order}/1thread"), m),
                us,
                |b, us| {
                    b.iter(|| {
                        cu.evaluate_into(black_box(us), &mut out, Extrapolate::No)
                            .unwrap()
                    })
                },
            );
        }
        if m >= knotwork::bspline::PARALLEL_MIN {
            knotwork::threads::set_num_threads(2);
            g.bench_with_input(BenchmarkId::new("sorted/2threads", m), &sorted, |b, us| {
                b.iter(|| {
                    cu.evaluate_into(black_box(us), &mut out, Extrapolate::No)
                        .unwrap()
                })
            });
        }
    }
    g.finish();
    knotwork::threads::set_num_threads(1);
}

fn derivatives(c: &mut Criterion) {
    let cu = curve(100, 3, 3);
    knotwork::threads::set_num_threads(1);
    let mut g = c.benchmark_group("derivatives_cubic_3d");
    quick(&mut g);
    let m = 1_000_000;
    let (sorted, random) = params(&cu, m);
    g.throughput(Throughput::Elements(m as u64));
    for nu in [1usize, 2] {
        let mut out = vec![0.0; (nu + 1) * m * 3];
        for (name, us) in [("sorted", &sorted), ("random", &random)] {
            g.bench_with_input(
                BenchmarkId::new(format!("nu{nu}/{name}"), m),
                us,
                |b, us| {
                    b.iter(|| {
                        cu.derivatives_into(black_box(us), nu, &mut out, Extrapolate::No)
                            .unwrap()
                    })
                },
            );
        }
    }
    g.finish();
}

criterion_group!(benches, eval, derivatives);
criterion_main!(benches);
