//! Evaluation from each span's polynomial form.
//!
//! The notes write the uniform cubic as `P(u) = [u^3 u^2 u 1] M [p_i ..]^T` on one span;
//! generalised to any degree and knots, each non-empty span `[t_k, t_{k+1})` carries the
//! coefficients of its polynomial in the local parameter `x = 2 (u - m_k) / h_k` about the
//! span's midpoint `m_k` (`x` in `[-1, 1]` on the span), `P(u) = sum_j c_{k,j} x^j`, and
//! a point costs one span lookup and `degree` multiply-adds per coordinate (Horner).
//!
//! The coefficients come from the span's Bernstein (Bezier) control points `Q_i`, each a
//! blossom of the curve (Ramshaw; de Boor's algorithm with the arguments `t_k` and
//! `t_{k+1}`, The NURBS Book eq. (5.8)): convex combinations of control points, so they
//! never overflow or underflow whatever the knot spacing (the derivatives at the
//! midpoint times `h^j / j!` did: `h^3` underflows where knots are 1e-200 apart). Then
//! `B_i(t) = C(p,i) 2^-p (1 + x)^i (1 - x)^(p-i)` with `t = (1 + x) / 2` gives
//! `c_j = sum_i w_{ij} Q_i` with dyadic weights `w_{ij}`, exact in binary.
//!
//! Accuracy (docs/accuracy.md): on the span, `|fl(P(u)) - P(u)| <= (2p + 2) u_r sum_j
//! |c_j| + errors of the c_j`, which is at most `K_p u_r max_r |P_r|` over the span's
//! control points (`sum_j |c_j| <= sum_i C(p,i) |Q_i| <= 2^p max |P_r|`); outside the
//! span (extrapolation, `|x| > 1`) the same with `max(1, |x|)^p`. Horner's sum is of the
//! polynomial's own Taylor terms there, which keeps far extrapolation finite and
//! accurate where the basis functions' sum cancels (`sum |N_i P_i|` grows as `|x|^p`).
//!
//! Sorted parameters walk the spans, four at a time where they share one (one AVX
//! register, chosen at run time); others look their spans up in buckets, a block at a
//! time. Every path computes the same bits (no fused multiply-adds), so which one a
//! parameter takes never shows in its result.

use super::BSpline;
use crate::knots::SpanCursor;
use crate::span_lookup::SpanLookup;

/// Highest degree the library evaluates through the power form (the Bernstein form and
/// de Boor's algorithm above it: `K_p` grows as `2^p`, and the power form's bound is in
/// `max |P_r|`, not in `sum |N_i P_i|`). Any degree can be forced (`crate::force`).
pub(crate) const MAX_POLY_DEGREE: usize = 3;
/// Highest dimension with a specialised kernel.
const MAX_FIXED_DIM: usize = 4;
/// Sorted parameters evaluated together where they share a span.
const LANES: usize = 4;
/// Parameters whose spans are looked up together before they are evaluated.
const LOOKUP_BLOCK: usize = 64;
/// Coefficients of one span in the specialised kernels.
const BLOCK: usize = (MAX_POLY_DEGREE + 1) * MAX_FIXED_DIM;

/// One span's data in one place (one bounds check per point, one cache line run).
#[derive(Debug, Clone, Copy)]
struct SpanPoly {
    start: f64,
    end: f64,
    inv_h: f64,
    c: [f64; BLOCK],
    /// The span's first Bernstein point `Q_0`, the curve's value at `start`, exactly.
    q0: [f64; MAX_FIXED_DIM],
}

/// Per-span power-form coefficients of a curve.
#[derive(Debug, Clone)]
pub(crate) struct PolyForm {
    degree: usize,
    dim: usize,
    inv_h: Vec<f64>,
    /// `coeffs[(k - p) * (p + 1) * dim + j * dim + c]`, for the general kernel only.
    coeffs: Vec<f64>,
    /// The same, one record per span, for the specialised kernels.
    spans: Vec<SpanPoly>,
    /// Each span's `Q_0` (`dim` values per span), and the last span's `Q_p`: the
    /// values at the knots, returned there exactly as the blossoms give them (Horner at
    /// `x = -1` or `1` would round), so that a clamped curve passes through its end
    /// points and a knot's value does not depend on the kernel.
    q0: Vec<f64>,
    q_end: Vec<f64>,
    /// The domain's end, the one parameter that evaluates at a span's end.
    end: f64,
    lookup: SpanLookup,
}

/// The Bernstein control points `Q_0 ..= Q_p` of the curve on its non-empty span `k`,
/// `Q_i = blossom(t_k^(p-i), t_{k+1}^i)`, into `out` (`(p + 1) * dim`).
///
/// De Boor's algorithm with the arguments `x_1 ..= x_p` (The NURBS Book, eq. (5.8);
/// Ramshaw's blossom): `d_j <- (1 - a) d_{j-1} + a d_j`, `a = (x_r - t_j) / (t_{j+p+1-r}
/// - t_j)`, and every `a` lies in `[0, 1]` because `x_r` is an end of the span and the
/// denominator's interval contains the span. `work` holds `(p + 1) * dim` values.
pub(crate) fn span_bernstein(curve: &BSpline, k: usize, out: &mut [f64], work: &mut [f64]) {
    let (p, d) = (curve.degree, curve.dim);
    let t = curve.knots.values();
    let local = &curve.control[(k - p) * d..(k + 1) * d];
    for i in 0..=p {
        work.copy_from_slice(local);
        for r in 1..=p {
            // i arguments t_{k+1}, then p - i arguments t_k (any order: the blossom is
            // symmetric).
            let x = if r <= i { t[k + 1] } else { t[k] };
            for j in (r..=p).rev() {
                let (lo, hi) = (t[k - p + j], t[k + j + 1 - r]);
                let a = (x - lo) / (hi - lo);
                for c in 0..d {
                    work[j * d + c] = (1.0 - a) * work[(j - 1) * d + c] + a * work[j * d + c];
                }
            }
        }
        out[i * d..(i + 1) * d].copy_from_slice(&work[p * d..(p + 1) * d]);
    }
}

/// The candidate spans `k = p .. n - 1` of knots `t`: their starts, ends and inverse
/// widths (0 for an empty span, which is never evaluated).
#[allow(clippy::type_complexity)]
pub(crate) fn span_table(t: &[f64], p: usize, n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let starts: Vec<f64> = (p..n).map(|k| t[k]).collect();
    let ends: Vec<f64> = (p..n).map(|k| t[k + 1]).collect();
    let inv_h = starts
        .iter()
        .zip(&ends)
        .map(|(&a, &b)| if b > a { 1.0 / (b - a) } else { 0.0 })
        .collect();
    (starts, ends, inv_h)
}

/// The weights `w_{ij}` (row `i`, column `j`) with `sum_i B_{p,i}((1 + x) / 2) Q_i =
/// sum_j (sum_i w_{ij} Q_i) x^j`: `w_{ij} = 2^-p C(p,i) [x^j] (1 + x)^i (1 - x)^(p-i)`,
/// integers times a power of two, exact for the degrees used.
fn power_weights(p: usize) -> Vec<f64> {
    let q = p + 1;
    let binom = |n: usize, k: usize| -> f64 {
        (0..k).fold(1.0, |acc, m| acc * (n - m) as f64 / (m + 1) as f64)
    };
    let mut w = vec![0.0; q * q];
    let scale = 0.5f64.powi(p as i32);
    for i in 0..=p {
        for j in 0..=p {
            // [x^j] (1 + x)^i (1 - x)^(p - i) = sum_a C(i, a) C(p - i, j - a) (-1)^(j - a)
            let mut s = 0.0;
            for a in j.saturating_sub(p - i)..=j.min(i) {
                let term = binom(i, a) * binom(p - i, j - a);
                s += if (j - a) % 2 == 0 { term } else { -term };
            }
            w[i * q + j] = scale * binom(p, i) * s;
        }
    }
    w
}

impl PolyForm {
    /// The power form of every non-empty span (empty spans get zeros and are never used).
    pub(crate) fn new(curve: &BSpline) -> PolyForm {
        let (p, d) = (curve.degree, curve.dim);
        let t = curve.knots.values();
        let n = curve.n_control();
        let q = p + 1;
        let (starts, ends, inv_h) = span_table(t, p, n);
        let w = power_weights(p);
        let mut coeffs = vec![0.0; (n - p) * q * d];
        let mut q0 = vec![0.0; (n - p) * d];
        let mut q_end = vec![0.0; d];
        let (mut bern, mut work) = (vec![0.0; q * d], vec![0.0; q * d]);
        for k in p..n {
            if t[k + 1] <= t[k] {
                continue;
            }
            span_bernstein(curve, k, &mut bern, &mut work);
            q0[(k - p) * d..(k - p + 1) * d].copy_from_slice(&bern[..d]);
            q_end.copy_from_slice(&bern[p * d..]);
            let block = &mut coeffs[(k - p) * q * d..(k - p + 1) * q * d];
            for j in 0..q {
                for c in 0..d {
                    block[j * d + c] = (0..q).fold(0.0, |s, i| s + w[i * q + j] * bern[i * d + c]);
                }
            }
        }
        let lookup = SpanLookup::new(&starts, &ends, t[p], t[n]);
        let spans = if d <= MAX_FIXED_DIM && p <= MAX_POLY_DEGREE {
            (0..n - p)
                .map(|idx| {
                    let mut c = [0.0; BLOCK];
                    c[..q * d].copy_from_slice(&coeffs[idx * q * d..(idx + 1) * q * d]);
                    let mut first = [0.0; MAX_FIXED_DIM];
                    first[..d].copy_from_slice(&q0[idx * d..(idx + 1) * d]);
                    SpanPoly {
                        start: starts[idx],
                        end: ends[idx],
                        inv_h: inv_h[idx],
                        c,
                        q0: first,
                    }
                })
                .collect()
        } else {
            Vec::new()
        };
        if !spans.is_empty() {
            coeffs = Vec::new();
        }
        PolyForm {
            degree: p,
            dim: d,
            inv_h,
            coeffs,
            spans,
            q0,
            q_end,
            end: t[n],
            lookup,
        }
    }

    /// Evaluates every `u` (already wrapped / checked) into `out` (`us.len() * dim`).
    pub(crate) fn evaluate(
        &self,
        knots: &[f64],
        us: &[f64],
        out: &mut [f64],
        wrap: impl Fn(f64) -> f64,
    ) {
        #[cfg(target_arch = "x86_64")]
        if crate::force::use_avx2() {
            #[allow(unsafe_code)]
            // SAFETY: `evaluate_avx2` requires only that the CPU supports AVX2, which
            // `use_avx2` detected; its body is the same safe code as `by_kernel`.
            return unsafe { self.evaluate_avx2(knots, us, out, wrap) };
        }
        self.by_kernel(knots, us, out, wrap);
    }

    /// [`Self::by_kernel`] compiled for AVX2: the lanes of [`horner_shared`] fill one
    /// 256-bit register. No fused multiply-adds: the same bits as without AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn evaluate_avx2(&self, knots: &[f64], us: &[f64], out: &mut [f64], wrap: impl Fn(f64) -> f64) {
        self.by_kernel(knots, us, out, wrap);
    }

    /// The kernel specialised for the degree and dimension, or the general one.
    #[inline(always)]
    fn by_kernel(&self, knots: &[f64], us: &[f64], out: &mut [f64], wrap: impl Fn(f64) -> f64) {
        macro_rules! dispatch {
            ($(($p:literal, $d:literal)),*) => {
                match (self.degree, self.dim) {
                    $(($p, $d) if !self.spans.is_empty() => self.eval_fixed::<$p, $d>(us, out, &wrap),)*
                    _ => self.eval_any(knots, us, out, &wrap),
                }
            };
        }
        dispatch!(
            (1, 1),
            (1, 2),
            (1, 3),
            (1, 4),
            (2, 1),
            (2, 2),
            (2, 3),
            (2, 4),
            (3, 1),
            (3, 2),
            (3, 3),
            (3, 4)
        )
    }

    /// The span of `u`: the previous one if it still holds `u` (sorted parameters),
    /// else the bucket lookup.
    #[inline(always)]
    fn locate(&self, u: f64, last: &mut usize) -> usize {
        let i = *last;
        let sp = &self.spans[i];
        if sp.start <= u && u < sp.end {
            return i;
        }
        *last = self.lookup.find(u);
        *last
    }

    #[inline(always)]
    fn eval_fixed<const P: usize, const D: usize>(
        &self,
        us: &[f64],
        out: &mut [f64],
        wrap: &impl Fn(f64) -> f64,
    ) {
        // Sorted parameters walk from span to span; others go straight to the buckets
        // (trying the previous span first would mispredict nearly every time), a block
        // of lookups first and then their evaluations, so that the lookups' dependent
        // loads overlap instead of waiting on each point's Horner chain.
        if us.windows(2).fold(true, |acc, w| acc & (w[0] <= w[1])) {
            let mut last = self.lookup.first();
            let mut u_lanes = us.chunks_exact(LANES);
            let mut o_lanes = out.chunks_exact_mut(LANES * D);
            for (uc, oc) in (&mut u_lanes).zip(&mut o_lanes) {
                let mut w = [0.0; LANES];
                for (wl, &u) in w.iter_mut().zip(uc) {
                    *wl = wrap(u);
                }
                let sp = &self.spans[self.locate(w[0], &mut last)];
                let shared = w
                    .iter()
                    .fold(true, |ok, &x| ok & (x >= sp.start) & (x < sp.end));
                if shared {
                    horner_shared::<P, D>(sp, &w, oc);
                } else {
                    for (&u, o) in w.iter().zip(oc.chunks_exact_mut(D)) {
                        self.horner::<P, D>(self.locate(u, &mut last), u, o);
                    }
                }
            }
            let rest = o_lanes.into_remainder();
            for (&u, o) in u_lanes.remainder().iter().zip(rest.chunks_exact_mut(D)) {
                let u = wrap(u);
                self.horner::<P, D>(self.locate(u, &mut last), u, o);
            }
            return;
        }
        let mut idx = [0u32; LOOKUP_BLOCK];
        let mut w = [0.0; LOOKUP_BLOCK];
        for (ub, ob) in us
            .chunks(LOOKUP_BLOCK)
            .zip(out.chunks_mut(LOOKUP_BLOCK * D))
        {
            for ((i, wu), &u) in idx.iter_mut().zip(w.iter_mut()).zip(ub) {
                *wu = wrap(u);
                *i = self.lookup.find(*wu) as u32;
            }
            for ((&i, &u), o) in idx.iter().zip(&w).zip(ob.chunks_exact_mut(D)) {
                self.horner::<P, D>(i as usize, u, o);
            }
        }
    }

    /// The point at `u` from span `idx`'s power form, into `o`.
    #[inline(always)]
    fn horner<const P: usize, const D: usize>(&self, idx: usize, u: f64, o: &mut [f64]) {
        let sp = &self.spans[idx];
        let x = local(u, sp.start, sp.end, sp.inv_h);
        let mut acc = [0.0; D];
        acc.copy_from_slice(&sp.c[P * D..(P + 1) * D]);
        for j in (0..P).rev() {
            for (a, &c) in acc.iter_mut().zip(&sp.c[j * D..(j + 1) * D]) {
                *a = *a * x + c;
            }
        }
        o.copy_from_slice(&acc);
        // At a knot, the blossom's value (see `q0`); rare, so the branch predicts.
        if u == sp.start {
            o.copy_from_slice(&sp.q0[..D]);
        } else if u == self.end {
            o.copy_from_slice(&self.q_end);
        }
    }

    /// Any degree and dimension: the same operations as [`Self::horner`], so the same
    /// bits where both apply.
    fn eval_any(&self, knots: &[f64], us: &[f64], out: &mut [f64], wrap: &impl Fn(f64) -> f64) {
        let (p, d) = (self.degree, self.dim);
        let n = self.inv_h.len() + p;
        let mut cursor = SpanCursor::new(p, n - 1);
        for (&u, o) in us.iter().zip(out.chunks_exact_mut(d)) {
            let u = wrap(u);
            let idx = cursor.find(knots, u) - p;
            let x = local(u, knots[idx + p], knots[idx + p + 1], self.inv_h[idx]);
            if self.spans.is_empty() {
                let c = &self.coeffs[idx * (p + 1) * d..][..(p + 1) * d];
                horner_any(c, p, d, x, o);
            } else {
                horner_any(&self.spans[idx].c[..(p + 1) * d], p, d, x, o);
            }
            if u == knots[idx + p] {
                o.copy_from_slice(&self.q0[idx * d..(idx + 1) * d]);
            } else if u == self.end {
                o.copy_from_slice(&self.q_end);
            }
        }
    }
}

/// The local parameter `x = 2 (u - m) / h` of `u` on the span `[a, b]` (`m` its midpoint,
/// `inv_h = 1 / h`), as `((u - a) - (b - u)) / h`: both differences are exact for `u` on
/// the span (Sterbenz), so `x` is within a few ulps of its value, where `u - fl(m)`
/// would carry the midpoint's rounding, `|u| / h` ulps of `x`, into every point.
#[inline(always)]
fn local(u: f64, a: f64, b: f64, inv_h: f64) -> f64 {
    ((u - a) - (b - u)) * inv_h
}

/// Horner's rule on the rows `c_0 ..= c_p` (`d` values each) at `x`, into `o`.
#[inline(always)]
fn horner_any(c: &[f64], p: usize, d: usize, x: f64, o: &mut [f64]) {
    o.copy_from_slice(&c[p * d..]);
    for j in (0..p).rev() {
        for k in 0..d {
            o[k] = o[k] * x + c[j * d + k];
        }
    }
}

/// [`LANES`] points in span `sp` (sorted parameters mostly share a span): Horner on all
/// lanes at once with the span's coefficients, the same operations as
/// [`PolyForm::horner`] point by point, so the same bits.
#[inline(always)]
fn horner_shared<const P: usize, const D: usize>(sp: &SpanPoly, w: &[f64; LANES], out: &mut [f64]) {
    let mut x = [0.0; LANES];
    for (xl, &u) in x.iter_mut().zip(w) {
        *xl = local(u, sp.start, sp.end, sp.inv_h);
    }
    let mut acc = [[0.0; LANES]; D];
    for (k, a) in acc.iter_mut().enumerate() {
        *a = [sp.c[P * D + k]; LANES];
    }
    for j in (0..P).rev() {
        for (k, a) in acc.iter_mut().enumerate() {
            let c = sp.c[j * D + k];
            for (al, &xl) in a.iter_mut().zip(&x) {
                *al = *al * xl + c;
            }
        }
    }
    for (l, o) in out.chunks_exact_mut(D).enumerate() {
        for (k, ok) in o.iter_mut().enumerate() {
            *ok = acc[k][l];
        }
        // As in `PolyForm::horner` (the lanes never hold the span's end).
        if w[l] == sp.start {
            o.copy_from_slice(&sp.q0[..D]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Extrapolate, KnotVector};

    /// A deterministic pseudo-random sequence in [0, 1) (no dev-dependency needed here).
    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*seed >> 11) as f64 / (1u64 << 53) as f64
    }

    fn curve(p: usize, d: usize, seed: &mut u64) -> BSpline {
        let n = p + 6;
        let mut knots: Vec<f64> = (0..n + p + 1).map(|_| 10.0 * lcg(seed)).collect();
        knots.sort_by(f64::total_cmp);
        if p > 0 {
            knots[p + 2] = knots[p + 1]; // a repeated interior knot
        }
        let control: Vec<f64> = (0..n * d).map(|_| 4.0 * lcg(seed) - 2.0).collect();
        BSpline::new(KnotVector::new(knots).unwrap(), control, d, p).unwrap()
    }

    #[test]
    fn sorted_parameters_of_a_closed_curve_wrap_inside_a_lane_group() {
        // Sorted raw parameters over several periods: wrapped, a group of four lanes may
        // hold both sides of the seam, and must not share the first lane's span.
        let mut seed = 5;
        let points: Vec<f64> = (0..7 * 2).map(|_| lcg(&mut seed)).collect();
        let c = BSpline::closed(points, 2, 3).unwrap();
        let (a, b) = c.domain();
        let us: Vec<f64> = (0..=997)
            .map(|i| a - 2.0 * (b - a) + 5.0 * (b - a) * i as f64 / 997.0)
            .collect();
        let mut fast = vec![0.0; us.len() * 2];
        c.evaluate_into(&us, &mut fast, Extrapolate::No).unwrap();
        for (i, &u) in us.iter().enumerate() {
            let one = c.point(u).unwrap();
            for k in 0..2 {
                let (x, y) = (fast[i * 2 + k], one[k]);
                assert!((x - y).abs() <= 1e-13, "u={u}: {x} vs {y}");
            }
        }
    }

    #[test]
    fn power_form_agrees_with_de_boor() {
        let mut seed = 7;
        for p in 0..=6 {
            for d in 1..=5 {
                let c = curve(p, d, &mut seed);
                let (a, b) = c.domain();
                let mut us: Vec<f64> = (0..=300)
                    .map(|i| (a + (b - a) * i as f64 / 300.0).min(b))
                    .collect();
                us.extend(c.knots().values()[p..c.n_control() + 1].iter().copied());
                let mut fast = vec![0.0; us.len() * d];
                let mut slow = vec![0.0; us.len() * d];
                let form = PolyForm::new(&c);
                form.evaluate(c.knots().values(), &us, &mut fast, |x| x);
                c.de_boor_chunk(&us, &mut slow);
                // Both within K_p u max |P_r| of the exact value (points in [-2, 2]).
                let tol = 4.0 * (p as f64 + 1.0) * 2f64.powi(p as i32) * f64::EPSILON * 2.0;
                for (x, y) in fast.iter().zip(&slow) {
                    assert!((x - y).abs() <= tol, "p={p} d={d}: {x} vs {y}");
                }
                // The batch above is unsorted (block lookups); its sorted head walks the
                // spans instead, to the same bits.
                let mut walked = vec![0.0; 301 * d];
                form.evaluate(c.knots().values(), &us[..301], &mut walked, |x| x);
                assert_eq!(walked, fast[..301 * d], "p={p} d={d}");
                // One point at a time: the same bits again.
                for (i, &u) in us.iter().enumerate() {
                    let mut one = vec![0.0; d];
                    form.evaluate(c.knots().values(), &[u], &mut one, |x| x);
                    assert_eq!(one, fast[i * d..(i + 1) * d], "p={p} d={d} u={u}");
                }
            }
        }
    }

    #[test]
    fn power_weights_reproduce_the_bernstein_basis() {
        // sum_j w_ij x^j = B_{p,i}((1 + x) / 2), at a few x, for p <= 10.
        for p in 0..=10usize {
            let w = power_weights(p);
            for x in [-1.0, -0.5, 0.0, 0.25, 1.0] {
                let t: f64 = (1.0 + x) / 2.0;
                for i in 0..=p {
                    let want = (0..i).fold(1.0, |acc, m| acc * (p - m) as f64 / (m + 1) as f64)
                        * t.powi(i as i32)
                        * (1.0 - t).powi((p - i) as i32);
                    let got: f64 = (0..=p).map(|j| w[i * (p + 1) + j] * x.powi(j as i32)).sum();
                    assert!(
                        (got - want).abs() <= 1e-12,
                        "p={p} i={i} x={x}: {got} vs {want}"
                    );
                }
            }
        }
    }
}
