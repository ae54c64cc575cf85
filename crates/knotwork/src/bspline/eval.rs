//! Evaluation of B-spline curves at many parameters.
//!
//! Points: `P(u) = sum_{j=0..p} N_{span-p+j,p}(u) p_{span-p+j}`, by one of three kernels
//! chosen by the curve's degree and by whether `u` lies in the domain, never by how many
//! parameters a call holds or in what order (one parameter, one answer):
//!
//! | degree | in the domain | outside (extrapolation) |
//! |---|---|---|
//! | 0, 1 | de Boor | de Boor |
//! | 2, 3 | power form ([`super::fast`]) | power form |
//! | 4 ..= 24 | Bernstein form ([`super::segments`]) | de Boor |
//! | above | de Boor | de Boor |
//!
//! De Boor's algorithm (The NURBS Book, eq. (5.8); A3.1 by knot insertion) is the
//! reference the two per-span forms are held to. The per-span forms are built once per
//! curve, when first needed ([`Forms`]), so one point and a million take the same
//! kernel. Derivatives of order `k` are the values of the derivative curve `P^(k)` (The
//! NURBS Book, eq. (3.8)), kept the same way, evaluated by the kernel of its degree.
//! Above [`PARALLEL_MIN`] points the work is split across the configured threads in fixed
//! chunks; each point's arithmetic is the same in any chunk, so the results do not
//! depend on the number of threads. `docs/accuracy.md` gives each kernel's bound.

use std::sync::OnceLock;

use super::fast::{PolyForm, MAX_POLY_DEGREE};
use super::segments::{SegmentForm, MAX_SEGMENT_DEGREE};
use super::BSpline;
use crate::basis::{check_finite, check_len, check_params};
use crate::error::{Error, Result};
use crate::force::Kernel;
use crate::knots::SpanCursor;
use crate::options::Extrapolate;
use crate::wide::{Real, Wide};

/// Number of points from which evaluation runs on several threads.
pub const PARALLEL_MIN: usize = 1 << 14;
/// Points per parallel task.
const CHUNK: usize = 1 << 12;

/// What a curve derives for evaluation, built on first use and kept (thread-safely):
/// its per-span power and Bernstein forms and its first derivative curve (which keeps
/// its own). Derived data only: a clone starts empty (it may be edited before it is
/// evaluated), two curves compare equal whatever their caches hold, and nothing of it
/// is serialised.
#[derive(Default)]
pub(crate) struct Forms {
    power: OnceLock<PolyForm>,
    bernstein: OnceLock<SegmentForm>,
    derivative: OnceLock<Box<BSpline>>,
}

impl Clone for Forms {
    fn clone(&self) -> Self {
        Forms::default()
    }
}

impl PartialEq for Forms {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for Forms {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Forms")
    }
}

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

/// The kernel that evaluates a curve's points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Choice {
    Power,
    /// The Bernstein form; with `de_boor_outside`, de Boor for parameters outside the
    /// domain (the scaled Bernstein form's ratio loses accuracy far from its span).
    Bernstein {
        de_boor_outside: bool,
    },
    DeBoor,
}

impl BSpline {
    /// The point at `u` (in the domain).
    pub fn point(&self, u: f64) -> Result<Vec<f64>> {
        let mut out = vec![0.0; self.dim];
        self.evaluate_into(&[u], &mut out, Extrapolate::No)?;
        Ok(out)
    }

    /// Maps each parameter to the one evaluated: wrapped for a closed curve, else
    /// checked against the domain (unless `extrapolate`).
    fn check_parameters(&self, us: &[f64], extrapolate: Extrapolate) -> Result<()> {
        if extrapolate.is_yes() || self.periodic {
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
    /// domain is an error unless `ex` is [`Extrapolate::Yes`] (the end spans' polynomials continue);
    /// a closed curve wraps any `u`. On error `out` is untouched.
    pub fn evaluate_into(&self, us: &[f64], out: &mut [f64], ex: Extrapolate) -> Result<()> {
        self.check_parameters(us, ex)
            .map_err(Error::offering_extrapolation)?;
        check_len("out", out.len(), us.len() * self.dim)?;
        for_chunks(us, out, self.dim, |u, o| {
            self.evaluate_chunk(u, o);
            self.overflowed(u, 0, o);
        });
        Ok(())
    }

    /// The kernel for this curve: the one forced (`crate::force`), else by degree.
    fn choice(&self) -> Choice {
        match crate::force::kernel() {
            Kernel::Power => Choice::Power,
            Kernel::Bernstein => Choice::Bernstein {
                de_boor_outside: false,
            },
            Kernel::DeBoor => Choice::DeBoor,
            // Degrees 0 and 1: de Boor is one copy or one division of a segment, exact
            // where it can be (a line's `P(u) = u` evaluates to `u`); the power form's
            // Horner about the midpoint would round it.
            Kernel::Auto if self.degree <= 1 => Choice::DeBoor,
            Kernel::Auto if self.degree <= MAX_POLY_DEGREE => Choice::Power,
            Kernel::Auto if self.degree <= MAX_SEGMENT_DEGREE => Choice::Bernstein {
                de_boor_outside: true,
            },
            Kernel::Auto => Choice::DeBoor,
        }
    }

    /// The per-span power form, built on first use.
    fn power_form(&self) -> &PolyForm {
        self.forms.power.get_or_init(|| PolyForm::new(self))
    }

    /// The per-span Bernstein form, built on first use.
    fn bernstein_form(&self) -> &SegmentForm {
        self.forms.bernstein.get_or_init(|| SegmentForm::new(self))
    }

    /// The first derivative curve, built on first use.
    fn derived(&self) -> Result<&BSpline> {
        if let Some(d) = self.forms.derivative.get() {
            return Ok(d);
        }
        let d = Box::new(self.derivative(1)?);
        // Another thread may have set it meanwhile: the same curve, so either will do.
        Ok(self.forms.derivative.get_or_init(|| d))
    }

    /// Evaluates checked parameters into `out` by [`Self::choice`]'s kernel.
    pub(super) fn evaluate_chunk(&self, us: &[f64], out: &mut [f64]) {
        let t = self.knots.values();
        match self.choice() {
            Choice::Power => self.power_form().evaluate(t, us, out, |x| self.wrap(x)),
            Choice::Bernstein { de_boor_outside } => {
                self.bernstein_form().evaluate(us, out, |x| self.wrap(x));
                if de_boor_outside && !self.periodic {
                    self.de_boor_outside(us, out);
                }
            }
            Choice::DeBoor => self.de_boor_chunk(us, out),
        }
    }

    /// Re-evaluates by de Boor the parameters that lie outside the domain.
    fn de_boor_outside(&self, us: &[f64], out: &mut [f64]) {
        let (a, b) = self.domain();
        let d = self.dim;
        if us.iter().fold(true, |acc, &u| acc & (u >= a) & (u <= b)) {
            return;
        }
        let mut work = vec![0.0; (self.degree + 1) * d];
        let mut cursor = self.cursor();
        for (&u, o) in us.iter().zip(out.chunks_exact_mut(d)) {
            if !(a <= u && u <= b) {
                self.de_boor_point(&mut cursor, u, &mut work, o);
            }
        }
    }

    /// De Boor's algorithm at every (wrapped) parameter.
    pub(super) fn de_boor_chunk(&self, us: &[f64], out: &mut [f64]) {
        let d = self.dim;
        let mut work = vec![0.0; (self.degree + 1) * d];
        let mut cursor = self.cursor();
        for (&u, o) in us.iter().zip(out.chunks_exact_mut(d)) {
            self.de_boor_point(&mut cursor, self.wrap(u), &mut work, o);
        }
    }

    /// The point at `u` by de Boor's algorithm (The NURBS Book, eq. (5.8) applied
    /// `degree` times): `d_j <- (1 - a) d_{j-1} + a d_j` with `a = (u - t_i) /
    /// (t_{i+p+1-r} - t_i)`. In the domain every `a` lies in `[0, 1]` (convex
    /// combinations: the rounding is `O(p)` ulps of `sum_i |N_i P_i|`); outside, the
    /// knot differences are taken from the knots themselves, never as `(t - u) + (u -
    /// t')`, which cancels when `|u|` is far beyond the knots.
    #[inline]
    fn de_boor_point(&self, cursor: &mut SpanCursor, u: f64, work: &mut [f64], o: &mut [f64]) {
        let (p, d) = (self.degree, self.dim);
        let t = self.knots.values();
        let span = cursor.find(t, u);
        let first = span - p;
        work.copy_from_slice(&self.control[first * d..(span + 1) * d]);
        for r in 1..=p {
            for j in (r..=p).rev() {
                let i = first + j;
                let a = (u - t[i]) / (t[i + p + 1 - r] - t[i]);
                for c in 0..d {
                    work[j * d + c] = (1.0 - a) * work[(j - 1) * d + c] + a * work[j * d + c];
                }
            }
        }
        o.copy_from_slice(&work[p * d..]);
    }

    /// Points and derivatives up to `nu` at every `u`, into `out` laid out
    /// `(nu + 1, us.len(), dim)`: `out[k]` holds the `k`-th derivatives, the values
    /// of the derivative curve `P^(k)` (The NURBS Book, eq. (3.8); kept once built),
    /// each by the kernel of its degree. Derivatives above the degree are zero.
    pub fn derivatives_into(
        &self,
        us: &[f64],
        nu: usize,
        out: &mut [f64],
        extrapolate: Extrapolate,
    ) -> Result<()> {
        self.check_parameters(us, extrapolate)
            .map_err(Error::offering_extrapolation)?;
        check_len("out", out.len(), (nu + 1) * us.len() * self.dim)?;
        let (m, d) = (us.len(), self.dim);
        if m == 0 {
            return Ok(());
        }
        let top = nu.min(self.degree);
        // Every derivative curve that `f64` holds (the others' control points overflow:
        // knots 1e-200 apart, or coordinates near 1e300).
        let mut curves = vec![self];
        while curves.len() <= top {
            match curves[curves.len() - 1].derived() {
                Ok(next) => curves.push(next),
                Err(_) => break,
            }
        }
        out[(top + 1) * m * d..].fill(0.0);
        for (k, slab) in out.chunks_mut(m * d).take(top + 1).enumerate() {
            match curves.get(k) {
                Some(curve) => for_chunks(us, slab, d, |u, o| {
                    curve.evaluate_chunk(u, o);
                    self.overflowed(u, k, o);
                }),
                // No `f64` derivative curve: every point by the `Wide` path.
                None => for_chunks(us, slab, d, |u, o| {
                    o.fill(f64::NAN);
                    self.overflowed(u, k, o);
                }),
            }
        }
        Ok(())
    }

    /// Computes again, in [`Wide`] arithmetic, the `k`-th derivative at each parameter
    /// whose `f64` value (in `out`, `dim` per parameter) is not finite: `±inf` where the
    /// exact value overflows `f64`, never `inf - inf = NaN`; the same computation
    /// whichever kernel overflowed, so the answer is the same on every path
    /// (docs/accuracy.md, "Overflow").
    fn overflowed(&self, us: &[f64], k: usize, out: &mut [f64]) {
        for (&u, o) in us.iter().zip(out.chunks_exact_mut(self.dim)) {
            if !o.iter().all(|x| x.is_finite()) {
                for (o, w) in o.iter_mut().zip(self.wide_derivative(u, k)) {
                    *o = w.to_f64();
                }
            }
        }
    }

    /// The `k`-th derivative at `u` (wrapped for a closed curve) in [`Wide`]
    /// arithmetic: the span's control points of the derivative curve by eq. (3.8) (The
    /// NURBS Book, A3.3), then de Boor's algorithm of degree `p - k` on them (eq. (5.8),
    /// as [`Self::de_boor_point`]). Every denominator is a knot difference that covers
    /// the span: positive.
    pub(crate) fn wide_derivative(&self, u: f64, k: usize) -> Vec<Wide> {
        let (p, d) = (self.degree, self.dim);
        if k > p {
            return vec![Wide::of(0.0); d];
        }
        let u = self.wrap(u);
        let knots = self.knots.values();
        let t = |i: usize| Wide::of(knots[i]);
        let span = self.cursor().find(knots, u);
        let first = span - p;
        let control = &self.control[first * d..(span + 1) * d];
        let mut work: Vec<Wide> = control.iter().map(|&x| Wide::of(x)).collect();
        for j in 1..=k {
            let scale = Wide::of((p - j + 1) as f64);
            for i in 0..=p - j {
                let den = t(first + i + p + 1) - t(first + i + j);
                for c in 0..d {
                    work[i * d + c] = scale * (work[(i + 1) * d + c] - work[i * d + c]) / den;
                }
            }
        }
        // De Boor on the derivative's knots `tau_i = t_{i+k}`, degree q, same `first`.
        let (q, u, one) = (p - k, Wide::of(u), Wide::of(1.0));
        for r in 1..=q {
            for j in (r..=q).rev() {
                let lo = t(first + j + k);
                let a = (u - lo) / (t(first + j + q + 1 - r + k) - lo);
                for c in 0..d {
                    work[j * d + c] = (one - a) * work[(j - 1) * d + c] + a * work[j * d + c];
                }
            }
        }
        work.split_off(q * d)
    }

    /// Every level of de Boor's algorithm at `u` (The NURBS Book, eq. (5.8) applied
    /// `degree` times, as in Fig. 5.5): `P_{i,r} = (1 - a) P_{i-1,r-1} + a P_{i,r-1}`
    /// with `a = (u - t_i) / (t_{i+p+1-r} - t_i)`, `i = span-p+r ..= span`.
    pub fn de_boor(&self, u: f64) -> Result<DeBoorNet> {
        self.check_parameters(&[u], Extrapolate::No)?;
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
        crate::threads::for_each_chunk(us, out, CHUNK, width, &work);
    } else {
        work(us, out);
    }
}

#[cfg(test)]
mod tests {
    use crate::{BSpline, Extrapolate, KnotDomain, KnotVector};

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
        let c = BSpline::clamped(
            vec![0., 0., 1., 2., 3., 2., 4., 0., 5., 1.],
            2,
            3,
            KnotDomain::Standard,
        )
        .unwrap();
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
        c.evaluate_into(&[4.5], &mut b, Extrapolate::No).unwrap();
        assert!((a[0] - b[0]).abs() < 1e-15 && (a[1] - b[1]).abs() < 1e-15);
        // P(0) = (p_{n-2} + 4 p_{n-1} + p_n) / 6 = (p1 + 4 p2 + p3) / 6.
        let p0 = c.point(0.0).unwrap();
        assert!((p0[0] - 5.0 / 6.0).abs() < 1e-15 && (p0[1] - 5.0 / 6.0).abs() < 1e-15);
    }
}
