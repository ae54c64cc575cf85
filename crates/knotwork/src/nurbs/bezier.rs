//! Rational Bezier curves: the segments of a NURBS curve (The NURBS Book, sec. 4.2).
//! Their homogeneous form is the shared [`BezierPiece`] (`bezier/piece.rs`).

use super::{check_weights, dehomogenize, Nurbs};
use crate::bezier::{Bezier, BezierPiece};
use crate::error::Result;
use crate::knots::KnotVector;
use crate::points::check_points;

/// A rational Bezier curve `C(u) = sum_i B_{n,i}(u) w_i P_i / sum_i B_{n,i}(u) w_i` on
/// `[0, 1]`: the rational [`BezierPiece`] on the points `(w_i P_i, w_i)`, with the
/// Cartesian points and the weights it was made from kept for the accessors.
#[derive(Debug, Clone, PartialEq)]
pub struct RationalBezier {
    control: Vec<f64>,
    weights: Vec<f64>,
    piece: BezierPiece,
}

/// One rational Bezier segment of a NURBS curve: the curve on `[start, end]`,
/// reparametrised to `[0, 1]`.
#[derive(Debug, Clone, PartialEq)]
pub struct RationalBezierSegment {
    /// Start of the knot span.
    pub start: f64,
    /// End of the knot span.
    pub end: f64,
    /// The segment, of the curve's degree.
    pub curve: RationalBezier,
}

impl RationalBezierSegment {
    /// The segment as the shared piece type on `[start, end]`.
    pub fn to_piece(&self) -> BezierPiece {
        self.curve.piece.on(self.start, self.end)
    }
}

impl RationalBezier {
    /// A rational Bezier curve from `n + 1` control points of dimension `dim` (flat,
    /// row-major) and as many finite, positive weights.
    pub fn new(control: Vec<f64>, dim: usize, weights: Vec<f64>) -> Result<Self> {
        let n = check_points("control_points", &control, dim)?;
        check_weights(&weights, n)?;
        let piece = BezierPiece::rational(0.0, 1.0, &control, &weights, dim)?;
        // The homogeneous points are the curve's too: finite (`w_i P_i` may overflow)
        // and within the degree limit, as for any Bezier curve.
        check_points("control_points", piece.homogeneous(), dim + 1)?;
        crate::validate::max_degree("control_points", n, n - 1)?;
        Ok(RationalBezier {
            control,
            weights,
            piece,
        })
    }

    /// The curve whose homogeneous form is `homog` (weights in the last coordinate).
    pub fn from_homogeneous(homog: &Bezier) -> Result<Self> {
        let (control, weights) = dehomogenize(homog.control_points(), homog.dim())?;
        RationalBezier::new(control, homog.dim() - 1, weights)
    }

    /// The degree `n`.
    pub fn degree(&self) -> usize {
        self.piece.degree()
    }

    /// The dimension of the (Cartesian) points.
    pub fn dim(&self) -> usize {
        self.piece.dim()
    }

    /// The number of control points.
    pub fn n_control(&self) -> usize {
        self.weights.len()
    }

    /// The Cartesian control points, flat row-major.
    pub fn control_points(&self) -> &[f64] {
        &self.control
    }

    /// The weights.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The homogeneous Bezier curve on `(w_i P_i, w_i)`.
    pub fn homogeneous(&self) -> Result<Bezier> {
        self.piece.homogeneous_curve()
    }

    /// The curve as the shared piece type on `[0, 1]`.
    pub fn piece(&self) -> &BezierPiece {
        &self.piece
    }

    /// The point at `u` in `[0, 1]`: de Casteljau on the homogeneous points (the
    /// curve classes' step, `bezier/fast.rs`), projected.
    pub fn point(&self, u: f64) -> Result<Vec<f64>> {
        let h = self.homogeneous()?.point(u)?;
        let d = self.dim();
        Ok(h[..d].iter().map(|x| x / h[d]).collect())
    }

    /// The same curve as a NURBS curve on the knots `0 (n+1 times), 1 (n+1 times)`.
    pub fn to_nurbs(&self) -> Nurbs {
        let n = self.n_control();
        let mut knots = vec![0.0; n];
        knots.extend(std::iter::repeat_n(1.0, n));
        let kv = KnotVector::new(knots).expect("0..0, 1..1 is a valid knot vector");
        Nurbs::new(
            kv,
            self.control.clone(),
            self.dim(),
            self.weights.clone(),
            self.degree(),
        )
        .expect("a rational Bezier curve's knots fit its control points")
    }

    /// The same curve with every weight multiplied by `factor > 0` (a rational curve is
    /// unchanged when all its weights are scaled alike).
    pub(crate) fn scaled_weights(&self, factor: f64) -> Result<Self> {
        let weights = self.weights.iter().map(|w| w * factor).collect();
        RationalBezier::new(self.control.clone(), self.dim(), weights)
    }
}
