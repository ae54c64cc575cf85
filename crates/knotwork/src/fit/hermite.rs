//! Cubic Hermite interpolation: the `C^1` cubic through every point with the first
//! derivative given at every point (scipy's `CubicHermiteSpline`; de Boor, *A Practical
//! Guide to Splines*, ch. IV, piecewise cubic Hermite interpolation).
//!
//! On `[u_k, u_{k+1}]` (`h_k = u_{k+1} - u_k`) the Bezier points are `Q_k`,
//! `Q_k + h_k D_k / 3`, `Q_{k+1} - h_k D_{k+1} / 3`, `Q_{k+1}`; as a B-spline with
//! double interior knots the junction points `Q_k` drop out (each is the average of its
//! two neighbours weighted by the spans), leaving `2 m` control points.

use super::{check_data, check_finite_values, open_parameters, Parameters};
use crate::error::{Error, Result};
use crate::knots::KnotVector;
use crate::BSpline;

/// The cubic B-spline with `C(u_k) = Q_k` and `C'(u_k) = D_k` at every parameter
/// (`points` and `derivatives` flat, `dim` per point; derivatives with respect to the
/// curve's parameter). Errors: fewer than 2 points, derivatives of another length or
/// non-finite, parameters not strictly increasing.
///
/// ```
/// use knotwork::fit::{hermite, Parameters};
/// // y = x^3 on 0, 1, 2 with y' = 3x^2: a cubic Hermite spline is exact for cubics.
/// let c = hermite(&[0., 1., 8.], 1, &[0., 3., 12.], &Parameters::Given(vec![0., 1., 2.])).unwrap();
/// assert!((c.point(1.5).unwrap()[0] - 3.375).abs() < 1e-14);
/// ```
pub fn hermite(
    points: &[f64],
    dim: usize,
    derivatives: &[f64],
    parameters: &Parameters,
) -> Result<BSpline> {
    let m = check_data(points, dim)?;
    super::two_points(m, "for Hermite interpolation")?;
    if derivatives.len() != points.len() {
        return Err(Error::LengthMismatch {
            argument: "derivatives",
            expected: points.len(),
            got: derivatives.len(),
        });
    }
    check_finite_values("derivatives", derivatives)?;
    let u = open_parameters(points, dim, m, parameters, true)?;
    let mut knots = vec![u[0]; 4];
    for &x in &u[1..m - 1] {
        knots.extend([x, x]);
    }
    knots.extend([u[m - 1]; 4]);
    let q = |k: usize, c: usize| points[k * dim + c];
    let d = |k: usize, c: usize| derivatives[k * dim + c];
    let mut control = Vec::with_capacity(2 * m * dim);
    control.extend_from_slice(&points[..dim]);
    for k in 0..m - 1 {
        let h = (u[k + 1] - u[k]) / 3.0;
        control.extend((0..dim).map(|c| q(k, c) + h * d(k, c)));
        control.extend((0..dim).map(|c| q(k + 1, c) - h * d(k + 1, c)));
    }
    control.extend_from_slice(&points[(m - 1) * dim..]);
    BSpline::new(KnotVector::new(knots)?, control, dim, 3)
}
