//! Every evaluation path held to the naive reference (`naive/mod.rs`: the literal
//! Cox-de Boor recursion, sharing no code with the kernels), and to itself: one
//! parameter, one answer, whatever batch it is in.

#[allow(dead_code)]
mod naive;

use knotwork::{BSpline, KnotVector};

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
                    c.derivatives_into(&us, 1, &mut out, false).unwrap();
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
