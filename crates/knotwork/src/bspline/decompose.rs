//! Bezier decomposition (The NURBS Book, A5.6) and its inverse.

use super::BSpline;
use crate::bezier::{Bezier, BezierPiece};
use crate::error::{Error, ErrorKind, Result};
use crate::knots::KnotVector;
use crate::options::Breaks;

/// One Bezier segment of a B-spline: the curve on `[start, end]`, reparametrised to
/// `[0, 1]` as a Bezier curve.
#[derive(Debug, Clone, PartialEq)]
pub struct BezierSegment {
    /// Start of the knot span.
    pub start: f64,
    /// End of the knot span.
    pub end: f64,
    /// The segment as a Bezier curve of the same degree.
    pub curve: Bezier,
}

impl BezierSegment {
    /// The segment as the shared piece type on `[start, end]`.
    pub fn to_piece(&self) -> BezierPiece {
        BezierPiece::polynomial(
            self.start,
            self.end,
            self.curve.control_points(),
            self.curve.dim(),
        )
    }
}

impl BSpline {
    /// The Bezier segments of the curve, one per non-empty knot span of the domain
    /// (the notes: a cubic B-spline on 8 points is five cubic Bezier segments).
    ///
    /// Every distinct knot of the domain is raised to multiplicity `degree` by one
    /// refinement (A5.4, which is what A5.6 does span by span); then on each non-empty
    /// span `[t_k, t_{k+1})` the basis functions are the Bernstein polynomials, and the
    /// control points `Q_{k-p} ..= Q_k` are the segment's.
    pub fn to_beziers(&self) -> Result<Vec<BezierSegment>> {
        let (p, d) = (self.degree, self.dim);
        let (a, b) = self.domain();
        let mut x = Vec::new();
        for (v, mult) in self.knots.distinct() {
            if v >= a && v <= b && mult < p {
                x.extend(std::iter::repeat_n(v, p - mult));
            }
        }
        let open = BSpline {
            periodic: false,
            ..self.clone()
        };
        let refined = open.refine(&x)?;
        let t = refined.knots.values();
        let mut segments = Vec::new();
        for k in p..refined.n_control() {
            if t[k] < t[k + 1] {
                let control = refined.control[(k - p) * d..(k + 1) * d].to_vec();
                segments.push(BezierSegment {
                    start: t[k],
                    end: t[k + 1],
                    curve: Bezier::new(control, d)?,
                });
            }
        }
        Ok(segments)
    }

    /// Joins Bezier curves of one degree end to start into a clamped B-spline whose
    /// interior knots `breaks[1..-1]` have multiplicity `degree` (continuity `C^0`).
    /// [`Breaks::Uniform`] is `0, 1, ..., len`. Consecutive curves must meet within `tol`
    /// (the joint takes the first curve's end point).
    pub fn from_beziers(curves: &[Bezier], breaks: Breaks, tol: f64) -> Result<BSpline> {
        crate::validate::tolerance(tol, crate::validate::Infinite::Allowed)?;
        let first = curves.first().ok_or(Error::Empty {
            argument: "curves",
            item: "curve",
            kind: ErrorKind::ControlPoint,
        })?;
        let (p, d) = (first.degree(), first.dim());
        if p == 0 {
            return Err(Error::DegreeTooLow {
                argument: "curves",
                degree: 0,
                min: 1,
                purpose: "to be joined",
            });
        }
        let default: Vec<f64> = (0..=curves.len()).map(|i| i as f64).collect();
        let breaks = match breaks {
            Breaks::Uniform => &default,
            Breaks::At(values) => values,
        };
        if breaks.len() != curves.len() + 1 {
            return Err(Error::LengthMismatch {
                argument: "breaks",
                expected: curves.len() + 1,
                got: breaks.len(),
            });
        }
        crate::validate::finite("breaks", crate::ErrorKind::Knot, breaks)?;
        if let Some(i) = (1..breaks.len()).find(|&i| breaks[i] <= breaks[i - 1]) {
            return Err(Error::Unsorted {
                argument: "breaks",
                index: i,
                value: breaks[i],
                previous: breaks[i - 1],
                strict: true,
                kind: ErrorKind::Knot,
            });
        }
        let mut control = first.control_points().to_vec();
        for (i, c) in curves.iter().enumerate().skip(1) {
            if c.degree() != p || c.dim() != d {
                return Err(Error::Incompatible {
                    argument: "curves",
                    index: Some(i),
                    degree: p,
                    dim: d,
                    got_degree: c.degree(),
                    got_dim: c.dim(),
                });
            }
            let end = &control[control.len() - d..];
            let start = &c.control_points()[..d];
            crate::validate::meet("curves", Some(i), end, start, tol)?;
            control.extend_from_slice(&c.control_points()[d..]);
        }
        let mut knots = vec![breaks[0]; p + 1];
        for &u in &breaks[1..breaks.len() - 1] {
            knots.extend(std::iter::repeat_n(u, p));
        }
        knots.extend(std::iter::repeat_n(breaks[breaks.len() - 1], p + 1));
        let kv = KnotVector::new(knots)?;
        BSpline::new(kv, control, d, p)
    }
}

/// Euclidean distance between two points, without overflow (see `geometry`).
pub fn distance(a: &[f64], b: &[f64]) -> f64 {
    crate::geometry::dist(a, b)
}
