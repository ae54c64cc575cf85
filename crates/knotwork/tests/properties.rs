//! Property tests from the theory (the notes' B-spline and Bezier properties, The NURBS
//! Book ch. 2 - 3), each against the naive reference in `naive/` or against an identity.
//!
//! Knot vectors are drawn as sorted random values: an offset plus cumulative random gaps
//! in `[0.05, 2]`, each distinct value repeated 1 ..= degree + 1 times (often once), and
//! for curves with a non-empty domain `[t_p, t_n]`. Parameters are drawn on the knots
//! and between them, and always include both ends of the range.
//!
//! Tolerances. `REL = 1e-12` is applied to a rounding *scale*: for values and
//! derivatives of the basis and of curves, the naive recursion with every term replaced
//! by its absolute value (`naive::basis_derivative_scale`), which bounds the rounding
//! error of any evaluation that forms the same products (the naive one, A2.2, A2.3,
//! A2.4); for Bezier curves, `max |P_i|`, which bounds every level of de Casteljau's
//! convex combinations. Looser ones (finite differences, parameters that are rounded
//! before evaluation) are derived where they are used.

#[allow(dead_code)]
mod naive;

use knotwork::{basis, BSpline, Bezier, Extrapolate, KnotDomain, KnotVector};
use proptest::collection::vec;
use proptest::prelude::*;

const EPS: f64 = f64::EPSILON;
/// Relative tolerance on a rounding scale (see the module comment).
const REL: f64 = 1e-12;

// ---------------------------------------------------------------------------------
// Generators.
// ---------------------------------------------------------------------------------

/// A knot vector for degree `p` with `n_basis` basis functions (`n_basis + p + 1` knots):
/// distinct values `offset + cumulative gaps`, the `g`-th repeated `1 + mults[g] % (p+1)`
/// times when `mults[g] >= 32`, else once (multiplicity at most `p + 1`, at least two
/// distinct values since `n_basis >= 1`). With `need_domain`, the group that would cover
/// both `t_p` and `t_n` is cut short so that the domain `[t_p, t_n]` is not empty.
fn build_knots(
    p: usize,
    n_basis: usize,
    gaps: &[f64],
    mults: &[usize],
    offset: f64,
    need_domain: bool,
) -> Vec<f64> {
    let len = n_basis + p + 1;
    let mut t = Vec::with_capacity(len);
    let mut value = offset;
    let mut g = 0;
    while t.len() < len {
        let seed = mults[g % mults.len()];
        let mut m = if seed >= 32 { 1 + seed % (p + 1) } else { 1 };
        m = m.min(len - t.len());
        let start = t.len();
        if need_domain && start <= p && start + m > n_basis {
            m = n_basis - start; // >= 1: start <= p < n_basis
        }
        t.extend(std::iter::repeat_n(value, m));
        value += gaps[g % gaps.len()];
        g += 1;
    }
    t
}

/// Clamped knots: `t_0 = .. = t_p` and `t_n = .. = t_m`, random interior knots.
fn build_clamped(p: usize, n: usize, gaps: &[f64], mults: &[usize], offset: f64) -> Vec<f64> {
    let interior = n - p - 1;
    let mut t = vec![offset; p + 1];
    let mut value = offset;
    let mut g = 0;
    while t.len() < p + 1 + interior {
        value += gaps[g % gaps.len()];
        let seed = mults[g % mults.len()];
        let m = if seed >= 32 { 1 + seed % (p + 1) } else { 1 };
        let m = m.min(p + 1 + interior - t.len());
        t.extend(std::iter::repeat_n(value, m));
        g += 1;
    }
    value += gaps[g % gaps.len()];
    t.extend(std::iter::repeat_n(value, p + 1));
    t
}

/// `(degree, knots)` with `n_basis >= 1`: for the basis over the whole knot range.
fn basis_knots(max_p: usize) -> impl Strategy<Value = (usize, Vec<f64>)> {
    (
        0..=max_p,
        1usize..=9,
        vec(0.05f64..2.0, 16),
        vec(0usize..64, 24),
        -5.0f64..5.0,
    )
        .prop_map(|(p, n, gaps, mults, offset)| {
            (p, build_knots(p, n, &gaps, &mults, offset, false))
        })
}

/// A curve: degree, knots with a non-empty domain, dimension, control points.
#[derive(Debug, Clone)]
struct Curve {
    p: usize,
    t: Vec<f64>,
    dim: usize,
    control: Vec<f64>,
}

impl Curve {
    fn n(&self) -> usize {
        self.t.len() - self.p - 1
    }
    fn domain(&self) -> (f64, f64) {
        (self.t[self.p], self.t[self.n()])
    }
    fn bspline(&self) -> BSpline {
        let kv = KnotVector::new(self.t.clone()).unwrap();
        BSpline::new(kv, self.control.clone(), self.dim, self.p).unwrap()
    }
    /// `M_k = max |Q^{(k)}_i|` over the control points of the `k`-th derivative curve:
    /// the curve's `k`-th derivative lies in their convex hull, so this bounds it.
    fn derivative_bound(&self, k: usize) -> f64 {
        let (_, _, q) =
            naive::derivative_control_points(&self.t, self.p, &self.control, self.dim, k);
        max_abs(&q)
    }
    /// The rounding scale of the per-span power form that `evaluate_into` and
    /// `derivatives_into` may use for batches: `max |P|` over the span's `p + 1` points
    /// times `prod_{r<k} 2 (p - r) / h` with `h` the span's length (every knot difference
    /// in A2.3 straddles the span, so is at least `h`). Its coefficients `P^{(j)}(mid) h^j
    /// / j!` carry `~eps` of this and Horner at `|s| <= 1/2` loses at most `2^(p-k)` more:
    /// a few hundred `eps` at degree 5, inside `REL`.
    fn span_scale(&self, k: usize, u: f64) -> f64 {
        let (_, b) = self.domain();
        let s = naive::span(&self.t, u, b).unwrap();
        let h = self.t[s + 1] - self.t[s];
        let pts = &self.control[(s - self.p) * self.dim..(s + 1) * self.dim];
        (0..k)
            .map(|r| 2.0 * (self.p - r) as f64 / h)
            .product::<f64>()
            * max_abs(pts)
    }
    /// Parameters on and between knots, enough of them (`4` per span and more) that a
    /// batch may take the per-span power form, in no particular order.
    fn batch(&self, picks: &[(bool, usize, f64)]) -> Vec<f64> {
        let (a, b) = self.domain();
        let mut us = params(&self.t, a, b, picks);
        let count = 4 * (self.n() - self.p) + 8;
        us.extend(
            (0..count)
                .map(|j| (a + (b - a) * ((j * 7) % count) as f64 / (count - 1) as f64).min(b)),
        );
        us
    }
    /// The naive `k`-th derivative at `u` and its rounding scale (max over coordinates).
    fn naive(&self, k: usize, u: f64) -> (Vec<f64>, f64) {
        let (v, s) = naive::curve_derivative(&self.t, self.p, &self.control, self.dim, k, u);
        (v, max_abs(&s))
    }
}

fn curves(degrees: std::ops::RangeInclusive<usize>, clamped: bool) -> impl Strategy<Value = Curve> {
    (
        degrees,
        0usize..8,
        vec(0.05f64..2.0, 16),
        vec(0usize..64, 24),
        -5.0f64..5.0,
        1usize..=3,
    )
        .prop_flat_map(move |(p, extra, gaps, mults, offset, dim)| {
            let n = p + 1 + extra;
            let t = if clamped {
                build_clamped(p, n, &gaps, &mults, offset)
            } else {
                build_knots(p, n, &gaps, &mults, offset, true)
            };
            (Just(p), Just(t), Just(dim), vec(-10.0f64..10.0, n * dim))
        })
        .prop_map(|(p, t, dim, control)| Curve { p, t, dim, control })
}

/// Raw parameter picks: `(on a knot?, which knot, fraction of the range)`.
fn picks() -> impl Strategy<Value = Vec<(bool, usize, f64)>> {
    vec((any::<bool>(), any::<usize>(), 0.0f64..1.0), 10)
}

/// Parameters in `[lo, hi]`: both ends, knots inside, and points between.
fn params(t: &[f64], lo: f64, hi: f64, picks: &[(bool, usize, f64)]) -> Vec<f64> {
    let inside: Vec<f64> = t.iter().copied().filter(|&x| lo <= x && x <= hi).collect();
    let mut us = vec![lo, hi];
    for &(on_knot, idx, frac) in picks {
        us.push(if on_knot && !inside.is_empty() {
            inside[idx % inside.len()]
        } else {
            (lo + frac * (hi - lo)).min(hi)
        });
    }
    us
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

fn close(got: &[f64], want: &[f64], tol: f64) -> bool {
    got.len() == want.len() && got.iter().zip(want).all(|(g, w)| (g - w).abs() <= tol)
}

// ---------------------------------------------------------------------------------
// Basis functions against the naive Cox-de Boor recursion.
// ---------------------------------------------------------------------------------

proptest! {
    /// `basis::dense_derivatives_into` (A2.3 on padded knots) equals the naive recursion
    /// and eq. (2.10) for every function and every order up to `p + 1` (zero above the
    /// degree), anywhere in the knot range `[t_0, t_m]`, on and between knots; the
    /// domain's end `t_n` belongs to the domain's last span (`naive::basis_end`).
    #[test]
    fn dense_derivatives_match_naive((p, t) in basis_knots(8), picks in picks()) {
        let kv = KnotVector::new(t.clone()).unwrap();
        let n = t.len() - p - 1;
        let us = params(&t, t[0], t[t.len() - 1], &picks);
        let order = p + 1;
        let mut out = vec![0.0; (order + 1) * us.len() * n];
        basis::dense_derivatives_into(&kv, p, &us, order, &mut out).unwrap();
        for k in 0..=order {
            for (r, &u) in us.iter().enumerate() {
                for i in 0..n {
                    let got = out[(k * us.len() + r) * n + i];
                    let end = naive::basis_end(&t, p, u);
                    let want = naive::basis_derivative(&t, i, p, k, u, end);
                    let scale = naive::basis_derivative_scale(&t, i, p, k, u, end);
                    prop_assert!(
                        (got - want).abs() <= REL * scale,
                        "N^({k})_{i},{p}({u}) = {got}, naive {want}, knots {t:?}"
                    );
                }
            }
        }
    }

    /// `basis::sparse_into` on the domain `[t_p, t_n]`: the first index is the naive
    /// span minus `p`, the `p + 1` values and derivatives match the naive ones, and
    /// every function outside them is zero.
    #[test]
    fn sparse_matches_naive(c in curves(0..=8, false), picks in picks()) {
        let kv = KnotVector::new(c.t.clone()).unwrap();
        let (p, n, (a, b)) = (c.p, c.n(), c.domain());
        let us = params(&c.t, a, b, &picks);
        let (order, q) = (p + 1, p + 1);
        let mut first = vec![0; us.len()];
        let mut values = vec![0.0; (order + 1) * us.len() * q];
        basis::sparse_into(&kv, p, &us, order, &mut first, &mut values).unwrap();
        for (r, &u) in us.iter().enumerate() {
            let span = naive::span(&c.t, u, b).unwrap();
            prop_assert_eq!(first[r], span - p, "u = {}", u);
            for k in 0..=order {
                for i in 0..n {
                    let want = naive::basis_derivative(&c.t, i, p, k, u, b);
                    let scale = naive::basis_derivative_scale(&c.t, i, p, k, u, b);
                    if (first[r]..=span).contains(&i) {
                        let got = values[(k * us.len() + r) * q + i - first[r]];
                        prop_assert!((got - want).abs() <= REL * scale,
                            "N^({k})_{i},{p}({u}) = {got}, naive {want}");
                    } else {
                        prop_assert_eq!(want, 0.0, "naive N^({})_{} outside the span", k, i);
                    }
                }
            }
        }
    }

    /// `basis::one` (A2.4) equals the naive recursion for every `i` anywhere in the knot
    /// range, to `REL` of the value (all terms are non-negative: the value is its own
    /// rounding scale), zero exactly where the naive one is; `i = n` is an error.
    #[test]
    fn one_matches_naive((p, t) in basis_knots(8), picks in picks()) {
        let kv = KnotVector::new(t.clone()).unwrap();
        let n = t.len() - p - 1;
        for u in params(&t, t[0], t[t.len() - 1], &picks) {
            let end = naive::basis_end(&t, p, u);
            for i in 0..n {
                let got = basis::one(&kv, p, i, u).unwrap();
                let want = naive::basis(&t, i, p, u, end);
                prop_assert!((got - want).abs() <= REL * want,
                    "N_{i},{p}({u}) = {got}, naive {want}, knots {t:?}");
            }
            prop_assert!(basis::one(&kv, p, n, u).is_err());
        }
    }

    /// `basis::triangle`: the notes' triangular scheme. The span is the naive one, row
    /// `d` holds `N_{i,d}(u)` for the functions that can be non-zero, each equal to the
    /// naive value, and every function of degree `d` outside the row is zero.
    #[test]
    fn triangle_matches_naive((p, t) in basis_knots(8), picks in picks()) {
        let kv = KnotVector::new(t.clone()).unwrap();
        let m = t.len() - 1;
        for u in params(&t, t[0], t[m], &picks) {
            let end = naive::basis_end(&t, p, u);
            let (span, rows) = basis::triangle(&kv, p, u).unwrap();
            prop_assert_eq!(Some(span), naive::span(&t, u, end));
            prop_assert_eq!(rows.len(), p + 1);
            for (d, row) in rows.iter().enumerate() {
                prop_assert_eq!(row.degree, d);
                for i in 0..m - d {
                    let want = naive::basis(&t, i, d, u, end);
                    if i >= row.first && i < row.first + row.values.len() {
                        let got = row.values[i - row.first];
                        prop_assert!((got - want).abs() <= REL * want,
                            "row {d}: N_{i},{d}({u}) = {got}, naive {want}");
                    } else {
                        prop_assert_eq!(want, 0.0, "row {} misses N_{}", d, i);
                    }
                }
            }
        }
    }

    /// Span search: `KnotVector::span` on the domain (last non-empty span closed at
    /// `t_n`), `full_span` on the knot range (closed at `t_m`) and `basis_span` (closed
    /// at `t_n` inside the domain, at `t_m` beyond it) are the naive spans.
    #[test]
    fn spans_match_naive(c in curves(0..=8, false), picks in picks()) {
        let kv = KnotVector::new(c.t.clone()).unwrap();
        let (a, b) = c.domain();
        for u in params(&c.t, a, b, &picks) {
            prop_assert_eq!(Some(kv.span(u, c.p).unwrap()), naive::span(&c.t, u, b));
        }
        let end = c.t[c.t.len() - 1];
        for u in params(&c.t, c.t[0], end, &picks) {
            prop_assert_eq!(Some(kv.full_span(u).unwrap()), naive::span(&c.t, u, end));
            let basis_end = naive::basis_end(&c.t, c.p, u);
            prop_assert_eq!(Some(kv.basis_span(u, c.p).unwrap()), naive::span(&c.t, u, basis_end));
        }
    }

    /// Partition of unity on the domain, at both ends included, by the sparse form, the
    /// dense matrix and A2.4. Each value carries a relative error of about `2p eps` and
    /// they are non-negative, so the sum is 1 to `4 (p + 1) eps`.
    #[test]
    fn partition_of_unity(c in curves(0..=8, false), picks in picks()) {
        let kv = KnotVector::new(c.t.clone()).unwrap();
        let (p, n, (a, b)) = (c.p, c.n(), c.domain());
        let us = params(&c.t, a, b, &picks);
        let tol = 4.0 * (p + 1) as f64 * EPS;
        let mut first = vec![0; us.len()];
        let mut sparse = vec![0.0; us.len() * (p + 1)];
        basis::sparse_into(&kv, p, &us, 0, &mut first, &mut sparse).unwrap();
        let mut dense = vec![0.0; us.len() * n];
        basis::dense_into(&kv, p, &us, &mut dense).unwrap();
        for (r, &u) in us.iter().enumerate() {
            let s: f64 = sparse[r * (p + 1)..][..p + 1].iter().sum();
            let d: f64 = dense[r * n..][..n].iter().sum();
            let o: f64 = (0..n).map(|i| basis::one(&kv, p, i, u).unwrap()).sum();
            prop_assert!((s - 1.0).abs() <= tol && (d - 1.0).abs() <= tol && (o - 1.0).abs() <= tol,
                "u = {u}: sums {s}, {d}, {o}; knots {:?}", c.t);
        }
    }

    /// Partition of unity exactly at the last knot `t_m` of clamped knots (there the
    /// domain ends at the last knot), over the whole knot range.
    #[test]
    fn partition_of_unity_at_the_last_knot(c in curves(0..=8, true)) {
        let kv = KnotVector::new(c.t.clone()).unwrap();
        let (p, n) = (c.p, c.n());
        let last = c.t[c.t.len() - 1];
        let tol = 4.0 * (p + 1) as f64 * EPS;
        let mut dense = vec![0.0; n];
        basis::dense_into(&kv, p, &[last], &mut dense).unwrap();
        let mut first = [0];
        let mut sparse = vec![0.0; p + 1];
        basis::sparse_into(&kv, p, &[last], 0, &mut first, &mut sparse).unwrap();
        let o: f64 = (0..n).map(|i| basis::one(&kv, p, i, last).unwrap()).sum();
        let (_, rows) = basis::triangle(&kv, p, last).unwrap();
        let tri: f64 = rows[p].values.iter().sum();
        for s in [dense.iter().sum::<f64>(), sparse.iter().sum(), o, tri] {
            prop_assert!((s - 1.0).abs() <= tol, "sum {s} at t_m = {last}, knots {:?}", c.t);
        }
        // And the last function is the only one there: N_{n-1,p}(t_m) = 1.
        prop_assert!((dense[n - 1] - 1.0).abs() <= tol);
    }

    /// Non-negativity of every value from every route, over the whole knot range.
    #[test]
    fn non_negativity((p, t) in basis_knots(8), picks in picks()) {
        let kv = KnotVector::new(t.clone()).unwrap();
        let n = t.len() - p - 1;
        let us = params(&t, t[0], t[t.len() - 1], &picks);
        let mut dense = vec![0.0; us.len() * n];
        basis::dense_into(&kv, p, &us, &mut dense).unwrap();
        prop_assert!(dense.iter().all(|&v| v >= 0.0), "dense {dense:?}");
        for &u in &us {
            for i in 0..n {
                prop_assert!(basis::one(&kv, p, i, u).unwrap() >= 0.0);
            }
            let (_, rows) = basis::triangle(&kv, p, u).unwrap();
            prop_assert!(rows.iter().all(|r| r.values.iter().all(|&v| v >= 0.0)));
        }
        if let Ok((a, b)) = kv.domain(p) {
            let us = params(&t, a, b, &picks);
            let mut first = vec![0; us.len()];
            let mut sparse = vec![0.0; us.len() * (p + 1)];
            basis::sparse_into(&kv, p, &us, 0, &mut first, &mut sparse).unwrap();
            prop_assert!(sparse.iter().all(|&v| v >= 0.0), "sparse {sparse:?}");
        }
    }
}

// ---------------------------------------------------------------------------------
// B-spline curves.
// ---------------------------------------------------------------------------------

proptest! {
    /// `point` (A2.2), `evaluate_into` on a large unsorted batch (which may take the
    /// per-span power form, see `Curve::span_scale`) and the last level of `de_boor`
    /// equal the literal sum over all control points.
    #[test]
    fn curve_matches_naive_sum(c in curves(0..=8, false), picks in picks()) {
        let curve = c.bspline();
        let b = c.domain().1;
        let us = c.batch(&picks);
        let mut batch = vec![0.0; us.len() * c.dim];
        curve.evaluate_into(&us, &mut batch, Extrapolate::No).unwrap();
        for (r, &u) in us.iter().enumerate() {
            let (want, scale) = c.naive(0, u);
            let got = &batch[r * c.dim..][..c.dim];
            let tol = REL * scale.max(c.span_scale(0, u));
            prop_assert!(close(got, &want, tol), "batch, u = {u}: {got:?} vs naive {want:?}");
        }
        for &u in &us[..12] {
            let (want, scale) = c.naive(0, u);
            let got = curve.point(u).unwrap();
            prop_assert!(close(&got, &want, REL * scale), "u = {u}: {got:?} vs naive {want:?}");
            let net = curve.de_boor(u).unwrap();
            prop_assert_eq!(net.levels.len(), c.p + 1);
            prop_assert_eq!(net.span, naive::span(&c.t, u, b).unwrap());
            // De Boor's levels are convex combinations of the span's points.
            let span_pts = &c.control[(net.span - c.p) * c.dim..(net.span + 1) * c.dim];
            prop_assert_eq!(&net.levels[0][..], span_pts);
            let tol = 4.0 * (c.p + 1) as f64 * EPS * max_abs(span_pts);
            prop_assert!(close(&net.levels[c.p], &got, tol), "de Boor {:?} vs {got:?}", net.levels[c.p]);
        }
    }

    /// Local modification (the notes): moving `P_i` changes the curve only on
    /// `[u_i, u_{i+p+1})` (closed at the end of the domain, whose last span is closed).
    /// Outside, `P_i` is not read at all, so the points are bitwise equal; inside, the
    /// change is `N_{i,p}(u) delta`.
    #[test]
    fn local_support(
        c in curves(0..=8, false),
        picks in picks(),
        which in any::<usize>(),
        delta in vec(-10.0f64..10.0, 3),
    ) {
        let curve = c.bspline();
        let (p, (a, b)) = (c.p, c.domain());
        let i = which % c.n();
        let mut moved = c.control.clone();
        for k in 0..c.dim {
            moved[i * c.dim + k] += delta[k];
        }
        let moved_curve = BSpline::new(curve.knots().clone(), moved, c.dim, p).unwrap();
        let (lo, hi) = (c.t[i], c.t[i + p + 1]);
        let mut us = params(&c.t, a, b, &picks);
        us.extend([lo.clamp(a, b), hi.clamp(a, b)]);
        for u in us {
            let before = curve.point(u).unwrap();
            let after = moved_curve.point(u).unwrap();
            let affected = lo <= u && (u < hi || (u == b && hi == b));
            if affected {
                let nu = naive::basis(&c.t, i, p, u, b);
                let (_, scale) = c.naive(0, u);
                for k in 0..c.dim {
                    let diff = after[k] - before[k];
                    // Both evaluations round at REL of their scales, the second's at most
                    // `scale + |delta|`.
                    let tol = REL * (2.0 * scale + delta[k].abs());
                    prop_assert!((diff - nu * delta[k]).abs() <= tol,
                        "u = {u}: change {diff} vs N_i delta = {}", nu * delta[k]);
                }
            } else {
                prop_assert_eq!(&before, &after, "u = {} outside [{}, {})", u, lo, hi);
            }
        }
    }

    /// Clamped curves interpolate their end points. The end value of A2.2 is `1` up to
    /// one rounding per degree (`h * (1/h)`), so the end point is `P_0` to `(p + 1) eps`
    /// relative; on the notes' integer knots of (1.3) it is exact.
    #[test]
    fn clamped_end_interpolation(
        c in curves(0..=8, true),
        domain in proptest::option::of((-5.0f64..5.0, 0.1f64..10.0)),
    ) {
        let last = (c.n() - 1) * c.dim;
        let (p0, pn) = (&c.control[..c.dim], &c.control[last..]);
        let tol = (c.p + 1) as f64 * EPS * max_abs(&c.control);
        let curve = c.bspline();
        let (a, b) = c.domain();
        prop_assert!(close(&curve.point(a).unwrap(), p0, tol));
        prop_assert!(close(&curve.point(b).unwrap(), pn, tol));
        let uniform = BSpline::clamped(c.control.clone(), c.dim, c.p, domain.map_or(KnotDomain::Standard, |(s, w)| KnotDomain::Interval(s, s + w))).unwrap();
        let (a, b) = uniform.domain();
        if domain.is_none() {
            prop_assert_eq!(&uniform.point(a).unwrap()[..], p0);
            prop_assert_eq!(&uniform.point(b).unwrap()[..], pn);
        } else {
            prop_assert!(close(&uniform.point(a).unwrap(), p0, tol));
            prop_assert!(close(&uniform.point(b).unwrap(), pn, tol));
        }
    }

    /// Strong convex hull (the notes): on the span `[u_s, u_{s+1})` the curve lies in the
    /// hull of `P_{s-p} .. P_s`; checked by coordinates (each lies between the points'
    /// extremes), to the rounding of a convex combination, `4 (p + 1) eps max |P|`.
    #[test]
    fn strong_convex_hull(c in curves(0..=8, false), picks in picks()) {
        let curve = c.bspline();
        let (a, b) = c.domain();
        let tol = 4.0 * (c.p + 1) as f64 * EPS * max_abs(&c.control);
        for u in params(&c.t, a, b, &picks) {
            let s = naive::span(&c.t, u, b).unwrap();
            let got = curve.point(u).unwrap();
            for (k, &x) in got.iter().enumerate() {
                let coords = (s - c.p..=s).map(|j| c.control[j * c.dim + k]);
                let (lo, hi) = coords.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| (l.min(x), h.max(x)));
                prop_assert!(lo - tol <= x && x <= hi + tol,
                    "u = {u}: coordinate {k} = {x} outside [{lo}, {hi}]");
            }
        }
    }

    /// Affine invariance: the curve of `A P_i + v` is `A P(u) + v`. Partition of unity
    /// holds to `~p eps`, so the translation shows up at `|v|` times that; the linear
    /// part at `|A| max |P|` times the evaluation's rounding.
    #[test]
    fn affine_invariance(
        c in curves(0..=8, false),
        picks in picks(),
        matrix in vec(-2.0f64..2.0, 9),
        shift in vec(-10.0f64..10.0, 3),
    ) {
        let d = c.dim;
        let apply = |x: &[f64]| -> Vec<f64> {
            (0..d).map(|r| (0..d).map(|k| matrix[r * d + k] * x[k]).sum::<f64>() + shift[r]).collect()
        };
        let moved: Vec<f64> = c.control.chunks(d).flat_map(&apply).collect();
        let curve = c.bspline();
        let moved_curve = BSpline::new(curve.knots().clone(), moved, d, c.p).unwrap();
        let norm = max_abs(&matrix) * d as f64;
        let tol = REL * (norm * max_abs(&c.control) + max_abs(&shift));
        let (a, b) = c.domain();
        for u in params(&c.t, a, b, &picks) {
            let want = apply(&curve.point(u).unwrap());
            let got = moved_curve.point(u).unwrap();
            prop_assert!(close(&got, &want, tol), "u = {u}: {got:?} vs {want:?}");
        }
    }

    /// Reversal: `reversed()` at `a + b - u` is the original at `u`, on the same domain.
    /// `a + b - u` is rounded, by at most `eps (|a| + |b| + |u|)`, which moves the point
    /// by at most that times `M_1` (the bound of the first derivative). Reversing twice
    /// gives the same control points and the knots back up to an ulp of the largest
    /// magnitude in `a + b - (a + b - t)`. At an interior knot of multiplicity `p + 1`
    /// the curve jumps; both curves take the right-hand value there, which is the
    /// left-hand value of the other, so those parameters are skipped.
    #[test]
    fn reversal(c in curves(0..=8, false), picks in picks()) {
        let curve = c.bspline();
        let rev = curve.reversed().unwrap();
        let (a, b) = c.domain();
        prop_assert_eq!(rev.domain(), (a, b));
        let m1 = c.derivative_bound(1);
        for u in params(&c.t, a, b, &picks) {
            let jumps = a < u && u < b && c.t.iter().filter(|&&x| x == u).count() > c.p;
            if jumps {
                continue;
            }
            let (_, scale) = c.naive(0, u);
            let tol = REL * scale + 2.0 * EPS * (a.abs() + b.abs() + u.abs()) * m1;
            let v = (a + b - u).clamp(a, b);
            let (got, want) = (rev.point(v).unwrap(), curve.point(u).unwrap());
            prop_assert!(close(&got, &want, tol), "u = {u}: {got:?} vs {want:?}");
        }
        let twice = rev.reversed().unwrap();
        prop_assert_eq!(twice.control_points(), curve.control_points());
        prop_assert_eq!(twice.domain(), (a, b));
        for (x, y) in twice.knots().values().iter().zip(&c.t) {
            let ulp = EPS * (a + b - y).abs().max(y.abs());
            prop_assert!((x - y).abs() <= ulp, "knot {x} vs {y}");
        }
    }
}

// ---------------------------------------------------------------------------------
// Derivatives.
// ---------------------------------------------------------------------------------

/// Checks the `k`-th derivative `d(k, u)` against the central difference of the
/// `(k-1)`-th at `u`, `(D_{k-1}(u+h) - D_{k-1}(u-h)) / (2h)`, with `u +- h` in the same
/// span (polynomial there). The error is truncation, at most `h^2/6 max |D_{k+2}|`, plus
/// rounding, `2 err(D_{k-1}) / (2h)` with `err(D_{k-1}) <= R s_{k-1}` (`s` a rounding
/// scale, `R = 64 (p+1) eps`), plus the rounding of `u +- h` itself, `eps (|u| + h) / h`
/// relative to `|D_k| <= M_k`, plus the error of `D_k` itself, `R s_k`. `h` minimises the first two
/// (`h^3 = 3 R s / M_{k+2}`), at most `cap`; the whole is about `eps^(2/3)` relative.
#[allow(clippy::too_many_arguments)]
fn check_fd(
    d: &dyn Fn(usize, f64) -> Vec<f64>,
    scale: &dyn Fn(usize, f64) -> f64,
    bound: &dyn Fn(usize) -> f64,
    p: usize,
    k: usize,
    u: f64,
    cap: f64,
    what: &str,
) -> Result<(), TestCaseError> {
    let r = 64.0 * (p + 1) as f64 * EPS;
    let s = scale(k - 1, u)
        .max(scale(k - 1, u - cap))
        .max(scale(k - 1, u + cap));
    let m_trunc = bound(k + 2);
    let mut h = if m_trunc > 0.0 {
        (3.0 * r * s / m_trunc).cbrt()
    } else {
        cap
    };
    // h is 0 or NaN when the curve's (k-1)-th derivative vanishes (s = 0).
    if h.is_nan() || h <= 0.0 || h > cap {
        h = cap;
    }
    let (up, um) = (u + h, u - h);
    let h2 = up - um;
    let fd: Vec<f64> = d(k - 1, up)
        .iter()
        .zip(d(k - 1, um))
        .map(|(x, y)| (x - y) / h2)
        .collect();
    let got = d(k, u);
    let tol = h * h / 6.0 * m_trunc
        + 2.0 * r * s / h2
        + bound(k) * 2.0 * EPS * (u.abs() + h) / h
        + r * scale(k, u);
    prop_assert!(
        close(&got, &fd, tol),
        "{what}: D_{k}({u}) = {got:?}, central difference {fd:?} (h = {h:e}, tol = {tol:e})"
    );
    Ok(())
}

/// A parameter well inside a non-empty span of the domain, and how far it may move
/// without leaving the span.
fn inside_span(c: &Curve, which: usize, frac: f64) -> (f64, f64) {
    let spans: Vec<usize> = (c.p..c.n()).filter(|&s| c.t[s] < c.t[s + 1]).collect();
    let s = spans[which % spans.len()];
    let (lo, hi) = (c.t[s], c.t[s + 1]);
    let u = lo + (0.1 + 0.8 * frac) * (hi - lo);
    (u, 0.5 * (u - lo).min(hi - u))
}

/// `derivative(order)` (a new curve, eq. (3.8)) against `derivatives_into` (A3.2) at
/// `REL` of the naive rounding scale, and against central differences.
fn check_derivative_curve(
    c: &Curve,
    order: usize,
    picks: &[(bool, usize, f64)],
) -> Result<(), TestCaseError> {
    let curve = c.bspline();
    let (a, b) = c.domain();
    let us = params(&c.t, a, b, picks);
    let mut ders = vec![0.0; (order + 1) * us.len() * c.dim];
    curve
        .derivatives_into(&us, order, &mut ders, Extrapolate::No)
        .unwrap();
    let dcurve = curve
        .derivative(order)
        .map_err(|e| TestCaseError::fail(format!("derivative({order}): {e}")))?;
    prop_assert_eq!(dcurve.degree(), c.p.saturating_sub(order));
    prop_assert_eq!(dcurve.domain(), (a, b));
    for (r, &u) in us.iter().enumerate() {
        let (_, scale) = c.naive(order, u);
        let got = dcurve.point(u).unwrap();
        let want = &ders[(order * us.len() + r) * c.dim..][..c.dim];
        prop_assert!(
            close(&got, want, REL * scale),
            "u = {u}: derivative curve {got:?} vs A3.2 {want:?}"
        );
    }
    // The derivative curve's own derivative by central differences of the original.
    let (u, cap) = inside_span(c, picks[0].1, picks[0].2);
    let lower = curve
        .derivative(order - 1)
        .map_err(|e| TestCaseError::fail(format!("{e}")))?;
    let d = |k: usize, x: f64| {
        if k == order {
            dcurve.point(x).unwrap()
        } else {
            lower.point(x).unwrap()
        }
    };
    check_fd(
        &d,
        &|k, x| c.naive(k, x).1,
        &|k| c.derivative_bound(k),
        c.p,
        order,
        u,
        cap,
        "derivative curve",
    )
}

proptest! {
    /// `derivatives_into` (A3.2) equals the naive sum of eq. (2.10) derivatives, every
    /// order up to `p + 1`, on and between knots (right-sided at interior knots,
    /// left-sided at the end of the domain), as a large batch (possibly the power form,
    /// to `REL` of `Curve::span_scale`); one parameter at a time gives the batch's bits
    /// (the kernel depends on the degree and the domain only, never on the batch), and
    /// its point is `point(u)`.
    #[test]
    fn derivatives_into_match_naive(c in curves(0..=8, false), picks in picks()) {
        let curve = c.bspline();
        let us = c.batch(&picks);
        let order = c.p + 1;
        let mut out = vec![0.0; (order + 1) * us.len() * c.dim];
        curve.derivatives_into(&us, order, &mut out, Extrapolate::No).unwrap();
        for k in 0..=order {
            for (r, &u) in us.iter().enumerate() {
                let (want, scale) = c.naive(k, u);
                let got = &out[(k * us.len() + r) * c.dim..][..c.dim];
                let tol = REL * scale.max(c.span_scale(k, u));
                prop_assert!(close(got, &want, tol), "batch D_{k}({u}) = {got:?}, naive {want:?}");
            }
        }
        for &u in &us[..12] {
            let mut one = vec![0.0; (order + 1) * c.dim];
            curve.derivatives_into(&[u], order, &mut one, Extrapolate::No).unwrap();
            let r = us.iter().position(|&x| x.to_bits() == u.to_bits()).unwrap();
            for k in 0..=order {
                let alone = &one[k * c.dim..][..c.dim];
                let batch = &out[(k * us.len() + r) * c.dim..][..c.dim];
                prop_assert_eq!(alone, batch, "D_{}({}) alone and in the batch", k, u);
            }
            prop_assert_eq!(&one[..c.dim], &curve.point(u).unwrap()[..]);
        }
    }

    /// `derivatives_into` against central differences of itself, orders 1 ..= min(p, 3),
    /// inside a span (tolerance in `check_fd`).
    #[test]
    fn derivatives_into_vs_finite_differences(
        c in curves(0..=8, false),
        which in any::<usize>(),
        frac in 0.0f64..1.0,
    ) {
        let curve = c.bspline();
        let (u, cap) = inside_span(&c, which, frac);
        let top = c.p.min(3);
        let d = |k: usize, x: f64| {
            let mut out = vec![0.0; (top + 1) * c.dim];
            curve.derivatives_into(&[x], top, &mut out, Extrapolate::No).unwrap();
            out[k * c.dim..][..c.dim].to_vec()
        };
        for k in 1..=top {
            check_fd(&d, &|k, x| c.naive(k, x).1, &|k| c.derivative_bound(k), c.p, k, u, cap, "derivatives_into")?;
        }
    }

    /// `derivative(order)` for every degree and order 1 ..= min(p, 3).
    #[test]
    fn derivative_curve_matches_derivatives_into(c in curves(1..=8, false), picks in picks(), order in 1usize..=3) {
        let order = order.min(c.p);
        check_derivative_curve(&c, order, &picks)?;
    }

    /// Extrapolation continues the end spans' polynomials: `P(a - x)` and `P(b + x)` are
    /// the Taylor sums of the one-sided derivatives at `a` and `b` (exact for a
    /// polynomial). The derivatives carry `REL` of their rounding scale `s_k`, the
    /// extrapolated evaluation rounds like the Taylor sum of `M_k + s_k`. The end spans
    /// are the first and last non-empty ones (the domain may start or end with empty
    /// spans), `x` up to their length.
    #[test]
    fn extrapolation_continues_end_polynomials(c in curves(0..=8, false), frac in 0.0f64..1.0) {
        let (p, n, (a, b)) = (c.p, c.n(), c.domain());
        let nonempty: Vec<usize> = (p..n).filter(|&s| c.t[s] < c.t[s + 1]).collect();
        let (first, last) = (nonempty[0], nonempty[nonempty.len() - 1]);
        let curve = c.bspline();
        let widths = [c.t[first + 1] - c.t[first], c.t[last + 1] - c.t[last]];
        for (end, sign, width) in [(a, -1.0, widths[0]), (b, 1.0, widths[1])] {
            let x = frac * width;
            let mut ders = vec![0.0; (p + 1) * c.dim];
            curve.derivatives_into(&[end], p, &mut ders, Extrapolate::No).unwrap();
            let mut want = vec![0.0; c.dim];
            let mut tol = 0.0;
            let mut term = 1.0; // (sign x)^k / k!
            for k in 0..=p {
                for j in 0..c.dim {
                    want[j] += ders[k * c.dim + j] * term;
                }
                tol += REL * (c.derivative_bound(k) + c.naive(k, end).1) * term.abs();
                term *= sign * x / (k + 1) as f64;
            }
            let mut got = vec![0.0; c.dim];
            curve.evaluate_into(&[end + sign * x], &mut got, Extrapolate::Yes).unwrap();
            prop_assert!(close(&got, &want, tol), "at {end} + {}: {got:?} vs Taylor {want:?}", sign * x);
        }
    }
}

// ---------------------------------------------------------------------------------
// Closed (periodic) curves.
// ---------------------------------------------------------------------------------

fn closed_curves(
    degrees: std::ops::RangeInclusive<usize>,
) -> impl Strategy<Value = (usize, usize, Vec<f64>)> {
    (degrees, 0usize..6, 1usize..=3).prop_flat_map(|(p, extra, dim)| {
        (
            Just(p),
            Just(dim),
            vec(-10.0f64..10.0, (p + 1 + extra) * dim),
        )
    })
}

proptest! {
    /// The notes' closed curve `sum_i N_{0,k}((u - i) mod N) p_i`: the core's closed curve
    /// equals the naive periodic sum on `[0, N]`, and wraps: `u`, `u + N`, `u - N`,
    /// `u + 3N` give the same point. Wrapping rounds `u + jN` by `eps (|u| + 3N)`, which
    /// moves the point by that times `M_1`.
    #[test]
    fn closed_curve_wraps((p, dim, pts) in closed_curves(0..=6), fracs in vec(0.0f64..1.0, 8)) {
        let curve = BSpline::closed(pts.clone(), dim, p).unwrap();
        let n_pts = (pts.len() / dim) as f64;
        prop_assert_eq!(curve.domain(), (0.0, n_pts));
        let c = Curve { p, t: curve.knots().values().to_vec(), dim, control: curve.control_points().to_vec() };
        let m1 = c.derivative_bound(1);
        let mut us: Vec<f64> = fracs.iter().map(|f| f * n_pts).collect();
        us.extend([0.0, n_pts, 1.0, n_pts - 1.0]);
        us.extend((0..4 * pts.len() / dim).map(|j| j as f64 / 4.0));
        // The same parameters shifted by whole periods, as one batch (power form or not).
        let shifts = [0.0, n_pts, -n_pts, 3.0 * n_pts];
        let shifted: Vec<f64> = shifts.iter().flat_map(|s| us.iter().map(move |u| u + s)).collect();
        let mut batch = vec![0.0; shifted.len() * dim];
        curve.evaluate_into(&shifted, &mut batch, Extrapolate::No).unwrap();
        for (r, &u) in us.iter().enumerate() {
            let here = curve.point(u).unwrap();
            let tol = REL * max_abs(&pts) + 2.0 * EPS * (u.abs() + 3.0 * n_pts) * m1;
            for j in 0..shifts.len() {
                let there = &batch[(j * us.len() + r) * dim..][..dim];
                prop_assert!(close(there, &here, tol), "batch, u = {u} + {}: {there:?} vs {here:?}", shifts[j]);
            }
        }
        for u in us {
            let here = curve.point(u).unwrap();
            let (_, scale) = c.naive(0, u);
            let want = naive::closed_point(&pts, dim, p, u);
            prop_assert!(close(&here, &want, REL * scale.max(max_abs(&pts))), "u = {u}: {here:?} vs notes {want:?}");
            let tol = REL * max_abs(&pts) + 2.0 * EPS * (u.abs() + 3.0 * n_pts) * m1;
            for shift in [n_pts, -n_pts, 3.0 * n_pts] {
                let there = curve.point(u + shift).unwrap();
                prop_assert!(close(&there, &here, tol), "u = {u} + {shift}: {there:?} vs {here:?}");
            }
        }
    }

    /// `C^(p-1)` across the seam: derivatives of order `0 ..= p - 1` at the start (right
    /// side) and the end (left side) of the domain agree, to `REL` of their rounding scale.
    #[test]
    fn closed_curve_is_smooth_across_the_seam((p, dim, pts) in closed_curves(1..=6)) {
        let curve = BSpline::closed(pts, dim, p).unwrap();
        let (a, b) = curve.domain();
        let c = Curve { p, t: curve.knots().values().to_vec(), dim, control: curve.control_points().to_vec() };
        let mut out = vec![0.0; 2 * p * dim];
        curve.derivatives_into(&[a, b], p - 1, &mut out, Extrapolate::No).unwrap();
        for k in 0..p {
            let scale = c.naive(k, a).1.max(c.naive(k, b).1);
            let (at_a, at_b) = (&out[(2 * k) * dim..][..dim], &out[(2 * k + 1) * dim..][..dim]);
            prop_assert!(close(at_a, at_b, REL * scale), "D_{k}: {at_a:?} at start vs {at_b:?} at end");
        }
    }
}

// ---------------------------------------------------------------------------------
// Bezier curves.
// ---------------------------------------------------------------------------------

fn beziers(max_degree: usize) -> impl Strategy<Value = (usize, Vec<f64>)> {
    (0..=max_degree, 1usize..=3)
        .prop_flat_map(|(n, dim)| (Just(dim), vec(-10.0f64..10.0, (n + 1) * dim)))
}

/// The Bezier curve's clamped knots `0 (n+1 times), 1 (n+1 times)` as a [`Curve`], for
/// the derivative bounds `M_k` (cheap: differences of the points).
/// A rounding scale of the `k`-th derivative of a degree-`n` Bezier curve:
/// `n!/(n-k)! 2^k max |P|`, which bounds `sum_i |B^{(k)}_{n,i}| |P_i|` (the naive
/// recursion's scale, exponential in `n` to compute, so not computed at high degree).
fn bezier_scale(n: usize, k: usize, pts: &[f64]) -> f64 {
    (0..k)
        .map(|j| 2.0 * n.saturating_sub(j) as f64)
        .product::<f64>()
        * max_abs(pts)
}

fn bezier_as_curve(dim: usize, pts: &[f64]) -> Curve {
    let n1 = pts.len() / dim;
    let mut t = vec![0.0; n1];
    t.extend(std::iter::repeat_n(1.0, n1));
    Curve {
        p: n1 - 1,
        t,
        dim,
        control: pts.to_vec(),
    }
}

proptest! {
    /// Every level of `de_casteljau` equals the literal triangle. Level `r` is `r`
    /// convex combinations deep, each adding at most `~3 eps max |P|`: `8 (r + 1) eps`.
    #[test]
    fn de_casteljau_matches_naive_triangle((dim, pts) in beziers(30), us in vec(0.0f64..=1.0, 4)) {
        let bez = Bezier::new(pts.clone(), dim).unwrap();
        let scale = max_abs(&pts);
        for u in us.into_iter().chain([0.0, 1.0]) {
            let got = bez.de_casteljau(u, Extrapolate::No).unwrap();
            let want = naive::de_casteljau(&pts, dim, u);
            prop_assert_eq!(got.len(), want.len());
            for (r, (g, w)) in got.iter().zip(&want).enumerate() {
                prop_assert!(close(g, w, 8.0 * (r + 1) as f64 * EPS * scale), "u = {u}, level {r}");
            }
            prop_assert_eq!(&got[got.len() - 1][..], &bez.point(u).unwrap()[..]);
        }
    }

    /// De Casteljau (`point`) against the Bernstein sum for degrees up to 20. Each
    /// Bernstein term has a relative error of about `(n + 2) eps` (binomial exact, two
    /// powers) and they sum to 1: `4 (n + 4) eps max |P|`.
    #[test]
    fn de_casteljau_matches_bernstein((dim, pts) in beziers(20), us in vec(0.0f64..=1.0, 6)) {
        let bez = Bezier::new(pts.clone(), dim).unwrap();
        let n = bez.degree();
        let tol = 4.0 * (n + 4) as f64 * EPS * max_abs(&pts);
        for u in us.into_iter().chain([0.0, 0.5, 1.0]) {
            let (got, want) = (bez.point(u).unwrap(), naive::bernstein_point(&pts, dim, u));
            prop_assert!(close(&got, &want, tol), "u = {u}: {got:?} vs Bernstein {want:?}");
        }
    }

    /// Subdivision: `split(s)` gives the halves on `[0, s]` and `[s, 1]`, each on `[0, 1]`:
    /// `left(v) = P(s v)`, `right(v) = P(s + (1 - s) v)`. Rounding the parameter costs
    /// `eps` times the hodograph bound `M_1`; the evaluations `16 (n + 1) eps max |P|`.
    #[test]
    fn split_halves_agree((dim, pts) in beziers(30), s in 0.0f64..=1.0, vs in vec(0.0f64..=1.0, 4)) {
        let bez = Bezier::new(pts.clone(), dim).unwrap();
        let n = bez.degree();
        let (left, right) = bez.split(s).unwrap();
        prop_assert_eq!((left.degree(), right.degree()), (n, n));
        let m1 = bezier_as_curve(dim, &pts).derivative_bound(1);
        let tol = 16.0 * (n + 1) as f64 * EPS * max_abs(&pts) + 4.0 * EPS * m1;
        for v in vs.into_iter().chain([0.0, 1.0]) {
            let l = left.point(v).unwrap();
            let r = right.point(v).unwrap();
            prop_assert!(close(&l, &bez.point(s * v).unwrap(), tol), "left at {v}");
            prop_assert!(close(&r, &bez.point((s + (1.0 - s) * v).min(1.0)).unwrap(), tol), "right at {v}");
        }
        prop_assert!(close(&left.point(1.0).unwrap(), &right.point(0.0).unwrap(), tol));
    }

    /// `to_bspline` is the same curve (A2.2 on the clamped knots vs de Casteljau, both
    /// convex combinations: `16 (n + 1) eps max |P|`), with knots `0^(n+1) 1^(n+1)`, and
    /// the same derivatives (hodographs vs A3.2, `REL` of the rounding scale).
    #[test]
    fn to_bspline_agrees((dim, pts) in beziers(20), us in vec(0.0f64..=1.0, 6)) {
        let bez = Bezier::new(pts.clone(), dim).unwrap();
        let n = bez.degree();
        let spline = bez.to_bspline();
        let c = bezier_as_curve(dim, &pts);
        prop_assert_eq!(spline.knots().values(), &c.t[..]);
        prop_assert_eq!(spline.degree(), n);
        let tol = 16.0 * (n + 1) as f64 * EPS * max_abs(&pts);
        let top = n.min(3);
        for u in us.into_iter().chain([0.0, 1.0]) {
            prop_assert!(close(&spline.point(u).unwrap(), &bez.point(u).unwrap(), tol), "u = {u}");
            let mut ders = vec![0.0; (top + 1) * dim];
            spline.derivatives_into(&[u], top, &mut ders, Extrapolate::No).unwrap();
            for k in 1..=top {
                let hodo = bez.derivative(k).unwrap().point(u).unwrap();
                let scale = bezier_scale(n, k, &pts);
                prop_assert!(close(&hodo, &ders[k * dim..][..dim], REL * scale),
                    "D_{k}({u}): hodograph {hodo:?} vs A3.2 {:?}", &ders[k * dim..][..dim]);
            }
        }
    }

    /// The hodograph `derivative(k)` against central differences of `derivative(k - 1)`,
    /// orders 1 ..= min(n, 3), inside `[0, 1]` (tolerance in `check_fd`); and the end
    /// tangents `n (P_1 - P_0)`, `n (P_n - P_{n-1})` (the notes' erratum: not `P_1 - P_0`).
    #[test]
    fn hodograph_vs_finite_differences((dim, pts) in beziers(12), frac in 0.0f64..1.0) {
        let bez = Bezier::new(pts.clone(), dim).unwrap();
        let n = bez.degree();
        let c = bezier_as_curve(dim, &pts);
        let u = 0.1 + 0.8 * frac;
        let cap = 0.5 * u.min(1.0 - u);
        let d = |k: usize, x: f64| bez.derivative(k).unwrap().point(x).unwrap();
        for k in 1..=n.min(3) {
            check_fd(&d, &|k, _| bezier_scale(n, k, &pts), &|k| c.derivative_bound(k), n, k, u, cap, "hodograph")?;
        }
        if n >= 1 {
            let nf = n as f64;
            let d1 = bez.derivative(1).unwrap();
            let start: Vec<f64> = (0..dim).map(|j| nf * (pts[dim + j] - pts[j])).collect();
            let end: Vec<f64> = (0..dim).map(|j| nf * (pts[n * dim + j] - pts[(n - 1) * dim + j])).collect();
            prop_assert_eq!(d1.point(0.0).unwrap(), start);
            let tol = 8.0 * (n + 1) as f64 * EPS * max_abs(&end).max(nf * max_abs(&pts));
            prop_assert!(close(&d1.point(1.0).unwrap(), &end, tol));
        }
    }

    /// Reversal: the reversed points trace the same curve backwards (the notes).
    /// `1 - u` is rounded by at most `eps`, which costs `eps M_1`.
    #[test]
    fn bezier_reversal((dim, pts) in beziers(30), us in vec(0.0f64..=1.0, 6)) {
        let bez = Bezier::new(pts.clone(), dim).unwrap();
        let rev = bez.reversed();
        prop_assert_eq!(rev.reversed(), bez.clone());
        let m1 = bezier_as_curve(dim, &pts).derivative_bound(1);
        let tol = 16.0 * (bez.degree() + 1) as f64 * EPS * max_abs(&pts) + 2.0 * EPS * m1;
        for u in us.into_iter().chain([0.0, 1.0]) {
            prop_assert!(close(&rev.point(1.0 - u).unwrap(), &bez.point(u).unwrap(), tol), "u = {u}");
        }
    }
}

/// Andrew's monotone chain: the convex hull of 2-D points, counter-clockwise.
fn convex_hull(pts: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p = pts.to_vec();
    p.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

proptest! {
    // Degree 1000: every evaluation is half a million convex combinations, so fewer cases.
    #![proptest_config(ProptestConfig::with_cases(8))]

    /// A Bezier curve of degree 1000 (the binomials alone would overflow) evaluates to
    /// finite points inside the convex hull of its control polygon (to `1e-12 max |P|`
    /// of distance), interpolates its end points, and matches the literal triangle.
    #[test]
    fn degree_1000_bezier_is_finite_and_in_the_hull(
        pts in vec(-10.0f64..10.0, 2 * 1001),
        us in vec(0.0f64..=1.0, 4),
    ) {
        let bez = Bezier::new(pts.clone(), 2).unwrap();
        prop_assert_eq!(bez.degree(), 1000);
        let points: Vec<[f64; 2]> = pts.chunks(2).map(|c| [c[0], c[1]]).collect();
        let hull = convex_hull(&points);
        let scale = max_abs(&pts);
        let mut all_us = us.clone();
        all_us.extend([0.0, 1.0, 0.5, 1e-3, 1.0 - 1e-3]);
        let mut out = vec![0.0; 2 * all_us.len()];
        bez.evaluate_into(&all_us, &mut out, Extrapolate::No).unwrap();
        for (j, &u) in all_us.iter().enumerate() {
            let q = [out[2 * j], out[2 * j + 1]];
            prop_assert!(q[0].is_finite() && q[1].is_finite(), "u = {u}: {q:?}");
            for e in 0..hull.len() {
                let (a, b) = (hull[e], hull[(e + 1) % hull.len()]);
                let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
                let cross = (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
                prop_assert!(cross >= -REL * scale * len, "u = {u}: {q:?} outside the hull");
            }
        }
        // all_us[4] = 0: de Casteljau at 0 is exact; all_us[5] = 1: `a + (b - a)` rounds
        // once per level.
        prop_assert_eq!(&out[8..10], &pts[..2]);
        prop_assert!(close(&out[10..12], &pts[2000..], 1001.0 * 4.0 * EPS * scale));
        let u = us[0];
        let levels = naive::de_casteljau(&pts, 2, u);
        prop_assert!(close(&bez.point(u).unwrap(), &levels[1000], 8.0 * 1001.0 * EPS * scale));
    }
}

/// Above `PARALLEL_MIN` points evaluation is split across threads: the result must not
/// depend on it, so one large unsorted batch equals the same parameters evaluated in
/// serial pieces (each still large enough for the same per-span power form) bitwise,
/// points and derivatives; and every point is the naive sum to `REL` of the scale.
#[test]
fn batch_evaluation_is_thread_independent_and_accurate() {
    let t = vec![0., 0., 0., 0., 0.5, 1., 1., 2., 3.5, 4., 4., 4., 4.];
    let control: Vec<f64> = (0..18).map(|i| ((i * 7) % 11) as f64 - 5.0).collect();
    let c = Curve {
        p: 3,
        t: t.clone(),
        dim: 2,
        control: control.clone(),
    };
    let curve = BSpline::new(KnotVector::new(t).unwrap(), control, 2, 3).unwrap();
    let m = knotwork::bspline::PARALLEL_MIN + 3000;
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut us: Vec<f64> = (0..m)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            4.0 * (state >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect();
    us[0] = 4.0;
    us[1] = 1.0;
    us[2] = 0.0;
    let piece = 1000;
    let mut whole = vec![0.0; 2 * m];
    curve
        .evaluate_into(&us, &mut whole, Extrapolate::No)
        .unwrap();
    let mut pieces = vec![0.0; 2 * m];
    for (u, o) in us.chunks(piece).zip(pieces.chunks_mut(2 * piece)) {
        curve.evaluate_into(u, o, Extrapolate::No).unwrap();
    }
    assert!(whole == pieces, "parallel and serial batches differ");
    let order = 2;
    let mut ders_whole = vec![0.0; (order + 1) * 2 * m];
    curve
        .derivatives_into(&us, order, &mut ders_whole, Extrapolate::No)
        .unwrap();
    for (j, u) in us.chunks(piece).enumerate() {
        let mut ders = vec![0.0; (order + 1) * 2 * u.len()];
        curve
            .derivatives_into(u, order, &mut ders, Extrapolate::No)
            .unwrap();
        for k in 0..=order {
            let at = (k * m + j * piece) * 2;
            assert!(
                ders_whole[at..at + 2 * u.len()] == ders[k * 2 * u.len()..][..2 * u.len()],
                "derivatives, piece {j}, order {k}"
            );
        }
    }
    for (j, &u) in us.iter().enumerate().step_by(53) {
        let (want, scale) = c.naive(0, u);
        let tol = REL * scale.max(c.span_scale(0, u));
        assert!(
            close(&whole[2 * j..2 * j + 2], &want, tol),
            "u = {u}: {:?} vs {want:?}",
            &whole[2 * j..2 * j + 2]
        );
        for k in 1..=order {
            let (want, scale) = c.naive(k, u);
            let got = &ders_whole[(k * m + j) * 2..][..2];
            assert!(
                close(got, &want, REL * scale.max(c.span_scale(k, u))),
                "D_{k}({u}): {got:?} vs {want:?}"
            );
        }
    }
}
