//! Least-squares approximation to within a tolerance (The NURBS Book, 2nd ed., section
//! 9.4.4, the "start with few control points and add knots" strategy).

use super::lsq::{solve_least_squares, Ends};
use super::params::{averaged_knots, schoenberg_whitney};
use super::{check_data, open_parameters, Parameters};
use crate::error::{Error, Result};
use crate::knots::KnotVector;
use crate::BSpline;

/// The result of [`fit_tolerance`].
#[derive(Debug, Clone, PartialEq)]
pub struct ToleranceFit {
    /// The curve.
    pub curve: BSpline,
    /// The largest distance `|C(u_k) - Q_k|` reached (at most the tolerance).
    pub max_error: f64,
    /// The index of the point at that distance.
    pub worst_point: usize,
    /// The parameters `u_k` at which the distances are measured.
    pub parameters: Vec<f64>,
    /// How many least-squares fits it took.
    pub rounds: usize,
}

/// The least-squares B-spline of degree `degree`, end points fixed, with as few knots
/// as this strategy finds such that every point is within `tol` of the curve at its
/// parameter: `max_k |C(u_k) - Q_k| <= tol` (an upper bound on the distance to the
/// curve).
///
/// It starts from a single Bezier segment (`degree + 1` control points) and, after each
/// fit, splits every knot span whose largest error exceeds `tol` at the median
/// parameter of its points (so both halves keep data, and the knots where the error is
/// largest come first when the Schoenberg-Whitney condition allows only some). Each
/// round costs one banded least-squares fit, `O(m p^2)`, and the number of spans can
/// double per round, so the whole fit is `O(m p^2 log n)`. If no span can be split any
/// more, the points are interpolated.
///
/// Errors: a non-positive or non-finite `tol`, too few points for the degree, and
/// those of [`super::least_squares`]; if even the interpolant misses `tol` (it cannot,
/// up to rounding), an error with the distance reached.
///
/// ```
/// use knotwork::fit::{fit_tolerance, Parameters};
/// let pts: Vec<f64> = (0..200)
///     .flat_map(|k| { let x = k as f64 / 199.0 * 6.0; [x, x.sin()] })
///     .collect();
/// let fit = fit_tolerance(&pts, 2, 1e-4, 3, &Parameters::default()).unwrap();
/// assert!(fit.max_error <= 1e-4);
/// assert!(fit.curve.n_control() < 40);
/// ```
pub fn fit_tolerance(
    points: &[f64],
    dim: usize,
    tol: f64,
    degree: usize,
    parameters: &Parameters,
) -> Result<ToleranceFit> {
    let m = check_data(points, dim)?;
    if !(tol.is_finite() && tol > 0.0) {
        return Err(Error::NotPositive {
            argument: "tol",
            value: tol,
            zero_allowed: false,
        });
    }
    let p = degree;
    if m < p + 1 || m < 2 {
        return Err(Error::TooFewForDegree {
            degree: p,
            min: (p + 1).max(2),
            got: m,
            what: "a fit",
            noun: "points",
        });
    }
    let u = open_parameters(points, dim, m, parameters, false)?;
    let (a, b) = (u[0], u[m - 1]);
    let mut interior: Vec<f64> = Vec::new();
    let ends = Ends {
        fix: true,
        ..Default::default()
    };
    let mut out = vec![0.0; m * dim];
    let mut rounds = 0;
    loop {
        let t = clamped(a, b, p, &interior);
        let kv = KnotVector::new(t)?;
        let curve = solve_least_squares(points, dim, &u, None, &kv, p, &ends)?;
        rounds += 1;
        let errors = distances(&curve, &u, points, &mut out)?;
        let (worst, max_error) = worst(&errors);
        if max_error <= tol {
            return Ok(ToleranceFit {
                curve,
                max_error,
                worst_point: worst,
                parameters: u,
                rounds,
            });
        }
        let mut candidates = split_candidates(a, b, &interior, &u, &errors, tol);
        let mut accepted = None;
        while !candidates.is_empty() {
            let mut take = candidates.len();
            loop {
                let mut next = interior.clone();
                next.extend(candidates[..take].iter().map(|c| c.1));
                next.sort_by(f64::total_cmp);
                let t = clamped(a, b, p, &next);
                let n = t.len() - p - 1;
                if n <= m && schoenberg_whitney(&t, p, &u, |_| true, 1, n - 1).is_ok() {
                    accepted = Some(next);
                    break;
                }
                if take == 1 {
                    break;
                }
                take = take.div_ceil(2);
            }
            if accepted.is_some() {
                break;
            }
            candidates.remove(0);
        }
        match accepted {
            Some(next) => interior = next,
            None => {
                let last = (worst, max_error);
                return interpolate_all(points, dim, &u, p, tol, rounds, last, &mut out);
            }
        }
    }
}

/// The clamped knots on `[a, b]` with these interior knots.
fn clamped(a: f64, b: f64, p: usize, interior: &[f64]) -> Vec<f64> {
    let mut t = Vec::with_capacity(interior.len() + 2 * p + 2);
    t.extend(std::iter::repeat_n(a, p + 1));
    t.extend_from_slice(interior);
    t.extend(std::iter::repeat_n(b, p + 1));
    t
}

/// `|C(u_k) - Q_k|` for every point.
fn distances(curve: &BSpline, u: &[f64], points: &[f64], out: &mut [f64]) -> Result<Vec<f64>> {
    let dim = curve.dim();
    curve.evaluate_into(u, out, crate::Extrapolate::No)?;
    Ok(out
        .chunks_exact(dim)
        .zip(points.chunks_exact(dim))
        .map(|(c, q)| {
            c.iter()
                .zip(q)
                .map(|(x, y)| (x - y) * (x - y))
                .sum::<f64>()
                .sqrt()
        })
        .collect())
}

fn worst(errors: &[f64]) -> (usize, f64) {
    errors.iter().enumerate().fold(
        (0, 0.0),
        |(bk, be), (k, &e)| if e > be { (k, e) } else { (bk, be) },
    )
}

/// `(error, knot)` for every span whose error exceeds `tol` and that can be split at
/// the median of its parameters, largest error first.
fn split_candidates(
    a: f64,
    b: f64,
    interior: &[f64],
    u: &[f64],
    errors: &[f64],
    tol: f64,
) -> Vec<(f64, f64)> {
    let mut bounds = Vec::with_capacity(interior.len() + 2);
    bounds.push(a);
    bounds.extend_from_slice(interior);
    bounds.push(b);
    let mut out = Vec::new();
    let mut k0 = 0;
    for s in 0..bounds.len() - 1 {
        let (lo, hi) = (bounds[s], bounds[s + 1]);
        let last = s == bounds.len() - 2;
        let k1 = if last {
            u.len()
        } else {
            k0 + u[k0..].partition_point(|&x| x < hi)
        };
        let err = errors[k0..k1].iter().fold(0.0f64, |e, &x| e.max(x));
        if err > tol && k1 > k0 + 1 {
            // The median gap of the span's parameters strictly inside (lo, hi).
            let mid = (k0 + k1) / 2;
            let mut best: Option<f64> = None;
            for d in 0..(k1 - k0) {
                for i in [mid + d, mid.wrapping_sub(d)] {
                    if i > k0 && i < k1 && u[i - 1] < u[i] {
                        let v = 0.5 * (u[i - 1] + u[i]);
                        if v > lo && v < hi {
                            best = Some(v);
                            break;
                        }
                    }
                }
                if best.is_some() {
                    break;
                }
            }
            if let Some(v) = best {
                out.push((err, v));
            }
        }
        k0 = k1;
    }
    out.sort_by(|x, y| y.0.total_cmp(&x.0));
    out
}

/// The last resort: the interpolant on averaged knots (through every point). `last` is
/// the worst point and error of the last least-squares fit.
#[allow(clippy::too_many_arguments)]
fn interpolate_all(
    points: &[f64],
    dim: usize,
    u: &[f64],
    p: usize,
    tol: f64,
    rounds: usize,
    last: (usize, f64),
    out: &mut [f64],
) -> Result<ToleranceFit> {
    let stuck = |e: f64, k: usize| Error::ToleranceNotReached {
        tol,
        index: k,
        distance: e,
    };
    if u.windows(2).any(|w| w[0] == w[1]) {
        return Err(stuck(last.1, last.0));
    }
    let kv = KnotVector::new(averaged_knots(u, p))?;
    let ends = Ends {
        fix: true,
        ..Default::default()
    };
    let curve = solve_least_squares(points, dim, u, None, &kv, p, &ends)?;
    let errors = distances(&curve, u, points, out)?;
    let (k, e) = worst(&errors);
    if e > tol {
        return Err(stuck(e, k));
    }
    Ok(ToleranceFit {
        curve,
        max_error: e,
        worst_point: k,
        parameters: u.to_vec(),
        rounds: rounds + 1,
    })
}
