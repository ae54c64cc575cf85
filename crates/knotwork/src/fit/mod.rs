//! Curves through and near data points: interpolation, least squares, fitting to a
//! tolerance, smoothing and Bezier fits (Piegl & Tiller, *The NURBS Book*, 2nd ed.,
//! chapter 9).
//!
//! Every system is banded and solved in `O(n p^2)` ([`banded`]): collocation systems by
//! LU with partial pivoting, least-squares systems by Givens QR of the banded design
//! matrix (the normal equations, which square the condition number, are never formed).
//! A fit either returns a curve or an [`Error`] naming the cause; a singular or
//! ill-conditioned system (condition estimate above [`MAX_CONDITION`]) is an error with
//! the estimate in its message, never a silently wrong curve.
//!
//! - [`interpolate`]: A9.1 with knot averaging (eq. (9.8)), not-a-knot, end derivatives
//!   (section 9.2.2, A9.2), natural / clamped cubics, closed (periodic) curves.
//! - [`least_squares`]: section 9.4.1 (eqs. (9.63)-(9.67)), weighted as in A9.6, with
//!   optional fixed end points and end tangents, on knots that keep the
//!   Schoenberg-Whitney condition and the conditioning for any number of control points
//!   ([`least_squares_knots`]; eqs. (9.68)-(9.69) are [`piegl_tiller_knots`]).
//! - [`fit_tolerance`]: knots added where the error is largest until within a tolerance
//!   (section 9.4.4's approach, with least squares as the inner fit).
//! - [`smooth`]: penalised least squares (P-splines or the integrated squared second
//!   derivative), `lam` given or chosen by generalised cross-validation.
//! - [`fit_bezier`]: a least-squares Bezier curve of a given degree.
//! - [`hermite`], [`hermite_derivatives`]: the `C^m` spline of degree `2m + 1` with the
//!   first `m` derivatives given at every point (the `C^1` cubic for `m = 1`).
//! - [`smooth_to_residual`]: knots placed automatically until the residual reaches `s`
//!   (Dierckx, *Curve and Surface Fitting with Splines*, ch. 5: FITPACK's `curfit`).
//!
//! ```
//! use knotwork::fit::{interpolate, Interpolation};
//! let pts = [0., 0., 1., 2., 3., 3., 4., 0., 6., 1.];
//! let c = interpolate(&pts, 2, 3, &Interpolation::default()).unwrap();
//! // Chord-length parameters: the curve passes through every point at its parameter.
//! let u = knotwork::fit::parameters(&pts, 2, knotwork::fit::Parametrization::Chord).unwrap();
//! for (k, &uk) in u.iter().enumerate() {
//!     let q = c.point(uk).unwrap();
//!     assert!((q[0] - pts[2 * k]).abs() < 1e-12 && (q[1] - pts[2 * k + 1]).abs() < 1e-12);
//! }
//! ```

mod auto_knots;
pub mod banded;
mod bezier;
mod hermite;
mod interpolate;
mod lsq;
mod params;
mod smooth;
mod tolerance;

pub use auto_knots::{smooth_to_residual, AutoKnots, AutoSmoothed, Reached};
pub use bezier::{fit_bezier, BezierFit};
pub use hermite::{hermite, hermite_derivatives};
pub use interpolate::{interpolate, EndCondition, Interpolation, Knots};
pub use lsq::{least_squares, LeastSquares};
pub use params::{
    averaged_knots, closed_parameters, data_knots, least_squares_knots, not_a_knot_knots,
    parameters, piegl_tiller_knots, uniform_knots, Parametrization,
};
pub use smooth::{smooth, Penalty, Smoothed, Smoothing};
pub use tolerance::{fit_tolerance, ToleranceFit};

use crate::error::{Error, ErrorKind, Result};

/// The largest condition estimate a fitting system may have: above it, the solution's
/// relative error bound `cond * eps` exceeds `1e-4` and the fit is refused.
pub const MAX_CONDITION: f64 = 1e12;

/// Whether a condition estimate is finite and at most [`MAX_CONDITION`].
pub(crate) fn well_conditioned(condition: f64) -> bool {
    condition.is_finite() && condition <= MAX_CONDITION
}

/// Where the parameters of the data points come from.
#[derive(Debug, Clone, PartialEq)]
pub enum Parameters {
    /// Computed from the points.
    Method(Parametrization),
    /// Given, one per point (non-decreasing; strictly increasing for interpolation).
    /// For a closed curve one more, the parameter at which the curve returns to the
    /// first point.
    Given(Vec<f64>),
}

impl Default for Parameters {
    fn default() -> Self {
        Parameters::Method(Parametrization::Chord)
    }
}

/// Checks a flat buffer of data points and returns their number.
pub(crate) fn check_data(points: &[f64], dim: usize) -> Result<usize> {
    if dim == 0 {
        return Err(Error::Dimension {
            argument: "points",
            min: 1,
            got: 0,
            purpose: "(one coordinate per point)",
            kind: ErrorKind::Shape,
        });
    }
    if points.is_empty() {
        return Err(Error::Empty {
            argument: "points",
            item: "point",
            kind: ErrorKind::Degree,
        });
    }
    if !points.len().is_multiple_of(dim) {
        return Err(Error::Ragged {
            argument: "points",
            len: points.len(),
            dim,
        });
    }
    if let Some(i) = points.iter().position(|v| !v.is_finite()) {
        return Err(Error::NonFiniteAt {
            argument: "points",
            row: i / dim,
            col: i % dim,
            value: points[i],
        });
    }
    Ok(points.len() / dim)
}

/// At least two points, else [`Error::TooFew`] saying what they are for.
pub(crate) fn two_points(m: usize, purpose: &'static str) -> Result<()> {
    if m < 2 {
        return Err(Error::TooFew {
            argument: "points",
            min: 2,
            got: m,
            purpose,
            kind: ErrorKind::Degree,
        });
    }
    Ok(())
}

/// Checks finite values of a named argument.
pub(crate) fn check_finite_values(argument: &'static str, values: &[f64]) -> Result<()> {
    crate::validate::finite(argument, ErrorKind::Parameter, values)
}

/// The parameters of an open fit: computed, or given and checked (length, finite,
/// non-decreasing, or strictly increasing if `strict`, not all equal).
pub(crate) fn open_parameters(
    points: &[f64],
    dim: usize,
    n: usize,
    parameters: &Parameters,
    strict: bool,
) -> Result<Vec<f64>> {
    match parameters {
        Parameters::Method(m) => params::parameters(points, dim, *m),
        Parameters::Given(u) => {
            check_given_parameters(u, n, strict)?;
            Ok(u.clone())
        }
    }
}

pub(crate) fn check_given_parameters(u: &[f64], n: usize, strict: bool) -> Result<()> {
    if u.len() != n {
        return Err(Error::LengthMismatch {
            argument: "parameters",
            expected: n,
            got: u.len(),
        });
    }
    check_finite_values("parameters", u)?;
    for k in 1..u.len() {
        if u[k] < u[k - 1] || (strict && u[k] == u[k - 1]) {
            return Err(Error::Unsorted {
                argument: "parameters",
                index: k,
                value: u[k],
                previous: u[k - 1],
                strict,
                kind: ErrorKind::Parameter,
            });
        }
    }
    if u.len() >= 2 && u[0] == u[u.len() - 1] {
        return Err(Error::AllEqual {
            argument: "parameters",
            len: u.len(),
            value: u[0],
        });
    }
    Ok(())
}

/// Checks weights: one per point, finite, non-negative, some positive.
pub(crate) fn check_weights(weights: &[f64], n: usize) -> Result<()> {
    if weights.len() != n {
        return Err(Error::LengthMismatch {
            argument: "weights",
            expected: n,
            got: weights.len(),
        });
    }
    crate::validate::finite("weights", ErrorKind::Weight, weights)?;
    if let Some(i) = weights.iter().position(|&w| w < 0.0) {
        return Err(Error::NegativeWeight {
            index: i,
            value: weights[i],
        });
    }
    if weights.iter().all(|&w| w == 0.0) {
        return Err(Error::AllZeroWeights);
    }
    Ok(())
}

/// The error for a system whose condition estimate is too large (or infinite).
pub(crate) fn ill_conditioned(system: &'static str, condition: f64, cause: &str) -> Error {
    Error::IllConditioned {
        system,
        condition,
        limit: MAX_CONDITION,
        cause: cause.to_string(),
    }
}

/// The closest pair of consecutive parameters, as a sentence fragment for error messages.
pub(crate) fn closest_parameters(u: &[f64]) -> String {
    let range = u[u.len() - 1] - u[0];
    let (mut k, mut gap) = (1, f64::INFINITY);
    for i in 1..u.len() {
        let g = u[i] - u[i - 1];
        if g < gap {
            gap = g;
            k = i;
        }
    }
    format!(
        "the closest parameters are u[{}] = {} and u[{k}] = {} (gap {:.3e} of the range {range})",
        k - 1,
        u[k - 1],
        u[k],
        gap
    )
}
