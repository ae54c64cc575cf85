//! Evaluation of B-spline curves at many parameters.
//!
//! Points: `P(u) = sum_{j=0..p} N_{span-p+j,p}(u) p_{span-p+j}` with the non-zero
//! basis functions of A2.2 (The NURBS Book, A3.1, p. 82). Derivatives: A3.2 (p. 93)
//! with the basis derivatives of A2.3. Sorted parameters walk the spans
//! ([`SpanCursor`]); nothing is allocated per point; above [`PARALLEL_MIN`] points the
//! work is split across rayon's threads, each chunk with its own work space, so the
//! results do not depend on the number of threads.

use rayon::prelude::*;

use super::fast::{PolyForm, MAX_POLY_DEGREE};
use super::segments::{SegmentForm, MAX_SEGMENT_DEGREE};
use super::BSpline;
use crate::basis::{
    check_finite, check_len, check_params, derivatives_into, nonzero_into, BasisScratch,
};
use crate::error::Result;
use crate::knots::SpanCursor;

/// Number of points from which evaluation runs on several threads.
pub const PARALLEL_MIN: usize = 1 << 14;
/// Points per parallel task.
const CHUNK: usize = 1 << 12;

/// The de Boor net at one parameter: every level of de Boor's algorithm, from the
/// `degree + 1` control points of the span down to the point (the B-spline
/// counterpart of de Casteljau's levels).
#[derive(Debug, Clone, PartialEq)]
pub struct DeBoorNet {
    /// The span `[knots[span], knots[span + 1])` that holds `u`.
    pub span: usize,
    /// The parameter, after wrapping for a closed curve.
    pub u: f64,
    /// Level `r` holds `degree + 1 - r` points, flat row-major.
    pub levels: Vec<Vec<f64>>,
}

impl BSpline {
    /// The point at `u` (in the domain).
    pub fn point(&self, u: f64) -> Result<Vec<f64>> {
        let mut out = vec![0.0; self.dim];
        self.evaluate_into(&[u], &mut out, false)?;
        Ok(out)
    }

    /// Maps each parameter to the one evaluated: wrapped for a closed curve, else
    /// checked against the domain (unless `extrapolate`).
    fn check_parameters(&self, us: &[f64], extrapolate: bool) -> Result<()> {
        if extrapolate || self.periodic {
            return check_finite(us);
        }
        let (a, b) = self.domain();
        check_params(us, a, b)
    }

    /// `u` wrapped into the domain for a closed curve, else unchanged.
    #[inline]
    fn wrap(&self, u: f64) -> f64 {
        if !self.periodic {
            return u;
        }
        // The end of the period evaluates in the last span (the same point as the start
        // for degree >= 1, and no point of the curve then depends on a control point
        // whose support it is outside of); a degree-0 closed curve jumps there, so its
        // end is its start again.
        let (a, b) = self.domain();
        if a <= u && u <= b {
            return if u == b && self.degree == 0 { a } else { u };
        }
        let w = a + (u - a).rem_euclid(b - a);
        if w < b {
            w
        } else {
            a
        }
    }

    fn cursor(&self) -> SpanCursor {
        SpanCursor::new(self.degree, self.n_control() - 1)
    }

    /// Evaluates at every `u` into `out` (`us.len() * dim`, row-major). Outside the
    /// domain is an error unless `extrapolate` (the end spans' polynomials continue);
    /// a closed curve wraps any `u`. On error `out` is untouched.
    pub fn evaluate_into(&self, us: &[f64], out: &mut [f64], extrapolate: bool) -> Result<()> {
        self.check_parameters(us, extrapolate)
            .map_err(|e| e.offering_extrapolation(true))?;
        check_len("out", out.len(), us.len() * self.dim)?;
        let d = self.dim;
        if self.use_poly_form(us.len()) {
            let form = PolyForm::new(self);
            let t = self.knots.values();
            let run = |u: &[f64], o: &mut [f64]| form.evaluate(t, u, o, |x| self.wrap(x));
            for_chunks(us, out, d, run);
        } else if self.use_segment_form(us.len()) && !(extrapolate && self.any_outside(us)) {
            // (Far outside its span the scaled Bernstein form loses the accuracy that de
            // Boor's extrapolation keeps, so extrapolated batches take the basis path.)
            let form = SegmentForm::new(self)?;
            for_chunks(us, out, d, |u, o| form.evaluate(u, o, |x| self.wrap(x)));
        } else {
            for_chunks(us, out, d, |u, o| self.evaluate_chunk(u, o));
        }
        Ok(())
    }

    /// Whether some parameter lies outside the domain (a closed curve wraps them all in).
    fn any_outside(&self, us: &[f64]) -> bool {
        let (a, b) = self.domain();
        !self.periodic && !us.iter().fold(true, |acc, &u| acc & (u >= a) & (u <= b))
    }

    /// Whether evaluating `m` points goes span by span in Bernstein form: the degrees
    /// above the power form's, with enough points per span to pay for the decomposition.
    fn use_segment_form(&self, m: usize) -> bool {
        self.degree > MAX_POLY_DEGREE
            && self.degree <= MAX_SEGMENT_DEGREE
            && m >= 4 * (self.n_control() - self.degree)
    }

    /// Whether evaluating `m` points goes through the per-span power form: low degree
    /// (well conditioned) and enough points per span to pay for the set-up.
    fn use_poly_form(&self, m: usize) -> bool {
        self.degree >= 1
            && self.degree <= MAX_POLY_DEGREE
            && m >= 4 * (self.n_control() - self.degree)
    }

    pub(super) fn evaluate_chunk(&self, us: &[f64], out: &mut [f64]) {
        let (p, d) = (self.degree, self.dim);
        let t = self.knots.values();
        let mut scratch = BasisScratch::new(p);
        let mut n = vec![0.0; p + 1];
        let mut cursor = self.cursor();
        for (&u, o) in us.iter().zip(out.chunks_exact_mut(d)) {
            let u = self.wrap(u);
            let span = cursor.find(t, u);
            nonzero_into(t, span, u, p, &mut n, &mut scratch);
            o.fill(0.0);
            let base = (span - p) * d;
            for (j, &nj) in n.iter().enumerate() {
                let cp = &self.control[base + j * d..][..d];
                for (oc, &pc) in o.iter_mut().zip(cp) {
                    *oc += nj * pc;
                }
            }
        }
    }

    /// Points and derivatives up to `order` at every `u` in one pass (A3.2), into `out`
    /// laid out `(order + 1, us.len(), dim)`: `out[k]` holds the `k`-th derivatives.
    /// Derivatives above the degree are zero.
    pub fn derivatives_into(
        &self,
        us: &[f64],
        order: usize,
        out: &mut [f64],
        extrapolate: bool,
    ) -> Result<()> {
        self.check_parameters(us, extrapolate)
            .map_err(|e| e.offering_extrapolation(true))?;
        check_len("out", out.len(), (order + 1) * us.len() * self.dim)?;
        if self.use_poly_form(us.len()) && !us.is_empty() {
            return self.poly_derivatives(us, order, out);
        }
        let (p, d, m) = (self.degree, self.dim, us.len());
        let q = p + 1;
        let t = self.knots.values();
        let mut scratch = BasisScratch::new(p);
        let mut ders = vec![0.0; (order + 1) * q];
        let mut cursor = self.cursor();
        out.fill(0.0);
        for (row, &u) in us.iter().enumerate() {
            let u = self.wrap(u);
            let span = cursor.find(t, u);
            derivatives_into(t, span, u, p, order.min(p), &mut ders, &mut scratch);
            let base = (span - p) * d;
            for k in 0..=order.min(p) {
                let o = &mut out[(k * m + row) * d..][..d];
                for j in 0..q {
                    let njk = ders[k * q + j];
                    let cp = &self.control[base + j * d..][..d];
                    for (oc, &pc) in o.iter_mut().zip(cp) {
                        *oc += njk * pc;
                    }
                }
            }
        }
        Ok(())
    }

    /// [`Self::derivatives_into`] for many parameters: the `k`-th derivatives are the
    /// values of the derivative curve `P^(k)` (The NURBS Book, eq. (3.8)), each evaluated
    /// by the fast path into its slab of `out`.
    fn poly_derivatives(&self, us: &[f64], order: usize, out: &mut [f64]) -> Result<()> {
        let (m, d) = (us.len(), self.dim);
        let top = order.min(self.degree);
        out[(top + 1) * m * d..].fill(0.0);
        let mut curve = self.clone();
        for (k, slab) in out[..(top + 1) * m * d].chunks_mut(m * d).enumerate() {
            if k > 0 {
                curve = curve.derivative(1)?;
            }
            // The parameters are checked (or may extrapolate) already.
            curve.evaluate_into(us, slab, true)?;
        }
        Ok(())
    }

    /// Every level of de Boor's algorithm at `u` (The NURBS Book, eq. (5.8) applied
    /// `degree` times, as in Fig. 5.5): `P_{i,r} = (1 - a) P_{i-1,r-1} + a P_{i,r-1}`
    /// with `a = (u - t_i) / (t_{i+p+1-r} - t_i)`, `i = span-p+r ..= span`.
    pub fn de_boor(&self, u: f64) -> Result<DeBoorNet> {
        self.check_parameters(&[u], false)?;
        let u = self.wrap(u);
        let (p, d) = (self.degree, self.dim);
        let t = self.knots.values();
        let span = self.cursor().find(t, u);
        let first = span - p;
        let mut levels = vec![self.control[first * d..(span + 1) * d].to_vec()];
        for r in 1..=p {
            let prev = &levels[r - 1];
            let mut next = Vec::with_capacity((p + 1 - r) * d);
            for i in (first + r)..=span {
                let a = (u - t[i]) / (t[i + p + 1 - r] - t[i]);
                let (lo, hi) = (i - first - r, i - first - r + 1);
                for c in 0..d {
                    next.push((1.0 - a) * prev[lo * d + c] + a * prev[hi * d + c]);
                }
            }
            levels.push(next);
        }
        Ok(DeBoorNet { span, u, levels })
    }
}

/// Runs `work` over matching chunks of parameters and outputs (`width` values per
/// parameter), on the configured threads from [`PARALLEL_MIN`] parameters on. The chunks
/// are fixed, so the results do not depend on the number of threads.
pub(crate) fn for_chunks(
    us: &[f64],
    out: &mut [f64],
    width: usize,
    work: impl Fn(&[f64], &mut [f64]) + Sync,
) {
    if us.len() >= PARALLEL_MIN {
        crate::threads::install(|| {
            us.par_chunks(CHUNK)
                .zip(out.par_chunks_mut(CHUNK * width))
                .for_each(|(u, o)| work(u, o))
        });
    } else {
        work(us, out);
    }
}

#[cfg(test)]
mod tests {
    use crate::{BSpline, KnotVector};

    #[test]
    fn notes_degree_one_exercise() {
        // Notes, exercise: knots (0,0,1,2,3,3): P(u) = (2-u) p1 + (u-1) p2 on [1,2].
        let kv = KnotVector::new(vec![0., 0., 1., 2., 3., 3.]).unwrap();
        let c = BSpline::new(kv, vec![0., 10., 20., 30.], 1, 1).unwrap();
        assert_eq!(c.point(1.25).unwrap(), vec![0.75 * 10.0 + 0.25 * 20.0]);
        assert_eq!(c.point(3.0).unwrap(), vec![30.0]);
    }

    #[test]
    fn de_boor_net_ends_at_the_point() {
        let c = BSpline::clamped(vec![0., 0., 1., 2., 3., 2., 4., 0., 5., 1.], 2, 3, None).unwrap();
        let net = c.de_boor(0.7).unwrap();
        assert_eq!(net.levels.len(), 4);
        let p = c.point(0.7).unwrap();
        let last = &net.levels[3];
        assert!((last[0] - p[0]).abs() < 1e-14 && (last[1] - p[1]).abs() < 1e-14);
    }

    #[test]
    fn closed_curve_wraps() {
        let c = BSpline::closed(vec![0., 0., 1., 0., 1., 1., 0., 1.], 2, 3).unwrap();
        assert_eq!(c.domain(), (0.0, 4.0));
        let a = c.point(0.5).unwrap();
        let mut b = vec![0.0; 2];
        c.evaluate_into(&[4.5], &mut b, false).unwrap();
        assert!((a[0] - b[0]).abs() < 1e-15 && (a[1] - b[1]).abs() < 1e-15);
        // P(0) = (p_{n-2} + 4 p_{n-1} + p_n) / 6 = (p1 + 4 p2 + p3) / 6.
        let p0 = c.point(0.0).unwrap();
        assert!((p0[0] - 5.0 / 6.0).abs() < 1e-15 && (p0[1] - 5.0 / 6.0).abs() < 1e-15);
    }
}
