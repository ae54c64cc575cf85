//! Rational (NURBS) curves in homogeneous coordinates.
//!
//! `C(u) = sum_i N_{i,p}(u) w_i P_i / sum_i N_{i,p}(u) w_i` (The NURBS Book, eq. (4.2),
//! p. 117). The curve is kept, as the book does in sec. 4.2, as the *polynomial*
//! B-spline `C^w(u) = sum_i N_{i,p}(u) P^w_i` of dimension `dim + 1` on the weighted
//! control points `P^w_i = (w_i P_i, w_i)` (eq. (4.5)); `C(u)` is its perspective
//! projection `H(x, w) = x / w`. Every knot and degree operation of [`BSpline`] applies
//! to `C^w` unchanged (insertion, refinement, removal, decomposition, elevation, split,
//! reversal, reparametrisation), because they preserve the polynomial curve and the
//! projection commutes with them.
//!
//! - `eval`: points (projection) and rational derivatives (A4.2);
//! - `net`: the rational basis `R_{i,p}` and the rational de Boor net;
//! - `ops`: the toolbox operations on the homogeneous curve;
//! - `bezier`: rational Bezier segments ([`RationalBezier`]);
//! - `conics`: exact circles, arcs and ellipses (ch. 7, A7.1);
//! - `curve`: [`crate::geometry::ParamCurve`], so that every geometric query works on NURBS.
//!
//! The canonical state of a [`Nurbs`] is its knots, Cartesian control points and
//! weights; the homogeneous curve is derived from them (`w_i * P_i`), so that two
//! curves with the same knots, points and weights are equal and evaluate identically.

mod arc_through;
mod bezier;
mod conics;
mod curve;
mod eval;
mod net;
mod ops;
mod simplify;

pub use bezier::{RationalBezier, RationalBezierSegment};
pub use net::RationalDeBoorNet;
pub use ops::NurbsRemoval;

use crate::bspline::BSpline;
use crate::error::{Error, ErrorKind, Result};
use crate::knots::KnotVector;
use crate::options::Weights;
use crate::points::check_points;
use crate::validate;

/// A NURBS curve of degree `degree` in dimension `dim`: knots, control points (flat,
/// row-major), positive weights, and for closed curves a periodic flag.
///
/// ```
/// use knotwork::nurbs::Nurbs;
/// use knotwork::KnotVector;
/// // The NURBS Book, Ex. 7.1 style: a quarter of the unit circle, weights (1, sqrt(2)/2, 1).
/// let knots = KnotVector::new(vec![0., 0., 0., 1., 1., 1.])?;
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let c = Nurbs::new(knots, vec![1., 0., 1., 1., 0., 1.], 2, vec![1., w, 1.], 2)?;
/// let p = c.point(0.5)?;
/// assert!((p[0].hypot(p[1]) - 1.0).abs() < 1e-15);
/// # Ok::<(), knotwork::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Nurbs {
    control: Vec<f64>,
    weights: Vec<f64>,
    homog: BSpline,
}

impl Nurbs {
    /// A NURBS curve from knots, control points (flat, row-major, `dim` per point), one
    /// weight per control point and a degree. Weights must be finite and positive;
    /// the knots follow the rules of [`BSpline::new`].
    pub fn new(
        knots: KnotVector,
        control: Vec<f64>,
        dim: usize,
        weights: Vec<f64>,
        degree: usize,
    ) -> Result<Self> {
        let n = check_points("control_points", &control, dim)?;
        check_weights(&weights, n)?;
        let homog = BSpline::new(knots, homogenize(&control, dim, &weights), dim + 1, degree)?;
        Ok(Nurbs {
            control,
            weights,
            homog,
        })
    }

    /// A closed (periodic) NURBS curve from its full knots, control points and weights.
    /// As for [`BSpline::new_periodic`], with `N = n_control - degree` distinct points the
    /// first `degree` control points and weights must equal the last `degree`
    /// (`P_j = P_{j+N}`, `w_j = w_{j+N}`) and the knot spacing must repeat; evaluation
    /// wraps any `u` into the domain.
    pub fn new_periodic(
        knots: KnotVector,
        control: Vec<f64>,
        dim: usize,
        weights: Vec<f64>,
        degree: usize,
    ) -> Result<Self> {
        let n = check_points("control_points", &control, dim)?;
        check_weights(&weights, n)?;
        crate::knots::check_degree(degree, n)?;
        let period = n - degree;
        for j in 0..degree {
            if weights[j] != weights[j + period] {
                return Err(Error::WeightsDoNotWrap {
                    index: j,
                    period,
                    degree,
                    first: weights[j],
                    second: weights[j + period],
                });
            }
        }
        let homog =
            BSpline::new_periodic(knots, homogenize(&control, dim, &weights), dim + 1, degree)?;
        Ok(Nurbs {
            control,
            weights,
            homog,
        })
    }

    /// The closed curve of [`BSpline::closed`] with weights: `points` are the
    /// `n_points` distinct control points, `weights` theirs; the last `degree` points and
    /// weights are repeated in front, and the domain is `[0, n_points]`.
    pub fn closed(points: Vec<f64>, dim: usize, weights: Vec<f64>, degree: usize) -> Result<Self> {
        let n = check_points("control_points", &points, dim)?;
        check_weights(&weights, n)?;
        let homog = BSpline::closed(homogenize(&points, dim, &weights), dim + 1, degree)?;
        Nurbs::from_homogeneous(homog)
    }

    /// The B-spline as a NURBS curve with `weights` ([`Weights::Ones`]: all 1): the
    /// same curve when the weights are equal, a rational one otherwise.
    pub fn from_bspline(curve: &BSpline, weights: Weights) -> Result<Self> {
        let weights = match weights {
            Weights::Ones => vec![1.0; curve.n_control()],
            Weights::Given(values) => values,
        };
        let ctor = if curve.is_periodic() {
            Nurbs::new_periodic
        } else {
            Nurbs::new
        };
        ctor(
            curve.knots().clone(),
            curve.control_points().to_vec(),
            curve.dim(),
            weights,
            curve.degree(),
        )
    }

    /// The curve whose homogeneous form is `homog` (dimension `dim + 1`, the weights in
    /// the last coordinate, which must be positive). The Cartesian points are
    /// `P_i = (w_i P_i) / w_i`, and the homogeneous points are then rebuilt from them,
    /// so that the state is canonical (a rounding of at most an ulp per coordinate).
    pub fn from_homogeneous(homog: BSpline) -> Result<Self> {
        let hd = homog.dim();
        if hd < 2 {
            return Err(Error::Dimension {
                argument: "homogeneous",
                min: 2,
                got: hd,
                purpose: "(points and a weight)",
                kind: ErrorKind::ControlPoint,
            });
        }
        let d = hd - 1;
        let (control, weights) = dehomogenize(homog.control_points(), hd)?;
        let ctor = if homog.is_periodic() {
            Nurbs::new_periodic
        } else {
            Nurbs::new
        };
        ctor(homog.knots().clone(), control, d, weights, homog.degree())
    }

    /// The knots.
    pub fn knots(&self) -> &KnotVector {
        self.homog.knots()
    }

    /// The Cartesian control points `P_i`, flat row-major.
    pub fn control_points(&self) -> &[f64] {
        &self.control
    }

    /// The weights `w_i`, all positive.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The homogeneous curve `C^w`: a B-spline of dimension `dim + 1` on the points
    /// `(w_i P_i, w_i)`.
    pub fn homogeneous(&self) -> &BSpline {
        &self.homog
    }

    /// The dimension of the (Cartesian) points.
    pub fn dim(&self) -> usize {
        self.homog.dim() - 1
    }

    /// The degree `p`.
    pub fn degree(&self) -> usize {
        self.homog.degree()
    }

    /// The number of control points.
    pub fn n_control(&self) -> usize {
        self.weights.len()
    }

    /// Whether the curve is closed (periodic): evaluation then wraps `u`.
    pub fn is_periodic(&self) -> bool {
        self.homog.is_periodic()
    }

    /// The domain `[knots[degree], knots[n_control]]`.
    pub fn domain(&self) -> (f64, f64) {
        self.homog.domain()
    }

    /// Whether all weights are equal within 8 ulps of the first: the curve is then the
    /// polynomial B-spline on the same knots and points (eq. (4.2) with constant `w`).
    pub fn is_polynomial(&self) -> bool {
        let w0 = self.weights[0];
        self.weights
            .iter()
            .all(|&w| (w - w0).abs() <= 8.0 * f64::EPSILON * w0)
    }

    /// The same curve as a [`BSpline`], when all weights are equal (see
    /// [`Nurbs::is_polynomial`]); else a weight error naming the first weight that differs.
    pub fn to_bspline(&self) -> Result<BSpline> {
        if !self.is_polynomial() {
            let w0 = self.weights[0];
            let i = self
                .weights
                .iter()
                .position(|&w| (w - w0).abs() > 8.0 * f64::EPSILON * w0)
                .expect("some weight differs");
            return Err(Error::WeightsUnequal {
                index: i,
                value: self.weights[i],
                first: w0,
            });
        }
        let ctor = if self.is_periodic() {
            BSpline::new_periodic
        } else {
            BSpline::new
        };
        ctor(
            self.knots().clone(),
            self.control.clone(),
            self.dim(),
            self.degree(),
        )
    }

    /// The smallest weight.
    pub(crate) fn min_weight(&self) -> f64 {
        self.weights.iter().copied().fold(f64::INFINITY, f64::min)
    }

    /// The largest Euclidean norm of a control point, `|P|_max`.
    pub(crate) fn max_norm(&self) -> f64 {
        self.control
            .chunks_exact(self.dim())
            .map(|p| p.iter().map(|x| x * x).sum::<f64>().sqrt())
            .fold(0.0, f64::max)
    }
}

/// Checks one finite, positive weight per control point.
pub(crate) use crate::validate::weights as check_weights;

/// The homogeneous points `(w_i P_i, w_i)`, flat, `dim + 1` per point.
/// The Cartesian points `P_i = (w_i P_i) / w_i` and the weights of the homogeneous
/// points `h` (`hd = dim + 1` values each, the weight last), checked: the weights
/// finite and positive, then the points finite (a division may overflow).
pub(crate) fn dehomogenize(h: &[f64], hd: usize) -> Result<(Vec<f64>, Vec<f64>)> {
    let d = hd - 1;
    let weights: Vec<f64> = h.chunks_exact(hd).map(|p| p[d]).collect();
    check_weights(&weights, weights.len())?;
    let control: Vec<f64> = h
        .chunks_exact(hd)
        .flat_map(|p| p[..d].iter().map(move |&x| x / p[d]))
        .collect();
    validate::finite("control_points", ErrorKind::ControlPoint, &control)?;
    Ok((control, weights))
}

pub(crate) fn homogenize(control: &[f64], dim: usize, weights: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(control.len() + weights.len());
    for (p, &w) in control.chunks_exact(dim).zip(weights) {
        out.extend(p.iter().map(|&x| w * x));
        out.push(w);
    }
    out
}
