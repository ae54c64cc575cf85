//! Hermite interpolation: the spline through every point with its first `m`
//! derivatives given at every point (scipy's `CubicHermiteSpline` for `m = 1`,
//! `BPoly.from_derivatives` for any `m`; de Boor, *A Practical Guide to Splines*,
//! ch. IV for the cubic case).
//!
//! The interpolant is the piecewise polynomial of degree `d = 2m + 1` whose piece on
//! `[u_k, u_{k+1}]` has the given value and derivatives `1..=m` at both ends: `C^m` at
//! the points, a B-spline with every interior parameter a knot of multiplicity
//! `d - m = m + 1` (ends `d + 1`). Its control points come straight from the data by
//! blossoming (Ramshaw, *Blossoming: a connect-the-dots approach to splines*, 1987): the
//! control point `i` is the blossom `f(t_{i+1}, ..., t_{i+d})`, and every such window
//! of `d = 2m + 1` knots holds at least `m + 1` copies of one data parameter `c = u_k`
//! (the blocks have `m + 1` copies, the ends `2m + 2`). The blossom of a degree-`d`
//! polynomial `P` by its Taylor expansion at `c` is
//! `f(x_1..x_d) = sum_r P^(r)(c) / r! * e_r(x - c) / binom(d, r)`, with `e_r` the
//! elementary symmetric polynomials of the `x_i - c`; at most `m` of those are non-zero,
//! so `e_r = 0` for `r > m` and only the data at `c` enter. A higher degree is the same
//! curve elevated (The NURBS Book, A5.9), which keeps it `C^m`.

use super::{check_data, check_finite_values, open_parameters, Parameters};
use crate::error::{Error, Result};
use crate::knots::KnotVector;
use crate::BSpline;

/// The cubic B-spline with `C(u_k) = Q_k` and `C'(u_k) = D_k` at every parameter
/// (`points` and `derivatives` flat, `dim` per point; derivatives with respect to the
/// curve's parameter): [`hermite_derivatives`] with one derivative. Errors: fewer than
/// 2 points, derivatives of another length or non-finite, parameters not strictly
/// increasing.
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
    hermite_derivatives(points, dim, derivatives, 1, parameters, None)
}

/// The spline with `C(u_k) = Q_k` and `C^(r)(u_k) = D_{r,k}` for `r = 1..=orders` at
/// every parameter. `derivatives` is flat, order-major: `orders` blocks of
/// `n_points * dim` values, the `r`-th block the `r`-th derivatives (with respect to
/// the curve's parameter). The degree is `2 orders + 1`, or `degree` where given (at
/// least that: the same curve, elevated). Errors: `orders = 0`, fewer than 2 points,
/// derivatives of another length or non-finite, parameters not strictly increasing,
/// a degree below `2 orders + 1`.
///
/// ```
/// use knotwork::fit::{hermite_derivatives, Parameters};
/// // y = x^5 on 0, 1, 2 with y' = 5x^4, y'' = 20x^3: a quintic, so exact.
/// let d = [0., 5., 80., 0., 20., 160.];
/// let c = hermite_derivatives(&[0., 1., 32.], 1, &d, 2, &Parameters::Given(vec![0., 1., 2.]), None)?;
/// assert_eq!(c.degree(), 5);
/// assert!((c.point(1.5)?[0] - 7.59375).abs() < 1e-13);
/// # Ok::<(), knotwork::Error>(())
/// ```
pub fn hermite_derivatives(
    points: &[f64],
    dim: usize,
    derivatives: &[f64],
    orders: usize,
    parameters: &Parameters,
    degree: Option<usize>,
) -> Result<BSpline> {
    let n = check_data(points, dim)?;
    super::two_points(n, "for Hermite interpolation")?;
    if orders == 0 {
        return Err(Error::NotPositive {
            argument: "derivatives",
            value: 0.0,
            zero_allowed: false,
        });
    }
    let least = orders.saturating_mul(2).saturating_add(1);
    crate::validate::max_degree("derivatives", orders, least)?;
    let d = degree.unwrap_or(least);
    if d < least {
        return Err(Error::DegreeTooLow {
            argument: "degree",
            degree: d,
            min: least,
            purpose: "for these derivatives (2 m + 1 for m derivatives at every point)",
        });
    }
    crate::validate::max_degree("degree", d, d)?;
    if Some(derivatives.len()) != points.len().checked_mul(orders) {
        return Err(Error::LengthMismatch {
            argument: "derivatives",
            expected: points.len().saturating_mul(orders),
            got: derivatives.len(),
        });
    }
    check_finite_values("derivatives", derivatives)?;
    let u = open_parameters(points, dim, n, parameters, true)?;
    let curve = minimal(points, dim, derivatives, orders, &u)?;
    curve.elevate(d - least)
}

/// The degree-`2m + 1` interpolant by blossoming (the module's comment).
fn minimal(points: &[f64], dim: usize, ders: &[f64], m: usize, u: &[f64]) -> Result<BSpline> {
    let (n, d) = (u.len(), 2 * m + 1);
    // Block k of the knots: u_k repeated m + 1 times, the ends 2m + 2; `owner[j]` is
    // the data index of knot j.
    let mut knots = Vec::with_capacity(n * (m + 1) + 2 * (m + 1));
    let mut owner = Vec::with_capacity(knots.capacity());
    for (k, &x) in u.iter().enumerate() {
        let copies = if k == 0 || k == n - 1 { d + 1 } else { m + 1 };
        knots.extend(std::iter::repeat_n(x, copies));
        owner.extend(std::iter::repeat_n(k, copies));
    }
    let n_control = knots.len() - d - 1;
    // c_r = 1 / (r! binom(d, r)) = 1 / (d (d - 1) ... (d - r + 1)), without overflow.
    let mut coef = vec![1.0; m + 1];
    for r in 1..=m {
        coef[r] = coef[r - 1] / (d - r + 1) as f64;
    }
    let value = |r: usize, k: usize, c: usize| {
        if r == 0 {
            points[k * dim + c]
        } else {
            ders[((r - 1) * n + k) * dim + c]
        }
    };
    let mut control = Vec::with_capacity(n_control * dim);
    let mut e = vec![0.0; m + 1];
    for i in 0..n_control {
        let window = i + 1..=i + d;
        let k = centre(&owner[window.clone()], m + 1);
        let c = u[k];
        // Elementary symmetric polynomials of the non-zero differences x - c.
        e.iter_mut().for_each(|x| *x = 0.0);
        e[0] = 1.0;
        let mut seen = 0;
        for &x in &knots[window] {
            if x == c {
                continue;
            }
            seen += 1;
            for r in (1..=seen.min(m)).rev() {
                e[r] += (x - c) * e[r - 1];
            }
        }
        for col in 0..dim {
            let sum: f64 = (0..=m).map(|r| value(r, k, col) * e[r] * coef[r]).sum();
            control.push(sum);
        }
    }
    BSpline::new(KnotVector::new(knots)?, control, dim, d)
}

/// The data index that owns at least `copies` of the window's knots (there is one).
fn centre(owners: &[usize], copies: usize) -> usize {
    let mut best = (owners[0], 0);
    let mut run = (owners[0], 0);
    for &k in owners {
        run = if k == run.0 { (k, run.1 + 1) } else { (k, 1) };
        if run.1 > best.1 {
            best = run;
        }
    }
    debug_assert!(best.1 >= copies);
    best.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn given(u: &[f64]) -> Parameters {
        Parameters::Given(u.to_vec())
    }

    #[test]
    fn exact_for_polynomials_of_its_degree() {
        // y = (x - 0.3)^7 on 0, 0.5, 1.5, 2 with three derivatives: degree 7, exact.
        let u = [0.0, 0.5, 1.5, 2.0];
        let f = |x: f64, r: usize| {
            let falling: f64 = (0..r).map(|i| (7 - i) as f64).product();
            falling * (x - 0.3f64).powi(7 - r as i32)
        };
        let q: Vec<f64> = u.iter().map(|&x| f(x, 0)).collect();
        let ders: Vec<f64> = (1..=3)
            .flat_map(|r| u.iter().map(move |&x| f(x, r)))
            .collect();
        let c = hermite_derivatives(&q, 1, &ders, 3, &given(&u), None).unwrap();
        assert_eq!(c.degree(), 7);
        for j in 0..=40 {
            let x = 2.0 * j as f64 / 40.0;
            assert!((c.point(x).unwrap()[0] - f(x, 0)).abs() < 1e-12 * (1.0 + f(x, 0).abs()));
        }
    }

    #[test]
    fn refusals() {
        let u = given(&[0.0, 1.0]);
        let e = hermite_derivatives(&[0., 1.], 1, &[1., 1.], 1, &u, Some(2)).unwrap_err();
        assert!(matches!(
            e,
            Error::DegreeTooLow {
                degree: 2,
                min: 3,
                ..
            }
        ));
        let e = hermite_derivatives(&[0., 1.], 1, &[1., 1., 0.], 1, &u, None).unwrap_err();
        assert!(matches!(e, Error::LengthMismatch { .. }));
        let e = hermite_derivatives(&[0., 1.], 1, &[], 0, &u, None).unwrap_err();
        assert!(matches!(e, Error::NotPositive { .. }));
        let e = hermite_derivatives(&[0., 1.], 1, &[1., f64::NAN], 1, &u, None).unwrap_err();
        assert!(matches!(
            e,
            Error::NonFinite { .. } | Error::NonFiniteAt { .. }
        ));
    }
}
