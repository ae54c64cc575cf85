//! B-spline basis functions by the Cox-de Boor recursion.
//!
//! The notes' (1.1):
//! `N_{i,k}(u) = (u - u_i)/(u_{i+k-1} - u_i) N_{i,k-1}(u) + (u_{i+k} - u)/(u_{i+k} - u_{i+1}) N_{i+1,k-1}(u)`
//! with `0/0 = 0`, started from
//! (1.2) `N_{i,1}(u) = 1` on the half-open span `[u_i, u_{i+1})`. Here in degree
//! notation (`p = k - 1`). The kernels are those of Piegl & Tiller, *The NURBS Book*,
//! 2nd ed., ch. 2: A2.2 (non-zero values), A2.3 (derivatives), A2.4 (one function),
//! plus the whole triangle of intermediate degrees that the notes compute by hand.

use crate::error::{Error, ErrorKind, Result};
use crate::knots::{find_span, KnotVector};
use crate::wide::{Real, Wide};

/// Reusable work space for [`nonzero_into`] and [`derivatives_into`], so that a loop
/// over many parameters allocates nothing per point (`T = f64`; the overflow fallback
/// runs A2.3 on [`Wide`] numbers).
#[derive(Debug, Clone)]
pub struct BasisScratch<T = f64> {
    left: Vec<T>,
    right: Vec<T>,
    ndu: Vec<T>,
    a: Vec<T>,
}

impl BasisScratch {
    /// Work space for degree `degree`.
    pub fn new(degree: usize) -> Self {
        scratch(degree)
    }
}

/// Work space for degree `degree` in the arithmetic `T`.
fn scratch<T: Real>(degree: usize) -> BasisScratch<T> {
    let q = degree + 1;
    let zero = T::of(0.0);
    BasisScratch {
        left: vec![zero; q],
        right: vec![zero; q],
        ndu: vec![zero; q * q],
        a: vec![zero; 2 * q],
    }
}

/// The `degree + 1` non-zero basis functions `N_{span-p..=span, p}(u)` into `out`
/// (The NURBS Book, A2.2, p. 70).
///
/// `span` must be a non-empty span with `degree <= span` and `span + degree < knots.len()`;
/// then every denominator `knots[span+r+1] - knots[span+1-j+r]` covers the span and is
/// positive, so no `0/0` arises.
#[inline]
#[allow(clippy::needless_range_loop)] // A2.2 indexes out, left and right by r and j - r together
pub fn nonzero_into(
    knots: &[f64],
    span: usize,
    u: f64,
    degree: usize,
    out: &mut [f64],
    s: &mut BasisScratch,
) {
    out[0] = 1.0;
    for j in 1..=degree {
        s.left[j] = u - knots[span + 1 - j];
        s.right[j] = knots[span + j] - u;
        let mut saved = 0.0;
        for r in 0..j {
            let temp = out[r] / (s.right[r + 1] + s.left[j - r]);
            out[r] = saved + s.right[r + 1] * temp;
            saved = s.left[j - r] * temp;
        }
        out[j] = saved;
    }
}

/// The non-zero basis functions and their derivatives up to order `n` at `u`
/// (The NURBS Book, A2.3, p. 72). `out` holds `(n + 1) * (degree + 1)` values, row
/// `k` being the `k`-th derivatives of `N_{span-p..=span, p}`. Derivatives of order
/// above `degree` are zero.
///
/// A derivative whose value exceeds `f64::MAX` (knots `1e-200` apart: `N''` is about
/// `1e400`) is `±inf` with the exact value's sign, never NaN: where the `f64`
/// recursion overflows (its coefficients `1 / h^k` do, `inf - inf` follows), the point
/// is computed again in [`Wide`] arithmetic and rounded (docs/accuracy.md, "Overflow").
pub fn derivatives_into(
    knots: &[f64],
    span: usize,
    u: f64,
    degree: usize,
    n: usize,
    out: &mut [f64],
    s: &mut BasisScratch,
) {
    derivatives_with(knots, span, u, degree, n, out, s);
    let len = (n + 1) * (degree + 1);
    if out[..len].iter().all(|x| x.is_finite()) {
        return;
    }
    let mut wide = vec![Wide::of(0.0); len];
    derivatives_with(knots, span, u, degree, n, &mut wide, &mut scratch(degree));
    for (o, w) in out.iter_mut().zip(wide) {
        *o = w.to_f64();
    }
}

/// A2.3 in the arithmetic `T`.
fn derivatives_with<T: Real>(
    knots: &[f64],
    span: usize,
    u: f64,
    degree: usize,
    n: usize,
    out: &mut [T],
    s: &mut BasisScratch<T>,
) {
    let p = degree;
    let q = p + 1;
    let (zero, one) = (T::of(0.0), T::of(1.0));
    let ndu = &mut s.ndu;
    ndu[0] = one;
    for j in 1..=p {
        // (In `Wide`, the differences themselves cannot overflow either.)
        s.left[j] = T::of(u) - T::of(knots[span + 1 - j]);
        s.right[j] = T::of(knots[span + j]) - T::of(u);
        let mut saved = zero;
        for r in 0..j {
            // Lower triangle: knot differences; upper triangle: basis values.
            ndu[j * q + r] = s.right[r + 1] + s.left[j - r];
            let temp = ndu[r * q + j - 1] / ndu[j * q + r];
            ndu[r * q + j] = saved + s.right[r + 1] * temp;
            saved = s.left[j - r] * temp;
        }
        ndu[j * q + j] = saved;
    }
    for j in 0..=p {
        out[j] = ndu[j * q + p];
    }
    let top = n.min(p);
    for r in 0..=p {
        // a holds two rows of the coefficient table, alternated by s1/s2.
        let (mut s1, mut s2) = (0usize, 1usize);
        s.a[0] = one;
        for k in 1..=top {
            let mut d = zero;
            let rk = r as isize - k as isize;
            let pk = p - k;
            if r >= k {
                let rku = rk as usize;
                s.a[s2 * q] = s.a[s1 * q] / ndu[(pk + 1) * q + rku];
                d = s.a[s2 * q] * ndu[rku * q + pk];
            }
            let j1 = if rk >= -1 { 1 } else { (-rk) as usize };
            let j2 = if r as isize - 1 <= pk as isize {
                k - 1
            } else {
                p - r
            };
            for j in j1..=j2 {
                let idx = (rk + j as isize) as usize;
                s.a[s2 * q + j] = (s.a[s1 * q + j] - s.a[s1 * q + j - 1]) / ndu[(pk + 1) * q + idx];
                d = d + s.a[s2 * q + j] * ndu[idx * q + pk];
            }
            if r <= pk {
                s.a[s2 * q + k] = -s.a[s1 * q + k - 1] / ndu[(pk + 1) * q + r];
                d = d + s.a[s2 * q + k] * ndu[r * q + pk];
            }
            out[k * q + r] = d;
            std::mem::swap(&mut s1, &mut s2);
        }
    }
    // Multiply by p! / (p - k)!.
    let mut factor = p as f64;
    for k in 1..=top {
        for j in 0..=p {
            out[k * q + j] = out[k * q + j] * T::of(factor);
        }
        factor *= (p - k) as f64;
    }
    for v in out.iter_mut().take((n + 1) * q).skip((top + 1) * q) {
        *v = zero;
    }
}

/// A knot vector padded by `degree` copies of each end knot, so that A2.2 and A2.3
/// apply on every non-empty span of the whole knot range `[t_0, t_m]`.
///
/// The padding adds phantom basis functions at both ends; every real `N_{i,p}` depends
/// only on `t_i ..= t_{i+p+1}`, so its values are unchanged.
#[derive(Debug, Clone)]
pub(crate) struct Padded {
    pub(crate) knots: Vec<f64>,
    pub(crate) degree: usize,
    n_real: usize,
}

impl Padded {
    pub(crate) fn new(knots: &KnotVector, degree: usize) -> Result<Self> {
        // Any multiplicity is allowed: Cox-de Boor with 0/0 = 0 defines every N_{i,p}
        // (the notes' triangle needs the low degrees on clamped knots).
        let n_real = knots.n_basis(degree)?;
        let v = knots.values();
        let mut padded = Vec::with_capacity(v.len() + 2 * degree);
        padded.extend(std::iter::repeat_n(v[0], degree));
        padded.extend_from_slice(v);
        padded.extend(std::iter::repeat_n(v[v.len() - 1], degree));
        Ok(Padded {
            knots: padded,
            degree,
            n_real,
        })
    }

    /// The padded span of real span `span` and the real index of its first function
    /// (may be negative: a phantom).
    #[inline]
    pub(crate) fn span(&self, span: usize) -> (usize, isize) {
        let padded = span + self.degree;
        (padded, padded as isize - 2 * self.degree as isize)
    }

    /// Number of real basis functions.
    pub(crate) fn n_real(&self) -> usize {
        self.n_real
    }
}

/// The value of one basis function `N_{i,p}(u)` anywhere in the knot range
/// (The NURBS Book, A2.4, p. 74), on the span [`KnotVector::basis_span`] picks.
pub fn one(knots: &KnotVector, degree: usize, i: usize, u: f64) -> Result<f64> {
    let n = knots.n_basis(degree)?;
    if i >= n {
        return Err(Error::IndexOutOfRange {
            argument: "index",
            index: i,
            len: n,
        });
    }
    let t = knots.values();
    let last = knots.basis_span(u, degree)?;
    // Local property: N_{i,p} vanishes outside [t_i, t_{i+p+1}); with the closed last
    // span, u = t_m counts as inside the last span.
    if last < i || last > i + degree {
        return Ok(0.0);
    }
    // Degree 0 row of the triangle: only the function on the span of u is 1.
    let mut row: Vec<f64> = (0..=degree).map(|j| f64::from(i + j == last)).collect();
    for k in 1..=degree {
        for j in 0..=degree - k {
            let (a, b, c, d) = (t[i + j], t[i + j + k], t[i + j + 1], t[i + j + k + 1]);
            let left = if row[j] == 0.0 {
                0.0
            } else {
                (u - a) / (b - a) * row[j]
            };
            let right = if row[j + 1] == 0.0 {
                0.0
            } else {
                (d - u) / (d - c) * row[j + 1]
            };
            row[j] = left + right;
        }
    }
    Ok(row[0])
}

/// One row of the triangular scheme: the functions `N_{first.., degree}` at `u` that
/// can be non-zero.
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleRow {
    /// The degree of this row.
    pub degree: usize,
    /// Index `i` of the first function in `values`.
    pub first: usize,
    /// `N_{first + j, degree}(u)` for `j = 0 ..`.
    pub values: Vec<f64>,
}

/// The notes' triangular computation scheme at `u`: for each degree `d = 0 ..= degree`
/// the functions `N_{i,d}(u)` that can be non-zero (`i = span - d ..= span`, those that
/// exist), each computed from the row below by (1.1) with `0/0 = 0`.
pub fn triangle(knots: &KnotVector, degree: usize, u: f64) -> Result<(usize, Vec<TriangleRow>)> {
    knots.n_basis(degree)?;
    let t = knots.values();
    let m = t.len() - 1;
    let span = knots.basis_span(u, degree)?;
    let mut rows = vec![TriangleRow {
        degree: 0,
        first: span,
        values: vec![1.0],
    }];
    for d in 1..=degree {
        let below = &rows[d - 1];
        let first = span.saturating_sub(d);
        let last = span.min(m - 1 - d);
        let get = |i: usize| -> f64 {
            if i >= below.first && i < below.first + below.values.len() {
                below.values[i - below.first]
            } else {
                0.0
            }
        };
        let values = (first..=last)
            .map(|i| {
                ratio(u - t[i], t[i + d] - t[i], get(i))
                    + ratio(t[i + d + 1] - u, t[i + d + 1] - t[i + 1], get(i + 1))
            })
            .collect();
        rows.push(TriangleRow {
            degree: d,
            first,
            values,
        });
    }
    Ok((span, rows))
}

/// `num / den * n` with the notes' convention `0/0 = 0` (a zero-length interval only
/// ever multiplies a zero function).
#[inline]
fn ratio(num: f64, den: f64, n: f64) -> f64 {
    if den == 0.0 || n == 0.0 {
        0.0
    } else {
        num / den * n
    }
}

/// The dense basis matrix `(us.len(), n_basis)` of every `N_{i,p}(u)`, row-major into
/// `out`, for `u` anywhere in the knot range `[t_0, t_m]`.
pub fn dense_into(knots: &KnotVector, degree: usize, us: &[f64], out: &mut [f64]) -> Result<()> {
    dense_derivatives_into(knots, degree, us, 0, out)
}

/// Dense derivatives `(nu + 1, us.len(), n_basis)` into `out`, for `u` anywhere in the
/// knot range.
pub fn dense_derivatives_into(
    knots: &KnotVector,
    degree: usize,
    us: &[f64],
    nu: usize,
    out: &mut [f64],
) -> Result<()> {
    let padded = Padded::new(knots, degree)?;
    let v = knots.values();
    check_params(us, v[0], v[v.len() - 1])?;
    let n = padded.n_real();
    let q = degree + 1;
    check_len("out", out.len(), (nu + 1) * us.len() * n)?;
    out.fill(0.0);
    let mut s = BasisScratch::new(degree);
    let mut ders = vec![0.0; (nu + 1) * q];
    for (row, &u) in us.iter().enumerate() {
        let (span, first) = padded.span(knots.basis_span(u, degree)?);
        derivatives_into(&padded.knots, span, u, degree, nu, &mut ders, &mut s);
        for k in 0..=nu {
            for j in 0..q {
                let i = first + j as isize;
                if i >= 0 && (i as usize) < n {
                    out[(k * us.len() + row) * n + i as usize] = ders[k * q + j];
                }
            }
        }
    }
    Ok(())
}

/// The sparse basis: for each `u` in the domain `[t_p, t_n]`, the index of the first
/// non-zero function (`span - degree`) and the `degree + 1` values, or with `nu > 0`
/// the derivatives `(nu + 1, us.len(), degree + 1)`.
pub fn sparse_into(
    knots: &KnotVector,
    degree: usize,
    us: &[f64],
    nu: usize,
    first: &mut [usize],
    values: &mut [f64],
) -> Result<()> {
    let (a, b) = knots.domain(degree)?;
    check_params(us, a, b)?;
    sparse_rows(knots, degree, us, nu, first, values)
}

/// [`sparse_into`] for any finite `u`: outside the domain the polynomials of its first
/// and last non-empty spans continue (scipy's `design_matrix(..., extrapolate=True)`,
/// and what `evaluate_into(.., extrapolate = true)` evaluates).
pub fn sparse_extrapolated_into(
    knots: &KnotVector,
    degree: usize,
    us: &[f64],
    nu: usize,
    first: &mut [usize],
    values: &mut [f64],
) -> Result<()> {
    knots.domain(degree)?;
    check_finite(us)?;
    sparse_rows(knots, degree, us, nu, first, values)
}

/// The rows of [`sparse_into`], for checked parameters.
fn sparse_rows(
    knots: &KnotVector,
    degree: usize,
    us: &[f64],
    nu: usize,
    first: &mut [usize],
    values: &mut [f64],
) -> Result<()> {
    let q = degree + 1;
    check_len("first", first.len(), us.len())?;
    check_len("values", values.len(), (nu + 1) * us.len() * q)?;
    let t = knots.values();
    let hi = t.len() - degree - 2;
    let mut s = BasisScratch::new(degree);
    let mut ders = vec![0.0; (nu + 1) * q];
    for (row, &u) in us.iter().enumerate() {
        let span = find_span(t, degree, hi, u);
        first[row] = span - degree;
        derivatives_into(t, span, u, degree, nu, &mut ders, &mut s);
        for k in 0..=nu {
            values[(k * us.len() + row) * q..][..q].copy_from_slice(&ders[k * q..][..q]);
        }
    }
    Ok(())
}

/// Checks every parameter is finite and inside `[a, b]`, naming the first that is not.
pub(crate) fn check_params(us: &[f64], a: f64, b: f64) -> Result<()> {
    if within(us, a, b) {
        return Ok(());
    }
    for (index, &u) in us.iter().enumerate() {
        if !u.is_finite() {
            return Err(Error::NonFinite {
                argument: "u",
                index,
                value: u,
                kind: ErrorKind::Parameter,
            });
        }
        if u < a || u > b {
            return Err(Error::OutOfDomain {
                argument: "u",
                u,
                start: a,
                end: b,
                extrapolable: false,
            });
        }
    }
    Ok(())
}

/// Checks that every parameter is finite, naming the first that is not.
pub(crate) fn check_finite(us: &[f64]) -> Result<()> {
    if us.iter().fold(true, |ok, &u| ok & u.is_finite()) {
        return Ok(());
    }
    match us.iter().position(|u| !u.is_finite()) {
        Some(index) => Err(Error::NonFinite {
            argument: "u",
            index,
            value: us[index],
            kind: ErrorKind::Parameter,
        }),
        None => Ok(()),
    }
}

/// Whether every `u` lies in `[a, b]` (NaN does not): one branch-free pass that
/// vectorises, where a loop with early exits costs about a nanosecond a parameter; the
/// checks above scan again only to name the first offender.
pub(crate) fn within(us: &[f64], a: f64, b: f64) -> bool {
    us.iter().fold(true, |ok, &u| ok & (u >= a) & (u <= b))
}

/// Checks a buffer's length.
pub(crate) fn check_len(argument: &'static str, got: usize, expected: usize) -> Result<()> {
    if got != expected {
        return Err(Error::LengthMismatch {
            argument,
            expected,
            got,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ex23() -> KnotVector {
        KnotVector::new(vec![0., 0., 0., 1., 2., 3., 4., 4., 5., 5., 5.]).unwrap()
    }

    #[test]
    fn nurbs_book_example_2_3() {
        // The NURBS Book Ex. 2.3: at u = 5/2, N_{2..4,2} = 1/8, 6/8, 1/8.
        let kv = ex23();
        let mut out = [0.0; 3];
        nonzero_into(kv.values(), 4, 2.5, 2, &mut out, &mut BasisScratch::new(2));
        assert_eq!(out, [0.125, 0.75, 0.125]);
        assert_eq!(one(&kv, 2, 3, 2.5).unwrap(), 0.75);
        assert_eq!(one(&kv, 2, 7, 5.0).unwrap(), 1.0);
        assert_eq!(one(&kv, 2, 0, 5.0).unwrap(), 0.0);
    }

    #[test]
    fn derivatives_match_closed_form() {
        // Ex. 2.4 of The NURBS Book: on [2,3), N_{2,2} = (3-u)^2/2, N_{3,2} = ..., N_{4,2} = (u-2)^2/2.
        let kv = ex23();
        let mut out = [0.0; 9];
        derivatives_into(
            kv.values(),
            4,
            2.5,
            2,
            2,
            &mut out,
            &mut BasisScratch::new(2),
        );
        assert_eq!(&out[0..3], &[0.125, 0.75, 0.125]);
        // d/du: -(3-u) = -0.5, 3 - 2u... = 0, (u-2) = 0.5.
        assert!(
            (out[3] + 0.5).abs() < 1e-15 && out[4].abs() < 1e-15 && (out[5] - 0.5).abs() < 1e-15
        );
        assert_eq!(&out[6..9], &[1.0, -2.0, 1.0]);
    }

    #[test]
    fn triangle_rows() {
        let kv = ex23();
        let (span, rows) = triangle(&kv, 2, 2.5).unwrap();
        assert_eq!(span, 4);
        assert_eq!(rows[1].first, 3);
        assert_eq!(rows[1].values, vec![0.5, 0.5]);
        assert_eq!(rows[2].values, vec![0.125, 0.75, 0.125]);
    }
}
