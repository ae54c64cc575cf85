//! Least-squares approximation (The NURBS Book, 2nd ed., section 9.4.1, with the
//! weights and end constraints of A9.6), solved by Givens QR of the banded design
//! matrix.

use super::banded::BandQr;
use super::params::{
    check_user_knots, least_squares_knots, schoenberg_whitney, schoenberg_whitney_error,
};
use super::{
    check_data, check_finite_values, check_weights, closest_parameters, ill_conditioned,
    open_parameters, well_conditioned, Parameters,
};
use crate::basis::{nonzero_into, BasisScratch};
use crate::error::{Error, ErrorKind, Result};
use crate::knots::{KnotVector, SpanCursor};
use crate::BSpline;

/// Options of [`least_squares`].
#[derive(Debug, Clone, PartialEq)]
pub struct LeastSquares {
    /// The parameters of the points (default: chord length).
    pub parameters: Parameters,
    /// One non-negative weight per point (default: all 1).
    pub weights: Option<Vec<f64>>,
    /// Interpolate the first and the last point exactly (default: `true`).
    pub fix_ends: bool,
    /// The derivative `C'(u_0)` to impose (needs `fix_ends`).
    pub start_tangent: Option<Vec<f64>>,
    /// The derivative `C'(u_m)` to impose (needs `fix_ends`).
    pub end_tangent: Option<Vec<f64>>,
    /// The knots (`n_control + degree + 1`); default [`super::least_squares_knots`].
    pub knots: Option<Vec<f64>>,
}

impl Default for LeastSquares {
    fn default() -> Self {
        LeastSquares {
            parameters: Parameters::default(),
            weights: None,
            fix_ends: true,
            start_tangent: None,
            end_tangent: None,
            knots: None,
        }
    }
}

/// The B-spline with `n_control` control points of degree `degree` that minimises
/// `sum_k w_k |Q_k - C(u_k)|^2` over the points `Q_k` (flat, `dim` per point) at their
/// parameters `u_k`.
///
/// The NURBS Book, section 9.4.1: knots by [`super::least_squares_knots`] (eq. (9.8) on
/// resampled parameters, which keeps the Schoenberg-Whitney condition and, unlike eqs.
/// (9.68)-(9.69), the conditioning up to `n_control = m`), and with `fix_ends` the end
/// control points pinned to `Q_0`, `Q_m` and their contributions moved to the right-hand
/// side, `R_k = Q_k - N_0(u_k) Q_0 - N_n(u_k) Q_m` (eqs. (9.63)-(9.67)). End tangents
/// pin `P_1 = Q_0 + (u_{p+1} - u_0) / p D_0` and `P_{n-1} = Q_m - (u_m - u_{n}) / p D_m`
/// (the first derivative of a clamped B-spline), as the constraints of A9.6 do. Unlike
/// A9.6, which forms the normal equations with Lagrange multipliers, the constrained
/// control points are eliminated and the rest solved by Givens QR of the banded design
/// matrix: `O(m p^2)` for `m` points, with the conditioning of the data, not its square.
///
/// Errors: too few points or control points for the degree; non-finite data or weights;
/// knots (given, or forced by repeated parameters) that violate the Schoenberg-Whitney
/// condition (`KnotError`, naming the basis function without data); an ill-conditioned
/// system, with its condition estimate.
///
/// ```
/// use knotwork::fit::{least_squares, LeastSquares};
/// // 50 points on a parabola, fitted by a cubic with 6 control points: exact.
/// let pts: Vec<f64> = (0..50).flat_map(|k| { let x = k as f64 / 49.0; [x, x * x] }).collect();
/// let c = least_squares(&pts, 2, 6, 3, &LeastSquares::default()).unwrap();
/// assert_eq!(c.n_control(), 6);
/// assert_eq!(c.point(0.0).unwrap(), vec![0.0, 0.0]);
/// ```
pub fn least_squares(
    points: &[f64],
    dim: usize,
    n_control: usize,
    degree: usize,
    options: &LeastSquares,
) -> Result<BSpline> {
    let m = check_data(points, dim)?;
    super::two_points(m, "for a least-squares fit")?;
    if n_control < degree + 1 {
        return Err(Error::DegreeTooHigh { degree, n_control });
    }
    let u = open_parameters(points, dim, m, &options.parameters, false)?;
    if let Some(w) = &options.weights {
        check_weights(w, m)?;
    }
    let knots = match &options.knots {
        Some(t) => check_user_knots(t, n_control, degree, &u)?,
        None => {
            let kv = KnotVector::new(least_squares_knots(&u, n_control, degree)?)?;
            kv.check_for(degree, n_control)?;
            kv
        }
    };
    let ends = Ends {
        fix: options.fix_ends,
        start_tangent: options.start_tangent.as_deref(),
        end_tangent: options.end_tangent.as_deref(),
    };
    solve_least_squares(
        points,
        dim,
        &u,
        options.weights.as_deref(),
        &knots,
        degree,
        &ends,
    )
}

/// End constraints of a least-squares fit.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Ends<'a> {
    pub(crate) fix: bool,
    pub(crate) start_tangent: Option<&'a [f64]>,
    pub(crate) end_tangent: Option<&'a [f64]>,
}

/// The constrained weighted least-squares fit on given knots (checked inputs).
pub(crate) fn solve_least_squares(
    points: &[f64],
    dim: usize,
    u: &[f64],
    weights: Option<&[f64]>,
    knots: &KnotVector,
    p: usize,
    ends: &Ends<'_>,
) -> Result<BSpline> {
    let t = knots.values();
    let n = t.len() - p - 1;
    let m = u.len();
    let has_tangents = ends.start_tangent.is_some() || ends.end_tangent.is_some();
    if has_tangents && !ends.fix {
        return Err(Error::OptionConflict {
            argument: "end_tangents",
            reason: "need fix_ends=True (a tangent is imposed at a fixed end point)",
            kind: ErrorKind::Parameter,
        });
    }
    if has_tangents && p == 0 {
        return Err(Error::DegreeTooLow {
            argument: "degree",
            degree: 0,
            min: 1,
            purpose: "for end tangents",
        });
    }
    for v in [ends.start_tangent, ends.end_tangent].into_iter().flatten() {
        if v.len() != dim {
            return Err(Error::DimensionMismatch {
                argument: "end_tangents",
                expected: dim,
                got: v.len(),
                purpose: "like the points",
            });
        }
        check_finite_values("end_tangents", v)?;
    }
    let mut control = vec![0.0; n * dim];
    let mut fixed = vec![false; n];
    if ends.fix {
        let (a, b) = (t[p], t[n]);
        if t[0] != a || t[n + p] != b {
            return Err(Error::NotClampedForEnds {
                degree: p,
                n,
                first: t[0],
                at_degree: a,
                at_n: b,
                last: t[n + p],
            });
        }
        if u[0] != a || u[m - 1] != b {
            return Err(Error::ParametersOffDomain {
                start: a,
                end: b,
                first: u[0],
                last: u[m - 1],
                ends: true,
                degree: p,
                n_control: n,
            });
        }
        let n_fixed =
            2 + usize::from(ends.start_tangent.is_some()) + usize::from(ends.end_tangent.is_some());
        if n_fixed > n {
            return Err(Error::TooSmall {
                argument: "n_control",
                min: n_fixed,
                got: n,
                purpose: "to fix both end points and the tangents asked for",
                kind: ErrorKind::Parameter,
            });
        }
        control[..dim].copy_from_slice(&points[..dim]);
        control[(n - 1) * dim..].copy_from_slice(&points[(m - 1) * dim..]);
        fixed[0] = true;
        fixed[n - 1] = true;
        if let Some(d0) = ends.start_tangent {
            // C'(a) = p / (t_{p+1} - a) (P_1 - P_0).
            let h = (t[p + 1] - a) / p as f64;
            for c in 0..dim {
                control[dim + c] = points[c] + h * d0[c];
            }
            fixed[1] = true;
        }
        if let Some(d1) = ends.end_tangent {
            // C'(b) = p / (b - t_{n-1}) (P_{n-1} - P_{n-2}).
            let h = (b - t[n - 1]) / p as f64;
            for c in 0..dim {
                control[(n - 2) * dim + c] = points[(m - 1) * dim + c] - h * d1[c];
            }
            fixed[n - 2] = true;
        }
    }
    let lo = fixed.iter().take_while(|&&f| f).count();
    let hi = n - fixed.iter().rev().take_while(|&&f| f).count();
    if lo >= hi {
        return BSpline::new(knots.clone(), control, dim, p);
    }
    let active = |k: usize| weights.is_none_or(|w| w[k] > 0.0);
    if let Err(j) = schoenberg_whitney(t, p, u, active, lo, hi) {
        let what = if ends.fix {
            "the end points are fixed, so only the other points count"
        } else {
            "each basis function needs a parameter of its own, in order"
        };
        return Err(schoenberg_whitney_error(t, p, j, what));
    }
    let nf = hi - lo;
    let mut qr = BandQr::new(nf, p + 1, dim);
    let mut s = BasisScratch::new(p);
    let mut vals = vec![0.0; p + 1];
    let mut rhs = vec![0.0; dim];
    let mut cursor = SpanCursor::new(p, n - 1);
    for k in 0..m {
        let w = weights.map_or(1.0, |w| w[k]);
        if w == 0.0 {
            continue;
        }
        let span = cursor.find(t, u[k]);
        nonzero_into(t, span, u[k], p, &mut vals, &mut s);
        rhs.copy_from_slice(&points[k * dim..(k + 1) * dim]);
        let first = span - p;
        let (mut f, mut l) = (usize::MAX, 0);
        for (i, &v) in vals.iter().enumerate() {
            let j = first + i;
            if fixed[j] {
                for c in 0..dim {
                    rhs[c] -= v * control[j * dim + c];
                }
            } else if (lo..hi).contains(&j) {
                f = f.min(i);
                l = i + 1;
            }
        }
        if f == usize::MAX {
            continue;
        }
        qr.add_row(first + f - lo, &vals[f..l], &rhs, w.sqrt());
    }
    let sol = qr
        .solve()
        .map_err(|i| schoenberg_whitney_error(t, p, lo + i, "no weighted point reaches it"))?;
    let cond = qr.condition();
    if !well_conditioned(cond) {
        return Err(ill_conditioned(
            "least-squares",
            cond,
            &format!(
                "the knots leave some basis function almost without data, or {}",
                closest_parameters(u)
            ),
        ));
    }
    control[lo * dim..hi * dim].copy_from_slice(&sol);
    BSpline::new(knots.clone(), control, dim, p)
}
