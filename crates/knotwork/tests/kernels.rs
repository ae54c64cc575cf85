//! Every evaluation path held to the naive reference (`naive/mod.rs`: the literal
//! Cox-de Boor recursion, sharing no code with the kernels), and to itself: one
//! parameter, one answer, whatever batch it is in.

#[allow(dead_code)]
mod naive;

use knotwork::{BSpline, Extrapolate, KnotVector};

/// A deterministic pseudo-random sequence in [0, 1).
fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

/// Uniform knots `k / spans` on `[0, 1]`, clamped, with `corner` repeated `degree` times
/// (a C0 corner there).
fn corner_knots(spans: usize, degree: usize, corner: usize) -> Vec<f64> {
    let mut t = vec![0.0; degree + 1];
    for k in 1..spans {
        let reps = if k == corner { degree } else { 1 };
        t.extend(std::iter::repeat_n(k as f64 / spans as f64, reps));
    }
    t.extend(std::iter::repeat_n(1.0, degree + 1));
    t
}

/// Regression (issue 10, "a wrong span one ulp below a knot"): the bucket lookup of the
/// batch kernels started one span late where `(u - start) * scale` rounded up, and only
/// searched forward, so one ulp below a C0 corner a batch returned the right-hand first
/// derivative (a scalar the left-hand one). Seen on 4 of the 33 corners of uniform
/// knots with 3, 6, 7, 10 and 12 spans (5/6 of k/6 among them), for degree 3 in unsorted
/// batches and above degree 3 in sorted ones too.
#[test]
fn first_derivative_one_ulp_below_a_c0_corner() {
    let mut seed = 1;
    for degree in 3..=5 {
        for spans in [3usize, 6, 7, 10, 12] {
            for corner in 1..spans {
                let t = corner_knots(spans, degree, corner);
                let n = t.len() - degree - 1;
                let control: Vec<f64> = (0..n * 2).map(|_| 4.0 * lcg(&mut seed) - 2.0).collect();
                let c = BSpline::new(
                    KnotVector::new(t.clone()).unwrap(),
                    control.clone(),
                    2,
                    degree,
                )
                .unwrap();
                let u = (corner as f64 / spans as f64).next_down();
                let (want, scale) = naive::curve_derivative(&t, degree, &control, 2, 1, u);
                // The parameter alone, in a large sorted batch and in a large unsorted one.
                let sorted: Vec<f64> = (0..=400).map(|i| i as f64 / 400.0).chain([u]).collect();
                let mut sorted = sorted;
                sorted.sort_by(f64::total_cmp);
                let at = sorted.iter().position(|&x| x == u).unwrap();
                let unsorted: Vec<f64> = (0..400).map(|_| lcg(&mut seed)).chain([u]).collect();
                for (us, i) in [(vec![u], 0), (sorted, at), (unsorted, 400)] {
                    let mut out = vec![0.0; 2 * us.len() * 2];
                    c.derivatives_into(&us, 1, &mut out, Extrapolate::No)
                        .unwrap();
                    let got = &out[(us.len() + i) * 2..][..2];
                    for k in 0..2 {
                        let tol = 1e-12 * (1.0 + scale[k]);
                        assert!(
                            (got[k] - want[k]).abs() <= tol,
                            "degree {degree}, {spans} spans, corner {corner}/{spans}, batch of {}: \
                             got {got:?}, want {want:?}",
                            us.len()
                        );
                    }
                }
            }
        }
    }
}

/// Generated knots: clamped uniform `k / 6`, unclamped `k / 10`, and a knot of each
/// multiplicity up to `degree + 1` (a jump at the top).
fn knot_vectors(p: usize) -> Vec<Vec<f64>> {
    let mut out = Vec::new();
    let mut clamped = vec![0.0; p + 1];
    clamped.extend((1..4).map(|k| k as f64 / 6.0));
    clamped.extend(std::iter::repeat_n(4.0 / 6.0, p + 1));
    out.push(clamped);
    out.push((0..2 * p + 5).map(|k| k as f64 / 10.0).collect());
    for m in 2..=p + 1 {
        let mut t = vec![0.0; p + 1];
        t.push(1.0 / 6.0);
        t.extend(std::iter::repeat_n(2.0 / 6.0, m));
        t.push(3.0 / 6.0);
        t.extend(std::iter::repeat_n(4.0 / 6.0, p + 1));
        out.push(t);
    }
    out
}

/// Every kernel, forced in turn with and without the AVX2 lanes, against the literal
/// Cox-de Boor sum (in the domain: the naive recursion has no extrapolation) within
/// the documented bound `(4p + 8) u 3^p max |P|`, and one parameter, one answer: a
/// batch (sorted and shuffled, above the threads' threshold, one thread and four)
/// against each parameter alone, bit for bit. The switch is global, so this one test
/// runs every configuration in turn.
#[test]
fn every_forced_kernel_against_the_naive_sum_and_itself() {
    use knotwork::force::{self, Kernel};
    let mut seed = 9;
    let configs = [
        (Kernel::Auto, false),
        (Kernel::Auto, true),
        (Kernel::Power, false),
        (Kernel::Power, true),
        (Kernel::Bernstein, false),
        (Kernel::DeBoor, false),
    ];
    // (The naive recursion costs 2^p calls per function: degrees up to 8 here; higher
    // ones are held to exact rationals in tests/test_kernels.py.)
    for p in [0usize, 1, 2, 3, 4, 5, 8] {
        for t in knot_vectors(p)
            .into_iter()
            .take(if p > 3 { 3 } else { usize::MAX })
        {
            let n = t.len() - p - 1;
            let control: Vec<f64> = (0..n * 2).map(|_| 4.0 * lcg(&mut seed) - 2.0).collect();
            let c =
                BSpline::new(KnotVector::new(t.clone()).unwrap(), control.clone(), 2, p).unwrap();
            let (a, b) = c.domain();
            let mut us: Vec<f64> = Vec::new();
            for &x in &t[p..=n] {
                us.extend([x, x.next_down(), x.next_up()]);
            }
            us.retain(|&u| a <= u && u <= b);
            us.extend((0..=50).map(|i| (a + (b - a) * i as f64 / 50.0).min(b)));
            let tol = (4.0 * p as f64 + 8.0) * 0.5 * f64::EPSILON * 3f64.powi(p as i32) * 2.0;
            // Above the threads' threshold for a few curves only (debug builds are slow).
            let size = if (p == 3 || p == 5) && t[0] == t[p] && t.len() == 2 * p + 5 {
                knotwork::bspline::PARALLEL_MIN + 100
            } else {
                500
            };
            let mut big: Vec<f64> = (0..size)
                .map(|_| (a + (b - a) * lcg(&mut seed)).min(b))
                .collect();
            big.extend(&us);
            for (kernel, portable) in configs {
                force::set(kernel, portable);
                let mut got = vec![0.0; us.len() * 2];
                c.evaluate_into(&us, &mut got, Extrapolate::No).unwrap();
                for (i, &u) in us.iter().enumerate() {
                    let want = naive::curve_point(&t, p, &control, 2, u);
                    for k in 0..2 {
                        let err = (got[i * 2 + k] - want[k]).abs();
                        assert!(
                            err <= tol,
                            "{kernel:?} portable={portable} p={p} t={t:?} u={u:e}: {} vs {} ({err:e})",
                            got[i * 2 + k],
                            want[k]
                        );
                    }
                }
                let mut one = vec![0.0; big.len() * 2];
                let mut four = vec![0.0; big.len() * 2];
                knotwork::threads::set_num_threads(1);
                c.evaluate_into(&big, &mut one, Extrapolate::No).unwrap();
                knotwork::threads::set_num_threads(4);
                c.evaluate_into(&big, &mut four, Extrapolate::No).unwrap();
                knotwork::threads::set_num_threads(0);
                assert_eq!(one, four, "{kernel:?} p={p}: threads");
                for (i, &u) in big.iter().enumerate().step_by(97) {
                    let alone = c.point(u).unwrap();
                    assert_eq!(alone, &one[i * 2..i * 2 + 2], "{kernel:?} p={p} u={u:e}");
                }
                let tail = &one[(big.len() - us.len()) * 2..];
                assert_eq!(tail, &got[..], "{kernel:?} p={p}: batch vs small batch");
            }
            force::set(Kernel::Auto, false);
        }
    }
}
