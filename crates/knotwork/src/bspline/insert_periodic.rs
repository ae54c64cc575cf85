//! Knot insertion on a curve that is not closed but has periodic knots: FITPACK's
//! `insert` with `iopt = 1` (`fpinst`; Dierckx, *Curve and Surface Fitting with
//! Splines*, 1993, after Boehm, *Inserting new knots into B-spline curves*, CAD 12,
//! 1980), what scipy's `insert(x, tck, m, per=True)` computes.
//!
//! The knots satisfy `t_{i+N} = t_i + P` (`N = n_control - degree` distinct points,
//! period `P`); the coefficients need not wrap. Each insertion is Boehm's, and then the
//! boundary conditions of a periodic spline are imposed on the side the new knot
//! reached: near the end, the first `degree` coefficients become copies of the wrapped
//! ones (and the first knots the last ones less a period); near the start, the
//! reverse. A curve whose coefficients wrap comes back the same curve with the new
//! knot (and its periodic image); one whose coefficients do not is changed there, as
//! FITPACK changes it. The insertion needs `degree` interior knots on one side of the
//! new knot (FITPACK's `l > 2k or l < n - 2k`).

use super::BSpline;
use crate::error::{Error, ErrorKind, Result};
use crate::knots::{find_span, KnotVector};

impl BSpline {
    /// FITPACK's periodic insertion of `u`, `times` times (the module's comment). `u`
    /// must lie in the domain and reach multiplicity at most `degree`; the knots must
    /// be periodic. A closed curve is periodic already: its [`BSpline::insert_knot`].
    ///
    /// ```
    /// use knotwork::{BSpline, KnotVector};
    /// // Periodic knots (period 4, N = 4) under coefficients that do not wrap.
    /// let t = KnotVector::new((-2..=6).map(f64::from).collect()).unwrap();
    /// let c = BSpline::new(t, vec![1., 2., 3., 4., 5., 6.], 1, 2)?;
    /// let d = c.insert_knot_periodic(3.5, 1)?;
    /// // Near the end: the first two knots and coefficients are now the wrapped ones.
    /// assert_eq!(d.knots().values(), &[-1., -0.5, 0., 1., 2., 3., 3.5, 4., 5., 6.]);
    /// assert_eq!(&d.control_points()[..2], &d.control_points()[5..]);
    /// # Ok::<(), knotwork::Error>(())
    /// ```
    pub fn insert_knot_periodic(&self, u: f64, times: usize) -> Result<BSpline> {
        if self.periodic {
            return self.insert_knot(u, times);
        }
        self.check_knots_wrap()?;
        self.check_insertable(u, times)?;
        let mut c = self.clone();
        for _ in 0..times {
            c = c.insert_once_periodic(u)?;
        }
        Ok(c)
    }

    /// One insertion with FITPACK's boundary conditions (`fpinst`, `iopt = 1`).
    fn insert_once_periodic(&self, u: f64) -> Result<BSpline> {
        let (p, d) = (self.degree, self.dim);
        let n_knots = self.knots.len();
        // FITPACK's l (1-based) is span + 1: t_l <= u < t_{l+1}.
        let span = find_span(self.knots.values(), p, self.n_control() - 1, u);
        let l = span + 1;
        if p > 0 && l <= 2 * p && l + 2 * p >= n_knots {
            return Err(Error::TooFew {
                argument: "knots",
                min: p,
                got: (span - p).max(self.n_control() - 1 - span),
                purpose: "interior knots on one side of u (t[degree] < t_j <= u or \
                          u <= t_j < t[n_control]) for a periodic insertion",
                kind: ErrorKind::Knot,
            });
        }
        let inserted = self.insert_once(u);
        let mut t = inserted.knots.values().to_vec();
        let mut control = inserted.control;
        let n_new = t.len();
        let nn = n_new - 2 * p - 1; // distinct points after the insertion
        let end = n_new - p - 1; // index of the domain's end knot
        let period = t[end] - t[p];
        if l + 1 > nn {
            // Near the end: the start takes the wrapped coefficients and knots.
            for a in 0..p * d {
                control[a] = control[a + nn * d];
            }
            // (Held sorted: `x - period` may round an ulp past its neighbour.)
            for q in 0..p {
                t[p - 1 - q] = (t[end - 1 - q] - period).min(t[p - q]);
            }
        } else if l < 2 * p + 1 {
            // Near the start: the end takes them.
            for a in 0..p * d {
                control[a + nn * d] = control[a];
            }
            for q in 0..p {
                t[n_new - p + q] = (t[p + 1 + q] + period).max(t[n_new - p + q - 1]);
            }
        }
        BSpline::new(KnotVector::new(t)?, control, d, p)
    }
}
