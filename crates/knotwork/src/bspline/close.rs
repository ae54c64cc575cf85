//! Closing an open curve whose ends meet: the closed (periodic) curve with the same
//! points on the same domain, continuous to a chosen order across the seam (what
//! Splipy's `make_periodic(continuity)` does, without its averaging of ends that do
//! not meet).
//!
//! The curve in clamped form `P_0 .. P_{n-1}` on `[a, b]` is, where `P_{n-1} = P_0`,
//! already one period of a closed curve with a seam knot of multiplicity `degree` at
//! `a` (the two end basis functions are the two halves of one periodic function, whose
//! control point is the common end point). Raising the continuity there to `C^r` is
//! removing the seam knot `r` times (The NURBS Book, A5.8): possible within `tol`
//! exactly where the derivatives up to order `r` agree at the ends, and the removal
//! test is the tolerance (the curve moves by at most `tol` per removal, sec. 5.4).

use super::BSpline;
use crate::error::{Error, Result};
use crate::knots::KnotVector;
use crate::options::Extrapolate;

impl BSpline {
    /// The closed curve with this open curve's points on its domain, `C^continuity`
    /// across the seam at the domain's start. The end points must meet within `tol` (the
    /// seam point is their midpoint), and each of the `continuity` removals of the seam
    /// knot must move the curve by at most `tol`; else [`Error::SeamGap`] names the
    /// order whose derivatives differ and by how much. `continuity` is below `degree`.
    ///
    /// ```
    /// use knotwork::BSpline;
    /// let ring = BSpline::closed(vec![1., 0., 0., 1., -1., 0., 0., -1.], 2, 3)?;
    /// let open = ring.clamped_form()?; // the same points, not closed
    /// let again = open.close(2, 1e-12)?;
    /// assert!(again.is_periodic());
    /// let (p, q) = (ring.point(0.3)?, again.point(0.3)?);
    /// assert!((p[0] - q[0]).abs() < 1e-14 && (p[1] - q[1]).abs() < 1e-14);
    /// # Ok::<(), knotwork::Error>(())
    /// ```
    pub fn close(&self, continuity: usize, tol: f64) -> Result<BSpline> {
        let p = self.degree;
        if self.periodic {
            return Err(Error::ClosedUnsupported {
                operation: "closing",
            });
        }
        if p == 0 {
            return Err(Error::DegreeTooLow {
                argument: "curve",
                degree: 0,
                min: 1,
                purpose: "to be closed",
            });
        }
        if continuity >= p {
            return Err(Error::IndexOutOfRange {
                argument: "continuity",
                index: continuity,
                len: p,
            });
        }
        crate::validate::tolerance(tol, crate::validate::Infinite::Refused)?;
        let clamped = self.clamped_form()?;
        let d = self.dim;
        let n = clamped.n_control();
        let (first, last) = (&clamped.control[..d], &clamped.control[(n - 1) * d..]);
        let gap0 = super::distance(first, last);
        if gap0.is_nan() || gap0 > tol {
            return Err(self.seam_gap(0, continuity, tol));
        }
        let seam: Vec<f64> = first.iter().zip(last).map(|(x, y)| 0.5 * (x + y)).collect();
        let c0 = closed_c0(&clamped, &seam)?;
        if continuity == 0 {
            return Ok(c0);
        }
        let (a, _) = self.domain();
        let removal = c0.remove_knot(a, continuity, tol)?;
        if removal.removed < continuity {
            return Err(self.seam_gap(removal.removed + 1, continuity, tol));
        }
        Ok(removal.curve)
    }

    /// The error for derivatives of order `order` that differ across the seam.
    fn seam_gap(&self, order: usize, continuity: usize, tol: f64) -> Error {
        let (a, b) = self.domain();
        let d = self.dim;
        let mut out = vec![0.0; 2 * (order + 1) * d];
        let gap = match self.derivatives_into(&[a, b], order, &mut out, Extrapolate::No) {
            // Layout (order + 1, 2, dim): the last order's two rows.
            Ok(()) => {
                let at = |j: usize| &out[(order * 2 + j) * d..][..d];
                super::distance(at(0), at(1))
            }
            Err(_) => f64::NAN,
        };
        Error::SeamGap {
            order,
            continuity,
            gap,
            tol,
        }
    }
}

/// The clamped curve as one period of a closed curve with a seam knot of multiplicity
/// `degree` at its start: control points `P_1 .. P_{n-2}` and the seam point, in the
/// standard layout (domain start at knot index `degree`).
fn closed_c0(clamped: &BSpline, seam: &[f64]) -> Result<BSpline> {
    let (p, d) = (clamped.degree, clamped.dim);
    let n = clamped.n_control();
    let t = clamped.knots.values();
    let (a, b) = clamped.domain();
    let period = b - a;
    let nn = n - 1;
    // One period of knots: the seam `p` times, then the interior knots.
    let mut one: Vec<f64> = vec![a; p];
    one.extend_from_slice(&t[p + 1..n]);
    // The copies of the seam are the domain's ends exactly (`a + period` may round
    // away from `b`, and a repeated knot must stay one value).
    let knot = |i: isize| {
        let (q, r) = (i.div_euclid(nn as isize), i.rem_euclid(nn as isize));
        match (one[r as usize] == a, q) {
            (true, 0) => a,
            (true, 1) => b,
            _ => one[r as usize] + q as f64 * period,
        }
    };
    let knots: Vec<f64> = (0..nn + 2 * p + 1)
        .map(|i| knot(i as isize - p as isize))
        .collect();
    let distinct: Vec<&[f64]> = (1..n - 1)
        .map(|i| &clamped.control[i * d..][..d])
        .chain(std::iter::once(seam))
        .collect();
    let mut control = Vec::with_capacity((nn + p) * d);
    for j in 0..nn + p {
        let i = (j as isize - p as isize).rem_euclid(nn as isize) as usize;
        control.extend_from_slice(distinct[i]);
    }
    BSpline::new_periodic(KnotVector::new(knots)?, control, d, p)
}
