//! Results beyond `f64`: the fuzz findings of NaN from valid input (`inf - inf` in the
//! kernels), each pinned against a closed form. A finite, mathematically defined value
//! that exceeds `f64::MAX` is `±inf` with the exact value's sign, on every kernel path
//! (docs/accuracy.md, "Overflow"); a differential quantity that would need such a
//! derivative is a typed error naming `u`.
//!
//! The closed forms: with control points `P_i = (-1)^i` on the knots of one Bezier span
//! `[0, h]`, `P(u) = sum_i C(p, i) (1 - s)^(p-i) (-s)^i = (1 - 2s)^p`, `s = u / h`, so
//! `P^(k)(u) = p! / (p - k)! (-2 / h)^k (1 - 2s)^(p-k)`.

use knotwork::force::{self, Kernel};
use knotwork::geometry::CurveGeometry;
use knotwork::nurbs::Nurbs;
use knotwork::{basis, BSpline, Bezier, ErrorKind, Extrapolate, KnotVector, Weights};

/// The kernel switch is global: the tests that force it, or compare bits, take turns.
static SWITCH: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn turn() -> std::sync::MutexGuard<'static, ()> {
    SWITCH.lock().unwrap_or_else(|e| e.into_inner())
}

/// Every kernel, with and without the AVX2 lanes.
fn kernels() -> impl Iterator<Item = (Kernel, bool)> {
    [
        Kernel::Auto,
        Kernel::Power,
        Kernel::Bernstein,
        Kernel::DeBoor,
    ]
    .into_iter()
    .flat_map(|k| [(k, false), (k, true)])
}

/// The `k`-th derivative of `(1 - 2u/h)^p` at `u`, in `f64` (each factor rounded; the
/// tests compare with a relative tolerance, or its overflow to `±inf` exactly).
fn closed_form(p: usize, h: f64, k: usize, u: f64) -> f64 {
    if k > p {
        return 0.0;
    }
    let falling: f64 = (0..k).map(|i| (p - i) as f64).product();
    let base = 1.0 - 2.0 * (u / h);
    // (-2/h)^k and base^(p-k) as exact-exponent products: overflow only at the end.
    let (mut m, mut e) = (falling, 0i32);
    for _ in 0..k {
        let (fm, fe) = frexp(-2.0 / h);
        m *= fm;
        e += fe;
        (m, e) = renorm(m, e);
    }
    for _ in 0..p - k {
        let (fm, fe) = frexp(base);
        m *= fm;
        e += fe;
        (m, e) = renorm(m, e);
    }
    ldexp(m, e)
}

fn frexp(x: f64) -> (f64, i32) {
    if x == 0.0 || !x.is_finite() {
        return (x, 0);
    }
    let e = x.abs().log2().floor() as i32;
    (x / 2f64.powi(e), e)
}

fn renorm(m: f64, e: i32) -> (f64, i32) {
    let (fm, fe) = frexp(m);
    (fm, e + fe)
}

fn ldexp(m: f64, e: i32) -> f64 {
    if m == 0.0 {
        return 0.0;
    }
    if e > 1100 {
        return f64::INFINITY.copysign(m);
    }
    if e < -1100 {
        return 0.0;
    }
    // Two halves: each factor is a normal power of two.
    m * 2f64.powi(e / 2) * 2f64.powi(e - e / 2)
}

fn alternating(p: usize, h: f64, dim: usize) -> BSpline {
    let mut t = vec![0.0; p + 1];
    t.extend(vec![h; p + 1]);
    let control = (0..=p)
        .flat_map(|i| vec![if i % 2 == 0 { 1.0 } else { -1.0 }; dim])
        .collect();
    BSpline::new(KnotVector::new(t).unwrap(), control, dim, p).unwrap()
}

/// `got` is `want`: the same infinity, or within `rel` of a finite value.
fn agrees(got: f64, want: f64, rel: f64) -> bool {
    if want.is_infinite() || want == 0.0 {
        got == want
    } else {
        ((got - want) / want).abs() <= rel
    }
}

/// The fuzz findings `bspline_eval 3046624703674207349` (degree 1, `u = 1e300`) and
/// `2480815651902054063`, `17668245557856811267` (degrees 4 and 6, `u = ±1e300`,
/// `1e154`): `(1 - a) d + a d'` with both terms beyond `f64` was `inf - inf`.
#[test]
fn fuzz_bspline_extrapolation_overflows_to_signed_inf_on_every_kernel() {
    let _turn = turn();
    for (kernel, portable) in kernels() {
        force::set(kernel, portable);
        for p in [1usize, 2, 3, 4, 6] {
            let c = alternating(p, 1.0, 2);
            for u in [1e154, -1e154, 1e300, -1e300, 2f64.powi(150), -1e100, 7.5] {
                let mut out = vec![0.0; (p + 2) * 2];
                c.derivatives_into(&[u], p + 1, &mut out, Extrapolate::Yes)
                    .unwrap();
                for k in 0..=p + 1 {
                    let want = closed_form(p, 1.0, k, u);
                    // The documented bound, relative to |x|^q: 3^q (4q + 8) u per level.
                    let rel = 3f64.powi(p as i32) * (4 * p + 8) as f64 * f64::EPSILON;
                    for c in 0..2 {
                        let got = out[k * 2 + c];
                        assert!(
                            agrees(got, want, rel),
                            "{kernel:?} {portable} p={p} u={u:e} k={k}: {got:e} vs {want:e}"
                        );
                    }
                }
            }
        }
        // The finding itself: P(u) = P0 + u (P1 - P0), beyond f64 with the sign of P1 - P0.
        let kv = KnotVector::new(vec![0.0, 0.0, 1.0, 1.0]).unwrap();
        let p0 = [
            -4.235565627699467e300,
            9.533536448902954e300,
            1.1835155261133164e300,
        ];
        let p1 = [
            6.788873483789864e300,
            -9.104021787218829e300,
            3.22907542847204e300,
        ];
        let c = BSpline::new(kv, [p0, p1].concat(), 3, 1).unwrap();
        let mut out = vec![0.0; 6];
        c.derivatives_into(&[1e300], 1, &mut out, Extrapolate::Yes)
            .unwrap();
        assert_eq!(
            &out[..3],
            &[f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY]
        );
        let slope: Vec<f64> = (0..3).map(|i| p1[i] - p0[i]).collect();
        assert_eq!(&out[3..], &slope[..]);
    }
    force::set(Kernel::Auto, false);
}

/// One parameter, one answer with overflowing points in the batch: every point of a
/// shuffled batch is the point alone, bit for bit.
#[test]
fn overflowing_points_do_not_depend_on_the_batch() {
    let _turn = turn();
    let c = alternating(5, 1.0, 3);
    let us = [0.25, 1e154, -3.0, 1e300, 0.5, -1e200, 1e60, 2.0];
    let mut batch = vec![0.0; 3 * us.len() * 3];
    c.derivatives_into(&us, 2, &mut batch, Extrapolate::Yes)
        .unwrap();
    for (i, &u) in us.iter().enumerate() {
        let mut one = vec![0.0; 9];
        c.derivatives_into(&[u], 2, &mut one, Extrapolate::Yes)
            .unwrap();
        for k in 0..3 {
            let b = &batch[(k * us.len() + i) * 3..][..3];
            assert_eq!(
                b.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                one[k * 3..][..3]
                    .iter()
                    .map(|x| x.to_bits())
                    .collect::<Vec<_>>()
            );
        }
    }
}

/// The fuzz findings `bezier_eval 10639990496072959016`, `12273137196224269751`,
/// `12668814615287910230` (`u = -1e300`, `1e300`, `1e154`) and coordinates near
/// `±f64::MAX` in the domain (`b - a` overflowed, `0 (b - a)` was NaN at `u = 0`).
#[test]
fn fuzz_bezier_overflow_is_signed_inf_and_in_the_domain_exact() {
    let _turn = turn();
    for portable in [false, true] {
        force::set(Kernel::Auto, portable);
        for n in 0..=8usize {
            let control: Vec<f64> = (0..=n)
                .map(|i| if i % 2 == 0 { 1.0 } else { -1.0 })
                .collect();
            let b = Bezier::new(control, 1).unwrap();
            let us = [1e154, -1e154, 1e300, -1e300, 1e30, 0.75];
            let mut out = vec![0.0; us.len()];
            b.evaluate_into(&us, &mut out, Extrapolate::Yes).unwrap();
            for (&u, &got) in us.iter().zip(&out) {
                let want = closed_form(n, 1.0, 0, u);
                let rel = 2.0 * n as f64 * f64::EPSILON * 3f64.powi(n as i32);
                assert!(agrees(got, want, rel), "n={n} u={u:e}: {got:e} vs {want:e}");
            }
        }
        let m = f64::MAX;
        let b = Bezier::new(vec![m, -m, -m, m], 2).unwrap();
        let mut out = vec![0.0; 8];
        b.evaluate_into(&[0.0, 0.25, 0.5, 1.0], &mut out, Extrapolate::No)
            .unwrap();
        assert_eq!(out, [m, -m, m / 2.0, -m / 2.0, 0.0, 0.0, -m, m]);
        // Its hodograph overflows f64 (x: -m - m): P(u) = (m (1 - 2u), -m (1 - 2u)),
        // so the first derivative is (-2m, 2m) = (-inf, inf), the second zero.
        let us = [0.0, 0.5, 1.0];
        let mut ders = vec![0.0; 3 * 3 * 2];
        b.derivatives_into(&us, 2, &mut ders, Extrapolate::No)
            .unwrap();
        let inf = f64::INFINITY;
        let x: Vec<f64> = ders.iter().step_by(2).copied().collect();
        assert_eq!(x, [m, 0.0, -m, -inf, -inf, -inf, 0.0, 0.0, 0.0]);
        let y: Vec<f64> = ders.iter().skip(1).step_by(2).copied().collect();
        assert_eq!(y, x.iter().map(|v| -v).collect::<Vec<_>>());
        // A cubic with (-1)^i m: m (1 - 2u)^3, whose derivatives are -6m (1 - 2u)^2,
        // 24m (1 - 2u) and -48m: infinite except where (1 - 2u) vanishes.
        let cubic = Bezier::new(vec![m, -m, m, -m], 1).unwrap();
        let mut ders = vec![0.0; 4 * 3];
        cubic
            .derivatives_into(&us, 3, &mut ders, Extrapolate::No)
            .unwrap();
        assert_eq!(
            ders,
            [m, 0.0, -m, -inf, 0.0, -inf, inf, 0.0, -inf, -inf, -inf, -inf]
        );
    }
    force::set(Kernel::Auto, false);
}

/// `Bezier::derivative` on coordinates near `±f64::MAX` (issue 10): the hodograph of
/// `(m, -m), (-m, m)` is `(-2m, 2m)`, beyond float64, so no finite curve is its
/// derivative; it was returned with `±inf` control points. Now a typed error names the
/// control points, the rule and the first value; a derivative that fits is built.
#[test]
fn bezier_derivative_beyond_float64_is_a_typed_error() {
    let m = f64::MAX;
    let b = Bezier::new(vec![m, -m, -m, m], 2).unwrap();
    let e = b.derivative(1).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::ControlPoint);
    assert_eq!(
        (e.argument(), e.rule(), e.to_string().contains("inf")),
        ("control_points", "representable", true)
    );
    // (m/2, -m/2) to (-m/2, m/2): the derivative (-m, m) fits exactly; the second is 0.
    let half = Bezier::new(vec![m / 2.0, -m / 2.0, -m / 2.0, m / 2.0], 2).unwrap();
    assert_eq!(half.derivative(1).unwrap().control_points(), &[-m, m]);
    assert_eq!(half.derivative(2).unwrap().control_points(), &[0.0, 0.0]);
    // A cubic m (1 - 2u)^3 in 1-D: 3 (p_1 - p_0) = -6m overflows at the first order.
    let cubic = Bezier::new(vec![m, -m, m, -m], 1).unwrap();
    assert!(cubic.derivative(3).is_err());
    assert_eq!(cubic.derivative(0).unwrap(), cubic);
}

/// The fuzz findings `basis_dense 10508010533916534070`, `13513055313211678445`:
/// A2.3 on knots `1e-200` apart (its coefficients `1 / h^k` overflow, then `inf - inf`).
/// On `[0, h]` the basis is Bernstein's: `N_{i,3}^(k)(0) = 3! / (3 - k)! / h^k
/// (-1)^(k - i) C(k, i)`.
#[test]
fn fuzz_basis_derivatives_on_knots_1e200_apart() {
    let _turn = turn();
    let h = 1e-200;
    let kv = KnotVector::new(vec![0.0, 0.0, 0.0, 0.0, h, h, h, h]).unwrap();
    let mut out = vec![0.0; 4 * 2 * 4];
    basis::dense_derivatives_into(&kv, 3, &[0.0, h], 3, &mut out).unwrap();
    let inf = f64::INFINITY;
    let at0 = [
        [1.0, 0.0, 0.0, 0.0],
        [-3.0 / h, 3.0 / h, 0.0, 0.0],
        [inf, -inf, inf, 0.0],
        [-inf, inf, -inf, inf],
    ];
    for (k, want) in at0.iter().enumerate() {
        for (i, &w) in want.iter().enumerate() {
            let got = out[(k * 2) * 4 + i];
            assert!(
                agrees(got, w, 4.0 * f64::EPSILON),
                "k={k} i={i}: {got:e} vs {w:e}"
            );
            // At u = h the functions mirror: N_i^(k)(h) = (-1)^k N_{3-i}^(k)(0).
            let mirror = out[(k * 2 + 1) * 4 + 3 - i];
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            assert!(
                agrees(mirror, sign * w, 4.0 * f64::EPSILON),
                "k={k} i={i} at h"
            );
        }
    }
    let (mut first, mut values) = (vec![0; 1], vec![0.0; 4 * 4]);
    basis::sparse_into(&kv, 3, &[0.0], 3, &mut first, &mut values).unwrap();
    assert_eq!(&values[8..12], &at0[2]);
}

/// Derivatives of a B-spline (and of the NURBS with equal weights: the same curve) on
/// knots `1e-200` apart: the derivative curves of order 2 and 3 do not fit `f64`
/// (their control points are about `1e400`), so the points come from the `Wide` path:
/// `±inf`, or `0` where `(1 - 2s)` vanishes. Once a `ControlPointError` about control
/// points nobody gave.
#[test]
fn derivatives_on_knots_1e200_apart_are_signed_inf() {
    let _turn = turn();
    let h = 1e-200;
    let c = alternating(3, h, 2);
    let w = Nurbs::from_bspline(&c, Weights::Given(vec![2.0; 4])).unwrap();
    let us = [0.0, 0.25 * h, 0.5 * h, h];
    for (kernel, portable) in kernels() {
        force::set(kernel, portable);
        let mut out = vec![0.0; 4 * us.len() * 2];
        c.derivatives_into(&us, 3, &mut out, Extrapolate::No)
            .unwrap();
        let mut rational = vec![0.0; 4 * us.len() * 2];
        w.derivatives_into(&us, 3, &mut rational, Extrapolate::No)
            .unwrap();
        for k in 0..=3 {
            for (j, &u) in us.iter().enumerate() {
                let want = closed_form(3, h, k, u);
                for c in 0..2 {
                    let at = (k * us.len() + j) * 2 + c;
                    let rel = 64.0 * f64::EPSILON;
                    assert!(
                        agrees(out[at], want, rel),
                        "{kernel:?} k={k} u={u:e}: {:e} vs {want:e}",
                        out[at]
                    );
                    assert!(
                        agrees(rational[at], want, rel),
                        "NURBS {kernel:?} k={k} u={u:e}"
                    );
                }
            }
        }
    }
    force::set(Kernel::Auto, false);
}

/// The fuzz findings `curvature 16521310154144816176`, `456821615189565814`: curvature
/// from infinite derivatives was `inf / inf`; it is a typed error naming `u`.
#[test]
fn fuzz_curvature_with_overflowing_derivatives_is_a_typed_error() {
    let _turn = turn();
    let c = alternating(3, 1e-200, 2);
    let e = c.curvature(&[0.3e-200]).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Parameter);
    assert_eq!((e.argument(), e.rule()), ("u", "finite_derivatives"));
    assert!(e.to_string().contains("3e-201"), "{e}");
    assert!(c.tangent(&[0.3e-200]).is_ok()); // the first derivative fits
}

/// The fuzz findings `intersect 11170721526750936422` and others: the line parameter
/// `d . (p - q) / |d|^2` with `|d|^2` beyond `f64` (a direction near `1e300` or
/// `5e-324`) was `inf / inf` or `0 / 0`.
#[test]
fn fuzz_line_parameter_with_huge_and_tiny_directions() {
    let _turn = turn();
    // The segment (0, 0) - (1, 1) crosses y = 0.5 at (0.5, 0.5): t = (0.5 - 0) / d_x.
    let seg = BSpline::new(
        KnotVector::new(vec![0.0, 0.0, 1.0, 1.0]).unwrap(),
        vec![0.0, 0.0, 1.0, 1.0],
        2,
        1,
    )
    .unwrap();
    for (dx, want) in [
        (1e300, 0.5 / 1e300),
        (-1e300, -0.5 / 1e300),
        (5e-324, f64::INFINITY),
        (1e-310, 0.5 / 1e-310),
    ] {
        let hits = seg.intersect_line(&[0.0, 0.5], &[dx, 0.0], 1e-12).unwrap();
        assert_eq!(hits.len(), 1, "{dx:e}");
        assert!(
            agrees(hits[0].t, want, 4.0 * f64::EPSILON),
            "{dx:e}: {}",
            hits[0].t
        );
    }
}

/// The fuzz finding `intersect 17030487221535443064`: two degree-0 (constant-piece)
/// curves with a tolerance wider than both: Newton's system is zero, its damping
/// `mu^2` underflows, and `0 / 0` made `u = v = NaN`. Every answer lies in the domains
/// and is the first curve's point there.
#[test]
fn fuzz_intersect_of_constant_pieces_with_a_huge_tol() {
    let _turn = turn();
    let a = BSpline::new(
        KnotVector::new(vec![0.0, 0.86, 1.6, 1.85, 2.46, 2.97, 3.9]).unwrap(),
        vec![
            -4.7, 0.27, 4.25, -0.76, 4.78, -1.65, 0.0, 5.68, 4.85, 10.0, 0.0, -3.96,
        ],
        2,
        0,
    )
    .unwrap();
    let b = BSpline::new(
        KnotVector::new(vec![0.0, 1.0]).unwrap(),
        vec![-6.7, -4.0],
        2,
        0,
    )
    .unwrap();
    for tol in [1e20, 1e300] {
        let hits = a.intersect(&b, tol).unwrap();
        assert!(!hits.is_empty(), "every point is within {tol:e}");
        for h in hits {
            assert!(
                (0.0..=3.9).contains(&h.u) && (0.0..=1.0).contains(&h.v),
                "{h:?}"
            );
            assert_eq!(h.point, a.point(h.u).unwrap());
        }
    }
}
