//! Curves cut, joined, reparametrised and transformed.

use super::BSpline;
use crate::error::{Error, ErrorKind, Result};
use crate::knots::KnotVector;

impl BSpline {
    /// The same curve with end knots of full multiplicity `degree + 1` on the same
    /// domain: the ends are inserted up to multiplicity `degree`, the basis functions that
    /// vanish on the domain are dropped, and the outermost knot is moved onto the end
    /// (it only shapes a function outside the domain). A closed curve becomes open.
    pub fn clamped_form(&self) -> Result<BSpline> {
        let p = self.degree;
        let (a, b) = self.domain();
        let open = BSpline {
            periodic: false,
            ..self.clone()
        };
        let mut x = Vec::new();
        for end in [a, b] {
            let s = open.knots.multiplicity(end);
            if s < p {
                x.extend(std::iter::repeat_n(end, p - s));
            }
        }
        x.sort_by(f64::total_cmp);
        let c = open.refine(&x)?;
        let t = c.knots.values();
        piece(&c, last_index(t, a), first_index(t, b))
    }

    /// The curves on `[a, u]` and `[u, b]` (each clamped), for `u` strictly inside the
    /// domain: `u` is inserted up to multiplicity `degree`, then the control points part
    /// at the point `P(u)`.
    pub fn split(&self, u: f64) -> Result<(BSpline, BSpline)> {
        let (a, b) = self.domain();
        if !(u.is_finite() && a < u && u < b) {
            return Err(Error::NotInside {
                argument: "u",
                value: u,
                start: a,
                end: b,
                purpose: "to split",
                kind: ErrorKind::Domain,
            });
        }
        let c = self.clamped_form()?;
        let p = c.degree;
        let s = c.knots.multiplicity(u);
        let c = if s < p { c.insert_knot(u, p - s)? } else { c };
        let t = c.knots.values();
        let (first, last) = (first_index(t, u), last_index(t, u));
        let left = piece(&c, last_index(t, a), first)?;
        let right = piece(&c, last, first_index(t, b))?;
        Ok((left, right))
    }

    /// The piece of the curve on `[u0, u1]` (inside the domain, `u0 < u1`), clamped.
    pub fn subcurve(&self, u0: f64, u1: f64) -> Result<BSpline> {
        let (a, b) = self.domain();
        if !(u0.is_finite() && u1.is_finite() && a <= u0 && u0 < u1 && u1 <= b) {
            return Err(Error::BadInterval {
                start: a,
                end: b,
                u0,
                u1,
            });
        }
        let mut c = self.clamped_form()?;
        if u0 > a {
            c = c.split(u0)?.1;
        }
        if u1 < b {
            c = c.split(u1)?.0;
        }
        Ok(c)
    }

    /// The same curve on the domain `[start, end]`: `Q(s) = P(a + (s - start) (b - a) / (end - start))`.
    pub fn reparametrized(&self, start: f64, end: f64) -> Result<BSpline> {
        let knots = self.knots.mapped_to(self.degree, start, end)?;
        let mut c = self.clone();
        c.knots = knots;
        Ok(c)
    }

    /// This curve followed by `other`, whose start must meet this curve's end within
    /// `tol`. `other` is shifted to continue the domain; both are clamped; the joint is
    /// a knot of multiplicity `degree` (`C^0`). Degrees must match (elevate first).
    pub fn join(&self, other: &BSpline, tol: f64) -> Result<BSpline> {
        crate::validate::tolerance(tol, crate::validate::Infinite::Allowed)?;
        if other.degree != self.degree || other.dim != self.dim {
            return Err(Error::Incompatible {
                argument: "other",
                index: None,
                degree: self.degree,
                dim: self.dim,
                got_degree: other.degree,
                got_dim: other.dim,
            });
        }
        let (p, d) = (self.degree, self.dim);
        let left = self.clamped_form()?;
        let right = other.clamped_form()?;
        let end = &left.control[left.control.len() - d..];
        let start = &right.control[..d];
        crate::validate::meet("other", None, end, start, tol)?;
        let (_, b) = left.domain();
        let (c, _) = right.domain();
        let t = left.knots.values();
        let mut knots = t[..t.len() - 1].to_vec();
        knots.extend(right.knots.values()[p + 1..].iter().map(|&x| x - c + b));
        let mut control = left.control.clone();
        control.extend_from_slice(&right.control[d..]);
        BSpline::new(KnotVector::new(knots)?, control, d, p)
    }

    /// The curve under the affine map `x -> A x + offset` (`A` is `out_dim x dim`,
    /// row-major): by affine invariance, the map applied to the control points.
    pub fn transformed(&self, matrix: &[f64], out_dim: usize, offset: &[f64]) -> Result<BSpline> {
        let control = affine_points(&self.control, self.dim, matrix, out_dim, offset)?;
        let mut c = self.clone();
        c.control = control;
        c.dim = out_dim;
        Ok(c)
    }
}

/// `A x + offset` for every `dim`-dimensional point of `points`.
pub(crate) fn affine_points(
    points: &[f64],
    dim: usize,
    matrix: &[f64],
    out_dim: usize,
    offset: &[f64],
) -> Result<Vec<f64>> {
    if out_dim == 0 {
        return Err(Error::ZeroDimension);
    }
    crate::basis::check_len("matrix", matrix.len(), out_dim * dim)?;
    crate::basis::check_len("offset", offset.len(), out_dim)?;
    crate::validate::finite("matrix", crate::ErrorKind::Parameter, matrix)?;
    crate::validate::finite("offset", crate::ErrorKind::Parameter, offset)?;
    let mut out = Vec::with_capacity(points.len() / dim * out_dim);
    for x in points.chunks_exact(dim) {
        for r in 0..out_dim {
            let row = &matrix[r * dim..(r + 1) * dim];
            out.push(offset[r] + row.iter().zip(x).map(|(m, v)| m * v).sum::<f64>());
        }
    }
    // Finite points and a finite map can still overflow: refuse, never return inf.
    if let Err(Error::NonFinite { index, value, .. }) =
        crate::validate::finite("control_points", crate::ErrorKind::ControlPoint, &out)
    {
        return Err(Error::Overflow {
            argument: "matrix",
            index,
            value,
        });
    }
    Ok(out)
}

/// The clamped piece of `c` from knot `t[k]` to knot `t[j]`, where `t[k]` is the last
/// copy of its value and `t[j]` the first copy of its, both of multiplicity at least
/// `degree`. Only `N_{k-p} ..= N_{j-1}` are non-zero between them; their knots outside
/// `[t[k], t[j]]` only shape them outside, so they become `t[k]` and `t[j]`.
fn piece(c: &BSpline, k: usize, j: usize) -> Result<BSpline> {
    let (p, d) = (c.degree, c.dim);
    let t = c.knots.values();
    let mut knots = vec![t[k]; p + 1];
    knots.extend_from_slice(&t[k + 1..j]);
    knots.extend(std::iter::repeat_n(t[j], p + 1));
    let control = c.control[(k - p) * d..j * d].to_vec();
    BSpline::new(KnotVector::new(knots)?, control, d, p)
}

fn first_index(t: &[f64], v: f64) -> usize {
    t.partition_point(|&x| x < v)
}

fn last_index(t: &[f64], v: f64) -> usize {
    t.partition_point(|&x| x <= v) - 1
}
