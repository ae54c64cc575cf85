//! Evaluation of higher degrees span by span in Bernstein form.
//!
//! Above [`super::fast::MAX_POLY_DEGREE`] the power form loses accuracy, so each non-empty
//! span keeps its Bezier control points `Q_i` instead (each a blossom of the curve,
//! [`super::fast::span_bernstein`]: convex combinations of control points) and a point
//! is evaluated by Horner on the scaled Bernstein form (Schumaker & Volk, "Efficient
//! evaluation of multivariate polynomials", CAGD 3 (1986)): `O(degree)` per coordinate,
//! every term a positive multiple of a control point, so the rounding stays `O(p)` ulps
//! of `sum_i B_i |Q_i|`, as de Boor's does (docs/accuracy.md).
//!
//! The rows are `2^-p C(p, i) Q_i` and the sum is scaled back by `(2 max(s, 1 - s))^p`:
//! powers of two change no rounding, and `2^-p C(p, i) <= 1` keeps every partial sum
//! within `max |Q_i|`, so coordinates near the largest floats do not overflow.

use super::fast::{span_bernstein, span_table};
use super::BSpline;
use crate::bezier::ipow;
use crate::span_lookup::SpanLookup;

/// Highest degree evaluated this way (de Boor above it: the binomials of the scaled
/// form stay small and exact).
pub(crate) const MAX_SEGMENT_DEGREE: usize = 24;

/// Per-span scaled Bezier control points `2^-p C(p, i) Q_i` of a curve.
#[derive(Debug)]
pub(crate) struct SegmentForm {
    degree: usize,
    dim: usize,
    starts: Vec<f64>,
    inv_h: Vec<f64>,
    scaled: Vec<f64>,
    lookup: SpanLookup,
}

impl SegmentForm {
    /// The Bernstein form of every non-empty span of the domain (empty spans get
    /// zeros and are never used).
    pub(crate) fn new(curve: &BSpline) -> SegmentForm {
        let (p, d) = (curve.degree, curve.dim);
        let t = curve.knots.values();
        let n = curve.n_control();
        let q = p + 1;
        let (starts, ends, inv_h) = span_table(t, p, n);
        // 2^-p C(p, i): an integer below 2^53 times a power of two, exact.
        let half_p = 0.5f64.powi(p as i32);
        let weights: Vec<f64> = (0..=p)
            .scan(1.0, |c, i| {
                if i > 0 {
                    *c = *c * (p + 1 - i) as f64 / i as f64;
                }
                Some(*c * half_p)
            })
            .collect();
        let mut scaled = vec![0.0; (n - p) * q * d];
        let mut work = vec![0.0; q * d];
        for k in p..n {
            if t[k + 1] <= t[k] {
                continue;
            }
            let block = &mut scaled[(k - p) * q * d..(k - p + 1) * q * d];
            span_bernstein(curve, k, block, &mut work);
            for (row, &w) in block.chunks_exact_mut(d).zip(&weights) {
                row.iter_mut().for_each(|x| *x *= w);
            }
        }
        let lookup = SpanLookup::new(&starts, &ends, t[p], t[n]);
        SegmentForm {
            degree: p,
            dim: d,
            starts,
            inv_h,
            scaled,
            lookup,
        }
    }

    /// Evaluates every `u` (already wrapped / checked) into `out` (`us.len() * dim`).
    pub(crate) fn evaluate(&self, us: &[f64], out: &mut [f64], wrap: impl Fn(f64) -> f64) {
        match self.dim {
            1 => self.eval_dim::<1>(us, out, &wrap),
            2 => self.eval_dim::<2>(us, out, &wrap),
            3 => self.eval_dim::<3>(us, out, &wrap),
            4 => self.eval_dim::<4>(us, out, &wrap),
            _ => self.eval_any(us, out, &wrap),
        }
    }

    /// The local parameter of `u` in its span and where that span's rows start.
    #[inline(always)]
    fn locate(&self, u: f64) -> (f64, usize) {
        let idx = self.lookup.find(u);
        (
            (u - self.starts[idx]) * self.inv_h[idx],
            idx * (self.degree + 1) * self.dim,
        )
    }

    /// [`Self::evaluate`] for `D` coordinates. Horner in `s / (1 - s)` from the last
    /// row, or in `(1 - s) / s` from the first: the ratio by min/max and the direction
    /// by a select, so that parameters in random order meet no unpredictable branch.
    #[inline(always)]
    fn eval_dim<const D: usize>(&self, us: &[f64], out: &mut [f64], wrap: &impl Fn(f64) -> f64) {
        let p = self.degree;
        for (&u, o) in us.iter().zip(out.chunks_exact_mut(D)) {
            let (s, base) = self.locate(wrap(u));
            let rows = &self.scaled[base..base + (p + 1) * D];
            let (ratio, scale, mut i, step) = ratios(s, p);
            let mut acc = [0.0; D];
            acc.copy_from_slice(&rows[i * D..(i + 1) * D]);
            for _ in 0..p {
                i = i.wrapping_add_signed(step);
                for (a, &r) in acc.iter_mut().zip(&rows[i * D..(i + 1) * D]) {
                    *a = *a * ratio + r;
                }
            }
            for (oc, a) in o.iter_mut().zip(acc) {
                *oc = a * scale;
            }
        }
    }

    /// [`Self::eval_dim`] for any dimension.
    fn eval_any(&self, us: &[f64], out: &mut [f64], wrap: &impl Fn(f64) -> f64) {
        let (p, d) = (self.degree, self.dim);
        for (&u, o) in us.iter().zip(out.chunks_exact_mut(d)) {
            let (s, base) = self.locate(wrap(u));
            let rows = &self.scaled[base..base + (p + 1) * d];
            let (ratio, scale, mut i, step) = ratios(s, p);
            o.copy_from_slice(&rows[i * d..(i + 1) * d]);
            for _ in 0..p {
                i = i.wrapping_add_signed(step);
                for (oc, &r) in o.iter_mut().zip(&rows[i * d..(i + 1) * d]) {
                    *oc = *oc * ratio + r;
                }
            }
            for oc in o.iter_mut() {
                *oc *= scale;
            }
        }
    }
}

/// For local parameter `s` in `[0, 1]`: Horner's ratio (at most 1), the power that
/// scales the sum (times `2^p`, undoing the rows' `2^-p`), the first row and the step between rows (Schumaker & Volk, as in
/// `crate::bezier`): `s / (1 - s)` from row `p` down for `s <= 1/2`, `(1 - s) / s` from
/// row 0 up above.
#[inline(always)]
fn ratios(s: f64, p: usize) -> (f64, f64, usize, isize) {
    let t = 1.0 - s;
    let (num, den) = (s.min(t), s.max(t));
    let upper = s > 0.5;
    let first = if upper { 0 } else { p };
    let step = if upper { 1 } else { -1 };
    (num / den, ipow(2.0 * den, p), first, step)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::KnotVector;

    #[test]
    fn agrees_with_de_boor() {
        let mut seed = 11u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for p in [4usize, 5, 7, 10] {
            for d in [1usize, 2, 3, 5] {
                let n = p + 8;
                let mut knots: Vec<f64> = (0..n + p + 1).map(|_| 10.0 * next()).collect();
                knots.sort_by(f64::total_cmp);
                knots[p + 3] = knots[p + 2];
                let control: Vec<f64> = (0..n * d).map(|_| 4.0 * next() - 2.0).collect();
                let c = BSpline::new(KnotVector::new(knots).unwrap(), control, d, p).unwrap();
                let (a, b) = c.domain();
                let mut us: Vec<f64> = (0..=400)
                    .map(|i| (a + (b - a) * i as f64 / 400.0).min(b))
                    .collect();
                us.extend_from_slice(&c.knots().values()[p..=n]);
                let mut fast = vec![0.0; us.len() * d];
                SegmentForm::new(&c).evaluate(&us, &mut fast, |x| x);
                let mut slow = vec![0.0; us.len() * d];
                c.de_boor_chunk(&us, &mut slow);
                // Both round to O(p) ulps of sum |N_i P_i| <= 2 (points in [-2, 2]).
                let tol = 8.0 * (p as f64 + 1.0) * f64::EPSILON * 2.0;
                for (x, y) in fast.iter().zip(&slow) {
                    assert!((x - y).abs() <= tol, "p={p} d={d}: {x} vs {y}");
                }
            }
        }
    }
}
