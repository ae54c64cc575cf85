//! Evaluation from each span's polynomial form, for many parameters per span.
//!
//! The notes write the uniform cubic as `P(u) = [u^3 u^2 u 1] M [p_i ..]^T` on one span;
//! generalised to any degree and knots, each non-empty span `[t_k, t_{k+1})` carries the
//! coefficients of its polynomial in the local parameter `s = (u - m_k) / h_k` about the
//! span's midpoint `m_k`, `P(u) = sum_j c_{k,j} s^j` with `c_{k,j} = P^{(j)}(m_k) h^j / j!`
//! (Taylor, the derivatives from A2.3), and a point costs one span lookup and `degree`
//! multiply-adds per coordinate (Horner). Expanding about the midpoint keeps `|s| <= 1/2`
//! on the span, which bounds the rounding of Horner's sum by `sum_j |c_j| 2^-j` instead of
//! `sum_j |c_j|` (an expansion about the span start loses up to `2^p` more near the
//! span's end). Used for low degrees, where this form is well conditioned (the tests hold
//! it to the basis path).
//!
//! Sorted parameters walk the spans, four at a time where they share one (one AVX
//! register, chosen at run time); others look their spans up in buckets, a block at a
//! time. Every path computes the same bits (no fused multiply-adds).

use super::BSpline;
use crate::basis::{derivatives_into, BasisScratch};
use crate::knots::SpanCursor;
use crate::span_lookup::SpanLookup;

/// Highest degree evaluated through the power form. Above it the power form's rounding,
/// `sum_j |c_j| 2^-j`, can exceed de Boor's `sum_i |N_i P_i|` by more than the 1e-13
/// the paths must agree to (seen for degree-4 derivative curves with short spans).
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
    mid: f64,
    inv_h: f64,
    c: [f64; BLOCK],
}

/// Per-span power-form coefficients of a curve: `coeffs[(k - p) * (p + 1) * dim + j * dim + c]`.
#[derive(Debug, Clone)]
pub(crate) struct PolyForm {
    degree: usize,
    dim: usize,
    starts: Vec<f64>,
    ends: Vec<f64>,
    inv_h: Vec<f64>,
    coeffs: Vec<f64>,
    spans: Vec<SpanPoly>,
    lookup: SpanLookup,
}

impl PolyForm {
    /// The power form of every non-empty span (empty spans get zeros and are never used).
    pub(crate) fn new(curve: &BSpline) -> PolyForm {
        let (p, d) = (curve.degree, curve.dim);
        let t = curve.knots.values();
        let n = curve.n_control();
        let q = p + 1;
        let mut starts = vec![0.0; n - p];
        let mut ends = vec![0.0; n - p];
        let mut inv_h = vec![0.0; n - p];
        let mut coeffs = vec![0.0; (n - p) * q * d];
        let mut scratch = BasisScratch::new(p);
        let mut ders = vec![0.0; q * q];
        for k in p..n {
            let h = t[k + 1] - t[k];
            let idx = k - p;
            starts[idx] = t[k];
            ends[idx] = t[k + 1];
            if h <= 0.0 {
                continue;
            }
            inv_h[idx] = 1.0 / h;
            let mid = 0.5 * (t[k] + t[k + 1]);
            derivatives_into(t, k, mid, p, p, &mut ders, &mut scratch);
            // c_j = h^j / j! * sum_r N^{(j)}_{k-p+r}(t_k) P_{k-p+r}
            let mut scale = 1.0;
            for j in 0..q {
                if j > 0 {
                    scale *= h / j as f64;
                }
                let out = &mut coeffs[(idx * q + j) * d..][..d];
                for r in 0..q {
                    let w = scale * ders[j * q + r];
                    let cp = &curve.control[(k - p + r) * d..][..d];
                    for (o, &x) in out.iter_mut().zip(cp) {
                        *o += w * x;
                    }
                }
            }
        }
        let lookup = SpanLookup::new(&starts, &ends, t[p], t[n]);
        let spans = if d <= MAX_FIXED_DIM {
            (0..n - p)
                .map(|idx| {
                    let mut c = [0.0; BLOCK];
                    c[..q * d].copy_from_slice(&coeffs[idx * q * d..(idx + 1) * q * d]);
                    SpanPoly {
                        start: starts[idx],
                        end: ends[idx],
                        mid: 0.5 * (starts[idx] + ends[idx]),
                        inv_h: inv_h[idx],
                        c,
                    }
                })
                .collect()
        } else {
            Vec::new()
        };
        PolyForm {
            degree: p,
            dim: d,
            starts,
            ends,
            inv_h,
            coeffs,
            spans,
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
        if std::arch::is_x86_feature_detected!("avx2") {
            #[allow(unsafe_code)]
            // SAFETY: `evaluate_avx2` requires only that the CPU supports AVX2, which
            // was detected just above; its body is the same safe code as `by_kernel`.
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
                    $(($p, $d) => self.eval_fixed::<$p, $d>(knots, us, out, &wrap),)*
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
            (3, 4),
            (4, 1),
            (4, 2),
            (4, 3),
            (4, 4),
            (5, 1),
            (5, 2),
            (5, 3),
            (5, 4)
        )
    }

    /// The midpoint of span `idx`, the origin of its local parameter.
    #[inline(always)]
    fn mid(&self, idx: usize) -> f64 {
        0.5 * (self.starts[idx] + self.ends[idx])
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
        _knots: &[f64],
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
        let s = (u - sp.mid) * sp.inv_h;
        let mut acc = [0.0; D];
        acc.copy_from_slice(&sp.c[P * D..(P + 1) * D]);
        for j in (0..P).rev() {
            for (a, &c) in acc.iter_mut().zip(&sp.c[j * D..(j + 1) * D]) {
                *a = *a * s + c;
            }
        }
        o.copy_from_slice(&acc);
    }

    fn eval_any(&self, knots: &[f64], us: &[f64], out: &mut [f64], wrap: &impl Fn(f64) -> f64) {
        let (p, d) = (self.degree, self.dim);
        let n = self.starts.len() + p;
        let mut cursor = SpanCursor::new(p, n - 1);
        for (&u, o) in us.iter().zip(out.chunks_exact_mut(d)) {
            let u = wrap(u);
            let idx = cursor.find(knots, u) - p;
            let s = (u - self.mid(idx)) * self.inv_h[idx];
            let c = &self.coeffs[idx * (p + 1) * d..][..(p + 1) * d];
            o.copy_from_slice(&c[p * d..]);
            for j in (0..p).rev() {
                for k in 0..d {
                    o[k] = o[k] * s + c[j * d + k];
                }
            }
        }
    }
}

/// [`LANES`] points in span `sp` (sorted parameters mostly share a span): Horner on all
/// lanes at once with the span's coefficients, the same operations as
/// [`PolyForm::horner`] point by point, so the same bits.
#[inline(always)]
fn horner_shared<const P: usize, const D: usize>(sp: &SpanPoly, w: &[f64; LANES], out: &mut [f64]) {
    let mut s = [0.0; LANES];
    for (sl, &x) in s.iter_mut().zip(w) {
        *sl = (x - sp.mid) * sp.inv_h;
    }
    let mut acc = [[0.0; LANES]; D];
    for (k, a) in acc.iter_mut().enumerate() {
        *a = [sp.c[P * D + k]; LANES];
    }
    for j in (0..P).rev() {
        for (k, a) in acc.iter_mut().enumerate() {
            let c = sp.c[j * D + k];
            for (al, &sl) in a.iter_mut().zip(&s) {
                *al = *al * sl + c;
            }
        }
    }
    for (l, o) in out.chunks_exact_mut(D).enumerate() {
        for (k, ok) in o.iter_mut().enumerate() {
            *ok = acc[k][l];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::KnotVector;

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
        knots[p + 2] = knots[p + 1]; // a repeated interior knot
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
        c.evaluate_into(&us, &mut fast, false).unwrap();
        for (i, &u) in us.iter().enumerate() {
            let one = c.point(u).unwrap();
            for k in 0..2 {
                let (x, y) = (fast[i * 2 + k], one[k]);
                assert!((x - y).abs() <= 1e-13, "u={u}: {x} vs {y}");
            }
        }
    }

    #[test]
    fn power_form_agrees_with_the_basis_path() {
        let mut seed = 7;
        for p in 1..=MAX_POLY_DEGREE {
            for d in 1..=5 {
                let c = curve(p, d, &mut seed);
                let (a, b) = c.domain();
                let mut us: Vec<f64> = (0..=300)
                    .map(|i| (a + (b - a) * i as f64 / 300.0).min(b))
                    .collect();
                us.extend(c.knots().values()[p..c.n_control() + 1].iter().copied());
                let mut fast = vec![0.0; us.len() * d];
                let mut slow = vec![0.0; us.len() * d];
                PolyForm::new(&c).evaluate(c.knots().values(), &us, &mut fast, |x| x);
                c.evaluate_chunk(&us, &mut slow);
                for (x, y) in fast.iter().zip(&slow) {
                    assert!((x - y).abs() <= 1e-13 * 2.0, "p={p} d={d}: {x} vs {y}");
                }
                // The batch above is unsorted (block lookups); its sorted head walks the
                // spans instead, to the same bits.
                let mut walked = vec![0.0; 301 * d];
                PolyForm::new(&c).evaluate(c.knots().values(), &us[..301], &mut walked, |x| x);
                assert_eq!(walked, fast[..301 * d], "p={p} d={d}");
                let order = p.min(3);
                let mut fd = vec![0.0; (order + 1) * us.len() * d];
                c.derivatives_into(&us, order, &mut fd, false).unwrap();
                let mut sd = vec![0.0; (order + 1) * us.len() * d];
                let mut open = c.clone();
                open.periodic = false;
                // The basis path (A3.2) as reference: force it with a tiny batch each.
                for (i, &u) in us.iter().enumerate() {
                    let mut one = vec![0.0; (order + 1) * d];
                    open.derivatives_into(&[u], order, &mut one, false).unwrap();
                    for k in 0..=order {
                        sd[(k * us.len() + i) * d..][..d].copy_from_slice(&one[k * d..][..d]);
                    }
                }
                for (k, (x, y)) in fd.iter().zip(&sd).enumerate() {
                    let scale = 1.0 + y.abs();
                    assert!(
                        (x - y).abs() <= 1e-11 * scale,
                        "p={p} d={d} #{k}: {x} vs {y}"
                    );
                }
            }
        }
    }
}
