//! The tight axis-aligned bounding box of a curve.
//!
//! On each Bezier piece a coordinate `x_c(t)` takes its extremes at the piece's ends or
//! where `x_c'(t) = 0`. The derivative's numerator is a polynomial in Bernstein form
//! (the hodograph `n (p_{i+1} - p_i)` for a polynomial piece, Farin 5th ed. 5.3;
//! `X'W - XW'` for a rational one, computed by Bernstein products) whose sign-changing
//! roots are found by subdivision (see `roots`), for any degree. A root where the
//! derivative does not change sign is no extreme, so only sign changes matter. The box
//! is the extreme of the curve evaluated at those parameters: it is the curve's own
//! box up to the rounding of the roots and of evaluation (a few ulps of the
//! coordinates), never the control polygon's.

use super::piece::Work;
use super::roots::sign_change_roots;
use super::ParamCurve;
use crate::error::Result;

pub(crate) fn bounding_box<C: ParamCurve + ?Sized>(curve: &C) -> Result<(Vec<f64>, Vec<f64>)> {
    let d = curve.dim();
    let mut lo = vec![f64::INFINITY; d];
    let mut hi = vec![f64::NEG_INFINITY; d];
    let mut work = Work::default();
    let mut pt = vec![0.0; d];
    let mut coeffs = Vec::new();
    let mut roots = Vec::new();
    for piece in curve.pieces()? {
        for c in 0..d {
            roots.clear();
            roots.push(0.0);
            roots.push(1.0);
            piece.derivative_numerator(c, &mut coeffs);
            // An identically zero derivative: the coordinate is constant on the piece.
            let _ = sign_change_roots(&coeffs, &mut roots);
            for &t in &roots {
                piece.point(t, &mut work, &mut pt);
                lo[c] = lo[c].min(pt[c]);
                hi[c] = hi[c].max(pt[c]);
            }
        }
    }
    Ok((lo, hi))
}
